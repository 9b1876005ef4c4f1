"""The 3-D scene the converters and the preview share: vertices, polygons,
hierarchy nodes with their placements, materials, cameras and keyframes,
independent of any file format.

OBJ and glTF are read into it and written from it (obj.py, gltf.py), and it
is mapped onto OB3D through the schema's roles (sceneio.py). The geometry
helpers here follow the readings the schema records: a node places what
stands in it by origin, axes and sizes (R33), a clone draws another node's
own polygons in its own place (R35), a material part is a node's polygons
in another material (R34).
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field

Vec = tuple[float, float, float]
Matrix = list[float]  # 4x4, column-major (as glTF writes it)
IDENTITY: Matrix = [1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0]
UNIT_AXES: tuple[Vec, Vec, Vec] = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


@dataclass(frozen=True)
class Placement:
    """Where a node's space is in its parent's (R33): a point p of the node is
    ``origin + sum(size[i] * p[i] * axes[i])`` there."""

    origin: Vec = (0.0, 0.0, 0.0)
    axes: tuple[Vec, Vec, Vec] = UNIT_AXES
    size: Vec = (1.0, 1.0, 1.0)

    def matrix(self) -> Matrix:
        m: Matrix = []
        for axis, s in zip(self.axes, self.size, strict=True):
            m += [axis[0] * s, axis[1] * s, axis[2] * s, 0.0]
        return [*m, *self.origin, 1.0]

    @staticmethod
    def of_matrix(m: Sequence[float]) -> Placement:
        """The placement of an affine matrix: each column's length is a size,
        the column over its length an axis (a zero column keeps its unit axis)."""
        axes, size = [], []
        for c in range(3):
            col = (float(m[c * 4]), float(m[c * 4 + 1]), float(m[c * 4 + 2]))
            length = math.sqrt(sum(x * x for x in col))
            size.append(length)
            axes.append(tuple(x / length for x in col) if length else UNIT_AXES[c])
        return Placement((float(m[12]), float(m[13]), float(m[14])), _three(axes), _vec(size))

    @staticmethod
    def of_trs(t: Sequence[float], q: Sequence[float], s: Sequence[float]) -> Placement:
        """A glTF translation, rotation quaternion (x, y, z, w) and scale: the
        axes are the rotation's columns, exactly the scale's lengths."""
        return Placement(_vec(t), _rotation_axes(q), _vec(s))

    def trs(self) -> tuple[Vec, tuple[float, float, float, float], Vec] | None:
        """Translation, rotation and scale, when the axes are a rotation
        (orthonormal, right-handed) and no size is negative; else None."""
        a = self.axes
        for i in range(3):
            for j in range(3):
                dot = sum(a[i][k] * a[j][k] for k in range(3))
                if abs(dot - (1.0 if i == j else 0.0)) > 1e-6:
                    return None
        if _det(a) < 0 or min(self.size) < 0:
            return None
        return self.origin, _quaternion(a), self.size

    def is_identity(self) -> bool:
        return self == Placement()


def _vec(v: Sequence[float]) -> Vec:
    return (float(v[0]), float(v[1]), float(v[2]))


def _three(rows: Sequence[Sequence[float]]) -> tuple[Vec, Vec, Vec]:
    return (_vec(rows[0]), _vec(rows[1]), _vec(rows[2]))


def _det(a: Sequence[Sequence[float]]) -> float:
    return (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
            + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]))  # fmt: skip


def _rotation_axes(q: Sequence[float]) -> tuple[Vec, Vec, Vec]:
    """The images of the unit X, Y and Z axes under a unit quaternion."""
    x, y, z, w = (float(c) for c in q)
    return (
        (1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w)),
        (2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w)),
        (2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)),
    )


def _quaternion(a: tuple[Vec, Vec, Vec]) -> tuple[float, float, float, float]:
    """The unit quaternion (x, y, z, w) whose axes (the rotation's columns) are ``a``."""
    m = [[a[c][r] for c in range(3)] for r in range(3)]  # m[row][col]
    trace = m[0][0] + m[1][1] + m[2][2]
    if trace > 0:
        s = 2 * math.sqrt(1 + trace)
        q = ((m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, s / 4)
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = 2 * math.sqrt(1 + m[0][0] - m[1][1] - m[2][2])
        q = (s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s, (m[2][1] - m[1][2]) / s)
    elif m[1][1] > m[2][2]:
        s = 2 * math.sqrt(1 + m[1][1] - m[0][0] - m[2][2])
        q = ((m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s, (m[0][2] - m[2][0]) / s)
    else:
        s = 2 * math.sqrt(1 + m[2][2] - m[0][0] - m[1][1])
        q = ((m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4, (m[1][0] - m[0][1]) / s)
    n = math.sqrt(sum(c * c for c in q))
    return (q[0] / n, q[1] / n, q[2] / n, q[3] / n)


def multiply(a: Matrix, b: Matrix) -> Matrix:
    return [sum(a[k * 4 + r] * b[c * 4 + k] for k in range(4)) for c in range(4) for r in range(4)]


def apply(m: Matrix, p: Sequence[float]) -> Vec:
    x, y, z = p[0], p[1], p[2]
    return (m[0] * x + m[4] * y + m[8] * z + m[12], m[1] * x + m[5] * y + m[9] * z + m[13],
            m[2] * x + m[6] * y + m[10] * z + m[14])  # fmt: skip


def inverse(m: Matrix) -> Matrix | None:
    """The inverse of an affine matrix, or None when it flattens space."""
    a = [[m[c * 4 + r] for c in range(3)] for r in range(3)]
    det = _det(a)
    if det == 0 or not math.isfinite(det):
        return None
    inv = [[(a[(c + 1) % 3][(r + 1) % 3] * a[(c + 2) % 3][(r + 2) % 3]
             - a[(c + 1) % 3][(r + 2) % 3] * a[(c + 2) % 3][(r + 1) % 3]) / det for c in range(3)]
           for r in range(3)]  # fmt: skip
    t = [-sum(inv[r][k] * m[12 + k] for k in range(3)) for r in range(3)]
    return [inv[0][0], inv[1][0], inv[2][0], 0.0, inv[0][1], inv[1][1], inv[2][1], 0.0,
            inv[0][2], inv[1][2], inv[2][2], 0.0, t[0], t[1], t[2], 1.0]  # fmt: skip


@dataclass
class Material:
    """The colours and maps of an OBJ or glTF material, and of one OB3D attribute (R34)."""

    name: str
    diffuse: Vec | None = None
    ambient: Vec | None = None
    specular: Vec | None = None
    transmit: Vec | None = None
    emission: Vec | None = None
    opacity: float | None = None
    refraction: float | None = None
    shininess: float | None = None  # a Phong exponent
    metallic: float | None = None
    roughness: float | None = None
    image: str | None = None  # the diffuse colour's image file


@dataclass
class Camera:
    yfov: float  # radians
    aspect: float | None = None


@dataclass
class Key:
    """A keyframe: a node's placement at a time, in seconds (R36)."""

    time: float
    placement: Placement


@dataclass
class Node:
    name: str | None  # None: a material part of its parent (R34)
    parent: int | None  # index into Scene.nodes
    placement: Placement = field(default_factory=Placement)
    material: int | None = None  # index into Scene.materials
    clone: int | None = None  # the node whose own polygons this one draws (R35)
    camera: Camera | None = None
    keys: list[Key] = field(default_factory=list)

    @property
    def is_part(self) -> bool:
        return self.name is None and self.parent is not None


@dataclass
class Scene:
    positions: list[Vec] = field(default_factory=list)
    vertex_nodes: list[int | None] = field(default_factory=list)  # the space each vertex stands in
    faces: list[tuple[list[int], int | None]] = field(default_factory=list)  # 0-based vertices, node
    edges: list[tuple[int, int]] = field(default_factory=list)  # a wireframe's lines: two 0-based vertices
    nodes: list[Node] = field(default_factory=list)
    materials: list[Material] = field(default_factory=list)
    dropped: Counter[str] = field(default_factory=Counter)

    def add_vertex(self, p: Vec, node: int | None = None) -> int:
        self.positions.append(p)
        self.vertex_nodes.append(node)
        return len(self.positions) - 1

    def node_of_vertex(self, v: int) -> int | None:
        return self.vertex_nodes[v] if v < len(self.vertex_nodes) else None

    def world(self, node: int | None) -> Matrix:
        """The matrix from a node's space to the world's (the identity for None)."""
        chain: list[int] = []
        while node is not None and 0 <= node < len(self.nodes) and node not in chain:
            chain.append(node)
            node = self.nodes[node].parent
        m = IDENTITY
        for n in reversed(chain):
            p = self.nodes[n].placement
            if not p.is_identity():
                m = multiply(m, p.matrix())
        return m

    def world_matrices(self) -> list[Matrix]:
        """Every node's world() at once, each parent's matrix computed once: linear in the
        nodes however deep the hierarchy (world() of each would be its depth each)."""
        out: list[Matrix | None] = [None] * len(self.nodes)
        for start in range(len(self.nodes)):
            chain: list[int] = []
            on_chain: set[int] = set()
            node: int | None = start
            while node is not None and 0 <= node < len(self.nodes) and out[node] is None and node not in on_chain:
                chain.append(node)
                on_chain.add(node)
                node = self.nodes[node].parent
            known = out[node] if node is not None and 0 <= node < len(self.nodes) else None
            m = known if known is not None else IDENTITY
            for n in reversed(chain):
                p = self.nodes[n].placement
                if not p.is_identity():
                    m = multiply(m, p.matrix())
                out[n] = m
        return [m if m is not None else IDENTITY for m in out]

    def cut_loops(self) -> int:
        """Make one node of each parent loop (a node that is its own ancestor) a root, so
        that every chain ends; how many links were cut, also counted as dropped."""
        state = [0] * len(self.nodes)  # 0 not met, 1 on the chain being followed, 2 done
        cut = 0
        for start in range(len(self.nodes)):
            chain: list[int] = []
            node: int | None = start
            while node is not None and 0 <= node < len(self.nodes) and state[node] == 0:
                state[node] = 1
                chain.append(node)
                node = self.nodes[node].parent
            if node is not None and 0 <= node < len(self.nodes) and state[node] == 1:
                self.nodes[node].parent = None  # back on this chain: the loop closes here
                cut += 1
            for n in chain:
                state[n] = 2
        if cut:
            self.dropped["parent links that close a loop (cut: the node is written as a root)"] += cut
        return cut

    def owner(self, node: int | None) -> int | None:
        """The node a material part's polygons belong to: itself for any other node
        (a chain of parts that loops ends where it would come round again)."""
        seen: set[int] = set()
        while node is not None and 0 <= node < len(self.nodes) and self.nodes[node].is_part and node not in seen:
            seen.add(node)
            node = self.nodes[node].parent
        return node

    def material_of(self, node: int | None) -> int | None:
        """The material of a node's polygons: its own, else the nearest up the chain (R34)."""
        seen: set[int] = set()
        while node is not None and 0 <= node < len(self.nodes) and node not in seen:
            if self.nodes[node].material is not None:
                return self.nodes[node].material
            seen.add(node)
            node = self.nodes[node].parent
        return None

    def world_positions(self, worlds: list[Matrix] | None = None) -> list[Vec]:
        """Every vertex in the world's space (``worlds``: world_matrices(), if at hand)."""
        worlds = self.world_matrices() if worlds is None else worlds
        out = []
        for v, p in enumerate(self.positions):
            n = self.node_of_vertex(v)
            m = worlds[n] if n is not None and 0 <= n < len(worlds) else IDENTITY
            out.append(p if m == IDENTITY else apply(m, p))
        return out

    def clone_faces(self) -> Iterator[tuple[int, list[Vec], int | None]]:
        """For each clone (R35), each polygon it draws, in world space: (clone node, points, source polygon's node)."""
        if not any(n.clone is not None for n in self.nodes):
            return
        worlds = self.world_matrices()
        world = self.world_positions(worlds)
        owned: dict[int | None, list[tuple[list[int], int | None]]] = {}
        for points, node in self.faces:
            owned.setdefault(self.owner(node), []).append((points, node))
        for i, n in enumerate(self.nodes):
            if n.clone is None or not 0 <= n.clone < len(self.nodes) or n.clone == i:
                continue
            back = inverse(worlds[n.clone])
            if back is None:  # a source flattened to nothing has no space to leave
                continue
            # the source's vertices from the world to the source's space, then placed as the clone
            move = multiply(worlds[i], back)
            for points, node in owned.get(n.clone, []):
                yield i, [apply(move, world[v]) for v in points], node

    def world_faces(self) -> Iterator[tuple[list[Vec], int | None]]:
        """Every polygon drawn, clones included, as world-space points and its node."""
        world = self.world_positions()
        for points, node in self.faces:
            yield [world[v] for v in points], node
        for clone, pts, _ in self.clone_faces():
            yield pts, clone

    def drawn(self) -> Iterator[tuple[list[Vec], int | None]]:
        """Every polygon drawn, as world-space points and the material it is drawn in (R34)."""
        world = self.world_positions()
        for points, node in self.faces:
            yield [world[v] for v in points], self.material_of(node)
        for clone, pts, node in self.clone_faces():
            yield pts, self.material_of(clone) if self.nodes[clone].material is not None else self.material_of(node)


def report(scene: Scene) -> list[str]:
    """What a conversion could not carry, one line each."""
    return [f"dropped {n} {what}" for what, n in sorted(scene.dropped.items())]
