"""`ob3d conformance`: run the pinned corpus (and, over the testee protocol,
the differential properties) against any reader, writer or testee.

Test names are stable: ``Required.Decode.<entry>``, ``Required.Reject.<entry>``,
``Recommended.Category.<entry>``, ``Recommended.Canonical.<entry>``,
``Required.Encode.<entry>``, ``Required.RejectModel.<entry>``,
``Required.Property.<property>``, and for our own codecs (``--codec all``)
``Required.Agreement.<codec>.<entry>`` and ``Required.Agreement.<codec>.mutated``.
Required tests decide conformance;
Recommended ones are reported the same way.  A failure list names tests that
are expected to fail, one a line; a listed test that passes, or a listed
name that matches no test, is itself a failure, so lists only shrink.
"""

from __future__ import annotations

import json
import os
import re
import shlex
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import escape, quoteattr

from .corpus import Entry, load
from .properties import Codecs, Requester
from .protocol import Answer, InProcess, Testee

TIMEOUT = 20.0


@dataclass
class Result:
    name: str
    outcome: str  # passed, failed, skipped
    detail: str = ""
    seconds: float = 0.0


# ------------------------------------------------------------------ ways to reach an implementation


def reader_command(template: str) -> Callable[[str, bytes], Answer]:
    """A reader CLI: `CMD {file}` prints OB3D-JSON, or exits non-zero with its error on stderr."""

    def handle(op: str, payload: bytes) -> Answer:
        if op != "decode":
            return Answer("skipped", b"a reader only decodes")
        with tempfile.NamedTemporaryFile(suffix=".ob3d") as f:
            f.write(payload)
            f.flush()
            return _run(template.replace("{file}", shlex.quote(f.name)), None)

    return handle


def writer_command(template: str) -> Callable[[str, bytes], Answer]:
    """A writer CLI: `CMD {json} {out}` writes the file's bytes to {out}."""

    def handle(op: str, payload: bytes) -> Answer:
        if op != "encode":
            return Answer("skipped", b"a writer only encodes")
        with tempfile.TemporaryDirectory() as tmp:
            src, out = Path(tmp) / "in.json", Path(tmp) / "out.ob3d"
            src.write_bytes(payload)
            answer = _run(
                template.replace("{json}", shlex.quote(str(src))).replace("{out}", shlex.quote(str(out))), None
            )
            if answer.status != "ok":
                return answer
            return Answer("ok", out.read_bytes()) if out.exists() else Answer("failure", b"no output file")

    return handle


def _run(command: str, stdin: bytes | None) -> Answer:
    try:
        done = subprocess.run(command, shell=True, input=stdin, capture_output=True, timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        return Answer("timeout", b"no answer in time")
    if done.returncode == 0:
        return Answer("ok", done.stdout)
    if done.returncode < 0:
        return Answer("crashed", f"killed by signal {-done.returncode}".encode())
    return Answer("failure", done.stderr.strip() or b"(no message)")


# ------------------------------------------------------------------ the tests


def stream_result(codec: Requester, e: Entry, whole: Answer, op: str = "stream") -> Result:
    """Streaming decode (op S), or the zero-copy view (op Z), must answer
    exactly what whole-document decode did."""
    name = f"Recommended.{op.capitalize()}.{e.name}"
    a = codec.request(op, e.input_path.read_bytes())
    if a.status == "skipped":
        return Result(name, "skipped", "no streaming decode" if op == "stream" else "no zero-copy view")
    same = (a.status, a.payload) == (whole.status, whole.payload)
    detail = "" if same else f"{op}: {a.status}: {a.text[:200]}; decode: {whole.status}: {whole.text[:200]}"
    return Result(name, "passed" if same else "failed", detail)


# `category at offset N: message` (a file) or `category at /path: message` (a document),
# with an optional ` (schema path)` after it: docs/ob3d-json.md, "Errors".
_ERROR_LINE = re.compile(r"^([a-z]+(?:-[a-z]+)*) at (?:offset \d+|/\S*): .+")


def well_formed(line: str, categories: set[str]) -> bool:
    """Whether a failure's text is one error line of a known category."""
    m = _ERROR_LINE.match(line.strip())
    return m is not None and "\n" not in line.strip() and m.group(1) in categories


def corpus_tests(
    codec: Requester, entries: list[Entry], decode: bool, encode: bool, stream: bool = True
) -> Iterable[Result]:
    """The corpus against one implementation; `stream` is False for a plain
    reader command, which has no streaming mode to test.  The view tests
    (op Z) are listed only for a testee that has a view: one that skips the
    first file has none (docs/conformance.md)."""
    categories = {e.category for e in entries if e.category} | {"io-error"}
    files = [e for e in entries if e.kind != "invalid-json"]
    view = stream and bool(files) and codec.request("view", files[0].input_path.read_bytes()).status != "skipped"
    for e in entries:
        if e.kind == "valid":
            expected_text = e.json_path.read_text()
            if decode:
                start = time.monotonic()
                a = codec.request("decode", e.input_path.read_bytes())
                spent = time.monotonic() - start
                if a.status != "ok":
                    yield Result(f"Required.Decode.{e.name}", "failed", f"{a.status}: {a.text[:500]}", spent)
                    yield Result(f"Recommended.Canonical.{e.name}", "skipped", "not decoded")
                else:
                    try:
                        same = json.loads(a.payload) == json.loads(expected_text)
                    except ValueError as exc:
                        same = False
                        a = Answer("ok", f"not JSON: {exc}".encode())
                    yield Result(
                        f"Required.Decode.{e.name}",
                        "passed" if same else "failed",
                        "" if same else _diff(expected_text, a.text),
                        spent,
                    )
                    if not same:
                        # the text is judged only once its content is right
                        yield Result(f"Recommended.Canonical.{e.name}", "skipped", "Required.Decode failed")
                    else:
                        canon = a.text == expected_text
                        detail = "" if canon else "not the canonical text (docs/ob3d-json.md): "
                        detail += "" if canon else _diff(expected_text, a.text)
                        yield Result(f"Recommended.Canonical.{e.name}", "passed" if canon else "failed", detail)
                if stream:
                    yield stream_result(codec, e, a)
                if view:
                    yield stream_result(codec, e, a, "view")
            if encode:
                start = time.monotonic()
                a = codec.request("encode", expected_text.encode("ascii"))
                ok = a.status == "ok" and a.payload == e.input_path.read_bytes()
                detail = (
                    ""
                    if ok
                    else (
                        f"{a.status}: {a.text[:300]}"
                        if a.status != "ok"
                        else f"bytes differ: {a.payload.hex()[:120]}..."
                    )
                )
                yield Result(
                    f"Required.Encode.{e.name}", "passed" if ok else "failed", detail, time.monotonic() - start
                )
        elif e.kind == "invalid" and decode:
            a = codec.request("decode", e.input_path.read_bytes())
            # a rejection is an error line, not any failure: a reader that cannot run fails every file
            rejected = a.status == "failure" and well_formed(a.text, categories)
            why = (
                f"{a.status}: expected {e.category} ({e.what})"
                if a.status != "failure"
                else f"not an error line `category at offset N: message`: {a.text.strip()[:200]!r}"
            )
            yield Result(f"Required.Reject.{e.name}", "passed" if rejected else "failed", "" if rejected else why)
            named = rejected and e.category is not None and e.category in a.text.split(":")[0]
            yield Result(
                f"Recommended.Category.{e.name}",
                "passed" if named else "failed",
                "" if named else f"expected {e.category}, got: {a.text[:200]}",
            )
            if stream:
                yield stream_result(codec, e, a)
            if view:
                yield stream_result(codec, e, a, "view")
        elif e.kind == "invalid-json" and encode:
            a = codec.request("encode", e.input_path.read_bytes())
            rejected = a.status == "failure"
            yield Result(
                f"Required.RejectModel.{e.name}",
                "passed" if rejected else "failed",
                "" if rejected else f"{a.status}: expected bad-model ({e.what})",
            )
            named = rejected and "bad-model" in a.text.split(":")[0]
            yield Result(
                f"Recommended.Category.{e.name}",
                "passed" if named else "failed",
                "" if named else f"expected bad-model, got: {a.text[:200]}",
            )


MUTATED = 150  # seeded bit flips and truncations of the corpus's valid files, for the agreement


def mutated(entries: list[Entry], n: int = MUTATED) -> list[bytes]:
    """``n`` files made from the valid corpus files, each cut short (three in ten) or
    with one to three bits flipped, from one seed: the same files on every run."""
    import random

    rng = random.Random(99)
    files = [e.input_path.read_bytes() for e in entries if e.kind == "valid"]
    out = []
    for _ in range(n):
        data = bytearray(rng.choice(files))
        if rng.random() < 0.3:
            data = data[: rng.randrange(len(data))]
        else:
            for _ in range(rng.randint(1, 3)):
                data[rng.randrange(len(data))] ^= 1 << rng.randrange(8)
        out.append(bytes(data))
    return out


# OB3D-JSON no corpus file holds, which the encoders must refuse alike (bad-model)
MODEL_ERRORS = (
    b"not json",
    b'{"format":"OB3D-JSON/1"}',
    b'{"format":"OB3D-JSON/1","chunks":[{"id":"ZZZZ"}]}',
)


def agreement_tests(codecs: Codecs, entries: list[Entry]) -> Iterable[Result]:
    """Our codecs against the first (the Python codec), beyond what a third-party
    reader is held to: for every corpus file the same answer byte for byte, strictly
    and leniently (R17), so the same JSON and the same error line, category, offset
    and message; for every invalid OB3D-JSON file, and MODEL_ERRORS, the same encoder
    line; and the same answers for the mutated files (this was a test module of its
    own, tests/conformance/test_cross_codec.py, which a CI run without a codec skipped)."""
    (ref_name, ref), *others = codecs.exact()

    def said(a: Answer) -> str:
        return f"{a.status}: {a.payload[:300].decode('utf-8', 'replace')}"

    cases = [(e.name, ("encode",) if e.kind == "invalid-json" else ("decode", "lenient"), [e.input_path.read_bytes()])
             for e in entries]  # fmt: skip
    cases += [("mutated", ("decode",), mutated(entries)), ("model-errors", ("encode",), list(MODEL_ERRORS))]
    for entry, ops, inputs in cases:
        asked = [(op, data, ref.request(op, data)) for op in ops for data in inputs]  # the reference, once
        for name, c in others:
            start, problem = time.monotonic(), ""
            for op, data, want in asked:
                got = c.request(op, data)
                if (got.status, got.payload) != (want.status, want.payload):
                    problem = f"{op} of {data[:24].hex()}...: {name} says {said(got)}; {ref_name} says {said(want)}"
                    break
            yield Result(f"Required.Agreement.{name}.{entry}", "failed" if problem else "passed", problem,
                         time.monotonic() - start)


def property_tests(codecs: Codecs, examples: int) -> Iterable[Result]:
    from ob3dgen.paths import DEFAULT_SCHEMA
    from ob3dgen.schema.loader import load_schema

    from .properties import run

    for r in run(load_schema(DEFAULT_SCHEMA, "schema/ob3d.yaml"), codecs, examples):
        detail = r.failure or f"{r.examples} examples, {r.per_second:.0f} a second"
        yield Result(f"Required.Property.{r.name}", "failed" if r.failure else "passed", detail, r.seconds)


def _diff(want: str, got: str) -> str:
    """Where two texts first differ: character, line and column, and both sides there."""
    i = next((k for k, (a, b) in enumerate(zip(want, got, strict=False)) if a != b), min(len(want), len(got)))
    if i == len(want) == len(got):
        return "identical"
    line = want.count("\n", 0, i) + 1
    col = i - (want.rfind("\n", 0, i) + 1) + 1
    lo, hi = max(0, i - 40), i + 40
    return f"first differs at character {i} (line {line}, column {col}): expected {want[lo:hi]!r}, got {got[lo:hi]!r}"


# ------------------------------------------------------------------ reporting


class Progress:
    def __init__(self, total: int, stream: object = sys.stderr) -> None:
        self.total = total
        self.done = 0
        self.failed = 0
        isatty = getattr(stream, "isatty", None)
        self.tty = bool(isatty and isatty())

    def step(self, result: Result) -> None:
        self.done += 1
        self.failed += result.outcome == "failed"
        if self.tty:
            width = 30
            filled = width * self.done // max(1, self.total)
            sys.stderr.write(
                f"\r[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} {self.failed} failed "
            )
            sys.stderr.flush()

    def end(self) -> None:
        if self.tty:
            sys.stderr.write("\n")


def read_failure_list(path: Path | None) -> set[str]:
    if path is None:
        return set()
    names = set()
    for line in path.read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            names.add(line)
    return names


def write_failure_list(path: Path, results: list[Result]) -> str:
    """Rewrite a failure list as the run found it: its leading comment kept,
    then every test that failed, sorted.  Says what changed."""
    before = read_failure_list(path) if path.is_file() else set()
    text = path.read_text() if path.is_file() else ""
    header = []
    for line in text.splitlines():
        if not line.startswith("#"):
            break
        header.append(line)
    failed = sorted(r.name for r in results if r.outcome == "failed")
    path.write_text("".join(f"{line}\n" for line in [*header, *failed]))
    added, gone = len(set(failed) - before), len(before - set(failed))
    shown = os.path.relpath(path) if path.is_absolute() and not os.path.relpath(path).startswith("..") else path
    return f"wrote {shown}: {len(failed)} expected failures ({added} added, {gone} removed)"


def judge(results: list[Result], expected_failures: set[str]) -> tuple[list[str], list[Result]]:
    """Apply the failure list: the unexpected outcomes, and the final results."""
    problems: list[str] = []
    names = {r.name for r in results}
    final: list[Result] = []
    for r in results:
        if r.name in expected_failures:
            if r.outcome == "passed":
                problems.append(f"{r.name}: passes now; remove it from the failure list")
                final.append(Result(r.name, "failed", "unexpectedly passed", r.seconds))
            else:
                final.append(Result(r.name, "skipped", f"expected failure: {r.detail}", r.seconds))
        else:
            if r.outcome == "failed":
                problems.append(f"{r.name}: {r.detail}")
            final.append(r)
    for name in sorted(expected_failures - names):
        problems.append(f"{name}: listed in the failure list but no such test ran")
    return problems, final


def write_junit(path: Path, suite: str, results: list[Result]) -> None:
    failures = sum(r.outcome == "failed" for r in results)
    skipped = sum(r.outcome == "skipped" for r in results)
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<testsuite name={quoteattr(suite)} tests="{len(results)}" failures="{failures}" skipped="{skipped}">',
    ]
    for r in results:
        cls, _, name = r.name.rpartition(".")
        head = f'  <testcase classname={quoteattr(cls)} name={quoteattr(name)} time="{r.seconds:.3f}"'
        if r.outcome == "failed":
            lines.append(f"{head}><failure message={quoteattr(r.detail[:200])}>{escape(r.detail)}</failure></testcase>")
        elif r.outcome == "skipped":
            lines.append(f"{head}><skipped message={quoteattr(r.detail[:200])}/></testcase>")
        else:
            lines.append(f"{head}/>")
    lines.append("</testsuite>")
    path.write_text("\n".join(lines) + "\n")


@dataclass
class Target:
    """One implementation under test, and which kinds of test apply to it."""

    label: str
    codec: Requester
    decode: bool
    encode: bool


def run_targets(
    targets: list[Target],
    property_codecs: Codecs | None,
    examples: int,
    failure_list: Path | None,
    junit: Path | None,
    quiet: bool = False,
    update: bool = False,
    agreement: Codecs | None = None,
) -> int:
    entries = load()
    results: list[Result] = []
    several = len(targets) > 1
    total = sum(len(entries) * 2 for _ in targets) + (4 if property_codecs else 0)
    total += (len(entries) + 2) * (len(agreement.exact()) - 1) if agreement is not None else 0
    progress = Progress(total)
    for t in targets:
        for r in corpus_tests(t.codec, entries, t.decode, t.encode, stream=t.label != "reader"):
            if several:
                r.name = f"{t.label}/{r.name}"
            results.append(r)
            progress.step(r)
    if agreement is not None:
        for r in agreement_tests(agreement, entries):
            results.append(r)
            progress.step(r)
    if property_codecs is not None:
        for r in property_tests(property_codecs, examples):
            results.append(r)
            progress.step(r)
    progress.end()
    if update and failure_list is not None:
        print(write_failure_list(failure_list, results))
        return 0
    problems, final = judge(results, read_failure_list(failure_list))
    if junit is not None:
        write_junit(junit, "ob3d-conformance", final)
    for p in problems:
        print(f"FAILED {p}")
    if not quiet:
        for r in final:
            if ".Property." in r.name:
                print(f"{r.name}: {r.detail}")
    restarts = sum(t.codec.restarts for t in targets)
    if restarts:
        print(f"testee restarts: {restarts}")
    passed = sum(r.outcome == "passed" for r in final)
    failed = sum(r.outcome == "failed" for r in final) + sum("no such test" in p for p in problems)
    skipped = sum(r.outcome == "skipped" for r in final)
    print(f"{passed} passed, {failed} failed, {skipped} skipped")
    return 0 if not problems else 1


def run_cli(
    reader: str | None,
    writer: str | None,
    testee: str | None,
    codec: str | None,
    failure_list: Path | None,
    junit: Path | None,
    examples: int,
    update: bool = False,
) -> int:
    from .suite import ALL, close, our_codecs

    targets: list[Target] = []
    property_codecs: Codecs | None = None
    opened: list[Codecs] = []
    if reader:
        targets.append(Target("reader", InProcess(reader_command(reader)), decode=True, encode=False))
    if writer:
        targets.append(Target("writer", InProcess(writer_command(writer)), decode=False, encode=True))
    if testee:
        t = Testee(shlex.split(testee), timeout=TIMEOUT)
        targets.append(Target("testee", t, decode=True, encode=True))
        ours = our_codecs(("python",))
        opened.append(ours)
        property_codecs = Codecs({"python": ours.members["python"], "testee": t})
    if codec:
        names = tuple(n for n in ALL if n != "oracle") if codec == "all" else (codec,)
        ours = our_codecs(names)
        opened.append(ours)
        for name, c in ours.all():
            targets.append(Target(name, c, decode=True, encode=True))
        if codec == "all":
            everything = our_codecs(ALL)
            opened.append(everything)
            property_codecs = everything
    try:
        # our codecs agree with each other exactly, where a third-party reader need only conform
        return run_targets(targets, property_codecs, examples, failure_list, junit, update=update,
                           agreement=property_codecs if codec == "all" else None)
    finally:
        for group in opened:
            close(group)
