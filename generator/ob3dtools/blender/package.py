"""The Blender extension's zip, laid out as Blender's ``extension build`` lays
it out: the manifest and the add-on's modules at the top, the wheels it needs
under wheels/ (Blender installs them into its own site-packages when it
installs the extension), and the schema the codec was generated from,
frozen as JSON (``ob3dgen.schema.frozen``), since Blender has no PyYAML.

Two wheels, pure Python, built here without a build backend so that the
accelerator's C never comes along: ``ob3d``, the generated codec exactly as
generated/python holds it, and ``ob3d_scene``, the toolkit's scene mapping
with the part of the compiler's schema model it reads.  The zip is
reproducible: fixed times, sorted names.
"""

from __future__ import annotations

import base64
import hashlib
import io
import json
import zipfile
from pathlib import Path

from ob3dgen import __version__ as TOOLKIT_VERSION
from ob3dgen.schema import frozen
from ob3dgen.schema.model import Schema

EXTENSION_ID = "io_scene_ob3d"
EXTENSION_DIR = Path(__file__).resolve().parent / "extension"
EXTENSION_MODULES = ("__init__.py", "blend.py")
SCHEMA_FILE = "schema.json"  # beside the add-on's modules in the zip
_GENERATOR_DIR = Path(__file__).resolve().parents[2]  # generator/ (or site-packages, installed)
# the modules the scene mapping imports, and the packages they stand in (each import is checked
# by tests/tools/test_blender.py, which loads them in a Python that has nothing else)
SCENE_MODULES = (
    "ob3dgen/__init__.py", "ob3dgen/schema/__init__.py", "ob3dgen/schema/model.py", "ob3dgen/schema/expr.py",
    "ob3dgen/schema/frozen.py", "ob3dtools/__init__.py", "ob3dtools/values.py", "ob3dtools/scene/__init__.py",
    "ob3dtools/scene/scene.py", "ob3dtools/scene/sceneio.py",
)  # fmt: skip
_WHEN = (1980, 1, 1, 0, 0, 0)  # zip's first date: the same bytes from every build


class PackageError(Exception):
    """The extension cannot be built from what is at hand."""


def _zip(files: dict[str, bytes]) -> bytes:
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as z:
        for name in sorted(files):
            info = zipfile.ZipInfo(name, _WHEN)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            z.writestr(info, files[name])
    return out.getvalue()


def wheel(name: str, version: str, summary: str, files: dict[str, bytes]) -> tuple[str, bytes]:
    """A pure-Python wheel (PEP 427) of ``files``: its file name and bytes.  The version has
    the files' digest as its local part: Blender installs a wheel it has by that name once,
    so a wheel whose files changed must be named anew."""
    content = hashlib.sha256()
    for path, data in sorted(files.items()):
        content.update(f"{path}\0{len(data)}\0".encode() + data)
    version = f"{version}+g{content.hexdigest()[:12]}"
    info = f"{name}-{version}.dist-info"
    files = dict(files)
    metadata = f"Metadata-Version: 2.1\nName: {name}\nVersion: {version}\nSummary: {summary}\n"
    files[f"{info}/METADATA"] = metadata.encode()
    files[f"{info}/WHEEL"] = b"Wheel-Version: 1.0\nGenerator: ob3d blender\nRoot-Is-Purelib: true\nTag: py3-none-any\n"
    lines = []
    for path, data in sorted(files.items()):
        digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
        lines.append(f"{path},sha256={digest},{len(data)}")
    files[f"{info}/RECORD"] = ("\n".join([*lines, f"{info}/RECORD,,"]) + "\n").encode()
    return f"{name}-{version}-py3-none-any.whl", _zip(files)


def _toml(s: str) -> str:
    return json.dumps(s)  # a JSON string of printable ASCII is a TOML basic string


def manifest(schema: Schema, version: str, wheels: list[str]) -> str:
    """blender_manifest.toml (Blender's extension manifest, schema 1.0.0)."""
    name = schema.info.name
    lines = [
        'schema_version = "1.0.0"',
        f"id = {_toml(EXTENSION_ID)}",
        f"version = {_toml(version)}",
        f"name = {_toml(f'FORM {name}')}",
        f"tagline = {_toml(f'Import and export Amiga IFF FORM {name} 3-D objects')}",
        'maintainer = "the ob3d toolkit authors"',
        'type = "add-on"',
        'blender_version_min = "4.2.0"',
        'license = ["SPDX:MIT"]',
        'tags = ["Import-Export"]',
        f"wheels = [{', '.join(_toml('./wheels/' + w) for w in wheels)}]",
        "",
        "[permissions]",
        f"files = {_toml(f'Import and export {name} files')}",
    ]
    return "\n".join(lines) + "\n"


def codec_files(codec_dir: Path) -> dict[str, bytes]:
    """The generated Python codec's package as the wheel holds it: every module, the
    accelerator aside (a C extension of this machine's Python, not Blender's)."""
    files = {}
    for path in sorted(codec_dir.iterdir()):
        if path.is_file() and (path.suffix == ".py" or path.name == "py.typed") and not path.name.startswith("_accel"):
            files[f"ob3d/{path.name}"] = path.read_bytes()
    if "ob3d/__init__.py" not in files:
        raise PackageError(f"{codec_dir} holds no generated Python codec")
    return files


def build(schema: Schema, codec_dir: Path, codec_version: str, digest: str) -> tuple[str, bytes]:
    """The extension's zip for ``schema``, carrying the codec in ``codec_dir``
    (whose schema digest is ``digest``): its file name and bytes."""
    if digest != schema.digest:
        raise PackageError(
            f"the codec in {codec_dir} was generated from another schema (digest {digest}, not {schema.digest}): "
            "run ob3d generate"
        )
    codec_name, codec_wheel = wheel(
        "ob3d", codec_version, f"Reader and writer of FORM {schema.info.name}", codec_files(codec_dir)
    )
    scene = {m: (_GENERATOR_DIR / m).read_bytes() for m in SCENE_MODULES}
    scene_name, scene_wheel = wheel("ob3d_scene", TOOLKIT_VERSION, "The ob3d toolkit's scene mapping", scene)
    files = {
        "blender_manifest.toml": manifest(schema, codec_version, [codec_name, scene_name]).encode(),
        SCHEMA_FILE: frozen.dumps(schema).encode(),
        f"wheels/{codec_name}": codec_wheel,
        f"wheels/{scene_name}": scene_wheel,
    }
    for module in EXTENSION_MODULES:
        files[module] = (EXTENSION_DIR / module).read_bytes()
    return f"{EXTENSION_ID}-{codec_version}.zip", _zip(files)
