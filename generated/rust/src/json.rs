// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
//! OB3D-JSON (docs/ob3d-json.md): the canonical text of a document, and
//! parsing it back.  The writer's output is byte-identical to every other
//! codec's; the reader accepts any JSON with the same content.

use crate::codec::Settings;
use crate::messages;
use crate::model::*;
use crate::runtime::{
    json_expect_keys, json_field, json_float, json_float_in, json_floats, json_floats_out, json_get, json_hex,
    json_int, json_ints_out, json_list, json_num, json_parse, json_string, json_text, show_value, Error, Float, Json,
    Latin1, Problem, SmallArray, SmallList,
};

/// The "format" value of OB3D-JSON texts (docs/ob3d-json.md).
pub const FORMAT: &str = "OB3D-JSON/1";

// ------------------------------------------------------------------ writing

fn j_ob3d_name(o: &mut String, t: &Ob3dName) {
    o.push_str("{\"tag\":\"OB3D_Name\"");
    o.push_str(",\"name\":");
    json_string(o, t.name.as_bytes());
    o.push('}');
}

fn j_ob3d_parent(o: &mut String, t: &Ob3dParent) {
    o.push_str("{\"tag\":\"OB3D_Parent\"");
    o.push_str(",\"parent\":");
    json_num(o, t.parent);
    o.push('}');
}

fn j_ob3d_clone(o: &mut String, t: &Ob3dClone) {
    o.push_str("{\"tag\":\"OB3D_Clone\"");
    o.push_str(",\"clone\":");
    json_num(o, t.clone);
    o.push('}');
}

fn j_ob3d_rel_surf(o: &mut String, t: &Ob3dRelSurf) {
    o.push_str("{\"tag\":\"OB3D_RelSurf\"");
    o.push_str(",\"relsurf\":");
    json_num(o, t.relsurf);
    o.push('}');
}

fn j_ob3d_time_stamp(o: &mut String, t: &Ob3dTimeStamp) {
    o.push_str("{\"tag\":\"OB3D_TimeStamp\"");
    o.push_str(",\"timestamp\":");
    json_float(o, &t.timestamp);
    o.push('}');
}

fn j_ob3d_cycle(o: &mut String, t: &Ob3dCycle) {
    o.push_str("{\"tag\":\"OB3D_Cycle\"");
    o.push_str(",\"start\":");
    json_float(o, &t.start);
    o.push_str(",\"length\":");
    json_float(o, &t.length);
    o.push('}');
}

fn j_ob3d_interpolation(o: &mut String, t: &Ob3dInterpolation) {
    o.push_str("{\"tag\":\"OB3D_Interpolation\"");
    o.push_str(",\"status\":");
    json_num(o, t.status.0);
    o.push('}');
}

fn j_ob3d_texture(o: &mut String, t: &Ob3dTexture) {
    o.push_str("{\"tag\":\"OB3D_Texture\"");
    o.push_str(",\"texture\":");
    json_num(o, t.texture);
    o.push('}');
}

fn j_ob3d_script(o: &mut String, t: &Ob3dScript) {
    o.push_str("{\"tag\":\"OB3D_Script\"");
    o.push_str(",\"name\":");
    json_string(o, t.name.as_bytes());
    o.push('}');
}

fn j_vert_position(o: &mut String, t: &VertPosition) {
    o.push_str("{\"tag\":\"VERT_Position\"");
    o.push_str(",\"position\":");
    json_floats_out(o, &t.position);
    o.push('}');
}

fn j_vert_velocity(o: &mut String, t: &VertVelocity) {
    o.push_str("{\"tag\":\"VERT_Velocity\"");
    o.push_str(",\"velocity\":");
    json_floats_out(o, &t.velocity);
    o.push('}');
}

fn j_spln_basis(o: &mut String, t: &SplnBasis) {
    o.push_str("{\"tag\":\"SPLN_Basis\"");
    o.push_str(",\"basisnum\":");
    json_num(o, t.basisnum.0);
    o.push('}');
}

fn j_spln_nurb_order(o: &mut String, t: &SplnNurbOrder) {
    o.push_str("{\"tag\":\"SPLN_NURB_Order\"");
    o.push_str(",\"order\":");
    json_num(o, t.order);
    o.push('}');
}

fn j_spln_trim_surf(o: &mut String, t: &SplnTrimSurf) {
    o.push_str("{\"tag\":\"SPLN_TrimSurf\"");
    o.push_str(",\"trimsurf\":");
    json_num(o, t.trimsurf);
    o.push('}');
}

fn j_spln_nurb_knots(o: &mut String, t: &SplnNurbKnots) {
    o.push_str("{\"tag\":\"SPLN_NURBKnots\"");
    o.push_str(",\"knots\":");
    json_floats_out(o, &t.knots);
    o.push('}');
}

fn j_spln_nurb_weights(o: &mut String, t: &SplnNurbWeights) {
    o.push_str("{\"tag\":\"SPLN_NURBWeights\"");
    o.push_str(",\"weights\":");
    json_floats_out(o, &t.weights);
    o.push('}');
}

fn j_prim_points(o: &mut String, t: &PrimPoints) {
    o.push_str("{\"tag\":\"PRIM_Points\"");
    o.push_str(",\"points\":");
    json_ints_out(o, &t.points);
    o.push('}');
}

fn j_prim_poly_smoothing(o: &mut String, t: &PrimPolySmoothing) {
    o.push_str("{\"tag\":\"PRIM_PolySmoothing\"");
    o.push_str(",\"smoothing\":");
    json_num(o, t.smoothing.0);
    o.push('}');
}

fn j_prim_surf_basis(o: &mut String, t: &PrimSurfBasis) {
    o.push_str("{\"tag\":\"PRIM_SurfBasis\"");
    o.push_str(",\"ubasis\":");
    json_num(o, t.ubasis.0);
    o.push_str(",\"vbasis\":");
    json_num(o, t.vbasis.0);
    o.push('}');
}

fn j_prim_nurb_order(o: &mut String, t: &PrimNurbOrder) {
    o.push_str("{\"tag\":\"PRIM_NURBOrder\"");
    o.push_str(",\"uorder\":");
    json_num(o, t.uorder);
    o.push_str(",\"vorder\":");
    json_num(o, t.vorder);
    o.push('}');
}

fn j_prim_contours(o: &mut String, t: &PrimContours) {
    o.push_str("{\"tag\":\"PRIM_Contours\"");
    o.push_str(",\"ucon\":");
    json_num(o, t.ucon);
    o.push_str(",\"vcon\":");
    json_num(o, t.vcon);
    o.push('}');
}

fn j_prim_nurb_knots(o: &mut String, t: &PrimNurbKnots) {
    o.push_str("{\"tag\":\"PRIM_NURBKnots\"");
    o.push_str(",\"uknots\":");
    json_floats_out(o, &t.uknots);
    o.push_str(",\"vknots\":");
    json_floats_out(o, &t.vknots);
    o.push('}');
}

fn j_prim_nurb_weights(o: &mut String, t: &PrimNurbWeights) {
    o.push_str("{\"tag\":\"PRIM_NURBWeights\"");
    o.push_str(",\"weights\":");
    json_floats_out(o, &t.weights);
    o.push('}');
}

fn j_prim_texture_space(o: &mut String, t: &PrimTextureSpace) {
    o.push_str("{\"tag\":\"PRIM_TextureSpace\"");
    o.push_str(",\"umin\":");
    json_float(o, &t.umin);
    o.push_str(",\"vmin\":");
    json_float(o, &t.vmin);
    o.push_str(",\"umax\":");
    json_float(o, &t.umax);
    o.push_str(",\"vmax\":");
    json_float(o, &t.vmax);
    o.push('}');
}

fn j_prim_prism(o: &mut String, t: &PrimPrism) {
    o.push_str("{\"tag\":\"PRIM_Prism\"");
    o.push_str(",\"hierindex\":");
    json_num(o, t.hierindex);
    o.push('}');
}

fn j_prim_surface_revolution(o: &mut String, t: &PrimSurfaceRevolution) {
    o.push_str("{\"tag\":\"PRIM_SurfaceRevolution\"");
    o.push_str(",\"axis\":");
    json_num(o, t.axis.0);
    o.push_str(",\"anglerev\":");
    json_float(o, &t.anglerev);
    o.push('}');
}

fn j_prim_semi_infinite_space(o: &mut String, t: &PrimSemiInfiniteSpace) {
    o.push_str("{\"tag\":\"PRIM_SemiInfiniteSpace\"");
    o.push_str(",\"vec1\":");
    json_floats_out(o, &t.vec_1);
    o.push_str(",\"vec2\":");
    json_floats_out(o, &t.vec_2);
    o.push('}');
}

fn j_prim_ri_sphere(o: &mut String, t: &PrimRiSphere) {
    o.push_str("{\"tag\":\"PRIM_RiSphere\"");
    o.push_str(",\"radius\":");
    json_float(o, &t.radius);
    o.push_str(",\"zmin\":");
    json_float(o, &t.zmin);
    o.push_str(",\"zmax\":");
    json_float(o, &t.zmax);
    o.push_str(",\"thetamax\":");
    json_float(o, &t.thetamax);
    o.push('}');
}

fn j_prim_ri_cone(o: &mut String, t: &PrimRiCone) {
    o.push_str("{\"tag\":\"PRIM_RiCone\"");
    o.push_str(",\"radius\":");
    json_float(o, &t.radius);
    o.push_str(",\"height\":");
    json_float(o, &t.height);
    o.push_str(",\"thetamax\":");
    json_float(o, &t.thetamax);
    o.push('}');
}

fn j_prim_ri_disk(o: &mut String, t: &PrimRiDisk) {
    o.push_str("{\"tag\":\"PRIM_RiDisk\"");
    o.push_str(",\"radius\":");
    json_float(o, &t.radius);
    o.push_str(",\"height\":");
    json_float(o, &t.height);
    o.push_str(",\"thetamax\":");
    json_float(o, &t.thetamax);
    o.push('}');
}

fn j_prim_ri_cylinder(o: &mut String, t: &PrimRiCylinder) {
    o.push_str("{\"tag\":\"PRIM_RiCylinder\"");
    o.push_str(",\"radius\":");
    json_float(o, &t.radius);
    o.push_str(",\"zmin\":");
    json_float(o, &t.zmin);
    o.push_str(",\"zmax\":");
    json_float(o, &t.zmax);
    o.push_str(",\"thetamax\":");
    json_float(o, &t.thetamax);
    o.push('}');
}

fn j_prim_hyperboloid(o: &mut String, t: &PrimHyperboloid) {
    o.push_str("{\"tag\":\"PRIM_Hyperboloid\"");
    o.push_str(",\"point1\":");
    json_floats_out(o, &t.point_1);
    o.push_str(",\"point2\":");
    json_floats_out(o, &t.point_2);
    o.push_str(",\"thetamax\":");
    json_float(o, &t.thetamax);
    o.push('}');
}

fn j_prim_ri_paraboloid(o: &mut String, t: &PrimRiParaboloid) {
    o.push_str("{\"tag\":\"PRIM_RiParaboloid\"");
    o.push_str(",\"radiusmax\":");
    json_float(o, &t.radiusmax);
    o.push_str(",\"zmin\":");
    json_float(o, &t.zmin);
    o.push_str(",\"zmax\":");
    json_float(o, &t.zmax);
    o.push_str(",\"thetamax\":");
    json_float(o, &t.thetamax);
    o.push('}');
}

fn j_prim_ri_torus(o: &mut String, t: &PrimRiTorus) {
    o.push_str("{\"tag\":\"PRIM_RiTorus\"");
    o.push_str(",\"majorrad\":");
    json_float(o, &t.majorrad);
    o.push_str(",\"minorrad\":");
    json_float(o, &t.minorrad);
    o.push_str(",\"phimin\":");
    json_float(o, &t.phimin);
    o.push_str(",\"phimax\":");
    json_float(o, &t.phimax);
    o.push_str(",\"thetamax\":");
    json_float(o, &t.thetamax);
    o.push('}');
}

fn j_hier_type(o: &mut String, t: &HierType) {
    o.push_str("{\"tag\":\"HIER_Type\"");
    o.push_str(",\"type\":");
    json_num(o, t.type_.0);
    o.push('}');
}

fn j_hier_custom_type_name(o: &mut String, t: &HierCustomTypeName) {
    o.push_str("{\"tag\":\"HIER_CustomTypeName\"");
    o.push_str(",\"name\":");
    json_string(o, t.name.as_bytes());
    o.push('}');
}

fn j_hier_hier_status(o: &mut String, t: &HierHierStatus) {
    o.push_str("{\"tag\":\"HIER_HierStatus\"");
    o.push_str(",\"status\":");
    json_num(o, t.status.0);
    o.push('}');
}

fn j_hier_bounding_box(o: &mut String, t: &HierBoundingBox) {
    o.push_str("{\"tag\":\"HIER_BoundingBox\"");
    o.push_str(",\"low\":");
    json_floats_out(o, &t.low);
    o.push_str(",\"high\":");
    json_floats_out(o, &t.high);
    o.push('}');
}

fn j_hier_lamp_type(o: &mut String, t: &HierLampType) {
    o.push_str("{\"tag\":\"HIER_LampType\"");
    o.push_str(",\"lamptype\":");
    json_num(o, t.lamptype.0);
    o.push('}');
}

fn j_hier_size(o: &mut String, t: &HierSize) {
    o.push_str("{\"tag\":\"HIER_Size\"");
    o.push_str(",\"size\":");
    json_floats_out(o, &t.size);
    o.push('}');
}

fn j_hier_shear(o: &mut String, t: &HierShear) {
    o.push_str("{\"tag\":\"HIER_Shear\"");
    o.push_str(",\"shear\":");
    json_floats_out(o, &t.shear);
    o.push('}');
}

fn j_hier_local_origin(o: &mut String, t: &HierLocalOrigin) {
    o.push_str("{\"tag\":\"HIER_LocalOrigin\"");
    o.push_str(",\"locorig\":");
    json_floats_out(o, &t.locorig);
    o.push('}');
}

fn j_hier_velocity(o: &mut String, t: &HierVelocity) {
    o.push_str("{\"tag\":\"HIER_Velocity\"");
    o.push_str(",\"velocity\":");
    json_floats_out(o, &t.velocity);
    o.push('}');
}

fn j_hier_axes(o: &mut String, t: &HierAxes) {
    o.push_str("{\"tag\":\"HIER_Axes\"");
    o.push_str(",\"axes\":");
    json_floats_out(o, &t.axes);
    o.push('}');
}

fn j_hier_ypr_angles(o: &mut String, t: &HierYprAngles) {
    o.push_str("{\"tag\":\"HIER_YPRAngles\"");
    o.push_str(",\"yprang\":");
    json_floats_out(o, &t.yprang);
    o.push('}');
}

fn j_hier_xyz_angles(o: &mut String, t: &HierXyzAngles) {
    o.push_str("{\"tag\":\"HIER_XYZAngles\"");
    o.push_str(",\"xyzang\":");
    json_floats_out(o, &t.xyzang);
    o.push('}');
}

fn j_hier_translate(o: &mut String, t: &HierTranslate) {
    o.push_str("{\"tag\":\"HIER_Translate\"");
    o.push_str(",\"trans\":");
    json_floats_out(o, &t.trans);
    o.push('}');
}

fn j_hier_rel_ypr_angles(o: &mut String, t: &HierRelYprAngles) {
    o.push_str("{\"tag\":\"HIER_RelYPRAngles\"");
    o.push_str(",\"yprang\":");
    json_floats_out(o, &t.yprang);
    o.push('}');
}

fn j_hier_rel_xyz_angles(o: &mut String, t: &HierRelXyzAngles) {
    o.push_str("{\"tag\":\"HIER_RelXYZAngles\"");
    o.push_str(",\"xyzang\":");
    json_floats_out(o, &t.xyzang);
    o.push('}');
}

fn j_obsv_observer_hierarchy(o: &mut String, t: &ObsvObserverHierarchy) {
    o.push_str("{\"tag\":\"OBSV_ObserverHierarchy\"");
    o.push_str(",\"index\":");
    json_num(o, t.index);
    o.push('}');
}

fn j_obsv_target_hierarchy(o: &mut String, t: &ObsvTargetHierarchy) {
    o.push_str("{\"tag\":\"OBSV_TargetHierarchy\"");
    o.push_str(",\"index\":");
    json_num(o, t.index);
    o.push('}');
}

fn j_obsv_observer(o: &mut String, t: &ObsvObserver) {
    o.push_str("{\"tag\":\"OBSV_Observer\"");
    o.push_str(",\"Observer\":");
    json_floats_out(o, &t.observer);
    o.push('}');
}

fn j_obsv_target(o: &mut String, t: &ObsvTarget) {
    o.push_str("{\"tag\":\"OBSV_Target\"");
    o.push_str(",\"Target\":");
    json_floats_out(o, &t.target);
    o.push('}');
}

fn j_obsv_distance(o: &mut String, t: &ObsvDistance) {
    o.push_str("{\"tag\":\"OBSV_Distance\"");
    o.push_str(",\"Distance\":");
    json_floats_out(o, &t.distance);
    o.push('}');
}

fn j_obsv_orientation(o: &mut String, t: &ObsvOrientation) {
    o.push_str("{\"tag\":\"OBSV_Orientation\"");
    o.push_str(",\"yprang\":");
    json_floats_out(o, &t.yprang);
    o.push('}');
}

fn j_obsv_tilt(o: &mut String, t: &ObsvTilt) {
    o.push_str("{\"tag\":\"OBSV_Tilt\"");
    o.push_str(",\"tilt\":");
    json_float(o, &t.tilt);
    o.push('}');
}

fn j_obsv_field_of_view(o: &mut String, t: &ObsvFieldOfView) {
    o.push_str("{\"tag\":\"OBSV_FieldofView\"");
    o.push_str(",\"fieldofview\":");
    json_float(o, &t.fieldofview);
    o.push('}');
}

fn j_obsv_recording_medium(o: &mut String, t: &ObsvRecordingMedium) {
    o.push_str("{\"tag\":\"OBSV_RecordingMedium\"");
    o.push_str(",\"recwidth\":");
    json_float(o, &t.recwidth);
    o.push_str(",\"recheight\":");
    json_float(o, &t.recheight);
    o.push('}');
}

fn j_obsv_focal_length(o: &mut String, t: &ObsvFocalLength) {
    o.push_str("{\"tag\":\"OBSV_FocalLength\"");
    o.push_str(",\"FocalLength\":");
    json_float(o, &t.focal_length);
    o.push('}');
}

fn j_obsv_aperture(o: &mut String, t: &ObsvAperture) {
    o.push_str("{\"tag\":\"OBSV_Aperture\"");
    o.push_str(",\"aperture\":");
    json_float(o, &t.aperture);
    o.push('}');
}

fn j_obsv_stop_number(o: &mut String, t: &ObsvStopNumber) {
    o.push_str("{\"tag\":\"OBSV_StopNumber\"");
    o.push_str(",\"stopnum\":");
    json_float(o, &t.stopnum);
    o.push('}');
}

fn j_obsv_shutter_speed(o: &mut String, t: &ObsvShutterSpeed) {
    o.push_str("{\"tag\":\"OBSV_ShutterSpeed\"");
    o.push_str(",\"shutspeed\":");
    json_float(o, &t.shutspeed);
    o.push('}');
}

fn j_obsv_separation(o: &mut String, t: &ObsvSeparation) {
    o.push_str("{\"tag\":\"OBSV_Separation\"");
    o.push_str(",\"separation\":");
    json_float(o, &t.separation);
    o.push('}');
}

fn j_disp_window_parms(o: &mut String, t: &DispWindowParms) {
    o.push_str("{\"tag\":\"DISP_WindowParms\"");
    o.push_str(",\"left\":");
    json_num(o, t.left);
    o.push_str(",\"top\":");
    json_num(o, t.top);
    o.push_str(",\"width\":");
    json_num(o, t.width);
    o.push_str(",\"height\":");
    json_num(o, t.height);
    o.push('}');
}

fn j_disp_view_status(o: &mut String, t: &DispViewStatus) {
    o.push_str("{\"tag\":\"DISP_ViewStatus\"");
    o.push_str(",\"viewstatus\":");
    json_num(o, t.viewstatus.0);
    o.push('}');
}

fn j_disp_frame_rate(o: &mut String, t: &DispFrameRate) {
    o.push_str("{\"tag\":\"DISP_FrameRate\"");
    o.push_str(",\"framerate\":");
    json_float(o, &t.framerate);
    o.push('}');
}

fn j_back_ground_texture(o: &mut String, t: &BackGroundTexture) {
    o.push_str("{\"tag\":\"BACK_GroundTexture\"");
    o.push_str(",\"texindex\":");
    json_num(o, t.texindex);
    o.push('}');
}

fn j_back_sky_texture(o: &mut String, t: &BackSkyTexture) {
    o.push_str("{\"tag\":\"BACK_SkyTexture\"");
    o.push_str(",\"texindex\":");
    json_num(o, t.texindex);
    o.push('}');
}

fn j_back_enviro_texture(o: &mut String, t: &BackEnviroTexture) {
    o.push_str("{\"tag\":\"BACK_EnviroTexture\"");
    o.push_str(",\"texindex\":");
    json_num(o, t.texindex);
    o.push('}');
}

fn j_attr_colour_size(o: &mut String, t: &AttrColourSize) {
    o.push_str("{\"tag\":\"ATTR_ColourSize\"");
    o.push_str(",\"cols\":");
    json_num(o, t.cols);
    o.push('}');
}

fn j_attr_diffuse(o: &mut String, t: &AttrDiffuse) {
    o.push_str("{\"tag\":\"ATTR_Diffuse\"");
    o.push_str(",\"diffuse\":");
    json_floats_out(o, &t.diffuse);
    o.push('}');
}

fn j_attr_reflect(o: &mut String, t: &AttrReflect) {
    o.push_str("{\"tag\":\"ATTR_Reflect\"");
    o.push_str(",\"reflect\":");
    json_floats_out(o, &t.reflect);
    o.push('}');
}

fn j_attr_transmit(o: &mut String, t: &AttrTransmit) {
    o.push_str("{\"tag\":\"ATTR_Transmit\"");
    o.push_str(",\"transmit\":");
    json_floats_out(o, &t.transmit);
    o.push('}');
}

fn j_attr_ambient(o: &mut String, t: &AttrAmbient) {
    o.push_str("{\"tag\":\"ATTR_Ambient\"");
    o.push_str(",\"ambient\":");
    json_floats_out(o, &t.ambient);
    o.push('}');
}

fn j_attr_illumin(o: &mut String, t: &AttrIllumin) {
    o.push_str("{\"tag\":\"ATTR_Illumin\"");
    o.push_str(",\"illumin\":");
    json_floats_out(o, &t.illumin);
    o.push('}');
}

fn j_attr_opacity(o: &mut String, t: &AttrOpacity) {
    o.push_str("{\"tag\":\"ATTR_Opacity\"");
    o.push_str(",\"opacity\":");
    json_float(o, &t.opacity);
    o.push('}');
}

fn j_attr_index_refract(o: &mut String, t: &AttrIndexRefract) {
    o.push_str("{\"tag\":\"ATTR_IndexRefract\"");
    o.push_str(",\"indexref\":");
    json_floats_out(o, &t.indexref);
    o.push('}');
}

fn j_attr_spec_high_light(o: &mut String, t: &AttrSpecHighLight) {
    o.push_str("{\"tag\":\"ATTR_SpecHighLight\"");
    o.push_str(",\"specularpercent\":");
    json_float(o, &t.specularpercent);
    o.push_str(",\"roughness\":");
    json_float(o, &t.roughness);
    o.push('}');
}

fn j_attr_phong_high_light(o: &mut String, t: &AttrPhongHighLight) {
    o.push_str("{\"tag\":\"ATTR_PhongHighLight\"");
    o.push_str(",\"phongpercent\":");
    json_float(o, &t.phongpercent);
    o.push_str(",\"phongsize\":");
    json_float(o, &t.phongsize);
    o.push('}');
}

fn j_attr_highlight_colour(o: &mut String, t: &AttrHighlightColour) {
    o.push_str("{\"tag\":\"ATTR_HighlightColour\"");
    o.push_str(",\"highlight\":");
    json_floats_out(o, &t.highlight);
    o.push('}');
}

fn j_attr_light_intensity(o: &mut String, t: &AttrLightIntensity) {
    o.push_str("{\"tag\":\"ATTR_LightIntensity\"");
    o.push_str(",\"intensity\":");
    json_float(o, &t.intensity);
    o.push('}');
}

fn j_attr_light_direction(o: &mut String, t: &AttrLightDirection) {
    o.push_str("{\"tag\":\"ATTR_LightDirection\"");
    o.push_str(",\"dir\":");
    json_floats_out(o, &t.dir);
    o.push('}');
}

fn j_attr_cone_light(o: &mut String, t: &AttrConeLight) {
    o.push_str("{\"tag\":\"ATTR_ConeLight\"");
    o.push_str(",\"coneangle\":");
    json_float(o, &t.coneangle);
    o.push_str(",\"conedeltaangle\":");
    json_float(o, &t.conedeltaangle);
    o.push_str(",\"beamdistrib\":");
    json_float(o, &t.beamdistrib);
    o.push('}');
}

fn j_attr_area_light(o: &mut String, t: &AttrAreaLight) {
    o.push_str("{\"tag\":\"ATTR_AreaLight\"");
    o.push_str(",\"width\":");
    json_num(o, t.width);
    o.push_str(",\"height\":");
    json_num(o, t.height);
    o.push('}');
}

fn j_attr_fog(o: &mut String, t: &AttrFog) {
    o.push_str("{\"tag\":\"ATTR_Fog\"");
    o.push_str(",\"col\":");
    json_floats_out(o, &t.col);
    o.push_str(",\"mindist\":");
    json_float(o, &t.mindist);
    o.push('}');
}

fn j_attr_depth_cue(o: &mut String, t: &AttrDepthCue) {
    o.push_str("{\"tag\":\"ATTR_DepthCue\"");
    o.push_str(",\"col\":");
    json_floats_out(o, &t.col);
    o.push_str(",\"mindist\":");
    json_float(o, &t.mindist);
    o.push_str(",\"maxdist\":");
    json_float(o, &t.maxdist);
    o.push('}');
}

fn j_attr_environ_illumin(o: &mut String, t: &AttrEnvironIllumin) {
    o.push_str("{\"tag\":\"ATTR_EnvironIllumin\"");
    o.push_str(",\"illum\":");
    json_floats_out(o, &t.illum);
    o.push('}');
}

fn j_attr_env_index_refract(o: &mut String, t: &AttrEnvIndexRefract) {
    o.push_str("{\"tag\":\"ATTR_EnvIndexRefract\"");
    o.push_str(",\"index\":");
    json_float(o, &t.index);
    o.push('}');
}

fn j_txtr_default(o: &mut String, t: &TxtrDefault) {
    o.push_str("{\"tag\":\"TXTR_Default\"");
    o.push_str(",\"attindex\":");
    json_num(o, t.attindex);
    o.push('}');
}

fn j_txtr_render_type(o: &mut String, t: &TxtrRenderType) {
    o.push_str("{\"tag\":\"TXTR_RenderType\"");
    o.push_str(",\"rendertype\":");
    json_num(o, t.rendertype.0);
    o.push('}');
}

fn j_txtr_space(o: &mut String, t: &TxtrSpace) {
    o.push_str("{\"tag\":\"TXTR_Space\"");
    o.push_str(",\"size\":");
    json_num(o, t.size);
    o.push('}');
}

fn j_txtr_bounding_box(o: &mut String, t: &TxtrBoundingBox) {
    o.push_str("{\"tag\":\"TXTR_BoundingBox\"");
    o.push_str(",\"low\":");
    json_floats_out(o, &t.low);
    o.push_str(",\"high\":");
    json_floats_out(o, &t.high);
    o.push('}');
}

fn j_txtr_center(o: &mut String, t: &TxtrCenter) {
    o.push_str("{\"tag\":\"TXTR_Center\"");
    o.push_str(",\"cen\":");
    json_floats_out(o, &t.cen);
    o.push('}');
}

fn j_txtr_bit_map(o: &mut String, t: &TxtrBitMap) {
    o.push_str("{\"tag\":\"TXTR_BitMap\"");
    o.push_str(",\"name\":");
    json_string(o, t.name.as_bytes());
    o.push_str(",\"channel\":");
    json_num(o, t.channel);
    o.push('}');
}

fn j_txtr_checker(o: &mut String, t: &TxtrChecker) {
    o.push_str("{\"tag\":\"TXTR_Checker\"");
    o.push_str(",\"scale\":");
    json_floats_out(o, &t.scale);
    o.push_str(",\"att\":");
    json_ints_out(o, &t.att);
    o.push('}');
}

fn j_txtr_gradient(o: &mut String, t: &TxtrGradient) {
    o.push_str("{\"tag\":\"TXTR_Gradient\"");
    o.push_str(",\"att\":");
    json_ints_out(o, &t.att);
    o.push('}');
}

fn j_txtr_brick(o: &mut String, t: &TxtrBrick) {
    o.push_str("{\"tag\":\"TXTR_Brick\"");
    o.push_str(",\"mortscale\":");
    json_float(o, &t.mortscale);
    o.push_str(",\"scale\":");
    json_floats_out(o, &t.scale);
    o.push_str(",\"attindex\":");
    json_ints_out(o, &t.attindex);
    o.push('}');
}

fn j_txtr_wood(o: &mut String, t: &TxtrWood) {
    o.push_str("{\"tag\":\"TXTR_Wood\"");
    o.push_str(",\"ringscale\":");
    json_float(o, &t.ringscale);
    o.push_str(",\"lightcolour\":");
    json_num(o, t.lightcolour);
    o.push_str(",\"darkcolour\":");
    json_num(o, t.darkcolour);
    o.push('}');
}

fn j_txtr_wave(o: &mut String, t: &TxtrWave) {
    o.push_str("{\"tag\":\"TXTR_Wave\"");
    o.push_str(",\"displacement\":");
    json_num(o, t.displacement);
    o.push_str(",\"phase\":");
    json_float(o, &t.phase);
    o.push_str(",\"amplitude\":");
    json_float(o, &t.amplitude);
    o.push_str(",\"wavelength\":");
    json_float(o, &t.wavelength);
    o.push_str(",\"damping\":");
    json_float(o, &t.damping);
    o.push('}');
}

fn j_txtr_bump_map(o: &mut String, t: &TxtrBumpMap) {
    o.push_str("{\"tag\":\"TXTR_BumpMap\"");
    o.push_str(",\"minheight\":");
    json_float(o, &t.minheight);
    o.push_str(",\"maxheight\":");
    json_float(o, &t.maxheight);
    o.push('}');
}

fn j_tags(o: &mut String, tags: &[Tag]) {
    o.push('[');
    for (k, tag) in tags.iter().enumerate() {
        if k > 0 {
            o.push(',');
        }
        match tag {
            Tag::Ob3dName(t) => j_ob3d_name(o, t),
            Tag::Ob3dParent(t) => j_ob3d_parent(o, t),
            Tag::Ob3dClone(t) => j_ob3d_clone(o, t),
            Tag::Ob3dRelSurf(t) => j_ob3d_rel_surf(o, t),
            Tag::Ob3dTimeStamp(t) => j_ob3d_time_stamp(o, t),
            Tag::Ob3dCycle(t) => j_ob3d_cycle(o, t),
            Tag::Ob3dInterpolation(t) => j_ob3d_interpolation(o, t),
            Tag::Ob3dTexture(t) => j_ob3d_texture(o, t),
            Tag::Ob3dScript(t) => j_ob3d_script(o, t),
            Tag::VertPosition(t) => j_vert_position(o, t),
            Tag::VertVelocity(t) => j_vert_velocity(o, t),
            Tag::SplnBasis(t) => j_spln_basis(o, t),
            Tag::SplnNurbOrder(t) => j_spln_nurb_order(o, t),
            Tag::SplnTrimSurf(t) => j_spln_trim_surf(o, t),
            Tag::SplnNurbKnots(t) => j_spln_nurb_knots(o, t),
            Tag::SplnNurbWeights(t) => j_spln_nurb_weights(o, t),
            Tag::PrimPoints(t) => j_prim_points(o, t),
            Tag::PrimPolySmoothing(t) => j_prim_poly_smoothing(o, t),
            Tag::PrimSurfBasis(t) => j_prim_surf_basis(o, t),
            Tag::PrimNurbOrder(t) => j_prim_nurb_order(o, t),
            Tag::PrimContours(t) => j_prim_contours(o, t),
            Tag::PrimNurbKnots(t) => j_prim_nurb_knots(o, t),
            Tag::PrimNurbWeights(t) => j_prim_nurb_weights(o, t),
            Tag::PrimTextureSpace(t) => j_prim_texture_space(o, t),
            Tag::PrimRectangularSolid => o.push_str("{\"tag\":\"PRIM_RectangularSolid\"}"),
            Tag::PrimEllipsoid => o.push_str("{\"tag\":\"PRIM_Ellipsoid\"}"),
            Tag::PrimPrism(t) => j_prim_prism(o, t),
            Tag::PrimSurfaceRevolution(t) => j_prim_surface_revolution(o, t),
            Tag::PrimSemiInfiniteSpace(t) => j_prim_semi_infinite_space(o, t),
            Tag::PrimRiSphere(t) => j_prim_ri_sphere(o, t),
            Tag::PrimRiCone(t) => j_prim_ri_cone(o, t),
            Tag::PrimRiDisk(t) => j_prim_ri_disk(o, t),
            Tag::PrimRiCylinder(t) => j_prim_ri_cylinder(o, t),
            Tag::PrimHyperboloid(t) => j_prim_hyperboloid(o, t),
            Tag::PrimRiParaboloid(t) => j_prim_ri_paraboloid(o, t),
            Tag::PrimRiTorus(t) => j_prim_ri_torus(o, t),
            Tag::HierType(t) => j_hier_type(o, t),
            Tag::HierCustomTypeName(t) => j_hier_custom_type_name(o, t),
            Tag::HierHierStatus(t) => j_hier_hier_status(o, t),
            Tag::HierBoundingBox(t) => j_hier_bounding_box(o, t),
            Tag::HierLampType(t) => j_hier_lamp_type(o, t),
            Tag::HierSize(t) => j_hier_size(o, t),
            Tag::HierShear(t) => j_hier_shear(o, t),
            Tag::HierLocalOrigin(t) => j_hier_local_origin(o, t),
            Tag::HierVelocity(t) => j_hier_velocity(o, t),
            Tag::HierAxes(t) => j_hier_axes(o, t),
            Tag::HierYprAngles(t) => j_hier_ypr_angles(o, t),
            Tag::HierXyzAngles(t) => j_hier_xyz_angles(o, t),
            Tag::HierTranslate(t) => j_hier_translate(o, t),
            Tag::HierRelYprAngles(t) => j_hier_rel_ypr_angles(o, t),
            Tag::HierRelXyzAngles(t) => j_hier_rel_xyz_angles(o, t),
            Tag::ObsvObserverHierarchy(t) => j_obsv_observer_hierarchy(o, t),
            Tag::ObsvTargetHierarchy(t) => j_obsv_target_hierarchy(o, t),
            Tag::ObsvObserver(t) => j_obsv_observer(o, t),
            Tag::ObsvTarget(t) => j_obsv_target(o, t),
            Tag::ObsvDistance(t) => j_obsv_distance(o, t),
            Tag::ObsvOrientation(t) => j_obsv_orientation(o, t),
            Tag::ObsvTilt(t) => j_obsv_tilt(o, t),
            Tag::ObsvFieldOfView(t) => j_obsv_field_of_view(o, t),
            Tag::ObsvRecordingMedium(t) => j_obsv_recording_medium(o, t),
            Tag::ObsvFocalLength(t) => j_obsv_focal_length(o, t),
            Tag::ObsvAperture(t) => j_obsv_aperture(o, t),
            Tag::ObsvStopNumber(t) => j_obsv_stop_number(o, t),
            Tag::ObsvShutterSpeed(t) => j_obsv_shutter_speed(o, t),
            Tag::ObsvSeparation(t) => j_obsv_separation(o, t),
            Tag::DispWindowParms(t) => j_disp_window_parms(o, t),
            Tag::DispViewStatus(t) => j_disp_view_status(o, t),
            Tag::DispFrameRate(t) => j_disp_frame_rate(o, t),
            Tag::BackGroundTexture(t) => j_back_ground_texture(o, t),
            Tag::BackSkyTexture(t) => j_back_sky_texture(o, t),
            Tag::BackEnviroTexture(t) => j_back_enviro_texture(o, t),
            Tag::AttrColourSize(t) => j_attr_colour_size(o, t),
            Tag::AttrDiffuse(t) => j_attr_diffuse(o, t),
            Tag::AttrReflect(t) => j_attr_reflect(o, t),
            Tag::AttrTransmit(t) => j_attr_transmit(o, t),
            Tag::AttrAmbient(t) => j_attr_ambient(o, t),
            Tag::AttrIllumin(t) => j_attr_illumin(o, t),
            Tag::AttrOpacity(t) => j_attr_opacity(o, t),
            Tag::AttrIndexRefract(t) => j_attr_index_refract(o, t),
            Tag::AttrSpecHighLight(t) => j_attr_spec_high_light(o, t),
            Tag::AttrPhongHighLight(t) => j_attr_phong_high_light(o, t),
            Tag::AttrHighlightColour(t) => j_attr_highlight_colour(o, t),
            Tag::AttrLightIntensity(t) => j_attr_light_intensity(o, t),
            Tag::AttrLightDirection(t) => j_attr_light_direction(o, t),
            Tag::AttrConeLight(t) => j_attr_cone_light(o, t),
            Tag::AttrAreaLight(t) => j_attr_area_light(o, t),
            Tag::AttrFog(t) => j_attr_fog(o, t),
            Tag::AttrDepthCue(t) => j_attr_depth_cue(o, t),
            Tag::AttrEnvironIllumin(t) => j_attr_environ_illumin(o, t),
            Tag::AttrEnvIndexRefract(t) => j_attr_env_index_refract(o, t),
            Tag::TxtrDefault(t) => j_txtr_default(o, t),
            Tag::TxtrRenderType(t) => j_txtr_render_type(o, t),
            Tag::TxtrSpace(t) => j_txtr_space(o, t),
            Tag::TxtrBoundingBox(t) => j_txtr_bounding_box(o, t),
            Tag::TxtrCenter(t) => j_txtr_center(o, t),
            Tag::TxtrBitMap(t) => j_txtr_bit_map(o, t),
            Tag::TxtrChecker(t) => j_txtr_checker(o, t),
            Tag::TxtrGradient(t) => j_txtr_gradient(o, t),
            Tag::TxtrBrick(t) => j_txtr_brick(o, t),
            Tag::TxtrWood(t) => j_txtr_wood(o, t),
            Tag::TxtrWave(t) => j_txtr_wave(o, t),
            Tag::TxtrBumpMap(t) => j_txtr_bump_map(o, t),
        }
    }
    o.push(']');
}

fn jc_pref(o: &mut String, c: &PrefChunk) {
    o.push_str("{\"id\":\"PREF\"");
    o.push_str(",\"Prefs\":");
    json_string(o, c.prefs.as_bytes());
    o.push('}');
}

fn jr_macr(o: &mut String, rec: &MacrRecord) {
    o.push('{');
    o.push_str("\"name\":");
    json_string(o, rec.name.as_bytes());
    o.push_str(",\"Macro\":");
    json_string(o, rec.macro_.as_bytes());
    o.push('}');
}

fn jc_macr(o: &mut String, c: &MacrChunk) {
    o.push_str("{\"id\":\"MACR\",\"records\":[");
    for (k, rec) in c.records.iter().enumerate() {
        o.push_str(if k > 0 { ",\n" } else { "\n" });
        jr_macr(o, rec);
    }
    o.push_str(if c.records.is_empty() { "]}" } else { "\n]}" });
}

fn jr_sbas(o: &mut String, rec: &SbasRecord) {
    o.push('{');
    o.push_str("\"basisnum\":");
    json_num(o, rec.basisnum.0);
    o.push_str(",\"step\":");
    json_num(o, rec.step);
    o.push_str(",\"Basis\":");
    json_floats_out(o, &rec.basis);
    o.push('}');
}

fn jc_sbas(o: &mut String, c: &SbasChunk) {
    o.push_str("{\"id\":\"SBAS\",\"records\":[");
    for (k, rec) in c.records.iter().enumerate() {
        o.push_str(if k > 0 { ",\n" } else { "\n" });
        jr_sbas(o, rec);
    }
    o.push_str(if c.records.is_empty() { "]}" } else { "\n]}" });
}

fn jr_trgb(o: &mut String, rec: &TrgbRecord) {
    o.push('{');
    o.push_str("\"ToRGB\":");
    json_floats_out(o, &rec.to_rgb);
    o.push('}');
}

fn jc_trgb(o: &mut String, c: &TrgbChunk) {
    o.push_str("{\"id\":\"TRGB\",\"records\":[");
    for (k, rec) in c.records.iter().enumerate() {
        o.push_str(if k > 0 { ",\n" } else { "\n" });
        jr_trgb(o, rec);
    }
    o.push_str(if c.records.is_empty() { "]}" } else { "\n]}" });
}

fn jr_vert(o: &mut String, rec: &VertRecord) {
    o.push('{');
    o.push_str("\"tags\":");
    j_tags(o, &rec.tags);
    o.push('}');
}

fn jc_vert(o: &mut String, c: &VertChunk) {
    o.push_str("{\"id\":\"VERT\",\"records\":[");
    for (k, rec) in c.records.iter().enumerate() {
        o.push_str(if k > 0 { ",\n" } else { "\n" });
        jr_vert(o, rec);
    }
    o.push_str(if c.records.is_empty() { "]}" } else { "\n]}" });
}

fn jr_edge(o: &mut String, rec: &EdgeRecord) {
    o.push('{');
    o.push_str("\"points\":");
    json_ints_out(o, &rec.points);
    o.push_str(",\"tags\":");
    j_tags(o, &rec.tags);
    o.push('}');
}

fn jc_edge(o: &mut String, c: &EdgeChunk) {
    o.push_str("{\"id\":\"EDGE\",\"records\":[");
    for (k, rec) in c.records.iter().enumerate() {
        o.push_str(if k > 0 { ",\n" } else { "\n" });
        jr_edge(o, rec);
    }
    o.push_str(if c.records.is_empty() { "]}" } else { "\n]}" });
}

fn jr_spln(o: &mut String, rec: &SplnRecord) {
    o.push('{');
    o.push_str("\"points\":");
    json_ints_out(o, &rec.points);
    o.push_str(",\"tags\":");
    j_tags(o, &rec.tags);
    o.push('}');
}

fn jc_spln(o: &mut String, c: &SplnChunk) {
    o.push_str("{\"id\":\"SPLN\",\"records\":[");
    for (k, rec) in c.records.iter().enumerate() {
        o.push_str(if k > 0 { ",\n" } else { "\n" });
        jr_spln(o, rec);
    }
    o.push_str(if c.records.is_empty() { "]}" } else { "\n]}" });
}

fn jr_prim(o: &mut String, rec: &PrimRecord) {
    o.push('{');
    o.push_str("\"tags\":");
    j_tags(o, &rec.tags);
    o.push('}');
}

fn jc_prim(o: &mut String, c: &PrimChunk) {
    o.push_str("{\"id\":\"PRIM\",\"records\":[");
    for (k, rec) in c.records.iter().enumerate() {
        o.push_str(if k > 0 { ",\n" } else { "\n" });
        jr_prim(o, rec);
    }
    o.push_str(if c.records.is_empty() { "]}" } else { "\n]}" });
}

fn jr_hier(o: &mut String, rec: &HierRecord) {
    o.push('{');
    o.push_str("\"tags\":");
    j_tags(o, &rec.tags);
    o.push('}');
}

fn jc_hier(o: &mut String, c: &HierChunk) {
    o.push_str("{\"id\":\"HIER\",\"records\":[");
    for (k, rec) in c.records.iter().enumerate() {
        o.push_str(if k > 0 { ",\n" } else { "\n" });
        jr_hier(o, rec);
    }
    o.push_str(if c.records.is_empty() { "]}" } else { "\n]}" });
}

fn jr_attr(o: &mut String, rec: &AttrRecord) {
    o.push('{');
    o.push_str("\"tags\":");
    j_tags(o, &rec.tags);
    o.push('}');
}

fn jc_attr(o: &mut String, c: &AttrChunk) {
    o.push_str("{\"id\":\"ATTR\",\"records\":[");
    for (k, rec) in c.records.iter().enumerate() {
        o.push_str(if k > 0 { ",\n" } else { "\n" });
        jr_attr(o, rec);
    }
    o.push_str(if c.records.is_empty() { "]}" } else { "\n]}" });
}

fn jr_txtr(o: &mut String, rec: &TxtrRecord) {
    o.push('{');
    o.push_str("\"name\":");
    json_string(o, rec.name.as_bytes());
    o.push_str(",\"tags\":");
    j_tags(o, &rec.tags);
    o.push('}');
}

fn jc_txtr(o: &mut String, c: &TxtrChunk) {
    o.push_str("{\"id\":\"TXTR\",\"records\":[");
    for (k, rec) in c.records.iter().enumerate() {
        o.push_str(if k > 0 { ",\n" } else { "\n" });
        jr_txtr(o, rec);
    }
    o.push_str(if c.records.is_empty() { "]}" } else { "\n]}" });
}

fn jc_back(o: &mut String, c: &BackChunk) {
    o.push_str("{\"id\":\"BACK\"");
    o.push_str(",\"tags\":");
    j_tags(o, &c.tags);
    o.push('}');
}

fn jr_obsv(o: &mut String, rec: &ObsvRecord) {
    o.push('{');
    o.push_str("\"tags\":");
    j_tags(o, &rec.tags);
    o.push('}');
}

fn jc_obsv(o: &mut String, c: &ObsvChunk) {
    o.push_str("{\"id\":\"OBSV\",\"records\":[");
    for (k, rec) in c.records.iter().enumerate() {
        o.push_str(if k > 0 { ",\n" } else { "\n" });
        jr_obsv(o, rec);
    }
    o.push_str(if c.records.is_empty() { "]}" } else { "\n]}" });
}

fn jr_disp(o: &mut String, rec: &DispRecord) {
    o.push('{');
    o.push_str("\"tags\":");
    j_tags(o, &rec.tags);
    o.push('}');
}

fn jc_disp(o: &mut String, c: &DispChunk) {
    o.push_str("{\"id\":\"DISP\",\"records\":[");
    for (k, rec) in c.records.iter().enumerate() {
        o.push_str(if k > 0 { ",\n" } else { "\n" });
        jr_disp(o, rec);
    }
    o.push_str(if c.records.is_empty() { "]}" } else { "\n]}" });
}

/// Append one chunk's line of OB3D-JSON.
pub fn chunk_json(o: &mut String, chunk: &Chunk) {
    match chunk {
        Chunk::Pref(c) => jc_pref(o, c),
        Chunk::Macr(c) => jc_macr(o, c),
        Chunk::Sbas(c) => jc_sbas(o, c),
        Chunk::Trgb(c) => jc_trgb(o, c),
        Chunk::Vert(c) => jc_vert(o, c),
        Chunk::Edge(c) => jc_edge(o, c),
        Chunk::Spln(c) => jc_spln(o, c),
        Chunk::Prim(c) => jc_prim(o, c),
        Chunk::Hier(c) => jc_hier(o, c),
        Chunk::Attr(c) => jc_attr(o, c),
        Chunk::Txtr(c) => jc_txtr(o, c),
        Chunk::Back(c) => jc_back(o, c),
        Chunk::Obsv(c) => jc_obsv(o, c),
        Chunk::Disp(c) => jc_disp(o, c),
        Chunk::Raw(raw) => {
            o.push_str("{\"id\":");
            json_string(o, &raw.id);
            o.push_str(",\"raw\":");
            json_hex(o, &raw.data);
            o.push('}');
        }
    }
}

/// Append one record's line of OB3D-JSON.
pub fn record_json(o: &mut String, record: &Record) {
    match record {
        Record::Macr(rec) => jr_macr(o, rec),
        Record::Sbas(rec) => jr_sbas(o, rec),
        Record::Trgb(rec) => jr_trgb(o, rec),
        Record::Vert(rec) => jr_vert(o, rec),
        Record::Edge(rec) => jr_edge(o, rec),
        Record::Spln(rec) => jr_spln(o, rec),
        Record::Prim(rec) => jr_prim(o, rec),
        Record::Hier(rec) => jr_hier(o, rec),
        Record::Attr(rec) => jr_attr(o, rec),
        Record::Txtr(rec) => jr_txtr(o, rec),
        Record::Obsv(rec) => jr_obsv(o, rec),
        Record::Disp(rec) => jr_disp(o, rec),
    }
}

/// The canonical OB3D-JSON text of a document, ending in a newline.
pub fn to_json(doc: &Document) -> String {
    let mut o = String::with_capacity(1024);
    o.push_str("{\"format\":\"");
    o.push_str(FORMAT);
    o.push_str("\",\"chunks\":[");
    for (k, chunk) in doc.chunks.iter().enumerate() {
        o.push_str(if k > 0 { ",\n" } else { "\n" });
        chunk_json(&mut o, chunk);
    }
    o.push_str(if doc.chunks.is_empty() { "]}\n" } else { "\n]}\n" });
    o
}

// ------------------------------------------------------------------ reading

fn jin_ob3d_name(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "name"])?;
    let f_name = json_text(json_field(o, "name")?, "name")?;
    Ok(Tag::Ob3dName(Ob3dName { name: f_name }))
}

fn jin_ob3d_parent(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "parent"])?;
    let f_parent = json_int(json_field(o, "parent")?, 0, 4294967295, "parent")? as u32;
    Ok(Tag::Ob3dParent(Ob3dParent { parent: f_parent }))
}

fn jin_ob3d_clone(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "clone"])?;
    let f_clone = json_int(json_field(o, "clone")?, 0, 4294967295, "clone")? as u32;
    Ok(Tag::Ob3dClone(Ob3dClone { clone: f_clone }))
}

fn jin_ob3d_rel_surf(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "relsurf"])?;
    let f_relsurf = json_int(json_field(o, "relsurf")?, 0, 4294967295, "relsurf")? as u32;
    Ok(Tag::Ob3dRelSurf(Ob3dRelSurf { relsurf: f_relsurf }))
}

fn jin_ob3d_time_stamp(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "timestamp"])?;
    let f_timestamp = json_float_in(json_field(o, "timestamp")?, s.timefloat, "timestamp")?;
    Ok(Tag::Ob3dTimeStamp(Ob3dTimeStamp { timestamp: f_timestamp }))
}

fn jin_ob3d_cycle(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "start", "length"])?;
    let f_start = json_float_in(json_field(o, "start")?, s.timefloat, "start")?;
    let f_length = json_float_in(json_field(o, "length")?, s.timefloat, "length")?;
    Ok(Tag::Ob3dCycle(Ob3dCycle { start: f_start, length: f_length }))
}

fn jin_ob3d_interpolation(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "status"])?;
    let f_status = Ob3dInterpolationFlags(json_int(json_field(o, "status")?, 0, 4294967295, "status")? as u32);
    Ok(Tag::Ob3dInterpolation(Ob3dInterpolation { status: f_status }))
}

fn jin_ob3d_texture(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "texture"])?;
    let f_texture = json_int(json_field(o, "texture")?, 0, 4294967295, "texture")? as u32;
    Ok(Tag::Ob3dTexture(Ob3dTexture { texture: f_texture }))
}

fn jin_ob3d_script(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "name"])?;
    let f_name = json_text(json_field(o, "name")?, "name")?;
    Ok(Tag::Ob3dScript(Ob3dScript { name: f_name }))
}

fn jin_vert_position(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "position"])?;
    let f_position: [Float; 3] = json_floats(json_field(o, "position")?, s.coorfloat, Some(3), "position")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("position", v.len() as u64, 3))?;
    Ok(Tag::VertPosition(VertPosition { position: f_position }))
}

fn jin_vert_velocity(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "velocity"])?;
    let f_velocity: [Float; 3] = json_floats(json_field(o, "velocity")?, s.coorfloat, Some(3), "velocity")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("velocity", v.len() as u64, 3))?;
    Ok(Tag::VertVelocity(VertVelocity { velocity: f_velocity }))
}

fn jin_spln_basis(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "basisnum"])?;
    let f_basisnum = SbasBasisNumberEnum(json_int(json_field(o, "basisnum")?, 0, 65535, "basisnum")? as u16);
    Ok(Tag::SplnBasis(SplnBasis { basisnum: f_basisnum }))
}

fn jin_spln_nurb_order(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "order"])?;
    let f_order = json_int(json_field(o, "order")?, 0, 65535, "order")? as u16;
    Ok(Tag::SplnNurbOrder(SplnNurbOrder { order: f_order }))
}

fn jin_spln_trim_surf(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "trimsurf"])?;
    let f_trimsurf = json_int(json_field(o, "trimsurf")?, 0, 4294967295, "trimsurf")? as u32;
    Ok(Tag::SplnTrimSurf(SplnTrimSurf { trimsurf: f_trimsurf }))
}

fn jin_spln_nurb_knots(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "knots"])?;
    let f_knots = json_floats(json_field(o, "knots")?, s.float, None, "knots")?;
    Ok(Tag::SplnNurbKnots(SplnNurbKnots { knots: f_knots }))
}

fn jin_spln_nurb_weights(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "weights"])?;
    let f_weights = json_floats(json_field(o, "weights")?, s.coorfloat, None, "weights")?;
    Ok(Tag::SplnNurbWeights(SplnNurbWeights { weights: f_weights }))
}

fn jin_prim_points(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "points"])?;
    let f_points: SmallArray<u32, 11> = json_list(json_field(o, "points")?, None, "points")?
        .iter()
        .map(|x| json_int(x, 0, 4294967295, "points").map(|n| n as u32))
        .collect::<Result<_, _>>()?;
    Ok(Tag::PrimPoints(PrimPoints { points: f_points }))
}

fn jin_prim_poly_smoothing(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "smoothing"])?;
    let f_smoothing = PrimPolySmoothingEnum(json_int(json_field(o, "smoothing")?, 0, 65535, "smoothing")? as u16);
    Ok(Tag::PrimPolySmoothing(PrimPolySmoothing { smoothing: f_smoothing }))
}

fn jin_prim_surf_basis(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "ubasis", "vbasis"])?;
    let f_ubasis = SbasBasisNumberEnum(json_int(json_field(o, "ubasis")?, 0, 65535, "ubasis")? as u16);
    let f_vbasis = SbasBasisNumberEnum(json_int(json_field(o, "vbasis")?, 0, 65535, "vbasis")? as u16);
    Ok(Tag::PrimSurfBasis(PrimSurfBasis { ubasis: f_ubasis, vbasis: f_vbasis }))
}

fn jin_prim_nurb_order(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "uorder", "vorder"])?;
    let f_uorder = json_int(json_field(o, "uorder")?, 0, 65535, "uorder")? as u16;
    let f_vorder = json_int(json_field(o, "vorder")?, 0, 65535, "vorder")? as u16;
    Ok(Tag::PrimNurbOrder(PrimNurbOrder { uorder: f_uorder, vorder: f_vorder }))
}

fn jin_prim_contours(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "ucon", "vcon"])?;
    let f_ucon = json_int(json_field(o, "ucon")?, 0, 65535, "ucon")? as u16;
    let f_vcon = json_int(json_field(o, "vcon")?, 0, 65535, "vcon")? as u16;
    Ok(Tag::PrimContours(PrimContours { ucon: f_ucon, vcon: f_vcon }))
}

fn jin_prim_nurb_knots(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "uknots", "vknots"])?;
    let f_uknots = json_floats(json_field(o, "uknots")?, s.float, None, "uknots")?;
    let f_vknots = json_floats(json_field(o, "vknots")?, s.float, None, "vknots")?;
    Ok(Tag::PrimNurbKnots(PrimNurbKnots { uknots: f_uknots, vknots: f_vknots }))
}

fn jin_prim_nurb_weights(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "weights"])?;
    let f_weights = json_floats(json_field(o, "weights")?, s.coorfloat, None, "weights")?;
    Ok(Tag::PrimNurbWeights(PrimNurbWeights { weights: f_weights }))
}

fn jin_prim_texture_space(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "umin", "vmin", "umax", "vmax"])?;
    let f_umin = json_float_in(json_field(o, "umin")?, s.float, "umin")?;
    let f_vmin = json_float_in(json_field(o, "vmin")?, s.float, "vmin")?;
    let f_umax = json_float_in(json_field(o, "umax")?, s.float, "umax")?;
    let f_vmax = json_float_in(json_field(o, "vmax")?, s.float, "vmax")?;
    Ok(Tag::PrimTextureSpace(Box::new(PrimTextureSpace { umin: f_umin, vmin: f_vmin, umax: f_umax, vmax: f_vmax })))
}

fn jin_prim_rectangular_solid(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag"])?;
    Ok(Tag::PrimRectangularSolid)
}

fn jin_prim_ellipsoid(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag"])?;
    Ok(Tag::PrimEllipsoid)
}

fn jin_prim_prism(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "hierindex"])?;
    let f_hierindex = json_int(json_field(o, "hierindex")?, 0, 4294967295, "hierindex")? as u32;
    Ok(Tag::PrimPrism(PrimPrism { hierindex: f_hierindex }))
}

fn jin_prim_surface_revolution(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "axis", "anglerev"])?;
    let f_axis = PrimRevolutionAxisEnum(json_int(json_field(o, "axis")?, 0, 65535, "axis")? as u16);
    let f_anglerev = json_float_in(json_field(o, "anglerev")?, s.float, "anglerev")?;
    Ok(Tag::PrimSurfaceRevolution(PrimSurfaceRevolution { axis: f_axis, anglerev: f_anglerev }))
}

fn jin_prim_semi_infinite_space(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "vec1", "vec2"])?;
    let f_vec_1: [Float; 3] = json_floats(json_field(o, "vec1")?, s.coorfloat, Some(3), "vec1")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("vec1", v.len() as u64, 3))?;
    let f_vec_2: [Float; 3] = json_floats(json_field(o, "vec2")?, s.coorfloat, Some(3), "vec2")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("vec2", v.len() as u64, 3))?;
    Ok(Tag::PrimSemiInfiniteSpace(Box::new(PrimSemiInfiniteSpace { vec_1: f_vec_1, vec_2: f_vec_2 })))
}

fn jin_prim_ri_sphere(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "radius", "zmin", "zmax", "thetamax"])?;
    let f_radius = json_float_in(json_field(o, "radius")?, s.coorfloat, "radius")?;
    let f_zmin = json_float_in(json_field(o, "zmin")?, s.coorfloat, "zmin")?;
    let f_zmax = json_float_in(json_field(o, "zmax")?, s.coorfloat, "zmax")?;
    let f_thetamax = json_float_in(json_field(o, "thetamax")?, s.float, "thetamax")?;
    Ok(Tag::PrimRiSphere(Box::new(PrimRiSphere { radius: f_radius, zmin: f_zmin, zmax: f_zmax, thetamax: f_thetamax })))
}

fn jin_prim_ri_cone(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "radius", "height", "thetamax"])?;
    let f_radius = json_float_in(json_field(o, "radius")?, s.coorfloat, "radius")?;
    let f_height = json_float_in(json_field(o, "height")?, s.coorfloat, "height")?;
    let f_thetamax = json_float_in(json_field(o, "thetamax")?, s.float, "thetamax")?;
    Ok(Tag::PrimRiCone(PrimRiCone { radius: f_radius, height: f_height, thetamax: f_thetamax }))
}

fn jin_prim_ri_disk(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "radius", "height", "thetamax"])?;
    let f_radius = json_float_in(json_field(o, "radius")?, s.coorfloat, "radius")?;
    let f_height = json_float_in(json_field(o, "height")?, s.coorfloat, "height")?;
    let f_thetamax = json_float_in(json_field(o, "thetamax")?, s.float, "thetamax")?;
    Ok(Tag::PrimRiDisk(PrimRiDisk { radius: f_radius, height: f_height, thetamax: f_thetamax }))
}

fn jin_prim_ri_cylinder(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "radius", "zmin", "zmax", "thetamax"])?;
    let f_radius = json_float_in(json_field(o, "radius")?, s.coorfloat, "radius")?;
    let f_zmin = json_float_in(json_field(o, "zmin")?, s.coorfloat, "zmin")?;
    let f_zmax = json_float_in(json_field(o, "zmax")?, s.coorfloat, "zmax")?;
    let f_thetamax = json_float_in(json_field(o, "thetamax")?, s.float, "thetamax")?;
    Ok(Tag::PrimRiCylinder(Box::new(PrimRiCylinder {
        radius: f_radius,
        zmin: f_zmin,
        zmax: f_zmax,
        thetamax: f_thetamax,
    })))
}

fn jin_prim_hyperboloid(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "point1", "point2", "thetamax"])?;
    let f_point_1: [Float; 3] = json_floats(json_field(o, "point1")?, s.coorfloat, Some(3), "point1")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("point1", v.len() as u64, 3))?;
    let f_point_2: [Float; 3] = json_floats(json_field(o, "point2")?, s.coorfloat, Some(3), "point2")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("point2", v.len() as u64, 3))?;
    let f_thetamax = json_float_in(json_field(o, "thetamax")?, s.float, "thetamax")?;
    Ok(Tag::PrimHyperboloid(Box::new(PrimHyperboloid { point_1: f_point_1, point_2: f_point_2, thetamax: f_thetamax })))
}

fn jin_prim_ri_paraboloid(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "radiusmax", "zmin", "zmax", "thetamax"])?;
    let f_radiusmax = json_float_in(json_field(o, "radiusmax")?, s.coorfloat, "radiusmax")?;
    let f_zmin = json_float_in(json_field(o, "zmin")?, s.coorfloat, "zmin")?;
    let f_zmax = json_float_in(json_field(o, "zmax")?, s.coorfloat, "zmax")?;
    let f_thetamax = json_float_in(json_field(o, "thetamax")?, s.float, "thetamax")?;
    Ok(Tag::PrimRiParaboloid(Box::new(PrimRiParaboloid {
        radiusmax: f_radiusmax,
        zmin: f_zmin,
        zmax: f_zmax,
        thetamax: f_thetamax,
    })))
}

fn jin_prim_ri_torus(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "majorrad", "minorrad", "phimin", "phimax", "thetamax"])?;
    let f_majorrad = json_float_in(json_field(o, "majorrad")?, s.coorfloat, "majorrad")?;
    let f_minorrad = json_float_in(json_field(o, "minorrad")?, s.coorfloat, "minorrad")?;
    let f_phimin = json_float_in(json_field(o, "phimin")?, s.coorfloat, "phimin")?;
    let f_phimax = json_float_in(json_field(o, "phimax")?, s.coorfloat, "phimax")?;
    let f_thetamax = json_float_in(json_field(o, "thetamax")?, s.float, "thetamax")?;
    Ok(Tag::PrimRiTorus(Box::new(PrimRiTorus {
        majorrad: f_majorrad,
        minorrad: f_minorrad,
        phimin: f_phimin,
        phimax: f_phimax,
        thetamax: f_thetamax,
    })))
}

fn jin_hier_type(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "type"])?;
    let f_type_ = HierTypeEnum(json_int(json_field(o, "type")?, 0, 4294967295, "type")? as u32);
    Ok(Tag::HierType(HierType { type_: f_type_ }))
}

fn jin_hier_custom_type_name(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "name"])?;
    let f_name = json_text(json_field(o, "name")?, "name")?;
    Ok(Tag::HierCustomTypeName(HierCustomTypeName { name: f_name }))
}

fn jin_hier_hier_status(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "status"])?;
    let f_status = HierStatusFlags(json_int(json_field(o, "status")?, 0, 4294967295, "status")? as u32);
    Ok(Tag::HierHierStatus(HierHierStatus { status: f_status }))
}

fn jin_hier_bounding_box(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "low", "high"])?;
    let f_low: [Float; 3] = json_floats(json_field(o, "low")?, s.float, Some(3), "low")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("low", v.len() as u64, 3))?;
    let f_high: [Float; 3] = json_floats(json_field(o, "high")?, s.float, Some(3), "high")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("high", v.len() as u64, 3))?;
    Ok(Tag::HierBoundingBox(Box::new(HierBoundingBox { low: f_low, high: f_high })))
}

fn jin_hier_lamp_type(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "lamptype"])?;
    let f_lamptype = HierLampTypeEnum(json_int(json_field(o, "lamptype")?, 0, 65535, "lamptype")? as u16);
    Ok(Tag::HierLampType(HierLampType { lamptype: f_lamptype }))
}

fn jin_hier_size(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "size"])?;
    let f_size: [Float; 3] = json_floats(json_field(o, "size")?, s.coorfloat, Some(3), "size")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("size", v.len() as u64, 3))?;
    Ok(Tag::HierSize(HierSize { size: f_size }))
}

fn jin_hier_shear(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "shear"])?;
    let f_shear: [Float; 6] = json_floats(json_field(o, "shear")?, s.coorfloat, Some(6), "shear")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("shear", v.len() as u64, 6))?;
    Ok(Tag::HierShear(Box::new(HierShear { shear: f_shear })))
}

fn jin_hier_local_origin(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "locorig"])?;
    let f_locorig: [Float; 3] = json_floats(json_field(o, "locorig")?, s.coorfloat, Some(3), "locorig")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("locorig", v.len() as u64, 3))?;
    Ok(Tag::HierLocalOrigin(HierLocalOrigin { locorig: f_locorig }))
}

fn jin_hier_velocity(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "velocity"])?;
    let f_velocity: [Float; 3] = json_floats(json_field(o, "velocity")?, s.coorfloat, Some(3), "velocity")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("velocity", v.len() as u64, 3))?;
    Ok(Tag::HierVelocity(HierVelocity { velocity: f_velocity }))
}

fn jin_hier_axes(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "axes"])?;
    let f_axes: [Float; 9] = json_floats(json_field(o, "axes")?, s.coorfloat, Some(9), "axes")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("axes", v.len() as u64, 9))?;
    Ok(Tag::HierAxes(Box::new(HierAxes { axes: f_axes })))
}

fn jin_hier_ypr_angles(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "yprang"])?;
    let f_yprang: [Float; 3] = json_floats(json_field(o, "yprang")?, s.float, Some(3), "yprang")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("yprang", v.len() as u64, 3))?;
    Ok(Tag::HierYprAngles(HierYprAngles { yprang: f_yprang }))
}

fn jin_hier_xyz_angles(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "xyzang"])?;
    let f_xyzang: [Float; 3] = json_floats(json_field(o, "xyzang")?, s.float, Some(3), "xyzang")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("xyzang", v.len() as u64, 3))?;
    Ok(Tag::HierXyzAngles(HierXyzAngles { xyzang: f_xyzang }))
}

fn jin_hier_translate(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "trans"])?;
    let f_trans: [Float; 3] = json_floats(json_field(o, "trans")?, s.coorfloat, Some(3), "trans")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("trans", v.len() as u64, 3))?;
    Ok(Tag::HierTranslate(HierTranslate { trans: f_trans }))
}

fn jin_hier_rel_ypr_angles(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "yprang"])?;
    let f_yprang: [Float; 3] = json_floats(json_field(o, "yprang")?, s.float, Some(3), "yprang")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("yprang", v.len() as u64, 3))?;
    Ok(Tag::HierRelYprAngles(HierRelYprAngles { yprang: f_yprang }))
}

fn jin_hier_rel_xyz_angles(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "xyzang"])?;
    let f_xyzang: [Float; 3] = json_floats(json_field(o, "xyzang")?, s.float, Some(3), "xyzang")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("xyzang", v.len() as u64, 3))?;
    Ok(Tag::HierRelXyzAngles(HierRelXyzAngles { xyzang: f_xyzang }))
}

fn jin_obsv_observer_hierarchy(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "index"])?;
    let f_index = json_int(json_field(o, "index")?, 0, 4294967295, "index")? as u32;
    Ok(Tag::ObsvObserverHierarchy(ObsvObserverHierarchy { index: f_index }))
}

fn jin_obsv_target_hierarchy(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "index"])?;
    let f_index = json_int(json_field(o, "index")?, 0, 4294967295, "index")? as u32;
    Ok(Tag::ObsvTargetHierarchy(ObsvTargetHierarchy { index: f_index }))
}

fn jin_obsv_observer(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "Observer"])?;
    let f_observer: [Float; 3] = json_floats(json_field(o, "Observer")?, s.coorfloat, Some(3), "Observer")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("Observer", v.len() as u64, 3))?;
    Ok(Tag::ObsvObserver(ObsvObserver { observer: f_observer }))
}

fn jin_obsv_target(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "Target"])?;
    let f_target: [Float; 3] = json_floats(json_field(o, "Target")?, s.coorfloat, Some(3), "Target")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("Target", v.len() as u64, 3))?;
    Ok(Tag::ObsvTarget(ObsvTarget { target: f_target }))
}

fn jin_obsv_distance(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "Distance"])?;
    let f_distance: [Float; 3] = json_floats(json_field(o, "Distance")?, s.coorfloat, Some(3), "Distance")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("Distance", v.len() as u64, 3))?;
    Ok(Tag::ObsvDistance(ObsvDistance { distance: f_distance }))
}

fn jin_obsv_orientation(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "yprang"])?;
    let f_yprang: [Float; 3] = json_floats(json_field(o, "yprang")?, s.float, Some(3), "yprang")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("yprang", v.len() as u64, 3))?;
    Ok(Tag::ObsvOrientation(ObsvOrientation { yprang: f_yprang }))
}

fn jin_obsv_tilt(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "tilt"])?;
    let f_tilt = json_float_in(json_field(o, "tilt")?, s.float, "tilt")?;
    Ok(Tag::ObsvTilt(ObsvTilt { tilt: f_tilt }))
}

fn jin_obsv_field_of_view(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "fieldofview"])?;
    let f_fieldofview = json_float_in(json_field(o, "fieldofview")?, s.float, "fieldofview")?;
    Ok(Tag::ObsvFieldOfView(ObsvFieldOfView { fieldofview: f_fieldofview }))
}

fn jin_obsv_recording_medium(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "recwidth", "recheight"])?;
    let f_recwidth = json_float_in(json_field(o, "recwidth")?, s.float, "recwidth")?;
    let f_recheight = json_float_in(json_field(o, "recheight")?, s.float, "recheight")?;
    Ok(Tag::ObsvRecordingMedium(ObsvRecordingMedium { recwidth: f_recwidth, recheight: f_recheight }))
}

fn jin_obsv_focal_length(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "FocalLength"])?;
    let f_focal_length = json_float_in(json_field(o, "FocalLength")?, s.float, "FocalLength")?;
    Ok(Tag::ObsvFocalLength(ObsvFocalLength { focal_length: f_focal_length }))
}

fn jin_obsv_aperture(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "aperture"])?;
    let f_aperture = json_float_in(json_field(o, "aperture")?, s.float, "aperture")?;
    Ok(Tag::ObsvAperture(ObsvAperture { aperture: f_aperture }))
}

fn jin_obsv_stop_number(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "stopnum"])?;
    let f_stopnum = json_float_in(json_field(o, "stopnum")?, s.float, "stopnum")?;
    Ok(Tag::ObsvStopNumber(ObsvStopNumber { stopnum: f_stopnum }))
}

fn jin_obsv_shutter_speed(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "shutspeed"])?;
    let f_shutspeed = json_float_in(json_field(o, "shutspeed")?, s.float, "shutspeed")?;
    Ok(Tag::ObsvShutterSpeed(ObsvShutterSpeed { shutspeed: f_shutspeed }))
}

fn jin_obsv_separation(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "separation"])?;
    let f_separation = json_float_in(json_field(o, "separation")?, s.float, "separation")?;
    Ok(Tag::ObsvSeparation(ObsvSeparation { separation: f_separation }))
}

fn jin_disp_window_parms(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "left", "top", "width", "height"])?;
    let f_left = json_int(json_field(o, "left")?, -32768, 32767, "left")? as i16;
    let f_top = json_int(json_field(o, "top")?, -32768, 32767, "top")? as i16;
    let f_width = json_int(json_field(o, "width")?, -32768, 32767, "width")? as i16;
    let f_height = json_int(json_field(o, "height")?, -32768, 32767, "height")? as i16;
    Ok(Tag::DispWindowParms(DispWindowParms { left: f_left, top: f_top, width: f_width, height: f_height }))
}

fn jin_disp_view_status(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "viewstatus"])?;
    let f_viewstatus = DispViewStatusFlags(json_int(json_field(o, "viewstatus")?, 0, 4294967295, "viewstatus")? as u32);
    Ok(Tag::DispViewStatus(DispViewStatus { viewstatus: f_viewstatus }))
}

fn jin_disp_frame_rate(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "framerate"])?;
    let f_framerate = json_float_in(json_field(o, "framerate")?, s.float, "framerate")?;
    Ok(Tag::DispFrameRate(DispFrameRate { framerate: f_framerate }))
}

fn jin_back_ground_texture(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "texindex"])?;
    let f_texindex = json_int(json_field(o, "texindex")?, 0, 4294967295, "texindex")? as u32;
    Ok(Tag::BackGroundTexture(BackGroundTexture { texindex: f_texindex }))
}

fn jin_back_sky_texture(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "texindex"])?;
    let f_texindex = json_int(json_field(o, "texindex")?, 0, 4294967295, "texindex")? as u32;
    Ok(Tag::BackSkyTexture(BackSkyTexture { texindex: f_texindex }))
}

fn jin_back_enviro_texture(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "texindex"])?;
    let f_texindex = json_int(json_field(o, "texindex")?, 0, 4294967295, "texindex")? as u32;
    Ok(Tag::BackEnviroTexture(BackEnviroTexture { texindex: f_texindex }))
}

fn jin_attr_colour_size(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "cols"])?;
    let f_cols = json_int(json_field(o, "cols")?, 0, 65535, "cols")? as u16;
    Ok(Tag::AttrColourSize(AttrColourSize { cols: f_cols }))
}

fn jin_attr_diffuse(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "diffuse"])?;
    let f_diffuse = json_floats(json_field(o, "diffuse")?, s.attfloat, None, "diffuse")?;
    Ok(Tag::AttrDiffuse(AttrDiffuse { diffuse: f_diffuse }))
}

fn jin_attr_reflect(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "reflect"])?;
    let f_reflect = json_floats(json_field(o, "reflect")?, s.attfloat, None, "reflect")?;
    Ok(Tag::AttrReflect(AttrReflect { reflect: f_reflect }))
}

fn jin_attr_transmit(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "transmit"])?;
    let f_transmit = json_floats(json_field(o, "transmit")?, s.attfloat, None, "transmit")?;
    Ok(Tag::AttrTransmit(AttrTransmit { transmit: f_transmit }))
}

fn jin_attr_ambient(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "ambient"])?;
    let f_ambient = json_floats(json_field(o, "ambient")?, s.attfloat, None, "ambient")?;
    Ok(Tag::AttrAmbient(AttrAmbient { ambient: f_ambient }))
}

fn jin_attr_illumin(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "illumin"])?;
    let f_illumin = json_floats(json_field(o, "illumin")?, s.attfloat, None, "illumin")?;
    Ok(Tag::AttrIllumin(AttrIllumin { illumin: f_illumin }))
}

fn jin_attr_opacity(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "opacity"])?;
    let f_opacity = json_float_in(json_field(o, "opacity")?, s.attfloat, "opacity")?;
    Ok(Tag::AttrOpacity(AttrOpacity { opacity: f_opacity }))
}

fn jin_attr_index_refract(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "indexref"])?;
    let f_indexref = json_floats(json_field(o, "indexref")?, s.float, None, "indexref")?;
    Ok(Tag::AttrIndexRefract(AttrIndexRefract { indexref: f_indexref }))
}

fn jin_attr_spec_high_light(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "specularpercent", "roughness"])?;
    let f_specularpercent = json_float_in(json_field(o, "specularpercent")?, s.attfloat, "specularpercent")?;
    let f_roughness = json_float_in(json_field(o, "roughness")?, s.attfloat, "roughness")?;
    Ok(Tag::AttrSpecHighLight(AttrSpecHighLight { specularpercent: f_specularpercent, roughness: f_roughness }))
}

fn jin_attr_phong_high_light(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "phongpercent", "phongsize"])?;
    let f_phongpercent = json_float_in(json_field(o, "phongpercent")?, s.attfloat, "phongpercent")?;
    let f_phongsize = json_float_in(json_field(o, "phongsize")?, s.attfloat, "phongsize")?;
    Ok(Tag::AttrPhongHighLight(AttrPhongHighLight { phongpercent: f_phongpercent, phongsize: f_phongsize }))
}

fn jin_attr_highlight_colour(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "highlight"])?;
    let f_highlight = json_floats(json_field(o, "highlight")?, s.attfloat, None, "highlight")?;
    Ok(Tag::AttrHighlightColour(AttrHighlightColour { highlight: f_highlight }))
}

fn jin_attr_light_intensity(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "intensity"])?;
    let f_intensity = json_float_in(json_field(o, "intensity")?, s.attfloat, "intensity")?;
    Ok(Tag::AttrLightIntensity(AttrLightIntensity { intensity: f_intensity }))
}

fn jin_attr_light_direction(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "dir"])?;
    let f_dir: [Float; 3] = json_floats(json_field(o, "dir")?, s.coorfloat, Some(3), "dir")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("dir", v.len() as u64, 3))?;
    Ok(Tag::AttrLightDirection(AttrLightDirection { dir: f_dir }))
}

fn jin_attr_cone_light(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "coneangle", "conedeltaangle", "beamdistrib"])?;
    let f_coneangle = json_float_in(json_field(o, "coneangle")?, s.float, "coneangle")?;
    let f_conedeltaangle = json_float_in(json_field(o, "conedeltaangle")?, s.float, "conedeltaangle")?;
    let f_beamdistrib = json_float_in(json_field(o, "beamdistrib")?, s.float, "beamdistrib")?;
    Ok(Tag::AttrConeLight(AttrConeLight {
        coneangle: f_coneangle,
        conedeltaangle: f_conedeltaangle,
        beamdistrib: f_beamdistrib,
    }))
}

fn jin_attr_area_light(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "width", "height"])?;
    let f_width = json_int(json_field(o, "width")?, 0, 65535, "width")? as u16;
    let f_height = json_int(json_field(o, "height")?, 0, 65535, "height")? as u16;
    Ok(Tag::AttrAreaLight(AttrAreaLight { width: f_width, height: f_height }))
}

fn jin_attr_fog(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "col", "mindist"])?;
    let f_col = json_floats(json_field(o, "col")?, s.attfloat, None, "col")?;
    let f_mindist = json_float_in(json_field(o, "mindist")?, s.float, "mindist")?;
    Ok(Tag::AttrFog(AttrFog { col: f_col, mindist: f_mindist }))
}

fn jin_attr_depth_cue(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "col", "mindist", "maxdist"])?;
    let f_col = json_floats(json_field(o, "col")?, s.attfloat, None, "col")?;
    let f_mindist = json_float_in(json_field(o, "mindist")?, s.float, "mindist")?;
    let f_maxdist = json_float_in(json_field(o, "maxdist")?, s.float, "maxdist")?;
    Ok(Tag::AttrDepthCue(Box::new(AttrDepthCue { col: f_col, mindist: f_mindist, maxdist: f_maxdist })))
}

fn jin_attr_environ_illumin(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "illum"])?;
    let f_illum = json_floats(json_field(o, "illum")?, s.attfloat, None, "illum")?;
    Ok(Tag::AttrEnvironIllumin(AttrEnvironIllumin { illum: f_illum }))
}

fn jin_attr_env_index_refract(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "index"])?;
    let f_index = json_float_in(json_field(o, "index")?, s.float, "index")?;
    Ok(Tag::AttrEnvIndexRefract(AttrEnvIndexRefract { index: f_index }))
}

fn jin_txtr_default(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "attindex"])?;
    let f_attindex = json_int(json_field(o, "attindex")?, 0, 4294967295, "attindex")? as u32;
    Ok(Tag::TxtrDefault(TxtrDefault { attindex: f_attindex }))
}

fn jin_txtr_render_type(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "rendertype"])?;
    let f_rendertype = TxtrRenderTypeFlags(json_int(json_field(o, "rendertype")?, 0, 4294967295, "rendertype")? as u32);
    Ok(Tag::TxtrRenderType(TxtrRenderType { rendertype: f_rendertype }))
}

fn jin_txtr_space(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "size"])?;
    let f_size = json_int(json_field(o, "size")?, 0, 65535, "size")? as u16;
    Ok(Tag::TxtrSpace(TxtrSpace { size: f_size }))
}

fn jin_txtr_bounding_box(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "low", "high"])?;
    let f_low = json_floats(json_field(o, "low")?, s.coorfloat, None, "low")?;
    let f_high = json_floats(json_field(o, "high")?, s.coorfloat, None, "high")?;
    Ok(Tag::TxtrBoundingBox(TxtrBoundingBox { low: f_low, high: f_high }))
}

fn jin_txtr_center(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "cen"])?;
    let f_cen = json_floats(json_field(o, "cen")?, s.coorfloat, None, "cen")?;
    Ok(Tag::TxtrCenter(TxtrCenter { cen: f_cen }))
}

fn jin_txtr_bit_map(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "name", "channel"])?;
    let f_name = json_text(json_field(o, "name")?, "name")?;
    let f_channel = json_int(json_field(o, "channel")?, 0, 65535, "channel")? as u16;
    Ok(Tag::TxtrBitMap(TxtrBitMap { name: f_name, channel: f_channel }))
}

fn jin_txtr_checker(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "scale", "att"])?;
    let f_scale = json_floats(json_field(o, "scale")?, s.coorfloat, None, "scale")?;
    let f_att: Vec<u32> = json_list(json_field(o, "att")?, Some(2), "att")?
        .iter()
        .map(|x| json_int(x, 0, 4294967295, "att").map(|n| n as u32))
        .collect::<Result<_, _>>()?;
    let f_att: [u32; 2] =
        f_att.try_into().map_err(|v: Vec<u32>| messages::model_size_rule("att", v.len() as u64, 2))?;
    Ok(Tag::TxtrChecker(TxtrChecker { scale: f_scale, att: f_att }))
}

fn jin_txtr_gradient(o: &Json, _s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "att"])?;
    let f_att: SmallArray<u32, 11> = json_list(json_field(o, "att")?, None, "att")?
        .iter()
        .map(|x| json_int(x, 0, 4294967295, "att").map(|n| n as u32))
        .collect::<Result<_, _>>()?;
    Ok(Tag::TxtrGradient(TxtrGradient { att: f_att }))
}

fn jin_txtr_brick(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "mortscale", "scale", "attindex"])?;
    let f_mortscale = json_float_in(json_field(o, "mortscale")?, s.coorfloat, "mortscale")?;
    let f_scale = json_floats(json_field(o, "scale")?, s.coorfloat, None, "scale")?;
    let f_attindex: Vec<u32> = json_list(json_field(o, "attindex")?, Some(2), "attindex")?
        .iter()
        .map(|x| json_int(x, 0, 4294967295, "attindex").map(|n| n as u32))
        .collect::<Result<_, _>>()?;
    let f_attindex: [u32; 2] =
        f_attindex.try_into().map_err(|v: Vec<u32>| messages::model_size_rule("attindex", v.len() as u64, 2))?;
    Ok(Tag::TxtrBrick(TxtrBrick { mortscale: f_mortscale, scale: f_scale, attindex: f_attindex }))
}

fn jin_txtr_wood(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "ringscale", "lightcolour", "darkcolour"])?;
    let f_ringscale = json_float_in(json_field(o, "ringscale")?, s.float, "ringscale")?;
    let f_lightcolour = json_int(json_field(o, "lightcolour")?, 0, 4294967295, "lightcolour")? as u32;
    let f_darkcolour = json_int(json_field(o, "darkcolour")?, 0, 4294967295, "darkcolour")? as u32;
    Ok(Tag::TxtrWood(TxtrWood { ringscale: f_ringscale, lightcolour: f_lightcolour, darkcolour: f_darkcolour }))
}

fn jin_txtr_wave(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "displacement", "phase", "amplitude", "wavelength", "damping"])?;
    let f_displacement = json_int(json_field(o, "displacement")?, -32768, 32767, "displacement")? as i16;
    let f_phase = json_float_in(json_field(o, "phase")?, s.float, "phase")?;
    let f_amplitude = json_float_in(json_field(o, "amplitude")?, s.float, "amplitude")?;
    let f_wavelength = json_float_in(json_field(o, "wavelength")?, s.float, "wavelength")?;
    let f_damping = json_float_in(json_field(o, "damping")?, s.float, "damping")?;
    Ok(Tag::TxtrWave(Box::new(TxtrWave {
        displacement: f_displacement,
        phase: f_phase,
        amplitude: f_amplitude,
        wavelength: f_wavelength,
        damping: f_damping,
    })))
}

fn jin_txtr_bump_map(o: &Json, s: &Settings) -> Result<Tag, Problem> {
    json_expect_keys(o, &["tag", "minheight", "maxheight"])?;
    let f_minheight = json_float_in(json_field(o, "minheight")?, s.float, "minheight")?;
    let f_maxheight = json_float_in(json_field(o, "maxheight")?, s.float, "maxheight")?;
    Ok(Tag::TxtrBumpMap(TxtrBumpMap { minheight: f_minheight, maxheight: f_maxheight }))
}

type TagParser = fn(&Json, &Settings) -> Result<Tag, Problem>;

fn tag_parser(name: &[u8]) -> Option<TagParser> {
    match name {
        b"OB3D_Name" => Some(jin_ob3d_name),
        b"OB3D_Parent" => Some(jin_ob3d_parent),
        b"OB3D_Clone" => Some(jin_ob3d_clone),
        b"OB3D_RelSurf" => Some(jin_ob3d_rel_surf),
        b"OB3D_TimeStamp" => Some(jin_ob3d_time_stamp),
        b"OB3D_Cycle" => Some(jin_ob3d_cycle),
        b"OB3D_Interpolation" => Some(jin_ob3d_interpolation),
        b"OB3D_Texture" => Some(jin_ob3d_texture),
        b"OB3D_Script" => Some(jin_ob3d_script),
        b"VERT_Position" => Some(jin_vert_position),
        b"VERT_Velocity" => Some(jin_vert_velocity),
        b"SPLN_Basis" => Some(jin_spln_basis),
        b"SPLN_NURB_Order" => Some(jin_spln_nurb_order),
        b"SPLN_TrimSurf" => Some(jin_spln_trim_surf),
        b"SPLN_NURBKnots" => Some(jin_spln_nurb_knots),
        b"SPLN_NURBWeights" => Some(jin_spln_nurb_weights),
        b"PRIM_Points" => Some(jin_prim_points),
        b"PRIM_PolySmoothing" => Some(jin_prim_poly_smoothing),
        b"PRIM_SurfBasis" => Some(jin_prim_surf_basis),
        b"PRIM_NURBOrder" => Some(jin_prim_nurb_order),
        b"PRIM_Contours" => Some(jin_prim_contours),
        b"PRIM_NURBKnots" => Some(jin_prim_nurb_knots),
        b"PRIM_NURBWeights" => Some(jin_prim_nurb_weights),
        b"PRIM_TextureSpace" => Some(jin_prim_texture_space),
        b"PRIM_RectangularSolid" => Some(jin_prim_rectangular_solid),
        b"PRIM_Ellipsoid" => Some(jin_prim_ellipsoid),
        b"PRIM_Prism" => Some(jin_prim_prism),
        b"PRIM_SurfaceRevolution" => Some(jin_prim_surface_revolution),
        b"PRIM_SemiInfiniteSpace" => Some(jin_prim_semi_infinite_space),
        b"PRIM_RiSphere" => Some(jin_prim_ri_sphere),
        b"PRIM_RiCone" => Some(jin_prim_ri_cone),
        b"PRIM_RiDisk" => Some(jin_prim_ri_disk),
        b"PRIM_RiCylinder" => Some(jin_prim_ri_cylinder),
        b"PRIM_Hyperboloid" => Some(jin_prim_hyperboloid),
        b"PRIM_RiParaboloid" => Some(jin_prim_ri_paraboloid),
        b"PRIM_RiTorus" => Some(jin_prim_ri_torus),
        b"HIER_Type" => Some(jin_hier_type),
        b"HIER_CustomTypeName" => Some(jin_hier_custom_type_name),
        b"HIER_HierStatus" => Some(jin_hier_hier_status),
        b"HIER_BoundingBox" => Some(jin_hier_bounding_box),
        b"HIER_LampType" => Some(jin_hier_lamp_type),
        b"HIER_Size" => Some(jin_hier_size),
        b"HIER_Shear" => Some(jin_hier_shear),
        b"HIER_LocalOrigin" => Some(jin_hier_local_origin),
        b"HIER_Velocity" => Some(jin_hier_velocity),
        b"HIER_Axes" => Some(jin_hier_axes),
        b"HIER_YPRAngles" => Some(jin_hier_ypr_angles),
        b"HIER_XYZAngles" => Some(jin_hier_xyz_angles),
        b"HIER_Translate" => Some(jin_hier_translate),
        b"HIER_RelYPRAngles" => Some(jin_hier_rel_ypr_angles),
        b"HIER_RelXYZAngles" => Some(jin_hier_rel_xyz_angles),
        b"OBSV_ObserverHierarchy" => Some(jin_obsv_observer_hierarchy),
        b"OBSV_TargetHierarchy" => Some(jin_obsv_target_hierarchy),
        b"OBSV_Observer" => Some(jin_obsv_observer),
        b"OBSV_Target" => Some(jin_obsv_target),
        b"OBSV_Distance" => Some(jin_obsv_distance),
        b"OBSV_Orientation" => Some(jin_obsv_orientation),
        b"OBSV_Tilt" => Some(jin_obsv_tilt),
        b"OBSV_FieldofView" => Some(jin_obsv_field_of_view),
        b"OBSV_RecordingMedium" => Some(jin_obsv_recording_medium),
        b"OBSV_FocalLength" => Some(jin_obsv_focal_length),
        b"OBSV_Aperture" => Some(jin_obsv_aperture),
        b"OBSV_StopNumber" => Some(jin_obsv_stop_number),
        b"OBSV_ShutterSpeed" => Some(jin_obsv_shutter_speed),
        b"OBSV_Separation" => Some(jin_obsv_separation),
        b"DISP_WindowParms" => Some(jin_disp_window_parms),
        b"DISP_ViewStatus" => Some(jin_disp_view_status),
        b"DISP_FrameRate" => Some(jin_disp_frame_rate),
        b"BACK_GroundTexture" => Some(jin_back_ground_texture),
        b"BACK_SkyTexture" => Some(jin_back_sky_texture),
        b"BACK_EnviroTexture" => Some(jin_back_enviro_texture),
        b"ATTR_ColourSize" => Some(jin_attr_colour_size),
        b"ATTR_Diffuse" => Some(jin_attr_diffuse),
        b"ATTR_Reflect" => Some(jin_attr_reflect),
        b"ATTR_Transmit" => Some(jin_attr_transmit),
        b"ATTR_Ambient" => Some(jin_attr_ambient),
        b"ATTR_Illumin" => Some(jin_attr_illumin),
        b"ATTR_Opacity" => Some(jin_attr_opacity),
        b"ATTR_IndexRefract" => Some(jin_attr_index_refract),
        b"ATTR_SpecHighLight" => Some(jin_attr_spec_high_light),
        b"ATTR_PhongHighLight" => Some(jin_attr_phong_high_light),
        b"ATTR_HighlightColour" => Some(jin_attr_highlight_colour),
        b"ATTR_LightIntensity" => Some(jin_attr_light_intensity),
        b"ATTR_LightDirection" => Some(jin_attr_light_direction),
        b"ATTR_ConeLight" => Some(jin_attr_cone_light),
        b"ATTR_AreaLight" => Some(jin_attr_area_light),
        b"ATTR_Fog" => Some(jin_attr_fog),
        b"ATTR_DepthCue" => Some(jin_attr_depth_cue),
        b"ATTR_EnvironIllumin" => Some(jin_attr_environ_illumin),
        b"ATTR_EnvIndexRefract" => Some(jin_attr_env_index_refract),
        b"TXTR_Default" => Some(jin_txtr_default),
        b"TXTR_RenderType" => Some(jin_txtr_render_type),
        b"TXTR_Space" => Some(jin_txtr_space),
        b"TXTR_BoundingBox" => Some(jin_txtr_bounding_box),
        b"TXTR_Center" => Some(jin_txtr_center),
        b"TXTR_BitMap" => Some(jin_txtr_bit_map),
        b"TXTR_Checker" => Some(jin_txtr_checker),
        b"TXTR_Gradient" => Some(jin_txtr_gradient),
        b"TXTR_Brick" => Some(jin_txtr_brick),
        b"TXTR_Wood" => Some(jin_txtr_wood),
        b"TXTR_Wave" => Some(jin_txtr_wave),
        b"TXTR_BumpMap" => Some(jin_txtr_bump_map),
        _ => None,
    }
}

fn jin_tags(list: &Json, s: &Settings) -> Result<SmallList<Tag>, Problem> {
    let items = json_list(list, None, "tags")?;
    let mut tags = SmallList::with_capacity(items.len());
    for (k, item) in items.iter().enumerate() {
        let parsed = match json_get(item, "tag") {
            Some(Json::Str(name)) => match tag_parser(name) {
                Some(parse) => parse(item, s),
                None => Err(messages::json_tag_undefined("", &show_value(name))),
            },
            _ => Err(messages::json_tag_object("")),
        };
        tags.push(parsed.map_err(|p| p.within(&format!("/tags/{k}")))?);
    }
    Ok(tags)
}

fn jinc_pref(o: &Json, _s: &Settings) -> Result<Chunk, Problem> {
    json_expect_keys(o, &["id", "Prefs"])?;
    let f_prefs = json_text(json_field(o, "Prefs")?, "Prefs")?;
    Ok(Chunk::Pref(PrefChunk { prefs: f_prefs }))
}

fn jinr_macr(r: &Json, _s: &Settings) -> Result<MacrRecord, Problem> {
    json_expect_keys(r, &["name", "Macro"])?;
    let f_name = json_text(json_field(r, "name")?, "name")?;
    let f_macro_ = json_text(json_field(r, "Macro")?, "Macro")?;
    Ok(MacrRecord { name: f_name, macro_: f_macro_ })
}

fn jinc_macr(o: &Json, s: &Settings) -> Result<Chunk, Problem> {
    json_expect_keys(o, &["id", "records"])?;
    let items = json_list(json_field(o, "records")?, None, "records")?;
    let mut records = Vec::with_capacity(items.len());
    for (k, r) in items.iter().enumerate() {
        records.push(jinr_macr(r, s).map_err(|p| p.within(&format!("/records/{k}")))?);
    }
    Ok(Chunk::Macr(MacrChunk { records }))
}

fn jinr_sbas(r: &Json, s: &Settings) -> Result<SbasRecord, Problem> {
    json_expect_keys(r, &["basisnum", "step", "Basis"])?;
    let f_basisnum = SbasBasisNumberEnum(json_int(json_field(r, "basisnum")?, 0, 65535, "basisnum")? as u16);
    let f_step = json_int(json_field(r, "step")?, 0, 65535, "step")? as u16;
    let f_basis: [Float; 16] = json_floats(json_field(r, "Basis")?, s.coorfloat, Some(16), "Basis")?
        .try_into()
        .map_err(|v: Vec<Float>| messages::model_size_rule("Basis", v.len() as u64, 16))?;
    Ok(SbasRecord { basisnum: f_basisnum, step: f_step, basis: f_basis })
}

fn jinc_sbas(o: &Json, s: &Settings) -> Result<Chunk, Problem> {
    json_expect_keys(o, &["id", "records"])?;
    let items = json_list(json_field(o, "records")?, None, "records")?;
    let mut records = Vec::with_capacity(items.len());
    for (k, r) in items.iter().enumerate() {
        records.push(jinr_sbas(r, s).map_err(|p| p.within(&format!("/records/{k}")))?);
    }
    Ok(Chunk::Sbas(SbasChunk { records }))
}

fn jinr_trgb(r: &Json, s: &Settings) -> Result<TrgbRecord, Problem> {
    json_expect_keys(r, &["ToRGB"])?;
    let f_to_rgb = json_floats(json_field(r, "ToRGB")?, s.float, None, "ToRGB")?;
    Ok(TrgbRecord { to_rgb: f_to_rgb })
}

fn jinc_trgb(o: &Json, s: &Settings) -> Result<Chunk, Problem> {
    json_expect_keys(o, &["id", "records"])?;
    let items = json_list(json_field(o, "records")?, None, "records")?;
    let mut records = Vec::with_capacity(items.len());
    for (k, r) in items.iter().enumerate() {
        records.push(jinr_trgb(r, s).map_err(|p| p.within(&format!("/records/{k}")))?);
    }
    Ok(Chunk::Trgb(TrgbChunk { records }))
}

fn jinr_vert(r: &Json, s: &Settings) -> Result<VertRecord, Problem> {
    json_expect_keys(r, &["tags"])?;
    let f_tags = jin_tags(json_field(r, "tags")?, s)?;
    Ok(VertRecord { tags: f_tags })
}

fn jinc_vert(o: &Json, s: &Settings) -> Result<Chunk, Problem> {
    json_expect_keys(o, &["id", "records"])?;
    let items = json_list(json_field(o, "records")?, None, "records")?;
    let mut records = Vec::with_capacity(items.len());
    for (k, r) in items.iter().enumerate() {
        records.push(jinr_vert(r, s).map_err(|p| p.within(&format!("/records/{k}")))?);
    }
    Ok(Chunk::Vert(VertChunk { records }))
}

fn jinr_edge(r: &Json, s: &Settings) -> Result<EdgeRecord, Problem> {
    json_expect_keys(r, &["points", "tags"])?;
    let f_points: Vec<u32> = json_list(json_field(r, "points")?, Some(2), "points")?
        .iter()
        .map(|x| json_int(x, 0, 4294967295, "points").map(|n| n as u32))
        .collect::<Result<_, _>>()?;
    let f_points: [u32; 2] =
        f_points.try_into().map_err(|v: Vec<u32>| messages::model_size_rule("points", v.len() as u64, 2))?;
    let f_tags = jin_tags(json_field(r, "tags")?, s)?;
    Ok(EdgeRecord { points: f_points, tags: f_tags })
}

fn jinc_edge(o: &Json, s: &Settings) -> Result<Chunk, Problem> {
    json_expect_keys(o, &["id", "records"])?;
    let items = json_list(json_field(o, "records")?, None, "records")?;
    let mut records = Vec::with_capacity(items.len());
    for (k, r) in items.iter().enumerate() {
        records.push(jinr_edge(r, s).map_err(|p| p.within(&format!("/records/{k}")))?);
    }
    Ok(Chunk::Edge(EdgeChunk { records }))
}

fn jinr_spln(r: &Json, s: &Settings) -> Result<SplnRecord, Problem> {
    json_expect_keys(r, &["points", "tags"])?;
    let f_points: SmallArray<u32, 11> = json_list(json_field(r, "points")?, None, "points")?
        .iter()
        .map(|x| json_int(x, 0, 4294967295, "points").map(|n| n as u32))
        .collect::<Result<_, _>>()?;
    let f_tags = jin_tags(json_field(r, "tags")?, s)?;
    Ok(SplnRecord { points: f_points, tags: f_tags })
}

fn jinc_spln(o: &Json, s: &Settings) -> Result<Chunk, Problem> {
    json_expect_keys(o, &["id", "records"])?;
    let items = json_list(json_field(o, "records")?, None, "records")?;
    let mut records = Vec::with_capacity(items.len());
    for (k, r) in items.iter().enumerate() {
        records.push(jinr_spln(r, s).map_err(|p| p.within(&format!("/records/{k}")))?);
    }
    Ok(Chunk::Spln(SplnChunk { records }))
}

fn jinr_prim(r: &Json, s: &Settings) -> Result<PrimRecord, Problem> {
    json_expect_keys(r, &["tags"])?;
    let f_tags = jin_tags(json_field(r, "tags")?, s)?;
    Ok(PrimRecord { tags: f_tags })
}

fn jinc_prim(o: &Json, s: &Settings) -> Result<Chunk, Problem> {
    json_expect_keys(o, &["id", "records"])?;
    let items = json_list(json_field(o, "records")?, None, "records")?;
    let mut records = Vec::with_capacity(items.len());
    for (k, r) in items.iter().enumerate() {
        records.push(jinr_prim(r, s).map_err(|p| p.within(&format!("/records/{k}")))?);
    }
    Ok(Chunk::Prim(PrimChunk { records }))
}

fn jinr_hier(r: &Json, s: &Settings) -> Result<HierRecord, Problem> {
    json_expect_keys(r, &["tags"])?;
    let f_tags = jin_tags(json_field(r, "tags")?, s)?;
    Ok(HierRecord { tags: f_tags })
}

fn jinc_hier(o: &Json, s: &Settings) -> Result<Chunk, Problem> {
    json_expect_keys(o, &["id", "records"])?;
    let items = json_list(json_field(o, "records")?, None, "records")?;
    let mut records = Vec::with_capacity(items.len());
    for (k, r) in items.iter().enumerate() {
        records.push(jinr_hier(r, s).map_err(|p| p.within(&format!("/records/{k}")))?);
    }
    Ok(Chunk::Hier(HierChunk { records }))
}

fn jinr_attr(r: &Json, s: &Settings) -> Result<AttrRecord, Problem> {
    json_expect_keys(r, &["tags"])?;
    let f_tags = jin_tags(json_field(r, "tags")?, s)?;
    Ok(AttrRecord { tags: f_tags })
}

fn jinc_attr(o: &Json, s: &Settings) -> Result<Chunk, Problem> {
    json_expect_keys(o, &["id", "records"])?;
    let items = json_list(json_field(o, "records")?, None, "records")?;
    let mut records = Vec::with_capacity(items.len());
    for (k, r) in items.iter().enumerate() {
        records.push(jinr_attr(r, s).map_err(|p| p.within(&format!("/records/{k}")))?);
    }
    Ok(Chunk::Attr(AttrChunk { records }))
}

fn jinr_txtr(r: &Json, s: &Settings) -> Result<TxtrRecord, Problem> {
    json_expect_keys(r, &["name", "tags"])?;
    let f_name = json_text(json_field(r, "name")?, "name")?;
    let f_tags = jin_tags(json_field(r, "tags")?, s)?;
    Ok(TxtrRecord { name: f_name, tags: f_tags })
}

fn jinc_txtr(o: &Json, s: &Settings) -> Result<Chunk, Problem> {
    json_expect_keys(o, &["id", "records"])?;
    let items = json_list(json_field(o, "records")?, None, "records")?;
    let mut records = Vec::with_capacity(items.len());
    for (k, r) in items.iter().enumerate() {
        records.push(jinr_txtr(r, s).map_err(|p| p.within(&format!("/records/{k}")))?);
    }
    Ok(Chunk::Txtr(TxtrChunk { records }))
}

fn jinc_back(o: &Json, s: &Settings) -> Result<Chunk, Problem> {
    json_expect_keys(o, &["id", "tags"])?;
    let f_tags = jin_tags(json_field(o, "tags")?, s)?;
    Ok(Chunk::Back(BackChunk { tags: f_tags }))
}

fn jinr_obsv(r: &Json, s: &Settings) -> Result<ObsvRecord, Problem> {
    json_expect_keys(r, &["tags"])?;
    let f_tags = jin_tags(json_field(r, "tags")?, s)?;
    Ok(ObsvRecord { tags: f_tags })
}

fn jinc_obsv(o: &Json, s: &Settings) -> Result<Chunk, Problem> {
    json_expect_keys(o, &["id", "records"])?;
    let items = json_list(json_field(o, "records")?, None, "records")?;
    let mut records = Vec::with_capacity(items.len());
    for (k, r) in items.iter().enumerate() {
        records.push(jinr_obsv(r, s).map_err(|p| p.within(&format!("/records/{k}")))?);
    }
    Ok(Chunk::Obsv(ObsvChunk { records }))
}

fn jinr_disp(r: &Json, s: &Settings) -> Result<DispRecord, Problem> {
    json_expect_keys(r, &["tags"])?;
    let f_tags = jin_tags(json_field(r, "tags")?, s)?;
    Ok(DispRecord { tags: f_tags })
}

fn jinc_disp(o: &Json, s: &Settings) -> Result<Chunk, Problem> {
    json_expect_keys(o, &["id", "records"])?;
    let items = json_list(json_field(o, "records")?, None, "records")?;
    let mut records = Vec::with_capacity(items.len());
    for (k, r) in items.iter().enumerate() {
        records.push(jinr_disp(r, s).map_err(|p| p.within(&format!("/records/{k}")))?);
    }
    Ok(Chunk::Disp(DispChunk { records }))
}

fn jin_chunk(item: &Json, s: &Settings) -> Result<Chunk, Problem> {
    let id = match json_get(item, "id") {
        Some(Json::Str(id)) => id,
        _ => return Err(messages::json_chunk_object("")),
    };
    if let Some(raw) = json_get(item, "raw") {
        json_expect_keys(item, &["id", "raw"])?;
        let id: [u8; 4] = id.as_slice().try_into().map_err(|_| messages::json_chunk_id("id"))?;
        let hex = match raw {
            Json::Str(h) if h.len() % 2 == 0 && h.iter().all(|&c| c.is_ascii_digit() || (b'a'..=b'f').contains(&c)) => {
                h
            }
            _ => return Err(messages::json_raw_hex("raw")),
        };
        let digit = |c: u8| if c.is_ascii_digit() { c - b'0' } else { c - b'a' + 10 };
        let data = hex.chunks_exact(2).map(|p| digit(p[0]) * 16 + digit(p[1])).collect();
        return Ok(Chunk::Raw(RawChunk { id, data }));
    }
    match id.as_slice() {
        b"PREF" => jinc_pref(item, s),
        b"MACR" => jinc_macr(item, s),
        b"SBAS" => jinc_sbas(item, s),
        b"TRGB" => jinc_trgb(item, s),
        b"VERT" => jinc_vert(item, s),
        b"EDGE" => jinc_edge(item, s),
        b"SPLN" => jinc_spln(item, s),
        b"PRIM" => jinc_prim(item, s),
        b"HIER" => jinc_hier(item, s),
        b"ATTR" => jinc_attr(item, s),
        b"TXTR" => jinc_txtr(item, s),
        b"BACK" => jinc_back(item, s),
        b"OBSV" => jinc_obsv(item, s),
        b"DISP" => jinc_disp(item, s),
        _ => Err(messages::json_chunk_undefined("", &show_value(id))),
    }
}

/// PREF governs the floats of the whole FORM wherever it stands (R4).
fn json_settings(items: &[Json]) -> Result<Settings, Problem> {
    for (k, item) in items.iter().enumerate() {
        if json_get(item, "id") != Some(&Json::Str(b"PREF".to_vec())) || json_get(item, "raw").is_some() {
            continue;
        }
        let text = match json_get(item, "Prefs") {
            Some(Json::Str(t)) => Latin1(t.clone()),
            _ => Latin1::default(),
        };
        return Settings::from_text(&text)
            .map_err(|(msg, _)| Problem::new("Prefs", msg).within(&format!("/chunks/{k}")));
    }
    Ok(Settings::default())
}

fn parse_document(text: &[u8]) -> Result<Document, Problem> {
    let top = json_parse(text)?;
    json_expect_keys(&top, &["format", "chunks"])?;
    if json_field(&top, "format")? != &Json::Str(FORMAT.as_bytes().to_vec()) {
        return Err(messages::json_format("format", FORMAT));
    }
    let items = json_list(json_field(&top, "chunks")?, None, "chunks")?;
    let s = json_settings(items)?;
    let mut doc = Document::default();
    for (k, item) in items.iter().enumerate() {
        doc.chunks.push(jin_chunk(item, &s).map_err(|p| p.within(&format!("/chunks/{k}")))?);
    }
    Ok(doc)
}

/// Parse OB3D-JSON into a document; `bad-model` errors name the JSON path.
///
/// ```
/// let text = br#"{"format":"OB3D-JSON/1","chunks":[{"id":"ZZZZ","raw":"616263"}]}"#;
/// let doc = ob3d::from_json(text)?;
/// assert_eq!(ob3d::to_json(&doc), "{\"format\":\"OB3D-JSON/1\",\"chunks\":[\n{\"id\":\"ZZZZ\",\"raw\":\"616263\"}\n]}\n");
/// let err = ob3d::from_json(br#"{"format":"OB3D-JSON/1","chunks":[{"id":"ZZZZ","raw":"ABC"}]}"#).unwrap_err();
/// assert_eq!(err.to_string(), "bad-model at /chunks/0/raw: raw is an even number of lower-case hex digits");
/// # Ok::<(), ob3d::Error>(())
/// ```
pub fn from_json(text: &[u8]) -> Result<Document, Error> {
    parse_document(text).map_err(Problem::into_error)
}
