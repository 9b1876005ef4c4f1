"""Pruning a generated module's import lists, for every target alike.

A template imports whatever any schema may need from its runtime; a given
schema uses less, and each language's strictest tools (ruff, clippy -D
warnings, tsc's noUnusedLocals) refuse an unused name.  Each target
describes how it spells an import list (an ``ImportList``); ``prune_imports``
keeps, of each list, the names the rest of the file uses, and drops a list
none of whose names is used.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass


@dataclass(frozen=True)
class ImportList:
    """One language's spelling of an import list."""

    pattern: re.Pattern[str]  # a whole list: its group "names" holds the entries, "module" where from
    split: Callable[[str], list[str]]  # the entries of group "names"
    render: Callable[[str, list[str]], str]  # the list again, of the module and the kept entries
    bound: Callable[[str], str] = lambda entry: entry  # the name an entry binds ("type C" binds C)
    use: str = r"\b"  # what must come before a use of the name (TypeScript: not a member access)


def prune_imports(text: str, syntax: ImportList) -> str:
    r"""Drop the entries of ``syntax``'s import lists that the rest of ``text`` never uses.

    Each target's syntax is in its emitter; tests/compiler/test_targets.py
    checks them all in one table.

    >>> braces = ImportList(re.compile(r"take (?P<module>\w+) \{(?P<names>[^}]*)\}"),
    ...                     lambda n: n.split(), lambda m, n: f"take {m} {{{' '.join(n)}}}")
    >>> prune_imports("take rt {a b c}; a; c", braces)
    'take rt {a c}; a; c'
    >>> prune_imports("take rt {b}; a", braces)  # a list of nothing used goes
    '; a'
    """

    def keep(m: re.Match[str]) -> str:
        rest = text[: m.start()] + text[m.end() :]
        entries = syntax.split(m.group("names"))
        used = [e for e in entries if re.search(rf"{syntax.use}{re.escape(syntax.bound(e))}\b", rest)]
        return syntax.render(m.group("module"), used) if used else ""

    return syntax.pattern.sub(keep, text)


def lines(names: str) -> list[str]:
    """Entries one a line, each ending in a comma."""
    return [x.strip().rstrip(",") for x in names.splitlines()]
