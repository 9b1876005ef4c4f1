"""``ob3d build DIR``: build what needs building in a tree that ``ob3d
generate --out DIR`` wrote, for any schema: each registered target with a
builder (targets/registry.py), its program under DIR/build/<target>/.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from pathlib import Path

from . import registry
from .tools import Missing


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
    into: Path | None = None,
    sanitized: bool = False,
    skip_missing: bool = False,
) -> dict[str, Path]:
    """Build the targets of ``tree`` that need building (``only`` these, when
    named; with ``tests`` build and run their own unit tests too), each under
    ``into``/<target> (``tree``/build by default), and with ``sanitized`` the
    sanitized copy of those that have one in <target>-asan (with ``skip_missing``,
    a target whose tools are not installed is said and passed over); the programs
    made, by target name.  ``say`` hears a line as each target starts and ends, since a
    whole build takes minutes.  Raises RuntimeError with the tool's own output when
    a build or a test fails, or when a target named is not in the tree."""
    out = tree / "build" if into is None else into
    made: dict[str, Path] = {}
    if not any((tree / name).is_dir() for name in buildable()):
        raise RuntimeError(f"nothing to build in {tree}: it holds no target folder ob3d generate --out writes")
    for name in only:
        if not (tree / name).is_dir():
            raise RuntimeError(f"{tree} has no {name}/: ob3d generate --out {tree} writes it")
    for t in registry.TARGETS:
        program = t.program_in(out)
        if t.builder is None or not (tree / t.name).is_dir() or (only and t.name not in only):
            continue
        say(f"{t.name}: building{' and testing' if tests else ''} {tree / t.name} ...")
        started = time.monotonic()
        try:
            t.builder(tree / t.name, out / t.name, strict, tests)
        except Missing as exc:
            if not skip_missing:
                raise
            say(f"{t.name}: not built: {exc}")
            continue
        took = f"{time.monotonic() - started:.1f} s"
        if program is not None:  # the Python target builds only its accelerator, in place
            made[t.name] = program
        say(f"{t.name}: {program if program is not None else 'built in place'} ({took})")
        if sanitized and t.sanitized_builder is not None:
            started = time.monotonic()
            t.sanitized_builder(tree / t.name, out / f"{t.name}-asan")
            say(f"{t.name}: sanitized, {out / f'{t.name}-asan'} ({time.monotonic() - started:.1f} s)")
    return made
