"""A testee over the Python codec or the construct oracle.

    python -m ob3d_conformance.testee [--codec python|oracle]

speaks the protocol of protocol.py on stdin/stdout; ``answer`` is the same
logic for use in this process."""

from __future__ import annotations

import argparse
import io
import json
import struct
import sys
import warnings
from collections.abc import Callable

from ob3dgen.schema.model import Schema

from .protocol import OPS, Answer


def python_handler() -> Callable[[str, bytes], Answer]:
    import ob3d

    def handle(op: str, payload: bytes) -> Answer:
        try:
            if op == "encode":
                return Answer("ok", ob3d.encode(ob3d.from_json(payload)))
            if op == "stream":
                text = "".join(ob3d.stream_to_json(ob3d.stream(io.BytesIO(payload))))
                return Answer("ok", text.encode("ascii"))
            if op == "restream":
                out = io.BytesIO()  # seekable: the writer patches its sizes
                ob3d.copy(io.BytesIO(payload), out)
                return Answer("ok", out.getvalue())
            if op == "validate":
                lines = "".join(f"{f}\n" for f in ob3d.validate(ob3d.decode(payload)))
                return Answer("ok", lines.encode("utf-8"))
            if op == "view":
                return Answer("skipped", b"the Python codec has no zero-copy view")
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                doc = ob3d.decode(payload, strict=op != "lenient")
            return Answer("ok", ob3d.to_json(doc).encode("ascii"))
        except ob3d.Ob3dError as exc:
            return Answer("failure", str(exc).encode("utf-8"))

    return handle


def oracle_handler(schema: Schema | None = None) -> Callable[[str, bytes], Answer]:
    """The oracle knows valid from invalid, but not error categories."""
    from ob3dgen.paths import DEFAULT_SCHEMA
    from ob3dgen.schema.loader import load_schema

    from .oracle import Oracle, OracleError

    oracle = Oracle(schema or load_schema(DEFAULT_SCHEMA, "schema/ob3d.yaml"))

    def handle(op: str, payload: bytes) -> Answer:
        try:
            if op == "encode":
                return Answer("ok", oracle.encode(json.loads(payload)))
            if op in ("lenient", "stream", "restream", "validate"):
                return Answer("skipped", f"the oracle has no {op} mode".encode())
            return Answer("ok", canonical(oracle.decode(payload)).encode("ascii"))
        except (OracleError, KeyError, ValueError, TypeError) as exc:
            return Answer("failure", f"invalid: {exc}".encode())

    return handle


def _string(text: str) -> str:
    out = ['"']
    for ch in text:
        code = ord(ch)
        if ch == '"':
            out.append('\\"')
        elif ch == "\\":
            out.append("\\\\")
        elif ch == "\n":
            out.append("\\n")
        elif code < 0x20 or code >= 0x7F:
            out.append(f"\\u{code:04x}")
        else:
            out.append(ch)
    out.append('"')
    return "".join(out)


def _value(v: object) -> str:
    if isinstance(v, str):
        return _string(v)
    if isinstance(v, bool) or v is None:
        raise TypeError("OB3D-JSON holds no booleans or nulls")
    if isinstance(v, int):
        return str(v)
    if isinstance(v, list):
        return "[" + ",".join(_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ",".join(_string(k) + ":" + _value(x) for k, x in v.items()) + "}"
    raise TypeError(f"not OB3D-JSON: {v!r}")


def canonical(doc: dict[str, object]) -> str:
    """Plain OB3D-JSON data as the canonical text, written from the rules of
    docs/ob3d-json.md (not by a codec): compact, one chunk and one record a line."""
    chunks = []
    for c in doc["chunks"]:  # type: ignore[attr-defined]
        if "records" in c:
            recs = [_value(r) for r in c["records"]]
            body = "[\n" + ",\n".join(recs) + "\n]" if recs else "[]"
            chunks.append('{"id":' + _string(c["id"]) + ',"records":' + body + "}")
        else:
            chunks.append(_value({"id": c["id"], **{k: v for k, v in c.items() if k != "id"}}))
    inner = "\n" + ",\n".join(chunks) + "\n" if chunks else ""
    return '{"format":"OB3D-JSON/1","chunks":[' + inner + "]}\n"


def serve(handle: Callable[[str, bytes], Answer]) -> int:
    ops = {code: op for op, code in OPS.items()}
    codes = {"ok": b"O", "failure": b"F", "skipped": b"S"}
    inp, out = sys.stdin.buffer, sys.stdout.buffer
    while True:
        head = inp.read(4)
        if len(head) < 4:
            return 0
        body = inp.read(struct.unpack("<I", head)[0])
        op = ops.get(body[:1])
        answer = handle(op, body[1:]) if op else Answer("skipped", b"unknown op")
        reply = codes[answer.status] + answer.payload
        out.write(struct.pack("<I", len(reply)) + reply)
        out.flush()


def main() -> int:
    parser = argparse.ArgumentParser(prog="ob3d_conformance.testee")
    parser.add_argument("--codec", choices=["python", "oracle"], default="python")
    args = parser.parse_args()
    return serve(python_handler() if args.codec == "python" else oracle_handler())


if __name__ == "__main__":
    raise SystemExit(main())
