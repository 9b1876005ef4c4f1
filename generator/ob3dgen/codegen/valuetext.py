"""Values as a person reads them: a float variant's bits as the shortest decimal
that reads back to the same value (NaN, infinities and -0 spelled out, an
extended value's exact value beside its nearest double), and text quoted with
its unprintable bytes escaped.  ``ob3d show`` and the reference's byte
diagrams both write values this way.
"""

from __future__ import annotations

import decimal
import math
import struct
from fractions import Fraction

_EXT_BIAS = 16383


def single(bits: int) -> str:
    """The shortest decimal that reads back to the same binary32 value.

    >>> single(0x3DCCCCCD), single(0x3F800000), single(0x80000000), single(0x7F800000)
    ('0.1', '1.0', '-0.0', 'inf')
    """
    x = struct.unpack(">f", bits.to_bytes(4, "big"))[0]
    special = _special(x, bits, 23)
    if special:
        return special
    packed = struct.pack(">f", x)
    for digits in range(1, 10):
        text = f"{x:.{digits}g}"
        if struct.pack(">f", float(text)) == packed:
            return repr(float(text))
    return repr(x)


def double(bits: int) -> str:
    """Python's repr is already the shortest round-trip decimal of a double.

    >>> double(0x3FB999999999999A), double(0x7FF8000000000001)
    ('0.1', 'nan (payload 0x1)')
    """
    x = struct.unpack(">d", bits.to_bytes(8, "big"))[0]
    return _special(x, bits, 52) or repr(x)


def _special(x: float, bits: int, fraction_bits: int) -> str | None:
    if math.isnan(x):
        sign = "-" if bits >> (fraction_bits + (8 if fraction_bits == 23 else 11)) else ""
        payload = bits & ((1 << (fraction_bits - 1)) - 1)
        quiet = "" if bits >> (fraction_bits - 1) & 1 else " signalling"
        return f"{sign}nan{quiet}" + (f" (payload {payload:#x})" if payload else "")
    if math.isinf(x):
        return "-inf" if x < 0 else "inf"
    return None


def extended(bits: int) -> str:
    """A 96-bit 68881 extended value: the nearest double, and its exact
    value when the double is not it (R7).

    >>> extended(0x3FFF0000_80000000_00000000)
    '1.0'
    >>> extended(0x3FFF0000_80000000_00000001)
    '1.0 (exactly 1.0000000000000000001084202172485504434...)'
    """
    sign = -1 if bits >> 95 else 1
    exponent = (bits >> 80) & 0x7FFF
    mantissa = bits & ((1 << 64) - 1)
    spare = (bits >> 64) & 0xFFFF
    note = f" (spare bits {spare:#06x})" if spare else ""
    if exponent == 0x7FFF:
        if mantissa & ((1 << 63) - 1) == 0:
            return ("-inf" if sign < 0 else "inf") + note
        return "nan" + note
    if mantissa == 0:
        return ("-0.0" if sign < 0 else "0.0") + note
    exact = sign * Fraction(mantissa) * Fraction(2) ** (exponent - _EXT_BIAS - 63)
    try:
        near = float(exact)
    except OverflowError:
        near = math.inf * sign
    shown = repr(near)
    if Fraction(near) != exact if math.isfinite(near) else True:
        shown += f" (exactly {_decimal(exact)})"
    return shown + note


def _decimal(x: Fraction, digits: int = 40) -> str:
    """An exact binary fraction in decimal, cut after ``digits`` significant
    digits (with "..." when cut).

    >>> _decimal(Fraction(1, 8)), _decimal(Fraction(1, 3), 5)
    ('0.125', '0.33333...')
    """
    with decimal.localcontext() as ctx:
        ctx.prec = digits
        ctx.clear_flags()
        value = decimal.Decimal(x.numerator) / decimal.Decimal(x.denominator)
        cut = ctx.flags[decimal.Inexact]
    text = f"{value:f}" if -7 <= value.adjusted() < digits else f"{value:e}"
    return text + ("..." if cut else "")


def quoted(text: str) -> str:
    inner = "".join(c if " " <= c <= "~" and c not in '"\\' else ("\\" + c if c in '"\\' else f"\\x{ord(c):02x}")
                    for c in text)  # fmt: skip
    return f'"{inner}"'
