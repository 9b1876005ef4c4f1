"""What the cross-codec regression tests share (the fixture `codecs` is conftest's) (tests/codecs/test_json_reader.py,
test_agreement.py, test_memory_bounds.py, tests/tools/test_cli_io.py): every
built codec through the testee protocol, demanding the same status and the
same answer from each: strict, lenient and streaming decode for a file,
encode for a text; and small OB3D files built from their bytes."""

from __future__ import annotations

import struct
import subprocess
import sys

from ob3d_conformance.properties import Codecs
from ob3d_conformance.protocol import Answer
from ob3dtools.codecs import NAMES, PROGRAMS

BUILT = tuple(n for n in NAMES if n == "python" or PROGRAMS[n].exists())
FILE_OPS = ("decode", "lenient", "stream")


def same_everywhere(codecs: Codecs, op: str, payload: bytes) -> Answer:
    """The one answer every codec gives; fails naming the ones that differ."""
    answers = {name: c.request(op, payload) for name, c in codecs.exact()}
    first = next(iter(answers.values()))
    differ = {n: (a.status, a.text[:300]) for n, a in answers.items() if a != first}
    assert not differ, f"{op}: {next(iter(answers))} says {first.status} {first.text[:300]!r}; {differ}"
    assert first.status in ("ok", "failure"), first
    return first


def file_answer(codecs: Codecs, data: bytes) -> str:
    """The error line all codecs give, decoding whole and streaming; lenient
    decoding (which keeps a chunk it cannot read raw) must agree too."""
    lines = {op: same_everywhere(codecs, op, data) for op in FILE_OPS}
    assert lines["decode"].status == "failure", lines
    assert lines["stream"] == lines["decode"], lines
    return lines["decode"].text


def encode_answer(codecs: Codecs, text: bytes) -> str:
    a = same_everywhere(codecs, "encode", text)
    assert a.status == "failure", a
    return a.text


def chunk(cid: bytes, body: bytes) -> bytes:
    return cid + struct.pack(">I", len(body)) + body + (b"\0" if len(body) % 2 else b"")


def form(*chunks: bytes) -> bytes:
    body = b"OB3D" + b"".join(chunks)
    return b"FORM" + struct.pack(">I", len(body)) + body


def pref(text: bytes) -> bytes:
    return chunk(b"PREF", struct.pack(">HI", text.count(b"\n"), len(text)) + text)


VERT_POSITION = 0x00010000  # VERT_TagBase + 0 (spec: VERT_Position)


def run_ob3d(*args: str, stdin: bytes = b"") -> subprocess.CompletedProcess[str]:
    """The ob3d command line of this checkout."""
    return subprocess.run(
        [sys.executable, "-m", "ob3dtools.cli", *args], input=stdin.decode(), capture_output=True, text=True,
        check=False,
    )


def peak_mib(argv: list[str]) -> float:
    """Peak resident memory of a command, from the kernel's own count."""
    probe = (
        "import resource, subprocess, sys\n"
        "done = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL)\n"
        "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss, done.returncode)\n"
    )
    # the command's own error says why it failed (a file of another layout once gave only "exit status 1")
    out = subprocess.run([sys.executable, "-c", probe, *argv], capture_output=True, text=True, check=True)
    peak, status = out.stdout.split()
    assert status == "0", f"{argv[0]} {' '.join(argv[1:])[:80]} exited {status}: {out.stderr.strip()[-500:]}"
    return int(peak) / 1024
