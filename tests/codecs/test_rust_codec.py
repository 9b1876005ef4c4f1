"""The generated Rust crate: rustfmt, clippy, rustdoc and cargo test clean, no
panic on any malformed input, constant memory on a count bomb (its fuzz target's
short run is tests/codecs/test_ossfuzz.py's, as OSS-Fuzz builds it; agreement with the
other codecs is `ob3d conformance --codec all`'s)."""

from __future__ import annotations

import os
import random
import shutil
import subprocess
from pathlib import Path

import pytest
from conftest import REPO, peak_kib
from ob3d_conformance import handmade as cases

CRATE = REPO / "generated" / "rust"
CLI = REPO / "build" / "rust" / "release" / "ob3d-rs"
TARGET = REPO / "build" / "rust"

pytestmark = pytest.mark.skipif(shutil.which("cargo") is None, reason="cargo is not installed")


def cargo(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        ["cargo", *args],
        cwd=CRATE,
        capture_output=True,
        text=True,
        env={**os.environ, "CARGO_TARGET_DIR": str(TARGET), **(env or {})},
    )


def test_rustfmt_is_clean() -> None:
    done = cargo("fmt", "--check")
    assert done.returncode == 0, done.stdout + done.stderr


def test_clippy_is_clean_with_warnings_denied() -> None:
    done = cargo("clippy", "--quiet", "--all-targets", "--", "-D", "warnings")
    assert done.returncode == 0, done.stderr


def test_rustdoc_has_no_warnings() -> None:
    done = cargo("doc", "--quiet", "--no-deps", env={"RUSTDOCFLAGS": "-D warnings"})
    assert done.returncode == 0, done.stderr


def test_cargo_test_passes() -> None:
    done = cargo("test", "--quiet")
    assert done.returncode == 0, done.stdout + done.stderr
    # tests/basic.rs: decoding, errors, streaming, the writer, typed values, the view and the
    # model's small lists and sizes
    # (counted in the file, since how many the sample makes follows the schema)
    tests = (CRATE / "tests" / "basic.rs").read_text().count("#[test]")
    assert tests >= 20 and f"test result: ok. {tests} passed;" in done.stdout


def test_the_library_has_no_dependencies_and_no_unsafe() -> None:
    manifest = (CRATE / "Cargo.toml").read_text()
    deps = manifest.split("[dependencies]", 1)[1].split("[", 1)[0]
    assert deps.strip().splitlines() == [] or all(line.startswith("#") for line in deps.strip().splitlines())
    assert "#![forbid(unsafe_code)]" in (CRATE / "src" / "lib.rs").read_text()
    for path in (CRATE / "src").rglob("*.rs"):
        code = path.read_text()
        assert "unsafe {" not in code and "unsafe fn" not in code and "unsafe impl" not in code, path


@pytest.mark.skipif(not CLI.exists(), reason="build/rust is not built")
def test_no_input_makes_it_panic(tmp_path: Path) -> None:
    """Every invalid file, every truncation of a valid one, and random bit
    flips: exit 0 or 1 with an error line, never a panic (exit 101)."""
    rng = random.Random(7)
    inputs = [data for data, _, _ in cases.INVALID.values()]
    for data, _, _ in cases.VALID.values():
        inputs += [data[:cut] for cut in range(0, len(data), max(1, len(data) // 8))]
        for _ in range(3):
            flipped = bytearray(data)
            flipped[rng.randrange(len(flipped))] ^= 1 << rng.randrange(8)
            inputs.append(bytes(flipped))
    path = tmp_path / "in.ob3d"
    for data in inputs:
        path.write_bytes(data)
        for extra in ([], ["--lenient"]):
            done = subprocess.run([str(CLI), "decode", str(path), *extra], capture_output=True, text=True)
            assert done.returncode in (0, 1), (data, done.stderr)
            assert "panicked" not in done.stderr


@pytest.mark.skipif(not CLI.exists(), reason="build/rust is not built")
def test_the_count_bomb_is_rejected_in_constant_memory(tmp_path: Path) -> None:
    bomb = tmp_path / "bomb.ob3d"
    bomb.write_bytes(cases.INVALID["count-bomb"][0])
    small = tmp_path / "small.ob3d"
    small.write_bytes(cases.VALID["empty-form"][0])
    rc, peak, line = peak_kib(CLI, "decode", str(bomb))
    assert rc == "1" and line.startswith("too-large at offset 24:")
    _, baseline, _ = peak_kib(CLI, "decode", str(small))
    assert peak < baseline + 1024
