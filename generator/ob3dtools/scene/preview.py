"""`ob3d preview FILE -o OUT.png`: a flat-shaded picture of a file's polygons.

For people who would rather look than read. The polygons and vertices are
read where the schema's roles put them (obj.py); each polygon is cut into a
fan of triangles, lit by one light from the viewer's upper left and drawn
farthest first (the painter's order, so that a triangle costs one slice of
pixels a row, never a Python step a pixel), in an orthographic view that fits
the model to the picture. The PNG is written by hand (zlib and CRC from the standard
library), so the toolkit needs no imaging package.
"""

from __future__ import annotations

import math
import struct
import zlib
from collections.abc import Sequence

from .scene import Scene

Vec = tuple[float, float, float]

# yaw (about the vertical axis) and pitch (about the horizontal), in degrees
VIEWS = {"front": (0.0, 0.0), "back": (180.0, 0.0), "left": (90.0, 0.0), "right": (-90.0, 0.0),
         "top": (0.0, 90.0), "bottom": (0.0, -90.0), "iso": (-35.0, 30.0)}  # fmt: skip
BACKGROUND = (245, 245, 242)
BASE = (70.0, 130.0, 200.0)  # the colour of a polygon without a material, before shading
SIZES = range(16, 4097)  # the picture's sides, in pixels: 4096 x 4096 is 48 MiB of rows


def _rotate(p: Vec, yaw: float, pitch: float) -> Vec:
    cy, sy, cp, sp = math.cos(yaw), math.sin(yaw), math.cos(pitch), math.sin(pitch)
    x, y, z = p
    x, z = cy * x + sy * z, -sy * x + cy * z  # yaw about y
    y, z = cp * y - sp * z, sp * y + cp * z  # pitch about x
    return x, y, z


def render(scene: Scene, width: int = 512, height: int = 512, view: str = "iso") -> list[bytearray]:
    """Rows of RGB pixels: every polygon drawn where the hierarchy places it (R33, clones R35)."""
    yaw, pitch = (math.radians(a) for a in VIEWS[view])
    positions: list[Vec] = []
    faces: list[list[int]] = []
    colours: list[tuple[float, float, float]] = []
    for corners, material in scene.drawn():
        faces.append(list(range(len(positions), len(positions) + len(corners))))
        positions += corners
        colours.append(_colour(scene, material))
    finite = [p for p in positions if all(math.isfinite(c) for c in p)]
    rows = [bytearray(BACKGROUND * width) for _ in range(height)]
    if not finite or not faces:
        return rows
    centre = tuple((min(p[i] for p in finite) + max(p[i] for p in finite)) / 2 for i in range(3))
    moved = [_rotate((p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]), yaw, pitch) for p in positions]
    extent = max((max(abs(c) for c in p[:2]) for p in moved if all(map(math.isfinite, p))), default=1.0) or 1.0
    scale = 0.45 * min(width, height) / extent
    screen = [(width / 2 + p[0] * scale, height / 2 - p[1] * scale, p[2]) for p in moved]
    light = _normalised((-0.4, 0.6, 0.7))
    triangles: list[tuple[float, int, list[Vec], bytes]] = []
    for points, base in zip(faces, colours, strict=True):
        if len(points) < 3 or any(not 0 <= k < len(moved) for k in points):
            continue
        normal = _normalised(_cross(_sub(moved[points[1]], moved[points[0]]), _sub(moved[points[2]], moved[points[0]])))
        shade = 0.25 + 0.75 * abs(sum(a * b for a, b in zip(normal, light, strict=True)))
        colour = bytes(min(255, int(c * shade + 30 * shade)) for c in base)
        for k in range(1, len(points) - 1):  # a fan from the first vertex
            tri = [screen[points[0]], screen[points[k]], screen[points[k + 1]]]
            depth = (tri[0][2] + tri[1][2] + tri[2][2]) / 3
            if math.isfinite(depth):
                triangles.append((depth, len(triangles), tri, colour))
    triangles.sort(key=lambda t: (t[0], t[1]))  # the viewer looks down -z: the least z is farthest
    for _, _, tri, colour in triangles:
        _triangle(rows, tri, colour)
    return rows


def _sub(a: Vec, b: Vec) -> Vec:
    return a[0] - b[0], a[1] - b[1], a[2] - b[2]


def _cross(a: Vec, b: Vec) -> Vec:
    return a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]


def _normalised(v: Vec) -> Vec:
    n = math.sqrt(sum(c * c for c in v))
    return (v[0] / n, v[1] / n, v[2] / n) if n > 0 else (0.0, 0.0, 1.0)


def _colour(scene: Scene, material: int | None) -> tuple[float, float, float]:
    """A material's diffuse colour (R34) on the 0..255 scale, or the default."""
    diffuse = scene.materials[material].diffuse if material is not None else None
    if diffuse is None or not all(math.isfinite(c) for c in diffuse):
        return BASE
    r, g, b = (max(0.0, min(1.0, c)) * 225.0 for c in diffuse)  # room for the highlight's +30
    return (r, g, b)


def _triangle(rows: list[bytearray], tri: Sequence[Vec], colour: bytes) -> None:
    """Fill the pixels whose centres lie in the triangle, a row's run at a time."""
    (x0, y0, _), (x1, y1, _), (x2, y2, _) = tri
    area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
    if not math.isfinite(area) or abs(area) < 1e-12:
        return
    height, width = len(rows), len(rows[0]) // 3
    edges = ((x0, y0, x1, y1), (x1, y1, x2, y2), (x2, y2, x0, y0))
    top, bottom = max(math.ceil(min(y0, y1, y2) - 0.5), 0), min(math.floor(max(y0, y1, y2) - 0.5), height - 1)
    for y in range(top, bottom + 1):
        py = y + 0.5
        crossings = [ax + (bx - ax) * (py - ay) / (by - ay) for ax, ay, bx, by in edges
                     if min(ay, by) <= py <= max(ay, by) and ay != by]  # fmt: skip
        if not crossings:
            continue
        left = max(math.ceil(min(crossings) - 0.5), 0)
        right = min(math.floor(max(crossings) - 0.5), width - 1)
        if left <= right:
            rows[y][3 * left : 3 * right + 3] = colour * (right - left + 1)


def png(rows: list[bytearray]) -> bytes:
    """An 8-bit RGB PNG of the rows (each row filtered with type 0, None)."""

    def chunk(kind: bytes, body: bytes) -> bytes:
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))

    height, width = len(rows), len(rows[0]) // 3
    raw = b"".join(b"\0" + bytes(r) for r in rows)
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
