"""The target registry: one record per generated codec, read by everything
that needs the list (generate, build, the CLI, conformance, fuzzing,
sweeps, the benchmark and the tests).  Adding a target means a record here,
its emitter with templates and runtime, and nothing else; docs/architecture.md
lists the files.

A target's record says what it is, never how it is spelled: the emitter is
named by import path (so that listing the targets imports no emitter), the
build is a function of the tree, and ``serves`` is the command-line
contract its program answers (docs/cli.md, docs/conformance.md).
"""

from __future__ import annotations

import importlib
import os
import shutil
import subprocess
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .generate import Emitter

# The commands of the CLI contract (docs/cli.md): a program serving one of
# these answers it as every other target does, byte for byte.
CONTRACT = ("decode", "encode", "stream", "restream", "serve", "bench")


@dataclass(frozen=True)
class Target:
    name: str  # the directory under generated/ and the --codec value
    language: str
    emitter: str  # "module:Class" of its emitter
    program: str | None  # its CLI, relative to a tree's build directory; None: runs in-process
    # (source dir, build dir, strict, tests): build, and with tests build and run the
    # tree's own unit tests and examples; None: nothing to build
    builder: Callable[[Path, Path, bool, bool], None] | None
    serves: tuple[str, ...]

    def make_emitter(self) -> Emitter:
        module, _, cls = self.emitter.partition(":")
        made: Emitter = getattr(importlib.import_module(module), cls)()
        return made

    def program_in(self, build_dir: Path) -> Path | None:
        """Where ``ob3d build`` puts this target's program under ``build_dir``."""
        return build_dir / self.program if self.program else None


def _run(argv: list[str], env: dict[str, str] | None = None) -> None:
    done = subprocess.run(argv, capture_output=True, text=True, check=False, env=env)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(argv[:3])} failed:\n{done.stdout[-3000:]}{done.stderr[-3000:]}")


def _need(tool: str) -> None:
    if shutil.which(tool) is None:
        raise RuntimeError(f"{tool} is not installed")


def build_c(src: Path, out: Path, strict: bool, tests: bool = False) -> None:
    """The library and its CLI; with ``tests``, the tree's unit tests, run by
    ctest, and then ``strict`` makes warnings errors (a plain build of a new
    schema's library should not fail on a warning)."""
    _need("cmake")
    flags = ["-DCMAKE_BUILD_TYPE=Release", f"-DOB3D_BUILD_TESTS={'ON' if tests else 'OFF'}",
             f"-DOB3D_WERROR={'ON' if strict and tests else 'OFF'}"]  # fmt: skip
    _run(["cmake", "-S", str(src), "-B", str(out), *flags])
    _run(["cmake", "--build", str(out)])
    if tests:
        _run(["ctest", "--test-dir", str(out), "--output-on-failure"])


def build_rust(src: Path, out: Path, strict: bool, tests: bool = False) -> None:
    """The crate and its CLI (release); with ``tests``, its tests, examples and
    doctests too, and then ``strict`` denies warnings as -Werror does for C
    (a plain build of a new schema's crate should not fail on a lint)."""
    _need("cargo")
    where = ["--manifest-path", str(src / "Cargo.toml"), "--target-dir", str(out)]
    env = {**os.environ, "RUSTFLAGS": "-D warnings"} if strict and tests else None
    _run(["cargo", "build", "--quiet", "--release", *where, "--bin", "ob3d-rs"], env)
    if tests:
        _run(["cargo", "test", "--quiet", "--release", *where, "--all-targets"], env)
        _run(["cargo", "test", "--quiet", "--release", *where, "--doc"], env)


TARGETS: tuple[Target, ...] = (
    Target("python", "Python", "ob3dgen.emit.python:PythonEmitter", None, None, ("decode", "encode", "stream")),
    Target("c", "C99", "ob3dgen.emit.c:CEmitter", "c/ob3d-c", build_c, CONTRACT),
    Target("rust", "Rust", "ob3dgen.emit.rust:RustEmitter", "rust/release/ob3d-rs", build_rust, CONTRACT),
)

NAMES: tuple[str, ...] = tuple(t.name for t in TARGETS)
BUILT: tuple[str, ...] = tuple(t.name for t in TARGETS if t.program)


def target(name: str) -> Target:
    for t in TARGETS:
        if t.name == name:
            return t
    raise KeyError(f"no target {name!r}: the targets are {', '.join(NAMES)}")


def programs(build_dir: Path) -> dict[str, Path]:
    """The command-line programs of the built targets under ``build_dir``."""
    return {t.name: build_dir / t.program for t in TARGETS if t.program}


def codec_list(spec: str) -> tuple[str, ...]:
    """A ``--codec`` value as target names: ``all``, or names joined by commas.

    >>> codec_list("all")
    ('python', 'c', 'rust')
    >>> codec_list("rust,c")
    ('rust', 'c')
    """
    if spec == "all":
        return NAMES
    names = tuple(n for n in spec.split(",") if n)
    for n in names:
        target(n)
    return names
