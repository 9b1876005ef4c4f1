"""Scenes between the toolkit's scene model (ob3dtools.scene) and Blender's data.

The OB3D side is the converters' (sceneio.py reads and writes it through the
schema's roles, so nothing here names a chunk or a tag).  What this module
chooses, where OB3D and Blender differ:

- Axes (R40): OB3D's world is +Y up, Blender's +Z up.  Every position and
  placement is turned as Blender's glTF importer turns glTF's, (x, y, z) to
  (x, -z, y): a signed permutation, so no value is rounded by it.
- A node is an object, parented as HIER says, placed by its own placement
  (R33) as location, rotation and scale; a node whose axes are not a
  rotation cannot be shown so (Blender keeps no shear) and is reported.
- A node's own polygons and those of its material parts (R34) are one mesh,
  a material slot per part; a clone (R35) is an object sharing its source's
  mesh (a linked duplicate).
- Keyframes (R36) are F-curves on location, rotation and scale at frame
  time x fps; cameras are Blender cameras, which look along -Z with +Y up
  as R36 reads OBSV.
- What an edit in Blender would otherwise round (a placement's axes through a
  quaternion, a time through a frame, a colour through float32) is kept as
  the file had it in custom properties (``ob3d_*``) and written back while
  the Blender value still is what import made of it; the chunks no role
  names are kept, as OB3D-JSON, on the collection the import made.
"""

import json
import math
import struct
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

import bpy  # type: ignore[import-not-found]
import ob3d
from bpy_extras import anim_utils  # type: ignore[import-not-found]
from mathutils import Euler, Matrix, Quaternion  # type: ignore[import-not-found]
from ob3dgen.schema.model import FloatKind, Schema

from ob3dtools.scene import sceneio
from ob3dtools.scene.scene import IDENTITY, Camera, Key, Material, Node, Placement, Scene, Vec, apply, inverse, multiply

INF = float("inf")
SAME = -2  # a vertex of an ob3d_space attribute's absence: in its mesh's node's space
TRANSFORMS = ("location", "rotation_quaternion", "rotation_euler", "scale")


# ---------------------------------------------------------------- axes (R40)


def to_b(p: Sequence[float]) -> Vec:
    return (p[0], -p[2], p[1])


def from_b(p: Sequence[float]) -> Vec:
    return (p[0], p[2], -p[1])


def _neg(v: Vec) -> Vec:
    return (-v[0], -v[1], -v[2])


def placement_to_b(p: Placement) -> Placement:
    """C p C^-1: the Blender space's placement of an OB3D one."""
    a, s = p.axes, p.size
    return Placement(to_b(p.origin), (to_b(a[0]), _neg(to_b(a[2])), to_b(a[1])), (s[0], s[2], s[1]))


def placement_from_b(p: Placement) -> Placement:
    a, s = p.axes, p.size
    return Placement(from_b(p.origin), (from_b(a[0]), from_b(a[2]), _neg(from_b(a[1]))), (s[0], s[2], s[1]))


def _columns(m: Any) -> list[float]:
    """A mathutils matrix as scene.py's column-major list."""
    return [float(m[r][c]) for c in range(4) for r in range(4)]


def _matrix(cols: Sequence[float]) -> Any:
    return Matrix([[cols[c * 4 + r] for c in range(4)] for r in range(4)])


def _placement(p: Placement) -> list[float]:
    return [*p.origin, *(x for row in p.axes for x in row), *p.size]


def _unplacement(v: Sequence[float]) -> Placement:
    f = [float(x) for x in v]
    return Placement((f[0], f[1], f[2]), ((f[3], f[4], f[5]), (f[6], f[7], f[8]), (f[9], f[10], f[11])),
                     (f[12], f[13], f[14]))  # fmt: skip


@dataclass
class Report:
    """What could not be carried, counted as scene.py counts it."""

    dropped: dict[str, int] = field(default_factory=dict)

    def add(self, what: str, n: int = 1) -> None:
        if n:
            self.dropped[what] = self.dropped.get(what, 0) + n

    def lines(self) -> list[str]:
        return [f"dropped {n} {what}" for what, n in sorted(self.dropped.items())]


def _place(obj: Any, p: Placement, report: Report) -> None:
    """Put an object where an OB3D placement (in its parent's space) says."""
    pb = placement_to_b(p)
    trs = pb.trs()
    if trs is None:
        report.add("placements whose axes are not a rotation (shown without shear; written back as read)")
        obj.matrix_basis = _matrix(pb.matrix())
        return
    t, q, s = trs
    obj.rotation_mode = "QUATERNION"
    obj.location, obj.rotation_quaternion, obj.scale = t, (q[3], q[0], q[1], q[2]), s


def _basis(obj: Any) -> list[float]:
    return [float(x) for row in obj.matrix_basis for x in row]


# ---------------------------------------------------------------- materials

_COLOURS = (("diffuse", "Base Color"), ("emission", "Emission Color"), ("specular", "Specular Tint"))
_VALUES = (("opacity", "Alpha"), ("metallic", "Metallic"), ("roughness", "Roughness"), ("refraction", "IOR"))


def _principled(mat: Any) -> Any:
    tree = mat.node_tree
    return None if tree is None else next((n for n in tree.nodes if n.type == "BSDF_PRINCIPLED"), None)


def _shown(mat: Any) -> dict[str, Any]:
    """The values of a Blender material that stand for a Material's attributes."""
    out: dict[str, Any] = {}
    bsdf = _principled(mat)
    if bsdf is None:
        out["diffuse"] = [float(x) for x in mat.diffuse_color[:3]]
        return out
    for attr, name in _COLOURS:
        out[attr] = [float(x) for x in bsdf.inputs[name].default_value[:3]]
    for attr, name in _VALUES:
        out[attr] = float(bsdf.inputs[name].default_value)
    out["emission_strength"] = float(bsdf.inputs["Emission Strength"].default_value)
    return out


def make_material(m: Material, index: int) -> Any:
    mat = bpy.data.materials.new(m.name)
    if mat.node_tree is None:  # Blender before 5.0
        mat.use_nodes = True
    bsdf = _principled(mat)
    if m.diffuse is not None:
        mat.diffuse_color = (*m.diffuse, 1.0 if m.opacity is None else m.opacity)
    if bsdf is not None:
        for attr, name in _COLOURS:
            v = getattr(m, attr)
            if v is not None:
                bsdf.inputs[name].default_value = (*v, 1.0)
        if m.emission is not None and any(m.emission):
            bsdf.inputs["Emission Strength"].default_value = 1.0
        for attr, name in _VALUES:
            v = getattr(m, attr)
            if v is not None:
                bsdf.inputs[name].default_value = v
        if m.image is not None:
            image = bpy.data.images.new(m.image, 1, 1)  # a stand-in that names the file: nothing is read
            image.source, image.filepath = "FILE", m.image
            node = mat.node_tree.nodes.new("ShaderNodeTexImage")
            node.image = image
            mat.node_tree.links.new(node.outputs["Color"], bsdf.inputs["Base Color"])
    mat["ob3d_index"] = index
    mat["ob3d_name"] = m.name
    mat["ob3d_named"] = mat.name
    mat["ob3d_material"] = json.dumps(vars(m))
    mat["ob3d_shown"] = json.dumps(_shown(mat))
    return mat


def _close(a: Any, b: Any) -> bool:
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_close(x, y) for x, y in zip(a, b, strict=True))
    return isinstance(a, float) and isinstance(b, float) and (a == b or abs(a - b) <= 1e-6 * max(1.0, abs(b)))


def read_material(mat: Any) -> Material:
    """A Blender material as a Material: what import kept where Blender still shows it."""
    shown = _shown(mat)
    kept: dict[str, Any] = json.loads(mat["ob3d_material"]) if "ob3d_material" in mat else {}
    was: dict[str, Any] = json.loads(mat["ob3d_shown"]) if "ob3d_shown" in mat else {}
    name = mat.get("ob3d_name", mat.name) if mat.get("ob3d_named") == mat.name else mat.name
    given: dict[str, Any] = {k: (tuple(v) if isinstance(v, list) else v) for k, v in kept.items() if k != "name"}
    m = Material(name, **given)
    for attr, value in shown.items():
        same = attr in was and _close(was[attr], value)
        if attr == "emission":  # the colour times its strength: either may have been changed
            same = same and _close(was.get("emission_strength"), shown.get("emission_strength"))
        if attr == "emission_strength" or same:
            continue  # as import made it: the file's value (or its absence) stands
        if attr == "emission":
            strength = shown.get("emission_strength", 1.0)
            value = [x * strength for x in value]
            if not any(value):
                m.emission = None
                continue
        setattr(m, attr, tuple(value) if isinstance(value, list) else value)
    bsdf = _principled(mat)
    if bsdf is not None and bsdf.inputs["Base Color"].is_linked and not kept:
        source = bsdf.inputs["Base Color"].links[0].from_node
        image = getattr(source, "image", None)
        if image is not None:
            m.image = bpy.path.basename(image.filepath) or image.name
    return m


# ---------------------------------------------------------------- import


def _fcurves(obj: Any) -> list[Any]:
    ad = obj.animation_data
    if ad is None or ad.action is None:
        return []
    if hasattr(ad.action, "fcurves"):  # Blender before 5.0
        return list(ad.action.fcurves)
    bag = anim_utils.action_get_channelbag_for_slot(ad.action, ad.action_slot)
    return [] if bag is None else list(bag.fcurves)


def _key_frames(obj: Any, node: Node, fps: float, report: Report) -> None:
    kept: list[list[Any]] = []  # [frame, the F-curves' values there, the time, the placement]
    at: dict[float, int] = {}  # a frame's key in kept
    for key in node.keys:
        frame = key.time * fps
        if not math.isfinite(frame):
            report.add("keyframes whose time is not a finite number")
            continue
        if kept and frame < kept[-1][0]:
            report.add("keyframes earlier than the one before them (Blender keeps keys in time order)")
        if _f32(frame) in at:
            report.add("keyframes at the time of another (Blender keeps the last)")
            del kept[at[_f32(frame)]]
            at = {k[0]: i for i, k in enumerate(kept)}
        _place(obj, key.placement, report)
        for path in ("location", "rotation_quaternion", "scale"):
            obj.keyframe_insert(path, frame=frame)
        # what the F-curves now hold at the key, and what the file said: written back while they hold it
        at[_f32(frame)] = len(kept)
        kept.append([_f32(frame), [*obj.location, *obj.rotation_quaternion, *obj.scale], key.time,
                     _placement(key.placement)])  # fmt: skip
    for fc in _fcurves(obj):
        for point in fc.keyframe_points:
            point.interpolation = "LINEAR"  # OB3D_Interpolation: on to the next keyframe
    obj["ob3d_keys"] = json.dumps(kept)


def import_document(context: Any, schema: Schema, doc: Any, name: str) -> Report:
    """Make a collection of objects for a decoded document; what it could not carry."""
    scene = sceneio.doc_to_scene(schema, doc, count_unmapped=False)
    scene.cut_loops()  # Blender has no parent loops (R22 names them; the converters cut them too)
    report = Report(dict(scene.dropped))
    coll = bpy.data.collections.new(name)
    context.scene.collection.children.link(coll)
    mapped = sceneio.mapped_chunks(schema)
    kept = [c for c in json.loads(ob3d.to_json(doc))["chunks"] if c["id"] not in mapped]
    coll["ob3d_kept"] = json.dumps(kept)
    coll["ob3d_settings"] = json.dumps(_settings(doc))
    fps = context.scene.render.fps / context.scene.render.fps_base
    materials = [make_material(m, i) for i, m in enumerate(scene.materials)]
    nodes = scene.nodes
    owned: dict[int | None, list[int]] = {}  # owner node -> its faces (R34)
    for f, (_, node) in enumerate(scene.faces):
        owned.setdefault(scene.owner(node), []).append(f)
    objects: list[Any] = [None] * len(nodes)
    meshes: dict[int | None, Any] = {}
    worlds = scene.world_matrices()
    # each owner's edges (those of its first vertex's space), loose vertices and material parts,
    # gathered once: a scan of every node for each would be quadratic in a file of many nodes
    lines: dict[int | None, list[int]] = {}
    for k, (a, _) in enumerate(scene.edges):
        lines.setdefault(scene.owner(scene.node_of_vertex(a)), []).append(k)
    used = {v for points, _ in scene.faces for v in points}
    loose: dict[int | None, list[int]] = {}
    for v in range(len(scene.positions)):
        if v not in used:
            loose.setdefault(scene.owner(scene.node_of_vertex(v)), []).append(v)
    parts: dict[int | None, list[int]] = {}
    for j, n in enumerate(nodes):
        if n.is_part:
            parts.setdefault(scene.owner(j), []).append(j)
    for i, n in enumerate(nodes):
        if not n.is_part:
            meshes[i] = _mesh(scene, i, owned.get(i, []), lines.get(i, []), loose.get(i, []), parts.get(i, []),
                              worlds, materials, report)  # fmt: skip
    for i, n in enumerate(nodes):
        if n.is_part:
            continue
        mesh = data = meshes[i]
        source = meshes.get(scene.owner(n.clone)) if n.clone is not None else None
        if source is not None and mesh is None:
            data = source  # a clone: its source's mesh, linked (R35)
        elif source is not None:
            report.add("clones that have polygons of their own (shown as their own)")
        if n.camera is not None and data is None:
            data = _camera(n.camera, n.name or "camera")
        obj = bpy.data.objects.new(n.name or "node", data)
        coll.objects.link(obj)
        objects[i] = obj
        obj["ob3d_index"] = i
        # Blender's names are unique, of 63 bytes at most and end at a NUL: the file's is kept beside
        obj["ob3d_name"], obj["ob3d_named"] = n.name or "", obj.name
        obj["ob3d_own_material"] = n.material is not None
        if data is source and source is not None:
            obj["ob3d_is_clone"] = True
            if n.material is not None:  # the clone's own material over the source's (R35)
                for slot in obj.material_slots:
                    slot.link, slot.material = "OBJECT", materials[n.material]
        elif mesh is None and n.material is not None:
            obj["ob3d_material"] = materials[n.material]
    for i, n in enumerate(nodes):
        obj = objects[i]
        if obj is None or n.camera is None or obj.type == "CAMERA":
            continue
        cam = bpy.data.objects.new(f"{obj.name} camera", _camera(n.camera, obj.name))  # at a node with polygons
        coll.objects.link(cam)
        cam.parent, cam["ob3d_camera_of"] = obj, i
    if None in owned or None in lines or None in loose:
        mesh = _mesh(scene, None, owned.get(None, []), lines.get(None, []), loose.get(None, []), [], worlds,
                     materials, report)  # fmt: skip
        if mesh is not None:
            obj = bpy.data.objects.new(name, mesh)
            coll.objects.link(obj)
            obj["ob3d_world"] = True
    for i, n in enumerate(nodes):
        obj = objects[i]
        if obj is None:
            continue
        if n.parent is not None:  # a part's child: under the part's owner
            up = n.parent if objects[n.parent] is not None else scene.owner(n.parent)
            obj.parent = objects[up] if up is not None else None
        _place(obj, n.placement, report)
        obj["ob3d_placement"], obj["ob3d_basis"] = _placement(n.placement), _basis(obj)
        if n.keys:
            _key_frames(obj, n, fps, report)
    return report


def _settings(doc: Any) -> dict[str, str]:
    return {str(k): str(v) for k, v in ob3d.settings_of(doc).values.items()}


def _camera(c: Camera, name: str) -> Any:
    cam = bpy.data.cameras.new(name)
    cam.type, cam.sensor_fit = "PERSP", "VERTICAL"
    cam.angle_y = c.yfov
    cam["ob3d_yfov"], cam["ob3d_yfov_as"] = c.yfov, float(cam.angle_y)
    if c.aspect is not None:
        cam["ob3d_aspect"] = c.aspect
    return cam


def _mesh(scene: Scene, i: int | None, faces: list[int], edges: list[int], loose: list[int], parts: list[int],
          worlds: list[list[float]], materials: list[Any], report: Report) -> Any:  # fmt: skip
    """The mesh of node i's own polygons and its material ``parts``' (None: those of no node), its
    edges, and the vertices in its space that no polygon uses (``loose``), in the node's space; None
    for a node that has none.  Each vertex, edge and polygon keeps its index in the file."""
    used = {v for f in faces for v in scene.faces[f][0]}
    used |= {v for k in edges for v in scene.edges[k]}
    used |= set(loose)
    if not used:
        return None
    order = sorted(used)
    local = {v: k for k, v in enumerate(order)}
    back = inverse(worlds[i]) if i is not None else IDENTITY
    points = []
    for v in order:
        p, space = scene.positions[v], scene.node_of_vertex(v)
        if space != i:  # a vertex in another node's space: through the world into this one
            there = worlds[space] if space is not None and 0 <= space < len(worlds) else IDENTITY
            m = multiply(back or IDENTITY, there)
            p = p if m == IDENTITY else apply(m, p)  # (apply would turn -0.0 into 0.0)
        if not all(math.isfinite(c) for c in p):
            report.add("vertices whose position is not a finite number (Blender holds them at 0 0 0)")
        points.append(to_b(p))
    slot_of: dict[int | None, int] = {i: 0}
    slot_of.update((j, k + 1) for k, j in enumerate(parts))
    mesh = bpy.data.meshes.new(scene.nodes[i].name or "node" if i is not None else "mesh")
    lines = [(local[scene.edges[k][0]], local[scene.edges[k][1]]) for k in edges]
    mesh.from_pydata(points, lines, [[local[v] for v in scene.faces[f][0]] for f in faces])
    # the file's edges come first (a polygon's own edges after them): their index in the file, plus 1
    numbers = [k + 1 for k in edges] + [0] * (len(mesh.edges) - len(edges))
    mesh.attributes.new("ob3d_edge", "INT", "EDGE").data.foreach_set("value", numbers[: len(mesh.edges)])
    mesh.attributes.new("ob3d_vertex", "INT", "POINT").data.foreach_set("value", order)
    spaces = [-1 if scene.node_of_vertex(v) is None else scene.node_of_vertex(v) for v in order]
    mesh.attributes.new("ob3d_space", "INT", "POINT").data.foreach_set("value", spaces)
    mesh.attributes.new("ob3d_face", "INT", "FACE").data.foreach_set("value", faces)
    mesh.polygons.foreach_set("material_index", [slot_of.get(scene.faces[f][1], 0) for f in faces])
    for owner in [i, *parts]:
        mi = scene.material_of(owner)
        mesh.materials.append(materials[mi] if mi is not None else None)
    if i is not None:
        mesh["ob3d_parts"] = parts
    before, lines_before = len(mesh.polygons), len(mesh.edges)
    mesh.validate(clean_customdata=False)
    report.add("polygons Blender cannot hold (a vertex twice, or fewer than 3)", before - len(mesh.polygons))
    report.add("edges Blender cannot hold (from a vertex to itself, or twice)", lines_before - len(mesh.edges))
    mesh.update()
    return mesh


# ---------------------------------------------------------------- export


@dataclass
class _Entry:
    """A node of the file being written, before the nodes are numbered."""

    key: tuple[float, float, int]
    node: Node
    obj: Any = None
    parent_obj: Any = None  # resolved to an index once every node is numbered
    clone_obj: Any = None
    material: Any = None  # a Blender material
    part_of: "_Entry | None" = None
    slot: int = 0  # a material part's slot in its owner's mesh


def export_scene(context: Any, schema: Schema, objects: Iterable[Any], precision: str,
                 collections: Iterable[Any] = ()) -> tuple[bytes, Report]:  # fmt: skip
    """The OB3D file of ``objects``, with the chunks the import of ``collections``
    (and of the objects' own) kept; what it could not carry.  ``precision``: single,
    double, or "file": the imported file's own where it was one of those (else double)."""
    report = Report()
    collections = list(collections)
    if precision == "file":
        precision = _file_precision(schema, list(objects), collections)
    context.view_layer.update()
    depsgraph = context.evaluated_depsgraph_get()
    fps = context.scene.render.fps / context.scene.render.fps_base
    chosen = [o for o in objects if o.type in ("MESH", "EMPTY", "CAMERA")]
    for o in objects:
        if o.type not in ("MESH", "EMPTY", "CAMERA"):
            report.add(f"{o.type.lower()} objects (OB3D holds meshes, empties and cameras)")
    names = {o.name for o in chosen}
    folded = [o for o in chosen if "ob3d_camera_of" in o and o.parent is not None and o.parent.name in names]
    chosen = [o for o in chosen if o not in folded]
    world_geometry = [o for o in chosen if o.get("ob3d_world") and o.matrix_world == Matrix.Identity(4)]
    chosen = [o for o in chosen if o not in world_geometry]
    by_name = {o.name: o for o in chosen}
    entries: list[_Entry] = []
    of_obj: dict[str, _Entry] = {}
    for seq, o in enumerate(sorted(chosen, key=lambda o: (o.get("ob3d_index", INF), o.name))):
        name = o["ob3d_name"] if o.get("ob3d_named") == o.name and "ob3d_name" in o else o.name
        e = _Entry((float(o.get("ob3d_index", INF)), 0.0, seq), Node(name, None), o)
        parent = o.parent
        while parent is not None and parent.name not in by_name:
            parent = parent.parent
        e.parent_obj = parent
        e.node.placement = _export_placement(o, parent)
        entries.append(e)
        of_obj[o.name] = e
    # clones (R35): every other object that shares a mesh draws its source's
    sources: dict[str, Any] = {}
    for e in entries:
        if e.obj.type == "MESH":
            first = sources.setdefault(e.obj.data.name, e.obj)
            if first != e.obj and e.obj.get("ob3d_is_clone") is None and first.get("ob3d_is_clone"):
                sources[e.obj.data.name] = e.obj
    for e in list(entries):  # (material parts are added as it goes)
        o = e.obj
        if o.type == "MESH" and sources[o.data.name] != o:
            e.clone_obj = sources[o.data.name]
            linked = [s.material for s in o.material_slots if s.link == "OBJECT" and s.material is not None]
            e.material = linked[0] if linked else None
        elif o.type == "MESH":
            slots = [s.material for s in o.material_slots] or [None]
            e.material = slots[0]
            stored = list(o.data.get("ob3d_parts", []))
            for k, mat in enumerate(slots[1:], start=1):
                if mat is None:  # no material: the slot's polygons are the object's own
                    continue
                at = float(stored[k - 1]) if k - 1 < len(stored) else e.key[0]
                part = _Entry((at, float(k), e.key[2]), Node(None, None), None, material=mat, part_of=e)
                part.slot = k
                entries.append(part)
        elif o.type == "CAMERA":
            e.node.camera = _export_camera(context, o.data)
        elif "ob3d_material" in o:
            e.material = o["ob3d_material"]
        if o.type == "MESH" and not o.get("ob3d_own_material", True) and e.material is not None:
            up = e.parent_obj
            if up is not None and up.name in of_obj and of_obj[up.name].material == e.material:
                e.material = None  # it had none of its own: its parent's comes down (R34)
        e.node.keys = _export_keys(o, e.parent_obj, fps)
    for cam in folded:
        of_obj[cam.parent.name].node.camera = _export_camera(context, cam.data)
    entries.sort(key=lambda e: e.key)
    index = {id(e): i for i, e in enumerate(entries)}
    out = Scene()
    # the materials in the file's order where they came from one, the others after in first use
    used_materials: list[Any] = []
    for e in entries:
        if e.material is not None and e.material not in used_materials:
            used_materials.append(e.material)
    materials = sorted(used_materials, key=lambda m: m.get("ob3d_index", INF))
    for e in entries:
        if e.part_of is not None:
            e.node.parent = index[id(e.part_of)]
        elif e.parent_obj is not None:
            e.node.parent = index[id(of_obj[e.parent_obj.name])]
        if e.clone_obj is not None:
            e.node.clone = index[id(of_obj[e.clone_obj.name])]
        if e.material is not None:
            e.node.material = materials.index(e.material)
        out.nodes.append(e.node)
    # the geometry: each source mesh once, in its node's space, in the file's order where it came from one
    vertices: list[tuple[float, int, Vec, int | None, int]] = []
    faces: list[tuple[float, int, list[int], int | None]] = []
    lines: list[tuple[float, int, int, int]] = []
    parts_of: dict[int, list[_Entry]] = {}
    for p in entries:
        if p.part_of is not None:
            parts_of.setdefault(id(p.part_of), []).append(p)
    for e in entries:
        if e.obj is None or e.obj.type != "MESH" or e.clone_obj is not None:
            continue
        slot_nodes: list[int | None] = [index[id(e)]] * max(1, len(e.obj.material_slots))
        for p in parts_of.get(id(e), []):
            slot_nodes[p.slot] = index[id(p)]
        _export_mesh(e.obj, depsgraph, index[id(e)], slot_nodes, vertices, faces, lines)
    for o in world_geometry:
        _export_mesh(o, depsgraph, None, [None], vertices, faces, lines)
    vertices.sort(key=lambda v: (v[0], v[1]))
    where = _place_vertices(
        out,
        vertices,
        {int(e.obj["ob3d_index"]): index[id(e)] for e in entries if e.obj is not None and "ob3d_index" in e.obj},
    )
    faces.sort(key=lambda f: (f[0], f[1]))
    out.faces = [([where[seq] for seq in pts], node) for _, _, pts, node in faces]
    lines.sort(key=lambda e: (e[0], e[1]))
    out.edges = [(where[a], where[b]) for _, _, a, b in lines]
    out.materials = [read_material(m) for m in materials]
    text = sceneio.scene_to_json(schema, out, precision)
    for what, count in out.dropped.items():
        report.add(what, count)
    data = _with_kept(text, chosen + world_geometry, collections, report)
    return data, report


def _imported(objects: list[Any], collections: list[Any]) -> dict[str, Any]:
    """The collections imports made that these objects are in, and those given, by name."""
    colls = {c.name: c for o in objects for c in o.users_collection if "ob3d_kept" in c}
    colls.update((c.name, c) for c in collections if "ob3d_kept" in c)
    return colls


def _file_precision(schema: Schema, objects: list[Any], collections: list[Any]) -> str:
    """single or double: the coordinates' variant of the one file these objects came from."""
    coordinates = sceneio.role_field(schema, schema.role("vertex-position")).type
    assert isinstance(coordinates, FloatKind)
    found = set()
    for c in _imported(objects, collections).values():
        name = json.loads(c["ob3d_settings"]).get(coordinates.pref, coordinates.default.name)
        found.add({"ieee-single": "single"}.get(coordinates.variant(name).encoding, "double"))
    return found.pop() if len(found) == 1 else "double"


def _with_kept(text: str, objects: list[Any], collections: list[Any], report: Report) -> bytes:
    """The file, with the chunks import kept, where the PREF settings they were read under still hold."""
    doc = ob3d.from_json(text)
    colls = _imported(objects, collections)
    if not colls:
        return bytes(ob3d.encode(doc))
    kept_sets = [json.loads(c["ob3d_kept"]) for c in colls.values()]
    kept = [chunk for chunks in kept_sets for chunk in chunks]
    if not kept:
        return bytes(ob3d.encode(doc))
    if len(colls) > 1:
        report.add("chunks kept from several imported files (each needs its own export)", len(kept))
        return bytes(ob3d.encode(doc))
    settings = json.loads(next(iter(colls.values()))["ob3d_settings"])
    if _settings(doc) != settings:
        report.add("chunks kept from import (the file's PREF settings changed, so they would read otherwise)",
                   len(kept))  # fmt: skip
        return bytes(ob3d.encode(doc))
    whole = json.loads(text)
    whole["chunks"] += kept
    return bytes(ob3d.encode(ob3d.from_json(json.dumps(whole))))


def _local(o: Any, parent: Any) -> list[float]:
    """An object's matrix in its exported parent's space (the world's for none), column-major."""
    if o.parent == parent:
        return _columns(o.matrix_local if parent is not None else o.matrix_basis)
    m = o.matrix_world if parent is None else parent.matrix_world.inverted_safe() @ o.matrix_world
    return _columns(m)


def _export_placement(o: Any, parent: Any) -> Placement:
    kept = "ob3d_placement" in o and o.parent == parent and o.matrix_parent_inverse == Matrix.Identity(4)
    if kept and (_fcurves(o) or list(o["ob3d_basis"]) == _basis(o)):
        return _unplacement(o["ob3d_placement"])  # as the file had it (keyframed: its static placement)
    return placement_from_b(Placement.of_matrix(_local(o, parent)))


def _export_keys(o: Any, parent: Any, fps: float) -> list[Key]:
    curves = [fc for fc in _fcurves(o) if fc.data_path in TRANSFORMS]
    frames = sorted({float(p.co[0]) for fc in curves for p in fc.keyframe_points})
    if not frames:
        return []
    kept = {float(k[0]): k for k in json.loads(o["ob3d_keys"])} if "ob3d_keys" in o else {}
    keys = []
    for frame in frames:
        loc, scale = list(o.location), list(o.scale)
        quat = list(o.rotation_quaternion)
        euler = list(o.rotation_euler)
        for fc in curves:
            v = fc.evaluate(frame)
            {"location": loc, "scale": scale, "rotation_quaternion": quat, "rotation_euler": euler}[fc.data_path][
                fc.array_index
            ] = v
        k = kept.get(frame)
        if k is not None and o.rotation_mode == "QUATERNION" and [*loc, *quat, *scale] == k[1] and o.parent == parent:
            keys.append(Key(float(k[2]), _unplacement(k[3])))  # as the file had it
            continue
        if o.rotation_mode == "QUATERNION":
            rot = Quaternion(quat)
        elif o.rotation_mode in ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"):
            rot = Euler(euler, o.rotation_mode).to_quaternion()
        else:
            rot = o.rotation_quaternion
        m = o.matrix_parent_inverse @ Matrix.LocRotScale(loc, rot, scale)
        if o.parent != parent:  # its parent is not written: in the nearest written one's space
            m = o.parent.matrix_world @ m
            if parent is not None:
                m = parent.matrix_world.inverted_safe() @ m
        keys.append(Key(frame / fps, placement_from_b(Placement.of_matrix(_columns(m)))))
    return keys


def _f32(x: float) -> float:
    return float(struct.unpack("<f", struct.pack("<f", x))[0])


def _export_camera(context: Any, cam: Any) -> Camera:
    aspect = cam.get("ob3d_aspect")
    if "ob3d_yfov_as" in cam and float(cam["ob3d_yfov_as"]) == float(cam.angle_y):
        return Camera(float(cam["ob3d_yfov"]), aspect)
    render = context.scene.render
    width, height = render.resolution_x * render.pixel_aspect_x, render.resolution_y * render.pixel_aspect_y
    ratio = width / height if height else 1.0
    fit = cam.sensor_fit
    if fit == "VERTICAL" or (fit == "AUTO" and ratio < 1):
        yfov = float(cam.angle_y if fit == "VERTICAL" else cam.angle)
    else:
        yfov = 2 * math.atan(math.tan(float(cam.angle if fit == "AUTO" else cam.angle_x) / 2) / ratio)
    return Camera(yfov, aspect if aspect is not None else ratio)


def _ints(mesh: Any, name: str, domain: str) -> list[int]:
    """An integer attribute import gave the mesh (none where a modifier or an edit lost it)."""
    a = mesh.attributes.get(name)
    if a is None or a.domain != domain or a.data_type != "INT":
        return []
    out = [0] * len(a.data)
    a.data.foreach_get("value", out)
    return out


def _place_vertices(out: Scene, vertices: list[tuple[float, int, Vec, int | None, int]],
                    renumbered: dict[int, int]) -> dict[int, int]:  # fmt: skip
    """Add the meshes' vertices to the scene, each back in the space it stood in in the file
    (``renumbered``: a node's index there to its index now) and once where import made two
    of one (a vertex two nodes' polygons share); each vertex's index in the scene, by its sequence."""
    worlds = out.world_matrices()
    where: dict[int, int] = {}
    seen: dict[tuple[float, int | None, Vec], int] = {}
    for at, seq, p, node, space in vertices:
        target = node
        if space != SAME:
            target = None if space < 0 else renumbered.get(space, node)
        if target != node:
            here = worlds[node] if node is not None else IDENTITY
            back = inverse(worlds[target]) if target is not None else IDENTITY
            m = multiply(back, here) if back is not None else None
            if m is None:
                target = node
            elif m != IDENTITY:
                p = apply(m, p)
        key = (at, target, p)
        if at != INF and key in seen:
            where[seq] = seen[key]
            continue
        where[seq] = seen[key] = len(out.positions)
        out.add_vertex(p, target)
    return where


def _export_mesh(o: Any, depsgraph: Any, node: int | None, slot_nodes: list[int | None],
                 vertices: list[tuple[float, int, Vec, int | None, int]],
                 faces: list[tuple[float, int, list[int], int | None]],
                 lines: list[tuple[float, int, int, int]]) -> None:  # fmt: skip
    """An object's evaluated mesh into the file's vertex, polygon and edge lists, each with its
    sort key: its edges are those import made from EDGE records and those no polygon has."""
    evaluated = o.evaluated_get(depsgraph)
    mesh = evaluated.to_mesh()
    try:
        base, fbase = len(vertices), len(faces)
        vorig, space = _ints(mesh, "ob3d_vertex", "POINT"), _ints(mesh, "ob3d_space", "POINT")
        forig = _ints(mesh, "ob3d_face", "FACE")
        for k, v in enumerate(mesh.vertices):
            at = float(vorig[k]) if vorig else INF
            vertices.append((at, base + k, from_b(tuple(v.co)), node, space[k] if space else SAME))
        for k, poly in enumerate(mesh.polygons):
            at = float(forig[k]) if forig else INF
            slot = poly.material_index if poly.material_index < len(slot_nodes) else 0
            faces.append((at, fbase + k, [base + v for v in poly.vertices], slot_nodes[slot]))
        eorig, ebase = _ints(mesh, "ob3d_edge", "EDGE"), len(lines)
        for k, edge in enumerate(mesh.edges):
            number = eorig[k] if eorig else 0
            if number > 0 or edge.is_loose:
                a, b = edge.vertices
                lines.append((float(number - 1) if number > 0 else INF, ebase + k, base + a, base + b))
    finally:
        evaluated.to_mesh_clear()
