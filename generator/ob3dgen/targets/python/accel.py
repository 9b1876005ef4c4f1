"""The Python package's optional accelerator: ``ob3d/_accel.c``, a CPython
extension over the generated C codec.

``ob3d.decode`` is pure Python and stays the reference.  Building it a
model of 24M objects (the 1M-vertex mesh) one interpreted statement at a
time is what made it slow, so when the extension is built ``decode`` lets
the C codec read and check the file and then makes the very same objects
from the C model, each allocated straight into its class's slots.  A file
the C codec refuses is decoded again by the pure-Python codec, which raises
its own error: the two agree on every first error (the conformance
properties hold C and Python to it), so the error a user sees is always the
reference's, and the extension need not know the error classes at all.

``encode`` goes the other way: the model is read into a C model, and any
value the C model cannot hold as the pure-Python encoder would write it (a
bool for an integer, a tuple for a list, an integer out of range, a float
of the wrong variant) makes the extension decline, so the pure-Python
encoder writes that document or raises its error.

This module works out, per model field, the C expression that makes its
Python value and the call that reads it back; ``templates/_accel.c.j2``
lays out the functions.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from typing import assert_never

from ob3dgen.ir import ops
from ob3dgen.ir.layout import plan_of
from ob3dgen.ir.plan import ArrayPlan, Fixed, ScalarPlan, typed_value_sets
from ob3dgen.schema.model import Chunk, Enum, Field, FloatKind, IntType, Schema, Tag, uses_floats

from ..c.code import CCode
from ..c.naming import c_namer
from .naming import python_namer

# the float value classes of _runtime.py, by encoding, with the one slot each keeps
FLOAT_CLASSES = {
    "ieee-single": ("IeeeSingle", "bits"),
    "ieee-double": ("IeeeDouble", "bits"),
    "m68k-extended": ("IeeeExtended", "bits"),
    "charstring": ("CharString", "text"),
    "uint8": ("UInt8", "n"),
    "uint16": ("UInt16", "n"),
    "uint32": ("UInt32", "n"),
}


@dataclass(frozen=True)
class PyClass:
    """A class of the Python model the extension allocates: where it lives,
    its slots in the order the extension fills them, and its index in the
    extension's class table."""

    module: str  # "model" or "_runtime"
    name: str
    slots: tuple[str, ...]

    @property
    def const(self) -> str:
        return f"K_{self.name.upper()}"


class AccelCode:
    """C expressions over the C model (``ob3d.h``) that make Python values."""

    def __init__(self, schema: Schema) -> None:
        self.schema = schema
        self.plan = plan_of(schema)
        self.c = c_namer()
        self.py = python_namer()

    def fingerprint(self) -> str:
        """What the package and its extension must agree on, digested: the
        classes and slots the extension fills, and every tag, chunk and field
        the C codec reads.  ``bind()`` refuses an extension whose digest is not
        its package's, so that one built for another schema (or for the same
        schema with an extension, which keeps its version) is never used."""
        lines = [self.schema.info.version]
        lines += [f"{k.module}.{k.name}({','.join(k.slots)})" for k in self.classes()]
        for t in self.schema.tags:
            lines.append(f"{t.name}={t.value:08x}")
            lines += [f"  {f.name}:{f.type.name}[{f.count.source if f.count else ''}]" for f in t.fields]
        for ch in self.schema.chunks:
            lines.append(f"{ch.name}:{ch.layout}")
            lines += [f"  {f.name}:{f.type.name}[{f.count.source if f.count else ''}]" for f in ch.record]
        return hashlib.sha256("\n".join(lines).encode()).hexdigest()[:32]

    # -- the class table ----------------------------------------------------
    def slots(self, fields: tuple[Field, ...]) -> tuple[str, ...]:
        return tuple(self.py.field(f.name) for f in fields)

    def tag_class(self, t: Tag) -> PyClass:
        return PyClass("model", self.py.tag_type(t.name), self.slots(t.model_fields))

    def record_class(self, ch: Chunk) -> PyClass:
        return PyClass("model", self.py.record_type(ch.name), self.slots(ch.model_fields))

    def chunk_class(self, ch: Chunk) -> PyClass:
        if ch.layout == "counted":
            return PyClass("model", self.py.chunk_type(ch.name), ("records",))
        return PyClass("model", self.py.chunk_type(ch.name), self.slots(ch.model_fields))

    def classes(self) -> list[PyClass]:
        """Every class the extension makes, in table order."""
        made = [PyClass("_runtime", name, (slot,)) for name, slot in FLOAT_CLASSES.values()]
        made += [PyClass("model", "RawChunk", ("id", "data")), PyClass("model", "Document", ("chunks", "warnings"))]
        made += [self.tag_class(t) for t in self.schema.tags]
        for ch in self.schema.chunks:
            if ch.layout == "counted":
                made.append(self.record_class(ch))
            made.append(self.chunk_class(ch))
        return made

    def enums(self) -> list[str]:
        """The enum and flag classes (of schema.py) typed scalars are made by calling."""
        return [self.py.enum_type(e.name, e.kind) for e in typed_value_sets(self.schema)]

    @staticmethod
    def enum_const(name: str) -> str:
        return f"E_{name.upper()}"

    # -- values ---------------------------------------------------------------
    def _arrays(self) -> list[ArrayPlan]:
        fields = [f for t in self.schema.tags for f in t.model_fields]
        fields += [f for c in self.schema.chunks for f in c.model_fields]
        return [p for f in fields if isinstance(p := self.plan.model(f), ArrayPlan)]

    def int_arrays(self) -> list[tuple[IntType, bool]]:
        """The integer types some array of the model holds, each with whether one
        such array has a count (not a fixed size): the helpers emitted, and no
        other, since an unused one fails the -Werror build."""
        seen: dict[tuple[int, bool], tuple[IntType, bool]] = {}
        for p in self._arrays():
            if isinstance(p.elem, IntType):
                key = (p.elem.size, p.elem.signed)
                counted = seen.get(key, (p.elem, False))[1] or not isinstance(p.size, Fixed)
                seen[key] = (p.elem, counted)
        return [seen[k] for k in sorted(seen)]

    def uses_floats(self) -> bool:
        return uses_floats(self.schema)

    def float_arrays(self) -> tuple[bool, bool]:
        """Whether the model holds an array of floats, and one with a count."""
        floats = [p for p in self._arrays() if isinstance(p.elem, FloatKind)]
        return bool(floats), any(not isinstance(p.size, Fixed) for p in floats)

    @staticmethod
    def int_helper(t: IntType) -> str:
        return f"p_{'i' if t.signed else 'u'}{8 * t.size}s"

    @staticmethod
    def int_reader(t: IntType) -> str:
        return f"s_{'i' if t.signed else 'u'}{8 * t.size}s"

    ctype = staticmethod(CCode.ctype)  # the C model's integer types, as the C target names them

    @staticmethod
    def int_value(t: IntType, v: str) -> str:
        return f"PyLong_FromLong((long){v})" if t.signed else f"p_u32((uint32_t){v})"

    def value(self, f: Field, obj: str) -> str:
        """A new reference to the Python value of model field ``f`` of ``obj``
        (the field's one conversion, as OB3D-JSON's: ``ops.json_op``)."""
        name = self.c.field(f.name)
        match ops.json_op(self.plan.model(f)):
            case ops.JsonTags():
                return f"p_tags(&{obj}->{name})"
            case ops.JsonText():
                return f"p_text(&{obj}->{name})"
            case ops.JsonFloat():
                return f"p_float(&{obj}->{name})"
            case ops.JsonInt(type=t, values=values) if values is not None:
                enum = self.enum_const(self.py.enum_type(values.name, values.kind))
                return f"p_enum({enum}, {self.int_value(t, f'{obj}->{name}')})"
            case ops.JsonInt(type=t):
                return self.int_value(t, f"{obj}->{name}")
            case ops.JsonInts(type=t, fixed=fixed):
                n = f"{fixed}u" if fixed is not None else f"{obj}->{name}_count"
                return f"{self.int_helper(t)}({obj}->{name}, {n})"
            case ops.JsonFloats(fixed=fixed):
                n = f"{fixed}u" if fixed is not None else f"{obj}->{name}_count"
                return f"p_floats({obj}->{name}, {n})"
            case unknown:
                assert_never(unknown)

    # -- back: the Python model into the C model, for encode -------------------
    def store(self, f: Field, k: PyClass, i: int, obj: str) -> str:
        """The call reading slot ``i`` of Python object ``o`` (of class ``k``) into
        model field ``f`` of C struct ``obj``: 0 done, 1 refused (the pure-Python
        encoder then decides), -1 a Python error."""
        name = self.c.field(f.name)
        v = f"slot(o, {k.const}, {i})"
        match ops.json_op(self.plan.model(f)):
            case ops.JsonTags():
                return f"s_tags({v}, a, &{obj}->{name})"
            case ops.JsonText():
                return f"s_text({v}, a, &{obj}->{name})"
            case ops.JsonFloat():
                return f"s_float({v}, a, &{obj}->{name})"
            case ops.JsonInt(type=t, values=values):
                ctype = self.c_enum(values) if values is not None else self.ctype(t)
                bounds = f"INT64_C({t.min_value}), INT64_C({t.max_value})"
                return f"s_int({v}, {bounds}, &iv) ? 1 : ({obj}->{name} = ({ctype})iv, 0)"
            case ops.JsonInts(type=t, fixed=fixed) if fixed is not None:
                return f"{self.int_reader(t)}_fixed({v}, {obj}->{name}, {fixed}u)"
            case ops.JsonFloats(fixed=fixed) if fixed is not None:
                return f"s_floats_fixed({v}, a, {obj}->{name}, {fixed}u)"
            case ops.JsonInts(type=t):
                return f"{self.int_reader(t)}({v}, a, &{obj}->{name}, &{obj}->{name}_count)"
            case ops.JsonFloats():
                return f"s_floats({v}, a, &{obj}->{name}, &{obj}->{name}_count)"
            case unknown:
                assert_never(unknown)

    def has_int_scalar(self, fields: tuple[Field, ...]) -> bool:
        """Whether some field is one integer (its reader needs a local to read into)."""
        plans = [self.plan.model(f) for f in fields]
        return any(isinstance(p, ScalarPlan) and isinstance(p.elem, IntType) for p in plans)

    def c_enum(self, values: Enum) -> str:
        return self.c.enum_type(values.name, values.kind)
