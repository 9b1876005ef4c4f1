/* Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
 * Copied from generator/ob3dgen/targets/c/runtime/ob3d_rt.c. */
/* Target-generic runtime of the generated C OB3D codec: see ob3d_rt.h. */
#if defined(__linux__) && !defined(_DEFAULT_SOURCE)
#define _DEFAULT_SOURCE 1 /* mmap's MAP_ANONYMOUS and madvise's MADV_HUGEPAGE, for the arena's large blocks */
#endif
#include "ob3d_rt.h"
#include "ob3d_messages.h" /* generated: the catalog's decode messages */

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#if defined(__linux__)
#include <sys/mman.h>
#endif

/* ------------------------------------------------------------ arena */

/* Blocks grow with the arena: each new one is a quarter of what the arena
 * holds, from 64 KiB to 8 MiB, so that a small document takes one small
 * block and a 200 MB one about twenty-five large ones. */
#define OB3D_BLOCK_MIN ((size_t)64 * 1024)
#define OB3D_BLOCK_MAX ((size_t)8 * 1024 * 1024)

/* Under AddressSanitizer every block stays malloc's, which it watches the ends of. */
#if defined(__SANITIZE_ADDRESS__) && !defined(OB3D_NO_HUGE_PAGES)
#define OB3D_NO_HUGE_PAGES 1
#endif
#if defined(__has_feature) && !defined(OB3D_NO_HUGE_PAGES)
#if __has_feature(address_sanitizer)
#define OB3D_NO_HUGE_PAGES 1
#endif
#endif
/* Where the system has transparent huge pages on request (Linux's madvise
 * mode, the common default), a block of 2 MiB or more is mapped on its own,
 * aligned to 2 MiB, and asks for them: writing a fresh 200 MB model then
 * takes a few hundred page faults instead of 50,000, which was most of the
 * time a large decode took (docs/performance.md). Elsewhere, when the
 * mapping is refused, or built with -DOB3D_NO_HUGE_PAGES, blocks are plain
 * malloc. */
#if defined(__linux__) && defined(MADV_HUGEPAGE) && defined(MAP_ANONYMOUS) && !defined(OB3D_NO_HUGE_PAGES)
#define OB3D_HUGE_PAGE ((size_t)2 * 1024 * 1024)

static ob3d_block *block_map(size_t len) {
    size_t span = len + OB3D_HUGE_PAGE, lead;
    uint8_t *p = (uint8_t *)mmap(NULL, span, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == (uint8_t *)MAP_FAILED) return NULL;
    /* keep the 2 MiB-aligned len bytes inside the mapping, give back the rest */
    lead = (OB3D_HUGE_PAGE - (size_t)((uintptr_t)p & (OB3D_HUGE_PAGE - 1u))) & (OB3D_HUGE_PAGE - 1u);
    if (lead != 0) (void)munmap(p, lead);
    if (span - lead - len != 0) (void)munmap(p + lead + len, span - lead - len);
    p += lead;
    (void)madvise(p, len, MADV_HUGEPAGE); /* advice only: refused, the block is ordinary memory */
    return (ob3d_block *)(void *)p;
}
#endif

ob3d_arena *ob3d_arena_new(void) {
    ob3d_arena *a = (ob3d_arena *)calloc(1, sizeof(ob3d_arena));
    return a;
}

/* The capacity of the next block for an allocation of need bytes; 0 when it overflows. */
static size_t block_cap(const ob3d_arena *a, size_t need) {
    size_t grow = a->total / 4u;
    if (grow < OB3D_BLOCK_MIN) grow = OB3D_BLOCK_MIN;
    if (grow > OB3D_BLOCK_MAX) grow = OB3D_BLOCK_MAX;
    grow -= OB3D_BLOCK_HEADER; /* a block and its header in whole pages (and at most, in huge ones) */
    if (need > grow) grow = need;
    return grow > SIZE_MAX - OB3D_BLOCK_HEADER ? 0 : grow;
}

/* A block of at least cap bytes after its header, its size and use set; NULL when out of memory. */
static ob3d_block *block_new(size_t cap) {
    ob3d_block *b = NULL;
    size_t len = OB3D_BLOCK_HEADER + cap, mapped = 0;
#ifdef OB3D_HUGE_PAGE
    if (len >= OB3D_HUGE_PAGE && len <= SIZE_MAX - 2u * OB3D_HUGE_PAGE) {
        /* not rounded up to whole huge pages: the part past the last whole one
         * takes small pages, so that what the block leaves unused is not resident */
        b = block_map(len);
        if (b != NULL) mapped = len;
    }
#endif
    if (b == NULL) b = (ob3d_block *)malloc(len);
    if (b == NULL) return NULL;
    b->size = len - OB3D_BLOCK_HEADER;
    b->used = 0;
    b->mapped = mapped;
    b->next = NULL;
    return b;
}

static void block_free(ob3d_block *b) {
#ifdef OB3D_HUGE_PAGE
    if (b->mapped != 0) {
        (void)munmap((void *)b, b->mapped);
        return;
    }
#endif
    free(b);
}

/* A new block for need bytes in the region whose newest block is *head.  An
 * allocation larger than the next block would be gets a block of its own,
 * kept behind the newest, whose free space stays in use. */
static void *region_alloc(ob3d_arena *a, ob3d_block **head, size_t need) {
    size_t cap = block_cap(a, need);
    ob3d_block *b;
    void *p;
    if (cap == 0) return NULL;
    b = block_new(cap);
    if (b == NULL) return NULL;
    if (*head != NULL && need > block_cap(a, 0) && (*head)->size - (*head)->used >= b->size - need) {
        b->next = (*head)->next; /* the newest block has more room left than this one would: keep it newest */
        (*head)->next = b;
    } else {
        b->next = *head;
        *head = b;
    }
    p = (uint8_t *)b + OB3D_BLOCK_HEADER;
    b->used = need;
    a->total += need;
    return p;
}

void *ob3d_arena_alloc_block(ob3d_arena *a, size_t size) {
    size_t need = (size + 7u) & ~(size_t)7u;
    ob3d_block *b = a->head;
    if (need < size) return NULL;
    if (need == 0) need = 8;
    if (b != NULL && b->size - b->used >= need) {
        void *p = (uint8_t *)b + OB3D_BLOCK_HEADER + b->used;
        b->used += need;
        a->total += need;
        return p;
    }
    return region_alloc(a, &a->head, need);
}

void *ob3d_arena_packed_block(ob3d_arena *a, size_t size) {
    return region_alloc(a, &a->packed, size != 0 ? size : 1u);
}

void *ob3d_arena_array(ob3d_arena *a, size_t n, size_t size) {
    if (size != 0 && n > SIZE_MAX / size) return NULL;
    return ob3d_arena_alloc(a, n * size);
}

static void free_blocks(ob3d_block *b) {
    while (b != NULL) {
        ob3d_block *next = b->next;
        block_free(b);
        b = next;
    }
}

void ob3d_arena_free(ob3d_arena *a) {
    if (a == NULL) return;
    free_blocks(a->head);
    free_blocks(a->packed);
    free(a);
}

size_t ob3d_arena_used(const ob3d_arena *a) { return a->total; }

void ob3d_arena_reset(ob3d_arena *a) {
    ob3d_block *regions[2];
    int k;
    regions[0] = a->head;
    regions[1] = a->packed;
    for (k = 0; k < 2; k++) {
        if (regions[k] == NULL) continue;
        free_blocks(regions[k]->next);
        regions[k]->next = NULL;
        regions[k]->used = 0;
    }
    a->total = 0;
}

/* ------------------------------------------------------------ errors */

int ob3d_fail(ob3d_error *err, ob3d_error_category category, uint64_t offset, const char *path, const char *fmt,
              ...) {
    va_list ap;
    err->category = category;
    err->has_offset = 1;
    err->offset = offset;
    err->where[0] = '\0';
    snprintf(err->path, sizeof err->path, "%s", path ? path : "");
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
    return -1;
}

int ob3d_fail_io(ob3d_error *err, const char *message) {
    ob3d_fail_model(err, NULL, "%s", message);
    err->category = OB3D_ERR_IO_ERROR;
    return -1;
}

int ob3d_fail_file(ob3d_error *err, const char *path, const char *verb, const char *words) {
    size_t n = strlen(path);
    ob3d_fail_model(err, NULL, "cannot %s: %s", verb, words);
    err->category = OB3D_ERR_IO_ERROR;
    if (n >= sizeof err->where) n = sizeof err->where - 1;
    memcpy(err->where, path, n);
    err->where[n] = '\0';
    return -1;
}

int ob3d_fail_model(ob3d_error *err, const char *field, const char *fmt, ...) {
    va_list ap;
    err->category = OB3D_ERR_BAD_MODEL;
    err->has_offset = 0;
    err->offset = 0;
    err->path[0] = '\0';
    if (field != NULL && field[0] != '\0') {
        snprintf(err->where, sizeof err->where, "/%s", field);
    } else {
        err->where[0] = '\0';
    }
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
    return -1;
}

void ob3d_err_within_str(ob3d_error *err, const char *segment) {
    char tmp[sizeof err->where];
    int n = snprintf(tmp, sizeof tmp, "%s%s", segment, err->where);
    if (n < 0) return;
    memcpy(err->where, tmp, sizeof tmp);
}

void ob3d_err_within(ob3d_error *err, const char *fmt, unsigned long index) {
    char seg[48];
    int n = snprintf(seg, sizeof seg, fmt, index);
    if (n < 0) return;
    ob3d_err_within_str(err, seg);
}

size_t ob3d_error_format(const ob3d_error *err, char *out, size_t size) {
    int n;
    const char *name = ob3d_error_category_name(err->category);
    if (err->has_offset) {
        n = snprintf(out, size, "%s at offset %llu: %s", name, (unsigned long long)err->offset, err->message);
    } else {
        n = snprintf(out, size, "%s at %s: %s", name, err->where[0] ? err->where : "/", err->message);
    }
    if (n >= 0 && err->path[0] != '\0' && (size_t)n < size) {
        int m = snprintf(out + n, size - (size_t)n, " (%s)", err->path);
        if (m > 0) n += m;
    }
    return n < 0 ? 0 : (size_t)n;
}

/* ------------------------------------------------------------ floats */

static double bits_to_double(uint64_t bits) {
    double d;
    memcpy(&d, &bits, sizeof d);
    return d;
}

static float bits_to_single(uint32_t bits) {
    float f;
    memcpy(&f, &bits, sizeof f);
    return f;
}

static int msb64(uint64_t v) {
    int n = 0;
    while (v >>= 1) n++;
    return n;
}

/* The nearest double of a 68881 extended value (R7), rounding half to even:
 * value = mantissa * 2^(exponent - 16383 - 63) for every finite exponent. */
static double extended_to_double(uint32_t high, uint64_t mantissa) {
    int negative = (int)(high >> 31);
    int exponent = (int)((high >> 16) & 0x7FFFu);
    uint64_t out;
    int e;
    if (exponent == 0x7FFF) {
        if ((mantissa & 0x7FFFFFFFFFFFFFFFull) == 0) return negative ? -HUGE_VAL : HUGE_VAL;
        return NAN;
    }
    if (mantissa == 0) return negative ? -0.0 : 0.0;
    {
        int shift = 63 - msb64(mantissa);
        mantissa <<= shift;
        /* value = mantissa * 2^(e - 63), mantissa's top bit set */
        e = exponent - 16383 - shift;
    }
    if (e > 1023) {
        out = 0x7FF0000000000000ull;
    } else if (e >= -1022) {
        uint64_t q = mantissa >> 11;
        uint64_t rem = mantissa & 0x7FFu;
        if (rem > 0x400u || (rem == 0x400u && (q & 1u))) q++;
        if (q == (1ull << 53)) {
            q >>= 1;
            e++;
        }
        if (e > 1023) {
            out = 0x7FF0000000000000ull;
        } else {
            out = ((uint64_t)(e + 1023) << 52) | (q & 0xFFFFFFFFFFFFFull);
        }
    } else {
        /* subnormal: k * 2^-1074 with k = mantissa * 2^(e - 63 + 1074) */
        int s = -1011 - e;
        uint64_t k, rem, half;
        if (s > 64) {
            out = 0;
        } else {
            if (s == 64) {
                k = 0;
                rem = mantissa;
                half = 1ull << 63;
            } else {
                k = mantissa >> s;
                rem = mantissa & ((1ull << s) - 1u);
                half = 1ull << (s - 1);
            }
            if (rem > half || (rem == half && (k & 1u))) k++;
            out = k;
        }
    }
    if (negative) out |= 0x8000000000000000ull;
    return bits_to_double(out);
}

/* R8: [+-]?(digits[.digits*]|.digits)([eE][+-]?digits)? and nothing else. */
static int is_decimal(const uint8_t *s, uint32_t n) {
    uint32_t i = 0;
    int digits = 0;
    if (i < n && (s[i] == '+' || s[i] == '-')) i++;
    while (i < n && s[i] >= '0' && s[i] <= '9') {
        i++;
        digits++;
    }
    if (i < n && s[i] == '.') {
        i++;
        while (i < n && s[i] >= '0' && s[i] <= '9') {
            i++;
            digits++;
        }
    }
    if (digits == 0) return 0;
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        int exp_digits = 0;
        i++;
        if (i < n && (s[i] == '+' || s[i] == '-')) i++;
        while (i < n && s[i] >= '0' && s[i] <= '9') {
            i++;
            exp_digits++;
        }
        if (exp_digits == 0) return 0;
    }
    return i == n;
}

int ob3d_positive_decimal(const uint8_t *value, size_t len) {
    ob3d_float f;
    double x;
    if (len > 0xFFFFFFFFu) return 0;
    memset(&f, 0, sizeof f);
    f.encoding = OB3D_ENC_CHARSTRING;
    f.aux = (uint32_t)len;
    f.v.text = value;
    x = ob3d_float_value(&f); /* NaN for what is not a decimal (R8) */
    return x > 0 && x <= DBL_MAX;
}

double ob3d_float_value(const ob3d_float *f) {
    switch ((ob3d_encoding)f->encoding) {
    case OB3D_ENC_IEEE_SINGLE:
        return (double)bits_to_single((uint32_t)f->v.bits);
    case OB3D_ENC_IEEE_DOUBLE:
        return bits_to_double(f->v.bits);
    case OB3D_ENC_M68K_EXTENDED:
        return extended_to_double(f->aux, f->v.bits);
    case OB3D_ENC_CHARSTRING: {
        /* strtod needs the text NUL-terminated; a decimal of any length the format
         * allows (up to its length field's limit) is read, as the other codecs read it */
        char small[64];
        char *tmp = small;
        double value;
        if (!is_decimal(f->v.text, f->aux)) return NAN;
        if (f->aux >= sizeof small && (tmp = (char *)malloc((size_t)f->aux + 1)) == NULL) return NAN;
        memcpy(tmp, f->v.text, f->aux);
        tmp[f->aux] = '\0';
        value = strtod(tmp, NULL);
        if (tmp != small) free(tmp);
        return value;
    }
    case OB3D_ENC_UINT8:
    case OB3D_ENC_UINT16:
    case OB3D_ENC_UINT32:
        return (double)f->v.bits;
    }
    return NAN;
}

ob3d_float ob3d_float_single(uint32_t bits) {
    ob3d_float f;
    f.v.bits = bits;
    f.aux = 0;
    f.encoding = OB3D_ENC_IEEE_SINGLE;
    return f;
}

ob3d_float ob3d_float_double(uint64_t bits) {
    ob3d_float f;
    f.v.bits = bits;
    f.aux = 0;
    f.encoding = OB3D_ENC_IEEE_DOUBLE;
    return f;
}

ob3d_float ob3d_float_extended(uint32_t high, uint64_t mantissa) {
    ob3d_float f;
    f.v.bits = mantissa;
    f.aux = high;
    f.encoding = OB3D_ENC_M68K_EXTENDED;
    return f;
}

size_t ob3d_float_size(const ob3d_float *f) {
    switch ((ob3d_encoding)f->encoding) {
    case OB3D_ENC_IEEE_SINGLE:
    case OB3D_ENC_UINT32:
        return 4;
    case OB3D_ENC_IEEE_DOUBLE:
        return 8;
    case OB3D_ENC_M68K_EXTENDED:
        return 12;
    case OB3D_ENC_CHARSTRING:
        return 2u + (size_t)f->aux;
    case OB3D_ENC_UINT8:
        return 1;
    case OB3D_ENC_UINT16:
        return 2;
    }
    return 0;
}

/* ------------------------------------------------------------ reading */

static uint16_t be16(const uint8_t *p) { return (uint16_t)(((unsigned)p[0] << 8) | p[1]); }
static uint32_t be32(const uint8_t *p) {
    return ((uint32_t)p[0] << 24) | ((uint32_t)p[1] << 16) | ((uint32_t)p[2] << 8) | p[3];
}
static uint64_t be64(const uint8_t *p) { return ((uint64_t)be32(p) << 32) | be32(p + 4); }

int ob3d_rd_short(ob3d_reader *r, size_t n, const char *path) {
    if (r->end < r->limit) {
        r->starved = 1; /* the chunk goes on past the window: not an error yet */
        return -1;
    }
    return ob3d_m_short(r->err, r->pos, path, n, (uint64_t)(r->end - r->pos));
}

int ob3d_rd_too_many(ob3d_reader *r, uint64_t n, size_t elem_min, const char *path, const char *what) {
    uint64_t left = (uint64_t)(r->limit - r->pos);
    return ob3d_m_count_too_large(r->err, r->pos, path, what, n, n * elem_min, left);
}

static void *out_of_memory(ob3d_reader *r, uint32_t n, const char *path) {
    ob3d_fail(r->err, OB3D_ERR_TOO_LARGE, r->pos, path, "out of memory for %lu elements", (unsigned long)n);
    return NULL;
}

/* n structs (at least one) of size bytes. */
static void *alloc_array(ob3d_reader *r, uint32_t n, size_t size, const char *path) {
    void *p = ob3d_arena_array(r->arena, n == 0 ? 1 : n, size);
    return p != NULL ? p : out_of_memory(r, n, path);
}

/* n integers or bytes (at least one) of size 1, 2 or 4, packed without padding. */
static void *alloc_packed(ob3d_reader *r, uint32_t n, size_t size, const char *path) {
    void *p = ob3d_arena_packed(r->arena, n == 0 ? 1 : n, size);
    return p != NULL ? p : out_of_memory(r, n, path);
}

#define OB3D_READ_INTS(name, type, size, conv)                                                               \
    int name(ob3d_reader *r, uint32_t n, type **out, const char *path) {                                     \
        type *p;                                                                                             \
        uint32_t i;                                                                                          \
        const uint8_t *src;                                                                                  \
        if ((uint64_t)n * (size) > (uint64_t)(r->end - r->pos)) return ob3d_rd_short(r, (size_t)n * (size), path); \
        p = (type *)alloc_packed(r, n, sizeof(type), path);                                                  \
        if (p == NULL) return -1;                                                                            \
        src = r->buf + r->pos;                                                                               \
        for (i = 0; i < n; i++) p[i] = conv(src + (size_t)i * (size));                                       \
        r->pos += (size_t)n * (size);                                                                        \
        *out = p;                                                                                            \
        return 0;                                                                                            \
    }

static uint8_t get_u8(const uint8_t *p) { return p[0]; }
static int8_t get_i8(const uint8_t *p) { return (int8_t)(p[0] ^ 0x80u) ^ (int8_t)INT8_MIN; }
static int16_t get_i16(const uint8_t *p) { return (int16_t)(be16(p) ^ 0x8000u) ^ (int16_t)INT16_MIN; }
static int32_t get_i32(const uint8_t *p) { return (int32_t)(be32(p) ^ 0x80000000u) ^ (int32_t)INT32_MIN; }

OB3D_READ_INTS(ob3d_rd_u8s, uint8_t, 1u, get_u8)
OB3D_READ_INTS(ob3d_rd_i8s, int8_t, 1u, get_i8)
OB3D_READ_INTS(ob3d_rd_u16s, uint16_t, 2u, be16)
OB3D_READ_INTS(ob3d_rd_i16s, int16_t, 2u, get_i16)
OB3D_READ_INTS(ob3d_rd_u32s, uint32_t, 4u, be32)
OB3D_READ_INTS(ob3d_rd_i32s, int32_t, 4u, get_i32)

int ob3d_rd_text(ob3d_reader *r, uint32_t n, ob3d_text *out, const char *path) {
    uint8_t *p;
    if ((uint64_t)n > (uint64_t)(r->limit - r->pos)) {
        return ob3d_m_text_too_large(r->err, r->pos, path, n, (uint64_t)(r->limit - r->pos));
    }
    if ((uint64_t)n > (uint64_t)(r->end - r->pos)) return ob3d_rd_short(r, n, path);
    p = (uint8_t *)alloc_packed(r, n, 1, path);
    if (p == NULL) return -1;
    if (n) memcpy(p, r->buf + r->pos, n);
    r->pos += n;
    out->len = n;
    out->bytes = p;
    return 0;
}

int ob3d_check_lines(ob3d_reader *r, const ob3d_text *text, uint32_t declared, size_t offset, const char *path) {
    uint32_t lines = 0, i;
    if (text->len > 0 && text->bytes[text->len - 1] != '\n') {
        return ob3d_m_lines_no_newline(r->err, offset, path);
    }
    for (i = 0; i < text->len; i++) lines += text->bytes[i] == '\n';
    if (lines != declared) {
        return ob3d_m_lines_count(r->err, offset, path, declared, lines);
    }
    return 0;
}

int ob3d_rd_floats(ob3d_reader *r, ob3d_encoding enc, uint32_t n, ob3d_float *out, const char *path) {
    uint32_t i;
    size_t size = 0;
    switch (enc) {
    case OB3D_ENC_IEEE_SINGLE:
    case OB3D_ENC_UINT32:
        size = 4;
        break;
    case OB3D_ENC_IEEE_DOUBLE:
        size = 8;
        break;
    case OB3D_ENC_M68K_EXTENDED:
        size = 12;
        break;
    case OB3D_ENC_UINT8:
        size = 1;
        break;
    case OB3D_ENC_UINT16:
        size = 2;
        break;
    case OB3D_ENC_CHARSTRING:
        size = 0;
        break;
    }
    if (size != 0) {
        const uint8_t *p;
        if ((uint64_t)n * size > (uint64_t)(r->end - r->pos)) return ob3d_rd_short(r, (size_t)n * size, path);
        p = r->buf + r->pos;
        /* one switch per array, not per element: this is the hot loop of mesh files */
        switch (enc) {
        case OB3D_ENC_IEEE_SINGLE:
        case OB3D_ENC_UINT32:
            for (i = 0; i < n; i++, p += 4) {
                out[i].v.bits = be32(p);
                out[i].aux = 0;
                out[i].encoding = (uint8_t)enc;
            }
            break;
        case OB3D_ENC_IEEE_DOUBLE:
            for (i = 0; i < n; i++, p += 8) {
                out[i].v.bits = be64(p);
                out[i].aux = 0;
                out[i].encoding = (uint8_t)enc;
            }
            break;
        case OB3D_ENC_M68K_EXTENDED:
            for (i = 0; i < n; i++, p += 12) {
                out[i].aux = be32(p);
                out[i].v.bits = be64(p + 4);
                out[i].encoding = (uint8_t)enc;
            }
            break;
        case OB3D_ENC_UINT8:
            for (i = 0; i < n; i++, p += 1) {
                out[i].v.bits = p[0];
                out[i].aux = 0;
                out[i].encoding = (uint8_t)enc;
            }
            break;
        case OB3D_ENC_UINT16:
            for (i = 0; i < n; i++, p += 2) {
                out[i].v.bits = be16(p);
                out[i].aux = 0;
                out[i].encoding = (uint8_t)enc;
            }
            break;
        case OB3D_ENC_CHARSTRING:
            break;
        }
        r->pos += (size_t)n * size;
        return 0;
    }
    for (i = 0; i < n; i++) {
        uint16_t len = 0;
        ob3d_text t;
        if (ob3d_rd_u16(r, &len, path) != 0) return -1;
        if (ob3d_rd_text(r, len, &t, path) != 0) return -1;
        out[i].encoding = OB3D_ENC_CHARSTRING;
        out[i].aux = t.len;
        out[i].v.text = t.bytes;
    }
    return 0;
}

int ob3d_rd_float_array(ob3d_reader *r, ob3d_encoding enc, uint32_t n, ob3d_float **out, const char *path) {
    ob3d_float *p = (ob3d_float *)alloc_array(r, n, sizeof(ob3d_float), path);
    if (p == NULL) return -1;
    *out = p;
    return ob3d_rd_floats(r, enc, n, p, path);
}

/* ------------------------------------------------------------ views */

int ob3d_vw_text(ob3d_reader *r, uint32_t n, ob3d_text *out, const char *path) {
    if ((uint64_t)n > (uint64_t)(r->limit - r->pos)) {
        return ob3d_m_text_too_large(r->err, r->pos, path, n, (uint64_t)(r->limit - r->pos));
    }
    if ((uint64_t)n > (uint64_t)(r->end - r->pos)) return ob3d_rd_short(r, n, path);
    out->len = n;
    out->bytes = r->buf + r->pos;
    r->pos += n;
    return 0;
}

/* A CHARSTRING at p (its length, then its text). */
static ob3d_float charstring_at(const uint8_t *p) {
    ob3d_float f;
    f.encoding = OB3D_ENC_CHARSTRING;
    f.aux = be16(p);
    f.v.text = p + 2;
    return f;
}

/* n CHARSTRINGs, each its length and its text, as ob3d_rd_floats checks
 * them; into out when it is not NULL. */
int ob3d_vw_charstrings(ob3d_reader *r, uint32_t n, ob3d_float *out, const char *path) {
    uint32_t i;
    for (i = 0; i < n; i++) {
        uint16_t len = 0;
        ob3d_text t;
        size_t at = r->pos;
        if (ob3d_rd_u16(r, &len, path) != 0) return -1;
        if (ob3d_vw_text(r, len, &t, path) != 0) return -1;
        if (out != NULL) out[i] = charstring_at(r->buf + at);
    }
    return 0;
}

ob3d_float ob3d_floats_next(const ob3d_floats_view *a, const uint8_t **cursor) {
    const uint8_t *p = *cursor;
    ob3d_encoding enc = (ob3d_encoding)a->encoding;
    if (enc == OB3D_ENC_CHARSTRING) {
        *cursor = p + 2 + be16(p);
        return charstring_at(p);
    }
    *cursor = p + ob3d_enc_size(enc);
    return ob3d_fixed_float(enc, p);
}

ob3d_float ob3d_floats_get(const ob3d_floats_view *a, uint32_t i) {
    ob3d_encoding enc = (ob3d_encoding)a->encoding;
    const uint8_t *p = a->at;
    if (enc != OB3D_ENC_CHARSTRING) return ob3d_fixed_float(enc, p + (size_t)i * ob3d_enc_size(enc));
    while (i-- > 0) p += 2 + be16(p);
    return charstring_at(p);
}

uint8_t ob3d_array_u8(const ob3d_array_view *a, uint32_t i) { return a->at[i]; }
int8_t ob3d_array_i8(const ob3d_array_view *a, uint32_t i) { return (int8_t)(a->at[i] ^ 0x80u) ^ (int8_t)INT8_MIN; }
uint16_t ob3d_array_u16(const ob3d_array_view *a, uint32_t i) { return be16(a->at + (size_t)i * 2u); }
int16_t ob3d_array_i16(const ob3d_array_view *a, uint32_t i) { return get_i16(a->at + (size_t)i * 2u); }
uint32_t ob3d_array_u32(const ob3d_array_view *a, uint32_t i) { return be32(a->at + (size_t)i * 4u); }
int32_t ob3d_array_i32(const ob3d_array_view *a, uint32_t i) { return get_i32(a->at + (size_t)i * 4u); }

/* ------------------------------------------------------------ streaming I/O */

typedef struct memory_source {
    const uint8_t *data;
    size_t len;
} memory_source;

static size_t memory_read_at(void *ctx, uint64_t offset, uint8_t *buf, size_t n) {
    const memory_source *m = (const memory_source *)ctx;
    if (offset >= m->len) return 0;
    if (n > m->len - (size_t)offset) n = m->len - (size_t)offset;
    memcpy(buf, m->data + offset, n);
    return n;
}

int ob3d_source_memory(const uint8_t *data, size_t len, ob3d_source *out, ob3d_error *err) {
    memory_source *m = (memory_source *)malloc(sizeof *m);
    if (m == NULL) return ob3d_fail(err, OB3D_ERR_TOO_LARGE, 0, "/container", "out of memory");
    m->data = data;
    m->len = len;
    out->ctx = m;
    out->read_at = memory_read_at;
    out->size = len;
    out->close = free;
    return 0;
}

typedef struct file_source {
    FILE *f;
    int owned; /* the spool of a stream that could not seek */
} file_source;

static size_t file_read_at(void *ctx, uint64_t offset, uint8_t *buf, size_t n) {
    file_source *fs = (file_source *)ctx;
    /* fseek takes a long: sources beyond LONG_MAX bytes are out of reach of standard C */
    if (offset > (uint64_t)0x7FFFFFFF && sizeof(long) < 8) return 0;
    if (fseek(fs->f, (long)offset, SEEK_SET) != 0) return 0;
    return fread(buf, 1, n, fs->f);
}

static void file_close(void *ctx) {
    file_source *fs = (file_source *)ctx;
    if (fs->owned) fclose(fs->f);
    free(fs);
}

int ob3d_source_file(FILE *f, ob3d_source *out, ob3d_error *err) {
    file_source *fs = (file_source *)malloc(sizeof *fs);
    long size;
    if (fs == NULL) return ob3d_fail(err, OB3D_ERR_TOO_LARGE, 0, "/container", "out of memory");
    fs->f = f;
    fs->owned = 0;
    if (fseek(f, 0, SEEK_END) != 0 || (size = ftell(f)) < 0) {
        /* a pipe: spool it, so that the chunk walk (R27) can come back */
        uint8_t chunk[65536];
        size_t got;
        FILE *spool = tmpfile();
        if (spool == NULL) {
            free(fs);
            return ob3d_m_spool_unseekable(err, 0, "/container");
        }
        while ((got = fread(chunk, 1, sizeof chunk, f)) > 0) {
            if (fwrite(chunk, 1, got, spool) != got) {
                fclose(spool);
                free(fs);
                return ob3d_m_spool_unseekable(err, 0, "/container");
            }
        }
        fs->f = spool;
        fs->owned = 1;
        if (fseek(spool, 0, SEEK_END) != 0 || (size = ftell(spool)) < 0) {
            file_close(fs);
            return ob3d_m_spool_unseekable(err, 0, "/container");
        }
    }
    out->ctx = fs;
    out->read_at = file_read_at;
    out->size = (uint64_t)size;
    out->close = file_close;
    return 0;
}

void ob3d_source_close(ob3d_source *src) {
    if (src->close != NULL && src->ctx != NULL) src->close(src->ctx);
    src->ctx = NULL;
}

int ob3d_window_load(ob3d_window *w, uint64_t at, size_t n, ob3d_error *err) {
    size_t keep = 0;
    if (at >= w->base && at - w->base <= w->len && w->len - (size_t)(at - w->base) >= n && w->buf != NULL) {
        if (at != w->base) { /* already held: just move the start */
            keep = w->len - (size_t)(at - w->base);
            memmove(w->buf, w->buf + (at - w->base), keep);
            w->base = at;
            w->len = keep;
        }
        return 0;
    }
    if (n > w->cap || w->buf == NULL) {
        size_t cap = w->cap ? w->cap : 65536;
        uint8_t *grown;
        while (cap < n) cap = cap > SIZE_MAX / 2 ? n : cap * 2;
        grown = (uint8_t *)realloc(w->buf, cap);
        if (grown == NULL) return ob3d_fail(err, OB3D_ERR_TOO_LARGE, at, "/container", "out of memory");
        w->buf = grown;
        w->cap = cap;
    }
    if (at >= w->base && at - w->base < w->len) { /* keep the overlap, read the rest */
        keep = w->len - (size_t)(at - w->base);
        memmove(w->buf, w->buf + (at - w->base), keep);
    }
    if (w->src->read_at(w->src->ctx, at + keep, w->buf + keep, n - keep) != n - keep) {
        w->len = 0;
        return ob3d_m_source_failed(err, at + keep, "/container");
    }
    w->base = at;
    w->len = n;
    return 0;
}

void ob3d_window_free(ob3d_window *w) {
    free(w->buf);
    w->buf = NULL;
    w->cap = w->len = 0;
}

static int file_write(void *ctx, const uint8_t *data, size_t n) {
    return fwrite(data, 1, n, (FILE *)ctx) == n ? 0 : -1;
}

static int file_write_at(void *ctx, uint64_t offset, const uint8_t *data, size_t n) {
    FILE *f = (FILE *)ctx;
    long back = ftell(f);
    if (back < 0 || (offset > (uint64_t)0x7FFFFFFF && sizeof(long) < 8)) return -1;
    if (fseek(f, (long)offset, SEEK_SET) != 0) return -1;
    if (fwrite(data, 1, n, f) != n) return -1;
    return fseek(f, back, SEEK_SET);
}

void ob3d_sink_file(FILE *f, ob3d_sink *out) {
    long at = ftell(f);
    out->ctx = f;
    out->origin = at >= 0 ? (uint64_t)at : 0;
    out->write = file_write;
    /* a pipe or terminal cannot seek: its sizes must be declared beforehand */
    out->write_at = at >= 0 && fseek(f, at, SEEK_SET) == 0 ? file_write_at : NULL;
}

static int buf_write(void *ctx, const uint8_t *data, size_t n) {
    ob3d_buf *b = (ob3d_buf *)ctx;
    ob3d_buf_put(b, data, n);
    return b->failed ? -1 : 0;
}

static int buf_write_at(void *ctx, uint64_t offset, const uint8_t *data, size_t n) {
    ob3d_buf *b = (ob3d_buf *)ctx;
    if (offset > b->len || b->len - (size_t)offset < n) return -1;
    memcpy(b->data + offset, data, n);
    return 0;
}

void ob3d_sink_buf(ob3d_buf *b, ob3d_sink *out) {
    out->ctx = b;
    out->origin = b->len;
    out->write = buf_write;
    out->write_at = buf_write_at;
}

/* ------------------------------------------------------------ writing */

void ob3d_buf_reserve(ob3d_buf *b, size_t extra) {
    size_t cap;
    uint8_t *p;
    if (b->failed || b->cap - b->len >= extra) return;
    if (extra > SIZE_MAX - b->len) {
        b->failed = 1;
        return;
    }
    cap = b->cap ? b->cap : 256;
    while (cap - b->len < extra) {
        if (cap > SIZE_MAX / 2) {
            cap = b->len + extra;
            break;
        }
        cap *= 2;
    }
    p = (uint8_t *)realloc(b->data, cap);
    if (p == NULL) {
        b->failed = 1;
        return;
    }
    b->data = p;
    b->cap = cap;
}

void ob3d_buf_put(ob3d_buf *b, const void *data, size_t n) {
    ob3d_buf_reserve(b, n);
    if (b->failed || n == 0) return;
    memcpy(b->data + b->len, data, n);
    b->len += n;
}

void ob3d_buf_u8(ob3d_buf *b, uint8_t v) { ob3d_buf_put(b, &v, 1); }

void ob3d_buf_u16(ob3d_buf *b, uint16_t v) {
    uint8_t p[2];
    p[0] = (uint8_t)(v >> 8);
    p[1] = (uint8_t)v;
    ob3d_buf_put(b, p, 2);
}

void ob3d_buf_u32(ob3d_buf *b, uint32_t v) {
    uint8_t p[4];
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
    ob3d_buf_put(b, p, 4);
}

void ob3d_buf_str(ob3d_buf *b, const char *s) { ob3d_buf_put(b, s, strlen(s)); }

void ob3d_buf_patch_u32(ob3d_buf *b, size_t at, uint32_t v) {
    if (b->failed || at + 4 > b->len) return;
    b->data[at] = (uint8_t)(v >> 24);
    b->data[at + 1] = (uint8_t)(v >> 16);
    b->data[at + 2] = (uint8_t)(v >> 8);
    b->data[at + 3] = (uint8_t)v;
}

void ob3d_buf_free(ob3d_buf *b) {
    free(b->data);
    b->data = NULL;
    b->len = b->cap = 0;
}

static const char *encoding_name(ob3d_encoding e) {
    switch (e) {
    case OB3D_ENC_IEEE_SINGLE:
        return "ieee-single";
    case OB3D_ENC_IEEE_DOUBLE:
        return "ieee-double";
    case OB3D_ENC_M68K_EXTENDED:
        return "m68k-extended";
    case OB3D_ENC_CHARSTRING:
        return "charstring";
    case OB3D_ENC_UINT8:
        return "uint8";
    case OB3D_ENC_UINT16:
        return "uint16";
    case OB3D_ENC_UINT32:
        return "uint32";
    }
    return "unknown";
}

int ob3d_wr_floats(ob3d_buf *b, ob3d_encoding enc, const ob3d_float *values, uint32_t n, ob3d_error *err,
                   const char *field) {
    uint32_t i;
    for (i = 0; i < n; i++) {
        const ob3d_float *f = &values[i];
        if (f->encoding != (uint8_t)enc) {
            return ob3d_m_model_float_variant(err, field, encoding_name((ob3d_encoding)f->encoding), encoding_name(enc));
        }
        switch (enc) {
        case OB3D_ENC_IEEE_SINGLE:
            if (f->v.bits > 0xFFFFFFFFull) return ob3d_m_model_float_range(err, field, encoding_name(enc));
            ob3d_buf_u32(b, (uint32_t)f->v.bits);
            break;
        case OB3D_ENC_IEEE_DOUBLE:
            ob3d_buf_u32(b, (uint32_t)(f->v.bits >> 32));
            ob3d_buf_u32(b, (uint32_t)f->v.bits);
            break;
        case OB3D_ENC_M68K_EXTENDED:
            ob3d_buf_u32(b, f->aux);
            ob3d_buf_u32(b, (uint32_t)(f->v.bits >> 32));
            ob3d_buf_u32(b, (uint32_t)f->v.bits);
            break;
        case OB3D_ENC_CHARSTRING:
            if (f->aux > 0xFFFFu) return ob3d_m_model_charstring_long(err, field);
            ob3d_buf_u16(b, (uint16_t)f->aux);
            ob3d_buf_put(b, f->v.text, f->aux);
            break;
        case OB3D_ENC_UINT8:
            if (f->v.bits > 0xFFu) return ob3d_m_model_float_range(err, field, encoding_name(enc));
            ob3d_buf_u8(b, (uint8_t)f->v.bits);
            break;
        case OB3D_ENC_UINT16:
            if (f->v.bits > 0xFFFFu) return ob3d_m_model_float_range(err, field, encoding_name(enc));
            ob3d_buf_u16(b, (uint16_t)f->v.bits);
            break;
        case OB3D_ENC_UINT32:
            if (f->v.bits > 0xFFFFFFFFull) return ob3d_m_model_float_range(err, field, encoding_name(enc));
            ob3d_buf_u32(b, (uint32_t)f->v.bits);
            break;
        }
    }
    return 0;
}

int64_t ob3d_line_count(const ob3d_text *text) {
    int64_t lines = 0;
    uint32_t i;
    if (text->len > 0 && text->bytes[text->len - 1] != '\n') return -1;
    for (i = 0; i < text->len; i++) lines += text->bytes[i] == '\n';
    return lines;
}

/* ------------------------------------------------------------ OB3D-JSON writing */

static const char HEX[] = "0123456789abcdef";

void ob3d_json_string(ob3d_buf *b, const uint8_t *s, size_t len) {
    size_t i;
    ob3d_buf_reserve(b, len + 2);
    ob3d_buf_u8(b, '"');
    for (i = 0; i < len; i++) {
        uint8_t c = s[i];
        if (c == '"') {
            ob3d_buf_put(b, "\\\"", 2);
        } else if (c == '\\') {
            ob3d_buf_put(b, "\\\\", 2);
        } else if (c == '\n') {
            ob3d_buf_put(b, "\\n", 2);
        } else if (c < 0x20 || c >= 0x7F) {
            char esc[6];
            esc[0] = '\\';
            esc[1] = 'u';
            esc[2] = '0';
            esc[3] = '0';
            esc[4] = HEX[c >> 4];
            esc[5] = HEX[c & 15];
            ob3d_buf_put(b, esc, 6);
        } else {
            ob3d_buf_u8(b, c);
        }
    }
    ob3d_buf_u8(b, '"');
}

static void put_hex(ob3d_buf *b, uint64_t v, int digits) {
    char tmp[16];
    int i;
    for (i = digits - 1; i >= 0; i--) {
        tmp[i] = HEX[v & 15u];
        v >>= 4;
    }
    ob3d_buf_put(b, tmp, (size_t)digits);
}

void ob3d_json_uint(ob3d_buf *b, uint64_t v) {
    char tmp[24];
    int i = 23;
    tmp[i] = '\0';
    do {
        tmp[--i] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v != 0);
    ob3d_buf_put(b, tmp + i, (size_t)(23 - i));
}

void ob3d_json_int(ob3d_buf *b, int64_t v) {
    if (v < 0) {
        ob3d_buf_u8(b, '-');
        ob3d_json_uint(b, (uint64_t)(-(v + 1)) + 1u);
    } else {
        ob3d_json_uint(b, (uint64_t)v);
    }
}

void ob3d_json_float(ob3d_buf *b, const ob3d_float *f) {
    switch ((ob3d_encoding)f->encoding) {
    case OB3D_ENC_IEEE_SINGLE:
        ob3d_buf_u8(b, '"');
        put_hex(b, f->v.bits, 8);
        ob3d_buf_u8(b, '"');
        return;
    case OB3D_ENC_IEEE_DOUBLE:
        ob3d_buf_u8(b, '"');
        put_hex(b, f->v.bits, 16);
        ob3d_buf_u8(b, '"');
        return;
    case OB3D_ENC_M68K_EXTENDED:
        ob3d_buf_u8(b, '"');
        put_hex(b, f->aux, 8);
        put_hex(b, f->v.bits, 16);
        ob3d_buf_u8(b, '"');
        return;
    case OB3D_ENC_CHARSTRING:
        ob3d_json_string(b, f->v.text, f->aux);
        return;
    case OB3D_ENC_UINT8:
    case OB3D_ENC_UINT16:
    case OB3D_ENC_UINT32:
        ob3d_json_uint(b, f->v.bits);
        return;
    }
}

void ob3d_json_hex(ob3d_buf *b, const uint8_t *bytes, size_t len) {
    size_t i;
    ob3d_buf_reserve(b, 2 * len + 2);
    ob3d_buf_u8(b, '"');
    for (i = 0; i < len; i++) {
        char pair[2];
        pair[0] = HEX[bytes[i] >> 4];
        pair[1] = HEX[bytes[i] & 15];
        ob3d_buf_put(b, pair, 2);
    }
    ob3d_buf_u8(b, '"');
}

/* ------------------------------------------------------------ JSON reading */

#define OB3D_JSON_MAX_DEPTH 64

typedef struct json_parser {
    const uint8_t *s;
    size_t len;
    size_t pos;
    ob3d_arena *arena;
    ob3d_error *err;
} json_parser;

/* One reader behaviour for every codec (docs/ob3d-json.md, "Reading"): the
 * first problem met left to right, at a byte offset, in the same words. */
static int json_fail_at(json_parser *p, const char *what, size_t at) {
    ob3d_m_json_syntax(p->err, NULL, what, at);
    return -1;
}

static int json_fail(json_parser *p, const char *what) { return json_fail_at(p, what, p->pos); }

/* Where a token is due: the end of the text is OB3D_P_UNEXPECTED_END, anything else `what`. */
static int json_fail_due(json_parser *p, const char *what) {
    return json_fail(p, p->pos >= p->len ? OB3D_P_UNEXPECTED_END : what);
}

static void json_ws(json_parser *p) {
    while (p->pos < p->len && (p->s[p->pos] == ' ' || p->s[p->pos] == '\t' || p->s[p->pos] == '\n' ||
                               p->s[p->pos] == '\r'))
        p->pos++;
}

static int hexval(uint8_t c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

/* A string's ISO-8859-1 bytes: escapes and UTF-8 decoded, code points above U+00FF refused. */
static int json_string_value(json_parser *p, ob3d_json *out) {
    size_t start = ++p->pos, end = start, n = 0;
    uint8_t *buf;
    /* the decoded text is never longer than its source up to the closing quote */
    while (end < p->len && p->s[end] != '"') end += p->s[end] == '\\' ? 2u : 1u;
    buf = (uint8_t *)ob3d_arena_alloc(p->arena, (end < p->len ? end : p->len) - start + 1);
    if (buf == NULL) return json_fail(p, "out of memory");
    for (;;) {
        uint8_t c;
        uint32_t cp;
        if (p->pos >= p->len) return json_fail(p, OB3D_P_UNTERMINATED_STRING);
        c = p->s[p->pos];
        if (c == '"') break;
        if (c == '\\') {
            size_t at = p->pos;
            if (at + 1 >= p->len) return json_fail_at(p, OB3D_P_UNTERMINATED_STRING, p->len);
            switch (p->s[at + 1]) {
            case '"': cp = '"'; break;
            case '\\': cp = '\\'; break;
            case '/': cp = '/'; break;
            case 'b': cp = 8; break;
            case 'f': cp = 12; break;
            case 'n': cp = 10; break;
            case 'r': cp = 13; break;
            case 't': cp = 9; break;
            case 'u': {
                size_t k;
                cp = 0;
                for (k = 0; k < 4 && at + 2 + k < p->len; k++) {
                    int h = hexval(p->s[at + 2 + k]);
                    if (h < 0) return json_fail_at(p, OB3D_P_BAD_U_ESCAPE, at);
                    cp = cp * 16u + (uint32_t)h;
                }
                if (k < 4) return json_fail_at(p, OB3D_P_UNTERMINATED_STRING, p->len);
                if (cp > 0xFF) return json_fail_at(p, OB3D_P_OUTSIDE_LATIN1, at);
                p->pos += 4;
                break;
            }
            default:
                return json_fail_at(p, OB3D_P_BAD_ESCAPE, at);
            }
            p->pos += 2;
        } else if (c < 0x20) {
            return json_fail(p, OB3D_P_CONTROL_CHARACTER);
        } else if (c < 0x80) {
            cp = c;
            p->pos++;
        } else if (c == 0xC2 || c == 0xC3) {
            if (p->pos + 1 >= p->len || (p->s[p->pos + 1] & 0xC0) != 0x80) return json_fail(p, OB3D_P_BAD_UTF8);
            cp = ((uint32_t)(c & 0x1F) << 6) | (uint32_t)(p->s[p->pos + 1] & 0x3F);
            p->pos += 2;
        } else if (c >= 0xC4 && c <= 0xF4) {
            return json_fail(p, OB3D_P_OUTSIDE_LATIN1);
        } else {
            return json_fail(p, OB3D_P_BAD_UTF8);
        }
        buf[n++] = (uint8_t)cp;
    }
    p->pos++;
    buf[n] = '\0';
    out->type = OB3D_JSON_STRING;
    out->n = (uint32_t)n;
    out->v.s = buf;
    return 0;
}

/* Keys of one object, for finding a repeated one in O(n log n). */
typedef struct json_key_ref {
    const ob3d_json *key;
    size_t index;
} json_key_ref;

static int key_order(const void *a, const void *b) {
    const json_key_ref *x = (const json_key_ref *)a, *y = (const json_key_ref *)b;
    size_t n = x->key->n < y->key->n ? x->key->n : y->key->n;
    int c = n ? memcmp(x->key->v.s, y->key->v.s, n) : 0;
    if (c != 0) return c;
    if (x->key->n != y->key->n) return x->key->n < y->key->n ? -1 : 1;
    return x->index < y->index ? -1 : x->index > y->index ? 1 : 0;
}

/* The position of the earliest key that repeats an earlier one, or (size_t)-1. */
static int first_repeated_key(const ob3d_json *items, const size_t *key_pos, size_t pairs, size_t *at) {
    json_key_ref *refs;
    size_t i, best = (size_t)-1;
    *at = (size_t)-1;
    if (pairs < 2) return 0;
    refs = (json_key_ref *)malloc(pairs * sizeof *refs);
    if (refs == NULL) return -1;
    for (i = 0; i < pairs; i++) {
        refs[i].key = &items[2 * i];
        refs[i].index = i;
    }
    qsort(refs, pairs, sizeof *refs, key_order);
    for (i = 1; i < pairs; i++) {
        const ob3d_json *a = refs[i - 1].key, *b = refs[i].key;
        if (a->n == b->n && (a->n == 0 || memcmp(a->v.s, b->v.s, a->n) == 0) && refs[i].index < best)
            best = refs[i].index;
    }
    free(refs);
    if (best != (size_t)-1) *at = key_pos[best];
    return 0;
}

static int json_value(json_parser *p, ob3d_json *out, int depth);

static int json_items(json_parser *p, ob3d_json *out, int depth, int object) {
    ob3d_json *items = NULL, *grown;
    size_t *key_pos = NULL, *grown_pos;
    size_t n = 0, cap = 0, dup;
    uint8_t close = object ? '}' : ']';
    p->pos++;
    json_ws(p);
    if (p->pos < p->len && p->s[p->pos] == close) {
        p->pos++;
    } else {
        for (;;) {
            size_t want = object ? 2 : 1;
            if (n + want > cap) {
                cap = cap ? cap * 2 : 8;
                grown = (ob3d_json *)realloc(items, cap * sizeof(ob3d_json));
                if (grown != NULL) items = grown;
                grown_pos = object ? (size_t *)realloc(key_pos, cap / 2 * sizeof(size_t)) : key_pos;
                if (grown_pos != NULL) key_pos = grown_pos;
                if (grown == NULL || (object && grown_pos == NULL)) goto nomem;
            }
            json_ws(p);
            if (object) {
                if (p->pos >= p->len || p->s[p->pos] != '"') {
                    json_fail_due(p, OB3D_P_KEY_NOT_STRING);
                    goto fail;
                }
                key_pos[n / 2] = p->pos;
                if (json_string_value(p, &items[n]) != 0) goto fail;
                json_ws(p);
                if (p->pos >= p->len || p->s[p->pos] != ':') {
                    json_fail_due(p, OB3D_P_MISSING_COLON);
                    goto fail;
                }
                p->pos++;
                n++;
            }
            if (json_value(p, &items[n], depth) != 0) goto fail;
            n++;
            json_ws(p);
            if (p->pos < p->len && p->s[p->pos] == ',') {
                p->pos++;
                continue;
            }
            if (p->pos < p->len && p->s[p->pos] == close) {
                p->pos++;
                break;
            }
            json_fail_due(p, object ? OB3D_P_MISSING_COMMA_OBJECT : OB3D_P_MISSING_COMMA_ARRAY);
            goto fail;
        }
    }
    if (object) {
        if (first_repeated_key(items, key_pos, n / 2, &dup) != 0) goto nomem;
        if (dup != (size_t)-1) {
            json_fail_at(p, OB3D_P_DUPLICATE_KEY, dup);
            goto fail;
        }
    }
    out->type = (uint8_t)(object ? OB3D_JSON_OBJECT : OB3D_JSON_ARRAY);
    out->n = (uint32_t)(object ? n / 2 : n);
    out->v.items = (ob3d_json *)ob3d_arena_array(p->arena, n ? n : 1, sizeof(ob3d_json));
    if (out->v.items == NULL) goto nomem;
    if (n) memcpy(out->v.items, items, n * sizeof(ob3d_json));
    free(items);
    free(key_pos);
    return 0;
nomem:
    json_fail(p, "out of memory");
fail:
    free(items);
    free(key_pos);
    return -1;
}

static int json_number(json_parser *p, ob3d_json *out) {
    size_t start = p->pos, first;
    uint64_t v = 0;
    int too_big = 0;
    if (p->s[p->pos] == '-') p->pos++;
    first = p->pos;
    while (p->pos < p->len && p->s[p->pos] >= '0' && p->s[p->pos] <= '9') {
        uint64_t d = (uint64_t)(p->s[p->pos] - '0');
        if (v > (UINT64_C(9223372036854775807) - d) / 10u) too_big = 1;
        else v = v * 10u + d;
        p->pos++;
    }
    if (p->pos == first) return json_fail_at(p, OB3D_P_BAD_NUMBER, start);
    if (p->s[first] == '0' && p->pos - first > 1) return json_fail_at(p, OB3D_P_LEADING_ZERO, start);
    if (p->pos < p->len && (p->s[p->pos] == '.' || p->s[p->pos] == 'e' || p->s[p->pos] == 'E')) {
        return json_fail_at(p, OB3D_P_NON_INTEGER, start);
    }
    if (too_big) return json_fail_at(p, OB3D_P_INTEGER_RANGE, start);
    out->type = OB3D_JSON_INT;
    out->n = 0;
    out->v.i = first > start ? -(int64_t)v : (int64_t)v;
    return 0;
}

static int json_value(json_parser *p, ob3d_json *out, int depth) {
    uint8_t c;
    json_ws(p);
    if (p->pos >= p->len) return json_fail(p, OB3D_P_UNEXPECTED_END);
    c = p->s[p->pos];
    if (c == '{' || c == '[') {
        if (depth >= OB3D_JSON_MAX_DEPTH) return json_fail(p, OB3D_P_NESTING_TOO_DEEP);
        return json_items(p, out, depth + 1, c == '{');
    }
    if (c == '"') return json_string_value(p, out);
    if (c == '-' || (c >= '0' && c <= '9')) return json_number(p, out);
    if (p->len - p->pos >= 4 && memcmp(p->s + p->pos, "true", 4) == 0) {
        p->pos += 4;
        out->type = OB3D_JSON_BOOL;
        out->v.i = 1;
        return 0;
    }
    if (p->len - p->pos >= 5 && memcmp(p->s + p->pos, "false", 5) == 0) {
        p->pos += 5;
        out->type = OB3D_JSON_BOOL;
        out->v.i = 0;
        return 0;
    }
    if (p->len - p->pos >= 4 && memcmp(p->s + p->pos, "null", 4) == 0) {
        p->pos += 4;
        out->type = OB3D_JSON_NULL;
        return 0;
    }
    return json_fail(p, OB3D_P_UNEXPECTED_CHARACTER);
}

int ob3d_json_parse(const uint8_t *text, size_t len, ob3d_arena *arena, ob3d_json **out, ob3d_error *err) {
    json_parser p;
    ob3d_json *root = (ob3d_json *)ob3d_arena_alloc(arena, sizeof(ob3d_json));
    if (root == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    p.s = text;
    p.len = len;
    p.pos = 0;
    p.arena = arena;
    p.err = err;
    if (json_value(&p, root, 0) != 0) return -1;
    json_ws(&p);
    if (p.pos != len) return json_fail(&p, OB3D_P_TEXT_AFTER);
    *out = root;
    return 0;
}

const ob3d_json *ob3d_json_get(const ob3d_json *obj, const char *key) {
    uint32_t i;
    size_t klen = strlen(key);
    if (obj == NULL || obj->type != OB3D_JSON_OBJECT) return NULL;
    for (i = 0; i < obj->n; i++) {
        const ob3d_json *k = &obj->v.items[2 * (size_t)i];
        if (k->n == klen && memcmp(k->v.s, key, klen) == 0) return &obj->v.items[2 * (size_t)i + 1];
    }
    return NULL;
}

int ob3d_json_expect_keys(const ob3d_json *obj, const char *const *keys, size_t n, ob3d_error *err) {
    size_t i;
    if (obj == NULL || obj->type != OB3D_JSON_OBJECT) return ob3d_m_json_expected_object(err, NULL);
    for (i = 0; i < n; i++) {
        if (ob3d_json_get(obj, keys[i]) == NULL) return ob3d_m_json_missing_key(err, NULL, keys[i]);
    }
    if (obj->n != n) return ob3d_m_json_unexpected_keys(err, NULL);
    return 0;
}

int ob3d_json_to_int(const ob3d_json *v, int64_t lo, int64_t hi, int64_t *out, ob3d_error *err, const char *field) {
    if (v == NULL || v->type != OB3D_JSON_INT || v->v.i < lo || v->v.i > hi) {
        return ob3d_m_json_expected_int(err, field, lo, hi);
    }
    *out = v->v.i;
    return 0;
}

int ob3d_json_to_text(const ob3d_json *v, ob3d_text *out, ob3d_error *err, const char *field) {
    if (v == NULL || v->type != OB3D_JSON_STRING) return ob3d_m_json_expected_string(err, field);
    out->len = v->n;
    out->bytes = v->v.s;
    return 0;
}

int ob3d_json_to_list(const ob3d_json *v, uint32_t fixed, ob3d_error *err, const char *field) {
    if (v == NULL || v->type != OB3D_JSON_ARRAY) return ob3d_m_json_expected_list(err, field);
    if (fixed != 0 && v->n != fixed) {
        return ob3d_m_model_size_rule(err, field, v->n, fixed);
    }
    return 0;
}

static int hex_token(const ob3d_json *v, size_t digits, uint64_t *hi, uint64_t *lo) {
    size_t i;
    if (v->type != OB3D_JSON_STRING || v->n != digits) return -1;
    *hi = *lo = 0;
    for (i = 0; i < digits; i++) {
        uint8_t c = v->v.s[i];
        int h = (c >= '0' && c <= '9') ? c - '0' : (c >= 'a' && c <= 'f') ? c - 'a' + 10 : -1;
        if (h < 0) return -1;
        *hi = (*hi << 4) | (*lo >> 60);
        *lo = (*lo << 4) | (uint64_t)h;
    }
    return 0;
}

int ob3d_json_to_float(const ob3d_json *v, ob3d_encoding enc, ob3d_float *out, ob3d_error *err, const char *field) {
    uint64_t hi, lo;
    if (v == NULL) return ob3d_fail_model(err, field, "a missing float");
    out->encoding = (uint8_t)enc;
    out->aux = 0;
    switch (enc) {
    case OB3D_ENC_IEEE_SINGLE:
    case OB3D_ENC_IEEE_DOUBLE:
    case OB3D_ENC_M68K_EXTENDED: {
        size_t digits = enc == OB3D_ENC_IEEE_SINGLE ? 8 : enc == OB3D_ENC_IEEE_DOUBLE ? 16 : 24;
        if (hex_token(v, digits, &hi, &lo) != 0) {
            return ob3d_m_json_expected_hex(err, field, digits, encoding_name(enc));
        }
        out->v.bits = lo;
        out->aux = (uint32_t)hi;
        return 0;
    }
    case OB3D_ENC_CHARSTRING:
        if (v->type != OB3D_JSON_STRING) return ob3d_m_json_expected_charstring(err, field);
        out->v.text = v->v.s;
        out->aux = v->n;
        return 0;
    case OB3D_ENC_UINT8:
    case OB3D_ENC_UINT16:
    case OB3D_ENC_UINT32: {
        int64_t max = enc == OB3D_ENC_UINT8 ? 0xFF : enc == OB3D_ENC_UINT16 ? 0xFFFF : 0xFFFFFFFF;
        int64_t n = 0;
        if (ob3d_json_to_int(v, 0, max, &n, err, field) != 0) return -1;
        out->v.bits = (uint64_t)n;
        return 0;
    }
    }
    return ob3d_fail_model(err, field, "an unknown float encoding");
}

int ob3d_json_to_floats(const ob3d_json *v, ob3d_encoding enc, ob3d_arena *arena, uint32_t *n, ob3d_float **out,
                        ob3d_error *err, const char *field) {
    uint32_t i;
    if (ob3d_json_to_list(v, 0, err, field) != 0) return -1;
    *out = (ob3d_float *)ob3d_arena_array(arena, v->n ? v->n : 1, sizeof(ob3d_float));
    if (*out == NULL) return ob3d_fail_model(err, field, "out of memory");
    for (i = 0; i < v->n; i++) {
        if (ob3d_json_to_float(&v->v.items[i], enc, &(*out)[i], err, field) != 0) return -1;
    }
    *n = v->n;
    return 0;
}

/* ------------------------------------------------------------ PREF lines */

static int is_blank(uint8_t c) { return c == ' ' || c == '\t'; }

static uint8_t upper(uint8_t c) { return (uint8_t)((c >= 'a' && c <= 'z') ? c - 32 : c); }

int ob3d_pref_lookup(const ob3d_text *text, const char *name, const uint8_t **value, size_t *value_len,
                     size_t *line_offset) {
    size_t start = 0, nlen = strlen(name);
    int found = 0;
    while (start <= text->len) {
        size_t end = start, eq, a, b, i;
        while (end < text->len && text->bytes[end] != '\n') end++;
        for (eq = start; eq < end && text->bytes[eq] != '='; eq++) {
        }
        if (eq < end) {
            a = start;
            b = eq;
            while (a < b && is_blank(text->bytes[a])) a++;
            while (b > a && is_blank(text->bytes[b - 1])) b--;
            if (b - a == nlen) {
                for (i = 0; i < nlen && upper(text->bytes[a + i]) == (uint8_t)name[i]; i++) {
                }
                if (i == nlen) {
                    size_t va = eq + 1, vb = end;
                    while (va < vb && is_blank(text->bytes[va])) va++;
                    while (vb > va && is_blank(text->bytes[vb - 1])) vb--;
                    *value = text->bytes + va;
                    *value_len = vb - va;
                    *line_offset = start;
                    found = 1;
                }
            }
        }
        if (end >= text->len) break;
        start = end + 1;
    }
    return found;
}

int ob3d_pref_is(const uint8_t *value, size_t len, const char *keyword) {
    size_t i;
    if (strlen(keyword) != len) return 0;
    for (i = 0; i < len; i++) {
        if (upper(value[i]) != (uint8_t)keyword[i]) return 0;
    }
    return 1;
}

/* Input quoted in a message, the same in every codec: bytes outside 0x20..0x7E
 * as \xNN, cut after 32 bytes, so that a line never outgrows its buffer. */
static void show(const uint8_t *value, size_t len, char *out, size_t size, int to_upper) {
    size_t i, k = 0, shown = len > 32 ? 32 : len;
    if (size == 0) return;
    for (i = 0; i < shown && k + 5 < size; i++) {
        uint8_t c = to_upper ? upper(value[i]) : value[i];
        if (c >= 0x20 && c <= 0x7E) {
            out[k++] = (char)c;
        } else {
            out[k++] = '\\';
            out[k++] = 'x';
            out[k++] = HEX[c >> 4];
            out[k++] = HEX[c & 15];
        }
    }
    if (len > 32 && k + 4 < size) {
        memcpy(out + k, "...", 3);
        k += 3;
    }
    out[k] = '\0';
}

void ob3d_show(const uint8_t *value, size_t len, char *out, size_t size) { show(value, len, out, size, 0); }

void ob3d_pref_show(const uint8_t *value, size_t len, char *out, size_t size) { show(value, len, out, size, 1); }
