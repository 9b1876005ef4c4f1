"""The codecs behind ``ob3d decode`` and ``ob3d encode``, one interface each.

Each answers in OB3D-JSON text, or with the ``category at offset: message``
line of its error, so the CLI and the conformance runner treat them alike.
"""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path
from typing import Protocol

from ob3dgen import targets
from ob3dgen.paths import BUILD_DIR, DEFAULT_SCHEMA
from ob3dgen.schema.digest import digest


class StaleBuild(RuntimeError):
    """A program built from another schema than the one in hand: its answers
    would test stale code (docs/revisions.md)."""


_checked: dict[tuple[Path, float], str] = {}


def built_digest(program: Path) -> str:
    """The schema digest a built program answers on its `--version` line (cached
    while the program file is unchanged)."""
    key = (program, program.stat().st_mtime)
    if key not in _checked:
        done = subprocess.run([str(program), "--version"], capture_output=True, text=True, check=False, timeout=60)
        said = [line.split()[-1] for line in done.stdout.splitlines() if line.startswith("schema digest ")]
        _checked[key] = said[0] if said else "(none)"
    return _checked[key]


def check_built(program: Path, schema: Path = DEFAULT_SCHEMA) -> None:
    """Refuse, in one line, a program that is missing or was built from another schema."""
    if not program.exists():
        raise FileNotFoundError(f"{program} is not built (scripts/setup.sh builds it in a checkout)")
    want, got = digest([schema.read_text(encoding="utf-8")]), built_digest(program)
    if got != want:
        raise StaleBuild(
            f"{program} was built from schema digest {got}, not {want} ({schema.name} in hand): "
            "run `ob3d generate` and scripts/setup.sh (or `ob3d build`) again"
        )


class Codec(Protocol):
    name: str

    def decode(self, data: bytes, lenient: bool = False) -> tuple[bool, str]:
        """(True, OB3D-JSON) or (False, error line)."""
        ...

    def encode(self, text: str | bytes) -> tuple[bool, bytes, str]:
        """(True, file bytes, "") or (False, b"", error line); a str is read as its UTF-8 bytes."""
        ...


class PythonCodec:
    """The generated pure-Python codec (generated/python/ob3d)."""

    name = "python"

    def decode(self, data: bytes, lenient: bool = False) -> tuple[bool, str]:
        import ob3d

        try:
            return True, ob3d.to_json(ob3d.decode(data, strict=not lenient))
        except ob3d.Ob3dError as exc:
            return False, str(exc)

    def encode(self, text: str | bytes) -> tuple[bool, bytes, str]:
        import ob3d

        try:
            return True, ob3d.encode(ob3d.from_json(text)), ""
        except ob3d.Ob3dError as exc:
            return False, b"", str(exc)


class BinaryCodec:
    """A codec behind a command-line program with the ``decode FILE`` /
    ``encode FILE.json -o -`` interface (the C and Rust CLIs)."""

    def __init__(self, name: str, program: Path) -> None:
        self.name = name
        self.program = program
        self._checked = False

    def _run(self, args: list[str], data: bytes, suffix: str) -> subprocess.CompletedProcess[bytes]:
        if not self._checked:  # once: the schema read and hashed, the program asked, per codec
            check_built(self.program)
            self._checked = True
        with tempfile.NamedTemporaryFile(suffix=suffix) as f:
            f.write(data)
            f.flush()
            return subprocess.run([str(self.program), *args[:1], f.name, *args[1:]], capture_output=True, check=False)

    def decode(self, data: bytes, lenient: bool = False) -> tuple[bool, str]:
        done = self._run(["decode", *(["--lenient"] if lenient else [])], data, ".ob3d")
        if done.returncode == 0:
            return True, done.stdout.decode("ascii")
        return False, done.stderr.decode("utf-8", "replace").strip()

    def encode(self, text: str | bytes) -> tuple[bool, bytes, str]:
        data = text.encode("utf-8", "surrogatepass") if isinstance(text, str) else text
        done = self._run(["encode", "-o", "-"], data, ".json")
        if done.returncode == 0:
            return True, done.stdout, ""
        return False, b"", done.stderr.decode("utf-8", "replace").strip()


PROGRAMS = targets.programs(BUILD_DIR)
NAMES = targets.NAMES


def codec(name: str) -> Codec:
    if name == "python":
        return PythonCodec()
    if name in PROGRAMS:
        return BinaryCodec(name, PROGRAMS[name])
    raise ValueError(f"no codec {name!r}")
