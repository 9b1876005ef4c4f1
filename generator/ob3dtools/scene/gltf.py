"""glTF 2.0 (.gltf with embedded or external buffers, .glb) to and from a
scene (scene.py).

Reading: the default scene's nodes become the hierarchy, each with its
placement (translation, rotation and scale, or matrix, as origin, axes and
sizes, R33); a node's triangle primitives become polygons of that node with
their vertices in the node's own space; a mesh used by several nodes is
stored once, the later nodes being clones of the first (R35); a primitive in
another material than the node's first is a material part (R34); materials
become attributes, perspective cameras observers, and the first animation's
translation, rotation and scale keyframes (R36). Writing: the reverse, the
polygons cut into triangle fans, all in one buffer (a data URI in a .gltf,
the BIN chunk of a .glb).

What a scene cannot carry (normals, texture coordinates, skins, morph
targets, orthographic cameras, primitives that are not triangles, the
tangents of cubic-spline keyframes...) is dropped and counted, never
silently.
"""

from __future__ import annotations

import base64
import itertools
import json
import math
import struct
from bisect import bisect_right
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from .scene import IDENTITY, Camera, Key, Material, Node, Placement, Scene, Vec, apply, inverse, multiply
from .sidefiles import SideFileError, read_beside, uri_path

_COMPONENTS = {5120: ("b", 1), 5121: ("B", 1), 5122: ("h", 2), 5123: ("H", 2), 5125: ("I", 4), 5126: ("f", 4)}
_SIZES = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
_PATHS = ("translation", "rotation", "scale")
_STATIC = {"translation": (0.0, 0.0, 0.0), "rotation": (0.0, 0.0, 0.0, 1.0), "scale": (1.0, 1.0, 1.0)}
_INDEX_TYPES = (5121, 5123, 5125)  # unsigned byte, short and int: the only component types of indices (glTF 3.7.2.1)
# how a normalized integer maps to a float (glTF 3.11): n / max, and at least -1 for the signed ones
_NORMALIZED = {5120: 127.0, 5121: 255.0, 5122: 32767.0, 5123: 65535.0}
# extensions a file may require that this reader still reads right: quantized attributes are
# integer accessors, normalized or not, which accessor() reads like any other
UNDERSTOOD_EXTENSIONS = ("KHR_mesh_quantization",)
# What one file may make the reader build (vertices, indices and keyframe values): a fixed
# allowance and so many for each byte of the file and of the buffers it reads; a small file
# cannot ask for millions of elements (an accessor without a buffer view, one accessor used by
# any number of meshes) while any real model is far inside it.
BUDGET_FIXED = 1 << 18
BUDGET_PER_BYTE = 16


_INDEX = {"type": "integer", "minimum": 0}
_NUMBER = {"type": "number"}
_NUMBERS = {"type": "array", "items": _NUMBER}
_OBJECTS = {"type": "array", "items": {"type": "object"}}


def _list(items: dict[str, Any], required: list[str] | None = None) -> dict[str, Any]:
    item = {"type": "object", "properties": items, **({"required": required} if required else {})}
    return {"type": "array", "items": item}


# The parts of glTF 2.0 this reader reads, and their shapes: a file is checked
# against it first, so that a value of the wrong shape is one located line.
SHAPE: dict[str, Any] = {
    "type": "object",
    "required": ["asset"],
    "properties": {
        "asset": {"type": "object", "required": ["version"], "properties": {"version": {"type": "string"}}},
        "scene": _INDEX,
        "scenes": _list({"nodes": {"type": "array", "items": _INDEX}}),
        "nodes": _list({
            "name": {"type": "string"}, "mesh": _INDEX, "camera": _INDEX,
            "children": {"type": "array", "items": _INDEX},
            "matrix": {**_NUMBERS, "minItems": 16, "maxItems": 16},
            "translation": {**_NUMBERS, "minItems": 3, "maxItems": 3},
            "rotation": {**_NUMBERS, "minItems": 4, "maxItems": 4},
            "scale": {**_NUMBERS, "minItems": 3, "maxItems": 3}}),
        "meshes": _list({"primitives": _list({
                "attributes": {"type": "object", "additionalProperties": _INDEX},
                "indices": _INDEX, "material": _INDEX, "mode": {"type": "integer", "minimum": 0, "maximum": 6},
                "targets": {"type": "array"}}, ["attributes"])}, ["primitives"]),
        "accessors": _list({"bufferView": _INDEX, "byteOffset": _INDEX, "componentType": {"type": "integer"},
                            "normalized": {"type": "boolean"},
                            "count": {"type": "integer", "minimum": 1}, "type": {"enum": list(_SIZES)}},
                           ["componentType", "count", "type"]),
        "bufferViews": _list({"buffer": _INDEX, "byteOffset": _INDEX, "byteLength": {"type": "integer", "minimum": 1},
                              "byteStride": {"type": "integer", "minimum": 4, "maximum": 252}},
                             ["buffer", "byteLength"]),
        "buffers": _list({"uri": {"type": "string"}, "byteLength": {"type": "integer", "minimum": 1}},
                         ["byteLength"]),
        "materials": _list({"name": {"type": "string"}, "emissiveFactor": {**_NUMBERS, "minItems": 3, "maxItems": 3},
                            "pbrMetallicRoughness": {"type": "object", "properties": {
                                "baseColorFactor": {**_NUMBERS, "minItems": 4, "maxItems": 4},
                                "metallicFactor": _NUMBER, "roughnessFactor": _NUMBER,
                                "baseColorTexture": {"type": "object", "required": ["index"],
                                                     "properties": {"index": _INDEX}}}}}),
        "textures": _list({"source": _INDEX}),
        "images": _list({"uri": {"type": "string"}, "name": {"type": "string"}}),
        "cameras": _list({"type": {"enum": ["perspective", "orthographic"]},
                          "perspective": {"type": "object", "required": ["yfov"], "properties": {
                              "yfov": _NUMBER, "aspectRatio": _NUMBER}}}, ["type"]),
        "animations": _list({
            "channels": _list({"sampler": _INDEX, "target": {"type": "object", "required": ["path"], "properties": {
                "node": _INDEX, "path": {"enum": [*_PATHS, "weights"]}}}}, ["sampler", "target"]),
            "samplers": _list({"input": _INDEX, "output": _INDEX,
                               "interpolation": {"enum": ["LINEAR", "STEP", "CUBICSPLINE"]}}, ["input", "output"])},
            ["channels", "samplers"]),
        "extensionsRequired": {"type": "array", "items": {"type": "string"}},
        **{k: _OBJECTS for k in ("skins", "samplers")},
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


class _Reader:
    def __init__(self, path: Path, data: bytes) -> None:
        self.where = str(path)
        self.path = path
        self.bin: bytes | None = None
        self.budget = BUDGET_FIXED + BUDGET_PER_BYTE * len(data)
        if data[:4] == b"glTF":
            self.doc = self._glb(data)
        else:
            self.doc = self._json(data, "not JSON")
        try:
            problem = _shape_problem(self.doc)
        except RecursionError:
            problem = ("", "nested too deeply to check")
        if problem is not None:
            raise GltfError(self.where, *problem)
        if self.doc["asset"]["version"].split(".")[0] != "2":
            raise GltfError(self.where, "/asset/version", "not glTF 2.0")
        for i, name in enumerate(self.doc.get("extensionsRequired", [])):
            if name not in UNDERSTOOD_EXTENSIONS:
                why = f"the file needs the extension {name} to be read right, and this reader has not got it"
                raise GltfError(self.where, f"/extensionsRequired/{i}", why)
        self.buffers: dict[int, bytes] = {}
        self.accessors: dict[tuple[int, tuple[str, ...]], list[tuple[float, ...]]] = {}

    def _json(self, text: bytes, what: str) -> Any:
        try:
            return json.loads(text.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError) as exc:
            raise GltfError(self.where, "", f"{what}: {exc}") from None
        except RecursionError:  # a depth bomb: [[[[...]]]] past what the parser nests
            raise GltfError(self.where, "", f"{what}: nested too deeply") from None

    def spend(self, n: int, pointer: str) -> None:
        """Take ``n`` elements from what the file may make the reader build."""
        self.budget -= n
        if self.budget < 0:
            raise self.fail(pointer, "the file asks for more vertices, indices and keys than its size can justify "
                            f"(at most {BUDGET_FIXED} and {BUDGET_PER_BYTE} a byte read): refused")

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
                doc = self._json(body, "the .glb JSON chunk is not JSON")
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
        else:  # a file beside the glTF, by the rule of sidefiles.py; no more than the buffer's length is read
            try:
                data = read_beside(self.path.parent, uri_path(uri), b["byteLength"])
            except SideFileError as exc:
                raise self.fail(f"{pointer}/uri", str(exc)) from None
            self.budget += BUDGET_PER_BYTE * len(data)
        if len(data) < b.get("byteLength", 0):
            raise self.fail(f"{pointer}/byteLength", f"{b['byteLength']} bytes declared, {len(data)} there")
        self.buffers[index] = data
        return data

    def accessor(self, index: int, want: tuple[str, ...]) -> list[tuple[float, ...]]:
        """An accessor's elements, read once however many primitives use it."""
        key = (index, want)
        if key not in self.accessors:
            self.accessors[key] = self._accessor(index, want)
        return self.accessors[key]

    def indices(self, index: int) -> list[int]:
        """An index accessor's elements: unsigned integers only (a float index is no index)."""
        a = self.doc.get("accessors", [])
        if isinstance(index, int) and 0 <= index < len(a) and a[index].get("componentType") not in _INDEX_TYPES:
            raise self.fail(f"/accessors/{index}/componentType",
                            f"indices of component type {a[index].get('componentType')}: "
                            "an index is an unsigned byte, short or int")  # fmt: skip
        return [int(i[0]) for i in self.accessor(index, ("SCALAR",))]

    def _accessor(self, index: int, want: tuple[str, ...]) -> list[tuple[float, ...]]:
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
        self.spend(count, pointer)
        if "bufferView" not in a:  # all zeros, which no byte of the file backs: the budget bounds them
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
        rows = [struct.unpack_from(fmt, data, start + i * stride) for i in range(count)]
        if a.get("normalized") and a["componentType"] in _NORMALIZED:
            top = _NORMALIZED[a["componentType"]]
            return [tuple(max(c / top, -1.0) for c in row) for row in rows]
        return rows


def _placement(node: dict[str, Any]) -> Placement:
    if "matrix" in node:
        return Placement.of_matrix(node["matrix"])
    return Placement.of_trs(node.get("translation", _STATIC["translation"]), node.get("rotation", _STATIC["rotation"]),
                            node.get("scale", _STATIC["scale"]))  # fmt: skip


def read_gltf(path: Path, data: bytes) -> Scene:
    r = _Reader(path, data)
    doc, scene = r.doc, Scene()
    if doc.get("skins"):
        scene.dropped["skins (the rest pose is kept)"] += len(doc["skins"])
    scene.materials = [_material(r, scene, i, m) for i, m in enumerate(doc.get("materials", []))]
    nodes = doc.get("nodes", [])
    scenes = doc.get("scenes", [])
    if scenes and not doc.get("scene", 0) < len(scenes):
        raise r.fail("/scene", f"scene {doc['scene']} of {len(scenes)}")
    roots = scenes[doc.get("scene", 0)].get("nodes", []) if scenes else list(range(len(nodes)))
    at: dict[int, int] = {}  # glTF node -> scene node
    first_user: dict[int, int] = {}  # glTF mesh -> the scene node that holds it

    # depth first, in the order of the children lists, with a stack of our own: a chain of
    # nodes as deep as the file likes is no deeper for Python
    todo: list[tuple[int, int | None]] = [(root, None) for root in reversed(roots)]
    while todo:
        index, parent = todo.pop()
        if not isinstance(index, int) or not 0 <= index < len(nodes):
            raise r.fail(f"/nodes/{index}", "no such node")
        if index in at:
            raise r.fail(f"/nodes/{index}", "a node reached twice: the node tree has a loop or a shared child")
        node = nodes[index]
        scene.nodes.append(Node(node.get("name") or f"node {index}", parent, _placement(node)))
        me = at[index] = len(scene.nodes) - 1
        if "camera" in node:
            scene.nodes[me].camera = _camera(r, scene, node["camera"])
        if "mesh" in node:
            if node["mesh"] in first_user:
                scene.nodes[me].clone = first_user[node["mesh"]]  # one mesh, stored once (R35)
            else:
                first_user[node["mesh"]] = me
                _primitives(r, scene, node["mesh"], me)
        todo.extend((child, me) for child in reversed(node.get("children", [])))
    _animations(r, scene, at)
    return scene


def _material(r: _Reader, scene: Scene, index: int, m: dict[str, Any]) -> Material:
    pbr = m.get("pbrMetallicRoughness", {})
    rgba = pbr.get("baseColorFactor", [1.0, 1.0, 1.0, 1.0])
    out = Material(m.get("name") or f"material {index}", diffuse=(rgba[0], rgba[1], rgba[2]), opacity=rgba[3])
    if "emissiveFactor" in m:
        e = m["emissiveFactor"]
        out.emission = (e[0], e[1], e[2])
    out.metallic, out.roughness = pbr.get("metallicFactor"), pbr.get("roughnessFactor")
    if "baseColorTexture" in pbr:
        textures, images = r.doc.get("textures", []), r.doc.get("images", [])
        t = pbr["baseColorTexture"]["index"]
        source = textures[t].get("source") if t < len(textures) else None
        if source is None or source >= len(images):
            raise r.fail(f"/materials/{index}/pbrMetallicRoughness/baseColorTexture", "no such texture or image")
        image = images[source]
        if "uri" in image and not image["uri"].startswith("data:"):
            out.image = image["uri"]
        else:
            out.image = image.get("name") or f"image {source}"
            scene.dropped["embedded images (their name is kept)"] += 1
    for key in ("normalTexture", "occlusionTexture", "emissiveTexture"):
        if key in m:
            scene.dropped[f"material {key}s"] += 1
    if "metallicRoughnessTexture" in pbr:
        scene.dropped["material metallicRoughnessTextures"] += 1
    return out


def _camera(r: _Reader, scene: Scene, index: int) -> Camera | None:
    cameras = r.doc.get("cameras", [])
    if not 0 <= index < len(cameras):
        raise r.fail(f"/cameras/{index}", "no such camera")
    c = cameras[index]
    if c["type"] != "perspective" or "perspective" not in c:
        scene.dropped["orthographic cameras"] += 1
        return None
    p = c["perspective"]
    if "znear" in p or "zfar" in p:
        scene.dropped["camera clip planes"] += 1
    return Camera(float(p["yfov"]), p.get("aspectRatio"))


def _primitives(r: _Reader, scene: Scene, index: int, node: int) -> None:
    meshes = r.doc.get("meshes", [])
    if not isinstance(index, int) or not 0 <= index < len(meshes):
        raise r.fail(f"/meshes/{index}", "no such mesh")
    blocks: dict[int, int] = {}  # a POSITION accessor -> where its vertices start: primitives share them
    for k, prim in enumerate(meshes[index].get("primitives", [])):
        pointer = f"/meshes/{index}/primitives/{k}"
        if prim.get("mode", 4) != 4:
            scene.dropped["primitives that are not triangles"] += 1
            continue
        attributes = prim.get("attributes", {})
        if "POSITION" not in attributes:
            raise r.fail(f"{pointer}/attributes", "a primitive without POSITION")
        for name in attributes:
            if name != "POSITION":
                scene.dropped[f"{name} attributes"] += 1
        if prim.get("targets"):
            scene.dropped["morph targets (the rest pose is kept)"] += len(prim["targets"])
        positions = r.accessor(attributes["POSITION"], ("VEC3",))
        if "indices" in prim:
            indices = r.indices(prim["indices"])
        else:
            indices = list(range(len(positions)))
        if len(indices) % 3:
            raise r.fail(f"{pointer}/indices", f"{len(indices)} indices do not make whole triangles")
        for i in indices:
            if not 0 <= i < len(positions):
                raise r.fail(f"{pointer}/indices", f"vertex {i} of {len(positions)}")
        owner = node
        if "material" in prim:
            m = prim["material"]
            if not 0 <= m < len(scene.materials):
                raise r.fail(f"{pointer}/material", "no such material")
            if scene.nodes[node].material is None and not any(n == node for _, n in scene.faces):
                scene.nodes[node].material = m
            elif scene.material_of(node) != m:  # another material: a part of the node (R34)
                scene.nodes.append(Node(None, node, material=m))
                owner = len(scene.nodes) - 1
        r.spend(len(indices), pointer)
        base = blocks.get(attributes["POSITION"])
        if base is None:
            r.spend(len(positions), pointer)
            base = blocks[attributes["POSITION"]] = len(scene.positions)
            for p in positions:
                scene.add_vertex((float(p[0]), float(p[1]), float(p[2])), node)
        for t in range(0, len(indices), 3):
            scene.faces.append(([base + indices[t], base + indices[t + 1], base + indices[t + 2]], owner))


def _sample(times: Sequence[float], values: Sequence[tuple[float, ...]], how: str, t: float) -> tuple[float, ...]:
    """A channel's value at time t: held before the first key and after the last,
    linear between (a rotation by normalised linear blend of the quaternions)."""
    if how == "CUBICSPLINE":
        values = values[1::3]  # (in-tangent, value, out-tangent) per key: the values
    k = bisect_right(times, t) - 1
    if k < 0:
        return values[0]
    if k >= len(times) - 1 or how == "STEP":
        return values[min(k, len(values) - 1)]
    a, b = values[k], values[k + 1]
    span = times[k + 1] - times[k]
    u = (t - times[k]) / span if span > 0 else 0.0
    if len(a) == 4 and sum(x * y for x, y in zip(a, b, strict=True)) < 0:
        b = tuple(-x for x in b)  # the shorter way round
    out = tuple(x + (y - x) * u for x, y in zip(a, b, strict=True))
    if len(out) == 4:
        n = math.sqrt(sum(x * x for x in out)) or 1.0
        out = tuple(x / n for x in out)
    return out


def _animations(r: _Reader, scene: Scene, at: dict[int, int]) -> None:
    animations = r.doc.get("animations", [])
    if len(animations) > 1:
        scene.dropped["animations after the first (OB3D keyframes a node one way)"] += len(animations) - 1
    if not animations:
        return
    a, pointer = animations[0], "/animations/0"
    channels: dict[int, dict[str, tuple[list[float], list[tuple[float, ...]], str]]] = {}
    for c, channel in enumerate(a["channels"]):
        target, where = channel["target"], f"{pointer}/channels/{c}"
        if target["path"] == "weights":
            scene.dropped["morph target weight channels"] += 1
            continue
        if "node" not in target:
            continue  # a channel an extension drives
        if target["node"] not in at:
            raise r.fail(f"{where}/target/node", "no such node in the scene")
        if not 0 <= channel["sampler"] < len(a["samplers"]):
            raise r.fail(f"{where}/sampler", "no such sampler")
        sampler = a["samplers"][channel["sampler"]]
        how = sampler.get("interpolation", "LINEAR")
        times = [float(t[0]) for t in r.accessor(sampler["input"], ("SCALAR",))]
        want = ("VEC4",) if target["path"] == "rotation" else ("VEC3",)
        values = [tuple(float(x) for x in v) for v in r.accessor(sampler["output"], want)]
        if target["path"] == "rotation":  # unit quaternions, as far as quantized ones can be: made exactly so
            values = [_unit(q) for q in values]
        if len(values) != len(times) * (3 if how == "CUBICSPLINE" else 1):
            raise r.fail(f"{where}/sampler", f"{len(times)} times and {len(values)} values")
        if any(b < a for a, b in itertools.pairwise(times)) or not all(map(math.isfinite, times)):
            raise r.fail(f"{where}/sampler", "key times that do not increase")
        if how == "STEP":
            scene.dropped["step keyframes (written as linear)"] += 1
        elif how == "CUBICSPLINE":
            scene.dropped["cubic-spline keyframe tangents (written as linear)"] += 1
        channels.setdefault(at[target["node"]], {})[target["path"]] = (times, values, how)
    nodes = r.doc.get("nodes", [])
    by_scene = {v: k for k, v in at.items()}
    for n, paths in channels.items():
        static = nodes[by_scene[n]]
        if "matrix" in static:
            raise r.fail(f"/nodes/{by_scene[n]}", "an animated node with a matrix")
        times = sorted({t for ts, _, _ in paths.values() for t in ts})
        r.spend(len(times), f"/nodes/{by_scene[n]}")
        for t in times:
            trs = [_sample(paths[p][0], paths[p][1], paths[p][2], t) if p in paths else tuple(static.get(p, _STATIC[p]))
                   for p in _PATHS]  # fmt: skip
            scene.nodes[n].keys.append(Key(t, Placement.of_trs(*trs)))


def _unit(q: tuple[float, ...]) -> tuple[float, ...]:
    n = math.sqrt(sum(c * c for c in q))
    return tuple(c / n for c in q) if n > 0 and math.isfinite(n) else q


def _f32(x: float) -> float:
    try:
        return float(struct.unpack("<f", struct.pack("<f", x))[0])
    except OverflowError:  # past float32's range: glTF cannot hold it, and floats() says so
        return math.inf


def _clamp01(x: float, scene: Scene) -> float:
    if not 0.0 <= x <= 1.0:
        scene.dropped["material values outside 0..1 (clamped)"] += 1
    return min(1.0, max(0.0, x)) if math.isfinite(x) else 0.0


def _gltf_material(m: Material, scene: Scene) -> dict[str, Any]:
    out: dict[str, Any] = {"name": m.name}
    pbr: dict[str, Any] = {}
    rgb = m.diffuse or (1.0, 1.0, 1.0)
    alpha = 1.0 if m.opacity is None else m.opacity
    factor = [_clamp01(c, scene) for c in (*rgb, alpha)]
    if factor != [1.0, 1.0, 1.0, 1.0]:
        pbr["baseColorFactor"] = factor
    if m.metallic is not None:
        pbr["metallicFactor"] = _clamp01(m.metallic, scene)
    if m.roughness is not None:
        pbr["roughnessFactor"] = _clamp01(m.roughness, scene)
    if pbr:
        out["pbrMetallicRoughness"] = pbr
    if m.emission is not None and any(m.emission):
        out["emissiveFactor"] = [_clamp01(c, scene) for c in m.emission]
    if alpha < 1.0:
        out["alphaMode"] = "BLEND"
    if m.image is not None:  # a glTF texture needs texture coordinates, which OB3D does not carry
        scene.dropped["texture images (no texture coordinates to map them)"] += 1
    return out


class _Blob:
    """The one buffer: its bytes, views and accessors."""

    def __init__(self) -> None:
        self.data = bytearray()
        self.views: list[dict[str, Any]] = []
        self.accessors: list[dict[str, Any]] = []

    def add(self, data: bytes, target: int | None, **accessor: Any) -> int:
        while len(self.data) % 4:
            self.data.append(0)
        view: dict[str, Any] = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(data)}
        if target is not None:
            view["target"] = target
        self.views.append(view)
        self.data.extend(data)
        self.accessors.append({"bufferView": len(self.views) - 1, **accessor})
        return len(self.accessors) - 1

    def floats(self, rows: Sequence[Sequence[float]], kind: str, target: int | None, bounds: bool) -> int:
        flat = [_f32(x) for row in rows for x in row]
        if not all(math.isfinite(x) for x in flat):
            raise ValueError("a value is not finite (or too large for float32): glTF cannot hold it")
        extra: dict[str, Any] = {}
        if bounds:
            width = len(rows[0])
            columns = [flat[i::width] for i in range(width)]
            extra = {"min": [min(c) for c in columns], "max": [max(c) for c in columns]}
        data = struct.pack(f"<{len(flat)}f", *flat)
        return self.add(data, target, componentType=5126, count=len(rows), type=kind, **extra)


def _trs(node: dict[str, Any], p: Placement) -> bool:
    """Write a placement into a glTF node; False if it is not a TRS glTF could animate."""
    if p.is_identity():
        return True
    trs = p.trs()
    if trs is None:
        node["matrix"] = p.matrix()
        return False
    t, q, s = trs
    if t != (0.0, 0.0, 0.0):
        node["translation"] = list(t)
    if q != (0.0, 0.0, 0.0, 1.0):
        node["rotation"] = list(q)
    if s != (1.0, 1.0, 1.0):
        node["scale"] = list(s)
    return True


def write_gltf(scene: Scene, binary: bool, generator: str) -> bytes:
    """The scene as glTF 2.0: a .glb if ``binary``, else a .gltf with an embedded buffer."""
    scene.cut_loops()  # glTF's nodes are a forest: a loop would leave its nodes in no scene
    if scene.edges:  # glTF has lines, but of a mesh's own vertices in a node: not written yet
        scene.dropped["edges (EDGE records)"] += len(scene.edges)
    blob = _Blob()
    index: dict[int, int] = {}  # scene node -> glTF node (material parts are not nodes)
    gnodes: list[dict[str, Any]] = []
    for i, n in enumerate(scene.nodes):
        if not n.is_part:
            index[i] = len(gnodes)
            gnodes.append({"name": n.name or f"node {i}"})
    # each owner's polygons, by the node (itself or a part) they stand in
    by_owner: dict[int | None, dict[int | None, list[list[int]]]] = {}
    for points, node in scene.faces:
        by_owner.setdefault(scene.owner(node), {}).setdefault(node, []).append(points)
    if None in by_owner:  # polygons of no node: a node of their own
        gnodes.append({"name": "polygons"})
    meshes: list[dict[str, Any]] = []
    mesh_of: dict[int | None, int] = {}
    worlds = scene.world_matrices()

    def world(node: int | None) -> list[float]:
        return worlds[node] if node is not None and 0 <= node < len(worlds) else IDENTITY

    for owner, parts in by_owner.items():
        # the vertices in the owner's space: a vertex of another space is carried over (R33)
        to_owner = inverse(world(owner))
        if to_owner is None:
            raise ValueError(f"node {owner} flattens its space: its polygons cannot be placed in it")
        used = sorted({p for faces in parts.values() for f in faces for p in f})
        local = {p: i for i, p in enumerate(used)}
        pts: list[Vec] = []
        for p in used:
            vnode = scene.node_of_vertex(p)
            if vnode == owner:
                pts.append(scene.positions[p])
            else:
                pts.append(apply(multiply(to_owner, world(vnode)), scene.positions[p]))
        position = blob.floats(pts, "VEC3", 34962, bounds=True)
        primitives = []
        for node, faces in parts.items():
            tris = [local[t] for f in faces for k in range(1, len(f) - 1) for t in (f[0], f[k], f[k + 1])]
            indices = blob.add(struct.pack(f"<{len(tris)}I", *tris), 34963, componentType=5125, count=len(tris),
                               type="SCALAR")  # fmt: skip
            prim: dict[str, Any] = {"attributes": {"POSITION": position}, "indices": indices, "mode": 4}
            m = scene.material_of(node)
            if m is not None:
                prim["material"] = m
            primitives.append(prim)
        meshes.append({"primitives": primitives})
        mesh_of[owner] = len(meshes) - 1
        gnodes[index[owner] if owner is not None else len(gnodes) - 1]["mesh"] = len(meshes) - 1
    cameras: list[dict[str, Any]] = []
    animated: list[int] = []
    roots = []
    for i, n in enumerate(scene.nodes):
        if n.is_part:
            continue
        g = gnodes[index[i]]
        if not all(map(math.isfinite, n.placement.matrix())):  # glTF's numbers are JSON's: finite
            scene.dropped["placements that are not finite numbers (written as none)"] += 1
        elif not _trs(g, n.placement) and n.keys:
            scene.dropped["keyframes of nodes whose axes are not a rotation"] += len(n.keys)
        elif n.keys:
            animated.append(i)
        if n.clone is not None and n.clone in mesh_of and "mesh" not in g:
            g["mesh"] = mesh_of[n.clone]  # the clone draws its source's mesh (R35)
        if n.camera is not None and not (math.isfinite(n.camera.yfov) and n.camera.yfov > 0):
            scene.dropped["cameras whose field of view is not a positive number"] += 1
        elif n.camera is not None:
            perspective: dict[str, Any] = {"yfov": n.camera.yfov, "znear": 0.01}
            if n.camera.aspect is not None and math.isfinite(n.camera.aspect) and n.camera.aspect > 0:
                perspective["aspectRatio"] = n.camera.aspect
            cameras.append({"type": "perspective", "perspective": perspective})
            g["camera"] = len(cameras) - 1
        if n.parent is None or n.parent not in index:
            roots.append(index[i])
        else:
            gnodes[index[n.parent]].setdefault("children", []).append(index[i])
    if None in by_owner:
        roots.append(len(gnodes) - 1)
    animation = _write_animation(scene, animated, index, blob)
    doc: dict[str, Any] = {"asset": {"version": "2.0", "generator": generator}, "scene": 0,
                           "scenes": [{"nodes": roots}], "nodes": gnodes}  # fmt: skip
    if meshes:
        doc["meshes"] = meshes
    if scene.materials:
        doc["materials"] = [_gltf_material(m, scene) for m in scene.materials]
    if cameras:
        doc["cameras"] = cameras
    if animation is not None:
        doc["animations"] = [animation]
    if blob.accessors:
        while len(blob.data) % 4:
            blob.data.append(0)
        doc.update(accessors=blob.accessors, bufferViews=blob.views)
        buffer: dict[str, Any] = {"byteLength": len(blob.data)}
        if not binary:
            buffer["uri"] = "data:application/octet-stream;base64," + base64.b64encode(bytes(blob.data)).decode()
        doc["buffers"] = [buffer]
    # allow_nan=False: NaN and Infinity are not JSON, and every number above was checked to be finite
    text = json.dumps(doc, separators=(",", ":"), allow_nan=False).encode()
    if not binary:
        return text + b"\n"
    text += b" " * (-len(text) % 4)
    chunks = struct.pack("<II", len(text), 0x4E4F534A) + text
    if blob.accessors:
        chunks += struct.pack("<II", len(blob.data), 0x004E4942) + bytes(blob.data)
    return struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks


def _write_animation(scene: Scene, animated: list[int], index: dict[int, int], blob: _Blob) -> dict[str, Any] | None:
    """One animation of the nodes' keyframes: a translation, rotation and scale channel each, linear."""
    channels: list[dict[str, Any]] = []
    samplers: list[dict[str, Any]] = []
    for i in animated:
        keys = [(k.time, k.placement.trs()) for k in scene.nodes[i].keys]
        good = [(t, trs) for t, trs in keys if trs is not None]
        if len(good) < len(keys):
            scene.dropped["keyframes whose axes are not a rotation"] += len(keys) - len(good)
        finite = [(t, trs) for t, trs in good if all(map(math.isfinite, (t, *trs[0], *trs[1], *trs[2])))]
        if len(finite) < len(good):
            scene.dropped["keyframes that are not finite numbers"] += len(good) - len(finite)
            good = finite
        if not good or any(b[0] <= a[0] for a, b in itertools.pairwise(good)):
            if good:
                scene.dropped["keyframed nodes whose times do not increase"] += 1
            continue
        times = blob.floats([(t,) for t, _ in good], "SCALAR", None, bounds=True)
        for k, path in enumerate(_PATHS):
            values = [trs[k] for _, trs in good]
            output = blob.floats(values, "VEC4" if path == "rotation" else "VEC3", None, bounds=False)
            samplers.append({"input": times, "output": output, "interpolation": "LINEAR"})
            channels.append({"sampler": len(samplers) - 1, "target": {"node": index[i], "path": path}})
    return {"channels": channels, "samplers": samplers} if channels else None
