"""What every emitter shares: the jinja environment and the file header."""

from __future__ import annotations

import json
import re
import textwrap
from collections.abc import Callable
from pathlib import Path

import jinja2

from ob3dgen import __version__
from ob3dgen.catalog.catalog import example, finding_forms, findings
from ob3dgen.codegen import templating
from ob3dgen.codegen.naming import wrap
from ob3dgen.ir.checks import plan
from ob3dgen.schema.model import Chunk, Field, Schema, Tag


def environment(templates: Path, autoescape: bool = False) -> jinja2.Environment:
    """A target's template environment: the shared one, with the filters and
    globals every target's templates use."""
    env = templating.environment(templates, autoescape)
    env.filters["wrap"] = wrap
    env.filters["hex8"] = lambda v: f"0x{v:08X}"
    env.filters["bytes_list"] = bytes_list
    env.filters["latin1"] = lambda text: text.encode("latin-1")
    env.globals["uint_bytes"] = lambda value, size: value.to_bytes(size, "big")
    env.globals["json_tag_head"] = json_tag_head
    env.globals["message_example"] = example
    env.globals["json_tag_keys"] = json_tag_keys
    env.globals["json_keys"] = json_keys
    env.globals["changelog"] = changelog
    return env


def changelog(schema: Schema) -> str:
    """The schema's history, latest first, as a Markdown list: the changes a
    package's README carries to its readers with each release (a summary is
    the schema's text, so `<`, `>` and `&` are escaped, never markup).

    >>> from types import SimpleNamespace as NS
    >>> h = [NS(version="1.1", date="2026-01-01", summary="first <b>", errata=("R1",)),
    ...      NS(version="1.2", date="2026-02-01", summary="R2: more", errata=("R2",))]
    >>> print(changelog(NS(info=NS(history=h))))  # doctest: +NORMALIZE_WHITESPACE
    - **1.2** (2026-02-01): R2: more
    - **1.1** (2026-01-01): first &lt;b&gt;
    """
    lines = []
    for h in reversed(schema.info.history):
        text = " ".join(h.summary.split()).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
        entry = f"- **{h.version}** ({h.date}): {text}"
        first, *rest = textwrap.wrap(entry, 78, subsequent_indent="  ", break_on_hyphens=False, break_long_words=False)
        lines += [first, *rest]
    return "\n".join(lines)


def bytes_list(data: bytes) -> str:
    """Bytes as a C or Rust initialiser list, sixteen to a line.

    >>> bytes_list(b"AB")
    '0x41, 0x42'
    """
    rows = [", ".join(f"0x{b:02x}" for b in data[i : i + 16]) for i in range(0, len(data), 16)]
    return ",\n    ".join(rows)


def header_text(schema: Schema) -> str:
    """The one-line provenance every generated file carries: no timestamps,
    no absolute paths, so output depends on the schema alone."""
    source = re.sub(r"[^A-Za-z0-9 ._/+-]", "_", schema.source_name)  # a file name is data: no comment ends in it
    return (
        f"Generated from {source}, schema version {schema.info.version}, "
        f"by ob3d generate v{__version__}; do not edit."
    )


def printable(text: str) -> str:
    """Text from a schema as it may stand in generated code: every character that is not
    printable (control characters, line and paragraph separators, bidirectional
    overrides, NUL), but a newline, spelled ``<U+XXXX>``. Each target's comment and
    string filters start here, then escape what ends their own comments and literals.

    >>> printable("a\\u202eb\\x00c\\nd")
    'a<U+202E>b<U+0000>c\\nd'
    """
    return "".join(c if c.isprintable() or c == "\n" else f"<U+{ord(c):04X}>" for c in text)


def one_line(text: str) -> str:
    """Schema text for a line comment (``//``, ``#``): printable, its white space of
    every kind (line breaks among it) folded to single spaces.

    >>> one_line("a\\nb\\u2028c\\x85d")
    'a b c d'
    """
    return printable(" ".join(text.split()))


def _quoted(text: str, unprintable: Callable[[str], str]) -> str:
    """A double-quoted literal: backslash and quote escaped, what is not printable spelled
    by ``unprintable``, the language's own escape."""
    out = ("\\" + c if c in '\\"' else c if c.isprintable() else unprintable(c) for c in text)
    return '"' + "".join(out) + '"'


def c_quoted(text: str) -> str:
    """A double-quoted C string literal: backslash and quote escaped, what is not printable
    as octal escapes of its UTF-8 bytes (three digits, so no character after one is taken
    into it), and ``??`` as ``?\\?`` (C99's trigraphs would read ``??/`` as a backslash).

    >>> print(c_quoted('a"b\\\\c\\n??/'))
    "a\\"b\\\\c\\012?\\?/"
    """
    octal = _quoted(text, lambda c: "".join(f"\\{b:03o}" for b in c.encode("utf-8")))
    return octal.replace("??", "?\\?")


def rust_quoted(text: str) -> str:
    """A double-quoted Rust string literal: backslash and quote escaped, what is not
    printable as ``\\u{...}``.

    >>> print(rust_quoted('a"b\\\\c\\n\\u202e'))
    "a\\"b\\\\c\\u{a}\\u{202e}"
    """
    return _quoted(text, lambda c: f"\\u{{{ord(c):x}}}")


def json_tag_head(tag: Tag) -> str:
    """The opening of a tag's OB3D-JSON object: its name, and for a tag of an
    extension schema the extension's name (docs/extensions.md).

    Every target writes exactly this text, so it is defined once here.
    """
    head = '{"tag":' + json.dumps(tag.name)
    if tag.extension:
        head += ',"extension":' + json.dumps(tag.extension)
    return head


def json_keys(fields: tuple[Field, ...], first: str | None = None) -> str:
    """The OB3D-JSON keys of an object holding these fields, as comma-separated
    string literals (the same spelling in C and Rust)."""
    names = ([first] if first else []) + [f.name for f in fields if not f.derived]
    return ", ".join(f'"{k}"' for k in names)


def json_tag_keys(tag: Tag) -> list[str]:
    """The keys of a tag's OB3D-JSON object, in order."""
    return ["tag", *(["extension"] if tag.extension else []), *(f.name for f in tag.model_fields)]


class ValidationTables:
    """The per-chunk columns of every target's validator tables, in schema order."""

    def __init__(self, schema: Schema) -> None:
        self.schema = schema
        self.order = [c.name for c in schema.chunks]
        self.last = [c.name for c in schema.chunks if c.record and [f for f in c.record if not f.derived][-1].is_tags]

    def column(self, what: str) -> list[int]:
        """counted (0/1), count_size (bytes of the record count) or tags_last (0/1) per chunk."""
        out = []
        for ch in self.schema.chunks:
            if what == "counted":
                out.append(int(ch.layout == "counted"))
            elif what == "count_size":
                out.append(ch.count_type.size if ch.count_type is not None else 0)
            else:
                out.append(int(ch.name in self.last))
        return out

    def indices(self, names: tuple[str, ...]) -> list[int]:
        return [self.order.index(n) for n in names]

    def mask(self, chunks: tuple[str, ...]) -> int:
        """A bit per chunk index whose tag list holds a tag (R19)."""
        if len(self.order) > 64:
            raise ValueError("the validators' tag lists hold at most 64 chunks")
        return sum(1 << self.order.index(n) for n in chunks)

    @staticmethod
    def tags_of(ch: Chunk) -> Field | None:
        """A chunk's tag list field, if it has one."""
        return next((f for f in ch.record if f.is_tags), None)


def validation_context(schema: Schema) -> dict[str, object]:
    """What every target's validator template needs: the validation plan, the
    catalog's finding texts and forms, the per-chunk columns, and the chunks
    whose tag list is their record's last field (whose tags have offsets of
    their own)."""
    vt = ValidationTables(schema)
    return {"checks": plan(schema), "findings": findings(), "forms": finding_forms(), "tags_last": vt.last, "vt": vt}


def check_finding_kinds(named: list[str], where: str) -> None:
    """A runtime's finding kinds (upper-case, in order) are the catalog's: the
    runtime indexes the texts the generator writes by them."""
    want = [f.id.upper().replace("-", "_") for f in findings().values()]
    if named != want:
        raise ValueError(f"{where}'s finding kinds {named} are not the catalog's {want}")
