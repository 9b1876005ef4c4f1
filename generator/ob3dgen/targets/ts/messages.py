"""The message catalog rendered for TypeScript: src/messages.ts."""

from __future__ import annotations

from ob3dgen.catalog.catalog import messages, phrases, quoted, split
from ob3dgen.codegen.naming import lower_camel
from ob3dgen.schema.model import Schema

_TYPES = {"count": "number", "int": "number", "hex8": "number", "text": "string"}


def template_literal(text: str) -> str:
    """Literal words inside a JavaScript template string.

    >>> template_literal("a `b` ${c} \\\\u")
    'a \\\\`b\\\\` \\\\${c} \\\\\\\\u'
    """
    return text.replace("\\", "\\\\").replace("`", "\\`").replace("${", "\\${")


def ts_module(schema: Schema, header: str) -> str:
    """src/messages.ts: one function per message, giving [category, words]."""
    out = [
        f"// {header}",
        "// The message catalog (generator/ob3dgen/catalog/messages.yaml): each function gives",
        "// a decode error's category and words, as every codec writes them.",
        "",
        "/** A message of the catalog: its error category and its words. */",
        "export type Message = readonly [category: string, text: string];",
        "",
        "function hex8(value: number): string {",
        '  return (value >>> 0).toString(16).padStart(8, "0");',
        "}",
    ]
    for m in messages():
        types = dict(m.params)
        args = [f"{p}: {_TYPES[t]}" for p, t in m.params]
        if m.category == "varies":
            args.insert(0, "category: string")
        body = ""
        for part in split(m.filled(schema)):
            if isinstance(part, tuple):
                name = part[0]
                body += "${hex8(" + name + ")}" if types[name] == "hex8" else "${" + name + "}"
            else:
                body += template_literal(part)
        category = "category" if m.category == "varies" else quoted(m.category)
        out += [""]
        if m.doc:
            out += [f"/** {m.id}: {m.doc} */"]
        else:
            out += [f"/** {m.id} */"]
        out += [
            f"export function {lower_camel(m.ident)}({', '.join(args)}): Message {{",
            f"  return [{category}, `{body}`];",
            "}",
        ]
    out += ["", "// The phrases json-syntax's `what` is one of."]
    out += [f"export const P_{p.ident.upper()} = {quoted(p.text)};" for p in phrases()]
    return "\n".join(out) + "\n"
