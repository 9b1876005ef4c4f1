"""The values of a decoded model object (a tag, record or single chunk of the
Python codec), by schema field.

The generated classes hold a field per schema field that is not derived, in
schema order, so the tools that read a document through the schema (show,
validate, the converters, the place finder) pair them by position rather
than by spelling the Python attribute names again.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from typing import Any

import ob3d
from ob3dgen.schema.model import Field, FloatKind, Schema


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


@dataclasses.dataclass(frozen=True)
class Divisor:
    """A float kind's divisor (TIMEBASE, ATTBASE: R6) as a file gives it."""

    var: str
    written: str
    value: float | None  # None: not a positive number, so what it divides means nothing


def positive_number(text: str) -> float | None:
    """A divisor's value (R38): an R8 decimal, finite and above zero; None for any other text.

    >>> [positive_number(t) for t in ("25", "2.5", "1E3", ".5", "0", "-1", "ABC", "1/25", "1E999", "INF", "1_0")]
    [25.0, 2.5, 1000.0, 0.5, None, None, None, None, None, None, None]
    """
    value = ob3d.CharString(text).value  # the codec's R8 reading: None for what is not a decimal
    return value if value is not None and math.isfinite(value) and value > 0 else None


def divisors(schema: Schema, settings: dict[str, str], written_only: bool = False) -> dict[str, Divisor]:
    """Each float kind's divisor, by kind name: as the PREF chunk writes it, or its default
    (``written_only``: only those the PREF chunk writes)."""
    out = {}
    for kind in schema.float_kinds:
        if kind.divisor is None or (written_only and kind.divisor not in settings):
            continue
        var = next(v for v in schema.pref.variables if v.name == kind.divisor)
        written = settings.get(var.name, var.default or "1")
        out[kind.name] = Divisor(var.name, written, positive_number(written))
    return out


def divided(f: Field, v: Any, by: dict[str, Divisor], whole: Callable[[Any, Divisor], Any]) -> Any:
    """A field's value with each whole-number float variant in it (one that has ``divided``)
    replaced by ``whole(value, its kind's divisor)``; any other value as it is."""
    if not isinstance(f.type, FloatKind) or f.type.name not in by:
        return v
    if isinstance(v, list):
        return [divided(f, x, by, whole) for x in v]
    return whole(v, by[f.type.name]) if hasattr(v, "divided") else v
