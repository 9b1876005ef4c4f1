"""The differential properties, run over any set of codecs that speak the
testee protocol (in this process or as long-lived programs).

1. roundtrip: for each codec, decoding its encoding of a document gives the
   document back (as canonical OB3D-JSON);
2. same-bytes: every codec encodes the document to identical bytes;
3. same-json: every codec decodes the reference's bytes for the document to
   identical OB3D-JSON text (the reference's, so that a reader is tested
   whatever its writer does);
4. same-findings: every codec that validates reports the same findings for
   those bytes;
5. mutations: truncations, bit flips and edited sizes and counts of valid
   files give every codec the same outcome (the same JSON or the same error
   line; a codec marked `validity_only`, the oracle, only the same verdict),
   and never a crash or a hang.

Wherever a codec decodes bytes here, its streaming decode (S) and its
zero-copy view (Z) must answer as its whole decode did, when it has them.
"""

from __future__ import annotations

import json
import struct
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Protocol

from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st
from ob3dgen.schema.model import Schema

from .protocol import Answer
from .strategies import Documents
from .testee import canonical


class Requester(Protocol):
    requests: int
    restarts: int

    def request(self, op: str, payload: bytes) -> Answer: ...


@dataclass
class Codecs:
    """The codecs under test; the first is the reference for messages."""

    members: dict[str, Requester]
    validity_only: set[str] = field(default_factory=set)

    def all(self) -> list[tuple[str, Requester]]:
        return list(self.members.items())

    def exact(self) -> list[tuple[str, Requester]]:
        return [(n, c) for n, c in self.members.items() if n not in self.validity_only]


class PropertyFailure(AssertionError):
    pass


def _require(condition: bool, message: str) -> None:
    if not condition:
        raise PropertyFailure(message)


def _healthy(name: str, a: Answer) -> None:
    _require(a.status in ("ok", "failure"), f"{name} {a.status}: {a.text[:300]}")


def roundtrip(codecs: Codecs, doc: dict[str, Any]) -> None:
    text = json.dumps(doc).encode("utf-8")
    want = canonical(doc)
    for name, codec in codecs.all():
        enc = codec.request("encode", text)
        _healthy(name, enc)
        _require(enc.status == "ok", f"{name} cannot encode a valid document: {enc.text}")
        dec = codec.request("decode", enc.payload)
        _healthy(name, dec)
        _require(dec.status == "ok", f"{name} cannot decode its own encoding: {dec.text}")
        if name in codecs.validity_only:
            _require(json.loads(dec.payload) == json.loads(want), f"{name} decodes {want!r} as {dec.text!r}")
        else:
            _require(dec.text == want, f"{name} round trip changed the document:\n want {want!r}\n got  {dec.text!r}")


def same_bytes(codecs: Codecs, doc: dict[str, Any]) -> None:
    text = json.dumps(doc).encode("utf-8")
    results = {}
    for name, codec in codecs.all():
        enc = codec.request("encode", text)
        _healthy(name, enc)
        results[name] = enc
    first = next(iter(results.values()))
    _require(
        all((a.status, a.payload) == (first.status, first.payload) for a in results.values()),
        "codecs encode differently:\n" + "\n".join(f" {n}: {_encoding(a)}" for n, a in results.items()),
    )


def _encoding(a: Answer) -> str:
    return a.payload.hex()[:200] if a.status == "ok" else f"refused: {a.text[:300]}"


def reference_bytes(codecs: Codecs, doc: dict[str, Any]) -> bytes:
    """The reference's encoding of a document, so that the decoding properties
    test a reader whatever its writer does (same-bytes tests the writer)."""
    name, ref = codecs.exact()[0]
    enc = ref.request("encode", json.dumps(doc).encode("utf-8"))
    _healthy(name, enc)
    _require(enc.status == "ok", f"{name} cannot encode a valid document: {enc.text}")
    return enc.payload


def _shown(data: bytes) -> str:
    return f"the {len(data)} bytes {data.hex()[:200]}" if data else "the empty file"


def same_outcome(codecs: Codecs, data: bytes) -> None:
    answers = {name: codec.request("decode", data) for name, codec in codecs.all()}
    for name, a in answers.items():
        _healthy(name, a)
    for name, codec in codecs.exact():
        # streaming decode, and the zero-copy view, must meet the same first problem, or none
        for op in ("stream", "view"):
            s = codec.request(op, data)
            _require(
                s.status == "skipped" or (s.status, s.payload) == (answers[name].status, answers[name].payload),
                f"{name}'s {op} differs from its decode on {_shown(data)}:\n {op}: {s.text[:300]}\n"
                f" decode: {answers[name].text[:300]}",
            )
    exact = [(n, answers[n]) for n, _ in codecs.exact()]
    ref_name, ref = exact[0]
    for name, a in exact[1:]:
        _require(
            (a.status, a.payload) == (ref.status, ref.payload),
            f"{ref_name} and {name} differ on {_shown(data)}:\n {ref_name}: {ref.text[:300]}\n"
            f" {name}: {a.text[:300]}",
        )
    for name in codecs.validity_only:
        _require(
            answers[name].status == ref.status,
            f"{name} says {answers[name].status}, {ref_name} says {ref.status}: {ref.text[:200]}",
        )


def same_findings(codecs: Codecs, data: bytes) -> None:
    """Every codec that validates reports the same findings, in the same order
    (docs/validate.md); one that does not answers skipped."""
    answers = [(n, c.request("validate", data)) for n, c in codecs.exact()]
    for name, a in answers:
        _require(a.status in ("ok", "failure", "skipped"), f"{name} {a.status}: {a.text[:300]}")
    done = [(n, a) for n, a in answers if a.status != "skipped"]
    if not done:
        return
    ref_name, ref = done[0]
    for name, a in done[1:]:
        _require(
            (a.status, a.payload) == (ref.status, ref.payload),
            f"{ref_name} and {name} validate {_shown(data)} differently:\n {ref_name}: {ref.text[:600]}\n"
            f" {name}: {a.text[:600]}",
        )


def same_file(codecs: Codecs, data: bytes) -> None:
    """A testee that streams and writes (``R``) gives back every valid file
    byte for byte, one record at a time (R24); one that does not answers
    skipped."""
    for name, codec in codecs.exact():
        a = codec.request("restream", data)
        _require(a.status in ("ok", "failure", "skipped"), f"{name} {a.status}: {a.text[:300]}")
        _require(a.status != "failure", f"{name} cannot restream {_shown(data)}: {a.text[:300]}")
        _require(
            a.status == "skipped" or a.payload == data,
            f"{name} restreams {_shown(data)} as {_shown(a.payload)}",
        )


def mutations(data: bytes) -> st.SearchStrategy[bytes]:
    """Truncations, bit flips, and edited sizes and counts of a valid file."""
    offsets = _size_offsets(data)
    cut = st.integers(0, max(0, len(data) - 1)).map(lambda n: data[:n])
    boundary = st.sampled_from(offsets or [4]).flatmap(
        lambda o: st.integers(-2, 6).map(lambda d: data[: max(0, min(len(data), o + d))])
    )

    def flip(args: tuple[int, int]) -> bytes:
        b = bytearray(data)
        if b:
            b[args[0] % len(b)] ^= 1 << args[1]
        return bytes(b)

    def edit(args: tuple[int, int]) -> bytes:
        at, value = args
        b = bytearray(data)
        if at + 4 <= len(b):
            b[at : at + 4] = struct.pack(">I", value)
        return bytes(b)

    flips = st.tuples(st.integers(0, 2**16), st.integers(0, 7)).map(flip)

    def old(at: int) -> int:
        return int(struct.unpack(">I", data[at : at + 4])[0]) if at + 4 <= len(data) else 0

    values = st.sampled_from(offsets or [4]).flatmap(
        lambda at: st.tuples(
            st.just(at),
            st.one_of(
                st.sampled_from([0, 1, 0xFFFFFFFF, 0x7FFFFFFF]),
                st.integers(-3, 3).map(lambda d: (old(at) + d) % 2**32),
                st.integers(0, 2**32 - 1),
            ),
        )
    )
    return st.one_of(cut, boundary, flips, values.map(edit))


# What the edits of a JSON text put in: its syntax, digits, escapes, white
# space, and bytes no OB3D-JSON text holds (NUL, DEL, a UTF-8 pair, a byte
# order mark's first byte, a byte UTF-8 never has)
_JSON_BYTES = list(b'{}[]":,0123456789-+.eE\\/ntfuabr \t\n\x00\x7f\xc3\xa9\xef\xff')


def json_mutations(text: bytes) -> st.SearchStrategy[bytes]:
    """Truncations, and replaced, inserted and deleted bytes, of a valid
    OB3D-JSON text; and the JSON reader's regressions (docs/ob3d-json.md),
    which hold for any schema: a byte order mark, a key given twice, arrays
    nested past the reader's depth."""
    at = st.integers(0, max(0, len(text) - 1))
    byte = st.sampled_from(_JSON_BYTES)
    cut = at.map(lambda i: text[:i])
    put = st.tuples(at, byte).map(lambda a: text[: a[0]] + bytes([a[1]]) + text[a[0] + 1 :])
    insert = st.tuples(at, byte).map(lambda a: text[: a[0]] + bytes([a[1]]) + text[a[0] :])
    drop = at.map(lambda i: text[:i] + text[i + 1 :])
    deep = st.tuples(at, st.sampled_from([63, 64, 65, 300])).map(lambda a: text[: a[0]] + b"[" * a[1] + text[a[0] :])
    twice = text.replace(b'{"format":', b'{"format":"OB3D-JSON/1","format":', 1)
    return st.one_of(cut, put, insert, drop, deep, st.sampled_from([b"\xef\xbb\xbf" + text, twice]))


def same_refusal(codecs: Codecs, text: bytes) -> None:
    """Every codec encodes an edited OB3D-JSON text alike: the same bytes,
    or the same error line (``bad-model at /path: message``)."""
    answers = {name: codec.request("encode", text) for name, codec in codecs.exact()}
    for name, a in answers.items():
        _healthy(name, a)
    (ref_name, ref), *rest = answers.items()
    for name, a in rest:
        _require(
            (a.status, a.payload) == (ref.status, ref.payload),
            f"{ref_name} and {name} encode the text {text[:300]!r} differently:\n {ref_name}: {_encoding(ref)}\n"
            f" {name}: {_encoding(a)}",
        )


def _size_offsets(data: bytes) -> list[int]:
    """Offsets of the FORM size, every chunk size and every chunk's first ULONG (a record count)."""
    out = [4]
    pos = 12
    while pos + 8 <= len(data):
        size = struct.unpack(">I", data[pos + 4 : pos + 8])[0]
        out += [pos + 4, pos + 8]
        pos += 8 + size + (size & 1)
    return [o for o in out if o + 4 <= len(data)]


@dataclass
class Report:
    name: str
    examples: int
    seconds: float
    failure: str | None = None

    @property
    def per_second(self) -> float:
        return self.examples / self.seconds if self.seconds else 0.0


def _describe(exc: BaseException) -> str:
    """A failure in words: hypothesis groups distinct failures, and each
    one's own message is what tells a codec author what went wrong."""
    if isinstance(exc, BaseExceptionGroup):
        parts = [_describe(e) for e in exc.exceptions]
        return f"{len(parts)} distinct failures:\n" + "\n".join(f"({i}) {p}" for i, p in enumerate(parts, 1))
    if isinstance(exc, PropertyFailure):
        return str(exc)
    return f"{type(exc).__name__}: {exc}"


def run(
    schema: Schema, codecs: Codecs, examples: int, *, stop_at_first: bool = False, shrink: bool = True
) -> list[Report]:
    """Run the seven properties with hypothesis; return one report each (or up
    to the first failure with `stop_at_first`).  Runs are derandomized, so a
    CI failure reproduces; `shrink=False` skips hypothesis' shrinking."""
    docs = Documents(schema).documents()
    phases = tuple(Phase) if shrink else (Phase.explicit, Phase.reuse, Phase.generate)
    base = settings(
        max_examples=examples,
        deadline=None,
        suppress_health_check=list(HealthCheck),
        derandomize=True,
        database=None,
        phases=phases,
    )
    reports: list[Report] = []

    def one(name: str, body: Callable[..., None], strategy: st.SearchStrategy[Any]) -> None:
        if stop_at_first and any(r.failure for r in reports):
            return
        count = [0]

        @base
        @given(strategy)
        def prop(value: Any) -> None:
            count[0] += 1
            body(value)

        start = time.monotonic()
        failure = None
        try:
            prop()
        except Exception as exc:  # a codec bug surfacing as an exception is a failure too
            failure = _describe(exc)
        reports.append(Report(name, count[0], time.monotonic() - start, failure))

    one("roundtrip", lambda d: roundtrip(codecs, d), docs)

    one("same-bytes", lambda d: same_bytes(codecs, d), docs)

    def json_of_bytes(d: dict[str, Any]) -> None:
        same_outcome(codecs, reference_bytes(codecs, d))

    one("same-json", json_of_bytes, docs)

    def findings_of_bytes(d: dict[str, Any]) -> None:
        same_findings(codecs, reference_bytes(codecs, d))

    one("same-findings", findings_of_bytes, docs)

    one("restream", lambda d: same_file(codecs, reference_bytes(codecs, d)), docs)

    ref = codecs.exact()[0][1]

    @st.composite
    def mutated(draw: st.DrawFn) -> bytes:
        d = draw(docs)
        enc = ref.request("encode", json.dumps(d).encode("utf-8"))
        data = enc.payload if enc.status == "ok" else b""
        return draw(mutations(data))

    one("mutations", lambda data: same_outcome(codecs, data), mutated())

    @st.composite
    def edited(draw: st.DrawFn) -> bytes:
        return draw(json_mutations(canonical(draw(docs)).encode("ascii")))

    one("json-mutations", lambda text: same_refusal(codecs, text), edited())
    return reports
