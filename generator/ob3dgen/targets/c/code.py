"""The C spellings of the model, used by the C templates as helpers (``c`` in
them): the types, the statements that decode, encode and convert each field,
and the tables.  The view's spellings (view.py) and the Python accelerator
(targets/python/accel.py) build on them."""

from __future__ import annotations

from typing import assert_never

from ob3dgen.codegen.naming import wrap
from ob3dgen.ir import ops
from ob3dgen.ir.checks import Points, Site
from ob3dgen.ir.layout import plan_of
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
    typed_value_sets,
)
from ob3dgen.schema.expr import render as render_expr
from ob3dgen.schema.model import (
    Chunk,
    Enum,
    Field,
    FloatKind,
    IntType,
    Schema,
    StateVar,
    Tag,
    uses_floats,
    uses_record_state,
)

from ..common import ValidationTables, printable
from .naming import c_namer

_C_TYPES = {
    (1, False): "uint8_t",
    (1, True): "int8_t",
    (2, False): "uint16_t",
    (2, True): "int16_t",
    (4, False): "uint32_t",
    (4, True): "int32_t",
}
_READERS = {(1, False): "u8", (1, True): "i8", (2, False): "u16", (2, True): "i16", (4, False): "u32", (4, True): "i32"}
_WRITERS = {1: "ob3d_buf_u8", 2: "ob3d_buf_u16", 4: "ob3d_buf_u32"}


def cdoc(text: str, width: int = 90, indent: str = " * ") -> str:
    """Doc text safe inside a C block comment, wrapped: printable, no comment end or
    start (-Wcomment), and no ``??`` that a trigraph could make a line splice of."""
    safe = printable(text).replace("*/", "* /").replace("/*", "/ *").replace("??", "? ?")
    return ("\n" + indent).join(wrap(safe, width))


class CCode:
    """C spellings of the model, used by the templates as helpers."""

    def __init__(self, schema: Schema) -> None:
        self.schema = schema
        self.plan = plan_of(schema)
        self.naming = c_namer()

    # -- types ------------------------------------------------------------
    @staticmethod
    def ctype(t: IntType) -> str:
        return _C_TYPES[t.size, t.signed]

    def member_decls(self, f: Field) -> list[str]:
        """The struct members that hold a model field."""
        name = self.naming.field(f.name)
        match self.plan.model(f):
            case TagListPlan():
                return [f"ob3d_tags {name};"]
            case TextPlan():
                return [f"ob3d_text {name};"]
            case ScalarPlan(values=values) if values is not None:
                return [f"{self.naming.enum_type(values.name, values.kind)} {name};"]
            case ScalarPlan(elem=elem):
                return [f"{self.elem_type(elem)} {name};"]
            case ArrayPlan(elem=elem, size=Fixed(n=n)):
                return [f"{self.elem_type(elem)} {name}[{n}];"]
            case ArrayPlan(elem=elem):
                return [f"uint32_t {name}_count;", f"{self.elem_type(elem)} *{name};"]
            case unknown:
                assert_never(unknown)

    def typed_enums(self) -> list[Enum]:
        return typed_value_sets(self.schema)

    def elem_type(self, elem: IntType | FloatKind) -> str:
        return "ob3d_float" if isinstance(elem, FloatKind) else self.ctype(elem)

    def note(self, f: Field) -> str:
        base = f.type.name
        kind = f"{base}[{f.count.source}]" if f.count is not None else base
        return kind + (f": {f.doc}" if f.doc else "")

    def kind(self, f: Field) -> str:
        assert isinstance(f.type, FloatKind)
        return "s->" + self.naming.float_member(f.type.name)

    # -- counts -----------------------------------------------------------
    def count(self, f: Field, size: Size, mode: str, obj: str) -> str:
        """The C expression of an array's (or text's) element count; ``mode`` is
        'decode' or 'encode'.  State a size reads is in ``st`` itself, checked
        first where it may be unset (``load_state``)."""
        if isinstance(size, Fixed):
            return f"{size.n}u"
        if isinstance(size, FromLength):
            if mode == "decode":
                src = f"l_{self.naming.field(size.field)}"
                return f"(uint64_t){src}" + (f" * {size.factor}u" if size.factor != 1 else "")
            return f"{obj}->{self.naming.field(f.name)}_count"
        return render_expr(size.expr, ctx_prefix="(uint64_t)st->", field_prefix="l_")

    def load_state(self, f: Field, var: StateVar, mode: str) -> list[str]:
        """A ``LoadState`` step: C reads the state in place, so only a variable
        without a default is checked, to be set."""
        if var.missing is None:
            return []
        st = self.naming.state(var.name)
        where = f"\"{f.path.split('/')[2]}\", \"{var.name}\""
        if mode == "encode":
            return [f'if (!st->has_{st}) return ob3d_fail_model(err, "{f.name}", OB3D_T_STATE_UNKNOWN, {where});']
        return [
            f"if (!st->has_{st}) {{",
            f"    return ob3d_m_state_unknown(r->err, {self.naming.error_type(var.missing)}, r->pos, "
            f'"{f.path}", {where});',
            "}",
        ]

    def set_state(self, var: StateVar, value: str) -> list[str]:
        st = self.naming.state(var.name)
        return [f"st->{st} = (uint32_t){value};"] + ([f"st->has_{st} = 1;"] if var.missing is not None else [])

    # -- decoding ---------------------------------------------------------
    def decode(self, f: Field, fields: tuple[Field, ...], obj: str) -> list[str]:
        """Statements reading field ``f`` into ``obj`` (or a local for derived
        fields): its decode steps."""
        path = f'"{f.path}"'
        name = self.naming.field(f.name)
        plan = self.plan.field(f)
        n = self.count(f, plan.size, "decode", obj) if isinstance(plan, (ArrayPlan, TextPlan)) else ""
        fixed = isinstance(plan, ArrayPlan) and plan.fixed
        into = f"l_{name}" if f.derived else f"{obj}->{name}"
        out: list[str] = []
        for op in ops.decode_ops(plan, self.schema.state):
            match op:
                case ops.ReadTags(count_size=width):
                    out.append(f"if (d_tags(r, s, st, i, &{obj}->{name}, {path}, {width}u) != 0) return -1;")
                case ops.MarkOffset():
                    out.append(f"o_{name} = r->pos;")
                case ops.ReadInt(type=t):
                    out.append(f"if (ob3d_rd_{_READERS[t.size, t.signed]}(r, &{into}, {path}) != 0) return -1;")
                case ops.AsValues():
                    pass  # the member's type is the enum's; C converts on assignment
                case ops.ReadFloat():
                    out.append(f"if (ob3d_rd_floats(r, {self.kind(f)}, 1, &{into}, {path}) != 0) return -1;")
                case ops.LoadState(var=var):
                    out.extend(self.load_state(f, var, "decode"))
                case ops.CheckCount(elem_min_size=width):
                    out.append(f'if (ob3d_rd_check_count(r, {n}, {width}u, {path}, "{f.name}") != 0) return -1;')
                    out.append(f"{obj}->{name}_count = (uint32_t)({n});")
                case ops.ReadText():
                    out.append(f"if (ob3d_rd_text(r, (uint32_t)({n}), &{into}, {path}) != 0) return -1;")
                case ops.ReadInts(type=t) if fixed:  # into the struct's own array
                    out.append("{")
                    out.append(f"    {self.ctype(t)} *tmp;")
                    out.append(f"    if (ob3d_rd_{_READERS[t.size, t.signed]}s(r, {n}, &tmp, {path}) != 0) return -1;")
                    out.append(f"    memcpy({into}, tmp, sizeof {into});")
                    out.append("}")
                case ops.ReadInts(type=t):
                    rd = _READERS[t.size, t.signed]
                    out.append(f"if (ob3d_rd_{rd}s(r, {into}_count, &{into}, {path}) != 0) return -1;")
                case ops.ReadFloats() if fixed:
                    out.append(f"if (ob3d_rd_floats(r, {self.kind(f)}, {n}, {into}, {path}) != 0) return -1;")
                case ops.ReadFloats():
                    out.append(
                        f"if (ob3d_rd_float_array(r, {self.kind(f)}, {into}_count, &{into}, "
                        f"{path}) != 0) return -1;"
                    )
                case ops.CheckLines(counter=g):
                    gn = self.naming.field(g.name)
                    out.append(f'if (ob3d_check_lines(r, &{into}, l_{gn}, o_{gn}, "{g.path}") != 0) return -1;')
                case ops.SetState(var=var):
                    out.extend(self.set_state(var, into))
                case _:
                    assert_never(op)
        return out

    def locals(self, fields: tuple[Field, ...]) -> list[str]:
        """Declarations of the derived fields' locals (lengths, line counts)."""
        out = []
        for f in fields:
            match self.plan.field(f):
                case LengthPlan(type=t):
                    out.append(f"{self.ctype(t)} l_{self.naming.field(f.name)} = 0;")
                case LineCountPlan(type=t):
                    out.append(f"{self.ctype(t)} l_{self.naming.field(f.name)} = 0;")
                    out.append(f"size_t o_{self.naming.field(f.name)} = 0;")
                case TagListPlan() | ScalarPlan() | TextPlan() | ArrayPlan():
                    pass  # in the model: decoded into its struct, no local
                case unknown:
                    assert_never(unknown)
        return out

    def _count_of(self, arr: Field, obj: str) -> str:
        """The element count an encoder has of a model array (a text knows its length)."""
        an = self.naming.field(arr.name)
        return f"{obj}->{an}.len" if arr.text else f"{obj}->{an}_count"

    # -- encoding ---------------------------------------------------------
    def encode(self, f: Field, fields: tuple[Field, ...], obj: str) -> list[str]:
        """Statements writing field ``f`` of ``obj`` to buffer ``b``: its encode
        steps.  A length or line count is worked out in a block of its own."""
        name = self.naming.field(f.name)
        key = f'"{f.name}"'
        plan = self.plan.field(f)
        own = f"{obj}->{name}"
        value = {LengthPlan: "n", LineCountPlan: "lines"}.get(type(plan), own)  # what is written, and SetState stores
        n = f"{plan.size.n}u" if isinstance(plan, ArrayPlan) and isinstance(plan.size, Fixed) else f"{own}_count"
        out: list[str] = []
        for op in ops.encode_ops(plan, self.schema.state):
            match op:
                case ops.WriteTags(count_size=width):
                    out.append(f"if (e_tags(b, &{own}, s, st, {width}u, err) != 0) return -1;")
                case ops.CountOf(array=arr):
                    out.append(f"uint64_t n = (uint64_t){self._count_of(arr, obj)};")
                case ops.CheckMultiple(factor=k, array=arr):
                    out.append(f'if (n % {k}u != 0) return ob3d_m_model_multiple(err, "{arr.name}", {k}u);')
                    out.append(f"n /= {k}u;")
                case ops.CheckMax(type=t, rule="too-long", array=arr):
                    out.append(f'if (n > {t.max_value}u) return ob3d_m_model_too_long(err, "{arr.name}", "{t.name}");')
                case ops.CheckMax(type=t, array=text):
                    out.append(f'if (lines > {t.max_value}) return ob3d_m_model_too_many_lines(err, "{text.name}");')
                case ops.CheckParallel(other=g, factor=k, array=arr):
                    want = "n" if k == 1 else f"n * {k}u"
                    out.append(f"if ((uint64_t){self._count_of(g, obj)} != {want}) {{")
                    out.append(f'    return ob3d_m_model_parallel(err, "{g.name}", {want}, "{arr.name}");')
                    out.append("}")
                case ops.CountLines(text=text):
                    out.append(f"int64_t lines = ob3d_line_count(&{obj}->{self.naming.field(text.name)});")
                    out.append(f'if (lines < 0) return ob3d_m_model_no_newline(err, "{text.name}");')
                case ops.LoadState(var=var):
                    out.extend(self.load_state(f, var, "encode"))
                case ops.CheckSize(size=size) if isinstance(plan, TextPlan) or isinstance(size, FromState):
                    have, want = self._count_of(f, obj), self.count(f, size, "encode", obj)
                    fail = f"ob3d_m_model_size_rule(err, {key}, {have}, {want})"
                    out.append(f"if ((uint64_t){have} != {want}) return {fail};")
                case ops.CheckSize():
                    pass  # a fixed array's length is its C type's
                case ops.WriteInt(type=t):
                    out.append(f"{_WRITERS[t.size]}(b, ({_C_TYPES[t.size, False]}){value});")
                case ops.WriteFloat():
                    out.append(f"if (ob3d_wr_floats(b, {self.kind(f)}, &{own}, 1, err, {key}) != 0) return -1;")
                case ops.WriteText():
                    out.append(f"ob3d_buf_put(b, {own}.bytes, {own}.len);")
                case ops.WriteInts(type=t):
                    out.append("{")
                    out.append("    uint32_t k;")
                    put = f"{_WRITERS[t.size]}(b, ({_C_TYPES[t.size, False]}){own}[k]);"
                    out.append(f"    for (k = 0; k < {n}; k++) {put}")
                    out.append("}")
                case ops.WriteFloats():
                    out.append(f"if (ob3d_wr_floats(b, {self.kind(f)}, {own}, {n}, err, {key}) != 0) return -1;")
                case ops.SetState(var=var):
                    out.extend(self.set_state(var, value))
                case _:
                    assert_never(op)
        return ["{", *("    " + line for line in out), "}"] if f.derived else out

    # -- OB3D-JSON out ----------------------------------------------------
    def json_out(self, f: Field, obj: str) -> list[str]:
        """Statements appending the JSON value of a model field to ``b``."""
        name = self.naming.field(f.name)
        scalar = "ob3d_json_float(b, &{v});"
        match ops.json_op(self.plan.model(f)):
            case ops.JsonTags():
                return [f"j_tags(b, &{obj}->{name});"]
            case ops.JsonText():
                return [f"ob3d_json_string(b, {obj}->{name}.bytes, {obj}->{name}.len);"]
            case ops.JsonFloat():
                return [scalar.format(v=f"{obj}->{name}")]
            case ops.JsonInt(type=t):
                return [self._json_int(t).format(v=f"{obj}->{name}")]
            case ops.JsonFloats(fixed=fixed):
                pass
            case ops.JsonInts(type=t, fixed=fixed):
                scalar = self._json_int(t)
            case unknown:
                assert_never(unknown)
        n = f"{fixed}u" if fixed is not None else f"{obj}->{name}_count"
        return [
            "{",
            "    uint32_t k;",
            "    ob3d_buf_u8(b, '[');",
            f"    for (k = 0; k < {n}; k++) {{",
            "        if (k) ob3d_buf_u8(b, ',');",
            "        " + scalar.format(v=f"{obj}->{name}[k]"),
            "    }",
            "    ob3d_buf_u8(b, ']');",
            "}",
        ]

    @staticmethod
    def _json_int(t: IntType) -> str:
        return "ob3d_json_int(b, (int64_t){v});" if t.signed else "ob3d_json_uint(b, (uint64_t){v});"

    # -- OB3D-JSON in -----------------------------------------------------
    def json_in(self, f: Field, obj: str, src: str) -> list[str]:
        """Statements parsing a model field from the JSON object ``src``."""
        name = self.naming.field(f.name)
        key = f'"{f.name}"'
        get = f"ob3d_json_get({src}, {key})"
        match ops.json_op(self.plan.model(f)):
            case ops.JsonTags():
                return [f"if (jin_tags({get}, s, a, &{obj}->{name}, err) != 0) return -1;"]
            case ops.JsonText():
                return [f"if (ob3d_json_to_text({get}, &{obj}->{name}, err, {key}) != 0) return -1;"]
            case ops.JsonFloat():
                return [f"if (ob3d_json_to_float({get}, {self.kind(f)}, &{obj}->{name}, err, {key}) != 0) return -1;"]
            case ops.JsonFloats(fixed=n) if n is not None:
                return [
                    "{",
                    f"    const ob3d_json *arr = {get};",
                    "    uint32_t k;",
                    f"    if (ob3d_json_to_list(arr, {n}u, err, {key}) != 0) return -1;",
                    f"    for (k = 0; k < {n}u; k++) {{",
                    f"        if (ob3d_json_to_float(&arr->v.items[k], {self.kind(f)}, &{obj}->{name}[k], err, {key}) "
                    "!= 0) return -1;",
                    "    }",
                    "}",
                ]
            case ops.JsonFloats():
                return [
                    f"if (ob3d_json_to_floats({get}, {self.kind(f)}, a, &{obj}->{name}_count, &{obj}->{name}, "
                    f"err, {key}) != 0) return -1;"
                ]
            case ops.JsonInt(type=t):
                return [
                    "{",
                    "    int64_t iv;",
                    f"    if (ob3d_json_to_int({get}, {self._bounds(t)}, &iv, err, {key}) != 0) return -1;",
                    f"    {obj}->{name} = ({self.ctype(t)})iv;",
                    "}",
                ]
            case ops.JsonInts(type=t, fixed=fixed):
                ct = self.ctype(t)
                lines = [
                    "{",
                    f"    const ob3d_json *arr = {get};",
                    "    uint32_t k;",
                    "    int64_t iv;",
                    f"    if (ob3d_json_to_list(arr, {fixed or 0}u, err, {key}) != 0) return -1;",
                ]
                if fixed is None:
                    lines += [
                        f"    {obj}->{name}_count = arr->n;",
                        f"    {obj}->{name} = ({ct} *)ob3d_arena_array(a, arr->n ? arr->n : 1u, sizeof({ct}));",
                        f'    if ({obj}->{name} == NULL) return ob3d_fail_model(err, {key}, "out of memory");',
                    ]
                return [
                    *lines,
                    "    for (k = 0; k < arr->n; k++) {",
                    f"        if (ob3d_json_to_int(&arr->v.items[k], {self._bounds(t)}, &iv, err, {key}) != 0) "
                    "return -1;",
                    f"        {obj}->{name}[k] = ({ct})iv;",
                    "    }",
                    "}",
                ]
            case unknown:
                assert_never(unknown)

    @staticmethod
    def _bounds(t: IntType) -> str:
        return f"INT64_C({t.min_value}), INT64_C({t.max_value})"

    # -- tables -----------------------------------------------------------

    def has_data(self, t: Tag) -> bool:
        return bool(t.model_fields)

    needs_state = staticmethod(uses_record_state)

    def any_tag_data(self) -> bool:
        """Whether some tag has fields (else e_tags reads neither settings nor state)."""
        return any(self.has_data(t) for t in self.schema.tags)

    def uses_floats(self) -> bool:
        return uses_floats(self.schema)

    def encoding_const(self, encoding: str) -> str:
        return {
            "ieee-single": "OB3D_ENC_IEEE_SINGLE",
            "ieee-double": "OB3D_ENC_IEEE_DOUBLE",
            "m68k-extended": "OB3D_ENC_M68K_EXTENDED",
            "charstring": "OB3D_ENC_CHARSTRING",
            "uint8": "OB3D_ENC_UINT8",
            "uint16": "OB3D_ENC_UINT16",
            "uint32": "OB3D_ENC_UINT32",
        }[encoding]

    # -- validation (ob3d_validate.c) -----------------------------------------
    def tags_member(self, ch: Chunk) -> str | None:
        f = ValidationTables.tags_of(ch)
        return self.naming.field(f.name) if f is not None else None

    def points_call(self, p: Points, obj: str) -> list[str]:
        """Statements reporting a record's point count and basis to its point rule."""
        count = f"{obj}->{self.naming.field(p.rule.count)}_count"
        tf = ValidationTables.tags_of(self.schema.chunk(p.chunk))
        assert tf is not None
        tags = f"{obj}->{self.naming.field(tf.name)}"
        basis = f"t->u.{self.naming.tag_member(p.rule.basis_tag)}->{self.naming.field(p.rule.basis_field)}"
        return [
            "{",
            "    uint32_t k;",
            "    int found = 0;",
            "    uint64_t basis = 0;",
            f"    for (k = 0; k < {tags}.count && !found; k++) {{",
            f"        const ob3d_tag *t = &{tags}.items[k];",
            f"        if (t->id == {self.naming.tag_const(p.rule.basis_tag)}) {{",
            "            found = 1;",
            f"            basis = (uint64_t){basis};",
            "        }",
            "    }",
            f"    ob3d_v_points(v, {p.index}, (uint64_t){count}, found, basis);",
            "}",
        ]

    def site_values(self, s: Site, obj: str, ti: str) -> list[str]:
        """Statements reporting a site's values in ``obj`` to the runtime."""
        name = self.naming.field(s.field.name)
        if not s.array:
            return [f"ob3d_v_value(v, {s.index}, {ti}, -1, (uint64_t){obj}->{name});"]
        plan = self.plan.model(s.field)
        assert isinstance(plan, ArrayPlan), s
        n = f"{plan.size.n}u" if isinstance(plan.size, Fixed) else f"{obj}->{name}_count"
        return [
            "{",
            "    uint32_t k;",
            f"    for (k = 0; k < {n}; k++) ob3d_v_value(v, {s.index}, {ti}, (int64_t)k, (uint64_t){obj}->{name}[k]);",
            "}",
        ]

    def counted(self) -> list[Chunk]:
        return [c for c in self.schema.chunks if c.layout == "counted"]

    def has_records(self) -> bool:
        """Whether the schema has a chunk of records: C has no empty union or array."""
        return bool(self.counted())

    def skips_tags(self) -> bool:
        """Whether a view's record cursor skips a record's tags: a chunk of records ends in them."""
        return any(c.record and c.record[-1].is_tags for c in self.counted())
