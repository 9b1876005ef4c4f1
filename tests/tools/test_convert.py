"""`ob3d convert` between OBJ and OB3D on real models (../shared/models): the
round trip OBJ -> OB3D -> OBJ keeps every vertex position exactly (as the
double its decimal reads as) and every face; the OB3D written decodes alike
in every codec and validates.  Positions and faces are read from the OBJ
files by this test's own small parser, not by the converter's."""

from __future__ import annotations

import json
import math
import struct
import subprocess
from pathlib import Path

import ob3d
import pytest
from conftest import REPO
from ob3dgen.schema.loader import load_schema
from ob3dgen.targets import BUILT, programs
from ob3dtools.inspect.validate import ERROR, validate
from ob3dtools.scene import obj, sceneio

MODELS = REPO.parent / "shared" / "models"
OBJS = ["cube/cube.obj", "spot/spot_quadrangulated.obj", "teapot/teapot.obj", "stanford-bunny/stanford-bunny.obj"]
needs_models = pytest.mark.skipif(not MODELS.is_dir(), reason="../shared/models is not beside the checkout")
SCHEMA = load_schema(REPO / "schema" / "ob3d.yaml", "schema/ob3d.yaml")


def parse(text: str) -> tuple[list[tuple[float, ...]], list[list[int]]]:
    """Positions and faces (0-based vertex indices) of an OBJ, by the book."""
    positions: list[tuple[float, ...]] = []
    faces: list[list[int]] = []
    for line in text.splitlines():
        parts = line.split("#")[0].split()
        if parts[:1] == ["v"]:
            positions.append(tuple(float(p) for p in parts[1:4]))
        elif parts[:1] == ["f"]:
            refs = [int(p.split("/")[0]) for p in parts[1:]]
            faces.append([i - 1 if i > 0 else len(positions) + i for i in refs])
    return positions, faces


def convert(src: Path, dst: Path, *extra: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["ob3d", "convert", str(src), str(dst), *extra], capture_output=True, text=True)


@needs_models
@pytest.mark.parametrize("name", OBJS)
def test_obj_to_ob3d_and_back_keeps_positions_and_faces(name: str, tmp_path: Path) -> None:
    source = MODELS / name
    positions, faces = parse(source.read_text())
    assert positions and faces
    mesh = obj.read_obj(source.read_text(), name)
    data = ob3d.encode(ob3d.from_json(sceneio.scene_to_json(SCHEMA, mesh)))
    # the OB3D holds each position as the IEEEDOUBLE of the OBJ's decimal
    back = sceneio.doc_to_scene(SCHEMA, ob3d.decode(data))
    assert back.positions == positions
    assert [f for f, _ in back.faces] == faces  # polygons stay polygons: quads are not split
    again = parse(obj.write_obj(back, "test")[0])
    assert again == (positions, faces)
    assert [f for f in validate(SCHEMA, data) if f.severity == ERROR] == []
    if name == "stanford-bunny/stanford-bunny.obj":
        return  # its 69,451 faces are slow through the Python codec's JSON; the others check the codecs
    written = tmp_path / "model.ob3d"
    written.write_bytes(data)
    texts = {"python": subprocess.run(["ob3d", "decode", str(written)], capture_output=True, text=True).stdout}
    for codec, program in programs(REPO / "build").items():
        if program.exists():
            texts[codec] = subprocess.run([str(program), "decode", str(written)], capture_output=True, text=True).stdout
    assert len(set(texts.values())) == 1 and texts["python"].startswith('{"format"'), sorted(texts)
    assert set(texts) >= {"python", *[c for c in BUILT if programs(REPO / "build")[c].exists()]}


@needs_models
def test_the_command_line_reports_what_it_drops(tmp_path: Path) -> None:
    """cube.obj has 4 vt and 6 vn: OB3D has no place for them (its material it carries)."""
    out = tmp_path / "cube.ob3d"
    done = convert(MODELS / "cube" / "cube.obj", out)
    assert done.returncode == 0, done.stderr
    assert done.stderr.splitlines() == [
        "ob3d convert: dropped 6 normals",
        "ob3d convert: dropped 4 texture coordinates",
    ]
    back = tmp_path / "cube.obj"
    assert convert(out, back).returncode == 0
    assert parse(back.read_text()) == parse((MODELS / "cube" / "cube.obj").read_text())


def mtl_statements(text: str) -> dict[str, dict[str, list[str]]]:
    """Each material's statements of a .mtl, by the book: {material: {word: args}}."""
    out: dict[str, dict[str, list[str]]] = {}
    current: dict[str, list[str]] = {}
    for line in text.splitlines():
        word, *args = line.split("#")[0].split() or [""]
        if word == "newmtl":
            current = out.setdefault(" ".join(args), {})
        elif word:
            current[word] = args
    return out


@needs_models
@pytest.mark.parametrize("name", ["cube/cube.obj", "teapot/teapot.obj"])
def test_materials_go_to_attributes_and_textures_and_come_back(name: str, tmp_path: Path) -> None:
    """The .mtl of cube and teapot (Kd 1 1 1, Ka 1 1 1, Ks 0.2 0.2 0.2, Ke 0 0 0, Ni 1.5, Ns 10,
    map_Kd default.png) lands in ATTR and TXTR records, linked from the hierarchy node that
    uses it (R34), and comes back as the same .mtl values and usemtl lines."""
    out = tmp_path / "model.ob3d"
    assert convert(MODELS / name, out).returncode == 0
    shown = subprocess.run(["ob3d", "show", str(out)], capture_output=True, text=True).stdout
    for line in ('OB3D_Name: "default"', "ATTR_Diffuse: [1.0, 1.0, 1.0]", "ATTR_Ambient: [1.0, 1.0, 1.0]",
                 "ATTR_HighlightColour: [0.2, 0.2, 0.2]", "ATTR_IndexRefract: [1.5, 1.5, 1.5]",
                 "ATTR_PhongHighLight: phongpercent=1.0, phongsize=10.0", "ATTR_Opacity: 1.0",
                 'name: "default"', "TXTR_Default: 0", 'TXTR_BitMap: name="default.png", channel=0',
                 "OB3D_Texture: 0"):  # fmt: skip
        assert line in shown, line
    assert [f for f in validate(SCHEMA, out.read_bytes()) if f.severity == ERROR] == []
    back = tmp_path / "back.obj"
    assert convert(out, back).returncode == 0
    text = back.read_text()
    assert "mtllib back.mtl" in text.splitlines()
    original = mtl_statements((MODELS / name).with_name("default.mtl").read_text())["default"]
    again = mtl_statements((tmp_path / "back.mtl").read_text())["default"]
    for word in ("Kd", "Ka", "Ks", "Ke", "Ni", "Ns", "map_Kd"):
        assert [float(x) if word != "map_Kd" else x for x in again[word]] == [
            float(x) if word != "map_Kd" else x for x in original[word]
        ], word
    groups = [line for line in (MODELS / name).read_text().splitlines() if line.startswith("usemtl")]
    assert [line for line in text.splitlines() if line.startswith("usemtl")] == groups


def test_a_second_material_in_a_group_is_a_material_part(tmp_path: Path) -> None:
    """usemtl inside a group that already has faces starts a part of it (R34): an
    unnamed HIER child with its own OB3D_Texture; back in OBJ it is a usemtl line again."""
    (tmp_path / "two.mtl").write_text("newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\nd 0.5\n")
    src = tmp_path / "two.obj"
    src.write_text("mtllib two.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\ng box\nusemtl red\nf 1 2 3\nusemtl blue\nf 3 2 1\n")
    out = tmp_path / "two.ob3d"
    assert convert(src, out).returncode == 0
    scene = sceneio.doc_to_scene(SCHEMA, ob3d.decode(out.read_bytes()))
    assert [(n.name, n.parent, n.material) for n in scene.nodes] == [("box", None, 0), (None, 0, 1)]
    assert [m.name for m in scene.materials] == ["red", "blue"]
    assert scene.materials[1].diffuse == (0.0, 0.0, 1.0) and scene.materials[1].opacity == 0.5
    assert scene.faces == [([0, 1, 2], 0), ([2, 1, 0], 1)]
    back = tmp_path / "back.obj"
    assert convert(out, back).returncode == 0
    lines = [line for line in back.read_text().splitlines() if not line.startswith(("#", "v "))]
    assert lines == ["mtllib back.mtl", "o box", "usemtl red", "f 1 2 3", "usemtl blue", "f 3 2 1"]


def test_single_precision_rounds_to_ieeesingle(tmp_path: Path) -> None:
    src = tmp_path / "tri.obj"
    src.write_text("v 0.1 0.2 0.3\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    out = tmp_path / "tri.ob3d"
    assert convert(src, out, "--float", "single").returncode == 0
    mesh = sceneio.doc_to_scene(SCHEMA, ob3d.decode(out.read_bytes()))
    assert mesh.positions[0] == tuple(struct.unpack(">f", struct.pack(">f", x))[0] for x in (0.1, 0.2, 0.3))
    assert mesh.positions[0] != (0.1, 0.2, 0.3)
    assert b"PREF" not in out.read_bytes()  # IEEESINGLE is COORFLOAT's default: no PREF needed


def test_objects_and_groups_become_a_hierarchy(tmp_path: Path) -> None:
    src = tmp_path / "two.obj"
    src.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\no car\ng wheel\nf 1 2 3\ng body\nf 2 4 3\nf -1 -2 -3\n")
    out = tmp_path / "two.ob3d"
    assert convert(src, out).returncode == 0
    mesh = sceneio.doc_to_scene(SCHEMA, ob3d.decode(out.read_bytes()))
    assert [(n.name, n.parent) for n in mesh.nodes] == [("car", None), ("wheel", 0), ("body", 0)]
    assert mesh.faces == [([0, 1, 2], 1), ([1, 3, 2], 2), ([3, 2, 1], 2)]
    shown = subprocess.run(["ob3d", "show", str(out)], capture_output=True, text=True).stdout
    assert 'OB3D_Name: "wheel"' in shown and "HIER_Type: HT_OBJECT (2)" in shown


@pytest.mark.parametrize(
    ("text", "line", "words"),
    [
        ("v 0 0 0\nv 1 0 0\nf 1 2 9\n", 3, "vertex 9 of 2 defined so far"),
        ("v 0 0 zero\n", 1, "not a number"),
        ("v 0 0\n", 1, "a vertex has 2 numbers"),
        ("v 0 0 0\nf 1 1\n", 2, "a face of 2 vertices"),
        ("v 0 0 0\nf 1 0 1\n", 2, "vertex 0 of 1"),
        ("v 0 0 nan\n", 1, "not finite"),
    ],
)
def test_a_broken_obj_is_one_line_and_no_output(tmp_path: Path, text: str, line: int, words: str) -> None:
    src = tmp_path / "bad.obj"
    src.write_text(text)
    out = tmp_path / "bad.ob3d"
    done = convert(src, out)
    assert done.returncode == 1 and not out.exists()
    assert done.stderr.startswith(f"bad-obj at {src}:{line}: ") and words in done.stderr, done.stderr
    assert len(done.stderr.splitlines()) == 1


def test_an_unknown_format_is_a_usage_error(tmp_path: Path) -> None:
    src = tmp_path / "a.xyz"
    src.write_text("")
    done = convert(src, tmp_path / "b.ob3d")
    assert done.returncode == 2 and "give --from or --to" in done.stderr


def test_a_negative_zero_keeps_its_sign_through_the_reader() -> None:
    """Regression: the OB3D reader once read each coordinate as ``float(x or 0.0)``, so a -0.0
    (IEEE bits 80000000) came back as 0.0 and a converted file lost the sign bit; the Blender
    extension's byte-for-byte round trip of the teapot found it."""
    # VERT, one record: VERT_Position (0x00010000) at (1, -0, -0.5) as IEEESINGLE, the default variant
    body = struct.pack(">III", 1, 1, 0x00010000) + struct.pack(">fff", 1.0, -0.0, -0.5)
    data = b"FORM" + struct.pack(">I", 4 + 8 + len(body)) + b"OB3D" + b"VERT" + struct.pack(">I", len(body)) + body
    scene = sceneio.doc_to_scene(SCHEMA, ob3d.decode(data))
    [(x, y, z)] = scene.positions
    assert (x, z) == (1.0, -0.5) and y == 0.0 and math.copysign(1.0, y) == -1.0
    again = json.loads(
        ob3d.to_json(ob3d.decode(ob3d.encode(ob3d.from_json(sceneio.scene_to_json(SCHEMA, scene, "single")))))
    )
    [vert] = [c for c in again["chunks"] if c["id"] == "VERT"]
    assert vert["records"][0]["tags"][0]["position"] == ["3f800000", "80000000", "bf000000"]


def _round_trip(scene: sceneio.Scene, prefs: str | None = None) -> sceneio.Scene:
    """A scene written as OB3D, its PREF text replaced by ``prefs`` (when given), and read back."""
    doc = json.loads(sceneio.scene_to_json(SCHEMA, scene, "single"))
    if prefs is not None:
        doc["chunks"] = [c for c in doc["chunks"] if c["id"] != "PREF"]
        doc["chunks"].insert(0, {"id": "PREF", "Prefs": prefs})
    return sceneio.doc_to_scene(SCHEMA, ob3d.decode(ob3d.encode(ob3d.from_json(json.dumps(doc)))))


def _animated(times: list[float], fov: float) -> sceneio.Scene:
    from ob3dtools.scene.scene import Camera, Key, Node, Placement, Scene

    keys = [Key(t, Placement(origin=(float(i), 0.0, 0.0))) for i, t in enumerate(times)]
    return Scene(nodes=[Node("n", None, keys=keys, camera=Camera(fov))])


def test_times_in_frames_and_angles_in_degrees_are_read_in_seconds_and_radians() -> None:
    """R41: t frames are (t - STARTFRAME) / FRAMERATE seconds; a degree is pi/180 radians. FRAMES and
    DEGREES are the defaults, so a file that says neither is read so too (STARTFRAME 1, FRAMERATE 60)."""
    frames = _animated([26.0, 51.0], 90.0)
    read = _round_trip(frames, "TIMEUNITS=FRAMES\nFRAMERATE=25\nSTARTFRAME=1\nANGLEUNITS=DEGREES\n")
    [n] = read.nodes
    assert [k.time for k in n.keys] == [1.0, 2.0]  # (26 - 1) / 25, (51 - 1) / 25
    assert n.camera is not None and n.camera.yfov == pytest.approx(math.pi / 2, rel=1e-15)
    [n] = _round_trip(_animated([61.0, 121.0], 45.0), "").nodes  # the defaults
    assert [k.time for k in n.keys] == [1.0, 2.0] and n.camera is not None
    assert n.camera.yfov == pytest.approx(math.pi / 4, rel=1e-15)
    [n] = _round_trip(_animated([0.5, 1.25], 0.75)).nodes  # as the converter writes: seconds and radians
    assert [k.time for k in n.keys] == [0.5, 1.25] and n.camera is not None and n.camera.yfov == 0.75


def test_a_frame_rate_that_is_not_a_positive_number_gives_no_times() -> None:
    for rate in ("0", "-25", "ABC"):
        scene = _round_trip(_animated([26.0, 51.0], 1.0), f"TIMEUNITS=FRAMES\nFRAMERATE={rate}\nANGLEUNITS=RADIANS\n")
        assert scene.nodes[0].keys == [], rate
        assert scene.dropped["keyframes whose time cannot be read in SECONDS"] == 1, (rate, scene.dropped)


def test_edges_go_through_ob3d_and_out_to_obj_as_lines() -> None:
    from ob3dtools.scene.scene import Scene

    scene = Scene(edges=[(0, 1), (1, 2)])
    for p in ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (1.0, 1.0, 0.0)):
        scene.add_vertex(p)
    again = _round_trip(scene)
    assert again.edges == [(0, 1), (1, 2)]
    lines = [line for line in obj.obj_lines(again, "test") if line.startswith("l ")]
    assert lines == ["l 1 2\n", "l 2 3\n"]  # OBJ counts from 1
    scene.edges.append((2, 7))
    broken = _round_trip(scene)
    assert broken.edges == [(0, 1), (1, 2)] and broken.dropped["edges naming a vertex that is not there"] == 1
