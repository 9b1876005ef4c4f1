"""Schemas at the edges of the schema language (issue 34): any schema the
loader accepts generates and builds every target with its own unit tests,
warnings as errors, the Python accelerator included, and its codecs agree on
the conformance properties.

tests/data/few_schema.yaml uses few kinds (no record state, no enum, no float
field, one tag without fields); tests/data/sparse_schema.yaml has arrays of
kinds OB3D does not (signed 16-bit integers, floats) only of fixed size. Each
once failed a -Werror build on a helper nothing called, or a parameter nothing
read; the test is the build itself."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from conftest import REPO, generated_tree, ob3d_cli


@pytest.mark.parametrize("name", ["few", "sparse"])
def test_the_schema_builds_every_target_and_its_codecs_agree(name: str, tmp_path: Path) -> None:
    schema = REPO / "tests" / "data" / f"{name}_schema.yaml"
    tree = generated_tree(schema, tmp_path / name)  # check, generate, build --test: each must pass
    if not (shutil.which("cmake") and shutil.which("cargo")):
        pytest.skip("cmake or cargo is not installed: generated, not built")
    done = ob3d_cli("conformance", "--generated", str(tree), "--schema", str(schema), "--codec", "all",
                    "--examples", "30")  # fmt: skip
    assert done.returncode == 0 and "7 passed, 0 failed" in done.stdout, done.stdout[-3000:] + done.stderr[-2000:]
