"""`ob3d schema bump`: raise a schema's version the way docs/revisions.md says,
in its own text, so that its comments and layout stay as they are.

The version is revision.errata_level.  A breaking change raises the
revision; every change raises the errata level, which follows the errata:
it becomes the number of the highest erratum the new history entry names
(R39 gives 39), or the old level plus one if that is not higher.  The new
history entry goes last in `history:` (oldest first).
"""

from __future__ import annotations

import re
import textwrap
from collections.abc import Sequence
from dataclasses import dataclass


class BumpError(ValueError):
    """The text is not laid out as a schema's `schema:` block is."""


@dataclass(frozen=True)
class Bumped:
    text: str
    old_version: str
    new_version: str


def _line(text: str, key: str) -> re.Match[str]:
    found = re.search(rf"^  {key}: *\"?([0-9.]+)\"? *$", text, re.M)
    if found is None:
        raise BumpError(f"no `{key}:` line under `schema:`")
    return found


def _erratum_number(rid: str) -> int:
    digits = re.match(r"R([0-9]+)", rid)
    return int(digits.group(1)) if digits else 0


def bump(text: str, *, revision: bool, summary: str, errata: Sequence[str], date: str) -> Bumped:
    """The schema text with its version raised and a history entry for it."""
    rev, level, version = _line(text, "revision"), _line(text, "errata_level"), _line(text, "version")
    new_rev = int(rev.group(1)) + (1 if revision else 0)
    new_level = max([int(level.group(1)) + 1, *(_erratum_number(r) for r in errata)])
    new_version = f"{new_rev}.{new_level}"
    history = re.search(r"^  history:\n((?:(?:    .*)?\n)*)", text, re.M)
    if history is None:
        raise BumpError("no `history:` list under `schema:`")
    entries = history.group(1).rstrip("\n") + "\n"
    # a folded block scalar: quotes, colons and hashes in the summary stay text
    wrapped = textwrap.fill(summary, width=72, initial_indent=" " * 8, subsequent_indent=" " * 8)
    listed = f"      errata: [{', '.join(errata)}]\n" if errata else ""
    entry = f'    - version: "{new_version}"\n      date: "{date}"\n      summary: >-\n{wrapped}\n{listed}'
    end = history.start(1) + len(entries)
    edits = sorted(
        [
            (rev.span(1), str(new_rev)),
            (level.span(1), str(new_level)),
            (version.span(1), new_version),
            ((end, end), entry),
        ],
        reverse=True,
    )
    for (start, stop), new in edits:
        text = text[:start] + new + text[stop:]
    return Bumped(text, version.group(1), new_version)
