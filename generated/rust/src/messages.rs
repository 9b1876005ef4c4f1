// Generated from schema/ob3d.yaml, schema version 1.32, by ob3d generate v0.2.0; do not edit.
//! The message catalog (generator/ob3dgen/messages.yaml): each function fails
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
