// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
//! The zero-copy view: [`view`] checks a whole file with the decoder's
//! checks, in the decoder's order (the same first error as [`crate::decode`]),
//! and then chunks, records and tags are visited in file order with their
//! fields read from the file's bytes, allocating nothing.

use crate::codec::{end_check, pref_text_settings, Settings, State, CONTAINER};
use crate::consts::{
    DispViewStatusFlags, HierLampTypeEnum, HierStatusFlags, HierTypeEnum, Ob3dInterpolationFlags,
    PrimPolySmoothingEnum, PrimRevolutionAxisEnum, SbasBasisNumberEnum, TxtrRenderTypeFlags,
};
use crate::container::{be32, id4};
use crate::errors::Category;
use crate::messages;
use crate::model::{Chunk, Document, Tag};
use crate::runtime::{Error, Float, FloatRef, Floats, Ints, Latin1, Reader};

/// OB3D_Name's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ob3dNameView<'a> {
    /// UBYTE\[namelen\]: the entity's name
    pub name: &'a [u8],
}

/// OB3D_Parent's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ob3dParentView {
    /// ULONG
    pub parent: u32,
}

/// OB3D_Clone's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ob3dCloneView {
    /// ULONG
    pub clone: u32,
}

/// OB3D_RelSurf's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ob3dRelSurfView {
    /// ULONG
    pub relsurf: u32,
}

/// OB3D_TimeStamp's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ob3dTimeStampView<'a> {
    /// TIMEFLOAT
    pub timestamp: FloatRef<'a>,
}

/// OB3D_Cycle's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ob3dCycleView<'a> {
    /// TIMEFLOAT
    pub start: FloatRef<'a>,
    /// TIMEFLOAT
    pub length: FloatRef<'a>,
}

/// OB3D_Interpolation's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ob3dInterpolationView {
    /// ULONG
    pub status: Ob3dInterpolationFlags,
}

/// OB3D_Texture's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ob3dTextureView {
    /// ULONG
    pub texture: u32,
}

/// OB3D_Script's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Ob3dScriptView<'a> {
    /// UBYTE\[namelen\]: the script's name
    pub name: &'a [u8],
}

/// VERT_Position's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct VertPositionView<'a> {
    /// COORFLOAT\[3\]
    pub position: [FloatRef<'a>; 3],
}

/// VERT_Velocity's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct VertVelocityView<'a> {
    /// COORFLOAT\[3\]: the vertex's velocity (x, y, z) at the indicated key-frame
    pub velocity: [FloatRef<'a>; 3],
}

/// SPLN_Basis's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SplnBasisView {
    /// UWORD
    pub basisnum: SbasBasisNumberEnum,
}

/// SPLN_NURB_Order's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SplnNurbOrderView {
    /// UWORD: order of the NURB
    pub order: u16,
}

/// SPLN_TrimSurf's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SplnTrimSurfView {
    /// ULONG
    pub trimsurf: u32,
}

/// SPLN_NURBKnots's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SplnNurbKnotsView<'a> {
    /// FLOAT\[num\]: the NURB's knot values
    pub knots: Floats<'a>,
}

/// SPLN_NURBWeights's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SplnNurbWeightsView<'a> {
    /// COORFLOAT\[ctx.spln_numpts\]: one weight per control point
    pub weights: Floats<'a>,
}

/// PRIM_Points's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimPointsView<'a> {
    /// ULONG\[numpts\]
    pub points: Ints<'a, u32>,
}

/// PRIM_PolySmoothing's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimPolySmoothingView {
    /// UWORD
    pub smoothing: PrimPolySmoothingEnum,
}

/// PRIM_SurfBasis's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimSurfBasisView {
    /// UWORD
    pub ubasis: SbasBasisNumberEnum,
    /// UWORD
    pub vbasis: SbasBasisNumberEnum,
}

/// PRIM_NURBOrder's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimNurbOrderView {
    /// UWORD: order of the NURB in the u direction
    pub uorder: u16,
    /// UWORD: order of the NURB in the v direction
    pub vorder: u16,
}

/// PRIM_Contours's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimContoursView {
    /// UWORD: contours in the u direction
    pub ucon: u16,
    /// UWORD: contours in the v direction
    pub vcon: u16,
}

/// PRIM_NURBKnots's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimNurbKnotsView<'a> {
    /// FLOAT\[unum\]: the knots in the u direction
    pub uknots: Floats<'a>,
    /// FLOAT\[vnum\]: the knots in the v direction
    pub vknots: Floats<'a>,
}

/// PRIM_NURBWeights's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimNurbWeightsView<'a> {
    /// COORFLOAT\[ctx.prim_numpts\]: one weight per control point, numupts*numvpts of
    /// them
    pub weights: Floats<'a>,
}

/// PRIM_TextureSpace's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimTextureSpaceView<'a> {
    /// FLOAT: lowest u of the texture mapping
    pub umin: FloatRef<'a>,
    /// FLOAT: lowest v of the texture mapping
    pub vmin: FloatRef<'a>,
    /// FLOAT: highest u of the texture mapping
    pub umax: FloatRef<'a>,
    /// FLOAT: highest v of the texture mapping
    pub vmax: FloatRef<'a>,
}

/// PRIM_Prism's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimPrismView {
    /// ULONG
    pub hierindex: u32,
}

/// PRIM_SurfaceRevolution's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimSurfaceRevolutionView<'a> {
    /// UWORD: 0 - X, 1 - Y, 2 - Z
    pub axis: PrimRevolutionAxisEnum,
    /// FLOAT
    pub anglerev: FloatRef<'a>,
}

/// PRIM_SemiInfiniteSpace's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimSemiInfiniteSpaceView<'a> {
    /// COORFLOAT\[3\]: first vector spanning the plane (x, y, z); with vec2, its normal
    /// by the right-hand rule points where the space extends
    pub vec_1: [FloatRef<'a>; 3],
    /// COORFLOAT\[3\]: second vector spanning the plane (x, y, z)
    pub vec_2: [FloatRef<'a>; 3],
}

/// PRIM_RiSphere's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimRiSphereView<'a> {
    /// COORFLOAT
    pub radius: FloatRef<'a>,
    /// COORFLOAT
    pub zmin: FloatRef<'a>,
    /// COORFLOAT
    pub zmax: FloatRef<'a>,
    /// FLOAT
    pub thetamax: FloatRef<'a>,
}

/// PRIM_RiCone's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimRiConeView<'a> {
    /// COORFLOAT
    pub radius: FloatRef<'a>,
    /// COORFLOAT
    pub height: FloatRef<'a>,
    /// FLOAT
    pub thetamax: FloatRef<'a>,
}

/// PRIM_RiDisk's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimRiDiskView<'a> {
    /// COORFLOAT
    pub radius: FloatRef<'a>,
    /// COORFLOAT
    pub height: FloatRef<'a>,
    /// FLOAT
    pub thetamax: FloatRef<'a>,
}

/// PRIM_RiCylinder's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimRiCylinderView<'a> {
    /// COORFLOAT
    pub radius: FloatRef<'a>,
    /// COORFLOAT
    pub zmin: FloatRef<'a>,
    /// COORFLOAT
    pub zmax: FloatRef<'a>,
    /// FLOAT
    pub thetamax: FloatRef<'a>,
}

/// PRIM_Hyperboloid's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimHyperboloidView<'a> {
    /// COORFLOAT\[3\]: one end of the line swept into the hyperboloid (x, y, z)
    pub point_1: [FloatRef<'a>; 3],
    /// COORFLOAT\[3\]: the other end of that line (x, y, z)
    pub point_2: [FloatRef<'a>; 3],
    /// FLOAT
    pub thetamax: FloatRef<'a>,
}

/// PRIM_RiParaboloid's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimRiParaboloidView<'a> {
    /// COORFLOAT
    pub radiusmax: FloatRef<'a>,
    /// COORFLOAT
    pub zmin: FloatRef<'a>,
    /// COORFLOAT
    pub zmax: FloatRef<'a>,
    /// FLOAT
    pub thetamax: FloatRef<'a>,
}

/// PRIM_RiTorus's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimRiTorusView<'a> {
    /// COORFLOAT: radius of the torus's centre circle
    pub majorrad: FloatRef<'a>,
    /// COORFLOAT: radius of its tube
    pub minorrad: FloatRef<'a>,
    /// COORFLOAT: where the tube's sweep starts
    pub phimin: FloatRef<'a>,
    /// COORFLOAT: where the tube's sweep ends
    pub phimax: FloatRef<'a>,
    /// FLOAT: the sweep about the z axis
    pub thetamax: FloatRef<'a>,
}

/// HIER_Type's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HierTypeView {
    /// ULONG
    pub type_: HierTypeEnum,
}

/// HIER_CustomTypeName's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HierCustomTypeNameView<'a> {
    /// UBYTE\[namelen\]: the custom hierarchy type's name
    pub name: &'a [u8],
}

/// HIER_HierStatus's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HierHierStatusView {
    /// ULONG
    pub status: HierStatusFlags,
}

/// HIER_BoundingBox's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HierBoundingBoxView<'a> {
    /// FLOAT\[3\]: lowest corner of the hierarchy's bounding box (x, y, z)
    pub low: [FloatRef<'a>; 3],
    /// FLOAT\[3\]: highest corner (x, y, z)
    pub high: [FloatRef<'a>; 3],
}

/// HIER_LampType's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HierLampTypeView {
    /// UWORD
    pub lamptype: HierLampTypeEnum,
}

/// HIER_Size's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HierSizeView<'a> {
    /// COORFLOAT\[3\]: the length of each of the node's axes (X, Y, Z; R33)
    pub size: [FloatRef<'a>; 3],
}

/// HIER_Shear's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HierShearView<'a> {
    /// COORFLOAT\[6\]: shear components: X-axis Y and Z, Y-axis X and Z, Z-axis X and Y
    pub shear: [FloatRef<'a>; 6],
}

/// HIER_LocalOrigin's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HierLocalOriginView<'a> {
    /// COORFLOAT\[3\]
    pub locorig: [FloatRef<'a>; 3],
}

/// HIER_Velocity's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HierVelocityView<'a> {
    /// COORFLOAT\[3\]: the node's velocity in its parent's space (x, y, z)
    pub velocity: [FloatRef<'a>; 3],
}

/// HIER_Axes's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HierAxesView<'a> {
    /// COORFLOAT\[9\]: the node's normalized axes in its parent's space: row 0 X, row 1
    /// Y, row 2 Z (R33)
    pub axes: [FloatRef<'a>; 9],
}

/// HIER_YPRAngles's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HierYprAnglesView<'a> {
    /// FLOAT\[3\]
    pub yprang: [FloatRef<'a>; 3],
}

/// HIER_XYZAngles's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HierXyzAnglesView<'a> {
    /// FLOAT\[3\]
    pub xyzang: [FloatRef<'a>; 3],
}

/// HIER_Translate's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HierTranslateView<'a> {
    /// COORFLOAT\[3\]
    pub trans: [FloatRef<'a>; 3],
}

/// HIER_RelYPRAngles's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HierRelYprAnglesView<'a> {
    /// FLOAT\[3\]
    pub yprang: [FloatRef<'a>; 3],
}

/// HIER_RelXYZAngles's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HierRelXyzAnglesView<'a> {
    /// FLOAT\[3\]
    pub xyzang: [FloatRef<'a>; 3],
}

/// OBSV_ObserverHierarchy's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObsvObserverHierarchyView {
    /// ULONG
    pub index: u32,
}

/// OBSV_TargetHierarchy's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObsvTargetHierarchyView {
    /// ULONG
    pub index: u32,
}

/// OBSV_Observer's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObsvObserverView<'a> {
    /// COORFLOAT\[3\]: where the observer (camera) is (x, y, z)
    pub observer: [FloatRef<'a>; 3],
}

/// OBSV_Target's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObsvTargetView<'a> {
    /// COORFLOAT\[3\]: where it looks (x, y, z)
    pub target: [FloatRef<'a>; 3],
}

/// OBSV_Distance's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObsvDistanceView<'a> {
    /// COORFLOAT\[3\]
    pub distance: [FloatRef<'a>; 3],
}

/// OBSV_Orientation's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObsvOrientationView<'a> {
    /// FLOAT\[3\]
    pub yprang: [FloatRef<'a>; 3],
}

/// OBSV_Tilt's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObsvTiltView<'a> {
    /// FLOAT
    pub tilt: FloatRef<'a>,
}

/// OBSV_FieldofView's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObsvFieldOfViewView<'a> {
    /// FLOAT
    pub fieldofview: FloatRef<'a>,
}

/// OBSV_RecordingMedium's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObsvRecordingMediumView<'a> {
    /// FLOAT: width of the recording medium (35 mm film, a CCD...)
    pub recwidth: FloatRef<'a>,
    /// FLOAT: height of the recording medium
    pub recheight: FloatRef<'a>,
}

/// OBSV_FocalLength's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObsvFocalLengthView<'a> {
    /// FLOAT: focal length of the lens, in mm
    pub focal_length: FloatRef<'a>,
}

/// OBSV_Aperture's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObsvApertureView<'a> {
    /// FLOAT: size of the aperture, in mm
    pub aperture: FloatRef<'a>,
}

/// OBSV_StopNumber's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObsvStopNumberView<'a> {
    /// FLOAT: the stop number (f-number)
    pub stopnum: FloatRef<'a>,
}

/// OBSV_ShutterSpeed's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObsvShutterSpeedView<'a> {
    /// FLOAT: the shutter speed
    pub shutspeed: FloatRef<'a>,
}

/// OBSV_Separation's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObsvSeparationView<'a> {
    /// FLOAT: view separation for stereoscopic views
    pub separation: FloatRef<'a>,
}

/// DISP_WindowParms's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DispWindowParmsView {
    /// WORD: the window's left edge, in virtual screen coordinates
    pub left: i16,
    /// WORD: its top edge
    pub top: i16,
    /// WORD: its width
    pub width: i16,
    /// WORD: its height
    pub height: i16,
}

/// DISP_ViewStatus's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DispViewStatusView {
    /// ULONG
    pub viewstatus: DispViewStatusFlags,
}

/// DISP_FrameRate's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DispFrameRateView<'a> {
    /// FLOAT: frame rate of the display
    pub framerate: FloatRef<'a>,
}

/// BACK_GroundTexture's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BackGroundTextureView {
    /// ULONG
    pub texindex: u32,
}

/// BACK_SkyTexture's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BackSkyTextureView {
    /// ULONG
    pub texindex: u32,
}

/// BACK_EnviroTexture's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BackEnviroTextureView {
    /// ULONG
    pub texindex: u32,
}

/// ATTR_ColourSize's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrColourSizeView {
    /// UWORD: number of colour components of the colours after it in the record
    /// (ctx.cols, R18)
    pub cols: u16,
}

/// ATTR_Diffuse's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrDiffuseView<'a> {
    /// ATTFLOAT\[ctx.cols\]: diffuse colour, one value per colour component
    pub diffuse: Floats<'a>,
}

/// ATTR_Reflect's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrReflectView<'a> {
    /// ATTFLOAT\[ctx.cols\]: reflected colour, one value per colour component
    pub reflect: Floats<'a>,
}

/// ATTR_Transmit's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrTransmitView<'a> {
    /// ATTFLOAT\[ctx.cols\]: transmitted colour, one value per colour component
    pub transmit: Floats<'a>,
}

/// ATTR_Ambient's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrAmbientView<'a> {
    /// ATTFLOAT\[ctx.cols\]: ambient colour, one value per colour component
    pub ambient: Floats<'a>,
}

/// ATTR_Illumin's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrIlluminView<'a> {
    /// ATTFLOAT\[ctx.cols\]: illuminated (self-lit) colour, one value per colour
    /// component
    pub illumin: Floats<'a>,
}

/// ATTR_Opacity's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrOpacityView<'a> {
    /// ATTFLOAT: opacity (the source repeats 'illuminated colour components' here)
    pub opacity: FloatRef<'a>,
}

/// ATTR_IndexRefract's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrIndexRefractView<'a> {
    /// FLOAT\[ctx.cols\]: index of refraction, one per colour component
    pub indexref: Floats<'a>,
}

/// ATTR_SpecHighLight's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrSpecHighLightView<'a> {
    /// ATTFLOAT: strength of the specular highlight
    pub specularpercent: FloatRef<'a>,
    /// ATTFLOAT: roughness of the surface for the specular highlight
    pub roughness: FloatRef<'a>,
}

/// ATTR_PhongHighLight's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrPhongHighLightView<'a> {
    /// ATTFLOAT: strength of the Phong highlight
    pub phongpercent: FloatRef<'a>,
    /// ATTFLOAT: size (exponent) of the Phong highlight
    pub phongsize: FloatRef<'a>,
}

/// ATTR_HighlightColour's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrHighlightColourView<'a> {
    /// ATTFLOAT\[ctx.cols\]: highlight colour, one value per colour component
    pub highlight: Floats<'a>,
}

/// ATTR_LightIntensity's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrLightIntensityView<'a> {
    /// ATTFLOAT: intensity of the light source
    pub intensity: FloatRef<'a>,
}

/// ATTR_LightDirection's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrLightDirectionView<'a> {
    /// COORFLOAT\[3\]: direction of the light source (x, y, z)
    pub dir: [FloatRef<'a>; 3],
}

/// ATTR_ConeLight's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrConeLightView<'a> {
    /// FLOAT
    pub coneangle: FloatRef<'a>,
    /// FLOAT
    pub conedeltaangle: FloatRef<'a>,
    /// FLOAT: how the beam's intensity is distributed across the cone
    pub beamdistrib: FloatRef<'a>,
}

/// ATTR_AreaLight's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrAreaLightView {
    /// UWORD: samples across the area light's grid
    pub width: u16,
    /// UWORD: samples down the grid
    pub height: u16,
}

/// ATTR_Fog's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrFogView<'a> {
    /// ATTFLOAT\[ctx.cols\]: fog colour, one value per colour component
    pub col: Floats<'a>,
    /// FLOAT
    pub mindist: FloatRef<'a>,
}

/// ATTR_DepthCue's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrDepthCueView<'a> {
    /// ATTFLOAT\[ctx.cols\]: depth-cue colour, one value per colour component
    pub col: Floats<'a>,
    /// FLOAT
    pub mindist: FloatRef<'a>,
    /// FLOAT
    pub maxdist: FloatRef<'a>,
}

/// ATTR_EnvironIllumin's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrEnvironIlluminView<'a> {
    /// ATTFLOAT\[ctx.cols\]: ambient illumination of the environment, one value per
    /// colour component
    pub illum: Floats<'a>,
}

/// ATTR_EnvIndexRefract's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrEnvIndexRefractView<'a> {
    /// FLOAT: index of refraction of the environment
    pub index: FloatRef<'a>,
}

/// TXTR_Default's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TxtrDefaultView {
    /// ULONG
    pub attindex: u32,
}

/// TXTR_RenderType's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TxtrRenderTypeView {
    /// ULONG
    pub rendertype: TxtrRenderTypeFlags,
}

/// TXTR_Space's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TxtrSpaceView {
    /// UWORD: dimensions of the texture space for the tags after it in the record
    /// (ctx.size, R18)
    pub size: u16,
}

/// TXTR_BoundingBox's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TxtrBoundingBoxView<'a> {
    /// COORFLOAT\[ctx.size\]: lowest corner of the n-dimensional texture space
    pub low: Floats<'a>,
    /// COORFLOAT\[ctx.size\]: highest corner
    pub high: Floats<'a>,
}

/// TXTR_Center's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TxtrCenterView<'a> {
    /// COORFLOAT\[ctx.size\]: limits (centre) of the n-dimensional texture space
    pub cen: Floats<'a>,
}

/// TXTR_BitMap's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TxtrBitMapView<'a> {
    /// UBYTE\[namelen\]: (not null terminated)
    pub name: &'a [u8],
    /// UWORD: the bitmap's channel (the source does not say more; converters write 0,
    /// R34)
    pub channel: u16,
}

/// TXTR_Checker's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TxtrCheckerView<'a> {
    /// COORFLOAT\[ctx.size\]: size of a square in each dimension of texture space
    pub scale: Floats<'a>,
    /// ULONG\[2\]
    pub att: [u32; 2],
}

/// TXTR_Gradient's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TxtrGradientView<'a> {
    /// ULONG\[ctx.size * 2\]
    pub att: Ints<'a, u32>,
}

/// TXTR_Brick's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TxtrBrickView<'a> {
    /// COORFLOAT: thickness of mortar
    pub mortscale: FloatRef<'a>,
    /// COORFLOAT\[ctx.size\]: size of brick
    pub scale: Floats<'a>,
    /// ULONG\[2\]
    pub attindex: [u32; 2],
}

/// TXTR_Wood's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TxtrWoodView<'a> {
    /// FLOAT: the source types it lower-case `float`
    pub ringscale: FloatRef<'a>,
    /// ULONG
    pub lightcolour: u32,
    /// ULONG
    pub darkcolour: u32,
}

/// TXTR_Wave's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TxtrWaveView<'a> {
    /// BOOL: whether the wave displaces the surface, or only its normals (BOOL)
    pub displacement: i16,
    /// FLOAT: phase of the wave
    pub phase: FloatRef<'a>,
    /// FLOAT: amplitude of the wave
    pub amplitude: FloatRef<'a>,
    /// FLOAT: wavelength of the wave
    pub wavelength: FloatRef<'a>,
    /// FLOAT: damping of the wave
    pub damping: FloatRef<'a>,
}

/// TXTR_BumpMap's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TxtrBumpMapView<'a> {
    /// FLOAT: height the bitmap's lowest value gives
    pub minheight: FloatRef<'a>,
    /// FLOAT: height its highest value gives
    pub maxheight: FloatRef<'a>,
}

/// A tag as a record's [`TagsView`] gives it: one variant per tag of the schema.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum TagView<'a> {
    /// OB3D_Name.
    Ob3dName(Ob3dNameView<'a>),
    /// OB3D_Parent.
    Ob3dParent(Ob3dParentView),
    /// OB3D_Clone.
    Ob3dClone(Ob3dCloneView),
    /// OB3D_RelSurf.
    Ob3dRelSurf(Ob3dRelSurfView),
    /// OB3D_TimeStamp.
    Ob3dTimeStamp(Ob3dTimeStampView<'a>),
    /// OB3D_Cycle.
    Ob3dCycle(Ob3dCycleView<'a>),
    /// OB3D_Interpolation.
    Ob3dInterpolation(Ob3dInterpolationView),
    /// OB3D_Texture.
    Ob3dTexture(Ob3dTextureView),
    /// OB3D_Script.
    Ob3dScript(Ob3dScriptView<'a>),
    /// VERT_Position.
    VertPosition(VertPositionView<'a>),
    /// VERT_Velocity.
    VertVelocity(VertVelocityView<'a>),
    /// SPLN_Basis.
    SplnBasis(SplnBasisView),
    /// SPLN_NURB_Order.
    SplnNurbOrder(SplnNurbOrderView),
    /// SPLN_TrimSurf.
    SplnTrimSurf(SplnTrimSurfView),
    /// SPLN_NURBKnots.
    SplnNurbKnots(SplnNurbKnotsView<'a>),
    /// SPLN_NURBWeights.
    SplnNurbWeights(SplnNurbWeightsView<'a>),
    /// PRIM_Points.
    PrimPoints(PrimPointsView<'a>),
    /// PRIM_PolySmoothing.
    PrimPolySmoothing(PrimPolySmoothingView),
    /// PRIM_SurfBasis.
    PrimSurfBasis(PrimSurfBasisView),
    /// PRIM_NURBOrder.
    PrimNurbOrder(PrimNurbOrderView),
    /// PRIM_Contours.
    PrimContours(PrimContoursView),
    /// PRIM_NURBKnots.
    PrimNurbKnots(PrimNurbKnotsView<'a>),
    /// PRIM_NURBWeights.
    PrimNurbWeights(PrimNurbWeightsView<'a>),
    /// PRIM_TextureSpace.
    PrimTextureSpace(PrimTextureSpaceView<'a>),
    /// PRIM_RectangularSolid.
    PrimRectangularSolid,
    /// PRIM_Ellipsoid.
    PrimEllipsoid,
    /// PRIM_Prism.
    PrimPrism(PrimPrismView),
    /// PRIM_SurfaceRevolution.
    PrimSurfaceRevolution(PrimSurfaceRevolutionView<'a>),
    /// PRIM_SemiInfiniteSpace.
    PrimSemiInfiniteSpace(PrimSemiInfiniteSpaceView<'a>),
    /// PRIM_RiSphere.
    PrimRiSphere(PrimRiSphereView<'a>),
    /// PRIM_RiCone.
    PrimRiCone(PrimRiConeView<'a>),
    /// PRIM_RiDisk.
    PrimRiDisk(PrimRiDiskView<'a>),
    /// PRIM_RiCylinder.
    PrimRiCylinder(PrimRiCylinderView<'a>),
    /// PRIM_Hyperboloid.
    PrimHyperboloid(PrimHyperboloidView<'a>),
    /// PRIM_RiParaboloid.
    PrimRiParaboloid(PrimRiParaboloidView<'a>),
    /// PRIM_RiTorus.
    PrimRiTorus(PrimRiTorusView<'a>),
    /// HIER_Type.
    HierType(HierTypeView),
    /// HIER_CustomTypeName.
    HierCustomTypeName(HierCustomTypeNameView<'a>),
    /// HIER_HierStatus.
    HierHierStatus(HierHierStatusView),
    /// HIER_BoundingBox.
    HierBoundingBox(HierBoundingBoxView<'a>),
    /// HIER_LampType.
    HierLampType(HierLampTypeView),
    /// HIER_Size.
    HierSize(HierSizeView<'a>),
    /// HIER_Shear.
    HierShear(HierShearView<'a>),
    /// HIER_LocalOrigin.
    HierLocalOrigin(HierLocalOriginView<'a>),
    /// HIER_Velocity.
    HierVelocity(HierVelocityView<'a>),
    /// HIER_Axes.
    HierAxes(HierAxesView<'a>),
    /// HIER_YPRAngles.
    HierYprAngles(HierYprAnglesView<'a>),
    /// HIER_XYZAngles.
    HierXyzAngles(HierXyzAnglesView<'a>),
    /// HIER_Translate.
    HierTranslate(HierTranslateView<'a>),
    /// HIER_RelYPRAngles.
    HierRelYprAngles(HierRelYprAnglesView<'a>),
    /// HIER_RelXYZAngles.
    HierRelXyzAngles(HierRelXyzAnglesView<'a>),
    /// OBSV_ObserverHierarchy.
    ObsvObserverHierarchy(ObsvObserverHierarchyView),
    /// OBSV_TargetHierarchy.
    ObsvTargetHierarchy(ObsvTargetHierarchyView),
    /// OBSV_Observer.
    ObsvObserver(ObsvObserverView<'a>),
    /// OBSV_Target.
    ObsvTarget(ObsvTargetView<'a>),
    /// OBSV_Distance.
    ObsvDistance(ObsvDistanceView<'a>),
    /// OBSV_Orientation.
    ObsvOrientation(ObsvOrientationView<'a>),
    /// OBSV_Tilt.
    ObsvTilt(ObsvTiltView<'a>),
    /// OBSV_FieldofView.
    ObsvFieldOfView(ObsvFieldOfViewView<'a>),
    /// OBSV_RecordingMedium.
    ObsvRecordingMedium(ObsvRecordingMediumView<'a>),
    /// OBSV_FocalLength.
    ObsvFocalLength(ObsvFocalLengthView<'a>),
    /// OBSV_Aperture.
    ObsvAperture(ObsvApertureView<'a>),
    /// OBSV_StopNumber.
    ObsvStopNumber(ObsvStopNumberView<'a>),
    /// OBSV_ShutterSpeed.
    ObsvShutterSpeed(ObsvShutterSpeedView<'a>),
    /// OBSV_Separation.
    ObsvSeparation(ObsvSeparationView<'a>),
    /// DISP_WindowParms.
    DispWindowParms(DispWindowParmsView),
    /// DISP_ViewStatus.
    DispViewStatus(DispViewStatusView),
    /// DISP_FrameRate.
    DispFrameRate(DispFrameRateView<'a>),
    /// BACK_GroundTexture.
    BackGroundTexture(BackGroundTextureView),
    /// BACK_SkyTexture.
    BackSkyTexture(BackSkyTextureView),
    /// BACK_EnviroTexture.
    BackEnviroTexture(BackEnviroTextureView),
    /// ATTR_ColourSize.
    AttrColourSize(AttrColourSizeView),
    /// ATTR_Diffuse.
    AttrDiffuse(AttrDiffuseView<'a>),
    /// ATTR_Reflect.
    AttrReflect(AttrReflectView<'a>),
    /// ATTR_Transmit.
    AttrTransmit(AttrTransmitView<'a>),
    /// ATTR_Ambient.
    AttrAmbient(AttrAmbientView<'a>),
    /// ATTR_Illumin.
    AttrIllumin(AttrIlluminView<'a>),
    /// ATTR_Opacity.
    AttrOpacity(AttrOpacityView<'a>),
    /// ATTR_IndexRefract.
    AttrIndexRefract(AttrIndexRefractView<'a>),
    /// ATTR_SpecHighLight.
    AttrSpecHighLight(AttrSpecHighLightView<'a>),
    /// ATTR_PhongHighLight.
    AttrPhongHighLight(AttrPhongHighLightView<'a>),
    /// ATTR_HighlightColour.
    AttrHighlightColour(AttrHighlightColourView<'a>),
    /// ATTR_LightIntensity.
    AttrLightIntensity(AttrLightIntensityView<'a>),
    /// ATTR_LightDirection.
    AttrLightDirection(AttrLightDirectionView<'a>),
    /// ATTR_ConeLight.
    AttrConeLight(AttrConeLightView<'a>),
    /// ATTR_AreaLight.
    AttrAreaLight(AttrAreaLightView),
    /// ATTR_Fog.
    AttrFog(AttrFogView<'a>),
    /// ATTR_DepthCue.
    AttrDepthCue(AttrDepthCueView<'a>),
    /// ATTR_EnvironIllumin.
    AttrEnvironIllumin(AttrEnvironIlluminView<'a>),
    /// ATTR_EnvIndexRefract.
    AttrEnvIndexRefract(AttrEnvIndexRefractView<'a>),
    /// TXTR_Default.
    TxtrDefault(TxtrDefaultView),
    /// TXTR_RenderType.
    TxtrRenderType(TxtrRenderTypeView),
    /// TXTR_Space.
    TxtrSpace(TxtrSpaceView),
    /// TXTR_BoundingBox.
    TxtrBoundingBox(TxtrBoundingBoxView<'a>),
    /// TXTR_Center.
    TxtrCenter(TxtrCenterView<'a>),
    /// TXTR_BitMap.
    TxtrBitMap(TxtrBitMapView<'a>),
    /// TXTR_Checker.
    TxtrChecker(TxtrCheckerView<'a>),
    /// TXTR_Gradient.
    TxtrGradient(TxtrGradientView<'a>),
    /// TXTR_Brick.
    TxtrBrick(TxtrBrickView<'a>),
    /// TXTR_Wood.
    TxtrWood(TxtrWoodView<'a>),
    /// TXTR_Wave.
    TxtrWave(TxtrWaveView<'a>),
    /// TXTR_BumpMap.
    TxtrBumpMap(TxtrBumpMapView<'a>),
}

impl TagView<'_> {
    /// The tag's 32-bit value.
    pub fn id(&self) -> u32 {
        match self {
            TagView::Ob3dName(_) => crate::consts::tag::OB3D_NAME,
            TagView::Ob3dParent(_) => crate::consts::tag::OB3D_PARENT,
            TagView::Ob3dClone(_) => crate::consts::tag::OB3D_CLONE,
            TagView::Ob3dRelSurf(_) => crate::consts::tag::OB3D_REL_SURF,
            TagView::Ob3dTimeStamp(_) => crate::consts::tag::OB3D_TIME_STAMP,
            TagView::Ob3dCycle(_) => crate::consts::tag::OB3D_CYCLE,
            TagView::Ob3dInterpolation(_) => crate::consts::tag::OB3D_INTERPOLATION,
            TagView::Ob3dTexture(_) => crate::consts::tag::OB3D_TEXTURE,
            TagView::Ob3dScript(_) => crate::consts::tag::OB3D_SCRIPT,
            TagView::VertPosition(_) => crate::consts::tag::VERT_POSITION,
            TagView::VertVelocity(_) => crate::consts::tag::VERT_VELOCITY,
            TagView::SplnBasis(_) => crate::consts::tag::SPLN_BASIS,
            TagView::SplnNurbOrder(_) => crate::consts::tag::SPLN_NURB_ORDER,
            TagView::SplnTrimSurf(_) => crate::consts::tag::SPLN_TRIM_SURF,
            TagView::SplnNurbKnots(_) => crate::consts::tag::SPLN_NURB_KNOTS,
            TagView::SplnNurbWeights(_) => crate::consts::tag::SPLN_NURB_WEIGHTS,
            TagView::PrimPoints(_) => crate::consts::tag::PRIM_POINTS,
            TagView::PrimPolySmoothing(_) => crate::consts::tag::PRIM_POLY_SMOOTHING,
            TagView::PrimSurfBasis(_) => crate::consts::tag::PRIM_SURF_BASIS,
            TagView::PrimNurbOrder(_) => crate::consts::tag::PRIM_NURB_ORDER,
            TagView::PrimContours(_) => crate::consts::tag::PRIM_CONTOURS,
            TagView::PrimNurbKnots(_) => crate::consts::tag::PRIM_NURB_KNOTS,
            TagView::PrimNurbWeights(_) => crate::consts::tag::PRIM_NURB_WEIGHTS,
            TagView::PrimTextureSpace(_) => crate::consts::tag::PRIM_TEXTURE_SPACE,
            TagView::PrimRectangularSolid => crate::consts::tag::PRIM_RECTANGULAR_SOLID,
            TagView::PrimEllipsoid => crate::consts::tag::PRIM_ELLIPSOID,
            TagView::PrimPrism(_) => crate::consts::tag::PRIM_PRISM,
            TagView::PrimSurfaceRevolution(_) => crate::consts::tag::PRIM_SURFACE_REVOLUTION,
            TagView::PrimSemiInfiniteSpace(_) => crate::consts::tag::PRIM_SEMI_INFINITE_SPACE,
            TagView::PrimRiSphere(_) => crate::consts::tag::PRIM_RI_SPHERE,
            TagView::PrimRiCone(_) => crate::consts::tag::PRIM_RI_CONE,
            TagView::PrimRiDisk(_) => crate::consts::tag::PRIM_RI_DISK,
            TagView::PrimRiCylinder(_) => crate::consts::tag::PRIM_RI_CYLINDER,
            TagView::PrimHyperboloid(_) => crate::consts::tag::PRIM_HYPERBOLOID,
            TagView::PrimRiParaboloid(_) => crate::consts::tag::PRIM_RI_PARABOLOID,
            TagView::PrimRiTorus(_) => crate::consts::tag::PRIM_RI_TORUS,
            TagView::HierType(_) => crate::consts::tag::HIER_TYPE,
            TagView::HierCustomTypeName(_) => crate::consts::tag::HIER_CUSTOM_TYPE_NAME,
            TagView::HierHierStatus(_) => crate::consts::tag::HIER_HIER_STATUS,
            TagView::HierBoundingBox(_) => crate::consts::tag::HIER_BOUNDING_BOX,
            TagView::HierLampType(_) => crate::consts::tag::HIER_LAMP_TYPE,
            TagView::HierSize(_) => crate::consts::tag::HIER_SIZE,
            TagView::HierShear(_) => crate::consts::tag::HIER_SHEAR,
            TagView::HierLocalOrigin(_) => crate::consts::tag::HIER_LOCAL_ORIGIN,
            TagView::HierVelocity(_) => crate::consts::tag::HIER_VELOCITY,
            TagView::HierAxes(_) => crate::consts::tag::HIER_AXES,
            TagView::HierYprAngles(_) => crate::consts::tag::HIER_YPR_ANGLES,
            TagView::HierXyzAngles(_) => crate::consts::tag::HIER_XYZ_ANGLES,
            TagView::HierTranslate(_) => crate::consts::tag::HIER_TRANSLATE,
            TagView::HierRelYprAngles(_) => crate::consts::tag::HIER_REL_YPR_ANGLES,
            TagView::HierRelXyzAngles(_) => crate::consts::tag::HIER_REL_XYZ_ANGLES,
            TagView::ObsvObserverHierarchy(_) => crate::consts::tag::OBSV_OBSERVER_HIERARCHY,
            TagView::ObsvTargetHierarchy(_) => crate::consts::tag::OBSV_TARGET_HIERARCHY,
            TagView::ObsvObserver(_) => crate::consts::tag::OBSV_OBSERVER,
            TagView::ObsvTarget(_) => crate::consts::tag::OBSV_TARGET,
            TagView::ObsvDistance(_) => crate::consts::tag::OBSV_DISTANCE,
            TagView::ObsvOrientation(_) => crate::consts::tag::OBSV_ORIENTATION,
            TagView::ObsvTilt(_) => crate::consts::tag::OBSV_TILT,
            TagView::ObsvFieldOfView(_) => crate::consts::tag::OBSV_FIELD_OF_VIEW,
            TagView::ObsvRecordingMedium(_) => crate::consts::tag::OBSV_RECORDING_MEDIUM,
            TagView::ObsvFocalLength(_) => crate::consts::tag::OBSV_FOCAL_LENGTH,
            TagView::ObsvAperture(_) => crate::consts::tag::OBSV_APERTURE,
            TagView::ObsvStopNumber(_) => crate::consts::tag::OBSV_STOP_NUMBER,
            TagView::ObsvShutterSpeed(_) => crate::consts::tag::OBSV_SHUTTER_SPEED,
            TagView::ObsvSeparation(_) => crate::consts::tag::OBSV_SEPARATION,
            TagView::DispWindowParms(_) => crate::consts::tag::DISP_WINDOW_PARMS,
            TagView::DispViewStatus(_) => crate::consts::tag::DISP_VIEW_STATUS,
            TagView::DispFrameRate(_) => crate::consts::tag::DISP_FRAME_RATE,
            TagView::BackGroundTexture(_) => crate::consts::tag::BACK_GROUND_TEXTURE,
            TagView::BackSkyTexture(_) => crate::consts::tag::BACK_SKY_TEXTURE,
            TagView::BackEnviroTexture(_) => crate::consts::tag::BACK_ENVIRO_TEXTURE,
            TagView::AttrColourSize(_) => crate::consts::tag::ATTR_COLOUR_SIZE,
            TagView::AttrDiffuse(_) => crate::consts::tag::ATTR_DIFFUSE,
            TagView::AttrReflect(_) => crate::consts::tag::ATTR_REFLECT,
            TagView::AttrTransmit(_) => crate::consts::tag::ATTR_TRANSMIT,
            TagView::AttrAmbient(_) => crate::consts::tag::ATTR_AMBIENT,
            TagView::AttrIllumin(_) => crate::consts::tag::ATTR_ILLUMIN,
            TagView::AttrOpacity(_) => crate::consts::tag::ATTR_OPACITY,
            TagView::AttrIndexRefract(_) => crate::consts::tag::ATTR_INDEX_REFRACT,
            TagView::AttrSpecHighLight(_) => crate::consts::tag::ATTR_SPEC_HIGH_LIGHT,
            TagView::AttrPhongHighLight(_) => crate::consts::tag::ATTR_PHONG_HIGH_LIGHT,
            TagView::AttrHighlightColour(_) => crate::consts::tag::ATTR_HIGHLIGHT_COLOUR,
            TagView::AttrLightIntensity(_) => crate::consts::tag::ATTR_LIGHT_INTENSITY,
            TagView::AttrLightDirection(_) => crate::consts::tag::ATTR_LIGHT_DIRECTION,
            TagView::AttrConeLight(_) => crate::consts::tag::ATTR_CONE_LIGHT,
            TagView::AttrAreaLight(_) => crate::consts::tag::ATTR_AREA_LIGHT,
            TagView::AttrFog(_) => crate::consts::tag::ATTR_FOG,
            TagView::AttrDepthCue(_) => crate::consts::tag::ATTR_DEPTH_CUE,
            TagView::AttrEnvironIllumin(_) => crate::consts::tag::ATTR_ENVIRON_ILLUMIN,
            TagView::AttrEnvIndexRefract(_) => crate::consts::tag::ATTR_ENV_INDEX_REFRACT,
            TagView::TxtrDefault(_) => crate::consts::tag::TXTR_DEFAULT,
            TagView::TxtrRenderType(_) => crate::consts::tag::TXTR_RENDER_TYPE,
            TagView::TxtrSpace(_) => crate::consts::tag::TXTR_SPACE,
            TagView::TxtrBoundingBox(_) => crate::consts::tag::TXTR_BOUNDING_BOX,
            TagView::TxtrCenter(_) => crate::consts::tag::TXTR_CENTER,
            TagView::TxtrBitMap(_) => crate::consts::tag::TXTR_BIT_MAP,
            TagView::TxtrChecker(_) => crate::consts::tag::TXTR_CHECKER,
            TagView::TxtrGradient(_) => crate::consts::tag::TXTR_GRADIENT,
            TagView::TxtrBrick(_) => crate::consts::tag::TXTR_BRICK,
            TagView::TxtrWood(_) => crate::consts::tag::TXTR_WOOD,
            TagView::TxtrWave(_) => crate::consts::tag::TXTR_WAVE,
            TagView::TxtrBumpMap(_) => crate::consts::tag::TXTR_BUMP_MAP,
        }
    }
}

#[inline]
fn v_ob3d_name<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<Ob3dNameView<'a>, Error> {
    let f_namelen = r.u16("/tags/OB3D_Name/fields/0")?;
    let f_name = r.text_ref(u64::from(f_namelen), "/tags/OB3D_Name/fields/1")?;
    Ok(Ob3dNameView { name: f_name })
}

#[inline]
fn v_ob3d_parent<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<Ob3dParentView, Error> {
    let f_parent = r.u32("/tags/OB3D_Parent/fields/0")?;
    Ok(Ob3dParentView { parent: f_parent })
}

#[inline]
fn v_ob3d_clone<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<Ob3dCloneView, Error> {
    let f_clone = r.u32("/tags/OB3D_Clone/fields/0")?;
    Ok(Ob3dCloneView { clone: f_clone })
}

#[inline]
fn v_ob3d_rel_surf<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<Ob3dRelSurfView, Error> {
    let f_relsurf = r.u32("/tags/OB3D_RelSurf/fields/0")?;
    Ok(Ob3dRelSurfView { relsurf: f_relsurf })
}

#[inline]
fn v_ob3d_time_stamp<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<Ob3dTimeStampView<'a>, Error> {
    let f_timestamp = r.float_ref(s.timefloat, "/tags/OB3D_TimeStamp/fields/0")?;
    Ok(Ob3dTimeStampView { timestamp: f_timestamp })
}

#[inline]
fn v_ob3d_cycle<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<Ob3dCycleView<'a>, Error> {
    let f_start = r.float_ref(s.timefloat, "/tags/OB3D_Cycle/fields/0")?;
    let f_length = r.float_ref(s.timefloat, "/tags/OB3D_Cycle/fields/1")?;
    Ok(Ob3dCycleView { start: f_start, length: f_length })
}

#[inline]
fn v_ob3d_interpolation<'a>(
    r: &mut Reader<'a>,
    _s: &Settings,
    _st: &mut State,
) -> Result<Ob3dInterpolationView, Error> {
    let f_status = Ob3dInterpolationFlags(r.u32("/tags/OB3D_Interpolation/fields/0")?);
    Ok(Ob3dInterpolationView { status: f_status })
}

#[inline]
fn v_ob3d_texture<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<Ob3dTextureView, Error> {
    let f_texture = r.u32("/tags/OB3D_Texture/fields/0")?;
    Ok(Ob3dTextureView { texture: f_texture })
}

#[inline]
fn v_ob3d_script<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<Ob3dScriptView<'a>, Error> {
    let f_namelen = r.u16("/tags/OB3D_Script/fields/0")?;
    let f_name = r.text_ref(u64::from(f_namelen), "/tags/OB3D_Script/fields/1")?;
    Ok(Ob3dScriptView { name: f_name })
}

#[inline]
fn v_vert_position<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<VertPositionView<'a>, Error> {
    let f_position = r.float_refs::<3>(s.coorfloat, "/tags/VERT_Position/fields/0")?;
    Ok(VertPositionView { position: f_position })
}

#[inline]
fn v_vert_velocity<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<VertVelocityView<'a>, Error> {
    let f_velocity = r.float_refs::<3>(s.coorfloat, "/tags/VERT_Velocity/fields/0")?;
    Ok(VertVelocityView { velocity: f_velocity })
}

#[inline]
fn v_spln_basis<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<SplnBasisView, Error> {
    let f_basisnum = SbasBasisNumberEnum(r.u16("/tags/SPLN_Basis/fields/0")?);
    Ok(SplnBasisView { basisnum: f_basisnum })
}

#[inline]
fn v_spln_nurb_order<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<SplnNurbOrderView, Error> {
    let f_order = r.u16("/tags/SPLN_NURB_Order/fields/0")?;
    Ok(SplnNurbOrderView { order: f_order })
}

#[inline]
fn v_spln_trim_surf<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<SplnTrimSurfView, Error> {
    let f_trimsurf = r.u32("/tags/SPLN_TrimSurf/fields/0")?;
    Ok(SplnTrimSurfView { trimsurf: f_trimsurf })
}

#[inline]
fn v_spln_nurb_knots<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<SplnNurbKnotsView<'a>, Error> {
    let f_num = r.u16("/tags/SPLN_NURBKnots/fields/0")?;
    let n_f_knots = u64::from(f_num);
    r.check_count(n_f_knots, 2, "/tags/SPLN_NURBKnots/fields/1", "knots")?;
    let f_knots = r.floats_ref(s.float, n_f_knots as u32, "/tags/SPLN_NURBKnots/fields/1")?;
    Ok(SplnNurbKnotsView { knots: f_knots })
}

#[inline]
fn v_spln_nurb_weights<'a>(r: &mut Reader<'a>, s: &Settings, st: &mut State) -> Result<SplnNurbWeightsView<'a>, Error> {
    let c_spln_numpts = match st.spln_numpts {
        Some(v) => u64::from(v),
        None => {
            return messages::state_unknown(
                Category::CountMismatch,
                r.pos,
                "/tags/SPLN_NURBWeights/fields/0",
                "SPLN_NURBWeights",
                "spln_numpts",
            )
        }
    };
    let n_f_weights = c_spln_numpts;
    r.check_count(n_f_weights, 2, "/tags/SPLN_NURBWeights/fields/0", "weights")?;
    let f_weights = r.floats_ref(s.coorfloat, n_f_weights as u32, "/tags/SPLN_NURBWeights/fields/0")?;
    Ok(SplnNurbWeightsView { weights: f_weights })
}

#[inline]
fn v_prim_points<'a>(r: &mut Reader<'a>, _s: &Settings, st: &mut State) -> Result<PrimPointsView<'a>, Error> {
    let f_numpts = r.u32("/tags/PRIM_Points/fields/0")?;
    st.prim_numpts = Some(f_numpts);
    let n_f_points = u64::from(f_numpts);
    r.check_count(n_f_points, 4, "/tags/PRIM_Points/fields/1", "points")?;
    let f_points = r.ints_ref::<u32>(n_f_points as u32, "/tags/PRIM_Points/fields/1")?;
    Ok(PrimPointsView { points: f_points })
}

#[inline]
fn v_prim_poly_smoothing<'a>(
    r: &mut Reader<'a>,
    _s: &Settings,
    _st: &mut State,
) -> Result<PrimPolySmoothingView, Error> {
    let f_smoothing = PrimPolySmoothingEnum(r.u16("/tags/PRIM_PolySmoothing/fields/0")?);
    Ok(PrimPolySmoothingView { smoothing: f_smoothing })
}

#[inline]
fn v_prim_surf_basis<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<PrimSurfBasisView, Error> {
    let f_ubasis = SbasBasisNumberEnum(r.u16("/tags/PRIM_SurfBasis/fields/0")?);
    let f_vbasis = SbasBasisNumberEnum(r.u16("/tags/PRIM_SurfBasis/fields/1")?);
    Ok(PrimSurfBasisView { ubasis: f_ubasis, vbasis: f_vbasis })
}

#[inline]
fn v_prim_nurb_order<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<PrimNurbOrderView, Error> {
    let f_uorder = r.u16("/tags/PRIM_NURBOrder/fields/0")?;
    let f_vorder = r.u16("/tags/PRIM_NURBOrder/fields/1")?;
    Ok(PrimNurbOrderView { uorder: f_uorder, vorder: f_vorder })
}

#[inline]
fn v_prim_contours<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<PrimContoursView, Error> {
    let f_ucon = r.u16("/tags/PRIM_Contours/fields/0")?;
    let f_vcon = r.u16("/tags/PRIM_Contours/fields/1")?;
    Ok(PrimContoursView { ucon: f_ucon, vcon: f_vcon })
}

#[inline]
fn v_prim_nurb_knots<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<PrimNurbKnotsView<'a>, Error> {
    let f_unum = r.u16("/tags/PRIM_NURBKnots/fields/0")?;
    let f_vnum = r.u16("/tags/PRIM_NURBKnots/fields/1")?;
    let n_f_uknots = u64::from(f_unum);
    r.check_count(n_f_uknots, 2, "/tags/PRIM_NURBKnots/fields/2", "uknots")?;
    let f_uknots = r.floats_ref(s.float, n_f_uknots as u32, "/tags/PRIM_NURBKnots/fields/2")?;
    let n_f_vknots = u64::from(f_vnum);
    r.check_count(n_f_vknots, 2, "/tags/PRIM_NURBKnots/fields/3", "vknots")?;
    let f_vknots = r.floats_ref(s.float, n_f_vknots as u32, "/tags/PRIM_NURBKnots/fields/3")?;
    Ok(PrimNurbKnotsView { uknots: f_uknots, vknots: f_vknots })
}

#[inline]
fn v_prim_nurb_weights<'a>(r: &mut Reader<'a>, s: &Settings, st: &mut State) -> Result<PrimNurbWeightsView<'a>, Error> {
    let c_prim_numpts = match st.prim_numpts {
        Some(v) => u64::from(v),
        None => {
            return messages::state_unknown(
                Category::CountMismatch,
                r.pos,
                "/tags/PRIM_NURBWeights/fields/0",
                "PRIM_NURBWeights",
                "prim_numpts",
            )
        }
    };
    let n_f_weights = c_prim_numpts;
    r.check_count(n_f_weights, 2, "/tags/PRIM_NURBWeights/fields/0", "weights")?;
    let f_weights = r.floats_ref(s.coorfloat, n_f_weights as u32, "/tags/PRIM_NURBWeights/fields/0")?;
    Ok(PrimNurbWeightsView { weights: f_weights })
}

#[inline]
fn v_prim_texture_space<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    _st: &mut State,
) -> Result<PrimTextureSpaceView<'a>, Error> {
    let f_umin = r.float_ref(s.float, "/tags/PRIM_TextureSpace/fields/0")?;
    let f_vmin = r.float_ref(s.float, "/tags/PRIM_TextureSpace/fields/1")?;
    let f_umax = r.float_ref(s.float, "/tags/PRIM_TextureSpace/fields/2")?;
    let f_vmax = r.float_ref(s.float, "/tags/PRIM_TextureSpace/fields/3")?;
    Ok(PrimTextureSpaceView { umin: f_umin, vmin: f_vmin, umax: f_umax, vmax: f_vmax })
}

#[inline]
fn v_prim_prism<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<PrimPrismView, Error> {
    let f_hierindex = r.u32("/tags/PRIM_Prism/fields/0")?;
    Ok(PrimPrismView { hierindex: f_hierindex })
}

#[inline]
fn v_prim_surface_revolution<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    _st: &mut State,
) -> Result<PrimSurfaceRevolutionView<'a>, Error> {
    let f_axis = PrimRevolutionAxisEnum(r.u16("/tags/PRIM_SurfaceRevolution/fields/0")?);
    let f_anglerev = r.float_ref(s.float, "/tags/PRIM_SurfaceRevolution/fields/1")?;
    Ok(PrimSurfaceRevolutionView { axis: f_axis, anglerev: f_anglerev })
}

#[inline]
fn v_prim_semi_infinite_space<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    _st: &mut State,
) -> Result<PrimSemiInfiniteSpaceView<'a>, Error> {
    let f_vec_1 = r.float_refs::<3>(s.coorfloat, "/tags/PRIM_SemiInfiniteSpace/fields/0")?;
    let f_vec_2 = r.float_refs::<3>(s.coorfloat, "/tags/PRIM_SemiInfiniteSpace/fields/1")?;
    Ok(PrimSemiInfiniteSpaceView { vec_1: f_vec_1, vec_2: f_vec_2 })
}

#[inline]
fn v_prim_ri_sphere<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<PrimRiSphereView<'a>, Error> {
    let f_radius = r.float_ref(s.coorfloat, "/tags/PRIM_RiSphere/fields/0")?;
    let f_zmin = r.float_ref(s.coorfloat, "/tags/PRIM_RiSphere/fields/1")?;
    let f_zmax = r.float_ref(s.coorfloat, "/tags/PRIM_RiSphere/fields/2")?;
    let f_thetamax = r.float_ref(s.float, "/tags/PRIM_RiSphere/fields/3")?;
    Ok(PrimRiSphereView { radius: f_radius, zmin: f_zmin, zmax: f_zmax, thetamax: f_thetamax })
}

#[inline]
fn v_prim_ri_cone<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<PrimRiConeView<'a>, Error> {
    let f_radius = r.float_ref(s.coorfloat, "/tags/PRIM_RiCone/fields/0")?;
    let f_height = r.float_ref(s.coorfloat, "/tags/PRIM_RiCone/fields/1")?;
    let f_thetamax = r.float_ref(s.float, "/tags/PRIM_RiCone/fields/2")?;
    Ok(PrimRiConeView { radius: f_radius, height: f_height, thetamax: f_thetamax })
}

#[inline]
fn v_prim_ri_disk<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<PrimRiDiskView<'a>, Error> {
    let f_radius = r.float_ref(s.coorfloat, "/tags/PRIM_RiDisk/fields/0")?;
    let f_height = r.float_ref(s.coorfloat, "/tags/PRIM_RiDisk/fields/1")?;
    let f_thetamax = r.float_ref(s.float, "/tags/PRIM_RiDisk/fields/2")?;
    Ok(PrimRiDiskView { radius: f_radius, height: f_height, thetamax: f_thetamax })
}

#[inline]
fn v_prim_ri_cylinder<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<PrimRiCylinderView<'a>, Error> {
    let f_radius = r.float_ref(s.coorfloat, "/tags/PRIM_RiCylinder/fields/0")?;
    let f_zmin = r.float_ref(s.coorfloat, "/tags/PRIM_RiCylinder/fields/1")?;
    let f_zmax = r.float_ref(s.coorfloat, "/tags/PRIM_RiCylinder/fields/2")?;
    let f_thetamax = r.float_ref(s.float, "/tags/PRIM_RiCylinder/fields/3")?;
    Ok(PrimRiCylinderView { radius: f_radius, zmin: f_zmin, zmax: f_zmax, thetamax: f_thetamax })
}

#[inline]
fn v_prim_hyperboloid<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<PrimHyperboloidView<'a>, Error> {
    let f_point_1 = r.float_refs::<3>(s.coorfloat, "/tags/PRIM_Hyperboloid/fields/0")?;
    let f_point_2 = r.float_refs::<3>(s.coorfloat, "/tags/PRIM_Hyperboloid/fields/1")?;
    let f_thetamax = r.float_ref(s.float, "/tags/PRIM_Hyperboloid/fields/2")?;
    Ok(PrimHyperboloidView { point_1: f_point_1, point_2: f_point_2, thetamax: f_thetamax })
}

#[inline]
fn v_prim_ri_paraboloid<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    _st: &mut State,
) -> Result<PrimRiParaboloidView<'a>, Error> {
    let f_radiusmax = r.float_ref(s.coorfloat, "/tags/PRIM_RiParaboloid/fields/0")?;
    let f_zmin = r.float_ref(s.coorfloat, "/tags/PRIM_RiParaboloid/fields/1")?;
    let f_zmax = r.float_ref(s.coorfloat, "/tags/PRIM_RiParaboloid/fields/2")?;
    let f_thetamax = r.float_ref(s.float, "/tags/PRIM_RiParaboloid/fields/3")?;
    Ok(PrimRiParaboloidView { radiusmax: f_radiusmax, zmin: f_zmin, zmax: f_zmax, thetamax: f_thetamax })
}

#[inline]
fn v_prim_ri_torus<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<PrimRiTorusView<'a>, Error> {
    let f_majorrad = r.float_ref(s.coorfloat, "/tags/PRIM_RiTorus/fields/0")?;
    let f_minorrad = r.float_ref(s.coorfloat, "/tags/PRIM_RiTorus/fields/1")?;
    let f_phimin = r.float_ref(s.coorfloat, "/tags/PRIM_RiTorus/fields/2")?;
    let f_phimax = r.float_ref(s.coorfloat, "/tags/PRIM_RiTorus/fields/3")?;
    let f_thetamax = r.float_ref(s.float, "/tags/PRIM_RiTorus/fields/4")?;
    Ok(PrimRiTorusView {
        majorrad: f_majorrad,
        minorrad: f_minorrad,
        phimin: f_phimin,
        phimax: f_phimax,
        thetamax: f_thetamax,
    })
}

#[inline]
fn v_hier_type<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<HierTypeView, Error> {
    let f_type_ = HierTypeEnum(r.u32("/tags/HIER_Type/fields/0")?);
    Ok(HierTypeView { type_: f_type_ })
}

#[inline]
fn v_hier_custom_type_name<'a>(
    r: &mut Reader<'a>,
    _s: &Settings,
    _st: &mut State,
) -> Result<HierCustomTypeNameView<'a>, Error> {
    let f_namelen = r.u16("/tags/HIER_CustomTypeName/fields/0")?;
    let f_name = r.text_ref(u64::from(f_namelen), "/tags/HIER_CustomTypeName/fields/1")?;
    Ok(HierCustomTypeNameView { name: f_name })
}

#[inline]
fn v_hier_hier_status<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<HierHierStatusView, Error> {
    let f_status = HierStatusFlags(r.u32("/tags/HIER_HierStatus/fields/0")?);
    Ok(HierHierStatusView { status: f_status })
}

#[inline]
fn v_hier_bounding_box<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    _st: &mut State,
) -> Result<HierBoundingBoxView<'a>, Error> {
    let f_low = r.float_refs::<3>(s.float, "/tags/HIER_BoundingBox/fields/0")?;
    let f_high = r.float_refs::<3>(s.float, "/tags/HIER_BoundingBox/fields/1")?;
    Ok(HierBoundingBoxView { low: f_low, high: f_high })
}

#[inline]
fn v_hier_lamp_type<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<HierLampTypeView, Error> {
    let f_lamptype = HierLampTypeEnum(r.u16("/tags/HIER_LampType/fields/0")?);
    Ok(HierLampTypeView { lamptype: f_lamptype })
}

#[inline]
fn v_hier_size<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<HierSizeView<'a>, Error> {
    let f_size = r.float_refs::<3>(s.coorfloat, "/tags/HIER_Size/fields/0")?;
    Ok(HierSizeView { size: f_size })
}

#[inline]
fn v_hier_shear<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<HierShearView<'a>, Error> {
    let f_shear = r.float_refs::<6>(s.coorfloat, "/tags/HIER_Shear/fields/0")?;
    Ok(HierShearView { shear: f_shear })
}

#[inline]
fn v_hier_local_origin<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    _st: &mut State,
) -> Result<HierLocalOriginView<'a>, Error> {
    let f_locorig = r.float_refs::<3>(s.coorfloat, "/tags/HIER_LocalOrigin/fields/0")?;
    Ok(HierLocalOriginView { locorig: f_locorig })
}

#[inline]
fn v_hier_velocity<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<HierVelocityView<'a>, Error> {
    let f_velocity = r.float_refs::<3>(s.coorfloat, "/tags/HIER_Velocity/fields/0")?;
    Ok(HierVelocityView { velocity: f_velocity })
}

#[inline]
fn v_hier_axes<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<HierAxesView<'a>, Error> {
    let f_axes = r.float_refs::<9>(s.coorfloat, "/tags/HIER_Axes/fields/0")?;
    Ok(HierAxesView { axes: f_axes })
}

#[inline]
fn v_hier_ypr_angles<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<HierYprAnglesView<'a>, Error> {
    let f_yprang = r.float_refs::<3>(s.float, "/tags/HIER_YPRAngles/fields/0")?;
    Ok(HierYprAnglesView { yprang: f_yprang })
}

#[inline]
fn v_hier_xyz_angles<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<HierXyzAnglesView<'a>, Error> {
    let f_xyzang = r.float_refs::<3>(s.float, "/tags/HIER_XYZAngles/fields/0")?;
    Ok(HierXyzAnglesView { xyzang: f_xyzang })
}

#[inline]
fn v_hier_translate<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<HierTranslateView<'a>, Error> {
    let f_trans = r.float_refs::<3>(s.coorfloat, "/tags/HIER_Translate/fields/0")?;
    Ok(HierTranslateView { trans: f_trans })
}

#[inline]
fn v_hier_rel_ypr_angles<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    _st: &mut State,
) -> Result<HierRelYprAnglesView<'a>, Error> {
    let f_yprang = r.float_refs::<3>(s.float, "/tags/HIER_RelYPRAngles/fields/0")?;
    Ok(HierRelYprAnglesView { yprang: f_yprang })
}

#[inline]
fn v_hier_rel_xyz_angles<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    _st: &mut State,
) -> Result<HierRelXyzAnglesView<'a>, Error> {
    let f_xyzang = r.float_refs::<3>(s.float, "/tags/HIER_RelXYZAngles/fields/0")?;
    Ok(HierRelXyzAnglesView { xyzang: f_xyzang })
}

#[inline]
fn v_obsv_observer_hierarchy<'a>(
    r: &mut Reader<'a>,
    _s: &Settings,
    _st: &mut State,
) -> Result<ObsvObserverHierarchyView, Error> {
    let f_index = r.u32("/tags/OBSV_ObserverHierarchy/fields/0")?;
    Ok(ObsvObserverHierarchyView { index: f_index })
}

#[inline]
fn v_obsv_target_hierarchy<'a>(
    r: &mut Reader<'a>,
    _s: &Settings,
    _st: &mut State,
) -> Result<ObsvTargetHierarchyView, Error> {
    let f_index = r.u32("/tags/OBSV_TargetHierarchy/fields/0")?;
    Ok(ObsvTargetHierarchyView { index: f_index })
}

#[inline]
fn v_obsv_observer<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<ObsvObserverView<'a>, Error> {
    let f_observer = r.float_refs::<3>(s.coorfloat, "/tags/OBSV_Observer/fields/0")?;
    Ok(ObsvObserverView { observer: f_observer })
}

#[inline]
fn v_obsv_target<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<ObsvTargetView<'a>, Error> {
    let f_target = r.float_refs::<3>(s.coorfloat, "/tags/OBSV_Target/fields/0")?;
    Ok(ObsvTargetView { target: f_target })
}

#[inline]
fn v_obsv_distance<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<ObsvDistanceView<'a>, Error> {
    let f_distance = r.float_refs::<3>(s.coorfloat, "/tags/OBSV_Distance/fields/0")?;
    Ok(ObsvDistanceView { distance: f_distance })
}

#[inline]
fn v_obsv_orientation<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<ObsvOrientationView<'a>, Error> {
    let f_yprang = r.float_refs::<3>(s.float, "/tags/OBSV_Orientation/fields/0")?;
    Ok(ObsvOrientationView { yprang: f_yprang })
}

#[inline]
fn v_obsv_tilt<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<ObsvTiltView<'a>, Error> {
    let f_tilt = r.float_ref(s.float, "/tags/OBSV_Tilt/fields/0")?;
    Ok(ObsvTiltView { tilt: f_tilt })
}

#[inline]
fn v_obsv_field_of_view<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    _st: &mut State,
) -> Result<ObsvFieldOfViewView<'a>, Error> {
    let f_fieldofview = r.float_ref(s.float, "/tags/OBSV_FieldofView/fields/0")?;
    Ok(ObsvFieldOfViewView { fieldofview: f_fieldofview })
}

#[inline]
fn v_obsv_recording_medium<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    _st: &mut State,
) -> Result<ObsvRecordingMediumView<'a>, Error> {
    let f_recwidth = r.float_ref(s.float, "/tags/OBSV_RecordingMedium/fields/0")?;
    let f_recheight = r.float_ref(s.float, "/tags/OBSV_RecordingMedium/fields/1")?;
    Ok(ObsvRecordingMediumView { recwidth: f_recwidth, recheight: f_recheight })
}

#[inline]
fn v_obsv_focal_length<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    _st: &mut State,
) -> Result<ObsvFocalLengthView<'a>, Error> {
    let f_focal_length = r.float_ref(s.float, "/tags/OBSV_FocalLength/fields/0")?;
    Ok(ObsvFocalLengthView { focal_length: f_focal_length })
}

#[inline]
fn v_obsv_aperture<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<ObsvApertureView<'a>, Error> {
    let f_aperture = r.float_ref(s.float, "/tags/OBSV_Aperture/fields/0")?;
    Ok(ObsvApertureView { aperture: f_aperture })
}

#[inline]
fn v_obsv_stop_number<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<ObsvStopNumberView<'a>, Error> {
    let f_stopnum = r.float_ref(s.float, "/tags/OBSV_StopNumber/fields/0")?;
    Ok(ObsvStopNumberView { stopnum: f_stopnum })
}

#[inline]
fn v_obsv_shutter_speed<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    _st: &mut State,
) -> Result<ObsvShutterSpeedView<'a>, Error> {
    let f_shutspeed = r.float_ref(s.float, "/tags/OBSV_ShutterSpeed/fields/0")?;
    Ok(ObsvShutterSpeedView { shutspeed: f_shutspeed })
}

#[inline]
fn v_obsv_separation<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<ObsvSeparationView<'a>, Error> {
    let f_separation = r.float_ref(s.float, "/tags/OBSV_Separation/fields/0")?;
    Ok(ObsvSeparationView { separation: f_separation })
}

#[inline]
fn v_disp_window_parms<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<DispWindowParmsView, Error> {
    let f_left = r.i16("/tags/DISP_WindowParms/fields/0")?;
    let f_top = r.i16("/tags/DISP_WindowParms/fields/1")?;
    let f_width = r.i16("/tags/DISP_WindowParms/fields/2")?;
    let f_height = r.i16("/tags/DISP_WindowParms/fields/3")?;
    Ok(DispWindowParmsView { left: f_left, top: f_top, width: f_width, height: f_height })
}

#[inline]
fn v_disp_view_status<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<DispViewStatusView, Error> {
    let f_viewstatus = DispViewStatusFlags(r.u32("/tags/DISP_ViewStatus/fields/0")?);
    Ok(DispViewStatusView { viewstatus: f_viewstatus })
}

#[inline]
fn v_disp_frame_rate<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<DispFrameRateView<'a>, Error> {
    let f_framerate = r.float_ref(s.float, "/tags/DISP_FrameRate/fields/0")?;
    Ok(DispFrameRateView { framerate: f_framerate })
}

#[inline]
fn v_back_ground_texture<'a>(
    r: &mut Reader<'a>,
    _s: &Settings,
    _st: &mut State,
) -> Result<BackGroundTextureView, Error> {
    let f_texindex = r.u32("/tags/BACK_GroundTexture/fields/0")?;
    Ok(BackGroundTextureView { texindex: f_texindex })
}

#[inline]
fn v_back_sky_texture<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<BackSkyTextureView, Error> {
    let f_texindex = r.u32("/tags/BACK_SkyTexture/fields/0")?;
    Ok(BackSkyTextureView { texindex: f_texindex })
}

#[inline]
fn v_back_enviro_texture<'a>(
    r: &mut Reader<'a>,
    _s: &Settings,
    _st: &mut State,
) -> Result<BackEnviroTextureView, Error> {
    let f_texindex = r.u32("/tags/BACK_EnviroTexture/fields/0")?;
    Ok(BackEnviroTextureView { texindex: f_texindex })
}

#[inline]
fn v_attr_colour_size<'a>(r: &mut Reader<'a>, _s: &Settings, st: &mut State) -> Result<AttrColourSizeView, Error> {
    let f_cols = r.u16("/tags/ATTR_ColourSize/fields/0")?;
    st.cols = u32::from(f_cols);
    Ok(AttrColourSizeView { cols: f_cols })
}

#[inline]
fn v_attr_diffuse<'a>(r: &mut Reader<'a>, s: &Settings, st: &mut State) -> Result<AttrDiffuseView<'a>, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_diffuse = c_cols;
    r.check_count(n_f_diffuse, 1, "/tags/ATTR_Diffuse/fields/0", "diffuse")?;
    let f_diffuse = r.floats_ref(s.attfloat, n_f_diffuse as u32, "/tags/ATTR_Diffuse/fields/0")?;
    Ok(AttrDiffuseView { diffuse: f_diffuse })
}

#[inline]
fn v_attr_reflect<'a>(r: &mut Reader<'a>, s: &Settings, st: &mut State) -> Result<AttrReflectView<'a>, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_reflect = c_cols;
    r.check_count(n_f_reflect, 1, "/tags/ATTR_Reflect/fields/0", "reflect")?;
    let f_reflect = r.floats_ref(s.attfloat, n_f_reflect as u32, "/tags/ATTR_Reflect/fields/0")?;
    Ok(AttrReflectView { reflect: f_reflect })
}

#[inline]
fn v_attr_transmit<'a>(r: &mut Reader<'a>, s: &Settings, st: &mut State) -> Result<AttrTransmitView<'a>, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_transmit = c_cols;
    r.check_count(n_f_transmit, 1, "/tags/ATTR_Transmit/fields/0", "transmit")?;
    let f_transmit = r.floats_ref(s.attfloat, n_f_transmit as u32, "/tags/ATTR_Transmit/fields/0")?;
    Ok(AttrTransmitView { transmit: f_transmit })
}

#[inline]
fn v_attr_ambient<'a>(r: &mut Reader<'a>, s: &Settings, st: &mut State) -> Result<AttrAmbientView<'a>, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_ambient = c_cols;
    r.check_count(n_f_ambient, 1, "/tags/ATTR_Ambient/fields/0", "ambient")?;
    let f_ambient = r.floats_ref(s.attfloat, n_f_ambient as u32, "/tags/ATTR_Ambient/fields/0")?;
    Ok(AttrAmbientView { ambient: f_ambient })
}

#[inline]
fn v_attr_illumin<'a>(r: &mut Reader<'a>, s: &Settings, st: &mut State) -> Result<AttrIlluminView<'a>, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_illumin = c_cols;
    r.check_count(n_f_illumin, 1, "/tags/ATTR_Illumin/fields/0", "illumin")?;
    let f_illumin = r.floats_ref(s.attfloat, n_f_illumin as u32, "/tags/ATTR_Illumin/fields/0")?;
    Ok(AttrIlluminView { illumin: f_illumin })
}

#[inline]
fn v_attr_opacity<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<AttrOpacityView<'a>, Error> {
    let f_opacity = r.float_ref(s.attfloat, "/tags/ATTR_Opacity/fields/0")?;
    Ok(AttrOpacityView { opacity: f_opacity })
}

#[inline]
fn v_attr_index_refract<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    st: &mut State,
) -> Result<AttrIndexRefractView<'a>, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_indexref = c_cols;
    r.check_count(n_f_indexref, 2, "/tags/ATTR_IndexRefract/fields/0", "indexref")?;
    let f_indexref = r.floats_ref(s.float, n_f_indexref as u32, "/tags/ATTR_IndexRefract/fields/0")?;
    Ok(AttrIndexRefractView { indexref: f_indexref })
}

#[inline]
fn v_attr_spec_high_light<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    _st: &mut State,
) -> Result<AttrSpecHighLightView<'a>, Error> {
    let f_specularpercent = r.float_ref(s.attfloat, "/tags/ATTR_SpecHighLight/fields/0")?;
    let f_roughness = r.float_ref(s.attfloat, "/tags/ATTR_SpecHighLight/fields/1")?;
    Ok(AttrSpecHighLightView { specularpercent: f_specularpercent, roughness: f_roughness })
}

#[inline]
fn v_attr_phong_high_light<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    _st: &mut State,
) -> Result<AttrPhongHighLightView<'a>, Error> {
    let f_phongpercent = r.float_ref(s.attfloat, "/tags/ATTR_PhongHighLight/fields/0")?;
    let f_phongsize = r.float_ref(s.attfloat, "/tags/ATTR_PhongHighLight/fields/1")?;
    Ok(AttrPhongHighLightView { phongpercent: f_phongpercent, phongsize: f_phongsize })
}

#[inline]
fn v_attr_highlight_colour<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    st: &mut State,
) -> Result<AttrHighlightColourView<'a>, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_highlight = c_cols;
    r.check_count(n_f_highlight, 1, "/tags/ATTR_HighlightColour/fields/0", "highlight")?;
    let f_highlight = r.floats_ref(s.attfloat, n_f_highlight as u32, "/tags/ATTR_HighlightColour/fields/0")?;
    Ok(AttrHighlightColourView { highlight: f_highlight })
}

#[inline]
fn v_attr_light_intensity<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    _st: &mut State,
) -> Result<AttrLightIntensityView<'a>, Error> {
    let f_intensity = r.float_ref(s.attfloat, "/tags/ATTR_LightIntensity/fields/0")?;
    Ok(AttrLightIntensityView { intensity: f_intensity })
}

#[inline]
fn v_attr_light_direction<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    _st: &mut State,
) -> Result<AttrLightDirectionView<'a>, Error> {
    let f_dir = r.float_refs::<3>(s.coorfloat, "/tags/ATTR_LightDirection/fields/0")?;
    Ok(AttrLightDirectionView { dir: f_dir })
}

#[inline]
fn v_attr_cone_light<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<AttrConeLightView<'a>, Error> {
    let f_coneangle = r.float_ref(s.float, "/tags/ATTR_ConeLight/fields/0")?;
    let f_conedeltaangle = r.float_ref(s.float, "/tags/ATTR_ConeLight/fields/1")?;
    let f_beamdistrib = r.float_ref(s.float, "/tags/ATTR_ConeLight/fields/2")?;
    Ok(AttrConeLightView { coneangle: f_coneangle, conedeltaangle: f_conedeltaangle, beamdistrib: f_beamdistrib })
}

#[inline]
fn v_attr_area_light<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<AttrAreaLightView, Error> {
    let f_width = r.u16("/tags/ATTR_AreaLight/fields/0")?;
    let f_height = r.u16("/tags/ATTR_AreaLight/fields/1")?;
    Ok(AttrAreaLightView { width: f_width, height: f_height })
}

#[inline]
fn v_attr_fog<'a>(r: &mut Reader<'a>, s: &Settings, st: &mut State) -> Result<AttrFogView<'a>, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_col = c_cols;
    r.check_count(n_f_col, 1, "/tags/ATTR_Fog/fields/0", "col")?;
    let f_col = r.floats_ref(s.attfloat, n_f_col as u32, "/tags/ATTR_Fog/fields/0")?;
    let f_mindist = r.float_ref(s.float, "/tags/ATTR_Fog/fields/1")?;
    Ok(AttrFogView { col: f_col, mindist: f_mindist })
}

#[inline]
fn v_attr_depth_cue<'a>(r: &mut Reader<'a>, s: &Settings, st: &mut State) -> Result<AttrDepthCueView<'a>, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_col = c_cols;
    r.check_count(n_f_col, 1, "/tags/ATTR_DepthCue/fields/0", "col")?;
    let f_col = r.floats_ref(s.attfloat, n_f_col as u32, "/tags/ATTR_DepthCue/fields/0")?;
    let f_mindist = r.float_ref(s.float, "/tags/ATTR_DepthCue/fields/1")?;
    let f_maxdist = r.float_ref(s.float, "/tags/ATTR_DepthCue/fields/2")?;
    Ok(AttrDepthCueView { col: f_col, mindist: f_mindist, maxdist: f_maxdist })
}

#[inline]
fn v_attr_environ_illumin<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    st: &mut State,
) -> Result<AttrEnvironIlluminView<'a>, Error> {
    let c_cols = u64::from(st.cols);
    let n_f_illum = c_cols;
    r.check_count(n_f_illum, 1, "/tags/ATTR_EnvironIllumin/fields/0", "illum")?;
    let f_illum = r.floats_ref(s.attfloat, n_f_illum as u32, "/tags/ATTR_EnvironIllumin/fields/0")?;
    Ok(AttrEnvironIlluminView { illum: f_illum })
}

#[inline]
fn v_attr_env_index_refract<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    _st: &mut State,
) -> Result<AttrEnvIndexRefractView<'a>, Error> {
    let f_index = r.float_ref(s.float, "/tags/ATTR_EnvIndexRefract/fields/0")?;
    Ok(AttrEnvIndexRefractView { index: f_index })
}

#[inline]
fn v_txtr_default<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<TxtrDefaultView, Error> {
    let f_attindex = r.u32("/tags/TXTR_Default/fields/0")?;
    Ok(TxtrDefaultView { attindex: f_attindex })
}

#[inline]
fn v_txtr_render_type<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<TxtrRenderTypeView, Error> {
    let f_rendertype = TxtrRenderTypeFlags(r.u32("/tags/TXTR_RenderType/fields/0")?);
    Ok(TxtrRenderTypeView { rendertype: f_rendertype })
}

#[inline]
fn v_txtr_space<'a>(r: &mut Reader<'a>, _s: &Settings, st: &mut State) -> Result<TxtrSpaceView, Error> {
    let f_size = r.u16("/tags/TXTR_Space/fields/0")?;
    st.size = u32::from(f_size);
    Ok(TxtrSpaceView { size: f_size })
}

#[inline]
fn v_txtr_bounding_box<'a>(r: &mut Reader<'a>, s: &Settings, st: &mut State) -> Result<TxtrBoundingBoxView<'a>, Error> {
    let c_size = u64::from(st.size);
    let n_f_low = c_size;
    r.check_count(n_f_low, 2, "/tags/TXTR_BoundingBox/fields/0", "low")?;
    let f_low = r.floats_ref(s.coorfloat, n_f_low as u32, "/tags/TXTR_BoundingBox/fields/0")?;
    let c_size = u64::from(st.size);
    let n_f_high = c_size;
    r.check_count(n_f_high, 2, "/tags/TXTR_BoundingBox/fields/1", "high")?;
    let f_high = r.floats_ref(s.coorfloat, n_f_high as u32, "/tags/TXTR_BoundingBox/fields/1")?;
    Ok(TxtrBoundingBoxView { low: f_low, high: f_high })
}

#[inline]
fn v_txtr_center<'a>(r: &mut Reader<'a>, s: &Settings, st: &mut State) -> Result<TxtrCenterView<'a>, Error> {
    let c_size = u64::from(st.size);
    let n_f_cen = c_size;
    r.check_count(n_f_cen, 2, "/tags/TXTR_Center/fields/0", "cen")?;
    let f_cen = r.floats_ref(s.coorfloat, n_f_cen as u32, "/tags/TXTR_Center/fields/0")?;
    Ok(TxtrCenterView { cen: f_cen })
}

#[inline]
fn v_txtr_bit_map<'a>(r: &mut Reader<'a>, _s: &Settings, _st: &mut State) -> Result<TxtrBitMapView<'a>, Error> {
    let f_namelen = r.u16("/tags/TXTR_BitMap/fields/0")?;
    let f_name = r.text_ref(u64::from(f_namelen), "/tags/TXTR_BitMap/fields/1")?;
    let f_channel = r.u16("/tags/TXTR_BitMap/fields/2")?;
    Ok(TxtrBitMapView { name: f_name, channel: f_channel })
}

#[inline]
fn v_txtr_checker<'a>(r: &mut Reader<'a>, s: &Settings, st: &mut State) -> Result<TxtrCheckerView<'a>, Error> {
    let c_size = u64::from(st.size);
    let n_f_scale = c_size;
    r.check_count(n_f_scale, 2, "/tags/TXTR_Checker/fields/0", "scale")?;
    let f_scale = r.floats_ref(s.coorfloat, n_f_scale as u32, "/tags/TXTR_Checker/fields/0")?;
    let f_att: [u32; 2] = r.int_array_ref("/tags/TXTR_Checker/fields/1")?;
    Ok(TxtrCheckerView { scale: f_scale, att: f_att })
}

#[inline]
fn v_txtr_gradient<'a>(r: &mut Reader<'a>, _s: &Settings, st: &mut State) -> Result<TxtrGradientView<'a>, Error> {
    let c_size = u64::from(st.size);
    let n_f_att = c_size * 2;
    r.check_count(n_f_att, 4, "/tags/TXTR_Gradient/fields/0", "att")?;
    let f_att = r.ints_ref::<u32>(n_f_att as u32, "/tags/TXTR_Gradient/fields/0")?;
    Ok(TxtrGradientView { att: f_att })
}

#[inline]
fn v_txtr_brick<'a>(r: &mut Reader<'a>, s: &Settings, st: &mut State) -> Result<TxtrBrickView<'a>, Error> {
    let f_mortscale = r.float_ref(s.coorfloat, "/tags/TXTR_Brick/fields/0")?;
    let c_size = u64::from(st.size);
    let n_f_scale = c_size;
    r.check_count(n_f_scale, 2, "/tags/TXTR_Brick/fields/1", "scale")?;
    let f_scale = r.floats_ref(s.coorfloat, n_f_scale as u32, "/tags/TXTR_Brick/fields/1")?;
    let f_attindex: [u32; 2] = r.int_array_ref("/tags/TXTR_Brick/fields/2")?;
    Ok(TxtrBrickView { mortscale: f_mortscale, scale: f_scale, attindex: f_attindex })
}

#[inline]
fn v_txtr_wood<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<TxtrWoodView<'a>, Error> {
    let f_ringscale = r.float_ref(s.float, "/tags/TXTR_Wood/fields/0")?;
    let f_lightcolour = r.u32("/tags/TXTR_Wood/fields/1")?;
    let f_darkcolour = r.u32("/tags/TXTR_Wood/fields/2")?;
    Ok(TxtrWoodView { ringscale: f_ringscale, lightcolour: f_lightcolour, darkcolour: f_darkcolour })
}

#[inline]
fn v_txtr_wave<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<TxtrWaveView<'a>, Error> {
    let f_displacement = r.i16("/tags/TXTR_Wave/fields/0")?;
    let f_phase = r.float_ref(s.float, "/tags/TXTR_Wave/fields/1")?;
    let f_amplitude = r.float_ref(s.float, "/tags/TXTR_Wave/fields/2")?;
    let f_wavelength = r.float_ref(s.float, "/tags/TXTR_Wave/fields/3")?;
    let f_damping = r.float_ref(s.float, "/tags/TXTR_Wave/fields/4")?;
    Ok(TxtrWaveView {
        displacement: f_displacement,
        phase: f_phase,
        amplitude: f_amplitude,
        wavelength: f_wavelength,
        damping: f_damping,
    })
}

#[inline]
fn v_txtr_bump_map<'a>(r: &mut Reader<'a>, s: &Settings, _st: &mut State) -> Result<TxtrBumpMapView<'a>, Error> {
    let f_minheight = r.float_ref(s.float, "/tags/TXTR_BumpMap/fields/0")?;
    let f_maxheight = r.float_ref(s.float, "/tags/TXTR_BumpMap/fields/1")?;
    Ok(TxtrBumpMapView { minheight: f_minheight, maxheight: f_maxheight })
}

/// A tag's fields after its value; None for a value the schema does not define.
fn v_tag_body<'a>(r: &mut Reader<'a>, s: &Settings, st: &mut State, value: u32) -> Result<Option<TagView<'a>>, Error> {
    Ok(Some(match value {
        0x0000_0000 => TagView::Ob3dName(v_ob3d_name(r, s, st)?),
        0x0000_0001 => TagView::Ob3dParent(v_ob3d_parent(r, s, st)?),
        0x0000_0002 => TagView::Ob3dClone(v_ob3d_clone(r, s, st)?),
        0x0000_0003 => TagView::Ob3dRelSurf(v_ob3d_rel_surf(r, s, st)?),
        0x0000_0004 => TagView::Ob3dTimeStamp(v_ob3d_time_stamp(r, s, st)?),
        0x0000_0005 => TagView::Ob3dCycle(v_ob3d_cycle(r, s, st)?),
        0x0000_0006 => TagView::Ob3dInterpolation(v_ob3d_interpolation(r, s, st)?),
        0x0000_0007 => TagView::Ob3dTexture(v_ob3d_texture(r, s, st)?),
        0x0000_0008 => TagView::Ob3dScript(v_ob3d_script(r, s, st)?),
        0x0001_0000 => TagView::VertPosition(v_vert_position(r, s, st)?),
        0x0001_0001 => TagView::VertVelocity(v_vert_velocity(r, s, st)?),
        0x0002_0000 => TagView::SplnBasis(v_spln_basis(r, s, st)?),
        0x0002_0001 => TagView::SplnNurbOrder(v_spln_nurb_order(r, s, st)?),
        0x0002_0002 => TagView::SplnTrimSurf(v_spln_trim_surf(r, s, st)?),
        0x0002_0003 => TagView::SplnNurbKnots(v_spln_nurb_knots(r, s, st)?),
        0x0002_0004 => TagView::SplnNurbWeights(v_spln_nurb_weights(r, s, st)?),
        0x0003_0000 => TagView::PrimPoints(v_prim_points(r, s, st)?),
        0x0003_0001 => TagView::PrimPolySmoothing(v_prim_poly_smoothing(r, s, st)?),
        0x0003_1000 => TagView::PrimSurfBasis(v_prim_surf_basis(r, s, st)?),
        0x0003_1001 => TagView::PrimNurbOrder(v_prim_nurb_order(r, s, st)?),
        0x0003_1002 => TagView::PrimContours(v_prim_contours(r, s, st)?),
        0x0003_1003 => TagView::PrimNurbKnots(v_prim_nurb_knots(r, s, st)?),
        0x0003_1004 => TagView::PrimNurbWeights(v_prim_nurb_weights(r, s, st)?),
        0x0003_1005 => TagView::PrimTextureSpace(v_prim_texture_space(r, s, st)?),
        0x0003_2000 => TagView::PrimRectangularSolid,
        0x0003_2001 => TagView::PrimEllipsoid,
        0x0003_2002 => TagView::PrimPrism(v_prim_prism(r, s, st)?),
        0x0003_2003 => TagView::PrimSurfaceRevolution(v_prim_surface_revolution(r, s, st)?),
        0x0003_2004 => TagView::PrimSemiInfiniteSpace(v_prim_semi_infinite_space(r, s, st)?),
        0x0003_2005 => TagView::PrimRiSphere(v_prim_ri_sphere(r, s, st)?),
        0x0003_2006 => TagView::PrimRiCone(v_prim_ri_cone(r, s, st)?),
        0x0003_2007 => TagView::PrimRiDisk(v_prim_ri_disk(r, s, st)?),
        0x0003_2008 => TagView::PrimRiCylinder(v_prim_ri_cylinder(r, s, st)?),
        0x0003_2009 => TagView::PrimHyperboloid(v_prim_hyperboloid(r, s, st)?),
        0x0003_200A => TagView::PrimRiParaboloid(v_prim_ri_paraboloid(r, s, st)?),
        0x0003_200B => TagView::PrimRiTorus(v_prim_ri_torus(r, s, st)?),
        0x0004_0000 => TagView::HierType(v_hier_type(r, s, st)?),
        0x0004_0001 => TagView::HierCustomTypeName(v_hier_custom_type_name(r, s, st)?),
        0x0004_0002 => TagView::HierHierStatus(v_hier_hier_status(r, s, st)?),
        0x0004_0003 => TagView::HierBoundingBox(v_hier_bounding_box(r, s, st)?),
        0x0004_0004 => TagView::HierLampType(v_hier_lamp_type(r, s, st)?),
        0x0004_0005 => TagView::HierSize(v_hier_size(r, s, st)?),
        0x0004_0006 => TagView::HierShear(v_hier_shear(r, s, st)?),
        0x0004_0007 => TagView::HierLocalOrigin(v_hier_local_origin(r, s, st)?),
        0x0004_0008 => TagView::HierVelocity(v_hier_velocity(r, s, st)?),
        0x0004_0009 => TagView::HierAxes(v_hier_axes(r, s, st)?),
        0x0004_000A => TagView::HierYprAngles(v_hier_ypr_angles(r, s, st)?),
        0x0004_000B => TagView::HierXyzAngles(v_hier_xyz_angles(r, s, st)?),
        0x0004_000C => TagView::HierTranslate(v_hier_translate(r, s, st)?),
        0x0004_000D => TagView::HierRelYprAngles(v_hier_rel_ypr_angles(r, s, st)?),
        0x0004_000E => TagView::HierRelXyzAngles(v_hier_rel_xyz_angles(r, s, st)?),
        0x0005_0000 => TagView::ObsvObserverHierarchy(v_obsv_observer_hierarchy(r, s, st)?),
        0x0005_0001 => TagView::ObsvTargetHierarchy(v_obsv_target_hierarchy(r, s, st)?),
        0x0005_0002 => TagView::ObsvObserver(v_obsv_observer(r, s, st)?),
        0x0005_0003 => TagView::ObsvTarget(v_obsv_target(r, s, st)?),
        0x0005_0004 => TagView::ObsvDistance(v_obsv_distance(r, s, st)?),
        0x0005_0005 => TagView::ObsvOrientation(v_obsv_orientation(r, s, st)?),
        0x0005_0006 => TagView::ObsvTilt(v_obsv_tilt(r, s, st)?),
        0x0005_0007 => TagView::ObsvFieldOfView(v_obsv_field_of_view(r, s, st)?),
        0x0005_0008 => TagView::ObsvRecordingMedium(v_obsv_recording_medium(r, s, st)?),
        0x0005_0009 => TagView::ObsvFocalLength(v_obsv_focal_length(r, s, st)?),
        0x0005_000A => TagView::ObsvAperture(v_obsv_aperture(r, s, st)?),
        0x0005_000B => TagView::ObsvStopNumber(v_obsv_stop_number(r, s, st)?),
        0x0005_000C => TagView::ObsvShutterSpeed(v_obsv_shutter_speed(r, s, st)?),
        0x0005_000D => TagView::ObsvSeparation(v_obsv_separation(r, s, st)?),
        0x0006_0000 => TagView::DispWindowParms(v_disp_window_parms(r, s, st)?),
        0x0006_0001 => TagView::DispViewStatus(v_disp_view_status(r, s, st)?),
        0x0006_0002 => TagView::DispFrameRate(v_disp_frame_rate(r, s, st)?),
        0x0007_0000 => TagView::BackGroundTexture(v_back_ground_texture(r, s, st)?),
        0x0007_0001 => TagView::BackSkyTexture(v_back_sky_texture(r, s, st)?),
        0x0007_0002 => TagView::BackEnviroTexture(v_back_enviro_texture(r, s, st)?),
        0x0008_0000 => TagView::AttrColourSize(v_attr_colour_size(r, s, st)?),
        0x0008_0001 => TagView::AttrDiffuse(v_attr_diffuse(r, s, st)?),
        0x0008_0002 => TagView::AttrReflect(v_attr_reflect(r, s, st)?),
        0x0008_0003 => TagView::AttrTransmit(v_attr_transmit(r, s, st)?),
        0x0008_0004 => TagView::AttrAmbient(v_attr_ambient(r, s, st)?),
        0x0008_0005 => TagView::AttrIllumin(v_attr_illumin(r, s, st)?),
        0x0008_0006 => TagView::AttrOpacity(v_attr_opacity(r, s, st)?),
        0x0008_0007 => TagView::AttrIndexRefract(v_attr_index_refract(r, s, st)?),
        0x0008_1000 => TagView::AttrSpecHighLight(v_attr_spec_high_light(r, s, st)?),
        0x0008_1001 => TagView::AttrPhongHighLight(v_attr_phong_high_light(r, s, st)?),
        0x0008_1002 => TagView::AttrHighlightColour(v_attr_highlight_colour(r, s, st)?),
        0x0008_2000 => TagView::AttrLightIntensity(v_attr_light_intensity(r, s, st)?),
        0x0008_2001 => TagView::AttrLightDirection(v_attr_light_direction(r, s, st)?),
        0x0008_2002 => TagView::AttrConeLight(v_attr_cone_light(r, s, st)?),
        0x0008_2003 => TagView::AttrAreaLight(v_attr_area_light(r, s, st)?),
        0x0008_301F => TagView::AttrFog(v_attr_fog(r, s, st)?),
        0x0008_3020 => TagView::AttrDepthCue(v_attr_depth_cue(r, s, st)?),
        0x0008_3021 => TagView::AttrEnvironIllumin(v_attr_environ_illumin(r, s, st)?),
        0x0008_3022 => TagView::AttrEnvIndexRefract(v_attr_env_index_refract(r, s, st)?),
        0x0009_0000 => TagView::TxtrDefault(v_txtr_default(r, s, st)?),
        0x0009_0001 => TagView::TxtrRenderType(v_txtr_render_type(r, s, st)?),
        0x0009_0002 => TagView::TxtrSpace(v_txtr_space(r, s, st)?),
        0x0009_0003 => TagView::TxtrBoundingBox(v_txtr_bounding_box(r, s, st)?),
        0x0009_0004 => TagView::TxtrCenter(v_txtr_center(r, s, st)?),
        0x0009_0005 => TagView::TxtrBitMap(v_txtr_bit_map(r, s, st)?),
        0x0009_1000 => TagView::TxtrChecker(v_txtr_checker(r, s, st)?),
        0x0009_1001 => TagView::TxtrGradient(v_txtr_gradient(r, s, st)?),
        0x0009_1002 => TagView::TxtrBrick(v_txtr_brick(r, s, st)?),
        0x0009_1003 => TagView::TxtrWood(v_txtr_wood(r, s, st)?),
        0x0009_2000 => TagView::TxtrWave(v_txtr_wave(r, s, st)?),
        0x0009_2001 => TagView::TxtrBumpMap(v_txtr_bump_map(r, s, st)?),
        _ => return Ok(None),
    }))
}

/// A tag's fields after its value checked and passed over, as [`v_tag_body`]
/// reads them but building no view (the check of the file, and the walk to a
/// record's end); false for a value the schema does not define.
fn k_tag_body(r: &mut Reader<'_>, s: &Settings, st: &mut State, value: u32) -> Result<bool, Error> {
    match value {
        0x0000_0000 => {
            v_ob3d_name(r, s, st)?;
        }
        0x0000_0001 => {
            v_ob3d_parent(r, s, st)?;
        }
        0x0000_0002 => {
            v_ob3d_clone(r, s, st)?;
        }
        0x0000_0003 => {
            v_ob3d_rel_surf(r, s, st)?;
        }
        0x0000_0004 => {
            v_ob3d_time_stamp(r, s, st)?;
        }
        0x0000_0005 => {
            v_ob3d_cycle(r, s, st)?;
        }
        0x0000_0006 => {
            v_ob3d_interpolation(r, s, st)?;
        }
        0x0000_0007 => {
            v_ob3d_texture(r, s, st)?;
        }
        0x0000_0008 => {
            v_ob3d_script(r, s, st)?;
        }
        0x0001_0000 => {
            v_vert_position(r, s, st)?;
        }
        0x0001_0001 => {
            v_vert_velocity(r, s, st)?;
        }
        0x0002_0000 => {
            v_spln_basis(r, s, st)?;
        }
        0x0002_0001 => {
            v_spln_nurb_order(r, s, st)?;
        }
        0x0002_0002 => {
            v_spln_trim_surf(r, s, st)?;
        }
        0x0002_0003 => {
            v_spln_nurb_knots(r, s, st)?;
        }
        0x0002_0004 => {
            v_spln_nurb_weights(r, s, st)?;
        }
        0x0003_0000 => {
            v_prim_points(r, s, st)?;
        }
        0x0003_0001 => {
            v_prim_poly_smoothing(r, s, st)?;
        }
        0x0003_1000 => {
            v_prim_surf_basis(r, s, st)?;
        }
        0x0003_1001 => {
            v_prim_nurb_order(r, s, st)?;
        }
        0x0003_1002 => {
            v_prim_contours(r, s, st)?;
        }
        0x0003_1003 => {
            v_prim_nurb_knots(r, s, st)?;
        }
        0x0003_1004 => {
            v_prim_nurb_weights(r, s, st)?;
        }
        0x0003_1005 => {
            v_prim_texture_space(r, s, st)?;
        }
        0x0003_2000 => {}
        0x0003_2001 => {}
        0x0003_2002 => {
            v_prim_prism(r, s, st)?;
        }
        0x0003_2003 => {
            v_prim_surface_revolution(r, s, st)?;
        }
        0x0003_2004 => {
            v_prim_semi_infinite_space(r, s, st)?;
        }
        0x0003_2005 => {
            v_prim_ri_sphere(r, s, st)?;
        }
        0x0003_2006 => {
            v_prim_ri_cone(r, s, st)?;
        }
        0x0003_2007 => {
            v_prim_ri_disk(r, s, st)?;
        }
        0x0003_2008 => {
            v_prim_ri_cylinder(r, s, st)?;
        }
        0x0003_2009 => {
            v_prim_hyperboloid(r, s, st)?;
        }
        0x0003_200A => {
            v_prim_ri_paraboloid(r, s, st)?;
        }
        0x0003_200B => {
            v_prim_ri_torus(r, s, st)?;
        }
        0x0004_0000 => {
            v_hier_type(r, s, st)?;
        }
        0x0004_0001 => {
            v_hier_custom_type_name(r, s, st)?;
        }
        0x0004_0002 => {
            v_hier_hier_status(r, s, st)?;
        }
        0x0004_0003 => {
            v_hier_bounding_box(r, s, st)?;
        }
        0x0004_0004 => {
            v_hier_lamp_type(r, s, st)?;
        }
        0x0004_0005 => {
            v_hier_size(r, s, st)?;
        }
        0x0004_0006 => {
            v_hier_shear(r, s, st)?;
        }
        0x0004_0007 => {
            v_hier_local_origin(r, s, st)?;
        }
        0x0004_0008 => {
            v_hier_velocity(r, s, st)?;
        }
        0x0004_0009 => {
            v_hier_axes(r, s, st)?;
        }
        0x0004_000A => {
            v_hier_ypr_angles(r, s, st)?;
        }
        0x0004_000B => {
            v_hier_xyz_angles(r, s, st)?;
        }
        0x0004_000C => {
            v_hier_translate(r, s, st)?;
        }
        0x0004_000D => {
            v_hier_rel_ypr_angles(r, s, st)?;
        }
        0x0004_000E => {
            v_hier_rel_xyz_angles(r, s, st)?;
        }
        0x0005_0000 => {
            v_obsv_observer_hierarchy(r, s, st)?;
        }
        0x0005_0001 => {
            v_obsv_target_hierarchy(r, s, st)?;
        }
        0x0005_0002 => {
            v_obsv_observer(r, s, st)?;
        }
        0x0005_0003 => {
            v_obsv_target(r, s, st)?;
        }
        0x0005_0004 => {
            v_obsv_distance(r, s, st)?;
        }
        0x0005_0005 => {
            v_obsv_orientation(r, s, st)?;
        }
        0x0005_0006 => {
            v_obsv_tilt(r, s, st)?;
        }
        0x0005_0007 => {
            v_obsv_field_of_view(r, s, st)?;
        }
        0x0005_0008 => {
            v_obsv_recording_medium(r, s, st)?;
        }
        0x0005_0009 => {
            v_obsv_focal_length(r, s, st)?;
        }
        0x0005_000A => {
            v_obsv_aperture(r, s, st)?;
        }
        0x0005_000B => {
            v_obsv_stop_number(r, s, st)?;
        }
        0x0005_000C => {
            v_obsv_shutter_speed(r, s, st)?;
        }
        0x0005_000D => {
            v_obsv_separation(r, s, st)?;
        }
        0x0006_0000 => {
            v_disp_window_parms(r, s, st)?;
        }
        0x0006_0001 => {
            v_disp_view_status(r, s, st)?;
        }
        0x0006_0002 => {
            v_disp_frame_rate(r, s, st)?;
        }
        0x0007_0000 => {
            v_back_ground_texture(r, s, st)?;
        }
        0x0007_0001 => {
            v_back_sky_texture(r, s, st)?;
        }
        0x0007_0002 => {
            v_back_enviro_texture(r, s, st)?;
        }
        0x0008_0000 => {
            v_attr_colour_size(r, s, st)?;
        }
        0x0008_0001 => {
            v_attr_diffuse(r, s, st)?;
        }
        0x0008_0002 => {
            v_attr_reflect(r, s, st)?;
        }
        0x0008_0003 => {
            v_attr_transmit(r, s, st)?;
        }
        0x0008_0004 => {
            v_attr_ambient(r, s, st)?;
        }
        0x0008_0005 => {
            v_attr_illumin(r, s, st)?;
        }
        0x0008_0006 => {
            v_attr_opacity(r, s, st)?;
        }
        0x0008_0007 => {
            v_attr_index_refract(r, s, st)?;
        }
        0x0008_1000 => {
            v_attr_spec_high_light(r, s, st)?;
        }
        0x0008_1001 => {
            v_attr_phong_high_light(r, s, st)?;
        }
        0x0008_1002 => {
            v_attr_highlight_colour(r, s, st)?;
        }
        0x0008_2000 => {
            v_attr_light_intensity(r, s, st)?;
        }
        0x0008_2001 => {
            v_attr_light_direction(r, s, st)?;
        }
        0x0008_2002 => {
            v_attr_cone_light(r, s, st)?;
        }
        0x0008_2003 => {
            v_attr_area_light(r, s, st)?;
        }
        0x0008_301F => {
            v_attr_fog(r, s, st)?;
        }
        0x0008_3020 => {
            v_attr_depth_cue(r, s, st)?;
        }
        0x0008_3021 => {
            v_attr_environ_illumin(r, s, st)?;
        }
        0x0008_3022 => {
            v_attr_env_index_refract(r, s, st)?;
        }
        0x0009_0000 => {
            v_txtr_default(r, s, st)?;
        }
        0x0009_0001 => {
            v_txtr_render_type(r, s, st)?;
        }
        0x0009_0002 => {
            v_txtr_space(r, s, st)?;
        }
        0x0009_0003 => {
            v_txtr_bounding_box(r, s, st)?;
        }
        0x0009_0004 => {
            v_txtr_center(r, s, st)?;
        }
        0x0009_0005 => {
            v_txtr_bit_map(r, s, st)?;
        }
        0x0009_1000 => {
            v_txtr_checker(r, s, st)?;
        }
        0x0009_1001 => {
            v_txtr_gradient(r, s, st)?;
        }
        0x0009_1002 => {
            v_txtr_brick(r, s, st)?;
        }
        0x0009_1003 => {
            v_txtr_wood(r, s, st)?;
        }
        0x0009_2000 => {
            v_txtr_wave(r, s, st)?;
        }
        0x0009_2001 => {
            v_txtr_bump_map(r, s, st)?;
        }
        _ => return Ok(false),
    }
    Ok(true)
}

/// A record's tags not yet visited, in order; each carries the record state (R18).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TagsView<'a> {
    buf: &'a [u8],
    at: usize,
    left: u32,
    state: State,
    settings: Settings,
}

impl TagsView<'_> {
    /// How many are left.
    pub fn len(&self) -> usize {
        self.left as usize
    }

    /// Whether none are left.
    pub fn is_empty(&self) -> bool {
        self.left == 0
    }
}

impl<'a> Iterator for TagsView<'a> {
    type Item = TagView<'a>;

    fn next(&mut self) -> Option<TagView<'a>> {
        if self.left == 0 {
            return None;
        }
        self.left -= 1;
        let mut r = Reader::new(self.buf, self.at, self.buf.len());
        let value = r.u32("").ok()?;
        let tag = v_tag_body(&mut r, &self.settings, &mut self.state, value).ok()??;
        self.at = r.pos;
        Some(tag)
    }
}

fn v_tags<'a>(
    r: &mut Reader<'a>,
    s: &Settings,
    st: &mut State,
    i: u32,
    path: &str,
    count_size: usize,
) -> Result<TagsView<'a>, Error> {
    let n = r.count(count_size, path)?;
    r.check_count(u64::from(n), 4, path, "numtags")?;
    let tags = TagsView { buf: r.bytes(), at: r.pos, left: n, state: *st, settings: *s };
    for _ in 0..n {
        let pos = r.pos;
        let value = r.u32(path)?;
        if !k_tag_body(r, s, st, value)? {
            return messages::tag_unknown(pos, path, value, u64::from(i));
        }
    }
    Ok(tags)
}

/// A PREF chunk's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrefChunkView<'a> {
    /// UBYTE\[prefsize\]: lines of text, each `variable=value(s)` ending in a newline
    pub prefs: &'a [u8],
}

fn vr_pref<'a>(r: &mut Reader<'a>, _s: &Settings, _i: u32) -> Result<PrefChunkView<'a>, Error> {
    let o_preflines = r.pos;
    let f_preflines = r.u16("/chunks/PREF/record/0")?;
    let f_prefsize = r.u32("/chunks/PREF/record/1")?;
    let f_prefs = r.text_ref(u64::from(f_prefsize), "/chunks/PREF/record/2")?;
    r.check_lines_ref(f_prefs, u64::from(f_preflines), o_preflines, "/chunks/PREF/record/0")?;
    Ok(PrefChunkView { prefs: f_prefs })
}

fn vc_pref(r: &mut Reader<'_>, s: &Settings) -> Result<(), Error> {
    vr_pref(r, s, 0)?;
    end_check(r, "/chunks/PREF")
}

/// A MACR record's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MacrRecordView<'a> {
    /// UBYTE\[namelen\]: name of macro
    pub name: &'a [u8],
    /// UBYTE\[macsize\]: lines of text ending in newlines
    pub macro_: &'a [u8],
}

fn vr_macr<'a>(r: &mut Reader<'a>, _s: &Settings, _i: u32) -> Result<MacrRecordView<'a>, Error> {
    let f_namelen = r.u16("/chunks/MACR/record/0")?;
    let f_name = r.text_ref(u64::from(f_namelen), "/chunks/MACR/record/1")?;
    let f_macsize = r.u32("/chunks/MACR/record/2")?;
    let o_maclines = r.pos;
    let f_maclines = r.u16("/chunks/MACR/record/3")?;
    let f_macro_ = r.text_ref(u64::from(f_macsize), "/chunks/MACR/record/4")?;
    r.check_lines_ref(f_macro_, u64::from(f_maclines), o_maclines, "/chunks/MACR/record/3")?;
    Ok(MacrRecordView { name: f_name, macro_: f_macro_ })
}

fn vc_macr(r: &mut Reader<'_>, s: &Settings) -> Result<(), Error> {
    let count = r.count(4, "/chunks/MACR/count")?;
    r.check_count(u64::from(count), 8, "/chunks/MACR", "NumMacros")?;
    for i in 0..count {
        vr_macr(r, s, i)?;
    }
    end_check(r, "/chunks/MACR")
}

/// A SBAS record's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SbasRecordView<'a> {
    /// UWORD: basis number
    pub basisnum: SbasBasisNumberEnum,
    /// UWORD: point step
    pub step: u16,
    /// COORFLOAT\[16\]: basis matrix
    pub basis: [FloatRef<'a>; 16],
}

fn vr_sbas<'a>(r: &mut Reader<'a>, s: &Settings, _i: u32) -> Result<SbasRecordView<'a>, Error> {
    let f_basisnum = SbasBasisNumberEnum(r.u16("/chunks/SBAS/record/0")?);
    let f_step = r.u16("/chunks/SBAS/record/1")?;
    let f_basis = r.float_refs::<16>(s.coorfloat, "/chunks/SBAS/record/2")?;
    Ok(SbasRecordView { basisnum: f_basisnum, step: f_step, basis: f_basis })
}

fn vc_sbas(r: &mut Reader<'_>, s: &Settings) -> Result<(), Error> {
    let count = r.count(4, "/chunks/SBAS/count")?;
    r.check_count(u64::from(count), 36, "/chunks/SBAS", "NumSBASes")?;
    for i in 0..count {
        vr_sbas(r, s, i)?;
    }
    end_check(r, "/chunks/SBAS")
}

/// A TRGB record's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TrgbRecordView<'a> {
    /// FLOAT\[NumColours * 3\]: transformation matrix: for each colour component, its
    /// factors for R, G and B
    pub to_rgb: Floats<'a>,
}

fn vr_trgb<'a>(r: &mut Reader<'a>, s: &Settings, _i: u32) -> Result<TrgbRecordView<'a>, Error> {
    let f_num_colours = r.u16("/chunks/TRGB/record/0")?;
    let n_f_to_rgb = u64::from(f_num_colours) * 3;
    r.check_count(n_f_to_rgb, 2, "/chunks/TRGB/record/1", "ToRGB")?;
    let f_to_rgb = r.floats_ref(s.float, n_f_to_rgb as u32, "/chunks/TRGB/record/1")?;
    Ok(TrgbRecordView { to_rgb: f_to_rgb })
}

fn vc_trgb(r: &mut Reader<'_>, s: &Settings) -> Result<(), Error> {
    let count = r.count(4, "/chunks/TRGB/count")?;
    r.check_count(u64::from(count), 2, "/chunks/TRGB", "NumTRGBs")?;
    for i in 0..count {
        vr_trgb(r, s, i)?;
    }
    end_check(r, "/chunks/TRGB")
}

/// A VERT record's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct VertRecordView<'a> {
    /// tags
    pub tags: TagsView<'a>,
}

fn vr_vert<'a>(r: &mut Reader<'a>, s: &Settings, i: u32) -> Result<VertRecordView<'a>, Error> {
    let st = &mut State::new();
    let f_tags = v_tags(r, s, st, i, "/chunks/VERT/record/0", 4)?;
    Ok(VertRecordView { tags: f_tags })
}

fn vc_vert(r: &mut Reader<'_>, s: &Settings) -> Result<(), Error> {
    let count = r.count(4, "/chunks/VERT/count")?;
    r.check_count(u64::from(count), 4, "/chunks/VERT", "NumVERTs")?;
    for i in 0..count {
        vr_vert(r, s, i)?;
    }
    end_check(r, "/chunks/VERT")
}

/// A EDGE record's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EdgeRecordView<'a> {
    /// ULONG\[2\]: index to two points of edge
    pub points: [u32; 2],
    /// tags: hook for future tags
    pub tags: TagsView<'a>,
}

fn vr_edge<'a>(r: &mut Reader<'a>, s: &Settings, i: u32) -> Result<EdgeRecordView<'a>, Error> {
    let st = &mut State::new();
    let f_points: [u32; 2] = r.int_array_ref("/chunks/EDGE/record/0")?;
    let f_tags = v_tags(r, s, st, i, "/chunks/EDGE/record/1", 4)?;
    Ok(EdgeRecordView { points: f_points, tags: f_tags })
}

fn vc_edge(r: &mut Reader<'_>, s: &Settings) -> Result<(), Error> {
    let count = r.count(4, "/chunks/EDGE/count")?;
    r.check_count(u64::from(count), 12, "/chunks/EDGE", "NumEDGEs")?;
    for i in 0..count {
        vr_edge(r, s, i)?;
    }
    end_check(r, "/chunks/EDGE")
}

/// A SPLN record's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SplnRecordView<'a> {
    /// ULONG\[numpts\]: control pts indices
    pub points: Ints<'a, u32>,
    /// tags
    pub tags: TagsView<'a>,
}

fn vr_spln<'a>(r: &mut Reader<'a>, s: &Settings, i: u32) -> Result<SplnRecordView<'a>, Error> {
    let st = &mut State::new();
    let f_numpts = r.u32("/chunks/SPLN/record/0")?;
    st.spln_numpts = Some(f_numpts);
    let n_f_points = u64::from(f_numpts);
    r.check_count(n_f_points, 4, "/chunks/SPLN/record/1", "points")?;
    let f_points = r.ints_ref::<u32>(n_f_points as u32, "/chunks/SPLN/record/1")?;
    let f_tags = v_tags(r, s, st, i, "/chunks/SPLN/record/2", 4)?;
    Ok(SplnRecordView { points: f_points, tags: f_tags })
}

fn vc_spln(r: &mut Reader<'_>, s: &Settings) -> Result<(), Error> {
    let count = r.count(4, "/chunks/SPLN/count")?;
    r.check_count(u64::from(count), 8, "/chunks/SPLN", "NumSPLNs")?;
    for i in 0..count {
        vr_spln(r, s, i)?;
    }
    end_check(r, "/chunks/SPLN")
}

/// A PRIM record's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PrimRecordView<'a> {
    /// tags
    pub tags: TagsView<'a>,
}

fn vr_prim<'a>(r: &mut Reader<'a>, s: &Settings, i: u32) -> Result<PrimRecordView<'a>, Error> {
    let st = &mut State::new();
    let f_tags = v_tags(r, s, st, i, "/chunks/PRIM/record/0", 4)?;
    Ok(PrimRecordView { tags: f_tags })
}

fn vc_prim(r: &mut Reader<'_>, s: &Settings) -> Result<(), Error> {
    let count = r.count(4, "/chunks/PRIM/count")?;
    r.check_count(u64::from(count), 4, "/chunks/PRIM", "NumPRIMs")?;
    for i in 0..count {
        vr_prim(r, s, i)?;
    }
    end_check(r, "/chunks/PRIM")
}

/// A HIER record's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct HierRecordView<'a> {
    /// tags
    pub tags: TagsView<'a>,
}

fn vr_hier<'a>(r: &mut Reader<'a>, s: &Settings, i: u32) -> Result<HierRecordView<'a>, Error> {
    let st = &mut State::new();
    let f_tags = v_tags(r, s, st, i, "/chunks/HIER/record/0", 4)?;
    Ok(HierRecordView { tags: f_tags })
}

fn vc_hier(r: &mut Reader<'_>, s: &Settings) -> Result<(), Error> {
    let count = r.count(4, "/chunks/HIER/count")?;
    r.check_count(u64::from(count), 4, "/chunks/HIER", "NumHiers")?;
    for i in 0..count {
        vr_hier(r, s, i)?;
    }
    end_check(r, "/chunks/HIER")
}

/// A ATTR record's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AttrRecordView<'a> {
    /// tags
    pub tags: TagsView<'a>,
}

fn vr_attr<'a>(r: &mut Reader<'a>, s: &Settings, i: u32) -> Result<AttrRecordView<'a>, Error> {
    let st = &mut State::new();
    let f_tags = v_tags(r, s, st, i, "/chunks/ATTR/record/0", 4)?;
    Ok(AttrRecordView { tags: f_tags })
}

fn vc_attr(r: &mut Reader<'_>, s: &Settings) -> Result<(), Error> {
    let count = r.count(4, "/chunks/ATTR/count")?;
    r.check_count(u64::from(count), 4, "/chunks/ATTR", "NumATTRs")?;
    for i in 0..count {
        vr_attr(r, s, i)?;
    }
    end_check(r, "/chunks/ATTR")
}

/// A TXTR record's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TxtrRecordView<'a> {
    /// UBYTE\[namelen\]: name of texture
    pub name: &'a [u8],
    /// tags: number of tags for texture
    pub tags: TagsView<'a>,
}

fn vr_txtr<'a>(r: &mut Reader<'a>, s: &Settings, i: u32) -> Result<TxtrRecordView<'a>, Error> {
    let st = &mut State::new();
    let f_namelen = r.u16("/chunks/TXTR/record/0")?;
    let f_name = r.text_ref(u64::from(f_namelen), "/chunks/TXTR/record/1")?;
    let f_tags = v_tags(r, s, st, i, "/chunks/TXTR/record/2", 4)?;
    Ok(TxtrRecordView { name: f_name, tags: f_tags })
}

fn vc_txtr(r: &mut Reader<'_>, s: &Settings) -> Result<(), Error> {
    let count = r.count(4, "/chunks/TXTR/count")?;
    r.check_count(u64::from(count), 6, "/chunks/TXTR", "NumTXTRs")?;
    for i in 0..count {
        vr_txtr(r, s, i)?;
    }
    end_check(r, "/chunks/TXTR")
}

/// A BACK chunk's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BackChunkView<'a> {
    /// tags
    pub tags: TagsView<'a>,
}

fn vr_back<'a>(r: &mut Reader<'a>, s: &Settings, i: u32) -> Result<BackChunkView<'a>, Error> {
    let st = &mut State::new();
    let f_tags = v_tags(r, s, st, i, "/chunks/BACK/record/0", 4)?;
    Ok(BackChunkView { tags: f_tags })
}

fn vc_back(r: &mut Reader<'_>, s: &Settings) -> Result<(), Error> {
    vr_back(r, s, 0)?;
    end_check(r, "/chunks/BACK")
}

/// A OBSV record's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObsvRecordView<'a> {
    /// tags
    pub tags: TagsView<'a>,
}

fn vr_obsv<'a>(r: &mut Reader<'a>, s: &Settings, i: u32) -> Result<ObsvRecordView<'a>, Error> {
    let st = &mut State::new();
    let f_tags = v_tags(r, s, st, i, "/chunks/OBSV/record/0", 4)?;
    Ok(ObsvRecordView { tags: f_tags })
}

fn vc_obsv(r: &mut Reader<'_>, s: &Settings) -> Result<(), Error> {
    let count = r.count(4, "/chunks/OBSV/count")?;
    r.check_count(u64::from(count), 4, "/chunks/OBSV", "NumOBSVs")?;
    for i in 0..count {
        vr_obsv(r, s, i)?;
    }
    end_check(r, "/chunks/OBSV")
}

/// A DISP record's fields, read where they lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DispRecordView<'a> {
    /// tags
    pub tags: TagsView<'a>,
}

fn vr_disp<'a>(r: &mut Reader<'a>, s: &Settings, i: u32) -> Result<DispRecordView<'a>, Error> {
    let st = &mut State::new();
    let f_tags = v_tags(r, s, st, i, "/chunks/DISP/record/0", 4)?;
    Ok(DispRecordView { tags: f_tags })
}

fn vc_disp(r: &mut Reader<'_>, s: &Settings) -> Result<(), Error> {
    let count = r.count(4, "/chunks/DISP/count")?;
    r.check_count(u64::from(count), 4, "/chunks/DISP", "NumDisps")?;
    for i in 0..count {
        vr_disp(r, s, i)?;
    }
    end_check(r, "/chunks/DISP")
}

type ChunkChecker = fn(&mut Reader<'_>, &Settings) -> Result<(), Error>;

fn checker(id: &[u8]) -> Option<ChunkChecker> {
    match id {
        b"PREF" => Some(vc_pref),
        b"MACR" => Some(vc_macr),
        b"SBAS" => Some(vc_sbas),
        b"TRGB" => Some(vc_trgb),
        b"VERT" => Some(vc_vert),
        b"EDGE" => Some(vc_edge),
        b"SPLN" => Some(vc_spln),
        b"PRIM" => Some(vc_prim),
        b"HIER" => Some(vc_hier),
        b"ATTR" => Some(vc_attr),
        b"TXTR" => Some(vc_txtr),
        b"BACK" => Some(vc_back),
        b"OBSV" => Some(vc_obsv),
        b"DISP" => Some(vc_disp),
        _ => None,
    }
}

/// A checked file, to visit where it lies.
#[derive(Debug, Clone, Copy)]
pub struct View<'a> {
    buf: &'a [u8],
    settings: Settings,
    chunk_count: u32,
}

/// Check a whole file as [`crate::decode`] does, for the same first error,
/// and give its view.
///
/// ```
/// let file = b"FORM\0\0\0\x10OB3DZZZZ\0\0\0\x03abc\0";
/// let v = ob3d::view(file)?;
/// let chunk = v.chunks().next().expect("one chunk");
/// assert_eq!((&chunk.id, chunk.body), (b"ZZZZ", b"abc".as_slice()));
/// assert_eq!(v.digest(), ob3d::digest_of(&ob3d::decode(file, ob3d::Options::default())?));
/// # Ok::<(), ob3d::Error>(())
/// ```
pub fn view(buf: &[u8]) -> Result<View<'_>, Error> {
    let mut count = 0u32;
    let pref_at = CONTAINER.walk_each(buf, |_| count += 1)?.map(|(_, (_, body, size))| (body, size));
    let mut settings = Settings::default();
    if let Some((body, size)) = pref_at {
        let r = &mut Reader::new(buf, body, body + size);
        let pref = vr_pref(r, &settings, 0)?;
        end_check(r, "/chunks/PREF")?;
        settings = pref_text_settings(&Latin1(pref.prefs.to_vec()), body)?;
    }
    let end = buf.len();
    let mut pos = 12;
    while pos < end {
        let size = be32(buf, pos + 4) as usize;
        let head = buf.get(pos..pos + 4).unwrap_or(&[]);
        if let Some(check) = checker(head).filter(|_| !CONTAINER.is_pref(head)) {
            check(&mut Reader::new(buf, pos + 8, pos + 8 + size), &settings)?;
        }
        pos += 8 + size + (size & 1);
    }
    Ok(View { buf, settings, chunk_count: count })
}

impl<'a> View<'a> {
    /// The settings of its PREF chunk (R4, R6).
    pub fn settings(&self) -> Settings {
        self.settings
    }

    /// How many chunks it holds.
    pub fn chunk_count(&self) -> u32 {
        self.chunk_count
    }

    /// Its chunks, in file order.
    pub fn chunks(&self) -> ChunksView<'a> {
        ChunksView { buf: self.buf, at: 12, settings: self.settings }
    }

    /// A digest of every value of the file in order, as [`digest_of`] gives it
    /// for the decoded document (and the C library's `ob3d_view_digest`).
    pub fn digest(&self) -> u64 {
        let mut h = DIGEST_START;
        for c in self.chunks() {
            dg_bytes(&mut h, &c.id);
            match &c.id {
                b"PREF" => {
                    if let Some(one) = c.pref_fields() {
                        dgv_pref(&mut h, &one);
                    }
                }
                b"MACR" => {
                    dg_int(&mut h, i64::from(c.count));
                    for rec in c.macr_records().into_iter().flatten() {
                        dgv_macr(&mut h, &rec);
                    }
                }
                b"SBAS" => {
                    dg_int(&mut h, i64::from(c.count));
                    for rec in c.sbas_records().into_iter().flatten() {
                        dgv_sbas(&mut h, &rec);
                    }
                }
                b"TRGB" => {
                    dg_int(&mut h, i64::from(c.count));
                    for rec in c.trgb_records().into_iter().flatten() {
                        dgv_trgb(&mut h, &rec);
                    }
                }
                b"VERT" => {
                    dg_int(&mut h, i64::from(c.count));
                    for rec in c.vert_records().into_iter().flatten() {
                        dgv_vert(&mut h, &rec);
                    }
                }
                b"EDGE" => {
                    dg_int(&mut h, i64::from(c.count));
                    for rec in c.edge_records().into_iter().flatten() {
                        dgv_edge(&mut h, &rec);
                    }
                }
                b"SPLN" => {
                    dg_int(&mut h, i64::from(c.count));
                    for rec in c.spln_records().into_iter().flatten() {
                        dgv_spln(&mut h, &rec);
                    }
                }
                b"PRIM" => {
                    dg_int(&mut h, i64::from(c.count));
                    for rec in c.prim_records().into_iter().flatten() {
                        dgv_prim(&mut h, &rec);
                    }
                }
                b"HIER" => {
                    dg_int(&mut h, i64::from(c.count));
                    for rec in c.hier_records().into_iter().flatten() {
                        dgv_hier(&mut h, &rec);
                    }
                }
                b"ATTR" => {
                    dg_int(&mut h, i64::from(c.count));
                    for rec in c.attr_records().into_iter().flatten() {
                        dgv_attr(&mut h, &rec);
                    }
                }
                b"TXTR" => {
                    dg_int(&mut h, i64::from(c.count));
                    for rec in c.txtr_records().into_iter().flatten() {
                        dgv_txtr(&mut h, &rec);
                    }
                }
                b"BACK" => {
                    if let Some(one) = c.back_fields() {
                        dgv_back(&mut h, &one);
                    }
                }
                b"OBSV" => {
                    dg_int(&mut h, i64::from(c.count));
                    for rec in c.obsv_records().into_iter().flatten() {
                        dgv_obsv(&mut h, &rec);
                    }
                }
                b"DISP" => {
                    dg_int(&mut h, i64::from(c.count));
                    for rec in c.disp_records().into_iter().flatten() {
                        dgv_disp(&mut h, &rec);
                    }
                }
                _ => {
                    dg_int(&mut h, c.body.len() as i64);
                    dg_bytes(&mut h, c.body);
                }
            }
        }
        h
    }
}

/// The chunks of a [`View`], in file order.
#[derive(Debug, Clone)]
pub struct ChunksView<'a> {
    buf: &'a [u8],
    at: usize,
    settings: Settings,
}

impl<'a> Iterator for ChunksView<'a> {
    type Item = ChunkView<'a>;

    fn next(&mut self) -> Option<ChunkView<'a>> {
        if self.at + 8 > self.buf.len() {
            return None;
        }
        let at = self.at;
        let size = be32(self.buf, at + 4) as usize;
        let body = self.buf.get(at + 8..at + 8 + size)?;
        self.at = at + 8 + size + (size & 1);
        let counted = match &id4(self.buf, at) {
            b"MACR" => Some(4),
            b"SBAS" => Some(4),
            b"TRGB" => Some(4),
            b"VERT" => Some(4),
            b"EDGE" => Some(4),
            b"SPLN" => Some(4),
            b"PRIM" => Some(4),
            b"HIER" => Some(4),
            b"ATTR" => Some(4),
            b"TXTR" => Some(4),
            b"OBSV" => Some(4),
            b"DISP" => Some(4),
            _ => None,
        };
        let count = counted.map_or(0, |n| body.iter().take(n).fold(0u32, |a, &b| a << 8 | u32::from(b)));
        Some(ChunkView { id: id4(self.buf, at), body, offset: at, count, settings: self.settings })
    }
}

/// One chunk of a [`View`]: its header, and typed access to its content.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ChunkView<'a> {
    /// The four-character ID.
    pub id: [u8; 4],
    /// Its bytes, without header or pad.
    pub body: &'a [u8],
    /// Where its header is in the file.
    pub offset: usize,
    /// A chunk of records: how many.
    pub count: u32,
    settings: Settings,
}

impl<'a> ChunkView<'a> {
    /// Its fields, when it is a PREF chunk.
    pub fn pref_fields(&self) -> Option<PrefChunkView<'a>> {
        if &self.id != b"PREF" {
            return None;
        }
        vr_pref(&mut Reader::new(self.body, 0, self.body.len()), &self.settings, 0).ok()
    }
    /// Its records, when it is a MACR chunk.
    pub fn macr_records(&self) -> Option<Records<'a, MacrRecordView<'a>>> {
        (&self.id == b"MACR").then_some(Records {
            body: self.body,
            at: 4,
            index: 0,
            count: self.count,
            settings: self.settings,
            read: vr_macr,
        })
    }
    /// Its records, when it is a SBAS chunk.
    pub fn sbas_records(&self) -> Option<Records<'a, SbasRecordView<'a>>> {
        (&self.id == b"SBAS").then_some(Records {
            body: self.body,
            at: 4,
            index: 0,
            count: self.count,
            settings: self.settings,
            read: vr_sbas,
        })
    }
    /// Its records, when it is a TRGB chunk.
    pub fn trgb_records(&self) -> Option<Records<'a, TrgbRecordView<'a>>> {
        (&self.id == b"TRGB").then_some(Records {
            body: self.body,
            at: 4,
            index: 0,
            count: self.count,
            settings: self.settings,
            read: vr_trgb,
        })
    }
    /// Its records, when it is a VERT chunk.
    pub fn vert_records(&self) -> Option<Records<'a, VertRecordView<'a>>> {
        (&self.id == b"VERT").then_some(Records {
            body: self.body,
            at: 4,
            index: 0,
            count: self.count,
            settings: self.settings,
            read: vr_vert,
        })
    }
    /// Its records, when it is a EDGE chunk.
    pub fn edge_records(&self) -> Option<Records<'a, EdgeRecordView<'a>>> {
        (&self.id == b"EDGE").then_some(Records {
            body: self.body,
            at: 4,
            index: 0,
            count: self.count,
            settings: self.settings,
            read: vr_edge,
        })
    }
    /// Its records, when it is a SPLN chunk.
    pub fn spln_records(&self) -> Option<Records<'a, SplnRecordView<'a>>> {
        (&self.id == b"SPLN").then_some(Records {
            body: self.body,
            at: 4,
            index: 0,
            count: self.count,
            settings: self.settings,
            read: vr_spln,
        })
    }
    /// Its records, when it is a PRIM chunk.
    pub fn prim_records(&self) -> Option<Records<'a, PrimRecordView<'a>>> {
        (&self.id == b"PRIM").then_some(Records {
            body: self.body,
            at: 4,
            index: 0,
            count: self.count,
            settings: self.settings,
            read: vr_prim,
        })
    }
    /// Its records, when it is a HIER chunk.
    pub fn hier_records(&self) -> Option<Records<'a, HierRecordView<'a>>> {
        (&self.id == b"HIER").then_some(Records {
            body: self.body,
            at: 4,
            index: 0,
            count: self.count,
            settings: self.settings,
            read: vr_hier,
        })
    }
    /// Its records, when it is a ATTR chunk.
    pub fn attr_records(&self) -> Option<Records<'a, AttrRecordView<'a>>> {
        (&self.id == b"ATTR").then_some(Records {
            body: self.body,
            at: 4,
            index: 0,
            count: self.count,
            settings: self.settings,
            read: vr_attr,
        })
    }
    /// Its records, when it is a TXTR chunk.
    pub fn txtr_records(&self) -> Option<Records<'a, TxtrRecordView<'a>>> {
        (&self.id == b"TXTR").then_some(Records {
            body: self.body,
            at: 4,
            index: 0,
            count: self.count,
            settings: self.settings,
            read: vr_txtr,
        })
    }
    /// Its fields, when it is a BACK chunk.
    pub fn back_fields(&self) -> Option<BackChunkView<'a>> {
        if &self.id != b"BACK" {
            return None;
        }
        vr_back(&mut Reader::new(self.body, 0, self.body.len()), &self.settings, 0).ok()
    }
    /// Its records, when it is a OBSV chunk.
    pub fn obsv_records(&self) -> Option<Records<'a, ObsvRecordView<'a>>> {
        (&self.id == b"OBSV").then_some(Records {
            body: self.body,
            at: 4,
            index: 0,
            count: self.count,
            settings: self.settings,
            read: vr_obsv,
        })
    }
    /// Its records, when it is a DISP chunk.
    pub fn disp_records(&self) -> Option<Records<'a, DispRecordView<'a>>> {
        (&self.id == b"DISP").then_some(Records {
            body: self.body,
            at: 4,
            index: 0,
            count: self.count,
            settings: self.settings,
            read: vr_disp,
        })
    }
}

type RecordReader<'a, R> = fn(&mut Reader<'a>, &Settings, u32) -> Result<R, Error>;

/// The records of a chunk of a [`View`], in file order.
#[derive(Clone)]
pub struct Records<'a, R> {
    body: &'a [u8],
    at: usize,
    index: u32,
    count: u32,
    settings: Settings,
    read: RecordReader<'a, R>,
}

impl<'a, R> Iterator for Records<'a, R> {
    type Item = R;

    fn next(&mut self) -> Option<R> {
        if self.index >= self.count {
            return None;
        }
        let mut r = Reader::new(self.body, self.at, self.body.len());
        let record = (self.read)(&mut r, &self.settings, self.index).ok()?;
        self.index += 1;
        self.at = r.pos;
        Some(record)
    }
}

// ------------------------------------------------------------------ digests

const DIGEST_START: u64 = 14_695_981_039_346_656_037;

fn dg_bytes(h: &mut u64, bytes: &[u8]) {
    for &b in bytes {
        *h ^= u64::from(b);
        *h = h.wrapping_mul(1_099_511_628_211);
    }
}

fn dg_int(h: &mut u64, x: i64) {
    *h = h.rotate_left(7) ^ x as u64;
}

fn dg_text(h: &mut u64, text: &[u8]) {
    dg_int(h, text.len() as i64);
    dg_bytes(h, text);
}

/// A float as the C library's digest takes it: its encoding's number, its
/// extra word (an extended's high bits, a CHARSTRING's length), its bits or text.
fn dg_float_view(h: &mut u64, f: &FloatRef<'_>) {
    let (code, aux, bits): (i64, u32, u64) = match *f {
        FloatRef::IeeeSingle(b) => (1, 0, u64::from(b)),
        FloatRef::IeeeDouble(b) => (2, 0, b),
        FloatRef::IeeeExtended { high, mantissa } => (3, high, mantissa),
        FloatRef::CharString(t) => {
            dg_int(h, 4);
            dg_int(h, t.len() as i64);
            dg_bytes(h, t);
            return;
        }
        FloatRef::UInt8(n) => (5, 0, u64::from(n)),
        FloatRef::UInt16(n) => (6, 0, u64::from(n)),
        FloatRef::UInt32(n) => (7, 0, u64::from(n)),
    };
    dg_int(h, code);
    dg_int(h, i64::from(aux));
    dg_int(h, bits as i64);
}

fn dg_float_doc(h: &mut u64, f: &Float) {
    match f {
        Float::IeeeSingle(b) => dg_float_view(h, &FloatRef::IeeeSingle(*b)),
        Float::IeeeDouble(b) => dg_float_view(h, &FloatRef::IeeeDouble(*b)),
        Float::IeeeExtended { high, mantissa } => {
            dg_float_view(h, &FloatRef::IeeeExtended { high: *high, mantissa: *mantissa })
        }
        Float::CharString(t) => dg_float_view(h, &FloatRef::CharString(t.as_bytes())),
        Float::UInt8(n) => dg_float_view(h, &FloatRef::UInt8(*n)),
        Float::UInt16(n) => dg_float_view(h, &FloatRef::UInt16(*n)),
        Float::UInt32(n) => dg_float_view(h, &FloatRef::UInt32(*n)),
    }
}

fn dg_tags_doc(h: &mut u64, tags: &[Tag]) {
    dg_int(h, tags.len() as i64);
    for t in tags {
        dg_int(h, i64::from(t.id()));
        match t {
            Tag::Ob3dName(o) => {
                dg_text(h, o.name.as_bytes());
            }
            Tag::Ob3dParent(o) => {
                dg_int(h, i64::from(o.parent));
            }
            Tag::Ob3dClone(o) => {
                dg_int(h, i64::from(o.clone));
            }
            Tag::Ob3dRelSurf(o) => {
                dg_int(h, i64::from(o.relsurf));
            }
            Tag::Ob3dTimeStamp(o) => {
                dg_float_doc(h, &o.timestamp);
            }
            Tag::Ob3dCycle(o) => {
                dg_float_doc(h, &o.start);
                dg_float_doc(h, &o.length);
            }
            Tag::Ob3dInterpolation(o) => {
                dg_int(h, i64::from(o.status.0));
            }
            Tag::Ob3dTexture(o) => {
                dg_int(h, i64::from(o.texture));
            }
            Tag::Ob3dScript(o) => {
                dg_text(h, o.name.as_bytes());
            }
            Tag::VertPosition(o) => {
                for x in &o.position {
                    dg_float_doc(h, x);
                }
            }
            Tag::VertVelocity(o) => {
                for x in &o.velocity {
                    dg_float_doc(h, x);
                }
            }
            Tag::SplnBasis(o) => {
                dg_int(h, i64::from(o.basisnum.0));
            }
            Tag::SplnNurbOrder(o) => {
                dg_int(h, i64::from(o.order));
            }
            Tag::SplnTrimSurf(o) => {
                dg_int(h, i64::from(o.trimsurf));
            }
            Tag::SplnNurbKnots(o) => {
                dg_int(h, o.knots.len() as i64);
                for x in &o.knots {
                    dg_float_doc(h, x);
                }
            }
            Tag::SplnNurbWeights(o) => {
                dg_int(h, o.weights.len() as i64);
                for x in &o.weights {
                    dg_float_doc(h, x);
                }
            }
            Tag::PrimPoints(o) => {
                dg_int(h, o.points.len() as i64);
                for &x in &o.points {
                    dg_int(h, i64::from(x));
                }
            }
            Tag::PrimPolySmoothing(o) => {
                dg_int(h, i64::from(o.smoothing.0));
            }
            Tag::PrimSurfBasis(o) => {
                dg_int(h, i64::from(o.ubasis.0));
                dg_int(h, i64::from(o.vbasis.0));
            }
            Tag::PrimNurbOrder(o) => {
                dg_int(h, i64::from(o.uorder));
                dg_int(h, i64::from(o.vorder));
            }
            Tag::PrimContours(o) => {
                dg_int(h, i64::from(o.ucon));
                dg_int(h, i64::from(o.vcon));
            }
            Tag::PrimNurbKnots(o) => {
                dg_int(h, o.uknots.len() as i64);
                for x in &o.uknots {
                    dg_float_doc(h, x);
                }
                dg_int(h, o.vknots.len() as i64);
                for x in &o.vknots {
                    dg_float_doc(h, x);
                }
            }
            Tag::PrimNurbWeights(o) => {
                dg_int(h, o.weights.len() as i64);
                for x in &o.weights {
                    dg_float_doc(h, x);
                }
            }
            Tag::PrimTextureSpace(o) => {
                dg_float_doc(h, &o.umin);
                dg_float_doc(h, &o.vmin);
                dg_float_doc(h, &o.umax);
                dg_float_doc(h, &o.vmax);
            }
            Tag::PrimPrism(o) => {
                dg_int(h, i64::from(o.hierindex));
            }
            Tag::PrimSurfaceRevolution(o) => {
                dg_int(h, i64::from(o.axis.0));
                dg_float_doc(h, &o.anglerev);
            }
            Tag::PrimSemiInfiniteSpace(o) => {
                for x in &o.vec_1 {
                    dg_float_doc(h, x);
                }
                for x in &o.vec_2 {
                    dg_float_doc(h, x);
                }
            }
            Tag::PrimRiSphere(o) => {
                dg_float_doc(h, &o.radius);
                dg_float_doc(h, &o.zmin);
                dg_float_doc(h, &o.zmax);
                dg_float_doc(h, &o.thetamax);
            }
            Tag::PrimRiCone(o) => {
                dg_float_doc(h, &o.radius);
                dg_float_doc(h, &o.height);
                dg_float_doc(h, &o.thetamax);
            }
            Tag::PrimRiDisk(o) => {
                dg_float_doc(h, &o.radius);
                dg_float_doc(h, &o.height);
                dg_float_doc(h, &o.thetamax);
            }
            Tag::PrimRiCylinder(o) => {
                dg_float_doc(h, &o.radius);
                dg_float_doc(h, &o.zmin);
                dg_float_doc(h, &o.zmax);
                dg_float_doc(h, &o.thetamax);
            }
            Tag::PrimHyperboloid(o) => {
                for x in &o.point_1 {
                    dg_float_doc(h, x);
                }
                for x in &o.point_2 {
                    dg_float_doc(h, x);
                }
                dg_float_doc(h, &o.thetamax);
            }
            Tag::PrimRiParaboloid(o) => {
                dg_float_doc(h, &o.radiusmax);
                dg_float_doc(h, &o.zmin);
                dg_float_doc(h, &o.zmax);
                dg_float_doc(h, &o.thetamax);
            }
            Tag::PrimRiTorus(o) => {
                dg_float_doc(h, &o.majorrad);
                dg_float_doc(h, &o.minorrad);
                dg_float_doc(h, &o.phimin);
                dg_float_doc(h, &o.phimax);
                dg_float_doc(h, &o.thetamax);
            }
            Tag::HierType(o) => {
                dg_int(h, i64::from(o.type_.0));
            }
            Tag::HierCustomTypeName(o) => {
                dg_text(h, o.name.as_bytes());
            }
            Tag::HierHierStatus(o) => {
                dg_int(h, i64::from(o.status.0));
            }
            Tag::HierBoundingBox(o) => {
                for x in &o.low {
                    dg_float_doc(h, x);
                }
                for x in &o.high {
                    dg_float_doc(h, x);
                }
            }
            Tag::HierLampType(o) => {
                dg_int(h, i64::from(o.lamptype.0));
            }
            Tag::HierSize(o) => {
                for x in &o.size {
                    dg_float_doc(h, x);
                }
            }
            Tag::HierShear(o) => {
                for x in &o.shear {
                    dg_float_doc(h, x);
                }
            }
            Tag::HierLocalOrigin(o) => {
                for x in &o.locorig {
                    dg_float_doc(h, x);
                }
            }
            Tag::HierVelocity(o) => {
                for x in &o.velocity {
                    dg_float_doc(h, x);
                }
            }
            Tag::HierAxes(o) => {
                for x in &o.axes {
                    dg_float_doc(h, x);
                }
            }
            Tag::HierYprAngles(o) => {
                for x in &o.yprang {
                    dg_float_doc(h, x);
                }
            }
            Tag::HierXyzAngles(o) => {
                for x in &o.xyzang {
                    dg_float_doc(h, x);
                }
            }
            Tag::HierTranslate(o) => {
                for x in &o.trans {
                    dg_float_doc(h, x);
                }
            }
            Tag::HierRelYprAngles(o) => {
                for x in &o.yprang {
                    dg_float_doc(h, x);
                }
            }
            Tag::HierRelXyzAngles(o) => {
                for x in &o.xyzang {
                    dg_float_doc(h, x);
                }
            }
            Tag::ObsvObserverHierarchy(o) => {
                dg_int(h, i64::from(o.index));
            }
            Tag::ObsvTargetHierarchy(o) => {
                dg_int(h, i64::from(o.index));
            }
            Tag::ObsvObserver(o) => {
                for x in &o.observer {
                    dg_float_doc(h, x);
                }
            }
            Tag::ObsvTarget(o) => {
                for x in &o.target {
                    dg_float_doc(h, x);
                }
            }
            Tag::ObsvDistance(o) => {
                for x in &o.distance {
                    dg_float_doc(h, x);
                }
            }
            Tag::ObsvOrientation(o) => {
                for x in &o.yprang {
                    dg_float_doc(h, x);
                }
            }
            Tag::ObsvTilt(o) => {
                dg_float_doc(h, &o.tilt);
            }
            Tag::ObsvFieldOfView(o) => {
                dg_float_doc(h, &o.fieldofview);
            }
            Tag::ObsvRecordingMedium(o) => {
                dg_float_doc(h, &o.recwidth);
                dg_float_doc(h, &o.recheight);
            }
            Tag::ObsvFocalLength(o) => {
                dg_float_doc(h, &o.focal_length);
            }
            Tag::ObsvAperture(o) => {
                dg_float_doc(h, &o.aperture);
            }
            Tag::ObsvStopNumber(o) => {
                dg_float_doc(h, &o.stopnum);
            }
            Tag::ObsvShutterSpeed(o) => {
                dg_float_doc(h, &o.shutspeed);
            }
            Tag::ObsvSeparation(o) => {
                dg_float_doc(h, &o.separation);
            }
            Tag::DispWindowParms(o) => {
                dg_int(h, i64::from(o.left));
                dg_int(h, i64::from(o.top));
                dg_int(h, i64::from(o.width));
                dg_int(h, i64::from(o.height));
            }
            Tag::DispViewStatus(o) => {
                dg_int(h, i64::from(o.viewstatus.0));
            }
            Tag::DispFrameRate(o) => {
                dg_float_doc(h, &o.framerate);
            }
            Tag::BackGroundTexture(o) => {
                dg_int(h, i64::from(o.texindex));
            }
            Tag::BackSkyTexture(o) => {
                dg_int(h, i64::from(o.texindex));
            }
            Tag::BackEnviroTexture(o) => {
                dg_int(h, i64::from(o.texindex));
            }
            Tag::AttrColourSize(o) => {
                dg_int(h, i64::from(o.cols));
            }
            Tag::AttrDiffuse(o) => {
                dg_int(h, o.diffuse.len() as i64);
                for x in &o.diffuse {
                    dg_float_doc(h, x);
                }
            }
            Tag::AttrReflect(o) => {
                dg_int(h, o.reflect.len() as i64);
                for x in &o.reflect {
                    dg_float_doc(h, x);
                }
            }
            Tag::AttrTransmit(o) => {
                dg_int(h, o.transmit.len() as i64);
                for x in &o.transmit {
                    dg_float_doc(h, x);
                }
            }
            Tag::AttrAmbient(o) => {
                dg_int(h, o.ambient.len() as i64);
                for x in &o.ambient {
                    dg_float_doc(h, x);
                }
            }
            Tag::AttrIllumin(o) => {
                dg_int(h, o.illumin.len() as i64);
                for x in &o.illumin {
                    dg_float_doc(h, x);
                }
            }
            Tag::AttrOpacity(o) => {
                dg_float_doc(h, &o.opacity);
            }
            Tag::AttrIndexRefract(o) => {
                dg_int(h, o.indexref.len() as i64);
                for x in &o.indexref {
                    dg_float_doc(h, x);
                }
            }
            Tag::AttrSpecHighLight(o) => {
                dg_float_doc(h, &o.specularpercent);
                dg_float_doc(h, &o.roughness);
            }
            Tag::AttrPhongHighLight(o) => {
                dg_float_doc(h, &o.phongpercent);
                dg_float_doc(h, &o.phongsize);
            }
            Tag::AttrHighlightColour(o) => {
                dg_int(h, o.highlight.len() as i64);
                for x in &o.highlight {
                    dg_float_doc(h, x);
                }
            }
            Tag::AttrLightIntensity(o) => {
                dg_float_doc(h, &o.intensity);
            }
            Tag::AttrLightDirection(o) => {
                for x in &o.dir {
                    dg_float_doc(h, x);
                }
            }
            Tag::AttrConeLight(o) => {
                dg_float_doc(h, &o.coneangle);
                dg_float_doc(h, &o.conedeltaangle);
                dg_float_doc(h, &o.beamdistrib);
            }
            Tag::AttrAreaLight(o) => {
                dg_int(h, i64::from(o.width));
                dg_int(h, i64::from(o.height));
            }
            Tag::AttrFog(o) => {
                dg_int(h, o.col.len() as i64);
                for x in &o.col {
                    dg_float_doc(h, x);
                }
                dg_float_doc(h, &o.mindist);
            }
            Tag::AttrDepthCue(o) => {
                dg_int(h, o.col.len() as i64);
                for x in &o.col {
                    dg_float_doc(h, x);
                }
                dg_float_doc(h, &o.mindist);
                dg_float_doc(h, &o.maxdist);
            }
            Tag::AttrEnvironIllumin(o) => {
                dg_int(h, o.illum.len() as i64);
                for x in &o.illum {
                    dg_float_doc(h, x);
                }
            }
            Tag::AttrEnvIndexRefract(o) => {
                dg_float_doc(h, &o.index);
            }
            Tag::TxtrDefault(o) => {
                dg_int(h, i64::from(o.attindex));
            }
            Tag::TxtrRenderType(o) => {
                dg_int(h, i64::from(o.rendertype.0));
            }
            Tag::TxtrSpace(o) => {
                dg_int(h, i64::from(o.size));
            }
            Tag::TxtrBoundingBox(o) => {
                dg_int(h, o.low.len() as i64);
                for x in &o.low {
                    dg_float_doc(h, x);
                }
                dg_int(h, o.high.len() as i64);
                for x in &o.high {
                    dg_float_doc(h, x);
                }
            }
            Tag::TxtrCenter(o) => {
                dg_int(h, o.cen.len() as i64);
                for x in &o.cen {
                    dg_float_doc(h, x);
                }
            }
            Tag::TxtrBitMap(o) => {
                dg_text(h, o.name.as_bytes());
                dg_int(h, i64::from(o.channel));
            }
            Tag::TxtrChecker(o) => {
                dg_int(h, o.scale.len() as i64);
                for x in &o.scale {
                    dg_float_doc(h, x);
                }
                for x in o.att {
                    dg_int(h, i64::from(x));
                }
            }
            Tag::TxtrGradient(o) => {
                dg_int(h, o.att.len() as i64);
                for &x in &o.att {
                    dg_int(h, i64::from(x));
                }
            }
            Tag::TxtrBrick(o) => {
                dg_float_doc(h, &o.mortscale);
                dg_int(h, o.scale.len() as i64);
                for x in &o.scale {
                    dg_float_doc(h, x);
                }
                for x in o.attindex {
                    dg_int(h, i64::from(x));
                }
            }
            Tag::TxtrWood(o) => {
                dg_float_doc(h, &o.ringscale);
                dg_int(h, i64::from(o.lightcolour));
                dg_int(h, i64::from(o.darkcolour));
            }
            Tag::TxtrWave(o) => {
                dg_int(h, i64::from(o.displacement));
                dg_float_doc(h, &o.phase);
                dg_float_doc(h, &o.amplitude);
                dg_float_doc(h, &o.wavelength);
                dg_float_doc(h, &o.damping);
            }
            Tag::TxtrBumpMap(o) => {
                dg_float_doc(h, &o.minheight);
                dg_float_doc(h, &o.maxheight);
            }
            _ => {}
        }
    }
}

fn dg_tags_view(h: &mut u64, tags: &TagsView<'_>) {
    dg_int(h, tags.len() as i64);
    for t in *tags {
        dg_int(h, i64::from(t.id()));
        match t {
            TagView::Ob3dName(o) => {
                dg_text(h, o.name);
            }
            TagView::Ob3dParent(o) => {
                dg_int(h, i64::from(o.parent));
            }
            TagView::Ob3dClone(o) => {
                dg_int(h, i64::from(o.clone));
            }
            TagView::Ob3dRelSurf(o) => {
                dg_int(h, i64::from(o.relsurf));
            }
            TagView::Ob3dTimeStamp(o) => {
                dg_float_view(h, &o.timestamp);
            }
            TagView::Ob3dCycle(o) => {
                dg_float_view(h, &o.start);
                dg_float_view(h, &o.length);
            }
            TagView::Ob3dInterpolation(o) => {
                dg_int(h, i64::from(o.status.0));
            }
            TagView::Ob3dTexture(o) => {
                dg_int(h, i64::from(o.texture));
            }
            TagView::Ob3dScript(o) => {
                dg_text(h, o.name);
            }
            TagView::VertPosition(o) => {
                for x in &o.position {
                    dg_float_view(h, x);
                }
            }
            TagView::VertVelocity(o) => {
                for x in &o.velocity {
                    dg_float_view(h, x);
                }
            }
            TagView::SplnBasis(o) => {
                dg_int(h, i64::from(o.basisnum.0));
            }
            TagView::SplnNurbOrder(o) => {
                dg_int(h, i64::from(o.order));
            }
            TagView::SplnTrimSurf(o) => {
                dg_int(h, i64::from(o.trimsurf));
            }
            TagView::SplnNurbKnots(o) => {
                dg_int(h, o.knots.len() as i64);
                for x in o.knots.iter() {
                    dg_float_view(h, &x);
                }
            }
            TagView::SplnNurbWeights(o) => {
                dg_int(h, o.weights.len() as i64);
                for x in o.weights.iter() {
                    dg_float_view(h, &x);
                }
            }
            TagView::PrimPoints(o) => {
                dg_int(h, o.points.len() as i64);
                for x in o.points.iter() {
                    dg_int(h, i64::from(x));
                }
            }
            TagView::PrimPolySmoothing(o) => {
                dg_int(h, i64::from(o.smoothing.0));
            }
            TagView::PrimSurfBasis(o) => {
                dg_int(h, i64::from(o.ubasis.0));
                dg_int(h, i64::from(o.vbasis.0));
            }
            TagView::PrimNurbOrder(o) => {
                dg_int(h, i64::from(o.uorder));
                dg_int(h, i64::from(o.vorder));
            }
            TagView::PrimContours(o) => {
                dg_int(h, i64::from(o.ucon));
                dg_int(h, i64::from(o.vcon));
            }
            TagView::PrimNurbKnots(o) => {
                dg_int(h, o.uknots.len() as i64);
                for x in o.uknots.iter() {
                    dg_float_view(h, &x);
                }
                dg_int(h, o.vknots.len() as i64);
                for x in o.vknots.iter() {
                    dg_float_view(h, &x);
                }
            }
            TagView::PrimNurbWeights(o) => {
                dg_int(h, o.weights.len() as i64);
                for x in o.weights.iter() {
                    dg_float_view(h, &x);
                }
            }
            TagView::PrimTextureSpace(o) => {
                dg_float_view(h, &o.umin);
                dg_float_view(h, &o.vmin);
                dg_float_view(h, &o.umax);
                dg_float_view(h, &o.vmax);
            }
            TagView::PrimPrism(o) => {
                dg_int(h, i64::from(o.hierindex));
            }
            TagView::PrimSurfaceRevolution(o) => {
                dg_int(h, i64::from(o.axis.0));
                dg_float_view(h, &o.anglerev);
            }
            TagView::PrimSemiInfiniteSpace(o) => {
                for x in &o.vec_1 {
                    dg_float_view(h, x);
                }
                for x in &o.vec_2 {
                    dg_float_view(h, x);
                }
            }
            TagView::PrimRiSphere(o) => {
                dg_float_view(h, &o.radius);
                dg_float_view(h, &o.zmin);
                dg_float_view(h, &o.zmax);
                dg_float_view(h, &o.thetamax);
            }
            TagView::PrimRiCone(o) => {
                dg_float_view(h, &o.radius);
                dg_float_view(h, &o.height);
                dg_float_view(h, &o.thetamax);
            }
            TagView::PrimRiDisk(o) => {
                dg_float_view(h, &o.radius);
                dg_float_view(h, &o.height);
                dg_float_view(h, &o.thetamax);
            }
            TagView::PrimRiCylinder(o) => {
                dg_float_view(h, &o.radius);
                dg_float_view(h, &o.zmin);
                dg_float_view(h, &o.zmax);
                dg_float_view(h, &o.thetamax);
            }
            TagView::PrimHyperboloid(o) => {
                for x in &o.point_1 {
                    dg_float_view(h, x);
                }
                for x in &o.point_2 {
                    dg_float_view(h, x);
                }
                dg_float_view(h, &o.thetamax);
            }
            TagView::PrimRiParaboloid(o) => {
                dg_float_view(h, &o.radiusmax);
                dg_float_view(h, &o.zmin);
                dg_float_view(h, &o.zmax);
                dg_float_view(h, &o.thetamax);
            }
            TagView::PrimRiTorus(o) => {
                dg_float_view(h, &o.majorrad);
                dg_float_view(h, &o.minorrad);
                dg_float_view(h, &o.phimin);
                dg_float_view(h, &o.phimax);
                dg_float_view(h, &o.thetamax);
            }
            TagView::HierType(o) => {
                dg_int(h, i64::from(o.type_.0));
            }
            TagView::HierCustomTypeName(o) => {
                dg_text(h, o.name);
            }
            TagView::HierHierStatus(o) => {
                dg_int(h, i64::from(o.status.0));
            }
            TagView::HierBoundingBox(o) => {
                for x in &o.low {
                    dg_float_view(h, x);
                }
                for x in &o.high {
                    dg_float_view(h, x);
                }
            }
            TagView::HierLampType(o) => {
                dg_int(h, i64::from(o.lamptype.0));
            }
            TagView::HierSize(o) => {
                for x in &o.size {
                    dg_float_view(h, x);
                }
            }
            TagView::HierShear(o) => {
                for x in &o.shear {
                    dg_float_view(h, x);
                }
            }
            TagView::HierLocalOrigin(o) => {
                for x in &o.locorig {
                    dg_float_view(h, x);
                }
            }
            TagView::HierVelocity(o) => {
                for x in &o.velocity {
                    dg_float_view(h, x);
                }
            }
            TagView::HierAxes(o) => {
                for x in &o.axes {
                    dg_float_view(h, x);
                }
            }
            TagView::HierYprAngles(o) => {
                for x in &o.yprang {
                    dg_float_view(h, x);
                }
            }
            TagView::HierXyzAngles(o) => {
                for x in &o.xyzang {
                    dg_float_view(h, x);
                }
            }
            TagView::HierTranslate(o) => {
                for x in &o.trans {
                    dg_float_view(h, x);
                }
            }
            TagView::HierRelYprAngles(o) => {
                for x in &o.yprang {
                    dg_float_view(h, x);
                }
            }
            TagView::HierRelXyzAngles(o) => {
                for x in &o.xyzang {
                    dg_float_view(h, x);
                }
            }
            TagView::ObsvObserverHierarchy(o) => {
                dg_int(h, i64::from(o.index));
            }
            TagView::ObsvTargetHierarchy(o) => {
                dg_int(h, i64::from(o.index));
            }
            TagView::ObsvObserver(o) => {
                for x in &o.observer {
                    dg_float_view(h, x);
                }
            }
            TagView::ObsvTarget(o) => {
                for x in &o.target {
                    dg_float_view(h, x);
                }
            }
            TagView::ObsvDistance(o) => {
                for x in &o.distance {
                    dg_float_view(h, x);
                }
            }
            TagView::ObsvOrientation(o) => {
                for x in &o.yprang {
                    dg_float_view(h, x);
                }
            }
            TagView::ObsvTilt(o) => {
                dg_float_view(h, &o.tilt);
            }
            TagView::ObsvFieldOfView(o) => {
                dg_float_view(h, &o.fieldofview);
            }
            TagView::ObsvRecordingMedium(o) => {
                dg_float_view(h, &o.recwidth);
                dg_float_view(h, &o.recheight);
            }
            TagView::ObsvFocalLength(o) => {
                dg_float_view(h, &o.focal_length);
            }
            TagView::ObsvAperture(o) => {
                dg_float_view(h, &o.aperture);
            }
            TagView::ObsvStopNumber(o) => {
                dg_float_view(h, &o.stopnum);
            }
            TagView::ObsvShutterSpeed(o) => {
                dg_float_view(h, &o.shutspeed);
            }
            TagView::ObsvSeparation(o) => {
                dg_float_view(h, &o.separation);
            }
            TagView::DispWindowParms(o) => {
                dg_int(h, i64::from(o.left));
                dg_int(h, i64::from(o.top));
                dg_int(h, i64::from(o.width));
                dg_int(h, i64::from(o.height));
            }
            TagView::DispViewStatus(o) => {
                dg_int(h, i64::from(o.viewstatus.0));
            }
            TagView::DispFrameRate(o) => {
                dg_float_view(h, &o.framerate);
            }
            TagView::BackGroundTexture(o) => {
                dg_int(h, i64::from(o.texindex));
            }
            TagView::BackSkyTexture(o) => {
                dg_int(h, i64::from(o.texindex));
            }
            TagView::BackEnviroTexture(o) => {
                dg_int(h, i64::from(o.texindex));
            }
            TagView::AttrColourSize(o) => {
                dg_int(h, i64::from(o.cols));
            }
            TagView::AttrDiffuse(o) => {
                dg_int(h, o.diffuse.len() as i64);
                for x in o.diffuse.iter() {
                    dg_float_view(h, &x);
                }
            }
            TagView::AttrReflect(o) => {
                dg_int(h, o.reflect.len() as i64);
                for x in o.reflect.iter() {
                    dg_float_view(h, &x);
                }
            }
            TagView::AttrTransmit(o) => {
                dg_int(h, o.transmit.len() as i64);
                for x in o.transmit.iter() {
                    dg_float_view(h, &x);
                }
            }
            TagView::AttrAmbient(o) => {
                dg_int(h, o.ambient.len() as i64);
                for x in o.ambient.iter() {
                    dg_float_view(h, &x);
                }
            }
            TagView::AttrIllumin(o) => {
                dg_int(h, o.illumin.len() as i64);
                for x in o.illumin.iter() {
                    dg_float_view(h, &x);
                }
            }
            TagView::AttrOpacity(o) => {
                dg_float_view(h, &o.opacity);
            }
            TagView::AttrIndexRefract(o) => {
                dg_int(h, o.indexref.len() as i64);
                for x in o.indexref.iter() {
                    dg_float_view(h, &x);
                }
            }
            TagView::AttrSpecHighLight(o) => {
                dg_float_view(h, &o.specularpercent);
                dg_float_view(h, &o.roughness);
            }
            TagView::AttrPhongHighLight(o) => {
                dg_float_view(h, &o.phongpercent);
                dg_float_view(h, &o.phongsize);
            }
            TagView::AttrHighlightColour(o) => {
                dg_int(h, o.highlight.len() as i64);
                for x in o.highlight.iter() {
                    dg_float_view(h, &x);
                }
            }
            TagView::AttrLightIntensity(o) => {
                dg_float_view(h, &o.intensity);
            }
            TagView::AttrLightDirection(o) => {
                for x in &o.dir {
                    dg_float_view(h, x);
                }
            }
            TagView::AttrConeLight(o) => {
                dg_float_view(h, &o.coneangle);
                dg_float_view(h, &o.conedeltaangle);
                dg_float_view(h, &o.beamdistrib);
            }
            TagView::AttrAreaLight(o) => {
                dg_int(h, i64::from(o.width));
                dg_int(h, i64::from(o.height));
            }
            TagView::AttrFog(o) => {
                dg_int(h, o.col.len() as i64);
                for x in o.col.iter() {
                    dg_float_view(h, &x);
                }
                dg_float_view(h, &o.mindist);
            }
            TagView::AttrDepthCue(o) => {
                dg_int(h, o.col.len() as i64);
                for x in o.col.iter() {
                    dg_float_view(h, &x);
                }
                dg_float_view(h, &o.mindist);
                dg_float_view(h, &o.maxdist);
            }
            TagView::AttrEnvironIllumin(o) => {
                dg_int(h, o.illum.len() as i64);
                for x in o.illum.iter() {
                    dg_float_view(h, &x);
                }
            }
            TagView::AttrEnvIndexRefract(o) => {
                dg_float_view(h, &o.index);
            }
            TagView::TxtrDefault(o) => {
                dg_int(h, i64::from(o.attindex));
            }
            TagView::TxtrRenderType(o) => {
                dg_int(h, i64::from(o.rendertype.0));
            }
            TagView::TxtrSpace(o) => {
                dg_int(h, i64::from(o.size));
            }
            TagView::TxtrBoundingBox(o) => {
                dg_int(h, o.low.len() as i64);
                for x in o.low.iter() {
                    dg_float_view(h, &x);
                }
                dg_int(h, o.high.len() as i64);
                for x in o.high.iter() {
                    dg_float_view(h, &x);
                }
            }
            TagView::TxtrCenter(o) => {
                dg_int(h, o.cen.len() as i64);
                for x in o.cen.iter() {
                    dg_float_view(h, &x);
                }
            }
            TagView::TxtrBitMap(o) => {
                dg_text(h, o.name);
                dg_int(h, i64::from(o.channel));
            }
            TagView::TxtrChecker(o) => {
                dg_int(h, o.scale.len() as i64);
                for x in o.scale.iter() {
                    dg_float_view(h, &x);
                }
                for x in o.att {
                    dg_int(h, i64::from(x));
                }
            }
            TagView::TxtrGradient(o) => {
                dg_int(h, o.att.len() as i64);
                for x in o.att.iter() {
                    dg_int(h, i64::from(x));
                }
            }
            TagView::TxtrBrick(o) => {
                dg_float_view(h, &o.mortscale);
                dg_int(h, o.scale.len() as i64);
                for x in o.scale.iter() {
                    dg_float_view(h, &x);
                }
                for x in o.attindex {
                    dg_int(h, i64::from(x));
                }
            }
            TagView::TxtrWood(o) => {
                dg_float_view(h, &o.ringscale);
                dg_int(h, i64::from(o.lightcolour));
                dg_int(h, i64::from(o.darkcolour));
            }
            TagView::TxtrWave(o) => {
                dg_int(h, i64::from(o.displacement));
                dg_float_view(h, &o.phase);
                dg_float_view(h, &o.amplitude);
                dg_float_view(h, &o.wavelength);
                dg_float_view(h, &o.damping);
            }
            TagView::TxtrBumpMap(o) => {
                dg_float_view(h, &o.minheight);
                dg_float_view(h, &o.maxheight);
            }
            _ => {}
        }
    }
}

fn dgd_pref(h: &mut u64, o: &crate::model::PrefChunk) {
    dg_text(h, o.prefs.as_bytes());
}

fn dgv_pref(h: &mut u64, o: &PrefChunkView<'_>) {
    dg_text(h, o.prefs);
}

fn dgd_macr(h: &mut u64, o: &crate::model::MacrRecord) {
    dg_text(h, o.name.as_bytes());
    dg_text(h, o.macro_.as_bytes());
}

fn dgv_macr(h: &mut u64, o: &MacrRecordView<'_>) {
    dg_text(h, o.name);
    dg_text(h, o.macro_);
}

fn dgd_sbas(h: &mut u64, o: &crate::model::SbasRecord) {
    dg_int(h, i64::from(o.basisnum.0));
    dg_int(h, i64::from(o.step));
    for x in &o.basis {
        dg_float_doc(h, x);
    }
}

fn dgv_sbas(h: &mut u64, o: &SbasRecordView<'_>) {
    dg_int(h, i64::from(o.basisnum.0));
    dg_int(h, i64::from(o.step));
    for x in &o.basis {
        dg_float_view(h, x);
    }
}

fn dgd_trgb(h: &mut u64, o: &crate::model::TrgbRecord) {
    dg_int(h, o.to_rgb.len() as i64);
    for x in &o.to_rgb {
        dg_float_doc(h, x);
    }
}

fn dgv_trgb(h: &mut u64, o: &TrgbRecordView<'_>) {
    dg_int(h, o.to_rgb.len() as i64);
    for x in o.to_rgb.iter() {
        dg_float_view(h, &x);
    }
}

fn dgd_vert(h: &mut u64, o: &crate::model::VertRecord) {
    dg_tags_doc(h, &o.tags);
}

fn dgv_vert(h: &mut u64, o: &VertRecordView<'_>) {
    dg_tags_view(h, &o.tags);
}

fn dgd_edge(h: &mut u64, o: &crate::model::EdgeRecord) {
    for x in o.points {
        dg_int(h, i64::from(x));
    }
    dg_tags_doc(h, &o.tags);
}

fn dgv_edge(h: &mut u64, o: &EdgeRecordView<'_>) {
    for x in o.points {
        dg_int(h, i64::from(x));
    }
    dg_tags_view(h, &o.tags);
}

fn dgd_spln(h: &mut u64, o: &crate::model::SplnRecord) {
    dg_int(h, o.points.len() as i64);
    for &x in &o.points {
        dg_int(h, i64::from(x));
    }
    dg_tags_doc(h, &o.tags);
}

fn dgv_spln(h: &mut u64, o: &SplnRecordView<'_>) {
    dg_int(h, o.points.len() as i64);
    for x in o.points.iter() {
        dg_int(h, i64::from(x));
    }
    dg_tags_view(h, &o.tags);
}

fn dgd_prim(h: &mut u64, o: &crate::model::PrimRecord) {
    dg_tags_doc(h, &o.tags);
}

fn dgv_prim(h: &mut u64, o: &PrimRecordView<'_>) {
    dg_tags_view(h, &o.tags);
}

fn dgd_hier(h: &mut u64, o: &crate::model::HierRecord) {
    dg_tags_doc(h, &o.tags);
}

fn dgv_hier(h: &mut u64, o: &HierRecordView<'_>) {
    dg_tags_view(h, &o.tags);
}

fn dgd_attr(h: &mut u64, o: &crate::model::AttrRecord) {
    dg_tags_doc(h, &o.tags);
}

fn dgv_attr(h: &mut u64, o: &AttrRecordView<'_>) {
    dg_tags_view(h, &o.tags);
}

fn dgd_txtr(h: &mut u64, o: &crate::model::TxtrRecord) {
    dg_text(h, o.name.as_bytes());
    dg_tags_doc(h, &o.tags);
}

fn dgv_txtr(h: &mut u64, o: &TxtrRecordView<'_>) {
    dg_text(h, o.name);
    dg_tags_view(h, &o.tags);
}

fn dgd_back(h: &mut u64, o: &crate::model::BackChunk) {
    dg_tags_doc(h, &o.tags);
}

fn dgv_back(h: &mut u64, o: &BackChunkView<'_>) {
    dg_tags_view(h, &o.tags);
}

fn dgd_obsv(h: &mut u64, o: &crate::model::ObsvRecord) {
    dg_tags_doc(h, &o.tags);
}

fn dgv_obsv(h: &mut u64, o: &ObsvRecordView<'_>) {
    dg_tags_view(h, &o.tags);
}

fn dgd_disp(h: &mut u64, o: &crate::model::DispRecord) {
    dg_tags_doc(h, &o.tags);
}

fn dgv_disp(h: &mut u64, o: &DispRecordView<'_>) {
    dg_tags_view(h, &o.tags);
}

/// A digest of every value of a decoded document, in order: the same as
/// [`View::digest`] for the file it was decoded from.
pub fn digest_of(doc: &Document) -> u64 {
    let mut h = DIGEST_START;
    for c in &doc.chunks {
        match c {
            Chunk::Pref(o) => {
                dg_bytes(&mut h, b"PREF");
                dgd_pref(&mut h, o);
            }
            Chunk::Macr(o) => {
                dg_bytes(&mut h, b"MACR");
                dg_int(&mut h, o.records.len() as i64);
                for rec in &o.records {
                    dgd_macr(&mut h, rec);
                }
            }
            Chunk::Sbas(o) => {
                dg_bytes(&mut h, b"SBAS");
                dg_int(&mut h, o.records.len() as i64);
                for rec in &o.records {
                    dgd_sbas(&mut h, rec);
                }
            }
            Chunk::Trgb(o) => {
                dg_bytes(&mut h, b"TRGB");
                dg_int(&mut h, o.records.len() as i64);
                for rec in &o.records {
                    dgd_trgb(&mut h, rec);
                }
            }
            Chunk::Vert(o) => {
                dg_bytes(&mut h, b"VERT");
                dg_int(&mut h, o.records.len() as i64);
                for rec in &o.records {
                    dgd_vert(&mut h, rec);
                }
            }
            Chunk::Edge(o) => {
                dg_bytes(&mut h, b"EDGE");
                dg_int(&mut h, o.records.len() as i64);
                for rec in &o.records {
                    dgd_edge(&mut h, rec);
                }
            }
            Chunk::Spln(o) => {
                dg_bytes(&mut h, b"SPLN");
                dg_int(&mut h, o.records.len() as i64);
                for rec in &o.records {
                    dgd_spln(&mut h, rec);
                }
            }
            Chunk::Prim(o) => {
                dg_bytes(&mut h, b"PRIM");
                dg_int(&mut h, o.records.len() as i64);
                for rec in &o.records {
                    dgd_prim(&mut h, rec);
                }
            }
            Chunk::Hier(o) => {
                dg_bytes(&mut h, b"HIER");
                dg_int(&mut h, o.records.len() as i64);
                for rec in &o.records {
                    dgd_hier(&mut h, rec);
                }
            }
            Chunk::Attr(o) => {
                dg_bytes(&mut h, b"ATTR");
                dg_int(&mut h, o.records.len() as i64);
                for rec in &o.records {
                    dgd_attr(&mut h, rec);
                }
            }
            Chunk::Txtr(o) => {
                dg_bytes(&mut h, b"TXTR");
                dg_int(&mut h, o.records.len() as i64);
                for rec in &o.records {
                    dgd_txtr(&mut h, rec);
                }
            }
            Chunk::Back(o) => {
                dg_bytes(&mut h, b"BACK");
                dgd_back(&mut h, o);
            }
            Chunk::Obsv(o) => {
                dg_bytes(&mut h, b"OBSV");
                dg_int(&mut h, o.records.len() as i64);
                for rec in &o.records {
                    dgd_obsv(&mut h, rec);
                }
            }
            Chunk::Disp(o) => {
                dg_bytes(&mut h, b"DISP");
                dg_int(&mut h, o.records.len() as i64);
                for rec in &o.records {
                    dgd_disp(&mut h, rec);
                }
            }
            Chunk::Raw(raw) => {
                dg_bytes(&mut h, &raw.id);
                dg_int(&mut h, raw.data.len() as i64);
                dg_bytes(&mut h, &raw.data);
            }
        }
    }
    h
}
