"""Building the Python target's optional accelerator, ``ob3d._accel``.

The package is pure Python and needs no build.  Its accelerator (accel.py)
is a CPython extension over the C target's codec, compiled here in place,
beside the modules (as ``setup.py build_ext --inplace`` would), so that an
editable install or a tree on ``sys.path`` imports it.  Without a C
compiler or Python's headers it is not built, and ``ob3d.decode`` stays
pure Python.

    python -m ob3dgen.targets.python.build PYTHON_DIR C_DIR [--strict]
"""

from __future__ import annotations

import importlib.util
import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from ..tools import run

# the C target's strict flags (Python's own headers are included as system headers)
STRICT = ["-std=c99", "-Wall", "-Wextra", "-Wconversion", "-Werror"]


def _interpreter(python: str | None) -> tuple[str, str]:
    """The header folder and extension suffix of ``python`` (this interpreter by default)."""
    if python is None:
        return sysconfig.get_paths()["include"], sysconfig.get_config_var("EXT_SUFFIX") or ".so"
    probe = "import sysconfig; print(sysconfig.get_paths()['include']); print(sysconfig.get_config_var('EXT_SUFFIX'))"
    include, suffix = subprocess.run([python, "-c", probe], capture_output=True, text=True, check=True).stdout.split()
    return include, suffix


def accel_path(package: Path, python: str | None = None) -> Path:
    """Where the built extension goes: ob3d/_accel<the interpreter's suffix>."""
    return package / "ob3d" / ("_accel" + _interpreter(python)[1])


def can_build(python: str | None = None) -> str | None:
    """Why the accelerator cannot be built here (for ``python``), or None when it can."""
    return _why_not(_interpreter(python)[0])


def _why_not(include: str) -> str | None:
    if not (Path(include) / "Python.h").is_file():
        return f"no Python.h under {include}"
    if _compiler() is None:
        return "no C compiler (cc, gcc or clang)"
    return None


def _compiler() -> str | None:
    return next((c for c in (os.environ.get("CC", ""), "cc", "gcc", "clang") if c and shutil.which(c)), None)


def build_accel(package: Path, c_tree: Path, strict: bool = True, python: str | None = None) -> Path:
    """Compile ``package``/ob3d/_accel.c with the codec of ``c_tree`` (the C
    target's folder of the same tree) into the extension for ``python`` (this
    interpreter by default); its path."""
    include, suffix = _interpreter(python)  # asked once: another interpreter is a process to start
    why = _why_not(include)
    if why is not None:
        raise RuntimeError(f"the accelerator cannot be built: {why}")
    out = package / "ob3d" / f"_accel{suffix}"
    partial = out.with_name(out.name + ".partial")
    sources = [package / "ob3d" / "_accel.c", *sorted((c_tree / "src").glob("*.c"))]
    cmd = [
        str(_compiler()),
        "-O2",
        "-shared",
        "-fPIC",
        # only PyInit__accel is exported (PyMODINIT_FUNC says so): the codec's OB3D_API is empty
        "-fvisibility=hidden",
        "-DOB3D_NO_EXPORT",
        *(STRICT if strict else ["-std=c99"]),
        # Python's headers are not ours to hold to -Wconversion
        "-isystem",
        include,
        "-I",
        str(c_tree / "include"),
        "-I",
        str(c_tree / "src"),
        *map(str, sources),
        "-lm",
        "-o",
        str(partial),
    ]
    run(cmd)
    partial.replace(out)  # never a half-written extension where Python imports it
    return out


def check_python(src: Path) -> None:
    """``ob3d build --test``: the package passes mypy --strict and ruff with the
    rules its pyproject.toml names, as the checked-in one does in CI; a schema
    without, say, point rules once left unused imports, and one more float
    kind once a line too long.  Left out where a tool is not installed (both
    are the dev extra's)."""
    # the package's own rules, named: without them ruff would take its defaults
    runs = (("mypy", "--strict", "--no-incremental", "ob3d"), ("ruff", "check", "--config", "pyproject.toml", "ob3d"))
    for tool, *args in runs:
        if importlib.util.find_spec(tool) is None:
            continue
        done = subprocess.run([sys.executable, "-m", tool, *args], cwd=src, capture_output=True, text=True, check=False)
        if done.returncode != 0:
            said = done.stdout[-3000:] + done.stderr[-1000:]
            raise RuntimeError(f"{tool} fails on the generated Python in {src}:\n{said}")


def build_python(src: Path, out: Path, strict: bool, tests: bool = False) -> None:
    """The Python target's builder (``ob3d build``): the accelerator, when the
    tree has the C codec beside it and this machine can compile it; with
    ``tests``, the package's static checks too."""
    del out  # built in place; the package's tests are the toolkit's
    c_tree = src.parent / "c"
    if (c_tree / "include" / "ob3d.h").is_file() and can_build() is None:
        build_accel(src, c_tree, strict)
    if tests:
        check_python(src)


def main(argv: list[str]) -> int:
    strict = "--strict" in argv
    args = [a for a in argv if a != "--strict"]
    if len(args) != 2:
        print(__doc__.strip().splitlines()[-1].strip(), file=sys.stderr)
        return 2
    why = can_build()
    if why is not None:
        print(f"ob3d._accel not built: {why}; ob3d.decode stays pure Python")
        return 0
    print(build_accel(Path(args[0]), Path(args[1]), strict))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
