"""Coverage-guided differential fuzzing across codecs (issue 18).

    ob3d fuzz [--seconds 300] [--codec all] [--work build/fuzz]

libFuzzer (through atheris, the ``fuzz`` extra) mutates inputs, guided by the
coverage of the instrumented Python codec; every input goes to every codec
through the testee protocol, as a file (strict, lenient and streaming
decode, and the accepted JSON encoded back) and as an OB3D-JSON text
(encode).  Any difference in status or answer, or a crash or hang of a
testee, stops the run and leaves the input in ``WORK/crash-*``; a run that
ends in time prints its figures.  The seed corpus is the pinned conformance
corpus; inputs that reach new coverage are kept in ``WORK/corpus``.

Each codec's own fuzz target (docs/fuzzing.md) checks it only against
itself; this one is what finds a codec that is consistently wrong in its
own way.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

from ob3dgen.targets import codec_list

from .corpus import CORPUS

MAX_LEN = 1 << 16


class Disagreement(Exception):
    """Codecs answered one input differently."""


def _harness(names: tuple[str, ...]) -> None:  # pragma: no cover - runs inside libFuzzer
    import atheris

    with atheris.instrument_imports():
        import ob3d  # noqa: F401  (instrumented: its branches guide the mutations)

    from .suite import our_codecs

    codecs = our_codecs(names)
    members = codecs.exact()

    def ask(op: str, payload: bytes) -> dict[str, tuple[str, bytes]]:
        answers = {}
        for name, c in members:
            a = c.request(op, payload)
            answers[name] = (a.status, a.payload)
        first = next(iter(answers.values()))
        healthy = all(s in ("ok", "failure") for s, _ in answers.values())
        if not healthy or any(v != first for v in answers.values()):
            shown = "\n".join(f"  {n}: {s} {p[:300]!r}" for n, (s, p) in answers.items())
            raise Disagreement(f"{op} of {payload[:200].hex()}:\n{shown}")
        return answers

    def one_input(data: bytes) -> None:
        for op in ("decode", "lenient", "stream"):
            status, payload = next(iter(ask(op, data).values()))
            if status == "ok" and op != "stream":
                ask("encode", payload)
        ask("encode", data)

    atheris.Setup(sys.argv, one_input)
    atheris.Fuzz()


def _seed(work: Path) -> Path:
    corpus = work / "corpus"
    corpus.mkdir(parents=True, exist_ok=True)
    for kind in ("valid", "invalid"):
        for f in sorted((CORPUS / kind).iterdir()):
            target = corpus / f"seed-{kind}-{f.name}"
            if f.suffix in (".ob3d", ".json") and f.stat().st_size <= MAX_LEN and not target.exists():
                shutil.copyfile(f, target)
    return corpus


_FINAL = re.compile(r"stat::(\w+):\s*(\d+)")
_DONE = re.compile(r"#(\d+)\s+DONE\s+cov: (\d+) ft: (\d+) corp: (\d+)/")


def run(codec: str, seconds: int, runs: int, work: Path) -> int:
    """Run the harness in a child process (libFuzzer exits the process); print its figures."""
    try:
        import atheris  # noqa: F401
    except ImportError:
        print("ob3d fuzz needs atheris: pip install 'ob3d-toolkit[fuzz]'", file=sys.stderr)
        return 2
    # the in-process codec runs the harness, so it is always one of the compared
    names = ("python", *[n for n in codec_list(codec) if n != "python"])
    corpus = _seed(work)
    argv = [
        sys.executable, "-m", "ob3d_conformance.fuzz", ",".join(names), str(corpus),
        f"-max_total_time={seconds}", f"-max_len={MAX_LEN}", f"-artifact_prefix={work}/", "-timeout=30",
        "-print_final_stats=1",
    ]  # fmt: skip
    if runs:
        argv.append(f"-runs={runs}")
    start = time.monotonic()
    done = subprocess.run(argv, capture_output=True, text=True, check=False)
    spent = time.monotonic() - start
    log = work / "last-run.log"
    log.write_text(done.stderr)
    stats = dict(_FINAL.findall(done.stderr))
    end = _DONE.search(done.stderr)
    crashes = sorted(work.glob("crash-*"))
    if done.returncode != 0:
        tail = "\n".join(line for line in done.stderr.splitlines() if "Disagreement" in line or line.startswith("  "))
        print(tail or done.stderr[-3000:], file=sys.stderr)
        print(f"fuzz: a finding after {stats.get('number_of_executed_units', '?')} inputs; input in "
              f"{crashes[-1] if crashes else work}; log in {log}", file=sys.stderr)
        return 1
    runs_done = int(stats.get("number_of_executed_units", 0))
    per_s = int(stats.get("average_exec_per_sec", 0))
    cov = f", coverage {end.group(2)} edges / {end.group(3)} features, corpus {end.group(4)}" if end else ""
    print(f"fuzz over {', '.join(names)}: {runs_done} inputs in {spent:.0f} s, "
          f"{per_s} inputs/s{cov}, 0 disagreements; log in {log}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    _names = tuple(sys.argv.pop(1).split(","))
    _harness(_names)
