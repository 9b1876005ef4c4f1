"""The schema against tables typed in from the spec, and the loader's checks."""

from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path
from typing import Any

import pytest
from conftest import REPO, SHARED, requires_shared
from ob3d_conformance import spec_tables
from ob3dgen.schema.loader import SchemaError, load_schema
from ob3dgen.schema.model import Schema

INVALID = sorted((REPO / "schema" / "invalid").glob("*.yaml"))


def as_the_source_says(got: dict[str, Any], table: dict[str, Any], schema: Schema) -> None:
    """``got`` (from the schema) against ``table`` (typed from the source text):
    equal for the source's own revision; for a later one, the same wherever
    both name an item, what the revision adds being its own."""
    if schema.info.revision == spec_tables.REVISION:
        assert got == table
    else:
        assert {k: v for k, v in got.items() if k in table} == {k: v for k, v in table.items() if k in got}


def test_every_tag_has_the_value_the_spec_prints(schema: Schema) -> None:
    as_the_source_says({t.name: t.value for t in schema.tags}, spec_tables.TAGS, schema)


def test_the_chunk_ids_are_the_specs(schema: Schema) -> None:
    names = [c.name for c in schema.chunks]
    if schema.info.revision == spec_tables.REVISION:
        assert names == spec_tables.CHUNKS
    else:  # the source's chunks a revision keeps stay in the source's order
        assert [n for n in names if n in spec_tables.CHUNKS] == [c for c in spec_tables.CHUNKS if c in names]


def test_every_enum_and_flag_value(schema: Schema) -> None:
    got = {e.name: {v.name: v.value for v in e.values} for e in schema.enums}
    if schema.info.revision == spec_tables.REVISION:
        assert got == spec_tables.ENUMS
    for name, members in spec_tables.ENUMS.items():  # a revision may add members: the source's keep their values
        if name in got:
            as_the_source_says(got[name], members, schema)
    for name, ranges in spec_tables.RESERVED.items():
        assert [(r.start, r.end) for r in schema.enum(name).reserved] == ranges


@pytest.mark.parametrize("tag", sorted(spec_tables.LAYOUTS))
def test_tag_layouts_with_every_kind_of_size_rule(schema: Schema, tag: str) -> None:
    got = []
    for f in schema.tag(tag).fields:
        count = "1" if f.count is None else f.count.source
        got.append((f.type.name, count))
    assert got == spec_tables.LAYOUTS[tag]


def test_float_kinds_follow_r6(schema: Schema) -> None:
    kinds = {k.name: [v.name for v in k.variants] for k in schema.float_kinds}
    as_the_source_says(kinds, spec_tables.FLOAT_KINDS, schema)
    assert all(k.default.name == "IEEESINGLE" for k in schema.float_kinds if k.name in spec_tables.FLOAT_KINDS)
    as_the_source_says({k.name: k.divisor for k in schema.float_kinds}, spec_tables.DIVISORS, schema)
    as_the_source_says({v.name: v.size for v in schema.float_variants}, spec_tables.VARIANT_SIZES, schema)


def test_pref_defaults_follow_r6(schema: Schema) -> None:
    defaults = {v.name: v.default for v in schema.pref.variables if v.float_kind is None}
    as_the_source_says(defaults, spec_tables.PREF_DEFAULTS, schema)


def test_context_rules_of_r18(schema: Schema) -> None:
    cols = [t.name for t in schema.tags if any(f.count and "cols" in f.count.state for f in t.fields)]
    assert sorted(cols) == sorted(
        [
            "ATTR_Diffuse",
            "ATTR_Reflect",
            "ATTR_Transmit",
            "ATTR_Ambient",
            "ATTR_Illumin",
            "ATTR_IndexRefract",
            "ATTR_HighlightColour",
            "ATTR_Fog",
            "ATTR_DepthCue",
            "ATTR_EnvironIllumin",
        ]
    )
    size = [t.name for t in schema.tags if any(f.count and "size" in f.count.state for f in t.fields)]
    assert sorted(size) == sorted(["TXTR_BoundingBox", "TXTR_Center", "TXTR_Checker", "TXTR_Gradient", "TXTR_Brick"])
    assert schema.state_var("cols").default == 3 and schema.state_var("size").default == 3
    assert schema.state_var("prim_numpts").missing == "count-mismatch"


def test_r13_lengths_are_derived_not_stored(schema: Schema) -> None:
    name = schema.tag("OB3D_Name")
    assert [f.name for f in name.model_fields] == ["name"]
    assert name.fields[0].length_of == "name"
    pref = schema.chunk("PREF")
    assert [f.name for f in pref.model_fields] == ["Prefs"]
    assert pref.record[0].lines_of == "Prefs"
    trgb = schema.chunk("TRGB")
    assert trgb.record[0].length_of == "ToRGB" and trgb.record[0].length_factor == 3


def test_every_tag_has_a_doc_and_every_wire_resolution_is_attached(schema: Schema) -> None:
    assert all(t.doc.strip() for t in schema.tags)
    text = (REPO / "schema" / "ob3d.yaml").read_text()
    # every item's errata list, anywhere in the file (chunks, fields, kinds...)
    attached = set(re.findall(r"R\d+a?", " ".join(re.findall(r"errata: \[([^\]]*)\]", text))))
    wire = spec_tables.WIRE_RESOLUTIONS
    assert set(wire) <= attached
    every = wire + spec_tables.MEANING_RESOLUTIONS
    assert set(every) <= {e.id for e in schema.errata}


@requires_shared
def test_the_typed_resolution_lists_match_resolutions_md() -> None:
    resolutions = (SHARED / "spec" / "RESOLUTIONS.md").read_text()
    assert re.findall(r"\*\*(R\d+a?) \(wire\)", resolutions) == spec_tables.WIRE_RESOLUTIONS
    assert re.findall(r"\*\*(R\d+a?) \(meaning\)", resolutions) == spec_tables.MEANING_RESOLUTIONS


def test_the_schema_version_names_revision_and_errata_level(schema: Schema) -> None:
    assert schema.info.revision >= spec_tables.REVISION  # the loader checks the rest; this is what it follows from
    assert schema.info.version == f"{schema.info.revision}.{schema.info.errata_level}"
    assert schema.info.history[-1].version == schema.info.version
    assert len(schema.errata) == schema.info.errata_level + 1  # R1..R{errata_level} and R4a


def test_error_categories_of_r25(schema: Schema) -> None:
    assert {e.name: e.phase for e in schema.errors} == {
        "truncated": "decode",
        "bad-size": "decode",
        "bad-form": "decode",
        "bad-pref": "decode",
        "unknown-tag": "decode",
        "count-mismatch": "decode",
        "leftover-bytes": "decode",
        "too-large": "decode",
        "bad-model": "encode",
        "io-error": "io",  # R32: not a format error, but every codec reports it alike
    }


def test_the_minimal_schema_is_valid() -> None:
    load_schema(REPO / "tests" / "data" / "minimal_schema.yaml", "minimal")


@pytest.mark.parametrize("path", INVALID, ids=[p.stem for p in INVALID])
def test_each_invalid_schema_fails_with_its_documented_error(path: Path) -> None:
    expect = re.search(r"^# expect: (.*)$", path.read_text(), re.M)
    assert expect, f"{path.name} has no '# expect:' line"
    with pytest.raises(SchemaError) as err:
        load_schema(path, f"schema/invalid/{path.name}")
    assert str(err.value.issues[0]) == expect.group(1)


# the tags of the schema file, counted in its text (each has a `base:`), not by the loader
TAGS_IN_TEXT = len(re.findall(r"^  \w+:\n    base: ", (REPO / "schema" / "ob3d.yaml").read_text(), re.M))


def test_schema_check_cli_exit_codes() -> None:
    ok = subprocess.run(["ob3d", "schema", "check"], capture_output=True, text=True)
    assert ok.returncode == 0 and f"{TAGS_IN_TEXT} tags" in ok.stdout
    bad = subprocess.run(["ob3d", "schema", "check", str(INVALID[0])], capture_output=True, text=True)
    assert bad.returncode == 1
    assert re.match(r"schema/invalid/[\w-]+\.yaml:\d+:\d+: /", bad.stderr)


def test_tags_cli_lists_and_looks_up() -> None:
    listing = json.loads(subprocess.run(["ob3d", "tags", "--json"], capture_output=True, text=True, check=True).stdout)
    assert len(listing) == TAGS_IN_TEXT >= len(spec_tables.TAGS)
    values = {t["name"]: int(t["value"], 16) for t in listing}
    assert all(values[name] == value for name, value in spec_tables.TAGS.items() if name in values)
    by_value = json.loads(
        subprocess.run(["ob3d", "tags", "0x00083020", "--json"], capture_output=True, text=True, check=True).stdout
    )
    assert by_value["name"] == "ATTR_DepthCue" and by_value["size_rule"] == "context: ctx.cols"
    by_name = subprocess.run(["ob3d", "tags", "ATTR_Diffuse"], capture_output=True, text=True, check=True).stdout
    assert by_name.startswith("0x00080001  ATTR_Diffuse")
    missing = subprocess.run(["ob3d", "tags", "0x12345678"], capture_output=True, text=True)
    assert missing.returncode == 1


def test_independent_mistakes_are_all_reported_in_one_run_with_the_near_name(tmp_path: Path) -> None:
    """Three mistakes took three rounds; each now comes with a "did you mean"."""
    text = (REPO / "tests" / "data" / "minimal_schema.yaml").read_text()
    for old, new in (
        ("{name: cols, type: UWORD}", "{name: cols, type: UWROD}"),
        ("tags: [X_Size, X_Colour]", "tags: [X_Size, X_Color]"),
        ("count: ctx.cols}", "count: ctx.colz}"),
    ):
        assert old in text
        text = text.replace(old, new)
    broken = tmp_path / "three.yaml"
    broken.write_text(text)
    with pytest.raises(SchemaError) as err:
        load_schema(broken, "three.yaml")
    messages = [i.message for i in err.value.issues]
    assert messages == [
        "type 'UWROD' is neither an integer type, a float kind nor 'tags' (did you mean 'UWORD'?)",
        "state variable ctx.colz is not declared under /state (did you mean 'ctx.cols'?)",
        "tag 'X_Color' is not defined under /tags (did you mean 'X_Colour'?)",
    ]


def test_every_tag_carries_its_declaration_line_as_the_source_prints_it(schema: Schema) -> None:
    """Each tag's `source` starts with its name and its offset from its base (R15;
    the one the source misprints is amended by R16), and, where the source text the
    schema cites is beside the checkout, is a run of its words.  A tag or chunk
    without one is one a later revision than the source's added."""
    cited = [t for t in schema.tags if t.source is not None or t.name in spec_tables.TAGS]
    chunks = [c for c in schema.chunks if c.source is not None or c.name in spec_tables.CHUNKS]
    if schema.info.revision == spec_tables.REVISION:
        assert len(cited) == len(schema.tags) and len(chunks) == len(schema.chunks)
    for t in cited:
        assert t.source is not None and t.source.split()[0] == t.name, t.name
        assert t.source.split()[1] == str(t.offset) or "R16" in t.errata, t.name
    spec = SHARED / "spec" / str(schema.info.source)
    if not spec.exists():
        pytest.skip(f"../shared/spec/{schema.info.source} is not beside the checkout")
    words = " ".join(spec.read_text(encoding="utf-8").split())
    for t in cited:
        assert t.source is not None and " ".join(t.source.split()) in words, t.name
    # and each chunk its structure, comments and all (regression: stripped, with {...} cuts)
    for c in chunks:
        assert c.source is not None and c.source.startswith(f"struct {c.name}struct {{"), c.name
        assert " ".join(c.source.split()) in words and "{...}" not in c.source, c.name
    # R16: PRIM_SurfBasis is printed at offset 5, and the page can show it
    assert schema.tag("PRIM_SurfBasis").source.startswith("PRIM_SurfBasis 5 ")  # type: ignore[union-attr]
