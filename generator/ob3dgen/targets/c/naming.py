"""The C target's naming policy."""

from __future__ import annotations

from ob3dgen.codegen.naming import chunk_snake, chunk_word, snake, upper_snake, value_type_words

# C and C++ keywords (C99 plus C++ so the headers compile as C++ too).
KEYWORDS = frozenset(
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
        return f"{prefix}_{chunk_snake(name)}"

    @staticmethod
    def escape(ident: str) -> str:
        return ident + "_" if ident in KEYWORDS else ident
