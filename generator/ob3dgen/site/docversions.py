"""The schema's version where the checkout's prose names it (README.md, docs/,
and the codec pin of pyproject.toml).

A new schema version is a new release of every codec (docs/extensions.md), and
the prose says which: the package version, the shared library's name, what
``--version`` prints.  ``ob3d generate`` rewrites each such mention from the
schema, and ``ob3d generate --check`` calls a stale one stale, as it does the
key tables of docs/ob3d-json.md.  Each rule is one line of prose; a rule the
docs no longer match is a test failure (tests/site/test_docs.py), so a rewording
cannot leave a number behind unnoticed.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from pathlib import Path

from ob3dgen.schema.model import Schema

V = r"\d+\.\d+"  # a schema version: revision and errata level

# (what it finds, what it writes) for each way the prose names a version
RULES: tuple[tuple[re.Pattern[str], Callable[[Schema], str]], ...] = (
    (re.compile(rf"\b{V}\.0 is schema {V}\b"), lambda s: f"{s.info.version}.0 is schema {s.info.version}"),
    (re.compile(r"\brevision \d+, errata level \d+\b"),
     lambda s: f"revision {s.info.revision}, errata level {s.info.errata_level}"),
    (re.compile(rf"\blibob3d\.so\.{V}\b"), lambda s: f"libob3d.so.{s.info.version}"),
    (re.compile(rf"`ob3d-c {V}\.0 \(schema \w+ {V}\)`"),
     lambda s: f"`ob3d-c {s.info.version}.0 (schema {s.info.name} {s.info.version})`"),
    (re.compile(rf"`{V}` is revision \d+ with \d+ errata"),
     lambda s: f"`{s.info.version}` is revision {s.info.revision} with {s.info.errata_level} errata"),
    (re.compile(rf"\({V}\.0 for {V}\)"), lambda s: f"({s.info.version}.0 for {s.info.version})"),
    # the Blender extension's zip and its wheels' versions (docs/blender.md)
    (re.compile(rf"\bio_scene_ob3d-{V}\.0\.zip\b"), lambda s: f"io_scene_ob3d-{s.info.version}.0.zip"),
    (re.compile(rf"`{V}\.0\+g1234\.\.\.`"), lambda s: f"`{s.info.version}.0+g1234...`"),
    # the toolkit's pin of the codec (pyproject.toml): from this schema version to the next revision
    (re.compile(rf'"ob3d>={V}\.0,<\d+"'), lambda s: f'"ob3d>={s.info.version}.0,<{s.info.revision + 1}"'),
)
# what the schema holds, where the README counts it: no version in them, but stale all the same
FACTS: tuple[tuple[re.Pattern[str], Callable[[Schema], str]], ...] = (
    (re.compile(r"\b\d+ chunks, \d+ tags\b"), lambda s: f"{len(s.chunks)} chunks, {len(s.tags)} tags"),
    (re.compile(r"\berrata R1\.\.R\d+\b"), lambda s: f"errata R1..{s.errata[-1].id}"),
)


def stamped(text: str, schema: Schema) -> str:
    """``text`` with every version mention a rule finds written from ``schema``."""
    for pattern, write in (*RULES, *FACTS):
        text = pattern.sub(write(schema).replace("\\", "\\\\"), text)  # a backslash would start a group reference
    return text


def mentions(text: str) -> int:
    """How many mentions of the version (or of what the schema holds) the rules find in ``text``."""
    return sum(len(pattern.findall(text)) for pattern, _ in (*RULES, *FACTS))


def prose(root: Path) -> list[Path]:
    """The checkout's files that name the schema's version: README.md,
    docs/*.md, and pyproject.toml (the toolkit's pin of the codec)."""
    named = [root / "README.md", *sorted((root / "docs").glob("*.md")), root / "pyproject.toml"]
    return [p for p in named if p.is_file()]
