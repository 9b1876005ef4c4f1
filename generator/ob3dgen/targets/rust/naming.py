"""The Rust target's naming, as data for the one Namer (codegen/naming.py)."""

from __future__ import annotations

from ob3dgen.codegen.naming import Namer, NamingRules, Rule

KEYWORDS = frozenset(
    """
as async await break const continue crate dyn else enum extern false fn for if impl in let loop match mod move
mut pub ref return self static struct super trait true type unsafe use where while abstract become box do final
macro override priv typeof unsized virtual yield try
""".split()
)

RULES = NamingRules(
    KEYWORDS,
    {
        "tag_type": Rule("camel"),
        "chunk_type": Rule("camel", "{}Chunk", chunk=True),
        "record_type": Rule("camel", "{}Record", chunk=True),
        "chunk_variant": Rule("camel", chunk=True),
        "field": Rule("snake", escape=True),
        "tag_const": Rule("upper_snake"),
        "enum_type": Rule("camel", "{}{Kind}", words="value"),
        "enum_member": Rule("upper"),
        "error_type": Rule("camel", words="category"),
        "float_member": Rule("lower_snake", escape=True),
        "state": Rule("snake"),
        "func": Rule("chunk_snake", "{fn}_{}"),
    },
)


def rust_namer() -> Namer:
    """Identifiers of the generated Rust crate.

    >>> n = rust_namer()
    >>> n.tag_type("ABCD_NURB_Order"), n.chunk_variant("8SVX"), n.field("type")
    ('AbcdNurbOrder', 'Id8svx', 'type_')
    >>> n.enum_type("ABCD_ViewStatus", "flags"), n.error_type("bad-size")
    ('AbcdViewStatusFlags', 'BadSize')
    """
    return Namer(RULES)
