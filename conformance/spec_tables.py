"""Tables typed in by hand from ../shared/spec/ob3d-rev1.txt and RESOLUTIONS.md.

Nothing here is read from the schema: these are the independent values the
schema is checked against.  Tag values are base + printed offset (R15), with
PRIM_SurfBasis at offset 0 (R16).

They are the source text's revision (REVISION).  A schema of that revision
must match them exactly; a later revision's schema (docs/revisions.md) must
keep every item of theirs it still has as they say, and what it adds is its
own (tests/compiler/test_schema.py), so that a revision needs no edit here.
"""

REVISION = 1

TAGS = {
    # OB3D_TagBase+ (0x00000000)
    "OB3D_Name": 0x00000000,
    "OB3D_Parent": 0x00000001,
    "OB3D_Clone": 0x00000002,
    "OB3D_RelSurf": 0x00000003,
    "OB3D_TimeStamp": 0x00000004,
    "OB3D_Cycle": 0x00000005,
    "OB3D_Interpolation": 0x00000006,
    "OB3D_Texture": 0x00000007,
    "OB3D_Script": 0x00000008,
    # VERT_TagBase+ (0x00010000)
    "VERT_Position": 0x00010000,
    "VERT_Velocity": 0x00010001,
    # SPLN_TagBase+ (0x00020000)
    "SPLN_Basis": 0x00020000,
    "SPLN_NURB_Order": 0x00020001,
    "SPLN_TrimSurf": 0x00020002,
    "SPLN_NURBKnots": 0x00020003,
    "SPLN_NURBWeights": 0x00020004,
    # PRIM_PolyTagBase+ (0x00030000)
    "PRIM_Points": 0x00030000,
    "PRIM_PolySmoothing": 0x00030001,
    # PRIM_SurfTagBase+ (0x00031000)
    "PRIM_SurfBasis": 0x00031000,
    "PRIM_NURBOrder": 0x00031001,
    "PRIM_Contours": 0x00031002,
    "PRIM_NURBKnots": 0x00031003,
    "PRIM_NURBWeights": 0x00031004,
    "PRIM_TextureSpace": 0x00031005,
    # PRIM_PrimTagBase+ (0x00032000)
    "PRIM_RectangularSolid": 0x00032000,
    "PRIM_Ellipsoid": 0x00032001,
    "PRIM_Prism": 0x00032002,
    "PRIM_SurfaceRevolution": 0x00032003,
    "PRIM_SemiInfiniteSpace": 0x00032004,
    "PRIM_RiSphere": 0x00032005,
    "PRIM_RiCone": 0x00032006,
    "PRIM_RiDisk": 0x00032007,
    "PRIM_RiCylinder": 0x00032008,
    "PRIM_Hyperboloid": 0x00032009,
    "PRIM_RiParaboloid": 0x0003200A,
    "PRIM_RiTorus": 0x0003200B,
    # HIER_TagBase+ (0x00040000)
    "HIER_Type": 0x00040000,
    "HIER_CustomTypeName": 0x00040001,
    "HIER_HierStatus": 0x00040002,
    "HIER_BoundingBox": 0x00040003,
    "HIER_LampType": 0x00040004,
    "HIER_Size": 0x00040005,
    "HIER_Shear": 0x00040006,
    "HIER_LocalOrigin": 0x00040007,
    "HIER_Velocity": 0x00040008,
    "HIER_Axes": 0x00040009,
    "HIER_YPRAngles": 0x0004000A,
    "HIER_XYZAngles": 0x0004000B,
    "HIER_Translate": 0x0004000C,
    "HIER_RelYPRAngles": 0x0004000D,
    "HIER_RelXYZAngles": 0x0004000E,
    # OBSV_TagBase+ (0x00050000)
    "OBSV_ObserverHierarchy": 0x00050000,
    "OBSV_TargetHierarchy": 0x00050001,
    "OBSV_Observer": 0x00050002,
    "OBSV_Target": 0x00050003,
    "OBSV_Distance": 0x00050004,
    "OBSV_Orientation": 0x00050005,
    "OBSV_Tilt": 0x00050006,
    "OBSV_FieldofView": 0x00050007,
    "OBSV_RecordingMedium": 0x00050008,
    "OBSV_FocalLength": 0x00050009,
    "OBSV_Aperture": 0x0005000A,
    "OBSV_StopNumber": 0x0005000B,
    "OBSV_ShutterSpeed": 0x0005000C,
    "OBSV_Separation": 0x0005000D,
    # DISP_TagBase+ (0x00060000)
    "DISP_WindowParms": 0x00060000,
    "DISP_ViewStatus": 0x00060001,
    "DISP_FrameRate": 0x00060002,
    # BACK_TagBase+ (0x00070000)
    "BACK_GroundTexture": 0x00070000,
    "BACK_SkyTexture": 0x00070001,
    "BACK_EnviroTexture": 0x00070002,
    # ATTR_LightTagBase+ (0x00080000)
    "ATTR_ColourSize": 0x00080000,
    "ATTR_Diffuse": 0x00080001,
    "ATTR_Reflect": 0x00080002,
    "ATTR_Transmit": 0x00080003,
    "ATTR_Ambient": 0x00080004,
    "ATTR_Illumin": 0x00080005,
    "ATTR_Opacity": 0x00080006,
    "ATTR_IndexRefract": 0x00080007,
    # ATTR_HighlightTagBase+ (0x00081000)
    "ATTR_SpecHighLight": 0x00081000,
    "ATTR_PhongHighLight": 0x00081001,
    "ATTR_HighlightColour": 0x00081002,
    # ATTR_LampTagBase+ (0x00082000)
    "ATTR_LightIntensity": 0x00082000,
    "ATTR_LightDirection": 0x00082001,
    "ATTR_ConeLight": 0x00082002,
    "ATTR_AreaLight": 0x00082003,
    # ATTR_EnviroTagBase+ (0x00083000), offsets 31..34 as printed (R15)
    "ATTR_Fog": 0x0008301F,
    "ATTR_DepthCue": 0x00083020,
    "ATTR_EnvironIllumin": 0x00083021,
    "ATTR_EnvIndexRefract": 0x00083022,
    # TXTR_TagBase+ (0x00090000)
    "TXTR_Default": 0x00090000,
    "TXTR_RenderType": 0x00090001,
    "TXTR_Space": 0x00090002,
    "TXTR_BoundingBox": 0x00090003,
    "TXTR_Center": 0x00090004,
    "TXTR_BitMap": 0x00090005,
    # TXTR_AttribTagBase+ (0x00091000)
    "TXTR_Checker": 0x00091000,
    "TXTR_Gradient": 0x00091001,
    "TXTR_Brick": 0x00091002,
    "TXTR_Wood": 0x00091003,
    # TXTR_NormalTagBase+ (0x00092000)
    "TXTR_Wave": 0x00092000,
    "TXTR_BumpMap": 0x00092001,
}

CHUNKS = [
    "PREF",
    "MACR",
    "SBAS",
    "TRGB",
    "VERT",
    "EDGE",
    "SPLN",
    "PRIM",
    "HIER",
    "ATTR",
    "TXTR",
    "BACK",
    "OBSV",
    "DISP",
]

ENUMS = {
    "OB3D_Interpolation": {"PVSPLINE": 0x8, "PSPLINE": 0x4, "LINEAR": 0x2, "OFF": 0x1},
    "HIER_Type": {
        "HT_EMPTY": 0,
        "HT_PATH": 1,
        "HT_OBJECT": 2,
        "HT_CSGOBJECT": 4,
        "HT_LAMP": 5,
        "HT_CUSTOM": 6,
        "HT_SYSOBJECTS": 10,
    },
    "HIER_HierStatus": {
        "HEEDGES": 0x8000,
        "HEEXTENT": 0x4000,
        "HNEDGES": 0x2000,
        "HNEXTENT": 0x1000,
        "HUNION": 0x40,
        "HINTERSECT": 0x20,
        "HSUB": 0x10,
        "HOFF": 0x8,
        "HTPEDIT": 0x4,
        "HEDIT": 0x2,
        "HSELECT": 0x1,
    },
    "HIER_LampType": {"DIRECTIONAL": 0, "POINT": 1, "CONICAL": 2, "CYLINDRICAL": 3, "AREA": 4},
    "DISP_ViewStatus": {
        "VOLUMERENDER": 0x800,
        "RADIOSITY": 0x400,
        "RAYTRACE": 0x200,
        "PHONGSHADE": 0x100,
        "GORAUDSHADE": 0x80,
        "SOLIDMODEL": 0x40,
        "HIDDENLINE": 0x20,
        "WIREFRAME": 0x10,
        "ZBUFFER": 0x8,
        "SCANLINE": 0x4,
        "XSPECS": 0x2,
        "PERSPECT": 0x1,
    },
    "TXTR_RenderType": {
        "TXTR_SOLIDSHADING": 0x1,
        "TXTR_GORAUDSHADING": 0x2,
        "TXTR_PHONGSHADING": 0x4,
        "TXTR_ZBUFFER": 0x8,
        "TXTR_RAYTRACING": 0x10,
        "TXTR_RADIOSITY": 0x20,
        "TXTR_VOLUMESHADING": 0x40,
    },
    "PRIM_PolySmoothing": {"NONE": 0, "PHONG": 1},
    "PRIM_RevolutionAxis": {"X": 0, "Y": 1, "Z": 2},
    "SBAS_BasisNumber": {"BEZIER": 0, "BSPLINE": 1, "CATMULL_ROM": 2},
}

# Reserved ranges printed beside the flag tables.
RESERVED = {
    "OB3D_Interpolation": [(0x10, 0x800)],
    "HIER_HierStatus": [(0x00010000, 0x00800000), (0x80, 0x800)],
}

# Wire layouts of a few tags with every kind of size rule, as (type, count)
# in file order, typed from the tag table (derived lengths included).
LAYOUTS = {
    "OB3D_Name": [("UWORD", "1"), ("UBYTE", "namelen")],
    "VERT_Position": [("COORFLOAT", "3")],
    "ATTR_Diffuse": [("ATTFLOAT", "ctx.cols")],
    "ATTR_DepthCue": [("ATTFLOAT", "ctx.cols"), ("FLOAT", "1"), ("FLOAT", "1")],
    "TXTR_Gradient": [("ULONG", "ctx.size * 2")],
    "TXTR_BoundingBox": [("COORFLOAT", "ctx.size"), ("COORFLOAT", "ctx.size")],
    "PRIM_NURBKnots": [("UWORD", "1"), ("UWORD", "1"), ("FLOAT", "unum"), ("FLOAT", "vnum")],
    "PRIM_NURBWeights": [("COORFLOAT", "ctx.prim_numpts")],
    "SPLN_NURBWeights": [("COORFLOAT", "ctx.spln_numpts")],
    "TXTR_Wave": [("BOOL", "1"), ("FLOAT", "1"), ("FLOAT", "1"), ("FLOAT", "1"), ("FLOAT", "1")],
    "TXTR_Wood": [("FLOAT", "1"), ("ULONG", "1"), ("ULONG", "1")],
    "HIER_Axes": [("COORFLOAT", "9")],
    "PRIM_RectangularSolid": [],
}

# Every resolution of RESOLUTIONS.md, read off its "**Rn (impact)" marks, so
# that a clone without ../shared still checks the schema against them.
MEANING_RESOLUTIONS = ["R19", "R20", "R21", "R22", "R23"]

# Wire-impact resolutions of RESOLUTIONS.md, read off its "(wire)" marks.
WIRE_RESOLUTIONS = [
    "R1",
    "R2",
    "R3",
    "R4",
    "R4a",
    "R5",
    "R6",
    "R7",
    "R8",
    "R9",
    "R10",
    "R11",
    "R12",
    "R13",
    "R14",
    "R15",
    "R16",
    "R17",
    "R18",
    "R24",
    "R25",
    "R26",
]

# R6: each float kind's variants, its divisor, and the variants' sizes
FLOAT_KINDS = {
    "COORFLOAT": ["IEEESINGLE", "IEEEDOUBLE", "IEEEEXTENDED", "CHARSTRING"],
    "TIMEFLOAT": ["IEEESINGLE", "CHARSTRING", "ULONGINT"],
    "ATTFLOAT": ["IEEESINGLE", "CHARSTRING", "UBYTE", "UWORDINT", "ULONGINT"],
    "FLOAT": ["IEEESINGLE", "CHARSTRING"],
}
DIVISORS = {"COORFLOAT": None, "TIMEFLOAT": "TIMEBASE", "ATTFLOAT": "ATTBASE", "FLOAT": None}
VARIANT_SIZES = {
    "IEEESINGLE": 4,
    "IEEEDOUBLE": 8,
    "IEEEEXTENDED": 12,
    "CHARSTRING": None,
    "UBYTE": 1,
    "UWORDINT": 2,
    "ULONGINT": 4,
}
# R6: the defaults of the PREF variables that are not float kinds
PREF_DEFAULTS = {
    "TIMEUNITS": "FRAMES",
    "FRAMERATE": "60",
    "TIMEBASE": "1",
    "STARTFRAME": "1",
    "ATTBASE": "1",
    "ANGLEUNITS": "DEGREES",
    "DISTANCEUNITS": None,
}
