"""The message catalog rendered for C: src/ob3d_messages.h."""

from __future__ import annotations

from ob3dgen.catalog.catalog import messages, phrases, quoted, split
from ob3dgen.schema.model import Schema

_TYPES = {"count": "uint64_t ", "int": "int64_t ", "hex8": "uint32_t ", "text": "const char *"}
_FORMATS = {"count": "%llu", "int": "%lld", "hex8": "%08lx", "text": "%s"}
_CASTS = {"count": "(unsigned long long)", "int": "(long long)", "hex8": "(unsigned long)", "text": ""}


def c_header(schema: Schema, header: str, error_const: dict[str, str]) -> str:
    """src/ob3d_messages.h: per message its format (``OB3D_T_<ID>``, for the
    rare caller that reports it as another category) and an inline function
    that fails with it."""
    out = [
        f"/* {header} */",
        "/* The message catalog (generator/ob3dgen/catalog/messages.yaml): each function fails",
        " * with a decode error's category and message, as every codec writes them. */",
        "#ifndef OB3D_MESSAGES_H",
        "#define OB3D_MESSAGES_H",
        "",
        '#include "ob3d_rt.h"',
    ]
    for m in messages():
        args = "".join(f", {_TYPES[t]}{p}" for p, t in m.params)
        fmt, vals = "", []
        for part in split(m.filled(schema)):
            if isinstance(part, tuple):
                kind = dict(m.params)[part[0]]
                fmt += _FORMATS[kind]
                vals.append(f"{_CASTS[kind]}{part[0]}")
            else:
                literal = part.replace("\\", "\\\\").replace('"', '\\"')
                fmt += literal.replace("%", "%%") if m.params else literal
        call = ", ".join([f'"{fmt}"', *vals]) if vals else f'"%s", "{fmt}"'
        varies = m.category == "varies"
        cat_arg = "ob3d_error_category category, " if varies else ""
        cat_value = "category" if varies else error_const[m.category]
        if m.category == "bad-model":  # a document's problem: at a field, no offset
            head = f"static inline int ob3d_m_{m.ident}(ob3d_error *err, const char *field{args}) {{"
            body = f"    return ob3d_fail_model(err, field, {call});"
        else:
            where = f"{cat_arg}uint64_t offset, const char *path"
            head = f"static inline int ob3d_m_{m.ident}(ob3d_error *err, {where}{args}) {{"
            body = f"    return ob3d_fail(err, {cat_value}, offset, path, {call});"
        out += [
            "",
            f"/* {m.id}: {m.doc or m.text} */" if m.doc else f"/* {m.id} */",
            f'#define OB3D_T_{m.ident.upper()} "{fmt}"',
            head,
            body,
            "}",
        ]
    out += ["", "/* The phrases json-syntax's `what` is one of. */"]
    out += [f"#define OB3D_P_{p.ident.upper()} {quoted(p.text)}" for p in phrases()]
    out += ["", "#endif"]
    return "\n".join(out) + "\n"
