"""The pinned conformance corpus: build it, and read it back.

    python -m ob3d_conformance.corpus [--check]

writes conformance/corpus/ deterministically from two sources:

- the hand-made cases of handmade.py, bytes typed from the spec's structs;
- one file per tag of the schema, values chosen by rule (no randomness),
  bytes written by the construct oracle, which interprets the schema and
  shares no code with the generated codecs.

MANIFEST.json lists every entry: its name, whether it is valid, its
expected OB3D-JSON or error category, and what it exercises.
"""

from __future__ import annotations

import argparse
import json
import re
import struct
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ob3dgen.paths import DEFAULT_SCHEMA
from ob3dgen.schema.expr import evaluate
from ob3dgen.schema.loader import load_schema
from ob3dgen.schema.model import Field, FloatKind, IntType, Schema, Tag, TagsType

from . import handmade
from .oracle import Oracle
from .testee import canonical

CORPUS = Path(__file__).resolve().parent / "corpus"


@dataclass(frozen=True)
class Entry:
    name: str
    kind: str  # "valid", "invalid" (a file to reject) or "invalid-json" (a text writers reject)
    what: str
    category: str | None = None

    @property
    def input_path(self) -> Path:
        suffix = ".json" if self.kind == "invalid-json" else ".ob3d"
        return CORPUS / ("valid" if self.kind == "valid" else "invalid") / f"{self.name}{suffix}"

    @property
    def json_path(self) -> Path:
        return CORPUS / "valid" / f"{self.name}.json"


def slug(name: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", name.lower()).strip("-")


# ------------------------------------------------------------------ one file per tag


def _single(bits_of: float) -> str:
    return f"{struct.unpack('>I', struct.pack('>f', bits_of))[0]:08x}"


def _values(fields: tuple[Field, ...], state: dict[str, int | None]) -> dict[str, Any]:
    """Model fields with values chosen by rule: 1, 2, 3, ... in field order."""
    out: dict[str, Any] = {}
    k = 0
    for f in fields:
        if f.derived:
            continue
        if isinstance(f.type, TagsType):
            continue
        if f.text:
            out[f.name] = "x\n" if any(g.lines_of == f.name for g in fields) else f"{f.name}"
            if f.count is not None and f.count.kind == "length" and _parallel(f.count.field, fields):
                out[f.name] = (f.name * 2)[: 2 * f.count.factor]  # as long as its parallel arrays
            continue
        if f.count is None:
            n = None
        elif f.count.kind == "fixed":
            n = f.count.value
        elif f.count.kind == "length":
            n = 2 * f.count.factor
        else:
            n = _context(f, state)

        def elem(f: Field = f) -> Any:
            nonlocal k
            k += 1
            if isinstance(f.type, FloatKind):
                return _single(float(k))
            assert isinstance(f.type, IntType)
            return 2 if f.sets_state else min(k, f.type.max_value)

        out[f.name] = elem() if n is None else [elem() for _ in range(n)]
        for var in f.sets_state:
            state[var] = out[f.name]
    for f in fields:  # length fields that set state (PRIM_Points numpts)
        for var in f.sets_state:
            if f.length_of is not None:
                state[var] = len(out[f.length_of]) // f.length_factor
    return out


def _parallel(length: str, fields: tuple[Field, ...]) -> bool:
    """Whether the length field ``length`` sizes more than one array."""
    return any(g.name == length and g.length_shared for g in fields)


def _context(f: Field, state: dict[str, int | None]) -> int:
    assert f.count is not None and f.count.expr is not None
    n = evaluate(f.count.expr, state)
    assert n is not None, f"{f.path}: no state for its size"
    return n


def tag_document(schema: Schema, tag: Tag) -> dict[str, Any]:
    """A document holding `tag` once, in a record of the first chunk that
    lists it, after whatever tag or record field its size rule needs."""
    needs = {v for f in tag.fields if f.count and f.count.kind == "context" for v in f.count.state}
    chunk_name = tag.chunks[0] if tag.chunks else "VERT"
    before: list[Tag] = []
    for var in sorted(needs):
        sv = schema.state_var(var)
        if sv.missing is None:
            continue
        if sv.set_by_tag is not None:
            before.append(schema.tag(sv.set_by_tag))
        elif sv.set_by_chunk is not None:
            chunk_name = sv.set_by_chunk
    chunk = schema.chunk(chunk_name)
    state: dict[str, int | None] = {v.name: v.default for v in schema.state}
    record = _values(chunk.record, state)
    tags = [{"tag": t.name, **_values(t.fields, state)} for t in [*before, tag]]
    record["tags"] = tags
    body = {"id": chunk.name, "records": [record]} if chunk.layout == "counted" else {"id": chunk.name, **record}
    return {"format": "OB3D-JSON/1", "chunks": [body]}


# ------------------------------------------------------------------ building


def entries_and_files(schema: Schema) -> tuple[list[Entry], dict[Path, bytes]]:
    oracle = Oracle(schema)
    entries: list[Entry] = []
    files: dict[Path, bytes] = {}
    for name, (data, expected, what) in sorted(handmade.VALID.items()):
        e = Entry(name, "valid", what)
        entries.append(e)
        files[e.input_path] = data
        files[e.json_path] = canonical(expected).encode("ascii")
    for tag in schema.tags:
        doc = tag_document(schema, tag)
        e = Entry(
            f"tag-{slug(tag.name)}", "valid", f"{tag.name} ({tag.value:#010x}), values by rule, bytes by the oracle"
        )
        entries.append(e)
        files[e.input_path] = oracle.encode(doc)
        files[e.json_path] = canonical(doc).encode("ascii")
    for name, (data, category, why) in sorted(handmade.INVALID.items()):
        e = Entry(name, "invalid", why, category)
        entries.append(e)
        files[e.input_path] = data
    for name, (text, why) in sorted(handmade.INVALID_JSON.items()):
        e = Entry(name, "invalid-json", why, "bad-model")
        entries.append(e)
        files[e.input_path] = text.encode("ascii")
    manifest = {
        "format": "ob3d-conformance-corpus/1",
        "schema_version": schema.info.version,
        "entries": [{"name": e.name, "kind": e.kind, "category": e.category, "what": e.what} for e in entries],
    }
    files[CORPUS / "MANIFEST.json"] = (json.dumps(manifest, indent=1) + "\n").encode("ascii")
    return entries, files


def load() -> list[Entry]:
    """The committed corpus, as its MANIFEST lists it."""
    manifest = json.loads((CORPUS / "MANIFEST.json").read_text())
    return [Entry(e["name"], e["kind"], e["what"], e["category"]) for e in manifest["entries"]]


def main() -> int:
    parser = argparse.ArgumentParser(prog="ob3d_conformance.corpus")
    parser.add_argument("--check", action="store_true", help="exit 1 if the committed corpus differs")
    args = parser.parse_args()
    _, files = entries_and_files(load_schema(DEFAULT_SCHEMA, "schema/ob3d.yaml"))
    stale = [p for p, data in files.items() if not p.exists() or p.read_bytes() != data]
    existing = {p for p in CORPUS.rglob("*") if p.is_file()}
    extra = sorted(existing - set(files))
    if args.check:
        for p in stale:
            print(f"stale: {p.relative_to(CORPUS)}", file=sys.stderr)
        for p in extra:
            print(f"unexpected: {p.relative_to(CORPUS)}", file=sys.stderr)
        return 1 if stale or extra else 0
    for p in stale:
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_bytes(files[p])
    for p in extra:
        p.unlink()
    print(f"{len(stale)} of {len(files)} corpus files written, {len(extra)} removed")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
