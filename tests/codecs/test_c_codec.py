"""The generated C codec: ctest, sanitizers, valgrind, strict compilers, constant
memory on a count bomb, and a short fuzz run (its agreement with the other codecs
is `ob3d conformance --codec all`'s, tests/conformance/test_conformance.py)."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import ob3d
import pytest
from conftest import REPO, peak_kib
from ob3d_conformance import handmade as cases

C_DIR = REPO / "generated" / "c"
CLI = REPO / "build" / "c" / "ob3d-c"
ASAN_CLI = REPO / "build" / "c-asan" / "ob3d-c"
STRICT = ["-Wall", "-Wextra", "-Wpedantic", "-Wconversion", "-Wshadow", "-Werror"]
# the library: every source file of src/, runtime and generated alike
SOURCES = sorted(str(p.relative_to(C_DIR)) for p in (C_DIR / "src").glob("*.c"))

pytestmark = pytest.mark.skipif(not CLI.exists(), reason="build/c is not built: run scripts/setup.sh")

VALID = sorted(cases.VALID)
INVALID = sorted(cases.INVALID)


def test_c_tests_pass_under_ctest() -> None:
    done = subprocess.run(
        ["ctest", "--test-dir", str(REPO / "build" / "c"), "--output-on-failure"], capture_output=True, text=True
    )
    assert done.returncode == 0, done.stdout + done.stderr


@pytest.mark.skipif(not ASAN_CLI.exists(), reason="build/c-asan is not built")
def test_every_test_file_is_clean_under_asan_and_ubsan(tmp_path: Path) -> None:
    files = [(n, cases.VALID[n][0]) for n in VALID] + [(n, cases.INVALID[n][0]) for n in INVALID]
    for name, data in files:
        path = tmp_path / f"{name}.ob3d"
        path.write_bytes(data)
        for args in (["decode", str(path)], ["decode", str(path), "--lenient"]):
            done = subprocess.run([str(ASAN_CLI), *args], capture_output=True, text=True)
            assert done.returncode in (0, 1), (name, done.stderr)
            assert "Sanitizer" not in done.stderr and "runtime error" not in done.stderr, (name, done.stderr)
            if done.returncode == 0 and "--lenient" not in args:
                (tmp_path / "x.json").write_text(done.stdout)
                enc = subprocess.run(
                    [str(ASAN_CLI), "encode", str(tmp_path / "x.json"), "-o", str(tmp_path / "x")],
                    capture_output=True,
                    text=True,
                )
                assert enc.returncode == 0 and "Sanitizer" not in enc.stderr, (name, enc.stderr)


@pytest.mark.skipif(shutil.which("valgrind") is None, reason="valgrind is not installed")
def test_valgrind_reports_no_errors_or_leaks(tmp_path: Path) -> None:
    picks = ["txtr", "coorfloat-ieeeextended", "attfloat-charstring", "spln", "unknown-chunks"]
    bad = ["unknown-tag", "cols-bomb", "fixed-field-truncated", "missing-pad"]
    runs: list[list[str]] = []
    for name in picks:
        path = tmp_path / f"{name}.ob3d"
        path.write_bytes(cases.VALID[name][0])
        (tmp_path / f"{name}.json").write_text(ob3d.to_json(ob3d.decode(cases.VALID[name][0])))
        runs += [["decode", str(path)], ["encode", str(tmp_path / f"{name}.json"), "-o", str(tmp_path / "o")]]
    for name in bad:
        path = tmp_path / f"{name}.ob3d"
        path.write_bytes(cases.INVALID[name][0])
        runs += [["decode", str(path)], ["decode", str(path), "--lenient"]]
    for args in runs:
        done = subprocess.run(
            [
                "valgrind",
                "--quiet",
                "--error-exitcode=99",
                "--leak-check=full",
                "--errors-for-leak-kinds=all",
                str(CLI),
                *args,
            ],
            capture_output=True,
            text=True,
        )
        assert done.returncode in (0, 1), (args, done.stderr)


@pytest.mark.parametrize("compiler", ["gcc", "clang"])
def test_generated_c_compiles_with_no_warnings(compiler: str, tmp_path: Path) -> None:
    if shutil.which(compiler) is None:
        pytest.skip(f"{compiler} is not installed")
    for src in [*SOURCES, "cli/ob3d_c.c", "tests/test_ob3d.c", "fuzz/fuzz_decode.c"]:
        for opts in (["-O0", "-DOB3D_NO_HUGE_PAGES"], ["-O2"]):  # the arena's plain-malloc blocks too
            done = subprocess.run(
                [compiler, "-std=c99", *opts, *STRICT, "-Iinclude", "-Isrc", "-c", src, "-o", str(tmp_path / "x.o")],
                cwd=C_DIR,
                capture_output=True,
                text=True,
            )
            assert done.returncode == 0, (src, done.stderr)


def test_generated_c_compiles_as_cpp(tmp_path: Path) -> None:
    for src in [*SOURCES, "cli/ob3d_c.c"]:
        done = subprocess.run(
            ["g++", "-x", "c++", "-std=c++11", *STRICT, "-Iinclude", "-Isrc", "-c", src, "-o", str(tmp_path / "x.o")],
            cwd=C_DIR,
            capture_output=True,
            text=True,
        )
        assert done.returncode == 0, (src, done.stderr)


def test_the_count_bomb_is_rejected_in_constant_memory(tmp_path: Path) -> None:
    bomb = tmp_path / "bomb.ob3d"
    bomb.write_bytes(cases.INVALID["count-bomb"][0])
    small = tmp_path / "small.ob3d"
    small.write_bytes(cases.VALID["empty-form"][0])
    rc, peak, line = peak_kib(CLI, "decode", str(bomb))
    assert rc == "1" and line.startswith("too-large at offset 24:")
    _, baseline, _ = peak_kib(CLI, "decode", str(small))
    assert peak < baseline + 1024


@pytest.mark.skipif(shutil.which("clang") is None, reason="clang is not installed")
def test_a_short_libfuzzer_run_finds_nothing(tmp_path: Path) -> None:
    target = tmp_path / "fuzz_decode"
    build = subprocess.run(
        [
            "clang",
            "-g",
            "-O1",
            "-fsanitize=fuzzer,address,undefined",
            "-fno-sanitize-recover=all",
            # a tiny streaming window, so that nearly every record meets its end and the window grows
            "-DOB3D_STREAM_WINDOW=16",
            "-DOB3D_STREAM_AHEAD=4",
            "-Iinclude",
            "-Isrc",
            "fuzz/fuzz_decode.c",
            *SOURCES,
            "-lm",
            "-o",
            str(target),
        ],
        cwd=C_DIR,
        capture_output=True,
        text=True,
    )
    if build.returncode != 0 and "libclang_rt.fuzzer" in build.stderr:
        pytest.skip("libFuzzer runtime is not installed")
    assert build.returncode == 0, build.stderr
    corpus = tmp_path / "corpus"
    corpus.mkdir()
    for name, (data, _, _) in cases.VALID.items():
        (corpus / name).write_bytes(data)
    for name, (data, _, _) in cases.INVALID.items():
        (corpus / name).write_bytes(data)
    done = subprocess.run(
        [str(target), "-max_total_time=10", "-timeout=5", "-rss_limit_mb=512", str(corpus)],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert done.returncode == 0, done.stderr[-3000:]


@pytest.mark.skipif(not (REPO / "build" / "c-asan" / "test_ob3d").exists(), reason="build/c-asan is not built")
def test_the_c_unit_tests_pass_under_sanitizers_and_valgrind() -> None:
    done = subprocess.run([str(REPO / "build" / "c-asan" / "test_ob3d")], capture_output=True, text=True)
    assert done.returncode == 0 and "Sanitizer" not in done.stderr, done.stdout + done.stderr
    if shutil.which("valgrind"):
        done = subprocess.run(["valgrind", "--quiet", "--error-exitcode=99", "--leak-check=full",
                               "--errors-for-leak-kinds=all", str(REPO / "build" / "c" / "test_ob3d")],
                              capture_output=True, text=True)
        assert done.returncode == 0, done.stderr


def test_install_provides_pkg_config_and_a_cmake_package(tmp_path: Path) -> None:
    prefix = tmp_path / "prefix"
    done = subprocess.run(["cmake", "--install", str(REPO / "build" / "c"), "--prefix", str(prefix)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    pc = next(prefix.rglob("ob3d.pc")).read_text()
    assert "Libs: -L${libdir} -lob3d" in pc and "Libs.private: -lm" in pc and "Cflags: -I${includedir}" in pc
    assert next(prefix.rglob("ob3dConfig.cmake"))
    assert (prefix / "include" / "ob3d" / "ob3d.h").exists()
    # a consumer finds it with find_package and links it
    consumer = tmp_path / "consumer"
    consumer.mkdir()
    (consumer / "CMakeLists.txt").write_text(
        "cmake_minimum_required(VERSION 3.16)\nproject(consumer C)\nfind_package(ob3d REQUIRED)\n"
        "add_executable(use use.c)\ntarget_link_libraries(use PRIVATE ob3d::ob3d)\n")
    (consumer / "use.c").write_text(
        '#include "ob3d.h"\n#include <stdio.h>\nint main(void) { puts(OB3D_SCHEMA_VERSION); return 0; }\n')
    build = consumer / "build"
    ok = subprocess.run(["cmake", "-S", str(consumer), "-B", str(build), f"-DCMAKE_PREFIX_PATH={prefix}"],
                        capture_output=True, text=True)
    assert ok.returncode == 0, ok.stdout + ok.stderr
    ok = subprocess.run(["cmake", "--build", str(build)], capture_output=True, text=True)
    assert ok.returncode == 0, ok.stdout + ok.stderr
    assert subprocess.run([str(build / "use")], capture_output=True, text=True).stdout.strip() == ob3d.SCHEMA_VERSION
