"""FORM OB3D for Blender: File > Import and File > Export.

The extension's entry (Blender loads it as ``bl_ext.<repository>.io_scene_ob3d``).
It reads and writes through the generated Python codec and the toolkit's
scene mapping, which Blender installed from the wheels beside this file;
the schema they were made from is ``schema.json`` here.  A file the codec
refuses is reported as the codec words it, one line, never a traceback.
"""

import os
import tempfile
from pathlib import Path
from typing import Any

import bpy  # type: ignore[import-not-found]
from bpy.props import BoolProperty, EnumProperty, StringProperty  # type: ignore[import-not-found]
from bpy_extras.io_utils import ExportHelper, ImportHelper  # type: ignore[import-not-found]

_SCHEMA: Any = None


def schema() -> Any:
    """The schema the extension was built with, read once."""
    global _SCHEMA
    if _SCHEMA is None:
        from ob3dgen.schema import frozen

        _SCHEMA = frozen.load_schema((Path(__file__).parent / "schema.json").read_bytes())
    return _SCHEMA


def _report(op: Any, lines: list[str]) -> None:
    for line in lines:
        op.report({"WARNING"}, line)


class ImportOB3D(bpy.types.Operator, ImportHelper):
    """Load a FORM OB3D file"""

    bl_idname = "import_scene.ob3d"
    bl_label = "Import FORM OB3D"
    bl_options = {"REGISTER", "UNDO"}  # noqa: RUF012 (Blender reads a set here)

    filename_ext = ".ob3d"
    filter_glob: StringProperty(default="*.ob3d;*.iff", options={"HIDDEN"})  # type: ignore[valid-type]

    def execute(self, context: Any) -> set[str]:
        import ob3d

        from . import blend

        path = Path(self.filepath)
        try:
            data = path.read_bytes()
        except OSError as exc:
            self.report({"ERROR"}, f"io-error at {path}: cannot read: {exc.strerror or exc}")
            return {"CANCELLED"}
        try:
            doc = ob3d.decode(data)
        except ob3d.Ob3dError as exc:
            self.report({"ERROR"}, str(exc))
            return {"CANCELLED"}
        try:
            report = blend.import_document(context, schema(), doc, path.stem)
        except Exception as exc:  # a bug of ours: one line in Blender's report, not a traceback
            self.report({"ERROR"}, f"ob3d import failed on {path.name}: {type(exc).__name__}: {exc}")
            return {"CANCELLED"}
        _report(self, report.lines())
        self.report({"INFO"}, f"imported {path.name}")
        return {"FINISHED"}


class ExportOB3D(bpy.types.Operator, ExportHelper):
    """Save the scene, or the selected objects, as a FORM OB3D file"""

    bl_idname = "export_scene.ob3d"
    bl_label = "Export FORM OB3D"
    bl_options = {"REGISTER"}  # noqa: RUF012 (Blender reads a set here)

    filename_ext = ".ob3d"
    filter_glob: StringProperty(default="*.ob3d;*.iff", options={"HIDDEN"})  # type: ignore[valid-type]
    use_selection: BoolProperty(  # type: ignore[valid-type]
        name="Selected Objects", description="Write the selected objects only", default=False
    )
    precision: EnumProperty(  # type: ignore[valid-type]
        name="Coordinates",
        description="The float variant positions and placements are written in",
        items=(
            ("file", "As imported", "The imported file's own: IEEE single where it was, else IEEE double"),
            ("double", "IEEE double", "64-bit IEEE floats"),
            ("single", "IEEE single", "32-bit IEEE floats"),
        ),
        default="file",
    )

    def execute(self, context: Any) -> set[str]:
        import ob3d

        from . import blend

        objects = context.selected_objects if self.use_selection else context.scene.objects
        # the chunks an import kept go with its collection: the scene's, or those of the selection
        collections = () if self.use_selection else context.scene.collection.children_recursive
        try:
            data, report = blend.export_scene(context, schema(), list(objects), self.precision, collections)
        except ob3d.Ob3dError as exc:  # what OB3D cannot hold, such as a name of 70,000 bytes
            self.report({"ERROR"}, str(exc))
            return {"CANCELLED"}
        except Exception as exc:  # a bug of ours: one line in Blender's report, not a traceback
            self.report({"ERROR"}, f"ob3d export failed: {type(exc).__name__}: {exc}")
            return {"CANCELLED"}
        path = Path(self.filepath)
        try:  # whole or not at all: a temporary file beside it, renamed into place
            fd, temp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
            try:
                with os.fdopen(fd, "wb") as f:
                    f.write(data)
                os.replace(temp, path)
            except BaseException:
                os.unlink(temp)
                raise
        except OSError as exc:
            self.report({"ERROR"}, f"io-error at {path}: cannot write: {exc.strerror or exc}")
            return {"CANCELLED"}
        _report(self, report.lines())
        self.report({"INFO"}, f"exported {path.name}")
        return {"FINISHED"}


def _menu_import(self: Any, context: Any) -> None:
    self.layout.operator(ImportOB3D.bl_idname, text="FORM OB3D (.ob3d)")


def _menu_export(self: Any, context: Any) -> None:
    self.layout.operator(ExportOB3D.bl_idname, text="FORM OB3D (.ob3d)")


def register() -> None:
    bpy.utils.register_class(ImportOB3D)
    bpy.utils.register_class(ExportOB3D)
    bpy.types.TOPBAR_MT_file_import.append(_menu_import)
    bpy.types.TOPBAR_MT_file_export.append(_menu_export)


def unregister() -> None:
    bpy.types.TOPBAR_MT_file_export.remove(_menu_export)
    bpy.types.TOPBAR_MT_file_import.remove(_menu_import)
    bpy.utils.unregister_class(ExportOB3D)
    bpy.utils.unregister_class(ImportOB3D)
