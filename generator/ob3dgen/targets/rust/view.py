"""The Rust spellings of the zero-copy view (src/view.rs): the view types,
their readers (the decoder's field plan through the runtime's `*_ref`
readers: the same checks in the same order as `RustCode.decode`), and the
digest, which is the C library's, value for value, so that `ob3d-c view`
and `ob3d-rs view` print the same digest for a file."""

from __future__ import annotations

from typing import assert_never

from ob3dgen.codegen.naming import chunk_snake
from ob3dgen.ir import ops
from ob3dgen.ir.plan import ArrayPlan, Fixed, LengthPlan, LineCountPlan, ScalarPlan, TagListPlan, TextPlan
from ob3dgen.schema.model import Field, IntType, Schema

from .code import RustCode


class RustView:
    def __init__(self, schema: Schema, code: RustCode) -> None:
        self.schema = schema
        self.plan = code.plan
        self.code = code
        self.naming = code.naming

    # -- names ---------------------------------------------------------------
    def tag_view(self, tag: str) -> str:
        return f"{self.naming.tag_type(tag)}View"

    def record_view(self, chunk: str) -> str:
        return f"{self.naming.record_type(chunk)}View"

    def chunk_view(self, chunk: str) -> str:
        return f"{self.naming.chunk_type(chunk)}View"

    @staticmethod
    def method(chunk: str, what: str) -> str:
        """ChunkView's accessor of a chunk's records or fields: `vert_records`, `pref_fields`."""
        word = chunk_snake(chunk)
        return f"{what}_{word}" if word[0].isdigit() else f"{word}_{what}"

    def lifetime(self, fields: tuple[Field, ...]) -> bool:
        """Whether a view struct of these fields borrows from the file."""
        for f in fields:
            if f.derived:
                continue
            match self.plan.field(f):
                case ScalarPlan(elem=IntType()) | ArrayPlan(elem=IntType(), size=Fixed()):
                    continue
                case TagListPlan() | TextPlan() | ScalarPlan() | ArrayPlan():
                    return True
                case LengthPlan() | LineCountPlan():
                    continue  # derived: skipped above
                case unknown:
                    assert_never(unknown)
        return False

    def tags_borrow(self) -> bool:
        """Whether some tag's view borrows from the file (else `TagView` needs a
        variant of its own to use its lifetime)."""
        return any(self.lifetime(t.fields) for t in self.schema.tags if t.model_fields)

    def generic(self, name: str, fields: tuple[Field, ...]) -> str:
        return f"{name}<'a>" if self.lifetime(fields) else name

    # -- types -----------------------------------------------------------------
    def field_type(self, f: Field) -> str:
        match self.plan.field(f):
            case TagListPlan():
                return "TagsView<'a>"
            case TextPlan():
                return "&'a [u8]"
            case ScalarPlan(values=values) if values is not None:
                return self.naming.enum_type(values.name, values.kind)
            case ScalarPlan(elem=IntType() as t):
                return self.code.rtype(t)
            case ScalarPlan():
                return "FloatRef<'a>"
            case ArrayPlan(elem=IntType() as t, size=Fixed(n=n)):
                return f"[{self.code.rtype(t)}; {n}]"
            case ArrayPlan(size=Fixed(n=n)):
                return f"[FloatRef<'a>; {n}]"
            case ArrayPlan(elem=IntType() as t):
                return f"Ints<'a, {self.code.rtype(t)}>"
            case ArrayPlan():
                return "Floats<'a>"
            case LengthPlan() | LineCountPlan():
                raise AssertionError(f"{f.path}: a derived field has no member")
            case unknown:
                assert_never(unknown)

    # -- reading ---------------------------------------------------------------
    def read(self, f: Field, fields: tuple[Field, ...]) -> list[str]:
        """Statements binding field ``f``'s local: ``RustCode.decode``'s steps, borrowing."""
        plan = self.plan.field(f)
        integer = isinstance(plan, ScalarPlan) and isinstance(plan.elem, IntType)
        if integer or isinstance(plan, (LengthPlan, LineCountPlan)):
            return self.code.decode(f, fields)  # an integer is read as decode reads it
        path = f'"{f.path}"'
        v = self.code.local(f)
        n = self.code.count(plan.size) if isinstance(plan, (ArrayPlan, TextPlan)) else ""
        fixed = isinstance(plan, ArrayPlan) and isinstance(plan.size, Fixed)
        out: list[str] = []
        for op in ops.decode_ops(plan, self.schema.state):
            match op:
                case ops.ReadTags(count_size=width):
                    out.append(f"let {v} = v_tags(r, s, st, i, {path}, {width})?;")
                case ops.ReadFloat():
                    out.append(f"let {v} = r.float_ref({self.code.kind(f)}, {path})?;")
                case ops.LoadState(var=var):
                    out.extend(self.code.load_state(f, var, "decode"))
                case ops.CheckCount(elem_min_size=width):
                    out.append(f"let n_{v} = {n};")
                    out.append(f'r.check_count(n_{v}, {width}, {path}, "{f.name}")?;')
                case ops.ReadText():
                    out.append(f"let {v} = r.text_ref({n}, {path})?;")
                case ops.ReadInts(type=t) if fixed:
                    out.append(f"let {v}: [{self.code.rtype(t)}; {n}] = r.int_array_ref({path})?;")
                case ops.ReadInts(type=t):
                    out.append(f"let {v} = r.ints_ref::<{self.code.rtype(t)}>(n_{v} as u32, {path})?;")
                case ops.ReadFloats() if fixed:
                    out.append(f"let {v} = r.float_refs::<{n}>({self.code.kind(f)}, {path})?;")
                case ops.ReadFloats():
                    out.append(f"let {v} = r.floats_ref({self.code.kind(f)}, n_{v} as u32, {path})?;")
                case ops.CheckLines(counter=g):
                    gn = self.naming.field(g.name)
                    out.append(f'r.check_lines_ref({v}, u64::from(f_{gn}), o_{gn}, "{g.path}")?;')
                case ops.MarkOffset() | ops.ReadInt() | ops.AsValues() | ops.SetState():
                    raise AssertionError(f"{f.path}: {op} is an integer's, read by decode")
                case _:
                    assert_never(op)
        return out

    # -- the digest ---------------------------------------------------------------
    def digest(self, f: Field, obj: str, side: str) -> list[str]:
        """Statements mixing field ``f`` of ``obj`` into ``h``, as the C library's digest does;
        ``side`` is "doc" (the model's struct) or "view"."""
        value = f"{obj}.{self.naming.field(f.name)}"
        plan = self.plan.field(f)
        match plan:
            case TagListPlan():
                return [f"dg_tags_{side}(h, &{value});"]
            case TextPlan():
                text = f"{value}.as_bytes()" if side == "doc" else value
                return [f"dg_text(h, {text});"]
            case ScalarPlan(values=values) if values is not None:
                return [f"dg_int(h, i64::from({value}.0));"]
            case ScalarPlan(elem=IntType()):
                return [f"dg_int(h, i64::from({value}));"]
            case ScalarPlan():
                return [f"dg_float_{side}(h, &{value});"]
            case ArrayPlan(elem=IntType(), size=Fixed()):
                return [f"for x in {value} {{", "    dg_int(h, i64::from(x));", "}"]
            case ArrayPlan(size=Fixed()):
                return [f"for x in &{value} {{", f"    dg_float_{side}(h, x);", "}"]
            case ArrayPlan(elem=IntType()):
                each = f"for x in {value}.iter() {{" if side == "view" else f"for &x in &{value} {{"
                return [f"dg_int(h, {value}.len() as i64);", each, "    dg_int(h, i64::from(x));", "}"]
            case ArrayPlan():
                each = f"for x in {value}.iter() {{" if side == "view" else f"for x in &{value} {{"
                mix = "    dg_float_view(h, &x);" if side == "view" else "    dg_float_doc(h, x);"
                return [f"dg_int(h, {value}.len() as i64);", each, mix, "}"]
            case LengthPlan() | LineCountPlan():
                return []  # derived: not in the model, so not in its digest
            case unknown:
                assert_never(unknown)
