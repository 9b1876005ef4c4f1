/* Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit. */
/* The message catalog (generator/ob3dgen/catalog/messages.yaml): each function fails
 * with a decode error's category and message, as every codec writes them. */
#ifndef OB3D_MESSAGES_H
#define OB3D_MESSAGES_H

#include "ob3d_rt.h"

/* form-short: The input is shorter than the 12 bytes of a FORM header. */
#define OB3D_T_FORM_SHORT "%llu bytes cannot hold a FORM header"
static inline int ob3d_m_form_short(ob3d_error *err, uint64_t offset, const char *path, uint64_t have) {
    return ob3d_fail(err, OB3D_ERR_TRUNCATED, offset, path, "%llu bytes cannot hold a FORM header", (unsigned long long)have);
}

/* form-not-iff: The input does not start with the container's form ID; `start` is its first ID, or ID and type. */
#define OB3D_T_FORM_NOT_IFF "not an OB3D file: it starts with %s"
static inline int ob3d_m_form_not_iff(ob3d_error *err, uint64_t offset, const char *path, const char *start) {
    return ob3d_fail(err, OB3D_ERR_BAD_FORM, offset, path, "not an OB3D file: it starts with %s", start);
}

/* form-size-small */
#define OB3D_T_FORM_SIZE_SMALL "FORM ckSize %llu cannot hold a form type"
static inline int ob3d_m_form_size_small(ob3d_error *err, uint64_t offset, const char *path, uint64_t size) {
    return ob3d_fail(err, OB3D_ERR_BAD_SIZE, offset, path, "FORM ckSize %llu cannot hold a form type", (unsigned long long)size);
}

/* form-other-type */
#define OB3D_T_FORM_OTHER_TYPE "not an OB3D file: FORM %s"
static inline int ob3d_m_form_other_type(ob3d_error *err, uint64_t offset, const char *path, const char *found) {
    return ob3d_fail(err, OB3D_ERR_BAD_FORM, offset, path, "not an OB3D file: FORM %s", found);
}

/* form-size-past */
#define OB3D_T_FORM_SIZE_PAST "FORM ckSize %llu claims %llu bytes more than the input holds"
static inline int ob3d_m_form_size_past(ob3d_error *err, uint64_t offset, const char *path, uint64_t size, uint64_t more) {
    return ob3d_fail(err, OB3D_ERR_TRUNCATED, offset, path, "FORM ckSize %llu claims %llu bytes more than the input holds", (unsigned long long)size, (unsigned long long)more);
}

/* form-trailing */
#define OB3D_T_FORM_TRAILING "%llu bytes after the FORM"
static inline int ob3d_m_form_trailing(ob3d_error *err, uint64_t offset, const char *path, uint64_t extra) {
    return ob3d_fail(err, OB3D_ERR_BAD_SIZE, offset, path, "%llu bytes after the FORM", (unsigned long long)extra);
}

/* chunk-stray */
#define OB3D_T_CHUNK_STRAY "%llu stray bytes cannot hold a chunk header"
static inline int ob3d_m_chunk_stray(ob3d_error *err, uint64_t offset, const char *path, uint64_t extra) {
    return ob3d_fail(err, OB3D_ERR_BAD_SIZE, offset, path, "%llu stray bytes cannot hold a chunk header", (unsigned long long)extra);
}

/* chunk-size-past */
#define OB3D_T_CHUNK_SIZE_PAST "chunk %s ckSize %llu runs past the FORM's end"
static inline int ob3d_m_chunk_size_past(ob3d_error *err, uint64_t offset, const char *path, const char *id, uint64_t size) {
    return ob3d_fail(err, OB3D_ERR_BAD_SIZE, offset, path, "chunk %s ckSize %llu runs past the FORM's end", id, (unsigned long long)size);
}

/* chunk-pad-missing */
#define OB3D_T_CHUNK_PAD_MISSING "chunk %s: its pad byte is missing at the FORM's end"
static inline int ob3d_m_chunk_pad_missing(ob3d_error *err, uint64_t offset, const char *path, const char *id) {
    return ob3d_fail(err, OB3D_ERR_BAD_SIZE, offset, path, "chunk %s: its pad byte is missing at the FORM's end", id);
}

/* pref-second: At most one PREF chunk stands in a FORM; the second is refused wherever it stands. */
#define OB3D_T_PREF_SECOND "a second PREF chunk (R4)"
static inline int ob3d_m_pref_second(ob3d_error *err, uint64_t offset, const char *path) {
    return ob3d_fail(err, OB3D_ERR_BAD_PREF, offset, path, "%s", "a second PREF chunk (R4)");
}

/* records-leftover */
#define OB3D_T_RECORDS_LEFTOVER "%llu bytes after the chunk's last record (R13)"
static inline int ob3d_m_records_leftover(ob3d_error *err, uint64_t offset, const char *path, uint64_t extra) {
    return ob3d_fail(err, OB3D_ERR_LEFTOVER_BYTES, offset, path, "%llu bytes after the chunk's last record (R13)", (unsigned long long)extra);
}

/* tag-unknown */
#define OB3D_T_TAG_UNKNOWN "tag 0x%08lx in record %llu is not defined by the schema (R17)"
static inline int ob3d_m_tag_unknown(ob3d_error *err, uint64_t offset, const char *path, uint32_t value, uint64_t record) {
    return ob3d_fail(err, OB3D_ERR_UNKNOWN_TAG, offset, path, "tag 0x%08lx in record %llu is not defined by the schema (R17)", (unsigned long)value, (unsigned long long)record);
}

/* short */
#define OB3D_T_SHORT "%llu bytes needed, %llu left in the chunk"
static inline int ob3d_m_short(ob3d_error *err, uint64_t offset, const char *path, uint64_t need, uint64_t left) {
    return ob3d_fail(err, OB3D_ERR_TRUNCATED, offset, path, "%llu bytes needed, %llu left in the chunk", (unsigned long long)need, (unsigned long long)left);
}

/* count-too-large: A count whose elements cannot fit in what is left, refused before anything is allocated (R28). */
#define OB3D_T_COUNT_TOO_LARGE "%s %llu needs at least %llu bytes, %llu left"
static inline int ob3d_m_count_too_large(ob3d_error *err, uint64_t offset, const char *path, const char *what, uint64_t n, uint64_t need, uint64_t left) {
    return ob3d_fail(err, OB3D_ERR_TOO_LARGE, offset, path, "%s %llu needs at least %llu bytes, %llu left", what, (unsigned long long)n, (unsigned long long)need, (unsigned long long)left);
}

/* text-too-large */
#define OB3D_T_TEXT_TOO_LARGE "text of %llu bytes, %llu left in the chunk"
static inline int ob3d_m_text_too_large(ob3d_error *err, uint64_t offset, const char *path, uint64_t n, uint64_t left) {
    return ob3d_fail(err, OB3D_ERR_TOO_LARGE, offset, path, "text of %llu bytes, %llu left in the chunk", (unsigned long long)n, (unsigned long long)left);
}

/* lines-no-newline */
#define OB3D_T_LINES_NO_NEWLINE "the text does not end in a newline (R12)"
static inline int ob3d_m_lines_no_newline(ob3d_error *err, uint64_t offset, const char *path) {
    return ob3d_fail(err, OB3D_ERR_COUNT_MISMATCH, offset, path, "%s", "the text does not end in a newline (R12)");
}

/* lines-count */
#define OB3D_T_LINES_COUNT "%llu lines declared, the text has %llu (R12)"
static inline int ob3d_m_lines_count(ob3d_error *err, uint64_t offset, const char *path, uint64_t declared, uint64_t lines) {
    return ob3d_fail(err, OB3D_ERR_COUNT_MISMATCH, offset, path, "%llu lines declared, the text has %llu (R12)", (unsigned long long)declared, (unsigned long long)lines);
}

/* state-unknown: A size read from record state that nothing in the record set (its category is the state variable's `missing`). */
#define OB3D_T_STATE_UNKNOWN "%s: %s is unknown here (R18)"
static inline int ob3d_m_state_unknown(ob3d_error *err, ob3d_error_category category, uint64_t offset, const char *path, const char *tag, const char *variable) {
    return ob3d_fail(err, category, offset, path, "%s: %s is unknown here (R18)", tag, variable);
}

/* model-multiple: An array sized by `n * factor` whose length is not a multiple of the factor. */
#define OB3D_T_MODEL_MULTIPLE "length must be a multiple of %llu"
static inline int ob3d_m_model_multiple(ob3d_error *err, const char *field, uint64_t factor) {
    return ob3d_fail_model(err, field, "length must be a multiple of %llu", (unsigned long long)factor);
}

/* model-too-long */
#define OB3D_T_MODEL_TOO_LONG "too long for its %s length"
static inline int ob3d_m_model_too_long(ob3d_error *err, const char *field, const char *int_type) {
    return ob3d_fail_model(err, field, "too long for its %s length", int_type);
}

/* model-parallel: A later array of those one length sizes, whose length disagrees with the first's. */
#define OB3D_T_MODEL_PARALLEL "length must be %llu to match \"%s\""
static inline int ob3d_m_model_parallel(ob3d_error *err, const char *field, uint64_t n, const char *first) {
    return ob3d_fail_model(err, field, "length must be %llu to match \"%s\"", (unsigned long long)n, first);
}

/* model-size-rule */
#define OB3D_T_MODEL_SIZE_RULE "holds %llu elements where its size rule gives %llu (R18)"
static inline int ob3d_m_model_size_rule(ob3d_error *err, const char *field, uint64_t have, uint64_t want) {
    return ob3d_fail_model(err, field, "holds %llu elements where its size rule gives %llu (R18)", (unsigned long long)have, (unsigned long long)want);
}

/* model-no-newline */
#define OB3D_T_MODEL_NO_NEWLINE "text must end in a newline (R12)"
static inline int ob3d_m_model_no_newline(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "text must end in a newline (R12)");
}

/* model-too-many-lines */
#define OB3D_T_MODEL_TOO_MANY_LINES "too many lines"
static inline int ob3d_m_model_too_many_lines(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "too many lines");
}

/* model-int-range: An integer too wide for its field; `kind` is signed or unsigned. */
#define OB3D_T_MODEL_INT_RANGE "%lld does not fit in %llu bits %s"
static inline int ob3d_m_model_int_range(ob3d_error *err, const char *field, int64_t value, uint64_t bits, const char *kind) {
    return ob3d_fail_model(err, field, "%lld does not fit in %llu bits %s", (long long)value, (unsigned long long)bits, kind);
}

/* model-float-variant: A float value of one encoding where the PREF settings choose another (R6); both are encoding names (ieee-single, charstring, ...). */
#define OB3D_T_MODEL_FLOAT_VARIANT "a %s value where PREF says %s"
static inline int ob3d_m_model_float_variant(ob3d_error *err, const char *field, const char *found, const char *variant) {
    return ob3d_fail_model(err, field, "a %s value where PREF says %s", found, variant);
}

/* model-float-range: A float value's bits, or a whole-number variant's value, too wide for its encoding. */
#define OB3D_T_MODEL_FLOAT_RANGE "a %s value out of range"
static inline int ob3d_m_model_float_range(ob3d_error *err, const char *field, const char *encoding) {
    return ob3d_fail_model(err, field, "a %s value out of range", encoding);
}

/* model-charstring-long */
#define OB3D_T_MODEL_CHARSTRING_LONG "a CHARSTRING longer than 65535 bytes"
static inline int ob3d_m_model_charstring_long(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "a CHARSTRING longer than 65535 bytes");
}

/* pref-variant: A PREF line that names no variant of its kind; `value` is quoted by the show rule, `allowed` lists the variants, comma-separated. A document's PREF chunk gets the same words as a bad-model line. */
#define OB3D_T_PREF_VARIANT "%s=%s is not one of %s (R6)"
static inline int ob3d_m_pref_variant(ob3d_error *err, uint64_t offset, const char *path, const char *setting, const char *value, const char *allowed) {
    return ob3d_fail(err, OB3D_ERR_BAD_PREF, offset, path, "%s=%s is not one of %s (R6)", setting, value, allowed);
}

/* json-syntax: The text is not JSON as OB3D-JSON reads it; `what` is one of the phrases below, `at` the byte offset docs/ob3d-json.md gives for it. */
#define OB3D_T_JSON_SYNTAX "not JSON: %s at byte %llu"
static inline int ob3d_m_json_syntax(ob3d_error *err, const char *field, const char *what, uint64_t at) {
    return ob3d_fail_model(err, field, "not JSON: %s at byte %llu", what, (unsigned long long)at);
}

/* json-expected-object */
#define OB3D_T_JSON_EXPECTED_OBJECT "expected an object"
static inline int ob3d_m_json_expected_object(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "expected an object");
}

/* json-missing-key: The first key missing from an object, in schema order. */
#define OB3D_T_JSON_MISSING_KEY "missing key \"%s\""
static inline int ob3d_m_json_missing_key(ob3d_error *err, const char *field, const char *key) {
    return ob3d_fail_model(err, field, "missing key \"%s\"", key);
}

/* json-unexpected-keys */
#define OB3D_T_JSON_UNEXPECTED_KEYS "unexpected keys in the object"
static inline int ob3d_m_json_unexpected_keys(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "unexpected keys in the object");
}

/* json-expected-int */
#define OB3D_T_JSON_EXPECTED_INT "expected an integer %lld..%lld"
static inline int ob3d_m_json_expected_int(ob3d_error *err, const char *field, int64_t lo, int64_t hi) {
    return ob3d_fail_model(err, field, "expected an integer %lld..%lld", (long long)lo, (long long)hi);
}

/* json-expected-string */
#define OB3D_T_JSON_EXPECTED_STRING "expected a string"
static inline int ob3d_m_json_expected_string(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "expected a string");
}

/* json-expected-list */
#define OB3D_T_JSON_EXPECTED_LIST "expected a list"
static inline int ob3d_m_json_expected_list(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "expected a list");
}

/* json-expected-hex */
#define OB3D_T_JSON_EXPECTED_HEX "expected %llu lower-case hex digits for %s"
static inline int ob3d_m_json_expected_hex(ob3d_error *err, const char *field, uint64_t digits, const char *encoding) {
    return ob3d_fail_model(err, field, "expected %llu lower-case hex digits for %s", (unsigned long long)digits, encoding);
}

/* json-expected-charstring */
#define OB3D_T_JSON_EXPECTED_CHARSTRING "expected a string for a CHARSTRING"
static inline int ob3d_m_json_expected_charstring(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "expected a string for a CHARSTRING");
}

/* json-tag-object */
#define OB3D_T_JSON_TAG_OBJECT "a tag is an object with a \"tag\" name"
static inline int ob3d_m_json_tag_object(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "a tag is an object with a \"tag\" name");
}

/* json-tag-undefined */
#define OB3D_T_JSON_TAG_UNDEFINED "tag '%s' is not defined by the schema"
static inline int ob3d_m_json_tag_undefined(ob3d_error *err, const char *field, const char *name) {
    return ob3d_fail_model(err, field, "tag '%s' is not defined by the schema", name);
}

/* json-tag-extension: A tag of an extension whose "extension" key is missing or names another. */
#define OB3D_T_JSON_TAG_EXTENSION "%s comes from extension %s"
static inline int ob3d_m_json_tag_extension(ob3d_error *err, const char *field, const char *name, const char *extension) {
    return ob3d_fail_model(err, field, "%s comes from extension %s", name, extension);
}

/* json-chunk-object */
#define OB3D_T_JSON_CHUNK_OBJECT "a chunk is an object with a string \"id\""
static inline int ob3d_m_json_chunk_object(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "a chunk is an object with a string \"id\"");
}

/* json-chunk-id */
#define OB3D_T_JSON_CHUNK_ID "a chunk ID is four characters"
static inline int ob3d_m_json_chunk_id(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "a chunk ID is four characters");
}

/* json-raw-hex */
#define OB3D_T_JSON_RAW_HEX "raw is an even number of lower-case hex digits"
static inline int ob3d_m_json_raw_hex(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "raw is an even number of lower-case hex digits");
}

/* json-chunk-undefined */
#define OB3D_T_JSON_CHUNK_UNDEFINED "chunk '%s' is not defined by the schema; unknown chunks carry \"raw\""
static inline int ob3d_m_json_chunk_undefined(ob3d_error *err, const char *field, const char *id) {
    return ob3d_fail_model(err, field, "chunk '%s' is not defined by the schema; unknown chunks carry \"raw\"", id);
}

/* json-format */
#define OB3D_T_JSON_FORMAT "format must be '%s'"
static inline int ob3d_m_json_format(ob3d_error *err, const char *field, const char *format) {
    return ob3d_fail_model(err, field, "format must be '%s'", format);
}

/* chunk-too-big */
#define OB3D_T_CHUNK_TOO_BIG "a chunk larger than 4 GiB cannot be framed"
static inline int ob3d_m_chunk_too_big(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "a chunk larger than 4 GiB cannot be framed");
}

/* form-too-big */
#define OB3D_T_FORM_TOO_BIG "a FORM larger than 4 GiB cannot be framed"
static inline int ob3d_m_form_too_big(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "a FORM larger than 4 GiB cannot be framed");
}

/* not-records: A record-by-record write of a chunk kind that holds no records. */
#define OB3D_T_NOT_RECORDS "not a chunk of records"
static inline int ob3d_m_not_records(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "not a chunk of records");
}

/* writer-form-size */
#define OB3D_T_WRITER_FORM_SIZE "a FORM size must be 4 .. 2^32-1"
static inline int ob3d_m_writer_form_size(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "a FORM size must be 4 .. 2^32-1");
}

/* writer-unseekable-form */
#define OB3D_T_WRITER_UNSEEKABLE_FORM "a sink that cannot seek needs the FORM size beforehand"
static inline int ob3d_m_writer_unseekable_form(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "a sink that cannot seek needs the FORM size beforehand");
}

/* writer-unseekable-chunk */
#define OB3D_T_WRITER_UNSEEKABLE_CHUNK "a sink that cannot seek needs the chunk's size and count beforehand"
static inline int ob3d_m_writer_unseekable_chunk(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "a sink that cannot seek needs the chunk's size and count beforehand");
}

/* writer-size-beyond */
#define OB3D_T_WRITER_SIZE_BEYOND "a declared size beyond 2^32-1"
static inline int ob3d_m_writer_size_beyond(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "a declared size beyond 2^32-1");
}

/* writer-count-beyond */
#define OB3D_T_WRITER_COUNT_BEYOND "a declared count beyond %llu, what the count field holds"
static inline int ob3d_m_writer_count_beyond(ob3d_error *err, const char *field, uint64_t max) {
    return ob3d_fail_model(err, field, "a declared count beyond %llu, what the count field holds", (unsigned long long)max);
}

/* writer-failed: A call on a writer after one of its calls failed (what it wrote is not a whole FORM), or after it was closed. */
#define OB3D_T_WRITER_FAILED "the writer has failed or is closed"
static inline int ob3d_m_writer_failed(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "the writer has failed or is closed");
}

/* writer-no-chunk */
#define OB3D_T_WRITER_NO_CHUNK "no chunk of records is open"
static inline int ob3d_m_writer_no_chunk(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "no chunk of records is open");
}

/* writer-chunk-open */
#define OB3D_T_WRITER_CHUNK_OPEN "the chunk of records is still open"
static inline int ob3d_m_writer_chunk_open(ob3d_error *err, const char *field) {
    return ob3d_fail_model(err, field, "%s", "the chunk of records is still open");
}

/* writer-more-records */
#define OB3D_T_WRITER_MORE_RECORDS "more records than the %llu declared"
static inline int ob3d_m_writer_more_records(ob3d_error *err, const char *field, uint64_t declared) {
    return ob3d_fail_model(err, field, "more records than the %llu declared", (unsigned long long)declared);
}

/* writer-records-max */
#define OB3D_T_WRITER_RECORDS_MAX "a chunk holds at most %llu records"
static inline int ob3d_m_writer_records_max(ob3d_error *err, const char *field, uint64_t max) {
    return ob3d_fail_model(err, field, "a chunk holds at most %llu records", (unsigned long long)max);
}

/* writer-bytes-written */
#define OB3D_T_WRITER_BYTES_WRITTEN "%llu bytes written, %llu declared"
static inline int ob3d_m_writer_bytes_written(ob3d_error *err, const char *field, uint64_t written, uint64_t declared) {
    return ob3d_fail_model(err, field, "%llu bytes written, %llu declared", (unsigned long long)written, (unsigned long long)declared);
}

/* writer-records-written */
#define OB3D_T_WRITER_RECORDS_WRITTEN "%llu records written, %llu declared"
static inline int ob3d_m_writer_records_written(ob3d_error *err, const char *field, uint64_t written, uint64_t declared) {
    return ob3d_fail_model(err, field, "%llu records written, %llu declared", (unsigned long long)written, (unsigned long long)declared);
}

/* writer-form-written */
#define OB3D_T_WRITER_FORM_WRITTEN "%llu FORM bytes written, %llu declared"
static inline int ob3d_m_writer_form_written(ob3d_error *err, const char *field, uint64_t written, uint64_t declared) {
    return ob3d_fail_model(err, field, "%llu FORM bytes written, %llu declared", (unsigned long long)written, (unsigned long long)declared);
}

/* writer-pref-differs: A PREF chunk written after chunks whose floats were written with other settings; `opener` names the target's writer constructor. */
#define OB3D_T_WRITER_PREF_DIFFERS "PREF's settings differ from those the chunks before it were written with (R4): give them to %s"
static inline int ob3d_m_writer_pref_differs(ob3d_error *err, const char *field, const char *opener) {
    return ob3d_fail_model(err, field, "PREF's settings differ from those the chunks before it were written with (R4): give them to %s", opener);
}

/* source-failed */
#define OB3D_T_SOURCE_FAILED "the source ended or failed while reading"
static inline int ob3d_m_source_failed(ob3d_error *err, uint64_t offset, const char *path) {
    return ob3d_fail(err, OB3D_ERR_IO_ERROR, offset, path, "%s", "the source ended or failed while reading");
}

/* spool-unseekable */
#define OB3D_T_SPOOL_UNSEEKABLE "cannot spool a stream that cannot seek"
static inline int ob3d_m_spool_unseekable(ob3d_error *err, uint64_t offset, const char *path) {
    return ob3d_fail(err, OB3D_ERR_IO_ERROR, offset, path, "%s", "cannot spool a stream that cannot seek");
}

/* The phrases json-syntax's `what` is one of. */
#define OB3D_P_UNEXPECTED_END "an unexpected end"
#define OB3D_P_NESTING_TOO_DEEP "nesting too deep"
#define OB3D_P_UNEXPECTED_CHARACTER "an unexpected character"
#define OB3D_P_KEY_NOT_STRING "an object key that is not a string"
#define OB3D_P_MISSING_COLON "a missing ':'"
#define OB3D_P_MISSING_COMMA_OBJECT "a missing ',' or '}'"
#define OB3D_P_MISSING_COMMA_ARRAY "a missing ',' or ']'"
#define OB3D_P_DUPLICATE_KEY "a duplicate key"
#define OB3D_P_UNTERMINATED_STRING "an unterminated string"
#define OB3D_P_BAD_U_ESCAPE "a bad \\u escape"
#define OB3D_P_OUTSIDE_LATIN1 "a character outside ISO-8859-1 (R9)"
#define OB3D_P_BAD_ESCAPE "a bad escape"
#define OB3D_P_CONTROL_CHARACTER "a control character in a string"
#define OB3D_P_BAD_UTF8 "bad UTF-8"
#define OB3D_P_BAD_NUMBER "a bad number"
#define OB3D_P_LEADING_ZERO "a number with a leading zero"
#define OB3D_P_NON_INTEGER "a non-integer number, which OB3D-JSON never holds"
#define OB3D_P_INTEGER_RANGE "an integer out of range"
#define OB3D_P_TEXT_AFTER "text after the value"

#endif
