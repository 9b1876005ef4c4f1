/* Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
 * Copied from generator/ob3dgen/targets/c/runtime/ob3d_check.h. */
/* The validation runtime: the algorithm every codec's validate() shares
 * (docs/validate.md), over tables and a walker the generator writes into
 * ob3d_validate.c. Nothing here knows a chunk or a tag. */
#ifndef OB3D_CHECK_H
#define OB3D_CHECK_H

#include "ob3d.h"

/* The kinds of finding, in the order of the catalog's texts. */
enum {
    OB3D_V_PRESENCE,
    OB3D_V_REPEATED,
    OB3D_V_TAG_LIST,
    OB3D_V_ORDER,
    OB3D_V_TIME_NOT_NUMBER,
    OB3D_V_TIME_BACKWARDS,
    OB3D_V_SPLINE_POINTS,
    OB3D_V_INDEX_ABSENT,
    OB3D_V_INDEX_ONE,
    OB3D_V_INDEX_MANY,
    OB3D_V_KEYED,
    OB3D_V_CYCLE,
    OB3D_V_DIVISOR,
    OB3D_V_KINDS
};

typedef struct ob3d_vsite {
    const char *what;  /* "tag field" */
    const char *field; /* its OB3D-JSON name */
    int target;        /* the chunk it indexes (a schema chunk index), or -1: the one it stands in */
    int key;           /* the index of its key among the target's key fields, or -1: a record index */
    const char *key_name;
    const uint32_t *reserved; /* values its enum names, which need no record (R30), ascending */
    size_t reserved_count;
    int array;
} ob3d_vsite;

/* A chunk's point-count rule (R23): its counted array holds minimum + n*step. */
typedef struct ob3d_vpoints {
    const char *what;  /* "chunk field" */
    const char *field; /* the counted array's OB3D-JSON name */
    uint64_t minimum;
    const uint64_t *steps; /* the reserved bases' (number, step) pairs (R37), ascending */
    size_t step_count;
} ob3d_vpoints;

typedef struct ob3d_vtables {
    const char *const *texts; /* OB3D_V_KINDS x (severity, rule, text) */
    const char *element, *chain_step;
    const ob3d_vsite *sites;
    const char *const *chunk_names; /* by schema chunk index */
    size_t chunk_count;
    const uint8_t *counted;               /* per chunk: records are counted */
    const uint8_t *count_size;            /* per chunk: bytes of its record count */
    const uint8_t *tags_last;             /* per chunk: its tag list is its record's last field */
    const char *const *tags_field;        /* per chunk: the JSON name of its tag list, or NULL */
    const int *const *requires;           /* per chunk: chunk indices it needs, ending in -1 */
    const char *const *tag_names;         /* by schema tag index */
    const uint64_t *allowed;              /* per tag: a bit per chunk index whose list holds it */
    const int *requires_before;           /* per tag: the tag index it needs before it, or -1 */
    size_t tag_count;
    size_t key_count; /* key fields (chunk, field) some site names */
    const ob3d_vpoints *points;
    size_t point_count;
    const char *const *divisors; /* (PREF variable, the float kind it divides) pairs: positive (R38) */
    size_t divisor_count;
} ob3d_vtables;

/* What the walker tells the runtime of a document's shape, for counts and offsets. */
typedef struct ob3d_vsizes {
    uint32_t (*record_count)(const ob3d_doc *doc, uint32_t ci);
    /* the content size of chunk ci (ri == -2); of a single chunk with its first `cut` tags
     * (ri == -1); of its record ri with its first `cut` tags (cut < 0: all of them) */
    int (*size)(const ob3d_doc *doc, const ob3d_settings *s, uint32_t ci, int64_t ri, int64_t cut, uint64_t *size);
} ob3d_vsizes;

typedef struct ob3d_vstate ob3d_vstate;

ob3d_vstate *ob3d_v_open(const ob3d_vtables *t, const ob3d_vsizes *sizes, const ob3d_doc *doc, const int *kinds);
/* a key field's value in a record of chunk `chunk` (before the walk) */
void ob3d_v_key(ob3d_vstate *v, int key, uint64_t value);
/* a basis record's number and step, for point rule `rule` (before the walk; the first of a number counts) */
void ob3d_v_step(ob3d_vstate *v, int rule, uint64_t number, uint64_t step);
void ob3d_v_chunk_rules(ob3d_vstate *v);
/* the lines of the (first) PREF chunk, ci: each divisor they write must be a positive number (R38) */
void ob3d_v_divisors(ob3d_vstate *v, uint32_t ci, const ob3d_text *prefs);
/* a record (ri >= 0) or a single chunk (ri < 0) begins */
void ob3d_v_record(ob3d_vstate *v, uint32_t ci, int64_t ri);
void ob3d_v_tag(ob3d_vstate *v, uint32_t ti, int tag);
/* a value of site `site` in the current record (ti < 0) or tag; k < 0 for a scalar */
void ob3d_v_value(ob3d_vstate *v, int site, int64_t ti, int64_t k, uint64_t value);
void ob3d_v_time(ob3d_vstate *v, uint32_t ti, int tag, double value);
/* the end of a record of a chunk with point rule `rule`: its array's count, and its basis tag's number if it has one */
void ob3d_v_points(ob3d_vstate *v, int rule, uint64_t count, int has_basis, uint64_t basis);
int ob3d_v_close(ob3d_vstate *v, ob3d_findings *out, ob3d_error *err);
/* A finding's line, in the catalog's line form `form`. */
int ob3d_v_line(const char *form, const ob3d_finding *f, ob3d_buf *out);
int ob3d_v_newline(ob3d_buf *out);

#endif
