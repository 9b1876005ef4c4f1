"""The C target: generated/c, a C99 library with no dependencies, its CLI,
tests, fuzz target and CMake build."""

from __future__ import annotations

import re
from pathlib import Path

from ob3dgen.ir.sample import sample, unnamed_value
from ob3dgen.schema.model import Schema

from ... import codec_version
from ..common import c_quoted, check_finding_kinds, environment, header_text, validation_context
from .code import CCode, cdoc
from .messages import c_header
from .view import CView

HERE = Path(__file__).resolve().parent
RUNTIME = HERE / "runtime"  # copied into every tree as it is
LICENSE = HERE.parent / "LICENSE"

GENERATED = {
    "ob3d_errors.h.j2": "include/ob3d_errors.h",
    "ob3d.h.j2": "include/ob3d.h",
    "ob3d_codec.c.j2": "src/ob3d_codec.c",
    "ob3d_json.c.j2": "src/ob3d_json.c",
    "ob3d_validate.c.j2": "src/ob3d_validate.c",
    "CMakeLists.txt.j2": "CMakeLists.txt",
}

# Hand-written, target-generic files copied as they are.
COPIED = {
    "ob3d_types.h": "include/ob3d_types.h",
    "ob3d_rt.h": "src/ob3d_rt.h",
    "ob3d_rt.c": "src/ob3d_rt.c",
    "ob3d_container.h": "src/ob3d_container.h",
    "ob3d_container.c": "src/ob3d_container.c",
    "ob3d_check.h": "src/ob3d_check.h",
    "ob3d_check.c": "src/ob3d_check.c",
    "ob3d_c.c": "cli/ob3d_c.c",
    "fuzz_decode.c": "fuzz/fuzz_decode.c",
    "ob3d.pc.in": "ob3d.pc.in",
    "ob3dConfig.cmake.in": "ob3dConfig.cmake.in",
}

class CEmitter:
    name = "c"

    def emit(self, schema: Schema) -> dict[str, str]:
        env = environment(HERE / "templates")
        env.filters["cdoc"] = cdoc
        env.filters["cstr"] = c_quoted
        code = CCode(schema)
        header = header_text(schema)
        context = {
            "schema": schema,
            "n": code.naming,
            "c": code,
            "cv": CView(schema, code),
            "header": header,
            "version": codec_version(schema.info.version),
            **validation_context(schema),
        }
        check_kinds()
        made = sample(schema)
        # a schema with no counted chunk has nothing for the unit tests to decode
        context["unit_tests"] = made is not None
        files = {out: env.get_template(tmpl).render(context) for tmpl, out in GENERATED.items()}
        consts = {e.name: code.naming.error_type(e.name) for e in schema.errors}
        files["src/ob3d_messages.h"] = c_header(schema, header, consts)
        if made is not None:
            typed = [(e, unnamed_value(e)) for e in code.typed_enums()]
            files["tests/test_ob3d.c"] = env.get_template("test_ob3d.c.j2").render(context, sample=made, typed=typed)
        files["LICENSE"] = LICENSE.read_text(encoding="utf-8")  # installed with the library
        for src, out in COPIED.items():
            text = (RUNTIME / src).read_text(encoding="utf-8")
            if src.endswith((".c", ".h")):
                text = f"/* {header}\n * Copied from generator/ob3dgen/targets/c/runtime/{src}. */\n" + text
            files[out] = text
        return files


def check_kinds() -> None:
    """The runtime's finding kinds (ob3d_check.h) are the catalog's, in its order."""
    text = (RUNTIME / "ob3d_check.h").read_text(encoding="utf-8")
    named = re.findall(r"^    OB3D_V_([A-Z_]+),?$", text, re.MULTILINE)
    check_finding_kinds([k for k in named if k != "KINDS"], "ob3d_check.h")


EMITTER = CEmitter
