"""The TypeScript target: generated/ts, an ES module package with no runtime dependencies."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import assert_never

from ob3dgen.codegen.imports import ImportList, lines, prune_imports
from ob3dgen.ir import ops
from ob3dgen.ir.layout import plan_of
from ob3dgen.ir.plan import ArrayPlan, Fixed, FromLength, LengthPlan, ScalarPlan, Size, TextPlan
from ob3dgen.ir.sample import sample
from ob3dgen.schema.expr import render as render_expr
from ob3dgen.schema.model import Field, FloatKind, IntType, Schema, StateVar, uses_floats, uses_record_state

from ... import codec_version
from ..common import environment, header_text, printable, validation_context
from .messages import ts_module
from .naming import CHUNK_KEYS, TAG_KEYS, ts_namer

HERE = Path(__file__).resolve().parent
RUNTIME = HERE / "runtime"  # copied into every tree as it is
LICENSE = HERE.parent / "LICENSE"

MODULES = {
    "model.ts.j2": "src/model.ts",
    "schema.ts.j2": "src/schema.ts",
    "codec.ts.j2": "src/codec.ts",
    "json.ts.j2": "src/json.ts",
    "index.ts.j2": "src/index.ts",
    "validation.ts.j2": "src/validation.ts",
    "package.json.j2": "package.json",
    "tsconfig.json.j2": "tsconfig.json",
    "README.md.j2": "README.md",
    "test.mjs.j2": "test/basic.test.mjs",
}
RUNTIME_FILES = {
    "runtime.ts": "src/runtime.ts",
    "container.ts": "src/container.ts",
    "validate.ts": "src/validate.ts",
    "cli.ts": "src/cli.ts",
}

# how a TypeScript module's import lists are spelled (codegen/imports.py prunes them)
IMPORTS = ImportList(
    re.compile(r"import \{\n(?P<names>(?:  (?:type )?\w+,\n)+)\} from (?P<module>\"[./\w]+\");\n"),
    lines,
    lambda module, names: "import {\n" + "".join(f"  {x},\n" for x in names) + f"}} from {module};\n",
    bound=lambda entry: entry.split()[-1],  # "type C" binds C
    use=r"(?<![\w.])",  # not a member access: x.a is not a use of a
)


def tsstr(text: str) -> str:
    """A TypeScript string literal (JSON's spelling is one).

    >>> print(tsstr('{"tag":"X"'))
    "{\\"tag\\":\\"X\\""
    """
    return json.dumps(text)


def tsdoc(text: str) -> str:
    """Doc text made safe inside a /** */ comment: printable, and no comment end."""
    return printable(text).replace("*/", "*\\/")


class TsEmitter:
    name = "ts"

    def emit(self, schema: Schema) -> dict[str, str]:
        env = environment(HERE / "templates")
        env.filters["tsstr"] = tsstr
        env.filters["tsdoc"] = tsdoc
        code = TsCode(schema)
        context = {
            "schema": schema,
            "n": code.naming,
            "ts": code,
            "header": header_text(schema),
            "version": codec_version(schema.info.version),
            "sample": sample(schema),
            "chunk_keys": CHUNK_KEYS,
            "tag_keys": TAG_KEYS,
        }
        context.update(validation_context(schema))
        files = {out: prune_imports(env.get_template(tmpl).render(context), IMPORTS) for tmpl, out in MODULES.items()}
        for name, out in RUNTIME_FILES.items():
            runtime = (RUNTIME / name).read_text(encoding="utf-8")
            shebang = ""
            if runtime.startswith("#!"):  # a program's #! line must stay the first
                shebang, runtime = runtime.split("\n", 1)
                shebang += "\n"
            origin = f"// Copied from generator/ob3dgen/targets/ts/runtime/{name}.\n"
            files[out] = f"{shebang}// {header_text(schema)}\n{origin}{runtime}"
        files["src/messages.ts"] = ts_module(schema, header_text(schema))
        # the linter's settings: its recommended rules, but for two of style that the
        # generated code breaks on purpose (the `!` after a checked index read, and
        # JSON text built by concatenation)
        files["biome.json"] = (RUNTIME / "biome.json").read_text(encoding="utf-8")
        files["LICENSE"] = LICENSE.read_text(encoding="utf-8")
        # the program npm links: a file of the source tree, since npm checks a package's bin
        # before prepack has built dist/ and drops one that is not there yet
        files["bin/ob3d-ts.js"] = f'#!/usr/bin/env node\n// {header_text(schema)}\nimport "../dist/cli.js";\n'
        return files


class TsCode:
    """TypeScript spellings of the model: types, and the statements that
    decode, encode and convert each field.  Used by the templates."""

    def __init__(self, schema: Schema) -> None:
        self.schema = schema
        self.plan = plan_of(schema)
        self.naming = ts_namer()

    def has_records(self) -> bool:
        """Whether the schema has a chunk of records (its record helpers are otherwise unused)."""
        return any(c.layout == "counted" for c in self.schema.chunks)

    def uses_floats(self) -> bool:
        return uses_floats(self.schema)

    # -- names ------------------------------------------------------------
    @staticmethod
    def var(f: Field) -> str:
        # the schema's own spelling, as the size expressions name it (expr.render)
        return "v_" + f.name

    def tag_attr(self, f: Field) -> str:
        return self.naming.field(f.name, TAG_KEYS)

    def attr(self, f: Field) -> str:
        """A record's or chunk's property (a chunk's record-less fields share its object with `id`)."""
        return self.naming.field(f.name, CHUNK_KEYS)

    def kind(self, f: Field) -> str:
        assert isinstance(f.type, FloatKind)
        return "s." + self.naming.float_member(f.type.name)

    # -- types ------------------------------------------------------------
    def type_note(self, f: Field) -> str:
        base = f.type.name
        return f"{base}[{f.count.source}]" if f.count is not None else base

    def annotation(self, f: Field) -> str:
        if f.is_tags:
            return "Tag[]"
        if f.text:
            return "string"
        plan = self.plan.model(f)
        if isinstance(plan, ScalarPlan) and plan.values is not None:
            return self.naming.enum_type(plan.values.name, plan.values.kind)
        base = "FloatValue" if f.is_float else "number"
        return f"{base}[]" if f.is_array else base

    # -- counts -----------------------------------------------------------
    def count(self, f: Field, size: Size, mode: str, obj: str = "t") -> str:
        """The expression naming the element count of array (or text) ``f``;
        state a size reads is bound first (``load_state``).  ``mode`` is
        'decode' or 'encode'."""
        if isinstance(size, Fixed):
            return str(size.n)
        if isinstance(size, FromLength):
            if mode == "decode":
                src = "v_" + size.field
                return src if size.factor == 1 else f"{src} * {size.factor}"
            return f"{obj}.{self.attr(f)}.length"
        # a local per field: several fields of one function may read the same variable
        return render_expr(size.expr, ctx_prefix=f"c_{f.name}_", field_prefix="v_")

    def load_state(self, f: Field, var: StateVar, mode: str) -> list[str]:
        """A ``LoadState`` step: the record-state variable a size reads, into a local."""
        local = f"c_{f.name}_{var.name}"
        lines = [f"const {local} = st.{self.naming.state(var.name)};"]
        if var.missing is None:
            return lines
        where = tsstr(f.path.split("/")[2])
        lines.append(f"if ({local} === null) {{")
        if mode == "decode":
            message = f"M.stateUnknown({tsstr(var.missing)}, {where}, {tsstr(var.name)})"
            lines.append(f"  failWith({message}, r.pos, {tsstr(f.path)});")
        else:
            message = f'M.stateUnknown("bad-model", {where}, {tsstr(var.name)})[1]'
            lines.append(f"  throw new ModelProblem({message}, {tsstr(f.name)});")
        lines.append("}")
        return lines

    # -- decoding ---------------------------------------------------------
    def decode(self, f: Field, fields: tuple[Field, ...]) -> list[str]:
        """Statements reading field ``f`` into its local constant: its decode steps."""
        v, path = self.var(f), tsstr(f.path)
        plan = self.plan.field(f)
        n = self.count(f, plan.size, "decode") if isinstance(plan, (ArrayPlan, TextPlan)) else ""
        out: list[str] = []
        for op in ops.decode_ops(plan, self.schema.state):
            match op:
                case ops.ReadTags(count_size=width):
                    out.append(f"const {v} = dTags(r, s, st, i, {path}, {width});")
                case ops.MarkOffset():
                    out.append(f"const o_{f.name} = r.pos;")
                case ops.ReadInt(type=t):
                    out.append(f"const {v} = {self._read_int(t, path)};")
                case ops.AsValues():
                    pass  # a TypeScript enum member is its number
                case ops.ReadFloat():
                    out.append(f"const {v} = {self.kind(f)}.read(r, {path});")
                case ops.LoadState(var=var):
                    out.extend(self.load_state(f, var, "decode"))
                case ops.CheckCount(elem_min_size=width):
                    out.append(f"r.checkCount({n}, {width}, {path}, {tsstr(f.name)});")
                case ops.ReadText():
                    out.append(f"const {v} = r.text({n}, {path});")
                case ops.ReadInts(type=t):
                    out.append(f"const {v} = r.ints({t.size}, {self._bool(t.signed)}, {n}, {path});")
                case ops.ReadFloats():
                    out.append(f"const {v} = {self.kind(f)}.readN(r, {n}, {path});")
                case ops.CheckLines(counter=g):
                    out.append(f"checkLines({v}, {self.var(g)}, o_{g.name}, {tsstr(g.path)});")
                case ops.SetState(var=var):
                    out.append(f"st.{self.naming.state(var.name)} = {v};")
                case _:
                    assert_never(op)
        return out

    @staticmethod
    def _bool(b: bool) -> str:
        return "true" if b else "false"

    def _read_int(self, t: IntType, p: str) -> str:
        if t.size == 4 and not t.signed:
            return f"r.u32({p})"
        return f"r.readInt({t.size}, {self._bool(t.signed)}, {p})"

    # -- encoding ---------------------------------------------------------
    def encode(self, f: Field, fields: tuple[Field, ...], obj: str = "t", tag: bool = False) -> list[str]:
        """Statements writing field ``f`` of model object ``obj`` to ``out``: its encode steps."""
        name, v = tsstr(f.name), self.var(f)

        def prop(g: Field) -> str:
            return f"{obj}.{self.tag_attr(g) if tag else self.attr(g)}"

        plan = self.plan.field(f)
        value = v if isinstance(plan, LengthPlan) else prop(f)  # what SetState stores
        out: list[str] = []
        for op in ops.encode_ops(plan, self.schema.state):
            match op:
                case ops.WriteTags(count_size=width):
                    out.append(f"eTags(out, {prop(f)}, s, st, {width});")
                case ops.CountOf(array=arr):
                    assert isinstance(plan, LengthPlan)
                    divided = "" if plan.factor == 1 else f" / {plan.factor}"
                    out.append(f"const {v} = lengthOf({prop(arr)}, {tsstr(arr.name)}){divided};")
                case ops.CheckMultiple(factor=k, array=arr):
                    out.append(f"if (!Number.isInteger({v})) {{")
                    out.append(f"  throw new ModelProblem(M.modelMultiple({k})[1], {tsstr(arr.name)});")
                    out.append("}")
                case ops.CheckMax(type=t, rule="too-long", array=arr):
                    # the array is what the model holds, so it is what the message names (as in every codec)
                    out.append(f"if ({v} > {t.max_value}) {{")
                    out.append(f"  throw new ModelProblem(M.modelTooLong({tsstr(t.name)})[1], {tsstr(arr.name)});")
                    out.append("}")
                case ops.CheckMax(type=t, array=text):
                    out.append(f"if ({v} > {t.max_value}) {{")
                    out.append(f"  throw new ModelProblem(M.modelTooManyLines()[1], {tsstr(text.name)});")
                    out.append("}")
                case ops.CheckParallel(other=g, factor=k, array=arr):
                    want = v if k == 1 else f"{v} * {k}"
                    out.append(f"if (lengthOf({prop(g)}, {tsstr(g.name)}) !== {want}) {{")
                    message = f"M.modelParallel({want}, {tsstr(arr.name)})[1]"
                    out.append(f"  throw new ModelProblem({message}, {tsstr(g.name)});")
                    out.append("}")
                case ops.CountLines(text=text):
                    out.append(f"const {v} = lineCount({prop(text)}, {tsstr(text.name)});")
                case ops.LoadState(var=var):
                    out.extend(self.load_state(f, var, "encode"))
                case ops.CheckSize(size=size):
                    need = "needTextLen" if isinstance(plan, TextPlan) else "needLen"
                    out.append(f"{need}({prop(f)}, {self.count(f, size, 'encode', obj)}, {name});")
                case ops.WriteInt(type=t):
                    out.append(f"putInt(out, {v if f.derived else prop(f)}, {t.size}, {self._bool(t.signed)}, {name});")
                case ops.WriteFloat():
                    out.append(f"{self.kind(f)}.writeN(out, [{prop(f)}], {name});")
                case ops.WriteText():
                    out.append(f"out.bytes(latin1({prop(f)}, {name}));")
                case ops.WriteInts(type=t):
                    out.append(f"putInts(out, {prop(f)}, {t.size}, {self._bool(t.signed)}, {name});")
                case ops.WriteFloats():
                    out.append(f"{self.kind(f)}.writeN(out, {prop(f)}, {name});")
                case ops.SetState(var=var):
                    out.append(f"st.{self.naming.state(var.name)} = {value};")
                case _:
                    assert_never(op)
        return out

    # -- OB3D-JSON --------------------------------------------------------
    def json_out(self, f: Field, obj: str, tag: bool = False) -> str:
        """Expression giving the canonical JSON text of a model field."""
        a = f"{obj}.{self.tag_attr(f) if tag else self.attr(f)}"
        match ops.json_op(self.plan.model(f)):
            case ops.JsonTags():
                return f"jTags({a})"
            case ops.JsonText():
                return f"jsonString({a})"
            case ops.JsonFloat():
                return f"jsonFloat({a})"
            case ops.JsonFloats():
                return f"jsonFloats({a})"
            case ops.JsonInts():
                return f"jsonInts({a})"
            case ops.JsonInt():
                return f"String({a})"
            case unknown:
                assert_never(unknown)

    def json_in(self, f: Field, obj: str) -> str:
        """Expression parsing a model field from the JSON object ``obj``."""
        tok, name = f"{obj}.get({tsstr(f.name)})", tsstr(f.name)
        match ops.json_op(self.plan.model(f)):
            case ops.JsonTags():
                return f"jinTags({tok}, s)"
            case ops.JsonText():
                return f"jsonText({tok}, {name})"
            case ops.JsonInt(type=t):
                return f"jsonInt({tok}, {t.min_value}, {t.max_value}, {name})"
            case ops.JsonFloat():
                return f"{self.kind(f)}.fromJson({tok}!, {name})"
            # a fixed size is checked as the list is read, before its elements, as in every codec
            case ops.JsonInts(type=t, fixed=fixed):
                n = f", {fixed}" if fixed is not None else ""
                return f"jsonIntList({tok}, {t.min_value}, {t.max_value}, {name}{n})"
            case ops.JsonFloats(fixed=fixed):
                n = f", {fixed}" if fixed is not None else ""
                return f"{self.kind(f)}.fromJsonList({tok}!, {name}{n})"
            case unknown:
                assert_never(unknown)

    # -- whole bodies, and the parameters they use ----------------------------
    def decode_all(self, fields: tuple[Field, ...]) -> list[str]:
        return [line for f in fields for line in self.decode(f, fields)]

    def encode_all(self, fields: tuple[Field, ...], obj: str = "t", tag: bool = False) -> list[str]:
        return [line for f in fields for line in self.encode(f, fields, obj, tag)]

    @staticmethod
    def param(name: str, body: list[str]) -> str:
        """A parameter's name, or with a leading underscore where the body never
        reads it (each function of a kind takes the same parameters).

        >>> TsCode.param("s", ["const v = s.coorfloat.read(r, p);"]), TsCode.param("st", ["x;"])
        ('s', '_st')
        """
        used = any(re.search(rf"(?<![\w.]){re.escape(name)}\b", line) for line in body)
        return name if used else "_" + name

    @staticmethod
    def reads_settings(fields: tuple[Field, ...]) -> bool:
        """Whether reading these fields from OB3D-JSON needs the settings (floats, tags)."""
        return any(f.is_float or f.is_tags for f in fields)

    # -- helpers for the templates ------------------------------------------
    needs_state = staticmethod(uses_record_state)

    @staticmethod
    def needs_index(fields: tuple[Field, ...]) -> bool:
        """Whether decoding names the record index (the tags loop's messages do)."""
        return any(f.is_tags for f in fields)

    @staticmethod
    def id_value(chunk_id: str) -> int:
        """A chunk ID as the 32-bit big-endian number the decoder looks it up by."""
        return int.from_bytes(chunk_id.encode("latin-1"), "big")

    @staticmethod
    def id_bytes(chunk_id: str) -> str:
        return "[" + ", ".join(str(b) for b in chunk_id.encode("latin-1")) + "]"

    def state_default(self, name: str) -> str:
        d = self.schema.state_var(name).default
        return "null" if d is None else str(d)

    def state_type(self, name: str) -> str:
        return "number | null" if self.schema.state_var(name).default is None else "number"

    def enum_types(self) -> list[str]:
        return [self.naming.enum_type(e.name, e.kind) for e in self.schema.enums]


EMITTER = TsEmitter
