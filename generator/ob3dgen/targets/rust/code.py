"""The Rust spellings of the model, used by the Rust templates as helpers
(``rs`` in them): the types, the statements that decode, encode and convert
each field, and the tables.  The view's spellings (view.py) build on them."""

from __future__ import annotations

import re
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
from .naming import rust_namer

_RUST_TYPES = {
    (1, False): "u8",
    (1, True): "i8",
    (2, False): "u16",
    (2, True): "i16",
    (4, False): "u32",
    (4, True): "i32",
}


def plan_values(plan: object) -> bool:
    """Whether a scalar's (or an array's elements') values are a typed enum or flag set."""
    return getattr(plan, "values", None) is not None


def rdoc(text: str, width: int = 90, prefix: str = "/// ") -> str:
    """Doc text as Rust doc-comment lines; brackets escaped so rustdoc sees no links."""
    safe = printable(text).replace("[", "\\[").replace("]", "\\]").replace("<", "&lt;").replace(">", "&gt;")
    return "\n".join(wrap(safe, width, prefix))


class RustCode:
    """Rust spellings of the model, used by the templates as helpers."""

    def __init__(self, schema: Schema) -> None:
        self.schema = schema
        self.plan = plan_of(schema)
        self.naming = rust_namer()

    @staticmethod
    def rtype(t: IntType) -> str:
        return _RUST_TYPES[t.size, t.signed]

    def as_u32(self, expr: str, t: IntType) -> str:
        """``expr`` (of type ``t``) as the u32 that record state holds."""
        if t.size == 4 and not t.signed:
            return expr
        return f"{expr} as u32" if t.signed else f"u32::from({expr})"

    def field_type(self, f: Field) -> str:
        match self.plan.model(f):
            case TagListPlan():
                return "SmallList<Tag>"
            case TextPlan():
                return "Latin1"
            case ScalarPlan(values=values) if values is not None:
                return self.naming.enum_type(values.name, values.kind)
            case ScalarPlan(elem=elem):
                return self.elem_type(elem)
            case ArrayPlan(elem=elem, size=Fixed(n=n)):
                return f"[{self.elem_type(elem)}; {n}]"
            case ArrayPlan(elem=IntType() as elem):
                return f"SmallArray<{self.rtype(elem)}, {self.inline_items(elem)}>"
            case ArrayPlan(elem=elem):
                return f"Vec<{self.elem_type(elem)}>"
            case unknown:
                assert_never(unknown)

    # -- the model's memory --------------------------------------------------
    # A whole-document decode makes one record and one tag per element of the
    # file, so their sizes are its memory: a tag of at most INLINE_BYTES of data
    # is held in the Tag itself (the largest, [Float; 3], sets Tag at 56
    # bytes), a larger one behind a Box; a record of one tag holds it in place
    # (SmallList), and an integer array holds up to INLINE_BYTES in place.
    INLINE_BYTES = 48

    @classmethod
    def inline_items(cls, elem: IntType) -> int:
        """How many integers a SmallArray holds in place within INLINE_BYTES
        (after its two bytes of variant and length, aligned to the element).

        >>> from ob3dgen.schema.model import IntType
        >>> RustCode.inline_items(IntType("ULONG", 4, False, "")), RustCode.inline_items(IntType("UBYTE", 1, False, ""))
        (11, 46)
        """
        return (cls.INLINE_BYTES - max(2, elem.size)) // elem.size

    def data_size(self, t: Tag) -> int:
        """The bytes of a tag's data struct as rustc lays it out: fields sorted
        by alignment need no padding but the struct's last."""
        size, align = 0, 1
        for f in t.model_fields:
            match self.plan.model(f):
                case TagListPlan():
                    return 1 << 30  # a tag list in a tag would make Tag hold itself
                case TextPlan():
                    n, a = 24, 8  # Latin1: a Vec<u8>
                case ScalarPlan(elem=FloatKind()):
                    n, a = 16, 8
                case ScalarPlan(elem=e):  # an integer
                    assert isinstance(e, IntType)
                    n, a = e.size, e.size
                case ArrayPlan(elem=FloatKind(), size=Fixed(n=k)):
                    n, a = 16 * k, 8
                case ArrayPlan(elem=IntType() as e, size=Fixed(n=k)):
                    n, a = e.size * k, e.size
                case ArrayPlan(elem=FloatKind()):
                    n, a = 24, 8  # Vec<Float>
                case ArrayPlan():
                    n, a = self.INLINE_BYTES, 8  # SmallArray
                case unknown:
                    assert_never(unknown)
            size, align = size + n, max(align, a)
        return -(-size // align) * align

    def model_imports(self) -> list[str]:
        """The runtime types the model's fields are spelt with."""
        fields = [f for t in self.schema.tags for f in t.model_fields]
        fields += [f for ch in self.schema.chunks for f in ch.model_fields]
        spelt = " ".join(self.field_type(f) for f in fields)
        return [name for name in ("Float", "Latin1", "SmallArray", "SmallList") if re.search(rf"\b{name}\b", spelt)]

    def boxed(self, t: Tag) -> bool:
        """Whether the Tag variant of ``t`` holds its data behind a Box."""
        return self.data_size(t) > self.INLINE_BYTES

    def tag_data(self, t: Tag) -> str:
        """The type a Tag variant holds."""
        name = self.naming.tag_type(t.name)
        return f"Box<{name}>" if self.boxed(t) else name

    def tag_new(self, t: Tag, value: str) -> str:
        """``value`` (a tag's data struct) as a Tag."""
        name = self.naming.tag_type(t.name)
        return f"Tag::{name}(Box::new({value}))" if self.boxed(t) else f"Tag::{name}({value})"

    def typed_enums(self) -> list[Enum]:
        return typed_value_sets(self.schema)

    def value_types(self) -> list[str]:
        """The newtypes of every enum and flag set a model field is typed by."""
        return sorted(self.naming.enum_type(e.name, e.kind) for e in self.typed_enums())

    def elem_type(self, elem: IntType | FloatKind) -> str:
        return "Float" if isinstance(elem, FloatKind) else self.rtype(elem)

    def note(self, f: Field) -> str:
        kind = f"{f.type.name}[{f.count.source}]" if f.count is not None else f.type.name
        return kind + (f": {f.doc}" if f.doc else "")

    def kind(self, f: Field) -> str:
        assert isinstance(f.type, FloatKind)
        return "s." + self.naming.float_member(f.type.name)

    def local(self, f: Field) -> str:
        return "f_" + self.naming.field(f.name)

    def uses_settings(self, fields: tuple[Field, ...]) -> bool:
        return any(f.is_float or f.is_tags for f in fields)

    uses_state = staticmethod(uses_record_state)

    # -- validation (validate.rs) ---------------------------------------------
    def tags_member(self, ch: Chunk) -> str | None:
        f = ValidationTables.tags_of(ch)
        return self.naming.field(f.name) if f is not None else None

    def site_values(self, s: Site, obj: str, ti: str) -> str:
        """A statement reporting a site's values in ``obj`` to the checker."""
        a = f"{obj}.{self.naming.field(s.field.name)}"
        plan = self.plan.model(s.field)
        value = "u64::from({v}.0)" if plan_values(plan) else "u64::from({v})"
        if not s.array:
            return f"v.value({s.index}, {ti}, None, {value.format(v=a)});"
        item = value.format(v="*x")
        return f"for (k, x) in {a}.iter().enumerate() {{ v.value({s.index}, {ti}, Some(k), {item}); }}"

    def points_call(self, p: Points, obj: str) -> str:
        """A statement reporting a record's point count and basis to its point rule."""
        tf = ValidationTables.tags_of(self.schema.chunk(p.chunk))
        assert tf is not None
        tag = self.naming.tag_type(p.rule.basis_tag)
        field = self.naming.field(p.rule.basis_field)
        basis_f = next(f for f in self.schema.tag(p.rule.basis_tag).fields if f.name == p.rule.basis_field)
        typed = plan_values(self.plan.model(basis_f))
        value = "u64::from(b.{f}.0)" if typed else "u64::from(b.{f})"
        find = (f"{obj}.{self.naming.field(tf.name)}.iter().find_map(|t| match t {{ "
                f"Tag::{tag}(b) => Some({value.format(f=field)}), _ => None }})")  # fmt: skip
        return f"v.points({p.index}, {obj}.{self.naming.field(p.rule.count)}.len() as u64, {find});"

    def key_value(self, obj: str, chunk: str, key: str) -> str:
        f = next(f for f in self.schema.chunk(chunk).record if f.name == key)
        a = f"{obj}.{self.naming.field(f.name)}"
        plan = self.plan.model(f)
        return f"u64::from({a}.0)" if plan_values(plan) else f"u64::from({a})"

    def uses_floats(self) -> bool:
        return uses_floats(self.schema)

    def any_tag_data(self) -> bool:
        """Whether some tag has fields (else the tag walkers read nothing of theirs)."""
        return any(self.has_data(t) for t in self.schema.tags)

    def has_data(self, t: Tag) -> bool:
        return bool(t.model_fields)

    # -- counts -----------------------------------------------------------
    def count(self, size: Size) -> str:
        """The expression of an array's (or text's) element count, a u64; state a
        size reads is bound first, to locals ``c_<name>`` (``load_state``)."""
        if isinstance(size, Fixed):
            return str(size.n)
        if isinstance(size, FromLength):
            src = "f_" + self.naming.field(size.field)
            return f"u64::from({src})" + (f" * {size.factor}" if size.factor != 1 else "")
        return render_expr(size.expr, ctx_prefix="c_", field_prefix="f_")

    def load_state(self, f: Field, var: StateVar, mode: str) -> list[str]:
        """A ``LoadState`` step: the record-state variable a size reads, as a u64."""
        st = self.naming.state(var.name)
        if var.missing is None:
            return [f"let c_{st} = u64::from(st.{st});"]
        where = f"\"{f.path.split('/')[2]}\", \"{var.name}\""
        if mode == "decode":
            cat = self.naming.error_type(var.missing)
            unset = f'return messages::state_unknown(Category::{cat}, r.pos, "{f.path}", {where})'
        else:
            unset = f'return Err(Problem::new("{f.name}", messages::state_unknown_text({where})))'
        return [f"let c_{st} = match st.{st} {{", "    Some(v) => u64::from(v),", f"    None => {unset},", "};"]

    def set_state(self, var: StateVar, value: str, t: IntType) -> str:
        """A ``SetState`` step: ``value`` (of type ``t``) recorded in a state variable."""
        wrapped = self.as_u32(value, t)
        return f"st.{self.naming.state(var.name)} = " + (f"Some({wrapped});" if var.missing else f"{wrapped};")

    # -- decoding ---------------------------------------------------------
    def decode(self, f: Field, fields: tuple[Field, ...]) -> list[str]:
        """Statements reading field ``f`` into its local: its decode steps."""
        path = f'"{f.path}"'
        v = self.local(f)
        plan = self.plan.field(f)
        n = self.count(plan.size) if isinstance(plan, (ArrayPlan, TextPlan)) else ""
        fixed = isinstance(plan, ArrayPlan) and isinstance(plan.size, Fixed)
        typed = isinstance(plan, ScalarPlan) and plan.values is not None
        out: list[str] = []
        for op in ops.decode_ops(plan, self.schema.state):
            match op:
                case ops.ReadTags(count_size=width):
                    out.append(f"let {v} = d_tags(r, s, st, i, {path}, {width})?;")
                case ops.MarkOffset():
                    out.append(f"let o_{self.naming.field(f.name)} = r.pos;")
                case ops.ReadInt(type=t) if typed:
                    pass  # read inside its enum's constructor (AsValues)
                case ops.ReadInt(type=t):
                    out.append(f"let {v} = r.{self.rtype(t)}({path})?;")
                case ops.AsValues(values=values):
                    assert isinstance(plan, ScalarPlan) and isinstance(plan.elem, IntType)
                    read = f"r.{self.rtype(plan.elem)}({path})?"
                    out.append(f"let {v} = {self.naming.enum_type(values.name, values.kind)}({read});")
                case ops.ReadFloat():
                    out.append(f"let {v} = r.float({self.kind(f)}, {path})?;")
                case ops.LoadState(var=var):
                    out.extend(self.load_state(f, var, "decode"))
                case ops.CheckCount(elem_min_size=width):
                    out.append(f"let n_{v} = {n};")
                    out.append(f'r.check_count(n_{v}, {width}, {path}, "{f.name}")?;')
                case ops.ReadText():
                    out.append(f"let {v} = r.text({n}, {path})?;")
                case ops.ReadInts(type=t) if fixed:
                    rt = self.rtype(t)
                    out.append(f"let {v}: [{rt}; {n}] = {{")
                    out.append(f"    let list = r.{rt}s({n}, {path})?;")
                    out.append("    r.int_array(list)")
                    out.append("};")
                case ops.ReadInts(type=t):
                    items = f"{self.rtype(t)}, {self.inline_items(t)}"
                    out.append(f"let {v} = r.int_list::<{items}>(n_{v} as u32, {path})?;")
                case ops.ReadFloats() if fixed:
                    out.append(f"let {v} = r.float_array::<{n}>({self.kind(f)}, {path})?;")
                case ops.ReadFloats():
                    out.append(f"let {v} = r.floats({self.kind(f)}, n_{v} as u32, {path})?;")
                case ops.CheckLines(counter=g):
                    gn = self.naming.field(g.name)
                    out.append(f'r.check_lines(&{v}, u64::from(f_{gn}), o_{gn}, "{g.path}")?;')
                case ops.SetState(var=var):
                    assert isinstance(plan, (LengthPlan, ScalarPlan)) and isinstance(plan.field.type, IntType)
                    out.append(self.set_state(var, f"{v}.0" if typed else v, plan.field.type))
                case _:
                    assert_never(op)
        return out

    def _len_of(self, arr: Field, obj: str) -> str:
        """The element count an encoder has of a model array (a text's is its bytes')."""
        an = self.naming.field(arr.name)
        return f"{obj}.{an}.0.len()" if arr.text else f"{obj}.{an}.len()"

    # -- encoding ---------------------------------------------------------
    def encode(self, f: Field, fields: tuple[Field, ...], obj: str) -> list[str]:
        """Statements writing field ``f`` of ``obj`` to ``out``: its encode steps."""
        name = self.naming.field(f.name)
        key = f'"{f.name}"'
        plan = self.plan.field(f)
        own = f"{obj}.{name}"
        raw = f"{own}.0" if isinstance(plan, ScalarPlan) and plan.values is not None else own
        value = {LengthPlan: f"v_{name}", LineCountPlan: "lines"}.get(type(plan), raw)  # written, and SetState's
        out: list[str] = []
        for op in ops.encode_ops(plan, self.schema.state):
            match op:
                case ops.WriteTags(count_size=width):
                    out.append(f"e_tags(out, &{own}, s, st, {width})?;")
                case ops.CountOf(array=arr):
                    out.append(f"let n_{name} = {self._len_of(arr, obj)};")
                case ops.CheckMultiple(factor=k, array=arr):
                    out.append(f"if n_{name} % {k} != 0 {{")
                    out.append(f'    return Err(messages::model_multiple("{arr.name}", {k}));')
                    out.append("}")
                    out.append(f"let n_{name} = n_{name} / {k};")
                case ops.CheckMax(type=t, rule="too-long", array=arr):  # the conversion to the length's type
                    out.append(f"let v_{name} = {self.rtype(t)}::try_from(n_{name})")
                    out.append(f'    .map_err(|_| messages::model_too_long("{arr.name}", "{t.name}"))?;')
                case ops.CheckMax(array=text):  # the conversion CountLines began
                    out.append(f'    .map_err(|_| messages::model_too_many_lines("{text.name}"))?;')
                case ops.CheckParallel(other=g, factor=k, array=arr):
                    want = f"n_{name}" if k == 1 else f"n_{name} * {k}"
                    out.append(f"if {self._len_of(g, obj)} != {want} {{")
                    out.append(f'    return Err(messages::model_parallel("{g.name}", {want} as u64, "{arr.name}"));')
                    out.append("}")
                case ops.CountLines(text=text):
                    assert isinstance(plan, LineCountPlan)
                    counted = f'line_count(&{obj}.{self.naming.field(text.name)}, "{text.name}")?'
                    out.append(f"let lines = {self.rtype(plan.type)}::try_from({counted})")
                case ops.LoadState(var=var):
                    out.extend(self.load_state(f, var, "encode"))
                case ops.CheckSize(size=size) if isinstance(plan, TextPlan) or isinstance(size, FromState):
                    have = self._len_of(f, obj)
                    want = f"{size.n}u64" if isinstance(size, Fixed) else self.count(size)
                    out.append(f"if {have} as u64 != {want} {{")
                    out.append(f"    return Err(messages::model_size_rule({key}, {have} as u64, {want}));")
                    out.append("}")
                case ops.CheckSize():
                    pass  # a fixed array's length is its Rust type's
                case ops.WriteInt():
                    out.append(f"out.extend_from_slice(&{value}.to_be_bytes());")
                case ops.WriteFloat():
                    out.append(f"write_floats(out, {self.kind(f)}, std::slice::from_ref(&{own}), {key})?;")
                case ops.WriteText():
                    out.append(f"out.extend_from_slice(&{own}.0);")
                case ops.WriteInts():
                    out.append(f"for v in &{own} {{")
                    out.append("    out.extend_from_slice(&v.to_be_bytes());")
                    out.append("}")
                case ops.WriteFloats():
                    out.append(f"write_floats(out, {self.kind(f)}, &{own}, {key})?;")
                case ops.SetState(var=var):
                    assert isinstance(plan, (LengthPlan, ScalarPlan)) and isinstance(plan.field.type, IntType)
                    out.append(self.set_state(var, value, plan.field.type))
                case _:
                    assert_never(op)
        return out

    # -- OB3D-JSON --------------------------------------------------------
    def json_out(self, f: Field, obj: str) -> str:
        a = f"{obj}.{self.naming.field(f.name)}"
        match ops.json_op(self.plan.model(f)):
            case ops.JsonTags():
                return f"j_tags(o, &{a});"
            case ops.JsonText():
                return f"json_string(o, {a}.as_bytes());"
            case ops.JsonFloats():
                return f"json_floats_out(o, &{a});"
            case ops.JsonFloat():
                return f"json_float(o, &{a});"
            case ops.JsonInts():
                return f"json_ints_out(o, &{a});"
            case ops.JsonInt(values=values):
                return f"json_num(o, {a}.0);" if values is not None else f"json_num(o, {a});"
            case unknown:
                assert_never(unknown)

    def json_in(self, f: Field, src: str) -> list[str]:
        """Statements binding local ``f_<name>`` from the JSON object ``src``."""
        v = self.local(f)
        key = f'"{f.name}"'
        get = f"json_field({src}, {key})?"
        match ops.json_op(self.plan.model(f)):
            case ops.JsonTags():
                return [f"let {v} = jin_tags({get}, s)?;"]
            case ops.JsonText():
                return [f"let {v} = json_text({get}, {key})?;"]
            case ops.JsonFloat():
                return [f"let {v} = json_float_in({get}, {self.kind(f)}, {key})?;"]
            case ops.JsonFloats(fixed=n) if n is not None:
                return [
                    f"let {v}: [Float; {n}] = json_floats({get}, {self.kind(f)}, Some({n}), {key})?",
                    "    .try_into()",
                    f"    .map_err(|v: Vec<Float>| messages::model_size_rule({key}, v.len() as u64, {n}))?;",
                ]
            case ops.JsonFloats():
                return [f"let {v} = json_floats({get}, {self.kind(f)}, None, {key})?;"]
            case ops.JsonInt(type=t, values=values):
                read = f"json_int({get}, {t.min_value}, {t.max_value}, {key})? as {self.rtype(t)}"
                if values is not None:
                    read = f"{self.naming.enum_type(values.name, values.kind)}({read})"
                return [f"let {v} = {read};"]
            case ops.JsonInts(type=t, fixed=fixed):
                rt, lo, hi = self.rtype(t), t.min_value, t.max_value
                into = f"Vec<{rt}>" if fixed else f"SmallArray<{rt}, {self.inline_items(t)}>"
                lines = [
                    f"let {v}: {into} = json_list({get}, {f'Some({fixed})' if fixed else 'None'}, {key})?",
                    "    .iter()",
                    f"    .map(|x| json_int(x, {lo}, {hi}, {key}).map(|n| n as {rt}))",
                    "    .collect::<Result<_, _>>()?;",
                ]
                if fixed:
                    lines += [
                        f"let {v}: [{rt}; {fixed}] =",
                        f"    {v}.try_into().map_err(|v: Vec<{rt}>| {{",
                        f"        messages::model_size_rule({key}, v.len() as u64, {fixed})",
                        "    })?;",
                    ]
                return lines
            case unknown:
                assert_never(unknown)

    def init(self, fields: tuple[Field, ...]) -> str:
        """A struct literal's fields from the locals."""
        return ", ".join(f"{self.naming.field(f.name)}: {self.local(f)}" for f in fields if not f.derived)

    @staticmethod
    def encoding(enc: str) -> str:
        return {
            "ieee-single": "IeeeSingle",
            "ieee-double": "IeeeDouble",
            "m68k-extended": "M68kExtended",
            "charstring": "CharString",
            "uint8": "UInt8",
            "uint16": "UInt16",
            "uint32": "UInt32",
        }[enc]

    def state_type(self, name: str) -> str:
        return "Option<u32>" if self.schema.state_var(name).missing else "u32"

    def state_default(self, name: str) -> str:
        var = self.schema.state_var(name)
        return "None" if var.missing else str(var.default or 0)

    def has_records(self) -> bool:
        """Whether the schema has a chunk of records: a match on an empty Record
        must be on the value (``*record``), which a reference to it is not."""
        return any(c.layout == "counted" for c in self.schema.chunks)
