"""Building the C target: CMake, and ctest for its unit tests."""

from __future__ import annotations

import shutil
from pathlib import Path

from ..tools import need, run


def _generator() -> list[str]:
    """Ninja where it is installed (a build of many small files goes faster), else CMake's default."""
    return ["-G", "Ninja"] if shutil.which("ninja") else []


def build_c(src: Path, out: Path, strict: bool, tests: bool = False) -> None:
    """The library and its CLI; with ``tests``, the tree's unit tests, run by
    ctest, and then ``strict`` makes warnings errors (a plain build of a new
    schema's library should not fail on a warning)."""
    need("cmake")
    flags = ["-DCMAKE_BUILD_TYPE=Release", f"-DOB3D_BUILD_TESTS={'ON' if tests else 'OFF'}",
             f"-DOB3D_WERROR={'ON' if strict and tests else 'OFF'}"]  # fmt: skip
    run(["cmake", "-S", str(src), "-B", str(out), *_generator(), *flags])
    run(["cmake", "--build", str(out)])
    if tests:
        run(["ctest", "--test-dir", str(out), "--output-on-failure"])


def build_c_sanitized(src: Path, out: Path) -> None:
    """A Debug build with AddressSanitizer and UndefinedBehaviorSanitizer, warnings as
    errors, its unit tests built (the toolkit's tests run the CLI and them under it)."""
    need("cmake")
    flags = ["-DCMAKE_BUILD_TYPE=Debug", "-DOB3D_SANITIZE=ON", "-DOB3D_BUILD_TESTS=ON", "-DOB3D_WERROR=ON"]
    run(["cmake", "-S", str(src), "-B", str(out), *_generator(), *flags])
    run(["cmake", "--build", str(out)])
