""".clusterfuzzlite/build.sh as OSS-Fuzz and ClusterFuzzLite run it (issue 31, item 19):
with the variables they set ($CC, $CXX, $CFLAGS, $CXXFLAGS, $LIB_FUZZING_ENGINE,
$OUT, $WORK, and cargo on nightly), it leaves a fuzzer and a seed corpus for each
codec in $OUT, and each fuzzer runs on its seeds for 5 seconds and finds nothing
(this checks that the fuzzers are made and run; the long runs are docs/fuzzing.md's)."""

from __future__ import annotations

import os
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest
from conftest import REPO

# what OSS-Fuzz's base-builder sets for an address-sanitizer libFuzzer build (its
# infra/base-images/base-builder Dockerfile and compile script), less its coverage flags
SANITIZE = "-O1 -fno-omit-frame-pointer -gline-tables-only -fsanitize=address -fsanitize-address-use-after-scope"
FLAGS = f"{SANITIZE} -fsanitize=fuzzer-no-link"


def _ready() -> str | None:
    for tool in ("clang", "clang++", "zip", "cargo-fuzz"):
        if shutil.which(tool) is None:
            return f"{tool} is not installed"
    done = subprocess.run(["rustup", "run", "nightly", "rustc", "--version"], capture_output=True)
    return None if done.returncode == 0 else "the nightly Rust toolchain is not installed"


@pytest.mark.skipif(_ready() is not None, reason=str(_ready()))
def test_the_oss_fuzz_build_script_makes_fuzzers_that_run(tmp_path: Path) -> None:
    out, work = tmp_path / "out", tmp_path / "work"
    out.mkdir()
    work.mkdir()
    env = {
        **os.environ,
        "CC": "clang", "CXX": "clang++", "CFLAGS": FLAGS, "CXXFLAGS": FLAGS,
        "LIB_FUZZING_ENGINE": "-fsanitize=fuzzer", "OUT": str(out), "WORK": str(work),
        "SANITIZER": "address", "FUZZING_ENGINE": "libfuzzer", "ARCHITECTURE": "x86_64",
        # OSS-Fuzz's cargo is nightly; its target directory kept between runs here
        "RUSTUP_TOOLCHAIN": "nightly", "CARGO_TARGET_DIR": str(REPO / "build" / "rust-ossfuzz"),
    }  # fmt: skip
    done = subprocess.run(["bash", str(REPO / ".clusterfuzzlite" / "build.sh")], env=env, capture_output=True,
                          text=True, timeout=900)  # fmt: skip
    assert done.returncode == 0, done.stderr[-3000:]
    fuzzers = sorted(p.name for p in out.iterdir() if p.is_file() and os.access(p, os.X_OK))
    assert fuzzers == ["ob3d_c_decode", "ob3d_rust_decode"]
    for name in fuzzers:
        seeds = tmp_path / f"{name}-seeds"
        with zipfile.ZipFile(out / f"{name}_seed_corpus.zip") as z:
            z.extractall(seeds)
        assert len(list(seeds.iterdir())) > 150, name  # the conformance corpus
        # 15 s each: this is also the Rust fuzz target's run in CI (test_rust_codec's own
        # unoptimized cargo fuzz run built and ran the same target again, and was folded here)
        ran = subprocess.run([str(out / name), "-max_total_time=5", "-timeout=5", "-rss_limit_mb=2048", str(seeds)],
                             capture_output=True, text=True, timeout=120)  # fmt: skip
        assert ran.returncode == 0, (name, ran.stderr[-3000:])
        assert "Done" in ran.stderr, (name, ran.stderr[-500:])
