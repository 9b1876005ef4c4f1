"""The lowered operations of each field: the steps decode, encode and
OB3D-JSON take for it, in the order every target applies them.

The order is part of the format's behaviour, not a target's choice: when a
field breaks two rules, the first check in this order names the error, and
every codec must name the same one (conformance compares the lines).  So it
is written here once.  A renderer turns each operation into its language;
it may render a check as nothing where its types make the failure
impossible (a C or Rust fixed-size array cannot have the wrong length), and
it says so where it does.

Decode, per field plan:

- tag list: ``ReadTags``;
- length: ``ReadInt`` (a local, not in the model);
- line count: ``MarkOffset`` (where the count stands, for the check after
  the text), ``ReadInt``;
- scalar: ``ReadInt`` then ``AsValues`` when an enum or flag set types it
  (after the read: the file may hold a value the type does not name), or
  ``ReadFloat``;
- array or text: ``LoadState`` for each record-state variable its size
  reads (an unset one without a default is an error); for an array whose
  size is not fixed, ``CheckCount`` (the input holds that many elements:
  checked before anything is allocated, and named as a count); then
  ``ReadInts``, ``ReadFloats`` or ``ReadText`` (whose read checks the input
  holds its bytes), and ``CheckLines`` after a text a line count counts;
- then ``SetState`` for each record-state variable the field sets.

Encode:

- tag list: ``WriteTags``;
- length: ``CountOf`` the first array it sizes, ``CheckMultiple`` when
  the factor is not 1, ``CheckMax`` (too long for the length's type),
  ``CheckParallel`` for each further array it sizes, ``WriteInt``;
- line count: ``CountLines`` of the text (which must end in a newline),
  ``CheckMax`` (too many lines), ``WriteInt``;
- scalar: ``WriteInt`` or ``WriteFloat``;
- array or text: when its size is not another field's length,
  ``LoadState`` for each variable of the size and ``CheckSize``; then
  ``WriteInts``, ``WriteFloats`` or ``WriteText``;
- then ``SetState``.

OB3D-JSON, in and out, is one conversion per model field (``json_op``):
integers are range-checked by their type, a fixed array's length is
checked as the list is read, before its elements.  The Python
accelerator's conversions between the C model and the Python one are the
same conversions, and render the same steps.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, TypeAlias, assert_never

from ob3dgen.ir.plan import (
    ArrayPlan,
    FieldPlan,
    Fixed,
    FromLength,
    FromState,
    LengthPlan,
    LineCountPlan,
    ModelPlan,
    ScalarPlan,
    Size,
    TagListPlan,
    TextPlan,
)
from ob3dgen.schema.model import Enum, Field, FloatKind, IntType, StateVar

# -- decode ---------------------------------------------------------------


@dataclass(frozen=True)
class ReadTags:
    count_size: int  # bytes of the tag count before the tags


@dataclass(frozen=True)
class MarkOffset:
    """Remember where this line count stands: CheckLines points at it."""


@dataclass(frozen=True)
class ReadInt:
    type: IntType


@dataclass(frozen=True)
class AsValues:
    values: Enum  # the enum or flag set the integer just read is typed by


@dataclass(frozen=True)
class ReadFloat:
    kind: FloatKind


@dataclass(frozen=True)
class LoadState:
    var: StateVar  # a record-state variable a size reads; unset without a default: var.missing


@dataclass(frozen=True)
class CheckCount:
    elem_min_size: int  # the fewest bytes one element takes: the input must hold count of them


@dataclass(frozen=True)
class ReadInts:
    type: IntType
    size: Size


@dataclass(frozen=True)
class ReadFloats:
    kind: FloatKind
    size: Size


@dataclass(frozen=True)
class ReadText:
    size: Size


@dataclass(frozen=True)
class CheckLines:
    counter: Field  # the line count field, read before the text


@dataclass(frozen=True)
class SetState:
    var: StateVar


DecodeOp: TypeAlias = (
    ReadTags | MarkOffset | ReadInt | AsValues | ReadFloat | LoadState | CheckCount | ReadInts | ReadFloats
    | ReadText | CheckLines | SetState
)  # fmt: skip

# -- encode ---------------------------------------------------------------


@dataclass(frozen=True)
class WriteTags:
    count_size: int


@dataclass(frozen=True)
class CountOf:
    array: Field  # the model array (or text) whose element count the length writes


@dataclass(frozen=True)
class CheckMultiple:
    factor: int
    array: Field


@dataclass(frozen=True)
class CheckMax:
    type: IntType
    rule: Literal["too-long", "too-many-lines"]
    array: Field  # what the message names: the model's array or text, not the derived field


@dataclass(frozen=True)
class CheckParallel:
    other: Field
    factor: int  # the other array holds the length times this
    array: Field


@dataclass(frozen=True)
class CountLines:
    text: Field


@dataclass(frozen=True)
class CheckSize:
    size: Fixed | FromState


@dataclass(frozen=True)
class WriteInt:
    type: IntType


@dataclass(frozen=True)
class WriteFloat:
    kind: FloatKind


@dataclass(frozen=True)
class WriteInts:
    type: IntType


@dataclass(frozen=True)
class WriteFloats:
    kind: FloatKind


@dataclass(frozen=True)
class WriteText:
    pass


EncodeOp: TypeAlias = (
    WriteTags | CountOf | CheckMultiple | CheckMax | CheckParallel | CountLines | LoadState | CheckSize
    | WriteInt | WriteFloat | WriteInts | WriteFloats | WriteText | SetState
)  # fmt: skip

# -- OB3D-JSON ------------------------------------------------------------


@dataclass(frozen=True)
class JsonTags:
    pass


@dataclass(frozen=True)
class JsonText:
    pass


@dataclass(frozen=True)
class JsonInt:
    type: IntType
    values: Enum | None


@dataclass(frozen=True)
class JsonFloat:
    kind: FloatKind


@dataclass(frozen=True)
class JsonInts:
    type: IntType
    fixed: int | None  # a fixed length, checked before the elements


@dataclass(frozen=True)
class JsonFloats:
    kind: FloatKind
    fixed: int | None


JsonOp: TypeAlias = JsonTags | JsonText | JsonInt | JsonFloat | JsonInts | JsonFloats


def _state(size: Size) -> list[LoadState]:
    return [LoadState(v) for v in size.state] if isinstance(size, FromState) else []


def _set_state(p: FieldPlan, by_name: dict[str, StateVar]) -> list[SetState]:
    return [SetState(by_name[n]) for n in p.field.sets_state]


def decode_ops(p: FieldPlan, state: tuple[StateVar, ...]) -> list[DecodeOp]:
    """The decode steps of one field, given the schema's record-state variables."""
    ops: list[DecodeOp]
    match p:
        case TagListPlan(count_size=size):
            ops = [ReadTags(size)]
        case LengthPlan(type=t):
            ops = [ReadInt(t)]
        case LineCountPlan(type=t):
            ops = [MarkOffset(), ReadInt(t)]
        case ScalarPlan(elem=elem, values=values):
            if isinstance(elem, IntType):
                ops = [ReadInt(elem), *([AsValues(values)] if values is not None else [])]
            else:
                ops = [ReadFloat(elem)]
        case TextPlan(size=size, line_count=counter):
            ops = [*_state(size), ReadText(size)]  # a text's read checks the input holds it
            ops += [CheckLines(counter)] if counter is not None else []
        case ArrayPlan(elem=elem, size=size):
            ops = [*_state(size)]
            ops += [] if isinstance(size, Fixed) else [CheckCount(p.field.elem_min_size)]
            ops.append(ReadInts(elem, size) if isinstance(elem, IntType) else ReadFloats(elem, size))
        case _:
            assert_never(p)
    return ops + _set_state(p, {v.name: v for v in state})


def encode_ops(p: FieldPlan, state: tuple[StateVar, ...]) -> list[EncodeOp]:
    """The encode steps of one field."""
    ops: list[EncodeOp]
    match p:
        case TagListPlan(count_size=size):
            ops = [WriteTags(size)]
        case LengthPlan(type=t):
            ops = [CountOf(p.first), *([CheckMultiple(p.factor, p.first)] if p.factor != 1 else [])]
            ops.append(CheckMax(t, "too-long", p.first))
            ops += [CheckParallel(g, k, p.first) for g, k in p.others]
            ops.append(WriteInt(t))
        case LineCountPlan(type=t, text=text):
            ops = [CountLines(text), CheckMax(t, "too-many-lines", text), WriteInt(t)]
        case ScalarPlan(elem=elem):
            ops = [WriteInt(elem) if isinstance(elem, IntType) else WriteFloat(elem)]
        case TextPlan(size=size) | ArrayPlan(size=size):
            ops = [] if isinstance(size, FromLength) else [*_state(size), CheckSize(size)]
            if isinstance(p, TextPlan):
                ops.append(WriteText())
            elif isinstance(p.elem, IntType):
                ops.append(WriteInts(p.elem))
            else:
                ops.append(WriteFloats(p.elem))
        case _:
            assert_never(p)
    return ops + _set_state(p, {v.name: v for v in state})


def json_op(p: ModelPlan) -> JsonOp:
    """The OB3D-JSON conversion of one model field, both ways."""
    match p:
        case TagListPlan():
            return JsonTags()
        case TextPlan():
            return JsonText()
        case ScalarPlan(elem=elem, values=values):
            return JsonInt(elem, values) if isinstance(elem, IntType) else JsonFloat(elem)
        case ArrayPlan(elem=elem, size=size):
            fixed = size.n if isinstance(size, Fixed) else None
            return JsonInts(elem, fixed) if isinstance(elem, IntType) else JsonFloats(elem, fixed)
        case _:
            assert_never(p)
