#!/usr/bin/env bash
# Build the generated TypeScript package with tsc and run its tests, and its
# CLI (where targets/ts/__init__.py says ob3d build puts it).
set -euo pipefail
cd "$(dirname "$0")/.."
python3 -c "from pathlib import Path; from ob3dgen.targets.ts.build import build_ts; build_ts(Path('generated/ts'), Path('build/ts'), True, True)"
