"""What the reference's inspector (inspect.html) needs of the schema: the
layout its hex view walks a file by, the names its tree shows values by, and
the generated TypeScript codec as one script, so that a reader's own file is
decoded in the browser, offline, from file://, by the same codec the
conformance suite holds to the others.

The layout is the schema model rendered as data (as spans.py walks it in
Python for the built-in examples); inspect.js is schema-independent."""

from __future__ import annotations

import json
from typing import Any

from ob3dgen.ir.plan import ScalarPlan, model_plan
from ob3dgen.schema.expr import BinOp, CtxRef, Expr, FieldRef, Num
from ob3dgen.schema.model import Field, FloatKind, IntType, Schema, TagsType

from ..targets.ts.naming import CHUNK_KEYS, TAG_KEYS, ts_namer


def _expr(e: Expr) -> Any:
    """A count expression as nested lists: a number, ["ctx", name], ["field", name] or [op, left, right]."""
    if isinstance(e, Num):
        return e.value
    if isinstance(e, CtxRef):
        return ["ctx", e.name]
    if isinstance(e, FieldRef):
        return ["field", e.name]
    assert isinstance(e, BinOp)
    return [e.op, _expr(e.left), _expr(e.right)]


def _field(schema: Schema, f: Field, reserved: frozenset[str]) -> dict[str, Any]:
    out: dict[str, Any] = {"name": f.name, "prop": None if f.derived else ts_namer().field(f.name, reserved)}
    if isinstance(f.type, TagsType):
        out.update(kind="tags", size=f.type.count_type.size)
        return out
    if f.count is not None:
        out["count"] = f.count.value if f.count.kind == "fixed" else _expr(f.count.expr) if f.count.expr else None
    if f.text:
        out.update(kind="text", what="text")
    elif isinstance(f.type, IntType):
        out.update(kind="int", size=f.type.size, signed=f.type.signed)
        out["what"] = "length" if f.length_of else "line count" if f.lines_of else f.type.name
    else:
        assert isinstance(f.type, FloatKind)
        out.update(kind="float", floatKind=f.type.name)
    out["min"] = f.elem_min_size  # R28: a count of these is bounded by the bytes left over this
    if f.sets_state:
        out["sets"] = list(f.sets_state)
    if not f.derived:
        plan = model_plan(schema, f, (f,))
        if isinstance(plan, ScalarPlan) and plan.values is not None:
            out["enum"] = plan.values.name
    return out


def layout(schema: Schema, tag_href: str = "tag-{}.html", chunk_href: str = "chunk-{}.html") -> dict[str, Any]:
    return {
        "form": {"id": schema.container.form_id, "type": schema.container.form_type},
        "pref": schema.pref.chunk,
        "kindOrder": [k.name for k in schema.float_kinds],  # "kinds" below is keyed, and sorted
        "kinds": {
            k.name: {
                "pref": k.pref,
                "default": k.default.name,
                "variants": {v.name: {"encoding": v.encoding, "size": v.size} for v in k.variants},
            }
            for k in schema.float_kinds
        },
        "state": {v.name: v.default for v in schema.state},
        # what the data inspector reads at an offset: each integer type, each float variant of a fixed size
        "types": [{"name": t.name, "size": t.size, "signed": t.signed} for t in schema.types],
        "variants": [
            {"name": v.name, "encoding": v.encoding, "size": v.size}
            for v in schema.float_variants
            if v.size is not None
        ],
        "chunks": {
            c.name: {
                "layout": c.layout,
                "countName": c.count_name,
                "countSize": c.count_type.size if c.count_type else 0,
                "recordMin": c.record_min_size,
                "href": chunk_href.format(c.name),
                "fields": [_field(schema, f, CHUNK_KEYS) for f in c.record],
            }
            for c in schema.chunks
        },
        "tags": {
            str(t.value): {
                "name": t.name,
                "href": tag_href.format(t.name),
                "fields": [_field(schema, f, TAG_KEYS) for f in t.fields],
            }
            for t in schema.tags
        },
        # where the 3-D facts are (the preview draws the polygons by them, as `ob3d preview` does)
        "roles": {
            r.name: {
                "chunk": r.chunk,
                "tag": r.tag,
                "prop": ts_namer().field(r.field, TAG_KEYS if r.tag is not None else CHUNK_KEYS),
            }
            for r in schema.roles
        },
        "enums": {
            e.name: {"kind": e.kind, "href": f"enums.html#{e.name}", "values": {str(v.value): v.name for v in e.values}}
            for e in schema.enums
        },
    }


def layout_script(schema: Schema) -> str:
    """inspect-layout.js: the layout as a global the page's scripts read."""
    return "var OB3D_LAYOUT = " + json.dumps(layout(schema), separators=(",", ":"), sort_keys=True) + ";\n"
