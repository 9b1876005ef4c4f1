"""A schema that is not OB3D, taken the whole way (issue 19): schema check,
generate, build, then the differential properties over the Python, C and
Rust codecs generated for it and the oracle.  tests/data/crate_schema.yaml
has record and tag counts of one and two bytes, signed and 2-D fields,
every float encoding and state with and without a default; a file of it
built by hand here must decode to the text worked out by hand, in every
codec; and codecs generated wrong (a count width, a float variant) must be
caught by the properties."""

from __future__ import annotations

import json
import shutil
import struct
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest
from conftest import REPO, generated_tree, needs_build_tools, ob3d_cli
from ob3d_conformance.filebytes import chunk
from ob3d_conformance.generated import generated_codecs, run_generated
from ob3d_conformance.properties import run
from ob3dgen.schema.loader import load_schema
from ob3dgen.schema.model import Schema
from ob3dgen.targets.build import build, programs

SCHEMA = REPO / "tests" / "data" / "crate_schema.yaml"
needs_tools = needs_build_tools
ob3d = ob3d_cli


@pytest.fixture(scope="module")
def crate() -> Schema:
    return load_schema(SCHEMA, "tests/data/crate_schema.yaml")


@pytest.fixture(scope="module")
def tree(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    yield generated_tree(SCHEMA, tmp_path_factory.mktemp("crate"))


# A CRAT file typed from the schema's layouts: PREF (COORD as IEEEEXTENDED,
# LEVEL as UWORDINT), a BOXS chunk with a UWORD record count and UBYTE tag
# counts, a PATH chunk with a UBYTE record count, signed fields and UWORD tag
# counts.
PREF_TEXT = b"COORD=IEEEEXTENDED\nLEVEL=UWORDINT\n"
FILE = b"CRAT" + chunk(b"PREF", struct.pack(">HI", 2, len(PREF_TEXT)) + PREF_TEXT) + chunk(
    b"BOXS",
    struct.pack(">H", 1)  # NumBoxes, a UWORD
    + struct.pack(">B", 2)  # numtags, a UBYTE
    + struct.pack(">IH", 0x00010000, 3)  # BOX_Width 3
    + struct.pack(">I3i", 0x00010001, -1, 0, 70000),  # BOX_Offsets: ctx.width = 3 LONGs
) + chunk(
    b"PATH",
    struct.pack(">B", 1)  # NumPaths, a UBYTE
    + struct.pack(">Hh", 1, -2)  # kind CLOSED, depth -2
    + struct.pack(">H", 2)  # numtags, a UWORD
    + struct.pack(">IH", 0x00020000, 1) + bytes.fromhex("3fff00008000000000000000") * 3  # PATH_Points 1 point
    + struct.pack(">IH", 0x00020001, 65535),  # PATH_Weights: ctx.npts = 1 UWORDINT
)
FILE = b"FORM" + struct.pack(">I", len(FILE)) + FILE
ONE = '"3fff00008000000000000000"'
TEXT = (
    '{"format":"OB3D-JSON/1","chunks":[\n'
    '{"id":"PREF","Prefs":"COORD=IEEEEXTENDED\\nLEVEL=UWORDINT\\n"},\n'
    '{"id":"BOXS","records":[\n{"tags":[{"tag":"BOX_Width","width":3},'
    '{"tag":"BOX_Offsets","offsets":[-1,0,70000]}]}\n]},\n'
    '{"id":"PATH","records":[\n{"kind":1,"depth":-2,"tags":['
    '{"tag":"PATH_Points","points":[' + ",".join([ONE] * 3) + "]},"
    '{"tag":"PATH_Weights","weights":[65535]}]}\n]}\n]}\n'
)


@needs_tools
def test_a_hand_made_file_decodes_alike_in_every_generated_codec(tree: Path, crate: Schema) -> None:
    codecs = generated_codecs(tree, crate)
    try:
        for name, c in codecs.exact():
            dec = c.request("decode", FILE)
            assert (dec.status, dec.text) == ("ok", TEXT), name
            enc = c.request("encode", TEXT.encode())
            assert (enc.status, enc.payload) == ("ok", FILE), name
            # the UBYTE record count of PATH caps it at 255 records
            doc = json.loads(TEXT)
            doc["chunks"][2]["records"] *= 256
            too_many = c.request("encode", json.dumps(doc).encode())
            assert too_many.text == "bad-model at /chunks/2/records: 256 does not fit in 8 bits unsigned", name
    finally:
        for _, c in codecs.all():
            close = getattr(c, "close", None)
            if close:
                close()


# One UBYTE length, nummarks = 2, sizes three parallel arrays of PATH_Marks:
# "nummarks * 2" WORDs, nummarks ULONGs and a text of nummarks letters.
MARKS_FILE = b"CRAT" + chunk(
    b"PATH",
    struct.pack(">BHhH", 1, 0, 5, 1)  # NumPaths 1; kind OPEN, depth 5; numtags 1
    + struct.pack(">IB", 0x00020002, 2)  # PATH_Marks, nummarks 2
    + struct.pack(">4h2I", -1, 2, -3, 4, 7, 0xFFFFFFFF)
    + b"ab",
)
MARKS_FILE = b"FORM" + struct.pack(">I", len(MARKS_FILE)) + MARKS_FILE
MARKS_TEXT = (
    '{"format":"OB3D-JSON/1","chunks":[\n'
    '{"id":"PATH","records":[\n{"kind":0,"depth":5,"tags":['
    '{"tag":"PATH_Marks","at":[-1,2,-3,4],"codes":[7,4294967295],"letters":"ab"}]}\n]}\n]}\n'
)


@needs_tools
@pytest.mark.parametrize(
    ("edit", "line"),
    [
        # the first array sets the length; each later one is checked against it
        (("codes", [7]), 'bad-model at /chunks/0/records/0/tags/0/codes: length must be 2 to match "at"'),
        (("letters", "abc"), 'bad-model at /chunks/0/records/0/tags/0/letters: length must be 2 to match "at"'),
        (("at", [1, 2]), 'bad-model at /chunks/0/records/0/tags/0/codes: length must be 1 to match "at"'),
        (("at", [1, 2, 3]), "bad-model at /chunks/0/records/0/tags/0/at: length must be a multiple of 2"),
    ],
)
def test_one_length_sizes_parallel_arrays_alike_in_every_codec(
    tree: Path, crate: Schema, edit: tuple[str, object], line: str
) -> None:
    codecs = generated_codecs(tree, crate)
    try:
        for name, c in codecs.exact():
            dec = c.request("decode", MARKS_FILE)
            assert (dec.status, dec.text) == ("ok", MARKS_TEXT), name
            enc = c.request("encode", MARKS_TEXT.encode())
            assert (enc.status, enc.payload) == ("ok", MARKS_FILE), name
            doc = json.loads(MARKS_TEXT)
            doc["chunks"][0]["records"][0]["tags"][0][edit[0]] = edit[1]
            bad = c.request("encode", json.dumps(doc).encode())
            assert (bad.status, bad.text) == ("failure", line), name
    finally:
        for _, c in codecs.all():
            close = getattr(c, "close", None)
            if close:
                close()


@needs_tools
def test_the_streaming_writers_keep_narrow_counts(tree: Path, tmp_path: Path) -> None:
    """Stream the hand-made file through each codec's streaming decoder and
    encoder, to a file (counts patched at their width) and to a pipe (declared)."""
    src = tmp_path / "in.crat"
    src.write_bytes(FILE)
    for name, program in programs(tree).items():
        out = tmp_path / f"{name}.crat"
        subprocess.run([str(program), "restream", str(src), str(out)], check=True)
        assert out.read_bytes() == FILE, name
        piped = subprocess.run([str(program), "restream", str(src), "-"], capture_output=True, check=True).stdout
        assert piped == FILE, name
    copy = (
        "import io, sys, ob3d\nout = io.BytesIO()\nob3d.copy(sys.argv[1], out)\n"
        "sys.stdout.buffer.write(out.getvalue())\n"
    )
    env = {"PYTHONPATH": str(tree / "python"), "PATH": "/usr/bin:/bin"}
    done = subprocess.run([sys.executable, "-c", copy, str(src)], capture_output=True, env=env, check=True)
    assert done.stdout == FILE


@needs_tools
def test_the_properties_pass_over_every_codec_generated_for_it(tree: Path) -> None:
    args = ("--generated", str(tree), "--schema", str(SCHEMA), "--codec", "all", "--examples", "150")
    done = ob3d("conformance", *args)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-2000:]
    assert "7 passed, 0 failed" in done.stdout, done.stdout


def broken_copy(tree: Path, dest: Path, rel: str, old: str, new: str) -> Path:
    """The tree with one generated file changed, as a wrong template would make it, rebuilt."""
    shutil.copytree(tree, dest, ignore=shutil.ignore_patterns("build"))
    path = dest / rel
    text = path.read_text()
    assert old in text, (rel, old)
    path.write_text(text.replace(old, new, 1))
    build(dest)
    return dest


@needs_tools
@pytest.mark.deep  # three minutes of building broken codecs: the properties' own check, not the codecs'
@pytest.mark.parametrize(
    ("rel", "old", "new"),
    [
        # the count width: BOXS's UWORD record count read as four bytes
        ("c/src/ob3d_codec.c", 'rd_count(r, 2u, &count, "/chunks/BOXS/', 'rd_count(r, 4u, &count, "/chunks/BOXS/'),
        # a float variant: PREF's IEEEEXTENDED taken for IEEEDOUBLE
        ("rust/src/codec.rs", '("IEEEEXTENDED", Encoding::M68kExtended)', '("IEEEEXTENDED", Encoding::IeeeDouble)'),
    ],
    ids=["count-width", "float-variant"],
)
def test_a_codec_generated_wrong_is_caught(
    tree: Path, crate: Schema, tmp_path: Path, rel: str, old: str, new: str, capsys: pytest.CaptureFixture[str]
) -> None:
    broken = broken_copy(tree, tmp_path / "broken", rel, old, new)
    name = rel.split("/")[0]
    codecs = generated_codecs(broken, crate, ("python", name))
    try:
        reports = run(crate, codecs, 400, stop_at_first=True, shrink=False)
    finally:
        for _, c in codecs.all():
            close = getattr(c, "close", None)
            if close:
                close()
    assert any(r.failure for r in reports), [(r.name, r.examples) for r in reports]
    assert run_generated is not None  # the CLI path is the same function (tested above)
