"""The worked examples of the tool pages are the tools' real output: every
`$ command` line of a fenced block in docs/*.md whose files are here is run
from the checkout, and what follows it (up to the next `$` line) must be
exactly what it prints, standard output then standard error."""

from __future__ import annotations

import re
import struct
import subprocess
from pathlib import Path

import pytest
from conftest import REPO
from ob3dgen.targets import BUILT
from ob3dtools import docexamples

CASES = [
    (page.name, ex.command, ex.shown)
    for page in docexamples.pages(REPO)
    for ex in docexamples.examples(page)
    if docexamples.runnable(ex, REPO)
]


def test_the_tool_pages_have_examples_that_run_here() -> None:
    pages = {page for page, _, _ in CASES}
    assert "show.md" in pages, pages
    if (REPO.parent / "shared").is_dir():
        assert "iff.md" in pages, pages


@pytest.mark.parametrize(("page", "command", "expected"), CASES, ids=[f"{p}: {c[:50]}" for p, c, _ in CASES])
def test_a_documented_example_prints_what_the_page_says(page: str, command: str, expected: str) -> None:
    done = subprocess.run(["bash", "-c", command], cwd=REPO, capture_output=True, text=True)
    assert (done.stdout + done.stderr).rstrip("\n") == expected, f"{page}: {command}"


def _chunk(cid: bytes, body: bytes) -> bytes:
    return cid + struct.pack(">I", len(body)) + body + (b"\0" if len(body) % 2 else b"")


def _form(*chunks: bytes) -> bytes:
    body = b"OB3D" + b"".join(chunks)
    return b"FORM" + struct.pack(">I", len(body)) + body


def _pref(lines: int, text: bytes) -> bytes:
    return _chunk(b"PREF", struct.pack(">HI", lines, len(text)) + text)


# The files conformance.md's offset table describes, built here from their description.
OFFSET_CASES = [
    _form(_chunk(b"VERT", struct.pack(">III2f", 1, 1, 0x00010000, 1.0, 2.0))),
    _form(_pref(3, b"TIMEUNITS=FRAMES\nCOORFLOAT=FOO\n")),
    _form(_pref(2, b"TIMEUNITS=FRAMES\nCOORFLOAT=FOO\n")),
    _form(_chunk(b"VERT", struct.pack(">III3f", 1, 1, 0x00010000, 1.0, 2.0, 3.0) + b"\0\0")),
    _form(_chunk(b"VERT", struct.pack(">III", 1, 1, 0x00017777))),
    _form(_chunk(b"ZZZZ", b"ab")) + b"\0",
]


def test_the_offset_table_of_conformance_md_is_what_every_codec_prints(tmp_path: Path) -> None:
    """Each row's line is the real codecs' answer for the file the row describes."""
    text = (REPO / "docs" / "conformance.md").read_text(encoding="utf-8")
    rows = re.findall(r"^\| [^|]+ \| `([a-z-]+ at offset \d+: [^`]+)` \|", text, re.MULTILINE)
    assert len(rows) == len(OFFSET_CASES)
    for k, (data, line) in enumerate(zip(OFFSET_CASES, rows, strict=True)):
        path = tmp_path / f"case{k}.ob3d"
        path.write_bytes(data)
        for codec in ("python", *BUILT):
            done = subprocess.run(["ob3d", "decode", "--codec", codec, str(path)], capture_output=True, text=True)
            assert done.returncode == 1 and done.stderr.strip() == line, (codec, k, done.stderr)
    # a repeated PREF name: the later value counts, even after a bad one
    good = tmp_path / "repeated.ob3d"
    good.write_bytes(_form(_pref(2, b"COORFLOAT=FOO\nCOORFLOAT=IEEEDOUBLE\n")))
    assert subprocess.run(["ob3d", "decode", str(good)], capture_output=True).returncode == 0


def test_the_example_of_ob3d_json_md_is_what_every_codec_writes_and_reads(tmp_path: Path) -> None:
    """The page's example text, and the bytes its prose describes (built here from that
    description): every codec encodes the one to the other and decodes the bytes to
    exactly that text, the canonical one."""
    page = (REPO / "docs" / "ob3d-json.md").read_text(encoding="utf-8")
    example = page.split("## Example", 1)[1]
    text = example.split("```\n", 2)[1]
    prefs = b"COORFLOAT=IEEEDOUBLE\nATTFLOAT=UBYTE\n"
    chunks = [
        _chunk(b"PREF", struct.pack(">HI", 2, len(prefs)) + prefs),
        _chunk(b"VERT", struct.pack(">III3d", 1, 1, 0x00010000, 1.0, -0.0, 2.5)),
        _chunk(b"ATTR", struct.pack(">IIIHI4B", 1, 2, 0x00080000, 4, 0x00080001, 1, 2, 3, 255)),
        _chunk(b"ZZZZ", b"abc"),
    ]
    data = _form(*chunks)
    assert struct.unpack(">I", data[4:8])[0] == 140 and [len(c) for c in chunks] == [8 + 42, 8 + 36, 8 + 22, 8 + 4]
    src, doc = tmp_path / "example.json", tmp_path / "example.ob3d"
    src.write_text(text)
    doc.write_bytes(data)
    for codec in ("python", *BUILT):
        out = tmp_path / f"{codec}.ob3d"
        made = subprocess.run(["ob3d", "encode", "--codec", codec, str(src), "-o", str(out)], capture_output=True)
        assert made.returncode == 0 and out.read_bytes() == data, (codec, made.stderr)
        read = subprocess.run(["ob3d", "decode", "--codec", codec, str(doc)], capture_output=True, text=True)
        assert read.stdout == text, codec


def test_refresh_writes_what_a_stale_example_prints_now(tmp_path: Path) -> None:
    """`ob3d refresh` rewrites an example's shown output, and only that: a schema
    revision that changes what a tool prints needs no hand edit of the page."""
    from ob3dtools import docexamples

    page = tmp_path / "docs" / "page.md"
    page.parent.mkdir()
    before = "Text.\n\n```\n$ ob3d tags VERT_Position\nan old answer\n$ echo kept\nkept\n```\n\nMore text.\n"
    page.write_text(before)
    after = docexamples.refreshed(page, tmp_path)
    head, tail = before.split("an old answer\n")
    assert after.startswith(head) and after.endswith(tail)
    shown = after[len(head) : -len(tail)]
    # VERT_Position is the spec's first VERT tag, VERT_TagBase + 0 (R15)
    assert shown.startswith("0x00010000  VERT_Position") and shown.endswith("\n") and shown.count("\n") == 1
    # an example whose page shows nothing gets its output on lines of their own
    page.write_text("```\n$ ob3d tags VERT_Position\n```\n")
    assert docexamples.refreshed(page, tmp_path).startswith("```\n$ ob3d tags VERT_Position\n0x00010000  VERT_Position")
