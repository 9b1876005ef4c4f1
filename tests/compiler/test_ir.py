"""The IR (generator/ob3dgen/ir/: layout.py, ops.py, publish.py): the record and
container plans made once per schema, the lowered steps of every field, and
``ob3d schema plan``, which publishes them.  Expected values are read off the
source text's structs and the codecs' own answers, not from the IR's code."""

from __future__ import annotations

import gc
import json
import re
from pathlib import Path

import pytest
from conftest import REPO, ob3d_cli
from ob3dgen.ir.layout import plan_of
from ob3dgen.ir.ops import CheckMax, CheckMultiple, encode_ops
from ob3dgen.ir.plan import LengthPlan
from ob3dgen.ir.publish import PLAN_VERSION, plan_data
from ob3dgen.schema.loader import load_schema
from ob3dgen.schema.model import Schema
from ob3dtools.codecs import PROGRAMS, codec


def source_type(schema: Schema, chunk: str, field: str) -> str:
    """The type the source struct a chunk cites (its `source:`, the spec's own
    text) gives one of its record's fields."""
    text = schema.chunk(chunk).source
    assert text is not None
    found = re.search(rf"\b([A-Z]+) {field}\b", text)
    assert found, (chunk, field)
    return found.group(1)


SCHEMAS = sorted([REPO / "schema" / "ob3d.yaml", *(REPO / "tests" / "data").glob("*_schema.yaml")])


def test_trgb_follows_the_source_struct(schema: Schema) -> None:
    """The source's ``ULONG NumTRGBs; struct { UWORD NumColours; FLOAT
    ToRGB[NumColours][3]; } [NumTRGBs]`` (revision 1's text): a counted chunk
    whose record's NumColours writes a third of ToRGB's length."""
    data = plan_data(schema)
    trgb = next(c for c in data["container"]["chunks"] if c["name"] == "TRGB")
    assert (trgb["layout"], trgb["count_type"]) == ("counted", "ULONG")
    num, to_rgb = trgb["record"]["fields"]
    assert num["plan"] == "length" and num["type"] == source_type(schema, "TRGB", "NumColours")
    assert num["sizes"] == [{"field": "ToRGB", "factor": 3}]
    assert [o["op"] for o in num["encode"]] == ["count-of", "check-multiple", "check-max", "write-int"]
    assert num["json"] is None  # derived: not in the model
    assert to_rgb["plan"] == "array" and to_rgb["size"] == {"length": "NumColours", "factor": 3}
    assert to_rgb["json"] == {"op": "json-floats", "kind": "FLOAT", "fixed": None}


def test_a_record_of_integers_is_fixed_and_one_with_floats_is_not(schema: Schema) -> None:
    """``PRIM_SurfBasis 5 UWORD ubasis, vbasis``: a tag of a 4-byte id and two
    UWORDs is 8 bytes in every file; a float's size is its file's variant's."""
    plan = plan_of(schema)
    basis = plan.tag("PRIM_SurfBasis").record
    assert (basis.fixed, basis.min_size) == (True, 8)
    floats = [t for t in plan.tags if any(getattr(p, "elem", None) in schema.float_kinds for p in t.record.fields)]
    assert floats and not any(t.record.fixed for t in floats)


@pytest.mark.parametrize("path", SCHEMAS, ids=lambda p: p.stem)
def test_every_field_of_every_test_schema_is_planned_once(path: Path) -> None:
    s = load_schema(path, path.name)
    plan = plan_of(s)
    records = [t.record for t in plan.tags] + [c.record for c in plan.container.chunks]
    paths = [p.field.path for r in records for p in r.fields]
    every = [f.path for t in s.tags for f in t.fields] + [f.path for c in s.chunks for f in c.record]
    assert sorted(paths) == sorted(every) and len(set(paths)) == len(paths)
    data = json.loads(json.dumps(plan_data(s)))  # all of it is JSON
    for r in [*(t["record"] for t in data["tags"]), *(c["record"] for c in data["container"]["chunks"])]:
        for f in r["fields"]:
            # a field that sets state sets it last, once its value is known
            sets = [o for o in f["encode"] if o["op"] == "set-state"]
            assert f["encode"][len(f["encode"]) - len(sets):] == sets
            assert f["decode"] and f["encode"]


def test_a_plan_is_made_once_per_schema_and_goes_with_it(schema: Schema) -> None:
    from ob3dgen.ir import layout

    assert plan_of(schema) is plan_of(schema)
    other = load_schema(REPO / "tests" / "data" / "few_schema.yaml", "few")
    held = len(layout._PLANS)
    plan_of(other)
    assert len(layout._PLANS) == held + 1
    del other
    gc.collect()
    assert len(layout._PLANS) == held


def test_every_codec_applies_a_length_fields_checks_in_the_plans_order(schema: Schema) -> None:
    """A ToRGB both not a multiple of 3 and too long for a UWORD count: the plan
    puts check-multiple first, and every codec names that, not the length."""
    p = plan_of(schema).chunk("TRGB").record.fields[0]
    assert isinstance(p, LengthPlan)
    ops = [type(o) for o in encode_ops(p, schema.state)]
    assert ops.index(CheckMultiple) < ops.index(CheckMax)
    width = source_type(schema, "TRGB", "NumColours")
    if width != "UWORD":
        pytest.skip(f"NumColours is a {width}: a ToRGB too long for it is too large to build here")
    words = {196609: "multiple of 3", 196608: "too long for its UWORD length"}  # 3 x 65536 (+1)
    for n, said in words.items():
        doc = {"format": "OB3D-JSON/1", "chunks": [{"id": "TRGB", "records": [{"ToRGB": ["00000000"] * n}]}]}
        for name in ["python", *PROGRAMS]:
            ok, _, err = codec(name).encode(json.dumps(doc))
            assert not ok and err.startswith("bad-model at /chunks/0/records/0/ToRGB: ") and said in err, (name, err)


def test_schema_plan_prints_the_plan_as_json_and_as_text(schema: Schema) -> None:
    done = ob3d_cli("schema", "plan", "--json")
    assert done.returncode == 0, done.stderr
    data = json.loads(done.stdout)
    assert data["plan_version"] == PLAN_VERSION == 1
    assert data == json.loads(json.dumps(plan_data(schema)))
    text = ob3d_cli("schema", "plan").stdout.splitlines()
    assert text[0] == f"OB3D {schema.info.version}: FORM OB3D, plan version 1"
    heads = [line for line in text if not line.startswith(" ")][1:]
    assert len(heads) == len(schema.chunks) + len(schema.tags)
    assert "tag PRIM_SurfBasis 0x00031000 (8 bytes)" in heads
    num = source_type(schema, "TRGB", "NumColours")
    size = {"UWORD": 2, "ULONG": 4}[num]  # IFF's widths (R1)
    at = text.index(f"chunk TRGB (counted, ULONG count; a record of {size} bytes at least)")
    steps = f"count-of ToRGB; check-multiple 3 ToRGB; check-max {num} too-long ToRGB; write-int {num}"
    assert text[at + 3] == "    encode: " + steps


def test_schema_plan_of_a_bad_schema_says_where_in_one_line_each(tmp_path: Path) -> None:
    bad = REPO / "schema" / "invalid" / "bad-count-operator.yaml"
    done = ob3d_cli("schema", "plan", str(bad))
    assert done.returncode == 1 and done.stdout == ""
    assert done.stderr.splitlines()[-1].endswith("bad-count-operator.yaml: 1 problem(s)")
    missing = ob3d_cli("schema", "plan", str(tmp_path / "none.yaml"))
    assert missing.returncode == 2 and len(missing.stderr.splitlines()) == 1 and "Traceback" not in missing.stderr


def _ir_names() -> set[str]:
    """The classes of the IR a renderer matches on: the field plans and sizes, and the lowered steps."""
    import inspect

    from ob3dgen.ir import ops, plan

    return {name for module in (plan, ops) for name, obj in vars(module).items()
            if inspect.isclass(obj) and obj.__module__ == module.__name__}  # fmt: skip


def test_every_match_on_the_ir_ends_in_assert_never() -> None:
    """Issue 34: a new kind of field is one IR case plus one render case per
    target, and mypy names every match that misses it, because each match on a
    plan, a size or a step ends in ``assert_never`` of what it matched; a
    ``case _:`` that returns would take the new kind silently."""
    import ast

    names = _ir_names()
    assert {"ArrayPlan", "TextPlan", "Fixed", "FromState", "ReadInts", "CheckMax"} <= names
    unchecked = []
    for path in sorted((REPO / "generator" / "ob3dgen").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if not isinstance(node, ast.Match):
                continue
            used = {n.id for c in node.cases for n in ast.walk(c.pattern) if isinstance(n, ast.Name)}
            if not used & names:
                continue  # a match on something else (a string, a schema node)
            last = node.cases[-1]
            # `case x:` or `case _:`, unguarded, whose body is assert_never of what was matched
            ends = (isinstance(last.pattern, ast.MatchAs) and last.pattern.pattern is None and last.guard is None
                    and ast.unparse(last.body[-1]).startswith("assert_never("))  # fmt: skip
            if not ends:
                unchecked.append(f"{path.relative_to(REPO)}:{node.lineno}")
    assert not unchecked, unchecked
