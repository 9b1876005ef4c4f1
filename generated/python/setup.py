# Generated from schema/ob3d.yaml, schema version 1.37, by ob3d generate v0.2.0; do not edit.
"""The optional accelerator in a wheel: ``OB3D_ACCEL=1 pip install .`` (or
``OB3D_ACCEL=1 python -m build --wheel``) compiles ob3d/_accel.c with the C
codec beside this package (``../c``, as in the toolkit's generated/ folder)
into the wheel, which is then for this platform and Python only.  Without
OB3D_ACCEL the package stays pure Python and its wheel is for every platform;
everything else about it is in pyproject.toml."""

import os
from pathlib import Path

from setuptools import Extension, setup

HERE = Path(__file__).resolve().parent
C_CODEC = HERE.parent / "c"


def accelerator() -> list[Extension]:
    if os.environ.get("OB3D_ACCEL") != "1":
        return []
    if not (C_CODEC / "include" / "ob3d.h").is_file():
        raise SystemExit(f"OB3D_ACCEL=1, but the C codec is not beside this package ({C_CODEC})")
    sources = ["ob3d/_accel.c", *(os.path.relpath(p, HERE) for p in sorted((C_CODEC / "src").glob("*.c")))]
    include = [str(C_CODEC / "include"), str(C_CODEC / "src")]
    # only PyInit__accel is exported; the C codec's own symbols stay inside
    flags = ["-std=c99", "-fvisibility=hidden"]
    return [Extension("ob3d._accel", sources, include_dirs=include, extra_compile_args=flags)]


setup(ext_modules=accelerator())
