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
