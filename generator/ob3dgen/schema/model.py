"""The typed, frozen model of a format schema, built by ``loader``.

Emitters and tools read only this model, never the YAML.  Everything a
generator needs is derived here once (structural lengths, minimum sizes,
which fields set record state), so that templates hold no format logic.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, TypeAlias

from .expr import Expr


def version_key(version: str) -> tuple[int, ...]:
    """A dotted version as numbers, so that 1.10 comes after 1.9."""
    return tuple(int(part) for part in version.split("."))


@dataclass(frozen=True)
class Erratum:
    id: str
    title: str
    impact: Literal["wire", "meaning"]
    source: str
    reading: str
    why: str | None


@dataclass(frozen=True)
class Revision:
    version: str
    date: str
    summary: str
    errata: tuple[str, ...]


@dataclass(frozen=True)
class Publisher:
    """Who publishes the generated packages and where (every package's metadata)."""

    authors: tuple[str, ...]
    homepage: str
    repository: str | None = None
    issues: str | None = None


@dataclass(frozen=True)
class SchemaInfo:
    name: str
    title: str
    revision: int
    errata_level: int
    version: str
    history: tuple[Revision, ...]
    source: str | None = None  # the source text's file name
    attribution: str | None = None  # its copyright and author line
    publisher: Publisher | None = None


@dataclass(frozen=True)
class Container:
    form_id: str
    form_type: str
    doc: str
    source: str | None
    errata: tuple[str, ...]


@dataclass(frozen=True)
class IntType:
    name: str
    size: int
    signed: bool
    doc: str
    errata: tuple[str, ...] = ()

    @property
    def max_value(self) -> int:
        return (1 << (8 * self.size - 1)) - 1 if self.signed else (1 << (8 * self.size)) - 1

    @property
    def min_value(self) -> int:
        return -(1 << (8 * self.size - 1)) if self.signed else 0


Encoding = Literal["ieee-single", "ieee-double", "m68k-extended", "charstring", "uint8", "uint16", "uint32"]


@dataclass(frozen=True)
class FloatVariant:
    name: str
    encoding: Encoding
    size: int | None  # None: variable (CHARSTRING)
    min_size: int
    doc: str
    errata: tuple[str, ...] = ()

    @property
    def is_integer(self) -> bool:
        return self.encoding.startswith("uint")


@dataclass(frozen=True)
class FloatKind:
    name: str
    pref: str
    variants: tuple[FloatVariant, ...]
    default: FloatVariant
    divisor: str | None
    doc: str
    errata: tuple[str, ...] = ()

    @property
    def min_size(self) -> int:
        return min(v.min_size for v in self.variants)

    def variant(self, name: str) -> FloatVariant:
        for v in self.variants:
            if v.name == name:
                return v
        raise KeyError(name)


@dataclass(frozen=True)
class UnitScale:
    """What a value in ``unit`` is in its variable's unit that has no scale:
    (x - offset) * factor / per, where offset and per are numbers or the names
    of number variables (FRAMES: offset STARTFRAME, per FRAMERATE; R41)."""

    unit: str
    offset: str | float | None = None
    factor: float | None = None
    per: str | float | None = None

    @property
    def is_base(self) -> bool:
        return self.offset is None and self.factor is None and self.per is None


@dataclass(frozen=True)
class PrefVariable:
    name: str
    values: tuple[str, ...]
    value_type: str | None
    float_kind: str | None
    default: str | None
    doc: str
    errata: tuple[str, ...] = ()
    units: tuple[UnitScale, ...] = ()  # for a variable that names a unit: how its units convert


@dataclass(frozen=True)
class Pref:
    chunk: str
    field: str
    doc: str
    variables: tuple[PrefVariable, ...]
    errata: tuple[str, ...] = ()


@dataclass(frozen=True)
class ErrorCategory:
    name: str
    phase: Literal["decode", "encode", "io"]
    doc: str


@dataclass(frozen=True)
class StateVar:
    name: str
    set_by_tag: str | None
    set_by_chunk: str | None
    set_by_field: str
    default: int | None
    missing: str | None  # error category when read unset
    doc: str
    errata: tuple[str, ...] = ()


@dataclass(frozen=True)
class EnumValue:
    name: str
    value: int
    doc: str


@dataclass(frozen=True)
class ValueRange:
    start: int
    end: int
    doc: str
    name: str | None = None
    # tag ranges: whether a revision of the base schema may define tags here
    # (the source keeps 0x000B0000 and up for "tags for new chunks added to
    # this spec in the future" as well as for programs)
    revisions: bool = False


@dataclass(frozen=True)
class Enum:
    name: str
    kind: Literal["enum", "flags"]
    type: IntType
    values: tuple[EnumValue, ...]
    reserved: tuple[ValueRange, ...]
    open: bool
    doc: str
    errata: tuple[str, ...] = ()
    # "ours" where the source gives its members as numbers and meanings only and
    # the schema chose their names (R39): the reference marks them so
    names: Literal["source", "ours"] = "source"

    @property
    def distinct(self) -> tuple[EnumValue, ...]:
        """The values with the first name of each: one case per value where a
        target switches on them (two names may share a value)."""
        seen: dict[int, EnumValue] = {}
        for v in self.values:
            seen.setdefault(v.value, v)
        return tuple(seen.values())


@dataclass(frozen=True)
class TagsType:
    """The ``tags`` field type: ``count_type numtags`` then the tags."""

    count_type: IntType
    name: str = "tags"


FieldType: TypeAlias = IntType | FloatKind | TagsType


@dataclass(frozen=True)
class Count:
    """How many elements an array field holds.

    kind ``fixed``: ``value`` elements.  kind ``length``: the earlier field
    ``field`` holds ``len / factor`` and is written from the array (R13).
    kind ``context``: ``expr`` over record state variables ``state``.
    """

    kind: Literal["fixed", "length", "context"]
    source: str
    value: int = 0
    field: str = ""
    factor: int = 1
    expr: Expr | None = None
    state: tuple[str, ...] = ()


@dataclass(frozen=True)
class Ref:
    """What an index field points at (R22): records of ``chunk`` (``self``
    for the chunk the value stands in), or a ``key`` field of its records."""

    chunk: str
    key: str | None = None


@dataclass(frozen=True)
class Field:
    name: str
    type: FieldType
    path: str  # schema path, e.g. /tags/<tag>/fields/0
    count: Count | None = None
    text: bool = False
    # Derived fields are not in the decoded model (R13): a length written
    # from the array `length_of`, or a line count of the text `lines_of`.
    length_of: str | None = None
    length_factor: int = 1
    # Further arrays the same length sizes (parallel arrays), with their
    # factors: each must hold this field's value times its factor.
    length_shared: tuple[tuple[str, int], ...] = ()
    lines_of: str | None = None
    sets_state: tuple[str, ...] = ()
    enum: str | None = None
    flags: str | None = None
    ref: Ref | None = None
    shape: tuple[int | str, ...] = ()
    unit: str | None = None  # the PREF variable naming its unit (ANGLEUNITS): meaning only
    doc: str = ""
    errata: tuple[str, ...] = ()

    @property
    def derived(self) -> bool:
        return self.length_of is not None or self.lines_of is not None

    @property
    def is_array(self) -> bool:
        return self.count is not None

    @property
    def is_tags(self) -> bool:
        return isinstance(self.type, TagsType)

    @property
    def is_float(self) -> bool:
        return isinstance(self.type, FloatKind)

    @property
    def elem_min_size(self) -> int:
        t = self.type
        if isinstance(t, IntType):
            return t.size
        if isinstance(t, FloatKind):
            return t.min_size
        return t.count_type.size

    @property
    def min_size(self) -> int:
        """Bytes this field takes at the least (R28): arrays of a length
        field or of context size may be empty, fixed arrays may not."""
        if self.is_tags:
            return self.elem_min_size
        if self.count is None:
            return self.elem_min_size
        if self.count.kind == "fixed":
            return self.count.value * self.elem_min_size
        return 0


def uses_record_state(fields: tuple[Field, ...]) -> bool:
    """Whether decoding or encoding these fields reads or writes record state
    (R18, R26): a tags list, a field that sets state, or a context count."""
    return any(f.is_tags or f.sets_state or (f.count is not None and f.count.kind == "context") for f in fields)


def uses_floats(schema: Schema) -> bool:
    """Whether some field of the model holds a float kind: a schema without
    one gets no float helpers (each target builds with unused code an error)."""
    fields = [f for t in schema.tags for f in t.model_fields] + [f for c in schema.chunks for f in c.model_fields]
    return any(isinstance(f.type, FloatKind) for f in fields)


@dataclass(frozen=True)
class Tag:
    name: str
    value: int
    base: str
    offset: int
    fields: tuple[Field, ...]
    doc: str
    path: str
    errata: tuple[str, ...] = ()
    requires_before: str | None = None
    # its one float field is the time of the tags after it in its record (R21)
    keyframe_time: bool = False
    chunks: tuple[str, ...] = ()  # chunks whose lists allow it (R19)
    extension: str | None = None
    source: str | None = None  # the source's declaration line, verbatim

    @property
    def model_fields(self) -> tuple[Field, ...]:
        return tuple(f for f in self.fields if not f.derived)

    @property
    def min_size(self) -> int:
        return 4 + sum(f.min_size for f in self.fields)


@dataclass(frozen=True)
class PointRule:
    """A record's ``count`` array holds ``minimum + n*step`` elements (R23):
    ``step`` is the field of the record the ``basis_tag``'s ``basis_field``
    names (a keyed ref), or ``steps`` gives it for a reserved value (R37)."""

    count: str
    basis_tag: str
    basis_field: str
    step: str
    minimum: int
    steps: tuple[tuple[int, int], ...] = ()


@dataclass(frozen=True)
class Rule:
    id: str
    doc: str
    errata: tuple[str, ...] = ()
    points: PointRule | None = None


@dataclass(frozen=True)
class Chunk:
    name: str
    layout: Literal["single", "counted"]
    count_name: str | None
    count_type: IntType | None
    record: tuple[Field, ...]
    tags: tuple[str, ...]
    doc: str
    path: str
    source: str | None = None
    presence: str | None = None
    requires: tuple[str, ...] = ()
    max_occurs: int | None = None
    max_occurs_error: str | None = None
    position: str | None = None
    rules: tuple[Rule, ...] = ()
    errata: tuple[str, ...] = ()

    @property
    def model_fields(self) -> tuple[Field, ...]:
        return tuple(f for f in self.record if not f.derived)

    @property
    def record_min_size(self) -> int:
        return sum(f.min_size for f in self.record)

    @property
    def has_tags(self) -> bool:
        return any(f.is_tags for f in self.record)


@dataclass(frozen=True)
class TagBase:
    name: str
    value: int
    doc: str


@dataclass(frozen=True)
class Extension:
    """A program-specific extension schema: the tag range it owns (R17)."""

    name: str
    title: str
    version: str
    doc: str
    start: int
    end: int
    source_name: str


@dataclass(frozen=True)
class Role:
    """One 3-D fact and where OB3D carries it, for the converters: the field
    ``field`` of tag ``tag`` in records of ``chunk`` (and, for an enum or
    flags field, the member ``value`` that the role writes; for a field with a
    unit, the ``unit`` its values are in)."""

    name: str
    chunk: str
    tag: str | None  # None: a field of the chunk's records themselves
    field: str
    doc: str
    value: int | None = None
    unit: str | None = None  # a value of the field's PREF unit variable: the unit the role's values are in


@dataclass(frozen=True)
class Schema:
    info: SchemaInfo
    container: Container
    types: tuple[IntType, ...]
    float_variants: tuple[FloatVariant, ...]
    float_kinds: tuple[FloatKind, ...]
    pref: Pref
    errors: tuple[ErrorCategory, ...]
    state: tuple[StateVar, ...]
    errata: tuple[Erratum, ...]
    enums: tuple[Enum, ...]
    tag_bases: tuple[TagBase, ...]
    reserved_ranges: tuple[ValueRange, ...]
    chunks: tuple[Chunk, ...]
    tags: tuple[Tag, ...]
    source_name: str
    extensions: tuple[Extension, ...] = ()
    # name part -> its words, where capitals do not split it (`naming: words:`)
    words: tuple[tuple[str, tuple[str, ...]], ...] = ()
    roles: tuple[Role, ...] = ()
    # the source texts' digest (schema/digest.py): what every built program answers
    digest: str = ""

    def role(self, name: str) -> Role:
        for r in self.roles:
            if r.name == name:
                return r
        raise KeyError(f"the schema gives no role {name!r}")

    @property
    def pref_text_offset(self) -> int:
        """Where the PREF text starts in its chunk's body: the fields before it
        are fixed-size, so decoders can name the offending line's offset."""
        offset = 0
        for f in self.chunk(self.pref.chunk).record:
            if f.name == self.pref.field:
                return offset
            assert isinstance(f.type, IntType) and f.count is None, "PREF fields before the text must be fixed"
            offset += f.type.size
        raise AssertionError("PREF text field missing")

    def chunk(self, name: str) -> Chunk:
        for c in self.chunks:
            if c.name == name:
                return c
        raise KeyError(name)

    def tag(self, key: str | int) -> Tag:
        for t in self.tags:
            if t.name == key or t.value == key:
                return t
        raise KeyError(key)

    def enum(self, name: str) -> Enum:
        for e in self.enums:
            if e.name == name:
                return e
        raise KeyError(name)

    def float_kind(self, name: str) -> FloatKind:
        for k in self.float_kinds:
            if k.name == name:
                return k
        raise KeyError(name)

    def state_var(self, name: str) -> StateVar:
        for s in self.state:
            if s.name == name:
                return s
        raise KeyError(name)

    def erratum(self, rid: str) -> Erratum:
        for e in self.errata:
            if e.id == rid:
                return e
        raise KeyError(rid)
