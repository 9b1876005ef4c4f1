"""The Rust target: the ``ob3d`` crate and its CLI, ``ob3d-rs``."""

from __future__ import annotations

from ..target import CONTRACT, OPTIONAL, Target
from . import build, naming

TARGET = Target(
    name="rust",
    language="Rust",
    keywords=naming.KEYWORDS,
    program="rust/release/ob3d-rs",
    builder=build.build_rust,
    serves=(*CONTRACT, *OPTIONAL),
    catalog_call=r"messages::{id}(_text)?\(",
    phrase_prefix="messages::P_",
    test_templates=frozenset({"basic.rs.j2"}),
    # cargo's lock files and build folders, and cargo-fuzz's findings
    ignores=("Cargo.lock", "target/", "fuzz/artifacts/", "fuzz/corpus/", "fuzz/coverage/"),
)
