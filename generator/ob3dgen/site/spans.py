"""Which bytes of a valid file belong to which field: the decoded example of
the reference shows a file's hex beside its tree, each range linked to the
schema item it encodes.  Interprets the schema model directly."""

from __future__ import annotations

import struct
from dataclasses import dataclass

from ob3dgen.codegen.valuetext import double, extended, quoted, single
from ob3dgen.schema.expr import evaluate
from ob3dgen.schema.model import Field, FloatKind, IntType, Schema, TagsType


@dataclass(frozen=True)
class Span:
    start: int
    end: int
    label: str
    href: str
    depth: int


def _pref_variants(schema: Schema, text: str) -> dict[str, str]:
    values: dict[str, str] = {}
    for line in text.split("\n"):
        if "=" in line:
            name, value = line.split("=", 1)
            values[name.strip(" \t").upper()] = value.strip(" \t").upper()
    return {k.name: values.get(k.pref, k.default.name) for k in schema.float_kinds}


def _float_text(encoding: str, raw: bytes) -> str:
    """A float's value as ``ob3d show`` writes it: the shortest decimal that reads back to it."""
    bits = int.from_bytes(raw, "big")
    if encoding == "ieee-single":
        return single(bits)
    if encoding == "ieee-double":
        return double(bits)
    if encoding == "m68k-extended":
        return extended(bits)
    if encoding == "charstring":
        return quoted(raw[2:].decode("latin-1"))
    return str(bits)  # a whole-number variant: n, divided by its divisor to give the value


class Walker:
    def __init__(self, schema: Schema, data: bytes, tag_href: str = "tag-{}.html", chunk_href: str = "chunk-{}.html"):
        self.schema = schema
        self.data = data
        self.spans: list[Span] = []
        self.tag_href = tag_href
        self.chunk_href = chunk_href
        self.variants = {k.name: k.default.name for k in schema.float_kinds}
        self.by_value = {t.value: t for t in schema.tags}

    def u32(self, at: int) -> int:
        return int(struct.unpack(">I", self.data[at : at + 4])[0])

    def add(self, start: int, end: int, label: str, href: str, depth: int) -> None:
        self.spans.append(Span(start, end, label, href, depth))

    def walk(self) -> list[Span]:
        d = self.data
        self.add(0, 4, "FORM", "container.html#container", 0)
        self.add(4, 8, f"ckSize {self.u32(4)}", "container.html#container", 0)
        self.add(8, 12, f"form type {self.schema.container.form_type}", "container.html#container", 0)
        heads = []
        pos = 12
        while pos + 8 <= len(d):
            size = self.u32(pos + 4)
            heads.append((pos, d[pos : pos + 4].decode("latin-1"), size))
            pos += 8 + size + (size & 1)
        for pos, ident, size in heads:
            if ident == self.schema.pref.chunk:
                text_start = pos + 8 + 6
                self.variants = _pref_variants(self.schema, d[text_start : pos + 8 + size].decode("latin-1"))
        for pos, ident, size in heads:
            known = {c.name: c for c in self.schema.chunks}.get(ident)
            href = self.chunk_href.format(ident) if known else "json.html#raw"
            self.add(pos, pos + 4, f"chunk {ident}", href, 0)
            self.add(pos + 4, pos + 8, f"ckSize {size}", "container.html#container", 1)
            if known is None:
                self.add(pos + 8, pos + 8 + size, "unknown chunk data, kept verbatim (R3)", "errata.html#R3", 1)
            else:
                self.chunk(known.name, pos + 8)
            if size & 1:
                self.add(pos + 8 + size, pos + 9 + size, "pad byte (R1)", "errata.html#R1", 1)
        return self.spans

    def chunk(self, name: str, pos: int) -> None:
        c = self.schema.chunk(name)
        href = self.chunk_href.format(name)
        count = 1
        if c.layout == "counted":
            count = self.u32(pos)
            self.add(pos, pos + 4, f"{c.count_name} {count}", href + "#record", 1)
            pos += 4
        for i in range(count):
            state: dict[str, int | None] = {v.name: v.default for v in self.schema.state}
            pos = self.fields(c.record, pos, state, href + "#record", 2, f"record {i}: ")

    def fields(
        self, fields: tuple[Field, ...], pos: int, state: dict[str, int | None], href: str, depth: int, prefix: str = ""
    ) -> int:
        local: dict[str, int] = {}
        for f in fields:
            start = pos
            if isinstance(f.type, TagsType):
                n = self.u32(pos)
                self.add(pos, pos + 4, f"{prefix}numtags {n}", href, depth)
                pos += 4
                for _ in range(n):
                    value = self.u32(pos)
                    tag = self.by_value[value]
                    thref = self.tag_href.format(tag.name)
                    self.add(pos, pos + 4, f"tag {tag.name} ({value:#010x})", thref, depth + 1)
                    pos = self.fields(tag.fields, pos + 4, state, thref + "#fields", depth + 2)
                prefix = ""
                continue
            if f.count is None:
                n = 1
            elif f.count.kind == "fixed":
                n = f.count.value
            else:
                assert f.count.expr is not None
                known = evaluate(f.count.expr, state, local)
                assert known is not None, f"{f.path}: the example file must be valid"
                n = known
            if f.text:
                pos += n
            elif isinstance(f.type, IntType):
                if f.count is None:
                    local[f.name] = int.from_bytes(self.data[pos : pos + f.type.size], "big")
                pos += n * f.type.size
            else:  # each float its own range, with its value (and exact bits beside it)
                assert isinstance(f.type, FloatKind)
                variant = f.type.variant(self.variants[f.type.name])
                for k in range(n):
                    size = variant.size if variant.size else 2 + int.from_bytes(self.data[pos : pos + 2], "big")
                    name = f"{f.name}[{k}]" if f.count is not None else f.name
                    shown = _float_text(variant.encoding, self.data[pos : pos + size])
                    self.add(pos, pos + size, f"{prefix}{name} ({f.type.name} {variant.name}) = {shown}", href, depth)
                    prefix = ""
                    pos += size
                continue
            for var in f.sets_state:
                state[var] = local.get(f.name)
            what = "length" if f.length_of else "line count" if f.lines_of else "text" if f.text else f.type.name
            shown = f" = {local[f.name]}" if f.name in local else ""
            self.add(start, pos, f"{prefix}{f.name} ({what}){shown}", href, depth)
            prefix = ""
        return pos
