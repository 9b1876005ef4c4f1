"""The field plan (generator/ob3dgen/ir/plan.py): one decision per field that
every emitter matches on.  Expected plans are read off the source text's
structs (OB3D) and the test schemas' own field lines, not from the code."""

from __future__ import annotations

import pytest
from conftest import REPO
from ob3dgen.ir.plan import (
    ArrayPlan,
    Fixed,
    FromLength,
    FromState,
    LengthPlan,
    LineCountPlan,
    ScalarPlan,
    TagListPlan,
    TextPlan,
    field_plan,
)
from ob3dgen.schema.loader import load_schema
from ob3dgen.schema.model import IntType, Schema

SCHEMAS = {
    "ob3d": REPO / "schema" / "ob3d.yaml",
    "crate": REPO / "tests" / "data" / "crate_schema.yaml",
    "kit": REPO / "tests" / "data" / "kit_schema.yaml",
}


def load(name: str) -> Schema:
    return load_schema(SCHEMAS[name], name)


def int_type(s: Schema, name: str) -> IntType:
    return next(t for t in s.types if t.name == name)


def test_ob3d_plans_follow_the_source_structs() -> None:
    s = load("ob3d")
    pos = s.tag("VERT_Position")
    # struct { ULONG tagtype; COORFLOAT position[3]; }
    assert field_plan(s, pos.fields[0], pos.fields) == ArrayPlan(pos.fields[0], s.float_kind("COORFLOAT"), Fixed(3))
    pref = s.chunk("PREF").record
    lines, size, text = pref  # UWORD preflines; ULONG prefsize; UBYTE Prefs[prefsize]
    assert field_plan(s, lines, pref) == LineCountPlan(lines, int_type(s, "UWORD"), text)
    assert field_plan(s, size, pref) == LengthPlan(size, int_type(s, "ULONG"), ((text, 1),))
    assert field_plan(s, text, pref) == TextPlan(text, FromLength("prefsize", 1), lines)
    prim = s.chunk("PRIM").record
    assert [type(field_plan(s, f, prim)) for f in prim] == [TagListPlan]


def test_one_length_sizing_parallel_arrays_is_one_plan() -> None:
    s = load("crate")
    marks = s.tag("PATH_Marks").fields
    n, at, codes, letters = marks
    plan = field_plan(s, n, marks)
    assert isinstance(plan, LengthPlan)
    assert plan.first is at and plan.factor == 2 and plan.others == ((codes, 1), (letters, 1))
    assert field_plan(s, at, marks) == ArrayPlan(at, int_type(s, "WORD"), FromLength("nummarks", 2))
    assert field_plan(s, letters, marks) == TextPlan(letters, FromLength("nummarks", 1), None)


def test_state_sizes_name_the_variables_that_may_be_unknown() -> None:
    s = load("crate")
    weights = s.tag("PATH_Weights").fields[0]  # ctx.npts: no default
    offsets = s.tag("BOX_Offsets").fields[0]  # ctx.width: default 2
    w = field_plan(s, weights, (weights,))
    o = field_plan(s, offsets, (offsets,))
    assert isinstance(w, ArrayPlan) and isinstance(w.size, FromState)
    assert [v.name for v in w.size.may_be_unknown] == ["npts"]
    assert isinstance(o, ArrayPlan) and isinstance(o.size, FromState) and o.size.may_be_unknown == ()


def test_a_fixed_text_and_a_tags_count_width_are_planned_as_written() -> None:
    s = load("kit")
    rec = s.chunk("8SVX").record
    code = next(f for f in rec if f.name == "code")
    assert field_plan(s, code, rec) == TextPlan(code, Fixed(4), None)
    tags = next(f for f in rec if f.name == "tags")
    assert field_plan(s, tags, rec) == TagListPlan(tags, 4)
    who = s.chunk("A-B ").record[1]
    assert field_plan(s, who, s.chunk("A-B ").record) == ScalarPlan(who, s.float_kind("REAL"))


@pytest.mark.parametrize("name", list(SCHEMAS))
def test_every_field_of_every_schema_has_a_plan_whose_size_names_real_fields(name: str) -> None:
    s = load(name)
    groups = [c.record for c in s.chunks] + [t.fields for t in s.tags]
    for fields in groups:
        names = {f.name for f in fields}
        for f in fields:
            plan = field_plan(s, f, fields)
            assert plan.field is f
            if isinstance(plan, (ArrayPlan, TextPlan)) and isinstance(plan.size, FromLength):
                length = next(g for g in fields if g.name == plan.size.field)
                sized = field_plan(s, length, fields)
                assert isinstance(sized, LengthPlan) and f in [a for a, _ in sized.sized]
            if isinstance(plan, LengthPlan):
                assert {a.name for a, _ in plan.sized} <= names
