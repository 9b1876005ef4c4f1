"""`ob3d iff FILE`: the IFF-85 structure of any IFF file, and its first defect.

The walker knows the container rules of EA IFF-85 ("EA IFF 85: Standard for
Interchange Format Files", 1985), not any one form: groups FORM, LIST, CAT
and PROP with their nesting rules, chunk IDs, sizes and pad bytes.  It lists
what it could read up to the first defect and then names that defect in the
codecs' error line form, ``category at offset N: message``, so a file from
another program (an ILBM image, a LightWave object) can be inspected and an
OB3D file's framing checked before its contents are.  Given a schema, the
chunks of its form are named with their meaning and record counts.

The IFF-85 rules it checks, each with the clause it comes from:

- an ID is four characters 0x20..0x7E without a leading space (IDs, "Chunks");
- a size is a LONG: 2^31 and up is negative, so invalid ("Chunks");
- a chunk of odd size is followed by a pad byte, inside its group ("Chunks");
- the file is one FORM, LIST or CAT ("Data Sections"; "Group FORM");
- a FORM's type, and a PROP's, is upper-case letters, digits and trailing
  spaces, and not a group ID ("Group FORM");
- FOR1..FOR9, LIS1..LIS9 and CAT1..CAT9 are reserved IDs;
- a FORM holds data chunks and FORM, LIST or CAT groups, never a PROP; a CAT
  holds only groups; a LIST holds PROPs first and then groups; a PROP holds
  only data chunks ("Group CAT", "Group LIST", "Group PROP");
- a CAT's or LIST's contents type is the type of every FORM (and PROP) it
  holds, unless it is "JJJJ", the wildcard ("Group CAT").
"""

from __future__ import annotations

import struct
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

from ob3dgen.schema.model import Schema

GROUPS = (b"FORM", b"LIST", b"CAT ", b"PROP")
RESERVED = tuple(p + bytes([d]) for p in (b"FOR", b"LIS", b"CAT") for d in b"123456789")
WILDCARD = b"JJJJ"
# IFF-85 sets no bound on nesting, and real files nest a few groups deep; a file that nests
# deeper than this (12 bytes a level is enough to try) is walked no further, with a line
# saying so, rather than exhausting the stack of this walker, of its text and of its JSON
MAX_DEPTH = 256


@dataclass
class Node:
    """A chunk or a group: where it starts, its ID, size, and for a group its
    type and members."""

    offset: int
    id: bytes
    size: int
    type: bytes | None = None  # a group's form or contents type
    members: list[Node] = field(default_factory=list)
    padded: bool = False  # an odd-sized chunk followed by its pad byte
    meaning: str = ""  # from the schema, for the chunks of its form

    def as_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"offset": self.offset, "id": shown(self.id), "size": self.size}
        if self.type is not None:
            out["type"] = shown(self.type)
            out["members"] = [m.as_json() for m in self.members]
        if self.padded:
            out["pad"] = True
        if self.meaning:
            out["meaning"] = self.meaning
        return out


@dataclass(frozen=True)
class Defect:
    category: str
    offset: int
    message: str

    def __str__(self) -> str:
        return f"{self.category} at offset {self.offset}: {self.message}"


class _Stop(Exception):
    def __init__(self, defect: Defect) -> None:
        self.defect = defect


def shown(ident: bytes) -> str:
    """An ID as text: printable ASCII as it is, other bytes as \\xNN."""
    return "".join(chr(b) if 0x20 <= b <= 0x7E else f"\\x{b:02x}" for b in ident)


def _id_problem(ident: bytes) -> str | None:
    if any(not 0x20 <= b <= 0x7E for b in ident):
        return "has a byte outside 0x20..0x7E"
    if ident[:1] == b" ":
        return "starts with a space"
    return None


def _type_problem(ident: bytes) -> str | None:
    problem = _id_problem(ident)
    if problem:
        return problem
    if ident in GROUPS or ident in RESERVED:
        return "is a group ID"
    body = ident.rstrip(b" ")
    if not all(0x41 <= b <= 0x5A or 0x30 <= b <= 0x39 for b in body):
        return "is not upper-case letters and digits"
    return None


class Walker:
    """Walks one IFF file; ``root`` is what was read, ``defect`` the first problem."""

    def __init__(self, data: bytes, schema: Schema | None = None) -> None:
        self.data = data
        self.schema = schema
        self.root: Node | None = None
        self.defect: Defect | None = None

    def fail(self, category: str, offset: int, message: str) -> None:
        raise _Stop(Defect(category, offset, message))

    def walk(self) -> Walker:
        try:
            self._top()
        except _Stop as stop:
            self.defect = stop.defect
        return self

    def _header(self, at: int, end: int, inside: str) -> tuple[bytes, int]:
        if end - at < 8:
            self.fail("truncated", at, f"{end - at} bytes cannot hold a chunk header {inside}")
        ident, size = self.data[at : at + 4], struct.unpack_from(">I", self.data, at + 4)[0]
        problem = _id_problem(ident)
        if problem:
            self.fail("bad-form", at, f"chunk ID '{shown(ident)}' {problem}")
        if ident in RESERVED:
            self.fail("bad-form", at, f"'{shown(ident)}' is a reserved ID (IFF-85 keeps FOR1..9, LIS1..9, CAT1..9)")
        if size >= 1 << 31:
            self.fail("bad-size", at + 4, f"{shown(ident)} ckSize {size} is negative as a LONG")
        return ident, size

    def _top(self) -> None:
        data = self.data
        ident, size = self._header(0, len(data), "at the start")
        if ident not in (b"FORM", b"LIST", b"CAT "):
            self.fail("bad-form", 0, f"not an IFF file: it starts with '{shown(ident)}', not FORM, LIST or CAT")
        self.root = Node(0, ident, size)
        end = 8 + size
        if end > len(data):
            self.fail("truncated", 4, f"{shown(ident)} ckSize {size} claims {end - len(data)} bytes more than the file")
        self._group(self.root, None)
        pad = end + (size & 1)
        if size & 1 and pad <= len(data):
            self.root.padded = True
        if len(data) > pad:
            self.fail("bad-size", pad, f"{len(data) - pad} bytes after the {shown(ident)}")

    def _group(self, node: Node, parent: Node | None, depth: int = 1) -> None:
        at, ident, size = node.offset, node.id, node.size
        if depth > MAX_DEPTH:
            self.fail("limit", at, f"groups nested more than {MAX_DEPTH} deep: the walk stops here")
        if size < 4:
            self.fail("bad-size", at + 4, f"{shown(ident)} ckSize {size} cannot hold its type")
        kind = self.data[at + 8 : at + 12]
        node.type = kind
        if ident in (b"FORM", b"PROP"):
            problem = _type_problem(kind)
            if problem:
                self.fail("bad-form", at + 8, f"{shown(ident)} type '{shown(kind)}' {problem}")
        else:
            problem = _id_problem(kind)
            if problem:
                self.fail("bad-form", at + 8, f"{shown(ident)} contents type '{shown(kind)}' {problem}")
        if parent is not None and parent.id in (b"CAT ", b"LIST") and parent.type != WILDCARD and ident != b"LIST":
            if ident != b"CAT " and kind != parent.type:
                self.fail("bad-form", at + 8, f"{shown(ident)} {shown(kind)} in a {shown(parent.id).strip()} of "
                          f"{shown(parent.type or b'')} (its contents type is each member's, unless JJJJ)")  # fmt: skip
        end = at + 8 + size
        pos = at + 12
        seen_group = False
        while pos < end:
            child_id, child_size = self._header(pos, end, f"in {shown(ident)} {shown(kind)}")
            child = Node(pos, child_id, child_size)
            child_end = pos + 8 + child_size
            if child_end > end:
                self.fail("bad-size", pos + 4, f"{shown(child_id)} ckSize {child_size} runs past the end of the "
                          f"{shown(ident).strip()} at {end}")  # fmt: skip
            self._place(node, child, seen_group)
            seen_group = seen_group or child_id in (b"FORM", b"LIST", b"CAT ")
            node.members.append(child)
            if child_id in GROUPS:
                self._group(child, node, depth + 1)
            elif self.schema is not None and ident == b"FORM" and kind == self.schema.container.form_type.encode():
                child.meaning = self._meaning(child)
            pos = child_end
            if child_size & 1:
                if pos >= end:
                    self.fail("bad-size", pos, f"{shown(child_id)}: its pad byte lies outside the "
                              f"{shown(ident).strip()}, whose ckSize is odd")  # fmt: skip
                child.padded = True
                pos += 1

    def _place(self, group: Node, child: Node, seen_group: bool) -> None:
        """The nesting rules: which chunks a group of each kind may hold."""
        g, c = shown(group.id).strip(), shown(child.id).strip()
        is_group = child.id in (b"FORM", b"LIST", b"CAT ")
        if child.id == b"PROP" and group.id != b"LIST":
            self.fail("bad-form", child.offset, f"a PROP in a {g}: only a LIST holds PROPs")
        if group.id == b"LIST" and child.id == b"PROP" and seen_group:
            self.fail("bad-form", child.offset, "a PROP after a group in a LIST: PROPs come first")
        if group.id in (b"CAT ", b"LIST") and not is_group and child.id != b"PROP":
            self.fail("bad-form", child.offset, f"a data chunk {c} in a {g}: it holds only groups")
        if group.id == b"PROP" and (is_group or child.id == b"PROP"):
            self.fail("bad-form", child.offset, f"a {c} in a PROP: it holds only data chunks")

    def _meaning(self, chunk: Node) -> str:
        assert self.schema is not None
        for c in self.schema.chunks:
            if c.name.encode("latin-1") == chunk.id:
                doc = c.doc.split(". ")[0].rstrip(".")
                if c.layout != "counted" or c.count_type is None:
                    return doc
                width = c.count_type.size
                body = self.data[chunk.offset + 8 : chunk.offset + 8 + chunk.size]
                if len(body) < width:
                    return doc
                n = int.from_bytes(body[:width], "big")
                return f"{doc} ({n} record{'' if n == 1 else 's'})"
        return "not defined by the schema"


def walk(data: bytes, schema: Schema | None = None) -> Walker:
    return Walker(data, schema).walk()


def lines(node: Node, depth: int = 0) -> Iterator[str]:
    """The tree as text: one line per chunk, members indented under their group."""
    ident = shown(node.id)
    what = f"{ident} {shown(node.type)}" if node.type is not None else ident
    pad = " +pad" if node.padded else ""
    meaning = f"  {node.meaning}" if node.meaning else ""
    yield f"{'  ' * depth + what:<22} {node.size:>9} bytes at {node.offset}{pad}{meaning}"
    for m in node.members:
        yield from lines(m, depth + 1)
