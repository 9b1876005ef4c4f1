/* Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
 * Unit tests of the C codec, run by ctest, on small files made from the
 * schema's layouts (generator/ob3dgen/ir/sample.py); the cross-codec tests
 * live in Python. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ob3d.h"
#include "ob3d_rt.h" /* the tests reach into the runtime too */

static int failures = 0, passes = 0;

#define CHECK(cond)                                                                                          \
    do {                                                                                                     \
        if (cond) {                                                                                          \
            passes++;                                                                                        \
        } else {                                                                                             \
            failures++;                                                                                      \
            fprintf(stderr, "%s:%d: CHECK(%s) failed\n", __FILE__, __LINE__, #cond);                         \
        }                                                                                                    \
    } while (0)

/* FORM OB3D, one MACR chunk of one record: each field the simplest value its layout allows */
static const uint8_t sample_file[] = {
    0x46, 0x4f, 0x52, 0x4d, 0x00, 0x00, 0x00, 0x18, 0x4f, 0x42, 0x33, 0x44, 0x4d, 0x41, 0x43, 0x52,
    0x00, 0x00, 0x00, 0x0c, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00};
#define RECORD_LEN 8u

static void test_decode_and_reencode(void) {
    ob3d_doc *doc = NULL;
    ob3d_error err;
    ob3d_buf out = {NULL, 0, 0, 0};
    ob3d_buf json = {NULL, 0, 0, 0};
    ob3d_doc *again = NULL;
    CHECK(ob3d_decode(sample_file, sizeof sample_file, NULL, &doc, &err) == 0);
    if (doc == NULL) return;
    CHECK(doc->count == 1);
    CHECK(doc->chunks[0].kind == OB3D_CHUNK_MACR);
    CHECK(doc->chunks[0].u.macr->count == 1);
    CHECK(ob3d_encode(doc, &out, &err) == 0);
    CHECK(out.len == sizeof sample_file && memcmp(out.data, sample_file, out.len) == 0);
    CHECK(ob3d_to_json(doc, &json) == 0);
    CHECK(ob3d_from_json(json.data, json.len, &again, &err) == 0);
    if (again != NULL) {
        out.len = 0;
        CHECK(ob3d_encode(again, &out, &err) == 0);
        CHECK(out.len == sizeof sample_file && memcmp(out.data, sample_file, out.len) == 0);
        ob3d_doc_free(again);
    }
    ob3d_buf_free(&json);
    ob3d_buf_free(&out);
    ob3d_doc_free(doc);
}

static void test_count_bomb(void) {
    /* a record count of 4294967295 and no bytes for a record of at least 8:
     * too-large, before anything is allocated */
    static const uint8_t bomb[] = {
        0x46, 0x4f, 0x52, 0x4d, 0x00, 0x00, 0x00, 0x10, 0x4f, 0x42, 0x33, 0x44, 0x4d, 0x41, 0x43, 0x52,
    0x00, 0x00, 0x00, 0x04, 0xff, 0xff, 0xff, 0xff};
    ob3d_doc *doc = NULL;
    ob3d_error err;
    CHECK(ob3d_decode(bomb, sizeof bomb, NULL, &doc, &err) == -1);
    CHECK(err.category == OB3D_ERR_TOO_LARGE);
    CHECK(doc == NULL);
}

static void test_every_truncation_fails_cleanly(void) {
    size_t cut;
    for (cut = 0; cut < sizeof sample_file; cut++) {
        ob3d_doc *doc = NULL;
        ob3d_error err;
        CHECK(ob3d_decode(sample_file, cut, NULL, &doc, &err) == -1 && err.category != OB3D_ERR_NONE);
    }
}

static void test_extended_nearest_double(void) {
    ob3d_float one = ob3d_float_extended(0x3FFF0000u, 0x8000000000000000ull);
    ob3d_float unnormal = ob3d_float_extended(0x3FFF0000u, 0x4000000000000000ull);
    ob3d_float inf = ob3d_float_extended(0x7FFF0000u, 0);
    ob3d_float nan_ = ob3d_float_extended(0x7FFF0000u, 0xC000000000000001ull);
    /* 2^-1074 (the smallest double) as an extended: exponent 16383-1074, mantissa 2^63 */
    ob3d_float tiny = ob3d_float_extended((uint32_t)(16383 - 1074) << 16, 0x8000000000000000ull);
    CHECK(ob3d_float_value(&one) == 1.0);
    CHECK(ob3d_float_value(&unnormal) == 0.5);
    CHECK(isinf(ob3d_float_value(&inf)));
    CHECK(isnan(ob3d_float_value(&nan_)));
    {
        /* by its bits: on x87 a comparison runs in long double, where the literal
         * 4.9406564584124654e-324 is not 2^-1074; the assignment rounds to double (C99 5.1.2.3) */
        double v = ob3d_float_value(&tiny);
        uint64_t bits;
        memcpy(&bits, &v, sizeof bits);
        CHECK(bits == 1u);
    }
}

static void test_error_text(void) {
    ob3d_doc *doc = NULL;
    ob3d_error err;
    char line[300];
    CHECK(ob3d_decode((const uint8_t *)"LIST\0\0\0\4ILBM", 12, NULL, &doc, &err) == -1);
    CHECK(err.category == OB3D_ERR_BAD_FORM && err.offset == 0);
    ob3d_error_format(&err, line, sizeof line);
    CHECK(strncmp(line, "bad-form at offset 0: ", 22) == 0);
    CHECK(strcmp(ob3d_error_category_name(OB3D_ERR_BAD_MODEL), "bad-model") == 0);
}

/* ob3d_decode_file said "io-error at /: No such file or directory": not which file, nor
 * what failed. It says both, in the CLIs' words. */
static void test_decode_file_error_names_the_file(void) {
    ob3d_doc *doc = NULL;
    ob3d_error err;
    char line[600], want[600];
    CHECK(ob3d_decode_file("no/such/folder/model.ob3d", NULL, &doc, &err) == -1);
    CHECK(err.category == OB3D_ERR_IO_ERROR && doc == NULL);
    ob3d_error_format(&err, line, sizeof line);
    snprintf(want, sizeof want, "io-error at no/such/folder/model.ob3d: cannot read: %s", strerror(ENOENT));
    CHECK(strcmp(line, want) == 0);
}

static void put_be(uint8_t *p, uint32_t v, size_t size) {
    size_t i;
    for (i = 0; i < size; i++) p[i] = (uint8_t)(v >> (8 * (size - 1 - i)));
}

/* A PRIM chunk of three records, the middle one's points of `big` elements:
 * far larger than the stream's first window, so the window must grow. */
static uint8_t *big_file(uint32_t big, size_t *len) {
    static const uint8_t small[] = {
        0x00, 0x00, 0x00, 0x01, 0x00, 0x03, 0x00, 0x00, 0x00, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00};
    static const uint8_t head[] = {
        0x00, 0x00, 0x00, 0x01, 0x00, 0x03, 0x00, 0x00, 0x00, 0x04, 0x93, 0xe0};
    size_t body = 4u + 2 * sizeof small + sizeof head + (size_t)big * 4u;
    size_t n = 12 + 8 + body + body % 2, at;
    uint8_t *f = (uint8_t *)calloc(1, n);
    if (f == NULL) return NULL;
    memcpy(f, "FORM", 4);
    put_be(f + 4, (uint32_t)(n - 8), 4);
    memcpy(f + 8, "OB3D", 4);
    memcpy(f + 12, "PRIM", 4);
    put_be(f + 16, (uint32_t)body, 4);
    put_be(f + 20, 3, 4);
    at = 20 + 4;
    memcpy(f + at, small, sizeof small);
    at += sizeof small;
    memcpy(f + at, head, sizeof head);
    put_be(f + at + 8, big, 4); /* its length field */
    at += sizeof head + (size_t)big * 4u;
    memcpy(f + at, small, sizeof small);
    *len = n;
    return f;
}

static void test_stream_grows_its_window_for_a_large_record(void) {
    size_t len = 0;
    uint8_t *f = big_file(300000, &len);
    ob3d_source src;
    ob3d_stream *st = NULL;
    ob3d_error err;
    ob3d_item item;
    int records = 0;
    if (f == NULL) return;
    CHECK(ob3d_source_memory(f, len, &src, &err) == 0);
    CHECK(ob3d_stream_open(&src, &st, &err) == 0);
    CHECK(ob3d_stream_next(st, &item, &err) == 1 && item.kind == OB3D_ITEM_CHUNK && item.records == 3 &&
          item.chunk == NULL);
    while (ob3d_stream_next(st, &item, &err) == 1) {
        CHECK(item.kind == OB3D_ITEM_RECORD && item.index == (uint32_t)records);
        if (records == 1) {
            const ob3d_tag *t = &item.record.prim->tags.items[0];
            CHECK(t->id == OB3D_TAG_PRIM_POINTS);
            CHECK(t->u.prim_points->points_count == 300000);
            CHECK(item.offset == 48);
        }
        records++;
    }
    CHECK(records == 3 && err.category == OB3D_ERR_NONE);
    ob3d_stream_close(st);
    /* cut inside the large record: the same error as whole decode, at the same offset */
    put_be(f + 4, (uint32_t)(len - 8 - 1000), 4);
    put_be(f + 16, (uint32_t)(len - 20 - 1000), 4);
    {
        ob3d_doc *doc = NULL;
        ob3d_error whole;
        int rc;
        CHECK(ob3d_decode(f, len - 1000, NULL, &doc, &whole) == -1);
        CHECK(ob3d_source_memory(f, len - 1000, &src, &err) == 0);
        CHECK(ob3d_stream_open(&src, &st, &err) == 0);
        while ((rc = ob3d_stream_next(st, &item, &err)) == 1) {
        }
        CHECK(rc == -1 && err.category == whole.category && err.offset == whole.offset);
        CHECK(strcmp(err.message, whole.message) == 0);
        ob3d_stream_close(st);
    }
    free(f);
}

typedef struct pipe_sink {
    ob3d_buf buf;
} pipe_sink;

static int pipe_write(void *ctx, const uint8_t *data, size_t n) {
    ob3d_buf_put(&((pipe_sink *)ctx)->buf, data, n);
    return 0;
}

static void test_writer_declares_or_patches_sizes(void) {
    ob3d_doc *doc = NULL;
    ob3d_error err;
    ob3d_writer *w = NULL;
    ob3d_settings s;
    uint64_t rec_size = 0, chunk_size, form_size;
    pipe_sink pipe = {{NULL, 0, 0, 0}};
    ob3d_sink sink = {NULL, 0, pipe_write, NULL};
    ob3d_buf seekable = {NULL, 0, 0, 0};
    const ob3d_macr_record *rec;
    char expected[64];
    sink.ctx = &pipe;
    CHECK(ob3d_decode(sample_file, sizeof sample_file, NULL, &doc, &err) == 0);
    if (doc == NULL) return;
    rec = &doc->chunks[0].u.macr->records[0];
    /* a sink that cannot seek: every size declared, from the size helpers */
    CHECK(ob3d_writer_open(&sink, OB3D_UNKNOWN, NULL, &w, &err) == -1 && err.category == OB3D_ERR_BAD_MODEL);
    CHECK(ob3d_settings_from_pref(NULL, &s, &err) == 0);
    CHECK(ob3d_record_size(OB3D_CHUNK_MACR, rec, &s, &rec_size, &err) == 0 && rec_size == RECORD_LEN);
    chunk_size = 4u + rec_size;
    form_size = 4 + 8 + chunk_size + chunk_size % 2;
    CHECK(ob3d_writer_open(&sink, form_size, NULL, &w, &err) == 0);
    CHECK(ob3d_writer_begin(w, OB3D_CHUNK_MACR, OB3D_UNKNOWN, chunk_size, &err) == -1);
    CHECK(ob3d_writer_begin(w, OB3D_CHUNK_MACR, 1, chunk_size, &err) == 0);
    CHECK(ob3d_writer_record(w, rec, &err) == 0);
    CHECK(ob3d_writer_record(w, rec, &err) == -1 && err.category == OB3D_ERR_BAD_MODEL); /* more than declared */
    CHECK(ob3d_writer_end(w, &err) == 0);
    CHECK(ob3d_writer_close(w, &err) == 0);
    CHECK(pipe.buf.len == sizeof sample_file && memcmp(pipe.buf.data, sample_file, pipe.buf.len) == 0);
    /* a declared size that the records do not fill */
    pipe.buf.len = 0;
    CHECK(ob3d_writer_open(&sink, form_size + 4, NULL, &w, &err) == 0);
    CHECK(ob3d_writer_begin(w, OB3D_CHUNK_MACR, 1, chunk_size + 4, &err) == 0);
    CHECK(ob3d_writer_record(w, rec, &err) == 0);
    sprintf(expected, "%lu bytes written, %lu declared", (unsigned long)chunk_size, (unsigned long)(chunk_size + 4));
    CHECK(ob3d_writer_end(w, &err) == -1 && strstr(err.message, expected) != NULL);
    CHECK(ob3d_writer_close(w, &err) == -1);
    /* a seekable sink: sizes and counts patched */
    ob3d_sink_buf(&seekable, &sink);
    CHECK(ob3d_writer_open(&sink, OB3D_UNKNOWN, NULL, &w, &err) == 0);
    CHECK(ob3d_writer_begin(w, OB3D_CHUNK_MACR, OB3D_UNKNOWN, OB3D_UNKNOWN, &err) == 0);
    CHECK(ob3d_writer_record(w, rec, &err) == 0);
    CHECK(ob3d_writer_end(w, &err) == 0);
    CHECK(ob3d_writer_close(w, &err) == 0);
    CHECK(seekable.len == sizeof sample_file && memcmp(seekable.data, sample_file, seekable.len) == 0);
    ob3d_buf_free(&seekable);
    ob3d_buf_free(&pipe.buf);
    ob3d_doc_free(doc);
}

static void test_flags_ob3d_interpolation_names_its_values(void) {
    CHECK(strcmp(ob3d_interpolation_flags_name(OB3D_INTERPOLATION_PVSPLINE), "PVSPLINE") == 0);
    CHECK(ob3d_interpolation_flags_name(16u) == NULL); /* no name in the schema */
}

static void test_enum_hier_type_names_its_values(void) {
    CHECK(strcmp(ob3d_hier_type_enum_name(OB3D_HIER_TYPE_HT_EMPTY), "HT_EMPTY") == 0);
    CHECK(ob3d_hier_type_enum_name(11u) == NULL); /* no name in the schema */
}

static void test_flags_hier_hier_status_names_its_values(void) {
    CHECK(strcmp(ob3d_hier_status_flags_name(OB3D_HIER_STATUS_HEEDGES), "HEEDGES") == 0);
    CHECK(ob3d_hier_status_flags_name(128u) == NULL); /* no name in the schema */
}

static void test_enum_hier_lamp_type_names_its_values(void) {
    CHECK(strcmp(ob3d_hier_lamp_type_enum_name(OB3D_HIER_LAMP_TYPE_DIRECTIONAL), "DIRECTIONAL") == 0);
    CHECK(ob3d_hier_lamp_type_enum_name(5u) == NULL); /* no name in the schema */
}

static void test_flags_disp_view_status_names_its_values(void) {
    CHECK(strcmp(ob3d_disp_view_status_flags_name(OB3D_DISP_VIEW_STATUS_VOLUMERENDER), "VOLUMERENDER") == 0);
    CHECK(ob3d_disp_view_status_flags_name(4096u) == NULL); /* no name in the schema */
}

static void test_flags_txtr_render_type_names_its_values(void) {
    CHECK(strcmp(ob3d_txtr_render_type_flags_name(OB3D_TXTR_RENDER_TYPE_TXTR_SOLIDSHADING), "TXTR_SOLIDSHADING") == 0);
    CHECK(ob3d_txtr_render_type_flags_name(128u) == NULL); /* no name in the schema */
}

static void test_enum_prim_poly_smoothing_names_its_values(void) {
    CHECK(strcmp(ob3d_prim_poly_smoothing_enum_name(OB3D_PRIM_POLY_SMOOTHING_NONE), "NONE") == 0);
    CHECK(ob3d_prim_poly_smoothing_enum_name(2u) == NULL); /* no name in the schema */
}

static void test_enum_prim_revolution_axis_names_its_values(void) {
    CHECK(strcmp(ob3d_prim_revolution_axis_enum_name(OB3D_PRIM_REVOLUTION_AXIS_X), "X") == 0);
    CHECK(ob3d_prim_revolution_axis_enum_name(3u) == NULL); /* no name in the schema */
}

static void test_enum_sbas_basis_number_names_its_values(void) {
    CHECK(strcmp(ob3d_sbas_basis_number_enum_name(OB3D_SBAS_BASIS_NUMBER_BEZIER), "BEZIER") == 0);
    CHECK(ob3d_sbas_basis_number_enum_name(3u) == NULL); /* no name in the schema */
}

/* The zero-copy view reads the sample as decode does (the same digest of
 * every value), and meets each truncation's error where decode does. */
static void test_view_agrees_with_decode(void) {
    ob3d_doc *doc = NULL;
    ob3d_error err, verr;
    ob3d_view v;
    size_t cut, at = 0;
    ob3d_chunk_view c;
    CHECK(ob3d_view_open(sample_file, sizeof sample_file, &v, &verr) == 0);
    CHECK(ob3d_decode(sample_file, sizeof sample_file, NULL, &doc, &err) == 0);
    if (doc != NULL) CHECK(ob3d_view_digest(&v) == ob3d_doc_digest(doc));
    ob3d_doc_free(doc);
    CHECK(ob3d_view_chunk(&v, &at, &c) == 1 && c.kind == OB3D_CHUNK_MACR && c.count == 1);
    CHECK(ob3d_view_chunk(&v, &at, &c) == 0);
    for (cut = 0; cut < sizeof sample_file; cut++) {
        doc = NULL;
        CHECK(ob3d_view_open(sample_file, cut, &v, &verr) == -1);
        CHECK(ob3d_decode(sample_file, cut, NULL, &doc, &err) == -1);
        CHECK(verr.category == err.category && verr.offset == err.offset && strcmp(verr.message, err.message) == 0);
    }
}

/* Small integer arrays come from the arena's packed region, each aligned to
 * its item and without the 8-byte padding of the structs between them; a
 * triangle's three indices take 12 bytes, not 16. */
static void test_arena_packs_small_arrays(void) {
    ob3d_arena *a = ob3d_arena_new();
    uint8_t *one, *big;
    uint16_t *half;
    uint32_t *three, *more;
    void *record;
    size_t used;
    int k;
    CHECK(a != NULL);
    if (a == NULL) return;
    one = (uint8_t *)ob3d_arena_packed(a, 1, 1);
    half = (uint16_t *)ob3d_arena_packed(a, 1, 2);
    three = (uint32_t *)ob3d_arena_packed(a, 3, 4);
    more = (uint32_t *)ob3d_arena_packed(a, 3, 4);
    record = ob3d_arena_alloc(a, 12);
    CHECK(one != NULL && half != NULL && three != NULL && more != NULL && record != NULL);
    CHECK((uintptr_t)half % 2u == 0 && (uintptr_t)three % 4u == 0 && (uintptr_t)record % 8u == 0);
    CHECK((uint8_t *)half == one + 2 && (uint8_t *)three == one + 4 && more == three + 3);
    CHECK(ob3d_arena_used(a) == 1 + 2 + 12 + 12 + 16); /* the padding before half and three is not counted */
    for (k = 0; k < 3; k++) three[k] = more[k] = 0xFFFFFFFFu; /* all written: sanitizers see any overlap */
    big = (uint8_t *)ob3d_arena_packed(a, 200000, 1); /* past a block: a block of its own */
    CHECK(big != NULL);
    if (big != NULL) memset(big, 1, 200000);
    CHECK(ob3d_arena_packed(a, SIZE_MAX / 2, 4) == NULL); /* n * size overflows: refused, not wrapped */
    used = ob3d_arena_used(a);
    CHECK(used == 1 + 2 + 12 + 12 + 16 + 200000);
    ob3d_arena_reset(a);
    CHECK(ob3d_arena_used(a) == 0);
    three = (uint32_t *)ob3d_arena_packed(a, 3, 4);
    CHECK(three != NULL && (uintptr_t)three % 4u == 0);
    ob3d_arena_free(a);
}

/* Blocks grow with the arena (a 40 MB document is a few blocks, not 600 of
 * 64 KiB), and an allocation larger than a block gets one of its own behind
 * the newest, whose room the next small allocation still uses. */
static void test_arena_blocks_grow_and_keep_their_room(void) {
    ob3d_arena *a = ob3d_arena_new();
    ob3d_block *b;
    uint8_t *first, *big, *after;
    size_t k, made = 0, blocks = 0, total = 0;
    CHECK(a != NULL);
    if (a == NULL) return;
    for (k = 0; k < 1000000; k++) {
        uint8_t *p = (uint8_t *)ob3d_arena_alloc(a, 40);
        if (p == NULL) break;
        p[0] = p[39] = 1; /* written at both ends: sanitizers and valgrind see each block */
        made++;
    }
    CHECK(made == 1000000u);
    for (b = a->head; b != NULL; b = b->next) blocks++;
    CHECK(blocks < 40);
    CHECK(ob3d_arena_used(a) == 40000000u);
    first = (uint8_t *)ob3d_arena_alloc(a, 8);
    big = (uint8_t *)ob3d_arena_array(a, 3000000, 16); /* 48 MB: more than any block holds */
    after = (uint8_t *)ob3d_arena_alloc(a, 8);
    CHECK(first != NULL && big != NULL && after == first + 8);
    if (big != NULL) {
        big[0] = big[48000000 - 1] = 2;
    }
    for (b = a->head; b != NULL; b = b->next) total += b->used;
    CHECK(total == ob3d_arena_used(a));
    ob3d_arena_reset(a);
    CHECK(ob3d_arena_used(a) == 0 && a->head != NULL && a->head->next == NULL);
    ob3d_arena_free(a);
}

int main(void) {
    test_decode_and_reencode();
    test_view_agrees_with_decode();
    test_count_bomb();
    test_every_truncation_fails_cleanly();
    test_extended_nearest_double();
    test_error_text();
    test_decode_file_error_names_the_file();
    test_arena_packs_small_arrays();
    test_arena_blocks_grow_and_keep_their_room();
    test_stream_grows_its_window_for_a_large_record();
    test_writer_declares_or_patches_sizes();
    test_flags_ob3d_interpolation_names_its_values();
    test_enum_hier_type_names_its_values();
    test_flags_hier_hier_status_names_its_values();
    test_enum_hier_lamp_type_names_its_values();
    test_flags_disp_view_status_names_its_values();
    test_flags_txtr_render_type_names_its_values();
    test_enum_prim_poly_smoothing_names_its_values();
    test_enum_prim_revolution_axis_names_its_values();
    test_enum_sbas_basis_number_names_its_values();
    printf("%d passed, %d failed\n", passes, failures);
    return failures ? 1 : 0;
}
