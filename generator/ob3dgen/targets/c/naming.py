"""The C target's naming, as data for the one Namer (codegen/naming.py)."""

from __future__ import annotations

from ob3dgen.codegen.naming import Namer, NamingRules, Rule

# C and C++ keywords (C99 plus C++ so the headers compile as C++ too).
KEYWORDS = frozenset(
    """
auto break case char const continue default do double else enum extern float for goto if inline int long
register restrict return short signed sizeof static struct switch typedef union unsigned void volatile while
_Bool _Complex _Imaginary bool class delete new this template typename namespace operator private protected
public virtual friend try catch throw using explicit mutable export true false
""".split()
)

RULES = NamingRules(
    KEYWORDS,
    {
        "tag_type": Rule("snake", "{prefix}_{}"),
        "tag_member": Rule("snake"),
        "tag_const": Rule("upper_snake", "{PREFIX}_TAG_{}"),
        "chunk_type": Rule("snake", "{prefix}_{}_chunk", chunk=True),
        "record_type": Rule("snake", "{prefix}_{}_record", chunk=True),
        "chunk_const": Rule("upper_snake", "{PREFIX}_CHUNK_{}", chunk=True),
        "chunk_member": Rule("snake", chunk=True, escape=True),
        "field": Rule("snake", escape=True),
        "enum_type": Rule("lower", "{prefix}_{}_{kind}", words="value"),
        "enum_member": Rule("upper", "{PREFIX}_{owner}_{}"),
        "error_type": Rule("upper", "{PREFIX}_ERR_{}", words="category"),
        "float_member": Rule("lower", escape=True),
        "state": Rule("snake"),
        "func": Rule("chunk_snake", "{fn}_{}"),
    },
    # every public name of the library, whose runtime files (runtime/) spell it
    prefix="ob3d",
)


def c_namer() -> Namer:
    """Identifiers of the generated C library: everything prefixed ``ob3d_``.

    >>> n = c_namer()
    >>> n.tag_type("ABCD_NURBWeights"), n.tag_const("ABCD_Position"), n.chunk_const("A-B ")
    ('ob3d_abcd_nurb_weights', 'OB3D_TAG_ABCD_POSITION', 'OB3D_CHUNK_A_B')
    >>> n.field("ToRGB"), n.field("default")
    ('to_rgb', 'default_')
    >>> n.enum_member("ABCD_Kind", "K_EMPTY"), n.enum_member("OB3D_Mode", "LINEAR")
    ('OB3D_ABCD_KIND_K_EMPTY', 'OB3D_MODE_LINEAR')
    >>> n.enum_member("ABCD_AbcdStatus", "SHOWN"), n.enum_type("ABCD_Type", "enum")
    ('OB3D_ABCD_STATUS_SHOWN', 'ob3d_abcd_type_enum')
    >>> n.enum_type("OB3D_Mode", "flags"), n.error_type("bad-size")
    ('ob3d_mode_flags', 'OB3D_ERR_BAD_SIZE')
    """
    return Namer(RULES)
