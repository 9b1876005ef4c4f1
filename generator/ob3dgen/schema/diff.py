"""`ob3d schema diff OLD NEW`: what changed between two schemas, item by item,
and whether each change breaks existing files or readers.

Every difference gets one of three classes:

- ``breaking``: decides bytes differently, so files or codecs of one schema
  misread the other's (a changed tag value, field type, field order, count
  rule or float kind; a removed tag, chunk, variant or error category);
- ``meaning``: bytes are unchanged, but what they mean or how OB3D-JSON
  names them is (a renamed field, an enum value changed or removed, a
  chunk's tag list, presence rules, a divisor);
- ``compatible``: nothing a reader of the old schema relies on changes (a
  new tag at an unused value, a new chunk, enum value, variant or error
  category, any doc text).

The version rule (`version_verdict`) reads the classes: a breaking change
needs a new revision, any other change a higher errata level, and a version
never goes down.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any, TypeVar

from .model import Field, PointRule, Rule, Schema, version_key

BREAKING, MEANING, COMPATIBLE = "breaking", "meaning", "compatible"
T = TypeVar("T")


@dataclass(frozen=True)
class Change:
    klass: str
    path: str
    what: str
    old: str | None = None
    new: str | None = None

    def __str__(self) -> str:
        detail = f": {self.old} -> {self.new}" if self.old is not None and self.new is not None else ""
        return f"{self.klass:<10} {self.path}: {self.what}{detail}"

    def as_json(self) -> dict[str, Any]:
        return {"class": self.klass, "path": self.path, "what": self.what, "old": self.old, "new": self.new}


def _by_name(items: tuple[T, ...], key: Callable[[T], str]) -> dict[str, T]:
    return {key(i): i for i in items}


def _paired(
    old: tuple[T, ...], new: tuple[T, ...], key: Callable[[T], str], path: str, what: str, klass: tuple[str, str],
    out: list[Change],
) -> Iterator[tuple[str, T, T]]:
    """Items of two schemas matched by name: an item on one side only is
    reported here (``klass``: the classes of a removal and an addition); the
    pairs on both sides are yielded with their path, for the caller to compare."""
    a_items, b_items = _by_name(old, key), _by_name(new, key)
    for name in sorted(a_items.keys() | b_items.keys()):
        p = f"{path}/{name}"
        if name not in b_items:
            out.append(Change(klass[0], p, f"{what} removed"))
        elif name not in a_items:
            out.append(Change(klass[1], p, f"{what} added"))
        else:
            yield p, a_items[name], b_items[name]


def _wire(f: Field) -> tuple[Any, ...]:
    """Everything about a field that decides bytes (its name does not)."""
    count = None if f.count is None else (f.count.kind, f.count.value, f.count.factor, str(f.count.expr))
    width = getattr(getattr(f.type, "count_type", None), "name", None)  # a tag list's count type
    # `text:` is not here: it is only for UBYTE arrays, whose bytes are the same
    # either way; it decides how OB3D-JSON shows them (see _fields)
    return (f.type.name, width, count, f.length_factor, f.lines_of is not None, f.length_of is not None)


def _shown(fields: tuple[Field, ...]) -> str:
    """Fields as the spec's structs spell them: `UWORD numpts; ULONG points[numpts]`,
    a tag list with its count's type, `tags(ULONG) tags`."""

    def one(f: Field) -> str:
        width = getattr(getattr(f.type, "count_type", None), "name", None)
        kind = f"{f.type.name}({width})" if width else f.type.name
        return f"{kind} {f.name}" + (f"[{f.count.source}]" if f.count else "")

    return "; ".join(one(f) for f in fields) or "(no fields)"


def _fields(path: str, old: tuple[Field, ...], new: tuple[Field, ...], out: list[Change]) -> None:
    if [_wire(f) for f in old] != [_wire(f) for f in new]:
        out.append(
            Change(BREAKING, path, "layout changed (type, order, count rule or float kind)", _shown(old), _shown(new))
        )
        return
    for i, (a, b) in enumerate(zip(old, new, strict=True)):
        fp = f"{path}/{i}"
        if a.name != b.name:
            out.append(Change(MEANING, fp, "field renamed (OB3D-JSON key)", a.name, b.name))
        if a.text != b.text:
            shown = {True: "a string", False: "a list of numbers"}
            out.append(Change(MEANING, fp, "OB3D-JSON shows the bytes otherwise (text)", shown[a.text], shown[b.text]))
        if (a.enum, a.flags) != (b.enum, b.flags):
            out.append(Change(MEANING, fp, "enum or flags changed", str(a.enum or a.flags), str(b.enum or b.flags)))
        if a.ref != b.ref:
            out.append(Change(MEANING, fp, "reference target changed", str(a.ref), str(b.ref)))
        if a.unit != b.unit:
            out.append(Change(MEANING, fp, "unit changed", str(a.unit), str(b.unit)))
        if a.doc != b.doc:
            out.append(Change(COMPATIBLE, fp, "doc changed"))


def _header(old: Schema, new: Schema, out: list[Change]) -> None:
    if old.info.version != new.info.version:
        out.append(Change(COMPATIBLE, "/schema/version", "version", old.info.version, new.info.version))
    if (old.container.form_id, old.container.form_type) != (new.container.form_id, new.container.form_type):
        out.append(
            Change(
                BREAKING,
                "/container",
                "FORM ID or type changed",
                f"{old.container.form_id} {old.container.form_type}",
                f"{new.container.form_id} {new.container.form_type}",
            )
        )


def _types(old: Schema, new: Schema, out: list[Change]) -> None:
    """The integer types decide how many bytes every field of theirs takes, and
    how those bytes read; a field's own type is compared with its layout."""
    pairs = _paired(old.types, new.types, lambda t: t.name, "/types", "integer type", (BREAKING, COMPATIBLE), out)
    for p, a, b in pairs:
        if a.size != b.size:
            out.append(Change(BREAKING, f"{p}/size", "size changed (bytes)", str(a.size), str(b.size)))
        if a.signed != b.signed:
            shown = {True: "signed", False: "unsigned"}
            out.append(Change(BREAKING, f"{p}/signed", "signedness changed", shown[a.signed], shown[b.signed]))
        if a.doc != b.doc:
            out.append(Change(COMPATIBLE, p, "doc changed"))


def _variants(old: Schema, new: Schema, out: list[Change]) -> None:
    ov, nv = _by_name(old.float_variants, lambda v: v.name), _by_name(new.float_variants, lambda v: v.name)
    for name in sorted(ov.keys() | nv.keys()):
        p = f"/float_variants/{name}"
        if name not in nv:
            out.append(Change(BREAKING, p, "float variant removed"))
        elif name not in ov:
            out.append(Change(COMPATIBLE, p, "float variant added"))
        elif ov[name].encoding != nv[name].encoding:
            out.append(Change(BREAKING, p, "encoding changed", ov[name].encoding, nv[name].encoding))
        elif (ov[name].size, ov[name].min_size) != (nv[name].size, nv[name].min_size):
            shown = [
                f"{v.size} bytes" if v.size is not None else f"at least {v.min_size} bytes"
                for v in (ov[name], nv[name])
            ]
            out.append(Change(BREAKING, p, "size changed", *shown))
        elif ov[name].doc != nv[name].doc:
            out.append(Change(COMPATIBLE, p, "doc changed"))


def _kinds(old: Schema, new: Schema, out: list[Change]) -> None:
    ok, nk = _by_name(old.float_kinds, lambda k: k.name), _by_name(new.float_kinds, lambda k: k.name)
    for name in sorted(ok.keys() | nk.keys()):
        p = f"/float_kinds/{name}"
        if name not in nk:
            out.append(Change(BREAKING, p, "float kind removed"))
            continue
        if name not in ok:
            out.append(Change(COMPATIBLE, p, "float kind added"))
            continue
        a, b = ok[name], nk[name]
        av, bv = [v.name for v in a.variants], [v.name for v in b.variants]
        for v in av:
            if v not in bv:
                out.append(Change(BREAKING, f"{p}/variants", f"variant {v} no longer allowed"))
        for v in bv:
            if v not in av:
                out.append(Change(COMPATIBLE, f"{p}/variants", f"variant {v} now allowed"))
        if a.default.name != b.default.name:
            out.append(Change(BREAKING, f"{p}/default", "default variant changed", a.default.name, b.default.name))
        if a.pref != b.pref:
            out.append(Change(BREAKING, f"{p}/pref", "PREF variable changed", a.pref, b.pref))
        if a.divisor != b.divisor:
            out.append(Change(MEANING, f"{p}/divisor", "divisor changed", str(a.divisor), str(b.divisor)))
        if a.doc != b.doc:
            out.append(Change(COMPATIBLE, p, "doc changed"))


def _pref(old: Schema, new: Schema, out: list[Change]) -> None:
    """PREF variables (R6, R12): unknown names are kept, so a new variable reads
    in an old codec; what a line may hold, and what holds where no line says,
    is meaning; the variable a float kind is sized by is bytes (see _kinds)."""
    if (old.pref.chunk, old.pref.field) != (new.pref.chunk, new.pref.field):
        was, now = f"{old.pref.chunk}.{old.pref.field}", f"{new.pref.chunk}.{new.pref.field}"
        out.append(Change(BREAKING, "/pref", "the chunk and field the settings are in changed", was, now))
    if old.pref.doc != new.pref.doc:
        out.append(Change(COMPATIBLE, "/pref", "doc changed"))
    variables = old.pref.variables, new.pref.variables
    # a removed variable's lines are kept as unknown (R12): meaning, not bytes
    pairs = _paired(*variables, lambda v: v.name, "/pref/variables", "PREF variable", (MEANING, COMPATIBLE), out)
    for p, a, b in pairs:
        if a.float_kind != b.float_kind:
            out.append(Change(BREAKING, f"{p}/float_kind", "the float kind it sizes changed", str(a.float_kind),
                              str(b.float_kind)))  # fmt: skip
        if a.default != b.default and a.float_kind is None:
            out.append(Change(MEANING, f"{p}/default", "default changed", str(a.default), str(b.default)))
        if a.value_type != b.value_type:
            out.append(Change(MEANING, f"{p}/value_type", "value type changed", str(a.value_type), str(b.value_type)))
        for v in a.values:
            if v not in b.values:
                out.append(Change(MEANING, f"{p}/values", f"value {v} no longer allowed"))
        for v in b.values:
            if v not in a.values:
                out.append(Change(COMPATIBLE, f"{p}/values", f"value {v} now allowed"))
        if a.units != b.units:  # what a time in FRAMES is in seconds (R41): meaning, not bytes
            out.append(Change(MEANING, f"{p}/units", "unit scales changed"))
        if a.doc != b.doc:
            out.append(Change(COMPATIBLE, p, "doc changed"))


def _state(old: Schema, new: Schema, out: list[Change]) -> None:
    ost, nst = _by_name(old.state, lambda s: s.name), _by_name(new.state, lambda s: s.name)
    for name in sorted(ost.keys() | nst.keys()):
        p = f"/state/{name}"
        if name not in nst:
            out.append(Change(BREAKING, p, "state variable removed"))
        elif name not in ost:
            out.append(Change(COMPATIBLE, p, "state variable added"))
        else:
            a, b = ost[name], nst[name]
            if (a.default, a.missing, a.set_by_tag, a.set_by_chunk, a.set_by_field) != (
                b.default,
                b.missing,
                b.set_by_tag,
                b.set_by_chunk,
                b.set_by_field,
            ):
                out.append(Change(BREAKING, p, "what sets it, or its default, changed", str(a.default), str(b.default)))


def _tags(old: Schema, new: Schema, out: list[Change]) -> None:
    old_values = {t.value for t in old.tags}
    ot, nt = _by_name(old.tags, lambda t: t.name), _by_name(new.tags, lambda t: t.name)
    for name in sorted(ot.keys() | nt.keys(), key=lambda n: (nt.get(n) or ot[n]).value):
        p = f"/tags/{name}"
        if name not in nt:
            out.append(Change(BREAKING, p, "tag removed", f"{ot[name].value:#010x}", None))
            continue
        if name not in ot:
            klass = BREAKING if nt[name].value in old_values else COMPATIBLE
            what = "tag added at a value the old schema uses" if klass == BREAKING else "tag added at an unused value"
            out.append(Change(klass, p, f"{what} ({nt[name].value:#010x})"))
            continue
        a, b = ot[name], nt[name]
        if a.value != b.value:
            out.append(Change(BREAKING, f"{p}/value", "tag value changed", f"{a.value:#010x}", f"{b.value:#010x}"))
        elif (a.base, a.offset) != (b.base, b.offset):
            out.append(
                Change(
                    MEANING, p, "base and offset changed, value kept", f"{a.base}+{a.offset}", f"{b.base}+{b.offset}"
                )
            )
        _fields(f"{p}/fields", a.fields, b.fields, out)
        if a.doc != b.doc:
            out.append(Change(COMPATIBLE, p, "doc changed"))
        if a.source != b.source:
            out.append(Change(COMPATIBLE, f"{p}/source", "source text changed"))
        if a.extension != b.extension:
            out.append(Change(MEANING, p, "extension changed", str(a.extension), str(b.extension)))
        if a.requires_before != b.requires_before:
            what = "the tag it needs before it changed (R23)"
            out.append(Change(MEANING, p, what, str(a.requires_before), str(b.requires_before)))
        if a.keyframe_time != b.keyframe_time:
            what = "whether it sets the keyframe time (R21)"
            out.append(Change(MEANING, p, what, str(a.keyframe_time), str(b.keyframe_time)))


def _chunks(old: Schema, new: Schema, out: list[Change]) -> None:
    oc, nc = _by_name(old.chunks, lambda c: c.name), _by_name(new.chunks, lambda c: c.name)
    for name in sorted(oc.keys() | nc.keys()):
        p = f"/chunks/{name}"
        if name not in nc:
            out.append(Change(BREAKING, p, "chunk removed (its files now read as unknown chunks)"))
            continue
        if name not in oc:
            out.append(Change(COMPATIBLE, p, "chunk added"))
            continue
        a, b = oc[name], nc[name]
        if (a.layout, a.count_type) != (b.layout, b.count_type):
            shown = [c.layout + (f" ({c.count_type.name} {c.count_name})" if c.count_type else "") for c in (a, b)]
            out.append(Change(BREAKING, p, "layout or record count changed", *shown))
        elif a.count_name != b.count_name:
            out.append(Change(MEANING, p, "record count renamed", str(a.count_name), str(b.count_name)))
        _fields(f"{p}/record", a.record, b.record, out)
        if a.tags != b.tags:
            moved = [f"+{t}" for t in b.tags if t not in a.tags] + [f"-{t}" for t in a.tags if t not in b.tags]
            what = f"tags its description lists changed (R19): {' '.join(moved) or 'reordered'}"
            out.append(Change(MEANING, f"{p}/tags", what))
        rules_a = (a.presence, a.requires, a.max_occurs, a.max_occurs_error, a.position)
        rules_b = (b.presence, b.requires, b.max_occurs, b.max_occurs_error, b.position)
        if rules_a != rules_b:
            shown = [
                f"presence {r[0]}, requires {list(r[1])}, at most {r[2]}, position {r[4]}" for r in (rules_a, rules_b)
            ]
            out.append(Change(MEANING, p, "presence rules changed", *shown))
        _rules(f"{p}/rules", a.rules, b.rules, out)
        if a.doc != b.doc:
            out.append(Change(COMPATIBLE, p, "doc changed"))


def _rules(path: str, old: tuple[Rule, ...], new: tuple[Rule, ...], out: list[Change]) -> None:
    """A chunk's rules decide what validate refuses, never how bytes read."""
    orr, nr = _by_name(old, lambda r: r.id), _by_name(new, lambda r: r.id)
    for rid in sorted(orr.keys() | nr.keys()):
        a, b = orr.get(rid), nr.get(rid)
        if b is None:
            out.append(Change(MEANING, f"{path}/{rid}", "rule removed: validate accepts what it broke"))
        elif a is None:
            out.append(Change(MEANING, f"{path}/{rid}", "rule added: validate refuses what breaks it"))
        elif a.points != b.points:
            out.append(Change(MEANING, f"{path}/{rid}", "rule changed", _points(a.points), _points(b.points)))
        elif (a.doc, a.errata) != (b.doc, b.errata):
            out.append(Change(COMPATIBLE, f"{path}/{rid}", "doc changed"))


def _points(rule: PointRule | None) -> str:
    if rule is None:
        return "(none)"
    steps = "".join(f", {k}: {v}" for k, v in rule.steps)
    return f"{rule.count} = {rule.minimum} + n*{rule.basis_tag}.{rule.basis_field}->{rule.step}{steps}"


def _enums(old: Schema, new: Schema, out: list[Change]) -> None:
    member = {"enum": "enum value", "flags": "flag bit"}
    oe, ne = _by_name(old.enums, lambda e: e.name), _by_name(new.enums, lambda e: e.name)
    for name in sorted(oe.keys() | ne.keys()):
        p = f"/enums/{name}"
        if name not in ne:
            out.append(Change(MEANING, p, "enum removed"))
            continue
        if name not in oe:
            out.append(Change(COMPATIBLE, p, "enum added"))
            continue
        a, b = oe[name], ne[name]
        if a.kind != b.kind:
            out.append(Change(MEANING, p, "kind changed (one value or bits OR-ed)", a.kind, b.kind))
        if a.type.name != b.type.name:
            out.append(Change(BREAKING, f"{p}/type", "type changed", a.type.name, b.type.name))
        if a.open != b.open:
            shown = {True: "open (other values allowed)", False: "closed"}
            out.append(Change(MEANING, f"{p}/open", "whether other values are allowed changed", shown[a.open],
                              shown[b.open]))  # fmt: skip
        if a.names != b.names:
            out.append(Change(COMPATIBLE, f"{p}/names", "who named the members changed", a.names, b.names))
        ranges = [", ".join(f"{r.start:#x}..{r.end:#x}" for r in e.reserved) or "(none)" for e in (a, b)]
        if ranges[0] != ranges[1]:
            out.append(Change(MEANING, f"{p}/reserved", "reserved values changed", *ranges))
        a_vals, b_vals = {v.name: v.value for v in a.values}, {v.name: v.value for v in b.values}
        for v in sorted(a_vals.keys() | b_vals.keys()):
            if v not in b_vals:
                out.append(Change(MEANING, f"{p}/{v}", f"{member[a.kind]} removed"))
            elif v not in a_vals:
                out.append(Change(COMPATIBLE, f"{p}/{v}", f"{member[b.kind]} added ({b_vals[v]:#x})"))
            elif a_vals[v] != b_vals[v]:
                out.append(Change(MEANING, f"{p}/{v}", "enum value changed", hex(a_vals[v]), hex(b_vals[v])))
        if (a.doc, a.errata) != (b.doc, b.errata):
            out.append(Change(COMPATIBLE, p, "doc changed"))


def _errors(old: Schema, new: Schema, out: list[Change]) -> None:
    oerr, nerr = {e.name for e in old.errors}, {e.name for e in new.errors}
    for name in sorted(oerr - nerr):
        out.append(Change(BREAKING, f"/errors/{name}", "error category removed"))
    for name in sorted(nerr - oerr):
        out.append(Change(COMPATIBLE, f"/errors/{name}", "error category added"))


def _errata(old: Schema, new: Schema, out: list[Change]) -> None:
    oer, ner = _by_name(old.errata, lambda e: e.id), _by_name(new.errata, lambda e: e.id)
    for rid in sorted(oer.keys() | ner.keys()):
        if rid not in oer:
            out.append(Change(COMPATIBLE, f"/errata/{rid}", "erratum added"))
        elif rid not in ner:
            out.append(Change(MEANING, f"/errata/{rid}", "erratum removed"))
        elif oer[rid] != ner[rid]:
            out.append(Change(COMPATIBLE, f"/errata/{rid}", "erratum text changed"))


def _reserved(old: Schema, new: Schema, out: list[Change]) -> None:
    """Reserved tag ranges decide who may define which values (R17): moving
    one changes what an extension or a revision may do, not any bytes."""
    ranges = old.reserved_ranges, new.reserved_ranges
    pairs = _paired(*ranges, lambda r: r.name or f"{r.start:#010x}", "/reserved_tag_ranges", "reserved range",
                    (MEANING, MEANING), out)  # fmt: skip
    for p, a, b in pairs:
        if (a.start, a.end) != (b.start, b.end):
            shown = f"{a.start:#010x}..{a.end:#010x}", f"{b.start:#010x}..{b.end:#010x}"
            out.append(Change(MEANING, p, "reserved range moved", *shown))
        if a.revisions != b.revisions:
            what = "whether revisions may use it"
            out.append(Change(MEANING, f"{p}/revisions", what, str(a.revisions), str(b.revisions)))
        if a.doc != b.doc:
            out.append(Change(COMPATIBLE, p, "doc changed"))


def _bases(old: Schema, new: Schema, out: list[Change]) -> None:
    ob, nb = _by_name(old.tag_bases, lambda b: b.name), _by_name(new.tag_bases, lambda b: b.name)
    for name in sorted(ob.keys() | nb.keys()):
        p = f"/tag_bases/{name}"
        a, b = ob.get(name), nb.get(name)
        if a is None:
            out.append(Change(COMPATIBLE, p, "tag base added"))
        elif b is None:
            out.append(Change(COMPATIBLE, p, "tag base removed"))  # its tags' removal is reported with them
        elif a.value != b.value:
            out.append(Change(COMPATIBLE, p, "tag base value changed", f"{a.value:#010x}", f"{b.value:#010x}"))
        elif a.doc != b.doc:
            out.append(Change(COMPATIBLE, p, "doc changed"))


def _history(old: Schema, new: Schema, out: list[Change]) -> None:
    oh = {h.version: h for h in old.info.history}
    for h in new.info.history:
        if h.version not in oh:
            out.append(Change(COMPATIBLE, f"/schema/history/{h.version}", "history entry added"))
        elif oh[h.version] != h:
            out.append(Change(COMPATIBLE, f"/schema/history/{h.version}", "history entry changed"))
    for v in sorted(oh.keys() - {h.version for h in new.info.history}):
        out.append(Change(COMPATIBLE, f"/schema/history/{v}", "history entry removed"))


def _extensions(old: Schema, new: Schema, out: list[Change]) -> None:
    """The extensions merged into either side (R17): their tags and chunks are
    compared with the base schema's; here what each claims."""
    oe, ne = _by_name(old.extensions, lambda e: e.name), _by_name(new.extensions, lambda e: e.name)
    for name in sorted(oe.keys() - ne.keys()):
        out.append(Change(BREAKING, f"/extensions/{name}", "extension removed: its tags become unknown (R17)"))
    for name in sorted(ne.keys() - oe.keys()):
        out.append(Change(COMPATIBLE, f"/extensions/{name}", "extension added"))
    for name in sorted(oe.keys() & ne.keys()):
        a, b = oe[name], ne[name]
        path = f"/extensions/{name}"
        if a.version != b.version:
            out.append(Change(COMPATIBLE, f"{path}/version", "version", a.version, b.version))
        if (a.start, a.end) != (b.start, b.end):
            klass = COMPATIBLE if b.start <= a.start and a.end <= b.end else BREAKING
            was, now = f"{a.start:#010x}..{a.end:#010x}", f"{b.start:#010x}..{b.end:#010x}"
            out.append(Change(klass, f"{path}/range", "claimed tag range changed", was, now))
        if (a.title, a.doc) != (b.title, b.doc):
            out.append(Change(COMPATIBLE, path, "title or doc changed"))


def _roles_and_naming(old: Schema, new: Schema, out: list[Change]) -> None:
    """Roles decide what the converters read (meaning); word splits decide how the
    generated APIs spell names, never a byte or an OB3D-JSON key (compatible)."""
    orr, nr = _by_name(old.roles, lambda r: r.name), _by_name(new.roles, lambda r: r.name)
    for name in sorted(orr.keys() | nr.keys()):
        a, b = orr.get(name), nr.get(name)
        if a != b:
            shown = [None if r is None else f"{r.chunk} {r.tag}.{r.field}" for r in (a, b)]
            out.append(Change(MEANING, f"/roles/{name}", "role changed", str(shown[0]), str(shown[1])))
    if old.words != new.words:
        what = "word splits changed: generated identifiers are spelled otherwise"
        out.append(Change(COMPATIBLE, "/naming/words", what))


def diff(old: Schema, new: Schema) -> list[Change]:
    """Every difference between two schemas, classified."""
    out: list[Change] = []
    for section in (_header, _history, _extensions, _types, _variants, _kinds, _pref, _state, _tags, _bases,
                    _reserved, _chunks, _enums, _errors, _errata, _roles_and_naming):  # fmt: skip
        section(old, new, out)
    return out


def version_verdict(
    changes: list[Change], old_version: str, new_version: str, what: str, major: str, minor: str
) -> str | None:
    """The version rule (docs/revisions.md): a version never goes down; any
    change needs a later version; a breaking one a new major part (``major``:
    the schema's revision, an extension's first number), the others at least
    the minor part (``minor``: the errata level).  None when the new version
    is right for the changes, else one line that says why it is not."""
    was, now = version_key(old_version), version_key(new_version)
    if now < was:
        return f"the {what} version goes down: {old_version} -> {new_version}"
    counted = [c for c in changes if not c.path.endswith("/version")]
    breaking = sum(c.klass == BREAKING for c in counted)
    if breaking and now[0] <= was[0]:
        moved = f"{what} {old_version} -> {new_version}"
        return f"{breaking} breaking change(s) need a new {major}: {moved} keeps {major} {was[0]}"
    if counted and now <= was:
        return f"{len(counted)} change(s) need a higher {minor}: {what} {old_version} -> {new_version}"
    return None
