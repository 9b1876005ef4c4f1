/* Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit. */
/* Decode and encode FORM OB3D files.
 *
 * The decoder follows R27: the FORM header, then a walk over every chunk
 * header, then the PREF chunk (whose settings size every float, R4), then each
 * chunk's content in file order.  Every count is checked against the bytes
 * left in its chunk before anything is allocated (R28), every read is
 * bounded by its chunk, and nothing recurses on input.
 */
#include "ob3d.h"
#include "ob3d_rt.h"
#include "ob3d_container.h"
#include "ob3d_messages.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *ob3d_error_category_name(ob3d_error_category category) {
    switch (category) {
    case OB3D_ERR_NONE:
        return "none";
    case OB3D_ERR_TRUNCATED:
        return "truncated";
    case OB3D_ERR_BAD_SIZE:
        return "bad-size";
    case OB3D_ERR_BAD_FORM:
        return "bad-form";
    case OB3D_ERR_BAD_PREF:
        return "bad-pref";
    case OB3D_ERR_UNKNOWN_TAG:
        return "unknown-tag";
    case OB3D_ERR_COUNT_MISMATCH:
        return "count-mismatch";
    case OB3D_ERR_LEFTOVER_BYTES:
        return "leftover-bytes";
    case OB3D_ERR_TOO_LARGE:
        return "too-large";
    case OB3D_ERR_BAD_MODEL:
        return "bad-model";
    case OB3D_ERR_IO_ERROR:
        return "io-error";
    }
    return "unknown";
}

const char *ob3d_interpolation_flags_name(uint32_t value) {
    switch (value) {
    case OB3D_INTERPOLATION_PVSPLINE:
        return "PVSPLINE";
    case OB3D_INTERPOLATION_PSPLINE:
        return "PSPLINE";
    case OB3D_INTERPOLATION_LINEAR:
        return "LINEAR";
    case OB3D_INTERPOLATION_OFF:
        return "OFF";
    default:
        return NULL;
    }
}

const char *ob3d_hier_type_enum_name(uint32_t value) {
    switch (value) {
    case OB3D_HIER_TYPE_HT_EMPTY:
        return "HT_EMPTY";
    case OB3D_HIER_TYPE_HT_PATH:
        return "HT_PATH";
    case OB3D_HIER_TYPE_HT_OBJECT:
        return "HT_OBJECT";
    case OB3D_HIER_TYPE_HT_CSGOBJECT:
        return "HT_CSGOBJECT";
    case OB3D_HIER_TYPE_HT_LAMP:
        return "HT_LAMP";
    case OB3D_HIER_TYPE_HT_CUSTOM:
        return "HT_CUSTOM";
    case OB3D_HIER_TYPE_HT_SYSOBJECTS:
        return "HT_SYSOBJECTS";
    default:
        return NULL;
    }
}

const char *ob3d_hier_status_flags_name(uint32_t value) {
    switch (value) {
    case OB3D_HIER_STATUS_HEEDGES:
        return "HEEDGES";
    case OB3D_HIER_STATUS_HEEXTENT:
        return "HEEXTENT";
    case OB3D_HIER_STATUS_HNEDGES:
        return "HNEDGES";
    case OB3D_HIER_STATUS_HNEXTENT:
        return "HNEXTENT";
    case OB3D_HIER_STATUS_HUNION:
        return "HUNION";
    case OB3D_HIER_STATUS_HINTERSECT:
        return "HINTERSECT";
    case OB3D_HIER_STATUS_HSUB:
        return "HSUB";
    case OB3D_HIER_STATUS_HOFF:
        return "HOFF";
    case OB3D_HIER_STATUS_HTPEDIT:
        return "HTPEDIT";
    case OB3D_HIER_STATUS_HEDIT:
        return "HEDIT";
    case OB3D_HIER_STATUS_HSELECT:
        return "HSELECT";
    default:
        return NULL;
    }
}

const char *ob3d_hier_lamp_type_enum_name(uint32_t value) {
    switch (value) {
    case OB3D_HIER_LAMP_TYPE_DIRECTIONAL:
        return "DIRECTIONAL";
    case OB3D_HIER_LAMP_TYPE_POINT:
        return "POINT";
    case OB3D_HIER_LAMP_TYPE_CONICAL:
        return "CONICAL";
    case OB3D_HIER_LAMP_TYPE_CYLINDRICAL:
        return "CYLINDRICAL";
    case OB3D_HIER_LAMP_TYPE_AREA:
        return "AREA";
    default:
        return NULL;
    }
}

const char *ob3d_disp_view_status_flags_name(uint32_t value) {
    switch (value) {
    case OB3D_DISP_VIEW_STATUS_VOLUMERENDER:
        return "VOLUMERENDER";
    case OB3D_DISP_VIEW_STATUS_RADIOSITY:
        return "RADIOSITY";
    case OB3D_DISP_VIEW_STATUS_RAYTRACE:
        return "RAYTRACE";
    case OB3D_DISP_VIEW_STATUS_PHONGSHADE:
        return "PHONGSHADE";
    case OB3D_DISP_VIEW_STATUS_GORAUDSHADE:
        return "GORAUDSHADE";
    case OB3D_DISP_VIEW_STATUS_SOLIDMODEL:
        return "SOLIDMODEL";
    case OB3D_DISP_VIEW_STATUS_HIDDENLINE:
        return "HIDDENLINE";
    case OB3D_DISP_VIEW_STATUS_WIREFRAME:
        return "WIREFRAME";
    case OB3D_DISP_VIEW_STATUS_ZBUFFER:
        return "ZBUFFER";
    case OB3D_DISP_VIEW_STATUS_SCANLINE:
        return "SCANLINE";
    case OB3D_DISP_VIEW_STATUS_XSPECS:
        return "XSPECS";
    case OB3D_DISP_VIEW_STATUS_PERSPECT:
        return "PERSPECT";
    default:
        return NULL;
    }
}

const char *ob3d_txtr_render_type_flags_name(uint32_t value) {
    switch (value) {
    case OB3D_TXTR_RENDER_TYPE_TXTR_SOLIDSHADING:
        return "TXTR_SOLIDSHADING";
    case OB3D_TXTR_RENDER_TYPE_TXTR_GORAUDSHADING:
        return "TXTR_GORAUDSHADING";
    case OB3D_TXTR_RENDER_TYPE_TXTR_PHONGSHADING:
        return "TXTR_PHONGSHADING";
    case OB3D_TXTR_RENDER_TYPE_TXTR_ZBUFFER:
        return "TXTR_ZBUFFER";
    case OB3D_TXTR_RENDER_TYPE_TXTR_RAYTRACING:
        return "TXTR_RAYTRACING";
    case OB3D_TXTR_RENDER_TYPE_TXTR_RADIOSITY:
        return "TXTR_RADIOSITY";
    case OB3D_TXTR_RENDER_TYPE_TXTR_VOLUMESHADING:
        return "TXTR_VOLUMESHADING";
    default:
        return NULL;
    }
}

const char *ob3d_prim_poly_smoothing_enum_name(uint32_t value) {
    switch (value) {
    case OB3D_PRIM_POLY_SMOOTHING_NONE:
        return "NONE";
    case OB3D_PRIM_POLY_SMOOTHING_PHONG:
        return "PHONG";
    default:
        return NULL;
    }
}

const char *ob3d_prim_revolution_axis_enum_name(uint32_t value) {
    switch (value) {
    case OB3D_PRIM_REVOLUTION_AXIS_X:
        return "X";
    case OB3D_PRIM_REVOLUTION_AXIS_Y:
        return "Y";
    case OB3D_PRIM_REVOLUTION_AXIS_Z:
        return "Z";
    default:
        return NULL;
    }
}

const char *ob3d_sbas_basis_number_enum_name(uint32_t value) {
    switch (value) {
    case OB3D_SBAS_BASIS_NUMBER_BEZIER:
        return "BEZIER";
    case OB3D_SBAS_BASIS_NUMBER_BSPLINE:
        return "BSPLINE";
    case OB3D_SBAS_BASIS_NUMBER_CATMULL_ROM:
        return "CATMULL_ROM";
    default:
        return NULL;
    }
}

/* Record state (R18, R26): set by context tags, read by size rules (the
 * view's public ob3d_view_state, ob3d.h). */
typedef ob3d_view_state rec_state;

static void state_init(rec_state *st) {
    st->cols = 3u;
    st->size = 3u;
    st->prim_numpts = 0u;
    st->has_prim_numpts = 0;
    st->spln_numpts = 0u;
    st->has_spln_numpts = 0;
}

static int oom(ob3d_reader *r, const char *path) {
    return ob3d_fail(r->err, OB3D_ERR_TOO_LARGE, r->pos, path, "out of memory");
}

/* ------------------------------------------------------------ settings (R4, R6) */

typedef struct variant_entry {
    const char *name;
    ob3d_encoding encoding;
} variant_entry;

static const variant_entry variants_coorfloat[] = {
    {"IEEESINGLE", OB3D_ENC_IEEE_SINGLE},
    {"IEEEDOUBLE", OB3D_ENC_IEEE_DOUBLE},
    {"IEEEEXTENDED", OB3D_ENC_M68K_EXTENDED},
    {"CHARSTRING", OB3D_ENC_CHARSTRING},
};

static const variant_entry variants_timefloat[] = {
    {"IEEESINGLE", OB3D_ENC_IEEE_SINGLE},
    {"CHARSTRING", OB3D_ENC_CHARSTRING},
    {"ULONGINT", OB3D_ENC_UINT32},
};

static const variant_entry variants_attfloat[] = {
    {"IEEESINGLE", OB3D_ENC_IEEE_SINGLE},
    {"CHARSTRING", OB3D_ENC_CHARSTRING},
    {"UBYTE", OB3D_ENC_UINT8},
    {"UWORDINT", OB3D_ENC_UINT16},
    {"ULONGINT", OB3D_ENC_UINT32},
};

static const variant_entry variants_float_[] = {
    {"IEEESINGLE", OB3D_ENC_IEEE_SINGLE},
    {"CHARSTRING", OB3D_ENC_CHARSTRING},
};

static int pick_variant(const ob3d_text *text, const char *var, const variant_entry *table, size_t n,
                        const char *allowed, ob3d_encoding *out, size_t *bad_line, char *msg, size_t msg_size) {
    const uint8_t *value = NULL;
    size_t len = 0, line = 0, i;
    char shown[136]; /* 32 bytes as \xNN, "..." and NUL */
    int written;
    if (!ob3d_pref_lookup(text, var, &value, &len, &line)) return 0; /* the default stays */
    for (i = 0; i < n; i++) {
        if (ob3d_pref_is(value, len, table[i].name)) {
            *out = table[i].encoding;
            return 0;
        }
    }
    ob3d_pref_show(value, len, shown, sizeof shown);
    written = snprintf(msg, msg_size, OB3D_T_PREF_VARIANT, var, shown, allowed);
    if (written < 0 && msg_size > 0) msg[0] = '\0';
    *bad_line = line;
    return -1;
}

static void default_settings(ob3d_settings *s) {
    s->coorfloat = OB3D_ENC_IEEE_SINGLE;
    s->timefloat = OB3D_ENC_IEEE_SINGLE;
    s->attfloat = OB3D_ENC_IEEE_SINGLE;
    s->float_ = OB3D_ENC_IEEE_SINGLE;
}

/* The settings of a PREF text; -1 with the offending line's offset and a message. */
static int settings_from_text(const ob3d_text *text, ob3d_settings *s, size_t *bad_line, char *msg, size_t msg_size) {
    default_settings(s);
    if (pick_variant(text, "COORFLOAT", variants_coorfloat, 4u,
                     "IEEESINGLE, IEEEDOUBLE, IEEEEXTENDED, CHARSTRING", &s->coorfloat,
                     bad_line, msg, msg_size) != 0)
        return -1;
    if (pick_variant(text, "TIMEFLOAT", variants_timefloat, 3u,
                     "IEEESINGLE, CHARSTRING, ULONGINT", &s->timefloat,
                     bad_line, msg, msg_size) != 0)
        return -1;
    if (pick_variant(text, "ATTFLOAT", variants_attfloat, 5u,
                     "IEEESINGLE, CHARSTRING, UBYTE, UWORDINT, ULONGINT", &s->attfloat,
                     bad_line, msg, msg_size) != 0)
        return -1;
    if (pick_variant(text, "FLOAT", variants_float_, 2u,
                     "IEEESINGLE, CHARSTRING", &s->float_,
                     bad_line, msg, msg_size) != 0)
        return -1;
    return 0;
}

/* ------------------------------------------------------------ tag decoders */

static int d_ob3d_name(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_ob3d_name *v = (struct ob3d_ob3d_name *)ob3d_arena_alloc(r->arena, sizeof *v);
    uint16_t l_namelen = 0;
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OB3D_Name");
    memset(v, 0, sizeof *v);
    t->u.ob3d_name = v;
    if (ob3d_rd_u16(r, &l_namelen, "/tags/OB3D_Name/fields/0") != 0) return -1;
    if (ob3d_rd_text(r, (uint32_t)((uint64_t)l_namelen), &v->name, "/tags/OB3D_Name/fields/1") != 0) return -1;
    return 0;
}

static int d_ob3d_parent(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_ob3d_parent *v = (struct ob3d_ob3d_parent *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OB3D_Parent");
    memset(v, 0, sizeof *v);
    t->u.ob3d_parent = v;
    if (ob3d_rd_u32(r, &v->parent, "/tags/OB3D_Parent/fields/0") != 0) return -1;
    return 0;
}

static int d_ob3d_clone(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_ob3d_clone *v = (struct ob3d_ob3d_clone *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OB3D_Clone");
    memset(v, 0, sizeof *v);
    t->u.ob3d_clone = v;
    if (ob3d_rd_u32(r, &v->clone, "/tags/OB3D_Clone/fields/0") != 0) return -1;
    return 0;
}

static int d_ob3d_rel_surf(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_ob3d_rel_surf *v = (struct ob3d_ob3d_rel_surf *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OB3D_RelSurf");
    memset(v, 0, sizeof *v);
    t->u.ob3d_rel_surf = v;
    if (ob3d_rd_u32(r, &v->relsurf, "/tags/OB3D_RelSurf/fields/0") != 0) return -1;
    return 0;
}

static int d_ob3d_time_stamp(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_ob3d_time_stamp *v = (struct ob3d_ob3d_time_stamp *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OB3D_TimeStamp");
    memset(v, 0, sizeof *v);
    t->u.ob3d_time_stamp = v;
    if (ob3d_rd_floats(r, s->timefloat, 1, &v->timestamp, "/tags/OB3D_TimeStamp/fields/0") != 0) return -1;
    return 0;
}

static int d_ob3d_cycle(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_ob3d_cycle *v = (struct ob3d_ob3d_cycle *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OB3D_Cycle");
    memset(v, 0, sizeof *v);
    t->u.ob3d_cycle = v;
    if (ob3d_rd_floats(r, s->timefloat, 1, &v->start, "/tags/OB3D_Cycle/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->timefloat, 1, &v->length, "/tags/OB3D_Cycle/fields/1") != 0) return -1;
    return 0;
}

static int d_ob3d_interpolation(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_ob3d_interpolation *v = (struct ob3d_ob3d_interpolation *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OB3D_Interpolation");
    memset(v, 0, sizeof *v);
    t->u.ob3d_interpolation = v;
    if (ob3d_rd_u32(r, &v->status, "/tags/OB3D_Interpolation/fields/0") != 0) return -1;
    return 0;
}

static int d_ob3d_texture(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_ob3d_texture *v = (struct ob3d_ob3d_texture *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OB3D_Texture");
    memset(v, 0, sizeof *v);
    t->u.ob3d_texture = v;
    if (ob3d_rd_u32(r, &v->texture, "/tags/OB3D_Texture/fields/0") != 0) return -1;
    return 0;
}

static int d_ob3d_script(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_ob3d_script *v = (struct ob3d_ob3d_script *)ob3d_arena_alloc(r->arena, sizeof *v);
    uint16_t l_namelen = 0;
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OB3D_Script");
    memset(v, 0, sizeof *v);
    t->u.ob3d_script = v;
    if (ob3d_rd_u16(r, &l_namelen, "/tags/OB3D_Script/fields/0") != 0) return -1;
    if (ob3d_rd_text(r, (uint32_t)((uint64_t)l_namelen), &v->name, "/tags/OB3D_Script/fields/1") != 0) return -1;
    return 0;
}

static int d_vert_position(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_vert_position *v = (struct ob3d_vert_position *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/VERT_Position");
    memset(v, 0, sizeof *v);
    t->u.vert_position = v;
    if (ob3d_rd_floats(r, s->coorfloat, 3u, v->position, "/tags/VERT_Position/fields/0") != 0) return -1;
    return 0;
}

static int d_vert_velocity(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_vert_velocity *v = (struct ob3d_vert_velocity *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/VERT_Velocity");
    memset(v, 0, sizeof *v);
    t->u.vert_velocity = v;
    if (ob3d_rd_floats(r, s->coorfloat, 3u, v->velocity, "/tags/VERT_Velocity/fields/0") != 0) return -1;
    return 0;
}

static int d_spln_basis(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_spln_basis *v = (struct ob3d_spln_basis *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/SPLN_Basis");
    memset(v, 0, sizeof *v);
    t->u.spln_basis = v;
    if (ob3d_rd_u16(r, &v->basisnum, "/tags/SPLN_Basis/fields/0") != 0) return -1;
    return 0;
}

static int d_spln_nurb_order(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_spln_nurb_order *v = (struct ob3d_spln_nurb_order *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/SPLN_NURB_Order");
    memset(v, 0, sizeof *v);
    t->u.spln_nurb_order = v;
    if (ob3d_rd_u16(r, &v->order, "/tags/SPLN_NURB_Order/fields/0") != 0) return -1;
    return 0;
}

static int d_spln_trim_surf(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_spln_trim_surf *v = (struct ob3d_spln_trim_surf *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/SPLN_TrimSurf");
    memset(v, 0, sizeof *v);
    t->u.spln_trim_surf = v;
    if (ob3d_rd_u32(r, &v->trimsurf, "/tags/SPLN_TrimSurf/fields/0") != 0) return -1;
    return 0;
}

static int d_spln_nurb_knots(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_spln_nurb_knots *v = (struct ob3d_spln_nurb_knots *)ob3d_arena_alloc(r->arena, sizeof *v);
    uint16_t l_num = 0;
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/SPLN_NURBKnots");
    memset(v, 0, sizeof *v);
    t->u.spln_nurb_knots = v;
    if (ob3d_rd_u16(r, &l_num, "/tags/SPLN_NURBKnots/fields/0") != 0) return -1;
    if (ob3d_rd_check_count(r, (uint64_t)l_num, 2u, "/tags/SPLN_NURBKnots/fields/1", "knots") != 0) return -1;
    v->knots_count = (uint32_t)((uint64_t)l_num);
    if (ob3d_rd_float_array(r, s->float_, v->knots_count, &v->knots, "/tags/SPLN_NURBKnots/fields/1") != 0) return -1;
    return 0;
}

static int d_spln_nurb_weights(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_spln_nurb_weights *v = (struct ob3d_spln_nurb_weights *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/SPLN_NURBWeights");
    memset(v, 0, sizeof *v);
    t->u.spln_nurb_weights = v;
    if (!st->has_spln_numpts) {
        return ob3d_m_state_unknown(r->err, OB3D_ERR_COUNT_MISMATCH, r->pos, "/tags/SPLN_NURBWeights/fields/0", "SPLN_NURBWeights", "spln_numpts");
    }
    if (ob3d_rd_check_count(r, (uint64_t)st->spln_numpts, 2u, "/tags/SPLN_NURBWeights/fields/0", "weights") != 0) return -1;
    v->weights_count = (uint32_t)((uint64_t)st->spln_numpts);
    if (ob3d_rd_float_array(r, s->coorfloat, v->weights_count, &v->weights, "/tags/SPLN_NURBWeights/fields/0") != 0) return -1;
    return 0;
}

static int d_prim_points(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_prim_points *v = (struct ob3d_prim_points *)ob3d_arena_alloc(r->arena, sizeof *v);
    uint32_t l_numpts = 0;
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/PRIM_Points");
    memset(v, 0, sizeof *v);
    t->u.prim_points = v;
    if (ob3d_rd_u32(r, &l_numpts, "/tags/PRIM_Points/fields/0") != 0) return -1;
    st->prim_numpts = (uint32_t)l_numpts;
    st->has_prim_numpts = 1;
    if (ob3d_rd_check_count(r, (uint64_t)l_numpts, 4u, "/tags/PRIM_Points/fields/1", "points") != 0) return -1;
    v->points_count = (uint32_t)((uint64_t)l_numpts);
    if (ob3d_rd_u32s(r, v->points_count, &v->points, "/tags/PRIM_Points/fields/1") != 0) return -1;
    return 0;
}

static int d_prim_poly_smoothing(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_prim_poly_smoothing *v = (struct ob3d_prim_poly_smoothing *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/PRIM_PolySmoothing");
    memset(v, 0, sizeof *v);
    t->u.prim_poly_smoothing = v;
    if (ob3d_rd_u16(r, &v->smoothing, "/tags/PRIM_PolySmoothing/fields/0") != 0) return -1;
    return 0;
}

static int d_prim_surf_basis(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_prim_surf_basis *v = (struct ob3d_prim_surf_basis *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/PRIM_SurfBasis");
    memset(v, 0, sizeof *v);
    t->u.prim_surf_basis = v;
    if (ob3d_rd_u16(r, &v->ubasis, "/tags/PRIM_SurfBasis/fields/0") != 0) return -1;
    if (ob3d_rd_u16(r, &v->vbasis, "/tags/PRIM_SurfBasis/fields/1") != 0) return -1;
    return 0;
}

static int d_prim_nurb_order(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_prim_nurb_order *v = (struct ob3d_prim_nurb_order *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/PRIM_NURBOrder");
    memset(v, 0, sizeof *v);
    t->u.prim_nurb_order = v;
    if (ob3d_rd_u16(r, &v->uorder, "/tags/PRIM_NURBOrder/fields/0") != 0) return -1;
    if (ob3d_rd_u16(r, &v->vorder, "/tags/PRIM_NURBOrder/fields/1") != 0) return -1;
    return 0;
}

static int d_prim_contours(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_prim_contours *v = (struct ob3d_prim_contours *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/PRIM_Contours");
    memset(v, 0, sizeof *v);
    t->u.prim_contours = v;
    if (ob3d_rd_u16(r, &v->ucon, "/tags/PRIM_Contours/fields/0") != 0) return -1;
    if (ob3d_rd_u16(r, &v->vcon, "/tags/PRIM_Contours/fields/1") != 0) return -1;
    return 0;
}

static int d_prim_nurb_knots(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_prim_nurb_knots *v = (struct ob3d_prim_nurb_knots *)ob3d_arena_alloc(r->arena, sizeof *v);
    uint16_t l_unum = 0;
    uint16_t l_vnum = 0;
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/PRIM_NURBKnots");
    memset(v, 0, sizeof *v);
    t->u.prim_nurb_knots = v;
    if (ob3d_rd_u16(r, &l_unum, "/tags/PRIM_NURBKnots/fields/0") != 0) return -1;
    if (ob3d_rd_u16(r, &l_vnum, "/tags/PRIM_NURBKnots/fields/1") != 0) return -1;
    if (ob3d_rd_check_count(r, (uint64_t)l_unum, 2u, "/tags/PRIM_NURBKnots/fields/2", "uknots") != 0) return -1;
    v->uknots_count = (uint32_t)((uint64_t)l_unum);
    if (ob3d_rd_float_array(r, s->float_, v->uknots_count, &v->uknots, "/tags/PRIM_NURBKnots/fields/2") != 0) return -1;
    if (ob3d_rd_check_count(r, (uint64_t)l_vnum, 2u, "/tags/PRIM_NURBKnots/fields/3", "vknots") != 0) return -1;
    v->vknots_count = (uint32_t)((uint64_t)l_vnum);
    if (ob3d_rd_float_array(r, s->float_, v->vknots_count, &v->vknots, "/tags/PRIM_NURBKnots/fields/3") != 0) return -1;
    return 0;
}

static int d_prim_nurb_weights(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_prim_nurb_weights *v = (struct ob3d_prim_nurb_weights *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/PRIM_NURBWeights");
    memset(v, 0, sizeof *v);
    t->u.prim_nurb_weights = v;
    if (!st->has_prim_numpts) {
        return ob3d_m_state_unknown(r->err, OB3D_ERR_COUNT_MISMATCH, r->pos, "/tags/PRIM_NURBWeights/fields/0", "PRIM_NURBWeights", "prim_numpts");
    }
    if (ob3d_rd_check_count(r, (uint64_t)st->prim_numpts, 2u, "/tags/PRIM_NURBWeights/fields/0", "weights") != 0) return -1;
    v->weights_count = (uint32_t)((uint64_t)st->prim_numpts);
    if (ob3d_rd_float_array(r, s->coorfloat, v->weights_count, &v->weights, "/tags/PRIM_NURBWeights/fields/0") != 0) return -1;
    return 0;
}

static int d_prim_texture_space(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_prim_texture_space *v = (struct ob3d_prim_texture_space *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/PRIM_TextureSpace");
    memset(v, 0, sizeof *v);
    t->u.prim_texture_space = v;
    if (ob3d_rd_floats(r, s->float_, 1, &v->umin, "/tags/PRIM_TextureSpace/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->vmin, "/tags/PRIM_TextureSpace/fields/1") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->umax, "/tags/PRIM_TextureSpace/fields/2") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->vmax, "/tags/PRIM_TextureSpace/fields/3") != 0) return -1;
    return 0;
}

static int d_prim_rectangular_solid(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    (void)r;
    (void)s;
    (void)st;
    t->u.any = NULL;
    return 0;
}

static int d_prim_ellipsoid(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    (void)r;
    (void)s;
    (void)st;
    t->u.any = NULL;
    return 0;
}

static int d_prim_prism(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_prim_prism *v = (struct ob3d_prim_prism *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/PRIM_Prism");
    memset(v, 0, sizeof *v);
    t->u.prim_prism = v;
    if (ob3d_rd_u32(r, &v->hierindex, "/tags/PRIM_Prism/fields/0") != 0) return -1;
    return 0;
}

static int d_prim_surface_revolution(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_prim_surface_revolution *v = (struct ob3d_prim_surface_revolution *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/PRIM_SurfaceRevolution");
    memset(v, 0, sizeof *v);
    t->u.prim_surface_revolution = v;
    if (ob3d_rd_u16(r, &v->axis, "/tags/PRIM_SurfaceRevolution/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->anglerev, "/tags/PRIM_SurfaceRevolution/fields/1") != 0) return -1;
    return 0;
}

static int d_prim_semi_infinite_space(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_prim_semi_infinite_space *v = (struct ob3d_prim_semi_infinite_space *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/PRIM_SemiInfiniteSpace");
    memset(v, 0, sizeof *v);
    t->u.prim_semi_infinite_space = v;
    if (ob3d_rd_floats(r, s->coorfloat, 3u, v->vec_1, "/tags/PRIM_SemiInfiniteSpace/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->coorfloat, 3u, v->vec_2, "/tags/PRIM_SemiInfiniteSpace/fields/1") != 0) return -1;
    return 0;
}

static int d_prim_ri_sphere(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_prim_ri_sphere *v = (struct ob3d_prim_ri_sphere *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/PRIM_RiSphere");
    memset(v, 0, sizeof *v);
    t->u.prim_ri_sphere = v;
    if (ob3d_rd_floats(r, s->coorfloat, 1, &v->radius, "/tags/PRIM_RiSphere/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->coorfloat, 1, &v->zmin, "/tags/PRIM_RiSphere/fields/1") != 0) return -1;
    if (ob3d_rd_floats(r, s->coorfloat, 1, &v->zmax, "/tags/PRIM_RiSphere/fields/2") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->thetamax, "/tags/PRIM_RiSphere/fields/3") != 0) return -1;
    return 0;
}

static int d_prim_ri_cone(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_prim_ri_cone *v = (struct ob3d_prim_ri_cone *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/PRIM_RiCone");
    memset(v, 0, sizeof *v);
    t->u.prim_ri_cone = v;
    if (ob3d_rd_floats(r, s->coorfloat, 1, &v->radius, "/tags/PRIM_RiCone/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->coorfloat, 1, &v->height, "/tags/PRIM_RiCone/fields/1") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->thetamax, "/tags/PRIM_RiCone/fields/2") != 0) return -1;
    return 0;
}

static int d_prim_ri_disk(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_prim_ri_disk *v = (struct ob3d_prim_ri_disk *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/PRIM_RiDisk");
    memset(v, 0, sizeof *v);
    t->u.prim_ri_disk = v;
    if (ob3d_rd_floats(r, s->coorfloat, 1, &v->radius, "/tags/PRIM_RiDisk/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->coorfloat, 1, &v->height, "/tags/PRIM_RiDisk/fields/1") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->thetamax, "/tags/PRIM_RiDisk/fields/2") != 0) return -1;
    return 0;
}

static int d_prim_ri_cylinder(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_prim_ri_cylinder *v = (struct ob3d_prim_ri_cylinder *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/PRIM_RiCylinder");
    memset(v, 0, sizeof *v);
    t->u.prim_ri_cylinder = v;
    if (ob3d_rd_floats(r, s->coorfloat, 1, &v->radius, "/tags/PRIM_RiCylinder/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->coorfloat, 1, &v->zmin, "/tags/PRIM_RiCylinder/fields/1") != 0) return -1;
    if (ob3d_rd_floats(r, s->coorfloat, 1, &v->zmax, "/tags/PRIM_RiCylinder/fields/2") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->thetamax, "/tags/PRIM_RiCylinder/fields/3") != 0) return -1;
    return 0;
}

static int d_prim_hyperboloid(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_prim_hyperboloid *v = (struct ob3d_prim_hyperboloid *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/PRIM_Hyperboloid");
    memset(v, 0, sizeof *v);
    t->u.prim_hyperboloid = v;
    if (ob3d_rd_floats(r, s->coorfloat, 3u, v->point_1, "/tags/PRIM_Hyperboloid/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->coorfloat, 3u, v->point_2, "/tags/PRIM_Hyperboloid/fields/1") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->thetamax, "/tags/PRIM_Hyperboloid/fields/2") != 0) return -1;
    return 0;
}

static int d_prim_ri_paraboloid(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_prim_ri_paraboloid *v = (struct ob3d_prim_ri_paraboloid *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/PRIM_RiParaboloid");
    memset(v, 0, sizeof *v);
    t->u.prim_ri_paraboloid = v;
    if (ob3d_rd_floats(r, s->coorfloat, 1, &v->radiusmax, "/tags/PRIM_RiParaboloid/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->coorfloat, 1, &v->zmin, "/tags/PRIM_RiParaboloid/fields/1") != 0) return -1;
    if (ob3d_rd_floats(r, s->coorfloat, 1, &v->zmax, "/tags/PRIM_RiParaboloid/fields/2") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->thetamax, "/tags/PRIM_RiParaboloid/fields/3") != 0) return -1;
    return 0;
}

static int d_prim_ri_torus(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_prim_ri_torus *v = (struct ob3d_prim_ri_torus *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/PRIM_RiTorus");
    memset(v, 0, sizeof *v);
    t->u.prim_ri_torus = v;
    if (ob3d_rd_floats(r, s->coorfloat, 1, &v->majorrad, "/tags/PRIM_RiTorus/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->coorfloat, 1, &v->minorrad, "/tags/PRIM_RiTorus/fields/1") != 0) return -1;
    if (ob3d_rd_floats(r, s->coorfloat, 1, &v->phimin, "/tags/PRIM_RiTorus/fields/2") != 0) return -1;
    if (ob3d_rd_floats(r, s->coorfloat, 1, &v->phimax, "/tags/PRIM_RiTorus/fields/3") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->thetamax, "/tags/PRIM_RiTorus/fields/4") != 0) return -1;
    return 0;
}

static int d_hier_type(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_hier_type *v = (struct ob3d_hier_type *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/HIER_Type");
    memset(v, 0, sizeof *v);
    t->u.hier_type = v;
    if (ob3d_rd_u32(r, &v->type, "/tags/HIER_Type/fields/0") != 0) return -1;
    return 0;
}

static int d_hier_custom_type_name(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_hier_custom_type_name *v = (struct ob3d_hier_custom_type_name *)ob3d_arena_alloc(r->arena, sizeof *v);
    uint16_t l_namelen = 0;
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/HIER_CustomTypeName");
    memset(v, 0, sizeof *v);
    t->u.hier_custom_type_name = v;
    if (ob3d_rd_u16(r, &l_namelen, "/tags/HIER_CustomTypeName/fields/0") != 0) return -1;
    if (ob3d_rd_text(r, (uint32_t)((uint64_t)l_namelen), &v->name, "/tags/HIER_CustomTypeName/fields/1") != 0) return -1;
    return 0;
}

static int d_hier_hier_status(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_hier_hier_status *v = (struct ob3d_hier_hier_status *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/HIER_HierStatus");
    memset(v, 0, sizeof *v);
    t->u.hier_hier_status = v;
    if (ob3d_rd_u32(r, &v->status, "/tags/HIER_HierStatus/fields/0") != 0) return -1;
    return 0;
}

static int d_hier_bounding_box(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_hier_bounding_box *v = (struct ob3d_hier_bounding_box *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/HIER_BoundingBox");
    memset(v, 0, sizeof *v);
    t->u.hier_bounding_box = v;
    if (ob3d_rd_floats(r, s->float_, 3u, v->low, "/tags/HIER_BoundingBox/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 3u, v->high, "/tags/HIER_BoundingBox/fields/1") != 0) return -1;
    return 0;
}

static int d_hier_lamp_type(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_hier_lamp_type *v = (struct ob3d_hier_lamp_type *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/HIER_LampType");
    memset(v, 0, sizeof *v);
    t->u.hier_lamp_type = v;
    if (ob3d_rd_u16(r, &v->lamptype, "/tags/HIER_LampType/fields/0") != 0) return -1;
    return 0;
}

static int d_hier_size(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_hier_size *v = (struct ob3d_hier_size *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/HIER_Size");
    memset(v, 0, sizeof *v);
    t->u.hier_size = v;
    if (ob3d_rd_floats(r, s->coorfloat, 3u, v->size, "/tags/HIER_Size/fields/0") != 0) return -1;
    return 0;
}

static int d_hier_shear(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_hier_shear *v = (struct ob3d_hier_shear *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/HIER_Shear");
    memset(v, 0, sizeof *v);
    t->u.hier_shear = v;
    if (ob3d_rd_floats(r, s->coorfloat, 6u, v->shear, "/tags/HIER_Shear/fields/0") != 0) return -1;
    return 0;
}

static int d_hier_local_origin(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_hier_local_origin *v = (struct ob3d_hier_local_origin *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/HIER_LocalOrigin");
    memset(v, 0, sizeof *v);
    t->u.hier_local_origin = v;
    if (ob3d_rd_floats(r, s->coorfloat, 3u, v->locorig, "/tags/HIER_LocalOrigin/fields/0") != 0) return -1;
    return 0;
}

static int d_hier_velocity(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_hier_velocity *v = (struct ob3d_hier_velocity *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/HIER_Velocity");
    memset(v, 0, sizeof *v);
    t->u.hier_velocity = v;
    if (ob3d_rd_floats(r, s->coorfloat, 3u, v->velocity, "/tags/HIER_Velocity/fields/0") != 0) return -1;
    return 0;
}

static int d_hier_axes(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_hier_axes *v = (struct ob3d_hier_axes *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/HIER_Axes");
    memset(v, 0, sizeof *v);
    t->u.hier_axes = v;
    if (ob3d_rd_floats(r, s->coorfloat, 9u, v->axes, "/tags/HIER_Axes/fields/0") != 0) return -1;
    return 0;
}

static int d_hier_ypr_angles(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_hier_ypr_angles *v = (struct ob3d_hier_ypr_angles *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/HIER_YPRAngles");
    memset(v, 0, sizeof *v);
    t->u.hier_ypr_angles = v;
    if (ob3d_rd_floats(r, s->float_, 3u, v->yprang, "/tags/HIER_YPRAngles/fields/0") != 0) return -1;
    return 0;
}

static int d_hier_xyz_angles(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_hier_xyz_angles *v = (struct ob3d_hier_xyz_angles *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/HIER_XYZAngles");
    memset(v, 0, sizeof *v);
    t->u.hier_xyz_angles = v;
    if (ob3d_rd_floats(r, s->float_, 3u, v->xyzang, "/tags/HIER_XYZAngles/fields/0") != 0) return -1;
    return 0;
}

static int d_hier_translate(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_hier_translate *v = (struct ob3d_hier_translate *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/HIER_Translate");
    memset(v, 0, sizeof *v);
    t->u.hier_translate = v;
    if (ob3d_rd_floats(r, s->coorfloat, 3u, v->trans, "/tags/HIER_Translate/fields/0") != 0) return -1;
    return 0;
}

static int d_hier_rel_ypr_angles(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_hier_rel_ypr_angles *v = (struct ob3d_hier_rel_ypr_angles *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/HIER_RelYPRAngles");
    memset(v, 0, sizeof *v);
    t->u.hier_rel_ypr_angles = v;
    if (ob3d_rd_floats(r, s->float_, 3u, v->yprang, "/tags/HIER_RelYPRAngles/fields/0") != 0) return -1;
    return 0;
}

static int d_hier_rel_xyz_angles(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_hier_rel_xyz_angles *v = (struct ob3d_hier_rel_xyz_angles *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/HIER_RelXYZAngles");
    memset(v, 0, sizeof *v);
    t->u.hier_rel_xyz_angles = v;
    if (ob3d_rd_floats(r, s->float_, 3u, v->xyzang, "/tags/HIER_RelXYZAngles/fields/0") != 0) return -1;
    return 0;
}

static int d_obsv_observer_hierarchy(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_obsv_observer_hierarchy *v = (struct ob3d_obsv_observer_hierarchy *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OBSV_ObserverHierarchy");
    memset(v, 0, sizeof *v);
    t->u.obsv_observer_hierarchy = v;
    if (ob3d_rd_u32(r, &v->index, "/tags/OBSV_ObserverHierarchy/fields/0") != 0) return -1;
    return 0;
}

static int d_obsv_target_hierarchy(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_obsv_target_hierarchy *v = (struct ob3d_obsv_target_hierarchy *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OBSV_TargetHierarchy");
    memset(v, 0, sizeof *v);
    t->u.obsv_target_hierarchy = v;
    if (ob3d_rd_u32(r, &v->index, "/tags/OBSV_TargetHierarchy/fields/0") != 0) return -1;
    return 0;
}

static int d_obsv_observer(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_obsv_observer *v = (struct ob3d_obsv_observer *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OBSV_Observer");
    memset(v, 0, sizeof *v);
    t->u.obsv_observer = v;
    if (ob3d_rd_floats(r, s->coorfloat, 3u, v->observer, "/tags/OBSV_Observer/fields/0") != 0) return -1;
    return 0;
}

static int d_obsv_target(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_obsv_target *v = (struct ob3d_obsv_target *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OBSV_Target");
    memset(v, 0, sizeof *v);
    t->u.obsv_target = v;
    if (ob3d_rd_floats(r, s->coorfloat, 3u, v->target, "/tags/OBSV_Target/fields/0") != 0) return -1;
    return 0;
}

static int d_obsv_distance(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_obsv_distance *v = (struct ob3d_obsv_distance *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OBSV_Distance");
    memset(v, 0, sizeof *v);
    t->u.obsv_distance = v;
    if (ob3d_rd_floats(r, s->coorfloat, 3u, v->distance, "/tags/OBSV_Distance/fields/0") != 0) return -1;
    return 0;
}

static int d_obsv_orientation(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_obsv_orientation *v = (struct ob3d_obsv_orientation *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OBSV_Orientation");
    memset(v, 0, sizeof *v);
    t->u.obsv_orientation = v;
    if (ob3d_rd_floats(r, s->float_, 3u, v->yprang, "/tags/OBSV_Orientation/fields/0") != 0) return -1;
    return 0;
}

static int d_obsv_tilt(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_obsv_tilt *v = (struct ob3d_obsv_tilt *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OBSV_Tilt");
    memset(v, 0, sizeof *v);
    t->u.obsv_tilt = v;
    if (ob3d_rd_floats(r, s->float_, 1, &v->tilt, "/tags/OBSV_Tilt/fields/0") != 0) return -1;
    return 0;
}

static int d_obsv_field_of_view(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_obsv_field_of_view *v = (struct ob3d_obsv_field_of_view *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OBSV_FieldofView");
    memset(v, 0, sizeof *v);
    t->u.obsv_field_of_view = v;
    if (ob3d_rd_floats(r, s->float_, 1, &v->fieldofview, "/tags/OBSV_FieldofView/fields/0") != 0) return -1;
    return 0;
}

static int d_obsv_recording_medium(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_obsv_recording_medium *v = (struct ob3d_obsv_recording_medium *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OBSV_RecordingMedium");
    memset(v, 0, sizeof *v);
    t->u.obsv_recording_medium = v;
    if (ob3d_rd_floats(r, s->float_, 1, &v->recwidth, "/tags/OBSV_RecordingMedium/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->recheight, "/tags/OBSV_RecordingMedium/fields/1") != 0) return -1;
    return 0;
}

static int d_obsv_focal_length(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_obsv_focal_length *v = (struct ob3d_obsv_focal_length *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OBSV_FocalLength");
    memset(v, 0, sizeof *v);
    t->u.obsv_focal_length = v;
    if (ob3d_rd_floats(r, s->float_, 1, &v->focal_length, "/tags/OBSV_FocalLength/fields/0") != 0) return -1;
    return 0;
}

static int d_obsv_aperture(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_obsv_aperture *v = (struct ob3d_obsv_aperture *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OBSV_Aperture");
    memset(v, 0, sizeof *v);
    t->u.obsv_aperture = v;
    if (ob3d_rd_floats(r, s->float_, 1, &v->aperture, "/tags/OBSV_Aperture/fields/0") != 0) return -1;
    return 0;
}

static int d_obsv_stop_number(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_obsv_stop_number *v = (struct ob3d_obsv_stop_number *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OBSV_StopNumber");
    memset(v, 0, sizeof *v);
    t->u.obsv_stop_number = v;
    if (ob3d_rd_floats(r, s->float_, 1, &v->stopnum, "/tags/OBSV_StopNumber/fields/0") != 0) return -1;
    return 0;
}

static int d_obsv_shutter_speed(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_obsv_shutter_speed *v = (struct ob3d_obsv_shutter_speed *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OBSV_ShutterSpeed");
    memset(v, 0, sizeof *v);
    t->u.obsv_shutter_speed = v;
    if (ob3d_rd_floats(r, s->float_, 1, &v->shutspeed, "/tags/OBSV_ShutterSpeed/fields/0") != 0) return -1;
    return 0;
}

static int d_obsv_separation(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_obsv_separation *v = (struct ob3d_obsv_separation *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/OBSV_Separation");
    memset(v, 0, sizeof *v);
    t->u.obsv_separation = v;
    if (ob3d_rd_floats(r, s->float_, 1, &v->separation, "/tags/OBSV_Separation/fields/0") != 0) return -1;
    return 0;
}

static int d_disp_window_parms(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_disp_window_parms *v = (struct ob3d_disp_window_parms *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/DISP_WindowParms");
    memset(v, 0, sizeof *v);
    t->u.disp_window_parms = v;
    if (ob3d_rd_i16(r, &v->left, "/tags/DISP_WindowParms/fields/0") != 0) return -1;
    if (ob3d_rd_i16(r, &v->top, "/tags/DISP_WindowParms/fields/1") != 0) return -1;
    if (ob3d_rd_i16(r, &v->width, "/tags/DISP_WindowParms/fields/2") != 0) return -1;
    if (ob3d_rd_i16(r, &v->height, "/tags/DISP_WindowParms/fields/3") != 0) return -1;
    return 0;
}

static int d_disp_view_status(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_disp_view_status *v = (struct ob3d_disp_view_status *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/DISP_ViewStatus");
    memset(v, 0, sizeof *v);
    t->u.disp_view_status = v;
    if (ob3d_rd_u32(r, &v->viewstatus, "/tags/DISP_ViewStatus/fields/0") != 0) return -1;
    return 0;
}

static int d_disp_frame_rate(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_disp_frame_rate *v = (struct ob3d_disp_frame_rate *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/DISP_FrameRate");
    memset(v, 0, sizeof *v);
    t->u.disp_frame_rate = v;
    if (ob3d_rd_floats(r, s->float_, 1, &v->framerate, "/tags/DISP_FrameRate/fields/0") != 0) return -1;
    return 0;
}

static int d_back_ground_texture(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_back_ground_texture *v = (struct ob3d_back_ground_texture *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/BACK_GroundTexture");
    memset(v, 0, sizeof *v);
    t->u.back_ground_texture = v;
    if (ob3d_rd_u32(r, &v->texindex, "/tags/BACK_GroundTexture/fields/0") != 0) return -1;
    return 0;
}

static int d_back_sky_texture(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_back_sky_texture *v = (struct ob3d_back_sky_texture *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/BACK_SkyTexture");
    memset(v, 0, sizeof *v);
    t->u.back_sky_texture = v;
    if (ob3d_rd_u32(r, &v->texindex, "/tags/BACK_SkyTexture/fields/0") != 0) return -1;
    return 0;
}

static int d_back_enviro_texture(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_back_enviro_texture *v = (struct ob3d_back_enviro_texture *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/BACK_EnviroTexture");
    memset(v, 0, sizeof *v);
    t->u.back_enviro_texture = v;
    if (ob3d_rd_u32(r, &v->texindex, "/tags/BACK_EnviroTexture/fields/0") != 0) return -1;
    return 0;
}

static int d_attr_colour_size(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_colour_size *v = (struct ob3d_attr_colour_size *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_ColourSize");
    memset(v, 0, sizeof *v);
    t->u.attr_colour_size = v;
    if (ob3d_rd_u16(r, &v->cols, "/tags/ATTR_ColourSize/fields/0") != 0) return -1;
    st->cols = (uint32_t)v->cols;
    return 0;
}

static int d_attr_diffuse(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_diffuse *v = (struct ob3d_attr_diffuse *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_Diffuse");
    memset(v, 0, sizeof *v);
    t->u.attr_diffuse = v;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 1u, "/tags/ATTR_Diffuse/fields/0", "diffuse") != 0) return -1;
    v->diffuse_count = (uint32_t)((uint64_t)st->cols);
    if (ob3d_rd_float_array(r, s->attfloat, v->diffuse_count, &v->diffuse, "/tags/ATTR_Diffuse/fields/0") != 0) return -1;
    return 0;
}

static int d_attr_reflect(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_reflect *v = (struct ob3d_attr_reflect *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_Reflect");
    memset(v, 0, sizeof *v);
    t->u.attr_reflect = v;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 1u, "/tags/ATTR_Reflect/fields/0", "reflect") != 0) return -1;
    v->reflect_count = (uint32_t)((uint64_t)st->cols);
    if (ob3d_rd_float_array(r, s->attfloat, v->reflect_count, &v->reflect, "/tags/ATTR_Reflect/fields/0") != 0) return -1;
    return 0;
}

static int d_attr_transmit(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_transmit *v = (struct ob3d_attr_transmit *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_Transmit");
    memset(v, 0, sizeof *v);
    t->u.attr_transmit = v;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 1u, "/tags/ATTR_Transmit/fields/0", "transmit") != 0) return -1;
    v->transmit_count = (uint32_t)((uint64_t)st->cols);
    if (ob3d_rd_float_array(r, s->attfloat, v->transmit_count, &v->transmit, "/tags/ATTR_Transmit/fields/0") != 0) return -1;
    return 0;
}

static int d_attr_ambient(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_ambient *v = (struct ob3d_attr_ambient *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_Ambient");
    memset(v, 0, sizeof *v);
    t->u.attr_ambient = v;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 1u, "/tags/ATTR_Ambient/fields/0", "ambient") != 0) return -1;
    v->ambient_count = (uint32_t)((uint64_t)st->cols);
    if (ob3d_rd_float_array(r, s->attfloat, v->ambient_count, &v->ambient, "/tags/ATTR_Ambient/fields/0") != 0) return -1;
    return 0;
}

static int d_attr_illumin(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_illumin *v = (struct ob3d_attr_illumin *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_Illumin");
    memset(v, 0, sizeof *v);
    t->u.attr_illumin = v;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 1u, "/tags/ATTR_Illumin/fields/0", "illumin") != 0) return -1;
    v->illumin_count = (uint32_t)((uint64_t)st->cols);
    if (ob3d_rd_float_array(r, s->attfloat, v->illumin_count, &v->illumin, "/tags/ATTR_Illumin/fields/0") != 0) return -1;
    return 0;
}

static int d_attr_opacity(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_opacity *v = (struct ob3d_attr_opacity *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_Opacity");
    memset(v, 0, sizeof *v);
    t->u.attr_opacity = v;
    if (ob3d_rd_floats(r, s->attfloat, 1, &v->opacity, "/tags/ATTR_Opacity/fields/0") != 0) return -1;
    return 0;
}

static int d_attr_index_refract(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_index_refract *v = (struct ob3d_attr_index_refract *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_IndexRefract");
    memset(v, 0, sizeof *v);
    t->u.attr_index_refract = v;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 2u, "/tags/ATTR_IndexRefract/fields/0", "indexref") != 0) return -1;
    v->indexref_count = (uint32_t)((uint64_t)st->cols);
    if (ob3d_rd_float_array(r, s->float_, v->indexref_count, &v->indexref, "/tags/ATTR_IndexRefract/fields/0") != 0) return -1;
    return 0;
}

static int d_attr_spec_high_light(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_spec_high_light *v = (struct ob3d_attr_spec_high_light *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_SpecHighLight");
    memset(v, 0, sizeof *v);
    t->u.attr_spec_high_light = v;
    if (ob3d_rd_floats(r, s->attfloat, 1, &v->specularpercent, "/tags/ATTR_SpecHighLight/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->attfloat, 1, &v->roughness, "/tags/ATTR_SpecHighLight/fields/1") != 0) return -1;
    return 0;
}

static int d_attr_phong_high_light(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_phong_high_light *v = (struct ob3d_attr_phong_high_light *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_PhongHighLight");
    memset(v, 0, sizeof *v);
    t->u.attr_phong_high_light = v;
    if (ob3d_rd_floats(r, s->attfloat, 1, &v->phongpercent, "/tags/ATTR_PhongHighLight/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->attfloat, 1, &v->phongsize, "/tags/ATTR_PhongHighLight/fields/1") != 0) return -1;
    return 0;
}

static int d_attr_highlight_colour(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_highlight_colour *v = (struct ob3d_attr_highlight_colour *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_HighlightColour");
    memset(v, 0, sizeof *v);
    t->u.attr_highlight_colour = v;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 1u, "/tags/ATTR_HighlightColour/fields/0", "highlight") != 0) return -1;
    v->highlight_count = (uint32_t)((uint64_t)st->cols);
    if (ob3d_rd_float_array(r, s->attfloat, v->highlight_count, &v->highlight, "/tags/ATTR_HighlightColour/fields/0") != 0) return -1;
    return 0;
}

static int d_attr_light_intensity(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_light_intensity *v = (struct ob3d_attr_light_intensity *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_LightIntensity");
    memset(v, 0, sizeof *v);
    t->u.attr_light_intensity = v;
    if (ob3d_rd_floats(r, s->attfloat, 1, &v->intensity, "/tags/ATTR_LightIntensity/fields/0") != 0) return -1;
    return 0;
}

static int d_attr_light_direction(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_light_direction *v = (struct ob3d_attr_light_direction *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_LightDirection");
    memset(v, 0, sizeof *v);
    t->u.attr_light_direction = v;
    if (ob3d_rd_floats(r, s->coorfloat, 3u, v->dir, "/tags/ATTR_LightDirection/fields/0") != 0) return -1;
    return 0;
}

static int d_attr_cone_light(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_cone_light *v = (struct ob3d_attr_cone_light *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_ConeLight");
    memset(v, 0, sizeof *v);
    t->u.attr_cone_light = v;
    if (ob3d_rd_floats(r, s->float_, 1, &v->coneangle, "/tags/ATTR_ConeLight/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->conedeltaangle, "/tags/ATTR_ConeLight/fields/1") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->beamdistrib, "/tags/ATTR_ConeLight/fields/2") != 0) return -1;
    return 0;
}

static int d_attr_area_light(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_area_light *v = (struct ob3d_attr_area_light *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_AreaLight");
    memset(v, 0, sizeof *v);
    t->u.attr_area_light = v;
    if (ob3d_rd_u16(r, &v->width, "/tags/ATTR_AreaLight/fields/0") != 0) return -1;
    if (ob3d_rd_u16(r, &v->height, "/tags/ATTR_AreaLight/fields/1") != 0) return -1;
    return 0;
}

static int d_attr_fog(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_fog *v = (struct ob3d_attr_fog *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_Fog");
    memset(v, 0, sizeof *v);
    t->u.attr_fog = v;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 1u, "/tags/ATTR_Fog/fields/0", "col") != 0) return -1;
    v->col_count = (uint32_t)((uint64_t)st->cols);
    if (ob3d_rd_float_array(r, s->attfloat, v->col_count, &v->col, "/tags/ATTR_Fog/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->mindist, "/tags/ATTR_Fog/fields/1") != 0) return -1;
    return 0;
}

static int d_attr_depth_cue(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_depth_cue *v = (struct ob3d_attr_depth_cue *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_DepthCue");
    memset(v, 0, sizeof *v);
    t->u.attr_depth_cue = v;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 1u, "/tags/ATTR_DepthCue/fields/0", "col") != 0) return -1;
    v->col_count = (uint32_t)((uint64_t)st->cols);
    if (ob3d_rd_float_array(r, s->attfloat, v->col_count, &v->col, "/tags/ATTR_DepthCue/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->mindist, "/tags/ATTR_DepthCue/fields/1") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->maxdist, "/tags/ATTR_DepthCue/fields/2") != 0) return -1;
    return 0;
}

static int d_attr_environ_illumin(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_environ_illumin *v = (struct ob3d_attr_environ_illumin *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_EnvironIllumin");
    memset(v, 0, sizeof *v);
    t->u.attr_environ_illumin = v;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 1u, "/tags/ATTR_EnvironIllumin/fields/0", "illum") != 0) return -1;
    v->illum_count = (uint32_t)((uint64_t)st->cols);
    if (ob3d_rd_float_array(r, s->attfloat, v->illum_count, &v->illum, "/tags/ATTR_EnvironIllumin/fields/0") != 0) return -1;
    return 0;
}

static int d_attr_env_index_refract(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_attr_env_index_refract *v = (struct ob3d_attr_env_index_refract *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/ATTR_EnvIndexRefract");
    memset(v, 0, sizeof *v);
    t->u.attr_env_index_refract = v;
    if (ob3d_rd_floats(r, s->float_, 1, &v->index, "/tags/ATTR_EnvIndexRefract/fields/0") != 0) return -1;
    return 0;
}

static int d_txtr_default(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_txtr_default *v = (struct ob3d_txtr_default *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/TXTR_Default");
    memset(v, 0, sizeof *v);
    t->u.txtr_default = v;
    if (ob3d_rd_u32(r, &v->attindex, "/tags/TXTR_Default/fields/0") != 0) return -1;
    return 0;
}

static int d_txtr_render_type(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_txtr_render_type *v = (struct ob3d_txtr_render_type *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/TXTR_RenderType");
    memset(v, 0, sizeof *v);
    t->u.txtr_render_type = v;
    if (ob3d_rd_u32(r, &v->rendertype, "/tags/TXTR_RenderType/fields/0") != 0) return -1;
    return 0;
}

static int d_txtr_space(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_txtr_space *v = (struct ob3d_txtr_space *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/TXTR_Space");
    memset(v, 0, sizeof *v);
    t->u.txtr_space = v;
    if (ob3d_rd_u16(r, &v->size, "/tags/TXTR_Space/fields/0") != 0) return -1;
    st->size = (uint32_t)v->size;
    return 0;
}

static int d_txtr_bounding_box(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_txtr_bounding_box *v = (struct ob3d_txtr_bounding_box *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/TXTR_BoundingBox");
    memset(v, 0, sizeof *v);
    t->u.txtr_bounding_box = v;
    if (ob3d_rd_check_count(r, (uint64_t)st->size, 2u, "/tags/TXTR_BoundingBox/fields/0", "low") != 0) return -1;
    v->low_count = (uint32_t)((uint64_t)st->size);
    if (ob3d_rd_float_array(r, s->coorfloat, v->low_count, &v->low, "/tags/TXTR_BoundingBox/fields/0") != 0) return -1;
    if (ob3d_rd_check_count(r, (uint64_t)st->size, 2u, "/tags/TXTR_BoundingBox/fields/1", "high") != 0) return -1;
    v->high_count = (uint32_t)((uint64_t)st->size);
    if (ob3d_rd_float_array(r, s->coorfloat, v->high_count, &v->high, "/tags/TXTR_BoundingBox/fields/1") != 0) return -1;
    return 0;
}

static int d_txtr_center(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_txtr_center *v = (struct ob3d_txtr_center *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/TXTR_Center");
    memset(v, 0, sizeof *v);
    t->u.txtr_center = v;
    if (ob3d_rd_check_count(r, (uint64_t)st->size, 2u, "/tags/TXTR_Center/fields/0", "cen") != 0) return -1;
    v->cen_count = (uint32_t)((uint64_t)st->size);
    if (ob3d_rd_float_array(r, s->coorfloat, v->cen_count, &v->cen, "/tags/TXTR_Center/fields/0") != 0) return -1;
    return 0;
}

static int d_txtr_bit_map(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_txtr_bit_map *v = (struct ob3d_txtr_bit_map *)ob3d_arena_alloc(r->arena, sizeof *v);
    uint16_t l_namelen = 0;
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/TXTR_BitMap");
    memset(v, 0, sizeof *v);
    t->u.txtr_bit_map = v;
    if (ob3d_rd_u16(r, &l_namelen, "/tags/TXTR_BitMap/fields/0") != 0) return -1;
    if (ob3d_rd_text(r, (uint32_t)((uint64_t)l_namelen), &v->name, "/tags/TXTR_BitMap/fields/1") != 0) return -1;
    if (ob3d_rd_u16(r, &v->channel, "/tags/TXTR_BitMap/fields/2") != 0) return -1;
    return 0;
}

static int d_txtr_checker(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_txtr_checker *v = (struct ob3d_txtr_checker *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/TXTR_Checker");
    memset(v, 0, sizeof *v);
    t->u.txtr_checker = v;
    if (ob3d_rd_check_count(r, (uint64_t)st->size, 2u, "/tags/TXTR_Checker/fields/0", "scale") != 0) return -1;
    v->scale_count = (uint32_t)((uint64_t)st->size);
    if (ob3d_rd_float_array(r, s->coorfloat, v->scale_count, &v->scale, "/tags/TXTR_Checker/fields/0") != 0) return -1;
    {
        uint32_t *tmp;
        if (ob3d_rd_u32s(r, 2u, &tmp, "/tags/TXTR_Checker/fields/1") != 0) return -1;
        memcpy(v->att, tmp, sizeof v->att);
    }
    return 0;
}

static int d_txtr_gradient(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_txtr_gradient *v = (struct ob3d_txtr_gradient *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/TXTR_Gradient");
    memset(v, 0, sizeof *v);
    t->u.txtr_gradient = v;
    if (ob3d_rd_check_count(r, (uint64_t)st->size * 2, 4u, "/tags/TXTR_Gradient/fields/0", "att") != 0) return -1;
    v->att_count = (uint32_t)((uint64_t)st->size * 2);
    if (ob3d_rd_u32s(r, v->att_count, &v->att, "/tags/TXTR_Gradient/fields/0") != 0) return -1;
    return 0;
}

static int d_txtr_brick(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_txtr_brick *v = (struct ob3d_txtr_brick *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/TXTR_Brick");
    memset(v, 0, sizeof *v);
    t->u.txtr_brick = v;
    if (ob3d_rd_floats(r, s->coorfloat, 1, &v->mortscale, "/tags/TXTR_Brick/fields/0") != 0) return -1;
    if (ob3d_rd_check_count(r, (uint64_t)st->size, 2u, "/tags/TXTR_Brick/fields/1", "scale") != 0) return -1;
    v->scale_count = (uint32_t)((uint64_t)st->size);
    if (ob3d_rd_float_array(r, s->coorfloat, v->scale_count, &v->scale, "/tags/TXTR_Brick/fields/1") != 0) return -1;
    {
        uint32_t *tmp;
        if (ob3d_rd_u32s(r, 2u, &tmp, "/tags/TXTR_Brick/fields/2") != 0) return -1;
        memcpy(v->attindex, tmp, sizeof v->attindex);
    }
    return 0;
}

static int d_txtr_wood(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_txtr_wood *v = (struct ob3d_txtr_wood *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/TXTR_Wood");
    memset(v, 0, sizeof *v);
    t->u.txtr_wood = v;
    if (ob3d_rd_floats(r, s->float_, 1, &v->ringscale, "/tags/TXTR_Wood/fields/0") != 0) return -1;
    if (ob3d_rd_u32(r, &v->lightcolour, "/tags/TXTR_Wood/fields/1") != 0) return -1;
    if (ob3d_rd_u32(r, &v->darkcolour, "/tags/TXTR_Wood/fields/2") != 0) return -1;
    return 0;
}

static int d_txtr_wave(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_txtr_wave *v = (struct ob3d_txtr_wave *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/TXTR_Wave");
    memset(v, 0, sizeof *v);
    t->u.txtr_wave = v;
    if (ob3d_rd_i16(r, &v->displacement, "/tags/TXTR_Wave/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->phase, "/tags/TXTR_Wave/fields/1") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->amplitude, "/tags/TXTR_Wave/fields/2") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->wavelength, "/tags/TXTR_Wave/fields/3") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->damping, "/tags/TXTR_Wave/fields/4") != 0) return -1;
    return 0;
}

static int d_txtr_bump_map(ob3d_reader *r, const ob3d_settings *s, rec_state *st, ob3d_tag *t) {
    struct ob3d_txtr_bump_map *v = (struct ob3d_txtr_bump_map *)ob3d_arena_alloc(r->arena, sizeof *v);
    (void)s;
    (void)st;
    if (v == NULL) return oom(r, "/tags/TXTR_BumpMap");
    memset(v, 0, sizeof *v);
    t->u.txtr_bump_map = v;
    if (ob3d_rd_floats(r, s->float_, 1, &v->minheight, "/tags/TXTR_BumpMap/fields/0") != 0) return -1;
    if (ob3d_rd_floats(r, s->float_, 1, &v->maxheight, "/tags/TXTR_BumpMap/fields/1") != 0) return -1;
    return 0;
}

/* A tag list: its count, count_size bytes wide as the schema gives this field, then the tags. */
static int d_tags(ob3d_reader *r, const ob3d_settings *s, rec_state *st, uint32_t i, ob3d_tags *out,
                  const char *path, unsigned count_size) {
    uint32_t n = 0, k;
    if (ob3d_rd_count(r, count_size, &n, path) != 0) return -1;
    if (ob3d_rd_check_count(r, n, 4u, path, "numtags") != 0) return -1;
    out->count = n;
    out->items = (ob3d_tag *)ob3d_arena_array(r->arena, n ? n : 1u, sizeof(ob3d_tag));
    if (out->items == NULL) return oom(r, path);
    for (k = 0; k < n; k++) {
        size_t pos = r->pos;
        uint32_t value = 0;
        int rc;
        ob3d_tag *t = &out->items[k];
        if (ob3d_rd_u32(r, &value, path) != 0) return -1;
        t->id = value;
        switch (value) {
        case OB3D_TAG_OB3D_NAME:
            rc = d_ob3d_name(r, s, st, t);
            break;
        case OB3D_TAG_OB3D_PARENT:
            rc = d_ob3d_parent(r, s, st, t);
            break;
        case OB3D_TAG_OB3D_CLONE:
            rc = d_ob3d_clone(r, s, st, t);
            break;
        case OB3D_TAG_OB3D_REL_SURF:
            rc = d_ob3d_rel_surf(r, s, st, t);
            break;
        case OB3D_TAG_OB3D_TIME_STAMP:
            rc = d_ob3d_time_stamp(r, s, st, t);
            break;
        case OB3D_TAG_OB3D_CYCLE:
            rc = d_ob3d_cycle(r, s, st, t);
            break;
        case OB3D_TAG_OB3D_INTERPOLATION:
            rc = d_ob3d_interpolation(r, s, st, t);
            break;
        case OB3D_TAG_OB3D_TEXTURE:
            rc = d_ob3d_texture(r, s, st, t);
            break;
        case OB3D_TAG_OB3D_SCRIPT:
            rc = d_ob3d_script(r, s, st, t);
            break;
        case OB3D_TAG_VERT_POSITION:
            rc = d_vert_position(r, s, st, t);
            break;
        case OB3D_TAG_VERT_VELOCITY:
            rc = d_vert_velocity(r, s, st, t);
            break;
        case OB3D_TAG_SPLN_BASIS:
            rc = d_spln_basis(r, s, st, t);
            break;
        case OB3D_TAG_SPLN_NURB_ORDER:
            rc = d_spln_nurb_order(r, s, st, t);
            break;
        case OB3D_TAG_SPLN_TRIM_SURF:
            rc = d_spln_trim_surf(r, s, st, t);
            break;
        case OB3D_TAG_SPLN_NURB_KNOTS:
            rc = d_spln_nurb_knots(r, s, st, t);
            break;
        case OB3D_TAG_SPLN_NURB_WEIGHTS:
            rc = d_spln_nurb_weights(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_POINTS:
            rc = d_prim_points(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_POLY_SMOOTHING:
            rc = d_prim_poly_smoothing(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_SURF_BASIS:
            rc = d_prim_surf_basis(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_NURB_ORDER:
            rc = d_prim_nurb_order(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_CONTOURS:
            rc = d_prim_contours(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_NURB_KNOTS:
            rc = d_prim_nurb_knots(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_NURB_WEIGHTS:
            rc = d_prim_nurb_weights(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_TEXTURE_SPACE:
            rc = d_prim_texture_space(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_RECTANGULAR_SOLID:
            rc = d_prim_rectangular_solid(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_ELLIPSOID:
            rc = d_prim_ellipsoid(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_PRISM:
            rc = d_prim_prism(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_SURFACE_REVOLUTION:
            rc = d_prim_surface_revolution(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_SEMI_INFINITE_SPACE:
            rc = d_prim_semi_infinite_space(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_RI_SPHERE:
            rc = d_prim_ri_sphere(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_RI_CONE:
            rc = d_prim_ri_cone(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_RI_DISK:
            rc = d_prim_ri_disk(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_RI_CYLINDER:
            rc = d_prim_ri_cylinder(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_HYPERBOLOID:
            rc = d_prim_hyperboloid(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_RI_PARABOLOID:
            rc = d_prim_ri_paraboloid(r, s, st, t);
            break;
        case OB3D_TAG_PRIM_RI_TORUS:
            rc = d_prim_ri_torus(r, s, st, t);
            break;
        case OB3D_TAG_HIER_TYPE:
            rc = d_hier_type(r, s, st, t);
            break;
        case OB3D_TAG_HIER_CUSTOM_TYPE_NAME:
            rc = d_hier_custom_type_name(r, s, st, t);
            break;
        case OB3D_TAG_HIER_HIER_STATUS:
            rc = d_hier_hier_status(r, s, st, t);
            break;
        case OB3D_TAG_HIER_BOUNDING_BOX:
            rc = d_hier_bounding_box(r, s, st, t);
            break;
        case OB3D_TAG_HIER_LAMP_TYPE:
            rc = d_hier_lamp_type(r, s, st, t);
            break;
        case OB3D_TAG_HIER_SIZE:
            rc = d_hier_size(r, s, st, t);
            break;
        case OB3D_TAG_HIER_SHEAR:
            rc = d_hier_shear(r, s, st, t);
            break;
        case OB3D_TAG_HIER_LOCAL_ORIGIN:
            rc = d_hier_local_origin(r, s, st, t);
            break;
        case OB3D_TAG_HIER_VELOCITY:
            rc = d_hier_velocity(r, s, st, t);
            break;
        case OB3D_TAG_HIER_AXES:
            rc = d_hier_axes(r, s, st, t);
            break;
        case OB3D_TAG_HIER_YPR_ANGLES:
            rc = d_hier_ypr_angles(r, s, st, t);
            break;
        case OB3D_TAG_HIER_XYZ_ANGLES:
            rc = d_hier_xyz_angles(r, s, st, t);
            break;
        case OB3D_TAG_HIER_TRANSLATE:
            rc = d_hier_translate(r, s, st, t);
            break;
        case OB3D_TAG_HIER_REL_YPR_ANGLES:
            rc = d_hier_rel_ypr_angles(r, s, st, t);
            break;
        case OB3D_TAG_HIER_REL_XYZ_ANGLES:
            rc = d_hier_rel_xyz_angles(r, s, st, t);
            break;
        case OB3D_TAG_OBSV_OBSERVER_HIERARCHY:
            rc = d_obsv_observer_hierarchy(r, s, st, t);
            break;
        case OB3D_TAG_OBSV_TARGET_HIERARCHY:
            rc = d_obsv_target_hierarchy(r, s, st, t);
            break;
        case OB3D_TAG_OBSV_OBSERVER:
            rc = d_obsv_observer(r, s, st, t);
            break;
        case OB3D_TAG_OBSV_TARGET:
            rc = d_obsv_target(r, s, st, t);
            break;
        case OB3D_TAG_OBSV_DISTANCE:
            rc = d_obsv_distance(r, s, st, t);
            break;
        case OB3D_TAG_OBSV_ORIENTATION:
            rc = d_obsv_orientation(r, s, st, t);
            break;
        case OB3D_TAG_OBSV_TILT:
            rc = d_obsv_tilt(r, s, st, t);
            break;
        case OB3D_TAG_OBSV_FIELD_OF_VIEW:
            rc = d_obsv_field_of_view(r, s, st, t);
            break;
        case OB3D_TAG_OBSV_RECORDING_MEDIUM:
            rc = d_obsv_recording_medium(r, s, st, t);
            break;
        case OB3D_TAG_OBSV_FOCAL_LENGTH:
            rc = d_obsv_focal_length(r, s, st, t);
            break;
        case OB3D_TAG_OBSV_APERTURE:
            rc = d_obsv_aperture(r, s, st, t);
            break;
        case OB3D_TAG_OBSV_STOP_NUMBER:
            rc = d_obsv_stop_number(r, s, st, t);
            break;
        case OB3D_TAG_OBSV_SHUTTER_SPEED:
            rc = d_obsv_shutter_speed(r, s, st, t);
            break;
        case OB3D_TAG_OBSV_SEPARATION:
            rc = d_obsv_separation(r, s, st, t);
            break;
        case OB3D_TAG_DISP_WINDOW_PARMS:
            rc = d_disp_window_parms(r, s, st, t);
            break;
        case OB3D_TAG_DISP_VIEW_STATUS:
            rc = d_disp_view_status(r, s, st, t);
            break;
        case OB3D_TAG_DISP_FRAME_RATE:
            rc = d_disp_frame_rate(r, s, st, t);
            break;
        case OB3D_TAG_BACK_GROUND_TEXTURE:
            rc = d_back_ground_texture(r, s, st, t);
            break;
        case OB3D_TAG_BACK_SKY_TEXTURE:
            rc = d_back_sky_texture(r, s, st, t);
            break;
        case OB3D_TAG_BACK_ENVIRO_TEXTURE:
            rc = d_back_enviro_texture(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_COLOUR_SIZE:
            rc = d_attr_colour_size(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_DIFFUSE:
            rc = d_attr_diffuse(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_REFLECT:
            rc = d_attr_reflect(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_TRANSMIT:
            rc = d_attr_transmit(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_AMBIENT:
            rc = d_attr_ambient(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_ILLUMIN:
            rc = d_attr_illumin(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_OPACITY:
            rc = d_attr_opacity(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_INDEX_REFRACT:
            rc = d_attr_index_refract(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_SPEC_HIGH_LIGHT:
            rc = d_attr_spec_high_light(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_PHONG_HIGH_LIGHT:
            rc = d_attr_phong_high_light(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_HIGHLIGHT_COLOUR:
            rc = d_attr_highlight_colour(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_LIGHT_INTENSITY:
            rc = d_attr_light_intensity(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_LIGHT_DIRECTION:
            rc = d_attr_light_direction(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_CONE_LIGHT:
            rc = d_attr_cone_light(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_AREA_LIGHT:
            rc = d_attr_area_light(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_FOG:
            rc = d_attr_fog(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_DEPTH_CUE:
            rc = d_attr_depth_cue(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_ENVIRON_ILLUMIN:
            rc = d_attr_environ_illumin(r, s, st, t);
            break;
        case OB3D_TAG_ATTR_ENV_INDEX_REFRACT:
            rc = d_attr_env_index_refract(r, s, st, t);
            break;
        case OB3D_TAG_TXTR_DEFAULT:
            rc = d_txtr_default(r, s, st, t);
            break;
        case OB3D_TAG_TXTR_RENDER_TYPE:
            rc = d_txtr_render_type(r, s, st, t);
            break;
        case OB3D_TAG_TXTR_SPACE:
            rc = d_txtr_space(r, s, st, t);
            break;
        case OB3D_TAG_TXTR_BOUNDING_BOX:
            rc = d_txtr_bounding_box(r, s, st, t);
            break;
        case OB3D_TAG_TXTR_CENTER:
            rc = d_txtr_center(r, s, st, t);
            break;
        case OB3D_TAG_TXTR_BIT_MAP:
            rc = d_txtr_bit_map(r, s, st, t);
            break;
        case OB3D_TAG_TXTR_CHECKER:
            rc = d_txtr_checker(r, s, st, t);
            break;
        case OB3D_TAG_TXTR_GRADIENT:
            rc = d_txtr_gradient(r, s, st, t);
            break;
        case OB3D_TAG_TXTR_BRICK:
            rc = d_txtr_brick(r, s, st, t);
            break;
        case OB3D_TAG_TXTR_WOOD:
            rc = d_txtr_wood(r, s, st, t);
            break;
        case OB3D_TAG_TXTR_WAVE:
            rc = d_txtr_wave(r, s, st, t);
            break;
        case OB3D_TAG_TXTR_BUMP_MAP:
            rc = d_txtr_bump_map(r, s, st, t);
            break;
        default:
            return ob3d_m_tag_unknown(r->err, pos, path, value, i);
        }
        if (rc != 0) return -1;
    }
    return 0;
}

/* ------------------------------------------------------------ chunk decoders */


static int dc_pref(ob3d_reader *r, const ob3d_settings *s, ob3d_chunk *out) {
    ob3d_pref_chunk *c = (ob3d_pref_chunk *)ob3d_arena_alloc(r->arena, sizeof *c);
    (void)s;
    if (c == NULL) return oom(r, "/chunks/PREF");
    memset(c, 0, sizeof *c);
    out->u.pref = c;
    {
        uint16_t l_preflines = 0;
        size_t o_preflines = 0;
        uint32_t l_prefsize = 0;
        o_preflines = r->pos;
        if (ob3d_rd_u16(r, &l_preflines, "/chunks/PREF/record/0") != 0) return -1;
        if (ob3d_rd_u32(r, &l_prefsize, "/chunks/PREF/record/1") != 0) return -1;
        if (ob3d_rd_text(r, (uint32_t)((uint64_t)l_prefsize), &c->prefs, "/chunks/PREF/record/2") != 0) return -1;
        if (ob3d_check_lines(r, &c->prefs, l_preflines, o_preflines, "/chunks/PREF/record/0") != 0) return -1;
    }
    return ob3d_end_check(r, "/chunks/PREF");
}

/* One MACR record, i of its chunk, into rec (zeroed by the caller). */
static int dr_macr(ob3d_reader *r, const ob3d_settings *s, ob3d_macr_record *rec, uint32_t i) {
    uint16_t l_namelen = 0;
    uint32_t l_macsize = 0;
    uint16_t l_maclines = 0;
    size_t o_maclines = 0;
    (void)s;
    (void)i;
    if (ob3d_rd_u16(r, &l_namelen, "/chunks/MACR/record/0") != 0) return -1;
    if (ob3d_rd_text(r, (uint32_t)((uint64_t)l_namelen), &rec->name, "/chunks/MACR/record/1") != 0) return -1;
    if (ob3d_rd_u32(r, &l_macsize, "/chunks/MACR/record/2") != 0) return -1;
    o_maclines = r->pos;
    if (ob3d_rd_u16(r, &l_maclines, "/chunks/MACR/record/3") != 0) return -1;
    if (ob3d_rd_text(r, (uint32_t)((uint64_t)l_macsize), &rec->macro, "/chunks/MACR/record/4") != 0) return -1;
    if (ob3d_check_lines(r, &rec->macro, l_maclines, o_maclines, "/chunks/MACR/record/3") != 0) return -1;
    return 0;
}

static int dc_macr(ob3d_reader *r, const ob3d_settings *s, ob3d_chunk *out) {
    ob3d_macr_chunk *c = (ob3d_macr_chunk *)ob3d_arena_alloc(r->arena, sizeof *c);
    (void)s;
    if (c == NULL) return oom(r, "/chunks/MACR");
    memset(c, 0, sizeof *c);
    out->u.macr = c;
    {
        uint32_t count = 0, i;
        if (ob3d_rd_count(r, 4u, &count, "/chunks/MACR/count") != 0) return -1;
        if (ob3d_rd_check_count(r, count, 8u, "/chunks/MACR", "NumMacros") != 0)
            return -1;
        c->count = count;
        c->records = (ob3d_macr_record *)ob3d_arena_array(r->arena, count ? count : 1u,
                                                                         sizeof(ob3d_macr_record));
        if (c->records == NULL) return oom(r, "/chunks/MACR");
        memset(c->records, 0, (count ? count : 1u) * sizeof(ob3d_macr_record));
        for (i = 0; i < count; i++) {
            if (dr_macr(r, s, &c->records[i], i) != 0) return -1;
        }
    }
    return ob3d_end_check(r, "/chunks/MACR");
}

/* One SBAS record, i of its chunk, into rec (zeroed by the caller). */
static int dr_sbas(ob3d_reader *r, const ob3d_settings *s, ob3d_sbas_record *rec, uint32_t i) {
    (void)s;
    (void)i;
    if (ob3d_rd_u16(r, &rec->basisnum, "/chunks/SBAS/record/0") != 0) return -1;
    if (ob3d_rd_u16(r, &rec->step, "/chunks/SBAS/record/1") != 0) return -1;
    if (ob3d_rd_floats(r, s->coorfloat, 16u, rec->basis, "/chunks/SBAS/record/2") != 0) return -1;
    return 0;
}

static int dc_sbas(ob3d_reader *r, const ob3d_settings *s, ob3d_chunk *out) {
    ob3d_sbas_chunk *c = (ob3d_sbas_chunk *)ob3d_arena_alloc(r->arena, sizeof *c);
    (void)s;
    if (c == NULL) return oom(r, "/chunks/SBAS");
    memset(c, 0, sizeof *c);
    out->u.sbas = c;
    {
        uint32_t count = 0, i;
        if (ob3d_rd_count(r, 4u, &count, "/chunks/SBAS/count") != 0) return -1;
        if (ob3d_rd_check_count(r, count, 36u, "/chunks/SBAS", "NumSBASes") != 0)
            return -1;
        c->count = count;
        c->records = (ob3d_sbas_record *)ob3d_arena_array(r->arena, count ? count : 1u,
                                                                         sizeof(ob3d_sbas_record));
        if (c->records == NULL) return oom(r, "/chunks/SBAS");
        memset(c->records, 0, (count ? count : 1u) * sizeof(ob3d_sbas_record));
        for (i = 0; i < count; i++) {
            if (dr_sbas(r, s, &c->records[i], i) != 0) return -1;
        }
    }
    return ob3d_end_check(r, "/chunks/SBAS");
}

/* One TRGB record, i of its chunk, into rec (zeroed by the caller). */
static int dr_trgb(ob3d_reader *r, const ob3d_settings *s, ob3d_trgb_record *rec, uint32_t i) {
    uint16_t l_num_colours = 0;
    (void)s;
    (void)i;
    if (ob3d_rd_u16(r, &l_num_colours, "/chunks/TRGB/record/0") != 0) return -1;
    if (ob3d_rd_check_count(r, (uint64_t)l_num_colours * 3u, 2u, "/chunks/TRGB/record/1", "ToRGB") != 0) return -1;
    rec->to_rgb_count = (uint32_t)((uint64_t)l_num_colours * 3u);
    if (ob3d_rd_float_array(r, s->float_, rec->to_rgb_count, &rec->to_rgb, "/chunks/TRGB/record/1") != 0) return -1;
    return 0;
}

static int dc_trgb(ob3d_reader *r, const ob3d_settings *s, ob3d_chunk *out) {
    ob3d_trgb_chunk *c = (ob3d_trgb_chunk *)ob3d_arena_alloc(r->arena, sizeof *c);
    (void)s;
    if (c == NULL) return oom(r, "/chunks/TRGB");
    memset(c, 0, sizeof *c);
    out->u.trgb = c;
    {
        uint32_t count = 0, i;
        if (ob3d_rd_count(r, 4u, &count, "/chunks/TRGB/count") != 0) return -1;
        if (ob3d_rd_check_count(r, count, 2u, "/chunks/TRGB", "NumTRGBs") != 0)
            return -1;
        c->count = count;
        c->records = (ob3d_trgb_record *)ob3d_arena_array(r->arena, count ? count : 1u,
                                                                         sizeof(ob3d_trgb_record));
        if (c->records == NULL) return oom(r, "/chunks/TRGB");
        memset(c->records, 0, (count ? count : 1u) * sizeof(ob3d_trgb_record));
        for (i = 0; i < count; i++) {
            if (dr_trgb(r, s, &c->records[i], i) != 0) return -1;
        }
    }
    return ob3d_end_check(r, "/chunks/TRGB");
}

/* One VERT record, i of its chunk, into rec (zeroed by the caller). */
static int dr_vert(ob3d_reader *r, const ob3d_settings *s, ob3d_vert_record *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    (void)s;
    (void)i;
    state_init(st);
    if (d_tags(r, s, st, i, &rec->tags, "/chunks/VERT/record/0", 4u) != 0) return -1;
    return 0;
}

static int dc_vert(ob3d_reader *r, const ob3d_settings *s, ob3d_chunk *out) {
    ob3d_vert_chunk *c = (ob3d_vert_chunk *)ob3d_arena_alloc(r->arena, sizeof *c);
    (void)s;
    if (c == NULL) return oom(r, "/chunks/VERT");
    memset(c, 0, sizeof *c);
    out->u.vert = c;
    {
        uint32_t count = 0, i;
        if (ob3d_rd_count(r, 4u, &count, "/chunks/VERT/count") != 0) return -1;
        if (ob3d_rd_check_count(r, count, 4u, "/chunks/VERT", "NumVERTs") != 0)
            return -1;
        c->count = count;
        c->records = (ob3d_vert_record *)ob3d_arena_array(r->arena, count ? count : 1u,
                                                                         sizeof(ob3d_vert_record));
        if (c->records == NULL) return oom(r, "/chunks/VERT");
        memset(c->records, 0, (count ? count : 1u) * sizeof(ob3d_vert_record));
        for (i = 0; i < count; i++) {
            if (dr_vert(r, s, &c->records[i], i) != 0) return -1;
        }
    }
    return ob3d_end_check(r, "/chunks/VERT");
}

/* One EDGE record, i of its chunk, into rec (zeroed by the caller). */
static int dr_edge(ob3d_reader *r, const ob3d_settings *s, ob3d_edge_record *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    (void)s;
    (void)i;
    state_init(st);
    {
        uint32_t *tmp;
        if (ob3d_rd_u32s(r, 2u, &tmp, "/chunks/EDGE/record/0") != 0) return -1;
        memcpy(rec->points, tmp, sizeof rec->points);
    }
    if (d_tags(r, s, st, i, &rec->tags, "/chunks/EDGE/record/1", 4u) != 0) return -1;
    return 0;
}

static int dc_edge(ob3d_reader *r, const ob3d_settings *s, ob3d_chunk *out) {
    ob3d_edge_chunk *c = (ob3d_edge_chunk *)ob3d_arena_alloc(r->arena, sizeof *c);
    (void)s;
    if (c == NULL) return oom(r, "/chunks/EDGE");
    memset(c, 0, sizeof *c);
    out->u.edge = c;
    {
        uint32_t count = 0, i;
        if (ob3d_rd_count(r, 4u, &count, "/chunks/EDGE/count") != 0) return -1;
        if (ob3d_rd_check_count(r, count, 12u, "/chunks/EDGE", "NumEDGEs") != 0)
            return -1;
        c->count = count;
        c->records = (ob3d_edge_record *)ob3d_arena_array(r->arena, count ? count : 1u,
                                                                         sizeof(ob3d_edge_record));
        if (c->records == NULL) return oom(r, "/chunks/EDGE");
        memset(c->records, 0, (count ? count : 1u) * sizeof(ob3d_edge_record));
        for (i = 0; i < count; i++) {
            if (dr_edge(r, s, &c->records[i], i) != 0) return -1;
        }
    }
    return ob3d_end_check(r, "/chunks/EDGE");
}

/* One SPLN record, i of its chunk, into rec (zeroed by the caller). */
static int dr_spln(ob3d_reader *r, const ob3d_settings *s, ob3d_spln_record *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    uint32_t l_numpts = 0;
    (void)s;
    (void)i;
    state_init(st);
    if (ob3d_rd_u32(r, &l_numpts, "/chunks/SPLN/record/0") != 0) return -1;
    st->spln_numpts = (uint32_t)l_numpts;
    st->has_spln_numpts = 1;
    if (ob3d_rd_check_count(r, (uint64_t)l_numpts, 4u, "/chunks/SPLN/record/1", "points") != 0) return -1;
    rec->points_count = (uint32_t)((uint64_t)l_numpts);
    if (ob3d_rd_u32s(r, rec->points_count, &rec->points, "/chunks/SPLN/record/1") != 0) return -1;
    if (d_tags(r, s, st, i, &rec->tags, "/chunks/SPLN/record/2", 4u) != 0) return -1;
    return 0;
}

static int dc_spln(ob3d_reader *r, const ob3d_settings *s, ob3d_chunk *out) {
    ob3d_spln_chunk *c = (ob3d_spln_chunk *)ob3d_arena_alloc(r->arena, sizeof *c);
    (void)s;
    if (c == NULL) return oom(r, "/chunks/SPLN");
    memset(c, 0, sizeof *c);
    out->u.spln = c;
    {
        uint32_t count = 0, i;
        if (ob3d_rd_count(r, 4u, &count, "/chunks/SPLN/count") != 0) return -1;
        if (ob3d_rd_check_count(r, count, 8u, "/chunks/SPLN", "NumSPLNs") != 0)
            return -1;
        c->count = count;
        c->records = (ob3d_spln_record *)ob3d_arena_array(r->arena, count ? count : 1u,
                                                                         sizeof(ob3d_spln_record));
        if (c->records == NULL) return oom(r, "/chunks/SPLN");
        memset(c->records, 0, (count ? count : 1u) * sizeof(ob3d_spln_record));
        for (i = 0; i < count; i++) {
            if (dr_spln(r, s, &c->records[i], i) != 0) return -1;
        }
    }
    return ob3d_end_check(r, "/chunks/SPLN");
}

/* One PRIM record, i of its chunk, into rec (zeroed by the caller). */
static int dr_prim(ob3d_reader *r, const ob3d_settings *s, ob3d_prim_record *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    (void)s;
    (void)i;
    state_init(st);
    if (d_tags(r, s, st, i, &rec->tags, "/chunks/PRIM/record/0", 4u) != 0) return -1;
    return 0;
}

static int dc_prim(ob3d_reader *r, const ob3d_settings *s, ob3d_chunk *out) {
    ob3d_prim_chunk *c = (ob3d_prim_chunk *)ob3d_arena_alloc(r->arena, sizeof *c);
    (void)s;
    if (c == NULL) return oom(r, "/chunks/PRIM");
    memset(c, 0, sizeof *c);
    out->u.prim = c;
    {
        uint32_t count = 0, i;
        if (ob3d_rd_count(r, 4u, &count, "/chunks/PRIM/count") != 0) return -1;
        if (ob3d_rd_check_count(r, count, 4u, "/chunks/PRIM", "NumPRIMs") != 0)
            return -1;
        c->count = count;
        c->records = (ob3d_prim_record *)ob3d_arena_array(r->arena, count ? count : 1u,
                                                                         sizeof(ob3d_prim_record));
        if (c->records == NULL) return oom(r, "/chunks/PRIM");
        memset(c->records, 0, (count ? count : 1u) * sizeof(ob3d_prim_record));
        for (i = 0; i < count; i++) {
            if (dr_prim(r, s, &c->records[i], i) != 0) return -1;
        }
    }
    return ob3d_end_check(r, "/chunks/PRIM");
}

/* One HIER record, i of its chunk, into rec (zeroed by the caller). */
static int dr_hier(ob3d_reader *r, const ob3d_settings *s, ob3d_hier_record *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    (void)s;
    (void)i;
    state_init(st);
    if (d_tags(r, s, st, i, &rec->tags, "/chunks/HIER/record/0", 4u) != 0) return -1;
    return 0;
}

static int dc_hier(ob3d_reader *r, const ob3d_settings *s, ob3d_chunk *out) {
    ob3d_hier_chunk *c = (ob3d_hier_chunk *)ob3d_arena_alloc(r->arena, sizeof *c);
    (void)s;
    if (c == NULL) return oom(r, "/chunks/HIER");
    memset(c, 0, sizeof *c);
    out->u.hier = c;
    {
        uint32_t count = 0, i;
        if (ob3d_rd_count(r, 4u, &count, "/chunks/HIER/count") != 0) return -1;
        if (ob3d_rd_check_count(r, count, 4u, "/chunks/HIER", "NumHiers") != 0)
            return -1;
        c->count = count;
        c->records = (ob3d_hier_record *)ob3d_arena_array(r->arena, count ? count : 1u,
                                                                         sizeof(ob3d_hier_record));
        if (c->records == NULL) return oom(r, "/chunks/HIER");
        memset(c->records, 0, (count ? count : 1u) * sizeof(ob3d_hier_record));
        for (i = 0; i < count; i++) {
            if (dr_hier(r, s, &c->records[i], i) != 0) return -1;
        }
    }
    return ob3d_end_check(r, "/chunks/HIER");
}

/* One ATTR record, i of its chunk, into rec (zeroed by the caller). */
static int dr_attr(ob3d_reader *r, const ob3d_settings *s, ob3d_attr_record *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    (void)s;
    (void)i;
    state_init(st);
    if (d_tags(r, s, st, i, &rec->tags, "/chunks/ATTR/record/0", 4u) != 0) return -1;
    return 0;
}

static int dc_attr(ob3d_reader *r, const ob3d_settings *s, ob3d_chunk *out) {
    ob3d_attr_chunk *c = (ob3d_attr_chunk *)ob3d_arena_alloc(r->arena, sizeof *c);
    (void)s;
    if (c == NULL) return oom(r, "/chunks/ATTR");
    memset(c, 0, sizeof *c);
    out->u.attr = c;
    {
        uint32_t count = 0, i;
        if (ob3d_rd_count(r, 4u, &count, "/chunks/ATTR/count") != 0) return -1;
        if (ob3d_rd_check_count(r, count, 4u, "/chunks/ATTR", "NumATTRs") != 0)
            return -1;
        c->count = count;
        c->records = (ob3d_attr_record *)ob3d_arena_array(r->arena, count ? count : 1u,
                                                                         sizeof(ob3d_attr_record));
        if (c->records == NULL) return oom(r, "/chunks/ATTR");
        memset(c->records, 0, (count ? count : 1u) * sizeof(ob3d_attr_record));
        for (i = 0; i < count; i++) {
            if (dr_attr(r, s, &c->records[i], i) != 0) return -1;
        }
    }
    return ob3d_end_check(r, "/chunks/ATTR");
}

/* One TXTR record, i of its chunk, into rec (zeroed by the caller). */
static int dr_txtr(ob3d_reader *r, const ob3d_settings *s, ob3d_txtr_record *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    uint16_t l_namelen = 0;
    (void)s;
    (void)i;
    state_init(st);
    if (ob3d_rd_u16(r, &l_namelen, "/chunks/TXTR/record/0") != 0) return -1;
    if (ob3d_rd_text(r, (uint32_t)((uint64_t)l_namelen), &rec->name, "/chunks/TXTR/record/1") != 0) return -1;
    if (d_tags(r, s, st, i, &rec->tags, "/chunks/TXTR/record/2", 4u) != 0) return -1;
    return 0;
}

static int dc_txtr(ob3d_reader *r, const ob3d_settings *s, ob3d_chunk *out) {
    ob3d_txtr_chunk *c = (ob3d_txtr_chunk *)ob3d_arena_alloc(r->arena, sizeof *c);
    (void)s;
    if (c == NULL) return oom(r, "/chunks/TXTR");
    memset(c, 0, sizeof *c);
    out->u.txtr = c;
    {
        uint32_t count = 0, i;
        if (ob3d_rd_count(r, 4u, &count, "/chunks/TXTR/count") != 0) return -1;
        if (ob3d_rd_check_count(r, count, 6u, "/chunks/TXTR", "NumTXTRs") != 0)
            return -1;
        c->count = count;
        c->records = (ob3d_txtr_record *)ob3d_arena_array(r->arena, count ? count : 1u,
                                                                         sizeof(ob3d_txtr_record));
        if (c->records == NULL) return oom(r, "/chunks/TXTR");
        memset(c->records, 0, (count ? count : 1u) * sizeof(ob3d_txtr_record));
        for (i = 0; i < count; i++) {
            if (dr_txtr(r, s, &c->records[i], i) != 0) return -1;
        }
    }
    return ob3d_end_check(r, "/chunks/TXTR");
}

static int dc_back(ob3d_reader *r, const ob3d_settings *s, ob3d_chunk *out) {
    ob3d_back_chunk *c = (ob3d_back_chunk *)ob3d_arena_alloc(r->arena, sizeof *c);
    (void)s;
    if (c == NULL) return oom(r, "/chunks/BACK");
    memset(c, 0, sizeof *c);
    out->u.back = c;
    {
        rec_state state;
        rec_state *st = &state;
        const uint32_t i = 0;
        state_init(st);
        if (d_tags(r, s, st, i, &c->tags, "/chunks/BACK/record/0", 4u) != 0) return -1;
    }
    return ob3d_end_check(r, "/chunks/BACK");
}

/* One OBSV record, i of its chunk, into rec (zeroed by the caller). */
static int dr_obsv(ob3d_reader *r, const ob3d_settings *s, ob3d_obsv_record *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    (void)s;
    (void)i;
    state_init(st);
    if (d_tags(r, s, st, i, &rec->tags, "/chunks/OBSV/record/0", 4u) != 0) return -1;
    return 0;
}

static int dc_obsv(ob3d_reader *r, const ob3d_settings *s, ob3d_chunk *out) {
    ob3d_obsv_chunk *c = (ob3d_obsv_chunk *)ob3d_arena_alloc(r->arena, sizeof *c);
    (void)s;
    if (c == NULL) return oom(r, "/chunks/OBSV");
    memset(c, 0, sizeof *c);
    out->u.obsv = c;
    {
        uint32_t count = 0, i;
        if (ob3d_rd_count(r, 4u, &count, "/chunks/OBSV/count") != 0) return -1;
        if (ob3d_rd_check_count(r, count, 4u, "/chunks/OBSV", "NumOBSVs") != 0)
            return -1;
        c->count = count;
        c->records = (ob3d_obsv_record *)ob3d_arena_array(r->arena, count ? count : 1u,
                                                                         sizeof(ob3d_obsv_record));
        if (c->records == NULL) return oom(r, "/chunks/OBSV");
        memset(c->records, 0, (count ? count : 1u) * sizeof(ob3d_obsv_record));
        for (i = 0; i < count; i++) {
            if (dr_obsv(r, s, &c->records[i], i) != 0) return -1;
        }
    }
    return ob3d_end_check(r, "/chunks/OBSV");
}

/* One DISP record, i of its chunk, into rec (zeroed by the caller). */
static int dr_disp(ob3d_reader *r, const ob3d_settings *s, ob3d_disp_record *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    (void)s;
    (void)i;
    state_init(st);
    if (d_tags(r, s, st, i, &rec->tags, "/chunks/DISP/record/0", 4u) != 0) return -1;
    return 0;
}

static int dc_disp(ob3d_reader *r, const ob3d_settings *s, ob3d_chunk *out) {
    ob3d_disp_chunk *c = (ob3d_disp_chunk *)ob3d_arena_alloc(r->arena, sizeof *c);
    (void)s;
    if (c == NULL) return oom(r, "/chunks/DISP");
    memset(c, 0, sizeof *c);
    out->u.disp = c;
    {
        uint32_t count = 0, i;
        if (ob3d_rd_count(r, 4u, &count, "/chunks/DISP/count") != 0) return -1;
        if (ob3d_rd_check_count(r, count, 4u, "/chunks/DISP", "NumDisps") != 0)
            return -1;
        c->count = count;
        c->records = (ob3d_disp_record *)ob3d_arena_array(r->arena, count ? count : 1u,
                                                                         sizeof(ob3d_disp_record));
        if (c->records == NULL) return oom(r, "/chunks/DISP");
        memset(c->records, 0, (count ? count : 1u) * sizeof(ob3d_disp_record));
        for (i = 0; i < count; i++) {
            if (dr_disp(r, s, &c->records[i], i) != 0) return -1;
        }
    }
    return ob3d_end_check(r, "/chunks/DISP");
}

typedef struct chunk_entry {
    char id[5];
    ob3d_chunk_kind kind;
    ob3d_chunk_decoder decode;
} chunk_entry;

static const chunk_entry chunk_table[] = {
    {"PREF", OB3D_CHUNK_PREF, dc_pref},
    {"MACR", OB3D_CHUNK_MACR, dc_macr},
    {"SBAS", OB3D_CHUNK_SBAS, dc_sbas},
    {"TRGB", OB3D_CHUNK_TRGB, dc_trgb},
    {"VERT", OB3D_CHUNK_VERT, dc_vert},
    {"EDGE", OB3D_CHUNK_EDGE, dc_edge},
    {"SPLN", OB3D_CHUNK_SPLN, dc_spln},
    {"PRIM", OB3D_CHUNK_PRIM, dc_prim},
    {"HIER", OB3D_CHUNK_HIER, dc_hier},
    {"ATTR", OB3D_CHUNK_ATTR, dc_attr},
    {"TXTR", OB3D_CHUNK_TXTR, dc_txtr},
    {"BACK", OB3D_CHUNK_BACK, dc_back},
    {"OBSV", OB3D_CHUNK_OBSV, dc_obsv},
    {"DISP", OB3D_CHUNK_DISP, dc_disp},
};

/* The schema's chunk with this ID, or NULL (a chunk kept raw, R3). */
static const chunk_entry *entry_by_id(const uint8_t *id) {
    size_t t;
    for (t = 0; t < sizeof chunk_table / sizeof chunk_table[0]; t++) {
        if (memcmp(chunk_table[t].id, id, 4) == 0) return &chunk_table[t];
    }
    return NULL;
}

/* The schema's chunk of this kind, or NULL for OB3D_CHUNK_RAW. */
static const chunk_entry *entry_by_kind(ob3d_chunk_kind kind) {
    size_t t;
    for (t = 0; t < sizeof chunk_table / sizeof chunk_table[0]; t++) {
        if (chunk_table[t].kind == kind) return &chunk_table[t];
    }
    return NULL;
}

/* ------------------------------------------------------------ files */

static const ob3d_container container = {"FORM", "OB3D",
                                         "PREF", "/chunks/PREF"};

const char *ob3d_version(void) { return OB3D_VERSION; }

ob3d_doc *ob3d_doc_new(void) {
    ob3d_doc *doc = (ob3d_doc *)calloc(1, sizeof(ob3d_doc));
    if (doc == NULL) return NULL;
    doc->arena = ob3d_arena_new();
    if (doc->arena == NULL) {
        free(doc);
        return NULL;
    }
    return doc;
}

void ob3d_doc_free(ob3d_doc *doc) {
    if (doc == NULL) return;
    ob3d_arena_free(doc->arena);
    free(doc);
}

/* The settings of a PREF text whose chunk body starts at body; bad-pref at the offending line. */
static int pref_text_settings(ob3d_reader *r, uint64_t body, const ob3d_text *text, ob3d_settings *s) {
    size_t bad_line = 0;
    char msg[512];
    if (settings_from_text(text, s, &bad_line, msg, sizeof msg) != 0)
        return ob3d_fail(r->err, OB3D_ERR_BAD_PREF, body + 6u + bad_line, "/pref", "%s", msg);
    return 0;
}

/* Decode the PREF chunk at r (bounded to it) into ch and its settings into s. */
static int decode_pref(ob3d_reader *r, uint64_t body, ob3d_chunk *ch, ob3d_settings *s) {
    ch->kind = OB3D_CHUNK_PREF;
    memcpy(ch->id, "PREF", 4);
    if (dc_pref(r, s, ch) != 0) return -1;
    return pref_text_settings(r, body, &ch->u.pref->prefs, s);
}

/* The decoder of the schema's chunk with this ID, and its kind; NULL for any other (R3). */
static ob3d_chunk_decoder decoder_of(const uint8_t *id, ob3d_chunk_kind *kind) {
    const chunk_entry *e = entry_by_id(id);
    if (e == NULL) return NULL;
    *kind = e->kind;
    return e->decode;
}

static const ob3d_file_decoders file_decoders = {decode_pref, decoder_of, default_settings};

int ob3d_decode(const uint8_t *data, size_t len, const ob3d_options *options, ob3d_doc **out, ob3d_error *err) {
    ob3d_doc *doc;
    memset(err, 0, sizeof *err);
    *out = NULL;
    doc = ob3d_doc_new();
    if (doc == NULL) return ob3d_fail(err, OB3D_ERR_TOO_LARGE, 0, "/container", "out of memory");
    if (ob3d_decode_chunks(&container, &file_decoders, data, len, options != NULL && options->lenient, doc, err) != 0) {
        ob3d_doc_free(doc);
        return -1;
    }
    *out = doc;
    return 0;
}

int ob3d_decode_file(const char *path, const ob3d_options *options, ob3d_doc **out, ob3d_error *err) {
    FILE *f = fopen(path, "rb");
    ob3d_buf data = {NULL, 0, 0, 0};
    uint8_t chunk[65536];
    size_t got;
    int rc;
    if (f == NULL) return ob3d_fail_file(err, path, "read", strerror(errno));
    while ((got = fread(chunk, 1, sizeof chunk, f)) > 0) ob3d_buf_put(&data, chunk, got);
    if (ferror(f) || data.failed) {
        int code = errno;
        fclose(f);
        ob3d_buf_free(&data);
        return ob3d_fail_file(err, path, "read", data.failed ? "out of memory" : strerror(code ? code : EIO));
    }
    fclose(f);
    rc = ob3d_decode(data.data, data.len, options, out, err);
    ob3d_buf_free(&data);
    return rc;
}

/* ------------------------------------------------------------ streaming decode */

/* The counted chunks' record decoders, by chunk kind: one switch a record. */
static int decode_record(ob3d_chunk_kind kind, ob3d_reader *r, const ob3d_settings *s, void *rec, uint32_t i) {
    switch (kind) {
    case OB3D_CHUNK_MACR:
        return dr_macr(r, s, (ob3d_macr_record *)rec, i);
    case OB3D_CHUNK_SBAS:
        return dr_sbas(r, s, (ob3d_sbas_record *)rec, i);
    case OB3D_CHUNK_TRGB:
        return dr_trgb(r, s, (ob3d_trgb_record *)rec, i);
    case OB3D_CHUNK_VERT:
        return dr_vert(r, s, (ob3d_vert_record *)rec, i);
    case OB3D_CHUNK_EDGE:
        return dr_edge(r, s, (ob3d_edge_record *)rec, i);
    case OB3D_CHUNK_SPLN:
        return dr_spln(r, s, (ob3d_spln_record *)rec, i);
    case OB3D_CHUNK_PRIM:
        return dr_prim(r, s, (ob3d_prim_record *)rec, i);
    case OB3D_CHUNK_HIER:
        return dr_hier(r, s, (ob3d_hier_record *)rec, i);
    case OB3D_CHUNK_ATTR:
        return dr_attr(r, s, (ob3d_attr_record *)rec, i);
    case OB3D_CHUNK_TXTR:
        return dr_txtr(r, s, (ob3d_txtr_record *)rec, i);
    case OB3D_CHUNK_OBSV:
        return dr_obsv(r, s, (ob3d_obsv_record *)rec, i);
    case OB3D_CHUNK_DISP:
        return dr_disp(r, s, (ob3d_disp_record *)rec, i);
    default:
        break;
    }
    return -1;
}

typedef struct counted_info {
    ob3d_chunk_kind kind;
    unsigned count_size; /* bytes of its record count, the schema's count_type */
    size_t record_size;
    size_t min_size;
    const char *path;
    const char *count_path;
    const char *count_name;
} counted_info;

static const counted_info counted_table[] = {
    {OB3D_CHUNK_MACR, 4u, sizeof(ob3d_macr_record), 8u, "/chunks/MACR", "/chunks/MACR/count", "NumMacros"},
    {OB3D_CHUNK_SBAS, 4u, sizeof(ob3d_sbas_record), 36u, "/chunks/SBAS", "/chunks/SBAS/count", "NumSBASes"},
    {OB3D_CHUNK_TRGB, 4u, sizeof(ob3d_trgb_record), 2u, "/chunks/TRGB", "/chunks/TRGB/count", "NumTRGBs"},
    {OB3D_CHUNK_VERT, 4u, sizeof(ob3d_vert_record), 4u, "/chunks/VERT", "/chunks/VERT/count", "NumVERTs"},
    {OB3D_CHUNK_EDGE, 4u, sizeof(ob3d_edge_record), 12u, "/chunks/EDGE", "/chunks/EDGE/count", "NumEDGEs"},
    {OB3D_CHUNK_SPLN, 4u, sizeof(ob3d_spln_record), 8u, "/chunks/SPLN", "/chunks/SPLN/count", "NumSPLNs"},
    {OB3D_CHUNK_PRIM, 4u, sizeof(ob3d_prim_record), 4u, "/chunks/PRIM", "/chunks/PRIM/count", "NumPRIMs"},
    {OB3D_CHUNK_HIER, 4u, sizeof(ob3d_hier_record), 4u, "/chunks/HIER", "/chunks/HIER/count", "NumHiers"},
    {OB3D_CHUNK_ATTR, 4u, sizeof(ob3d_attr_record), 4u, "/chunks/ATTR", "/chunks/ATTR/count", "NumATTRs"},
    {OB3D_CHUNK_TXTR, 4u, sizeof(ob3d_txtr_record), 6u, "/chunks/TXTR", "/chunks/TXTR/count", "NumTXTRs"},
    {OB3D_CHUNK_OBSV, 4u, sizeof(ob3d_obsv_record), 4u, "/chunks/OBSV", "/chunks/OBSV/count", "NumOBSVs"},
    {OB3D_CHUNK_DISP, 4u, sizeof(ob3d_disp_record), 4u, "/chunks/DISP", "/chunks/DISP/count", "NumDisps"},
};

static const counted_info *counted_of(ob3d_chunk_kind kind) {
    size_t t;
    for (t = 0; t < sizeof counted_table / sizeof counted_table[0]; t++) {
        if (counted_table[t].kind == kind) return &counted_table[t];
    }
    return NULL;
}

/* Room for one record of any counted chunk. */
typedef union any_record {
    ob3d_macr_record macr;
    ob3d_sbas_record sbas;
    ob3d_trgb_record trgb;
    ob3d_vert_record vert;
    ob3d_edge_record edge;
    ob3d_spln_record spln;
    ob3d_prim_record prim;
    ob3d_hier_record hier;
    ob3d_attr_record attr;
    ob3d_txtr_record txtr;
    ob3d_obsv_record obsv;
    ob3d_disp_record disp;
} any_record;

/* The walk (ob3d_container.c) does the reading; the stream holds what the
 * schema's types decode it into. */
struct ob3d_stream {
    ob3d_walk walk;
    ob3d_settings settings;
    ob3d_chunk pref;
    uint32_t current; /* the chunk of the last item */
    const counted_info *counted;
    ob3d_chunk chunk;
    any_record record;
};

void ob3d_stream_close(ob3d_stream *st) {
    if (st == NULL) return;
    ob3d_walk_close(&st->walk);
    free(st);
}

int ob3d_stream_open(ob3d_source *src, ob3d_stream **out, ob3d_error *err) {
    ob3d_stream *st;
    ob3d_walk *w;
    ob3d_reader r;
    memset(err, 0, sizeof *err);
    *out = NULL;
    st = (ob3d_stream *)calloc(1, sizeof *st);
    if (st == NULL) {
        ob3d_source_close(src);
        return ob3d_fail(err, OB3D_ERR_TOO_LARGE, 0, "/container", "out of memory");
    }
    w = &st->walk;
    if (ob3d_walk_open(w, &container, src, err) != 0) {
        free(st);
        return -1;
    }
    default_settings(&st->settings);
    if (w->pref_index >= 0) {
        if (ob3d_walk_load(w, w->pref_body, w->pref_size, w->keep, &r, err) != 0) goto fail;
        if (decode_pref(&r, 0, &st->pref, &st->settings) != 0) {
            if (err->has_offset) err->offset += w->win.base;
            goto fail;
        }
    }
    *out = st;
    return 0;
fail:
    ob3d_stream_close(st);
    return -1;
}

const ob3d_settings *ob3d_stream_settings(const ob3d_stream *st) { return &st->settings; }

uint64_t ob3d_stream_form_size(const ob3d_stream *st) { return st->walk.end - 8u; }

/* One record of the chunk being streamed, decoded into st->record (ob3d_walk_record's callback). */
static int stream_record(void *ctx, ob3d_reader *r) {
    ob3d_stream *st = (ob3d_stream *)ctx;
    memset(&st->record, 0, st->counted->record_size);
    return decode_record(st->counted->kind, r, &st->settings, &st->record, st->walk.next_record);
}

int ob3d_stream_next(ob3d_stream *st, ob3d_item *item, ob3d_error *err) {
    ob3d_walk *w = &st->walk;
    uint8_t id[4];
    uint64_t offset = 0;
    uint32_t size = 0;
    ob3d_reader r;
    const chunk_entry *entry;
    int rc;
    memset(err, 0, sizeof *err);
    if (w->failed) {
        *err = w->failure;
        return -1;
    }
    if (st->counted != NULL) {
        if (w->next_record < w->count) {
            uint32_t index = w->next_record;
            if (ob3d_walk_record(w, stream_record, st, &offset, err) != 0) return -1;
            memset(item, 0, sizeof *item);
            item->kind = OB3D_ITEM_RECORD;
            item->chunk_index = st->current;
            memcpy(item->id, st->chunk.id, 4);
            item->chunk_kind = st->counted->kind;
            item->offset = offset;
            item->index = index;
            item->record.any = &st->record;
            return 1;
        }
        st->counted = NULL;
        if (ob3d_walk_end_records(w, err) != 0) return -1;
    }
    rc = ob3d_walk_next_chunk(w, id, &offset, &size, err);
    if (rc <= 0) return rc;
    memset(item, 0, sizeof *item);
    item->kind = OB3D_ITEM_CHUNK;
    item->chunk_index = st->current = w->chunk_index - 1u;
    memcpy(item->id, id, 4);
    item->offset = offset;
    item->size = size;
    memset(&st->chunk, 0, sizeof st->chunk);
    memcpy(st->chunk.id, id, 4);
    entry = entry_by_id(id);
    st->chunk.kind = entry != NULL ? entry->kind : OB3D_CHUNK_RAW;
    item->chunk_kind = st->chunk.kind;
    if ((long)item->chunk_index == w->pref_index) {
        item->chunk = &st->pref;
        return 1;
    }
    st->counted = counted_of(st->chunk.kind);
    if (st->counted != NULL) {
        if (ob3d_walk_begin_records(w, offset + 8u, size, st->counted->count_size, st->counted->min_size,
                                    st->counted->path, st->counted->count_path, st->counted->count_name, err) != 0)
            return -1;
        item->records = w->count;
        return 1;
    }
    /* a chunk without records comes whole */
    if (ob3d_walk_load(w, offset + 8u, size, w->scratch, &r, err) != 0) return -1;
    if (entry == NULL) {
        st->chunk.u.raw.len = size;
        st->chunk.u.raw.data = w->win.buf;
    } else if (entry->decode(&r, &st->settings, &st->chunk) != 0) {
        return ob3d_walk_window_fail(w, err);
    }
    item->chunk = &st->chunk;
    return 1;
}

/* ------------------------------------------------------------ tag encoders */

static int e_ob3d_name(ob3d_buf *b, const struct ob3d_ob3d_name *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    {
        uint64_t n = (uint64_t)v->name.len;
        if (n > 65535u) return ob3d_m_model_too_long(err, "name", "UWORD");
        ob3d_buf_u16(b, (uint16_t)n);
    }
    ob3d_buf_put(b, v->name.bytes, v->name.len);
    return 0;
}

static int e_ob3d_parent(ob3d_buf *b, const struct ob3d_ob3d_parent *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u32(b, (uint32_t)v->parent);
    return 0;
}

static int e_ob3d_clone(ob3d_buf *b, const struct ob3d_ob3d_clone *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u32(b, (uint32_t)v->clone);
    return 0;
}

static int e_ob3d_rel_surf(ob3d_buf *b, const struct ob3d_ob3d_rel_surf *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u32(b, (uint32_t)v->relsurf);
    return 0;
}

static int e_ob3d_time_stamp(ob3d_buf *b, const struct ob3d_ob3d_time_stamp *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->timefloat, &v->timestamp, 1, err, "timestamp") != 0) return -1;
    return 0;
}

static int e_ob3d_cycle(ob3d_buf *b, const struct ob3d_ob3d_cycle *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->timefloat, &v->start, 1, err, "start") != 0) return -1;
    if (ob3d_wr_floats(b, s->timefloat, &v->length, 1, err, "length") != 0) return -1;
    return 0;
}

static int e_ob3d_interpolation(ob3d_buf *b, const struct ob3d_ob3d_interpolation *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u32(b, (uint32_t)v->status);
    return 0;
}

static int e_ob3d_texture(ob3d_buf *b, const struct ob3d_ob3d_texture *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u32(b, (uint32_t)v->texture);
    return 0;
}

static int e_ob3d_script(ob3d_buf *b, const struct ob3d_ob3d_script *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    {
        uint64_t n = (uint64_t)v->name.len;
        if (n > 65535u) return ob3d_m_model_too_long(err, "name", "UWORD");
        ob3d_buf_u16(b, (uint16_t)n);
    }
    ob3d_buf_put(b, v->name.bytes, v->name.len);
    return 0;
}

static int e_vert_position(ob3d_buf *b, const struct ob3d_vert_position *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, v->position, 3u, err, "position") != 0) return -1;
    return 0;
}

static int e_vert_velocity(ob3d_buf *b, const struct ob3d_vert_velocity *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, v->velocity, 3u, err, "velocity") != 0) return -1;
    return 0;
}

static int e_spln_basis(ob3d_buf *b, const struct ob3d_spln_basis *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u16(b, (uint16_t)v->basisnum);
    return 0;
}

static int e_spln_nurb_order(ob3d_buf *b, const struct ob3d_spln_nurb_order *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u16(b, (uint16_t)v->order);
    return 0;
}

static int e_spln_trim_surf(ob3d_buf *b, const struct ob3d_spln_trim_surf *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u32(b, (uint32_t)v->trimsurf);
    return 0;
}

static int e_spln_nurb_knots(ob3d_buf *b, const struct ob3d_spln_nurb_knots *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    {
        uint64_t n = (uint64_t)v->knots_count;
        if (n > 65535u) return ob3d_m_model_too_long(err, "knots", "UWORD");
        ob3d_buf_u16(b, (uint16_t)n);
    }
    if (ob3d_wr_floats(b, s->float_, v->knots, v->knots_count, err, "knots") != 0) return -1;
    return 0;
}

static int e_spln_nurb_weights(ob3d_buf *b, const struct ob3d_spln_nurb_weights *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (!st->has_spln_numpts) return ob3d_fail_model(err, "weights", OB3D_T_STATE_UNKNOWN, "SPLN_NURBWeights", "spln_numpts");
    if ((uint64_t)v->weights_count != (uint64_t)st->spln_numpts) return ob3d_m_model_size_rule(err, "weights", v->weights_count, (uint64_t)st->spln_numpts);
    if (ob3d_wr_floats(b, s->coorfloat, v->weights, v->weights_count, err, "weights") != 0) return -1;
    return 0;
}

static int e_prim_points(ob3d_buf *b, const struct ob3d_prim_points *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    {
        uint64_t n = (uint64_t)v->points_count;
        if (n > 4294967295u) return ob3d_m_model_too_long(err, "points", "ULONG");
        ob3d_buf_u32(b, (uint32_t)n);
        st->prim_numpts = (uint32_t)n;
        st->has_prim_numpts = 1;
    }
    {
        uint32_t k;
        for (k = 0; k < v->points_count; k++) ob3d_buf_u32(b, (uint32_t)v->points[k]);
    }
    return 0;
}

static int e_prim_poly_smoothing(ob3d_buf *b, const struct ob3d_prim_poly_smoothing *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u16(b, (uint16_t)v->smoothing);
    return 0;
}

static int e_prim_surf_basis(ob3d_buf *b, const struct ob3d_prim_surf_basis *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u16(b, (uint16_t)v->ubasis);
    ob3d_buf_u16(b, (uint16_t)v->vbasis);
    return 0;
}

static int e_prim_nurb_order(ob3d_buf *b, const struct ob3d_prim_nurb_order *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u16(b, (uint16_t)v->uorder);
    ob3d_buf_u16(b, (uint16_t)v->vorder);
    return 0;
}

static int e_prim_contours(ob3d_buf *b, const struct ob3d_prim_contours *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u16(b, (uint16_t)v->ucon);
    ob3d_buf_u16(b, (uint16_t)v->vcon);
    return 0;
}

static int e_prim_nurb_knots(ob3d_buf *b, const struct ob3d_prim_nurb_knots *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    {
        uint64_t n = (uint64_t)v->uknots_count;
        if (n > 65535u) return ob3d_m_model_too_long(err, "uknots", "UWORD");
        ob3d_buf_u16(b, (uint16_t)n);
    }
    {
        uint64_t n = (uint64_t)v->vknots_count;
        if (n > 65535u) return ob3d_m_model_too_long(err, "vknots", "UWORD");
        ob3d_buf_u16(b, (uint16_t)n);
    }
    if (ob3d_wr_floats(b, s->float_, v->uknots, v->uknots_count, err, "uknots") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, v->vknots, v->vknots_count, err, "vknots") != 0) return -1;
    return 0;
}

static int e_prim_nurb_weights(ob3d_buf *b, const struct ob3d_prim_nurb_weights *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (!st->has_prim_numpts) return ob3d_fail_model(err, "weights", OB3D_T_STATE_UNKNOWN, "PRIM_NURBWeights", "prim_numpts");
    if ((uint64_t)v->weights_count != (uint64_t)st->prim_numpts) return ob3d_m_model_size_rule(err, "weights", v->weights_count, (uint64_t)st->prim_numpts);
    if (ob3d_wr_floats(b, s->coorfloat, v->weights, v->weights_count, err, "weights") != 0) return -1;
    return 0;
}

static int e_prim_texture_space(ob3d_buf *b, const struct ob3d_prim_texture_space *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, &v->umin, 1, err, "umin") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->vmin, 1, err, "vmin") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->umax, 1, err, "umax") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->vmax, 1, err, "vmax") != 0) return -1;
    return 0;
}

static int e_prim_prism(ob3d_buf *b, const struct ob3d_prim_prism *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u32(b, (uint32_t)v->hierindex);
    return 0;
}

static int e_prim_surface_revolution(ob3d_buf *b, const struct ob3d_prim_surface_revolution *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u16(b, (uint16_t)v->axis);
    if (ob3d_wr_floats(b, s->float_, &v->anglerev, 1, err, "anglerev") != 0) return -1;
    return 0;
}

static int e_prim_semi_infinite_space(ob3d_buf *b, const struct ob3d_prim_semi_infinite_space *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, v->vec_1, 3u, err, "vec1") != 0) return -1;
    if (ob3d_wr_floats(b, s->coorfloat, v->vec_2, 3u, err, "vec2") != 0) return -1;
    return 0;
}

static int e_prim_ri_sphere(ob3d_buf *b, const struct ob3d_prim_ri_sphere *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, &v->radius, 1, err, "radius") != 0) return -1;
    if (ob3d_wr_floats(b, s->coorfloat, &v->zmin, 1, err, "zmin") != 0) return -1;
    if (ob3d_wr_floats(b, s->coorfloat, &v->zmax, 1, err, "zmax") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->thetamax, 1, err, "thetamax") != 0) return -1;
    return 0;
}

static int e_prim_ri_cone(ob3d_buf *b, const struct ob3d_prim_ri_cone *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, &v->radius, 1, err, "radius") != 0) return -1;
    if (ob3d_wr_floats(b, s->coorfloat, &v->height, 1, err, "height") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->thetamax, 1, err, "thetamax") != 0) return -1;
    return 0;
}

static int e_prim_ri_disk(ob3d_buf *b, const struct ob3d_prim_ri_disk *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, &v->radius, 1, err, "radius") != 0) return -1;
    if (ob3d_wr_floats(b, s->coorfloat, &v->height, 1, err, "height") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->thetamax, 1, err, "thetamax") != 0) return -1;
    return 0;
}

static int e_prim_ri_cylinder(ob3d_buf *b, const struct ob3d_prim_ri_cylinder *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, &v->radius, 1, err, "radius") != 0) return -1;
    if (ob3d_wr_floats(b, s->coorfloat, &v->zmin, 1, err, "zmin") != 0) return -1;
    if (ob3d_wr_floats(b, s->coorfloat, &v->zmax, 1, err, "zmax") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->thetamax, 1, err, "thetamax") != 0) return -1;
    return 0;
}

static int e_prim_hyperboloid(ob3d_buf *b, const struct ob3d_prim_hyperboloid *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, v->point_1, 3u, err, "point1") != 0) return -1;
    if (ob3d_wr_floats(b, s->coorfloat, v->point_2, 3u, err, "point2") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->thetamax, 1, err, "thetamax") != 0) return -1;
    return 0;
}

static int e_prim_ri_paraboloid(ob3d_buf *b, const struct ob3d_prim_ri_paraboloid *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, &v->radiusmax, 1, err, "radiusmax") != 0) return -1;
    if (ob3d_wr_floats(b, s->coorfloat, &v->zmin, 1, err, "zmin") != 0) return -1;
    if (ob3d_wr_floats(b, s->coorfloat, &v->zmax, 1, err, "zmax") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->thetamax, 1, err, "thetamax") != 0) return -1;
    return 0;
}

static int e_prim_ri_torus(ob3d_buf *b, const struct ob3d_prim_ri_torus *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, &v->majorrad, 1, err, "majorrad") != 0) return -1;
    if (ob3d_wr_floats(b, s->coorfloat, &v->minorrad, 1, err, "minorrad") != 0) return -1;
    if (ob3d_wr_floats(b, s->coorfloat, &v->phimin, 1, err, "phimin") != 0) return -1;
    if (ob3d_wr_floats(b, s->coorfloat, &v->phimax, 1, err, "phimax") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->thetamax, 1, err, "thetamax") != 0) return -1;
    return 0;
}

static int e_hier_type(ob3d_buf *b, const struct ob3d_hier_type *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u32(b, (uint32_t)v->type);
    return 0;
}

static int e_hier_custom_type_name(ob3d_buf *b, const struct ob3d_hier_custom_type_name *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    {
        uint64_t n = (uint64_t)v->name.len;
        if (n > 65535u) return ob3d_m_model_too_long(err, "name", "UWORD");
        ob3d_buf_u16(b, (uint16_t)n);
    }
    ob3d_buf_put(b, v->name.bytes, v->name.len);
    return 0;
}

static int e_hier_hier_status(ob3d_buf *b, const struct ob3d_hier_hier_status *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u32(b, (uint32_t)v->status);
    return 0;
}

static int e_hier_bounding_box(ob3d_buf *b, const struct ob3d_hier_bounding_box *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, v->low, 3u, err, "low") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, v->high, 3u, err, "high") != 0) return -1;
    return 0;
}

static int e_hier_lamp_type(ob3d_buf *b, const struct ob3d_hier_lamp_type *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u16(b, (uint16_t)v->lamptype);
    return 0;
}

static int e_hier_size(ob3d_buf *b, const struct ob3d_hier_size *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, v->size, 3u, err, "size") != 0) return -1;
    return 0;
}

static int e_hier_shear(ob3d_buf *b, const struct ob3d_hier_shear *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, v->shear, 6u, err, "shear") != 0) return -1;
    return 0;
}

static int e_hier_local_origin(ob3d_buf *b, const struct ob3d_hier_local_origin *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, v->locorig, 3u, err, "locorig") != 0) return -1;
    return 0;
}

static int e_hier_velocity(ob3d_buf *b, const struct ob3d_hier_velocity *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, v->velocity, 3u, err, "velocity") != 0) return -1;
    return 0;
}

static int e_hier_axes(ob3d_buf *b, const struct ob3d_hier_axes *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, v->axes, 9u, err, "axes") != 0) return -1;
    return 0;
}

static int e_hier_ypr_angles(ob3d_buf *b, const struct ob3d_hier_ypr_angles *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, v->yprang, 3u, err, "yprang") != 0) return -1;
    return 0;
}

static int e_hier_xyz_angles(ob3d_buf *b, const struct ob3d_hier_xyz_angles *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, v->xyzang, 3u, err, "xyzang") != 0) return -1;
    return 0;
}

static int e_hier_translate(ob3d_buf *b, const struct ob3d_hier_translate *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, v->trans, 3u, err, "trans") != 0) return -1;
    return 0;
}

static int e_hier_rel_ypr_angles(ob3d_buf *b, const struct ob3d_hier_rel_ypr_angles *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, v->yprang, 3u, err, "yprang") != 0) return -1;
    return 0;
}

static int e_hier_rel_xyz_angles(ob3d_buf *b, const struct ob3d_hier_rel_xyz_angles *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, v->xyzang, 3u, err, "xyzang") != 0) return -1;
    return 0;
}

static int e_obsv_observer_hierarchy(ob3d_buf *b, const struct ob3d_obsv_observer_hierarchy *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u32(b, (uint32_t)v->index);
    return 0;
}

static int e_obsv_target_hierarchy(ob3d_buf *b, const struct ob3d_obsv_target_hierarchy *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u32(b, (uint32_t)v->index);
    return 0;
}

static int e_obsv_observer(ob3d_buf *b, const struct ob3d_obsv_observer *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, v->observer, 3u, err, "Observer") != 0) return -1;
    return 0;
}

static int e_obsv_target(ob3d_buf *b, const struct ob3d_obsv_target *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, v->target, 3u, err, "Target") != 0) return -1;
    return 0;
}

static int e_obsv_distance(ob3d_buf *b, const struct ob3d_obsv_distance *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, v->distance, 3u, err, "Distance") != 0) return -1;
    return 0;
}

static int e_obsv_orientation(ob3d_buf *b, const struct ob3d_obsv_orientation *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, v->yprang, 3u, err, "yprang") != 0) return -1;
    return 0;
}

static int e_obsv_tilt(ob3d_buf *b, const struct ob3d_obsv_tilt *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, &v->tilt, 1, err, "tilt") != 0) return -1;
    return 0;
}

static int e_obsv_field_of_view(ob3d_buf *b, const struct ob3d_obsv_field_of_view *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, &v->fieldofview, 1, err, "fieldofview") != 0) return -1;
    return 0;
}

static int e_obsv_recording_medium(ob3d_buf *b, const struct ob3d_obsv_recording_medium *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, &v->recwidth, 1, err, "recwidth") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->recheight, 1, err, "recheight") != 0) return -1;
    return 0;
}

static int e_obsv_focal_length(ob3d_buf *b, const struct ob3d_obsv_focal_length *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, &v->focal_length, 1, err, "FocalLength") != 0) return -1;
    return 0;
}

static int e_obsv_aperture(ob3d_buf *b, const struct ob3d_obsv_aperture *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, &v->aperture, 1, err, "aperture") != 0) return -1;
    return 0;
}

static int e_obsv_stop_number(ob3d_buf *b, const struct ob3d_obsv_stop_number *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, &v->stopnum, 1, err, "stopnum") != 0) return -1;
    return 0;
}

static int e_obsv_shutter_speed(ob3d_buf *b, const struct ob3d_obsv_shutter_speed *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, &v->shutspeed, 1, err, "shutspeed") != 0) return -1;
    return 0;
}

static int e_obsv_separation(ob3d_buf *b, const struct ob3d_obsv_separation *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, &v->separation, 1, err, "separation") != 0) return -1;
    return 0;
}

static int e_disp_window_parms(ob3d_buf *b, const struct ob3d_disp_window_parms *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u16(b, (uint16_t)v->left);
    ob3d_buf_u16(b, (uint16_t)v->top);
    ob3d_buf_u16(b, (uint16_t)v->width);
    ob3d_buf_u16(b, (uint16_t)v->height);
    return 0;
}

static int e_disp_view_status(ob3d_buf *b, const struct ob3d_disp_view_status *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u32(b, (uint32_t)v->viewstatus);
    return 0;
}

static int e_disp_frame_rate(ob3d_buf *b, const struct ob3d_disp_frame_rate *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, &v->framerate, 1, err, "framerate") != 0) return -1;
    return 0;
}

static int e_back_ground_texture(ob3d_buf *b, const struct ob3d_back_ground_texture *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u32(b, (uint32_t)v->texindex);
    return 0;
}

static int e_back_sky_texture(ob3d_buf *b, const struct ob3d_back_sky_texture *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u32(b, (uint32_t)v->texindex);
    return 0;
}

static int e_back_enviro_texture(ob3d_buf *b, const struct ob3d_back_enviro_texture *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u32(b, (uint32_t)v->texindex);
    return 0;
}

static int e_attr_colour_size(ob3d_buf *b, const struct ob3d_attr_colour_size *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u16(b, (uint16_t)v->cols);
    st->cols = (uint32_t)v->cols;
    return 0;
}

static int e_attr_diffuse(ob3d_buf *b, const struct ob3d_attr_diffuse *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if ((uint64_t)v->diffuse_count != (uint64_t)st->cols) return ob3d_m_model_size_rule(err, "diffuse", v->diffuse_count, (uint64_t)st->cols);
    if (ob3d_wr_floats(b, s->attfloat, v->diffuse, v->diffuse_count, err, "diffuse") != 0) return -1;
    return 0;
}

static int e_attr_reflect(ob3d_buf *b, const struct ob3d_attr_reflect *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if ((uint64_t)v->reflect_count != (uint64_t)st->cols) return ob3d_m_model_size_rule(err, "reflect", v->reflect_count, (uint64_t)st->cols);
    if (ob3d_wr_floats(b, s->attfloat, v->reflect, v->reflect_count, err, "reflect") != 0) return -1;
    return 0;
}

static int e_attr_transmit(ob3d_buf *b, const struct ob3d_attr_transmit *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if ((uint64_t)v->transmit_count != (uint64_t)st->cols) return ob3d_m_model_size_rule(err, "transmit", v->transmit_count, (uint64_t)st->cols);
    if (ob3d_wr_floats(b, s->attfloat, v->transmit, v->transmit_count, err, "transmit") != 0) return -1;
    return 0;
}

static int e_attr_ambient(ob3d_buf *b, const struct ob3d_attr_ambient *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if ((uint64_t)v->ambient_count != (uint64_t)st->cols) return ob3d_m_model_size_rule(err, "ambient", v->ambient_count, (uint64_t)st->cols);
    if (ob3d_wr_floats(b, s->attfloat, v->ambient, v->ambient_count, err, "ambient") != 0) return -1;
    return 0;
}

static int e_attr_illumin(ob3d_buf *b, const struct ob3d_attr_illumin *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if ((uint64_t)v->illumin_count != (uint64_t)st->cols) return ob3d_m_model_size_rule(err, "illumin", v->illumin_count, (uint64_t)st->cols);
    if (ob3d_wr_floats(b, s->attfloat, v->illumin, v->illumin_count, err, "illumin") != 0) return -1;
    return 0;
}

static int e_attr_opacity(ob3d_buf *b, const struct ob3d_attr_opacity *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->attfloat, &v->opacity, 1, err, "opacity") != 0) return -1;
    return 0;
}

static int e_attr_index_refract(ob3d_buf *b, const struct ob3d_attr_index_refract *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if ((uint64_t)v->indexref_count != (uint64_t)st->cols) return ob3d_m_model_size_rule(err, "indexref", v->indexref_count, (uint64_t)st->cols);
    if (ob3d_wr_floats(b, s->float_, v->indexref, v->indexref_count, err, "indexref") != 0) return -1;
    return 0;
}

static int e_attr_spec_high_light(ob3d_buf *b, const struct ob3d_attr_spec_high_light *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->attfloat, &v->specularpercent, 1, err, "specularpercent") != 0) return -1;
    if (ob3d_wr_floats(b, s->attfloat, &v->roughness, 1, err, "roughness") != 0) return -1;
    return 0;
}

static int e_attr_phong_high_light(ob3d_buf *b, const struct ob3d_attr_phong_high_light *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->attfloat, &v->phongpercent, 1, err, "phongpercent") != 0) return -1;
    if (ob3d_wr_floats(b, s->attfloat, &v->phongsize, 1, err, "phongsize") != 0) return -1;
    return 0;
}

static int e_attr_highlight_colour(ob3d_buf *b, const struct ob3d_attr_highlight_colour *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if ((uint64_t)v->highlight_count != (uint64_t)st->cols) return ob3d_m_model_size_rule(err, "highlight", v->highlight_count, (uint64_t)st->cols);
    if (ob3d_wr_floats(b, s->attfloat, v->highlight, v->highlight_count, err, "highlight") != 0) return -1;
    return 0;
}

static int e_attr_light_intensity(ob3d_buf *b, const struct ob3d_attr_light_intensity *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->attfloat, &v->intensity, 1, err, "intensity") != 0) return -1;
    return 0;
}

static int e_attr_light_direction(ob3d_buf *b, const struct ob3d_attr_light_direction *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, v->dir, 3u, err, "dir") != 0) return -1;
    return 0;
}

static int e_attr_cone_light(ob3d_buf *b, const struct ob3d_attr_cone_light *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, &v->coneangle, 1, err, "coneangle") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->conedeltaangle, 1, err, "conedeltaangle") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->beamdistrib, 1, err, "beamdistrib") != 0) return -1;
    return 0;
}

static int e_attr_area_light(ob3d_buf *b, const struct ob3d_attr_area_light *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u16(b, (uint16_t)v->width);
    ob3d_buf_u16(b, (uint16_t)v->height);
    return 0;
}

static int e_attr_fog(ob3d_buf *b, const struct ob3d_attr_fog *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if ((uint64_t)v->col_count != (uint64_t)st->cols) return ob3d_m_model_size_rule(err, "col", v->col_count, (uint64_t)st->cols);
    if (ob3d_wr_floats(b, s->attfloat, v->col, v->col_count, err, "col") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->mindist, 1, err, "mindist") != 0) return -1;
    return 0;
}

static int e_attr_depth_cue(ob3d_buf *b, const struct ob3d_attr_depth_cue *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if ((uint64_t)v->col_count != (uint64_t)st->cols) return ob3d_m_model_size_rule(err, "col", v->col_count, (uint64_t)st->cols);
    if (ob3d_wr_floats(b, s->attfloat, v->col, v->col_count, err, "col") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->mindist, 1, err, "mindist") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->maxdist, 1, err, "maxdist") != 0) return -1;
    return 0;
}

static int e_attr_environ_illumin(ob3d_buf *b, const struct ob3d_attr_environ_illumin *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if ((uint64_t)v->illum_count != (uint64_t)st->cols) return ob3d_m_model_size_rule(err, "illum", v->illum_count, (uint64_t)st->cols);
    if (ob3d_wr_floats(b, s->attfloat, v->illum, v->illum_count, err, "illum") != 0) return -1;
    return 0;
}

static int e_attr_env_index_refract(ob3d_buf *b, const struct ob3d_attr_env_index_refract *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, &v->index, 1, err, "index") != 0) return -1;
    return 0;
}

static int e_txtr_default(ob3d_buf *b, const struct ob3d_txtr_default *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u32(b, (uint32_t)v->attindex);
    return 0;
}

static int e_txtr_render_type(ob3d_buf *b, const struct ob3d_txtr_render_type *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u32(b, (uint32_t)v->rendertype);
    return 0;
}

static int e_txtr_space(ob3d_buf *b, const struct ob3d_txtr_space *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u16(b, (uint16_t)v->size);
    st->size = (uint32_t)v->size;
    return 0;
}

static int e_txtr_bounding_box(ob3d_buf *b, const struct ob3d_txtr_bounding_box *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if ((uint64_t)v->low_count != (uint64_t)st->size) return ob3d_m_model_size_rule(err, "low", v->low_count, (uint64_t)st->size);
    if (ob3d_wr_floats(b, s->coorfloat, v->low, v->low_count, err, "low") != 0) return -1;
    if ((uint64_t)v->high_count != (uint64_t)st->size) return ob3d_m_model_size_rule(err, "high", v->high_count, (uint64_t)st->size);
    if (ob3d_wr_floats(b, s->coorfloat, v->high, v->high_count, err, "high") != 0) return -1;
    return 0;
}

static int e_txtr_center(ob3d_buf *b, const struct ob3d_txtr_center *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if ((uint64_t)v->cen_count != (uint64_t)st->size) return ob3d_m_model_size_rule(err, "cen", v->cen_count, (uint64_t)st->size);
    if (ob3d_wr_floats(b, s->coorfloat, v->cen, v->cen_count, err, "cen") != 0) return -1;
    return 0;
}

static int e_txtr_bit_map(ob3d_buf *b, const struct ob3d_txtr_bit_map *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    {
        uint64_t n = (uint64_t)v->name.len;
        if (n > 65535u) return ob3d_m_model_too_long(err, "name", "UWORD");
        ob3d_buf_u16(b, (uint16_t)n);
    }
    ob3d_buf_put(b, v->name.bytes, v->name.len);
    ob3d_buf_u16(b, (uint16_t)v->channel);
    return 0;
}

static int e_txtr_checker(ob3d_buf *b, const struct ob3d_txtr_checker *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if ((uint64_t)v->scale_count != (uint64_t)st->size) return ob3d_m_model_size_rule(err, "scale", v->scale_count, (uint64_t)st->size);
    if (ob3d_wr_floats(b, s->coorfloat, v->scale, v->scale_count, err, "scale") != 0) return -1;
    {
        uint32_t k;
        for (k = 0; k < 2u; k++) ob3d_buf_u32(b, (uint32_t)v->att[k]);
    }
    return 0;
}

static int e_txtr_gradient(ob3d_buf *b, const struct ob3d_txtr_gradient *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if ((uint64_t)v->att_count != (uint64_t)st->size * 2) return ob3d_m_model_size_rule(err, "att", v->att_count, (uint64_t)st->size * 2);
    {
        uint32_t k;
        for (k = 0; k < v->att_count; k++) ob3d_buf_u32(b, (uint32_t)v->att[k]);
    }
    return 0;
}

static int e_txtr_brick(ob3d_buf *b, const struct ob3d_txtr_brick *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->coorfloat, &v->mortscale, 1, err, "mortscale") != 0) return -1;
    if ((uint64_t)v->scale_count != (uint64_t)st->size) return ob3d_m_model_size_rule(err, "scale", v->scale_count, (uint64_t)st->size);
    if (ob3d_wr_floats(b, s->coorfloat, v->scale, v->scale_count, err, "scale") != 0) return -1;
    {
        uint32_t k;
        for (k = 0; k < 2u; k++) ob3d_buf_u32(b, (uint32_t)v->attindex[k]);
    }
    return 0;
}

static int e_txtr_wood(ob3d_buf *b, const struct ob3d_txtr_wood *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, &v->ringscale, 1, err, "ringscale") != 0) return -1;
    ob3d_buf_u32(b, (uint32_t)v->lightcolour);
    ob3d_buf_u32(b, (uint32_t)v->darkcolour);
    return 0;
}

static int e_txtr_wave(ob3d_buf *b, const struct ob3d_txtr_wave *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u16(b, (uint16_t)v->displacement);
    if (ob3d_wr_floats(b, s->float_, &v->phase, 1, err, "phase") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->amplitude, 1, err, "amplitude") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->wavelength, 1, err, "wavelength") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->damping, 1, err, "damping") != 0) return -1;
    return 0;
}

static int e_txtr_bump_map(ob3d_buf *b, const struct ob3d_txtr_bump_map *v, const ob3d_settings *s,
                  rec_state *st, ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (ob3d_wr_floats(b, s->float_, &v->minheight, 1, err, "minheight") != 0) return -1;
    if (ob3d_wr_floats(b, s->float_, &v->maxheight, 1, err, "maxheight") != 0) return -1;
    return 0;
}

static int e_tags(ob3d_buf *b, const ob3d_tags *tags, const ob3d_settings *s, rec_state *st, unsigned count_size,
                  ob3d_error *err) {
    uint32_t k;
    if (tags->count != 0 && tags->items == NULL) return ob3d_fail_model(err, "tags", "tags missing");
    if (ob3d_wr_count(b, tags->count, count_size, "tags", err) != 0) return -1;
    for (k = 0; k < tags->count; k++) {
        const ob3d_tag *t = &tags->items[k];
        int rc = 0;
        ob3d_buf_u32(b, t->id);
        switch (t->id) {
        case OB3D_TAG_OB3D_NAME:
            rc = t->u.ob3d_name == NULL
                     ? ob3d_fail_model(err, NULL, "OB3D_Name without its data")
                     : e_ob3d_name(b, t->u.ob3d_name, s, st, err);
            break;
        case OB3D_TAG_OB3D_PARENT:
            rc = t->u.ob3d_parent == NULL
                     ? ob3d_fail_model(err, NULL, "OB3D_Parent without its data")
                     : e_ob3d_parent(b, t->u.ob3d_parent, s, st, err);
            break;
        case OB3D_TAG_OB3D_CLONE:
            rc = t->u.ob3d_clone == NULL
                     ? ob3d_fail_model(err, NULL, "OB3D_Clone without its data")
                     : e_ob3d_clone(b, t->u.ob3d_clone, s, st, err);
            break;
        case OB3D_TAG_OB3D_REL_SURF:
            rc = t->u.ob3d_rel_surf == NULL
                     ? ob3d_fail_model(err, NULL, "OB3D_RelSurf without its data")
                     : e_ob3d_rel_surf(b, t->u.ob3d_rel_surf, s, st, err);
            break;
        case OB3D_TAG_OB3D_TIME_STAMP:
            rc = t->u.ob3d_time_stamp == NULL
                     ? ob3d_fail_model(err, NULL, "OB3D_TimeStamp without its data")
                     : e_ob3d_time_stamp(b, t->u.ob3d_time_stamp, s, st, err);
            break;
        case OB3D_TAG_OB3D_CYCLE:
            rc = t->u.ob3d_cycle == NULL
                     ? ob3d_fail_model(err, NULL, "OB3D_Cycle without its data")
                     : e_ob3d_cycle(b, t->u.ob3d_cycle, s, st, err);
            break;
        case OB3D_TAG_OB3D_INTERPOLATION:
            rc = t->u.ob3d_interpolation == NULL
                     ? ob3d_fail_model(err, NULL, "OB3D_Interpolation without its data")
                     : e_ob3d_interpolation(b, t->u.ob3d_interpolation, s, st, err);
            break;
        case OB3D_TAG_OB3D_TEXTURE:
            rc = t->u.ob3d_texture == NULL
                     ? ob3d_fail_model(err, NULL, "OB3D_Texture without its data")
                     : e_ob3d_texture(b, t->u.ob3d_texture, s, st, err);
            break;
        case OB3D_TAG_OB3D_SCRIPT:
            rc = t->u.ob3d_script == NULL
                     ? ob3d_fail_model(err, NULL, "OB3D_Script without its data")
                     : e_ob3d_script(b, t->u.ob3d_script, s, st, err);
            break;
        case OB3D_TAG_VERT_POSITION:
            rc = t->u.vert_position == NULL
                     ? ob3d_fail_model(err, NULL, "VERT_Position without its data")
                     : e_vert_position(b, t->u.vert_position, s, st, err);
            break;
        case OB3D_TAG_VERT_VELOCITY:
            rc = t->u.vert_velocity == NULL
                     ? ob3d_fail_model(err, NULL, "VERT_Velocity without its data")
                     : e_vert_velocity(b, t->u.vert_velocity, s, st, err);
            break;
        case OB3D_TAG_SPLN_BASIS:
            rc = t->u.spln_basis == NULL
                     ? ob3d_fail_model(err, NULL, "SPLN_Basis without its data")
                     : e_spln_basis(b, t->u.spln_basis, s, st, err);
            break;
        case OB3D_TAG_SPLN_NURB_ORDER:
            rc = t->u.spln_nurb_order == NULL
                     ? ob3d_fail_model(err, NULL, "SPLN_NURB_Order without its data")
                     : e_spln_nurb_order(b, t->u.spln_nurb_order, s, st, err);
            break;
        case OB3D_TAG_SPLN_TRIM_SURF:
            rc = t->u.spln_trim_surf == NULL
                     ? ob3d_fail_model(err, NULL, "SPLN_TrimSurf without its data")
                     : e_spln_trim_surf(b, t->u.spln_trim_surf, s, st, err);
            break;
        case OB3D_TAG_SPLN_NURB_KNOTS:
            rc = t->u.spln_nurb_knots == NULL
                     ? ob3d_fail_model(err, NULL, "SPLN_NURBKnots without its data")
                     : e_spln_nurb_knots(b, t->u.spln_nurb_knots, s, st, err);
            break;
        case OB3D_TAG_SPLN_NURB_WEIGHTS:
            rc = t->u.spln_nurb_weights == NULL
                     ? ob3d_fail_model(err, NULL, "SPLN_NURBWeights without its data")
                     : e_spln_nurb_weights(b, t->u.spln_nurb_weights, s, st, err);
            break;
        case OB3D_TAG_PRIM_POINTS:
            rc = t->u.prim_points == NULL
                     ? ob3d_fail_model(err, NULL, "PRIM_Points without its data")
                     : e_prim_points(b, t->u.prim_points, s, st, err);
            break;
        case OB3D_TAG_PRIM_POLY_SMOOTHING:
            rc = t->u.prim_poly_smoothing == NULL
                     ? ob3d_fail_model(err, NULL, "PRIM_PolySmoothing without its data")
                     : e_prim_poly_smoothing(b, t->u.prim_poly_smoothing, s, st, err);
            break;
        case OB3D_TAG_PRIM_SURF_BASIS:
            rc = t->u.prim_surf_basis == NULL
                     ? ob3d_fail_model(err, NULL, "PRIM_SurfBasis without its data")
                     : e_prim_surf_basis(b, t->u.prim_surf_basis, s, st, err);
            break;
        case OB3D_TAG_PRIM_NURB_ORDER:
            rc = t->u.prim_nurb_order == NULL
                     ? ob3d_fail_model(err, NULL, "PRIM_NURBOrder without its data")
                     : e_prim_nurb_order(b, t->u.prim_nurb_order, s, st, err);
            break;
        case OB3D_TAG_PRIM_CONTOURS:
            rc = t->u.prim_contours == NULL
                     ? ob3d_fail_model(err, NULL, "PRIM_Contours without its data")
                     : e_prim_contours(b, t->u.prim_contours, s, st, err);
            break;
        case OB3D_TAG_PRIM_NURB_KNOTS:
            rc = t->u.prim_nurb_knots == NULL
                     ? ob3d_fail_model(err, NULL, "PRIM_NURBKnots without its data")
                     : e_prim_nurb_knots(b, t->u.prim_nurb_knots, s, st, err);
            break;
        case OB3D_TAG_PRIM_NURB_WEIGHTS:
            rc = t->u.prim_nurb_weights == NULL
                     ? ob3d_fail_model(err, NULL, "PRIM_NURBWeights without its data")
                     : e_prim_nurb_weights(b, t->u.prim_nurb_weights, s, st, err);
            break;
        case OB3D_TAG_PRIM_TEXTURE_SPACE:
            rc = t->u.prim_texture_space == NULL
                     ? ob3d_fail_model(err, NULL, "PRIM_TextureSpace without its data")
                     : e_prim_texture_space(b, t->u.prim_texture_space, s, st, err);
            break;
        case OB3D_TAG_PRIM_RECTANGULAR_SOLID:
            break;
        case OB3D_TAG_PRIM_ELLIPSOID:
            break;
        case OB3D_TAG_PRIM_PRISM:
            rc = t->u.prim_prism == NULL
                     ? ob3d_fail_model(err, NULL, "PRIM_Prism without its data")
                     : e_prim_prism(b, t->u.prim_prism, s, st, err);
            break;
        case OB3D_TAG_PRIM_SURFACE_REVOLUTION:
            rc = t->u.prim_surface_revolution == NULL
                     ? ob3d_fail_model(err, NULL, "PRIM_SurfaceRevolution without its data")
                     : e_prim_surface_revolution(b, t->u.prim_surface_revolution, s, st, err);
            break;
        case OB3D_TAG_PRIM_SEMI_INFINITE_SPACE:
            rc = t->u.prim_semi_infinite_space == NULL
                     ? ob3d_fail_model(err, NULL, "PRIM_SemiInfiniteSpace without its data")
                     : e_prim_semi_infinite_space(b, t->u.prim_semi_infinite_space, s, st, err);
            break;
        case OB3D_TAG_PRIM_RI_SPHERE:
            rc = t->u.prim_ri_sphere == NULL
                     ? ob3d_fail_model(err, NULL, "PRIM_RiSphere without its data")
                     : e_prim_ri_sphere(b, t->u.prim_ri_sphere, s, st, err);
            break;
        case OB3D_TAG_PRIM_RI_CONE:
            rc = t->u.prim_ri_cone == NULL
                     ? ob3d_fail_model(err, NULL, "PRIM_RiCone without its data")
                     : e_prim_ri_cone(b, t->u.prim_ri_cone, s, st, err);
            break;
        case OB3D_TAG_PRIM_RI_DISK:
            rc = t->u.prim_ri_disk == NULL
                     ? ob3d_fail_model(err, NULL, "PRIM_RiDisk without its data")
                     : e_prim_ri_disk(b, t->u.prim_ri_disk, s, st, err);
            break;
        case OB3D_TAG_PRIM_RI_CYLINDER:
            rc = t->u.prim_ri_cylinder == NULL
                     ? ob3d_fail_model(err, NULL, "PRIM_RiCylinder without its data")
                     : e_prim_ri_cylinder(b, t->u.prim_ri_cylinder, s, st, err);
            break;
        case OB3D_TAG_PRIM_HYPERBOLOID:
            rc = t->u.prim_hyperboloid == NULL
                     ? ob3d_fail_model(err, NULL, "PRIM_Hyperboloid without its data")
                     : e_prim_hyperboloid(b, t->u.prim_hyperboloid, s, st, err);
            break;
        case OB3D_TAG_PRIM_RI_PARABOLOID:
            rc = t->u.prim_ri_paraboloid == NULL
                     ? ob3d_fail_model(err, NULL, "PRIM_RiParaboloid without its data")
                     : e_prim_ri_paraboloid(b, t->u.prim_ri_paraboloid, s, st, err);
            break;
        case OB3D_TAG_PRIM_RI_TORUS:
            rc = t->u.prim_ri_torus == NULL
                     ? ob3d_fail_model(err, NULL, "PRIM_RiTorus without its data")
                     : e_prim_ri_torus(b, t->u.prim_ri_torus, s, st, err);
            break;
        case OB3D_TAG_HIER_TYPE:
            rc = t->u.hier_type == NULL
                     ? ob3d_fail_model(err, NULL, "HIER_Type without its data")
                     : e_hier_type(b, t->u.hier_type, s, st, err);
            break;
        case OB3D_TAG_HIER_CUSTOM_TYPE_NAME:
            rc = t->u.hier_custom_type_name == NULL
                     ? ob3d_fail_model(err, NULL, "HIER_CustomTypeName without its data")
                     : e_hier_custom_type_name(b, t->u.hier_custom_type_name, s, st, err);
            break;
        case OB3D_TAG_HIER_HIER_STATUS:
            rc = t->u.hier_hier_status == NULL
                     ? ob3d_fail_model(err, NULL, "HIER_HierStatus without its data")
                     : e_hier_hier_status(b, t->u.hier_hier_status, s, st, err);
            break;
        case OB3D_TAG_HIER_BOUNDING_BOX:
            rc = t->u.hier_bounding_box == NULL
                     ? ob3d_fail_model(err, NULL, "HIER_BoundingBox without its data")
                     : e_hier_bounding_box(b, t->u.hier_bounding_box, s, st, err);
            break;
        case OB3D_TAG_HIER_LAMP_TYPE:
            rc = t->u.hier_lamp_type == NULL
                     ? ob3d_fail_model(err, NULL, "HIER_LampType without its data")
                     : e_hier_lamp_type(b, t->u.hier_lamp_type, s, st, err);
            break;
        case OB3D_TAG_HIER_SIZE:
            rc = t->u.hier_size == NULL
                     ? ob3d_fail_model(err, NULL, "HIER_Size without its data")
                     : e_hier_size(b, t->u.hier_size, s, st, err);
            break;
        case OB3D_TAG_HIER_SHEAR:
            rc = t->u.hier_shear == NULL
                     ? ob3d_fail_model(err, NULL, "HIER_Shear without its data")
                     : e_hier_shear(b, t->u.hier_shear, s, st, err);
            break;
        case OB3D_TAG_HIER_LOCAL_ORIGIN:
            rc = t->u.hier_local_origin == NULL
                     ? ob3d_fail_model(err, NULL, "HIER_LocalOrigin without its data")
                     : e_hier_local_origin(b, t->u.hier_local_origin, s, st, err);
            break;
        case OB3D_TAG_HIER_VELOCITY:
            rc = t->u.hier_velocity == NULL
                     ? ob3d_fail_model(err, NULL, "HIER_Velocity without its data")
                     : e_hier_velocity(b, t->u.hier_velocity, s, st, err);
            break;
        case OB3D_TAG_HIER_AXES:
            rc = t->u.hier_axes == NULL
                     ? ob3d_fail_model(err, NULL, "HIER_Axes without its data")
                     : e_hier_axes(b, t->u.hier_axes, s, st, err);
            break;
        case OB3D_TAG_HIER_YPR_ANGLES:
            rc = t->u.hier_ypr_angles == NULL
                     ? ob3d_fail_model(err, NULL, "HIER_YPRAngles without its data")
                     : e_hier_ypr_angles(b, t->u.hier_ypr_angles, s, st, err);
            break;
        case OB3D_TAG_HIER_XYZ_ANGLES:
            rc = t->u.hier_xyz_angles == NULL
                     ? ob3d_fail_model(err, NULL, "HIER_XYZAngles without its data")
                     : e_hier_xyz_angles(b, t->u.hier_xyz_angles, s, st, err);
            break;
        case OB3D_TAG_HIER_TRANSLATE:
            rc = t->u.hier_translate == NULL
                     ? ob3d_fail_model(err, NULL, "HIER_Translate without its data")
                     : e_hier_translate(b, t->u.hier_translate, s, st, err);
            break;
        case OB3D_TAG_HIER_REL_YPR_ANGLES:
            rc = t->u.hier_rel_ypr_angles == NULL
                     ? ob3d_fail_model(err, NULL, "HIER_RelYPRAngles without its data")
                     : e_hier_rel_ypr_angles(b, t->u.hier_rel_ypr_angles, s, st, err);
            break;
        case OB3D_TAG_HIER_REL_XYZ_ANGLES:
            rc = t->u.hier_rel_xyz_angles == NULL
                     ? ob3d_fail_model(err, NULL, "HIER_RelXYZAngles without its data")
                     : e_hier_rel_xyz_angles(b, t->u.hier_rel_xyz_angles, s, st, err);
            break;
        case OB3D_TAG_OBSV_OBSERVER_HIERARCHY:
            rc = t->u.obsv_observer_hierarchy == NULL
                     ? ob3d_fail_model(err, NULL, "OBSV_ObserverHierarchy without its data")
                     : e_obsv_observer_hierarchy(b, t->u.obsv_observer_hierarchy, s, st, err);
            break;
        case OB3D_TAG_OBSV_TARGET_HIERARCHY:
            rc = t->u.obsv_target_hierarchy == NULL
                     ? ob3d_fail_model(err, NULL, "OBSV_TargetHierarchy without its data")
                     : e_obsv_target_hierarchy(b, t->u.obsv_target_hierarchy, s, st, err);
            break;
        case OB3D_TAG_OBSV_OBSERVER:
            rc = t->u.obsv_observer == NULL
                     ? ob3d_fail_model(err, NULL, "OBSV_Observer without its data")
                     : e_obsv_observer(b, t->u.obsv_observer, s, st, err);
            break;
        case OB3D_TAG_OBSV_TARGET:
            rc = t->u.obsv_target == NULL
                     ? ob3d_fail_model(err, NULL, "OBSV_Target without its data")
                     : e_obsv_target(b, t->u.obsv_target, s, st, err);
            break;
        case OB3D_TAG_OBSV_DISTANCE:
            rc = t->u.obsv_distance == NULL
                     ? ob3d_fail_model(err, NULL, "OBSV_Distance without its data")
                     : e_obsv_distance(b, t->u.obsv_distance, s, st, err);
            break;
        case OB3D_TAG_OBSV_ORIENTATION:
            rc = t->u.obsv_orientation == NULL
                     ? ob3d_fail_model(err, NULL, "OBSV_Orientation without its data")
                     : e_obsv_orientation(b, t->u.obsv_orientation, s, st, err);
            break;
        case OB3D_TAG_OBSV_TILT:
            rc = t->u.obsv_tilt == NULL
                     ? ob3d_fail_model(err, NULL, "OBSV_Tilt without its data")
                     : e_obsv_tilt(b, t->u.obsv_tilt, s, st, err);
            break;
        case OB3D_TAG_OBSV_FIELD_OF_VIEW:
            rc = t->u.obsv_field_of_view == NULL
                     ? ob3d_fail_model(err, NULL, "OBSV_FieldofView without its data")
                     : e_obsv_field_of_view(b, t->u.obsv_field_of_view, s, st, err);
            break;
        case OB3D_TAG_OBSV_RECORDING_MEDIUM:
            rc = t->u.obsv_recording_medium == NULL
                     ? ob3d_fail_model(err, NULL, "OBSV_RecordingMedium without its data")
                     : e_obsv_recording_medium(b, t->u.obsv_recording_medium, s, st, err);
            break;
        case OB3D_TAG_OBSV_FOCAL_LENGTH:
            rc = t->u.obsv_focal_length == NULL
                     ? ob3d_fail_model(err, NULL, "OBSV_FocalLength without its data")
                     : e_obsv_focal_length(b, t->u.obsv_focal_length, s, st, err);
            break;
        case OB3D_TAG_OBSV_APERTURE:
            rc = t->u.obsv_aperture == NULL
                     ? ob3d_fail_model(err, NULL, "OBSV_Aperture without its data")
                     : e_obsv_aperture(b, t->u.obsv_aperture, s, st, err);
            break;
        case OB3D_TAG_OBSV_STOP_NUMBER:
            rc = t->u.obsv_stop_number == NULL
                     ? ob3d_fail_model(err, NULL, "OBSV_StopNumber without its data")
                     : e_obsv_stop_number(b, t->u.obsv_stop_number, s, st, err);
            break;
        case OB3D_TAG_OBSV_SHUTTER_SPEED:
            rc = t->u.obsv_shutter_speed == NULL
                     ? ob3d_fail_model(err, NULL, "OBSV_ShutterSpeed without its data")
                     : e_obsv_shutter_speed(b, t->u.obsv_shutter_speed, s, st, err);
            break;
        case OB3D_TAG_OBSV_SEPARATION:
            rc = t->u.obsv_separation == NULL
                     ? ob3d_fail_model(err, NULL, "OBSV_Separation without its data")
                     : e_obsv_separation(b, t->u.obsv_separation, s, st, err);
            break;
        case OB3D_TAG_DISP_WINDOW_PARMS:
            rc = t->u.disp_window_parms == NULL
                     ? ob3d_fail_model(err, NULL, "DISP_WindowParms without its data")
                     : e_disp_window_parms(b, t->u.disp_window_parms, s, st, err);
            break;
        case OB3D_TAG_DISP_VIEW_STATUS:
            rc = t->u.disp_view_status == NULL
                     ? ob3d_fail_model(err, NULL, "DISP_ViewStatus without its data")
                     : e_disp_view_status(b, t->u.disp_view_status, s, st, err);
            break;
        case OB3D_TAG_DISP_FRAME_RATE:
            rc = t->u.disp_frame_rate == NULL
                     ? ob3d_fail_model(err, NULL, "DISP_FrameRate without its data")
                     : e_disp_frame_rate(b, t->u.disp_frame_rate, s, st, err);
            break;
        case OB3D_TAG_BACK_GROUND_TEXTURE:
            rc = t->u.back_ground_texture == NULL
                     ? ob3d_fail_model(err, NULL, "BACK_GroundTexture without its data")
                     : e_back_ground_texture(b, t->u.back_ground_texture, s, st, err);
            break;
        case OB3D_TAG_BACK_SKY_TEXTURE:
            rc = t->u.back_sky_texture == NULL
                     ? ob3d_fail_model(err, NULL, "BACK_SkyTexture without its data")
                     : e_back_sky_texture(b, t->u.back_sky_texture, s, st, err);
            break;
        case OB3D_TAG_BACK_ENVIRO_TEXTURE:
            rc = t->u.back_enviro_texture == NULL
                     ? ob3d_fail_model(err, NULL, "BACK_EnviroTexture without its data")
                     : e_back_enviro_texture(b, t->u.back_enviro_texture, s, st, err);
            break;
        case OB3D_TAG_ATTR_COLOUR_SIZE:
            rc = t->u.attr_colour_size == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_ColourSize without its data")
                     : e_attr_colour_size(b, t->u.attr_colour_size, s, st, err);
            break;
        case OB3D_TAG_ATTR_DIFFUSE:
            rc = t->u.attr_diffuse == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_Diffuse without its data")
                     : e_attr_diffuse(b, t->u.attr_diffuse, s, st, err);
            break;
        case OB3D_TAG_ATTR_REFLECT:
            rc = t->u.attr_reflect == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_Reflect without its data")
                     : e_attr_reflect(b, t->u.attr_reflect, s, st, err);
            break;
        case OB3D_TAG_ATTR_TRANSMIT:
            rc = t->u.attr_transmit == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_Transmit without its data")
                     : e_attr_transmit(b, t->u.attr_transmit, s, st, err);
            break;
        case OB3D_TAG_ATTR_AMBIENT:
            rc = t->u.attr_ambient == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_Ambient without its data")
                     : e_attr_ambient(b, t->u.attr_ambient, s, st, err);
            break;
        case OB3D_TAG_ATTR_ILLUMIN:
            rc = t->u.attr_illumin == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_Illumin without its data")
                     : e_attr_illumin(b, t->u.attr_illumin, s, st, err);
            break;
        case OB3D_TAG_ATTR_OPACITY:
            rc = t->u.attr_opacity == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_Opacity without its data")
                     : e_attr_opacity(b, t->u.attr_opacity, s, st, err);
            break;
        case OB3D_TAG_ATTR_INDEX_REFRACT:
            rc = t->u.attr_index_refract == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_IndexRefract without its data")
                     : e_attr_index_refract(b, t->u.attr_index_refract, s, st, err);
            break;
        case OB3D_TAG_ATTR_SPEC_HIGH_LIGHT:
            rc = t->u.attr_spec_high_light == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_SpecHighLight without its data")
                     : e_attr_spec_high_light(b, t->u.attr_spec_high_light, s, st, err);
            break;
        case OB3D_TAG_ATTR_PHONG_HIGH_LIGHT:
            rc = t->u.attr_phong_high_light == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_PhongHighLight without its data")
                     : e_attr_phong_high_light(b, t->u.attr_phong_high_light, s, st, err);
            break;
        case OB3D_TAG_ATTR_HIGHLIGHT_COLOUR:
            rc = t->u.attr_highlight_colour == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_HighlightColour without its data")
                     : e_attr_highlight_colour(b, t->u.attr_highlight_colour, s, st, err);
            break;
        case OB3D_TAG_ATTR_LIGHT_INTENSITY:
            rc = t->u.attr_light_intensity == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_LightIntensity without its data")
                     : e_attr_light_intensity(b, t->u.attr_light_intensity, s, st, err);
            break;
        case OB3D_TAG_ATTR_LIGHT_DIRECTION:
            rc = t->u.attr_light_direction == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_LightDirection without its data")
                     : e_attr_light_direction(b, t->u.attr_light_direction, s, st, err);
            break;
        case OB3D_TAG_ATTR_CONE_LIGHT:
            rc = t->u.attr_cone_light == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_ConeLight without its data")
                     : e_attr_cone_light(b, t->u.attr_cone_light, s, st, err);
            break;
        case OB3D_TAG_ATTR_AREA_LIGHT:
            rc = t->u.attr_area_light == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_AreaLight without its data")
                     : e_attr_area_light(b, t->u.attr_area_light, s, st, err);
            break;
        case OB3D_TAG_ATTR_FOG:
            rc = t->u.attr_fog == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_Fog without its data")
                     : e_attr_fog(b, t->u.attr_fog, s, st, err);
            break;
        case OB3D_TAG_ATTR_DEPTH_CUE:
            rc = t->u.attr_depth_cue == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_DepthCue without its data")
                     : e_attr_depth_cue(b, t->u.attr_depth_cue, s, st, err);
            break;
        case OB3D_TAG_ATTR_ENVIRON_ILLUMIN:
            rc = t->u.attr_environ_illumin == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_EnvironIllumin without its data")
                     : e_attr_environ_illumin(b, t->u.attr_environ_illumin, s, st, err);
            break;
        case OB3D_TAG_ATTR_ENV_INDEX_REFRACT:
            rc = t->u.attr_env_index_refract == NULL
                     ? ob3d_fail_model(err, NULL, "ATTR_EnvIndexRefract without its data")
                     : e_attr_env_index_refract(b, t->u.attr_env_index_refract, s, st, err);
            break;
        case OB3D_TAG_TXTR_DEFAULT:
            rc = t->u.txtr_default == NULL
                     ? ob3d_fail_model(err, NULL, "TXTR_Default without its data")
                     : e_txtr_default(b, t->u.txtr_default, s, st, err);
            break;
        case OB3D_TAG_TXTR_RENDER_TYPE:
            rc = t->u.txtr_render_type == NULL
                     ? ob3d_fail_model(err, NULL, "TXTR_RenderType without its data")
                     : e_txtr_render_type(b, t->u.txtr_render_type, s, st, err);
            break;
        case OB3D_TAG_TXTR_SPACE:
            rc = t->u.txtr_space == NULL
                     ? ob3d_fail_model(err, NULL, "TXTR_Space without its data")
                     : e_txtr_space(b, t->u.txtr_space, s, st, err);
            break;
        case OB3D_TAG_TXTR_BOUNDING_BOX:
            rc = t->u.txtr_bounding_box == NULL
                     ? ob3d_fail_model(err, NULL, "TXTR_BoundingBox without its data")
                     : e_txtr_bounding_box(b, t->u.txtr_bounding_box, s, st, err);
            break;
        case OB3D_TAG_TXTR_CENTER:
            rc = t->u.txtr_center == NULL
                     ? ob3d_fail_model(err, NULL, "TXTR_Center without its data")
                     : e_txtr_center(b, t->u.txtr_center, s, st, err);
            break;
        case OB3D_TAG_TXTR_BIT_MAP:
            rc = t->u.txtr_bit_map == NULL
                     ? ob3d_fail_model(err, NULL, "TXTR_BitMap without its data")
                     : e_txtr_bit_map(b, t->u.txtr_bit_map, s, st, err);
            break;
        case OB3D_TAG_TXTR_CHECKER:
            rc = t->u.txtr_checker == NULL
                     ? ob3d_fail_model(err, NULL, "TXTR_Checker without its data")
                     : e_txtr_checker(b, t->u.txtr_checker, s, st, err);
            break;
        case OB3D_TAG_TXTR_GRADIENT:
            rc = t->u.txtr_gradient == NULL
                     ? ob3d_fail_model(err, NULL, "TXTR_Gradient without its data")
                     : e_txtr_gradient(b, t->u.txtr_gradient, s, st, err);
            break;
        case OB3D_TAG_TXTR_BRICK:
            rc = t->u.txtr_brick == NULL
                     ? ob3d_fail_model(err, NULL, "TXTR_Brick without its data")
                     : e_txtr_brick(b, t->u.txtr_brick, s, st, err);
            break;
        case OB3D_TAG_TXTR_WOOD:
            rc = t->u.txtr_wood == NULL
                     ? ob3d_fail_model(err, NULL, "TXTR_Wood without its data")
                     : e_txtr_wood(b, t->u.txtr_wood, s, st, err);
            break;
        case OB3D_TAG_TXTR_WAVE:
            rc = t->u.txtr_wave == NULL
                     ? ob3d_fail_model(err, NULL, "TXTR_Wave without its data")
                     : e_txtr_wave(b, t->u.txtr_wave, s, st, err);
            break;
        case OB3D_TAG_TXTR_BUMP_MAP:
            rc = t->u.txtr_bump_map == NULL
                     ? ob3d_fail_model(err, NULL, "TXTR_BumpMap without its data")
                     : e_txtr_bump_map(b, t->u.txtr_bump_map, s, st, err);
            break;
        default:
            rc = ob3d_fail_model(err, NULL, "tag 0x%08lx is not a tag of the schema", (unsigned long)t->id);
        }
        if (rc != 0) {
            ob3d_err_within(err, "/tags/%lu", (unsigned long)k);
            return -1;
        }
    }
    return 0;
}

/* ------------------------------------------------------------ chunk encoders */

static int ec_pref(ob3d_buf *b, const ob3d_pref_chunk *c, const ob3d_settings *s, ob3d_error *err) {
    (void)s;
    {
        int64_t lines = ob3d_line_count(&c->prefs);
        if (lines < 0) return ob3d_m_model_no_newline(err, "Prefs");
        if (lines > 65535) return ob3d_m_model_too_many_lines(err, "Prefs");
        ob3d_buf_u16(b, (uint16_t)lines);
    }
    {
        uint64_t n = (uint64_t)c->prefs.len;
        if (n > 4294967295u) return ob3d_m_model_too_long(err, "Prefs", "ULONG");
        ob3d_buf_u32(b, (uint32_t)n);
    }
    ob3d_buf_put(b, c->prefs.bytes, c->prefs.len);
    (void)err;
    return 0;
}

static int er_macr(ob3d_buf *b, const ob3d_macr_record *rec, const ob3d_settings *s, rec_state *st,
                   ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    {
        uint64_t n = (uint64_t)rec->name.len;
        if (n > 65535u) return ob3d_m_model_too_long(err, "name", "UWORD");
        ob3d_buf_u16(b, (uint16_t)n);
    }
    ob3d_buf_put(b, rec->name.bytes, rec->name.len);
    {
        uint64_t n = (uint64_t)rec->macro.len;
        if (n > 4294967295u) return ob3d_m_model_too_long(err, "Macro", "ULONG");
        ob3d_buf_u32(b, (uint32_t)n);
    }
    {
        int64_t lines = ob3d_line_count(&rec->macro);
        if (lines < 0) return ob3d_m_model_no_newline(err, "Macro");
        if (lines > 65535) return ob3d_m_model_too_many_lines(err, "Macro");
        ob3d_buf_u16(b, (uint16_t)lines);
    }
    ob3d_buf_put(b, rec->macro.bytes, rec->macro.len);
    return 0;
}

static int ec_macr(ob3d_buf *b, const ob3d_macr_chunk *c, const ob3d_settings *s, ob3d_error *err) {
    (void)s;
    uint32_t i;
    if (c->count != 0 && c->records == NULL) return ob3d_fail_model(err, "records", "records missing");
    if (ob3d_wr_count(b, c->count, 4u, "records", err) != 0) return -1;
    for (i = 0; i < c->count; i++) {
        const ob3d_macr_record *rec = &c->records[i];
        if (er_macr(b, rec, s, NULL, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int er_sbas(ob3d_buf *b, const ob3d_sbas_record *rec, const ob3d_settings *s, rec_state *st,
                   ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    ob3d_buf_u16(b, (uint16_t)rec->basisnum);
    ob3d_buf_u16(b, (uint16_t)rec->step);
    if (ob3d_wr_floats(b, s->coorfloat, rec->basis, 16u, err, "Basis") != 0) return -1;
    return 0;
}

static int ec_sbas(ob3d_buf *b, const ob3d_sbas_chunk *c, const ob3d_settings *s, ob3d_error *err) {
    (void)s;
    uint32_t i;
    if (c->count != 0 && c->records == NULL) return ob3d_fail_model(err, "records", "records missing");
    if (ob3d_wr_count(b, c->count, 4u, "records", err) != 0) return -1;
    for (i = 0; i < c->count; i++) {
        const ob3d_sbas_record *rec = &c->records[i];
        if (er_sbas(b, rec, s, NULL, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int er_trgb(ob3d_buf *b, const ob3d_trgb_record *rec, const ob3d_settings *s, rec_state *st,
                   ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    {
        uint64_t n = (uint64_t)rec->to_rgb_count;
        if (n % 3u != 0) return ob3d_m_model_multiple(err, "ToRGB", 3u);
        n /= 3u;
        if (n > 65535u) return ob3d_m_model_too_long(err, "ToRGB", "UWORD");
        ob3d_buf_u16(b, (uint16_t)n);
    }
    if (ob3d_wr_floats(b, s->float_, rec->to_rgb, rec->to_rgb_count, err, "ToRGB") != 0) return -1;
    return 0;
}

static int ec_trgb(ob3d_buf *b, const ob3d_trgb_chunk *c, const ob3d_settings *s, ob3d_error *err) {
    (void)s;
    uint32_t i;
    if (c->count != 0 && c->records == NULL) return ob3d_fail_model(err, "records", "records missing");
    if (ob3d_wr_count(b, c->count, 4u, "records", err) != 0) return -1;
    for (i = 0; i < c->count; i++) {
        const ob3d_trgb_record *rec = &c->records[i];
        if (er_trgb(b, rec, s, NULL, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int er_vert(ob3d_buf *b, const ob3d_vert_record *rec, const ob3d_settings *s, rec_state *st,
                   ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (e_tags(b, &rec->tags, s, st, 4u, err) != 0) return -1;
    return 0;
}

static int ec_vert(ob3d_buf *b, const ob3d_vert_chunk *c, const ob3d_settings *s, ob3d_error *err) {
    (void)s;
    uint32_t i;
    if (c->count != 0 && c->records == NULL) return ob3d_fail_model(err, "records", "records missing");
    if (ob3d_wr_count(b, c->count, 4u, "records", err) != 0) return -1;
    for (i = 0; i < c->count; i++) {
        const ob3d_vert_record *rec = &c->records[i];
        rec_state state;
        rec_state *st = &state;
        state_init(st);
        if (er_vert(b, rec, s, st, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int er_edge(ob3d_buf *b, const ob3d_edge_record *rec, const ob3d_settings *s, rec_state *st,
                   ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    {
        uint32_t k;
        for (k = 0; k < 2u; k++) ob3d_buf_u32(b, (uint32_t)rec->points[k]);
    }
    if (e_tags(b, &rec->tags, s, st, 4u, err) != 0) return -1;
    return 0;
}

static int ec_edge(ob3d_buf *b, const ob3d_edge_chunk *c, const ob3d_settings *s, ob3d_error *err) {
    (void)s;
    uint32_t i;
    if (c->count != 0 && c->records == NULL) return ob3d_fail_model(err, "records", "records missing");
    if (ob3d_wr_count(b, c->count, 4u, "records", err) != 0) return -1;
    for (i = 0; i < c->count; i++) {
        const ob3d_edge_record *rec = &c->records[i];
        rec_state state;
        rec_state *st = &state;
        state_init(st);
        if (er_edge(b, rec, s, st, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int er_spln(ob3d_buf *b, const ob3d_spln_record *rec, const ob3d_settings *s, rec_state *st,
                   ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    {
        uint64_t n = (uint64_t)rec->points_count;
        if (n > 4294967295u) return ob3d_m_model_too_long(err, "points", "ULONG");
        ob3d_buf_u32(b, (uint32_t)n);
        st->spln_numpts = (uint32_t)n;
        st->has_spln_numpts = 1;
    }
    {
        uint32_t k;
        for (k = 0; k < rec->points_count; k++) ob3d_buf_u32(b, (uint32_t)rec->points[k]);
    }
    if (e_tags(b, &rec->tags, s, st, 4u, err) != 0) return -1;
    return 0;
}

static int ec_spln(ob3d_buf *b, const ob3d_spln_chunk *c, const ob3d_settings *s, ob3d_error *err) {
    (void)s;
    uint32_t i;
    if (c->count != 0 && c->records == NULL) return ob3d_fail_model(err, "records", "records missing");
    if (ob3d_wr_count(b, c->count, 4u, "records", err) != 0) return -1;
    for (i = 0; i < c->count; i++) {
        const ob3d_spln_record *rec = &c->records[i];
        rec_state state;
        rec_state *st = &state;
        state_init(st);
        if (er_spln(b, rec, s, st, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int er_prim(ob3d_buf *b, const ob3d_prim_record *rec, const ob3d_settings *s, rec_state *st,
                   ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (e_tags(b, &rec->tags, s, st, 4u, err) != 0) return -1;
    return 0;
}

static int ec_prim(ob3d_buf *b, const ob3d_prim_chunk *c, const ob3d_settings *s, ob3d_error *err) {
    (void)s;
    uint32_t i;
    if (c->count != 0 && c->records == NULL) return ob3d_fail_model(err, "records", "records missing");
    if (ob3d_wr_count(b, c->count, 4u, "records", err) != 0) return -1;
    for (i = 0; i < c->count; i++) {
        const ob3d_prim_record *rec = &c->records[i];
        rec_state state;
        rec_state *st = &state;
        state_init(st);
        if (er_prim(b, rec, s, st, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int er_hier(ob3d_buf *b, const ob3d_hier_record *rec, const ob3d_settings *s, rec_state *st,
                   ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (e_tags(b, &rec->tags, s, st, 4u, err) != 0) return -1;
    return 0;
}

static int ec_hier(ob3d_buf *b, const ob3d_hier_chunk *c, const ob3d_settings *s, ob3d_error *err) {
    (void)s;
    uint32_t i;
    if (c->count != 0 && c->records == NULL) return ob3d_fail_model(err, "records", "records missing");
    if (ob3d_wr_count(b, c->count, 4u, "records", err) != 0) return -1;
    for (i = 0; i < c->count; i++) {
        const ob3d_hier_record *rec = &c->records[i];
        rec_state state;
        rec_state *st = &state;
        state_init(st);
        if (er_hier(b, rec, s, st, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int er_attr(ob3d_buf *b, const ob3d_attr_record *rec, const ob3d_settings *s, rec_state *st,
                   ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (e_tags(b, &rec->tags, s, st, 4u, err) != 0) return -1;
    return 0;
}

static int ec_attr(ob3d_buf *b, const ob3d_attr_chunk *c, const ob3d_settings *s, ob3d_error *err) {
    (void)s;
    uint32_t i;
    if (c->count != 0 && c->records == NULL) return ob3d_fail_model(err, "records", "records missing");
    if (ob3d_wr_count(b, c->count, 4u, "records", err) != 0) return -1;
    for (i = 0; i < c->count; i++) {
        const ob3d_attr_record *rec = &c->records[i];
        rec_state state;
        rec_state *st = &state;
        state_init(st);
        if (er_attr(b, rec, s, st, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int er_txtr(ob3d_buf *b, const ob3d_txtr_record *rec, const ob3d_settings *s, rec_state *st,
                   ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    {
        uint64_t n = (uint64_t)rec->name.len;
        if (n > 65535u) return ob3d_m_model_too_long(err, "name", "UWORD");
        ob3d_buf_u16(b, (uint16_t)n);
    }
    ob3d_buf_put(b, rec->name.bytes, rec->name.len);
    if (e_tags(b, &rec->tags, s, st, 4u, err) != 0) return -1;
    return 0;
}

static int ec_txtr(ob3d_buf *b, const ob3d_txtr_chunk *c, const ob3d_settings *s, ob3d_error *err) {
    (void)s;
    uint32_t i;
    if (c->count != 0 && c->records == NULL) return ob3d_fail_model(err, "records", "records missing");
    if (ob3d_wr_count(b, c->count, 4u, "records", err) != 0) return -1;
    for (i = 0; i < c->count; i++) {
        const ob3d_txtr_record *rec = &c->records[i];
        rec_state state;
        rec_state *st = &state;
        state_init(st);
        if (er_txtr(b, rec, s, st, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int ec_back(ob3d_buf *b, const ob3d_back_chunk *c, const ob3d_settings *s, ob3d_error *err) {
    (void)s;
    rec_state state;
    rec_state *st = &state;
    state_init(st);
    if (e_tags(b, &c->tags, s, st, 4u, err) != 0) return -1;
    (void)err;
    return 0;
}

static int er_obsv(ob3d_buf *b, const ob3d_obsv_record *rec, const ob3d_settings *s, rec_state *st,
                   ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (e_tags(b, &rec->tags, s, st, 4u, err) != 0) return -1;
    return 0;
}

static int ec_obsv(ob3d_buf *b, const ob3d_obsv_chunk *c, const ob3d_settings *s, ob3d_error *err) {
    (void)s;
    uint32_t i;
    if (c->count != 0 && c->records == NULL) return ob3d_fail_model(err, "records", "records missing");
    if (ob3d_wr_count(b, c->count, 4u, "records", err) != 0) return -1;
    for (i = 0; i < c->count; i++) {
        const ob3d_obsv_record *rec = &c->records[i];
        rec_state state;
        rec_state *st = &state;
        state_init(st);
        if (er_obsv(b, rec, s, st, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int er_disp(ob3d_buf *b, const ob3d_disp_record *rec, const ob3d_settings *s, rec_state *st,
                   ob3d_error *err) {
    (void)s;
    (void)st;
    (void)err;
    if (e_tags(b, &rec->tags, s, st, 4u, err) != 0) return -1;
    return 0;
}

static int ec_disp(ob3d_buf *b, const ob3d_disp_chunk *c, const ob3d_settings *s, ob3d_error *err) {
    (void)s;
    uint32_t i;
    if (c->count != 0 && c->records == NULL) return ob3d_fail_model(err, "records", "records missing");
    if (ob3d_wr_count(b, c->count, 4u, "records", err) != 0) return -1;
    for (i = 0; i < c->count; i++) {
        const ob3d_disp_record *rec = &c->records[i];
        rec_state state;
        rec_state *st = &state;
        state_init(st);
        if (er_disp(b, rec, s, st, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int encode_chunk(ob3d_buf *b, const ob3d_chunk *ch, const ob3d_settings *s, ob3d_error *err) {
    switch (ch->kind) {
    case OB3D_CHUNK_RAW:
        if (ch->u.raw.len != 0 && ch->u.raw.data == NULL) return ob3d_fail_model(err, "raw", "raw data missing");
        ob3d_buf_put(b, ch->u.raw.data, ch->u.raw.len);
        return 0;
    case OB3D_CHUNK_PREF:
        if (ch->u.pref == NULL) return ob3d_fail_model(err, NULL, "PREF chunk without its data");
        if (memcmp(ch->id, "PREF", 4) != 0) return ob3d_fail_model(err, "id", "a PREF chunk must have the ID PREF");
        return ec_pref(b, ch->u.pref, s, err);
    case OB3D_CHUNK_MACR:
        if (ch->u.macr == NULL) return ob3d_fail_model(err, NULL, "MACR chunk without its data");
        if (memcmp(ch->id, "MACR", 4) != 0) return ob3d_fail_model(err, "id", "a MACR chunk must have the ID MACR");
        return ec_macr(b, ch->u.macr, s, err);
    case OB3D_CHUNK_SBAS:
        if (ch->u.sbas == NULL) return ob3d_fail_model(err, NULL, "SBAS chunk without its data");
        if (memcmp(ch->id, "SBAS", 4) != 0) return ob3d_fail_model(err, "id", "a SBAS chunk must have the ID SBAS");
        return ec_sbas(b, ch->u.sbas, s, err);
    case OB3D_CHUNK_TRGB:
        if (ch->u.trgb == NULL) return ob3d_fail_model(err, NULL, "TRGB chunk without its data");
        if (memcmp(ch->id, "TRGB", 4) != 0) return ob3d_fail_model(err, "id", "a TRGB chunk must have the ID TRGB");
        return ec_trgb(b, ch->u.trgb, s, err);
    case OB3D_CHUNK_VERT:
        if (ch->u.vert == NULL) return ob3d_fail_model(err, NULL, "VERT chunk without its data");
        if (memcmp(ch->id, "VERT", 4) != 0) return ob3d_fail_model(err, "id", "a VERT chunk must have the ID VERT");
        return ec_vert(b, ch->u.vert, s, err);
    case OB3D_CHUNK_EDGE:
        if (ch->u.edge == NULL) return ob3d_fail_model(err, NULL, "EDGE chunk without its data");
        if (memcmp(ch->id, "EDGE", 4) != 0) return ob3d_fail_model(err, "id", "a EDGE chunk must have the ID EDGE");
        return ec_edge(b, ch->u.edge, s, err);
    case OB3D_CHUNK_SPLN:
        if (ch->u.spln == NULL) return ob3d_fail_model(err, NULL, "SPLN chunk without its data");
        if (memcmp(ch->id, "SPLN", 4) != 0) return ob3d_fail_model(err, "id", "a SPLN chunk must have the ID SPLN");
        return ec_spln(b, ch->u.spln, s, err);
    case OB3D_CHUNK_PRIM:
        if (ch->u.prim == NULL) return ob3d_fail_model(err, NULL, "PRIM chunk without its data");
        if (memcmp(ch->id, "PRIM", 4) != 0) return ob3d_fail_model(err, "id", "a PRIM chunk must have the ID PRIM");
        return ec_prim(b, ch->u.prim, s, err);
    case OB3D_CHUNK_HIER:
        if (ch->u.hier == NULL) return ob3d_fail_model(err, NULL, "HIER chunk without its data");
        if (memcmp(ch->id, "HIER", 4) != 0) return ob3d_fail_model(err, "id", "a HIER chunk must have the ID HIER");
        return ec_hier(b, ch->u.hier, s, err);
    case OB3D_CHUNK_ATTR:
        if (ch->u.attr == NULL) return ob3d_fail_model(err, NULL, "ATTR chunk without its data");
        if (memcmp(ch->id, "ATTR", 4) != 0) return ob3d_fail_model(err, "id", "a ATTR chunk must have the ID ATTR");
        return ec_attr(b, ch->u.attr, s, err);
    case OB3D_CHUNK_TXTR:
        if (ch->u.txtr == NULL) return ob3d_fail_model(err, NULL, "TXTR chunk without its data");
        if (memcmp(ch->id, "TXTR", 4) != 0) return ob3d_fail_model(err, "id", "a TXTR chunk must have the ID TXTR");
        return ec_txtr(b, ch->u.txtr, s, err);
    case OB3D_CHUNK_BACK:
        if (ch->u.back == NULL) return ob3d_fail_model(err, NULL, "BACK chunk without its data");
        if (memcmp(ch->id, "BACK", 4) != 0) return ob3d_fail_model(err, "id", "a BACK chunk must have the ID BACK");
        return ec_back(b, ch->u.back, s, err);
    case OB3D_CHUNK_OBSV:
        if (ch->u.obsv == NULL) return ob3d_fail_model(err, NULL, "OBSV chunk without its data");
        if (memcmp(ch->id, "OBSV", 4) != 0) return ob3d_fail_model(err, "id", "a OBSV chunk must have the ID OBSV");
        return ec_obsv(b, ch->u.obsv, s, err);
    case OB3D_CHUNK_DISP:
        if (ch->u.disp == NULL) return ob3d_fail_model(err, NULL, "DISP chunk without its data");
        if (memcmp(ch->id, "DISP", 4) != 0) return ob3d_fail_model(err, "id", "a DISP chunk must have the ID DISP");
        return ec_disp(b, ch->u.disp, s, err);
    }
    return ob3d_fail_model(err, NULL, "an unknown chunk kind");
}

int ob3d_settings_of(const ob3d_doc *doc, ob3d_settings *out, ob3d_error *err) {
    uint32_t k;
    long seen = -1;
    default_settings(out);
    for (k = 0; k < doc->count; k++) {
        const ob3d_chunk *ch = &doc->chunks[k];
        size_t bad_line = 0;
        char msg[512];
        if (ch->kind != OB3D_CHUNK_PREF) continue;
        if (seen >= 0) {
            ob3d_fail_model(err, NULL, "%s", OB3D_T_PREF_SECOND);
            ob3d_err_within(err, "/chunks/%lu", (unsigned long)k);
            return -1;
        }
        seen = (long)k;
        if (ch->u.pref == NULL) continue;
        if (settings_from_text(&ch->u.pref->prefs, out, &bad_line, msg, sizeof msg) != 0) {
            ob3d_fail_model(err, "Prefs", "%s", msg);
            ob3d_err_within(err, "/chunks/%lu", (unsigned long)k);
            return -1;
        }
    }
    return 0;
}

int ob3d_encode(const ob3d_doc *doc, ob3d_buf *b, ob3d_error *err) {
    ob3d_settings settings;
    size_t start = b->len;
    uint32_t k;
    memset(err, 0, sizeof *err);
    if (ob3d_settings_of(doc, &settings, err) != 0) return -1;
    ob3d_form_header(b, &container, 0); /* its size is patched in below */
    for (k = 0; k < doc->count; k++) {
        const ob3d_chunk *ch = &doc->chunks[k];
        size_t at = ob3d_frame_open(b, ch->id);
        if (encode_chunk(b, ch, &settings, err) != 0 || ob3d_frame_close(b, at, err) != 0) {
            ob3d_err_within(err, "/chunks/%lu", (unsigned long)k);
            b->len = start;
            return -1;
        }
    }
    if (b->len - start - 8 > 0xFFFFFFFFu) {
        b->len = start;
        return ob3d_m_form_too_big(err, "chunks");
    }
    ob3d_buf_patch_u32(b, start + 4, (uint32_t)(b->len - start - 8));
    if (b->failed) return ob3d_fail_model(err, NULL, "out of memory");
    return 0;
}

/* ------------------------------------------------------------ streaming encode */

static int encode_record(ob3d_chunk_kind kind, ob3d_buf *b, const void *rec, const ob3d_settings *s,
                         ob3d_error *err) {
    switch (kind) {
    case OB3D_CHUNK_MACR: {
        return er_macr(b, (const ob3d_macr_record *)rec, s, NULL, err);
    }
    case OB3D_CHUNK_SBAS: {
        return er_sbas(b, (const ob3d_sbas_record *)rec, s, NULL, err);
    }
    case OB3D_CHUNK_TRGB: {
        return er_trgb(b, (const ob3d_trgb_record *)rec, s, NULL, err);
    }
    case OB3D_CHUNK_VERT: {
        rec_state state;
        state_init(&state);
        return er_vert(b, (const ob3d_vert_record *)rec, s, &state, err);
    }
    case OB3D_CHUNK_EDGE: {
        rec_state state;
        state_init(&state);
        return er_edge(b, (const ob3d_edge_record *)rec, s, &state, err);
    }
    case OB3D_CHUNK_SPLN: {
        rec_state state;
        state_init(&state);
        return er_spln(b, (const ob3d_spln_record *)rec, s, &state, err);
    }
    case OB3D_CHUNK_PRIM: {
        rec_state state;
        state_init(&state);
        return er_prim(b, (const ob3d_prim_record *)rec, s, &state, err);
    }
    case OB3D_CHUNK_HIER: {
        rec_state state;
        state_init(&state);
        return er_hier(b, (const ob3d_hier_record *)rec, s, &state, err);
    }
    case OB3D_CHUNK_ATTR: {
        rec_state state;
        state_init(&state);
        return er_attr(b, (const ob3d_attr_record *)rec, s, &state, err);
    }
    case OB3D_CHUNK_TXTR: {
        rec_state state;
        state_init(&state);
        return er_txtr(b, (const ob3d_txtr_record *)rec, s, &state, err);
    }
    case OB3D_CHUNK_OBSV: {
        rec_state state;
        state_init(&state);
        return er_obsv(b, (const ob3d_obsv_record *)rec, s, &state, err);
    }
    case OB3D_CHUNK_DISP: {
        rec_state state;
        state_init(&state);
        return er_disp(b, (const ob3d_disp_record *)rec, s, &state, err);
    }
    default:
        break;
    }
    return ob3d_m_not_records(err, NULL);
}

int ob3d_settings_from_pref(const ob3d_pref_chunk *pref, ob3d_settings *out, ob3d_error *err) {
    size_t bad_line = 0;
    char msg[512];
    if (pref == NULL) {
        default_settings(out);
        return 0;
    }
    if (settings_from_text(&pref->prefs, out, &bad_line, msg, sizeof msg) != 0)
        return ob3d_fail_model(err, "Prefs", "%s", msg);
    return 0;
}

int ob3d_record_size(ob3d_chunk_kind kind, const void *record, const ob3d_settings *s, uint64_t *size,
                     ob3d_error *err) {
    ob3d_buf b = {NULL, 0, 0, 0};
    int rc = encode_record(kind, &b, record, s, err);
    if (rc == 0 && b.failed) rc = ob3d_fail_model(err, NULL, "out of memory");
    *size = b.len;
    ob3d_buf_free(&b);
    return rc;
}

int ob3d_chunk_size(const ob3d_chunk *chunk, const ob3d_settings *s, uint64_t *size, ob3d_error *err) {
    ob3d_buf b = {NULL, 0, 0, 0};
    int rc = encode_chunk(&b, chunk, s, err);
    if (rc == 0 && b.failed) rc = ob3d_fail_model(err, NULL, "out of memory");
    *size = b.len;
    ob3d_buf_free(&b);
    return rc;
}

/* The framing is the runtime's (ob3d_out, ob3d_container.c); the writer
 * adds the settings every float is written in and the record encoders. */
struct ob3d_writer {
    ob3d_out out;
    ob3d_settings settings;
    int seen_pref;
    const counted_info *counted; /* the chunk of records being written */
};

int ob3d_writer_open(const ob3d_sink *sink, uint64_t form_size, const ob3d_settings *settings, ob3d_writer **out,
                     ob3d_error *err) {
    ob3d_writer *w;
    memset(err, 0, sizeof *err);
    *out = NULL;
    w = (ob3d_writer *)calloc(1, sizeof *w);
    if (w == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    if (ob3d_out_open(&w->out, &container, sink, form_size, err) != 0) {
        free(w);
        return -1;
    }
    if (settings != NULL) {
        w->settings = *settings;
    } else {
        default_settings(&w->settings);
    }
    *out = w;
    return 0;
}

int ob3d_writer_chunk(ob3d_writer *w, const ob3d_chunk *chunk, ob3d_error *err) {
    size_t at;
    if (ob3d_out_usable(&w->out, 0, err) != 0) return -1;
    if (chunk->kind == OB3D_CHUNK_PREF) {
        /* its settings size the floats of every chunk, also of those before it (R4) */
        ob3d_settings mine;
        if (w->seen_pref) {
            ob3d_fail_model(err, NULL, "%s", OB3D_T_PREF_SECOND);
        } else if (chunk->u.pref != NULL &&
                   ob3d_settings_from_pref(chunk->u.pref, &mine, err) == 0) {
            if (w->out.chunks != 0 && memcmp(&mine, &w->settings, sizeof mine) != 0) {
                ob3d_m_writer_pref_differs(err, NULL, "ob3d_writer_open");
            } else {
                w->settings = mine;
            }
        }
        w->seen_pref = 1;
        if (err->category != OB3D_ERR_NONE) {
            ob3d_err_within(err, "/chunks/%lu", (unsigned long)w->out.chunks);
            return -1;
        }
    }
    at = ob3d_frame_open(&w->out.buf, chunk->id);
    if (encode_chunk(&w->out.buf, chunk, &w->settings, err) != 0) {
        w->out.buf.len = at;
        ob3d_err_within(err, "/chunks/%lu", (unsigned long)w->out.chunks);
        return -1;
    }
    return ob3d_out_chunk_end(&w->out, at, err);
}

int ob3d_writer_begin(ob3d_writer *w, ob3d_chunk_kind kind, uint64_t count, uint64_t size, ob3d_error *err) {
    const counted_info *counted;
    if (ob3d_out_usable(&w->out, 0, err) != 0) return -1;
    counted = counted_of(kind);
    if (counted == NULL) {
        ob3d_m_not_records(err, NULL);
        ob3d_err_within(err, "/chunks/%lu", (unsigned long)w->out.chunks);
        return -1;
    }
    /* counted_of found it: a chunk of the schema */
    if (ob3d_out_records_begin(&w->out, entry_by_kind(kind)->id, counted->count_size, count, size,
                               err) != 0)
        return -1;
    w->counted = counted;
    return 0;
}

int ob3d_writer_record(ob3d_writer *w, const void *record, ob3d_error *err) {
    size_t at;
    if (ob3d_out_usable(&w->out, 1, err) != 0 || ob3d_out_record_room(&w->out, err) != 0) return -1;
    at = w->out.buf.len;
    if (encode_record(w->counted->kind, &w->out.buf, record, &w->settings, err) != 0) {
        w->out.buf.len = at;
        ob3d_err_within(err, "/records/%lu", (unsigned long)w->out.records);
        ob3d_err_within(err, "/chunks/%lu", (unsigned long)w->out.chunks);
        return -1;
    }
    return ob3d_out_record_done(&w->out, err);
}

int ob3d_writer_end(ob3d_writer *w, ob3d_error *err) {
    if (ob3d_out_usable(&w->out, 1, err) != 0 || ob3d_out_records_end(&w->out, err) != 0) return -1;
    w->counted = NULL;
    return 0;
}

int ob3d_writer_close(ob3d_writer *w, ob3d_error *err) {
    int rc;
    if (w == NULL) return 0;
    rc = ob3d_out_close(&w->out, err);
    free(w);
    return rc;
}

/* ------------------------------------------------------------ the zero-copy view */

/* The view reads with the decoder's checks (CCode.decode's plan through the
 * ob3d_vw_* readers), in the decoder's order: ob3d_view_open meets a broken
 * file's first problem where ob3d_decode does, and after it every read of a
 * view is of bytes already checked, so the accessors cannot fail. */

/* OB3D_Name's fields, into v unless it is NULL. */
static int v_ob3d_name(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_ob3d_name_view *v) {
    uint16_t l_namelen = 0;
    ob3d_text x_name = {0, NULL};
    (void)s;
    (void)st;
    if (ob3d_rd_u16(r, &l_namelen, "/tags/OB3D_Name/fields/0") != 0) return -1;
    if (ob3d_vw_text(r, (uint32_t)((uint64_t)l_namelen), &x_name, "/tags/OB3D_Name/fields/1") != 0) return -1;
    if (v) v->name = x_name;
    return 0;
}

/* OB3D_Parent's fields, into v unless it is NULL. */
static int v_ob3d_parent(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_ob3d_parent_view *v) {
    uint32_t x_parent = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u32(r, &x_parent, "/tags/OB3D_Parent/fields/0") != 0) return -1;
    if (v) v->parent = x_parent;
    return 0;
}

/* OB3D_Clone's fields, into v unless it is NULL. */
static int v_ob3d_clone(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_ob3d_clone_view *v) {
    uint32_t x_clone = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u32(r, &x_clone, "/tags/OB3D_Clone/fields/0") != 0) return -1;
    if (v) v->clone = x_clone;
    return 0;
}

/* OB3D_RelSurf's fields, into v unless it is NULL. */
static int v_ob3d_rel_surf(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_ob3d_rel_surf_view *v) {
    uint32_t x_relsurf = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u32(r, &x_relsurf, "/tags/OB3D_RelSurf/fields/0") != 0) return -1;
    if (v) v->relsurf = x_relsurf;
    return 0;
}

/* OB3D_TimeStamp's fields, into v unless it is NULL. */
static int v_ob3d_time_stamp(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_ob3d_time_stamp_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->timefloat, 1, v ? &v->timestamp : NULL, "/tags/OB3D_TimeStamp/fields/0") != 0) return -1;
    return 0;
}

/* OB3D_Cycle's fields, into v unless it is NULL. */
static int v_ob3d_cycle(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_ob3d_cycle_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->timefloat, 1, v ? &v->start : NULL, "/tags/OB3D_Cycle/fields/0") != 0) return -1;
    if (ob3d_vw_floats(r, s->timefloat, 1, v ? &v->length : NULL, "/tags/OB3D_Cycle/fields/1") != 0) return -1;
    return 0;
}

/* OB3D_Interpolation's fields, into v unless it is NULL. */
static int v_ob3d_interpolation(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_ob3d_interpolation_view *v) {
    uint32_t x_status = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u32(r, &x_status, "/tags/OB3D_Interpolation/fields/0") != 0) return -1;
    if (v) v->status = (ob3d_interpolation_flags)x_status;
    return 0;
}

/* OB3D_Texture's fields, into v unless it is NULL. */
static int v_ob3d_texture(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_ob3d_texture_view *v) {
    uint32_t x_texture = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u32(r, &x_texture, "/tags/OB3D_Texture/fields/0") != 0) return -1;
    if (v) v->texture = x_texture;
    return 0;
}

/* OB3D_Script's fields, into v unless it is NULL. */
static int v_ob3d_script(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_ob3d_script_view *v) {
    uint16_t l_namelen = 0;
    ob3d_text x_name = {0, NULL};
    (void)s;
    (void)st;
    if (ob3d_rd_u16(r, &l_namelen, "/tags/OB3D_Script/fields/0") != 0) return -1;
    if (ob3d_vw_text(r, (uint32_t)((uint64_t)l_namelen), &x_name, "/tags/OB3D_Script/fields/1") != 0) return -1;
    if (v) v->name = x_name;
    return 0;
}

/* VERT_Position's fields, into v unless it is NULL. */
static int v_vert_position(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_vert_position_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 3u, v ? v->position : NULL, "/tags/VERT_Position/fields/0") != 0) return -1;
    return 0;
}

/* VERT_Velocity's fields, into v unless it is NULL. */
static int v_vert_velocity(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_vert_velocity_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 3u, v ? v->velocity : NULL, "/tags/VERT_Velocity/fields/0") != 0) return -1;
    return 0;
}

/* SPLN_Basis's fields, into v unless it is NULL. */
static int v_spln_basis(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_spln_basis_view *v) {
    uint16_t x_basisnum = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u16(r, &x_basisnum, "/tags/SPLN_Basis/fields/0") != 0) return -1;
    if (v) v->basisnum = (ob3d_sbas_basis_number_enum)x_basisnum;
    return 0;
}

/* SPLN_NURB_Order's fields, into v unless it is NULL. */
static int v_spln_nurb_order(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_spln_nurb_order_view *v) {
    uint16_t x_order = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u16(r, &x_order, "/tags/SPLN_NURB_Order/fields/0") != 0) return -1;
    if (v) v->order = x_order;
    return 0;
}

/* SPLN_TrimSurf's fields, into v unless it is NULL. */
static int v_spln_trim_surf(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_spln_trim_surf_view *v) {
    uint32_t x_trimsurf = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u32(r, &x_trimsurf, "/tags/SPLN_TrimSurf/fields/0") != 0) return -1;
    if (v) v->trimsurf = x_trimsurf;
    return 0;
}

/* SPLN_NURBKnots's fields, into v unless it is NULL. */
static int v_spln_nurb_knots(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_spln_nurb_knots_view *v) {
    uint16_t l_num = 0;
    ob3d_floats_view x_knots = {NULL, 0, 0};
    (void)s;
    (void)st;
    if (ob3d_rd_u16(r, &l_num, "/tags/SPLN_NURBKnots/fields/0") != 0) return -1;
    if (ob3d_rd_check_count(r, (uint64_t)l_num, 2u, "/tags/SPLN_NURBKnots/fields/1", "knots") != 0) return -1;
    if (ob3d_vw_float_array(r, s->float_, (uint32_t)((uint64_t)l_num), &x_knots, "/tags/SPLN_NURBKnots/fields/1") != 0) return -1;
    if (v) v->knots = x_knots;
    return 0;
}

/* SPLN_NURBWeights's fields, into v unless it is NULL. */
static int v_spln_nurb_weights(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_spln_nurb_weights_view *v) {
    ob3d_floats_view x_weights = {NULL, 0, 0};
    (void)s;
    (void)st;
    if (!st->has_spln_numpts) {
        return ob3d_m_state_unknown(r->err, OB3D_ERR_COUNT_MISMATCH, r->pos, "/tags/SPLN_NURBWeights/fields/0", "SPLN_NURBWeights", "spln_numpts");
    }
    if (ob3d_rd_check_count(r, (uint64_t)st->spln_numpts, 2u, "/tags/SPLN_NURBWeights/fields/0", "weights") != 0) return -1;
    if (ob3d_vw_float_array(r, s->coorfloat, (uint32_t)((uint64_t)st->spln_numpts), &x_weights, "/tags/SPLN_NURBWeights/fields/0") != 0) return -1;
    if (v) v->weights = x_weights;
    return 0;
}

/* PRIM_Points's fields, into v unless it is NULL. */
static int v_prim_points(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_prim_points_view *v) {
    uint32_t l_numpts = 0;
    ob3d_array_view x_points = {NULL, 0};
    (void)s;
    (void)st;
    if (ob3d_rd_u32(r, &l_numpts, "/tags/PRIM_Points/fields/0") != 0) return -1;
    st->prim_numpts = (uint32_t)l_numpts;
    st->has_prim_numpts = 1;
    if (ob3d_rd_check_count(r, (uint64_t)l_numpts, 4u, "/tags/PRIM_Points/fields/1", "points") != 0) return -1;
    if (ob3d_vw_array(r, (uint32_t)((uint64_t)l_numpts), 4u, &x_points, "/tags/PRIM_Points/fields/1") != 0) return -1;
    if (v) v->points = x_points;
    return 0;
}

/* PRIM_PolySmoothing's fields, into v unless it is NULL. */
static int v_prim_poly_smoothing(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_prim_poly_smoothing_view *v) {
    uint16_t x_smoothing = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u16(r, &x_smoothing, "/tags/PRIM_PolySmoothing/fields/0") != 0) return -1;
    if (v) v->smoothing = (ob3d_prim_poly_smoothing_enum)x_smoothing;
    return 0;
}

/* PRIM_SurfBasis's fields, into v unless it is NULL. */
static int v_prim_surf_basis(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_prim_surf_basis_view *v) {
    uint16_t x_ubasis = 0;
    uint16_t x_vbasis = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u16(r, &x_ubasis, "/tags/PRIM_SurfBasis/fields/0") != 0) return -1;
    if (v) v->ubasis = (ob3d_sbas_basis_number_enum)x_ubasis;
    if (ob3d_rd_u16(r, &x_vbasis, "/tags/PRIM_SurfBasis/fields/1") != 0) return -1;
    if (v) v->vbasis = (ob3d_sbas_basis_number_enum)x_vbasis;
    return 0;
}

/* PRIM_NURBOrder's fields, into v unless it is NULL. */
static int v_prim_nurb_order(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_prim_nurb_order_view *v) {
    uint16_t x_uorder = 0;
    uint16_t x_vorder = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u16(r, &x_uorder, "/tags/PRIM_NURBOrder/fields/0") != 0) return -1;
    if (v) v->uorder = x_uorder;
    if (ob3d_rd_u16(r, &x_vorder, "/tags/PRIM_NURBOrder/fields/1") != 0) return -1;
    if (v) v->vorder = x_vorder;
    return 0;
}

/* PRIM_Contours's fields, into v unless it is NULL. */
static int v_prim_contours(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_prim_contours_view *v) {
    uint16_t x_ucon = 0;
    uint16_t x_vcon = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u16(r, &x_ucon, "/tags/PRIM_Contours/fields/0") != 0) return -1;
    if (v) v->ucon = x_ucon;
    if (ob3d_rd_u16(r, &x_vcon, "/tags/PRIM_Contours/fields/1") != 0) return -1;
    if (v) v->vcon = x_vcon;
    return 0;
}

/* PRIM_NURBKnots's fields, into v unless it is NULL. */
static int v_prim_nurb_knots(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_prim_nurb_knots_view *v) {
    uint16_t l_unum = 0;
    uint16_t l_vnum = 0;
    ob3d_floats_view x_uknots = {NULL, 0, 0};
    ob3d_floats_view x_vknots = {NULL, 0, 0};
    (void)s;
    (void)st;
    if (ob3d_rd_u16(r, &l_unum, "/tags/PRIM_NURBKnots/fields/0") != 0) return -1;
    if (ob3d_rd_u16(r, &l_vnum, "/tags/PRIM_NURBKnots/fields/1") != 0) return -1;
    if (ob3d_rd_check_count(r, (uint64_t)l_unum, 2u, "/tags/PRIM_NURBKnots/fields/2", "uknots") != 0) return -1;
    if (ob3d_vw_float_array(r, s->float_, (uint32_t)((uint64_t)l_unum), &x_uknots, "/tags/PRIM_NURBKnots/fields/2") != 0) return -1;
    if (v) v->uknots = x_uknots;
    if (ob3d_rd_check_count(r, (uint64_t)l_vnum, 2u, "/tags/PRIM_NURBKnots/fields/3", "vknots") != 0) return -1;
    if (ob3d_vw_float_array(r, s->float_, (uint32_t)((uint64_t)l_vnum), &x_vknots, "/tags/PRIM_NURBKnots/fields/3") != 0) return -1;
    if (v) v->vknots = x_vknots;
    return 0;
}

/* PRIM_NURBWeights's fields, into v unless it is NULL. */
static int v_prim_nurb_weights(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_prim_nurb_weights_view *v) {
    ob3d_floats_view x_weights = {NULL, 0, 0};
    (void)s;
    (void)st;
    if (!st->has_prim_numpts) {
        return ob3d_m_state_unknown(r->err, OB3D_ERR_COUNT_MISMATCH, r->pos, "/tags/PRIM_NURBWeights/fields/0", "PRIM_NURBWeights", "prim_numpts");
    }
    if (ob3d_rd_check_count(r, (uint64_t)st->prim_numpts, 2u, "/tags/PRIM_NURBWeights/fields/0", "weights") != 0) return -1;
    if (ob3d_vw_float_array(r, s->coorfloat, (uint32_t)((uint64_t)st->prim_numpts), &x_weights, "/tags/PRIM_NURBWeights/fields/0") != 0) return -1;
    if (v) v->weights = x_weights;
    return 0;
}

/* PRIM_TextureSpace's fields, into v unless it is NULL. */
static int v_prim_texture_space(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_prim_texture_space_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->umin : NULL, "/tags/PRIM_TextureSpace/fields/0") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->vmin : NULL, "/tags/PRIM_TextureSpace/fields/1") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->umax : NULL, "/tags/PRIM_TextureSpace/fields/2") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->vmax : NULL, "/tags/PRIM_TextureSpace/fields/3") != 0) return -1;
    return 0;
}

/* PRIM_Prism's fields, into v unless it is NULL. */
static int v_prim_prism(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_prim_prism_view *v) {
    uint32_t x_hierindex = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u32(r, &x_hierindex, "/tags/PRIM_Prism/fields/0") != 0) return -1;
    if (v) v->hierindex = x_hierindex;
    return 0;
}

/* PRIM_SurfaceRevolution's fields, into v unless it is NULL. */
static int v_prim_surface_revolution(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_prim_surface_revolution_view *v) {
    uint16_t x_axis = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u16(r, &x_axis, "/tags/PRIM_SurfaceRevolution/fields/0") != 0) return -1;
    if (v) v->axis = (ob3d_prim_revolution_axis_enum)x_axis;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->anglerev : NULL, "/tags/PRIM_SurfaceRevolution/fields/1") != 0) return -1;
    return 0;
}

/* PRIM_SemiInfiniteSpace's fields, into v unless it is NULL. */
static int v_prim_semi_infinite_space(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_prim_semi_infinite_space_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 3u, v ? v->vec_1 : NULL, "/tags/PRIM_SemiInfiniteSpace/fields/0") != 0) return -1;
    if (ob3d_vw_floats(r, s->coorfloat, 3u, v ? v->vec_2 : NULL, "/tags/PRIM_SemiInfiniteSpace/fields/1") != 0) return -1;
    return 0;
}

/* PRIM_RiSphere's fields, into v unless it is NULL. */
static int v_prim_ri_sphere(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_prim_ri_sphere_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 1, v ? &v->radius : NULL, "/tags/PRIM_RiSphere/fields/0") != 0) return -1;
    if (ob3d_vw_floats(r, s->coorfloat, 1, v ? &v->zmin : NULL, "/tags/PRIM_RiSphere/fields/1") != 0) return -1;
    if (ob3d_vw_floats(r, s->coorfloat, 1, v ? &v->zmax : NULL, "/tags/PRIM_RiSphere/fields/2") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->thetamax : NULL, "/tags/PRIM_RiSphere/fields/3") != 0) return -1;
    return 0;
}

/* PRIM_RiCone's fields, into v unless it is NULL. */
static int v_prim_ri_cone(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_prim_ri_cone_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 1, v ? &v->radius : NULL, "/tags/PRIM_RiCone/fields/0") != 0) return -1;
    if (ob3d_vw_floats(r, s->coorfloat, 1, v ? &v->height : NULL, "/tags/PRIM_RiCone/fields/1") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->thetamax : NULL, "/tags/PRIM_RiCone/fields/2") != 0) return -1;
    return 0;
}

/* PRIM_RiDisk's fields, into v unless it is NULL. */
static int v_prim_ri_disk(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_prim_ri_disk_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 1, v ? &v->radius : NULL, "/tags/PRIM_RiDisk/fields/0") != 0) return -1;
    if (ob3d_vw_floats(r, s->coorfloat, 1, v ? &v->height : NULL, "/tags/PRIM_RiDisk/fields/1") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->thetamax : NULL, "/tags/PRIM_RiDisk/fields/2") != 0) return -1;
    return 0;
}

/* PRIM_RiCylinder's fields, into v unless it is NULL. */
static int v_prim_ri_cylinder(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_prim_ri_cylinder_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 1, v ? &v->radius : NULL, "/tags/PRIM_RiCylinder/fields/0") != 0) return -1;
    if (ob3d_vw_floats(r, s->coorfloat, 1, v ? &v->zmin : NULL, "/tags/PRIM_RiCylinder/fields/1") != 0) return -1;
    if (ob3d_vw_floats(r, s->coorfloat, 1, v ? &v->zmax : NULL, "/tags/PRIM_RiCylinder/fields/2") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->thetamax : NULL, "/tags/PRIM_RiCylinder/fields/3") != 0) return -1;
    return 0;
}

/* PRIM_Hyperboloid's fields, into v unless it is NULL. */
static int v_prim_hyperboloid(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_prim_hyperboloid_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 3u, v ? v->point_1 : NULL, "/tags/PRIM_Hyperboloid/fields/0") != 0) return -1;
    if (ob3d_vw_floats(r, s->coorfloat, 3u, v ? v->point_2 : NULL, "/tags/PRIM_Hyperboloid/fields/1") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->thetamax : NULL, "/tags/PRIM_Hyperboloid/fields/2") != 0) return -1;
    return 0;
}

/* PRIM_RiParaboloid's fields, into v unless it is NULL. */
static int v_prim_ri_paraboloid(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_prim_ri_paraboloid_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 1, v ? &v->radiusmax : NULL, "/tags/PRIM_RiParaboloid/fields/0") != 0) return -1;
    if (ob3d_vw_floats(r, s->coorfloat, 1, v ? &v->zmin : NULL, "/tags/PRIM_RiParaboloid/fields/1") != 0) return -1;
    if (ob3d_vw_floats(r, s->coorfloat, 1, v ? &v->zmax : NULL, "/tags/PRIM_RiParaboloid/fields/2") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->thetamax : NULL, "/tags/PRIM_RiParaboloid/fields/3") != 0) return -1;
    return 0;
}

/* PRIM_RiTorus's fields, into v unless it is NULL. */
static int v_prim_ri_torus(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_prim_ri_torus_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 1, v ? &v->majorrad : NULL, "/tags/PRIM_RiTorus/fields/0") != 0) return -1;
    if (ob3d_vw_floats(r, s->coorfloat, 1, v ? &v->minorrad : NULL, "/tags/PRIM_RiTorus/fields/1") != 0) return -1;
    if (ob3d_vw_floats(r, s->coorfloat, 1, v ? &v->phimin : NULL, "/tags/PRIM_RiTorus/fields/2") != 0) return -1;
    if (ob3d_vw_floats(r, s->coorfloat, 1, v ? &v->phimax : NULL, "/tags/PRIM_RiTorus/fields/3") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->thetamax : NULL, "/tags/PRIM_RiTorus/fields/4") != 0) return -1;
    return 0;
}

/* HIER_Type's fields, into v unless it is NULL. */
static int v_hier_type(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_hier_type_view *v) {
    uint32_t x_type = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u32(r, &x_type, "/tags/HIER_Type/fields/0") != 0) return -1;
    if (v) v->type = (ob3d_hier_type_enum)x_type;
    return 0;
}

/* HIER_CustomTypeName's fields, into v unless it is NULL. */
static int v_hier_custom_type_name(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_hier_custom_type_name_view *v) {
    uint16_t l_namelen = 0;
    ob3d_text x_name = {0, NULL};
    (void)s;
    (void)st;
    if (ob3d_rd_u16(r, &l_namelen, "/tags/HIER_CustomTypeName/fields/0") != 0) return -1;
    if (ob3d_vw_text(r, (uint32_t)((uint64_t)l_namelen), &x_name, "/tags/HIER_CustomTypeName/fields/1") != 0) return -1;
    if (v) v->name = x_name;
    return 0;
}

/* HIER_HierStatus's fields, into v unless it is NULL. */
static int v_hier_hier_status(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_hier_hier_status_view *v) {
    uint32_t x_status = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u32(r, &x_status, "/tags/HIER_HierStatus/fields/0") != 0) return -1;
    if (v) v->status = (ob3d_hier_status_flags)x_status;
    return 0;
}

/* HIER_BoundingBox's fields, into v unless it is NULL. */
static int v_hier_bounding_box(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_hier_bounding_box_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 3u, v ? v->low : NULL, "/tags/HIER_BoundingBox/fields/0") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 3u, v ? v->high : NULL, "/tags/HIER_BoundingBox/fields/1") != 0) return -1;
    return 0;
}

/* HIER_LampType's fields, into v unless it is NULL. */
static int v_hier_lamp_type(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_hier_lamp_type_view *v) {
    uint16_t x_lamptype = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u16(r, &x_lamptype, "/tags/HIER_LampType/fields/0") != 0) return -1;
    if (v) v->lamptype = (ob3d_hier_lamp_type_enum)x_lamptype;
    return 0;
}

/* HIER_Size's fields, into v unless it is NULL. */
static int v_hier_size(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_hier_size_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 3u, v ? v->size : NULL, "/tags/HIER_Size/fields/0") != 0) return -1;
    return 0;
}

/* HIER_Shear's fields, into v unless it is NULL. */
static int v_hier_shear(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_hier_shear_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 6u, v ? v->shear : NULL, "/tags/HIER_Shear/fields/0") != 0) return -1;
    return 0;
}

/* HIER_LocalOrigin's fields, into v unless it is NULL. */
static int v_hier_local_origin(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_hier_local_origin_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 3u, v ? v->locorig : NULL, "/tags/HIER_LocalOrigin/fields/0") != 0) return -1;
    return 0;
}

/* HIER_Velocity's fields, into v unless it is NULL. */
static int v_hier_velocity(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_hier_velocity_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 3u, v ? v->velocity : NULL, "/tags/HIER_Velocity/fields/0") != 0) return -1;
    return 0;
}

/* HIER_Axes's fields, into v unless it is NULL. */
static int v_hier_axes(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_hier_axes_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 9u, v ? v->axes : NULL, "/tags/HIER_Axes/fields/0") != 0) return -1;
    return 0;
}

/* HIER_YPRAngles's fields, into v unless it is NULL. */
static int v_hier_ypr_angles(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_hier_ypr_angles_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 3u, v ? v->yprang : NULL, "/tags/HIER_YPRAngles/fields/0") != 0) return -1;
    return 0;
}

/* HIER_XYZAngles's fields, into v unless it is NULL. */
static int v_hier_xyz_angles(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_hier_xyz_angles_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 3u, v ? v->xyzang : NULL, "/tags/HIER_XYZAngles/fields/0") != 0) return -1;
    return 0;
}

/* HIER_Translate's fields, into v unless it is NULL. */
static int v_hier_translate(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_hier_translate_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 3u, v ? v->trans : NULL, "/tags/HIER_Translate/fields/0") != 0) return -1;
    return 0;
}

/* HIER_RelYPRAngles's fields, into v unless it is NULL. */
static int v_hier_rel_ypr_angles(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_hier_rel_ypr_angles_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 3u, v ? v->yprang : NULL, "/tags/HIER_RelYPRAngles/fields/0") != 0) return -1;
    return 0;
}

/* HIER_RelXYZAngles's fields, into v unless it is NULL. */
static int v_hier_rel_xyz_angles(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_hier_rel_xyz_angles_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 3u, v ? v->xyzang : NULL, "/tags/HIER_RelXYZAngles/fields/0") != 0) return -1;
    return 0;
}

/* OBSV_ObserverHierarchy's fields, into v unless it is NULL. */
static int v_obsv_observer_hierarchy(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_obsv_observer_hierarchy_view *v) {
    uint32_t x_index = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u32(r, &x_index, "/tags/OBSV_ObserverHierarchy/fields/0") != 0) return -1;
    if (v) v->index = x_index;
    return 0;
}

/* OBSV_TargetHierarchy's fields, into v unless it is NULL. */
static int v_obsv_target_hierarchy(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_obsv_target_hierarchy_view *v) {
    uint32_t x_index = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u32(r, &x_index, "/tags/OBSV_TargetHierarchy/fields/0") != 0) return -1;
    if (v) v->index = x_index;
    return 0;
}

/* OBSV_Observer's fields, into v unless it is NULL. */
static int v_obsv_observer(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_obsv_observer_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 3u, v ? v->observer : NULL, "/tags/OBSV_Observer/fields/0") != 0) return -1;
    return 0;
}

/* OBSV_Target's fields, into v unless it is NULL. */
static int v_obsv_target(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_obsv_target_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 3u, v ? v->target : NULL, "/tags/OBSV_Target/fields/0") != 0) return -1;
    return 0;
}

/* OBSV_Distance's fields, into v unless it is NULL. */
static int v_obsv_distance(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_obsv_distance_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 3u, v ? v->distance : NULL, "/tags/OBSV_Distance/fields/0") != 0) return -1;
    return 0;
}

/* OBSV_Orientation's fields, into v unless it is NULL. */
static int v_obsv_orientation(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_obsv_orientation_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 3u, v ? v->yprang : NULL, "/tags/OBSV_Orientation/fields/0") != 0) return -1;
    return 0;
}

/* OBSV_Tilt's fields, into v unless it is NULL. */
static int v_obsv_tilt(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_obsv_tilt_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->tilt : NULL, "/tags/OBSV_Tilt/fields/0") != 0) return -1;
    return 0;
}

/* OBSV_FieldofView's fields, into v unless it is NULL. */
static int v_obsv_field_of_view(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_obsv_field_of_view_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->fieldofview : NULL, "/tags/OBSV_FieldofView/fields/0") != 0) return -1;
    return 0;
}

/* OBSV_RecordingMedium's fields, into v unless it is NULL. */
static int v_obsv_recording_medium(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_obsv_recording_medium_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->recwidth : NULL, "/tags/OBSV_RecordingMedium/fields/0") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->recheight : NULL, "/tags/OBSV_RecordingMedium/fields/1") != 0) return -1;
    return 0;
}

/* OBSV_FocalLength's fields, into v unless it is NULL. */
static int v_obsv_focal_length(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_obsv_focal_length_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->focal_length : NULL, "/tags/OBSV_FocalLength/fields/0") != 0) return -1;
    return 0;
}

/* OBSV_Aperture's fields, into v unless it is NULL. */
static int v_obsv_aperture(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_obsv_aperture_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->aperture : NULL, "/tags/OBSV_Aperture/fields/0") != 0) return -1;
    return 0;
}

/* OBSV_StopNumber's fields, into v unless it is NULL. */
static int v_obsv_stop_number(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_obsv_stop_number_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->stopnum : NULL, "/tags/OBSV_StopNumber/fields/0") != 0) return -1;
    return 0;
}

/* OBSV_ShutterSpeed's fields, into v unless it is NULL. */
static int v_obsv_shutter_speed(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_obsv_shutter_speed_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->shutspeed : NULL, "/tags/OBSV_ShutterSpeed/fields/0") != 0) return -1;
    return 0;
}

/* OBSV_Separation's fields, into v unless it is NULL. */
static int v_obsv_separation(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_obsv_separation_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->separation : NULL, "/tags/OBSV_Separation/fields/0") != 0) return -1;
    return 0;
}

/* DISP_WindowParms's fields, into v unless it is NULL. */
static int v_disp_window_parms(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_disp_window_parms_view *v) {
    int16_t x_left = 0;
    int16_t x_top = 0;
    int16_t x_width = 0;
    int16_t x_height = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_i16(r, &x_left, "/tags/DISP_WindowParms/fields/0") != 0) return -1;
    if (v) v->left = x_left;
    if (ob3d_rd_i16(r, &x_top, "/tags/DISP_WindowParms/fields/1") != 0) return -1;
    if (v) v->top = x_top;
    if (ob3d_rd_i16(r, &x_width, "/tags/DISP_WindowParms/fields/2") != 0) return -1;
    if (v) v->width = x_width;
    if (ob3d_rd_i16(r, &x_height, "/tags/DISP_WindowParms/fields/3") != 0) return -1;
    if (v) v->height = x_height;
    return 0;
}

/* DISP_ViewStatus's fields, into v unless it is NULL. */
static int v_disp_view_status(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_disp_view_status_view *v) {
    uint32_t x_viewstatus = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u32(r, &x_viewstatus, "/tags/DISP_ViewStatus/fields/0") != 0) return -1;
    if (v) v->viewstatus = (ob3d_disp_view_status_flags)x_viewstatus;
    return 0;
}

/* DISP_FrameRate's fields, into v unless it is NULL. */
static int v_disp_frame_rate(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_disp_frame_rate_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->framerate : NULL, "/tags/DISP_FrameRate/fields/0") != 0) return -1;
    return 0;
}

/* BACK_GroundTexture's fields, into v unless it is NULL. */
static int v_back_ground_texture(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_back_ground_texture_view *v) {
    uint32_t x_texindex = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u32(r, &x_texindex, "/tags/BACK_GroundTexture/fields/0") != 0) return -1;
    if (v) v->texindex = x_texindex;
    return 0;
}

/* BACK_SkyTexture's fields, into v unless it is NULL. */
static int v_back_sky_texture(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_back_sky_texture_view *v) {
    uint32_t x_texindex = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u32(r, &x_texindex, "/tags/BACK_SkyTexture/fields/0") != 0) return -1;
    if (v) v->texindex = x_texindex;
    return 0;
}

/* BACK_EnviroTexture's fields, into v unless it is NULL. */
static int v_back_enviro_texture(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_back_enviro_texture_view *v) {
    uint32_t x_texindex = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u32(r, &x_texindex, "/tags/BACK_EnviroTexture/fields/0") != 0) return -1;
    if (v) v->texindex = x_texindex;
    return 0;
}

/* ATTR_ColourSize's fields, into v unless it is NULL. */
static int v_attr_colour_size(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_colour_size_view *v) {
    uint16_t x_cols = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u16(r, &x_cols, "/tags/ATTR_ColourSize/fields/0") != 0) return -1;
    if (v) v->cols = x_cols;
    st->cols = (uint32_t)x_cols;
    return 0;
}

/* ATTR_Diffuse's fields, into v unless it is NULL. */
static int v_attr_diffuse(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_diffuse_view *v) {
    ob3d_floats_view x_diffuse = {NULL, 0, 0};
    (void)s;
    (void)st;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 1u, "/tags/ATTR_Diffuse/fields/0", "diffuse") != 0) return -1;
    if (ob3d_vw_float_array(r, s->attfloat, (uint32_t)((uint64_t)st->cols), &x_diffuse, "/tags/ATTR_Diffuse/fields/0") != 0) return -1;
    if (v) v->diffuse = x_diffuse;
    return 0;
}

/* ATTR_Reflect's fields, into v unless it is NULL. */
static int v_attr_reflect(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_reflect_view *v) {
    ob3d_floats_view x_reflect = {NULL, 0, 0};
    (void)s;
    (void)st;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 1u, "/tags/ATTR_Reflect/fields/0", "reflect") != 0) return -1;
    if (ob3d_vw_float_array(r, s->attfloat, (uint32_t)((uint64_t)st->cols), &x_reflect, "/tags/ATTR_Reflect/fields/0") != 0) return -1;
    if (v) v->reflect = x_reflect;
    return 0;
}

/* ATTR_Transmit's fields, into v unless it is NULL. */
static int v_attr_transmit(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_transmit_view *v) {
    ob3d_floats_view x_transmit = {NULL, 0, 0};
    (void)s;
    (void)st;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 1u, "/tags/ATTR_Transmit/fields/0", "transmit") != 0) return -1;
    if (ob3d_vw_float_array(r, s->attfloat, (uint32_t)((uint64_t)st->cols), &x_transmit, "/tags/ATTR_Transmit/fields/0") != 0) return -1;
    if (v) v->transmit = x_transmit;
    return 0;
}

/* ATTR_Ambient's fields, into v unless it is NULL. */
static int v_attr_ambient(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_ambient_view *v) {
    ob3d_floats_view x_ambient = {NULL, 0, 0};
    (void)s;
    (void)st;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 1u, "/tags/ATTR_Ambient/fields/0", "ambient") != 0) return -1;
    if (ob3d_vw_float_array(r, s->attfloat, (uint32_t)((uint64_t)st->cols), &x_ambient, "/tags/ATTR_Ambient/fields/0") != 0) return -1;
    if (v) v->ambient = x_ambient;
    return 0;
}

/* ATTR_Illumin's fields, into v unless it is NULL. */
static int v_attr_illumin(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_illumin_view *v) {
    ob3d_floats_view x_illumin = {NULL, 0, 0};
    (void)s;
    (void)st;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 1u, "/tags/ATTR_Illumin/fields/0", "illumin") != 0) return -1;
    if (ob3d_vw_float_array(r, s->attfloat, (uint32_t)((uint64_t)st->cols), &x_illumin, "/tags/ATTR_Illumin/fields/0") != 0) return -1;
    if (v) v->illumin = x_illumin;
    return 0;
}

/* ATTR_Opacity's fields, into v unless it is NULL. */
static int v_attr_opacity(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_opacity_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->attfloat, 1, v ? &v->opacity : NULL, "/tags/ATTR_Opacity/fields/0") != 0) return -1;
    return 0;
}

/* ATTR_IndexRefract's fields, into v unless it is NULL. */
static int v_attr_index_refract(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_index_refract_view *v) {
    ob3d_floats_view x_indexref = {NULL, 0, 0};
    (void)s;
    (void)st;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 2u, "/tags/ATTR_IndexRefract/fields/0", "indexref") != 0) return -1;
    if (ob3d_vw_float_array(r, s->float_, (uint32_t)((uint64_t)st->cols), &x_indexref, "/tags/ATTR_IndexRefract/fields/0") != 0) return -1;
    if (v) v->indexref = x_indexref;
    return 0;
}

/* ATTR_SpecHighLight's fields, into v unless it is NULL. */
static int v_attr_spec_high_light(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_spec_high_light_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->attfloat, 1, v ? &v->specularpercent : NULL, "/tags/ATTR_SpecHighLight/fields/0") != 0) return -1;
    if (ob3d_vw_floats(r, s->attfloat, 1, v ? &v->roughness : NULL, "/tags/ATTR_SpecHighLight/fields/1") != 0) return -1;
    return 0;
}

/* ATTR_PhongHighLight's fields, into v unless it is NULL. */
static int v_attr_phong_high_light(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_phong_high_light_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->attfloat, 1, v ? &v->phongpercent : NULL, "/tags/ATTR_PhongHighLight/fields/0") != 0) return -1;
    if (ob3d_vw_floats(r, s->attfloat, 1, v ? &v->phongsize : NULL, "/tags/ATTR_PhongHighLight/fields/1") != 0) return -1;
    return 0;
}

/* ATTR_HighlightColour's fields, into v unless it is NULL. */
static int v_attr_highlight_colour(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_highlight_colour_view *v) {
    ob3d_floats_view x_highlight = {NULL, 0, 0};
    (void)s;
    (void)st;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 1u, "/tags/ATTR_HighlightColour/fields/0", "highlight") != 0) return -1;
    if (ob3d_vw_float_array(r, s->attfloat, (uint32_t)((uint64_t)st->cols), &x_highlight, "/tags/ATTR_HighlightColour/fields/0") != 0) return -1;
    if (v) v->highlight = x_highlight;
    return 0;
}

/* ATTR_LightIntensity's fields, into v unless it is NULL. */
static int v_attr_light_intensity(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_light_intensity_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->attfloat, 1, v ? &v->intensity : NULL, "/tags/ATTR_LightIntensity/fields/0") != 0) return -1;
    return 0;
}

/* ATTR_LightDirection's fields, into v unless it is NULL. */
static int v_attr_light_direction(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_light_direction_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 3u, v ? v->dir : NULL, "/tags/ATTR_LightDirection/fields/0") != 0) return -1;
    return 0;
}

/* ATTR_ConeLight's fields, into v unless it is NULL. */
static int v_attr_cone_light(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_cone_light_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->coneangle : NULL, "/tags/ATTR_ConeLight/fields/0") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->conedeltaangle : NULL, "/tags/ATTR_ConeLight/fields/1") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->beamdistrib : NULL, "/tags/ATTR_ConeLight/fields/2") != 0) return -1;
    return 0;
}

/* ATTR_AreaLight's fields, into v unless it is NULL. */
static int v_attr_area_light(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_area_light_view *v) {
    uint16_t x_width = 0;
    uint16_t x_height = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u16(r, &x_width, "/tags/ATTR_AreaLight/fields/0") != 0) return -1;
    if (v) v->width = x_width;
    if (ob3d_rd_u16(r, &x_height, "/tags/ATTR_AreaLight/fields/1") != 0) return -1;
    if (v) v->height = x_height;
    return 0;
}

/* ATTR_Fog's fields, into v unless it is NULL. */
static int v_attr_fog(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_fog_view *v) {
    ob3d_floats_view x_col = {NULL, 0, 0};
    (void)s;
    (void)st;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 1u, "/tags/ATTR_Fog/fields/0", "col") != 0) return -1;
    if (ob3d_vw_float_array(r, s->attfloat, (uint32_t)((uint64_t)st->cols), &x_col, "/tags/ATTR_Fog/fields/0") != 0) return -1;
    if (v) v->col = x_col;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->mindist : NULL, "/tags/ATTR_Fog/fields/1") != 0) return -1;
    return 0;
}

/* ATTR_DepthCue's fields, into v unless it is NULL. */
static int v_attr_depth_cue(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_depth_cue_view *v) {
    ob3d_floats_view x_col = {NULL, 0, 0};
    (void)s;
    (void)st;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 1u, "/tags/ATTR_DepthCue/fields/0", "col") != 0) return -1;
    if (ob3d_vw_float_array(r, s->attfloat, (uint32_t)((uint64_t)st->cols), &x_col, "/tags/ATTR_DepthCue/fields/0") != 0) return -1;
    if (v) v->col = x_col;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->mindist : NULL, "/tags/ATTR_DepthCue/fields/1") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->maxdist : NULL, "/tags/ATTR_DepthCue/fields/2") != 0) return -1;
    return 0;
}

/* ATTR_EnvironIllumin's fields, into v unless it is NULL. */
static int v_attr_environ_illumin(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_environ_illumin_view *v) {
    ob3d_floats_view x_illum = {NULL, 0, 0};
    (void)s;
    (void)st;
    if (ob3d_rd_check_count(r, (uint64_t)st->cols, 1u, "/tags/ATTR_EnvironIllumin/fields/0", "illum") != 0) return -1;
    if (ob3d_vw_float_array(r, s->attfloat, (uint32_t)((uint64_t)st->cols), &x_illum, "/tags/ATTR_EnvironIllumin/fields/0") != 0) return -1;
    if (v) v->illum = x_illum;
    return 0;
}

/* ATTR_EnvIndexRefract's fields, into v unless it is NULL. */
static int v_attr_env_index_refract(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_attr_env_index_refract_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->index : NULL, "/tags/ATTR_EnvIndexRefract/fields/0") != 0) return -1;
    return 0;
}

/* TXTR_Default's fields, into v unless it is NULL. */
static int v_txtr_default(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_txtr_default_view *v) {
    uint32_t x_attindex = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u32(r, &x_attindex, "/tags/TXTR_Default/fields/0") != 0) return -1;
    if (v) v->attindex = x_attindex;
    return 0;
}

/* TXTR_RenderType's fields, into v unless it is NULL. */
static int v_txtr_render_type(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_txtr_render_type_view *v) {
    uint32_t x_rendertype = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u32(r, &x_rendertype, "/tags/TXTR_RenderType/fields/0") != 0) return -1;
    if (v) v->rendertype = (ob3d_txtr_render_type_flags)x_rendertype;
    return 0;
}

/* TXTR_Space's fields, into v unless it is NULL. */
static int v_txtr_space(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_txtr_space_view *v) {
    uint16_t x_size = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u16(r, &x_size, "/tags/TXTR_Space/fields/0") != 0) return -1;
    if (v) v->size = x_size;
    st->size = (uint32_t)x_size;
    return 0;
}

/* TXTR_BoundingBox's fields, into v unless it is NULL. */
static int v_txtr_bounding_box(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_txtr_bounding_box_view *v) {
    ob3d_floats_view x_low = {NULL, 0, 0};
    ob3d_floats_view x_high = {NULL, 0, 0};
    (void)s;
    (void)st;
    if (ob3d_rd_check_count(r, (uint64_t)st->size, 2u, "/tags/TXTR_BoundingBox/fields/0", "low") != 0) return -1;
    if (ob3d_vw_float_array(r, s->coorfloat, (uint32_t)((uint64_t)st->size), &x_low, "/tags/TXTR_BoundingBox/fields/0") != 0) return -1;
    if (v) v->low = x_low;
    if (ob3d_rd_check_count(r, (uint64_t)st->size, 2u, "/tags/TXTR_BoundingBox/fields/1", "high") != 0) return -1;
    if (ob3d_vw_float_array(r, s->coorfloat, (uint32_t)((uint64_t)st->size), &x_high, "/tags/TXTR_BoundingBox/fields/1") != 0) return -1;
    if (v) v->high = x_high;
    return 0;
}

/* TXTR_Center's fields, into v unless it is NULL. */
static int v_txtr_center(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_txtr_center_view *v) {
    ob3d_floats_view x_cen = {NULL, 0, 0};
    (void)s;
    (void)st;
    if (ob3d_rd_check_count(r, (uint64_t)st->size, 2u, "/tags/TXTR_Center/fields/0", "cen") != 0) return -1;
    if (ob3d_vw_float_array(r, s->coorfloat, (uint32_t)((uint64_t)st->size), &x_cen, "/tags/TXTR_Center/fields/0") != 0) return -1;
    if (v) v->cen = x_cen;
    return 0;
}

/* TXTR_BitMap's fields, into v unless it is NULL. */
static int v_txtr_bit_map(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_txtr_bit_map_view *v) {
    uint16_t l_namelen = 0;
    ob3d_text x_name = {0, NULL};
    uint16_t x_channel = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_u16(r, &l_namelen, "/tags/TXTR_BitMap/fields/0") != 0) return -1;
    if (ob3d_vw_text(r, (uint32_t)((uint64_t)l_namelen), &x_name, "/tags/TXTR_BitMap/fields/1") != 0) return -1;
    if (v) v->name = x_name;
    if (ob3d_rd_u16(r, &x_channel, "/tags/TXTR_BitMap/fields/2") != 0) return -1;
    if (v) v->channel = x_channel;
    return 0;
}

/* TXTR_Checker's fields, into v unless it is NULL. */
static int v_txtr_checker(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_txtr_checker_view *v) {
    ob3d_floats_view x_scale = {NULL, 0, 0};
    (void)s;
    (void)st;
    if (ob3d_rd_check_count(r, (uint64_t)st->size, 2u, "/tags/TXTR_Checker/fields/0", "scale") != 0) return -1;
    if (ob3d_vw_float_array(r, s->coorfloat, (uint32_t)((uint64_t)st->size), &x_scale, "/tags/TXTR_Checker/fields/0") != 0) return -1;
    if (v) v->scale = x_scale;
    {
        ob3d_array_view a = {NULL, 0};
        uint32_t k;
        if (ob3d_vw_array(r, 2u, 4u, &a, "/tags/TXTR_Checker/fields/1") != 0) return -1;
        if (v)
            for (k = 0; k < 2u; k++) v->att[k] = ob3d_array_u32(&a, k);
    }
    return 0;
}

/* TXTR_Gradient's fields, into v unless it is NULL. */
static int v_txtr_gradient(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_txtr_gradient_view *v) {
    ob3d_array_view x_att = {NULL, 0};
    (void)s;
    (void)st;
    if (ob3d_rd_check_count(r, (uint64_t)st->size * 2, 4u, "/tags/TXTR_Gradient/fields/0", "att") != 0) return -1;
    if (ob3d_vw_array(r, (uint32_t)((uint64_t)st->size * 2), 4u, &x_att, "/tags/TXTR_Gradient/fields/0") != 0) return -1;
    if (v) v->att = x_att;
    return 0;
}

/* TXTR_Brick's fields, into v unless it is NULL. */
static int v_txtr_brick(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_txtr_brick_view *v) {
    ob3d_floats_view x_scale = {NULL, 0, 0};
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->coorfloat, 1, v ? &v->mortscale : NULL, "/tags/TXTR_Brick/fields/0") != 0) return -1;
    if (ob3d_rd_check_count(r, (uint64_t)st->size, 2u, "/tags/TXTR_Brick/fields/1", "scale") != 0) return -1;
    if (ob3d_vw_float_array(r, s->coorfloat, (uint32_t)((uint64_t)st->size), &x_scale, "/tags/TXTR_Brick/fields/1") != 0) return -1;
    if (v) v->scale = x_scale;
    {
        ob3d_array_view a = {NULL, 0};
        uint32_t k;
        if (ob3d_vw_array(r, 2u, 4u, &a, "/tags/TXTR_Brick/fields/2") != 0) return -1;
        if (v)
            for (k = 0; k < 2u; k++) v->attindex[k] = ob3d_array_u32(&a, k);
    }
    return 0;
}

/* TXTR_Wood's fields, into v unless it is NULL. */
static int v_txtr_wood(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_txtr_wood_view *v) {
    uint32_t x_lightcolour = 0;
    uint32_t x_darkcolour = 0;
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->ringscale : NULL, "/tags/TXTR_Wood/fields/0") != 0) return -1;
    if (ob3d_rd_u32(r, &x_lightcolour, "/tags/TXTR_Wood/fields/1") != 0) return -1;
    if (v) v->lightcolour = x_lightcolour;
    if (ob3d_rd_u32(r, &x_darkcolour, "/tags/TXTR_Wood/fields/2") != 0) return -1;
    if (v) v->darkcolour = x_darkcolour;
    return 0;
}

/* TXTR_Wave's fields, into v unless it is NULL. */
static int v_txtr_wave(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_txtr_wave_view *v) {
    int16_t x_displacement = 0;
    (void)s;
    (void)st;
    if (ob3d_rd_i16(r, &x_displacement, "/tags/TXTR_Wave/fields/0") != 0) return -1;
    if (v) v->displacement = x_displacement;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->phase : NULL, "/tags/TXTR_Wave/fields/1") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->amplitude : NULL, "/tags/TXTR_Wave/fields/2") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->wavelength : NULL, "/tags/TXTR_Wave/fields/3") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->damping : NULL, "/tags/TXTR_Wave/fields/4") != 0) return -1;
    return 0;
}

/* TXTR_BumpMap's fields, into v unless it is NULL. */
static int v_txtr_bump_map(ob3d_reader *r, const ob3d_settings *s, rec_state *st, struct ob3d_txtr_bump_map_view *v) {
    (void)s;
    (void)st;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->minheight : NULL, "/tags/TXTR_BumpMap/fields/0") != 0) return -1;
    if (ob3d_vw_floats(r, s->float_, 1, v ? &v->maxheight : NULL, "/tags/TXTR_BumpMap/fields/1") != 0) return -1;
    return 0;
}

/* A reader over the checked bytes of a view, from at. */
static void view_reader(const ob3d_view *v, const uint8_t *at, ob3d_reader *r, ob3d_error *err) {
    r->buf = v->buf;
    r->pos = (size_t)(at - v->buf);
    r->end = r->limit = v->len;
    r->arena = NULL;
    r->err = err;
    r->starved = 0;
}

/* One tag's fields after its value, into its member of t->u unless t is
 * NULL: 0, -1 on an error, 1 for a value the schema does not define. */
static int v_tag_body(ob3d_reader *r, const ob3d_settings *s, rec_state *st, uint32_t id, ob3d_tag_view *t) {
    switch (id) {
    case OB3D_TAG_OB3D_NAME:
        if (t == NULL) return v_ob3d_name(r, s, st, NULL);
        memset(&t->u.ob3d_name, 0, sizeof t->u.ob3d_name);
        return v_ob3d_name(r, s, st, &t->u.ob3d_name);
    case OB3D_TAG_OB3D_PARENT:
        if (t == NULL) return v_ob3d_parent(r, s, st, NULL);
        memset(&t->u.ob3d_parent, 0, sizeof t->u.ob3d_parent);
        return v_ob3d_parent(r, s, st, &t->u.ob3d_parent);
    case OB3D_TAG_OB3D_CLONE:
        if (t == NULL) return v_ob3d_clone(r, s, st, NULL);
        memset(&t->u.ob3d_clone, 0, sizeof t->u.ob3d_clone);
        return v_ob3d_clone(r, s, st, &t->u.ob3d_clone);
    case OB3D_TAG_OB3D_REL_SURF:
        if (t == NULL) return v_ob3d_rel_surf(r, s, st, NULL);
        memset(&t->u.ob3d_rel_surf, 0, sizeof t->u.ob3d_rel_surf);
        return v_ob3d_rel_surf(r, s, st, &t->u.ob3d_rel_surf);
    case OB3D_TAG_OB3D_TIME_STAMP:
        if (t == NULL) return v_ob3d_time_stamp(r, s, st, NULL);
        memset(&t->u.ob3d_time_stamp, 0, sizeof t->u.ob3d_time_stamp);
        return v_ob3d_time_stamp(r, s, st, &t->u.ob3d_time_stamp);
    case OB3D_TAG_OB3D_CYCLE:
        if (t == NULL) return v_ob3d_cycle(r, s, st, NULL);
        memset(&t->u.ob3d_cycle, 0, sizeof t->u.ob3d_cycle);
        return v_ob3d_cycle(r, s, st, &t->u.ob3d_cycle);
    case OB3D_TAG_OB3D_INTERPOLATION:
        if (t == NULL) return v_ob3d_interpolation(r, s, st, NULL);
        memset(&t->u.ob3d_interpolation, 0, sizeof t->u.ob3d_interpolation);
        return v_ob3d_interpolation(r, s, st, &t->u.ob3d_interpolation);
    case OB3D_TAG_OB3D_TEXTURE:
        if (t == NULL) return v_ob3d_texture(r, s, st, NULL);
        memset(&t->u.ob3d_texture, 0, sizeof t->u.ob3d_texture);
        return v_ob3d_texture(r, s, st, &t->u.ob3d_texture);
    case OB3D_TAG_OB3D_SCRIPT:
        if (t == NULL) return v_ob3d_script(r, s, st, NULL);
        memset(&t->u.ob3d_script, 0, sizeof t->u.ob3d_script);
        return v_ob3d_script(r, s, st, &t->u.ob3d_script);
    case OB3D_TAG_VERT_POSITION:
        if (t == NULL) return v_vert_position(r, s, st, NULL);
        memset(&t->u.vert_position, 0, sizeof t->u.vert_position);
        return v_vert_position(r, s, st, &t->u.vert_position);
    case OB3D_TAG_VERT_VELOCITY:
        if (t == NULL) return v_vert_velocity(r, s, st, NULL);
        memset(&t->u.vert_velocity, 0, sizeof t->u.vert_velocity);
        return v_vert_velocity(r, s, st, &t->u.vert_velocity);
    case OB3D_TAG_SPLN_BASIS:
        if (t == NULL) return v_spln_basis(r, s, st, NULL);
        memset(&t->u.spln_basis, 0, sizeof t->u.spln_basis);
        return v_spln_basis(r, s, st, &t->u.spln_basis);
    case OB3D_TAG_SPLN_NURB_ORDER:
        if (t == NULL) return v_spln_nurb_order(r, s, st, NULL);
        memset(&t->u.spln_nurb_order, 0, sizeof t->u.spln_nurb_order);
        return v_spln_nurb_order(r, s, st, &t->u.spln_nurb_order);
    case OB3D_TAG_SPLN_TRIM_SURF:
        if (t == NULL) return v_spln_trim_surf(r, s, st, NULL);
        memset(&t->u.spln_trim_surf, 0, sizeof t->u.spln_trim_surf);
        return v_spln_trim_surf(r, s, st, &t->u.spln_trim_surf);
    case OB3D_TAG_SPLN_NURB_KNOTS:
        if (t == NULL) return v_spln_nurb_knots(r, s, st, NULL);
        memset(&t->u.spln_nurb_knots, 0, sizeof t->u.spln_nurb_knots);
        return v_spln_nurb_knots(r, s, st, &t->u.spln_nurb_knots);
    case OB3D_TAG_SPLN_NURB_WEIGHTS:
        if (t == NULL) return v_spln_nurb_weights(r, s, st, NULL);
        memset(&t->u.spln_nurb_weights, 0, sizeof t->u.spln_nurb_weights);
        return v_spln_nurb_weights(r, s, st, &t->u.spln_nurb_weights);
    case OB3D_TAG_PRIM_POINTS:
        if (t == NULL) return v_prim_points(r, s, st, NULL);
        memset(&t->u.prim_points, 0, sizeof t->u.prim_points);
        return v_prim_points(r, s, st, &t->u.prim_points);
    case OB3D_TAG_PRIM_POLY_SMOOTHING:
        if (t == NULL) return v_prim_poly_smoothing(r, s, st, NULL);
        memset(&t->u.prim_poly_smoothing, 0, sizeof t->u.prim_poly_smoothing);
        return v_prim_poly_smoothing(r, s, st, &t->u.prim_poly_smoothing);
    case OB3D_TAG_PRIM_SURF_BASIS:
        if (t == NULL) return v_prim_surf_basis(r, s, st, NULL);
        memset(&t->u.prim_surf_basis, 0, sizeof t->u.prim_surf_basis);
        return v_prim_surf_basis(r, s, st, &t->u.prim_surf_basis);
    case OB3D_TAG_PRIM_NURB_ORDER:
        if (t == NULL) return v_prim_nurb_order(r, s, st, NULL);
        memset(&t->u.prim_nurb_order, 0, sizeof t->u.prim_nurb_order);
        return v_prim_nurb_order(r, s, st, &t->u.prim_nurb_order);
    case OB3D_TAG_PRIM_CONTOURS:
        if (t == NULL) return v_prim_contours(r, s, st, NULL);
        memset(&t->u.prim_contours, 0, sizeof t->u.prim_contours);
        return v_prim_contours(r, s, st, &t->u.prim_contours);
    case OB3D_TAG_PRIM_NURB_KNOTS:
        if (t == NULL) return v_prim_nurb_knots(r, s, st, NULL);
        memset(&t->u.prim_nurb_knots, 0, sizeof t->u.prim_nurb_knots);
        return v_prim_nurb_knots(r, s, st, &t->u.prim_nurb_knots);
    case OB3D_TAG_PRIM_NURB_WEIGHTS:
        if (t == NULL) return v_prim_nurb_weights(r, s, st, NULL);
        memset(&t->u.prim_nurb_weights, 0, sizeof t->u.prim_nurb_weights);
        return v_prim_nurb_weights(r, s, st, &t->u.prim_nurb_weights);
    case OB3D_TAG_PRIM_TEXTURE_SPACE:
        if (t == NULL) return v_prim_texture_space(r, s, st, NULL);
        memset(&t->u.prim_texture_space, 0, sizeof t->u.prim_texture_space);
        return v_prim_texture_space(r, s, st, &t->u.prim_texture_space);
    case OB3D_TAG_PRIM_RECTANGULAR_SOLID:
        return 0;
    case OB3D_TAG_PRIM_ELLIPSOID:
        return 0;
    case OB3D_TAG_PRIM_PRISM:
        if (t == NULL) return v_prim_prism(r, s, st, NULL);
        memset(&t->u.prim_prism, 0, sizeof t->u.prim_prism);
        return v_prim_prism(r, s, st, &t->u.prim_prism);
    case OB3D_TAG_PRIM_SURFACE_REVOLUTION:
        if (t == NULL) return v_prim_surface_revolution(r, s, st, NULL);
        memset(&t->u.prim_surface_revolution, 0, sizeof t->u.prim_surface_revolution);
        return v_prim_surface_revolution(r, s, st, &t->u.prim_surface_revolution);
    case OB3D_TAG_PRIM_SEMI_INFINITE_SPACE:
        if (t == NULL) return v_prim_semi_infinite_space(r, s, st, NULL);
        memset(&t->u.prim_semi_infinite_space, 0, sizeof t->u.prim_semi_infinite_space);
        return v_prim_semi_infinite_space(r, s, st, &t->u.prim_semi_infinite_space);
    case OB3D_TAG_PRIM_RI_SPHERE:
        if (t == NULL) return v_prim_ri_sphere(r, s, st, NULL);
        memset(&t->u.prim_ri_sphere, 0, sizeof t->u.prim_ri_sphere);
        return v_prim_ri_sphere(r, s, st, &t->u.prim_ri_sphere);
    case OB3D_TAG_PRIM_RI_CONE:
        if (t == NULL) return v_prim_ri_cone(r, s, st, NULL);
        memset(&t->u.prim_ri_cone, 0, sizeof t->u.prim_ri_cone);
        return v_prim_ri_cone(r, s, st, &t->u.prim_ri_cone);
    case OB3D_TAG_PRIM_RI_DISK:
        if (t == NULL) return v_prim_ri_disk(r, s, st, NULL);
        memset(&t->u.prim_ri_disk, 0, sizeof t->u.prim_ri_disk);
        return v_prim_ri_disk(r, s, st, &t->u.prim_ri_disk);
    case OB3D_TAG_PRIM_RI_CYLINDER:
        if (t == NULL) return v_prim_ri_cylinder(r, s, st, NULL);
        memset(&t->u.prim_ri_cylinder, 0, sizeof t->u.prim_ri_cylinder);
        return v_prim_ri_cylinder(r, s, st, &t->u.prim_ri_cylinder);
    case OB3D_TAG_PRIM_HYPERBOLOID:
        if (t == NULL) return v_prim_hyperboloid(r, s, st, NULL);
        memset(&t->u.prim_hyperboloid, 0, sizeof t->u.prim_hyperboloid);
        return v_prim_hyperboloid(r, s, st, &t->u.prim_hyperboloid);
    case OB3D_TAG_PRIM_RI_PARABOLOID:
        if (t == NULL) return v_prim_ri_paraboloid(r, s, st, NULL);
        memset(&t->u.prim_ri_paraboloid, 0, sizeof t->u.prim_ri_paraboloid);
        return v_prim_ri_paraboloid(r, s, st, &t->u.prim_ri_paraboloid);
    case OB3D_TAG_PRIM_RI_TORUS:
        if (t == NULL) return v_prim_ri_torus(r, s, st, NULL);
        memset(&t->u.prim_ri_torus, 0, sizeof t->u.prim_ri_torus);
        return v_prim_ri_torus(r, s, st, &t->u.prim_ri_torus);
    case OB3D_TAG_HIER_TYPE:
        if (t == NULL) return v_hier_type(r, s, st, NULL);
        memset(&t->u.hier_type, 0, sizeof t->u.hier_type);
        return v_hier_type(r, s, st, &t->u.hier_type);
    case OB3D_TAG_HIER_CUSTOM_TYPE_NAME:
        if (t == NULL) return v_hier_custom_type_name(r, s, st, NULL);
        memset(&t->u.hier_custom_type_name, 0, sizeof t->u.hier_custom_type_name);
        return v_hier_custom_type_name(r, s, st, &t->u.hier_custom_type_name);
    case OB3D_TAG_HIER_HIER_STATUS:
        if (t == NULL) return v_hier_hier_status(r, s, st, NULL);
        memset(&t->u.hier_hier_status, 0, sizeof t->u.hier_hier_status);
        return v_hier_hier_status(r, s, st, &t->u.hier_hier_status);
    case OB3D_TAG_HIER_BOUNDING_BOX:
        if (t == NULL) return v_hier_bounding_box(r, s, st, NULL);
        memset(&t->u.hier_bounding_box, 0, sizeof t->u.hier_bounding_box);
        return v_hier_bounding_box(r, s, st, &t->u.hier_bounding_box);
    case OB3D_TAG_HIER_LAMP_TYPE:
        if (t == NULL) return v_hier_lamp_type(r, s, st, NULL);
        memset(&t->u.hier_lamp_type, 0, sizeof t->u.hier_lamp_type);
        return v_hier_lamp_type(r, s, st, &t->u.hier_lamp_type);
    case OB3D_TAG_HIER_SIZE:
        if (t == NULL) return v_hier_size(r, s, st, NULL);
        memset(&t->u.hier_size, 0, sizeof t->u.hier_size);
        return v_hier_size(r, s, st, &t->u.hier_size);
    case OB3D_TAG_HIER_SHEAR:
        if (t == NULL) return v_hier_shear(r, s, st, NULL);
        memset(&t->u.hier_shear, 0, sizeof t->u.hier_shear);
        return v_hier_shear(r, s, st, &t->u.hier_shear);
    case OB3D_TAG_HIER_LOCAL_ORIGIN:
        if (t == NULL) return v_hier_local_origin(r, s, st, NULL);
        memset(&t->u.hier_local_origin, 0, sizeof t->u.hier_local_origin);
        return v_hier_local_origin(r, s, st, &t->u.hier_local_origin);
    case OB3D_TAG_HIER_VELOCITY:
        if (t == NULL) return v_hier_velocity(r, s, st, NULL);
        memset(&t->u.hier_velocity, 0, sizeof t->u.hier_velocity);
        return v_hier_velocity(r, s, st, &t->u.hier_velocity);
    case OB3D_TAG_HIER_AXES:
        if (t == NULL) return v_hier_axes(r, s, st, NULL);
        memset(&t->u.hier_axes, 0, sizeof t->u.hier_axes);
        return v_hier_axes(r, s, st, &t->u.hier_axes);
    case OB3D_TAG_HIER_YPR_ANGLES:
        if (t == NULL) return v_hier_ypr_angles(r, s, st, NULL);
        memset(&t->u.hier_ypr_angles, 0, sizeof t->u.hier_ypr_angles);
        return v_hier_ypr_angles(r, s, st, &t->u.hier_ypr_angles);
    case OB3D_TAG_HIER_XYZ_ANGLES:
        if (t == NULL) return v_hier_xyz_angles(r, s, st, NULL);
        memset(&t->u.hier_xyz_angles, 0, sizeof t->u.hier_xyz_angles);
        return v_hier_xyz_angles(r, s, st, &t->u.hier_xyz_angles);
    case OB3D_TAG_HIER_TRANSLATE:
        if (t == NULL) return v_hier_translate(r, s, st, NULL);
        memset(&t->u.hier_translate, 0, sizeof t->u.hier_translate);
        return v_hier_translate(r, s, st, &t->u.hier_translate);
    case OB3D_TAG_HIER_REL_YPR_ANGLES:
        if (t == NULL) return v_hier_rel_ypr_angles(r, s, st, NULL);
        memset(&t->u.hier_rel_ypr_angles, 0, sizeof t->u.hier_rel_ypr_angles);
        return v_hier_rel_ypr_angles(r, s, st, &t->u.hier_rel_ypr_angles);
    case OB3D_TAG_HIER_REL_XYZ_ANGLES:
        if (t == NULL) return v_hier_rel_xyz_angles(r, s, st, NULL);
        memset(&t->u.hier_rel_xyz_angles, 0, sizeof t->u.hier_rel_xyz_angles);
        return v_hier_rel_xyz_angles(r, s, st, &t->u.hier_rel_xyz_angles);
    case OB3D_TAG_OBSV_OBSERVER_HIERARCHY:
        if (t == NULL) return v_obsv_observer_hierarchy(r, s, st, NULL);
        memset(&t->u.obsv_observer_hierarchy, 0, sizeof t->u.obsv_observer_hierarchy);
        return v_obsv_observer_hierarchy(r, s, st, &t->u.obsv_observer_hierarchy);
    case OB3D_TAG_OBSV_TARGET_HIERARCHY:
        if (t == NULL) return v_obsv_target_hierarchy(r, s, st, NULL);
        memset(&t->u.obsv_target_hierarchy, 0, sizeof t->u.obsv_target_hierarchy);
        return v_obsv_target_hierarchy(r, s, st, &t->u.obsv_target_hierarchy);
    case OB3D_TAG_OBSV_OBSERVER:
        if (t == NULL) return v_obsv_observer(r, s, st, NULL);
        memset(&t->u.obsv_observer, 0, sizeof t->u.obsv_observer);
        return v_obsv_observer(r, s, st, &t->u.obsv_observer);
    case OB3D_TAG_OBSV_TARGET:
        if (t == NULL) return v_obsv_target(r, s, st, NULL);
        memset(&t->u.obsv_target, 0, sizeof t->u.obsv_target);
        return v_obsv_target(r, s, st, &t->u.obsv_target);
    case OB3D_TAG_OBSV_DISTANCE:
        if (t == NULL) return v_obsv_distance(r, s, st, NULL);
        memset(&t->u.obsv_distance, 0, sizeof t->u.obsv_distance);
        return v_obsv_distance(r, s, st, &t->u.obsv_distance);
    case OB3D_TAG_OBSV_ORIENTATION:
        if (t == NULL) return v_obsv_orientation(r, s, st, NULL);
        memset(&t->u.obsv_orientation, 0, sizeof t->u.obsv_orientation);
        return v_obsv_orientation(r, s, st, &t->u.obsv_orientation);
    case OB3D_TAG_OBSV_TILT:
        if (t == NULL) return v_obsv_tilt(r, s, st, NULL);
        memset(&t->u.obsv_tilt, 0, sizeof t->u.obsv_tilt);
        return v_obsv_tilt(r, s, st, &t->u.obsv_tilt);
    case OB3D_TAG_OBSV_FIELD_OF_VIEW:
        if (t == NULL) return v_obsv_field_of_view(r, s, st, NULL);
        memset(&t->u.obsv_field_of_view, 0, sizeof t->u.obsv_field_of_view);
        return v_obsv_field_of_view(r, s, st, &t->u.obsv_field_of_view);
    case OB3D_TAG_OBSV_RECORDING_MEDIUM:
        if (t == NULL) return v_obsv_recording_medium(r, s, st, NULL);
        memset(&t->u.obsv_recording_medium, 0, sizeof t->u.obsv_recording_medium);
        return v_obsv_recording_medium(r, s, st, &t->u.obsv_recording_medium);
    case OB3D_TAG_OBSV_FOCAL_LENGTH:
        if (t == NULL) return v_obsv_focal_length(r, s, st, NULL);
        memset(&t->u.obsv_focal_length, 0, sizeof t->u.obsv_focal_length);
        return v_obsv_focal_length(r, s, st, &t->u.obsv_focal_length);
    case OB3D_TAG_OBSV_APERTURE:
        if (t == NULL) return v_obsv_aperture(r, s, st, NULL);
        memset(&t->u.obsv_aperture, 0, sizeof t->u.obsv_aperture);
        return v_obsv_aperture(r, s, st, &t->u.obsv_aperture);
    case OB3D_TAG_OBSV_STOP_NUMBER:
        if (t == NULL) return v_obsv_stop_number(r, s, st, NULL);
        memset(&t->u.obsv_stop_number, 0, sizeof t->u.obsv_stop_number);
        return v_obsv_stop_number(r, s, st, &t->u.obsv_stop_number);
    case OB3D_TAG_OBSV_SHUTTER_SPEED:
        if (t == NULL) return v_obsv_shutter_speed(r, s, st, NULL);
        memset(&t->u.obsv_shutter_speed, 0, sizeof t->u.obsv_shutter_speed);
        return v_obsv_shutter_speed(r, s, st, &t->u.obsv_shutter_speed);
    case OB3D_TAG_OBSV_SEPARATION:
        if (t == NULL) return v_obsv_separation(r, s, st, NULL);
        memset(&t->u.obsv_separation, 0, sizeof t->u.obsv_separation);
        return v_obsv_separation(r, s, st, &t->u.obsv_separation);
    case OB3D_TAG_DISP_WINDOW_PARMS:
        if (t == NULL) return v_disp_window_parms(r, s, st, NULL);
        memset(&t->u.disp_window_parms, 0, sizeof t->u.disp_window_parms);
        return v_disp_window_parms(r, s, st, &t->u.disp_window_parms);
    case OB3D_TAG_DISP_VIEW_STATUS:
        if (t == NULL) return v_disp_view_status(r, s, st, NULL);
        memset(&t->u.disp_view_status, 0, sizeof t->u.disp_view_status);
        return v_disp_view_status(r, s, st, &t->u.disp_view_status);
    case OB3D_TAG_DISP_FRAME_RATE:
        if (t == NULL) return v_disp_frame_rate(r, s, st, NULL);
        memset(&t->u.disp_frame_rate, 0, sizeof t->u.disp_frame_rate);
        return v_disp_frame_rate(r, s, st, &t->u.disp_frame_rate);
    case OB3D_TAG_BACK_GROUND_TEXTURE:
        if (t == NULL) return v_back_ground_texture(r, s, st, NULL);
        memset(&t->u.back_ground_texture, 0, sizeof t->u.back_ground_texture);
        return v_back_ground_texture(r, s, st, &t->u.back_ground_texture);
    case OB3D_TAG_BACK_SKY_TEXTURE:
        if (t == NULL) return v_back_sky_texture(r, s, st, NULL);
        memset(&t->u.back_sky_texture, 0, sizeof t->u.back_sky_texture);
        return v_back_sky_texture(r, s, st, &t->u.back_sky_texture);
    case OB3D_TAG_BACK_ENVIRO_TEXTURE:
        if (t == NULL) return v_back_enviro_texture(r, s, st, NULL);
        memset(&t->u.back_enviro_texture, 0, sizeof t->u.back_enviro_texture);
        return v_back_enviro_texture(r, s, st, &t->u.back_enviro_texture);
    case OB3D_TAG_ATTR_COLOUR_SIZE:
        if (t == NULL) return v_attr_colour_size(r, s, st, NULL);
        memset(&t->u.attr_colour_size, 0, sizeof t->u.attr_colour_size);
        return v_attr_colour_size(r, s, st, &t->u.attr_colour_size);
    case OB3D_TAG_ATTR_DIFFUSE:
        if (t == NULL) return v_attr_diffuse(r, s, st, NULL);
        memset(&t->u.attr_diffuse, 0, sizeof t->u.attr_diffuse);
        return v_attr_diffuse(r, s, st, &t->u.attr_diffuse);
    case OB3D_TAG_ATTR_REFLECT:
        if (t == NULL) return v_attr_reflect(r, s, st, NULL);
        memset(&t->u.attr_reflect, 0, sizeof t->u.attr_reflect);
        return v_attr_reflect(r, s, st, &t->u.attr_reflect);
    case OB3D_TAG_ATTR_TRANSMIT:
        if (t == NULL) return v_attr_transmit(r, s, st, NULL);
        memset(&t->u.attr_transmit, 0, sizeof t->u.attr_transmit);
        return v_attr_transmit(r, s, st, &t->u.attr_transmit);
    case OB3D_TAG_ATTR_AMBIENT:
        if (t == NULL) return v_attr_ambient(r, s, st, NULL);
        memset(&t->u.attr_ambient, 0, sizeof t->u.attr_ambient);
        return v_attr_ambient(r, s, st, &t->u.attr_ambient);
    case OB3D_TAG_ATTR_ILLUMIN:
        if (t == NULL) return v_attr_illumin(r, s, st, NULL);
        memset(&t->u.attr_illumin, 0, sizeof t->u.attr_illumin);
        return v_attr_illumin(r, s, st, &t->u.attr_illumin);
    case OB3D_TAG_ATTR_OPACITY:
        if (t == NULL) return v_attr_opacity(r, s, st, NULL);
        memset(&t->u.attr_opacity, 0, sizeof t->u.attr_opacity);
        return v_attr_opacity(r, s, st, &t->u.attr_opacity);
    case OB3D_TAG_ATTR_INDEX_REFRACT:
        if (t == NULL) return v_attr_index_refract(r, s, st, NULL);
        memset(&t->u.attr_index_refract, 0, sizeof t->u.attr_index_refract);
        return v_attr_index_refract(r, s, st, &t->u.attr_index_refract);
    case OB3D_TAG_ATTR_SPEC_HIGH_LIGHT:
        if (t == NULL) return v_attr_spec_high_light(r, s, st, NULL);
        memset(&t->u.attr_spec_high_light, 0, sizeof t->u.attr_spec_high_light);
        return v_attr_spec_high_light(r, s, st, &t->u.attr_spec_high_light);
    case OB3D_TAG_ATTR_PHONG_HIGH_LIGHT:
        if (t == NULL) return v_attr_phong_high_light(r, s, st, NULL);
        memset(&t->u.attr_phong_high_light, 0, sizeof t->u.attr_phong_high_light);
        return v_attr_phong_high_light(r, s, st, &t->u.attr_phong_high_light);
    case OB3D_TAG_ATTR_HIGHLIGHT_COLOUR:
        if (t == NULL) return v_attr_highlight_colour(r, s, st, NULL);
        memset(&t->u.attr_highlight_colour, 0, sizeof t->u.attr_highlight_colour);
        return v_attr_highlight_colour(r, s, st, &t->u.attr_highlight_colour);
    case OB3D_TAG_ATTR_LIGHT_INTENSITY:
        if (t == NULL) return v_attr_light_intensity(r, s, st, NULL);
        memset(&t->u.attr_light_intensity, 0, sizeof t->u.attr_light_intensity);
        return v_attr_light_intensity(r, s, st, &t->u.attr_light_intensity);
    case OB3D_TAG_ATTR_LIGHT_DIRECTION:
        if (t == NULL) return v_attr_light_direction(r, s, st, NULL);
        memset(&t->u.attr_light_direction, 0, sizeof t->u.attr_light_direction);
        return v_attr_light_direction(r, s, st, &t->u.attr_light_direction);
    case OB3D_TAG_ATTR_CONE_LIGHT:
        if (t == NULL) return v_attr_cone_light(r, s, st, NULL);
        memset(&t->u.attr_cone_light, 0, sizeof t->u.attr_cone_light);
        return v_attr_cone_light(r, s, st, &t->u.attr_cone_light);
    case OB3D_TAG_ATTR_AREA_LIGHT:
        if (t == NULL) return v_attr_area_light(r, s, st, NULL);
        memset(&t->u.attr_area_light, 0, sizeof t->u.attr_area_light);
        return v_attr_area_light(r, s, st, &t->u.attr_area_light);
    case OB3D_TAG_ATTR_FOG:
        if (t == NULL) return v_attr_fog(r, s, st, NULL);
        memset(&t->u.attr_fog, 0, sizeof t->u.attr_fog);
        return v_attr_fog(r, s, st, &t->u.attr_fog);
    case OB3D_TAG_ATTR_DEPTH_CUE:
        if (t == NULL) return v_attr_depth_cue(r, s, st, NULL);
        memset(&t->u.attr_depth_cue, 0, sizeof t->u.attr_depth_cue);
        return v_attr_depth_cue(r, s, st, &t->u.attr_depth_cue);
    case OB3D_TAG_ATTR_ENVIRON_ILLUMIN:
        if (t == NULL) return v_attr_environ_illumin(r, s, st, NULL);
        memset(&t->u.attr_environ_illumin, 0, sizeof t->u.attr_environ_illumin);
        return v_attr_environ_illumin(r, s, st, &t->u.attr_environ_illumin);
    case OB3D_TAG_ATTR_ENV_INDEX_REFRACT:
        if (t == NULL) return v_attr_env_index_refract(r, s, st, NULL);
        memset(&t->u.attr_env_index_refract, 0, sizeof t->u.attr_env_index_refract);
        return v_attr_env_index_refract(r, s, st, &t->u.attr_env_index_refract);
    case OB3D_TAG_TXTR_DEFAULT:
        if (t == NULL) return v_txtr_default(r, s, st, NULL);
        memset(&t->u.txtr_default, 0, sizeof t->u.txtr_default);
        return v_txtr_default(r, s, st, &t->u.txtr_default);
    case OB3D_TAG_TXTR_RENDER_TYPE:
        if (t == NULL) return v_txtr_render_type(r, s, st, NULL);
        memset(&t->u.txtr_render_type, 0, sizeof t->u.txtr_render_type);
        return v_txtr_render_type(r, s, st, &t->u.txtr_render_type);
    case OB3D_TAG_TXTR_SPACE:
        if (t == NULL) return v_txtr_space(r, s, st, NULL);
        memset(&t->u.txtr_space, 0, sizeof t->u.txtr_space);
        return v_txtr_space(r, s, st, &t->u.txtr_space);
    case OB3D_TAG_TXTR_BOUNDING_BOX:
        if (t == NULL) return v_txtr_bounding_box(r, s, st, NULL);
        memset(&t->u.txtr_bounding_box, 0, sizeof t->u.txtr_bounding_box);
        return v_txtr_bounding_box(r, s, st, &t->u.txtr_bounding_box);
    case OB3D_TAG_TXTR_CENTER:
        if (t == NULL) return v_txtr_center(r, s, st, NULL);
        memset(&t->u.txtr_center, 0, sizeof t->u.txtr_center);
        return v_txtr_center(r, s, st, &t->u.txtr_center);
    case OB3D_TAG_TXTR_BIT_MAP:
        if (t == NULL) return v_txtr_bit_map(r, s, st, NULL);
        memset(&t->u.txtr_bit_map, 0, sizeof t->u.txtr_bit_map);
        return v_txtr_bit_map(r, s, st, &t->u.txtr_bit_map);
    case OB3D_TAG_TXTR_CHECKER:
        if (t == NULL) return v_txtr_checker(r, s, st, NULL);
        memset(&t->u.txtr_checker, 0, sizeof t->u.txtr_checker);
        return v_txtr_checker(r, s, st, &t->u.txtr_checker);
    case OB3D_TAG_TXTR_GRADIENT:
        if (t == NULL) return v_txtr_gradient(r, s, st, NULL);
        memset(&t->u.txtr_gradient, 0, sizeof t->u.txtr_gradient);
        return v_txtr_gradient(r, s, st, &t->u.txtr_gradient);
    case OB3D_TAG_TXTR_BRICK:
        if (t == NULL) return v_txtr_brick(r, s, st, NULL);
        memset(&t->u.txtr_brick, 0, sizeof t->u.txtr_brick);
        return v_txtr_brick(r, s, st, &t->u.txtr_brick);
    case OB3D_TAG_TXTR_WOOD:
        if (t == NULL) return v_txtr_wood(r, s, st, NULL);
        memset(&t->u.txtr_wood, 0, sizeof t->u.txtr_wood);
        return v_txtr_wood(r, s, st, &t->u.txtr_wood);
    case OB3D_TAG_TXTR_WAVE:
        if (t == NULL) return v_txtr_wave(r, s, st, NULL);
        memset(&t->u.txtr_wave, 0, sizeof t->u.txtr_wave);
        return v_txtr_wave(r, s, st, &t->u.txtr_wave);
    case OB3D_TAG_TXTR_BUMP_MAP:
        if (t == NULL) return v_txtr_bump_map(r, s, st, NULL);
        memset(&t->u.txtr_bump_map, 0, sizeof t->u.txtr_bump_map);
        return v_txtr_bump_map(r, s, st, &t->u.txtr_bump_map);
    default:
        (void)r;
        (void)s;
        (void)st;
        (void)t;
        return 1;
    }
}

static int v_tags(ob3d_reader *r, const ob3d_settings *s, rec_state *st, uint32_t i, ob3d_tags_view *out,
                  const char *path, unsigned count_size) {
    uint32_t n = 0, k;
    if (ob3d_rd_count(r, count_size, &n, path) != 0) return -1;
    if (ob3d_rd_check_count(r, n, 4u, path, "numtags") != 0) return -1;
    if (out != NULL) {
        out->count = n;
        out->at = r->buf + r->pos;
        out->state = *st;
        out->cursor = NULL;
        out->record = 0;
    }
    for (k = 0; k < n; k++) {
        size_t pos = r->pos;
        uint32_t value = 0;
        int rc;
        if (ob3d_rd_u32(r, &value, path) != 0) return -1;
        rc = v_tag_body(r, s, st, value, NULL);
        if (rc > 0) return ob3d_m_tag_unknown(r->err, pos, path, value, i);
        if (rc != 0) return -1;
    }
    return 0;
}

int ob3d_view_tag(const ob3d_view *v, ob3d_tags_view *tags, ob3d_tag_view *out) {
    ob3d_reader r;
    ob3d_error err;
    if (tags->count == 0) return 0;
    out->id = ob3d_get_be32(tags->at);
    out->body = tags->at + 4;
    out->state = tags->state;
    view_reader(v, out->body, &r, &err);
    (void)v_tag_body(&r, &v->settings, &tags->state, out->id, out);
    tags->at = v->buf + r.pos;
    tags->count--;
    /* the record's last tag: where its cursor's next record starts, unless that is known or gone by */
    if (tags->count == 0 && tags->cursor != NULL && tags->cursor->at == NULL && tags->cursor->index == tags->record)
        tags->cursor->at = tags->at;
    return 1;
}

/* The end of tags not all visited (a record's, when its tags end it): skipped over. */
static const uint8_t *skip_tags(const ob3d_view *v, const ob3d_tags_view *tags) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = tags->state;
    uint32_t k;
    view_reader(v, tags->at, &r, &err);
    for (k = 0; k < tags->count; k++) {
        uint32_t id = ob3d_get_be32(r.buf + r.pos);
        r.pos += 4;
        (void)v_tag_body(&r, &v->settings, &st, id, NULL);
    }
    return r.buf + r.pos;
}

int ob3d_view_ob3d_name(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_ob3d_name_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OB3D_NAME) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_ob3d_name(&r, &v->settings, &st, out);
}

int ob3d_view_ob3d_parent(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_ob3d_parent_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OB3D_PARENT) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_ob3d_parent(&r, &v->settings, &st, out);
}

int ob3d_view_ob3d_clone(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_ob3d_clone_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OB3D_CLONE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_ob3d_clone(&r, &v->settings, &st, out);
}

int ob3d_view_ob3d_rel_surf(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_ob3d_rel_surf_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OB3D_REL_SURF) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_ob3d_rel_surf(&r, &v->settings, &st, out);
}

int ob3d_view_ob3d_time_stamp(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_ob3d_time_stamp_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OB3D_TIME_STAMP) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_ob3d_time_stamp(&r, &v->settings, &st, out);
}

int ob3d_view_ob3d_cycle(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_ob3d_cycle_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OB3D_CYCLE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_ob3d_cycle(&r, &v->settings, &st, out);
}

int ob3d_view_ob3d_interpolation(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_ob3d_interpolation_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OB3D_INTERPOLATION) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_ob3d_interpolation(&r, &v->settings, &st, out);
}

int ob3d_view_ob3d_texture(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_ob3d_texture_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OB3D_TEXTURE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_ob3d_texture(&r, &v->settings, &st, out);
}

int ob3d_view_ob3d_script(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_ob3d_script_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OB3D_SCRIPT) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_ob3d_script(&r, &v->settings, &st, out);
}

int ob3d_view_vert_position(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_vert_position_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_VERT_POSITION) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_vert_position(&r, &v->settings, &st, out);
}

int ob3d_view_vert_velocity(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_vert_velocity_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_VERT_VELOCITY) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_vert_velocity(&r, &v->settings, &st, out);
}

int ob3d_view_spln_basis(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_spln_basis_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_SPLN_BASIS) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_spln_basis(&r, &v->settings, &st, out);
}

int ob3d_view_spln_nurb_order(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_spln_nurb_order_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_SPLN_NURB_ORDER) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_spln_nurb_order(&r, &v->settings, &st, out);
}

int ob3d_view_spln_trim_surf(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_spln_trim_surf_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_SPLN_TRIM_SURF) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_spln_trim_surf(&r, &v->settings, &st, out);
}

int ob3d_view_spln_nurb_knots(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_spln_nurb_knots_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_SPLN_NURB_KNOTS) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_spln_nurb_knots(&r, &v->settings, &st, out);
}

int ob3d_view_spln_nurb_weights(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_spln_nurb_weights_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_SPLN_NURB_WEIGHTS) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_spln_nurb_weights(&r, &v->settings, &st, out);
}

int ob3d_view_prim_points(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_points_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_PRIM_POINTS) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_prim_points(&r, &v->settings, &st, out);
}

int ob3d_view_prim_poly_smoothing(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_poly_smoothing_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_PRIM_POLY_SMOOTHING) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_prim_poly_smoothing(&r, &v->settings, &st, out);
}

int ob3d_view_prim_surf_basis(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_surf_basis_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_PRIM_SURF_BASIS) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_prim_surf_basis(&r, &v->settings, &st, out);
}

int ob3d_view_prim_nurb_order(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_nurb_order_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_PRIM_NURB_ORDER) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_prim_nurb_order(&r, &v->settings, &st, out);
}

int ob3d_view_prim_contours(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_contours_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_PRIM_CONTOURS) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_prim_contours(&r, &v->settings, &st, out);
}

int ob3d_view_prim_nurb_knots(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_nurb_knots_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_PRIM_NURB_KNOTS) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_prim_nurb_knots(&r, &v->settings, &st, out);
}

int ob3d_view_prim_nurb_weights(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_nurb_weights_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_PRIM_NURB_WEIGHTS) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_prim_nurb_weights(&r, &v->settings, &st, out);
}

int ob3d_view_prim_texture_space(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_texture_space_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_PRIM_TEXTURE_SPACE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_prim_texture_space(&r, &v->settings, &st, out);
}

int ob3d_view_prim_prism(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_prism_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_PRIM_PRISM) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_prim_prism(&r, &v->settings, &st, out);
}

int ob3d_view_prim_surface_revolution(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_surface_revolution_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_PRIM_SURFACE_REVOLUTION) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_prim_surface_revolution(&r, &v->settings, &st, out);
}

int ob3d_view_prim_semi_infinite_space(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_semi_infinite_space_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_PRIM_SEMI_INFINITE_SPACE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_prim_semi_infinite_space(&r, &v->settings, &st, out);
}

int ob3d_view_prim_ri_sphere(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_ri_sphere_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_PRIM_RI_SPHERE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_prim_ri_sphere(&r, &v->settings, &st, out);
}

int ob3d_view_prim_ri_cone(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_ri_cone_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_PRIM_RI_CONE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_prim_ri_cone(&r, &v->settings, &st, out);
}

int ob3d_view_prim_ri_disk(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_ri_disk_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_PRIM_RI_DISK) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_prim_ri_disk(&r, &v->settings, &st, out);
}

int ob3d_view_prim_ri_cylinder(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_ri_cylinder_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_PRIM_RI_CYLINDER) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_prim_ri_cylinder(&r, &v->settings, &st, out);
}

int ob3d_view_prim_hyperboloid(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_hyperboloid_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_PRIM_HYPERBOLOID) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_prim_hyperboloid(&r, &v->settings, &st, out);
}

int ob3d_view_prim_ri_paraboloid(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_ri_paraboloid_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_PRIM_RI_PARABOLOID) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_prim_ri_paraboloid(&r, &v->settings, &st, out);
}

int ob3d_view_prim_ri_torus(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_prim_ri_torus_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_PRIM_RI_TORUS) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_prim_ri_torus(&r, &v->settings, &st, out);
}

int ob3d_view_hier_type(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_type_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_HIER_TYPE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_hier_type(&r, &v->settings, &st, out);
}

int ob3d_view_hier_custom_type_name(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_custom_type_name_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_HIER_CUSTOM_TYPE_NAME) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_hier_custom_type_name(&r, &v->settings, &st, out);
}

int ob3d_view_hier_hier_status(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_hier_status_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_HIER_HIER_STATUS) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_hier_hier_status(&r, &v->settings, &st, out);
}

int ob3d_view_hier_bounding_box(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_bounding_box_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_HIER_BOUNDING_BOX) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_hier_bounding_box(&r, &v->settings, &st, out);
}

int ob3d_view_hier_lamp_type(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_lamp_type_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_HIER_LAMP_TYPE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_hier_lamp_type(&r, &v->settings, &st, out);
}

int ob3d_view_hier_size(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_size_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_HIER_SIZE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_hier_size(&r, &v->settings, &st, out);
}

int ob3d_view_hier_shear(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_shear_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_HIER_SHEAR) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_hier_shear(&r, &v->settings, &st, out);
}

int ob3d_view_hier_local_origin(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_local_origin_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_HIER_LOCAL_ORIGIN) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_hier_local_origin(&r, &v->settings, &st, out);
}

int ob3d_view_hier_velocity(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_velocity_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_HIER_VELOCITY) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_hier_velocity(&r, &v->settings, &st, out);
}

int ob3d_view_hier_axes(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_axes_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_HIER_AXES) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_hier_axes(&r, &v->settings, &st, out);
}

int ob3d_view_hier_ypr_angles(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_ypr_angles_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_HIER_YPR_ANGLES) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_hier_ypr_angles(&r, &v->settings, &st, out);
}

int ob3d_view_hier_xyz_angles(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_xyz_angles_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_HIER_XYZ_ANGLES) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_hier_xyz_angles(&r, &v->settings, &st, out);
}

int ob3d_view_hier_translate(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_translate_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_HIER_TRANSLATE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_hier_translate(&r, &v->settings, &st, out);
}

int ob3d_view_hier_rel_ypr_angles(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_rel_ypr_angles_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_HIER_REL_YPR_ANGLES) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_hier_rel_ypr_angles(&r, &v->settings, &st, out);
}

int ob3d_view_hier_rel_xyz_angles(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_hier_rel_xyz_angles_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_HIER_REL_XYZ_ANGLES) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_hier_rel_xyz_angles(&r, &v->settings, &st, out);
}

int ob3d_view_obsv_observer_hierarchy(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_observer_hierarchy_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OBSV_OBSERVER_HIERARCHY) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_obsv_observer_hierarchy(&r, &v->settings, &st, out);
}

int ob3d_view_obsv_target_hierarchy(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_target_hierarchy_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OBSV_TARGET_HIERARCHY) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_obsv_target_hierarchy(&r, &v->settings, &st, out);
}

int ob3d_view_obsv_observer(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_observer_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OBSV_OBSERVER) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_obsv_observer(&r, &v->settings, &st, out);
}

int ob3d_view_obsv_target(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_target_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OBSV_TARGET) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_obsv_target(&r, &v->settings, &st, out);
}

int ob3d_view_obsv_distance(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_distance_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OBSV_DISTANCE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_obsv_distance(&r, &v->settings, &st, out);
}

int ob3d_view_obsv_orientation(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_orientation_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OBSV_ORIENTATION) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_obsv_orientation(&r, &v->settings, &st, out);
}

int ob3d_view_obsv_tilt(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_tilt_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OBSV_TILT) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_obsv_tilt(&r, &v->settings, &st, out);
}

int ob3d_view_obsv_field_of_view(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_field_of_view_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OBSV_FIELD_OF_VIEW) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_obsv_field_of_view(&r, &v->settings, &st, out);
}

int ob3d_view_obsv_recording_medium(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_recording_medium_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OBSV_RECORDING_MEDIUM) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_obsv_recording_medium(&r, &v->settings, &st, out);
}

int ob3d_view_obsv_focal_length(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_focal_length_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OBSV_FOCAL_LENGTH) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_obsv_focal_length(&r, &v->settings, &st, out);
}

int ob3d_view_obsv_aperture(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_aperture_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OBSV_APERTURE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_obsv_aperture(&r, &v->settings, &st, out);
}

int ob3d_view_obsv_stop_number(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_stop_number_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OBSV_STOP_NUMBER) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_obsv_stop_number(&r, &v->settings, &st, out);
}

int ob3d_view_obsv_shutter_speed(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_shutter_speed_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OBSV_SHUTTER_SPEED) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_obsv_shutter_speed(&r, &v->settings, &st, out);
}

int ob3d_view_obsv_separation(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_obsv_separation_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_OBSV_SEPARATION) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_obsv_separation(&r, &v->settings, &st, out);
}

int ob3d_view_disp_window_parms(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_disp_window_parms_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_DISP_WINDOW_PARMS) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_disp_window_parms(&r, &v->settings, &st, out);
}

int ob3d_view_disp_view_status(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_disp_view_status_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_DISP_VIEW_STATUS) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_disp_view_status(&r, &v->settings, &st, out);
}

int ob3d_view_disp_frame_rate(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_disp_frame_rate_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_DISP_FRAME_RATE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_disp_frame_rate(&r, &v->settings, &st, out);
}

int ob3d_view_back_ground_texture(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_back_ground_texture_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_BACK_GROUND_TEXTURE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_back_ground_texture(&r, &v->settings, &st, out);
}

int ob3d_view_back_sky_texture(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_back_sky_texture_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_BACK_SKY_TEXTURE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_back_sky_texture(&r, &v->settings, &st, out);
}

int ob3d_view_back_enviro_texture(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_back_enviro_texture_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_BACK_ENVIRO_TEXTURE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_back_enviro_texture(&r, &v->settings, &st, out);
}

int ob3d_view_attr_colour_size(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_colour_size_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_COLOUR_SIZE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_colour_size(&r, &v->settings, &st, out);
}

int ob3d_view_attr_diffuse(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_diffuse_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_DIFFUSE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_diffuse(&r, &v->settings, &st, out);
}

int ob3d_view_attr_reflect(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_reflect_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_REFLECT) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_reflect(&r, &v->settings, &st, out);
}

int ob3d_view_attr_transmit(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_transmit_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_TRANSMIT) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_transmit(&r, &v->settings, &st, out);
}

int ob3d_view_attr_ambient(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_ambient_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_AMBIENT) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_ambient(&r, &v->settings, &st, out);
}

int ob3d_view_attr_illumin(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_illumin_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_ILLUMIN) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_illumin(&r, &v->settings, &st, out);
}

int ob3d_view_attr_opacity(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_opacity_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_OPACITY) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_opacity(&r, &v->settings, &st, out);
}

int ob3d_view_attr_index_refract(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_index_refract_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_INDEX_REFRACT) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_index_refract(&r, &v->settings, &st, out);
}

int ob3d_view_attr_spec_high_light(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_spec_high_light_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_SPEC_HIGH_LIGHT) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_spec_high_light(&r, &v->settings, &st, out);
}

int ob3d_view_attr_phong_high_light(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_phong_high_light_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_PHONG_HIGH_LIGHT) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_phong_high_light(&r, &v->settings, &st, out);
}

int ob3d_view_attr_highlight_colour(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_highlight_colour_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_HIGHLIGHT_COLOUR) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_highlight_colour(&r, &v->settings, &st, out);
}

int ob3d_view_attr_light_intensity(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_light_intensity_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_LIGHT_INTENSITY) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_light_intensity(&r, &v->settings, &st, out);
}

int ob3d_view_attr_light_direction(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_light_direction_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_LIGHT_DIRECTION) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_light_direction(&r, &v->settings, &st, out);
}

int ob3d_view_attr_cone_light(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_cone_light_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_CONE_LIGHT) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_cone_light(&r, &v->settings, &st, out);
}

int ob3d_view_attr_area_light(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_area_light_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_AREA_LIGHT) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_area_light(&r, &v->settings, &st, out);
}

int ob3d_view_attr_fog(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_fog_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_FOG) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_fog(&r, &v->settings, &st, out);
}

int ob3d_view_attr_depth_cue(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_depth_cue_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_DEPTH_CUE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_depth_cue(&r, &v->settings, &st, out);
}

int ob3d_view_attr_environ_illumin(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_environ_illumin_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_ENVIRON_ILLUMIN) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_environ_illumin(&r, &v->settings, &st, out);
}

int ob3d_view_attr_env_index_refract(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_attr_env_index_refract_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_ATTR_ENV_INDEX_REFRACT) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_attr_env_index_refract(&r, &v->settings, &st, out);
}

int ob3d_view_txtr_default(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_default_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_TXTR_DEFAULT) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_txtr_default(&r, &v->settings, &st, out);
}

int ob3d_view_txtr_render_type(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_render_type_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_TXTR_RENDER_TYPE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_txtr_render_type(&r, &v->settings, &st, out);
}

int ob3d_view_txtr_space(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_space_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_TXTR_SPACE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_txtr_space(&r, &v->settings, &st, out);
}

int ob3d_view_txtr_bounding_box(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_bounding_box_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_TXTR_BOUNDING_BOX) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_txtr_bounding_box(&r, &v->settings, &st, out);
}

int ob3d_view_txtr_center(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_center_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_TXTR_CENTER) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_txtr_center(&r, &v->settings, &st, out);
}

int ob3d_view_txtr_bit_map(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_bit_map_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_TXTR_BIT_MAP) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_txtr_bit_map(&r, &v->settings, &st, out);
}

int ob3d_view_txtr_checker(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_checker_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_TXTR_CHECKER) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_txtr_checker(&r, &v->settings, &st, out);
}

int ob3d_view_txtr_gradient(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_gradient_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_TXTR_GRADIENT) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_txtr_gradient(&r, &v->settings, &st, out);
}

int ob3d_view_txtr_brick(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_brick_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_TXTR_BRICK) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_txtr_brick(&r, &v->settings, &st, out);
}

int ob3d_view_txtr_wood(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_wood_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_TXTR_WOOD) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_txtr_wood(&r, &v->settings, &st, out);
}

int ob3d_view_txtr_wave(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_wave_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_TXTR_WAVE) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_txtr_wave(&r, &v->settings, &st, out);
}

int ob3d_view_txtr_bump_map(const ob3d_view *v, const ob3d_tag_view *t, struct ob3d_txtr_bump_map_view *out) {
    ob3d_reader r;
    ob3d_error err;
    rec_state st = t->state;
    if (t->id != OB3D_TAG_TXTR_BUMP_MAP) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, t->body, &r, &err);
    return v_txtr_bump_map(&r, &v->settings, &st, out);
}

/* A PREF chunk's fields, into c unless it is NULL. */
static int vf_pref(ob3d_reader *r, const ob3d_settings *s, ob3d_pref_chunk_view *c) {
    uint16_t l_preflines = 0;
    size_t o_preflines = 0;
    uint32_t l_prefsize = 0;
    ob3d_text x_prefs = {0, NULL};
    (void)s;
    o_preflines = r->pos;
    if (ob3d_rd_u16(r, &l_preflines, "/chunks/PREF/record/0") != 0) return -1;
    if (ob3d_rd_u32(r, &l_prefsize, "/chunks/PREF/record/1") != 0) return -1;
    if (ob3d_vw_text(r, (uint32_t)((uint64_t)l_prefsize), &x_prefs, "/chunks/PREF/record/2") != 0) return -1;
    if (ob3d_check_lines(r, &x_prefs, l_preflines, o_preflines, "/chunks/PREF/record/0") != 0) return -1;
    if (c) c->prefs = x_prefs;
    return 0;
}

static int vc_pref(ob3d_reader *r, const ob3d_settings *s) {
    if (vf_pref(r, s, NULL) != 0) return -1;
    return ob3d_end_check(r, "/chunks/PREF");
}

int ob3d_view_pref_chunk(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_pref_chunk_view *out) {
    ob3d_reader r;
    ob3d_error err;
    if (c->kind != OB3D_CHUNK_PREF) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, c->body, &r, &err);
    return vf_pref(&r, &v->settings, out);
}

/* One MACR record, into rec unless it is NULL. */
static int vr_macr(ob3d_reader *r, const ob3d_settings *s, ob3d_macr_record_view *rec, uint32_t i) {
    uint16_t l_namelen = 0;
    uint32_t l_macsize = 0;
    uint16_t l_maclines = 0;
    size_t o_maclines = 0;
    ob3d_text x_name = {0, NULL};
    ob3d_text x_macro = {0, NULL};
    (void)s;
    (void)i;
    if (ob3d_rd_u16(r, &l_namelen, "/chunks/MACR/record/0") != 0) return -1;
    if (ob3d_vw_text(r, (uint32_t)((uint64_t)l_namelen), &x_name, "/chunks/MACR/record/1") != 0) return -1;
    if (rec) rec->name = x_name;
    if (ob3d_rd_u32(r, &l_macsize, "/chunks/MACR/record/2") != 0) return -1;
    o_maclines = r->pos;
    if (ob3d_rd_u16(r, &l_maclines, "/chunks/MACR/record/3") != 0) return -1;
    if (ob3d_vw_text(r, (uint32_t)((uint64_t)l_macsize), &x_macro, "/chunks/MACR/record/4") != 0) return -1;
    if (ob3d_check_lines(r, &x_macro, l_maclines, o_maclines, "/chunks/MACR/record/3") != 0) return -1;
    if (rec) rec->macro = x_macro;
    return 0;
}

static int vc_macr(ob3d_reader *r, const ob3d_settings *s) {
    uint32_t count = 0, i;
    if (ob3d_rd_count(r, 4u, &count, "/chunks/MACR/count") != 0) return -1;
    if (ob3d_rd_check_count(r, count, 8u, "/chunks/MACR", "NumMacros") != 0) return -1;
    for (i = 0; i < count; i++) {
        if (vr_macr(r, s, NULL, i) != 0) return -1;
    }
    return ob3d_end_check(r, "/chunks/MACR");
}


int ob3d_view_macr_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_macr_record_view *out) {
    ob3d_reader r;
    ob3d_error err;
    if (c->kind != OB3D_CHUNK_MACR || cursor->index >= c->count) return 0;
    memset(out, 0, sizeof *out);
    view_reader(v, cursor->at != NULL ? cursor->at : c->body + 4, &r, &err);
    (void)vr_macr(&r, &v->settings, out, cursor->index);
    cursor->at = v->buf + r.pos;
    cursor->index++;
    return 1;
}

/* One SBAS record, into rec unless it is NULL. */
static int vr_sbas(ob3d_reader *r, const ob3d_settings *s, ob3d_sbas_record_view *rec, uint32_t i) {
    uint16_t x_basisnum = 0;
    uint16_t x_step = 0;
    (void)s;
    (void)i;
    if (ob3d_rd_u16(r, &x_basisnum, "/chunks/SBAS/record/0") != 0) return -1;
    if (rec) rec->basisnum = (ob3d_sbas_basis_number_enum)x_basisnum;
    if (ob3d_rd_u16(r, &x_step, "/chunks/SBAS/record/1") != 0) return -1;
    if (rec) rec->step = x_step;
    if (ob3d_vw_floats(r, s->coorfloat, 16u, rec ? rec->basis : NULL, "/chunks/SBAS/record/2") != 0) return -1;
    return 0;
}

static int vc_sbas(ob3d_reader *r, const ob3d_settings *s) {
    uint32_t count = 0, i;
    if (ob3d_rd_count(r, 4u, &count, "/chunks/SBAS/count") != 0) return -1;
    if (ob3d_rd_check_count(r, count, 36u, "/chunks/SBAS", "NumSBASes") != 0) return -1;
    for (i = 0; i < count; i++) {
        if (vr_sbas(r, s, NULL, i) != 0) return -1;
    }
    return ob3d_end_check(r, "/chunks/SBAS");
}


int ob3d_view_sbas_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_sbas_record_view *out) {
    ob3d_reader r;
    ob3d_error err;
    if (c->kind != OB3D_CHUNK_SBAS || cursor->index >= c->count) return 0;
    memset(out, 0, sizeof *out);
    view_reader(v, cursor->at != NULL ? cursor->at : c->body + 4, &r, &err);
    (void)vr_sbas(&r, &v->settings, out, cursor->index);
    cursor->at = v->buf + r.pos;
    cursor->index++;
    return 1;
}

/* One TRGB record, into rec unless it is NULL. */
static int vr_trgb(ob3d_reader *r, const ob3d_settings *s, ob3d_trgb_record_view *rec, uint32_t i) {
    uint16_t l_num_colours = 0;
    ob3d_floats_view x_to_rgb = {NULL, 0, 0};
    (void)s;
    (void)i;
    if (ob3d_rd_u16(r, &l_num_colours, "/chunks/TRGB/record/0") != 0) return -1;
    if (ob3d_rd_check_count(r, (uint64_t)l_num_colours * 3u, 2u, "/chunks/TRGB/record/1", "ToRGB") != 0) return -1;
    if (ob3d_vw_float_array(r, s->float_, (uint32_t)((uint64_t)l_num_colours * 3u), &x_to_rgb, "/chunks/TRGB/record/1") != 0) return -1;
    if (rec) rec->to_rgb = x_to_rgb;
    return 0;
}

static int vc_trgb(ob3d_reader *r, const ob3d_settings *s) {
    uint32_t count = 0, i;
    if (ob3d_rd_count(r, 4u, &count, "/chunks/TRGB/count") != 0) return -1;
    if (ob3d_rd_check_count(r, count, 2u, "/chunks/TRGB", "NumTRGBs") != 0) return -1;
    for (i = 0; i < count; i++) {
        if (vr_trgb(r, s, NULL, i) != 0) return -1;
    }
    return ob3d_end_check(r, "/chunks/TRGB");
}


int ob3d_view_trgb_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_trgb_record_view *out) {
    ob3d_reader r;
    ob3d_error err;
    if (c->kind != OB3D_CHUNK_TRGB || cursor->index >= c->count) return 0;
    memset(out, 0, sizeof *out);
    view_reader(v, cursor->at != NULL ? cursor->at : c->body + 4, &r, &err);
    (void)vr_trgb(&r, &v->settings, out, cursor->index);
    cursor->at = v->buf + r.pos;
    cursor->index++;
    return 1;
}

/* One VERT record, into rec unless it is NULL. */
static int vr_vert(ob3d_reader *r, const ob3d_settings *s, ob3d_vert_record_view *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    (void)s;
    (void)i;
    state_init(st);
    if (v_tags(r, s, st, i, rec ? &rec->tags : NULL, "/chunks/VERT/record/0", 4u) != 0) return -1;
    return 0;
}

static int vc_vert(ob3d_reader *r, const ob3d_settings *s) {
    uint32_t count = 0, i;
    if (ob3d_rd_count(r, 4u, &count, "/chunks/VERT/count") != 0) return -1;
    if (ob3d_rd_check_count(r, count, 4u, "/chunks/VERT", "NumVERTs") != 0) return -1;
    for (i = 0; i < count; i++) {
        if (vr_vert(r, s, NULL, i) != 0) return -1;
    }
    return ob3d_end_check(r, "/chunks/VERT");
}


/* A VERT record for a caller: its fields, and its tags found but not
 * walked (the tag iterator, or the next call, learns where they end). */
static int vo_vert(ob3d_reader *r, const ob3d_settings *s, ob3d_vert_record_view *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    uint32_t n = 0;
    (void)s;
    (void)i;
    state_init(st);
    if (ob3d_rd_count(r, 4u, &n, "/chunks/VERT/record/0") != 0) return -1;
    rec->tags.count = n;
    rec->tags.at = r->buf + r->pos;
    rec->tags.state = *st;
    return 0;
}

int ob3d_view_vert_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_vert_record_view *out) {
    ob3d_reader r;
    ob3d_error err;
    if (c->kind != OB3D_CHUNK_VERT || cursor->index >= c->count) return 0;
    memset(out, 0, sizeof *out);
    /* the last record's end: told by its tag iterator, else found by skipping its tags */
    if (cursor->at == NULL && cursor->index > 0) cursor->at = skip_tags(v, &cursor->pending);
    view_reader(v, cursor->at != NULL ? cursor->at : c->body + 4, &r, &err);
    (void)vo_vert(&r, &v->settings, out, cursor->index);
    cursor->index++;
    cursor->at = NULL;
    out->tags.cursor = cursor;
    out->tags.record = cursor->index;
    cursor->pending = out->tags;
    return 1;
}

/* One EDGE record, into rec unless it is NULL. */
static int vr_edge(ob3d_reader *r, const ob3d_settings *s, ob3d_edge_record_view *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    (void)s;
    (void)i;
    state_init(st);
    {
        ob3d_array_view a = {NULL, 0};
        uint32_t k;
        if (ob3d_vw_array(r, 2u, 4u, &a, "/chunks/EDGE/record/0") != 0) return -1;
        if (rec)
            for (k = 0; k < 2u; k++) rec->points[k] = ob3d_array_u32(&a, k);
    }
    if (v_tags(r, s, st, i, rec ? &rec->tags : NULL, "/chunks/EDGE/record/1", 4u) != 0) return -1;
    return 0;
}

static int vc_edge(ob3d_reader *r, const ob3d_settings *s) {
    uint32_t count = 0, i;
    if (ob3d_rd_count(r, 4u, &count, "/chunks/EDGE/count") != 0) return -1;
    if (ob3d_rd_check_count(r, count, 12u, "/chunks/EDGE", "NumEDGEs") != 0) return -1;
    for (i = 0; i < count; i++) {
        if (vr_edge(r, s, NULL, i) != 0) return -1;
    }
    return ob3d_end_check(r, "/chunks/EDGE");
}


/* A EDGE record for a caller: its fields, and its tags found but not
 * walked (the tag iterator, or the next call, learns where they end). */
static int vo_edge(ob3d_reader *r, const ob3d_settings *s, ob3d_edge_record_view *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    uint32_t n = 0;
    (void)s;
    (void)i;
    state_init(st);
    {
        ob3d_array_view a = {NULL, 0};
        uint32_t k;
        if (ob3d_vw_array(r, 2u, 4u, &a, "/chunks/EDGE/record/0") != 0) return -1;
        if (rec)
            for (k = 0; k < 2u; k++) rec->points[k] = ob3d_array_u32(&a, k);
    }
    if (ob3d_rd_count(r, 4u, &n, "/chunks/EDGE/record/1") != 0) return -1;
    rec->tags.count = n;
    rec->tags.at = r->buf + r->pos;
    rec->tags.state = *st;
    return 0;
}

int ob3d_view_edge_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_edge_record_view *out) {
    ob3d_reader r;
    ob3d_error err;
    if (c->kind != OB3D_CHUNK_EDGE || cursor->index >= c->count) return 0;
    memset(out, 0, sizeof *out);
    /* the last record's end: told by its tag iterator, else found by skipping its tags */
    if (cursor->at == NULL && cursor->index > 0) cursor->at = skip_tags(v, &cursor->pending);
    view_reader(v, cursor->at != NULL ? cursor->at : c->body + 4, &r, &err);
    (void)vo_edge(&r, &v->settings, out, cursor->index);
    cursor->index++;
    cursor->at = NULL;
    out->tags.cursor = cursor;
    out->tags.record = cursor->index;
    cursor->pending = out->tags;
    return 1;
}

/* One SPLN record, into rec unless it is NULL. */
static int vr_spln(ob3d_reader *r, const ob3d_settings *s, ob3d_spln_record_view *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    uint32_t l_numpts = 0;
    ob3d_array_view x_points = {NULL, 0};
    (void)s;
    (void)i;
    state_init(st);
    if (ob3d_rd_u32(r, &l_numpts, "/chunks/SPLN/record/0") != 0) return -1;
    st->spln_numpts = (uint32_t)l_numpts;
    st->has_spln_numpts = 1;
    if (ob3d_rd_check_count(r, (uint64_t)l_numpts, 4u, "/chunks/SPLN/record/1", "points") != 0) return -1;
    if (ob3d_vw_array(r, (uint32_t)((uint64_t)l_numpts), 4u, &x_points, "/chunks/SPLN/record/1") != 0) return -1;
    if (rec) rec->points = x_points;
    if (v_tags(r, s, st, i, rec ? &rec->tags : NULL, "/chunks/SPLN/record/2", 4u) != 0) return -1;
    return 0;
}

static int vc_spln(ob3d_reader *r, const ob3d_settings *s) {
    uint32_t count = 0, i;
    if (ob3d_rd_count(r, 4u, &count, "/chunks/SPLN/count") != 0) return -1;
    if (ob3d_rd_check_count(r, count, 8u, "/chunks/SPLN", "NumSPLNs") != 0) return -1;
    for (i = 0; i < count; i++) {
        if (vr_spln(r, s, NULL, i) != 0) return -1;
    }
    return ob3d_end_check(r, "/chunks/SPLN");
}


/* A SPLN record for a caller: its fields, and its tags found but not
 * walked (the tag iterator, or the next call, learns where they end). */
static int vo_spln(ob3d_reader *r, const ob3d_settings *s, ob3d_spln_record_view *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    uint32_t l_numpts = 0;
    ob3d_array_view x_points = {NULL, 0};
    uint32_t n = 0;
    (void)s;
    (void)i;
    state_init(st);
    if (ob3d_rd_u32(r, &l_numpts, "/chunks/SPLN/record/0") != 0) return -1;
    st->spln_numpts = (uint32_t)l_numpts;
    st->has_spln_numpts = 1;
    if (ob3d_rd_check_count(r, (uint64_t)l_numpts, 4u, "/chunks/SPLN/record/1", "points") != 0) return -1;
    if (ob3d_vw_array(r, (uint32_t)((uint64_t)l_numpts), 4u, &x_points, "/chunks/SPLN/record/1") != 0) return -1;
    if (rec) rec->points = x_points;
    if (ob3d_rd_count(r, 4u, &n, "/chunks/SPLN/record/2") != 0) return -1;
    rec->tags.count = n;
    rec->tags.at = r->buf + r->pos;
    rec->tags.state = *st;
    return 0;
}

int ob3d_view_spln_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_spln_record_view *out) {
    ob3d_reader r;
    ob3d_error err;
    if (c->kind != OB3D_CHUNK_SPLN || cursor->index >= c->count) return 0;
    memset(out, 0, sizeof *out);
    /* the last record's end: told by its tag iterator, else found by skipping its tags */
    if (cursor->at == NULL && cursor->index > 0) cursor->at = skip_tags(v, &cursor->pending);
    view_reader(v, cursor->at != NULL ? cursor->at : c->body + 4, &r, &err);
    (void)vo_spln(&r, &v->settings, out, cursor->index);
    cursor->index++;
    cursor->at = NULL;
    out->tags.cursor = cursor;
    out->tags.record = cursor->index;
    cursor->pending = out->tags;
    return 1;
}

/* One PRIM record, into rec unless it is NULL. */
static int vr_prim(ob3d_reader *r, const ob3d_settings *s, ob3d_prim_record_view *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    (void)s;
    (void)i;
    state_init(st);
    if (v_tags(r, s, st, i, rec ? &rec->tags : NULL, "/chunks/PRIM/record/0", 4u) != 0) return -1;
    return 0;
}

static int vc_prim(ob3d_reader *r, const ob3d_settings *s) {
    uint32_t count = 0, i;
    if (ob3d_rd_count(r, 4u, &count, "/chunks/PRIM/count") != 0) return -1;
    if (ob3d_rd_check_count(r, count, 4u, "/chunks/PRIM", "NumPRIMs") != 0) return -1;
    for (i = 0; i < count; i++) {
        if (vr_prim(r, s, NULL, i) != 0) return -1;
    }
    return ob3d_end_check(r, "/chunks/PRIM");
}


/* A PRIM record for a caller: its fields, and its tags found but not
 * walked (the tag iterator, or the next call, learns where they end). */
static int vo_prim(ob3d_reader *r, const ob3d_settings *s, ob3d_prim_record_view *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    uint32_t n = 0;
    (void)s;
    (void)i;
    state_init(st);
    if (ob3d_rd_count(r, 4u, &n, "/chunks/PRIM/record/0") != 0) return -1;
    rec->tags.count = n;
    rec->tags.at = r->buf + r->pos;
    rec->tags.state = *st;
    return 0;
}

int ob3d_view_prim_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_prim_record_view *out) {
    ob3d_reader r;
    ob3d_error err;
    if (c->kind != OB3D_CHUNK_PRIM || cursor->index >= c->count) return 0;
    memset(out, 0, sizeof *out);
    /* the last record's end: told by its tag iterator, else found by skipping its tags */
    if (cursor->at == NULL && cursor->index > 0) cursor->at = skip_tags(v, &cursor->pending);
    view_reader(v, cursor->at != NULL ? cursor->at : c->body + 4, &r, &err);
    (void)vo_prim(&r, &v->settings, out, cursor->index);
    cursor->index++;
    cursor->at = NULL;
    out->tags.cursor = cursor;
    out->tags.record = cursor->index;
    cursor->pending = out->tags;
    return 1;
}

/* One HIER record, into rec unless it is NULL. */
static int vr_hier(ob3d_reader *r, const ob3d_settings *s, ob3d_hier_record_view *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    (void)s;
    (void)i;
    state_init(st);
    if (v_tags(r, s, st, i, rec ? &rec->tags : NULL, "/chunks/HIER/record/0", 4u) != 0) return -1;
    return 0;
}

static int vc_hier(ob3d_reader *r, const ob3d_settings *s) {
    uint32_t count = 0, i;
    if (ob3d_rd_count(r, 4u, &count, "/chunks/HIER/count") != 0) return -1;
    if (ob3d_rd_check_count(r, count, 4u, "/chunks/HIER", "NumHiers") != 0) return -1;
    for (i = 0; i < count; i++) {
        if (vr_hier(r, s, NULL, i) != 0) return -1;
    }
    return ob3d_end_check(r, "/chunks/HIER");
}


/* A HIER record for a caller: its fields, and its tags found but not
 * walked (the tag iterator, or the next call, learns where they end). */
static int vo_hier(ob3d_reader *r, const ob3d_settings *s, ob3d_hier_record_view *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    uint32_t n = 0;
    (void)s;
    (void)i;
    state_init(st);
    if (ob3d_rd_count(r, 4u, &n, "/chunks/HIER/record/0") != 0) return -1;
    rec->tags.count = n;
    rec->tags.at = r->buf + r->pos;
    rec->tags.state = *st;
    return 0;
}

int ob3d_view_hier_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_hier_record_view *out) {
    ob3d_reader r;
    ob3d_error err;
    if (c->kind != OB3D_CHUNK_HIER || cursor->index >= c->count) return 0;
    memset(out, 0, sizeof *out);
    /* the last record's end: told by its tag iterator, else found by skipping its tags */
    if (cursor->at == NULL && cursor->index > 0) cursor->at = skip_tags(v, &cursor->pending);
    view_reader(v, cursor->at != NULL ? cursor->at : c->body + 4, &r, &err);
    (void)vo_hier(&r, &v->settings, out, cursor->index);
    cursor->index++;
    cursor->at = NULL;
    out->tags.cursor = cursor;
    out->tags.record = cursor->index;
    cursor->pending = out->tags;
    return 1;
}

/* One ATTR record, into rec unless it is NULL. */
static int vr_attr(ob3d_reader *r, const ob3d_settings *s, ob3d_attr_record_view *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    (void)s;
    (void)i;
    state_init(st);
    if (v_tags(r, s, st, i, rec ? &rec->tags : NULL, "/chunks/ATTR/record/0", 4u) != 0) return -1;
    return 0;
}

static int vc_attr(ob3d_reader *r, const ob3d_settings *s) {
    uint32_t count = 0, i;
    if (ob3d_rd_count(r, 4u, &count, "/chunks/ATTR/count") != 0) return -1;
    if (ob3d_rd_check_count(r, count, 4u, "/chunks/ATTR", "NumATTRs") != 0) return -1;
    for (i = 0; i < count; i++) {
        if (vr_attr(r, s, NULL, i) != 0) return -1;
    }
    return ob3d_end_check(r, "/chunks/ATTR");
}


/* A ATTR record for a caller: its fields, and its tags found but not
 * walked (the tag iterator, or the next call, learns where they end). */
static int vo_attr(ob3d_reader *r, const ob3d_settings *s, ob3d_attr_record_view *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    uint32_t n = 0;
    (void)s;
    (void)i;
    state_init(st);
    if (ob3d_rd_count(r, 4u, &n, "/chunks/ATTR/record/0") != 0) return -1;
    rec->tags.count = n;
    rec->tags.at = r->buf + r->pos;
    rec->tags.state = *st;
    return 0;
}

int ob3d_view_attr_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_attr_record_view *out) {
    ob3d_reader r;
    ob3d_error err;
    if (c->kind != OB3D_CHUNK_ATTR || cursor->index >= c->count) return 0;
    memset(out, 0, sizeof *out);
    /* the last record's end: told by its tag iterator, else found by skipping its tags */
    if (cursor->at == NULL && cursor->index > 0) cursor->at = skip_tags(v, &cursor->pending);
    view_reader(v, cursor->at != NULL ? cursor->at : c->body + 4, &r, &err);
    (void)vo_attr(&r, &v->settings, out, cursor->index);
    cursor->index++;
    cursor->at = NULL;
    out->tags.cursor = cursor;
    out->tags.record = cursor->index;
    cursor->pending = out->tags;
    return 1;
}

/* One TXTR record, into rec unless it is NULL. */
static int vr_txtr(ob3d_reader *r, const ob3d_settings *s, ob3d_txtr_record_view *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    uint16_t l_namelen = 0;
    ob3d_text x_name = {0, NULL};
    (void)s;
    (void)i;
    state_init(st);
    if (ob3d_rd_u16(r, &l_namelen, "/chunks/TXTR/record/0") != 0) return -1;
    if (ob3d_vw_text(r, (uint32_t)((uint64_t)l_namelen), &x_name, "/chunks/TXTR/record/1") != 0) return -1;
    if (rec) rec->name = x_name;
    if (v_tags(r, s, st, i, rec ? &rec->tags : NULL, "/chunks/TXTR/record/2", 4u) != 0) return -1;
    return 0;
}

static int vc_txtr(ob3d_reader *r, const ob3d_settings *s) {
    uint32_t count = 0, i;
    if (ob3d_rd_count(r, 4u, &count, "/chunks/TXTR/count") != 0) return -1;
    if (ob3d_rd_check_count(r, count, 6u, "/chunks/TXTR", "NumTXTRs") != 0) return -1;
    for (i = 0; i < count; i++) {
        if (vr_txtr(r, s, NULL, i) != 0) return -1;
    }
    return ob3d_end_check(r, "/chunks/TXTR");
}


/* A TXTR record for a caller: its fields, and its tags found but not
 * walked (the tag iterator, or the next call, learns where they end). */
static int vo_txtr(ob3d_reader *r, const ob3d_settings *s, ob3d_txtr_record_view *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    uint16_t l_namelen = 0;
    ob3d_text x_name = {0, NULL};
    uint32_t n = 0;
    (void)s;
    (void)i;
    state_init(st);
    if (ob3d_rd_u16(r, &l_namelen, "/chunks/TXTR/record/0") != 0) return -1;
    if (ob3d_vw_text(r, (uint32_t)((uint64_t)l_namelen), &x_name, "/chunks/TXTR/record/1") != 0) return -1;
    if (rec) rec->name = x_name;
    if (ob3d_rd_count(r, 4u, &n, "/chunks/TXTR/record/2") != 0) return -1;
    rec->tags.count = n;
    rec->tags.at = r->buf + r->pos;
    rec->tags.state = *st;
    return 0;
}

int ob3d_view_txtr_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_txtr_record_view *out) {
    ob3d_reader r;
    ob3d_error err;
    if (c->kind != OB3D_CHUNK_TXTR || cursor->index >= c->count) return 0;
    memset(out, 0, sizeof *out);
    /* the last record's end: told by its tag iterator, else found by skipping its tags */
    if (cursor->at == NULL && cursor->index > 0) cursor->at = skip_tags(v, &cursor->pending);
    view_reader(v, cursor->at != NULL ? cursor->at : c->body + 4, &r, &err);
    (void)vo_txtr(&r, &v->settings, out, cursor->index);
    cursor->index++;
    cursor->at = NULL;
    out->tags.cursor = cursor;
    out->tags.record = cursor->index;
    cursor->pending = out->tags;
    return 1;
}

/* A BACK chunk's fields, into c unless it is NULL. */
static int vf_back(ob3d_reader *r, const ob3d_settings *s, ob3d_back_chunk_view *c) {
    rec_state state;
    rec_state *st = &state;
    const uint32_t i = 0;
    (void)s;
    state_init(st);
    if (v_tags(r, s, st, i, c ? &c->tags : NULL, "/chunks/BACK/record/0", 4u) != 0) return -1;
    return 0;
}

static int vc_back(ob3d_reader *r, const ob3d_settings *s) {
    if (vf_back(r, s, NULL) != 0) return -1;
    return ob3d_end_check(r, "/chunks/BACK");
}

int ob3d_view_back_chunk(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_back_chunk_view *out) {
    ob3d_reader r;
    ob3d_error err;
    if (c->kind != OB3D_CHUNK_BACK) return -1;
    memset(out, 0, sizeof *out);
    view_reader(v, c->body, &r, &err);
    return vf_back(&r, &v->settings, out);
}

/* One OBSV record, into rec unless it is NULL. */
static int vr_obsv(ob3d_reader *r, const ob3d_settings *s, ob3d_obsv_record_view *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    (void)s;
    (void)i;
    state_init(st);
    if (v_tags(r, s, st, i, rec ? &rec->tags : NULL, "/chunks/OBSV/record/0", 4u) != 0) return -1;
    return 0;
}

static int vc_obsv(ob3d_reader *r, const ob3d_settings *s) {
    uint32_t count = 0, i;
    if (ob3d_rd_count(r, 4u, &count, "/chunks/OBSV/count") != 0) return -1;
    if (ob3d_rd_check_count(r, count, 4u, "/chunks/OBSV", "NumOBSVs") != 0) return -1;
    for (i = 0; i < count; i++) {
        if (vr_obsv(r, s, NULL, i) != 0) return -1;
    }
    return ob3d_end_check(r, "/chunks/OBSV");
}


/* A OBSV record for a caller: its fields, and its tags found but not
 * walked (the tag iterator, or the next call, learns where they end). */
static int vo_obsv(ob3d_reader *r, const ob3d_settings *s, ob3d_obsv_record_view *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    uint32_t n = 0;
    (void)s;
    (void)i;
    state_init(st);
    if (ob3d_rd_count(r, 4u, &n, "/chunks/OBSV/record/0") != 0) return -1;
    rec->tags.count = n;
    rec->tags.at = r->buf + r->pos;
    rec->tags.state = *st;
    return 0;
}

int ob3d_view_obsv_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_obsv_record_view *out) {
    ob3d_reader r;
    ob3d_error err;
    if (c->kind != OB3D_CHUNK_OBSV || cursor->index >= c->count) return 0;
    memset(out, 0, sizeof *out);
    /* the last record's end: told by its tag iterator, else found by skipping its tags */
    if (cursor->at == NULL && cursor->index > 0) cursor->at = skip_tags(v, &cursor->pending);
    view_reader(v, cursor->at != NULL ? cursor->at : c->body + 4, &r, &err);
    (void)vo_obsv(&r, &v->settings, out, cursor->index);
    cursor->index++;
    cursor->at = NULL;
    out->tags.cursor = cursor;
    out->tags.record = cursor->index;
    cursor->pending = out->tags;
    return 1;
}

/* One DISP record, into rec unless it is NULL. */
static int vr_disp(ob3d_reader *r, const ob3d_settings *s, ob3d_disp_record_view *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    (void)s;
    (void)i;
    state_init(st);
    if (v_tags(r, s, st, i, rec ? &rec->tags : NULL, "/chunks/DISP/record/0", 4u) != 0) return -1;
    return 0;
}

static int vc_disp(ob3d_reader *r, const ob3d_settings *s) {
    uint32_t count = 0, i;
    if (ob3d_rd_count(r, 4u, &count, "/chunks/DISP/count") != 0) return -1;
    if (ob3d_rd_check_count(r, count, 4u, "/chunks/DISP", "NumDisps") != 0) return -1;
    for (i = 0; i < count; i++) {
        if (vr_disp(r, s, NULL, i) != 0) return -1;
    }
    return ob3d_end_check(r, "/chunks/DISP");
}


/* A DISP record for a caller: its fields, and its tags found but not
 * walked (the tag iterator, or the next call, learns where they end). */
static int vo_disp(ob3d_reader *r, const ob3d_settings *s, ob3d_disp_record_view *rec, uint32_t i) {
    rec_state state;
    rec_state *st = &state;
    uint32_t n = 0;
    (void)s;
    (void)i;
    state_init(st);
    if (ob3d_rd_count(r, 4u, &n, "/chunks/DISP/record/0") != 0) return -1;
    rec->tags.count = n;
    rec->tags.at = r->buf + r->pos;
    rec->tags.state = *st;
    return 0;
}

int ob3d_view_disp_record(const ob3d_view *v, const ob3d_chunk_view *c, ob3d_record_cursor *cursor,
    ob3d_disp_record_view *out) {
    ob3d_reader r;
    ob3d_error err;
    if (c->kind != OB3D_CHUNK_DISP || cursor->index >= c->count) return 0;
    memset(out, 0, sizeof *out);
    /* the last record's end: told by its tag iterator, else found by skipping its tags */
    if (cursor->at == NULL && cursor->index > 0) cursor->at = skip_tags(v, &cursor->pending);
    view_reader(v, cursor->at != NULL ? cursor->at : c->body + 4, &r, &err);
    (void)vo_disp(&r, &v->settings, out, cursor->index);
    cursor->index++;
    cursor->at = NULL;
    out->tags.cursor = cursor;
    out->tags.record = cursor->index;
    cursor->pending = out->tags;
    return 1;
}

typedef int (*chunk_checker)(ob3d_reader *r, const ob3d_settings *s);

static chunk_checker checker_of(ob3d_chunk_kind kind) {
    switch (kind) {
    case OB3D_CHUNK_PREF:
        return vc_pref;
    case OB3D_CHUNK_MACR:
        return vc_macr;
    case OB3D_CHUNK_SBAS:
        return vc_sbas;
    case OB3D_CHUNK_TRGB:
        return vc_trgb;
    case OB3D_CHUNK_VERT:
        return vc_vert;
    case OB3D_CHUNK_EDGE:
        return vc_edge;
    case OB3D_CHUNK_SPLN:
        return vc_spln;
    case OB3D_CHUNK_PRIM:
        return vc_prim;
    case OB3D_CHUNK_HIER:
        return vc_hier;
    case OB3D_CHUNK_ATTR:
        return vc_attr;
    case OB3D_CHUNK_TXTR:
        return vc_txtr;
    case OB3D_CHUNK_BACK:
        return vc_back;
    case OB3D_CHUNK_OBSV:
        return vc_obsv;
    case OB3D_CHUNK_DISP:
        return vc_disp;
    case OB3D_CHUNK_RAW:
        break;
    }
    return NULL;
}

/* The PREF chunk's fields (and the chunk's end) as decode_pref checks them, then its settings. */
static int view_pref(ob3d_reader *r, uint64_t body, ob3d_settings *s) {
    ob3d_pref_chunk_view pref;
    memset(&pref, 0, sizeof pref);
    if (vf_pref(r, s, &pref) != 0 || ob3d_end_check(r, "/chunks/PREF") != 0) return -1;
    return pref_text_settings(r, body, &pref.prefs, s);
}

int ob3d_view_open(const uint8_t *buf, size_t len, ob3d_view *out, ob3d_error *err) {
    uint64_t end = 0, pos, pref_pos = 0;
    uint32_t n = 0;
    long pref_index = -1;
    ob3d_reader r;
    memset(err, 0, sizeof *err);
    memset(out, 0, sizeof *out);
    if (ob3d_check_form(&container, buf, len, &end, err) != 0) return -1;
    /* the headers first, as decode walks them (R4, R27), then PREF, then the rest in order */
    if (ob3d_walk_heads(&container, buf, end, NULL, &n, &pref_index, &pref_pos, err) != 0) return -1;
    default_settings(&out->settings);
    r.buf = buf;
    r.arena = NULL;
    r.err = err;
    r.starved = 0;
    if (pref_index >= 0) {
        r.pos = (size_t)pref_pos + 8u;
        r.end = r.limit = r.pos + ob3d_get_be32(buf + pref_pos + 4);
        if (view_pref(&r, pref_pos + 8u, &out->settings) != 0) return -1;
    }
    for (pos = 12; pos < end;) {
        uint32_t size = ob3d_get_be32(buf + pos + 4);
        const chunk_entry *e = entry_by_id(buf + pos);
        if (e != NULL && !ob3d_is_pref(&container, buf + pos)) {
            r.pos = (size_t)pos + 8u;
            r.end = r.limit = r.pos + size;
            if (checker_of(e->kind)(&r, &out->settings) != 0) return -1;
        }
        pos += 8u + size + (size & 1u);
    }
    out->buf = buf;
    out->len = len;
    out->chunk_count = n;
    return 0;
}

ob3d_record_cursor ob3d_record_cursor_start(void) {
    ob3d_record_cursor c;
    memset(&c, 0, sizeof c);
    return c;
}

int ob3d_view_chunk(const ob3d_view *v, size_t *cursor, ob3d_chunk_view *out) {
    size_t pos = *cursor ? *cursor : 12u;
    const chunk_entry *e;
    if (pos >= v->len) return 0;
    memcpy(out->id, v->buf + pos, 4);
    out->size = ob3d_get_be32(v->buf + pos + 4);
    out->body = v->buf + pos + 8;
    out->offset = pos;
    out->count = 0;
    e = entry_by_id(v->buf + pos);
    out->kind = e != NULL ? e->kind : OB3D_CHUNK_RAW;
    switch (out->kind) {
    case OB3D_CHUNK_MACR:
        out->count = ob3d_get_be32(out->body);
        break;
    case OB3D_CHUNK_SBAS:
        out->count = ob3d_get_be32(out->body);
        break;
    case OB3D_CHUNK_TRGB:
        out->count = ob3d_get_be32(out->body);
        break;
    case OB3D_CHUNK_VERT:
        out->count = ob3d_get_be32(out->body);
        break;
    case OB3D_CHUNK_EDGE:
        out->count = ob3d_get_be32(out->body);
        break;
    case OB3D_CHUNK_SPLN:
        out->count = ob3d_get_be32(out->body);
        break;
    case OB3D_CHUNK_PRIM:
        out->count = ob3d_get_be32(out->body);
        break;
    case OB3D_CHUNK_HIER:
        out->count = ob3d_get_be32(out->body);
        break;
    case OB3D_CHUNK_ATTR:
        out->count = ob3d_get_be32(out->body);
        break;
    case OB3D_CHUNK_TXTR:
        out->count = ob3d_get_be32(out->body);
        break;
    case OB3D_CHUNK_OBSV:
        out->count = ob3d_get_be32(out->body);
        break;
    case OB3D_CHUNK_DISP:
        out->count = ob3d_get_be32(out->body);
        break;
    default:
        break;
    }
    *cursor = pos + 8u + out->size + (out->size & 1u);
    return 1;
}

/* ------------------------------------------------------------ digests */

/* A digest of every value in file order (FNV-1a over the bytes of text, a
 * rotate-and-xor of whole numbers): a view and a decoded document of the same
 * file digest alike (the CLI's `view` and the tests compare them). */
#define OB3D_DIGEST_START UINT64_C(14695981039346656037)

static void dg_bytes(uint64_t *h, const uint8_t *p, size_t n) {
    size_t k;
    for (k = 0; k < n; k++) {
        *h ^= p[k];
        *h *= UINT64_C(1099511628211);
    }
}

/* A whole value at a time, rotated in (order matters, and a rotation and an
 * xor cost a cycle, where a multiply in the chain would be most of a visit). */
static void dg_int(uint64_t *h, int64_t x) { *h = ((*h << 7) | (*h >> 57)) ^ (uint64_t)x; }

static void dg_text(uint64_t *h, const ob3d_text *t) {
    dg_int(h, (int64_t)t->len);
    dg_bytes(h, t->bytes, t->len);
}

static void dg_float(uint64_t *h, const ob3d_float *f) {
    dg_int(h, (int64_t)f->encoding);
    dg_int(h, (int64_t)f->aux);
    if (f->encoding == OB3D_ENC_CHARSTRING) dg_bytes(h, f->v.text, f->aux);
    else dg_int(h, (int64_t)f->v.bits);
}

static void dgd_ob3d_name(uint64_t *h, const struct ob3d_ob3d_name *o) {
    dg_text(h, &o->name);
}

static void dgv_ob3d_name(uint64_t *h, const struct ob3d_ob3d_name_view *o) {
    dg_text(h, &o->name);
}

static void dgd_ob3d_parent(uint64_t *h, const struct ob3d_ob3d_parent *o) {
    dg_int(h, (int64_t)o->parent);
}

static void dgv_ob3d_parent(uint64_t *h, const struct ob3d_ob3d_parent_view *o) {
    dg_int(h, (int64_t)o->parent);
}

static void dgd_ob3d_clone(uint64_t *h, const struct ob3d_ob3d_clone *o) {
    dg_int(h, (int64_t)o->clone);
}

static void dgv_ob3d_clone(uint64_t *h, const struct ob3d_ob3d_clone_view *o) {
    dg_int(h, (int64_t)o->clone);
}

static void dgd_ob3d_rel_surf(uint64_t *h, const struct ob3d_ob3d_rel_surf *o) {
    dg_int(h, (int64_t)o->relsurf);
}

static void dgv_ob3d_rel_surf(uint64_t *h, const struct ob3d_ob3d_rel_surf_view *o) {
    dg_int(h, (int64_t)o->relsurf);
}

static void dgd_ob3d_time_stamp(uint64_t *h, const struct ob3d_ob3d_time_stamp *o) {
    dg_float(h, &o->timestamp);
}

static void dgv_ob3d_time_stamp(uint64_t *h, const struct ob3d_ob3d_time_stamp_view *o) {
    dg_float(h, &o->timestamp);
}

static void dgd_ob3d_cycle(uint64_t *h, const struct ob3d_ob3d_cycle *o) {
    dg_float(h, &o->start);
    dg_float(h, &o->length);
}

static void dgv_ob3d_cycle(uint64_t *h, const struct ob3d_ob3d_cycle_view *o) {
    dg_float(h, &o->start);
    dg_float(h, &o->length);
}

static void dgd_ob3d_interpolation(uint64_t *h, const struct ob3d_ob3d_interpolation *o) {
    dg_int(h, (int64_t)o->status);
}

static void dgv_ob3d_interpolation(uint64_t *h, const struct ob3d_ob3d_interpolation_view *o) {
    dg_int(h, (int64_t)o->status);
}

static void dgd_ob3d_texture(uint64_t *h, const struct ob3d_ob3d_texture *o) {
    dg_int(h, (int64_t)o->texture);
}

static void dgv_ob3d_texture(uint64_t *h, const struct ob3d_ob3d_texture_view *o) {
    dg_int(h, (int64_t)o->texture);
}

static void dgd_ob3d_script(uint64_t *h, const struct ob3d_ob3d_script *o) {
    dg_text(h, &o->name);
}

static void dgv_ob3d_script(uint64_t *h, const struct ob3d_ob3d_script_view *o) {
    dg_text(h, &o->name);
}

static void dgd_vert_position(uint64_t *h, const struct ob3d_vert_position *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->position[k]);
}

static void dgv_vert_position(uint64_t *h, const struct ob3d_vert_position_view *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->position[k]);
}

static void dgd_vert_velocity(uint64_t *h, const struct ob3d_vert_velocity *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->velocity[k]);
}

static void dgv_vert_velocity(uint64_t *h, const struct ob3d_vert_velocity_view *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->velocity[k]);
}

static void dgd_spln_basis(uint64_t *h, const struct ob3d_spln_basis *o) {
    dg_int(h, (int64_t)o->basisnum);
}

static void dgv_spln_basis(uint64_t *h, const struct ob3d_spln_basis_view *o) {
    dg_int(h, (int64_t)o->basisnum);
}

static void dgd_spln_nurb_order(uint64_t *h, const struct ob3d_spln_nurb_order *o) {
    dg_int(h, (int64_t)o->order);
}

static void dgv_spln_nurb_order(uint64_t *h, const struct ob3d_spln_nurb_order_view *o) {
    dg_int(h, (int64_t)o->order);
}

static void dgd_spln_trim_surf(uint64_t *h, const struct ob3d_spln_trim_surf *o) {
    dg_int(h, (int64_t)o->trimsurf);
}

static void dgv_spln_trim_surf(uint64_t *h, const struct ob3d_spln_trim_surf_view *o) {
    dg_int(h, (int64_t)o->trimsurf);
}

static void dgd_spln_nurb_knots(uint64_t *h, const struct ob3d_spln_nurb_knots *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->knots_count);
    for (k = 0; k < o->knots_count; k++) dg_float(h, &o->knots[k]);
}

static void dgv_spln_nurb_knots(uint64_t *h, const struct ob3d_spln_nurb_knots_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->knots.count);
    {
        const uint8_t *at = o->knots.at;
        for (k = 0; k < o->knots.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->knots, &at);
            dg_float(h, &x);
        }
    }
}

static void dgd_spln_nurb_weights(uint64_t *h, const struct ob3d_spln_nurb_weights *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->weights_count);
    for (k = 0; k < o->weights_count; k++) dg_float(h, &o->weights[k]);
}

static void dgv_spln_nurb_weights(uint64_t *h, const struct ob3d_spln_nurb_weights_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->weights.count);
    {
        const uint8_t *at = o->weights.at;
        for (k = 0; k < o->weights.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->weights, &at);
            dg_float(h, &x);
        }
    }
}

static void dgd_prim_points(uint64_t *h, const struct ob3d_prim_points *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->points_count);
    for (k = 0; k < o->points_count; k++) dg_int(h, (int64_t)o->points[k]);
}

static void dgv_prim_points(uint64_t *h, const struct ob3d_prim_points_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->points.count);
    for (k = 0; k < o->points.count; k++) dg_int(h, (int64_t)ob3d_array_u32(&o->points, k));
}

static void dgd_prim_poly_smoothing(uint64_t *h, const struct ob3d_prim_poly_smoothing *o) {
    dg_int(h, (int64_t)o->smoothing);
}

static void dgv_prim_poly_smoothing(uint64_t *h, const struct ob3d_prim_poly_smoothing_view *o) {
    dg_int(h, (int64_t)o->smoothing);
}

static void dgd_prim_surf_basis(uint64_t *h, const struct ob3d_prim_surf_basis *o) {
    dg_int(h, (int64_t)o->ubasis);
    dg_int(h, (int64_t)o->vbasis);
}

static void dgv_prim_surf_basis(uint64_t *h, const struct ob3d_prim_surf_basis_view *o) {
    dg_int(h, (int64_t)o->ubasis);
    dg_int(h, (int64_t)o->vbasis);
}

static void dgd_prim_nurb_order(uint64_t *h, const struct ob3d_prim_nurb_order *o) {
    dg_int(h, (int64_t)o->uorder);
    dg_int(h, (int64_t)o->vorder);
}

static void dgv_prim_nurb_order(uint64_t *h, const struct ob3d_prim_nurb_order_view *o) {
    dg_int(h, (int64_t)o->uorder);
    dg_int(h, (int64_t)o->vorder);
}

static void dgd_prim_contours(uint64_t *h, const struct ob3d_prim_contours *o) {
    dg_int(h, (int64_t)o->ucon);
    dg_int(h, (int64_t)o->vcon);
}

static void dgv_prim_contours(uint64_t *h, const struct ob3d_prim_contours_view *o) {
    dg_int(h, (int64_t)o->ucon);
    dg_int(h, (int64_t)o->vcon);
}

static void dgd_prim_nurb_knots(uint64_t *h, const struct ob3d_prim_nurb_knots *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->uknots_count);
    for (k = 0; k < o->uknots_count; k++) dg_float(h, &o->uknots[k]);
    dg_int(h, (int64_t)o->vknots_count);
    for (k = 0; k < o->vknots_count; k++) dg_float(h, &o->vknots[k]);
}

static void dgv_prim_nurb_knots(uint64_t *h, const struct ob3d_prim_nurb_knots_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->uknots.count);
    {
        const uint8_t *at = o->uknots.at;
        for (k = 0; k < o->uknots.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->uknots, &at);
            dg_float(h, &x);
        }
    }
    dg_int(h, (int64_t)o->vknots.count);
    {
        const uint8_t *at = o->vknots.at;
        for (k = 0; k < o->vknots.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->vknots, &at);
            dg_float(h, &x);
        }
    }
}

static void dgd_prim_nurb_weights(uint64_t *h, const struct ob3d_prim_nurb_weights *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->weights_count);
    for (k = 0; k < o->weights_count; k++) dg_float(h, &o->weights[k]);
}

static void dgv_prim_nurb_weights(uint64_t *h, const struct ob3d_prim_nurb_weights_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->weights.count);
    {
        const uint8_t *at = o->weights.at;
        for (k = 0; k < o->weights.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->weights, &at);
            dg_float(h, &x);
        }
    }
}

static void dgd_prim_texture_space(uint64_t *h, const struct ob3d_prim_texture_space *o) {
    dg_float(h, &o->umin);
    dg_float(h, &o->vmin);
    dg_float(h, &o->umax);
    dg_float(h, &o->vmax);
}

static void dgv_prim_texture_space(uint64_t *h, const struct ob3d_prim_texture_space_view *o) {
    dg_float(h, &o->umin);
    dg_float(h, &o->vmin);
    dg_float(h, &o->umax);
    dg_float(h, &o->vmax);
}

static void dgd_prim_prism(uint64_t *h, const struct ob3d_prim_prism *o) {
    dg_int(h, (int64_t)o->hierindex);
}

static void dgv_prim_prism(uint64_t *h, const struct ob3d_prim_prism_view *o) {
    dg_int(h, (int64_t)o->hierindex);
}

static void dgd_prim_surface_revolution(uint64_t *h, const struct ob3d_prim_surface_revolution *o) {
    dg_int(h, (int64_t)o->axis);
    dg_float(h, &o->anglerev);
}

static void dgv_prim_surface_revolution(uint64_t *h, const struct ob3d_prim_surface_revolution_view *o) {
    dg_int(h, (int64_t)o->axis);
    dg_float(h, &o->anglerev);
}

static void dgd_prim_semi_infinite_space(uint64_t *h, const struct ob3d_prim_semi_infinite_space *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->vec_1[k]);
    for (k = 0; k < 3u; k++) dg_float(h, &o->vec_2[k]);
}

static void dgv_prim_semi_infinite_space(uint64_t *h, const struct ob3d_prim_semi_infinite_space_view *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->vec_1[k]);
    for (k = 0; k < 3u; k++) dg_float(h, &o->vec_2[k]);
}

static void dgd_prim_ri_sphere(uint64_t *h, const struct ob3d_prim_ri_sphere *o) {
    dg_float(h, &o->radius);
    dg_float(h, &o->zmin);
    dg_float(h, &o->zmax);
    dg_float(h, &o->thetamax);
}

static void dgv_prim_ri_sphere(uint64_t *h, const struct ob3d_prim_ri_sphere_view *o) {
    dg_float(h, &o->radius);
    dg_float(h, &o->zmin);
    dg_float(h, &o->zmax);
    dg_float(h, &o->thetamax);
}

static void dgd_prim_ri_cone(uint64_t *h, const struct ob3d_prim_ri_cone *o) {
    dg_float(h, &o->radius);
    dg_float(h, &o->height);
    dg_float(h, &o->thetamax);
}

static void dgv_prim_ri_cone(uint64_t *h, const struct ob3d_prim_ri_cone_view *o) {
    dg_float(h, &o->radius);
    dg_float(h, &o->height);
    dg_float(h, &o->thetamax);
}

static void dgd_prim_ri_disk(uint64_t *h, const struct ob3d_prim_ri_disk *o) {
    dg_float(h, &o->radius);
    dg_float(h, &o->height);
    dg_float(h, &o->thetamax);
}

static void dgv_prim_ri_disk(uint64_t *h, const struct ob3d_prim_ri_disk_view *o) {
    dg_float(h, &o->radius);
    dg_float(h, &o->height);
    dg_float(h, &o->thetamax);
}

static void dgd_prim_ri_cylinder(uint64_t *h, const struct ob3d_prim_ri_cylinder *o) {
    dg_float(h, &o->radius);
    dg_float(h, &o->zmin);
    dg_float(h, &o->zmax);
    dg_float(h, &o->thetamax);
}

static void dgv_prim_ri_cylinder(uint64_t *h, const struct ob3d_prim_ri_cylinder_view *o) {
    dg_float(h, &o->radius);
    dg_float(h, &o->zmin);
    dg_float(h, &o->zmax);
    dg_float(h, &o->thetamax);
}

static void dgd_prim_hyperboloid(uint64_t *h, const struct ob3d_prim_hyperboloid *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->point_1[k]);
    for (k = 0; k < 3u; k++) dg_float(h, &o->point_2[k]);
    dg_float(h, &o->thetamax);
}

static void dgv_prim_hyperboloid(uint64_t *h, const struct ob3d_prim_hyperboloid_view *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->point_1[k]);
    for (k = 0; k < 3u; k++) dg_float(h, &o->point_2[k]);
    dg_float(h, &o->thetamax);
}

static void dgd_prim_ri_paraboloid(uint64_t *h, const struct ob3d_prim_ri_paraboloid *o) {
    dg_float(h, &o->radiusmax);
    dg_float(h, &o->zmin);
    dg_float(h, &o->zmax);
    dg_float(h, &o->thetamax);
}

static void dgv_prim_ri_paraboloid(uint64_t *h, const struct ob3d_prim_ri_paraboloid_view *o) {
    dg_float(h, &o->radiusmax);
    dg_float(h, &o->zmin);
    dg_float(h, &o->zmax);
    dg_float(h, &o->thetamax);
}

static void dgd_prim_ri_torus(uint64_t *h, const struct ob3d_prim_ri_torus *o) {
    dg_float(h, &o->majorrad);
    dg_float(h, &o->minorrad);
    dg_float(h, &o->phimin);
    dg_float(h, &o->phimax);
    dg_float(h, &o->thetamax);
}

static void dgv_prim_ri_torus(uint64_t *h, const struct ob3d_prim_ri_torus_view *o) {
    dg_float(h, &o->majorrad);
    dg_float(h, &o->minorrad);
    dg_float(h, &o->phimin);
    dg_float(h, &o->phimax);
    dg_float(h, &o->thetamax);
}

static void dgd_hier_type(uint64_t *h, const struct ob3d_hier_type *o) {
    dg_int(h, (int64_t)o->type);
}

static void dgv_hier_type(uint64_t *h, const struct ob3d_hier_type_view *o) {
    dg_int(h, (int64_t)o->type);
}

static void dgd_hier_custom_type_name(uint64_t *h, const struct ob3d_hier_custom_type_name *o) {
    dg_text(h, &o->name);
}

static void dgv_hier_custom_type_name(uint64_t *h, const struct ob3d_hier_custom_type_name_view *o) {
    dg_text(h, &o->name);
}

static void dgd_hier_hier_status(uint64_t *h, const struct ob3d_hier_hier_status *o) {
    dg_int(h, (int64_t)o->status);
}

static void dgv_hier_hier_status(uint64_t *h, const struct ob3d_hier_hier_status_view *o) {
    dg_int(h, (int64_t)o->status);
}

static void dgd_hier_bounding_box(uint64_t *h, const struct ob3d_hier_bounding_box *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->low[k]);
    for (k = 0; k < 3u; k++) dg_float(h, &o->high[k]);
}

static void dgv_hier_bounding_box(uint64_t *h, const struct ob3d_hier_bounding_box_view *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->low[k]);
    for (k = 0; k < 3u; k++) dg_float(h, &o->high[k]);
}

static void dgd_hier_lamp_type(uint64_t *h, const struct ob3d_hier_lamp_type *o) {
    dg_int(h, (int64_t)o->lamptype);
}

static void dgv_hier_lamp_type(uint64_t *h, const struct ob3d_hier_lamp_type_view *o) {
    dg_int(h, (int64_t)o->lamptype);
}

static void dgd_hier_size(uint64_t *h, const struct ob3d_hier_size *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->size[k]);
}

static void dgv_hier_size(uint64_t *h, const struct ob3d_hier_size_view *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->size[k]);
}

static void dgd_hier_shear(uint64_t *h, const struct ob3d_hier_shear *o) {
    uint32_t k;
    for (k = 0; k < 6u; k++) dg_float(h, &o->shear[k]);
}

static void dgv_hier_shear(uint64_t *h, const struct ob3d_hier_shear_view *o) {
    uint32_t k;
    for (k = 0; k < 6u; k++) dg_float(h, &o->shear[k]);
}

static void dgd_hier_local_origin(uint64_t *h, const struct ob3d_hier_local_origin *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->locorig[k]);
}

static void dgv_hier_local_origin(uint64_t *h, const struct ob3d_hier_local_origin_view *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->locorig[k]);
}

static void dgd_hier_velocity(uint64_t *h, const struct ob3d_hier_velocity *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->velocity[k]);
}

static void dgv_hier_velocity(uint64_t *h, const struct ob3d_hier_velocity_view *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->velocity[k]);
}

static void dgd_hier_axes(uint64_t *h, const struct ob3d_hier_axes *o) {
    uint32_t k;
    for (k = 0; k < 9u; k++) dg_float(h, &o->axes[k]);
}

static void dgv_hier_axes(uint64_t *h, const struct ob3d_hier_axes_view *o) {
    uint32_t k;
    for (k = 0; k < 9u; k++) dg_float(h, &o->axes[k]);
}

static void dgd_hier_ypr_angles(uint64_t *h, const struct ob3d_hier_ypr_angles *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->yprang[k]);
}

static void dgv_hier_ypr_angles(uint64_t *h, const struct ob3d_hier_ypr_angles_view *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->yprang[k]);
}

static void dgd_hier_xyz_angles(uint64_t *h, const struct ob3d_hier_xyz_angles *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->xyzang[k]);
}

static void dgv_hier_xyz_angles(uint64_t *h, const struct ob3d_hier_xyz_angles_view *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->xyzang[k]);
}

static void dgd_hier_translate(uint64_t *h, const struct ob3d_hier_translate *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->trans[k]);
}

static void dgv_hier_translate(uint64_t *h, const struct ob3d_hier_translate_view *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->trans[k]);
}

static void dgd_hier_rel_ypr_angles(uint64_t *h, const struct ob3d_hier_rel_ypr_angles *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->yprang[k]);
}

static void dgv_hier_rel_ypr_angles(uint64_t *h, const struct ob3d_hier_rel_ypr_angles_view *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->yprang[k]);
}

static void dgd_hier_rel_xyz_angles(uint64_t *h, const struct ob3d_hier_rel_xyz_angles *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->xyzang[k]);
}

static void dgv_hier_rel_xyz_angles(uint64_t *h, const struct ob3d_hier_rel_xyz_angles_view *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->xyzang[k]);
}

static void dgd_obsv_observer_hierarchy(uint64_t *h, const struct ob3d_obsv_observer_hierarchy *o) {
    dg_int(h, (int64_t)o->index);
}

static void dgv_obsv_observer_hierarchy(uint64_t *h, const struct ob3d_obsv_observer_hierarchy_view *o) {
    dg_int(h, (int64_t)o->index);
}

static void dgd_obsv_target_hierarchy(uint64_t *h, const struct ob3d_obsv_target_hierarchy *o) {
    dg_int(h, (int64_t)o->index);
}

static void dgv_obsv_target_hierarchy(uint64_t *h, const struct ob3d_obsv_target_hierarchy_view *o) {
    dg_int(h, (int64_t)o->index);
}

static void dgd_obsv_observer(uint64_t *h, const struct ob3d_obsv_observer *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->observer[k]);
}

static void dgv_obsv_observer(uint64_t *h, const struct ob3d_obsv_observer_view *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->observer[k]);
}

static void dgd_obsv_target(uint64_t *h, const struct ob3d_obsv_target *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->target[k]);
}

static void dgv_obsv_target(uint64_t *h, const struct ob3d_obsv_target_view *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->target[k]);
}

static void dgd_obsv_distance(uint64_t *h, const struct ob3d_obsv_distance *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->distance[k]);
}

static void dgv_obsv_distance(uint64_t *h, const struct ob3d_obsv_distance_view *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->distance[k]);
}

static void dgd_obsv_orientation(uint64_t *h, const struct ob3d_obsv_orientation *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->yprang[k]);
}

static void dgv_obsv_orientation(uint64_t *h, const struct ob3d_obsv_orientation_view *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->yprang[k]);
}

static void dgd_obsv_tilt(uint64_t *h, const struct ob3d_obsv_tilt *o) {
    dg_float(h, &o->tilt);
}

static void dgv_obsv_tilt(uint64_t *h, const struct ob3d_obsv_tilt_view *o) {
    dg_float(h, &o->tilt);
}

static void dgd_obsv_field_of_view(uint64_t *h, const struct ob3d_obsv_field_of_view *o) {
    dg_float(h, &o->fieldofview);
}

static void dgv_obsv_field_of_view(uint64_t *h, const struct ob3d_obsv_field_of_view_view *o) {
    dg_float(h, &o->fieldofview);
}

static void dgd_obsv_recording_medium(uint64_t *h, const struct ob3d_obsv_recording_medium *o) {
    dg_float(h, &o->recwidth);
    dg_float(h, &o->recheight);
}

static void dgv_obsv_recording_medium(uint64_t *h, const struct ob3d_obsv_recording_medium_view *o) {
    dg_float(h, &o->recwidth);
    dg_float(h, &o->recheight);
}

static void dgd_obsv_focal_length(uint64_t *h, const struct ob3d_obsv_focal_length *o) {
    dg_float(h, &o->focal_length);
}

static void dgv_obsv_focal_length(uint64_t *h, const struct ob3d_obsv_focal_length_view *o) {
    dg_float(h, &o->focal_length);
}

static void dgd_obsv_aperture(uint64_t *h, const struct ob3d_obsv_aperture *o) {
    dg_float(h, &o->aperture);
}

static void dgv_obsv_aperture(uint64_t *h, const struct ob3d_obsv_aperture_view *o) {
    dg_float(h, &o->aperture);
}

static void dgd_obsv_stop_number(uint64_t *h, const struct ob3d_obsv_stop_number *o) {
    dg_float(h, &o->stopnum);
}

static void dgv_obsv_stop_number(uint64_t *h, const struct ob3d_obsv_stop_number_view *o) {
    dg_float(h, &o->stopnum);
}

static void dgd_obsv_shutter_speed(uint64_t *h, const struct ob3d_obsv_shutter_speed *o) {
    dg_float(h, &o->shutspeed);
}

static void dgv_obsv_shutter_speed(uint64_t *h, const struct ob3d_obsv_shutter_speed_view *o) {
    dg_float(h, &o->shutspeed);
}

static void dgd_obsv_separation(uint64_t *h, const struct ob3d_obsv_separation *o) {
    dg_float(h, &o->separation);
}

static void dgv_obsv_separation(uint64_t *h, const struct ob3d_obsv_separation_view *o) {
    dg_float(h, &o->separation);
}

static void dgd_disp_window_parms(uint64_t *h, const struct ob3d_disp_window_parms *o) {
    dg_int(h, (int64_t)o->left);
    dg_int(h, (int64_t)o->top);
    dg_int(h, (int64_t)o->width);
    dg_int(h, (int64_t)o->height);
}

static void dgv_disp_window_parms(uint64_t *h, const struct ob3d_disp_window_parms_view *o) {
    dg_int(h, (int64_t)o->left);
    dg_int(h, (int64_t)o->top);
    dg_int(h, (int64_t)o->width);
    dg_int(h, (int64_t)o->height);
}

static void dgd_disp_view_status(uint64_t *h, const struct ob3d_disp_view_status *o) {
    dg_int(h, (int64_t)o->viewstatus);
}

static void dgv_disp_view_status(uint64_t *h, const struct ob3d_disp_view_status_view *o) {
    dg_int(h, (int64_t)o->viewstatus);
}

static void dgd_disp_frame_rate(uint64_t *h, const struct ob3d_disp_frame_rate *o) {
    dg_float(h, &o->framerate);
}

static void dgv_disp_frame_rate(uint64_t *h, const struct ob3d_disp_frame_rate_view *o) {
    dg_float(h, &o->framerate);
}

static void dgd_back_ground_texture(uint64_t *h, const struct ob3d_back_ground_texture *o) {
    dg_int(h, (int64_t)o->texindex);
}

static void dgv_back_ground_texture(uint64_t *h, const struct ob3d_back_ground_texture_view *o) {
    dg_int(h, (int64_t)o->texindex);
}

static void dgd_back_sky_texture(uint64_t *h, const struct ob3d_back_sky_texture *o) {
    dg_int(h, (int64_t)o->texindex);
}

static void dgv_back_sky_texture(uint64_t *h, const struct ob3d_back_sky_texture_view *o) {
    dg_int(h, (int64_t)o->texindex);
}

static void dgd_back_enviro_texture(uint64_t *h, const struct ob3d_back_enviro_texture *o) {
    dg_int(h, (int64_t)o->texindex);
}

static void dgv_back_enviro_texture(uint64_t *h, const struct ob3d_back_enviro_texture_view *o) {
    dg_int(h, (int64_t)o->texindex);
}

static void dgd_attr_colour_size(uint64_t *h, const struct ob3d_attr_colour_size *o) {
    dg_int(h, (int64_t)o->cols);
}

static void dgv_attr_colour_size(uint64_t *h, const struct ob3d_attr_colour_size_view *o) {
    dg_int(h, (int64_t)o->cols);
}

static void dgd_attr_diffuse(uint64_t *h, const struct ob3d_attr_diffuse *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->diffuse_count);
    for (k = 0; k < o->diffuse_count; k++) dg_float(h, &o->diffuse[k]);
}

static void dgv_attr_diffuse(uint64_t *h, const struct ob3d_attr_diffuse_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->diffuse.count);
    {
        const uint8_t *at = o->diffuse.at;
        for (k = 0; k < o->diffuse.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->diffuse, &at);
            dg_float(h, &x);
        }
    }
}

static void dgd_attr_reflect(uint64_t *h, const struct ob3d_attr_reflect *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->reflect_count);
    for (k = 0; k < o->reflect_count; k++) dg_float(h, &o->reflect[k]);
}

static void dgv_attr_reflect(uint64_t *h, const struct ob3d_attr_reflect_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->reflect.count);
    {
        const uint8_t *at = o->reflect.at;
        for (k = 0; k < o->reflect.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->reflect, &at);
            dg_float(h, &x);
        }
    }
}

static void dgd_attr_transmit(uint64_t *h, const struct ob3d_attr_transmit *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->transmit_count);
    for (k = 0; k < o->transmit_count; k++) dg_float(h, &o->transmit[k]);
}

static void dgv_attr_transmit(uint64_t *h, const struct ob3d_attr_transmit_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->transmit.count);
    {
        const uint8_t *at = o->transmit.at;
        for (k = 0; k < o->transmit.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->transmit, &at);
            dg_float(h, &x);
        }
    }
}

static void dgd_attr_ambient(uint64_t *h, const struct ob3d_attr_ambient *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->ambient_count);
    for (k = 0; k < o->ambient_count; k++) dg_float(h, &o->ambient[k]);
}

static void dgv_attr_ambient(uint64_t *h, const struct ob3d_attr_ambient_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->ambient.count);
    {
        const uint8_t *at = o->ambient.at;
        for (k = 0; k < o->ambient.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->ambient, &at);
            dg_float(h, &x);
        }
    }
}

static void dgd_attr_illumin(uint64_t *h, const struct ob3d_attr_illumin *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->illumin_count);
    for (k = 0; k < o->illumin_count; k++) dg_float(h, &o->illumin[k]);
}

static void dgv_attr_illumin(uint64_t *h, const struct ob3d_attr_illumin_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->illumin.count);
    {
        const uint8_t *at = o->illumin.at;
        for (k = 0; k < o->illumin.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->illumin, &at);
            dg_float(h, &x);
        }
    }
}

static void dgd_attr_opacity(uint64_t *h, const struct ob3d_attr_opacity *o) {
    dg_float(h, &o->opacity);
}

static void dgv_attr_opacity(uint64_t *h, const struct ob3d_attr_opacity_view *o) {
    dg_float(h, &o->opacity);
}

static void dgd_attr_index_refract(uint64_t *h, const struct ob3d_attr_index_refract *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->indexref_count);
    for (k = 0; k < o->indexref_count; k++) dg_float(h, &o->indexref[k]);
}

static void dgv_attr_index_refract(uint64_t *h, const struct ob3d_attr_index_refract_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->indexref.count);
    {
        const uint8_t *at = o->indexref.at;
        for (k = 0; k < o->indexref.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->indexref, &at);
            dg_float(h, &x);
        }
    }
}

static void dgd_attr_spec_high_light(uint64_t *h, const struct ob3d_attr_spec_high_light *o) {
    dg_float(h, &o->specularpercent);
    dg_float(h, &o->roughness);
}

static void dgv_attr_spec_high_light(uint64_t *h, const struct ob3d_attr_spec_high_light_view *o) {
    dg_float(h, &o->specularpercent);
    dg_float(h, &o->roughness);
}

static void dgd_attr_phong_high_light(uint64_t *h, const struct ob3d_attr_phong_high_light *o) {
    dg_float(h, &o->phongpercent);
    dg_float(h, &o->phongsize);
}

static void dgv_attr_phong_high_light(uint64_t *h, const struct ob3d_attr_phong_high_light_view *o) {
    dg_float(h, &o->phongpercent);
    dg_float(h, &o->phongsize);
}

static void dgd_attr_highlight_colour(uint64_t *h, const struct ob3d_attr_highlight_colour *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->highlight_count);
    for (k = 0; k < o->highlight_count; k++) dg_float(h, &o->highlight[k]);
}

static void dgv_attr_highlight_colour(uint64_t *h, const struct ob3d_attr_highlight_colour_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->highlight.count);
    {
        const uint8_t *at = o->highlight.at;
        for (k = 0; k < o->highlight.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->highlight, &at);
            dg_float(h, &x);
        }
    }
}

static void dgd_attr_light_intensity(uint64_t *h, const struct ob3d_attr_light_intensity *o) {
    dg_float(h, &o->intensity);
}

static void dgv_attr_light_intensity(uint64_t *h, const struct ob3d_attr_light_intensity_view *o) {
    dg_float(h, &o->intensity);
}

static void dgd_attr_light_direction(uint64_t *h, const struct ob3d_attr_light_direction *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->dir[k]);
}

static void dgv_attr_light_direction(uint64_t *h, const struct ob3d_attr_light_direction_view *o) {
    uint32_t k;
    for (k = 0; k < 3u; k++) dg_float(h, &o->dir[k]);
}

static void dgd_attr_cone_light(uint64_t *h, const struct ob3d_attr_cone_light *o) {
    dg_float(h, &o->coneangle);
    dg_float(h, &o->conedeltaangle);
    dg_float(h, &o->beamdistrib);
}

static void dgv_attr_cone_light(uint64_t *h, const struct ob3d_attr_cone_light_view *o) {
    dg_float(h, &o->coneangle);
    dg_float(h, &o->conedeltaangle);
    dg_float(h, &o->beamdistrib);
}

static void dgd_attr_area_light(uint64_t *h, const struct ob3d_attr_area_light *o) {
    dg_int(h, (int64_t)o->width);
    dg_int(h, (int64_t)o->height);
}

static void dgv_attr_area_light(uint64_t *h, const struct ob3d_attr_area_light_view *o) {
    dg_int(h, (int64_t)o->width);
    dg_int(h, (int64_t)o->height);
}

static void dgd_attr_fog(uint64_t *h, const struct ob3d_attr_fog *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->col_count);
    for (k = 0; k < o->col_count; k++) dg_float(h, &o->col[k]);
    dg_float(h, &o->mindist);
}

static void dgv_attr_fog(uint64_t *h, const struct ob3d_attr_fog_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->col.count);
    {
        const uint8_t *at = o->col.at;
        for (k = 0; k < o->col.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->col, &at);
            dg_float(h, &x);
        }
    }
    dg_float(h, &o->mindist);
}

static void dgd_attr_depth_cue(uint64_t *h, const struct ob3d_attr_depth_cue *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->col_count);
    for (k = 0; k < o->col_count; k++) dg_float(h, &o->col[k]);
    dg_float(h, &o->mindist);
    dg_float(h, &o->maxdist);
}

static void dgv_attr_depth_cue(uint64_t *h, const struct ob3d_attr_depth_cue_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->col.count);
    {
        const uint8_t *at = o->col.at;
        for (k = 0; k < o->col.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->col, &at);
            dg_float(h, &x);
        }
    }
    dg_float(h, &o->mindist);
    dg_float(h, &o->maxdist);
}

static void dgd_attr_environ_illumin(uint64_t *h, const struct ob3d_attr_environ_illumin *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->illum_count);
    for (k = 0; k < o->illum_count; k++) dg_float(h, &o->illum[k]);
}

static void dgv_attr_environ_illumin(uint64_t *h, const struct ob3d_attr_environ_illumin_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->illum.count);
    {
        const uint8_t *at = o->illum.at;
        for (k = 0; k < o->illum.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->illum, &at);
            dg_float(h, &x);
        }
    }
}

static void dgd_attr_env_index_refract(uint64_t *h, const struct ob3d_attr_env_index_refract *o) {
    dg_float(h, &o->index);
}

static void dgv_attr_env_index_refract(uint64_t *h, const struct ob3d_attr_env_index_refract_view *o) {
    dg_float(h, &o->index);
}

static void dgd_txtr_default(uint64_t *h, const struct ob3d_txtr_default *o) {
    dg_int(h, (int64_t)o->attindex);
}

static void dgv_txtr_default(uint64_t *h, const struct ob3d_txtr_default_view *o) {
    dg_int(h, (int64_t)o->attindex);
}

static void dgd_txtr_render_type(uint64_t *h, const struct ob3d_txtr_render_type *o) {
    dg_int(h, (int64_t)o->rendertype);
}

static void dgv_txtr_render_type(uint64_t *h, const struct ob3d_txtr_render_type_view *o) {
    dg_int(h, (int64_t)o->rendertype);
}

static void dgd_txtr_space(uint64_t *h, const struct ob3d_txtr_space *o) {
    dg_int(h, (int64_t)o->size);
}

static void dgv_txtr_space(uint64_t *h, const struct ob3d_txtr_space_view *o) {
    dg_int(h, (int64_t)o->size);
}

static void dgd_txtr_bounding_box(uint64_t *h, const struct ob3d_txtr_bounding_box *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->low_count);
    for (k = 0; k < o->low_count; k++) dg_float(h, &o->low[k]);
    dg_int(h, (int64_t)o->high_count);
    for (k = 0; k < o->high_count; k++) dg_float(h, &o->high[k]);
}

static void dgv_txtr_bounding_box(uint64_t *h, const struct ob3d_txtr_bounding_box_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->low.count);
    {
        const uint8_t *at = o->low.at;
        for (k = 0; k < o->low.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->low, &at);
            dg_float(h, &x);
        }
    }
    dg_int(h, (int64_t)o->high.count);
    {
        const uint8_t *at = o->high.at;
        for (k = 0; k < o->high.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->high, &at);
            dg_float(h, &x);
        }
    }
}

static void dgd_txtr_center(uint64_t *h, const struct ob3d_txtr_center *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->cen_count);
    for (k = 0; k < o->cen_count; k++) dg_float(h, &o->cen[k]);
}

static void dgv_txtr_center(uint64_t *h, const struct ob3d_txtr_center_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->cen.count);
    {
        const uint8_t *at = o->cen.at;
        for (k = 0; k < o->cen.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->cen, &at);
            dg_float(h, &x);
        }
    }
}

static void dgd_txtr_bit_map(uint64_t *h, const struct ob3d_txtr_bit_map *o) {
    dg_text(h, &o->name);
    dg_int(h, (int64_t)o->channel);
}

static void dgv_txtr_bit_map(uint64_t *h, const struct ob3d_txtr_bit_map_view *o) {
    dg_text(h, &o->name);
    dg_int(h, (int64_t)o->channel);
}

static void dgd_txtr_checker(uint64_t *h, const struct ob3d_txtr_checker *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->scale_count);
    for (k = 0; k < o->scale_count; k++) dg_float(h, &o->scale[k]);
    for (k = 0; k < 2u; k++) dg_int(h, (int64_t)o->att[k]);
}

static void dgv_txtr_checker(uint64_t *h, const struct ob3d_txtr_checker_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->scale.count);
    {
        const uint8_t *at = o->scale.at;
        for (k = 0; k < o->scale.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->scale, &at);
            dg_float(h, &x);
        }
    }
    for (k = 0; k < 2u; k++) dg_int(h, (int64_t)o->att[k]);
}

static void dgd_txtr_gradient(uint64_t *h, const struct ob3d_txtr_gradient *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->att_count);
    for (k = 0; k < o->att_count; k++) dg_int(h, (int64_t)o->att[k]);
}

static void dgv_txtr_gradient(uint64_t *h, const struct ob3d_txtr_gradient_view *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->att.count);
    for (k = 0; k < o->att.count; k++) dg_int(h, (int64_t)ob3d_array_u32(&o->att, k));
}

static void dgd_txtr_brick(uint64_t *h, const struct ob3d_txtr_brick *o) {
    uint32_t k;
    dg_float(h, &o->mortscale);
    dg_int(h, (int64_t)o->scale_count);
    for (k = 0; k < o->scale_count; k++) dg_float(h, &o->scale[k]);
    for (k = 0; k < 2u; k++) dg_int(h, (int64_t)o->attindex[k]);
}

static void dgv_txtr_brick(uint64_t *h, const struct ob3d_txtr_brick_view *o) {
    uint32_t k;
    dg_float(h, &o->mortscale);
    dg_int(h, (int64_t)o->scale.count);
    {
        const uint8_t *at = o->scale.at;
        for (k = 0; k < o->scale.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->scale, &at);
            dg_float(h, &x);
        }
    }
    for (k = 0; k < 2u; k++) dg_int(h, (int64_t)o->attindex[k]);
}

static void dgd_txtr_wood(uint64_t *h, const struct ob3d_txtr_wood *o) {
    dg_float(h, &o->ringscale);
    dg_int(h, (int64_t)o->lightcolour);
    dg_int(h, (int64_t)o->darkcolour);
}

static void dgv_txtr_wood(uint64_t *h, const struct ob3d_txtr_wood_view *o) {
    dg_float(h, &o->ringscale);
    dg_int(h, (int64_t)o->lightcolour);
    dg_int(h, (int64_t)o->darkcolour);
}

static void dgd_txtr_wave(uint64_t *h, const struct ob3d_txtr_wave *o) {
    dg_int(h, (int64_t)o->displacement);
    dg_float(h, &o->phase);
    dg_float(h, &o->amplitude);
    dg_float(h, &o->wavelength);
    dg_float(h, &o->damping);
}

static void dgv_txtr_wave(uint64_t *h, const struct ob3d_txtr_wave_view *o) {
    dg_int(h, (int64_t)o->displacement);
    dg_float(h, &o->phase);
    dg_float(h, &o->amplitude);
    dg_float(h, &o->wavelength);
    dg_float(h, &o->damping);
}

static void dgd_txtr_bump_map(uint64_t *h, const struct ob3d_txtr_bump_map *o) {
    dg_float(h, &o->minheight);
    dg_float(h, &o->maxheight);
}

static void dgv_txtr_bump_map(uint64_t *h, const struct ob3d_txtr_bump_map_view *o) {
    dg_float(h, &o->minheight);
    dg_float(h, &o->maxheight);
}

static void dg_tags_doc(uint64_t *h, const ob3d_tags *tags) {
    uint32_t k;
    dg_int(h, (int64_t)tags->count);
    for (k = 0; k < tags->count; k++) {
        const ob3d_tag *t = &tags->items[k];
        dg_int(h, (int64_t)t->id);
        switch (t->id) {
        case OB3D_TAG_OB3D_NAME:
            dgd_ob3d_name(h, t->u.ob3d_name);
            break;
        case OB3D_TAG_OB3D_PARENT:
            dgd_ob3d_parent(h, t->u.ob3d_parent);
            break;
        case OB3D_TAG_OB3D_CLONE:
            dgd_ob3d_clone(h, t->u.ob3d_clone);
            break;
        case OB3D_TAG_OB3D_REL_SURF:
            dgd_ob3d_rel_surf(h, t->u.ob3d_rel_surf);
            break;
        case OB3D_TAG_OB3D_TIME_STAMP:
            dgd_ob3d_time_stamp(h, t->u.ob3d_time_stamp);
            break;
        case OB3D_TAG_OB3D_CYCLE:
            dgd_ob3d_cycle(h, t->u.ob3d_cycle);
            break;
        case OB3D_TAG_OB3D_INTERPOLATION:
            dgd_ob3d_interpolation(h, t->u.ob3d_interpolation);
            break;
        case OB3D_TAG_OB3D_TEXTURE:
            dgd_ob3d_texture(h, t->u.ob3d_texture);
            break;
        case OB3D_TAG_OB3D_SCRIPT:
            dgd_ob3d_script(h, t->u.ob3d_script);
            break;
        case OB3D_TAG_VERT_POSITION:
            dgd_vert_position(h, t->u.vert_position);
            break;
        case OB3D_TAG_VERT_VELOCITY:
            dgd_vert_velocity(h, t->u.vert_velocity);
            break;
        case OB3D_TAG_SPLN_BASIS:
            dgd_spln_basis(h, t->u.spln_basis);
            break;
        case OB3D_TAG_SPLN_NURB_ORDER:
            dgd_spln_nurb_order(h, t->u.spln_nurb_order);
            break;
        case OB3D_TAG_SPLN_TRIM_SURF:
            dgd_spln_trim_surf(h, t->u.spln_trim_surf);
            break;
        case OB3D_TAG_SPLN_NURB_KNOTS:
            dgd_spln_nurb_knots(h, t->u.spln_nurb_knots);
            break;
        case OB3D_TAG_SPLN_NURB_WEIGHTS:
            dgd_spln_nurb_weights(h, t->u.spln_nurb_weights);
            break;
        case OB3D_TAG_PRIM_POINTS:
            dgd_prim_points(h, t->u.prim_points);
            break;
        case OB3D_TAG_PRIM_POLY_SMOOTHING:
            dgd_prim_poly_smoothing(h, t->u.prim_poly_smoothing);
            break;
        case OB3D_TAG_PRIM_SURF_BASIS:
            dgd_prim_surf_basis(h, t->u.prim_surf_basis);
            break;
        case OB3D_TAG_PRIM_NURB_ORDER:
            dgd_prim_nurb_order(h, t->u.prim_nurb_order);
            break;
        case OB3D_TAG_PRIM_CONTOURS:
            dgd_prim_contours(h, t->u.prim_contours);
            break;
        case OB3D_TAG_PRIM_NURB_KNOTS:
            dgd_prim_nurb_knots(h, t->u.prim_nurb_knots);
            break;
        case OB3D_TAG_PRIM_NURB_WEIGHTS:
            dgd_prim_nurb_weights(h, t->u.prim_nurb_weights);
            break;
        case OB3D_TAG_PRIM_TEXTURE_SPACE:
            dgd_prim_texture_space(h, t->u.prim_texture_space);
            break;
        case OB3D_TAG_PRIM_PRISM:
            dgd_prim_prism(h, t->u.prim_prism);
            break;
        case OB3D_TAG_PRIM_SURFACE_REVOLUTION:
            dgd_prim_surface_revolution(h, t->u.prim_surface_revolution);
            break;
        case OB3D_TAG_PRIM_SEMI_INFINITE_SPACE:
            dgd_prim_semi_infinite_space(h, t->u.prim_semi_infinite_space);
            break;
        case OB3D_TAG_PRIM_RI_SPHERE:
            dgd_prim_ri_sphere(h, t->u.prim_ri_sphere);
            break;
        case OB3D_TAG_PRIM_RI_CONE:
            dgd_prim_ri_cone(h, t->u.prim_ri_cone);
            break;
        case OB3D_TAG_PRIM_RI_DISK:
            dgd_prim_ri_disk(h, t->u.prim_ri_disk);
            break;
        case OB3D_TAG_PRIM_RI_CYLINDER:
            dgd_prim_ri_cylinder(h, t->u.prim_ri_cylinder);
            break;
        case OB3D_TAG_PRIM_HYPERBOLOID:
            dgd_prim_hyperboloid(h, t->u.prim_hyperboloid);
            break;
        case OB3D_TAG_PRIM_RI_PARABOLOID:
            dgd_prim_ri_paraboloid(h, t->u.prim_ri_paraboloid);
            break;
        case OB3D_TAG_PRIM_RI_TORUS:
            dgd_prim_ri_torus(h, t->u.prim_ri_torus);
            break;
        case OB3D_TAG_HIER_TYPE:
            dgd_hier_type(h, t->u.hier_type);
            break;
        case OB3D_TAG_HIER_CUSTOM_TYPE_NAME:
            dgd_hier_custom_type_name(h, t->u.hier_custom_type_name);
            break;
        case OB3D_TAG_HIER_HIER_STATUS:
            dgd_hier_hier_status(h, t->u.hier_hier_status);
            break;
        case OB3D_TAG_HIER_BOUNDING_BOX:
            dgd_hier_bounding_box(h, t->u.hier_bounding_box);
            break;
        case OB3D_TAG_HIER_LAMP_TYPE:
            dgd_hier_lamp_type(h, t->u.hier_lamp_type);
            break;
        case OB3D_TAG_HIER_SIZE:
            dgd_hier_size(h, t->u.hier_size);
            break;
        case OB3D_TAG_HIER_SHEAR:
            dgd_hier_shear(h, t->u.hier_shear);
            break;
        case OB3D_TAG_HIER_LOCAL_ORIGIN:
            dgd_hier_local_origin(h, t->u.hier_local_origin);
            break;
        case OB3D_TAG_HIER_VELOCITY:
            dgd_hier_velocity(h, t->u.hier_velocity);
            break;
        case OB3D_TAG_HIER_AXES:
            dgd_hier_axes(h, t->u.hier_axes);
            break;
        case OB3D_TAG_HIER_YPR_ANGLES:
            dgd_hier_ypr_angles(h, t->u.hier_ypr_angles);
            break;
        case OB3D_TAG_HIER_XYZ_ANGLES:
            dgd_hier_xyz_angles(h, t->u.hier_xyz_angles);
            break;
        case OB3D_TAG_HIER_TRANSLATE:
            dgd_hier_translate(h, t->u.hier_translate);
            break;
        case OB3D_TAG_HIER_REL_YPR_ANGLES:
            dgd_hier_rel_ypr_angles(h, t->u.hier_rel_ypr_angles);
            break;
        case OB3D_TAG_HIER_REL_XYZ_ANGLES:
            dgd_hier_rel_xyz_angles(h, t->u.hier_rel_xyz_angles);
            break;
        case OB3D_TAG_OBSV_OBSERVER_HIERARCHY:
            dgd_obsv_observer_hierarchy(h, t->u.obsv_observer_hierarchy);
            break;
        case OB3D_TAG_OBSV_TARGET_HIERARCHY:
            dgd_obsv_target_hierarchy(h, t->u.obsv_target_hierarchy);
            break;
        case OB3D_TAG_OBSV_OBSERVER:
            dgd_obsv_observer(h, t->u.obsv_observer);
            break;
        case OB3D_TAG_OBSV_TARGET:
            dgd_obsv_target(h, t->u.obsv_target);
            break;
        case OB3D_TAG_OBSV_DISTANCE:
            dgd_obsv_distance(h, t->u.obsv_distance);
            break;
        case OB3D_TAG_OBSV_ORIENTATION:
            dgd_obsv_orientation(h, t->u.obsv_orientation);
            break;
        case OB3D_TAG_OBSV_TILT:
            dgd_obsv_tilt(h, t->u.obsv_tilt);
            break;
        case OB3D_TAG_OBSV_FIELD_OF_VIEW:
            dgd_obsv_field_of_view(h, t->u.obsv_field_of_view);
            break;
        case OB3D_TAG_OBSV_RECORDING_MEDIUM:
            dgd_obsv_recording_medium(h, t->u.obsv_recording_medium);
            break;
        case OB3D_TAG_OBSV_FOCAL_LENGTH:
            dgd_obsv_focal_length(h, t->u.obsv_focal_length);
            break;
        case OB3D_TAG_OBSV_APERTURE:
            dgd_obsv_aperture(h, t->u.obsv_aperture);
            break;
        case OB3D_TAG_OBSV_STOP_NUMBER:
            dgd_obsv_stop_number(h, t->u.obsv_stop_number);
            break;
        case OB3D_TAG_OBSV_SHUTTER_SPEED:
            dgd_obsv_shutter_speed(h, t->u.obsv_shutter_speed);
            break;
        case OB3D_TAG_OBSV_SEPARATION:
            dgd_obsv_separation(h, t->u.obsv_separation);
            break;
        case OB3D_TAG_DISP_WINDOW_PARMS:
            dgd_disp_window_parms(h, t->u.disp_window_parms);
            break;
        case OB3D_TAG_DISP_VIEW_STATUS:
            dgd_disp_view_status(h, t->u.disp_view_status);
            break;
        case OB3D_TAG_DISP_FRAME_RATE:
            dgd_disp_frame_rate(h, t->u.disp_frame_rate);
            break;
        case OB3D_TAG_BACK_GROUND_TEXTURE:
            dgd_back_ground_texture(h, t->u.back_ground_texture);
            break;
        case OB3D_TAG_BACK_SKY_TEXTURE:
            dgd_back_sky_texture(h, t->u.back_sky_texture);
            break;
        case OB3D_TAG_BACK_ENVIRO_TEXTURE:
            dgd_back_enviro_texture(h, t->u.back_enviro_texture);
            break;
        case OB3D_TAG_ATTR_COLOUR_SIZE:
            dgd_attr_colour_size(h, t->u.attr_colour_size);
            break;
        case OB3D_TAG_ATTR_DIFFUSE:
            dgd_attr_diffuse(h, t->u.attr_diffuse);
            break;
        case OB3D_TAG_ATTR_REFLECT:
            dgd_attr_reflect(h, t->u.attr_reflect);
            break;
        case OB3D_TAG_ATTR_TRANSMIT:
            dgd_attr_transmit(h, t->u.attr_transmit);
            break;
        case OB3D_TAG_ATTR_AMBIENT:
            dgd_attr_ambient(h, t->u.attr_ambient);
            break;
        case OB3D_TAG_ATTR_ILLUMIN:
            dgd_attr_illumin(h, t->u.attr_illumin);
            break;
        case OB3D_TAG_ATTR_OPACITY:
            dgd_attr_opacity(h, t->u.attr_opacity);
            break;
        case OB3D_TAG_ATTR_INDEX_REFRACT:
            dgd_attr_index_refract(h, t->u.attr_index_refract);
            break;
        case OB3D_TAG_ATTR_SPEC_HIGH_LIGHT:
            dgd_attr_spec_high_light(h, t->u.attr_spec_high_light);
            break;
        case OB3D_TAG_ATTR_PHONG_HIGH_LIGHT:
            dgd_attr_phong_high_light(h, t->u.attr_phong_high_light);
            break;
        case OB3D_TAG_ATTR_HIGHLIGHT_COLOUR:
            dgd_attr_highlight_colour(h, t->u.attr_highlight_colour);
            break;
        case OB3D_TAG_ATTR_LIGHT_INTENSITY:
            dgd_attr_light_intensity(h, t->u.attr_light_intensity);
            break;
        case OB3D_TAG_ATTR_LIGHT_DIRECTION:
            dgd_attr_light_direction(h, t->u.attr_light_direction);
            break;
        case OB3D_TAG_ATTR_CONE_LIGHT:
            dgd_attr_cone_light(h, t->u.attr_cone_light);
            break;
        case OB3D_TAG_ATTR_AREA_LIGHT:
            dgd_attr_area_light(h, t->u.attr_area_light);
            break;
        case OB3D_TAG_ATTR_FOG:
            dgd_attr_fog(h, t->u.attr_fog);
            break;
        case OB3D_TAG_ATTR_DEPTH_CUE:
            dgd_attr_depth_cue(h, t->u.attr_depth_cue);
            break;
        case OB3D_TAG_ATTR_ENVIRON_ILLUMIN:
            dgd_attr_environ_illumin(h, t->u.attr_environ_illumin);
            break;
        case OB3D_TAG_ATTR_ENV_INDEX_REFRACT:
            dgd_attr_env_index_refract(h, t->u.attr_env_index_refract);
            break;
        case OB3D_TAG_TXTR_DEFAULT:
            dgd_txtr_default(h, t->u.txtr_default);
            break;
        case OB3D_TAG_TXTR_RENDER_TYPE:
            dgd_txtr_render_type(h, t->u.txtr_render_type);
            break;
        case OB3D_TAG_TXTR_SPACE:
            dgd_txtr_space(h, t->u.txtr_space);
            break;
        case OB3D_TAG_TXTR_BOUNDING_BOX:
            dgd_txtr_bounding_box(h, t->u.txtr_bounding_box);
            break;
        case OB3D_TAG_TXTR_CENTER:
            dgd_txtr_center(h, t->u.txtr_center);
            break;
        case OB3D_TAG_TXTR_BIT_MAP:
            dgd_txtr_bit_map(h, t->u.txtr_bit_map);
            break;
        case OB3D_TAG_TXTR_CHECKER:
            dgd_txtr_checker(h, t->u.txtr_checker);
            break;
        case OB3D_TAG_TXTR_GRADIENT:
            dgd_txtr_gradient(h, t->u.txtr_gradient);
            break;
        case OB3D_TAG_TXTR_BRICK:
            dgd_txtr_brick(h, t->u.txtr_brick);
            break;
        case OB3D_TAG_TXTR_WOOD:
            dgd_txtr_wood(h, t->u.txtr_wood);
            break;
        case OB3D_TAG_TXTR_WAVE:
            dgd_txtr_wave(h, t->u.txtr_wave);
            break;
        case OB3D_TAG_TXTR_BUMP_MAP:
            dgd_txtr_bump_map(h, t->u.txtr_bump_map);
            break;
        default:
            break;
        }
    }
}

static void dg_tags_view(uint64_t *h, const ob3d_view *v, const ob3d_tags_view *list) {
    ob3d_tags_view tags = *list;
    ob3d_tag_view t;
    dg_int(h, (int64_t)tags.count);
    while (ob3d_view_tag(v, &tags, &t)) {
        dg_int(h, (int64_t)t.id);
        switch (t.id) {
        case OB3D_TAG_OB3D_NAME:
            dgv_ob3d_name(h, &t.u.ob3d_name);
            break;
        case OB3D_TAG_OB3D_PARENT:
            dgv_ob3d_parent(h, &t.u.ob3d_parent);
            break;
        case OB3D_TAG_OB3D_CLONE:
            dgv_ob3d_clone(h, &t.u.ob3d_clone);
            break;
        case OB3D_TAG_OB3D_REL_SURF:
            dgv_ob3d_rel_surf(h, &t.u.ob3d_rel_surf);
            break;
        case OB3D_TAG_OB3D_TIME_STAMP:
            dgv_ob3d_time_stamp(h, &t.u.ob3d_time_stamp);
            break;
        case OB3D_TAG_OB3D_CYCLE:
            dgv_ob3d_cycle(h, &t.u.ob3d_cycle);
            break;
        case OB3D_TAG_OB3D_INTERPOLATION:
            dgv_ob3d_interpolation(h, &t.u.ob3d_interpolation);
            break;
        case OB3D_TAG_OB3D_TEXTURE:
            dgv_ob3d_texture(h, &t.u.ob3d_texture);
            break;
        case OB3D_TAG_OB3D_SCRIPT:
            dgv_ob3d_script(h, &t.u.ob3d_script);
            break;
        case OB3D_TAG_VERT_POSITION:
            dgv_vert_position(h, &t.u.vert_position);
            break;
        case OB3D_TAG_VERT_VELOCITY:
            dgv_vert_velocity(h, &t.u.vert_velocity);
            break;
        case OB3D_TAG_SPLN_BASIS:
            dgv_spln_basis(h, &t.u.spln_basis);
            break;
        case OB3D_TAG_SPLN_NURB_ORDER:
            dgv_spln_nurb_order(h, &t.u.spln_nurb_order);
            break;
        case OB3D_TAG_SPLN_TRIM_SURF:
            dgv_spln_trim_surf(h, &t.u.spln_trim_surf);
            break;
        case OB3D_TAG_SPLN_NURB_KNOTS:
            dgv_spln_nurb_knots(h, &t.u.spln_nurb_knots);
            break;
        case OB3D_TAG_SPLN_NURB_WEIGHTS:
            dgv_spln_nurb_weights(h, &t.u.spln_nurb_weights);
            break;
        case OB3D_TAG_PRIM_POINTS:
            dgv_prim_points(h, &t.u.prim_points);
            break;
        case OB3D_TAG_PRIM_POLY_SMOOTHING:
            dgv_prim_poly_smoothing(h, &t.u.prim_poly_smoothing);
            break;
        case OB3D_TAG_PRIM_SURF_BASIS:
            dgv_prim_surf_basis(h, &t.u.prim_surf_basis);
            break;
        case OB3D_TAG_PRIM_NURB_ORDER:
            dgv_prim_nurb_order(h, &t.u.prim_nurb_order);
            break;
        case OB3D_TAG_PRIM_CONTOURS:
            dgv_prim_contours(h, &t.u.prim_contours);
            break;
        case OB3D_TAG_PRIM_NURB_KNOTS:
            dgv_prim_nurb_knots(h, &t.u.prim_nurb_knots);
            break;
        case OB3D_TAG_PRIM_NURB_WEIGHTS:
            dgv_prim_nurb_weights(h, &t.u.prim_nurb_weights);
            break;
        case OB3D_TAG_PRIM_TEXTURE_SPACE:
            dgv_prim_texture_space(h, &t.u.prim_texture_space);
            break;
        case OB3D_TAG_PRIM_PRISM:
            dgv_prim_prism(h, &t.u.prim_prism);
            break;
        case OB3D_TAG_PRIM_SURFACE_REVOLUTION:
            dgv_prim_surface_revolution(h, &t.u.prim_surface_revolution);
            break;
        case OB3D_TAG_PRIM_SEMI_INFINITE_SPACE:
            dgv_prim_semi_infinite_space(h, &t.u.prim_semi_infinite_space);
            break;
        case OB3D_TAG_PRIM_RI_SPHERE:
            dgv_prim_ri_sphere(h, &t.u.prim_ri_sphere);
            break;
        case OB3D_TAG_PRIM_RI_CONE:
            dgv_prim_ri_cone(h, &t.u.prim_ri_cone);
            break;
        case OB3D_TAG_PRIM_RI_DISK:
            dgv_prim_ri_disk(h, &t.u.prim_ri_disk);
            break;
        case OB3D_TAG_PRIM_RI_CYLINDER:
            dgv_prim_ri_cylinder(h, &t.u.prim_ri_cylinder);
            break;
        case OB3D_TAG_PRIM_HYPERBOLOID:
            dgv_prim_hyperboloid(h, &t.u.prim_hyperboloid);
            break;
        case OB3D_TAG_PRIM_RI_PARABOLOID:
            dgv_prim_ri_paraboloid(h, &t.u.prim_ri_paraboloid);
            break;
        case OB3D_TAG_PRIM_RI_TORUS:
            dgv_prim_ri_torus(h, &t.u.prim_ri_torus);
            break;
        case OB3D_TAG_HIER_TYPE:
            dgv_hier_type(h, &t.u.hier_type);
            break;
        case OB3D_TAG_HIER_CUSTOM_TYPE_NAME:
            dgv_hier_custom_type_name(h, &t.u.hier_custom_type_name);
            break;
        case OB3D_TAG_HIER_HIER_STATUS:
            dgv_hier_hier_status(h, &t.u.hier_hier_status);
            break;
        case OB3D_TAG_HIER_BOUNDING_BOX:
            dgv_hier_bounding_box(h, &t.u.hier_bounding_box);
            break;
        case OB3D_TAG_HIER_LAMP_TYPE:
            dgv_hier_lamp_type(h, &t.u.hier_lamp_type);
            break;
        case OB3D_TAG_HIER_SIZE:
            dgv_hier_size(h, &t.u.hier_size);
            break;
        case OB3D_TAG_HIER_SHEAR:
            dgv_hier_shear(h, &t.u.hier_shear);
            break;
        case OB3D_TAG_HIER_LOCAL_ORIGIN:
            dgv_hier_local_origin(h, &t.u.hier_local_origin);
            break;
        case OB3D_TAG_HIER_VELOCITY:
            dgv_hier_velocity(h, &t.u.hier_velocity);
            break;
        case OB3D_TAG_HIER_AXES:
            dgv_hier_axes(h, &t.u.hier_axes);
            break;
        case OB3D_TAG_HIER_YPR_ANGLES:
            dgv_hier_ypr_angles(h, &t.u.hier_ypr_angles);
            break;
        case OB3D_TAG_HIER_XYZ_ANGLES:
            dgv_hier_xyz_angles(h, &t.u.hier_xyz_angles);
            break;
        case OB3D_TAG_HIER_TRANSLATE:
            dgv_hier_translate(h, &t.u.hier_translate);
            break;
        case OB3D_TAG_HIER_REL_YPR_ANGLES:
            dgv_hier_rel_ypr_angles(h, &t.u.hier_rel_ypr_angles);
            break;
        case OB3D_TAG_HIER_REL_XYZ_ANGLES:
            dgv_hier_rel_xyz_angles(h, &t.u.hier_rel_xyz_angles);
            break;
        case OB3D_TAG_OBSV_OBSERVER_HIERARCHY:
            dgv_obsv_observer_hierarchy(h, &t.u.obsv_observer_hierarchy);
            break;
        case OB3D_TAG_OBSV_TARGET_HIERARCHY:
            dgv_obsv_target_hierarchy(h, &t.u.obsv_target_hierarchy);
            break;
        case OB3D_TAG_OBSV_OBSERVER:
            dgv_obsv_observer(h, &t.u.obsv_observer);
            break;
        case OB3D_TAG_OBSV_TARGET:
            dgv_obsv_target(h, &t.u.obsv_target);
            break;
        case OB3D_TAG_OBSV_DISTANCE:
            dgv_obsv_distance(h, &t.u.obsv_distance);
            break;
        case OB3D_TAG_OBSV_ORIENTATION:
            dgv_obsv_orientation(h, &t.u.obsv_orientation);
            break;
        case OB3D_TAG_OBSV_TILT:
            dgv_obsv_tilt(h, &t.u.obsv_tilt);
            break;
        case OB3D_TAG_OBSV_FIELD_OF_VIEW:
            dgv_obsv_field_of_view(h, &t.u.obsv_field_of_view);
            break;
        case OB3D_TAG_OBSV_RECORDING_MEDIUM:
            dgv_obsv_recording_medium(h, &t.u.obsv_recording_medium);
            break;
        case OB3D_TAG_OBSV_FOCAL_LENGTH:
            dgv_obsv_focal_length(h, &t.u.obsv_focal_length);
            break;
        case OB3D_TAG_OBSV_APERTURE:
            dgv_obsv_aperture(h, &t.u.obsv_aperture);
            break;
        case OB3D_TAG_OBSV_STOP_NUMBER:
            dgv_obsv_stop_number(h, &t.u.obsv_stop_number);
            break;
        case OB3D_TAG_OBSV_SHUTTER_SPEED:
            dgv_obsv_shutter_speed(h, &t.u.obsv_shutter_speed);
            break;
        case OB3D_TAG_OBSV_SEPARATION:
            dgv_obsv_separation(h, &t.u.obsv_separation);
            break;
        case OB3D_TAG_DISP_WINDOW_PARMS:
            dgv_disp_window_parms(h, &t.u.disp_window_parms);
            break;
        case OB3D_TAG_DISP_VIEW_STATUS:
            dgv_disp_view_status(h, &t.u.disp_view_status);
            break;
        case OB3D_TAG_DISP_FRAME_RATE:
            dgv_disp_frame_rate(h, &t.u.disp_frame_rate);
            break;
        case OB3D_TAG_BACK_GROUND_TEXTURE:
            dgv_back_ground_texture(h, &t.u.back_ground_texture);
            break;
        case OB3D_TAG_BACK_SKY_TEXTURE:
            dgv_back_sky_texture(h, &t.u.back_sky_texture);
            break;
        case OB3D_TAG_BACK_ENVIRO_TEXTURE:
            dgv_back_enviro_texture(h, &t.u.back_enviro_texture);
            break;
        case OB3D_TAG_ATTR_COLOUR_SIZE:
            dgv_attr_colour_size(h, &t.u.attr_colour_size);
            break;
        case OB3D_TAG_ATTR_DIFFUSE:
            dgv_attr_diffuse(h, &t.u.attr_diffuse);
            break;
        case OB3D_TAG_ATTR_REFLECT:
            dgv_attr_reflect(h, &t.u.attr_reflect);
            break;
        case OB3D_TAG_ATTR_TRANSMIT:
            dgv_attr_transmit(h, &t.u.attr_transmit);
            break;
        case OB3D_TAG_ATTR_AMBIENT:
            dgv_attr_ambient(h, &t.u.attr_ambient);
            break;
        case OB3D_TAG_ATTR_ILLUMIN:
            dgv_attr_illumin(h, &t.u.attr_illumin);
            break;
        case OB3D_TAG_ATTR_OPACITY:
            dgv_attr_opacity(h, &t.u.attr_opacity);
            break;
        case OB3D_TAG_ATTR_INDEX_REFRACT:
            dgv_attr_index_refract(h, &t.u.attr_index_refract);
            break;
        case OB3D_TAG_ATTR_SPEC_HIGH_LIGHT:
            dgv_attr_spec_high_light(h, &t.u.attr_spec_high_light);
            break;
        case OB3D_TAG_ATTR_PHONG_HIGH_LIGHT:
            dgv_attr_phong_high_light(h, &t.u.attr_phong_high_light);
            break;
        case OB3D_TAG_ATTR_HIGHLIGHT_COLOUR:
            dgv_attr_highlight_colour(h, &t.u.attr_highlight_colour);
            break;
        case OB3D_TAG_ATTR_LIGHT_INTENSITY:
            dgv_attr_light_intensity(h, &t.u.attr_light_intensity);
            break;
        case OB3D_TAG_ATTR_LIGHT_DIRECTION:
            dgv_attr_light_direction(h, &t.u.attr_light_direction);
            break;
        case OB3D_TAG_ATTR_CONE_LIGHT:
            dgv_attr_cone_light(h, &t.u.attr_cone_light);
            break;
        case OB3D_TAG_ATTR_AREA_LIGHT:
            dgv_attr_area_light(h, &t.u.attr_area_light);
            break;
        case OB3D_TAG_ATTR_FOG:
            dgv_attr_fog(h, &t.u.attr_fog);
            break;
        case OB3D_TAG_ATTR_DEPTH_CUE:
            dgv_attr_depth_cue(h, &t.u.attr_depth_cue);
            break;
        case OB3D_TAG_ATTR_ENVIRON_ILLUMIN:
            dgv_attr_environ_illumin(h, &t.u.attr_environ_illumin);
            break;
        case OB3D_TAG_ATTR_ENV_INDEX_REFRACT:
            dgv_attr_env_index_refract(h, &t.u.attr_env_index_refract);
            break;
        case OB3D_TAG_TXTR_DEFAULT:
            dgv_txtr_default(h, &t.u.txtr_default);
            break;
        case OB3D_TAG_TXTR_RENDER_TYPE:
            dgv_txtr_render_type(h, &t.u.txtr_render_type);
            break;
        case OB3D_TAG_TXTR_SPACE:
            dgv_txtr_space(h, &t.u.txtr_space);
            break;
        case OB3D_TAG_TXTR_BOUNDING_BOX:
            dgv_txtr_bounding_box(h, &t.u.txtr_bounding_box);
            break;
        case OB3D_TAG_TXTR_CENTER:
            dgv_txtr_center(h, &t.u.txtr_center);
            break;
        case OB3D_TAG_TXTR_BIT_MAP:
            dgv_txtr_bit_map(h, &t.u.txtr_bit_map);
            break;
        case OB3D_TAG_TXTR_CHECKER:
            dgv_txtr_checker(h, &t.u.txtr_checker);
            break;
        case OB3D_TAG_TXTR_GRADIENT:
            dgv_txtr_gradient(h, &t.u.txtr_gradient);
            break;
        case OB3D_TAG_TXTR_BRICK:
            dgv_txtr_brick(h, &t.u.txtr_brick);
            break;
        case OB3D_TAG_TXTR_WOOD:
            dgv_txtr_wood(h, &t.u.txtr_wood);
            break;
        case OB3D_TAG_TXTR_WAVE:
            dgv_txtr_wave(h, &t.u.txtr_wave);
            break;
        case OB3D_TAG_TXTR_BUMP_MAP:
            dgv_txtr_bump_map(h, &t.u.txtr_bump_map);
            break;
        default:
            break;
        }
    }
}

static void dgd_pref(uint64_t *h, const ob3d_pref_chunk *o) {
    dg_text(h, &o->prefs);
}

static void dgv_pref(uint64_t *h, const ob3d_view *v, const ob3d_pref_chunk_view *o) {
    (void)v;
    dg_text(h, &o->prefs);
}

static void dgd_macr(uint64_t *h, const ob3d_macr_record *o) {
    dg_text(h, &o->name);
    dg_text(h, &o->macro);
}

static void dgv_macr(uint64_t *h, const ob3d_view *v, const ob3d_macr_record_view *o) {
    (void)v;
    dg_text(h, &o->name);
    dg_text(h, &o->macro);
}

static void dgd_sbas(uint64_t *h, const ob3d_sbas_record *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->basisnum);
    dg_int(h, (int64_t)o->step);
    for (k = 0; k < 16u; k++) dg_float(h, &o->basis[k]);
}

static void dgv_sbas(uint64_t *h, const ob3d_view *v, const ob3d_sbas_record_view *o) {
    uint32_t k;
    (void)v;
    dg_int(h, (int64_t)o->basisnum);
    dg_int(h, (int64_t)o->step);
    for (k = 0; k < 16u; k++) dg_float(h, &o->basis[k]);
}

static void dgd_trgb(uint64_t *h, const ob3d_trgb_record *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->to_rgb_count);
    for (k = 0; k < o->to_rgb_count; k++) dg_float(h, &o->to_rgb[k]);
}

static void dgv_trgb(uint64_t *h, const ob3d_view *v, const ob3d_trgb_record_view *o) {
    uint32_t k;
    (void)v;
    dg_int(h, (int64_t)o->to_rgb.count);
    {
        const uint8_t *at = o->to_rgb.at;
        for (k = 0; k < o->to_rgb.count; k++) {
            ob3d_float x = ob3d_floats_next(&o->to_rgb, &at);
            dg_float(h, &x);
        }
    }
}

static void dgd_vert(uint64_t *h, const ob3d_vert_record *o) {
    dg_tags_doc(h, &o->tags);
}

static void dgv_vert(uint64_t *h, const ob3d_view *v, const ob3d_vert_record_view *o) {
    (void)v;
    dg_tags_view(h, v, &o->tags);
}

static void dgd_edge(uint64_t *h, const ob3d_edge_record *o) {
    uint32_t k;
    for (k = 0; k < 2u; k++) dg_int(h, (int64_t)o->points[k]);
    dg_tags_doc(h, &o->tags);
}

static void dgv_edge(uint64_t *h, const ob3d_view *v, const ob3d_edge_record_view *o) {
    uint32_t k;
    (void)v;
    for (k = 0; k < 2u; k++) dg_int(h, (int64_t)o->points[k]);
    dg_tags_view(h, v, &o->tags);
}

static void dgd_spln(uint64_t *h, const ob3d_spln_record *o) {
    uint32_t k;
    dg_int(h, (int64_t)o->points_count);
    for (k = 0; k < o->points_count; k++) dg_int(h, (int64_t)o->points[k]);
    dg_tags_doc(h, &o->tags);
}

static void dgv_spln(uint64_t *h, const ob3d_view *v, const ob3d_spln_record_view *o) {
    uint32_t k;
    (void)v;
    dg_int(h, (int64_t)o->points.count);
    for (k = 0; k < o->points.count; k++) dg_int(h, (int64_t)ob3d_array_u32(&o->points, k));
    dg_tags_view(h, v, &o->tags);
}

static void dgd_prim(uint64_t *h, const ob3d_prim_record *o) {
    dg_tags_doc(h, &o->tags);
}

static void dgv_prim(uint64_t *h, const ob3d_view *v, const ob3d_prim_record_view *o) {
    (void)v;
    dg_tags_view(h, v, &o->tags);
}

static void dgd_hier(uint64_t *h, const ob3d_hier_record *o) {
    dg_tags_doc(h, &o->tags);
}

static void dgv_hier(uint64_t *h, const ob3d_view *v, const ob3d_hier_record_view *o) {
    (void)v;
    dg_tags_view(h, v, &o->tags);
}

static void dgd_attr(uint64_t *h, const ob3d_attr_record *o) {
    dg_tags_doc(h, &o->tags);
}

static void dgv_attr(uint64_t *h, const ob3d_view *v, const ob3d_attr_record_view *o) {
    (void)v;
    dg_tags_view(h, v, &o->tags);
}

static void dgd_txtr(uint64_t *h, const ob3d_txtr_record *o) {
    dg_text(h, &o->name);
    dg_tags_doc(h, &o->tags);
}

static void dgv_txtr(uint64_t *h, const ob3d_view *v, const ob3d_txtr_record_view *o) {
    (void)v;
    dg_text(h, &o->name);
    dg_tags_view(h, v, &o->tags);
}

static void dgd_back(uint64_t *h, const ob3d_back_chunk *o) {
    dg_tags_doc(h, &o->tags);
}

static void dgv_back(uint64_t *h, const ob3d_view *v, const ob3d_back_chunk_view *o) {
    (void)v;
    dg_tags_view(h, v, &o->tags);
}

static void dgd_obsv(uint64_t *h, const ob3d_obsv_record *o) {
    dg_tags_doc(h, &o->tags);
}

static void dgv_obsv(uint64_t *h, const ob3d_view *v, const ob3d_obsv_record_view *o) {
    (void)v;
    dg_tags_view(h, v, &o->tags);
}

static void dgd_disp(uint64_t *h, const ob3d_disp_record *o) {
    dg_tags_doc(h, &o->tags);
}

static void dgv_disp(uint64_t *h, const ob3d_view *v, const ob3d_disp_record_view *o) {
    (void)v;
    dg_tags_view(h, v, &o->tags);
}

uint64_t ob3d_doc_digest(const ob3d_doc *doc) {
    uint64_t h = OB3D_DIGEST_START;
    uint32_t k, i;
    for (k = 0; k < doc->count; k++) {
        const ob3d_chunk *ch = &doc->chunks[k];
        dg_bytes(&h, (const uint8_t *)ch->id, 4);
        switch (ch->kind) {
        case OB3D_CHUNK_PREF:
            dgd_pref(&h, ch->u.pref);
            break;
        case OB3D_CHUNK_MACR:
            dg_int(&h, (int64_t)ch->u.macr->count);
            for (i = 0; i < ch->u.macr->count; i++)
                dgd_macr(&h, &ch->u.macr->records[i]);
            break;
        case OB3D_CHUNK_SBAS:
            dg_int(&h, (int64_t)ch->u.sbas->count);
            for (i = 0; i < ch->u.sbas->count; i++)
                dgd_sbas(&h, &ch->u.sbas->records[i]);
            break;
        case OB3D_CHUNK_TRGB:
            dg_int(&h, (int64_t)ch->u.trgb->count);
            for (i = 0; i < ch->u.trgb->count; i++)
                dgd_trgb(&h, &ch->u.trgb->records[i]);
            break;
        case OB3D_CHUNK_VERT:
            dg_int(&h, (int64_t)ch->u.vert->count);
            for (i = 0; i < ch->u.vert->count; i++)
                dgd_vert(&h, &ch->u.vert->records[i]);
            break;
        case OB3D_CHUNK_EDGE:
            dg_int(&h, (int64_t)ch->u.edge->count);
            for (i = 0; i < ch->u.edge->count; i++)
                dgd_edge(&h, &ch->u.edge->records[i]);
            break;
        case OB3D_CHUNK_SPLN:
            dg_int(&h, (int64_t)ch->u.spln->count);
            for (i = 0; i < ch->u.spln->count; i++)
                dgd_spln(&h, &ch->u.spln->records[i]);
            break;
        case OB3D_CHUNK_PRIM:
            dg_int(&h, (int64_t)ch->u.prim->count);
            for (i = 0; i < ch->u.prim->count; i++)
                dgd_prim(&h, &ch->u.prim->records[i]);
            break;
        case OB3D_CHUNK_HIER:
            dg_int(&h, (int64_t)ch->u.hier->count);
            for (i = 0; i < ch->u.hier->count; i++)
                dgd_hier(&h, &ch->u.hier->records[i]);
            break;
        case OB3D_CHUNK_ATTR:
            dg_int(&h, (int64_t)ch->u.attr->count);
            for (i = 0; i < ch->u.attr->count; i++)
                dgd_attr(&h, &ch->u.attr->records[i]);
            break;
        case OB3D_CHUNK_TXTR:
            dg_int(&h, (int64_t)ch->u.txtr->count);
            for (i = 0; i < ch->u.txtr->count; i++)
                dgd_txtr(&h, &ch->u.txtr->records[i]);
            break;
        case OB3D_CHUNK_BACK:
            dgd_back(&h, ch->u.back);
            break;
        case OB3D_CHUNK_OBSV:
            dg_int(&h, (int64_t)ch->u.obsv->count);
            for (i = 0; i < ch->u.obsv->count; i++)
                dgd_obsv(&h, &ch->u.obsv->records[i]);
            break;
        case OB3D_CHUNK_DISP:
            dg_int(&h, (int64_t)ch->u.disp->count);
            for (i = 0; i < ch->u.disp->count; i++)
                dgd_disp(&h, &ch->u.disp->records[i]);
            break;
        case OB3D_CHUNK_RAW:
            dg_int(&h, (int64_t)ch->u.raw.len);
            dg_bytes(&h, ch->u.raw.data, ch->u.raw.len);
            break;
        }
    }
    (void)i;
    return h;
}

uint64_t ob3d_view_digest(const ob3d_view *v) {
    uint64_t h = OB3D_DIGEST_START;
    size_t cursor = 0;
    ob3d_chunk_view c;
    while (ob3d_view_chunk(v, &cursor, &c)) {
        dg_bytes(&h, (const uint8_t *)c.id, 4);
        switch (c.kind) {
        case OB3D_CHUNK_PREF: {
            ob3d_pref_chunk_view one;
            (void)ob3d_view_pref_chunk(v, &c, &one);
            dgv_pref(&h, v, &one);
            break;
        }
        case OB3D_CHUNK_MACR: {
            ob3d_record_cursor rc = ob3d_record_cursor_start();
            ob3d_macr_record_view rec;
            dg_int(&h, (int64_t)c.count);
            while (ob3d_view_macr_record(v, &c, &rc, &rec)) dgv_macr(&h, v, &rec);
            break;
        }
        case OB3D_CHUNK_SBAS: {
            ob3d_record_cursor rc = ob3d_record_cursor_start();
            ob3d_sbas_record_view rec;
            dg_int(&h, (int64_t)c.count);
            while (ob3d_view_sbas_record(v, &c, &rc, &rec)) dgv_sbas(&h, v, &rec);
            break;
        }
        case OB3D_CHUNK_TRGB: {
            ob3d_record_cursor rc = ob3d_record_cursor_start();
            ob3d_trgb_record_view rec;
            dg_int(&h, (int64_t)c.count);
            while (ob3d_view_trgb_record(v, &c, &rc, &rec)) dgv_trgb(&h, v, &rec);
            break;
        }
        case OB3D_CHUNK_VERT: {
            ob3d_record_cursor rc = ob3d_record_cursor_start();
            ob3d_vert_record_view rec;
            dg_int(&h, (int64_t)c.count);
            while (ob3d_view_vert_record(v, &c, &rc, &rec)) dgv_vert(&h, v, &rec);
            break;
        }
        case OB3D_CHUNK_EDGE: {
            ob3d_record_cursor rc = ob3d_record_cursor_start();
            ob3d_edge_record_view rec;
            dg_int(&h, (int64_t)c.count);
            while (ob3d_view_edge_record(v, &c, &rc, &rec)) dgv_edge(&h, v, &rec);
            break;
        }
        case OB3D_CHUNK_SPLN: {
            ob3d_record_cursor rc = ob3d_record_cursor_start();
            ob3d_spln_record_view rec;
            dg_int(&h, (int64_t)c.count);
            while (ob3d_view_spln_record(v, &c, &rc, &rec)) dgv_spln(&h, v, &rec);
            break;
        }
        case OB3D_CHUNK_PRIM: {
            ob3d_record_cursor rc = ob3d_record_cursor_start();
            ob3d_prim_record_view rec;
            dg_int(&h, (int64_t)c.count);
            while (ob3d_view_prim_record(v, &c, &rc, &rec)) dgv_prim(&h, v, &rec);
            break;
        }
        case OB3D_CHUNK_HIER: {
            ob3d_record_cursor rc = ob3d_record_cursor_start();
            ob3d_hier_record_view rec;
            dg_int(&h, (int64_t)c.count);
            while (ob3d_view_hier_record(v, &c, &rc, &rec)) dgv_hier(&h, v, &rec);
            break;
        }
        case OB3D_CHUNK_ATTR: {
            ob3d_record_cursor rc = ob3d_record_cursor_start();
            ob3d_attr_record_view rec;
            dg_int(&h, (int64_t)c.count);
            while (ob3d_view_attr_record(v, &c, &rc, &rec)) dgv_attr(&h, v, &rec);
            break;
        }
        case OB3D_CHUNK_TXTR: {
            ob3d_record_cursor rc = ob3d_record_cursor_start();
            ob3d_txtr_record_view rec;
            dg_int(&h, (int64_t)c.count);
            while (ob3d_view_txtr_record(v, &c, &rc, &rec)) dgv_txtr(&h, v, &rec);
            break;
        }
        case OB3D_CHUNK_BACK: {
            ob3d_back_chunk_view one;
            (void)ob3d_view_back_chunk(v, &c, &one);
            dgv_back(&h, v, &one);
            break;
        }
        case OB3D_CHUNK_OBSV: {
            ob3d_record_cursor rc = ob3d_record_cursor_start();
            ob3d_obsv_record_view rec;
            dg_int(&h, (int64_t)c.count);
            while (ob3d_view_obsv_record(v, &c, &rc, &rec)) dgv_obsv(&h, v, &rec);
            break;
        }
        case OB3D_CHUNK_DISP: {
            ob3d_record_cursor rc = ob3d_record_cursor_start();
            ob3d_disp_record_view rec;
            dg_int(&h, (int64_t)c.count);
            while (ob3d_view_disp_record(v, &c, &rc, &rec)) dgv_disp(&h, v, &rec);
            break;
        }
        case OB3D_CHUNK_RAW:
            dg_int(&h, (int64_t)c.size);
            dg_bytes(&h, c.body, c.size);
            break;
        }
    }
    return h;
}
