"""Building the C target: CMake, and ctest for its unit tests."""

from __future__ import annotations

from pathlib import Path

from ..tools import need, run


def build_c(src: Path, out: Path, strict: bool, tests: bool = False) -> None:
    """The library and its CLI; with ``tests``, the tree's unit tests, run by
    ctest, and then ``strict`` makes warnings errors (a plain build of a new
    schema's library should not fail on a warning)."""
    need("cmake")
    flags = ["-DCMAKE_BUILD_TYPE=Release", f"-DOB3D_BUILD_TESTS={'ON' if tests else 'OFF'}",
             f"-DOB3D_WERROR={'ON' if strict and tests else 'OFF'}"]  # fmt: skip
    run(["cmake", "-S", str(src), "-B", str(out), *flags])
    run(["cmake", "--build", str(out)])
    if tests:
        run(["ctest", "--test-dir", str(out), "--output-on-failure"])
