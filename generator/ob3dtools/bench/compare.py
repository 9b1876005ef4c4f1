"""Two builds of the codecs side by side in one run: before and after a change.

    python -m ob3dtools.bench.compare snapshot DIR        # keep this tree's builds in DIR
    ... change, regenerate, rebuild ...
    python -m ob3dtools.bench.compare run DIR [--codec c] [--rounds 5] [--file F]

``snapshot`` copies each built target's program (a script's whole folder,
since it runs what lies beside it) and the generated Python package into
DIR.  ``run`` times the same ``bench FILE OP 3`` of both builds in turn,
alternating which goes first each round, so that drift of the machine
falls on both; it prints medians and minimums over every timed run and
their ratios, after/before, as a Markdown table.  A restream's copy must
be the file, byte for byte, or the run stops.
"""

from __future__ import annotations

import argparse
import filecmp
import json
import os
import shutil
import statistics
import subprocess
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from ob3dgen.paths import BUILD_DIR, GENERATED_DIR, REPO_ROOT
from ob3dgen.targets import TARGETS

from . import workloads
from .harness import BENCH_DIR, STREAM_CODECS, VIEW_CODECS, restream_copy

PYTHON_CODECS = ("python", "python-pure")  # timed by pyrun, over a package tree
HEADER = (
    "| workload | codec | op | median before s | median after s | after/before "
    "| min before s | min after s | after/before |\n|---|---|---|---:|---:|---:|---:|---:|---:|"
)


@dataclass(frozen=True)
class Build:
    """Where one build's programs are: a build folder and a Python package tree."""

    build_dir: Path
    python_tree: Path


CURRENT = Build(BUILD_DIR, GENERATED_DIR / "python")


def snapshot(into: Path) -> list[Path]:
    """Copy the current build's programs and Python package into ``into``; what was copied."""
    copied: list[Path] = []
    for t in TARGETS:
        if not t.program:
            continue
        program = BUILD_DIR / t.program
        if not program.exists():
            continue
        dest = into / t.program
        if program.read_bytes()[:2] == b"#!":  # a script runs what lies beside it
            shutil.copytree(program.parent, dest.parent, dirs_exist_ok=True)
        else:
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(program, dest)
        copied.append(dest)
    shutil.copytree(CURRENT.python_tree, into / "python", dirs_exist_ok=True,
                    ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
    copied.append(into / "python")
    return copied


def command(build: Build, codec: str, path: Path, op: str) -> tuple[list[str], dict[str, str] | None]:
    """The command timing ``op`` of ``codec`` on ``path`` three times, and its environment."""
    if codec in PYTHON_CODECS:
        # the tree first on the path, before any installed or editable ob3d
        env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(build.python_tree), str(REPO_ROOT / "generator")]))
        return [sys.executable, "-m", "ob3dtools.bench.pyrun", codec, str(path), op, "3"], env
    program = next(build.build_dir / t.program for t in TARGETS if t.name == codec and t.program)
    return [str(program), "bench", str(path), op, "3"], None


def ops_of(codec: str) -> list[str]:
    if codec == "python":
        return ["decode", "encode"]  # its stream is the pure one's
    ops = ["decode", "encode"]
    if codec in VIEW_CODECS:
        ops.append("view")
    if codec in STREAM_CODECS or codec == "python-pure":
        ops.append("stream")
    if codec in STREAM_CODECS:
        ops.append("restream")
    return ops


def times(build: Build, codec: str, path: Path, op: str) -> list[float]:
    argv, env = command(build, codec, path, op)
    if env is None and not Path(argv[0]).exists():
        raise SystemExit(f"{codec} {op} of {path} ({build.build_dir}): {argv[0]} is not built")
    if env is not None and not (build.python_tree / "ob3d" / "__init__.py").exists():
        # without it the interpreter would find some other ob3d and time that one
        raise SystemExit(f"{codec} {op} of {path} ({build.build_dir}): {build.python_tree} holds no ob3d package")
    done = subprocess.run(argv, capture_output=True, text=True, env=env, cwd=BENCH_DIR, check=False)
    if done.returncode != 0:
        lines = done.stderr.strip().splitlines() or [f"exit status {done.returncode}"]
        raise SystemExit(f"{codec} {op} of {path} ({build.build_dir}): {lines[-1]}")
    if op == "restream":
        copy = restream_copy(path)
        same = filecmp.cmp(path, copy, shallow=False)
        copy.unlink(missing_ok=True)
        if not same:
            raise SystemExit(f"{codec} restream of {path} ({build.build_dir}): the copy is not the file")
    return [float(t) for t in json.loads(done.stdout)["times"]]


def row(workload: str, codec: str, op: str, before: Sequence[float], after: Sequence[float]) -> str:
    """One line of the table.

    >>> row("mesh-10", "c", "decode", [2.0, 1.0, 3.0], [1.0, 1.5, 2.5])
    '| mesh-10 | c | decode | 2.0000 | 1.5000 | 0.750 | 1.0000 | 1.0000 | 1.000 |'
    """
    b, a = statistics.median(before), statistics.median(after)
    bm, am = min(before), min(after)
    return f"| {workload} | {codec} | {op} | {b:.4f} | {a:.4f} | {a / b:.3f} | {bm:.4f} | {am:.4f} | {am / bm:.3f} |"


def compare(before: Build, after: Build, codecs: Sequence[str], files: Sequence[tuple[str, Path]],
            rounds: int) -> list[str]:
    rows = []
    for codec in codecs:
        for workload, path in files:
            for op in ops_of(codec):
                if op in ("stream", "restream") and workload.startswith("rich"):
                    continue  # the stream ops are measured on the mesh (docs/performance.md)
                got: dict[str, list[float]] = {"before": [], "after": []}
                for k in range(rounds):
                    order = [("before", before), ("after", after)]
                    for name, build in order if k % 2 == 0 else order[::-1]:
                        got[name] += times(build, codec, path, op)
                rows.append(row(workload, codec, op, got["before"], got["after"]))
                print(rows[-1], flush=True)
    return rows


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m ob3dtools.bench.compare", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    snap = sub.add_parser("snapshot", help="keep the current builds in DIR")
    snap.add_argument("dir", type=Path)
    run = sub.add_parser("run", help="time DIR's builds (before) against the current ones (after)")
    run.add_argument("dir", type=Path)
    run.add_argument("--codec", action="append", help="python, python-pure, c, rust, ts (default: all)")
    run.add_argument("--rounds", type=int, default=5)
    run.add_argument("--file", action="append", type=Path, help="instead of mesh-1000000 and rich-20000")
    args = parser.parse_args(argv)
    if args.command == "snapshot":
        for path in snapshot(args.dir):
            print(f"kept {path}")
        return 0
    codecs = args.codec or [*PYTHON_CODECS, *(t.name for t in TARGETS if t.program)]
    BENCH_DIR.mkdir(parents=True, exist_ok=True)
    if args.file:
        files = [(f.stem, f.resolve()) for f in args.file]
    else:
        files = [("mesh-1000000", workloads.write(BENCH_DIR, "mesh-1000000.ob3d", workloads.mesh(1_000_000))),
                 ("rich-20000", workloads.write(BENCH_DIR, "rich-20000.ob3d", workloads.rich(20_000)))]
    print(HEADER, flush=True)
    compare(Build(args.dir, args.dir / "python"), CURRENT, codecs, files, args.rounds)
    return 0


if __name__ == "__main__":
    sys.exit(main())
