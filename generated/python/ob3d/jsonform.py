# Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
"""OB3D-JSON: the canonical, lossless JSON text of a document (docs/ob3d-json.md).

``to_json`` writes the canonical text: compact JSON, one chunk per line and
one record per line, keys in schema order, floats as the exact tokens of
their variant.  ``from_json`` accepts any JSON with the same content.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Iterator
from typing import Any

from . import _messages as M
from ._runtime import (
    JsonSyntaxError,
    ModelProblem,
    Ob3dError,
    fail_model,
    json_as_bytes,
    json_float,
    json_int,
    json_ints,
    json_list,
    json_loads,
    json_object,
    json_parse,
    json_string,
    json_text,
    json_too_deep,
    pref_settings,
    shown_value,
)
from .codec import DEFAULT_SETTINGS, PrefValueError, Settings, StreamChunk, StreamRecord
from .model import (
    AttrAmbient,
    AttrAreaLight,
    AttrChunk,
    AttrColourSize,
    AttrConeLight,
    AttrDepthCue,
    AttrDiffuse,
    AttrEnvIndexRefract,
    AttrEnvironIllumin,
    AttrFog,
    AttrHighlightColour,
    AttrIllumin,
    AttrIndexRefract,
    AttrLightDirection,
    AttrLightIntensity,
    AttrOpacity,
    AttrPhongHighLight,
    AttrRecord,
    AttrReflect,
    AttrSpecHighLight,
    AttrTransmit,
    BackChunk,
    BackEnviroTexture,
    BackGroundTexture,
    BackSkyTexture,
    Chunk,
    DispChunk,
    DispFrameRate,
    DispRecord,
    DispViewStatus,
    DispWindowParms,
    Document,
    EdgeChunk,
    EdgeRecord,
    HierAxes,
    HierBoundingBox,
    HierChunk,
    HierCustomTypeName,
    HierHierStatus,
    HierLampType,
    HierLocalOrigin,
    HierRecord,
    HierRelXyzAngles,
    HierRelYprAngles,
    HierShear,
    HierSize,
    HierTranslate,
    HierType,
    HierVelocity,
    HierXyzAngles,
    HierYprAngles,
    MacrChunk,
    MacrRecord,
    Ob3dClone,
    Ob3dCycle,
    Ob3dInterpolation,
    Ob3dName,
    Ob3dParent,
    Ob3dRelSurf,
    Ob3dScript,
    Ob3dTexture,
    Ob3dTimeStamp,
    ObsvAperture,
    ObsvChunk,
    ObsvDistance,
    ObsvFieldOfView,
    ObsvFocalLength,
    ObsvObserver,
    ObsvObserverHierarchy,
    ObsvOrientation,
    ObsvRecord,
    ObsvRecordingMedium,
    ObsvSeparation,
    ObsvShutterSpeed,
    ObsvStopNumber,
    ObsvTarget,
    ObsvTargetHierarchy,
    ObsvTilt,
    PrefChunk,
    PrimChunk,
    PrimContours,
    PrimEllipsoid,
    PrimHyperboloid,
    PrimNurbKnots,
    PrimNurbOrder,
    PrimNurbWeights,
    PrimPoints,
    PrimPolySmoothing,
    PrimPrism,
    PrimRecord,
    PrimRectangularSolid,
    PrimRiCone,
    PrimRiCylinder,
    PrimRiDisk,
    PrimRiParaboloid,
    PrimRiSphere,
    PrimRiTorus,
    PrimSemiInfiniteSpace,
    PrimSurfaceRevolution,
    PrimSurfBasis,
    PrimTextureSpace,
    RawChunk,
    SbasChunk,
    SbasRecord,
    SplnBasis,
    SplnChunk,
    SplnNurbKnots,
    SplnNurbOrder,
    SplnNurbWeights,
    SplnRecord,
    SplnTrimSurf,
    Tag,
    TrgbChunk,
    TrgbRecord,
    TxtrBitMap,
    TxtrBoundingBox,
    TxtrBrick,
    TxtrBumpMap,
    TxtrCenter,
    TxtrChecker,
    TxtrChunk,
    TxtrDefault,
    TxtrGradient,
    TxtrRecord,
    TxtrRenderType,
    TxtrSpace,
    TxtrWave,
    TxtrWood,
    VertChunk,
    VertPosition,
    VertRecord,
    VertVelocity,
)
from .schema import (
    DispViewStatusFlags,
    HierLampTypeEnum,
    HierStatusFlags,
    HierTypeEnum,
    Ob3dInterpolationFlags,
    PrimPolySmoothingEnum,
    PrimRevolutionAxisEnum,
    SbasBasisNumberEnum,
    TxtrRenderTypeFlags,
)

FORMAT = "OB3D-JSON/1"

# ---------------------------------------------------------------- writing


def _j_ob3d_name(t: Ob3dName) -> str:
    return ('{"tag":"OB3D_Name"'
            + ',"name":' + json_string(t.name)
            + "}")


def _j_ob3d_parent(t: Ob3dParent) -> str:
    return ('{"tag":"OB3D_Parent"'
            + ',"parent":' + str(t.parent)
            + "}")


def _j_ob3d_clone(t: Ob3dClone) -> str:
    return ('{"tag":"OB3D_Clone"'
            + ',"clone":' + str(t.clone)
            + "}")


def _j_ob3d_rel_surf(t: Ob3dRelSurf) -> str:
    return ('{"tag":"OB3D_RelSurf"'
            + ',"relsurf":' + str(t.relsurf)
            + "}")


def _j_ob3d_time_stamp(t: Ob3dTimeStamp) -> str:
    return ('{"tag":"OB3D_TimeStamp"'
            + ',"timestamp":' + json_float(t.timestamp)
            + "}")


def _j_ob3d_cycle(t: Ob3dCycle) -> str:
    return ('{"tag":"OB3D_Cycle"'
            + ',"start":' + json_float(t.start)
            + ',"length":' + json_float(t.length)
            + "}")


def _j_ob3d_interpolation(t: Ob3dInterpolation) -> str:
    return ('{"tag":"OB3D_Interpolation"'
            + ',"status":' + str(int(t.status))
            + "}")


def _j_ob3d_texture(t: Ob3dTexture) -> str:
    return ('{"tag":"OB3D_Texture"'
            + ',"texture":' + str(t.texture)
            + "}")


def _j_ob3d_script(t: Ob3dScript) -> str:
    return ('{"tag":"OB3D_Script"'
            + ',"name":' + json_string(t.name)
            + "}")


def _j_vert_position(t: VertPosition) -> str:
    return ('{"tag":"VERT_Position"'
            + ',"position":' + "[" + ",".join([json_float(x) for x in t.position]) + "]"
            + "}")


def _j_vert_velocity(t: VertVelocity) -> str:
    return ('{"tag":"VERT_Velocity"'
            + ',"velocity":' + "[" + ",".join([json_float(x) for x in t.velocity]) + "]"
            + "}")


def _j_spln_basis(t: SplnBasis) -> str:
    return ('{"tag":"SPLN_Basis"'
            + ',"basisnum":' + str(int(t.basisnum))
            + "}")


def _j_spln_nurb_order(t: SplnNurbOrder) -> str:
    return ('{"tag":"SPLN_NURB_Order"'
            + ',"order":' + str(t.order)
            + "}")


def _j_spln_trim_surf(t: SplnTrimSurf) -> str:
    return ('{"tag":"SPLN_TrimSurf"'
            + ',"trimsurf":' + str(t.trimsurf)
            + "}")


def _j_spln_nurb_knots(t: SplnNurbKnots) -> str:
    return ('{"tag":"SPLN_NURBKnots"'
            + ',"knots":' + "[" + ",".join([json_float(x) for x in t.knots]) + "]"
            + "}")


def _j_spln_nurb_weights(t: SplnNurbWeights) -> str:
    return ('{"tag":"SPLN_NURBWeights"'
            + ',"weights":' + "[" + ",".join([json_float(x) for x in t.weights]) + "]"
            + "}")


def _j_prim_points(t: PrimPoints) -> str:
    return ('{"tag":"PRIM_Points"'
            + ',"points":' + "[" + ",".join(map(str, t.points)) + "]"
            + "}")


def _j_prim_poly_smoothing(t: PrimPolySmoothing) -> str:
    return ('{"tag":"PRIM_PolySmoothing"'
            + ',"smoothing":' + str(int(t.smoothing))
            + "}")


def _j_prim_surf_basis(t: PrimSurfBasis) -> str:
    return ('{"tag":"PRIM_SurfBasis"'
            + ',"ubasis":' + str(int(t.ubasis))
            + ',"vbasis":' + str(int(t.vbasis))
            + "}")


def _j_prim_nurb_order(t: PrimNurbOrder) -> str:
    return ('{"tag":"PRIM_NURBOrder"'
            + ',"uorder":' + str(t.uorder)
            + ',"vorder":' + str(t.vorder)
            + "}")


def _j_prim_contours(t: PrimContours) -> str:
    return ('{"tag":"PRIM_Contours"'
            + ',"ucon":' + str(t.ucon)
            + ',"vcon":' + str(t.vcon)
            + "}")


def _j_prim_nurb_knots(t: PrimNurbKnots) -> str:
    return ('{"tag":"PRIM_NURBKnots"'
            + ',"uknots":' + "[" + ",".join([json_float(x) for x in t.uknots]) + "]"
            + ',"vknots":' + "[" + ",".join([json_float(x) for x in t.vknots]) + "]"
            + "}")


def _j_prim_nurb_weights(t: PrimNurbWeights) -> str:
    return ('{"tag":"PRIM_NURBWeights"'
            + ',"weights":' + "[" + ",".join([json_float(x) for x in t.weights]) + "]"
            + "}")


def _j_prim_texture_space(t: PrimTextureSpace) -> str:
    return ('{"tag":"PRIM_TextureSpace"'
            + ',"umin":' + json_float(t.umin)
            + ',"vmin":' + json_float(t.vmin)
            + ',"umax":' + json_float(t.umax)
            + ',"vmax":' + json_float(t.vmax)
            + "}")


def _j_prim_rectangular_solid(t: PrimRectangularSolid) -> str:
    return '{"tag":"PRIM_RectangularSolid"}'


def _j_prim_ellipsoid(t: PrimEllipsoid) -> str:
    return '{"tag":"PRIM_Ellipsoid"}'


def _j_prim_prism(t: PrimPrism) -> str:
    return ('{"tag":"PRIM_Prism"'
            + ',"hierindex":' + str(t.hierindex)
            + "}")


def _j_prim_surface_revolution(t: PrimSurfaceRevolution) -> str:
    return ('{"tag":"PRIM_SurfaceRevolution"'
            + ',"axis":' + str(int(t.axis))
            + ',"anglerev":' + json_float(t.anglerev)
            + "}")


def _j_prim_semi_infinite_space(t: PrimSemiInfiniteSpace) -> str:
    return ('{"tag":"PRIM_SemiInfiniteSpace"'
            + ',"vec1":' + "[" + ",".join([json_float(x) for x in t.vec_1]) + "]"
            + ',"vec2":' + "[" + ",".join([json_float(x) for x in t.vec_2]) + "]"
            + "}")


def _j_prim_ri_sphere(t: PrimRiSphere) -> str:
    return ('{"tag":"PRIM_RiSphere"'
            + ',"radius":' + json_float(t.radius)
            + ',"zmin":' + json_float(t.zmin)
            + ',"zmax":' + json_float(t.zmax)
            + ',"thetamax":' + json_float(t.thetamax)
            + "}")


def _j_prim_ri_cone(t: PrimRiCone) -> str:
    return ('{"tag":"PRIM_RiCone"'
            + ',"radius":' + json_float(t.radius)
            + ',"height":' + json_float(t.height)
            + ',"thetamax":' + json_float(t.thetamax)
            + "}")


def _j_prim_ri_disk(t: PrimRiDisk) -> str:
    return ('{"tag":"PRIM_RiDisk"'
            + ',"radius":' + json_float(t.radius)
            + ',"height":' + json_float(t.height)
            + ',"thetamax":' + json_float(t.thetamax)
            + "}")


def _j_prim_ri_cylinder(t: PrimRiCylinder) -> str:
    return ('{"tag":"PRIM_RiCylinder"'
            + ',"radius":' + json_float(t.radius)
            + ',"zmin":' + json_float(t.zmin)
            + ',"zmax":' + json_float(t.zmax)
            + ',"thetamax":' + json_float(t.thetamax)
            + "}")


def _j_prim_hyperboloid(t: PrimHyperboloid) -> str:
    return ('{"tag":"PRIM_Hyperboloid"'
            + ',"point1":' + "[" + ",".join([json_float(x) for x in t.point_1]) + "]"
            + ',"point2":' + "[" + ",".join([json_float(x) for x in t.point_2]) + "]"
            + ',"thetamax":' + json_float(t.thetamax)
            + "}")


def _j_prim_ri_paraboloid(t: PrimRiParaboloid) -> str:
    return ('{"tag":"PRIM_RiParaboloid"'
            + ',"radiusmax":' + json_float(t.radiusmax)
            + ',"zmin":' + json_float(t.zmin)
            + ',"zmax":' + json_float(t.zmax)
            + ',"thetamax":' + json_float(t.thetamax)
            + "}")


def _j_prim_ri_torus(t: PrimRiTorus) -> str:
    return ('{"tag":"PRIM_RiTorus"'
            + ',"majorrad":' + json_float(t.majorrad)
            + ',"minorrad":' + json_float(t.minorrad)
            + ',"phimin":' + json_float(t.phimin)
            + ',"phimax":' + json_float(t.phimax)
            + ',"thetamax":' + json_float(t.thetamax)
            + "}")


def _j_hier_type(t: HierType) -> str:
    return ('{"tag":"HIER_Type"'
            + ',"type":' + str(int(t.type))
            + "}")


def _j_hier_custom_type_name(t: HierCustomTypeName) -> str:
    return ('{"tag":"HIER_CustomTypeName"'
            + ',"name":' + json_string(t.name)
            + "}")


def _j_hier_hier_status(t: HierHierStatus) -> str:
    return ('{"tag":"HIER_HierStatus"'
            + ',"status":' + str(int(t.status))
            + "}")


def _j_hier_bounding_box(t: HierBoundingBox) -> str:
    return ('{"tag":"HIER_BoundingBox"'
            + ',"low":' + "[" + ",".join([json_float(x) for x in t.low]) + "]"
            + ',"high":' + "[" + ",".join([json_float(x) for x in t.high]) + "]"
            + "}")


def _j_hier_lamp_type(t: HierLampType) -> str:
    return ('{"tag":"HIER_LampType"'
            + ',"lamptype":' + str(int(t.lamptype))
            + "}")


def _j_hier_size(t: HierSize) -> str:
    return ('{"tag":"HIER_Size"'
            + ',"size":' + "[" + ",".join([json_float(x) for x in t.size]) + "]"
            + "}")


def _j_hier_shear(t: HierShear) -> str:
    return ('{"tag":"HIER_Shear"'
            + ',"shear":' + "[" + ",".join([json_float(x) for x in t.shear]) + "]"
            + "}")


def _j_hier_local_origin(t: HierLocalOrigin) -> str:
    return ('{"tag":"HIER_LocalOrigin"'
            + ',"locorig":' + "[" + ",".join([json_float(x) for x in t.locorig]) + "]"
            + "}")


def _j_hier_velocity(t: HierVelocity) -> str:
    return ('{"tag":"HIER_Velocity"'
            + ',"velocity":' + "[" + ",".join([json_float(x) for x in t.velocity]) + "]"
            + "}")


def _j_hier_axes(t: HierAxes) -> str:
    return ('{"tag":"HIER_Axes"'
            + ',"axes":' + "[" + ",".join([json_float(x) for x in t.axes]) + "]"
            + "}")


def _j_hier_ypr_angles(t: HierYprAngles) -> str:
    return ('{"tag":"HIER_YPRAngles"'
            + ',"yprang":' + "[" + ",".join([json_float(x) for x in t.yprang]) + "]"
            + "}")


def _j_hier_xyz_angles(t: HierXyzAngles) -> str:
    return ('{"tag":"HIER_XYZAngles"'
            + ',"xyzang":' + "[" + ",".join([json_float(x) for x in t.xyzang]) + "]"
            + "}")


def _j_hier_translate(t: HierTranslate) -> str:
    return ('{"tag":"HIER_Translate"'
            + ',"trans":' + "[" + ",".join([json_float(x) for x in t.trans]) + "]"
            + "}")


def _j_hier_rel_ypr_angles(t: HierRelYprAngles) -> str:
    return ('{"tag":"HIER_RelYPRAngles"'
            + ',"yprang":' + "[" + ",".join([json_float(x) for x in t.yprang]) + "]"
            + "}")


def _j_hier_rel_xyz_angles(t: HierRelXyzAngles) -> str:
    return ('{"tag":"HIER_RelXYZAngles"'
            + ',"xyzang":' + "[" + ",".join([json_float(x) for x in t.xyzang]) + "]"
            + "}")


def _j_obsv_observer_hierarchy(t: ObsvObserverHierarchy) -> str:
    return ('{"tag":"OBSV_ObserverHierarchy"'
            + ',"index":' + str(t.index)
            + "}")


def _j_obsv_target_hierarchy(t: ObsvTargetHierarchy) -> str:
    return ('{"tag":"OBSV_TargetHierarchy"'
            + ',"index":' + str(t.index)
            + "}")


def _j_obsv_observer(t: ObsvObserver) -> str:
    return ('{"tag":"OBSV_Observer"'
            + ',"Observer":' + "[" + ",".join([json_float(x) for x in t.observer]) + "]"
            + "}")


def _j_obsv_target(t: ObsvTarget) -> str:
    return ('{"tag":"OBSV_Target"'
            + ',"Target":' + "[" + ",".join([json_float(x) for x in t.target]) + "]"
            + "}")


def _j_obsv_distance(t: ObsvDistance) -> str:
    return ('{"tag":"OBSV_Distance"'
            + ',"Distance":' + "[" + ",".join([json_float(x) for x in t.distance]) + "]"
            + "}")


def _j_obsv_orientation(t: ObsvOrientation) -> str:
    return ('{"tag":"OBSV_Orientation"'
            + ',"yprang":' + "[" + ",".join([json_float(x) for x in t.yprang]) + "]"
            + "}")


def _j_obsv_tilt(t: ObsvTilt) -> str:
    return ('{"tag":"OBSV_Tilt"'
            + ',"tilt":' + json_float(t.tilt)
            + "}")


def _j_obsv_field_of_view(t: ObsvFieldOfView) -> str:
    return ('{"tag":"OBSV_FieldofView"'
            + ',"fieldofview":' + json_float(t.fieldofview)
            + "}")


def _j_obsv_recording_medium(t: ObsvRecordingMedium) -> str:
    return ('{"tag":"OBSV_RecordingMedium"'
            + ',"recwidth":' + json_float(t.recwidth)
            + ',"recheight":' + json_float(t.recheight)
            + "}")


def _j_obsv_focal_length(t: ObsvFocalLength) -> str:
    return ('{"tag":"OBSV_FocalLength"'
            + ',"FocalLength":' + json_float(t.focal_length)
            + "}")


def _j_obsv_aperture(t: ObsvAperture) -> str:
    return ('{"tag":"OBSV_Aperture"'
            + ',"aperture":' + json_float(t.aperture)
            + "}")


def _j_obsv_stop_number(t: ObsvStopNumber) -> str:
    return ('{"tag":"OBSV_StopNumber"'
            + ',"stopnum":' + json_float(t.stopnum)
            + "}")


def _j_obsv_shutter_speed(t: ObsvShutterSpeed) -> str:
    return ('{"tag":"OBSV_ShutterSpeed"'
            + ',"shutspeed":' + json_float(t.shutspeed)
            + "}")


def _j_obsv_separation(t: ObsvSeparation) -> str:
    return ('{"tag":"OBSV_Separation"'
            + ',"separation":' + json_float(t.separation)
            + "}")


def _j_disp_window_parms(t: DispWindowParms) -> str:
    return ('{"tag":"DISP_WindowParms"'
            + ',"left":' + str(t.left)
            + ',"top":' + str(t.top)
            + ',"width":' + str(t.width)
            + ',"height":' + str(t.height)
            + "}")


def _j_disp_view_status(t: DispViewStatus) -> str:
    return ('{"tag":"DISP_ViewStatus"'
            + ',"viewstatus":' + str(int(t.viewstatus))
            + "}")


def _j_disp_frame_rate(t: DispFrameRate) -> str:
    return ('{"tag":"DISP_FrameRate"'
            + ',"framerate":' + json_float(t.framerate)
            + "}")


def _j_back_ground_texture(t: BackGroundTexture) -> str:
    return ('{"tag":"BACK_GroundTexture"'
            + ',"texindex":' + str(t.texindex)
            + "}")


def _j_back_sky_texture(t: BackSkyTexture) -> str:
    return ('{"tag":"BACK_SkyTexture"'
            + ',"texindex":' + str(t.texindex)
            + "}")


def _j_back_enviro_texture(t: BackEnviroTexture) -> str:
    return ('{"tag":"BACK_EnviroTexture"'
            + ',"texindex":' + str(t.texindex)
            + "}")


def _j_attr_colour_size(t: AttrColourSize) -> str:
    return ('{"tag":"ATTR_ColourSize"'
            + ',"cols":' + str(t.cols)
            + "}")


def _j_attr_diffuse(t: AttrDiffuse) -> str:
    return ('{"tag":"ATTR_Diffuse"'
            + ',"diffuse":' + "[" + ",".join([json_float(x) for x in t.diffuse]) + "]"
            + "}")


def _j_attr_reflect(t: AttrReflect) -> str:
    return ('{"tag":"ATTR_Reflect"'
            + ',"reflect":' + "[" + ",".join([json_float(x) for x in t.reflect]) + "]"
            + "}")


def _j_attr_transmit(t: AttrTransmit) -> str:
    return ('{"tag":"ATTR_Transmit"'
            + ',"transmit":' + "[" + ",".join([json_float(x) for x in t.transmit]) + "]"
            + "}")


def _j_attr_ambient(t: AttrAmbient) -> str:
    return ('{"tag":"ATTR_Ambient"'
            + ',"ambient":' + "[" + ",".join([json_float(x) for x in t.ambient]) + "]"
            + "}")


def _j_attr_illumin(t: AttrIllumin) -> str:
    return ('{"tag":"ATTR_Illumin"'
            + ',"illumin":' + "[" + ",".join([json_float(x) for x in t.illumin]) + "]"
            + "}")


def _j_attr_opacity(t: AttrOpacity) -> str:
    return ('{"tag":"ATTR_Opacity"'
            + ',"opacity":' + json_float(t.opacity)
            + "}")


def _j_attr_index_refract(t: AttrIndexRefract) -> str:
    return ('{"tag":"ATTR_IndexRefract"'
            + ',"indexref":' + "[" + ",".join([json_float(x) for x in t.indexref]) + "]"
            + "}")


def _j_attr_spec_high_light(t: AttrSpecHighLight) -> str:
    return ('{"tag":"ATTR_SpecHighLight"'
            + ',"specularpercent":' + json_float(t.specularpercent)
            + ',"roughness":' + json_float(t.roughness)
            + "}")


def _j_attr_phong_high_light(t: AttrPhongHighLight) -> str:
    return ('{"tag":"ATTR_PhongHighLight"'
            + ',"phongpercent":' + json_float(t.phongpercent)
            + ',"phongsize":' + json_float(t.phongsize)
            + "}")


def _j_attr_highlight_colour(t: AttrHighlightColour) -> str:
    return ('{"tag":"ATTR_HighlightColour"'
            + ',"highlight":' + "[" + ",".join([json_float(x) for x in t.highlight]) + "]"
            + "}")


def _j_attr_light_intensity(t: AttrLightIntensity) -> str:
    return ('{"tag":"ATTR_LightIntensity"'
            + ',"intensity":' + json_float(t.intensity)
            + "}")


def _j_attr_light_direction(t: AttrLightDirection) -> str:
    return ('{"tag":"ATTR_LightDirection"'
            + ',"dir":' + "[" + ",".join([json_float(x) for x in t.dir]) + "]"
            + "}")


def _j_attr_cone_light(t: AttrConeLight) -> str:
    return ('{"tag":"ATTR_ConeLight"'
            + ',"coneangle":' + json_float(t.coneangle)
            + ',"conedeltaangle":' + json_float(t.conedeltaangle)
            + ',"beamdistrib":' + json_float(t.beamdistrib)
            + "}")


def _j_attr_area_light(t: AttrAreaLight) -> str:
    return ('{"tag":"ATTR_AreaLight"'
            + ',"width":' + str(t.width)
            + ',"height":' + str(t.height)
            + "}")


def _j_attr_fog(t: AttrFog) -> str:
    return ('{"tag":"ATTR_Fog"'
            + ',"col":' + "[" + ",".join([json_float(x) for x in t.col]) + "]"
            + ',"mindist":' + json_float(t.mindist)
            + "}")


def _j_attr_depth_cue(t: AttrDepthCue) -> str:
    return ('{"tag":"ATTR_DepthCue"'
            + ',"col":' + "[" + ",".join([json_float(x) for x in t.col]) + "]"
            + ',"mindist":' + json_float(t.mindist)
            + ',"maxdist":' + json_float(t.maxdist)
            + "}")


def _j_attr_environ_illumin(t: AttrEnvironIllumin) -> str:
    return ('{"tag":"ATTR_EnvironIllumin"'
            + ',"illum":' + "[" + ",".join([json_float(x) for x in t.illum]) + "]"
            + "}")


def _j_attr_env_index_refract(t: AttrEnvIndexRefract) -> str:
    return ('{"tag":"ATTR_EnvIndexRefract"'
            + ',"index":' + json_float(t.index)
            + "}")


def _j_txtr_default(t: TxtrDefault) -> str:
    return ('{"tag":"TXTR_Default"'
            + ',"attindex":' + str(t.attindex)
            + "}")


def _j_txtr_render_type(t: TxtrRenderType) -> str:
    return ('{"tag":"TXTR_RenderType"'
            + ',"rendertype":' + str(int(t.rendertype))
            + "}")


def _j_txtr_space(t: TxtrSpace) -> str:
    return ('{"tag":"TXTR_Space"'
            + ',"size":' + str(t.size)
            + "}")


def _j_txtr_bounding_box(t: TxtrBoundingBox) -> str:
    return ('{"tag":"TXTR_BoundingBox"'
            + ',"low":' + "[" + ",".join([json_float(x) for x in t.low]) + "]"
            + ',"high":' + "[" + ",".join([json_float(x) for x in t.high]) + "]"
            + "}")


def _j_txtr_center(t: TxtrCenter) -> str:
    return ('{"tag":"TXTR_Center"'
            + ',"cen":' + "[" + ",".join([json_float(x) for x in t.cen]) + "]"
            + "}")


def _j_txtr_bit_map(t: TxtrBitMap) -> str:
    return ('{"tag":"TXTR_BitMap"'
            + ',"name":' + json_string(t.name)
            + ',"channel":' + str(t.channel)
            + "}")


def _j_txtr_checker(t: TxtrChecker) -> str:
    return ('{"tag":"TXTR_Checker"'
            + ',"scale":' + "[" + ",".join([json_float(x) for x in t.scale]) + "]"
            + ',"att":' + "[" + ",".join(map(str, t.att)) + "]"
            + "}")


def _j_txtr_gradient(t: TxtrGradient) -> str:
    return ('{"tag":"TXTR_Gradient"'
            + ',"att":' + "[" + ",".join(map(str, t.att)) + "]"
            + "}")


def _j_txtr_brick(t: TxtrBrick) -> str:
    return ('{"tag":"TXTR_Brick"'
            + ',"mortscale":' + json_float(t.mortscale)
            + ',"scale":' + "[" + ",".join([json_float(x) for x in t.scale]) + "]"
            + ',"attindex":' + "[" + ",".join(map(str, t.attindex)) + "]"
            + "}")


def _j_txtr_wood(t: TxtrWood) -> str:
    return ('{"tag":"TXTR_Wood"'
            + ',"ringscale":' + json_float(t.ringscale)
            + ',"lightcolour":' + str(t.lightcolour)
            + ',"darkcolour":' + str(t.darkcolour)
            + "}")


def _j_txtr_wave(t: TxtrWave) -> str:
    return ('{"tag":"TXTR_Wave"'
            + ',"displacement":' + str(t.displacement)
            + ',"phase":' + json_float(t.phase)
            + ',"amplitude":' + json_float(t.amplitude)
            + ',"wavelength":' + json_float(t.wavelength)
            + ',"damping":' + json_float(t.damping)
            + "}")


def _j_txtr_bump_map(t: TxtrBumpMap) -> str:
    return ('{"tag":"TXTR_BumpMap"'
            + ',"minheight":' + json_float(t.minheight)
            + ',"maxheight":' + json_float(t.maxheight)
            + "}")


_TAG_JSON: dict[type, Callable[[Any], str]] = {
    Ob3dName: _j_ob3d_name,
    Ob3dParent: _j_ob3d_parent,
    Ob3dClone: _j_ob3d_clone,
    Ob3dRelSurf: _j_ob3d_rel_surf,
    Ob3dTimeStamp: _j_ob3d_time_stamp,
    Ob3dCycle: _j_ob3d_cycle,
    Ob3dInterpolation: _j_ob3d_interpolation,
    Ob3dTexture: _j_ob3d_texture,
    Ob3dScript: _j_ob3d_script,
    VertPosition: _j_vert_position,
    VertVelocity: _j_vert_velocity,
    SplnBasis: _j_spln_basis,
    SplnNurbOrder: _j_spln_nurb_order,
    SplnTrimSurf: _j_spln_trim_surf,
    SplnNurbKnots: _j_spln_nurb_knots,
    SplnNurbWeights: _j_spln_nurb_weights,
    PrimPoints: _j_prim_points,
    PrimPolySmoothing: _j_prim_poly_smoothing,
    PrimSurfBasis: _j_prim_surf_basis,
    PrimNurbOrder: _j_prim_nurb_order,
    PrimContours: _j_prim_contours,
    PrimNurbKnots: _j_prim_nurb_knots,
    PrimNurbWeights: _j_prim_nurb_weights,
    PrimTextureSpace: _j_prim_texture_space,
    PrimRectangularSolid: _j_prim_rectangular_solid,
    PrimEllipsoid: _j_prim_ellipsoid,
    PrimPrism: _j_prim_prism,
    PrimSurfaceRevolution: _j_prim_surface_revolution,
    PrimSemiInfiniteSpace: _j_prim_semi_infinite_space,
    PrimRiSphere: _j_prim_ri_sphere,
    PrimRiCone: _j_prim_ri_cone,
    PrimRiDisk: _j_prim_ri_disk,
    PrimRiCylinder: _j_prim_ri_cylinder,
    PrimHyperboloid: _j_prim_hyperboloid,
    PrimRiParaboloid: _j_prim_ri_paraboloid,
    PrimRiTorus: _j_prim_ri_torus,
    HierType: _j_hier_type,
    HierCustomTypeName: _j_hier_custom_type_name,
    HierHierStatus: _j_hier_hier_status,
    HierBoundingBox: _j_hier_bounding_box,
    HierLampType: _j_hier_lamp_type,
    HierSize: _j_hier_size,
    HierShear: _j_hier_shear,
    HierLocalOrigin: _j_hier_local_origin,
    HierVelocity: _j_hier_velocity,
    HierAxes: _j_hier_axes,
    HierYprAngles: _j_hier_ypr_angles,
    HierXyzAngles: _j_hier_xyz_angles,
    HierTranslate: _j_hier_translate,
    HierRelYprAngles: _j_hier_rel_ypr_angles,
    HierRelXyzAngles: _j_hier_rel_xyz_angles,
    ObsvObserverHierarchy: _j_obsv_observer_hierarchy,
    ObsvTargetHierarchy: _j_obsv_target_hierarchy,
    ObsvObserver: _j_obsv_observer,
    ObsvTarget: _j_obsv_target,
    ObsvDistance: _j_obsv_distance,
    ObsvOrientation: _j_obsv_orientation,
    ObsvTilt: _j_obsv_tilt,
    ObsvFieldOfView: _j_obsv_field_of_view,
    ObsvRecordingMedium: _j_obsv_recording_medium,
    ObsvFocalLength: _j_obsv_focal_length,
    ObsvAperture: _j_obsv_aperture,
    ObsvStopNumber: _j_obsv_stop_number,
    ObsvShutterSpeed: _j_obsv_shutter_speed,
    ObsvSeparation: _j_obsv_separation,
    DispWindowParms: _j_disp_window_parms,
    DispViewStatus: _j_disp_view_status,
    DispFrameRate: _j_disp_frame_rate,
    BackGroundTexture: _j_back_ground_texture,
    BackSkyTexture: _j_back_sky_texture,
    BackEnviroTexture: _j_back_enviro_texture,
    AttrColourSize: _j_attr_colour_size,
    AttrDiffuse: _j_attr_diffuse,
    AttrReflect: _j_attr_reflect,
    AttrTransmit: _j_attr_transmit,
    AttrAmbient: _j_attr_ambient,
    AttrIllumin: _j_attr_illumin,
    AttrOpacity: _j_attr_opacity,
    AttrIndexRefract: _j_attr_index_refract,
    AttrSpecHighLight: _j_attr_spec_high_light,
    AttrPhongHighLight: _j_attr_phong_high_light,
    AttrHighlightColour: _j_attr_highlight_colour,
    AttrLightIntensity: _j_attr_light_intensity,
    AttrLightDirection: _j_attr_light_direction,
    AttrConeLight: _j_attr_cone_light,
    AttrAreaLight: _j_attr_area_light,
    AttrFog: _j_attr_fog,
    AttrDepthCue: _j_attr_depth_cue,
    AttrEnvironIllumin: _j_attr_environ_illumin,
    AttrEnvIndexRefract: _j_attr_env_index_refract,
    TxtrDefault: _j_txtr_default,
    TxtrRenderType: _j_txtr_render_type,
    TxtrSpace: _j_txtr_space,
    TxtrBoundingBox: _j_txtr_bounding_box,
    TxtrCenter: _j_txtr_center,
    TxtrBitMap: _j_txtr_bit_map,
    TxtrChecker: _j_txtr_checker,
    TxtrGradient: _j_txtr_gradient,
    TxtrBrick: _j_txtr_brick,
    TxtrWood: _j_txtr_wood,
    TxtrWave: _j_txtr_wave,
    TxtrBumpMap: _j_txtr_bump_map,
}


def _j_tags(tags: list[Tag]) -> str:
    return "[" + ",".join([_TAG_JSON[type(t)](t) for t in tags]) + "]"


def _j_records(records: list[str]) -> str:
    return "[\n" + ",\n".join(records) + "\n]" if records else "[]"


def _j_pref(c: PrefChunk) -> str:
    return ('{"id":"PREF"'
            + ',"Prefs":' + json_string(c.prefs)
            + "}")


def _jr_macr(t: MacrRecord) -> str:
    return ("{"
            + '"name":' + json_string(t.name)
            + ',"Macro":' + json_string(t.macro)
            + "}")


def _j_macr(c: MacrChunk) -> str:
    return '{"id":"MACR","records":' + _j_records([_jr_macr(t) for t in c.records]) + "}"


def _jr_sbas(t: SbasRecord) -> str:
    return ("{"
            + '"basisnum":' + str(int(t.basisnum))
            + ',"step":' + str(t.step)
            + ',"Basis":' + "[" + ",".join([json_float(x) for x in t.basis]) + "]"
            + "}")


def _j_sbas(c: SbasChunk) -> str:
    return '{"id":"SBAS","records":' + _j_records([_jr_sbas(t) for t in c.records]) + "}"


def _jr_trgb(t: TrgbRecord) -> str:
    return ("{"
            + '"ToRGB":' + "[" + ",".join([json_float(x) for x in t.to_rgb]) + "]"
            + "}")


def _j_trgb(c: TrgbChunk) -> str:
    return '{"id":"TRGB","records":' + _j_records([_jr_trgb(t) for t in c.records]) + "}"


def _jr_vert(t: VertRecord) -> str:
    return ("{"
            + '"tags":' + _j_tags(t.tags)
            + "}")


def _j_vert(c: VertChunk) -> str:
    return '{"id":"VERT","records":' + _j_records([_jr_vert(t) for t in c.records]) + "}"


def _jr_edge(t: EdgeRecord) -> str:
    return ("{"
            + '"points":' + "[" + ",".join(map(str, t.points)) + "]"
            + ',"tags":' + _j_tags(t.tags)
            + "}")


def _j_edge(c: EdgeChunk) -> str:
    return '{"id":"EDGE","records":' + _j_records([_jr_edge(t) for t in c.records]) + "}"


def _jr_spln(t: SplnRecord) -> str:
    return ("{"
            + '"points":' + "[" + ",".join(map(str, t.points)) + "]"
            + ',"tags":' + _j_tags(t.tags)
            + "}")


def _j_spln(c: SplnChunk) -> str:
    return '{"id":"SPLN","records":' + _j_records([_jr_spln(t) for t in c.records]) + "}"


def _jr_prim(t: PrimRecord) -> str:
    return ("{"
            + '"tags":' + _j_tags(t.tags)
            + "}")


def _j_prim(c: PrimChunk) -> str:
    return '{"id":"PRIM","records":' + _j_records([_jr_prim(t) for t in c.records]) + "}"


def _jr_hier(t: HierRecord) -> str:
    return ("{"
            + '"tags":' + _j_tags(t.tags)
            + "}")


def _j_hier(c: HierChunk) -> str:
    return '{"id":"HIER","records":' + _j_records([_jr_hier(t) for t in c.records]) + "}"


def _jr_attr(t: AttrRecord) -> str:
    return ("{"
            + '"tags":' + _j_tags(t.tags)
            + "}")


def _j_attr(c: AttrChunk) -> str:
    return '{"id":"ATTR","records":' + _j_records([_jr_attr(t) for t in c.records]) + "}"


def _jr_txtr(t: TxtrRecord) -> str:
    return ("{"
            + '"name":' + json_string(t.name)
            + ',"tags":' + _j_tags(t.tags)
            + "}")


def _j_txtr(c: TxtrChunk) -> str:
    return '{"id":"TXTR","records":' + _j_records([_jr_txtr(t) for t in c.records]) + "}"


def _j_back(c: BackChunk) -> str:
    return ('{"id":"BACK"'
            + ',"tags":' + _j_tags(c.tags)
            + "}")


def _jr_obsv(t: ObsvRecord) -> str:
    return ("{"
            + '"tags":' + _j_tags(t.tags)
            + "}")


def _j_obsv(c: ObsvChunk) -> str:
    return '{"id":"OBSV","records":' + _j_records([_jr_obsv(t) for t in c.records]) + "}"


def _jr_disp(t: DispRecord) -> str:
    return ("{"
            + '"tags":' + _j_tags(t.tags)
            + "}")


def _j_disp(c: DispChunk) -> str:
    return '{"id":"DISP","records":' + _j_records([_jr_disp(t) for t in c.records]) + "}"


_CHUNK_JSON: dict[type, Callable[[Any], str]] = {
    PrefChunk: _j_pref,
    MacrChunk: _j_macr,
    SbasChunk: _j_sbas,
    TrgbChunk: _j_trgb,
    VertChunk: _j_vert,
    EdgeChunk: _j_edge,
    SplnChunk: _j_spln,
    PrimChunk: _j_prim,
    HierChunk: _j_hier,
    AttrChunk: _j_attr,
    TxtrChunk: _j_txtr,
    BackChunk: _j_back,
    ObsvChunk: _j_obsv,
    DispChunk: _j_disp,
}

_RECORD_JSON: dict[type, Callable[[Any], str]] = {
    MacrRecord: _jr_macr,
    SbasRecord: _jr_sbas,
    TrgbRecord: _jr_trgb,
    VertRecord: _jr_vert,
    EdgeRecord: _jr_edge,
    SplnRecord: _jr_spln,
    PrimRecord: _jr_prim,
    HierRecord: _jr_hier,
    AttrRecord: _jr_attr,
    TxtrRecord: _jr_txtr,
    ObsvRecord: _jr_obsv,
    DispRecord: _jr_disp,
}


def chunk_to_json(c: Chunk) -> str:
    """One chunk's line of OB3D-JSON."""
    if type(c) is RawChunk:
        return '{"id":' + json_string(c.id) + ',"raw":"' + c.data.hex() + '"}'
    return _CHUNK_JSON[type(c)](c)


def record_to_json(record: Any) -> str:
    """One record's line of OB3D-JSON."""
    return _RECORD_JSON[type(record)](record)


def stream_to_json(items: Iterable[StreamChunk | StreamRecord]) -> Iterator[str]:
    """The text ``to_json`` writes for the whole document, in pieces, from
    the items of ``stream``: memory stays that of one record."""
    yield '{"format":"' + FORMAT + '","chunks":['
    chunks = records = 0
    open_records = False
    for item in items:
        if type(item) is StreamChunk:
            if open_records:
                yield "\n]}" if records else "]}"
            yield ",\n" if chunks else "\n"
            chunks += 1
            records = 0
            open_records = item.value is None
            if item.value is None:
                yield '{"id":' + json_string(item.id) + ',"records":['
            else:
                yield chunk_to_json(item.value)
        else:
            assert type(item) is StreamRecord
            yield ",\n" if records else "\n"
            records += 1
            yield record_to_json(item.record)
    if open_records:
        yield "\n]}" if records else "]}"
    yield "\n]}\n" if chunks else "]}\n"


def to_json(doc: Document) -> str:
    """The canonical OB3D-JSON text of a document, ending in a newline."""
    chunks = [chunk_to_json(c) for c in doc.chunks]
    body = "\n" + ",\n".join(chunks) + "\n" if chunks else ""
    return '{"format":"' + FORMAT + '","chunks":[' + body + "]}\n"


# ---------------------------------------------------------------- reading


def _jin_ob3d_name(o: dict[str, object], s: Settings) -> Ob3dName:
    json_object(o, ("tag", "name"))
    return Ob3dName(
        json_text(o['name'], 'name'),
    )


def _jin_ob3d_parent(o: dict[str, object], s: Settings) -> Ob3dParent:
    json_object(o, ("tag", "parent"))
    return Ob3dParent(
        json_int(o['parent'], 0, 4294967295, 'parent'),
    )


def _jin_ob3d_clone(o: dict[str, object], s: Settings) -> Ob3dClone:
    json_object(o, ("tag", "clone"))
    return Ob3dClone(
        json_int(o['clone'], 0, 4294967295, 'clone'),
    )


def _jin_ob3d_rel_surf(o: dict[str, object], s: Settings) -> Ob3dRelSurf:
    json_object(o, ("tag", "relsurf"))
    return Ob3dRelSurf(
        json_int(o['relsurf'], 0, 4294967295, 'relsurf'),
    )


def _jin_ob3d_time_stamp(o: dict[str, object], s: Settings) -> Ob3dTimeStamp:
    json_object(o, ("tag", "timestamp"))
    return Ob3dTimeStamp(
        s.timefloat.from_json(o['timestamp'], 'timestamp'),
    )


def _jin_ob3d_cycle(o: dict[str, object], s: Settings) -> Ob3dCycle:
    json_object(o, ("tag", "start", "length"))
    return Ob3dCycle(
        s.timefloat.from_json(o['start'], 'start'),
        s.timefloat.from_json(o['length'], 'length'),
    )


def _jin_ob3d_interpolation(o: dict[str, object], s: Settings) -> Ob3dInterpolation:
    json_object(o, ("tag", "status"))
    return Ob3dInterpolation(
        Ob3dInterpolationFlags(json_int(o['status'], 0, 4294967295, 'status')),
    )


def _jin_ob3d_texture(o: dict[str, object], s: Settings) -> Ob3dTexture:
    json_object(o, ("tag", "texture"))
    return Ob3dTexture(
        json_int(o['texture'], 0, 4294967295, 'texture'),
    )


def _jin_ob3d_script(o: dict[str, object], s: Settings) -> Ob3dScript:
    json_object(o, ("tag", "name"))
    return Ob3dScript(
        json_text(o['name'], 'name'),
    )


def _jin_vert_position(o: dict[str, object], s: Settings) -> VertPosition:
    json_object(o, ("tag", "position"))
    return VertPosition(
        s.coorfloat.from_json_list(o['position'], 'position', 3),
    )


def _jin_vert_velocity(o: dict[str, object], s: Settings) -> VertVelocity:
    json_object(o, ("tag", "velocity"))
    return VertVelocity(
        s.coorfloat.from_json_list(o['velocity'], 'velocity', 3),
    )


def _jin_spln_basis(o: dict[str, object], s: Settings) -> SplnBasis:
    json_object(o, ("tag", "basisnum"))
    return SplnBasis(
        SbasBasisNumberEnum(json_int(o['basisnum'], 0, 65535, 'basisnum')),
    )


def _jin_spln_nurb_order(o: dict[str, object], s: Settings) -> SplnNurbOrder:
    json_object(o, ("tag", "order"))
    return SplnNurbOrder(
        json_int(o['order'], 0, 65535, 'order'),
    )


def _jin_spln_trim_surf(o: dict[str, object], s: Settings) -> SplnTrimSurf:
    json_object(o, ("tag", "trimsurf"))
    return SplnTrimSurf(
        json_int(o['trimsurf'], 0, 4294967295, 'trimsurf'),
    )


def _jin_spln_nurb_knots(o: dict[str, object], s: Settings) -> SplnNurbKnots:
    json_object(o, ("tag", "knots"))
    return SplnNurbKnots(
        s.float.from_json_list(o['knots'], 'knots'),
    )


def _jin_spln_nurb_weights(o: dict[str, object], s: Settings) -> SplnNurbWeights:
    json_object(o, ("tag", "weights"))
    return SplnNurbWeights(
        s.coorfloat.from_json_list(o['weights'], 'weights'),
    )


def _jin_prim_points(o: dict[str, object], s: Settings) -> PrimPoints:
    json_object(o, ("tag", "points"))
    return PrimPoints(
        json_ints(o['points'], 0, 4294967295, 'points'),
    )


def _jin_prim_poly_smoothing(o: dict[str, object], s: Settings) -> PrimPolySmoothing:
    json_object(o, ("tag", "smoothing"))
    return PrimPolySmoothing(
        PrimPolySmoothingEnum(json_int(o['smoothing'], 0, 65535, 'smoothing')),
    )


def _jin_prim_surf_basis(o: dict[str, object], s: Settings) -> PrimSurfBasis:
    json_object(o, ("tag", "ubasis", "vbasis"))
    return PrimSurfBasis(
        SbasBasisNumberEnum(json_int(o['ubasis'], 0, 65535, 'ubasis')),
        SbasBasisNumberEnum(json_int(o['vbasis'], 0, 65535, 'vbasis')),
    )


def _jin_prim_nurb_order(o: dict[str, object], s: Settings) -> PrimNurbOrder:
    json_object(o, ("tag", "uorder", "vorder"))
    return PrimNurbOrder(
        json_int(o['uorder'], 0, 65535, 'uorder'),
        json_int(o['vorder'], 0, 65535, 'vorder'),
    )


def _jin_prim_contours(o: dict[str, object], s: Settings) -> PrimContours:
    json_object(o, ("tag", "ucon", "vcon"))
    return PrimContours(
        json_int(o['ucon'], 0, 65535, 'ucon'),
        json_int(o['vcon'], 0, 65535, 'vcon'),
    )


def _jin_prim_nurb_knots(o: dict[str, object], s: Settings) -> PrimNurbKnots:
    json_object(o, ("tag", "uknots", "vknots"))
    return PrimNurbKnots(
        s.float.from_json_list(o['uknots'], 'uknots'),
        s.float.from_json_list(o['vknots'], 'vknots'),
    )


def _jin_prim_nurb_weights(o: dict[str, object], s: Settings) -> PrimNurbWeights:
    json_object(o, ("tag", "weights"))
    return PrimNurbWeights(
        s.coorfloat.from_json_list(o['weights'], 'weights'),
    )


def _jin_prim_texture_space(o: dict[str, object], s: Settings) -> PrimTextureSpace:
    json_object(o, ("tag", "umin", "vmin", "umax", "vmax"))
    return PrimTextureSpace(
        s.float.from_json(o['umin'], 'umin'),
        s.float.from_json(o['vmin'], 'vmin'),
        s.float.from_json(o['umax'], 'umax'),
        s.float.from_json(o['vmax'], 'vmax'),
    )


def _jin_prim_rectangular_solid(o: dict[str, object], s: Settings) -> PrimRectangularSolid:
    json_object(o, ("tag",))
    return PrimRectangularSolid()


def _jin_prim_ellipsoid(o: dict[str, object], s: Settings) -> PrimEllipsoid:
    json_object(o, ("tag",))
    return PrimEllipsoid()


def _jin_prim_prism(o: dict[str, object], s: Settings) -> PrimPrism:
    json_object(o, ("tag", "hierindex"))
    return PrimPrism(
        json_int(o['hierindex'], 0, 4294967295, 'hierindex'),
    )


def _jin_prim_surface_revolution(o: dict[str, object], s: Settings) -> PrimSurfaceRevolution:
    json_object(o, ("tag", "axis", "anglerev"))
    return PrimSurfaceRevolution(
        PrimRevolutionAxisEnum(json_int(o['axis'], 0, 65535, 'axis')),
        s.float.from_json(o['anglerev'], 'anglerev'),
    )


def _jin_prim_semi_infinite_space(o: dict[str, object], s: Settings) -> PrimSemiInfiniteSpace:
    json_object(o, ("tag", "vec1", "vec2"))
    return PrimSemiInfiniteSpace(
        s.coorfloat.from_json_list(o['vec1'], 'vec1', 3),
        s.coorfloat.from_json_list(o['vec2'], 'vec2', 3),
    )


def _jin_prim_ri_sphere(o: dict[str, object], s: Settings) -> PrimRiSphere:
    json_object(o, ("tag", "radius", "zmin", "zmax", "thetamax"))
    return PrimRiSphere(
        s.coorfloat.from_json(o['radius'], 'radius'),
        s.coorfloat.from_json(o['zmin'], 'zmin'),
        s.coorfloat.from_json(o['zmax'], 'zmax'),
        s.float.from_json(o['thetamax'], 'thetamax'),
    )


def _jin_prim_ri_cone(o: dict[str, object], s: Settings) -> PrimRiCone:
    json_object(o, ("tag", "radius", "height", "thetamax"))
    return PrimRiCone(
        s.coorfloat.from_json(o['radius'], 'radius'),
        s.coorfloat.from_json(o['height'], 'height'),
        s.float.from_json(o['thetamax'], 'thetamax'),
    )


def _jin_prim_ri_disk(o: dict[str, object], s: Settings) -> PrimRiDisk:
    json_object(o, ("tag", "radius", "height", "thetamax"))
    return PrimRiDisk(
        s.coorfloat.from_json(o['radius'], 'radius'),
        s.coorfloat.from_json(o['height'], 'height'),
        s.float.from_json(o['thetamax'], 'thetamax'),
    )


def _jin_prim_ri_cylinder(o: dict[str, object], s: Settings) -> PrimRiCylinder:
    json_object(o, ("tag", "radius", "zmin", "zmax", "thetamax"))
    return PrimRiCylinder(
        s.coorfloat.from_json(o['radius'], 'radius'),
        s.coorfloat.from_json(o['zmin'], 'zmin'),
        s.coorfloat.from_json(o['zmax'], 'zmax'),
        s.float.from_json(o['thetamax'], 'thetamax'),
    )


def _jin_prim_hyperboloid(o: dict[str, object], s: Settings) -> PrimHyperboloid:
    json_object(o, ("tag", "point1", "point2", "thetamax"))
    return PrimHyperboloid(
        s.coorfloat.from_json_list(o['point1'], 'point1', 3),
        s.coorfloat.from_json_list(o['point2'], 'point2', 3),
        s.float.from_json(o['thetamax'], 'thetamax'),
    )


def _jin_prim_ri_paraboloid(o: dict[str, object], s: Settings) -> PrimRiParaboloid:
    json_object(o, ("tag", "radiusmax", "zmin", "zmax", "thetamax"))
    return PrimRiParaboloid(
        s.coorfloat.from_json(o['radiusmax'], 'radiusmax'),
        s.coorfloat.from_json(o['zmin'], 'zmin'),
        s.coorfloat.from_json(o['zmax'], 'zmax'),
        s.float.from_json(o['thetamax'], 'thetamax'),
    )


def _jin_prim_ri_torus(o: dict[str, object], s: Settings) -> PrimRiTorus:
    json_object(o, ("tag", "majorrad", "minorrad", "phimin", "phimax", "thetamax"))
    return PrimRiTorus(
        s.coorfloat.from_json(o['majorrad'], 'majorrad'),
        s.coorfloat.from_json(o['minorrad'], 'minorrad'),
        s.coorfloat.from_json(o['phimin'], 'phimin'),
        s.coorfloat.from_json(o['phimax'], 'phimax'),
        s.float.from_json(o['thetamax'], 'thetamax'),
    )


def _jin_hier_type(o: dict[str, object], s: Settings) -> HierType:
    json_object(o, ("tag", "type"))
    return HierType(
        HierTypeEnum(json_int(o['type'], 0, 4294967295, 'type')),
    )


def _jin_hier_custom_type_name(o: dict[str, object], s: Settings) -> HierCustomTypeName:
    json_object(o, ("tag", "name"))
    return HierCustomTypeName(
        json_text(o['name'], 'name'),
    )


def _jin_hier_hier_status(o: dict[str, object], s: Settings) -> HierHierStatus:
    json_object(o, ("tag", "status"))
    return HierHierStatus(
        HierStatusFlags(json_int(o['status'], 0, 4294967295, 'status')),
    )


def _jin_hier_bounding_box(o: dict[str, object], s: Settings) -> HierBoundingBox:
    json_object(o, ("tag", "low", "high"))
    return HierBoundingBox(
        s.float.from_json_list(o['low'], 'low', 3),
        s.float.from_json_list(o['high'], 'high', 3),
    )


def _jin_hier_lamp_type(o: dict[str, object], s: Settings) -> HierLampType:
    json_object(o, ("tag", "lamptype"))
    return HierLampType(
        HierLampTypeEnum(json_int(o['lamptype'], 0, 65535, 'lamptype')),
    )


def _jin_hier_size(o: dict[str, object], s: Settings) -> HierSize:
    json_object(o, ("tag", "size"))
    return HierSize(
        s.coorfloat.from_json_list(o['size'], 'size', 3),
    )


def _jin_hier_shear(o: dict[str, object], s: Settings) -> HierShear:
    json_object(o, ("tag", "shear"))
    return HierShear(
        s.coorfloat.from_json_list(o['shear'], 'shear', 6),
    )


def _jin_hier_local_origin(o: dict[str, object], s: Settings) -> HierLocalOrigin:
    json_object(o, ("tag", "locorig"))
    return HierLocalOrigin(
        s.coorfloat.from_json_list(o['locorig'], 'locorig', 3),
    )


def _jin_hier_velocity(o: dict[str, object], s: Settings) -> HierVelocity:
    json_object(o, ("tag", "velocity"))
    return HierVelocity(
        s.coorfloat.from_json_list(o['velocity'], 'velocity', 3),
    )


def _jin_hier_axes(o: dict[str, object], s: Settings) -> HierAxes:
    json_object(o, ("tag", "axes"))
    return HierAxes(
        s.coorfloat.from_json_list(o['axes'], 'axes', 9),
    )


def _jin_hier_ypr_angles(o: dict[str, object], s: Settings) -> HierYprAngles:
    json_object(o, ("tag", "yprang"))
    return HierYprAngles(
        s.float.from_json_list(o['yprang'], 'yprang', 3),
    )


def _jin_hier_xyz_angles(o: dict[str, object], s: Settings) -> HierXyzAngles:
    json_object(o, ("tag", "xyzang"))
    return HierXyzAngles(
        s.float.from_json_list(o['xyzang'], 'xyzang', 3),
    )


def _jin_hier_translate(o: dict[str, object], s: Settings) -> HierTranslate:
    json_object(o, ("tag", "trans"))
    return HierTranslate(
        s.coorfloat.from_json_list(o['trans'], 'trans', 3),
    )


def _jin_hier_rel_ypr_angles(o: dict[str, object], s: Settings) -> HierRelYprAngles:
    json_object(o, ("tag", "yprang"))
    return HierRelYprAngles(
        s.float.from_json_list(o['yprang'], 'yprang', 3),
    )


def _jin_hier_rel_xyz_angles(o: dict[str, object], s: Settings) -> HierRelXyzAngles:
    json_object(o, ("tag", "xyzang"))
    return HierRelXyzAngles(
        s.float.from_json_list(o['xyzang'], 'xyzang', 3),
    )


def _jin_obsv_observer_hierarchy(o: dict[str, object], s: Settings) -> ObsvObserverHierarchy:
    json_object(o, ("tag", "index"))
    return ObsvObserverHierarchy(
        json_int(o['index'], 0, 4294967295, 'index'),
    )


def _jin_obsv_target_hierarchy(o: dict[str, object], s: Settings) -> ObsvTargetHierarchy:
    json_object(o, ("tag", "index"))
    return ObsvTargetHierarchy(
        json_int(o['index'], 0, 4294967295, 'index'),
    )


def _jin_obsv_observer(o: dict[str, object], s: Settings) -> ObsvObserver:
    json_object(o, ("tag", "Observer"))
    return ObsvObserver(
        s.coorfloat.from_json_list(o['Observer'], 'Observer', 3),
    )


def _jin_obsv_target(o: dict[str, object], s: Settings) -> ObsvTarget:
    json_object(o, ("tag", "Target"))
    return ObsvTarget(
        s.coorfloat.from_json_list(o['Target'], 'Target', 3),
    )


def _jin_obsv_distance(o: dict[str, object], s: Settings) -> ObsvDistance:
    json_object(o, ("tag", "Distance"))
    return ObsvDistance(
        s.coorfloat.from_json_list(o['Distance'], 'Distance', 3),
    )


def _jin_obsv_orientation(o: dict[str, object], s: Settings) -> ObsvOrientation:
    json_object(o, ("tag", "yprang"))
    return ObsvOrientation(
        s.float.from_json_list(o['yprang'], 'yprang', 3),
    )


def _jin_obsv_tilt(o: dict[str, object], s: Settings) -> ObsvTilt:
    json_object(o, ("tag", "tilt"))
    return ObsvTilt(
        s.float.from_json(o['tilt'], 'tilt'),
    )


def _jin_obsv_field_of_view(o: dict[str, object], s: Settings) -> ObsvFieldOfView:
    json_object(o, ("tag", "fieldofview"))
    return ObsvFieldOfView(
        s.float.from_json(o['fieldofview'], 'fieldofview'),
    )


def _jin_obsv_recording_medium(o: dict[str, object], s: Settings) -> ObsvRecordingMedium:
    json_object(o, ("tag", "recwidth", "recheight"))
    return ObsvRecordingMedium(
        s.float.from_json(o['recwidth'], 'recwidth'),
        s.float.from_json(o['recheight'], 'recheight'),
    )


def _jin_obsv_focal_length(o: dict[str, object], s: Settings) -> ObsvFocalLength:
    json_object(o, ("tag", "FocalLength"))
    return ObsvFocalLength(
        s.float.from_json(o['FocalLength'], 'FocalLength'),
    )


def _jin_obsv_aperture(o: dict[str, object], s: Settings) -> ObsvAperture:
    json_object(o, ("tag", "aperture"))
    return ObsvAperture(
        s.float.from_json(o['aperture'], 'aperture'),
    )


def _jin_obsv_stop_number(o: dict[str, object], s: Settings) -> ObsvStopNumber:
    json_object(o, ("tag", "stopnum"))
    return ObsvStopNumber(
        s.float.from_json(o['stopnum'], 'stopnum'),
    )


def _jin_obsv_shutter_speed(o: dict[str, object], s: Settings) -> ObsvShutterSpeed:
    json_object(o, ("tag", "shutspeed"))
    return ObsvShutterSpeed(
        s.float.from_json(o['shutspeed'], 'shutspeed'),
    )


def _jin_obsv_separation(o: dict[str, object], s: Settings) -> ObsvSeparation:
    json_object(o, ("tag", "separation"))
    return ObsvSeparation(
        s.float.from_json(o['separation'], 'separation'),
    )


def _jin_disp_window_parms(o: dict[str, object], s: Settings) -> DispWindowParms:
    json_object(o, ("tag", "left", "top", "width", "height"))
    return DispWindowParms(
        json_int(o['left'], -32768, 32767, 'left'),
        json_int(o['top'], -32768, 32767, 'top'),
        json_int(o['width'], -32768, 32767, 'width'),
        json_int(o['height'], -32768, 32767, 'height'),
    )


def _jin_disp_view_status(o: dict[str, object], s: Settings) -> DispViewStatus:
    json_object(o, ("tag", "viewstatus"))
    return DispViewStatus(
        DispViewStatusFlags(json_int(o['viewstatus'], 0, 4294967295, 'viewstatus')),
    )


def _jin_disp_frame_rate(o: dict[str, object], s: Settings) -> DispFrameRate:
    json_object(o, ("tag", "framerate"))
    return DispFrameRate(
        s.float.from_json(o['framerate'], 'framerate'),
    )


def _jin_back_ground_texture(o: dict[str, object], s: Settings) -> BackGroundTexture:
    json_object(o, ("tag", "texindex"))
    return BackGroundTexture(
        json_int(o['texindex'], 0, 4294967295, 'texindex'),
    )


def _jin_back_sky_texture(o: dict[str, object], s: Settings) -> BackSkyTexture:
    json_object(o, ("tag", "texindex"))
    return BackSkyTexture(
        json_int(o['texindex'], 0, 4294967295, 'texindex'),
    )


def _jin_back_enviro_texture(o: dict[str, object], s: Settings) -> BackEnviroTexture:
    json_object(o, ("tag", "texindex"))
    return BackEnviroTexture(
        json_int(o['texindex'], 0, 4294967295, 'texindex'),
    )


def _jin_attr_colour_size(o: dict[str, object], s: Settings) -> AttrColourSize:
    json_object(o, ("tag", "cols"))
    return AttrColourSize(
        json_int(o['cols'], 0, 65535, 'cols'),
    )


def _jin_attr_diffuse(o: dict[str, object], s: Settings) -> AttrDiffuse:
    json_object(o, ("tag", "diffuse"))
    return AttrDiffuse(
        s.attfloat.from_json_list(o['diffuse'], 'diffuse'),
    )


def _jin_attr_reflect(o: dict[str, object], s: Settings) -> AttrReflect:
    json_object(o, ("tag", "reflect"))
    return AttrReflect(
        s.attfloat.from_json_list(o['reflect'], 'reflect'),
    )


def _jin_attr_transmit(o: dict[str, object], s: Settings) -> AttrTransmit:
    json_object(o, ("tag", "transmit"))
    return AttrTransmit(
        s.attfloat.from_json_list(o['transmit'], 'transmit'),
    )


def _jin_attr_ambient(o: dict[str, object], s: Settings) -> AttrAmbient:
    json_object(o, ("tag", "ambient"))
    return AttrAmbient(
        s.attfloat.from_json_list(o['ambient'], 'ambient'),
    )


def _jin_attr_illumin(o: dict[str, object], s: Settings) -> AttrIllumin:
    json_object(o, ("tag", "illumin"))
    return AttrIllumin(
        s.attfloat.from_json_list(o['illumin'], 'illumin'),
    )


def _jin_attr_opacity(o: dict[str, object], s: Settings) -> AttrOpacity:
    json_object(o, ("tag", "opacity"))
    return AttrOpacity(
        s.attfloat.from_json(o['opacity'], 'opacity'),
    )


def _jin_attr_index_refract(o: dict[str, object], s: Settings) -> AttrIndexRefract:
    json_object(o, ("tag", "indexref"))
    return AttrIndexRefract(
        s.float.from_json_list(o['indexref'], 'indexref'),
    )


def _jin_attr_spec_high_light(o: dict[str, object], s: Settings) -> AttrSpecHighLight:
    json_object(o, ("tag", "specularpercent", "roughness"))
    return AttrSpecHighLight(
        s.attfloat.from_json(o['specularpercent'], 'specularpercent'),
        s.attfloat.from_json(o['roughness'], 'roughness'),
    )


def _jin_attr_phong_high_light(o: dict[str, object], s: Settings) -> AttrPhongHighLight:
    json_object(o, ("tag", "phongpercent", "phongsize"))
    return AttrPhongHighLight(
        s.attfloat.from_json(o['phongpercent'], 'phongpercent'),
        s.attfloat.from_json(o['phongsize'], 'phongsize'),
    )


def _jin_attr_highlight_colour(o: dict[str, object], s: Settings) -> AttrHighlightColour:
    json_object(o, ("tag", "highlight"))
    return AttrHighlightColour(
        s.attfloat.from_json_list(o['highlight'], 'highlight'),
    )


def _jin_attr_light_intensity(o: dict[str, object], s: Settings) -> AttrLightIntensity:
    json_object(o, ("tag", "intensity"))
    return AttrLightIntensity(
        s.attfloat.from_json(o['intensity'], 'intensity'),
    )


def _jin_attr_light_direction(o: dict[str, object], s: Settings) -> AttrLightDirection:
    json_object(o, ("tag", "dir"))
    return AttrLightDirection(
        s.coorfloat.from_json_list(o['dir'], 'dir', 3),
    )


def _jin_attr_cone_light(o: dict[str, object], s: Settings) -> AttrConeLight:
    json_object(o, ("tag", "coneangle", "conedeltaangle", "beamdistrib"))
    return AttrConeLight(
        s.float.from_json(o['coneangle'], 'coneangle'),
        s.float.from_json(o['conedeltaangle'], 'conedeltaangle'),
        s.float.from_json(o['beamdistrib'], 'beamdistrib'),
    )


def _jin_attr_area_light(o: dict[str, object], s: Settings) -> AttrAreaLight:
    json_object(o, ("tag", "width", "height"))
    return AttrAreaLight(
        json_int(o['width'], 0, 65535, 'width'),
        json_int(o['height'], 0, 65535, 'height'),
    )


def _jin_attr_fog(o: dict[str, object], s: Settings) -> AttrFog:
    json_object(o, ("tag", "col", "mindist"))
    return AttrFog(
        s.attfloat.from_json_list(o['col'], 'col'),
        s.float.from_json(o['mindist'], 'mindist'),
    )


def _jin_attr_depth_cue(o: dict[str, object], s: Settings) -> AttrDepthCue:
    json_object(o, ("tag", "col", "mindist", "maxdist"))
    return AttrDepthCue(
        s.attfloat.from_json_list(o['col'], 'col'),
        s.float.from_json(o['mindist'], 'mindist'),
        s.float.from_json(o['maxdist'], 'maxdist'),
    )


def _jin_attr_environ_illumin(o: dict[str, object], s: Settings) -> AttrEnvironIllumin:
    json_object(o, ("tag", "illum"))
    return AttrEnvironIllumin(
        s.attfloat.from_json_list(o['illum'], 'illum'),
    )


def _jin_attr_env_index_refract(o: dict[str, object], s: Settings) -> AttrEnvIndexRefract:
    json_object(o, ("tag", "index"))
    return AttrEnvIndexRefract(
        s.float.from_json(o['index'], 'index'),
    )


def _jin_txtr_default(o: dict[str, object], s: Settings) -> TxtrDefault:
    json_object(o, ("tag", "attindex"))
    return TxtrDefault(
        json_int(o['attindex'], 0, 4294967295, 'attindex'),
    )


def _jin_txtr_render_type(o: dict[str, object], s: Settings) -> TxtrRenderType:
    json_object(o, ("tag", "rendertype"))
    return TxtrRenderType(
        TxtrRenderTypeFlags(json_int(o['rendertype'], 0, 4294967295, 'rendertype')),
    )


def _jin_txtr_space(o: dict[str, object], s: Settings) -> TxtrSpace:
    json_object(o, ("tag", "size"))
    return TxtrSpace(
        json_int(o['size'], 0, 65535, 'size'),
    )


def _jin_txtr_bounding_box(o: dict[str, object], s: Settings) -> TxtrBoundingBox:
    json_object(o, ("tag", "low", "high"))
    return TxtrBoundingBox(
        s.coorfloat.from_json_list(o['low'], 'low'),
        s.coorfloat.from_json_list(o['high'], 'high'),
    )


def _jin_txtr_center(o: dict[str, object], s: Settings) -> TxtrCenter:
    json_object(o, ("tag", "cen"))
    return TxtrCenter(
        s.coorfloat.from_json_list(o['cen'], 'cen'),
    )


def _jin_txtr_bit_map(o: dict[str, object], s: Settings) -> TxtrBitMap:
    json_object(o, ("tag", "name", "channel"))
    return TxtrBitMap(
        json_text(o['name'], 'name'),
        json_int(o['channel'], 0, 65535, 'channel'),
    )


def _jin_txtr_checker(o: dict[str, object], s: Settings) -> TxtrChecker:
    json_object(o, ("tag", "scale", "att"))
    return TxtrChecker(
        s.coorfloat.from_json_list(o['scale'], 'scale'),
        json_ints(o['att'], 0, 4294967295, 'att', 2),
    )


def _jin_txtr_gradient(o: dict[str, object], s: Settings) -> TxtrGradient:
    json_object(o, ("tag", "att"))
    return TxtrGradient(
        json_ints(o['att'], 0, 4294967295, 'att'),
    )


def _jin_txtr_brick(o: dict[str, object], s: Settings) -> TxtrBrick:
    json_object(o, ("tag", "mortscale", "scale", "attindex"))
    return TxtrBrick(
        s.coorfloat.from_json(o['mortscale'], 'mortscale'),
        s.coorfloat.from_json_list(o['scale'], 'scale'),
        json_ints(o['attindex'], 0, 4294967295, 'attindex', 2),
    )


def _jin_txtr_wood(o: dict[str, object], s: Settings) -> TxtrWood:
    json_object(o, ("tag", "ringscale", "lightcolour", "darkcolour"))
    return TxtrWood(
        s.float.from_json(o['ringscale'], 'ringscale'),
        json_int(o['lightcolour'], 0, 4294967295, 'lightcolour'),
        json_int(o['darkcolour'], 0, 4294967295, 'darkcolour'),
    )


def _jin_txtr_wave(o: dict[str, object], s: Settings) -> TxtrWave:
    json_object(o, ("tag", "displacement", "phase", "amplitude", "wavelength", "damping"))
    return TxtrWave(
        json_int(o['displacement'], -32768, 32767, 'displacement'),
        s.float.from_json(o['phase'], 'phase'),
        s.float.from_json(o['amplitude'], 'amplitude'),
        s.float.from_json(o['wavelength'], 'wavelength'),
        s.float.from_json(o['damping'], 'damping'),
    )


def _jin_txtr_bump_map(o: dict[str, object], s: Settings) -> TxtrBumpMap:
    json_object(o, ("tag", "minheight", "maxheight"))
    return TxtrBumpMap(
        s.float.from_json(o['minheight'], 'minheight'),
        s.float.from_json(o['maxheight'], 'maxheight'),
    )


_TAG_FROM_JSON: dict[str, Callable[[dict[str, object], Settings], Tag]] = {
    "OB3D_Name": _jin_ob3d_name,
    "OB3D_Parent": _jin_ob3d_parent,
    "OB3D_Clone": _jin_ob3d_clone,
    "OB3D_RelSurf": _jin_ob3d_rel_surf,
    "OB3D_TimeStamp": _jin_ob3d_time_stamp,
    "OB3D_Cycle": _jin_ob3d_cycle,
    "OB3D_Interpolation": _jin_ob3d_interpolation,
    "OB3D_Texture": _jin_ob3d_texture,
    "OB3D_Script": _jin_ob3d_script,
    "VERT_Position": _jin_vert_position,
    "VERT_Velocity": _jin_vert_velocity,
    "SPLN_Basis": _jin_spln_basis,
    "SPLN_NURB_Order": _jin_spln_nurb_order,
    "SPLN_TrimSurf": _jin_spln_trim_surf,
    "SPLN_NURBKnots": _jin_spln_nurb_knots,
    "SPLN_NURBWeights": _jin_spln_nurb_weights,
    "PRIM_Points": _jin_prim_points,
    "PRIM_PolySmoothing": _jin_prim_poly_smoothing,
    "PRIM_SurfBasis": _jin_prim_surf_basis,
    "PRIM_NURBOrder": _jin_prim_nurb_order,
    "PRIM_Contours": _jin_prim_contours,
    "PRIM_NURBKnots": _jin_prim_nurb_knots,
    "PRIM_NURBWeights": _jin_prim_nurb_weights,
    "PRIM_TextureSpace": _jin_prim_texture_space,
    "PRIM_RectangularSolid": _jin_prim_rectangular_solid,
    "PRIM_Ellipsoid": _jin_prim_ellipsoid,
    "PRIM_Prism": _jin_prim_prism,
    "PRIM_SurfaceRevolution": _jin_prim_surface_revolution,
    "PRIM_SemiInfiniteSpace": _jin_prim_semi_infinite_space,
    "PRIM_RiSphere": _jin_prim_ri_sphere,
    "PRIM_RiCone": _jin_prim_ri_cone,
    "PRIM_RiDisk": _jin_prim_ri_disk,
    "PRIM_RiCylinder": _jin_prim_ri_cylinder,
    "PRIM_Hyperboloid": _jin_prim_hyperboloid,
    "PRIM_RiParaboloid": _jin_prim_ri_paraboloid,
    "PRIM_RiTorus": _jin_prim_ri_torus,
    "HIER_Type": _jin_hier_type,
    "HIER_CustomTypeName": _jin_hier_custom_type_name,
    "HIER_HierStatus": _jin_hier_hier_status,
    "HIER_BoundingBox": _jin_hier_bounding_box,
    "HIER_LampType": _jin_hier_lamp_type,
    "HIER_Size": _jin_hier_size,
    "HIER_Shear": _jin_hier_shear,
    "HIER_LocalOrigin": _jin_hier_local_origin,
    "HIER_Velocity": _jin_hier_velocity,
    "HIER_Axes": _jin_hier_axes,
    "HIER_YPRAngles": _jin_hier_ypr_angles,
    "HIER_XYZAngles": _jin_hier_xyz_angles,
    "HIER_Translate": _jin_hier_translate,
    "HIER_RelYPRAngles": _jin_hier_rel_ypr_angles,
    "HIER_RelXYZAngles": _jin_hier_rel_xyz_angles,
    "OBSV_ObserverHierarchy": _jin_obsv_observer_hierarchy,
    "OBSV_TargetHierarchy": _jin_obsv_target_hierarchy,
    "OBSV_Observer": _jin_obsv_observer,
    "OBSV_Target": _jin_obsv_target,
    "OBSV_Distance": _jin_obsv_distance,
    "OBSV_Orientation": _jin_obsv_orientation,
    "OBSV_Tilt": _jin_obsv_tilt,
    "OBSV_FieldofView": _jin_obsv_field_of_view,
    "OBSV_RecordingMedium": _jin_obsv_recording_medium,
    "OBSV_FocalLength": _jin_obsv_focal_length,
    "OBSV_Aperture": _jin_obsv_aperture,
    "OBSV_StopNumber": _jin_obsv_stop_number,
    "OBSV_ShutterSpeed": _jin_obsv_shutter_speed,
    "OBSV_Separation": _jin_obsv_separation,
    "DISP_WindowParms": _jin_disp_window_parms,
    "DISP_ViewStatus": _jin_disp_view_status,
    "DISP_FrameRate": _jin_disp_frame_rate,
    "BACK_GroundTexture": _jin_back_ground_texture,
    "BACK_SkyTexture": _jin_back_sky_texture,
    "BACK_EnviroTexture": _jin_back_enviro_texture,
    "ATTR_ColourSize": _jin_attr_colour_size,
    "ATTR_Diffuse": _jin_attr_diffuse,
    "ATTR_Reflect": _jin_attr_reflect,
    "ATTR_Transmit": _jin_attr_transmit,
    "ATTR_Ambient": _jin_attr_ambient,
    "ATTR_Illumin": _jin_attr_illumin,
    "ATTR_Opacity": _jin_attr_opacity,
    "ATTR_IndexRefract": _jin_attr_index_refract,
    "ATTR_SpecHighLight": _jin_attr_spec_high_light,
    "ATTR_PhongHighLight": _jin_attr_phong_high_light,
    "ATTR_HighlightColour": _jin_attr_highlight_colour,
    "ATTR_LightIntensity": _jin_attr_light_intensity,
    "ATTR_LightDirection": _jin_attr_light_direction,
    "ATTR_ConeLight": _jin_attr_cone_light,
    "ATTR_AreaLight": _jin_attr_area_light,
    "ATTR_Fog": _jin_attr_fog,
    "ATTR_DepthCue": _jin_attr_depth_cue,
    "ATTR_EnvironIllumin": _jin_attr_environ_illumin,
    "ATTR_EnvIndexRefract": _jin_attr_env_index_refract,
    "TXTR_Default": _jin_txtr_default,
    "TXTR_RenderType": _jin_txtr_render_type,
    "TXTR_Space": _jin_txtr_space,
    "TXTR_BoundingBox": _jin_txtr_bounding_box,
    "TXTR_Center": _jin_txtr_center,
    "TXTR_BitMap": _jin_txtr_bit_map,
    "TXTR_Checker": _jin_txtr_checker,
    "TXTR_Gradient": _jin_txtr_gradient,
    "TXTR_Brick": _jin_txtr_brick,
    "TXTR_Wood": _jin_txtr_wood,
    "TXTR_Wave": _jin_txtr_wave,
    "TXTR_BumpMap": _jin_txtr_bump_map,
}


def _jin_tags(token: object, s: Settings) -> list[Tag]:
    tags: list[Tag] = []
    for j, item in enumerate(json_list(token, "tags")):
        try:
            if not isinstance(item, dict) or not isinstance(item.get("tag"), str):
                raise ModelProblem(M.json_tag_object()[1])
            parse = _TAG_FROM_JSON.get(item["tag"])
            if parse is None:
                raise ModelProblem(M.json_tag_undefined(shown_value(item["tag"]))[1])
            tags.append(parse(item, s))
        except ModelProblem as p:
            raise p.within(f"/tags/{j}") from None
    return tags


def _jin_pref(o: dict[str, object], s: Settings) -> PrefChunk:
    json_object(o, ("id", "Prefs", ))
    return PrefChunk(
        json_text(o['Prefs'], 'Prefs'),
    )


def _jin_macr(o: dict[str, object], s: Settings) -> MacrChunk:
    json_object(o, ("id", "records"))
    records: list[MacrRecord] = []
    for i, item in enumerate(json_list(o["records"], "records")):
        try:
            t = json_object(item, ("name", "Macro", ))
            records.append(MacrRecord(
                json_text(t['name'], 'name'),
                json_text(t['Macro'], 'Macro'),
            ))
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None
    return MacrChunk(records)


def _jin_sbas(o: dict[str, object], s: Settings) -> SbasChunk:
    json_object(o, ("id", "records"))
    records: list[SbasRecord] = []
    for i, item in enumerate(json_list(o["records"], "records")):
        try:
            t = json_object(item, ("basisnum", "step", "Basis", ))
            records.append(SbasRecord(
                SbasBasisNumberEnum(json_int(t['basisnum'], 0, 65535, 'basisnum')),
                json_int(t['step'], 0, 65535, 'step'),
                s.coorfloat.from_json_list(t['Basis'], 'Basis', 16),
            ))
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None
    return SbasChunk(records)


def _jin_trgb(o: dict[str, object], s: Settings) -> TrgbChunk:
    json_object(o, ("id", "records"))
    records: list[TrgbRecord] = []
    for i, item in enumerate(json_list(o["records"], "records")):
        try:
            t = json_object(item, ("ToRGB", ))
            records.append(TrgbRecord(
                s.float.from_json_list(t['ToRGB'], 'ToRGB'),
            ))
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None
    return TrgbChunk(records)


def _jin_vert(o: dict[str, object], s: Settings) -> VertChunk:
    json_object(o, ("id", "records"))
    records: list[VertRecord] = []
    for i, item in enumerate(json_list(o["records"], "records")):
        try:
            t = json_object(item, ("tags", ))
            records.append(VertRecord(
                _jin_tags(t['tags'], s),
            ))
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None
    return VertChunk(records)


def _jin_edge(o: dict[str, object], s: Settings) -> EdgeChunk:
    json_object(o, ("id", "records"))
    records: list[EdgeRecord] = []
    for i, item in enumerate(json_list(o["records"], "records")):
        try:
            t = json_object(item, ("points", "tags", ))
            records.append(EdgeRecord(
                json_ints(t['points'], 0, 4294967295, 'points', 2),
                _jin_tags(t['tags'], s),
            ))
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None
    return EdgeChunk(records)


def _jin_spln(o: dict[str, object], s: Settings) -> SplnChunk:
    json_object(o, ("id", "records"))
    records: list[SplnRecord] = []
    for i, item in enumerate(json_list(o["records"], "records")):
        try:
            t = json_object(item, ("points", "tags", ))
            records.append(SplnRecord(
                json_ints(t['points'], 0, 4294967295, 'points'),
                _jin_tags(t['tags'], s),
            ))
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None
    return SplnChunk(records)


def _jin_prim(o: dict[str, object], s: Settings) -> PrimChunk:
    json_object(o, ("id", "records"))
    records: list[PrimRecord] = []
    for i, item in enumerate(json_list(o["records"], "records")):
        try:
            t = json_object(item, ("tags", ))
            records.append(PrimRecord(
                _jin_tags(t['tags'], s),
            ))
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None
    return PrimChunk(records)


def _jin_hier(o: dict[str, object], s: Settings) -> HierChunk:
    json_object(o, ("id", "records"))
    records: list[HierRecord] = []
    for i, item in enumerate(json_list(o["records"], "records")):
        try:
            t = json_object(item, ("tags", ))
            records.append(HierRecord(
                _jin_tags(t['tags'], s),
            ))
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None
    return HierChunk(records)


def _jin_attr(o: dict[str, object], s: Settings) -> AttrChunk:
    json_object(o, ("id", "records"))
    records: list[AttrRecord] = []
    for i, item in enumerate(json_list(o["records"], "records")):
        try:
            t = json_object(item, ("tags", ))
            records.append(AttrRecord(
                _jin_tags(t['tags'], s),
            ))
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None
    return AttrChunk(records)


def _jin_txtr(o: dict[str, object], s: Settings) -> TxtrChunk:
    json_object(o, ("id", "records"))
    records: list[TxtrRecord] = []
    for i, item in enumerate(json_list(o["records"], "records")):
        try:
            t = json_object(item, ("name", "tags", ))
            records.append(TxtrRecord(
                json_text(t['name'], 'name'),
                _jin_tags(t['tags'], s),
            ))
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None
    return TxtrChunk(records)


def _jin_back(o: dict[str, object], s: Settings) -> BackChunk:
    json_object(o, ("id", "tags", ))
    return BackChunk(
        _jin_tags(o['tags'], s),
    )


def _jin_obsv(o: dict[str, object], s: Settings) -> ObsvChunk:
    json_object(o, ("id", "records"))
    records: list[ObsvRecord] = []
    for i, item in enumerate(json_list(o["records"], "records")):
        try:
            t = json_object(item, ("tags", ))
            records.append(ObsvRecord(
                _jin_tags(t['tags'], s),
            ))
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None
    return ObsvChunk(records)


def _jin_disp(o: dict[str, object], s: Settings) -> DispChunk:
    json_object(o, ("id", "records"))
    records: list[DispRecord] = []
    for i, item in enumerate(json_list(o["records"], "records")):
        try:
            t = json_object(item, ("tags", ))
            records.append(DispRecord(
                _jin_tags(t['tags'], s),
            ))
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None
    return DispChunk(records)


_CHUNK_FROM_JSON: dict[str, Callable[[dict[str, object], Settings], Chunk]] = {
    "PREF": _jin_pref,
    "MACR": _jin_macr,
    "SBAS": _jin_sbas,
    "TRGB": _jin_trgb,
    "VERT": _jin_vert,
    "EDGE": _jin_edge,
    "SPLN": _jin_spln,
    "PRIM": _jin_prim,
    "HIER": _jin_hier,
    "ATTR": _jin_attr,
    "TXTR": _jin_txtr,
    "BACK": _jin_back,
    "OBSV": _jin_obsv,
    "DISP": _jin_disp,
}

_RAW_HEX = re.compile(r"(?:[0-9a-f]{2})*\Z")


def _jin_chunk(item: object, s: Settings) -> Chunk:
    if not isinstance(item, dict) or not isinstance(item.get("id"), str):
        raise ModelProblem(M.json_chunk_object()[1])
    if "raw" in item:
        o = json_object(item, ("id", "raw"))
        if len(item["id"]) != 4:
            raise ModelProblem(M.json_chunk_id()[1], "id")
        raw = o["raw"]
        if not isinstance(raw, str) or not _RAW_HEX.match(raw):
            raise ModelProblem(M.json_raw_hex()[1], "raw")
        return RawChunk(json_text(o["id"]), bytes.fromhex(raw))
    parse = _CHUNK_FROM_JSON.get(item["id"])
    if parse is None:
        shown = shown_value(item["id"])
        raise ModelProblem(M.json_chunk_undefined(shown)[1])
    return parse(item, s)


def _settings_of_json(chunks: list[object]) -> Settings:
    """PREF governs the floats of the whole FORM wherever it stands (R4)."""
    for index, item in enumerate(chunks):
        if isinstance(item, dict) and item.get("id") == "PREF" and "raw" not in item:
            text = item.get("Prefs")
            try:
                return Settings(pref_settings(text if isinstance(text, str) else ""))
            except PrefValueError as exc:
                fail_model(f"/chunks/{index}/Prefs", str(exc))
    return DEFAULT_SETTINGS


def from_json(text: str | bytes) -> Document:
    """Parse OB3D-JSON into a document; BadModelError names the JSON path of a problem.

    The text is read as every codec reads it (docs/ob3d-json.md, "Reading"):
    a str as its UTF-8 bytes, no byte order mark, duplicate keys refused."""
    data = json_as_bytes(text)
    try:
        top = json_loads(data)
    except JsonSyntaxError as exc:
        fail_model("/", str(exc))
    try:
        return _document_of_json(top)
    except Ob3dError:
        # the fast reader does not count depth; text nested too deep is reported as such first
        if json_too_deep(data):
            try:
                json_parse(data)
            except JsonSyntaxError as exc:
                fail_model("/", str(exc))
        raise


def _document_of_json(top: object) -> Document:
    try:
        json_object(top, ("format", "chunks"))
        assert isinstance(top, dict)
        if top["format"] != FORMAT:
            raise ModelProblem(M.json_format(FORMAT)[1], "format")
        items = json_list(top["chunks"], "chunks")
    except ModelProblem as p:
        fail_model(p.path or "/", p.message)
    s = _settings_of_json(items)
    doc = Document()
    for index, item in enumerate(items):
        try:
            doc.chunks.append(_jin_chunk(item, s))
        except ModelProblem as p:
            fail_model(f"/chunks/{index}{p.path}", p.message)
    return doc
