"""Rehearse a spec revision as a maintainer makes one (docs/revisions.md):
edit schema/ob3d.yaml, raise the version with `ob3d schema bump`, then run
the workflow's commands with no other edit.

    python3 scripts/revision_drill.py [--keep] [--full]

The revision (`revised`) adds a VERT tag of three coordinates, a chunk of
lights (LITE, its tags at 0x000B0000, the range the source keeps for new
chunks) with a type enum, an RGB colour and an intensity of a new float
kind (LUMFLOAT) that a new PREF variable sizes, a member of
PRIM_PolySmoothing, a flag bit of DISP_ViewStatus, widens TRGB's
NumColours from UWORD to ULONG, and adds an erratum, so the version becomes
a new revision.  In a scratch clone the drill then runs what the workflow
names: setup.sh (install, generate, build), the corpus and failure lists
regenerated, `scripts/test.sh --fast`, `ob3d conformance --codec all`, and
checks that nothing outside schema/ and the regenerated outputs changed.
`--full` runs the whole `scripts/test.sh` in place of the fast tier.

The second drill (`broken`) is a breaking revision that forgets its
version: it removes a tag and changes a tag's type; tests/compiler/
test_revision_drill.py checks what `ob3d schema diff` says of it, before
and after `ob3d schema bump --revision`.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

# What the drill's revision brings: its erratum is the next after the schema's last.
SUMMARY = (
    "The drill's revision: VERT_Tangent, the LITE chunk of lights with the LUMFLOAT kind, "
    "PRIM_PolySmoothing GOURAUD, DISP_ViewStatus PATHTRACE, TRGB NumColours as a ULONG."
)


class DrillError(SystemExit):
    pass


def replace_once(text: str, old: str, new: str) -> str:
    if text.count(old) != 1:
        raise DrillError(f"revision_drill: expected one {old[:60]!r} in the schema, found {text.count(old)}")
    return text.replace(old, new)


def next_erratum(text: str) -> str:
    numbers = [int(n) for n in re.findall(r"^  R([0-9]+)[a-z]?:\n", text, re.M)]
    return f"R{max(numbers) + 1}"


def free_offset(text: str, base_value: int) -> int:
    used = {int(v, 16) for v in re.findall(r"^    value: (0x[0-9A-Fa-f]{8})$", text, re.M)}
    return next(i for i in range(0x10000) if base_value + i not in used)


def revised(text: str) -> tuple[str, str]:
    """The schema text with the drill's revision made (the version not yet
    raised: `ob3d schema bump` does that), and the erratum it adds."""
    rid = next_erratum(text)
    # the erratum, last of the errata
    text = replace_once(
        text,
        "\n# Enumerations (one value each)",
        f"  {rid}:\n    title: The drill's revision\n    impact: wire\n"
        '    source: "none: a rehearsal of a revision (scripts/revision_drill.py)"\n'
        "    reading: >-\n      VERT_Tangent, LITE and LUMFLOAT, GOURAUD, PATHTRACE, NumColours as a ULONG.\n"
        "\n# Enumerations (one value each)",
    )
    # a new float kind, sized by a new PREF variable
    text = replace_once(
        text,
        '    doc: "Every other real number: angles, distances, knots, factors."\n    errata: [R5, R6]\n',
        '    doc: "Every other real number: angles, distances, knots, factors."\n    errata: [R5, R6]\n'
        "  LUMFLOAT:\n    pref: LUMFLOAT\n    variants: [IEEESINGLE, IEEEDOUBLE, CHARSTRING]\n"
        f'    default: IEEESINGLE\n    doc: "Light intensities."\n    errata: [{rid}]\n',
    )
    text = replace_once(
        text,
        "\n    DISTANCEUNITS:\n",
        f'\n    LUMFLOAT:\n      float_kind: LUMFLOAT\n      doc: "The variant of every LUMFLOAT in the FORM."\n'
        f"      errata: [{rid}]\n    DISTANCEUNITS:\n",
    )
    # an enum member, a flag bit and a new enum
    text = replace_once(
        text,
        '      - {name: PHONG, value: 1, doc: "Phong normal smoothing"}\n',
        '      - {name: PHONG, value: 1, doc: "Phong normal smoothing"}\n'
        '      - {name: GOURAUD, value: 2, doc: "Gouraud normal smoothing"}\n',
    )
    text = replace_once(
        text,
        '      - {name: VOLUMERENDER, value: 0x00000800, doc: "volume rendering"}\n',
        '      - {name: PATHTRACE, value: 0x00001000, doc: "path tracing"}\n'
        '      - {name: VOLUMERENDER, value: 0x00000800, doc: "volume rendering"}\n',
    )
    text = replace_once(
        text,
        "\nenums:\n",
        '\nenums:\n  LITE_Type:\n    kind: enum\n    type: UWORD\n    doc: "What kind of light."\n    values:\n'
        '      - {name: POINT, value: 0, doc: "a point light"}\n'
        '      - {name: SPOT, value: 1, doc: "a spot light"}\n'
        '      - {name: SUN, value: 2, doc: "a distant light"}\n',
    )
    # a chunk of lights, its tags at a new base in the range kept for new chunks
    text = replace_once(
        text,
        '  TXTR_NormalTagBase:    {value: 0x00092000, doc: "Normal-mapping textures."}\n',
        '  TXTR_NormalTagBase:    {value: 0x00092000, doc: "Normal-mapping textures."}\n'
        '  LITE_TagBase:          {value: 0x000B0000, doc: "Light tags."}\n',
    )
    text = replace_once(
        text,
        "           OBSV_Separation, DISP_WindowParms, DISP_ViewStatus, DISP_FrameRate]\n",
        "           OBSV_Separation, DISP_WindowParms, DISP_ViewStatus, DISP_FrameRate]\n"
        '  LITE:\n    doc: "Lights: the drill\'s chunk."\n    presence: "optional"\n'
        f"    errata: [{rid}]\n    layout: counted\n    count: {{name: NumLITEs, type: ULONG}}\n    record:\n"
        "      - {name: tags, type: tags, count_type: ULONG}\n"
        "    tags: [OB3D_Name, LITE_Type, LITE_Colour, LITE_Intensity]\n",
    )
    text = text.rstrip("\n") + (
        "\n  # ---- LITE_TagBase+ (0x000B0000) -------------------------------------\n"
        "  LITE_Type:\n    base: LITE_TagBase\n    offset: 0\n    value: 0x000B0000\n"
        '    doc: "the kind of light"\n    fields:\n      - {name: type, type: UWORD, enum: LITE_Type}\n'
        "  LITE_Colour:\n    base: LITE_TagBase\n    offset: 1\n    value: 0x000B0001\n"
        '    doc: "the light\'s colour"\n    fields:\n      - {name: rgb, type: FLOAT, count: 3}\n'
        "  LITE_Intensity:\n    base: LITE_TagBase\n    offset: 2\n    value: 0x000B0002\n"
        '    doc: "the light\'s intensity"\n    fields:\n      - {name: intensity, type: LUMFLOAT}\n'
    )
    # a VERT tag of three coordinates, at the first free VERT offset
    offset = free_offset(text, 0x00010000)
    text = replace_once(
        text,
        "\n  # ---- SPLN_TagBase+ (0x00020000)",
        f"\n  VERT_Tangent:\n    base: VERT_TagBase\n    offset: {offset}\n    value: 0x{0x00010000 + offset:08X}\n"
        '    doc: "tangent of the surface at the vertex"\n    fields:\n'
        '      - {name: tangent, type: COORFLOAT, count: 3}\n'
        "\n  # ---- SPLN_TagBase+ (0x00020000)",
    )
    listed = "           VERT_Position, VERT_Velocity"
    text = replace_once(text, f"{listed}]\n", f"{listed}, VERT_Tangent]\n")
    # a count widened, as the revision's struct says
    text = replace_once(
        text,
        '      - {name: NumColours, type: UWORD, doc: "number of components in colour model"}',
        '      - {name: NumColours, type: ULONG, doc: "number of components in colour model"}',
    )
    text = replace_once(text, "struct { UWORD NumColours;", "struct { ULONG NumColours;")
    # the revision's own text, which the items it changes cite (not beside the checkout: a drill has none)
    text = re.sub(r"^  source: ob3d-rev\d+\.txt$", "  source: ob3d-rev2.txt", text, count=1, flags=re.M)
    return text, rid


def broken(text: str) -> str:
    """A breaking revision: OBSV_Separation removed, HIER_Size's size a FLOAT."""
    block = re.search(r"^  OBSV_Separation:\n(?:    .*\n)+", text, re.M)
    if block is None:
        raise DrillError("revision_drill: OBSV_Separation is not in the schema")
    text = text.replace(block.group(0), "", 1)
    text = re.sub(r",\s*OBSV_Separation(?=[,\]])", "", text)
    return replace_once(
        text,
        "      - {name: size, type: COORFLOAT, count: 3, doc:",
        "      - {name: size, type: FLOAT, count: 3, doc:",
    )


def run(argv: list[str], cwd: Path, env: dict[str, str] | None = None) -> None:
    print("+", " ".join(argv), flush=True)
    subprocess.run(argv, cwd=cwd, check=True, env=env)


def failures(path: Path) -> set[str]:
    return {line.strip() for line in path.read_text().splitlines() if line.strip() and not line.startswith("#")}


def corpus_entries(clone: Path) -> set[str]:
    manifest = json.loads((clone / "conformance" / "corpus" / "MANIFEST.json").read_text())
    return {e["name"] for e in manifest["entries"]}


def changed_outside_outputs(clone: Path) -> list[str]:
    """Files the drill changed that are neither the schema nor regenerated output."""
    done = subprocess.run(["git", "status", "--porcelain", "--untracked-files=all"], cwd=clone, check=True,
                          capture_output=True, text=True)  # fmt: skip
    # what ob3d generate and ob3d refresh write: the code, the corpus and failure lists, the
    # docs' and README's tables, versions and examples, and the toolkit's pin of the codec
    outputs = ("schema/ob3d.yaml", "generated/", "conformance/corpus/", "conformance/examples/", "docs/", "README.md",
               "pyproject.toml")  # fmt: skip
    return [line[3:] for line in done.stdout.splitlines() if not line[3:].startswith(outputs)]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--keep", action="store_true", help="keep the scratch clone")
    ap.add_argument("--full", action="store_true", help="run all of scripts/test.sh, not only the fast tier")
    args = ap.parse_args()
    scratch = Path(tempfile.mkdtemp(prefix="ob3d-drill-"))
    clone = scratch / "main"
    try:
        run(["git", "clone", "--quiet", str(REPO), str(clone)], scratch)
        shared = REPO.parent / "shared"
        if shared.is_dir():
            (scratch / "shared").symlink_to(shared)
        schema = clone / "schema" / "ob3d.yaml"
        text, rid = revised(schema.read_text(encoding="utf-8"))
        schema.write_text(text, encoding="utf-8")
        # a virtual environment of its own, so the drill's editable installs
        # do not replace the checkout's (it sees the packages installed here)
        venv = scratch / "venv"
        run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], scratch)
        env = {**os.environ, "PATH": f"{venv / 'bin'}{os.pathsep}{os.environ['PATH']}", "VIRTUAL_ENV": str(venv)}
        bpy = REPO / "build" / "bpy" / "bin" / "python"
        if bpy.exists() and "OB3D_BPY" not in env:  # Blender as a module: the checkout's, not 400 MB again
            env["OB3D_BPY"] = str(bpy)
        node = REPO / "build" / "node"
        if node.is_dir():  # the npm packages setup.sh installs: the checkout's, not installed again
            (clone / "build").mkdir()
            (clone / "build" / "node").symlink_to(node)
        env.pop("PYTHONPATH", None)
        env_src = {**env, "PYTHONPATH": str(clone / "generator")}
        run([sys.executable, "-m", "ob3dtools.cli", "schema", "bump", "schema/ob3d.yaml", "--revision",
             "--summary", SUMMARY, "--erratum", rid, "--date", "2027-01-01"], clone, env_src)  # fmt: skip
        run(["bash", "scripts/setup.sh"], clone, env)  # installs the clone, regenerates every target, builds
        diffed = subprocess.run(["ob3d", "schema", "diff", str(REPO / "schema" / "ob3d.yaml"), "schema/ob3d.yaml"],
                                cwd=clone, env=env, check=False)  # fmt: skip
        if diffed.returncode != 0:
            raise DrillError("revision_drill: ob3d schema diff refuses the revision's version")
        lists = {p: failures(p) for p in (clone / "conformance" / "examples").glob("*.failures")}
        entries = corpus_entries(clone)
        run(["ob3d", "refresh"], clone, env)  # the corpus, the example readers' failure lists, the docs' examples
        added_entries = corpus_entries(clone) - entries
        for path, before in lists.items():
            grown = sorted(n for n in failures(path) - before if n.split(".", 2)[-1] not in added_entries)
            if grown:
                raise DrillError(f"revision_drill: {path.name} gained entries the revision did not add: {grown}")
        run(["bash", "scripts/test.sh"] if args.full else ["bash", "scripts/test.sh", "--fast"], clone, env)
        run(["ob3d", "conformance", "--codec", "all"], clone, env)
        stray = changed_outside_outputs(clone)
        if stray:
            raise DrillError(f"revision_drill: the workflow changed files it should not: {', '.join(stray)}")
        print("the revision went from schema edit to green tests with no hand edit", flush=True)
        return 0
    finally:
        if args.keep:
            print(f"kept {clone}")
        else:
            shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
