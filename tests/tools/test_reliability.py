"""Regression tests for the disagreements and crashes found by adversarial
testing (issue 18), each named after its bug.  Every one runs all our codecs
through the testee protocol and demands the same status and the same answer
from each: strict, lenient and streaming decode for a file, encode for a
text.  Expected lines are worked out here from the bytes and the documented
rules (docs/ob3d-json.md, "Reading"), not taken from a codec."""

from __future__ import annotations

import errno
import json
import os
import re
import struct
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest
from conftest import REPO
from ob3d_conformance.properties import Codecs
from ob3d_conformance.protocol import Answer
from ob3d_conformance.suite import close, our_codecs
from ob3dtools.codecs import NAMES, PROGRAMS

BUILT = tuple(n for n in NAMES if n == "python" or PROGRAMS[n].exists())
FILE_OPS = ("decode", "lenient", "stream")


@pytest.fixture(scope="module")
def codecs() -> Iterator[Codecs]:
    group = our_codecs(BUILT)
    yield group
    close(group)


def same_everywhere(codecs: Codecs, op: str, payload: bytes) -> Answer:
    """The one answer every codec gives; fails naming the ones that differ."""
    answers = {name: c.request(op, payload) for name, c in codecs.exact()}
    first = next(iter(answers.values()))
    differ = {n: (a.status, a.text[:300]) for n, a in answers.items() if a != first}
    assert not differ, f"{op}: {next(iter(answers))} says {first.status} {first.text[:300]!r}; {differ}"
    assert first.status in ("ok", "failure"), first
    return first


def file_answer(codecs: Codecs, data: bytes) -> str:
    """The error line all codecs give, decoding whole and streaming; lenient
    decoding (which keeps a chunk it cannot read raw) must agree too."""
    lines = {op: same_everywhere(codecs, op, data) for op in FILE_OPS}
    assert lines["decode"].status == "failure", lines
    assert lines["stream"] == lines["decode"], lines
    return lines["decode"].text


def encode_answer(codecs: Codecs, text: bytes) -> str:
    a = same_everywhere(codecs, "encode", text)
    assert a.status == "failure", a
    return a.text


def chunk(cid: bytes, body: bytes) -> bytes:
    return cid + struct.pack(">I", len(body)) + body + (b"\0" if len(body) % 2 else b"")


def form(*chunks: bytes) -> bytes:
    body = b"OB3D" + b"".join(chunks)
    return b"FORM" + struct.pack(">I", len(body)) + body


def pref(text: bytes) -> bytes:
    return chunk(b"PREF", struct.pack(">HI", text.count(b"\n"), len(text)) + text)


VERT_POSITION = 0x00010000  # VERT_TagBase + 0 (spec: VERT_Position)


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


# ---------------------------------------------------------------- 7


def peak_mib(argv: list[str]) -> float:
    """Peak resident memory of a command, from the kernel's own count."""
    probe = (
        "import resource, subprocess, sys\n"
        "done = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL)\n"
        "assert done.returncode == 0, done\n"
        "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)\n"
    )
    out = subprocess.run([sys.executable, "-c", probe, *argv], capture_output=True, text=True, check=True)
    return int(out.stdout) / 1024


def test_python_streaming_memory_does_not_grow_with_the_number_of_chunks(tmp_path: Path) -> None:
    """stream() listed every chunk header first: 2M empty chunks peaked at 342 MB."""
    n = 2_000_000
    path = tmp_path / "many.ob3d"
    path.write_bytes(form(*([b"ZZZZ\0\0\0\0"] * n)))
    count = (
        "import ob3d, sys\n"
        "n = sum(1 for _ in ob3d.stream(sys.argv[1]))\n"
        f"assert n == {n}, n\n"
    )
    python = peak_mib([sys.executable, "-c", count, str(path)])
    baseline = peak_mib([sys.executable, "-c", "import ob3d"])
    assert python - baseline < 40, (python, baseline)  # the file is 16 MB; it was 342 MB over
    # each program against itself on a quarter of the chunks: a runtime with a heap
    # (Node's) starts at 45 MB and keeps garbage a while, so the bound is on growth;
    # keeping the headers or the chunks would grow by hundreds of MB
    quarter = tmp_path / "quarter.ob3d"
    quarter.write_bytes(form(*([b"ZZZZ\0\0\0\0"] * (n // 4))))
    for name in BUILT:
        if name != "python":
            small = peak_mib([str(PROGRAMS[name]), "stream", str(quarter)])
            large = peak_mib([str(PROGRAMS[name]), "stream", str(path)])
            assert large - small < 24, (name, small, large)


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


# ---------------------------------------------------------------- command lines


def run_ob3d(*args: str, stdin: bytes = b"") -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "ob3dtools.cli", *args], input=stdin.decode(), capture_output=True, text=True,
        check=False,
    )


def programs() -> list[list[str]]:
    """Every CLI: ob3d with each codec, and the C and Rust programs themselves."""
    out = [[sys.executable, "-m", "ob3dtools.cli", "decode", "--codec", name] for name in BUILT]
    out += [[str(PROGRAMS[n]), "decode"] for n in BUILT if n != "python"]
    out += [[str(PROGRAMS[n]), "stream"] for n in BUILT if n != "python"]
    out += [[sys.executable, "-m", "ob3dtools.cli", "decode", "--stream"]]
    return out


@pytest.mark.parametrize("what", ["directory", "missing"])
def test_a_file_that_cannot_be_read_is_an_io_error_in_every_cli(tmp_path: Path, what: str) -> None:
    target = tmp_path / ("dir" if what == "directory" else "missing.ob3d")
    if what == "directory":
        target.mkdir()
    code = errno.EISDIR if what == "directory" else errno.ENOENT
    want = f"io-error at {target}: cannot read: {os.strerror(code)}"
    for argv in programs():
        done = subprocess.run([*argv, str(target)], capture_output=True, text=True, check=False)
        assert (done.returncode, done.stderr.strip(), done.stdout) == (2, want, ""), argv


def test_decode_reads_standard_input(tmp_path: Path) -> None:
    data = form(pref(b"COORFLOAT=IEEEDOUBLE\n"))
    import ob3d

    want = ob3d.to_json(ob3d.decode(data))
    for argv in programs():
        done = subprocess.run([*argv, "-"], input=data, capture_output=True, check=False)
        assert (done.returncode, done.stdout.decode()) == (0, want), argv


def copy_commands(src: Path, out: Path) -> list[list[str]]:
    cmds = [[sys.executable, "-m", "ob3dtools.cli", "copy", str(src), str(out), "--codec", n] for n in BUILT]
    cmds += [[sys.executable, "-m", "ob3dtools.cli", "encode", str(src), "-o", str(out), "--codec", n] for n in BUILT]
    cmds += [[str(PROGRAMS[n]), "restream", str(src), str(out)] for n in BUILT if n != "python"]
    cmds += [[str(PROGRAMS[n]), "encode", str(src), "-o", str(out)] for n in BUILT if n != "python"]
    return cmds


def test_a_failed_command_leaves_no_output_file(tmp_path: Path) -> None:
    """ob3d copy left a 0-byte file; now no command leaves a partial one, and
    an existing file is left as it was."""
    bad = tmp_path / "bad.ob3d"
    # valid up to its second chunk, whose record is cut short: streaming has written the first by then
    good_vert = chunk(b"VERT", struct.pack(">III", 1, 1, VERT_POSITION) + b"\0" * 12)
    bad.write_bytes(form(good_vert, chunk(b"VERT", struct.pack(">III", 2, 1, VERT_POSITION) + b"\0" * 12)))
    out = tmp_path / "out.ob3d"
    for argv in copy_commands(bad, out):
        done = subprocess.run(argv, capture_output=True, text=True, check=False)
        assert done.returncode == 1, (argv, done.stderr)
        assert not out.exists(), argv
        assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.ob3d"], argv
    out.write_bytes(b"keep me")
    for argv in copy_commands(bad, out):
        subprocess.run(argv, capture_output=True, check=False)
        assert out.read_bytes() == b"keep me", argv


def test_output_files_get_the_mode_a_plain_write_gives_them(tmp_path: Path) -> None:
    """Outputs were written to a private temporary file and renamed, so they
    came out 0600; now a new file gets 0666 less the umask and a replaced
    file keeps its mode, as with a shell redirection."""
    src = tmp_path / "in.ob3d"
    src.write_bytes(form(chunk(b"VERT", struct.pack(">III", 1, 1, VERT_POSITION) + b"\0" * 12)))
    out = tmp_path / "out.ob3d"
    umask = os.umask(0o022)
    try:
        subprocess.run(["ob3d", "copy", str(src), str(out)], check=True, capture_output=True)
        assert out.stat().st_mode & 0o777 == 0o644
        out.chmod(0o640)
        subprocess.run(["ob3d", "copy", str(src), str(out)], check=True, capture_output=True)
        assert out.stat().st_mode & 0o777 == 0o640
    finally:
        os.umask(umask)


def test_an_output_that_cannot_be_written_is_an_io_error(tmp_path: Path) -> None:
    src = tmp_path / "ok.ob3d"
    src.write_bytes(form(pref(b"COORFLOAT=IEEEDOUBLE\n")))
    out = tmp_path / "no-such-dir" / "out.ob3d"
    want = f"io-error at {out}: cannot write: {os.strerror(errno.ENOENT)}"
    for argv in copy_commands(src, out):
        if "encode" in argv:
            continue  # encode reads JSON; the copy commands cover writing
        done = subprocess.run(argv, capture_output=True, text=True, check=False)
        assert (done.returncode, done.stderr.strip()) == (2, want), argv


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


# ---------------------------------------------------------------- pathological memory


def test_whole_document_memory_stays_within_the_documented_bound(tmp_path: Path) -> None:
    """docs/performance.md: at most about 75x the file in Python, 10x in C and
    15x in Rust, reached by files of empty 2-byte records (and in Rust of empty
    4-byte records of tags, 56 bytes each); held here with a margin on 1M-record
    files, so that a regression in the per-record cost shows."""
    n = 1_000_000
    path = tmp_path / "empty-records.ob3d"
    path.write_bytes(form(chunk(b"TRGB", struct.pack(">I", n) + b"\0\0" * n)))  # TRGB: UWORD NumColours each
    mib = path.stat().st_size / (1 << 20)
    baseline = peak_mib([sys.executable, "-c", "import ob3d"])
    decode = "import ob3d, sys\nob3d.decode(open(sys.argv[1], 'rb').read())\n"
    python = peak_mib([sys.executable, "-c", decode, str(path)]) - baseline
    assert python < 90 * mib, (python, mib)
    tagged = tmp_path / "empty-tag-lists.ob3d"
    tagged.write_bytes(form(chunk(b"VERT", struct.pack(">I", n) + b"\0\0\0\0" * n)))  # VERT: ULONG numtags each
    bounds = {"c": 12, "rust": 17}
    for file in (path, tagged):
        mib = file.stat().st_size / (1 << 20)
        for name in BUILT:
            if name in bounds:
                argv = [str(PROGRAMS[name]), "bench", str(file), "decode", "1"]
                out = subprocess.run(argv, capture_output=True, text=True, check=False)
                assert out.returncode == 0, out.stderr
                assert json.loads(out.stdout)["peak_rss_mib"] < bounds[name] * mib + 8, (name, file.name, out.stdout)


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


def test_whole_document_memory_of_the_mesh_stays_within_four_times_the_file() -> None:
    """Issue 16: Rust's decode of the 68 MB bench mesh peaked at 426 MiB (6.6x),
    one Vec per record and one Box per tag (8M allocations); its model now holds
    a record's one tag and a triangle's points in place (3.5x). C's arena model
    was at 4.1x, padding each triangle's 12 bytes of indices to 16; its small
    integer arrays now come packed from a region of their own (3.97x), and its
    huge pages add the last, partly written one of each region (3.99x). C is
    held under 4.1x: how a machine's kernel backs the arena's pages moves the
    peak by a MiB or two, and the bound is there so that the model does not grow."""
    from ob3dtools.bench import workloads

    path = workloads.write(REPO / "build" / "bench", "mesh-1000000.ob3d", workloads.mesh(1_000_000))
    mib = path.stat().st_size / (1 << 20)
    bounds = {"rust": 4.0, "c": 4.1}
    for name in BUILT:
        if name in bounds:
            argv = [str(PROGRAMS[name]), "bench", str(path), "decode", "1"]
            out = subprocess.run(argv, capture_output=True, text=True, check=False)
            assert out.returncode == 0, out.stderr
            assert json.loads(out.stdout)["peak_rss_mib"] < bounds[name] * mib, (name, out.stdout, mib)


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
