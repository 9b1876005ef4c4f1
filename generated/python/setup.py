# Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
"""The optional accelerator in a wheel: ``OB3D_ACCEL=1 pip install .`` (or
``OB3D_ACCEL=1 python -m build``) compiles ob3d/_accel.c with the C codec
into the wheel, which is then for this platform and Python only.  Without
OB3D_ACCEL the package stays pure Python and its wheel is for every platform;
everything else about it is in pyproject.toml.

The C codec is the folder beside this package in the toolkit's generated/
tree (``../c``).  The sdist carries a copy of its sources as ``c-codec/``, so
that a wheel built from the sdist (``python -m build`` does that) can have
the accelerator too; the sources are never copied into this folder."""

import os
import shutil
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.sdist import sdist

HERE = Path(__file__).resolve().parent
IN_SDIST = HERE / "c-codec"
C_CODEC = IN_SDIST if IN_SDIST.is_dir() else HERE.parent / "c"


def accelerator() -> list[Extension]:
    if os.environ.get("OB3D_ACCEL") != "1":
        return []
    if not (C_CODEC / "include" / "ob3d.h").is_file():
        raise SystemExit(f"OB3D_ACCEL=1, but the C codec is not beside this package ({HERE.parent / 'c'})")
    sources = ["ob3d/_accel.c", *(os.path.relpath(p, HERE) for p in sorted((C_CODEC / "src").glob("*.c")))]
    include = [str(C_CODEC / "include"), str(C_CODEC / "src")]
    # only PyInit__accel is exported: the C codec's own symbols stay inside
    flags = ["-std=c99", "-fvisibility=hidden"]
    return [Extension("ob3d._accel", sources, include_dirs=include, extra_compile_args=flags,
                      define_macros=[("OB3D_NO_EXPORT", "1")])]


class SdistWithCodec(sdist):
    """The sdist with the accelerator's sources: ob3d/_accel.c and the C codec as c-codec/."""

    def make_release_tree(self, base_dir: str, files: list[str]) -> None:
        # the codec's files are outside this folder (../c): they go in below, not by their own path
        ours = [f for f in files if not os.path.normpath(f).startswith(os.pardir)]
        super().make_release_tree(base_dir, [*ours, *(["ob3d/_accel.c"] if "ob3d/_accel.c" not in ours else [])])
        if (C_CODEC / "include" / "ob3d.h").is_file():
            for part in ("include", "src"):
                shutil.copytree(C_CODEC / part, Path(base_dir) / "c-codec" / part,
                                ignore=shutil.ignore_patterns("*.o", "*.so"))


setup(ext_modules=accelerator(), cmdclass={"sdist": SdistWithCodec})
