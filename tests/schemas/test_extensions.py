"""Extension schemas: located collisions, and base + extension codecs generated
in one command that round-trip the extension's tags identically in Python, C,
Rust and the oracle, while the base codecs reject them (strict) or keep
their chunk verbatim (lenient)."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import ob3d
import pytest
from conftest import REPO
from ob3d_conformance.filebytes import counted, f32, form, pref, record, tag, text, u16, u32
from ob3d_conformance.oracle import Oracle
from ob3d_conformance.properties import Codecs, run
from ob3d_conformance.protocol import InProcess, Testee
from ob3d_conformance.testee import oracle_handler
from ob3dgen.schema.loader import SchemaError, load_schema
from ob3dgen.schema.model import Schema
from ob3dgen.targets.python.build import build_accel, can_build

EXAMPLE = REPO / "examples" / "example-modeller.yaml"
BAD = REPO / "schema" / "invalid" / "extensions"
BASE = REPO / "schema" / "ob3d.yaml"


def merged() -> Schema:
    return load_schema(BASE, "schema/ob3d.yaml", [EXAMPLE], ["examples/example-modeller.yaml"])


def test_the_example_extension_joins_the_base_schema() -> None:
    s = merged()
    ext_tags = {t.name: t for t in s.tags if t.extension}
    assert {n: hex(t.value) for n, t in ext_tags.items()} == {
        "EXMOD_Marker": "0xc0000",
        "EXMOD_Samples": "0xc0001",
        "EXMOD_Tint": "0xc0002",
        "EXMOD_Label": "0xc0003",
    }
    assert all(t.extension == "EXAMPLE-MODELLER" for t in ext_tags.values())
    assert "EXMOD_Marker" in s.chunk("VERT").tags and "EXMD" in [c.name for c in s.chunks]
    assert s.source_name == "schema/ob3d.yaml + examples/example-modeller.yaml"
    # an extension may bring its own enums and flag sets
    marker = next(e for e in s.enums if e.name == "EXMOD_MarkerFlags")
    assert marker.kind == "flags"
    assert [(v.name, v.value) for v in marker.values] == [("EXMOD_SHOWN", 1), ("EXMOD_LOCKED", 2)]
    assert ext_tags["EXMOD_Marker"].fields[1].flags == "EXMOD_MarkerFlags"


@pytest.mark.parametrize(
    "name", ["range-outside-reserved", "redefines-base-tag", "value-outside-own-range", "overlaps-another"]
)
def test_collisions_are_located_schema_errors(name: str) -> None:
    path = BAD / f"{name}.yaml"
    expect = re.search(r"^# expect: (.*)$", path.read_text(), re.M)
    assert expect
    files = [BAD / "_ok.yaml", path] if name == "overlaps-another" else [path]
    with pytest.raises(SchemaError) as err:
        load_schema(BASE, "schema/ob3d.yaml", files, [f"schema/invalid/extensions/{f.name}" for f in files])
    assert str(err.value.issues[0]) == expect.group(1)


def test_generate_with_an_extension_needs_an_out_directory() -> None:
    done = subprocess.run(["ob3d", "generate", "--extension", str(EXAMPLE)], capture_output=True, text=True)
    assert done.returncode == 2 and "--out" in done.stderr


@pytest.fixture(scope="module")
def built(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("ext")
    done = subprocess.run(
        ["ob3d", "generate", "--extension", str(EXAMPLE), "--out", str(out)], capture_output=True, text=True, cwd=REPO
    )
    assert done.returncode == 0, done.stderr
    c = subprocess.run(
        ["cmake", "-S", str(out / "c"), "-B", str(out / "c-build"), "-DCMAKE_BUILD_TYPE=Release"],
        capture_output=True,
        text=True,
    )
    assert c.returncode == 0, c.stderr
    c = subprocess.run(["cmake", "--build", str(out / "c-build")], capture_output=True, text=True)
    assert c.returncode == 0, c.stdout + c.stderr
    r = subprocess.run(
        ["cargo", "build", "--quiet", "--release", "--target-dir", str(REPO / "build" / "rust-ext")],
        cwd=out / "rust",
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    if can_build() is None:  # the Python codec's accelerator, for the merged model
        build_accel(out / "python", out / "c")
    return out


def ext_file() -> bytes:
    """Every extension tag, in base chunks and in the extension's own chunk."""
    return form(
        pref("ATTFLOAT=UBYTE"),
        counted(
            b"VERT",
            record(tag(0x00010000, f32(1, 2, 3)), tag(0x000C0000, u32(7) + u16(1)), tag(0x000C0003, text("tip"))),
        ),
        counted(b"HIER", record(tag(0x000C0001, u16(2) + f32(0.5, 0.25)))),
        counted(b"ATTR", record(tag(0x00080000, u16(2)), tag(0x000C0002, bytes([10, 20])))),
        counted(b"EXMD", record(tag(0x000C0000, u32(1) + u16(0))), record()),
    )


def codecs_of(out: Path, schema: Schema) -> Codecs:
    env = {**os.environ, "PYTHONPATH": str(out / "python")}
    return Codecs(
        {
            "python": Testee([sys.executable, "-m", "ob3d_conformance.testee"], env=env),
            "c": Testee([str(out / "c-build" / "ob3d-c"), "serve"]),
            "rust": Testee([str(REPO / "build" / "rust-ext" / "release" / "ob3d-rs"), "serve"]),
            "oracle": InProcess(oracle_handler(schema)),
        },
        validity_only={"oracle"},
    )


def test_extension_tags_round_trip_identically_everywhere(built: Path) -> None:
    schema = merged()
    codecs = codecs_of(built, schema)
    data = ext_file()
    answers = {name: c.request("decode", data) for name, c in codecs.all()}
    texts = {name: a.text for name, a in answers.items() if name != "oracle"}
    assert all(a.status == "ok" for a in answers.values()), answers
    assert len(set(texts.values())) == 1
    doc = json.loads(texts["python"])
    assert doc["chunks"][1]["records"][0]["tags"][1] == {
        "tag": "EXMOD_Marker",
        "extension": "EXAMPLE-MODELLER",
        "id": 7,
        "flags": 1,
    }
    assert doc["chunks"][3]["records"][0]["tags"][1]["tint"] == [10, 20]
    assert json.loads(answers["oracle"].payload) == doc
    for name, c in codecs.all():
        back = c.request("encode", texts["python"].encode())
        assert back.status == "ok" and back.payload == data, name
    assert Oracle(schema).encode(doc) == data
    for _, c in codecs.all():
        if isinstance(c, Testee):
            c.close()


def test_the_properties_hold_over_base_plus_extension(built: Path) -> None:
    schema = merged()
    if can_build() is None:  # its Python codec runs with the accelerator built for the merged model
        probe = [sys.executable, "-c", "import ob3d; print(ob3d.ACCELERATED)"]
        env = {**os.environ, "PYTHONPATH": str(built / "python")}
        assert subprocess.run(probe, capture_output=True, text=True, env=env).stdout.strip() == "True"
    codecs = codecs_of(built, schema)
    try:
        reports = run(schema, codecs, examples=150)
    finally:
        for _, c in codecs.all():
            if isinstance(c, Testee):
                c.close()
    assert {r.name: r.failure for r in reports} == dict.fromkeys(
        ["roundtrip", "same-bytes", "same-json", "same-findings", "restream", "mutations", "json-mutations"]
    )


def test_base_codecs_reject_extension_tags_strictly_and_keep_them_leniently() -> None:
    data = ext_file()
    with pytest.raises(ob3d.UnknownTagError, match="0x000c0000"):
        ob3d.decode(data)
    with pytest.warns(UserWarning):
        doc = ob3d.decode(data, strict=False)
    kinds = [type(c).__name__ for c in doc.chunks]
    assert kinds == ["PrefChunk", "RawChunk", "RawChunk", "RawChunk", "RawChunk"]
    assert ob3d.encode(doc) == data
    for program in (REPO / "build" / "c" / "ob3d-c", REPO / "build" / "rust" / "release" / "ob3d-rs"):
        if not program.exists():
            continue
        strict = subprocess.run([str(program), "decode", "/dev/stdin"], input=data, capture_output=True)
        assert strict.returncode == 1 and strict.stderr.startswith(b"unknown-tag at offset ")


def test_the_reference_shows_the_extension(built: Path) -> None:
    page = (built / "docs" / "tag-EXMOD_Tint.html").read_text()
    assert "0x000C0002" in page and "ctx.cols" in page
    assert "EXMOD_Marker" in (built / "docs" / "values.html").read_text()


def test_the_base_generated_tree_is_untouched_by_extension_runs() -> None:
    assert shutil.which("ob3d")
    done = subprocess.run(["ob3d", "generate", "--check"], capture_output=True, text=True, cwd=REPO)
    assert done.returncode == 0, done.stderr
