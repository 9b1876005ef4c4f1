"""The tools around the codecs on hostile input (issue 31): convert, info, iff,
show, validate and the CLI's I/O. Every input is built here; each test is named
after what it pins, and none may end in a traceback, a hang or a read outside
the input's folder."""

from __future__ import annotations

import json
import os
import signal
import stat
import struct
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from conftest import REPO

TIMEOUT = 60  # a hang is a failure: what took minutes before each fix takes a second or two now

TRIANGLE = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)


def run(
    *args: str, stdin: bytes | None = None, cwd: Path | None = None, env: dict[str, str] | None = None
) -> subprocess.CompletedProcess[str]:
    done = subprocess.run(["ob3d", *args], input=stdin.decode("latin-1") if stdin is not None else None,
                          capture_output=True, text=True, timeout=TIMEOUT, cwd=cwd, env=env)  # fmt: skip
    assert "Traceback" not in done.stderr, done.stderr
    return done


def gltf(uri: str | None = "tri.bin", **extra: Any) -> dict[str, Any]:
    """One triangle whose buffer is ``uri``."""
    buffer: dict[str, Any] = {"byteLength": len(TRIANGLE)}
    if uri is not None:
        buffer["uri"] = uri
    return {"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
            "bufferViews": [{"buffer": 0, "byteLength": len(TRIANGLE)}], "buffers": [buffer], **extra}  # fmt: skip


def write_json(path: Path, doc: Any) -> Path:
    path.write_text(json.dumps(doc))
    return path


def ob3d_file(path: Path, chunks: list[dict[str, Any]]) -> Path:
    """An OB3D file of these OB3D-JSON chunks, through `ob3d encode`."""
    source = write_json(path.with_suffix(".json"), {"format": "OB3D-JSON/1", "chunks": chunks})
    done = run("encode", str(source), "-o", str(path))
    assert done.returncode == 0, done.stderr
    return path


def single(x: float) -> str:
    return struct.pack(">f", x).hex()


def vertices(*points: tuple[float, float, float], parent: int | None = None) -> dict[str, Any]:
    records = []
    for p in points:
        tags: list[dict[str, Any]] = [{"tag": "VERT_Position", "position": [single(c) for c in p]}]
        if parent is not None:
            tags.append({"tag": "OB3D_Parent", "parent": parent})
        records.append({"tags": tags})
    return {"id": "VERT", "records": records}


def polygons(*faces: list[int], parent: int | None = None) -> dict[str, Any]:
    tags = [[{"tag": "PRIM_Points", "points": f}] + ([{"tag": "OB3D_Parent", "parent": parent}] if parent is not None
            else []) for f in faces]  # fmt: skip
    return {"id": "PRIM", "records": [{"tags": t} for t in tags]}


def node(name: str | None = None, parent: int | None = None, texture: int | None = None) -> dict[str, Any]:
    tags: list[dict[str, Any]] = [{"tag": "OB3D_Name", "name": name}] if name is not None else []
    tags.append({"tag": "HIER_Type", "type": 2})
    if parent is not None:
        tags.append({"tag": "OB3D_Parent", "parent": parent})
    if texture is not None:
        tags.append({"tag": "OB3D_Texture", "texture": texture})
    return {"tags": tags}


def material(name: str, diffuse: list[Any]) -> list[dict[str, Any]]:
    """An ATTR and a TXTR chunk of one material."""
    return [{"id": "ATTR", "records": [{"tags": [{"tag": "OB3D_Name", "name": name},
                                                 {"tag": "ATTR_Diffuse", "diffuse": diffuse}]}]},
            {"id": "TXTR", "records": [{"name": name, "tags": [{"tag": "TXTR_Default", "attindex": 0}]}]}]  # fmt: skip


# ------------------------------------------------------------ files a model names


@pytest.mark.parametrize("uri", ["/etc/passwd", "../secret/tri.bin", "sub/../../secret/tri.bin", "link.bin",
                                 "/dev/zero", "file:///etc/passwd", "%2E%2E/secret/tri.bin"])  # fmt: skip
def test_gltf_buffer_uri_outside_the_folder_is_refused_unread(tmp_path: Path, uri: str) -> None:
    secret = tmp_path / "secret"
    secret.mkdir()
    (secret / "tri.bin").write_bytes(TRIANGLE)
    model = tmp_path / "model"
    model.mkdir()
    (model / "sub").mkdir()
    (model / "link.bin").symlink_to(secret / "tri.bin")  # a link inside that leads outside
    out = tmp_path / "out.ob3d"
    done = run("convert", str(write_json(model / "m.gltf", gltf(uri))), str(out))
    assert done.returncode == 1 and not out.exists(), done.stderr
    assert done.stderr.startswith(f"bad-gltf at {model / 'm.gltf'}: /buffers/0/uri: "), done.stderr
    assert len(done.stderr.splitlines()) == 1


def test_gltf_buffer_that_is_a_fifo_is_refused_without_waiting(tmp_path: Path) -> None:
    os.mkfifo(tmp_path / "tri.bin")  # nothing will ever write to it: opening it to read would wait for ever
    done = run("convert", str(write_json(tmp_path / "m.gltf", gltf())), str(tmp_path / "out.ob3d"))
    assert done.returncode == 1 and "'tri.bin' is not a regular file" in done.stderr, done.stderr


def test_gltf_buffer_uri_is_percent_decoded(tmp_path: Path) -> None:
    (tmp_path / "Box With Spaces.bin").write_bytes(TRIANGLE)
    out = tmp_path / "out.ob3d"
    done = run("convert", str(write_json(tmp_path / "m.gltf", gltf("Box%20With%20Spaces.bin"))), str(out))
    assert done.returncode == 0, done.stderr
    assert run("info", str(out)).stdout.count("vertices: 3, polygons: 1") == 1


def test_gltf_buffer_uri_with_a_nul_is_one_line(tmp_path: Path) -> None:
    done = run("convert", str(write_json(tmp_path / "m.gltf", gltf("tri\u0000.bin"))), str(tmp_path / "o.ob3d"))
    assert done.returncode == 1 and "a file name with a NUL byte" in done.stderr, done.stderr


def test_gltf_buffer_reads_no_more_than_its_byte_length(tmp_path: Path) -> None:
    (tmp_path / "tri.bin").write_bytes(TRIANGLE + b"\xff" * 100_000)  # the rest is never read, nor needed
    done = run("convert", str(write_json(tmp_path / "m.gltf", gltf())), str(tmp_path / "o.ob3d"))
    assert done.returncode == 0, done.stderr


@pytest.mark.parametrize("name", ["/etc/passwd", "../elsewhere/private.mtl"])
def test_obj_mtllib_outside_the_folder_is_not_read(tmp_path: Path, name: str) -> None:
    (tmp_path / "elsewhere").mkdir()
    (tmp_path / "elsewhere" / "private.mtl").write_text("newmtl secret\nKd 0.1 0.2 0.3\n" + "x 1\n" * 25)
    model = tmp_path / "model"
    model.mkdir()
    (model / "m.obj").write_text(f"mtllib {name}\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl secret\nf 1 2 3\n")
    out = tmp_path / "back.obj"
    done = run("convert", str(model / "m.obj"), str(out))
    assert done.returncode == 0, done.stderr
    assert f"material libraries not read ('{name}' " in done.stderr
    assert "statements" not in done.stderr  # nothing of the file is read, so nothing of it is counted
    assert "0.1" not in out.read_text() + (tmp_path / "back.mtl").read_text()


def test_obj_output_name_with_a_space_names_its_library_so_it_reads_back(tmp_path: Path) -> None:
    (tmp_path / "m.obj").write_text("mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n")
    (tmp_path / "m.mtl").write_text("newmtl red\nKd 1 0 0\n")
    out = tmp_path / "my model.obj"
    assert run("convert", str(tmp_path / "m.obj"), str(out)).returncode == 0
    assert "mtllib my model.mtl\n" in out.read_text()
    again = run("convert", str(out), str(tmp_path / "again.obj"))
    assert again.returncode == 0 and "not read" not in again.stderr, again.stderr
    assert "Kd 1 0 0" in (tmp_path / "again.mtl").read_text()


# ------------------------------------------------------------ names written into OBJ and MTL


def test_names_with_line_breaks_write_no_extra_obj_or_mtl_statements(tmp_path: Path) -> None:
    evil = "a\nmtllib /etc/passwd\rf 1 1 1\x0cg x\x85v 9 9 9\x1c#cut  two  spaces "
    source = ob3d_file(tmp_path / "evil.ob3d", [
        *material(evil, [single(1), single(0), single(0)]),
        {"id": "HIER", "records": [node(evil, texture=0)]},
        vertices((0, 0, 0), (1, 0, 0), (0, 1, 0), parent=0), polygons([0, 1, 2], parent=0)])  # fmt: skip
    out = tmp_path / "out.obj"
    done = run("convert", str(source), str(out))
    assert done.returncode == 0, done.stderr
    assert "names changed to fit OBJ" in done.stderr
    for text in (out.read_text(), (tmp_path / "out.mtl").read_text()):
        lines = text.split("\n")  # by the strictest reader: any line break another reader might take
        assert all(line.isprintable() for line in lines)
        words = [line.split()[0] for line in lines if line.strip() and not line.startswith("#")]
        assert words.count("mtllib") <= 1 and words.count("f") <= 1 and "v" not in words[4:], words
    assert "o a_mtllib /etc/passwd_f 1 1 1_g x_v 9 9 9__cut _two _spaces_\n" in out.read_text()


# ------------------------------------------------------------ loops and depth


def test_material_part_that_is_its_own_parent_converts_without_hanging(tmp_path: Path) -> None:
    source = ob3d_file(tmp_path / "loop.ob3d", [
        *material("m", [single(1), single(0), single(0)]),
        {"id": "HIER", "records": [node(None, parent=0, texture=0), node(None, parent=2, texture=0),
                                   node(None, parent=1, texture=0)]},
        vertices((0, 0, 0), (1, 0, 0), (0, 1, 0)), polygons([0, 1, 2], parent=0), polygons([0, 2, 1], parent=1)])
    for suffix in (".obj", ".gltf", ".glb"):
        out = tmp_path / f"out{suffix}"
        done = run("convert", str(source), str(out))
        assert done.returncode == 0, done.stderr
        assert "parent links that close a loop" in done.stderr
    doc = json.loads((tmp_path / "out.gltf").read_text())
    reached, todo = set(), list(doc["scenes"][0]["nodes"])
    while todo:  # every node in the scene's forest: a loop would leave its nodes out of it
        n = todo.pop()
        assert n not in reached
        reached.add(n)
        todo += doc["nodes"][n].get("children", [])
    assert reached == set(range(len(doc["nodes"])))


def chain(tmp_path: Path, depth: int) -> Path:
    """A hierarchy of ``depth`` nodes, each the child of the one before, each placed one unit on."""
    records = []
    for i in range(depth):
        r = node(f"n{i}", parent=i - 1 if i else None)
        r["tags"].append({"tag": "HIER_LocalOrigin", "locorig": [single(1), single(0), single(0)]})
        records.append(r)
    return ob3d_file(tmp_path / "chain.ob3d", [
        {"id": "HIER", "records": records}, vertices((0, 0, 0), (1, 0, 0), (0, 1, 0), parent=depth - 1),
        polygons([0, 1, 2], parent=depth - 1)])  # fmt: skip


def test_deep_hierarchy_converts_validates_and_shows_in_linear_time(tmp_path: Path) -> None:
    """A 4,000-deep chain: convert took 51 s at 2,000, the reference validator 173 s, and info
    and show raised RecursionError at about 1,000 levels."""
    source = chain(tmp_path, 4000)
    out = tmp_path / "out.obj"
    assert run("convert", str(source), str(out)).returncode == 0
    assert "v 4000 0 0\n" in out.read_text()  # 4,000 origins of one unit each, one after the other
    assert run("validate", str(source)).returncode == 0
    info = run("info", str(source))
    assert info.returncode == 0 and "  " * 3999 + "n3999" in info.stdout
    assert run("show", str(source)).returncode == 0
    assert run("convert", str(source), str(tmp_path / "out.glb")).returncode == 0


def test_iff_nested_deeper_than_the_limit_is_one_line(tmp_path: Path) -> None:
    body = b"LIST" + struct.pack(">I", 4) + b"OB3D"
    for _ in range(1000):
        body = b"LIST" + struct.pack(">I", 4 + len(body)) + b"OB3D" + body
    (tmp_path / "deep.iff").write_bytes(b"CAT " + struct.pack(">I", 4 + len(body)) + b"OB3D" + body)
    for extra in ([], ["--json"]):
        done = run("iff", str(tmp_path / "deep.iff"), *extra)
        assert done.returncode == 1 and "groups nested more than 256 deep" in done.stdout + done.stderr


def test_gltf_node_chain_of_2000_converts(tmp_path: Path) -> None:
    (tmp_path / "tri.bin").write_bytes(TRIANGLE)
    doc = gltf(nodes=[{"children": [i + 1], "translation": [1, 0, 0]} for i in range(1999)] + [{"mesh": 0}])
    done = run("convert", str(write_json(tmp_path / "m.gltf", doc)), str(tmp_path / "o.ob3d"))
    assert done.returncode == 0, done.stderr


def test_gltf_json_nested_past_the_parser_is_one_line(tmp_path: Path) -> None:
    (tmp_path / "bomb.gltf").write_text('{"asset":{"version":"2.0"},"extras":' + "[" * 100_000 + "]" * 100_000 + "}")
    done = run("convert", str(tmp_path / "bomb.gltf"), str(tmp_path / "o.ob3d"))
    assert done.returncode == 1 and "nested too deeply" in done.stderr, done.stderr


# ------------------------------------------------------------ amplification


def test_small_gltf_asking_for_millions_of_elements_is_refused(tmp_path: Path) -> None:
    """190 bytes used to take 113 s and 2.7 GB: 2^24 zeros with no buffer view, used by 50 meshes."""
    doc = {"asset": {"version": "2.0"}, "nodes": [{"mesh": i} for i in range(50)],
           "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}] * 50,
           "accessors": [{"componentType": 5126, "count": 1 << 24, "type": "VEC3"}]}  # fmt: skip
    done = run("convert", str(write_json(tmp_path / "bomb.gltf", doc)), str(tmp_path / "o.ob3d"))
    assert done.returncode == 1 and "than its size can justify" in done.stderr, done.stderr
    assert not (tmp_path / "o.ob3d").exists()


def test_primitives_sharing_a_position_accessor_share_its_vertices(tmp_path: Path) -> None:
    (tmp_path / "tri.bin").write_bytes(TRIANGLE)
    doc = gltf()
    doc["meshes"][0]["primitives"] *= 3
    out = tmp_path / "o.ob3d"
    assert run("convert", str(write_json(tmp_path / "m.gltf", doc)), str(out)).returncode == 0
    assert "vertices: 3, polygons: 3" in run("info", str(out)).stdout


# ------------------------------------------------------------ glTF values


def test_gltf_requiring_an_extension_it_cannot_read_is_refused(tmp_path: Path) -> None:
    (tmp_path / "tri.bin").write_bytes(TRIANGLE)
    doc = gltf(extensionsRequired=["KHR_draco_mesh_compression"], extensionsUsed=["KHR_draco_mesh_compression"])
    done = run("convert", str(write_json(tmp_path / "m.gltf", doc)), str(tmp_path / "o.ob3d"))
    assert done.returncode == 1 and "/extensionsRequired/0: " in done.stderr and "draco" in done.stderr, done.stderr


@pytest.mark.parametrize("values", [[0.0, 1.9, 2.0], [0.0, float("nan"), 2.0]])
def test_gltf_float_indices_are_refused(tmp_path: Path, values: list[float]) -> None:
    (tmp_path / "tri.bin").write_bytes(TRIANGLE + struct.pack("<3f", *values))
    doc = gltf()
    doc["buffers"][0]["byteLength"] = 48
    doc["bufferViews"].append({"buffer": 0, "byteOffset": 36, "byteLength": 12})
    doc["accessors"].append({"bufferView": 1, "componentType": 5126, "count": 3, "type": "SCALAR"})
    doc["meshes"][0]["primitives"][0]["indices"] = 1
    done = run("convert", str(write_json(tmp_path / "m.gltf", doc)), str(tmp_path / "o.ob3d"))
    assert done.returncode == 1 and "/accessors/1/componentType: indices of component type 5126" in done.stderr


def test_gltf_normalized_rotation_is_divided_as_the_spec_says(tmp_path: Path) -> None:
    """glTF 3.11: a normalized signed short c is max(c / 32767, -1); a 90-degree turn about z
    as shorts is (0, 0, 23170, 23170), which raw would be axes of length 1e9."""
    times = struct.pack("<2f", 0.0, 1.0)
    turns = struct.pack("<8h", 0, 0, 0, 32767, 0, 0, 23170, 23170)
    (tmp_path / "tri.bin").write_bytes(TRIANGLE + times + turns)
    doc = gltf(animations=[{"channels": [{"sampler": 0, "target": {"node": 0, "path": "rotation"}}],
                            "samplers": [{"input": 1, "output": 2}]}])  # fmt: skip
    doc["buffers"][0]["byteLength"] = 36 + 8 + 16
    doc["bufferViews"] += [{"buffer": 0, "byteOffset": 36, "byteLength": 8},
                           {"buffer": 0, "byteOffset": 44, "byteLength": 16}]  # fmt: skip
    doc["accessors"] += [{"bufferView": 1, "componentType": 5126, "count": 2, "type": "SCALAR"},
                         {"bufferView": 2, "componentType": 5122, "normalized": True, "count": 2, "type": "VEC4"}]
    out = tmp_path / "o.gltf"
    done = run("convert", str(write_json(tmp_path / "m.gltf", doc)), str(out))
    assert done.returncode == 0, done.stderr
    back = json.loads(out.read_text())
    rotation = next(c["sampler"] for c in back["animations"][0]["channels"] if c["target"]["path"] == "rotation")
    assert back["accessors"][back["animations"][0]["samplers"][rotation]["output"]]["count"] == 2
    # the second key, read back from the buffer the writer made: within float32 of (0, 0, s, s), s = 1/sqrt 2
    blob = __import__("base64").b64decode(back["buffers"][0]["uri"].split(",", 1)[1])
    acc = back["accessors"][back["animations"][0]["samplers"][rotation]["output"]]
    view = back["bufferViews"][acc["bufferView"]]
    q = struct.unpack_from("<4f", blob, view["byteOffset"] + 16)
    assert max(abs(a - b) for a, b in zip(q, (0.0, 0.0, 0.70710678, 0.70710678), strict=True)) < 1e-4, q


def test_huge_coordinate_to_gltf_is_one_line(tmp_path: Path) -> None:
    source = tmp_path / "big.obj"
    source.write_text("v 1e300 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    done = run("convert", str(source), str(tmp_path / "o.gltf"))
    assert done.returncode == 1 and "not finite (or too large for float32)" in done.stderr
    assert not (tmp_path / "o.gltf").exists()


def test_gltf_written_holds_no_nan_or_infinity(tmp_path: Path) -> None:
    nan = struct.pack(">f", float("nan")).hex()
    records = [node("n")]
    records[0]["tags"].append({"tag": "HIER_LocalOrigin", "locorig": [nan, single(0), single(0)]})
    source = ob3d_file(tmp_path / "nan.ob3d", [
        {"id": "HIER", "records": records}, vertices((0, 0, 0), (1, 0, 0), (0, 1, 0), parent=0),
        polygons([0, 1, 2], parent=0)])  # fmt: skip
    out = tmp_path / "o.gltf"
    done = run("convert", str(source), str(out))
    if done.returncode == 0:
        json.loads(out.read_text(), parse_constant=lambda c: pytest.fail(f"{c} in the glTF"))  # type: ignore[arg-type]
        assert "not finite" in done.stderr
    else:
        assert done.returncode == 1 and not out.exists()


# ------------------------------------------------------------ OBJ statements


def test_usemtl_is_carried_across_o_and_g_lines(tmp_path: Path) -> None:
    (tmp_path / "m.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\no first\nf 1 2 3\ng part\nf 1 3 2\n")
    out = tmp_path / "o.gltf"
    assert run("convert", str(tmp_path / "m.obj"), str(out)).returncode == 0
    doc = json.loads(out.read_text())
    assert all(p.get("material") == 0 for m in doc["meshes"] for p in m["primitives"]), doc["meshes"]


def test_failed_obj_write_leaves_an_existing_library_untouched(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from ob3dtools.cli import main as cli
    from ob3dtools.scene import obj

    (tmp_path / "m.obj").write_text("mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n")
    (tmp_path / "m.mtl").write_text("newmtl red\nKd 1 0 0\n")
    (tmp_path / "out.mtl").write_text("mine\n")

    def failing(*args: Any) -> Any:
        yield "# a first line\n"
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(obj, "obj_lines", failing)
    with pytest.raises(OSError):
        cli.main(["convert", str(tmp_path / "m.obj"), str(tmp_path / "out.obj")])
    assert (tmp_path / "out.mtl").read_text() == "mine\n" and not (tmp_path / "out.obj").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.mtl", "m.obj", "out.mtl"]  # no temporary left


def test_obj_output_named_mtl_does_not_replace_its_own_library(tmp_path: Path) -> None:
    (tmp_path / "m.obj").write_text("mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n")
    (tmp_path / "m.mtl").write_text("newmtl red\nKd 1 0 0\n")
    for target in ("x.mtl", "m.mtl"):
        before = (tmp_path / target).read_bytes() if (tmp_path / target).exists() else None
        done = run("convert", "--to", "obj", str(tmp_path / "m.obj"), str(tmp_path / target))
        assert done.returncode == 2 and "would replace the" in done.stderr, done.stderr
        assert ((tmp_path / target).read_bytes() if (tmp_path / target).exists() else None) == before


# ------------------------------------------------------------ ATTBASE and TIMEBASE (R6)


def test_attbase_divides_ubyte_colours_in_convert_and_show(tmp_path: Path) -> None:
    source = ob3d_file(tmp_path / "orange.ob3d", [
        {"id": "PREF", "Prefs": "ATTFLOAT=UBYTE\nATTBASE=255\n"}, *material("orange", [255, 128, 0]),
        {"id": "HIER", "records": [node("n", texture=0)]},
        vertices((0, 0, 0), (1, 0, 0), (0, 1, 0), parent=0), polygons([0, 1, 2], parent=0)])  # fmt: skip
    assert run("convert", str(source), str(tmp_path / "o.obj")).returncode == 0
    # 128/255 as the IEEESINGLE a colour is held in, by the shortest decimal that reads back to it
    assert "Kd 1 0.5019608 0\n" in (tmp_path / "o.mtl").read_text()
    shown = run("show", str(source)).stdout
    assert "[255/255 = 1.0, 128/255 = 0.5019607843137255, 0/255 = 0.0]" in shown, shown


@pytest.mark.parametrize("base", ["0", "-1", "abc"])
def test_attbase_that_is_not_a_positive_number_is_said(tmp_path: Path, base: str) -> None:
    source = ob3d_file(tmp_path / "bad.ob3d", [
        {"id": "PREF", "Prefs": f"ATTFLOAT=UBYTE\nATTBASE={base}\n"}, *material("m", [255, 128, 0]),
        {"id": "HIER", "records": [node("n", texture=0)]},
        vertices((0, 0, 0), (1, 0, 0), (0, 1, 0), parent=0), polygons([0, 1, 2], parent=0)])  # fmt: skip
    done = run("convert", str(source), str(tmp_path / "o.obj"))
    assert done.returncode == 0 and "ATTFLOAT values whose ATTBASE is not a positive number" in done.stderr
    assert "Kd" not in (tmp_path / "o.mtl").read_text()
    assert f"(not divided: ATTBASE={base.upper()} is not a positive number)" in run("show", str(source)).stdout


def test_timebase_divides_ulongint_times(tmp_path: Path) -> None:
    """Ticks 25 and 50 with TIMEBASE=25 and TIMEUNITS=SECONDS are 1 s and 2 s, not 25 s and 50 s."""
    records = [node("n")]
    records[0]["tags"] += [{"tag": "OB3D_Interpolation", "status": 2},
                           {"tag": "OB3D_TimeStamp", "timestamp": 25},
                           {"tag": "HIER_LocalOrigin", "locorig": [single(1), single(0), single(0)]},
                           {"tag": "OB3D_TimeStamp", "timestamp": 50},
                           {"tag": "HIER_LocalOrigin", "locorig": [single(2), single(0), single(0)]}]  # fmt: skip
    source = ob3d_file(tmp_path / "keys.ob3d", [
        {"id": "PREF", "Prefs": "TIMEUNITS=SECONDS\nTIMEFLOAT=ULONGINT\nTIMEBASE=25\n"},
        {"id": "HIER", "records": records}, vertices((0, 0, 0), (1, 0, 0), (0, 1, 0), parent=0),
        polygons([0, 1, 2], parent=0)])  # fmt: skip
    out = tmp_path / "o.gltf"
    assert run("convert", str(source), str(out)).returncode == 0
    doc = json.loads(out.read_text())
    times = doc["accessors"][doc["animations"][0]["samplers"][0]["input"]]
    assert (times["min"], times["max"]) == ([1.0], [2.0])


# ------------------------------------------------------------ output paths and standard output


def encoded(tmp_path: Path) -> Path:
    return ob3d_file(tmp_path / "small.ob3d", [vertices((0, 0, 0))])


def test_output_through_a_symlink_keeps_the_link(tmp_path: Path) -> None:
    source = encoded(tmp_path)
    (tmp_path / "real.ob3d").write_bytes(b"old")
    (tmp_path / "link.ob3d").symlink_to("real.ob3d")
    assert run("copy", str(source), str(tmp_path / "link.ob3d")).returncode == 0
    assert (tmp_path / "link.ob3d").is_symlink() and (tmp_path / "real.ob3d").read_bytes() == source.read_bytes()


def test_output_to_a_hard_link_writes_the_file_both_names_share(tmp_path: Path) -> None:
    source = encoded(tmp_path)
    (tmp_path / "a.ob3d").write_bytes(b"old")
    os.link(tmp_path / "a.ob3d", tmp_path / "b.ob3d")
    assert run("copy", str(source), str(tmp_path / "b.ob3d")).returncode == 0
    assert (tmp_path / "a.ob3d").read_bytes() == source.read_bytes() and os.stat(tmp_path / "a.ob3d").st_nlink == 2


def test_output_to_a_fifo_writes_into_it(tmp_path: Path) -> None:
    source = encoded(tmp_path)
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    reader = subprocess.Popen(["cat", str(fifo)], stdout=subprocess.PIPE)
    assert run("copy", str(source), str(fifo)).returncode == 0
    assert reader.communicate(timeout=TIMEOUT)[0] == source.read_bytes()
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)


@pytest.mark.skipif(os.geteuid() != 0, reason="making a device node needs root")
def test_output_to_a_device_is_written_through_not_replaced(tmp_path: Path) -> None:
    source = encoded(tmp_path)
    full = tmp_path / "full"
    os.mknod(full, stat.S_IFCHR | 0o666, os.makedev(1, 7))  # the device /dev/full is
    done = run("copy", str(source), str(full))
    assert done.returncode == 2 and done.stderr == f"io-error at {full}: cannot write: No space left on device\n"
    assert stat.S_ISCHR(os.stat(full).st_mode)


# Every command of ob3d, each in a form that writes to standard output and ends in seconds.
TOOLKIT_COMMANDS = [
    ["--version"], ["--help"], ["tags"], ["tags", "VERT_Position"], ["schema", "check"], ["schema", "plan"],
    ["schema", "plan", "--json"],
    ["schema", "diff", "{schema}", "{schema}"], ["iff", "{file}"], ["iff", "--json", "{file}"], ["show", "{file}"],
    ["info", "{file}"], ["validate", "{bad}"], ["validate", "--json", "{bad}"], ["decode", "{file}"],
    ["decode", "--stream", "{file}"], ["decode", "--codec", "c", "{file}"], ["copy", "{file}", "-"],
    ["encode", "{json}", "-o", "-"], ["convert", "{mesh}", "--to", "obj", "-"],
    ["convert", "{mesh}", "--to", "glb", "-"],
    ["preview", "{mesh}", "-o", "-"], ["generate", "--check"], ["docs", "--messages", "{tmp}/messages.md"],
    ["conformance", "--codec", "python", "--examples", "1"], ["sweep", "--codec", "python", "--sample", "100000"],
    ["bench", "--file", "{file}", "--codec", "python", "--repeat", "1"],
    ["fuzz", "--codec", "python", "--runs", "5", "--work", "{tmp}/fuzz"], ["build", "{tree}", "--target", "python"],
    ["decode", "--help"], ["convert", "--help"],
]  # fmt: skip


@pytest.fixture(scope="module")
def inputs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, str]:
    """The files the commands above read, made once."""
    tmp = tmp_path_factory.mktemp("io")
    source = encoded(tmp)
    mesh = ob3d_file(tmp / "mesh.ob3d", [vertices((0, 0, 0), (1, 0, 0), (0, 1, 0)), polygons([0, 1, 2])])
    bad = ob3d_file(tmp / "bad.ob3d", [polygons([0, 1, 2])])  # a polygon of vertices that are not there
    tree = tmp / "tree"  # a Python tree to build (its accelerator)
    assert run("generate", "--schema", KIT, "--out", str(tree), "--target", "python").returncode == 0
    schema = str(REPO / "schema" / "ob3d.yaml")
    return {"file": str(source), "mesh": str(mesh), "bad": str(bad), "json": str(tmp / "small.json"),
            "schema": schema, "tree": str(tree), "tmp": str(tmp)}  # fmt: skip


def closed_pipe(argv: list[str], stdin: bytes | None = None) -> subprocess.CompletedProcess[str]:
    """``argv`` with standard output a pipe whose reader is gone before it starts."""
    read, write = os.pipe()
    os.close(read)
    try:
        return subprocess.run(argv, stdout=write, stderr=subprocess.PIPE, text=True, timeout=TIMEOUT * 2,
                              input=stdin.decode("latin-1") if stdin is not None else None)  # fmt: skip
    finally:
        os.close(write)


def full_disk(argv: list[str], stdin: bytes | None = None) -> subprocess.CompletedProcess[str]:
    with open("/dev/full", "wb") as full:
        return subprocess.run(argv, stdout=full, stderr=subprocess.PIPE, text=True, timeout=TIMEOUT * 2,
                              input=stdin.decode("latin-1") if stdin is not None else None)  # fmt: skip


FULL = "io-error at -: cannot write: No space left on device\n"
QUIET = (0, -signal.SIGPIPE)  # a closed pipe ends the program quietly, or by SIGPIPE as Unix tools do


@pytest.mark.parametrize("command", TOOLKIT_COMMANDS, ids=" ".join)
def test_every_toolkit_command_says_a_full_standard_output_in_one_line_and_ends_quietly_on_a_closed_pipe(
    inputs: dict[str, str], command: list[str]
) -> None:
    """Five behaviours before: a traceback (decode, --version, tags, show), an error blaming
    the input (decode --stream), and so on. One rule now, for every command."""
    argv = ["ob3d", *(a.format(**inputs) for a in command)]
    done = full_disk(argv)
    assert (done.returncode, done.stderr) == (2, FULL)
    done = closed_pipe(argv)
    assert done.returncode in QUIET and done.stderr == "", (done.returncode, done.stderr[-500:])


def test_a_closed_pipe_ends_quietly(tmp_path: Path) -> None:
    done = subprocess.run(f"{sys.executable} -m ob3dtools.cli tags | head -c 10", shell=True, capture_output=True,
                          text=True, timeout=TIMEOUT)  # fmt: skip
    assert done.stderr == "" and len(done.stdout) == 10


# ------------------------------------------------------------ preview


def test_preview_of_many_picture_sized_triangles_is_linear(tmp_path: Path) -> None:
    """2,000 triangles each covering the picture: at 0.1 s a triangle this took over 3 minutes."""
    lines = ["v -1 -1 0", "v 1 -1 0", "v 0 1 0"]
    lines += ["f 1 2 3"] * 2000
    (tmp_path / "big.obj").write_text("\n".join(lines) + "\n")
    done = run("preview", str(tmp_path / "big.obj"), "-o", str(tmp_path / "big.png"))
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "big.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("size", ["0", "-5", "60000", "ten"])
def test_preview_size_out_of_range_is_a_usage_line(tmp_path: Path, size: str) -> None:
    (tmp_path / "t.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    done = run("preview", str(tmp_path / "t.obj"), "-o", str(tmp_path / "t.png"), "--size", size)
    assert done.returncode == 2 and "argument --size" in done.stderr and not (tmp_path / "t.png").exists()


# ------------------------------------------------------------ the codecs' validators


def test_every_validator_reads_a_charstring_time_of_64_characters_or_more(tmp_path: Path) -> None:
    """The C validator read a CHARSTRING through a 64-byte buffer and called a longer one
    'not a number'; a time of 70 and one of 300 characters are numbers in every codec."""
    from ob3dgen.targets import BUILT, programs

    long_one = "1." + "0" * 68  # 70 characters, the value 1
    longer = "2." + "0" * 297 + "1"  # 300 characters, 2 and a little
    records = [node("n")]
    records[0]["tags"] += [{"tag": "OB3D_Interpolation", "status": 2},
                           {"tag": "OB3D_TimeStamp", "timestamp": long_one},
                           {"tag": "OB3D_TimeStamp", "timestamp": longer}]  # fmt: skip
    source = ob3d_file(tmp_path / "times.ob3d", [
        {"id": "PREF", "Prefs": "TIMEFLOAT=CHARSTRING\n"}, {"id": "HIER", "records": records}])  # fmt: skip
    built = [c for c in BUILT if programs(REPO / "build")[c].exists()]
    assert "c" in built or os.environ.get("CI") != "true"
    for codec in ["reference", "python", *built]:
        done = run("validate", "--codec", codec, str(source))
        assert "not a number" not in done.stdout, (codec, done.stdout)
        assert done.returncode == 0, (codec, done.stdout, done.stderr)


# ------------------------------------------------------------ the codecs' own programs


def native_programs() -> dict[str, Path]:
    from ob3dgen.targets import BUILT, programs

    found = {c: p for c, p in programs(REPO / "build").items() if c in BUILT and p.exists()}
    if os.environ.get("CI") == "true":
        assert set(found) == set(BUILT), f"built programs missing under CI: {sorted(set(BUILT) - set(found))}"
    return found


# Every command of every codec's program (docs/cli.md), each writing to standard output.
PROGRAM_COMMANDS = [
    ["decode", "{file}"], ["--help"], ["--version"], ["decode", "--help"], ["stream", "{file}"],
    ["restream", "{file}", "-"], ["encode", "{json}", "-o", "-"], ["validate", "{bad}"], ["serve"],
    ["bench", "{file}", "decode", "2"], ["view", "{file}"],
]  # fmt: skip


def serve_request(path: str) -> bytes:
    """One decode request of the serve protocol (docs/conformance.md): length, op, file."""
    data = Path(path).read_bytes()
    return struct.pack("<I", len(data) + 1) + b"D" + data


@pytest.mark.parametrize("command", PROGRAM_COMMANDS, ids=" ".join)
def test_every_program_says_a_full_standard_output_in_one_line_and_ends_quietly_on_a_closed_pipe(
    inputs: dict[str, str], command: list[str]
) -> None:
    """ob3d-c said nothing and exited 0, ob3d-rs panicked on --help, ob3d-ts said 'internal error', exit 3."""
    for codec, program in native_programs().items():
        if command[0] == "view" and "view" not in serves(codec):
            continue
        argv = [str(program), *(a.format(**inputs) for a in command)]
        stdin = serve_request(inputs["file"]) if command == ["serve"] else None
        done = full_disk(argv, stdin)
        assert (done.returncode, done.stderr) == (2, FULL), codec
        done = closed_pipe(argv, stdin)
        assert done.returncode in QUIET and done.stderr == "", (codec, done.returncode, done.stderr[-500:])


def serves(codec: str) -> tuple[str, ...]:
    from ob3dgen.targets import target

    return target(codec).serves


def test_every_program_writes_through_links_fifos_and_devices(tmp_path: Path) -> None:
    source = encoded(tmp_path)
    json_file = tmp_path / "small.json"
    for codec, program in native_programs().items():
        for verb in (["encode", str(json_file), "-o"], ["restream", str(source)]):
            where = tmp_path / f"{codec}-{verb[0]}"
            where.mkdir()
            (where / "real.ob3d").write_bytes(b"old")
            (where / "link.ob3d").symlink_to("real.ob3d")
            os.link(where / "real.ob3d", where / "other-name.ob3d")
            done = subprocess.run([str(program), *verb, str(where / "link.ob3d")], capture_output=True, timeout=TIMEOUT)
            assert done.returncode == 0, (codec, done.stderr)
            assert (where / "link.ob3d").is_symlink(), codec
            # through the link into the file, which keeps its other name: written through, not replaced
            assert (where / "other-name.ob3d").read_bytes() == source.read_bytes(), codec
            fifo = where / "pipe"
            os.mkfifo(fifo)
            reader = subprocess.Popen(["cat", str(fifo)], stdout=subprocess.PIPE)
            done = subprocess.run([str(program), *verb, str(fifo)], capture_output=True, timeout=TIMEOUT)
            assert done.returncode == 0 and reader.communicate(timeout=TIMEOUT)[0] == source.read_bytes(), codec
            assert stat.S_ISFIFO(os.stat(fifo).st_mode), codec
            assert sorted(p.name for p in where.iterdir()) == ["link.ob3d", "other-name.ob3d", "pipe", "real.ob3d"]
            if os.geteuid() == 0:
                full = where / "full"
                os.mknod(full, stat.S_IFCHR | 0o666, os.makedev(1, 7))
                done = subprocess.run([str(program), *verb, str(full)], capture_output=True, text=True, timeout=TIMEOUT)
                assert (done.returncode, done.stderr) == (2, f"io-error at {full}: cannot write: No space left on "
                                                             "device\n"), codec  # fmt: skip
                assert stat.S_ISCHR(os.stat(full).st_mode), codec


def test_every_validator_is_linear_in_its_findings(tmp_path: Path) -> None:
    """Each finding's offset summed the records before it: 6,000 findings took the Python
    validator 17 s and 12,000 took 71 s, and the TypeScript one (which the inspector runs)
    likewise. 90,000 findings now take a second or two in each, and all say the same."""
    source = ob3d_file(tmp_path / "findings.ob3d", [polygons(*[[0, 1, 2]] * 30_000)])  # no VERT chunk at all
    said = {}
    for codec in ["reference", "python", *native_programs()]:
        done = run("validate", "--codec", codec, str(source))
        assert done.returncode == 1, (codec, done.stderr)
        said[codec] = done.stdout
    lines = said["python"].splitlines()
    assert len(lines) == 90_000 and len(set(said.values())) == 1, {c: len(t) for c, t in said.items()}
    # the last polygon's tag: 12 bytes of FORM header, 8 of chunk header, 4 of record count, 29,999
    # records of 24 bytes (tag count, tag ID, point count, three points), then its own tag count
    assert lines[-1].startswith(f"error R22 index at offset {24 + 24 * 29_999 + 4}: /chunks/0/records/29999/tags/0/")


@pytest.mark.parametrize(("args", "line"), [
    (["decode", "{file}", "--lenint"], "{p} decode: unknown option --lenint ({p} --help says how)"),
    (["decode", "{file}", "extra"], "{p} decode: one argument too many: extra ({p} --help says how)"),
    (["frob", "{file}"], "{p}: no command frob ({p} --help lists them)"),
    (["bench", "{file}", "decode", "abc"], "{p} bench: N is a whole number of runs from 1 to 1000000, not abc "
                                           "({p} --help says how)"),
    (["encode", "{json}"], "{p} encode: needs -o OUT ({p} --help says how)"),
    (["encode", "{json}", "-o"], "{p} encode: -o needs the file to write ({p} --help says how)"),
    (["restream", "{file}"], "{p} restream: takes IN OUT ({p} --help says how)"),
    (["decode"], "{p} decode: takes FILE ({p} --help says how)"),
])  # fmt: skip
def test_every_program_says_what_was_wrong_with_its_arguments(tmp_path: Path, args: list[str], line: str) -> None:
    """decode --lenint and extra arguments were ignored with exit 0, an unknown command read its
    file first, bench N=abc ran five times: now one line saying what was wrong, exit 2, nothing read."""
    source = encoded(tmp_path)
    for codec, program in native_programs().items():
        argv = [a.format(file=source, json=tmp_path / "small.json") for a in args]
        done = subprocess.run([str(program), *argv], capture_output=True, text=True, timeout=TIMEOUT)
        assert (done.returncode, done.stdout) == (2, ""), (codec, done.stderr)
        assert done.stderr == line.format(p=program.name) + "\n", codec


def test_every_program_takes_options_anywhere_and_command_help(tmp_path: Path) -> None:
    source = encoded(tmp_path)
    want = run("decode", str(source)).stdout
    for codec, program in native_programs().items():
        for argv in (["decode", "--lenient", str(source)], ["decode", str(source), "--lenient"], ["decode", "--", "-"]):
            done = subprocess.run([str(program), *argv], input=source.read_bytes(), capture_output=True,
                                  timeout=TIMEOUT)  # fmt: skip
            assert (done.returncode, done.stdout.decode()) == (0, want), (codec, argv, done.stderr)
        out = tmp_path / f"{codec}.ob3d"
        done = subprocess.run([str(program), "encode", "-o", str(out), str(tmp_path / "small.json")], timeout=TIMEOUT)
        assert done.returncode == 0 and out.read_bytes() == source.read_bytes(), codec
        for argv in (["decode", "--help"], ["encode", "x.json", "--help"]):
            done = subprocess.run([str(program), *argv], capture_output=True, text=True, timeout=TIMEOUT)
            assert done.returncode == 0 and done.stdout.startswith(f"usage: {program.name} decode FILE"), (codec, argv)


# ------------------------------------------------------------ the tool sweep


def test_a_sample_of_the_tool_sweep_finds_nothing() -> None:
    """`ob3d sweep --tools` in CI: a sample of every kind (the whole sweep, some 13,000 runs
    of a process each, is the documented command)."""
    from ob3dtools import toolsweep

    tally = toolsweep.sweep(sample=701)
    assert tally.problems == []
    assert set(tally.runs) == set(toolsweep.KINDS) and sum(tally.runs.values()) > 25, tally.runs


def test_the_tool_sweep_catches_what_it_looks_for(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A tool that read the file beside the model's folder, or left an output when it failed, is named."""
    from ob3dtools import toolsweep

    out = tmp_path / "out.ob3d"
    leaked = toolsweep.Tally()
    out.write_bytes(struct.pack(">f", toolsweep.SECRET[0]))
    toolsweep._run(leaked, "gltf", "a probe", ["--version"], [out])
    assert len(leaked.problems) == 1
    assert leaked.problems[0].endswith("out.ob3d holds the file outside the model's folder")
    left = toolsweep.Tally()
    toolsweep._run(left, "gltf", "a probe", ["decode", str(tmp_path / "missing.ob3d")], [out])
    assert any(p.endswith("failed and left out.ob3d") for p in left.problems), left.problems


# ------------------------------------------------------------ the generator's output folder


def test_generate_removes_only_what_it_wrote(tmp_path: Path) -> None:
    """ob3d generate --out DIR deleted every file under a target's folder it did not make
    (a user's notes, node_modules, npm's lock file) and called it 'wrote'. It removes only
    what its manifest says an earlier run wrote, says 'removed', and leaves the rest."""
    kit = str(REPO / "tests" / "data" / "kit_schema.yaml")
    assert run("generate", "--schema", kit, "--out", str(tmp_path)).returncode == 0
    (tmp_path / "python" / "NOTES.txt").write_text("mine\n")
    (tmp_path / "ts" / "node_modules" / "x").mkdir(parents=True)
    (tmp_path / "ts" / "node_modules" / "x" / "index.js").write_text("x\n")
    (tmp_path / "ts" / "package-lock.json").write_text("{}\n")
    (tmp_path / "c" / "gone.c").write_text("an earlier run's\n")
    with open(tmp_path / ".ob3d-manifest", "a") as m:
        m.write("c/gone.c\n../outside.txt\n")
    (tmp_path.parent / "outside.txt").write_text("not ours\n")
    done = run("generate", "--schema", kit, "--out", str(tmp_path))
    assert done.returncode == 0
    assert "removed c/gone.c" in done.stdout and "wrote c/" not in done.stdout
    assert "left python/NOTES.txt as it is" in done.stderr
    assert (tmp_path / "python" / "NOTES.txt").exists() and (tmp_path / "ts" / "package-lock.json").exists()
    assert (tmp_path / "ts" / "node_modules" / "x" / "index.js").exists() and not (tmp_path / "c" / "gone.c").exists()
    assert (tmp_path.parent / "outside.txt").exists()


# ------------------------------------------------------------ the toolkit as a packager meets it (item 17)

KIT = str(REPO / "tests" / "data" / "kit_schema.yaml")


def test_docs_without_typescript_warns_that_the_inspector_has_no_codec(tmp_path: Path) -> None:
    """ob3d docs wrote an inspector whose codec was a comment, and said nothing. The site is
    still written (every other page works), with one warning line saying what is missing."""
    env = {**os.environ, "OB3D_BUILD_DIR": str(tmp_path / "no-node-modules"), "PATH": os.path.dirname(sys.executable)}
    done = run("docs", "--schema", KIT, "--out", str(tmp_path / "site"), env=env)
    assert done.returncode == 0, done.stderr
    warnings = [line for line in done.stderr.splitlines() if "warning" in line]
    assert warnings == ["ob3d docs: warning: the inspector has no codec: node is not installed"], done.stderr
    assert (tmp_path / "site" / "index.html").is_file()
    assert "could not be built here" in (tmp_path / "site" / "ob3d-codec.js").read_text()


def test_build_says_each_target_as_it_goes_and_builds_only_the_target_named(tmp_path: Path) -> None:
    """ob3d build was silent for the two minutes a whole tree takes and had no --target."""
    tree = tmp_path / "tree"
    assert run("generate", "--schema", KIT, "--out", str(tree)).returncode == 0
    done = run("build", str(tree), "--target", "c")
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[0] == f"c: building {tree / 'c'} ..."
    assert lines[1].startswith(f"c: {tree / 'build' / 'c' / 'ob3d-c'} (") and lines[1].endswith(" s)"), lines
    assert len(lines) == 2 and (tree / "build" / "c" / "ob3d-c").is_file()
    assert not (tree / "build" / "rust").exists() and not (tree / "build" / "ts").exists()
    unknown = run("build", str(tree), "--target", "cobol")
    assert unknown.returncode == 2 and "invalid choice: 'cobol'" in unknown.stderr
    (tmp_path / "empty").mkdir()
    empty = run("build", str(tmp_path / "empty"))
    assert empty.returncode == 1 and empty.stderr.startswith("ob3d build: nothing to build in "), empty.stderr


def test_build_into_a_folder_of_its_own_with_the_sanitized_copy_and_past_missing_tools(tmp_path: Path) -> None:
    """setup.sh built the checkout through scripts of its own, one a target, which
    re-implemented the registry's builders: it is now `ob3d build generated --into build
    --test --sanitized --skip-missing`. --into puts each target under OUT/<target>,
    --sanitized adds the C record's sanitizer copy (OUT/c-asan), and --skip-missing says
    which target a machine cannot build and goes on."""
    tree, out = tmp_path / "tree", tmp_path / "out"
    assert run("generate", "--schema", KIT, "--out", str(tree)).returncode == 0
    done = run("build", str(tree), "--target", "c", "--into", str(out), "--sanitized")
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[1].startswith(f"c: {out / 'c' / 'ob3d-c'} ("), lines
    assert lines[2].startswith(f"c: sanitized, {out / 'c-asan'} ("), lines
    assert (out / "c" / "ob3d-c").is_file() and (out / "c-asan" / "ob3d-c").is_file()
    assert not (tree / "build").exists()
    # the sanitized copy is one: AddressSanitizer's runtime is linked into it
    assert b"__asan_init" in (out / "c-asan" / "ob3d-c").read_bytes()
    assert b"__asan_init" not in (out / "c" / "ob3d-c").read_bytes()
    # no tool on the PATH but the interpreter: each target that needs one is said and left
    env = {**os.environ, "OB3D_BUILD_DIR": str(tmp_path / "no-node-modules"), "PATH": os.path.dirname(sys.executable)}
    bare = run("build", str(tree), "--into", str(tmp_path / "bare"), "--skip-missing", env=env)
    assert bare.returncode == 0, bare.stderr
    said = [line for line in bare.stdout.splitlines() if "not built" in line]
    assert said == ["c: not built: cmake is not installed", "rust: not built: cargo is not installed",
                    "ts: not built: node is not installed"], bare.stdout  # fmt: skip
    strict = run("build", str(tree), "--into", str(tmp_path / "bare"), "--target", "c", env=env)
    assert strict.returncode == 1 and strict.stderr == "ob3d build: cmake is not installed\n", strict.stderr


def test_decode_starts_without_importing_the_schema_loader(tmp_path: Path) -> None:
    """ob3d decode imported the schema loader and jsonschema at start (0.55 s) though a
    file needs only the codec; the commands that read a schema import it themselves."""
    sample = ob3d_file(tmp_path / "one.ob3d", [vertices((0, 0, 0))])
    script = "import sys; from ob3dtools.cli.main import main; sys.exit(main(['decode', sys.argv[1]]))"
    done = subprocess.run([sys.executable, "-X", "importtime", "-c", script, str(sample)],
                          capture_output=True, text=True, timeout=TIMEOUT)  # fmt: skip
    assert done.returncode == 0, done.stderr[-2000:]
    imported = {line.rsplit("|", 1)[-1].strip() for line in done.stderr.splitlines() if line.startswith("import time:")}
    assert "ob3d.codec" in imported  # the measurement sees what decode needs
    unneeded = {"ob3dgen.schema.loader", "jsonschema", "yaml", "ob3dgen.schema.model", "jinja2"}
    assert not imported & unneeded, sorted(imported)
