"""Files that an input names beside itself: a glTF's external buffers, an
OBJ's material libraries.

A model file comes from anyone, so what it names is read by one rule
(docs/convert.md): a relative path that stays inside the input's own folder
(after ``..`` and symbolic links are followed), naming a regular file (never
a device, FIFO or socket, which could hang or never end), read no further
than a limit said up front. Anything else is refused before it is opened,
with a reason that names what the input asked for and nothing of what is
there.
"""

from __future__ import annotations

import os
import re
import stat
from pathlib import Path, PurePosixPath, PureWindowsPath
from urllib.parse import unquote_to_bytes

# a URI scheme (RFC 3986 3.1); one letter and a colon is a Windows drive, refused as absolute below
_SCHEME = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]+:")


class SideFileError(Exception):
    """Why a named file was not read; ``str`` is the reason, for the caller's line."""


def uri_path(uri: str) -> str:
    """The file name a relative glTF URI stands for: percent-decoded (RFC 3986),
    as UTF-8. Raises SideFileError for a URI with a scheme, or one whose
    decoded bytes are not UTF-8."""
    if _SCHEME.match(uri):
        raise SideFileError(f"{uri[:40]!r} has a URI scheme: only data: URIs and relative file names are read")
    try:
        return unquote_to_bytes(uri).decode("utf-8")
    except UnicodeDecodeError:
        raise SideFileError(f"{uri[:40]!r} decodes to bytes that are not UTF-8") from None


def read_beside(folder: Path, name: str, limit: int) -> bytes:
    """The first ``limit`` bytes at most of the file ``name`` inside ``folder``.

    Raises SideFileError when ``name`` is empty, holds a NUL, is absolute,
    leads outside ``folder`` (by ``..`` or a link), is not a regular file,
    or cannot be read (the system's words)."""
    if not name:
        raise SideFileError("an empty file name")
    if "\0" in name:
        raise SideFileError("a file name with a NUL byte")
    if PurePosixPath(name).is_absolute() or PureWindowsPath(name).anchor:
        raise SideFileError(f"{name!r} is an absolute path: only files in the input's folder are read")
    base = os.path.realpath(folder)
    target = os.path.realpath(os.path.join(base, name))
    if os.path.commonpath([base, target]) != base or target == base:
        raise SideFileError(f"{name!r} leads outside the input's folder: not read")
    try:
        # O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused just below
        fd = os.open(target, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except OSError as exc:
        raise SideFileError(f"cannot read {name!r}: {exc.strerror}") from None
    try:
        mode = os.fstat(fd).st_mode
        if not stat.S_ISREG(mode):
            raise SideFileError(f"{name!r} is not a regular file: not read")
        os.set_blocking(fd, True)
        pieces, left = [], limit
        while left > 0:
            piece = os.read(fd, min(left, 1 << 20))
            if not piece:
                break
            pieces.append(piece)
            left -= len(piece)
        return b"".join(pieces)
    except OSError as exc:
        raise SideFileError(f"cannot read {name!r}: {exc.strerror}") from None
    finally:
        os.close(fd)
