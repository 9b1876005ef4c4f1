#!/usr/bin/env bash
# Build the generated C library, CLI and tests (build/c), and a second copy
# with AddressSanitizer and UndefinedBehaviorSanitizer (build/c-asan).
set -euo pipefail
cd "$(dirname "$0")/.."
gen=(); command -v ninja >/dev/null && gen=(-G Ninja)
cmake -S generated/c -B build/c -DCMAKE_BUILD_TYPE=Release -DOB3D_WERROR=ON "${gen[@]}" > /dev/null
cmake --build build/c
cmake -S generated/c -B build/c-asan -DCMAKE_BUILD_TYPE=Debug -DOB3D_SANITIZE=ON -DOB3D_WERROR=ON "${gen[@]}" > /dev/null
cmake --build build/c-asan
