"""`ob3d validate FILE`: the meaning-level rules a file can break and still
decode.

A codec decodes a file whose polygon names vertex 999 of 8, or whose chain
of parent links loops; those are not framing errors, so the codecs keep
them (and round-trip them). This module reports them, from the schema's
own data and never from tag names: every field with a ``ref`` (R22), each
chunk's ``requires`` and each tag's ``requires_before`` (R23), each
chunk's tag list (R19), the tag marked ``keyframe_time`` (R21), and the
repetition of a chunk (R4a).

Each finding has a severity, the rule (an erratum id and a short name), the
byte offset of the tag, record or chunk it concerns, its OB3D-JSON path and
one line of text; they come in file order.
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import ob3d
from ob3dgen.catalog.catalog import finding_forms, findings
from ob3dgen.ir.checks import article
from ob3dgen.schema.model import Chunk, Field, PointRule, Schema, Tag, TagsType

from ob3dtools.values import pairs, positive_number

from .places import Key, Places, places

ERROR, WARNING = "error", "warning"


@dataclass(frozen=True)
class Finding:
    severity: str
    rule: str  # "R22 index", ...
    offset: int
    path: str  # OB3D-JSON pointer: /chunks/3/records/0/tags/1/parent
    message: str

    def __str__(self) -> str:
        return fill(finding_forms()["line"], **{k: str(v) for k, v in dataclasses.asdict(self).items()})

    def as_json(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


@dataclass(frozen=True)
class _Value:
    """One index value met in the file, and where."""

    ref_chunk: str  # the chunk it points into
    key: str | None  # a field of those records it must equal, or None: a record index
    value: int
    at: Key  # the chunk, record or tag it stands in, for its offset
    path: str
    what: str  # the tag (or chunk) and field it stands in, with its index in an array
    home: tuple[str, int] | None  # (chunk, record index in that chunk's array) the value stands in
    reserved: frozenset[int]  # values its enum names, which need no record (R30)
    scalar: bool  # one value, not an array element: a link a chain of records can follow


class Validator:
    def __init__(self, schema: Schema, doc: ob3d.Document, data: bytes) -> None:
        self.schema = schema
        self.doc = doc
        self.data = data
        self._places: Places | None = None  # found only when a finding needs an offset
        self.chunks = {c.name: c for c in schema.chunks}
        self.tags = {t.name: t for t in schema.tags}
        self.enums = {e.name: e for e in schema.enums}
        self.findings: list[Finding] = []
        self.values: list[_Value] = []
        # every chunk ID's records as one array in file order (R4a), and each record's place in it
        self.records: dict[str, list[Any]] = {}
        self.index_of: dict[tuple[int, int], int] = {}
        chunk: Any  # the schema decides its attributes, so they are looked up by name
        for ci, chunk in enumerate(doc.chunks):
            c = self.chunks.get(getattr(chunk, "ID", ""))
            if c is not None and c.layout == "counted":
                array = self.records.setdefault(c.name, [])
                for ri, record in enumerate(chunk.records):
                    self.index_of[(ci, ri)] = len(array)
                    array.append(record)

    def add(self, kind: str, at: Key, path: str, **names: object) -> None:
        """A finding of the catalog's ``kind``, its text filled with ``names``."""
        if self._places is None:
            self._places = places(self.schema, self.doc, self.data)
        words = findings()[kind]
        message = fill(words.text, **{k: str(v) for k, v in names.items()})
        self.findings.append(Finding(words.severity, words.rule, self._places.of(*at) or 0, path, message))

    def run(self) -> list[Finding]:
        self._chunk_rules()
        chunk: Any
        for ci, chunk in enumerate(self.doc.chunks):
            c = self.chunks.get(getattr(chunk, "ID", ""))
            if c is None:
                continue  # a chunk the schema does not define, kept raw
            if c.layout == "single":
                self._record(c, ci, -1, chunk, f"/chunks/{ci}", None)
            else:
                for ri, record in enumerate(chunk.records):
                    home = (c.name, self.index_of[(ci, ri)])
                    self._record(c, ci, ri, record, f"/chunks/{ci}/records/{ri}", home)
        self._indices()
        self._cycles()
        return sorted(self.findings, key=lambda f: f.offset)

    # ------------------------------------------------------------ chunks
    def _chunk_rules(self) -> None:
        present = [getattr(ch, "ID", None) for ch in self.doc.chunks]
        seen: set[str] = set()
        for ci, name in enumerate(present):
            c = self.chunks.get(name or "")
            if c is None:
                continue
            at = (ci,)
            for need in c.requires:
                if need not in present:
                    self.add("presence", at, f"/chunks/{ci}", chunk=c.name, article=article(need), need=need)
            if c.name in seen and c.layout == "counted":
                self.add("repeated", at, f"/chunks/{ci}", chunk=c.name)
            seen.add(c.name)
        self._divisors(present)

    def _divisors(self, present: list[str | None]) -> None:
        """R38: a divisor the PREF chunk writes (TIMEBASE, ATTBASE) is a positive number."""
        if self.schema.pref.chunk not in present:
            return
        ci = present.index(self.schema.pref.chunk)  # a second PREF chunk does not decode
        written = ob3d.settings_of(self.doc).values
        for kind in self.schema.float_kinds:
            value = written.get(kind.divisor or "")
            if kind.divisor is None or value is None or positive_number(value) is not None:
                continue
            self.add("divisor", (ci,), f"/chunks/{ci}", variable=kind.divisor, value=shown(value), floatkind=kind.name)

    # ------------------------------------------------------------ records and tags
    def _record(self, c: Chunk, ci: int, ri: int, obj: Any, path: str, home: tuple[str, int] | None) -> None:
        at = (ci, ri) if ri >= 0 else (ci,)
        time: float | None = None
        values = pairs(obj, c.record)
        for f, v in values:
            if not isinstance(f.type, TagsType):
                self._field_values(c.name, f, v, at, f"{path}/{f.name}", f"{c.name} {f.name}", home)
                continue
            names_before: set[str] = set()
            for ti, tag in enumerate(v):
                t = self.tags.get(getattr(tag, "NAME", ""))
                if t is None:
                    continue
                tpath = f"{path}/{f.name}/{ti}"
                tat = (ci, ri, ti)
                if c.name not in t.chunks:
                    self.add("tag-list", tat, tpath, tag=t.name, chunk=c.name)
                if t.requires_before and t.requires_before not in names_before:
                    self.add("order", tat, tpath, tag=t.name, before=t.requires_before)
                names_before.add(t.name)
                for tf, tv in pairs(tag, t.fields):
                    self._field_values(c.name, tf, tv, tat, f"{tpath}/{tf.name}", f"{t.name} {tf.name}", home)
                if t.keyframe_time:
                    time = self._time(t, tag, time, tat, tpath)
        for rule in c.rules:
            if rule.points is not None:
                self._points(c, rule.points, dict((f.name, v) for f, v in values), at, path)

    def _points(self, c: Chunk, rule: PointRule, values: dict[str, Any], at: Key, path: str) -> None:
        """R23: a cubic spline's points are minimum + n*step, its basis's step (R37)."""
        tags: list[Any] = values[next(x.name for x in c.record if x.is_tags)]
        basis = next((t for t in tags if getattr(t, "NAME", None) == rule.basis_tag), None)
        if basis is None:
            return  # not a cubic spline
        number = int(dict((f.name, v) for f, v in pairs(basis, self.tags[rule.basis_tag].fields))[rule.basis_field])
        ref = next(f for f in self.tags[rule.basis_tag].fields if f.name == rule.basis_field).ref
        assert ref is not None and ref.key is not None
        step = None
        for record in self.records.get(ref.chunk, []):
            fields = {f.name: v for f, v in pairs(record, self.chunks[ref.chunk].record)}
            if int(fields[ref.key]) == number:
                step = int(fields[rule.step])
                break
        if step is None:
            step = dict(rule.steps).get(number)
        if step is None:
            return  # a basis no record defines: the R22 finding says so
        n = len(values[rule.count])
        if n >= rule.minimum and (n == rule.minimum if step == 0 else (n - rule.minimum) % step == 0):
            return
        what = f"{c.name} {rule.count}"
        self.add("spline-points", at, f"{path}/{rule.count}", what=what, count=n, basis=number, minimum=rule.minimum,
                 step=step)  # fmt: skip

    def _time(self, t: Tag, tag: Any, before: float | None, at: Key, path: str) -> float | None:
        v = pairs(tag, t.fields)[0][1]
        now: float | None = v.value  # a whole-number variant's too: one TIMEBASE divides every time alike
        if now is None or (isinstance(now, float) and math.isnan(now)):
            self.add("time-not-number", at, path, tag=t.name)
            return before
        if before is not None and now < before:
            self.add("time-backwards", at, path, tag=t.name)
        return now

    def _field_values(
        self, chunk: str, f: Field, v: Any, at: Key, path: str, what: str, home: tuple[str, int] | None
    ) -> None:
        if f.ref is None:
            return
        target = chunk if f.ref.chunk == "self" else f.ref.chunk
        reserved = frozenset(e.value for e in self.enums[f.enum].values) if f.enum in self.enums else frozenset()
        values = v if isinstance(v, list) else [v]
        for k, x in enumerate(values):
            shown = fill(finding_forms()["element"], what=what, k=str(k)) if isinstance(v, list) else what
            where = f"{path}/{k}" if isinstance(v, list) else path
            scalar = not isinstance(v, list)
            self.values.append(_Value(target, f.ref.key, int(x), at, where, shown, home, reserved, scalar))

    # ------------------------------------------------------------ R22
    def _indices(self) -> None:
        keyed: dict[tuple[str, str], set[int | None]] = {}  # the key values of a chunk's records, found once
        for val in self.values:
            records = self.records.get(val.ref_chunk, [])
            if val.key is None:
                if not 0 <= val.value < len(records):
                    n = len(records)
                    kind = "index-one" if n == 1 else "index-many"
                    if val.ref_chunk not in self.records:
                        kind = "index-absent"
                    self.add(kind, val.at, val.path, what=val.what, value=val.value, chunk=val.ref_chunk, count=n)
                continue
            keys = keyed.get((val.ref_chunk, val.key))
            if keys is None:
                keys = keyed[(val.ref_chunk, val.key)] = {self._key(r, val.ref_chunk, val.key) for r in records}
            if val.value not in keys and val.value not in val.reserved:
                self.add("keyed", val.at, val.path, what=val.what, value=val.value, chunk=val.ref_chunk, key=val.key)

    def _key(self, record: Any, chunk: str, key: str) -> int | None:
        for f, v in pairs(record, self.chunks[chunk].record):
            if f.name == key:
                return int(v)
        return None

    def _cycles(self) -> None:
        """A chain of one-value references from records of a chunk back into the
        same chunk (a parent link, a clone link) must end: a loop has no root."""
        edges: dict[tuple[str, str], dict[int, tuple[int, _Value]]] = {}
        for val in self.values:
            if val.home is None or val.key is not None or not val.scalar or val.home[0] != val.ref_chunk:
                continue
            name = val.what
            edges.setdefault((val.ref_chunk, name), {}).setdefault(val.home[1], (val.value, val))
        for (chunk, what), step in edges.items():
            done: set[int] = set()  # walked from an earlier start: its chain's end is known
            for start in sorted(step):
                # each node is walked once over all starts, so a chain of n links costs n, not n^3
                path: dict[int, int] = {}  # node -> its place on this walk
                node = start
                while node in step and node not in path and node not in done:
                    path[node] = len(path)
                    node = step[node][0]
                done.update(path)
                if node in path:
                    loop = list(path)[path[node] :]
                    first = step[loop[0]][1]
                    chain = finding_forms()["chain-step"].join(str(n) for n in [*loop, loop[0]])
                    self.add("cycle", first.at, first.path, what=what, chunk=chunk, chain=chain)


def shown(value: str) -> str:
    """A PREF value as messages quote it (R31): bytes outside 0x20..0x7E as \\xNN, cut after 32.

    >>> shown("1\\x00" + "9" * 40) == "1\\\\x00" + "9" * 30 + "..."
    True
    """
    text = "".join(c if " " <= c <= "~" else f"\\x{ord(c):02x}" for c in value[:32])
    return text + ("..." if len(value) > 32 else "")


def fill(text: str, **names: str) -> str:
    """A catalog text with each ``{name}`` given replaced (one pass, so a value holding braces stays)."""
    return re.sub(r"\{([a-z]+)\}", lambda m: names.get(m.group(1), m.group(0)), text)


def validate(schema: Schema, data: bytes) -> list[Finding]:
    """The findings of a file the codec decodes; raises ob3d.Ob3dError if it does not."""
    return Validator(schema, ob3d.decode(data), data).run()


def lines(findings: list[Finding]) -> Iterator[str]:
    for f in findings:
        yield str(f)


def findings_of_lines(text: str) -> list[dict[str, object]]:
    """Findings read back from their lines (a codec program's ``validate`` output)."""
    form = re.escape(finding_forms()["line"])
    for name in ("severity", "rule", "offset", "path", "message"):
        group = {"offset": r"\d+", "message": ".*", "path": r"\S+"}.get(name, ".+?")
        form = form.replace(re.escape("{" + name + "}"), f"(?P<{name}>{group})")
    out: list[dict[str, object]] = []
    for line in text.splitlines():
        m = re.fullmatch(form, line)
        if m is None:
            raise ValueError(f"not a finding line: {line!r}")
        found: dict[str, object] = dict(m.groupdict())
        found["offset"] = int(m["offset"])
        out.append(found)
    return out


def concerns(doc: ob3d.Document, path: str) -> dict[str, object]:
    """The chunk ID, record index and tag name a finding's path names (None where it names none)."""
    parts = path.split("/")
    chunk: Any = doc.chunks[int(parts[2])]
    out: dict[str, object] = {"chunk": getattr(chunk, "ID", None), "record": None, "tag": None}
    rest = parts[3:]
    if rest[:1] == ["records"]:
        out["record"] = int(rest[1])
        chunk = chunk.records[int(rest[1])]
        rest = rest[2:]
    if len(rest) >= 2 and rest[1].isdigit():
        tags = getattr(chunk, rest[0], None)
        if isinstance(tags, list) and int(rest[1]) < len(tags):
            out["tag"] = getattr(tags[int(rest[1])], "NAME", None)
    return out
