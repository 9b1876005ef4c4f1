"""The Python target's naming policy."""

from __future__ import annotations

import keyword

from ob3dgen.codegen.naming import camel, chunk_snake, chunk_word, snake, value_type

KEYWORDS = frozenset(keyword.kwlist)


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
        return ident + "_" if ident in KEYWORDS or ident == "self" else ident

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
        return f"_{prefix}_{chunk_snake(name)}"

    def state(self, name: str) -> str:
        return snake(name)

    def float_attr(self, kind: str) -> str:
        return snake(kind)
