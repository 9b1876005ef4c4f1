"""The record and container plans: the structure every target renders,
worked out once per schema.

``plan_of(schema)`` gives one ``Plan``: a ``RecordPlan`` for each tag and for
each chunk's record (its field plans in wire order, derived fields
included), a ``ChunkPlan`` for each chunk (counted or single record, the tag
list last, whether record state is used), and the ``ContainerPlan`` (the
FORM's ids, the chunk dispatch table, PREF).  Emitters ask it for a field's
plan (``plan.field(f)``) instead of classifying the field again with its
neighbours at every call, and ``ob3d schema plan`` publishes it (with the
lowered operations of ``ops.py``) for generators that are not ours.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass, field
from typing import Literal

from ob3dgen.ir.plan import ArrayPlan, FieldPlan, Fixed, LengthPlan, LineCountPlan, ModelPlan, ScalarPlan, field_plan
from ob3dgen.schema.model import Chunk, Field, IntType, PrefVariable, Schema, Tag, uses_record_state


@dataclass(frozen=True)
class RecordPlan:
    """The fields of one tag or one chunk record, in wire order."""

    path: str  # the schema path of the tag, or of the chunk whose record it is
    fields: tuple[FieldPlan, ...]
    # Record state (R18, R26) is read or written here: a tag list, a field that
    # sets state, or a count from context.  It starts afresh in every record.
    uses_state: bool
    # Decoding names the record's index (a tag list's messages say which record).
    needs_index: bool
    min_size: int  # the bytes of a record whose every array is as short as it may be
    # Every field is an integer or a fixed count of them: the record is always
    # min_size bytes, in every file (a reader can check its size whole).
    fixed: bool

    @property
    def model(self) -> tuple[ModelPlan, ...]:
        """The fields the decoded model holds: the derived ones aside."""
        return tuple(p for p in self.fields if not isinstance(p, (LengthPlan, LineCountPlan)))


@dataclass(frozen=True)
class TagPlan:
    tag: Tag
    record: RecordPlan


@dataclass(frozen=True)
class ChunkPlan:
    chunk: Chunk
    # counted: a count of type ``count_type``, then that many records;
    # single: one record filling the chunk.
    layout: Literal["single", "counted"]
    count_type: IntType | None
    record: RecordPlan
    tags: tuple[str, ...]  # the tags its list names (R19 lets other known tags stand there too)


@dataclass(frozen=True)
class PrefPlan:
    chunk: str  # the chunk whose text field holds the settings
    field: str
    variables: tuple[PrefVariable, ...]


@dataclass(frozen=True)
class ContainerPlan:
    form_id: str  # "FORM"
    form_type: str  # the FORM's type id, OB3D
    # The chunk dispatch table, in schema order: a chunk id not in it is an
    # unknown chunk, kept or refused by the container rules of each codec.
    chunks: tuple[ChunkPlan, ...]
    pref: PrefPlan


@dataclass(frozen=True)
class Plan:
    container: ContainerPlan
    tags: tuple[TagPlan, ...]
    _fields: dict[str, FieldPlan] = field(repr=False, compare=False)

    def field(self, f: Field) -> FieldPlan:
        """The plan of a field of the schema, by its path."""
        return self._fields[f.path]

    def model(self, f: Field) -> ModelPlan:
        """The plan of a field the model holds (not a derived length or line count)."""
        p = self._fields[f.path]
        assert not isinstance(p, (LengthPlan, LineCountPlan)), f"{f.path} is derived"
        return p

    def chunk(self, name: str) -> ChunkPlan:
        return next(c for c in self.container.chunks if c.chunk.name == name)

    def tag(self, name: str) -> TagPlan:
        return next(t for t in self.tags if t.tag.name == name)


def _fixed(p: FieldPlan) -> bool:
    """Whether a field always takes the same bytes: an integer, or integers of a
    fixed count (a float's size is its file's variant's, set by PREF)."""
    if isinstance(p, ScalarPlan):
        return isinstance(p.elem, IntType)
    return isinstance(p, ArrayPlan) and isinstance(p.size, Fixed) and isinstance(p.elem, IntType)


def _record(schema: Schema, path: str, fields: tuple[Field, ...], min_size: int) -> RecordPlan:
    plans = tuple(field_plan(schema, f, fields) for f in fields)
    fixed = all(_fixed(p) for p in plans)
    return RecordPlan(path, plans, uses_record_state(fields), any(f.is_tags for f in fields), min_size, fixed)


def _make(schema: Schema) -> Plan:
    tags = tuple(TagPlan(t, _record(schema, t.path, t.fields, t.min_size)) for t in schema.tags)
    chunks = tuple(
        ChunkPlan(c, c.layout, c.count_type, _record(schema, c.path, c.record, c.record_min_size), c.tags)
        for c in schema.chunks
    )
    pref = PrefPlan(schema.pref.chunk, schema.pref.field, schema.pref.variables)
    container = ContainerPlan(schema.container.form_id, schema.container.form_type, chunks, pref)
    records = [t.record for t in tags] + [c.record for c in chunks]
    fields = {p.field.path: p for r in records for p in r.fields}
    return Plan(container, tags, fields)


# One plan per schema object, made on first asking: a schema is frozen, and the
# entry goes when the schema does (a plan holds its parts, not the schema).
_PLANS: dict[int, tuple[weakref.ref[Schema], Plan]] = {}


def plan_of(schema: Schema) -> Plan:
    """The plan of ``schema``, worked out once.

    >>> from ob3dgen.paths import DEFAULT_SCHEMA
    >>> from ob3dgen.schema.loader import load_schema
    >>> vert = plan_of(load_schema(DEFAULT_SCHEMA)).chunk("VERT")
    >>> vert.layout, vert.count_type.name, vert.record.uses_state
    ('counted', 'ULONG', True)
    """
    held = _PLANS.get(id(schema))
    if held is not None and held[0]() is schema:
        return held[1]
    made = _make(schema)
    key = id(schema)
    _PLANS[key] = (weakref.ref(schema, lambda _ref: _PLANS.pop(key, None)), made)
    return made
