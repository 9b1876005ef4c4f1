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
from ob3dgen.paths import BUILD_DIR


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

    def _run(self, args: list[str], data: bytes, suffix: str) -> subprocess.CompletedProcess[bytes]:
        if not self.program.exists():
            raise FileNotFoundError(f"{self.program} is not built (scripts/setup.sh builds it in a checkout)")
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
