"""Small files of any schema, for the unit tests generated into each tree.

The unit tests that ship inside a generated C or Rust tree used to be
copied, written against one schema's tags, and did not compile for
another.  Now their inputs are made here from the model, by the layouts
alone: a file of one record of the first counted chunk whose
record can be written without knowing state, a count bomb for it, and,
where the schema has an integer array sized by a length field, a record
holding a large one (so that the streaming decoder must grow its window).

Values are the simplest the layouts allow: integers 1 (a length 0),
floats all-zero bytes of their kind's default variant (an empty
charstring), fixed texts of 'a', empty tag lists.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from typing import assert_never

from ob3dgen.schema.expr import evaluate
from ob3dgen.schema.model import Chunk, Enum, Field, FloatKind, IntType, Schema, Tag, TagsType

from .plan import (
    ArrayPlan,
    Fixed,
    FromLength,
    LengthPlan,
    LineCountPlan,
    ScalarPlan,
    TagListPlan,
    TextPlan,
    field_plan,
)


class _Unwritable(Exception):
    """These fields need state that nothing before them gives."""


def _uint(value: int, size: int) -> bytes:
    return value.to_bytes(size, "big")


def _float_zero(kind: FloatKind) -> bytes:
    v = kind.default
    if v.size is None:  # a charstring: its length, zero
        return _uint(0, v.min_size)
    return bytes(v.size)


def _fields(schema: Schema, fields: tuple[Field, ...], state: dict[str, int | None], big: str | None = None,
            n: int = 0, at: list[int] | None = None) -> bytes:  # fmt: skip
    """The bytes of ``fields`` with the simplest values; the array ``big``, if
    named, holds ``n`` elements (its length field says so), and ``at`` gets
    the offsets where its length and its elements start."""
    out = b""
    lengths: dict[str, int] = {}
    for f in fields:
        match field_plan(schema, f, fields):
            case TagListPlan(count_size=size):
                out += _uint(0, size)
            case LengthPlan(type=t) as p:
                count = n // p.factor if p.first.name == big else 0
                if p.first.name == big and at is not None:
                    at.append(len(out))  # where the length of the big array stands
                lengths[f.name] = count
                out += _uint(count, t.size)
                for var in f.sets_state:
                    state[var] = count
            case LineCountPlan(type=t):
                out += _uint(0, t.size)
            case ScalarPlan(elem=IntType() as t):
                out += _uint(1, t.size)
                for var in f.sets_state:
                    state[var] = 1
            case ScalarPlan(elem=kind):  # a float
                assert isinstance(kind, FloatKind)
                out += _float_zero(kind)
            case ArrayPlan() | TextPlan() as p:
                count = _count(p, state, lengths)
                if f.name == big and at is not None:
                    at.append(len(out))
                if isinstance(p, TextPlan):
                    out += b"a" * count
                elif isinstance(p.elem, IntType):
                    out += bytes(count * p.elem.size)
                else:
                    out += _float_zero(p.elem) * count
            case unknown:
                assert_never(unknown)
    return out


def _count(p: ArrayPlan | TextPlan, state: dict[str, int | None], lengths: dict[str, int]) -> int:
    size = p.size
    if isinstance(size, Fixed):
        return size.n
    if isinstance(size, FromLength):
        return lengths[size.field] * size.factor
    value = evaluate(size.expr, state)
    if value is None:
        raise _Unwritable(p.field.path)
    return value


def _fresh(schema: Schema) -> dict[str, int | None]:
    return {v.name: v.default for v in schema.state}


def _chunk_bytes(schema: Schema, chunk: Chunk, records: list[bytes]) -> bytes:
    assert chunk.count_type is not None
    body = _uint(len(records), chunk.count_type.size) + b"".join(records)
    return chunk.name.encode("latin-1") + struct.pack(">I", len(body)) + body + b"\0" * (len(body) % 2)


def form(schema: Schema, *chunks: bytes) -> bytes:
    body = schema.container.form_type.encode("latin-1") + b"".join(chunks)
    return schema.container.form_id.encode("latin-1") + struct.pack(">I", len(body)) + body


@dataclass(frozen=True)
class BigRecord:
    """Records of ``chunk`` whose integer array ``field`` (of the one tag
    ``tag``, or of the record itself when ``tag`` is None) is sized by a
    length: ``small`` holds 3 elements; the large one is ``head``, ``n``
    zero elements of ``elem_size`` bytes, then ``tail``, and its length
    field (``length_size`` bytes) stands at ``length_at`` in ``head``."""

    chunk: Chunk
    tag: Tag | None
    field: Field
    small: bytes
    head: bytes
    elem_size: int
    n: int
    tail: bytes
    length_at: int
    length_size: int


@dataclass(frozen=True)
class Sample:
    chunk: Chunk  # a counted chunk
    record: bytes  # one record of it
    file: bytes  # FORM(chunk with that one record)
    # FORM(chunk claiming the most records its count holds, and no bytes); None: records may be empty
    bomb: bytes | None
    big: BigRecord | None

    @property
    def record_offset(self) -> int:
        """Where the sample's record starts in the file."""
        assert self.chunk.count_type is not None
        return 12 + 8 + self.chunk.count_type.size


def _lone_array(schema: Schema, fields: tuple[Field, ...]) -> Field | None:
    """An integer array sized by a length field that sizes nothing else."""
    for f in fields:
        p = field_plan(schema, f, fields)
        if isinstance(p, ArrayPlan) and isinstance(p.elem, IntType) and isinstance(p.size, FromLength):
            length = next(g for g in fields if g.name == p.size.field)
            lp = field_plan(schema, length, fields)
            if isinstance(lp, LengthPlan) and not lp.others and lp.factor == 1:
                return f
    return None


def _record_with(schema: Schema, chunk: Chunk, tag: Tag | None, arr: Field, n: int, at: list[int]) -> bytes:
    state = _fresh(schema)
    if tag is None:
        return _fields(schema, chunk.record, state, arr.name, n, at)
    head = _fields(schema, chunk.record[:-1], state)
    tags = chunk.record[-1].type
    assert isinstance(tags, TagsType)
    before = head + _uint(1, tags.count_type.size) + _uint(tag.value, 4)
    body = _fields(schema, tag.fields, state, arr.name, n, at)
    at[:] = [len(before) + a for a in at]
    return before + body


def _big(schema: Schema, n: int) -> BigRecord | None:
    for chunk in schema.chunks:
        if chunk.layout != "counted":
            continue
        candidates: list[tuple[Tag | None, Field | None]] = []
        if not any(f.is_tags for f in chunk.record):
            candidates.append((None, _lone_array(schema, chunk.record)))
        elif chunk.record[-1].is_tags and sum(f.is_tags for f in chunk.record) == 1:
            candidates += [(schema.tag(name), _lone_array(schema, schema.tag(name).fields)) for name in chunk.tags]
        for tag, arr in candidates:
            if arr is None:
                continue
            try:
                small = _record_with(schema, chunk, tag, arr, 3, [])
                at: list[int] = []
                large = _record_with(schema, chunk, tag, arr, n, at)
            except _Unwritable:
                continue
            assert isinstance(arr.type, IntType) and len(at) == 2
            length_at, start = at
            end = start + n * arr.type.size
            length = next(f for f in (tag.fields if tag else chunk.record) if f.length_of == arr.name)
            assert isinstance(length.type, IntType)
            return BigRecord(
                chunk, tag, arr, small, large[:start], arr.type.size, n, large[end:], length_at, length.type.size
            )
    return None


def sample(schema: Schema, big: int = 300_000) -> Sample | None:
    """The sample of ``schema``; None when no counted chunk's record can be
    written without state (a test then has nothing to decode)."""
    for chunk in schema.chunks:
        if chunk.layout != "counted":
            continue
        try:
            record = _fields(schema, chunk.record, _fresh(schema))
        except _Unwritable:
            continue
        assert chunk.count_type is not None
        width = chunk.count_type.size
        bomb = None
        if chunk.record_min_size > 0:
            most = (1 << (8 * width)) - 1
            bomb = form(schema, chunk.name.encode("latin-1") + struct.pack(">I", width) + _uint(most, width)
                        + b"\0" * (width % 2))  # fmt: skip
        file = form(schema, _chunk_bytes(schema, chunk, [record]))
        return Sample(chunk, record, file, bomb, _big(schema, big))
    return None


def unnamed_value(e: Enum) -> int | None:
    """A value of ``e``'s type that none of its names stands for (an enum's
    next value; for flags, a bit no flag uses), or None when every one is named."""
    named = {v.value for v in e.values}
    if e.kind == "flags":
        used = 0
        for v in named:
            used |= v
        spare = [1 << b for b in range(8 * e.type.size) if not used & (1 << b)]
        return spare[0] if spare else None
    top = e.type.max_value
    return next((v for v in range(max(named) + 1, top + 1)), None) if max(named) < top else None


@dataclass(frozen=True)
class Showcase:
    """A record the examples build in code: one tag of ``chunk`` whose fields
    are all floats of ``kind``, written as ``variant`` (``pref_line`` selects
    it; empty when the default is chosen or the PREF chunk holds more than
    its text)."""

    chunk: Chunk
    tag: Tag
    kind: FloatKind
    variant: str
    encoding: str
    pref_line: str


def showcase(schema: Schema) -> Showcase | None:
    """The record the examples build: a tag of float arrays written as doubles
    if the schema has one, else the first tag of floats it has."""
    pref = schema.chunk(schema.pref.chunk)
    plain_pref = [f.name for f in pref.model_fields] == [schema.pref.field]
    found: list[tuple[tuple[bool, bool], int, Showcase]] = []
    for chunk in schema.chunks:
        if chunk.layout != "counted" or [f.is_tags for f in chunk.record] != [True]:
            continue
        for name in chunk.tags:
            tag = schema.tag(name)
            plans = [field_plan(schema, f, tag.fields) for f in tag.fields]
            kinds = {f.type.name for f in tag.fields if isinstance(f.type, FloatKind)}
            simple = all(isinstance(p, ScalarPlan) or (isinstance(p, ArrayPlan) and p.fixed) for p in plans)
            if not tag.fields or len(kinds) != 1 or not simple or not all(f.is_float for f in tag.fields):
                continue
            kind = schema.float_kind(kinds.pop())
            for encoding in ("ieee-double", "ieee-single"):
                v = next((v for v in kind.variants if v.encoding == encoding), None)
                if v is None or (v is not kind.default and not plain_pref):
                    continue
                line = "" if v is kind.default else f"{kind.pref}={v.name}\n"
                score = (any(isinstance(p, ArrayPlan) for p in plans), encoding == "ieee-double")
                found.append((score, -len(found), Showcase(chunk, tag, kind, v.name, encoding, line)))
                break
    return max(found, key=lambda x: (x[0], x[1]))[2] if found else None
