"""`ob3d info`: one screen about a file, its numbers checked against the
bytes (record counts read by the IFF walker) and against the models' own
text (the cube's corners)."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import ob3d
from conftest import REPO
from ob3dgen.schema.loader import load_schema
from ob3dtools.inspect import iff

SCHEMA = load_schema(REPO / "schema" / "ob3d.yaml", "schema/ob3d.yaml")
VALID = REPO / "conformance" / "corpus" / "valid"


def info(path: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["ob3d", "info", str(path)], capture_output=True, text=True)


def write(tmp_path: Path, *chunks: dict) -> Path:  # type: ignore[type-arg]
    path = tmp_path / "m.ob3d"
    path.write_bytes(ob3d.encode(ob3d.from_json(json.dumps({"format": "OB3D-JSON/1", "chunks": list(chunks)}))))
    return path


def test_the_chunks_line_counts_what_the_bytes_hold() -> None:
    path = VALID / "scene.ob3d"
    out = info(path)
    assert out.returncode == 0, out.stderr
    walked = iff.walk(path.read_bytes(), SCHEMA).root
    assert walked is not None
    expected = []
    for node in walked.members:
        name = node.id.decode()
        counted = node.meaning.rsplit("(", 1)
        expected.append(f"{name} {counted[1].rstrip(')')}" if len(counted) == 2 and "record" in counted[1] else name)
    assert f"  chunks: {', '.join(expected)}" in out.stdout.splitlines()
    assert "  settings: COORFLOAT=IEEEDOUBLE," in out.stdout  # its PREF chunk's first line
    assert out.stdout.splitlines()[-1] == "  validation: valid"


def test_the_hierarchy_tree_bounds_and_counts(tmp_path: Path) -> None:
    one, half, minus = "3ff0000000000000", "3fe0000000000000", "bff0000000000000"  # IEEEDOUBLE 1, 0.5, -1
    pref = {"id": "PREF", "Prefs": "COORFLOAT=IEEEDOUBLE\n"}
    names = [("car", None), ("wheel", 0), ("body", 0), ("tree", None)]
    hier = {"id": "HIER", "records": [
        {"tags": [{"tag": "OB3D_Name", "name": n}] + ([{"tag": "OB3D_Parent", "parent": p}] if p is not None else [])}
        for n, p in names
    ]}  # fmt: skip
    vert = {"id": "VERT", "records": [
        {"tags": [{"tag": "VERT_Position", "position": [one, half, minus]}]},
        {"tags": [{"tag": "VERT_Position", "position": [minus, one, half]}]},
    ]}  # fmt: skip
    prim = {"id": "PRIM", "records": [{"tags": [{"tag": "PRIM_Points", "points": [0, 1, 0]}]}]}
    out = info(write(tmp_path, pref, hier, vert, prim)).stdout.splitlines()
    assert "  vertices: 2, polygons: 1" in out
    assert "  bounding box: (-1, 0.5, -1) .. (1, 1, 0.5)" in out
    at = out.index("  hierarchy: 4 nodes")
    assert out[at + 1 : at + 5] == ["    car", "      wheel", "      body", "    tree"]


def test_a_parent_loop_is_shown_and_fails_validation(tmp_path: Path) -> None:
    hier = {"id": "HIER", "records": [
        {"tags": [{"tag": "OB3D_Name", "name": "a"}, {"tag": "OB3D_Parent", "parent": 1}]},
        {"tags": [{"tag": "OB3D_Name", "name": "b"}, {"tag": "OB3D_Parent", "parent": 0}]},
    ]}  # fmt: skip
    out = info(write(tmp_path, hier)).stdout.splitlines()
    assert "    a (in a parent loop)" in out and "    b (in a parent loop)" in out
    assert out[-1] == "  validation: 1 error(s), 0 warning(s) (ob3d validate)"
    schema = load_schema(REPO / "schema" / "ob3d.yaml", "schema/ob3d.yaml")
    kinds = ", ".join(f"{k.name}={k.default.name}" for k in schema.float_kinds)  # R6: IEEESINGLE, each
    assert f"  settings: {kinds} (no PREF chunk: the defaults)" in out


def test_a_file_the_codec_refuses() -> None:
    bad = sorted((REPO / "conformance" / "corpus" / "invalid").glob("*.ob3d"))[0]
    done = info(bad)
    decoded = subprocess.run(["ob3d", "decode", str(bad)], capture_output=True, text=True)
    assert done.returncode == 1 and done.stdout == "" and done.stderr == decoded.stderr
