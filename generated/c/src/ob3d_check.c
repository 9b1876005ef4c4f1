/* Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
 * Copied from generator/ob3dgen/targets/c/runtime/ob3d_check.c. */
/* The validation runtime (ob3d_check.h): chunk rules, each record's tags in
 * file order, the indices and the loops, as the Python and Rust codecs do
 * it. Findings are sorted by (offset, phase, order made), which is the
 * stable sort by offset of the phases one after another. Index values are
 * checked as they are met (every record count is known before the walk), and
 * only the links that can make a loop are kept, so memory grows with the
 * findings and the records, never with the values. */
#include "ob3d_check.h"
#include "ob3d_rt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { PHASE_CHUNKS = 1, PHASE_WALK = 2, PHASE_INDEX = 3, PHASE_CYCLES = 4 };

typedef struct finding {
    uint64_t offset;
    int phase;
    size_t seq;
    ob3d_finding f;
} finding;

typedef struct keyset {
    uint64_t *items;
    size_t count, cap;
} keyset;

typedef struct link {
    size_t group; /* its (target chunk, site) group, in the order first met */
    uint64_t home;  /* the record it stands in, counted over its chunk ID (R4a) */
    uint64_t value; /* the record it names */
    size_t seq;
    uint32_t ci;
    int64_t ri, ti;
    int site;
} link;

struct ob3d_vstate {
    const ob3d_vtables *t;
    const ob3d_vsizes *sizes;
    const ob3d_doc *doc;
    ob3d_settings settings;
    const int *kinds;   /* per document chunk: its schema chunk index, or -1 */
    uint64_t *total;    /* per schema chunk: records over all its chunks (R4a) */
    uint8_t *present;   /* per schema chunk: a chunk of it is in the file */
    uint64_t *base;     /* per document chunk: the R4a index of its first record */
    keyset *keys;       /* per key field: the values the target's records hold */
    keyset *steps;      /* per point rule: (number, step, order met) triples of the basis records */
    finding *found;
    size_t found_count, found_cap, seq;
    link *links;
    size_t link_count, link_cap;
    int *groups; /* (target, site) pairs met, as 2 ints each */
    size_t group_count, group_cap;
    uint64_t *chunk_at;   /* per document chunk: its offset, worked out when a finding needs it */
    uint64_t **record_at; /* per document chunk: its records' offsets, likewise */
    uint32_t *seen;       /* per tag: the record number it was last seen in */
    uint32_t record_number;
    uint32_t ci;
    int64_t ri;
    int has_time;
    double time;
    int failed;
};

static void *grow(void *p, size_t *cap, size_t need, size_t size, int *failed) {
    size_t n = *cap ? *cap : 16;
    void *q;
    if (need <= *cap) return p;
    while (n < need) n *= 2;
    q = realloc(p, n * size);
    if (!q) {
        *failed = 1;
        return p;
    }
    *cap = n;
    return q;
}

static char *copy_text(const char *s, size_t n, int *failed) {
    char *out = (char *)malloc(n + 1);
    if (!out) {
        *failed = 1;
        return NULL;
    }
    memcpy(out, s, n);
    out[n] = '\0';
    return out;
}

/* A catalog text with each {name} of `names` replaced by its value. */
static char *fill(const char *text, const char *const *names, const char *const *values, size_t n, int *failed) {
    ob3d_buf b = {NULL, 0, 0, 0};
    char *out;
    while (*text) {
        const char *close = *text == '{' ? strchr(text, '}') : NULL;
        size_t k, done = 0;
        if (close) {
            for (k = 0; k < n; k++) {
                size_t len = strlen(names[k]);
                if ((size_t)(close - text - 1) == len && memcmp(text + 1, names[k], len) == 0) {
                    ob3d_buf_str(&b, values[k]);
                    text = close + 1;
                    done = 1;
                    break;
                }
            }
        }
        if (!done) ob3d_buf_u8(&b, (uint8_t)*text++);
    }
    out = b.failed ? NULL : copy_text(b.data ? (const char *)b.data : "", b.len, failed);
    if (b.failed) *failed = 1;
    ob3d_buf_free(&b);
    return out;
}

int ob3d_v_close(ob3d_vstate *v, ob3d_findings *out, ob3d_error *err);

ob3d_vstate *ob3d_v_open(const ob3d_vtables *t, const ob3d_vsizes *sizes, const ob3d_doc *doc, const int *kinds) {
    ob3d_vstate *v = (ob3d_vstate *)calloc(1, sizeof *v);
    uint32_t ci;
    ob3d_error err;
    if (!v) return NULL;
    v->t = t;
    v->sizes = sizes;
    v->doc = doc;
    v->kinds = kinds;
    v->total = (uint64_t *)calloc(t->chunk_count + 1, sizeof *v->total);
    v->present = (uint8_t *)calloc(t->chunk_count + 1, 1);
    v->base = (uint64_t *)calloc((size_t)doc->count + 1, sizeof *v->base);
    v->keys = (keyset *)calloc(t->key_count + 1, sizeof *v->keys);
    v->steps = (keyset *)calloc(t->point_count + 1, sizeof *v->steps);
    v->chunk_at = NULL;
    v->record_at = (uint64_t **)calloc((size_t)doc->count + 1, sizeof *v->record_at);
    v->seen = (uint32_t *)calloc(t->tag_count + 1, sizeof *v->seen);
    if (!v->total || !v->present || !v->base || !v->keys || !v->steps || !v->record_at || !v->seen) v->failed = 1;
    if (ob3d_settings_of(doc, &v->settings, &err) != 0) v->failed = 1; /* a decoded document has good PREF */
    for (ci = 0; !v->failed && ci < doc->count; ci++) {
        int c = kinds[ci];
        if (c < 0 || !t->counted[c]) continue;
        v->base[ci] = v->total[c];
        v->total[c] += sizes->record_count(doc, ci);
        v->present[c] = 1;
    }
    if (v->failed) { /* nothing was found yet: closing frees what was allocated */
        ob3d_findings none;
        ob3d_v_close(v, &none, &err);
        return NULL;
    }
    return v;
}

void ob3d_v_key(ob3d_vstate *v, int key, uint64_t value) {
    keyset *k = &v->keys[key];
    k->items = (uint64_t *)grow(k->items, &k->cap, k->count + 1, sizeof *k->items, &v->failed);
    if (k->count < k->cap) k->items[k->count++] = value;
}

void ob3d_v_step(ob3d_vstate *v, int rule, uint64_t number, uint64_t step) {
    keyset *k = &v->steps[rule];
    k->items = (uint64_t *)grow(k->items, &k->cap, k->count + 3, sizeof *k->items, &v->failed);
    if (k->count + 3 > k->cap) return;
    k->items[k->count] = number;
    k->items[k->count + 1] = step;
    k->items[k->count + 2] = (uint64_t)(k->count / 3); /* the order met: the first of a number wins */
    k->count += 3;
}

static int cmp_triple(const void *a, const void *b) {
    const uint64_t *x = (const uint64_t *)a, *y = (const uint64_t *)b;
    if (x[0] != y[0]) return x[0] < y[0] ? -1 : 1;
    return x[2] < y[2] ? -1 : x[2] > y[2];
}

static int cmp_u64(const void *a, const void *b) {
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

static int has(const uint64_t *items, size_t n, uint64_t value) {
    return items && n && bsearch(&value, items, n, sizeof *items, cmp_u64) != NULL;
}

/* ------------------------------------------------------------ offsets */

static uint64_t chunk_offset(ob3d_vstate *v, uint32_t ci) {
    if (!v->chunk_at) {
        uint64_t pos = 12, size;
        uint32_t k;
        v->chunk_at = (uint64_t *)calloc((size_t)v->doc->count + 1, sizeof *v->chunk_at);
        if (!v->chunk_at) {
            v->failed = 1;
            return 0;
        }
        for (k = 0; k < v->doc->count; k++) {
            v->chunk_at[k] = pos;
            size = 0;
            if (v->sizes->size(v->doc, &v->settings, k, -2, -1, &size) != 0) v->failed = 1;
            pos += 8 + size + (size & 1);
        }
    }
    return v->chunk_at[ci];
}

static uint64_t place(ob3d_vstate *v, uint32_t ci, int64_t ri, int64_t ti) {
    uint64_t pos = chunk_offset(v, ci), size = 0;
    int c = v->kinds[ci];
    if (v->failed || ri == -2) return pos;
    if (ri < 0) { /* a tag of a single chunk */
        if (ti < 0 || !v->t->tags_last[c]) return pos;
        if (v->sizes->size(v->doc, &v->settings, ci, -1, ti, &size) != 0) v->failed = 1;
        return pos + 8 + size;
    }
    if (!v->record_at[ci]) {
        uint32_t n = v->sizes->record_count(v->doc, ci), r;
        uint64_t at = pos + 8 + v->t->count_size[c];
        v->record_at[ci] = (uint64_t *)malloc(((size_t)n + 1) * sizeof **v->record_at);
        if (!v->record_at[ci]) {
            v->failed = 1;
            return pos;
        }
        for (r = 0; r < n; r++) {
            v->record_at[ci][r] = at;
            size = 0;
            if (v->sizes->size(v->doc, &v->settings, ci, r, -1, &size) != 0) v->failed = 1;
            at += size;
        }
    }
    pos = v->record_at[ci][ri];
    if (ti < 0 || !v->t->tags_last[c]) return pos;
    if (v->sizes->size(v->doc, &v->settings, ci, ri, ti, &size) != 0) v->failed = 1;
    return pos + size;
}

/* ------------------------------------------------------------ findings */

static void add(ob3d_vstate *v, int phase, int kind, uint32_t ci, int64_t ri, int64_t ti, const char *path,
                const char *const *names, const char *const *values, size_t n) {
    finding *f;
    v->found = (finding *)grow(v->found, &v->found_cap, v->found_count + 1, sizeof *v->found, &v->failed);
    if (v->failed) return;
    f = &v->found[v->found_count];
    f->offset = place(v, ci, ri, ti);
    f->phase = phase;
    f->seq = v->seq++;
    f->f.severity = v->t->texts[kind * 3];
    f->f.rule = v->t->texts[kind * 3 + 1];
    f->f.offset = f->offset;
    f->f.path = copy_text(path, strlen(path), &v->failed);
    f->f.message = fill(v->t->texts[kind * 3 + 2], names, values, n, &v->failed);
    if (!f->f.path || !f->f.message) {
        free(f->f.path);
        free(f->f.message);
        v->failed = 1;
        return;
    }
    v->found_count++;
}

static void record_path(const ob3d_vstate *v, char *out, size_t cap, uint32_t ci, int64_t ri) {
    if (ri < 0)
        snprintf(out, cap, "/chunks/%lu", (unsigned long)ci);
    else
        snprintf(out, cap, "/chunks/%lu/records/%lld", (unsigned long)ci, (long long)ri);
    (void)v;
}

static void tag_path(const ob3d_vstate *v, char *out, size_t cap, uint32_t ci, int64_t ri, uint32_t ti) {
    char head[64];
    record_path(v, head, sizeof head, ci, ri);
    snprintf(out, cap, "%s/%s/%lu", head, v->t->tags_field[v->kinds[ci]], (unsigned long)ti);
}

void ob3d_v_chunk_rules(ob3d_vstate *v) {
    const ob3d_vtables *t = v->t;
    uint8_t *seen = (uint8_t *)calloc(t->chunk_count + 1, 1);
    uint32_t ci;
    size_t k;
    char path[64];
    if (!seen) {
        v->failed = 1;
        return;
    }
    for (k = 0; k < t->key_count; k++)
        if (v->keys[k].count) qsort(v->keys[k].items, v->keys[k].count, sizeof *v->keys[k].items, cmp_u64);
    for (k = 0; k < t->point_count; k++) /* by number, then order met: the first of a number comes first */
        if (v->steps[k].count) qsort(v->steps[k].items, v->steps[k].count / 3, 3 * sizeof *v->steps[k].items, cmp_triple);
    for (ci = 0; ci < v->doc->count; ci++) {
        int c = v->kinds[ci];
        const int *need;
        if (c < 0) continue;
        record_path(v, path, sizeof path, ci, -1);
        for (need = t->requires[c]; need && *need >= 0; need++) {
            if (!v->present[*need]) {
                const char *names[] = {"chunk", "article", "need"};
                const char *n = t->chunk_names[*need];
                const char *values[3];
                values[0] = t->chunk_names[c];
                values[1] = strchr("AEIOU", n[0]) && n[0] ? "an" : "a";
                values[2] = n;
                add(v, PHASE_CHUNKS, OB3D_V_PRESENCE, ci, -2, -1, path, names, values, 3);
            }
        }
        if (seen[c] && t->counted[c]) {
            const char *names[] = {"chunk"};
            const char *values[1];
            values[0] = t->chunk_names[c];
            add(v, PHASE_CHUNKS, OB3D_V_REPEATED, ci, -2, -1, path, names, values, 1);
        }
        seen[c] = 1;
    }
    free(seen);
}

void ob3d_v_divisors(ob3d_vstate *v, uint32_t ci, const ob3d_text *prefs) {
    size_t k;
    char path[64], shown[160];
    record_path(v, path, sizeof path, ci, -1);
    for (k = 0; k < v->t->divisor_count; k++) {
        const uint8_t *value;
        size_t len, line;
        const char *names[] = {"variable", "value", "floatkind"};
        const char *values[3];
        if (!ob3d_pref_lookup(prefs, v->t->divisors[2 * k], &value, &len, &line)) continue;
        if (ob3d_positive_decimal(value, len)) continue;
        ob3d_pref_show(value, len, shown, sizeof shown);
        values[0] = v->t->divisors[2 * k];
        values[1] = shown;
        values[2] = v->t->divisors[2 * k + 1];
        add(v, PHASE_CHUNKS, OB3D_V_DIVISOR, ci, -2, -1, path, names, values, 3);
    }
}

/* ------------------------------------------------------------ the walk */

void ob3d_v_record(ob3d_vstate *v, uint32_t ci, int64_t ri) {
    v->ci = ci;
    v->ri = ri;
    v->record_number++;
    v->has_time = 0;
}

void ob3d_v_tag(ob3d_vstate *v, uint32_t ti, int tag) {
    const ob3d_vtables *t = v->t;
    int c = v->kinds[v->ci], before = t->requires_before[tag];
    char path[96];
    tag_path(v, path, sizeof path, v->ci, v->ri, ti);
    if (!((t->allowed[tag] >> c) & 1u)) {
        const char *names[] = {"tag", "chunk"};
        const char *values[2];
        values[0] = t->tag_names[tag];
        values[1] = t->chunk_names[c];
        add(v, PHASE_WALK, OB3D_V_TAG_LIST, v->ci, v->ri, ti, path, names, values, 2);
    }
    if (before >= 0 && v->seen[before] != v->record_number) {
        const char *names[] = {"tag", "before"};
        const char *values[2];
        values[0] = t->tag_names[tag];
        values[1] = t->tag_names[before];
        add(v, PHASE_WALK, OB3D_V_ORDER, v->ci, v->ri, ti, path, names, values, 2);
    }
    v->seen[tag] = v->record_number;
}

void ob3d_v_time(ob3d_vstate *v, uint32_t ti, int tag, double value) {
    const char *names[] = {"tag"};
    const char *values[1];
    char path[96];
    values[0] = v->t->tag_names[tag];
    tag_path(v, path, sizeof path, v->ci, v->ri, ti);
    if (isnan(value)) {
        add(v, PHASE_WALK, OB3D_V_TIME_NOT_NUMBER, v->ci, v->ri, ti, path, names, values, 1);
        return;
    }
    if (v->has_time && value < v->time) add(v, PHASE_WALK, OB3D_V_TIME_BACKWARDS, v->ci, v->ri, ti, path, names, values, 1);
    v->has_time = 1;
    v->time = value;
}

/* The step of basis `number` for point rule `rule`: its first basis record's, else the reserved one's (R37). */
static int step_of_basis(const ob3d_vstate *v, int rule, uint64_t number, uint64_t *step) {
    const keyset *k = &v->steps[rule];
    const ob3d_vpoints *p = &v->t->points[rule];
    size_t lo = 0, hi = k->count / 3, r;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (k->items[3 * mid] < number) lo = mid + 1;
        else hi = mid;
    }
    if (lo < k->count / 3 && k->items[3 * lo] == number) {
        *step = k->items[3 * lo + 1];
        return 1;
    }
    for (r = 0; r < p->step_count; r++) {
        if (p->steps[2 * r] == number) {
            *step = p->steps[2 * r + 1];
            return 1;
        }
    }
    return 0;
}

void ob3d_v_points(ob3d_vstate *v, int rule, uint64_t count, int has_basis, uint64_t basis) {
    const ob3d_vpoints *p = &v->t->points[rule];
    uint64_t step;
    char path[96], head[64], n[24], b[24], m[24], st[24];
    const char *names[] = {"what", "count", "basis", "minimum", "step"};
    const char *values[5];
    if (!has_basis || !step_of_basis(v, rule, basis, &step)) return; /* not a cubic spline, or a basis nothing defines */
    if (count >= p->minimum && (step == 0 ? count == p->minimum : (count - p->minimum) % step == 0)) return;
    record_path(v, head, sizeof head, v->ci, v->ri);
    snprintf(path, sizeof path, "%s/%s", head, p->field);
    snprintf(n, sizeof n, "%llu", (unsigned long long)count);
    snprintf(b, sizeof b, "%llu", (unsigned long long)basis);
    snprintf(m, sizeof m, "%llu", (unsigned long long)p->minimum);
    snprintf(st, sizeof st, "%llu", (unsigned long long)step);
    values[0] = p->what;
    values[1] = n;
    values[2] = b;
    values[3] = m;
    values[4] = st;
    add(v, PHASE_WALK, OB3D_V_SPLINE_POINTS, v->ci, v->ri, -1, path, names, values, 5);
}

static size_t group_of(ob3d_vstate *v, int target, int site) {
    size_t g;
    for (g = 0; g < v->group_count; g++)
        if (v->groups[2 * g] == target && v->groups[2 * g + 1] == site) return g;
    v->groups = (int *)grow(v->groups, &v->group_cap, 2 * v->group_count + 2, sizeof *v->groups, &v->failed);
    if (v->failed) return 0;
    v->groups[2 * v->group_count] = target;
    v->groups[2 * v->group_count + 1] = site;
    return v->group_count++;
}

void ob3d_v_value(ob3d_vstate *v, int site, int64_t ti, int64_t k, uint64_t value) {
    const ob3d_vtables *t = v->t;
    const ob3d_vsite *s = &t->sites[site];
    int c = v->kinds[v->ci], target = s->target >= 0 ? s->target : c;
    char path[160], what[96], number[24], count[24];
    int kind = -1;
    if (ti >= 0) {
        char head[96];
        tag_path(v, head, sizeof head, v->ci, v->ri, (uint32_t)ti);
        snprintf(path, sizeof path, "%s/%s", head, s->field);
    } else {
        char head[64];
        record_path(v, head, sizeof head, v->ci, v->ri);
        snprintf(path, sizeof path, "%s/%s", head, s->field);
    }
    if (k >= 0) {
        char index[24], *element;
        const char *names[] = {"what", "k"};
        const char *values[2];
        size_t len = strlen(path);
        snprintf(path + len, sizeof path - len, "/%lld", (long long)k);
        snprintf(index, sizeof index, "%lld", (long long)k);
        values[0] = s->what;
        values[1] = index;
        element = fill(t->element, names, values, 2, &v->failed);
        snprintf(what, sizeof what, "%s", element ? element : "");
        free(element);
    } else {
        snprintf(what, sizeof what, "%s", s->what);
    }
    snprintf(number, sizeof number, "%llu", (unsigned long long)value);
    snprintf(count, sizeof count, "%llu", (unsigned long long)v->total[target]);
    if (s->key < 0) {
        if (value >= v->total[target])
            kind = !v->present[target] ? OB3D_V_INDEX_ABSENT : v->total[target] == 1 ? OB3D_V_INDEX_ONE
                                                                                      : OB3D_V_INDEX_MANY;
    } else if (!has(v->keys[s->key].items, v->keys[s->key].count, value)) {
        size_t r, hit = 0;
        for (r = 0; r < s->reserved_count; r++) hit |= s->reserved[r] == value;
        if (!hit) kind = OB3D_V_KEYED;
    }
    if (kind >= 0) {
        const char *names[] = {"what", "value", "chunk", "count", "key"};
        const char *values[5];
        values[0] = what;
        values[1] = number;
        values[2] = t->chunk_names[target];
        values[3] = count;
        values[4] = s->key_name ? s->key_name : "";
        add(v, PHASE_INDEX, kind, v->ci, v->ri, ti, path, names, values, 5);
    }
    /* a one-value link into the records' own chunk: a step of a chain that must end */
    if (k < 0 && s->key < 0 && v->ri >= 0 && target == c) {
        link *l;
        size_t g = group_of(v, target, site);
        v->links = (link *)grow(v->links, &v->link_cap, v->link_count + 1, sizeof *v->links, &v->failed);
        if (v->failed) return;
        l = &v->links[v->link_count++];
        l->group = g;
        l->home = v->base[v->ci] + (uint64_t)v->ri;
        l->value = value;
        l->seq = v->seq++;
        l->ci = v->ci;
        l->ri = v->ri;
        l->ti = ti;
        l->site = site;
    }
}

/* ------------------------------------------------------------ after the walk */

static int cmp_link(const void *a, const void *b) {
    const link *x = (const link *)a, *y = (const link *)b;
    if (x->group != y->group) return x->group < y->group ? -1 : 1;
    if (x->home != y->home) return x->home < y->home ? -1 : 1;
    return x->seq < y->seq ? -1 : x->seq > y->seq;
}

/* The link of the group's slice standing in record `home`, or -1. */
static long step_of(const link *l, size_t n, uint64_t home) {
    size_t lo = 0, hi = n;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (l[mid].home < home) lo = mid + 1;
        else hi = mid;
    }
    return lo < n && l[lo].home == home ? (long)lo : -1;
}

static void cycles(ob3d_vstate *v) {
    size_t i = 0, kept = 0;
    if (!v->link_count) return;
    qsort(v->links, v->link_count, sizeof *v->links, cmp_link);
    for (i = 0; i < v->link_count; i++) /* the first link of each record (a second tag adds no step) */
        if (!kept || v->links[i].group != v->links[kept - 1].group || v->links[i].home != v->links[kept - 1].home)
            v->links[kept++] = v->links[i];
    for (i = 0; i < kept && !v->failed;) {
        size_t j = i, n, s;
        link *g = &v->links[i];
        uint8_t *mark; /* 0 not met, 1 on the current walk, 2 met by a walk before */
        size_t *path;
        while (j < kept && v->links[j].group == g->group) j++;
        n = j - i;
        mark = (uint8_t *)calloc(n, 1);
        path = (size_t *)malloc(n * sizeof *path);
        if (!mark || !path) {
            free(mark);
            free(path);
            v->failed = 1;
            return;
        }
        for (s = 0; s < n; s++) {
            size_t len = 0, p;
            long node = (long)s;
            while (node >= 0 && mark[node] == 0) {
                mark[node] = 1;
                path[len++] = (size_t)node;
                node = step_of(g, n, g[node].value);
            }
            if (node >= 0 && mark[node] == 1) {
                size_t start = 0;
                ob3d_buf chain = {NULL, 0, 0, 0};
                char number[24], path_text[160], head[96];
                const link *first;
                while (path[start] != (size_t)node) start++;
                for (p = start; p <= len; p++) {
                    size_t at = p < len ? path[p] : path[start];
                    if (p > start) ob3d_buf_str(&chain, v->t->chain_step);
                    snprintf(number, sizeof number, "%llu", (unsigned long long)g[at].home);
                    ob3d_buf_str(&chain, number);
                }
                ob3d_buf_u8(&chain, 0);
                first = &g[path[start]];
                if (first->ti >= 0) {
                    tag_path(v, head, sizeof head, first->ci, first->ri, (uint32_t)first->ti);
                } else {
                    record_path(v, head, sizeof head, first->ci, first->ri);
                }
                snprintf(path_text, sizeof path_text, "%s/%s", head, v->t->sites[first->site].field);
                if (!chain.failed) {
                    const char *names[] = {"what", "chunk", "chain"};
                    const char *values[3];
                    values[0] = v->t->sites[first->site].what;
                    values[1] = v->t->chunk_names[v->groups[2 * first->group]];
                    values[2] = (const char *)chain.data;
                    add(v, PHASE_CYCLES, OB3D_V_CYCLE, first->ci, first->ri, first->ti, path_text, names, values, 3);
                } else {
                    v->failed = 1;
                }
                ob3d_buf_free(&chain);
            }
            for (p = 0; p < len; p++) mark[path[p]] = 2;
        }
        free(mark);
        free(path);
        i = j;
    }
}

static int cmp_finding(const void *a, const void *b) {
    const finding *x = (const finding *)a, *y = (const finding *)b;
    if (x->offset != y->offset) return x->offset < y->offset ? -1 : 1;
    if (x->phase != y->phase) return x->phase < y->phase ? -1 : 1;
    return x->seq < y->seq ? -1 : x->seq > y->seq;
}

int ob3d_v_close(ob3d_vstate *v, ob3d_findings *out, ob3d_error *err) {
    size_t k;
    int rc = 0;
    out->count = 0;
    out->items = NULL;
    if (!v) return ob3d_fail_model(err, NULL, "out of memory");
    if (!v->failed) cycles(v);
    if (!v->failed && v->found_count) {
        qsort(v->found, v->found_count, sizeof *v->found, cmp_finding);
        out->items = (ob3d_finding *)malloc(v->found_count * sizeof *out->items);
        if (!out->items) v->failed = 1;
    }
    if (v->failed) {
        for (k = 0; k < v->found_count; k++) {
            free(v->found[k].f.path);
            free(v->found[k].f.message);
        }
        rc = ob3d_fail_model(err, NULL, "out of memory");
    } else {
        for (k = 0; k < v->found_count; k++) out->items[k] = v->found[k].f;
        out->count = v->found_count;
    }
    if (v->keys)
        for (k = 0; k < v->t->key_count; k++) free(v->keys[k].items);
    if (v->steps)
        for (k = 0; k < v->t->point_count; k++) free(v->steps[k].items);
    free(v->steps);
    if (v->record_at)
        for (k = 0; k < v->doc->count; k++) free(v->record_at[k]);
    free(v->record_at);
    free(v->chunk_at);
    free(v->keys);
    free(v->found);
    free(v->links);
    free(v->groups);
    free(v->total);
    free(v->present);
    free(v->base);
    free(v->seen);
    free(v);
    return rc;
}

void ob3d_findings_free(ob3d_findings *f) {
    size_t k;
    if (!f) return;
    for (k = 0; k < f->count; k++) {
        free(f->items[k].path);
        free(f->items[k].message);
    }
    free(f->items);
    f->items = NULL;
    f->count = 0;
}

int ob3d_v_line(const char *form, const ob3d_finding *f, ob3d_buf *out) {
    const char *names[] = {"severity", "rule", "offset", "path", "message"};
    const char *values[5];
    char number[24], *line;
    int failed = 0;
    snprintf(number, sizeof number, "%llu", (unsigned long long)f->offset);
    values[0] = f->severity;
    values[1] = f->rule;
    values[2] = number;
    values[3] = f->path;
    values[4] = f->message;
    line = fill(form, names, values, 5, &failed);
    if (line) ob3d_buf_str(out, line);
    free(line);
    return failed || out->failed ? -1 : 0;
}

int ob3d_v_newline(ob3d_buf *out) {
    ob3d_buf_u8(out, '\n');
    return out->failed ? -1 : 0;
}
