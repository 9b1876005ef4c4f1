"""Shared fixtures: the repo's schema, loaded once, every built codec for
cross-codec tests, and paths to shared/."""

from __future__ import annotations

import shutil
import subprocess
import sys
from collections import Counter
from collections.abc import Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any

import pytest

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))  # conftest itself

from ob3dgen.schema.loader import load_schema  # noqa: E402
from ob3dgen.schema.model import Schema  # noqa: E402

if TYPE_CHECKING:
    from ob3d_conformance.properties import Codecs

SHARED = REPO.parent / "shared"
# shared/ sits beside the project on our machines but is not part of it: a clone
# on its own must pass, so tests of its files skip rather than fail.
requires_shared = pytest.mark.skipif(
    not SHARED.is_dir(), reason="../shared (spec, IFF samples, models) is not beside this clone"
)


# The suite's tiers, by module: `bash scripts/test.sh --fast` runs the modules of
# FAST alone (the inner loop, under three minutes on two cores); the rest are
# marked with what makes them long: building trees and packages with compilers
# (toolchain), a real browser (browser), or minutes of properties and sweeps (slow).
FAST = frozenset({
    "test_catalog", "test_convert", "test_docs_examples", "test_frozen", "test_generator", "test_gltf", "test_iff",
    "test_info", "test_ir", "test_plan", "test_preview", "test_python_codec", "test_revision_drill", "test_scene",
    "test_schema", "test_schema_diff", "test_show", "test_targets", "test_typed_values", "test_validate",
})  # fmt: skip
TIERS: dict[str, str] = {
    "test_accel": "toolchain", "test_c_codec": "toolchain", "test_cross_cpu": "toolchain",
    "test_extensions": "toolchain", "test_hostile_schema": "toolchain", "test_kaitai": "toolchain",
    "test_ossfuzz": "deep", "test_packaging": "toolchain", "test_rust_codec": "toolchain",
    "test_schema_corners": "toolchain", "test_second_schema": "toolchain", "test_third_schema": "toolchain",
    "test_ts_package": "toolchain", "test_drill": "toolchain", "test_blender": "toolchain",
    "test_docs": "browser", "test_inspect": "browser",
    "test_bench": "slow", "test_conformance": "slow", "test_hostile_tools": "slow",
    "test_json_reader": "slow", "test_agreement": "slow", "test_memory_bounds": "slow",
    "test_cli_io": "slow", "test_stream": "slow", "test_sweeps": "slow", "test_tool_memory": "slow",
    "test_view": "slow",
}  # fmt: skip


# Modules of minutes that run first, so that under -n 2 one worker runs them
# while the other takes the rest.  xdist's --dist loadfile would hand out the
# modules with the most tests first and so the one-test drill last, where it
# once ran alone for its five minutes at the end of the CI run; scripts/test.sh
# passes --no-loadscope-reorder and this order keeps xdist's otherwise.
FIRST = ("test_drill",)


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    for item in items:
        tier = TIERS.get(item.path.stem)
        if tier is not None:
            item.add_marker(getattr(pytest.mark, tier))
    counts = Counter(item.path for item in items)
    # FIRST, then the modules with the most tests (xdist's own order), then file order
    items.sort(key=lambda item: (item.path.stem not in FIRST, -counts[item.path]))


def pytest_sessionstart(session: pytest.Session) -> None:
    """A built program must be built from the schema in hand (it answers the
    schema's digest): the tests would test stale code.  Under CI, a codec the
    registry says is built must be: a build that failed once dropped its codec
    from every cross-codec test without a word."""
    import os

    from ob3dgen.paths import BUILD_DIR
    from ob3dgen.targets import BUILT, programs
    from ob3dtools.codecs import StaleBuild, check_built

    for program in programs(BUILD_DIR).values():
        if program.exists():
            try:
                check_built(program)
            except StaleBuild as exc:
                raise pytest.UsageError(str(exc)) from None
    if os.environ.get("CI") != "true":
        return
    missing = [c for c, p in programs(BUILD_DIR).items() if c in BUILT and not p.exists()]
    if missing:
        raise pytest.UsageError(f"CI=true, but these codecs are not built under {BUILD_DIR}: {', '.join(missing)}")


# the C and Rust codecs of a generated tree need their build tools
needs_build_tools = pytest.mark.skipif(
    shutil.which("cmake") is None or shutil.which("cargo") is None, reason="cmake and cargo build the C and Rust codecs"
)


def ob3d_cli(*args: str) -> subprocess.CompletedProcess[str]:
    """``ob3d ARGS`` of this checkout, its output captured."""
    return subprocess.run([sys.executable, "-m", "ob3dtools.cli", *args], capture_output=True, text=True, check=False)


def generated_tree(schema_path: Path, out: Path) -> Path:
    """A schema taken through check, generate and (where the tools are) build
    with the tree's own unit tests and examples, warnings as errors."""
    runs = [("schema", "check", str(schema_path)), ("generate", "--schema", str(schema_path), "--out", str(out))]
    if shutil.which("cmake") and shutil.which("cargo"):
        runs.append(("build", str(out), "--test"))
    for args in runs:
        done = ob3d_cli(*args)
        assert done.returncode == 0, (args, done.stderr[-3000:])
    return out


@pytest.fixture(scope="module")
def codecs() -> Iterator[Codecs]:
    """Every built codec behind the testee protocol, for one module's cross-codec tests."""
    from agreement import BUILT
    from ob3d_conformance.suite import close, our_codecs

    group = our_codecs(BUILT)
    yield group
    close(group)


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


# ---------------------------------------------------------------- walking a decoded model


def slots_of(node: Any) -> list[str]:
    """The slots of a model object, its bases' included (none for a value or a list)."""
    return [s for k in type(node).__mro__ for s in getattr(k, "__slots__", ())]


def places(node: Any) -> list[tuple[Any, str | int]]:
    """Every (container, slot or index) of a model, the document's own chunk list included."""
    found: list[tuple[Any, str | int]] = []
    if isinstance(node, list):
        for i, item in enumerate(node):
            found.append((node, i))
            found += places(item)
        return found
    for s in slots_of(node):
        value = getattr(node, s, None)
        if s != "warnings":
            found.append((node, s))
            found += places(value)
    return found
