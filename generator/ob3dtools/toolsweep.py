"""`ob3d sweep --tools`: the converter and the field tools on hostile input (issue 31).

The codecs' sweeps (ob3d_conformance.sweeps) ask every codec the same question;
this one asks the tools around them whether they hold: every field of a glTF, an
OBJ and an MTL made here set in turn to a hostile value (huge, negative, NaN,
infinite, of the wrong type, nested deep, a reference to itself, a path outside
the model's folder), and every conformance corpus file given to info, show,
preview, validate and convert. Each run is a process with a time limit, and must:

- end within the limit (no hang) with exit status 0, 1 or 2;
- print no traceback;
- leave no output file when it fails;
- put nothing of the file beside the model's folder into any output: a
  triangle there, at coordinates no input has, that an outside reference
  would bring in.

    ob3d sweep --tools [--sample N]      # every Nth input of each kind; CI runs a sample
"""

from __future__ import annotations

import json
import math
import shutil
import struct
import subprocess
import tempfile
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

SECRET = (1234.5, 6789.25, -4242.125)  # no input of the sweep has these coordinates
SECONDS = 20  # a run's limit: any input here takes well under a second or two
KINDS = ("gltf", "obj", "mtl", "ob3d")

HOSTILE: tuple[Any, ...] = (
    -1, 0, 2**31, 2**63, 1e308, -1e308, math.nan, math.inf, 1.5, "x", "", None, True, [], {}, [[[[[]]]]],
    "../secret/tri.bin", "/etc/passwd", "file:///etc/passwd", "%2e%2e/secret/tri.bin", "tri.bin\u0000",
)  # fmt: skip
OBJ_HOSTILE = ("-1", "0", "99999999999", "1e400", "-1e400", "nan", "inf", "x", "", "../secret/x.mtl", "/etc/passwd",
               "a\x00b", "#", "1/2/3/4", "-99999999999")  # fmt: skip


def _triangle() -> bytes:
    return struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)


def _secret_triangle() -> bytes:
    x, y, z = SECRET
    return struct.pack("<9f", x, y, z, x, y + 1, z, x + 1, y, z)


def gltf_base() -> tuple[dict[str, Any], bytes]:
    """A small glTF that touches every part the reader reads: nodes with children and TRS,
    two meshes, a material with a texture, a camera, an animation."""
    times, rot = struct.pack("<2f", 0, 1), struct.pack("<8f", 0, 0, 0, 1, 0, 0, 0.7071068, 0.7071068)
    blob = _triangle() + struct.pack("<3H", 0, 1, 2) + b"\0\0" + times + rot
    return {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "root", "children": [1, 2], "translation": [1, 2, 3]},
                  {"mesh": 0, "rotation": [0, 0, 0, 1], "scale": [1, 1, 1]},
                  {"mesh": 0, "camera": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0, "mode": 4}]}],
        "materials": [{"name": "m", "pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0, 1], "metallicFactor": 0.5,
                       "baseColorTexture": {"index": 0}}, "emissiveFactor": [0, 0, 0]}],
        "textures": [{"source": 0}], "images": [{"uri": "tex.png"}],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "aspectRatio": 1.5}}],
        "animations": [{"channels": [{"sampler": 0, "target": {"node": 1, "path": "rotation"}}],
                        "samplers": [{"input": 2, "output": 3, "interpolation": "LINEAR"}]}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                      {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
                      {"bufferView": 2, "componentType": 5126, "count": 2, "type": "SCALAR"},
                      {"bufferView": 3, "componentType": 5126, "count": 2, "type": "VEC4"}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                        {"buffer": 0, "byteOffset": 36, "byteLength": 6},
                        {"buffer": 0, "byteOffset": 44, "byteLength": 8},
                        {"buffer": 0, "byteOffset": 52, "byteLength": 32}],
        "buffers": [{"uri": "tri.bin", "byteLength": len(blob)}],
    }, blob  # fmt: skip


def _leaves(o: Any, path: tuple[Any, ...] = ()) -> Iterator[tuple[Any, ...]]:
    yield path
    if isinstance(o, dict):
        for k, v in o.items():
            yield from _leaves(v, (*path, k))
    elif isinstance(o, list):
        for i, v in enumerate(o):
            yield from _leaves(v, (*path, i))


def _set(o: Any, path: tuple[Any, ...], value: Any) -> Any:
    """A copy of ``o`` with the value at ``path`` (made, where a key is not there yet)."""
    if not path:
        return value
    copy = dict(o) if isinstance(o, dict) else list(o)
    copy[path[0]] = _set(o.get(path[0]) if isinstance(o, dict) else o[path[0]], path[1:], value)
    return copy


def gltf_inputs() -> Iterator[tuple[str, bytes]]:
    base, _ = gltf_base()
    for path in _leaves(base):
        if not path:
            continue
        for v in HOSTILE:
            yield "/".join(map(str, path)) + f"={v!r}"[:40], json.dumps(_set(base, path, v)).encode()
    # loops and depth the leaf values do not reach
    yield "nodes/0/children=[0]", json.dumps(_set(base, ("nodes", 0, "children"), [0, 1])).encode()
    yield "nodes/1/children=[0]", json.dumps(_set(base, ("nodes", 1, "children"), [0])).encode()
    yield "extras=deep", b'{"asset":{"version":"2.0"},"extras":' + b"[" * 50_000 + b"]" * 50_000 + b"}"


OBJ_BASE = ("mtllib m.mtl", "o one", "v 0 0 0", "v 1 0 0", "v 0 1 0", "v 1 1 0", "usemtl red", "f 1 2 3",
            "g part", "usemtl blue", "f 2 4 3", "vt 0 0", "vn 0 0 1", "s 1", "f 1/1/1 2/1/1 3/1/1")  # fmt: skip
MTL_BASE = ("newmtl red", "Kd 1 0 0", "Ns 10", "d 0.5", "newmtl blue", "Kd 0 0 1", "Ke 0.1 0.1 0.1", "Ni 1.5",
            "Tr 0.2", "map_Kd tex.png")  # fmt: skip


def _token_variants(lines: tuple[str, ...]) -> Iterator[tuple[str, tuple[str, ...]]]:
    for n, line in enumerate(lines):
        words = line.split()
        for k in range(len(words)):
            for v in OBJ_HOSTILE:
                changed = " ".join([*words[:k], v, *words[k + 1 :]])
                yield f"line {n + 1} word {k + 1}={v!r}", (*lines[:n], changed, *lines[n + 1 :])
    yield "many faces", (*lines, *["f 1 2 3"] * 20_000)
    yield "deep groups", (*lines, *[f"g g{i}" for i in range(5000)], "f 1 2 3")


def obj_inputs() -> Iterator[tuple[str, bytes, bytes]]:
    for what, lines in _token_variants(OBJ_BASE):
        yield what, ("\n".join(lines) + "\n").encode(), ("\n".join(MTL_BASE) + "\n").encode()


def mtl_inputs() -> Iterator[tuple[str, bytes, bytes]]:
    for what, lines in _token_variants(MTL_BASE):
        yield what, ("\n".join(OBJ_BASE) + "\n").encode(), ("\n".join(lines) + "\n").encode()


@dataclass
class Tally:
    runs: dict[str, int] = field(default_factory=dict)
    problems: list[str] = field(default_factory=list)


def _secret_in(data: bytes) -> bool:
    x, y, _ = SECRET
    return any(p in data for p in (struct.pack("<f", x), struct.pack(">f", x), struct.pack(">d", x), b"1234.5",
                                   struct.pack("<f", y), struct.pack(">f", y)))  # fmt: skip


def _run(tally: Tally, kind: str, what: str, argv: list[str], outputs: list[Path]) -> None:
    tally.runs[kind] = tally.runs.get(kind, 0) + 1
    where = f"{kind} {what}: ob3d {' '.join(a if len(a) < 60 else a[:57] + '...' for a in argv)}"
    try:
        done = subprocess.run(["ob3d", *argv], capture_output=True, timeout=SECONDS)
    except subprocess.TimeoutExpired:
        tally.problems.append(f"{where}: no answer in {SECONDS} s")
        return
    err = done.stderr.decode("utf-8", "replace")
    if done.returncode not in (0, 1, 2):
        tally.problems.append(f"{where}: exit {done.returncode}: {err[-300:]}")
    if "Traceback" in err:
        tally.problems.append(f"{where}: a traceback: {err[-300:]}")
    for out in outputs:
        if done.returncode != 0 and out.exists():
            tally.problems.append(f"{where}: failed and left {out.name}")
        if out.exists() and _secret_in(out.read_bytes()):
            tally.problems.append(f"{where}: {out.name} holds the file outside the model's folder")
    if _secret_in(done.stdout):
        tally.problems.append(f"{where}: its output holds the file outside the model's folder")


def _keep(counter: dict[str, int], kind: str, sample: int) -> bool:
    counter[kind] = counter.get(kind, 0) + 1
    return (counter[kind] - 1) % sample == 0


def sweep(sample: int = 1, kinds: tuple[str, ...] = KINDS) -> Tally:
    from ob3d_conformance.corpus import load

    tally = Tally()
    seen: dict[str, int] = {}
    root = Path(tempfile.mkdtemp(prefix="ob3d-toolsweep-"))
    try:
        secret = root / "secret"
        secret.mkdir()
        (secret / "tri.bin").write_bytes(_secret_triangle() * 10)
        (secret / "x.mtl").write_text(f"newmtl secret\nKd {SECRET[0]} {SECRET[1]} {SECRET[2]}\n")
        model = root / "model"
        model.mkdir()
        _, blob = gltf_base()
        (model / "tri.bin").write_bytes(blob)
        runs: list[tuple[str, str, str, bytes, bytes | None]] = []  # kind, what, file name, its bytes, the .mtl's
        if "gltf" in kinds:
            runs += [("gltf", what, "m.gltf", data, None) for what, data in gltf_inputs()]
        if "obj" in kinds:
            runs += [("obj", what, "m.obj", data, mtl) for what, data, mtl in obj_inputs()]
        if "mtl" in kinds:
            runs += [("mtl", what, "m.obj", data, mtl) for what, data, mtl in mtl_inputs()]
        for kind, what, name, data, mtl in runs:
            if not _keep(seen, kind, sample):
                continue
            (model / name).write_bytes(data)
            if mtl is not None:
                (model / "m.mtl").write_bytes(mtl)
            for to in (".ob3d", ".obj", ".glb"):
                out = root / f"out{to}"
                out.unlink(missing_ok=True)
                outputs = [out, out.with_suffix(".mtl")] if to == ".obj" else [out]
                out.with_suffix(".mtl").unlink(missing_ok=True)
                _run(tally, kind, what, ["convert", str(model / name), str(out)], outputs)
        if "ob3d" in kinds:
            for e in load():
                if e.kind not in ("valid", "invalid") or not _keep(seen, "ob3d", sample):
                    continue
                f = str(e.input_path)
                png, obj, gltf = root / "p.png", root / "c.obj", root / "c.gltf"
                for argv, outs in ((["info", f], []), (["show", f, "--offsets"], []), (["validate", f, "--json"], []),
                                   (["preview", f, "-o", str(png), "--size", "32"], [png]),
                                   (["convert", f, str(obj)], [obj]), (["convert", f, str(gltf)], [gltf]),
                                   (["iff", f, "--json"], [])):  # fmt: skip
                    for out in outs:
                        out.unlink(missing_ok=True)
                    _run(tally, "ob3d", e.name, argv, outs)
    finally:
        shutil.rmtree(root, ignore_errors=True)
    return tally


def main(sample: int, kinds: tuple[str, ...], show: int) -> int:
    tally = sweep(sample, kinds)
    for p in tally.problems[:show]:
        print(p)
    total = sum(tally.runs.values())
    counts = ", ".join(f"{k} {n}" for k, n in tally.runs.items())
    print(f"tool sweep: {total} runs ({counts}); {len(tally.problems)} problems")
    return 1 if tally.problems else 0
