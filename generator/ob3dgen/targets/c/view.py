"""The C spellings of the zero-copy view (ob3d.h's view section, and its code
at the end of ob3d_codec.c): the view structs, the readers that fill them
straight from the file's bytes, and the digest that proves a view and a
decoded document hold the same values.

The readers are the decoder's field plan with the view's runtime readers
(``ob3d_vw_*``): the same checks, in the same order, as ``CCode.decode``,
so a view meets a broken file's first problem exactly where decode does.
"""

from __future__ import annotations

from typing import assert_never

from ob3dgen.codegen.naming import Namer
from ob3dgen.ir import ops
from ob3dgen.ir.plan import ArrayPlan, Fixed, LengthPlan, LineCountPlan, ScalarPlan, TagListPlan, TextPlan
from ob3dgen.schema.model import Field, IntType, Schema

from .code import CCode

_ACCESSORS = {
    (1, False): "u8", (1, True): "i8", (2, False): "u16", (2, True): "i16", (4, False): "u32", (4, True): "i32"
}  # fmt: skip


class CView:
    def __init__(self, schema: Schema, code: CCode) -> None:
        self.schema = schema
        self.plan = code.plan
        self.code = code
        self.naming: Namer = code.naming

    # -- names -------------------------------------------------------------
    def tag_view(self, tag: str) -> str:
        return f"{self.naming.tag_type(tag)}_view"

    def record_view(self, chunk: str) -> str:
        return f"{self.naming.record_type(chunk)}_view"

    def chunk_view(self, chunk: str) -> str:
        return f"{self.naming.chunk_type(chunk)}_view"

    def opener(self, struct: str) -> str:
        """The public function filling a view struct: ob3d_vert_position_view -> ob3d_view_vert_position."""
        prefix = self.naming.prefix + "_"
        return f"{prefix}view_{struct.removeprefix(prefix).removesuffix('_view')}"

    # -- the structs ---------------------------------------------------------
    def member_decls(self, f: Field) -> list[str]:
        name = self.naming.field(f.name)
        match self.plan.field(f):
            case TagListPlan():
                return [f"ob3d_tags_view {name};"]
            case TextPlan():
                return [f"ob3d_text {name};"]
            case ScalarPlan(values=values) if values is not None:
                return [f"{self.naming.enum_type(values.name, values.kind)} {name};"]
            case ScalarPlan(elem=elem):
                return [f"{self.code.elem_type(elem)} {name};"]
            case ArrayPlan(elem=elem, size=Fixed(n=n)):
                return [f"{self.code.elem_type(elem)} {name}[{n}];"]
            case ArrayPlan(elem=IntType()):
                return [f"ob3d_array_view {name};"]
            case ArrayPlan():
                return [f"ob3d_floats_view {name};"]
            case LengthPlan() | LineCountPlan():
                raise AssertionError(f"{f.path}: derived fields have no member")
            case unknown:
                assert_never(unknown)

    # -- reading ---------------------------------------------------------------
    def locals(self, fields: tuple[Field, ...]) -> list[str]:
        """Declarations of what a reader reads before it stores: the decoder's
        derived locals, and a local for each field a size or the state needs
        or the view struct receives whole."""
        out = self.code.locals(fields)
        for f in fields:
            name = self.naming.field(f.name)
            match self.plan.field(f):
                case ScalarPlan(elem=IntType() as t):
                    out.append(f"{self.code.ctype(t)} x_{name} = 0;")
                case TextPlan():
                    out.append(f"ob3d_text x_{name} = {{0, NULL}};")
                case ArrayPlan(elem=IntType(), size=size) if not isinstance(size, Fixed):
                    out.append(f"ob3d_array_view x_{name} = {{NULL, 0}};")
                case ArrayPlan(size=size) if not isinstance(size, Fixed):
                    out.append(f"ob3d_floats_view x_{name} = {{NULL, 0, 0}};")
                case TagListPlan() | ScalarPlan() | ArrayPlan() | LengthPlan() | LineCountPlan():
                    pass  # read straight into the struct, or a derived local the decoder declares
                case unknown:
                    assert_never(unknown)
        return out

    def read(self, f: Field, fields: tuple[Field, ...], obj: str) -> list[str]:
        """Statements reading field ``f`` and, when ``obj`` is not NULL, storing
        it in that view struct: the decoder's steps (``CCode.decode``) in its
        order, nothing copied.  The checking pass gives NULL and stores nothing."""
        plan = self.plan.field(f)
        if isinstance(plan, (LengthPlan, LineCountPlan)):
            # lengths and line counts are locals, read (and set state) exactly as decode does
            return self.code.decode(f, fields, obj)
        path = f'"{f.path}"'
        name = self.naming.field(f.name)
        x = f"x_{name}"
        n = self.code.count(f, plan.size, "decode", obj) if isinstance(plan, (ArrayPlan, TextPlan)) else ""
        fixed = isinstance(plan, ArrayPlan) and plan.fixed
        # a value read into its local is stored whole once every check passed, before any state is set
        store = f"if ({obj}) {obj}->{name} = {x};"
        steps = ops.decode_ops(plan, self.schema.state)
        sets = [op.var for op in steps if isinstance(op, ops.SetState)]
        out: list[str] = []
        for op in [op for op in steps if not isinstance(op, ops.SetState)]:
            match op:
                case ops.ReadTags(count_size=width):
                    into = f"{obj} ? &{obj}->{name} : NULL"
                    out.append(f"if (v_tags(r, s, st, i, {into}, {path}, {width}u) != 0) return -1;")
                    store = ""
                case ops.ReadInt(type=t):
                    out.append(f"if (ob3d_rd_{_ACCESSORS[t.size, t.signed]}(r, &{x}, {path}) != 0) return -1;")
                case ops.AsValues(values=values):
                    store = f"if ({obj}) {obj}->{name} = ({self.naming.enum_type(values.name, values.kind)}){x};"
                case ops.ReadFloat():
                    into = f"{obj} ? &{obj}->{name} : NULL"
                    out.append(f"if (ob3d_vw_floats(r, {self.code.kind(f)}, 1, {into}, {path}) != 0) return -1;")
                    store = ""
                case ops.LoadState(var=var):
                    out.extend(self.code.load_state(f, var, "decode"))
                case ops.CheckCount(elem_min_size=width):
                    out.append(f'if (ob3d_rd_check_count(r, {n}, {width}u, {path}, "{f.name}") != 0) return -1;')
                case ops.ReadText():
                    out.append(f"if (ob3d_vw_text(r, (uint32_t)({n}), &{x}, {path}) != 0) return -1;")
                case ops.ReadInts(type=t) if fixed:
                    get = _ACCESSORS[t.size, t.signed]
                    out += [
                        "{",
                        "    ob3d_array_view a = {NULL, 0};",
                        "    uint32_t k;",
                        f"    if (ob3d_vw_array(r, {n}, {t.size}u, &a, {path}) != 0) return -1;",
                        f"    if ({obj})",
                        f"        for (k = 0; k < {n}; k++) {obj}->{name}[k] = ob3d_array_{get}(&a, k);",
                        "}",
                    ]
                    store = ""
                case ops.ReadInts(type=t):
                    out.append(f"if (ob3d_vw_array(r, (uint32_t)({n}), {t.size}u, &{x}, {path}) != 0) return -1;")
                case ops.ReadFloats() if fixed:
                    into = f"{obj} ? {obj}->{name} : NULL"
                    out.append(f"if (ob3d_vw_floats(r, {self.code.kind(f)}, {n}, {into}, {path}) != 0) return -1;")
                    store = ""
                case ops.ReadFloats():
                    kind = self.code.kind(f)
                    out.append(f"if (ob3d_vw_float_array(r, {kind}, (uint32_t)({n}), &{x}, {path}) != 0) return -1;")
                case ops.CheckLines(counter=g):
                    gn = self.naming.field(g.name)
                    out.append(f'if (ob3d_check_lines(r, &{x}, l_{gn}, o_{gn}, "{g.path}") != 0) return -1;')
                case ops.MarkOffset() | ops.SetState():
                    raise AssertionError(f"{f.path}: {op} belongs to a derived field")
                case _:
                    assert_never(op)
        out += [store] if store else []
        for var in sets:
            out.extend(self.code.set_state(var, x))
        return out

    # -- the digest ---------------------------------------------------------------
    def digest(self, f: Field, obj: str, side: str) -> list[str]:
        """Statements mixing field ``f`` of ``obj`` into the digest ``h``:
        ``side`` is "doc" (a decoded document's struct) or "view"."""
        name = self.naming.field(f.name)
        value = f"{obj}->{name}"
        match self.plan.field(f):
            case TagListPlan():
                return [f"dg_tags_{side}(h, {'v, ' if side == 'view' else ''}&{value});"]
            case TextPlan():
                return [f"dg_text(h, &{value});"]
            case ScalarPlan(elem=IntType()):
                return [f"dg_int(h, (int64_t){value});"]
            case ScalarPlan():
                return [f"dg_float(h, &{value});"]
            case ArrayPlan(elem=IntType(), size=Fixed(n=n)):
                return [f"for (k = 0; k < {n}u; k++) dg_int(h, (int64_t){value}[k]);"]
            case ArrayPlan(size=Fixed(n=n)):
                return [f"for (k = 0; k < {n}u; k++) dg_float(h, &{value}[k]);"]
            case ArrayPlan(elem=IntType() as t) if side == "view":
                get = _ACCESSORS[t.size, t.signed]
                return [
                    f"dg_int(h, (int64_t){value}.count);",
                    f"for (k = 0; k < {value}.count; k++) dg_int(h, (int64_t)ob3d_array_{get}(&{value}, k));",
                ]
            case ArrayPlan(elem=IntType()):
                return [
                    f"dg_int(h, (int64_t){value}_count);",
                    f"for (k = 0; k < {value}_count; k++) dg_int(h, (int64_t){value}[k]);",
                ]
            case ArrayPlan() if side == "view":
                return [
                    f"dg_int(h, (int64_t){value}.count);",
                    "{",
                    f"    const uint8_t *at = {value}.at;",
                    f"    for (k = 0; k < {value}.count; k++) {{",
                    f"        ob3d_float x = ob3d_floats_next(&{value}, &at);",
                    "        dg_float(h, &x);",
                    "    }",
                    "}",
                ]
            case ArrayPlan():
                return [
                    f"dg_int(h, (int64_t){value}_count);",
                    f"for (k = 0; k < {value}_count; k++) dg_float(h, &{value}[k]);",
                ]
            case LengthPlan() | LineCountPlan():
                return []  # derived: not in the model, so not in its digest
            case unknown:
                assert_never(unknown)

    def loops(self, fields: tuple[Field, ...]) -> bool:
        """Whether a digest of these fields needs the loop counter ``k``."""
        return any(isinstance(self.plan.field(f), ArrayPlan) for f in fields if not f.derived)
