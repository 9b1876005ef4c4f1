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
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, TypeVar

from .model import Field, Schema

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


def _wire(f: Field) -> tuple[Any, ...]:
    """Everything about a field that decides bytes (its name does not)."""
    count = None if f.count is None else (f.count.kind, f.count.value, f.count.factor, str(f.count.expr))
    width = getattr(getattr(f.type, "count_type", None), "name", None)  # a tag list's count type
    # `text:` is not here: it is only for UBYTE arrays, whose bytes are the same
    # either way; it decides how OB3D-JSON shows them (see _fields)
    return (f.type.name, width, count, f.length_factor, f.lines_of is not None, f.length_of is not None)


def _fields(path: str, old: tuple[Field, ...], new: tuple[Field, ...], out: list[Change]) -> None:
    if [_wire(f) for f in old] != [_wire(f) for f in new]:
        shown_old = "; ".join(f"{f.type.name} {f.name}" + (f"[{f.count.source}]" if f.count else "") for f in old)
        shown_new = "; ".join(f"{f.type.name} {f.name}" + (f"[{f.count.source}]" if f.count else "") for f in new)
        out.append(
            Change(BREAKING, path, "layout changed (type, order, count rule or float kind)", shown_old, shown_new)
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


def _variants(old: Schema, new: Schema, out: list[Change]) -> None:
    ov, nv = _by_name(old.float_variants, lambda v: v.name), _by_name(new.float_variants, lambda v: v.name)
    for name in sorted(ov.keys() | nv.keys()):
        p = f"/float_variants/{name}"
        if name not in nv:
            out.append(Change(BREAKING, p, "float variant removed"))
        elif name not in ov:
            out.append(Change(COMPATIBLE, p, "float variant added"))
        elif (ov[name].encoding, ov[name].size) != (nv[name].encoding, nv[name].size):
            out.append(Change(BREAKING, p, "encoding changed", ov[name].encoding, nv[name].encoding))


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
            out.append(Change(BREAKING, p, "layout changed", a.layout, b.layout))
        _fields(f"{p}/record", a.record, b.record, out)
        if a.tags != b.tags:
            out.append(Change(MEANING, f"{p}/tags", "tags its description lists changed (R19)"))
        if (a.presence, a.requires, a.max_occurs) != (b.presence, b.requires, b.max_occurs):
            out.append(Change(MEANING, p, "presence rules changed"))
        if a.doc != b.doc:
            out.append(Change(COMPATIBLE, p, "doc changed"))


def _enums(old: Schema, new: Schema, out: list[Change]) -> None:
    oe, ne = _by_name(old.enums, lambda e: e.name), _by_name(new.enums, lambda e: e.name)
    for name in sorted(oe.keys() | ne.keys()):
        p = f"/enums/{name}"
        if name not in ne:
            out.append(Change(MEANING, p, "enum removed"))
            continue
        if name not in oe:
            out.append(Change(COMPATIBLE, p, "enum added"))
            continue
        a_vals, b_vals = {v.name: v.value for v in oe[name].values}, {v.name: v.value for v in ne[name].values}
        for v in sorted(a_vals.keys() | b_vals.keys()):
            if v not in b_vals:
                out.append(Change(MEANING, f"{p}/{v}", "enum value removed"))
            elif v not in a_vals:
                out.append(Change(COMPATIBLE, f"{p}/{v}", "enum value added"))
            elif a_vals[v] != b_vals[v]:
                out.append(Change(MEANING, f"{p}/{v}", "enum value changed", hex(a_vals[v]), hex(b_vals[v])))
        if oe[name].doc != ne[name].doc:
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
    orr = _by_name(old.reserved_ranges, lambda r: r.name or f"{r.start:#010x}")
    nrr = _by_name(new.reserved_ranges, lambda r: r.name or f"{r.start:#010x}")
    for name in sorted(orr.keys() | nrr.keys()):
        p = f"/reserved_tag_ranges/{name}"
        a, b = orr.get(name), nrr.get(name)
        if a is None:
            out.append(Change(MEANING, p, "reserved range added"))
        elif b is None:
            out.append(Change(MEANING, p, "reserved range removed"))
        else:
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
    for section in (_header, _history, _extensions, _variants, _kinds, _state, _tags, _bases, _reserved, _chunks,
                    _enums, _errors, _errata, _roles_and_naming):  # fmt: skip
        section(old, new, out)
    return out
