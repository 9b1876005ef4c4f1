"""The Python target: generated/python/ob3d, a pure-Python OB3D codec."""

from __future__ import annotations

import re
from pathlib import Path
from typing import assert_never

from ob3dgen.codegen.imports import ImportList, lines, prune_imports
from ob3dgen.codegen.naming import wrap
from ob3dgen.ir import ops
from ob3dgen.ir.layout import plan_of
from ob3dgen.ir.plan import ArrayPlan, Fixed, FromLength, LengthPlan, ScalarPlan, Size, TextPlan, typed_value_sets
from ob3dgen.schema.expr import render as render_expr
from ob3dgen.schema.model import Field, FloatKind, IntType, Schema, StateVar, uses_floats, uses_record_state

from ... import codec_version
from ..common import c_quoted, environment, header_text, printable, validation_context
from .accel import AccelCode
from .messages import python_module
from .naming import python_namer
from .wrap import wrapped

HERE = Path(__file__).resolve().parent
RUNTIME = HERE / "runtime"  # copied into every tree as it is
LICENSE = HERE.parent / "LICENSE"

MODULES = {
    "package_init.py.j2": "ob3d/__init__.py",
    "schema.py.j2": "ob3d/schema.py",
    "errors.py.j2": "ob3d/errors.py",
    "model.py.j2": "ob3d/model.py",
    "codec.py.j2": "ob3d/codec.py",
    "jsonform.py.j2": "ob3d/jsonform.py",
    "validation.py.j2": "ob3d/validation.py",
}


# how a Python module's import lists are spelled (codegen/imports.py prunes them)
IMPORTS = ImportList(
    re.compile(r"from (?P<module>\.\w+) import \(\n(?P<names>(?:    \w+,\n)+)\)\n"),
    lines,
    lambda module, names: f"from {module} import (\n" + "".join(f"    {x},\n" for x in names) + ")\n",
)


class PythonEmitter:
    name = "python"

    def emit(self, schema: Schema) -> dict[str, str]:
        env = environment(HERE / "templates")
        env.filters["pydoc"] = pydoc
        env.filters["pyrepr"] = pystr
        env.filters["pytuple"] = pytuple
        env.filters["cstr"] = c_quoted  # for the accelerator's C
        code = PyCode(schema)
        context = {
            "schema": schema,
            "n": code.naming,
            "py": code,
            "header": header_text(schema),
            "version": codec_version(schema.info.version),
        }
        context.update(validation_context(schema))
        # rendered, unused imports pruned (long lines are broken below, wrap.py says why)
        files = {out: prune_imports(env.get_template(tmpl).render(context), IMPORTS) for tmpl, out in MODULES.items()}
        for name in ("_runtime.py", "_container.py", "_validate.py"):
            runtime = (RUNTIME / name).read_text(encoding="utf-8")
            files[f"ob3d/{name}"] = (
                f"# {header_text(schema)}\n# Copied from generator/ob3dgen/targets/python/runtime/{name}.\n" + runtime
            )
        files["ob3d/_messages.py"] = python_module(schema, header_text(schema))
        # every module's long lines broken, the runtime copies' and the catalog's headers too
        files.update({k: wrapped(v) for k, v in files.items() if k.endswith(".py")})
        files["ob3d/py.typed"] = ""
        # a distribution of its own: pip install generated/python (or the wheel built from it)
        # (setup.py only builds the optional accelerator into a wheel when asked)
        package_files = ("pyproject.toml", "README.md", "setup.py")
        for out in package_files:
            files[out] = env.get_template(f"{out}.j2").render(context)
        files["LICENSE"] = (LICENSE).read_text(encoding="utf-8")
        # the optional accelerator, over the C target's codec (accel.py says why)
        accel = AccelCode(schema)
        files["ob3d/_accel.c"] = env.get_template("_accel.c.j2").render(context, n=accel.c, a=accel)
        return files


def pystr(text: str) -> str:
    """A Python string literal, double-quoted when it can be (ruff's style).

    >>> print(pystr('{"tag":"X"'))
    '{"tag":"X"'
    >>> print(pystr("abc"))
    "abc"
    """
    return repr(text) if '"' in text else '"' + repr(text)[1:-1] + '"'


def pytuple(items: list[str]) -> str:
    """A tuple literal of strings: ``("tag",)``, ``("tag", "name")``."""
    return "(" + ", ".join(f'"{k}"' for k in items) + ("," if len(items) == 1 else "") + ")"


def pydoc(text: str, width: int = 80, indent: str = "") -> str:
    """Doc text made safe inside a triple-quoted docstring, wrapped.

    >>> pydoc('he said "hi"')
    'he said "hi\\\\"'
    >>> pydoc("a\\\\b")
    'a\\\\\\\\b'
    """
    lines = wrap(printable(text).replace("\\", "\\\\").replace('"""', '\\"""'), width)
    body = ("\n" + indent).join(lines)
    return body[:-1] + '\\"' if body.endswith('"') else body


class PyCode:
    """Python spellings of the model: types, and the statements that decode,
    encode and convert each field.  Used by the templates as helpers."""

    def __init__(self, schema: Schema) -> None:
        self.schema = schema
        self.plan = plan_of(schema)
        self.naming = python_namer()

    def accel_fingerprint(self) -> str:
        """The model's digest that ob3d._accel must have been built for."""
        return AccelCode(self.schema).fingerprint()

    # -- names ------------------------------------------------------------
    def var(self, f: Field) -> str:
        return "v_" + self.naming.field(f.name)

    def attr(self, f: Field) -> str:
        return self.naming.field(f.name)

    def kind(self, f: Field) -> str:
        assert isinstance(f.type, FloatKind)
        return "s." + self.naming.float_member(f.type.name)

    # -- types ------------------------------------------------------------
    def type_note(self, f: Field) -> str:
        """The field's wire type as the schema writes it: ``COORFLOAT[ctx.cols]``."""
        base = f.type.name
        return f"{base}[{f.count.source}]" if f.count is not None else base

    def value_type(self, f: Field) -> str | None:
        """The enum or flags class typing a scalar integer field, if any."""
        if f.derived:
            return None
        plan = self.plan.model(f)
        if isinstance(plan, ScalarPlan) and plan.values is not None:
            return self.naming.enum_type(plan.values.name, plan.values.kind)
        return None

    def uses_floats(self) -> bool:
        return uses_floats(self.schema)

    def value_types(self) -> list[str]:
        """Every enum and flags class some model field is typed by, in import order."""
        return self.isort_order([self.naming.enum_type(e.name, e.kind) for e in typed_value_sets(self.schema)])

    def annotation(self, f: Field) -> str:
        if (typed := self.value_type(f)) is not None:
            return typed
        if f.is_tags:
            return "list[Tag]"
        if f.text:
            return "str"
        base = "FloatValue" if f.is_float else "int"
        return f"list[{base}]" if f.is_array else base

    # -- counts -----------------------------------------------------------
    def count(self, f: Field, size: Size, mode: str) -> str:
        """The expression naming the element count of array (or text) ``f``.
        ``mode`` is 'decode' or 'encode'; state a size reads is bound first
        (its ``LoadState`` steps, to locals ``c_<name>``)."""
        if isinstance(size, Fixed):
            return str(size.n)
        if isinstance(size, FromLength):
            if mode == "decode":
                src = "v_" + self.naming.field(size.field)
                return src if size.factor == 1 else f"{src} * {size.factor}"
            return f"len(t.{self.attr(f)})"
        return render_expr(size.expr, ctx_prefix="c_", field_prefix="v_")

    def load_state(self, f: Field, var: StateVar, mode: str) -> list[str]:
        """A ``LoadState`` step: the record-state variable a size reads, into a local."""
        local = "c_" + self.naming.state(var.name)
        lines = [f"{local} = st.{self.naming.state(var.name)}"]
        if var.missing is not None:
            where = pystr(f.path.split("/")[2])
            lines.append(f"if {local} is None:")
            if mode == "decode":
                message = f"M.state_unknown({pystr(var.missing)}, {where}, {pystr(var.name)})"
                lines += ["    fail_with(", f"        {message},", "        r.pos,"]
                lines += [f"        {pystr(f.path)},", "    )"]
            else:
                message = f'M.state_unknown("bad-model", {where}, {pystr(var.name)})[1]'
                lines.append(f"    raise ModelProblem({message}, {pystr(f.name)})")
        return lines

    # -- decoding ---------------------------------------------------------
    def decode(self, f: Field, fields: tuple[Field, ...]) -> list[str]:
        """Statements reading field ``f`` into its local variable: its decode steps."""
        v, path = self.var(f), repr(f.path)
        plan = self.plan.field(f)
        size = plan.size if isinstance(plan, (ArrayPlan, TextPlan)) else Fixed(1)
        n = self.count(f, size, "decode")
        out: list[str] = []
        for op in ops.decode_ops(plan, self.schema.state):
            match op:
                case ops.ReadTags(count_size=width):
                    out.append(f"{v} = _d_tags(r, s, st, i, {path}, {width})")
                case ops.MarkOffset():
                    out.append(f"o_{self.naming.field(f.name)} = r.pos")
                case ops.ReadInt(type=t):
                    out.append(self._read_int(v, t, path))
                case ops.AsValues(values=values):  # after the read: the value may be one the type does not name
                    out.append(f"{v} = {self.naming.enum_type(values.name, values.kind)}({v})")
                case ops.ReadFloat():
                    out.append(f"{v} = {self.kind(f)}.read(r, {path})")
                case ops.LoadState(var=var):
                    out.extend(self.load_state(f, var, "decode"))
                case ops.CheckCount(elem_min_size=width):
                    out.append(f"r.check_count({n}, {width}, {path}, {f.name!r})")
                case ops.ReadText():
                    out.append(f"{v} = r.text({n}, {path})")
                case ops.ReadInts(type=t):
                    out.append(f"{v} = r.ints({t.size}, {t.signed}, {n}, {path})")
                case ops.ReadFloats():
                    out.append(f"{v} = {self.kind(f)}.read_n(r, {n}, {path})")
                case ops.CheckLines(counter=g):
                    out.append(f"check_lines({v}, {self.var(g)}, o_{self.naming.field(g.name)}, {g.path!r})")
                case ops.SetState(var=var):
                    out.append(f"st.{self.naming.state(var.name)} = {v}")
                case _:
                    assert_never(op)
        return out

    @staticmethod
    def _read_int(v: str, t: IntType, p: str) -> str:
        if t.size == 4 and not t.signed:
            return f"{v} = r.u32({p})"
        return f"{v} = r.read_int({t.size}, {t.signed}, {p})"

    # -- encoding ---------------------------------------------------------
    def length_of(self, arr: Field) -> str:
        """The count a length field writes of model array (or text) ``arr``,
        checked to be a list (or a str) first."""
        return f"length(t.{self.attr(arr)}, {pystr(arr.name)}{', True' if arr.text else ''})"

    def encode(self, f: Field, fields: tuple[Field, ...]) -> list[str]:
        """Statements writing field ``f`` of model object ``t`` to ``out``: its encode steps."""
        name, v, a = repr(f.name), self.var(f), f"t.{self.attr(f)}"
        plan = self.plan.field(f)
        size = plan.size if isinstance(plan, (ArrayPlan, TextPlan)) else Fixed(1)
        # what SetState stores: a length's value, or the model's own
        value = v if isinstance(plan, LengthPlan) else a
        out: list[str] = []
        for op in ops.encode_ops(plan, self.schema.state):
            match op:
                case ops.WriteTags(count_size=width):
                    out.append(f"_e_tags(out, {a}, s, st, {width})")
                case ops.CountOf(array=arr):
                    assert isinstance(plan, LengthPlan)
                    counted, k = self.length_of(arr), plan.factor
                    out.append(f"{v} = {counted}" if k == 1 else f"{v}, rem = divmod({counted}, {k})")
                case ops.CheckMultiple(factor=k, array=arr):
                    out.append("if rem:")
                    out.append(f"    raise ModelProblem(M.model_multiple({k})[1], {pystr(arr.name)})")
                case ops.CheckMax(type=t, rule="too-long", array=arr):
                    # the array is what the model holds, so it is what the message names (as in every codec)
                    out.append(f"if {v} > {t.max_value}:")
                    out.append(f"    raise ModelProblem(M.model_too_long({pystr(t.name)})[1], {pystr(arr.name)})")
                case ops.CheckMax(type=t, array=text):
                    out.append(f"if {v} > {t.max_value}:")
                    out.append(f"    raise ModelProblem(M.model_too_many_lines()[1], {pystr(text.name)})")
                case ops.CheckParallel(other=g, factor=k, array=arr):
                    want = v if k == 1 else f"{v} * {k}"
                    out.append(f"if {self.length_of(g)} != {want}:")
                    message = f"M.model_parallel({want}, {pystr(arr.name)})[1]"
                    out.append(f"    raise ModelProblem({message}, {pystr(g.name)})")
                case ops.CountLines(text=text):
                    out.append(f"{v} = line_count(t.{self.attr(text)}, {pystr(text.name)})")
                case ops.LoadState(var=var):
                    out.extend(self.load_state(f, var, "encode"))
                case ops.CheckSize():
                    need = "need_text_len" if isinstance(plan, TextPlan) else "need_len"
                    out.append(f"{need}({a}, {self.count(f, size, 'encode')}, {name})")
                case ops.WriteInt(type=t):
                    out.append(f"put_int(out, {v if f.derived else a}, {t.size}, {t.signed}, {name})")
                case ops.WriteFloat():
                    out.append(f"{self.kind(f)}.write_n(out, ({a},), {name})")
                case ops.WriteText():
                    out.append(f"out += latin1({a}, {name})")
                case ops.WriteInts(type=t):
                    out.append(f"put_ints(out, {a}, {t.size}, {t.signed}, {name})")
                case ops.WriteFloats():
                    out.append(f"{self.kind(f)}.write_n(out, {a}, {name})")
                case ops.SetState(var=var):
                    out.append(f"st.{self.naming.state(var.name)} = {value}")
                case _:
                    assert_never(op)
        return out

    # -- OB3D-JSON --------------------------------------------------------
    def json_out(self, f: Field, obj: str) -> str:
        """Expression giving the canonical JSON text of a model field."""
        a = f"{obj}.{self.attr(f)}"
        match ops.json_op(self.plan.model(f)):
            case ops.JsonTags():
                return f"_j_tags({a})"
            case ops.JsonText():
                return f"json_string({a})"
            case ops.JsonFloat():
                return f"json_float({a})"
            case ops.JsonFloats():
                return f'"[" + ",".join([json_float(x) for x in {a}]) + "]"'
            case ops.JsonInts():
                return f'"[" + ",".join(map(str, {a})) + "]"'
            case ops.JsonInt(values=values):
                # an enum or flags member is written as its number: str() of one
                # names it on Python 3.10, which the codec supports
                return f"str(int({a}))" if values is not None else f"str({a})"
            case unknown:
                assert_never(unknown)

    def json_in(self, f: Field, obj: str) -> str:
        """Expression parsing a model field from the JSON object ``obj``."""
        tok, name = f"{obj}[{f.name!r}]", repr(f.name)
        match ops.json_op(self.plan.model(f)):
            case ops.JsonTags():
                return f"_jin_tags({tok}, s)"
            case ops.JsonText():
                return f"json_text({tok}, {name})"
            case ops.JsonInt(type=t, values=values):
                read = f"json_int({tok}, {t.min_value}, {t.max_value}, {name})"
                return f"{self.naming.enum_type(values.name, values.kind)}({read})" if values else read
            case ops.JsonFloat():
                return f"{self.kind(f)}.from_json({tok}, {name})"
            # a fixed size is checked as the list is read, before its elements, as in every codec
            case ops.JsonInts(type=t, fixed=fixed):
                n = f", {fixed}" if fixed is not None else ""
                return f"json_ints({tok}, {t.min_value}, {t.max_value}, {name}{n})"
            case ops.JsonFloats(fixed=fixed):
                n = f", {fixed}" if fixed is not None else ""
                return f"{self.kind(f)}.from_json_list({tok}, {name}{n})"
            case unknown:
                assert_never(unknown)

    # -- lint-clean spellings ----------------------------------------------
    @staticmethod
    def isort_order(names: list[str]) -> list[str]:
        """Names in the order ruff's isort and RUF022 expect: CONSTANTS,
        then Classes, then functions."""

        def key(name: str) -> tuple[int, list[str | int]]:
            bare = name.lstrip("_")
            rank = 0 if bare.isupper() else 1 if bare[:1].isupper() else 2
            natural: list[str | int] = [int(p) if p.isdigit() else p.lower() for p in re.split(r"([0-9]+)", name)]
            return rank, natural

        return sorted(names, key=key)

    def model_names(self) -> list[str]:
        """Every tag, record and chunk class of model.py."""
        names = [self.naming.tag_type(t.name) for t in self.schema.tags]
        for c in self.schema.chunks:
            names.append(self.naming.chunk_type(c.name))
            if c.layout == "counted":
                names.append(self.naming.record_type(c.name))
        return names

    def error_classes(self) -> list[str]:
        return self.isort_order([self.naming.error_type(e.name) for e in self.schema.errors])

    def settings_slots(self) -> list[str]:
        return sorted([self.naming.float_member(k.name) for k in self.schema.float_kinds] + ["values"])

    def state_slots(self) -> list[str]:
        return sorted(self.naming.state(v.name) for v in self.schema.state)

    needs_state = staticmethod(uses_record_state)

    @staticmethod
    def needs_index(fields: tuple[Field, ...]) -> bool:
        """Whether decoding names the record index (the tags loop's messages do)."""
        return any(f.is_tags for f in fields)

    # -- tables -----------------------------------------------------------
    @staticmethod
    def bytes_literal(value: int) -> str:
        return repr(value.to_bytes(4, "big"))

    @staticmethod
    def id_literal(chunk_id: str) -> str:
        return repr(chunk_id.encode("latin-1"))

    def state_default(self, name: str) -> str:
        d = self.schema.state_var(name).default
        return "None" if d is None else str(d)

    def state_annotation(self, name: str) -> str:
        return "int | None" if self.schema.state_var(name).default is None else "int"


EMITTER = PythonEmitter
