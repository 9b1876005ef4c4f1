"""What a target's builder runs its tools with: a command whose failure
carries the tool's own output, and a check that a tool is installed."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path


def run(argv: list[str], env: dict[str, str] | None = None, cwd: Path | None = None) -> None:
    done = subprocess.run(argv, capture_output=True, text=True, check=False, env=env, cwd=cwd)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(argv[:3])} failed:\n{done.stdout[-3000:]}{done.stderr[-3000:]}")


class Missing(RuntimeError):
    """A tool a builder needs is not installed (``ob3d build --skip-missing`` goes on without that target)."""


def need(tool: str) -> None:
    if shutil.which(tool) is None:
        raise Missing(f"{tool} is not installed")
