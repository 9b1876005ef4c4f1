/* Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
 * Copied from generator/ob3dgen/targets/c/runtime/ob3d_types.h. */
/* The public types of the generated C OB3D codec, shared by every schema.
 *
 * Hand-written and format-agnostic: the arena a document lives in, the
 * error record and its text, float values of every variant, ISO-8859-1
 * text, the growable output buffer, and the sources and sinks of the
 * streaming API.  ob3d.h includes it; the runtime's internals (readers,
 * writers, the JSON tree) stay in src/ob3d_rt.h, which is not installed.
 * Only the C standard library is used.
 */
#ifndef OB3D_TYPES_H
#define OB3D_TYPES_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "ob3d_errors.h"

/* What the shared library exports: everything declared OB3D_API, nothing
 * else (it is built with -fvisibility=hidden). Compiled into another shared
 * object that has an interface of its own (the Python accelerator), define
 * OB3D_NO_EXPORT and the codec exports nothing. */
#if defined(OB3D_NO_EXPORT)
#define OB3D_API
#elif defined(__GNUC__) || defined(__clang__)
#define OB3D_API __attribute__((visibility("default")))
#else
#define OB3D_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------ arena */

/* All memory of a document comes from one arena and is freed in one call.
 * The structs are visible only so that the bump allocation below can be
 * inlined into the decoders; treat them as private. */
typedef struct ob3d_block {
    struct ob3d_block *next;
    size_t size;
    size_t used;
    size_t mapped; /* its length when mapped on its own (huge pages), else 0 */
} ob3d_block;

typedef struct ob3d_arena {
    ob3d_block *head;   /* structs, aligned to 8 */
    ob3d_block *packed; /* arrays of 1-, 2- and 4-byte items, aligned to their item */
    size_t total;
} ob3d_arena;

#define OB3D_BLOCK_HEADER ((sizeof(ob3d_block) + 7u) & ~(size_t)7u)

OB3D_API ob3d_arena *ob3d_arena_new(void);
/* The slow path of ob3d_arena_alloc: a new block. */
OB3D_API void *ob3d_arena_alloc_block(ob3d_arena *arena, size_t size);

/* size bytes aligned to 8, or NULL when out of memory. */
static inline void *ob3d_arena_alloc(ob3d_arena *arena, size_t size) {
    size_t need = (size + 7u) & ~(size_t)7u;
    ob3d_block *b = arena->head;
    if (need >= size && need != 0 && b != NULL && b->size - b->used >= need) {
        void *p = (uint8_t *)b + OB3D_BLOCK_HEADER + b->used;
        b->used += need;
        arena->total += need;
        return p;
    }
    return ob3d_arena_alloc_block(arena, size);
}
/* n * size bytes with the product checked for overflow. */
OB3D_API void *ob3d_arena_array(ob3d_arena *arena, size_t n, size_t size);

/* The slow path of ob3d_arena_packed: a new packed block. */
OB3D_API void *ob3d_arena_packed_block(ob3d_arena *arena, size_t size);

/* n items of size bytes (1, 2 or 4) aligned to size, or NULL when out of
 * memory. They come from a second bump region so that small arrays (a
 * triangle's three indices) are not padded to 8 bytes between the structs. */
static inline void *ob3d_arena_packed(ob3d_arena *arena, size_t n, size_t size) {
    ob3d_block *b = arena->packed;
    size_t need = n * size;
    if (n > (SIZE_MAX >> 2)) return NULL; /* so that need, at most 4n, did not overflow */
    if (b != NULL && need != 0) {
        size_t at = (b->used + size - 1u) & ~(size - 1u);
        if (at <= b->size && b->size - at >= need) {
            b->used = at + need;
            arena->total += need;
            return (uint8_t *)b + OB3D_BLOCK_HEADER + at;
        }
    }
    return ob3d_arena_packed_block(arena, need);
}
OB3D_API void ob3d_arena_free(ob3d_arena *arena);
/* Forget everything allocated, keeping the newest block for reuse. */
OB3D_API void ob3d_arena_reset(ob3d_arena *arena);
OB3D_API size_t ob3d_arena_used(const ob3d_arena *arena);

/* ------------------------------------------------------------ errors */

typedef struct ob3d_error {
    ob3d_error_category category; /* OB3D_ERR_NONE when there is none */
    int has_offset;               /* decode errors: offset is valid */
    uint64_t offset;              /* byte offset in the input */
    char where[256];              /* encode errors: the model or JSON path */
    char path[128];               /* the schema path of what was being read */
    char message[512];            /* quoted input is cut to 32 bytes, so lines fit */
} ob3d_error;

/* "category at offset N: message (path)", as every codec writes it. */
OB3D_API size_t ob3d_error_format(const ob3d_error *err, char *out, size_t size);

/* ------------------------------------------------------------ floats */

typedef enum ob3d_encoding {
    OB3D_ENC_IEEE_SINGLE = 1,
    OB3D_ENC_IEEE_DOUBLE = 2,
    OB3D_ENC_M68K_EXTENDED = 3,
    OB3D_ENC_CHARSTRING = 4,
    OB3D_ENC_UINT8 = 5,
    OB3D_ENC_UINT16 = 6,
    OB3D_ENC_UINT32 = 7
} ob3d_encoding;

/* A float value of any variant, keeping every bit.
 *   IEEE single, double, integer variants: v.bits holds the value's bits.
 *   68881 extended: v.bits is the 64-bit mantissa, aux bits 95..64
 *   (sign, 15-bit exponent, 16 spare bits).
 *   CHARSTRING: v.text and aux its length (ISO-8859-1 bytes). */
typedef struct ob3d_float {
    union {
        uint64_t bits;
        const uint8_t *text;
    } v;
    uint32_t aux;
    uint8_t encoding; /* ob3d_encoding */
} ob3d_float;

/* The nearest double (extended), the number (IEEE), n (integer variants),
 * or strtod of a decimal CHARSTRING; NaN for text that is not a number. */
OB3D_API double ob3d_float_value(const ob3d_float *value);
OB3D_API ob3d_float ob3d_float_single(uint32_t bits);
OB3D_API ob3d_float ob3d_float_double(uint64_t bits);
OB3D_API ob3d_float ob3d_float_extended(uint32_t high, uint64_t mantissa);
/* Bytes needed to encode the value, or 0 when it is invalid. */
OB3D_API size_t ob3d_float_size(const ob3d_float *value);

/* ------------------------------------------------------------ text */

/* ISO-8859-1 bytes (R9): one byte per character, not NUL-terminated. */
typedef struct ob3d_text {
    uint32_t len;
    const uint8_t *bytes;
} ob3d_text;

/* ------------------------------------------------------------ views */

/* An array read straight from a file's bytes (the zero-copy view, ob3d.h):
 * count big-endian elements from at.  The accessors read element i; the
 * view has checked that all of them are there. */
typedef struct ob3d_array_view {
    const uint8_t *at;
    uint32_t count;
} ob3d_array_view;

OB3D_API uint8_t ob3d_array_u8(const ob3d_array_view *a, uint32_t i);
OB3D_API int8_t ob3d_array_i8(const ob3d_array_view *a, uint32_t i);
OB3D_API uint16_t ob3d_array_u16(const ob3d_array_view *a, uint32_t i);
OB3D_API int16_t ob3d_array_i16(const ob3d_array_view *a, uint32_t i);
OB3D_API uint32_t ob3d_array_u32(const ob3d_array_view *a, uint32_t i);
OB3D_API int32_t ob3d_array_i32(const ob3d_array_view *a, uint32_t i);

/* Floats of one variant read straight from the bytes.  Element i of a
 * fixed-size variant is at at + i * size; CHARSTRING elements differ in
 * size, so ob3d_floats_get walks to element i (ob3d_floats_next visits
 * them in order at no extra cost). */
typedef struct ob3d_floats_view {
    const uint8_t *at;
    uint32_t count;
    uint8_t encoding; /* ob3d_encoding */
} ob3d_floats_view;

OB3D_API ob3d_float ob3d_floats_get(const ob3d_floats_view *a, uint32_t i);
/* The float at *cursor (start it at a->at), moving the cursor past it. */
OB3D_API ob3d_float ob3d_floats_next(const ob3d_floats_view *a, const uint8_t **cursor);

/* ------------------------------------------------------------ writing */

typedef struct ob3d_buf {
    uint8_t *data;
    size_t len;
    size_t cap;
    int failed; /* out of memory: further writes are dropped */
} ob3d_buf;

OB3D_API void ob3d_buf_free(ob3d_buf *b);

/* ------------------------------------------------------------ streaming I/O */

/* Where a streaming decoder reads from: any random-access byte source. */
typedef struct ob3d_source {
    void *ctx;
    /* Copy n bytes from offset into buf; returns how many it could (fewer only past the end or on failure). */
    size_t (*read_at)(void *ctx, uint64_t offset, uint8_t *buf, size_t n);
    uint64_t size;
    void (*close)(void *ctx); /* may be NULL */
} ob3d_source;

/* A source over bytes in memory, which must outlive it. */
OB3D_API int ob3d_source_memory(const uint8_t *data, size_t len, ob3d_source *out, ob3d_error *err);
/* A source over an open file, which stays the caller's.  A stream that
 * cannot seek (a pipe) is first copied to a tmpfile(). */
OB3D_API int ob3d_source_file(FILE *f, ob3d_source *out, ob3d_error *err);
OB3D_API void ob3d_source_close(ob3d_source *src);

/* Where a streaming encoder writes: append, and (when it can) patch bytes already written. */
typedef struct ob3d_sink {
    void *ctx;
    uint64_t origin; /* where the writer's first byte goes, as write_at counts */
    int (*write)(void *ctx, const uint8_t *data, size_t n);                   /* 0 when all written */
    int (*write_at)(void *ctx, uint64_t offset, const uint8_t *data, size_t n); /* NULL: cannot seek */
} ob3d_sink;

/* A size or count left for the writer to patch in (the sink must seek). */
#define OB3D_UNKNOWN UINT64_MAX

/* A sink appending to an open file; seekable when the file is. */
OB3D_API void ob3d_sink_file(FILE *f, ob3d_sink *out);
/* A sink appending to a growable buffer (always seekable). */
OB3D_API void ob3d_sink_buf(ob3d_buf *b, ob3d_sink *out);

#ifdef __cplusplus
}
#endif
#endif
