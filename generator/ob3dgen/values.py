"""The values of a decoded model object (a tag, record or single chunk of the
Python codec), by schema field.

The generated classes hold a field per schema field that is not derived, in
schema order, so the tools that read a document through the schema (show,
validate, the converters, the place finder) pair them by position rather
than by spelling the Python attribute names again.
"""

from __future__ import annotations

import dataclasses
from typing import Any

from .model import Field


def pairs(obj: Any, fields: tuple[Field, ...]) -> list[tuple[Field, Any]]:
    """(schema field, value) of a model object, in schema order."""
    named = [f for f in fields if not f.derived]
    attrs = dataclasses.fields(obj)
    assert len(named) == len(attrs), (type(obj).__name__, len(named), len(attrs))
    return [(f, getattr(obj, a.name)) for f, a in zip(named, attrs, strict=True)]


def attribute(obj: Any, fields: tuple[Field, ...], name: str) -> str:
    """The attribute of a model object holding schema field ``name``."""
    named = [f.name for f in fields if not f.derived]
    return dataclasses.fields(obj)[named.index(name)].name
