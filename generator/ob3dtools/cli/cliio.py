"""Files as the command line meets them, alike in all three CLIs
(docs/cli.md): ``-`` is standard input or output; a file that cannot be read
or written is one ``io-error at PATH: cannot read: <the system's words>``
line and exit 2; an output file appears only when the command succeeds.

Exit codes: 0 done, 1 the input is not a valid file or document, 2 a usage
or I/O error.
"""

from __future__ import annotations

import contextlib
import io
import os
import stat
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any, BinaryIO

EXIT_OK = 0
EXIT_INVALID = 1
EXIT_USAGE = 2


class CliIoError(Exception):
    """A read or write the operating system refused; ``str`` is the CLI's line."""

    def __init__(self, path: str, verb: str, exc: OSError) -> None:
        self.path = path
        words = os.strerror(exc.errno) if exc.errno else str(exc)
        super().__init__(f"io-error at {path}: cannot {verb}: {words}")


def read_input(path: str) -> bytes:
    """The bytes of a file, or of standard input for ``-``."""
    try:
        if path == "-":
            return sys.stdin.buffer.read()
        with open(path, "rb") as f:
            return f.read()
    except OSError as exc:
        raise CliIoError(path, "read", exc) from None


class StdoutError(OSError):
    """A write to standard output the system refused (main() gives its line)."""


class _StdoutRaw(io.RawIOBase):
    """File descriptor 1, whose write errors are StdoutError, so that the CLI tells
    a failed standard output from every other OSError however much was buffered."""

    def __init__(self, fd: int) -> None:
        self._fd = fd

    def writable(self) -> bool:
        return True

    def fileno(self) -> int:
        return self._fd

    def isatty(self) -> bool:
        return os.isatty(self._fd)

    def write(self, data: Any) -> int:
        try:
            return os.write(self._fd, data)
        except OSError as exc:
            raise StdoutError(exc.errno, exc.strerror) from None


@contextlib.contextmanager
def guarded_stdout() -> Iterator[None]:
    """Standard output, for the body, through _StdoutRaw (when it is the process's own:
    a test's captured one is left as it is); flushed before it is given back."""
    if sys.stdout is not sys.__stdout__ or sys.stdout is None:
        yield
        return
    before = sys.stdout
    before.flush()
    sys.stdout = io.TextIOWrapper(io.BufferedWriter(_StdoutRaw(before.fileno())), encoding=before.encoding,
                                  errors=before.errors, line_buffering=before.line_buffering)  # fmt: skip
    try:
        yield
        sys.stdout.flush()
    finally:
        guarded, sys.stdout = sys.stdout, before
        with contextlib.suppress(OSError):
            guarded.flush()  # what a failure left: it goes nowhere, and says nothing more
        guarded.detach()


class _Output:
    """A file being written, whose OS errors name it (a read error elsewhere
    in the same command must not be reported as a write error)."""

    def __init__(self, f: BinaryIO, path: str) -> None:
        self._f = f
        self._path = path

    def _call(self, name: str, *args: int | bytes) -> int:
        try:
            return int(getattr(self._f, name)(*args) or 0)
        except OSError as exc:
            raise CliIoError(self._path, "write", exc) from None

    def write(self, data: bytes) -> int:
        return self._call("write", data)

    # seek and tell are asked of a pipe to learn that it cannot seek: their errors stay OSError
    def seek(self, offset: int, whence: int = 0) -> int:
        return self._f.seek(offset, whence)

    def tell(self) -> int:
        return self._f.tell()

    def seekable(self) -> bool:
        return self._f.seekable()

    def flush(self) -> None:
        self._call("flush")


def _mode_for(target: Path) -> int:
    try:
        return target.stat().st_mode & 0o7777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def _written_through(path: str) -> bool:
    """Whether ``path`` is to be opened and written as it is rather than replaced: a
    device (/dev/null, /dev/full, a terminal), a FIFO or a socket, or a file with
    other names (hard links), as cp, gzip and curl -o do; replacing those would
    make a new regular file in their place."""
    try:
        st = os.stat(path)
    except OSError:
        return False  # not there (or a link to nothing): made new
    return not stat.S_ISREG(st.st_mode) or st.st_nlink > 1


@contextlib.contextmanager
def output(path: str) -> Iterator[BinaryIO]:
    """Standard output for ``-``; otherwise a temporary file beside ``path``
    that replaces it only if the body finishes, so that a failed command
    leaves no partial file (and an existing file untouched). A symbolic link
    stays a link: the file it names is what is replaced. What is not a
    regular file of one name is written through (_written_through)."""
    if path == "-":
        out = _Output(sys.stdout.buffer, path)
        yield out  # type: ignore[misc]
        out.flush()
        return
    if _written_through(path):
        try:
            f = open(path, "wb")  # closed below, its errors named as the output's
        except OSError as exc:
            raise CliIoError(path, "write", exc) from None
        out = _Output(f, path)
        try:
            yield out  # type: ignore[misc]
            out.flush()
        finally:
            try:
                f.close()
            except OSError as exc:
                raise CliIoError(path, "write", exc) from None
        return
    target = Path(os.path.realpath(path)) if os.path.islink(path) else Path(path)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".part", dir=target.parent)
        # mkstemp makes the file private; the result gets the mode a plain open would
        # give it (or keeps the mode of the file it replaces)
        os.fchmod(fd, _mode_for(target))
    except OSError as exc:
        raise CliIoError(path, "write", exc) from None
    try:
        with os.fdopen(fd, "wb") as f:
            out = _Output(f, path)
            yield out  # type: ignore[misc]
            out.flush()
        try:
            os.replace(tmp, target)
        except OSError as exc:
            raise CliIoError(path, "write", exc) from None
    finally:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
