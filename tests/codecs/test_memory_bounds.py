"""Memory bounds on pathological files (docs/performance.md, "Memory on
pathological files"): peaks from the kernel's own count, against the file's size."""

from __future__ import annotations

import json
import struct
import subprocess
import sys
from pathlib import Path

from agreement import BUILT, chunk, form, peak_mib
from conftest import REPO
from ob3dgen.schema.loader import load_schema
from ob3dtools.codecs import PROGRAMS

SCHEMA = load_schema(REPO / "schema" / "ob3d.yaml", "schema/ob3d.yaml")

# ---------------------------------------------------------------- 7


def test_python_streaming_memory_does_not_grow_with_the_number_of_chunks(tmp_path: Path) -> None:
    """stream() listed every chunk header first: 2M empty chunks peaked at 342 MB."""
    n = 2_000_000
    path = tmp_path / "many.ob3d"
    path.write_bytes(form(*([b"ZZZZ\0\0\0\0"] * n)))
    count = (
        "import ob3d, sys\n"
        "n = sum(1 for _ in ob3d.stream(sys.argv[1]))\n"
        f"assert n == {n}, n\n"
    )
    python = peak_mib([sys.executable, "-c", count, str(path)])
    baseline = peak_mib([sys.executable, "-c", "import ob3d"])
    assert python - baseline < 40, (python, baseline)  # the file is 16 MB; it was 342 MB over
    # each program against itself on a quarter of the chunks: a runtime with a heap
    # (Node's) starts at 45 MB and keeps garbage a while, so the bound is on growth;
    # keeping the headers or the chunks would grow by hundreds of MB
    quarter = tmp_path / "quarter.ob3d"
    quarter.write_bytes(form(*([b"ZZZZ\0\0\0\0"] * (n // 4))))
    for name in BUILT:
        if name != "python":
            small = peak_mib([str(PROGRAMS[name]), "stream", str(quarter)])
            large = peak_mib([str(PROGRAMS[name]), "stream", str(path)])
            assert large - small < 24, (name, small, large)



# ---------------------------------------------------------------- pathological memory


def test_whole_document_memory_stays_within_the_documented_bound(tmp_path: Path) -> None:
    """docs/performance.md: at most about 75x the file in Python, 10x in C and
    15x in Rust, reached by files of empty 2-byte records (and in Rust of empty
    4-byte records of tags, 56 bytes each); held here with a margin on 1M-record
    files, so that a regression in the per-record cost shows."""
    n = 1_000_000
    path = tmp_path / "empty-records.ob3d"
    # TRGB: a NumColours of 0 each, its record's one field (UWORD in revision 1)
    width = next(f.type.size for f in SCHEMA.chunk("TRGB").record if f.name == "NumColours")
    path.write_bytes(form(chunk(b"TRGB", struct.pack(">I", n) + b"\0" * width * n)))
    mib = path.stat().st_size / (1 << 20)
    baseline = peak_mib([sys.executable, "-c", "import ob3d"])
    decode = "import ob3d, sys\nob3d.decode(open(sys.argv[1], 'rb').read())\n"
    python = peak_mib([sys.executable, "-c", decode, str(path)]) - baseline
    assert python < 90 * mib, (python, mib)
    tagged = tmp_path / "empty-tag-lists.ob3d"
    tagged.write_bytes(form(chunk(b"VERT", struct.pack(">I", n) + b"\0\0\0\0" * n)))  # VERT: ULONG numtags each
    bounds = {"c": 12, "rust": 17}
    for file in (path, tagged):
        mib = file.stat().st_size / (1 << 20)
        for name in BUILT:
            if name in bounds:
                argv = [str(PROGRAMS[name]), "bench", str(file), "decode", "1"]
                out = subprocess.run(argv, capture_output=True, text=True, check=False)
                assert out.returncode == 0, out.stderr
                assert json.loads(out.stdout)["peak_rss_mib"] < bounds[name] * mib + 8, (name, file.name, out.stdout)



def test_whole_document_memory_of_the_mesh_stays_within_four_times_the_file() -> None:
    """Issue 16: Rust's decode of the 68 MB bench mesh peaked at 426 MiB (6.6x),
    one Vec per record and one Box per tag (8M allocations); its model now holds
    a record's one tag and a triangle's points in place (3.5x). C's arena model
    was at 4.1x, padding each triangle's 12 bytes of indices to 16; its small
    integer arrays now come packed from a region of their own (3.97x), and its
    huge pages add the last, partly written one of each region (3.99x). C is
    held under 4.1x: how a machine's kernel backs the arena's pages moves the
    peak by a MiB or two, and the bound is there so that the model does not grow."""
    from ob3dtools.bench import workloads

    path = workloads.write(REPO / "build" / "bench", "mesh-1000000.ob3d", workloads.mesh(1_000_000))
    mib = path.stat().st_size / (1 << 20)
    bounds = {"rust": 4.0, "c": 4.1}
    for name in BUILT:
        if name in bounds:
            argv = [str(PROGRAMS[name]), "bench", str(path), "decode", "1"]
            out = subprocess.run(argv, capture_output=True, text=True, check=False)
            assert out.returncode == 0, out.stderr
            assert json.loads(out.stdout)["peak_rss_mib"] < bounds[name] * mib, (name, out.stdout, mib)
