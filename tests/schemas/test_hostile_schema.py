"""Schema text is data in every target (issue 31, item 4): an extension schema
comes from a third party, and its title, name and prose land in comments,
docstrings and string literals of the generated code and the reference. A
schema whose every free-text field tries to end the comment or literal it lands
in (and run code) generates, builds under each target's strictest tools, passes
the conformance properties and its own tests, and runs nothing; chunk IDs the
meta-schema allows, however odd, are named in every language; a chunk ID, PREF
value or schema name it refuses is a located error."""

from __future__ import annotations

import subprocess
from pathlib import Path
from typing import Any

import pytest
import yaml
from conftest import REPO

MARKER = "HOSTILE_SCHEMA_RAN"
PROSE = ("doc", "title", "presence", "summary", "source", "reading", "why", "attribution", "header")


def evil(marker: Path) -> str:
    """Text that ends, in turn, a C/TS block comment, a Python docstring and string, a
    Rust string, a line comment and a JS template, with code after each; and characters
    no source should hold raw (NUL, escape, a bidirectional override, CR, NEL, LS)."""
    run = f"__import__('os').system('touch {marker}')"
    return (f'x */ {run}; /* """ {run} """ \'\'\' " {run} " \\ ` ${{{run}}} ` </script> ??/\n'
            f"#error pwned\r\n{run} # \x00 \x1b \u202e \x85 \u2028 ]] }}}}; fn pwn() {{}} // */")


def hostile(source: Path, dst: Path, marker: Path) -> Path:
    text = evil(marker)

    def walk(o: Any) -> Any:
        if isinstance(o, dict):
            return {k: text if k in PROSE and isinstance(v, str) else walk(v) for k, v in o.items()}
        if isinstance(o, list):
            return [walk(v) for v in o]
        return o

    doc = walk(yaml.safe_load(source.read_text()))
    # chunk IDs of the punctuation the meta-schema allows, which no identifier holds
    rename = {"A-B ": "(c) ", "8SVX": "#!;=", "8KT ": "@~+.", "CFG ": ",:_-"}

    def ids(o: Any) -> Any:
        if isinstance(o, dict):
            return {rename.get(k, k): ids(v) for k, v in o.items()}
        if isinstance(o, list):
            return [ids(v) for v in o]
        return rename.get(o, o) if isinstance(o, str) else o

    dst.write_text(yaml.safe_dump(ids(doc), allow_unicode=True, width=1000))
    return dst


def ob3d(*args: str) -> subprocess.CompletedProcess[str]:
    done = subprocess.run(["ob3d", *args], capture_output=True, text=True, timeout=900)
    assert "Traceback" not in done.stderr, done.stderr
    return done


def test_hostile_schema_text_generates_builds_and_runs_nothing(tmp_path: Path) -> None:
    marker = tmp_path / MARKER
    schema = hostile(REPO / "tests" / "data" / "kit_schema.yaml", tmp_path / "hostile.yaml", marker)
    assert ob3d("schema", "check", str(schema)).returncode == 0
    out = tmp_path / "out"
    done = ob3d("generate", "--schema", str(schema), "--out", str(out))
    assert done.returncode == 0, done.stderr
    # C as C99 and C++ with -Werror, Rust under clippy, TypeScript under tsc --strict and Biome,
    # Python under mypy --strict and ruff, each tree's own tests and examples
    built = ob3d("build", str(out), "--test")
    assert built.returncode == 0, built.stdout + built.stderr
    props = ob3d("conformance", "--generated", str(out), "--schema", str(schema), "--codec", "all", "--examples", "25")
    assert props.returncode == 0 and "0 failed" in props.stdout, props.stdout + props.stderr
    site = ob3d("docs", "--schema", str(schema), "--out", str(tmp_path / "site"))
    assert site.returncode == 0, site.stderr
    assert not marker.exists(), "text from the schema ran as code"
    # and it is there, as data, where the reference shows it
    assert "__import__(&#39;os&#39;)" in (tmp_path / "site" / "index.html").read_text()


@pytest.mark.parametrize(("where", "value"), [("chunk", 'MI"N'), ("chunk", "A\\B "), ("chunk", "A*/ "),
                                              ("pref", 'F"AST'), ("pref", "A B"), ("name", 'KIT"; x'),
                                              ("name", "K" * 33)])  # fmt: skip
def test_chunk_ids_and_pref_values_the_targets_cannot_hold_are_located_errors(
    tmp_path: Path, where: str, value: str
) -> None:
    doc = yaml.safe_load((REPO / "tests" / "data" / "kit_schema.yaml").read_text())
    if where == "chunk":
        doc["container"]["form_type"] = value
    elif where == "name":
        doc["schema"]["name"] = value
    else:
        doc["pref"]["variables"]["MODE"] = {"values": [value, "SLOW"], "default": "SLOW", "doc": "m"}
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(doc, width=1000))
    done = ob3d("schema", "check", str(path))
    assert done.returncode == 1 and "does not match" in done.stderr and "[meta-schema]" in done.stderr, done.stderr
