"""The scene's geometry as the schema's errata define it, with values worked out
by hand: a node places a point at origin + sum(size[i] * p[i] * axes[i]) (R33),
a clone draws its source's own polygons in its own place (R35), a material
part's polygons are its owner's (R34)."""

from __future__ import annotations

import math

import pytest
from ob3dtools.scene.scene import Material, Node, Placement, Scene, apply, inverse, multiply

# axes of a quarter turn about Z: X goes to +Y, Y to -X
QUARTER = ((0.0, 1.0, 0.0), (-1.0, 0.0, 0.0), (0.0, 0.0, 1.0))


def test_a_point_is_placed_by_origin_axes_and_sizes() -> None:
    p = Placement(origin=(10.0, 0.0, 0.0), axes=QUARTER, size=(2.0, 3.0, 1.0))
    # (1, 1, 1): 10 + 2*1*(0,1,0) + 3*1*(-1,0,0) + 1*1*(0,0,1) = (7, 2, 1)
    assert apply(p.matrix(), (1.0, 1.0, 1.0)) == (7.0, 2.0, 1.0)


def test_parents_place_their_children() -> None:
    scene = Scene(nodes=[Node("root", None, Placement(origin=(0.0, 0.0, 5.0))),
                         Node("child", 0, Placement(origin=(1.0, 0.0, 0.0), axes=QUARTER))])  # fmt: skip
    scene.add_vertex((1.0, 0.0, 0.0), 1)
    scene.add_vertex((1.0, 0.0, 0.0), None)  # a vertex of no node stands in the world
    # child: (1,0,0) + 1*(0,1,0) = (1,1,0); root: + (0,0,5)
    assert scene.world_positions() == [(1.0, 1.0, 5.0), (1.0, 0.0, 0.0)]


@pytest.mark.parametrize(
    "trs",
    [((1.0, 2.0, 3.0), (0.0, 0.0, math.sqrt(0.5), math.sqrt(0.5)), (2.0, 2.0, 2.0)),
     ((0.0, 0.0, 0.0), (0.5, 0.5, 0.5, 0.5), (1.0, 3.0, 0.25))],
)  # fmt: skip
def test_a_glTF_rotation_and_scale_survive_as_axes_and_sizes(trs: tuple) -> None:  # type: ignore[type-arg]
    t, q, s = trs
    back = Placement.of_trs(t, q, s).trs()
    assert back is not None
    assert all(math.isclose(a, b, abs_tol=1e-12) for a, b in zip(back[0] + back[1] + back[2], t + q + s, strict=True))


def test_any_affine_matrix_is_a_placement() -> None:
    """A sheared matrix has axes that are normalised but not orthogonal: still exact (R33), not a TRS."""
    m = [2.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 3.0, 0.0, 4.0, 5.0, 6.0, 1.0]
    p = Placement.of_matrix(m)
    assert p.size == (2.0, math.sqrt(2.0), 3.0) and p.axes[1] == (1 / math.sqrt(2.0), 1 / math.sqrt(2.0), 0.0)
    assert all(math.isclose(a, b, abs_tol=1e-12) for a, b in zip(p.matrix(), m, strict=True))
    assert p.trs() is None
    inv = inverse(m)
    assert inv is not None
    assert all(math.isclose(a, b, abs_tol=1e-12) for a, b in zip(multiply(inv, m), Placement().matrix(), strict=True))


def test_a_clone_draws_its_sources_own_polygons_in_its_own_place() -> None:
    scene = Scene(nodes=[Node("source", None, Placement(origin=(1.0, 0.0, 0.0))),
                         Node(None, 0, material=0),  # a material part of the source
                         Node("copy", None, Placement(origin=(0.0, 10.0, 0.0)), clone=0)],
                  materials=[Material("m")])  # fmt: skip
    for p in ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)):
        scene.add_vertex(p, 0)
    scene.faces = [([0, 1, 2], 0), ([2, 1, 0], 1)]
    drawn = list(scene.world_faces())
    assert drawn[0] == ([(1.0, 0.0, 0.0), (2.0, 0.0, 0.0), (1.0, 1.0, 0.0)], 0)
    # the copy: the source's vertices at the copy's origin, the part's polygon too
    assert drawn[2:] == [([(0.0, 10.0, 0.0), (1.0, 10.0, 0.0), (0.0, 11.0, 0.0)], 2),
                         ([(0.0, 11.0, 0.0), (1.0, 10.0, 0.0), (0.0, 10.0, 0.0)], 2)]  # fmt: skip
    assert scene.material_of(1) == 0 and scene.material_of(0) is None and scene.owner(1) == 0
