#!/usr/bin/env bash
# Run every test: schema check, staleness of generated/, linters and type
# checks over hand-written and generated code, then the test suite.
#   bash scripts/test.sh          every test but the deep ones (what CI runs)
#   bash scripts/test.sh --fast   the inner loop: the checks and linters, and the test
#                                 modules that need neither a toolchain, a browser nor
#                                 minutes (tests/conftest.py FAST); under three minutes
#   bash scripts/test.sh --deep   every test and the deep ones too (pyproject's deep
#                                 marker: the checks of the checks, and the OSS-Fuzz
#                                 build of the fuzzers), about five more minutes; before a release
set -euo pipefail
cd "$(dirname "$0")/.."
fast=0
select=(-m "not deep")
case "${1:-}" in
  --fast) fast=1 ;;
  --deep)
    select=()
    # cargo-fuzz, for the OSS-Fuzz build script's test (tests/codecs/test_ossfuzz.py; nightly runs it):
    # built from crates.io, two minutes the first time, so here rather than in setup.sh and CI
    if ! command -v cargo-fuzz >/dev/null; then
      cargo install --quiet --locked cargo-fuzz@0.13.2 || echo "cargo-fuzz not installed: the OSS-Fuzz test will skip"
    fi ;;
  "") ;;
  *) echo "usage: bash scripts/test.sh [--fast | --deep]" >&2; exit 2 ;;
esac

ob3d schema check
ob3d generate --check
ruff check generator generated/python conformance tests
mypy generator/ob3dgen generator/ob3dtools generated/python/ob3d conformance
lint-imports  # the layers contract of pyproject.toml's [tool.importlinter]
if [ $fast = 1 ]; then
  exec python3 -m pytest -n 2 --dist loadfile --no-loadscope-reorder -m "not toolchain and not browser and not slow" --durations=10
fi
# the programs the tests run, built from generated/ as it stands (incremental, so quick
# when nothing changed); every test session also refuses a program whose schema digest
# is not the schema's in hand (tests/conftest.py), so a stale build cannot be tested
# (and each target's own unit tests run: the C library's ctest, the crate's cargo test, ...)
ob3d build generated --into build --test --sanitized --skip-missing
python3 -m ob3d_conformance.corpus --check
# (`ob3d conformance --codec all` runs in pytest: tests/conformance/test_conformance.py, and on the
# pure-Python reference under the accelerator in tests/codecs/test_accel.py)
# two workers, each taking whole modules (--dist loadfile), so a module's fixtures
# (a generated tree built once, a browser) are made once, in the order tests/conftest.py
# gives (the revision drill first, so that it runs beside the rest: --no-loadscope-reorder);
# the slowest are listed, since CI must stay under about 20 minutes
python3 -m pytest -n 2 --dist loadfile --no-loadscope-reorder --durations=30 "${select[@]}"
