"""The field plan: what each field is, worked out once for every target.

A field of the model is one of a few kinds, and every emitter writes the
same four pieces of code for each (decode, encode, JSON out, JSON in).
Before this module each emitter re-derived the kind from the field's
optional attributes, four times, in three languages.  Now ``field_plan``
decides it once, as a tagged union, and emitters ``match`` on it:

- ``TagListPlan``: a ``tags`` field, its count ``count_size`` bytes wide.
- ``LengthPlan``: a derived length, written from the arrays it sizes
  (``sized``: the first sets it, each later one must agree).
- ``LineCountPlan``: a derived line count of the text ``text``.
- ``ScalarPlan``: one integer or float; an integer may be typed by an
  enum or a flag set (``values``), which the typed models use.
- ``ArrayPlan``: integers or floats, sized by a ``Size``.
- ``TextPlan``: Latin-1 text, sized by a ``Size``; ``line_count`` names
  the field counting its lines, if any.

A ``Size`` is ``Fixed(n)``, ``FromLength(field, factor)`` (an earlier
length field times a factor) or ``FromState(expr, state)`` (an expression
over record state variables, some of which may be unknown when read).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TypeAlias

from ob3dgen.schema.expr import Expr
from ob3dgen.schema.model import Enum, Field, FloatKind, IntType, Schema, StateVar, TagsType


@dataclass(frozen=True)
class Fixed:
    n: int


@dataclass(frozen=True)
class FromLength:
    field: str
    factor: int


@dataclass(frozen=True)
class FromState:
    expr: Expr
    state: tuple[StateVar, ...]

    @property
    def may_be_unknown(self) -> tuple[StateVar, ...]:
        """The variables without a default: reading one unset is an error."""
        return tuple(v for v in self.state if v.missing is not None)


Size: TypeAlias = Fixed | FromLength | FromState


@dataclass(frozen=True)
class TagListPlan:
    field: Field
    count_size: int


@dataclass(frozen=True)
class LengthPlan:
    field: Field
    type: IntType
    sized: tuple[tuple[Field, int], ...]  # (array, factor); the first sets the length

    @property
    def first(self) -> Field:
        return self.sized[0][0]

    @property
    def factor(self) -> int:
        return self.sized[0][1]

    @property
    def others(self) -> tuple[tuple[Field, int], ...]:
        return self.sized[1:]


@dataclass(frozen=True)
class LineCountPlan:
    field: Field
    type: IntType
    text: Field


@dataclass(frozen=True)
class ScalarPlan:
    field: Field
    elem: IntType | FloatKind
    values: Enum | None = None  # the enum or flag set an integer is typed by


@dataclass(frozen=True)
class ArrayPlan:
    field: Field
    elem: IntType | FloatKind
    size: Size

    @property
    def fixed(self) -> bool:
        return isinstance(self.size, Fixed)


@dataclass(frozen=True)
class TextPlan:
    field: Field
    size: Size
    line_count: Field | None


FieldPlan: TypeAlias = TagListPlan | LengthPlan | LineCountPlan | ScalarPlan | ArrayPlan | TextPlan
ModelPlan: TypeAlias = TagListPlan | ScalarPlan | ArrayPlan | TextPlan


def _size(schema: Schema, f: Field) -> Size:
    c = f.count
    assert c is not None
    if c.kind == "fixed":
        return Fixed(c.value)
    if c.kind == "length":
        return FromLength(c.field, c.factor)
    assert c.expr is not None
    return FromState(c.expr, tuple(schema.state_var(name) for name in c.state))


def field_plan(schema: Schema, f: Field, fields: tuple[Field, ...]) -> FieldPlan:
    """The plan of field ``f`` among the fields of its tag or record."""
    by_name = {g.name: g for g in fields}
    t = f.type
    if isinstance(t, TagsType):
        return TagListPlan(f, t.count_type.size)
    if f.length_of is not None:
        assert isinstance(t, IntType)
        sized = ((by_name[f.length_of], f.length_factor), *((by_name[n], k) for n, k in f.length_shared))
        return LengthPlan(f, t, sized)
    if f.lines_of is not None:
        assert isinstance(t, IntType)
        return LineCountPlan(f, t, by_name[f.lines_of])
    if f.count is None:
        named = f.enum or f.flags
        return ScalarPlan(f, t, schema.enum(named) if named else None)
    if f.text:
        counter = next((g for g in fields if g.lines_of == f.name), None)
        return TextPlan(f, _size(schema, f), counter)
    return ArrayPlan(f, t, _size(schema, f))


def typed_value_sets(schema: Schema) -> list[Enum]:
    """The enums and flag sets that type some scalar field of the model, in
    schema order: the ones every target turns into a type of its own."""
    fields = [f for c in schema.chunks for f in c.record] + [f for t in schema.tags for f in t.fields]
    named = {f.enum or f.flags for f in fields if not f.derived and f.count is None and (f.enum or f.flags)}
    return [e for e in schema.enums if e.name in named]


def model_plan(schema: Schema, f: Field, fields: tuple[Field, ...]) -> ModelPlan:
    """The plan of a field the model holds (not a derived length or line count)."""
    p = field_plan(schema, f, fields)
    assert not isinstance(p, (LengthPlan, LineCountPlan)), f"{f.path} is derived"
    return p
