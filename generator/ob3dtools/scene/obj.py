"""Wavefront OBJ (with its .mtl materials) to and from a scene (scene.py).

- each ``v x y z`` is a vertex (in the world's space: OBJ has no other);
- each ``o`` and ``g`` a node, a group's parent being the object it stands in;
- each ``f`` a polygon of its vertices (polygons stay polygons) and its node;
- each ``newmtl`` of a ``mtllib`` a material (Kd, Ka, Ks, Tf, Ke, d or Tr,
  Ni, Ns, map_Kd); ``usemtl`` gives the current node its material, or, when
  the node already has polygons in another, starts a material part of it
  (R34).

What a scene has no place for (texture coordinates, normals, smoothing
groups, lines and points, the other .mtl statements) is dropped and
counted, and the converter reports it; docs/convert.md lists it.
"""

from __future__ import annotations

import math
import re
import struct
from collections.abc import Iterator
from pathlib import Path

from .scene import Material, Node, Scene, Vec
from .sidefiles import SideFileError, read_beside

MTL_LIMIT = 64 << 20  # the most of a material library that is read: far past any real one
RENAMED = "names changed to fit OBJ (white space, '#' and control characters written as _)"


class ObjError(Exception):
    """An OBJ line this reader cannot take: ``bad-obj at FILE:LINE: message``."""

    def __init__(self, where: str, line: int, message: str) -> None:
        super().__init__(f"bad-obj at {where}:{line}: {message}")


_DROPPED = {"vt": "texture coordinates", "vn": "normals", "vp": "parameter-space vertices",
            "s": "smoothing groups", "l": "lines", "p": "points"}  # fmt: skip
_COLOURS = {"Kd": "diffuse", "Ka": "ambient", "Ks": "specular", "Tf": "transmit", "Ke": "emission"}
_NUMBERS = {"Ni": "refraction", "Ns": "shininess", "d": "opacity"}


def _numbers(args: list[str]) -> list[float]:
    """The leading numbers of a statement (a .mtl line may run on: `Tr 0  illum 2`)."""
    out = []
    for a in args:
        try:
            out.append(float(a))
        except ValueError:
            break
    return out


def read_mtl(text: str, scene: Scene) -> dict[str, int]:
    """The materials of a .mtl file, added to the scene; their indices by name."""
    names: dict[str, int] = {}
    m: Material | None = None
    for raw in text.splitlines():
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        word, *args = line.split()
        if word == "newmtl":
            m = Material(" ".join(args) or "material")
            names[m.name] = len(scene.materials)
            scene.materials.append(m)
            continue
        numbers = _numbers(args)
        if m is None:
            scene.dropped["material statements before newmtl"] += 1
        elif word in _COLOURS and numbers:
            rgb = numbers[:3] if len(numbers) >= 3 else numbers[:1] * 3  # one number is a grey
            setattr(m, _COLOURS[word], (rgb[0], rgb[1], rgb[2]))
        elif word in _NUMBERS and numbers:
            setattr(m, _NUMBERS[word], numbers[0])
        elif word == "Tr" and numbers:
            m.opacity = 1.0 - numbers[0]
        elif word == "map_Kd" and args:
            m.image = args[-1]  # options come first: the file name is last
        else:
            scene.dropped[f"material '{word}' statements"] += 1
    return names


def _libraries(folder: Path, line: str, args: list[str], scene: Scene) -> Iterator[str]:
    """The text of each material library an ``mtllib`` line names: the rest of the line as one
    name when that is a file (a name with spaces, as other readers take it), else each word.
    Only files inside the OBJ's folder are read (sidefiles.py); any other is reported, unread."""
    whole = line[len("mtllib") :].strip()
    if " " in whole:
        try:
            yield read_beside(folder, whole, MTL_LIMIT).decode("utf-8", errors="replace")
            return
        except SideFileError:
            pass  # not one name with spaces: the words, as the format says
    for name in args:
        try:
            data = read_beside(folder, name, MTL_LIMIT)
        except SideFileError as exc:
            scene.dropped[f"material libraries not read ({exc})"] += 1
            continue
        yield data.decode("utf-8", errors="replace")


def read_obj(text: str, where: str, folder: Path | None = None) -> Scene:
    """An OBJ's scene; its ``mtllib`` files are read from ``folder`` (the OBJ's own, by default)."""
    folder = Path(where).parent if folder is None else folder
    scene = Scene()
    materials: dict[str, int] = {}
    current: int | None = None  # the material of the last usemtl: OBJ keeps it across o and g
    obj: int | None = None  # the current `o` node
    node: int | None = None  # the node faces go to
    group: int | None = None  # the `o` or `g` node that is, a material part's owner
    has_faces: set[int] = set()
    for number, raw in enumerate(text.splitlines(), 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        word, *args = line.split()
        if word == "v":
            if len(args) not in (3, 4, 6, 7):  # x y z [w] or x y z r g b (a vertex colour, dropped)
                raise ObjError(where, number, f"a vertex has {len(args)} numbers, not 3")
            try:
                x, y, z = (float(a) for a in args[:3])
            except ValueError:
                raise ObjError(where, number, f"not a number in {line!r}") from None
            if not all(map(math.isfinite, (x, y, z))):
                raise ObjError(where, number, "a vertex coordinate is not finite")
            if len(args) in (6, 7):
                scene.dropped["vertex colours"] += 1
            scene.add_vertex((x, y, z))
        elif word == "f":
            if len(args) < 3:
                raise ObjError(where, number, f"a face of {len(args)} vertices")
            points = []
            for ref in args:
                head = ref.split("/", 1)[0]
                try:
                    i = int(head)
                except ValueError:
                    raise ObjError(where, number, f"bad vertex reference {ref!r}") from None
                k = i - 1 if i > 0 else len(scene.positions) + i  # negative: counted back from the last
                if i == 0 or not 0 <= k < len(scene.positions):
                    raise ObjError(where, number, f"vertex {i} of {len(scene.positions)} defined so far")
                points.append(k)
            scene.faces.append((points, node))
            if node is not None:
                has_faces.add(node)
        elif word in ("o", "g"):
            parent = None if word == "o" else obj
            scene.nodes.append(Node(" ".join(args) or ("object" if word == "o" else "default"), parent))
            node = group = len(scene.nodes) - 1
            if word == "o":
                obj = node
            if current is not None and scene.material_of(node) != current:
                scene.nodes[node].material = current
        elif word == "mtllib":
            for mtl in _libraries(folder, line, args, scene):
                materials.update(read_mtl(mtl, scene))
        elif word == "usemtl":
            name = " ".join(args)
            if name not in materials:  # a material no library defines: kept by its name
                materials[name] = len(scene.materials)
                scene.materials.append(Material(name))
            m = current = materials[name]
            if group is None:  # a material needs a node to hang on (R34): OBJ's own default group
                scene.nodes.append(Node("default", None))
                obj = node = group = len(scene.nodes) - 1
            if node is not None and scene.owner(node) == group and scene.material_of(node) == m:
                pass  # the material in use already
            elif group not in has_faces:
                scene.nodes[group].material = m
                node = group
            elif scene.material_of(group) == m:
                node = group
            else:
                scene.nodes.append(Node(None, group, material=m))
                node = len(scene.nodes) - 1
        elif word in _DROPPED:
            scene.dropped[_DROPPED[word]] += 1
        else:
            scene.dropped[f"'{word}' statements"] += 1
    return scene


_UNSAFE_SPACE = re.compile(r"^ | $|(?<= ) ")  # the spaces OBJ's split-and-join would lose


def obj_name(text: str, scene: Scene | None = None) -> str:
    """A name as one OBJ or MTL statement can carry it: line breaks of any kind, other
    white space and control characters, '#' (a comment) and the spaces that splitting
    would lose (leading, trailing, repeated) become '_'; the change is counted."""
    out = "".join("_" if c == "#" or (c != " " and (c.isspace() or not c.isprintable())) else c for c in text)
    out = _UNSAFE_SPACE.sub("_", out)
    if out != text and scene is not None:
        scene.dropped[RENAMED] += 1
    return out


def write_obj(scene: Scene, header: str, mtllib: str | None = None) -> tuple[str, str | None]:
    """The OBJ text of a scene, in world space (clones drawn as copies, R35), and
    its .mtl text when it has materials and ``mtllib`` names the file."""
    mtl = write_mtl(scene.materials, header, scene) if scene.materials and mtllib is not None else None
    return "".join(obj_lines(scene, header, mtllib)), mtl


def obj_lines(scene: Scene, header: str, mtllib: str | None = None) -> Iterator[str]:
    """write_obj's OBJ text a line at a time, so that what clones expand to (R35) is
    written as it is made rather than held."""
    scene.cut_loops()  # every chain must end for owner() and the world matrices
    yield f"# {obj_name(header)}\n"
    if scene.materials and mtllib is not None:
        yield f"mtllib {obj_name(mtllib, scene)}\n"
    world = scene.world_positions()
    for x, y, z in world:
        yield f"v {_num(x)} {_num(y)} {_num(z)}\n"
    for a, b in scene.edges:  # a wireframe's lines (EDGE)
        yield f"l {a + 1} {b + 1}\n"
    group: int | None = None
    material: int | None = None  # the material of the last usemtl, which OBJ keeps until the next
    written: int | None = None
    named: set[int | None] = set()
    names = [obj_name(n.name or "", scene) for n in scene.nodes]
    mtl_names = [obj_name(m.name) for m in scene.materials]  # write_mtl counts what it changes
    unmarked = 0

    def face(points: list[int], node: int | None) -> Iterator[str]:
        nonlocal group, material, written, unmarked
        owner = scene.owner(node)
        named.add(owner)
        if owner is not None and owner != group:
            n = scene.nodes[owner]
            yield f"{'g' if n.parent is not None else 'o'} {names[owner]}\n"
            group, written = owner, None
        m = scene.material_of(node)
        if m is not None and m != written and mtllib is not None:
            yield f"usemtl {mtl_names[m]}\n"
            material = written = m
        elif m is None and material is not None and mtllib is not None:
            unmarked += 1  # OBJ has no statement for "no material": the one in use stays
        yield "f " + " ".join(str(p + 1) for p in points) + "\n"

    for points, node in scene.faces:
        yield from face(points, node)
    count = len(world)
    for clone, pts, _ in scene.clone_faces():  # a clone's copy gets vertices of its own
        for x, y, z in pts:
            yield f"v {_num(x)} {_num(y)} {_num(z)}\n"
        yield from face(list(range(count, count + len(pts))), clone)
        count += len(pts)
    if unmarked:
        scene.dropped["polygons without a material after one with (OBJ gives them the material in use)"] += unmarked
    # nodes no face names (an object whose faces all sit in its groups, an empty group)
    for i, n in enumerate(scene.nodes):
        if i not in named and not n.is_part:
            yield f"# {'g' if n.parent is not None else 'o'} {names[i]} (no faces)\n"


def write_mtl(materials: list[Material], header: str, scene: Scene | None = None) -> str:
    out = [f"# {obj_name(header)}"]
    for m in materials:
        out.append(f"newmtl {obj_name(m.name, scene)}")
        for word, attr in _COLOURS.items():
            rgb: Vec | None = getattr(m, attr)
            if rgb is not None:
                out.append(f"{word} {' '.join(_num32(c) for c in rgb)}")
        for word, attr in _NUMBERS.items():
            v: float | None = getattr(m, attr)
            if v is not None:
                out.append(f"{word} {_num32(v)}")
        if m.image is not None:
            out.append(f"map_Kd {obj_name(m.image, scene)}")
    return "\n".join(out) + "\n"


def _num(x: float) -> str:
    """The shortest decimal that reads back to the same double."""
    text = repr(x)
    return text[:-2] if text.endswith(".0") else text


def _num32(x: float) -> str:
    """The shortest decimal that reads back to the same IEEESINGLE, for values
    stored as one (colours), so that an .mtl's `0.2` comes back as `0.2`."""
    bits = struct.pack(">f", x)
    for digits in range(1, 18):
        near = float(f"{x:.{digits}g}")
        if struct.pack(">f", near) == bits:
            return _num(near)
    return _num(x)
