/* Generated from schema/ob3d.yaml, schema version 1.32, by ob3d generate v0.2.0; do not edit. */
/* The message catalog (generator/ob3dgen/messages.yaml): each function fails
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

#endif
