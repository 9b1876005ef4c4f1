"""The codecs behind ``ob3d decode`` and ``ob3d encode``, one interface each.

Each answers in OB3D-JSON text, or with the ``category at offset: message``
line of its error, so the CLI and the conformance runner treat them alike.
"""

from __future__ import annotations

from typing import Protocol


class Codec(Protocol):
    name: str

    def decode(self, data: bytes, lenient: bool = False) -> tuple[bool, str]:
        """(True, OB3D-JSON) or (False, error line)."""
        ...

    def encode(self, text: str) -> tuple[bool, bytes, str]:
        """(True, file bytes, "") or (False, b"", error line)."""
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

    def encode(self, text: str) -> tuple[bool, bytes, str]:
        import ob3d

        try:
            return True, ob3d.encode(ob3d.from_json(text)), ""
        except ob3d.Ob3dError as exc:
            return False, b"", str(exc)


def codec(name: str) -> Codec:
    if name == "python":
        return PythonCodec()
    raise ValueError(f"no codec {name!r}")
