"""The worked examples of the docs: every `$ ob3d ...` line of a fenced block
in docs/*.md whose files are in the checkout, with the output the page shows
after it (up to the next `$` line or the fence's end).

tests/site/test_docs_examples.py runs each and compares; `ob3d refresh`
rewrites each page's shown output with what the command prints now, so
that a schema revision that changes an example (a new PREF variable in
`ob3d info`'s settings line) needs no hand edit of the page.
"""

from __future__ import annotations

import re
import shlex
import subprocess
from dataclasses import dataclass
from pathlib import Path

FENCE = re.compile(r"^```[a-z]*\n(.*?)^```", re.M | re.S)


@dataclass(frozen=True)
class Example:
    page: Path
    command: str  # without the leading "$ "
    shown: str  # the output the page shows
    start: int  # offsets of `shown` in the page's text
    end: int


def examples(page: Path) -> list[Example]:
    text = page.read_text(encoding="utf-8")
    out = []
    for block in FENCE.finditer(text):
        body, base = block.group(1), block.start(1)
        lines = body.splitlines(keepends=True)
        offsets = [base]
        for line in lines:
            offsets.append(offsets[-1] + len(line))
        starts = [i for i, line in enumerate(lines) if line.startswith("$ ")]
        for k, i in enumerate(starts):
            if not lines[i].startswith("$ ob3d "):
                continue  # a shell's own lines (`echo $?`) depend on what came before
            end = starts[k + 1] if k + 1 < len(starts) else len(lines)
            shown = "".join(lines[i + 1 : end]).rstrip("\n")
            out.append(Example(page, lines[i][2:].rstrip("\n"), shown, offsets[i + 1], offsets[i + 1] + len(shown)))
    return out


def runnable(example: Example, root: Path) -> bool:
    """Whether every file the command names is here (an example on a user's own file is not run)."""
    words = shlex.split(example.command.split("|")[0])
    named = [w for w in words if "/" in w or w.endswith((".ob3d", ".obj", ".gltf"))]
    return all((root / w).exists() for w in named)


def output(example: Example, root: Path) -> str:
    """What the command prints from the checkout, standard output then standard error."""
    done = subprocess.run(["bash", "-c", example.command], cwd=root, capture_output=True, text=True, timeout=120)
    return (done.stdout + done.stderr).rstrip("\n")


def refreshed(page: Path, root: Path) -> str:
    """The page with every runnable example's output as the command prints it now."""
    text = page.read_text(encoding="utf-8")
    for ex in sorted((e for e in examples(page) if runnable(e, root)), key=lambda e: e.start, reverse=True):
        now, end = output(ex, root), ex.end
        if now and not ex.shown:
            now += "\n"  # the next line started where the empty output was
        elif ex.shown and not now:
            end += 1  # the shown output's own line goes too
        text = text[: ex.start] + now + text[end:]
    return text


def pages(root: Path) -> list[Path]:
    return sorted((root / "docs").glob("*.md"))
