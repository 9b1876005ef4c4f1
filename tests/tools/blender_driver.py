"""Run inside Blender (bpy's Python): install the extension's zip through Blender's own
extension operator, then carry out jobs, one JSON object per line of a job file:

    {"import": PATH}                                 an empty scene, then File > Import
    {"import": PATH, "export": OUT, "precision": P}  ... then File > Export of everything
    {"gltf": PATH, "export": OUT, "precision": P}    Blender's own glTF importer, then ours
    {"render": PATH, "png": OUT}                     import, frame it, render with Workbench
    "select": [NAME, ...]                            export those objects only
    "light": true                                    add a point light before the export
    "nudge": NAME                                    move it up by 1 and give its material a new colour

and print one JSON line per job: {"job": i, "ok": bool, "reports": [...], "error": line}.
Usage: python blender_driver.py ZIP JOBS (with BLENDER_USER_RESOURCES set to a scratch folder).
"""

import json
import sys

import bpy  # type: ignore[import-not-found]


def _empty() -> None:
    bpy.ops.wm.read_homefile(use_empty=True)


def _run(op, **kwargs):  # the operator's result and its report lines
    reports: list[str] = []
    try:
        result = op(**kwargs)
    except RuntimeError as exc:  # an operator that reports an error raises it, its lines in the text
        return False, [line for line in str(exc).splitlines() if line.strip()]
    return "FINISHED" in result, reports


def main() -> int:
    zip_path, jobs_path = sys.argv[-2], sys.argv[-1]
    result = bpy.ops.extensions.package_install_files(filepath=zip_path, repo="user_default", enable_on_install=True)
    registered = hasattr(bpy.ops.import_scene, "ob3d") and hasattr(bpy.ops.export_scene, "ob3d")
    print(json.dumps({"installed": "FINISHED" in result, "registered": registered}), flush=True)
    if not registered:
        return 1
    for i, line in enumerate(open(jobs_path, encoding="utf-8")):
        job = json.loads(line)
        _empty()
        out: dict = {"job": i, "ok": True, "reports": []}
        if "import" in job or "render" in job:
            ok, lines = _run(bpy.ops.import_scene.ob3d, filepath=job.get("import") or job["render"])
        else:
            ok, lines = _run(bpy.ops.import_scene.gltf, filepath=job["gltf"])
        out["ok"], out["reports"] = ok, lines
        out["objects"] = len(bpy.data.objects)
        if ok and job.get("light"):  # a kind of object OB3D has no place for
            light = bpy.data.objects.new("lamp", bpy.data.lights.new("lamp", "POINT"))
            bpy.context.scene.collection.objects.link(light)
        if ok and "nudge" in job:  # an edit in Blender: a move up (+Z) and a new base colour
            obj = bpy.data.objects[job["nudge"]]
            obj.location.z += 1.0
            bsdf = next(n for n in obj.material_slots[0].material.node_tree.nodes if n.type == "BSDF_PRINCIPLED")
            bsdf.inputs["Base Color"].default_value = (0.25, 0.5, 0.75, 1.0)
        for obj in bpy.context.scene.objects:
            obj.select_set(obj.name in job.get("select", ()))
        if ok and "export" in job:
            options = {"use_selection": "select" in job}
            if "precision" in job:  # else the panel's default
                options["precision"] = job["precision"]
            ok, lines = _run(bpy.ops.export_scene.ob3d, filepath=job["export"], **options)
            out["ok"], out["export_reports"] = ok, lines
        if ok and "png" in job:
            out["ok"] = _render(job["png"])
        print(json.dumps(out), flush=True)
    return 0


def _render(png: str) -> bool:
    scene = bpy.context.scene
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.render.resolution_x, scene.render.resolution_y = 480, 360
    scene.render.image_settings.color_mode = "RGB"
    scene.render.dither_intensity = 0.0  # no noise: a smaller PNG
    scene.render.image_settings.compression = 100
    scene.world = bpy.data.worlds.new("backdrop")
    scene.world.color = (0.72, 0.74, 0.78)
    scene.render.filepath = png
    cam_data = bpy.data.cameras.new("view")
    cam = bpy.data.objects.new("view", cam_data)
    scene.collection.objects.link(cam)
    scene.camera = cam
    cam.rotation_euler = (1.1, 0.0, 0.8)
    bpy.context.view_layer.update()
    _frame(cam)
    scene.display.shading.light = "STUDIO"
    scene.display.shading.color_type = "MATERIAL"
    bpy.ops.render.render(write_still=True)
    return True


def _frame(cam) -> None:
    """Put the camera where it sees every mesh (camera_to_view_selected needs a window)."""
    from mathutils import Vector  # type: ignore[import-not-found]

    points = [o.matrix_world @ Vector(c) for o in bpy.context.scene.objects if o.type == "MESH" for c in o.bound_box]
    if not points:
        return
    lo = Vector([min(p[i] for p in points) for i in range(3)])
    hi = Vector([max(p[i] for p in points) for i in range(3)])
    centre, radius = (lo + hi) / 2, max((hi - lo).length / 2, 1e-6)
    direction = cam.matrix_world.to_quaternion() @ Vector((0, 0, 1))
    cam.location = centre + direction * radius * 2.8
    cam.data.clip_end = radius * 10


if __name__ == "__main__":
    sys.exit(main())
