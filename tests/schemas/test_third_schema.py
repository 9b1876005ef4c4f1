"""A third schema, tests/data/kit_schema.yaml, taken the whole way like the
second (schema check, generate, build, the properties over every codec),
for the corners of the schema language that broke generated codecs before
they were fixed: each regression test is named after the bug it pins.

The hand-made file below is typed from the schema's layouts, and its text
worked out from docs/ob3d-json.md, not taken from a codec."""

from __future__ import annotations

import json
import struct
from collections.abc import Iterator
from pathlib import Path

import pytest
from conftest import REPO, generated_tree, needs_build_tools, ob3d_cli
from ob3d_conformance.filebytes import chunk
from ob3d_conformance.generated import generated_codecs
from ob3d_conformance.properties import Codecs
from ob3dgen.schema.loader import load_schema
from ob3dgen.schema.model import Schema

SCHEMA = REPO / "tests" / "data" / "kit_schema.yaml"
needs_tools = needs_build_tools
ob3d = ob3d_cli


@pytest.fixture(scope="module")
def kit() -> Schema:
    return load_schema(SCHEMA, "tests/data/kit_schema.yaml")


@pytest.fixture(scope="module")
def tree(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    """Generation itself is the first regression test: before the fixes the
    C emitter had no int8_t, the Rust crate did not parse (a variant named
    8svx) and the C header named a type ob3d_pref_chunk that this schema lacks."""
    # built with warnings as errors (no unused import, no redundant parentheses), and
    # the unit tests and examples generated into the tree for this schema run
    yield generated_tree(SCHEMA, tmp_path_factory.mktemp("kit"))


@pytest.fixture(scope="module")
def codecs(tree: Path, kit: Schema) -> Iterator[Codecs]:
    made = generated_codecs(tree, kit)
    yield made
    for _, c in made.all():
        close = getattr(c, "close", None)
        if close:
            close()


def charstring(text: bytes) -> bytes:
    return struct.pack(">H", len(text)) + text  # TEXTNUM: a UWORD length, then the digits


BODY = (
    b"8KT "
    + chunk(
        b"8SVX",
        struct.pack(">I", 1)  # NumThings, a ULONG
        + struct.pack(">BBb", 1, 5, -1)  # per 1, opts A|B, sel -1 (a BYTE)
        + charstring(b"1.5")
        + charstring(b"-2")  # vals: ctx.per * 2 = 2 REALs, per set by this record's own field
        + b"WXYZ"  # code: a text of fixed size 4
        + struct.pack(">I", 2)  # numtags, a ULONG
        + struct.pack(">IH", 0x00100000, 1)  # LANE_Count lanes 1
        + struct.pack(">I2bH", 0x00100001, -128, 127, 0),  # LANE_Data: ctx.lanes + 1 = 2 BYTEs, idx 0
    )
    + chunk(
        b"A-B ",
        struct.pack(">i", -7) + charstring(b"-0.5") + struct.pack(">BI", 1, 0x00100002),  # one LANE_Mark, no fields
    )
)
FILE = b"FORM" + struct.pack(">I", len(BODY)) + BODY
TEXT = (
    '{"format":"OB3D-JSON/1","chunks":[\n'
    '{"id":"8SVX","records":[\n'
    '{"per":1,"opts":5,"sel":-1,"vals":["1.5","-2"],"code":"WXYZ","tags":['
    '{"tag":"LANE_Count","lanes":1},{"tag":"LANE_Data","data":[-128,127],"idx":0}]}\n]},\n'
    '{"id":"A-B ","version":-7,"who":"-0.5","tags":[{"tag":"LANE_Mark"}]}\n'
    "]}\n"
)


@needs_tools
def test_signed_bytes_odd_chunk_ids_and_record_state_decode_alike(codecs: Codecs) -> None:
    assert len(FILE) % 2 == 0 and FILE[-1:] == b"\0"  # "A-B " has an odd body and its pad byte
    for name, c in codecs.exact():
        dec = c.request("decode", FILE)
        assert (dec.status, dec.text) == ("ok", TEXT), name
        enc = c.request("encode", TEXT.encode())
        assert (enc.status, enc.payload) == ("ok", FILE), name


@needs_tools
def test_the_oracle_reads_state_a_record_field_sets_for_a_later_field(codecs: Codecs) -> None:
    """The oracle once took the state a chunk field sets only for the tags
    after it, so `vals` (ctx.per * 2) read with the default per = 1."""
    oracle = dict(codecs.all())["oracle"]
    doc = json.loads(TEXT)
    doc["chunks"][0]["records"][0]["per"] = 2
    doc["chunks"][0]["records"][0]["vals"] = ["1", "2", "3", "4"]
    text = json.dumps(doc).encode()
    for name, c in codecs.exact():
        enc = c.request("encode", text)
        assert enc.status == "ok", (name, enc.text)
        assert oracle.request("decode", enc.payload).status == "ok"


@needs_tools
@pytest.mark.parametrize("code", ["WXY", "WXYZW"])
def test_a_fixed_size_text_of_another_length_is_refused_alike(codecs: Codecs, code: str) -> None:
    """Python once took the text for a list and failed with "a list is
    needed"; C and Rust wrote it whatever its length, a file no reader takes."""
    doc = json.loads(TEXT)
    doc["chunks"][0]["records"][0]["code"] = code
    line = f"bad-model at /chunks/0/records/0/code: holds {len(code)} elements where its size rule gives 4 (R18)"
    for name, c in codecs.exact():
        bad = c.request("encode", json.dumps(doc).encode())
        assert (bad.status, bad.text) == ("failure", line), name


@needs_tools
def test_the_properties_pass_over_every_codec_generated_for_it(tree: Path) -> None:
    args = ("--generated", str(tree), "--schema", str(SCHEMA), "--codec", "all", "--examples", "150")
    done = ob3d("conformance", *args)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-2000:]
    assert "7 passed, 0 failed" in done.stdout, done.stdout
