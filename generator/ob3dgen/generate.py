"""Run the emitters and keep generated/ in step with the schema.

Each target's emitter turns the model into ``{relative path: text}``; this
module writes only files whose content changed (so build tools do not
rebuild needlessly) and, for ``--check``, lists every stale, missing or
unexpected file without touching any.
"""

from __future__ import annotations

import fnmatch
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from ob3dgen.codegen.naming import splitting
from ob3dgen.schema.model import Schema

from .targets import TARGETS
from .targets.target import Emitter


@dataclass(frozen=True)
class Drift:
    path: Path
    problem: str  # "stale", "missing" or "unexpected"

    def __str__(self) -> str:
        return f"{self.problem}: {self.path}"


def emitters() -> list[Emitter]:
    """Every registered target's emitter, in registry order."""
    return [t.make_emitter() for t in TARGETS]


def exporters() -> list[Emitter]:
    """The descriptions for other tools (exports/: Kaitai Struct), written beside
    the codecs but not codecs themselves."""
    from .exports import EXPORTS

    return [e() for e in EXPORTS]


def render(schema: Schema, targets: Iterable[Emitter]) -> dict[Path, str]:
    files: dict[Path, str] = {}
    records = {t.name: t for t in TARGETS}
    with splitting(dict(schema.words)):
        for target in targets:
            for rel, text in target.emit(schema).items():
                files[Path(target.name) / rel] = text
            record = records.get(target.name)
            if record is not None and record.ignores:
                files[Path(target.name) / ".gitignore"] = gitignore(record.ignores)
    return files


def gitignore(patterns: tuple[str, ...]) -> str:
    """A tree's .gitignore: what its build and tools leave in it (its target's record)."""
    head = "# What building and testing this tree leaves in it; ob3d generate writes this file.\n"
    return head + "".join(f"{p}\n" for p in patterns)


def ignored_by(pattern: str, rel: PurePosixPath) -> bool:
    """Whether a path inside a tree is one .gitignore's ``pattern`` ignores: a
    pattern without an inner slash names a file or folder at any depth, one with
    a slash a path from the tree's top; a trailing slash, folders only (so what
    they hold).

    >>> [ignored_by("target/", PurePosixPath(p)) for p in ("target/x.rlib", "fuzz/target/y", "target")]
    [True, True, False]
    >>> [ignored_by("ob3d/_accel*.so", PurePosixPath(p)) for p in ("ob3d/_accel.abi3.so", "x/ob3d/_accel.so")]
    [True, False]
    """
    folder = pattern.endswith("/")
    pattern = pattern.rstrip("/")
    parts = rel.parts[:-1] if folder else rel.parts  # a folder pattern never names the file itself
    if "/" not in pattern:
        return any(fnmatch.fnmatchcase(part, pattern) for part in parts)
    depth = pattern.count("/") + 1
    return len(parts) >= depth and fnmatch.fnmatchcase("/".join(rel.parts[:depth]), pattern)


MANIFEST = Path(".ob3d-manifest")  # beside the targets' folders: what ob3d generate wrote there


@dataclass
class Written:
    """What write() did: files written, files it had written before and a target no longer
    makes (removed), and files under a target's folder it never wrote (left as they are)."""

    written: list[Path]
    removed: list[Path]
    left: list[Path]


def _manifest_entries(out: Path) -> set[Path]:
    """The files the manifest under ``out`` says ob3d generate wrote there (none without one);
    an entry that would lead outside ``out`` is no entry."""
    try:
        text = (out / MANIFEST).read_text(encoding="utf-8")
    except OSError:
        return set()
    entries = (Path(line) for line in text.splitlines() if line and not line.startswith("#"))
    return {e for e in entries if not e.is_absolute() and ".." not in e.parts}


def manifest_text(files: dict[Path, str], before: set[Path]) -> str:
    """The manifest after writing ``files``: theirs, and the earlier entries (``before``) of
    targets not rendered now."""
    roots = {rel.parts[0] for rel in files}
    kept = {e for e in before if e.parts[0] not in roots}
    lines = sorted(p.as_posix() for p in {*files, *kept})
    head = "# Files ob3d generate wrote here, one a line: it removes only these when a target no longer makes one.\n"
    return head + "".join(f"{line}\n" for line in lines)


def write(files: dict[Path, str], out: Path) -> Written:
    """Write changed files under ``out``; remove those it wrote before that a target no longer makes."""
    done = Written([], [], [])
    before = _manifest_entries(out)
    for rel, text in sorted({**files, MANIFEST: manifest_text(files, before)}.items()):
        dest = out / rel
        if dest.exists() and dest.read_text(encoding="utf-8") == text:
            continue
        dest.parent.mkdir(parents=True, exist_ok=True)
        dest.write_text(text, encoding="utf-8")
        if rel != MANIFEST:
            done.written.append(rel)
    for stray in _existing(out, files):
        if stray in before:
            (out / stray).unlink()
            done.removed.append(stray)
        else:
            done.left.append(stray)
    return done


def check(files: dict[Path, str], out: Path) -> list[Drift]:
    drift: list[Drift] = []
    for rel, text in sorted({**files, MANIFEST: manifest_text(files, _manifest_entries(out))}.items()):
        dest = out / rel
        if not dest.exists():
            drift.append(Drift(rel, "missing"))
        elif dest.read_text(encoding="utf-8") != text:
            drift.append(Drift(rel, "stale"))
    drift.extend(Drift(p, "unexpected") for p in _existing(out, files))
    return drift


def _existing(out: Path, files: dict[Path, str]) -> list[Path]:
    """Files under the targets' folders that the emitters did not make."""
    roots = {rel.parts[0] for rel in files}
    extra: list[Path] = []
    for root in sorted(roots):
        base = out / root
        if not base.is_dir():
            continue
        for path in sorted(base.rglob("*")):
            rel = path.relative_to(out)
            if path.is_file() and rel not in files and not _ignored(rel):
                extra.append(rel)
    return extra


def _ignored(rel: Path) -> bool:
    """What ob3d generate --check never calls unexpected: caches any Python or
    build tool leaves anywhere, and what a target's record says its build and
    tools leave in its tree (``Target.ignores``)."""
    anywhere = {"__pycache__", ".mypy_cache", ".ruff_cache", "build"}
    if any(part in anywhere for part in rel.parts):
        return True
    record = next((t for t in TARGETS if t.name == rel.parts[0]), None)
    inside = PurePosixPath(*rel.parts[1:])
    return record is not None and any(ignored_by(p, inside) for p in record.ignores)
