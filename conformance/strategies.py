"""Hypothesis strategies for OB3D documents, built from the schema model.

Nothing here names a chunk or a tag: documents are drawn from whatever the
schema defines, as plain OB3D-JSON data (the form every codec reads), so a
tag added to the schema is generated with no edit here.  Context sizes
(R18, R26) are kept consistent by drawing each record's tags in order with
the record state the schema declares; fields that set state draw small
values so that documents stay small.  Shrinking goes towards fewer chunks,
records and tags, and towards the first edge value of each variant.
"""

from __future__ import annotations

from typing import Any

from hypothesis import strategies as st
from ob3dgen.schema.expr import evaluate
from ob3dgen.schema.model import Chunk, Field, FloatKind, IntType, Schema, Tag, TagsType

Plain = dict[str, Any]

# Edge values first: hypothesis shrinks towards the first element of sampled_from.
SINGLE_EDGES = [
    0x00000000,
    0x80000000,
    0x3F800000,
    0x7FC00001,
    0x7F800001,
    0x00000001,
    0x807FFFFF,
    0x7F800000,
    0xFF800000,
]
DOUBLE_EDGES = [
    0,
    0x8000000000000000,
    0x3FF0000000000000,
    0x7FF0000000000001,
    0xFFF8000000000000,
    1,
    0x7FF0000000000000,
]
EXTENDED_EDGES = [
    0,
    0x3FFF_0000_8000000000000000,
    0x3FFF_1234_8000000000000000,
    0x3FFF_0000_4000000000000000,
    1,
    0x7FFF_0000_0000000000000000,
    0x7FFF_0000_C000000000000001,
    0x8000_0000_0000000000000000,
]
SETTER_MAX = 4  # values of fields that set record state (cols, size)
ARRAY_MAX = 4

# ISO-8859-1 text (R9): printable ASCII mostly, with controls and high bytes.
_LATIN1 = st.characters(min_codepoint=0, max_codepoint=0xFF)
latin1_text = st.text(alphabet=_LATIN1, max_size=8)


def _line() -> st.SearchStrategy[str]:
    return st.text(alphabet=st.characters(min_codepoint=0, max_codepoint=0xFF, blacklist_characters="\n"), max_size=10)


lines_text = st.lists(_line(), max_size=3).map(lambda ls: "".join(line + "\n" for line in ls))


def float_token(encoding: str) -> st.SearchStrategy[Any]:
    """The OB3D-JSON token of a float of one encoding, edge values first."""
    if encoding == "ieee-single":
        bits = st.one_of(st.sampled_from(SINGLE_EDGES), st.integers(0, 2**32 - 1))
        return bits.map(lambda b: f"{b:08x}")
    if encoding == "ieee-double":
        bits = st.one_of(st.sampled_from(DOUBLE_EDGES), st.integers(0, 2**64 - 1))
        return bits.map(lambda b: f"{b:016x}")
    if encoding == "m68k-extended":
        bits = st.one_of(st.sampled_from(EXTENDED_EDGES), st.integers(0, 2**96 - 1))
        return bits.map(lambda b: f"{b:024x}")
    if encoding == "charstring":
        numbers = st.floats(allow_nan=False, allow_infinity=False).map(repr)
        return st.one_of(st.sampled_from(["1.5", "", "-1e3", "abc"]), numbers, latin1_text)
    limit = {"uint8": 0xFF, "uint16": 0xFFFF, "uint32": 0xFFFFFFFF}[encoding]
    return st.integers(0, limit)


class Documents:
    """Strategies over one schema."""

    def __init__(self, schema: Schema) -> None:
        self.schema = schema
        self.tags = list(schema.tags)
        self.chunks = list(schema.chunks)
        self.pref_chunk = schema.chunk(schema.pref.chunk)

    # -- settings (R4, R6) -------------------------------------------------
    def settings(self) -> st.SearchStrategy[dict[str, str]]:
        return st.fixed_dictionaries(
            {k.name: st.sampled_from([v.name for v in k.variants]) for k in self.schema.float_kinds}
        )

    def encodings(self, settings: dict[str, str]) -> dict[str, str]:
        return {k.name: k.variant(settings[k.name]).encoding for k in self.schema.float_kinds}

    # -- fields ------------------------------------------------------------
    def _count(self, f: Field, state: dict[str, int | None], raw: Plain, fields: tuple[Field, ...]) -> int | None:
        c = f.count
        assert c is not None
        if c.kind == "fixed":
            return c.value
        if c.kind == "length":
            # free for the first array a length sizes (it is written from the
            # list); parallel arrays after it must agree with that one
            first = self._first_sized(c.field, fields)
            if first is None or first.name not in raw:
                return None
            assert first.count is not None
            return len(raw[first.name]) // first.count.factor * c.factor
        assert c.expr is not None
        return evaluate(c.expr, state)

    @staticmethod
    def _first_sized(length: str, fields: tuple[Field, ...]) -> Field | None:
        """The array whose list sets the length field ``length``."""
        for g in fields:
            if g.name == length and g.length_of is not None:
                return next(x for x in fields if x.name == g.length_of)
        return None

    def _value(self, draw: st.DrawFn, f: Field, n: int | None, enc: dict[str, str], setter: bool) -> Any:
        if f.text:
            if self._is_lines(f):
                return draw(lines_text)
            if n is not None:  # a text of known size: a fixed count or a parallel array
                return draw(st.text(alphabet=_LATIN1, min_size=n, max_size=n))
            return draw(latin1_text)
        if isinstance(f.type, IntType):
            lo, hi = f.type.min_value, f.type.max_value
            elem = (
                st.integers(0, SETTER_MAX) if setter else st.one_of(st.sampled_from([0, lo, hi]), st.integers(lo, hi))
            )
        else:
            assert isinstance(f.type, FloatKind)
            elem = float_token(enc[f.type.name])
        if f.count is None:
            return draw(elem)
        if n is None:
            assert f.count.kind == "length"
            k = draw(st.integers(0, ARRAY_MAX))
            return [draw(elem) for _ in range(k * f.count.factor)]
        return [draw(elem) for _ in range(n)]

    def _is_lines(self, f: Field) -> bool:
        return any(g.lines_of == f.name for c in self.chunks for g in c.record) or any(
            g.lines_of == f.name for t in self.tags for g in t.fields
        )

    def fields(
        self,
        draw: st.DrawFn,
        fields: tuple[Field, ...],
        enc: dict[str, str],
        state: dict[str, int | None],
        tags_of: Chunk | None = None,
    ) -> Plain | None:
        """Model fields of one tag or record, updating state; None when a size cannot be known."""
        out: Plain = {}
        raw: Plain = {}
        for f in fields:
            if f.derived:
                continue
            if isinstance(f.type, TagsType):
                out[f.name] = self.tag_list(draw, enc, state)
                continue
            n = self._count(f, state, raw, fields) if f.count is not None else None
            if f.count is not None and f.count.kind == "context" and n is None:
                return None
            value = self._value(draw, f, n, enc, setter=bool(f.sets_state))
            out[f.name] = raw[f.name] = value
            self._set_state(fields, f, value, state)
        return out

    def _set_state(self, fields: tuple[Field, ...], f: Field, value: Any, state: dict[str, int | None]) -> None:
        for g in fields:
            if g.sets_state and g.length_of == f.name:  # a length field that sets state
                for var in g.sets_state:
                    state[var] = len(value) // g.length_factor
        for var in f.sets_state:
            state[var] = value

    def fresh_state(self) -> dict[str, int | None]:
        return {v.name: v.default for v in self.schema.state}

    # -- tags, records, chunks --------------------------------------------
    def tag_list(self, draw: st.DrawFn, enc: dict[str, str], state: dict[str, int | None]) -> list[Plain]:
        tags: list[Plain] = []
        for _ in range(draw(st.integers(0, 4))):
            tag: Tag = draw(st.sampled_from(self.tags))
            values = self.fields(draw, tag.fields, enc, state)
            if values is not None:  # a tag whose size cannot be known here is left out
                head = {"tag": tag.name, **({"extension": tag.extension} if tag.extension else {})}
                tags.append({**head, **values})
        return tags

    def record(self, draw: st.DrawFn, chunk: Chunk, enc: dict[str, str]) -> Plain:
        state = self.fresh_state()
        values = self.fields(draw, chunk.record, enc, state)
        assert values is not None
        return values

    def chunk(self, draw: st.DrawFn, chunk: Chunk, enc: dict[str, str]) -> Plain:
        if chunk.layout == "counted":
            n = draw(st.integers(0, 3))
            return {"id": chunk.name, "records": [self.record(draw, chunk, enc) for _ in range(n)]}
        return {"id": chunk.name, **self.record(draw, chunk, enc)}

    def raw_chunk(self) -> st.SearchStrategy[Plain]:
        known = {c.name for c in self.chunks}
        ident = st.text(alphabet=st.characters(min_codepoint=0x20, max_codepoint=0x7E), min_size=4, max_size=4)
        ids = ident.filter(lambda i: i not in known and i[0] != " ")
        return st.tuples(ids, st.binary(max_size=7)).map(lambda p: {"id": p[0], "raw": p[1].hex()})

    def pref_text(self, draw: st.DrawFn, settings: dict[str, str]) -> str:
        lines = []
        for kind in self.schema.float_kinds:
            if settings[kind.name] != kind.default.name or draw(st.booleans()):
                lines.append(f"{kind.pref}={settings[kind.name]}")
        lines += draw(st.lists(st.sampled_from(["MYPROG=1 2", "TIMEBASE=25", "a line without equals"]), max_size=2))
        draw(st.randoms()).shuffle(lines)
        return "".join(line + "\n" for line in lines)

    def documents(self) -> st.SearchStrategy[Plain]:
        @st.composite
        def build(draw: st.DrawFn) -> Plain:
            settings = draw(self.settings())
            enc = self.encodings(settings)
            others = [c for c in self.chunks if c.name != self.pref_chunk.name]
            chunks: list[Plain] = []
            for _ in range(draw(st.integers(0, 4))):
                if draw(st.integers(0, 9)) == 0:
                    chunks.append(draw(self.raw_chunk()))
                else:
                    chunks.append(self.chunk(draw, draw(st.sampled_from(others)), enc))
            if any(settings[k.name] != k.default.name for k in self.schema.float_kinds) or draw(st.booleans()):
                pref = {"id": self.pref_chunk.name, self.schema.pref.field: self.pref_text(draw, settings)}
                chunks.insert(draw(st.integers(0, len(chunks))), pref)
            return {"format": "OB3D-JSON/1", "chunks": chunks}

        return build()

