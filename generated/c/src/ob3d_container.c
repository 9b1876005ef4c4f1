/* Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
 * Copied from generator/ob3dgen/targets/c/runtime/ob3d_container.c. */
/* The IFF container walk, shared by the decoder, the view and the stream
 * reader (ob3d_container.h).  Every message is the catalog's
 * (ob3d_messages.h, generated), so all codecs word a framing error alike. */
#include "ob3d_container.h"
#include "ob3d_messages.h" /* generated: the catalog's decode messages */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void ob3d_describe_id(const uint8_t *id, char out[16]) {
    int printable = 1, k;
    for (k = 0; k < 4; k++) printable &= id[k] >= 0x20 && id[k] <= 0x7E;
    if (printable) {
        memcpy(out, id, 4);
        out[4] = '\0';
    } else {
        snprintf(out, 16, "0x%02x%02x%02x%02x", id[0], id[1], id[2], id[3]);
    }
}

int ob3d_check_form(const ob3d_container *c, const uint8_t *head, uint64_t len, uint64_t *end, ob3d_error *err) {
    uint32_t form_size;
    char a[16], b[16], start[40];
    if (len < 12) return ob3d_m_form_short(err, 0, "/container", len);
    if (memcmp(head, c->form_id, 4) != 0) {
        ob3d_describe_id(head, a);
        /* the other IFF-85 groups (and the 64-bit FOR4) name their type too */
        if (memcmp(head, "LIST", 4) == 0 || memcmp(head, "CAT ", 4) == 0 || memcmp(head, "FOR4", 4) == 0) {
            ob3d_describe_id(head + 8, b);
            snprintf(start, sizeof start, "%s %s", a, b);
            return ob3d_m_form_not_iff(err, 0, "/container", start);
        }
        return ob3d_m_form_not_iff(err, 0, "/container", a);
    }
    form_size = ob3d_get_be32(head + 4);
    if (form_size < 4) return ob3d_m_form_size_small(err, 4, "/container", form_size);
    if (memcmp(head + 8, c->form_type, 4) != 0) {
        ob3d_describe_id(head + 8, a);
        return ob3d_m_form_other_type(err, 8, "/container", a);
    }
    *end = 8u + (uint64_t)form_size;
    if (len < *end) return ob3d_m_form_size_past(err, 4, "/container", form_size, *end - len);
    if (len > *end) return ob3d_m_form_trailing(err, *end, "/container", len - *end);
    return 0;
}

int ob3d_check_head(const uint8_t *head, uint64_t pos, uint64_t end, uint32_t *size, uint64_t *next,
                    ob3d_error *err) {
    uint64_t body;
    char a[16];
    if (end - pos < 8) return ob3d_m_chunk_stray(err, pos, "/container", end - pos);
    *size = ob3d_get_be32(head + 4);
    body = pos + 8;
    ob3d_describe_id(head, a);
    if ((uint64_t)*size > end - body) return ob3d_m_chunk_size_past(err, pos + 4, "/container", a, *size);
    *next = body + *size;
    if (*size & 1u) {
        if (*next >= end) return ob3d_m_chunk_pad_missing(err, *next, "/container", a);
        (*next)++;
    }
    return 0;
}

int ob3d_is_pref(const ob3d_container *c, const uint8_t *id) { return memcmp(id, c->pref_id, 4) == 0; }

int ob3d_walk_heads(const ob3d_container *c, const uint8_t *buf, uint64_t end, ob3d_chunk_head *heads,
                    uint32_t *count, long *pref_index, uint64_t *pref_pos, ob3d_error *err) {
    uint64_t pos = 12;
    *count = 0;
    *pref_index = -1;
    while (pos < end) {
        uint32_t size = 0;
        uint64_t next = 0;
        if (ob3d_check_head(buf + pos, pos, end, &size, &next, err) != 0) return -1;
        if (ob3d_is_pref(c, buf + pos)) {
            if (*pref_index >= 0) return ob3d_m_pref_second(err, pos, c->pref_path);
            *pref_index = (long)*count;
            *pref_pos = pos;
        }
        if (heads != NULL) {
            heads[*count].pos = (size_t)pos;
            heads[*count].body = (size_t)pos + 8u;
            heads[*count].size = size;
        }
        (*count)++;
        pos = next;
    }
    return 0;
}

int ob3d_wr_count(ob3d_buf *b, uint64_t n, unsigned size, const char *field, ob3d_error *err) {
    if (size < 8u && n >> (8u * size) != 0) {
        return ob3d_m_model_int_range(err, field, (int64_t)n, 8u * size, "unsigned");
    }
    if (size == 4u) ob3d_buf_u32(b, (uint32_t)n);
    else if (size == 2u) ob3d_buf_u16(b, (uint16_t)n);
    else ob3d_buf_u8(b, (uint8_t)n);
    return 0;
}

int ob3d_leftover(ob3d_reader *r, const char *path) {
    return ob3d_m_records_leftover(r->err, r->pos, path, (uint64_t)(r->end - r->pos));
}

/* ------------------------------------------------------------ the whole-file decode */

static int add_warning(ob3d_doc *doc, uint32_t capacity, const char *text) {
    size_t len = strlen(text);
    char *copy = (char *)ob3d_arena_alloc(doc->arena, len + 1);
    if (copy == NULL || doc->warning_count >= capacity) return -1;
    memcpy(copy, text, len + 1);
    doc->warnings[doc->warning_count++] = copy;
    return 0;
}

int ob3d_decode_chunks(const ob3d_container *c, const ob3d_file_decoders *d, const uint8_t *buf, size_t len,
                       int lenient, ob3d_doc *doc, ob3d_error *err) {
    uint32_t n = 0, k;
    uint64_t end = 0, pref_pos = 0;
    size_t cap;
    long pref_index = -1;
    ob3d_chunk_head *heads = NULL;
    ob3d_settings settings;
    char a[16];
    int rc = -1;
    ob3d_reader r;

    if (ob3d_check_form(c, buf, len, &end, err) != 0) return -1;

    /* the walk over every chunk header (R4, R27); at most one chunk per 8 bytes */
    cap = (size_t)(end - 12u) / 8u + 1u;
    heads = (ob3d_chunk_head *)malloc(cap * sizeof(ob3d_chunk_head));
    if (heads == NULL) return ob3d_fail(err, OB3D_ERR_TOO_LARGE, 0, "/container", "out of memory");
    if (ob3d_walk_heads(c, buf, end, heads, &n, &pref_index, &pref_pos, err) != 0) goto done;

    doc->chunks = (ob3d_chunk *)ob3d_arena_array(doc->arena, n ? n : 1u, sizeof(ob3d_chunk));
    doc->warnings = (const char **)ob3d_arena_array(doc->arena, n ? n : 1u, sizeof(char *));
    if (doc->chunks == NULL || doc->warnings == NULL) {
        ob3d_fail(err, OB3D_ERR_TOO_LARGE, 0, "/container", "out of memory");
        goto done;
    }
    memset(doc->chunks, 0, (n ? n : 1u) * sizeof(ob3d_chunk));
    doc->count = n;
    d->defaults(&settings);
    r.buf = buf;
    r.arena = doc->arena;
    r.err = err;
    r.starved = 0;
    if (pref_index >= 0) {
        ob3d_chunk_head *h = &heads[pref_index];
        r.pos = h->body;
        r.end = r.limit = h->body + h->size;
        if (d->pref(&r, h->body, &doc->chunks[pref_index], &settings) != 0) goto done;
    }
    for (k = 0; k < n; k++) {
        ob3d_chunk_head *h = &heads[k];
        ob3d_chunk *ch = &doc->chunks[k];
        ob3d_chunk_decoder decode;
        ob3d_chunk_kind kind;
        if ((long)k == pref_index) continue;
        memcpy(ch->id, buf + h->pos, 4);
        decode = d->chunk(buf + h->pos, &kind);
        if (decode != NULL) {
            r.pos = h->body;
            r.end = r.limit = h->body + h->size;
            ch->kind = kind;
            if (decode(&r, &settings, ch) == 0) continue;
            if (!lenient) goto done;
            {
                char line[1024], note[1200];
                ob3d_error_format(err, line, sizeof line);
                ob3d_describe_id(buf + h->pos, a);
                snprintf(note, sizeof note, "chunk %lu (%s) kept verbatim: %s", (unsigned long)k, a, line);
                memset(err, 0, sizeof *err);
                if (add_warning(doc, n, note) != 0) {
                    ob3d_fail(err, OB3D_ERR_TOO_LARGE, 0, "/container", "out of memory");
                    goto done;
                }
            }
        }
        {
            uint8_t *copy = (uint8_t *)ob3d_arena_alloc(doc->arena, h->size ? h->size : 1u);
            if (copy == NULL) {
                ob3d_fail(err, OB3D_ERR_TOO_LARGE, 0, "/container", "out of memory");
                goto done;
            }
            if (h->size) memcpy(copy, buf + h->body, h->size);
            ch->kind = OB3D_CHUNK_RAW;
            ch->u.raw.len = h->size;
            ch->u.raw.data = copy;
        }
    }
    rc = 0;
done:
    free(heads);
    return rc;
}

/* ------------------------------------------------------------ the stream reader's walk */

void ob3d_walk_close(ob3d_walk *w) {
    ob3d_source_close(&w->src);
    ob3d_window_free(&w->win);
    ob3d_arena_free(w->keep);
    ob3d_arena_free(w->scratch);
    w->keep = w->scratch = NULL;
}

int ob3d_walk_open(ob3d_walk *w, const ob3d_container *c, ob3d_source *src, ob3d_error *err) {
    uint8_t head[12];
    uint64_t pos;
    size_t got;
    memset(w, 0, sizeof *w);
    w->src = *src; /* the walk owns the source from here on */
    src->ctx = NULL;
    w->win.src = &w->src;
    w->pref_index = -1;
    w->keep = ob3d_arena_new();
    w->scratch = ob3d_arena_new();
    if (w->keep == NULL || w->scratch == NULL) {
        ob3d_fail(err, OB3D_ERR_TOO_LARGE, 0, "/container", "out of memory");
        goto fail;
    }
    got = w->src.read_at(w->src.ctx, 0, head, 12);
    if (got < 12 && got != w->src.size) {
        ob3d_m_source_failed(err, got, "/container");
        goto fail;
    }
    if (ob3d_check_form(c, head, w->src.size, &w->end, err) != 0) goto fail;
    /* the walk (R27) reads every header before any content; it keeps only
     * where PREF is, so its memory does not grow with the file */
    for (pos = 12; pos < w->end;) {
        uint64_t next = 0;
        uint32_t size = 0;
        size_t want = w->end - pos < 8 ? (size_t)(w->end - pos) : 8u;
        if (w->src.read_at(w->src.ctx, pos, head, want) != want) {
            ob3d_m_source_failed(err, pos, "/container");
            goto fail;
        }
        if (ob3d_check_head(head, pos, w->end, &size, &next, err) != 0) goto fail;
        if (ob3d_is_pref(c, head)) {
            if (w->pref_index >= 0) {
                ob3d_m_pref_second(err, pos, c->pref_path);
                goto fail;
            }
            w->pref_index = (long)w->chunk_index;
            w->pref_body = pos + 8;
            w->pref_size = size;
        }
        w->chunk_index++;
        pos = next;
    }
    w->chunk_index = 0;
    w->next_head = 12;
    return 0;
fail:
    ob3d_walk_close(w);
    return -1;
}

int ob3d_walk_load(ob3d_walk *w, uint64_t at, uint32_t size, ob3d_arena *arena, ob3d_reader *r, ob3d_error *err) {
    if (ob3d_window_load(&w->win, at, size, err) != 0) return ob3d_walk_fail(w, err);
    ob3d_walk_reader(w, at, at + size, r, err);
    r->arena = arena;
    return 0;
}

int ob3d_walk_fail(ob3d_walk *w, ob3d_error *err) {
    w->failed = 1;
    w->failure = *err;
    return -1;
}

int ob3d_walk_window_fail(ob3d_walk *w, ob3d_error *err) {
    if (err->has_offset) err->offset += w->win.base;
    return ob3d_walk_fail(w, err);
}

int ob3d_walk_next_chunk(ob3d_walk *w, uint8_t id[4], uint64_t *offset, uint32_t *size, ob3d_error *err) {
    uint8_t head[8];
    if (w->next_head >= w->end) return 0;
    /* the walk has checked every header already */
    if (w->src.read_at(w->src.ctx, w->next_head, head, 8) != 8) {
        ob3d_m_source_failed(err, w->next_head, "/container");
        return ob3d_walk_fail(w, err);
    }
    memcpy(id, head, 4);
    *size = ob3d_get_be32(head + 4);
    *offset = w->next_head;
    w->next_head += 8u + (uint64_t)*size + (*size & 1u);
    w->chunk_index++;
    ob3d_arena_reset(w->scratch);
    return 1;
}

int ob3d_walk_begin_records(ob3d_walk *w, uint64_t body, uint32_t size, unsigned count_size, size_t min_size,
                            const char *path, const char *count_path, const char *count_name, ob3d_error *err) {
    ob3d_reader r;
    size_t want = size < OB3D_STREAM_WINDOW ? size : OB3D_STREAM_WINDOW;
    if (ob3d_window_load(&w->win, body, want, err) != 0) return ob3d_walk_fail(w, err);
    ob3d_walk_reader(w, body, body + size, &r, err);
    if (ob3d_rd_count(&r, count_size, &w->count, count_path) != 0 ||
        ob3d_rd_check_count(&r, w->count, min_size, path, count_name) != 0)
        return ob3d_walk_window_fail(w, err);
    w->records_path = path;
    w->next_record = 0;
    w->rec_pos = body + count_size;
    w->body_end = body + size;
    return 0;
}

int ob3d_walk_end_records(ob3d_walk *w, ob3d_error *err) {
    if (w->rec_pos != w->body_end) {
        ob3d_m_records_leftover(err, w->rec_pos, w->records_path, w->body_end - w->rec_pos);
        return ob3d_walk_fail(w, err);
    }
    return 0;
}

int ob3d_walk_fill(ob3d_walk *w, int grow, ob3d_error *err) {
    uint64_t left = w->body_end - w->rec_pos;
    size_t want = left < OB3D_STREAM_WINDOW ? (size_t)left : OB3D_STREAM_WINDOW;
    if (grow) {
        /* the record runs past the window: hold more of it (it is decoded again) */
        size_t held = w->win.len - (size_t)(w->rec_pos - w->win.base);
        size_t more = held > SIZE_MAX / 2 ? SIZE_MAX : held * 2;
        if (more < OB3D_STREAM_WINDOW) more = OB3D_STREAM_WINDOW;
        if (more > left) more = (size_t)left;
        if (ob3d_window_load(&w->win, w->rec_pos, more, err) != 0) return ob3d_walk_fail(w, err);
    } else if (ob3d_window_load(&w->win, w->rec_pos, want, err) != 0) {
        return ob3d_walk_fail(w, err);
    }
    return 0;
}

/* ------------------------------------------------------------ writing */

/* Bytes gathered before they go to the sink. */
#define OB3D_WRITER_FLUSH ((size_t)64 * 1024)

void ob3d_form_header(ob3d_buf *b, const ob3d_container *c, uint32_t size) {
    ob3d_buf_put(b, c->form_id, 4);
    ob3d_buf_u32(b, size);
    ob3d_buf_put(b, c->form_type, 4);
}

size_t ob3d_frame_open(ob3d_buf *b, const char *id) {
    size_t at = b->len;
    ob3d_buf_put(b, id, 4);
    ob3d_buf_u32(b, 0);
    return at;
}

int ob3d_frame_close(ob3d_buf *b, size_t at, ob3d_error *err) {
    size_t size = b->len - at - 8;
    if (size > 0xFFFFFFFFu) {
        b->len = at;
        return ob3d_m_chunk_too_big(err, NULL);
    }
    ob3d_buf_patch_u32(b, at + 4, (uint32_t)size);
    if (size & 1u) ob3d_buf_u8(b, 0);
    return 0;
}

static uint64_t out_pos(const ob3d_out *o) { return o->flushed + o->buf.len; }

static int out_fail(ob3d_out *o) {
    o->failed = 1;
    return -1;
}

/* The error err holds, inside the chunk being written. */
static int in_chunk(const ob3d_out *o, ob3d_error *err) {
    ob3d_err_within(err, "/chunks/%lu", (unsigned long)o->chunks);
    return -1;
}

int ob3d_out_flush(ob3d_out *o, size_t threshold, ob3d_error *err) {
    if (o->buf.failed) {
        ob3d_fail_model(err, NULL, "out of memory");
        return out_fail(o);
    }
    if (o->buf.len < threshold || o->buf.len == 0) return 0;
    if (o->sink.write(o->sink.ctx, o->buf.data, o->buf.len) != 0) {
        ob3d_fail_io(err, "the sink failed while writing");
        return out_fail(o);
    }
    o->flushed += o->buf.len;
    o->buf.len = 0;
    return 0;
}

/* Patch the n-byte (1, 2 or 4) big-endian value at `at`, in the buffer or in the sink. */
static int out_patch(ob3d_out *o, uint64_t at, uint32_t v, unsigned n, ob3d_error *err) {
    uint8_t p[4];
    unsigned k;
    for (k = 0; k < n; k++) p[k] = (uint8_t)(v >> (8u * (n - 1u - k)));
    if (at >= o->flushed) {
        memcpy(o->buf.data + (size_t)(at - o->flushed), p, n);
        return 0;
    }
    if (o->sink.write_at == NULL || o->sink.write_at(o->sink.ctx, o->sink.origin + at, p, n) != 0) {
        ob3d_fail_io(err, "the sink failed while patching a size");
        return out_fail(o);
    }
    return 0;
}

int ob3d_out_open(ob3d_out *o, const ob3d_container *c, const ob3d_sink *sink, uint64_t form_size, ob3d_error *err) {
    memset(o, 0, sizeof *o);
    if (form_size == OB3D_UNKNOWN && sink->write_at == NULL) return ob3d_m_writer_unseekable_form(err, NULL);
    if (form_size != OB3D_UNKNOWN && (form_size < 4 || form_size > 0xFFFFFFFFu)) return ob3d_m_writer_form_size(err, NULL);
    o->sink = *sink;
    o->form_declared = form_size;
    ob3d_form_header(&o->buf, c, form_size == OB3D_UNKNOWN ? 0u : (uint32_t)form_size);
    return 0;
}

int ob3d_out_usable(ob3d_out *o, int in_records, ob3d_error *err) {
    memset(err, 0, sizeof *err);
    if (o->failed) return ob3d_m_writer_failed(err, NULL);
    if (in_records && !o->in_records) return ob3d_m_writer_no_chunk(err, NULL);
    if (!in_records && o->in_records) {
        ob3d_m_writer_chunk_open(err, NULL);
        return in_chunk(o, err);
    }
    return 0;
}

int ob3d_out_chunk_end(ob3d_out *o, size_t at, ob3d_error *err) {
    if (ob3d_frame_close(&o->buf, at, err) != 0) return in_chunk(o, err);
    o->chunks++;
    return ob3d_out_flush(o, OB3D_WRITER_FLUSH, err);
}

int ob3d_out_records_begin(ob3d_out *o, const char *id, unsigned count_size, uint64_t count, uint64_t size,
                           ob3d_error *err) {
    if ((count == OB3D_UNKNOWN || size == OB3D_UNKNOWN) && o->sink.write_at == NULL) {
        ob3d_m_writer_unseekable_chunk(err, NULL);
    } else if (size != OB3D_UNKNOWN && size > 0xFFFFFFFFu) {
        ob3d_m_writer_size_beyond(err, NULL);
    } else if (count != OB3D_UNKNOWN && count > ob3d_count_max(count_size)) {
        ob3d_m_writer_count_beyond(err, NULL, ob3d_count_max(count_size));
    }
    if (err->category != OB3D_ERR_NONE) return in_chunk(o, err);
    o->in_records = 1;
    o->count_size = count_size;
    o->chunk_at = out_pos(o);
    o->size_declared = size;
    o->count_declared = count;
    o->records = 0;
    ob3d_buf_put(&o->buf, id, 4);
    ob3d_buf_u32(&o->buf, size == OB3D_UNKNOWN ? 0u : (uint32_t)size);
    ob3d_wr_count(&o->buf, count == OB3D_UNKNOWN ? 0u : count, count_size, "records", err); /* fits: checked */
    return ob3d_out_flush(o, OB3D_WRITER_FLUSH, err);
}

int ob3d_out_record_room(ob3d_out *o, ob3d_error *err) {
    if (o->count_declared != OB3D_UNKNOWN && o->records >= o->count_declared) {
        ob3d_m_writer_more_records(err, NULL, o->count_declared);
        return in_chunk(o, err);
    }
    if (o->records == ob3d_count_max(o->count_size)) {
        ob3d_m_writer_records_max(err, NULL, ob3d_count_max(o->count_size));
        return in_chunk(o, err);
    }
    return 0;
}

int ob3d_out_record_done(ob3d_out *o, ob3d_error *err) {
    o->records++;
    return ob3d_out_flush(o, OB3D_WRITER_FLUSH, err);
}

int ob3d_out_records_end(ob3d_out *o, ob3d_error *err) {
    uint64_t size = out_pos(o) - o->chunk_at - 8;
    if (size > 0xFFFFFFFFu) {
        ob3d_m_chunk_too_big(err, NULL);
    } else if (o->size_declared != OB3D_UNKNOWN && size != o->size_declared) {
        ob3d_m_writer_bytes_written(err, NULL, size, o->size_declared);
    } else if (o->count_declared != OB3D_UNKNOWN && o->records != o->count_declared) {
        ob3d_m_writer_records_written(err, NULL, o->records, o->count_declared);
    }
    if (err->category != OB3D_ERR_NONE) {
        in_chunk(o, err);
        return out_fail(o);
    }
    if (o->size_declared == OB3D_UNKNOWN && out_patch(o, o->chunk_at + 4, (uint32_t)size, 4u, err) != 0) return -1;
    if (o->count_declared == OB3D_UNKNOWN && out_patch(o, o->chunk_at + 8, o->records, o->count_size, err) != 0)
        return -1;
    if (size & 1u) ob3d_buf_u8(&o->buf, 0);
    o->in_records = 0;
    o->chunks++;
    return ob3d_out_flush(o, OB3D_WRITER_FLUSH, err);
}

int ob3d_out_close(ob3d_out *o, ob3d_error *err) {
    int rc = -1;
    uint64_t size;
    if (ob3d_out_usable(o, 0, err) != 0) goto done;
    size = out_pos(o) - 8;
    if (size > 0xFFFFFFFFu) {
        ob3d_m_form_too_big(err, "chunks");
        goto done;
    }
    if (o->form_declared != OB3D_UNKNOWN && size != o->form_declared) {
        ob3d_m_writer_form_written(err, "chunks", size, o->form_declared);
        goto done;
    }
    if (o->form_declared == OB3D_UNKNOWN && out_patch(o, 4, (uint32_t)size, 4u, err) != 0) goto done;
    rc = ob3d_out_flush(o, 0, err);
done:
    ob3d_buf_free(&o->buf);
    return rc;
}
