"""The schema frozen as JSON (ob3dgen.schema.frozen): what a program carries where
PyYAML and jsonschema cannot be installed (the Blender extension).  It reads back
as the very model the loader makes, and its text is data: only the model's own
classes, with their own fields."""

from __future__ import annotations

import pytest
from conftest import REPO
from ob3dgen.schema import frozen
from ob3dgen.schema.loader import load_schema


def test_frozen_schema_is_the_loaded_one() -> None:
    for path in [REPO / "schema" / "ob3d.yaml", *sorted((REPO / "tests" / "data").glob("*_schema.yaml"))]:
        loaded = load_schema(path, path.name)
        assert frozen.load_schema(frozen.dumps(loaded)) == loaded, path.name


@pytest.mark.parametrize(
    "text",
    [
        '{"format": "ob3d-schema-model/1", "model": {"$": "Popen", "args": "true"}}',
        '{"format": "ob3d-schema-model/1", "model": {"$": "Num", "value": 1, "extra": 2}}',
        '{"format": "ob3d-schema-model/1", "model": {"$": "Num"}}',
        '{"format": "ob3d-schema-model/1", "model": {"$": "Num", "value": 1}}',  # a model, not a schema
        '{"format": "other", "model": {}}',
        "[" * 100_000,
        "not json",
    ],
)
def test_frozen_schema_text_is_data(text: str) -> None:
    """A text names only the model's own classes, with their own fields; anything else is refused, one line."""
    with pytest.raises(frozen.FrozenSchemaError):
        frozen.load_schema(text)
