"""``ob3d build DIR``: build what needs building in a tree that ``ob3d
generate --out DIR`` wrote, for any schema: each registered target with a
builder (targets/registry.py), its program under DIR/build/<target>/.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from pathlib import Path

from . import registry


def programs(tree: Path) -> dict[str, Path]:
    """The command-line programs of a generated tree, by target name."""
    return registry.programs(tree / "build")


def buildable() -> tuple[str, ...]:
    """The targets with a builder, in the registry's order."""
    return tuple(t.name for t in registry.TARGETS if t.builder is not None)


def build(
    tree: Path,
    strict: bool = True,
    tests: bool = False,
    only: Sequence[str] = (),
    say: Callable[[str], None] = lambda line: None,
) -> dict[str, Path]:
    """Build the targets of ``tree`` that need building (``only`` these, when
    named; with ``tests`` build and run their own unit tests too); the programs
    made, by target name.  ``say`` hears a line as each target starts and ends,
    since a whole build takes minutes.  Raises RuntimeError with the tool's own
    output when a build or a test fails, or when a target named is not in the tree."""
    made: dict[str, Path] = {}
    if not any((tree / name).is_dir() for name in buildable()):
        raise RuntimeError(f"nothing to build in {tree}: it holds no target folder ob3d generate --out writes")
    for name in only:
        if not (tree / name).is_dir():
            raise RuntimeError(f"{tree} has no {name}/: ob3d generate --out {tree} writes it")
    for t in registry.TARGETS:
        program = t.program_in(tree / "build")
        if t.builder is None or not (tree / t.name).is_dir() or (only and t.name not in only):
            continue
        say(f"{t.name}: building{' and testing' if tests else ''} {tree / t.name} ...")
        started = time.monotonic()
        t.builder(tree / t.name, tree / "build" / t.name, strict, tests)
        took = f"{time.monotonic() - started:.1f} s"
        if program is not None:  # the Python target builds only its accelerator, in place
            made[t.name] = program
        say(f"{t.name}: {program if program is not None else 'built in place'} ({took})")
    return made
