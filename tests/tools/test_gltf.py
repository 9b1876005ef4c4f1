"""glTF 2.0 through OB3D and back, on the Khronos sample models in
../shared/models: the triangle count, the node hierarchy and the world-space
triangles survive (within float32), every glTF written passes the Khronos
glTF-Validator with no error, and every OB3D written decodes alike in every
codec and validates.  The expected world-space triangles are computed here,
with numpy, from the source glTF's own JSON and buffers."""

from __future__ import annotations

import base64
import json
import shutil
import struct
import subprocess
from pathlib import Path

import numpy as np
import ob3d
import pytest
from conftest import REPO
from ob3dgen.schema.loader import load_schema
from ob3dgen.targets import programs
from ob3dtools.inspect.validate import ERROR, validate
from ob3dtools.scene import gltf, sceneio
from ob3dtools.scene.scene import Scene

MODELS = REPO.parent / "shared" / "models"
GLTFS = ["Box/Box.gltf", "BoxAnimated/BoxAnimated.gltf", "SimpleMeshes/SimpleMeshes.gltf",
         "BoxTextured/BoxTextured.gltf", "CesiumMilkTruck/CesiumMilkTruck.gltf"]  # fmt: skip
needs_models = pytest.mark.skipif(not MODELS.is_dir(), reason="../shared/models is not beside the checkout")
NODE_PREFIX = REPO / "build" / "node"
HAVE_VALIDATOR = shutil.which("node") is not None and (NODE_PREFIX / "node_modules" / "gltf-validator").is_dir()
SCHEMA = load_schema(REPO / "schema" / "ob3d.yaml", "schema/ob3d.yaml")


def khronos(path: Path) -> dict:  # type: ignore[type-arg]
    done = subprocess.run(["node", str(REPO / "tests" / "data" / "gltf_validate.cjs"), str(path), str(NODE_PREFIX)],
                          capture_output=True, text=True, check=True)  # fmt: skip
    report: dict = json.loads(done.stdout)  # type: ignore[type-arg]
    return report


def world_triangles(path: Path) -> tuple[list[tuple[str, int | None]], np.ndarray, list[np.ndarray]]:
    """(node name, parent) in depth-first order, every triangle's corners in
    world space, and each node's local matrix, computed from the glTF by this test."""
    doc = json.loads(path.read_text())
    blobs = []
    for b in doc["buffers"]:
        uri = b["uri"]
        embedded = uri.startswith("data:")
        blobs.append(base64.b64decode(uri.split(",", 1)[1]) if embedded else (path.parent / uri).read_bytes())

    def read(index: int) -> np.ndarray:
        a = doc["accessors"][index]
        view = doc["bufferViews"][a["bufferView"]]
        dtype = {5121: "<u1", 5123: "<u2", 5125: "<u4", 5126: "<f4"}[a["componentType"]]
        width = {"SCALAR": 1, "VEC3": 3}[a["type"]]
        item = np.dtype(dtype).itemsize * width
        stride = view.get("byteStride", item)
        start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
        raw = blobs[view["buffer"]]
        rows = [np.frombuffer(raw, dtype, width, start + i * stride) for i in range(a["count"])]
        return np.array(rows, dtype=np.float64)

    def local(node: dict) -> np.ndarray:  # type: ignore[type-arg]
        if "matrix" in node:
            return np.array(node["matrix"], dtype=np.float64).reshape(4, 4).T
        x, y, z, w = node.get("rotation", [0, 0, 0, 1])
        r = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                      [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                      [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])  # fmt: skip
        m = np.eye(4)
        m[:3, :3] = r @ np.diag(node.get("scale", [1, 1, 1]))
        m[:3, 3] = node.get("translation", [0, 0, 0])
        return m

    names: list[tuple[str, int | None]] = []
    tris: list[np.ndarray] = []
    locals_: list[np.ndarray] = []

    def visit(i: int, parent: int | None, world: np.ndarray) -> None:
        node = doc["nodes"][i]
        world = world @ local(node)
        names.append((node.get("name") or f"node {i}", parent))
        locals_.append(local(node))
        me = len(names) - 1
        if "mesh" in node:
            for prim in doc["meshes"][node["mesh"]]["primitives"]:
                pos = read(prim["attributes"]["POSITION"])
                pos = (world @ np.c_[pos, np.ones(len(pos))].T).T[:, :3]
                idx = read(prim["indices"]).astype(int).ravel() if "indices" in prim else np.arange(len(pos))
                tris.append(pos[idx].reshape(-1, 3, 3))
        for c in node.get("children", []):
            visit(c, me, world)

    for root in doc["scenes"][doc.get("scene", 0)]["nodes"]:
        visit(root, None, np.eye(4))
    return names, np.concatenate(tris), locals_


def hierarchy(scene: Scene) -> list[tuple[str, int | None]]:
    """(name, parent) of a scene's nodes, material parts (R34) left out."""
    kept = [i for i, n in enumerate(scene.nodes) if not n.is_part]
    where = {i: k for k, i in enumerate(kept)}
    return [(scene.nodes[i].name or "", where.get(scene.nodes[i].parent)) for i in kept]  # type: ignore[arg-type]


def _sorted(tris: np.ndarray) -> np.ndarray:
    """Triangles in a canonical order, so two lists of them compare as sets."""
    rounded = np.round(tris.reshape(len(tris), 9), 4)
    return tris.reshape(len(tris), 9)[np.lexsort(rounded.T[::-1])]


@needs_models
@pytest.mark.parametrize("name", GLTFS)
def test_gltf_to_ob3d_and_back_keeps_triangles_hierarchy_and_world_geometry(name: str, tmp_path: Path) -> None:
    source = MODELS / name
    names, want, matrices = world_triangles(source)
    mesh = gltf.read_gltf(source, source.read_bytes())
    data = ob3d.encode(ob3d.from_json(sceneio.scene_to_json(SCHEMA, mesh)))
    assert [f for f in validate(SCHEMA, data) if f.severity == ERROR] == []
    back = sceneio.doc_to_scene(SCHEMA, ob3d.decode(data))
    assert hierarchy(back) == names
    # each node's placement is in the OB3D (R33), the vertices in its own space
    placed = [np.array(n.placement.matrix()).reshape(4, 4).T for n in back.nodes if not n.is_part]
    assert all(np.allclose(a, b, atol=1e-6) for a, b in zip(placed, matrices, strict=True)), name
    drawn = np.array([pts for pts, _ in back.world_faces()], dtype=np.float64)
    assert np.allclose(_sorted(drawn), _sorted(want), atol=1e-5 * max(1.0, float(np.abs(want).max())))
    for suffix in (".gltf", ".glb"):
        out = tmp_path / f"model{suffix}"
        out.write_bytes(gltf.write_gltf(back, suffix == ".glb", "test"))
        again = gltf.read_gltf(out, out.read_bytes())
        assert hierarchy(again) == names
        got = np.array([pts for pts, _ in again.world_faces()], dtype=np.float64)
        assert len(got) == len(want)  # the triangle count, as drawn
        scale = max(1.0, float(np.abs(want).max()))
        assert np.allclose(_sorted(got), _sorted(want), atol=1e-5 * scale), name
        if HAVE_VALIDATOR:
            report = khronos(out)
            assert report["errors"] == 0, report
    written = tmp_path / "model.ob3d"
    written.write_bytes(data)
    texts = {"python": subprocess.run(["ob3d", "decode", str(written)], capture_output=True, text=True).stdout}
    for codec, program in programs(REPO / "build").items():
        if program.exists():
            texts[codec] = subprocess.run([str(program), "decode", str(written)], capture_output=True, text=True).stdout
    assert len(set(texts.values())) == 1


@pytest.mark.skipif(not HAVE_VALIDATOR, reason="needs node and gltf-validator (scripts/setup.sh puts it in build/node)")
def test_the_validator_is_really_run() -> None:
    """The check above would pass vacuously with a validator that accepts anything."""
    broken = REPO / "build" / "broken.gltf"
    broken.parent.mkdir(exist_ok=True)
    broken.write_text(json.dumps({"asset": {"version": "2.0"}, "scenes": [{"nodes": [5]}], "scene": 0, "nodes": []}))
    assert khronos(broken)["errors"] >= 1
    broken.unlink()


@needs_models
def test_the_command_line_reports_what_it_drops(tmp_path: Path) -> None:
    out = tmp_path / "truck.ob3d"
    done = subprocess.run(["ob3d", "convert", str(MODELS / "CesiumMilkTruck" / "CesiumMilkTruck.gltf"), str(out)],
                          capture_output=True, text=True)  # fmt: skip
    assert done.returncode == 0, done.stderr
    # the wheels' mesh is stored once (R35), so its NORMAL is met once: 4 of the 5 uses
    assert done.stderr.splitlines() == [
        "ob3d convert: dropped 4 NORMAL attributes",
        "ob3d convert: dropped 4 TEXCOORD_0 attributes",
        "ob3d convert: dropped 2 embedded images (their name is kept)",
    ]


def _accessor_count(doc: dict, index: int) -> int:  # type: ignore[type-arg]
    return int(doc["accessors"][index]["count"])


@needs_models
def test_a_mesh_used_twice_is_stored_once_and_the_second_node_is_a_clone(tmp_path: Path) -> None:
    """CesiumMilkTruck's two wheel nodes share mesh 0: OB3D holds its vertices once and
    the second node's OB3D_Clone names the first (R35); back in glTF both use one mesh."""
    source = MODELS / "CesiumMilkTruck" / "CesiumMilkTruck.gltf"
    doc = json.loads(source.read_text())
    distinct = {n["mesh"] for n in doc["nodes"] if "mesh" in n}
    want_vertices = sum(_accessor_count(doc, p["attributes"]["POSITION"]) for m in distinct
                        for p in doc["meshes"][m]["primitives"])  # fmt: skip
    data = ob3d.encode(ob3d.from_json(sceneio.scene_to_json(SCHEMA, gltf.read_gltf(source, source.read_bytes()))))
    back = sceneio.doc_to_scene(SCHEMA, ob3d.decode(data))
    assert len(back.positions) == want_vertices
    names = [n.name for n in back.nodes]
    assert back.nodes[names.index("Wheels.001")].clone == names.index("Wheels")
    assert not any(node == names.index("Wheels.001") for _, node in back.faces)
    written = json.loads(gltf.write_gltf(back, False, "test"))
    by_name = {n["name"]: n for n in written["nodes"]}
    assert by_name["Wheels"]["mesh"] == by_name["Wheels.001"]["mesh"]
    assert len(written["meshes"]) == len(distinct)


@needs_models
def test_gltf_materials_become_attributes_and_primitives_in_another_material_parts(tmp_path: Path) -> None:
    """The truck's four materials go to ATTR (name, base colour as ATTR_Diffuse, alpha as
    ATTR_Opacity, metallic/roughness as ATTR_SpecHighLight) and TXTR; its body's second and
    third primitives are material parts (R34); back in glTF each primitive has its material."""
    source = MODELS / "CesiumMilkTruck" / "CesiumMilkTruck.gltf"
    doc = json.loads(source.read_text())
    data = ob3d.encode(ob3d.from_json(sceneio.scene_to_json(SCHEMA, gltf.read_gltf(source, source.read_bytes()))))
    back = sceneio.doc_to_scene(SCHEMA, ob3d.decode(data))
    f32 = lambda x: struct.unpack(">f", struct.pack(">f", x))[0]  # noqa: E731
    assert [m.name for m in back.materials] == [m["name"] for m in doc["materials"]]
    for got, m in zip(back.materials, doc["materials"], strict=True):
        rgba = m["pbrMetallicRoughness"].get("baseColorFactor", [1, 1, 1, 1])
        assert got.diffuse == tuple(f32(c) for c in rgba[:3]) and got.opacity == f32(rgba[3])
        assert got.metallic == f32(m["pbrMetallicRoughness"].get("metallicFactor", 1.0))
    parts = [n for n in back.nodes if n.is_part]
    body = [n.name for n in back.nodes].index("Cesium_Milk_Truck")
    assert [(n.parent, n.material) for n in parts] == [(body, 2), (body, 3)]
    assert back.nodes[body].material == 1
    written = json.loads(gltf.write_gltf(back, False, "test"))
    truck = next(n for n in written["nodes"] if n["name"] == "Cesium_Milk_Truck")
    original = doc["meshes"][doc["nodes"][4]["mesh"]]["primitives"]
    assert [p["material"] for p in written["meshes"][truck["mesh"]]["primitives"]] == [p["material"] for p in original]
    assert [m["name"] for m in written["materials"]] == [m["name"] for m in doc["materials"]]


def _channels(path: Path) -> dict[tuple[str, str], tuple[np.ndarray, np.ndarray]]:
    """(node name, path) -> (times, values) of a glTF's first animation, read by this test."""
    doc = json.loads(path.read_text())
    (buffer,) = doc["buffers"]
    raw = base64.b64decode(buffer["uri"].split(",", 1)[1]) if buffer["uri"].startswith("data:") else (
        path.parent / buffer["uri"]).read_bytes()  # fmt: skip

    def read(index: int) -> np.ndarray:
        a = doc["accessors"][index]
        view = doc["bufferViews"][a["bufferView"]]
        width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}[a["type"]]
        start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
        return np.frombuffer(raw, "<f4", a["count"] * width, start).reshape(a["count"], width).astype(np.float64)

    a = doc["animations"][0]
    out = {}
    for c in a["channels"]:
        sampler = a["samplers"][c["sampler"]]
        node = doc["nodes"][c["target"]["node"]]
        out[(node.get("name") or f"node {c['target']['node']}", c["target"]["path"])] = (
            read(sampler["input"]), read(sampler["output"]))
    return out


@needs_models
def test_animation_becomes_keyframes_and_comes_back(tmp_path: Path) -> None:
    """BoxAnimated's translation and rotation channels become OB3D_TimeStamp keyframes of
    HIER_LocalOrigin and HIER_Axes in seconds (R36), and come back as channels whose values
    at the original key times are the original values (a quaternion up to its sign)."""
    source = MODELS / "BoxAnimated" / "BoxAnimated.gltf"
    ob3d_file, out = tmp_path / "box.ob3d", tmp_path / "box.gltf"
    assert subprocess.run(["ob3d", "convert", str(source), str(ob3d_file)], capture_output=True).returncode == 0
    shown = subprocess.run(["ob3d", "show", str(ob3d_file)], capture_output=True, text=True).stdout
    assert '"TIMEUNITS=SECONDS"' in shown and "OB3D_TimeStamp: 1.25 seconds" in shown
    assert "OB3D_Interpolation: LINEAR" in shown
    assert subprocess.run(["ob3d", "convert", str(ob3d_file), str(out)], capture_output=True).returncode == 0
    want, got = _channels(source), _channels(out)
    for (node, path), (times, values) in want.items():
        again_times, again = got[(node, path)]
        for t, v in zip(times, values, strict=True):
            k = int(np.argmin(np.abs(again_times - t)))
            assert abs(again_times[k] - t) < 1e-6, (node, path, t)
            w = again[k]
            assert np.allclose(w, v, atol=1e-6) or (path == "rotation" and np.allclose(w, -v, atol=1e-6)), (node, t)
    if HAVE_VALIDATOR:
        assert khronos(out)["errors"] == 0


def test_a_camera_becomes_an_observer_and_comes_back(tmp_path: Path) -> None:
    """A perspective camera is an OBSV record naming its node, its yfov in RADIANS
    (R36) and its aspect ratio as the recording medium's width over height."""
    camera = {"type": "perspective", "perspective": {"yfov": 0.7, "aspectRatio": 1.5, "znear": 0.1}}
    doc = {"scene": 0, "scenes": [{"nodes": [0]}], "cameras": [camera],
           "nodes": [{"name": "eye", "camera": 0, "translation": [0, 1, 5]}]}  # fmt: skip
    src = _gltf(tmp_path, doc, "camera.gltf")
    mid, out = tmp_path / "camera.ob3d", tmp_path / "camera.glb"
    done = subprocess.run(["ob3d", "convert", str(src), str(mid)], capture_output=True, text=True)
    assert done.returncode == 0 and "ob3d convert: dropped 1 camera clip planes" in done.stderr.splitlines()
    shown = subprocess.run(["ob3d", "show", str(mid)], capture_output=True, text=True).stdout
    for line in ('"ANGLEUNITS=RADIANS"', "OBSV_ObserverHierarchy: 0", "OBSV_FieldofView: 0.7 radians",
                 "OBSV_RecordingMedium: recwidth=1.5, recheight=1.0", "HIER_LocalOrigin: [0.0, 1.0, 5.0]"):  # fmt: skip
        assert line in shown, line
    assert subprocess.run(["ob3d", "convert", str(mid), str(out)], capture_output=True).returncode == 0
    back = gltf.read_gltf(out, out.read_bytes())
    camera = back.nodes[0].camera
    assert camera is not None and camera.yfov == struct.unpack(">f", struct.pack(">f", 0.7))[0]
    assert camera.aspect == 1.5
    if HAVE_VALIDATOR:
        assert khronos(out)["errors"] == 0


def _gltf(tmp_path: Path, doc: dict, name: str = "bad.gltf") -> Path:  # type: ignore[type-arg]
    path = tmp_path / name
    path.write_text(json.dumps({"asset": {"version": "2.0"}, **doc}))
    return path


TRIANGLE = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
DATA = "data:application/octet-stream;base64," + base64.b64encode(TRIANGLE).decode()
GOOD = {
    "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "buffers": [{"byteLength": 36, "uri": DATA}],
}


@pytest.mark.parametrize(
    ("change", "pointer", "words"),
    [
        ({"buffers": [{"byteLength": 36, "uri": "missing.bin"}]}, "/buffers/0/uri", "cannot read 'missing.bin'"),
        ({"accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC2"}]}, "/accessors/0/type",
         "VEC2 where VEC3 belongs"),
        ({"accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"}]}, "/accessors/0",
         "4 elements run past the end"),
        ({"nodes": [{"mesh": 3}]}, "/meshes/3", "no such mesh"),
        ({"scenes": [{"nodes": [7]}]}, "/nodes/7", "no such node"),
    ],
)
def test_a_broken_gltf_is_one_line_and_no_output(tmp_path: Path, change: dict, pointer: str, words: str) -> None:  # type: ignore[type-arg]
    src = _gltf(tmp_path, {**GOOD, **change})
    out = tmp_path / "out.ob3d"
    done = subprocess.run(["ob3d", "convert", str(src), str(out)], capture_output=True, text=True)
    assert done.returncode == 1 and not out.exists()
    assert done.stderr.startswith(f"bad-gltf at {src}: {pointer}: ") and words in done.stderr, done.stderr
    ok = _gltf(tmp_path, GOOD, "good.gltf")
    assert subprocess.run(["ob3d", "convert", str(ok), str(out)], capture_output=True).returncode == 0


def test_a_truncated_glb(tmp_path: Path) -> None:
    whole = gltf.write_gltf(Scene(positions=[(0, 0, 0), (1, 0, 0), (0, 1, 0)], faces=[([0, 1, 2], None)]), True, "t")
    cut = tmp_path / "cut.glb"
    cut.write_bytes(whole[: len(whole) - 10])
    done = subprocess.run(["ob3d", "convert", str(cut), str(tmp_path / "x.ob3d")], capture_output=True, text=True)
    assert done.returncode == 1 and done.stderr.startswith(f"bad-gltf at {cut}: ") and "bytes" in done.stderr


@needs_models
def test_values_of_the_wrong_shape_are_located_lines_never_a_traceback() -> None:
    """Every value of BoxAnimated.gltf replaced, one at a time, by values of
    other shapes: each read either succeeds or fails with a located
    bad-gltf line (regression: a list where an object belongs, a string
    rotation and a scene index past the scenes raised Python exceptions)."""
    import copy
    import random

    source = MODELS / "BoxAnimated" / "BoxAnimated.gltf"
    base = json.loads(source.read_text())
    paths: list[list[object]] = []

    def walk(value: object, path: list[object]) -> None:
        paths.append(path)
        if isinstance(value, dict):
            for k, v in value.items():
                walk(v, [*path, k])
        elif isinstance(value, list):
            for i, v in enumerate(value):
                walk(v, [*path, i])

    walk(base, [])
    rng = random.Random(14)
    for _ in range(400):
        doc = copy.deepcopy(base)
        path = rng.choice(paths[1:])
        target = doc
        for step in path[:-1]:
            target = target[step]
        target[path[-1]] = rng.choice([None, "x", -1, 10**12, [], {}, 1.5, True, [1, 2], 0, 3])
        try:
            gltf.read_gltf(source, json.dumps(doc).encode())
        except gltf.GltfError as exc:
            assert str(exc).startswith(f"bad-gltf at {source}: "), exc


@needs_models
def test_a_gltf_scene_goes_to_obj_in_world_space_with_its_clones_drawn(tmp_path: Path) -> None:
    """CesiumMilkTruck -> OB3D -> OBJ: the OBJ's faces are the triangles glTF draws
    (3,624, the cloned wheel included: R35), where it draws them (R33), as this test
    computes them from the glTF itself."""
    source = MODELS / "CesiumMilkTruck" / "CesiumMilkTruck.gltf"
    _, want, _ = world_triangles(source)
    mid, out = tmp_path / "truck.ob3d", tmp_path / "truck.obj"
    for a, b in ((source, mid), (mid, out)):
        done = subprocess.run(["ob3d", "convert", str(a), str(b)], capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
    positions: list[list[float]] = []
    faces: list[list[int]] = []
    for line in out.read_text().splitlines():
        word, *args = line.split() or [""]
        if word == "v":
            positions.append([float(x) for x in args])
        elif word == "f":
            faces.append([int(x) - 1 for x in args])
    got = np.array([[positions[i] for i in f] for f in faces])
    assert len(got) == len(want) == 3624
    assert np.allclose(_sorted(got), _sorted(want), atol=1e-5 * max(1.0, float(np.abs(want).max())))
    assert (tmp_path / "truck.mtl").read_text().count("newmtl ") == 4


def test_names_outside_latin1_are_kept_as_question_marks_and_reported(tmp_path: Path) -> None:
    """OB3D text is ISO-8859-1 (R9): a glTF node named "車 wheel" is written "? wheel",
    and the converter says so (regression: it was a traceback from the encoder)."""
    src = _gltf(tmp_path, {"scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"name": "車 wheel"}]}, "named.gltf")
    out = tmp_path / "named.ob3d"
    done = subprocess.run(["ob3d", "convert", str(src), str(out)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stderr.splitlines() == ["ob3d convert: dropped 1 characters outside ISO-8859-1 in names (written as ?)"]
    assert sceneio.doc_to_scene(SCHEMA, ob3d.decode(out.read_bytes())).nodes[0].name == "? wheel"
