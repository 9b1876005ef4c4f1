"""The Rust target: generated/rust, a dependency-free, unsafe-free crate with
its CLI, tests and a cargo-fuzz target."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

from ob3dgen.codegen.imports import ImportList, prune_imports
from ob3dgen.ir.sample import sample, showcase, unnamed_value
from ob3dgen.schema.model import Schema

from ... import codec_version
from ..common import (
    check_finding_kinds,
    environment,
    header_text,
    one_line,
    rust_quoted,
    validation_context,
)
from .code import RustCode, rdoc
from .messages import rust_module
from .view import RustView

HERE = Path(__file__).resolve().parent
RUNTIME = HERE / "runtime"  # copied into every tree as it is
LICENSE = HERE.parent / "LICENSE"

GENERATED = {
    "lib.rs.j2": "src/lib.rs",
    "errors.rs.j2": "src/errors.rs",
    "consts.rs.j2": "src/consts.rs",
    "model.rs.j2": "src/model.rs",
    "codec.rs.j2": "src/codec.rs",
    "json.rs.j2": "src/json.rs",
    "validate.rs.j2": "src/validate.rs",
    "view.rs.j2": "src/view.rs",
    "Cargo.toml.j2": "Cargo.toml",
    "README.md.j2": "README.md",
}

COPIED = {
    "runtime.rs": "src/runtime.rs",
    "container.rs": "src/container.rs",
    "check.rs": "src/check.rs",
    "stream.rs": "src/stream.rs",
    "ob3d_rs.rs": "src/bin/ob3d-rs.rs",
    "examples/stream.rs": "examples/stream.rs",
    "fuzz_Cargo.toml": "fuzz/Cargo.toml",
    "fuzz_decode.rs": "fuzz/fuzz_targets/decode.rs",
    "rustfmt.toml": "rustfmt.toml",
}

def check_kinds() -> None:
    """The runtime's finding kinds (check.rs) are the catalog's, in its order."""
    text = (RUNTIME / "check.rs").read_text(encoding="utf-8")
    named = re.findall(r"^pub\(crate\) const ([A-Z_]+): usize = \d+;$", text, re.MULTILINE)
    check_finding_kinds(named, "check.rs")


class RustEmitter:
    name = "rust"

    def emit(self, schema: Schema) -> dict[str, str]:
        env = environment(HERE / "templates")
        env.filters["rdoc"] = rdoc
        env.filters["rstr"] = rust_quoted
        env.filters["one_line"] = one_line
        code = RustCode(schema)
        header = header_text(schema)
        context = {
            "schema": schema,
            "n": code.naming,
            "rs": code,
            "rv": RustView(schema, code),
            "header": header,
            "version": codec_version(schema.info.version),
            **validation_context(schema),
        }
        check_kinds()
        files = {out: prune_imports(env.get_template(tmpl).render(context), IMPORTS) for tmpl, out in GENERATED.items()}
        variants = {e.name: code.naming.error_type(e.name) for e in schema.errors}
        files["src/messages.rs"] = rust_module(schema, header, variants)
        made = sample(schema)
        if made is not None:  # a schema with no counted chunk has nothing for these tests to decode
            typed = [(e, unnamed_value(e)) for e in code.typed_enums()]
            files["tests/basic.rs"] = env.get_template("basic.rs.j2").render(context, sample=made, typed=typed)
            extra = {"sample": made, "show": showcase(schema)}
            files["examples/build.rs"] = env.get_template("example_build.rs.j2").render(context, **extra)
            files["examples/decode.rs"] = env.get_template("example_decode.rs.j2").render(context, **extra)
            files["examples/view.rs"] = env.get_template("example_view.rs.j2").render(context, **extra)
        for src, out in COPIED.items():
            text = (RUNTIME / src).read_text(encoding="utf-8")
            mark = "#" if src.endswith(".toml") else "//"
            files[out] = f"{mark} {header}\n{mark} Copied from generator/ob3dgen/targets/rust/runtime/{src}.\n" + text
        files["LICENSE"] = (LICENSE).read_text(encoding="utf-8")
        # rustfmt is the language's own layout: the crate is formatted by it,
        # with the rustfmt.toml it ships, so `cargo fmt --check` holds.
        config = RUNTIME / "rustfmt.toml"
        for out, text in files.items():
            if out.endswith(".rs"):
                files[out] = rustfmt(text, config)
        return files


# how a Rust module's use lists are spelled (codegen/imports.py prunes them)
IMPORTS = ImportList(
    re.compile(r"use crate::(?P<module>\w+)::\{(?P<names>[^}]*)\};"),
    lambda names: [x.strip() for x in names.split(",") if x.strip()],
    lambda module, names: f"use crate::{module}::{{{', '.join(names)}}};",
)


def rustfmt(text: str, config: Path) -> str:
    done = subprocess.run(
        ["rustfmt", "--config-path", str(config), "--emit", "stdout"],
        input=text,
        capture_output=True,
        text=True,
        check=False,
    )
    if done.returncode != 0:
        raise RuntimeError(f"rustfmt failed on generated code: {done.stderr}")
    return done.stdout


EMITTER = RustEmitter
