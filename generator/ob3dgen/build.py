"""``ob3d build DIR``: build what needs building in a tree that ``ob3d
generate --out DIR`` wrote, for any schema: the C library and its CLI
(DIR/build/c/ob3d-c) and the Rust crate's CLI (DIR/build/rust/release/ob3d-rs).

The generated unit tests and examples are OB3D's own (they name its tags),
so for another schema only the library and the CLI are built.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path


def programs(tree: Path) -> dict[str, Path]:
    """The command-line programs of a generated tree, by codec name."""
    return {"c": tree / "build" / "c" / "ob3d-c", "rust": tree / "build" / "rust" / "release" / "ob3d-rs"}


def build(tree: Path, strict: bool = True) -> dict[str, Path]:
    """Build the C and Rust codecs of ``tree``; the programs made, by codec name.
    Raises RuntimeError with the tool's own output when a build fails."""
    made: dict[str, Path] = {}
    progs = programs(tree)
    if (tree / "c" / "CMakeLists.txt").is_file():
        if shutil.which("cmake") is None:
            raise RuntimeError("cmake is not installed")
        out = tree / "build" / "c"
        flags = ["-DCMAKE_BUILD_TYPE=Release", "-DOB3D_BUILD_TESTS=OFF", f"-DOB3D_WERROR={'ON' if strict else 'OFF'}"]
        _run(["cmake", "-S", str(tree / "c"), "-B", str(out), *flags])
        _run(["cmake", "--build", str(out)])
        made["c"] = progs["c"]
    if (tree / "rust" / "Cargo.toml").is_file():
        if shutil.which("cargo") is None:
            raise RuntimeError("cargo is not installed")
        manifest = str(tree / "rust" / "Cargo.toml")
        _run(["cargo", "build", "--quiet", "--release", "--manifest-path", manifest,
              "--target-dir", str(tree / "build" / "rust"), "--bin", "ob3d-rs"])  # fmt: skip
        made["rust"] = progs["rust"]
    return made


def _run(argv: list[str]) -> None:
    done = subprocess.run(argv, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(argv[:3])} failed:\n{done.stdout[-3000:]}{done.stderr[-3000:]}")
