"""Decode and encode corner files every codec must read and write alike
(issue 18's adversarial finds, named after their bugs).  Expected lines are
worked out here from the bytes and the spec, not taken from a codec."""

from __future__ import annotations

import json
import struct

from agreement import VERT_POSITION, chunk, encode_answer, file_answer, form, pref, same_everywhere
from ob3d_conformance.properties import Codecs

# ---------------------------------------------------------------- 1


def test_truncated_ieeeextended_array_is_reported_at_the_array(codecs: Codecs) -> None:
    """Python checked each 12-byte element, C and Rust the whole array."""
    p = pref(b"COORFLOAT=IEEEEXTENDED\n")
    one = bytes.fromhex("3fff00008000000000000000")
    vert = chunk(b"VERT", struct.pack(">III", 1, 1, VERT_POSITION) + (one * 3)[:30])
    data = form(p, vert)
    array_at = 12 + len(p) + 8 + 12  # FORM header, PREF, VERT header, count + numtags + tag value
    assert file_answer(codecs, data) == (
        f"truncated at offset {array_at}: 36 bytes needed, 30 left in the chunk (/tags/VERT_Position/fields/0)"
    )



def test_tag_lists_and_point_lists_either_side_of_what_rust_holds_in_place_decode_and_encode_alike(
    codecs: Codecs,
) -> None:
    """The Rust model holds a record's one tag and up to 11 point indices in
    place and moves longer lists to the heap (SmallList, SmallArray): 0, 1 and
    2 tags, and 0, 1, 11, 12 and 40 points, read and write as in every codec."""
    def points(n: int) -> bytes:  # PRIM_Points: numpts, then the indices 0..n-1
        return struct.pack(f">II{n}I", 0x00030000, n, *range(n))

    smoothing = struct.pack(">IH", 0x00030001, 1)  # PRIM_PolySmoothing PHONG
    records = [
        struct.pack(">I", 0),
        struct.pack(">I", 1) + points(0),
        struct.pack(">I", 1) + points(1),
        struct.pack(">I", 1) + points(11),
        struct.pack(">I", 1) + points(12),
        struct.pack(">I", 2) + points(40) + smoothing,
        struct.pack(">I", 2) + smoothing + points(11),
    ]
    data = form(chunk(b"PRIM", struct.pack(">I", len(records)) + b"".join(records)))
    decoded = same_everywhere(codecs, "decode", data)
    assert decoded.status == "ok"
    got = [[len(t.get("points", [])) for t in r["tags"]] for r in json.loads(decoded.text)["chunks"][0]["records"]]
    assert got == [[], [0], [1], [11], [12], [40, 0], [0, 11]]
    assert json.loads(decoded.text)["chunks"][0]["records"][5]["tags"][0]["points"] == list(range(40))
    encoded = same_everywhere(codecs, "encode", decoded.text.encode())
    assert encoded.status == "ok" and encoded.payload == data



def test_a_text_of_more_lines_than_its_count_holds_is_too_many_lines_alike(codecs: Codecs) -> None:
    """Python wrote an integer overflow at the line count, which OB3D-JSON does
    not hold; C and Rust said "too many lines" at the text (messages.yaml)."""
    doc = {"format": "OB3D-JSON/1", "chunks": [{"id": "PREF", "Prefs": "A=1\n" * 65536}]}  # preflines is a UWORD
    assert encode_answer(codecs, json.dumps(doc).encode()) == "bad-model at /chunks/0/Prefs: too many lines"


def test_a_document_larger_than_an_encoders_first_buffer_encodes_alike(codecs: Codecs) -> None:
    """The TypeScript encoder wrote a tag ID through a DataView taken before its
    buffer grew: documents under its first 4 KiB encoded, and most larger ones,
    but the bench's 1000-vertex mesh, whose buffer grows at a tag ID, failed."""
    from ob3dtools.bench import workloads

    for n in (1000, 3000):
        data = workloads.mesh(n)
        text = same_everywhere(codecs, "decode", data)
        answer = same_everywhere(codecs, "encode", text.payload)
        assert (answer.status, answer.payload) == ("ok", data), n
