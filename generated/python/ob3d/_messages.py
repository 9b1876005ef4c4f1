# Generated from schema/ob3d.yaml, schema version 1.32, by ob3d generate v0.2.0; do not edit.
"""The message catalog (generator/ob3dgen/messages.yaml): each function gives
a decode error's category and message, as every codec writes them."""

from __future__ import annotations


def form_short(have: int) -> tuple[str, str]:
    """The input is shorter than the 12 bytes of a FORM header."""
    return "truncated", f"{have} bytes cannot hold a FORM header"


def form_not_iff(start: str) -> tuple[str, str]:
    """The input does not start with the container's form ID; `start` is its first ID, or ID and type."""
    return "bad-form", f"not an OB3D file: it starts with {start}"


def form_size_small(size: int) -> tuple[str, str]:
    return "bad-size", f"FORM ckSize {size} cannot hold a form type"


def form_other_type(found: str) -> tuple[str, str]:
    return "bad-form", f"not an OB3D file: FORM {found}"


def form_size_past(size: int, more: int) -> tuple[str, str]:
    return "truncated", f"FORM ckSize {size} claims {more} bytes more than the input holds"


def form_trailing(extra: int) -> tuple[str, str]:
    return "bad-size", f"{extra} bytes after the FORM"


def chunk_stray(extra: int) -> tuple[str, str]:
    return "bad-size", f"{extra} stray bytes cannot hold a chunk header"


def chunk_size_past(id: str, size: int) -> tuple[str, str]:
    return "bad-size", f"chunk {id} ckSize {size} runs past the FORM's end"


def chunk_pad_missing(id: str) -> tuple[str, str]:
    return "bad-size", f"chunk {id}: its pad byte is missing at the FORM's end"


def pref_second() -> tuple[str, str]:
    """At most one PREF chunk stands in a FORM; the second is refused wherever it stands."""
    return "bad-pref", "a second PREF chunk (R4)"


def records_leftover(extra: int) -> tuple[str, str]:
    return "leftover-bytes", f"{extra} bytes after the chunk's last record (R13)"


def tag_unknown(value: int, record: int) -> tuple[str, str]:
    return "unknown-tag", f"tag 0x{value:08x} in record {record} is not defined by the schema (R17)"


def short(need: int, left: int) -> tuple[str, str]:
    return "truncated", f"{need} bytes needed, {left} left in the chunk"


def count_too_large(what: str, n: int, need: int, left: int) -> tuple[str, str]:
    """A count whose elements cannot fit in what is left, refused before anything is allocated (R28)."""
    return "too-large", f"{what} {n} needs at least {need} bytes, {left} left"


def text_too_large(n: int, left: int) -> tuple[str, str]:
    return "too-large", f"text of {n} bytes, {left} left in the chunk"


def lines_no_newline() -> tuple[str, str]:
    return "count-mismatch", "the text does not end in a newline (R12)"


def lines_count(declared: int, lines: int) -> tuple[str, str]:
    return "count-mismatch", f"{declared} lines declared, the text has {lines} (R12)"


def state_unknown(category: str, tag: str, variable: str) -> tuple[str, str]:
    """A size read from record state that nothing in the record set (its category is the state variable's `missing`)."""
    return category, f"{tag}: {variable} is unknown here (R18)"


def model_multiple(factor: int) -> tuple[str, str]:
    """An array sized by `n * factor` whose length is not a multiple of the factor."""
    return "bad-model", f"length must be a multiple of {factor}"


def model_too_long(int_type: str) -> tuple[str, str]:
    return "bad-model", f"too long for its {int_type} length"


def model_parallel(n: int, first: str) -> tuple[str, str]:
    """A later array of those one length sizes, whose length disagrees with the first's."""
    return "bad-model", f"length must be {n} to match \"{first}\""


def model_size_rule(have: int, want: int) -> tuple[str, str]:
    return "bad-model", f"holds {have} elements where its size rule gives {want} (R18)"


def model_no_newline() -> tuple[str, str]:
    return "bad-model", "text must end in a newline (R12)"


def model_too_many_lines() -> tuple[str, str]:
    return "bad-model", "too many lines"
