"""The message catalog (generator/ob3dgen/catalog/messages.yaml): each decode message
is declared once and rendered into every target, which call it rather than
spell it; docs/messages.md is made from it."""

from __future__ import annotations

import re

import pytest
from conftest import REPO
from ob3dgen import targets
from ob3dgen.catalog import catalog
from ob3dgen.codegen.naming import lower_camel
from ob3dgen.schema.loader import load_schema
from ob3dgen.targets.c.messages import c_header
from ob3dgen.targets.python.messages import python_module
from ob3dgen.targets.rust.messages import rust_module

GEN = REPO / "generator" / "ob3dgen"
# Where a target's own code lives: its folder, targets/<name>/ (but for
# messages.py, which renders the catalog, so spells it by design).
SOURCES = [p for t in targets.TARGETS for p in (GEN / "targets" / t.name).rglob("*") if p.name != "messages.py"]
# The generated unit tests pin the words the codec gives, as tests may (each
# target's record names its test templates).
TEST_TEMPLATES = {name for t in targets.TARGETS for name in t.test_templates}
CALLS = {t.name: t.catalog_call for t in targets.TARGETS}


def call_pattern(target: str, m: catalog.Message) -> str:
    return CALLS[target].format(id=m.ident, ID=m.ident.upper(), camel=lower_camel(m.ident))


def literal_runs(text: str) -> list[str]:
    """The words of a message between its parameters, long enough to be its own."""
    return [run for run in re.split(r"\{[A-Za-z_]+\}", text) if len(run.strip()) >= 14]


def test_no_target_spells_a_cataloged_message() -> None:
    schema = load_schema(REPO / "schema" / "ob3d.yaml", "ob3d.yaml")
    offenders = []
    for path in SOURCES:
        if not path.is_file():
            continue
        if path.name in TEST_TEMPLATES:
            continue
        # doc comments show an error line as a user sees it
        lines = path.read_text(encoding="utf-8", errors="replace").splitlines()
        text = "\n".join(line for line in lines if not line.lstrip().startswith(("///", "//!")))
        for m in catalog.messages():
            for run in literal_runs(m.text) + literal_runs(m.filled(schema)):
                if run in text:
                    offenders.append(f"{path.relative_to(REPO)}: {m.id}: {run!r}")
        for p in catalog.phrases():  # short ones too: a phrase is always a whole literal
            literal = '"' + p.text.replace("\\", "\\\\") + '"'
            if literal in text:
                offenders.append(f"{path.relative_to(REPO)}: phrase {p.id}: {literal}")
    assert offenders == []


@pytest.mark.parametrize("target", list(CALLS))
def test_every_target_calls_every_message_of_the_catalog(target: str) -> None:
    """A target that wrote its own words for one of them would fail the test above
    or, bypassing the message, this one.  The calls are looked for in the
    target's folder (emitter, templates and runtime), since a schema may need only some
    (OB3D has no parallel arrays)."""
    files = [p for p in (GEN / "targets" / target).rglob("*") if p.name != "messages.py"]
    code = "\n".join(p.read_text(encoding="utf-8", errors="replace") for p in files if p.is_file())
    missing = [
        m.id
        for m in catalog.messages()
        if catalog.meets(m, target) and not re.search(call_pattern(target, m), code)
    ]
    assert missing == []
    prefix = targets.target(target).phrase_prefix
    assert [p.id for p in catalog.phrases() if prefix + p.ident.upper() not in code] == []


def test_a_message_met_by_some_targets_names_targets_that_exist() -> None:
    for m in catalog.messages():
        assert set(m.targets) <= set(targets.NAMES), m.id


@pytest.mark.parametrize("target", list(CALLS))
def test_a_message_a_target_does_not_meet_is_not_called_there(target: str) -> None:
    """``targets:`` says who meets a message; a target that calls one it is
    said not to meet means the catalog's list is wrong."""
    files = [p for p in (GEN / "targets" / target).rglob("*") if p.name != "messages.py"]
    code = "\n".join(p.read_text(encoding="utf-8", errors="replace") for p in files if p.is_file())
    wrong = [
        m.id
        for m in catalog.messages()
        if not catalog.meets(m, target) and re.search(call_pattern(target, m), code)
    ]
    assert wrong == []


def test_the_catalog_renders_each_message_alike_in_every_target() -> None:
    """The rendered words, worked out from the catalog text by hand rules:
    Python and Rust keep {name} (hex8 as :08x), C writes printf conversions."""
    schema = load_schema(REPO / "schema" / "ob3d.yaml", "ob3d.yaml")
    py = python_module(schema, "h")
    c = c_header(schema, "h", {e.name: f"E_{e.name}" for e in schema.errors})
    rs = rust_module(schema, "h", {e.name: e.name for e in schema.errors})
    assert 'return "unknown-tag", f"tag 0x{value:08x} in record {record} is not defined by the schema (R17)"' in py
    assert '"tag 0x%08lx in record %llu is not defined by the schema (R17)", (unsigned long)value' in c
    assert 'format!("tag 0x{value:08x} in record {record} is not defined by the schema (R17)")' in rs
    assert 'return "bad-pref", "a second PREF chunk (R4)"' in py  # {PREF_CHUNK} filled in from the schema
    assert 'ob3d_fail(err, E_bad-pref, offset, path, "%s", "a second PREF chunk (R4)")' in c
    # an int parameter is signed in every target; a phrase is a constant
    assert 'f"expected an integer {lo}..{hi}"' in py and "lo: int, hi: int" in py
    assert '"expected an integer %lld..%lld", (long long)lo, (long long)hi' in c
    assert "lo: i64, hi: i64" in rs
    assert 'P_BAD_U_ESCAPE = "a bad \\\\u escape"' in py
    assert '#define OB3D_P_BAD_U_ESCAPE "a bad \\\\u escape"' in c
    assert 'pub(crate) const P_BAD_U_ESCAPE: &str = "a bad \\\\u escape";' in rs


def test_docs_messages_md_is_made_from_the_catalog() -> None:
    schema = load_schema(REPO / "schema" / "ob3d.yaml", "ob3d.yaml")
    assert (REPO / "docs" / "messages.md").read_text(encoding="utf-8") == catalog.markdown(schema)


def test_a_message_whose_params_and_text_disagree_is_refused(tmp_path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    bad = tmp_path / "messages.yaml"
    bad.write_text('messages:\n  x:\n    category: truncated\n    text: "{a} and {b}"\n    params: {a: count}\n')
    monkeypatch.setattr(catalog, "CATALOG", bad)
    catalog.messages.cache_clear()
    try:
        with pytest.raises(ValueError, match="the text names"):
            catalog.messages()
    finally:
        catalog.messages.cache_clear()
        catalog.phrases.cache_clear()


def test_no_message_parameter_is_a_keyword_of_a_target_language() -> None:
    """A parameter is an argument name in every target's rendering of its message; the
    catalog checked this itself by importing the target registry, which made an import
    cycle (catalog -> targets -> common -> catalog). The catalog is the toolkit's own
    data, so the check is a test, over every registered target's keywords."""
    from ob3dgen.catalog.catalog import messages
    from ob3dgen.targets import ALL_KEYWORDS

    assert {"match", "fn", "def", "int", "const"} <= ALL_KEYWORDS  # each language's words are there
    clashes = {m.id: sorted({p for p, _ in m.params} & ALL_KEYWORDS) for m in messages()}
    assert not {mid: c for mid, c in clashes.items() if c}
