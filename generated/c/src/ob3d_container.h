/* Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
 * Copied from generator/ob3dgen/targets/c/runtime/ob3d_container.h. */
/* Internals of the generated C codec's runtime: the IFF container a schema
 * declares, walked the same way by the whole-file decoder, the view, the
 * stream reader and the stream writer.
 *
 * Hand-written and format-agnostic: what a schema decides (the FORM's ID
 * and type, the PREF chunk's ID, how wide a record count is) comes in an
 * ob3d_container or as arguments; what a chunk holds is decoded by the
 * generated code the stream reader calls back.
 */
#ifndef OB3D_CONTAINER_H
#define OB3D_CONTAINER_H

#include "ob3d.h"
#include "ob3d_rt.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What the schema says of its container. */
typedef struct ob3d_container {
    const char *form_id;   /* 4 characters, e.g. "FORM" */
    const char *form_type; /* 4 characters */
    const char *pref_id;   /* the settings chunk's ID */
    const char *pref_path; /* its schema path, for the error of a second one */
} ob3d_container;

/* One chunk header met by the walk. */
typedef struct ob3d_chunk_head {
    size_t pos;
    size_t body;
    uint32_t size;
} ob3d_chunk_head;

/* An ID for messages: its text when printable, else its hex. */
void ob3d_describe_id(const uint8_t *id, char out[16]);

/* R27's first step: the FORM header of an input of len bytes (head holds
 * its first min(len, 12) bytes); the FORM's end, or -1. */
int ob3d_check_form(const ob3d_container *c, const uint8_t *head, uint64_t len, uint64_t *end, ob3d_error *err);

/* One step of the walk over chunk headers (R4, R27): the header at pos
 * (head holds min(8, end - pos) bytes of it); its size and where the next
 * header starts, or -1. */
int ob3d_check_head(const uint8_t *head, uint64_t pos, uint64_t end, uint32_t *size, uint64_t *next,
                    ob3d_error *err);

int ob3d_is_pref(const ob3d_container *c, const uint8_t *id);

/* The walk over every chunk header of the FORM in buf ending at end (R4,
 * R27): each header into heads (when it is not NULL; room for one a 8
 * bytes), their number, and the PREF chunk's index (-1: none) and header
 * offset; a second PREF is an error. */
int ob3d_walk_heads(const ob3d_container *c, const uint8_t *buf, uint64_t end, ob3d_chunk_head *heads,
                    uint32_t *count, long *pref_index, uint64_t *pref_pos, ob3d_error *err);

/* A chunk's decoder: the chunk at r (bounded to it), read with the file's settings, into out. */
typedef int (*ob3d_chunk_decoder)(ob3d_reader *r, const ob3d_settings *s, ob3d_chunk *out);

/* What a whole-file decode needs of the schema (ob3d_codec.c holds its). */
typedef struct ob3d_file_decoders {
    /* the settings chunk at r (bounded to it), whose body starts at body as
     * errors count, into ch, and the settings it gives into s */
    int (*pref)(ob3d_reader *r, uint64_t body, ob3d_chunk *ch, ob3d_settings *s);
    /* the decoder of the schema's chunk with this ID, and its kind; NULL for any other */
    ob3d_chunk_decoder (*chunk)(const uint8_t *id, ob3d_chunk_kind *kind);
    /* the settings of a file without a settings chunk */
    void (*defaults)(ob3d_settings *s);
} ob3d_file_decoders;

/* A whole file's chunks, in file order, into doc (its arena owns them): the
 * walk (R27), the settings chunk first, then every other chunk read with its
 * settings, one the schema does not define kept raw (R3).  Strict, the first
 * problem is the answer; lenient, a chunk whose content cannot be read is
 * kept raw and named in doc's warnings (R17), while framing and settings
 * errors stay fatal.  0, or -1 and *err. */
int ob3d_decode_chunks(const ob3d_container *c, const ob3d_file_decoders *d, const uint8_t *buf, size_t len,
                       int lenient, ob3d_doc *doc, ob3d_error *err);

/* A count of 1, 2 or 4 bytes (the schema's count_type), read into a
 * uint32_t.  This and the end check are inline: every record list has them. */
static inline int ob3d_rd_count(ob3d_reader *r, unsigned size, uint32_t *out, const char *path) {
    uint8_t u8 = 0;
    uint16_t u16 = 0;
    int rc;
    if (size == 4u) return ob3d_rd_u32(r, out, path);
    rc = size == 2u ? ob3d_rd_u16(r, &u16, path) : ob3d_rd_u8(r, &u8, path);
    *out = size == 2u ? u16 : u8;
    return rc;
}

/* The largest count a count field of size bytes holds. */
static inline uint32_t ob3d_count_max(unsigned size) {
    return size >= 4u ? 0xFFFFFFFFu : (uint32_t)((1u << (8u * size)) - 1u);
}

/* A count written size bytes wide; bad-model at field when it does not fit. */
int ob3d_wr_count(ob3d_buf *b, uint64_t n, unsigned size, const char *field, ob3d_error *err);

/* The failure of ob3d_end_check: records-leftover. */
int ob3d_leftover(ob3d_reader *r, const char *path);
/* records-leftover when r has not reached its chunk's end. */
static inline int ob3d_end_check(ob3d_reader *r, const char *path) {
    return r->pos != r->end ? ob3d_leftover(r, path) : 0;
}

/* ------------------------------------------------------------ the stream reader's walk */

/* How far ahead of a record the window is refilled, and its first size:
 * most records are far smaller, and a larger one makes the window grow
 * (ob3d_reader.starved).  The fuzz build makes both tiny, so that nearly
 * every record meets the window's end. */
#ifndef OB3D_STREAM_AHEAD
#define OB3D_STREAM_AHEAD ((size_t)16 * 1024)
#endif
#ifndef OB3D_STREAM_WINDOW
#define OB3D_STREAM_WINDOW ((size_t)256 * 1024)
#endif

/* A FORM read through a source, one chunk header and one record at a time,
 * its memory bounded by the largest record, not the file. */
typedef struct ob3d_walk {
    ob3d_source src;
    ob3d_window win;
    ob3d_arena *keep;    /* what lives as long as the stream (the PREF chunk) */
    ob3d_arena *scratch; /* the current item */
    long pref_index;
    uint64_t pref_body;
    uint32_t pref_size;
    uint64_t end;         /* the FORM's end */
    uint64_t next_head;   /* the next chunk header */
    uint32_t chunk_index; /* of the next chunk */
    int failed;
    ob3d_error failure;
    /* the chunk of records being streamed (the codec knows whether there is one) */
    uint32_t count, next_record;
    uint64_t rec_pos, body_end;
    const char *records_path;
} ob3d_walk;

/* Take the source (the caller's copy is emptied: the walk closes it), check
 * the FORM and walk every header (R27) keeping only where PREF is; -1 with
 * err, the walk closed. */
int ob3d_walk_open(ob3d_walk *w, const ob3d_container *c, ob3d_source *src, ob3d_error *err);
void ob3d_walk_close(ob3d_walk *w);

/* A reader over the window, positioned at file offset at, bounded by limit. */
static inline void ob3d_walk_reader(ob3d_walk *w, uint64_t at, uint64_t limit, ob3d_reader *r, ob3d_error *err) {
    r->buf = w->win.buf;
    r->pos = (size_t)(at - w->win.base);
    r->end = w->win.len;
    r->limit = (size_t)(limit - w->win.base);
    r->arena = w->scratch;
    r->err = err;
    r->starved = 0;
}
/* Load the chunk body [at, at + size) into the window and make r read it (into arena). */
int ob3d_walk_load(ob3d_walk *w, uint64_t at, uint32_t size, ob3d_arena *arena, ob3d_reader *r, ob3d_error *err);

/* The walk's failure, kept for every later call; -1. window_fail first
 * turns an offset inside the window into a file offset. */
int ob3d_walk_fail(ob3d_walk *w, ob3d_error *err);
int ob3d_walk_window_fail(ob3d_walk *w, ob3d_error *err);

/* The next chunk header: 1 with its ID, offset and size (the walk has
 * checked them), 0 at the FORM's end, -1. */
int ob3d_walk_next_chunk(ob3d_walk *w, uint8_t id[4], uint64_t *offset, uint32_t *size, ob3d_error *err);

/* Start the records of the chunk whose body is [body, body + size): read
 * its count (count_size bytes, at least min_size bytes a record); -1. */
int ob3d_walk_begin_records(ob3d_walk *w, uint64_t body, uint32_t size, unsigned count_size, size_t min_size,
                            const char *path, const char *count_path, const char *count_name, ob3d_error *err);

/* The records' end: records-leftover when they did not fill their chunk. */
int ob3d_walk_end_records(ob3d_walk *w, ob3d_error *err);

/* Decode the next record with decode(ctx, reader) (which clears what it
 * fills: it runs again when the record runs past the window); its offset
 * into *offset. -1, kept, when it fails.  Inline, so that the codec's own
 * decoder is called directly: it is most of what a stream does. */
typedef int (*ob3d_record_decoder)(void *ctx, ob3d_reader *r);
/* Make the window hold the record at rec_pos: from it on, or, when grow
 * is set, twice what it held (the record ran past it); -1, kept. */
int ob3d_walk_fill(ob3d_walk *w, int grow, ob3d_error *err);
static inline int ob3d_walk_record(ob3d_walk *w, ob3d_record_decoder decode, void *ctx, uint64_t *offset,
                                   ob3d_error *err) {
    ob3d_reader r;
    uint64_t left = w->body_end - w->rec_pos;
    size_t want = left < OB3D_STREAM_WINDOW ? (size_t)left : OB3D_STREAM_WINDOW;
    size_t ahead = want < OB3D_STREAM_AHEAD ? want : OB3D_STREAM_AHEAD;
    if (w->rec_pos < w->win.base || w->rec_pos - w->win.base > w->win.len ||
        w->win.len - (size_t)(w->rec_pos - w->win.base) < ahead) {
        if (ob3d_walk_fill(w, 0, err) != 0) return -1;
    }
    for (;;) {
        ob3d_arena_reset(w->scratch);
        ob3d_walk_reader(w, w->rec_pos, w->body_end, &r, err);
        if (decode(ctx, &r) == 0) break;
        if (!r.starved) return ob3d_walk_window_fail(w, err);
        if (ob3d_walk_fill(w, 1, err) != 0) return -1;
    }
    *offset = w->rec_pos;
    w->rec_pos = w->win.base + r.pos;
    w->next_record++;
    return 0;
}

/* ------------------------------------------------------------ writing */

/* The container's FORM header, with ckSize size, appended to b. */
void ob3d_form_header(ob3d_buf *b, const ob3d_container *c, uint32_t size);
/* A chunk header whose size is to come, appended to b; where it starts. */
size_t ob3d_frame_open(ob3d_buf *b, const char *id);
/* The chunk opened at `at` ends here: its size patched in, its pad byte
 * added; chunk-too-big, and b cut back to `at`, past 32 bits. */
int ob3d_frame_close(ob3d_buf *b, size_t at, ob3d_error *err);

/* The stream writer's framing: the FORM header, chunk headers and record
 * counts, sizes patched in where they were not declared, bytes gathered
 * before they go to the sink.  The codec encodes what goes between. */
typedef struct ob3d_out {
    ob3d_sink sink;
    ob3d_buf buf;     /* written, not yet given to the sink */
    uint64_t flushed; /* given to the sink */
    uint64_t form_declared;
    uint32_t chunks;
    int failed;
    /* the chunk of records being written */
    int in_records;
    unsigned count_size;
    uint64_t chunk_at, size_declared, count_declared;
    uint32_t records;
} ob3d_out;

/* Check the declared FORM size against the sink and write the FORM header; -1. */
int ob3d_out_open(ob3d_out *o, const ob3d_container *c, const ob3d_sink *sink, uint64_t form_size, ob3d_error *err);
/* err cleared; -1 when the writer failed before or is (in_records) or is
 * not (!in_records) inside a chunk of records. */
int ob3d_out_usable(ob3d_out *o, int in_records, ob3d_error *err);
/* Give the sink what was gathered once it reaches threshold bytes; -1 (failed). */
int ob3d_out_flush(ob3d_out *o, size_t threshold, ob3d_error *err);
/* The chunk whose header was written at `at` (ob3d_frame_open) is done; -1 (at /chunks/N). */
int ob3d_out_chunk_end(ob3d_out *o, size_t at, ob3d_error *err);
/* Open a chunk of count records (count_size bytes wide) and size bytes,
 * either OB3D_UNKNOWN where the sink can patch; -1 (at /chunks/N). */
int ob3d_out_records_begin(ob3d_out *o, const char *id, unsigned count_size, uint64_t count, uint64_t size,
                           ob3d_error *err);
/* Whether one more record may be written; -1 (at /chunks/N). */
int ob3d_out_record_room(ob3d_out *o, ob3d_error *err);
/* One record was written; gather or flush. */
int ob3d_out_record_done(ob3d_out *o, ob3d_error *err);
/* Close the chunk of records: its size and count checked or patched; -1 (failed). */
int ob3d_out_records_end(ob3d_out *o, ob3d_error *err);
/* Check and patch the FORM's size and flush; the writer's memory freed either way. */
int ob3d_out_close(ob3d_out *o, ob3d_error *err);

#ifdef __cplusplus
}
#endif

#endif
