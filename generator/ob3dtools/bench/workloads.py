"""Benchmark workloads, generated deterministically (same size, same bytes).

mesh N: PREF, one HIER object, N VERT records each holding one position
tag, and 2N PRIM triangles each holding one point-list tag: the common case
of a polygon model.  rich N: keyframed HIER records, ATTR records with a
colour-size tag, TXTR textures, IEEEDOUBLE coordinates and CHARSTRING times,
so that the other paths are measured too.  Tag values are written as the
numbers the spec prints, as a test file would.

The bytes are written here with struct from the spec's structs, not by a
codec under test.
"""

from __future__ import annotations

import os
import struct
from collections.abc import Iterator
from pathlib import Path


def _chunk(cid: bytes, body: bytes) -> bytes:
    return cid + struct.pack(">I", len(body)) + body + (b"\0" if len(body) % 2 else b"")


def _pref(*lines: str) -> bytes:
    text = "".join(line + "\n" for line in lines).encode("ascii")
    return _chunk(b"PREF", struct.pack(">HI", len(lines), len(text)) + text)


def _form(*chunks: bytes) -> bytes:
    body = b"OB3D" + b"".join(chunks)
    return b"FORM" + struct.pack(">I", len(body)) + body


def _hier_object() -> bytes:
    name = b"mesh"
    rec = struct.pack(">I", 2) + struct.pack(">IH", 0x00000000, len(name)) + name + struct.pack(">II", 0x00040000, 2)
    return _chunk(b"HIER", struct.pack(">I", 1) + rec)


_ONE_POSITION = struct.Struct(">II3f")  # numtags 1, the position tag, x y z
_TRIANGLE = struct.Struct(">IIIIII")  # numtags 1, the point-list tag, 3 points
_BLOCK = 1 << 16  # records per piece


def mesh_pieces(n: int) -> Iterator[bytes]:
    """The mesh file of ``mesh(n)`` in pieces, so that files too large to
    hold (the 10M-vertex streaming workload) can be written as they are made."""
    side = max(1, int(n**0.5))
    pref, hier = _pref("COORFLOAT=IEEESINGLE"), _hier_object()
    vert_body = 4 + n * _ONE_POSITION.size
    prim_body = 4 + 2 * n * _TRIANGLE.size
    form_body = 4 + len(pref) + len(hier) + 8 + vert_body + vert_body % 2 + 8 + prim_body + prim_body % 2
    yield b"FORM" + struct.pack(">I", form_body) + b"OB3D" + pref + hier
    yield b"VERT" + struct.pack(">II", vert_body, n)
    for start in range(0, n, _BLOCK):
        piece = bytearray()
        for i in range(start, min(n, start + _BLOCK)):
            piece += _ONE_POSITION.pack(1, 0x00010000, float(i % side), float(i // side), 0.0)
        yield bytes(piece)
    yield b"PRIM" + struct.pack(">II", prim_body, 2 * n)
    for start in range(0, n, _BLOCK):
        piece = bytearray()
        for i in range(start, min(n, start + _BLOCK)):
            a, b, c, d = i, (i + 1) % n, (i + side) % n, (i + side + 1) % n
            piece += _TRIANGLE.pack(1, 0x00030000, 3, a, b, c)
            piece += _TRIANGLE.pack(1, 0x00030000, 3, b, d, c)
        yield bytes(piece)


def mesh(n: int) -> bytes:
    """N vertices on a grid, 2 triangles per vertex (indices wrap around)."""
    return b"".join(mesh_pieces(n))


def write_mesh(directory: Path, n: int) -> Path:
    """``mesh(n)`` written to a file piece by piece (kept when already there)."""
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / f"mesh-{n}.ob3d"
    expected = 8 + int.from_bytes(next(mesh_pieces(n))[4:8], "big")  # the FORM header says
    if path.exists() and path.stat().st_size == expected:
        return path
    # a name of this process's own, so that two test workers making the same
    # file at once each rename a whole one into place
    partial = path.with_suffix(f".{os.getpid()}.tmp")
    with open(partial, "wb") as f:
        for piece in mesh_pieces(n):
            f.write(piece)
    partial.replace(path)
    return path


def rich(n: int) -> bytes:
    """Keyframes in CHARSTRING times, doubles for coordinates, ATTR and TXTR."""
    hier = bytearray(struct.pack(">I", n))
    for i in range(n):
        t0, t1 = str(i / 25).encode(), str(i / 25 + 0.04).encode()
        tags = [
            struct.pack(">I", 0x00000004) + struct.pack(">H", len(t0)) + t0,
            struct.pack(">I", 0x00040007) + struct.pack(">3d", i, i * 0.5, -i),
            struct.pack(">I", 0x00000006) + struct.pack(">I", 2),
            struct.pack(">I", 0x00000004) + struct.pack(">H", len(t1)) + t1,
            struct.pack(">I", 0x00040007) + struct.pack(">3d", i + 1, i * 0.5, -i),
            struct.pack(">I", 0x0004000A) + struct.pack(">3f", 10.0, 20.0, 30.0),
        ]
        hier += struct.pack(">I", len(tags)) + b"".join(tags)
    attr = bytearray(struct.pack(">I", n))
    for i in range(n):
        tags = [
            struct.pack(">IH", 0x00080000, 4),
            struct.pack(">I", 0x00080001) + bytes([i % 256, 128, 64, 255]),
            struct.pack(">I", 0x00080006) + bytes([200]),
        ]
        attr += struct.pack(">I", len(tags)) + b"".join(tags)
    txtr = bytearray(struct.pack(">I", n))
    for i in range(n):
        name = f"tex{i}".encode()
        tags = [
            struct.pack(">IH", 0x00090002, 2),
            struct.pack(">I", 0x00090003) + struct.pack(">4d", 0, 0, 1, 1),
            struct.pack(">I", 0x00091001) + struct.pack(">4I", 0, 1, 2, 3),
        ]
        txtr += struct.pack(">H", len(name)) + name + struct.pack(">I", len(tags)) + b"".join(tags)
    return _form(
        _pref("COORFLOAT=IEEEDOUBLE", "TIMEFLOAT=CHARSTRING", "ATTFLOAT=UBYTE", "ATTBASE=255"),
        _chunk(b"HIER", bytes(hier)),
        _chunk(b"ATTR", bytes(attr)),
        _chunk(b"TXTR", bytes(txtr)),
    )


def write(directory: Path, name: str, data: bytes) -> Path:
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / name
    if not path.exists() or path.stat().st_size != len(data) or path.read_bytes() != data:
        partial = path.with_suffix(f".{os.getpid()}.tmp")
        partial.write_bytes(data)
        partial.replace(path)
    return path
