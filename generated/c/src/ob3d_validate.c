/* Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit. */
/* ob3d_validate(): the meaning-level findings of a decoded document
 * (docs/validate.md). The tables are OB3D's rules, written from the
 * schema (generator/ob3dgen/ir/checks.py); the walker below reports every
 * record, tag, index value and keyframe time to the runtime (ob3d_check.c),
 * the same algorithm as the Python and Rust codecs', so all three report the
 * same findings in the same order. */
#include "ob3d.h"
#include "ob3d_check.h"

#include <stdlib.h>

/* ------------------------------------------------------------ tables */

static const char *const texts[] = {
    "error", "R23 presence",
    "{chunk} needs {article} {need} chunk in the file",
    "warning", "R4a repeated",
    "a second {chunk} chunk: its records continue the first's for indexing",
    "warning", "R19 tag list",
    "{tag} is not in {chunk}'s tag list",
    "error", "R23 order",
    "{tag} needs {before} before it in its record",
    "error", "R21 keyframes",
    "{tag} is not a number",
    "error", "R21 keyframes",
    "{tag} is earlier than the {tag} before it: time goes backwards",
    "error", "R23 spline points",
    "{what} has {count}, but a cubic spline on basis {basis} has {minimum} + n*{step}",
    "error", "R22 index",
    "{what} is {value}, but the file has no {chunk} chunk",
    "error", "R22 index",
    "{what} is {value}, but {chunk} has 1 record",
    "error", "R22 index",
    "{what} is {value}, but {chunk} has {count} records",
    "error", "R22 index",
    "{what} is {value}, but no {chunk} record has {key} {value}",
    "error", "R22 cycle",
    "{what} makes a loop of {chunk} records: {chain}",
    "error", "R38 divisor",
    "{variable}={value} cannot divide {floatkind}'s integer variants: it must be a positive number",
};

static const uint32_t reserved_6[] = {0, 1, 2};

static const uint32_t reserved_9[] = {0, 1, 2};

static const uint32_t reserved_10[] = {0, 1, 2};

static const ob3d_vsite sites[] = {
    {"EDGE points", "points", 4, -1, NULL, NULL, 0, 1},
    {"SPLN points", "points", 4, -1, NULL, NULL, 0, 1},
    {"OB3D_Parent parent", "parent", 8, -1, NULL, NULL, 0, 0},
    {"OB3D_Clone clone", "clone", -1, -1, NULL, NULL, 0, 0},
    {"OB3D_RelSurf relsurf", "relsurf", 7, -1, NULL, NULL, 0, 0},
    {"OB3D_Texture texture", "texture", 10, -1, NULL, NULL, 0, 0},
    {"SPLN_Basis basisnum", "basisnum", 2, 0, "basisnum", reserved_6, 3, 0},
    {"SPLN_TrimSurf trimsurf", "trimsurf", 7, -1, NULL, NULL, 0, 0},
    {"PRIM_Points points", "points", 4, -1, NULL, NULL, 0, 1},
    {"PRIM_SurfBasis ubasis", "ubasis", 2, 0, "basisnum", reserved_9, 3, 0},
    {"PRIM_SurfBasis vbasis", "vbasis", 2, 0, "basisnum", reserved_10, 3, 0},
    {"PRIM_Prism hierindex", "hierindex", 8, -1, NULL, NULL, 0, 0},
    {"OBSV_ObserverHierarchy index", "index", 8, -1, NULL, NULL, 0, 0},
    {"OBSV_TargetHierarchy index", "index", 8, -1, NULL, NULL, 0, 0},
    {"BACK_GroundTexture texindex", "texindex", 10, -1, NULL, NULL, 0, 0},
    {"BACK_SkyTexture texindex", "texindex", 10, -1, NULL, NULL, 0, 0},
    {"BACK_EnviroTexture texindex", "texindex", 10, -1, NULL, NULL, 0, 0},
    {"TXTR_Default attindex", "attindex", 9, -1, NULL, NULL, 0, 0},
    {"TXTR_Checker att", "att", 9, -1, NULL, NULL, 0, 1},
    {"TXTR_Gradient att", "att", 9, -1, NULL, NULL, 0, 1},
    {"TXTR_Brick attindex", "attindex", 9, -1, NULL, NULL, 0, 1},
    {"TXTR_Wood lightcolour", "lightcolour", 9, -1, NULL, NULL, 0, 0},
    {"TXTR_Wood darkcolour", "darkcolour", 9, -1, NULL, NULL, 0, 0},
};

static const char *const chunk_names[] = {
    "PREF",
    "MACR",
    "SBAS",
    "TRGB",
    "VERT",
    "EDGE",
    "SPLN",
    "PRIM",
    "HIER",
    "ATTR",
    "TXTR",
    "BACK",
    "OBSV",
    "DISP",
};
static const uint8_t counted[] = {0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 1, 1};
static const uint8_t count_size[] = {0, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 0, 4, 4};
static const uint8_t tags_last[] = {0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
static const char *const tags_field[] = {
    NULL,
    NULL,
    NULL,
    NULL,
    "tags",
    "tags",
    "tags",
    "tags",
    "tags",
    "tags",
    "tags",
    "tags",
    "tags",
    "tags",
};
static const int requires_5[] = {4, -1};
static const int requires_6[] = {4, -1};
static const int requires_10[] = {9, -1};
static const int *const requires[] = {
    NULL,
    NULL,
    NULL,
    NULL,
    NULL,
    requires_5,
    requires_6,
    NULL,
    NULL,
    NULL,
    requires_10,
    NULL,
    NULL,
    NULL,
};

static const char *const tag_names[] = {
    "OB3D_Name",
    "OB3D_Parent",
    "OB3D_Clone",
    "OB3D_RelSurf",
    "OB3D_TimeStamp",
    "OB3D_Cycle",
    "OB3D_Interpolation",
    "OB3D_Texture",
    "OB3D_Script",
    "VERT_Position",
    "VERT_Velocity",
    "SPLN_Basis",
    "SPLN_NURB_Order",
    "SPLN_TrimSurf",
    "SPLN_NURBKnots",
    "SPLN_NURBWeights",
    "PRIM_Points",
    "PRIM_PolySmoothing",
    "PRIM_SurfBasis",
    "PRIM_NURBOrder",
    "PRIM_Contours",
    "PRIM_NURBKnots",
    "PRIM_NURBWeights",
    "PRIM_TextureSpace",
    "PRIM_RectangularSolid",
    "PRIM_Ellipsoid",
    "PRIM_Prism",
    "PRIM_SurfaceRevolution",
    "PRIM_SemiInfiniteSpace",
    "PRIM_RiSphere",
    "PRIM_RiCone",
    "PRIM_RiDisk",
    "PRIM_RiCylinder",
    "PRIM_Hyperboloid",
    "PRIM_RiParaboloid",
    "PRIM_RiTorus",
    "HIER_Type",
    "HIER_CustomTypeName",
    "HIER_HierStatus",
    "HIER_BoundingBox",
    "HIER_LampType",
    "HIER_Size",
    "HIER_Shear",
    "HIER_LocalOrigin",
    "HIER_Velocity",
    "HIER_Axes",
    "HIER_YPRAngles",
    "HIER_XYZAngles",
    "HIER_Translate",
    "HIER_RelYPRAngles",
    "HIER_RelXYZAngles",
    "OBSV_ObserverHierarchy",
    "OBSV_TargetHierarchy",
    "OBSV_Observer",
    "OBSV_Target",
    "OBSV_Distance",
    "OBSV_Orientation",
    "OBSV_Tilt",
    "OBSV_FieldofView",
    "OBSV_RecordingMedium",
    "OBSV_FocalLength",
    "OBSV_Aperture",
    "OBSV_StopNumber",
    "OBSV_ShutterSpeed",
    "OBSV_Separation",
    "DISP_WindowParms",
    "DISP_ViewStatus",
    "DISP_FrameRate",
    "BACK_GroundTexture",
    "BACK_SkyTexture",
    "BACK_EnviroTexture",
    "ATTR_ColourSize",
    "ATTR_Diffuse",
    "ATTR_Reflect",
    "ATTR_Transmit",
    "ATTR_Ambient",
    "ATTR_Illumin",
    "ATTR_Opacity",
    "ATTR_IndexRefract",
    "ATTR_SpecHighLight",
    "ATTR_PhongHighLight",
    "ATTR_HighlightColour",
    "ATTR_LightIntensity",
    "ATTR_LightDirection",
    "ATTR_ConeLight",
    "ATTR_AreaLight",
    "ATTR_Fog",
    "ATTR_DepthCue",
    "ATTR_EnvironIllumin",
    "ATTR_EnvIndexRefract",
    "TXTR_Default",
    "TXTR_RenderType",
    "TXTR_Space",
    "TXTR_BoundingBox",
    "TXTR_Center",
    "TXTR_BitMap",
    "TXTR_Checker",
    "TXTR_Gradient",
    "TXTR_Brick",
    "TXTR_Wood",
    "TXTR_Wave",
    "TXTR_BumpMap",
};
/* a bit per chunk (its index above) whose tag list holds the tag (R19) */
static const uint64_t allowed[] = {
    UINT64_C(0x700), /* OB3D_Name */
    UINT64_C(0x190), /* OB3D_Parent */
    UINT64_C(0x110), /* OB3D_Clone */
    UINT64_C(0x10), /* OB3D_RelSurf */
    UINT64_C(0x1790), /* OB3D_TimeStamp */
    UINT64_C(0x1790), /* OB3D_Cycle */
    UINT64_C(0x1790), /* OB3D_Interpolation */
    UINT64_C(0x500), /* OB3D_Texture */
    UINT64_C(0x590), /* OB3D_Script */
    UINT64_C(0x10), /* VERT_Position */
    UINT64_C(0x10), /* VERT_Velocity */
    UINT64_C(0x40), /* SPLN_Basis */
    UINT64_C(0x40), /* SPLN_NURB_Order */
    UINT64_C(0x40), /* SPLN_TrimSurf */
    UINT64_C(0x40), /* SPLN_NURBKnots */
    UINT64_C(0x40), /* SPLN_NURBWeights */
    UINT64_C(0x80), /* PRIM_Points */
    UINT64_C(0x80), /* PRIM_PolySmoothing */
    UINT64_C(0x80), /* PRIM_SurfBasis */
    UINT64_C(0x80), /* PRIM_NURBOrder */
    UINT64_C(0x80), /* PRIM_Contours */
    UINT64_C(0x80), /* PRIM_NURBKnots */
    UINT64_C(0x80), /* PRIM_NURBWeights */
    UINT64_C(0x80), /* PRIM_TextureSpace */
    UINT64_C(0x80), /* PRIM_RectangularSolid */
    UINT64_C(0x80), /* PRIM_Ellipsoid */
    UINT64_C(0x80), /* PRIM_Prism */
    UINT64_C(0x80), /* PRIM_SurfaceRevolution */
    UINT64_C(0x80), /* PRIM_SemiInfiniteSpace */
    UINT64_C(0x80), /* PRIM_RiSphere */
    UINT64_C(0x80), /* PRIM_RiCone */
    UINT64_C(0x80), /* PRIM_RiDisk */
    UINT64_C(0x80), /* PRIM_RiCylinder */
    UINT64_C(0x80), /* PRIM_Hyperboloid */
    UINT64_C(0x80), /* PRIM_RiParaboloid */
    UINT64_C(0x80), /* PRIM_RiTorus */
    UINT64_C(0x100), /* HIER_Type */
    UINT64_C(0x100), /* HIER_CustomTypeName */
    UINT64_C(0x100), /* HIER_HierStatus */
    UINT64_C(0x100), /* HIER_BoundingBox */
    UINT64_C(0x100), /* HIER_LampType */
    UINT64_C(0x100), /* HIER_Size */
    UINT64_C(0x100), /* HIER_Shear */
    UINT64_C(0x100), /* HIER_LocalOrigin */
    UINT64_C(0x100), /* HIER_Velocity */
    UINT64_C(0x100), /* HIER_Axes */
    UINT64_C(0x100), /* HIER_YPRAngles */
    UINT64_C(0x100), /* HIER_XYZAngles */
    UINT64_C(0x100), /* HIER_Translate */
    UINT64_C(0x100), /* HIER_RelYPRAngles */
    UINT64_C(0x100), /* HIER_RelXYZAngles */
    UINT64_C(0x1000), /* OBSV_ObserverHierarchy */
    UINT64_C(0x1000), /* OBSV_TargetHierarchy */
    UINT64_C(0x3000), /* OBSV_Observer */
    UINT64_C(0x3000), /* OBSV_Target */
    UINT64_C(0x3000), /* OBSV_Distance */
    UINT64_C(0x3000), /* OBSV_Orientation */
    UINT64_C(0x3000), /* OBSV_Tilt */
    UINT64_C(0x3000), /* OBSV_FieldofView */
    UINT64_C(0x3000), /* OBSV_RecordingMedium */
    UINT64_C(0x3000), /* OBSV_FocalLength */
    UINT64_C(0x3000), /* OBSV_Aperture */
    UINT64_C(0x3000), /* OBSV_StopNumber */
    UINT64_C(0x3000), /* OBSV_ShutterSpeed */
    UINT64_C(0x3000), /* OBSV_Separation */
    UINT64_C(0x2000), /* DISP_WindowParms */
    UINT64_C(0x2000), /* DISP_ViewStatus */
    UINT64_C(0x2000), /* DISP_FrameRate */
    UINT64_C(0x800), /* BACK_GroundTexture */
    UINT64_C(0x800), /* BACK_SkyTexture */
    UINT64_C(0x800), /* BACK_EnviroTexture */
    UINT64_C(0x200), /* ATTR_ColourSize */
    UINT64_C(0x200), /* ATTR_Diffuse */
    UINT64_C(0x200), /* ATTR_Reflect */
    UINT64_C(0x200), /* ATTR_Transmit */
    UINT64_C(0x200), /* ATTR_Ambient */
    UINT64_C(0x200), /* ATTR_Illumin */
    UINT64_C(0x200), /* ATTR_Opacity */
    UINT64_C(0x200), /* ATTR_IndexRefract */
    UINT64_C(0x200), /* ATTR_SpecHighLight */
    UINT64_C(0x200), /* ATTR_PhongHighLight */
    UINT64_C(0x200), /* ATTR_HighlightColour */
    UINT64_C(0x200), /* ATTR_LightIntensity */
    UINT64_C(0x200), /* ATTR_LightDirection */
    UINT64_C(0x200), /* ATTR_ConeLight */
    UINT64_C(0x200), /* ATTR_AreaLight */
    UINT64_C(0x200), /* ATTR_Fog */
    UINT64_C(0x200), /* ATTR_DepthCue */
    UINT64_C(0x200), /* ATTR_EnvironIllumin */
    UINT64_C(0x200), /* ATTR_EnvIndexRefract */
    UINT64_C(0x400), /* TXTR_Default */
    UINT64_C(0x400), /* TXTR_RenderType */
    UINT64_C(0x400), /* TXTR_Space */
    UINT64_C(0x400), /* TXTR_BoundingBox */
    UINT64_C(0x400), /* TXTR_Center */
    UINT64_C(0x400), /* TXTR_BitMap */
    UINT64_C(0x400), /* TXTR_Checker */
    UINT64_C(0x400), /* TXTR_Gradient */
    UINT64_C(0x400), /* TXTR_Brick */
    UINT64_C(0x400), /* TXTR_Wood */
    UINT64_C(0x400), /* TXTR_Wave */
    UINT64_C(0x400), /* TXTR_BumpMap */
};
static const int requires_before[] = {
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    -1,
    95,
};

static const uint64_t reserved_steps_0[] = {0, 3, 1, 1, 2, 1};
static const ob3d_vpoints points[] = {
    {"SPLN points", "points", 4, reserved_steps_0, 3},
};

static const char *const divisors[] = {
    "TIMEBASE", "TIMEFLOAT",
    "ATTBASE", "ATTFLOAT",
};

static const ob3d_vtables tables = {
    texts, "{what}[{k}]", " -> ", sites, chunk_names, 14, counted, count_size,
    tags_last, tags_field, requires, tag_names, allowed, requires_before, 102, 1,
    points, 1, divisors, 2};

/* ------------------------------------------------------------ the document's shape */

static int chunk_index(ob3d_chunk_kind kind) {
    switch (kind) {
    case OB3D_CHUNK_PREF:
        return 0;
    case OB3D_CHUNK_MACR:
        return 1;
    case OB3D_CHUNK_SBAS:
        return 2;
    case OB3D_CHUNK_TRGB:
        return 3;
    case OB3D_CHUNK_VERT:
        return 4;
    case OB3D_CHUNK_EDGE:
        return 5;
    case OB3D_CHUNK_SPLN:
        return 6;
    case OB3D_CHUNK_PRIM:
        return 7;
    case OB3D_CHUNK_HIER:
        return 8;
    case OB3D_CHUNK_ATTR:
        return 9;
    case OB3D_CHUNK_TXTR:
        return 10;
    case OB3D_CHUNK_BACK:
        return 11;
    case OB3D_CHUNK_OBSV:
        return 12;
    case OB3D_CHUNK_DISP:
        return 13;
    default:
        return -1;
    }
}

static uint32_t record_count(const ob3d_doc *doc, uint32_t ci) {
    const ob3d_chunk *ch = &doc->chunks[ci];
    switch (ch->kind) {
    case OB3D_CHUNK_MACR:
        return ch->u.macr->count;
    case OB3D_CHUNK_SBAS:
        return ch->u.sbas->count;
    case OB3D_CHUNK_TRGB:
        return ch->u.trgb->count;
    case OB3D_CHUNK_VERT:
        return ch->u.vert->count;
    case OB3D_CHUNK_EDGE:
        return ch->u.edge->count;
    case OB3D_CHUNK_SPLN:
        return ch->u.spln->count;
    case OB3D_CHUNK_PRIM:
        return ch->u.prim->count;
    case OB3D_CHUNK_HIER:
        return ch->u.hier->count;
    case OB3D_CHUNK_ATTR:
        return ch->u.attr->count;
    case OB3D_CHUNK_TXTR:
        return ch->u.txtr->count;
    case OB3D_CHUNK_OBSV:
        return ch->u.obsv->count;
    case OB3D_CHUNK_DISP:
        return ch->u.disp->count;
    default:
        return 0;
    }
}

static int size(const ob3d_doc *doc, const ob3d_settings *s, uint32_t ci, int64_t ri, int64_t cut, uint64_t *out) {
    const ob3d_chunk *ch = &doc->chunks[ci];
    ob3d_error err;
    if (ri == -2) return ob3d_chunk_size(ch, s, out, &err);
    switch (ch->kind) {
    case OB3D_CHUNK_MACR: {
        ob3d_macr_record record = ch->u.macr->records[ri];
        (void)cut;
        return ob3d_record_size(ch->kind, &record, s, out, &err);
    }
    case OB3D_CHUNK_SBAS: {
        ob3d_sbas_record record = ch->u.sbas->records[ri];
        (void)cut;
        return ob3d_record_size(ch->kind, &record, s, out, &err);
    }
    case OB3D_CHUNK_TRGB: {
        ob3d_trgb_record record = ch->u.trgb->records[ri];
        (void)cut;
        return ob3d_record_size(ch->kind, &record, s, out, &err);
    }
    case OB3D_CHUNK_VERT: {
        ob3d_vert_record record = ch->u.vert->records[ri];
        if (cut >= 0) record.tags.count = (uint32_t)cut;
        return ob3d_record_size(ch->kind, &record, s, out, &err);
    }
    case OB3D_CHUNK_EDGE: {
        ob3d_edge_record record = ch->u.edge->records[ri];
        if (cut >= 0) record.tags.count = (uint32_t)cut;
        return ob3d_record_size(ch->kind, &record, s, out, &err);
    }
    case OB3D_CHUNK_SPLN: {
        ob3d_spln_record record = ch->u.spln->records[ri];
        if (cut >= 0) record.tags.count = (uint32_t)cut;
        return ob3d_record_size(ch->kind, &record, s, out, &err);
    }
    case OB3D_CHUNK_PRIM: {
        ob3d_prim_record record = ch->u.prim->records[ri];
        if (cut >= 0) record.tags.count = (uint32_t)cut;
        return ob3d_record_size(ch->kind, &record, s, out, &err);
    }
    case OB3D_CHUNK_HIER: {
        ob3d_hier_record record = ch->u.hier->records[ri];
        if (cut >= 0) record.tags.count = (uint32_t)cut;
        return ob3d_record_size(ch->kind, &record, s, out, &err);
    }
    case OB3D_CHUNK_ATTR: {
        ob3d_attr_record record = ch->u.attr->records[ri];
        if (cut >= 0) record.tags.count = (uint32_t)cut;
        return ob3d_record_size(ch->kind, &record, s, out, &err);
    }
    case OB3D_CHUNK_TXTR: {
        ob3d_txtr_record record = ch->u.txtr->records[ri];
        if (cut >= 0) record.tags.count = (uint32_t)cut;
        return ob3d_record_size(ch->kind, &record, s, out, &err);
    }
    case OB3D_CHUNK_BACK: {
        ob3d_chunk copy = *ch;
        ob3d_back_chunk content = *ch->u.back;
        if (cut >= 0) content.tags.count = (uint32_t)cut;
        copy.u.back = &content;
        return ob3d_chunk_size(&copy, s, out, &err);
    }
    case OB3D_CHUNK_OBSV: {
        ob3d_obsv_record record = ch->u.obsv->records[ri];
        if (cut >= 0) record.tags.count = (uint32_t)cut;
        return ob3d_record_size(ch->kind, &record, s, out, &err);
    }
    case OB3D_CHUNK_DISP: {
        ob3d_disp_record record = ch->u.disp->records[ri];
        if (cut >= 0) record.tags.count = (uint32_t)cut;
        return ob3d_record_size(ch->kind, &record, s, out, &err);
    }
    default:
        return ob3d_chunk_size(ch, s, out, &err);
    }
}

static const ob3d_vsizes sizes = {record_count, size};

/* ------------------------------------------------------------ the walk */

static int tag_index(uint32_t id) {
    switch (id) {
    case OB3D_TAG_OB3D_NAME:
        return 0;
    case OB3D_TAG_OB3D_PARENT:
        return 1;
    case OB3D_TAG_OB3D_CLONE:
        return 2;
    case OB3D_TAG_OB3D_REL_SURF:
        return 3;
    case OB3D_TAG_OB3D_TIME_STAMP:
        return 4;
    case OB3D_TAG_OB3D_CYCLE:
        return 5;
    case OB3D_TAG_OB3D_INTERPOLATION:
        return 6;
    case OB3D_TAG_OB3D_TEXTURE:
        return 7;
    case OB3D_TAG_OB3D_SCRIPT:
        return 8;
    case OB3D_TAG_VERT_POSITION:
        return 9;
    case OB3D_TAG_VERT_VELOCITY:
        return 10;
    case OB3D_TAG_SPLN_BASIS:
        return 11;
    case OB3D_TAG_SPLN_NURB_ORDER:
        return 12;
    case OB3D_TAG_SPLN_TRIM_SURF:
        return 13;
    case OB3D_TAG_SPLN_NURB_KNOTS:
        return 14;
    case OB3D_TAG_SPLN_NURB_WEIGHTS:
        return 15;
    case OB3D_TAG_PRIM_POINTS:
        return 16;
    case OB3D_TAG_PRIM_POLY_SMOOTHING:
        return 17;
    case OB3D_TAG_PRIM_SURF_BASIS:
        return 18;
    case OB3D_TAG_PRIM_NURB_ORDER:
        return 19;
    case OB3D_TAG_PRIM_CONTOURS:
        return 20;
    case OB3D_TAG_PRIM_NURB_KNOTS:
        return 21;
    case OB3D_TAG_PRIM_NURB_WEIGHTS:
        return 22;
    case OB3D_TAG_PRIM_TEXTURE_SPACE:
        return 23;
    case OB3D_TAG_PRIM_RECTANGULAR_SOLID:
        return 24;
    case OB3D_TAG_PRIM_ELLIPSOID:
        return 25;
    case OB3D_TAG_PRIM_PRISM:
        return 26;
    case OB3D_TAG_PRIM_SURFACE_REVOLUTION:
        return 27;
    case OB3D_TAG_PRIM_SEMI_INFINITE_SPACE:
        return 28;
    case OB3D_TAG_PRIM_RI_SPHERE:
        return 29;
    case OB3D_TAG_PRIM_RI_CONE:
        return 30;
    case OB3D_TAG_PRIM_RI_DISK:
        return 31;
    case OB3D_TAG_PRIM_RI_CYLINDER:
        return 32;
    case OB3D_TAG_PRIM_HYPERBOLOID:
        return 33;
    case OB3D_TAG_PRIM_RI_PARABOLOID:
        return 34;
    case OB3D_TAG_PRIM_RI_TORUS:
        return 35;
    case OB3D_TAG_HIER_TYPE:
        return 36;
    case OB3D_TAG_HIER_CUSTOM_TYPE_NAME:
        return 37;
    case OB3D_TAG_HIER_HIER_STATUS:
        return 38;
    case OB3D_TAG_HIER_BOUNDING_BOX:
        return 39;
    case OB3D_TAG_HIER_LAMP_TYPE:
        return 40;
    case OB3D_TAG_HIER_SIZE:
        return 41;
    case OB3D_TAG_HIER_SHEAR:
        return 42;
    case OB3D_TAG_HIER_LOCAL_ORIGIN:
        return 43;
    case OB3D_TAG_HIER_VELOCITY:
        return 44;
    case OB3D_TAG_HIER_AXES:
        return 45;
    case OB3D_TAG_HIER_YPR_ANGLES:
        return 46;
    case OB3D_TAG_HIER_XYZ_ANGLES:
        return 47;
    case OB3D_TAG_HIER_TRANSLATE:
        return 48;
    case OB3D_TAG_HIER_REL_YPR_ANGLES:
        return 49;
    case OB3D_TAG_HIER_REL_XYZ_ANGLES:
        return 50;
    case OB3D_TAG_OBSV_OBSERVER_HIERARCHY:
        return 51;
    case OB3D_TAG_OBSV_TARGET_HIERARCHY:
        return 52;
    case OB3D_TAG_OBSV_OBSERVER:
        return 53;
    case OB3D_TAG_OBSV_TARGET:
        return 54;
    case OB3D_TAG_OBSV_DISTANCE:
        return 55;
    case OB3D_TAG_OBSV_ORIENTATION:
        return 56;
    case OB3D_TAG_OBSV_TILT:
        return 57;
    case OB3D_TAG_OBSV_FIELD_OF_VIEW:
        return 58;
    case OB3D_TAG_OBSV_RECORDING_MEDIUM:
        return 59;
    case OB3D_TAG_OBSV_FOCAL_LENGTH:
        return 60;
    case OB3D_TAG_OBSV_APERTURE:
        return 61;
    case OB3D_TAG_OBSV_STOP_NUMBER:
        return 62;
    case OB3D_TAG_OBSV_SHUTTER_SPEED:
        return 63;
    case OB3D_TAG_OBSV_SEPARATION:
        return 64;
    case OB3D_TAG_DISP_WINDOW_PARMS:
        return 65;
    case OB3D_TAG_DISP_VIEW_STATUS:
        return 66;
    case OB3D_TAG_DISP_FRAME_RATE:
        return 67;
    case OB3D_TAG_BACK_GROUND_TEXTURE:
        return 68;
    case OB3D_TAG_BACK_SKY_TEXTURE:
        return 69;
    case OB3D_TAG_BACK_ENVIRO_TEXTURE:
        return 70;
    case OB3D_TAG_ATTR_COLOUR_SIZE:
        return 71;
    case OB3D_TAG_ATTR_DIFFUSE:
        return 72;
    case OB3D_TAG_ATTR_REFLECT:
        return 73;
    case OB3D_TAG_ATTR_TRANSMIT:
        return 74;
    case OB3D_TAG_ATTR_AMBIENT:
        return 75;
    case OB3D_TAG_ATTR_ILLUMIN:
        return 76;
    case OB3D_TAG_ATTR_OPACITY:
        return 77;
    case OB3D_TAG_ATTR_INDEX_REFRACT:
        return 78;
    case OB3D_TAG_ATTR_SPEC_HIGH_LIGHT:
        return 79;
    case OB3D_TAG_ATTR_PHONG_HIGH_LIGHT:
        return 80;
    case OB3D_TAG_ATTR_HIGHLIGHT_COLOUR:
        return 81;
    case OB3D_TAG_ATTR_LIGHT_INTENSITY:
        return 82;
    case OB3D_TAG_ATTR_LIGHT_DIRECTION:
        return 83;
    case OB3D_TAG_ATTR_CONE_LIGHT:
        return 84;
    case OB3D_TAG_ATTR_AREA_LIGHT:
        return 85;
    case OB3D_TAG_ATTR_FOG:
        return 86;
    case OB3D_TAG_ATTR_DEPTH_CUE:
        return 87;
    case OB3D_TAG_ATTR_ENVIRON_ILLUMIN:
        return 88;
    case OB3D_TAG_ATTR_ENV_INDEX_REFRACT:
        return 89;
    case OB3D_TAG_TXTR_DEFAULT:
        return 90;
    case OB3D_TAG_TXTR_RENDER_TYPE:
        return 91;
    case OB3D_TAG_TXTR_SPACE:
        return 92;
    case OB3D_TAG_TXTR_BOUNDING_BOX:
        return 93;
    case OB3D_TAG_TXTR_CENTER:
        return 94;
    case OB3D_TAG_TXTR_BIT_MAP:
        return 95;
    case OB3D_TAG_TXTR_CHECKER:
        return 96;
    case OB3D_TAG_TXTR_GRADIENT:
        return 97;
    case OB3D_TAG_TXTR_BRICK:
        return 98;
    case OB3D_TAG_TXTR_WOOD:
        return 99;
    case OB3D_TAG_TXTR_WAVE:
        return 100;
    case OB3D_TAG_TXTR_BUMP_MAP:
        return 101;
    default:
        return -1;
    }
}

static void walk_tags(ob3d_vstate *v, const ob3d_tags *tags) {
    uint32_t ti;
    for (ti = 0; ti < tags->count; ti++) {
        const ob3d_tag *t = &tags->items[ti];
        int index = tag_index(t->id);
        if (index < 0) continue; /* a tag no schema defines: strict decoding refuses it (R17) */
        ob3d_v_tag(v, ti, index);
        switch (t->id) {
        case OB3D_TAG_OB3D_PARENT: {
            const struct ob3d_ob3d_parent *x = t->u.ob3d_parent;
            ob3d_v_value(v, 2, ti, -1, (uint64_t)x->parent);
            break;
        }
        case OB3D_TAG_OB3D_CLONE: {
            const struct ob3d_ob3d_clone *x = t->u.ob3d_clone;
            ob3d_v_value(v, 3, ti, -1, (uint64_t)x->clone);
            break;
        }
        case OB3D_TAG_OB3D_REL_SURF: {
            const struct ob3d_ob3d_rel_surf *x = t->u.ob3d_rel_surf;
            ob3d_v_value(v, 4, ti, -1, (uint64_t)x->relsurf);
            break;
        }
        case OB3D_TAG_OB3D_TIME_STAMP: {
            const struct ob3d_ob3d_time_stamp *x = t->u.ob3d_time_stamp;
            ob3d_v_time(v, ti, index, ob3d_float_value(&x->timestamp));
            break;
        }
        case OB3D_TAG_OB3D_TEXTURE: {
            const struct ob3d_ob3d_texture *x = t->u.ob3d_texture;
            ob3d_v_value(v, 5, ti, -1, (uint64_t)x->texture);
            break;
        }
        case OB3D_TAG_SPLN_BASIS: {
            const struct ob3d_spln_basis *x = t->u.spln_basis;
            ob3d_v_value(v, 6, ti, -1, (uint64_t)x->basisnum);
            break;
        }
        case OB3D_TAG_SPLN_TRIM_SURF: {
            const struct ob3d_spln_trim_surf *x = t->u.spln_trim_surf;
            ob3d_v_value(v, 7, ti, -1, (uint64_t)x->trimsurf);
            break;
        }
        case OB3D_TAG_PRIM_POINTS: {
            const struct ob3d_prim_points *x = t->u.prim_points;
            {
                uint32_t k;
                for (k = 0; k < x->points_count; k++) ob3d_v_value(v, 8, ti, (int64_t)k, (uint64_t)x->points[k]);
            }
            break;
        }
        case OB3D_TAG_PRIM_SURF_BASIS: {
            const struct ob3d_prim_surf_basis *x = t->u.prim_surf_basis;
            ob3d_v_value(v, 9, ti, -1, (uint64_t)x->ubasis);
            ob3d_v_value(v, 10, ti, -1, (uint64_t)x->vbasis);
            break;
        }
        case OB3D_TAG_PRIM_PRISM: {
            const struct ob3d_prim_prism *x = t->u.prim_prism;
            ob3d_v_value(v, 11, ti, -1, (uint64_t)x->hierindex);
            break;
        }
        case OB3D_TAG_OBSV_OBSERVER_HIERARCHY: {
            const struct ob3d_obsv_observer_hierarchy *x = t->u.obsv_observer_hierarchy;
            ob3d_v_value(v, 12, ti, -1, (uint64_t)x->index);
            break;
        }
        case OB3D_TAG_OBSV_TARGET_HIERARCHY: {
            const struct ob3d_obsv_target_hierarchy *x = t->u.obsv_target_hierarchy;
            ob3d_v_value(v, 13, ti, -1, (uint64_t)x->index);
            break;
        }
        case OB3D_TAG_BACK_GROUND_TEXTURE: {
            const struct ob3d_back_ground_texture *x = t->u.back_ground_texture;
            ob3d_v_value(v, 14, ti, -1, (uint64_t)x->texindex);
            break;
        }
        case OB3D_TAG_BACK_SKY_TEXTURE: {
            const struct ob3d_back_sky_texture *x = t->u.back_sky_texture;
            ob3d_v_value(v, 15, ti, -1, (uint64_t)x->texindex);
            break;
        }
        case OB3D_TAG_BACK_ENVIRO_TEXTURE: {
            const struct ob3d_back_enviro_texture *x = t->u.back_enviro_texture;
            ob3d_v_value(v, 16, ti, -1, (uint64_t)x->texindex);
            break;
        }
        case OB3D_TAG_TXTR_DEFAULT: {
            const struct ob3d_txtr_default *x = t->u.txtr_default;
            ob3d_v_value(v, 17, ti, -1, (uint64_t)x->attindex);
            break;
        }
        case OB3D_TAG_TXTR_CHECKER: {
            const struct ob3d_txtr_checker *x = t->u.txtr_checker;
            {
                uint32_t k;
                for (k = 0; k < 2u; k++) ob3d_v_value(v, 18, ti, (int64_t)k, (uint64_t)x->att[k]);
            }
            break;
        }
        case OB3D_TAG_TXTR_GRADIENT: {
            const struct ob3d_txtr_gradient *x = t->u.txtr_gradient;
            {
                uint32_t k;
                for (k = 0; k < x->att_count; k++) ob3d_v_value(v, 19, ti, (int64_t)k, (uint64_t)x->att[k]);
            }
            break;
        }
        case OB3D_TAG_TXTR_BRICK: {
            const struct ob3d_txtr_brick *x = t->u.txtr_brick;
            {
                uint32_t k;
                for (k = 0; k < 2u; k++) ob3d_v_value(v, 20, ti, (int64_t)k, (uint64_t)x->attindex[k]);
            }
            break;
        }
        case OB3D_TAG_TXTR_WOOD: {
            const struct ob3d_txtr_wood *x = t->u.txtr_wood;
            ob3d_v_value(v, 21, ti, -1, (uint64_t)x->lightcolour);
            ob3d_v_value(v, 22, ti, -1, (uint64_t)x->darkcolour);
            break;
        }
        default:
            break;
        }
    }
}

static void walk(ob3d_vstate *v, const ob3d_doc *doc) {
    uint32_t ci, ri;
    for (ci = 0; ci < doc->count; ci++) {
        const ob3d_chunk *ch = &doc->chunks[ci];
        switch (ch->kind) {
        case OB3D_CHUNK_PREF: {
            const ob3d_pref_chunk *x = ch->u.pref;
            ob3d_v_record(v, ci, -1);
            (void)x;
            break;
        }
        case OB3D_CHUNK_MACR: {
            const ob3d_macr_chunk *chunk = ch->u.macr;
            for (ri = 0; ri < chunk->count; ri++) {
                const ob3d_macr_record *x = &chunk->records[ri];
                ob3d_v_record(v, ci, ri);
                (void)x;
            }
            break;
        }
        case OB3D_CHUNK_SBAS: {
            const ob3d_sbas_chunk *chunk = ch->u.sbas;
            for (ri = 0; ri < chunk->count; ri++) {
                const ob3d_sbas_record *x = &chunk->records[ri];
                ob3d_v_record(v, ci, ri);
                (void)x;
            }
            break;
        }
        case OB3D_CHUNK_TRGB: {
            const ob3d_trgb_chunk *chunk = ch->u.trgb;
            for (ri = 0; ri < chunk->count; ri++) {
                const ob3d_trgb_record *x = &chunk->records[ri];
                ob3d_v_record(v, ci, ri);
                (void)x;
            }
            break;
        }
        case OB3D_CHUNK_VERT: {
            const ob3d_vert_chunk *chunk = ch->u.vert;
            for (ri = 0; ri < chunk->count; ri++) {
                const ob3d_vert_record *x = &chunk->records[ri];
                ob3d_v_record(v, ci, ri);
                walk_tags(v, &x->tags);
            }
            break;
        }
        case OB3D_CHUNK_EDGE: {
            const ob3d_edge_chunk *chunk = ch->u.edge;
            for (ri = 0; ri < chunk->count; ri++) {
                const ob3d_edge_record *x = &chunk->records[ri];
                ob3d_v_record(v, ci, ri);
                {
                    uint32_t k;
                    for (k = 0; k < 2u; k++) ob3d_v_value(v, 0, -1, (int64_t)k, (uint64_t)x->points[k]);
                }
                walk_tags(v, &x->tags);
            }
            break;
        }
        case OB3D_CHUNK_SPLN: {
            const ob3d_spln_chunk *chunk = ch->u.spln;
            for (ri = 0; ri < chunk->count; ri++) {
                const ob3d_spln_record *x = &chunk->records[ri];
                ob3d_v_record(v, ci, ri);
                {
                    uint32_t k;
                    for (k = 0; k < x->points_count; k++) ob3d_v_value(v, 1, -1, (int64_t)k, (uint64_t)x->points[k]);
                }
                walk_tags(v, &x->tags);
                {
                    uint32_t k;
                    int found = 0;
                    uint64_t basis = 0;
                    for (k = 0; k < x->tags.count && !found; k++) {
                        const ob3d_tag *t = &x->tags.items[k];
                        if (t->id == OB3D_TAG_SPLN_BASIS) {
                            found = 1;
                            basis = (uint64_t)t->u.spln_basis->basisnum;
                        }
                    }
                    ob3d_v_points(v, 0, (uint64_t)x->points_count, found, basis);
                }
            }
            break;
        }
        case OB3D_CHUNK_PRIM: {
            const ob3d_prim_chunk *chunk = ch->u.prim;
            for (ri = 0; ri < chunk->count; ri++) {
                const ob3d_prim_record *x = &chunk->records[ri];
                ob3d_v_record(v, ci, ri);
                walk_tags(v, &x->tags);
            }
            break;
        }
        case OB3D_CHUNK_HIER: {
            const ob3d_hier_chunk *chunk = ch->u.hier;
            for (ri = 0; ri < chunk->count; ri++) {
                const ob3d_hier_record *x = &chunk->records[ri];
                ob3d_v_record(v, ci, ri);
                walk_tags(v, &x->tags);
            }
            break;
        }
        case OB3D_CHUNK_ATTR: {
            const ob3d_attr_chunk *chunk = ch->u.attr;
            for (ri = 0; ri < chunk->count; ri++) {
                const ob3d_attr_record *x = &chunk->records[ri];
                ob3d_v_record(v, ci, ri);
                walk_tags(v, &x->tags);
            }
            break;
        }
        case OB3D_CHUNK_TXTR: {
            const ob3d_txtr_chunk *chunk = ch->u.txtr;
            for (ri = 0; ri < chunk->count; ri++) {
                const ob3d_txtr_record *x = &chunk->records[ri];
                ob3d_v_record(v, ci, ri);
                walk_tags(v, &x->tags);
            }
            break;
        }
        case OB3D_CHUNK_BACK: {
            const ob3d_back_chunk *x = ch->u.back;
            ob3d_v_record(v, ci, -1);
            walk_tags(v, &x->tags);
            break;
        }
        case OB3D_CHUNK_OBSV: {
            const ob3d_obsv_chunk *chunk = ch->u.obsv;
            for (ri = 0; ri < chunk->count; ri++) {
                const ob3d_obsv_record *x = &chunk->records[ri];
                ob3d_v_record(v, ci, ri);
                walk_tags(v, &x->tags);
            }
            break;
        }
        case OB3D_CHUNK_DISP: {
            const ob3d_disp_chunk *chunk = ch->u.disp;
            for (ri = 0; ri < chunk->count; ri++) {
                const ob3d_disp_record *x = &chunk->records[ri];
                ob3d_v_record(v, ci, ri);
                walk_tags(v, &x->tags);
            }
            break;
        }
        default:
            break;
        }
    }
    (void)ri;
}

/* The values of the key fields some index names (SBAS basisnum and the like), gathered first. */
static void gather_keys(ob3d_vstate *v, const ob3d_doc *doc) {
    uint32_t ci, ri;
    for (ci = 0; ci < doc->count; ci++) {
        const ob3d_chunk *ch = &doc->chunks[ci];
        switch (ch->kind) {
        case OB3D_CHUNK_SBAS:
            for (ri = 0; ri < ch->u.sbas->count; ri++) {
                const ob3d_sbas_record *r = &ch->u.sbas->records[ri];
                ob3d_v_key(v, 0, (uint64_t)r->basisnum);
                ob3d_v_step(v, 0, (uint64_t)r->basisnum, (uint64_t)r->step);
            }
            break;
        default:
            break;
        }
    }
}

int ob3d_validate(const ob3d_doc *doc, ob3d_findings *out, ob3d_error *err) {
    int *kinds = (int *)malloc(((size_t)doc->count + 1) * sizeof *kinds);
    ob3d_vstate *v = NULL;
    uint32_t ci;
    int rc;
    if (kinds) {
        for (ci = 0; ci < doc->count; ci++) kinds[ci] = chunk_index(doc->chunks[ci].kind);
        v = ob3d_v_open(&tables, &sizes, doc, kinds);
    }
    if (v) {
        gather_keys(v, doc);
        ob3d_v_chunk_rules(v);
        for (ci = 0; ci < doc->count; ci++) { /* a second PREF chunk does not decode: the first is the one */
            if (doc->chunks[ci].kind == OB3D_CHUNK_PREF && doc->chunks[ci].u.pref != NULL) {
                ob3d_v_divisors(v, ci, &doc->chunks[ci].u.pref->prefs);
                break;
            }
        }
        walk(v, doc);
    }
    rc = ob3d_v_close(v, out, err);
    free(kinds);
    return rc;
}

int ob3d_finding_line(const ob3d_finding *f, ob3d_buf *out) {
    return ob3d_v_line("{severity} {rule} at offset {offset}: {path}: {message}", f, out);
}

int ob3d_findings_text(const ob3d_findings *findings, ob3d_buf *out) {
    size_t k;
    for (k = 0; k < findings->count; k++)
        if (ob3d_v_line("{severity} {rule} at offset {offset}: {path}: {message}", &findings->items[k], out) != 0 || ob3d_v_newline(out) != 0) return -1;
    return 0;
}
