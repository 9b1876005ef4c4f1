"""`ob3d docs`: the HTML spec reference, built from the schema model.

A static site that works offline and from file:// (no CDN, no framework):
an overview, the container and types, float kinds with worked byte
examples, PREF, one page per chunk (with a byte-layout diagram) and per tag,
the enums, the errata, a numeric index of tag values, a search box, and
OB3D-JSON with a decoded example.  Same schema, same bytes.
"""

from __future__ import annotations

import base64
import dataclasses
import json
import math
import re
import struct
import urllib.parse
from pathlib import Path
from typing import Any, ClassVar

import markupsafe

from ob3dgen import __version__
from ob3dgen.catalog import catalog
from ob3dgen.codegen import templating
from ob3dgen.schema import expr as E
from ob3dgen.schema.model import Chunk, Erratum, Field, FloatKind, IntType, Schema, TagsType

from .inspect import layout_script
from .spans import Walker

TEMPLATES = Path(__file__).resolve().parent / "templates"


def _hexbytes(b: bytes) -> str:
    return " ".join(f"{x:02X}" for x in b)


def extended_bytes(x: float) -> bytes:
    """The 68881 encoding of a finite non-zero double (for the worked examples)."""
    mantissa, exponent = math.frexp(abs(x))  # x = m * 2**e, 0.5 <= m < 1
    sign = 0x8000 if x < 0 else 0
    m64 = int(mantissa * (1 << 64))
    return struct.pack(">HHQ", sign | (exponent - 1 + 16383), 0, m64)


def worked_examples(schema: Schema) -> list[dict[str, str]]:
    """1.0 in every variant, the integer ones with ATTBASE=255."""
    out = []
    for v in schema.float_variants:
        enc = v.encoding
        if enc == "ieee-single":
            data, note = struct.pack(">f", 1.0), "IEEE 754 binary32: sign 0, exponent 127, fraction 0"
        elif enc == "ieee-double":
            data, note = struct.pack(">d", 1.0), "IEEE 754 binary64: sign 0, exponent 1023, fraction 0"
        elif enc == "m68k-extended":
            data, note = extended_bytes(1.0), "exponent 0x3FFF (16383), 16 spare bits 0, mantissa 0x8000000000000000"
        elif enc == "charstring":
            data, note = struct.pack(">H", 3) + b"1.0", 'length 3, then the text "1.0"'
        else:
            size = {"uint8": 1, "uint16": 2, "uint32": 4}[enc]
            data, note = (255).to_bytes(size, "big"), "255, divided by ATTBASE=255"
        out.append({"variant": v.name, "bytes": _hexbytes(data), "note": note})
    return out


_CODE = re.compile(r"`([^`]+)`")
_STRONG = re.compile(r"\*\*([^*]+)\*\*")


def markdown_inline(text: str) -> markupsafe.Markup:
    """The schema's prose as HTML: its Markdown code spans and bold, the rest escaped.

    >>> print(markdown_inline("`ctx.cols` is **3** <by default>"))
    <code>ctx.cols</code> is <strong>3</strong> &lt;by default&gt;
    """
    html = str(markupsafe.escape(text))
    html = _CODE.sub(lambda m: f"<code>{m.group(1)}</code>", html)
    return markupsafe.Markup(_STRONG.sub(lambda m: f"<strong>{m.group(1)}</strong>", html))


@dataclasses.dataclass(frozen=True)
class Example:
    """A file the reference shows decoded: its bytes beside its fields, and its OB3D-JSON."""

    name: str
    data: bytes
    what: str
    json: str


class Site:
    def __init__(self, schema: Schema, examples: tuple[Example, ...] = (), source_text: str | None = None,
                 item_examples: dict[str, Example] | None = None) -> None:  # fmt: skip
        self.schema = schema
        self.examples = examples
        self.item_examples = item_examples or {}  # a tag's or chunk's own worked example, by its name
        self.source_text = source_text  # the source specification, when it is at hand
        self.env = templating.environment(TEMPLATES, autoescape=True)
        self.env.globals.update(site=self, schema=schema, version=__version__)
        self.env.filters["md"] = markdown_inline
        self.env.filters["tag_page"] = self.tag_page

    # -- helpers used by the templates -------------------------------------
    def amending(self, item: Any) -> list[str]:
        """Every erratum that amends a tag or chunk: its own, its fields', its rules', in erratum order."""
        ids = set(item.errata)
        for f in getattr(item, "fields", ()) or getattr(item, "record", ()):
            ids.update(f.errata)
        for r in getattr(item, "rules", ()):
            ids.update(r.errata)
        return [e.id for e in self.schema.errata if e.id in ids]

    def tag_page(self, name: str) -> str:
        return f"tag-{name}.html"

    def chunk_page(self, name: str) -> str:
        return f"chunk-{name}.html"

    def hex(self, v: int) -> str:
        return f"0x{v:08X}"

    def count_text(self, f: Field) -> str:
        if f.count is None:
            return "1"
        c = f.count
        if c.kind == "fixed":
            return str(c.value)
        if c.kind == "length":
            return f"{c.field}" + (f" × {c.factor}" if c.factor != 1 else "") + " (written from the data, R13)"
        return c.source

    def size_text(self, f: Field) -> list[str]:
        """The field's bytes under each float variant (one line for non-floats)."""
        t = f.type
        n = self.count_text(f)
        if isinstance(t, TagsType):
            return [f"{t.count_type.size} bytes (numtags), then the tags"]
        if isinstance(t, IntType):
            return [f"{t.size} bytes" if f.count is None else f"{n} × {t.size} bytes"]
        assert isinstance(t, FloatKind)
        out = []
        for v in t.variants:
            each = (f"{v.size} byte" + ("s" if v.size != 1 else "")) if v.size else "2 + length bytes"
            out.append(f"{v.name}: {each}" + ("" if f.count is None else f" each, × {n}"))
        return out

    def type_link(self, f: Field) -> str:
        t = f.type
        if isinstance(t, FloatKind):
            return f"floats.html#{t.name}"
        if isinstance(t, TagsType):
            return "container.html#tags"
        return f"container.html#{t.name}"

    def errata_for(self, rid: str) -> list[tuple[str, str]]:
        """(label, href) of every item that lists an erratum."""
        s = self.schema
        out: list[tuple[str, str]] = []
        if rid in s.container.errata:
            out.append(("the container", "container.html#container"))
        for k in s.float_kinds:
            if rid in k.errata:
                out.append((k.name, f"floats.html#{k.name}"))
        for v in s.float_variants:
            if rid in v.errata:
                out.append((f"variant {v.name}", "floats.html#variants"))
        for pv in s.pref.variables:
            if rid in pv.errata:
                out.append((f"PREF {pv.name}", f"pref.html#{pv.name}"))
        for c in s.chunks:
            if rid in c.errata or any(rid in f.errata for f in c.record):
                out.append((f"chunk {c.name}", self.chunk_page(c.name)))
        for t in s.tags:
            if rid in t.errata or any(rid in f.errata for f in t.fields):
                out.append((t.name, self.tag_page(t.name)))
        for e in s.enums:
            if rid in e.errata:
                out.append((e.name, f"enums.html#{e.name}"))
        for sv in s.state:
            if rid in sv.errata:
                out.append((f"state {sv.name}", "container.html#state"))
        return out

    PX = 24  # pixels per byte: the diagrams are drawn to scale
    ROW = 16  # bytes a row: 384 px, which a phone's column shows at nine tenths
    PITCH = 78  # px from one row to the next: the offsets above, the box, a gap
    CHAR = 6.7  # px a character of the diagrams' 11 px monospace labels (0.6 em) and a margin
    PAD = 8  # px a label keeps clear of its box's sides

    def layout_variants(self, fields: tuple[Field, ...]) -> list[str]:
        """The float variants a switch offers for a layout: every variant some float field may take."""
        kinds = [f.type for f in fields if isinstance(f.type, FloatKind)]
        seen: list[str] = []
        for v in self.schema.float_variants:
            if any(v in k.variants for k in kinds) and v.name not in seen:
                seen.append(v.name)
        default = kinds[0].default.name if kinds else None
        return sorted(seen, key=lambda n: n != default)  # the default first

    def context_default(self, f: Field) -> int | None:
        """How many elements a context-sized array holds when no earlier tag set
        its state (R18, R26): the count evaluated with the state's defaults, or
        None where a variable has none (its size cannot be known)."""
        assert f.count is not None and f.count.expr is not None
        defaults = {v.name: v.default for v in self.schema.state}
        return E.evaluate(f.count.expr, defaults)

    def layout_parts(self, fields: tuple[Field, ...], head: tuple[tuple[str, str, int], ...] = (),
                     variant: str | None = None, tail: tuple[tuple[str, str, int, str], ...] = ()
                     ) -> list[tuple[str, str, int, bool, str]]:  # fmt: skip
        """(name, type, bytes drawn, variable, size text) of each part of a layout:
        ``head`` (the tag value, or a chunk's header and count), the fields in file
        order with every float in ``variant`` where its kind allows it (else its
        kind's default), then ``tail``, whose parts (name, type, bytes drawn, what
        its size is) vary."""
        parts: list[tuple[str, str, int, bool, str]] = []
        for name, typ, size in head:
            parts.append((name, typ, size, False, f"{size} B"))
        for f in fields:
            if f.is_tags:
                assert isinstance(f.type, TagsType)
                n = f.type.count_type.size
                parts.append(("numtags", f.type.count_type.name, n, False, f"{n} B"))
                parts.append((f.name, "tags", 4, True, "4 + data each"))
                continue
            if isinstance(f.type, FloatKind):
                chosen = next((v for v in f.type.variants if v.name == variant), f.type.default)
                elem, elem_var = chosen.size or chosen.min_size, chosen.size is None
                typ = f"{f.type.name} {chosen.name}"
            else:
                assert isinstance(f.type, IntType)
                elem, elem_var, typ = f.type.size, False, f.type.name
            plus = "+" if elem_var else ""
            if f.text:
                parts.append((f.name, "text", 3, True, "length bytes"))
            elif f.count is None:
                parts.append((f.name, typ, elem, elem_var, f"{elem}{plus} B"))
            elif f.count.kind == "fixed":
                n = f.count.value or 0
                parts.append((f"{f.name}[{n}]", typ, n * elem, elem_var, f"{n} × {elem}{plus} B"))
            elif f.count.kind == "context" and (n := self.context_default(f) or 0) > 0:
                # drawn at the size it has by default; the page states the rule beside the figure
                name = f"{f.name}[{self.count_text(f)}]"
                parts.append((name, typ, n * elem, True, f"{n} × {elem}{plus} B by default"))
            else:
                parts.append((f"{f.name}[{self.count_text(f)}]", typ, elem, True, f"{elem}{plus} B each"))
        for name, typ, drawn, size_text in tail:
            parts.append((name, typ, drawn, True, size_text))
        return parts

    def fields_size(self, fields: tuple[Field, ...], variant: str | None) -> tuple[int, bool]:
        """The bytes of these fields at the least, every float in ``variant`` where its
        kind allows it (else its kind's default), and whether that is all they can take:
        an array of a length or of context may be empty (R28), tags and texts vary."""
        total, exact = 0, True
        for f in fields:
            if isinstance(f.type, TagsType):
                total, exact = total + f.type.count_type.size, False
                continue
            if isinstance(f.type, FloatKind):
                chosen = next((v for v in f.type.variants if v.name == variant), f.type.default)
                elem, fixed = chosen.size or chosen.min_size, chosen.size is not None
            else:
                assert isinstance(f.type, IntType)
                elem, fixed = f.type.size, True
            if f.text or (f.count is not None and f.count.kind != "fixed"):
                exact = False
                continue
            total += elem * (f.count.value if f.count is not None else 1)
            exact = exact and fixed
        return total, exact

    def tag_size_text(self, fields: tuple[Field, ...], head: int = 4) -> str:
        """How many bytes a tag takes in all, its value included: exactly or at least,
        for each float variant its floats may take."""

        def amount(n: int, exact: bool) -> str:
            return f"{n}" if exact else f"at least {n}"

        variants = self.layout_variants(fields)
        if not variants:
            n, exact = self.fields_size(fields, None)
            return f"{'exactly' if exact else 'at least'} {n + head} bytes in all"
        groups: dict[tuple[int, bool], list[str]] = {}  # variants of the same size named together
        for k, v in enumerate(variants):
            n, exact = self.fields_size(fields, v)
            groups.setdefault((n + head, exact), []).append(f"{v} (the default)" if k == 0 else v)
        if len(groups) == 1:
            [(n, exact)] = groups
            return f"{'exactly' if exact else 'at least'} {n} bytes in all, whatever the variant of its floats"
        shown = [f"{amount(n, exact)} as {', '.join(names[:-1]) + ' or ' if names[:-1] else ''}{names[-1]}"
                 for (n, exact), names in groups.items()]  # fmt: skip
        return "in all: " + "; ".join(shown).replace(" as ", " bytes with floats as ", 1)

    def fits(self, text: str, width: int) -> bool:
        """Whether a label sits inside a box ``width`` px wide, whole."""
        return len(text) * self.CHAR + self.PAD <= width

    def layout_svg(
        self, fields: tuple[Field, ...], head: tuple[tuple[str, str, int], ...] = (), variant: str | None = None,
        tail: tuple[tuple[str, str, int, str], ...] = (),
    ) -> dict[str, Any]:  # fmt: skip
        """A byte layout drawn to scale in rows of ROW bytes, a part that does not end
        in its row going on in the next (so the figure fits a phone's column and
        prints within the page): each part says its offset while the offsets are
        fixed; variable parts are dashed. A label is never cut: a part too narrow
        for its name, type and size shows a number, and the key under the figure
        says them."""
        boxes: list[dict[str, Any]] = []
        key: list[dict[str, Any]] = []
        x, row, offset, known = 0, 0, 0, True
        for name, typ, size, variable, size_text in self.layout_parts(fields, head, variant, tail):
            segments: list[dict[str, Any]] = []
            part = {"name": name, "type": typ, "size": size_text, "bytes": size, "dashed": variable,
                    "at": str(offset) if known else "", "segments": segments}  # fmt: skip
            left = size
            while left > 0:
                if x == self.ROW:
                    x, row = 0, row + 1
                n = min(left, self.ROW - x)
                segments.append({"x": x * self.PX, "y": row * self.PITCH + 16, "w": n * self.PX,
                                 "first": left == size, "labels": ()})  # fmt: skip
                x, left = x + n, left - n
            widest = max(segments, key=lambda g: int(g["w"]))  # the labels go where there is most room
            labels = (name, typ, size_text)
            if all(self.fits(t, widest["w"]) for t in labels if t):
                widest["labels"] = labels
            else:
                key.append({"n": len(key) + 1, "name": name, "type": typ, "size": size_text})
                widest["labels"] = (str(len(key)), "", "")
            boxes.append(part)
            offset += size
            known = known and not variable
        width = self.ROW * self.PX + 2 if row else x * self.PX + 2
        return {"boxes": boxes, "key": key, "width": width, "height": (row + 1) * self.PITCH, "variant": variant}

    def layouts(self, fields: tuple[Field, ...], head: tuple[tuple[str, str, int], ...] = (),
                tail: tuple[tuple[str, str, int, str], ...] = ()) -> list[dict[str, Any]]:  # fmt: skip
        """One to-scale layout per float variant a reader can switch to (one, without floats)."""
        variants: list[str | None] = [*self.layout_variants(fields)] or [None]
        return [self.layout_svg(fields, head, v, tail) for v in variants]

    def tag_head(self) -> tuple[tuple[str, str, int], ...]:
        return (("tag value", "ULONG", 4),)

    def chunk_head(self, c: Chunk) -> tuple[tuple[str, str, int], ...]:
        head: tuple[tuple[str, str, int], ...] = (("ID", "ID[4]", 4), ("ckSize", "ULONG", 4))
        if c.layout == "counted" and c.count_type is not None:
            head += ((c.count_name or "count", c.count_type.name, c.count_type.size),)
        return head

    def enum_of(self, f: Field) -> str | None:
        return f.enum or f.flags

    def users(self, enum: str | None = None, kind: str | None = None) -> list[tuple[str, str]]:
        """(label, link) of every tag and chunk field typed by an enum or flag set, or of a float kind."""
        out = []
        owners = [(t.name, self.tag_page(t.name), t.fields) for t in self.schema.tags]
        owners += [(c.name, self.chunk_page(c.name), c.record) for c in self.schema.chunks]
        for name, page, fields in owners:
            for f in fields:
                typed = self.enum_of(f) == enum if enum else isinstance(f.type, FloatKind) and f.type.name == kind
                if typed:
                    out.append((f"{name}.{f.name}", f"{page}#field-{f.name}"))
        return out

    def search_index(self) -> str:
        items: list[dict[str, Any]] = []
        s = self.schema
        for t in s.tags:
            doc = f"{t.doc} {t.source or ''}".strip()
            items.append({"n": t.name, "v": self.hex(t.value), "d": doc, "u": self.tag_page(t.name), "k": "tag"})
            for f in t.fields:
                where = f"{self.tag_page(t.name)}#field-{f.name}"
                items.append({"n": f.name, "v": "", "d": f"{t.name}: {f.doc or f.type.name}", "u": where, "k": "field"})
        for b in s.tag_bases:  # a tag value no tag has still finds its family
            items.append({"n": b.name, "v": self.hex(b.value), "d": b.doc, "u": "values.html", "k": "tag base"})
        for band in s.reserved_ranges:
            items.append({"n": band.name, "v": self.hex(band.start), "e": self.hex(band.end), "d": band.doc,
                          "u": "values.html", "k": "reserved range"})  # fmt: skip
        for c in s.chunks:
            items.append({"n": c.name, "v": "", "d": c.doc, "u": self.chunk_page(c.name), "k": "chunk"})
            if c.count_name:
                doc = f"{c.name}: the number of records, a {c.count_type.name if c.count_type else ''} before them"
                items.append({"n": c.count_name, "v": "", "d": doc, "u": self.chunk_page(c.name), "k": "record count"})
            for f in c.record:
                where = f"{self.chunk_page(c.name)}#field-{f.name}"
                items.append({"n": f.name, "v": "", "d": f"{c.name}: {f.doc or f.type.name}", "u": where, "k": "field"})
        for r in s.errata:
            prose = f"{r.title}. {r.reading}"
            items.append({"n": r.id, "v": "", "d": prose, "u": f"errata.html#{r.id}", "k": "erratum"})
        for en in s.enums:
            items.append({"n": en.name, "v": "", "d": en.doc, "u": f"enums.html#{en.name}", "k": "enum"})
            for v in en.values:
                shown = f"0x{v.value:08X}" if en.kind == "flags" else str(v.value)
                where = f"enums.html#{en.name}-{v.name}"
                items.append({"n": v.name, "v": shown, "d": f"{en.name}: {v.doc}", "u": where, "k": "enum member"})
        for k in s.float_kinds:
            items.append({"n": k.name, "v": "", "d": k.doc, "u": f"floats.html#{k.name}", "k": "float kind"})
        for fv in s.float_variants:
            where = f"floats.html#variant-{fv.name}"
            items.append({"n": fv.name, "v": "", "d": fv.doc, "u": where, "k": "float variant"})
        for pv in s.pref.variables:
            items.append({"n": pv.name, "v": "", "d": pv.doc, "u": f"pref.html#{pv.name}", "k": "PREF variable"})
        header = (("ID", "the chunk's four-character ID"), ("ckSize", "the bytes of data after it, pad not counted"))
        for head, what in header:
            doc = f"Every chunk's header: {what}. {s.container.doc}"  # the IFF-85 header, the same in every schema
            items.append({"n": head, "v": "", "d": doc, "u": "container.html#container", "k": "chunk header"})
        for e in s.errors:
            where = f"messages.html#category-{e.name}"
            items.append({"n": e.name, "v": "", "d": e.doc, "u": where, "k": "error category"})
        for m in catalog.messages():  # found by their words, and by a whole error line pasted
            text = m.filled(self.schema)
            pattern, literal = self.message_pattern(text, dict(m.params))
            item = {"n": m.id, "v": "", "d": text, "u": f"messages.html#message-{m.id}", "k": "message"}
            items.append(item | ({"p": pattern, "l": literal} if literal >= 12 else {}))
        for w in catalog.findings().values():
            items.append({"n": w.id, "v": w.rule, "d": w.text, "u": f"messages.html#finding-{w.id}", "k": "finding"})
        return "window.OB3D_INDEX = " + json.dumps(items, ensure_ascii=True, separators=(",", ":")) + ";\n"

    # what each kind of message parameter is in an error line (messages.html says the kinds)
    _PARAM_PATTERNS: ClassVar[dict[str, str]] = {"count": r"\d+", "int": r"-?\d+", "hex8": "[0-9a-f]{8}", "text": ".+?"}

    @classmethod
    def message_pattern(cls, text: str, params: dict[str, str]) -> tuple[str, int]:
        r"""A JavaScript regular expression an error line of this message matches, and
        how many literal characters it holds (a message of few is not matched whole).

        >>> print(*Site.message_pattern("tag 0x{v} (R17)", {"v": "hex8"}))
        tag 0x[0-9a-f]{8}(?: \(R17\))? 12
        """
        out, literal = [], 0
        for k, piece in enumerate(re.split(r"\{([A-Za-z_]+)\}", text)):
            if k % 2:
                out.append(cls._PARAM_PATTERNS[params.get(piece, "text")])
            else:
                out.append(re.sub(r"[.*+?^${}()|[\]\\/]", lambda m: "\\" + m.group(0), piece))
                literal += len(piece)
        pattern = "".join(out)
        # an erratum the message cites at its end is often left off what is pasted
        cited = re.search(r" \\\(R\d+[a-z]?\\\)$", pattern)
        return (pattern[: cited.start()] + f"(?:{cited.group(0)})?" if cited else pattern), literal

    def source_lines(self) -> list[tuple[int, str, list[tuple[str, str]]]]:
        """The source text's lines, each with the tag or chunk it declares and the errata that amend it."""
        if self.source_text is None:
            return []
        tags = {t.name: t for t in self.schema.tags}
        head = re.compile(r"^([A-Za-z0-9]+_[A-Za-z0-9_]+) \d+\b")
        flat_lines = [" ".join(line.split()) for line in self.source_text.splitlines()]
        # a chunk's declaration is where its struct starts: the first line holding the
        # first words of the schema's copy (the source's structs run over lines)
        chunk_at: dict[int, Chunk] = {}
        for c in self.schema.chunks:
            words = (c.source or "").split()
            for n in range(min(len(words), 3), 1, -1):
                start = " ".join(words[:n])
                hit = next((k for k, flat in enumerate(flat_lines) if start in flat), None)
                if hit is not None:
                    chunk_at.setdefault(hit, c)
                    break
        # the PREF table: the run of lines that each start with a PREF variable's name
        # (a lone line starting so is a field of a struct: "FLOAT thetamax;")
        pref = {pv.name: pv for pv in self.schema.pref.variables}
        kinds = {k.name: k for k in self.schema.float_kinds}
        starts = [bool(flat.split()) and flat.split()[0] in pref for flat in flat_lines]
        table: set[int] = set()
        run: list[int] = []
        for k, starting in enumerate([*starts, False]):
            if starting:
                run.append(k)
                continue
            if len(run) >= 3:
                table.update(run)
            run = []
        quotes = [(rid, q.casefold()) for rid, q in self.erratum_quotes()]
        out = []
        for n, (line, flat) in enumerate(zip(self.source_text.splitlines(), flat_lines, strict=True), 1):
            notes: list[tuple[str, str]] = []
            m = head.match(line)
            if m and m.group(1) in tags:
                t = tags[m.group(1)]
                notes.append((t.name, self.tag_page(t.name)))
                notes += [(r, f"errata.html#{r}") for r in self.amending(t)]
            if (declared := chunk_at.get(n - 1)) is not None:
                notes.append((declared.name, self.chunk_page(declared.name)))
                linked = {label for label, _ in notes}
                notes += [(r, f"errata.html#{r}") for r in self.amending(declared) if r not in linked]
            if n - 1 in table:
                name = flat.split()[0]
                notes.append((name, f"pref.html#{name}"))
                ids = set(pref[name].errata) | set(kinds[name].errata if name in kinds else ())
                notes += [(e.id, f"errata.html#{e.id}") for e in self.schema.errata if e.id in ids]
            for rid, q in quotes:
                if q in flat.casefold() and (rid, f"errata.html#{rid}") not in notes:
                    notes.append((rid, f"errata.html#{rid}"))
            out.append((n, line, notes))
        return out

    def erratum_quotes(self) -> list[tuple[str, str]]:
        """(erratum, a piece of the source it quotes): what it says the source printed,
        whole, and each quotation in it (a piece shorter than 12 characters could
        stand anywhere and is left out), and each part of it between "..." (of 16
        characters or more: a struct's parts recur in every struct)."""
        out = []
        for e in self.schema.errata:
            text = " ".join(e.source.split())
            quoted = [text.rstrip("."), *re.findall(r"'([^']+)'", text), *re.findall(r'"([^"]+)"', text),
                      *re.findall(r"`([^`]+)`", text)]  # fmt: skip
            parts = text.replace("`", "").split("...") if "..." in text else []
            pieces = [(q, 12) for q in quoted] + [(p, 16) for p in parts]
            for q in dict.fromkeys(q.strip(" .") for q, least in pieces if len(q.strip(" .")) >= least):
                out.append((e.id, q))
        return out

    def refines(self, e: Erratum) -> str | None:
        """The erratum another one starts from, where what it says the source printed is an erratum's words."""
        m = re.match(r"(R\d+[a-z]?)\b", e.source)
        return m.group(1) if m and any(r.id == m.group(1) for r in self.schema.errata) else None

    def erratum_lines(self) -> dict[str, list[int]]:
        """The source lines each erratum is linked at."""
        at: dict[str, list[int]] = {e.id: [] for e in self.schema.errata}
        for n, _, notes in self.source_lines():
            for label, href in notes:
                if href.startswith("errata.html#"):
                    at[label].append(n)
        return at

    def worked_example(self, item: str, page: str) -> dict[str, Any] | None:
        """A tag's or chunk's worked example: the corpus file, its rows with those of
        this item marked, and the inspector's address that opens it."""
        e = self.item_examples.get(item)
        if e is None:
            return None
        rows = self.example_rows(e)
        for r in rows:
            r["this"] = r["href"].split("#")[0] == page
        opened = urllib.parse.urlencode({"name": f"{e.name}.ob3d", "bytes": base64.b64encode(e.data).decode("ascii")})
        return {"example": e, "rows": rows, "inspect": f"inspect.html#{opened}"}

    def example_rows(self, example: Example) -> list[dict[str, Any]]:
        data = example.data
        rows = []
        for i, s in enumerate(Walker(self.schema, data).walk()):
            rows.append(
                {
                    "id": f"{example.name}-b{i}",
                    "start": s.start,
                    "end": s.end,
                    "hex": _hexbytes(data[s.start : s.end]),
                    "label": s.label,
                    "href": s.href,
                    "depth": s.depth,
                }
            )
        return rows

    # -- pages -----------------------------------------------------------
    def pages(self) -> dict[str, str]:
        s = self.schema
        out: dict[str, str] = {}

        def page(name: str, template: str, **ctx: Any) -> None:
            out[name] = self.env.get_template(template).render(page=name, **ctx)

        page("index.html", "index.html.j2")
        page("container.html", "container.html.j2")
        page("reader.html", "reader.html.j2")
        page("floats.html", "floats.html.j2", examples=worked_examples(s))
        page("pref.html", "pref.html.j2")
        page("enums.html", "enums.html.j2")
        page("errata.html", "errata.html.j2")
        page("values.html", "values.html.j2")
        filled = [(m, m.filled(s)) for m in catalog.messages()]
        page("messages.html", "messages.html.j2", messages=filled, phrases=catalog.phrases(),
             findings=list(catalog.findings().values()), forms=catalog.finding_forms())  # fmt: skip
        page("source.html", "source.html.j2", lines=self.source_lines())
        shown = [(e, self.example_rows(e)) for e in self.examples]
        page("json.html", "json.html.j2", examples=shown)
        for c in s.chunks:
            more = (("more records", "", 4, "each as this one"),) if c.layout == "counted" else ()
            layouts = self.layouts(c.record, self.chunk_head(c), (*more, ("pad", "UBYTE", 1, "0 or 1 B")))
            name = self.chunk_page(c.name)
            page(name, "chunk.html.j2", chunk=c, layouts=layouts, worked=self.worked_example(c.name, name))
        for t in s.tags:
            name = self.tag_page(t.name)
            page(name, "tag.html.j2", tag=t, layouts=self.layouts(t.fields, self.tag_head()),
                 worked=self.worked_example(t.name, name))  # fmt: skip
        page("inspect.html", "inspect.html.j2")
        out["inspect.js"] = (TEMPLATES / "inspect.js").read_text()
        out["inspect-layout.js"] = layout_script(s)
        out["search.js"] = self.search_index() + (TEMPLATES / "search.js").read_text()
        out["page.js"] = (TEMPLATES / "page.js").read_text()
        out["style.css"] = (TEMPLATES / "style.css").read_text()
        out["schema.json"] = schema_json(s)
        for name in [n for n in out if n.endswith(".html") and n != "inspect.html"]:
            out[name] = number_sections(out[name])
        out["all.html"] = one_page(s, out)
        return out


def schema_json(schema: Schema) -> str:
    """The schema as the generator reads it (after the loader's passes), as JSON."""

    def plain(v: object) -> object:
        if isinstance(v, frozenset | set):
            return sorted(v, key=str)
        return str(v)

    return json.dumps(dataclasses.asdict(schema), indent=1, default=plain, ensure_ascii=False) + "\n"


_HEADING = re.compile(r'(<section id="([^"]+)"[^>]*>\s*)?<h([23])((?: [^>]*)?)>(.*?)</h\3>', re.DOTALL)


def number_sections(page: str) -> str:
    """Number a page's sections (2, 2.1, ...) and give each heading a permalink, as a
    specification's reader cites them: the id of the heading, else of the section
    it opens, else one made from its words."""
    head, main, rest = page.partition('<main id="main" tabindex="-1">')
    if not rest:
        return page
    used = set(re.findall(r'id="([^"]+)"', rest))
    counts = [0, 0]

    def one(m: re.Match[str]) -> str:
        opening, section, level, attrs, text = m.group(1) or "", m.group(2), int(m.group(3)), m.group(4), m.group(5)
        if level == 2:
            counts[0], counts[1] = counts[0] + 1, 0
        elif counts[0]:
            counts[1] += 1
        else:
            return m.group(0)  # a subsection before any section: left as it is
        number = f"{counts[0]}" if level == 2 else f"{counts[0]}.{counts[1]}"
        own = re.search(r' id="([^"]+)"', attrs)
        anchor = own.group(1) if own else section
        if anchor is None:
            words = re.sub(r"<[^>]+>", "", text)
            anchor = base = "s-" + (re.sub(r"[^A-Za-z0-9]+", "-", words).strip("-").lower() or number)
            k = 2
            while anchor in used:
                anchor, k = f"{base}-{k}", k + 1
            used.add(anchor)
            attrs += f' id="{anchor}"'
        link = f'<a class="permalink" href="#{anchor}" aria-label="Section {number}: a link to it">§</a>'
        return f'{opening}<h{level}{attrs}><span class="secno">{number}</span> {text} {link}</h{level}>'

    body, end, tail = rest.partition("</main>")
    return head + main + _HEADING.sub(one, body) + end + tail


_MAIN = re.compile(r'<main id="main" tabindex="-1">\n(.*)</main>', re.DOTALL)
_LINK = re.compile(r'(href|id|for|aria-labelledby)="([^"#]*)(#[^"]*)?"')


def one_page(schema: Schema, pages: dict[str, str]) -> str:
    """Every page's content on one page, for reading through and printing: each
    page a section, its ids prefixed with the page's name so none collide."""
    # the inspector is an application, not reading: its scripts and controls stay on their page
    order = [n for n in pages if n.endswith(".html") and n != "inspect.html"]
    body: list[str] = []
    contents: list[str] = []  # each page's title, linked: the table of contents
    for name in order:
        m = _MAIN.search(pages[name])
        if m is None:
            continue
        stem = name[: -len(".html")]

        def fix(link: re.Match[str], stem: str = stem) -> str:
            kind, target, anchor = link.group(1), link.group(2), link.group(3) or ""
            if kind in ("id", "for", "aria-labelledby"):  # an element's own name, and the names that point at one
                return f'{kind}="{stem}--{target}"'
            if "://" in target or (target and target not in order):
                return link.group(0)  # a file of its own (schema.json, style.css, the inspector) or elsewhere
            page = target[: -len(".html")] if target else stem
            return f'href="#{page}--{anchor[1:]}"' if anchor else f'href="#{page}"'

        body.append(f'<section id="{stem}" class="page">\n{_LINK.sub(fix, m.group(1))}</section>')
        title = re.search(r"<h1[^>]*>(.*?)</h1>", m.group(1), re.DOTALL)
        contents.append(f'<li><a href="#{stem}">{title.group(1) if title else stem}</a></li>')
    head = pages["index.html"].split('<main id="main" tabindex="-1">')[0]
    head = re.sub(r"<title>.*?</title>", f"<title>All pages — {schema.info.name} reference</title>", head, count=1)
    foot = "</main>" + pages["index.html"].split("</main>")[1]  # the footer and the scripts: search works here too
    toc = ('<nav class="toc contents" aria-labelledby="contents"><h1 id="contents">All pages</h1>\n<ol>\n'
           + "\n".join(contents) + "\n</ol>\n</nav>\n")  # fmt: skip
    return head + '<main id="main" tabindex="-1">\n' + toc + "\n".join(body) + "\n" + foot


def corpus_examples(names: tuple[str, ...], form_type: str | None = None) -> tuple[Example, ...]:
    """The conformance corpus's valid files of these names, as the reference shows them;
    with ``form_type``, only files of that FORM type (another schema's reference shows
    none of the corpus's)."""
    from ob3d_conformance.corpus import CORPUS

    manifest = json.loads((CORPUS / "MANIFEST.json").read_text(encoding="utf-8"))
    what = {e["name"]: e.get("what", "") for e in manifest["entries"]}
    valid = CORPUS / "valid"
    return tuple(
        Example(n, (valid / f"{n}.ob3d").read_bytes(), what.get(n, ""), (valid / f"{n}.json").read_text("utf-8"))
        for n in names
        if (valid / f"{n}.ob3d").exists()
        and (form_type is None or (valid / f"{n}.ob3d").read_bytes()[8:12] == form_type.encode("latin-1"))
    )


def corpus_item_examples(schema: Schema) -> dict[str, Example]:
    """Each tag's and chunk's own file of the conformance corpus, by the item's name:
    a tag's is the file made for it (tag-NAME), a chunk's the hand-made file named
    after it (or the first whose name starts so). Only files of the schema's FORM type."""
    from ob3d_conformance.corpus import CORPUS, slug

    valid = CORPUS / "valid"
    wanted = {t.name: [f"tag-{slug(t.name)}"] for t in schema.tags}
    for c in schema.chunks:
        wanted[c.name] = [slug(c.name), *sorted(p.stem for p in valid.glob(f"{slug(c.name)}-*.ob3d"))]
    names = tuple(dict.fromkeys(n for options in wanted.values() for n in options))
    found = {e.name: e for e in corpus_examples(names, schema.container.form_type)}
    out = {}
    for item, options in wanted.items():
        hit = next((found[n] for n in options if n in found), None)
        if hit is not None:
            out[item] = hit
    return out


def source_text(schema: Schema) -> str | None:
    """The source specification the schema names, from ../shared/spec beside the checkout, if it is there."""
    from ..paths import REPO_ROOT

    if schema.info.source is None:
        return None
    path = REPO_ROOT.parent / "shared" / "spec" / schema.info.source
    return path.read_text(encoding="utf-8") if path.is_file() else None


def codec_script(schema: Schema) -> tuple[str, str | None]:
    """The inspector's codec: the generated TypeScript codec of this schema as one
    script and None, or, where TypeScript is not installed, a script saying so
    (the page reads it) and why it is missing."""
    from ..targets.ts.build import browser_bundle
    from ..targets.ts.emitter import TsEmitter

    try:
        return browser_bundle(TsEmitter().emit(schema)), None
    except RuntimeError as exc:
        first = str(exc).splitlines()[0]
        return f"// The TypeScript codec could not be built here ({js_comment(first)}); run scripts/setup.sh.\n", first


def js_comment(text: str) -> str:
    """``text`` safe inside a // comment: one line, no character that ends one.

    >>> js_comment("a\\nb\\u2028c")
    'a b c'
    """
    return " ".join(text.replace("\u2028", " ").replace("\u2029", " ").split())


def build(
    schema: Schema, out: Path, examples: tuple[Example, ...] = (), source: str | None = None,
    item_examples: dict[str, Example] | None = None,
) -> tuple[list[str], str | None]:  # fmt: skip
    """Write the site; return the files that changed, and why the inspector has
    no codec (None when it has one)."""
    changed = []
    out.mkdir(parents=True, exist_ok=True)
    pages = Site(schema, examples, source, item_examples).pages()
    pages["ob3d-codec.js"], missing = codec_script(schema)
    for name, text in sorted(pages.items()):
        dest = out / name
        if dest.exists() and dest.read_text(encoding="utf-8") == text:
            continue
        dest.write_text(text, encoding="utf-8")
        changed.append(name)
    return changed, missing
