#!/usr/bin/env bash
# Build the generated Rust crate and its CLI (build/rust/release/ob3d-rs).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --quiet --release --manifest-path generated/rust/Cargo.toml --target-dir build/rust
