/* Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
 * Copied from generator/ob3dgen/targets/c/runtime/ob3d_c.c. */
/* ob3d-c: the C codec's command line.
 *
 *   ob3d-c decode FILE [--lenient]   OB3D-JSON on stdout
 *   ob3d-c encode FILE.json -o OUT   the file's bytes (OUT may be -)
 *   ob3d-c stream FILE               OB3D-JSON on stdout, decoded one record at a time
 *   ob3d-c restream IN OUT           stream IN through the streaming encoder into OUT
 *                                    (OUT may be -: sizes are then declared, not patched)
 *   ob3d-c bench FILE decode|encode|stream|restream N
 *                                    time N runs after a warm-up; JSON on stdout
 *                                    (restream writes FILE.copy)
 *   ob3d-c serve                     the conformance testee protocol on stdin/stdout
 *                                    (docs/conformance.md)
 *
 * FILE, IN and OUT may be - for standard input or output.  Errors go to
 * stderr as one line: "category at offset N: message (path)" and exit 1 for
 * a file or document that is not valid; "io-error at PATH: cannot read: ..."
 * with the system's words and exit 2 for a file that cannot be read or
 * written; a usage message and exit 2 for bad arguments (docs/cli.md).  An
 * output file appears only when the command succeeds. */
/* POSIX for clock_gettime, mkstemp, fstat; the library itself is plain C99. */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "ob3d.h"

#define EXIT_INVALID 1
#define EXIT_USAGE 2

/* One line for a file the system would not let us read or write; exit 2. */
static int io_error(const char *path, const char *verb, int code) {
    fprintf(stderr, "io-error at %s: cannot %s: %s\n", path, verb, strerror(code));
    return EXIT_USAGE;
}

/* The first error standard output met (0: none yet), so that main() can say it in the
 * one io-error line however much was written after it; a closed pipe ends the program by
 * SIGPIPE first, as Unix tools do. */
static int stdout_errno = 0;

static void stdout_failed(void) {
    if (stdout_errno == 0) stdout_errno = errno != 0 ? errno : EIO;
}

/* n bytes to standard output. */
static void put(const void *data, size_t n) {
    if (n != 0 && fwrite(data, 1, n, stdout) != n) stdout_failed();
}

/* rc, or the io-error exit status when standard output failed (what printf and fputs
 * wrote too: their errors show at the flush or in the stream's error flag). */
static int end_stdout(int rc) {
    errno = 0;
    if (fflush(stdout) != 0 || ferror(stdout)) stdout_failed();
    return stdout_errno != 0 ? io_error("-", "write", stdout_errno) : rc;
}

/* The file, or standard input for "-"; NULL with errno set.  A directory is
 * refused here, since reading one gives no bytes rather than an error everywhere. */
static FILE *open_input(const char *path) {
    struct stat st;
    FILE *f = strcmp(path, "-") == 0 ? stdin : fopen(path, "rb");
    if (f != NULL && fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
        if (f != stdin) fclose(f);
        errno = EISDIR;
        return NULL;
    }
    return f;
}

/* An output that appears only if the command succeeds: a temporary file
 * beside the target, renamed over it by finish_output, removed by drop_output.
 * A symbolic link stays a link: the file it names is replaced. What is not a
 * regular file of one name (a device such as /dev/null, a FIFO, a socket, a file
 * with hard links) is opened and written through, as cp and gzip do: replacing it
 * would put a new regular file in its place. */
typedef struct output {
    const char *path;
    FILE *f;
    char tmp[4096];     /* empty when written through */
    char target[4080];  /* what tmp replaces, with room in tmp for ".part.XXXXXX" */
} output;

static int open_output(output *o, const char *path) {
    int fd;
    struct stat st;
    o->path = path;
    o->tmp[0] = '\0';
    if (strcmp(path, "-") == 0) {
        o->f = stdout;
        return 0;
    }
    if (stat(path, &st) == 0 && (!S_ISREG(st.st_mode) || st.st_nlink > 1)) {
        o->f = fopen(path, "wb");
        return o->f != NULL ? 0 : -1;
    }
    if (strlen(path) + 16 > sizeof o->target) {
        errno = ENAMETOOLONG;
        return -1;
    }
    strcpy(o->target, path);
    {
        /* a link's target, resolved by readlink one step at a time (realpath would need
         * the whole chain to exist), so that the link itself is kept */
        char link[4096];
        int hops = 0;
        ssize_t n;
        while (hops++ < 40 && (n = readlink(o->target, link, sizeof link - 1)) > 0) {
            const char *slash = strrchr(o->target, '/');
            link[n] = '\0';
            if (link[0] != '/' && slash != NULL) {
                size_t dir = (size_t)(slash - o->target) + 1;
                if (dir + (size_t)n + 16 > sizeof o->target) break;
                memmove(o->target + dir, link, (size_t)n + 1);
            } else {
                if ((size_t)n + 16 > sizeof o->target) break;
                memcpy(o->target, link, (size_t)n + 1);
            }
        }
    }
    snprintf(o->tmp, sizeof o->tmp, "%s.part.XXXXXX", o->target);
    fd = mkstemp(o->tmp);
    if (fd < 0) return -1;
    o->f = fdopen(fd, "wb");
    if (o->f == NULL) {
        int code = errno;
        close(fd);
        remove(o->tmp);
        errno = code;
        return -1;
    }
    return 0;
}

static void drop_output(output *o) {
    if (o->f != stdout) {
        fclose(o->f);
        if (o->tmp[0] != '\0') remove(o->tmp);
    }
}

/* 0, or the io_error exit status after the output is dropped. */
static int finish_output(output *o) {
    int code;
    if (o->f == stdout) {
        if (fflush(stdout) == 0 && !ferror(stdout)) return 0;
        stdout_failed();
        return 0;  /* end_stdout says it, once */
    }
    if (o->tmp[0] == '\0') return fclose(o->f) == 0 ? 0 : io_error(o->path, "write", errno);
    if (fclose(o->f) != 0 || rename(o->tmp, o->target) != 0) {
        code = errno;
        remove(o->tmp);
        return io_error(o->path, "write", code);
    }
    return 0;
}

static int read_file(const char *path, uint8_t **data, size_t *len) {
    FILE *f = open_input(path);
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
    if (ferror(f)) {
        int code = errno ? errno : EIO;
        free(buf);
        if (f != stdin) fclose(f);
        errno = code;
        return -1;
    }
    if (f != stdin) fclose(f);
    *data = buf;
    *len = n;
    return 0;
}

static int usage(void);

static int report(const ob3d_error *err) {
    char line[1024];
    ob3d_error_format(err, line, sizeof line);
    fprintf(stderr, "%s\n", line);
    return EXIT_INVALID;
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
    put(head, 5);
    put(payload, n);
    /* each answer is flushed for the runner waiting on it; a failure is kept with its errno */
    errno = 0;
    if (fflush(stdout) != 0) stdout_failed();
}

static void answer_error(const ob3d_error *err) {
    char line[1024];
    size_t n = ob3d_error_format(err, line, sizeof line);
    write_frame('F', (const uint8_t *)line, n);
}

/* Write each item of st again, as it comes, to sink: the records of a
 * counted chunk one at a time, so memory does not grow with the file.  A
 * seekable sink gets its sizes patched; any other the sizes the input declares. */
static int copy_items(ob3d_stream *st, ob3d_sink *sink, ob3d_error *err) {
    ob3d_writer *w = NULL;
    ob3d_item item;
    int open_records = 0;
    int rc = ob3d_writer_open(sink, sink->write_at ? OB3D_UNKNOWN : ob3d_stream_form_size(st),
                              ob3d_stream_settings(st), &w, err);
    while (rc == 0 && (rc = ob3d_stream_next(st, &item, err)) == 1) {
        if (item.kind == OB3D_ITEM_CHUNK) {
            rc = open_records ? ob3d_writer_end(w, err) : 0;
            open_records = item.chunk == NULL;
            if (rc == 0 && item.chunk != NULL) rc = ob3d_writer_chunk(w, item.chunk, err);
            if (rc == 0 && item.chunk == NULL) {
                rc = ob3d_writer_begin(w, item.chunk_kind, sink->write_at ? OB3D_UNKNOWN : item.records,
                                       sink->write_at ? OB3D_UNKNOWN : item.size, err);
            }
        } else {
            rc = ob3d_writer_record(w, item.record.any, err);
        }
    }
    if (rc == 0 && open_records) rc = ob3d_writer_end(w, err);
    if (w != NULL) {
        ob3d_error close_err;
        if (ob3d_writer_close(w, &close_err) != 0 && rc == 0) {
            *err = close_err;
            rc = -1;
        }
    }
    return rc;
}

/* Frames of a little-endian u32 length, then an op byte and its payload:
 * 'D' decode, 'L' decode leniently, 'S' decode one record at a time,
 * 'R' decode and write again one record at a time, 'V' validate, 'Z' through
 * the zero-copy view, 'E' encode OB3D-JSON.  Answers are an 'O' (ok), 'F'
 * (the error line) or 'S' (skipped) byte and a payload. */
static int serve(void) {
    for (;;) {
        uint8_t head[4], *frame;
        uint32_t len;
        ob3d_doc *doc = NULL;
        ob3d_error err;
        ob3d_buf out = {NULL, 0, 0, 0};
        if (stdout_errno != 0 || read_exact(head, 4) != 0) return 0; /* end of input, or no one to answer: done */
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
        } else if (frame[0] == 'S') {
            ob3d_source src;
            ob3d_stream *st = NULL;
            ob3d_sink sink;
            ob3d_sink_buf(&out, &sink);
            if (ob3d_source_memory(frame + 1, len - 1, &src, &err) == 0 && ob3d_stream_open(&src, &st, &err) == 0 &&
                ob3d_stream_to_json(st, &sink, &err) == 0) {
                write_frame('O', out.data, out.len);
            } else {
                answer_error(&err);
            }
            ob3d_stream_close(st);
        } else if (frame[0] == 'R') {
            /* through the streaming decoder and writer into memory, whose sizes are patched */
            ob3d_source src;
            ob3d_stream *st = NULL;
            ob3d_sink sink;
            ob3d_sink_buf(&out, &sink);
            if (ob3d_source_memory(frame + 1, len - 1, &src, &err) == 0 && ob3d_stream_open(&src, &st, &err) == 0 &&
                copy_items(st, &sink, &err) == 0) {
                write_frame('O', out.data, out.len);
            } else {
                answer_error(&err);
            }
            ob3d_stream_close(st);
        } else if (frame[0] == 'V') {
            ob3d_findings findings;
            if (ob3d_decode(frame + 1, len - 1, NULL, &doc, &err) == 0 && ob3d_validate(doc, &findings, &err) == 0) {
                int written = ob3d_findings_text(&findings, &out);
                ob3d_findings_free(&findings);
                if (written == 0) write_frame('O', out.data, out.len);
                else write_frame('S', (const uint8_t *)"out of memory", 13);
            } else {
                answer_error(&err);
            }
        } else if (frame[0] == 'Z') {
            /* the zero-copy view: decode's error line, or decode's text when the
             * view read every value as decode did (their digests agree) */
            ob3d_view v;
            if (ob3d_view_open(frame + 1, len - 1, &v, &err) != 0) {
                answer_error(&err);
            } else if (ob3d_decode(frame + 1, len - 1, NULL, &doc, &err) != 0) {
                write_frame('F', (const uint8_t *)"the view read a file decode refuses", 35);
            } else if (ob3d_view_digest(&v) != ob3d_doc_digest(doc)) {
                write_frame('F', (const uint8_t *)"the view's values differ from decode's", 38);
            } else if (ob3d_to_json(doc, &out) == 0) {
                write_frame('O', out.data, out.len);
            } else {
                write_frame('S', (const uint8_t *)"out of memory", 13);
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

/* ------------------------------------------------------------ streaming */

static int open_stream(const char *path, FILE **f, ob3d_stream **st, ob3d_error *err) {
    ob3d_source src;
    *f = open_input(path);
    if (*f == NULL) return io_error(path, "read", errno);
    if (ob3d_source_file(*f, &src, err) != 0 || ob3d_stream_open(&src, st, err) != 0) {
        if (*f != stdin) fclose(*f);
        return -1;
    }
    return 0;
}

/* The same OB3D-JSON text as decode, from the stream's items as they come. */
static int stream_json(const char *path) {
    FILE *f;
    ob3d_stream *st = NULL;
    ob3d_error err;
    ob3d_sink out;
    int rc = open_stream(path, &f, &st, &err);
    if (rc != 0) return rc == -1 ? report(&err) : rc;
    ob3d_sink_file(stdout, &out);
    rc = ob3d_stream_to_json(st, &out, &err);
    ob3d_stream_close(st);
    if (f != stdin) fclose(f);
    if (rc == -1 && ferror(stdout)) {  /* standard output failed, not the input */
        stdout_failed();
        return 0;
    }
    return rc == -1 ? report(&err) : 0;
}

/* Decode IN one record at a time and write each item again as it comes. */
static int restream(const char *in, const char *to) {
    FILE *f;
    output o;
    ob3d_stream *st = NULL;
    ob3d_error err;
    ob3d_sink sink;
    int rc = open_stream(in, &f, &st, &err);
    if (rc != 0) return rc == -1 ? report(&err) : rc;
    if (open_output(&o, to) != 0) {
        int code = errno;
        ob3d_stream_close(st);
        if (f != stdin) fclose(f);
        return io_error(to, "write", code);
    }
    ob3d_sink_file(o.f, &sink);
    rc = copy_items(st, &sink, &err);
    ob3d_stream_close(st);
    if (f != stdin) fclose(f);
    if (rc == -1) {
        int written = o.f == stdout ? ferror(stdout) : ferror(o.f);
        int code = errno != 0 ? errno : EIO;
        drop_output(&o);
        if (written && o.f == stdout) stdout_failed();
        if (written) return o.f == stdout ? 0 : io_error(to, "write", code);
        return report(&err);
    }
    return finish_output(&o);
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

/* The runs of a bench: run 0 is the warm-up and is not kept.  The figures
 * are printed only once every run has succeeded, so that a file the codec
 * refuses gives its error line and no half-written JSON. */
typedef struct bench_times {
    double *at;
    int count;
} bench_times;

static int times_new(bench_times *t, int repeat) {
    t->count = 0;
    t->at = repeat >= 1 && repeat <= 1000000 ? (double *)malloc(sizeof(double) * (size_t)repeat) : NULL;
    return t->at != NULL ? 0 : -1;
}

static void times_add(bench_times *t, int run, double spent) {
    if (run > 0) t->at[t->count++] = spent;
}

/* The figures as one JSON line (bytes left out when len is 0: streaming never holds the file). */
static int times_print(bench_times *t, const char *op, size_t len) {
    int k;
    printf("{\"op\": \"%s\", ", op);
    if (len != 0) printf("\"bytes\": %lu, ", (unsigned long)len);
    printf("\"times\": [");
    for (k = 0; k < t->count; k++) printf("%s%.9f", k ? ", " : "", t->at[k]);
    printf("], \"peak_rss_mib\": %.2f}\n", peak_rss_mib());
    free(t->at);
    return 0;
}

static int times_fail(bench_times *t, int rc) {
    free(t->at);
    return rc;
}

/* One streaming decode that visits every item; the file is read through the
 * stream, never whole, so peak memory is the stream's own. */
static int stream_all(const char *path, ob3d_error *err) {
    FILE *f;
    ob3d_stream *st = NULL;
    ob3d_item item;
    int rc = open_stream(path, &f, &st, err);
    if (rc != 0) return rc;
    while ((rc = ob3d_stream_next(st, &item, err)) == 1) {
    }
    ob3d_stream_close(st);
    if (f != stdin) fclose(f);
    return rc;
}

/* Streaming decode (op stream), or streaming decode into the streaming
 * encoder writing FILE.copy (op restream), neither holding the file whole. */
static int bench_stream(const char *path, const char *op, int repeat) {
    ob3d_error err;
    bench_times t;
    int r, rc;
    char copy[4096];
    if (strlen(path) + 6 > sizeof copy || times_new(&t, repeat) != 0) return usage();
    snprintf(copy, sizeof copy, "%s.copy", path);
    for (r = 0; r <= repeat; r++) {
        double t0 = now();
        if (strcmp(op, "stream") == 0) {
            if (stream_all(path, &err) != 0) return times_fail(&t, report(&err));
        } else if ((rc = restream(path, copy)) != 0) {
            return times_fail(&t, rc);
        }
        times_add(&t, r, now() - t0);
    }
    return times_print(&t, op, 0);
}

/* The view's figure: open (checking the whole file) and read every field
 * through it (its digest); the digest goes to stderr so no run is elided. */
static int bench_view(const uint8_t *data, size_t len, int repeat) {
    ob3d_error err;
    ob3d_view v;
    bench_times t;
    uint64_t digest = 0;
    int r;
    if (times_new(&t, repeat) != 0) return usage();
    for (r = 0; r <= repeat; r++) {
        double t0 = now();
        if (ob3d_view_open(data, len, &v, &err) != 0) return times_fail(&t, report(&err));
        digest ^= ob3d_view_digest(&v);
        times_add(&t, r, now() - t0);
    }
    fprintf(stderr, "digest %016llx\n", (unsigned long long)digest);
    return times_print(&t, "view", len);
}

/* `view FILE`: the view's check and digest against whole decode's: the
 * same error line, or the same digest of every value (exit 3 when not). */
static int view_check(const uint8_t *data, size_t len) {
    ob3d_error err;
    ob3d_view v;
    ob3d_doc *doc = NULL;
    uint64_t seen, decoded;
    if (ob3d_view_open(data, len, &v, &err) != 0) return report(&err);
    seen = ob3d_view_digest(&v);
    if (ob3d_decode(data, len, NULL, &doc, &err) != 0) {
        fprintf(stderr, "the view read a file that decode refuses\n");
        report(&err);
        return 3;
    }
    decoded = ob3d_doc_digest(doc);
    ob3d_doc_free(doc);
    if (seen != decoded) {
        fprintf(stderr, "view digest %016llx, decode digest %016llx\n", (unsigned long long)seen,
                (unsigned long long)decoded);
        return 3;
    }
    printf("view ok: %lu chunks, digest %016llx\n", (unsigned long)v.chunk_count, (unsigned long long)seen);
    return 0;
}

/* Time `repeat` runs of decode or encode after one warm-up run.  Encoding
 * times ob3d_encode of a document decoded beforehand (outside the timing). */
static int bench(const uint8_t *data, size_t len, const char *op, int repeat) {
    ob3d_error err;
    ob3d_doc *doc = NULL;
    bench_times t;
    int r, encode = strcmp(op, "encode") == 0;
    if (strcmp(op, "view") == 0) return bench_view(data, len, repeat);
    if (!encode && strcmp(op, "decode") != 0) return usage();
    if (times_new(&t, repeat) != 0) return usage();
    if (encode && ob3d_decode(data, len, NULL, &doc, &err) != 0) return times_fail(&t, report(&err));
    for (r = 0; r <= repeat; r++) {
        double t0 = now(), t1;
        if (encode) {
            ob3d_buf out = {NULL, 0, 0, 0};
            if (ob3d_encode(doc, &out, &err) != 0) {
                ob3d_doc_free(doc);
                return times_fail(&t, report(&err));
            }
            t1 = now();
            ob3d_buf_free(&out);
        } else {
            ob3d_doc *d = NULL;
            if (ob3d_decode(data, len, NULL, &d, &err) != 0) return times_fail(&t, report(&err));
            t1 = now();
            ob3d_doc_free(d);
        }
        times_add(&t, r, t1 - t0);
    }
    ob3d_doc_free(doc);
    return times_print(&t, op, len);
}

/* Each finding's line on stdout; 1 when one is an error, 0 when none is, -1 with err set. */
static int validate_lines(const ob3d_doc *doc, ob3d_error *err) {
    ob3d_findings findings;
    ob3d_buf text = {NULL, 0, 0, 0};
    size_t k;
    int errors = 0;
    if (ob3d_validate(doc, &findings, err) != 0) return -1;
    if (ob3d_findings_text(&findings, &text) == 0) put(text.data, text.len);
    for (k = 0; k < findings.count; k++) errors += strcmp(findings.items[k].severity, "error") == 0;
    ob3d_buf_free(&text);
    ob3d_findings_free(&findings);
    return errors ? EXIT_INVALID : 0;
}

static const char USAGE[] =
    "usage: ob3d-c decode FILE [--lenient]    OB3D-JSON of FILE on stdout; --lenient keeps unreadable chunks raw\n"
    "       ob3d-c encode FILE.json -o OUT    the file OB3D-JSON describes, written to OUT\n"
    "       ob3d-c validate FILE              the file's meaning-level findings, a line each (exit 1 on an error)\n"
    "       ob3d-c view FILE                  check FILE through the zero-copy view: decode's error line, or its\n"
    "                                         digest of every value, which must be decode's (exit 3 when not)\n"
    "       ob3d-c stream FILE                as decode, one record at a time, in bounded memory\n"
    "       ob3d-c restream IN OUT            IN through the streaming decoder and encoder into OUT\n"
    "       ob3d-c bench FILE decode|encode|view|stream|restream N   time N runs; JSON on stdout\n"
    "       ob3d-c serve                      the conformance testee protocol on stdin/stdout\n"
    "       ob3d-c --help | --version\n"
    "FILE, IN and OUT may be - for standard input or output.\n"
    "Exit status: 0 done, 1 an invalid file or document, 2 a usage or I/O error.\n";

static int usage(void) {
    fputs(USAGE, stderr);
    return EXIT_USAGE;
}

/* ------------------------------------------------------------ arguments */

/* Each command: its operands, and the options it takes. Options may stand
 * anywhere after the command, "--" ends them, "-" is an operand (standard input or
 * output); anything else that starts with "-" is an unknown option. The same table,
 * rules and lines are ob3d-rs's and ob3d-ts's (docs/cli.md). */
typedef struct command {
    const char *name;
    int operands;
    const char *takes; /* the operands, as the usage names them */
    int lenient;       /* takes --lenient */
    int out;           /* needs -o OUT */
} command;

static const command COMMANDS[] = {
    {"decode", 1, "FILE", 1, 0},      {"encode", 1, "FILE.json", 0, 1},  {"validate", 1, "FILE", 0, 0},
    {"view", 1, "FILE", 0, 0},        {"stream", 1, "FILE", 0, 0},       {"restream", 2, "IN OUT", 0, 0},
    {"bench", 3, "FILE OP N", 0, 0},  {"serve", 0, "nothing", 0, 0},
};

typedef struct args {
    const command *cmd;
    const char *operand[3];
    int operands;
    int lenient;
    int help;
    const char *out;
    int runs; /* bench's N */
} args;

/* One line saying what was wrong with the arguments; exit 2. */
static int bad_args(const char *cmd, const char *what, const char *arg) {
    fprintf(stderr, "ob3d-c %s: %s%s (ob3d-c --help says how)\n", cmd, what, arg);
    return EXIT_USAGE;
}

/* 0 with a filled in, or the exit status after the line that says what is wrong. */
static int parse_args(int argc, char **argv, args *a) {
    int i, options = 1;
    size_t k;
    memset(a, 0, sizeof *a);
    for (k = 0; k < sizeof COMMANDS / sizeof COMMANDS[0]; k++)
        if (strcmp(argv[1], COMMANDS[k].name) == 0) a->cmd = &COMMANDS[k];
    if (a->cmd == NULL) {
        fprintf(stderr, "ob3d-c: no command %s (ob3d-c --help lists them)\n", argv[1]);
        return EXIT_USAGE;
    }
    for (i = 2; i < argc; i++) {
        const char *s = argv[i];
        if (options && strcmp(s, "--") == 0) {
            options = 0;
        } else if (options && s[0] == '-' && s[1] != '\0') {
            if (strcmp(s, "--help") == 0 || strcmp(s, "-h") == 0) {
                a->help = 1;
            } else if (a->cmd->lenient && strcmp(s, "--lenient") == 0) {
                a->lenient = 1;
            } else if (a->cmd->out && strcmp(s, "-o") == 0) {
                if (i + 1 >= argc) return bad_args(a->cmd->name, "-o needs the file to write", "");
                a->out = argv[++i];
            } else {
                return bad_args(a->cmd->name, "unknown option ", s);
            }
        } else if (a->operands == a->cmd->operands) {
            return bad_args(a->cmd->name, "one argument too many: ", s);
        } else {
            a->operand[a->operands++] = s;
        }
    }
    if (a->help) return 0;
    if (a->operands < a->cmd->operands) return bad_args(a->cmd->name, "takes ", a->cmd->takes);
    if (a->cmd->out && a->out == NULL) return bad_args(a->cmd->name, "needs -o OUT", "");
    if (strcmp(a->cmd->name, "bench") == 0) {
        const char *op = a->operand[1], *n = a->operand[2];
        char *end = NULL;
        long runs;
        if (strcmp(op, "decode") != 0 && strcmp(op, "encode") != 0 && strcmp(op, "view") != 0 &&
            strcmp(op, "stream") != 0 && strcmp(op, "restream") != 0)
            return bad_args("bench", "OP is decode, encode, view, stream or restream, not ", op);
        errno = 0;
        runs = strtol(n, &end, 10);
        if (errno != 0 || end == n || *end != '\0' || runs < 1 || runs > 1000000)
            return bad_args("bench", "N is a whole number of runs from 1 to 1000000, not ", n);
        a->runs = (int)runs;
    }
    return 0;
}

static int run(int argc, char **argv) {
    uint8_t *data = NULL;
    size_t len = 0;
    ob3d_doc *doc = NULL;
    ob3d_error err;
    ob3d_buf out = {NULL, 0, 0, 0};
    args a;
    const char *name, *file;
    int rc;
    if (argc == 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)) {
        fputs(USAGE, stdout);
        return 0;
    }
    if (argc == 2 && strcmp(argv[1], "--version") == 0) {
        printf("ob3d-c %s (schema %s %s)\nschema digest %s\n", ob3d_version(), OB3D_SCHEMA_NAME, OB3D_SCHEMA_VERSION,
               OB3D_SCHEMA_DIGEST);
        return 0;
    }
    if (argc < 2) return usage();
    if ((rc = parse_args(argc, argv, &a)) != 0) return rc;
    if (a.help) {
        fputs(USAGE, stdout);
        return 0;
    }
    name = a.cmd->name;
    file = a.operand[0];
    if (strcmp(name, "serve") == 0) return serve();
    if (strcmp(name, "stream") == 0) return stream_json(file);
    if (strcmp(name, "restream") == 0) return restream(file, a.operand[1]);
    if (strcmp(name, "bench") == 0 && (strcmp(a.operand[1], "stream") == 0 || strcmp(a.operand[1], "restream") == 0))
        return bench_stream(file, a.operand[1], a.runs);
    if (read_file(file, &data, &len) != 0) return io_error(file, "read", errno);
    if (strcmp(name, "bench") == 0) {
        rc = bench(data, len, a.operand[1], a.runs);
        free(data);
        return rc;
    }
    if (strcmp(name, "decode") == 0) {
        ob3d_options options;
        options.lenient = a.lenient;
        rc = ob3d_decode(data, len, &options, &doc, &err);
        if (rc == 0) rc = ob3d_to_json(doc, &out);
        if (rc == 0) put(out.data, out.len);
    } else if (strcmp(name, "view") == 0) {
        rc = view_check(data, len);
    } else if (strcmp(name, "validate") == 0) {
        rc = ob3d_decode(data, len, NULL, &doc, &err);
        if (rc == 0) rc = validate_lines(doc, &err);
    } else { /* encode */
        rc = ob3d_from_json(data, len, &doc, &err);
        if (rc == 0) rc = ob3d_encode(doc, &out, &err);
        if (rc == 0) {
            output o;
            if (open_output(&o, a.out) != 0) {
                rc = io_error(a.out, "write", errno);
            } else if (fwrite(out.data, 1, out.len, o.f) != out.len) {
                int code = errno;
                drop_output(&o);
                rc = io_error(a.out, "write", code);
            } else {
                rc = finish_output(&o);
            }
        }
    }
    if (rc == -1) rc = report(&err);
    ob3d_buf_free(&out);
    ob3d_doc_free(doc);
    free(data);
    return rc;
}

int main(int argc, char **argv) {
    return end_stdout(run(argc, argv));
}
