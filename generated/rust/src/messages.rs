// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
//! The message catalog (generator/ob3dgen/catalog/messages.yaml): each function fails
//! with a decode error's category and message, as every codec writes them.

// A schema may leave some unused (no state without a default, no text).
#![allow(dead_code)]

use crate::errors::Category;
use crate::runtime::{fail, Error, Problem};

/// form-short: The input is shorter than the 12 bytes of a FORM header.
#[cold]
pub(crate) fn form_short<T>(pos: usize, path: &str, have: u64) -> Result<T, Error> {
    fail(Category::Truncated, pos, path, form_short_text(have))
}

/// The words of form-short, for a caller that reports them otherwise.
pub(crate) fn form_short_text(have: u64) -> String {
    format!("{have} bytes cannot hold a FORM header")
}

/// form-not-iff: The input does not start with the container's form ID; `start` is its first ID, or ID and type.
#[cold]
pub(crate) fn form_not_iff<T>(pos: usize, path: &str, start: &str) -> Result<T, Error> {
    fail(Category::BadForm, pos, path, form_not_iff_text(start))
}

/// The words of form-not-iff, for a caller that reports them otherwise.
pub(crate) fn form_not_iff_text(start: &str) -> String {
    format!("not an OB3D file: it starts with {start}")
}

/// form-size-small
#[cold]
pub(crate) fn form_size_small<T>(pos: usize, path: &str, size: u64) -> Result<T, Error> {
    fail(Category::BadSize, pos, path, form_size_small_text(size))
}

/// The words of form-size-small, for a caller that reports them otherwise.
pub(crate) fn form_size_small_text(size: u64) -> String {
    format!("FORM ckSize {size} cannot hold a form type")
}

/// form-other-type
#[cold]
pub(crate) fn form_other_type<T>(pos: usize, path: &str, found: &str) -> Result<T, Error> {
    fail(Category::BadForm, pos, path, form_other_type_text(found))
}

/// The words of form-other-type, for a caller that reports them otherwise.
pub(crate) fn form_other_type_text(found: &str) -> String {
    format!("not an OB3D file: FORM {found}")
}

/// form-size-past
#[cold]
pub(crate) fn form_size_past<T>(pos: usize, path: &str, size: u64, more: u64) -> Result<T, Error> {
    fail(Category::Truncated, pos, path, form_size_past_text(size, more))
}

/// The words of form-size-past, for a caller that reports them otherwise.
pub(crate) fn form_size_past_text(size: u64, more: u64) -> String {
    format!("FORM ckSize {size} claims {more} bytes more than the input holds")
}

/// form-trailing
#[cold]
pub(crate) fn form_trailing<T>(pos: usize, path: &str, extra: u64) -> Result<T, Error> {
    fail(Category::BadSize, pos, path, form_trailing_text(extra))
}

/// The words of form-trailing, for a caller that reports them otherwise.
pub(crate) fn form_trailing_text(extra: u64) -> String {
    format!("{extra} bytes after the FORM")
}

/// chunk-stray
#[cold]
pub(crate) fn chunk_stray<T>(pos: usize, path: &str, extra: u64) -> Result<T, Error> {
    fail(Category::BadSize, pos, path, chunk_stray_text(extra))
}

/// The words of chunk-stray, for a caller that reports them otherwise.
pub(crate) fn chunk_stray_text(extra: u64) -> String {
    format!("{extra} stray bytes cannot hold a chunk header")
}

/// chunk-size-past
#[cold]
pub(crate) fn chunk_size_past<T>(pos: usize, path: &str, id: &str, size: u64) -> Result<T, Error> {
    fail(Category::BadSize, pos, path, chunk_size_past_text(id, size))
}

/// The words of chunk-size-past, for a caller that reports them otherwise.
pub(crate) fn chunk_size_past_text(id: &str, size: u64) -> String {
    format!("chunk {id} ckSize {size} runs past the FORM's end")
}

/// chunk-pad-missing
#[cold]
pub(crate) fn chunk_pad_missing<T>(pos: usize, path: &str, id: &str) -> Result<T, Error> {
    fail(Category::BadSize, pos, path, chunk_pad_missing_text(id))
}

/// The words of chunk-pad-missing, for a caller that reports them otherwise.
pub(crate) fn chunk_pad_missing_text(id: &str) -> String {
    format!("chunk {id}: its pad byte is missing at the FORM's end")
}

/// pref-second: At most one PREF chunk stands in a FORM; the second is refused wherever it stands.
#[cold]
pub(crate) fn pref_second<T>(pos: usize, path: &str) -> Result<T, Error> {
    fail(Category::BadPref, pos, path, pref_second_text())
}

/// The words of pref-second, for a caller that reports them otherwise.
pub(crate) fn pref_second_text() -> String {
    "a second PREF chunk (R4)".into()
}

/// records-leftover
#[cold]
pub(crate) fn records_leftover<T>(pos: usize, path: &str, extra: u64) -> Result<T, Error> {
    fail(Category::LeftoverBytes, pos, path, records_leftover_text(extra))
}

/// The words of records-leftover, for a caller that reports them otherwise.
pub(crate) fn records_leftover_text(extra: u64) -> String {
    format!("{extra} bytes after the chunk's last record (R13)")
}

/// tag-unknown
#[cold]
pub(crate) fn tag_unknown<T>(pos: usize, path: &str, value: u32, record: u64) -> Result<T, Error> {
    fail(Category::UnknownTag, pos, path, tag_unknown_text(value, record))
}

/// The words of tag-unknown, for a caller that reports them otherwise.
pub(crate) fn tag_unknown_text(value: u32, record: u64) -> String {
    format!("tag 0x{value:08x} in record {record} is not defined by the schema (R17)")
}

/// short
#[cold]
pub(crate) fn short<T>(pos: usize, path: &str, need: u64, left: u64) -> Result<T, Error> {
    fail(Category::Truncated, pos, path, short_text(need, left))
}

/// The words of short, for a caller that reports them otherwise.
pub(crate) fn short_text(need: u64, left: u64) -> String {
    format!("{need} bytes needed, {left} left in the chunk")
}

/// count-too-large: A count whose elements cannot fit in what is left, refused before anything is allocated (R28).
#[cold]
pub(crate) fn count_too_large<T>(pos: usize, path: &str, what: &str, n: u64, need: u64, left: u64) -> Result<T, Error> {
    fail(Category::TooLarge, pos, path, count_too_large_text(what, n, need, left))
}

/// The words of count-too-large, for a caller that reports them otherwise.
pub(crate) fn count_too_large_text(what: &str, n: u64, need: u64, left: u64) -> String {
    format!("{what} {n} needs at least {need} bytes, {left} left")
}

/// text-too-large
#[cold]
pub(crate) fn text_too_large<T>(pos: usize, path: &str, n: u64, left: u64) -> Result<T, Error> {
    fail(Category::TooLarge, pos, path, text_too_large_text(n, left))
}

/// The words of text-too-large, for a caller that reports them otherwise.
pub(crate) fn text_too_large_text(n: u64, left: u64) -> String {
    format!("text of {n} bytes, {left} left in the chunk")
}

/// lines-no-newline
#[cold]
pub(crate) fn lines_no_newline<T>(pos: usize, path: &str) -> Result<T, Error> {
    fail(Category::CountMismatch, pos, path, lines_no_newline_text())
}

/// The words of lines-no-newline, for a caller that reports them otherwise.
pub(crate) fn lines_no_newline_text() -> String {
    "the text does not end in a newline (R12)".into()
}

/// lines-count
#[cold]
pub(crate) fn lines_count<T>(pos: usize, path: &str, declared: u64, lines: u64) -> Result<T, Error> {
    fail(Category::CountMismatch, pos, path, lines_count_text(declared, lines))
}

/// The words of lines-count, for a caller that reports them otherwise.
pub(crate) fn lines_count_text(declared: u64, lines: u64) -> String {
    format!("{declared} lines declared, the text has {lines} (R12)")
}

/// state-unknown: A size read from record state that nothing in the record set (its category is the state variable's `missing`).
#[cold]
pub(crate) fn state_unknown<T>(
    category: Category,
    pos: usize,
    path: &str,
    tag: &str,
    variable: &str,
) -> Result<T, Error> {
    fail(category, pos, path, state_unknown_text(tag, variable))
}

/// The words of state-unknown, for a caller that reports them otherwise.
pub(crate) fn state_unknown_text(tag: &str, variable: &str) -> String {
    format!("{tag}: {variable} is unknown here (R18)")
}

/// model-multiple: An array sized by `n * factor` whose length is not a multiple of the factor.
#[cold]
pub(crate) fn model_multiple(field: &str, factor: u64) -> Problem {
    Problem::new(field, model_multiple_text(factor))
}

/// The words of model-multiple, for a caller that reports them otherwise.
pub(crate) fn model_multiple_text(factor: u64) -> String {
    format!("length must be a multiple of {factor}")
}

/// model-too-long
#[cold]
pub(crate) fn model_too_long(field: &str, int_type: &str) -> Problem {
    Problem::new(field, model_too_long_text(int_type))
}

/// The words of model-too-long, for a caller that reports them otherwise.
pub(crate) fn model_too_long_text(int_type: &str) -> String {
    format!("too long for its {int_type} length")
}

/// model-parallel: A later array of those one length sizes, whose length disagrees with the first's.
#[cold]
pub(crate) fn model_parallel(field: &str, n: u64, first: &str) -> Problem {
    Problem::new(field, model_parallel_text(n, first))
}

/// The words of model-parallel, for a caller that reports them otherwise.
pub(crate) fn model_parallel_text(n: u64, first: &str) -> String {
    format!("length must be {n} to match \"{first}\"")
}

/// model-size-rule
#[cold]
pub(crate) fn model_size_rule(field: &str, have: u64, want: u64) -> Problem {
    Problem::new(field, model_size_rule_text(have, want))
}

/// The words of model-size-rule, for a caller that reports them otherwise.
pub(crate) fn model_size_rule_text(have: u64, want: u64) -> String {
    format!("holds {have} elements where its size rule gives {want} (R18)")
}

/// model-no-newline
#[cold]
pub(crate) fn model_no_newline(field: &str) -> Problem {
    Problem::new(field, model_no_newline_text())
}

/// The words of model-no-newline, for a caller that reports them otherwise.
pub(crate) fn model_no_newline_text() -> String {
    "text must end in a newline (R12)".into()
}

/// model-too-many-lines
#[cold]
pub(crate) fn model_too_many_lines(field: &str) -> Problem {
    Problem::new(field, model_too_many_lines_text())
}

/// The words of model-too-many-lines, for a caller that reports them otherwise.
pub(crate) fn model_too_many_lines_text() -> String {
    "too many lines".into()
}

/// model-int-range: An integer too wide for its field; `kind` is signed or unsigned.
#[cold]
pub(crate) fn model_int_range(field: &str, value: i64, bits: u64, kind: &str) -> Problem {
    Problem::new(field, model_int_range_text(value, bits, kind))
}

/// The words of model-int-range, for a caller that reports them otherwise.
pub(crate) fn model_int_range_text(value: i64, bits: u64, kind: &str) -> String {
    format!("{value} does not fit in {bits} bits {kind}")
}

/// model-float-variant: A float value of one encoding where the PREF settings choose another (R6); both are encoding names (ieee-single, charstring, ...).
#[cold]
pub(crate) fn model_float_variant(field: &str, found: &str, variant: &str) -> Problem {
    Problem::new(field, model_float_variant_text(found, variant))
}

/// The words of model-float-variant, for a caller that reports them otherwise.
pub(crate) fn model_float_variant_text(found: &str, variant: &str) -> String {
    format!("a {found} value where PREF says {variant}")
}

/// model-float-range: A float value's bits, or a whole-number variant's value, too wide for its encoding.
#[cold]
pub(crate) fn model_float_range(field: &str, encoding: &str) -> Problem {
    Problem::new(field, model_float_range_text(encoding))
}

/// The words of model-float-range, for a caller that reports them otherwise.
pub(crate) fn model_float_range_text(encoding: &str) -> String {
    format!("a {encoding} value out of range")
}

/// model-charstring-long
#[cold]
pub(crate) fn model_charstring_long(field: &str) -> Problem {
    Problem::new(field, model_charstring_long_text())
}

/// The words of model-charstring-long, for a caller that reports them otherwise.
pub(crate) fn model_charstring_long_text() -> String {
    "a CHARSTRING longer than 65535 bytes".into()
}

/// pref-variant: A PREF line that names no variant of its kind; `value` is quoted by the show rule, `allowed` lists the variants, comma-separated. A document's PREF chunk gets the same words as a bad-model line.
#[cold]
pub(crate) fn pref_variant<T>(pos: usize, path: &str, setting: &str, value: &str, allowed: &str) -> Result<T, Error> {
    fail(Category::BadPref, pos, path, pref_variant_text(setting, value, allowed))
}

/// The words of pref-variant, for a caller that reports them otherwise.
pub(crate) fn pref_variant_text(setting: &str, value: &str, allowed: &str) -> String {
    format!("{setting}={value} is not one of {allowed} (R6)")
}

/// json-syntax: The text is not JSON as OB3D-JSON reads it; `what` is one of the phrases below, `at` the byte offset docs/ob3d-json.md gives for it.
#[cold]
pub(crate) fn json_syntax(field: &str, what: &str, at: u64) -> Problem {
    Problem::new(field, json_syntax_text(what, at))
}

/// The words of json-syntax, for a caller that reports them otherwise.
pub(crate) fn json_syntax_text(what: &str, at: u64) -> String {
    format!("not JSON: {what} at byte {at}")
}

/// json-expected-object
#[cold]
pub(crate) fn json_expected_object(field: &str) -> Problem {
    Problem::new(field, json_expected_object_text())
}

/// The words of json-expected-object, for a caller that reports them otherwise.
pub(crate) fn json_expected_object_text() -> String {
    "expected an object".into()
}

/// json-missing-key: The first key missing from an object, in schema order.
#[cold]
pub(crate) fn json_missing_key(field: &str, key: &str) -> Problem {
    Problem::new(field, json_missing_key_text(key))
}

/// The words of json-missing-key, for a caller that reports them otherwise.
pub(crate) fn json_missing_key_text(key: &str) -> String {
    format!("missing key \"{key}\"")
}

/// json-unexpected-keys
#[cold]
pub(crate) fn json_unexpected_keys(field: &str) -> Problem {
    Problem::new(field, json_unexpected_keys_text())
}

/// The words of json-unexpected-keys, for a caller that reports them otherwise.
pub(crate) fn json_unexpected_keys_text() -> String {
    "unexpected keys in the object".into()
}

/// json-expected-int
#[cold]
pub(crate) fn json_expected_int(field: &str, lo: i64, hi: i64) -> Problem {
    Problem::new(field, json_expected_int_text(lo, hi))
}

/// The words of json-expected-int, for a caller that reports them otherwise.
pub(crate) fn json_expected_int_text(lo: i64, hi: i64) -> String {
    format!("expected an integer {lo}..{hi}")
}

/// json-expected-string
#[cold]
pub(crate) fn json_expected_string(field: &str) -> Problem {
    Problem::new(field, json_expected_string_text())
}

/// The words of json-expected-string, for a caller that reports them otherwise.
pub(crate) fn json_expected_string_text() -> String {
    "expected a string".into()
}

/// json-expected-list
#[cold]
pub(crate) fn json_expected_list(field: &str) -> Problem {
    Problem::new(field, json_expected_list_text())
}

/// The words of json-expected-list, for a caller that reports them otherwise.
pub(crate) fn json_expected_list_text() -> String {
    "expected a list".into()
}

/// json-expected-hex
#[cold]
pub(crate) fn json_expected_hex(field: &str, digits: u64, encoding: &str) -> Problem {
    Problem::new(field, json_expected_hex_text(digits, encoding))
}

/// The words of json-expected-hex, for a caller that reports them otherwise.
pub(crate) fn json_expected_hex_text(digits: u64, encoding: &str) -> String {
    format!("expected {digits} lower-case hex digits for {encoding}")
}

/// json-expected-charstring
#[cold]
pub(crate) fn json_expected_charstring(field: &str) -> Problem {
    Problem::new(field, json_expected_charstring_text())
}

/// The words of json-expected-charstring, for a caller that reports them otherwise.
pub(crate) fn json_expected_charstring_text() -> String {
    "expected a string for a CHARSTRING".into()
}

/// json-tag-object
#[cold]
pub(crate) fn json_tag_object(field: &str) -> Problem {
    Problem::new(field, json_tag_object_text())
}

/// The words of json-tag-object, for a caller that reports them otherwise.
pub(crate) fn json_tag_object_text() -> String {
    "a tag is an object with a \"tag\" name".into()
}

/// json-tag-undefined
#[cold]
pub(crate) fn json_tag_undefined(field: &str, name: &str) -> Problem {
    Problem::new(field, json_tag_undefined_text(name))
}

/// The words of json-tag-undefined, for a caller that reports them otherwise.
pub(crate) fn json_tag_undefined_text(name: &str) -> String {
    format!("tag '{name}' is not defined by the schema")
}

/// json-tag-extension: A tag of an extension whose "extension" key is missing or names another.
#[cold]
pub(crate) fn json_tag_extension(field: &str, name: &str, extension: &str) -> Problem {
    Problem::new(field, json_tag_extension_text(name, extension))
}

/// The words of json-tag-extension, for a caller that reports them otherwise.
pub(crate) fn json_tag_extension_text(name: &str, extension: &str) -> String {
    format!("{name} comes from extension {extension}")
}

/// json-chunk-object
#[cold]
pub(crate) fn json_chunk_object(field: &str) -> Problem {
    Problem::new(field, json_chunk_object_text())
}

/// The words of json-chunk-object, for a caller that reports them otherwise.
pub(crate) fn json_chunk_object_text() -> String {
    "a chunk is an object with a string \"id\"".into()
}

/// json-chunk-id
#[cold]
pub(crate) fn json_chunk_id(field: &str) -> Problem {
    Problem::new(field, json_chunk_id_text())
}

/// The words of json-chunk-id, for a caller that reports them otherwise.
pub(crate) fn json_chunk_id_text() -> String {
    "a chunk ID is four characters".into()
}

/// json-raw-hex
#[cold]
pub(crate) fn json_raw_hex(field: &str) -> Problem {
    Problem::new(field, json_raw_hex_text())
}

/// The words of json-raw-hex, for a caller that reports them otherwise.
pub(crate) fn json_raw_hex_text() -> String {
    "raw is an even number of lower-case hex digits".into()
}

/// json-chunk-undefined
#[cold]
pub(crate) fn json_chunk_undefined(field: &str, id: &str) -> Problem {
    Problem::new(field, json_chunk_undefined_text(id))
}

/// The words of json-chunk-undefined, for a caller that reports them otherwise.
pub(crate) fn json_chunk_undefined_text(id: &str) -> String {
    format!("chunk '{id}' is not defined by the schema; unknown chunks carry \"raw\"")
}

/// json-format
#[cold]
pub(crate) fn json_format(field: &str, format: &str) -> Problem {
    Problem::new(field, json_format_text(format))
}

/// The words of json-format, for a caller that reports them otherwise.
pub(crate) fn json_format_text(format: &str) -> String {
    format!("format must be '{format}'")
}

/// chunk-too-big
#[cold]
pub(crate) fn chunk_too_big(field: &str) -> Problem {
    Problem::new(field, chunk_too_big_text())
}

/// The words of chunk-too-big, for a caller that reports them otherwise.
pub(crate) fn chunk_too_big_text() -> String {
    "a chunk larger than 4 GiB cannot be framed".into()
}

/// form-too-big
#[cold]
pub(crate) fn form_too_big(field: &str) -> Problem {
    Problem::new(field, form_too_big_text())
}

/// The words of form-too-big, for a caller that reports them otherwise.
pub(crate) fn form_too_big_text() -> String {
    "a FORM larger than 4 GiB cannot be framed".into()
}

/// not-records: A record-by-record write of a chunk kind that holds no records.
#[cold]
pub(crate) fn not_records(field: &str) -> Problem {
    Problem::new(field, not_records_text())
}

/// The words of not-records, for a caller that reports them otherwise.
pub(crate) fn not_records_text() -> String {
    "not a chunk of records".into()
}

/// writer-form-size
#[cold]
pub(crate) fn writer_form_size(field: &str) -> Problem {
    Problem::new(field, writer_form_size_text())
}

/// The words of writer-form-size, for a caller that reports them otherwise.
pub(crate) fn writer_form_size_text() -> String {
    "a FORM size must be 4 .. 2^32-1".into()
}

/// writer-unseekable-form
#[cold]
pub(crate) fn writer_unseekable_form(field: &str) -> Problem {
    Problem::new(field, writer_unseekable_form_text())
}

/// The words of writer-unseekable-form, for a caller that reports them otherwise.
pub(crate) fn writer_unseekable_form_text() -> String {
    "a sink that cannot seek needs the FORM size beforehand".into()
}

/// writer-unseekable-chunk
#[cold]
pub(crate) fn writer_unseekable_chunk(field: &str) -> Problem {
    Problem::new(field, writer_unseekable_chunk_text())
}

/// The words of writer-unseekable-chunk, for a caller that reports them otherwise.
pub(crate) fn writer_unseekable_chunk_text() -> String {
    "a sink that cannot seek needs the chunk's size and count beforehand".into()
}

/// writer-size-beyond
#[cold]
pub(crate) fn writer_size_beyond(field: &str) -> Problem {
    Problem::new(field, writer_size_beyond_text())
}

/// The words of writer-size-beyond, for a caller that reports them otherwise.
pub(crate) fn writer_size_beyond_text() -> String {
    "a declared size beyond 2^32-1".into()
}

/// writer-count-beyond
#[cold]
pub(crate) fn writer_count_beyond(field: &str, max: u64) -> Problem {
    Problem::new(field, writer_count_beyond_text(max))
}

/// The words of writer-count-beyond, for a caller that reports them otherwise.
pub(crate) fn writer_count_beyond_text(max: u64) -> String {
    format!("a declared count beyond {max}, what the count field holds")
}

/// writer-failed: A call on a writer after one of its calls failed (what it wrote is not a whole FORM), or after it was closed.
#[cold]
pub(crate) fn writer_failed(field: &str) -> Problem {
    Problem::new(field, writer_failed_text())
}

/// The words of writer-failed, for a caller that reports them otherwise.
pub(crate) fn writer_failed_text() -> String {
    "the writer has failed or is closed".into()
}

/// writer-no-chunk
#[cold]
pub(crate) fn writer_no_chunk(field: &str) -> Problem {
    Problem::new(field, writer_no_chunk_text())
}

/// The words of writer-no-chunk, for a caller that reports them otherwise.
pub(crate) fn writer_no_chunk_text() -> String {
    "no chunk of records is open".into()
}

/// writer-chunk-open
#[cold]
pub(crate) fn writer_chunk_open(field: &str) -> Problem {
    Problem::new(field, writer_chunk_open_text())
}

/// The words of writer-chunk-open, for a caller that reports them otherwise.
pub(crate) fn writer_chunk_open_text() -> String {
    "the chunk of records is still open".into()
}

/// writer-more-records
#[cold]
pub(crate) fn writer_more_records(field: &str, declared: u64) -> Problem {
    Problem::new(field, writer_more_records_text(declared))
}

/// The words of writer-more-records, for a caller that reports them otherwise.
pub(crate) fn writer_more_records_text(declared: u64) -> String {
    format!("more records than the {declared} declared")
}

/// writer-records-max
#[cold]
pub(crate) fn writer_records_max(field: &str, max: u64) -> Problem {
    Problem::new(field, writer_records_max_text(max))
}

/// The words of writer-records-max, for a caller that reports them otherwise.
pub(crate) fn writer_records_max_text(max: u64) -> String {
    format!("a chunk holds at most {max} records")
}

/// writer-bytes-written
#[cold]
pub(crate) fn writer_bytes_written(field: &str, written: u64, declared: u64) -> Problem {
    Problem::new(field, writer_bytes_written_text(written, declared))
}

/// The words of writer-bytes-written, for a caller that reports them otherwise.
pub(crate) fn writer_bytes_written_text(written: u64, declared: u64) -> String {
    format!("{written} bytes written, {declared} declared")
}

/// writer-records-written
#[cold]
pub(crate) fn writer_records_written(field: &str, written: u64, declared: u64) -> Problem {
    Problem::new(field, writer_records_written_text(written, declared))
}

/// The words of writer-records-written, for a caller that reports them otherwise.
pub(crate) fn writer_records_written_text(written: u64, declared: u64) -> String {
    format!("{written} records written, {declared} declared")
}

/// writer-form-written
#[cold]
pub(crate) fn writer_form_written(field: &str, written: u64, declared: u64) -> Problem {
    Problem::new(field, writer_form_written_text(written, declared))
}

/// The words of writer-form-written, for a caller that reports them otherwise.
pub(crate) fn writer_form_written_text(written: u64, declared: u64) -> String {
    format!("{written} FORM bytes written, {declared} declared")
}

/// writer-pref-differs: A PREF chunk written after chunks whose floats were written with other settings; `opener` names the target's writer constructor.
#[cold]
pub(crate) fn writer_pref_differs(field: &str, opener: &str) -> Problem {
    Problem::new(field, writer_pref_differs_text(opener))
}

/// The words of writer-pref-differs, for a caller that reports them otherwise.
pub(crate) fn writer_pref_differs_text(opener: &str) -> String {
    format!("PREF's settings differ from those the chunks before it were written with (R4): give them to {opener}")
}

/// source-failed
#[cold]
pub(crate) fn source_failed<T>(pos: usize, path: &str) -> Result<T, Error> {
    fail(Category::IoError, pos, path, source_failed_text())
}

/// The words of source-failed, for a caller that reports them otherwise.
pub(crate) fn source_failed_text() -> String {
    "the source ended or failed while reading".into()
}

/// spool-unseekable
#[cold]
pub(crate) fn spool_unseekable<T>(pos: usize, path: &str) -> Result<T, Error> {
    fail(Category::IoError, pos, path, spool_unseekable_text())
}

/// The words of spool-unseekable, for a caller that reports them otherwise.
pub(crate) fn spool_unseekable_text() -> String {
    "cannot spool a stream that cannot seek".into()
}

/// The phrases json-syntax's `what` is one of.
pub(crate) const P_UNEXPECTED_END: &str = "an unexpected end";
pub(crate) const P_NESTING_TOO_DEEP: &str = "nesting too deep";
pub(crate) const P_UNEXPECTED_CHARACTER: &str = "an unexpected character";
pub(crate) const P_KEY_NOT_STRING: &str = "an object key that is not a string";
pub(crate) const P_MISSING_COLON: &str = "a missing ':'";
pub(crate) const P_MISSING_COMMA_OBJECT: &str = "a missing ',' or '}'";
pub(crate) const P_MISSING_COMMA_ARRAY: &str = "a missing ',' or ']'";
pub(crate) const P_DUPLICATE_KEY: &str = "a duplicate key";
pub(crate) const P_UNTERMINATED_STRING: &str = "an unterminated string";
pub(crate) const P_BAD_U_ESCAPE: &str = "a bad \\u escape";
pub(crate) const P_OUTSIDE_LATIN1: &str = "a character outside ISO-8859-1 (R9)";
pub(crate) const P_BAD_ESCAPE: &str = "a bad escape";
pub(crate) const P_CONTROL_CHARACTER: &str = "a control character in a string";
pub(crate) const P_BAD_UTF8: &str = "bad UTF-8";
pub(crate) const P_BAD_NUMBER: &str = "a bad number";
pub(crate) const P_LEADING_ZERO: &str = "a number with a leading zero";
pub(crate) const P_NON_INTEGER: &str = "a non-integer number, which OB3D-JSON never holds";
pub(crate) const P_INTEGER_RANGE: &str = "an integer out of range";
pub(crate) const P_TEXT_AFTER: &str = "text after the value";
