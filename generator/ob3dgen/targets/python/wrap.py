"""Long lines of generated Python, broken the way ruff's formatter breaks them.

A template writes a schema-sized list (the float kinds, a record's fields) on
one line; with enough kinds or fields that line passes the 120 columns the
checked-in package is linted at.  Rather than guess in each template where a
list may grow, the emitter breaks, after rendering, every line that is too
long at its outermost bracket: one item a line, a trailing comma, the
closing bracket back at the line's indent, and again inside an item that is
still too long.  Lines that fit are left as they are, so output that fits
today does not change.
"""

from __future__ import annotations

import io
import itertools
import textwrap
import tokenize

LIMIT = 120
OPENERS, CLOSERS = "([{", ")]}"


def _outer_bracket(line: str) -> tuple[int, int, list[int]] | None:
    """The columns of the first bracket opened at depth 0 and its match, and
    of the commas directly inside it; None if the line does not tokenize as
    one logical line or has no bracket with items."""
    try:
        tokens = list(tokenize.generate_tokens(io.StringIO(line + "\n").readline))
    except (tokenize.TokenError, SyntaxError, IndentationError):
        return None
    depth, start = 0, -1
    commas: list[int] = []
    for tok in tokens:
        if tok.type == tokenize.NEWLINE or tok.type == tokenize.NL:
            break
        if tok.type != tokenize.OP:
            continue
        if tok.string in OPENERS:
            if depth == 0 and start < 0:
                start = tok.start[1]
            depth += 1
        elif tok.string in CLOSERS:
            depth -= 1
            if depth == 0 and start >= 0:
                return (start, tok.start[1], commas) if commas or tok.start[1] > start + 1 else None
        elif tok.string == "," and depth == 1 and start >= 0:
            commas.append(tok.start[1])
    return None


def wrap_line(line: str, limit: int = LIMIT) -> list[str]:
    """One line as the lines it breaks into.

    >>> wrap_line("    return (a, b)", limit=12)
    ['    return (', '        a,', '        b,', '    )']
    >>> wrap_line('x = f(item, ("k", "v"))', limit=12)
    ['x = f(', '    item,', '    (', '        "k",', '        "v",', '    ),', ')']
    >>> wrap_line('s = "(a, b, c)"', limit=5)
    ['s = "(a, b, c)"']
    >>> wrap_line("short", limit=10)
    ['short']
    >>> wrap_line("# a comment too long", limit=12)
    ['# a comment', '# too long']
    """
    if len(line) <= limit:
        return [line]
    if line.lstrip().startswith("#"):  # a comment line (the provenance header): broken at spaces
        indent = line[: len(line) - len(line.lstrip())]
        words = line.lstrip()[1:].strip()
        return textwrap.wrap(words, limit, initial_indent=indent + "# ", subsequent_indent=indent + "# ") or [line]
    found = _outer_bracket(line)
    if found is None:
        return [line]
    start, end, commas = found
    indent = line[: len(line) - len(line.lstrip())]
    bounds = [start, *commas, end]
    items = [line[a + 1 : b].strip() for a, b in itertools.pairwise(bounds)]
    items = [i for i in items if i]  # a trailing comma leaves an empty last item
    inner = indent + "    "
    out = [line[: start + 1]]
    for item in items:
        out.extend(wrap_line(f"{inner}{item},", limit))
    out.extend(wrap_line(indent + line[end:], limit))
    return out


def wrapped(text: str, limit: int = LIMIT) -> str:
    """Every line of a module that is too long, broken (see wrap_line).

    >>> wrapped("a = 1\\nb = (x, y)\\n", limit=8)
    'a = 1\\nb = (\\n    x,\\n    y,\\n)\\n'
    """
    lines = text.splitlines()
    if all(len(line) <= limit for line in lines):
        return text
    inside = _string_lines(text)
    return "".join(
        line + "\n" for k, raw in enumerate(lines, 1) for line in ([raw] if k in inside else wrap_line(raw, limit))
    )


def _string_lines(text: str) -> set[int]:
    """The lines a multi-line string (a docstring) continues on: their text is
    the string's, never broken.

    >>> q = '"' * 3
    >>> sorted(_string_lines("x = 1\\ny = " + q + "a\\n(b, c)\\n" + q + "\\n"))
    [3, 4]
    """
    out: set[int] = set()
    for tok in tokenize.generate_tokens(io.StringIO(text).readline):
        if tok.type == tokenize.STRING and tok.end[0] > tok.start[0]:
            out.update(range(tok.start[0] + 1, tok.end[0] + 1))
    return out
