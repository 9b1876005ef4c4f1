"""What a parser compiled from ``ob3d.ksy`` read, as OB3D-JSON (a Python
value, the shape ``json.loads`` gives of our decoders' text), so that its
values can be compared with ours field by field.

It walks the parsed objects with the schema, by the names the description
gave them (``exports/kaitai.py``), and spells each float as the token of its
variant (docs/ob3d-json.md).  A NaN that the Kaitai Python runtime read as a
Python float comes back with its quiet bit set (the C conversion from float
to double quiets a signalling NaN); ``same_values`` allows exactly that.
"""

from __future__ import annotations

import enum
import struct
from typing import Any

from ob3dgen.codegen.naming import snake
from ob3dgen.schema.model import Chunk, Field, FloatKind, Schema

FORMAT = "OB3D-JSON/1"


def document(schema: Schema, parsed: Any) -> dict[str, Any]:
    chunks = []
    by_id = {c.name: c for c in schema.chunks}
    for ch in parsed.body.chunks:
        spec = by_id.get(ch.id)
        if spec is None:
            chunks.append({"id": ch.id, "raw": bytes(ch.body).hex()})
        else:
            chunks.append({"id": ch.id, **_chunk(schema, spec, ch.body)})
    return {"format": FORMAT, "chunks": chunks}


def _chunk(schema: Schema, spec: Chunk, body: Any) -> dict[str, Any]:
    if spec.layout == "counted":
        return {"records": [_fields(schema, spec.record, r) for r in body.records]}
    return _fields(schema, spec.record, body)


def _fields(schema: Schema, fields: tuple[Field, ...], obj: Any) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for f in fields:
        if f.derived:
            continue
        value = getattr(obj, snake(f.name))
        if f.is_tags:
            out[f.name] = [_tag(schema, t) for t in value]
        elif isinstance(f.type, FloatKind):
            out[f.name] = [_token(v) for v in value] if f.count is not None else _token(value)
        elif f.text:
            out[f.name] = value.text if any(g.lines_of == f.name for g in fields) else value
        else:
            out[f.name] = [_int(v) for v in value] if f.count is not None else _int(value)
    return out


def _tag(schema: Schema, t: Any) -> dict[str, Any]:
    spec = schema.tag(_int(t.tag))
    head: dict[str, Any] = {"tag": spec.name}
    if spec.extension:
        head["extension"] = spec.extension
    if spec.fields:
        head |= _fields(schema, spec.fields, t.body)
    return head


def _int(v: Any) -> int:
    return int(v.value) if isinstance(v, enum.Enum) else int(v)


def _token(v: Any) -> Any:
    """A float read by the Kaitai parser as our token; which variant it was
    follows from what the parser made of it (f4 and f8 are both a Python
    float, told apart by the caller's expected width in ``same_values``)."""
    if isinstance(v, float):
        return v
    if isinstance(v, int):
        return v
    if hasattr(v, "mantissa"):
        return f"{v.sign_exponent:04x}{v.spare:04x}{v.mantissa:016x}"
    return v.text


def same_values(ours: Any, theirs: Any, path: str = "") -> str | None:
    """None when the two agree, else where they first differ.  A Python float
    on their side matches our token of 8 hex digits (IEEESINGLE) or 16
    (IEEEDOUBLE) when it has the same bits, or when our bits are a signalling
    NaN and theirs the same NaN quieted."""
    if isinstance(theirs, float) and isinstance(ours, str):
        width = len(ours) // 2
        if width not in (4, 8):
            return f"{path}: {ours!r} against the float {theirs!r}"
        got = struct.pack(">f" if width == 4 else ">d", theirs).hex()
        quiet = 1 << (22 if width == 4 else 51)
        if got == ours or int(got, 16) == int(ours, 16) | quiet:
            return None
        return f"{path}: {ours!r}, their float has bits {got!r}"
    if isinstance(ours, dict) and isinstance(theirs, dict):
        if list(ours) != list(theirs):
            return f"{path}: keys {list(ours)} against {list(theirs)}"
        for k in ours:
            if (d := same_values(ours[k], theirs[k], f"{path}/{k}")) is not None:
                return d
        return None
    if isinstance(ours, list) and isinstance(theirs, list):
        if len(ours) != len(theirs):
            return f"{path}: {len(ours)} items against {len(theirs)}"
        for i, (a, b) in enumerate(zip(ours, theirs, strict=True)):
            if (d := same_values(a, b, f"{path}/{i}")) is not None:
                return d
        return None
    return None if ours == theirs and type(ours) is type(theirs) else f"{path}: {ours!r} against {theirs!r}"
