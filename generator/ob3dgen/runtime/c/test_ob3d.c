/* Unit tests of the C codec, run by ctest.  Expected bytes are written out
 * by hand from the spec's structs; the cross-codec tests live in Python. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ob3d.h"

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

int main(void) {
    test_decode_and_reencode();
    test_count_bomb();
    test_every_truncation_fails_cleanly();
    test_extended_nearest_double();
    test_error_text();
    printf("%d passed, %d failed\n", passes, failures);
    return failures ? 1 : 0;
}
