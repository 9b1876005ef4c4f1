"""glTF 2.0 (.gltf with embedded or external buffers, .glb) to and from the
mesh that obj.py maps onto OB3D.

Reading: the default scene's nodes become the hierarchy (names, parents),
each node's triangle primitives become polygons of that node with their
vertices in world space (the node transforms applied, so the geometry is
where glTF draws it; a mesh used by several nodes is drawn, and stored,
once per node). Writing: one node per hierarchy node, each with a mesh of
its polygons cut into triangle fans, one float32 position accessor and one
index accessor per node, all in one buffer (embedded as a data URI in a
.gltf, the BIN chunk of a .glb).

What OB3D cannot carry (materials, textures, normals, texture coordinates,
cameras, animations, skins, morph targets, primitives that are not
triangles) is dropped and counted, never silently.
"""

from __future__ import annotations

import base64
import json
import math
import struct
from pathlib import Path
from typing import Any

from .obj import Mesh, Node

_COMPONENTS = {5120: ("b", 1), 5121: ("B", 1), 5122: ("h", 2), 5123: ("H", 2), 5125: ("I", 4), 5126: ("f", 4)}
_SIZES = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
Matrix = list[float]  # 4x4, column-major as glTF writes it
IDENTITY: Matrix = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]


_INDEX = {"type": "integer", "minimum": 0}
_NUMBERS = {"type": "array", "items": {"type": "number"}}
_OBJECTS = {"type": "array", "items": {"type": "object"}}
# The parts of glTF 2.0 this reader reads, and their shapes: a file is checked
# against it first, so that a value of the wrong shape is one located line.
SHAPE: dict[str, Any] = {
    "type": "object",
    "required": ["asset"],
    "properties": {
        "asset": {"type": "object", "required": ["version"], "properties": {"version": {"type": "string"}}},
        "scene": _INDEX,
        "scenes": {"type": "array", "items": {"type": "object", "properties": {
            "nodes": {"type": "array", "items": _INDEX}}}},
        "nodes": {"type": "array", "items": {"type": "object", "properties": {
            "name": {"type": "string"}, "mesh": _INDEX, "children": {"type": "array", "items": _INDEX},
            "matrix": {**_NUMBERS, "minItems": 16, "maxItems": 16},
            "translation": {**_NUMBERS, "minItems": 3, "maxItems": 3},
            "rotation": {**_NUMBERS, "minItems": 4, "maxItems": 4},
            "scale": {**_NUMBERS, "minItems": 3, "maxItems": 3}}}},
        "meshes": {"type": "array", "items": {"type": "object", "required": ["primitives"], "properties": {
            "primitives": {"type": "array", "items": {"type": "object", "required": ["attributes"], "properties": {
                "attributes": {"type": "object", "additionalProperties": _INDEX},
                "indices": _INDEX, "mode": {"type": "integer", "minimum": 0, "maximum": 6},
                "targets": {"type": "array"}}}}}}},
        "accessors": {"type": "array", "items": {"type": "object", "required": ["componentType", "count", "type"],
            "properties": {"bufferView": _INDEX, "byteOffset": _INDEX, "componentType": {"type": "integer"},
                           "count": {"type": "integer", "minimum": 1}, "type": {"enum": list(_SIZES)}}}},
        "bufferViews": {"type": "array", "items": {"type": "object", "required": ["buffer", "byteLength"],
            "properties": {"buffer": _INDEX, "byteOffset": _INDEX, "byteLength": {"type": "integer", "minimum": 1},
                           "byteStride": {"type": "integer", "minimum": 4, "maximum": 252}}}},
        "buffers": {"type": "array", "items": {"type": "object", "required": ["byteLength"],
            "properties": {"uri": {"type": "string"}, "byteLength": {"type": "integer", "minimum": 1}}}},
        **{k: _OBJECTS for k in ("materials", "textures", "cameras", "animations", "skins", "images", "samplers")},
    },
}  # fmt: skip


def _shape_problem(doc: Any) -> tuple[str, str] | None:
    """The first value of the wrong shape, as (JSON pointer, what was expected)."""
    import jsonschema  # the schema loader's own dependency

    errors = sorted(jsonschema.Draft202012Validator(SHAPE).iter_errors(doc), key=lambda e: list(map(str, e.path)))
    if not errors:
        return None
    e = errors[0]
    pointer = "".join(f"/{p}" for p in e.absolute_path)
    value, kind = e.validator_value, str(e.validator)
    if kind == "type":
        return pointer, f"expected {'an' if str(value)[0] in 'aeiou' else 'a'} {value}"
    if kind in ("minItems", "maxItems"):
        return pointer, f"expected at {'least' if kind == 'minItems' else 'most'} {value} items"
    if kind in ("minimum", "maximum"):
        return pointer, f"expected at {'least' if kind == 'minimum' else 'most'} {value}"
    if kind == "required":
        return pointer, f"missing {e.message.split(chr(39))[1]!r}"
    if kind == "enum":
        return pointer, f"expected one of {', '.join(map(str, value))}"
    return pointer, e.message


class GltfError(Exception):
    """``bad-gltf at FILE: /json/pointer: message``."""

    def __init__(self, where: str, pointer: str, message: str) -> None:
        super().__init__(f"bad-gltf at {where}: {pointer}: {message}")


def _mul(a: Matrix, b: Matrix) -> Matrix:
    return [sum(a[k * 4 + r] * b[c * 4 + k] for k in range(4)) for c in range(4) for r in range(4)]


def _trs(node: dict[str, Any]) -> Matrix:
    if "matrix" in node:
        return [float(x) for x in node["matrix"]]
    tx, ty, tz = node.get("translation", [0, 0, 0])
    qx, qy, qz, qw = node.get("rotation", [0, 0, 0, 1])
    sx, sy, sz = node.get("scale", [1, 1, 1])
    r = [
        1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy + qz * qw), 2 * (qx * qz - qy * qw),
        2 * (qx * qy - qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz + qx * qw),
        2 * (qx * qz + qy * qw), 2 * (qy * qz - qx * qw), 1 - 2 * (qx * qx + qy * qy),
    ]  # fmt: skip
    return [r[0] * sx, r[1] * sx, r[2] * sx, 0, r[3] * sy, r[4] * sy, r[5] * sy, 0,
            r[6] * sz, r[7] * sz, r[8] * sz, 0, tx, ty, tz, 1]  # fmt: skip


def _apply(m: Matrix, p: tuple[float, ...]) -> tuple[float, float, float]:
    x, y, z = p[:3]
    w = m[3] * x + m[7] * y + m[11] * z + m[15]
    w = w or 1.0
    return ((m[0] * x + m[4] * y + m[8] * z + m[12]) / w, (m[1] * x + m[5] * y + m[9] * z + m[13]) / w,
            (m[2] * x + m[6] * y + m[10] * z + m[14]) / w)  # fmt: skip


class _Reader:
    def __init__(self, path: Path, data: bytes) -> None:
        self.where = str(path)
        self.path = path
        self.bin: bytes | None = None
        if data[:4] == b"glTF":
            self.doc = self._glb(data)
        else:
            try:
                self.doc = json.loads(data.decode("utf-8"))
            except (UnicodeDecodeError, json.JSONDecodeError) as exc:
                raise GltfError(self.where, "", f"not JSON: {exc}") from None
        problem = _shape_problem(self.doc)
        if problem is not None:
            raise GltfError(self.where, *problem)
        if self.doc["asset"]["version"].split(".")[0] != "2":
            raise GltfError(self.where, "/asset/version", "not glTF 2.0")
        self.buffers: dict[int, bytes] = {}

    def fail(self, pointer: str, message: str) -> GltfError:
        return GltfError(self.where, pointer, message)

    def _glb(self, data: bytes) -> Any:
        if len(data) < 20:
            raise self.fail("", f"a .glb of {len(data)} bytes cannot hold its header and JSON chunk")
        _, version, length = struct.unpack_from("<III", data, 0)  # the magic is what brought us here
        if version != 2:
            raise self.fail("", f"a .glb of version {version}, not 2")
        if length > len(data):
            raise self.fail("", f"the .glb header says {length} bytes, the file has {len(data)}")
        pos, doc = 12, None
        while pos + 8 <= length:
            n, kind = struct.unpack_from("<II", data, pos)
            body = data[pos + 8 : pos + 8 + n]
            if len(body) < n:
                raise self.fail("", f"a .glb chunk of {n} bytes at byte {pos} runs past the end")
            if kind == 0x4E4F534A:  # JSON
                try:
                    doc = json.loads(body.decode("utf-8"))
                except (UnicodeDecodeError, json.JSONDecodeError) as exc:
                    raise self.fail("", f"the .glb JSON chunk is not JSON: {exc}") from None
            elif kind == 0x004E4942:  # BIN
                self.bin = body
            pos += 8 + n
        if doc is None:
            raise self.fail("", "the .glb has no JSON chunk")
        return doc

    def buffer(self, index: int) -> bytes:
        if index in self.buffers:
            return self.buffers[index]
        buffers = self.doc.get("buffers", [])
        if not 0 <= index < len(buffers):
            raise self.fail(f"/buffers/{index}", "no such buffer")
        b, pointer = buffers[index], f"/buffers/{index}"
        uri = b.get("uri")
        if uri is None:
            if self.bin is None:
                raise self.fail(pointer, "a buffer without a uri, and no .glb BIN chunk")
            data = self.bin
        elif uri.startswith("data:"):
            try:
                data = base64.b64decode(uri.split(",", 1)[1], validate=True)
            except (IndexError, ValueError):
                raise self.fail(f"{pointer}/uri", "a data URI that is not base64") from None
        else:
            try:
                data = (self.path.parent / uri).read_bytes()
            except OSError as exc:
                raise self.fail(f"{pointer}/uri", f"cannot read {uri}: {exc.strerror}") from None
        if len(data) < b.get("byteLength", 0):
            raise self.fail(f"{pointer}/byteLength", f"{b['byteLength']} bytes declared, {len(data)} there")
        self.buffers[index] = data
        return data

    def accessor(self, index: int, want: tuple[str, ...]) -> list[tuple[float, ...]]:
        accessors = self.doc.get("accessors", [])
        pointer = f"/accessors/{index}"
        if not isinstance(index, int) or not 0 <= index < len(accessors):
            raise self.fail(pointer, "no such accessor")
        a = accessors[index]
        if a.get("type") not in want:
            raise self.fail(f"{pointer}/type", f"{a.get('type')} where {' or '.join(want)} belongs")
        if "sparse" in a:
            raise self.fail(f"{pointer}/sparse", "sparse accessors are not read")
        if a.get("componentType") not in _COMPONENTS:
            raise self.fail(f"{pointer}/componentType", f"unknown component type {a.get('componentType')}")
        code, size = _COMPONENTS[a["componentType"]]
        width, count = _SIZES[a["type"]], a.get("count", 0)
        if "bufferView" not in a:  # all zeros; bounded, since no byte of the file backs it
            if count > 1 << 24:
                raise self.fail(f"{pointer}/count", f"{count} elements without a buffer view")
            return [(0.0,) * width] * count
        views = self.doc.get("bufferViews", [])
        if not 0 <= a["bufferView"] < len(views):
            raise self.fail(f"{pointer}/bufferView", "no such buffer view")
        view = views[a["bufferView"]]
        data = self.buffer(view.get("buffer", 0))
        stride = view.get("byteStride") or size * width
        start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
        end = start + stride * (count - 1) + size * width if count else start
        if end > view.get("byteOffset", 0) + view.get("byteLength", 0) or end > len(data):
            raise self.fail(pointer, f"{count} elements run past the end of their buffer view")
        fmt = "<" + code * width
        return [struct.unpack_from(fmt, data, start + i * stride) for i in range(count)]


def read_gltf(path: Path, data: bytes) -> Mesh:
    r = _Reader(path, data)
    doc, mesh = r.doc, Mesh()
    for key, what in (("materials", "materials"), ("textures", "textures"), ("cameras", "cameras"),
                      ("animations", "animations"), ("skins", "skins")):  # fmt: skip
        if doc.get(key):
            mesh.dropped[what] += len(doc[key])
    nodes = doc.get("nodes", [])
    scenes = doc.get("scenes", [])
    if scenes and not doc.get("scene", 0) < len(scenes):
        raise r.fail("/scene", f"scene {doc['scene']} of {len(scenes)}")
    roots = scenes[doc.get("scene", 0)].get("nodes", []) if scenes else list(range(len(nodes)))
    seen: set[int] = set()

    def visit(index: int, parent: int | None, world: Matrix) -> None:
        if not isinstance(index, int) or not 0 <= index < len(nodes):
            raise r.fail(f"/nodes/{index}", "no such node")
        if index in seen:
            raise r.fail(f"/nodes/{index}", "a node reached twice: the node tree has a loop or a shared child")
        seen.add(index)
        node = nodes[index]
        world = _mul(world, _trs(node))
        mesh.nodes.append(Node(node.get("name") or f"node {index}", parent))
        me = len(mesh.nodes) - 1
        if "mesh" in node:
            _primitives(r, mesh, node["mesh"], world, me)
        for child in node.get("children", []):
            visit(child, me, world)

    for root in roots:
        visit(root, None, IDENTITY)
    return mesh


def _primitives(r: _Reader, mesh: Mesh, index: int, world: Matrix, node: int) -> None:
    meshes = r.doc.get("meshes", [])
    if not isinstance(index, int) or not 0 <= index < len(meshes):
        raise r.fail(f"/meshes/{index}", "no such mesh")
    for k, prim in enumerate(meshes[index].get("primitives", [])):
        pointer = f"/meshes/{index}/primitives/{k}"
        if prim.get("mode", 4) != 4:
            mesh.dropped["primitives that are not triangles"] += 1
            continue
        attributes = prim.get("attributes", {})
        if "POSITION" not in attributes:
            raise r.fail(f"{pointer}/attributes", "a primitive without POSITION")
        for name in attributes:
            if name != "POSITION":
                mesh.dropped[f"{name} attributes"] += 1
        if prim.get("targets"):
            mesh.dropped["morph targets"] += len(prim["targets"])
        positions = r.accessor(attributes["POSITION"], ("VEC3",))
        base = len(mesh.positions)
        mesh.positions.extend(_apply(world, p) for p in positions)
        if "indices" in prim:
            indices = [int(i[0]) for i in r.accessor(prim["indices"], ("SCALAR",))]
        else:
            indices = list(range(len(positions)))
        if len(indices) % 3:
            raise r.fail(f"{pointer}/indices", f"{len(indices)} indices do not make whole triangles")
        for i in indices:
            if not 0 <= i < len(positions):
                raise r.fail(f"{pointer}/indices", f"vertex {i} of {len(positions)}")
        for t in range(0, len(indices), 3):
            mesh.faces.append(([base + indices[t], base + indices[t + 1], base + indices[t + 2]], node))


def write_gltf(mesh: Mesh, binary: bool, generator: str) -> bytes:
    """The mesh as glTF 2.0: a .glb if ``binary``, else a .gltf with an embedded buffer."""
    blob = bytearray()
    accessors: list[dict[str, Any]] = []
    views: list[dict[str, Any]] = []

    def add(data: bytes, target: int) -> int:
        while len(blob) % 4:
            blob.append(0)
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data), "target": target})
        blob.extend(data)
        return len(views) - 1

    by_node: dict[int | None, list[list[int]]] = {}
    for points, node in mesh.faces:
        by_node.setdefault(node, []).append(points)
    gnodes: list[dict[str, Any]] = [{"name": n.name} for n in mesh.nodes]
    meshes: list[dict[str, Any]] = []
    if None in by_node:  # polygons of no node: a node of their own
        gnodes.append({"name": "polygons"})
    for node, faces in by_node.items():
        used = sorted({p for f in faces for p in f})
        local = {p: i for i, p in enumerate(used)}
        pts = [mesh.positions[p] for p in used]
        if not all(math.isfinite(c) for p in pts for c in p):
            raise ValueError("a vertex coordinate is not finite: glTF cannot hold it")
        pos = add(b"".join(struct.pack("<3f", *p) for p in pts), 34962)
        low = [min(struct.unpack("<f", struct.pack("<f", p[i]))[0] for p in pts) for i in range(3)]
        high = [max(struct.unpack("<f", struct.pack("<f", p[i]))[0] for p in pts) for i in range(3)]
        accessors.append({"bufferView": pos, "componentType": 5126, "count": len(pts), "type": "VEC3",
                          "min": low, "max": high})  # fmt: skip
        tris = [local[t] for f in faces for k in range(1, len(f) - 1) for t in (f[0], f[k], f[k + 1])]
        idx = add(struct.pack(f"<{len(tris)}I", *tris), 34963)
        accessors.append({"bufferView": idx, "componentType": 5125, "count": len(tris), "type": "SCALAR"})
        meshes.append({"primitives": [{"attributes": {"POSITION": len(accessors) - 2}, "indices": len(accessors) - 1,
                                       "mode": 4}]})  # fmt: skip
        gnodes[node if node is not None else len(gnodes) - 1]["mesh"] = len(meshes) - 1
    roots = []
    for i, n in enumerate(mesh.nodes):
        if n.parent is None or not 0 <= n.parent < len(mesh.nodes):
            roots.append(i)
        else:
            gnodes[n.parent].setdefault("children", []).append(i)
    if None in by_node:
        roots.append(len(gnodes) - 1)
    while len(blob) % 4:
        blob.append(0)
    doc: dict[str, Any] = {"asset": {"version": "2.0", "generator": generator}, "scene": 0,
                           "scenes": [{"nodes": roots}], "nodes": gnodes}  # fmt: skip
    if meshes:
        doc.update(meshes=meshes, accessors=accessors, bufferViews=views)
        buffer: dict[str, Any] = {"byteLength": len(blob)}
        if not binary:
            buffer["uri"] = "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()
        doc["buffers"] = [buffer]
    text = json.dumps(doc, separators=(",", ":")).encode()
    if not binary:
        return text + b"\n"
    text += b" " * (-len(text) % 4)
    chunks = struct.pack("<II", len(text), 0x4E4F534A) + text
    if meshes:
        chunks += struct.pack("<II", len(blob), 0x004E4942) + bytes(blob)
    return struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks
