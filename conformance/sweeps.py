"""Systematic differential sweeps over every codec (issue 18).

Each codec's own fuzz target checks it only against itself, so a codec that
is consistently wrong in its own way survives it.  These sweeps derive
inputs deterministically from the valid corpus files and send every one to
every codec through the testee protocol, demanding the same exit status and
the same answer (OB3D-JSON text or error line) for strict, lenient and
streaming decode and for encode, and, for every file a codec accepts, that
its JSON encodes back to the same bytes everywhere.

    python -m ob3d_conformance.sweeps [--codec all] [--sample N] [--kinds K,...]

Kinds of input:

- ``truncate``: every chunk of every file cut at every length, its ckSize
  and the FORM's size fixed, so that the cut is met inside the chunk;
- ``overwrite``: every byte set to 00 and to FF;
- ``edge``: every offset overwritten with edge values of two and four bytes
  (0, 1, 0x7FFF, 0x8000, 0xFFFF, 0x7FFFFFFF, 0x80000000, 0xFFFFFFFF), which
  is where counts, sizes and tag values meet their limits;
- ``json``: the canonical OB3D-JSON of every file with one value replaced
  by a value of another type or an edge value, one key dropped, doubled or
  renamed, cut at every structural position, or one character deleted or
  inserted: the encoders' inputs;
- ``json-pairs``: 300 texts per file with two values replaced at once, so
  that the order in which a codec meets problems shows.

``--sample N`` keeps every Nth input of each kind (CI runs a sample; the
full sweep is the documented command, see docs/fuzzing.md).
"""

from __future__ import annotations

import argparse
import json
import random
import re
import struct
import sys
import time
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field

from ob3dgen.targets import NAMES, codec_list

from .corpus import Entry, load
from .properties import Codecs, Requester
from .protocol import Answer

KINDS = ("truncate", "overwrite", "edge", "json", "json-pairs")
PAIRS_PER_FILE = 300
EDGE_U16 = (0, 1, 0x7FFF, 0x8000, 0xFFFF)
EDGE_U32 = (0, 1, 0x7FFFFFFF, 0x80000000, 0xFFFFFFFF)


def chunk_spans(data: bytes) -> list[tuple[int, int]]:
    """(header offset, ckSize) of each top-level chunk of a FORM, in order."""
    spans = []
    pos = 12
    while pos + 8 <= len(data):
        size = struct.unpack(">I", data[pos + 4 : pos + 8])[0]
        spans.append((pos, size))
        pos += 8 + size + (size & 1)
    return spans


def zero_pads(data: bytes) -> bytes:
    """The file with every chunk's pad byte 0: what R24 says re-encodes exactly."""
    out = bytearray(data)
    for start, size in chunk_spans(data):
        if size & 1 and start + 8 + size < len(out):
            out[start + 8 + size] = 0
    return bytes(out)


def truncations(data: bytes) -> Iterator[bytes]:
    """Each chunk cut to every shorter length, sizes fixed up."""
    for start, size in chunk_spans(data):
        body = start + 8
        after = data[body + size + (size & 1) :]
        for n in range(size):
            cut = data[start : start + 4] + struct.pack(">I", n) + data[body : body + n] + (b"\0" if n & 1 else b"")
            rest = data[12:start] + cut + after
            yield b"FORM" + struct.pack(">I", 4 + len(rest)) + data[8:12] + rest


def overwrites(data: bytes) -> Iterator[bytes]:
    for at in range(len(data)):
        for byte in (0x00, 0xFF):
            if data[at] != byte:
                yield data[:at] + bytes([byte]) + data[at + 1 :]


def edges(data: bytes) -> Iterator[bytes]:
    for at in range(len(data)):
        for width, values, fmt in ((2, EDGE_U16, ">H"), (4, EDGE_U32, ">I")):
            if at + width > len(data):
                continue
            for v in values:
                patch = struct.pack(fmt, v)
                if data[at : at + width] != patch:
                    yield data[:at] + patch + data[at + width :]


# ------------------------------------------------------------------ JSON inputs

_REPLACEMENTS = (
    "null", "true", "false", "-1", "0", "1", "255", "256", "65536", "4294967295", "4294967296",
    "9223372036854775807", "9223372036854775808", "-9223372036854775809", "007", "1.5", "1e3",
    '""', '"x"', '"3f80000"', '"3F800000"', '"\\u0100"', '"' + "a" * 300 + '"', "[]", "[1]", '["x"]', "{}",
)  # fmt: skip
_CONTAINER_REPLACEMENTS = ("null", "0", '"x"', "[]", "{}", "[[]]", "[{}]", "[null]")
_INSERTS = ("[", "]", "{", "}", '"', "\\", ",", ":", "0", "-", " ", "\u00e9", "\ufeff", "\x01")
# a JSON value token of the canonical text: strings, integers, and the literals
_TOKEN = re.compile(r'"(?:[^"\\]|\\.)*"|-?[0-9]+|true|false|null')


def json_variants(text: str) -> Iterator[bytes]:
    """Encoder inputs derived from one canonical OB3D-JSON text."""
    tokens = list(_TOKEN.finditer(text))
    for m in tokens:
        is_key = text[m.end() : m.end() + 1] == ":"
        before, after = text[: m.start()], text[m.end() :]
        if is_key:
            # a key dropped (with its value up to the next comma), doubled, renamed
            value_end = _value_end(text, m.end() + 1)
            if value_end is not None:
                pair = text[m.start() : value_end]
                tail = text[value_end:]
                yield (before + tail.removeprefix(",")).encode()
                yield (before + pair + "," + pair + tail).encode()
            yield (before + m.group()[:-1] + 'X"' + after).encode()
            continue
        for r in _REPLACEMENTS:
            if r != m.group():
                yield (before + r + after).encode()
    for at, ch in enumerate(text):
        # a whole array or object replaced by a value of another type
        if ch in "[{" and at > 0 and text[at - 1] == ":":
            end = _value_end(text, at)
            if end is not None:
                for r in _CONTAINER_REPLACEMENTS:
                    yield (text[:at] + r + text[end:]).encode()
    for m in tokens:
        # a string too long for any length field
        if m.group().startswith('"') and text[m.start() - 1] == ":" and text[m.end()] != ":":
            yield (text[: m.start()] + '"' + "x" * 70000 + '"' + text[m.end() :]).encode()
    for at in range(len(text) + 1):
        if at == len(text) or text[at] in '{}[],:"':
            yield text[:at].encode()
    for at in range(len(text)):
        yield (text[:at] + text[at + 1 :]).encode()
    for at in range(0, len(text) + 1, 3):
        for ins in _INSERTS:
            yield (text[:at] + ins + text[at:]).encode("utf-8")
    yield b"\xef\xbb\xbf" + text.encode()
    yield text.encode().replace(b'"', b'"\xff', 1)
    yield b"[" * 1000 + b"]" * 1000
    yield b""


def json_pairs(text: str, seed: str, n: int = PAIRS_PER_FILE) -> Iterator[bytes]:
    """Two faults at once, at two different values: which one a codec meets
    first is what the single-fault variants cannot show."""
    values = [m for m in _TOKEN.finditer(text) if text[m.end() : m.end() + 1] != ":"]
    if len(values) < 2:
        return
    rng = random.Random(seed)
    for _ in range(n):
        a, b = sorted(rng.sample(range(len(values)), 2))
        ra, rb = rng.choice(_REPLACEMENTS), rng.choice(_REPLACEMENTS)
        ma, mb = values[a], values[b]
        yield (text[: ma.start()] + ra + text[ma.end() : mb.start()] + rb + text[mb.end() :]).encode()


def _value_end(text: str, at: int) -> int | None:
    """The end of the JSON value starting at ``at``."""
    try:
        _, end = json.JSONDecoder().raw_decode(text, at)
    except ValueError:
        return None
    return end


# ------------------------------------------------------------------ comparing


@dataclass
class Disagreement:
    kind: str
    source: str
    op: str
    payload: bytes
    answers: dict[str, Answer]

    def __str__(self) -> str:
        lines = [f"{self.kind} from {self.source}, {self.op} of {self.payload[:120].hex()}"]
        for name, a in self.answers.items():
            lines.append(f"  {name}: {a.status} {a.text[:240]!r}")
        return "\n".join(lines)


@dataclass
class Tally:
    inputs: dict[str, int] = field(default_factory=dict)
    requests: int = 0
    disagreements: list[Disagreement] = field(default_factory=list)
    seconds: float = 0.0


def _same(answers: dict[str, Answer]) -> bool:
    first = next(iter(answers.values()))
    return all(a.status in ("ok", "failure") for a in answers.values()) and all(
        (a.status, a.payload) == (first.status, first.payload) for a in answers.values()
    )


def compare(codecs: Codecs, kind: str, source: str, op: str, payload: bytes, tally: Tally) -> dict[str, Answer]:
    members: list[tuple[str, Requester]] = codecs.exact()
    answers = {name: c.request(op, payload) for name, c in members}
    tally.requests += len(answers)
    if op == "stream":
        # a codec without streaming may skip; the others must agree
        answers = {n: a for n, a in answers.items() if a.status != "skipped"}
    if answers and not _same(answers):
        tally.disagreements.append(Disagreement(kind, source, op, payload, answers))
    return answers


def check_file(codecs: Codecs, kind: str, source: str, data: bytes, tally: Tally) -> None:
    """Strict, lenient and streaming decode agree; accepted files encode back alike."""
    for op in ("decode", "lenient", "stream"):
        answers = compare(codecs, kind, source, op, data, tally)
        if op == "stream" or not answers:
            continue
        first = next(iter(answers.values()))
        if first.status == "ok" and _same(answers):
            enc = compare(codecs, kind, source, "encode", first.payload, tally)
            if op == "decode" and enc and all(a.status == "ok" and a.payload != zero_pads(data) for a in enc.values()):
                tally.disagreements.append(
                    Disagreement(kind, source, "re-encode differs from the accepted file", data, enc)
                )


def inputs(entries: Iterable[Entry], kinds: tuple[str, ...], sample: int) -> Iterator[tuple[str, str, bytes]]:
    counters = dict.fromkeys(kinds, 0)
    for e in entries:
        if e.kind != "valid":
            continue
        data = e.input_path.read_bytes()
        for kind in kinds:
            if kind == "json":
                made = json_variants(e.json_path.read_text("ascii"))
            elif kind == "json-pairs":
                made = json_pairs(e.json_path.read_text("ascii"), e.name)
            else:
                made = {"truncate": truncations, "overwrite": overwrites, "edge": edges}[kind](data)
            for payload in made:
                counters[kind] += 1
                if counters[kind] % sample == 0:
                    yield kind, e.name, payload


def sweep(codecs: Codecs, kinds: tuple[str, ...] = KINDS, sample: int = 1, limit: int = 0) -> Tally:
    tally = Tally()
    start = time.monotonic()
    for kind, source, payload in inputs(load(), kinds, sample):
        tally.inputs[kind] = tally.inputs.get(kind, 0) + 1
        if kind.startswith("json"):
            compare(codecs, kind, source, "encode", payload, tally)
        else:
            check_file(codecs, kind, source, payload, tally)
        if limit and len(tally.disagreements) >= limit:
            break
    tally.seconds = time.monotonic() - start
    return tally


def main(argv: list[str] | None = None) -> int:
    from .suite import close, our_codecs

    ap = argparse.ArgumentParser(prog="python -m ob3d_conformance.sweeps", description=__doc__.split("\n")[0])
    ap.add_argument("--codec", default="all", help=f"comma-separated codecs, or all ({', '.join(NAMES)})")
    ap.add_argument("--sample", type=int, default=1, help="keep every Nth input of each kind (default: all)")
    ap.add_argument("--kinds", default=",".join(KINDS), help=f"comma-separated, of {', '.join(KINDS)}")
    ap.add_argument("--show", type=int, default=10, help="disagreements to print (default 10)")
    args = ap.parse_args(argv)
    names = codec_list(args.codec)
    kinds = tuple(k for k in args.kinds.split(",") if k)
    unknown = [k for k in kinds if k not in KINDS]
    if unknown or args.sample < 1:
        ap.error(f"unknown kind {unknown[0]!r}" if unknown else "--sample must be at least 1")
    codecs = our_codecs(names)
    try:
        tally = sweep(codecs, kinds, args.sample)
    finally:
        close(codecs)
    for d in tally.disagreements[: args.show]:
        print(d)
    counts = ", ".join(f"{n} {k}" for k, n in tally.inputs.items())
    print(
        f"sweep over {', '.join(names)}: {counts} inputs, {tally.requests} requests in {tally.seconds:.1f} s, "
        f"{len(tally.disagreements)} disagreements"
    )
    return 1 if tally.disagreements else 0


if __name__ == "__main__":
    sys.exit(main())
