"""Enums and flags are typed values in every generated model (issue 19):
Python IntEnum/IntFlag members, Rust newtypes with constants and name(), C
typedefs with a name function.  Values and names are the source text's
tables (HIER_Type: "2 HT_OBJECT object defined using vertices"; the
DISP_ViewStatus flags: RAYTRACE 0x00000200, PERSPECT 0x00000001), and a
value the tables do not name still decodes and round-trips."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import ob3d
import pytest
from conftest import REPO
from ob3d.schema import DispViewStatusFlags, HierTypeEnum
from ob3d_conformance.filebytes import counted, form, record, tag, u32

HIER_TYPE, DISP_VIEW_STATUS = 0x00040000, 0x00060001  # base + offset, from the source's tag tables


def hier(value: int) -> bytes:
    return form(counted(b"HIER", record(tag(HIER_TYPE, u32(value)))))


def test_python_decodes_an_enum_field_to_its_member() -> None:
    t = ob3d.decode(hier(2)).chunks[0].records[0].tags[0]
    assert t.type is HierTypeEnum.HT_OBJECT and t.type.name == "HT_OBJECT" and t.type == 2
    again = ob3d.from_json(ob3d.to_json(ob3d.decode(hier(2)))).chunks[0].records[0].tags[0]
    assert again.type is HierTypeEnum.HT_OBJECT


def test_a_value_no_name_stands_for_still_decodes_and_round_trips() -> None:
    data = hier(3)  # 3 is between HT_OBJECT (2) and HT_CSGOBJECT (4): no name in the table
    t = ob3d.decode(data).chunks[0].records[0].tags[0]
    assert isinstance(t.type, HierTypeEnum) and t.type == 3 and t.type.name is None
    assert ob3d.encode(ob3d.decode(data)) == data
    assert '"type":3' in ob3d.to_json(ob3d.decode(data))


def test_python_flags_hold_known_and_unknown_bits() -> None:
    data = form(counted(b"OBSV", record(tag(DISP_VIEW_STATUS, u32(0x80000201)))))
    status = ob3d.decode(data).chunks[0].records[0].tags[0].viewstatus
    assert isinstance(status, DispViewStatusFlags)
    assert DispViewStatusFlags.RAYTRACE in status and DispViewStatusFlags.PERSPECT in status
    assert DispViewStatusFlags.RADIOSITY not in status
    assert ob3d.encode(ob3d.decode(data)) == data


def test_a_plain_int_and_a_member_encode_alike_but_a_bool_does_not() -> None:
    doc = ob3d.decode(hier(2))
    doc.chunks[0].records[0].tags[0].type = 2  # type: ignore[assignment]
    assert ob3d.encode(doc) == hier(2)
    doc.chunks[0].records[0].tags[0].type = True  # type: ignore[assignment]
    with pytest.raises(ob3d.BadModelError, match="an integer is needed, not bool"):
        ob3d.encode(doc)


C_USE = r"""
#include <stdio.h>
#include <string.h>
#include "ob3d.h"

int main(void) {
    static const uint8_t file[] = {
        'F','O','R','M', 0,0,0,28, 'O','B','3','D', 'H','I','E','R', 0,0,0,16,
        0,0,0,1, 0,0,0,1, 0,4,0,0, 0,0,0,2
    };
    ob3d_doc *doc = NULL;
    ob3d_error err;
    ob3d_hier_type_enum type;
    if (ob3d_decode(file, sizeof file, NULL, &doc, &err) != 0) return 1;
    type = doc->chunks[0].u.hier->records[0].tags.items[0].u.hier_type->type;
    printf("%d %s %s %s %s\n", type == OB3D_HIER_TYPE_HT_OBJECT, ob3d_hier_type_enum_name(type),
           ob3d_hier_type_enum_name(3) == NULL ? "null" : "named",
           ob3d_disp_view_status_flags_name(OB3D_DISP_VIEW_STATUS_RAYTRACE),
           ob3d_interpolation_flags_name(OB3D_INTERPOLATION_LINEAR));
    ob3d_doc_free(doc);
    return 0;
}
"""


def test_c_enums_are_typedefs_with_a_name_function(tmp_path: Path) -> None:
    lib = REPO / "build" / "c" / "libob3d.a"
    if shutil.which("gcc") is None or not lib.exists():
        pytest.skip("gcc and the built C library are needed")
    src = tmp_path / "use.c"
    src.write_text(C_USE)
    include = REPO / "generated" / "c" / "include"
    exe = tmp_path / "use"
    flags = ["-std=c99", "-Wall", "-Wextra", "-Wconversion", "-Werror"]
    subprocess.run(["gcc", *flags, f"-I{include}", str(src), str(lib), "-lm", "-o", str(exe)], check=True)
    out = subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout
    # the library prefix stands once: OB3D_INTERPOLATION_LINEAR, not OB3D_OB3D_INTERPOLATION_LINEAR
    assert out == "1 HT_OBJECT null RAYTRACE LINEAR\n"
