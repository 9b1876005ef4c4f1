"""Schemas at the edges of the schema language (issue 34): any schema the
loader accepts generates and builds every target with its own unit tests,
warnings as errors, the Python accelerator included, and its codecs agree on
the conformance properties.

tests/data/few_schema.yaml uses few kinds (no record state, no enum, no float
field, one tag without fields); tests/data/sparse_schema.yaml has arrays of
kinds OB3D does not (signed 16-bit integers, floats) only of fixed size;
tests/data/single_schema.yaml has no chunk of records at all. Each once failed
a build (-Werror on a helper nothing called, or a parameter nothing read; an
empty union type); the test is the build itself."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest
from conftest import REPO, generated_tree, ob3d_cli


@pytest.mark.parametrize("name", ["few", "sparse", "single"])
def test_the_schema_builds_every_target_and_its_codecs_agree(name: str, tmp_path: Path) -> None:
    schema = REPO / "tests" / "data" / f"{name}_schema.yaml"
    tree = generated_tree(schema, tmp_path / name)  # check, generate, build --test: each must pass
    if not (shutil.which("cmake") and shutil.which("cargo")):
        pytest.skip("cmake or cargo is not installed: generated, not built")
    done = ob3d_cli("conformance", "--generated", str(tree), "--schema", str(schema), "--codec", "all",
                    "--examples", "30")  # fmt: skip
    assert done.returncode == 0 and "7 passed, 0 failed" in done.stdout, done.stdout[-3000:] + done.stderr[-2000:]
    # the crate is as clean as OB3D's under the strictest Rust tools (a match left with only its
    # `_` arm, when a schema has no chunk of records or no tag with fields, was clippy's error)
    crate = tree / "rust"
    env = {**os.environ, "CARGO_TARGET_DIR": str(tree / "build" / "rust")}
    for argv in (["cargo", "fmt", "--check"], ["cargo", "clippy", "--quiet", "--all-targets", "--", "-D", "warnings"]):
        lint = subprocess.run(argv, cwd=crate, env=env, capture_output=True, text=True)
        assert lint.returncode == 0, (argv, lint.stdout[-2000:] + lint.stderr[-3000:])
