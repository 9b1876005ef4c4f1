#!/usr/bin/env bash
# Build the generated Rust crate with its tests and examples, and its CLI
# (where targets/rust/__init__.py says ob3d build puts it).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --quiet --release --manifest-path generated/rust/Cargo.toml --target-dir build/rust
