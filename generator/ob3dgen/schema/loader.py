"""Schema loader: YAML -> meta-schema check -> named semantic passes -> model.

Like Kaitai Struct's compiler, the loader runs ordered passes, each with a
name that appears in its messages, and reports every problem it finds as
``file:line:column: /yaml/path: message [pass]``.  A pass only runs when the
passes it depends on found nothing, so messages never cascade.
"""

from __future__ import annotations

import difflib
import itertools
import json
import re
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, cast

import jsonschema
import jsonschema.validators

from ob3dgen.paths import SCHEMA_DIR

from . import expr as E
from .digest import digest
from .model import (
    Chunk,
    Container,
    Count,
    Encoding,
    Enum,
    EnumValue,
    Erratum,
    ErrorCategory,
    Extension,
    Field,
    FieldType,
    FloatKind,
    FloatVariant,
    IntType,
    PointRule,
    Pref,
    PrefVariable,
    Publisher,
    Ref,
    Revision,
    Role,
    Rule,
    Schema,
    SchemaInfo,
    StateVar,
    Tag,
    TagBase,
    TagsType,
    UnitScale,
    ValueRange,
    version_key,
)
from .yamlsrc import Document, Location, Path_, YamlError, json_pointer
from .yamlsrc import load as load_yaml


def near(name: object, known: Iterable[object], prefix: str = "") -> str:
    """A "did you mean" for a name that is not defined, when a known one is
    close (case aside), or nothing.

    >>> near("UWROD", ["UBYTE", "UWORD", "ULONG"])
    " (did you mean 'UWORD'?)"
    >>> near("numvert", ["NumVERTs", "tags"]), near("zzz", ["UWORD"])
    (" (did you mean 'NumVERTs'?)", '')
    """
    names = [str(k) for k in known]
    folded = {n.lower(): n for n in names}
    hit = difflib.get_close_matches(str(name).lower(), list(folded), n=1, cutoff=0.7)
    return f" (did you mean '{prefix}{folded[hit[0]]}'?)" if hit else ""


# Error categories every codec must be able to report (R25).
REQUIRED_ERRORS = (
    "truncated",
    "bad-size",
    "bad-form",
    "bad-pref",
    "unknown-tag",
    "count-mismatch",
    "leftover-bytes",
    "too-large",
    "bad-model",
    "io-error",
)

# Offsets from a tag base stay below the spacing of the closest bases
# (PRIM_SurfTagBase and PRIM_PrimTagBase are 0x1000 apart).
MAX_TAG_OFFSET = 0x0FFF

_ENCODING_SIZES: dict[str, int] = {
    "ieee-single": 4,
    "ieee-double": 8,
    "m68k-extended": 12,
    "uint8": 1,
    "uint16": 2,
    "uint32": 4,
}


@dataclass(frozen=True)
class Issue:
    location: Location
    path: str
    pass_name: str
    message: str

    def __str__(self) -> str:
        return f"{self.location}: {self.path}: {self.message} [{self.pass_name}]"


class SchemaError(Exception):
    def __init__(self, issues: list[Issue]) -> None:
        super().__init__("\n".join(str(i) for i in issues))
        self.issues = issues


def _whole_pattern(validator: Any, pattern: str, instance: Any, schema: dict[str, Any]) -> Iterator[Any]:
    """JSON Schema's ``pattern``, with ``$`` at its end meaning the end of the text.

    Python's ``$`` also matches before a final newline, so ``name: "OB3D\\n"``
    passed ``^[A-Za-z][A-Za-z0-9_-]{0,31}$`` and reached identifiers and
    package names with its newline."""
    del schema
    if not validator.is_type(instance, "string"):
        return
    if re.search(pattern, instance) is None or (pattern.endswith("$") and instance.endswith("\n")):
        yield jsonschema.ValidationError(f"{instance!r} does not match {pattern!r}")


# The meta-schema's validator: draft 2020-12 with patterns that match whole texts.
MetaValidator = jsonschema.validators.extend(  # type: ignore[no-untyped-call]
    jsonschema.Draft202012Validator, {"pattern": _whole_pattern}
)


def publisher(raw: dict[str, Any] | None) -> Publisher | None:
    """The schema's publisher block (its text checked by the meta-schema's patterns)."""
    if raw is None:
        return None
    return Publisher(tuple(raw["authors"]), raw["homepage"], raw.get("repository"), raw.get("issues"))


def meta_schema() -> dict[str, Any]:
    """The JSON Schema of schema files, shipped beside ob3d.yaml."""
    text = (SCHEMA_DIR / "ob3d.meta.json").read_text(encoding="utf-8")
    return cast(dict[str, Any], json.loads(text))


def extension_meta_schema() -> dict[str, Any]:
    """The shape of an extension schema: tags, tag bases and chunks in exactly
    the language of the main schema (taken from its meta-schema), plus the
    extension's name and the tag range it claims."""
    base = meta_schema()
    props = base["properties"]
    return {
        "$schema": base["$schema"],
        "type": "object",
        "additionalProperties": False,
        "required": ["extension", "tags"],
        "properties": {
            "extension": {
                "type": "object",
                "additionalProperties": False,
                "required": ["name", "title", "version", "doc", "range"],
                "properties": {
                    "name": {"type": "string", "pattern": "^[A-Z][A-Z0-9-]*$"},
                    "title": {"type": "string"},
                    "version": {"type": "string", "pattern": "^[0-9]+(\\.[0-9]+)*$"},
                    "doc": {"type": "string"},
                    "range": {"$ref": "#/$defs/range"},
                },
            },
            "tag_bases": props["tag_bases"],
            "enums": props["enums"],
            "tags": props["tags"],
            "chunks": props["chunks"],
            "allow": {
                "type": "object",
                "propertyNames": {"$ref": "#/$defs/chunkId"},
                "additionalProperties": {"type": "array", "items": {"type": "string"}, "uniqueItems": True},
            },
        },
        "$defs": base["$defs"],
    }


def load_schema(
    path: Path,
    display_name: str | None = None,
    extensions: Sequence[Path] = (),
    extension_names: Sequence[str] | None = None,
) -> Schema:
    """Load and validate a schema file and any extension schemas; raise
    SchemaError with every issue, located in the file it stands in."""
    try:
        doc = load_yaml(path, display_name)
        names = list(extension_names) if extension_names else [p.name for p in extensions]
        ext_docs = [load_yaml(p, name) for p, name in zip(extensions, names, strict=True)]
    except YamlError as exc:
        raise SchemaError([Issue(exc.location, "/", "yaml", exc.message)]) from exc
    return _Builder(doc, ext_docs).build()


@dataclass(frozen=True)
class _ExtensionInfo:
    name: str
    start: int
    end: int
    file: str
    doc: Document


class _Builder:
    def __init__(self, doc: Document, extensions: Sequence[Document] = ()) -> None:
        self.doc = doc
        self.ext_docs = list(extensions)
        self.ext_infos: list[_ExtensionInfo] = []
        self.ext_of_tag: dict[str, _ExtensionInfo] = {}
        self.raw: dict[str, Any] = doc.data if isinstance(doc.data, dict) else {}
        self.issues: list[Issue] = []
        self.pass_name = ""
        self.types: dict[str, IntType] = {}
        self.variants: dict[str, FloatVariant] = {}
        self.kinds: dict[str, FloatKind] = {}
        self.state: dict[str, StateVar] = {}
        self.enums: dict[str, Enum] = {}
        self.bases: dict[str, TagBase] = {}
        self.tags: dict[str, Tag] = {}
        self.chunks: dict[str, Chunk] = {}

    # -- reporting ---------------------------------------------------------
    def issue(self, path: Path_, message: str) -> None:
        self.issues.append(Issue(self.doc.where(path), json_pointer(path), self.pass_name, message))

    def run(self, name: str, step: Callable[[], None]) -> bool:
        self.pass_name = name
        before = len(self.issues)
        step()
        return len(self.issues) == before

    def build(self) -> Schema:
        passes: list[tuple[str, Callable[[], None]]] = [
            ("meta-schema", self.pass_meta),
            ("extensions", self.pass_extensions),
            ("errata-refs", self.pass_errata_refs),
            ("version", self.pass_version),
            ("errors", self.pass_errors),
            ("types", self.pass_types),
            ("enums", self.pass_enums),
            ("tag-values", self.pass_tag_values),
            ("state", self.pass_state_decl),
            ("fields", self.pass_fields),
            ("chunk-tags", self.pass_chunk_tags),
            ("state-setters", self.pass_state_setters),
            ("naming", self.pass_naming),
            ("units", self.pass_units),
            ("roles", self.pass_roles),
        ]
        # The passes after these check independent things, so one run reports
        # every mistake they find; these two give the shape the others read.
        structural = {"meta-schema", "extensions"}
        for name, step in passes:
            if not self.run(name, step) and name in structural:
                raise SchemaError(self.issues)
        if self.issues:
            raise SchemaError(self.issues)
        return self.assemble()

    # -- passes ------------------------------------------------------------
    def pass_meta(self) -> None:
        if not isinstance(self.doc.data, dict):
            self.issue((), "a schema is a YAML mapping")
            return
        validator = MetaValidator(meta_schema())
        errors = sorted(validator.iter_errors(self.doc.data), key=lambda e: [str(p) for p in e.absolute_path])
        for err in errors:
            self.issue(tuple(err.absolute_path), err.message)
        ext_validator = MetaValidator(extension_meta_schema())
        for ext in self.ext_docs:
            for err in sorted(ext_validator.iter_errors(ext.data), key=lambda e: [str(p) for p in e.absolute_path]):
                path = tuple(err.absolute_path)
                self.issues.append(Issue(ext.where(path), json_pointer(path), self.pass_name, err.message))

    def pass_extensions(self) -> None:
        """Merge extension schemas: their tags must lie in a reserved range of
        the base schema, inside the range the extension claims, and no two
        extensions may claim overlapping ranges or one name (R17)."""
        reserved = self.raw["reserved_tag_ranges"]
        for ext in self.ext_docs:
            data: dict[str, Any] = ext.data
            meta = data["extension"]
            start, end = meta["range"]["from"], meta["range"]["to"]

            def here(path: Path_, message: str, ext: Document = ext) -> None:
                self.issues.append(Issue(ext.where(path), json_pointer(path), self.pass_name, message))

            if not any(r["from"] <= start and end <= r["to"] for r in reserved):
                here(
                    ("extension", "range"),
                    f"range {start:#010x}..{end:#010x} is not inside a reserved range of the base schema (R17)",
                )
            for other in self.ext_infos:
                if other.name == meta["name"]:
                    here(("extension", "name"), f"extension {meta['name']} is loaded twice")
                if start <= other.end and other.start <= end:
                    here(
                        ("extension", "range"),
                        f"range {start:#010x}..{end:#010x} overlaps extension {other.name} ({other.file})",
                    )
            info = _ExtensionInfo(meta["name"], start, end, ext.file, ext)
            self.ext_infos.append(info)
            for section in ("tag_bases", "enums", "tags", "chunks"):
                for name, item in data.get(section, {}).items():
                    if name in self.raw[section]:
                        here(
                            (section, name),
                            f"{section[:-1].replace('_', ' ')} {name} is already defined by the "
                            "base schema or another extension",
                        )
                        continue
                    self.raw[section][name] = item
                    self._adopt_locations(ext, (section, name))
                    if section == "tags":
                        self.ext_of_tag[name] = info
            for chunk, names in data.get("allow", {}).items():
                if chunk not in self.raw["chunks"]:
                    here(("allow", chunk), f"chunk {chunk} is not defined")
                    continue
                listed = self.raw["chunks"][chunk].get("tags", [])
                self.raw["chunks"][chunk]["tags"] = [*listed, *names]
                for i, _ in enumerate(names):  # a bad name is reported at its line in the extension
                    self.doc.locations[("chunks", chunk, "tags", len(listed) + i)] = ext.where(("allow", chunk, i))

    def _adopt_locations(self, ext: Document, prefix: Path_) -> None:
        """Errors about a merged item name its line in the extension's file."""
        for path, loc in ext.locations.items():
            if path[: len(prefix)] == prefix:
                self.doc.locations[path] = loc

    def pass_version(self) -> None:
        """The version is revision.errata_level (docs/revisions.md), the history
        says what each version brought, oldest first, and names the current one."""
        info = self.raw["schema"]
        want = f"{info['revision']}.{info['errata_level']}"
        if info["version"] != want:
            self.issue(("schema", "version"), f"version {info['version']} is not revision.errata_level ({want})")
        versions = [h["version"] for h in info["history"]]
        if info["version"] not in versions:
            self.issue(("schema", "history"), f"the history has no entry for version {info['version']}")
        for i, (a, b) in enumerate(itertools.pairwise(versions)):
            if version_key(b) <= version_key(a):
                self.issue(("schema", "history", i + 1, "version"), f"version {b} does not come after {a}")

    def pass_errata_refs(self) -> None:
        known = set(self.raw["errata"])

        def walk(node: Any, path: Path_) -> None:
            if isinstance(node, dict):
                for key, value in node.items():
                    if key == "errata" and isinstance(value, list) and path != ():
                        for i, rid in enumerate(value):
                            if rid not in known:
                                hint = near(rid, known)
                                self.issue((*path, key, i), f"erratum {rid} is not defined under /errata{hint}")
                    else:
                        walk(value, (*path, key))
            elif isinstance(node, list):
                for i, item in enumerate(node):
                    walk(item, (*path, i))

        walk(self.raw, ())

    def pass_errors(self) -> None:
        for name in REQUIRED_ERRORS:
            if name not in self.raw["errors"]:
                self.issue(("errors",), f"error category {name!r} is required (R25)")
        for name, chunk in self.raw["chunks"].items():
            err = chunk.get("max_occurs_error")
            if err is not None and err not in self.raw["errors"]:
                self.issue(("chunks", name, "max_occurs_error"), f"error category {err!r} is not defined")
        for name, var in self.raw["state"].items():
            err = var.get("missing")
            if err is not None and err not in self.raw["errors"]:
                self.issue(("state", name, "missing"), f"error category {err!r} is not defined")

    def pass_types(self) -> None:
        for name, t in self.raw["types"].items():
            self.types[name] = IntType(name, t["size"], t["signed"], t["doc"], tuple(t.get("errata", ())))
        for name, v in self.raw["float_variants"].items():
            path: Path_ = ("float_variants", name)
            encoding = cast(Encoding, v["encoding"])
            if encoding == "charstring":
                lt = v.get("length_type")
                if lt not in self.types:
                    self.issue(
                        (*path, "length_type"), f"a charstring needs a length_type naming an integer type, not {lt!r}"
                    )
                    continue
                if (self.types[lt].size, self.types[lt].signed) != (2, False):
                    # Every runtime reads the length as two bytes (the encoding is
                    # a runtime routine, not generated), so another width would be
                    # a fact the codecs ignore: refuse it until they honour it.
                    self.issue(
                        (*path, "length_type"),
                        f"a charstring's length is a 2-byte unsigned integer; {lt} is "
                        f"{self.types[lt].size} bytes{' signed' if self.types[lt].signed else ''}",
                    )  # and go on with the variant, so its users report nothing more
                size, min_size = None, self.types[lt].size
            else:
                size = v.get("size")
                if size != _ENCODING_SIZES[encoding]:
                    self.issue((*path, "size"), f"encoding {encoding} is {_ENCODING_SIZES[encoding]} bytes, not {size}")
                    continue
                min_size = size
            self.variants[name] = FloatVariant(name, encoding, size, min_size, v["doc"], tuple(v.get("errata", ())))
        pref_vars = self.raw["pref"]["variables"]
        for name, k in self.raw["float_kinds"].items():
            path = ("float_kinds", name)
            variants = []
            for i, vname in enumerate(k["variants"]):
                if vname not in self.variants:
                    hint = near(vname, self.variants)
                    self.issue((*path, "variants", i), f"float variant {vname!r} is not defined{hint}")
                else:
                    variants.append(self.variants[vname])
            if k["default"] not in k["variants"]:
                self.issue((*path, "default"), f"default {k['default']!r} is not one of the kind's variants")
            divisor = k.get("divisor")
            if divisor is not None and pref_vars.get(divisor, {}).get("value_type") != "number":
                self.issue((*path, "divisor"), f"divisor {divisor!r} must be a numeric PREF variable")
            if pref_vars.get(k["pref"], {}).get("float_kind") != name:
                self.issue((*path, "pref"), f"PREF variable {k['pref']!r} must exist with float_kind: {name}")
            if len(variants) == len(k["variants"]) and k["default"] in self.variants:
                self.kinds[name] = FloatKind(
                    name,
                    k["pref"],
                    tuple(variants),
                    self.variants[k["default"]],
                    divisor,
                    k["doc"],
                    tuple(k.get("errata", ())),
                )
        for name, pv in pref_vars.items():
            fk = pv.get("float_kind")
            if fk is not None and fk not in self.raw["float_kinds"]:
                self.issue(
                    ("pref", "variables", name, "float_kind"),
                    f"float kind {fk!r} is not defined{near(fk, self.raw['float_kinds'])}",
                )
            if pv.get("values") and pv.get("default") is not None and pv["default"] not in pv["values"]:
                self.issue(("pref", "variables", name, "default"), "default is not one of the values")
            self.check_units(name, pv, pref_vars)
        pchunk = self.raw["pref"]["chunk"]
        if pchunk not in self.raw["chunks"]:
            self.issue(("pref", "chunk"), f"chunk {pchunk!r} is not defined")
        elif not any(
            f["name"] == self.raw["pref"]["field"] and f.get("text") for f in self.raw["chunks"][pchunk]["record"]
        ):
            self.issue(("pref", "field"), f"{pchunk} has no text field {self.raw['pref']['field']!r}")

    def check_units(self, name: str, pv: dict[str, Any], pref_vars: dict[str, Any]) -> None:
        """A unit variable's scales (R41): each a value of the variable, exactly one with no
        scale (the unit the others are said in), offsets and pers numbers or number variables."""
        units = pv.get("units")
        if units is None:
            return
        path: Path_ = ("pref", "variables", name, "units")
        for unit, scale in units.items():
            if unit not in pv.get("values", []):
                self.issue((*path, unit), f"{unit!r} is not one of {name}'s values")
            for key in ("offset", "per"):
                ref = scale.get(key)
                if isinstance(ref, str) and pref_vars.get(ref, {}).get("value_type") != "number":
                    self.issue((*path, unit, key), f"{ref!r} must be a numeric PREF variable or a number")
        bases = [unit for unit, scale in units.items() if not scale]
        if len(bases) != 1:
            self.issue(path, f"exactly one unit must have no scale (the one the others are said in), not {len(bases)}")

    def pass_enums(self) -> None:
        for name, e in self.raw["enums"].items():
            path: Path_ = ("enums", name)
            t = self.types.get(e["type"])
            if t is None:
                hint = near(e["type"], self.types)
                self.issue((*path, "type"), f"integer type {e['type']!r} is not defined{hint}")
                continue
            seen_names: set[str] = set()
            seen_values: set[int] = set()
            values = []
            for i, v in enumerate(e["values"]):
                if v["name"] in seen_names:
                    self.issue((*path, "values", i, "name"), f"{v['name']} is listed twice")
                if v["value"] in seen_values:
                    self.issue((*path, "values", i, "value"), f"value {v['value']:#x} is listed twice")
                if v["value"] > t.max_value:
                    self.issue((*path, "values", i, "value"), f"value {v['value']:#x} does not fit in {t.name}")
                if e["kind"] == "flags" and v["value"] & (v["value"] - 1):
                    self.issue((*path, "values", i, "value"), f"flag {v['name']} must be a single bit")
                seen_names.add(v["name"])
                seen_values.add(v["value"])
                values.append(EnumValue(v["name"], v["value"], v["doc"]))
            reserved = []
            for i, r in enumerate(e.get("reserved", [])):
                if r["from"] > r["to"]:
                    self.issue((*path, "reserved", i), "a range's from is above its to")
                clash = [v.name for v in values if r["from"] <= v.value <= r["to"]]
                if clash:
                    self.issue((*path, "reserved", i), f"reserved range holds defined values {clash}")
                reserved.append(ValueRange(r["from"], r["to"], r.get("doc", ""), r.get("name")))
            self.enums[name] = Enum(
                name,
                e["kind"],
                t,
                tuple(values),
                tuple(reserved),
                bool(e.get("open", False)),
                e["doc"],
                tuple(e.get("errata", ())),
                e.get("names", "source"),
            )

    def pass_tag_values(self) -> None:
        for name, b in self.raw["tag_bases"].items():
            self.bases[name] = TagBase(name, b["value"], b["doc"])
        ranges = self.raw["reserved_tag_ranges"]
        seen: dict[int, str] = {}
        for name, t in self.raw["tags"].items():
            path: Path_ = ("tags", name)
            base = self.bases.get(t["base"])
            if base is None:
                hint = near(t["base"], self.bases)
                self.issue((*path, "base"), f"tag base {t['base']!r} is not defined under /tag_bases{hint}")
                continue
            if t["offset"] > MAX_TAG_OFFSET:
                self.issue((*path, "offset"), f"offset {t['offset']} is beyond {MAX_TAG_OFFSET:#x}")
            expected = base.value + t["offset"]
            if t["value"] != expected:
                self.issue(
                    (*path, "value"), f"value {t['value']:#010x} is not {t['base']} + {t['offset']} = {expected:#010x}"
                )
            if t["value"] in seen:
                self.issue((*path, "value"), f"value {t['value']:#010x} is already {seen[t['value']]}'s")
            seen[t["value"]] = name
            ext = self.ext_of_tag.get(name)
            if ext is not None:
                if not ext.start <= t["value"] <= ext.end:
                    self.issue(
                        (*path, "value"),
                        f"value {t['value']:#010x} lies outside extension {ext.name}'s "
                        f"range {ext.start:#010x}..{ext.end:#010x}",
                    )
                continue
            for r in ranges:
                if r["from"] <= t["value"] <= r["to"] and not r.get("revisions"):
                    self.issue((*path, "value"), f"value {t['value']:#010x} lies in the reserved range {r['name']}")

    def pass_state_decl(self) -> None:
        for name, s in self.raw["state"].items():
            sb = s["set_by"]
            self.state[name] = StateVar(
                name,
                sb.get("tag"),
                sb.get("chunk"),
                sb["field"],
                s.get("default"),
                s.get("missing"),
                s["doc"],
                tuple(s.get("errata", ())),
            )

    def pass_fields(self) -> None:
        for name, t in self.raw["tags"].items():
            path: Path_ = ("tags", name)
            self.json_keys_free(t["fields"], (*path, "fields"), ("tag", "extension"), "a tag object")
            fields = self.fields(t["fields"], (*path, "fields"), allow_tags=False)
            base = self.bases[t["base"]]
            ext = self.ext_of_tag.get(name)
            self.tags[name] = Tag(
                name=name,
                value=t["value"],
                base=base.name,
                offset=t["offset"],
                fields=fields,
                doc=t["doc"],
                path=json_pointer(path),
                errata=tuple(t.get("errata", ())),
                requires_before=t.get("requires_before"),
                keyframe_time=bool(t.get("keyframe_time")),
                source=t.get("source"),
                extension=ext.name if ext else None,
            )
        for name, c in self.raw["chunks"].items():
            path = ("chunks", name)
            if c["layout"] == "single":  # its fields stand in the chunk object itself
                self.json_keys_free(c["record"], (*path, "record"), ("id", "raw"), "a chunk object")
            fields = self.fields(c["record"], (*path, "record"), allow_tags=True)
            count_type = None
            if c["layout"] == "counted":
                count_type = self.types.get(c["count"]["type"])
                if count_type is None or count_type.signed:
                    self.issue(
                        (*path, "count", "type"),
                        f"record count type {c['count']['type']!r} must be an unsigned integer type",
                    )
            tags_fields = [f for f in fields if f.is_tags]
            if len(tags_fields) > 1:
                self.issue((*path, "record"), "a record holds at most one tags field")
            if tags_fields and fields[-1] is not tags_fields[0]:
                self.issue((*path, "record"), "the tags field must be the record's last field")
            if "tags" in c and not tags_fields:
                self.issue((*path, "tags"), "a chunk without a tags field lists no tags")
            rules = tuple(
                Rule(r["id"], r["doc"], tuple(r.get("errata", ())), self.point_rule((*path, "rules", k), c, r))
                for k, r in enumerate(c.get("rules", []))
            )
            self.chunks[name] = Chunk(
                name,
                c["layout"],
                c.get("count", {}).get("name"),
                count_type,
                fields,
                tuple(c.get("tags", ())),
                c["doc"],
                json_pointer(path),
                c.get("source"),
                c.get("presence"),
                tuple(c.get("requires", ())),
                c.get("max_occurs"),
                c.get("max_occurs_error"),
                c.get("position"),
                rules,
                tuple(c.get("errata", ())),
            )

    def json_keys_free(self, raw: list[dict[str, Any]], path: Path_, taken: tuple[str, ...], where: str) -> None:
        """A model field is a key of its OB3D-JSON object, beside the keys the
        format itself puts there (docs/ob3d-json.md): they must not meet."""
        for i, f in enumerate(raw):
            if isinstance(f.get("name"), str) and f["name"] in taken:
                self.issue((*path, i, "name"), f"{f['name']!r} is a key OB3D-JSON already uses in {where}")

    def fields(self, raw: list[dict[str, Any]], path: Path_, allow_tags: bool) -> tuple[Field, ...]:
        """Check one field list and build its fields (structural lengths resolved)."""
        by_name: dict[str, int] = {}
        lengths: dict[str, list[tuple[str, int]]] = {}  # length field -> [(array, factor)]
        lines: dict[str, str] = {}
        broken: set[int] = set()  # fields whose count did not parse
        for i, f in enumerate(raw):
            fpath = (*path, i)
            if f["name"] in by_name:
                self.issue((*fpath, "name"), f"field {f['name']!r} is defined twice")
            by_name[f["name"]] = i
            if "count" in f and isinstance(f["count"], str):
                try:
                    parsed = E.parse(f["count"])
                except E.ExprError as exc:
                    self.issue((*fpath, "count"), str(exc))
                    broken.add(i)
                    continue
                fnames, cnames = E.names(parsed)
                for cname in cnames:
                    if cname not in self.state:
                        self.issue(
                            (*fpath, "count"),
                            f"state variable ctx.{cname} is not declared under /state{near(cname, self.state, 'ctx.')}",
                        )
                if fnames:
                    lin = E.linear_field(parsed)
                    if lin is None or cnames:
                        self.issue((*fpath, "count"), "a count may use a field only as FIELD or FIELD * N")
                        continue
                    target, factor = lin
                    j = by_name.get(target)
                    if j is None or j >= i:
                        earlier = [str(g["name"]) for g in raw[:i]]
                        self.issue(
                            (*fpath, "count"),
                            f"{target!r} is not a field defined before {f['name']!r}{near(target, earlier)}",
                        )
                        continue
                    tf = raw[j]
                    if tf["type"] not in self.types or "count" in tf or self.types[tf["type"]].signed:
                        self.issue(
                            (*fpath, "count"), f"{target!r} must be an unsigned integer scalar to count {f['name']!r}"
                        )
                        continue
                    # One length may size several arrays (parallel arrays): the first one
                    # written sets it and every other must agree.
                    lengths.setdefault(target, []).append((f["name"], factor))
            lo = f.get("lines_of")
            if lo is not None:
                lines[f["name"]] = lo
        built = []
        for i, f in enumerate(raw):
            fpath = (*path, i)
            ftype = self.field_type(f, fpath, allow_tags)
            if ftype is None or i in broken:
                continue
            count = self.count(f, fpath)
            if f.get("text") and not (f["type"] == "UBYTE" and count is not None):
                self.issue((*fpath, "text"), "text is only for UBYTE arrays")
            lo = f.get("lines_of")
            if lo is not None:
                j = by_name.get(lo)
                if j is None or j <= i or not raw[j].get("text"):
                    self.issue((*fpath, "lines_of"), f"{lo!r} is not a text field after {f['name']!r}")
                if f["name"] in lengths:
                    self.issue((*fpath, "lines_of"), "a line count cannot also be a length")
            for key in ("enum", "flags"):
                if key in f:
                    en = self.enums.get(f[key])
                    if en is None:
                        self.issue((*fpath, key), f"enum {f[key]!r} is not defined{near(f[key], self.enums)}")
                    elif (en.kind == "flags") != (key == "flags"):
                        self.issue((*fpath, key), f"{f[key]!r} is {en.kind}, not {key}")
                    elif en.type.name != f["type"]:
                        self.issue((*fpath, key), f"{f[key]!r} is {en.type.name}, the field {f['type']}")
            ref = None
            if "ref" in f:
                ref = self.ref(f["ref"], (*fpath, "ref"))
            sized = lengths.get(f["name"], [])
            length_of, factor = sized[0] if sized else (None, 1)
            built.append(
                Field(
                    name=f["name"],
                    type=ftype,
                    path=json_pointer(fpath),
                    count=count,
                    text=bool(f.get("text")),
                    length_of=length_of,
                    length_factor=factor,
                    length_shared=tuple(sized[1:]),
                    lines_of=lo,
                    enum=f.get("enum"),
                    flags=f.get("flags"),
                    ref=ref,
                    shape=tuple(f.get("shape", ())),
                    unit=f.get("unit"),
                    doc=f.get("doc", ""),
                    errata=tuple(f.get("errata", ())),
                )
            )
        return tuple(built)

    def field_type(self, f: dict[str, Any], path: Path_, allow_tags: bool) -> FieldType | None:
        tname = f["type"]
        if tname == "tags":
            if not allow_tags:
                self.issue((*path, "type"), "tags fields stand only in chunk records")
                return None
            ct = self.types.get(f.get("count_type", ""))
            if ct is None or ct.signed:
                self.issue((*path, "count_type"), "a tags field needs an unsigned count_type")
                return None
            return TagsType(ct)
        if "count_type" in f:
            self.issue((*path, "count_type"), "count_type is only for tags fields")
        if tname in self.types:
            return self.types[tname]
        if tname in self.kinds:
            return self.kinds[tname]
        known = [*self.types, *self.kinds, "tags"]
        self.issue(
            (*path, "type"), f"type {tname!r} is neither an integer type, a float kind nor 'tags'{near(tname, known)}"
        )
        return None

    def count(self, f: dict[str, Any], path: Path_) -> Count | None:
        raw = f.get("count")
        if raw is None:
            return None
        if isinstance(raw, int):
            return Count("fixed", str(raw), value=raw)
        parsed = E.parse(raw)
        lin = E.linear_field(parsed)
        if lin is not None:
            return Count("length", raw, field=lin[0], factor=lin[1], expr=parsed)
        _, cnames = E.names(parsed)
        if not cnames:
            value = E.evaluate(parsed, {})
            assert value is not None  # no state read, so always known
            return Count("fixed", raw, value=value)
        return Count("context", raw, expr=parsed, state=tuple(dict.fromkeys(cnames)))

    def ref(self, text: str, path: Path_) -> Ref | None:
        chunk, _, key = text.partition(".")
        if chunk != "self" and chunk not in self.raw["chunks"]:
            self.issue(path, f"reference target {chunk!r} is not a chunk")
            return None
        if key and not any(rf["name"] == key for rf in self.raw["chunks"][chunk]["record"]):
            self.issue(path, f"{chunk} records have no field {key!r}")
            return None
        return Ref(chunk, key or None)

    def point_rule(self, path: tuple[str | int, ...], chunk: dict, rule: dict) -> PointRule | None:  # type: ignore[type-arg]
        """A rule's ``points``: the counted array is the chunk's, the basis tag is in
        its list with a keyed ref, the step a field of the records it names."""
        raw = rule.get("points")
        if raw is None:
            return None
        where = (*path, "points")
        array = next((f for f in chunk.get("record", []) if f["name"] == raw["count"]), None)
        if array is None or "count" not in array:
            self.issue((*where, "count"), f"{raw['count']!r} is not an array field of the chunk's records")
            return None
        basis = raw["basis"]
        tag = self.raw["tags"].get(basis["tag"])
        if tag is None or basis["tag"] not in chunk.get("tags", []):
            self.issue((*where, "basis", "tag"), f"{basis['tag']!r} is not a tag of the chunk's list")
            return None
        field = next((f for f in tag["fields"] if f["name"] == basis["field"]), None)
        ref = str(field.get("ref", "")) if field is not None else ""
        if field is None or "." not in ref:
            self.issue((*where, "basis", "field"), f"{basis['tag']}.{basis['field']} is not a keyed ref (chunk.field)")
            return None
        target = self.raw["chunks"].get(ref.split(".")[0], {})
        if not any(f["name"] == raw["step"] for f in target.get("record", [])):
            self.issue((*where, "step"), f"{ref.split('.')[0]} records have no field {raw['step']!r}")
            return None
        members = {v["value"] for v in self.raw["enums"].get(field.get("enum", ""), {}).get("values", [])}
        steps = tuple(sorted((int(k), int(v)) for k, v in (raw.get("steps") or {}).items()))
        for value, _ in steps:
            if value not in members:
                what = f"{basis['tag']}.{basis['field']}"
                self.issue((*where, "steps", value), f"{value} is not a value {what}'s enum names")
        return PointRule(raw["count"], basis["tag"], basis["field"], raw["step"], raw["minimum"], steps)

    def pass_chunk_tags(self) -> None:
        allowed: dict[str, list[str]] = {}
        for name, c in self.raw["chunks"].items():
            for i, tname in enumerate(c.get("tags", [])):
                if tname not in self.raw["tags"]:
                    hint = near(tname, self.raw["tags"])
                    self.issue(("chunks", name, "tags", i), f"tag {tname!r} is not defined under /tags{hint}")
                allowed.setdefault(tname, []).append(name)
            for i, req in enumerate(c.get("requires", [])):
                if req not in self.raw["chunks"]:
                    self.issue(("chunks", name, "requires", i), f"chunk {req!r} is not defined")
        for name, t in self.raw["tags"].items():
            rb = t.get("requires_before")
            if rb is not None and rb not in self.raw["tags"]:
                self.issue(("tags", name, "requires_before"), f"tag {rb!r} is not defined{near(rb, self.raw['tags'])}")
            if t.get("keyframe_time"):
                fs = t["fields"]
                kinds = self.raw.get("float_kinds", {})
                scalar_float = len(fs) == 1 and fs[0]["type"] in kinds and "count" not in fs[0]
                if not scalar_float:
                    self.issue(("tags", name, "keyframe_time"), "a keyframe time is a tag of one float field (R21)")
        for name, tag in list(self.tags.items()):
            self.tags[name] = replace(tag, chunks=tuple(allowed.get(name, ())))

    def pass_units(self) -> None:
        """A field's unit is a PREF variable that names units (it has values)."""
        variables = self.raw["pref"].get("variables", {})
        for where, item in (("tags", self.raw["tags"]), ("chunks", self.raw["chunks"])):
            for name, body in item.items():
                for i, f in enumerate(body.get("fields", body.get("record", []))):
                    unit = f.get("unit")
                    if unit is not None and not variables.get(unit, {}).get("values"):
                        key = "fields" if where == "tags" else "record"
                        hint = near(unit, {k: v for k, v in variables.items() if v.get("values")})
                        self.issue((where, name, key, i, "unit"), f"{unit!r} is not a PREF variable of units{hint}")

    def pass_naming(self) -> None:
        """A word split only splits: its words put together are the name part."""
        for part, split in self.raw.get("naming", {}).get("words", {}).items():
            if "".join(split.split()) != part:
                self.issue(("naming", "words", part), f"{split!r} does not spell {part!r}: a split keeps every letter")

    def pass_roles(self) -> None:
        """A role names a chunk, a tag its list allows, a field of that tag and,
        for an enum field, one of its members."""
        self.roles: list[Role] = []
        for name, r in self.raw.get("roles", {}).items():
            path = ("roles", name)
            chunk = self.raw["chunks"].get(r["chunk"])
            if chunk is None:
                hint = near(r["chunk"], self.raw["chunks"])
                self.issue((*path, "chunk"), f"chunk {r['chunk']!r} is not defined{hint}")
                continue
            if "tag" in r:
                tag = self.raw["tags"].get(r["tag"])
                if tag is None:
                    self.issue((*path, "tag"), f"tag {r['tag']!r} is not defined{near(r['tag'], self.raw['tags'])}")
                    continue
                if r["tag"] not in chunk.get("tags", []):
                    self.issue((*path, "tag"), f"{r['tag']} is not in {r['chunk']}'s tag list")
                owner, fields = r["tag"], tag["fields"]
            else:  # a field of the chunk's records themselves
                owner, fields = f"{r['chunk']}'s record", chunk.get("record", [])
            field = next((f for f in fields if f["name"] == r["field"] and f.get("type") != "tags"), None)
            if field is None:
                names = {f["name"]: None for f in fields}
                self.issue((*path, "field"), f"{owner} has no field {r['field']!r}{near(r['field'], names)}")
                continue
            value = None
            if "value" in r:
                enum = self.raw["enums"].get(field.get("enum") or field.get("flags") or "", {})
                members = {v["name"]: v["value"] for v in enum.get("values", [])}
                if r["value"] not in members:
                    self.issue((*path, "value"), f"{r['value']!r} is not a member of {owner}.{r['field']}'s enum")
                    continue
                value = members[r["value"]]
            unit = r.get("unit")
            if unit is not None:
                variable = self.raw["pref"]["variables"].get(field.get("unit", ""), {})
                if unit not in variable.get("values", []):
                    where = f"its unit {field['unit']}" if "unit" in field else "it has no unit"
                    self.issue((*path, "unit"), f"{unit!r} is not a value {owner}.{r['field']} can take: {where}")
                    continue
            self.roles.append(Role(name, r["chunk"], r.get("tag"), r["field"], r["doc"], value, unit))

    def pass_state_setters(self) -> None:
        for name, s in self.state.items():
            path: Path_ = ("state", name, "set_by")
            owner: tuple[Field, ...] | None
            if s.set_by_tag in self.raw["tags"] and s.set_by_tag not in self.tags:
                continue  # the tag itself did not build: its own pass said why
            if s.set_by_chunk in self.raw["chunks"] and s.set_by_chunk not in self.chunks:
                continue
            if s.set_by_tag is not None:
                owner = self.tags[s.set_by_tag].fields if s.set_by_tag in self.tags else None
                what = f"tag {s.set_by_tag}"
            else:
                assert s.set_by_chunk is not None
                owner = self.chunks[s.set_by_chunk].record if s.set_by_chunk in self.chunks else None
                what = f"chunk {s.set_by_chunk}"
            if owner is None:
                self.issue(path, f"{what} is not defined")
                continue
            target = next((f for f in owner if f.name == s.set_by_field), None)
            raw_owner = self.raw["tags"][s.set_by_tag] if s.set_by_tag else self.raw["chunks"][s.set_by_chunk]
            raw_fields = raw_owner.get("fields", raw_owner.get("record", []))
            raw_type = next((f.get("type") for f in raw_fields if f["name"] == s.set_by_field), None)
            if raw_type is not None and raw_type not in self.types and raw_type not in self.kinds:
                continue  # its type did not resolve: the fields pass said so
            if target is None or not isinstance(target.type, IntType) or target.is_array:
                self.issue((*path, "field"), f"{what} has no integer scalar field {s.set_by_field!r}")
                continue
            self.mark_setter(owner, target, name, s)

    def mark_setter(self, owner: tuple[Field, ...], target: Field, var: str, s: StateVar) -> None:
        updated = replace(target, sets_state=(*target.sets_state, var))
        new_fields = tuple(updated if f is target else f for f in owner)
        if s.set_by_tag is not None:
            t = self.tags[s.set_by_tag]
            self.tags[t.name] = replace(t, fields=new_fields)
        else:
            c = self.chunks[cast(str, s.set_by_chunk)]
            self.chunks[c.name] = replace(c, record=new_fields)

    # -- assembly ----------------------------------------------------------
    def assemble(self) -> Schema:
        r = self.raw
        info = r["schema"]
        history = tuple(
            Revision(h["version"], h["date"], h["summary"], tuple(h.get("errata", ()))) for h in info["history"]
        )
        c = r["container"]
        pref = r["pref"]
        pvars = tuple(
            PrefVariable(
                n,
                tuple(v.get("values", ())),
                v.get("value_type"),
                v.get("float_kind"),
                v.get("default"),
                v["doc"],
                tuple(v.get("errata", ())),
                tuple(UnitScale(u, **scale) for u, scale in v.get("units", {}).items()),
            )
            for n, v in pref["variables"].items()
        )
        return Schema(
            info=SchemaInfo(
                info["name"], info["title"], info["revision"], info["errata_level"], info["version"], history,
                info.get("source"), info.get("attribution"), publisher(info.get("publisher")),
            ),
            container=Container(c["form_id"], c["form_type"], c["doc"], c.get("source"), tuple(c.get("errata", ()))),
            types=tuple(self.types.values()),
            float_variants=tuple(self.variants.values()),
            float_kinds=tuple(self.kinds.values()),
            pref=Pref(pref["chunk"], pref["field"], pref["doc"], pvars, tuple(pref.get("errata", ()))),
            errors=tuple(ErrorCategory(n, e["phase"], e["doc"]) for n, e in r["errors"].items()),
            state=tuple(self.state.values()),
            errata=tuple(
                Erratum(k, v["title"], v["impact"], v["source"], v["reading"], v.get("why"))
                for k, v in r["errata"].items()
            ),
            enums=tuple(self.enums.values()),
            tag_bases=tuple(self.bases.values()),
            reserved_ranges=tuple(
                ValueRange(x["from"], x["to"], x["doc"], x["name"], bool(x.get("revisions")))
                for x in r["reserved_tag_ranges"]
            ),
            chunks=tuple(self.chunks.values()),
            tags=tuple(sorted(self.tags.values(), key=lambda t: t.value)),
            source_name=" + ".join([self.doc.file, *(e.file for e in self.ext_infos)]),
            words=tuple((part, tuple(split.split())) for part, split in r.get("naming", {}).get("words", {}).items()),
            roles=tuple(self.roles),
            digest=digest([self.doc.text, *(e.doc.text for e in self.ext_infos)]),
            extensions=tuple(
                Extension(
                    e.name,
                    e.doc.data["extension"]["title"],
                    e.doc.data["extension"]["version"],
                    e.doc.data["extension"]["doc"],
                    e.start,
                    e.end,
                    e.file,
                )
                for e in self.ext_infos
            ),
        )
