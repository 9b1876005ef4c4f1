"""Where the toolkit's files live.

The generator runs from a checkout (``pip install -e .``): the schema, the
runtime sources it copies and the generated/ tree are all part of the repo.
"""

from __future__ import annotations

from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent
REPO_ROOT = PACKAGE_DIR.parent.parent
SCHEMA_DIR = REPO_ROOT / "schema"
DEFAULT_SCHEMA = SCHEMA_DIR / "ob3d.yaml"
GENERATED_DIR = REPO_ROOT / "generated"
TEMPLATES_DIR = PACKAGE_DIR / "templates"
RUNTIME_DIR = PACKAGE_DIR / "runtime"
