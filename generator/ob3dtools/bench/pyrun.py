"""Time the Python codec, the construct oracle or the Kaitai Struct parser in this process.

    python -m ob3dtools.bench.pyrun python|python-pure|oracle|kaitai FILE decode|encode|stream|restream REPEAT

(the Kaitai parser, compiled from generated/kaitai/ob3d.ksy, only decodes; python
is ``ob3d.decode`` as a user gets it, accelerated where ob3d._accel is built, and
python-pure its pure-Python decoder and encoder alone).

prints one JSON object: the op, the bytes, every run's time (after one
warm-up run) and the process's peak resident memory.  ``stream`` visits
every item of ``ob3d.stream(FILE)`` and ``restream`` copies it through a
Writer to FILE.copy, neither reading the file whole, so the peak is the
stream's own.  A file the codec refuses prints its error line on stderr
and no figures, and exits 1.  The garbage collector
is collected before and disabled during each timed run, so its pauses are
not charged to one run at random.
"""

from __future__ import annotations

import gc
import json
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any


def peak_rss_mib() -> float:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) / 1024
    return 0.0


def codec_ops(codec: str) -> tuple[Callable[[bytes], Any], Callable[[Any], bytes]]:
    if codec in ("python", "python-pure"):
        import ob3d

        if codec == "python-pure":
            return lambda data: ob3d.decode(data, pure=True), lambda doc: ob3d.encode(doc, pure=True)
        return ob3d.decode, ob3d.encode
    if codec == "kaitai":
        return kaitai_decode(), _no_encoder
    from ob3d_conformance.oracle import Oracle
    from ob3dgen.paths import DEFAULT_SCHEMA
    from ob3dgen.schema.loader import load_schema

    oracle = Oracle(load_schema(DEFAULT_SCHEMA))
    return oracle.decode, oracle.encode


def kaitai_decode() -> Callable[[bytes], Any]:
    """The Kaitai-generated parser's whole-file read (its seq is read eagerly,
    every field of every record, as a Kaitai user's ``from_bytes`` does)."""
    from ob3dgen.exports.kaitai import compiler
    from ob3dgen.paths import GENERATED_DIR

    ksy = next((GENERATED_DIR / "kaitai").glob("*.ksy"))
    root = compiler.root_class(compiler.load(compiler.python_parser(ksy)))
    decode: Callable[[bytes], Any] = root.from_bytes
    return decode


def _no_encoder(doc: Any) -> bytes:
    raise SystemExit("the Kaitai Struct parser reads only")


def main() -> int:
    codec, file, op, repeat = sys.argv[1], Path(sys.argv[2]), sys.argv[3], int(sys.argv[4])
    try:
        return time_runs(codec, file, op, repeat)
    except OSError as exc:
        print(f"cannot read {file}: {exc.strerror}", file=sys.stderr)
        return 2
    except Exception as exc:  # a file the codec refuses: its error line, and no figures
        from ob3d import Ob3dError

        why = str(exc) if isinstance(exc, Ob3dError) else f"refused: {type(exc).__name__}: {exc}"
        print(why.splitlines()[0] if why else type(exc).__name__, file=sys.stderr)
        return 1


def time_runs(codec: str, file: Path, op: str, repeat: int) -> int:
    if op in ("stream", "restream"):
        return stream(file, op, repeat)
    data = file.read_bytes()
    decode, encode = codec_ops(codec)
    doc = decode(data) if op == "encode" else None
    times = []
    for run in range(repeat + 1):
        gc.collect()
        gc.disable()
        start = time.perf_counter()
        result = encode(doc) if op == "encode" else decode(data)
        spent = time.perf_counter() - start
        gc.enable()
        del result
        if run > 0:
            times.append(spent)
    print(json.dumps({"op": op, "bytes": len(data), "times": times, "peak_rss_mib": round(peak_rss_mib(), 2)}))
    return 0


def stream(file: Path, op: str, repeat: int) -> int:
    """Streaming decode, or streaming decode into a Writer on FILE.copy (restream)."""
    import ob3d

    times = []
    for run in range(repeat + 1):
        start = time.perf_counter()
        if op == "stream":
            for _ in ob3d.stream(file):
                pass
        else:
            copy = Path(f"{file}.copy")
            try:
                with open(copy, "wb") as out:
                    ob3d.copy(file, out)
            except BaseException:
                copy.unlink(missing_ok=True)  # no partial output file, as every command promises
                raise
        spent = time.perf_counter() - start
        if run > 0:
            times.append(spent)
    print(json.dumps({"op": op, "bytes": file.stat().st_size, "times": times,
                      "peak_rss_mib": round(peak_rss_mib(), 2)}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
