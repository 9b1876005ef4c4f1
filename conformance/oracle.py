"""An independent OB3D reader and writer built with construct at run time.

It interprets the schema model directly (nothing here is generated) and
shares no code with the generated codecs: PREF lines, float encodings and
the IFF framing are written again from RESOLUTIONS.md.  Its output is the
plain data of OB3D-JSON (``json.loads`` of the canonical text), so a test
can compare it with any codec.  Record state (R18, R26) lives in a dict that
a custom construct, ``TagList``, resets per record and updates after each
tag; counts use lambdas over it.

The oracle says only whether input is valid (it raises ``OracleError``);
error categories are the codecs' business.
"""

from __future__ import annotations

import struct
from collections.abc import Callable
from typing import Any

import construct as cs
from ob3dgen.schema.expr import Expr, evaluate
from ob3dgen.schema.model import Chunk, Field, FloatKind, IntType, Schema, TagsType

Plain = dict[str, Any]


class OracleError(Exception):
    pass


_INTS = {
    (1, False): cs.Int8ub,
    (1, True): cs.Int8sb,
    (2, False): cs.Int16ub,
    (2, True): cs.Int16sb,
    (4, False): cs.Int32ub,
    (4, True): cs.Int32sb,
}


def _hex(width: int) -> Callable[[cs.Construct], cs.Construct]:
    def make(sub: cs.Construct) -> cs.Construct:
        return cs.ExprAdapter(sub, lambda obj, ctx: f"{obj:0{width}x}", lambda obj, ctx: int(obj, 16))

    return make


def _float_construct(encoding: str) -> cs.Construct:
    if encoding == "ieee-single":
        return _hex(8)(cs.Int32ub)
    if encoding == "ieee-double":
        return _hex(16)(cs.Int64ub)
    if encoding == "m68k-extended":
        return _hex(24)(cs.BytesInteger(12))
    if encoding == "charstring":
        return cs.PascalString(cs.Int16ub, "latin-1")
    return {"uint8": cs.Int8ub, "uint16": cs.Int16ub, "uint32": cs.Int32ub}[encoding]


def _count(chunk: Chunk) -> cs.Construct:
    """A counted chunk's record count, as wide as its count_type."""
    assert chunk.count_type is not None
    return _INTS[chunk.count_type.size, False]


def _eval(expr: Expr, state: dict[str, int | None], fields: Any) -> int:
    n = evaluate(expr, state, fields)
    if n is None:
        raise OracleError("a size that cannot be known here (R18)")
    return n


def pref_values(text: str) -> dict[str, str]:
    """R12 and R31, written again: split at the first '=', trim blanks, upper-case, last wins."""
    values: dict[str, str] = {}
    for line in text.split("\n"):
        if "=" in line:
            name, value = line.split("=", 1)
            values[name.strip(" \t").upper()] = value.strip(" \t").upper()
    return values


class Oracle:
    def __init__(self, schema: Schema) -> None:
        self.schema = schema
        self.tag_by_value = {t.value: t for t in schema.tags}
        self.tag_by_name = {t.name: t for t in schema.tags}

    # -- float settings (R4, R6) -------------------------------------------
    def settings(self, prefs: str | None) -> dict[str, cs.Construct]:
        values = pref_values(prefs or "")
        out: dict[str, cs.Construct] = {}
        for kind in self.schema.float_kinds:
            name = values.get(kind.pref, kind.default.name)
            if name not in [v.name for v in kind.variants]:
                raise OracleError(f"{kind.pref}={name} not allowed")
            out[kind.name] = _float_construct(kind.variant(name).encoding)
        return out

    # -- constructs --------------------------------------------------------
    def _element(self, f: Field, floats: dict[str, cs.Construct]) -> cs.Construct:
        if isinstance(f.type, FloatKind):
            return floats[f.type.name]
        assert isinstance(f.type, IntType)
        return _INTS[f.type.size, f.type.signed]

    def _field(
        self,
        f: Field,
        floats: dict[str, cs.Construct],
        state: dict[str, int | None],
        chunk: str | None,
    ) -> cs.Construct:
        if isinstance(f.type, TagsType):
            return TagList(self, floats, state, _INTS[f.type.count_type.size, False], chunk)
        if f.length_of is not None:
            arr, k = f.length_of, f.length_factor
            return cs.Rebuild(_INTS[f.type.size, False], lambda ctx: len(ctx[arr]) // k)  # type: ignore[union-attr]
        if f.lines_of is not None:
            text = f.lines_of
            return cs.Rebuild(_INTS[f.type.size, False], lambda ctx: ctx[text].count("\n"))  # type: ignore[union-attr]
        elem = self._element(f, floats)
        if f.count is None:
            return elem
        c = f.count
        expr = c.expr
        count: Any = (
            c.value if c.kind == "fixed" else (lambda ctx: _eval(expr, self.record_state(chunk, state, ctx), ctx))  # type: ignore[arg-type]
        )
        if f.text:
            return cs.ExprAdapter(
                cs.Bytes(count), lambda obj, ctx: bytes(obj).decode("latin-1"), lambda obj, ctx: obj.encode("latin-1")
            )
        return cs.Array(count, elem)

    def record_struct(
        self,
        fields: tuple[Field, ...],
        floats: dict[str, cs.Construct],
        state: dict[str, int | None],
        chunk: str | None = None,
    ) -> cs.Construct:
        """The fields of a tag, or with ``chunk`` of that chunk's records."""
        return cs.Struct(*[f.name / self._field(f, floats, state, chunk) for f in fields])

    def record_state(self, chunk: str | None, state: dict[str, int | None], ctx: Any) -> dict[str, int | None]:
        """The state as a record of ``chunk`` has it at ``ctx``: the variables
        its own fields set so far, over what the tags before set (R18)."""
        if chunk is None:
            return state
        mine = {
            v.name: int(ctx[v.set_by_field])
            for v in self.schema.state
            if v.set_by_chunk == chunk and v.set_by_field in ctx
        }
        return {**state, **mine} if mine else state

    # -- decoding ----------------------------------------------------------
    def decode(self, data: bytes) -> Plain:
        form = cs.Struct(
            "id" / cs.Const(self.schema.container.form_id.encode("latin-1")),
            "size" / cs.Int32ub,
            "type" / cs.Const(self.schema.container.form_type.encode("latin-1")),
            "body" / cs.Bytes(this_size_minus_4),
            cs.Terminated,
        )
        try:
            top = form.parse(data)
        except cs.ConstructError as exc:
            raise OracleError(f"container: {exc}") from None
        chunk = cs.Struct(
            "id" / cs.Bytes(4), "size" / cs.Int32ub, "data" / cs.Bytes(cs.this.size), cs.Padding(cs.this.size % 2)
        )
        try:
            heads = cs.GreedyRange(chunk).parse(top.body)
            used = sum(8 + h.size + h.size % 2 for h in heads)
        except cs.ConstructError as exc:
            raise OracleError(f"chunks: {exc}") from None
        if used != len(top.body):
            raise OracleError("stray bytes or a chunk past the FORM's end")
        pref_chunk = self.schema.chunk(self.schema.pref.chunk)
        prefs = [h for h in heads if h.id == pref_chunk.name.encode("latin-1")]
        if len(prefs) > 1:
            raise OracleError("two PREF chunks")
        text = None
        if prefs:
            text = self._chunk(pref_chunk, prefs[0].data, {})[self.schema.pref.field]
        floats = self.settings(text)
        known = {c.name.encode("latin-1"): c for c in self.schema.chunks}
        chunks = []
        for h in heads:
            spec = known.get(bytes(h.id))
            if spec is None:
                chunks.append({"id": bytes(h.id).decode("latin-1"), "raw": bytes(h.data).hex()})
            else:
                chunks.append({"id": spec.name, **self._chunk(spec, bytes(h.data), floats)})
        return {"format": "OB3D-JSON/1", "chunks": chunks}

    def _chunk(self, spec: Chunk, data: bytes, floats: dict[str, cs.Construct]) -> Plain:
        state: dict[str, int | None] = {}
        rec = RecordWithState(self, spec, self.record_struct(spec.record, floats, state, spec.name), state)
        whole = (
            cs.Struct("records" / cs.PrefixedArray(_count(spec), rec), cs.Terminated)
            if spec.layout == "counted"
            else cs.Struct("record" / rec, cs.Terminated)
        )
        try:
            parsed = whole.parse(data)
        except (cs.ConstructError, OracleError, UnicodeDecodeError) as exc:
            raise OracleError(f"{spec.name}: {exc}") from None
        records = parsed.records if spec.layout == "counted" else [parsed.record]
        for r in records:
            for f in spec.record:
                text = r[f.lines_of] if f.lines_of else None
                if text is not None and ((text and not text.endswith("\n")) or text.count("\n") != r[f.name]):
                    raise OracleError(f"{spec.name}.{f.name}: line count disagrees with the text (R12)")
        if spec.layout == "counted":
            return {"records": [self._plain_fields(spec.record, r) for r in parsed.records]}
        return self._plain_fields(spec.record, parsed.record)

    def _plain_fields(self, fields: tuple[Field, ...], parsed: Any) -> Plain:
        return {f.name: _plain(parsed[f.name]) for f in fields if not f.derived}

    # -- encoding ----------------------------------------------------------
    def encode(self, doc: Plain) -> bytes:
        pref = [c for c in doc["chunks"] if c["id"] == self.schema.pref.chunk and "raw" not in c]
        floats = self.settings(pref[0][self.schema.pref.field] if pref else None)
        body = self.schema.container.form_type.encode("latin-1")
        known = {c.name: c for c in self.schema.chunks}
        for c in doc["chunks"]:
            if "raw" in c:
                data = bytes.fromhex(c["raw"])
            else:
                spec = known[c["id"]]
                state: dict[str, int | None] = {}
                rec = RecordWithState(self, spec, self.record_struct(spec.record, floats, state, spec.name), state)
                if spec.layout == "counted":
                    data = cs.PrefixedArray(_count(spec), rec).build(c["records"])
                else:
                    data = rec.build({k: v for k, v in c.items() if k != "id"})
            body += c["id"].encode("latin-1") + struct.pack(">I", len(data)) + data + b"\0" * (len(data) % 2)
        return self.schema.container.form_id.encode("latin-1") + struct.pack(">I", len(body)) + body


def this_size_minus_4(ctx: Any) -> int:
    if ctx.size < 4:
        raise cs.ConstructError("FORM ckSize below 4")
    return int(ctx.size) - 4


def _plain(value: Any) -> Any:
    if isinstance(value, cs.ListContainer) or isinstance(value, list):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items() if not k.startswith("_")}
    return value


class RecordWithState(cs.Subconstruct):  # type: ignore[misc]
    """A record: state starts afresh (R26), with fields that set state first."""

    def __init__(self, oracle: Oracle, spec: Chunk, sub: cs.Construct, state: dict[str, int | None]) -> None:
        super().__init__(sub)
        self.oracle = oracle
        self.spec = spec
        self.state = state

    def _reset(self) -> None:
        self.state.clear()
        for var in self.oracle.schema.state:
            self.state[var.name] = var.default

    def _parse(self, stream: Any, context: Any, path: str) -> Any:
        self._reset()
        return self.subcon._parsereport(stream, context, path)

    def _build(self, obj: Any, stream: Any, context: Any, path: str) -> Any:
        self._reset()
        return self.subcon._build(obj, stream, context, path)


class TagList(cs.Construct):  # type: ignore[misc]
    """``ULONG numtags`` then tags; each tag's layout depends on the state so far."""

    def __init__(
        self,
        oracle: Oracle,
        floats: dict[str, cs.Construct],
        state: dict[str, int | None],
        count: cs.Construct,
        chunk: str | None,
    ) -> None:
        super().__init__()
        self.oracle = oracle
        self.floats = floats
        self.state = state
        self.count = count  # the tag count, as wide as the schema's count_type says
        self.chunk = chunk

    def _record_state(self, context: Any) -> None:
        self.state.update(self.oracle.record_state(self.chunk, self.state, context))

    def _after(self, tag: Any, values: Any) -> None:
        for var in self.oracle.schema.state:
            if var.set_by_tag == tag.name:
                self.state[var.name] = int(values[var.set_by_field])

    def _parse(self, stream: Any, context: Any, path: str) -> Any:
        self._record_state(context)
        n = self.count._parsereport(stream, context, path)
        tags = []
        for _ in range(n):
            value = cs.Int32ub._parsereport(stream, context, path)
            tag = self.oracle.tag_by_value.get(value)
            if tag is None:
                raise OracleError(f"unknown tag 0x{value:08x}")
            st = self.oracle.record_struct(tag.fields, self.floats, self.state)
            parsed = st._parsereport(stream, context, path)
            self._after(tag, parsed)
            head = {"tag": tag.name, **({"extension": tag.extension} if tag.extension else {})}
            tags.append({**head, **self.oracle._plain_fields(tag.fields, parsed)})
        return tags

    def _build(self, obj: Any, stream: Any, context: Any, path: str) -> Any:
        self._record_state(context)
        self.count._build(len(obj), stream, context, path)
        for item in obj:
            tag = self.oracle.tag_by_name[item["tag"]]
            cs.Int32ub._build(tag.value, stream, context, path)
            st = self.oracle.record_struct(tag.fields, self.floats, self.state)
            values = {k: v for k, v in item.items() if k not in ("tag", "extension")}
            for f in tag.fields:
                if f.length_of is not None:
                    values[f.name] = len(values[f.length_of]) // f.length_factor
            st._build(values, stream, context, path)
            self._after(tag, values)
        return obj
