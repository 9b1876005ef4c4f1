/* Generated from schema/ob3d.yaml, schema version 1.31, by ob3d generate v0.1.0; do not edit.
 * Copied from generator/ob3dgen/runtime/c/ob3d_c.c. */
/* ob3d-c: the C codec's command line.
 *
 *   ob3d-c decode FILE [--lenient]   OB3D-JSON on stdout
 *   ob3d-c encode FILE.json -o OUT   the file's bytes (OUT may be -)
 *   ob3d-c bench FILE decode|encode N  time N runs after a warm-up; JSON on stdout
 *   ob3d-c serve                     the conformance testee protocol on stdin/stdout
 *                                    (docs/conformance.md)
 *
 * Errors go to stderr as "category at offset N: message (path)", exit 1. */
/* clock_gettime for the bench command; the library itself is plain C99. */
#define _POSIX_C_SOURCE 199309L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ob3d.h"

static int read_file(const char *path, uint8_t **data, size_t *len) {
    FILE *f = strcmp(path, "-") == 0 ? stdin : fopen(path, "rb");
    uint8_t *buf = NULL;
    size_t cap = 0, n = 0;
    if (f == NULL) return -1;
    for (;;) {
        size_t got;
        if (n == cap) {
            uint8_t *grown;
            cap = cap ? cap * 2 : 65536;
            grown = (uint8_t *)realloc(buf, cap);
            if (grown == NULL) {
                free(buf);
                if (f != stdin) fclose(f);
                return -1;
            }
            buf = grown;
        }
        got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0) break;
    }
    if (f != stdin) fclose(f);
    *data = buf;
    *len = n;
    return 0;
}

static int report(const ob3d_error *err) {
    char line[600];
    ob3d_error_format(err, line, sizeof line);
    fprintf(stderr, "%s\n", line);
    return 1;
}

/* ------------------------------------------------------------ testee protocol */

#define OB3D_MAX_FRAME ((uint32_t)1 << 30)

static int read_exact(uint8_t *p, size_t n) { return fread(p, 1, n, stdin) == n ? 0 : -1; }

static void write_frame(char status, const uint8_t *payload, size_t n) {
    uint8_t head[5];
    uint32_t len = (uint32_t)(n + 1);
    head[0] = (uint8_t)len;
    head[1] = (uint8_t)(len >> 8);
    head[2] = (uint8_t)(len >> 16);
    head[3] = (uint8_t)(len >> 24);
    head[4] = (uint8_t)status;
    fwrite(head, 1, 5, stdout);
    if (n) fwrite(payload, 1, n, stdout);
    fflush(stdout);
}

static void answer_error(const ob3d_error *err) {
    char line[600];
    size_t n = ob3d_error_format(err, line, sizeof line);
    write_frame('F', (const uint8_t *)line, n);
}

/* Frames of a little-endian u32 length, then an op byte and its payload:
 * 'D' decode, 'L' decode leniently, 'E' encode OB3D-JSON.  Answers are an
 * 'O' (ok), 'F' (the error line) or 'S' (skipped) byte and a payload. */
static int serve(void) {
    for (;;) {
        uint8_t head[4], *frame;
        uint32_t len;
        ob3d_doc *doc = NULL;
        ob3d_error err;
        ob3d_buf out = {NULL, 0, 0, 0};
        if (read_exact(head, 4) != 0) return 0; /* end of input: done */
        len = (uint32_t)head[0] | (uint32_t)head[1] << 8 | (uint32_t)head[2] << 16 | (uint32_t)head[3] << 24;
        if (len == 0 || len > OB3D_MAX_FRAME) return 3;
        frame = (uint8_t *)malloc(len);
        if (frame == NULL || read_exact(frame, len) != 0) {
            free(frame);
            return 3;
        }
        if (frame[0] == 'D' || frame[0] == 'L') {
            ob3d_options options;
            options.lenient = frame[0] == 'L';
            if (ob3d_decode(frame + 1, len - 1, &options, &doc, &err) == 0 && ob3d_to_json(doc, &out) == 0) {
                write_frame('O', out.data, out.len);
            } else {
                answer_error(&err);
            }
        } else if (frame[0] == 'E') {
            if (ob3d_from_json(frame + 1, len - 1, &doc, &err) == 0 && ob3d_encode(doc, &out, &err) == 0) {
                write_frame('O', out.data, out.len);
            } else {
                answer_error(&err);
            }
        } else {
            write_frame('S', (const uint8_t *)"unknown op", 10);
        }
        ob3d_buf_free(&out);
        ob3d_doc_free(doc);
        free(frame);
    }
}

/* ------------------------------------------------------------ bench */

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

static double peak_rss_mib(void) {
    FILE *f = fopen("/proc/self/status", "r");
    char line[256];
    double kib = 0;
    if (f == NULL) return 0;
    while (fgets(line, sizeof line, f) != NULL) {
        if (strncmp(line, "VmHWM:", 6) == 0) kib = atof(line + 6);
    }
    fclose(f);
    return kib / 1024.0;
}

/* Time `repeat` runs of one operation after one warm-up run.  Encoding
 * times ob3d_encode of a document decoded beforehand (outside the timing). */
static int bench(const uint8_t *data, size_t len, const char *op, int repeat) {
    ob3d_error err;
    ob3d_doc *doc = NULL;
    int r, encode = strcmp(op, "encode") == 0;
    if (encode && ob3d_decode(data, len, NULL, &doc, &err) != 0) return report(&err);
    printf("{\"op\": \"%s\", \"bytes\": %lu, \"times\": [", op, (unsigned long)len);
    for (r = 0; r <= repeat; r++) {
        double t0 = now(), t1;
        if (encode) {
            ob3d_buf out = {NULL, 0, 0, 0};
            if (ob3d_encode(doc, &out, &err) != 0) return report(&err);
            t1 = now();
            ob3d_buf_free(&out);
        } else {
            ob3d_doc *d = NULL;
            if (ob3d_decode(data, len, NULL, &d, &err) != 0) return report(&err);
            t1 = now();
            ob3d_doc_free(d);
        }
        if (r > 0) printf("%s%.9f", r > 1 ? ", " : "", t1 - t0);
    }
    printf("], \"peak_rss_mib\": %.2f}\n", peak_rss_mib());
    ob3d_doc_free(doc);
    return 0;
}

static int usage(void) {
    fprintf(stderr, "usage: ob3d-c decode FILE [--lenient]\n       ob3d-c encode FILE.json -o OUT\n");
    return 2;
}

int main(int argc, char **argv) {
    uint8_t *data = NULL;
    size_t len = 0;
    ob3d_doc *doc = NULL;
    ob3d_error err;
    ob3d_buf out = {NULL, 0, 0, 0};
    int rc;
    if (argc == 2 && strcmp(argv[1], "serve") == 0) return serve();
    if (argc < 3) return usage();
    if (read_file(argv[2], &data, &len) != 0) {
        fprintf(stderr, "ob3d-c: cannot read %s\n", argv[2]);
        return 2;
    }
    if (strcmp(argv[1], "bench") == 0 && argc == 5) {
        rc = bench(data, len, argv[3], atoi(argv[4]));
        free(data);
        return rc;
    }
    if (strcmp(argv[1], "decode") == 0) {
        ob3d_options options;
        options.lenient = argc > 3 && strcmp(argv[3], "--lenient") == 0;
        rc = ob3d_decode(data, len, &options, &doc, &err);
        if (rc == 0) rc = ob3d_to_json(doc, &out);
        if (rc == 0) fwrite(out.data, 1, out.len, stdout);
    } else if (strcmp(argv[1], "encode") == 0 && argc == 5 && strcmp(argv[3], "-o") == 0) {
        rc = ob3d_from_json(data, len, &doc, &err);
        if (rc == 0) rc = ob3d_encode(doc, &out, &err);
        if (rc == 0) {
            FILE *f = strcmp(argv[4], "-") == 0 ? stdout : fopen(argv[4], "wb");
            if (f == NULL || fwrite(out.data, 1, out.len, f) != out.len) {
                fprintf(stderr, "ob3d-c: cannot write %s\n", argv[4]);
                rc = 2;
            }
            if (f != NULL && f != stdout) fclose(f);
        }
    } else {
        free(data);
        return usage();
    }
    if (rc == -1) rc = report(&err);
    ob3d_buf_free(&out);
    ob3d_doc_free(doc);
    free(data);
    return rc;
}
