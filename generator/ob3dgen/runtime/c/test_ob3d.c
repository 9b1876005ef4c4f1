/* Unit tests of the C codec, run by ctest.  Expected bytes are written out
 * by hand from the spec's structs; the cross-codec tests live in Python. */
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

/* FORM(36) OB3D VERT(24): 1 record, 1 tag VERT_Position 1.0 2.0 3.0 as IEEESINGLE */
static const uint8_t vert_file[] = {
    'F', 'O', 'R', 'M', 0, 0, 0, 36, 'O', 'B', '3', 'D', 'V', 'E', 'R', 'T', 0, 0, 0, 24,
    0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, 0x3f, 0x80, 0, 0, 0x40, 0, 0, 0, 0x40, 0x40, 0, 0};

static void test_decode_and_reencode(void) {
    ob3d_doc *doc = NULL;
    ob3d_error err;
    ob3d_buf out = {NULL, 0, 0, 0};
    CHECK(ob3d_decode(vert_file, sizeof vert_file, NULL, &doc, &err) == 0);
    if (doc == NULL) return;
    CHECK(doc->count == 1);
    CHECK(doc->chunks[0].kind == OB3D_CHUNK_VERT);
    CHECK(doc->chunks[0].u.vert->count == 1);
    CHECK(doc->chunks[0].u.vert->records[0].tags.items[0].id == OB3D_TAG_VERT_POSITION);
    CHECK(ob3d_float_value(&doc->chunks[0].u.vert->records[0].tags.items[0].u.vert_position->position[2]) == 3.0);
    CHECK(ob3d_encode(doc, &out, &err) == 0);
    CHECK(out.len == sizeof vert_file && memcmp(out.data, vert_file, out.len) == 0);
    ob3d_buf_free(&out);
    ob3d_doc_free(doc);
}

static void test_count_bomb(void) {
    /* 24 bytes claiming 4 billion vertices: too-large, before anything is allocated */
    static const uint8_t bomb[] = {'F', 'O', 'R', 'M', 0, 0, 0, 16, 'O', 'B', '3', 'D',
                                   'V', 'E', 'R', 'T', 0, 0, 0, 4, 0xff, 0xff, 0xff, 0xff};
    ob3d_doc *doc = NULL;
    ob3d_error err;
    CHECK(ob3d_decode(bomb, sizeof bomb, NULL, &doc, &err) == -1);
    CHECK(err.category == OB3D_ERR_TOO_LARGE);
    CHECK(err.offset == 24); /* where the records would start (R28) */
    CHECK(doc == NULL);
}

static void test_every_truncation_fails_cleanly(void) {
    size_t cut;
    for (cut = 0; cut < sizeof vert_file; cut++) {
        ob3d_doc *doc = NULL;
        ob3d_error err;
        CHECK(ob3d_decode(vert_file, cut, NULL, &doc, &err) == -1 && err.category != OB3D_ERR_NONE);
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
    CHECK(ob3d_float_value(&tiny) == 4.9406564584124654e-324);
}

static void test_error_text(void) {
    ob3d_doc *doc = NULL;
    ob3d_error err;
    char line[300];
    CHECK(ob3d_decode((const uint8_t *)"LIST\0\0\0\4ILBM", 12, NULL, &doc, &err) == -1);
    ob3d_error_format(&err, line, sizeof line);
    CHECK(strcmp(line, "bad-form at offset 0: not an OB3D file: it starts with LIST ILBM (/container)") == 0);
    CHECK(strcmp(ob3d_error_category_name(OB3D_ERR_BAD_MODEL), "bad-model") == 0);
}

static void put32(uint8_t *p, uint32_t v) {
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
}

/* A PRIM chunk of three point-list records, the middle one of `big` points:
 * far larger than the stream's first window, so the window must grow. */
static uint8_t *prim_file(uint32_t big, size_t *len) {
    size_t rec_small = 4 + 4 + 4 + 3 * 4, rec_big = 4 + 4 + 4 + (size_t)big * 4;
    size_t body = 4 + 2 * rec_small + rec_big, n = 12 + 8 + body, at, i;
    uint8_t *f = (uint8_t *)calloc(1, n);
    if (f == NULL) return NULL;
    memcpy(f, "FORM", 4);
    put32(f + 4, (uint32_t)(n - 8));
    memcpy(f + 8, "OB3D", 4);
    memcpy(f + 12, "PRIM", 4);
    put32(f + 16, (uint32_t)body);
    put32(f + 20, 3);
    at = 24;
    for (i = 0; i < 3; i++) {
        uint32_t pts = i == 1 ? big : 3, k;
        put32(f + at, 1);
        put32(f + at + 4, OB3D_TAG_PRIM_POINTS);
        put32(f + at + 8, pts);
        at += 12;
        for (k = 0; k < pts; k++, at += 4) put32(f + at, k * 7u + (uint32_t)i);
    }
    *len = n;
    return f;
}

static void test_stream_grows_its_window_for_a_large_record(void) {
    size_t len = 0;
    uint8_t *f = prim_file(300000, &len);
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
        const ob3d_tag *t = &item.record.prim->tags.items[0];
        CHECK(item.kind == OB3D_ITEM_RECORD && item.index == (uint32_t)records);
        CHECK(t->id == OB3D_TAG_PRIM_POINTS);
        if (records == 1) {
            CHECK(t->u.prim_points->points_count == 300000);
            CHECK(t->u.prim_points->points[299999] == 299999u * 7u + 1u);
            CHECK(item.offset == 24 + 24);
        }
        records++;
    }
    CHECK(records == 3 && err.category == OB3D_ERR_NONE);
    ob3d_stream_close(st);
    /* cut inside the large record: the same error as whole decode, at the same offset */
    put32(f + 4, (uint32_t)(len - 8 - 1000));
    put32(f + 16, (uint32_t)(len - 20 - 1000));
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
    uint64_t rec_size = 0;
    pipe_sink pipe = {{NULL, 0, 0, 0}};
    ob3d_sink sink = {NULL, 0, pipe_write, NULL};
    ob3d_buf seekable = {NULL, 0, 0, 0};
    const ob3d_vert_record *rec;
    sink.ctx = &pipe;
    CHECK(ob3d_decode(vert_file, sizeof vert_file, NULL, &doc, &err) == 0);
    if (doc == NULL) return;
    rec = &doc->chunks[0].u.vert->records[0];
    /* a sink that cannot seek: every size declared, from the size helpers */
    CHECK(ob3d_writer_open(&sink, OB3D_UNKNOWN, NULL, &w, &err) == -1 && err.category == OB3D_ERR_BAD_MODEL);
    CHECK(ob3d_settings_from_pref(NULL, &s, &err) == 0);
    CHECK(ob3d_record_size(OB3D_CHUNK_VERT, rec, &s, &rec_size, &err) == 0 && rec_size == 20);
    CHECK(ob3d_writer_open(&sink, 4 + 8 + 4 + rec_size, NULL, &w, &err) == 0);
    CHECK(ob3d_writer_begin(w, OB3D_CHUNK_VERT, OB3D_UNKNOWN, 24, &err) == -1);
    CHECK(ob3d_writer_begin(w, OB3D_CHUNK_VERT, 1, 4 + rec_size, &err) == 0);
    CHECK(ob3d_writer_record(w, rec, &err) == 0);
    CHECK(ob3d_writer_record(w, rec, &err) == -1 && err.category == OB3D_ERR_BAD_MODEL); /* more than declared */
    CHECK(ob3d_writer_end(w, &err) == 0);
    CHECK(ob3d_writer_close(w, &err) == 0);
    CHECK(pipe.buf.len == sizeof vert_file && memcmp(pipe.buf.data, vert_file, pipe.buf.len) == 0);
    /* a declared size that the records do not fill */
    pipe.buf.len = 0;
    CHECK(ob3d_writer_open(&sink, 36, NULL, &w, &err) == 0);
    CHECK(ob3d_writer_begin(w, OB3D_CHUNK_VERT, 1, 28, &err) == 0);
    CHECK(ob3d_writer_record(w, rec, &err) == 0);
    CHECK(ob3d_writer_end(w, &err) == -1 && strstr(err.message, "24 bytes written, 28 declared") != NULL);
    CHECK(ob3d_writer_close(w, &err) == -1);
    /* a seekable sink: sizes and counts patched */
    ob3d_sink_buf(&seekable, &sink);
    CHECK(ob3d_writer_open(&sink, OB3D_UNKNOWN, NULL, &w, &err) == 0);
    CHECK(ob3d_writer_begin(w, OB3D_CHUNK_VERT, OB3D_UNKNOWN, OB3D_UNKNOWN, &err) == 0);
    CHECK(ob3d_writer_record(w, rec, &err) == 0);
    CHECK(ob3d_writer_end(w, &err) == 0);
    CHECK(ob3d_writer_close(w, &err) == 0);
    CHECK(seekable.len == sizeof vert_file && memcmp(seekable.data, vert_file, seekable.len) == 0);
    ob3d_buf_free(&seekable);
    ob3d_buf_free(&pipe.buf);
    ob3d_doc_free(doc);
}

int main(void) {
    test_decode_and_reencode();
    test_count_bomb();
    test_every_truncation_fails_cleanly();
    test_extended_nearest_double();
    test_error_text();
    test_stream_grows_its_window_for_a_large_record();
    test_writer_declares_or_patches_sizes();
    printf("%d passed, %d failed\n", passes, failures);
    return failures ? 1 : 0;
}
