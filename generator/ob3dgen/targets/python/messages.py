"""The message catalog rendered for Python: ob3d/_messages.py."""

from __future__ import annotations

import textwrap

from ob3dgen.catalog.catalog import braced, messages, phrases, quoted
from ob3dgen.schema.model import Schema

_TYPES = {"count": "int", "int": "int", "hex8": "int", "text": "str"}


def python_module(schema: Schema, header: str) -> str:
    """ob3d/_messages.py: one function per message, giving (category, text)."""
    lines = [
        f"# {header}",
        '"""The message catalog (generator/ob3dgen/catalog/messages.yaml): each function gives',
        "a decode error's category and message, as every codec writes them.\"\"\"",
        "",
        "from __future__ import annotations",
    ]
    for m in messages():
        args = ", ".join(f"{p}: {_TYPES[t]}" for p, t in m.params)
        varies = m.category == "varies"
        if varies:
            args = "category: str, " + args
        body = braced(m, schema)
        literal = f'f"{body}"' if m.params else f'"{body}"'
        lines += ["", "", f"def {m.ident}({args}) -> tuple[str, str]:"]
        if m.doc:
            doc = textwrap.wrap(m.doc, 112)
            lines += [f'    """{doc[0]}'] + [f"    {d}" for d in doc[1:]]
            lines[-1] += '"""'
        category = "category" if varies else f'"{m.category}"'
        line = f"    return {category}, {literal}"
        if len(line) > 120:
            line = f"    return (\n        {category},\n        {literal},\n    )"
        lines.append(line)
    lines += ["", ""]
    lines += [f"P_{p.ident.upper()} = {quoted(p.text)}" for p in phrases()]
    return "\n".join(lines) + "\n"
