# Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
# Copied from generator/ob3dgen/targets/python/runtime/_container.py.
"""The IFF container: its walk (the FORM header, every chunk header and the
one settings chunk, R27), the same for whole decoding and for streaming, and
the stream writer's framing (``FormWriter``).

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
import warnings
from abc import ABC, abstractmethod
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any, BinaryIO, Generic, NoReturn, TypeVar

from . import _messages as M
from ._runtime import ModelProblem, Ob3dError, Reader, fail_model, fail_with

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
        ident = bytes(buf[pos : pos + 4])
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


def seekable(dest: BinaryIO) -> bool:
    """Whether the writer can patch what it wrote to ``dest`` before."""
    try:
        dest.tell()
        return dest.seekable()
    except (OSError, AttributeError, io.UnsupportedOperation):
        return False


S = TypeVar("S")
C = TypeVar("C")


# ---------------------------------------------------------------- decoding files


@dataclass(frozen=True, slots=True)
class Tables(Generic[S, C]):
    """What a schema's codec gives the file walks below, for settings of type S and
    chunks of type C: its container, how its settings chunk is read (R27 step 3),
    its chunk decoders and those of its chunks of records by ID, each of the latter
    as (count size, least record size for R28, count name, record decoder), and the
    chunk that keeps an unknown or unreadable chunk's bytes verbatim; and the items
    streaming yields, the codec's own classes."""

    container: Container
    default_settings: S
    read_pref: Callable[[Any, int, int], tuple[S, C]]
    chunk_decoders: dict[bytes, Callable[[Reader, S], C]]
    record_decoders: dict[bytes, tuple[int, int, str, Callable[[Reader, S, int], Any]]]
    raw: Callable[[str, bytes], C]
    stream_chunk: Callable[..., Any]  # (index, id, offset, size, value, records, settings, form size)
    stream_record: Callable[[int, str, int, Any], Any]  # (chunk index, id, index, record)


def end_of_records(r: Reader, path: str) -> None:
    """A chunk's records end where its ckSize says (R13)."""
    if r.pos != r.end:
        fail_with(M.records_leftover(r.end - r.pos), r.pos, path)


def decode_file(t: Tables[S, C], buf: bytes, strict: bool) -> tuple[list[C], list[str]]:
    """Whole decoding (R27): the container, the settings chunk, then every chunk in
    file order; the chunks and the warnings. Not strict, a chunk whose content cannot
    be read is kept verbatim and named in a warning (said to ``warnings`` too), while
    framing and settings errors stay fatal."""
    heads, pref_index = walk(buf, t.container)
    settings, pref_chunk = t.default_settings, None
    if pref_index >= 0:
        _, body, size = heads[pref_index]
        settings, pref_chunk = t.read_pref(buf, body, size)
    chunks: list[C] = []
    notes: list[str] = []
    for index, (ident, body, size) in enumerate(heads):
        if index == pref_index:
            assert pref_chunk is not None
            chunks.append(pref_chunk)
            continue
        dec = t.chunk_decoders.get(ident)
        if dec is None:
            chunks.append(t.raw(ident.decode("latin-1"), buf[body : body + size]))
            continue
        try:
            chunks.append(dec(Reader(buf, body, body + size), settings))
        except Ob3dError as exc:
            if strict:
                raise
            note = f"chunk {index} ({describe(ident)}) kept verbatim: {exc}"
            notes.append(note)
            warnings.warn(note, stacklevel=3)
            chunks.append(t.raw(ident.decode("latin-1"), buf[body : body + size]))
    return chunks, notes


def stream_file(t: Tables[S, C], source: str | os.PathLike[str] | BinaryIO) -> Iterator[Any]:
    """Streaming decode: a record at a time, the file memory-mapped (a stream that
    cannot be, spooled first) and decoded pages given back as it goes; the checks and
    errors of strict decoding, in the same order. Its items are the codec's own
    StreamChunk and StreamRecord (``t`` makes them)."""
    with mapped(source) as buf:
        end = form_end(buf, t.container)
        pref_index, pref_body, pref_size = find_pref(buf, end, t.container)
        settings, pref_chunk = t.read_pref(buf, pref_body, pref_size) if pref_index >= 0 else (t.default_settings, None)
        form_size = end - 8
        released = 0
        make_record = t.stream_record  # once, not an attribute a record
        for index, (ident, body, size) in enumerate(headers(buf, end)):
            name = ident.decode("latin-1")
            entry = t.record_decoders.get(ident)
            if entry is None or index == pref_index:
                value: C | None
                if index == pref_index:
                    value = pref_chunk
                else:
                    dec = t.chunk_decoders.get(ident)
                    if dec is None:
                        value = t.raw(name, bytes(buf[body : body + size]))
                    else:
                        value = dec(Reader(buf, body, body + size), settings)
                yield t.stream_chunk(index, name, body - 8, size, value, 0, settings, form_size)
                continue
            count_size, min_size, count_name, decode_record = entry
            r = Reader(buf, body, body + size)
            path = f"/chunks/{name}"
            count = r.read_int(count_size, False, path + "/count")
            r.check_count(count, min_size, path, count_name)
            yield t.stream_chunk(index, name, body - 8, size, None, count, settings, form_size)
            for i in range(count):
                yield make_record(index, name, i, decode_record(r, settings, i))
                if r.pos - released > RELEASE_EVERY:
                    released = release(buf, released, r.pos)
            end_of_records(r, path)


# ---------------------------------------------------------------- the stream writer's framing

RecordEncoder = Callable[[bytearray, Any, S], None]
FLUSH_AT = 1 << 16  # bytes gathered before they go to the destination


class FormWriter(ABC, Generic[S]):
    """The stream writer's framing, for settings of type S: the FORM header,
    chunk headers and record counts, sizes and counts patched where they were
    not declared (or checked where they were), bytes gathered before they go
    to the destination.  The codec's Writer says how a chunk is encoded, what
    settings it makes, and which chunks hold records."""

    def __init__(self, dest: BinaryIO, form_size: int | None, settings: S, container: Container) -> None:
        self._origin: int | None = dest.tell() if seekable(dest) else None
        if form_size is None and self._origin is None:
            fail_model("/", M.writer_unseekable_form()[1])
        if form_size is not None and not 4 <= form_size <= 0xFFFFFFFF:
            fail_model("/", M.writer_form_size()[1])
        self._dest = dest
        self._form_size = form_size
        self._settings = settings
        self._buf = bytearray(container.form_id + _U32.pack(form_size or 0) + container.form_type)
        self._flushed = 0
        self._chunks = 0
        self._failed = False
        self._closed = False
        # the chunk of records being written: its encoder, header offset, declared count and size
        self._open: tuple[RecordEncoder[S], int, int | None, int | None] | None = None
        self._records = 0
        self._count_width = 4

    # what the codec's Writer says

    def _chunk_settings(self, chunk: Any, index: int) -> S:
        """The settings chunk ``index`` is written in, and every later one (R4)."""
        return self._settings

    @abstractmethod
    def _put_chunk(self, out: bytearray, chunk: Any, settings: S, index: int) -> None:
        """Append one framed chunk to out; BadModelError at /chunks/index."""

    @abstractmethod
    def _record_encoder(self, chunk_id: str) -> tuple[int, RecordEncoder[S]] | None:
        """The count width and record encoder of a chunk of records; None for any other ID."""

    # the framing

    @property
    def settings(self) -> S:
        return self._settings

    def _usable(self, in_records: bool) -> None:
        if self._failed or self._closed:
            fail_model("/", M.writer_failed()[1])
        if in_records and self._open is None:
            fail_model("/", M.writer_no_chunk()[1])
        if not in_records and self._open is not None:
            fail_model(f"/chunks/{self._chunks}", M.writer_chunk_open()[1])

    def _fail(self, path: str, message: str) -> NoReturn:
        self._failed = True
        fail_model(path, message)

    def _flush(self, threshold: int = FLUSH_AT) -> None:
        if len(self._buf) >= threshold and self._buf:
            self._dest.write(self._buf)
            self._flushed += len(self._buf)
            self._buf = bytearray()

    def _patch(self, at: int, value: int, width: int = 4) -> None:
        """Patch a big-endian value already written: a size, or a count of its schema width."""
        data = value.to_bytes(width, "big")
        if at >= self._flushed:
            self._buf[at - self._flushed : at - self._flushed + width] = data
            return
        assert self._origin is not None
        back = self._dest.tell()
        self._dest.seek(self._origin + at)
        self._dest.write(data)
        self._dest.seek(back)

    def chunk(self, chunk: Any) -> None:
        """A whole chunk of any kind."""
        self._usable(False)
        index = self._chunks
        self._settings = self._chunk_settings(chunk, index)
        self._put_chunk(self._buf, chunk, self._settings, index)
        self._chunks += 1
        self._flush()

    def begin(self, chunk_id: str, count: int | None = None, size: int | None = None) -> None:
        """Open a chunk of records: its count and ckSize, or None to patch them."""
        self._usable(False)
        path = f"/chunks/{self._chunks}"
        entry = self._record_encoder(chunk_id)
        if entry is None:
            fail_model(path, M.not_records()[1])
        if (count is None or size is None) and self._origin is None:
            fail_model(path, M.writer_unseekable_chunk()[1])
        width = entry[0]
        count_max = (1 << (8 * width)) - 1
        if size is not None and not 0 <= size <= 0xFFFFFFFF:
            fail_model(path, M.writer_size_beyond()[1])
        if count is not None and not 0 <= count <= count_max:
            fail_model(path, M.writer_count_beyond(count_max)[1])
        self._open = (entry[1], self._flushed + len(self._buf), count, size)
        self._count_width = width
        self._records = 0
        self._buf += chunk_id.encode("latin-1") + _U32.pack(size or 0) + (count or 0).to_bytes(width, "big")
        self._flush()

    def record(self, record: Any) -> None:
        """One record of the open chunk."""
        self._usable(True)
        assert self._open is not None
        encode_record, _, count, _ = self._open
        path = f"/chunks/{self._chunks}"
        if count is not None and self._records >= count:
            fail_model(path, M.writer_more_records(count)[1])
        count_max = (1 << (8 * self._count_width)) - 1
        if self._records == count_max:
            fail_model(path, M.writer_records_max(count_max)[1])
        start = len(self._buf)
        try:
            encode_record(self._buf, record, self._settings)
        except ModelProblem as p:
            del self._buf[start:]
            fail_model(f"{path}/records/{self._records}{p.path}", p.message)
        self._records += 1
        if len(self._buf) >= FLUSH_AT:
            self._flush()

    def end(self) -> None:
        """Close the chunk of records: declared values are checked, unknown ones patched."""
        self._usable(True)
        assert self._open is not None
        _, at, count, declared = self._open
        path = f"/chunks/{self._chunks}"
        size = self._flushed + len(self._buf) - at - 8
        if size > 0xFFFFFFFF:
            self._fail(path, M.chunk_too_big()[1])
        if declared is not None and size != declared:
            self._fail(path, M.writer_bytes_written(size, declared)[1])
        if count is not None and self._records != count:
            self._fail(path, M.writer_records_written(self._records, count)[1])
        if declared is None:
            self._patch(at + 4, size)
        if count is None:
            self._patch(at + 8, self._records, self._count_width)
        if size & 1:
            self._buf.append(0)
        self._open = None
        self._chunks += 1
        self._flush()

    def close(self) -> None:
        """Finish the FORM and write the last bytes; the destination stays open."""
        if self._closed:
            return
        self._usable(False)
        size = self._flushed + len(self._buf) - 8
        if size > 0xFFFFFFFF:
            self._fail("/chunks", M.form_too_big()[1])
        if self._form_size is not None and size != self._form_size:
            self._fail("/chunks", M.writer_form_written(size, self._form_size)[1])
        if self._form_size is None:
            self._patch(4, size)
        self._flush(0)
        self._closed = True
