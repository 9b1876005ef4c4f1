// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
/** Constants of the schema: version, tag values, enums and flags, float kinds. */

export const SCHEMA_NAME = "OB3D";
export const SCHEMA_VERSION = "1.41";
/** The digest of the schema text this package was generated from (`ob3d-ts --version`). */
export const SCHEMA_DIGEST = "fc8bdc586ed4ce41";
export const SPEC_REVISION = 1;
export const ERRATA_LEVEL = 41;
export const FORM_ID = "FORM";
export const FORM_TYPE = "OB3D";

/** Every tag's 32-bit value (base + offset, R15). */
export const TagId = {
  /** name of entity (not null terminated) */
  OB3D_Name: 0x00000000,
  /** index to parent entity */
  OB3D_Parent: 0x00000001,
  /** index to clone entity */
  OB3D_Clone: 0x00000002,
  /** index to the related surface (the source prints 'index to clone entity') */
  OB3D_RelSurf: 0x00000003,
  /** timestamp for tags that follow */
  OB3D_TimeStamp: 0x00000004,
  /** start and length of cycle */
  OB3D_Cycle: 0x00000005,
  /** interpolate parameters to next key-frame */
  OB3D_Interpolation: 0x00000006,
  /** index to entity's texture */
  OB3D_Texture: 0x00000007,
  /** name of script */
  OB3D_Script: 0x00000008,
  /** position of vertex at the indicated key-frame */
  VERT_Position: 0x00010000,
  /** velocity of vertex at the indicated key-frame */
  VERT_Velocity: 0x00010001,
  /** index to basis matrix for cubic spline */
  SPLN_Basis: 0x00020000,
  /** order of NURB */
  SPLN_NURB_Order: 0x00020001,
  /** index to surface that this spline trims */
  SPLN_TrimSurf: 0x00020002,
  /** array of knot values for NURB */
  SPLN_NURBKnots: 0x00020003,
  /** array of weights for control points */
  SPLN_NURBWeights: 0x00020004,
  /** array of control point indices (for NURB and bicubic surfaces, numpts = upts*vpts where there are vpts rows of upts indices) */
  PRIM_Points: 0x00030000,
  /** The smoothing variable describes the type of normal smoothing to use when rendering polygons. */
  PRIM_PolySmoothing: 0x00030001,
  /** basis index for u and v direction */
  PRIM_SurfBasis: 0x00031000,
  /** order of NURB for both u and v directions */
  PRIM_NURBOrder: 0x00031001,
  /** contours for both u and v direction */
  PRIM_Contours: 0x00031002,
  /** NURB knots for both u and v direction */
  PRIM_NURBKnots: 0x00031003,
  /** array of weights for control points (the source sizes it numupts*numvpts) */
  PRIM_NURBWeights: 0x00031004,
  /** Mapping limits in texture space */
  PRIM_TextureSpace: 0x00031005,
  /** rectangular solid; orientation/size/position determined by parent hierarchy */
  PRIM_RectangularSolid: 0x00032000,
  /** ellipsoid; orientation/size/position determined by parent hierarchy */
  PRIM_Ellipsoid: 0x00032001,
  /** extrusion of any contour by a specified length: index to hierarchy containing the contour and parent hierarchy determines the size */
  PRIM_Prism: 0x00032002,
  /** a contour spun around a specific axis */
  PRIM_SurfaceRevolution: 0x00032003,
  /** a plane whose normal (right hand rule) defines the direction in which the space extends */
  PRIM_SemiInfiniteSpace: 0x00032004,
  /** sphere primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley) */
  PRIM_RiSphere: 0x00032005,
  /** cone primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley) */
  PRIM_RiCone: 0x00032006,
  /** disk primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley) */
  PRIM_RiDisk: 0x00032007,
  /** cylinder primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley) */
  PRIM_RiCylinder: 0x00032008,
  /** hyperboloid primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley) */
  PRIM_Hyperboloid: 0x00032009,
  /** paraboloid primitive ala RenderMan (the source prints 'cylinder primitive') (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley) */
  PRIM_RiParaboloid: 0x0003200A,
  /** torus primitive ala RenderMan (the source prints 'cylinder primitive') (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley) */
  PRIM_RiTorus: 0x0003200B,
  /** type of hierarchy */
  HIER_Type: 0x00040000,
  /** name of custom hierarchy type (not null terminated) */
  HIER_CustomTypeName: 0x00040001,
  /** status of hierarchy */
  HIER_HierStatus: 0x00040002,
  /** bounding box of hierarchy */
  HIER_BoundingBox: 0x00040003,
  /** lamp type/behaviour */
  HIER_LampType: 0x00040004,
  /** size of axes */
  HIER_Size: 0x00040005,
  /** size of shear components: 0 - X-axis Y-component, 1 - X-axis Z-component, 2 - Y-axis X-component, 3 - Y-axis Z-component, 4 - Z-axis X-component, 5 - Z-axis Y-component */
  HIER_Shear: 0x00040006,
  /** position wrt. parent's space */
  HIER_LocalOrigin: 0x00040007,
  /** velocity wrt. parent's space */
  HIER_Velocity: 0x00040008,
  /** normalized axes: row 0 - X axis, row 1 - Y axis, row 2 - Z axis */
  HIER_Axes: 0x00040009,
  /** angles for yaw, pitch and roll */
  HIER_YPRAngles: 0x0004000A,
  /** angles for X, Y and Z-axis rotations in this order */
  HIER_XYZAngles: 0x0004000B,
  /** translate last local origin using this vector */
  HIER_Translate: 0x0004000C,
  /** relative angles for yaw, pitch and roll from last key-frame */
  HIER_RelYPRAngles: 0x0004000D,
  /** relative angles for X, Y and Z-axis rotations in this order from last key-frame */
  HIER_RelXYZAngles: 0x0004000E,
  /** index to observer hierarchy */
  OBSV_ObserverHierarchy: 0x00050000,
  /** index to target hierarchy */
  OBSV_TargetHierarchy: 0x00050001,
  /** location of observer/camera */
  OBSV_Observer: 0x00050002,
  /** location of target */
  OBSV_Target: 0x00050003,
  /** distance to focal plane */
  OBSV_Distance: 0x00050004,
  /** angles for yaw, pitch and roll of camera */
  OBSV_Orientation: 0x00050005,
  /** tilt angle of camera */
  OBSV_Tilt: 0x00050006,
  /** field of view, in ANGLEUNITS (the source repeats OBSV_Separation's 'FLOAT separation; separation (for stereo)') */
  OBSV_FieldofView: 0x00050007,
  /** width/height of recording medium ie. 35mm film, CCD, etc. */
  OBSV_RecordingMedium: 0x00050008,
  /** focal length of lens : mm */
  OBSV_FocalLength: 0x00050009,
  /** size of aperture in mm */
  OBSV_Aperture: 0x0005000A,
  /** stop number */
  OBSV_StopNumber: 0x0005000B,
  /** shutter speed */
  OBSV_ShutterSpeed: 0x0005000C,
  /** view separation (for stereoscopic views) */
  OBSV_Separation: 0x0005000D,
  /** parameters of windows in virtual screen coordinates */
  DISP_WindowParms: 0x00060000,
  /** status of display */
  DISP_ViewStatus: 0x00060001,
  /** framerate in display */
  DISP_FrameRate: 0x00060002,
  /** index to ground texture */
  BACK_GroundTexture: 0x00070000,
  /** index to sky texture */
  BACK_SkyTexture: 0x00070001,
  /** index to environment texture */
  BACK_EnviroTexture: 0x00070002,
  /** number of colour components for attribute */
  ATTR_ColourSize: 0x00080000,
  /** diffuse colour components */
  ATTR_Diffuse: 0x00080001,
  /** reflected colour components */
  ATTR_Reflect: 0x00080002,
  /** transmitted colour components */
  ATTR_Transmit: 0x00080003,
  /** ambient colour components */
  ATTR_Ambient: 0x00080004,
  /** illuminated colour components */
  ATTR_Illumin: 0x00080005,
  /** opacity (the source repeats 'illuminated colour components') */
  ATTR_Opacity: 0x00080006,
  /** indices of refraction for each colour components */
  ATTR_IndexRefract: 0x00080007,
  /** parameters for specular highlights */
  ATTR_SpecHighLight: 0x00081000,
  /** parameters for Phong highlights */
  ATTR_PhongHighLight: 0x00081001,
  /** highlight colour components */
  ATTR_HighlightColour: 0x00081002,
  /** intensity of light source */
  ATTR_LightIntensity: 0x00082000,
  /** direction of light source */
  ATTR_LightDirection: 0x00082001,
  /** parameters for conic light source */
  ATTR_ConeLight: 0x00082002,
  /** sample grid size for area light source */
  ATTR_AreaLight: 0x00082003,
  /** fog parameters: fog colours and distance to start fog */
  ATTR_Fog: 0x0008301F,
  /** depth cue parameters: min. and max. distance over which depth cueing will occur */
  ATTR_DepthCue: 0x00083020,
  /** ambient illumination color components */
  ATTR_EnvironIllumin: 0x00083021,
  /** index of refraction of the environment */
  ATTR_EnvIndexRefract: 0x00083022,
  /** index to default attribute: serves as a base attribute to provide defaults to values not modified by additional texture tags */
  TXTR_Default: 0x00090000,
  /** tags following this one will define textures for the specified type of rendering */
  TXTR_RenderType: 0x00090001,
  /** the size of texture space */
  TXTR_Space: 0x00090002,
  /** bounding box of n-dimensional texture space */
  TXTR_BoundingBox: 0x00090003,
  /** limits of n-dimensional texture space */
  TXTR_Center: 0x00090004,
  /** bitmap texture */
  TXTR_BitMap: 0x00090005,
  /** checker texture */
  TXTR_Checker: 0x00091000,
  /** gradient texture */
  TXTR_Gradient: 0x00091001,
  /** brick texture */
  TXTR_Brick: 0x00091002,
  /** wood texture: indices to attributes for light-coloured wood, dark-coloured wood and base attributes */
  TXTR_Wood: 0x00091003,
  /** wave normal mapping */
  TXTR_Wave: 0x00092000,
  /** bump map texture (requires TXTR_BitMap tag to precede it) */
  TXTR_BumpMap: 0x00092001,
} as const;

/** Possible status flags of OB3D_Interpolation: interpolate parameters to next key-frame. (flags) */
export const Ob3dInterpolationFlags = {
  /** spline parameters to next key-frame using positions and velocities */
  PVSPLINE: 0x00000008,
  /** spline parameters to next key-frame using positions only */
  PSPLINE: 0x00000004,
  /** linearly interpolate parameters to next key-frame */
  LINEAR: 0x00000002,
  /** turn off */
  OFF: 0x00000001,
} as const;
/** A OB3D_Interpolation value (a set of flag bits): a number, which may be one no member names. */
export type Ob3dInterpolationFlags = number;

/** Type of hierarchy. Currently, the following types are supported. (enum, open: other values are kept) */
export const HierTypeEnum = {
  /** empty */
  HT_EMPTY: 0,
  /** path */
  HT_PATH: 1,
  /** object defined using vertices */
  HT_OBJECT: 2,
  /** object defined using PRIMitives */
  HT_CSGOBJECT: 4,
  /** lamp and possibly objects (for compatibility with existing software) */
  HT_LAMP: 5,
  /** custom object (type name supplied with tag) */
  HT_CUSTOM: 6,
  /** objects for internal use only */
  HT_SYSOBJECTS: 10,
} as const;
/** A HIER_Type value: a number, which may be one no member names. */
export type HierTypeEnum = number;

/** Status of hierarchy. (flags) */
export const HierStatusFlags = {
  /** draw object during operation */
  HEEDGES: 0x00008000,
  /** draw extent during operation */
  HEEXTENT: 0x00004000,
  /** draw object when refreshing */
  HNEDGES: 0x00002000,
  /** draw extent when refreshing */
  HNEXTENT: 0x00001000,
  /** object Boolean OR */
  HUNION: 0x00000040,
  /** object Boolean AND */
  HINTERSECT: 0x00000020,
  /** object subtract */
  HSUB: 0x00000010,
  /** object/hierarchy is off in editor */
  HOFF: 0x00000008,
  /** object surface trim curve points are editable */
  HTPEDIT: 0x00000004,
  /** object surface control points are editable */
  HEDIT: 0x00000002,
  /** object is selected */
  HSELECT: 0x00000001,
} as const;
/** A HIER_HierStatus value (a set of flag bits): a number, which may be one no member names. */
export type HierStatusFlags = number;

/** Lamp type/behaviour. (enum, open: other values are kept) */
export const HierLampTypeEnum = {
  /** directional light source */
  DIRECTIONAL: 0,
  /** point source (inverse square law) */
  POINT: 1,
  /** conical light source */
  CONICAL: 2,
  /** cylindrical light source */
  CYLINDRICAL: 3,
  /** area light source */
  AREA: 4,
} as const;
/** A HIER_LampType value: a number, which may be one no member names. */
export type HierLampTypeEnum = number;

/** Status of display. (flags) */
export const DispViewStatusFlags = {
  /** volume rendering */
  VOLUMERENDER: 0x00000800,
  /** radiosity */
  RADIOSITY: 0x00000400,
  /** raytracing */
  RAYTRACE: 0x00000200,
  /** Phong shading */
  PHONGSHADE: 0x00000100,
  /** Goraud shading */
  GORAUDSHADE: 0x00000080,
  /** solid shading */
  SOLIDMODEL: 0x00000040,
  /** hidden line removal */
  HIDDENLINE: 0x00000020,
  /** wireframe */
  WIREFRAME: 0x00000010,
  /** z-buffer */
  ZBUFFER: 0x00000008,
  /** scanline */
  SCANLINE: 0x00000004,
  /** stereo with XSPECS (interlaced) */
  XSPECS: 0x00000002,
  /** perspective on */
  PERSPECT: 0x00000001,
} as const;
/** A DISP_ViewStatus value (a set of flag bits): a number, which may be one no member names. */
export type DispViewStatusFlags = number;

/** Tags following TXTR_RenderType define textures for the specified type of rendering. The following are valid rendertypes. (flags) */
export const TxtrRenderTypeFlags = {
  /** solid shading */
  TXTR_SOLIDSHADING: 0x00000001,
  /** Goraud shading */
  TXTR_GORAUDSHADING: 0x00000002,
  /** Phong shading */
  TXTR_PHONGSHADING: 0x00000004,
  /** z-buffer */
  TXTR_ZBUFFER: 0x00000008,
  /** ray tracing */
  TXTR_RAYTRACING: 0x00000010,
  /** radiosity */
  TXTR_RADIOSITY: 0x00000020,
  /** volume shading */
  TXTR_VOLUMESHADING: 0x00000040,
} as const;
/** A TXTR_RenderType value (a set of flag bits): a number, which may be one no member names. */
export type TxtrRenderTypeFlags = number;

/** The type of normal smoothing to use when rendering polygons. (enum, open: other values are kept) */
export const PrimPolySmoothingEnum = {
  /** no smoothing */
  NONE: 0,
  /** Phong normal smoothing */
  PHONG: 1,
} as const;
/** A PRIM_PolySmoothing value: a number, which may be one no member names. */
export type PrimPolySmoothingEnum = number;

/** The axis a PRIM_SurfaceRevolution contour is spun around. (enum, open: other values are kept) */
export const PrimRevolutionAxisEnum = {
  /** X axis */
  X: 0,
  /** Y axis */
  Y: 1,
  /** Z axis */
  Z: 2,
} as const;
/** A PRIM_RevolutionAxis value: a number, which may be one no member names. */
export type PrimRevolutionAxisEnum = number;

/** "I believe three basis numbers should be reserved for these common splines ... Any other type can be defined at will, allowing for custom splines." (enum, open: other values are kept) */
export const SbasBasisNumberEnum = {
  /** Bezier spline */
  BEZIER: 0,
  /** Uniform non-rational B-spline */
  BSPLINE: 1,
  /** Catmull-Rom spline */
  CATMULL_ROM: 2,
} as const;
/** A SBAS_BasisNumber value: a number, which may be one no member names. */
export type SbasBasisNumberEnum = number;

/** kind -> [PREF variable, allowed variants, default variant, divisor variable] */
export const FLOAT_KINDS: Readonly<Record<string, readonly [string, readonly string[], string, string | null]>> = {
  "COORFLOAT": ["COORFLOAT", ["IEEESINGLE", "IEEEDOUBLE", "IEEEEXTENDED", "CHARSTRING"], "IEEESINGLE", null],
  "TIMEFLOAT": ["TIMEFLOAT", ["IEEESINGLE", "CHARSTRING", "ULONGINT"], "IEEESINGLE", "TIMEBASE"],
  "ATTFLOAT": ["ATTFLOAT", ["IEEESINGLE", "CHARSTRING", "UBYTE", "UWORDINT", "ULONGINT"], "IEEESINGLE", "ATTBASE"],
  "FLOAT": ["FLOAT", ["IEEESINGLE", "CHARSTRING"], "IEEESINGLE", null],
};

/** variant -> runtime encoding */
export const VARIANT_ENCODINGS: Readonly<Record<string, string>> = {
  "IEEESINGLE": "ieee-single",
  "IEEEDOUBLE": "ieee-double",
  "IEEEEXTENDED": "m68k-extended",
  "CHARSTRING": "charstring",
  "UBYTE": "uint8",
  "UWORDINT": "uint16",
  "ULONGINT": "uint32",
};

/** The error categories (R25), in the schema's order. */
export const ERROR_CATEGORIES = [
  "truncated",
  "bad-size",
  "bad-form",
  "bad-pref",
  "unknown-tag",
  "count-mismatch",
  "leftover-bytes",
  "too-large",
  "bad-model",
  "io-error",
] as const;
