"""Build OB3D bytes by hand, straight from the spec's structs.

Tests compute expected files with these helpers, never with the codec under
test: big-endian integers (R1, R5), IFF chunks with their pad (R1), tags as
ULONG value plus fields (R2).
"""

from __future__ import annotations

import struct


def u8(*v: int) -> bytes:
    return struct.pack(f">{len(v)}B", *v)


def u16(*v: int) -> bytes:
    return struct.pack(f">{len(v)}H", *v)


def i16(*v: int) -> bytes:
    return struct.pack(f">{len(v)}h", *v)


def u32(*v: int) -> bytes:
    return struct.pack(f">{len(v)}I", *v)


def f32(*v: float) -> bytes:
    return struct.pack(f">{len(v)}f", *v)


def f64(*v: float) -> bytes:
    return struct.pack(f">{len(v)}d", *v)


def text(s: str | bytes) -> bytes:
    """``UWORD len; UBYTE text[len]``: names, CHARSTRINGs (R8, R9)."""
    b = s.encode("latin-1") if isinstance(s, str) else s
    return u16(len(b)) + b


def chunk(cid: bytes, body: bytes) -> bytes:
    return cid + u32(len(body)) + body + (b"\0" if len(body) % 2 else b"")


def form(*chunks: bytes, form_type: bytes = b"OB3D") -> bytes:
    body = form_type + b"".join(chunks)
    return b"FORM" + u32(len(body)) + body


def pref(*lines: str) -> bytes:
    data = "".join(line + "\n" for line in lines).encode("latin-1")
    return chunk(b"PREF", u16(len(lines)) + u32(len(data)) + data)


def tag(value: int, data: bytes = b"") -> bytes:
    return u32(value) + data


def record(*tags: bytes) -> bytes:
    """A tag-based record: ``ULONG numtags`` then the tags."""
    return u32(len(tags)) + b"".join(tags)


def counted(cid: bytes, *records: bytes) -> bytes:
    """A chunk of ``ULONG count`` then records (all but PREF and BACK)."""
    return chunk(cid, u32(len(records)) + b"".join(records))
