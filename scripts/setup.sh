#!/usr/bin/env bash
# Set up a fresh machine and run the main job: install the toolkit and its
# pinned dependencies, regenerate every target from the schema, build what
# the targets need, and decode a sample file as a smoke test.
set -euo pipefail
cd "$(dirname "$0")/.."

# From Debian: clang (strict build check, libFuzzer), valgrind, cmake,
# Chromium with its driver for the HTML reference's browser test, and the s390x
# cross compiler with qemu-user, which run the C codec big-endian (tests/codecs/test_cross_cpu.py).
need=()
for tool in clang valgrind cmake ninja chromium chromedriver s390x-linux-gnu-gcc qemu-s390x; do
  command -v "$tool" >/dev/null || need+=("$tool")
done
if [ ${#need[@]} -gt 0 ]; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq clang libclang-rt-14-dev valgrind cmake ninja-build \
    chromium chromium-driver qemu-user gcc-s390x-linux-gnu libc6-dev-s390x-cross > /dev/null
fi
# The generated Python codec (its own distribution, ob3d) and the toolkit that
# depends on it, both editable, at the exact versions of constraints.txt.
# dev: the test tools; bench: matplotlib, for ob3d bench's chart; fuzz: atheris, for ob3d fuzz;
# kaitai: the runtime of the Kaitai Struct parser ob3d bench measures beside ours
pip=(python3 -m pip install --quiet --disable-pip-version-check -c constraints.txt)
"${pip[@]}" -e generated/python
"${pip[@]}" -e '.[dev,bench,fuzz,kaitai]'

ob3d schema check
ob3d generate
# Blender as a Python module (bpy: CPython 3.13 only, a 400 MB wheel) in a virtual environment of its
# own, for the Blender extension's tests (tests/tools/test_blender.py), downloaded while the rest is built;
# OB3D_BPY names a Python that has it already (the revision drill's clone uses the checkout's)
mkdir -p build
bpy_job=
py313=$(ls -d "$HOME"/.pyenv/versions/3.13*/bin/python3.13 2>/dev/null | tail -1 || true)
[ -n "$py313" ] || py313=$(command -v python3.13 || true)
if [ -n "${OB3D_BPY:-}" ]; then
  "$OB3D_BPY" -c "import bpy" 2>/dev/null || echo "OB3D_BPY=$OB3D_BPY cannot import bpy: the Blender tests will skip"
elif [ -n "$py313" ] && ! build/bpy/bin/python -c "import bpy" 2>/dev/null; then
  ( rm -rf build/bpy && "$py313" -m venv build/bpy \
    && build/bpy/bin/python -m pip install --quiet --disable-pip-version-check -c constraints-blender.txt bpy ) \
    > build/bpy.log 2>&1 &
  bpy_job=$!
fi
# The Khronos glTF-Validator, which every glTF the converter writes must pass (tests/tools/test_gltf.py);
# axe-core, the accessibility checker the HTML reference's browser test runs on every page kind
# (tests/site/test_docs.py); and kaitai-struct-compiler with the runtime of the JavaScript parsers it makes,
# which compile and run generated/kaitai/ob3d.ksy for tests/compiler/test_kaitai.py and ob3d bench; and the
# TypeScript compiler with Node's types and the Biome linter, which build and check the TypeScript
# target (generated/ts). One install,
# since npm --no-save drops what the prefix held before
node_packages=(gltf-validator@2.0.0-dev.3.10 axe-core@4.14.1 kaitai-struct-compiler@0.11.0 kaitai-struct@0.11.0
  typescript@5.9.3 @types/node@20.19.43 @biomejs/biome@2.6.11)
missing=0
for p in "${node_packages[@]}"; do [ -d "build/node/node_modules/${p%@*}" ] || missing=1; done
if command -v npm >/dev/null && [ $missing = 1 ]; then
  npm install --prefix build/node --no-save --no-audit --no-fund --silent "${node_packages[@]}" \
    || echo "npm packages not installed: the glTF validation, accessibility and Kaitai tests will skip"
fi
# Every target, built through the registry (each target's folder says how, targets/<name>/):
# the Python codec's accelerator in place, the C library, CLI and unit tests with a
# sanitized copy (build/c, build/c-asan), the Rust crate and CLI (build/rust), the
# TypeScript package (build/ts, with the compiler installed just above); each with its
# own tests, warnings as errors. A target whose tools are missing here is said and left.
ob3d build generated --into build --test --sanitized --skip-missing
# the HTML reference, whose inspector carries the TypeScript codec compiled for the browser
ob3d docs --out build/docs
# (cargo-fuzz, which only the deep tier's OSS-Fuzz build test needs, is built by scripts/test.sh --deep)

if [ -n "$bpy_job" ]; then
  wait "$bpy_job" || echo "bpy not installed (build/bpy.log): the Blender extension's tests will skip"
fi

# A smoke test of the main job: a file built from the docs' example.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 - "$tmp/example.ob3d" <<'PY'
import struct, sys
def chunk(cid, body):
    return cid + struct.pack(">I", len(body)) + body + (b"\0" if len(body) % 2 else b"")
text = b"COORFLOAT=IEEEDOUBLE\n"
pref = chunk(b"PREF", struct.pack(">HI", 1, len(text)) + text)
vert = chunk(b"VERT", struct.pack(">III3d", 1, 1, 0x00010000, 1.0, -0.0, 2.5))
body = b"OB3D" + pref + vert
open(sys.argv[1], "wb").write(b"FORM" + struct.pack(">I", len(body)) + body)
PY
ob3d decode "$tmp/example.ob3d" > "$tmp/example.json"
ob3d encode "$tmp/example.json" -o "$tmp/again.ob3d"
cmp "$tmp/example.ob3d" "$tmp/again.ob3d"
ob3d decode --codec c "$tmp/example.ob3d" | cmp - "$tmp/example.json"
ob3d decode --codec rust "$tmp/example.ob3d" | cmp - "$tmp/example.json"
ob3d decode --codec ts "$tmp/example.ob3d" | cmp - "$tmp/example.json"
echo "setup done: schema valid, generated/ regenerated, C, Rust and TypeScript built, decode/encode round trip ok"
