"""The words of a schema name, and the case changes every naming policy is
made of.  Each target's policy, with its keywords, is
``targets/<name>/naming.py``: templates never change case themselves; they
ask the policy of their target, so a collision or a keyword is handled in
one place.
"""

from __future__ import annotations

import re
import textwrap
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from contextvars import ContextVar
from types import MappingProxyType

_WORD = re.compile(r"[A-Z]+(?=[A-Z][a-z])|[A-Z]?[a-z]+|[A-Z]+|[0-9]+")


# The schema's own word splits (its `naming: words:` section), for the name
# parts whose capitals do not say where a word ends: FieldofView.
_SPLITS: ContextVar[Mapping[str, tuple[str, ...]]] = ContextVar("splits", default=MappingProxyType({}))


@contextmanager
def splitting(splits: Mapping[str, tuple[str, ...]]) -> Iterator[None]:
    """Within the block, ``words`` splits these name parts as given.

    >>> with splitting({"FieldofView": ("Field", "of", "View")}):
    ...     snake("OBSV_FieldofView"), camel("OBSV_FieldofView")
    ('obsv_field_of_view', 'ObsvFieldOfView')
    >>> snake("OBSV_FieldofView")
    'obsv_fieldof_view'
    """
    token = _SPLITS.set(splits)
    try:
        yield
    finally:
        _SPLITS.reset(token)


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
    splits = _SPLITS.get()
    for part in name.split("_"):
        if not part:
            continue
        if part in splits:
            out.extend(splits[part])
            continue
        # A run like OB3D stays whole: letters and digits glued together.
        if re.fullmatch(r"[A-Z0-9]+", part):
            out.append(part)
            continue
        out.extend(_WORD.findall(part))
    return out


def camel(name: str) -> str:
    """``ABCD_Position`` -> ``AbcdPosition``; ``ABCD_NURB_Order`` -> ``AbcdNurbOrder``.

    >>> camel("PRIM_NURBWeights")
    'PrimNurbWeights'
    >>> camel("ABCD_ColourSize")
    'AbcdColourSize'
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
    """``ABCD_Position`` -> ``ABCD_POSITION``.

    >>> upper_snake("PRIM_NURBWeights")
    'PRIM_NURB_WEIGHTS'
    """
    return "_".join(w.upper() for w in words(name))


def value_type_words(name: str) -> list[str]:
    """The words of an enum or flag set's name, once each: schema names
    repeat a word where the tag's prefix meets its own name.

    >>> value_type_words("HIER_HierStatus")
    ['HIER', 'Status']
    >>> value_type_words("OB3D_Interpolation")
    ['OB3D', 'Interpolation']
    """
    out: list[str] = []
    for w in words(name):
        if not out or out[-1].lower() != w.lower():
            out.append(w)
    return out


def value_type(name: str, kind: str) -> str:
    """The type name of an enum (``...Enum``) or flag set (``...Flags``): the
    suffix keeps it apart from the tag it is named after (HIER_Type the tag
    holds a HIER_Type value).

    >>> value_type("HIER_Type", "enum")
    'HierTypeEnum'
    >>> value_type("HIER_HierStatus", "flags")
    'HierStatusFlags'
    """
    return "".join(w[:1].upper() + w[1:].lower() for w in value_type_words(name)) + kind.title()


def chunk_word(chunk: str) -> str:
    """A chunk ID as a name the word functions can take: IFF IDs may hold
    spaces and punctuation and may start with a digit, identifiers may not.

    >>> chunk_word("VERT")
    'VERT'
    >>> chunk_word("CAT ")
    'CAT'
    >>> chunk_word("A-B ")
    'A_B'
    >>> chunk_word("8SVX")
    'ID_8SVX'
    >>> chunk_word("!!!!")
    'ID_21212121'
    """
    word = re.sub(r"[^A-Za-z0-9]+", "_", chunk).strip("_")
    if not word:
        return "ID_" + chunk.encode("latin-1").hex().upper()
    return "ID_" + word if word[0].isdigit() else word


def chunk_snake(chunk: str) -> str:
    """A chunk ID in snake case as a part of a name, kept as close to the ID as it can be:
    its own letters where it has them, else chunk_word's spelling.

    >>> chunk_snake("ABCD"), chunk_snake("8SVX"), chunk_snake("#!;=")
    ('abcd', '8svx', 'id_23213b3d')
    """
    word = snake(chunk)
    if not word.replace("_", "").isalnum() or not word.isascii():
        word = snake(chunk_word(chunk))
    return word


def wrap(text: str, width: int, prefix: str = "") -> list[str]:
    """Doc text as lines of at most ``width`` characters after ``prefix``."""
    flat = " ".join(text.split())
    return [prefix + line for line in textwrap.wrap(flat, width - len(prefix))] or [prefix.rstrip()]
