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
    with splitting(dict(schema.words)):
        for target in targets:
            for rel, text in target.emit(schema).items():
                files[Path(target.name) / rel] = text
    return files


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
    """Build products that live beside generated sources but are not ours:
    caches, build folders, and the lock files cargo writes on every build."""
    build_dirs = {"__pycache__", "target", "build", ".mypy_cache", ".ruff_cache", "artifacts", "corpus", "coverage",
                  "node_modules", "dist"}  # npm's and tsc's, beside the TypeScript package
    # pip's setuptools leaves NAME.egg-info beside an installed project's sources
    egg_info = any(part.endswith(".egg-info") for part in rel.parts)
    # a compiled extension (the Python package's accelerator) is built in place
    extension = rel.suffix in (".so", ".pyd") or rel.name.endswith(".partial")
    # lock files cargo and npm write on every build, and the tarball npm pack leaves
    made = rel.name in ("Cargo.lock", "package-lock.json") or rel.suffix == ".tgz"
    return any(part in build_dirs for part in rel.parts) or made or egg_info or extension
