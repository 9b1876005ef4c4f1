"""`ob3d info FILE`: one screen about a file: its size and chunks, PREF
settings, the hierarchy as a tree, vertex and polygon counts, the bounding
box of the vertices, and whether it validates.

The 3-D facts are read where the schema's ``roles`` say (see obj.py and
docs/convert.md); the settings come from the PREF chunk as the codecs read
it (R12, R31).
"""

from __future__ import annotations

import math
from collections.abc import Iterator

import ob3d
from ob3dgen.schema.model import Schema

from ob3dtools.scene.sceneio import doc_to_scene

from .validate import ERROR, Validator


def _tree(names: list[tuple[str, int | None]]) -> Iterator[str]:
    """Nodes under their parents; a node whose parent chain loops or points
    nowhere is shown at the top, marked."""
    children: dict[int | None, list[int]] = {}
    for i, (_, parent) in enumerate(names):
        ok = parent is not None and 0 <= parent < len(names) and parent != i
        children.setdefault(parent if ok else None, []).append(i)
    shown: set[int] = set()
    # depth first with a stack of our own: a hierarchy as deep as the file likes
    todo = [(root, 0) for root in reversed(children.get(None, []))]
    while todo:
        i, depth = todo.pop()
        if i in shown:
            continue
        shown.add(i)
        yield f"    {'  ' * depth}{names[i][0]}"
        todo.extend((c, depth + 1) for c in reversed(children.get(i, [])))
    for i in range(len(names)):  # in a loop: no root reaches them
        if i not in shown:
            yield f"    {names[i][0]} (in a parent loop)"
            shown.add(i)


def info(schema: Schema, data: bytes, name: str) -> Iterator[str]:
    doc = ob3d.decode(data)
    yield f"{name}: FORM {schema.container.form_type}, {len(data)} bytes, {len(doc.chunks)} chunks"
    counts: dict[str, int] = {}
    for chunk in doc.chunks:
        cid = getattr(chunk, "ID", getattr(chunk, "id", "?"))
        n = len(chunk.records) if hasattr(chunk, "records") else 1
        counts[cid] = counts.get(cid, 0) + n
    kinds = {c.name: c for c in schema.chunks}
    parts = [f"{cid} {n} record{'' if n == 1 else 's'}" if cid in kinds and kinds[cid].layout == "counted" else cid
             for cid, n in counts.items()]  # fmt: skip
    yield "  chunks: " + (", ".join(parts) or "none")
    settings = ob3d.settings_of(doc)
    chosen = [f"{k.pref}={v}" for k, v in zip(schema.float_kinds, settings.encodings(), strict=True)]
    kinds_pref = {k.pref for k in schema.float_kinds}
    chosen += [f"{name}={value}" for name, value in settings.values.items() if name not in kinds_pref]
    pref = next((c for c in doc.chunks if getattr(c, "ID", None) == schema.pref.chunk), None)
    yield "  settings: " + ", ".join(chosen) + ("" if pref is not None else " (no PREF chunk: the defaults)")
    mesh = doc_to_scene(schema, doc)
    yield f"  vertices: {len(mesh.positions)}, polygons: {len(mesh.faces)}"
    finite = [p for p in mesh.world_positions() if all(math.isfinite(c) for c in p)]
    if finite:
        low = [min(p[i] for p in finite) for i in range(3)]
        high = [max(p[i] for p in finite) for i in range(3)]
        yield f"  bounding box: ({', '.join(f'{v:g}' for v in low)}) .. ({', '.join(f'{v:g}' for v in high)})"
    if mesh.nodes:
        yield f"  hierarchy: {len(mesh.nodes)} node{'' if len(mesh.nodes) == 1 else 's'}"
        yield from _tree([(n.name or "(material part)", n.parent) for n in mesh.nodes])
    findings = Validator(schema, doc, data).run()
    errors = sum(f.severity == ERROR for f in findings)
    status = "valid" if not findings else f"{errors} error(s), {len(findings) - errors} warning(s) (ob3d validate)"
    yield f"  validation: {status}"
