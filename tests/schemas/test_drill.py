"""The revision drill as CI runs it (issue 29): scripts/revision_drill.py makes
a revision 2 in a scratch clone's schema alone, then runs the workflow of
docs/revisions.md with no other edit: setup.sh (install, generate, build every
target with its own tests), `ob3d refresh`, `scripts/test.sh --fast` and
`ob3d conformance --codec all`.  Any test, doc example, failure list or pin that
still spells revision 1 by hand fails it, as does a file outside the schema and
the regenerated outputs that the workflow changed.

It clones the committed head, so uncommitted work is not what it tries."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys

import pytest
from conftest import REPO


def test_a_revision_goes_from_schema_edit_to_green_tests_with_no_hand_edit() -> None:
    missing = [t for t in ("git", "cmake", "cargo", "node") if shutil.which(t) is None]
    if missing and os.environ.get("CI") != "true":
        pytest.skip(f"{', '.join(missing)} not installed: the drill builds every target")
    if subprocess.run(["git", "-C", str(REPO), "rev-parse", "HEAD"], capture_output=True).returncode != 0:
        pytest.skip("not a git checkout: the drill clones the committed head")
    # the drill's own pytest must not take this session's worker for its own
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTEST_", "COV_"))}
    done = subprocess.run([sys.executable, "scripts/revision_drill.py"], cwd=REPO, env=env, capture_output=True,
                          text=True, timeout=1500)  # fmt: skip
    tail = done.stdout[-4000:] + done.stderr[-3000:]
    assert done.returncode == 0, tail
    assert done.stdout.rstrip().endswith("the revision went from schema edit to green tests with no hand edit"), tail
    # each step ran (a failing one stops the drill): the fast tier's tests, then conformance
    fast, conformance = done.stdout.split("+ ob3d conformance --codec all", 1)
    assert re.search(r"^=+ [0-9]+ passed", fast.split("+ bash scripts/test.sh --fast", 1)[1], re.M), tail
    assert re.search(r"^[0-9]+ passed, 0 failed", conformance, re.M), tail
