# Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
# Copied from generator/ob3dgen/targets/python/runtime/_runtime.py.
"""Target-generic runtime of the generated Python OB3D codec.

Hand-written and format-agnostic: big-endian readers, the float variant
encodings, the error base class, PREF line parsing (R12, R31) and the
OB3D-JSON lexical helpers.  Everything that names a chunk or a tag is
generated from the schema into the modules beside this one.
"""

from __future__ import annotations

import math
import re
import struct
from collections.abc import Callable, Sequence, Sized
from enum import IntEnum
from fractions import Fraction
from typing import ClassVar, NoReturn, TypeAlias

from . import _messages as M

# ---------------------------------------------------------------- typed values


class OpenEnum(IntEnum):
    """The base of the generated enums: a file may hold a value its enum does
    not name (a later revision's, or a validation finding), and decoding
    keeps it as a member without a name, so the file still round-trips.

    >>> class Axis(OpenEnum):
    ...     X = 0
    >>> Axis(0) is Axis.X, Axis(7) == 7, Axis(7).name
    (True, True, None)
    """

    @classmethod
    def _missing_(cls, value: object) -> OpenEnum | None:
        if type(value) is not int:
            return None
        member = int.__new__(cls, value)
        member._name_ = None  # type: ignore[assignment]
        member._value_ = value
        return member

# ---------------------------------------------------------------- errors


class Ob3dError(Exception):
    """Base of the codec's errors; each subclass is one schema error category."""

    category: ClassVar[str] = ""

    def __init__(self, offset: int | None, message: str, path: str = "", where: str = "") -> None:
        self.offset = offset
        self.message = message
        self.path = path
        self.where = where
        super().__init__(str(self))

    def __str__(self) -> str:
        at = f"offset {self.offset}" if self.offset is not None else (self.where or "/")
        tail = f" ({self.path})" if self.path else ""
        return f"{self.category} at {at}: {self.message}{tail}"


class DecodeError(Ob3dError):
    """Input the decoder cannot read as OB3D; ``offset`` is where."""


class EncodeError(Ob3dError):
    """A model the encoder cannot write faithfully; ``where`` is its path."""


_CATEGORIES: dict[str, type[Ob3dError]] = {}


def register_error(cls: type[Ob3dError]) -> type[Ob3dError]:
    _CATEGORIES[cls.category] = cls
    return cls


def error_class(category: str) -> type[Ob3dError]:
    return _CATEGORIES[category]


def fail(category: str, offset: int | None, message: str, path: str = "") -> NoReturn:
    raise _CATEGORIES[category](offset, message, path)


def fail_with(message: tuple[str, str], offset: int | None, path: str = "") -> NoReturn:
    """Fail with a message of the catalog (``_messages``): its category and text."""
    raise _CATEGORIES[message[0]](offset, message[1], path)


def fail_model(where: str, message: str, path: str = "") -> NoReturn:
    raise _CATEGORIES["bad-model"](None, message, path, where)


class ModelProblem(Exception):
    """Raised inside encoders; the caller adds the model path and re-raises
    it as bad-model, so the hot path never builds path strings."""

    def __init__(self, message: str, field: str = "") -> None:
        super().__init__(message)
        self.message = message
        self.path = f"/{field}" if field else ""

    def within(self, segment: str) -> ModelProblem:
        """Prefix the path with an enclosing step (``/records/3``)."""
        self.path = segment + self.path
        return self


# ---------------------------------------------------------------- floats


class IeeeSingle:
    """IEEE 754 binary32, kept as its 32 bits (NaN payloads and -0.0 survive)."""

    __slots__ = ("bits",)
    encoding: ClassVar[str] = "ieee-single"

    def __init__(self, bits: int) -> None:
        self.bits = bits

    @classmethod
    def from_float(cls, x: float) -> IeeeSingle:
        return cls(struct.unpack(">I", struct.pack(">f", x))[0])

    @property
    def value(self) -> float:
        return float(struct.unpack(">f", self.bits.to_bytes(4, "big"))[0])

    def __eq__(self, other: object) -> bool:
        return type(other) is IeeeSingle and other.bits == self.bits

    def __hash__(self) -> int:
        return hash((1, self.bits))

    def __repr__(self) -> str:
        return f"IeeeSingle(0x{self.bits:08x})"


class IeeeDouble:
    """IEEE 754 binary64, kept as its 64 bits."""

    __slots__ = ("bits",)
    encoding: ClassVar[str] = "ieee-double"

    def __init__(self, bits: int) -> None:
        self.bits = bits

    @classmethod
    def from_float(cls, x: float) -> IeeeDouble:
        return cls(struct.unpack(">Q", struct.pack(">d", x))[0])

    @property
    def value(self) -> float:
        return float(struct.unpack(">d", self.bits.to_bytes(8, "big"))[0])

    def __eq__(self, other: object) -> bool:
        return type(other) is IeeeDouble and other.bits == self.bits

    def __hash__(self) -> int:
        return hash((2, self.bits))

    def __repr__(self) -> str:
        return f"IeeeDouble(0x{self.bits:016x})"


_EXT_BIAS = 16383
_MANT_MASK = (1 << 64) - 1


def extended_to_float(bits: int) -> float:
    """Nearest double of a 68881 96-bit extended value (R7).

    Value = mantissa * 2**(exponent - 16383 - 63) for every finite exponent,
    exponent 0 included (68881 denormals scale by 2**-16383, not x87's).

    >>> extended_to_float(0x3FFF0000_80000000_00000000)
    1.0
    >>> extended_to_float(0xC0000000_C0000000_00000000)
    -3.0
    """
    sign = -1.0 if bits >> 95 else 1.0
    exponent = (bits >> 80) & 0x7FFF
    mantissa = bits & _MANT_MASK
    if exponent == 0x7FFF:
        if mantissa & ((1 << 63) - 1) == 0:
            return sign * math.inf
        return math.nan
    if mantissa == 0:
        return sign * 0.0
    scale = exponent - _EXT_BIAS - 63
    exact = Fraction(mantissa) * (Fraction(2) ** scale)
    try:
        return sign * float(exact)
    except OverflowError:
        return sign * math.inf


def float_to_extended(x: float) -> int:
    """The exact 96-bit extended encoding of a double (spare bits zero).

    >>> hex(float_to_extended(1.0))
    '0x3fff00008000000000000000'
    """
    bits: int = struct.unpack(">Q", struct.pack(">d", x))[0]
    sign = bits >> 63
    exp = (bits >> 52) & 0x7FF
    frac = bits & ((1 << 52) - 1)
    if exp == 0x7FF:
        mantissa = (1 << 63) | (frac << 11)
        return (sign << 95) | (0x7FFF << 80) | mantissa
    if exp == 0:
        if frac == 0:
            return sign << 95
        shift = 53 - frac.bit_length()
        frac <<= shift
        exp = 1 - shift
    else:
        frac |= 1 << 52
    e = exp - 1023 + _EXT_BIAS
    return (sign << 95) | (e << 80) | (frac << 11)


class IeeeExtended:
    """Motorola 68881 96-bit extended, kept as all 96 bits (R7): the 16
    spare bits and unnormal encodings round-trip."""

    __slots__ = ("bits",)
    encoding: ClassVar[str] = "m68k-extended"

    def __init__(self, bits: int) -> None:
        self.bits = bits

    @classmethod
    def from_float(cls, x: float) -> IeeeExtended:
        return cls(float_to_extended(x))

    @property
    def value(self) -> float:
        return extended_to_float(self.bits)

    @property
    def spare(self) -> int:
        return (self.bits >> 64) & 0xFFFF

    def __eq__(self, other: object) -> bool:
        return type(other) is IeeeExtended and other.bits == self.bits

    def __hash__(self) -> int:
        return hash((3, self.bits))

    def __repr__(self) -> str:
        return f"IeeeExtended(0x{self.bits:024x})"


_DECIMAL = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?\Z")


class CharString:
    """A number written as text (R8), kept exactly."""

    __slots__ = ("text",)
    encoding: ClassVar[str] = "charstring"

    def __init__(self, text: str) -> None:
        self.text = text

    @property
    def value(self) -> float | None:
        """The number, or None when the text is not a decimal number."""
        return float(self.text) if _DECIMAL.match(self.text) else None

    def __eq__(self, other: object) -> bool:
        return type(other) is CharString and other.text == self.text

    def __hash__(self) -> int:
        return hash((4, self.text))

    def __repr__(self) -> str:
        return f"CharString({self.text!r})"


class _UInt:
    __slots__ = ("n",)
    encoding: ClassVar[str] = ""

    def __init__(self, n: int) -> None:
        self.n = n

    @property
    def value(self) -> float:
        """The integer itself; ``divided`` applies TIMEBASE or ATTBASE."""
        return float(self.n)

    def divided(self, divisor: float) -> float:
        return self.n / divisor

    def __eq__(self, other: object) -> bool:
        return isinstance(other, _UInt) and type(other) is type(self) and other.n == self.n

    def __hash__(self) -> int:
        return hash((self.encoding, self.n))

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.n})"


class UInt8(_UInt):
    """An 8-bit integer variant (ATTFLOAT UBYTE), meaning n / divisor."""

    __slots__ = ()
    encoding: ClassVar[str] = "uint8"


class UInt16(_UInt):
    """A 16-bit integer variant (UWORDINT), meaning n / divisor."""

    __slots__ = ()
    encoding: ClassVar[str] = "uint16"


class UInt32(_UInt):
    """A 32-bit integer variant (ULONGINT), meaning n / divisor."""

    __slots__ = ()
    encoding: ClassVar[str] = "uint32"


FloatValue: TypeAlias = IeeeSingle | IeeeDouble | IeeeExtended | CharString | UInt8 | UInt16 | UInt32

# ---------------------------------------------------------------- reading

_U16 = struct.Struct(">H")
_I16 = struct.Struct(">h")
_U32 = struct.Struct(">I")
_I32 = struct.Struct(">i")
_INT_FORMATS = {(1, False): "B", (1, True): "b", (2, False): "H", (2, True): "h", (4, False): "I", (4, True): "i"}
# compiled array formats by (size, signed, count); counts are small and few in practice
_INT_STRUCTS: dict[tuple[int, bool, int], Callable[[bytes, int], tuple[int, ...]]] = {}


class Reader:
    """A bounded cursor over the input: ``end`` is the current chunk's end,
    and every read checks it first."""

    __slots__ = ("buf", "end", "pos")

    def __init__(self, buf: bytes, pos: int, end: int) -> None:
        self.buf = buf
        self.pos = pos
        self.end = end

    def need(self, n: int, path: str) -> None:
        if self.end - self.pos < n:
            fail_with(M.short(n, self.end - self.pos), self.pos, path)

    def read_int(self, size: int, signed: bool, path: str) -> int:
        pos = self.pos
        if self.end - pos < size:
            fail_with(M.short(size, self.end - pos), pos, path)
        self.pos = pos + size
        return int.from_bytes(self.buf[pos : pos + size], "big", signed=signed)

    def u32(self, path: str) -> int:
        pos = self.pos
        if self.end - pos < 4:
            fail_with(M.short(4, self.end - pos), pos, path)
        self.pos = pos + 4
        return int(_U32.unpack_from(self.buf, pos)[0])

    def check_count(self, n: int, elem_min: int, path: str, what: str) -> None:
        """R28: n elements of at least elem_min bytes must fit in what remains."""
        left = self.end - self.pos
        if n * elem_min > left:
            fail_with(M.count_too_large(what, n, n * elem_min, left), self.pos, path)

    def ints(self, size: int, signed: bool, n: int, path: str) -> list[int]:
        nbytes = size * n
        pos = self.pos
        if self.end - pos < nbytes:
            fail_with(M.short(nbytes, self.end - pos), pos, path)
        self.pos = pos + nbytes
        key = (size, signed, n)
        unpack = _INT_STRUCTS.get(key)
        if unpack is None:
            unpack = _INT_STRUCTS[key] = struct.Struct(f">{n}{_INT_FORMATS[size, signed]}").unpack_from
        return list(unpack(self.buf, pos))

    def text(self, n: int, path: str) -> str:
        pos = self.pos
        if self.end - pos < n:
            fail_with(M.text_too_large(n, self.end - pos), pos, path)
        self.pos = pos + n
        return self.buf[pos : pos + n].decode("latin-1")


# ---------------------------------------------------------------- float codecs


class FloatCodec:
    """Reads and writes one float variant; chosen per kind by PREF (R6)."""

    __slots__ = ("_bits", "_fmt", "_structs", "cls", "size", "variant")

    def __init__(self, variant: str, cls: type[FloatValue], size: int | None, fmt: str) -> None:
        self.variant = variant
        self.cls = cls
        self.size = size
        self._fmt = fmt
        # IEEE classes keep `bits`, the integer variants `n`.
        self._bits = cls in (IeeeSingle, IeeeDouble, IeeeExtended)
        # compiled formats by element count: building one per read is the hot path's main cost
        self._structs: dict[int, Callable[[bytes, int], tuple[int, ...]]] = {}

    def read(self, r: Reader, path: str) -> FloatValue:
        return self.read_n(r, 1, path)[0]

    def read_n(self, r: Reader, n: int, path: str) -> list[FloatValue]:
        cls = self.cls
        if self._fmt:
            size = self.size or 0
            pos = r.pos
            if r.end - pos < size * n:
                fail_with(M.short(size * n, r.end - pos), pos, path)
            r.pos = pos + size * n
            unpack = self._structs.get(n)
            if unpack is None:
                unpack = self._structs[n] = struct.Struct(f">{n}{self._fmt}").unpack_from
            return list(map(cls, unpack(r.buf, pos)))
        if cls is IeeeExtended:
            # the whole array is checked first, as in every codec (truncated-ieeeextended-array)
            pos = r.pos
            if r.end - pos < 12 * n:
                fail_with(M.short(12 * n, r.end - pos), pos, path)
            r.pos = pos + 12 * n
            buf = r.buf
            return [IeeeExtended(int.from_bytes(buf[p : p + 12], "big")) for p in range(pos, pos + 12 * n, 12)]
        out_c: list[FloatValue] = []
        for _ in range(n):
            length = r.read_int(2, False, path)
            out_c.append(CharString(r.text(length, path)))
        return out_c

    def from_json(self, token: object, field: str) -> FloatValue:
        return float_from_json(token, self.cls.encoding, field)

    def from_json_list(self, token: object, field: str, fixed: int = 0) -> list[FloatValue]:
        return [float_from_json(t, self.cls.encoding, field) for t in json_list(token, field, fixed)]

    def write_n(self, out: bytearray, values: Sequence[FloatValue], field: str) -> None:
        cls = self.cls
        for v in values:
            if type(v) is not cls:
                found = getattr(type(v), "encoding", type(v).__name__)
                raise ModelProblem(M.model_float_variant(found, self.cls.encoding)[1], field)
        if self._fmt:
            raw = [v.bits for v in values] if self._bits else [v.n for v in values]  # type: ignore[union-attr]
            try:
                out += struct.pack(f">{len(raw)}{self._fmt}", *raw)
            except struct.error:
                raise ModelProblem(M.model_float_range(self.cls.encoding)[1], field) from None
            return
        if cls is IeeeExtended:
            for v in values:
                bits = v.bits  # type: ignore[union-attr]
                if not isinstance(bits, int) or not 0 <= bits < 1 << 96:
                    raise ModelProblem(M.model_float_range(cls.encoding)[1], field)
                out += bits.to_bytes(12, "big")
            return
        for v in values:
            data = latin1(v.text, field)  # type: ignore[union-attr]
            if len(data) > 0xFFFF:
                raise ModelProblem(M.model_charstring_long()[1], field)
            out += _U16.pack(len(data))
            out += data


_FLOAT_FORMS: dict[str, tuple[type[FloatValue], int | None, str]] = {
    "ieee-single": (IeeeSingle, 4, "I"),
    "ieee-double": (IeeeDouble, 8, "Q"),
    "m68k-extended": (IeeeExtended, 12, ""),
    "charstring": (CharString, None, ""),
    "uint8": (UInt8, 1, "B"),
    "uint16": (UInt16, 2, "H"),
    "uint32": (UInt32, 4, "I"),
}


def float_codec(variant: str, encoding: str) -> FloatCodec:
    cls, size, fmt = _FLOAT_FORMS[encoding]
    return FloatCodec(variant, cls, size, fmt)


def float_class(encoding: str) -> type[FloatValue]:
    return _FLOAT_FORMS[encoding][0]


# ---------------------------------------------------------------- writing


def latin1(text: str, field: str = "") -> bytes:
    try:
        return text.encode("latin-1")
    except (UnicodeEncodeError, AttributeError):
        raise ModelProblem("text must be a string of ISO-8859-1 characters (R9)", field) from None


def put_int(out: bytearray, value: int, size: int, signed: bool, field: str) -> None:
    # an enum or flags member is an int; a bool is not, though Python says so
    if type(value) is not int and (not isinstance(value, int) or type(value) is bool):
        raise ModelProblem(f"an integer is needed, not {type(value).__name__}", field)
    try:
        out += value.to_bytes(size, "big", signed=signed)
    except OverflowError:
        kind = "signed" if signed else "unsigned"
        raise ModelProblem(M.model_int_range(value, size * 8, kind)[1], field) from None


def put_ints(out: bytearray, values: Sequence[int], size: int, signed: bool, field: str) -> None:
    try:
        out += struct.pack(f">{len(values)}{_INT_FORMATS[size, signed]}", *values)
    except (struct.error, TypeError):
        for v in values:
            put_int(out, v, size, signed, field)
        raise ModelProblem("not a list of integers", field) from None


def length(value: Sized, field: str, text: bool = False) -> int:
    """What a count or length field writes: an array's elements (a list) or a
    text's characters (a str). Anything else is the model's problem, reported
    at the field as the writers would, not a TypeError from len()."""
    if text:
        if type(value) is not str:
            raise ModelProblem("text must be a string of ISO-8859-1 characters (R9)", field)
    elif type(value) is str or not isinstance(value, (list, tuple)):
        raise ModelProblem(f"a list is needed, not {type(value).__name__}", field)
    return len(value)


def need_len(values: Sequence[object], n: int, field: str) -> None:
    """R18: an array must hold exactly the elements its context sizes."""
    if type(values) is str or not isinstance(values, (list, tuple)):
        raise ModelProblem(f"a list is needed, not {type(values).__name__}", field)
    if len(values) != n:
        raise ModelProblem(M.model_size_rule(len(values), n)[1], field)


def need_text_len(text: str, n: int, field: str) -> None:
    """A text of a fixed or context size must hold exactly that many
    characters, as an array its elements (R18)."""
    if type(text) is not str:
        raise ModelProblem("text must be a string", field)
    if len(text) != n:
        raise ModelProblem(M.model_size_rule(len(text), n)[1], field)


def line_count(text: str, field: str) -> int:
    """Lines of a PREF or MACR text (R12): every line ends in a newline."""
    if type(text) is not str:
        raise ModelProblem("text must be a string", field)
    if text and not text.endswith("\n"):
        raise ModelProblem(M.model_no_newline()[1], field)
    return text.count("\n")


def check_lines(text: str, declared: int, offset: int, path: str) -> None:
    """R12 on decode: the text ends in a newline and has ``declared`` lines."""
    if text and not text.endswith("\n"):
        fail_with(M.lines_no_newline(), offset, path)
    lines = text.count("\n")
    if lines != declared:
        fail_with(M.lines_count(declared, lines), offset, path)


# ---------------------------------------------------------------- PREF lines

_BLANKS = " \t"  # R31
_ASCII_UPPER = str.maketrans("abcdefghijklmnopqrstuvwxyz", "ABCDEFGHIJKLMNOPQRSTUVWXYZ")  # R31: ASCII letters only


def pref_settings(text: str) -> dict[str, tuple[str, int]]:
    """NAME -> (value, index of its line) of PREF lines (R12): split at the
    first '=', names and values upper-cased with blanks trimmed (R31), the
    last repeat winning, lines without '=' setting nothing.

    >>> pref_settings("coorfloat = ieeedouble\\nX\\nTIMEBASE=25\\nTIMEBASE=50\\n")
    {'COORFLOAT': ('IEEEDOUBLE', 0), 'TIMEBASE': ('50', 37)}
    """
    out: dict[str, tuple[str, int]] = {}
    start = 0
    for line in text.split("\n"):
        name, eq, value = line.partition("=")
        if eq:
            out[name.strip(_BLANKS).translate(_ASCII_UPPER)] = (value.strip(_BLANKS).translate(_ASCII_UPPER), start)
        start += len(line) + 1
    return out


def positive_decimal(text: str) -> bool:
    """Whether a PREF value can divide (R38): an R8 decimal, finite and above zero.

    >>> [positive_decimal(t) for t in ("25", "2.5", "1E3", "0", "-1", "ABC", "1E999")]
    [True, True, True, False, False, False, False]
    """
    value = CharString(text).value
    return value is not None and math.isfinite(value) and value > 0


def shown_value(value: str) -> str:
    """A PREF value as messages quote it (R31): bytes outside 0x20..0x7E as
    \\xNN, cut after 32 bytes.

    >>> shown_value("IEEES\\xe9NGLE")
    'IEEES\\\\xe9NGLE'
    """
    shown = "".join(c if " " <= c <= "~" else f"\\x{ord(c):02x}" for c in value[:32])
    return shown + ("..." if len(value) > 32 else "")


# ---------------------------------------------------------------- OB3D-JSON lexis

_JSON_ESCAPES = {0x22: '\\"', 0x5C: "\\\\", 0x0A: "\\n"}
_JSON_TABLE = {c: _JSON_ESCAPES.get(c, f"\\u{c:04x}") for c in (*range(0x20), 0x22, 0x5C, *range(0x7F, 0x100))}


def json_string(text: str) -> str:
    """A canonical OB3D-JSON string: ASCII only; '"', '\\\\' and newline
    escaped by their short forms, other control bytes and 0x7F..0xFF as
    lower-case \\u00xx.

    >>> json_string('a"b\\n\\xe9')
    '"a\\\\"b\\\\n\\\\u00e9"'
    """
    return '"' + text.translate(_JSON_TABLE) + '"'


def json_float(v: FloatValue) -> str:
    """A float value's canonical OB3D-JSON token (see docs/ob3d-json.md)."""
    t = type(v)
    if t is IeeeSingle:
        return f'"{v.bits:08x}"'  # type: ignore[union-attr]
    if t is IeeeDouble:
        return f'"{v.bits:016x}"'  # type: ignore[union-attr]
    if t is IeeeExtended:
        return f'"{v.bits:024x}"'  # type: ignore[union-attr]
    if t is CharString:
        return json_string(v.text)  # type: ignore[union-attr]
    return str(v.n)  # type: ignore[union-attr]


_HEX_DIGITS = {"ieee-single": 8, "ieee-double": 16, "m68k-extended": 24}
_HEX = re.compile(r"[0-9a-f]+\Z")
_UINT_MAX = {"uint8": 0xFF, "uint16": 0xFFFF, "uint32": 0xFFFFFFFF}


def float_from_json(token: object, encoding: str, field: str = "") -> FloatValue:
    """Parse the OB3D-JSON token of a float of a known variant."""
    if encoding in _HEX_DIGITS:
        digits = _HEX_DIGITS[encoding]
        if not isinstance(token, str) or len(token) != digits or not _HEX.match(token):
            raise ModelProblem(M.json_expected_hex(digits, encoding)[1], field)
        return _FLOAT_FORMS[encoding][0](int(token, 16))  # type: ignore[arg-type]
    if encoding == "charstring":
        if not isinstance(token, str):
            raise ModelProblem(M.json_expected_charstring()[1], field)
        return CharString(token)
    if type(token) is not int or not 0 <= token <= _UINT_MAX[encoding]:
        raise ModelProblem(M.json_expected_int(0, _UINT_MAX[encoding])[1], field)
    return _FLOAT_FORMS[encoding][0](token)  # type: ignore[arg-type]


def json_int(token: object, lo: int, hi: int, field: str = "") -> int:
    if type(token) is not int or not lo <= token <= hi:
        raise ModelProblem(M.json_expected_int(lo, hi)[1], field)
    return token


def json_ints(token: object, lo: int, hi: int, field: str = "", fixed: int = 0) -> list[int]:
    return [json_int(v, lo, hi, field) for v in json_list(token, field, fixed)]


def json_text(token: object, field: str = "") -> str:
    if not isinstance(token, str):
        raise ModelProblem(M.json_expected_string()[1], field)
    latin1(token, field)
    return token


def json_list(token: object, field: str = "", fixed: int = 0) -> list[object]:
    """A JSON list; with ``fixed``, one of exactly that many elements (R18)."""
    if not isinstance(token, list):
        raise ModelProblem(M.json_expected_list()[1], field)
    if fixed and len(token) != fixed:
        raise ModelProblem(M.model_size_rule(len(token), fixed)[1], field)
    return token


def json_object(token: object, keys: Sequence[str]) -> dict[str, object]:
    """An object holding exactly ``keys`` (order is not checked on input):
    the first key missing in schema order is named, then any other is refused."""
    if not isinstance(token, dict):
        raise ModelProblem(M.json_expected_object()[1])
    for k in keys:
        if k not in token:
            raise ModelProblem(M.json_missing_key(k)[1])
    if len(token) != len(keys):
        raise ModelProblem(M.json_unexpected_keys()[1])
    return token


# ---------------------------------------------------------------- OB3D-JSON reading
#
# One reader behaviour for every codec (docs/ob3d-json.md, "Reading"): RFC 8259
# strictly, integers only, strings of ISO-8859-1 characters, at most
# JSON_MAX_DEPTH open arrays and objects, duplicate keys refused.  The first
# problem met left to right is reported, at a byte offset, with the same words
# in every codec.  ``json_parse`` is that reader; ``json_loads`` takes the
# standard library's fast path when it is sure to agree, and this one otherwise.

JSON_MAX_DEPTH = 64
_INT_MAX = (1 << 63) - 1


class JsonSyntaxError(Exception):
    """Text the OB3D-JSON reader refuses: ``what`` at byte ``pos``."""

    def __init__(self, what: str, pos: int) -> None:
        super().__init__(M.json_syntax(what, pos)[1])
        self.what = what
        self.pos = pos


_JSON_WS = b" \t\n\r"
_SIMPLE_ESCAPES = {0x22: 0x22, 0x5C: 0x5C, 0x2F: 0x2F, 0x62: 8, 0x66: 12, 0x6E: 10, 0x72: 13, 0x74: 9}
_HEXDIGITS = frozenset(b"0123456789abcdefABCDEF")


class _JsonReader:
    __slots__ = ("pos", "s")

    def __init__(self, s: bytes) -> None:
        self.s = s
        self.pos = 0

    def fail(self, what: str, pos: int | None = None) -> NoReturn:
        raise JsonSyntaxError(what, self.pos if pos is None else pos)

    def ws(self) -> None:
        s, pos, n = self.s, self.pos, len(self.s)
        while pos < n and s[pos] in _JSON_WS:
            pos += 1
        self.pos = pos

    def peek(self) -> int:
        """The next byte, or -1 at the end (an unexpected end when something is due)."""
        return self.s[self.pos] if self.pos < len(self.s) else -1

    def value(self, depth: int) -> object:
        self.ws()
        c = self.peek()
        if c == -1:
            self.fail(M.P_UNEXPECTED_END)
        if c in (0x7B, 0x5B):  # { [
            if depth >= JSON_MAX_DEPTH:
                self.fail(M.P_NESTING_TOO_DEEP)
            return self.container(c == 0x7B, depth + 1)
        if c == 0x22:
            return self.string()
        if c == 0x2D or 0x30 <= c <= 0x39:
            return self.number()
        for word, v in ((b"true", True), (b"false", False), (b"null", None)):
            if self.s.startswith(word, self.pos):
                self.pos += len(word)
                return v
        self.fail(M.P_UNEXPECTED_CHARACTER)

    def container(self, is_object: bool, depth: int) -> object:
        close = 0x7D if is_object else 0x5D
        self.pos += 1
        items: list[object] = []
        keys: list[tuple[str, int]] = []
        self.ws()
        if self.peek() == close:
            self.pos += 1
        else:
            while True:
                if is_object:
                    self.ws()
                    c = self.peek()
                    if c == -1:
                        self.fail(M.P_UNEXPECTED_END)
                    if c != 0x22:
                        self.fail(M.P_KEY_NOT_STRING)
                    at = self.pos
                    keys.append((self.string(), at))
                    self.ws()
                    c = self.peek()
                    if c == -1:
                        self.fail(M.P_UNEXPECTED_END)
                    if c != 0x3A:
                        self.fail(M.P_MISSING_COLON)
                    self.pos += 1
                items.append(self.value(depth))
                self.ws()
                c = self.peek()
                if c == 0x2C:
                    self.pos += 1
                    continue
                if c == close:
                    self.pos += 1
                    break
                if c == -1:
                    self.fail(M.P_UNEXPECTED_END)
                self.fail(M.P_MISSING_COMMA_OBJECT if is_object else M.P_MISSING_COMMA_ARRAY)
        if not is_object:
            return items
        seen: set[str] = set()
        for key, at in keys:
            if key in seen:
                self.fail(M.P_DUPLICATE_KEY, at)
            seen.add(key)
        return {k: v for (k, _), v in zip(keys, items, strict=True)}

    def string(self) -> str:
        s, n = self.s, len(self.s)
        self.pos += 1
        out: list[str] = []
        while True:
            pos = self.pos
            if pos >= n:
                self.fail(M.P_UNTERMINATED_STRING)
            c = s[pos]
            if c == 0x22:
                self.pos = pos + 1
                return "".join(out)
            if c == 0x5C:
                if pos + 1 >= n:
                    self.fail(M.P_UNTERMINATED_STRING, n)
                e = s[pos + 1]
                if e == 0x75:  # u
                    digits = s[pos + 2 : pos + 6]
                    if any(d not in _HEXDIGITS for d in digits):
                        self.fail(M.P_BAD_U_ESCAPE, pos)
                    if len(digits) < 4:
                        self.fail(M.P_UNTERMINATED_STRING, n)
                    cp = int(digits, 16)
                    if cp > 0xFF:
                        self.fail(M.P_OUTSIDE_LATIN1, pos)
                    self.pos = pos + 6
                elif e in _SIMPLE_ESCAPES:
                    cp = _SIMPLE_ESCAPES[e]
                    self.pos = pos + 2
                else:
                    self.fail(M.P_BAD_ESCAPE, pos)
            elif c < 0x20:
                self.fail(M.P_CONTROL_CHARACTER)
            elif c < 0x80:
                cp = c
                self.pos = pos + 1
            elif c in (0xC2, 0xC3):
                nxt = s[pos + 1] if pos + 1 < n else 0
                if nxt & 0xC0 != 0x80:
                    self.fail(M.P_BAD_UTF8)
                cp = ((c & 0x1F) << 6) | (nxt & 0x3F)
                self.pos = pos + 2
            elif 0xC4 <= c <= 0xF4:
                self.fail(M.P_OUTSIDE_LATIN1)
            else:
                self.fail(M.P_BAD_UTF8)
            out.append(chr(cp))

    def number(self) -> int:
        s, n, start = self.s, len(self.s), self.pos
        pos = start + (s[start] == 0x2D)
        first = pos
        while pos < n and 0x30 <= s[pos] <= 0x39:
            pos += 1
        if pos == first:
            self.fail(M.P_BAD_NUMBER, start)
        if s[first] == 0x30 and pos - first > 1:
            self.fail(M.P_LEADING_ZERO, start)
        if pos < n and s[pos] in b".eE":
            self.fail(M.P_NON_INTEGER, start)
        magnitude = int(s[first:pos])
        if magnitude > _INT_MAX:
            self.fail(M.P_INTEGER_RANGE, start)
        self.pos = pos
        return -magnitude if first > start else magnitude


def json_parse(data: bytes) -> object:
    """Parse OB3D-JSON text exactly as every codec does; JsonSyntaxError if not.

    >>> json_parse(b' {"a": [1, -0, "\\\\u00e9"]} ')
    {'a': [1, 0, 'é']}
    >>> try:
    ...     json_parse(b'{"a":1,"a":2}')
    ... except JsonSyntaxError as exc:
    ...     print(exc)
    not JSON: a duplicate key at byte 7
    """
    r = _JsonReader(data)
    v = r.value(0)
    r.ws()
    if r.pos != len(data):
        r.fail(M.P_TEXT_AFTER)
    return v


def _pairs_unique(pairs: list[tuple[str, object]]) -> dict[str, object]:
    d = dict(pairs)
    if len(d) != len(pairs):
        raise ValueError(M.P_DUPLICATE_KEY)
    return d


def _strict_int(text: str) -> int:
    v = int(text)
    if abs(v) > _INT_MAX:
        raise ValueError(M.P_INTEGER_RANGE)
    return v


def _refuse(text: str) -> object:
    raise ValueError(f"{text} is not an OB3D-JSON value")


_FAST_DECODER = __import__("json").JSONDecoder(
    object_pairs_hook=_pairs_unique, parse_int=_strict_int, parse_float=_refuse, parse_constant=_refuse
)
# text the fast path could read differently: beyond ISO-8859-1, or a \u escape above \u00ff
_NOT_LATIN1 = re.compile(r"[^\x00-\xff]|\\u(?!00[0-9a-fA-F]{2})")


_JSON_STRING = re.compile(rb'"(?:[^"\\]|\\.)*"')
_NOT_BRACKET = bytes(b for b in range(256) if b not in b"[]{}")
_DEPTH_STEP = bytes.maketrans(b"[{]}", b"\x01\x01\xff\xff")


def json_too_deep(data: bytes) -> bool:
    """Whether text that the standard library's reader accepted opens more
    than JSON_MAX_DEPTH arrays and objects at once; at C speed but for the
    final running sum, and only counted when there are enough brackets at all.

    >>> json_too_deep(b'[' * 65 + b']' * 65), json_too_deep(b'["[[[", [[]]]' * 40)
    (True, False)
    """
    if data.count(b"[") + data.count(b"{") <= JSON_MAX_DEPTH:
        return False
    brackets = _JSON_STRING.sub(b"", data).translate(None, _NOT_BRACKET).translate(_DEPTH_STEP)
    depth = 0
    for step in brackets:
        depth += 1 if step == 1 else -1
        if depth > JSON_MAX_DEPTH:
            return True
    return False


def json_as_bytes(text: str | bytes) -> bytes:
    """The bytes the reader sees: a str is read as its UTF-8 encoding."""
    return text if isinstance(text, bytes) else text.encode("utf-8", "surrogatepass")


def json_loads(data: bytes) -> object:
    """``json_parse``'s result, by the standard library's C scanner when the
    text is plain enough that both must agree (the common case), else by
    ``json_parse`` itself.  Depth is not checked on the fast path: a caller
    that finds a problem in the value asks ``json_parse`` for an earlier one."""
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        return json_parse(data)
    if _NOT_LATIN1.search(text) is None:
        try:
            return _FAST_DECODER.decode(text)
        except (ValueError, RecursionError):
            pass
    return json_parse(data)
