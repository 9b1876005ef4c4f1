# Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
"""The error categories of the schema (R25), one exception class each.

Every codec reports the same categories; ``str(err)`` is
``category at offset N: message (schema path)``.
"""

from ._runtime import DecodeError, EncodeError, Ob3dError, register_error


@register_error
class TruncatedError(DecodeError):
    """truncated: The input ends inside a header or a fixed-size field: fewer than 12 bytes, fewer
    bytes than the FORM ckSize claims, or a fixed-size field running past its
    chunk's end."""

    category = "truncated"


@register_error
class BadSizeError(DecodeError):
    """bad-size: A FORM ckSize below 4, bytes after the FORM, a chunk ckSize running past the
    FORM's end, an odd chunk's pad byte missing at the FORM's end, or 1 to 7 stray
    bytes that cannot hold a chunk header."""

    category = "bad-size"


@register_error
class BadFormError(DecodeError):
    """bad-form: The input does not start with FORM, or its form type is not OB3D."""

    category = "bad-form"


@register_error
class BadPrefError(DecodeError):
    """bad-pref: A second PREF chunk, or a float-kind value outside that kind's list (R4, R6)."""

    category = "bad-pref"


@register_error
class UnknownTagError(DecodeError):
    """unknown-tag: A tag value the schema does not define (R17)."""

    category = "unknown-tag"


@register_error
class CountMismatchError(DecodeError):
    """count-mismatch: preflines or maclines differ from the text's lines, or the text does not end in
    a newline (R12); or a context size that cannot be known (PRIM_NURBWeights with
    no PRIM_Points before it, SPLN_NURBWeights outside SPLN)."""

    category = "count-mismatch"


@register_error
class LeftoverBytesError(DecodeError):
    """leftover-bytes: Bytes remain after a chunk's last record (R13)."""

    category = "leftover-bytes"


@register_error
class TooLargeError(DecodeError):
    """too-large: A count or length read from the file needs more bytes than remain in its chunk;
    checked before anything is allocated."""

    category = "too-large"


@register_error
class BadModelError(EncodeError):
    """bad-model: A model the encoder cannot write faithfully: an array whose length disagrees
    with its context size, a value out of its type's range, a float value of a
    variant other than the PREF's, a second PREF."""

    category = "bad-model"


@register_error
class IoError(Ob3dError):
    """io-error: The operating system could not read the input or write the output (a missing
    file, a directory, a failing disk); the message ends with the system's own
    words. Says nothing about the file's format."""

    category = "io-error"
