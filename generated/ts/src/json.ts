// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
/**
 * OB3D-JSON: the canonical, lossless JSON text of a document (docs/ob3d-json.md).
 *
 * `toJson` writes the canonical text: compact JSON, one chunk per line and
 * one record per line, keys in schema order, floats as the exact tokens of
 * their variant.  `fromJson` accepts any JSON with the same content, read
 * exactly as every codec reads it.
 */

import * as M from "./messages.js";
import {
  type Json,
  type JsonObject,
  JsonSyntaxError,
  ModelProblem,
  failModel,
  hexOf,
  jsonBytes,
  jsonFloat,
  jsonFloats,
  jsonInt,
  jsonIntList,
  jsonInts,
  jsonList,
  jsonObject,
  jsonParse,
  jsonString,
  jsonText,
  prefSettings,
  shownValue,
} from "./runtime.js";
import { type AnyRecord, DEFAULT_SETTINGS, PrefValueError, Settings, type StreamChunk, type StreamRecord } from "./codec.js";
import type * as T from "./model.js";

export const FORMAT = "OB3D-JSON/1";

// ---------------------------------------------------------------- writing

function jOb3dName(t: T.Ob3dName): string {
  return (
    "{\"tag\":\"OB3D_Name\"" +
    ',"name":' +
    jsonString(t.name) +
    "}"
  );
}

function jOb3dParent(t: T.Ob3dParent): string {
  return (
    "{\"tag\":\"OB3D_Parent\"" +
    ',"parent":' +
    String(t.parent) +
    "}"
  );
}

function jOb3dClone(t: T.Ob3dClone): string {
  return (
    "{\"tag\":\"OB3D_Clone\"" +
    ',"clone":' +
    String(t.clone) +
    "}"
  );
}

function jOb3dRelSurf(t: T.Ob3dRelSurf): string {
  return (
    "{\"tag\":\"OB3D_RelSurf\"" +
    ',"relsurf":' +
    String(t.relsurf) +
    "}"
  );
}

function jOb3dTimeStamp(t: T.Ob3dTimeStamp): string {
  return (
    "{\"tag\":\"OB3D_TimeStamp\"" +
    ',"timestamp":' +
    jsonFloat(t.timestamp) +
    "}"
  );
}

function jOb3dCycle(t: T.Ob3dCycle): string {
  return (
    "{\"tag\":\"OB3D_Cycle\"" +
    ',"start":' +
    jsonFloat(t.start) +
    ',"length":' +
    jsonFloat(t.length) +
    "}"
  );
}

function jOb3dInterpolation(t: T.Ob3dInterpolation): string {
  return (
    "{\"tag\":\"OB3D_Interpolation\"" +
    ',"status":' +
    String(t.status) +
    "}"
  );
}

function jOb3dTexture(t: T.Ob3dTexture): string {
  return (
    "{\"tag\":\"OB3D_Texture\"" +
    ',"texture":' +
    String(t.texture) +
    "}"
  );
}

function jOb3dScript(t: T.Ob3dScript): string {
  return (
    "{\"tag\":\"OB3D_Script\"" +
    ',"name":' +
    jsonString(t.name) +
    "}"
  );
}

function jVertPosition(t: T.VertPosition): string {
  return (
    "{\"tag\":\"VERT_Position\"" +
    ',"position":' +
    jsonFloats(t.position) +
    "}"
  );
}

function jVertVelocity(t: T.VertVelocity): string {
  return (
    "{\"tag\":\"VERT_Velocity\"" +
    ',"velocity":' +
    jsonFloats(t.velocity) +
    "}"
  );
}

function jSplnBasis(t: T.SplnBasis): string {
  return (
    "{\"tag\":\"SPLN_Basis\"" +
    ',"basisnum":' +
    String(t.basisnum) +
    "}"
  );
}

function jSplnNurbOrder(t: T.SplnNurbOrder): string {
  return (
    "{\"tag\":\"SPLN_NURB_Order\"" +
    ',"order":' +
    String(t.order) +
    "}"
  );
}

function jSplnTrimSurf(t: T.SplnTrimSurf): string {
  return (
    "{\"tag\":\"SPLN_TrimSurf\"" +
    ',"trimsurf":' +
    String(t.trimsurf) +
    "}"
  );
}

function jSplnNurbKnots(t: T.SplnNurbKnots): string {
  return (
    "{\"tag\":\"SPLN_NURBKnots\"" +
    ',"knots":' +
    jsonFloats(t.knots) +
    "}"
  );
}

function jSplnNurbWeights(t: T.SplnNurbWeights): string {
  return (
    "{\"tag\":\"SPLN_NURBWeights\"" +
    ',"weights":' +
    jsonFloats(t.weights) +
    "}"
  );
}

function jPrimPoints(t: T.PrimPoints): string {
  return (
    "{\"tag\":\"PRIM_Points\"" +
    ',"points":' +
    jsonInts(t.points) +
    "}"
  );
}

function jPrimPolySmoothing(t: T.PrimPolySmoothing): string {
  return (
    "{\"tag\":\"PRIM_PolySmoothing\"" +
    ',"smoothing":' +
    String(t.smoothing) +
    "}"
  );
}

function jPrimSurfBasis(t: T.PrimSurfBasis): string {
  return (
    "{\"tag\":\"PRIM_SurfBasis\"" +
    ',"ubasis":' +
    String(t.ubasis) +
    ',"vbasis":' +
    String(t.vbasis) +
    "}"
  );
}

function jPrimNurbOrder(t: T.PrimNurbOrder): string {
  return (
    "{\"tag\":\"PRIM_NURBOrder\"" +
    ',"uorder":' +
    String(t.uorder) +
    ',"vorder":' +
    String(t.vorder) +
    "}"
  );
}

function jPrimContours(t: T.PrimContours): string {
  return (
    "{\"tag\":\"PRIM_Contours\"" +
    ',"ucon":' +
    String(t.ucon) +
    ',"vcon":' +
    String(t.vcon) +
    "}"
  );
}

function jPrimNurbKnots(t: T.PrimNurbKnots): string {
  return (
    "{\"tag\":\"PRIM_NURBKnots\"" +
    ',"uknots":' +
    jsonFloats(t.uknots) +
    ',"vknots":' +
    jsonFloats(t.vknots) +
    "}"
  );
}

function jPrimNurbWeights(t: T.PrimNurbWeights): string {
  return (
    "{\"tag\":\"PRIM_NURBWeights\"" +
    ',"weights":' +
    jsonFloats(t.weights) +
    "}"
  );
}

function jPrimTextureSpace(t: T.PrimTextureSpace): string {
  return (
    "{\"tag\":\"PRIM_TextureSpace\"" +
    ',"umin":' +
    jsonFloat(t.umin) +
    ',"vmin":' +
    jsonFloat(t.vmin) +
    ',"umax":' +
    jsonFloat(t.umax) +
    ',"vmax":' +
    jsonFloat(t.vmax) +
    "}"
  );
}

function jPrimRectangularSolid(_t: T.PrimRectangularSolid): string {
  return "{\"tag\":\"PRIM_RectangularSolid\"}";
}

function jPrimEllipsoid(_t: T.PrimEllipsoid): string {
  return "{\"tag\":\"PRIM_Ellipsoid\"}";
}

function jPrimPrism(t: T.PrimPrism): string {
  return (
    "{\"tag\":\"PRIM_Prism\"" +
    ',"hierindex":' +
    String(t.hierindex) +
    "}"
  );
}

function jPrimSurfaceRevolution(t: T.PrimSurfaceRevolution): string {
  return (
    "{\"tag\":\"PRIM_SurfaceRevolution\"" +
    ',"axis":' +
    String(t.axis) +
    ',"anglerev":' +
    jsonFloat(t.anglerev) +
    "}"
  );
}

function jPrimSemiInfiniteSpace(t: T.PrimSemiInfiniteSpace): string {
  return (
    "{\"tag\":\"PRIM_SemiInfiniteSpace\"" +
    ',"vec1":' +
    jsonFloats(t.vec1) +
    ',"vec2":' +
    jsonFloats(t.vec2) +
    "}"
  );
}

function jPrimRiSphere(t: T.PrimRiSphere): string {
  return (
    "{\"tag\":\"PRIM_RiSphere\"" +
    ',"radius":' +
    jsonFloat(t.radius) +
    ',"zmin":' +
    jsonFloat(t.zmin) +
    ',"zmax":' +
    jsonFloat(t.zmax) +
    ',"thetamax":' +
    jsonFloat(t.thetamax) +
    "}"
  );
}

function jPrimRiCone(t: T.PrimRiCone): string {
  return (
    "{\"tag\":\"PRIM_RiCone\"" +
    ',"radius":' +
    jsonFloat(t.radius) +
    ',"height":' +
    jsonFloat(t.height) +
    ',"thetamax":' +
    jsonFloat(t.thetamax) +
    "}"
  );
}

function jPrimRiDisk(t: T.PrimRiDisk): string {
  return (
    "{\"tag\":\"PRIM_RiDisk\"" +
    ',"radius":' +
    jsonFloat(t.radius) +
    ',"height":' +
    jsonFloat(t.height) +
    ',"thetamax":' +
    jsonFloat(t.thetamax) +
    "}"
  );
}

function jPrimRiCylinder(t: T.PrimRiCylinder): string {
  return (
    "{\"tag\":\"PRIM_RiCylinder\"" +
    ',"radius":' +
    jsonFloat(t.radius) +
    ',"zmin":' +
    jsonFloat(t.zmin) +
    ',"zmax":' +
    jsonFloat(t.zmax) +
    ',"thetamax":' +
    jsonFloat(t.thetamax) +
    "}"
  );
}

function jPrimHyperboloid(t: T.PrimHyperboloid): string {
  return (
    "{\"tag\":\"PRIM_Hyperboloid\"" +
    ',"point1":' +
    jsonFloats(t.point1) +
    ',"point2":' +
    jsonFloats(t.point2) +
    ',"thetamax":' +
    jsonFloat(t.thetamax) +
    "}"
  );
}

function jPrimRiParaboloid(t: T.PrimRiParaboloid): string {
  return (
    "{\"tag\":\"PRIM_RiParaboloid\"" +
    ',"radiusmax":' +
    jsonFloat(t.radiusmax) +
    ',"zmin":' +
    jsonFloat(t.zmin) +
    ',"zmax":' +
    jsonFloat(t.zmax) +
    ',"thetamax":' +
    jsonFloat(t.thetamax) +
    "}"
  );
}

function jPrimRiTorus(t: T.PrimRiTorus): string {
  return (
    "{\"tag\":\"PRIM_RiTorus\"" +
    ',"majorrad":' +
    jsonFloat(t.majorrad) +
    ',"minorrad":' +
    jsonFloat(t.minorrad) +
    ',"phimin":' +
    jsonFloat(t.phimin) +
    ',"phimax":' +
    jsonFloat(t.phimax) +
    ',"thetamax":' +
    jsonFloat(t.thetamax) +
    "}"
  );
}

function jHierType(t: T.HierType): string {
  return (
    "{\"tag\":\"HIER_Type\"" +
    ',"type":' +
    String(t.type) +
    "}"
  );
}

function jHierCustomTypeName(t: T.HierCustomTypeName): string {
  return (
    "{\"tag\":\"HIER_CustomTypeName\"" +
    ',"name":' +
    jsonString(t.name) +
    "}"
  );
}

function jHierHierStatus(t: T.HierHierStatus): string {
  return (
    "{\"tag\":\"HIER_HierStatus\"" +
    ',"status":' +
    String(t.status) +
    "}"
  );
}

function jHierBoundingBox(t: T.HierBoundingBox): string {
  return (
    "{\"tag\":\"HIER_BoundingBox\"" +
    ',"low":' +
    jsonFloats(t.low) +
    ',"high":' +
    jsonFloats(t.high) +
    "}"
  );
}

function jHierLampType(t: T.HierLampType): string {
  return (
    "{\"tag\":\"HIER_LampType\"" +
    ',"lamptype":' +
    String(t.lamptype) +
    "}"
  );
}

function jHierSize(t: T.HierSize): string {
  return (
    "{\"tag\":\"HIER_Size\"" +
    ',"size":' +
    jsonFloats(t.size) +
    "}"
  );
}

function jHierShear(t: T.HierShear): string {
  return (
    "{\"tag\":\"HIER_Shear\"" +
    ',"shear":' +
    jsonFloats(t.shear) +
    "}"
  );
}

function jHierLocalOrigin(t: T.HierLocalOrigin): string {
  return (
    "{\"tag\":\"HIER_LocalOrigin\"" +
    ',"locorig":' +
    jsonFloats(t.locorig) +
    "}"
  );
}

function jHierVelocity(t: T.HierVelocity): string {
  return (
    "{\"tag\":\"HIER_Velocity\"" +
    ',"velocity":' +
    jsonFloats(t.velocity) +
    "}"
  );
}

function jHierAxes(t: T.HierAxes): string {
  return (
    "{\"tag\":\"HIER_Axes\"" +
    ',"axes":' +
    jsonFloats(t.axes) +
    "}"
  );
}

function jHierYprAngles(t: T.HierYprAngles): string {
  return (
    "{\"tag\":\"HIER_YPRAngles\"" +
    ',"yprang":' +
    jsonFloats(t.yprang) +
    "}"
  );
}

function jHierXyzAngles(t: T.HierXyzAngles): string {
  return (
    "{\"tag\":\"HIER_XYZAngles\"" +
    ',"xyzang":' +
    jsonFloats(t.xyzang) +
    "}"
  );
}

function jHierTranslate(t: T.HierTranslate): string {
  return (
    "{\"tag\":\"HIER_Translate\"" +
    ',"trans":' +
    jsonFloats(t.trans) +
    "}"
  );
}

function jHierRelYprAngles(t: T.HierRelYprAngles): string {
  return (
    "{\"tag\":\"HIER_RelYPRAngles\"" +
    ',"yprang":' +
    jsonFloats(t.yprang) +
    "}"
  );
}

function jHierRelXyzAngles(t: T.HierRelXyzAngles): string {
  return (
    "{\"tag\":\"HIER_RelXYZAngles\"" +
    ',"xyzang":' +
    jsonFloats(t.xyzang) +
    "}"
  );
}

function jObsvObserverHierarchy(t: T.ObsvObserverHierarchy): string {
  return (
    "{\"tag\":\"OBSV_ObserverHierarchy\"" +
    ',"index":' +
    String(t.index) +
    "}"
  );
}

function jObsvTargetHierarchy(t: T.ObsvTargetHierarchy): string {
  return (
    "{\"tag\":\"OBSV_TargetHierarchy\"" +
    ',"index":' +
    String(t.index) +
    "}"
  );
}

function jObsvObserver(t: T.ObsvObserver): string {
  return (
    "{\"tag\":\"OBSV_Observer\"" +
    ',"Observer":' +
    jsonFloats(t.observer) +
    "}"
  );
}

function jObsvTarget(t: T.ObsvTarget): string {
  return (
    "{\"tag\":\"OBSV_Target\"" +
    ',"Target":' +
    jsonFloats(t.target) +
    "}"
  );
}

function jObsvDistance(t: T.ObsvDistance): string {
  return (
    "{\"tag\":\"OBSV_Distance\"" +
    ',"Distance":' +
    jsonFloats(t.distance) +
    "}"
  );
}

function jObsvOrientation(t: T.ObsvOrientation): string {
  return (
    "{\"tag\":\"OBSV_Orientation\"" +
    ',"yprang":' +
    jsonFloats(t.yprang) +
    "}"
  );
}

function jObsvTilt(t: T.ObsvTilt): string {
  return (
    "{\"tag\":\"OBSV_Tilt\"" +
    ',"tilt":' +
    jsonFloat(t.tilt) +
    "}"
  );
}

function jObsvFieldOfView(t: T.ObsvFieldOfView): string {
  return (
    "{\"tag\":\"OBSV_FieldofView\"" +
    ',"fieldofview":' +
    jsonFloat(t.fieldofview) +
    "}"
  );
}

function jObsvRecordingMedium(t: T.ObsvRecordingMedium): string {
  return (
    "{\"tag\":\"OBSV_RecordingMedium\"" +
    ',"recwidth":' +
    jsonFloat(t.recwidth) +
    ',"recheight":' +
    jsonFloat(t.recheight) +
    "}"
  );
}

function jObsvFocalLength(t: T.ObsvFocalLength): string {
  return (
    "{\"tag\":\"OBSV_FocalLength\"" +
    ',"FocalLength":' +
    jsonFloat(t.focalLength) +
    "}"
  );
}

function jObsvAperture(t: T.ObsvAperture): string {
  return (
    "{\"tag\":\"OBSV_Aperture\"" +
    ',"aperture":' +
    jsonFloat(t.aperture) +
    "}"
  );
}

function jObsvStopNumber(t: T.ObsvStopNumber): string {
  return (
    "{\"tag\":\"OBSV_StopNumber\"" +
    ',"stopnum":' +
    jsonFloat(t.stopnum) +
    "}"
  );
}

function jObsvShutterSpeed(t: T.ObsvShutterSpeed): string {
  return (
    "{\"tag\":\"OBSV_ShutterSpeed\"" +
    ',"shutspeed":' +
    jsonFloat(t.shutspeed) +
    "}"
  );
}

function jObsvSeparation(t: T.ObsvSeparation): string {
  return (
    "{\"tag\":\"OBSV_Separation\"" +
    ',"separation":' +
    jsonFloat(t.separation) +
    "}"
  );
}

function jDispWindowParms(t: T.DispWindowParms): string {
  return (
    "{\"tag\":\"DISP_WindowParms\"" +
    ',"left":' +
    String(t.left) +
    ',"top":' +
    String(t.top) +
    ',"width":' +
    String(t.width) +
    ',"height":' +
    String(t.height) +
    "}"
  );
}

function jDispViewStatus(t: T.DispViewStatus): string {
  return (
    "{\"tag\":\"DISP_ViewStatus\"" +
    ',"viewstatus":' +
    String(t.viewstatus) +
    "}"
  );
}

function jDispFrameRate(t: T.DispFrameRate): string {
  return (
    "{\"tag\":\"DISP_FrameRate\"" +
    ',"framerate":' +
    jsonFloat(t.framerate) +
    "}"
  );
}

function jBackGroundTexture(t: T.BackGroundTexture): string {
  return (
    "{\"tag\":\"BACK_GroundTexture\"" +
    ',"texindex":' +
    String(t.texindex) +
    "}"
  );
}

function jBackSkyTexture(t: T.BackSkyTexture): string {
  return (
    "{\"tag\":\"BACK_SkyTexture\"" +
    ',"texindex":' +
    String(t.texindex) +
    "}"
  );
}

function jBackEnviroTexture(t: T.BackEnviroTexture): string {
  return (
    "{\"tag\":\"BACK_EnviroTexture\"" +
    ',"texindex":' +
    String(t.texindex) +
    "}"
  );
}

function jAttrColourSize(t: T.AttrColourSize): string {
  return (
    "{\"tag\":\"ATTR_ColourSize\"" +
    ',"cols":' +
    String(t.cols) +
    "}"
  );
}

function jAttrDiffuse(t: T.AttrDiffuse): string {
  return (
    "{\"tag\":\"ATTR_Diffuse\"" +
    ',"diffuse":' +
    jsonFloats(t.diffuse) +
    "}"
  );
}

function jAttrReflect(t: T.AttrReflect): string {
  return (
    "{\"tag\":\"ATTR_Reflect\"" +
    ',"reflect":' +
    jsonFloats(t.reflect) +
    "}"
  );
}

function jAttrTransmit(t: T.AttrTransmit): string {
  return (
    "{\"tag\":\"ATTR_Transmit\"" +
    ',"transmit":' +
    jsonFloats(t.transmit) +
    "}"
  );
}

function jAttrAmbient(t: T.AttrAmbient): string {
  return (
    "{\"tag\":\"ATTR_Ambient\"" +
    ',"ambient":' +
    jsonFloats(t.ambient) +
    "}"
  );
}

function jAttrIllumin(t: T.AttrIllumin): string {
  return (
    "{\"tag\":\"ATTR_Illumin\"" +
    ',"illumin":' +
    jsonFloats(t.illumin) +
    "}"
  );
}

function jAttrOpacity(t: T.AttrOpacity): string {
  return (
    "{\"tag\":\"ATTR_Opacity\"" +
    ',"opacity":' +
    jsonFloat(t.opacity) +
    "}"
  );
}

function jAttrIndexRefract(t: T.AttrIndexRefract): string {
  return (
    "{\"tag\":\"ATTR_IndexRefract\"" +
    ',"indexref":' +
    jsonFloats(t.indexref) +
    "}"
  );
}

function jAttrSpecHighLight(t: T.AttrSpecHighLight): string {
  return (
    "{\"tag\":\"ATTR_SpecHighLight\"" +
    ',"specularpercent":' +
    jsonFloat(t.specularpercent) +
    ',"roughness":' +
    jsonFloat(t.roughness) +
    "}"
  );
}

function jAttrPhongHighLight(t: T.AttrPhongHighLight): string {
  return (
    "{\"tag\":\"ATTR_PhongHighLight\"" +
    ',"phongpercent":' +
    jsonFloat(t.phongpercent) +
    ',"phongsize":' +
    jsonFloat(t.phongsize) +
    "}"
  );
}

function jAttrHighlightColour(t: T.AttrHighlightColour): string {
  return (
    "{\"tag\":\"ATTR_HighlightColour\"" +
    ',"highlight":' +
    jsonFloats(t.highlight) +
    "}"
  );
}

function jAttrLightIntensity(t: T.AttrLightIntensity): string {
  return (
    "{\"tag\":\"ATTR_LightIntensity\"" +
    ',"intensity":' +
    jsonFloat(t.intensity) +
    "}"
  );
}

function jAttrLightDirection(t: T.AttrLightDirection): string {
  return (
    "{\"tag\":\"ATTR_LightDirection\"" +
    ',"dir":' +
    jsonFloats(t.dir) +
    "}"
  );
}

function jAttrConeLight(t: T.AttrConeLight): string {
  return (
    "{\"tag\":\"ATTR_ConeLight\"" +
    ',"coneangle":' +
    jsonFloat(t.coneangle) +
    ',"conedeltaangle":' +
    jsonFloat(t.conedeltaangle) +
    ',"beamdistrib":' +
    jsonFloat(t.beamdistrib) +
    "}"
  );
}

function jAttrAreaLight(t: T.AttrAreaLight): string {
  return (
    "{\"tag\":\"ATTR_AreaLight\"" +
    ',"width":' +
    String(t.width) +
    ',"height":' +
    String(t.height) +
    "}"
  );
}

function jAttrFog(t: T.AttrFog): string {
  return (
    "{\"tag\":\"ATTR_Fog\"" +
    ',"col":' +
    jsonFloats(t.col) +
    ',"mindist":' +
    jsonFloat(t.mindist) +
    "}"
  );
}

function jAttrDepthCue(t: T.AttrDepthCue): string {
  return (
    "{\"tag\":\"ATTR_DepthCue\"" +
    ',"col":' +
    jsonFloats(t.col) +
    ',"mindist":' +
    jsonFloat(t.mindist) +
    ',"maxdist":' +
    jsonFloat(t.maxdist) +
    "}"
  );
}

function jAttrEnvironIllumin(t: T.AttrEnvironIllumin): string {
  return (
    "{\"tag\":\"ATTR_EnvironIllumin\"" +
    ',"illum":' +
    jsonFloats(t.illum) +
    "}"
  );
}

function jAttrEnvIndexRefract(t: T.AttrEnvIndexRefract): string {
  return (
    "{\"tag\":\"ATTR_EnvIndexRefract\"" +
    ',"index":' +
    jsonFloat(t.index) +
    "}"
  );
}

function jTxtrDefault(t: T.TxtrDefault): string {
  return (
    "{\"tag\":\"TXTR_Default\"" +
    ',"attindex":' +
    String(t.attindex) +
    "}"
  );
}

function jTxtrRenderType(t: T.TxtrRenderType): string {
  return (
    "{\"tag\":\"TXTR_RenderType\"" +
    ',"rendertype":' +
    String(t.rendertype) +
    "}"
  );
}

function jTxtrSpace(t: T.TxtrSpace): string {
  return (
    "{\"tag\":\"TXTR_Space\"" +
    ',"size":' +
    String(t.size) +
    "}"
  );
}

function jTxtrBoundingBox(t: T.TxtrBoundingBox): string {
  return (
    "{\"tag\":\"TXTR_BoundingBox\"" +
    ',"low":' +
    jsonFloats(t.low) +
    ',"high":' +
    jsonFloats(t.high) +
    "}"
  );
}

function jTxtrCenter(t: T.TxtrCenter): string {
  return (
    "{\"tag\":\"TXTR_Center\"" +
    ',"cen":' +
    jsonFloats(t.cen) +
    "}"
  );
}

function jTxtrBitMap(t: T.TxtrBitMap): string {
  return (
    "{\"tag\":\"TXTR_BitMap\"" +
    ',"name":' +
    jsonString(t.name) +
    ',"channel":' +
    String(t.channel) +
    "}"
  );
}

function jTxtrChecker(t: T.TxtrChecker): string {
  return (
    "{\"tag\":\"TXTR_Checker\"" +
    ',"scale":' +
    jsonFloats(t.scale) +
    ',"att":' +
    jsonInts(t.att) +
    "}"
  );
}

function jTxtrGradient(t: T.TxtrGradient): string {
  return (
    "{\"tag\":\"TXTR_Gradient\"" +
    ',"att":' +
    jsonInts(t.att) +
    "}"
  );
}

function jTxtrBrick(t: T.TxtrBrick): string {
  return (
    "{\"tag\":\"TXTR_Brick\"" +
    ',"mortscale":' +
    jsonFloat(t.mortscale) +
    ',"scale":' +
    jsonFloats(t.scale) +
    ',"attindex":' +
    jsonInts(t.attindex) +
    "}"
  );
}

function jTxtrWood(t: T.TxtrWood): string {
  return (
    "{\"tag\":\"TXTR_Wood\"" +
    ',"ringscale":' +
    jsonFloat(t.ringscale) +
    ',"lightcolour":' +
    String(t.lightcolour) +
    ',"darkcolour":' +
    String(t.darkcolour) +
    "}"
  );
}

function jTxtrWave(t: T.TxtrWave): string {
  return (
    "{\"tag\":\"TXTR_Wave\"" +
    ',"displacement":' +
    String(t.displacement) +
    ',"phase":' +
    jsonFloat(t.phase) +
    ',"amplitude":' +
    jsonFloat(t.amplitude) +
    ',"wavelength":' +
    jsonFloat(t.wavelength) +
    ',"damping":' +
    jsonFloat(t.damping) +
    "}"
  );
}

function jTxtrBumpMap(t: T.TxtrBumpMap): string {
  return (
    "{\"tag\":\"TXTR_BumpMap\"" +
    ',"minheight":' +
    jsonFloat(t.minheight) +
    ',"maxheight":' +
    jsonFloat(t.maxheight) +
    "}"
  );
}

function jTag(t: T.Tag): string {
  switch (t.tag) {
    case "OB3D_Name":
      return jOb3dName(t);
    case "OB3D_Parent":
      return jOb3dParent(t);
    case "OB3D_Clone":
      return jOb3dClone(t);
    case "OB3D_RelSurf":
      return jOb3dRelSurf(t);
    case "OB3D_TimeStamp":
      return jOb3dTimeStamp(t);
    case "OB3D_Cycle":
      return jOb3dCycle(t);
    case "OB3D_Interpolation":
      return jOb3dInterpolation(t);
    case "OB3D_Texture":
      return jOb3dTexture(t);
    case "OB3D_Script":
      return jOb3dScript(t);
    case "VERT_Position":
      return jVertPosition(t);
    case "VERT_Velocity":
      return jVertVelocity(t);
    case "SPLN_Basis":
      return jSplnBasis(t);
    case "SPLN_NURB_Order":
      return jSplnNurbOrder(t);
    case "SPLN_TrimSurf":
      return jSplnTrimSurf(t);
    case "SPLN_NURBKnots":
      return jSplnNurbKnots(t);
    case "SPLN_NURBWeights":
      return jSplnNurbWeights(t);
    case "PRIM_Points":
      return jPrimPoints(t);
    case "PRIM_PolySmoothing":
      return jPrimPolySmoothing(t);
    case "PRIM_SurfBasis":
      return jPrimSurfBasis(t);
    case "PRIM_NURBOrder":
      return jPrimNurbOrder(t);
    case "PRIM_Contours":
      return jPrimContours(t);
    case "PRIM_NURBKnots":
      return jPrimNurbKnots(t);
    case "PRIM_NURBWeights":
      return jPrimNurbWeights(t);
    case "PRIM_TextureSpace":
      return jPrimTextureSpace(t);
    case "PRIM_RectangularSolid":
      return jPrimRectangularSolid(t);
    case "PRIM_Ellipsoid":
      return jPrimEllipsoid(t);
    case "PRIM_Prism":
      return jPrimPrism(t);
    case "PRIM_SurfaceRevolution":
      return jPrimSurfaceRevolution(t);
    case "PRIM_SemiInfiniteSpace":
      return jPrimSemiInfiniteSpace(t);
    case "PRIM_RiSphere":
      return jPrimRiSphere(t);
    case "PRIM_RiCone":
      return jPrimRiCone(t);
    case "PRIM_RiDisk":
      return jPrimRiDisk(t);
    case "PRIM_RiCylinder":
      return jPrimRiCylinder(t);
    case "PRIM_Hyperboloid":
      return jPrimHyperboloid(t);
    case "PRIM_RiParaboloid":
      return jPrimRiParaboloid(t);
    case "PRIM_RiTorus":
      return jPrimRiTorus(t);
    case "HIER_Type":
      return jHierType(t);
    case "HIER_CustomTypeName":
      return jHierCustomTypeName(t);
    case "HIER_HierStatus":
      return jHierHierStatus(t);
    case "HIER_BoundingBox":
      return jHierBoundingBox(t);
    case "HIER_LampType":
      return jHierLampType(t);
    case "HIER_Size":
      return jHierSize(t);
    case "HIER_Shear":
      return jHierShear(t);
    case "HIER_LocalOrigin":
      return jHierLocalOrigin(t);
    case "HIER_Velocity":
      return jHierVelocity(t);
    case "HIER_Axes":
      return jHierAxes(t);
    case "HIER_YPRAngles":
      return jHierYprAngles(t);
    case "HIER_XYZAngles":
      return jHierXyzAngles(t);
    case "HIER_Translate":
      return jHierTranslate(t);
    case "HIER_RelYPRAngles":
      return jHierRelYprAngles(t);
    case "HIER_RelXYZAngles":
      return jHierRelXyzAngles(t);
    case "OBSV_ObserverHierarchy":
      return jObsvObserverHierarchy(t);
    case "OBSV_TargetHierarchy":
      return jObsvTargetHierarchy(t);
    case "OBSV_Observer":
      return jObsvObserver(t);
    case "OBSV_Target":
      return jObsvTarget(t);
    case "OBSV_Distance":
      return jObsvDistance(t);
    case "OBSV_Orientation":
      return jObsvOrientation(t);
    case "OBSV_Tilt":
      return jObsvTilt(t);
    case "OBSV_FieldofView":
      return jObsvFieldOfView(t);
    case "OBSV_RecordingMedium":
      return jObsvRecordingMedium(t);
    case "OBSV_FocalLength":
      return jObsvFocalLength(t);
    case "OBSV_Aperture":
      return jObsvAperture(t);
    case "OBSV_StopNumber":
      return jObsvStopNumber(t);
    case "OBSV_ShutterSpeed":
      return jObsvShutterSpeed(t);
    case "OBSV_Separation":
      return jObsvSeparation(t);
    case "DISP_WindowParms":
      return jDispWindowParms(t);
    case "DISP_ViewStatus":
      return jDispViewStatus(t);
    case "DISP_FrameRate":
      return jDispFrameRate(t);
    case "BACK_GroundTexture":
      return jBackGroundTexture(t);
    case "BACK_SkyTexture":
      return jBackSkyTexture(t);
    case "BACK_EnviroTexture":
      return jBackEnviroTexture(t);
    case "ATTR_ColourSize":
      return jAttrColourSize(t);
    case "ATTR_Diffuse":
      return jAttrDiffuse(t);
    case "ATTR_Reflect":
      return jAttrReflect(t);
    case "ATTR_Transmit":
      return jAttrTransmit(t);
    case "ATTR_Ambient":
      return jAttrAmbient(t);
    case "ATTR_Illumin":
      return jAttrIllumin(t);
    case "ATTR_Opacity":
      return jAttrOpacity(t);
    case "ATTR_IndexRefract":
      return jAttrIndexRefract(t);
    case "ATTR_SpecHighLight":
      return jAttrSpecHighLight(t);
    case "ATTR_PhongHighLight":
      return jAttrPhongHighLight(t);
    case "ATTR_HighlightColour":
      return jAttrHighlightColour(t);
    case "ATTR_LightIntensity":
      return jAttrLightIntensity(t);
    case "ATTR_LightDirection":
      return jAttrLightDirection(t);
    case "ATTR_ConeLight":
      return jAttrConeLight(t);
    case "ATTR_AreaLight":
      return jAttrAreaLight(t);
    case "ATTR_Fog":
      return jAttrFog(t);
    case "ATTR_DepthCue":
      return jAttrDepthCue(t);
    case "ATTR_EnvironIllumin":
      return jAttrEnvironIllumin(t);
    case "ATTR_EnvIndexRefract":
      return jAttrEnvIndexRefract(t);
    case "TXTR_Default":
      return jTxtrDefault(t);
    case "TXTR_RenderType":
      return jTxtrRenderType(t);
    case "TXTR_Space":
      return jTxtrSpace(t);
    case "TXTR_BoundingBox":
      return jTxtrBoundingBox(t);
    case "TXTR_Center":
      return jTxtrCenter(t);
    case "TXTR_BitMap":
      return jTxtrBitMap(t);
    case "TXTR_Checker":
      return jTxtrChecker(t);
    case "TXTR_Gradient":
      return jTxtrGradient(t);
    case "TXTR_Brick":
      return jTxtrBrick(t);
    case "TXTR_Wood":
      return jTxtrWood(t);
    case "TXTR_Wave":
      return jTxtrWave(t);
    case "TXTR_BumpMap":
      return jTxtrBumpMap(t);
  }
}

function jTags(tags: T.Tag[]): string {
  return "[" + tags.map(jTag).join(",") + "]";
}

function jRecords(records: string[]): string {
  return records.length ? "[\n" + records.join(",\n") + "\n]" : "[]";
}

function jPref(c: T.PrefChunk): string {
  return (
    '{"id":"PREF"' +
    ',"Prefs":' +
    jsonString(c.prefs) +
    "}"
  );
}

function jrMacr(t: T.MacrRecord): string {
  return (
    "{" +
    '"name":' +
    jsonString(t.name) +
    ',"Macro":' +
    jsonString(t.macro) +
    "}"
  );
}

function jMacr(c: T.MacrChunk): string {
  return '{"id":"MACR","records":' + jRecords(c.records.map(jrMacr)) + "}";
}

function jrSbas(t: T.SbasRecord): string {
  return (
    "{" +
    '"basisnum":' +
    String(t.basisnum) +
    ',"step":' +
    String(t.step) +
    ',"Basis":' +
    jsonFloats(t.basis) +
    "}"
  );
}

function jSbas(c: T.SbasChunk): string {
  return '{"id":"SBAS","records":' + jRecords(c.records.map(jrSbas)) + "}";
}

function jrTrgb(t: T.TrgbRecord): string {
  return (
    "{" +
    '"ToRGB":' +
    jsonFloats(t.toRgb) +
    "}"
  );
}

function jTrgb(c: T.TrgbChunk): string {
  return '{"id":"TRGB","records":' + jRecords(c.records.map(jrTrgb)) + "}";
}

function jrVert(t: T.VertRecord): string {
  return (
    "{" +
    '"tags":' +
    jTags(t.tags) +
    "}"
  );
}

function jVert(c: T.VertChunk): string {
  return '{"id":"VERT","records":' + jRecords(c.records.map(jrVert)) + "}";
}

function jrEdge(t: T.EdgeRecord): string {
  return (
    "{" +
    '"points":' +
    jsonInts(t.points) +
    ',"tags":' +
    jTags(t.tags) +
    "}"
  );
}

function jEdge(c: T.EdgeChunk): string {
  return '{"id":"EDGE","records":' + jRecords(c.records.map(jrEdge)) + "}";
}

function jrSpln(t: T.SplnRecord): string {
  return (
    "{" +
    '"points":' +
    jsonInts(t.points) +
    ',"tags":' +
    jTags(t.tags) +
    "}"
  );
}

function jSpln(c: T.SplnChunk): string {
  return '{"id":"SPLN","records":' + jRecords(c.records.map(jrSpln)) + "}";
}

function jrPrim(t: T.PrimRecord): string {
  return (
    "{" +
    '"tags":' +
    jTags(t.tags) +
    "}"
  );
}

function jPrim(c: T.PrimChunk): string {
  return '{"id":"PRIM","records":' + jRecords(c.records.map(jrPrim)) + "}";
}

function jrHier(t: T.HierRecord): string {
  return (
    "{" +
    '"tags":' +
    jTags(t.tags) +
    "}"
  );
}

function jHier(c: T.HierChunk): string {
  return '{"id":"HIER","records":' + jRecords(c.records.map(jrHier)) + "}";
}

function jrAttr(t: T.AttrRecord): string {
  return (
    "{" +
    '"tags":' +
    jTags(t.tags) +
    "}"
  );
}

function jAttr(c: T.AttrChunk): string {
  return '{"id":"ATTR","records":' + jRecords(c.records.map(jrAttr)) + "}";
}

function jrTxtr(t: T.TxtrRecord): string {
  return (
    "{" +
    '"name":' +
    jsonString(t.name) +
    ',"tags":' +
    jTags(t.tags) +
    "}"
  );
}

function jTxtr(c: T.TxtrChunk): string {
  return '{"id":"TXTR","records":' + jRecords(c.records.map(jrTxtr)) + "}";
}

function jBack(c: T.BackChunk): string {
  return (
    '{"id":"BACK"' +
    ',"tags":' +
    jTags(c.tags) +
    "}"
  );
}

function jrObsv(t: T.ObsvRecord): string {
  return (
    "{" +
    '"tags":' +
    jTags(t.tags) +
    "}"
  );
}

function jObsv(c: T.ObsvChunk): string {
  return '{"id":"OBSV","records":' + jRecords(c.records.map(jrObsv)) + "}";
}

function jrDisp(t: T.DispRecord): string {
  return (
    "{" +
    '"tags":' +
    jTags(t.tags) +
    "}"
  );
}

function jDisp(c: T.DispChunk): string {
  return '{"id":"DISP","records":' + jRecords(c.records.map(jrDisp)) + "}";
}

/** One chunk's line of OB3D-JSON. */
export function chunkToJson(c: T.Chunk): string {
  if ("raw" in c) return '{"id":' + jsonString(c.id) + ',"raw":"' + hexOf(c.raw) + '"}';
  switch (c.id) {
    case "PREF":
      return jPref(c);
    case "MACR":
      return jMacr(c);
    case "SBAS":
      return jSbas(c);
    case "TRGB":
      return jTrgb(c);
    case "VERT":
      return jVert(c);
    case "EDGE":
      return jEdge(c);
    case "SPLN":
      return jSpln(c);
    case "PRIM":
      return jPrim(c);
    case "HIER":
      return jHier(c);
    case "ATTR":
      return jAttr(c);
    case "TXTR":
      return jTxtr(c);
    case "BACK":
      return jBack(c);
    case "OBSV":
      return jObsv(c);
    case "DISP":
      return jDisp(c);
  }
}

/** One record's line of OB3D-JSON; `chunkId` says which chunk's record it is. */
export function recordToJson(chunkId: string, record: AnyRecord): string {
  switch (chunkId) {
    case "MACR":
      return jrMacr(record as T.MacrRecord);
    case "SBAS":
      return jrSbas(record as T.SbasRecord);
    case "TRGB":
      return jrTrgb(record as T.TrgbRecord);
    case "VERT":
      return jrVert(record as T.VertRecord);
    case "EDGE":
      return jrEdge(record as T.EdgeRecord);
    case "SPLN":
      return jrSpln(record as T.SplnRecord);
    case "PRIM":
      return jrPrim(record as T.PrimRecord);
    case "HIER":
      return jrHier(record as T.HierRecord);
    case "ATTR":
      return jrAttr(record as T.AttrRecord);
    case "TXTR":
      return jrTxtr(record as T.TxtrRecord);
    case "OBSV":
      return jrObsv(record as T.ObsvRecord);
    case "DISP":
      return jrDisp(record as T.DispRecord);
    default:
      throw new Error(M.notRecords()[1]);
  }
}

/** The text `toJson` writes for the whole document, in pieces, from the items
 * of `stream`: memory stays that of one record. */
export function* streamToJson(items: Iterable<StreamChunk | StreamRecord>): Generator<string> {
  yield '{"format":"' + FORMAT + '","chunks":[';
  let chunks = 0;
  let records = 0;
  let openRecords = false;
  for (const item of items) {
    if (item.kind === "chunk") {
      if (openRecords) yield records ? "\n]}" : "]}";
      yield chunks ? ",\n" : "\n";
      chunks++;
      records = 0;
      openRecords = item.value === null;
      if (item.value === null) yield '{"id":' + jsonString(item.id) + ',"records":[';
      else yield chunkToJson(item.value);
    } else {
      yield records ? ",\n" : "\n";
      records++;
      yield recordToJson(item.id, item.record);
    }
  }
  if (openRecords) yield records ? "\n]}" : "]}";
  yield chunks ? "\n]}\n" : "]}\n";
}

/** The canonical OB3D-JSON text of a document, ending in a newline. */
export function toJson(doc: T.Document): string {
  const chunks = doc.chunks.map(chunkToJson);
  const body = chunks.length ? "\n" + chunks.join(",\n") + "\n" : "";
  return '{"format":"' + FORMAT + '","chunks":[' + body + "]}\n";
}

// ---------------------------------------------------------------- reading

function jinOb3dName(o: JsonObject, _s: Settings): T.Ob3dName {
  jsonObject(o, ["tag", "name"]);
  return {
    tag: "OB3D_Name",
    name: jsonText(o.get("name"), "name"),
  };
}

function jinOb3dParent(o: JsonObject, _s: Settings): T.Ob3dParent {
  jsonObject(o, ["tag", "parent"]);
  return {
    tag: "OB3D_Parent",
    parent: jsonInt(o.get("parent"), 0, 4294967295, "parent"),
  };
}

function jinOb3dClone(o: JsonObject, _s: Settings): T.Ob3dClone {
  jsonObject(o, ["tag", "clone"]);
  return {
    tag: "OB3D_Clone",
    clone: jsonInt(o.get("clone"), 0, 4294967295, "clone"),
  };
}

function jinOb3dRelSurf(o: JsonObject, _s: Settings): T.Ob3dRelSurf {
  jsonObject(o, ["tag", "relsurf"]);
  return {
    tag: "OB3D_RelSurf",
    relsurf: jsonInt(o.get("relsurf"), 0, 4294967295, "relsurf"),
  };
}

function jinOb3dTimeStamp(o: JsonObject, s: Settings): T.Ob3dTimeStamp {
  jsonObject(o, ["tag", "timestamp"]);
  return {
    tag: "OB3D_TimeStamp",
    timestamp: s.timefloat.fromJson(o.get("timestamp")!, "timestamp"),
  };
}

function jinOb3dCycle(o: JsonObject, s: Settings): T.Ob3dCycle {
  jsonObject(o, ["tag", "start", "length"]);
  return {
    tag: "OB3D_Cycle",
    start: s.timefloat.fromJson(o.get("start")!, "start"),
    length: s.timefloat.fromJson(o.get("length")!, "length"),
  };
}

function jinOb3dInterpolation(o: JsonObject, _s: Settings): T.Ob3dInterpolation {
  jsonObject(o, ["tag", "status"]);
  return {
    tag: "OB3D_Interpolation",
    status: jsonInt(o.get("status"), 0, 4294967295, "status"),
  };
}

function jinOb3dTexture(o: JsonObject, _s: Settings): T.Ob3dTexture {
  jsonObject(o, ["tag", "texture"]);
  return {
    tag: "OB3D_Texture",
    texture: jsonInt(o.get("texture"), 0, 4294967295, "texture"),
  };
}

function jinOb3dScript(o: JsonObject, _s: Settings): T.Ob3dScript {
  jsonObject(o, ["tag", "name"]);
  return {
    tag: "OB3D_Script",
    name: jsonText(o.get("name"), "name"),
  };
}

function jinVertPosition(o: JsonObject, s: Settings): T.VertPosition {
  jsonObject(o, ["tag", "position"]);
  return {
    tag: "VERT_Position",
    position: s.coorfloat.fromJsonList(o.get("position")!, "position", 3),
  };
}

function jinVertVelocity(o: JsonObject, s: Settings): T.VertVelocity {
  jsonObject(o, ["tag", "velocity"]);
  return {
    tag: "VERT_Velocity",
    velocity: s.coorfloat.fromJsonList(o.get("velocity")!, "velocity", 3),
  };
}

function jinSplnBasis(o: JsonObject, _s: Settings): T.SplnBasis {
  jsonObject(o, ["tag", "basisnum"]);
  return {
    tag: "SPLN_Basis",
    basisnum: jsonInt(o.get("basisnum"), 0, 65535, "basisnum"),
  };
}

function jinSplnNurbOrder(o: JsonObject, _s: Settings): T.SplnNurbOrder {
  jsonObject(o, ["tag", "order"]);
  return {
    tag: "SPLN_NURB_Order",
    order: jsonInt(o.get("order"), 0, 65535, "order"),
  };
}

function jinSplnTrimSurf(o: JsonObject, _s: Settings): T.SplnTrimSurf {
  jsonObject(o, ["tag", "trimsurf"]);
  return {
    tag: "SPLN_TrimSurf",
    trimsurf: jsonInt(o.get("trimsurf"), 0, 4294967295, "trimsurf"),
  };
}

function jinSplnNurbKnots(o: JsonObject, s: Settings): T.SplnNurbKnots {
  jsonObject(o, ["tag", "knots"]);
  return {
    tag: "SPLN_NURBKnots",
    knots: s.float.fromJsonList(o.get("knots")!, "knots"),
  };
}

function jinSplnNurbWeights(o: JsonObject, s: Settings): T.SplnNurbWeights {
  jsonObject(o, ["tag", "weights"]);
  return {
    tag: "SPLN_NURBWeights",
    weights: s.coorfloat.fromJsonList(o.get("weights")!, "weights"),
  };
}

function jinPrimPoints(o: JsonObject, _s: Settings): T.PrimPoints {
  jsonObject(o, ["tag", "points"]);
  return {
    tag: "PRIM_Points",
    points: jsonIntList(o.get("points"), 0, 4294967295, "points"),
  };
}

function jinPrimPolySmoothing(o: JsonObject, _s: Settings): T.PrimPolySmoothing {
  jsonObject(o, ["tag", "smoothing"]);
  return {
    tag: "PRIM_PolySmoothing",
    smoothing: jsonInt(o.get("smoothing"), 0, 65535, "smoothing"),
  };
}

function jinPrimSurfBasis(o: JsonObject, _s: Settings): T.PrimSurfBasis {
  jsonObject(o, ["tag", "ubasis", "vbasis"]);
  return {
    tag: "PRIM_SurfBasis",
    ubasis: jsonInt(o.get("ubasis"), 0, 65535, "ubasis"),
    vbasis: jsonInt(o.get("vbasis"), 0, 65535, "vbasis"),
  };
}

function jinPrimNurbOrder(o: JsonObject, _s: Settings): T.PrimNurbOrder {
  jsonObject(o, ["tag", "uorder", "vorder"]);
  return {
    tag: "PRIM_NURBOrder",
    uorder: jsonInt(o.get("uorder"), 0, 65535, "uorder"),
    vorder: jsonInt(o.get("vorder"), 0, 65535, "vorder"),
  };
}

function jinPrimContours(o: JsonObject, _s: Settings): T.PrimContours {
  jsonObject(o, ["tag", "ucon", "vcon"]);
  return {
    tag: "PRIM_Contours",
    ucon: jsonInt(o.get("ucon"), 0, 65535, "ucon"),
    vcon: jsonInt(o.get("vcon"), 0, 65535, "vcon"),
  };
}

function jinPrimNurbKnots(o: JsonObject, s: Settings): T.PrimNurbKnots {
  jsonObject(o, ["tag", "uknots", "vknots"]);
  return {
    tag: "PRIM_NURBKnots",
    uknots: s.float.fromJsonList(o.get("uknots")!, "uknots"),
    vknots: s.float.fromJsonList(o.get("vknots")!, "vknots"),
  };
}

function jinPrimNurbWeights(o: JsonObject, s: Settings): T.PrimNurbWeights {
  jsonObject(o, ["tag", "weights"]);
  return {
    tag: "PRIM_NURBWeights",
    weights: s.coorfloat.fromJsonList(o.get("weights")!, "weights"),
  };
}

function jinPrimTextureSpace(o: JsonObject, s: Settings): T.PrimTextureSpace {
  jsonObject(o, ["tag", "umin", "vmin", "umax", "vmax"]);
  return {
    tag: "PRIM_TextureSpace",
    umin: s.float.fromJson(o.get("umin")!, "umin"),
    vmin: s.float.fromJson(o.get("vmin")!, "vmin"),
    umax: s.float.fromJson(o.get("umax")!, "umax"),
    vmax: s.float.fromJson(o.get("vmax")!, "vmax"),
  };
}

function jinPrimRectangularSolid(o: JsonObject, _s: Settings): T.PrimRectangularSolid {
  jsonObject(o, ["tag"]);
  return {
    tag: "PRIM_RectangularSolid",
  };
}

function jinPrimEllipsoid(o: JsonObject, _s: Settings): T.PrimEllipsoid {
  jsonObject(o, ["tag"]);
  return {
    tag: "PRIM_Ellipsoid",
  };
}

function jinPrimPrism(o: JsonObject, _s: Settings): T.PrimPrism {
  jsonObject(o, ["tag", "hierindex"]);
  return {
    tag: "PRIM_Prism",
    hierindex: jsonInt(o.get("hierindex"), 0, 4294967295, "hierindex"),
  };
}

function jinPrimSurfaceRevolution(o: JsonObject, s: Settings): T.PrimSurfaceRevolution {
  jsonObject(o, ["tag", "axis", "anglerev"]);
  return {
    tag: "PRIM_SurfaceRevolution",
    axis: jsonInt(o.get("axis"), 0, 65535, "axis"),
    anglerev: s.float.fromJson(o.get("anglerev")!, "anglerev"),
  };
}

function jinPrimSemiInfiniteSpace(o: JsonObject, s: Settings): T.PrimSemiInfiniteSpace {
  jsonObject(o, ["tag", "vec1", "vec2"]);
  return {
    tag: "PRIM_SemiInfiniteSpace",
    vec1: s.coorfloat.fromJsonList(o.get("vec1")!, "vec1", 3),
    vec2: s.coorfloat.fromJsonList(o.get("vec2")!, "vec2", 3),
  };
}

function jinPrimRiSphere(o: JsonObject, s: Settings): T.PrimRiSphere {
  jsonObject(o, ["tag", "radius", "zmin", "zmax", "thetamax"]);
  return {
    tag: "PRIM_RiSphere",
    radius: s.coorfloat.fromJson(o.get("radius")!, "radius"),
    zmin: s.coorfloat.fromJson(o.get("zmin")!, "zmin"),
    zmax: s.coorfloat.fromJson(o.get("zmax")!, "zmax"),
    thetamax: s.float.fromJson(o.get("thetamax")!, "thetamax"),
  };
}

function jinPrimRiCone(o: JsonObject, s: Settings): T.PrimRiCone {
  jsonObject(o, ["tag", "radius", "height", "thetamax"]);
  return {
    tag: "PRIM_RiCone",
    radius: s.coorfloat.fromJson(o.get("radius")!, "radius"),
    height: s.coorfloat.fromJson(o.get("height")!, "height"),
    thetamax: s.float.fromJson(o.get("thetamax")!, "thetamax"),
  };
}

function jinPrimRiDisk(o: JsonObject, s: Settings): T.PrimRiDisk {
  jsonObject(o, ["tag", "radius", "height", "thetamax"]);
  return {
    tag: "PRIM_RiDisk",
    radius: s.coorfloat.fromJson(o.get("radius")!, "radius"),
    height: s.coorfloat.fromJson(o.get("height")!, "height"),
    thetamax: s.float.fromJson(o.get("thetamax")!, "thetamax"),
  };
}

function jinPrimRiCylinder(o: JsonObject, s: Settings): T.PrimRiCylinder {
  jsonObject(o, ["tag", "radius", "zmin", "zmax", "thetamax"]);
  return {
    tag: "PRIM_RiCylinder",
    radius: s.coorfloat.fromJson(o.get("radius")!, "radius"),
    zmin: s.coorfloat.fromJson(o.get("zmin")!, "zmin"),
    zmax: s.coorfloat.fromJson(o.get("zmax")!, "zmax"),
    thetamax: s.float.fromJson(o.get("thetamax")!, "thetamax"),
  };
}

function jinPrimHyperboloid(o: JsonObject, s: Settings): T.PrimHyperboloid {
  jsonObject(o, ["tag", "point1", "point2", "thetamax"]);
  return {
    tag: "PRIM_Hyperboloid",
    point1: s.coorfloat.fromJsonList(o.get("point1")!, "point1", 3),
    point2: s.coorfloat.fromJsonList(o.get("point2")!, "point2", 3),
    thetamax: s.float.fromJson(o.get("thetamax")!, "thetamax"),
  };
}

function jinPrimRiParaboloid(o: JsonObject, s: Settings): T.PrimRiParaboloid {
  jsonObject(o, ["tag", "radiusmax", "zmin", "zmax", "thetamax"]);
  return {
    tag: "PRIM_RiParaboloid",
    radiusmax: s.coorfloat.fromJson(o.get("radiusmax")!, "radiusmax"),
    zmin: s.coorfloat.fromJson(o.get("zmin")!, "zmin"),
    zmax: s.coorfloat.fromJson(o.get("zmax")!, "zmax"),
    thetamax: s.float.fromJson(o.get("thetamax")!, "thetamax"),
  };
}

function jinPrimRiTorus(o: JsonObject, s: Settings): T.PrimRiTorus {
  jsonObject(o, ["tag", "majorrad", "minorrad", "phimin", "phimax", "thetamax"]);
  return {
    tag: "PRIM_RiTorus",
    majorrad: s.coorfloat.fromJson(o.get("majorrad")!, "majorrad"),
    minorrad: s.coorfloat.fromJson(o.get("minorrad")!, "minorrad"),
    phimin: s.coorfloat.fromJson(o.get("phimin")!, "phimin"),
    phimax: s.coorfloat.fromJson(o.get("phimax")!, "phimax"),
    thetamax: s.float.fromJson(o.get("thetamax")!, "thetamax"),
  };
}

function jinHierType(o: JsonObject, _s: Settings): T.HierType {
  jsonObject(o, ["tag", "type"]);
  return {
    tag: "HIER_Type",
    type: jsonInt(o.get("type"), 0, 4294967295, "type"),
  };
}

function jinHierCustomTypeName(o: JsonObject, _s: Settings): T.HierCustomTypeName {
  jsonObject(o, ["tag", "name"]);
  return {
    tag: "HIER_CustomTypeName",
    name: jsonText(o.get("name"), "name"),
  };
}

function jinHierHierStatus(o: JsonObject, _s: Settings): T.HierHierStatus {
  jsonObject(o, ["tag", "status"]);
  return {
    tag: "HIER_HierStatus",
    status: jsonInt(o.get("status"), 0, 4294967295, "status"),
  };
}

function jinHierBoundingBox(o: JsonObject, s: Settings): T.HierBoundingBox {
  jsonObject(o, ["tag", "low", "high"]);
  return {
    tag: "HIER_BoundingBox",
    low: s.float.fromJsonList(o.get("low")!, "low", 3),
    high: s.float.fromJsonList(o.get("high")!, "high", 3),
  };
}

function jinHierLampType(o: JsonObject, _s: Settings): T.HierLampType {
  jsonObject(o, ["tag", "lamptype"]);
  return {
    tag: "HIER_LampType",
    lamptype: jsonInt(o.get("lamptype"), 0, 65535, "lamptype"),
  };
}

function jinHierSize(o: JsonObject, s: Settings): T.HierSize {
  jsonObject(o, ["tag", "size"]);
  return {
    tag: "HIER_Size",
    size: s.coorfloat.fromJsonList(o.get("size")!, "size", 3),
  };
}

function jinHierShear(o: JsonObject, s: Settings): T.HierShear {
  jsonObject(o, ["tag", "shear"]);
  return {
    tag: "HIER_Shear",
    shear: s.coorfloat.fromJsonList(o.get("shear")!, "shear", 6),
  };
}

function jinHierLocalOrigin(o: JsonObject, s: Settings): T.HierLocalOrigin {
  jsonObject(o, ["tag", "locorig"]);
  return {
    tag: "HIER_LocalOrigin",
    locorig: s.coorfloat.fromJsonList(o.get("locorig")!, "locorig", 3),
  };
}

function jinHierVelocity(o: JsonObject, s: Settings): T.HierVelocity {
  jsonObject(o, ["tag", "velocity"]);
  return {
    tag: "HIER_Velocity",
    velocity: s.coorfloat.fromJsonList(o.get("velocity")!, "velocity", 3),
  };
}

function jinHierAxes(o: JsonObject, s: Settings): T.HierAxes {
  jsonObject(o, ["tag", "axes"]);
  return {
    tag: "HIER_Axes",
    axes: s.coorfloat.fromJsonList(o.get("axes")!, "axes", 9),
  };
}

function jinHierYprAngles(o: JsonObject, s: Settings): T.HierYprAngles {
  jsonObject(o, ["tag", "yprang"]);
  return {
    tag: "HIER_YPRAngles",
    yprang: s.float.fromJsonList(o.get("yprang")!, "yprang", 3),
  };
}

function jinHierXyzAngles(o: JsonObject, s: Settings): T.HierXyzAngles {
  jsonObject(o, ["tag", "xyzang"]);
  return {
    tag: "HIER_XYZAngles",
    xyzang: s.float.fromJsonList(o.get("xyzang")!, "xyzang", 3),
  };
}

function jinHierTranslate(o: JsonObject, s: Settings): T.HierTranslate {
  jsonObject(o, ["tag", "trans"]);
  return {
    tag: "HIER_Translate",
    trans: s.coorfloat.fromJsonList(o.get("trans")!, "trans", 3),
  };
}

function jinHierRelYprAngles(o: JsonObject, s: Settings): T.HierRelYprAngles {
  jsonObject(o, ["tag", "yprang"]);
  return {
    tag: "HIER_RelYPRAngles",
    yprang: s.float.fromJsonList(o.get("yprang")!, "yprang", 3),
  };
}

function jinHierRelXyzAngles(o: JsonObject, s: Settings): T.HierRelXyzAngles {
  jsonObject(o, ["tag", "xyzang"]);
  return {
    tag: "HIER_RelXYZAngles",
    xyzang: s.float.fromJsonList(o.get("xyzang")!, "xyzang", 3),
  };
}

function jinObsvObserverHierarchy(o: JsonObject, _s: Settings): T.ObsvObserverHierarchy {
  jsonObject(o, ["tag", "index"]);
  return {
    tag: "OBSV_ObserverHierarchy",
    index: jsonInt(o.get("index"), 0, 4294967295, "index"),
  };
}

function jinObsvTargetHierarchy(o: JsonObject, _s: Settings): T.ObsvTargetHierarchy {
  jsonObject(o, ["tag", "index"]);
  return {
    tag: "OBSV_TargetHierarchy",
    index: jsonInt(o.get("index"), 0, 4294967295, "index"),
  };
}

function jinObsvObserver(o: JsonObject, s: Settings): T.ObsvObserver {
  jsonObject(o, ["tag", "Observer"]);
  return {
    tag: "OBSV_Observer",
    observer: s.coorfloat.fromJsonList(o.get("Observer")!, "Observer", 3),
  };
}

function jinObsvTarget(o: JsonObject, s: Settings): T.ObsvTarget {
  jsonObject(o, ["tag", "Target"]);
  return {
    tag: "OBSV_Target",
    target: s.coorfloat.fromJsonList(o.get("Target")!, "Target", 3),
  };
}

function jinObsvDistance(o: JsonObject, s: Settings): T.ObsvDistance {
  jsonObject(o, ["tag", "Distance"]);
  return {
    tag: "OBSV_Distance",
    distance: s.coorfloat.fromJsonList(o.get("Distance")!, "Distance", 3),
  };
}

function jinObsvOrientation(o: JsonObject, s: Settings): T.ObsvOrientation {
  jsonObject(o, ["tag", "yprang"]);
  return {
    tag: "OBSV_Orientation",
    yprang: s.float.fromJsonList(o.get("yprang")!, "yprang", 3),
  };
}

function jinObsvTilt(o: JsonObject, s: Settings): T.ObsvTilt {
  jsonObject(o, ["tag", "tilt"]);
  return {
    tag: "OBSV_Tilt",
    tilt: s.float.fromJson(o.get("tilt")!, "tilt"),
  };
}

function jinObsvFieldOfView(o: JsonObject, s: Settings): T.ObsvFieldOfView {
  jsonObject(o, ["tag", "fieldofview"]);
  return {
    tag: "OBSV_FieldofView",
    fieldofview: s.float.fromJson(o.get("fieldofview")!, "fieldofview"),
  };
}

function jinObsvRecordingMedium(o: JsonObject, s: Settings): T.ObsvRecordingMedium {
  jsonObject(o, ["tag", "recwidth", "recheight"]);
  return {
    tag: "OBSV_RecordingMedium",
    recwidth: s.float.fromJson(o.get("recwidth")!, "recwidth"),
    recheight: s.float.fromJson(o.get("recheight")!, "recheight"),
  };
}

function jinObsvFocalLength(o: JsonObject, s: Settings): T.ObsvFocalLength {
  jsonObject(o, ["tag", "FocalLength"]);
  return {
    tag: "OBSV_FocalLength",
    focalLength: s.float.fromJson(o.get("FocalLength")!, "FocalLength"),
  };
}

function jinObsvAperture(o: JsonObject, s: Settings): T.ObsvAperture {
  jsonObject(o, ["tag", "aperture"]);
  return {
    tag: "OBSV_Aperture",
    aperture: s.float.fromJson(o.get("aperture")!, "aperture"),
  };
}

function jinObsvStopNumber(o: JsonObject, s: Settings): T.ObsvStopNumber {
  jsonObject(o, ["tag", "stopnum"]);
  return {
    tag: "OBSV_StopNumber",
    stopnum: s.float.fromJson(o.get("stopnum")!, "stopnum"),
  };
}

function jinObsvShutterSpeed(o: JsonObject, s: Settings): T.ObsvShutterSpeed {
  jsonObject(o, ["tag", "shutspeed"]);
  return {
    tag: "OBSV_ShutterSpeed",
    shutspeed: s.float.fromJson(o.get("shutspeed")!, "shutspeed"),
  };
}

function jinObsvSeparation(o: JsonObject, s: Settings): T.ObsvSeparation {
  jsonObject(o, ["tag", "separation"]);
  return {
    tag: "OBSV_Separation",
    separation: s.float.fromJson(o.get("separation")!, "separation"),
  };
}

function jinDispWindowParms(o: JsonObject, _s: Settings): T.DispWindowParms {
  jsonObject(o, ["tag", "left", "top", "width", "height"]);
  return {
    tag: "DISP_WindowParms",
    left: jsonInt(o.get("left"), -32768, 32767, "left"),
    top: jsonInt(o.get("top"), -32768, 32767, "top"),
    width: jsonInt(o.get("width"), -32768, 32767, "width"),
    height: jsonInt(o.get("height"), -32768, 32767, "height"),
  };
}

function jinDispViewStatus(o: JsonObject, _s: Settings): T.DispViewStatus {
  jsonObject(o, ["tag", "viewstatus"]);
  return {
    tag: "DISP_ViewStatus",
    viewstatus: jsonInt(o.get("viewstatus"), 0, 4294967295, "viewstatus"),
  };
}

function jinDispFrameRate(o: JsonObject, s: Settings): T.DispFrameRate {
  jsonObject(o, ["tag", "framerate"]);
  return {
    tag: "DISP_FrameRate",
    framerate: s.float.fromJson(o.get("framerate")!, "framerate"),
  };
}

function jinBackGroundTexture(o: JsonObject, _s: Settings): T.BackGroundTexture {
  jsonObject(o, ["tag", "texindex"]);
  return {
    tag: "BACK_GroundTexture",
    texindex: jsonInt(o.get("texindex"), 0, 4294967295, "texindex"),
  };
}

function jinBackSkyTexture(o: JsonObject, _s: Settings): T.BackSkyTexture {
  jsonObject(o, ["tag", "texindex"]);
  return {
    tag: "BACK_SkyTexture",
    texindex: jsonInt(o.get("texindex"), 0, 4294967295, "texindex"),
  };
}

function jinBackEnviroTexture(o: JsonObject, _s: Settings): T.BackEnviroTexture {
  jsonObject(o, ["tag", "texindex"]);
  return {
    tag: "BACK_EnviroTexture",
    texindex: jsonInt(o.get("texindex"), 0, 4294967295, "texindex"),
  };
}

function jinAttrColourSize(o: JsonObject, _s: Settings): T.AttrColourSize {
  jsonObject(o, ["tag", "cols"]);
  return {
    tag: "ATTR_ColourSize",
    cols: jsonInt(o.get("cols"), 0, 65535, "cols"),
  };
}

function jinAttrDiffuse(o: JsonObject, s: Settings): T.AttrDiffuse {
  jsonObject(o, ["tag", "diffuse"]);
  return {
    tag: "ATTR_Diffuse",
    diffuse: s.attfloat.fromJsonList(o.get("diffuse")!, "diffuse"),
  };
}

function jinAttrReflect(o: JsonObject, s: Settings): T.AttrReflect {
  jsonObject(o, ["tag", "reflect"]);
  return {
    tag: "ATTR_Reflect",
    reflect: s.attfloat.fromJsonList(o.get("reflect")!, "reflect"),
  };
}

function jinAttrTransmit(o: JsonObject, s: Settings): T.AttrTransmit {
  jsonObject(o, ["tag", "transmit"]);
  return {
    tag: "ATTR_Transmit",
    transmit: s.attfloat.fromJsonList(o.get("transmit")!, "transmit"),
  };
}

function jinAttrAmbient(o: JsonObject, s: Settings): T.AttrAmbient {
  jsonObject(o, ["tag", "ambient"]);
  return {
    tag: "ATTR_Ambient",
    ambient: s.attfloat.fromJsonList(o.get("ambient")!, "ambient"),
  };
}

function jinAttrIllumin(o: JsonObject, s: Settings): T.AttrIllumin {
  jsonObject(o, ["tag", "illumin"]);
  return {
    tag: "ATTR_Illumin",
    illumin: s.attfloat.fromJsonList(o.get("illumin")!, "illumin"),
  };
}

function jinAttrOpacity(o: JsonObject, s: Settings): T.AttrOpacity {
  jsonObject(o, ["tag", "opacity"]);
  return {
    tag: "ATTR_Opacity",
    opacity: s.attfloat.fromJson(o.get("opacity")!, "opacity"),
  };
}

function jinAttrIndexRefract(o: JsonObject, s: Settings): T.AttrIndexRefract {
  jsonObject(o, ["tag", "indexref"]);
  return {
    tag: "ATTR_IndexRefract",
    indexref: s.float.fromJsonList(o.get("indexref")!, "indexref"),
  };
}

function jinAttrSpecHighLight(o: JsonObject, s: Settings): T.AttrSpecHighLight {
  jsonObject(o, ["tag", "specularpercent", "roughness"]);
  return {
    tag: "ATTR_SpecHighLight",
    specularpercent: s.attfloat.fromJson(o.get("specularpercent")!, "specularpercent"),
    roughness: s.attfloat.fromJson(o.get("roughness")!, "roughness"),
  };
}

function jinAttrPhongHighLight(o: JsonObject, s: Settings): T.AttrPhongHighLight {
  jsonObject(o, ["tag", "phongpercent", "phongsize"]);
  return {
    tag: "ATTR_PhongHighLight",
    phongpercent: s.attfloat.fromJson(o.get("phongpercent")!, "phongpercent"),
    phongsize: s.attfloat.fromJson(o.get("phongsize")!, "phongsize"),
  };
}

function jinAttrHighlightColour(o: JsonObject, s: Settings): T.AttrHighlightColour {
  jsonObject(o, ["tag", "highlight"]);
  return {
    tag: "ATTR_HighlightColour",
    highlight: s.attfloat.fromJsonList(o.get("highlight")!, "highlight"),
  };
}

function jinAttrLightIntensity(o: JsonObject, s: Settings): T.AttrLightIntensity {
  jsonObject(o, ["tag", "intensity"]);
  return {
    tag: "ATTR_LightIntensity",
    intensity: s.attfloat.fromJson(o.get("intensity")!, "intensity"),
  };
}

function jinAttrLightDirection(o: JsonObject, s: Settings): T.AttrLightDirection {
  jsonObject(o, ["tag", "dir"]);
  return {
    tag: "ATTR_LightDirection",
    dir: s.coorfloat.fromJsonList(o.get("dir")!, "dir", 3),
  };
}

function jinAttrConeLight(o: JsonObject, s: Settings): T.AttrConeLight {
  jsonObject(o, ["tag", "coneangle", "conedeltaangle", "beamdistrib"]);
  return {
    tag: "ATTR_ConeLight",
    coneangle: s.float.fromJson(o.get("coneangle")!, "coneangle"),
    conedeltaangle: s.float.fromJson(o.get("conedeltaangle")!, "conedeltaangle"),
    beamdistrib: s.float.fromJson(o.get("beamdistrib")!, "beamdistrib"),
  };
}

function jinAttrAreaLight(o: JsonObject, _s: Settings): T.AttrAreaLight {
  jsonObject(o, ["tag", "width", "height"]);
  return {
    tag: "ATTR_AreaLight",
    width: jsonInt(o.get("width"), 0, 65535, "width"),
    height: jsonInt(o.get("height"), 0, 65535, "height"),
  };
}

function jinAttrFog(o: JsonObject, s: Settings): T.AttrFog {
  jsonObject(o, ["tag", "col", "mindist"]);
  return {
    tag: "ATTR_Fog",
    col: s.attfloat.fromJsonList(o.get("col")!, "col"),
    mindist: s.float.fromJson(o.get("mindist")!, "mindist"),
  };
}

function jinAttrDepthCue(o: JsonObject, s: Settings): T.AttrDepthCue {
  jsonObject(o, ["tag", "col", "mindist", "maxdist"]);
  return {
    tag: "ATTR_DepthCue",
    col: s.attfloat.fromJsonList(o.get("col")!, "col"),
    mindist: s.float.fromJson(o.get("mindist")!, "mindist"),
    maxdist: s.float.fromJson(o.get("maxdist")!, "maxdist"),
  };
}

function jinAttrEnvironIllumin(o: JsonObject, s: Settings): T.AttrEnvironIllumin {
  jsonObject(o, ["tag", "illum"]);
  return {
    tag: "ATTR_EnvironIllumin",
    illum: s.attfloat.fromJsonList(o.get("illum")!, "illum"),
  };
}

function jinAttrEnvIndexRefract(o: JsonObject, s: Settings): T.AttrEnvIndexRefract {
  jsonObject(o, ["tag", "index"]);
  return {
    tag: "ATTR_EnvIndexRefract",
    index: s.float.fromJson(o.get("index")!, "index"),
  };
}

function jinTxtrDefault(o: JsonObject, _s: Settings): T.TxtrDefault {
  jsonObject(o, ["tag", "attindex"]);
  return {
    tag: "TXTR_Default",
    attindex: jsonInt(o.get("attindex"), 0, 4294967295, "attindex"),
  };
}

function jinTxtrRenderType(o: JsonObject, _s: Settings): T.TxtrRenderType {
  jsonObject(o, ["tag", "rendertype"]);
  return {
    tag: "TXTR_RenderType",
    rendertype: jsonInt(o.get("rendertype"), 0, 4294967295, "rendertype"),
  };
}

function jinTxtrSpace(o: JsonObject, _s: Settings): T.TxtrSpace {
  jsonObject(o, ["tag", "size"]);
  return {
    tag: "TXTR_Space",
    size: jsonInt(o.get("size"), 0, 65535, "size"),
  };
}

function jinTxtrBoundingBox(o: JsonObject, s: Settings): T.TxtrBoundingBox {
  jsonObject(o, ["tag", "low", "high"]);
  return {
    tag: "TXTR_BoundingBox",
    low: s.coorfloat.fromJsonList(o.get("low")!, "low"),
    high: s.coorfloat.fromJsonList(o.get("high")!, "high"),
  };
}

function jinTxtrCenter(o: JsonObject, s: Settings): T.TxtrCenter {
  jsonObject(o, ["tag", "cen"]);
  return {
    tag: "TXTR_Center",
    cen: s.coorfloat.fromJsonList(o.get("cen")!, "cen"),
  };
}

function jinTxtrBitMap(o: JsonObject, _s: Settings): T.TxtrBitMap {
  jsonObject(o, ["tag", "name", "channel"]);
  return {
    tag: "TXTR_BitMap",
    name: jsonText(o.get("name"), "name"),
    channel: jsonInt(o.get("channel"), 0, 65535, "channel"),
  };
}

function jinTxtrChecker(o: JsonObject, s: Settings): T.TxtrChecker {
  jsonObject(o, ["tag", "scale", "att"]);
  return {
    tag: "TXTR_Checker",
    scale: s.coorfloat.fromJsonList(o.get("scale")!, "scale"),
    att: jsonIntList(o.get("att"), 0, 4294967295, "att", 2),
  };
}

function jinTxtrGradient(o: JsonObject, _s: Settings): T.TxtrGradient {
  jsonObject(o, ["tag", "att"]);
  return {
    tag: "TXTR_Gradient",
    att: jsonIntList(o.get("att"), 0, 4294967295, "att"),
  };
}

function jinTxtrBrick(o: JsonObject, s: Settings): T.TxtrBrick {
  jsonObject(o, ["tag", "mortscale", "scale", "attindex"]);
  return {
    tag: "TXTR_Brick",
    mortscale: s.coorfloat.fromJson(o.get("mortscale")!, "mortscale"),
    scale: s.coorfloat.fromJsonList(o.get("scale")!, "scale"),
    attindex: jsonIntList(o.get("attindex"), 0, 4294967295, "attindex", 2),
  };
}

function jinTxtrWood(o: JsonObject, s: Settings): T.TxtrWood {
  jsonObject(o, ["tag", "ringscale", "lightcolour", "darkcolour"]);
  return {
    tag: "TXTR_Wood",
    ringscale: s.float.fromJson(o.get("ringscale")!, "ringscale"),
    lightcolour: jsonInt(o.get("lightcolour"), 0, 4294967295, "lightcolour"),
    darkcolour: jsonInt(o.get("darkcolour"), 0, 4294967295, "darkcolour"),
  };
}

function jinTxtrWave(o: JsonObject, s: Settings): T.TxtrWave {
  jsonObject(o, ["tag", "displacement", "phase", "amplitude", "wavelength", "damping"]);
  return {
    tag: "TXTR_Wave",
    displacement: jsonInt(o.get("displacement"), -32768, 32767, "displacement"),
    phase: s.float.fromJson(o.get("phase")!, "phase"),
    amplitude: s.float.fromJson(o.get("amplitude")!, "amplitude"),
    wavelength: s.float.fromJson(o.get("wavelength")!, "wavelength"),
    damping: s.float.fromJson(o.get("damping")!, "damping"),
  };
}

function jinTxtrBumpMap(o: JsonObject, s: Settings): T.TxtrBumpMap {
  jsonObject(o, ["tag", "minheight", "maxheight"]);
  return {
    tag: "TXTR_BumpMap",
    minheight: s.float.fromJson(o.get("minheight")!, "minheight"),
    maxheight: s.float.fromJson(o.get("maxheight")!, "maxheight"),
  };
}

const TAG_FROM_JSON = new Map<string, (o: JsonObject, s: Settings) => T.Tag>([
  ["OB3D_Name", jinOb3dName],
  ["OB3D_Parent", jinOb3dParent],
  ["OB3D_Clone", jinOb3dClone],
  ["OB3D_RelSurf", jinOb3dRelSurf],
  ["OB3D_TimeStamp", jinOb3dTimeStamp],
  ["OB3D_Cycle", jinOb3dCycle],
  ["OB3D_Interpolation", jinOb3dInterpolation],
  ["OB3D_Texture", jinOb3dTexture],
  ["OB3D_Script", jinOb3dScript],
  ["VERT_Position", jinVertPosition],
  ["VERT_Velocity", jinVertVelocity],
  ["SPLN_Basis", jinSplnBasis],
  ["SPLN_NURB_Order", jinSplnNurbOrder],
  ["SPLN_TrimSurf", jinSplnTrimSurf],
  ["SPLN_NURBKnots", jinSplnNurbKnots],
  ["SPLN_NURBWeights", jinSplnNurbWeights],
  ["PRIM_Points", jinPrimPoints],
  ["PRIM_PolySmoothing", jinPrimPolySmoothing],
  ["PRIM_SurfBasis", jinPrimSurfBasis],
  ["PRIM_NURBOrder", jinPrimNurbOrder],
  ["PRIM_Contours", jinPrimContours],
  ["PRIM_NURBKnots", jinPrimNurbKnots],
  ["PRIM_NURBWeights", jinPrimNurbWeights],
  ["PRIM_TextureSpace", jinPrimTextureSpace],
  ["PRIM_RectangularSolid", jinPrimRectangularSolid],
  ["PRIM_Ellipsoid", jinPrimEllipsoid],
  ["PRIM_Prism", jinPrimPrism],
  ["PRIM_SurfaceRevolution", jinPrimSurfaceRevolution],
  ["PRIM_SemiInfiniteSpace", jinPrimSemiInfiniteSpace],
  ["PRIM_RiSphere", jinPrimRiSphere],
  ["PRIM_RiCone", jinPrimRiCone],
  ["PRIM_RiDisk", jinPrimRiDisk],
  ["PRIM_RiCylinder", jinPrimRiCylinder],
  ["PRIM_Hyperboloid", jinPrimHyperboloid],
  ["PRIM_RiParaboloid", jinPrimRiParaboloid],
  ["PRIM_RiTorus", jinPrimRiTorus],
  ["HIER_Type", jinHierType],
  ["HIER_CustomTypeName", jinHierCustomTypeName],
  ["HIER_HierStatus", jinHierHierStatus],
  ["HIER_BoundingBox", jinHierBoundingBox],
  ["HIER_LampType", jinHierLampType],
  ["HIER_Size", jinHierSize],
  ["HIER_Shear", jinHierShear],
  ["HIER_LocalOrigin", jinHierLocalOrigin],
  ["HIER_Velocity", jinHierVelocity],
  ["HIER_Axes", jinHierAxes],
  ["HIER_YPRAngles", jinHierYprAngles],
  ["HIER_XYZAngles", jinHierXyzAngles],
  ["HIER_Translate", jinHierTranslate],
  ["HIER_RelYPRAngles", jinHierRelYprAngles],
  ["HIER_RelXYZAngles", jinHierRelXyzAngles],
  ["OBSV_ObserverHierarchy", jinObsvObserverHierarchy],
  ["OBSV_TargetHierarchy", jinObsvTargetHierarchy],
  ["OBSV_Observer", jinObsvObserver],
  ["OBSV_Target", jinObsvTarget],
  ["OBSV_Distance", jinObsvDistance],
  ["OBSV_Orientation", jinObsvOrientation],
  ["OBSV_Tilt", jinObsvTilt],
  ["OBSV_FieldofView", jinObsvFieldOfView],
  ["OBSV_RecordingMedium", jinObsvRecordingMedium],
  ["OBSV_FocalLength", jinObsvFocalLength],
  ["OBSV_Aperture", jinObsvAperture],
  ["OBSV_StopNumber", jinObsvStopNumber],
  ["OBSV_ShutterSpeed", jinObsvShutterSpeed],
  ["OBSV_Separation", jinObsvSeparation],
  ["DISP_WindowParms", jinDispWindowParms],
  ["DISP_ViewStatus", jinDispViewStatus],
  ["DISP_FrameRate", jinDispFrameRate],
  ["BACK_GroundTexture", jinBackGroundTexture],
  ["BACK_SkyTexture", jinBackSkyTexture],
  ["BACK_EnviroTexture", jinBackEnviroTexture],
  ["ATTR_ColourSize", jinAttrColourSize],
  ["ATTR_Diffuse", jinAttrDiffuse],
  ["ATTR_Reflect", jinAttrReflect],
  ["ATTR_Transmit", jinAttrTransmit],
  ["ATTR_Ambient", jinAttrAmbient],
  ["ATTR_Illumin", jinAttrIllumin],
  ["ATTR_Opacity", jinAttrOpacity],
  ["ATTR_IndexRefract", jinAttrIndexRefract],
  ["ATTR_SpecHighLight", jinAttrSpecHighLight],
  ["ATTR_PhongHighLight", jinAttrPhongHighLight],
  ["ATTR_HighlightColour", jinAttrHighlightColour],
  ["ATTR_LightIntensity", jinAttrLightIntensity],
  ["ATTR_LightDirection", jinAttrLightDirection],
  ["ATTR_ConeLight", jinAttrConeLight],
  ["ATTR_AreaLight", jinAttrAreaLight],
  ["ATTR_Fog", jinAttrFog],
  ["ATTR_DepthCue", jinAttrDepthCue],
  ["ATTR_EnvironIllumin", jinAttrEnvironIllumin],
  ["ATTR_EnvIndexRefract", jinAttrEnvIndexRefract],
  ["TXTR_Default", jinTxtrDefault],
  ["TXTR_RenderType", jinTxtrRenderType],
  ["TXTR_Space", jinTxtrSpace],
  ["TXTR_BoundingBox", jinTxtrBoundingBox],
  ["TXTR_Center", jinTxtrCenter],
  ["TXTR_BitMap", jinTxtrBitMap],
  ["TXTR_Checker", jinTxtrChecker],
  ["TXTR_Gradient", jinTxtrGradient],
  ["TXTR_Brick", jinTxtrBrick],
  ["TXTR_Wood", jinTxtrWood],
  ["TXTR_Wave", jinTxtrWave],
  ["TXTR_BumpMap", jinTxtrBumpMap],
]);

function jinTags(token: Json | undefined, s: Settings): T.Tag[] {
  return jsonList(token, "tags").map((item, j) => {
    try {
      if (!(item instanceof Map) || typeof item.get("tag") !== "string") throw new ModelProblem(M.jsonTagObject()[1]);
      const name = item.get("tag") as string;
      const parse = TAG_FROM_JSON.get(name);
      if (parse === undefined) throw new ModelProblem(M.jsonTagUndefined(shownValue(name))[1]);
      return parse(item, s);
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/tags/${j}`) : p;
    }
  });
}

function jinPref(o: JsonObject, _s: Settings): T.PrefChunk {
  jsonObject(o, ["id", "Prefs"]);
  return {
    id: "PREF",
    prefs: jsonText(o.get("Prefs"), "Prefs"),
  };
}

function jinMacr(o: JsonObject, _s: Settings): T.MacrChunk {
  jsonObject(o, ["id", "records"]);
  const records = jsonList(o.get("records"), "records").map((item, i): T.MacrRecord => {
    try {
      const t = jsonObject(item, ["name", "Macro"]);
      return {
        name: jsonText(t.get("name"), "name"),
        macro: jsonText(t.get("Macro"), "Macro"),
      };
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
  return { id: "MACR", records };
}

function jinSbas(o: JsonObject, s: Settings): T.SbasChunk {
  jsonObject(o, ["id", "records"]);
  const records = jsonList(o.get("records"), "records").map((item, i): T.SbasRecord => {
    try {
      const t = jsonObject(item, ["basisnum", "step", "Basis"]);
      return {
        basisnum: jsonInt(t.get("basisnum"), 0, 65535, "basisnum"),
        step: jsonInt(t.get("step"), 0, 65535, "step"),
        basis: s.coorfloat.fromJsonList(t.get("Basis")!, "Basis", 16),
      };
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
  return { id: "SBAS", records };
}

function jinTrgb(o: JsonObject, s: Settings): T.TrgbChunk {
  jsonObject(o, ["id", "records"]);
  const records = jsonList(o.get("records"), "records").map((item, i): T.TrgbRecord => {
    try {
      const t = jsonObject(item, ["ToRGB"]);
      return {
        toRgb: s.float.fromJsonList(t.get("ToRGB")!, "ToRGB"),
      };
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
  return { id: "TRGB", records };
}

function jinVert(o: JsonObject, s: Settings): T.VertChunk {
  jsonObject(o, ["id", "records"]);
  const records = jsonList(o.get("records"), "records").map((item, i): T.VertRecord => {
    try {
      const t = jsonObject(item, ["tags"]);
      return {
        tags: jinTags(t.get("tags"), s),
      };
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
  return { id: "VERT", records };
}

function jinEdge(o: JsonObject, s: Settings): T.EdgeChunk {
  jsonObject(o, ["id", "records"]);
  const records = jsonList(o.get("records"), "records").map((item, i): T.EdgeRecord => {
    try {
      const t = jsonObject(item, ["points", "tags"]);
      return {
        points: jsonIntList(t.get("points"), 0, 4294967295, "points", 2),
        tags: jinTags(t.get("tags"), s),
      };
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
  return { id: "EDGE", records };
}

function jinSpln(o: JsonObject, s: Settings): T.SplnChunk {
  jsonObject(o, ["id", "records"]);
  const records = jsonList(o.get("records"), "records").map((item, i): T.SplnRecord => {
    try {
      const t = jsonObject(item, ["points", "tags"]);
      return {
        points: jsonIntList(t.get("points"), 0, 4294967295, "points"),
        tags: jinTags(t.get("tags"), s),
      };
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
  return { id: "SPLN", records };
}

function jinPrim(o: JsonObject, s: Settings): T.PrimChunk {
  jsonObject(o, ["id", "records"]);
  const records = jsonList(o.get("records"), "records").map((item, i): T.PrimRecord => {
    try {
      const t = jsonObject(item, ["tags"]);
      return {
        tags: jinTags(t.get("tags"), s),
      };
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
  return { id: "PRIM", records };
}

function jinHier(o: JsonObject, s: Settings): T.HierChunk {
  jsonObject(o, ["id", "records"]);
  const records = jsonList(o.get("records"), "records").map((item, i): T.HierRecord => {
    try {
      const t = jsonObject(item, ["tags"]);
      return {
        tags: jinTags(t.get("tags"), s),
      };
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
  return { id: "HIER", records };
}

function jinAttr(o: JsonObject, s: Settings): T.AttrChunk {
  jsonObject(o, ["id", "records"]);
  const records = jsonList(o.get("records"), "records").map((item, i): T.AttrRecord => {
    try {
      const t = jsonObject(item, ["tags"]);
      return {
        tags: jinTags(t.get("tags"), s),
      };
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
  return { id: "ATTR", records };
}

function jinTxtr(o: JsonObject, s: Settings): T.TxtrChunk {
  jsonObject(o, ["id", "records"]);
  const records = jsonList(o.get("records"), "records").map((item, i): T.TxtrRecord => {
    try {
      const t = jsonObject(item, ["name", "tags"]);
      return {
        name: jsonText(t.get("name"), "name"),
        tags: jinTags(t.get("tags"), s),
      };
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
  return { id: "TXTR", records };
}

function jinBack(o: JsonObject, s: Settings): T.BackChunk {
  jsonObject(o, ["id", "tags"]);
  return {
    id: "BACK",
    tags: jinTags(o.get("tags"), s),
  };
}

function jinObsv(o: JsonObject, s: Settings): T.ObsvChunk {
  jsonObject(o, ["id", "records"]);
  const records = jsonList(o.get("records"), "records").map((item, i): T.ObsvRecord => {
    try {
      const t = jsonObject(item, ["tags"]);
      return {
        tags: jinTags(t.get("tags"), s),
      };
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
  return { id: "OBSV", records };
}

function jinDisp(o: JsonObject, s: Settings): T.DispChunk {
  jsonObject(o, ["id", "records"]);
  const records = jsonList(o.get("records"), "records").map((item, i): T.DispRecord => {
    try {
      const t = jsonObject(item, ["tags"]);
      return {
        tags: jinTags(t.get("tags"), s),
      };
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
  return { id: "DISP", records };
}

const CHUNK_FROM_JSON = new Map<string, (o: JsonObject, s: Settings) => T.Chunk>([
  ["PREF", jinPref],
  ["MACR", jinMacr],
  ["SBAS", jinSbas],
  ["TRGB", jinTrgb],
  ["VERT", jinVert],
  ["EDGE", jinEdge],
  ["SPLN", jinSpln],
  ["PRIM", jinPrim],
  ["HIER", jinHier],
  ["ATTR", jinAttr],
  ["TXTR", jinTxtr],
  ["BACK", jinBack],
  ["OBSV", jinObsv],
  ["DISP", jinDisp],
]);

const RAW_HEX = /^(?:[0-9a-f]{2})*$/;

function jinChunk(item: Json, s: Settings): T.Chunk {
  if (!(item instanceof Map) || typeof item.get("id") !== "string") throw new ModelProblem(M.jsonChunkObject()[1]);
  const id = item.get("id") as string;
  if (item.has("raw")) {
    const o = jsonObject(item, ["id", "raw"]);
    if (id.length !== 4) throw new ModelProblem(M.jsonChunkId()[1], "id");
    const raw = o.get("raw");
    if (typeof raw !== "string" || !RAW_HEX.test(raw)) throw new ModelProblem(M.jsonRawHex()[1], "raw");
    const bytes = new Uint8Array(raw.length / 2);
    for (let k = 0; k < bytes.length; k++) bytes[k] = parseInt(raw.slice(2 * k, 2 * k + 2), 16);
    return { id: jsonText(id), raw: bytes };
  }
  const parse = CHUNK_FROM_JSON.get(id);
  if (parse === undefined) throw new ModelProblem(M.jsonChunkUndefined(shownValue(id))[1]);
  return parse(item, s);
}

/** PREF governs the floats of the whole FORM wherever it stands (R4). */
function settingsOfJson(chunks: Json[]): Settings {
  for (const [index, item] of chunks.entries()) {
    if (item instanceof Map && item.get("id") === "PREF" && !item.has("raw")) {
      const text = item.get("Prefs");
      try {
        return new Settings(prefSettings(typeof text === "string" ? text : ""));
      } catch (exc) {
        if (exc instanceof PrefValueError) failModel(`/chunks/${index}/Prefs`, exc.message);
        throw exc;
      }
    }
  }
  return DEFAULT_SETTINGS;
}

/**
 * Parse OB3D-JSON into a document; a bad-model Ob3dError names the JSON path
 * of a problem.  The text is read as every codec reads it (docs/ob3d-json.md,
 * "Reading"): a string as its UTF-8 bytes, no byte order mark, duplicate keys
 * refused.
 */
export function fromJson(text: string | Uint8Array): T.Document {
  let top: Json;
  try {
    top = jsonParse(jsonBytes(text));
  } catch (exc) {
    if (exc instanceof JsonSyntaxError) failModel("/", exc.message);
    throw exc;
  }
  let items: Json[];
  try {
    const o = jsonObject(top, ["format", "chunks"]);
    if (o.get("format") !== FORMAT) throw new ModelProblem(M.jsonFormat(FORMAT)[1], "format");
    items = jsonList(o.get("chunks"), "chunks");
  } catch (p) {
    if (p instanceof ModelProblem) failModel(p.path || "/", p.message);
    throw p;
  }
  const s = settingsOfJson(items);
  const doc: T.Document = { chunks: [] };
  items.forEach((item, index) => {
    try {
      doc.chunks.push(jinChunk(item, s));
    } catch (p) {
      if (p instanceof ModelProblem) failModel(`/chunks/${index}${p.path}`, p.message);
      throw p;
    }
  });
  return doc;
}
