// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
//! Constants of the schema: tag values, enums and flags.

/// Every tag's 32-bit value (base + offset, R15).
pub mod tag {
    /// OB3D_Name: name of entity (not null terminated)
    pub const OB3D_NAME: u32 = 0x0000_0000;
    /// OB3D_Parent: index to parent entity
    pub const OB3D_PARENT: u32 = 0x0000_0001;
    /// OB3D_Clone: index to clone entity
    pub const OB3D_CLONE: u32 = 0x0000_0002;
    /// OB3D_RelSurf: index to the related surface (the source prints 'index to clone
    /// entity')
    pub const OB3D_REL_SURF: u32 = 0x0000_0003;
    /// OB3D_TimeStamp: timestamp for tags that follow
    pub const OB3D_TIME_STAMP: u32 = 0x0000_0004;
    /// OB3D_Cycle: start and length of cycle
    pub const OB3D_CYCLE: u32 = 0x0000_0005;
    /// OB3D_Interpolation: interpolate parameters to next key-frame
    pub const OB3D_INTERPOLATION: u32 = 0x0000_0006;
    /// OB3D_Texture: index to entity's texture
    pub const OB3D_TEXTURE: u32 = 0x0000_0007;
    /// OB3D_Script: name of script
    pub const OB3D_SCRIPT: u32 = 0x0000_0008;
    /// VERT_Position: position of vertex at the indicated key-frame
    pub const VERT_POSITION: u32 = 0x0001_0000;
    /// VERT_Velocity: velocity of vertex at the indicated key-frame
    pub const VERT_VELOCITY: u32 = 0x0001_0001;
    /// SPLN_Basis: index to basis matrix for cubic spline
    pub const SPLN_BASIS: u32 = 0x0002_0000;
    /// SPLN_NURB_Order: order of NURB
    pub const SPLN_NURB_ORDER: u32 = 0x0002_0001;
    /// SPLN_TrimSurf: index to surface that this spline trims
    pub const SPLN_TRIM_SURF: u32 = 0x0002_0002;
    /// SPLN_NURBKnots: array of knot values for NURB
    pub const SPLN_NURB_KNOTS: u32 = 0x0002_0003;
    /// SPLN_NURBWeights: array of weights for control points
    pub const SPLN_NURB_WEIGHTS: u32 = 0x0002_0004;
    /// PRIM_Points: array of control point indices (for NURB and bicubic surfaces, numpts
    /// = upts*vpts where there are vpts rows of upts indices)
    pub const PRIM_POINTS: u32 = 0x0003_0000;
    /// PRIM_PolySmoothing: The smoothing variable describes the type of normal smoothing
    /// to use when rendering polygons.
    pub const PRIM_POLY_SMOOTHING: u32 = 0x0003_0001;
    /// PRIM_SurfBasis: basis index for u and v direction
    pub const PRIM_SURF_BASIS: u32 = 0x0003_1000;
    /// PRIM_NURBOrder: order of NURB for both u and v directions
    pub const PRIM_NURB_ORDER: u32 = 0x0003_1001;
    /// PRIM_Contours: contours for both u and v direction
    pub const PRIM_CONTOURS: u32 = 0x0003_1002;
    /// PRIM_NURBKnots: NURB knots for both u and v direction
    pub const PRIM_NURB_KNOTS: u32 = 0x0003_1003;
    /// PRIM_NURBWeights: array of weights for control points (the source sizes it
    /// numupts*numvpts)
    pub const PRIM_NURB_WEIGHTS: u32 = 0x0003_1004;
    /// PRIM_TextureSpace: Mapping limits in texture space
    pub const PRIM_TEXTURE_SPACE: u32 = 0x0003_1005;
    /// PRIM_RectangularSolid: rectangular solid; orientation/size/position determined by
    /// parent hierarchy
    pub const PRIM_RECTANGULAR_SOLID: u32 = 0x0003_2000;
    /// PRIM_Ellipsoid: ellipsoid; orientation/size/position determined by parent
    /// hierarchy
    pub const PRIM_ELLIPSOID: u32 = 0x0003_2001;
    /// PRIM_Prism: extrusion of any contour by a specified length: index to hierarchy
    /// containing the contour and parent hierarchy determines the size
    pub const PRIM_PRISM: u32 = 0x0003_2002;
    /// PRIM_SurfaceRevolution: a contour spun around a specific axis
    pub const PRIM_SURFACE_REVOLUTION: u32 = 0x0003_2003;
    /// PRIM_SemiInfiniteSpace: a plane whose normal (right hand rule) defines the
    /// direction in which the space extends
    pub const PRIM_SEMI_INFINITE_SPACE: u32 = 0x0003_2004;
    /// PRIM_RiSphere: sphere primitive ala RenderMan (for details the source refers to
    /// pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)
    pub const PRIM_RI_SPHERE: u32 = 0x0003_2005;
    /// PRIM_RiCone: cone primitive ala RenderMan (for details the source refers to pp.
    /// 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)
    pub const PRIM_RI_CONE: u32 = 0x0003_2006;
    /// PRIM_RiDisk: disk primitive ala RenderMan (for details the source refers to pp.
    /// 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)
    pub const PRIM_RI_DISK: u32 = 0x0003_2007;
    /// PRIM_RiCylinder: cylinder primitive ala RenderMan (for details the source refers
    /// to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)
    pub const PRIM_RI_CYLINDER: u32 = 0x0003_2008;
    /// PRIM_Hyperboloid: hyperboloid primitive ala RenderMan (for details the source
    /// refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)
    pub const PRIM_HYPERBOLOID: u32 = 0x0003_2009;
    /// PRIM_RiParaboloid: paraboloid primitive ala RenderMan (the source prints 'cylinder
    /// primitive') (for details the source refers to pp. 62-63 of the RenderMan Companion
    /// by Steve Upstill, Addison Wesley)
    pub const PRIM_RI_PARABOLOID: u32 = 0x0003_200A;
    /// PRIM_RiTorus: torus primitive ala RenderMan (the source prints 'cylinder
    /// primitive') (for details the source refers to pp. 62-63 of the RenderMan Companion
    /// by Steve Upstill, Addison Wesley)
    pub const PRIM_RI_TORUS: u32 = 0x0003_200B;
    /// HIER_Type: type of hierarchy
    pub const HIER_TYPE: u32 = 0x0004_0000;
    /// HIER_CustomTypeName: name of custom hierarchy type (not null terminated)
    pub const HIER_CUSTOM_TYPE_NAME: u32 = 0x0004_0001;
    /// HIER_HierStatus: status of hierarchy
    pub const HIER_HIER_STATUS: u32 = 0x0004_0002;
    /// HIER_BoundingBox: bounding box of hierarchy
    pub const HIER_BOUNDING_BOX: u32 = 0x0004_0003;
    /// HIER_LampType: lamp type/behaviour
    pub const HIER_LAMP_TYPE: u32 = 0x0004_0004;
    /// HIER_Size: size of axes
    pub const HIER_SIZE: u32 = 0x0004_0005;
    /// HIER_Shear: size of shear components: 0 - X-axis Y-component, 1 - X-axis
    /// Z-component, 2 - Y-axis X-component, 3 - Y-axis Z-component, 4 - Z-axis
    /// X-component, 5 - Z-axis Y-component
    pub const HIER_SHEAR: u32 = 0x0004_0006;
    /// HIER_LocalOrigin: position wrt. parent's space
    pub const HIER_LOCAL_ORIGIN: u32 = 0x0004_0007;
    /// HIER_Velocity: velocity wrt. parent's space
    pub const HIER_VELOCITY: u32 = 0x0004_0008;
    /// HIER_Axes: normalized axes: row 0 - X axis, row 1 - Y axis, row 2 - Z axis
    pub const HIER_AXES: u32 = 0x0004_0009;
    /// HIER_YPRAngles: angles for yaw, pitch and roll
    pub const HIER_YPR_ANGLES: u32 = 0x0004_000A;
    /// HIER_XYZAngles: angles for X, Y and Z-axis rotations in this order
    pub const HIER_XYZ_ANGLES: u32 = 0x0004_000B;
    /// HIER_Translate: translate last local origin using this vector
    pub const HIER_TRANSLATE: u32 = 0x0004_000C;
    /// HIER_RelYPRAngles: relative angles for yaw, pitch and roll from last key-frame
    pub const HIER_REL_YPR_ANGLES: u32 = 0x0004_000D;
    /// HIER_RelXYZAngles: relative angles for X, Y and Z-axis rotations in this order
    /// from last key-frame
    pub const HIER_REL_XYZ_ANGLES: u32 = 0x0004_000E;
    /// OBSV_ObserverHierarchy: index to observer hierarchy
    pub const OBSV_OBSERVER_HIERARCHY: u32 = 0x0005_0000;
    /// OBSV_TargetHierarchy: index to target hierarchy
    pub const OBSV_TARGET_HIERARCHY: u32 = 0x0005_0001;
    /// OBSV_Observer: location of observer/camera
    pub const OBSV_OBSERVER: u32 = 0x0005_0002;
    /// OBSV_Target: location of target
    pub const OBSV_TARGET: u32 = 0x0005_0003;
    /// OBSV_Distance: distance to focal plane
    pub const OBSV_DISTANCE: u32 = 0x0005_0004;
    /// OBSV_Orientation: angles for yaw, pitch and roll of camera
    pub const OBSV_ORIENTATION: u32 = 0x0005_0005;
    /// OBSV_Tilt: tilt angle of camera
    pub const OBSV_TILT: u32 = 0x0005_0006;
    /// OBSV_FieldofView: field of view, in ANGLEUNITS (the source repeats
    /// OBSV_Separation's 'FLOAT separation; separation (for stereo)')
    pub const OBSV_FIELD_OF_VIEW: u32 = 0x0005_0007;
    /// OBSV_RecordingMedium: width/height of recording medium ie. 35mm film, CCD, etc.
    pub const OBSV_RECORDING_MEDIUM: u32 = 0x0005_0008;
    /// OBSV_FocalLength: focal length of lens : mm
    pub const OBSV_FOCAL_LENGTH: u32 = 0x0005_0009;
    /// OBSV_Aperture: size of aperture in mm
    pub const OBSV_APERTURE: u32 = 0x0005_000A;
    /// OBSV_StopNumber: stop number
    pub const OBSV_STOP_NUMBER: u32 = 0x0005_000B;
    /// OBSV_ShutterSpeed: shutter speed
    pub const OBSV_SHUTTER_SPEED: u32 = 0x0005_000C;
    /// OBSV_Separation: view separation (for stereoscopic views)
    pub const OBSV_SEPARATION: u32 = 0x0005_000D;
    /// DISP_WindowParms: parameters of windows in virtual screen coordinates
    pub const DISP_WINDOW_PARMS: u32 = 0x0006_0000;
    /// DISP_ViewStatus: status of display
    pub const DISP_VIEW_STATUS: u32 = 0x0006_0001;
    /// DISP_FrameRate: framerate in display
    pub const DISP_FRAME_RATE: u32 = 0x0006_0002;
    /// BACK_GroundTexture: index to ground texture
    pub const BACK_GROUND_TEXTURE: u32 = 0x0007_0000;
    /// BACK_SkyTexture: index to sky texture
    pub const BACK_SKY_TEXTURE: u32 = 0x0007_0001;
    /// BACK_EnviroTexture: index to environment texture
    pub const BACK_ENVIRO_TEXTURE: u32 = 0x0007_0002;
    /// ATTR_ColourSize: number of colour components for attribute
    pub const ATTR_COLOUR_SIZE: u32 = 0x0008_0000;
    /// ATTR_Diffuse: diffuse colour components
    pub const ATTR_DIFFUSE: u32 = 0x0008_0001;
    /// ATTR_Reflect: reflected colour components
    pub const ATTR_REFLECT: u32 = 0x0008_0002;
    /// ATTR_Transmit: transmitted colour components
    pub const ATTR_TRANSMIT: u32 = 0x0008_0003;
    /// ATTR_Ambient: ambient colour components
    pub const ATTR_AMBIENT: u32 = 0x0008_0004;
    /// ATTR_Illumin: illuminated colour components
    pub const ATTR_ILLUMIN: u32 = 0x0008_0005;
    /// ATTR_Opacity: opacity (the source repeats 'illuminated colour components')
    pub const ATTR_OPACITY: u32 = 0x0008_0006;
    /// ATTR_IndexRefract: indices of refraction for each colour components
    pub const ATTR_INDEX_REFRACT: u32 = 0x0008_0007;
    /// ATTR_SpecHighLight: parameters for specular highlights
    pub const ATTR_SPEC_HIGH_LIGHT: u32 = 0x0008_1000;
    /// ATTR_PhongHighLight: parameters for Phong highlights
    pub const ATTR_PHONG_HIGH_LIGHT: u32 = 0x0008_1001;
    /// ATTR_HighlightColour: highlight colour components
    pub const ATTR_HIGHLIGHT_COLOUR: u32 = 0x0008_1002;
    /// ATTR_LightIntensity: intensity of light source
    pub const ATTR_LIGHT_INTENSITY: u32 = 0x0008_2000;
    /// ATTR_LightDirection: direction of light source
    pub const ATTR_LIGHT_DIRECTION: u32 = 0x0008_2001;
    /// ATTR_ConeLight: parameters for conic light source
    pub const ATTR_CONE_LIGHT: u32 = 0x0008_2002;
    /// ATTR_AreaLight: sample grid size for area light source
    pub const ATTR_AREA_LIGHT: u32 = 0x0008_2003;
    /// ATTR_Fog: fog parameters: fog colours and distance to start fog
    pub const ATTR_FOG: u32 = 0x0008_301F;
    /// ATTR_DepthCue: depth cue parameters: min. and max. distance over which depth
    /// cueing will occur
    pub const ATTR_DEPTH_CUE: u32 = 0x0008_3020;
    /// ATTR_EnvironIllumin: ambient illumination color components
    pub const ATTR_ENVIRON_ILLUMIN: u32 = 0x0008_3021;
    /// ATTR_EnvIndexRefract: index of refraction of the environment
    pub const ATTR_ENV_INDEX_REFRACT: u32 = 0x0008_3022;
    /// TXTR_Default: index to default attribute: serves as a base attribute to provide
    /// defaults to values not modified by additional texture tags
    pub const TXTR_DEFAULT: u32 = 0x0009_0000;
    /// TXTR_RenderType: tags following this one will define textures for the specified
    /// type of rendering
    pub const TXTR_RENDER_TYPE: u32 = 0x0009_0001;
    /// TXTR_Space: the size of texture space
    pub const TXTR_SPACE: u32 = 0x0009_0002;
    /// TXTR_BoundingBox: bounding box of n-dimensional texture space
    pub const TXTR_BOUNDING_BOX: u32 = 0x0009_0003;
    /// TXTR_Center: limits of n-dimensional texture space
    pub const TXTR_CENTER: u32 = 0x0009_0004;
    /// TXTR_BitMap: bitmap texture
    pub const TXTR_BIT_MAP: u32 = 0x0009_0005;
    /// TXTR_Checker: checker texture
    pub const TXTR_CHECKER: u32 = 0x0009_1000;
    /// TXTR_Gradient: gradient texture
    pub const TXTR_GRADIENT: u32 = 0x0009_1001;
    /// TXTR_Brick: brick texture
    pub const TXTR_BRICK: u32 = 0x0009_1002;
    /// TXTR_Wood: wood texture: indices to attributes for light-coloured wood, dark-
    /// coloured wood and base attributes
    pub const TXTR_WOOD: u32 = 0x0009_1003;
    /// TXTR_Wave: wave normal mapping
    pub const TXTR_WAVE: u32 = 0x0009_2000;
    /// TXTR_BumpMap: bump map texture (requires TXTR_BitMap tag to precede it)
    pub const TXTR_BUMP_MAP: u32 = 0x0009_2001;
}

/// OB3D_Interpolation (flags): Possible status flags of OB3D_Interpolation: interpolate
/// parameters to next key-frame.
///
/// A value the schema does not name is kept as it is (a file may hold one), and `name()`
/// is then `None`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Ob3dInterpolationFlags(pub u32);

impl Ob3dInterpolationFlags {
    /// spline parameters to next key-frame using positions and velocities
    pub const PVSPLINE: Ob3dInterpolationFlags = Ob3dInterpolationFlags(0x0008);
    /// spline parameters to next key-frame using positions only
    pub const PSPLINE: Ob3dInterpolationFlags = Ob3dInterpolationFlags(0x0004);
    /// linearly interpolate parameters to next key-frame
    pub const LINEAR: Ob3dInterpolationFlags = Ob3dInterpolationFlags(0x0002);
    /// turn off
    pub const OFF: Ob3dInterpolationFlags = Ob3dInterpolationFlags(0x0001);

    /// The schema's name for this value (one flag or none); `None` for a value it does not name.
    pub fn name(self) -> Option<&'static str> {
        match self.0 {
            0x0008 => Some("PVSPLINE"),
            0x0004 => Some("PSPLINE"),
            0x0002 => Some("LINEAR"),
            0x0001 => Some("OFF"),
            _ => None,
        }
    }

    /// Whether every bit of `flag` is set.
    pub fn contains(self, flag: Ob3dInterpolationFlags) -> bool {
        self.0 & flag.0 == flag.0
    }
}

impl core::ops::BitOr for Ob3dInterpolationFlags {
    type Output = Ob3dInterpolationFlags;

    fn bitor(self, other: Ob3dInterpolationFlags) -> Ob3dInterpolationFlags {
        Ob3dInterpolationFlags(self.0 | other.0)
    }
}

impl core::fmt::Debug for Ob3dInterpolationFlags {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self.name() {
            Some(name) => write!(f, "Ob3dInterpolationFlags::{}", name),
            None => write!(f, "Ob3dInterpolationFlags({:#x})", self.0),
        }
    }
}

/// HIER_Type (enum): Type of hierarchy. Currently, the following types are supported.
///
/// A value the schema does not name is kept as it is (a file may hold one), and `name()`
/// is then `None`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct HierTypeEnum(pub u32);

impl HierTypeEnum {
    /// empty
    pub const HT_EMPTY: HierTypeEnum = HierTypeEnum(0);
    /// path
    pub const HT_PATH: HierTypeEnum = HierTypeEnum(1);
    /// object defined using vertices
    pub const HT_OBJECT: HierTypeEnum = HierTypeEnum(2);
    /// object defined using PRIMitives
    pub const HT_CSGOBJECT: HierTypeEnum = HierTypeEnum(4);
    /// lamp and possibly objects (for compatibility with existing software)
    pub const HT_LAMP: HierTypeEnum = HierTypeEnum(5);
    /// custom object (type name supplied with tag)
    pub const HT_CUSTOM: HierTypeEnum = HierTypeEnum(6);
    /// objects for internal use only
    pub const HT_SYSOBJECTS: HierTypeEnum = HierTypeEnum(10);

    /// The schema's name for this value; `None` for a value it does not name.
    pub fn name(self) -> Option<&'static str> {
        match self.0 {
            0 => Some("HT_EMPTY"),
            1 => Some("HT_PATH"),
            2 => Some("HT_OBJECT"),
            4 => Some("HT_CSGOBJECT"),
            5 => Some("HT_LAMP"),
            6 => Some("HT_CUSTOM"),
            10 => Some("HT_SYSOBJECTS"),
            _ => None,
        }
    }
}

impl core::fmt::Debug for HierTypeEnum {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self.name() {
            Some(name) => write!(f, "HierTypeEnum::{}", name),
            None => write!(f, "HierTypeEnum({:#x})", self.0),
        }
    }
}

/// HIER_HierStatus (flags): Status of hierarchy.
///
/// A value the schema does not name is kept as it is (a file may hold one), and `name()`
/// is then `None`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct HierStatusFlags(pub u32);

impl HierStatusFlags {
    /// draw object during operation
    pub const HEEDGES: HierStatusFlags = HierStatusFlags(0x8000);
    /// draw extent during operation
    pub const HEEXTENT: HierStatusFlags = HierStatusFlags(0x4000);
    /// draw object when refreshing
    pub const HNEDGES: HierStatusFlags = HierStatusFlags(0x2000);
    /// draw extent when refreshing
    pub const HNEXTENT: HierStatusFlags = HierStatusFlags(0x1000);
    /// object Boolean OR
    pub const HUNION: HierStatusFlags = HierStatusFlags(0x0040);
    /// object Boolean AND
    pub const HINTERSECT: HierStatusFlags = HierStatusFlags(0x0020);
    /// object subtract
    pub const HSUB: HierStatusFlags = HierStatusFlags(0x0010);
    /// object/hierarchy is off in editor
    pub const HOFF: HierStatusFlags = HierStatusFlags(0x0008);
    /// object surface trim curve points are editable
    pub const HTPEDIT: HierStatusFlags = HierStatusFlags(0x0004);
    /// object surface control points are editable
    pub const HEDIT: HierStatusFlags = HierStatusFlags(0x0002);
    /// object is selected
    pub const HSELECT: HierStatusFlags = HierStatusFlags(0x0001);

    /// The schema's name for this value (one flag or none); `None` for a value it does not name.
    pub fn name(self) -> Option<&'static str> {
        match self.0 {
            0x8000 => Some("HEEDGES"),
            0x4000 => Some("HEEXTENT"),
            0x2000 => Some("HNEDGES"),
            0x1000 => Some("HNEXTENT"),
            0x0040 => Some("HUNION"),
            0x0020 => Some("HINTERSECT"),
            0x0010 => Some("HSUB"),
            0x0008 => Some("HOFF"),
            0x0004 => Some("HTPEDIT"),
            0x0002 => Some("HEDIT"),
            0x0001 => Some("HSELECT"),
            _ => None,
        }
    }

    /// Whether every bit of `flag` is set.
    pub fn contains(self, flag: HierStatusFlags) -> bool {
        self.0 & flag.0 == flag.0
    }
}

impl core::ops::BitOr for HierStatusFlags {
    type Output = HierStatusFlags;

    fn bitor(self, other: HierStatusFlags) -> HierStatusFlags {
        HierStatusFlags(self.0 | other.0)
    }
}

impl core::fmt::Debug for HierStatusFlags {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self.name() {
            Some(name) => write!(f, "HierStatusFlags::{}", name),
            None => write!(f, "HierStatusFlags({:#x})", self.0),
        }
    }
}

/// HIER_LampType (enum): Lamp type/behaviour.
///
/// A value the schema does not name is kept as it is (a file may hold one), and `name()`
/// is then `None`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct HierLampTypeEnum(pub u16);

impl HierLampTypeEnum {
    /// directional light source
    pub const DIRECTIONAL: HierLampTypeEnum = HierLampTypeEnum(0);
    /// point source (inverse square law)
    pub const POINT: HierLampTypeEnum = HierLampTypeEnum(1);
    /// conical light source
    pub const CONICAL: HierLampTypeEnum = HierLampTypeEnum(2);
    /// cylindrical light source
    pub const CYLINDRICAL: HierLampTypeEnum = HierLampTypeEnum(3);
    /// area light source
    pub const AREA: HierLampTypeEnum = HierLampTypeEnum(4);

    /// The schema's name for this value; `None` for a value it does not name.
    pub fn name(self) -> Option<&'static str> {
        match self.0 {
            0 => Some("DIRECTIONAL"),
            1 => Some("POINT"),
            2 => Some("CONICAL"),
            3 => Some("CYLINDRICAL"),
            4 => Some("AREA"),
            _ => None,
        }
    }
}

impl core::fmt::Debug for HierLampTypeEnum {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self.name() {
            Some(name) => write!(f, "HierLampTypeEnum::{}", name),
            None => write!(f, "HierLampTypeEnum({:#x})", self.0),
        }
    }
}

/// DISP_ViewStatus (flags): Status of display.
///
/// A value the schema does not name is kept as it is (a file may hold one), and `name()`
/// is then `None`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct DispViewStatusFlags(pub u32);

impl DispViewStatusFlags {
    /// volume rendering
    pub const VOLUMERENDER: DispViewStatusFlags = DispViewStatusFlags(0x0800);
    /// radiosity
    pub const RADIOSITY: DispViewStatusFlags = DispViewStatusFlags(0x0400);
    /// raytracing
    pub const RAYTRACE: DispViewStatusFlags = DispViewStatusFlags(0x0200);
    /// Phong shading
    pub const PHONGSHADE: DispViewStatusFlags = DispViewStatusFlags(0x0100);
    /// Goraud shading
    pub const GORAUDSHADE: DispViewStatusFlags = DispViewStatusFlags(0x0080);
    /// solid shading
    pub const SOLIDMODEL: DispViewStatusFlags = DispViewStatusFlags(0x0040);
    /// hidden line removal
    pub const HIDDENLINE: DispViewStatusFlags = DispViewStatusFlags(0x0020);
    /// wireframe
    pub const WIREFRAME: DispViewStatusFlags = DispViewStatusFlags(0x0010);
    /// z-buffer
    pub const ZBUFFER: DispViewStatusFlags = DispViewStatusFlags(0x0008);
    /// scanline
    pub const SCANLINE: DispViewStatusFlags = DispViewStatusFlags(0x0004);
    /// stereo with XSPECS (interlaced)
    pub const XSPECS: DispViewStatusFlags = DispViewStatusFlags(0x0002);
    /// perspective on
    pub const PERSPECT: DispViewStatusFlags = DispViewStatusFlags(0x0001);

    /// The schema's name for this value (one flag or none); `None` for a value it does not name.
    pub fn name(self) -> Option<&'static str> {
        match self.0 {
            0x0800 => Some("VOLUMERENDER"),
            0x0400 => Some("RADIOSITY"),
            0x0200 => Some("RAYTRACE"),
            0x0100 => Some("PHONGSHADE"),
            0x0080 => Some("GORAUDSHADE"),
            0x0040 => Some("SOLIDMODEL"),
            0x0020 => Some("HIDDENLINE"),
            0x0010 => Some("WIREFRAME"),
            0x0008 => Some("ZBUFFER"),
            0x0004 => Some("SCANLINE"),
            0x0002 => Some("XSPECS"),
            0x0001 => Some("PERSPECT"),
            _ => None,
        }
    }

    /// Whether every bit of `flag` is set.
    pub fn contains(self, flag: DispViewStatusFlags) -> bool {
        self.0 & flag.0 == flag.0
    }
}

impl core::ops::BitOr for DispViewStatusFlags {
    type Output = DispViewStatusFlags;

    fn bitor(self, other: DispViewStatusFlags) -> DispViewStatusFlags {
        DispViewStatusFlags(self.0 | other.0)
    }
}

impl core::fmt::Debug for DispViewStatusFlags {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self.name() {
            Some(name) => write!(f, "DispViewStatusFlags::{}", name),
            None => write!(f, "DispViewStatusFlags({:#x})", self.0),
        }
    }
}

/// TXTR_RenderType (flags): Tags following TXTR_RenderType define textures for the
/// specified type of rendering. The following are valid rendertypes.
///
/// A value the schema does not name is kept as it is (a file may hold one), and `name()`
/// is then `None`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct TxtrRenderTypeFlags(pub u32);

impl TxtrRenderTypeFlags {
    /// solid shading
    pub const TXTR_SOLIDSHADING: TxtrRenderTypeFlags = TxtrRenderTypeFlags(0x0001);
    /// Goraud shading
    pub const TXTR_GORAUDSHADING: TxtrRenderTypeFlags = TxtrRenderTypeFlags(0x0002);
    /// Phong shading
    pub const TXTR_PHONGSHADING: TxtrRenderTypeFlags = TxtrRenderTypeFlags(0x0004);
    /// z-buffer
    pub const TXTR_ZBUFFER: TxtrRenderTypeFlags = TxtrRenderTypeFlags(0x0008);
    /// ray tracing
    pub const TXTR_RAYTRACING: TxtrRenderTypeFlags = TxtrRenderTypeFlags(0x0010);
    /// radiosity
    pub const TXTR_RADIOSITY: TxtrRenderTypeFlags = TxtrRenderTypeFlags(0x0020);
    /// volume shading
    pub const TXTR_VOLUMESHADING: TxtrRenderTypeFlags = TxtrRenderTypeFlags(0x0040);

    /// The schema's name for this value (one flag or none); `None` for a value it does not name.
    pub fn name(self) -> Option<&'static str> {
        match self.0 {
            0x0001 => Some("TXTR_SOLIDSHADING"),
            0x0002 => Some("TXTR_GORAUDSHADING"),
            0x0004 => Some("TXTR_PHONGSHADING"),
            0x0008 => Some("TXTR_ZBUFFER"),
            0x0010 => Some("TXTR_RAYTRACING"),
            0x0020 => Some("TXTR_RADIOSITY"),
            0x0040 => Some("TXTR_VOLUMESHADING"),
            _ => None,
        }
    }

    /// Whether every bit of `flag` is set.
    pub fn contains(self, flag: TxtrRenderTypeFlags) -> bool {
        self.0 & flag.0 == flag.0
    }
}

impl core::ops::BitOr for TxtrRenderTypeFlags {
    type Output = TxtrRenderTypeFlags;

    fn bitor(self, other: TxtrRenderTypeFlags) -> TxtrRenderTypeFlags {
        TxtrRenderTypeFlags(self.0 | other.0)
    }
}

impl core::fmt::Debug for TxtrRenderTypeFlags {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self.name() {
            Some(name) => write!(f, "TxtrRenderTypeFlags::{}", name),
            None => write!(f, "TxtrRenderTypeFlags({:#x})", self.0),
        }
    }
}

/// PRIM_PolySmoothing (enum): The type of normal smoothing to use when rendering
/// polygons.
///
/// A value the schema does not name is kept as it is (a file may hold one), and `name()`
/// is then `None`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct PrimPolySmoothingEnum(pub u16);

impl PrimPolySmoothingEnum {
    /// no smoothing
    pub const NONE: PrimPolySmoothingEnum = PrimPolySmoothingEnum(0);
    /// Phong normal smoothing
    pub const PHONG: PrimPolySmoothingEnum = PrimPolySmoothingEnum(1);

    /// The schema's name for this value; `None` for a value it does not name.
    pub fn name(self) -> Option<&'static str> {
        match self.0 {
            0 => Some("NONE"),
            1 => Some("PHONG"),
            _ => None,
        }
    }
}

impl core::fmt::Debug for PrimPolySmoothingEnum {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self.name() {
            Some(name) => write!(f, "PrimPolySmoothingEnum::{}", name),
            None => write!(f, "PrimPolySmoothingEnum({:#x})", self.0),
        }
    }
}

/// PRIM_RevolutionAxis (enum): The axis a PRIM_SurfaceRevolution contour is spun around.
///
/// A value the schema does not name is kept as it is (a file may hold one), and `name()`
/// is then `None`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct PrimRevolutionAxisEnum(pub u16);

impl PrimRevolutionAxisEnum {
    /// X axis
    pub const X: PrimRevolutionAxisEnum = PrimRevolutionAxisEnum(0);
    /// Y axis
    pub const Y: PrimRevolutionAxisEnum = PrimRevolutionAxisEnum(1);
    /// Z axis
    pub const Z: PrimRevolutionAxisEnum = PrimRevolutionAxisEnum(2);

    /// The schema's name for this value; `None` for a value it does not name.
    pub fn name(self) -> Option<&'static str> {
        match self.0 {
            0 => Some("X"),
            1 => Some("Y"),
            2 => Some("Z"),
            _ => None,
        }
    }
}

impl core::fmt::Debug for PrimRevolutionAxisEnum {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self.name() {
            Some(name) => write!(f, "PrimRevolutionAxisEnum::{}", name),
            None => write!(f, "PrimRevolutionAxisEnum({:#x})", self.0),
        }
    }
}

/// SBAS_BasisNumber (enum): "I believe three basis numbers should be reserved for these
/// common splines ... Any other type can be defined at will, allowing for custom
/// splines."
///
/// A value the schema does not name is kept as it is (a file may hold one), and `name()`
/// is then `None`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct SbasBasisNumberEnum(pub u16);

impl SbasBasisNumberEnum {
    /// Bezier spline
    pub const BEZIER: SbasBasisNumberEnum = SbasBasisNumberEnum(0);
    /// Uniform non-rational B-spline
    pub const BSPLINE: SbasBasisNumberEnum = SbasBasisNumberEnum(1);
    /// Catmull-Rom spline
    pub const CATMULL_ROM: SbasBasisNumberEnum = SbasBasisNumberEnum(2);

    /// The schema's name for this value; `None` for a value it does not name.
    pub fn name(self) -> Option<&'static str> {
        match self.0 {
            0 => Some("BEZIER"),
            1 => Some("BSPLINE"),
            2 => Some("CATMULL_ROM"),
            _ => None,
        }
    }
}

impl core::fmt::Debug for SbasBasisNumberEnum {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self.name() {
            Some(name) => write!(f, "SbasBasisNumberEnum::{}", name),
            None => write!(f, "SbasBasisNumberEnum({:#x})", self.0),
        }
    }
}
