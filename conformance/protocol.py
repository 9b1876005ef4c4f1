"""The testee protocol (docs/conformance.md), in the manner of protobuf's
conformance runner: a long-lived program answers framed requests on
stdin/stdout, so thousands of cases cost no process start each.

A frame is a little-endian u32 length N, then N bytes.  A request's first
byte is the op: ``D`` decode strictly, ``L`` decode leniently, ``S`` decode
one record at a time with the codec's streaming API (all three with the
file's bytes after it; ``S`` answers exactly as ``D`` must), ``E`` encode
(the OB3D-JSON text after it), ``V`` validate (the file's bytes after it:
the answer is the meaning-level findings, each line ending in a newline,
docs/validate.md).  A
response's first byte is the status: ``O`` ok (OB3D-JSON for a decode, the
file's bytes for an encode), ``F`` failure (the error line,
``category at offset N: message``), ``S`` skipped (an op it does not do).
The testee loops until end of input.
"""

from __future__ import annotations

import os
import select
import struct
import subprocess
import time
from collections.abc import Callable
from dataclasses import dataclass

OPS = {"decode": b"D", "lenient": b"L", "stream": b"S", "restream": b"R", "encode": b"E", "validate": b"V",
       "view": b"Z"}  # fmt: skip


@dataclass(frozen=True)
class Answer:
    """A testee's answer.  status: ok, failure, skipped, crashed or timeout."""

    status: str
    payload: bytes

    @property
    def text(self) -> str:
        return self.payload.decode("utf-8", "replace")

    @property
    def category(self) -> str:
        """The error category of a failure line (its first word)."""
        return self.text.split(" ", 1)[0] if self.status == "failure" else ""


_STATUS = {b"O": "ok", b"F": "failure", b"S": "skipped"}


def frame(payload: bytes) -> bytes:
    return struct.pack("<I", len(payload)) + payload


class Testee:
    """A testee process; one that crashes or times out is restarted, and the
    request that did it answers ``crashed`` or ``timeout``."""

    __test__ = False  # not a pytest test class, despite its name

    def __init__(self, command: list[str], timeout: float = 10.0, env: dict[str, str] | None = None) -> None:
        self.command = command
        self.timeout = timeout
        self.env = env
        self.restarts = 0
        self.requests = 0
        self._proc: subprocess.Popen[bytes] | None = None

    def _start(self) -> subprocess.Popen[bytes]:
        if self._proc is None or self._proc.poll() is not None:
            self._proc = subprocess.Popen(
                self.command, stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env=self.env
            )
        return self._proc

    def _kill(self) -> None:
        if self._proc is not None:
            self._proc.kill()
            self._proc.wait()
            self._proc = None
            self.restarts += 1

    def _read(self, proc: subprocess.Popen[bytes], n: int, deadline: float) -> bytes | None:
        assert proc.stdout is not None
        fd = proc.stdout.fileno()
        chunks: list[bytes] = []
        while n > 0:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([fd], [], [], left)[0]:
                return None
            data = os.read(fd, n)
            if not data:
                return b""
            chunks.append(data)
            n -= len(data)
        return b"".join(chunks)

    def request(self, op: str, payload: bytes) -> Answer:
        self.requests += 1
        proc = self._start()
        assert proc.stdin is not None
        try:
            proc.stdin.write(frame(OPS[op] + payload))
            proc.stdin.flush()
        except BrokenPipeError:
            self._kill()
            return Answer("crashed", b"the testee closed its input")
        deadline = time.monotonic() + self.timeout
        head = self._read(proc, 4, deadline)
        if head is None or (head and len(head) < 4):
            self._kill()
            return Answer("timeout", b"no answer in time")
        if head == b"":
            self._kill()
            return Answer("crashed", b"the testee exited")
        size = struct.unpack("<I", head)[0]
        body = self._read(proc, size, deadline) if size else b""
        if not body:
            self._kill()
            return Answer("crashed" if body == b"" else "timeout", b"a short answer")
        return Answer(_STATUS.get(body[:1], "crashed"), body[1:])

    def close(self) -> None:
        if self._proc is not None and self._proc.stdin is not None:
            self._proc.stdin.close()
            self._proc.wait(timeout=self.timeout)
            self._proc = None


class InProcess:
    """The same interface over a Python function, for codecs in this process."""

    def __init__(self, handle: Callable[[str, bytes], Answer]) -> None:
        self.handle = handle
        self.requests = 0
        self.restarts = 0

    def request(self, op: str, payload: bytes) -> Answer:
        self.requests += 1
        return self.handle(op, payload)

    def close(self) -> None:
        pass
