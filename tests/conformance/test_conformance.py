"""The conformance suite itself: the pinned corpus and its coverage, the
runner and its failure lists, the testee protocol, and proof that the
differential properties catch a broken codec."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from conftest import REPO
from ob3d_conformance import corpus
from ob3d_conformance.oracle import Oracle
from ob3d_conformance.properties import Codecs, run
from ob3d_conformance.protocol import Testee
from ob3d_conformance.suite import our_codecs
from ob3dgen.schema.model import Schema
from ob3dtools.codecs import PROGRAMS

ENTRIES = corpus.load()
TOY = REPO / "conformance" / "examples"


def test_the_committed_corpus_is_what_the_builder_makes() -> None:
    done = subprocess.run([sys.executable, "-m", "ob3d_conformance.corpus", "--check"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


def _valid_docs() -> list[dict[str, object]]:
    return [json.loads(e.json_path.read_text()) for e in ENTRIES if e.kind == "valid"]


def test_the_corpus_covers_every_tag_chunk_variant_and_category(schema: Schema) -> None:
    tags, chunks, prefs = set(), set(), []
    for doc in _valid_docs():
        for c in doc["chunks"]:  # type: ignore[attr-defined]
            chunks.add(c["id"])
            if c["id"] == "PREF":
                prefs.append(c["Prefs"])
            for r in c.get("records", [c]):
                tags.update(t["tag"] for t in r.get("tags", []))
    assert {t.name for t in schema.tags} <= tags
    assert {c.name for c in schema.chunks} <= chunks
    assert any("raw" in c for d in _valid_docs() for c in d["chunks"])  # type: ignore[attr-defined]
    for kind in schema.float_kinds:
        for variant in kind.variants:
            if variant.name == kind.default.name:
                continue
            assert any(f"{kind.pref}={variant.name}\n" in p for p in prefs), (kind.name, variant.name)
    categories = {e.category for e in ENTRIES if e.kind != "valid"}
    assert categories == {c.name for c in schema.errors if c.phase != "io"}  # io-error is no property of a file (R32)
    names = {e.name for e in ENTRIES}
    assert {"scene", "odd-offsets", "unknown-chunks", "context-tags-in-other-chunks", "trgb", "spln"} <= names


@pytest.mark.parametrize("entry", [e for e in ENTRIES if e.kind == "valid"], ids=lambda e: e.name)
def test_the_oracle_agrees_with_every_valid_corpus_file(schema: Schema, entry: corpus.Entry) -> None:
    oracle = Oracle(schema)
    expected = json.loads(entry.json_path.read_text())
    assert oracle.decode(entry.input_path.read_bytes()) == expected
    assert oracle.encode(expected) == entry.input_path.read_bytes()


def conformance(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["ob3d", "conformance", *args], capture_output=True, text=True, cwd=REPO)


def test_all_our_codecs_pass_and_the_counts_are_printed() -> None:
    if not all(p.exists() for p in PROGRAMS.values()):
        pytest.skip("the built codecs are not built")
    done = conformance("--codec", "all")
    assert done.returncode == 0, done.stdout[-3000:]
    last = done.stdout.strip().splitlines()[-1]
    passed, failed, skipped = (int(w) for w in last.replace(",", "").split()[::2])
    assert failed == 0 and skipped == 0 and passed > 1400
    for prop in ("roundtrip", "same-bytes", "same-json", "mutations"):
        assert f"Required.Property.{prop}: 300 examples" in done.stdout


def test_the_agreement_catches_a_codec_whose_error_line_differs_by_one_character() -> None:
    """Our codecs must give Python's answers byte for byte (tests/conformance/test_cross_codec.py
    held them to it, and was skipped by a run without a compiled codec; it is now part of
    `ob3d conformance --codec all`). A codec that says one invalid file's error one
    character differently, or reads one mutated file otherwise, fails exactly those checks."""
    from ob3d_conformance.protocol import Answer, InProcess
    from ob3d_conformance.runner import MUTATED, agreement_tests, mutated
    from ob3d_conformance.testee import python_handler

    entries = [e for e in ENTRIES if e.name in ("unknown-tag", "vert", "json-unknown-tag")]
    python, flipped = python_handler(), mutated(entries)  # made from the valid files among them, seeded
    assert len(flipped) == MUTATED and len(set(flipped)) > MUTATED // 2 and flipped == mutated(entries)
    unknown = (corpus.CORPUS / "invalid" / "unknown-tag.ob3d").read_bytes()

    def off_by_one(op: str, data: bytes) -> Answer:
        a = python(op, data)
        if data == unknown and op == "decode":  # "tag 0x000b0003 in record 0 ..." with record 1
            return Answer(a.status, a.payload.replace(b"record 0", b"record 1"))
        if data == flipped[7]:
            return Answer("ok" if a.status == "failure" else "failure", a.payload)
        return a

    fine = {r.name: r.outcome for r in agreement_tests(Codecs({"python": InProcess(python), "twin": InProcess(python)}),
                                                        entries)}  # fmt: skip
    assert set(fine.values()) == {"passed"} and len(fine) == len(entries) + 2, fine
    results = list(agreement_tests(Codecs({"python": InProcess(python), "odd": InProcess(off_by_one)}), entries))
    failed = {r.name: r.detail for r in results if r.outcome == "failed"}
    assert set(failed) == {"Required.Agreement.odd.unknown-tag", "Required.Agreement.odd.mutated"}, failed
    assert "record 1" in failed["Required.Agreement.odd.unknown-tag"], failed


def test_the_toy_reader_passes_with_its_failure_list(tmp_path: Path) -> None:
    reader = f"{sys.executable} {TOY / 'toy_reader.py'} {{file}}"
    done = conformance(
        "--reader", reader, "--failure-list", str(TOY / "toy_reader.failures"), "--junit", str(tmp_path / "junit.xml")
    )
    assert done.returncode == 0, done.stdout[-2000:]
    assert "Required.Decode.coorfloat-ieeesingle" not in (TOY / "toy_reader.failures").read_text()
    junit = (tmp_path / "junit.xml").read_text()
    assert 'classname="Required.Decode" name="coorfloat-ieeesingle"' in junit
    # without the list its gaps show up as failures, with stable names
    bare = conformance("--reader", reader)
    assert bare.returncode == 1
    assert "FAILED Required.Decode.scene:" in bare.stdout
    assert "FAILED Required.Decode.coorfloat-ieeesingle" not in bare.stdout


def test_the_toy_reader_as_a_testee_passes_with_its_failure_list() -> None:
    # written from docs/conformance.md section 5 alone: the framed protocol, D/L/E answered, S and V skipped
    testee = f"{sys.executable} {TOY / 'toy_reader.py'} --testee"
    done = conformance("--testee", testee, "--failure-list", str(TOY / "toy_testee.failures"))
    assert done.returncode == 0, done.stdout[-2000:]
    # what it does read and write passes, properties included (same-findings: it skips V)
    listed = (TOY / "toy_testee.failures").read_text()
    for name in ("Required.Decode.coorfloat-ieeesingle", "Required.Encode.coorfloat-ieeesingle",
                 "Required.Property.same-findings"):
        assert name not in listed
        assert f"FAILED {name}" not in done.stdout
    assert "Required.Property.same-findings: 300 examples" in done.stdout
    # a reader-only failure is reported on the reference's bytes, shown as bytes, not as the testee's refusal
    bare = conformance("--testee", testee)
    assert bare.returncode == 1
    assert "FAILED Required.Property.same-json: python and testee differ on the " in bare.stdout
    assert "FAILED Required.Property.same-bytes: codecs encode differently:\n python: 464f524d" in bare.stdout
    assert " testee: refused: bad-model at /chunks/0: this toy writer writes only VERT and raw chunks" in bare.stdout


def test_a_failure_list_can_only_shrink(tmp_path: Path) -> None:
    reader = f"{sys.executable} {TOY / 'toy_reader.py'} {{file}}"
    listed = (TOY / "toy_reader.failures").read_text()
    stale = tmp_path / "stale.failures"
    stale.write_text(listed + "Required.Decode.coorfloat-ieeesingle\nRequired.Decode.no-such-entry\n")
    done = conformance("--reader", reader, "--failure-list", str(stale))
    assert done.returncode == 1
    assert "Required.Decode.coorfloat-ieeesingle: passes now; remove it from the failure list" in done.stdout
    assert "Required.Decode.no-such-entry: listed in the failure list but no such test ran" in done.stdout


CRASHER = textwrap.dedent("""\
    import struct, sys, os
    inp, out = sys.stdin.buffer, sys.stdout.buffer
    while True:
        head = inp.read(4)
        if len(head) < 4:
            sys.exit(0)
        body = inp.read(struct.unpack("<I", head)[0])
        if body[1:5] != b"FORM":
            os._exit(9)          # crash on anything that is not a FORM
        reply = b"F" + b"bad-form at offset 0: no"
        out.write(struct.pack("<I", len(reply)) + reply)
        out.flush()
    """)


def test_a_crashing_testee_is_restarted_and_the_case_fails(tmp_path: Path) -> None:
    script = tmp_path / "crasher.py"
    script.write_text(CRASHER)
    t = Testee([sys.executable, str(script)], timeout=5)
    assert t.request("decode", b"FORMxxxx").status == "failure"
    assert t.request("decode", b"LIST").status == "crashed"
    assert t.request("decode", b"FORMyyyy").status == "failure"  # restarted
    assert t.restarts == 1
    t.close()


@pytest.mark.parametrize(
    "patch",
    [
        # a size rule: cols defaults to 2 instead of 3 (R18)
        ("codec.py", "self.cols: int = 3", "self.cols: int = 2"),
        # a float variant: UWORDINT read and written as one byte
        ("schema.py", '"UWORDINT": "uint16"', '"UWORDINT": "uint8"'),
        # the streaming writer patches a chunk's record count one too high: whole-file
        # encode and decode are right, so only the restream property can see it
        ("_container.py", "self._patch(at + 8, self._records, self._count_width)",
         "self._patch(at + 8, self._records + 1, self._count_width)"),
    ],
    ids=["size-rule", "float-variant", "restream-count"],
)
def test_the_properties_catch_a_broken_codec(schema: Schema, tmp_path: Path, patch: tuple[str, str, str]) -> None:
    broken = tmp_path / "ob3d"
    shutil.copytree(REPO / "generated" / "python" / "ob3d", broken, ignore=shutil.ignore_patterns("__pycache__"))
    module, old, new = patch
    text = (broken / module).read_text()
    assert old in text
    (broken / module).write_text(text.replace(old, new))
    env = {**os.environ, "PYTHONPATH": f"{tmp_path}{os.pathsep}{os.environ.get('PYTHONPATH', '')}"}
    testee = Testee([sys.executable, "-m", "ob3d_conformance.testee"], env=env)
    reference = our_codecs(("python",)).members["python"]
    try:
        reports = run(
            schema, Codecs({"python": reference, "broken": testee}), examples=300, stop_at_first=True, shrink=False
        )
    finally:
        testee.close()
    failed = [r.name for r in reports if r.failure]
    assert failed, "no property noticed the broken codec"
    if module == "_container.py":
        assert failed == ["restream"], reports
        assert "broken restreams the " in str(reports[-1].failure), reports[-1].failure


# ---------------------------------------------------------------- the suite's verdicts (issue 17)


def _results(handle: object, stream: bool = True) -> dict[str, object]:
    from ob3d_conformance.corpus import load
    from ob3d_conformance.protocol import InProcess
    from ob3d_conformance.runner import corpus_tests

    return {r.name: r for r in corpus_tests(InProcess(handle), load(), True, False, stream=stream)}  # type: ignore[arg-type]


def test_a_reader_that_cannot_run_rejects_nothing() -> None:
    """A missing reader command 'rejected' all 32 invalid files; a rejection is an error line."""
    from ob3d_conformance.protocol import Answer

    results = _results(lambda op, data: Answer("failure", b"/bin/sh: 1: my-reader: not found"))
    rejects = [r for n, r in results.items() if n.startswith("Required.Reject.")]  # type: ignore[union-attr]
    assert rejects and all(r.outcome == "failed" for r in rejects)  # type: ignore[attr-defined]
    assert "not an error line" in rejects[0].detail  # type: ignore[attr-defined]


def test_canonical_names_the_first_difference_and_waits_for_decode() -> None:
    import json as _json

    from ob3d_conformance.corpus import load
    from ob3d_conformance.protocol import Answer

    texts = {e.input_path.read_bytes(): e.json_path.read_text() for e in load() if e.kind == "valid"}

    def spaced(op: str, data: bytes) -> Answer:  # right content, not the canonical layout
        return Answer("ok", _json.dumps(_json.loads(texts[data])).encode()) if data in texts else Answer("skipped", b"")

    results = _results(spaced)
    canon = results["Recommended.Canonical.attr"]
    at = len('{"format":')  # json.dumps puts a space after the first colon; the canonical text does not
    where = f"first differs at character {at} (line 1, column {at + 1})"
    assert canon.outcome == "failed" and where in canon.detail  # type: ignore[attr-defined]
    assert results["Required.Decode.attr"].outcome == "passed"  # type: ignore[attr-defined]

    wrong = _results(lambda op, data: Answer("ok", b'{"format":"OB3D-JSON/1","chunks":[]}\n'))
    assert wrong["Required.Decode.attr"].outcome == "failed"  # type: ignore[attr-defined]
    assert wrong["Recommended.Canonical.attr"].outcome == "skipped"  # type: ignore[attr-defined]


def test_reader_mode_lists_no_streaming_tests() -> None:
    from ob3d_conformance.protocol import Answer

    names = _results(lambda op, data: Answer("failure", b"truncated at offset 0: x"), stream=False)
    assert names and not [n for n in names if ".Stream." in n]


def test_a_failure_list_is_rewritten_as_the_run_finds_it(tmp_path: Path) -> None:
    """`--update-failure-list` (what `ob3d refresh` runs after a revision): the
    list becomes the failing tests, sorted, its leading comment kept; a stale
    entry goes and a missing one comes back."""
    from ob3d_conformance.examplereaders import EXAMPLE_READERS

    reader = next(r for r in EXAMPLE_READERS if r.role == "--reader")
    listed = (TOY / reader.failure_list).read_text()
    header = [line for line in listed.splitlines() if line.startswith("#")]
    names = [line for line in listed.splitlines() if line and not line.startswith("#")]
    stale = tmp_path / "stale.failures"
    stale.write_text("\n".join([*header, *names[1:], "Required.Decode.no-such-entry"]) + "\n")
    argv = reader.argv()
    argv[argv.index("--failure-list") + 1] = str(stale)
    done = conformance(*argv, "--update-failure-list")
    assert done.returncode == 0, done.stdout[-2000:]
    assert done.stdout.splitlines()[-1].endswith(f"{len(names)} expected failures (1 added, 1 removed)")
    assert stale.read_text() == listed  # the committed list is what the run finds, sorted
