#!/usr/bin/env python3
"""A deliberately partial OB3D reader, written from docs/conformance.md and
docs/ob3d-json.md alone, to show how a third-party reader uses the suite.

It knows the IFF framing, keeps unknown chunks raw, and reads only VERT
chunks whose tags are VERT_Position in IEEESINGLE (no PREF, no other tag).
Everything else it rejects.  Its known gaps are listed in
toy_reader.failures, which `ob3d conformance --failure-list` checks.

    ob3d conformance --reader "python3 conformance/examples/toy_reader.py {file}" \\
        --failure-list conformance/examples/toy_reader.failures
"""

import struct
import sys


def fail(category: str, offset: int, message: str) -> None:
    print(f"{category} at offset {offset}: {message}", file=sys.stderr)
    sys.exit(1)


def main() -> None:
    data = open(sys.argv[1], "rb").read()
    if len(data) < 12:
        fail("truncated", 0, "too short for a FORM header")
    if data[:4] != b"FORM" or data[8:12] != b"OB3D":
        fail("bad-form", 0, "not a FORM OB3D")
    end = 8 + struct.unpack(">I", data[4:8])[0]
    if len(data) < end:
        fail("truncated", 4, "FORM claims more bytes than there are")
    if len(data) > end:
        fail("bad-size", end, "bytes after the FORM")
    chunks, pos = [], 12
    while pos < end:
        if end - pos < 8:
            fail("bad-size", pos, "stray bytes")
        ident, size = data[pos : pos + 4], struct.unpack(">I", data[pos + 4 : pos + 8])[0]
        body = data[pos + 8 : pos + 8 + size]
        if pos + 8 + size + (size & 1) > end:
            fail("bad-size", pos + 4, "chunk past the FORM")
        if ident == b"VERT":
            chunks.append(vert(body, pos + 8))
        elif ident in (
            b"PREF",
            b"MACR",
            b"SBAS",
            b"TRGB",
            b"EDGE",
            b"SPLN",
            b"PRIM",
            b"HIER",
            b"ATTR",
            b"TXTR",
            b"BACK",
            b"OBSV",
            b"DISP",
        ):
            fail("unknown-tag", pos, f"this toy reader does not read {ident.decode()} chunks")
        else:
            chunks.append('{"id":' + string(ident) + ',"raw":"' + body.hex() + '"}')
        pos += 8 + size + (size & 1)
    inner = "\n" + ",\n".join(chunks) + "\n" if chunks else ""
    sys.stdout.write('{"format":"OB3D-JSON/1","chunks":[' + inner + "]}\n")


def vert(body: bytes, base: int) -> str:
    if len(body) < 4:
        fail("truncated", base, "no record count")
    (count,), pos, records = struct.unpack(">I", body[:4]), 4, []
    if count * 4 > len(body) - 4:
        fail("too-large", base + 4, "too many records")
    for _ in range(count):
        (numtags,) = struct.unpack(">I", body[pos : pos + 4])
        pos += 4
        tags = []
        for _ in range(numtags):
            if body[pos : pos + 4] != b"\x00\x01\x00\x00" or len(body) < pos + 16:
                fail("unknown-tag", base + pos, "only VERT_Position is known here")
            xyz = ",".join(f'"{v:08x}"' for v in struct.unpack(">3I", body[pos + 4 : pos + 16]))
            tags.append('{"tag":"VERT_Position","position":[' + xyz + "]}")
            pos += 16
        records.append('{"tags":[' + ",".join(tags) + "]}")
    if pos != len(body):
        fail("leftover-bytes", base + pos, "bytes after the last record")
    return '{"id":"VERT","records":' + ("[\n" + ",\n".join(records) + "\n]" if records else "[]") + "}"


def string(b: bytes) -> str:
    return '"' + "".join(chr(c) if 0x20 <= c <= 0x7E and c not in (0x22, 0x5C) else f"\\u{c:04x}" for c in b) + '"'


if __name__ == "__main__":
    main()
