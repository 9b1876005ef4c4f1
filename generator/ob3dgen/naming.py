"""Naming policies: how schema names become identifiers in each language.

Templates never change case themselves; they ask the policy of their
target, so a name collision or a keyword is handled in one place.
"""

from __future__ import annotations

import keyword
import re
import textwrap

_WORD = re.compile(r"[A-Z]+(?=[A-Z][a-z])|[A-Z]?[a-z]+|[A-Z]+|[0-9]+")


def words(name: str) -> list[str]:
    """Split a schema name into words.

    >>> words("PRIM_NURBWeights")
    ['PRIM', 'NURB', 'Weights']
    >>> words("HIER_YPRAngles")
    ['HIER', 'YPR', 'Angles']
    >>> words("OB3D_Name")
    ['OB3D', 'Name']
    >>> words("ToRGB")
    ['To', 'RGB']
    """
    out: list[str] = []
    for part in name.split("_"):
        if not part:
            continue
        # A run like OB3D stays whole: letters and digits glued together.
        if re.fullmatch(r"[A-Z0-9]+", part):
            out.append(part)
            continue
        out.extend(_WORD.findall(part))
    return out


def camel(name: str) -> str:
    """``VERT_Position`` -> ``VertPosition``; ``SPLN_NURB_Order`` -> ``SplnNurbOrder``.

    >>> camel("PRIM_NURBWeights")
    'PrimNurbWeights'
    >>> camel("ATTR_ColourSize")
    'AttrColourSize'
    """
    return "".join(w[:1].upper() + w[1:].lower() for w in words(name))


def snake(name: str) -> str:
    """``ToRGB`` -> ``to_rgb``; ``FocalLength`` -> ``focal_length``.

    >>> snake("NumColours")
    'num_colours'
    >>> snake("OBSV_FieldofView")
    'obsv_fieldof_view'
    """
    return "_".join(w.lower() for w in words(name))


def upper_snake(name: str) -> str:
    """``VERT_Position`` -> ``VERT_POSITION``.

    >>> upper_snake("PRIM_NURBWeights")
    'PRIM_NURB_WEIGHTS'
    """
    return "_".join(w.upper() for w in words(name))


def wrap(text: str, width: int, prefix: str = "") -> list[str]:
    """Doc text as lines of at most ``width`` characters after ``prefix``."""
    flat = " ".join(text.split())
    return [prefix + line for line in textwrap.wrap(flat, width - len(prefix))] or [prefix.rstrip()]


class PythonNaming:
    """Identifiers of the generated Python package."""

    def tag_class(self, tag: str) -> str:
        return camel(tag)

    def chunk_class(self, chunk: str) -> str:
        return camel(chunk) + "Chunk"

    def record_class(self, chunk: str) -> str:
        return camel(chunk) + "Record"

    def field(self, name: str) -> str:
        """A field identifier, keyword-escaped.

        >>> PythonNaming().field("type")
        'type'
        >>> PythonNaming().field("from")
        'from_'
        """
        ident = snake(name)
        return ident + "_" if keyword.iskeyword(ident) else ident

    def enum_class(self, name: str) -> str:
        return camel(name)

    def enum_member(self, name: str) -> str:
        return name.upper()

    def error_class(self, category: str) -> str:
        """>>> PythonNaming().error_class("bad-size")
        'BadSizeError'
        """
        return camel(category.replace("-", "_")) + "Error"

    def func(self, prefix: str, name: str) -> str:
        return f"_{prefix}_{snake(name)}"

    def state(self, name: str) -> str:
        return snake(name)

    def float_attr(self, kind: str) -> str:
        return snake(kind)
