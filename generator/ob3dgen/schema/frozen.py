"""A loaded schema as JSON and back, with the standard library alone.

The loader needs PyYAML and jsonschema; a program that carries the toolkit's
scene mapping where neither can be installed (the Blender extension) carries
the schema it was built with as this JSON instead: the typed model exactly,
every pass of the loader already applied.  Reading it back makes only the
model's own dataclasses, named in the text by class, so the text is data:
a name that is not one of them is refused, never looked up elsewhere.

>>> from ob3dgen.schema.expr import BinOp, Num
>>> loads(dumps(BinOp("+", Num(1), Num(2)))) == BinOp("+", Num(1), Num(2))
True
"""

from __future__ import annotations

import dataclasses
import json
from typing import Any

from . import expr, model

FORMAT = "ob3d-schema-model/1"

# every dataclass the model is made of, by name (the only classes a text may name)
_CLASSES: dict[str, type] = {
    name: cls
    for module in (model, expr)
    for name, cls in vars(module).items()
    if isinstance(cls, type) and dataclasses.is_dataclass(cls) and cls.__module__ == module.__name__
}


class FrozenSchemaError(ValueError):
    """A text that is not a model this module wrote."""


def _out(v: Any) -> Any:
    if dataclasses.is_dataclass(v) and not isinstance(v, type):
        name = type(v).__name__
        assert _CLASSES.get(name) is type(v), name
        return {"$": name, **{f.name: _out(getattr(v, f.name)) for f in dataclasses.fields(v)}}
    if isinstance(v, tuple | list):  # the model holds tuples only: lists come back as tuples
        return [_out(x) for x in v]
    assert v is None or isinstance(v, str | int | float), type(v)
    return v


def _in(v: Any) -> Any:
    if isinstance(v, list):
        return tuple(_in(x) for x in v)
    if isinstance(v, dict):
        cls = _CLASSES.get(v.get("$", ""))
        if cls is None:
            raise FrozenSchemaError(f"not a class of the schema model: {str(v.get('$'))[:60]!r}")
        names = {f.name for f in dataclasses.fields(cls)}
        given = {k: _in(x) for k, x in v.items() if k != "$"}
        if not given.keys() <= names:
            raise FrozenSchemaError(f"{cls.__name__} has no field {sorted(given.keys() - names)[0][:60]!r}")
        try:
            return cls(**given)
        except TypeError as e:
            raise FrozenSchemaError(f"{cls.__name__}: {e}") from None
    return v


def dumps(value: Any) -> str:
    """A schema (or any part of the model) as JSON text."""
    return json.dumps({"format": FORMAT, "model": _out(value)}, separators=(",", ":"), ensure_ascii=True)


def loads(text: str | bytes) -> Any:
    """The model a text of ``dumps`` holds."""
    try:
        doc = json.loads(text)
    except (ValueError, RecursionError) as e:
        raise FrozenSchemaError(f"not JSON: {e}") from None
    if not isinstance(doc, dict) or doc.get("format") != FORMAT or "model" not in doc:
        raise FrozenSchemaError(f"not a {FORMAT} text")
    return _in(doc["model"])


def load_schema(text: str | bytes) -> model.Schema:
    schema = loads(text)
    if not isinstance(schema, model.Schema):
        raise FrozenSchemaError("the text holds no schema")
    return schema
