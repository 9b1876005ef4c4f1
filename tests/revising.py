"""Helpers for tests that revise a schema: what a revision may take is read
from the schema in hand, never assumed, so that these tests still hold
after the revision that takes it."""

from __future__ import annotations

from ob3dgen.schema.model import Schema


def free_tag(schema: Schema, base: str) -> tuple[int, int]:
    """The first offset of a tag base that no tag of ``schema`` takes, and
    its value (base + offset, R15)."""
    value = next(b.value for b in schema.tag_bases if b.name == base)
    used = {t.value for t in schema.tags}
    offset = next(i for i in range(0x10000) if value + i not in used)
    return offset, value + offset
