"""The Rust target: generated/rust, a dependency-free, unsafe-free crate with
its CLI, tests and a cargo-fuzz target."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

from .. import codec_version
from ..expr import render as render_expr
from ..model import Field, FloatKind, IntType, Schema, Tag, TagsType, uses_record_state
from ..naming import RustNaming, wrap
from ..paths import RUNTIME_DIR
from .common import environment, header_text, quoted

GENERATED = {
    "lib.rs.j2": "src/lib.rs",
    "errors.rs.j2": "src/errors.rs",
    "consts.rs.j2": "src/consts.rs",
    "model.rs.j2": "src/model.rs",
    "codec.rs.j2": "src/codec.rs",
    "json.rs.j2": "src/json.rs",
    "Cargo.toml.j2": "Cargo.toml",
    "README.md.j2": "README.md",
}

COPIED = {
    "runtime.rs": "src/runtime.rs",
    "stream.rs": "src/stream.rs",
    "ob3d_rs.rs": "src/bin/ob3d-rs.rs",
    "tests/basic.rs": "tests/basic.rs",
    "examples/decode.rs": "examples/decode.rs",
    "examples/stream.rs": "examples/stream.rs",
    "examples/build.rs": "examples/build.rs",
    "fuzz_Cargo.toml": "fuzz/Cargo.toml",
    "fuzz_decode.rs": "fuzz/fuzz_targets/decode.rs",
    "rustfmt.toml": "rustfmt.toml",
}

_RUST_TYPES = {
    (1, False): "u8",
    (1, True): "i8",
    (2, False): "u16",
    (2, True): "i16",
    (4, False): "u32",
    (4, True): "i32",
}


class RustEmitter:
    name = "rust"

    def emit(self, schema: Schema) -> dict[str, str]:
        env = environment("rust")
        env.filters["rdoc"] = rdoc
        env.filters["rstr"] = quoted
        code = RustCode(schema)
        header = header_text(schema)
        context = {
            "schema": schema,
            "n": code.naming,
            "rs": code,
            "header": header,
            "version": codec_version(schema.info.version),
        }
        files = {out: prune_imports(env.get_template(tmpl).render(context)) for tmpl, out in GENERATED.items()}
        for src, out in COPIED.items():
            text = (RUNTIME_DIR / "rust" / src).read_text(encoding="utf-8")
            mark = "#" if src.endswith(".toml") else "//"
            files[out] = f"{mark} {header}\n{mark} Copied from generator/ob3dgen/runtime/rust/{src}.\n" + text
        files["LICENSE"] = (RUNTIME_DIR / "LICENSE").read_text(encoding="utf-8")
        # rustfmt is the language's own layout: the crate is formatted by it,
        # with the rustfmt.toml it ships, so `cargo fmt --check` holds.
        config = RUNTIME_DIR / "rust" / "rustfmt.toml"
        for out, text in files.items():
            if out.endswith(".rs"):
                files[out] = rustfmt(text, config)
        return files


_USE_LIST = re.compile(r"use crate::(\w+)::\{([^}]*)\};")


def prune_imports(text: str) -> str:
    r"""Drop the names of a ``use crate::m::{...}`` list that the file never
    uses: a schema without, say, fixed-size float arrays needs no ``Float``
    in its JSON module, and clippy -D warnings would refuse the import.

    >>> prune_imports("use crate::runtime::{a, b, Cc};\nfn f() { a(); Cc::x(); }")
    'use crate::runtime::{a, Cc};\nfn f() { a(); Cc::x(); }'
    """

    def keep(m: re.Match[str]) -> str:
        rest = text[: m.start()] + text[m.end() :]
        names = [x.strip() for x in m.group(2).split(",") if x.strip()]
        used = [x for x in names if re.search(rf"\b{re.escape(x)}\b", rest)]
        return f"use crate::{m.group(1)}::{{{', '.join(used)}}};" if used else ""

    return _USE_LIST.sub(keep, text)


def rustfmt(text: str, config: Path) -> str:
    done = subprocess.run(
        ["rustfmt", "--config-path", str(config), "--emit", "stdout"],
        input=text,
        capture_output=True,
        text=True,
        check=False,
    )
    if done.returncode != 0:
        raise RuntimeError(f"rustfmt failed on generated code: {done.stderr}")
    return done.stdout


def rdoc(text: str, width: int = 90, prefix: str = "/// ") -> str:
    """Doc text as Rust doc-comment lines; brackets escaped so rustdoc sees no links."""
    safe = text.replace("[", "\\[").replace("]", "\\]").replace("<", "&lt;").replace(">", "&gt;")
    return "\n".join(wrap(safe, width, prefix))


class RustCode:
    """Rust spellings of the model, used by the templates as helpers."""

    def __init__(self, schema: Schema) -> None:
        self.schema = schema
        self.naming = RustNaming()

    @staticmethod
    def rtype(t: IntType) -> str:
        return _RUST_TYPES[t.size, t.signed]

    def as_u32(self, expr: str, t: IntType) -> str:
        """``expr`` (of type ``t``) as the u32 that record state holds."""
        if t.size == 4 and not t.signed:
            return expr
        return f"{expr} as u32" if t.signed else f"u32::from({expr})"

    def field_type(self, f: Field) -> str:
        if isinstance(f.type, TagsType):
            return "Vec<Tag>"
        if f.text:
            return "Latin1"
        elem = "Float" if isinstance(f.type, FloatKind) else self.rtype(f.type)
        if f.count is None:
            return elem
        if f.count.kind == "fixed":
            return f"[{elem}; {f.count.value}]"
        return f"Vec<{elem}>"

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

    def has_data(self, t: Tag) -> bool:
        return bool(t.model_fields)

    # -- counts -----------------------------------------------------------
    def _context(self, f: Field, mode: str) -> tuple[list[str], str]:
        c = f.count
        assert c is not None and c.expr is not None
        lines: list[str] = []
        for name in c.state:
            var = self.schema.state_var(name)
            st = self.naming.state(name)
            if var.missing is None:
                lines.append(f"let c_{st} = u64::from(st.{st});")
                continue
            msg = f"{f.path.split('/')[2]}: {var.name} is unknown here (R18)"
            cat = self.naming.error_variant(var.missing)
            if mode == "decode":
                lines += [
                    f"let c_{st} = match st.{st} {{",
                    "    Some(v) => u64::from(v),",
                    f'    None => return fail(Category::{cat}, r.pos, "{f.path}", "{msg}".into()),',
                    "};",
                ]
            else:
                lines += [
                    f"let c_{st} = match st.{st} {{",
                    "    Some(v) => u64::from(v),",
                    f'    None => return Err(Problem::new("{f.name}", "{msg}".into())),',
                    "};",
                ]
        return lines, render_expr(c.expr, ctx_prefix="c_", field_prefix="f_")

    # -- decoding ---------------------------------------------------------
    def decode(self, f: Field, fields: tuple[Field, ...]) -> list[str]:
        p = f'"{f.path}"'
        v = self.local(f)
        out: list[str] = []
        if f.lines_of is not None:
            out.append(f"let o_{self.naming.field(f.name)} = r.pos;")
        if isinstance(f.type, TagsType):
            out.append(f"let {v} = d_tags(r, s, st, i, {p}, {f.type.count_type.size})?;")
        elif f.count is None:
            if isinstance(f.type, IntType):
                out.append(f"let {v} = r.{self.rtype(f.type)}({p})?;")
            else:
                out.append(f"let {v} = r.float({self.kind(f)}, {p})?;")
        else:
            c = f.count
            if c.kind == "fixed":
                n = str(c.value)
            elif c.kind == "length":
                src = "f_" + self.naming.field(c.field)
                n = f"u64::from({src})" + (f" * {c.factor}" if c.factor != 1 else "")
            else:
                lines, n = self._context(f, "decode")
                out.extend(lines)
            if f.text:
                out.append(f"let {v} = r.text({n}, {p})?;")
            elif isinstance(f.type, IntType):
                t = self.rtype(f.type)
                if c.kind == "fixed":
                    out.append(f"let {v}: [{t}; {c.value}] = {{")
                    out.append(f"    let list = r.{t}s({c.value}, {p})?;")
                    out.append("    r.int_array(list)")
                    out.append("};")
                else:
                    out.append(f"let n_{v} = {n};")
                    out.append(f'r.check_count(n_{v}, {f.type.size}, {p}, "{f.name}")?;')
                    out.append(f"let {v} = r.{t}s(n_{v} as u32, {p})?;")
            else:
                if c.kind == "fixed":
                    out.append(f"let {v} = r.float_array::<{c.value}>({self.kind(f)}, {p})?;")
                else:
                    out.append(f"let n_{v} = {n};")
                    out.append(f'r.check_count(n_{v}, {f.elem_min_size}, {p}, "{f.name}")?;')
                    out.append(f"let {v} = r.floats({self.kind(f)}, n_{v} as u32, {p})?;")
        for g in fields:
            if g.lines_of == f.name:
                gn = self.naming.field(g.name)
                out.append(f'r.check_lines(&{v}, u64::from(f_{gn}), o_{gn}, "{g.path}")?;')
        for sname in f.sets_state:
            st = self.naming.state(sname)
            assert isinstance(f.type, IntType)
            value = self.as_u32(v, f.type)
            if self.schema.state_var(sname).missing is not None:
                out.append(f"st.{st} = Some({value});")
            else:
                out.append(f"st.{st} = {value};")
        return out

    # -- encoding ---------------------------------------------------------
    def encode(self, f: Field, fields: tuple[Field, ...], obj: str) -> list[str]:
        name = self.naming.field(f.name)
        key = f'"{f.name}"'
        out: list[str] = []
        if isinstance(f.type, TagsType):
            return [f"e_tags(out, &{obj}.{name}, s, st, {f.type.count_type.size})?;"]
        if f.length_of is not None:
            assert isinstance(f.type, IntType)
            arr = next(g for g in fields if g.name == f.length_of)
            an = self.naming.field(arr.name)
            count = f"{obj}.{an}.0.len()" if arr.text else f"{obj}.{an}.len()"
            akey = f'"{arr.name}"'
            t = self.rtype(f.type)
            out.append(f"let n_{name} = {count};")
            if f.length_factor != 1:
                out.append(f"if n_{name} % {f.length_factor} != 0 {{")
                out.append(
                    f'    return Err(Problem::new({akey}, "length must be a multiple of {f.length_factor}".into()));'
                )
                out.append("}")
                out.append(f"let n_{name} = n_{name} / {f.length_factor};")
            out.append(f"let v_{name} = {t}::try_from(n_{name})")
            out.append(f'    .map_err(|_| Problem::new({akey}, "too long for its {f.type.name} length".into()))?;')
            for other, k in f.length_shared:
                g = next(x for x in fields if x.name == other)
                gn = self.naming.field(g.name)
                glen = f"{obj}.{gn}.0.len()" if g.text else f"{obj}.{gn}.len()"
                want = f"n_{name}" if k == 1 else f"n_{name} * {k}"
                out.append(f"if {glen} != {want} {{")
                message = f'format!("length must be {{}} to match \\"{arr.name}\\"", {want})'
                out.append(f'    return Err(Problem::new("{other}", {message}));')
                out.append("}")
            out.append(f"out.extend_from_slice(&v_{name}.to_be_bytes());")
            for sname in f.sets_state:
                st = self.naming.state(sname)
                wrapv = self.as_u32(f"v_{name}", f.type)
                if self.schema.state_var(sname).missing is not None:
                    out.append(f"st.{st} = Some({wrapv});")
                else:
                    out.append(f"st.{st} = {wrapv};")
            return out
        if f.lines_of is not None:
            assert isinstance(f.type, IntType)
            tn = self.naming.field(f.lines_of)
            t = self.rtype(f.type)
            out.append(f'let lines = {t}::try_from(line_count(&{obj}.{tn}, "{f.lines_of}")?)')
            out.append(f'    .map_err(|_| Problem::new("{f.lines_of}", "too many lines".into()))?;')
            out.append("out.extend_from_slice(&lines.to_be_bytes());")
            return out
        if f.count is None:
            if isinstance(f.type, IntType):
                out.append(f"out.extend_from_slice(&{obj}.{name}.to_be_bytes());")
            else:
                out.append(f"write_floats(out, {self.kind(f)}, std::slice::from_ref(&{obj}.{name}), {key})?;")
        else:
            have = f"{obj}.{name}.0.len()" if f.text else f"{obj}.{name}.len()"
            expr = ""
            if f.count.kind == "context":
                lines, expr = self._context(f, "encode")
                out.extend(lines)
            elif f.text and f.count.kind == "fixed":
                expr = f"{f.count.value}u64"  # a fixed array's length is its type; a text's is not
            if expr:
                out.append(f"if {have} as u64 != {expr} {{")
                out.append(
                    f'    return Err(Problem::new({key}, format!("holds {{}} elements where its size rule '
                    f'gives {{}} (R18)", {have}, {expr})));'
                )
                out.append("}")
            if f.text:
                out.append(f"out.extend_from_slice(&{obj}.{name}.0);")
            elif isinstance(f.type, IntType):
                out.append(f"for v in &{obj}.{name} {{")
                out.append("    out.extend_from_slice(&v.to_be_bytes());")
                out.append("}")
            else:
                out.append(f"write_floats(out, {self.kind(f)}, &{obj}.{name}, {key})?;")
        for sname in f.sets_state:
            st = self.naming.state(sname)
            assert isinstance(f.type, IntType)
            value = self.as_u32(f"{obj}.{name}", f.type)
            if self.schema.state_var(sname).missing is not None:
                out.append(f"st.{st} = Some({value});")
            else:
                out.append(f"st.{st} = {value};")
        return out

    # -- OB3D-JSON --------------------------------------------------------
    def json_out(self, f: Field, obj: str) -> str:
        name = self.naming.field(f.name)
        a = f"{obj}.{name}"
        if isinstance(f.type, TagsType):
            return f"j_tags(o, &{a});"
        if f.text:
            return f"json_string(o, {a}.as_bytes());"
        if isinstance(f.type, FloatKind):
            return f"json_floats_out(o, &{a});" if f.is_array else f"json_float(o, &{a});"
        return f"json_ints_out(o, &{a});" if f.is_array else f"json_num(o, {a});"

    def json_in(self, f: Field, src: str) -> list[str]:
        """Statements binding local ``f_<name>`` from the JSON object ``src``."""
        v = self.local(f)
        key = f'"{f.name}"'
        get = f"json_field({src}, {key})?"
        if isinstance(f.type, TagsType):
            return [f"let {v} = jin_tags({get}, s)?;"]
        if f.text:
            return [f"let {v} = json_text({get}, {key})?;"]
        fixed = f.count is not None and f.count.kind == "fixed"
        if isinstance(f.type, FloatKind):
            if f.count is None:
                return [f"let {v} = json_float_in({get}, {self.kind(f)}, {key})?;"]
            if fixed:
                assert f.count is not None
                return [
                    f"let {v}: [Float; {f.count.value}] = json_floats({get}, {self.kind(f)}, Some({f.count.value}), "
                    f"{key})?",
                    "    .try_into()",
                    f'    .map_err(|_| Problem::new({key}, "wrong length".into()))?;',
                ]
            return [f"let {v} = json_floats({get}, {self.kind(f)}, None, {key})?;"]
        assert isinstance(f.type, IntType)
        t = self.rtype(f.type)
        lo, hi = f.type.min_value, f.type.max_value
        if f.count is None:
            return [f"let {v} = json_int({get}, {lo}, {hi}, {key})? as {t};"]
        size = f"Some({f.count.value})" if fixed else "None"
        lines = [
            f"let {v}: Vec<{t}> = json_list({get}, {size}, {key})?",
            "    .iter()",
            f"    .map(|x| json_int(x, {lo}, {hi}, {key}).map(|n| n as {t}))",
            "    .collect::<Result<_, _>>()?;",
        ]
        if fixed:
            assert f.count is not None
            lines += [
                f"let {v}: [{t}; {f.count.value}] =",
                f'    {v}.try_into().map_err(|_| Problem::new({key}, "wrong length".into()))?;',
            ]
        return lines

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
