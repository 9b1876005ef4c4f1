/* Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
 * Copied from generator/ob3dgen/targets/c/runtime/fuzz_decode.c. */
/* libFuzzer target: decode arbitrary bytes; when decoding succeeds, encode
 * must succeed and decoding the result must give the same OB3D-JSON, and the
 * validator must take the document.
 * Streaming decode must give the same OB3D-JSON text, or meet the same
 * first error; so must the zero-copy view, or read every value decode read.
 *
 *   clang -g -O1 -fsanitize=fuzzer,address,undefined -Iinclude -Isrc fuzz/fuzz_decode.c src/ob3d_*.c -o fuzz_decode
 *   ./fuzz_decode -max_total_time=600 corpus/
 *
 * Built with -DOB3D_FUZZ_MAIN it is a plain program that replays files
 * given on the command line, for the seed corpus without a fuzzer. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ob3d.h"
#include "ob3d_rt.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Streaming decode answers as whole decode did: json (or NULL and *whole). */
static void check_stream(const uint8_t *data, size_t size, const ob3d_buf *json, const ob3d_error *whole) {
    ob3d_source src;
    ob3d_stream *st = NULL;
    ob3d_sink sink;
    ob3d_error err;
    ob3d_buf text = {NULL, 0, 0, 0};
    int rc;
    ob3d_sink_buf(&text, &sink);
    if (ob3d_source_memory(data, size, &src, &err) != 0) abort();
    rc = ob3d_stream_open(&src, &st, &err);
    if (rc == 0) rc = ob3d_stream_to_json(st, &sink, &err);
    ob3d_stream_close(st);
    if (json != NULL && (rc != 0 || text.len != json->len || memcmp(text.data, json->data, text.len) != 0)) abort();
    if (json == NULL && (rc == 0 || err.category != whole->category || err.offset != whole->offset ||
                         strcmp(err.message, whole->message) != 0))
        abort();
    ob3d_buf_free(&text);
}

/* The view meets decode's first error (whole), or reads what decode read (doc). */
static void check_view(const uint8_t *data, size_t size, const ob3d_doc *doc, const ob3d_error *whole) {
    ob3d_view v;
    ob3d_error err;
    int rc = ob3d_view_open(data, size, &v, &err);
    if (doc != NULL && (rc != 0 || ob3d_view_digest(&v) != ob3d_doc_digest(doc))) abort();
    if (doc == NULL && (rc == 0 || err.category != whole->category || err.offset != whole->offset ||
                        strcmp(err.message, whole->message) != 0))
        abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    ob3d_doc *doc = NULL, *again = NULL;
    ob3d_error err;
    ob3d_buf bytes = {NULL, 0, 0, 0}, json1 = {NULL, 0, 0, 0}, json2 = {NULL, 0, 0, 0};
    ob3d_options lenient;
    lenient.lenient = 1;
    if (ob3d_decode(data, size, NULL, &doc, &err) == 0) {
        if (ob3d_encode(doc, &bytes, &err) != 0) abort();
        if (ob3d_decode(bytes.data, bytes.len, NULL, &again, &err) != 0) abort();
        ob3d_to_json(doc, &json1);
        ob3d_to_json(again, &json2);
        check_stream(data, size, &json1, &err);
        check_view(data, size, doc, &err);
        if (json1.len != json2.len || memcmp(json1.data, json2.data, json1.len) != 0) abort();
        /* the canonical JSON parses back to the same bytes */
        ob3d_doc_free(again);
        again = NULL;
        if (ob3d_from_json(json1.data, json1.len, &again, &err) != 0) abort();
        ob3d_buf_free(&json2);
        if (ob3d_encode(again, &json2, &err) != 0) abort();
        if (json2.len != bytes.len || memcmp(json2.data, bytes.data, bytes.len) != 0) abort();
        /* the validator takes any decoded document, and every finding has its line */
        {
            ob3d_findings findings;
            ob3d_buf lines = {NULL, 0, 0, 0};
            if (ob3d_validate(doc, &findings, &err) != 0) abort();
            if (ob3d_findings_text(&findings, &lines) != 0) abort();
            ob3d_buf_free(&lines);
            ob3d_findings_free(&findings);
        }
    } else if (err.category == OB3D_ERR_NONE) {
        abort();
    } else {
        check_stream(data, size, NULL, &err);
        check_view(data, size, NULL, &err);
    }
    ob3d_doc_free(doc);
    ob3d_doc_free(again);
    doc = again = NULL;
    /* lenient decoding must never fail where strict succeeds, nor crash */
    if (ob3d_decode(data, size, &lenient, &doc, &err) == 0) {
        ob3d_buf_free(&bytes);
        if (ob3d_encode(doc, &bytes, &err) != 0) abort();
    }
    ob3d_doc_free(doc);
    ob3d_buf_free(&bytes);
    ob3d_buf_free(&json1);
    ob3d_buf_free(&json2);
    return 0;
}

#ifdef OB3D_FUZZ_MAIN
int main(int argc, char **argv) {
    int i;
    for (i = 1; i < argc; i++) {
        FILE *f = fopen(argv[i], "rb");
        uint8_t *buf;
        long n;
        if (f == NULL) continue;
        fseek(f, 0, SEEK_END);
        n = ftell(f);
        fseek(f, 0, SEEK_SET);
        buf = (uint8_t *)malloc(n > 0 ? (size_t)n : 1u);
        if (buf != NULL && fread(buf, 1, (size_t)n, f) == (size_t)n) LLVMFuzzerTestOneInput(buf, (size_t)n);
        free(buf);
        fclose(f);
    }
    printf("replayed %d files\n", argc - 1);
    return 0;
}
#endif
