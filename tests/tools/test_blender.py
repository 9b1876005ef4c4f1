"""The Blender extension (docs/blender.md): its zip, built as Blender's
``extension build`` lays one out, and the extension at work in real Blender
(bpy, Blender as a Python module, in the Python 3.13 virtual environment
scripts/setup.sh makes at build/bpy; those tests skip where it is not).

One Blender process does every job of the module (tests/tools/blender_driver.py):
it installs the zip through Blender's own extension operator, then imports,
exports and renders; the checks run here, with the toolkit's own reader.
"""

from __future__ import annotations

import base64
import copy
import hashlib
import io
import json
import math
import os
import subprocess
import sys
import tomllib
import zipfile
from collections import Counter, defaultdict
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import ob3d
import ob3d.schema
import pytest
from conftest import REPO, SHARED, ob3d_cli, requires_shared
from ob3dgen.schema.model import Schema
from ob3dtools.blender import package
from ob3dtools.inspect.validate import validate
from ob3dtools.scene import gltf, obj, sceneio
from ob3dtools.scene.scene import Key, Node, Scene

CORPUS = REPO / "conformance" / "corpus"
# the Python that has bpy: scripts/setup.sh's, or OB3D_BPY's
BPY = Path(os.environ.get("OB3D_BPY") or REPO / "build" / "bpy" / "bin" / "python")
DRIVER = Path(__file__).with_name("blender_driver.py")
GLTF_MODELS = ("Box", "BoxAnimated", "BoxTextured", "CesiumMilkTruck", "SimpleMeshes")
OBJ_MODELS = ("cube/cube.obj", "teapot/teapot.obj", "stanford-bunny/stanford-bunny.obj")
# a NUL, 100 characters of two bytes each in UTF-8 (Blender keeps 63 bytes), twice the same, and none
NAMES = ("a\x00b", "\xe9" * 100, "same", "same", "")
TOLERANCE = 2e-6  # relative: float32 keeps 24 bits (6e-8), a placement's product a few of them


def _build(schema: Schema) -> tuple[str, bytes]:
    return package.build(schema, Path(ob3d.__file__).parent, ob3d.__version__, ob3d.schema.SCHEMA_DIGEST)


@pytest.fixture(scope="module")
def built(schema: Schema) -> tuple[str, bytes]:
    return _build(schema)


# ---------------------------------------------------------------- the zip, without Blender


def test_zip_is_laid_out_as_blender_builds_one(built: tuple[str, bytes]) -> None:
    name, data = built
    assert name == f"io_scene_ob3d-{ob3d.__version__}.zip"
    z = zipfile.ZipFile(io.BytesIO(data))
    names = set(z.namelist())
    manifest = tomllib.loads(z.read("blender_manifest.toml").decode())
    # the manifest's keys as Blender's extension manifest (schema 1.0.0) names them
    assert manifest["schema_version"] == "1.0.0" and manifest["type"] == "add-on"
    assert manifest["id"] == "io_scene_ob3d" and manifest["id"].isidentifier()
    assert manifest["version"] == ob3d.__version__ and manifest["blender_version_min"] == "4.2.0"
    assert manifest["license"] == ["SPDX:MIT"] and "files" in manifest["permissions"]
    assert len(manifest["tagline"]) <= 64 and not manifest["tagline"].endswith(".")
    wheels = [w.removeprefix("./") for w in manifest["wheels"]]
    assert len(wheels) == 2 and all(w in names for w in wheels)
    # the add-on's modules at the top, as `extension build` puts them (no folder above them)
    assert {"blender_manifest.toml", "__init__.py", "blend.py", "schema.json"} <= names
    assert names == {"blender_manifest.toml", "__init__.py", "blend.py", "schema.json", *wheels}


def test_wheels_record_their_files(built: tuple[str, bytes]) -> None:
    """Each wheel's RECORD names every file with its sha256 and size (PEP 376/427),
    recomputed here; the codec wheel is the generated package without its accelerator."""
    z = zipfile.ZipFile(io.BytesIO(built[1]))
    for wheel_name in (n for n in z.namelist() if n.endswith(".whl")):
        w = zipfile.ZipFile(io.BytesIO(z.read(wheel_name)))
        dist, version = wheel_name.removeprefix("wheels/").split("-")[:2]
        record = w.read(f"{dist}-{version}.dist-info/RECORD").decode().splitlines()
        listed = {}
        for line in record:
            path, digest, size = line.rsplit(",", 2)
            listed[path] = (digest, size)
        assert set(listed) == set(w.namelist())
        for path, (digest, size) in listed.items():
            if path.endswith("RECORD"):
                continue
            body = w.read(path)
            want = base64.urlsafe_b64encode(hashlib.sha256(body).digest()).rstrip(b"=").decode()
            assert digest == f"sha256={want}" and size == str(len(body)), path
        assert f"Name: {dist}" in w.read(f"{dist}-{version}.dist-info/METADATA").decode()
        if dist == "ob3d":
            codec = Path(ob3d.__file__).parent
            want_files = {f"ob3d/{p.name}" for p in codec.glob("*.py")} | {"ob3d/py.typed"}
            assert {n for n in w.namelist() if n.startswith("ob3d/")} == want_files
            assert not any("_accel" in n for n in w.namelist())


def test_build_is_reproducible(schema: Schema, built: tuple[str, bytes]) -> None:
    assert _build(schema) == built


def test_a_codec_of_another_schema_is_refused(schema: Schema) -> None:
    with pytest.raises(package.PackageError, match="generated from another schema"):
        package.build(schema, Path(ob3d.__file__).parent, ob3d.__version__, "0" * 16)


def test_the_scene_mapping_stands_alone(built: tuple[str, bytes], tmp_path: Path) -> None:
    """What Blender installs is all the mapping needs: the two wheels' files and
    schema.json, in a Python started without site-packages (so without PyYAML,
    jsonschema, or this checkout), convert a corpus file both ways."""
    z = zipfile.ZipFile(io.BytesIO(built[1]))
    for wheel_name in (n for n in z.namelist() if n.endswith(".whl")):
        zipfile.ZipFile(io.BytesIO(z.read(wheel_name))).extractall(tmp_path / "lib")
    (tmp_path / "schema.json").write_bytes(z.read("schema.json"))
    script = f"""
import sys
sys.path[:0] = [{str(tmp_path / "lib")!r}]
from ob3dgen.schema import frozen
import ob3d
from ob3dtools.scene import sceneio
schema = frozen.load_schema(open({str(tmp_path / "schema.json")!r}, "rb").read())
data = open({str(CORPUS / "valid" / "hier.ob3d")!r}, "rb").read()
scene = sceneio.doc_to_scene(schema, ob3d.decode(data))
again = ob3d.encode(ob3d.from_json(sceneio.scene_to_json(schema, scene)))
assert "yaml" not in sys.modules and "jsonschema" not in sys.modules and "jinja2" not in sys.modules
print(len(scene.nodes), len(again), ob3d.__file__)
"""
    done = subprocess.run([sys.executable, "-I", "-S", "-c", script], capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr[-2000:]
    nodes, size, where = done.stdout.split()
    assert int(nodes) >= 1 and int(size) > 12 and where.startswith(str(tmp_path))


def test_cli_builds_the_zip(tmp_path: Path, built: tuple[str, bytes]) -> None:
    done = ob3d_cli("blender", "--out", str(tmp_path / "out"))
    assert done.returncode == 0, done.stderr
    path = Path(done.stdout.strip())
    assert path == tmp_path / "out" / built[0] and path.read_bytes() == built[1]


# ---------------------------------------------------------------- in Blender


def _bpy_reason() -> str | None:
    if not BPY.is_file():
        return f"bpy is not installed at {BPY} (scripts/setup.sh makes build/bpy where pyenv has Python 3.13)"
    done = subprocess.run([str(BPY), "-c", "import bpy"], capture_output=True, check=False, timeout=120)
    return None if done.returncode == 0 else f"{BPY} cannot import bpy: {done.stderr[-300:]!r}"


class Blender:
    """The jobs' answers: for each job, the driver's JSON and the report lines Blender printed for it."""

    def __init__(self, answers: list[dict[str, Any]], installed: dict[str, Any]) -> None:
        self.answers, self.installed = answers, installed


@pytest.fixture(scope="module")
def work(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("blender")


def _convert(schema: Schema, source: Path, precision: str = "double") -> bytes:
    """What `ob3d convert SOURCE X.ob3d --float PRECISION` writes (cmd_convert's steps, in this process)."""
    if source.suffix == ".obj":
        scene = obj.read_obj(source.read_text(encoding="utf-8", errors="replace"), str(source))
    else:
        scene = gltf.read_gltf(source, source.read_bytes())
    return bytes(ob3d.encode(ob3d.from_json(sceneio.scene_to_json(schema, scene, precision))))


def _models(schema: Schema, work: Path) -> list[tuple[str, Path]]:
    """The shared models as `ob3d convert` writes them (what the exporter would choose)."""
    out = []
    sources = [(m, SHARED / "models" / m / f"{m}.gltf") for m in GLTF_MODELS]
    sources += [(Path(m).stem, SHARED / "models" / m) for m in OBJ_MODELS]
    (work / "models").mkdir()
    for stem, source in sources:
        for precision in ("single", "double"):
            target = work / "models" / f"{stem}-{precision}.ob3d"
            target.write_bytes(_convert(schema, source, precision))
            out.append((precision, target))
    return out


@pytest.fixture(scope="module")
def blender(built: tuple[str, bytes], work: Path, schema: Schema) -> Blender:
    reason = _bpy_reason()
    if reason is not None:
        pytest.skip(reason)
    if not SHARED.is_dir():
        pytest.skip("../shared (the models) is not beside this clone")
    (work / "ext.zip").write_bytes(built[1])
    (work / "out").mkdir()
    jobs: list[dict[str, Any]] = []
    for p in sorted((CORPUS / "valid").glob("*.ob3d")):
        jobs.append({"import": str(p), "export": str(work / "out" / p.name)})  # the panel's default: as imported
    for p in sorted((CORPUS / "invalid").glob("*.ob3d")):
        jobs.append({"import": str(p)})
    jobs.append({"import": str(work / "not-there.ob3d")})
    for precision, p in _models(schema, work):
        jobs.append({"import": str(p), "export": str(work / "out" / f"again-{p.name}"), "precision": precision})
    for m in GLTF_MODELS:
        model = SHARED / "models" / m / f"{m}.gltf"
        jobs.append({"gltf": str(model), "export": str(work / "out" / f"blender-{m}.ob3d"), "precision": "double"})
    names = work / "names.ob3d"  # names Blender cannot hold as they are
    scene = Scene(nodes=[Node(n, None) for n in NAMES])
    for i in range(len(NAMES)):
        scene.add_vertex((float(i), 0.0, 0.0), i)
    names.write_bytes(bytes(ob3d.encode(ob3d.from_json(sceneio.scene_to_json(schema, scene, "single")))))
    jobs.append({"import": str(names), "export": str(work / "out" / "names.ob3d")})
    wire = work / "edges.ob3d"  # a triangle of node 0 with an edge on it, a loose edge, and one of no node
    scene = Scene(nodes=[Node("wire", None)], faces=[([0, 1, 2], 0)], edges=[(3, 0), (0, 1), (4, 5)])
    for p, node in (((0.0, 0.0, 0.0), 0), ((1.0, 0.0, 0.0), 0), ((0.0, 1.0, 0.0), 0), ((0.0, 0.0, 1.0), 0),
                    ((2.0, 0.0, 0.0), None), ((2.0, 1.0, 0.0), None)):  # fmt: skip
        scene.add_vertex(p, node)
    wire.write_bytes(bytes(ob3d.encode(ob3d.from_json(sceneio.scene_to_json(schema, scene, "single")))))
    jobs.append({"import": str(wire), "export": str(work / "out" / "edges.ob3d")})
    teapot = work / "models" / "teapot-single.ob3d"
    jobs.append({"import": str(teapot), "select": ["Top"], "export": str(work / "out" / "top.ob3d")})
    jobs.append({"import": str(teapot), "light": True, "export": str(work / "out" / "lit.ob3d")})
    jobs.append({"import": str(teapot), "nudge": "Top", "export": str(work / "out" / "nudged.ob3d")})
    (work / "jobs.jsonl").write_text("".join(json.dumps(j) + "\n" for j in jobs), encoding="utf-8")
    env = {**os.environ, "BLENDER_USER_RESOURCES": str(work / "resources")}
    done = subprocess.run([str(BPY), str(DRIVER), str(work / "ext.zip"), str(work / "jobs.jsonl")],
                          capture_output=True, text=True, env=env, timeout=900, check=False)  # fmt: skip
    lines = done.stdout.splitlines()
    assert any(line.startswith('{"installed"') for line in lines), (done.stdout[-2000:], done.stderr[-2000:])
    answers: list[dict[str, Any]] = []
    printed: list[str] = []
    installed = {}
    for line in lines:
        if line.startswith('{"installed"'):
            installed = json.loads(line)
        elif line.startswith('{"job"'):
            answer = json.loads(line)
            answer["printed"], printed = printed, []
            answer["spec"] = jobs[answer["job"]]
            answers.append(answer)
        else:
            printed.append(line)
    assert done.returncode == 0 and len(answers) == len(jobs), (done.stdout[-2000:], done.stderr[-3000:])
    assert "Traceback" not in done.stdout + done.stderr, (done.stdout + done.stderr)[-3000:]
    return Blender(answers, installed)


def test_installs_through_blenders_own_operator(blender: Blender) -> None:
    assert blender.installed == {"installed": True, "registered": True}


def test_every_valid_corpus_file_imports(blender: Blender) -> None:
    corpus = [a for a in blender.answers if "/corpus/valid/" in a["spec"].get("import", "")]
    assert len(corpus) == len(list((CORPUS / "valid").glob("*.ob3d")))
    bad = [(a["spec"]["import"], a["reports"]) for a in corpus if not a["ok"]]
    assert not bad, bad[:5]
    for a in corpus:  # what could not be carried is said, as a warning, never as an error
        assert not [line for line in a["printed"] if line.startswith("Error")], a["printed"]


def test_a_file_the_codec_refuses_is_its_line(blender: Blender) -> None:
    """Blender's error report is the codec's own line (category, offset, schema path), nothing else."""
    refused = [a for a in blender.answers if "/corpus/invalid/" in a["spec"].get("import", "")]
    assert len(refused) == len(list((CORPUS / "invalid").glob("*.ob3d")))
    for a in refused:
        data = Path(a["spec"]["import"]).read_bytes()
        with pytest.raises(ob3d.Ob3dError) as caught:
            ob3d.decode(data)
        assert not a["ok"]
        assert a["reports"] == [f"Error: {caught.value}"], (a["spec"], a["reports"])
    [missing] = [a for a in blender.answers if a["spec"].get("import", "").endswith("not-there.ob3d")]
    assert missing["reports"] == [
        f"Error: io-error at {missing['spec']['import']}: cannot read: No such file or directory"
    ]


# ---------------------------------------------------------------- comparing scenes


def _close(a: Any, b: Any) -> bool:
    if isinstance(a, tuple | list):
        return isinstance(b, tuple | list) and len(a) == len(b) and all(_close(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, float) or isinstance(b, float):
        if a is None or b is None:
            return a is b
        if math.isnan(a) or math.isnan(b) or math.isinf(a) or math.isinf(b):
            return a == b or (math.isnan(a) and math.isnan(b))
        return abs(a - b) <= TOLERANCE * max(1.0, abs(a), abs(b)) or abs(a - b) < 1e-30
    return bool(a == b)


def _scene(schema: Schema, path: Path) -> Scene:
    scene = sceneio.doc_to_scene(schema, ob3d.decode(path.read_bytes()))
    scene.cut_loops()
    return scene


def _in_time(keys: list[Key]) -> list[Key]:
    """Keyframes as Blender can hold them: finite times, in time order, the last of a time kept."""
    by_time = {k.time: k for k in keys if math.isfinite(k.time)}
    return [by_time[t] for t in sorted(by_time)]


def _facts(scene: Scene) -> dict[str, Any]:
    """A scene's values, hierarchy and references, in the file's order."""
    nodes = []
    for n in scene.nodes:
        p = n.placement
        camera = (n.camera.yfov, n.camera.aspect) if n.camera else None
        keys = [(k.time, k.placement.origin, k.placement.axes, k.placement.size) for k in _in_time(n.keys)]
        nodes.append((n.name, n.parent, p.origin, p.axes, p.size, n.material, n.clone, camera, keys))
    materials = [tuple(vars(m).values()) for m in scene.materials]
    return {"positions": scene.positions, "vertex spaces": scene.vertex_nodes, "polygons": scene.faces,
            "nodes": nodes, "materials": materials}  # fmt: skip


def _finite(p: Sequence[float]) -> bool:
    return all(math.isfinite(c) for c in p)


def test_import_then_export_gives_back_the_scene(blender: Blender, schema: Schema) -> None:
    """Every valid corpus file: the scene read back from what the extension wrote is the
    file's (hierarchy, names, placements, clones, materials, cameras, keyframes), its
    values within float32 (Blender keeps float32), save for positions that are not
    finite float32 numbers, which Blender cannot hold and the import says so."""
    checked = 0
    for a in blender.answers:
        spec = a["spec"]
        if "/corpus/valid/" not in spec.get("import", "") or "export" not in spec:
            continue
        before, after = _facts(_scene(schema, Path(spec["import"]))), _facts(_scene(schema, Path(spec["export"])))
        if not all(_finite(p) for p in before["positions"]):
            assert any("not a finite number" in line for line in a["printed"]), a["printed"]
            kept = [i for i, p in enumerate(before["positions"]) if _finite(p)]
            before["positions"] = [before["positions"][i] for i in kept]
            after["positions"] = [after["positions"][i] for i in kept]
        for key in before:
            assert _close(before[key], after[key]), (Path(spec["import"]).name, key, before[key], after[key])
        checked += 1
    assert checked == len(list((CORPUS / "valid").glob("*.ob3d")))


def test_what_was_written_validates_and_decodes_alike(blender: Blender, schema: Schema, codecs: Any) -> None:
    """Every file the exporter wrote: no finding of `ob3d validate` that the file it came from did not
    have (a kept BACK chunk still names the textures its file had not), and the same OB3D-JSON from every codec."""
    written = [a["spec"] for a in blender.answers if "export" in a["spec"] and a["ok"]]
    assert len(written) > 150
    clean = 0
    for spec in written:
        path = Path(spec["export"])
        data = path.read_bytes()
        source = Path(spec.get("import", ""))
        had = Counter(f.rule for f in validate(schema, source.read_bytes())) if "import" in spec else Counter()
        # as many of each rule's findings at most (a message may say it otherwise: "VERT has 0 records")
        assert not Counter(f.rule for f in validate(schema, data)) - had, path.name
        clean += not had
        answers = {name: codec.request("decode", data) for name, codec in codecs.all()}
        texts = {name: (a.status, a.payload) for name, a in answers.items()}
        assert len(set(texts.values())) == 1 and next(iter(texts.values()))[0] == "ok", (path.name, texts.keys())
    assert clean > 100


def test_the_chunks_no_role_names_come_back(blender: Blender) -> None:
    """A chunk the scene does not carry (SPLN, MACR, BACK...) is kept by the import and
    written back by the export, as the file had it."""
    from ob3dgen.paths import DEFAULT_SCHEMA
    from ob3dgen.schema.loader import load_schema

    mapped = sceneio.mapped_chunks(load_schema(DEFAULT_SCHEMA))
    seen = 0
    for a in blender.answers:
        spec = a["spec"]
        if "/corpus/valid/" not in spec.get("import", "") or "export" not in spec:
            continue
        before = [c for c in json.loads(ob3d.to_json(ob3d.decode(Path(spec["import"]).read_bytes())))["chunks"]
                  if c["id"] not in mapped]  # fmt: skip
        after = [c for c in json.loads(ob3d.to_json(ob3d.decode(Path(spec["export"]).read_bytes())))["chunks"]
                 if c["id"] not in mapped]  # fmt: skip
        if before and not any("PREF settings changed" in line for line in a["printed"]):
            assert after == before, Path(spec["import"]).name
            seen += 1
    assert seen >= 5


def test_bytes_come_back_where_the_exporters_choices_are_the_files(blender: Blender, schema: Schema) -> None:
    """The shared models as `ob3d convert` writes them, imported and exported with the same
    float variant: IEEE single files come back byte for byte; IEEE double ones as the same
    scene within float32 (Blender keeps float32), and byte for byte where float32 held every value."""
    identical = []
    for a in blender.answers:
        spec = a["spec"]
        if "/models/" not in spec.get("import", "") or {"select", "light", "nudge"} & spec.keys():
            continue
        assert a["ok"], a
        before, after = Path(spec["import"]).read_bytes(), Path(spec["export"]).read_bytes()
        if spec["precision"] == "single":
            assert after == before, Path(spec["import"]).name
        else:
            for key, value in _facts(_scene(schema, Path(spec["import"]))).items():
                assert _close(value, _facts(_scene(schema, Path(spec["export"])))[key]), (spec["import"], key)
        identical.append(before == after)
    assert len(identical) == 2 * (len(GLTF_MODELS) + len(OBJ_MODELS)) and sum(identical) >= len(identical) // 2 + 2


def _posed(scene: Scene, t: float) -> Scene:
    """The scene at time t: each keyframed node at its last key up to t (its first before that)."""
    scene = copy.deepcopy(scene)
    for n in scene.nodes:
        if n.keys:
            n.placement = ([k for k in n.keys if k.time <= t + 1e-6] or n.keys)[-1].placement
    return scene


def _triangles(scene: Scene) -> list[list[tuple[float, float, float]]]:
    return [[pts[0], pts[k], pts[k + 1]] for pts, _ in scene.drawn() for k in range(1, len(pts) - 1)]


def _worst_pairing(x: list[list[tuple[float, float, float]]], y: list[list[tuple[float, float, float]]]) -> float:
    """Pair each triangle of y with the nearest unpaired one of x (by their centres, in a grid, any
    rotation of the corners); the largest relative difference of a pair (inf: a triangle without one)."""
    if len(x) != len(y):
        return math.inf
    cell = 1e-2
    grid: dict[tuple[int, ...], list[int]] = defaultdict(list)

    def where(t: list[tuple[float, float, float]]) -> tuple[int, ...]:
        return tuple(math.floor(sum(p[i] for p in t) / 3 / cell) for i in range(3))

    def apart(a: list[tuple[float, float, float]], b: list[tuple[float, float, float]]) -> float:
        return min(max(abs(u - v) / max(1.0, abs(u)) for p, q in zip(a, b[r:] + b[:r], strict=True)
                       for u, v in zip(p, q, strict=True)) for r in range(3))  # fmt: skip

    for k, t in enumerate(x):
        grid[where(t)].append(k)
    used: set[int] = set()
    worst = 0.0
    for t in y:
        c = where(t)
        near = [
            k for d in range(27) for k in grid.get((c[0] + d // 9 - 1, c[1] + d // 3 % 3 - 1, c[2] + d % 3 - 1), ())
        ]
        best = min(((apart(x[k], t), k) for k in near if k not in used), default=None)
        if best is None:
            return math.inf
        used.add(best[1])
        worst = max(worst, best[0])
    return worst


@requires_shared
def test_blenders_gltf_importer_agrees_with_ob3d_convert(blender: Blender, schema: Schema, work: Path) -> None:
    """An independent consumer: glTF through Blender's own glTF importer and our exporter draws
    what `ob3d convert` of the same model draws, at every keyframe time, within float32."""
    for m in GLTF_MODELS:
        [a] = [a for a in blender.answers if a["spec"].get("gltf", "").endswith(f"/{m}.gltf")]
        assert a["ok"], a
        converted = work / f"convert-{m}.ob3d"
        converted.write_bytes(_convert(schema, SHARED / "models" / m / f"{m}.gltf"))
        ours, theirs = _scene(schema, converted), _scene(schema, Path(a["spec"]["export"]))
        times = sorted({k.time for n in ours.nodes for k in n.keys}) or [0.0]
        assert sorted(len(n.keys) for n in ours.nodes) == sorted(len(n.keys) for n in theirs.nodes), m
        for t in times:
            worst = _worst_pairing(_triangles(_posed(ours, t)), _triangles(_posed(theirs, t)))
            assert worst <= TOLERANCE, (m, t, worst)


def test_export_of_the_selection_and_what_it_cannot_carry(blender: Blender, schema: Schema) -> None:
    [top] = [a for a in blender.answers if "select" in a["spec"]]
    assert top["ok"]
    scene = _scene(schema, Path(top["spec"]["export"]))
    assert [n.name for n in scene.nodes] == ["Top"] and scene.faces
    [lit] = [a for a in blender.answers if "light" in a["spec"]]
    assert lit["ok"] and "Warning: dropped 1 light objects (OB3D holds meshes, empties and cameras)" in lit["printed"]
    assert [n.name for n in _scene(schema, Path(lit["spec"]["export"])).nodes] == ["Base", "Top"]


def test_names_blender_cannot_hold_come_back(blender: Blender, schema: Schema) -> None:
    """Blender ends a name at a NUL, cuts it at 63 bytes and makes it unique (and gives an empty
    one a name); the file's names come back as they were."""
    [a] = [a for a in blender.answers if a["spec"].get("import", "").endswith("/names.ob3d")]
    assert a["ok"] and a["objects"] == len(NAMES)
    written = [n.name for n in _scene(schema, Path(a["spec"]["export"])).nodes]
    assert written == list(NAMES)


def test_what_is_changed_in_blender_is_what_is_written(blender: Blender, schema: Schema, work: Path) -> None:
    """The values import kept stand only while Blender shows what import made of them: moved up
    by 1 in Blender (+Z) is 1 along OB3D's +Y (R40); a new base colour is the new diffuse colour."""
    [a] = [a for a in blender.answers if "nudge" in a["spec"]]
    assert a["ok"], a
    before, after = _scene(schema, work / "models" / "teapot-single.ob3d"), _scene(schema, Path(a["spec"]["export"]))
    [top_before] = [n for n in before.nodes if n.name == "Top"]
    [top_after] = [n for n in after.nodes if n.name == "Top"]
    x, y, z = top_before.placement.origin
    assert top_after.placement.origin == (x, y + 1.0, z) and top_after.placement.axes == top_before.placement.axes
    assert [m.diffuse for m in after.materials] == [(0.25, 0.5, 0.75)]
    assert [m.ambient for m in after.materials] == [m.ambient for m in before.materials]  # untouched: as it was
    # Top's vertices stand in the world in the file: they move with it, the others stay
    top = [n.name for n in before.nodes].index("Top")
    moved = {v for points, node in before.faces if before.owner(node) == top for v in points}
    want = [(p[0], p[1] + 1.0, p[2]) if v in moved else p for v, p in enumerate(before.positions)]
    assert moved and _close(after.positions, want) and after.faces == before.faces


def test_edges_are_mesh_edges_and_come_back(blender: Blender, schema: Schema, work: Path) -> None:
    """EDGE records (edge-points) are edges of the mesh of their first vertex's node, a polygon's own
    edges are not written, and the file comes back byte for byte."""
    [a] = [a for a in blender.answers if a["spec"].get("import", "").endswith("/edges.ob3d")]
    assert a["ok"] and not [line for line in a["printed"] if line.startswith(("Warning", "Error"))], a["printed"]
    assert _scene(schema, Path(a["spec"]["export"])).edges == [(3, 0), (0, 1), (4, 5)]
    assert Path(a["spec"]["export"]).read_bytes() == (work / "edges.ob3d").read_bytes()
