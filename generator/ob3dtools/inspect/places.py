"""Where each chunk, record and tag of a decoded document stands in its file.

The codecs decode to values, not positions; the tools that point at bytes
(``ob3d show --offsets``, ``ob3d validate``) work the positions out from
the encoders' own size functions: a chunk's offset from the chunk headers,
a record's from the sizes of the records before it, a tag's from the size
of its record with only the tags before it (when the tag list is the
record's last field, as in every OB3D record; else a tag has no offset of
its own and its record's stands for it).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

import ob3d
from ob3dgen.schema.model import Chunk, Schema, TagsType

from ob3dtools.values import attribute

Key = tuple[int, ...]  # (chunk,), (chunk, record) or (chunk, record, tag); a single chunk's tags: (chunk, -1, tag)


@dataclass
class Places:
    at: dict[Key, int] = field(default_factory=dict)

    def of(self, *key: int) -> int | None:
        """The offset of the most precise thing known: a tag, else its record, else its chunk."""
        for n in range(len(key), 0, -1):
            if key[:n] in self.at:
                return self.at[key[:n]]
        return None


def _tags_attr(chunk: Chunk, obj: Any) -> str | None:
    """The attribute of ``obj`` holding its tag list, when that list is the last field."""
    named = [f for f in chunk.record if not f.derived]
    if not named or not isinstance(named[-1].type, TagsType):
        return None
    return attribute(obj, chunk.record, named[-1].name)


def places(schema: Schema, doc: ob3d.Document, data: bytes) -> Places:
    out = Places()
    settings = ob3d.settings_of(doc)
    chunks = {c.name: c for c in schema.chunks}
    pos = 12
    chunk: Any  # the schema decides its attributes, so they are looked up by name
    for ci, chunk in enumerate(doc.chunks):
        out.at[(ci,)] = pos
        size = int.from_bytes(data[pos + 4 : pos + 8], "big")
        c = chunks.get(getattr(chunk, "ID", ""))
        if c is not None and c.layout == "single":
            attr = _tags_attr(c, chunk)
            if attr is not None:
                for ti in range(len(getattr(chunk, attr))):
                    cut = dataclasses.replace(chunk, **{attr: getattr(chunk, attr)[:ti]})
                    out.at[(ci, -1, ti)] = pos + 8 + ob3d.chunk_size(cut, settings)
        elif c is not None:
            assert c.count_type is not None
            rpos = pos + 8 + c.count_type.size
            for ri, record in enumerate(chunk.records):
                out.at[(ci, ri)] = rpos
                attr = _tags_attr(c, record)
                if attr is not None:
                    for ti in range(len(getattr(record, attr))):
                        cut = dataclasses.replace(record, **{attr: getattr(record, attr)[:ti]})
                        out.at[(ci, ri, ti)] = rpos + ob3d.record_size(c.name, cut, settings)
                rpos += ob3d.record_size(c.name, record, settings)
        pos += 8 + size + (size & 1)
    return out
