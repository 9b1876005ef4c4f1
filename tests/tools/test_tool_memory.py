"""The field tools' memory is bounded by their input (issue 31): convert, info, show,
preview and validate each peak under a fixed allowance for the interpreter and 100
bytes for every byte of input (measured here at 40-70 for a 4.5 MB file), and clones
expanded into OBJ, which has no instancing, are written as they are made: the output
may be a hundred times the input, the memory is the scene's."""

from __future__ import annotations

import json
import random
import struct
from pathlib import Path

import ob3d
import pytest
from agreement import peak_mib

ALLOWANCE_MIB = 120  # the interpreter, the toolkit and the codec imported
PER_BYTE = 100


def single(x: float) -> str:
    return struct.pack(">f", x).hex()


@pytest.fixture(scope="module")
def mesh(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """An OB3D file of 40,000 vertices and as many triangles (2.2 MB), from an OBJ built here."""
    where = tmp_path_factory.mktemp("mesh")
    rng = random.Random(31)
    n = 40_000
    lines = [f"v {rng.random():.6f} {rng.random():.6f} {rng.random():.6f}" for _ in range(n)]
    lines += [f"f {i + 1} {i + 2} {i + 3}" for i in range(n - 2)]
    (where / "mesh.obj").write_text("\n".join(lines) + "\n")
    out = where / "mesh.ob3d"
    assert peak_mib(["ob3d", "convert", str(where / "mesh.obj"), str(out)]) > 0
    return out


@pytest.mark.parametrize("command", [["convert", "{f}", "{d}/out.obj"], ["convert", "{f}", "{d}/out.glb"],
                                     ["info", "{f}"], ["show", "{f}"], ["validate", "{f}"],
                                     ["preview", "{f}", "-o", "{d}/out.png", "--size", "64"]])  # fmt: skip
def test_each_tool_peaks_in_proportion_to_its_input(mesh: Path, tmp_path: Path, command: list[str]) -> None:
    args = [a.format(f=mesh, d=tmp_path) for a in command]
    peak = peak_mib(["ob3d", *args])
    bound = ALLOWANCE_MIB + PER_BYTE * mesh.stat().st_size / 2**20
    print(f"ob3d {command[0]}: {peak:.0f} MiB for {mesh.stat().st_size / 2**20:.1f} MiB (bound {bound:.0f})")
    assert peak < bound


def test_clones_expand_into_obj_as_it_is_written(tmp_path: Path) -> None:
    """One node of 1,000 triangles and 300 clones of it (R35): 35 KB of OB3D, 25 MB of OBJ.
    Held whole, the text took some 200 MB; written a line at a time, the scene's memory."""
    rng = random.Random(35)
    vertices = [{"tags": [{"tag": "VERT_Position", "position": [single(rng.random()) for _ in range(3)]},
                          {"tag": "OB3D_Parent", "parent": 0}]} for _ in range(1002)]  # fmt: skip
    faces = [{"tags": [{"tag": "PRIM_Points", "points": [i, i + 1, i + 2]}, {"tag": "OB3D_Parent", "parent": 0}]}
             for i in range(1000)]  # fmt: skip
    nodes = [{"tags": [{"tag": "OB3D_Name", "name": "source"}, {"tag": "HIER_Type", "type": 2}]}]
    nodes += [{"tags": [{"tag": "OB3D_Name", "name": f"clone {k}"}, {"tag": "HIER_Type", "type": 2},
                        {"tag": "OB3D_Clone", "clone": 0},
                        {"tag": "HIER_LocalOrigin", "locorig": [single(k), single(0), single(0)]}]}
              for k in range(1, 301)]  # fmt: skip
    doc = {"format": "OB3D-JSON/1", "chunks": [{"id": "HIER", "records": nodes}, {"id": "VERT", "records": vertices},
                                               {"id": "PRIM", "records": faces}]}  # fmt: skip
    source = tmp_path / "clones.ob3d"
    source.write_bytes(ob3d.encode(ob3d.from_json(json.dumps(doc))))
    out = tmp_path / "clones.obj"
    peak = peak_mib(["ob3d", "convert", str(source), str(out)])
    text = out.read_text()
    assert text.count("\nf ") == 301 * 1000  # the source's and each clone's
    assert len(text) > 500 * source.stat().st_size
    print(f"clones: {peak:.0f} MiB to write {len(text) / 2**20:.0f} MiB of OBJ from {source.stat().st_size} bytes")
    assert peak < ALLOWANCE_MIB + PER_BYTE * source.stat().st_size / 2**20
