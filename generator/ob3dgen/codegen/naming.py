"""The words of a schema name, the case changes names are made of, and the
one ``Namer`` every target spells its identifiers with.  A target's naming
is data, ``targets/<name>/naming.py``'s ``RULES``: its keywords and, for
each kind of symbol, a case and the form the cased name stands in.
Templates never change case themselves; they ask their target's namer, so a
collision or a keyword is handled in one place.
"""

from __future__ import annotations

import re
import textwrap
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Literal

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


def lower_camel(ident: str) -> str:
    """``form_short`` -> ``formShort``; ``to_rgb`` -> ``toRgb``.

    >>> lower_camel("count_too_large"), lower_camel("short")
    ('countTooLarge', 'short')
    """
    head, *rest = ident.split("_")
    return head + "".join(w[:1].upper() + w[1:] for w in rest)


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


# -- one namer, configured by data per target ----------------------------

# The cases a rule may name: each takes the name (a chunk ID made a word
# first where the rule says so) and gives the cased identifier.
CASES: Mapping[str, Callable[[str], str]] = MappingProxyType(
    {
        "camel": camel,  # OB3D_Name -> Ob3dName
        "snake": snake,  # OB3D_Name -> ob3d_name
        "upper_snake": upper_snake,  # OB3D_Name -> OB3D_NAME
        "lower_camel": lambda name: lower_camel(snake(name)),  # OB3D_Name -> ob3dName
        "upper": str.upper,  # as written, upper case: enum members
        "lower": str.lower,
        "lower_snake": lambda name: snake(name.lower()),
        "chunk_snake": chunk_snake,  # a chunk ID's own letters in snake case where it has them
    }
)

Case = Literal["camel", "snake", "upper_snake", "lower_camel", "upper", "lower", "lower_snake", "chunk_snake"]


@dataclass(frozen=True)
class Rule:
    """How one kind of symbol is spelled.

    ``form`` places the cased name (``{}``) among the target's ``{prefix}``
    (``{PREFIX}`` upper case), an enum's or flag set's ``{kind}`` (``{Kind}``
    title case), a helper's ``{fn}`` and an enum member's ``{owner}`` (the
    enum's words, its prefix word dropped, upper case).  ``once``: a suffix
    the cased name already ends with is not added again (``io-error`` is
    ``IoError``).
    ``chunk``: the name is a chunk ID, made a word first (``chunk_word``).
    ``escape``: a keyword or a reserved name takes the namer's escape suffix.
    ``words``: ``"value"`` spells an enum or flag set by its words once
    each (``value_type_words``), the target's prefix word, if it has one,
    dropped; ``"category"`` an error category's
    words (``bad-size``)."""

    case: Case
    form: str = "{}"
    chunk: bool = False
    escape: bool = False
    words: Literal["name", "value", "category"] = "name"
    once: bool = False


Symbol = Literal[
    "tag_type", "tag_member", "tag_const", "chunk_type", "record_type", "chunk_const", "chunk_member",
    "chunk_variant", "field", "enum_type", "enum_member", "error_type", "func", "state", "float_member",
]  # fmt: skip


@dataclass(frozen=True)
class NamingRules:
    """A target's naming as data: its keywords, the names its generated code
    takes for itself, its library prefix (C's runtime spells ``ob3d_``), and
    a rule for each kind of symbol it names."""

    keywords: frozenset[str]
    rules: Mapping[Symbol, Rule]
    reserved: frozenset[str] = field(default_factory=frozenset)
    prefix: str = ""
    escape_suffix: str = "_"


class Namer:
    """The identifiers of one target, by its ``NamingRules``.

    >>> n = Namer(NamingRules(frozenset({"type"}), {
    ...     "field": Rule("snake", escape=True), "chunk_type": Rule("camel", "{}Chunk", chunk=True),
    ...     "enum_type": Rule("camel", "{prefix}_{}{Kind}", words="value"),
    ...     "error_type": Rule("camel", "{}Error", words="category", once=True)}, prefix="x"))
    >>> n.field("Type"), n.field("ToRGB"), n.chunk_type("8SVX")
    ('type_', 'to_rgb', 'Id8svxChunk')
    >>> n.enum_type("HIER_HierStatus", "flags"), n.error_type("io-error"), n.error_type("bad-size")
    ('x_HierStatusFlags', 'IoError', 'BadSizeError')
    """

    def __init__(self, rules: NamingRules) -> None:
        self.naming = rules

    @property
    def prefix(self) -> str:
        return self.naming.prefix

    def spell(self, symbol: Symbol, name: str, reserved: frozenset[str] = frozenset(), **parts: str) -> str:
        rule = self.naming.rules[symbol]
        if rule.words == "value":
            base = "_".join(self._value_words(name))
        elif rule.words == "category":
            base = name.replace("-", "_")
        else:
            base = chunk_word(name) if rule.chunk else name
        ident = CASES[rule.case](base)
        if rule.escape and (ident in self.naming.keywords or ident in self.naming.reserved or ident in reserved):
            ident += self.naming.escape_suffix
        head, _, tail = rule.form.partition("{}")
        values = {"prefix": self.prefix, "PREFIX": self.prefix.upper(), **parts}
        head, tail = head.format(**values), tail.format(**values)
        return head + ident + ("" if rule.once and ident.endswith(tail) else tail)

    # one method per kind of symbol, so a template's call says what it names
    def tag_type(self, tag: str) -> str:
        return self.spell("tag_type", tag)

    def tag_member(self, tag: str) -> str:
        return self.spell("tag_member", tag)

    def tag_const(self, tag: str) -> str:
        return self.spell("tag_const", tag)

    def chunk_type(self, chunk: str) -> str:
        return self.spell("chunk_type", chunk)

    def record_type(self, chunk: str) -> str:
        return self.spell("record_type", chunk)

    def chunk_const(self, chunk: str) -> str:
        return self.spell("chunk_const", chunk)

    def chunk_member(self, chunk: str) -> str:
        return self.spell("chunk_member", chunk)

    def chunk_variant(self, chunk: str) -> str:
        return self.spell("chunk_variant", chunk)

    def field(self, name: str, reserved: frozenset[str] = frozenset()) -> str:
        """A model field, escaped from the keywords, the target's reserved
        names and the keys its model object has already (``reserved``)."""
        return self.spell("field", name, reserved)

    def enum_type(self, enum: str, kind: str) -> str:
        return self.spell("enum_type", enum, kind=kind, Kind=kind.title())

    def enum_member(self, enum: str, member: str) -> str:
        owner = "_".join(w.upper() for w in self._value_words(enum))
        return self.spell("enum_member", member, owner=owner)

    def _value_words(self, enum: str) -> list[str]:
        """An enum's words once each, the target's prefix word dropped: the prefix stands once."""
        words = value_type_words(enum)
        return words[1:] if self.prefix and len(words) > 1 and words[0].lower() == self.prefix.lower() else words

    def error_type(self, category: str) -> str:
        return self.spell("error_type", category)

    def func(self, fn: str, name: str) -> str:
        """A module-private helper: ``fn`` says what it does (``d`` decodes,
        ``e`` encodes, ...), ``name`` whose it is (a chunk or a tag)."""
        return self.spell("func", name, fn=fn)

    def state(self, name: str) -> str:
        return self.spell("state", name)

    def float_member(self, kind: str) -> str:
        return self.spell("float_member", kind)
