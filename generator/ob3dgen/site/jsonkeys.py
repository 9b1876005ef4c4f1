"""The key tables of docs/ob3d-json.md, made from the schema: every chunk's
and every tag's OB3D-JSON keys, in order, with the JSON value each holds.

``ob3d docs --json-keys`` rewrites the tables in place between their markers;
a test fails while the committed tables differ from the schema's.
"""

from __future__ import annotations

from pathlib import Path

from ob3dgen.schema.model import Field, FloatKind, Schema
from ob3dgen.targets.common import json_tag_keys

BEGIN = "<!-- keys: made from the schema by `ob3d docs --json-keys`; do not edit by hand -->"
END = "<!-- end of keys -->"


def value_kind(f: Field) -> str:
    """What a field's value is in OB3D-JSON, in words.

    A fixed-size array is a list of exactly that many; a counted one a list
    of as many as its size rule gives; a 2-D field is flat, row by row.
    """
    if f.text:
        return "string"
    one = "float token" if isinstance(f.type, FloatKind) else "integer"
    if f.count is None:
        return f"{one} ({f.type.name})"
    if f.count.kind == "fixed":
        size = str(f.count.value)
    else:
        size = f.count.source
    flat = ", flat row-major" if f.shape else ""
    return f"list of {size} {one}s ({f.type.name}{flat})"


def _kind(f: Field) -> str:
    return "a list of tag objects" if f.is_tags else value_kind(f)


def tables(schema: Schema) -> str:
    out = [BEGIN, "", "| chunk | keys | values |", "|---|---|---|"]
    for c in schema.chunks:
        fields = "; ".join(f"`{f.name}`: {_kind(f)}" for f in c.model_fields)
        if c.layout == "counted":
            record = ", ".join(f"`{f.name}`" for f in c.model_fields)
            out.append(f"| {c.name} | `id`, `records` (each record: {record}) | {fields} |")
        else:
            out.append(f"| {c.name} | `id`, " + ", ".join(f"`{f.name}`" for f in c.model_fields) + f" | {fields} |")
    out += ["", "| tag | keys after `tag` | values |", "|---|---|---|"]
    for t in schema.tags:
        names = [k for k in json_tag_keys(t) if k != "tag"]
        values = "; ".join(f"`{f.name}`: {_kind(f)}" for f in t.model_fields) or "none: the tag object is `tag` alone"
        out.append(f"| {t.name} | {', '.join(f'`{k}`' for k in names) or '-'} | {values} |")
    out += ["", END]
    return "\n".join(out)


def rewritten(doc: Path, schema: Schema) -> str:
    """The text of ``doc`` with the schema's tables between its markers."""
    text = doc.read_text(encoding="utf-8")
    head, _, rest = text.partition(BEGIN)
    _, _, tail = rest.partition(END)
    return head + tables(schema) + tail


def rewrite(doc: Path, schema: Schema) -> bool:
    """Put the schema's tables between the markers of ``doc``; whether it changed."""
    text = doc.read_text(encoding="utf-8")
    head, _, rest = text.partition(BEGIN)
    _, _, tail = rest.partition(END)
    new = head + tables(schema) + tail
    if new != text:
        doc.write_text(new, encoding="utf-8")
    return new != text
