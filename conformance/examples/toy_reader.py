#!/usr/bin/env python3
"""A deliberately partial OB3D reader, written from docs/conformance.md and
docs/ob3d-json.md alone, to show how a third-party reader uses the suite.

It knows the IFF framing, keeps unknown chunks raw, and reads only VERT
chunks whose tags are VERT_Position in IEEESINGLE (no PREF, no other tag).
Everything else it rejects.  Its known gaps are listed in
toy_reader.failures, which `ob3d conformance --failure-list` checks.

    ob3d conformance --reader "python3 conformance/examples/toy_reader.py {file}" \\
        --failure-list conformance/examples/toy_reader.failures

With --testee it speaks the framed protocol of docs/conformance.md section 5
instead: it decodes (`D`, and `L` the same way, as it keeps no chunk raw on an
error), writes documents of VERT and raw chunks back (`E`), and skips `S` and
`V`.  Its gaps there are in toy_testee.failures:

    ob3d conformance --testee "python3 conformance/examples/toy_reader.py --testee" \\
        --failure-list conformance/examples/toy_testee.failures
"""

import json
import struct
import sys
from typing import Any


class Refused(Exception):
    """One error line: `category at offset N: message` or `bad-model at /path: message`."""


def fail(category: str, offset: int, message: str) -> None:
    raise Refused(f"{category} at offset {offset}: {message}")


def main() -> None:
    if sys.argv[1:] == ["--testee"]:
        serve()
        return
    data = open(sys.argv[1], "rb").read()
    try:
        sys.stdout.write(decode(data))
    except Refused as e:
        print(e, file=sys.stderr)
        sys.exit(1)


def decode(data: bytes) -> str:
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
    return '{"format":"OB3D-JSON/1","chunks":[' + inner + "]}\n"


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


def encode(text: str) -> bytes:
    """The file an OB3D-JSON text of VERT and raw chunks stands for."""
    try:
        doc = json.loads(text)
    except ValueError as e:
        raise Refused(f"bad-model at : not JSON ({e})") from None
    if not isinstance(doc, dict) or doc.get("format") != "OB3D-JSON/1" or not isinstance(doc.get("chunks"), list):
        raise Refused("bad-model at : not an OB3D-JSON/1 document")
    body = b"OB3D"
    for n, chunk in enumerate(doc["chunks"]):
        ident = chunk.get("id") if isinstance(chunk, dict) else None
        if not isinstance(ident, str) or len(ident) != 4 or not all(" " <= c <= "~" for c in ident):
            raise Refused(f"bad-model at /chunks/{n}/id: a chunk ID is four characters")
        if "raw" in chunk:
            data = bytes.fromhex(chunk["raw"])
        elif ident == "VERT":
            data = vert_bytes(chunk.get("records", []), f"/chunks/{n}")
        else:
            raise Refused(f"bad-model at /chunks/{n}: this toy writer writes only VERT and raw chunks")
        body += ident.encode("latin-1") + struct.pack(">I", len(data)) + data + b"\0" * (len(data) & 1)
    return b"FORM" + struct.pack(">I", len(body)) + body


def vert_bytes(records: list[dict[str, Any]], at: str) -> bytes:
    out = struct.pack(">I", len(records))
    for r, record in enumerate(records):
        tags = record.get("tags", [])
        out += struct.pack(">I", len(tags))
        for t, tag in enumerate(tags):
            if tag.get("tag") != "VERT_Position":
                raise Refused(f"bad-model at {at}/records/{r}/tags/{t}: only VERT_Position is known here")
            out += b"\x00\x01\x00\x00" + bytes.fromhex("".join(tag["position"]))
    return out


def serve() -> None:
    """Answer framed requests (a little-endian u32 length, then the bytes) until end of input."""
    stdin, stdout = sys.stdin.buffer, sys.stdout.buffer
    while len(head := stdin.read(4)) == 4:
        request = stdin.read(struct.unpack("<I", head)[0])
        op, payload = request[:1], request[1:]
        try:
            if op in (b"D", b"L"):
                answer = b"O" + decode(payload).encode()
            elif op == b"E":
                answer = b"O" + encode(payload.decode("utf-8"))
            else:
                answer = b"S" + b"the toy reader neither streams nor validates"
        except Refused as e:
            answer = b"F" + str(e).encode()
        except (KeyError, TypeError, ValueError, AttributeError) as e:
            answer = b"F" + f"bad-model at : {e}".encode()
        stdout.write(struct.pack("<I", len(answer)) + answer)
        stdout.flush()


if __name__ == "__main__":
    main()
