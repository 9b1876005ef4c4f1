"""Compiling ``ob3d.ksy`` with kaitai-struct-compiler (its JavaScript build,
from npm, which ``scripts/setup.sh`` installs under ``build/node``) and loading
the Python parser it makes.

The parser's module is named ``kaitai_<id>`` (``kaitai_ob3d``) rather than
the compiler's ``<id>``, which for OB3D is the toolkit's own codec.
"""

from __future__ import annotations

import importlib.util
import json
import shutil
import subprocess
import tempfile
from pathlib import Path
from types import ModuleType
from typing import Any

import yaml

from ...paths import BUILD_DIR

NODE_MODULES = BUILD_DIR / "node" / "node_modules"
PARSER_DIR = BUILD_DIR / "kaitai"


class CompilerMissing(RuntimeError):
    pass


def available() -> str | None:
    """Why the compiler cannot run here, or None when it can."""
    if shutil.which("node") is None:
        return "node is not installed"
    if not (NODE_MODULES / "kaitai-struct-compiler").is_dir():
        return f"kaitai-struct-compiler is not installed under {NODE_MODULES} (bash scripts/setup.sh)"
    return None


def python_available() -> str | None:
    """Why the Python parser cannot run here (no compiler, or no kaitaistruct runtime), or None."""
    why = available()
    if why is None:
        try:
            import kaitaistruct  # noqa: F401
        except ImportError:
            why = "the kaitaistruct runtime is not installed (pip install '.[kaitai]')"
    return why


def compile_ksy(ksy: Path, language: str, out: Path) -> dict[str, Path]:
    """Compile ``ksy`` for ``language`` into ``out``; the files it wrote, by name."""
    why = available()
    if why:
        raise CompilerMissing(why)
    out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        done = subprocess.run(
            ["node", str(Path(__file__).with_name("compile.js")), str(NODE_MODULES), language, tmp],
            input=json.dumps(yaml.safe_load(ksy.read_text(encoding="utf-8"))),
            capture_output=True,
            text=True,
        )
        if done.returncode != 0:
            raise RuntimeError(f"kaitai-struct-compiler refused {ksy}: {done.stderr.strip()}")
        made = {}
        for f in sorted(Path(tmp).iterdir()):
            made[f.name] = out / f.name
            shutil.copyfile(f, made[f.name])
    return made


def python_parser(ksy: Path, out: Path = PARSER_DIR) -> Path:
    """The Python parser of ``ksy`` as ``out/kaitai_<stem>.py``, compiled again
    when the description is newer."""
    return _parser(ksy, "python", out / f"kaitai_{ksy.stem}.py")


def js_parser(ksy: Path, out: Path = PARSER_DIR) -> Path:
    """The JavaScript parser of ``ksy`` as ``out/kaitai_<stem>.js``."""
    return _parser(ksy, "javascript", out / f"kaitai_{ksy.stem}.js")


def _parser(ksy: Path, language: str, target: Path) -> Path:
    if target.exists() and target.stat().st_mtime >= ksy.stat().st_mtime:
        return target
    with tempfile.TemporaryDirectory() as tmp:
        made = compile_ksy(ksy, language, Path(tmp))
        if len(made) != 1:
            raise RuntimeError(f"expected one {language} module from {ksy}, got {sorted(made)}")
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(next(iter(made.values())), target)
    return target


def js_available() -> str | None:
    """Why the JavaScript parser cannot run here, or None when it can."""
    why = available()
    if why is None and not (NODE_MODULES / "kaitai-struct").is_dir():
        why = f"the kaitai-struct runtime is not installed under {NODE_MODULES} (bash scripts/setup.sh)"
    return why


def js_command(parser: Path, *args: str) -> list[str]:
    """``node run.cjs`` over the JavaScript parser: ``parse FILE...`` or ``bench FILE REPEAT``."""
    return ["node", str(Path(__file__).with_name("run.cjs")), str(NODE_MODULES), str(parser), *args]


def load(path: Path) -> ModuleType:
    """Import a compiled parser module from its file."""
    spec = importlib.util.spec_from_file_location(path.stem, path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def root_class(module: ModuleType) -> Any:
    """The parser's top-level class (the ksy's meta id in CamelCase): the one
    KaitaiStruct class at the module's top level, the others nesting in it."""
    from kaitaistruct import KaitaiStruct

    roots = [v for v in vars(module).values() if isinstance(v, type) and issubclass(v, KaitaiStruct)
             and v.__module__ == module.__name__]  # fmt: skip
    if len(roots) != 1:
        raise RuntimeError(f"expected one top-level class in {module.__file__}, got {roots}")
    return roots[0]
