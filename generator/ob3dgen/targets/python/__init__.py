"""The Python target: the ``ob3d`` package, run in-process by the toolkit."""

from __future__ import annotations

from pathlib import Path

from ..target import Target
from . import naming


def _build(src: Path, out: Path, strict: bool, tests: bool) -> None:
    # imported when building, so that ``python -m ob3dgen.targets.python.build`` runs it fresh
    from .build import build_python

    build_python(src, out, strict, tests)


TARGET = Target(
    name="python",
    language="Python",
    keywords=naming.KEYWORDS,
    program=None,  # the toolkit's own CLI runs it
    builder=_build,  # only the optional accelerator, in place (build.py)
    serves=("decode", "encode", "stream"),
    catalog_call=r"M\.{id}\(",
    phrase_prefix="M.P_",
    # pip's metadata of an editable install, and the accelerator compiled in place
    ignores=("*.egg-info/", "ob3d/_accel*.so", "ob3d/_accel*.pyd", "ob3d/*.partial"),
)
