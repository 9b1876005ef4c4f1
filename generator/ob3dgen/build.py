"""``ob3d build DIR``: build what needs building in a tree that ``ob3d
generate --out DIR`` wrote, for any schema: each registered target with a
builder (targets/registry.py), its program under DIR/build/<target>/.
"""

from __future__ import annotations

from pathlib import Path

from . import targets


def programs(tree: Path) -> dict[str, Path]:
    """The command-line programs of a generated tree, by target name."""
    return targets.programs(tree / "build")


def build(tree: Path, strict: bool = True, tests: bool = False) -> dict[str, Path]:
    """Build the targets of ``tree`` that need building (and with ``tests``
    build and run their own unit tests); the programs made, by target name.
    Raises RuntimeError with the tool's own output when a build or a test fails."""
    made: dict[str, Path] = {}
    for t in targets.TARGETS:
        program = t.program_in(tree / "build")
        if t.builder is None or not (tree / t.name).is_dir():
            continue
        t.builder(tree / t.name, tree / "build" / t.name, strict, tests)
        if program is not None:  # the Python target builds only its accelerator, in place
            made[t.name] = program
    return made
