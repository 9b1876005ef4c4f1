"""Building the Rust target: cargo, with its tests, examples and doctests."""

from __future__ import annotations

import os
from pathlib import Path

from ..tools import need, run


def build_rust(src: Path, out: Path, strict: bool, tests: bool = False) -> None:
    """The crate and its CLI (release); with ``tests``, its tests, examples and
    doctests too, and then ``strict`` denies warnings as -Werror does for C
    (a plain build of a new schema's crate should not fail on a lint)."""
    need("cargo")
    where = ["--manifest-path", str(src / "Cargo.toml"), "--target-dir", str(out)]
    env = {**os.environ, "RUSTFLAGS": "-D warnings"} if strict and tests else None
    run(["cargo", "build", "--quiet", "--release", *where, "--bin", "ob3d-rs"], env)
    if tests:
        run(["cargo", "test", "--quiet", "--release", *where, "--all-targets"], env)
        run(["cargo", "test", "--quiet", "--release", *where, "--doc"], env)
