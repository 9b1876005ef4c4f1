"""A scene (scene.py) to and from OB3D, through the schema's roles.

The roles say which chunk, tag and field carry each 3-D fact (a vertex's
position, a node's axes, a material's diffuse colour, a camera's field of
view), so this module names no tag itself: it writes an OB3D-JSON document
from a scene and reads a decoded document back into one. Where the source
is silent the schema's errata say how (R33 placements, R34 materials, R35
clones, R36 keyframes and cameras); what a scene cannot hold is counted as
dropped and reported.
"""

from __future__ import annotations

import itertools
import json
import math
import struct
from collections import Counter, defaultdict
from collections.abc import Callable
from typing import Any

import ob3d
from ob3dgen.schema.model import Field, FloatKind, Role, Schema, TagsType

from ob3dtools.values import Divisor, divided, divisors, pairs

from .scene import Camera, Key, Material, Node, Placement, Scene, Vec

_PACK = {"ieee-single": ">f", "ieee-double": ">d"}  # the variants a converter writes, as OB3D-JSON spells their bits

# The material's attributes the roles carry, as (role, Material attribute, colour or not)
_MATERIAL_ROLES = (
    ("attribute-diffuse", "diffuse", True), ("attribute-ambient", "ambient", True),
    ("attribute-specular", "specular", True), ("attribute-transmit", "transmit", True),
    ("attribute-emission", "emission", True), ("attribute-opacity", "opacity", False),
    ("attribute-refraction", "refraction", False), ("attribute-phong-size", "shininess", False),
    ("attribute-metallic", "metallic", False), ("attribute-roughness", "roughness", False),
)  # fmt: skip


class Writer:
    """Builds the OB3D-JSON of a scene, one tag at a time from its roles."""

    def __init__(self, schema: Schema, precision: str) -> None:
        self.schema = schema
        self.roles = {r.name: r for r in schema.roles}
        position = self.field(self.roles["vertex-position"])
        assert isinstance(position.type, FloatKind)
        self.coordinates = position.type
        encoding = {"double": "ieee-double", "single": "ieee-single"}[precision]
        self.coordinate_variant = next(v for v in position.type.variants if v.encoding == encoding)
        self.pref: dict[str, str] = {}  # the PREF lines the document needs
        self.dropped: Counter[str] = Counter()
        if self.coordinate_variant != position.type.default:
            self.pref[position.type.pref] = self.coordinate_variant.name

    def field(self, role: Role) -> Field:
        return role_field(self.schema, role)

    def record(self, chunk: str, tags: list[dict[str, Any]], *given: tuple[str, Any]) -> dict[str, Any]:
        """One record of its tags and the record fields roles set; any other is 0."""
        values = {self.roles[name].field: v for name, v in given}
        out: dict[str, Any] = {}
        for f in self.schema.chunk(chunk).record:
            if f.derived:
                continue
            out[f.name] = tags if isinstance(f.type, TagsType) else self.value(f, values.get(f.name, 0))
        return out

    def value(self, f: Field, v: Any) -> Any:
        """A value as OB3D-JSON spells it for field ``f``."""
        if isinstance(v, str):  # OB3D text is ISO-8859-1 (R9): what it cannot hold becomes "?"
            kept = v.encode("latin-1", errors="replace").decode("latin-1")
            if kept != v:
                self.dropped["characters outside ISO-8859-1 in names (written as ?)"] += sum(
                    1 for a, b in zip(v, kept, strict=True) if a != b
                )
            return kept
        if isinstance(f.type, FloatKind):
            variant = self.coordinate_variant if f.type == self.coordinates else f.type.default
            fmt = _PACK[variant.encoding]
            if isinstance(v, list | tuple):
                return [struct.pack(fmt, float(x)).hex() for x in v]
            return struct.pack(fmt, float(v)).hex()
        return list(v) if isinstance(v, tuple) else v

    def tag(self, *given: tuple[str, Any]) -> dict[str, Any]:
        """One tag from (role, value) pairs that share it; a field no role sets is 0 (R34)."""
        roles = [self.roles[name] for name, _ in given]
        assert roles[0].tag is not None and all(r.tag == roles[0].tag for r in roles), roles
        t = self.schema.tag(roles[0].tag)
        out: dict[str, Any] = {"tag": t.name}
        values = {r.field: v for r, (_, v) in zip(roles, given, strict=True)}
        for f in t.fields:
            if f.derived:
                continue
            if f.name in values:
                out[f.name] = self.value(f, values[f.name])
            else:
                out[f.name] = 0
        for r in roles:
            if r.unit is not None:  # the unit the role's values are in, said once in PREF
                unit = self.field(r).unit
                assert unit is not None
                self.pref[unit] = r.unit
        return out

    def placement(self, p: Placement) -> list[dict[str, Any]]:
        tags = []
        if p.origin != (0.0, 0.0, 0.0):
            tags.append(self.tag(("node-origin", p.origin)))
        if p.axes != Placement().axes:
            tags.append(self.tag(("node-axes", [x for row in p.axes for x in row])))
        if p.size != (1.0, 1.0, 1.0):
            tags.append(self.tag(("node-size", p.size)))
        return tags

    def node(self, n: Node) -> dict[str, Any]:
        tags = []
        if n.name is not None:
            tags.append(self.tag(("node-name", n.name)))
        kind = self.roles["node-kind"]
        tags.append(self.tag(("node-kind", kind.value)))
        if n.parent is not None:
            tags.append(self.tag(("node-parent", n.parent)))
        if n.clone is not None:
            tags.append(self.tag(("node-clone", n.clone)))
        if n.material is not None:
            tags.append(self.tag(("node-texture", n.material)))  # one texture per material, in the same order
        tags += self.placement(n.placement)
        if n.keys:
            tags.append(self.tag(("node-interpolation", self.roles["node-interpolation"].value)))
        before = n.placement
        for key in n.keys:
            tags.append(self.tag(("node-keyframe", key.time)))
            p = key.placement
            if p.origin != before.origin:
                tags.append(self.tag(("node-origin", p.origin)))
            if p.axes != before.axes:
                tags.append(self.tag(("node-axes", [x for row in p.axes for x in row])))
            if p.size != before.size:
                tags.append(self.tag(("node-size", p.size)))
            before = p
        return self.record(self.roles["node-name"].chunk, tags)

    def material(self, m: Material) -> tuple[dict[str, Any], dict[str, Any]]:
        """The attribute record and the texture record of a material."""
        tags = [self.tag(("attribute-name", m.name))]
        for role, attr, _ in _MATERIAL_ROLES:
            v = getattr(m, attr)
            if v is None or role in ("attribute-phong-size", "attribute-metallic", "attribute-roughness"):
                continue
            if role == "attribute-refraction":
                v = (v, v, v)  # one index per colour component
            tags.append(self.tag((role, v)))
        if m.shininess is not None:
            tags.append(self.tag(("attribute-phong-percent", 1.0), ("attribute-phong-size", m.shininess)))
        if m.metallic is not None or m.roughness is not None:
            metallic = 1.0 if m.metallic is None else m.metallic  # glTF's defaults
            roughness = 1.0 if m.roughness is None else m.roughness
            tags.append(self.tag(("attribute-metallic", metallic), ("attribute-roughness", roughness)))
        texture = [self.tag(("texture-attribute", len(self.attributes)))]
        if m.image is not None:
            texture.append(self.tag(("texture-image", m.image)))
        r = self.roles
        attribute = self.record(r["attribute-name"].chunk, tags)
        return attribute, self.record(r["texture-name"].chunk, texture, ("texture-name", m.name))

    attributes: list[dict[str, Any]]

    def document(self, scene: Scene) -> dict[str, Any]:
        r = self.roles
        self.attributes, textures = [], []
        for m in scene.materials:
            attribute, texture = self.material(m)
            textures.append(texture)
            self.attributes.append(attribute)
        nodes = [self.node(n) for n in scene.nodes]
        vertices = []
        for v, p in enumerate(scene.positions):
            tags = [self.tag(("vertex-position", p))]
            node = scene.node_of_vertex(v)
            if node is not None:
                tags.append(self.tag(("vertex-node", node)))
            vertices.append(self.record(r["vertex-position"].chunk, tags))
        edges = [self.record(r["edge-points"].chunk, [], ("edge-points", list(e))) for e in scene.edges]
        faces = []
        for face, node in scene.faces:
            tags = [self.tag(("polygon-points", face))]
            if node is not None:
                tags.append(self.tag(("polygon-node", node)))
            faces.append(self.record(r["polygon-points"].chunk, tags))
        cameras = []
        for i, n in enumerate(scene.nodes):
            if n.camera is not None:
                tags = [self.tag(("camera-node", i)), self.tag(("camera-fov", n.camera.yfov))]
                if n.camera.aspect is not None:
                    tags.append(self.tag(("camera-medium-width", n.camera.aspect), ("camera-medium-height", 1.0)))
                cameras.append(self.record(r["camera-node"].chunk, tags))
        chunks: list[dict[str, Any]] = []
        body = [(r["attribute-name"].chunk, self.attributes), (r["texture-name"].chunk, textures),
                (r["node-name"].chunk, nodes), (r["vertex-position"].chunk, vertices),
                (r["edge-points"].chunk, edges), (r["polygon-points"].chunk, faces),
                (r["camera-node"].chunk, cameras)]  # fmt: skip
        if self.pref:
            text = "".join(f"{k}={v}\n" for k, v in self.pref.items())
            chunks.append({"id": self.schema.pref.chunk, self.schema.pref.field: text})
        for chunk, records in body:
            if records or chunk in (r["vertex-position"].chunk, r["polygon-points"].chunk):
                chunks.append({"id": chunk, "records": records})
        return {"format": "OB3D-JSON/1", "chunks": chunks}


def role_field(schema: Schema, role: Role) -> Field:
    """The schema field a role names: a tag's, or the record's own."""
    fields = schema.tag(role.tag).fields if role.tag is not None else schema.chunk(role.chunk).record
    return next(f for f in fields if f.name == role.field)


def scene_to_json(schema: Schema, scene: Scene, precision: str = "double") -> str:
    """The scene as an OB3D-JSON document (coordinates as IEEEDOUBLE, or ``single``);
    what it had to change is added to the scene's dropped counts."""
    writer = Writer(schema, precision)
    text = json.dumps(writer.document(scene))
    scene.dropped.update(writer.dropped)
    return text


# ---------------------------------------------------------------- reading


def _number(v: Any) -> float | None:
    """A decoded float's value (None for a CHARSTRING that is not a number, R8)."""
    x = getattr(v, "value", v)
    return None if x is None else float(x)


def _vec(v: Any) -> Vec | None:
    if v is None:
        return None
    numbers = [_number(x) for x in v]
    x, y, z = numbers[:3] if len(numbers) >= 3 else (None, None, None)
    if x is None or y is None or z is None:
        return None
    return (x, y, z)  # as they are: a -0.0 keeps its sign


def mapped_chunks(schema: Schema) -> set[str]:
    """The chunks a scene is read from and written to (the roles'), and PREF."""
    return {role.chunk for role in schema.roles} | {schema.pref.chunk}


class Reader:
    def __init__(self, schema: Schema, doc: ob3d.Document, count_unmapped: bool = True) -> None:
        self.schema = schema
        self.count_unmapped = count_unmapped  # False: the caller keeps the other chunks itself
        self.roles = {r.name: r for r in schema.roles}
        self.scene = Scene()
        settings = ob3d.settings_of(doc)
        self.settings = settings.values
        # what each float kind's whole-number variants are divided by (TIMEBASE, ATTBASE: R6)
        self.divisors = divisors(schema, self.settings)
        self.records: dict[str, list[Any]] = defaultdict(list)  # a chunk ID's records, in file order (R4a)
        for chunk in doc.chunks:
            chunk_id = getattr(chunk, "ID", getattr(chunk, "id", "?"))
            if hasattr(chunk, "records"):
                self.records[chunk_id].extend(chunk.records)
            elif chunk_id != schema.pref.chunk and count_unmapped:  # PREF only says how the floats were written
                self.scene.dropped[f"{chunk_id} chunks"] += 1
        self.used: set[tuple[str, str]] = set()  # (chunk, tag) the scene took

    def tags(self, record: Any, chunk: str) -> list[tuple[str, dict[str, Any]]]:
        """A record's tags in order, each as its name and its schema fields' values."""
        tags = next(v for f, v in pairs(record, self.schema.chunk(chunk).record) if isinstance(f.type, TagsType))
        out = []
        for tag in tags:
            name = getattr(tag, "NAME", None)
            if name is not None:
                out.append((name, {f.name: self.real(f, v) for f, v in pairs(tag, self.schema.tag(name).fields)}))
        return out

    def real(self, f: Field, v: Any) -> Any:
        """A value as the number it means: a whole-number float variant divided by its
        kind's divisor (R6); None for one whose divisor is not a positive number."""
        return divided(f, v, self.divisors, lambda x, d: self._divide(f, x, d))

    def _divide(self, f: Field, v: Any, d: Divisor) -> float | None:
        if d.value is None:
            assert isinstance(f.type, FloatKind)
            self.scene.dropped[f"{f.type.name} values whose {d.var} is not a positive number"] += 1
            return None
        return float(v.divided(d.value))

    def own(self, record: Any, role: str) -> Any:
        """A record field's value, for a role that names no tag."""
        r = self.roles[role]
        return next(v for f, v in pairs(record, self.schema.chunk(r.chunk).record) if f.name == r.field)

    def first(self, tags: list[tuple[str, dict[str, Any]]], role: str) -> Any:
        r = self.roles[role]
        assert r.tag is not None, role
        self.used.add((r.chunk, r.tag))
        return next((fields[r.field] for name, fields in tags if name == r.tag), None)

    def in_unit(self, role: str) -> Callable[[float], float] | None:
        """How a value of the role, in the unit the file's PREF says, becomes one in the unit
        the role reads it in, by the unit variable's scales (R41: frames to seconds, degrees
        to radians); None where it cannot (no scale, or a FRAMERATE that is not a positive number)."""
        r = self.roles[role]
        unit = role_field(self.schema, r).unit
        var = next(v for v in self.schema.pref.variables if v.name == unit)
        have = self.settings.get(var.name, var.default)
        if have == r.unit:
            return lambda x: x
        scales = {u.unit: u for u in var.units}
        if have not in scales or r.unit not in scales or not scales[r.unit].is_base:
            return None
        scale = scales[have]
        offset, per = self.number(scale.offset, 0.0), self.number(scale.per, 1.0)
        factor = 1.0 if scale.factor is None else scale.factor
        if offset is None or per is None or not per > 0:
            return None
        return lambda x: (x - offset) * factor / per

    def number(self, ref: str | float | None, absent: float) -> float | None:
        """A number of a unit's scale: itself, or the PREF variable it names (its default where
        the file sets none); None for a value that is not a finite number (R8, R38)."""
        if ref is None:
            return absent
        if not isinstance(ref, str):
            return float(ref)
        var = next(v for v in self.schema.pref.variables if v.name == ref)
        try:
            x = float(str(self.settings.get(ref, var.default)))
        except ValueError:
            return None
        return x if math.isfinite(x) else None

    def placement(self, tags: list[tuple[str, dict[str, Any]]], start: Placement) -> Placement:
        origin, axes, size = start.origin, start.axes, start.size
        for role, name in (("node-origin", "origin"), ("node-axes", "axes"), ("node-size", "size")):
            v = self.first(tags, role)
            if v is None:
                continue
            if name == "axes":
                rows = [_vec(v[i : i + 3]) for i in (0, 3, 6)]
                if all(rows):
                    axes = (rows[0], rows[1], rows[2])  # type: ignore[assignment]
            elif (vec := _vec(v)) is not None:
                origin, size = (vec, size) if name == "origin" else (origin, vec)
        return Placement(origin, axes, size)

    def node(self, record: Any) -> Node:
        chunk = self.roles["node-name"].chunk
        tags = self.tags(record, chunk)
        keyframe = self.roles["node-keyframe"]
        self.used.add((keyframe.chunk, keyframe.tag or ""))
        cut = next((i for i, (name, _) in enumerate(tags) if name == keyframe.tag), len(tags))
        static = tags[:cut]
        name = self.first(static, "node-name")
        parent, clone, texture = (self.first(static, r) for r in ("node-parent", "node-clone", "node-texture"))
        self.first(tags, "node-kind")
        self.first(tags, "node-interpolation")
        node = Node(name, parent, self.placement(static, Placement()), texture, clone)
        if name is None and (parent is None or texture is None or node.placement != Placement()):
            node.name = "node"  # not a material part (R34): a node with no name
        if cut < len(tags):
            seconds = self.in_unit("node-keyframe")
            if seconds is None:
                self.scene.dropped[f"keyframes whose time cannot be read in {keyframe.unit}"] += 1
                return node
            before = node.placement
            starts = [i for i, (name, _) in enumerate(tags) if name == keyframe.tag] + [len(tags)]
            for a, b in itertools.pairwise(starts):
                time = _number(tags[a][1][keyframe.field])
                before = self.placement(tags[a + 1 : b], before)
                if time is not None:
                    node.keys.append(Key(seconds(time), before))
        return node

    def material(self, record: Any) -> Material:
        tags = self.tags(record, self.roles["attribute-name"].chunk)
        m = Material(self.first(tags, "attribute-name") or "material")
        for role, attr, colour in _MATERIAL_ROLES:
            v = self.first(tags, role)
            if v is None:
                continue
            if colour:
                setattr(m, attr, _vec(v))
            elif isinstance(v, list):
                setattr(m, attr, _number(v[0]) if v else None)
            else:
                setattr(m, attr, _number(v))
        self.first(tags, "attribute-phong-percent")
        return m

    def read(self) -> Scene:
        r, scene = self.roles, self.scene
        attributes = [self.material(rec) for rec in self.records.get(r["attribute-name"].chunk, [])]
        # a node's texture becomes the material its default attribute is (R34), with the texture's image
        texture_material: dict[int, int] = {}
        for t, record in enumerate(self.records.get(r["texture-name"].chunk, [])):
            tags = self.tags(record, r["texture-name"].chunk)
            attindex, image = self.first(tags, "texture-attribute"), self.first(tags, "texture-image")
            name = self.own(record, "texture-name")
            if attindex is None or not 0 <= attindex < len(attributes):
                continue
            base = attributes[attindex]
            m = Material(name or base.name, **{k: v for k, v in vars(base).items() if k not in ("name", "image")})
            m.image = image
            texture_material[t] = len(scene.materials)
            scene.materials.append(m)
        for record in self.records.get(r["node-name"].chunk, []):
            n = self.node(record)
            n.material = texture_material.get(n.material) if n.material is not None else None
            scene.nodes.append(n)
        count = len(scene.nodes)
        for n in scene.nodes:
            if n.parent is not None and not 0 <= n.parent < count:
                n.parent = None  # `ob3d validate` names it (R22)
            if n.clone is not None and not 0 <= n.clone < count:
                n.clone = None
        self.vertices()
        self.edges()
        self.polygons()
        self.cameras()
        for chunk_id, recs in self.records.items():
            if chunk_id not in mapped_chunks(self.schema) and self.count_unmapped:
                scene.dropped[f"{chunk_id} records"] += len(recs)
        self.unused()
        return scene

    def vertices(self) -> None:
        r, scene = self.roles, self.scene
        chunk = r["vertex-position"].chunk
        for record in self.records.get(chunk, []):
            tags = self.tags(record, chunk)
            value, node = self.first(tags, "vertex-position"), self.first(tags, "vertex-node")
            if node is not None and not 0 <= node < len(scene.nodes):
                node = None
            if value is None:
                scene.dropped["vertices without a position (written as 0 0 0)"] += 1
                scene.add_vertex((0.0, 0.0, 0.0), node)
                continue
            p = _vec(value)
            if p is None:  # a CHARSTRING that is not a number (R8)
                scene.dropped["positions that are not numbers (written as 0 0 0)"] += 1
                p = (0.0, 0.0, 0.0)
            scene.add_vertex(p, node)

    def edges(self) -> None:
        r, scene = self.roles, self.scene
        for record in self.records.get(r["edge-points"].chunk, []):
            a, b = self.own(record, "edge-points")
            if 0 <= a < len(scene.positions) and 0 <= b < len(scene.positions):
                scene.edges.append((a, b))
            else:  # `ob3d validate` names it (R22)
                scene.dropped["edges naming a vertex that is not there"] += 1

    def polygons(self) -> None:
        r, scene = self.roles, self.scene
        chunk = r["polygon-points"].chunk
        for record in self.records.get(chunk, []):
            tags = self.tags(record, chunk)
            face = self.first(tags, "polygon-points")
            if face is None:
                scene.dropped["primitives that are not polygons"] += 1
                continue
            node = self.first(tags, "polygon-node")
            scene.faces.append((list(face), node if node is not None and 0 <= node < len(scene.nodes) else None))
        kept = [(f, n) for f, n in scene.faces if len(f) >= 3 and all(0 <= p < len(scene.positions) for p in f)]
        if len(kept) < len(scene.faces):  # `ob3d validate` names them (R22)
            what = "polygons of fewer than 3 vertices or naming a vertex that is not there"
            scene.dropped[what] += len(scene.faces) - len(kept)
            scene.faces = kept

    def cameras(self) -> None:
        r, scene = self.roles, self.scene
        chunk = r["camera-node"].chunk
        for record in self.records.get(chunk, []):
            tags = self.tags(record, chunk)
            node, fov = self.first(tags, "camera-node"), self.first(tags, "camera-fov")
            width, height = self.first(tags, "camera-medium-width"), self.first(tags, "camera-medium-height")
            if node is None or not 0 <= node < len(scene.nodes) or fov is None or _number(fov) is None:
                scene.dropped["observers without a node or a field of view"] += 1
                continue
            radians = self.in_unit("camera-fov")
            if radians is None:
                scene.dropped[f"observers whose field of view cannot be read in {r['camera-fov'].unit}"] += 1
                continue
            aspect = None
            if width is not None and height is not None and _number(height):
                aspect = (_number(width) or 0.0) / (_number(height) or 1.0)
            scene.nodes[node].camera = Camera(radians(_number(fov) or 0.0), aspect)

    def unused(self) -> None:
        """Count the tags of the role chunks that no role took (a HIER_XYZAngles, a TXTR_Checker...)."""
        chunks = {role.chunk for role in self.schema.roles}
        for chunk in chunks:
            for record in self.records.get(chunk, []):
                for name, _ in self.tags(record, chunk):
                    if (chunk, name) not in self.used:
                        self.scene.dropped[f"{name} tags"] += 1


def doc_to_scene(schema: Schema, doc: ob3d.Document, count_unmapped: bool = True) -> Scene:
    """The scene of a decoded document; what it cannot hold is counted as dropped
    (the chunks no role names too, unless the caller keeps them: ``count_unmapped``)."""
    return Reader(schema, doc, count_unmapped).read()


def is_finite(p: Vec) -> bool:
    return all(math.isfinite(c) for c in p)
