"""The C target: generated/c, a C99 library with no dependencies, its CLI,
tests, fuzz target and CMake build."""

from __future__ import annotations

from .. import codec_version
from ..expr import render as render_expr
from ..model import Chunk, Field, FloatKind, IntType, Schema, Tag, TagsType, uses_record_state
from ..naming import CNaming, wrap
from ..paths import RUNTIME_DIR
from .common import environment, header_text, quoted

GENERATED = {
    "ob3d_errors.h.j2": "include/ob3d_errors.h",
    "ob3d.h.j2": "include/ob3d.h",
    "ob3d_codec.c.j2": "src/ob3d_codec.c",
    "ob3d_json.c.j2": "src/ob3d_json.c",
    "CMakeLists.txt.j2": "CMakeLists.txt",
}

# Hand-written, target-generic files copied as they are.
COPIED = {
    "ob3d_types.h": "include/ob3d_types.h",
    "ob3d_rt.h": "src/ob3d_rt.h",
    "ob3d_rt.c": "src/ob3d_rt.c",
    "ob3d_c.c": "cli/ob3d_c.c",
    "test_ob3d.c": "tests/test_ob3d.c",
    "fuzz_decode.c": "fuzz/fuzz_decode.c",
    "ob3d.pc.in": "ob3d.pc.in",
    "ob3dConfig.cmake.in": "ob3dConfig.cmake.in",
}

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


class CEmitter:
    name = "c"

    def emit(self, schema: Schema) -> dict[str, str]:
        env = environment("c")
        env.filters["cdoc"] = cdoc
        env.filters["cstr"] = quoted
        code = CCode(schema)
        header = header_text(schema)
        context = {
            "schema": schema,
            "n": code.naming,
            "c": code,
            "header": header,
            "version": codec_version(schema.info.version),
        }
        files = {out: env.get_template(tmpl).render(context) for tmpl, out in GENERATED.items()}
        for src, out in COPIED.items():
            text = (RUNTIME_DIR / "c" / src).read_text(encoding="utf-8")
            if src.endswith((".c", ".h")):
                text = f"/* {header}\n * Copied from generator/ob3dgen/runtime/c/{src}. */\n" + text
            files[out] = text
        return files


def cdoc(text: str, width: int = 90, indent: str = " * ") -> str:
    """Doc text safe inside a C block comment, wrapped."""
    return ("\n" + indent).join(wrap(text.replace("*/", "* /"), width))


class CCode:
    """C spellings of the model, used by the templates as helpers."""

    def __init__(self, schema: Schema) -> None:
        self.schema = schema
        self.naming = CNaming()

    # -- types ------------------------------------------------------------
    @staticmethod
    def ctype(t: IntType) -> str:
        return _C_TYPES[t.size, t.signed]

    def member_decls(self, f: Field) -> list[str]:
        """The struct members that hold a model field."""
        name = self.naming.field(f.name)
        if isinstance(f.type, TagsType):
            return [f"ob3d_tags {name};"]
        if f.text:
            return [f"ob3d_text {name};"]
        elem = "ob3d_float" if isinstance(f.type, FloatKind) else self.ctype(f.type)
        if f.count is None:
            return [f"{elem} {name};"]
        if f.count.kind == "fixed":
            return [f"{elem} {name}[{f.count.value}];"]
        return [f"uint32_t {name}_count;", f"{elem} *{name};"]

    def note(self, f: Field) -> str:
        base = f.type.name
        kind = f"{base}[{f.count.source}]" if f.count is not None else base
        return kind + (f": {f.doc}" if f.doc else "")

    def kind(self, f: Field) -> str:
        assert isinstance(f.type, FloatKind)
        return "s->" + self.naming.float_member(f.type.name)

    # -- counts -----------------------------------------------------------
    def _count(self, f: Field, mode: str, obj: str) -> tuple[list[str], str]:
        """Statements binding an array's element count, and the C expression."""
        c = f.count
        assert c is not None
        if c.kind == "fixed":
            return [], f"{c.value}u"
        if c.kind == "length":
            if mode == "decode":
                src = f"l_{self.naming.field(c.field)}"
                return [], f"(uint64_t){src}" + (f" * {c.factor}u" if c.factor != 1 else "")
            return [], f"{obj}->{self.naming.field(f.name)}_count"
        lines: list[str] = []
        for name in c.state:
            var = self.schema.state_var(name)
            if var.missing is not None:
                st = self.naming.state(name)
                msg = f"{f.path.split('/')[2]}: {var.name} is unknown here (R18)"
                if mode == "decode":
                    lines.append(f"if (!st->has_{st}) {{")
                    lines.append(
                        f"    return ob3d_fail(r->err, {self.naming.error_const(var.missing)}, r->pos, "
                        f'"{f.path}", "{msg}");'
                    )
                else:
                    lines.append(f'if (!st->has_{st}) return ob3d_fail_model(err, "{f.name}", "{msg}");')
                lines.append("}" if mode == "decode" else "")
        assert c.expr is not None
        expr = render_expr(c.expr, ctx_prefix="(uint64_t)st->", field_prefix="l_")
        return [ln for ln in lines if ln], expr

    # -- decoding ---------------------------------------------------------
    def decode(self, f: Field, fields: tuple[Field, ...], obj: str) -> list[str]:
        """Statements reading field ``f`` into ``obj`` (or a local for derived fields)."""
        p = f'"{f.path}"'
        name = self.naming.field(f.name)
        out: list[str] = []
        if f.lines_of is not None:
            out.append(f"o_{name} = r->pos;")
        if isinstance(f.type, TagsType):
            out.append(f"if (d_tags(r, s, st, i, &{obj}->{name}, {p}, {f.type.count_type.size}u) != 0) return -1;")
        elif f.derived:
            assert isinstance(f.type, IntType)
            rd = _READERS[f.type.size, f.type.signed]
            out.append(f"if (ob3d_rd_{rd}(r, &l_{name}, {p}) != 0) return -1;")
        elif f.count is None:
            if isinstance(f.type, IntType):
                rd = _READERS[f.type.size, f.type.signed]
                out.append(f"if (ob3d_rd_{rd}(r, &{obj}->{name}, {p}) != 0) return -1;")
            else:
                out.append(f"if (ob3d_rd_floats(r, {self.kind(f)}, 1, &{obj}->{name}, {p}) != 0) return -1;")
        else:
            lines, n = self._count(f, "decode", obj)
            out.extend(lines)
            fixed = f.count.kind == "fixed"
            if f.text:
                out.append(f"if (ob3d_rd_text(r, (uint32_t)({n}), &{obj}->{name}, {p}) != 0) return -1;")
            elif isinstance(f.type, IntType):
                rd = _READERS[f.type.size, f.type.signed]
                if fixed:
                    out.append("{")
                    out.append(f"    {self.ctype(f.type)} *tmp;")
                    out.append(f"    if (ob3d_rd_{rd}s(r, {n}, &tmp, {p}) != 0) return -1;")
                    out.append(f"    memcpy({obj}->{name}, tmp, sizeof {obj}->{name});")
                    out.append("}")
                else:
                    out.append(f'if (ob3d_rd_check_count(r, {n}, {f.type.size}u, {p}, "{f.name}") != 0) return -1;')
                    out.append(f"{obj}->{name}_count = (uint32_t)({n});")
                    out.append(f"if (ob3d_rd_{rd}s(r, {obj}->{name}_count, &{obj}->{name}, {p}) != 0) return -1;")
            else:
                if fixed:
                    out.append(f"if (ob3d_rd_floats(r, {self.kind(f)}, {n}, {obj}->{name}, {p}) != 0) return -1;")
                else:
                    out.append(f'if (ob3d_rd_check_count(r, {n}, {f.elem_min_size}u, {p}, "{f.name}") != 0) return -1;')
                    out.append(f"{obj}->{name}_count = (uint32_t)({n});")
                    out.append(
                        f"if (ob3d_rd_float_array(r, {self.kind(f)}, {obj}->{name}_count, &{obj}->{name}, "
                        f"{p}) != 0) return -1;"
                    )
        for g in fields:
            if g.lines_of == f.name:
                gn = self.naming.field(g.name)
                out.append(f'if (ob3d_check_lines(r, &{obj}->{name}, l_{gn}, o_{gn}, "{g.path}") != 0) return -1;')
        for sname in f.sets_state:
            st = self.naming.state(sname)
            value = f"l_{name}" if f.derived else f"{obj}->{name}"
            out.append(f"st->{st} = (uint32_t){value};")
            if self.schema.state_var(sname).missing is not None:
                out.append(f"st->has_{st} = 1;")
        return out

    def locals(self, fields: tuple[Field, ...]) -> list[str]:
        """Declarations of the derived fields' locals (lengths, line counts)."""
        out = []
        for f in fields:
            if f.derived:
                assert isinstance(f.type, IntType)
                out.append(f"{self.ctype(f.type)} l_{self.naming.field(f.name)} = 0;")
            if f.lines_of is not None:
                out.append(f"size_t o_{self.naming.field(f.name)} = 0;")
        return out

    # -- encoding ---------------------------------------------------------
    def encode(self, f: Field, fields: tuple[Field, ...], obj: str) -> list[str]:
        """Statements writing field ``f`` of ``obj`` to buffer ``b``."""
        name = self.naming.field(f.name)
        key = f'"{f.name}"'
        out: list[str] = []
        if isinstance(f.type, TagsType):
            return [f"if (e_tags(b, &{obj}->{name}, s, st, {f.type.count_type.size}u, err) != 0) return -1;"]
        if f.length_of is not None:
            assert isinstance(f.type, IntType)
            arr = next(g for g in fields if g.name == f.length_of)
            an = self.naming.field(arr.name)
            count = f"{obj}->{an}.len" if arr.text else f"{obj}->{an}_count"
            akey = f'"{arr.name}"'
            out.append("{")
            out.append(f"    uint64_t n = (uint64_t){count};")
            if f.length_factor != 1:
                out.append(
                    f"    if (n % {f.length_factor}u != 0) return ob3d_fail_model(err, {akey}, "
                    f'"length must be a multiple of {f.length_factor}");'
                )
                out.append(f"    n /= {f.length_factor}u;")
            out.append(
                f"    if (n > {f.type.max_value}u) return ob3d_fail_model(err, {akey}, "
                f'"too long for its {f.type.name} length");'
            )
            for other, k in f.length_shared:
                g = next(x for x in fields if x.name == other)
                gn = self.naming.field(g.name)
                glen = f"{obj}->{gn}.len" if g.text else f"{obj}->{gn}_count"
                want = "n" if k == 1 else f"n * {k}u"
                out.append(f"    if ((uint64_t){glen} != {want}) {{")
                out.append(
                    f'        return ob3d_fail_model(err, "{other}", "length must be %llu to match \\"{arr.name}\\"", '
                    f"(unsigned long long)({want}));"
                )
                out.append("    }")
            out.append(f"    {_WRITERS[f.type.size]}(b, ({_C_TYPES[f.type.size, False]})n);")
            for sname in f.sets_state:
                st = self.naming.state(sname)
                out.append(f"    st->{st} = (uint32_t)n;")
                if self.schema.state_var(sname).missing is not None:
                    out.append(f"    st->has_{st} = 1;")
            out.append("}")
            return out
        if f.lines_of is not None:
            assert isinstance(f.type, IntType)
            tn = self.naming.field(f.lines_of)
            out.append("{")
            out.append(f"    int64_t lines = ob3d_line_count(&{obj}->{tn});")
            out.append(
                f'    if (lines < 0) return ob3d_fail_model(err, "{f.lines_of}", "text must end in a newline (R12)");'
            )
            out.append(
                f'    if (lines > {f.type.max_value}) return ob3d_fail_model(err, "{f.lines_of}", "too many lines");'
            )
            out.append(f"    {_WRITERS[f.type.size]}(b, ({_C_TYPES[f.type.size, False]})lines);")
            out.append("}")
            return out
        if f.count is None:
            if isinstance(f.type, IntType):
                out.append(f"{_WRITERS[f.type.size]}(b, ({_C_TYPES[f.type.size, False]}){obj}->{name});")
            else:
                out.append(f"if (ob3d_wr_floats(b, {self.kind(f)}, &{obj}->{name}, 1, err, {key}) != 0) return -1;")
        else:
            fixed = f.count.kind == "fixed"
            n = f"{f.count.value}u" if fixed else f"{obj}->{name}_count"
            # a text knows its own length; a fixed array's length is its type
            have = f"{obj}->{name}.len" if f.text else f"{obj}->{name}_count"
            expr = ""
            if f.count.kind == "context":
                lines, expr = self._count(f, "encode", obj)
                out.extend(lines)
            elif f.text and fixed:
                expr = f"{f.count.value}u"
            if expr:
                out.append(
                    f"if ((uint64_t){have} != {expr}) return ob3d_fail_model(err, {key}, "
                    f'"holds %lu elements where its size rule gives %lu (R18)", '
                    f"(unsigned long){have}, (unsigned long)({expr}));"
                )
            if f.text:
                out.append(f"ob3d_buf_put(b, {obj}->{name}.bytes, {obj}->{name}.len);")
            elif isinstance(f.type, IntType):
                out.append("{")
                out.append("    uint32_t k;")
                out.append(
                    f"    for (k = 0; k < {n}; k++) "
                    f"{_WRITERS[f.type.size]}(b, ({_C_TYPES[f.type.size, False]}){obj}->{name}[k]);"
                )
                out.append("}")
            else:
                out.append(f"if (ob3d_wr_floats(b, {self.kind(f)}, {obj}->{name}, {n}, err, {key}) != 0) return -1;")
        for sname in f.sets_state:
            st = self.naming.state(sname)
            out.append(f"st->{st} = (uint32_t){obj}->{name};")
            if self.schema.state_var(sname).missing is not None:
                out.append(f"st->has_{st} = 1;")
        return out

    # -- OB3D-JSON out ----------------------------------------------------
    def json_out(self, f: Field, obj: str) -> list[str]:
        """Statements appending the JSON value of a model field to ``b``."""
        name = self.naming.field(f.name)
        if isinstance(f.type, TagsType):
            return [f"j_tags(b, &{obj}->{name});"]
        if f.text:
            return [f"ob3d_json_string(b, {obj}->{name}.bytes, {obj}->{name}.len);"]
        scalar = (
            "ob3d_json_float(b, &{v});"
            if isinstance(f.type, FloatKind)
            else ("ob3d_json_int(b, (int64_t){v});" if f.type.signed else "ob3d_json_uint(b, (uint64_t){v});")
        )
        if f.count is None:
            return [scalar.format(v=f"{obj}->{name}")]
        n = f"{f.count.value}u" if f.count.kind == "fixed" else f"{obj}->{name}_count"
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

    # -- OB3D-JSON in -----------------------------------------------------
    def json_in(self, f: Field, obj: str, src: str) -> list[str]:
        """Statements parsing a model field from the JSON object ``src``."""
        name = self.naming.field(f.name)
        key = f'"{f.name}"'
        get = f"ob3d_json_get({src}, {key})"
        if isinstance(f.type, TagsType):
            return [f"if (jin_tags({get}, s, a, &{obj}->{name}, err) != 0) return -1;"]
        if f.text:
            return [f"if (ob3d_json_to_text({get}, &{obj}->{name}, err, {key}) != 0) return -1;"]
        if isinstance(f.type, FloatKind):
            if f.count is None:
                return [f"if (ob3d_json_to_float({get}, {self.kind(f)}, &{obj}->{name}, err, {key}) != 0) return -1;"]
            if f.count.kind != "fixed":
                return [
                    f"if (ob3d_json_to_floats({get}, {self.kind(f)}, a, &{obj}->{name}_count, &{obj}->{name}, "
                    f"err, {key}) != 0) return -1;"
                ]
            n = f.count.value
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
        assert isinstance(f.type, IntType)
        t = self.ctype(f.type)
        lo, hi = f.type.min_value, f.type.max_value
        bounds = f"INT64_C({lo}), INT64_C({hi})"
        if f.count is None:
            return [
                "{",
                "    int64_t iv;",
                f"    if (ob3d_json_to_int({get}, {bounds}, &iv, err, {key}) != 0) return -1;",
                f"    {obj}->{name} = ({t})iv;",
                "}",
            ]
        fixed = f.count.kind == "fixed"
        lines = [
            "{",
            f"    const ob3d_json *arr = {get};",
            "    uint32_t k;",
            "    int64_t iv;",
            f"    if (ob3d_json_to_list(arr, {f.count.value if fixed else 0}u, err, {key}) != 0) return -1;",
        ]
        if not fixed:
            lines += [
                f"    {obj}->{name}_count = arr->n;",
                f"    {obj}->{name} = ({t} *)ob3d_arena_array(a, arr->n ? arr->n : 1u, sizeof({t}));",
                f'    if ({obj}->{name} == NULL) return ob3d_fail_model(err, {key}, "out of memory");',
            ]
        lines += [
            "    for (k = 0; k < arr->n; k++) {",
            f"        if (ob3d_json_to_int(&arr->v.items[k], {bounds}, &iv, err, {key}) != 0) return -1;",
            f"        {obj}->{name}[k] = ({t})iv;",
            "    }",
            "}",
        ]
        return lines

    # -- tables -----------------------------------------------------------

    def has_data(self, t: Tag) -> bool:
        return bool(t.model_fields)

    needs_state = staticmethod(uses_record_state)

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

    def counted(self) -> list[Chunk]:
        return [c for c in self.schema.chunks if c.layout == "counted"]
