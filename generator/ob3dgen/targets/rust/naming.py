"""The Rust target's naming policy."""

from __future__ import annotations

from ob3dgen.codegen.naming import camel, chunk_snake, chunk_word, snake, upper_snake, value_type

KEYWORDS = frozenset(
    """
as async await break const continue crate dyn else enum extern false fn for if impl in let loop match mod move
mut pub ref return self static struct super trait true type unsafe use where while abstract become box do final
macro override priv typeof unsized virtual yield try
""".split()
)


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
        return ident + "_" if ident in KEYWORDS else ident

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
        return f"{prefix}_{chunk_snake(name)}"
