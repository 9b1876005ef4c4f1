"""`ob3d show FILE`: a file as a person reads it.

OB3D-JSON is exact and canonical, so it shows a float as its bits and an
enum as its number. This view is for people: chunks, records and tags in
file order, each value as the shortest decimal that reads back to the same
value in its variant (NaN, infinities and -0 spelled out; an extended or
CHARSTRING value with its exact value too), enum members and flags by name,
and with ``--offsets`` the byte offset of every chunk, record and tag. It is
made from the schema and the decoded document: the names shown are the
schema's (those of OB3D-JSON), the types its fields'.
"""

from __future__ import annotations

import enum
from collections.abc import Iterator
from typing import Any

import ob3d
from ob3dgen.codegen.valuetext import double, extended, quoted, single
from ob3dgen.schema.model import Field, Schema, TagsType

from ob3dtools.values import Divisor, divided, divisors, pairs

from .places import Places, places


def float_text(v: Any) -> str:
    if isinstance(v, ob3d.IeeeSingle):
        return single(v.bits)
    if isinstance(v, ob3d.IeeeDouble):
        return double(v.bits)
    if isinstance(v, ob3d.IeeeExtended):
        return extended(v.bits)
    if isinstance(v, ob3d.CharString):
        number = v.value
        return quoted(v.text) + (f" = {number!r}" if number is not None else " (not a number)")
    return str(v.n)  # a whole-number variant: UBYTE, UWORDINT, ULONGINT


class _Shown(str):
    """A value's text, made already."""


def _divided_text(v: Any, d: Divisor) -> _Shown:
    if d.value is None:
        return _Shown(f"{v.n} (not divided: {d.var}={d.written} is not a positive number)")
    return _Shown(f"{v.n}/{d.written} = {v.divided(d.value)!r}")


def value_text(v: Any) -> str:
    """One value as people read it: a flag set by its names, an enum member
    by its name and number, a float by its shortest decimal."""
    if isinstance(v, _Shown):
        return str(v)
    if isinstance(v, enum.IntFlag):
        names = [m.name for m in type(v) if m.value and m.value & v.value == m.value and m.name]
        rest = v.value & ~sum(m.value for m in type(v) if m.name and m.value & v.value == m.value)
        parts = names + ([f"{rest:#x}"] if rest else [])
        return "|".join(parts) if parts else "0"
    if isinstance(v, enum.IntEnum):
        return f"{v.name} ({v.value})" if v.name else f"{v.value} (not a {type(v).__name__} value)"
    if isinstance(v, bool):
        return str(v)
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return quoted(v)
    if isinstance(v, (bytes, bytearray)):
        return v.hex(" ")
    if isinstance(v, list):
        return "[" + ", ".join(value_text(x) for x in v) + "]"
    return float_text(v)


class Paint:
    """ANSI colour for a terminal; plain text otherwise."""

    def __init__(self, on: bool) -> None:
        self.on = on

    def __call__(self, text: str, code: str) -> str:
        return f"\x1b[{code}m{text}\x1b[0m" if self.on else text

    def chunk(self, text: str) -> str:
        return self(text, "1;34")

    def tag(self, text: str) -> str:
        return self(text, "36")

    def dim(self, text: str) -> str:
        return self(text, "2")


class Shower:
    def __init__(self, schema: Schema, doc: ob3d.Document, data: bytes, offsets: bool, paint: Paint) -> None:
        self.schema = schema
        self.doc = doc
        self.data = data
        self.offsets = offsets
        self.paint = paint
        self.places = places(schema, doc, data) if offsets else Places()
        self.settings = ob3d.settings_of(doc)
        # the divisor of each float kind whose PREF line sets one (TIMEBASE, ATTBASE: R6)
        self.bases = divisors(schema, self.settings.values, written_only=True)
        self.tags = {t.name: t for t in schema.tags}
        self.chunks = {c.name: c for c in schema.chunks}

    def at(self, offset: int | None) -> str:
        return self.paint.dim(f"  @{offset}") if self.offsets and offset is not None else ""

    def fields(self, obj: Any, schema_fields: tuple[Field, ...]) -> list[tuple[str, Any]]:
        """(schema name, value) of a model object, in schema order."""
        return [(f.name, v) for f, v in pairs(obj, schema_fields)]

    def lines(self) -> Iterator[str]:
        s = self.schema
        n = len(self.doc.chunks)
        yield f"FORM {s.container.form_type}, {len(self.data) - 8} bytes, {n} chunk{'' if n == 1 else 's'}"
        for index, chunk in enumerate(self.doc.chunks):
            yield from self.chunk(index, chunk)

    def chunk(self, ci: int, chunk: Any) -> Iterator[str]:
        paint, at = self.paint, self.places.at
        if isinstance(chunk, ob3d.RawChunk):
            yield f"{paint.chunk(chunk.id)} (not read: kept as {len(chunk.data)} raw bytes){self.at(at.get((ci,)))}"
            return
        c = self.chunks[type(chunk).ID]
        if c.layout == "single":
            yield f"{paint.chunk(c.name)}{self.at(at.get((ci,)))}"
            yield from self.record(chunk, c.record, (ci, -1), "  ")
            return
        records = chunk.records
        n = len(records)
        yield f"{paint.chunk(c.name)} ({n} record{'' if n == 1 else 's'}){self.at(at.get((ci,)))}"
        for ri, record in enumerate(records):
            yield f"  record {ri}{self.at(at.get((ci, ri)))}"
            yield from self.record(record, c.record, (ci, ri))

    def record(
        self, record: Any, fields: tuple[Field, ...], key: tuple[int, int], indent: str = "    "
    ) -> Iterator[str]:
        named = [f for f in fields if not f.derived]
        for name, v in self.fields(record, fields):
            field = next(f for f in named if f.name == name)
            if not isinstance(field.type, TagsType):
                yield from self.field(indent, name, v)
                continue
            for ti, tag in enumerate(v):
                yield from self.tag(tag, self.places.at.get((*key, ti)), indent)

    def tag(self, tag: Any, tpos: int | None, indent: str) -> Iterator[str]:
        paint = self.paint
        t = self.tags.get(getattr(tag, "NAME", ""))
        if t is None:  # an unknown tag kept in lenient mode
            yield f"{indent}{paint.tag(repr(tag))}{self.at(tpos)}"
            return
        units = {f.name: self.unit(f) for f in t.fields}
        by_name = {f.name: f for f in t.fields}
        pairs = [(n, self.meant(by_name[n], v)) for n, v in self.fields(tag, t.fields)]
        head = f"{indent}{paint.tag(t.name)}"
        if not pairs:
            yield head + self.at(tpos)
        elif len(pairs) == 1:
            yield f"{head}: {value_text(pairs[0][1])}{units[pairs[0][0]]}{self.at(tpos)}"
        elif all(not isinstance(v, list) for _, v in pairs):
            yield f"{head}: " + ", ".join(f"{n}={value_text(v)}{units[n]}" for n, v in pairs) + self.at(tpos)
        else:
            yield head + self.at(tpos)
            for name, v in pairs:
                yield from self.field(indent + "  ", name, v, units[name])

    def meant(self, f: Field, v: Any) -> Any:
        """A whole-number float variant with what it means once divided (R6), where
        the file sets its kind's divisor: ``255/255 = 1``."""
        return divided(f, v, self.bases, _divided_text)

    def unit(self, f: Field) -> str:
        """" degrees": the unit its PREF variable gives (as written, else its default), or ""."""
        if f.unit is None:
            return ""
        var = next(v for v in self.schema.pref.variables if v.name == f.unit)
        value = self.settings.values.get(var.name, var.default)
        return f" {value.lower()}" if value else ""

    def field(self, indent: str, name: str, v: Any, unit: str = "") -> Iterator[str]:
        if isinstance(v, str) and "\n" in v:
            yield f"{indent}{name}:"
            for line in v.split("\n")[: -1 if v.endswith("\n") else None]:
                yield f"{indent}  {quoted(line)}"
            return
        yield f"{indent}{name}: {value_text(v)}{unit}"


def show(schema: Schema, data: bytes, offsets: bool = False, colour: bool = False) -> Iterator[str]:
    """The lines of ``ob3d show``; raises ob3d.Ob3dError for a file the codec refuses."""
    doc = ob3d.decode(data)
    return Shower(schema, doc, data, offsets, Paint(colour)).lines()
