"""Streaming decode (Python): the same records as whole-document decode on the
whole corpus, the same errors, any stream, and memory independent of size."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import ob3d
import pytest
from conftest import REPO
from ob3d_conformance import corpus
from ob3dgen.bench import workloads

ENTRIES = corpus.load()


def _by_chunk(events: list[ob3d.StreamChunk | ob3d.StreamRecord]) -> dict[int, list[object]]:
    out: dict[int, list[object]] = {}
    for ev in events:
        if isinstance(ev, ob3d.StreamRecord):
            out.setdefault(ev.chunk_index, []).append(ev.record)
    return out


@pytest.mark.parametrize("entry", [e for e in ENTRIES if e.kind == "valid"], ids=lambda e: e.name)
def test_streaming_gives_the_records_of_whole_document_decode(entry: corpus.Entry) -> None:
    doc = ob3d.decode(entry.input_path.read_bytes())
    events = list(ob3d.stream(entry.input_path))
    chunks = [ev for ev in events if isinstance(ev, ob3d.StreamChunk)]
    records = _by_chunk(events)
    assert [c.index for c in chunks] == list(range(len(doc.chunks)))
    for ev in chunks:
        whole = doc.chunks[ev.index]
        if ev.value is None:
            assert records.get(ev.index, []) == whole.records  # type: ignore[union-attr]
            assert ev.records == len(whole.records)  # type: ignore[union-attr]
        else:
            assert ev.value == whole


@pytest.mark.parametrize("entry", [e for e in ENTRIES if e.kind == "invalid"], ids=lambda e: e.name)
def test_streaming_meets_the_same_first_error(entry: corpus.Entry) -> None:
    with pytest.raises(ob3d.Ob3dError) as whole:
        ob3d.decode(entry.input_path.read_bytes())
    with pytest.raises(ob3d.Ob3dError) as streamed:
        for _ in ob3d.stream(entry.input_path):
            pass
    assert (streamed.value.category, streamed.value.offset) == (whole.value.category, whole.value.offset)


def test_streaming_reads_a_pipe_too(tmp_path: Path) -> None:
    entry = next(e for e in ENTRIES if e.name == "scene")
    probe = "import ob3d, sys; print(sum(1 for _ in ob3d.stream(sys.stdin.buffer)))"
    done = subprocess.run([sys.executable, "-c", probe], input=entry.input_path.read_bytes(), capture_output=True,
                          check=True)
    expected = sum(1 for _ in ob3d.stream(entry.input_path))
    assert int(done.stdout) == expected


def test_streaming_a_68_mb_mesh_stays_within_64_mib() -> None:
    path = workloads.write(REPO / "build" / "bench", "mesh-1000000.ob3d", workloads.mesh(1_000_000))
    probe = ("import ob3d, sys\n"
             "n = sum(1 for _ in ob3d.stream(sys.argv[1]))\n"
             "peak = [int(l.split()[1]) for l in open('/proc/self/status') if l.startswith('VmHWM:')][0]\n"
             "print(n, peak)\n")
    out = subprocess.run([sys.executable, "-c", probe, str(path)], capture_output=True, text=True, check=True).stdout
    events, peak_kib = (int(x) for x in out.split())
    assert events == 3_000_005  # PREF, HIER, VERT and PRIM chunks, 1M vertices and 2M triangles
    assert peak_kib < 64 * 1024
