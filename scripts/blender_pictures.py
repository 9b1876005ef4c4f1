"""Render docs/blender/*.png: two of the shared models as `ob3d convert` writes them,
imported by the Blender extension and rendered by Blender (Workbench, headless).

    python3 scripts/blender_pictures.py      (needs build/bpy from scripts/setup.sh, and ../shared)
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
MODELS = REPO.parent / "shared" / "models"
PICTURES = {"teapot": MODELS / "teapot" / "teapot.obj", "truck": MODELS / "CesiumMilkTruck" / "CesiumMilkTruck.gltf"}


def main() -> int:
    bpy = Path(os.environ.get("OB3D_BPY") or REPO / "build" / "bpy" / "bin" / "python")
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        built = subprocess.run(["ob3d", "blender", "--out", str(work)], capture_output=True, text=True, check=True)
        jobs = []
        for name, source in PICTURES.items():
            model = work / f"{name}.ob3d"
            subprocess.run(["ob3d", "convert", str(source), str(model), "--float", "single"], check=True)
            jobs.append({"render": str(model), "png": str(REPO / "docs" / "blender" / f"{name}.png")})
        (work / "jobs.jsonl").write_text("".join(json.dumps(j) + "\n" for j in jobs), encoding="utf-8")
        env = {**os.environ, "BLENDER_USER_RESOURCES": str(work / "resources")}
        driver = REPO / "tests" / "tools" / "blender_driver.py"
        done = subprocess.run([str(bpy), str(driver), built.stdout.strip(), str(work / "jobs.jsonl")], env=env,
                              capture_output=True, text=True, check=False)  # fmt: skip
        answers = [json.loads(line) for line in done.stdout.splitlines() if line.startswith('{"job"')]
        if done.returncode != 0 or len(answers) != len(jobs) or not all(a["ok"] for a in answers):
            print(done.stdout[-2000:], done.stderr[-2000:], file=sys.stderr)
            return 1
    for job in jobs:
        print(job["png"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
