"""Streaming decode and encode in every codec: the same records and text as
whole-document decode on the whole corpus, the same errors, any stream,
records larger than the window, memory independent of size, and writers that
reproduce every valid file with sizes patched or declared."""

from __future__ import annotations

import io
import json
import os
import subprocess
import sys
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

import ob3d
import pytest
from conftest import REPO
from ob3d_conformance import corpus
from ob3d_conformance.suite import close, our_codecs
from ob3dgen.targets import BUILT, NAMES
from ob3dtools.bench import workloads
from ob3dtools.codecs import PROGRAMS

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


def _python_stream_count_and_peak_kib(path: Path) -> tuple[int, int]:
    """Items of ob3d.stream(path), and the peak memory of a fresh process that streamed them."""
    probe = ("import ob3d, sys\n"
             "n = sum(1 for _ in ob3d.stream(sys.argv[1]))\n"
             "peak = [int(l.split()[1]) for l in open('/proc/self/status') if l.startswith('VmHWM:')][0]\n"
             "print(n, peak)\n")
    out = subprocess.run([sys.executable, "-c", probe, str(path)], capture_output=True, text=True, check=True).stdout
    events, peak_kib = (int(x) for x in out.split())
    return events, peak_kib


def test_streaming_a_68_mb_mesh_stays_within_64_mib() -> None:
    path = workloads.write(REPO / "build" / "bench", "mesh-1000000.ob3d", workloads.mesh(1_000_000))
    events, peak_kib = _python_stream_count_and_peak_kib(path)
    assert events == 3_000_005  # PREF, HIER, VERT and PRIM chunks, 1M vertices and 2M triangles
    assert peak_kib < 64 * 1024


# ---------------------------------------------------------------- every codec's streaming CLI

CLI_CODECS = BUILT


def _cli(codec: str, *args: str, stdin: bytes | None = None) -> subprocess.CompletedProcess[bytes]:
    return subprocess.run([str(PROGRAMS[codec]), *args], input=stdin, capture_output=True)


def _each(check: Callable[[corpus.Entry], None], entries: list[corpus.Entry]) -> None:
    """Run a check per entry, a few processes at a time (each starts a program; a
    program on a runtime, as Node is, takes 0.2 s just to start)."""
    with ThreadPoolExecutor(max_workers=2 * (os.cpu_count() or 1)) as pool:
        list(pool.map(check, entries))


@pytest.mark.parametrize("codec", CLI_CODECS)
def test_the_stream_command_writes_the_decode_text_on_the_whole_corpus(codec: str) -> None:
    def check(e: corpus.Entry) -> None:
        # a valid file's decode text is the corpus's JSON; only a refused file needs decode run
        # for its error line (a process less per file: 300 of them for each codec)
        if e.kind == "valid":
            want = (0, e.json_path.read_bytes(), b"")
        else:
            whole = _cli(codec, "decode", str(e.input_path))
            want = (whole.returncode, whole.stdout, whole.stderr)
            assert whole.returncode != 0, e.name
        from_file = _cli(codec, "stream", str(e.input_path))
        from_pipe = _cli(codec, "stream", "-", stdin=e.input_path.read_bytes())  # spooled: a pipe cannot seek
        for streamed in (from_file, from_pipe):
            assert (streamed.returncode, streamed.stdout, streamed.stderr) == want, e.name

    _each(check, [e for e in ENTRIES if e.kind in ("valid", "invalid")])


@pytest.mark.parametrize("codec", CLI_CODECS)
def test_restreaming_reproduces_every_valid_file_patched_or_declared(codec: str, tmp_path: Path) -> None:
    def check(e: corpus.Entry) -> None:
        out = tmp_path / f"{e.name}.ob3d"
        patched = _cli(codec, "restream", str(e.input_path), str(out))
        assert patched.returncode == 0, (e.name, patched.stderr)
        assert out.read_bytes() == e.input_path.read_bytes(), e.name
        # standard output into a pipe cannot seek: the writer is given the sizes the input declares
        declared = subprocess.run(f"{PROGRAMS[codec]} restream {e.input_path} - | cat", shell=True,
                                  capture_output=True)
        assert declared.stdout == e.input_path.read_bytes(), (e.name, declared.stderr)

    _each(check, [e for e in ENTRIES if e.kind == "valid"])


# ---------------------------------------------------------------- records larger than the window


def _large_records() -> bytes:
    """Records and chunks far larger than a streaming window (256 KiB), among small ones."""
    from ob3d import model as m

    points = m.PrimChunk([m.PrimRecord([m.PrimPoints([1, 2, 3])]),
                          m.PrimRecord([m.PrimPoints(list(range(300_000)))]),
                          m.PrimRecord([m.PrimPoints([4, 5, 6])])])
    macro = m.MacrChunk([m.MacrRecord("small", "x\n"), m.MacrRecord("large", ("x" * 9 + "\n") * 60_000)])
    doc = ob3d.Document([m.PrefChunk("COORFLOAT=IEEESINGLE\n"), points, ob3d.RawChunk("XTRA", bytes(700_001)),
                         macro])
    return ob3d.encode(doc)


def _breakages(data: bytes) -> list[bytes]:
    """Cuts and bad counts inside the large records, with the sizes fixed so the framing still holds."""
    import struct

    out = []
    prim_at = data.index(b"PRIM")
    big_count_at = prim_at + 8 + 4 + 24 + 8  # count, the first record (24 bytes), numtags and the tag ID
    for value in (300_001, 400_000, 0xFFFFFFFF, 299_999):
        broken = bytearray(data)
        struct.pack_into(">I", broken, big_count_at, value)
        out.append(bytes(broken))
    macr_at = data.index(b"MACR")
    for cut in (1, 1000, 200_000, 500_000):
        # shorten the MACR chunk (the last one) from its end, and its FORM and chunk sizes with it
        broken = bytearray(data[: len(data) - cut])
        struct.pack_into(">I", broken, 4, len(broken) - 8)
        struct.pack_into(">I", broken, macr_at + 4, len(broken) - macr_at - 8)
        out.append(bytes(broken))
    return out


def test_large_records_stream_as_they_decode_in_every_codec() -> None:
    data = _large_records()
    assert len(data) > 2_500_000
    codecs = our_codecs(NAMES)
    try:
        for case in [data, *_breakages(data)]:
            answers = {}
            for name, codec in codecs.all():
                whole = codec.request("decode", case)
                streamed = codec.request("stream", case)
                assert (streamed.status, streamed.payload) == (whole.status, whole.payload), (name, streamed.text[:200])
                answers[name] = (whole.status, whole.payload)
            assert len(set(answers.values())) == 1, {n: a[1][:120] for n, a in answers.items()}
        assert codecs.members["c"].request("decode", data).status == "ok"
    finally:
        close(codecs)


# ---------------------------------------------------------------- memory


@pytest.mark.parametrize("codec", CLI_CODECS)
def test_streaming_the_68_mb_mesh_stays_within_64_mib_in_c_and_rust(codec: str) -> None:
    path = workloads.write(REPO / "build" / "bench", "mesh-1000000.ob3d", workloads.mesh(1_000_000))
    done = _cli(codec, "bench", str(path), "stream", "1")
    assert done.returncode == 0, done.stderr
    peak = json.loads(done.stdout)["peak_rss_mib"]
    whole = json.loads(_cli(codec, "bench", str(path), "decode", "1").stdout)["peak_rss_mib"]
    assert peak < 64 and whole > 4 * peak  # the whole document needs far more: the bound is the stream's


@pytest.mark.skipif(
    os.environ.get("OB3D_LONG_TESTS") != "1",
    reason="three minutes on this machine: a documented command (docs/performance.md), not CI; "
    "the 68 MB tests above hold the same bound in CI",
)
def test_streaming_the_680_mb_mesh_stays_within_64_mib_in_every_codec() -> None:
    """The 10M-vertex file, written piece by piece; the peak must not grow with the file."""
    path = workloads.write_mesh(REPO / "build" / "bench", 10_000_000)
    assert path.stat().st_size == 680_000_106
    peaks = {}
    for codec in CLI_CODECS:
        done = _cli(codec, "bench", str(path), "stream", "0")
        assert done.returncode == 0, done.stderr
        peaks[codec] = json.loads(done.stdout)["peak_rss_mib"]
    events, peak_kib = _python_stream_count_and_peak_kib(path)
    assert events == 30_000_005  # PREF, HIER, VERT and PRIM chunks, 10M vertices and 20M triangles
    peaks["python"] = peak_kib / 1024
    assert all(peak < 64 for peak in peaks.values()), peaks


# ---------------------------------------------------------------- the Python writer


class _Pipe(io.RawIOBase):
    """A destination that cannot seek."""

    def __init__(self) -> None:
        self.data = bytearray()

    def writable(self) -> bool:
        return True

    def write(self, b: Any) -> int:
        self.data += b
        return len(b)


@pytest.mark.parametrize("entry", [e for e in ENTRIES if e.kind == "valid"], ids=lambda e: e.name)
def test_the_python_writer_reproduces_every_valid_file(entry: corpus.Entry) -> None:
    seekable = io.BytesIO()
    ob3d.copy(entry.input_path, seekable)  # sizes patched
    assert seekable.getvalue() == entry.input_path.read_bytes()
    pipe = _Pipe()
    ob3d.copy(entry.input_path, pipe)  # sizes declared from the source's
    assert bytes(pipe.data) == entry.input_path.read_bytes()


def test_the_python_writer_computes_declares_and_checks_sizes() -> None:
    from ob3d import model as m

    rec = m.VertRecord([m.VertPosition([ob3d.IeeeSingle(0x3F800000)] * 3)])
    pref = m.PrefChunk("COORFLOAT=IEEEDOUBLE\n")
    settings = ob3d.settings_of(ob3d.Document([pref]))
    assert ob3d.record_size("VERT", rec) == 4 + 4 + 12
    with pytest.raises(ob3d.BadModelError):
        ob3d.record_size("VERT", rec, settings)  # single floats where PREF says double
    assert ob3d.chunk_size(pref) == 2 + 4 + len("COORFLOAT=IEEEDOUBLE\n")
    # a pipe: the FORM size is needed at once, the chunk's count and size at begin
    with pytest.raises(ob3d.BadModelError):
        ob3d.Writer(_Pipe())
    w = ob3d.Writer(_Pipe(), 36)
    with pytest.raises(ob3d.BadModelError):
        w.begin("VERT")
    w.begin("VERT", 1, 28)
    w.record(rec)
    with pytest.raises(ob3d.BadModelError, match="more records than the 1 declared"):
        w.record(rec)
    with pytest.raises(ob3d.BadModelError, match="24 bytes written, 28 declared"):
        w.end()
    # PREF after other chunks must agree with the settings they were written with
    w = ob3d.Writer(io.BytesIO())
    w.begin("VERT")
    w.record(rec)
    w.end()
    with pytest.raises(ob3d.BadModelError, match="PREF's settings differ"):
        w.chunk(pref)
    w = ob3d.Writer(io.BytesIO())
    with pytest.raises(ob3d.BadModelError, match="not a chunk of records"):
        w.begin("PREF")
    with pytest.raises(ob3d.BadModelError, match="PrimRecord belongs"):
        w.begin("PRIM")
        w.record(rec)


def test_the_bench_measures_streaming_and_restreaming_end_to_end(tmp_path: Path) -> None:
    done = subprocess.run(
        ["ob3d", "bench", "--sizes", "1000", "--rich", "10", "--stream-sizes", "3000", "--repeat", "1",
         *[a for n in NAMES for a in ("--codec", n)], "--out", str(tmp_path)],
        capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    results = json.loads((tmp_path / "results.json").read_text())
    rows = {(r["workload"], r["codec"], r["op"]) for r in results}
    for codec in NAMES:
        assert {("mesh-3000", codec, "stream"), ("mesh-3000", codec, "restream")} <= rows
        assert {("mesh-1000", codec, "decode"), ("mesh-1000", codec, "encode")} <= rows
    assert ("mesh-1000", "floor", "decode") in rows
    assert all(r["bytes"] > 0 and len(r["times"]) == 1 and r["peak_rss_mib"] > 0 for r in results)
    assert "| mesh-3000 | rust | restream |" in (tmp_path / "results.md").read_text()
    assert (tmp_path / "throughput.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"  # the setup installs matplotlib
    assert not list((REPO / "build" / "bench").glob("*.copy"))  # restream copies are checked and removed


@pytest.mark.parametrize("codec", NAMES)
def test_the_ob3d_cli_streams_and_copies_with_every_codec(codec: str, tmp_path: Path) -> None:
    valid = next(e for e in ENTRIES if e.name == "pref-after-vert")  # PREF last: settings come from the walk
    done = subprocess.run(["ob3d", "decode", "--stream", "--codec", codec, str(valid.input_path)], capture_output=True)
    assert done.returncode == 0 and done.stdout == valid.json_path.read_bytes(), done.stderr
    out = tmp_path / "copy.ob3d"
    done = subprocess.run(["ob3d", "copy", "--codec", codec, str(valid.input_path), str(out)], capture_output=True)
    assert done.returncode == 0 and out.read_bytes() == valid.input_path.read_bytes(), done.stderr
    piped = subprocess.run(f"ob3d copy --codec {codec} {valid.input_path} - | cat", shell=True, capture_output=True)
    assert piped.stdout == valid.input_path.read_bytes(), piped.stderr
    bomb = next(e for e in ENTRIES if e.name == "count-bomb")
    done = subprocess.run(["ob3d", "decode", "--stream", "--codec", codec, str(bomb.input_path)], capture_output=True,
                          text=True)
    assert done.returncode == 1 and done.stdout == ""
    assert done.stderr.startswith("too-large at offset 24: NumVERTs 4294967295 needs at least 17179869180 bytes")
