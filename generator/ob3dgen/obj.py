"""Wavefront OBJ to and from OB3D: vertices, polygons, objects and groups.

The 3-D facts go where the schema's ``roles`` say (vertex-position,
polygon-points, polygon-node, node-name, node-parent, node-kind), so this
module names no tag itself. An OBJ maps to OB3D as:

- each ``v x y z`` to a VERT record with its position (IEEEDOUBLE by
  default, so every decimal an OBJ holds survives as the double it reads as;
  ``single`` rounds to IEEESINGLE);
- each ``o`` and ``g`` to a HIER record of kind object with its name, a
  group's parent being the object it stands in;
- each ``f`` to a PRIM record of its vertices (polygons stay polygons) and
  the node it belongs to.

What OB3D has no place for (texture coordinates, normals, materials,
smoothing groups, lines and points) is dropped and counted, and the
converter reports it; docs/convert.md lists it.
"""

from __future__ import annotations

import json
import math
import struct
from collections import Counter
from dataclasses import dataclass, field
from typing import Any

import ob3d

from .model import FloatKind, Role, Schema, TagsType
from .values import pairs


class ObjError(Exception):
    """An OBJ line this reader cannot take: ``bad-obj at FILE:LINE: message``."""

    def __init__(self, where: str, line: int, message: str) -> None:
        super().__init__(f"bad-obj at {where}:{line}: {message}")


@dataclass
class Node:
    name: str
    parent: int | None  # index into Mesh.nodes


@dataclass
class Mesh:
    positions: list[tuple[float, float, float]] = field(default_factory=list)
    faces: list[tuple[list[int], int | None]] = field(default_factory=list)  # 0-based vertices, node
    nodes: list[Node] = field(default_factory=list)
    dropped: Counter[str] = field(default_factory=Counter)


# ---------------------------------------------------------------- OBJ text

_DROPPED = {"vt": "texture coordinates", "vn": "normals", "vp": "parameter-space vertices",
            "usemtl": "material uses", "mtllib": "material libraries", "s": "smoothing groups",
            "l": "lines", "p": "points"}  # fmt: skip


def read_obj(text: str, where: str) -> Mesh:
    mesh = Mesh()
    obj: int | None = None  # the current `o` node
    node: int | None = None  # the node faces go to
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
                mesh.dropped["vertex colours"] += 1
            mesh.positions.append((x, y, z))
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
                k = i - 1 if i > 0 else len(mesh.positions) + i  # negative: counted back from the last
                if i == 0 or not 0 <= k < len(mesh.positions):
                    raise ObjError(where, number, f"vertex {i} of {len(mesh.positions)} defined so far")
                points.append(k)
            mesh.faces.append((points, node))
        elif word == "o":
            mesh.nodes.append(Node(" ".join(args) or "object", None))
            obj = node = len(mesh.nodes) - 1
        elif word == "g":
            mesh.nodes.append(Node(" ".join(args) or "default", obj))
            node = len(mesh.nodes) - 1
        elif word in _DROPPED:
            mesh.dropped[_DROPPED[word]] += 1
        else:
            mesh.dropped[f"'{word}' statements"] += 1
    return mesh


def write_obj(mesh: Mesh, header: str) -> str:
    out = [f"# {header}"]
    out += [f"v {_num(x)} {_num(y)} {_num(z)}" for x, y, z in mesh.positions]
    current: int | None = None
    for points, node in mesh.faces:
        if node is not None and node != current:
            n = mesh.nodes[node]
            out.append(f"{'g' if n.parent is not None else 'o'} {n.name}")
            current = node
        out.append("f " + " ".join(str(p + 1) for p in points))
    # nodes no face names (an object whose faces all sit in its groups, an empty group)
    named = {node for _, node in mesh.faces}
    for i, n in enumerate(mesh.nodes):
        if i not in named:
            out.append(f"# {'g' if n.parent is not None else 'o'} {n.name} (no faces)")
    return "\n".join(out) + "\n"


def _num(x: float) -> str:
    """The shortest decimal that reads back to the same double."""
    text = repr(x)
    return text[:-2] if text.endswith(".0") else text


# ---------------------------------------------------------------- OB3D


def _kind(schema: Schema, role: Role) -> FloatKind:
    f = next(f for f in schema.tag(role.tag).fields if f.name == role.field)
    assert isinstance(f.type, FloatKind), role
    return f.type


def mesh_to_json(schema: Schema, mesh: Mesh, precision: str = "double") -> str:
    """The mesh as an OB3D-JSON document."""
    position, points = schema.role("vertex-position"), schema.role("polygon-points")
    kind = _kind(schema, position)
    encoding = {"double": "ieee-double", "single": "ieee-single"}[precision]
    variant = next(v for v in kind.variants if v.encoding == encoding)
    chunks: list[dict[str, Any]] = []
    if variant != kind.default:
        chunks.append({"id": schema.pref.chunk, schema.pref.field: f"{kind.pref}={variant.name}\n"})
    if mesh.nodes:
        name, parent, kind_role = schema.role("node-name"), schema.role("node-parent"), schema.role("node-kind")
        records = []
        for n in mesh.nodes:
            tags: list[dict[str, Any]] = [{"tag": name.tag, name.field: n.name}]
            tags.append({"tag": kind_role.tag, kind_role.field: kind_role.value})
            if n.parent is not None:
                tags.append({"tag": parent.tag, parent.field: n.parent})
            records.append({"tags": tags})
        chunks.append({"id": name.chunk, "records": records})
    fmt = ">d" if precision == "double" else ">f"  # the variant's bits, as OB3D-JSON spells them
    vertices = [
        {"tags": [{"tag": position.tag, position.field: [struct.pack(fmt, c).hex() for c in p]}]}
        for p in mesh.positions
    ]
    chunks.append({"id": position.chunk, "records": vertices})
    node_role = schema.role("polygon-node")
    faces = []
    for face, node in mesh.faces:
        tags = [{"tag": points.tag, points.field: face}]
        if node is not None:
            tags.append({"tag": node_role.tag, node_role.field: node})
        faces.append({"tags": tags})
    chunks.append({"id": points.chunk, "records": faces})
    return json.dumps({"format": "OB3D-JSON/1", "chunks": chunks})


def _values(schema: Schema, record: Any, chunk: str) -> dict[str, dict[str, Any]]:
    """A record's tags by name, each as its schema fields' values (the first of each tag)."""
    out: dict[str, dict[str, Any]] = {}
    tags = next(v for f, v in pairs(record, schema.chunk(chunk).record) if isinstance(f.type, TagsType))
    for tag in tags:
        name = getattr(tag, "NAME", None)
        if name is None or name in out:
            continue
        out[name] = {f.name: v for f, v in pairs(tag, schema.tag(name).fields)}
    return out


def doc_to_mesh(schema: Schema, doc: ob3d.Document) -> Mesh:
    """The vertices, polygons and nodes of a decoded document (its other content is counted as dropped)."""
    roles = {r.name: r for r in schema.roles}
    position, points = roles["vertex-position"], roles["polygon-points"]
    mesh = Mesh()
    records: dict[str, list[Any]] = {}
    for chunk in doc.chunks:
        chunk_id = getattr(chunk, "ID", getattr(chunk, "id", "?"))
        if hasattr(chunk, "records"):
            records.setdefault(chunk_id, []).extend(chunk.records)
        elif chunk_id != schema.pref.chunk:  # PREF only says how the floats were written
            mesh.dropped[f"{chunk_id} chunks"] += 1
    for record in records.get(roles["node-name"].chunk, []):
        tags = _values(schema, record, roles["node-name"].chunk)
        name = tags.get(roles["node-name"].tag, {}).get(roles["node-name"].field, "node")
        parent = tags.get(roles["node-parent"].tag, {}).get(roles["node-parent"].field)
        mesh.nodes.append(Node(name, parent))
    for record in records.get(position.chunk, []):
        tags = _values(schema, record, position.chunk)
        value = tags.get(position.tag, {}).get(position.field)
        if value is None:
            mesh.dropped["vertices without a position (written as 0 0 0)"] += 1
            mesh.positions.append((0.0, 0.0, 0.0))
            continue
        numbers = [v.value for v in value]
        if any(n is None for n in numbers):  # a CHARSTRING that is not a number (R8)
            mesh.dropped["positions that are not numbers (written as 0 0 0)"] += 1
            numbers = [0.0, 0.0, 0.0]
        x, y, z = (float(n) for n in numbers)
        mesh.positions.append((x, y, z))
    for record in records.get(points.chunk, []):
        tags = _values(schema, record, points.chunk)
        face = tags.get(points.tag, {}).get(points.field)
        if face is None:
            mesh.dropped["primitives that are not polygons"] += 1
            continue
        node = tags.get(roles["polygon-node"].tag, {}).get(roles["polygon-node"].field)
        mesh.faces.append((list(face), node if node is not None and 0 <= node < len(mesh.nodes) else None))
    kept = [(f, n) for f, n in mesh.faces if len(f) >= 3 and all(0 <= p < len(mesh.positions) for p in f)]
    if len(kept) < len(mesh.faces):  # `ob3d validate` names them (R22)
        what = "polygons of fewer than 3 vertices or naming a vertex that is not there"
        mesh.dropped[what] += len(mesh.faces) - len(kept)
        mesh.faces = kept
    for chunk_id, recs in records.items():
        if chunk_id not in (position.chunk, points.chunk, roles["node-name"].chunk):
            mesh.dropped[f"{chunk_id} records"] += len(recs)
    return mesh


def report(mesh: Mesh) -> list[str]:
    """What a conversion could not carry, one line each."""
    return [f"dropped {n} {what}" for what, n in sorted(mesh.dropped.items())]

