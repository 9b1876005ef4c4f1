"""The Python target: the ``ob3d`` package, run in-process by the toolkit."""

from __future__ import annotations

from ..target import Target
from . import naming

TARGET = Target(
    name="python",
    language="Python",
    keywords=naming.KEYWORDS,
    program=None,  # the toolkit's own CLI runs it
    builder=None,  # nothing to build
    serves=("decode", "encode", "stream"),
)
