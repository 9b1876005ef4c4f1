"""The differential sweeps and the cross-codec fuzz harness (issue 18): a
sample of every sweep over every codec in CI, with zero disagreements; the
sweeps' inputs are what they claim; a codec that answers differently is
caught; the fuzz harness runs and finds nothing."""

from __future__ import annotations

import importlib.util
import struct
from collections.abc import Iterator
from pathlib import Path

import pytest
from ob3d_conformance import fuzz, sweeps
from ob3d_conformance.corpus import load
from ob3d_conformance.properties import Codecs
from ob3d_conformance.protocol import Answer, InProcess
from ob3d_conformance.suite import close, our_codecs
from ob3d_conformance.testee import python_handler
from ob3dtools.codecs import NAMES, PROGRAMS

BUILT = tuple(n for n in NAMES if n == "python" or PROGRAMS[n].exists())


@pytest.fixture(scope="module")
def codecs() -> Iterator[Codecs]:
    group = our_codecs(BUILT)
    yield group
    close(group)


def test_a_sample_of_every_sweep_finds_no_disagreement(codecs: Codecs) -> None:
    if len(BUILT) < 2:
        pytest.skip("only one codec is built: run scripts/setup.sh")
    tally = sweeps.sweep(codecs, sweeps.KINDS, sample=23)
    shown = "\n".join(str(d) for d in tally.disagreements[:5])
    assert not tally.disagreements, f"{len(tally.disagreements)} disagreements:\n{shown}"
    # the sample is a real one: every kind, thousands of inputs, each asked of every codec
    assert set(tally.inputs) == set(sweeps.KINDS)
    assert sum(tally.inputs.values()) > 10000, tally.inputs
    assert tally.requests > sum(tally.inputs.values()) * len(BUILT)


def walk(data: bytes) -> list[tuple[bytes, int]]:
    """Chunk IDs and sizes, checking that the sizes tile the FORM exactly."""
    assert data[:4] == b"FORM" and struct.unpack(">I", data[4:8])[0] == len(data) - 8
    out, pos = [], 12
    while pos < len(data):
        size = struct.unpack(">I", data[pos + 4 : pos + 8])[0]
        out.append((data[pos : pos + 4], size))
        pos += 8 + size + (size & 1)
    assert pos == len(data)
    return out


def test_truncations_cut_one_chunk_and_keep_every_size_right() -> None:
    data = next(e for e in load() if e.name == "attr").input_path.read_bytes()
    whole = walk(data)
    cuts = list(sweeps.truncations(data))
    assert len(cuts) == sum(size for _, size in whole)
    for cut in cuts:
        parts = walk(cut)
        assert [i for i, _ in parts] == [i for i, _ in whole]
        shorter = [(a, b) for (_, a), (_, b) in zip(parts, whole, strict=True) if a != b]
        assert len(shorter) == 1 and shorter[0][0] < shorter[0][1]


def test_overwrites_and_edges_change_exactly_what_they_say() -> None:
    data = bytes(range(8))
    over = list(sweeps.overwrites(data))
    assert len(over) == 2 * 8 - 1  # 00 where 00 already is makes no input
    assert all(sum(a != b for a, b in zip(o, data, strict=True)) == 1 for o in over)
    for e in sweeps.edges(data):
        diff = [i for i, (a, b) in enumerate(zip(e, data, strict=True)) if a != b]
        assert diff and diff[-1] - diff[0] < 4


def test_json_variants_include_the_cases_that_broke_before() -> None:
    text = next(e for e in load() if e.name == "hier").json_path.read_text()
    variants = set(sweeps.json_variants(text))
    assert b"[" * 1000 + b"]" * 1000 in variants
    assert b"\xef\xbb\xbf" + text.encode() in variants
    assert any(b'"parent":007' in v for v in variants)
    assert any(v.count(b'"parent":') > text.count('"parent":') for v in variants)  # a doubled key


class OffByOne:
    """A codec like Python's, except that it reports truncations one byte later."""

    def __init__(self) -> None:
        self.inner = InProcess(python_handler())
        self.requests = self.restarts = 0

    def request(self, op: str, payload: bytes) -> Answer:
        a = self.inner.request(op, payload)
        if a.status == "failure" and a.text.startswith("truncated at offset "):
            head, rest = a.text[len("truncated at offset ") :].split(":", 1)
            return Answer("failure", f"truncated at offset {int(head) + 1}:{rest}".encode())
        return a


def test_a_codec_that_answers_differently_is_caught() -> None:
    codecs = Codecs({"python": InProcess(python_handler()), "off-by-one": OffByOne()})
    tally = sweeps.sweep(codecs, ("truncate",), sample=40)
    assert tally.disagreements
    d = tally.disagreements[0]
    assert set(d.answers) == {"python", "off-by-one"} and d.answers["python"] != d.answers["off-by-one"]


@pytest.mark.skipif(importlib.util.find_spec("atheris") is None, reason="atheris (the fuzz extra) is not installed")
def test_the_cross_codec_fuzz_harness_runs_and_finds_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    if len(BUILT) < 2:
        pytest.skip("only one codec is built: run scripts/setup.sh")
    assert fuzz.run(",".join(BUILT), seconds=60, runs=3000, work=tmp_path) == 0
    out = capsys.readouterr().out
    assert "3000 inputs" in out and "0 disagreements" in out, out
    assert len(list((tmp_path / "corpus").iterdir())) > len([e for e in load() if e.kind != "invalid-json"])
