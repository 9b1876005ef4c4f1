# Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
"""Constants of the schema: version, tag values, enums and flags, float kinds."""

from enum import IntEnum, IntFlag

from ._runtime import OpenEnum

SCHEMA_NAME = "OB3D"
SCHEMA_VERSION = "1.41"
# the digest of the schema text this package was generated from
SCHEMA_DIGEST = "fc8bdc586ed4ce41"
SPEC_REVISION = 1
ERRATA_LEVEL = 41
FORM_ID = b"FORM"
FORM_TYPE = b"OB3D"


class TagId(IntEnum):
    """Every tag's 32-bit value (base + offset, R15)."""

    OB3D_Name = 0x00000000
    """name of entity (not null terminated)"""
    OB3D_Parent = 0x00000001
    """index to parent entity"""
    OB3D_Clone = 0x00000002
    """index to clone entity"""
    OB3D_RelSurf = 0x00000003
    """index to the related surface (the source prints 'index to clone entity')"""
    OB3D_TimeStamp = 0x00000004
    """timestamp for tags that follow"""
    OB3D_Cycle = 0x00000005
    """start and length of cycle"""
    OB3D_Interpolation = 0x00000006
    """interpolate parameters to next key-frame"""
    OB3D_Texture = 0x00000007
    """index to entity's texture"""
    OB3D_Script = 0x00000008
    """name of script"""
    VERT_Position = 0x00010000
    """position of vertex at the indicated key-frame"""
    VERT_Velocity = 0x00010001
    """velocity of vertex at the indicated key-frame"""
    SPLN_Basis = 0x00020000
    """index to basis matrix for cubic spline"""
    SPLN_NURB_Order = 0x00020001
    """order of NURB"""
    SPLN_TrimSurf = 0x00020002
    """index to surface that this spline trims"""
    SPLN_NURBKnots = 0x00020003
    """array of knot values for NURB"""
    SPLN_NURBWeights = 0x00020004
    """array of weights for control points"""
    PRIM_Points = 0x00030000
    """array of control point indices (for NURB and bicubic surfaces, numpts = upts*vpts where there are
    vpts rows of upts indices)"""
    PRIM_PolySmoothing = 0x00030001
    """The smoothing variable describes the type of normal smoothing to use when rendering polygons."""
    PRIM_SurfBasis = 0x00031000
    """basis index for u and v direction"""
    PRIM_NURBOrder = 0x00031001
    """order of NURB for both u and v directions"""
    PRIM_Contours = 0x00031002
    """contours for both u and v direction"""
    PRIM_NURBKnots = 0x00031003
    """NURB knots for both u and v direction"""
    PRIM_NURBWeights = 0x00031004
    """array of weights for control points (the source sizes it numupts*numvpts)"""
    PRIM_TextureSpace = 0x00031005
    """Mapping limits in texture space"""
    PRIM_RectangularSolid = 0x00032000
    """rectangular solid; orientation/size/position determined by parent hierarchy"""
    PRIM_Ellipsoid = 0x00032001
    """ellipsoid; orientation/size/position determined by parent hierarchy"""
    PRIM_Prism = 0x00032002
    """extrusion of any contour by a specified length: index to hierarchy containing the contour and parent
    hierarchy determines the size"""
    PRIM_SurfaceRevolution = 0x00032003
    """a contour spun around a specific axis"""
    PRIM_SemiInfiniteSpace = 0x00032004
    """a plane whose normal (right hand rule) defines the direction in which the space extends"""
    PRIM_RiSphere = 0x00032005
    """sphere primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan
    Companion by Steve Upstill, Addison Wesley)"""
    PRIM_RiCone = 0x00032006
    """cone primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion
    by Steve Upstill, Addison Wesley)"""
    PRIM_RiDisk = 0x00032007
    """disk primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion
    by Steve Upstill, Addison Wesley)"""
    PRIM_RiCylinder = 0x00032008
    """cylinder primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan
    Companion by Steve Upstill, Addison Wesley)"""
    PRIM_Hyperboloid = 0x00032009
    """hyperboloid primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan
    Companion by Steve Upstill, Addison Wesley)"""
    PRIM_RiParaboloid = 0x0003200A
    """paraboloid primitive ala RenderMan (the source prints 'cylinder primitive') (for details the source
    refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)"""
    PRIM_RiTorus = 0x0003200B
    """torus primitive ala RenderMan (the source prints 'cylinder primitive') (for details the source
    refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)"""
    HIER_Type = 0x00040000
    """type of hierarchy"""
    HIER_CustomTypeName = 0x00040001
    """name of custom hierarchy type (not null terminated)"""
    HIER_HierStatus = 0x00040002
    """status of hierarchy"""
    HIER_BoundingBox = 0x00040003
    """bounding box of hierarchy"""
    HIER_LampType = 0x00040004
    """lamp type/behaviour"""
    HIER_Size = 0x00040005
    """size of axes"""
    HIER_Shear = 0x00040006
    """size of shear components: 0 - X-axis Y-component, 1 - X-axis Z-component, 2 - Y-axis X-component, 3
    - Y-axis Z-component, 4 - Z-axis X-component, 5 - Z-axis Y-component"""
    HIER_LocalOrigin = 0x00040007
    """position wrt. parent's space"""
    HIER_Velocity = 0x00040008
    """velocity wrt. parent's space"""
    HIER_Axes = 0x00040009
    """normalized axes: row 0 - X axis, row 1 - Y axis, row 2 - Z axis"""
    HIER_YPRAngles = 0x0004000A
    """angles for yaw, pitch and roll"""
    HIER_XYZAngles = 0x0004000B
    """angles for X, Y and Z-axis rotations in this order"""
    HIER_Translate = 0x0004000C
    """translate last local origin using this vector"""
    HIER_RelYPRAngles = 0x0004000D
    """relative angles for yaw, pitch and roll from last key-frame"""
    HIER_RelXYZAngles = 0x0004000E
    """relative angles for X, Y and Z-axis rotations in this order from last key-frame"""
    OBSV_ObserverHierarchy = 0x00050000
    """index to observer hierarchy"""
    OBSV_TargetHierarchy = 0x00050001
    """index to target hierarchy"""
    OBSV_Observer = 0x00050002
    """location of observer/camera"""
    OBSV_Target = 0x00050003
    """location of target"""
    OBSV_Distance = 0x00050004
    """distance to focal plane"""
    OBSV_Orientation = 0x00050005
    """angles for yaw, pitch and roll of camera"""
    OBSV_Tilt = 0x00050006
    """tilt angle of camera"""
    OBSV_FieldofView = 0x00050007
    """field of view, in ANGLEUNITS (the source repeats OBSV_Separation's 'FLOAT separation; separation
    (for stereo)')"""
    OBSV_RecordingMedium = 0x00050008
    """width/height of recording medium ie. 35mm film, CCD, etc."""
    OBSV_FocalLength = 0x00050009
    """focal length of lens : mm"""
    OBSV_Aperture = 0x0005000A
    """size of aperture in mm"""
    OBSV_StopNumber = 0x0005000B
    """stop number"""
    OBSV_ShutterSpeed = 0x0005000C
    """shutter speed"""
    OBSV_Separation = 0x0005000D
    """view separation (for stereoscopic views)"""
    DISP_WindowParms = 0x00060000
    """parameters of windows in virtual screen coordinates"""
    DISP_ViewStatus = 0x00060001
    """status of display"""
    DISP_FrameRate = 0x00060002
    """framerate in display"""
    BACK_GroundTexture = 0x00070000
    """index to ground texture"""
    BACK_SkyTexture = 0x00070001
    """index to sky texture"""
    BACK_EnviroTexture = 0x00070002
    """index to environment texture"""
    ATTR_ColourSize = 0x00080000
    """number of colour components for attribute"""
    ATTR_Diffuse = 0x00080001
    """diffuse colour components"""
    ATTR_Reflect = 0x00080002
    """reflected colour components"""
    ATTR_Transmit = 0x00080003
    """transmitted colour components"""
    ATTR_Ambient = 0x00080004
    """ambient colour components"""
    ATTR_Illumin = 0x00080005
    """illuminated colour components"""
    ATTR_Opacity = 0x00080006
    """opacity (the source repeats 'illuminated colour components')"""
    ATTR_IndexRefract = 0x00080007
    """indices of refraction for each colour components"""
    ATTR_SpecHighLight = 0x00081000
    """parameters for specular highlights"""
    ATTR_PhongHighLight = 0x00081001
    """parameters for Phong highlights"""
    ATTR_HighlightColour = 0x00081002
    """highlight colour components"""
    ATTR_LightIntensity = 0x00082000
    """intensity of light source"""
    ATTR_LightDirection = 0x00082001
    """direction of light source"""
    ATTR_ConeLight = 0x00082002
    """parameters for conic light source"""
    ATTR_AreaLight = 0x00082003
    """sample grid size for area light source"""
    ATTR_Fog = 0x0008301F
    """fog parameters: fog colours and distance to start fog"""
    ATTR_DepthCue = 0x00083020
    """depth cue parameters: min. and max. distance over which depth cueing will occur"""
    ATTR_EnvironIllumin = 0x00083021
    """ambient illumination color components"""
    ATTR_EnvIndexRefract = 0x00083022
    """index of refraction of the environment"""
    TXTR_Default = 0x00090000
    """index to default attribute: serves as a base attribute to provide defaults to values not modified by
    additional texture tags"""
    TXTR_RenderType = 0x00090001
    """tags following this one will define textures for the specified type of rendering"""
    TXTR_Space = 0x00090002
    """the size of texture space"""
    TXTR_BoundingBox = 0x00090003
    """bounding box of n-dimensional texture space"""
    TXTR_Center = 0x00090004
    """limits of n-dimensional texture space"""
    TXTR_BitMap = 0x00090005
    """bitmap texture"""
    TXTR_Checker = 0x00091000
    """checker texture"""
    TXTR_Gradient = 0x00091001
    """gradient texture"""
    TXTR_Brick = 0x00091002
    """brick texture"""
    TXTR_Wood = 0x00091003
    """wood texture: indices to attributes for light-coloured wood, dark-coloured wood and base attributes"""
    TXTR_Wave = 0x00092000
    """wave normal mapping"""
    TXTR_BumpMap = 0x00092001
    """bump map texture (requires TXTR_BitMap tag to precede it)"""


class Ob3dInterpolationFlags(IntFlag):
    """Possible status flags of OB3D_Interpolation: interpolate parameters to next key-frame."""

    PVSPLINE = 0x00000008
    """spline parameters to next key-frame using positions and velocities"""
    PSPLINE = 0x00000004
    """spline parameters to next key-frame using positions only"""
    LINEAR = 0x00000002
    """linearly interpolate parameters to next key-frame"""
    OFF = 0x00000001
    """turn off"""


class HierTypeEnum(OpenEnum):
    """Type of hierarchy. Currently, the following types are supported."""

    HT_EMPTY = 0
    """empty"""
    HT_PATH = 1
    """path"""
    HT_OBJECT = 2
    """object defined using vertices"""
    HT_CSGOBJECT = 4
    """object defined using PRIMitives"""
    HT_LAMP = 5
    """lamp and possibly objects (for compatibility with existing software)"""
    HT_CUSTOM = 6
    """custom object (type name supplied with tag)"""
    HT_SYSOBJECTS = 10
    """objects for internal use only"""


class HierStatusFlags(IntFlag):
    """Status of hierarchy."""

    HEEDGES = 0x00008000
    """draw object during operation"""
    HEEXTENT = 0x00004000
    """draw extent during operation"""
    HNEDGES = 0x00002000
    """draw object when refreshing"""
    HNEXTENT = 0x00001000
    """draw extent when refreshing"""
    HUNION = 0x00000040
    """object Boolean OR"""
    HINTERSECT = 0x00000020
    """object Boolean AND"""
    HSUB = 0x00000010
    """object subtract"""
    HOFF = 0x00000008
    """object/hierarchy is off in editor"""
    HTPEDIT = 0x00000004
    """object surface trim curve points are editable"""
    HEDIT = 0x00000002
    """object surface control points are editable"""
    HSELECT = 0x00000001
    """object is selected"""


class HierLampTypeEnum(OpenEnum):
    """Lamp type/behaviour."""

    DIRECTIONAL = 0
    """directional light source"""
    POINT = 1
    """point source (inverse square law)"""
    CONICAL = 2
    """conical light source"""
    CYLINDRICAL = 3
    """cylindrical light source"""
    AREA = 4
    """area light source"""


class DispViewStatusFlags(IntFlag):
    """Status of display."""

    VOLUMERENDER = 0x00000800
    """volume rendering"""
    RADIOSITY = 0x00000400
    """radiosity"""
    RAYTRACE = 0x00000200
    """raytracing"""
    PHONGSHADE = 0x00000100
    """Phong shading"""
    GORAUDSHADE = 0x00000080
    """Goraud shading"""
    SOLIDMODEL = 0x00000040
    """solid shading"""
    HIDDENLINE = 0x00000020
    """hidden line removal"""
    WIREFRAME = 0x00000010
    """wireframe"""
    ZBUFFER = 0x00000008
    """z-buffer"""
    SCANLINE = 0x00000004
    """scanline"""
    XSPECS = 0x00000002
    """stereo with XSPECS (interlaced)"""
    PERSPECT = 0x00000001
    """perspective on"""


class TxtrRenderTypeFlags(IntFlag):
    """Tags following TXTR_RenderType define textures for the specified type of rendering. The following
    are valid rendertypes."""

    TXTR_SOLIDSHADING = 0x00000001
    """solid shading"""
    TXTR_GORAUDSHADING = 0x00000002
    """Goraud shading"""
    TXTR_PHONGSHADING = 0x00000004
    """Phong shading"""
    TXTR_ZBUFFER = 0x00000008
    """z-buffer"""
    TXTR_RAYTRACING = 0x00000010
    """ray tracing"""
    TXTR_RADIOSITY = 0x00000020
    """radiosity"""
    TXTR_VOLUMESHADING = 0x00000040
    """volume shading"""


class PrimPolySmoothingEnum(OpenEnum):
    """The type of normal smoothing to use when rendering polygons."""

    NONE = 0
    """no smoothing"""
    PHONG = 1
    """Phong normal smoothing"""


class PrimRevolutionAxisEnum(OpenEnum):
    """The axis a PRIM_SurfaceRevolution contour is spun around."""

    X = 0
    """X axis"""
    Y = 1
    """Y axis"""
    Z = 2
    """Z axis"""


class SbasBasisNumberEnum(OpenEnum):
    """"I believe three basis numbers should be reserved for these common splines ... Any other type can be
    defined at will, allowing for custom splines.\""""

    BEZIER = 0
    """Bezier spline"""
    BSPLINE = 1
    """Uniform non-rational B-spline"""
    CATMULL_ROM = 2
    """Catmull-Rom spline"""


# kind -> (PREF variable, allowed variants, default variant, divisor variable)
FLOAT_KINDS: dict[str, tuple[str, tuple[str, ...], str, str | None]] = {
    "COORFLOAT": ("COORFLOAT", ("IEEESINGLE", "IEEEDOUBLE", "IEEEEXTENDED", "CHARSTRING", ), "IEEESINGLE", None),
    "TIMEFLOAT": ("TIMEFLOAT", ("IEEESINGLE", "CHARSTRING", "ULONGINT", ), "IEEESINGLE", "TIMEBASE"),
    "ATTFLOAT": ("ATTFLOAT", ("IEEESINGLE", "CHARSTRING", "UBYTE", "UWORDINT", "ULONGINT", ), "IEEESINGLE", "ATTBASE"),
    "FLOAT": ("FLOAT", ("IEEESINGLE", "CHARSTRING", ), "IEEESINGLE", None),
}

# variant -> runtime encoding
VARIANT_ENCODINGS: dict[str, str] = {
    "IEEESINGLE": "ieee-single",
    "IEEEDOUBLE": "ieee-double",
    "IEEEEXTENDED": "m68k-extended",
    "CHARSTRING": "charstring",
    "UBYTE": "uint8",
    "UWORDINT": "uint16",
    "ULONGINT": "uint32",
}

# PREF variable -> default value (None: unset)
PREF_DEFAULTS: dict[str, str | None] = {
    "TIMEUNITS": "FRAMES",
    "FRAMERATE": "60",
    "TIMEFLOAT": "IEEESINGLE",
    "TIMEBASE": "1",
    "STARTFRAME": "1",
    "ATTFLOAT": "IEEESINGLE",
    "ATTBASE": "1",
    "FLOAT": "IEEESINGLE",
    "COORFLOAT": "IEEESINGLE",
    "ANGLEUNITS": "DEGREES",
    "DISTANCEUNITS": None,
}

# error categories (R25); their meanings are the docstrings in errors.py
ERROR_CATEGORIES: tuple[str, ...] = (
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
)
