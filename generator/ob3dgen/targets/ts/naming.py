"""The TypeScript target's naming policy."""

from __future__ import annotations

from ob3dgen.codegen.naming import camel, chunk_word, snake, value_type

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


def lower_camel(ident: str) -> str:
    """``form_short`` -> ``formShort``; ``to_rgb`` -> ``toRgb``.

    >>> lower_camel("count_too_large"), lower_camel("short")
    ('countTooLarge', 'short')
    """
    head, *rest = ident.split("_")
    return head + "".join(w[:1].upper() + w[1:] for w in rest)


class TsNaming:
    """Identifiers of the generated TypeScript package."""

    def tag_type(self, tag: str) -> str:
        """An interface per tag.

        >>> TsNaming().tag_type("PRIM_NURBWeights")
        'PrimNurbWeights'
        """
        return camel(tag)

    def chunk_type(self, chunk: str) -> str:
        return camel(chunk_word(chunk)) + "Chunk"

    def record_type(self, chunk: str) -> str:
        return camel(chunk_word(chunk)) + "Record"

    def field(self, name: str, reserved: frozenset[str] = frozenset()) -> str:
        """A property of a model object, keyword- and key-escaped.

        >>> TsNaming().field("FocalLength"), TsNaming().field("ToRGB"), TsNaming().field("tag", TAG_KEYS)
        ('focalLength', 'toRgb', 'tag_')
        """
        ident = lower_camel(snake(name))
        return ident + "_" if ident in KEYWORDS or ident in reserved else ident

    def enum_type(self, name: str, kind: str) -> str:
        return value_type(name, kind)

    def enum_member(self, name: str) -> str:
        return name.upper()

    def func(self, prefix: str, name: str) -> str:
        """A module-private function: ``d`` decodes, ``e`` encodes, ``j`` writes
        JSON, ``jin`` reads it; ``r`` marks a record's.

        >>> TsNaming().func("dr", "VERT"), TsNaming().func("e", "OB3D_Name")
        ('drVert', 'eOb3dName')
        """
        return prefix + camel(chunk_word(name))

    def state(self, name: str) -> str:
        return lower_camel(snake(name))

    def float_attr(self, kind: str) -> str:
        return lower_camel(snake(kind))
