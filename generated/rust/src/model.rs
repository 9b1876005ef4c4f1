// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
//! The OB3D document model: one type per tag, record and chunk.

pub use crate::consts::{
    DispViewStatusFlags, HierLampTypeEnum, HierStatusFlags, HierTypeEnum, Ob3dInterpolationFlags,
    PrimPolySmoothingEnum, PrimRevolutionAxisEnum, SbasBasisNumberEnum, TxtrRenderTypeFlags,
};
use crate::runtime::{Float, Latin1, SmallArray, SmallList};

/// OB3D_Name (0x00000000): name of entity (not null terminated)
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ob3dName {
    /// UBYTE\[namelen\]: the entity's name
    pub name: Latin1,
}

/// OB3D_Parent (0x00000001): index to parent entity
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ob3dParent {
    /// ULONG
    pub parent: u32,
}

/// OB3D_Clone (0x00000002): index to clone entity
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ob3dClone {
    /// ULONG
    pub clone: u32,
}

/// OB3D_RelSurf (0x00000003): index to the related surface (the source prints 'index to
/// clone entity')
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ob3dRelSurf {
    /// ULONG
    pub relsurf: u32,
}

/// OB3D_TimeStamp (0x00000004): timestamp for tags that follow
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ob3dTimeStamp {
    /// TIMEFLOAT
    pub timestamp: Float,
}

/// OB3D_Cycle (0x00000005): start and length of cycle
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ob3dCycle {
    /// TIMEFLOAT
    pub start: Float,
    /// TIMEFLOAT
    pub length: Float,
}

/// OB3D_Interpolation (0x00000006): interpolate parameters to next key-frame
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ob3dInterpolation {
    /// ULONG
    pub status: Ob3dInterpolationFlags,
}

/// OB3D_Texture (0x00000007): index to entity's texture
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ob3dTexture {
    /// ULONG
    pub texture: u32,
}

/// OB3D_Script (0x00000008): name of script
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ob3dScript {
    /// UBYTE\[namelen\]: the script's name
    pub name: Latin1,
}

/// VERT_Position (0x00010000): position of vertex at the indicated key-frame
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct VertPosition {
    /// COORFLOAT\[3\]
    pub position: [Float; 3],
}

/// VERT_Velocity (0x00010001): velocity of vertex at the indicated key-frame
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct VertVelocity {
    /// COORFLOAT\[3\]: the vertex's velocity (x, y, z) at the indicated key-frame
    pub velocity: [Float; 3],
}

/// SPLN_Basis (0x00020000): index to basis matrix for cubic spline
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SplnBasis {
    /// UWORD
    pub basisnum: SbasBasisNumberEnum,
}

/// SPLN_NURB_Order (0x00020001): order of NURB
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SplnNurbOrder {
    /// UWORD: order of the NURB
    pub order: u16,
}

/// SPLN_TrimSurf (0x00020002): index to surface that this spline trims
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SplnTrimSurf {
    /// ULONG
    pub trimsurf: u32,
}

/// SPLN_NURBKnots (0x00020003): array of knot values for NURB
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SplnNurbKnots {
    /// FLOAT\[num\]: the NURB's knot values
    pub knots: Vec<Float>,
}

/// SPLN_NURBWeights (0x00020004): array of weights for control points
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SplnNurbWeights {
    /// COORFLOAT\[ctx.spln_numpts\]: one weight per control point
    pub weights: Vec<Float>,
}

/// PRIM_Points (0x00030000): array of control point indices (for NURB and bicubic
/// surfaces, numpts = upts*vpts where there are vpts rows of upts indices)
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PrimPoints {
    /// ULONG\[numpts\]
    pub points: SmallArray<u32, 11>,
}

/// PRIM_PolySmoothing (0x00030001): The smoothing variable describes the type of normal
/// smoothing to use when rendering polygons.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PrimPolySmoothing {
    /// UWORD
    pub smoothing: PrimPolySmoothingEnum,
}

/// PRIM_SurfBasis (0x00031000): basis index for u and v direction
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PrimSurfBasis {
    /// UWORD
    pub ubasis: SbasBasisNumberEnum,
    /// UWORD
    pub vbasis: SbasBasisNumberEnum,
}

/// PRIM_NURBOrder (0x00031001): order of NURB for both u and v directions
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PrimNurbOrder {
    /// UWORD: order of the NURB in the u direction
    pub uorder: u16,
    /// UWORD: order of the NURB in the v direction
    pub vorder: u16,
}

/// PRIM_Contours (0x00031002): contours for both u and v direction
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PrimContours {
    /// UWORD: contours in the u direction
    pub ucon: u16,
    /// UWORD: contours in the v direction
    pub vcon: u16,
}

/// PRIM_NURBKnots (0x00031003): NURB knots for both u and v direction
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PrimNurbKnots {
    /// FLOAT\[unum\]: the knots in the u direction
    pub uknots: Vec<Float>,
    /// FLOAT\[vnum\]: the knots in the v direction
    pub vknots: Vec<Float>,
}

/// PRIM_NURBWeights (0x00031004): array of weights for control points (the source sizes
/// it numupts*numvpts)
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PrimNurbWeights {
    /// COORFLOAT\[ctx.prim_numpts\]: one weight per control point, numupts*numvpts of
    /// them
    pub weights: Vec<Float>,
}

/// PRIM_TextureSpace (0x00031005): Mapping limits in texture space
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PrimTextureSpace {
    /// FLOAT: lowest u of the texture mapping
    pub umin: Float,
    /// FLOAT: lowest v of the texture mapping
    pub vmin: Float,
    /// FLOAT: highest u of the texture mapping
    pub umax: Float,
    /// FLOAT: highest v of the texture mapping
    pub vmax: Float,
}

/// PRIM_Prism (0x00032002): extrusion of any contour by a specified length: index to
/// hierarchy containing the contour and parent hierarchy determines the size
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PrimPrism {
    /// ULONG
    pub hierindex: u32,
}

/// PRIM_SurfaceRevolution (0x00032003): a contour spun around a specific axis
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PrimSurfaceRevolution {
    /// UWORD: 0 - X, 1 - Y, 2 - Z
    pub axis: PrimRevolutionAxisEnum,
    /// FLOAT
    pub anglerev: Float,
}

/// PRIM_SemiInfiniteSpace (0x00032004): a plane whose normal (right hand rule) defines
/// the direction in which the space extends
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PrimSemiInfiniteSpace {
    /// COORFLOAT\[3\]: first vector spanning the plane (x, y, z); with vec2, its normal
    /// by the right-hand rule points where the space extends
    pub vec_1: [Float; 3],
    /// COORFLOAT\[3\]: second vector spanning the plane (x, y, z)
    pub vec_2: [Float; 3],
}

/// PRIM_RiSphere (0x00032005): sphere primitive ala RenderMan (for details the source
/// refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PrimRiSphere {
    /// COORFLOAT
    pub radius: Float,
    /// COORFLOAT
    pub zmin: Float,
    /// COORFLOAT
    pub zmax: Float,
    /// FLOAT
    pub thetamax: Float,
}

/// PRIM_RiCone (0x00032006): cone primitive ala RenderMan (for details the source refers
/// to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PrimRiCone {
    /// COORFLOAT
    pub radius: Float,
    /// COORFLOAT
    pub height: Float,
    /// FLOAT
    pub thetamax: Float,
}

/// PRIM_RiDisk (0x00032007): disk primitive ala RenderMan (for details the source refers
/// to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PrimRiDisk {
    /// COORFLOAT
    pub radius: Float,
    /// COORFLOAT
    pub height: Float,
    /// FLOAT
    pub thetamax: Float,
}

/// PRIM_RiCylinder (0x00032008): cylinder primitive ala RenderMan (for details the source
/// refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PrimRiCylinder {
    /// COORFLOAT
    pub radius: Float,
    /// COORFLOAT
    pub zmin: Float,
    /// COORFLOAT
    pub zmax: Float,
    /// FLOAT
    pub thetamax: Float,
}

/// PRIM_Hyperboloid (0x00032009): hyperboloid primitive ala RenderMan (for details the
/// source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison
/// Wesley)
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PrimHyperboloid {
    /// COORFLOAT\[3\]: one end of the line swept into the hyperboloid (x, y, z)
    pub point_1: [Float; 3],
    /// COORFLOAT\[3\]: the other end of that line (x, y, z)
    pub point_2: [Float; 3],
    /// FLOAT
    pub thetamax: Float,
}

/// PRIM_RiParaboloid (0x0003200A): paraboloid primitive ala RenderMan (the source prints
/// 'cylinder primitive') (for details the source refers to pp. 62-63 of the RenderMan
/// Companion by Steve Upstill, Addison Wesley)
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PrimRiParaboloid {
    /// COORFLOAT
    pub radiusmax: Float,
    /// COORFLOAT
    pub zmin: Float,
    /// COORFLOAT
    pub zmax: Float,
    /// FLOAT
    pub thetamax: Float,
}

/// PRIM_RiTorus (0x0003200B): torus primitive ala RenderMan (the source prints 'cylinder
/// primitive') (for details the source refers to pp. 62-63 of the RenderMan Companion by
/// Steve Upstill, Addison Wesley)
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PrimRiTorus {
    /// COORFLOAT: radius of the torus's centre circle
    pub majorrad: Float,
    /// COORFLOAT: radius of its tube
    pub minorrad: Float,
    /// COORFLOAT: where the tube's sweep starts
    pub phimin: Float,
    /// COORFLOAT: where the tube's sweep ends
    pub phimax: Float,
    /// FLOAT: the sweep about the z axis
    pub thetamax: Float,
}

/// HIER_Type (0x00040000): type of hierarchy
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HierType {
    /// ULONG
    pub type_: HierTypeEnum,
}

/// HIER_CustomTypeName (0x00040001): name of custom hierarchy type (not null terminated)
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HierCustomTypeName {
    /// UBYTE\[namelen\]: the custom hierarchy type's name
    pub name: Latin1,
}

/// HIER_HierStatus (0x00040002): status of hierarchy
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HierHierStatus {
    /// ULONG
    pub status: HierStatusFlags,
}

/// HIER_BoundingBox (0x00040003): bounding box of hierarchy
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HierBoundingBox {
    /// FLOAT\[3\]: lowest corner of the hierarchy's bounding box (x, y, z)
    pub low: [Float; 3],
    /// FLOAT\[3\]: highest corner (x, y, z)
    pub high: [Float; 3],
}

/// HIER_LampType (0x00040004): lamp type/behaviour
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HierLampType {
    /// UWORD
    pub lamptype: HierLampTypeEnum,
}

/// HIER_Size (0x00040005): size of axes
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HierSize {
    /// COORFLOAT\[3\]: the length of each of the node's axes (X, Y, Z; R33)
    pub size: [Float; 3],
}

/// HIER_Shear (0x00040006): size of shear components: 0 - X-axis Y-component, 1 - X-axis
/// Z-component, 2 - Y-axis X-component, 3 - Y-axis Z-component, 4 - Z-axis X-component, 5
/// - Z-axis Y-component
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HierShear {
    /// COORFLOAT\[6\]: shear components: X-axis Y and Z, Y-axis X and Z, Z-axis X and Y
    pub shear: [Float; 6],
}

/// HIER_LocalOrigin (0x00040007): position wrt. parent's space
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HierLocalOrigin {
    /// COORFLOAT\[3\]
    pub locorig: [Float; 3],
}

/// HIER_Velocity (0x00040008): velocity wrt. parent's space
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HierVelocity {
    /// COORFLOAT\[3\]: the node's velocity in its parent's space (x, y, z)
    pub velocity: [Float; 3],
}

/// HIER_Axes (0x00040009): normalized axes: row 0 - X axis, row 1 - Y axis, row 2 - Z
/// axis
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HierAxes {
    /// COORFLOAT\[9\]: the node's normalized axes in its parent's space: row 0 X, row 1
    /// Y, row 2 Z (R33)
    pub axes: [Float; 9],
}

/// HIER_YPRAngles (0x0004000A): angles for yaw, pitch and roll
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HierYprAngles {
    /// FLOAT\[3\]
    pub yprang: [Float; 3],
}

/// HIER_XYZAngles (0x0004000B): angles for X, Y and Z-axis rotations in this order
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HierXyzAngles {
    /// FLOAT\[3\]
    pub xyzang: [Float; 3],
}

/// HIER_Translate (0x0004000C): translate last local origin using this vector
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HierTranslate {
    /// COORFLOAT\[3\]
    pub trans: [Float; 3],
}

/// HIER_RelYPRAngles (0x0004000D): relative angles for yaw, pitch and roll from last key-
/// frame
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HierRelYprAngles {
    /// FLOAT\[3\]
    pub yprang: [Float; 3],
}

/// HIER_RelXYZAngles (0x0004000E): relative angles for X, Y and Z-axis rotations in this
/// order from last key-frame
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HierRelXyzAngles {
    /// FLOAT\[3\]
    pub xyzang: [Float; 3],
}

/// OBSV_ObserverHierarchy (0x00050000): index to observer hierarchy
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObsvObserverHierarchy {
    /// ULONG
    pub index: u32,
}

/// OBSV_TargetHierarchy (0x00050001): index to target hierarchy
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObsvTargetHierarchy {
    /// ULONG
    pub index: u32,
}

/// OBSV_Observer (0x00050002): location of observer/camera
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObsvObserver {
    /// COORFLOAT\[3\]: where the observer (camera) is (x, y, z)
    pub observer: [Float; 3],
}

/// OBSV_Target (0x00050003): location of target
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObsvTarget {
    /// COORFLOAT\[3\]: where it looks (x, y, z)
    pub target: [Float; 3],
}

/// OBSV_Distance (0x00050004): distance to focal plane
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObsvDistance {
    /// COORFLOAT\[3\]
    pub distance: [Float; 3],
}

/// OBSV_Orientation (0x00050005): angles for yaw, pitch and roll of camera
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObsvOrientation {
    /// FLOAT\[3\]
    pub yprang: [Float; 3],
}

/// OBSV_Tilt (0x00050006): tilt angle of camera
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObsvTilt {
    /// FLOAT
    pub tilt: Float,
}

/// OBSV_FieldofView (0x00050007): field of view, in ANGLEUNITS (the source repeats
/// OBSV_Separation's 'FLOAT separation; separation (for stereo)')
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObsvFieldOfView {
    /// FLOAT
    pub fieldofview: Float,
}

/// OBSV_RecordingMedium (0x00050008): width/height of recording medium ie. 35mm film,
/// CCD, etc.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObsvRecordingMedium {
    /// FLOAT: width of the recording medium (35 mm film, a CCD...)
    pub recwidth: Float,
    /// FLOAT: height of the recording medium
    pub recheight: Float,
}

/// OBSV_FocalLength (0x00050009): focal length of lens : mm
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObsvFocalLength {
    /// FLOAT: focal length of the lens, in mm
    pub focal_length: Float,
}

/// OBSV_Aperture (0x0005000A): size of aperture in mm
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObsvAperture {
    /// FLOAT: size of the aperture, in mm
    pub aperture: Float,
}

/// OBSV_StopNumber (0x0005000B): stop number
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObsvStopNumber {
    /// FLOAT: the stop number (f-number)
    pub stopnum: Float,
}

/// OBSV_ShutterSpeed (0x0005000C): shutter speed
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObsvShutterSpeed {
    /// FLOAT: the shutter speed
    pub shutspeed: Float,
}

/// OBSV_Separation (0x0005000D): view separation (for stereoscopic views)
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObsvSeparation {
    /// FLOAT: view separation for stereoscopic views
    pub separation: Float,
}

/// DISP_WindowParms (0x00060000): parameters of windows in virtual screen coordinates
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DispWindowParms {
    /// WORD: the window's left edge, in virtual screen coordinates
    pub left: i16,
    /// WORD: its top edge
    pub top: i16,
    /// WORD: its width
    pub width: i16,
    /// WORD: its height
    pub height: i16,
}

/// DISP_ViewStatus (0x00060001): status of display
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DispViewStatus {
    /// ULONG
    pub viewstatus: DispViewStatusFlags,
}

/// DISP_FrameRate (0x00060002): framerate in display
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DispFrameRate {
    /// FLOAT: frame rate of the display
    pub framerate: Float,
}

/// BACK_GroundTexture (0x00070000): index to ground texture
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BackGroundTexture {
    /// ULONG
    pub texindex: u32,
}

/// BACK_SkyTexture (0x00070001): index to sky texture
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BackSkyTexture {
    /// ULONG
    pub texindex: u32,
}

/// BACK_EnviroTexture (0x00070002): index to environment texture
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BackEnviroTexture {
    /// ULONG
    pub texindex: u32,
}

/// ATTR_ColourSize (0x00080000): number of colour components for attribute
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrColourSize {
    /// UWORD: number of colour components of the colours after it in the record
    /// (ctx.cols, R18)
    pub cols: u16,
}

/// ATTR_Diffuse (0x00080001): diffuse colour components
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrDiffuse {
    /// ATTFLOAT\[ctx.cols\]: diffuse colour, one value per colour component
    pub diffuse: Vec<Float>,
}

/// ATTR_Reflect (0x00080002): reflected colour components
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrReflect {
    /// ATTFLOAT\[ctx.cols\]: reflected colour, one value per colour component
    pub reflect: Vec<Float>,
}

/// ATTR_Transmit (0x00080003): transmitted colour components
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrTransmit {
    /// ATTFLOAT\[ctx.cols\]: transmitted colour, one value per colour component
    pub transmit: Vec<Float>,
}

/// ATTR_Ambient (0x00080004): ambient colour components
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrAmbient {
    /// ATTFLOAT\[ctx.cols\]: ambient colour, one value per colour component
    pub ambient: Vec<Float>,
}

/// ATTR_Illumin (0x00080005): illuminated colour components
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrIllumin {
    /// ATTFLOAT\[ctx.cols\]: illuminated (self-lit) colour, one value per colour
    /// component
    pub illumin: Vec<Float>,
}

/// ATTR_Opacity (0x00080006): opacity (the source repeats 'illuminated colour
/// components')
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrOpacity {
    /// ATTFLOAT: opacity (the source repeats 'illuminated colour components' here)
    pub opacity: Float,
}

/// ATTR_IndexRefract (0x00080007): indices of refraction for each colour components
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrIndexRefract {
    /// FLOAT\[ctx.cols\]: index of refraction, one per colour component
    pub indexref: Vec<Float>,
}

/// ATTR_SpecHighLight (0x00081000): parameters for specular highlights
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrSpecHighLight {
    /// ATTFLOAT: strength of the specular highlight
    pub specularpercent: Float,
    /// ATTFLOAT: roughness of the surface for the specular highlight
    pub roughness: Float,
}

/// ATTR_PhongHighLight (0x00081001): parameters for Phong highlights
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrPhongHighLight {
    /// ATTFLOAT: strength of the Phong highlight
    pub phongpercent: Float,
    /// ATTFLOAT: size (exponent) of the Phong highlight
    pub phongsize: Float,
}

/// ATTR_HighlightColour (0x00081002): highlight colour components
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrHighlightColour {
    /// ATTFLOAT\[ctx.cols\]: highlight colour, one value per colour component
    pub highlight: Vec<Float>,
}

/// ATTR_LightIntensity (0x00082000): intensity of light source
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrLightIntensity {
    /// ATTFLOAT: intensity of the light source
    pub intensity: Float,
}

/// ATTR_LightDirection (0x00082001): direction of light source
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrLightDirection {
    /// COORFLOAT\[3\]: direction of the light source (x, y, z)
    pub dir: [Float; 3],
}

/// ATTR_ConeLight (0x00082002): parameters for conic light source
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrConeLight {
    /// FLOAT
    pub coneangle: Float,
    /// FLOAT
    pub conedeltaangle: Float,
    /// FLOAT: how the beam's intensity is distributed across the cone
    pub beamdistrib: Float,
}

/// ATTR_AreaLight (0x00082003): sample grid size for area light source
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrAreaLight {
    /// UWORD: samples across the area light's grid
    pub width: u16,
    /// UWORD: samples down the grid
    pub height: u16,
}

/// ATTR_Fog (0x0008301F): fog parameters: fog colours and distance to start fog
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrFog {
    /// ATTFLOAT\[ctx.cols\]: fog colour, one value per colour component
    pub col: Vec<Float>,
    /// FLOAT
    pub mindist: Float,
}

/// ATTR_DepthCue (0x00083020): depth cue parameters: min. and max. distance over which
/// depth cueing will occur
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrDepthCue {
    /// ATTFLOAT\[ctx.cols\]: depth-cue colour, one value per colour component
    pub col: Vec<Float>,
    /// FLOAT
    pub mindist: Float,
    /// FLOAT
    pub maxdist: Float,
}

/// ATTR_EnvironIllumin (0x00083021): ambient illumination color components
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrEnvironIllumin {
    /// ATTFLOAT\[ctx.cols\]: ambient illumination of the environment, one value per
    /// colour component
    pub illum: Vec<Float>,
}

/// ATTR_EnvIndexRefract (0x00083022): index of refraction of the environment
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AttrEnvIndexRefract {
    /// FLOAT: index of refraction of the environment
    pub index: Float,
}

/// TXTR_Default (0x00090000): index to default attribute: serves as a base attribute to
/// provide defaults to values not modified by additional texture tags
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TxtrDefault {
    /// ULONG
    pub attindex: u32,
}

/// TXTR_RenderType (0x00090001): tags following this one will define textures for the
/// specified type of rendering
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TxtrRenderType {
    /// ULONG
    pub rendertype: TxtrRenderTypeFlags,
}

/// TXTR_Space (0x00090002): the size of texture space
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TxtrSpace {
    /// UWORD: dimensions of the texture space for the tags after it in the record
    /// (ctx.size, R18)
    pub size: u16,
}

/// TXTR_BoundingBox (0x00090003): bounding box of n-dimensional texture space
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TxtrBoundingBox {
    /// COORFLOAT\[ctx.size\]: lowest corner of the n-dimensional texture space
    pub low: Vec<Float>,
    /// COORFLOAT\[ctx.size\]: highest corner
    pub high: Vec<Float>,
}

/// TXTR_Center (0x00090004): limits of n-dimensional texture space
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TxtrCenter {
    /// COORFLOAT\[ctx.size\]: limits (centre) of the n-dimensional texture space
    pub cen: Vec<Float>,
}

/// TXTR_BitMap (0x00090005): bitmap texture
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TxtrBitMap {
    /// UBYTE\[namelen\]: (not null terminated)
    pub name: Latin1,
    /// UWORD: the bitmap's channel (the source does not say more; converters write 0,
    /// R34)
    pub channel: u16,
}

/// TXTR_Checker (0x00091000): checker texture
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TxtrChecker {
    /// COORFLOAT\[ctx.size\]: size of a square in each dimension of texture space
    pub scale: Vec<Float>,
    /// ULONG\[2\]
    pub att: [u32; 2],
}

/// TXTR_Gradient (0x00091001): gradient texture
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TxtrGradient {
    /// ULONG\[ctx.size * 2\]
    pub att: SmallArray<u32, 11>,
}

/// TXTR_Brick (0x00091002): brick texture
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TxtrBrick {
    /// COORFLOAT: thickness of mortar
    pub mortscale: Float,
    /// COORFLOAT\[ctx.size\]: size of brick
    pub scale: Vec<Float>,
    /// ULONG\[2\]
    pub attindex: [u32; 2],
}

/// TXTR_Wood (0x00091003): wood texture: indices to attributes for light-coloured wood,
/// dark-coloured wood and base attributes
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TxtrWood {
    /// FLOAT: the source types it lower-case `float`
    pub ringscale: Float,
    /// ULONG
    pub lightcolour: u32,
    /// ULONG
    pub darkcolour: u32,
}

/// TXTR_Wave (0x00092000): wave normal mapping
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TxtrWave {
    /// BOOL: whether the wave displaces the surface, or only its normals (BOOL)
    pub displacement: i16,
    /// FLOAT: phase of the wave
    pub phase: Float,
    /// FLOAT: amplitude of the wave
    pub amplitude: Float,
    /// FLOAT: wavelength of the wave
    pub wavelength: Float,
    /// FLOAT: damping of the wave
    pub damping: Float,
}

/// TXTR_BumpMap (0x00092001): bump map texture (requires TXTR_BitMap tag to precede it)
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TxtrBumpMap {
    /// FLOAT: height the bitmap's lowest value gives
    pub minheight: Float,
    /// FLOAT: height its highest value gives
    pub maxheight: Float,
}

/// A tag: one variant per tag of the schema, in tag-value order. A tag's data
/// is held in place when it is at most 48 bytes (three floats) and behind a
/// `Box` when larger, so that a `Tag` stays at 56 bytes.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Tag {
    /// OB3D_Name: name of entity (not null terminated)
    Ob3dName(Ob3dName),
    /// OB3D_Parent: index to parent entity
    Ob3dParent(Ob3dParent),
    /// OB3D_Clone: index to clone entity
    Ob3dClone(Ob3dClone),
    /// OB3D_RelSurf: index to the related surface (the source prints 'index to clone
    /// entity')
    Ob3dRelSurf(Ob3dRelSurf),
    /// OB3D_TimeStamp: timestamp for tags that follow
    Ob3dTimeStamp(Ob3dTimeStamp),
    /// OB3D_Cycle: start and length of cycle
    Ob3dCycle(Ob3dCycle),
    /// OB3D_Interpolation: interpolate parameters to next key-frame
    Ob3dInterpolation(Ob3dInterpolation),
    /// OB3D_Texture: index to entity's texture
    Ob3dTexture(Ob3dTexture),
    /// OB3D_Script: name of script
    Ob3dScript(Ob3dScript),
    /// VERT_Position: position of vertex at the indicated key-frame
    VertPosition(VertPosition),
    /// VERT_Velocity: velocity of vertex at the indicated key-frame
    VertVelocity(VertVelocity),
    /// SPLN_Basis: index to basis matrix for cubic spline
    SplnBasis(SplnBasis),
    /// SPLN_NURB_Order: order of NURB
    SplnNurbOrder(SplnNurbOrder),
    /// SPLN_TrimSurf: index to surface that this spline trims
    SplnTrimSurf(SplnTrimSurf),
    /// SPLN_NURBKnots: array of knot values for NURB
    SplnNurbKnots(SplnNurbKnots),
    /// SPLN_NURBWeights: array of weights for control points
    SplnNurbWeights(SplnNurbWeights),
    /// PRIM_Points: array of control point indices (for NURB and bicubic surfaces, numpts
    /// = upts*vpts where there are vpts rows of upts indices)
    PrimPoints(PrimPoints),
    /// PRIM_PolySmoothing: The smoothing variable describes the type of normal smoothing
    /// to use when rendering polygons.
    PrimPolySmoothing(PrimPolySmoothing),
    /// PRIM_SurfBasis: basis index for u and v direction
    PrimSurfBasis(PrimSurfBasis),
    /// PRIM_NURBOrder: order of NURB for both u and v directions
    PrimNurbOrder(PrimNurbOrder),
    /// PRIM_Contours: contours for both u and v direction
    PrimContours(PrimContours),
    /// PRIM_NURBKnots: NURB knots for both u and v direction
    PrimNurbKnots(PrimNurbKnots),
    /// PRIM_NURBWeights: array of weights for control points (the source sizes it
    /// numupts*numvpts)
    PrimNurbWeights(PrimNurbWeights),
    /// PRIM_TextureSpace: Mapping limits in texture space
    PrimTextureSpace(Box<PrimTextureSpace>),
    /// PRIM_RectangularSolid: rectangular solid; orientation/size/position determined by
    /// parent hierarchy
    PrimRectangularSolid,
    /// PRIM_Ellipsoid: ellipsoid; orientation/size/position determined by parent
    /// hierarchy
    PrimEllipsoid,
    /// PRIM_Prism: extrusion of any contour by a specified length: index to hierarchy
    /// containing the contour and parent hierarchy determines the size
    PrimPrism(PrimPrism),
    /// PRIM_SurfaceRevolution: a contour spun around a specific axis
    PrimSurfaceRevolution(PrimSurfaceRevolution),
    /// PRIM_SemiInfiniteSpace: a plane whose normal (right hand rule) defines the
    /// direction in which the space extends
    PrimSemiInfiniteSpace(Box<PrimSemiInfiniteSpace>),
    /// PRIM_RiSphere: sphere primitive ala RenderMan (for details the source refers to
    /// pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)
    PrimRiSphere(Box<PrimRiSphere>),
    /// PRIM_RiCone: cone primitive ala RenderMan (for details the source refers to pp.
    /// 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)
    PrimRiCone(PrimRiCone),
    /// PRIM_RiDisk: disk primitive ala RenderMan (for details the source refers to pp.
    /// 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)
    PrimRiDisk(PrimRiDisk),
    /// PRIM_RiCylinder: cylinder primitive ala RenderMan (for details the source refers
    /// to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)
    PrimRiCylinder(Box<PrimRiCylinder>),
    /// PRIM_Hyperboloid: hyperboloid primitive ala RenderMan (for details the source
    /// refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)
    PrimHyperboloid(Box<PrimHyperboloid>),
    /// PRIM_RiParaboloid: paraboloid primitive ala RenderMan (the source prints 'cylinder
    /// primitive') (for details the source refers to pp. 62-63 of the RenderMan Companion
    /// by Steve Upstill, Addison Wesley)
    PrimRiParaboloid(Box<PrimRiParaboloid>),
    /// PRIM_RiTorus: torus primitive ala RenderMan (the source prints 'cylinder
    /// primitive') (for details the source refers to pp. 62-63 of the RenderMan Companion
    /// by Steve Upstill, Addison Wesley)
    PrimRiTorus(Box<PrimRiTorus>),
    /// HIER_Type: type of hierarchy
    HierType(HierType),
    /// HIER_CustomTypeName: name of custom hierarchy type (not null terminated)
    HierCustomTypeName(HierCustomTypeName),
    /// HIER_HierStatus: status of hierarchy
    HierHierStatus(HierHierStatus),
    /// HIER_BoundingBox: bounding box of hierarchy
    HierBoundingBox(Box<HierBoundingBox>),
    /// HIER_LampType: lamp type/behaviour
    HierLampType(HierLampType),
    /// HIER_Size: size of axes
    HierSize(HierSize),
    /// HIER_Shear: size of shear components: 0 - X-axis Y-component, 1 - X-axis
    /// Z-component, 2 - Y-axis X-component, 3 - Y-axis Z-component, 4 - Z-axis
    /// X-component, 5 - Z-axis Y-component
    HierShear(Box<HierShear>),
    /// HIER_LocalOrigin: position wrt. parent's space
    HierLocalOrigin(HierLocalOrigin),
    /// HIER_Velocity: velocity wrt. parent's space
    HierVelocity(HierVelocity),
    /// HIER_Axes: normalized axes: row 0 - X axis, row 1 - Y axis, row 2 - Z axis
    HierAxes(Box<HierAxes>),
    /// HIER_YPRAngles: angles for yaw, pitch and roll
    HierYprAngles(HierYprAngles),
    /// HIER_XYZAngles: angles for X, Y and Z-axis rotations in this order
    HierXyzAngles(HierXyzAngles),
    /// HIER_Translate: translate last local origin using this vector
    HierTranslate(HierTranslate),
    /// HIER_RelYPRAngles: relative angles for yaw, pitch and roll from last key-frame
    HierRelYprAngles(HierRelYprAngles),
    /// HIER_RelXYZAngles: relative angles for X, Y and Z-axis rotations in this order
    /// from last key-frame
    HierRelXyzAngles(HierRelXyzAngles),
    /// OBSV_ObserverHierarchy: index to observer hierarchy
    ObsvObserverHierarchy(ObsvObserverHierarchy),
    /// OBSV_TargetHierarchy: index to target hierarchy
    ObsvTargetHierarchy(ObsvTargetHierarchy),
    /// OBSV_Observer: location of observer/camera
    ObsvObserver(ObsvObserver),
    /// OBSV_Target: location of target
    ObsvTarget(ObsvTarget),
    /// OBSV_Distance: distance to focal plane
    ObsvDistance(ObsvDistance),
    /// OBSV_Orientation: angles for yaw, pitch and roll of camera
    ObsvOrientation(ObsvOrientation),
    /// OBSV_Tilt: tilt angle of camera
    ObsvTilt(ObsvTilt),
    /// OBSV_FieldofView: field of view, in ANGLEUNITS (the source repeats
    /// OBSV_Separation's 'FLOAT separation; separation (for stereo)')
    ObsvFieldOfView(ObsvFieldOfView),
    /// OBSV_RecordingMedium: width/height of recording medium ie. 35mm film, CCD, etc.
    ObsvRecordingMedium(ObsvRecordingMedium),
    /// OBSV_FocalLength: focal length of lens : mm
    ObsvFocalLength(ObsvFocalLength),
    /// OBSV_Aperture: size of aperture in mm
    ObsvAperture(ObsvAperture),
    /// OBSV_StopNumber: stop number
    ObsvStopNumber(ObsvStopNumber),
    /// OBSV_ShutterSpeed: shutter speed
    ObsvShutterSpeed(ObsvShutterSpeed),
    /// OBSV_Separation: view separation (for stereoscopic views)
    ObsvSeparation(ObsvSeparation),
    /// DISP_WindowParms: parameters of windows in virtual screen coordinates
    DispWindowParms(DispWindowParms),
    /// DISP_ViewStatus: status of display
    DispViewStatus(DispViewStatus),
    /// DISP_FrameRate: framerate in display
    DispFrameRate(DispFrameRate),
    /// BACK_GroundTexture: index to ground texture
    BackGroundTexture(BackGroundTexture),
    /// BACK_SkyTexture: index to sky texture
    BackSkyTexture(BackSkyTexture),
    /// BACK_EnviroTexture: index to environment texture
    BackEnviroTexture(BackEnviroTexture),
    /// ATTR_ColourSize: number of colour components for attribute
    AttrColourSize(AttrColourSize),
    /// ATTR_Diffuse: diffuse colour components
    AttrDiffuse(AttrDiffuse),
    /// ATTR_Reflect: reflected colour components
    AttrReflect(AttrReflect),
    /// ATTR_Transmit: transmitted colour components
    AttrTransmit(AttrTransmit),
    /// ATTR_Ambient: ambient colour components
    AttrAmbient(AttrAmbient),
    /// ATTR_Illumin: illuminated colour components
    AttrIllumin(AttrIllumin),
    /// ATTR_Opacity: opacity (the source repeats 'illuminated colour components')
    AttrOpacity(AttrOpacity),
    /// ATTR_IndexRefract: indices of refraction for each colour components
    AttrIndexRefract(AttrIndexRefract),
    /// ATTR_SpecHighLight: parameters for specular highlights
    AttrSpecHighLight(AttrSpecHighLight),
    /// ATTR_PhongHighLight: parameters for Phong highlights
    AttrPhongHighLight(AttrPhongHighLight),
    /// ATTR_HighlightColour: highlight colour components
    AttrHighlightColour(AttrHighlightColour),
    /// ATTR_LightIntensity: intensity of light source
    AttrLightIntensity(AttrLightIntensity),
    /// ATTR_LightDirection: direction of light source
    AttrLightDirection(AttrLightDirection),
    /// ATTR_ConeLight: parameters for conic light source
    AttrConeLight(AttrConeLight),
    /// ATTR_AreaLight: sample grid size for area light source
    AttrAreaLight(AttrAreaLight),
    /// ATTR_Fog: fog parameters: fog colours and distance to start fog
    AttrFog(AttrFog),
    /// ATTR_DepthCue: depth cue parameters: min. and max. distance over which depth
    /// cueing will occur
    AttrDepthCue(Box<AttrDepthCue>),
    /// ATTR_EnvironIllumin: ambient illumination color components
    AttrEnvironIllumin(AttrEnvironIllumin),
    /// ATTR_EnvIndexRefract: index of refraction of the environment
    AttrEnvIndexRefract(AttrEnvIndexRefract),
    /// TXTR_Default: index to default attribute: serves as a base attribute to provide
    /// defaults to values not modified by additional texture tags
    TxtrDefault(TxtrDefault),
    /// TXTR_RenderType: tags following this one will define textures for the specified
    /// type of rendering
    TxtrRenderType(TxtrRenderType),
    /// TXTR_Space: the size of texture space
    TxtrSpace(TxtrSpace),
    /// TXTR_BoundingBox: bounding box of n-dimensional texture space
    TxtrBoundingBox(TxtrBoundingBox),
    /// TXTR_Center: limits of n-dimensional texture space
    TxtrCenter(TxtrCenter),
    /// TXTR_BitMap: bitmap texture
    TxtrBitMap(TxtrBitMap),
    /// TXTR_Checker: checker texture
    TxtrChecker(TxtrChecker),
    /// TXTR_Gradient: gradient texture
    TxtrGradient(TxtrGradient),
    /// TXTR_Brick: brick texture
    TxtrBrick(TxtrBrick),
    /// TXTR_Wood: wood texture: indices to attributes for light-coloured wood, dark-
    /// coloured wood and base attributes
    TxtrWood(TxtrWood),
    /// TXTR_Wave: wave normal mapping
    TxtrWave(Box<TxtrWave>),
    /// TXTR_BumpMap: bump map texture (requires TXTR_BitMap tag to precede it)
    TxtrBumpMap(TxtrBumpMap),
}

impl Tag {
    /// The tag's 32-bit value.
    pub fn id(&self) -> u32 {
        match self {
            Tag::Ob3dName(_) => crate::consts::tag::OB3D_NAME,
            Tag::Ob3dParent(_) => crate::consts::tag::OB3D_PARENT,
            Tag::Ob3dClone(_) => crate::consts::tag::OB3D_CLONE,
            Tag::Ob3dRelSurf(_) => crate::consts::tag::OB3D_REL_SURF,
            Tag::Ob3dTimeStamp(_) => crate::consts::tag::OB3D_TIME_STAMP,
            Tag::Ob3dCycle(_) => crate::consts::tag::OB3D_CYCLE,
            Tag::Ob3dInterpolation(_) => crate::consts::tag::OB3D_INTERPOLATION,
            Tag::Ob3dTexture(_) => crate::consts::tag::OB3D_TEXTURE,
            Tag::Ob3dScript(_) => crate::consts::tag::OB3D_SCRIPT,
            Tag::VertPosition(_) => crate::consts::tag::VERT_POSITION,
            Tag::VertVelocity(_) => crate::consts::tag::VERT_VELOCITY,
            Tag::SplnBasis(_) => crate::consts::tag::SPLN_BASIS,
            Tag::SplnNurbOrder(_) => crate::consts::tag::SPLN_NURB_ORDER,
            Tag::SplnTrimSurf(_) => crate::consts::tag::SPLN_TRIM_SURF,
            Tag::SplnNurbKnots(_) => crate::consts::tag::SPLN_NURB_KNOTS,
            Tag::SplnNurbWeights(_) => crate::consts::tag::SPLN_NURB_WEIGHTS,
            Tag::PrimPoints(_) => crate::consts::tag::PRIM_POINTS,
            Tag::PrimPolySmoothing(_) => crate::consts::tag::PRIM_POLY_SMOOTHING,
            Tag::PrimSurfBasis(_) => crate::consts::tag::PRIM_SURF_BASIS,
            Tag::PrimNurbOrder(_) => crate::consts::tag::PRIM_NURB_ORDER,
            Tag::PrimContours(_) => crate::consts::tag::PRIM_CONTOURS,
            Tag::PrimNurbKnots(_) => crate::consts::tag::PRIM_NURB_KNOTS,
            Tag::PrimNurbWeights(_) => crate::consts::tag::PRIM_NURB_WEIGHTS,
            Tag::PrimTextureSpace(_) => crate::consts::tag::PRIM_TEXTURE_SPACE,
            Tag::PrimRectangularSolid => crate::consts::tag::PRIM_RECTANGULAR_SOLID,
            Tag::PrimEllipsoid => crate::consts::tag::PRIM_ELLIPSOID,
            Tag::PrimPrism(_) => crate::consts::tag::PRIM_PRISM,
            Tag::PrimSurfaceRevolution(_) => crate::consts::tag::PRIM_SURFACE_REVOLUTION,
            Tag::PrimSemiInfiniteSpace(_) => crate::consts::tag::PRIM_SEMI_INFINITE_SPACE,
            Tag::PrimRiSphere(_) => crate::consts::tag::PRIM_RI_SPHERE,
            Tag::PrimRiCone(_) => crate::consts::tag::PRIM_RI_CONE,
            Tag::PrimRiDisk(_) => crate::consts::tag::PRIM_RI_DISK,
            Tag::PrimRiCylinder(_) => crate::consts::tag::PRIM_RI_CYLINDER,
            Tag::PrimHyperboloid(_) => crate::consts::tag::PRIM_HYPERBOLOID,
            Tag::PrimRiParaboloid(_) => crate::consts::tag::PRIM_RI_PARABOLOID,
            Tag::PrimRiTorus(_) => crate::consts::tag::PRIM_RI_TORUS,
            Tag::HierType(_) => crate::consts::tag::HIER_TYPE,
            Tag::HierCustomTypeName(_) => crate::consts::tag::HIER_CUSTOM_TYPE_NAME,
            Tag::HierHierStatus(_) => crate::consts::tag::HIER_HIER_STATUS,
            Tag::HierBoundingBox(_) => crate::consts::tag::HIER_BOUNDING_BOX,
            Tag::HierLampType(_) => crate::consts::tag::HIER_LAMP_TYPE,
            Tag::HierSize(_) => crate::consts::tag::HIER_SIZE,
            Tag::HierShear(_) => crate::consts::tag::HIER_SHEAR,
            Tag::HierLocalOrigin(_) => crate::consts::tag::HIER_LOCAL_ORIGIN,
            Tag::HierVelocity(_) => crate::consts::tag::HIER_VELOCITY,
            Tag::HierAxes(_) => crate::consts::tag::HIER_AXES,
            Tag::HierYprAngles(_) => crate::consts::tag::HIER_YPR_ANGLES,
            Tag::HierXyzAngles(_) => crate::consts::tag::HIER_XYZ_ANGLES,
            Tag::HierTranslate(_) => crate::consts::tag::HIER_TRANSLATE,
            Tag::HierRelYprAngles(_) => crate::consts::tag::HIER_REL_YPR_ANGLES,
            Tag::HierRelXyzAngles(_) => crate::consts::tag::HIER_REL_XYZ_ANGLES,
            Tag::ObsvObserverHierarchy(_) => crate::consts::tag::OBSV_OBSERVER_HIERARCHY,
            Tag::ObsvTargetHierarchy(_) => crate::consts::tag::OBSV_TARGET_HIERARCHY,
            Tag::ObsvObserver(_) => crate::consts::tag::OBSV_OBSERVER,
            Tag::ObsvTarget(_) => crate::consts::tag::OBSV_TARGET,
            Tag::ObsvDistance(_) => crate::consts::tag::OBSV_DISTANCE,
            Tag::ObsvOrientation(_) => crate::consts::tag::OBSV_ORIENTATION,
            Tag::ObsvTilt(_) => crate::consts::tag::OBSV_TILT,
            Tag::ObsvFieldOfView(_) => crate::consts::tag::OBSV_FIELD_OF_VIEW,
            Tag::ObsvRecordingMedium(_) => crate::consts::tag::OBSV_RECORDING_MEDIUM,
            Tag::ObsvFocalLength(_) => crate::consts::tag::OBSV_FOCAL_LENGTH,
            Tag::ObsvAperture(_) => crate::consts::tag::OBSV_APERTURE,
            Tag::ObsvStopNumber(_) => crate::consts::tag::OBSV_STOP_NUMBER,
            Tag::ObsvShutterSpeed(_) => crate::consts::tag::OBSV_SHUTTER_SPEED,
            Tag::ObsvSeparation(_) => crate::consts::tag::OBSV_SEPARATION,
            Tag::DispWindowParms(_) => crate::consts::tag::DISP_WINDOW_PARMS,
            Tag::DispViewStatus(_) => crate::consts::tag::DISP_VIEW_STATUS,
            Tag::DispFrameRate(_) => crate::consts::tag::DISP_FRAME_RATE,
            Tag::BackGroundTexture(_) => crate::consts::tag::BACK_GROUND_TEXTURE,
            Tag::BackSkyTexture(_) => crate::consts::tag::BACK_SKY_TEXTURE,
            Tag::BackEnviroTexture(_) => crate::consts::tag::BACK_ENVIRO_TEXTURE,
            Tag::AttrColourSize(_) => crate::consts::tag::ATTR_COLOUR_SIZE,
            Tag::AttrDiffuse(_) => crate::consts::tag::ATTR_DIFFUSE,
            Tag::AttrReflect(_) => crate::consts::tag::ATTR_REFLECT,
            Tag::AttrTransmit(_) => crate::consts::tag::ATTR_TRANSMIT,
            Tag::AttrAmbient(_) => crate::consts::tag::ATTR_AMBIENT,
            Tag::AttrIllumin(_) => crate::consts::tag::ATTR_ILLUMIN,
            Tag::AttrOpacity(_) => crate::consts::tag::ATTR_OPACITY,
            Tag::AttrIndexRefract(_) => crate::consts::tag::ATTR_INDEX_REFRACT,
            Tag::AttrSpecHighLight(_) => crate::consts::tag::ATTR_SPEC_HIGH_LIGHT,
            Tag::AttrPhongHighLight(_) => crate::consts::tag::ATTR_PHONG_HIGH_LIGHT,
            Tag::AttrHighlightColour(_) => crate::consts::tag::ATTR_HIGHLIGHT_COLOUR,
            Tag::AttrLightIntensity(_) => crate::consts::tag::ATTR_LIGHT_INTENSITY,
            Tag::AttrLightDirection(_) => crate::consts::tag::ATTR_LIGHT_DIRECTION,
            Tag::AttrConeLight(_) => crate::consts::tag::ATTR_CONE_LIGHT,
            Tag::AttrAreaLight(_) => crate::consts::tag::ATTR_AREA_LIGHT,
            Tag::AttrFog(_) => crate::consts::tag::ATTR_FOG,
            Tag::AttrDepthCue(_) => crate::consts::tag::ATTR_DEPTH_CUE,
            Tag::AttrEnvironIllumin(_) => crate::consts::tag::ATTR_ENVIRON_ILLUMIN,
            Tag::AttrEnvIndexRefract(_) => crate::consts::tag::ATTR_ENV_INDEX_REFRACT,
            Tag::TxtrDefault(_) => crate::consts::tag::TXTR_DEFAULT,
            Tag::TxtrRenderType(_) => crate::consts::tag::TXTR_RENDER_TYPE,
            Tag::TxtrSpace(_) => crate::consts::tag::TXTR_SPACE,
            Tag::TxtrBoundingBox(_) => crate::consts::tag::TXTR_BOUNDING_BOX,
            Tag::TxtrCenter(_) => crate::consts::tag::TXTR_CENTER,
            Tag::TxtrBitMap(_) => crate::consts::tag::TXTR_BIT_MAP,
            Tag::TxtrChecker(_) => crate::consts::tag::TXTR_CHECKER,
            Tag::TxtrGradient(_) => crate::consts::tag::TXTR_GRADIENT,
            Tag::TxtrBrick(_) => crate::consts::tag::TXTR_BRICK,
            Tag::TxtrWood(_) => crate::consts::tag::TXTR_WOOD,
            Tag::TxtrWave(_) => crate::consts::tag::TXTR_WAVE,
            Tag::TxtrBumpMap(_) => crate::consts::tag::TXTR_BUMP_MAP,
        }
    }

    /// The tag's schema name.
    pub fn name(&self) -> &'static str {
        match self {
            Tag::Ob3dName(_) => "OB3D_Name",
            Tag::Ob3dParent(_) => "OB3D_Parent",
            Tag::Ob3dClone(_) => "OB3D_Clone",
            Tag::Ob3dRelSurf(_) => "OB3D_RelSurf",
            Tag::Ob3dTimeStamp(_) => "OB3D_TimeStamp",
            Tag::Ob3dCycle(_) => "OB3D_Cycle",
            Tag::Ob3dInterpolation(_) => "OB3D_Interpolation",
            Tag::Ob3dTexture(_) => "OB3D_Texture",
            Tag::Ob3dScript(_) => "OB3D_Script",
            Tag::VertPosition(_) => "VERT_Position",
            Tag::VertVelocity(_) => "VERT_Velocity",
            Tag::SplnBasis(_) => "SPLN_Basis",
            Tag::SplnNurbOrder(_) => "SPLN_NURB_Order",
            Tag::SplnTrimSurf(_) => "SPLN_TrimSurf",
            Tag::SplnNurbKnots(_) => "SPLN_NURBKnots",
            Tag::SplnNurbWeights(_) => "SPLN_NURBWeights",
            Tag::PrimPoints(_) => "PRIM_Points",
            Tag::PrimPolySmoothing(_) => "PRIM_PolySmoothing",
            Tag::PrimSurfBasis(_) => "PRIM_SurfBasis",
            Tag::PrimNurbOrder(_) => "PRIM_NURBOrder",
            Tag::PrimContours(_) => "PRIM_Contours",
            Tag::PrimNurbKnots(_) => "PRIM_NURBKnots",
            Tag::PrimNurbWeights(_) => "PRIM_NURBWeights",
            Tag::PrimTextureSpace(_) => "PRIM_TextureSpace",
            Tag::PrimRectangularSolid => "PRIM_RectangularSolid",
            Tag::PrimEllipsoid => "PRIM_Ellipsoid",
            Tag::PrimPrism(_) => "PRIM_Prism",
            Tag::PrimSurfaceRevolution(_) => "PRIM_SurfaceRevolution",
            Tag::PrimSemiInfiniteSpace(_) => "PRIM_SemiInfiniteSpace",
            Tag::PrimRiSphere(_) => "PRIM_RiSphere",
            Tag::PrimRiCone(_) => "PRIM_RiCone",
            Tag::PrimRiDisk(_) => "PRIM_RiDisk",
            Tag::PrimRiCylinder(_) => "PRIM_RiCylinder",
            Tag::PrimHyperboloid(_) => "PRIM_Hyperboloid",
            Tag::PrimRiParaboloid(_) => "PRIM_RiParaboloid",
            Tag::PrimRiTorus(_) => "PRIM_RiTorus",
            Tag::HierType(_) => "HIER_Type",
            Tag::HierCustomTypeName(_) => "HIER_CustomTypeName",
            Tag::HierHierStatus(_) => "HIER_HierStatus",
            Tag::HierBoundingBox(_) => "HIER_BoundingBox",
            Tag::HierLampType(_) => "HIER_LampType",
            Tag::HierSize(_) => "HIER_Size",
            Tag::HierShear(_) => "HIER_Shear",
            Tag::HierLocalOrigin(_) => "HIER_LocalOrigin",
            Tag::HierVelocity(_) => "HIER_Velocity",
            Tag::HierAxes(_) => "HIER_Axes",
            Tag::HierYprAngles(_) => "HIER_YPRAngles",
            Tag::HierXyzAngles(_) => "HIER_XYZAngles",
            Tag::HierTranslate(_) => "HIER_Translate",
            Tag::HierRelYprAngles(_) => "HIER_RelYPRAngles",
            Tag::HierRelXyzAngles(_) => "HIER_RelXYZAngles",
            Tag::ObsvObserverHierarchy(_) => "OBSV_ObserverHierarchy",
            Tag::ObsvTargetHierarchy(_) => "OBSV_TargetHierarchy",
            Tag::ObsvObserver(_) => "OBSV_Observer",
            Tag::ObsvTarget(_) => "OBSV_Target",
            Tag::ObsvDistance(_) => "OBSV_Distance",
            Tag::ObsvOrientation(_) => "OBSV_Orientation",
            Tag::ObsvTilt(_) => "OBSV_Tilt",
            Tag::ObsvFieldOfView(_) => "OBSV_FieldofView",
            Tag::ObsvRecordingMedium(_) => "OBSV_RecordingMedium",
            Tag::ObsvFocalLength(_) => "OBSV_FocalLength",
            Tag::ObsvAperture(_) => "OBSV_Aperture",
            Tag::ObsvStopNumber(_) => "OBSV_StopNumber",
            Tag::ObsvShutterSpeed(_) => "OBSV_ShutterSpeed",
            Tag::ObsvSeparation(_) => "OBSV_Separation",
            Tag::DispWindowParms(_) => "DISP_WindowParms",
            Tag::DispViewStatus(_) => "DISP_ViewStatus",
            Tag::DispFrameRate(_) => "DISP_FrameRate",
            Tag::BackGroundTexture(_) => "BACK_GroundTexture",
            Tag::BackSkyTexture(_) => "BACK_SkyTexture",
            Tag::BackEnviroTexture(_) => "BACK_EnviroTexture",
            Tag::AttrColourSize(_) => "ATTR_ColourSize",
            Tag::AttrDiffuse(_) => "ATTR_Diffuse",
            Tag::AttrReflect(_) => "ATTR_Reflect",
            Tag::AttrTransmit(_) => "ATTR_Transmit",
            Tag::AttrAmbient(_) => "ATTR_Ambient",
            Tag::AttrIllumin(_) => "ATTR_Illumin",
            Tag::AttrOpacity(_) => "ATTR_Opacity",
            Tag::AttrIndexRefract(_) => "ATTR_IndexRefract",
            Tag::AttrSpecHighLight(_) => "ATTR_SpecHighLight",
            Tag::AttrPhongHighLight(_) => "ATTR_PhongHighLight",
            Tag::AttrHighlightColour(_) => "ATTR_HighlightColour",
            Tag::AttrLightIntensity(_) => "ATTR_LightIntensity",
            Tag::AttrLightDirection(_) => "ATTR_LightDirection",
            Tag::AttrConeLight(_) => "ATTR_ConeLight",
            Tag::AttrAreaLight(_) => "ATTR_AreaLight",
            Tag::AttrFog(_) => "ATTR_Fog",
            Tag::AttrDepthCue(_) => "ATTR_DepthCue",
            Tag::AttrEnvironIllumin(_) => "ATTR_EnvironIllumin",
            Tag::AttrEnvIndexRefract(_) => "ATTR_EnvIndexRefract",
            Tag::TxtrDefault(_) => "TXTR_Default",
            Tag::TxtrRenderType(_) => "TXTR_RenderType",
            Tag::TxtrSpace(_) => "TXTR_Space",
            Tag::TxtrBoundingBox(_) => "TXTR_BoundingBox",
            Tag::TxtrCenter(_) => "TXTR_Center",
            Tag::TxtrBitMap(_) => "TXTR_BitMap",
            Tag::TxtrChecker(_) => "TXTR_Checker",
            Tag::TxtrGradient(_) => "TXTR_Gradient",
            Tag::TxtrBrick(_) => "TXTR_Brick",
            Tag::TxtrWood(_) => "TXTR_Wood",
            Tag::TxtrWave(_) => "TXTR_Wave",
            Tag::TxtrBumpMap(_) => "TXTR_BumpMap",
        }
    }
}

/// PREF: Preferences for the reader code as well as any program preferences. "The
/// character array Prefs consists of lines of ASCII text terminated by newlines (\n). The
/// NumLines field tells you how many lines in case you want to read it in a line at a
/// time."
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct PrefChunk {
    /// UBYTE\[prefsize\]: lines of text, each `variable=value(s)` ending in a newline
    pub prefs: Latin1,
}

/// One record of a MACR chunk.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct MacrRecord {
    /// UBYTE\[namelen\]: name of macro
    pub name: Latin1,
    /// UBYTE\[macsize\]: lines of text ending in newlines
    pub macro_: Latin1,
}

/// MACR: Stores ASCII macros such as AREXX macros or scripts. "The character array Macro
/// consists of lines of ASCII text terminated by newlines (\n). The field maclines tells
/// you how many lines of text are in the macro in case you want to read it one line at a
/// time."
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct MacrChunk {
    /// The records, in file order.
    pub records: Vec<MacrRecord>,
}

/// One record of a SBAS chunk.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct SbasRecord {
    /// UWORD: basis number
    pub basisnum: SbasBasisNumberEnum,
    /// UWORD: point step
    pub step: u16,
    /// COORFLOAT\[16\]: basis matrix
    pub basis: [Float; 16],
}

/// SBAS: Defines the basis matrix to convert the control points of the spline to
/// coefficients for the cubic equation that describes the spline. "This chunk is only
/// required if bicubic surfaces or splines are stored in the file. The step parameter
/// dictates how to apply the basis matrix to splines which use more than 4 control points
/// but are still cubic in nature."
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct SbasChunk {
    /// The records, in file order.
    pub records: Vec<SbasRecord>,
}

/// One record of a TRGB chunk.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct TrgbRecord {
    /// FLOAT\[NumColours * 3\]: transformation matrix: for each colour component, its
    /// factors for R, G and B
    pub to_rgb: Vec<Float>,
}

/// TRGB: "This chunk is optional if all colour data is specified using the RGB colour
/// model. For any other colour model, this chunk should be present in order to specify
/// the number of components used for colours as well as the transformation matrix used to
/// multiply the colours in the file to RGB."
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct TrgbChunk {
    /// The records, in file order.
    pub records: Vec<TrgbRecord>,
}

/// One record of a VERT chunk.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct VertRecord {
    /// tags
    pub tags: SmallList<Tag>,
}

/// VERT: "The VERT chunk stores all vertex information. This structure is now tag-based
/// to allow for future expansion and flexibility."
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct VertChunk {
    /// The records, in file order.
    pub records: Vec<VertRecord>,
}

/// One record of a EDGE chunk.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct EdgeRecord {
    /// ULONG\[2\]: index to two points of edge
    pub points: [u32; 2],
    /// tags: hook for future tags
    pub tags: SmallList<Tag>,
}

/// EDGE: "The EDGE chunk stores all edges for programs that use a wireframe
/// representation in their editors or renderers. Programs that do not require edges do
/// not need to store this chunk in their files."
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct EdgeChunk {
    /// The records, in file order.
    pub records: Vec<EdgeRecord>,
}

/// One record of a SPLN chunk.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct SplnRecord {
    /// ULONG\[numpts\]: control pts indices
    pub points: SmallArray<u32, 11>,
    /// tags
    pub tags: SmallList<Tag>,
}

/// SPLN: "The SPLN chunk is used to store any spline information. By using various tags,
/// any cubic spline or NURB (non-uniform rational B-spline) can be stored."
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct SplnChunk {
    /// The records, in file order.
    pub records: Vec<SplnRecord>,
}

/// One record of a PRIM chunk.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct PrimRecord {
    /// tags
    pub tags: SmallList<Tag>,
}

/// PRIM: "This chunk will be used to specify primitive objects. It is tag-based, allowing
/// for expansion as different primitives are supported in the future." It can store any
/// primitive including bicubic surfaces, NURB surfaces or polygons.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct PrimChunk {
    /// The records, in file order.
    pub records: Vec<PrimRecord>,
}

/// One record of a HIER chunk.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct HierRecord {
    /// tags
    pub tags: SmallList<Tag>,
}

/// HIER: The Hierarchy chunk is used to describe the relationships between objects, paths
/// and lamps.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct HierChunk {
    /// The records, in file order.
    pub records: Vec<HierRecord>,
}

/// One record of a ATTR chunk.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct AttrRecord {
    /// tags
    pub tags: SmallList<Tag>,
}

/// ATTR: The ATTR chunk stores all information about attributes.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct AttrChunk {
    /// The records, in file order.
    pub records: Vec<AttrRecord>,
}

/// One record of a TXTR chunk.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct TxtrRecord {
    /// UBYTE\[namelen\]: name of texture
    pub name: Latin1,
    /// tags: number of tags for texture
    pub tags: SmallList<Tag>,
}

/// TXTR: The TXTR chunk stores all information about textures.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct TxtrChunk {
    /// The records, in file order.
    pub records: Vec<TxtrRecord>,
}

/// BACK: "The BACK chunk is used to store all information required to describe the
/// background of a rendered scene. As needs expand, tags can be added to accomodate
/// additional information."
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct BackChunk {
    /// tags
    pub tags: SmallList<Tag>,
}

/// One record of a OBSV chunk.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct ObsvRecord {
    /// tags
    pub tags: SmallList<Tag>,
}

/// OBSV: The OBSV chunk stores all parameters necessary to describe the view.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct ObsvChunk {
    /// The records, in file order.
    pub records: Vec<ObsvRecord>,
}

/// One record of a DISP chunk.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct DispRecord {
    /// tags
    pub tags: SmallList<Tag>,
}

/// DISP: The DISP chunk is to be used to save the various displays programs use.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct DispChunk {
    /// The records, in file order.
    pub records: Vec<DispRecord>,
}

/// A chunk kept verbatim: an unknown ID (R3), or a known chunk that lenient
/// decoding could not read (R17).  Written back unchanged.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RawChunk {
    /// The four-character chunk ID.
    pub id: [u8; 4],
    /// The chunk's bytes, without header or pad.
    pub data: Vec<u8>,
}

/// A chunk of the FORM.
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Chunk {
    /// A PREF chunk.
    Pref(PrefChunk),
    /// A MACR chunk.
    Macr(MacrChunk),
    /// A SBAS chunk.
    Sbas(SbasChunk),
    /// A TRGB chunk.
    Trgb(TrgbChunk),
    /// A VERT chunk.
    Vert(VertChunk),
    /// A EDGE chunk.
    Edge(EdgeChunk),
    /// A SPLN chunk.
    Spln(SplnChunk),
    /// A PRIM chunk.
    Prim(PrimChunk),
    /// A HIER chunk.
    Hier(HierChunk),
    /// A ATTR chunk.
    Attr(AttrChunk),
    /// A TXTR chunk.
    Txtr(TxtrChunk),
    /// A BACK chunk.
    Back(BackChunk),
    /// A OBSV chunk.
    Obsv(ObsvChunk),
    /// A DISP chunk.
    Disp(DispChunk),
    /// A chunk kept verbatim.
    Raw(RawChunk),
}

/// One record of a chunk of records, as streaming gives and takes them.
// Unboxed on purpose: a record is moved once per streamed item, and a Box
// would cost an allocation per record on the streaming hot path.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum Record {
    /// A record of a MACR chunk.
    Macr(MacrRecord),
    /// A record of a SBAS chunk.
    Sbas(SbasRecord),
    /// A record of a TRGB chunk.
    Trgb(TrgbRecord),
    /// A record of a VERT chunk.
    Vert(VertRecord),
    /// A record of a EDGE chunk.
    Edge(EdgeRecord),
    /// A record of a SPLN chunk.
    Spln(SplnRecord),
    /// A record of a PRIM chunk.
    Prim(PrimRecord),
    /// A record of a HIER chunk.
    Hier(HierRecord),
    /// A record of a ATTR chunk.
    Attr(AttrRecord),
    /// A record of a TXTR chunk.
    Txtr(TxtrRecord),
    /// A record of a OBSV chunk.
    Obsv(ObsvRecord),
    /// A record of a DISP chunk.
    Disp(DispRecord),
}

impl Record {
    /// The ID of the chunk this record belongs in.
    pub fn chunk_id(&self) -> [u8; 4] {
        match self {
            Record::Macr(_) => *b"MACR",
            Record::Sbas(_) => *b"SBAS",
            Record::Trgb(_) => *b"TRGB",
            Record::Vert(_) => *b"VERT",
            Record::Edge(_) => *b"EDGE",
            Record::Spln(_) => *b"SPLN",
            Record::Prim(_) => *b"PRIM",
            Record::Hier(_) => *b"HIER",
            Record::Attr(_) => *b"ATTR",
            Record::Txtr(_) => *b"TXTR",
            Record::Obsv(_) => *b"OBSV",
            Record::Disp(_) => *b"DISP",
        }
    }
}

/// A whole FORM OB3D: its chunks in file order.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Document {
    /// The chunks, in file order.
    pub chunks: Vec<Chunk>,
    /// What lenient decoding kept verbatim, and why (not part of the data).
    pub warnings: Vec<String>,
}
