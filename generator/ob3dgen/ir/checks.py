"""The validation plan: what every codec's validate() checks, worked out once
from the schema and rendered by each target (Python ``ob3d/validation.py``,
C ``src/ob3d_validate.c``, Rust ``src/validate.rs``).

A target renders tables of it (the index sites, each chunk's presence rules,
each tag's chunk list and order rule) and a walker over its own model that
reports to a small hand-written runtime, the same algorithm in every
language (docs/validate.md): chunk rules, then each record's tags in file
order, then the indices, then the loops, sorted by offset, stably. The
toolkit's own ``ob3d validate`` (validate.py) reads the schema directly and
is the reference they are checked against.
"""

from __future__ import annotations

from dataclasses import dataclass

from ob3dgen.schema.model import Chunk, Field, PointRule, Schema, Tag, TagsType


@dataclass(frozen=True)
class Site:
    """A field whose values index records (R22): one row of the site table."""

    index: int
    owner: str  # the tag, or the chunk whose records hold the field
    field: Field
    target: str | None  # the chunk it indexes; None: the chunk it stands in (R29)
    key: str | None  # a field of the target's records the value must equal, or None: a record index
    reserved: tuple[int, ...]  # values its enum names, which need no record (R30)
    array: bool

    @property
    def what(self) -> str:
        return f"{self.owner} {self.field.name}"


@dataclass(frozen=True)
class Points:
    """A chunk's point-count rule (R23, R37), with the chunk and key its basis names."""

    index: int
    chunk: str
    rule: PointRule
    target: str  # the chunk whose records give the step
    key: str  # their field the basis value names


@dataclass(frozen=True)
class Plan:
    sites: tuple[Site, ...]
    record_sites: dict[str, tuple[Site, ...]]  # chunk -> its record fields' sites, in field order
    tag_sites: dict[str, tuple[Site, ...]]  # tag -> its fields' sites, in field order
    keys: dict[str, tuple[str, ...]]  # chunk -> its record fields some site names as key
    requires: dict[str, tuple[str, ...]]  # chunk -> chunks it needs in the file (R23)
    requires_before: dict[str, str]  # tag -> the tag it needs before it in its record (R23)
    keyframe: frozenset[str]  # tags whose first field is a keyframe time (R21)
    points: tuple[Points, ...] = ()  # point-count rules, one per chunk at most
    pref_chunk: str = ""  # the chunk whose lines set the variables below
    divisors: tuple[tuple[str, str], ...] = ()  # (PREF variable, float kind it divides): positive (R38)

    def allowed(self, schema: Schema, tag: Tag) -> tuple[str, ...]:
        """The chunks whose tag list holds ``tag`` (R19)."""
        return tuple(c.name for c in schema.chunks if c.name in tag.chunks)


def _is_array(f: Field) -> bool:
    return f.count is not None


def plan(schema: Schema) -> Plan:
    enums = {e.name: e for e in schema.enums}
    sites: list[Site] = []

    def site(owner: str, f: Field) -> Site | None:
        if f.ref is None:
            return None
        reserved = tuple(sorted(v.value for v in enums[f.enum].values)) if f.enum in enums else ()
        target = None if f.ref.chunk == "self" else f.ref.chunk
        s = Site(len(sites), owner, f, target, f.ref.key, reserved, _is_array(f))
        sites.append(s)
        return s

    record_sites: dict[str, tuple[Site, ...]] = {}
    for c in schema.chunks:
        found = [s for f in _value_fields(c) if (s := site(c.name, f)) is not None]
        if found:
            record_sites[c.name] = tuple(found)
    tag_sites: dict[str, tuple[Site, ...]] = {}
    for t in schema.tags:
        found = [s for f in t.fields if not f.derived and (s := site(t.name, f)) is not None]
        if found:
            tag_sites[t.name] = tuple(found)
    keys: dict[str, list[str]] = {}
    for s in sites:
        if s.key is not None and s.target is not None and s.key not in keys.setdefault(s.target, []):
            keys[s.target].append(s.key)
    points: list[Points] = []
    for c in schema.chunks:
        for r in c.rules:
            if r.points is not None:
                f = next(f for f in schema.tag(r.points.basis_tag).fields if f.name == r.points.basis_field)
                assert f.ref is not None and f.ref.key is not None
                points.append(Points(len(points), c.name, r.points, f.ref.chunk, f.ref.key))
    return Plan(
        points=tuple(points),
        sites=tuple(sites),
        record_sites=record_sites,
        tag_sites=tag_sites,
        keys={c: tuple(k) for c, k in keys.items()},
        requires={c.name: tuple(c.requires) for c in schema.chunks if c.requires},
        requires_before={t.name: t.requires_before for t in schema.tags if t.requires_before},
        keyframe=frozenset(t.name for t in schema.tags if t.keyframe_time),
        pref_chunk=schema.pref.chunk,
        divisors=tuple((k.divisor, k.name) for k in schema.float_kinds if k.divisor is not None),
    )


def _value_fields(c: Chunk) -> list[Field]:
    """A chunk record's fields that hold values (not its tag list, not derived lengths)."""
    return [f for f in c.record if not f.derived and not isinstance(f.type, TagsType)]


def article(name: str) -> str:
    """The article before a chunk ID read as letters: an ATTR, a VERT."""
    return "an" if name[:1] in "AEIOU" else "a"
