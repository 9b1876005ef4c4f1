/* Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit. */
/* OB3D-JSON (docs/ob3d-json.md): the canonical text of a document, and
 * parsing it back.  The writer's output is byte-identical to every other
 * codec's; the reader accepts any JSON with the same content. */
#include "ob3d.h"
#include "ob3d_rt.h"
#include "ob3d_messages.h"

#include <string.h>


/* ------------------------------------------------------------ writing */

static void j_ob3d_name(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_ob3d_name *v = t->u.ob3d_name;
    ob3d_buf_str(b, "{\"tag\":\"OB3D_Name\"");
    ob3d_buf_str(b, ",\"name\":");
    ob3d_json_string(b, v->name.bytes, v->name.len);
    ob3d_buf_u8(b, '}');
}

static void j_ob3d_parent(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_ob3d_parent *v = t->u.ob3d_parent;
    ob3d_buf_str(b, "{\"tag\":\"OB3D_Parent\"");
    ob3d_buf_str(b, ",\"parent\":");
    ob3d_json_uint(b, (uint64_t)v->parent);
    ob3d_buf_u8(b, '}');
}

static void j_ob3d_clone(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_ob3d_clone *v = t->u.ob3d_clone;
    ob3d_buf_str(b, "{\"tag\":\"OB3D_Clone\"");
    ob3d_buf_str(b, ",\"clone\":");
    ob3d_json_uint(b, (uint64_t)v->clone);
    ob3d_buf_u8(b, '}');
}

static void j_ob3d_rel_surf(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_ob3d_rel_surf *v = t->u.ob3d_rel_surf;
    ob3d_buf_str(b, "{\"tag\":\"OB3D_RelSurf\"");
    ob3d_buf_str(b, ",\"relsurf\":");
    ob3d_json_uint(b, (uint64_t)v->relsurf);
    ob3d_buf_u8(b, '}');
}

static void j_ob3d_time_stamp(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_ob3d_time_stamp *v = t->u.ob3d_time_stamp;
    ob3d_buf_str(b, "{\"tag\":\"OB3D_TimeStamp\"");
    ob3d_buf_str(b, ",\"timestamp\":");
    ob3d_json_float(b, &v->timestamp);
    ob3d_buf_u8(b, '}');
}

static void j_ob3d_cycle(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_ob3d_cycle *v = t->u.ob3d_cycle;
    ob3d_buf_str(b, "{\"tag\":\"OB3D_Cycle\"");
    ob3d_buf_str(b, ",\"start\":");
    ob3d_json_float(b, &v->start);
    ob3d_buf_str(b, ",\"length\":");
    ob3d_json_float(b, &v->length);
    ob3d_buf_u8(b, '}');
}

static void j_ob3d_interpolation(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_ob3d_interpolation *v = t->u.ob3d_interpolation;
    ob3d_buf_str(b, "{\"tag\":\"OB3D_Interpolation\"");
    ob3d_buf_str(b, ",\"status\":");
    ob3d_json_uint(b, (uint64_t)v->status);
    ob3d_buf_u8(b, '}');
}

static void j_ob3d_texture(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_ob3d_texture *v = t->u.ob3d_texture;
    ob3d_buf_str(b, "{\"tag\":\"OB3D_Texture\"");
    ob3d_buf_str(b, ",\"texture\":");
    ob3d_json_uint(b, (uint64_t)v->texture);
    ob3d_buf_u8(b, '}');
}

static void j_ob3d_script(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_ob3d_script *v = t->u.ob3d_script;
    ob3d_buf_str(b, "{\"tag\":\"OB3D_Script\"");
    ob3d_buf_str(b, ",\"name\":");
    ob3d_json_string(b, v->name.bytes, v->name.len);
    ob3d_buf_u8(b, '}');
}

static void j_vert_position(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_vert_position *v = t->u.vert_position;
    ob3d_buf_str(b, "{\"tag\":\"VERT_Position\"");
    ob3d_buf_str(b, ",\"position\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->position[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_vert_velocity(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_vert_velocity *v = t->u.vert_velocity;
    ob3d_buf_str(b, "{\"tag\":\"VERT_Velocity\"");
    ob3d_buf_str(b, ",\"velocity\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->velocity[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_spln_basis(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_spln_basis *v = t->u.spln_basis;
    ob3d_buf_str(b, "{\"tag\":\"SPLN_Basis\"");
    ob3d_buf_str(b, ",\"basisnum\":");
    ob3d_json_uint(b, (uint64_t)v->basisnum);
    ob3d_buf_u8(b, '}');
}

static void j_spln_nurb_order(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_spln_nurb_order *v = t->u.spln_nurb_order;
    ob3d_buf_str(b, "{\"tag\":\"SPLN_NURB_Order\"");
    ob3d_buf_str(b, ",\"order\":");
    ob3d_json_uint(b, (uint64_t)v->order);
    ob3d_buf_u8(b, '}');
}

static void j_spln_trim_surf(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_spln_trim_surf *v = t->u.spln_trim_surf;
    ob3d_buf_str(b, "{\"tag\":\"SPLN_TrimSurf\"");
    ob3d_buf_str(b, ",\"trimsurf\":");
    ob3d_json_uint(b, (uint64_t)v->trimsurf);
    ob3d_buf_u8(b, '}');
}

static void j_spln_nurb_knots(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_spln_nurb_knots *v = t->u.spln_nurb_knots;
    ob3d_buf_str(b, "{\"tag\":\"SPLN_NURBKnots\"");
    ob3d_buf_str(b, ",\"knots\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->knots_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->knots[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_spln_nurb_weights(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_spln_nurb_weights *v = t->u.spln_nurb_weights;
    ob3d_buf_str(b, "{\"tag\":\"SPLN_NURBWeights\"");
    ob3d_buf_str(b, ",\"weights\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->weights_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->weights[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_prim_points(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_prim_points *v = t->u.prim_points;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_Points\"");
    ob3d_buf_str(b, ",\"points\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->points_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_uint(b, (uint64_t)v->points[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_prim_poly_smoothing(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_prim_poly_smoothing *v = t->u.prim_poly_smoothing;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_PolySmoothing\"");
    ob3d_buf_str(b, ",\"smoothing\":");
    ob3d_json_uint(b, (uint64_t)v->smoothing);
    ob3d_buf_u8(b, '}');
}

static void j_prim_surf_basis(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_prim_surf_basis *v = t->u.prim_surf_basis;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_SurfBasis\"");
    ob3d_buf_str(b, ",\"ubasis\":");
    ob3d_json_uint(b, (uint64_t)v->ubasis);
    ob3d_buf_str(b, ",\"vbasis\":");
    ob3d_json_uint(b, (uint64_t)v->vbasis);
    ob3d_buf_u8(b, '}');
}

static void j_prim_nurb_order(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_prim_nurb_order *v = t->u.prim_nurb_order;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_NURBOrder\"");
    ob3d_buf_str(b, ",\"uorder\":");
    ob3d_json_uint(b, (uint64_t)v->uorder);
    ob3d_buf_str(b, ",\"vorder\":");
    ob3d_json_uint(b, (uint64_t)v->vorder);
    ob3d_buf_u8(b, '}');
}

static void j_prim_contours(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_prim_contours *v = t->u.prim_contours;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_Contours\"");
    ob3d_buf_str(b, ",\"ucon\":");
    ob3d_json_uint(b, (uint64_t)v->ucon);
    ob3d_buf_str(b, ",\"vcon\":");
    ob3d_json_uint(b, (uint64_t)v->vcon);
    ob3d_buf_u8(b, '}');
}

static void j_prim_nurb_knots(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_prim_nurb_knots *v = t->u.prim_nurb_knots;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_NURBKnots\"");
    ob3d_buf_str(b, ",\"uknots\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->uknots_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->uknots[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_str(b, ",\"vknots\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->vknots_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->vknots[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_prim_nurb_weights(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_prim_nurb_weights *v = t->u.prim_nurb_weights;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_NURBWeights\"");
    ob3d_buf_str(b, ",\"weights\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->weights_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->weights[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_prim_texture_space(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_prim_texture_space *v = t->u.prim_texture_space;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_TextureSpace\"");
    ob3d_buf_str(b, ",\"umin\":");
    ob3d_json_float(b, &v->umin);
    ob3d_buf_str(b, ",\"vmin\":");
    ob3d_json_float(b, &v->vmin);
    ob3d_buf_str(b, ",\"umax\":");
    ob3d_json_float(b, &v->umax);
    ob3d_buf_str(b, ",\"vmax\":");
    ob3d_json_float(b, &v->vmax);
    ob3d_buf_u8(b, '}');
}

static void j_prim_rectangular_solid(ob3d_buf *b, const ob3d_tag *t) {
    (void)t;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_RectangularSolid\"}");
}

static void j_prim_ellipsoid(ob3d_buf *b, const ob3d_tag *t) {
    (void)t;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_Ellipsoid\"}");
}

static void j_prim_prism(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_prim_prism *v = t->u.prim_prism;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_Prism\"");
    ob3d_buf_str(b, ",\"hierindex\":");
    ob3d_json_uint(b, (uint64_t)v->hierindex);
    ob3d_buf_u8(b, '}');
}

static void j_prim_surface_revolution(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_prim_surface_revolution *v = t->u.prim_surface_revolution;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_SurfaceRevolution\"");
    ob3d_buf_str(b, ",\"axis\":");
    ob3d_json_uint(b, (uint64_t)v->axis);
    ob3d_buf_str(b, ",\"anglerev\":");
    ob3d_json_float(b, &v->anglerev);
    ob3d_buf_u8(b, '}');
}

static void j_prim_semi_infinite_space(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_prim_semi_infinite_space *v = t->u.prim_semi_infinite_space;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_SemiInfiniteSpace\"");
    ob3d_buf_str(b, ",\"vec1\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->vec_1[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_str(b, ",\"vec2\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->vec_2[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_prim_ri_sphere(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_prim_ri_sphere *v = t->u.prim_ri_sphere;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_RiSphere\"");
    ob3d_buf_str(b, ",\"radius\":");
    ob3d_json_float(b, &v->radius);
    ob3d_buf_str(b, ",\"zmin\":");
    ob3d_json_float(b, &v->zmin);
    ob3d_buf_str(b, ",\"zmax\":");
    ob3d_json_float(b, &v->zmax);
    ob3d_buf_str(b, ",\"thetamax\":");
    ob3d_json_float(b, &v->thetamax);
    ob3d_buf_u8(b, '}');
}

static void j_prim_ri_cone(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_prim_ri_cone *v = t->u.prim_ri_cone;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_RiCone\"");
    ob3d_buf_str(b, ",\"radius\":");
    ob3d_json_float(b, &v->radius);
    ob3d_buf_str(b, ",\"height\":");
    ob3d_json_float(b, &v->height);
    ob3d_buf_str(b, ",\"thetamax\":");
    ob3d_json_float(b, &v->thetamax);
    ob3d_buf_u8(b, '}');
}

static void j_prim_ri_disk(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_prim_ri_disk *v = t->u.prim_ri_disk;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_RiDisk\"");
    ob3d_buf_str(b, ",\"radius\":");
    ob3d_json_float(b, &v->radius);
    ob3d_buf_str(b, ",\"height\":");
    ob3d_json_float(b, &v->height);
    ob3d_buf_str(b, ",\"thetamax\":");
    ob3d_json_float(b, &v->thetamax);
    ob3d_buf_u8(b, '}');
}

static void j_prim_ri_cylinder(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_prim_ri_cylinder *v = t->u.prim_ri_cylinder;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_RiCylinder\"");
    ob3d_buf_str(b, ",\"radius\":");
    ob3d_json_float(b, &v->radius);
    ob3d_buf_str(b, ",\"zmin\":");
    ob3d_json_float(b, &v->zmin);
    ob3d_buf_str(b, ",\"zmax\":");
    ob3d_json_float(b, &v->zmax);
    ob3d_buf_str(b, ",\"thetamax\":");
    ob3d_json_float(b, &v->thetamax);
    ob3d_buf_u8(b, '}');
}

static void j_prim_hyperboloid(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_prim_hyperboloid *v = t->u.prim_hyperboloid;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_Hyperboloid\"");
    ob3d_buf_str(b, ",\"point1\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->point_1[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_str(b, ",\"point2\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->point_2[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_str(b, ",\"thetamax\":");
    ob3d_json_float(b, &v->thetamax);
    ob3d_buf_u8(b, '}');
}

static void j_prim_ri_paraboloid(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_prim_ri_paraboloid *v = t->u.prim_ri_paraboloid;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_RiParaboloid\"");
    ob3d_buf_str(b, ",\"radiusmax\":");
    ob3d_json_float(b, &v->radiusmax);
    ob3d_buf_str(b, ",\"zmin\":");
    ob3d_json_float(b, &v->zmin);
    ob3d_buf_str(b, ",\"zmax\":");
    ob3d_json_float(b, &v->zmax);
    ob3d_buf_str(b, ",\"thetamax\":");
    ob3d_json_float(b, &v->thetamax);
    ob3d_buf_u8(b, '}');
}

static void j_prim_ri_torus(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_prim_ri_torus *v = t->u.prim_ri_torus;
    ob3d_buf_str(b, "{\"tag\":\"PRIM_RiTorus\"");
    ob3d_buf_str(b, ",\"majorrad\":");
    ob3d_json_float(b, &v->majorrad);
    ob3d_buf_str(b, ",\"minorrad\":");
    ob3d_json_float(b, &v->minorrad);
    ob3d_buf_str(b, ",\"phimin\":");
    ob3d_json_float(b, &v->phimin);
    ob3d_buf_str(b, ",\"phimax\":");
    ob3d_json_float(b, &v->phimax);
    ob3d_buf_str(b, ",\"thetamax\":");
    ob3d_json_float(b, &v->thetamax);
    ob3d_buf_u8(b, '}');
}

static void j_hier_type(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_hier_type *v = t->u.hier_type;
    ob3d_buf_str(b, "{\"tag\":\"HIER_Type\"");
    ob3d_buf_str(b, ",\"type\":");
    ob3d_json_uint(b, (uint64_t)v->type);
    ob3d_buf_u8(b, '}');
}

static void j_hier_custom_type_name(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_hier_custom_type_name *v = t->u.hier_custom_type_name;
    ob3d_buf_str(b, "{\"tag\":\"HIER_CustomTypeName\"");
    ob3d_buf_str(b, ",\"name\":");
    ob3d_json_string(b, v->name.bytes, v->name.len);
    ob3d_buf_u8(b, '}');
}

static void j_hier_hier_status(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_hier_hier_status *v = t->u.hier_hier_status;
    ob3d_buf_str(b, "{\"tag\":\"HIER_HierStatus\"");
    ob3d_buf_str(b, ",\"status\":");
    ob3d_json_uint(b, (uint64_t)v->status);
    ob3d_buf_u8(b, '}');
}

static void j_hier_bounding_box(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_hier_bounding_box *v = t->u.hier_bounding_box;
    ob3d_buf_str(b, "{\"tag\":\"HIER_BoundingBox\"");
    ob3d_buf_str(b, ",\"low\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->low[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_str(b, ",\"high\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->high[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_hier_lamp_type(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_hier_lamp_type *v = t->u.hier_lamp_type;
    ob3d_buf_str(b, "{\"tag\":\"HIER_LampType\"");
    ob3d_buf_str(b, ",\"lamptype\":");
    ob3d_json_uint(b, (uint64_t)v->lamptype);
    ob3d_buf_u8(b, '}');
}

static void j_hier_size(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_hier_size *v = t->u.hier_size;
    ob3d_buf_str(b, "{\"tag\":\"HIER_Size\"");
    ob3d_buf_str(b, ",\"size\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->size[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_hier_shear(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_hier_shear *v = t->u.hier_shear;
    ob3d_buf_str(b, "{\"tag\":\"HIER_Shear\"");
    ob3d_buf_str(b, ",\"shear\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 6u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->shear[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_hier_local_origin(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_hier_local_origin *v = t->u.hier_local_origin;
    ob3d_buf_str(b, "{\"tag\":\"HIER_LocalOrigin\"");
    ob3d_buf_str(b, ",\"locorig\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->locorig[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_hier_velocity(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_hier_velocity *v = t->u.hier_velocity;
    ob3d_buf_str(b, "{\"tag\":\"HIER_Velocity\"");
    ob3d_buf_str(b, ",\"velocity\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->velocity[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_hier_axes(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_hier_axes *v = t->u.hier_axes;
    ob3d_buf_str(b, "{\"tag\":\"HIER_Axes\"");
    ob3d_buf_str(b, ",\"axes\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 9u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->axes[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_hier_ypr_angles(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_hier_ypr_angles *v = t->u.hier_ypr_angles;
    ob3d_buf_str(b, "{\"tag\":\"HIER_YPRAngles\"");
    ob3d_buf_str(b, ",\"yprang\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->yprang[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_hier_xyz_angles(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_hier_xyz_angles *v = t->u.hier_xyz_angles;
    ob3d_buf_str(b, "{\"tag\":\"HIER_XYZAngles\"");
    ob3d_buf_str(b, ",\"xyzang\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->xyzang[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_hier_translate(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_hier_translate *v = t->u.hier_translate;
    ob3d_buf_str(b, "{\"tag\":\"HIER_Translate\"");
    ob3d_buf_str(b, ",\"trans\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->trans[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_hier_rel_ypr_angles(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_hier_rel_ypr_angles *v = t->u.hier_rel_ypr_angles;
    ob3d_buf_str(b, "{\"tag\":\"HIER_RelYPRAngles\"");
    ob3d_buf_str(b, ",\"yprang\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->yprang[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_hier_rel_xyz_angles(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_hier_rel_xyz_angles *v = t->u.hier_rel_xyz_angles;
    ob3d_buf_str(b, "{\"tag\":\"HIER_RelXYZAngles\"");
    ob3d_buf_str(b, ",\"xyzang\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->xyzang[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_obsv_observer_hierarchy(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_obsv_observer_hierarchy *v = t->u.obsv_observer_hierarchy;
    ob3d_buf_str(b, "{\"tag\":\"OBSV_ObserverHierarchy\"");
    ob3d_buf_str(b, ",\"index\":");
    ob3d_json_uint(b, (uint64_t)v->index);
    ob3d_buf_u8(b, '}');
}

static void j_obsv_target_hierarchy(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_obsv_target_hierarchy *v = t->u.obsv_target_hierarchy;
    ob3d_buf_str(b, "{\"tag\":\"OBSV_TargetHierarchy\"");
    ob3d_buf_str(b, ",\"index\":");
    ob3d_json_uint(b, (uint64_t)v->index);
    ob3d_buf_u8(b, '}');
}

static void j_obsv_observer(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_obsv_observer *v = t->u.obsv_observer;
    ob3d_buf_str(b, "{\"tag\":\"OBSV_Observer\"");
    ob3d_buf_str(b, ",\"Observer\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->observer[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_obsv_target(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_obsv_target *v = t->u.obsv_target;
    ob3d_buf_str(b, "{\"tag\":\"OBSV_Target\"");
    ob3d_buf_str(b, ",\"Target\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->target[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_obsv_distance(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_obsv_distance *v = t->u.obsv_distance;
    ob3d_buf_str(b, "{\"tag\":\"OBSV_Distance\"");
    ob3d_buf_str(b, ",\"Distance\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->distance[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_obsv_orientation(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_obsv_orientation *v = t->u.obsv_orientation;
    ob3d_buf_str(b, "{\"tag\":\"OBSV_Orientation\"");
    ob3d_buf_str(b, ",\"yprang\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->yprang[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_obsv_tilt(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_obsv_tilt *v = t->u.obsv_tilt;
    ob3d_buf_str(b, "{\"tag\":\"OBSV_Tilt\"");
    ob3d_buf_str(b, ",\"tilt\":");
    ob3d_json_float(b, &v->tilt);
    ob3d_buf_u8(b, '}');
}

static void j_obsv_field_of_view(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_obsv_field_of_view *v = t->u.obsv_field_of_view;
    ob3d_buf_str(b, "{\"tag\":\"OBSV_FieldofView\"");
    ob3d_buf_str(b, ",\"fieldofview\":");
    ob3d_json_float(b, &v->fieldofview);
    ob3d_buf_u8(b, '}');
}

static void j_obsv_recording_medium(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_obsv_recording_medium *v = t->u.obsv_recording_medium;
    ob3d_buf_str(b, "{\"tag\":\"OBSV_RecordingMedium\"");
    ob3d_buf_str(b, ",\"recwidth\":");
    ob3d_json_float(b, &v->recwidth);
    ob3d_buf_str(b, ",\"recheight\":");
    ob3d_json_float(b, &v->recheight);
    ob3d_buf_u8(b, '}');
}

static void j_obsv_focal_length(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_obsv_focal_length *v = t->u.obsv_focal_length;
    ob3d_buf_str(b, "{\"tag\":\"OBSV_FocalLength\"");
    ob3d_buf_str(b, ",\"FocalLength\":");
    ob3d_json_float(b, &v->focal_length);
    ob3d_buf_u8(b, '}');
}

static void j_obsv_aperture(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_obsv_aperture *v = t->u.obsv_aperture;
    ob3d_buf_str(b, "{\"tag\":\"OBSV_Aperture\"");
    ob3d_buf_str(b, ",\"aperture\":");
    ob3d_json_float(b, &v->aperture);
    ob3d_buf_u8(b, '}');
}

static void j_obsv_stop_number(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_obsv_stop_number *v = t->u.obsv_stop_number;
    ob3d_buf_str(b, "{\"tag\":\"OBSV_StopNumber\"");
    ob3d_buf_str(b, ",\"stopnum\":");
    ob3d_json_float(b, &v->stopnum);
    ob3d_buf_u8(b, '}');
}

static void j_obsv_shutter_speed(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_obsv_shutter_speed *v = t->u.obsv_shutter_speed;
    ob3d_buf_str(b, "{\"tag\":\"OBSV_ShutterSpeed\"");
    ob3d_buf_str(b, ",\"shutspeed\":");
    ob3d_json_float(b, &v->shutspeed);
    ob3d_buf_u8(b, '}');
}

static void j_obsv_separation(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_obsv_separation *v = t->u.obsv_separation;
    ob3d_buf_str(b, "{\"tag\":\"OBSV_Separation\"");
    ob3d_buf_str(b, ",\"separation\":");
    ob3d_json_float(b, &v->separation);
    ob3d_buf_u8(b, '}');
}

static void j_disp_window_parms(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_disp_window_parms *v = t->u.disp_window_parms;
    ob3d_buf_str(b, "{\"tag\":\"DISP_WindowParms\"");
    ob3d_buf_str(b, ",\"left\":");
    ob3d_json_int(b, (int64_t)v->left);
    ob3d_buf_str(b, ",\"top\":");
    ob3d_json_int(b, (int64_t)v->top);
    ob3d_buf_str(b, ",\"width\":");
    ob3d_json_int(b, (int64_t)v->width);
    ob3d_buf_str(b, ",\"height\":");
    ob3d_json_int(b, (int64_t)v->height);
    ob3d_buf_u8(b, '}');
}

static void j_disp_view_status(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_disp_view_status *v = t->u.disp_view_status;
    ob3d_buf_str(b, "{\"tag\":\"DISP_ViewStatus\"");
    ob3d_buf_str(b, ",\"viewstatus\":");
    ob3d_json_uint(b, (uint64_t)v->viewstatus);
    ob3d_buf_u8(b, '}');
}

static void j_disp_frame_rate(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_disp_frame_rate *v = t->u.disp_frame_rate;
    ob3d_buf_str(b, "{\"tag\":\"DISP_FrameRate\"");
    ob3d_buf_str(b, ",\"framerate\":");
    ob3d_json_float(b, &v->framerate);
    ob3d_buf_u8(b, '}');
}

static void j_back_ground_texture(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_back_ground_texture *v = t->u.back_ground_texture;
    ob3d_buf_str(b, "{\"tag\":\"BACK_GroundTexture\"");
    ob3d_buf_str(b, ",\"texindex\":");
    ob3d_json_uint(b, (uint64_t)v->texindex);
    ob3d_buf_u8(b, '}');
}

static void j_back_sky_texture(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_back_sky_texture *v = t->u.back_sky_texture;
    ob3d_buf_str(b, "{\"tag\":\"BACK_SkyTexture\"");
    ob3d_buf_str(b, ",\"texindex\":");
    ob3d_json_uint(b, (uint64_t)v->texindex);
    ob3d_buf_u8(b, '}');
}

static void j_back_enviro_texture(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_back_enviro_texture *v = t->u.back_enviro_texture;
    ob3d_buf_str(b, "{\"tag\":\"BACK_EnviroTexture\"");
    ob3d_buf_str(b, ",\"texindex\":");
    ob3d_json_uint(b, (uint64_t)v->texindex);
    ob3d_buf_u8(b, '}');
}

static void j_attr_colour_size(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_colour_size *v = t->u.attr_colour_size;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_ColourSize\"");
    ob3d_buf_str(b, ",\"cols\":");
    ob3d_json_uint(b, (uint64_t)v->cols);
    ob3d_buf_u8(b, '}');
}

static void j_attr_diffuse(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_diffuse *v = t->u.attr_diffuse;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_Diffuse\"");
    ob3d_buf_str(b, ",\"diffuse\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->diffuse_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->diffuse[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_attr_reflect(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_reflect *v = t->u.attr_reflect;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_Reflect\"");
    ob3d_buf_str(b, ",\"reflect\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->reflect_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->reflect[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_attr_transmit(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_transmit *v = t->u.attr_transmit;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_Transmit\"");
    ob3d_buf_str(b, ",\"transmit\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->transmit_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->transmit[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_attr_ambient(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_ambient *v = t->u.attr_ambient;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_Ambient\"");
    ob3d_buf_str(b, ",\"ambient\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->ambient_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->ambient[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_attr_illumin(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_illumin *v = t->u.attr_illumin;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_Illumin\"");
    ob3d_buf_str(b, ",\"illumin\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->illumin_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->illumin[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_attr_opacity(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_opacity *v = t->u.attr_opacity;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_Opacity\"");
    ob3d_buf_str(b, ",\"opacity\":");
    ob3d_json_float(b, &v->opacity);
    ob3d_buf_u8(b, '}');
}

static void j_attr_index_refract(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_index_refract *v = t->u.attr_index_refract;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_IndexRefract\"");
    ob3d_buf_str(b, ",\"indexref\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->indexref_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->indexref[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_attr_spec_high_light(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_spec_high_light *v = t->u.attr_spec_high_light;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_SpecHighLight\"");
    ob3d_buf_str(b, ",\"specularpercent\":");
    ob3d_json_float(b, &v->specularpercent);
    ob3d_buf_str(b, ",\"roughness\":");
    ob3d_json_float(b, &v->roughness);
    ob3d_buf_u8(b, '}');
}

static void j_attr_phong_high_light(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_phong_high_light *v = t->u.attr_phong_high_light;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_PhongHighLight\"");
    ob3d_buf_str(b, ",\"phongpercent\":");
    ob3d_json_float(b, &v->phongpercent);
    ob3d_buf_str(b, ",\"phongsize\":");
    ob3d_json_float(b, &v->phongsize);
    ob3d_buf_u8(b, '}');
}

static void j_attr_highlight_colour(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_highlight_colour *v = t->u.attr_highlight_colour;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_HighlightColour\"");
    ob3d_buf_str(b, ",\"highlight\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->highlight_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->highlight[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_attr_light_intensity(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_light_intensity *v = t->u.attr_light_intensity;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_LightIntensity\"");
    ob3d_buf_str(b, ",\"intensity\":");
    ob3d_json_float(b, &v->intensity);
    ob3d_buf_u8(b, '}');
}

static void j_attr_light_direction(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_light_direction *v = t->u.attr_light_direction;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_LightDirection\"");
    ob3d_buf_str(b, ",\"dir\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 3u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->dir[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_attr_cone_light(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_cone_light *v = t->u.attr_cone_light;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_ConeLight\"");
    ob3d_buf_str(b, ",\"coneangle\":");
    ob3d_json_float(b, &v->coneangle);
    ob3d_buf_str(b, ",\"conedeltaangle\":");
    ob3d_json_float(b, &v->conedeltaangle);
    ob3d_buf_str(b, ",\"beamdistrib\":");
    ob3d_json_float(b, &v->beamdistrib);
    ob3d_buf_u8(b, '}');
}

static void j_attr_area_light(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_area_light *v = t->u.attr_area_light;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_AreaLight\"");
    ob3d_buf_str(b, ",\"width\":");
    ob3d_json_uint(b, (uint64_t)v->width);
    ob3d_buf_str(b, ",\"height\":");
    ob3d_json_uint(b, (uint64_t)v->height);
    ob3d_buf_u8(b, '}');
}

static void j_attr_fog(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_fog *v = t->u.attr_fog;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_Fog\"");
    ob3d_buf_str(b, ",\"col\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->col_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->col[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_str(b, ",\"mindist\":");
    ob3d_json_float(b, &v->mindist);
    ob3d_buf_u8(b, '}');
}

static void j_attr_depth_cue(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_depth_cue *v = t->u.attr_depth_cue;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_DepthCue\"");
    ob3d_buf_str(b, ",\"col\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->col_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->col[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_str(b, ",\"mindist\":");
    ob3d_json_float(b, &v->mindist);
    ob3d_buf_str(b, ",\"maxdist\":");
    ob3d_json_float(b, &v->maxdist);
    ob3d_buf_u8(b, '}');
}

static void j_attr_environ_illumin(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_environ_illumin *v = t->u.attr_environ_illumin;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_EnvironIllumin\"");
    ob3d_buf_str(b, ",\"illum\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->illum_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->illum[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_attr_env_index_refract(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_attr_env_index_refract *v = t->u.attr_env_index_refract;
    ob3d_buf_str(b, "{\"tag\":\"ATTR_EnvIndexRefract\"");
    ob3d_buf_str(b, ",\"index\":");
    ob3d_json_float(b, &v->index);
    ob3d_buf_u8(b, '}');
}

static void j_txtr_default(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_txtr_default *v = t->u.txtr_default;
    ob3d_buf_str(b, "{\"tag\":\"TXTR_Default\"");
    ob3d_buf_str(b, ",\"attindex\":");
    ob3d_json_uint(b, (uint64_t)v->attindex);
    ob3d_buf_u8(b, '}');
}

static void j_txtr_render_type(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_txtr_render_type *v = t->u.txtr_render_type;
    ob3d_buf_str(b, "{\"tag\":\"TXTR_RenderType\"");
    ob3d_buf_str(b, ",\"rendertype\":");
    ob3d_json_uint(b, (uint64_t)v->rendertype);
    ob3d_buf_u8(b, '}');
}

static void j_txtr_space(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_txtr_space *v = t->u.txtr_space;
    ob3d_buf_str(b, "{\"tag\":\"TXTR_Space\"");
    ob3d_buf_str(b, ",\"size\":");
    ob3d_json_uint(b, (uint64_t)v->size);
    ob3d_buf_u8(b, '}');
}

static void j_txtr_bounding_box(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_txtr_bounding_box *v = t->u.txtr_bounding_box;
    ob3d_buf_str(b, "{\"tag\":\"TXTR_BoundingBox\"");
    ob3d_buf_str(b, ",\"low\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->low_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->low[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_str(b, ",\"high\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->high_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->high[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_txtr_center(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_txtr_center *v = t->u.txtr_center;
    ob3d_buf_str(b, "{\"tag\":\"TXTR_Center\"");
    ob3d_buf_str(b, ",\"cen\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->cen_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->cen[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_txtr_bit_map(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_txtr_bit_map *v = t->u.txtr_bit_map;
    ob3d_buf_str(b, "{\"tag\":\"TXTR_BitMap\"");
    ob3d_buf_str(b, ",\"name\":");
    ob3d_json_string(b, v->name.bytes, v->name.len);
    ob3d_buf_str(b, ",\"channel\":");
    ob3d_json_uint(b, (uint64_t)v->channel);
    ob3d_buf_u8(b, '}');
}

static void j_txtr_checker(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_txtr_checker *v = t->u.txtr_checker;
    ob3d_buf_str(b, "{\"tag\":\"TXTR_Checker\"");
    ob3d_buf_str(b, ",\"scale\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->scale_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->scale[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_str(b, ",\"att\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 2u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_uint(b, (uint64_t)v->att[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_txtr_gradient(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_txtr_gradient *v = t->u.txtr_gradient;
    ob3d_buf_str(b, "{\"tag\":\"TXTR_Gradient\"");
    ob3d_buf_str(b, ",\"att\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->att_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_uint(b, (uint64_t)v->att[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_txtr_brick(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_txtr_brick *v = t->u.txtr_brick;
    ob3d_buf_str(b, "{\"tag\":\"TXTR_Brick\"");
    ob3d_buf_str(b, ",\"mortscale\":");
    ob3d_json_float(b, &v->mortscale);
    ob3d_buf_str(b, ",\"scale\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < v->scale_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &v->scale[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_str(b, ",\"attindex\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 2u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_uint(b, (uint64_t)v->attindex[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void j_txtr_wood(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_txtr_wood *v = t->u.txtr_wood;
    ob3d_buf_str(b, "{\"tag\":\"TXTR_Wood\"");
    ob3d_buf_str(b, ",\"ringscale\":");
    ob3d_json_float(b, &v->ringscale);
    ob3d_buf_str(b, ",\"lightcolour\":");
    ob3d_json_uint(b, (uint64_t)v->lightcolour);
    ob3d_buf_str(b, ",\"darkcolour\":");
    ob3d_json_uint(b, (uint64_t)v->darkcolour);
    ob3d_buf_u8(b, '}');
}

static void j_txtr_wave(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_txtr_wave *v = t->u.txtr_wave;
    ob3d_buf_str(b, "{\"tag\":\"TXTR_Wave\"");
    ob3d_buf_str(b, ",\"displacement\":");
    ob3d_json_int(b, (int64_t)v->displacement);
    ob3d_buf_str(b, ",\"phase\":");
    ob3d_json_float(b, &v->phase);
    ob3d_buf_str(b, ",\"amplitude\":");
    ob3d_json_float(b, &v->amplitude);
    ob3d_buf_str(b, ",\"wavelength\":");
    ob3d_json_float(b, &v->wavelength);
    ob3d_buf_str(b, ",\"damping\":");
    ob3d_json_float(b, &v->damping);
    ob3d_buf_u8(b, '}');
}

static void j_txtr_bump_map(ob3d_buf *b, const ob3d_tag *t) {
    const struct ob3d_txtr_bump_map *v = t->u.txtr_bump_map;
    ob3d_buf_str(b, "{\"tag\":\"TXTR_BumpMap\"");
    ob3d_buf_str(b, ",\"minheight\":");
    ob3d_json_float(b, &v->minheight);
    ob3d_buf_str(b, ",\"maxheight\":");
    ob3d_json_float(b, &v->maxheight);
    ob3d_buf_u8(b, '}');
}

static void j_tags(ob3d_buf *b, const ob3d_tags *tags) {
    uint32_t k;
    ob3d_buf_u8(b, '[');
    for (k = 0; k < tags->count; k++) {
        const ob3d_tag *t = &tags->items[k];
        if (k) ob3d_buf_u8(b, ',');
        switch (t->id) {
        case OB3D_TAG_OB3D_NAME:
            j_ob3d_name(b, t);
            break;
        case OB3D_TAG_OB3D_PARENT:
            j_ob3d_parent(b, t);
            break;
        case OB3D_TAG_OB3D_CLONE:
            j_ob3d_clone(b, t);
            break;
        case OB3D_TAG_OB3D_REL_SURF:
            j_ob3d_rel_surf(b, t);
            break;
        case OB3D_TAG_OB3D_TIME_STAMP:
            j_ob3d_time_stamp(b, t);
            break;
        case OB3D_TAG_OB3D_CYCLE:
            j_ob3d_cycle(b, t);
            break;
        case OB3D_TAG_OB3D_INTERPOLATION:
            j_ob3d_interpolation(b, t);
            break;
        case OB3D_TAG_OB3D_TEXTURE:
            j_ob3d_texture(b, t);
            break;
        case OB3D_TAG_OB3D_SCRIPT:
            j_ob3d_script(b, t);
            break;
        case OB3D_TAG_VERT_POSITION:
            j_vert_position(b, t);
            break;
        case OB3D_TAG_VERT_VELOCITY:
            j_vert_velocity(b, t);
            break;
        case OB3D_TAG_SPLN_BASIS:
            j_spln_basis(b, t);
            break;
        case OB3D_TAG_SPLN_NURB_ORDER:
            j_spln_nurb_order(b, t);
            break;
        case OB3D_TAG_SPLN_TRIM_SURF:
            j_spln_trim_surf(b, t);
            break;
        case OB3D_TAG_SPLN_NURB_KNOTS:
            j_spln_nurb_knots(b, t);
            break;
        case OB3D_TAG_SPLN_NURB_WEIGHTS:
            j_spln_nurb_weights(b, t);
            break;
        case OB3D_TAG_PRIM_POINTS:
            j_prim_points(b, t);
            break;
        case OB3D_TAG_PRIM_POLY_SMOOTHING:
            j_prim_poly_smoothing(b, t);
            break;
        case OB3D_TAG_PRIM_SURF_BASIS:
            j_prim_surf_basis(b, t);
            break;
        case OB3D_TAG_PRIM_NURB_ORDER:
            j_prim_nurb_order(b, t);
            break;
        case OB3D_TAG_PRIM_CONTOURS:
            j_prim_contours(b, t);
            break;
        case OB3D_TAG_PRIM_NURB_KNOTS:
            j_prim_nurb_knots(b, t);
            break;
        case OB3D_TAG_PRIM_NURB_WEIGHTS:
            j_prim_nurb_weights(b, t);
            break;
        case OB3D_TAG_PRIM_TEXTURE_SPACE:
            j_prim_texture_space(b, t);
            break;
        case OB3D_TAG_PRIM_RECTANGULAR_SOLID:
            j_prim_rectangular_solid(b, t);
            break;
        case OB3D_TAG_PRIM_ELLIPSOID:
            j_prim_ellipsoid(b, t);
            break;
        case OB3D_TAG_PRIM_PRISM:
            j_prim_prism(b, t);
            break;
        case OB3D_TAG_PRIM_SURFACE_REVOLUTION:
            j_prim_surface_revolution(b, t);
            break;
        case OB3D_TAG_PRIM_SEMI_INFINITE_SPACE:
            j_prim_semi_infinite_space(b, t);
            break;
        case OB3D_TAG_PRIM_RI_SPHERE:
            j_prim_ri_sphere(b, t);
            break;
        case OB3D_TAG_PRIM_RI_CONE:
            j_prim_ri_cone(b, t);
            break;
        case OB3D_TAG_PRIM_RI_DISK:
            j_prim_ri_disk(b, t);
            break;
        case OB3D_TAG_PRIM_RI_CYLINDER:
            j_prim_ri_cylinder(b, t);
            break;
        case OB3D_TAG_PRIM_HYPERBOLOID:
            j_prim_hyperboloid(b, t);
            break;
        case OB3D_TAG_PRIM_RI_PARABOLOID:
            j_prim_ri_paraboloid(b, t);
            break;
        case OB3D_TAG_PRIM_RI_TORUS:
            j_prim_ri_torus(b, t);
            break;
        case OB3D_TAG_HIER_TYPE:
            j_hier_type(b, t);
            break;
        case OB3D_TAG_HIER_CUSTOM_TYPE_NAME:
            j_hier_custom_type_name(b, t);
            break;
        case OB3D_TAG_HIER_HIER_STATUS:
            j_hier_hier_status(b, t);
            break;
        case OB3D_TAG_HIER_BOUNDING_BOX:
            j_hier_bounding_box(b, t);
            break;
        case OB3D_TAG_HIER_LAMP_TYPE:
            j_hier_lamp_type(b, t);
            break;
        case OB3D_TAG_HIER_SIZE:
            j_hier_size(b, t);
            break;
        case OB3D_TAG_HIER_SHEAR:
            j_hier_shear(b, t);
            break;
        case OB3D_TAG_HIER_LOCAL_ORIGIN:
            j_hier_local_origin(b, t);
            break;
        case OB3D_TAG_HIER_VELOCITY:
            j_hier_velocity(b, t);
            break;
        case OB3D_TAG_HIER_AXES:
            j_hier_axes(b, t);
            break;
        case OB3D_TAG_HIER_YPR_ANGLES:
            j_hier_ypr_angles(b, t);
            break;
        case OB3D_TAG_HIER_XYZ_ANGLES:
            j_hier_xyz_angles(b, t);
            break;
        case OB3D_TAG_HIER_TRANSLATE:
            j_hier_translate(b, t);
            break;
        case OB3D_TAG_HIER_REL_YPR_ANGLES:
            j_hier_rel_ypr_angles(b, t);
            break;
        case OB3D_TAG_HIER_REL_XYZ_ANGLES:
            j_hier_rel_xyz_angles(b, t);
            break;
        case OB3D_TAG_OBSV_OBSERVER_HIERARCHY:
            j_obsv_observer_hierarchy(b, t);
            break;
        case OB3D_TAG_OBSV_TARGET_HIERARCHY:
            j_obsv_target_hierarchy(b, t);
            break;
        case OB3D_TAG_OBSV_OBSERVER:
            j_obsv_observer(b, t);
            break;
        case OB3D_TAG_OBSV_TARGET:
            j_obsv_target(b, t);
            break;
        case OB3D_TAG_OBSV_DISTANCE:
            j_obsv_distance(b, t);
            break;
        case OB3D_TAG_OBSV_ORIENTATION:
            j_obsv_orientation(b, t);
            break;
        case OB3D_TAG_OBSV_TILT:
            j_obsv_tilt(b, t);
            break;
        case OB3D_TAG_OBSV_FIELD_OF_VIEW:
            j_obsv_field_of_view(b, t);
            break;
        case OB3D_TAG_OBSV_RECORDING_MEDIUM:
            j_obsv_recording_medium(b, t);
            break;
        case OB3D_TAG_OBSV_FOCAL_LENGTH:
            j_obsv_focal_length(b, t);
            break;
        case OB3D_TAG_OBSV_APERTURE:
            j_obsv_aperture(b, t);
            break;
        case OB3D_TAG_OBSV_STOP_NUMBER:
            j_obsv_stop_number(b, t);
            break;
        case OB3D_TAG_OBSV_SHUTTER_SPEED:
            j_obsv_shutter_speed(b, t);
            break;
        case OB3D_TAG_OBSV_SEPARATION:
            j_obsv_separation(b, t);
            break;
        case OB3D_TAG_DISP_WINDOW_PARMS:
            j_disp_window_parms(b, t);
            break;
        case OB3D_TAG_DISP_VIEW_STATUS:
            j_disp_view_status(b, t);
            break;
        case OB3D_TAG_DISP_FRAME_RATE:
            j_disp_frame_rate(b, t);
            break;
        case OB3D_TAG_BACK_GROUND_TEXTURE:
            j_back_ground_texture(b, t);
            break;
        case OB3D_TAG_BACK_SKY_TEXTURE:
            j_back_sky_texture(b, t);
            break;
        case OB3D_TAG_BACK_ENVIRO_TEXTURE:
            j_back_enviro_texture(b, t);
            break;
        case OB3D_TAG_ATTR_COLOUR_SIZE:
            j_attr_colour_size(b, t);
            break;
        case OB3D_TAG_ATTR_DIFFUSE:
            j_attr_diffuse(b, t);
            break;
        case OB3D_TAG_ATTR_REFLECT:
            j_attr_reflect(b, t);
            break;
        case OB3D_TAG_ATTR_TRANSMIT:
            j_attr_transmit(b, t);
            break;
        case OB3D_TAG_ATTR_AMBIENT:
            j_attr_ambient(b, t);
            break;
        case OB3D_TAG_ATTR_ILLUMIN:
            j_attr_illumin(b, t);
            break;
        case OB3D_TAG_ATTR_OPACITY:
            j_attr_opacity(b, t);
            break;
        case OB3D_TAG_ATTR_INDEX_REFRACT:
            j_attr_index_refract(b, t);
            break;
        case OB3D_TAG_ATTR_SPEC_HIGH_LIGHT:
            j_attr_spec_high_light(b, t);
            break;
        case OB3D_TAG_ATTR_PHONG_HIGH_LIGHT:
            j_attr_phong_high_light(b, t);
            break;
        case OB3D_TAG_ATTR_HIGHLIGHT_COLOUR:
            j_attr_highlight_colour(b, t);
            break;
        case OB3D_TAG_ATTR_LIGHT_INTENSITY:
            j_attr_light_intensity(b, t);
            break;
        case OB3D_TAG_ATTR_LIGHT_DIRECTION:
            j_attr_light_direction(b, t);
            break;
        case OB3D_TAG_ATTR_CONE_LIGHT:
            j_attr_cone_light(b, t);
            break;
        case OB3D_TAG_ATTR_AREA_LIGHT:
            j_attr_area_light(b, t);
            break;
        case OB3D_TAG_ATTR_FOG:
            j_attr_fog(b, t);
            break;
        case OB3D_TAG_ATTR_DEPTH_CUE:
            j_attr_depth_cue(b, t);
            break;
        case OB3D_TAG_ATTR_ENVIRON_ILLUMIN:
            j_attr_environ_illumin(b, t);
            break;
        case OB3D_TAG_ATTR_ENV_INDEX_REFRACT:
            j_attr_env_index_refract(b, t);
            break;
        case OB3D_TAG_TXTR_DEFAULT:
            j_txtr_default(b, t);
            break;
        case OB3D_TAG_TXTR_RENDER_TYPE:
            j_txtr_render_type(b, t);
            break;
        case OB3D_TAG_TXTR_SPACE:
            j_txtr_space(b, t);
            break;
        case OB3D_TAG_TXTR_BOUNDING_BOX:
            j_txtr_bounding_box(b, t);
            break;
        case OB3D_TAG_TXTR_CENTER:
            j_txtr_center(b, t);
            break;
        case OB3D_TAG_TXTR_BIT_MAP:
            j_txtr_bit_map(b, t);
            break;
        case OB3D_TAG_TXTR_CHECKER:
            j_txtr_checker(b, t);
            break;
        case OB3D_TAG_TXTR_GRADIENT:
            j_txtr_gradient(b, t);
            break;
        case OB3D_TAG_TXTR_BRICK:
            j_txtr_brick(b, t);
            break;
        case OB3D_TAG_TXTR_WOOD:
            j_txtr_wood(b, t);
            break;
        case OB3D_TAG_TXTR_WAVE:
            j_txtr_wave(b, t);
            break;
        case OB3D_TAG_TXTR_BUMP_MAP:
            j_txtr_bump_map(b, t);
            break;
        default:
            ob3d_buf_str(b, "null");
        }
    }
    ob3d_buf_u8(b, ']');
}

static void jc_pref(ob3d_buf *b, const ob3d_pref_chunk *c) {
    ob3d_buf_str(b, "{\"id\":\"PREF\"");
    ob3d_buf_str(b, ",\"Prefs\":");
    ob3d_json_string(b, c->prefs.bytes, c->prefs.len);
    ob3d_buf_u8(b, '}');
}

static void jr_macr(ob3d_buf *b, const ob3d_macr_record *rec) {
    ob3d_buf_u8(b, '{');
    ob3d_buf_str(b, "\"name\":");
    ob3d_json_string(b, rec->name.bytes, rec->name.len);
    ob3d_buf_str(b, ",\"Macro\":");
    ob3d_json_string(b, rec->macro.bytes, rec->macro.len);
    ob3d_buf_u8(b, '}');
}

static void jc_macr(ob3d_buf *b, const ob3d_macr_chunk *c) {
    uint32_t i;
    ob3d_buf_str(b, "{\"id\":\"MACR\",\"records\":[");
    for (i = 0; i < c->count; i++) {
        ob3d_buf_str(b, i ? ",\n" : "\n");
        jr_macr(b, &c->records[i]);
    }
    ob3d_buf_str(b, c->count ? "\n]}" : "]}");
}

static void jr_sbas(ob3d_buf *b, const ob3d_sbas_record *rec) {
    ob3d_buf_u8(b, '{');
    ob3d_buf_str(b, "\"basisnum\":");
    ob3d_json_uint(b, (uint64_t)rec->basisnum);
    ob3d_buf_str(b, ",\"step\":");
    ob3d_json_uint(b, (uint64_t)rec->step);
    ob3d_buf_str(b, ",\"Basis\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 16u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &rec->basis[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void jc_sbas(ob3d_buf *b, const ob3d_sbas_chunk *c) {
    uint32_t i;
    ob3d_buf_str(b, "{\"id\":\"SBAS\",\"records\":[");
    for (i = 0; i < c->count; i++) {
        ob3d_buf_str(b, i ? ",\n" : "\n");
        jr_sbas(b, &c->records[i]);
    }
    ob3d_buf_str(b, c->count ? "\n]}" : "]}");
}

static void jr_trgb(ob3d_buf *b, const ob3d_trgb_record *rec) {
    ob3d_buf_u8(b, '{');
    ob3d_buf_str(b, "\"ToRGB\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < rec->to_rgb_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_float(b, &rec->to_rgb[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_u8(b, '}');
}

static void jc_trgb(ob3d_buf *b, const ob3d_trgb_chunk *c) {
    uint32_t i;
    ob3d_buf_str(b, "{\"id\":\"TRGB\",\"records\":[");
    for (i = 0; i < c->count; i++) {
        ob3d_buf_str(b, i ? ",\n" : "\n");
        jr_trgb(b, &c->records[i]);
    }
    ob3d_buf_str(b, c->count ? "\n]}" : "]}");
}

static void jr_vert(ob3d_buf *b, const ob3d_vert_record *rec) {
    ob3d_buf_u8(b, '{');
    ob3d_buf_str(b, "\"tags\":");
    j_tags(b, &rec->tags);
    ob3d_buf_u8(b, '}');
}

static void jc_vert(ob3d_buf *b, const ob3d_vert_chunk *c) {
    uint32_t i;
    ob3d_buf_str(b, "{\"id\":\"VERT\",\"records\":[");
    for (i = 0; i < c->count; i++) {
        ob3d_buf_str(b, i ? ",\n" : "\n");
        jr_vert(b, &c->records[i]);
    }
    ob3d_buf_str(b, c->count ? "\n]}" : "]}");
}

static void jr_edge(ob3d_buf *b, const ob3d_edge_record *rec) {
    ob3d_buf_u8(b, '{');
    ob3d_buf_str(b, "\"points\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < 2u; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_uint(b, (uint64_t)rec->points[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_str(b, ",\"tags\":");
    j_tags(b, &rec->tags);
    ob3d_buf_u8(b, '}');
}

static void jc_edge(ob3d_buf *b, const ob3d_edge_chunk *c) {
    uint32_t i;
    ob3d_buf_str(b, "{\"id\":\"EDGE\",\"records\":[");
    for (i = 0; i < c->count; i++) {
        ob3d_buf_str(b, i ? ",\n" : "\n");
        jr_edge(b, &c->records[i]);
    }
    ob3d_buf_str(b, c->count ? "\n]}" : "]}");
}

static void jr_spln(ob3d_buf *b, const ob3d_spln_record *rec) {
    ob3d_buf_u8(b, '{');
    ob3d_buf_str(b, "\"points\":");
    {
        uint32_t k;
        ob3d_buf_u8(b, '[');
        for (k = 0; k < rec->points_count; k++) {
            if (k) ob3d_buf_u8(b, ',');
            ob3d_json_uint(b, (uint64_t)rec->points[k]);
        }
        ob3d_buf_u8(b, ']');
    }
    ob3d_buf_str(b, ",\"tags\":");
    j_tags(b, &rec->tags);
    ob3d_buf_u8(b, '}');
}

static void jc_spln(ob3d_buf *b, const ob3d_spln_chunk *c) {
    uint32_t i;
    ob3d_buf_str(b, "{\"id\":\"SPLN\",\"records\":[");
    for (i = 0; i < c->count; i++) {
        ob3d_buf_str(b, i ? ",\n" : "\n");
        jr_spln(b, &c->records[i]);
    }
    ob3d_buf_str(b, c->count ? "\n]}" : "]}");
}

static void jr_prim(ob3d_buf *b, const ob3d_prim_record *rec) {
    ob3d_buf_u8(b, '{');
    ob3d_buf_str(b, "\"tags\":");
    j_tags(b, &rec->tags);
    ob3d_buf_u8(b, '}');
}

static void jc_prim(ob3d_buf *b, const ob3d_prim_chunk *c) {
    uint32_t i;
    ob3d_buf_str(b, "{\"id\":\"PRIM\",\"records\":[");
    for (i = 0; i < c->count; i++) {
        ob3d_buf_str(b, i ? ",\n" : "\n");
        jr_prim(b, &c->records[i]);
    }
    ob3d_buf_str(b, c->count ? "\n]}" : "]}");
}

static void jr_hier(ob3d_buf *b, const ob3d_hier_record *rec) {
    ob3d_buf_u8(b, '{');
    ob3d_buf_str(b, "\"tags\":");
    j_tags(b, &rec->tags);
    ob3d_buf_u8(b, '}');
}

static void jc_hier(ob3d_buf *b, const ob3d_hier_chunk *c) {
    uint32_t i;
    ob3d_buf_str(b, "{\"id\":\"HIER\",\"records\":[");
    for (i = 0; i < c->count; i++) {
        ob3d_buf_str(b, i ? ",\n" : "\n");
        jr_hier(b, &c->records[i]);
    }
    ob3d_buf_str(b, c->count ? "\n]}" : "]}");
}

static void jr_attr(ob3d_buf *b, const ob3d_attr_record *rec) {
    ob3d_buf_u8(b, '{');
    ob3d_buf_str(b, "\"tags\":");
    j_tags(b, &rec->tags);
    ob3d_buf_u8(b, '}');
}

static void jc_attr(ob3d_buf *b, const ob3d_attr_chunk *c) {
    uint32_t i;
    ob3d_buf_str(b, "{\"id\":\"ATTR\",\"records\":[");
    for (i = 0; i < c->count; i++) {
        ob3d_buf_str(b, i ? ",\n" : "\n");
        jr_attr(b, &c->records[i]);
    }
    ob3d_buf_str(b, c->count ? "\n]}" : "]}");
}

static void jr_txtr(ob3d_buf *b, const ob3d_txtr_record *rec) {
    ob3d_buf_u8(b, '{');
    ob3d_buf_str(b, "\"name\":");
    ob3d_json_string(b, rec->name.bytes, rec->name.len);
    ob3d_buf_str(b, ",\"tags\":");
    j_tags(b, &rec->tags);
    ob3d_buf_u8(b, '}');
}

static void jc_txtr(ob3d_buf *b, const ob3d_txtr_chunk *c) {
    uint32_t i;
    ob3d_buf_str(b, "{\"id\":\"TXTR\",\"records\":[");
    for (i = 0; i < c->count; i++) {
        ob3d_buf_str(b, i ? ",\n" : "\n");
        jr_txtr(b, &c->records[i]);
    }
    ob3d_buf_str(b, c->count ? "\n]}" : "]}");
}

static void jc_back(ob3d_buf *b, const ob3d_back_chunk *c) {
    ob3d_buf_str(b, "{\"id\":\"BACK\"");
    ob3d_buf_str(b, ",\"tags\":");
    j_tags(b, &c->tags);
    ob3d_buf_u8(b, '}');
}

static void jr_obsv(ob3d_buf *b, const ob3d_obsv_record *rec) {
    ob3d_buf_u8(b, '{');
    ob3d_buf_str(b, "\"tags\":");
    j_tags(b, &rec->tags);
    ob3d_buf_u8(b, '}');
}

static void jc_obsv(ob3d_buf *b, const ob3d_obsv_chunk *c) {
    uint32_t i;
    ob3d_buf_str(b, "{\"id\":\"OBSV\",\"records\":[");
    for (i = 0; i < c->count; i++) {
        ob3d_buf_str(b, i ? ",\n" : "\n");
        jr_obsv(b, &c->records[i]);
    }
    ob3d_buf_str(b, c->count ? "\n]}" : "]}");
}

static void jr_disp(ob3d_buf *b, const ob3d_disp_record *rec) {
    ob3d_buf_u8(b, '{');
    ob3d_buf_str(b, "\"tags\":");
    j_tags(b, &rec->tags);
    ob3d_buf_u8(b, '}');
}

static void jc_disp(ob3d_buf *b, const ob3d_disp_chunk *c) {
    uint32_t i;
    ob3d_buf_str(b, "{\"id\":\"DISP\",\"records\":[");
    for (i = 0; i < c->count; i++) {
        ob3d_buf_str(b, i ? ",\n" : "\n");
        jr_disp(b, &c->records[i]);
    }
    ob3d_buf_str(b, c->count ? "\n]}" : "]}");
}

int ob3d_chunk_to_json(const ob3d_chunk *ch, ob3d_buf *b) {
    switch (ch->kind) {
    case OB3D_CHUNK_RAW:
        ob3d_buf_str(b, "{\"id\":");
        ob3d_json_string(b, (const uint8_t *)ch->id, 4);
        ob3d_buf_str(b, ",\"raw\":");
        ob3d_json_hex(b, ch->u.raw.data, ch->u.raw.len);
        ob3d_buf_u8(b, '}');
        break;
    case OB3D_CHUNK_PREF:
        jc_pref(b, ch->u.pref);
        break;
    case OB3D_CHUNK_MACR:
        jc_macr(b, ch->u.macr);
        break;
    case OB3D_CHUNK_SBAS:
        jc_sbas(b, ch->u.sbas);
        break;
    case OB3D_CHUNK_TRGB:
        jc_trgb(b, ch->u.trgb);
        break;
    case OB3D_CHUNK_VERT:
        jc_vert(b, ch->u.vert);
        break;
    case OB3D_CHUNK_EDGE:
        jc_edge(b, ch->u.edge);
        break;
    case OB3D_CHUNK_SPLN:
        jc_spln(b, ch->u.spln);
        break;
    case OB3D_CHUNK_PRIM:
        jc_prim(b, ch->u.prim);
        break;
    case OB3D_CHUNK_HIER:
        jc_hier(b, ch->u.hier);
        break;
    case OB3D_CHUNK_ATTR:
        jc_attr(b, ch->u.attr);
        break;
    case OB3D_CHUNK_TXTR:
        jc_txtr(b, ch->u.txtr);
        break;
    case OB3D_CHUNK_BACK:
        jc_back(b, ch->u.back);
        break;
    case OB3D_CHUNK_OBSV:
        jc_obsv(b, ch->u.obsv);
        break;
    case OB3D_CHUNK_DISP:
        jc_disp(b, ch->u.disp);
        break;
    }
    return b->failed ? -1 : 0;
}

int ob3d_record_to_json(ob3d_chunk_kind kind, const void *record, ob3d_buf *b) {
    switch (kind) {
    case OB3D_CHUNK_MACR:
        jr_macr(b, (const ob3d_macr_record *)record);
        break;
    case OB3D_CHUNK_SBAS:
        jr_sbas(b, (const ob3d_sbas_record *)record);
        break;
    case OB3D_CHUNK_TRGB:
        jr_trgb(b, (const ob3d_trgb_record *)record);
        break;
    case OB3D_CHUNK_VERT:
        jr_vert(b, (const ob3d_vert_record *)record);
        break;
    case OB3D_CHUNK_EDGE:
        jr_edge(b, (const ob3d_edge_record *)record);
        break;
    case OB3D_CHUNK_SPLN:
        jr_spln(b, (const ob3d_spln_record *)record);
        break;
    case OB3D_CHUNK_PRIM:
        jr_prim(b, (const ob3d_prim_record *)record);
        break;
    case OB3D_CHUNK_HIER:
        jr_hier(b, (const ob3d_hier_record *)record);
        break;
    case OB3D_CHUNK_ATTR:
        jr_attr(b, (const ob3d_attr_record *)record);
        break;
    case OB3D_CHUNK_TXTR:
        jr_txtr(b, (const ob3d_txtr_record *)record);
        break;
    case OB3D_CHUNK_OBSV:
        jr_obsv(b, (const ob3d_obsv_record *)record);
        break;
    case OB3D_CHUNK_DISP:
        jr_disp(b, (const ob3d_disp_record *)record);
        break;
    default:
        return -1;
    }
    return b->failed ? -1 : 0;
}

int ob3d_to_json(const ob3d_doc *doc, ob3d_buf *b) {
    uint32_t k;
    ob3d_buf_str(b, "{\"format\":\"" OB3D_JSON_FORMAT "\",\"chunks\":[");
    for (k = 0; k < doc->count; k++) {
        ob3d_buf_str(b, k ? ",\n" : "\n");
        ob3d_chunk_to_json(&doc->chunks[k], b);
    }
    ob3d_buf_str(b, doc->count ? "\n]}\n" : "]}\n");
    return b->failed ? -1 : 0;
}

int ob3d_stream_to_json(ob3d_stream *st, const ob3d_sink *sink, ob3d_error *err) {
    ob3d_item item;
    ob3d_buf out = {NULL, 0, 0, 0};
    int rc, open_records = 0;
    uint32_t chunks = 0, records = 0;
    ob3d_buf_str(&out, "{\"format\":\"" OB3D_JSON_FORMAT "\",\"chunks\":[");
    while ((rc = ob3d_stream_next(st, &item, err)) == 1) {
        if (item.kind == OB3D_ITEM_CHUNK) {
            if (open_records) ob3d_buf_str(&out, records ? "\n]}" : "]}");
            ob3d_buf_str(&out, chunks++ ? ",\n" : "\n");
            open_records = item.chunk == NULL;
            records = 0;
            if (item.chunk != NULL) {
                ob3d_chunk_to_json(item.chunk, &out);
            } else {
                ob3d_buf_str(&out, "{\"id\":");
                ob3d_json_string(&out, (const uint8_t *)item.id, 4);
                ob3d_buf_str(&out, ",\"records\":[");
            }
        } else {
            ob3d_buf_str(&out, records++ ? ",\n" : "\n");
            ob3d_record_to_json(item.chunk_kind, item.record.any, &out);
        }
        /* the text goes out as it grows, so that memory stays bounded */
        if (out.len > 65536) {
            if (out.failed || sink->write(sink->ctx, out.data, out.len) != 0) break;
            out.len = 0;
        }
    }
    if (rc == 0) {
        if (open_records) ob3d_buf_str(&out, records ? "\n]}" : "]}");
        ob3d_buf_str(&out, chunks ? "\n]}\n" : "]}\n");
    }
    if (rc != -1 && (out.failed || sink->write(sink->ctx, out.data, out.len) != 0)) {
        rc = ob3d_fail_io(err, "the text could not be written");
    }
    ob3d_buf_free(&out);
    return rc == 0 ? 0 : -1;
}

/* ------------------------------------------------------------ reading */

static void *zalloc(ob3d_arena *a, size_t size) {
    void *p = ob3d_arena_alloc(a, size);
    if (p != NULL) memset(p, 0, size);
    return p;
}

static int jin_ob3d_name(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "name" };
    struct ob3d_ob3d_name *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_ob3d_name *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.ob3d_name = v;
    if (ob3d_json_to_text(ob3d_json_get(o, "name"), &v->name, err, "name") != 0) return -1;
    return 0;
}

static int jin_ob3d_parent(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "parent" };
    struct ob3d_ob3d_parent *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_ob3d_parent *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.ob3d_parent = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "parent"), INT64_C(0), INT64_C(4294967295), &iv, err, "parent") != 0) return -1;
        v->parent = (uint32_t)iv;
    }
    return 0;
}

static int jin_ob3d_clone(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "clone" };
    struct ob3d_ob3d_clone *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_ob3d_clone *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.ob3d_clone = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "clone"), INT64_C(0), INT64_C(4294967295), &iv, err, "clone") != 0) return -1;
        v->clone = (uint32_t)iv;
    }
    return 0;
}

static int jin_ob3d_rel_surf(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "relsurf" };
    struct ob3d_ob3d_rel_surf *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_ob3d_rel_surf *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.ob3d_rel_surf = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "relsurf"), INT64_C(0), INT64_C(4294967295), &iv, err, "relsurf") != 0) return -1;
        v->relsurf = (uint32_t)iv;
    }
    return 0;
}

static int jin_ob3d_time_stamp(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "timestamp" };
    struct ob3d_ob3d_time_stamp *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_ob3d_time_stamp *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.ob3d_time_stamp = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "timestamp"), s->timefloat, &v->timestamp, err, "timestamp") != 0) return -1;
    return 0;
}

static int jin_ob3d_cycle(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "start", "length" };
    struct ob3d_ob3d_cycle *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_ob3d_cycle *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.ob3d_cycle = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "start"), s->timefloat, &v->start, err, "start") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "length"), s->timefloat, &v->length, err, "length") != 0) return -1;
    return 0;
}

static int jin_ob3d_interpolation(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "status" };
    struct ob3d_ob3d_interpolation *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_ob3d_interpolation *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.ob3d_interpolation = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "status"), INT64_C(0), INT64_C(4294967295), &iv, err, "status") != 0) return -1;
        v->status = (uint32_t)iv;
    }
    return 0;
}

static int jin_ob3d_texture(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "texture" };
    struct ob3d_ob3d_texture *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_ob3d_texture *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.ob3d_texture = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "texture"), INT64_C(0), INT64_C(4294967295), &iv, err, "texture") != 0) return -1;
        v->texture = (uint32_t)iv;
    }
    return 0;
}

static int jin_ob3d_script(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "name" };
    struct ob3d_ob3d_script *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_ob3d_script *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.ob3d_script = v;
    if (ob3d_json_to_text(ob3d_json_get(o, "name"), &v->name, err, "name") != 0) return -1;
    return 0;
}

static int jin_vert_position(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "position" };
    struct ob3d_vert_position *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_vert_position *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.vert_position = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "position");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "position") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->coorfloat, &v->position[k], err, "position") != 0) return -1;
        }
    }
    return 0;
}

static int jin_vert_velocity(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "velocity" };
    struct ob3d_vert_velocity *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_vert_velocity *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.vert_velocity = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "velocity");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "velocity") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->coorfloat, &v->velocity[k], err, "velocity") != 0) return -1;
        }
    }
    return 0;
}

static int jin_spln_basis(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "basisnum" };
    struct ob3d_spln_basis *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_spln_basis *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.spln_basis = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "basisnum"), INT64_C(0), INT64_C(65535), &iv, err, "basisnum") != 0) return -1;
        v->basisnum = (uint16_t)iv;
    }
    return 0;
}

static int jin_spln_nurb_order(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "order" };
    struct ob3d_spln_nurb_order *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_spln_nurb_order *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.spln_nurb_order = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "order"), INT64_C(0), INT64_C(65535), &iv, err, "order") != 0) return -1;
        v->order = (uint16_t)iv;
    }
    return 0;
}

static int jin_spln_trim_surf(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "trimsurf" };
    struct ob3d_spln_trim_surf *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_spln_trim_surf *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.spln_trim_surf = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "trimsurf"), INT64_C(0), INT64_C(4294967295), &iv, err, "trimsurf") != 0) return -1;
        v->trimsurf = (uint32_t)iv;
    }
    return 0;
}

static int jin_spln_nurb_knots(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "knots" };
    struct ob3d_spln_nurb_knots *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_spln_nurb_knots *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.spln_nurb_knots = v;
    if (ob3d_json_to_floats(ob3d_json_get(o, "knots"), s->float_, a, &v->knots_count, &v->knots, err, "knots") != 0) return -1;
    return 0;
}

static int jin_spln_nurb_weights(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "weights" };
    struct ob3d_spln_nurb_weights *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_spln_nurb_weights *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.spln_nurb_weights = v;
    if (ob3d_json_to_floats(ob3d_json_get(o, "weights"), s->coorfloat, a, &v->weights_count, &v->weights, err, "weights") != 0) return -1;
    return 0;
}

static int jin_prim_points(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "points" };
    struct ob3d_prim_points *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_prim_points *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.prim_points = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "points");
        uint32_t k;
        int64_t iv;
        if (ob3d_json_to_list(arr, 0u, err, "points") != 0) return -1;
        v->points_count = arr->n;
        v->points = (uint32_t *)ob3d_arena_array(a, arr->n ? arr->n : 1u, sizeof(uint32_t));
        if (v->points == NULL) return ob3d_fail_model(err, "points", "out of memory");
        for (k = 0; k < arr->n; k++) {
            if (ob3d_json_to_int(&arr->v.items[k], INT64_C(0), INT64_C(4294967295), &iv, err, "points") != 0) return -1;
            v->points[k] = (uint32_t)iv;
        }
    }
    return 0;
}

static int jin_prim_poly_smoothing(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "smoothing" };
    struct ob3d_prim_poly_smoothing *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_prim_poly_smoothing *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.prim_poly_smoothing = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "smoothing"), INT64_C(0), INT64_C(65535), &iv, err, "smoothing") != 0) return -1;
        v->smoothing = (uint16_t)iv;
    }
    return 0;
}

static int jin_prim_surf_basis(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "ubasis", "vbasis" };
    struct ob3d_prim_surf_basis *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_prim_surf_basis *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.prim_surf_basis = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "ubasis"), INT64_C(0), INT64_C(65535), &iv, err, "ubasis") != 0) return -1;
        v->ubasis = (uint16_t)iv;
    }
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "vbasis"), INT64_C(0), INT64_C(65535), &iv, err, "vbasis") != 0) return -1;
        v->vbasis = (uint16_t)iv;
    }
    return 0;
}

static int jin_prim_nurb_order(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "uorder", "vorder" };
    struct ob3d_prim_nurb_order *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_prim_nurb_order *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.prim_nurb_order = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "uorder"), INT64_C(0), INT64_C(65535), &iv, err, "uorder") != 0) return -1;
        v->uorder = (uint16_t)iv;
    }
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "vorder"), INT64_C(0), INT64_C(65535), &iv, err, "vorder") != 0) return -1;
        v->vorder = (uint16_t)iv;
    }
    return 0;
}

static int jin_prim_contours(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "ucon", "vcon" };
    struct ob3d_prim_contours *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_prim_contours *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.prim_contours = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "ucon"), INT64_C(0), INT64_C(65535), &iv, err, "ucon") != 0) return -1;
        v->ucon = (uint16_t)iv;
    }
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "vcon"), INT64_C(0), INT64_C(65535), &iv, err, "vcon") != 0) return -1;
        v->vcon = (uint16_t)iv;
    }
    return 0;
}

static int jin_prim_nurb_knots(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "uknots", "vknots" };
    struct ob3d_prim_nurb_knots *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_prim_nurb_knots *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.prim_nurb_knots = v;
    if (ob3d_json_to_floats(ob3d_json_get(o, "uknots"), s->float_, a, &v->uknots_count, &v->uknots, err, "uknots") != 0) return -1;
    if (ob3d_json_to_floats(ob3d_json_get(o, "vknots"), s->float_, a, &v->vknots_count, &v->vknots, err, "vknots") != 0) return -1;
    return 0;
}

static int jin_prim_nurb_weights(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "weights" };
    struct ob3d_prim_nurb_weights *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_prim_nurb_weights *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.prim_nurb_weights = v;
    if (ob3d_json_to_floats(ob3d_json_get(o, "weights"), s->coorfloat, a, &v->weights_count, &v->weights, err, "weights") != 0) return -1;
    return 0;
}

static int jin_prim_texture_space(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "umin", "vmin", "umax", "vmax" };
    struct ob3d_prim_texture_space *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_prim_texture_space *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.prim_texture_space = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "umin"), s->float_, &v->umin, err, "umin") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "vmin"), s->float_, &v->vmin, err, "vmin") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "umax"), s->float_, &v->umax, err, "umax") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "vmax"), s->float_, &v->vmax, err, "vmax") != 0) return -1;
    return 0;
}

static int jin_prim_rectangular_solid(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag" };
    (void)s;
    (void)a;
    t->u.any = NULL;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    return 0;
}

static int jin_prim_ellipsoid(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag" };
    (void)s;
    (void)a;
    t->u.any = NULL;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    return 0;
}

static int jin_prim_prism(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "hierindex" };
    struct ob3d_prim_prism *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_prim_prism *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.prim_prism = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "hierindex"), INT64_C(0), INT64_C(4294967295), &iv, err, "hierindex") != 0) return -1;
        v->hierindex = (uint32_t)iv;
    }
    return 0;
}

static int jin_prim_surface_revolution(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "axis", "anglerev" };
    struct ob3d_prim_surface_revolution *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_prim_surface_revolution *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.prim_surface_revolution = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "axis"), INT64_C(0), INT64_C(65535), &iv, err, "axis") != 0) return -1;
        v->axis = (uint16_t)iv;
    }
    if (ob3d_json_to_float(ob3d_json_get(o, "anglerev"), s->float_, &v->anglerev, err, "anglerev") != 0) return -1;
    return 0;
}

static int jin_prim_semi_infinite_space(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "vec1", "vec2" };
    struct ob3d_prim_semi_infinite_space *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_prim_semi_infinite_space *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.prim_semi_infinite_space = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "vec1");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "vec1") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->coorfloat, &v->vec_1[k], err, "vec1") != 0) return -1;
        }
    }
    {
        const ob3d_json *arr = ob3d_json_get(o, "vec2");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "vec2") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->coorfloat, &v->vec_2[k], err, "vec2") != 0) return -1;
        }
    }
    return 0;
}

static int jin_prim_ri_sphere(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "radius", "zmin", "zmax", "thetamax" };
    struct ob3d_prim_ri_sphere *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_prim_ri_sphere *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.prim_ri_sphere = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "radius"), s->coorfloat, &v->radius, err, "radius") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "zmin"), s->coorfloat, &v->zmin, err, "zmin") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "zmax"), s->coorfloat, &v->zmax, err, "zmax") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "thetamax"), s->float_, &v->thetamax, err, "thetamax") != 0) return -1;
    return 0;
}

static int jin_prim_ri_cone(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "radius", "height", "thetamax" };
    struct ob3d_prim_ri_cone *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_prim_ri_cone *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.prim_ri_cone = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "radius"), s->coorfloat, &v->radius, err, "radius") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "height"), s->coorfloat, &v->height, err, "height") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "thetamax"), s->float_, &v->thetamax, err, "thetamax") != 0) return -1;
    return 0;
}

static int jin_prim_ri_disk(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "radius", "height", "thetamax" };
    struct ob3d_prim_ri_disk *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_prim_ri_disk *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.prim_ri_disk = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "radius"), s->coorfloat, &v->radius, err, "radius") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "height"), s->coorfloat, &v->height, err, "height") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "thetamax"), s->float_, &v->thetamax, err, "thetamax") != 0) return -1;
    return 0;
}

static int jin_prim_ri_cylinder(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "radius", "zmin", "zmax", "thetamax" };
    struct ob3d_prim_ri_cylinder *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_prim_ri_cylinder *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.prim_ri_cylinder = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "radius"), s->coorfloat, &v->radius, err, "radius") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "zmin"), s->coorfloat, &v->zmin, err, "zmin") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "zmax"), s->coorfloat, &v->zmax, err, "zmax") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "thetamax"), s->float_, &v->thetamax, err, "thetamax") != 0) return -1;
    return 0;
}

static int jin_prim_hyperboloid(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "point1", "point2", "thetamax" };
    struct ob3d_prim_hyperboloid *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_prim_hyperboloid *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.prim_hyperboloid = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "point1");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "point1") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->coorfloat, &v->point_1[k], err, "point1") != 0) return -1;
        }
    }
    {
        const ob3d_json *arr = ob3d_json_get(o, "point2");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "point2") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->coorfloat, &v->point_2[k], err, "point2") != 0) return -1;
        }
    }
    if (ob3d_json_to_float(ob3d_json_get(o, "thetamax"), s->float_, &v->thetamax, err, "thetamax") != 0) return -1;
    return 0;
}

static int jin_prim_ri_paraboloid(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "radiusmax", "zmin", "zmax", "thetamax" };
    struct ob3d_prim_ri_paraboloid *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_prim_ri_paraboloid *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.prim_ri_paraboloid = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "radiusmax"), s->coorfloat, &v->radiusmax, err, "radiusmax") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "zmin"), s->coorfloat, &v->zmin, err, "zmin") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "zmax"), s->coorfloat, &v->zmax, err, "zmax") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "thetamax"), s->float_, &v->thetamax, err, "thetamax") != 0) return -1;
    return 0;
}

static int jin_prim_ri_torus(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "majorrad", "minorrad", "phimin", "phimax", "thetamax" };
    struct ob3d_prim_ri_torus *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_prim_ri_torus *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.prim_ri_torus = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "majorrad"), s->coorfloat, &v->majorrad, err, "majorrad") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "minorrad"), s->coorfloat, &v->minorrad, err, "minorrad") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "phimin"), s->coorfloat, &v->phimin, err, "phimin") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "phimax"), s->coorfloat, &v->phimax, err, "phimax") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "thetamax"), s->float_, &v->thetamax, err, "thetamax") != 0) return -1;
    return 0;
}

static int jin_hier_type(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "type" };
    struct ob3d_hier_type *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_hier_type *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.hier_type = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "type"), INT64_C(0), INT64_C(4294967295), &iv, err, "type") != 0) return -1;
        v->type = (uint32_t)iv;
    }
    return 0;
}

static int jin_hier_custom_type_name(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "name" };
    struct ob3d_hier_custom_type_name *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_hier_custom_type_name *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.hier_custom_type_name = v;
    if (ob3d_json_to_text(ob3d_json_get(o, "name"), &v->name, err, "name") != 0) return -1;
    return 0;
}

static int jin_hier_hier_status(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "status" };
    struct ob3d_hier_hier_status *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_hier_hier_status *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.hier_hier_status = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "status"), INT64_C(0), INT64_C(4294967295), &iv, err, "status") != 0) return -1;
        v->status = (uint32_t)iv;
    }
    return 0;
}

static int jin_hier_bounding_box(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "low", "high" };
    struct ob3d_hier_bounding_box *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_hier_bounding_box *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.hier_bounding_box = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "low");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "low") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->float_, &v->low[k], err, "low") != 0) return -1;
        }
    }
    {
        const ob3d_json *arr = ob3d_json_get(o, "high");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "high") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->float_, &v->high[k], err, "high") != 0) return -1;
        }
    }
    return 0;
}

static int jin_hier_lamp_type(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "lamptype" };
    struct ob3d_hier_lamp_type *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_hier_lamp_type *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.hier_lamp_type = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "lamptype"), INT64_C(0), INT64_C(65535), &iv, err, "lamptype") != 0) return -1;
        v->lamptype = (uint16_t)iv;
    }
    return 0;
}

static int jin_hier_size(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "size" };
    struct ob3d_hier_size *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_hier_size *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.hier_size = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "size");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "size") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->coorfloat, &v->size[k], err, "size") != 0) return -1;
        }
    }
    return 0;
}

static int jin_hier_shear(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "shear" };
    struct ob3d_hier_shear *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_hier_shear *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.hier_shear = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "shear");
        uint32_t k;
        if (ob3d_json_to_list(arr, 6u, err, "shear") != 0) return -1;
        for (k = 0; k < 6u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->coorfloat, &v->shear[k], err, "shear") != 0) return -1;
        }
    }
    return 0;
}

static int jin_hier_local_origin(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "locorig" };
    struct ob3d_hier_local_origin *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_hier_local_origin *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.hier_local_origin = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "locorig");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "locorig") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->coorfloat, &v->locorig[k], err, "locorig") != 0) return -1;
        }
    }
    return 0;
}

static int jin_hier_velocity(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "velocity" };
    struct ob3d_hier_velocity *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_hier_velocity *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.hier_velocity = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "velocity");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "velocity") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->coorfloat, &v->velocity[k], err, "velocity") != 0) return -1;
        }
    }
    return 0;
}

static int jin_hier_axes(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "axes" };
    struct ob3d_hier_axes *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_hier_axes *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.hier_axes = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "axes");
        uint32_t k;
        if (ob3d_json_to_list(arr, 9u, err, "axes") != 0) return -1;
        for (k = 0; k < 9u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->coorfloat, &v->axes[k], err, "axes") != 0) return -1;
        }
    }
    return 0;
}

static int jin_hier_ypr_angles(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "yprang" };
    struct ob3d_hier_ypr_angles *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_hier_ypr_angles *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.hier_ypr_angles = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "yprang");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "yprang") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->float_, &v->yprang[k], err, "yprang") != 0) return -1;
        }
    }
    return 0;
}

static int jin_hier_xyz_angles(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "xyzang" };
    struct ob3d_hier_xyz_angles *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_hier_xyz_angles *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.hier_xyz_angles = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "xyzang");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "xyzang") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->float_, &v->xyzang[k], err, "xyzang") != 0) return -1;
        }
    }
    return 0;
}

static int jin_hier_translate(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "trans" };
    struct ob3d_hier_translate *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_hier_translate *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.hier_translate = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "trans");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "trans") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->coorfloat, &v->trans[k], err, "trans") != 0) return -1;
        }
    }
    return 0;
}

static int jin_hier_rel_ypr_angles(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "yprang" };
    struct ob3d_hier_rel_ypr_angles *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_hier_rel_ypr_angles *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.hier_rel_ypr_angles = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "yprang");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "yprang") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->float_, &v->yprang[k], err, "yprang") != 0) return -1;
        }
    }
    return 0;
}

static int jin_hier_rel_xyz_angles(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "xyzang" };
    struct ob3d_hier_rel_xyz_angles *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_hier_rel_xyz_angles *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.hier_rel_xyz_angles = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "xyzang");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "xyzang") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->float_, &v->xyzang[k], err, "xyzang") != 0) return -1;
        }
    }
    return 0;
}

static int jin_obsv_observer_hierarchy(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "index" };
    struct ob3d_obsv_observer_hierarchy *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_obsv_observer_hierarchy *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.obsv_observer_hierarchy = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "index"), INT64_C(0), INT64_C(4294967295), &iv, err, "index") != 0) return -1;
        v->index = (uint32_t)iv;
    }
    return 0;
}

static int jin_obsv_target_hierarchy(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "index" };
    struct ob3d_obsv_target_hierarchy *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_obsv_target_hierarchy *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.obsv_target_hierarchy = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "index"), INT64_C(0), INT64_C(4294967295), &iv, err, "index") != 0) return -1;
        v->index = (uint32_t)iv;
    }
    return 0;
}

static int jin_obsv_observer(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "Observer" };
    struct ob3d_obsv_observer *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_obsv_observer *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.obsv_observer = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "Observer");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "Observer") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->coorfloat, &v->observer[k], err, "Observer") != 0) return -1;
        }
    }
    return 0;
}

static int jin_obsv_target(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "Target" };
    struct ob3d_obsv_target *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_obsv_target *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.obsv_target = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "Target");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "Target") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->coorfloat, &v->target[k], err, "Target") != 0) return -1;
        }
    }
    return 0;
}

static int jin_obsv_distance(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "Distance" };
    struct ob3d_obsv_distance *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_obsv_distance *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.obsv_distance = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "Distance");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "Distance") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->coorfloat, &v->distance[k], err, "Distance") != 0) return -1;
        }
    }
    return 0;
}

static int jin_obsv_orientation(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "yprang" };
    struct ob3d_obsv_orientation *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_obsv_orientation *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.obsv_orientation = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "yprang");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "yprang") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->float_, &v->yprang[k], err, "yprang") != 0) return -1;
        }
    }
    return 0;
}

static int jin_obsv_tilt(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "tilt" };
    struct ob3d_obsv_tilt *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_obsv_tilt *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.obsv_tilt = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "tilt"), s->float_, &v->tilt, err, "tilt") != 0) return -1;
    return 0;
}

static int jin_obsv_field_of_view(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "fieldofview" };
    struct ob3d_obsv_field_of_view *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_obsv_field_of_view *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.obsv_field_of_view = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "fieldofview"), s->float_, &v->fieldofview, err, "fieldofview") != 0) return -1;
    return 0;
}

static int jin_obsv_recording_medium(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "recwidth", "recheight" };
    struct ob3d_obsv_recording_medium *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_obsv_recording_medium *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.obsv_recording_medium = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "recwidth"), s->float_, &v->recwidth, err, "recwidth") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "recheight"), s->float_, &v->recheight, err, "recheight") != 0) return -1;
    return 0;
}

static int jin_obsv_focal_length(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "FocalLength" };
    struct ob3d_obsv_focal_length *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_obsv_focal_length *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.obsv_focal_length = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "FocalLength"), s->float_, &v->focal_length, err, "FocalLength") != 0) return -1;
    return 0;
}

static int jin_obsv_aperture(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "aperture" };
    struct ob3d_obsv_aperture *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_obsv_aperture *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.obsv_aperture = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "aperture"), s->float_, &v->aperture, err, "aperture") != 0) return -1;
    return 0;
}

static int jin_obsv_stop_number(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "stopnum" };
    struct ob3d_obsv_stop_number *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_obsv_stop_number *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.obsv_stop_number = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "stopnum"), s->float_, &v->stopnum, err, "stopnum") != 0) return -1;
    return 0;
}

static int jin_obsv_shutter_speed(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "shutspeed" };
    struct ob3d_obsv_shutter_speed *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_obsv_shutter_speed *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.obsv_shutter_speed = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "shutspeed"), s->float_, &v->shutspeed, err, "shutspeed") != 0) return -1;
    return 0;
}

static int jin_obsv_separation(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "separation" };
    struct ob3d_obsv_separation *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_obsv_separation *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.obsv_separation = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "separation"), s->float_, &v->separation, err, "separation") != 0) return -1;
    return 0;
}

static int jin_disp_window_parms(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "left", "top", "width", "height" };
    struct ob3d_disp_window_parms *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_disp_window_parms *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.disp_window_parms = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "left"), INT64_C(-32768), INT64_C(32767), &iv, err, "left") != 0) return -1;
        v->left = (int16_t)iv;
    }
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "top"), INT64_C(-32768), INT64_C(32767), &iv, err, "top") != 0) return -1;
        v->top = (int16_t)iv;
    }
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "width"), INT64_C(-32768), INT64_C(32767), &iv, err, "width") != 0) return -1;
        v->width = (int16_t)iv;
    }
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "height"), INT64_C(-32768), INT64_C(32767), &iv, err, "height") != 0) return -1;
        v->height = (int16_t)iv;
    }
    return 0;
}

static int jin_disp_view_status(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "viewstatus" };
    struct ob3d_disp_view_status *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_disp_view_status *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.disp_view_status = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "viewstatus"), INT64_C(0), INT64_C(4294967295), &iv, err, "viewstatus") != 0) return -1;
        v->viewstatus = (uint32_t)iv;
    }
    return 0;
}

static int jin_disp_frame_rate(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "framerate" };
    struct ob3d_disp_frame_rate *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_disp_frame_rate *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.disp_frame_rate = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "framerate"), s->float_, &v->framerate, err, "framerate") != 0) return -1;
    return 0;
}

static int jin_back_ground_texture(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "texindex" };
    struct ob3d_back_ground_texture *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_back_ground_texture *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.back_ground_texture = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "texindex"), INT64_C(0), INT64_C(4294967295), &iv, err, "texindex") != 0) return -1;
        v->texindex = (uint32_t)iv;
    }
    return 0;
}

static int jin_back_sky_texture(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "texindex" };
    struct ob3d_back_sky_texture *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_back_sky_texture *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.back_sky_texture = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "texindex"), INT64_C(0), INT64_C(4294967295), &iv, err, "texindex") != 0) return -1;
        v->texindex = (uint32_t)iv;
    }
    return 0;
}

static int jin_back_enviro_texture(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "texindex" };
    struct ob3d_back_enviro_texture *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_back_enviro_texture *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.back_enviro_texture = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "texindex"), INT64_C(0), INT64_C(4294967295), &iv, err, "texindex") != 0) return -1;
        v->texindex = (uint32_t)iv;
    }
    return 0;
}

static int jin_attr_colour_size(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "cols" };
    struct ob3d_attr_colour_size *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_colour_size *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_colour_size = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "cols"), INT64_C(0), INT64_C(65535), &iv, err, "cols") != 0) return -1;
        v->cols = (uint16_t)iv;
    }
    return 0;
}

static int jin_attr_diffuse(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "diffuse" };
    struct ob3d_attr_diffuse *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_diffuse *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_diffuse = v;
    if (ob3d_json_to_floats(ob3d_json_get(o, "diffuse"), s->attfloat, a, &v->diffuse_count, &v->diffuse, err, "diffuse") != 0) return -1;
    return 0;
}

static int jin_attr_reflect(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "reflect" };
    struct ob3d_attr_reflect *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_reflect *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_reflect = v;
    if (ob3d_json_to_floats(ob3d_json_get(o, "reflect"), s->attfloat, a, &v->reflect_count, &v->reflect, err, "reflect") != 0) return -1;
    return 0;
}

static int jin_attr_transmit(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "transmit" };
    struct ob3d_attr_transmit *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_transmit *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_transmit = v;
    if (ob3d_json_to_floats(ob3d_json_get(o, "transmit"), s->attfloat, a, &v->transmit_count, &v->transmit, err, "transmit") != 0) return -1;
    return 0;
}

static int jin_attr_ambient(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "ambient" };
    struct ob3d_attr_ambient *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_ambient *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_ambient = v;
    if (ob3d_json_to_floats(ob3d_json_get(o, "ambient"), s->attfloat, a, &v->ambient_count, &v->ambient, err, "ambient") != 0) return -1;
    return 0;
}

static int jin_attr_illumin(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "illumin" };
    struct ob3d_attr_illumin *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_illumin *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_illumin = v;
    if (ob3d_json_to_floats(ob3d_json_get(o, "illumin"), s->attfloat, a, &v->illumin_count, &v->illumin, err, "illumin") != 0) return -1;
    return 0;
}

static int jin_attr_opacity(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "opacity" };
    struct ob3d_attr_opacity *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_opacity *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_opacity = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "opacity"), s->attfloat, &v->opacity, err, "opacity") != 0) return -1;
    return 0;
}

static int jin_attr_index_refract(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "indexref" };
    struct ob3d_attr_index_refract *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_index_refract *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_index_refract = v;
    if (ob3d_json_to_floats(ob3d_json_get(o, "indexref"), s->float_, a, &v->indexref_count, &v->indexref, err, "indexref") != 0) return -1;
    return 0;
}

static int jin_attr_spec_high_light(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "specularpercent", "roughness" };
    struct ob3d_attr_spec_high_light *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_spec_high_light *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_spec_high_light = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "specularpercent"), s->attfloat, &v->specularpercent, err, "specularpercent") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "roughness"), s->attfloat, &v->roughness, err, "roughness") != 0) return -1;
    return 0;
}

static int jin_attr_phong_high_light(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "phongpercent", "phongsize" };
    struct ob3d_attr_phong_high_light *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_phong_high_light *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_phong_high_light = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "phongpercent"), s->attfloat, &v->phongpercent, err, "phongpercent") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "phongsize"), s->attfloat, &v->phongsize, err, "phongsize") != 0) return -1;
    return 0;
}

static int jin_attr_highlight_colour(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "highlight" };
    struct ob3d_attr_highlight_colour *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_highlight_colour *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_highlight_colour = v;
    if (ob3d_json_to_floats(ob3d_json_get(o, "highlight"), s->attfloat, a, &v->highlight_count, &v->highlight, err, "highlight") != 0) return -1;
    return 0;
}

static int jin_attr_light_intensity(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "intensity" };
    struct ob3d_attr_light_intensity *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_light_intensity *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_light_intensity = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "intensity"), s->attfloat, &v->intensity, err, "intensity") != 0) return -1;
    return 0;
}

static int jin_attr_light_direction(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "dir" };
    struct ob3d_attr_light_direction *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_light_direction *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_light_direction = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "dir");
        uint32_t k;
        if (ob3d_json_to_list(arr, 3u, err, "dir") != 0) return -1;
        for (k = 0; k < 3u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->coorfloat, &v->dir[k], err, "dir") != 0) return -1;
        }
    }
    return 0;
}

static int jin_attr_cone_light(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "coneangle", "conedeltaangle", "beamdistrib" };
    struct ob3d_attr_cone_light *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_cone_light *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_cone_light = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "coneangle"), s->float_, &v->coneangle, err, "coneangle") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "conedeltaangle"), s->float_, &v->conedeltaangle, err, "conedeltaangle") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "beamdistrib"), s->float_, &v->beamdistrib, err, "beamdistrib") != 0) return -1;
    return 0;
}

static int jin_attr_area_light(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "width", "height" };
    struct ob3d_attr_area_light *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_area_light *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_area_light = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "width"), INT64_C(0), INT64_C(65535), &iv, err, "width") != 0) return -1;
        v->width = (uint16_t)iv;
    }
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "height"), INT64_C(0), INT64_C(65535), &iv, err, "height") != 0) return -1;
        v->height = (uint16_t)iv;
    }
    return 0;
}

static int jin_attr_fog(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "col", "mindist" };
    struct ob3d_attr_fog *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_fog *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_fog = v;
    if (ob3d_json_to_floats(ob3d_json_get(o, "col"), s->attfloat, a, &v->col_count, &v->col, err, "col") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "mindist"), s->float_, &v->mindist, err, "mindist") != 0) return -1;
    return 0;
}

static int jin_attr_depth_cue(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "col", "mindist", "maxdist" };
    struct ob3d_attr_depth_cue *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_depth_cue *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_depth_cue = v;
    if (ob3d_json_to_floats(ob3d_json_get(o, "col"), s->attfloat, a, &v->col_count, &v->col, err, "col") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "mindist"), s->float_, &v->mindist, err, "mindist") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "maxdist"), s->float_, &v->maxdist, err, "maxdist") != 0) return -1;
    return 0;
}

static int jin_attr_environ_illumin(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "illum" };
    struct ob3d_attr_environ_illumin *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_environ_illumin *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_environ_illumin = v;
    if (ob3d_json_to_floats(ob3d_json_get(o, "illum"), s->attfloat, a, &v->illum_count, &v->illum, err, "illum") != 0) return -1;
    return 0;
}

static int jin_attr_env_index_refract(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "index" };
    struct ob3d_attr_env_index_refract *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_attr_env_index_refract *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.attr_env_index_refract = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "index"), s->float_, &v->index, err, "index") != 0) return -1;
    return 0;
}

static int jin_txtr_default(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "attindex" };
    struct ob3d_txtr_default *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_txtr_default *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.txtr_default = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "attindex"), INT64_C(0), INT64_C(4294967295), &iv, err, "attindex") != 0) return -1;
        v->attindex = (uint32_t)iv;
    }
    return 0;
}

static int jin_txtr_render_type(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "rendertype" };
    struct ob3d_txtr_render_type *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_txtr_render_type *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.txtr_render_type = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "rendertype"), INT64_C(0), INT64_C(4294967295), &iv, err, "rendertype") != 0) return -1;
        v->rendertype = (uint32_t)iv;
    }
    return 0;
}

static int jin_txtr_space(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "size" };
    struct ob3d_txtr_space *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_txtr_space *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.txtr_space = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "size"), INT64_C(0), INT64_C(65535), &iv, err, "size") != 0) return -1;
        v->size = (uint16_t)iv;
    }
    return 0;
}

static int jin_txtr_bounding_box(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "low", "high" };
    struct ob3d_txtr_bounding_box *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_txtr_bounding_box *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.txtr_bounding_box = v;
    if (ob3d_json_to_floats(ob3d_json_get(o, "low"), s->coorfloat, a, &v->low_count, &v->low, err, "low") != 0) return -1;
    if (ob3d_json_to_floats(ob3d_json_get(o, "high"), s->coorfloat, a, &v->high_count, &v->high, err, "high") != 0) return -1;
    return 0;
}

static int jin_txtr_center(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "cen" };
    struct ob3d_txtr_center *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_txtr_center *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.txtr_center = v;
    if (ob3d_json_to_floats(ob3d_json_get(o, "cen"), s->coorfloat, a, &v->cen_count, &v->cen, err, "cen") != 0) return -1;
    return 0;
}

static int jin_txtr_bit_map(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "name", "channel" };
    struct ob3d_txtr_bit_map *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_txtr_bit_map *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.txtr_bit_map = v;
    if (ob3d_json_to_text(ob3d_json_get(o, "name"), &v->name, err, "name") != 0) return -1;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "channel"), INT64_C(0), INT64_C(65535), &iv, err, "channel") != 0) return -1;
        v->channel = (uint16_t)iv;
    }
    return 0;
}

static int jin_txtr_checker(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "scale", "att" };
    struct ob3d_txtr_checker *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_txtr_checker *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.txtr_checker = v;
    if (ob3d_json_to_floats(ob3d_json_get(o, "scale"), s->coorfloat, a, &v->scale_count, &v->scale, err, "scale") != 0) return -1;
    {
        const ob3d_json *arr = ob3d_json_get(o, "att");
        uint32_t k;
        int64_t iv;
        if (ob3d_json_to_list(arr, 2u, err, "att") != 0) return -1;
        for (k = 0; k < arr->n; k++) {
            if (ob3d_json_to_int(&arr->v.items[k], INT64_C(0), INT64_C(4294967295), &iv, err, "att") != 0) return -1;
            v->att[k] = (uint32_t)iv;
        }
    }
    return 0;
}

static int jin_txtr_gradient(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "att" };
    struct ob3d_txtr_gradient *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_txtr_gradient *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.txtr_gradient = v;
    {
        const ob3d_json *arr = ob3d_json_get(o, "att");
        uint32_t k;
        int64_t iv;
        if (ob3d_json_to_list(arr, 0u, err, "att") != 0) return -1;
        v->att_count = arr->n;
        v->att = (uint32_t *)ob3d_arena_array(a, arr->n ? arr->n : 1u, sizeof(uint32_t));
        if (v->att == NULL) return ob3d_fail_model(err, "att", "out of memory");
        for (k = 0; k < arr->n; k++) {
            if (ob3d_json_to_int(&arr->v.items[k], INT64_C(0), INT64_C(4294967295), &iv, err, "att") != 0) return -1;
            v->att[k] = (uint32_t)iv;
        }
    }
    return 0;
}

static int jin_txtr_brick(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "mortscale", "scale", "attindex" };
    struct ob3d_txtr_brick *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_txtr_brick *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.txtr_brick = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "mortscale"), s->coorfloat, &v->mortscale, err, "mortscale") != 0) return -1;
    if (ob3d_json_to_floats(ob3d_json_get(o, "scale"), s->coorfloat, a, &v->scale_count, &v->scale, err, "scale") != 0) return -1;
    {
        const ob3d_json *arr = ob3d_json_get(o, "attindex");
        uint32_t k;
        int64_t iv;
        if (ob3d_json_to_list(arr, 2u, err, "attindex") != 0) return -1;
        for (k = 0; k < arr->n; k++) {
            if (ob3d_json_to_int(&arr->v.items[k], INT64_C(0), INT64_C(4294967295), &iv, err, "attindex") != 0) return -1;
            v->attindex[k] = (uint32_t)iv;
        }
    }
    return 0;
}

static int jin_txtr_wood(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "ringscale", "lightcolour", "darkcolour" };
    struct ob3d_txtr_wood *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_txtr_wood *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.txtr_wood = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "ringscale"), s->float_, &v->ringscale, err, "ringscale") != 0) return -1;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "lightcolour"), INT64_C(0), INT64_C(4294967295), &iv, err, "lightcolour") != 0) return -1;
        v->lightcolour = (uint32_t)iv;
    }
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "darkcolour"), INT64_C(0), INT64_C(4294967295), &iv, err, "darkcolour") != 0) return -1;
        v->darkcolour = (uint32_t)iv;
    }
    return 0;
}

static int jin_txtr_wave(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "displacement", "phase", "amplitude", "wavelength", "damping" };
    struct ob3d_txtr_wave *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_txtr_wave *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.txtr_wave = v;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(o, "displacement"), INT64_C(-32768), INT64_C(32767), &iv, err, "displacement") != 0) return -1;
        v->displacement = (int16_t)iv;
    }
    if (ob3d_json_to_float(ob3d_json_get(o, "phase"), s->float_, &v->phase, err, "phase") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "amplitude"), s->float_, &v->amplitude, err, "amplitude") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "wavelength"), s->float_, &v->wavelength, err, "wavelength") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "damping"), s->float_, &v->damping, err, "damping") != 0) return -1;
    return 0;
}

static int jin_txtr_bump_map(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t,
                    ob3d_error *err) {
    static const char *const keys[] = { "tag", "minheight", "maxheight" };
    struct ob3d_txtr_bump_map *v;
    (void)s;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    v = (struct ob3d_txtr_bump_map *)zalloc(a, sizeof *v);
    if (v == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    t->u.txtr_bump_map = v;
    if (ob3d_json_to_float(ob3d_json_get(o, "minheight"), s->float_, &v->minheight, err, "minheight") != 0) return -1;
    if (ob3d_json_to_float(ob3d_json_get(o, "maxheight"), s->float_, &v->maxheight, err, "maxheight") != 0) return -1;
    return 0;
}

typedef int (*tag_parser)(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_tag *t, ob3d_error *err);

static const struct {
    const char *name;
    uint32_t id;
    tag_parser parse;
} tag_table[] = {
    {"OB3D_Name", OB3D_TAG_OB3D_NAME, jin_ob3d_name},
    {"OB3D_Parent", OB3D_TAG_OB3D_PARENT, jin_ob3d_parent},
    {"OB3D_Clone", OB3D_TAG_OB3D_CLONE, jin_ob3d_clone},
    {"OB3D_RelSurf", OB3D_TAG_OB3D_REL_SURF, jin_ob3d_rel_surf},
    {"OB3D_TimeStamp", OB3D_TAG_OB3D_TIME_STAMP, jin_ob3d_time_stamp},
    {"OB3D_Cycle", OB3D_TAG_OB3D_CYCLE, jin_ob3d_cycle},
    {"OB3D_Interpolation", OB3D_TAG_OB3D_INTERPOLATION, jin_ob3d_interpolation},
    {"OB3D_Texture", OB3D_TAG_OB3D_TEXTURE, jin_ob3d_texture},
    {"OB3D_Script", OB3D_TAG_OB3D_SCRIPT, jin_ob3d_script},
    {"VERT_Position", OB3D_TAG_VERT_POSITION, jin_vert_position},
    {"VERT_Velocity", OB3D_TAG_VERT_VELOCITY, jin_vert_velocity},
    {"SPLN_Basis", OB3D_TAG_SPLN_BASIS, jin_spln_basis},
    {"SPLN_NURB_Order", OB3D_TAG_SPLN_NURB_ORDER, jin_spln_nurb_order},
    {"SPLN_TrimSurf", OB3D_TAG_SPLN_TRIM_SURF, jin_spln_trim_surf},
    {"SPLN_NURBKnots", OB3D_TAG_SPLN_NURB_KNOTS, jin_spln_nurb_knots},
    {"SPLN_NURBWeights", OB3D_TAG_SPLN_NURB_WEIGHTS, jin_spln_nurb_weights},
    {"PRIM_Points", OB3D_TAG_PRIM_POINTS, jin_prim_points},
    {"PRIM_PolySmoothing", OB3D_TAG_PRIM_POLY_SMOOTHING, jin_prim_poly_smoothing},
    {"PRIM_SurfBasis", OB3D_TAG_PRIM_SURF_BASIS, jin_prim_surf_basis},
    {"PRIM_NURBOrder", OB3D_TAG_PRIM_NURB_ORDER, jin_prim_nurb_order},
    {"PRIM_Contours", OB3D_TAG_PRIM_CONTOURS, jin_prim_contours},
    {"PRIM_NURBKnots", OB3D_TAG_PRIM_NURB_KNOTS, jin_prim_nurb_knots},
    {"PRIM_NURBWeights", OB3D_TAG_PRIM_NURB_WEIGHTS, jin_prim_nurb_weights},
    {"PRIM_TextureSpace", OB3D_TAG_PRIM_TEXTURE_SPACE, jin_prim_texture_space},
    {"PRIM_RectangularSolid", OB3D_TAG_PRIM_RECTANGULAR_SOLID, jin_prim_rectangular_solid},
    {"PRIM_Ellipsoid", OB3D_TAG_PRIM_ELLIPSOID, jin_prim_ellipsoid},
    {"PRIM_Prism", OB3D_TAG_PRIM_PRISM, jin_prim_prism},
    {"PRIM_SurfaceRevolution", OB3D_TAG_PRIM_SURFACE_REVOLUTION, jin_prim_surface_revolution},
    {"PRIM_SemiInfiniteSpace", OB3D_TAG_PRIM_SEMI_INFINITE_SPACE, jin_prim_semi_infinite_space},
    {"PRIM_RiSphere", OB3D_TAG_PRIM_RI_SPHERE, jin_prim_ri_sphere},
    {"PRIM_RiCone", OB3D_TAG_PRIM_RI_CONE, jin_prim_ri_cone},
    {"PRIM_RiDisk", OB3D_TAG_PRIM_RI_DISK, jin_prim_ri_disk},
    {"PRIM_RiCylinder", OB3D_TAG_PRIM_RI_CYLINDER, jin_prim_ri_cylinder},
    {"PRIM_Hyperboloid", OB3D_TAG_PRIM_HYPERBOLOID, jin_prim_hyperboloid},
    {"PRIM_RiParaboloid", OB3D_TAG_PRIM_RI_PARABOLOID, jin_prim_ri_paraboloid},
    {"PRIM_RiTorus", OB3D_TAG_PRIM_RI_TORUS, jin_prim_ri_torus},
    {"HIER_Type", OB3D_TAG_HIER_TYPE, jin_hier_type},
    {"HIER_CustomTypeName", OB3D_TAG_HIER_CUSTOM_TYPE_NAME, jin_hier_custom_type_name},
    {"HIER_HierStatus", OB3D_TAG_HIER_HIER_STATUS, jin_hier_hier_status},
    {"HIER_BoundingBox", OB3D_TAG_HIER_BOUNDING_BOX, jin_hier_bounding_box},
    {"HIER_LampType", OB3D_TAG_HIER_LAMP_TYPE, jin_hier_lamp_type},
    {"HIER_Size", OB3D_TAG_HIER_SIZE, jin_hier_size},
    {"HIER_Shear", OB3D_TAG_HIER_SHEAR, jin_hier_shear},
    {"HIER_LocalOrigin", OB3D_TAG_HIER_LOCAL_ORIGIN, jin_hier_local_origin},
    {"HIER_Velocity", OB3D_TAG_HIER_VELOCITY, jin_hier_velocity},
    {"HIER_Axes", OB3D_TAG_HIER_AXES, jin_hier_axes},
    {"HIER_YPRAngles", OB3D_TAG_HIER_YPR_ANGLES, jin_hier_ypr_angles},
    {"HIER_XYZAngles", OB3D_TAG_HIER_XYZ_ANGLES, jin_hier_xyz_angles},
    {"HIER_Translate", OB3D_TAG_HIER_TRANSLATE, jin_hier_translate},
    {"HIER_RelYPRAngles", OB3D_TAG_HIER_REL_YPR_ANGLES, jin_hier_rel_ypr_angles},
    {"HIER_RelXYZAngles", OB3D_TAG_HIER_REL_XYZ_ANGLES, jin_hier_rel_xyz_angles},
    {"OBSV_ObserverHierarchy", OB3D_TAG_OBSV_OBSERVER_HIERARCHY, jin_obsv_observer_hierarchy},
    {"OBSV_TargetHierarchy", OB3D_TAG_OBSV_TARGET_HIERARCHY, jin_obsv_target_hierarchy},
    {"OBSV_Observer", OB3D_TAG_OBSV_OBSERVER, jin_obsv_observer},
    {"OBSV_Target", OB3D_TAG_OBSV_TARGET, jin_obsv_target},
    {"OBSV_Distance", OB3D_TAG_OBSV_DISTANCE, jin_obsv_distance},
    {"OBSV_Orientation", OB3D_TAG_OBSV_ORIENTATION, jin_obsv_orientation},
    {"OBSV_Tilt", OB3D_TAG_OBSV_TILT, jin_obsv_tilt},
    {"OBSV_FieldofView", OB3D_TAG_OBSV_FIELD_OF_VIEW, jin_obsv_field_of_view},
    {"OBSV_RecordingMedium", OB3D_TAG_OBSV_RECORDING_MEDIUM, jin_obsv_recording_medium},
    {"OBSV_FocalLength", OB3D_TAG_OBSV_FOCAL_LENGTH, jin_obsv_focal_length},
    {"OBSV_Aperture", OB3D_TAG_OBSV_APERTURE, jin_obsv_aperture},
    {"OBSV_StopNumber", OB3D_TAG_OBSV_STOP_NUMBER, jin_obsv_stop_number},
    {"OBSV_ShutterSpeed", OB3D_TAG_OBSV_SHUTTER_SPEED, jin_obsv_shutter_speed},
    {"OBSV_Separation", OB3D_TAG_OBSV_SEPARATION, jin_obsv_separation},
    {"DISP_WindowParms", OB3D_TAG_DISP_WINDOW_PARMS, jin_disp_window_parms},
    {"DISP_ViewStatus", OB3D_TAG_DISP_VIEW_STATUS, jin_disp_view_status},
    {"DISP_FrameRate", OB3D_TAG_DISP_FRAME_RATE, jin_disp_frame_rate},
    {"BACK_GroundTexture", OB3D_TAG_BACK_GROUND_TEXTURE, jin_back_ground_texture},
    {"BACK_SkyTexture", OB3D_TAG_BACK_SKY_TEXTURE, jin_back_sky_texture},
    {"BACK_EnviroTexture", OB3D_TAG_BACK_ENVIRO_TEXTURE, jin_back_enviro_texture},
    {"ATTR_ColourSize", OB3D_TAG_ATTR_COLOUR_SIZE, jin_attr_colour_size},
    {"ATTR_Diffuse", OB3D_TAG_ATTR_DIFFUSE, jin_attr_diffuse},
    {"ATTR_Reflect", OB3D_TAG_ATTR_REFLECT, jin_attr_reflect},
    {"ATTR_Transmit", OB3D_TAG_ATTR_TRANSMIT, jin_attr_transmit},
    {"ATTR_Ambient", OB3D_TAG_ATTR_AMBIENT, jin_attr_ambient},
    {"ATTR_Illumin", OB3D_TAG_ATTR_ILLUMIN, jin_attr_illumin},
    {"ATTR_Opacity", OB3D_TAG_ATTR_OPACITY, jin_attr_opacity},
    {"ATTR_IndexRefract", OB3D_TAG_ATTR_INDEX_REFRACT, jin_attr_index_refract},
    {"ATTR_SpecHighLight", OB3D_TAG_ATTR_SPEC_HIGH_LIGHT, jin_attr_spec_high_light},
    {"ATTR_PhongHighLight", OB3D_TAG_ATTR_PHONG_HIGH_LIGHT, jin_attr_phong_high_light},
    {"ATTR_HighlightColour", OB3D_TAG_ATTR_HIGHLIGHT_COLOUR, jin_attr_highlight_colour},
    {"ATTR_LightIntensity", OB3D_TAG_ATTR_LIGHT_INTENSITY, jin_attr_light_intensity},
    {"ATTR_LightDirection", OB3D_TAG_ATTR_LIGHT_DIRECTION, jin_attr_light_direction},
    {"ATTR_ConeLight", OB3D_TAG_ATTR_CONE_LIGHT, jin_attr_cone_light},
    {"ATTR_AreaLight", OB3D_TAG_ATTR_AREA_LIGHT, jin_attr_area_light},
    {"ATTR_Fog", OB3D_TAG_ATTR_FOG, jin_attr_fog},
    {"ATTR_DepthCue", OB3D_TAG_ATTR_DEPTH_CUE, jin_attr_depth_cue},
    {"ATTR_EnvironIllumin", OB3D_TAG_ATTR_ENVIRON_ILLUMIN, jin_attr_environ_illumin},
    {"ATTR_EnvIndexRefract", OB3D_TAG_ATTR_ENV_INDEX_REFRACT, jin_attr_env_index_refract},
    {"TXTR_Default", OB3D_TAG_TXTR_DEFAULT, jin_txtr_default},
    {"TXTR_RenderType", OB3D_TAG_TXTR_RENDER_TYPE, jin_txtr_render_type},
    {"TXTR_Space", OB3D_TAG_TXTR_SPACE, jin_txtr_space},
    {"TXTR_BoundingBox", OB3D_TAG_TXTR_BOUNDING_BOX, jin_txtr_bounding_box},
    {"TXTR_Center", OB3D_TAG_TXTR_CENTER, jin_txtr_center},
    {"TXTR_BitMap", OB3D_TAG_TXTR_BIT_MAP, jin_txtr_bit_map},
    {"TXTR_Checker", OB3D_TAG_TXTR_CHECKER, jin_txtr_checker},
    {"TXTR_Gradient", OB3D_TAG_TXTR_GRADIENT, jin_txtr_gradient},
    {"TXTR_Brick", OB3D_TAG_TXTR_BRICK, jin_txtr_brick},
    {"TXTR_Wood", OB3D_TAG_TXTR_WOOD, jin_txtr_wood},
    {"TXTR_Wave", OB3D_TAG_TXTR_WAVE, jin_txtr_wave},
    {"TXTR_BumpMap", OB3D_TAG_TXTR_BUMP_MAP, jin_txtr_bump_map},
};

static int jin_tags(const ob3d_json *list, const ob3d_settings *s, ob3d_arena *a, ob3d_tags *out, ob3d_error *err) {
    uint32_t k;
    if (ob3d_json_to_list(list, 0, err, "tags") != 0) return -1;
    out->count = list->n;
    out->items = (ob3d_tag *)zalloc(a, (list->n ? list->n : 1u) * sizeof(ob3d_tag));
    if (out->items == NULL) return ob3d_fail_model(err, "tags", "out of memory");
    for (k = 0; k < list->n; k++) {
        const ob3d_json *item = &list->v.items[k];
        const ob3d_json *name = ob3d_json_get(item, "tag");
        size_t t;
        int rc = -1;
        if (name == NULL || name->type != OB3D_JSON_STRING) {
            ob3d_m_json_tag_object(err, NULL);
        } else {
            for (t = 0; t < sizeof tag_table / sizeof tag_table[0]; t++) {
                if (strlen(tag_table[t].name) == name->n && memcmp(tag_table[t].name, name->v.s, name->n) == 0) break;
            }
            if (t == sizeof tag_table / sizeof tag_table[0]) {
                char shown[136];
                ob3d_show(name->v.s, name->n, shown, sizeof shown);
                ob3d_m_json_tag_undefined(err, NULL, shown);
            } else {
                out->items[k].id = tag_table[t].id;
                rc = tag_table[t].parse(item, s, a, &out->items[k], err);
            }
        }
        if (rc != 0) {
            ob3d_err_within(err, "/tags/%lu", (unsigned long)k);
            return -1;
        }
    }
    return 0;
}

static int jinc_pref(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_chunk *out,
                      ob3d_error *err) {
    ob3d_pref_chunk *c = (ob3d_pref_chunk *)zalloc(a, sizeof *c);
    static const char *const keys[] = { "id", "Prefs" };
    (void)s;
    if (c == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    out->u.pref = c;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    if (ob3d_json_to_text(ob3d_json_get(o, "Prefs"), &c->prefs, err, "Prefs") != 0) return -1;
    return 0;
}

static int jinr_macr(const ob3d_json *r, const ob3d_settings *s, ob3d_arena *a,
                      ob3d_macr_record *rec, ob3d_error *err) {
    (void)s;
    (void)a;
    if (ob3d_json_to_text(ob3d_json_get(r, "name"), &rec->name, err, "name") != 0) return -1;
    if (ob3d_json_to_text(ob3d_json_get(r, "Macro"), &rec->macro, err, "Macro") != 0) return -1;
    return 0;
}

static int jinc_macr(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_chunk *out,
                      ob3d_error *err) {
    ob3d_macr_chunk *c = (ob3d_macr_chunk *)zalloc(a, sizeof *c);
    static const char *const keys[] = {"id", "records"};
    static const char *const rec_keys[] = { "name", "Macro" };
    const ob3d_json *list;
    uint32_t i;
    if (c == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    out->u.macr = c;
    if (ob3d_json_expect_keys(o, keys, 2, err) != 0) return -1;
    list = ob3d_json_get(o, "records");
    if (ob3d_json_to_list(list, 0, err, "records") != 0) return -1;
    c->count = list->n;
    c->records = (ob3d_macr_record *)zalloc(a, (list->n ? list->n : 1u) * sizeof(ob3d_macr_record));
    if (c->records == NULL) return ob3d_fail_model(err, "records", "out of memory");
    for (i = 0; i < list->n; i++) {
        const ob3d_json *r = &list->v.items[i];
        ob3d_macr_record *rec = &c->records[i];
        if (ob3d_json_expect_keys(r, rec_keys, sizeof rec_keys / sizeof rec_keys[0], err) != 0 ||
            jinr_macr(r, s, a, rec, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int jinr_sbas(const ob3d_json *r, const ob3d_settings *s, ob3d_arena *a,
                      ob3d_sbas_record *rec, ob3d_error *err) {
    (void)s;
    (void)a;
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(r, "basisnum"), INT64_C(0), INT64_C(65535), &iv, err, "basisnum") != 0) return -1;
        rec->basisnum = (uint16_t)iv;
    }
    {
        int64_t iv;
        if (ob3d_json_to_int(ob3d_json_get(r, "step"), INT64_C(0), INT64_C(65535), &iv, err, "step") != 0) return -1;
        rec->step = (uint16_t)iv;
    }
    {
        const ob3d_json *arr = ob3d_json_get(r, "Basis");
        uint32_t k;
        if (ob3d_json_to_list(arr, 16u, err, "Basis") != 0) return -1;
        for (k = 0; k < 16u; k++) {
            if (ob3d_json_to_float(&arr->v.items[k], s->coorfloat, &rec->basis[k], err, "Basis") != 0) return -1;
        }
    }
    return 0;
}

static int jinc_sbas(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_chunk *out,
                      ob3d_error *err) {
    ob3d_sbas_chunk *c = (ob3d_sbas_chunk *)zalloc(a, sizeof *c);
    static const char *const keys[] = {"id", "records"};
    static const char *const rec_keys[] = { "basisnum", "step", "Basis" };
    const ob3d_json *list;
    uint32_t i;
    if (c == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    out->u.sbas = c;
    if (ob3d_json_expect_keys(o, keys, 2, err) != 0) return -1;
    list = ob3d_json_get(o, "records");
    if (ob3d_json_to_list(list, 0, err, "records") != 0) return -1;
    c->count = list->n;
    c->records = (ob3d_sbas_record *)zalloc(a, (list->n ? list->n : 1u) * sizeof(ob3d_sbas_record));
    if (c->records == NULL) return ob3d_fail_model(err, "records", "out of memory");
    for (i = 0; i < list->n; i++) {
        const ob3d_json *r = &list->v.items[i];
        ob3d_sbas_record *rec = &c->records[i];
        if (ob3d_json_expect_keys(r, rec_keys, sizeof rec_keys / sizeof rec_keys[0], err) != 0 ||
            jinr_sbas(r, s, a, rec, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int jinr_trgb(const ob3d_json *r, const ob3d_settings *s, ob3d_arena *a,
                      ob3d_trgb_record *rec, ob3d_error *err) {
    (void)s;
    (void)a;
    if (ob3d_json_to_floats(ob3d_json_get(r, "ToRGB"), s->float_, a, &rec->to_rgb_count, &rec->to_rgb, err, "ToRGB") != 0) return -1;
    return 0;
}

static int jinc_trgb(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_chunk *out,
                      ob3d_error *err) {
    ob3d_trgb_chunk *c = (ob3d_trgb_chunk *)zalloc(a, sizeof *c);
    static const char *const keys[] = {"id", "records"};
    static const char *const rec_keys[] = { "ToRGB" };
    const ob3d_json *list;
    uint32_t i;
    if (c == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    out->u.trgb = c;
    if (ob3d_json_expect_keys(o, keys, 2, err) != 0) return -1;
    list = ob3d_json_get(o, "records");
    if (ob3d_json_to_list(list, 0, err, "records") != 0) return -1;
    c->count = list->n;
    c->records = (ob3d_trgb_record *)zalloc(a, (list->n ? list->n : 1u) * sizeof(ob3d_trgb_record));
    if (c->records == NULL) return ob3d_fail_model(err, "records", "out of memory");
    for (i = 0; i < list->n; i++) {
        const ob3d_json *r = &list->v.items[i];
        ob3d_trgb_record *rec = &c->records[i];
        if (ob3d_json_expect_keys(r, rec_keys, sizeof rec_keys / sizeof rec_keys[0], err) != 0 ||
            jinr_trgb(r, s, a, rec, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int jinr_vert(const ob3d_json *r, const ob3d_settings *s, ob3d_arena *a,
                      ob3d_vert_record *rec, ob3d_error *err) {
    (void)s;
    (void)a;
    if (jin_tags(ob3d_json_get(r, "tags"), s, a, &rec->tags, err) != 0) return -1;
    return 0;
}

static int jinc_vert(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_chunk *out,
                      ob3d_error *err) {
    ob3d_vert_chunk *c = (ob3d_vert_chunk *)zalloc(a, sizeof *c);
    static const char *const keys[] = {"id", "records"};
    static const char *const rec_keys[] = { "tags" };
    const ob3d_json *list;
    uint32_t i;
    if (c == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    out->u.vert = c;
    if (ob3d_json_expect_keys(o, keys, 2, err) != 0) return -1;
    list = ob3d_json_get(o, "records");
    if (ob3d_json_to_list(list, 0, err, "records") != 0) return -1;
    c->count = list->n;
    c->records = (ob3d_vert_record *)zalloc(a, (list->n ? list->n : 1u) * sizeof(ob3d_vert_record));
    if (c->records == NULL) return ob3d_fail_model(err, "records", "out of memory");
    for (i = 0; i < list->n; i++) {
        const ob3d_json *r = &list->v.items[i];
        ob3d_vert_record *rec = &c->records[i];
        if (ob3d_json_expect_keys(r, rec_keys, sizeof rec_keys / sizeof rec_keys[0], err) != 0 ||
            jinr_vert(r, s, a, rec, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int jinr_edge(const ob3d_json *r, const ob3d_settings *s, ob3d_arena *a,
                      ob3d_edge_record *rec, ob3d_error *err) {
    (void)s;
    (void)a;
    {
        const ob3d_json *arr = ob3d_json_get(r, "points");
        uint32_t k;
        int64_t iv;
        if (ob3d_json_to_list(arr, 2u, err, "points") != 0) return -1;
        for (k = 0; k < arr->n; k++) {
            if (ob3d_json_to_int(&arr->v.items[k], INT64_C(0), INT64_C(4294967295), &iv, err, "points") != 0) return -1;
            rec->points[k] = (uint32_t)iv;
        }
    }
    if (jin_tags(ob3d_json_get(r, "tags"), s, a, &rec->tags, err) != 0) return -1;
    return 0;
}

static int jinc_edge(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_chunk *out,
                      ob3d_error *err) {
    ob3d_edge_chunk *c = (ob3d_edge_chunk *)zalloc(a, sizeof *c);
    static const char *const keys[] = {"id", "records"};
    static const char *const rec_keys[] = { "points", "tags" };
    const ob3d_json *list;
    uint32_t i;
    if (c == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    out->u.edge = c;
    if (ob3d_json_expect_keys(o, keys, 2, err) != 0) return -1;
    list = ob3d_json_get(o, "records");
    if (ob3d_json_to_list(list, 0, err, "records") != 0) return -1;
    c->count = list->n;
    c->records = (ob3d_edge_record *)zalloc(a, (list->n ? list->n : 1u) * sizeof(ob3d_edge_record));
    if (c->records == NULL) return ob3d_fail_model(err, "records", "out of memory");
    for (i = 0; i < list->n; i++) {
        const ob3d_json *r = &list->v.items[i];
        ob3d_edge_record *rec = &c->records[i];
        if (ob3d_json_expect_keys(r, rec_keys, sizeof rec_keys / sizeof rec_keys[0], err) != 0 ||
            jinr_edge(r, s, a, rec, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int jinr_spln(const ob3d_json *r, const ob3d_settings *s, ob3d_arena *a,
                      ob3d_spln_record *rec, ob3d_error *err) {
    (void)s;
    (void)a;
    {
        const ob3d_json *arr = ob3d_json_get(r, "points");
        uint32_t k;
        int64_t iv;
        if (ob3d_json_to_list(arr, 0u, err, "points") != 0) return -1;
        rec->points_count = arr->n;
        rec->points = (uint32_t *)ob3d_arena_array(a, arr->n ? arr->n : 1u, sizeof(uint32_t));
        if (rec->points == NULL) return ob3d_fail_model(err, "points", "out of memory");
        for (k = 0; k < arr->n; k++) {
            if (ob3d_json_to_int(&arr->v.items[k], INT64_C(0), INT64_C(4294967295), &iv, err, "points") != 0) return -1;
            rec->points[k] = (uint32_t)iv;
        }
    }
    if (jin_tags(ob3d_json_get(r, "tags"), s, a, &rec->tags, err) != 0) return -1;
    return 0;
}

static int jinc_spln(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_chunk *out,
                      ob3d_error *err) {
    ob3d_spln_chunk *c = (ob3d_spln_chunk *)zalloc(a, sizeof *c);
    static const char *const keys[] = {"id", "records"};
    static const char *const rec_keys[] = { "points", "tags" };
    const ob3d_json *list;
    uint32_t i;
    if (c == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    out->u.spln = c;
    if (ob3d_json_expect_keys(o, keys, 2, err) != 0) return -1;
    list = ob3d_json_get(o, "records");
    if (ob3d_json_to_list(list, 0, err, "records") != 0) return -1;
    c->count = list->n;
    c->records = (ob3d_spln_record *)zalloc(a, (list->n ? list->n : 1u) * sizeof(ob3d_spln_record));
    if (c->records == NULL) return ob3d_fail_model(err, "records", "out of memory");
    for (i = 0; i < list->n; i++) {
        const ob3d_json *r = &list->v.items[i];
        ob3d_spln_record *rec = &c->records[i];
        if (ob3d_json_expect_keys(r, rec_keys, sizeof rec_keys / sizeof rec_keys[0], err) != 0 ||
            jinr_spln(r, s, a, rec, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int jinr_prim(const ob3d_json *r, const ob3d_settings *s, ob3d_arena *a,
                      ob3d_prim_record *rec, ob3d_error *err) {
    (void)s;
    (void)a;
    if (jin_tags(ob3d_json_get(r, "tags"), s, a, &rec->tags, err) != 0) return -1;
    return 0;
}

static int jinc_prim(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_chunk *out,
                      ob3d_error *err) {
    ob3d_prim_chunk *c = (ob3d_prim_chunk *)zalloc(a, sizeof *c);
    static const char *const keys[] = {"id", "records"};
    static const char *const rec_keys[] = { "tags" };
    const ob3d_json *list;
    uint32_t i;
    if (c == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    out->u.prim = c;
    if (ob3d_json_expect_keys(o, keys, 2, err) != 0) return -1;
    list = ob3d_json_get(o, "records");
    if (ob3d_json_to_list(list, 0, err, "records") != 0) return -1;
    c->count = list->n;
    c->records = (ob3d_prim_record *)zalloc(a, (list->n ? list->n : 1u) * sizeof(ob3d_prim_record));
    if (c->records == NULL) return ob3d_fail_model(err, "records", "out of memory");
    for (i = 0; i < list->n; i++) {
        const ob3d_json *r = &list->v.items[i];
        ob3d_prim_record *rec = &c->records[i];
        if (ob3d_json_expect_keys(r, rec_keys, sizeof rec_keys / sizeof rec_keys[0], err) != 0 ||
            jinr_prim(r, s, a, rec, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int jinr_hier(const ob3d_json *r, const ob3d_settings *s, ob3d_arena *a,
                      ob3d_hier_record *rec, ob3d_error *err) {
    (void)s;
    (void)a;
    if (jin_tags(ob3d_json_get(r, "tags"), s, a, &rec->tags, err) != 0) return -1;
    return 0;
}

static int jinc_hier(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_chunk *out,
                      ob3d_error *err) {
    ob3d_hier_chunk *c = (ob3d_hier_chunk *)zalloc(a, sizeof *c);
    static const char *const keys[] = {"id", "records"};
    static const char *const rec_keys[] = { "tags" };
    const ob3d_json *list;
    uint32_t i;
    if (c == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    out->u.hier = c;
    if (ob3d_json_expect_keys(o, keys, 2, err) != 0) return -1;
    list = ob3d_json_get(o, "records");
    if (ob3d_json_to_list(list, 0, err, "records") != 0) return -1;
    c->count = list->n;
    c->records = (ob3d_hier_record *)zalloc(a, (list->n ? list->n : 1u) * sizeof(ob3d_hier_record));
    if (c->records == NULL) return ob3d_fail_model(err, "records", "out of memory");
    for (i = 0; i < list->n; i++) {
        const ob3d_json *r = &list->v.items[i];
        ob3d_hier_record *rec = &c->records[i];
        if (ob3d_json_expect_keys(r, rec_keys, sizeof rec_keys / sizeof rec_keys[0], err) != 0 ||
            jinr_hier(r, s, a, rec, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int jinr_attr(const ob3d_json *r, const ob3d_settings *s, ob3d_arena *a,
                      ob3d_attr_record *rec, ob3d_error *err) {
    (void)s;
    (void)a;
    if (jin_tags(ob3d_json_get(r, "tags"), s, a, &rec->tags, err) != 0) return -1;
    return 0;
}

static int jinc_attr(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_chunk *out,
                      ob3d_error *err) {
    ob3d_attr_chunk *c = (ob3d_attr_chunk *)zalloc(a, sizeof *c);
    static const char *const keys[] = {"id", "records"};
    static const char *const rec_keys[] = { "tags" };
    const ob3d_json *list;
    uint32_t i;
    if (c == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    out->u.attr = c;
    if (ob3d_json_expect_keys(o, keys, 2, err) != 0) return -1;
    list = ob3d_json_get(o, "records");
    if (ob3d_json_to_list(list, 0, err, "records") != 0) return -1;
    c->count = list->n;
    c->records = (ob3d_attr_record *)zalloc(a, (list->n ? list->n : 1u) * sizeof(ob3d_attr_record));
    if (c->records == NULL) return ob3d_fail_model(err, "records", "out of memory");
    for (i = 0; i < list->n; i++) {
        const ob3d_json *r = &list->v.items[i];
        ob3d_attr_record *rec = &c->records[i];
        if (ob3d_json_expect_keys(r, rec_keys, sizeof rec_keys / sizeof rec_keys[0], err) != 0 ||
            jinr_attr(r, s, a, rec, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int jinr_txtr(const ob3d_json *r, const ob3d_settings *s, ob3d_arena *a,
                      ob3d_txtr_record *rec, ob3d_error *err) {
    (void)s;
    (void)a;
    if (ob3d_json_to_text(ob3d_json_get(r, "name"), &rec->name, err, "name") != 0) return -1;
    if (jin_tags(ob3d_json_get(r, "tags"), s, a, &rec->tags, err) != 0) return -1;
    return 0;
}

static int jinc_txtr(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_chunk *out,
                      ob3d_error *err) {
    ob3d_txtr_chunk *c = (ob3d_txtr_chunk *)zalloc(a, sizeof *c);
    static const char *const keys[] = {"id", "records"};
    static const char *const rec_keys[] = { "name", "tags" };
    const ob3d_json *list;
    uint32_t i;
    if (c == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    out->u.txtr = c;
    if (ob3d_json_expect_keys(o, keys, 2, err) != 0) return -1;
    list = ob3d_json_get(o, "records");
    if (ob3d_json_to_list(list, 0, err, "records") != 0) return -1;
    c->count = list->n;
    c->records = (ob3d_txtr_record *)zalloc(a, (list->n ? list->n : 1u) * sizeof(ob3d_txtr_record));
    if (c->records == NULL) return ob3d_fail_model(err, "records", "out of memory");
    for (i = 0; i < list->n; i++) {
        const ob3d_json *r = &list->v.items[i];
        ob3d_txtr_record *rec = &c->records[i];
        if (ob3d_json_expect_keys(r, rec_keys, sizeof rec_keys / sizeof rec_keys[0], err) != 0 ||
            jinr_txtr(r, s, a, rec, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int jinc_back(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_chunk *out,
                      ob3d_error *err) {
    ob3d_back_chunk *c = (ob3d_back_chunk *)zalloc(a, sizeof *c);
    static const char *const keys[] = { "id", "tags" };
    (void)s;
    if (c == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    out->u.back = c;
    if (ob3d_json_expect_keys(o, keys, sizeof keys / sizeof keys[0], err) != 0) return -1;
    if (jin_tags(ob3d_json_get(o, "tags"), s, a, &c->tags, err) != 0) return -1;
    return 0;
}

static int jinr_obsv(const ob3d_json *r, const ob3d_settings *s, ob3d_arena *a,
                      ob3d_obsv_record *rec, ob3d_error *err) {
    (void)s;
    (void)a;
    if (jin_tags(ob3d_json_get(r, "tags"), s, a, &rec->tags, err) != 0) return -1;
    return 0;
}

static int jinc_obsv(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_chunk *out,
                      ob3d_error *err) {
    ob3d_obsv_chunk *c = (ob3d_obsv_chunk *)zalloc(a, sizeof *c);
    static const char *const keys[] = {"id", "records"};
    static const char *const rec_keys[] = { "tags" };
    const ob3d_json *list;
    uint32_t i;
    if (c == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    out->u.obsv = c;
    if (ob3d_json_expect_keys(o, keys, 2, err) != 0) return -1;
    list = ob3d_json_get(o, "records");
    if (ob3d_json_to_list(list, 0, err, "records") != 0) return -1;
    c->count = list->n;
    c->records = (ob3d_obsv_record *)zalloc(a, (list->n ? list->n : 1u) * sizeof(ob3d_obsv_record));
    if (c->records == NULL) return ob3d_fail_model(err, "records", "out of memory");
    for (i = 0; i < list->n; i++) {
        const ob3d_json *r = &list->v.items[i];
        ob3d_obsv_record *rec = &c->records[i];
        if (ob3d_json_expect_keys(r, rec_keys, sizeof rec_keys / sizeof rec_keys[0], err) != 0 ||
            jinr_obsv(r, s, a, rec, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

static int jinr_disp(const ob3d_json *r, const ob3d_settings *s, ob3d_arena *a,
                      ob3d_disp_record *rec, ob3d_error *err) {
    (void)s;
    (void)a;
    if (jin_tags(ob3d_json_get(r, "tags"), s, a, &rec->tags, err) != 0) return -1;
    return 0;
}

static int jinc_disp(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_chunk *out,
                      ob3d_error *err) {
    ob3d_disp_chunk *c = (ob3d_disp_chunk *)zalloc(a, sizeof *c);
    static const char *const keys[] = {"id", "records"};
    static const char *const rec_keys[] = { "tags" };
    const ob3d_json *list;
    uint32_t i;
    if (c == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    out->u.disp = c;
    if (ob3d_json_expect_keys(o, keys, 2, err) != 0) return -1;
    list = ob3d_json_get(o, "records");
    if (ob3d_json_to_list(list, 0, err, "records") != 0) return -1;
    c->count = list->n;
    c->records = (ob3d_disp_record *)zalloc(a, (list->n ? list->n : 1u) * sizeof(ob3d_disp_record));
    if (c->records == NULL) return ob3d_fail_model(err, "records", "out of memory");
    for (i = 0; i < list->n; i++) {
        const ob3d_json *r = &list->v.items[i];
        ob3d_disp_record *rec = &c->records[i];
        if (ob3d_json_expect_keys(r, rec_keys, sizeof rec_keys / sizeof rec_keys[0], err) != 0 ||
            jinr_disp(r, s, a, rec, err) != 0) {
            ob3d_err_within(err, "/records/%lu", (unsigned long)i);
            return -1;
        }
    }
    return 0;
}

typedef int (*chunk_parser)(const ob3d_json *o, const ob3d_settings *s, ob3d_arena *a, ob3d_chunk *out,
                            ob3d_error *err);

static const struct {
    char id[5];
    ob3d_chunk_kind kind;
    chunk_parser parse;
} chunk_table[] = {
    {"PREF", OB3D_CHUNK_PREF, jinc_pref},
    {"MACR", OB3D_CHUNK_MACR, jinc_macr},
    {"SBAS", OB3D_CHUNK_SBAS, jinc_sbas},
    {"TRGB", OB3D_CHUNK_TRGB, jinc_trgb},
    {"VERT", OB3D_CHUNK_VERT, jinc_vert},
    {"EDGE", OB3D_CHUNK_EDGE, jinc_edge},
    {"SPLN", OB3D_CHUNK_SPLN, jinc_spln},
    {"PRIM", OB3D_CHUNK_PRIM, jinc_prim},
    {"HIER", OB3D_CHUNK_HIER, jinc_hier},
    {"ATTR", OB3D_CHUNK_ATTR, jinc_attr},
    {"TXTR", OB3D_CHUNK_TXTR, jinc_txtr},
    {"BACK", OB3D_CHUNK_BACK, jinc_back},
    {"OBSV", OB3D_CHUNK_OBSV, jinc_obsv},
    {"DISP", OB3D_CHUNK_DISP, jinc_disp},
};

static int hexdigit(uint8_t ch) {
    if (ch >= '0' && ch <= '9') return ch - '0';
    if (ch >= 'a' && ch <= 'f') return ch - 'a' + 10;
    return -1;
}

static int jin_chunk(const ob3d_json *item, const ob3d_settings *s, ob3d_arena *a, ob3d_chunk *out, ob3d_error *err) {
    const ob3d_json *id = ob3d_json_get(item, "id");
    const ob3d_json *raw = ob3d_json_get(item, "raw");
    size_t t;
    if (id == NULL || id->type != OB3D_JSON_STRING) {
        return ob3d_m_json_chunk_object(err, NULL);
    }
    if (raw != NULL) {
        static const char *const keys[] = {"id", "raw"};
        uint8_t *data;
        uint32_t k;
        if (ob3d_json_expect_keys(item, keys, 2, err) != 0) return -1;
        if (id->n != 4) return ob3d_m_json_chunk_id(err, "id");
        if (raw->type != OB3D_JSON_STRING || raw->n % 2 != 0) {
            return ob3d_m_json_raw_hex(err, "raw");
        }
        data = (uint8_t *)ob3d_arena_alloc(a, raw->n / 2 + 1);
        if (data == NULL) return ob3d_fail_model(err, "raw", "out of memory");
        for (k = 0; k < raw->n / 2; k++) {
            int hi = hexdigit(raw->v.s[2 * k]), lo = hexdigit(raw->v.s[2 * k + 1]);
            if (hi < 0 || lo < 0) return ob3d_m_json_raw_hex(err, "raw");
            data[k] = (uint8_t)(hi * 16 + lo);
        }
        out->kind = OB3D_CHUNK_RAW;
        memcpy(out->id, id->v.s, 4);
        out->u.raw.len = raw->n / 2;
        out->u.raw.data = data;
        return 0;
    }
    for (t = 0; t < sizeof chunk_table / sizeof chunk_table[0]; t++) {
        if (id->n == 4 && memcmp(chunk_table[t].id, id->v.s, 4) == 0) {
            out->kind = chunk_table[t].kind;
            memcpy(out->id, id->v.s, 4);
            return chunk_table[t].parse(item, s, a, out, err);
        }
    }
    {
        char shown[136];
        ob3d_show(id->v.s, id->n, shown, sizeof shown);
        return ob3d_m_json_chunk_undefined(err, NULL, shown);
    }
}

/* PREF governs the floats of the whole FORM wherever it stands (R4). */
static int json_settings(const ob3d_json *chunks, ob3d_arena *a, ob3d_settings *s, ob3d_error *err) {
    uint32_t k;
    ob3d_doc probe;
    ob3d_chunk one;
    ob3d_pref_chunk pref;
    memset(&probe, 0, sizeof probe);
    (void)a;
    for (k = 0; k < chunks->n; k++) {
        const ob3d_json *item = &chunks->v.items[k];
        const ob3d_json *id = ob3d_json_get(item, "id");
        const ob3d_json *text = ob3d_json_get(item, "Prefs");
        if (id == NULL || id->type != OB3D_JSON_STRING || id->n != 4 || memcmp(id->v.s, "PREF", 4) != 0) continue;
        if (ob3d_json_get(item, "raw") != NULL) continue;
        memset(&one, 0, sizeof one);
        memset(&pref, 0, sizeof pref);
        one.kind = OB3D_CHUNK_PREF;
        one.u.pref = &pref;
        if (text != NULL && text->type == OB3D_JSON_STRING) {
            pref.prefs.len = text->n;
            pref.prefs.bytes = text->v.s;
        }
        probe.count = 1;
        probe.chunks = &one;
        if (ob3d_settings_of(&probe, s, err) != 0) {
            /* the path names chunk 0 of the probe: name the real one */
            char msg[sizeof err->message];
            memcpy(msg, err->message, sizeof msg);
            ob3d_fail_model(err, "Prefs", "%s", msg);
            ob3d_err_within(err, "/chunks/%lu", (unsigned long)k);
            return -1;
        }
        return 0;
    }
    return ob3d_settings_of(&probe, s, err);
}

int ob3d_from_json(const uint8_t *text, size_t len, ob3d_doc **out, ob3d_error *err) {
    static const char *const top_keys[] = {"format", "chunks"};
    ob3d_json *root;
    const ob3d_json *format, *chunks;
    ob3d_settings settings;
    ob3d_doc *doc;
    uint32_t k;
    memset(err, 0, sizeof *err);
    *out = NULL;
    doc = ob3d_doc_new();
    if (doc == NULL) return ob3d_fail_model(err, NULL, "out of memory");
    if (ob3d_json_parse(text, len, doc->arena, &root, err) != 0) goto fail;
    if (ob3d_json_expect_keys(root, top_keys, 2, err) != 0) goto fail;
    format = ob3d_json_get(root, "format");
    if (format->type != OB3D_JSON_STRING || format->n != strlen(OB3D_JSON_FORMAT) ||
        memcmp(format->v.s, OB3D_JSON_FORMAT, format->n) != 0) {
        ob3d_m_json_format(err, "format", OB3D_JSON_FORMAT);
        goto fail;
    }
    chunks = ob3d_json_get(root, "chunks");
    if (ob3d_json_to_list(chunks, 0, err, "chunks") != 0) goto fail;
    if (json_settings(chunks, doc->arena, &settings, err) != 0) goto fail;
    doc->count = chunks->n;
    doc->chunks = (ob3d_chunk *)zalloc(doc->arena, (chunks->n ? chunks->n : 1u) * sizeof(ob3d_chunk));
    if (doc->chunks == NULL) {
        ob3d_fail_model(err, NULL, "out of memory");
        goto fail;
    }
    for (k = 0; k < chunks->n; k++) {
        if (jin_chunk(&chunks->v.items[k], &settings, doc->arena, &doc->chunks[k], err) != 0) {
            ob3d_err_within(err, "/chunks/%lu", (unsigned long)k);
            goto fail;
        }
    }
    *out = doc;
    return 0;
fail:
    ob3d_doc_free(doc);
    return -1;
}
