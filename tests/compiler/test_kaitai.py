"""The Kaitai Struct description (generated/kaitai/ob3d.ksy): kaitai-struct-compiler
accepts it, and the Python parser it makes reads every file our codecs read, to
the same values, and refuses every file they refuse, except where the ksy's
documented limits (exports/kaitai UNSAID) say otherwise."""

from __future__ import annotations

import json
import struct
import subprocess
from pathlib import Path
from typing import Any

import pytest
from conftest import REPO
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from ob3d_conformance.strategies import Documents
from ob3dgen.codegen.naming import splitting
from ob3dgen.exports.kaitai import compiler, unsaid
from ob3dgen.exports.kaitai.values import document, same_values
from ob3dgen.schema.model import Schema

KSY = REPO / "generated" / "kaitai" / "ob3d.ksy"
CORPUS = REPO / "conformance" / "corpus"
why = compiler.python_available()
pytestmark = pytest.mark.skipif(why is not None, reason=why or "")

# Valid files the Kaitai parser cannot read as we do, each for a limit UNSAID states.
CANNOT = {
    # R31: the toolkit reads "coorfloat = ieeedouble"; Kaitai's expressions cannot change case or trim
    "pref-case-and-blanks": "PREF: names and values are matched as written",
}


@pytest.fixture(scope="module")
def parser(tmp_path_factory: pytest.TempPathFactory) -> Any:
    module = compiler.load(compiler.python_parser(KSY, tmp_path_factory.mktemp("kaitai")))
    return compiler.root_class(module)


def parse(parser: Any, data: bytes) -> Any:
    return parser.from_bytes(data)


def read(schema: Schema, parser: Any, data: bytes) -> dict[str, Any]:
    with splitting(dict(schema.words)):
        return document(schema, parse(parser, data))


def test_every_valid_corpus_file_reads_to_our_values(schema: Schema, parser: Any) -> None:
    names = sorted(p.stem for p in (CORPUS / "valid").glob("*.ob3d"))
    assert len(names) > 100
    for name in names:
        data = (CORPUS / "valid" / f"{name}.ob3d").read_bytes()
        want = json.loads((CORPUS / "valid" / f"{name}.json").read_text())
        if name in CANNOT:
            assert any(CANNOT[name] in u for u in unsaid(schema)), name
            with pytest.raises(Exception):  # noqa: B017 - Kaitai's own exception classes
                read(schema, parser, data)
            continue
        assert same_values(want, read(schema, parser, data)) is None, name


def test_every_invalid_corpus_file_is_refused(parser: Any) -> None:
    files = sorted((CORPUS / "invalid").glob("*.ob3d"))
    assert len(files) > 30
    accepted = []
    for path in files:
        try:
            parse(parser, path.read_bytes())
        except Exception:  # any of Kaitai's exceptions is a refusal
            continue
        accepted.append(path.stem)
    assert accepted == []


@settings(
    max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow]
)
@given(data=st.data())
def test_generated_documents_read_to_our_values(schema: Schema, parser: Any, data: st.DataObject) -> None:
    import ob3d

    doc = data.draw(Documents(schema).documents())
    encoded = ob3d.encode(ob3d.from_json(json.dumps(doc)))
    want = json.loads(ob3d.to_json(ob3d.decode(encoded)))
    assert same_values(want, read(schema, parser, encoded)) is None


def test_same_values_tells_a_difference_and_where() -> None:
    # independent of the parser: the comparison itself, on hand-made values
    assert same_values({"a": ["3f800000"]}, {"a": [1.0]}) is None
    quieted = struct.unpack(">f", bytes.fromhex("7f800001"))[0]  # what Python's f4 makes of a signalling NaN
    assert same_values({"a": ["7f800001"]}, {"a": [quieted]}) is None
    assert same_values({"a": ["7f800002"]}, {"a": [quieted]}) == "/a/0: '7f800002', their float has bits '7fc00001'"
    assert same_values({"a": ["3f800000"]}, {"a": [2.0]}) == "/a/0: '3f800000', their float has bits '40000000'"
    assert same_values({"a": [1, 2]}, {"a": [1]}) == "/a: 2 items against 1"
    assert same_values({"a": 1}, {"b": 1}) == ": keys ['a'] against ['b']"


@pytest.mark.parametrize("name", ["crate", "kit", "minimal"])
def test_the_other_schemas_descriptions_compile(tmp_path: Path, name: str) -> None:
    from conftest import ob3d_cli

    out = tmp_path / "tree"
    done = ob3d_cli("generate", "--schema", str(REPO / "tests" / "data" / f"{name}_schema.yaml"), "--out", str(out),
                    "--target", "kaitai")  # fmt: skip
    assert done.returncode == 0, done.stderr
    (ksy,) = (out / "kaitai").glob("*.ksy")
    made = compiler.compile_ksy(ksy, "python", tmp_path / "py")
    assert list(made) == [f"{ksy.stem}.py"]


@pytest.mark.skipif(compiler.js_available() is not None, reason=compiler.js_available() or "")
def test_the_javascript_parser_reads_what_we_read_and_refuses_what_we_refuse(tmp_path: Path) -> None:
    # the parser kaitai-struct-compiler makes for JavaScript, run by node: it must
    # read every valid corpus file (but those of CANNOT) and refuse every invalid one
    parser = compiler.js_parser(KSY, tmp_path)
    valid = sorted(p for p in (CORPUS / "valid").glob("*.ob3d") if p.stem not in CANNOT)
    invalid = sorted((CORPUS / "invalid").glob("*.ob3d"))
    done = subprocess.run(compiler.js_command(parser, "parse", *map(str, valid + invalid)),
                          capture_output=True, text=True, check=True)  # fmt: skip
    answers = done.stdout.splitlines()
    assert len(answers) == len(valid) + len(invalid)
    assert [p.stem for p, a in zip(valid, answers, strict=False) if a != "ok"] == []
    assert [p.stem for p, a in zip(invalid, answers[len(valid) :], strict=True) if a == "ok"] == []
