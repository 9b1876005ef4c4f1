"""What the registry holds of a target: one record, made in the target's own
folder (``targets/<name>/__init__.py``)."""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

if TYPE_CHECKING:
    from ob3dgen.schema.model import Schema


class Emitter(Protocol):
    """What renders one target (or export) from a schema: ``targets/<name>/emitter.py``'s
    ``EMITTER``. Here, beside the record, so that neither it nor generate.py imports the other."""

    name: str

    def emit(self, schema: Schema) -> dict[str, str]:
        """Files of this target, keyed by path relative to generated/<name>/."""
        ...

# The commands of the CLI contract (docs/cli.md): a program serving one of
# these answers it as every other target does, byte for byte.
CONTRACT = ("decode", "encode", "stream", "restream", "serve", "bench")
# Commands only some programs have: `view` checks a file through the
# zero-copy view against whole decode (docs/view.md), and is a bench op.
OPTIONAL = ("view",)


@dataclass(frozen=True)
class Target:
    name: str  # its folder here (targets/<name>/), under generated/, and the --codec value
    language: str
    keywords: frozenset[str]  # its language's reserved words (its naming policy escapes them)
    program: str | None  # its CLI, relative to a tree's build directory; None: runs in-process
    # (source dir, build dir, strict, tests): build, and with tests build and run the
    # tree's own unit tests and examples; None: nothing to build
    builder: Callable[[Path, Path, bool, bool], None] | None
    serves: tuple[str, ...]
    # How its code calls a message of the catalog, as a regular expression over
    # the message's identifier ({id}, {ID} upper-cased, {camel}), and the prefix
    # of a phrase's constant: tests/compiler/test_catalog.py holds every target to the
    # catalog by them (a target never spells a message's words itself).
    catalog_call: str
    phrase_prefix: str
    # Its templates of the tree's own unit tests, which pin the words the codec
    # gives (as tests may), so the catalog check passes over them.
    test_templates: frozenset[str] = frozenset()
    # What its build and its tools leave inside its generated tree, in
    # .gitignore's spelling (a pattern without an inner slash matches at any
    # depth; one ending in a slash, folders only): written to the tree's own
    # .gitignore, and never called an unexpected file by ob3d generate --check.
    ignores: tuple[str, ...] = ()
    # (source dir, build dir): a second build, with the language's sanitizers, of what
    # the toolkit's own tests run under them (``ob3d build --sanitized`` makes it, in
    # <build dir>-asan); None: the target has none
    sanitized_builder: Callable[[Path, Path], None] | None = None

    def make_emitter(self) -> Emitter:
        """Its emitter: the one class of ``targets/<name>/emitter.py`` named ``EMITTER``
        there (imported only when generating, so listing targets stays cheap)."""
        module = importlib.import_module(f"{__package__}.{self.name}.emitter")
        made: Emitter = module.EMITTER()
        return made

    def program_in(self, build_dir: Path) -> Path | None:
        """Where ``ob3d build`` puts this target's program under ``build_dir``."""
        return build_dir / self.program if self.program else None
