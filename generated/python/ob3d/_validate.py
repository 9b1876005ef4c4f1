# Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
# Copied from generator/ob3dgen/targets/python/runtime/_validate.py.
"""validate(doc): the meaning-level findings of a decoded document, by the
algorithm every codec shares (docs/validate.md), over the tables the
generator writes into validation.py. Nothing here knows a chunk or tag.

The order: each chunk's presence and repetition rules; then every record's
tags in file order (tag lists, order rules, keyframe times), collecting the
index values; then the indices; then the loops of links into the records'
own chunk; all sorted by byte offset, stably.
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from ._runtime import positive_decimal, shown_value

_SLOT = re.compile(r"\{([a-z]+)\}")


def fill(text: str, **names: object) -> str:
    """A catalog text with each ``{name}`` given replaced."""
    return _SLOT.sub(lambda m: str(names[m.group(1)]) if m.group(1) in names else m.group(0), text)


@dataclass(frozen=True)
class Site:
    """A field whose values index records (R22)."""

    what: str  # "tag field" or "chunk field"
    target: str | None  # the chunk it indexes; None: the one it stands in
    key: str | None  # the target records' field it must equal, or None: a record index
    reserved: frozenset[int]  # values its enum names, needing no record (R30)
    array: bool


@dataclass(frozen=True)
class Finding:
    severity: str  # "error" or "warning"
    rule: str  # an erratum id and a short name: "R22 index"
    offset: int  # of the tag, record or chunk it concerns
    path: str  # its OB3D-JSON pointer
    message: str
    line_form: str = dataclasses.field(default="", repr=False, compare=False)

    def __str__(self) -> str:
        return fill(self.line_form, severity=self.severity, rule=self.rule, offset=self.offset, path=self.path,
                    message=self.message)  # fmt: skip


@dataclass(frozen=True)
class Points:
    """A chunk's point-count rule (R23): its ``count`` array holds minimum + n*step."""

    what: str  # "chunk field"
    count: tuple[str, str]  # (attribute, JSON name) of the counted array
    basis_tag: str
    basis: str  # the attribute of the basis tag's field
    target: str  # the chunk whose records give the step
    key: str  # (attributes of) their basis number
    step: str  # and step
    minimum: int
    steps: Mapping[int, int]  # reserved bases' steps (R37)


@dataclass(frozen=True)
class Tables:
    """What validation.py generates from the schema."""

    texts: Mapping[str, tuple[str, str, str]]  # finding kind -> (severity, rule, text)
    forms: Mapping[str, str]  # element, chain-step, line
    sites: tuple[Site, ...]
    counted: Mapping[str, int]  # chunk IDs whose records are counted -> the size of their count
    tags_field: Mapping[str, tuple[str, str]]  # chunk -> (attribute, JSON name) of its tag list
    record_sites: Mapping[str, tuple[tuple[str, str, int], ...]]  # chunk -> (attribute, name, site)
    tag_sites: Mapping[str, tuple[tuple[str, str, int], ...]]  # tag -> (attribute, name, site)
    keys: Mapping[str, tuple[tuple[str, str], ...]]  # chunk -> (attribute, schema name) of key fields
    requires: Mapping[str, tuple[str, ...]]
    requires_before: Mapping[str, str]
    keyframe: Mapping[str, str]  # tag -> the attribute of its time
    allowed: Mapping[str, frozenset[str]]  # tag -> the chunks that list it
    tags_last: frozenset[str]  # chunks whose tag list is their record's last field
    points: Mapping[str, Points]  # chunk -> its point-count rule
    pref_chunk: str  # the chunk whose lines set the PREF variables
    divisors: tuple[tuple[str, str], ...]  # (PREF variable, the float kind it divides): positive (R38)


@dataclass
class _Value:
    site: int
    target: str
    value: int
    at: tuple[int, ...]
    path: str
    what: str
    home: tuple[str, int] | None


Sizes = Callable[[str, Any, Any], int]


class Validator:
    def __init__(self, t: Tables, doc: Any, record_size: Sizes, chunk_size: Callable[[Any, Any], int],
                 settings: Any) -> None:  # fmt: skip
        self.t = t
        self.doc = doc
        self.record_size = record_size
        self.chunk_size = chunk_size
        self.settings = settings
        self.found: list[Finding] = []
        self.values: list[_Value] = []
        self.records: dict[str, int] = {}  # a chunk ID's record count, over all its chunks (R4a)
        self.keyed: dict[tuple[str, str], set[int]] = {}
        self._chunk_at: list[int] | None = None
        # where each record of a counted chunk starts, made once for a chunk when a finding
        # first needs it: summing the records before each finding was quadratic in findings
        self._record_at: dict[int, list[int]] = {}

    # ---------------------------------------------------------------- offsets
    def offset(self, at: tuple[int, ...]) -> int:
        if self._chunk_at is None:
            self._chunk_at, pos = [], 12
            for chunk in self.doc.chunks:
                self._chunk_at.append(pos)
                size = len(chunk.data) if not hasattr(chunk, "ID") else self.chunk_size(chunk, self.settings)
                pos += 8 + size + (size & 1)
        chunk = self.doc.chunks[at[0]]
        pos = self._chunk_at[at[0]]
        if len(at) == 1:
            return pos
        name = chunk.ID
        if at[1] < 0:  # a tag of a single chunk
            attr = self.t.tags_field[name][0]
            if name not in self.t.tags_last:
                return pos
            cut = dataclasses.replace(chunk, **{attr: getattr(chunk, attr)[: at[2]]})
            return pos + 8 + self.chunk_size(cut, self.settings)
        starts = self._record_at.get(at[0])
        if starts is None:
            starts = self._record_at[at[0]] = [pos + 8 + self.t.counted[name]]  # past the header and count
            for record in chunk.records[:-1]:
                starts.append(starts[-1] + self.record_size(name, record, self.settings))
        pos = starts[at[1]]
        if len(at) == 2 or name not in self.t.tags_last:
            return pos
        record = chunk.records[at[1]]
        attr = self.t.tags_field[name][0]
        cut = dataclasses.replace(record, **{attr: getattr(record, attr)[: at[2]]})
        return pos + self.record_size(name, cut, self.settings)

    def add(self, kind: str, at: tuple[int, ...], path: str, **names: object) -> None:
        severity, rule, text = self.t.texts[kind]
        self.found.append(Finding(severity, rule, self.offset(at), path, fill(text, **names), self.t.forms["line"]))

    # ---------------------------------------------------------------- the walk
    def run(self) -> list[Finding]:
        t = self.t
        present = [getattr(ch, "ID", None) for ch in self.doc.chunks]
        self.steps: dict[str, dict[int, int]] = {}  # a basis number's step, by the chunk defining it
        for p in t.points.values():
            steps = self.steps.setdefault(p.target, {})
            for chunk in self.doc.chunks:
                if getattr(chunk, "ID", None) == p.target:
                    for record in chunk.records:
                        steps.setdefault(int(getattr(record, p.key)), int(getattr(record, p.step)))
        seen: set[str] = set()
        for ci, name in enumerate(present):
            if name is None:
                continue
            for need in t.requires.get(name, ()):
                if need not in present:
                    self.add("presence", (ci,), f"/chunks/{ci}", chunk=name, need=need,
                             article="an" if need[:1] in "AEIOU" else "a")  # fmt: skip
            if name in seen and name in t.counted:
                self.add("repeated", (ci,), f"/chunks/{ci}", chunk=name)
            seen.add(name)
        self.divisors(present)
        for ci, chunk in enumerate(self.doc.chunks):
            name = getattr(chunk, "ID", None)
            if name is None:
                continue
            if name not in t.counted:
                self.record(name, ci, -1, chunk, f"/chunks/{ci}", None)
                continue
            base = self.records.get(name, 0)
            for ri, record in enumerate(chunk.records):
                self.record(name, ci, ri, record, f"/chunks/{ci}/records/{ri}", (name, base + ri))
            self.records[name] = base + len(chunk.records)
        self.indices()
        self.cycles()
        return sorted(self.found, key=lambda f: f.offset)

    def divisors(self, present: list[str | None]) -> None:
        """R38: a divisor the PREF chunk writes (TIMEBASE, ATTBASE) is a positive number."""
        if self.t.pref_chunk not in present:
            return
        ci = present.index(self.t.pref_chunk)  # a second PREF chunk does not decode
        for variable, kind in self.t.divisors:
            value = self.settings.values.get(variable)
            if value is not None and not positive_decimal(value):
                self.add("divisor", (ci,), f"/chunks/{ci}", variable=variable, value=shown_value(value), floatkind=kind)

    def record(self, chunk: str, ci: int, ri: int, obj: Any, path: str, home: tuple[str, int] | None) -> None:
        t = self.t
        at = (ci, ri) if ri >= 0 else (ci,)
        for attr, key in t.keys.get(chunk, ()):
            self.keyed.setdefault((chunk, key), set()).add(int(getattr(obj, attr)))
        for attr, fname, site in t.record_sites.get(chunk, ()):
            self.collect(chunk, site, getattr(obj, attr), at, f"{path}/{fname}", home)
        if chunk not in t.tags_field:
            return
        attr, fname = t.tags_field[chunk]
        before: set[str] = set()
        time: float | None = None
        for ti, tag in enumerate(getattr(obj, attr)):
            name = getattr(tag, "NAME", None)
            if name is None:
                continue
            tpath, tat = f"{path}/{fname}/{ti}", (ci, ri, ti)
            if chunk not in t.allowed[name]:
                self.add("tag-list", tat, tpath, tag=name, chunk=chunk)
            need = t.requires_before.get(name)
            if need is not None and need not in before:
                self.add("order", tat, tpath, tag=name, before=need)
            before.add(name)
            for tattr, tname, site in t.tag_sites.get(name, ()):
                self.collect(chunk, site, getattr(tag, tattr), tat, f"{tpath}/{tname}", home)
            if name in t.keyframe:
                now = getattr(tag, t.keyframe[name]).value
                if now is None or (isinstance(now, float) and math.isnan(now)):
                    self.add("time-not-number", tat, tpath, tag=name)
                    continue
                if time is not None and now < time:
                    self.add("time-backwards", tat, tpath, tag=name)
                time = now
        if chunk in t.points:
            self.points(t.points[chunk], obj, getattr(obj, attr), at, path)

    def points(self, p: Points, obj: Any, tags: list[Any], at: tuple[int, ...], path: str) -> None:
        """R23: a cubic spline (a record with a basis tag) holds minimum + n*step points."""
        basis = next((tag for tag in tags if getattr(tag, "NAME", None) == p.basis_tag), None)
        if basis is None:
            return
        number = int(getattr(basis, p.basis))
        step = self.steps.get(p.target, {}).get(number, p.steps.get(number))
        if step is None:
            return  # a basis nothing defines: its index finding says so
        n = len(getattr(obj, p.count[0]))
        if n >= p.minimum and (n == p.minimum if step == 0 else (n - p.minimum) % step == 0):
            return
        self.add("spline-points", at, f"{path}/{p.count[1]}", what=p.what, count=n, basis=number, minimum=p.minimum,
                 step=step)  # fmt: skip

    def collect(self, chunk: str, index: int, v: Any, at: tuple[int, ...], path: str,
                home: tuple[str, int] | None) -> None:  # fmt: skip
        site = self.t.sites[index]
        target = site.target or chunk
        if not site.array:
            self.values.append(_Value(index, target, int(v), at, path, site.what, home))
            return
        for k, x in enumerate(v):
            what = fill(self.t.forms["element"], what=site.what, k=k)
            self.values.append(_Value(index, target, int(x), at, f"{path}/{k}", what, home))

    # ---------------------------------------------------------------- after the walk
    def indices(self) -> None:
        for v in self.values:
            site = self.t.sites[v.site]
            if site.key is None:
                n = self.records.get(v.target, 0)
                if not 0 <= v.value < n:
                    kind = "index-absent" if v.target not in self.records else "index-one" if n == 1 else "index-many"
                    self.add(kind, v.at, v.path, what=v.what, value=v.value, chunk=v.target, count=n)
            elif v.value not in self.keyed.get((v.target, site.key), set()) and v.value not in site.reserved:
                self.add("keyed", v.at, v.path, what=v.what, value=v.value, chunk=v.target, key=site.key)

    def cycles(self) -> None:
        """A chain of one-value links from records back into their own chunk must end."""
        edges: dict[tuple[str, str], dict[int, _Value]] = {}
        for v in self.values:
            site = self.t.sites[v.site]
            if v.home is None or site.key is not None or site.array or v.home[0] != v.target:
                continue
            edges.setdefault((v.target, v.what), {}).setdefault(v.home[1], v)
        for (chunk, what), step in edges.items():
            done: set[int] = set()  # every record a walk has passed: its chain is known
            for start in sorted(step):
                path: list[int] = []
                on_path: set[int] = set()
                node = start
                while node in step and node not in on_path and node not in done:
                    path.append(node)
                    on_path.add(node)
                    node = step[node].value
                if node in on_path:
                    loop = path[path.index(node) :]
                    first = step[loop[0]]
                    chain = self.t.forms["chain-step"].join(str(n) for n in [*loop, loop[0]])
                    self.add("cycle", first.at, first.path, what=what, chunk=chunk, chain=chain)
                done.update(path)
