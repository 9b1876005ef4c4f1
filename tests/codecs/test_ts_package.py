"""The TypeScript package as a user gets it: `npm pack` of generated/ts gives a
tarball that installs into a fresh project (no network, no dependencies), whose
`import "ob3d"` decodes like the Python codec and whose `ob3d-ts` runs."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import ob3d
import pytest
from conftest import REPO

DIST = REPO / "build" / "ts" / "dist"
pytestmark = pytest.mark.skipif(
    shutil.which("npm") is None or not (DIST / "index.js").is_file(),
    reason="npm, and the TypeScript target built by scripts/setup.sh, are needed",
)


def test_npm_pack_makes_a_package_that_installs_and_decodes(tmp_path: Path) -> None:
    src = tmp_path / "src"
    shutil.copytree(REPO / "generated" / "ts", src)
    shutil.copytree(DIST, src / "dist")  # what prepack's tsc makes, built here by ob3d build
    packed = subprocess.run(["npm", "pack", "--ignore-scripts", "--json"], cwd=src, capture_output=True, text=True,
                            check=True)  # fmt: skip
    info = json.loads(packed.stdout)[0]
    files = {f["path"] for f in info["files"]}
    assert {"README.md", "LICENSE", "package.json", "dist/index.js", "dist/index.d.ts", "dist/cli.js"} <= files
    assert not any(f.startswith("test/") for f in files)
    tarball = src / info["filename"]

    app = tmp_path / "app"
    app.mkdir()
    (app / "package.json").write_text('{"name": "app", "version": "1.0.0", "type": "module"}\n')
    subprocess.run(["npm", "install", "--offline", "--no-audit", "--no-fund", str(tarball)], cwd=app,
                   capture_output=True, text=True, check=True)  # fmt: skip
    sample = next((REPO / "conformance" / "corpus" / "valid").glob("*.ob3d"))
    (app / "main.js").write_text(
        'import { readFileSync } from "node:fs";\n'
        'import * as ob3d from "ob3d";\n'
        "const doc = ob3d.decode(new Uint8Array(readFileSync(process.argv[2])));\n"
        "process.stdout.write(ob3d.toJson(doc));\n"
    )
    out = subprocess.run(["node", "main.js", str(sample)], cwd=app, capture_output=True, check=True).stdout
    assert out.decode("latin-1") == ob3d.to_json(ob3d.decode(sample.read_bytes()))
    version = subprocess.run([str(app / "node_modules" / ".bin" / "ob3d-ts"), "--version"], capture_output=True,
                             text=True, check=True).stdout  # fmt: skip
    assert version.startswith("ob3d-ts ") and f"(schema OB3D {ob3d.SCHEMA_VERSION})" in version


def test_npm_pack_of_a_fresh_checkout_builds_and_its_program_installs(tmp_path: Path) -> None:
    """On a fresh checkout (no node_modules, no dist) `npm pack` failed: prepack ran tsc from
    the PATH. And the bin named dist/cli.js, which npm checks before prepack has built it,
    so a first publish dropped the program. Now prepack installs the dev dependencies
    (from the registry) and the bin is a launcher of the source tree."""
    src = tmp_path / "src"
    shutil.copytree(REPO / "generated" / "ts", src, ignore=shutil.ignore_patterns("node_modules", "dist", "*.tgz"))
    packed = subprocess.run(["npm", "pack", "--json"], cwd=src, capture_output=True, text=True, timeout=300)
    assert packed.returncode == 0, packed.stderr[-2000:]
    # prepack's own output comes first; npm's JSON report of the tarball is the last thing said
    info = json.loads(packed.stdout[packed.stdout.rindex("[\n  {") :])[0]
    files = {f["path"] for f in info["files"]}
    assert {"bin/ob3d-ts.js", "dist/cli.js", "dist/index.js"} <= files
    prefix = tmp_path / "prefix"
    tarball = str(src / info["filename"])
    subprocess.run(["npm", "install", "-g", "--silent", "--prefix", str(prefix), tarball], check=True, timeout=300)
    done = subprocess.run([str(prefix / "bin" / "ob3d-ts"), "--version"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0 and done.stdout.startswith("ob3d-ts "), done.stderr
