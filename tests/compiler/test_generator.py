"""The generator: deterministic output, the staleness check, and schema edits
that reach the generated codec with no other change."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from conftest import REPO
from ob3d_conformance.filebytes import counted, f32, form, record, tag, u16
from ob3dgen import generate
from ob3dgen.schema.loader import load_schema
from ob3dgen.schema.model import Schema
from revising import free_tag


def run(*args: str, cwd: Path = REPO) -> subprocess.CompletedProcess[str]:
    return subprocess.run(list(args), capture_output=True, text=True, cwd=cwd)


def test_output_is_deterministic_and_carries_a_clean_header(schema: Schema) -> None:
    first = generate.render(schema, generate.emitters())
    second = generate.render(schema, generate.emitters())
    assert first == second
    for rel, text in first.items():
        if rel.suffix == ".py":
            head = f"# Generated from schema/ob3d.yaml, schema version {schema.info.version}, by ob3d generate v"
            assert text.startswith(head), rel
        assert str(REPO) not in text, rel


def test_generate_check_passes_on_the_committed_tree() -> None:
    result = run("ob3d", "generate", "--check")
    assert result.returncode == 0, result.stderr


def test_generate_check_lists_stale_missing_and_unexpected_files(tmp_path: Path) -> None:
    out = tmp_path / "generated"
    shutil.copytree(REPO / "generated", out, ignore=shutil.ignore_patterns("__pycache__"))
    assert run("ob3d", "generate", "--check", "--out", str(out)).returncode == 0
    (out / "python" / "ob3d" / "model.py").write_text("# edited by hand\n")
    (out / "python" / "ob3d" / "schema.py").unlink()
    (out / "python" / "ob3d" / "stray.py").write_text("")
    result = run("ob3d", "generate", "--check", "--out", str(out))
    assert result.returncode == 1
    assert "stale: python/ob3d/model.py" in result.stderr
    assert "missing: python/ob3d/schema.py" in result.stderr
    assert "unexpected: python/ob3d/stray.py" in result.stderr
    # regenerating repairs the two it wrote, and writes only what changed; a file it never
    # wrote (none of its manifest's) it names and leaves, so --check names it until it goes
    fixed = run("ob3d", "generate", "--out", str(out))
    assert "2 of" in fixed.stdout and "left python/ob3d/stray.py as it is" in fixed.stderr
    assert (out / "python" / "ob3d" / "stray.py").exists()
    assert "unexpected: python/ob3d/stray.py" in run("ob3d", "generate", "--check", "--out", str(out)).stderr
    (out / "python" / "ob3d" / "stray.py").unlink()
    assert run("ob3d", "generate", "--check", "--out", str(out)).returncode == 0


OFFSET, FREE = free_tag(load_schema(REPO / "schema" / "ob3d.yaml", "schema/ob3d.yaml"), "VERT_TagBase")
NEW_TAG = textwrap.dedent(f"""\
      VERT_Colour:
        base: VERT_TagBase
        offset: {OFFSET}
        value: {FREE:#010x}
        doc: "a test-only tag: vertex colour components and a weight"
        fields:
          - {{name: rgb, type: ATTFLOAT, count: ctx.cols}}
          - {{name: weight, type: UWORD}}
    """)


def _schema_with_new_tag(tmp_path: Path) -> Path:
    text = (REPO / "schema" / "ob3d.yaml").read_text()
    anchor = "  # ---- SPLN_TagBase+ (0x00020000)"
    assert anchor in text
    text = text.replace(anchor, textwrap.indent(NEW_TAG, "  ") + anchor, 1)
    text = text.replace(
        "           VERT_Position, VERT_Velocity]", "           VERT_Position, VERT_Velocity, VERT_Colour]"
    )
    path = tmp_path / "ob3d.yaml"
    path.write_text(text)
    return path


def test_a_tag_added_to_the_schema_reaches_the_python_codec(tmp_path: Path) -> None:
    schema = _schema_with_new_tag(tmp_path)
    out = tmp_path / "gen"
    result = run("ob3d", "generate", "--schema", str(schema), "--out", str(out), "--target", "python")
    assert result.returncode == 0, result.stderr
    data = form(counted(b"VERT", record(tag(0x00080000, u16(2)), tag(FREE, f32(0.5, 1.0) + u16(7)))))
    probe = textwrap.dedent(f"""\
        import json, ob3d
        data = {data!r}
        doc = ob3d.decode(data)
        assert ob3d.encode(doc) == data
        assert ob3d.encode(ob3d.from_json(ob3d.to_json(doc))) == data
        print(json.dumps(json.loads(ob3d.to_json(doc))["chunks"][0]["records"][0]["tags"][1]))
        """)
    env = {**os.environ, "PYTHONPATH": str(out / "python")}
    ran = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert ran.returncode == 0, ran.stderr
    assert ran.stdout.strip() == '{"tag": "VERT_Colour", "rgb": ["3f000000", "3f800000"], "weight": 7}'
    # and the committed codec, which lacks the tag, rejects the file (R17)
    import ob3d

    with pytest.raises(ob3d.UnknownTagError):
        ob3d.decode(data)


def _wide_schema(tmp_path: Path, n: int) -> Path:
    """The minimal schema with ``n`` float kinds of long names, each with its
    PREF variable and a tag of a field of every kind: lists the templates write
    on one line grow with each."""
    text = (REPO / "tests" / "data" / "minimal_schema.yaml").read_text()
    kinds = [f"WIDEFLOATKIND{i:02}" for i in range(n)]
    text = text.replace(
        "float_kinds:\n",
        "float_kinds:\n" + "".join(f"  {k}: {{pref: {k}, variants: [IEEESINGLE], default: IEEESINGLE, doc: \"k\"}}\n"
                                     for k in kinds),
    )
    text = text.replace(
        "  variables:\n", "  variables:\n" + "".join(f"    {k}: {{float_kind: {k}, doc: \"v\"}}\n" for k in kinds)
    )
    fields = "".join(f"      - {{name: a_rather_long_field_name_{i:02}, type: {k}}}\n" for i, k in enumerate(kinds))
    text = text.replace("    tags: [X_Size, X_Colour]", "    tags: [X_Size, X_Colour, X_Wide]")
    text = text.rstrip("\n") + (
        "\n  X_Wide:\n    base: X_TagBase\n    offset: 2\n    value: 0x00010002\n"
        f"    doc: \"one field of each kind\"\n    fields:\n{fields}"
    )
    path = tmp_path / "wide.yaml"
    path.write_text(text)
    return path


def test_generated_python_stays_lint_clean_however_many_kinds_and_fields(tmp_path: Path) -> None:
    """One more float kind once pushed a line of codec.py past 120 columns, and
    ruff stopped test.sh at generated/ (issue 29): the emitter breaks long lines."""
    out = tmp_path / "gen"
    made = run("ob3d", "generate", "--schema", str(_wide_schema(tmp_path, 12)), "--out", str(out), "--target", "python")
    assert made.returncode == 0, made.stderr
    longest = max(len(line) for f in (out / "python" / "ob3d").glob("*.py") for line in f.read_text().splitlines())
    assert longest <= 120
    linted = run(sys.executable, "-m", "ruff", "check", "ob3d", cwd=out / "python")  # its pyproject's rules
    assert linted.returncode == 0, linted.stdout
    probe = "import ob3d; print(len(ob3d.Settings({}).encodings()))"
    env = {**os.environ, "PYTHONPATH": str(out / "python")}
    ran = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert ran.returncode == 0 and ran.stdout.strip() == "13", ran.stderr


def test_changing_a_doc_changes_only_generated_docs(tmp_path: Path, schema: Schema) -> None:
    text = (
        (REPO / "schema" / "ob3d.yaml")
        .read_text()
        .replace('doc: "diffuse colour components"', 'doc: "diffuse colour components, edited"')
    )
    path = tmp_path / "ob3d.yaml"
    path.write_text(text)
    from ob3dgen.schema.loader import load_schema

    revised = load_schema(path, "schema/ob3d.yaml")
    edited = generate.render(revised, generate.emitters())
    base = generate.render(schema, generate.emitters())
    # the schema digest, which every target carries and every built program answers, changes
    # with the text; beside it, only docs do
    assert revised.digest != schema.digest
    digests = {str(k) for k in base if schema.digest in base[k]}
    assert digests == {"c/include/ob3d.h", "python/ob3d/schema.py", "rust/src/lib.rs", "ts/src/schema.ts"}
    changed = sorted(str(k) for k in base if base[k].replace(schema.digest, revised.digest) != edited[k])
    # the tag's comments in the C header, its docstrings in the Python model and TagId, its doc
    # comments on the Rust constant and type, and on the TypeScript interface and TagId; no code changes
    assert changed == ["c/include/ob3d.h", "python/ob3d/model.py", "python/ob3d/schema.py", "rust/src/consts.rs",
                       "rust/src/model.rs", "ts/src/model.ts", "ts/src/schema.ts"]


# Paths a build or a tool leaves in a tree, and paths that are ours: git's own
# reading of each tree's .gitignore (written from its target's record) is the
# independent check of the matcher ob3d generate --check uses.
LEFT_BY_TOOLS = [
    "rust/target/release/ob3d-rs", "rust/Cargo.lock", "rust/fuzz/Cargo.lock", "rust/fuzz/target/x",
    "rust/fuzz/artifacts/fuzz_decode/crash-1", "rust/fuzz/corpus/fuzz_decode/a", "ts/node_modules/typescript/x.js",
    "ts/dist/index.js", "ts/package-lock.json", "ts/ob3d-1.38.0.tgz", "python/ob3d.egg-info/PKG-INFO",
    "python/ob3d/_accel.cpython-311-x86_64-linux-gnu.so", "python/ob3d/_accel.so.partial",
]  # fmt: skip
OURS = ["rust/src/target.rs", "rust/fuzz/fuzz_targets/fuzz_decode.rs", "ts/src/dist.ts", "python/ob3d/codec.py",
        "python/ob3d/sub/_accel.so", "c/src/ob3d_codec.c"]  # fmt: skip


@pytest.mark.skipif(not (REPO / ".git").exists() or shutil.which("git") is None, reason="git reads .gitignore")
def test_each_trees_gitignore_ignores_what_its_tools_leave_and_nothing_of_ours() -> None:
    paths = [f"generated/{p}" for p in LEFT_BY_TOOLS + OURS]
    done = subprocess.run(["git", "check-ignore", "--no-index", *paths], cwd=REPO, capture_output=True, text=True)
    by_git = set(done.stdout.split())
    assert by_git == {f"generated/{p}" for p in LEFT_BY_TOOLS}
    ours = {p for p in LEFT_BY_TOOLS + OURS if generate._ignored(Path(p))}
    assert ours == set(LEFT_BY_TOOLS)
