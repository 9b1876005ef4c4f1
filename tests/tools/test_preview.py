"""`ob3d preview`: the PNG it writes is read back by this test's own PNG reader
(signature, chunk CRCs, IHDR, zlib, filter bytes), and what it shows is
where the geometry says it is."""

from __future__ import annotations

import struct
import subprocess
import zlib
from pathlib import Path

import pytest
from conftest import REPO
from ob3dtools.scene.preview import BACKGROUND, png, render
from ob3dtools.scene.scene import Scene as Mesh

MODELS = REPO.parent / "shared" / "models"


def read_png(data: bytes) -> tuple[int, int, list[bytes]]:
    """Width, height and RGB rows of an 8-bit RGB PNG with unfiltered rows."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, header = 8, b"", b""
    while pos < len(data):
        (n,) = struct.unpack_from(">I", data, pos)
        kind, body = data[pos + 4 : pos + 8], data[pos + 8 : pos + 8 + n]
        assert struct.unpack_from(">I", data, pos + 8 + n)[0] == zlib.crc32(kind + body), kind
        if kind == b"IHDR":
            header = body
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    width, height, bits, colour = struct.unpack(">IIBB", header[:10])
    assert (bits, colour) == (8, 2)
    raw = zlib.decompress(idat)
    stride = 1 + 3 * width
    assert len(raw) == stride * height
    rows = [raw[i * stride : (i + 1) * stride] for i in range(height)]
    assert all(r[0] == 0 for r in rows)
    return width, height, [r[1:] for r in rows]


def pixel(rows: list[bytes], x: int, y: int) -> tuple[int, ...]:
    return tuple(rows[y][3 * x : 3 * x + 3])


def test_a_square_seen_from_the_front_fills_the_middle() -> None:
    """A unit square in the z = 0 plane, facing the viewer: the centre is
    drawn, the corners of the picture are background, the square spans 90%."""
    square = Mesh(positions=[(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)], faces=[([0, 1, 2, 3], None)])
    width, height, rows = read_png(png(render(square, 100, 100, "front")))
    assert (width, height) == (100, 100)
    assert pixel(rows, 50, 50) != BACKGROUND
    for x, y in ((0, 0), (99, 0), (0, 99), (99, 99)):
        assert pixel(rows, x, y) == BACKGROUND
    covered = sum(pixel(rows, x, 50) != BACKGROUND for x in range(100))
    assert 86 <= covered <= 92  # 0.45 of the picture each side of the middle


def test_the_nearer_face_hides_the_farther() -> None:
    """Two squares one behind the other, the nearer one smaller: its edge
    shows where the shading changes, in the middle of the picture."""
    far = [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1)]
    near = [(-0.5, -0.5, 0.5), (0.5, -0.5, 0.5), (0.5, 0.5, 0.2), (-0.5, 0.5, 0.2)]  # tilted: shaded otherwise
    mesh = Mesh(positions=far + near, faces=[([0, 1, 2, 3], None), ([4, 5, 6, 7], None)])
    _, _, rows = read_png(png(render(mesh, 100, 100, "front")))
    assert pixel(rows, 50, 50) != pixel(rows, 10, 50)  # the near square, over the far one
    assert pixel(rows, 10, 50) != BACKGROUND


@pytest.mark.skipif(not MODELS.is_dir(), reason="../shared/models is not beside the checkout")
def test_a_real_model_is_drawn(tmp_path: Path) -> None:
    ob3d_file = tmp_path / "spot.ob3d"
    subprocess.run(["ob3d", "convert", str(MODELS / "spot" / "spot_quadrangulated.obj"), str(ob3d_file)],
                   check=True, capture_output=True)  # fmt: skip
    out = tmp_path / "spot.png"
    done = subprocess.run(["ob3d", "preview", str(ob3d_file), "-o", str(out), "--size", "128"], capture_output=True)
    assert done.returncode == 0, done.stderr
    width, height, rows = read_png(out.read_bytes())
    drawn = sum(pixel(rows, x, y) != BACKGROUND for y in range(height) for x in range(width))
    assert (width, height) == (128, 128) and 0.1 < drawn / (width * height) < 0.9
    shades = {pixel(rows, x, y) for y in range(height) for x in range(width)} - {BACKGROUND}
    assert len(shades) > 20  # flat shading: one tone per facing, many facings


def test_a_file_without_polygons_writes_nothing(tmp_path: Path) -> None:
    path = REPO / "conformance" / "corpus" / "valid" / "tag-hier-type.ob3d"
    out = tmp_path / "x.png"
    done = subprocess.run(["ob3d", "preview", str(path), "-o", str(out)], capture_output=True, text=True)
    assert done.returncode == 1 and not out.exists() and "no polygons" in done.stderr


def test_the_hierarchy_places_what_is_drawn() -> None:
    """Two triangles, one placed by its node (origin (3, 0, 0), axes a quarter turn about Z,
    R33): the picture is the one of the same triangles with the placement worked out by hand."""
    from ob3dtools.scene.scene import Node, Placement

    quarter = ((0.0, 1.0, 0.0), (-1.0, 0.0, 0.0), (0.0, 0.0, 1.0))
    placed = Mesh(nodes=[Node("n", None, Placement((3.0, 0.0, 0.0), quarter))])
    for p in ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)):
        placed.add_vertex(p, 0)
    for p in ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)):
        placed.add_vertex(p)
    placed.faces = [([0, 1, 2], 0), ([3, 4, 5], None)]
    by_hand = Mesh()
    for p in ((3.0, 0.0, 0.0), (3.0, 1.0, 0.0), (2.0, 0.0, 0.0), (0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)):
        by_hand.add_vertex(p)
    by_hand.faces = [([0, 1, 2], None), ([3, 4, 5], None)]
    unplaced = Mesh(positions=by_hand.positions[3:] * 2, faces=[([0, 1, 2], None), ([3, 4, 5], None)])
    assert render(placed, 64, 64, "front") == render(by_hand, 64, 64, "front")
    assert render(placed, 64, 64, "front") != render(unplaced, 64, 64, "front")


def test_a_polygon_is_drawn_in_its_materials_diffuse_colour() -> None:
    """A red attribute (diffuse 1 0 0) on the polygon's node (R34): the middle pixel is red."""
    from ob3dtools.scene.scene import Material, Node

    scene = Mesh(nodes=[Node("n", None, material=0)], materials=[Material("red", diffuse=(1.0, 0.0, 0.0))])
    for p in ((-1.0, -1.0, 0.0), (1.0, -1.0, 0.0), (1.0, 1.0, 0.0), (-1.0, 1.0, 0.0)):
        scene.add_vertex(p)
    scene.faces = [([0, 1, 2, 3], 0)]
    r, g, b = render(scene, 32, 32, "front")[16][48:51]
    assert r > 150 and g < 60 and b < 60, (r, g, b)
