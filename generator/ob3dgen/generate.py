"""Run the emitters and keep generated/ in step with the schema.

Each target's emitter turns the model into ``{relative path: text}``; this
module writes only files whose content changed (so build tools do not
rebuild needlessly) and, for ``--check``, lists every stale, missing or
unexpected file without touching any.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

from .model import Schema
from .naming import splitting


class Emitter(Protocol):
    name: str

    def emit(self, schema: Schema) -> dict[str, str]:
        """Files of this target, keyed by path relative to generated/<name>/."""
        ...


@dataclass(frozen=True)
class Drift:
    path: Path
    problem: str  # "stale", "missing" or "unexpected"

    def __str__(self) -> str:
        return f"{self.problem}: {self.path}"


def emitters() -> list[Emitter]:
    """Every registered target's emitter, in registry order."""
    from .targets import TARGETS

    return [t.make_emitter() for t in TARGETS]


def exporters() -> list[Emitter]:
    """The descriptions for other tools (exports/: Kaitai Struct), written beside
    the codecs but not codecs themselves."""
    from .exports import EXPORTS

    return [e() for e in EXPORTS]


def render(schema: Schema, targets: Iterable[Emitter]) -> dict[Path, str]:
    files: dict[Path, str] = {}
    with splitting(dict(schema.words)):
        for target in targets:
            for rel, text in target.emit(schema).items():
                files[Path(target.name) / rel] = text
    return files


def write(files: dict[Path, str], out: Path) -> list[Path]:
    """Write changed files under ``out``; remove files a target no longer makes."""
    changed: list[Path] = []
    for rel, text in sorted(files.items()):
        dest = out / rel
        if dest.exists() and dest.read_text(encoding="utf-8") == text:
            continue
        dest.parent.mkdir(parents=True, exist_ok=True)
        dest.write_text(text, encoding="utf-8")
        changed.append(rel)
    for stray in _existing(out, files):
        (out / stray).unlink()
        changed.append(stray)
    return changed


def check(files: dict[Path, str], out: Path) -> list[Drift]:
    drift: list[Drift] = []
    for rel, text in sorted(files.items()):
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
    """Build products that live beside generated sources but are not ours:
    caches, build folders, and the lock files cargo writes on every build."""
    build_dirs = {"__pycache__", "target", "build", ".mypy_cache", ".ruff_cache", "artifacts", "corpus", "coverage"}
    # pip's setuptools leaves NAME.egg-info beside an installed project's sources
    egg_info = any(part.endswith(".egg-info") for part in rel.parts)
    # a compiled extension (the Python package's accelerator) is built in place
    extension = rel.suffix in (".so", ".pyd") or rel.name.endswith(".partial")
    return any(part in build_dirs for part in rel.parts) or rel.name == "Cargo.lock" or egg_info or extension
