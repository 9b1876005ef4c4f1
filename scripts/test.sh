#!/usr/bin/env bash
# Run every test: schema check, staleness of generated/, linters and type
# checks over hand-written and generated code, then the test suite.
set -euo pipefail
cd "$(dirname "$0")/.."

ob3d schema check
ob3d generate --check
ruff check generator generated/python conformance tests
mypy generator/ob3dgen generated/python/ob3d conformance
ctest --test-dir build/c --output-on-failure
python3 -m ob3d_conformance.corpus --check
# (`ob3d conformance --codec all` runs in pytest: tests/test_conformance.py, and on the
# pure-Python reference under the accelerator in tests/test_accel.py)
# two workers, each taking whole modules (--dist loadfile), so a module's fixtures
# (a generated tree built once, a browser) are made once; the slowest are listed,
# since CI must stay under about 20 minutes
python3 -m pytest -n 2 --dist loadfile --durations=30
