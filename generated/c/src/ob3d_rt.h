/* Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
 * Copied from generator/ob3dgen/targets/c/runtime/ob3d_rt.h. */
/* Internals of the generated C OB3D codec's runtime: not installed, not
 * exported from the shared library.
 *
 * Hand-written and format-agnostic: the bounded big-endian reader, the
 * buffer writers, error recording, the streaming window, OB3D-JSON lexis
 * and the small JSON reader of the encode path, PREF line parsing.
 * Everything that names a chunk or a tag is generated from the schema.
 */
#ifndef OB3D_RT_H
#define OB3D_RT_H

#include "ob3d_types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------ errors */

/* Record an error; returns -1 so callers can `return ob3d_fail(...)`. */
int ob3d_fail(ob3d_error *err, ob3d_error_category category, uint64_t offset, const char *path, const char *fmt,
              ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;
/* A model error: where is filled in by the callers (see ob3d_err_within). */
/* A model error: where is filled in by the callers (see ob3d_err_within). */
/* An io-error: a source or sink the system would not read or write. */
int ob3d_fail_io(ob3d_error *err, const char *message);
/* An io-error about the file at path: "io-error at PATH: cannot VERB: SYSTEM WORDS",
 * the CLIs' own wording (a name longer than where[] is cut). */
int ob3d_fail_file(ob3d_error *err, const char *path, const char *verb, const char *words);
int ob3d_fail_model(ob3d_error *err, const char *field, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
/* Prefix the model path with an enclosing step such as "/records/3". */
void ob3d_err_within(ob3d_error *err, const char *fmt, unsigned long index);
void ob3d_err_within_str(ob3d_error *err, const char *segment);
/* ------------------------------------------------------------ reading */

/* A bounded cursor.  limit is the current chunk's end: counts are checked
 * against it (R28).  end is where the bytes in memory stop, and every read
 * checks it: the chunk's end when the whole file is in memory, or the end
 * of a streaming window, where running short sets `starved` (the caller
 * loads more and decodes the record again) instead of failing. */
typedef struct ob3d_reader {
    const uint8_t *buf;
    size_t pos;
    size_t end;
    size_t limit;
    ob3d_arena *arena;
    ob3d_error *err;
    int starved;
} ob3d_reader;

/* The failure paths of the inline readers below. */
int ob3d_rd_short(ob3d_reader *r, size_t n, const char *path);
int ob3d_rd_too_many(ob3d_reader *r, uint64_t n, size_t elem_min, const char *path, const char *what);

/* The small readers are inline: they are most of what a decoder does. */
static inline int ob3d_rd_u8(ob3d_reader *r, uint8_t *out, const char *path) {
    if (r->end - r->pos < 1) return ob3d_rd_short(r, 1, path);
    *out = r->buf[r->pos];
    r->pos += 1;
    return 0;
}

static inline int ob3d_rd_i8(ob3d_reader *r, int8_t *out, const char *path) {
    uint8_t u = 0;
    if (ob3d_rd_u8(r, &u, path) != 0) return -1;
    *out = (int8_t)(u ^ 0x80u) ^ (int8_t)INT8_MIN;
    return 0;
}

static inline int ob3d_rd_u16(ob3d_reader *r, uint16_t *out, const char *path) {
    const uint8_t *p;
    if (r->end - r->pos < 2) return ob3d_rd_short(r, 2, path);
    p = r->buf + r->pos;
    *out = (uint16_t)(((unsigned)p[0] << 8) | p[1]);
    r->pos += 2;
    return 0;
}

static inline int ob3d_rd_i16(ob3d_reader *r, int16_t *out, const char *path) {
    uint16_t u = 0;
    if (ob3d_rd_u16(r, &u, path) != 0) return -1;
    *out = (int16_t)(u ^ 0x8000u) ^ (int16_t)INT16_MIN;
    return 0;
}

static inline int ob3d_rd_u32(ob3d_reader *r, uint32_t *out, const char *path) {
    const uint8_t *p;
    if (r->end - r->pos < 4) return ob3d_rd_short(r, 4, path);
    p = r->buf + r->pos;
    *out = ((uint32_t)p[0] << 24) | ((uint32_t)p[1] << 16) | ((uint32_t)p[2] << 8) | p[3];
    r->pos += 4;
    return 0;
}

static inline int ob3d_rd_i32(ob3d_reader *r, int32_t *out, const char *path) {
    uint32_t u = 0;
    if (ob3d_rd_u32(r, &u, path) != 0) return -1;
    *out = (int32_t)(u ^ 0x80000000u) ^ (int32_t)INT32_MIN;
    return 0;
}

/* R28: n elements of at least elem_min bytes must fit in what remains.
 * n < 2^32 and elem_min is a few bytes, so the product cannot overflow. */
static inline int ob3d_rd_check_count(ob3d_reader *r, uint64_t n, size_t elem_min, const char *path,
                                      const char *what) {
    if (n * (uint64_t)elem_min > (uint64_t)(r->limit - r->pos)) return ob3d_rd_too_many(r, n, elem_min, path, what);
    return 0;
}
/* Arrays allocated in the arena; the caller has bounded n. */
int ob3d_rd_u8s(ob3d_reader *r, uint32_t n, uint8_t **out, const char *path);
int ob3d_rd_i8s(ob3d_reader *r, uint32_t n, int8_t **out, const char *path);
int ob3d_rd_u16s(ob3d_reader *r, uint32_t n, uint16_t **out, const char *path);
int ob3d_rd_i16s(ob3d_reader *r, uint32_t n, int16_t **out, const char *path);
int ob3d_rd_u32s(ob3d_reader *r, uint32_t n, uint32_t **out, const char *path);
int ob3d_rd_i32s(ob3d_reader *r, uint32_t n, int32_t **out, const char *path);
/* n bytes of text copied into the arena; too-large when they run past the chunk. */
int ob3d_rd_text(ob3d_reader *r, uint32_t n, ob3d_text *out, const char *path);
/* R12: the text ends in a newline and has `declared` lines. */
int ob3d_check_lines(ob3d_reader *r, const ob3d_text *text, uint32_t declared, size_t offset, const char *path);
int ob3d_rd_floats(ob3d_reader *r, ob3d_encoding enc, uint32_t n, ob3d_float *out, const char *path);
int ob3d_rd_float_array(ob3d_reader *r, ob3d_encoding enc, uint32_t n, ob3d_float **out, const char *path);

/* The view's readers: the same checks, in the same order, as the readers
 * above, but nothing is copied or allocated; what they give points into
 * r->buf.  The fixed-size cases are inline: they are all a view does on a
 * mesh; CHARSTRINGs, which must be walked, are not. */
int ob3d_vw_text(ob3d_reader *r, uint32_t n, ob3d_text *out, const char *path);
int ob3d_vw_charstrings(ob3d_reader *r, uint32_t n, ob3d_float *out, const char *path);

/* Bytes of one element of a fixed-size float encoding; 0 for CHARSTRING. */
static inline size_t ob3d_enc_size(ob3d_encoding enc) {
    switch (enc) {
    case OB3D_ENC_IEEE_SINGLE:
    case OB3D_ENC_UINT32:
        return 4;
    case OB3D_ENC_IEEE_DOUBLE:
        return 8;
    case OB3D_ENC_M68K_EXTENDED:
        return 12;
    case OB3D_ENC_UINT8:
        return 1;
    case OB3D_ENC_UINT16:
        return 2;
    case OB3D_ENC_CHARSTRING:
        break;
    }
    return 0;
}

static inline uint32_t ob3d_get_be32(const uint8_t *p) {
    return ((uint32_t)p[0] << 24) | ((uint32_t)p[1] << 16) | ((uint32_t)p[2] << 8) | p[3];
}

/* The float of a fixed-size encoding at p. */
static inline ob3d_float ob3d_fixed_float(ob3d_encoding enc, const uint8_t *p) {
    ob3d_float f;
    f.encoding = (uint8_t)enc;
    f.aux = 0;
    switch (enc) {
    case OB3D_ENC_IEEE_DOUBLE:
        f.v.bits = ((uint64_t)ob3d_get_be32(p) << 32) | ob3d_get_be32(p + 4);
        break;
    case OB3D_ENC_M68K_EXTENDED:
        f.aux = ob3d_get_be32(p);
        f.v.bits = ((uint64_t)ob3d_get_be32(p + 4) << 32) | ob3d_get_be32(p + 8);
        break;
    case OB3D_ENC_UINT8:
        f.v.bits = p[0];
        break;
    case OB3D_ENC_UINT16:
        f.v.bits = (uint64_t)(((unsigned)p[0] << 8) | p[1]);
        break;
    case OB3D_ENC_IEEE_SINGLE:
    case OB3D_ENC_UINT32:
    case OB3D_ENC_CHARSTRING:
        f.v.bits = ob3d_get_be32(p);
        break;
    }
    return f;
}

static inline int ob3d_vw_array(ob3d_reader *r, uint32_t n, size_t size, ob3d_array_view *out, const char *path) {
    if ((uint64_t)n * size > (uint64_t)(r->end - r->pos)) return ob3d_rd_short(r, (size_t)n * size, path);
    out->at = r->buf + r->pos;
    out->count = n;
    r->pos += (size_t)n * size;
    return 0;
}

static inline int ob3d_vw_float_array(ob3d_reader *r, ob3d_encoding enc, uint32_t n, ob3d_floats_view *out,
                                      const char *path) {
    size_t size = ob3d_enc_size(enc);
    out->at = r->buf + r->pos;
    out->count = n;
    out->encoding = (uint8_t)enc;
    if (size == 0) return ob3d_vw_charstrings(r, n, NULL, path);
    if ((uint64_t)n * size > (uint64_t)(r->end - r->pos)) return ob3d_rd_short(r, (size_t)n * size, path);
    r->pos += (size_t)n * size;
    return 0;
}

/* n floats read into out (a fixed-size array of a view struct), or only
 * checked when out is NULL. */
static inline int ob3d_vw_floats(ob3d_reader *r, ob3d_encoding enc, uint32_t n, ob3d_float *out, const char *path) {
    size_t size = ob3d_enc_size(enc);
    uint32_t i;
    const uint8_t *p;
    if (size == 0) return ob3d_vw_charstrings(r, n, out, path);
    if ((uint64_t)n * size > (uint64_t)(r->end - r->pos)) return ob3d_rd_short(r, (size_t)n * size, path);
    p = r->buf + r->pos;
    if (out != NULL)
        for (i = 0; i < n; i++, p += size) out[i] = ob3d_fixed_float(enc, p);
    r->pos += (size_t)n * size;
    return 0;
}

/* ------------------------------------------------------------ writing */

void ob3d_buf_put(ob3d_buf *b, const void *data, size_t n);
void ob3d_buf_u8(ob3d_buf *b, uint8_t v);
void ob3d_buf_u16(ob3d_buf *b, uint16_t v);
void ob3d_buf_u32(ob3d_buf *b, uint32_t v);
void ob3d_buf_str(ob3d_buf *b, const char *s);
void ob3d_buf_reserve(ob3d_buf *b, size_t extra);
void ob3d_buf_patch_u32(ob3d_buf *b, size_t at, uint32_t v);

/* Write n float values of encoding enc; bad-model when one is of another. */
int ob3d_wr_floats(ob3d_buf *b, ob3d_encoding enc, const ob3d_float *values, uint32_t n, ob3d_error *err,
                   const char *field);
/* R12 on encode: the text's line count, or -1 (bad-model) when it does not end in a newline. */
int64_t ob3d_line_count(const ob3d_text *text);

/* ------------------------------------------------------------ streaming window */

/* The bytes [base, base + len) of a source, in a buffer that grows only as
 * far as the largest record needs. */
typedef struct ob3d_window {
    const ob3d_source *src;
    uint8_t *buf;
    size_t cap;
    size_t len;
    uint64_t base;
} ob3d_window;

/* Make the window start at `at` and hold n bytes; -1 (err set) when out of memory or the source is short. */
int ob3d_window_load(ob3d_window *w, uint64_t at, size_t n, ob3d_error *err);
void ob3d_window_free(ob3d_window *w);

/* ------------------------------------------------------------ OB3D-JSON */

void ob3d_json_string(ob3d_buf *b, const uint8_t *bytes, size_t len);
void ob3d_json_float(ob3d_buf *b, const ob3d_float *value);
void ob3d_json_uint(ob3d_buf *b, uint64_t v);
void ob3d_json_int(ob3d_buf *b, int64_t v);
void ob3d_json_hex(ob3d_buf *b, const uint8_t *bytes, size_t len);

typedef enum ob3d_json_type {
    OB3D_JSON_NULL = 0,
    OB3D_JSON_BOOL = 1,
    OB3D_JSON_INT = 2,
    OB3D_JSON_STRING = 3,
    OB3D_JSON_ARRAY = 4,
    OB3D_JSON_OBJECT = 5
} ob3d_json_type;

/* A parsed JSON value.  Strings hold ISO-8859-1 bytes (code points above
 * U+00FF are rejected); numbers are integers only, as OB3D-JSON has no
 * others.  Objects hold n key/value pairs in items[2i], items[2i+1]. */
typedef struct ob3d_json {
    uint8_t type;
    uint32_t n;
    union {
        int64_t i;
        const uint8_t *s;
        struct ob3d_json *items;
    } v;
} ob3d_json;

int ob3d_json_parse(const uint8_t *text, size_t len, ob3d_arena *arena, ob3d_json **out, ob3d_error *err);
const ob3d_json *ob3d_json_get(const ob3d_json *obj, const char *key);
/* The object holds exactly these keys (in any order). */
int ob3d_json_expect_keys(const ob3d_json *obj, const char *const *keys, size_t n, ob3d_error *err);
int ob3d_json_to_int(const ob3d_json *v, int64_t lo, int64_t hi, int64_t *out, ob3d_error *err, const char *field);
int ob3d_json_to_text(const ob3d_json *v, ob3d_text *out, ob3d_error *err, const char *field);
int ob3d_json_to_float(const ob3d_json *v, ob3d_encoding enc, ob3d_float *out, ob3d_error *err, const char *field);
int ob3d_json_to_floats(const ob3d_json *v, ob3d_encoding enc, ob3d_arena *arena, uint32_t *n, ob3d_float **out,
                        ob3d_error *err, const char *field);
/* An array of n (or any number when fixed is 0) items. */
int ob3d_json_to_list(const ob3d_json *v, uint32_t fixed, ob3d_error *err, const char *field);

/* ------------------------------------------------------------ PREF lines (R12, R31) */

/* The value (blanks trimmed, as written) and line offset of the last line
 * setting `name`, matched ASCII-case-insensitively (R12, R31); 0 when none does. */
int ob3d_pref_lookup(const ob3d_text *text, const char *name, const uint8_t **value, size_t *value_len,
                     size_t *line_offset);
/* Whether a PREF value can divide (R38): an R8 decimal, finite and above zero. */
int ob3d_positive_decimal(const uint8_t *value, size_t len);
/* Whether a PREF value equals an upper-case keyword, ASCII case folded (R31). */
int ob3d_pref_is(const uint8_t *value, size_t len, const char *keyword);
/* A PREF value as messages quote it (R31): upper-cased, bytes outside
 * 0x20..0x7E as \xNN, cut after 32 bytes with "...". */
void ob3d_show(const uint8_t *value, size_t len, char *out, size_t size);
void ob3d_pref_show(const uint8_t *value, size_t len, char *out, size_t size);

#ifdef __cplusplus
}
#endif
#endif
