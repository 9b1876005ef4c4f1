"""The C target: a C99 library (also valid C++) and its CLI, ``ob3d-c``."""

from __future__ import annotations

from ..target import CONTRACT, OPTIONAL, Target
from . import build, naming

TARGET = Target(
    name="c",
    language="C99",
    keywords=naming.KEYWORDS,
    program="c/ob3d-c",
    builder=build.build_c,
    serves=(*CONTRACT, *OPTIONAL),
    catalog_call=r"(ob3d_m_{id}\(|OB3D_T_{ID}\b)",
    phrase_prefix="OB3D_P_",
    test_templates=frozenset({"test_ob3d.c.j2"}),
    sanitized_builder=build.build_c_sanitized,
)
