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


def wrap(text: str, width: int, prefix: str = "") -> list[str]:
    """Doc text as lines of at most ``width`` characters after ``prefix``."""
    flat = " ".join(text.split())
    return [prefix + line for line in textwrap.wrap(flat, width - len(prefix))] or [prefix.rstrip()]


class PythonNaming:
    """Identifiers of the generated Python package."""

    def tag_class(self, tag: str) -> str:
        return camel(tag)

    def chunk_class(self, chunk: str) -> str:
        return camel(chunk_word(chunk)) + "Chunk"

    def record_class(self, chunk: str) -> str:
        return camel(chunk_word(chunk)) + "Record"

    def field(self, name: str) -> str:
        """A field identifier, keyword-escaped.

        >>> PythonNaming().field("type")
        'type'
        >>> PythonNaming().field("from")
        'from_'
        >>> PythonNaming().field("self")
        'self_'
        """
        ident = snake(name)
        # a keyword, or the name every generated method's first parameter has
        return ident + "_" if keyword.iskeyword(ident) or ident == "self" else ident

    def enum_class(self, name: str, kind: str) -> str:
        return value_type(name, kind)

    def enum_member(self, name: str) -> str:
        return name.upper()

    def error_class(self, category: str) -> str:
        """Example.

        >>> PythonNaming().error_class("bad-size")
        'BadSizeError'
        >>> PythonNaming().error_class("io-error")
        'IoError'
        """
        name = camel(category.replace("-", "_"))
        return name if name.endswith("Error") else name + "Error"

    def func(self, prefix: str, name: str) -> str:
        return f"_{prefix}_{snake(name)}"

    def state(self, name: str) -> str:
        return snake(name)

    def float_attr(self, kind: str) -> str:
        return snake(kind)


# C and C++ keywords (C99 plus C++ so the headers compile as C++ too).
_C_KEYWORDS = frozenset(
    """
auto break case char const continue default do double else enum extern float for goto if inline int long
register restrict return short signed sizeof static struct switch typedef union unsigned void volatile while
_Bool _Complex _Imaginary bool class delete new this template typename namespace operator private protected
public virtual friend try catch throw using explicit mutable export true false
""".split()
)


class CNaming:
    """Identifiers of the generated C library: everything prefixed ``ob3d_``."""

    prefix = "ob3d"

    def tag_struct(self, tag: str) -> str:
        """Example.

        >>> CNaming().tag_struct("PRIM_NURBWeights")
        'ob3d_prim_nurb_weights'
        """
        return f"{self.prefix}_{snake(tag)}"

    def tag_member(self, tag: str) -> str:
        return snake(tag)

    def tag_const(self, tag: str) -> str:
        """Example.

        >>> CNaming().tag_const("ABCD_Position")
        'OB3D_TAG_ABCD_POSITION'
        """
        return f"{self.prefix.upper()}_TAG_{upper_snake(tag)}"

    def chunk_struct(self, chunk: str) -> str:
        return f"{self.prefix}_{snake(chunk_word(chunk))}_chunk"

    def record_struct(self, chunk: str) -> str:
        return f"{self.prefix}_{snake(chunk_word(chunk))}_record"

    def chunk_const(self, chunk: str) -> str:
        """Example.

        >>> CNaming().chunk_const("A-B ")
        'OB3D_CHUNK_A_B'
        """
        return f"{self.prefix.upper()}_CHUNK_{upper_snake(chunk_word(chunk))}"

    def chunk_member(self, chunk: str) -> str:
        return self.escape(snake(chunk_word(chunk)))

    def field(self, name: str) -> str:
        """Example.

        >>> CNaming().field("ToRGB")
        'to_rgb'
        >>> CNaming().field("default")
        'default_'
        """
        return self.escape(snake(name))

    def enum_const(self, enum: str, member: str) -> str:
        """Example.

        >>> CNaming().enum_const("ABCD_Kind", "K_EMPTY")
        'OB3D_ABCD_KIND_K_EMPTY'
        >>> CNaming().enum_const("OB3D_Interpolation", "LINEAR")
        'OB3D_INTERPOLATION_LINEAR'
        >>> CNaming().enum_const("HIER_HierStatus", "HEEDGES")
        'OB3D_HIER_STATUS_HEEDGES'
        """
        parts = [w.upper() for w in value_type_words(enum)]
        if parts[0] == self.prefix.upper() and len(parts) > 1:
            parts = parts[1:]  # the library prefix stands once
        return f"{self.prefix.upper()}_{'_'.join(parts)}_{member.upper()}"

    def enum_type(self, enum: str, kind: str) -> str:
        """Example.

        >>> CNaming().enum_type("HIER_Type", "enum")
        'ob3d_hier_type_enum'
        >>> CNaming().enum_type("OB3D_Interpolation", "flags")
        'ob3d_interpolation_flags'
        """
        parts = [w.lower() for w in value_type_words(enum)]
        if parts[0] == self.prefix and len(parts) > 1:
            parts = parts[1:]
        return f"{self.prefix}_{'_'.join(parts)}_{kind}"

    def error_const(self, category: str) -> str:
        return f"{self.prefix.upper()}_ERR_{category.upper().replace('-', '_')}"

    def float_member(self, kind: str) -> str:
        return self.escape(kind.lower())

    def state(self, name: str) -> str:
        return snake(name)

    def func(self, prefix: str, name: str) -> str:
        return f"{prefix}_{snake(name)}"

    @staticmethod
    def escape(ident: str) -> str:
        return ident + "_" if ident in _C_KEYWORDS else ident


_RUST_KEYWORDS = frozenset(
    """
as async await break const continue crate dyn else enum extern false fn for if impl in let loop match mod move
mut pub ref return self static struct super trait true type unsafe use where while abstract become box do final
macro override priv typeof unsized virtual yield try
""".split()
)


# Every target language's keywords: a name the generator makes up for all of
# them at once (a catalog message's parameters) must avoid each.
ALL_KEYWORDS = frozenset(keyword.kwlist) | _C_KEYWORDS | _RUST_KEYWORDS


class RustNaming:
    """Identifiers of the generated Rust crate."""

    def tag_type(self, tag: str) -> str:
        """Example.

        >>> RustNaming().tag_type("SPLN_NURB_Order")
        'SplnNurbOrder'
        """
        return camel(tag)

    def chunk_type(self, chunk: str) -> str:
        return camel(chunk_word(chunk)) + "Chunk"

    def record_type(self, chunk: str) -> str:
        return camel(chunk_word(chunk)) + "Record"

    def chunk_variant(self, chunk: str) -> str:
        """Example.

        >>> RustNaming().chunk_variant("8SVX")
        'Id8svx'
        """
        return camel(chunk_word(chunk))

    def field(self, name: str) -> str:
        """Example.

        >>> RustNaming().field("type")
        'type_'
        """
        ident = snake(name)
        return ident + "_" if ident in _RUST_KEYWORDS else ident

    def tag_const(self, tag: str) -> str:
        return upper_snake(tag)

    def enum_type(self, enum: str, kind: str) -> str:
        """Example.

        >>> RustNaming().enum_type("DISP_ViewStatus", "flags")
        'DispViewStatusFlags'
        """
        return value_type(enum, kind)

    def enum_const(self, member: str) -> str:
        return member.upper()

    def error_variant(self, category: str) -> str:
        return camel(category.replace("-", "_"))

    def float_member(self, kind: str) -> str:
        return self.field(kind.lower())

    def state(self, name: str) -> str:
        return snake(name)

    def func(self, prefix: str, name: str) -> str:
        return f"{prefix}_{snake(name)}"
