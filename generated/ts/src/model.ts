// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
/**
 * The OB3D document model: one interface per tag, record and chunk.
 *
 * Counts, lengths and line counts are not stored (R13): the encoder writes
 * them from the data.  Float fields hold typed values that keep every bit
 * (`IeeeSingle`, `IeeeExtended`, `CharString`, ...), of the variant the
 * document's PREF chunk selects for their kind (R4, R6).  A tag is told by
 * its `tag` name, a chunk by its `id`; a chunk kept verbatim has `raw` bytes.
 */

import type { FloatValue } from "./runtime.js";
import type {
  Ob3dInterpolationFlags,
  HierTypeEnum,
  HierStatusFlags,
  HierLampTypeEnum,
  DispViewStatusFlags,
  TxtrRenderTypeFlags,
  PrimPolySmoothingEnum,
  PrimRevolutionAxisEnum,
  SbasBasisNumberEnum,
} from "./schema.js";

/** OB3D_Name (0x00000000): name of entity (not null terminated) Listed for: HIER, ATTR, TXTR. Errata: R15. */
export interface Ob3dName {
  tag: "OB3D_Name";
  /** UBYTE[namelen]: the entity's name */
  name: string;
}

/** OB3D_Parent (0x00000001): index to parent entity Listed for: VERT, PRIM, HIER. */
export interface Ob3dParent {
  tag: "OB3D_Parent";
  /** ULONG */
  parent: number;
}

/** OB3D_Clone (0x00000002): index to clone entity Listed for: VERT, HIER. */
export interface Ob3dClone {
  tag: "OB3D_Clone";
  /** ULONG */
  clone: number;
}

/** OB3D_RelSurf (0x00000003): index to the related surface (the source prints 'index to clone entity') Listed for: VERT. Errata: R20. */
export interface Ob3dRelSurf {
  tag: "OB3D_RelSurf";
  /** ULONG */
  relsurf: number;
}

/** OB3D_TimeStamp (0x00000004): timestamp for tags that follow Listed for: VERT, PRIM, HIER, ATTR, TXTR, OBSV. Errata: R21. */
export interface Ob3dTimeStamp {
  tag: "OB3D_TimeStamp";
  /** TIMEFLOAT */
  timestamp: FloatValue;
}

/** OB3D_Cycle (0x00000005): start and length of cycle Listed for: VERT, PRIM, HIER, ATTR, TXTR, OBSV. Errata: R21. */
export interface Ob3dCycle {
  tag: "OB3D_Cycle";
  /** TIMEFLOAT */
  start: FloatValue;
  /** TIMEFLOAT */
  length: FloatValue;
}

/** OB3D_Interpolation (0x00000006): interpolate parameters to next key-frame Listed for: VERT, PRIM, HIER, ATTR, TXTR, OBSV. Errata: R21. */
export interface Ob3dInterpolation {
  tag: "OB3D_Interpolation";
  /** ULONG */
  status: Ob3dInterpolationFlags;
}

/** OB3D_Texture (0x00000007): index to entity's texture Listed for: HIER, TXTR. */
export interface Ob3dTexture {
  tag: "OB3D_Texture";
  /** ULONG */
  texture: number;
}

/** OB3D_Script (0x00000008): name of script Listed for: VERT, PRIM, HIER, TXTR. */
export interface Ob3dScript {
  tag: "OB3D_Script";
  /** UBYTE[namelen]: the script's name */
  name: string;
}

/** VERT_Position (0x00010000): position of vertex at the indicated key-frame Listed for: VERT. */
export interface VertPosition {
  tag: "VERT_Position";
  /** COORFLOAT[3] */
  position: FloatValue[];
}

/** VERT_Velocity (0x00010001): velocity of vertex at the indicated key-frame Listed for: VERT. */
export interface VertVelocity {
  tag: "VERT_Velocity";
  /** COORFLOAT[3]: the vertex's velocity (x, y, z) at the indicated key-frame */
  velocity: FloatValue[];
}

/** SPLN_Basis (0x00020000): index to basis matrix for cubic spline Listed for: SPLN. */
export interface SplnBasis {
  tag: "SPLN_Basis";
  /** UWORD */
  basisnum: SbasBasisNumberEnum;
}

/** SPLN_NURB_Order (0x00020001): order of NURB Listed for: SPLN. */
export interface SplnNurbOrder {
  tag: "SPLN_NURB_Order";
  /** UWORD: order of the NURB */
  order: number;
}

/** SPLN_TrimSurf (0x00020002): index to surface that this spline trims Listed for: SPLN. */
export interface SplnTrimSurf {
  tag: "SPLN_TrimSurf";
  /** ULONG */
  trimsurf: number;
}

/** SPLN_NURBKnots (0x00020003): array of knot values for NURB Listed for: SPLN. */
export interface SplnNurbKnots {
  tag: "SPLN_NURBKnots";
  /** FLOAT[num]: the NURB's knot values */
  knots: FloatValue[];
}

/** SPLN_NURBWeights (0x00020004): array of weights for control points Listed for: SPLN. Errata: R18. */
export interface SplnNurbWeights {
  tag: "SPLN_NURBWeights";
  /** COORFLOAT[ctx.spln_numpts]: one weight per control point */
  weights: FloatValue[];
}

/** PRIM_Points (0x00030000): array of control point indices (for NURB and bicubic surfaces, numpts = upts*vpts where there are vpts rows of upts indices) Listed for: PRIM. Errata: R26. */
export interface PrimPoints {
  tag: "PRIM_Points";
  /** ULONG[numpts] */
  points: number[];
}

/** PRIM_PolySmoothing (0x00030001): The smoothing variable describes the type of normal smoothing to use when rendering polygons. Listed for: PRIM. */
export interface PrimPolySmoothing {
  tag: "PRIM_PolySmoothing";
  /** UWORD */
  smoothing: PrimPolySmoothingEnum;
}

/** PRIM_SurfBasis (0x00031000): basis index for u and v direction Listed for: PRIM. Errata: R16. */
export interface PrimSurfBasis {
  tag: "PRIM_SurfBasis";
  /** UWORD */
  ubasis: SbasBasisNumberEnum;
  /** UWORD */
  vbasis: SbasBasisNumberEnum;
}

/** PRIM_NURBOrder (0x00031001): order of NURB for both u and v directions Listed for: PRIM. */
export interface PrimNurbOrder {
  tag: "PRIM_NURBOrder";
  /** UWORD: order of the NURB in the u direction */
  uorder: number;
  /** UWORD: order of the NURB in the v direction */
  vorder: number;
}

/** PRIM_Contours (0x00031002): contours for both u and v direction Listed for: PRIM. */
export interface PrimContours {
  tag: "PRIM_Contours";
  /** UWORD: contours in the u direction */
  ucon: number;
  /** UWORD: contours in the v direction */
  vcon: number;
}

/** PRIM_NURBKnots (0x00031003): NURB knots for both u and v direction Listed for: PRIM. */
export interface PrimNurbKnots {
  tag: "PRIM_NURBKnots";
  /** FLOAT[unum]: the knots in the u direction */
  uknots: FloatValue[];
  /** FLOAT[vnum]: the knots in the v direction */
  vknots: FloatValue[];
}

/** PRIM_NURBWeights (0x00031004): array of weights for control points (the source sizes it numupts*numvpts) Listed for: PRIM. Errata: R18, R26. */
export interface PrimNurbWeights {
  tag: "PRIM_NURBWeights";
  /** COORFLOAT[ctx.prim_numpts]: one weight per control point, numupts*numvpts of them */
  weights: FloatValue[];
}

/** PRIM_TextureSpace (0x00031005): Mapping limits in texture space Listed for: PRIM. */
export interface PrimTextureSpace {
  tag: "PRIM_TextureSpace";
  /** FLOAT: lowest u of the texture mapping */
  umin: FloatValue;
  /** FLOAT: lowest v of the texture mapping */
  vmin: FloatValue;
  /** FLOAT: highest u of the texture mapping */
  umax: FloatValue;
  /** FLOAT: highest v of the texture mapping */
  vmax: FloatValue;
}

/** PRIM_RectangularSolid (0x00032000): rectangular solid; orientation/size/position determined by parent hierarchy Listed for: PRIM. */
export interface PrimRectangularSolid {
  tag: "PRIM_RectangularSolid";
}

/** PRIM_Ellipsoid (0x00032001): ellipsoid; orientation/size/position determined by parent hierarchy Listed for: PRIM. */
export interface PrimEllipsoid {
  tag: "PRIM_Ellipsoid";
}

/** PRIM_Prism (0x00032002): extrusion of any contour by a specified length: index to hierarchy containing the contour and parent hierarchy determines the size Listed for: PRIM. */
export interface PrimPrism {
  tag: "PRIM_Prism";
  /** ULONG */
  hierindex: number;
}

/** PRIM_SurfaceRevolution (0x00032003): a contour spun around a specific axis Listed for: PRIM. */
export interface PrimSurfaceRevolution {
  tag: "PRIM_SurfaceRevolution";
  /** UWORD: 0 - X, 1 - Y, 2 - Z */
  axis: PrimRevolutionAxisEnum;
  /** FLOAT */
  anglerev: FloatValue;
}

/** PRIM_SemiInfiniteSpace (0x00032004): a plane whose normal (right hand rule) defines the direction in which the space extends Listed for: PRIM. */
export interface PrimSemiInfiniteSpace {
  tag: "PRIM_SemiInfiniteSpace";
  /** COORFLOAT[3]: first vector spanning the plane (x, y, z); with vec2, its normal by the right-hand rule points where the space extends */
  vec1: FloatValue[];
  /** COORFLOAT[3]: second vector spanning the plane (x, y, z) */
  vec2: FloatValue[];
}

/** PRIM_RiSphere (0x00032005): sphere primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley) Listed for: PRIM. */
export interface PrimRiSphere {
  tag: "PRIM_RiSphere";
  /** COORFLOAT */
  radius: FloatValue;
  /** COORFLOAT */
  zmin: FloatValue;
  /** COORFLOAT */
  zmax: FloatValue;
  /** FLOAT */
  thetamax: FloatValue;
}

/** PRIM_RiCone (0x00032006): cone primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley) Listed for: PRIM. */
export interface PrimRiCone {
  tag: "PRIM_RiCone";
  /** COORFLOAT */
  radius: FloatValue;
  /** COORFLOAT */
  height: FloatValue;
  /** FLOAT */
  thetamax: FloatValue;
}

/** PRIM_RiDisk (0x00032007): disk primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley) Listed for: PRIM. */
export interface PrimRiDisk {
  tag: "PRIM_RiDisk";
  /** COORFLOAT */
  radius: FloatValue;
  /** COORFLOAT */
  height: FloatValue;
  /** FLOAT */
  thetamax: FloatValue;
}

/** PRIM_RiCylinder (0x00032008): cylinder primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley) Listed for: PRIM. */
export interface PrimRiCylinder {
  tag: "PRIM_RiCylinder";
  /** COORFLOAT */
  radius: FloatValue;
  /** COORFLOAT */
  zmin: FloatValue;
  /** COORFLOAT */
  zmax: FloatValue;
  /** FLOAT */
  thetamax: FloatValue;
}

/** PRIM_Hyperboloid (0x00032009): hyperboloid primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley) Listed for: PRIM. */
export interface PrimHyperboloid {
  tag: "PRIM_Hyperboloid";
  /** COORFLOAT[3]: one end of the line swept into the hyperboloid (x, y, z) */
  point1: FloatValue[];
  /** COORFLOAT[3]: the other end of that line (x, y, z) */
  point2: FloatValue[];
  /** FLOAT */
  thetamax: FloatValue;
}

/** PRIM_RiParaboloid (0x0003200A): paraboloid primitive ala RenderMan (the source prints 'cylinder primitive') (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley) Listed for: PRIM. Errata: R20. */
export interface PrimRiParaboloid {
  tag: "PRIM_RiParaboloid";
  /** COORFLOAT */
  radiusmax: FloatValue;
  /** COORFLOAT */
  zmin: FloatValue;
  /** COORFLOAT */
  zmax: FloatValue;
  /** FLOAT */
  thetamax: FloatValue;
}

/** PRIM_RiTorus (0x0003200B): torus primitive ala RenderMan (the source prints 'cylinder primitive') (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley) Listed for: PRIM. Errata: R20. */
export interface PrimRiTorus {
  tag: "PRIM_RiTorus";
  /** COORFLOAT: radius of the torus's centre circle */
  majorrad: FloatValue;
  /** COORFLOAT: radius of its tube */
  minorrad: FloatValue;
  /** COORFLOAT: where the tube's sweep starts */
  phimin: FloatValue;
  /** COORFLOAT: where the tube's sweep ends */
  phimax: FloatValue;
  /** FLOAT: the sweep about the z axis */
  thetamax: FloatValue;
}

/** HIER_Type (0x00040000): type of hierarchy Listed for: HIER. */
export interface HierType {
  tag: "HIER_Type";
  /** ULONG */
  type: HierTypeEnum;
}

/** HIER_CustomTypeName (0x00040001): name of custom hierarchy type (not null terminated) Listed for: HIER. */
export interface HierCustomTypeName {
  tag: "HIER_CustomTypeName";
  /** UBYTE[namelen]: the custom hierarchy type's name */
  name: string;
}

/** HIER_HierStatus (0x00040002): status of hierarchy Listed for: HIER. */
export interface HierHierStatus {
  tag: "HIER_HierStatus";
  /** ULONG */
  status: HierStatusFlags;
}

/** HIER_BoundingBox (0x00040003): bounding box of hierarchy Listed for: HIER. */
export interface HierBoundingBox {
  tag: "HIER_BoundingBox";
  /** FLOAT[3]: lowest corner of the hierarchy's bounding box (x, y, z) */
  low: FloatValue[];
  /** FLOAT[3]: highest corner (x, y, z) */
  high: FloatValue[];
}

/** HIER_LampType (0x00040004): lamp type/behaviour Listed for: HIER. */
export interface HierLampType {
  tag: "HIER_LampType";
  /** UWORD */
  lamptype: HierLampTypeEnum;
}

/** HIER_Size (0x00040005): size of axes Listed for: HIER. */
export interface HierSize {
  tag: "HIER_Size";
  /** COORFLOAT[3]: the length of each of the node's axes (X, Y, Z; R33) */
  size: FloatValue[];
}

/** HIER_Shear (0x00040006): size of shear components: 0 - X-axis Y-component, 1 - X-axis Z-component, 2 - Y-axis X-component, 3 - Y-axis Z-component, 4 - Z-axis X-component, 5 - Z-axis Y-component Listed for: HIER. */
export interface HierShear {
  tag: "HIER_Shear";
  /** COORFLOAT[6]: shear components: X-axis Y and Z, Y-axis X and Z, Z-axis X and Y */
  shear: FloatValue[];
}

/** HIER_LocalOrigin (0x00040007): position wrt. parent's space Listed for: HIER. */
export interface HierLocalOrigin {
  tag: "HIER_LocalOrigin";
  /** COORFLOAT[3] */
  locorig: FloatValue[];
}

/** HIER_Velocity (0x00040008): velocity wrt. parent's space Listed for: HIER. */
export interface HierVelocity {
  tag: "HIER_Velocity";
  /** COORFLOAT[3]: the node's velocity in its parent's space (x, y, z) */
  velocity: FloatValue[];
}

/** HIER_Axes (0x00040009): normalized axes: row 0 - X axis, row 1 - Y axis, row 2 - Z axis Listed for: HIER. */
export interface HierAxes {
  tag: "HIER_Axes";
  /** COORFLOAT[9]: the node's normalized axes in its parent's space: row 0 X, row 1 Y, row 2 Z (R33) */
  axes: FloatValue[];
}

/** HIER_YPRAngles (0x0004000A): angles for yaw, pitch and roll Listed for: HIER. */
export interface HierYprAngles {
  tag: "HIER_YPRAngles";
  /** FLOAT[3] */
  yprang: FloatValue[];
}

/** HIER_XYZAngles (0x0004000B): angles for X, Y and Z-axis rotations in this order Listed for: HIER. */
export interface HierXyzAngles {
  tag: "HIER_XYZAngles";
  /** FLOAT[3] */
  xyzang: FloatValue[];
}

/** HIER_Translate (0x0004000C): translate last local origin using this vector Listed for: HIER. */
export interface HierTranslate {
  tag: "HIER_Translate";
  /** COORFLOAT[3] */
  trans: FloatValue[];
}

/** HIER_RelYPRAngles (0x0004000D): relative angles for yaw, pitch and roll from last key-frame Listed for: HIER. */
export interface HierRelYprAngles {
  tag: "HIER_RelYPRAngles";
  /** FLOAT[3] */
  yprang: FloatValue[];
}

/** HIER_RelXYZAngles (0x0004000E): relative angles for X, Y and Z-axis rotations in this order from last key-frame Listed for: HIER. */
export interface HierRelXyzAngles {
  tag: "HIER_RelXYZAngles";
  /** FLOAT[3] */
  xyzang: FloatValue[];
}

/** OBSV_ObserverHierarchy (0x00050000): index to observer hierarchy Listed for: OBSV. */
export interface ObsvObserverHierarchy {
  tag: "OBSV_ObserverHierarchy";
  /** ULONG */
  index: number;
}

/** OBSV_TargetHierarchy (0x00050001): index to target hierarchy Listed for: OBSV. */
export interface ObsvTargetHierarchy {
  tag: "OBSV_TargetHierarchy";
  /** ULONG */
  index: number;
}

/** OBSV_Observer (0x00050002): location of observer/camera Listed for: OBSV, DISP. */
export interface ObsvObserver {
  tag: "OBSV_Observer";
  /** COORFLOAT[3]: where the observer (camera) is (x, y, z) */
  observer: FloatValue[];
}

/** OBSV_Target (0x00050003): location of target Listed for: OBSV, DISP. */
export interface ObsvTarget {
  tag: "OBSV_Target";
  /** COORFLOAT[3]: where it looks (x, y, z) */
  target: FloatValue[];
}

/** OBSV_Distance (0x00050004): distance to focal plane Listed for: OBSV, DISP. */
export interface ObsvDistance {
  tag: "OBSV_Distance";
  /** COORFLOAT[3] */
  distance: FloatValue[];
}

/** OBSV_Orientation (0x00050005): angles for yaw, pitch and roll of camera Listed for: OBSV, DISP. */
export interface ObsvOrientation {
  tag: "OBSV_Orientation";
  /** FLOAT[3] */
  yprang: FloatValue[];
}

/** OBSV_Tilt (0x00050006): tilt angle of camera Listed for: OBSV, DISP. */
export interface ObsvTilt {
  tag: "OBSV_Tilt";
  /** FLOAT */
  tilt: FloatValue;
}

/** OBSV_FieldofView (0x00050007): field of view, in ANGLEUNITS (the source repeats OBSV_Separation's 'FLOAT separation; separation (for stereo)') Listed for: OBSV, DISP. Errata: R20. */
export interface ObsvFieldOfView {
  tag: "OBSV_FieldofView";
  /** FLOAT */
  fieldofview: FloatValue;
}

/** OBSV_RecordingMedium (0x00050008): width/height of recording medium ie. 35mm film, CCD, etc. Listed for: OBSV, DISP. */
export interface ObsvRecordingMedium {
  tag: "OBSV_RecordingMedium";
  /** FLOAT: width of the recording medium (35 mm film, a CCD...) */
  recwidth: FloatValue;
  /** FLOAT: height of the recording medium */
  recheight: FloatValue;
}

/** OBSV_FocalLength (0x00050009): focal length of lens : mm Listed for: OBSV, DISP. */
export interface ObsvFocalLength {
  tag: "OBSV_FocalLength";
  /** FLOAT: focal length of the lens, in mm */
  focalLength: FloatValue;
}

/** OBSV_Aperture (0x0005000A): size of aperture in mm Listed for: OBSV, DISP. */
export interface ObsvAperture {
  tag: "OBSV_Aperture";
  /** FLOAT: size of the aperture, in mm */
  aperture: FloatValue;
}

/** OBSV_StopNumber (0x0005000B): stop number Listed for: OBSV, DISP. */
export interface ObsvStopNumber {
  tag: "OBSV_StopNumber";
  /** FLOAT: the stop number (f-number) */
  stopnum: FloatValue;
}

/** OBSV_ShutterSpeed (0x0005000C): shutter speed Listed for: OBSV, DISP. */
export interface ObsvShutterSpeed {
  tag: "OBSV_ShutterSpeed";
  /** FLOAT: the shutter speed */
  shutspeed: FloatValue;
}

/** OBSV_Separation (0x0005000D): view separation (for stereoscopic views) Listed for: OBSV, DISP. */
export interface ObsvSeparation {
  tag: "OBSV_Separation";
  /** FLOAT: view separation for stereoscopic views */
  separation: FloatValue;
}

/** DISP_WindowParms (0x00060000): parameters of windows in virtual screen coordinates Listed for: DISP. */
export interface DispWindowParms {
  tag: "DISP_WindowParms";
  /** WORD: the window's left edge, in virtual screen coordinates */
  left: number;
  /** WORD: its top edge */
  top: number;
  /** WORD: its width */
  width: number;
  /** WORD: its height */
  height: number;
}

/** DISP_ViewStatus (0x00060001): status of display Listed for: DISP. */
export interface DispViewStatus {
  tag: "DISP_ViewStatus";
  /** ULONG */
  viewstatus: DispViewStatusFlags;
}

/** DISP_FrameRate (0x00060002): framerate in display Listed for: DISP. */
export interface DispFrameRate {
  tag: "DISP_FrameRate";
  /** FLOAT: frame rate of the display */
  framerate: FloatValue;
}

/** BACK_GroundTexture (0x00070000): index to ground texture Listed for: BACK. */
export interface BackGroundTexture {
  tag: "BACK_GroundTexture";
  /** ULONG */
  texindex: number;
}

/** BACK_SkyTexture (0x00070001): index to sky texture Listed for: BACK. */
export interface BackSkyTexture {
  tag: "BACK_SkyTexture";
  /** ULONG */
  texindex: number;
}

/** BACK_EnviroTexture (0x00070002): index to environment texture Listed for: BACK. */
export interface BackEnviroTexture {
  tag: "BACK_EnviroTexture";
  /** ULONG */
  texindex: number;
}

/** ATTR_ColourSize (0x00080000): number of colour components for attribute Listed for: ATTR. Errata: R18, R26. */
export interface AttrColourSize {
  tag: "ATTR_ColourSize";
  /** UWORD: number of colour components of the colours after it in the record (ctx.cols, R18) */
  cols: number;
}

/** ATTR_Diffuse (0x00080001): diffuse colour components Listed for: ATTR. */
export interface AttrDiffuse {
  tag: "ATTR_Diffuse";
  /** ATTFLOAT[ctx.cols]: diffuse colour, one value per colour component */
  diffuse: FloatValue[];
}

/** ATTR_Reflect (0x00080002): reflected colour components Listed for: ATTR. */
export interface AttrReflect {
  tag: "ATTR_Reflect";
  /** ATTFLOAT[ctx.cols]: reflected colour, one value per colour component */
  reflect: FloatValue[];
}

/** ATTR_Transmit (0x00080003): transmitted colour components Listed for: ATTR. */
export interface AttrTransmit {
  tag: "ATTR_Transmit";
  /** ATTFLOAT[ctx.cols]: transmitted colour, one value per colour component */
  transmit: FloatValue[];
}

/** ATTR_Ambient (0x00080004): ambient colour components Listed for: ATTR. */
export interface AttrAmbient {
  tag: "ATTR_Ambient";
  /** ATTFLOAT[ctx.cols]: ambient colour, one value per colour component */
  ambient: FloatValue[];
}

/** ATTR_Illumin (0x00080005): illuminated colour components Listed for: ATTR. */
export interface AttrIllumin {
  tag: "ATTR_Illumin";
  /** ATTFLOAT[ctx.cols]: illuminated (self-lit) colour, one value per colour component */
  illumin: FloatValue[];
}

/** ATTR_Opacity (0x00080006): opacity (the source repeats 'illuminated colour components') Listed for: ATTR. */
export interface AttrOpacity {
  tag: "ATTR_Opacity";
  /** ATTFLOAT: opacity (the source repeats 'illuminated colour components' here) */
  opacity: FloatValue;
}

/** ATTR_IndexRefract (0x00080007): indices of refraction for each colour components Listed for: ATTR. */
export interface AttrIndexRefract {
  tag: "ATTR_IndexRefract";
  /** FLOAT[ctx.cols]: index of refraction, one per colour component */
  indexref: FloatValue[];
}

/** ATTR_SpecHighLight (0x00081000): parameters for specular highlights Listed for: ATTR. */
export interface AttrSpecHighLight {
  tag: "ATTR_SpecHighLight";
  /** ATTFLOAT: strength of the specular highlight */
  specularpercent: FloatValue;
  /** ATTFLOAT: roughness of the surface for the specular highlight */
  roughness: FloatValue;
}

/** ATTR_PhongHighLight (0x00081001): parameters for Phong highlights Listed for: ATTR. */
export interface AttrPhongHighLight {
  tag: "ATTR_PhongHighLight";
  /** ATTFLOAT: strength of the Phong highlight */
  phongpercent: FloatValue;
  /** ATTFLOAT: size (exponent) of the Phong highlight */
  phongsize: FloatValue;
}

/** ATTR_HighlightColour (0x00081002): highlight colour components Listed for: ATTR. */
export interface AttrHighlightColour {
  tag: "ATTR_HighlightColour";
  /** ATTFLOAT[ctx.cols]: highlight colour, one value per colour component */
  highlight: FloatValue[];
}

/** ATTR_LightIntensity (0x00082000): intensity of light source Listed for: ATTR. */
export interface AttrLightIntensity {
  tag: "ATTR_LightIntensity";
  /** ATTFLOAT: intensity of the light source */
  intensity: FloatValue;
}

/** ATTR_LightDirection (0x00082001): direction of light source Listed for: ATTR. */
export interface AttrLightDirection {
  tag: "ATTR_LightDirection";
  /** COORFLOAT[3]: direction of the light source (x, y, z) */
  dir: FloatValue[];
}

/** ATTR_ConeLight (0x00082002): parameters for conic light source Listed for: ATTR. */
export interface AttrConeLight {
  tag: "ATTR_ConeLight";
  /** FLOAT */
  coneangle: FloatValue;
  /** FLOAT */
  conedeltaangle: FloatValue;
  /** FLOAT: how the beam's intensity is distributed across the cone */
  beamdistrib: FloatValue;
}

/** ATTR_AreaLight (0x00082003): sample grid size for area light source Listed for: ATTR. */
export interface AttrAreaLight {
  tag: "ATTR_AreaLight";
  /** UWORD: samples across the area light's grid */
  width: number;
  /** UWORD: samples down the grid */
  height: number;
}

/** ATTR_Fog (0x0008301F): fog parameters: fog colours and distance to start fog Listed for: ATTR. Errata: R15. */
export interface AttrFog {
  tag: "ATTR_Fog";
  /** ATTFLOAT[ctx.cols]: fog colour, one value per colour component */
  col: FloatValue[];
  /** FLOAT */
  mindist: FloatValue;
}

/** ATTR_DepthCue (0x00083020): depth cue parameters: min. and max. distance over which depth cueing will occur Listed for: ATTR. Errata: R15. */
export interface AttrDepthCue {
  tag: "ATTR_DepthCue";
  /** ATTFLOAT[ctx.cols]: depth-cue colour, one value per colour component */
  col: FloatValue[];
  /** FLOAT */
  mindist: FloatValue;
  /** FLOAT */
  maxdist: FloatValue;
}

/** ATTR_EnvironIllumin (0x00083021): ambient illumination color components Listed for: ATTR. Errata: R15. */
export interface AttrEnvironIllumin {
  tag: "ATTR_EnvironIllumin";
  /** ATTFLOAT[ctx.cols]: ambient illumination of the environment, one value per colour component */
  illum: FloatValue[];
}

/** ATTR_EnvIndexRefract (0x00083022): index of refraction of the environment Listed for: ATTR. Errata: R15. */
export interface AttrEnvIndexRefract {
  tag: "ATTR_EnvIndexRefract";
  /** FLOAT: index of refraction of the environment */
  index: FloatValue;
}

/** TXTR_Default (0x00090000): index to default attribute: serves as a base attribute to provide defaults to values not modified by additional texture tags Listed for: TXTR. Errata: R19. */
export interface TxtrDefault {
  tag: "TXTR_Default";
  /** ULONG */
  attindex: number;
}

/** TXTR_RenderType (0x00090001): tags following this one will define textures for the specified type of rendering Listed for: TXTR. */
export interface TxtrRenderType {
  tag: "TXTR_RenderType";
  /** ULONG */
  rendertype: TxtrRenderTypeFlags;
}

/** TXTR_Space (0x00090002): the size of texture space Listed for: TXTR. Errata: R18, R26. */
export interface TxtrSpace {
  tag: "TXTR_Space";
  /** UWORD: dimensions of the texture space for the tags after it in the record (ctx.size, R18) */
  size: number;
}

/** TXTR_BoundingBox (0x00090003): bounding box of n-dimensional texture space Listed for: TXTR. */
export interface TxtrBoundingBox {
  tag: "TXTR_BoundingBox";
  /** COORFLOAT[ctx.size]: lowest corner of the n-dimensional texture space */
  low: FloatValue[];
  /** COORFLOAT[ctx.size]: highest corner */
  high: FloatValue[];
}

/** TXTR_Center (0x00090004): limits of n-dimensional texture space Listed for: TXTR. */
export interface TxtrCenter {
  tag: "TXTR_Center";
  /** COORFLOAT[ctx.size]: limits (centre) of the n-dimensional texture space */
  cen: FloatValue[];
}

/** TXTR_BitMap (0x00090005): bitmap texture Listed for: TXTR. */
export interface TxtrBitMap {
  tag: "TXTR_BitMap";
  /** UBYTE[namelen]: (not null terminated) */
  name: string;
  /** UWORD: the bitmap's channel (the source does not say more; converters write 0, R34) */
  channel: number;
}

/** TXTR_Checker (0x00091000): checker texture Listed for: TXTR. */
export interface TxtrChecker {
  tag: "TXTR_Checker";
  /** COORFLOAT[ctx.size]: size of a square in each dimension of texture space */
  scale: FloatValue[];
  /** ULONG[2] */
  att: number[];
}

/** TXTR_Gradient (0x00091001): gradient texture Listed for: TXTR. */
export interface TxtrGradient {
  tag: "TXTR_Gradient";
  /** ULONG[ctx.size * 2] */
  att: number[];
}

/** TXTR_Brick (0x00091002): brick texture Listed for: TXTR. */
export interface TxtrBrick {
  tag: "TXTR_Brick";
  /** COORFLOAT: thickness of mortar */
  mortscale: FloatValue;
  /** COORFLOAT[ctx.size]: size of brick */
  scale: FloatValue[];
  /** ULONG[2] */
  attindex: number[];
}

/** TXTR_Wood (0x00091003): wood texture: indices to attributes for light-coloured wood, dark-coloured wood and base attributes Listed for: TXTR. */
export interface TxtrWood {
  tag: "TXTR_Wood";
  /** FLOAT: the source types it lower-case `float` */
  ringscale: FloatValue;
  /** ULONG */
  lightcolour: number;
  /** ULONG */
  darkcolour: number;
}

/** TXTR_Wave (0x00092000): wave normal mapping Listed for: TXTR. */
export interface TxtrWave {
  tag: "TXTR_Wave";
  /** BOOL: whether the wave displaces the surface, or only its normals (BOOL) */
  displacement: number;
  /** FLOAT: phase of the wave */
  phase: FloatValue;
  /** FLOAT: amplitude of the wave */
  amplitude: FloatValue;
  /** FLOAT: wavelength of the wave */
  wavelength: FloatValue;
  /** FLOAT: damping of the wave */
  damping: FloatValue;
}

/** TXTR_BumpMap (0x00092001): bump map texture (requires TXTR_BitMap tag to precede it) Listed for: TXTR. Errata: R23. */
export interface TxtrBumpMap {
  tag: "TXTR_BumpMap";
  /** FLOAT: height the bitmap's lowest value gives */
  minheight: FloatValue;
  /** FLOAT: height its highest value gives */
  maxheight: FloatValue;
}

/** Any tag of the schema. */
export type Tag =
  | Ob3dName
  | Ob3dParent
  | Ob3dClone
  | Ob3dRelSurf
  | Ob3dTimeStamp
  | Ob3dCycle
  | Ob3dInterpolation
  | Ob3dTexture
  | Ob3dScript
  | VertPosition
  | VertVelocity
  | SplnBasis
  | SplnNurbOrder
  | SplnTrimSurf
  | SplnNurbKnots
  | SplnNurbWeights
  | PrimPoints
  | PrimPolySmoothing
  | PrimSurfBasis
  | PrimNurbOrder
  | PrimContours
  | PrimNurbKnots
  | PrimNurbWeights
  | PrimTextureSpace
  | PrimRectangularSolid
  | PrimEllipsoid
  | PrimPrism
  | PrimSurfaceRevolution
  | PrimSemiInfiniteSpace
  | PrimRiSphere
  | PrimRiCone
  | PrimRiDisk
  | PrimRiCylinder
  | PrimHyperboloid
  | PrimRiParaboloid
  | PrimRiTorus
  | HierType
  | HierCustomTypeName
  | HierHierStatus
  | HierBoundingBox
  | HierLampType
  | HierSize
  | HierShear
  | HierLocalOrigin
  | HierVelocity
  | HierAxes
  | HierYprAngles
  | HierXyzAngles
  | HierTranslate
  | HierRelYprAngles
  | HierRelXyzAngles
  | ObsvObserverHierarchy
  | ObsvTargetHierarchy
  | ObsvObserver
  | ObsvTarget
  | ObsvDistance
  | ObsvOrientation
  | ObsvTilt
  | ObsvFieldOfView
  | ObsvRecordingMedium
  | ObsvFocalLength
  | ObsvAperture
  | ObsvStopNumber
  | ObsvShutterSpeed
  | ObsvSeparation
  | DispWindowParms
  | DispViewStatus
  | DispFrameRate
  | BackGroundTexture
  | BackSkyTexture
  | BackEnviroTexture
  | AttrColourSize
  | AttrDiffuse
  | AttrReflect
  | AttrTransmit
  | AttrAmbient
  | AttrIllumin
  | AttrOpacity
  | AttrIndexRefract
  | AttrSpecHighLight
  | AttrPhongHighLight
  | AttrHighlightColour
  | AttrLightIntensity
  | AttrLightDirection
  | AttrConeLight
  | AttrAreaLight
  | AttrFog
  | AttrDepthCue
  | AttrEnvironIllumin
  | AttrEnvIndexRefract
  | TxtrDefault
  | TxtrRenderType
  | TxtrSpace
  | TxtrBoundingBox
  | TxtrCenter
  | TxtrBitMap
  | TxtrChecker
  | TxtrGradient
  | TxtrBrick
  | TxtrWood
  | TxtrWave
  | TxtrBumpMap;

/** PREF: Preferences for the reader code as well as any program preferences. "The character array Prefs consists of lines of ASCII text terminated by newlines (\n). The NumLines field tells you how many lines in case you want to read it in a line at a time." Presence: optional. */
export interface PrefChunk {
  id: "PREF";
  /** UBYTE[prefsize]: lines of text, each `variable=value(s)` ending in a newline */
  prefs: string;
}

/** One record of a MACR chunk. */
export interface MacrRecord {
  /** UBYTE[namelen]: name of macro */
  name: string;
  /** UBYTE[macsize]: lines of text ending in newlines */
  macro: string;
}

/** MACR: Stores ASCII macros such as AREXX macros or scripts. "The character array Macro consists of lines of ASCII text terminated by newlines (\n). The field maclines tells you how many lines of text are in the macro in case you want to read it one line at a time." Presence: optional. */
export interface MacrChunk {
  id: "MACR";
  records: MacrRecord[];
}

/** One record of a SBAS chunk. */
export interface SbasRecord {
  /** UWORD: basis number */
  basisnum: SbasBasisNumberEnum;
  /** UWORD: point step */
  step: number;
  /** COORFLOAT[16]: basis matrix */
  basis: FloatValue[];
}

/** SBAS: Defines the basis matrix to convert the control points of the spline to coefficients for the cubic equation that describes the spline. "This chunk is only required if bicubic surfaces or splines are stored in the file. The step parameter dictates how to apply the basis matrix to splines which use more than 4 control points but are still cubic in nature." Presence: optional; required if bicubic surfaces or splines are stored. */
export interface SbasChunk {
  id: "SBAS";
  records: SbasRecord[];
}

/** One record of a TRGB chunk. */
export interface TrgbRecord {
  /** FLOAT[NumColours * 3]: transformation matrix: for each colour component, its factors for R, G and B */
  toRgb: FloatValue[];
}

/** TRGB: "This chunk is optional if all colour data is specified using the RGB colour model. For any other colour model, this chunk should be present in order to specify the number of components used for colours as well as the transformation matrix used to multiply the colours in the file to RGB." Presence: optional. */
export interface TrgbChunk {
  id: "TRGB";
  records: TrgbRecord[];
}

/** One record of a VERT chunk. */
export interface VertRecord {
  /** tags */
  tags: Tag[];
}

/** VERT: "The VERT chunk stores all vertex information. This structure is now tag-based to allow for future expansion and flexibility." Presence: optional only when HIER chunk is present else not included. */
export interface VertChunk {
  id: "VERT";
  records: VertRecord[];
}

/** One record of a EDGE chunk. */
export interface EdgeRecord {
  /** ULONG[2]: index to two points of edge */
  points: number[];
  /** tags: hook for future tags */
  tags: Tag[];
}

/** EDGE: "The EDGE chunk stores all edges for programs that use a wireframe representation in their editors or renderers. Programs that do not require edges do not need to store this chunk in their files." Presence: optional; if VERT chunk is missing, it is not included. */
export interface EdgeChunk {
  id: "EDGE";
  records: EdgeRecord[];
}

/** One record of a SPLN chunk. */
export interface SplnRecord {
  /** ULONG[numpts]: control pts indices */
  points: number[];
  /** tags */
  tags: Tag[];
}

/** SPLN: "The SPLN chunk is used to store any spline information. By using various tags, any cubic spline or NURB (non-uniform rational B-spline) can be stored." Presence: optional; if VERT chunk is missing, it is not included. */
export interface SplnChunk {
  id: "SPLN";
  records: SplnRecord[];
}

/** One record of a PRIM chunk. */
export interface PrimRecord {
  /** tags */
  tags: Tag[];
}

/** PRIM: "This chunk will be used to specify primitive objects. It is tag-based, allowing for expansion as different primitives are supported in the future." It can store any primitive including bicubic surfaces, NURB surfaces or polygons. Presence: optional unless HIER and VERT chunk are missing. */
export interface PrimChunk {
  id: "PRIM";
  records: PrimRecord[];
}

/** One record of a HIER chunk. */
export interface HierRecord {
  /** tags */
  tags: Tag[];
}

/** HIER: The Hierarchy chunk is used to describe the relationships between objects, paths and lamps. Presence: optional; excluded if file is missing both VERT and LAMP chunks. */
export interface HierChunk {
  id: "HIER";
  records: HierRecord[];
}

/** One record of a ATTR chunk. */
export interface AttrRecord {
  /** tags */
  tags: Tag[];
}

/** ATTR: The ATTR chunk stores all information about attributes. Presence: optional if TXTR is not present. */
export interface AttrChunk {
  id: "ATTR";
  records: AttrRecord[];
}

/** One record of a TXTR chunk. */
export interface TxtrRecord {
  /** UBYTE[namelen]: name of texture */
  name: string;
  /** tags: number of tags for texture */
  tags: Tag[];
}

/** TXTR: The TXTR chunk stores all information about textures. Presence: optional. */
export interface TxtrChunk {
  id: "TXTR";
  records: TxtrRecord[];
}

/** BACK: "The BACK chunk is used to store all information required to describe the background of a rendered scene. As needs expand, tags can be added to accomodate additional information." Presence: optional. */
export interface BackChunk {
  id: "BACK";
  /** tags */
  tags: Tag[];
}

/** One record of a OBSV chunk. */
export interface ObsvRecord {
  /** tags */
  tags: Tag[];
}

/** OBSV: The OBSV chunk stores all parameters necessary to describe the view. Presence: optional. */
export interface ObsvChunk {
  id: "OBSV";
  records: ObsvRecord[];
}

/** One record of a DISP chunk. */
export interface DispRecord {
  /** tags */
  tags: Tag[];
}

/** DISP: The DISP chunk is to be used to save the various displays programs use. Presence: optional. */
export interface DispChunk {
  id: "DISP";
  records: DispRecord[];
}

/** A chunk kept verbatim: an unknown ID (R3), or a known chunk that lenient
 * decoding could not read (R17).  Written back unchanged. */
export interface RawChunk {
  /** The four-character chunk ID (ISO-8859-1). */
  id: string;
  /** The chunk's bytes, without header or pad. */
  raw: Uint8Array;
}

/** Any chunk: one of the schema's, or one kept verbatim (tell them apart with `"raw" in chunk`). */
export type Chunk =
  | PrefChunk
  | MacrChunk
  | SbasChunk
  | TrgbChunk
  | VertChunk
  | EdgeChunk
  | SplnChunk
  | PrimChunk
  | HierChunk
  | AttrChunk
  | TxtrChunk
  | BackChunk
  | ObsvChunk
  | DispChunk
  | RawChunk;

/** A whole FORM OB3D: its chunks in file order. */
export interface Document {
  chunks: Chunk[];
  /** What lenient decoding kept verbatim and why (not part of the data). */
  warnings?: string[];
}
