"""Rehearse a schema revision on a scratch clone (docs/architecture.md,
"Revising the format"): make only the edits the workflow names, then run
every test.

    python3 scripts/revision_drill.py [--keep] [--no-test]

The revision: a new ATTR tag, a new enum value, a new chunk whose tag base
is 0x000B0000 (the range the source keeps for new chunks), a breaking width
change (PRIM_NURBOrder's orders from UWORD to ULONG) and a doc fix, with
the version bump and history entry; then `ob3d generate`, the corpus
regenerated, and the independent tables given the new tag, chunk and enum
value (conformance/spec_tables.py) and the new width (the one hand-made
corpus case of conformance/handmade.py that spells those bytes), with a
hand-made case for the new tags, and the example reader's list of gaps.
Nothing else is edited: if `scripts/test.sh` needs another edit, the drill
fails and says which test did.  It takes as long as the
whole test suite (about 15 minutes here), so it is a documented command,
not part of CI.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def replace_once(path: Path, old: str, new: str) -> None:
    text = path.read_text(encoding="utf-8")
    if text.count(old) != 1:
        raise SystemExit(f"revision_drill: {path.name}: expected one {old[:60]!r}, found {text.count(old)}")
    path.write_text(text.replace(old, new), encoding="utf-8")


def revise(clone: Path) -> str:
    schema = clone / "schema" / "ob3d.yaml"
    text = schema.read_text(encoding="utf-8")
    old_version = re.search(r'^  version: "([0-9.]+)"', text, re.M)
    assert old_version is not None
    major, minor = old_version.group(1).split(".")
    level = int(minor) + 1
    version = f"{major}.{level}"  # the version is revision.errata_level
    # version bump, errata level, the erratum that brings the additions, history (oldest first)
    replace_once(schema, f'  version: "{old_version.group(1)}"', f'  version: "{version}"')
    replace_once(schema, f"  errata_level: {minor}\n", f"  errata_level: {level}\n")
    replace_once(
        schema,
        "\n# Enumerations (one value each)",
        f"  R{level}:\n    title: The drill's additions\n    impact: wire\n"
        '    source: "none: a rehearsal of a revision (scripts/revision_drill.py)"\n'
        "    reading: >-\n      ATTR_Glow, HT_PROXY, the GLOW chunk at 0x000B0000, ULONG NURB orders.\n"
        "\n# Enumerations (one value each)",
    )
    replace_once(
        schema,
        "\nexpressions:\n",
        f'    - version: "{version}"\n      date: "2026-12-31"\n      summary: >-\n'
        "        Drill: ATTR_Glow, HT_PROXY, the GLOW chunk at 0x000B0000, ULONG NURB orders.\n"
        f"      errata: [R{level}]\n\nexpressions:\n",
    )
    # a new enum value
    replace_once(
        schema,
        '      - {name: HT_CUSTOM, value: 6, doc: "custom object (type name supplied with tag)"}\n',
        '      - {name: HT_CUSTOM, value: 6, doc: "custom object (type name supplied with tag)"}\n'
        '      - {name: HT_PROXY, value: 7, doc: "a stand-in for an object loaded later"}\n',
    )
    # a new chunk with its own tag base, in the range kept for new chunks
    replace_once(
        schema,
        '  TXTR_TagBase:          {value: 0x00090000, doc: "Texture tags."}\n',
        '  TXTR_TagBase:          {value: 0x00090000, doc: "Texture tags."}\n'
        '  GLOW_TagBase:          {value: 0x000B0000, doc: "Glow tags."}\n',
    )
    replace_once(
        schema,
        "\n# Tags, grouped by base.",
        '  GLOW:\n    doc: "Glows: a drill chunk."\n    layout: counted\n'
        "    count: {name: NumGLOWs, type: ULONG}\n    record:\n"
        "      - {name: tags, type: tags, count_type: ULONG}\n    tags: [GLOW_Radius]\n"
        "\n# Tags, grouped by base.",
    )
    # a new ATTR tag, and the new chunk's tag
    attr_tags = re.search(r"^  ATTR:\n(?:    .*\n)*?    tags: \[([^\]]*)\]", schema.read_text(encoding="utf-8"), re.M)
    assert attr_tags is not None
    listed = attr_tags.group(1)
    replace_once(schema, f"    tags: [{listed}]", f"    tags: [{listed}, ATTR_Glow]")
    replace_once(
        schema,
        "\ntags:\n",
        "\ntags:\n"
        "  ATTR_Glow:\n    base: ATTR_LightTagBase\n    offset: 63\n    value: 0x0008003F\n"
        '    doc: "glow strength"\n    fields:\n      - {name: glow, type: ATTFLOAT}\n'
        "  GLOW_Radius:\n    base: GLOW_TagBase\n    offset: 0\n    value: 0x000B0000\n"
        '    doc: "glow radius"\n    fields:\n      - {name: radius, type: COORFLOAT}\n',
    )
    # a breaking width change
    text = schema.read_text(encoding="utf-8")
    order = re.search(r"^  PRIM_NURBOrder:\n(?:    .*\n)*?      - \{name: uorder, type: UWORD", text, re.M)
    assert order is not None, "PRIM_NURBOrder's uorder is not UWORD any more"
    block = order.group(0)
    replace_once(schema, block, block.replace("type: UWORD", "type: ULONG"))
    text = schema.read_text(encoding="utf-8")
    vorder = re.search(r"^  PRIM_NURBOrder:\n(?:    .*\n)*?      - \{name: vorder, type: UWORD", text, re.M)
    assert vorder is not None
    replace_once(schema, vorder.group(0), vorder.group(0).replace("vorder, type: UWORD", "vorder, type: ULONG"))
    # a doc fix
    replace_once(schema, 'doc: "Texture tags."', 'doc: "Texture tags (TXTR chunk)."')
    # the independent spec tables
    tables = clone / "conformance" / "spec_tables.py"
    added = '\n# the drill\'s revision\nTAGS["ATTR_Glow"] = 0x0008003F\nTAGS["GLOW_Radius"] = 0x000B0000\n'
    replace_once(tables, "\nCHUNKS = [\n", added + "\nCHUNKS = [\n")
    replace_once(tables, '    "DISP",\n]', '    "DISP",\n    "GLOW",\n]')
    replace_once(tables, '        "HT_CUSTOM": 6,\n', '        "HT_CUSTOM": 6,\n        "HT_PROXY": 7,\n')
    # the hand-made corpus cases are typed from the spec's structs too: the
    # width change changes the one that spells PRIM_NURBOrder's bytes
    handmade = clone / "conformance" / "handmade.py"
    nurb = 'tag(T["PRIM_NURBOrder"], {}(3, 4))'
    replace_once(handmade, nurb.format("u16"), nurb.format("u32"))
    # and every tag has a hand-made case, typed from its struct: the new ones too
    with handmade.open("a", encoding="utf-8") as f:
        f.write(
            '\nvalid(\n    "drill-glow",\n    form(\n'
            '        counted(b"GLOW", record(tag(T["GLOW_Radius"], f32(1.0)))),\n'
            '        counted(b"ATTR", record(tag(T["ATTR_Glow"], f32(0.5)))),\n    ),\n'
            '    doc(\n        recs("GLOW", tags(tg("GLOW_Radius", radius=b32(1.0)))),\n'
            '        recs("ATTR", tags(tg("ATTR_Glow", glow=b32(0.5)))),\n    ),\n'
            '    "the drill\'s new chunk and tags",\n)\n'
        )
    # the example third-party reader's list of its gaps gains the new entries it cannot read,
    # as any third party's would
    with (clone / "conformance" / "examples" / "toy_reader.failures").open("a", encoding="utf-8") as f:
        f.write("Required.Decode.drill-glow\nRequired.Decode.tag-attr-glow\nRequired.Decode.tag-glow-radius\n")
    return version


def run(argv: list[str], cwd: Path, env: dict[str, str] | None = None) -> None:
    print("+", " ".join(argv), flush=True)
    subprocess.run(argv, cwd=cwd, check=True, env=env)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--keep", action="store_true", help="keep the scratch clone")
    ap.add_argument("--no-test", action="store_true", help="stop after regenerating (no scripts/test.sh)")
    args = ap.parse_args()
    scratch = Path(tempfile.mkdtemp(prefix="ob3d-drill-"))
    clone = scratch / "main"
    try:
        run(["git", "clone", "--quiet", str(REPO), str(clone)], scratch)
        shared = REPO.parent / "shared"
        if shared.is_dir():
            (scratch / "shared").symlink_to(shared)
        version = revise(clone)
        # a virtual environment of its own, so the drill's editable installs
        # do not replace the checkout's (it sees the packages installed here)
        venv = scratch / "venv"
        run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], scratch)
        env = {**os.environ, "PATH": f"{venv / 'bin'}{os.pathsep}{os.environ['PATH']}", "VIRTUAL_ENV": str(venv)}
        run(["bash", "scripts/setup.sh"], clone, env)  # installs the clone, regenerates every target, builds
        subprocess.run(["ob3d", "schema", "diff", str(REPO / "schema" / "ob3d.yaml"), "schema/ob3d.yaml"], cwd=clone,
                       env=env, check=False)  # fmt: skip
        run(["python3", "-m", "ob3d_conformance.corpus"], clone, env)
        print(f"revision {version} made with the schema, the corpus and the spec tables alone", flush=True)
        if not args.no_test:
            run(["bash", "scripts/test.sh"], clone, env)
        return 0
    finally:
        if args.keep:
            print(f"kept {clone}")
        else:
            shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
