"""The schema as a Kaitai Struct description, ``generated/kaitai/ob3d.ksy``.

Kaitai Struct users get OB3D in their Web IDE and their compiler's targets;
we get the parser they would pick instead of ours, to measure against
(``ob3d bench``) and to check (its values must equal our decoder's on the
corpus, ``tests/compiler/test_kaitai.py``).

The description is a plain structure dumped as YAML, built in the order a
reader meets the bytes: the FORM, its chunks, each chunk's records, their
tags, each tag's fields.  What Kaitai's expression language cannot say, the
description does not pretend to: ``unsaid`` lists it, and the ksy's own
``doc`` repeats it for its readers.

Three things need more than a field list, and each is built the one way
Kaitai allows (expressions can index arrays but not search them, so each
"last value so far" is an instance that looks at the element before it):

- the PREF-selected float variants (R4, R6): PREF governs the whole FORM
  wherever it stands, so ``settings`` scans the chunk headers on its own
  and each float kind's variant is a root instance (``coorfloat`` ...) that
  float fields switch on;
- record state (R18): ``<state>_before``/``<state>_after`` instances on a
  chunk's tag type carry the last setting tag's value along its record; a
  tag whose array is sized by state takes the value as a parameter;
- PREF lines: split at the first ``=``, each line's instance carrying the
  last value of each float-kind variable.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import Any, assert_never

import yaml

from ob3dgen.codegen.naming import chunk_snake, snake
from ob3dgen.ir.plan import (
    ArrayPlan,
    Fixed,
    FromLength,
    FromState,
    LengthPlan,
    LineCountPlan,
    ScalarPlan,
    Size,
    TagListPlan,
    TextPlan,
    field_plan,
)
from ob3dgen.schema import expr as E
from ob3dgen.schema.model import Chunk, Enum, Field, FloatKind, IntType, Schema, StateVar, Tag

from ...targets.common import header_text


def unsaid(schema: Schema) -> tuple[str, ...]:
    """What the description cannot carry, in the words its readers get,
    naming the schema's own PREF chunk, float variants and state-sized tags."""
    out = [
        "Errors: a Kaitai parser stops with its own exception (end of stream, a failed `valid`); "
        "it has none of the toolkit's error categories, offsets or messages (R25).",
        f"{schema.pref.chunk}: names and values are matched as written, in capitals without blanks "
        "(the toolkit also accepts any case and trims blanks, R31).",
    ]

    def named(encoding: str) -> str:
        return " and ".join(v.name for v in schema.float_variants if v.encoding == encoding)

    parts = []
    if named("m68k-extended"):
        parts.append(f"{named('m68k-extended')} is read as its three raw parts")
    if named("charstring"):
        parts.append(f"{named('charstring')} as its text")
    if any(v.is_integer for v in schema.float_variants):
        divisors = " or ".join(f"n / {k.divisor}" for k in schema.float_kinds if k.divisor)
        parts.append("the integer variants as n" + (f" (the value is {divisors})" if divisors else ""))
    if parts:
        listed = parts[0] if len(parts) == 1 else ", ".join(parts[:-1]) + ", and " + parts[-1]
        out.append(f"Float values: {listed}; a NaN read through the Python runtime's f4 may lose its payload.")
    unknowable = []
    for t in schema.tags:
        for var in _state_used(schema, t):
            if var.default is not None:
                continue
            if var.set_by_tag:
                unknowable.append(f"a {t.name} with no {var.set_by_tag} before it")
            else:
                unknowable.append(f"a {t.name} outside {var.set_by_chunk}")
    if unknowable:
        categories = sorted({v.missing for v in schema.state if v.default is None and v.missing})
        out.append(f"Record state that cannot be known ({', '.join(unknowable)}) fails a `valid` check "
                   f"instead of the toolkit's {' or '.join(categories)}.")  # fmt: skip
    out.append(
        "Meaning-level rules (R19, R22, R23: tag lists, index targets, presence and order) are "
        "validation, not parsing, and are left to `ob3d validate`."
    )
    return tuple(out)


_VARIANT_TYPE = {
    "ieee-single": "f4",
    "ieee-double": "f8",
    "m68k-extended": "ieee_extended",
    "charstring": "charstring",
    "uint8": "u1",
    "uint16": "u2",
    "uint32": "u4",
}


class _Literal(str):
    """A string dumped as a YAML block (the ksy's multi-line docs)."""


def _literal(dumper: yaml.SafeDumper, value: _Literal) -> yaml.ScalarNode:
    return dumper.represent_scalar("tag:yaml.org,2002:str", value, style="|")


class _Dumper(yaml.SafeDumper):
    pass


_Dumper.add_representer(_Literal, _literal)


def _doc(text: str) -> dict[str, str]:
    text = " ".join(text.split())
    return {"doc": text} if text else {}


class KaitaiExport:
    name = "kaitai"

    def emit(self, schema: Schema) -> dict[str, str]:
        return {f"{snake(schema.info.name)}.ksy": Description(schema).text(), "README.md": _readme(schema)}


class Description:
    def __init__(self, schema: Schema) -> None:
        self.schema = schema
        self.types: dict[str, dict[str, Any]] = {}
        self.variant_code = {v.name: i + 1 for i, v in enumerate(schema.float_variants)}
        self.tag_state = [s for s in schema.state if s.set_by_tag]
        self.lined_text = False

    # -- the whole ---------------------------------------------------------

    def text(self) -> str:
        return f"# {header_text(self.schema)}\n" + yaml.dump(
            self.tree(), Dumper=_Dumper, sort_keys=False, width=100, allow_unicode=False
        )

    def tree(self) -> dict[str, Any]:
        s, c = self.schema, self.schema.container
        self.types["form_body"] = {
            "seq": [
                {"id": "form_type", "contents": c.form_type},
                {"id": "chunks", "type": "chunk", "repeat": "eos"},
            ]
        }
        self.types["chunk"] = self.chunk_type()
        self.types["chunk_scan"] = {
            "doc": f"The chunk headers alone, read ahead for the {s.pref.chunk} chunk, which governs the "
            "whole FORM (R4).",
            "seq": [{"id": "chunks", "type": "chunk_header(_index)", "repeat": "eos"}],
            "instances": {
                "pref_at": {
                    "value": "chunks.size == 0 ? -1 : chunks.last.pref_at",
                    "doc": f"the {s.pref.chunk} chunk's index, or -1",
                },
                "pref_count": {"value": "chunks.size == 0 ? 0 : chunks.last.pref_count"},
            },
        }
        pref = s.pref.chunk
        self.types["chunk_header"] = {
            "params": [{"id": "idx", "type": "s4"}],
            "seq": [
                {"id": "id", "type": "str", "size": 4},
                {"id": "len_body", "type": "u4"},
                {
                    "id": "body",
                    "size": "len_body",
                    "type": {"switch-on": "id", "cases": {f'"{pref}"': self.chunk_name(pref)}},
                },
                {"id": "pad", "size": "len_body % 2"},
            ],
            "instances": {
                "pref_at": {"value": f'id == "{pref}" ? idx : idx == 0 ? -1 : _parent.chunks[idx - 1].pref_at.as<s4>'},
                "pref_count": {
                    "value": f'(id == "{pref}" ? 1 : 0) + (idx == 0 ? 0 : _parent.chunks[idx - 1].pref_count.as<s4>)'
                },
            },
        }
        for ch in s.chunks:
            self.add_chunk(ch)
        for t in s.tags:
            if t.fields:
                self.types[snake(t.name)] = self.tag_body(t)
        self.add_pref_text()
        self.add_lined_text()
        self.add_float_types()
        return {
            "meta": {
                "id": snake(s.info.name),
                "title": s.info.title,
                "file-extension": snake(s.info.name),
                "license": "MIT",
                "ks-version": "0.10",
                "endian": "be",
                "encoding": "ISO-8859-1",
            },
            "doc": _Literal(self.top_doc()),
            "seq": [
                {"id": "form_id", "contents": c.form_id},
                {"id": "len_form", "type": "u4"},
                {"id": "body", "type": "form_body", "size": "len_form"},
                {
                    "id": "after_form",
                    "size-eos": True,
                    "valid": {"expr": "_.size == 0"},
                    "doc": "nothing may follow the FORM, not even a pad byte (R1)",
                },
                {
                    "id": "one_pref",
                    "size": 0,
                    "valid": {"expr": "settings.pref_count <= 1"},
                    "doc": f"at most one {s.pref.chunk} chunk (R4)",
                },
            ],
            "instances": self.root_instances(),
            "types": self.types,
            "enums": self.enums(),
        }

    def top_doc(self) -> str:
        s = self.schema
        lines = [
            f"{s.info.title} (schema {s.info.version}), as read by the reference toolkit ob3d; every field's",
            "doc gives the schema's meaning, and the errata (R1..) are the toolkit's readings of the source.",
            "",
            "What this description cannot carry:",
        ]
        lines += [f"- {u}" for u in unsaid(s)]
        return "\n".join(lines) + "\n"

    def root_instances(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "settings": {"pos": 12, "size": "len_form - 4", "type": "chunk_scan"},
        }
        pref_type = self.chunk_name(self.schema.pref.chunk)
        for k in self.schema.float_kinds:
            default = self.variant_code[k.default.name]
            out[self.kind_id(k)] = {
                "value": f"settings.pref_at < 0 ? {default} : "
                f"settings.chunks[settings.pref_at].body.as<{pref_type}>.pref_lines.{self.kind_id(k)}",
                "doc": f"which variant {k.pref} selects (R6): the code of enum float_variant",
            }
        return out

    def enums(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "float_variant": {0: "not_in_the_kinds_list"}
            | {self.variant_code[v.name]: snake(v.name) for v in self.schema.float_variants},
            "tag_id": {t.value: snake(t.name) for t in self.schema.tags},
        }
        for e in self.schema.enums:
            if e.kind == "enum":
                out[self.enum_id(e)] = {v.value: snake(v.name) for v in e.distinct}
        return out

    # -- chunks and records --------------------------------------------------

    @staticmethod
    def chunk_name(chunk: str, what: str = "chunk") -> str:
        """A chunk's type of ``what`` (chunk, record, tag): ``vert_record``; an
        ID that starts with a digit, which Kaitai ids may not, goes last: ``record_8svx``."""
        word = chunk_snake(chunk)
        return f"{what}_{word}" if word[0].isdigit() else f"{word}_{what}"

    def chunk_type(self) -> dict[str, Any]:
        cases = {f'"{ch.name}"': self.chunk_name(ch.name) for ch in self.schema.chunks}
        return {
            "doc": "One IFF chunk (R1): an ID, its size, its bytes and a pad byte when the size is odd; "
            "chunks the schema does not define stay bytes (R3).",
            "seq": [
                {"id": "id", "type": "str", "size": 4},
                {"id": "len_body", "type": "u4"},
                {"id": "body", "size": "len_body", "type": {"switch-on": "id", "cases": cases}},
                {"id": "pad", "size": "len_body % 2"},
            ],
        }

    def add_chunk(self, ch: Chunk) -> None:
        leftover = {"id": "leftover", "size-eos": True, "valid": {"expr": "_.size == 0"},
                    "doc": "nothing may follow the last record (R13)"}  # fmt: skip
        name = self.chunk_name(ch.name)
        if ch.layout == "counted":
            assert ch.count_name is not None and ch.count_type is not None
            record = self.chunk_name(ch.name, "record")
            count = snake(ch.count_name)
            self.types[name] = {
                **_doc(ch.doc),
                "seq": [
                    {"id": count, "type": self.int_type(ch.count_type)},
                    {"id": "records", "type": record, "repeat": "expr", "repeat-expr": count},
                    leftover,
                ],
            }
            self.types[record] = {"seq": self.fields(ch.record, owner=ch)}
        else:
            self.types[name] = {**_doc(ch.doc), "seq": [*self.fields(ch.record, owner=ch), leftover]}
        if ch.name == self.schema.pref.chunk:
            # the same bytes as the text field, read again as lines
            text = next(f for f in ch.record if f.name == self.schema.pref.field)
            plan = field_plan(self.schema, text, ch.record)
            assert isinstance(plan, TextPlan)
            known = " and ".join(f"pref_lines.{self.kind_id(k)} != 0" for k in self.schema.float_kinds)
            self.types[name]["seq"].insert(
                -1,
                {
                    "id": "variants_known",
                    "size": 0,
                    "valid": {"expr": known},
                    "doc": "every float kind's value is one of its kind's variants (R6),",
                },
            )
            self.types[name]["instances"] = {
                "pref_lines": {"pos": self.schema.pref_text_offset, "size": self.size(plan.size), "type": "pref_text"}
            }
        if ch.has_tags:
            self.types[self.chunk_name(ch.name, "tag")] = self.tag_type(ch)

    def fields(self, fields: tuple[Field, ...], owner: Chunk | None = None, params: Iterable[str] = ()) -> list[Any]:
        out: list[Any] = []
        for f in fields:
            plan = field_plan(self.schema, f, fields)
            doc = _doc(f.doc + (f" ({', '.join(f.errata)})" if f.errata else ""))
            fid = snake(f.name)
            match plan:
                case TagListPlan(count_size=size):
                    assert owner is not None
                    num = f"num_{fid}"
                    out.append({"id": num, "type": f"u{size}"})
                    out.append(
                        {
                            "id": fid,
                            "type": f"{self.chunk_name(owner.name, 'tag')}(_index)",
                            "repeat": "expr",
                            "repeat-expr": num,
                            **doc,
                        }
                    )
                case LengthPlan(type=t) | LineCountPlan(type=t):
                    out.append({"id": fid, "type": self.int_type(t), **doc})
                case ScalarPlan(elem=elem, values=values):
                    item: dict[str, Any] = {"id": fid, "type": self.elem_type(elem)}
                    if values is not None and values.kind == "enum":
                        item["enum"] = self.enum_id(values)
                    out.append(item | doc)
                case ArrayPlan(elem=elem, size=size):
                    out.append(
                        {
                            "id": fid,
                            "type": self.elem_type(elem),
                            "repeat": "expr",
                            "repeat-expr": self.size(size, owner),
                            **doc,
                        }
                    )
                case TextPlan(size=size, line_count=None):
                    out.append({"id": fid, "type": "str", "size": self.size(size, owner), **doc})
                case TextPlan(size=size, line_count=counter):
                    assert counter is not None
                    # read as lines too, so that their number can be checked against its count (R12)
                    out.append({"id": fid, "type": "lined_text", "size": self.size(size, owner), **doc})
                    out.append({"id": f"{fid}_lines_counted", "size": 0,
                                "valid": {"expr": f"{snake(counter.name)} == {fid}.lines.size"},
                                "doc": f"{counter.name} is the number of lines of {f.name} (R12)"})  # fmt: skip
                    self.lined_text = True
                case unknown:
                    assert_never(unknown)
        return out

    def int_type(self, t: IntType) -> str:
        return f"{'s' if t.signed else 'u'}{t.size}"

    def elem_type(self, elem: IntType | FloatKind) -> Any:
        if isinstance(elem, IntType):
            return self.int_type(elem)
        cases = {self.variant_code[v.name]: _VARIANT_TYPE[v.encoding] for v in elem.variants}
        return {"switch-on": f"_root.{self.kind_id(elem)}", "cases": cases}

    def size(self, size: Size, owner: Chunk | None = None) -> str | int:
        """A size in Kaitai's language.  In a tag, state variables are the tag
        body's parameters; in a record (``owner``), a state variable its own
        chunk sets is that field, and any other its default."""
        match size:
            case FromLength(field=name, factor=factor):
                return snake(name) if factor == 1 else f"{snake(name)} * {factor}"
            case FromState(expr=e):
                if owner is None:
                    return _render(e, lambda name: f"ctx_{name}")
                return _render(e, lambda name: self.state_arg(self.schema.state_var(name), owner, in_record=True))
            case Fixed(n=n):
                return n
            case unknown:
                assert_never(unknown)

    @staticmethod
    def enum_id(e: Enum) -> str:
        """An enum's id: `_enum` keeps it apart from the tag named like it (ABCD_Type's AbcdType)."""
        return f"{snake(e.name)}_enum"

    @staticmethod
    def kind_id(k: FloatKind) -> str:
        return f"{snake(k.pref)}_variant"

    # -- tags ------------------------------------------------------------------

    def tag_type(self, ch: Chunk) -> dict[str, Any]:
        """A chunk's tag: its value, then its fields by value; the record state
        each tag leaves for the next (R18)."""
        cases: dict[str, str] = {}
        for t in self.schema.tags:
            if not t.fields:
                continue
            needs = _state_used(self.schema, t)
            args = ", ".join(self.state_arg(s, ch) for s in needs)
            cases[f"tag_id::{snake(t.name)}"] = snake(t.name) + (f"({args})" if needs else "")
        instances: dict[str, Any] = {}
        for s in self.tag_state:
            assert s.set_by_tag is not None
            setter = self.schema.tag(s.set_by_tag)
            default = -1 if s.default is None else s.default
            setter_id, field = snake(setter.name), snake(s.set_by_field)
            instances[f"{s.name}_after"] = {
                "value": f"tag == tag_id::{setter_id} ? body.as<{setter_id}>.{field} : {s.name}_before"
            }
            instances[f"{s.name}_before"] = {
                "value": f"idx == 0 ? {default} : _parent.{self.tags_field(ch)}[idx - 1].{s.name}_after.as<s8>",
                "doc": s.doc + (" -1: not known." if s.default is None else ""),
            }
        return {
            "params": [{"id": "idx", "type": "s4"}],
            "seq": [
                {"id": "tag", "type": "u4", "enum": "tag_id", "valid": {"in-enum": True},
                 "doc": "a tag the schema does not define leaves the rest of the record unreadable (R17)"},
                {"id": "body", "type": {"switch-on": "tag", "cases": cases}},
            ],
            "instances": instances,
        }  # fmt: skip

    def tags_field(self, ch: Chunk) -> str:
        f = next(f for f in ch.record if f.is_tags)
        return snake(f.name)

    def state_arg(self, s: StateVar, ch: Chunk, in_record: bool = False) -> str:
        """A state variable's value for a tag of ``ch``'s records (or, ``in_record``,
        for a field of the record itself); -1 where it cannot be known."""
        if s.set_by_chunk == ch.name:
            return snake(s.set_by_field) if in_record else f"_parent.{snake(s.set_by_field)}"
        if s.set_by_tag and not in_record:
            return f"{s.name}_before"
        return "-1" if s.default is None else str(s.default)

    def tag_body(self, t: Tag) -> dict[str, Any]:
        needs = _state_used(self.schema, t)
        body: dict[str, Any] = {**_doc(t.doc)}
        if needs:
            body["params"] = [{"id": f"ctx_{s.name}", "type": "s8"} for s in needs]
        seq = []
        for s in needs:
            if s.default is None:
                seq.append({"id": f"{s.name}_known", "size": 0, "valid": {"expr": f"ctx_{s.name} >= 0"},
                            "doc": f"{s.doc} (an error when it cannot be known)"})  # fmt: skip
        body["seq"] = seq + self.fields(t.fields)
        return body

    # -- PREF text and float variants -------------------------------------------

    def add_pref_text(self) -> None:
        instances: dict[str, Any] = {}
        line_instances: dict[str, Any] = {}
        for k in self.schema.float_kinds:
            kid = self.kind_id(k)
            default = self.variant_code[k.default.name]
            instances[kid] = {"value": f"lines.size == 0 ? {default} : lines.last.{kid}"}
            choice = " : ".join(f'value == "{v.name}" ? {self.variant_code[v.name]}' for v in k.variants) + " : 0"
            line_instances[kid] = {
                "value": f'name == "{k.pref}" ? ({choice}) : idx == 0 ? {default} : _parent.lines[idx - 1].{kid}.as<s4>'
            }
        self.types["pref_text"] = {
            "doc": f"{self.schema.pref.chunk} lines (R12), each `NAME=VALUE` and a newline; the last value "
            "of a name counts (R4).",
            "seq": [{"id": "lines", "type": "pref_line(_index)", "terminator": 10, "repeat": "eos"}],
            "instances": instances,
        }
        self.types["pref_line"] = {
            "params": [{"id": "idx", "type": "s4"}],
            "seq": [
                {"id": "name", "type": "str", "terminator": 61, "eos-error": False},
                {"id": "value", "type": "str", "size-eos": True},
            ],
            "instances": line_instances,
        }

    def add_lined_text(self) -> None:
        if self.lined_text:
            self.types["lined_text"] = {
                "doc": "Text of lines, each ending in a newline (R12): `text` whole, and its `lines`.",
                "seq": [{"id": "text", "type": "str", "size-eos": True}],
                "instances": {"lines": {"pos": 0, "type": "str", "terminator": 10, "repeat": "eos"}},
            }

    def add_float_types(self) -> None:
        encodings = {v.encoding for v in self.schema.float_variants}
        if "m68k-extended" in encodings:
            self.types["ieee_extended"] = {
                "doc": "The 68881 96-bit extended float (R7), kept as its three parts.",
                "seq": [
                    {"id": "sign_exponent", "type": "u2", "doc": "sign bit and 15-bit exponent (bias 16383)"},
                    {"id": "spare", "type": "u2", "doc": "zero on write, kept as read"},
                    {"id": "mantissa", "type": "u8", "doc": "64 bits with an explicit integer bit"},
                ],
            }
        if "charstring" in encodings:
            self.types["charstring"] = {
                "doc": "A number written in ASCII decimal (R8): its length, then its text.",
                "seq": [{"id": "len_text", "type": "u2"}, {"id": "text", "type": "str", "size": "len_text"}],
            }


def _state_used(schema: Schema, t: Tag) -> list[StateVar]:
    """The state variables a tag's sizes read, in schema order."""
    names = {n for f in t.fields if f.count is not None and f.count.kind == "context" for n in f.count.state}
    return [s for s in schema.state if s.name in names]


def _render(e: E.Expr, state: Callable[[str], str]) -> str:
    """A count expression in Kaitai's language: fields are their snake-case
    ids, a state variable what ``state`` says it is where the count stands."""
    if isinstance(e, E.Num):
        return str(e.value)
    if isinstance(e, E.CtxRef):
        return state(e.name)
    if isinstance(e, E.FieldRef):
        return snake(e.name)
    left, right = _render(e.left, state), _render(e.right, state)
    if e.op == "*":
        left = f"({left})" if isinstance(e.left, E.BinOp) and e.left.op == "+" else left
        right = f"({right})" if isinstance(e.right, E.BinOp) and e.right.op == "+" else right
    return f"{left} {e.op} {right}"


def _readme(schema: Schema) -> str:
    return "\n".join(
        [
            f"# {schema.info.title} for Kaitai Struct",
            "",
            f"`{snake(schema.info.name)}.ksy` describes {schema.info.title} (schema {schema.info.version}) for",
            "[Kaitai Struct](https://kaitai.io): open it in the Web IDE, or compile it for any of",
            f"its languages (`kaitai-struct-compiler -t python {snake(schema.info.name)}.ksy`). It is generated",
            "from the toolkit's schema by `ob3d generate`, like the codecs beside it; do not edit it.",
            "",
            "It reads every file the toolkit reads, to the same values (checked on the conformance",
            "corpus by the toolkit's tests). What it cannot carry:",
            "",
            *[f"- {u}" for u in unsaid(schema)],
            "",
        ]
    )


__all__ = ["Description", "KaitaiExport", "unsaid"]
