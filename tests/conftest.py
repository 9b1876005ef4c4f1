"""Shared fixtures: the repo's schema, loaded once, and paths to shared/."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))  # conftest itself

from ob3dgen.loader import load_schema  # noqa: E402
from ob3dgen.model import Schema  # noqa: E402

SHARED = REPO.parent / "shared"
# shared/ sits beside the project on our machines but is not part of it: a clone
# on its own must pass, so tests of its files skip rather than fail.
requires_shared = pytest.mark.skipif(
    not SHARED.is_dir(), reason="../shared (spec, IFF samples, models) is not beside this clone"
)


@pytest.fixture(scope="session")
def schema() -> Schema:
    return load_schema(REPO / "schema" / "ob3d.yaml", "schema/ob3d.yaml")


def peak_kib(program: Path, *args: str) -> tuple[str, int, str]:
    """Exit code, peak RSS (KiB) and stderr of one run of ``program``, measured in
    a fresh process.  The child's peak includes the forking Python's image, so
    compare runs with each other rather than with a constant."""
    probe = (
        "import resource, subprocess, sys\n"
        "done = subprocess.run(sys.argv[1:], capture_output=True, text=True)\n"
        "print(done.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss, done.stderr)\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", probe, str(program), *args], capture_output=True, text=True, check=True
    ).stdout
    rc, peak, line = out.split(" ", 2)
    return rc, int(peak), line
