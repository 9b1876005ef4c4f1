"""The Python target's naming, as data for the one Namer (codegen/naming.py)."""

from __future__ import annotations

import keyword

from ob3dgen.codegen.naming import Namer, NamingRules, Rule

KEYWORDS = frozenset(keyword.kwlist)

RULES = NamingRules(
    KEYWORDS,
    {
        "tag_type": Rule("camel"),
        "chunk_type": Rule("camel", "{}Chunk", chunk=True),
        "record_type": Rule("camel", "{}Record", chunk=True),
        "field": Rule("snake", escape=True),
        "enum_type": Rule("camel", "{}{Kind}", words="value"),
        "enum_member": Rule("upper"),
        "error_type": Rule("camel", "{}Error", words="category", once=True),
        "func": Rule("chunk_snake", "_{fn}_{}"),
        "state": Rule("snake"),
        "float_member": Rule("snake"),
    },
    # the name every generated method's first parameter has
    reserved=frozenset({"self"}),
)


def python_namer() -> Namer:
    """Identifiers of the generated Python package.

    >>> n = python_namer()
    >>> n.field("type"), n.field("from"), n.field("self"), n.error_type("bad-size"), n.error_type("io-error")
    ('type', 'from_', 'self_', 'BadSizeError', 'IoError')
    >>> n.enum_type("ABCD_Type", "enum"), n.enum_type("ABCD_AbcdStatus", "flags")
    ('AbcdTypeEnum', 'AbcdStatusFlags')
    """
    return Namer(RULES)
