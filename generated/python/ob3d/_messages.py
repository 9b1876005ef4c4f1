# Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
"""The message catalog (generator/ob3dgen/catalog/messages.yaml): each function gives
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


def model_int_range(value: int, bits: int, kind: str) -> tuple[str, str]:
    """An integer too wide for its field; `kind` is signed or unsigned."""
    return "bad-model", f"{value} does not fit in {bits} bits {kind}"


def model_float_variant(found: str, variant: str) -> tuple[str, str]:
    """A float value of one encoding where the PREF settings choose another (R6); both are encoding names (ieee-single,
    charstring, ...)."""
    return "bad-model", f"a {found} value where PREF says {variant}"


def model_float_range(encoding: str) -> tuple[str, str]:
    """A float value's bits, or a whole-number variant's value, too wide for its encoding."""
    return "bad-model", f"a {encoding} value out of range"


def model_charstring_long() -> tuple[str, str]:
    return "bad-model", "a CHARSTRING longer than 65535 bytes"


def pref_variant(setting: str, value: str, allowed: str) -> tuple[str, str]:
    """A PREF line that names no variant of its kind; `value` is quoted by the show rule, `allowed` lists the variants,
    comma-separated. A document's PREF chunk gets the same words as a bad-model line."""
    return "bad-pref", f"{setting}={value} is not one of {allowed} (R6)"


def json_syntax(what: str, at: int) -> tuple[str, str]:
    """The text is not JSON as OB3D-JSON reads it; `what` is one of the phrases below, `at` the byte offset
    docs/ob3d-json.md gives for it."""
    return "bad-model", f"not JSON: {what} at byte {at}"


def json_expected_object() -> tuple[str, str]:
    return "bad-model", "expected an object"


def json_missing_key(key: str) -> tuple[str, str]:
    """The first key missing from an object, in schema order."""
    return "bad-model", f"missing key \"{key}\""


def json_unexpected_keys() -> tuple[str, str]:
    return "bad-model", "unexpected keys in the object"


def json_expected_int(lo: int, hi: int) -> tuple[str, str]:
    return "bad-model", f"expected an integer {lo}..{hi}"


def json_expected_string() -> tuple[str, str]:
    return "bad-model", "expected a string"


def json_expected_list() -> tuple[str, str]:
    return "bad-model", "expected a list"


def json_expected_hex(digits: int, encoding: str) -> tuple[str, str]:
    return "bad-model", f"expected {digits} lower-case hex digits for {encoding}"


def json_expected_charstring() -> tuple[str, str]:
    return "bad-model", "expected a string for a CHARSTRING"


def json_tag_object() -> tuple[str, str]:
    return "bad-model", "a tag is an object with a \"tag\" name"


def json_tag_undefined(name: str) -> tuple[str, str]:
    return "bad-model", f"tag '{name}' is not defined by the schema"


def json_tag_extension(name: str, extension: str) -> tuple[str, str]:
    """A tag of an extension whose "extension" key is missing or names another."""
    return "bad-model", f"{name} comes from extension {extension}"


def json_chunk_object() -> tuple[str, str]:
    return "bad-model", "a chunk is an object with a string \"id\""


def json_chunk_id() -> tuple[str, str]:
    return "bad-model", "a chunk ID is four characters"


def json_raw_hex() -> tuple[str, str]:
    return "bad-model", "raw is an even number of lower-case hex digits"


def json_chunk_undefined(id: str) -> tuple[str, str]:
    return "bad-model", f"chunk '{id}' is not defined by the schema; unknown chunks carry \"raw\""


def json_format(format: str) -> tuple[str, str]:
    return "bad-model", f"format must be '{format}'"


def chunk_too_big() -> tuple[str, str]:
    return "bad-model", "a chunk larger than 4 GiB cannot be framed"


def form_too_big() -> tuple[str, str]:
    return "bad-model", "a FORM larger than 4 GiB cannot be framed"


def not_records() -> tuple[str, str]:
    """A record-by-record write of a chunk kind that holds no records."""
    return "bad-model", "not a chunk of records"


def writer_form_size() -> tuple[str, str]:
    return "bad-model", "a FORM size must be 4 .. 2^32-1"


def writer_unseekable_form() -> tuple[str, str]:
    return "bad-model", "a sink that cannot seek needs the FORM size beforehand"


def writer_unseekable_chunk() -> tuple[str, str]:
    return "bad-model", "a sink that cannot seek needs the chunk's size and count beforehand"


def writer_size_beyond() -> tuple[str, str]:
    return "bad-model", "a declared size beyond 2^32-1"


def writer_count_beyond(max: int) -> tuple[str, str]:
    return "bad-model", f"a declared count beyond {max}, what the count field holds"


def writer_failed() -> tuple[str, str]:
    """A call on a writer after one of its calls failed (what it wrote is not a whole FORM), or after it was closed."""
    return "bad-model", "the writer has failed or is closed"


def writer_no_chunk() -> tuple[str, str]:
    return "bad-model", "no chunk of records is open"


def writer_chunk_open() -> tuple[str, str]:
    return "bad-model", "the chunk of records is still open"


def writer_more_records(declared: int) -> tuple[str, str]:
    return "bad-model", f"more records than the {declared} declared"


def writer_records_max(max: int) -> tuple[str, str]:
    return "bad-model", f"a chunk holds at most {max} records"


def writer_bytes_written(written: int, declared: int) -> tuple[str, str]:
    return "bad-model", f"{written} bytes written, {declared} declared"


def writer_records_written(written: int, declared: int) -> tuple[str, str]:
    return "bad-model", f"{written} records written, {declared} declared"


def writer_form_written(written: int, declared: int) -> tuple[str, str]:
    return "bad-model", f"{written} FORM bytes written, {declared} declared"


def writer_pref_differs(opener: str) -> tuple[str, str]:
    """A PREF chunk written after chunks whose floats were written with other settings; `opener` names the target's
    writer constructor."""
    return (
        "bad-model",
        f"PREF's settings differ from those the chunks before it were written with (R4): give them to {opener}",
    )


def source_failed() -> tuple[str, str]:
    return "io-error", "the source ended or failed while reading"


def spool_unseekable() -> tuple[str, str]:
    return "io-error", "cannot spool a stream that cannot seek"


P_UNEXPECTED_END = "an unexpected end"
P_NESTING_TOO_DEEP = "nesting too deep"
P_UNEXPECTED_CHARACTER = "an unexpected character"
P_KEY_NOT_STRING = "an object key that is not a string"
P_MISSING_COLON = "a missing ':'"
P_MISSING_COMMA_OBJECT = "a missing ',' or '}'"
P_MISSING_COMMA_ARRAY = "a missing ',' or ']'"
P_DUPLICATE_KEY = "a duplicate key"
P_UNTERMINATED_STRING = "an unterminated string"
P_BAD_U_ESCAPE = "a bad \\u escape"
P_OUTSIDE_LATIN1 = "a character outside ISO-8859-1 (R9)"
P_BAD_ESCAPE = "a bad escape"
P_CONTROL_CHARACTER = "a control character in a string"
P_BAD_UTF8 = "bad UTF-8"
P_BAD_NUMBER = "a bad number"
P_LEADING_ZERO = "a number with a leading zero"
P_NON_INTEGER = "a non-integer number, which OB3D-JSON never holds"
P_INTEGER_RANGE = "an integer out of range"
P_TEXT_AFTER = "text after the value"
