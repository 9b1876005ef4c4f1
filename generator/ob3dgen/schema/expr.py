"""The count expression language of the schema.

Grammar (whitespace between tokens is ignored)::

    expr   := term ('+' term)*
    term   := atom ('*' atom)*
    atom   := INTEGER | NAME | 'ctx.' NAME | '(' expr ')'

A bare NAME is an earlier integer field of the same tag or record; a
``ctx.NAME`` is a record state variable.  The parser knows nothing of the
schema: the loader's passes resolve the names.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, TypeAlias


@dataclass(frozen=True)
class Num:
    value: int


@dataclass(frozen=True)
class FieldRef:
    """A field of the same tag or record, read earlier."""

    name: str


@dataclass(frozen=True)
class CtxRef:
    """A record state variable (``ctx.cols``)."""

    name: str


@dataclass(frozen=True)
class BinOp:
    op: str  # '+' or '*'
    left: Expr
    right: Expr


Expr: TypeAlias = Num | FieldRef | CtxRef | BinOp


class ExprError(ValueError):
    def __init__(self, text: str, column: int, message: str) -> None:
        super().__init__(f"{message} at character {column + 1} of {text!r}")
        self.column = column


_TOKEN = re.compile(
    r"\s*(?:(?P<num>[0-9]+)|(?P<ctx>ctx\.[A-Za-z_][A-Za-z0-9_]*)"
    r"|(?P<name>[A-Za-z_][A-Za-z0-9_]*)|(?P<op>[-+*/()]))"
)


def parse(text: str) -> Expr:
    """Parse a count expression.

    >>> parse("ctx.size * 2")
    BinOp(op='*', left=CtxRef(name='size'), right=Num(value=2))
    >>> parse("NumColours*3")
    BinOp(op='*', left=FieldRef(name='NumColours'), right=Num(value=3))
    """
    tokens: list[tuple[str, str, int]] = []
    pos = 0
    while pos < len(text):
        if text[pos:].strip() == "":
            break
        match = _TOKEN.match(text, pos)
        if match is None or match.lastgroup is None:
            raise ExprError(text, pos, "unexpected character")
        kind = match.lastgroup
        tokens.append((kind, match.group(kind), match.start(kind)))
        pos = match.end()
    parser = _Parser(text, tokens)
    result = parser.expr()
    if parser.index != len(tokens):
        kind, value, column = tokens[parser.index]
        what = f"operator {value!r} is not allowed" if kind == "op" else f"unexpected {value!r}"
        raise ExprError(text, column, what)
    return result


class _Parser:
    def __init__(self, text: str, tokens: list[tuple[str, str, int]]) -> None:
        self.text = text
        self.tokens = tokens
        self.index = 0

    def _peek(self) -> tuple[str, str, int] | None:
        return self.tokens[self.index] if self.index < len(self.tokens) else None

    def expr(self) -> Expr:
        left = self.term()
        while (tok := self._peek()) is not None and tok[1] == "+":
            self.index += 1
            left = BinOp("+", left, self.term())
        return left

    def term(self) -> Expr:
        left = self.atom()
        while (tok := self._peek()) is not None and tok[1] == "*":
            self.index += 1
            left = BinOp("*", left, self.atom())
        return left

    def atom(self) -> Expr:
        tok = self._peek()
        if tok is None:
            raise ExprError(self.text, len(self.text), "expression ends too soon")
        kind, value, column = tok
        self.index += 1
        if kind == "num":
            return Num(int(value))
        if kind == "ctx":
            return CtxRef(value[4:])
        if kind == "name":
            return FieldRef(value)
        if value == "(":
            inner = self.expr()
            close = self._peek()
            if close is None or close[1] != ")":
                raise ExprError(self.text, column, "unclosed parenthesis")
            self.index += 1
            return inner
        raise ExprError(self.text, column, f"operator {value!r} is not allowed here")


def names(expr: Expr) -> tuple[list[str], list[str]]:
    """The field names and state names an expression reads, in order."""
    fields: list[str] = []
    ctx: list[str] = []

    def walk(node: Expr) -> None:
        if isinstance(node, FieldRef):
            fields.append(node.name)
        elif isinstance(node, CtxRef):
            ctx.append(node.name)
        elif isinstance(node, BinOp):
            walk(node.left)
            walk(node.right)

    walk(expr)
    return fields, ctx


def linear_field(expr: Expr) -> tuple[str, int] | None:
    """``FIELD`` or ``FIELD * K`` (either order) -> (FIELD, K); else None.

    >>> linear_field(parse("numpts"))
    ('numpts', 1)
    >>> linear_field(parse("3 * n"))
    ('n', 3)
    >>> linear_field(parse("ctx.cols")) is None
    True
    """
    if isinstance(expr, FieldRef):
        return expr.name, 1
    if isinstance(expr, BinOp) and expr.op == "*":
        if isinstance(expr.left, FieldRef) and isinstance(expr.right, Num):
            return expr.left.name, expr.right.value
        if isinstance(expr.right, FieldRef) and isinstance(expr.left, Num):
            return expr.right.name, expr.left.value
    return None


def evaluate(expr: Expr, ctx: Mapping[str, int | None], fields: Mapping[str, Any] | None = None) -> int | None:
    """Evaluate a count: ``ctx`` holds record state, ``fields`` the fields read
    so far.  None when a state variable it reads is unset (its size cannot be
    known here, R18).

    >>> evaluate(parse("ctx.size * 2"), {"size": 3})
    6
    >>> evaluate(parse("ctx.numpts"), {"numpts": None}) is None
    True
    >>> evaluate(parse("n * 3"), {}, {"n": 2})
    6
    """
    if isinstance(expr, Num):
        return expr.value
    if isinstance(expr, CtxRef):
        return ctx.get(expr.name)
    if isinstance(expr, FieldRef):
        if fields is None:
            raise KeyError(expr.name)
        return int(fields[expr.name])
    left, right = evaluate(expr.left, ctx, fields), evaluate(expr.right, ctx, fields)
    if left is None or right is None:
        return None
    return left + right if expr.op == "+" else left * right


def render(expr: Expr, ctx_prefix: str = "ctx.", field_prefix: str = "") -> str:
    """Source text of an expression with chosen prefixes for names.

    Parentheses stand only where precedence needs them (a sum inside a
    product), so no target's linter sees redundant ones.

    >>> render(parse("ctx.size * 2"), ctx_prefix="st_")
    'st_size * 2'
    >>> render(parse("ctx.a + 1"))
    'ctx.a + 1'
    >>> render(parse("(ctx.a + 1) * 2 + ctx.b * (3 + ctx.c)"))
    '(ctx.a + 1) * 2 + ctx.b * (3 + ctx.c)'
    """
    if isinstance(expr, Num):
        return str(expr.value)
    if isinstance(expr, CtxRef):
        return f"{ctx_prefix}{expr.name}"
    if isinstance(expr, FieldRef):
        return f"{field_prefix}{expr.name}"

    def side(e: Expr) -> str:
        text = render(e, ctx_prefix, field_prefix)
        return f"({text})" if expr.op == "*" and isinstance(e, BinOp) and e.op == "+" else text

    return f"{side(expr.left)} {expr.op} {side(expr.right)}"
