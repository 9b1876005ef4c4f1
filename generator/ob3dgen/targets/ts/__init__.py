"""The TypeScript target: an ES module package and its CLI, ``ob3d-ts`` (run by Node)."""

from __future__ import annotations

from ..target import CONTRACT, Target
from . import build, naming

TARGET = Target(
    name="ts",
    language="TypeScript",
    keywords=naming.KEYWORDS,
    program="ts/ob3d-ts",
    builder=build.build_ts,
    serves=CONTRACT,
    catalog_call=r"M\.{camel}\(",
    phrase_prefix="M.P_",
    # npm's and tsc's: the compiler and types, the build, what npm pack makes
    ignores=("node_modules/", "dist/", "package-lock.json", "*.tgz"),
)
