"""The IFF container walk: the FORM header, every chunk header and the one
settings chunk (R27), the same for whole decoding and for streaming.

Hand-written and format-agnostic: what the schema decides of its container
(the FORM's ID and type, the settings chunk's ID) comes in a ``Container``;
the messages are the catalog's (``_messages``), as in every codec.
"""

from __future__ import annotations

import contextlib
import io
import mmap
import os
import shutil
import struct
import tempfile
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any, BinaryIO

from . import _messages as M
from ._runtime import fail_with

_U32 = struct.Struct(">I")
RELEASE_EVERY = 16 << 20  # streaming gives back decoded pages every 16 MiB

Head = tuple[bytes, int, int]
"""A chunk header met by the walk: (ID, body offset, ckSize)."""


@dataclass(frozen=True, slots=True)
class Container:
    """What the schema says of its container."""

    form_id: bytes
    form_type: bytes
    pref_id: bytes
    pref_path: str  # the settings chunk's schema path, for the error of a second one


def describe(ident: bytes) -> str:
    """An ID for messages: its text when printable, else its hex.

    >>> describe(b"VERT"), describe(b"\\x00AB\\xff")
    ('VERT', '0x004142ff')
    """
    if all(0x20 <= b <= 0x7E for b in ident):
        return ident.decode("ascii")
    return "0x" + ident.hex()


def form_end(buf: Any, c: Container) -> int:
    """R27 step 1: the FORM header; the offset where the FORM ends."""
    size_in = len(buf)
    if size_in < 12:
        fail_with(M.form_short(size_in), 0, "/container")
    if buf[0:4] != c.form_id:
        kind = describe(buf[0:4])
        if buf[0:4] in (b"LIST", b"CAT ", b"FOR4"):  # the other IFF-85 groups name their type too
            kind += " " + describe(buf[8:12])
        fail_with(M.form_not_iff(kind), 0, "/container")
    form_size: int = _U32.unpack_from(buf, 4)[0]
    if form_size < 4:
        fail_with(M.form_size_small(form_size), 4, "/container")
    if buf[8:12] != c.form_type:
        fail_with(M.form_other_type(describe(buf[8:12])), 8, "/container")
    end = 8 + form_size
    if size_in < end:
        fail_with(M.form_size_past(form_size, end - size_in), 4, "/container")
    if size_in > end:
        fail_with(M.form_trailing(size_in - end), end, "/container")
    return end


def headers(buf: Any, end: int) -> Iterator[Head]:
    """R27 step 2, one chunk header at a time."""
    pos = 12
    while pos < end:
        if end - pos < 8:
            fail_with(M.chunk_stray(end - pos), pos, "/container")
        ident = bytes(buf[pos:pos + 4])
        size = _U32.unpack_from(buf, pos + 4)[0]
        body = pos + 8
        if size > end - body:
            fail_with(M.chunk_size_past(describe(ident), size), pos + 4, "/container")
        nxt = body + size
        if size & 1:
            if nxt >= end:
                fail_with(M.chunk_pad_missing(describe(ident)), nxt, "/container")
            nxt += 1
        yield ident, body, size
        pos = nxt


def walk(buf: Any, c: Container) -> tuple[list[Head], int]:
    """R27 steps 1 and 2: every chunk header, and the settings chunk's index (-1: none)."""
    heads: list[Head] = []
    pref_index = -1
    for head in headers(buf, form_end(buf, c)):
        if head[0] == c.pref_id:
            if pref_index >= 0:
                fail_with(M.pref_second(), head[1] - 8, c.pref_path)
            pref_index = len(heads)
        heads.append(head)
    return heads, pref_index


def find_pref(buf: Any, end: int, c: Container) -> tuple[int, int, int]:
    """R27 step 2 without keeping the headers (so streaming memory does not
    grow with the number of chunks): (index, body, size) of the one
    settings chunk, or index -1."""
    found = (-1, 0, 0)
    released = 0
    for index, (ident, body, size) in enumerate(headers(buf, end)):
        if ident == c.pref_id:
            if found[0] >= 0:
                fail_with(M.pref_second(), body - 8, c.pref_path)
            found = (index, body, size)
        if body - released > RELEASE_EVERY:
            released = release(buf, released, body)
    return found


@contextlib.contextmanager
def mapped(source: str | os.PathLike[str] | BinaryIO) -> Iterator[Any]:
    """A file's bytes, memory-mapped; a stream that cannot be is first spooled to a temporary file."""
    with contextlib.ExitStack() as stack:
        if isinstance(source, (str, os.PathLike)):
            f: BinaryIO = stack.enter_context(open(source, "rb"))
        else:
            f = source
        try:
            fd = f.fileno()
            f.seek(0, os.SEEK_END)
            seekable = True
        except (OSError, AttributeError, io.UnsupportedOperation):
            seekable = False
        if not seekable:
            spool = stack.enter_context(tempfile.TemporaryFile())
            shutil.copyfileobj(f, spool, 1 << 20)
            spool.flush()
            f, fd = spool, spool.fileno()
        if os.fstat(fd).st_size == 0:
            yield b""
            return
        mapping = stack.enter_context(mmap.mmap(fd, 0, access=mmap.ACCESS_READ))
        yield mapping


def release(buf: Any, start: int, upto: int) -> int:
    """Give back the pages of ``buf`` before ``upto`` (the kernel reads them again if asked)."""
    page = mmap.PAGESIZE
    end = upto // page * page
    if isinstance(buf, mmap.mmap) and end > start and hasattr(mmap, "MADV_DONTNEED"):
        buf.madvise(mmap.MADV_DONTNEED, start, end - start)
    return max(start, end)
