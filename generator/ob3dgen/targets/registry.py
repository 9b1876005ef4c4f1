"""The target registry: the one list of generated codecs, read by everything
that needs it (generate, build, the CLI, conformance, fuzzing, sweeps, the
benchmark and the tests).  A target is a folder, ``targets/<name>/``,
holding everything that target knows: its record (``__init__.py``), its
emitter, naming policy, message rendering, builder, templates and runtime.
Adding one means that folder and a line here; docs/architecture.md lists
the files.

A target's record says what it is, never how it is spelled: its emitter is
imported only when generating (so that listing the targets imports no
emitter), the build is a function of the tree, and ``serves`` is the
command-line contract its program answers (docs/cli.md, docs/conformance.md).
"""

from __future__ import annotations

from pathlib import Path

from . import c, python, rust, ts
from .target import CONTRACT, Target

__all__ = ["ALL_KEYWORDS", "BUILT", "CONTRACT", "NAMES", "TARGETS", "Target", "codec_list", "programs", "target"]

# In the order they are generated, listed and compared.
TARGETS: tuple[Target, ...] = (python.TARGET, c.TARGET, rust.TARGET, ts.TARGET)

NAMES: tuple[str, ...] = tuple(t.name for t in TARGETS)
# A name the generator makes up for every target at once (a catalog message's
# parameters) must avoid each language's keywords.
ALL_KEYWORDS: frozenset[str] = frozenset().union(*(t.keywords for t in TARGETS))
BUILT: tuple[str, ...] = tuple(t.name for t in TARGETS if t.program)


def target(name: str) -> Target:
    for t in TARGETS:
        if t.name == name:
            return t
    raise KeyError(f"no target {name!r}: the targets are {', '.join(NAMES)}")


def programs(build_dir: Path) -> dict[str, Path]:
    """The command-line programs of the built targets under ``build_dir``."""
    return {t.name: build_dir / t.program for t in TARGETS if t.program}


def codec_list(spec: str) -> tuple[str, ...]:
    """A ``--codec`` value as target names: ``all``, or names joined by commas.

    >>> codec_list("all")
    ('python', 'c', 'rust', 'ts')
    >>> codec_list("rust,c")
    ('rust', 'c')
    """
    if spec == "all":
        return NAMES
    names = tuple(n for n in spec.split(",") if n)
    for n in names:
        target(n)
    return names
