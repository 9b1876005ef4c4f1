"""The plan as data: what ``ob3d schema plan`` prints, for generators that are
not ours.

A generator of another language can read this instead of the YAML: every
chunk's and tag's fields already classified (``plan``), with the steps
decode, encode and OB3D-JSON take for each, in the order every codec
applies them (``ops.py``).  The JSON form is versioned by ``plan_version``;
a change of its shape bumps it.  Names are the schema's: a type, float kind,
enum or state variable by its name, a field by its name in the same record.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Iterator
from typing import Any, assert_never

from ob3dgen.ir.layout import RecordPlan, plan_of
from ob3dgen.ir.ops import decode_ops, encode_ops, json_op
from ob3dgen.ir.plan import (
    ArrayPlan,
    FieldPlan,
    Fixed,
    FromLength,
    FromState,
    LengthPlan,
    LineCountPlan,
    ScalarPlan,
    Size,
    TagListPlan,
    TextPlan,
)
from ob3dgen.schema.expr import render
from ob3dgen.schema.model import Enum, Field, FloatKind, IntType, Schema, StateVar

PLAN_VERSION = 1


def _kebab(name: str) -> str:
    """A step's class name as its JSON kind.

    >>> _kebab("CheckMultiple"), _kebab("ReadInts")
    ('check-multiple', 'read-ints')
    """
    return re.sub(r"(?<!^)(?=[A-Z])", "-", name).lower()


def _size(size: Size) -> dict[str, Any]:
    if isinstance(size, Fixed):
        return {"fixed": size.n}
    if isinstance(size, FromLength):
        return {"length": size.field, "factor": size.factor}
    return {"state": render(size.expr, ctx_prefix=""), "vars": [v.name for v in size.state]}


def _value(v: Any) -> Any:
    """A step's argument as JSON: a schema item by its name."""
    if isinstance(v, (IntType, FloatKind, Enum, StateVar, Field)):
        return v.name
    if isinstance(v, (Fixed, FromLength, FromState)):
        return _size(v)
    return v


def op_data(op: Any) -> dict[str, Any]:
    """One step as a JSON object: ``op`` its kind, then its arguments."""
    return {"op": _kebab(type(op).__name__)} | {
        f.name.replace("_", "-"): _value(getattr(op, f.name)) for f in dataclasses.fields(op)
    }


def _kind(p: FieldPlan) -> dict[str, Any]:
    match p:
        case TagListPlan(count_size=size):
            return {"plan": "tags", "count_size": size}
        case LengthPlan(type=t, sized=sized):
            return {"plan": "length", "type": t.name, "sizes": [{"field": f.name, "factor": k} for f, k in sized]}
        case LineCountPlan(type=t, text=text):
            return {"plan": "line-count", "type": t.name, "text": text.name}
        case ScalarPlan(elem=elem, values=values):
            return {"plan": "scalar", "type": elem.name} | ({"values": values.name} if values else {})
        case ArrayPlan(elem=elem, size=size):
            return {"plan": "array", "type": elem.name, "size": _size(size)}
        case TextPlan(size=size, line_count=counter):
            return {"plan": "text", "size": _size(size)} | ({"line_count": counter.name} if counter else {})
        case _:
            assert_never(p)


def _record(schema: Schema, r: RecordPlan) -> dict[str, Any]:
    fields = []
    for p in r.fields:
        fields.append(
            {"name": p.field.name, "path": p.field.path, **_kind(p)}
            | {"decode": [op_data(o) for o in decode_ops(p, schema.state)]}
            | {"encode": [op_data(o) for o in encode_ops(p, schema.state)]}
            | {"json": None if isinstance(p, (LengthPlan, LineCountPlan)) else op_data(json_op(p))}
        )
    return {"min_size": r.min_size, "fixed": r.fixed, "uses_state": r.uses_state, "needs_index": r.needs_index} | {
        "fields": fields
    }


def plan_data(schema: Schema) -> dict[str, Any]:
    """The whole plan of a schema as one JSON-ready object."""
    plan = plan_of(schema)
    c = plan.container
    return {
        "plan_version": PLAN_VERSION,
        "schema": {"name": schema.info.name, "version": schema.info.version},
        "container": {
            "form_id": c.form_id,
            "form_type": c.form_type,
            "pref": {
                "chunk": c.pref.chunk,
                "field": c.pref.field,
                "variables": [
                    {"name": v.name, "default": v.default, "values": list(v.values)} for v in c.pref.variables
                ],
            },
            "state": [{"name": v.name, "default": v.default, "missing": v.missing} for v in schema.state],
            "chunks": [
                {"name": ch.chunk.name, "path": ch.chunk.path, "layout": ch.layout}
                | {"count_type": ch.count_type.name if ch.count_type else None, "tags": list(ch.tags)}
                | {"record": _record(schema, ch.record)}
                for ch in c.chunks
            ],
        },
        "tags": [
            {"name": t.tag.name, "value": t.tag.value, "path": t.tag.path, "record": _record(schema, t.record)}
            for t in plan.tags
        ],
    }


def _op_text(op: dict[str, Any]) -> str:
    args = []
    for key, v in op.items():
        if key == "op" or v is None:
            continue
        if isinstance(v, dict):
            v = ",".join(f"{k}={x}" for k, x in v.items() if k != "vars")
        args.append(str(v))
    return " ".join([op["op"], *args])


def plan_lines(schema: Schema) -> Iterator[str]:
    """The plan as a person reads it: per chunk and tag, each field's steps."""
    data = plan_data(schema)

    def record(r: dict[str, Any]) -> Iterator[str]:
        for f in r["fields"]:
            what = [f["plan"], f.get("type"), f.get("values")]
            yield f"  {f['name']}: " + " ".join(str(w) for w in what if w is not None)
            yield "    decode: " + "; ".join(_op_text(o) for o in f["decode"])
            yield "    encode: " + "; ".join(_op_text(o) for o in f["encode"])
            if f["json"] is not None:
                yield "    json:   " + _op_text(f["json"])

    c = data["container"]
    schema_name = f"{data['schema']['name']} {data['schema']['version']}"
    yield f"{schema_name}: {c['form_id']} {c['form_type']}, plan version {PLAN_VERSION}"
    for ch in c["chunks"]:
        counted = f", {ch['count_type']} count" if ch["layout"] == "counted" else ""
        state = ", record state" if ch["record"]["uses_state"] else ""
        least = f"a record of {ch['record']['min_size']} bytes" + ("" if ch["record"]["fixed"] else " at least")
        yield f"chunk {ch['name']} ({ch['layout']}{counted}{state}; {least})"
        yield from record(ch["record"])
    for t in data["tags"]:
        state = ", record state" if t["record"]["uses_state"] else ""
        size = f"{t['record']['min_size']} bytes" + ("" if t["record"]["fixed"] else " at least")
        yield f"tag {t['name']} {t['value']:#010x} ({size}{state})"
        yield from record(t["record"])
