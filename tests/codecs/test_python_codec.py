"""The generated Python codec against hand-built files, the oracle and bad input."""

from __future__ import annotations

import copy
import json
import math
import random
import struct
import tracemalloc
import warnings
from pathlib import Path

import ob3d
import pytest
from conftest import SHARED, places, requires_shared
from ob3d.model import (
    AttrChunk,
    AttrColourSize,
    AttrDiffuse,
    AttrRecord,
    PrefChunk,
    VertChunk,
    VertPosition,
    VertRecord,
)
from ob3d_conformance import handmade as cases
from ob3d_conformance.filebytes import counted, f32, form, record, tag, u16, u32
from ob3d_conformance.oracle import Oracle, OracleError
from ob3d_conformance.spec_tables import TAGS as T

VALID = sorted(cases.VALID)
INVALID = sorted(cases.INVALID)


@pytest.fixture(scope="module")
def oracle(schema):  # type: ignore[no-untyped-def]
    return Oracle(schema)


@pytest.mark.parametrize("name", VALID)
def test_valid_file_decodes_to_its_expected_values(name: str) -> None:
    data, expected, _ = cases.VALID[name]
    assert json.loads(ob3d.to_json(ob3d.decode(data))) == expected


@pytest.mark.parametrize("name", VALID)
def test_valid_file_reencodes_byte_for_byte(name: str) -> None:
    data, _, _ = cases.VALID[name]
    assert ob3d.encode(ob3d.decode(data)) == data


@pytest.mark.parametrize("name", VALID)
def test_json_route_reproduces_the_bytes(name: str) -> None:
    data, _, _ = cases.VALID[name]
    text = ob3d.to_json(ob3d.decode(data))
    again = ob3d.from_json(text)
    assert ob3d.encode(again) == data
    assert ob3d.to_json(again) == text


@pytest.mark.parametrize("name", VALID)
def test_the_construct_oracle_agrees(name: str, oracle: Oracle) -> None:
    data, expected, _ = cases.VALID[name]
    assert oracle.decode(data) == expected
    assert oracle.encode(expected) == data


@pytest.mark.parametrize("name", INVALID)
def test_invalid_file_raises_its_category(name: str, oracle: Oracle) -> None:
    data, category, _ = cases.INVALID[name]
    with pytest.raises(ob3d.Ob3dError) as err:
        ob3d.decode(data)
    assert err.value.category == category, str(err.value)
    with pytest.raises(OracleError):
        oracle.decode(data)


def test_error_text_names_category_offset_and_schema_path() -> None:
    data, _, _ = cases.INVALID["unknown-tag"]
    with pytest.raises(ob3d.UnknownTagError) as err:
        ob3d.decode(data)
    # FORM header 12 + VERT header 8 + NumVERTs 4 + numtags 4 = the tag at 28.
    assert str(err.value) == (
        "unknown-tag at offset 28: tag 0x000b0003 in record 0 is not defined by the schema "
        "(R17) (/chunks/VERT/record/0)"
    )
    assert err.value.offset == 28


def test_cases_cover_every_chunk_and_every_tag() -> None:
    """Of the source's revision: the cases as written, a later revision's schema
    leaving out those it reads otherwise (handmade.LEFT_OUT)."""
    seen_chunks, seen_tags = set(), set()
    for _, expected, _ in cases.WRITTEN.values():
        for c in expected["chunks"]:
            seen_chunks.add(c["id"])
            for r in c.get("records", [c]):
                seen_tags.update(t["tag"] for t in r.get("tags", []))
    assert set(T) <= seen_tags
    assert {
        "PREF",
        "MACR",
        "SBAS",
        "TRGB",
        "VERT",
        "EDGE",
        "SPLN",
        "PRIM",
        "HIER",
        "ATTR",
        "TXTR",
        "BACK",
        "OBSV",
        "DISP",
    } <= seen_chunks
    assert {c for _, c, _ in cases.INVALID.values()} == {
        "truncated",
        "bad-size",
        "bad-form",
        "bad-pref",
        "unknown-tag",
        "count-mismatch",
        "leftover-bytes",
        "too-large",
    }


# ------------------------------------------------------------------ bad input is normal input


@pytest.mark.parametrize("name", VALID)
def test_every_truncation_is_an_error_never_a_crash(name: str) -> None:
    data, _, _ = cases.VALID[name]
    for cut in range(len(data)):
        with pytest.raises(ob3d.Ob3dError):
            ob3d.decode(data[:cut])


def test_bit_flips_give_errors_or_documents_never_crashes() -> None:
    rng = random.Random(1234)
    corpus = [cases.VALID[n][0] for n in VALID]
    outcomes = {"ok": 0, "error": 0}
    for _ in range(3000):
        data = bytearray(rng.choice(corpus))
        for _ in range(rng.randint(1, 3)):
            data[rng.randrange(len(data))] ^= 1 << rng.randrange(8)
        try:
            doc = ob3d.decode(bytes(data))
        except ob3d.Ob3dError:
            outcomes["error"] += 1
            continue
        outcomes["ok"] += 1
        # whatever decodes re-encodes to a file that decodes to the same document
        assert ob3d.decode(ob3d.encode(doc)) == doc
    assert outcomes["ok"] > 0 and outcomes["error"] > 0


def test_count_bomb_is_rejected_in_constant_memory() -> None:
    data, _, _ = cases.INVALID["count-bomb"]
    assert len(data) == 24
    tracemalloc.start()
    with pytest.raises(ob3d.TooLargeError):
        ob3d.decode(data)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert peak < 64 * 1024


def test_bombs_in_every_count_stay_within_a_small_multiple_of_the_input() -> None:
    for name in (
        "numtags-bomb",
        "cols-bomb",
        "numpts-bomb",
        "name-past-chunk",
        "charstring-past-chunk",
        "prefsize-past-chunk",
        "records-past-chunk",
    ):
        data, _, _ = cases.INVALID[name]
        tracemalloc.start()
        with pytest.raises(ob3d.TooLargeError):
            ob3d.decode(data)
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        assert peak < 64 * 1024, name


SAMPLES = sorted(
    p for p in (SHARED / "iff-samples").rglob("*") if p.is_file() and p.name not in ("MANIFEST.md", "COPYING")
)  # none without ../shared: the parametrized test then skips, saying its parameter set is empty


@pytest.mark.parametrize("path", SAMPLES, ids=[p.name for p in SAMPLES])
def test_real_iff_files_are_rejected_clearly(path: Path) -> None:
    data = path.read_bytes()
    with pytest.raises(ob3d.Ob3dError) as err:
        ob3d.decode(data)
    e = err.value
    assert e.category in ("bad-form", "truncated", "bad-size")
    form_type = data[8:12]
    shown = form_type.decode() if all(0x20 <= b <= 0x7E for b in form_type) else "0x" + form_type.hex()
    if e.category == "bad-form" and len(data) >= 12 and data[:4] == b"FORM":
        assert str(e).startswith(f"bad-form at offset 8: not an OB3D file: FORM {shown}")
    elif e.category == "bad-form" and data[:4] in (b"CAT ", b"LIST", b"FOR4"):
        assert f"not an OB3D file: it starts with {data[:4].decode()} " in str(e)


@requires_shared
def test_lwo2_is_named_in_the_message() -> None:
    data = (SHARED / "iff-samples" / "lightwave" / "LWO2_boxuv.lwo").read_bytes()
    with pytest.raises(ob3d.BadFormError, match="not an OB3D file: FORM LWO2"):
        ob3d.decode(data)


# ------------------------------------------------------------------ lenient mode (R17)


def test_lenient_mode_keeps_an_undecodable_chunk_verbatim() -> None:
    vert = counted(b"VERT", record(tag(0x000B0003, u32(7))))
    attr = counted(b"ATTR", record(tag(T["ATTR_Opacity"], f32(1))))
    data = form(vert, attr)
    with pytest.warns(UserWarning, match="kept verbatim"):
        doc = ob3d.decode(data, strict=False)
    assert doc.chunks[0] == ob3d.RawChunk("VERT", vert[8:])
    assert isinstance(doc.chunks[1], AttrChunk)
    assert len(doc.warnings) == 1 and "0x000b0003" in doc.warnings[0]
    assert ob3d.encode(doc) == data
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert json.loads(ob3d.to_json(doc))["chunks"][0] == {"id": "VERT", "raw": vert[8:].hex()}


def test_lenient_mode_keeps_framing_and_pref_errors_fatal() -> None:
    for name in ("missing-pad", "second-pref", "pref-bad-variant"):
        with pytest.raises(ob3d.Ob3dError):
            ob3d.decode(cases.INVALID[name][0], strict=False)


# ------------------------------------------------------------------ the encoder


def _attr_doc(cols: int, n: int) -> ob3d.Document:
    return ob3d.Document([AttrChunk([AttrRecord([AttrColourSize(cols), AttrDiffuse([ob3d.IeeeSingle(0)] * n)])])])


def test_encoder_writes_counts_from_the_data() -> None:
    got = ob3d.encode(_attr_doc(2, 2))
    want = form(counted(b"ATTR", record(tag(T["ATTR_ColourSize"], u16(2)), tag(T["ATTR_Diffuse"], f32(0, 0)))))
    assert got == want


def test_encoder_rejects_arrays_that_disagree_with_their_context() -> None:
    with pytest.raises(ob3d.BadModelError) as err:
        ob3d.encode(_attr_doc(2, 3))
    assert str(err.value) == (
        "bad-model at /chunks/0/records/0/tags/1/diffuse: holds 3 elements where its size rule gives 2 (R18)"
    )


@pytest.mark.parametrize(
    "doc,where",
    [
        (
            ob3d.Document([VertChunk([VertRecord([VertPosition([ob3d.IeeeDouble(0)] * 3)])])]),
            "/chunks/0/records/0/tags/0/position",
        ),
        (
            ob3d.Document([VertChunk([VertRecord([VertPosition([ob3d.IeeeSingle(0)] * 2)])])]),
            "/chunks/0/records/0/tags/0/position",
        ),
        (ob3d.Document([PrefChunk("A=1\n"), PrefChunk("B=2\n")]), "/chunks/1"),
        (ob3d.Document([PrefChunk("COORFLOAT=HALF\n")]), "/chunks/0/Prefs"),
        (ob3d.Document([PrefChunk("no newline")]), "/chunks/0/Prefs"),
        (ob3d.Document([AttrChunk([AttrRecord([AttrColourSize(70000)])])]), "/chunks/0/records/0/tags/0/cols"),
        (ob3d.Document([ob3d.RawChunk("TOOLONG", b"")]), "/chunks/0/id"),
        (ob3d.Document([VertChunk([VertRecord(["not a tag"])])]), "/chunks/0/records/0/tags/0"),  # type: ignore[list-item]
    ],
)
def test_encoder_rejects_models_it_cannot_write(doc: ob3d.Document, where: str) -> None:
    with pytest.raises(ob3d.BadModelError) as err:
        ob3d.encode(doc)
    assert err.value.where == where, str(err.value)


def test_from_json_rejects_bad_text_with_its_path() -> None:
    text = ob3d.to_json(ob3d.decode(cases.VALID["pref-doubles"][0]))
    bad = text.replace('"3ff0000000000000"', '"3ff00000"')
    with pytest.raises(ob3d.BadModelError) as err:
        ob3d.from_json(bad)
    assert err.value.where == "/chunks/1/records/0/tags/0/position"
    with pytest.raises(ob3d.BadModelError):
        ob3d.from_json('{"format":"OB3D-JSON/1","chunks":[{"id":"VERT","records":[],"extra":1}]}')
    with pytest.raises(ob3d.BadModelError):
        ob3d.from_json("not json")


# ------------------------------------------------------------------ float conveniences (R7, R8)


def test_float_values_keep_bits_and_offer_numbers() -> None:
    assert ob3d.IeeeSingle(0x3F800000).value == 1.0
    assert math.copysign(1, ob3d.IeeeDouble(0x8000000000000000).value) == -1
    assert ob3d.IeeeExtended(0x3FFF_0000_8000000000000000).value == 1.0
    assert ob3d.IeeeExtended(0x3FFF_1234_8000000000000000).value == 1.0  # spare bits ignored on input
    assert ob3d.IeeeExtended(0x3FFF_0000_4000000000000000).value == 0.5  # unnormal
    assert ob3d.IeeeExtended(0x4000_0000_C000000000000000).value == 3.0
    assert ob3d.IeeeExtended(0x7FFF_0000_0000000000000000).value == math.inf
    assert math.isnan(ob3d.IeeeExtended(0x7FFF_0000_C000000000000001).value)
    # 68881 denormals scale by 2**-16383: the smallest is 2**-16446, far below any double.
    assert ob3d.IeeeExtended(1).value == 0.0
    # the largest double survives the trip through the extended format exactly
    big = struct.unpack(">d", b"\x7f\xef\xff\xff\xff\xff\xff\xff")[0]
    assert ob3d.IeeeExtended.from_float(big).value == big
    assert ob3d.IeeeExtended.from_float(5e-324).value == 5e-324
    assert ob3d.CharString("-1.5e3").value == -1500.0
    assert ob3d.CharString("abc").value is None
    assert ob3d.UInt8(51).divided(255) == 0.2


def test_settings_divisors_come_from_pref() -> None:
    doc = ob3d.decode(cases.VALID["attfloat-ubyte"][0])
    settings = ob3d.settings_of(doc)
    assert settings.attfloat.variant == "UBYTE"
    assert settings.divisor("ATTFLOAT") == 255.0
    assert settings.divisor("TIMEFLOAT") == 1.0


# ---------------------------------------------------------------- models broken through the API


def test_a_model_broken_through_the_api_is_a_bad_model_error_never_a_type_error() -> None:
    """Seen in stop 25: `doc.chunks = 5`, or an int where a point list or a text
    belongs, raised TypeError (from iterating the chunks, or from len() of the
    array a length field counts) instead of BadModelError, in about one in ten
    random corruptions of the corpus."""
    from ob3d_conformance import corpus

    def line(doc: ob3d.Document, pure: bool) -> str:
        with pytest.raises(ob3d.BadModelError) as err:
            ob3d.encode(doc, pure=pure)
        return str(err.value)

    mesh = ob3d.decode(form(counted(b"PRIM", record(tag(T["PRIM_Points"], u32(3) + u32(0) + u32(1) + u32(2))))))
    for pure in (True, False):
        broken = copy.deepcopy(mesh)
        broken.chunks = 5  # type: ignore[assignment]
        assert line(broken, pure) == "bad-model at /chunks: chunks must be a list"
        for wrong, kind in ((5, "int"), ("abc", "str"), (None, "NoneType")):
            broken = copy.deepcopy(mesh)
            broken.chunks[0].records[0].tags[0].points = wrong  # type: ignore[union-attr]
            want = f"bad-model at /chunks/0/records/0/tags/0/points: a list is needed, not {kind}"
            assert line(broken, pure) == want

    rng = random.Random(25)
    docs = [ob3d.decode(e.input_path.read_bytes()) for e in corpus.load() if e.kind == "valid"]
    wrongs: list[object] = [5, "x", None, 1.5, [1], [None], b"ab", (1, 2), {"a": 1}, -1, 2**40, True, object()]
    outcomes = {"encoded": 0, "bad-model": 0}
    for _ in range(1500):
        doc = copy.deepcopy(rng.choice(docs))
        found = places(doc)
        if not found:
            continue
        where, key = rng.choice(found)
        if isinstance(key, int):
            where[key] = rng.choice(wrongs)
        else:
            setattr(where, key, rng.choice(wrongs))
        try:
            ob3d.encode(doc, pure=rng.random() < 0.5)
            outcomes["encoded"] += 1
        except ob3d.BadModelError:
            outcomes["bad-model"] += 1
    assert outcomes["bad-model"] > 1000, outcomes
