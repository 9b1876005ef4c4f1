"""Shared fixtures: the repo's schema, loaded once, and paths to shared/."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))  # conftest itself

from ob3dgen.loader import load_schema  # noqa: E402
from ob3dgen.model import Schema  # noqa: E402

SHARED = REPO.parent / "shared"


@pytest.fixture(scope="session")
def schema() -> Schema:
    return load_schema(REPO / "schema" / "ob3d.yaml", "schema/ob3d.yaml")
