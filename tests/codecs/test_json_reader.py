"""The JSON reader of every codec's encode path: each disagreement or crash
found by adversarial testing (issue 18), named after its bug, and each row of
docs/ob3d-json.md "Reading".  Expected lines are worked out here from the
bytes and the documented rules, not taken from a codec."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from agreement import BUILT, encode_answer, file_answer, form, pref, run_ob3d, same_everywhere
from conftest import REPO
from ob3d_conformance.properties import Codecs

# ---------------------------------------------------------------- 2


def test_c_does_not_cut_long_error_lines(codecs: Codecs) -> None:
    """C kept 199 characters of a message; every codec now quotes at most 32
    bytes of input (as \\xNN outside 0x20..0x7E), so no line outgrows a buffer."""
    data = form(pref(b"COORFLOAT=" + b"\xe9" * 100 + b"\n"))
    line = file_answer(codecs, data)
    text_at = 12 + 8 + 6  # FORM header, PREF header, preflines and prefsize: the line's first byte
    shown = "\\xe9" * 32 + "..."
    assert line == (
        f"bad-pref at offset {text_at}: COORFLOAT={shown} is not one of IEEESINGLE, IEEEDOUBLE, IEEEEXTENDED, "
        "CHARSTRING (R6) (/pref)"
    )
    assert len(line) > 199


def test_a_long_json_tag_name_is_quoted_alike(codecs: Codecs) -> None:
    name = "T" * 300
    text = json.dumps({"format": "OB3D-JSON/1", "chunks": [{"id": "VERT", "records": [{"tags": [{"tag": name}]}]}]})
    assert encode_answer(codecs, text.encode()) == (
        f"bad-model at /chunks/0/records/0/tags/0: tag '{'T' * 32}...' is not defined by the schema"
    )


# ---------------------------------------------------------------- 3


def test_deeply_nested_json_is_an_error_not_a_traceback(codecs: Codecs) -> None:
    # the 65th open bracket is the first one past the limit of 64
    assert encode_answer(codecs, b"[" * 1000) == "bad-model at /: not JSON: nesting too deep at byte 64"
    import ob3d

    with pytest.raises(ob3d.BadModelError):
        ob3d.from_json("[" * 100000)


def test_deep_json_inside_a_valid_document_is_found_first(codecs: Codecs) -> None:
    """The fast reader does not count depth; the problem met first is still the depth."""
    deep = "[" * 70 + "]" * 70
    text = '{"format":"OB3D-JSON/1","chunks":[' + deep + "]}"
    at = [i for i, c in enumerate(text) if c in "[{"][64]  # the 65th bracket opened (none closes before it)
    assert encode_answer(codecs, text.encode()) == f"bad-model at /: not JSON: nesting too deep at byte {at}"


# ---------------------------------------------------------------- 4


def test_json_that_is_not_utf8_is_refused_alike(codecs: Codecs, tmp_path: Path) -> None:
    text = b'{"format":"OB3D-JSON/1","chunks":[{"id":"Z\xffZZ","raw":""}]}'
    at = text.index(b"\xff")
    line = encode_answer(codecs, text)
    assert line == f"bad-model at /: not JSON: bad UTF-8 at byte {at}"
    src = tmp_path / "bad.json"
    src.write_bytes(text)
    for codec in BUILT:
        done = run_ob3d("encode", str(src), "-o", str(tmp_path / "out.ob3d"), "--codec", codec)
        assert (done.returncode, done.stderr.strip()) == (1, line), codec
        assert not (tmp_path / "out.ob3d").exists()


# ---------------------------------------------------------------- 5


@pytest.mark.parametrize("where", ["parent", "format", "chunks"])
def test_duplicate_json_keys_are_refused_by_every_codec(codecs: Codecs, where: str) -> None:
    parent = '{"tag":"OB3D_Parent","parent":1,"parent":2}'
    chunks = '[{"id":"HIER","records":[{"tags":[' + parent.replace(',"parent":2', "") + "]}]}]"
    if where == "parent":
        text = '{"format":"OB3D-JSON/1","chunks":' + chunks.replace('"parent":1', '"parent":1,"parent":2') + "}"
        at = text.index('"parent"', text.index('"parent":1') + 1)
    elif where == "format":
        text = '{"format":"OB3D-JSON/1","format":"OB3D-JSON/1","chunks":' + chunks + "}"
        at = text.index('"format"', 2)
    else:
        text = '{"format":"OB3D-JSON/1","chunks":[],"chunks":' + chunks + "}"
        at = text.index('"chunks"', text.index('"chunks"') + 1)
    assert encode_answer(codecs, text.encode()) == f"bad-model at /: not JSON: a duplicate key at byte {at}"


# ---------------------------------------------------------------- 6


def test_leading_zeros_are_not_json(codecs: Codecs) -> None:
    text = (
        '{"format":"OB3D-JSON/1","chunks":[{"id":"HIER","records":[{"tags":[{"tag":"OB3D_Parent","parent":007}]}]}]}'
    )
    at = text.index("007")
    line = f"bad-model at /: not JSON: a number with a leading zero at byte {at}"
    assert encode_answer(codecs, text.encode()) == line
    # 0 itself and -0 are integers
    ok = same_everywhere(codecs, "encode", text.replace("007", "-0").encode())
    assert ok.status == "ok"



# ---------------------------------------------------------------- 8


def test_a_name_too_long_for_its_length_field_names_the_name(codecs: Codecs) -> None:
    """Python named namelen, a field that never appears in OB3D-JSON."""
    record = {"tags": [{"tag": "OB3D_Name", "name": "x" * 70000}]}
    doc = {"format": "OB3D-JSON/1", "chunks": [{"id": "HIER", "records": [record]}]}
    assert encode_answer(codecs, json.dumps(doc).encode()) == (
        "bad-model at /chunks/0/records/0/tags/0/name: too long for its UWORD length"
    )


def test_records_that_are_not_a_list_are_reported_at_records(codecs: Codecs) -> None:
    text = b'{"format":"OB3D-JSON/1","chunks":[{"id":"VERT","records":null}]}'
    assert encode_answer(codecs, text) == "bad-model at /chunks/0/records: expected a list"


def test_empty_input_is_an_unexpected_end(codecs: Codecs) -> None:
    assert encode_answer(codecs, b"") == "bad-model at /: not JSON: an unexpected end at byte 0"
    assert encode_answer(codecs, b" \n") == "bad-model at /: not JSON: an unexpected end at byte 2"


@pytest.mark.parametrize("tail", ["\\u00", "\\u0", "\\", "\\u00e"])
def test_an_unfinished_escape_is_an_unterminated_string(codecs: Codecs, tail: str) -> None:
    text = ('{"format":"OB3D-JSON/1","chunks":[{"id":"ZZZZ","raw":"' + tail).encode()
    assert encode_answer(codecs, text) == f"bad-model at /: not JSON: an unterminated string at byte {len(text)}"


def test_a_bad_escape_is_reported_at_its_backslash(codecs: Codecs) -> None:
    cases = (
        ("\\x41", "a bad escape"),
        ("\\u00g1", "a bad \\u escape"),
        ("\\u0100", "a character outside ISO-8859-1 (R9)"),
    )
    for escape, what in cases:
        text = '{"format":"OB3D-JSON/1","chunks":[{"id":"ZZZZ","raw":"' + escape + '"}]}'
        at = text.index(escape)
        assert encode_answer(codecs, text.encode()) == f"bad-model at /: not JSON: {what} at byte {at}"


# ---------------------------------------------------------------- 9


def test_a_utf8_byte_order_mark_is_refused_everywhere(codecs: Codecs) -> None:
    text = b'\xef\xbb\xbf{"format":"OB3D-JSON/1","chunks":[]}'
    line = "bad-model at /: not JSON: an unexpected character at byte 0"
    assert encode_answer(codecs, text) == line
    import ob3d

    for given in (text, text.decode("utf-8")):
        with pytest.raises(ob3d.BadModelError) as caught:
            ob3d.from_json(given)
        assert str(caught.value) == line


def test_a_raw_chunk_with_a_bad_id_and_bad_raw_names_the_id_first(codecs: Codecs) -> None:
    """Found by ob3d fuzz: Python checked raw's hex before the ID's length."""
    text = b'{"format":"OB3D-JSON/1","chunks":[{"id":"ZZZZZ","raw":"["}]}'
    assert encode_answer(codecs, text) == "bad-model at /chunks/0/id: a chunk ID is four characters"



# ---------------------------------------------------------------- the documented reader

# One text for each row of docs/ob3d-json.md "Reading", with where its byte
# offset points by the rule the row states.
READER_CASES = {
    "an unexpected end": (b'{"a":', 5),
    "an unexpected character": (b"[1,]", 3),
    "text after the value": (b"{} x", 3),
    "an object key that is not a string": (b"{1:2}", 1),
    "a missing ':'": (b'{"a" 1}', 5),
    "a missing ',' or '}'": (b'{"a":1 "b":2}', 7),
    "a missing ',' or ']'": (b"[1 2]", 3),
    "a duplicate key": (b'{"a":1,"a":2}', 7),
    "nesting too deep": (b"[" * 65, 64),
    "an unterminated string": (b'"abc', 4),
    "a bad escape": (b'"a\\qb"', 2),
    "a bad \\u escape": (b'"a\\u00g0"', 2),
    "a character outside ISO-8859-1 (R9)": (b'"\\u0100"', 1),
    "bad UTF-8": (b'"\xff"', 1),
    "a control character in a string": (b'"a\x01"', 2),
    "a bad number": (b"[-]", 1),
    "a number with a leading zero": (b"[007]", 1),
    "a non-integer number, which OB3D-JSON never holds": (b"[1.5]", 1),
    "an integer out of range": (b"[9223372036854775808]", 1),
}


def test_every_row_of_the_documented_reader_is_what_every_codec_says(codecs: Codecs) -> None:
    doc = (REPO / "docs" / "ob3d-json.md").read_text()
    reading = doc.split("## Reading", 1)[1].split("After the text is read", 1)[0]  # the reader's own table
    rows = [r.split("|")[1].strip() for r in reading.splitlines() if r.startswith("| `")]
    documented = [r.strip("`").replace("\\\\", "\\") for part in rows for r in part.split(" / ")]
    assert sorted(documented) == sorted(READER_CASES), "docs/ob3d-json.md and this table list other messages"
    for what, (text, at) in READER_CASES.items():
        assert encode_answer(codecs, text) == f"bad-model at /: not JSON: {what} at byte {at}", what


def test_the_protocol_example_of_the_conformance_guide_is_what_every_codec_says(codecs: Codecs) -> None:
    guide = (REPO / "docs" / "conformance.md").read_text()
    line = re.search(r"A 2-byte input\s+answers `F` with `([^`]+)`", guide)
    assert line, "the example moved"
    assert file_answer(codecs, b"FO") == line.group(1)
    empty = same_everywhere(codecs, "decode", b"FORM\0\0\0\x04OB3D")
    assert empty.text == '{"format":"OB3D-JSON/1","chunks":[]}\n' and len(empty.payload) + 1 == 0x26


def test_upper_case_hex_is_refused_by_every_codec(codecs: Codecs) -> None:
    text = (
        '{"format":"OB3D-JSON/1","chunks":[{"id":"VERT","records":[{"tags":'
        '[{"tag":"VERT_Position","position":["3F800000","3f800000","3f800000"]}]}]}]}'
    )
    assert encode_answer(codecs, text.encode()) == (
        "bad-model at /chunks/0/records/0/tags/0/position: expected 8 lower-case hex digits for ieee-single"
    )
    raw = b'{"format":"OB3D-JSON/1","chunks":[{"id":"ZZZZ","raw":"AB"}]}'
    assert encode_answer(codecs, raw) == "bad-model at /chunks/0/raw: raw is an even number of lower-case hex digits"
