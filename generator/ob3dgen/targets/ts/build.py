"""Building the TypeScript target: tsc (--strict, from the tsconfig), then the
package's own tests with Node's test runner."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

from ...paths import BUILD_DIR
from ..tools import need, run

# Where scripts/setup.sh installs the pinned TypeScript compiler and Node's types.
NODE_MODULES = BUILD_DIR / "node" / "node_modules"


def tsc() -> list[str]:
    """The TypeScript compiler: the pinned one setup.sh installs, else one on PATH."""
    local = NODE_MODULES / "typescript" / "bin" / "tsc"
    if local.is_file():
        return ["node", str(local)]
    need("tsc")
    return ["tsc"]


def biome() -> list[str]:
    """The linter: the pinned Biome setup.sh installs, else one on PATH."""
    local = NODE_MODULES / "@biomejs" / "biome" / "bin" / "biome"
    if local.is_file():
        return ["node", str(local)]
    need("biome")
    return ["biome"]


def build_ts(src: Path, out: Path, strict: bool, tests: bool = False) -> None:
    """Compile the package into ``out`` (dist/, package.json) with the program
    ``out/ob3d-ts``; with ``tests``, lint it with Biome and run its tests
    (test/*.mjs) against it.
    tsc's --strict and the tsconfig's stricter checks always hold: the
    generated code must pass them for any schema, so ``strict`` changes nothing."""
    del strict
    need("node")
    out.mkdir(parents=True, exist_ok=True)
    types = NODE_MODULES / "@types"
    extra = ["--typeRoots", str(types)] if types.is_dir() else []
    run([*tsc(), "-p", str(src), "--outDir", str(out / "dist"), *extra])
    shutil.copyfile(src / "package.json", out / "package.json")
    program = out / "ob3d-ts"
    program.write_text('#!/bin/sh\nexec node "$(dirname "$0")/dist/cli.js" "$@"\n', encoding="utf-8")
    program.chmod(0o755)
    if tests:
        # Biome's recommended rules (biome.json says which two of style are off, and why)
        run([*biome(), "lint", "--error-on-warnings", "."], cwd=src)
        # the tests import ../dist: run them from a copy beside the build
        shutil.copytree(src / "test", out / "test", dirs_exist_ok=True)
        run(["node", "--test", *sorted(str(p) for p in (out / "test").glob("*.test.mjs"))], {**os.environ})


# A module loader for the one-file bundle: tsc's AMD output is a list of
# define(name, deps, factory) calls, and a page opened from file:// may not
# import ES modules, so the bundle carries the few lines that link them.
_LOADER_HEAD = """var OB3D = (function () {
  "use strict";
  var defined = {}, made = {};
  function define(name, deps, factory) { defined[name] = [deps, factory]; }
  function need(name) {
    if (made[name]) return made[name];
    var exports = made[name] = {};
    var d = defined[name];
    d[1].apply(null, d[0].map(function (dep) {
      return dep === "require" ? need : dep === "exports" ? exports : need(dep);
    }));
    return exports;
  }
"""
_LOADER_TAIL = """  return need("index");
})();
"""


def browser_bundle(files: dict[str, str]) -> str:
    """The codec of a generated tree (its ``src/*.ts`` as ``ob3d generate``
    emits them) as one classic script defining ``OB3D``, for a page opened
    from file:// (the HTML reference's inspector).  Raises RuntimeError when
    tsc is not installed or refuses the code."""
    import tempfile

    need("node")
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / "src"
        src.mkdir()
        for name, text in files.items():
            if name.startswith("src/") and name != "src/cli.ts":
                (Path(tmp) / name).write_text(text, encoding="utf-8")
        out = Path(tmp) / "ob3d.js"
        run([*tsc(), str(src / "index.ts"), "--module", "amd", "--outFile", str(out), "--target", "ES2022",
             "--lib", "ES2022,DOM", "--strict", "--moduleResolution", "node10", "--typeRoots", str(Path(tmp) / "none"),
             "--removeComments"])  # fmt: skip
        body = out.read_text(encoding="utf-8")
    return _LOADER_HEAD + body + _LOADER_TAIL
