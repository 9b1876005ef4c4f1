"""`ob3d bench`: every codec on the same workloads, side by side in one run.

Each measurement runs in a process of its own (so its peak memory, VmHWM,
is that operation's alone) and is timed there by its language's own means:
the C and Rust CLIs' `bench` commands, Python's perf_counter, and the
hand-written C floor.  Figures are medians of REPEAT runs after a warm-up,
quoted as ratios to the floor's decode time measured in the same run.
"""

from __future__ import annotations

import filecmp
import json
import platform
import statistics
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ob3dgen.paths import BUILD_DIR, GENERATED_DIR
from ob3dgen.targets import TARGETS

from ob3dtools.codecs import PROGRAMS

from . import workloads

BENCH_DIR = BUILD_DIR / "bench"
ORACLE_LIMIT = 100_000  # vertices: the interpreted oracle is too slow to wait for beyond
# The peers: parsers a user might pick instead of ours, which only decode.
DECODE_ONLY = ("kaitai", "kaitai-js")
STREAM_CODECS = tuple(t.name for t in TARGETS if "stream" in t.serves)
VIEW_CODECS = tuple(t.name for t in TARGETS if "view" in t.serves)
PYTHON_STREAM_REPEAT_LIMIT = 1_000_000  # vertices: beyond, Python streams once after its warm-up


@dataclass
class Measure:
    codec: str
    workload: str
    op: str
    bytes: int
    times: list[float]
    peak_rss_mib: float

    @property
    def median(self) -> float:
        return statistics.median(self.times)

    @property
    def best(self) -> float:
        return min(self.times)

    @property
    def mb_per_s(self) -> float:
        return self.bytes / 1e6 / self.median

    def as_json(self) -> dict[str, Any]:
        return {
            "codec": self.codec,
            "workload": self.workload,
            "op": self.op,
            "bytes": self.bytes,
            "median_s": self.median,
            "min_s": self.best,
            "times": self.times,
            "peak_rss_mib": self.peak_rss_mib,
        }


def ops_of(codec: str) -> tuple[str, ...]:
    """What the workloads time of a codec: the peers only decode; a codec with a view is timed through it too."""
    if codec in DECODE_ONLY:
        return ("decode",)
    return ("decode", "view", "encode") if codec in VIEW_CODECS else ("decode", "encode")


def peers() -> list[str]:
    """The peers that can run here (the Kaitai parser needs node, its compiler
    and its Python runtime: scripts/setup.sh installs them)."""
    from ob3dgen.exports.kaitai import compiler

    why = compiler.python_available()
    if why:
        print(f"the Kaitai Struct peers are left out: {why}", file=sys.stderr)
        return []
    js = compiler.js_available()
    if js:
        print(f"the Kaitai Struct JavaScript peer is left out: {js}", file=sys.stderr)
    return ["kaitai"] if js else ["kaitai", "kaitai-js"]


def floor_program() -> Path:
    exe = BENCH_DIR / "floor"
    src = Path(__file__).with_name("floor.c")
    if not exe.exists() or exe.stat().st_mtime < src.stat().st_mtime:
        BENCH_DIR.mkdir(parents=True, exist_ok=True)
        subprocess.run(["cc", "-O2", "-o", str(exe), str(src)], check=True)
    return exe


def command(codec: str, path: Path, op: str, repeat: int) -> list[str]:
    if codec == "floor":
        return [str(floor_program()), str(path), str(repeat)]
    if codec in ("python", "python-pure", "oracle", "kaitai"):
        return [sys.executable, "-m", "ob3dtools.bench.pyrun", codec, str(path), op, str(repeat)]
    if codec == "kaitai-js":
        from ob3dgen.exports.kaitai import compiler

        ksy = next((GENERATED_DIR / "kaitai").glob("*.ksy"))
        return compiler.js_command(compiler.js_parser(ksy), "bench", str(path), str(repeat))
    program = PROGRAMS[codec]
    if not program.exists():
        raise FileNotFoundError(f"{program} is not built; run scripts/setup.sh")
    return [str(program), "bench", str(path), op, str(repeat)]


class BenchError(RuntimeError):
    """A codec that did not time its runs: it refused the file, or failed; the message is one line."""


def measure(codec: str, path: Path, op: str, repeat: int, workload: str = "") -> Measure:
    done = subprocess.run(command(codec, path, op, repeat), capture_output=True, text=True, check=False)
    if done.returncode != 0:
        lines = [line for line in done.stderr.splitlines() if line.strip() and not line.startswith("digest ")]
        why = lines[-1] if lines else f"exit status {done.returncode}"
        raise BenchError(f"{codec} {op} of {path}: {why}")
    result = json.loads(done.stdout)
    return Measure(
        codec,
        workload or path.name,
        op,
        path.stat().st_size,
        [float(t) for t in result["times"]],
        float(result["peak_rss_mib"]),
    )


def restream_copy(path: Path) -> Path:
    """Where every codec's ``bench FILE restream`` writes its copy: FILE.copy."""
    return path.with_name(path.name + ".copy")


def measure_restream(codec: str, path: Path, repeat: int, workload: str = "") -> Measure:
    """Streaming decode into the streaming encoder, FILE to FILE.copy, which must reproduce it."""
    out = restream_copy(path)
    try:
        m = measure(codec, path, "restream", repeat, workload)
        if not filecmp.cmp(path, out, shallow=False):
            raise BenchError(f"{codec} restream of {path}: the copy is not the file")
    finally:
        out.unlink(missing_ok=True)
    return m


def workload_files(sizes: list[int], rich_size: int) -> list[tuple[str, Path]]:
    files = [(f"mesh-{n}", workloads.write(BENCH_DIR, f"mesh-{n}.ob3d", workloads.mesh(n))) for n in sizes]
    files.append((f"rich-{rich_size}", workloads.write(BENCH_DIR, f"rich-{rich_size}.ob3d", workloads.rich(rich_size))))
    return files


def run_streaming(codecs: list[str], sizes: list[int], repeat: int) -> list[Measure]:
    """Streaming decode, and decode into the streaming encoder, on mesh files
    written piece by piece (the 10M-vertex one is 680 MB)."""
    results: list[Measure] = []
    for n in sizes:
        path = workloads.write_mesh(BENCH_DIR, n)
        name = f"mesh-{n}"
        for codec in [c for c in codecs if c in STREAM_CODECS]:
            reps = 1 if codec == "python" and n > PYTHON_STREAM_REPEAT_LIMIT else repeat
            results.append(measure(codec, path, "stream", reps, name))
            results.append(measure_restream(codec, path, reps, name))
            for m in results[-2:]:
                print(f"  {name:14} {codec:7} {m.op:8} {m.median:9.4f} s {m.peak_rss_mib:7.1f} MiB", file=sys.stderr)
    return results


def run(codecs: list[str], sizes: list[int], rich_size: int, repeat: int, out: Path,
        stream_sizes: list[int] | None = None) -> list[Measure]:
    results: list[Measure] = []
    for name, path in workload_files(sizes, rich_size):
        n = int(name.split("-")[1])
        if name.startswith("mesh"):
            results.append(measure("floor", path, "decode", repeat, name))
        for codec in codecs:
            if codec == "oracle" and n > ORACLE_LIMIT:
                continue
            if codec == "floor":
                continue  # measured above, once, on the meshes: it decodes nothing else and encodes nothing
            for op in ops_of(codec):
                reps = 1 if codec == "oracle" else repeat
                results.append(measure(codec, path, op, reps, name))
                print(f"  {name:14} {codec:7} {op:7} {results[-1].median:9.4f} s", file=sys.stderr)
    results += run_streaming(codecs, stream_sizes or [], repeat)
    report(results, out)
    return results


def report(results: list[Measure], out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    floors = {m.workload: m.median for m in results if m.codec == "floor"}
    runs = sorted({len(m.times) for m in results})
    lines = [
        f"Measured {time.strftime('%Y-%m-%d')} on {platform.machine()}, {platform.processor() or 'cpu'}; "
        f"medians of {' or '.join(map(str, runs))} runs after a warm-up.",
        "",
        "| workload | codec | op | median s | min s | MB/s | peak MiB | x floor decode |",
        "|---|---|---|---:|---:|---:|---:|---:|",
    ]
    for m in results:
        ratio = f"{m.median / floors[m.workload]:.1f}" if m.workload in floors else "-"
        lines.append(
            f"| {m.workload} | {m.codec} | {m.op} | {m.median:.4f} | {m.best:.4f} | {m.mb_per_s:.1f} | "
            f"{m.peak_rss_mib:.1f} | {ratio} |"
        )
    lines += peer_lines(results)
    (out / "results.md").write_text("\n".join(lines) + "\n")
    (out / "results.json").write_text(json.dumps([m.as_json() for m in results], indent=1) + "\n")
    chart(results, out / "throughput.png")


def peer_lines(results: list[Measure]) -> list[str]:
    """How many times faster than the Kaitai Struct Python parser each codec decodes, per workload."""
    peer = {m.workload: m.median for m in results if m.codec == "kaitai" and m.op == "decode"}
    if not peer:
        return []
    lines = ["", "Decode, times faster than the Kaitai Struct generated Python parser in the same run:", ""]
    lines += ["| workload | codec | x kaitai |", "|---|---|---:|"]
    for m in results:
        if m.op == "decode" and m.workload in peer and m.codec not in ("kaitai", "floor"):
            lines.append(f"| {m.workload} | {m.codec} | {peer[m.workload] / m.median:.1f} |")
    return lines


def chart(results: list[Measure], path: Path) -> None:
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no chart (pip install '.[bench]')", file=sys.stderr)
        return
    decodes = [m for m in results if m.op == "decode" and m.workload.startswith("mesh")]
    workloads_ = sorted({m.workload for m in decodes}, key=lambda w: int(w.split("-")[1]))
    codecs = sorted({m.codec for m in decodes})
    fig, ax = plt.subplots(figsize=(8, 4.5))
    width = 0.8 / max(1, len(codecs))
    for i, codec in enumerate(codecs):
        xs, ys = [], []
        for j, w in enumerate(workloads_):
            for m in decodes:
                if m.codec == codec and m.workload == w:
                    xs.append(j + i * width)
                    ys.append(m.mb_per_s)
        ax.bar(xs, ys, width, label=codec)
    ax.set_xticks([j + 0.4 - width / 2 for j in range(len(workloads_))], workloads_)
    ax.set_yscale("log")
    ax.set_ylabel("decode MB/s (log)")
    ax.set_title("OB3D decode throughput, mesh workload")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
