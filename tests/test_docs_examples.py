"""The worked examples of the tool pages are the tools' real output: every
`$ command` line of a fenced block in docs/*.md whose files are here is run
from the checkout, and what follows it (up to the next `$` line) must be
exactly what it prints, standard output then standard error."""

from __future__ import annotations

import re
import shlex
import subprocess

import pytest
from conftest import REPO

FENCE = re.compile(r"^```[a-z]*\n(.*?)^```", re.M | re.S)


def examples() -> list[tuple[str, str, str]]:
    out = []
    for page in sorted((REPO / "docs").glob("*.md")):
        for block in FENCE.findall(page.read_text(encoding="utf-8")):
            lines = block.splitlines()
            starts = [i for i, line in enumerate(lines) if line.startswith("$ ")]
            for k, i in enumerate(starts):
                if not lines[i].startswith("$ ob3d "):
                    continue  # the tools' examples; a shell's own (`echo $?`) depend on what came before
                end = starts[k + 1] if k + 1 < len(starts) else len(lines)
                expected = "\n".join(lines[i + 1 : end]).rstrip("\n")
                out.append((page.name, lines[i][2:], expected))
    return out


def _files_here(command: str) -> bool:
    """Whether every file the command names exists (an example on a user's own file is not run)."""
    words = [w for w in shlex.split(command.split("|")[0]) if "/" in w or w.endswith((".ob3d", ".obj", ".gltf"))]
    return all((REPO / w).exists() for w in words)


CASES = [e for e in examples() if _files_here(e[1])]


def test_the_tool_pages_have_examples_that_run_here() -> None:
    pages = {page for page, _, _ in CASES}
    assert "show.md" in pages, pages
    if (REPO.parent / "shared").is_dir():
        assert "iff.md" in pages, pages


@pytest.mark.parametrize(("page", "command", "expected"), CASES, ids=[f"{p}: {c[:50]}" for p, c, _ in CASES])
def test_a_documented_example_prints_what_the_page_says(page: str, command: str, expected: str) -> None:
    done = subprocess.run(["bash", "-c", command], cwd=REPO, capture_output=True, text=True)
    assert (done.stdout + done.stderr).rstrip("\n") == expected, f"{page}: {command}"
