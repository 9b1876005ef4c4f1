"""Where the toolkit's files live.

The schema, meta-schema, and each target's templates and runtime sources are package data of
``ob3dgen`` (the schema under ``ob3dgen._schema``, which is ``schema/`` of a
checkout), so an installed toolkit finds them beside its modules. A
checkout (``pip install -e .``) reads them in place and also has
``generated/`` and ``build/``, the defaults of ``ob3d generate`` and of the
compiled codecs; an installed toolkit writes where ``--out`` says and keeps
what it builds for itself (the codecs' programs, node_modules, bench and
fuzz work) in a cache folder of the user's, never in whatever folder it was
started in. ``OB3D_BUILD_DIR`` names another folder for either.
"""

from __future__ import annotations

import os
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent

# A checkout holds the package at generator/ob3dgen beside schema/ and generated/.
_CHECKOUT = PACKAGE_DIR.parent.parent
IN_CHECKOUT = PACKAGE_DIR.parent.name == "generator" and (_CHECKOUT / "schema" / "ob3d.yaml").is_file()
# installed, schema/ is the package data folder ob3dgen/_schema (wheels install unpacked)
SCHEMA_DIR = _CHECKOUT / "schema" if IN_CHECKOUT else PACKAGE_DIR / "_schema"
DEFAULT_SCHEMA = SCHEMA_DIR / "ob3d.yaml"
REPO_ROOT = _CHECKOUT if IN_CHECKOUT else Path.cwd()
GENERATED_DIR = REPO_ROOT / "generated"


def _build_dir() -> Path:
    named = os.environ.get("OB3D_BUILD_DIR")
    if named:
        return Path(named).resolve()
    if IN_CHECKOUT:
        return _CHECKOUT / "build"
    cache = os.environ.get("XDG_CACHE_HOME") or ""
    # the XDG rule: a relative XDG_CACHE_HOME is invalid and ignored
    base = Path(cache) if os.path.isabs(cache) else Path.home() / ".cache"
    return base / "ob3d-toolkit"


BUILD_DIR = _build_dir()
