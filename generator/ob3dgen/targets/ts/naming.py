"""The TypeScript target's naming, as data for the one Namer (codegen/naming.py)."""

from __future__ import annotations

from ob3dgen.codegen.naming import Namer, NamingRules, Rule

# ECMAScript's reserved words, strict mode's, and TypeScript's own type keywords
# that cannot name a value.
KEYWORDS = frozenset(
    """break case catch class const continue debugger default delete do else enum export extends false finally
    for function if import in instanceof new null return super switch this throw true try typeof var void while
    with implements interface let package private protected public static yield await arguments eval any boolean
    number string symbol never unknown bigint object undefined""".split()
)
# Properties every model object of a kind has already: a field may not take them.
TAG_KEYS = frozenset({"tag"})
CHUNK_KEYS = frozenset({"id", "records", "raw"})

RULES = NamingRules(
    KEYWORDS,
    {
        "tag_type": Rule("camel"),  # an interface per tag
        "chunk_type": Rule("camel", "{}Chunk", chunk=True),
        "record_type": Rule("camel", "{}Record", chunk=True),
        "field": Rule("lower_camel", escape=True),
        "enum_type": Rule("camel", "{}{Kind}", words="value"),
        "enum_member": Rule("upper"),
        # module-private: d decodes, e encodes, j writes JSON, jin reads it; r marks a record's
        "func": Rule("camel", "{fn}{}", chunk=True),
        "state": Rule("lower_camel"),
        "float_member": Rule("lower_camel"),
    },
)


def ts_namer() -> Namer:
    """Identifiers of the generated TypeScript package.

    >>> n = ts_namer()
    >>> n.tag_type("ABCD_NURBWeights"), n.field("FocalLength"), n.field("ToRGB"), n.field("tag", TAG_KEYS)
    ('AbcdNurbWeights', 'focalLength', 'toRgb', 'tag_')
    >>> n.func("dr", "ABCD"), n.func("e", "ABCD_Name")
    ('drAbcd', 'eAbcdName')
    """
    return Namer(RULES)
