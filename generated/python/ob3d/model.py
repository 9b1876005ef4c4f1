# Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
"""The OB3D document model: one class per tag, record and chunk.

Counts, lengths and line counts are not stored (R13): the encoder writes
them from the data.  Float fields hold typed values that keep every bit
(``IeeeSingle``, ``IeeeExtended``, ``CharString``, ...), of the variant the
document's PREF chunk selects for their kind (R4, R6).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import ClassVar, TypeAlias

from ._runtime import FloatValue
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

__all__ = ["Chunk", "Document", "RawChunk", "Tag"]


@dataclass(slots=True)
class Ob3dName:
    """OB3D_Name (0x00000000): name of entity (not null terminated)

    Listed for: HIER, ATTR, TXTR.
    Errata: R15.
    """

    TAG: ClassVar[int] = 0x00000000
    NAME: ClassVar[str] = "OB3D_Name"
    name: str
    """UBYTE[namelen]: the entity's name"""


@dataclass(slots=True)
class Ob3dParent:
    """OB3D_Parent (0x00000001): index to parent entity

    Listed for: VERT, PRIM, HIER.
    """

    TAG: ClassVar[int] = 0x00000001
    NAME: ClassVar[str] = "OB3D_Parent"
    parent: int
    """ULONG"""


@dataclass(slots=True)
class Ob3dClone:
    """OB3D_Clone (0x00000002): index to clone entity

    Listed for: VERT, HIER.
    """

    TAG: ClassVar[int] = 0x00000002
    NAME: ClassVar[str] = "OB3D_Clone"
    clone: int
    """ULONG"""


@dataclass(slots=True)
class Ob3dRelSurf:
    """OB3D_RelSurf (0x00000003): index to the related surface (the source prints 'index to
    clone entity')

    Listed for: VERT.
    Errata: R20.
    """

    TAG: ClassVar[int] = 0x00000003
    NAME: ClassVar[str] = "OB3D_RelSurf"
    relsurf: int
    """ULONG"""


@dataclass(slots=True)
class Ob3dTimeStamp:
    """OB3D_TimeStamp (0x00000004): timestamp for tags that follow

    Listed for: VERT, PRIM, HIER, ATTR, TXTR, OBSV.
    Errata: R21.
    """

    TAG: ClassVar[int] = 0x00000004
    NAME: ClassVar[str] = "OB3D_TimeStamp"
    timestamp: FloatValue
    """TIMEFLOAT"""


@dataclass(slots=True)
class Ob3dCycle:
    """OB3D_Cycle (0x00000005): start and length of cycle

    Listed for: VERT, PRIM, HIER, ATTR, TXTR, OBSV.
    Errata: R21.
    """

    TAG: ClassVar[int] = 0x00000005
    NAME: ClassVar[str] = "OB3D_Cycle"
    start: FloatValue
    """TIMEFLOAT"""
    length: FloatValue
    """TIMEFLOAT"""


@dataclass(slots=True)
class Ob3dInterpolation:
    """OB3D_Interpolation (0x00000006): interpolate parameters to next key-frame

    Listed for: VERT, PRIM, HIER, ATTR, TXTR, OBSV.
    Errata: R21.
    """

    TAG: ClassVar[int] = 0x00000006
    NAME: ClassVar[str] = "OB3D_Interpolation"
    status: Ob3dInterpolationFlags
    """ULONG"""


@dataclass(slots=True)
class Ob3dTexture:
    """OB3D_Texture (0x00000007): index to entity's texture

    Listed for: HIER, TXTR.
    """

    TAG: ClassVar[int] = 0x00000007
    NAME: ClassVar[str] = "OB3D_Texture"
    texture: int
    """ULONG"""


@dataclass(slots=True)
class Ob3dScript:
    """OB3D_Script (0x00000008): name of script

    Listed for: VERT, PRIM, HIER, TXTR.
    """

    TAG: ClassVar[int] = 0x00000008
    NAME: ClassVar[str] = "OB3D_Script"
    name: str
    """UBYTE[namelen]: the script's name"""


@dataclass(slots=True)
class VertPosition:
    """VERT_Position (0x00010000): position of vertex at the indicated key-frame

    Listed for: VERT.
    """

    TAG: ClassVar[int] = 0x00010000
    NAME: ClassVar[str] = "VERT_Position"
    position: list[FloatValue]
    """COORFLOAT[3]"""


@dataclass(slots=True)
class VertVelocity:
    """VERT_Velocity (0x00010001): velocity of vertex at the indicated key-frame

    Listed for: VERT.
    """

    TAG: ClassVar[int] = 0x00010001
    NAME: ClassVar[str] = "VERT_Velocity"
    velocity: list[FloatValue]
    """COORFLOAT[3]: the vertex's velocity (x, y, z) at the indicated key-frame"""


@dataclass(slots=True)
class SplnBasis:
    """SPLN_Basis (0x00020000): index to basis matrix for cubic spline

    Listed for: SPLN.
    """

    TAG: ClassVar[int] = 0x00020000
    NAME: ClassVar[str] = "SPLN_Basis"
    basisnum: SbasBasisNumberEnum
    """UWORD"""


@dataclass(slots=True)
class SplnNurbOrder:
    """SPLN_NURB_Order (0x00020001): order of NURB

    Listed for: SPLN.
    """

    TAG: ClassVar[int] = 0x00020001
    NAME: ClassVar[str] = "SPLN_NURB_Order"
    order: int
    """UWORD: order of the NURB"""


@dataclass(slots=True)
class SplnTrimSurf:
    """SPLN_TrimSurf (0x00020002): index to surface that this spline trims

    Listed for: SPLN.
    """

    TAG: ClassVar[int] = 0x00020002
    NAME: ClassVar[str] = "SPLN_TrimSurf"
    trimsurf: int
    """ULONG"""


@dataclass(slots=True)
class SplnNurbKnots:
    """SPLN_NURBKnots (0x00020003): array of knot values for NURB

    Listed for: SPLN.
    """

    TAG: ClassVar[int] = 0x00020003
    NAME: ClassVar[str] = "SPLN_NURBKnots"
    knots: list[FloatValue]
    """FLOAT[num]: the NURB's knot values"""


@dataclass(slots=True)
class SplnNurbWeights:
    """SPLN_NURBWeights (0x00020004): array of weights for control points

    Listed for: SPLN.
    Errata: R18.
    """

    TAG: ClassVar[int] = 0x00020004
    NAME: ClassVar[str] = "SPLN_NURBWeights"
    weights: list[FloatValue]
    """COORFLOAT[ctx.spln_numpts]: one weight per control point"""


@dataclass(slots=True)
class PrimPoints:
    """PRIM_Points (0x00030000): array of control point indices (for NURB and bicubic
    surfaces, numpts = upts*vpts where there are vpts rows of
    upts indices)

    Listed for: PRIM.
    Errata: R26.
    """

    TAG: ClassVar[int] = 0x00030000
    NAME: ClassVar[str] = "PRIM_Points"
    points: list[int]
    """ULONG[numpts]"""


@dataclass(slots=True)
class PrimPolySmoothing:
    """PRIM_PolySmoothing (0x00030001): The smoothing variable describes the type of normal
    smoothing to use when rendering polygons.

    Listed for: PRIM.
    """

    TAG: ClassVar[int] = 0x00030001
    NAME: ClassVar[str] = "PRIM_PolySmoothing"
    smoothing: PrimPolySmoothingEnum
    """UWORD"""


@dataclass(slots=True)
class PrimSurfBasis:
    """PRIM_SurfBasis (0x00031000): basis index for u and v direction

    Listed for: PRIM.
    Errata: R16.
    """

    TAG: ClassVar[int] = 0x00031000
    NAME: ClassVar[str] = "PRIM_SurfBasis"
    ubasis: SbasBasisNumberEnum
    """UWORD"""
    vbasis: SbasBasisNumberEnum
    """UWORD"""


@dataclass(slots=True)
class PrimNurbOrder:
    """PRIM_NURBOrder (0x00031001): order of NURB for both u and v directions

    Listed for: PRIM.
    """

    TAG: ClassVar[int] = 0x00031001
    NAME: ClassVar[str] = "PRIM_NURBOrder"
    uorder: int
    """UWORD: order of the NURB in the u direction"""
    vorder: int
    """UWORD: order of the NURB in the v direction"""


@dataclass(slots=True)
class PrimContours:
    """PRIM_Contours (0x00031002): contours for both u and v direction

    Listed for: PRIM.
    """

    TAG: ClassVar[int] = 0x00031002
    NAME: ClassVar[str] = "PRIM_Contours"
    ucon: int
    """UWORD: contours in the u direction"""
    vcon: int
    """UWORD: contours in the v direction"""


@dataclass(slots=True)
class PrimNurbKnots:
    """PRIM_NURBKnots (0x00031003): NURB knots for both u and v direction

    Listed for: PRIM.
    """

    TAG: ClassVar[int] = 0x00031003
    NAME: ClassVar[str] = "PRIM_NURBKnots"
    uknots: list[FloatValue]
    """FLOAT[unum]: the knots in the u direction"""
    vknots: list[FloatValue]
    """FLOAT[vnum]: the knots in the v direction"""


@dataclass(slots=True)
class PrimNurbWeights:
    """PRIM_NURBWeights (0x00031004): array of weights for control points (the source sizes it
    numupts*numvpts)

    Listed for: PRIM.
    Errata: R18, R26.
    """

    TAG: ClassVar[int] = 0x00031004
    NAME: ClassVar[str] = "PRIM_NURBWeights"
    weights: list[FloatValue]
    """COORFLOAT[ctx.prim_numpts]: one weight per control point, numupts*numvpts of them"""


@dataclass(slots=True)
class PrimTextureSpace:
    """PRIM_TextureSpace (0x00031005): Mapping limits in texture space

    Listed for: PRIM.
    """

    TAG: ClassVar[int] = 0x00031005
    NAME: ClassVar[str] = "PRIM_TextureSpace"
    umin: FloatValue
    """FLOAT: lowest u of the texture mapping"""
    vmin: FloatValue
    """FLOAT: lowest v of the texture mapping"""
    umax: FloatValue
    """FLOAT: highest u of the texture mapping"""
    vmax: FloatValue
    """FLOAT: highest v of the texture mapping"""


@dataclass(slots=True)
class PrimRectangularSolid:
    """PRIM_RectangularSolid (0x00032000): rectangular solid; orientation/size/position determined by
    parent hierarchy

    Listed for: PRIM.
    """

    TAG: ClassVar[int] = 0x00032000
    NAME: ClassVar[str] = "PRIM_RectangularSolid"


@dataclass(slots=True)
class PrimEllipsoid:
    """PRIM_Ellipsoid (0x00032001): ellipsoid; orientation/size/position determined by parent
    hierarchy

    Listed for: PRIM.
    """

    TAG: ClassVar[int] = 0x00032001
    NAME: ClassVar[str] = "PRIM_Ellipsoid"


@dataclass(slots=True)
class PrimPrism:
    """PRIM_Prism (0x00032002): extrusion of any contour by a specified length: index to
    hierarchy containing the contour and parent hierarchy
    determines the size

    Listed for: PRIM.
    """

    TAG: ClassVar[int] = 0x00032002
    NAME: ClassVar[str] = "PRIM_Prism"
    hierindex: int
    """ULONG"""


@dataclass(slots=True)
class PrimSurfaceRevolution:
    """PRIM_SurfaceRevolution (0x00032003): a contour spun around a specific axis

    Listed for: PRIM.
    """

    TAG: ClassVar[int] = 0x00032003
    NAME: ClassVar[str] = "PRIM_SurfaceRevolution"
    axis: PrimRevolutionAxisEnum
    """UWORD: 0 - X, 1 - Y, 2 - Z"""
    anglerev: FloatValue
    """FLOAT"""


@dataclass(slots=True)
class PrimSemiInfiniteSpace:
    """PRIM_SemiInfiniteSpace (0x00032004): a plane whose normal (right hand rule) defines the direction
    in which the space extends

    Listed for: PRIM.
    """

    TAG: ClassVar[int] = 0x00032004
    NAME: ClassVar[str] = "PRIM_SemiInfiniteSpace"
    vec_1: list[FloatValue]
    """COORFLOAT[3]: first vector spanning the plane (x, y, z); with vec2, its normal by the right-
    hand rule points where the space extends"""
    vec_2: list[FloatValue]
    """COORFLOAT[3]: second vector spanning the plane (x, y, z)"""


@dataclass(slots=True)
class PrimRiSphere:
    """PRIM_RiSphere (0x00032005): sphere primitive ala RenderMan (for details the source
    refers to pp. 62-63 of the RenderMan Companion by Steve
    Upstill, Addison Wesley)

    Listed for: PRIM.
    """

    TAG: ClassVar[int] = 0x00032005
    NAME: ClassVar[str] = "PRIM_RiSphere"
    radius: FloatValue
    """COORFLOAT"""
    zmin: FloatValue
    """COORFLOAT"""
    zmax: FloatValue
    """COORFLOAT"""
    thetamax: FloatValue
    """FLOAT"""


@dataclass(slots=True)
class PrimRiCone:
    """PRIM_RiCone (0x00032006): cone primitive ala RenderMan (for details the source refers
    to pp. 62-63 of the RenderMan Companion by Steve Upstill,
    Addison Wesley)

    Listed for: PRIM.
    """

    TAG: ClassVar[int] = 0x00032006
    NAME: ClassVar[str] = "PRIM_RiCone"
    radius: FloatValue
    """COORFLOAT"""
    height: FloatValue
    """COORFLOAT"""
    thetamax: FloatValue
    """FLOAT"""


@dataclass(slots=True)
class PrimRiDisk:
    """PRIM_RiDisk (0x00032007): disk primitive ala RenderMan (for details the source refers
    to pp. 62-63 of the RenderMan Companion by Steve Upstill,
    Addison Wesley)

    Listed for: PRIM.
    """

    TAG: ClassVar[int] = 0x00032007
    NAME: ClassVar[str] = "PRIM_RiDisk"
    radius: FloatValue
    """COORFLOAT"""
    height: FloatValue
    """COORFLOAT"""
    thetamax: FloatValue
    """FLOAT"""


@dataclass(slots=True)
class PrimRiCylinder:
    """PRIM_RiCylinder (0x00032008): cylinder primitive ala RenderMan (for details the source
    refers to pp. 62-63 of the RenderMan Companion by Steve
    Upstill, Addison Wesley)

    Listed for: PRIM.
    """

    TAG: ClassVar[int] = 0x00032008
    NAME: ClassVar[str] = "PRIM_RiCylinder"
    radius: FloatValue
    """COORFLOAT"""
    zmin: FloatValue
    """COORFLOAT"""
    zmax: FloatValue
    """COORFLOAT"""
    thetamax: FloatValue
    """FLOAT"""


@dataclass(slots=True)
class PrimHyperboloid:
    """PRIM_Hyperboloid (0x00032009): hyperboloid primitive ala RenderMan (for details the source
    refers to pp. 62-63 of the RenderMan Companion by Steve
    Upstill, Addison Wesley)

    Listed for: PRIM.
    """

    TAG: ClassVar[int] = 0x00032009
    NAME: ClassVar[str] = "PRIM_Hyperboloid"
    point_1: list[FloatValue]
    """COORFLOAT[3]: one end of the line swept into the hyperboloid (x, y, z)"""
    point_2: list[FloatValue]
    """COORFLOAT[3]: the other end of that line (x, y, z)"""
    thetamax: FloatValue
    """FLOAT"""


@dataclass(slots=True)
class PrimRiParaboloid:
    """PRIM_RiParaboloid (0x0003200A): paraboloid primitive ala RenderMan (the source prints
    'cylinder primitive') (for details the source refers to pp.
    62-63 of the RenderMan Companion by Steve Upstill, Addison
    Wesley)

    Listed for: PRIM.
    Errata: R20.
    """

    TAG: ClassVar[int] = 0x0003200A
    NAME: ClassVar[str] = "PRIM_RiParaboloid"
    radiusmax: FloatValue
    """COORFLOAT"""
    zmin: FloatValue
    """COORFLOAT"""
    zmax: FloatValue
    """COORFLOAT"""
    thetamax: FloatValue
    """FLOAT"""


@dataclass(slots=True)
class PrimRiTorus:
    """PRIM_RiTorus (0x0003200B): torus primitive ala RenderMan (the source prints 'cylinder
    primitive') (for details the source refers to pp. 62-63 of
    the RenderMan Companion by Steve Upstill, Addison Wesley)

    Listed for: PRIM.
    Errata: R20.
    """

    TAG: ClassVar[int] = 0x0003200B
    NAME: ClassVar[str] = "PRIM_RiTorus"
    majorrad: FloatValue
    """COORFLOAT: radius of the torus's centre circle"""
    minorrad: FloatValue
    """COORFLOAT: radius of its tube"""
    phimin: FloatValue
    """COORFLOAT: where the tube's sweep starts"""
    phimax: FloatValue
    """COORFLOAT: where the tube's sweep ends"""
    thetamax: FloatValue
    """FLOAT: the sweep about the z axis"""


@dataclass(slots=True)
class HierType:
    """HIER_Type (0x00040000): type of hierarchy

    Listed for: HIER.
    """

    TAG: ClassVar[int] = 0x00040000
    NAME: ClassVar[str] = "HIER_Type"
    type: HierTypeEnum
    """ULONG"""


@dataclass(slots=True)
class HierCustomTypeName:
    """HIER_CustomTypeName (0x00040001): name of custom hierarchy type (not null terminated)

    Listed for: HIER.
    """

    TAG: ClassVar[int] = 0x00040001
    NAME: ClassVar[str] = "HIER_CustomTypeName"
    name: str
    """UBYTE[namelen]: the custom hierarchy type's name"""


@dataclass(slots=True)
class HierHierStatus:
    """HIER_HierStatus (0x00040002): status of hierarchy

    Listed for: HIER.
    """

    TAG: ClassVar[int] = 0x00040002
    NAME: ClassVar[str] = "HIER_HierStatus"
    status: HierStatusFlags
    """ULONG"""


@dataclass(slots=True)
class HierBoundingBox:
    """HIER_BoundingBox (0x00040003): bounding box of hierarchy

    Listed for: HIER.
    """

    TAG: ClassVar[int] = 0x00040003
    NAME: ClassVar[str] = "HIER_BoundingBox"
    low: list[FloatValue]
    """FLOAT[3]: lowest corner of the hierarchy's bounding box (x, y, z)"""
    high: list[FloatValue]
    """FLOAT[3]: highest corner (x, y, z)"""


@dataclass(slots=True)
class HierLampType:
    """HIER_LampType (0x00040004): lamp type/behaviour

    Listed for: HIER.
    """

    TAG: ClassVar[int] = 0x00040004
    NAME: ClassVar[str] = "HIER_LampType"
    lamptype: HierLampTypeEnum
    """UWORD"""


@dataclass(slots=True)
class HierSize:
    """HIER_Size (0x00040005): size of axes

    Listed for: HIER.
    """

    TAG: ClassVar[int] = 0x00040005
    NAME: ClassVar[str] = "HIER_Size"
    size: list[FloatValue]
    """COORFLOAT[3]: the length of each of the node's axes (X, Y, Z; R33)"""


@dataclass(slots=True)
class HierShear:
    """HIER_Shear (0x00040006): size of shear components: 0 - X-axis Y-component, 1 - X-axis
    Z-component, 2 - Y-axis X-component, 3 - Y-axis Z-component,
    4 - Z-axis X-component, 5 - Z-axis Y-component

    Listed for: HIER.
    """

    TAG: ClassVar[int] = 0x00040006
    NAME: ClassVar[str] = "HIER_Shear"
    shear: list[FloatValue]
    """COORFLOAT[6]: shear components: X-axis Y and Z, Y-axis X and Z, Z-axis X and Y"""


@dataclass(slots=True)
class HierLocalOrigin:
    """HIER_LocalOrigin (0x00040007): position wrt. parent's space

    Listed for: HIER.
    """

    TAG: ClassVar[int] = 0x00040007
    NAME: ClassVar[str] = "HIER_LocalOrigin"
    locorig: list[FloatValue]
    """COORFLOAT[3]"""


@dataclass(slots=True)
class HierVelocity:
    """HIER_Velocity (0x00040008): velocity wrt. parent's space

    Listed for: HIER.
    """

    TAG: ClassVar[int] = 0x00040008
    NAME: ClassVar[str] = "HIER_Velocity"
    velocity: list[FloatValue]
    """COORFLOAT[3]: the node's velocity in its parent's space (x, y, z)"""


@dataclass(slots=True)
class HierAxes:
    """HIER_Axes (0x00040009): normalized axes: row 0 - X axis, row 1 - Y axis, row 2 - Z
    axis

    Listed for: HIER.
    """

    TAG: ClassVar[int] = 0x00040009
    NAME: ClassVar[str] = "HIER_Axes"
    axes: list[FloatValue]
    """COORFLOAT[9]: the node's normalized axes in its parent's space: row 0 X, row 1 Y, row 2 Z
    (R33)"""


@dataclass(slots=True)
class HierYprAngles:
    """HIER_YPRAngles (0x0004000A): angles for yaw, pitch and roll

    Listed for: HIER.
    """

    TAG: ClassVar[int] = 0x0004000A
    NAME: ClassVar[str] = "HIER_YPRAngles"
    yprang: list[FloatValue]
    """FLOAT[3]"""


@dataclass(slots=True)
class HierXyzAngles:
    """HIER_XYZAngles (0x0004000B): angles for X, Y and Z-axis rotations in this order

    Listed for: HIER.
    """

    TAG: ClassVar[int] = 0x0004000B
    NAME: ClassVar[str] = "HIER_XYZAngles"
    xyzang: list[FloatValue]
    """FLOAT[3]"""


@dataclass(slots=True)
class HierTranslate:
    """HIER_Translate (0x0004000C): translate last local origin using this vector

    Listed for: HIER.
    """

    TAG: ClassVar[int] = 0x0004000C
    NAME: ClassVar[str] = "HIER_Translate"
    trans: list[FloatValue]
    """COORFLOAT[3]"""


@dataclass(slots=True)
class HierRelYprAngles:
    """HIER_RelYPRAngles (0x0004000D): relative angles for yaw, pitch and roll from last key-frame

    Listed for: HIER.
    """

    TAG: ClassVar[int] = 0x0004000D
    NAME: ClassVar[str] = "HIER_RelYPRAngles"
    yprang: list[FloatValue]
    """FLOAT[3]"""


@dataclass(slots=True)
class HierRelXyzAngles:
    """HIER_RelXYZAngles (0x0004000E): relative angles for X, Y and Z-axis rotations in this order
    from last key-frame

    Listed for: HIER.
    """

    TAG: ClassVar[int] = 0x0004000E
    NAME: ClassVar[str] = "HIER_RelXYZAngles"
    xyzang: list[FloatValue]
    """FLOAT[3]"""


@dataclass(slots=True)
class ObsvObserverHierarchy:
    """OBSV_ObserverHierarchy (0x00050000): index to observer hierarchy

    Listed for: OBSV.
    """

    TAG: ClassVar[int] = 0x00050000
    NAME: ClassVar[str] = "OBSV_ObserverHierarchy"
    index: int
    """ULONG"""


@dataclass(slots=True)
class ObsvTargetHierarchy:
    """OBSV_TargetHierarchy (0x00050001): index to target hierarchy

    Listed for: OBSV.
    """

    TAG: ClassVar[int] = 0x00050001
    NAME: ClassVar[str] = "OBSV_TargetHierarchy"
    index: int
    """ULONG"""


@dataclass(slots=True)
class ObsvObserver:
    """OBSV_Observer (0x00050002): location of observer/camera

    Listed for: OBSV, DISP.
    """

    TAG: ClassVar[int] = 0x00050002
    NAME: ClassVar[str] = "OBSV_Observer"
    observer: list[FloatValue]
    """COORFLOAT[3]: where the observer (camera) is (x, y, z)"""


@dataclass(slots=True)
class ObsvTarget:
    """OBSV_Target (0x00050003): location of target

    Listed for: OBSV, DISP.
    """

    TAG: ClassVar[int] = 0x00050003
    NAME: ClassVar[str] = "OBSV_Target"
    target: list[FloatValue]
    """COORFLOAT[3]: where it looks (x, y, z)"""


@dataclass(slots=True)
class ObsvDistance:
    """OBSV_Distance (0x00050004): distance to focal plane

    Listed for: OBSV, DISP.
    """

    TAG: ClassVar[int] = 0x00050004
    NAME: ClassVar[str] = "OBSV_Distance"
    distance: list[FloatValue]
    """COORFLOAT[3]"""


@dataclass(slots=True)
class ObsvOrientation:
    """OBSV_Orientation (0x00050005): angles for yaw, pitch and roll of camera

    Listed for: OBSV, DISP.
    """

    TAG: ClassVar[int] = 0x00050005
    NAME: ClassVar[str] = "OBSV_Orientation"
    yprang: list[FloatValue]
    """FLOAT[3]"""


@dataclass(slots=True)
class ObsvTilt:
    """OBSV_Tilt (0x00050006): tilt angle of camera

    Listed for: OBSV, DISP.
    """

    TAG: ClassVar[int] = 0x00050006
    NAME: ClassVar[str] = "OBSV_Tilt"
    tilt: FloatValue
    """FLOAT"""


@dataclass(slots=True)
class ObsvFieldOfView:
    """OBSV_FieldofView (0x00050007): field of view, in ANGLEUNITS (the source repeats
    OBSV_Separation's 'FLOAT separation; separation (for
    stereo)')

    Listed for: OBSV, DISP.
    Errata: R20.
    """

    TAG: ClassVar[int] = 0x00050007
    NAME: ClassVar[str] = "OBSV_FieldofView"
    fieldofview: FloatValue
    """FLOAT"""


@dataclass(slots=True)
class ObsvRecordingMedium:
    """OBSV_RecordingMedium (0x00050008): width/height of recording medium ie. 35mm film, CCD, etc.

    Listed for: OBSV, DISP.
    """

    TAG: ClassVar[int] = 0x00050008
    NAME: ClassVar[str] = "OBSV_RecordingMedium"
    recwidth: FloatValue
    """FLOAT: width of the recording medium (35 mm film, a CCD...)"""
    recheight: FloatValue
    """FLOAT: height of the recording medium"""


@dataclass(slots=True)
class ObsvFocalLength:
    """OBSV_FocalLength (0x00050009): focal length of lens : mm

    Listed for: OBSV, DISP.
    """

    TAG: ClassVar[int] = 0x00050009
    NAME: ClassVar[str] = "OBSV_FocalLength"
    focal_length: FloatValue
    """FLOAT: focal length of the lens, in mm"""


@dataclass(slots=True)
class ObsvAperture:
    """OBSV_Aperture (0x0005000A): size of aperture in mm

    Listed for: OBSV, DISP.
    """

    TAG: ClassVar[int] = 0x0005000A
    NAME: ClassVar[str] = "OBSV_Aperture"
    aperture: FloatValue
    """FLOAT: size of the aperture, in mm"""


@dataclass(slots=True)
class ObsvStopNumber:
    """OBSV_StopNumber (0x0005000B): stop number

    Listed for: OBSV, DISP.
    """

    TAG: ClassVar[int] = 0x0005000B
    NAME: ClassVar[str] = "OBSV_StopNumber"
    stopnum: FloatValue
    """FLOAT: the stop number (f-number)"""


@dataclass(slots=True)
class ObsvShutterSpeed:
    """OBSV_ShutterSpeed (0x0005000C): shutter speed

    Listed for: OBSV, DISP.
    """

    TAG: ClassVar[int] = 0x0005000C
    NAME: ClassVar[str] = "OBSV_ShutterSpeed"
    shutspeed: FloatValue
    """FLOAT: the shutter speed"""


@dataclass(slots=True)
class ObsvSeparation:
    """OBSV_Separation (0x0005000D): view separation (for stereoscopic views)

    Listed for: OBSV, DISP.
    """

    TAG: ClassVar[int] = 0x0005000D
    NAME: ClassVar[str] = "OBSV_Separation"
    separation: FloatValue
    """FLOAT: view separation for stereoscopic views"""


@dataclass(slots=True)
class DispWindowParms:
    """DISP_WindowParms (0x00060000): parameters of windows in virtual screen coordinates

    Listed for: DISP.
    """

    TAG: ClassVar[int] = 0x00060000
    NAME: ClassVar[str] = "DISP_WindowParms"
    left: int
    """WORD: the window's left edge, in virtual screen coordinates"""
    top: int
    """WORD: its top edge"""
    width: int
    """WORD: its width"""
    height: int
    """WORD: its height"""


@dataclass(slots=True)
class DispViewStatus:
    """DISP_ViewStatus (0x00060001): status of display

    Listed for: DISP.
    """

    TAG: ClassVar[int] = 0x00060001
    NAME: ClassVar[str] = "DISP_ViewStatus"
    viewstatus: DispViewStatusFlags
    """ULONG"""


@dataclass(slots=True)
class DispFrameRate:
    """DISP_FrameRate (0x00060002): framerate in display

    Listed for: DISP.
    """

    TAG: ClassVar[int] = 0x00060002
    NAME: ClassVar[str] = "DISP_FrameRate"
    framerate: FloatValue
    """FLOAT: frame rate of the display"""


@dataclass(slots=True)
class BackGroundTexture:
    """BACK_GroundTexture (0x00070000): index to ground texture

    Listed for: BACK.
    """

    TAG: ClassVar[int] = 0x00070000
    NAME: ClassVar[str] = "BACK_GroundTexture"
    texindex: int
    """ULONG"""


@dataclass(slots=True)
class BackSkyTexture:
    """BACK_SkyTexture (0x00070001): index to sky texture

    Listed for: BACK.
    """

    TAG: ClassVar[int] = 0x00070001
    NAME: ClassVar[str] = "BACK_SkyTexture"
    texindex: int
    """ULONG"""


@dataclass(slots=True)
class BackEnviroTexture:
    """BACK_EnviroTexture (0x00070002): index to environment texture

    Listed for: BACK.
    """

    TAG: ClassVar[int] = 0x00070002
    NAME: ClassVar[str] = "BACK_EnviroTexture"
    texindex: int
    """ULONG"""


@dataclass(slots=True)
class AttrColourSize:
    """ATTR_ColourSize (0x00080000): number of colour components for attribute

    Listed for: ATTR.
    Errata: R18, R26.
    """

    TAG: ClassVar[int] = 0x00080000
    NAME: ClassVar[str] = "ATTR_ColourSize"
    cols: int
    """UWORD: number of colour components of the colours after it in the record (ctx.cols,
    R18)"""


@dataclass(slots=True)
class AttrDiffuse:
    """ATTR_Diffuse (0x00080001): diffuse colour components

    Listed for: ATTR.
    """

    TAG: ClassVar[int] = 0x00080001
    NAME: ClassVar[str] = "ATTR_Diffuse"
    diffuse: list[FloatValue]
    """ATTFLOAT[ctx.cols]: diffuse colour, one value per colour component"""


@dataclass(slots=True)
class AttrReflect:
    """ATTR_Reflect (0x00080002): reflected colour components

    Listed for: ATTR.
    """

    TAG: ClassVar[int] = 0x00080002
    NAME: ClassVar[str] = "ATTR_Reflect"
    reflect: list[FloatValue]
    """ATTFLOAT[ctx.cols]: reflected colour, one value per colour component"""


@dataclass(slots=True)
class AttrTransmit:
    """ATTR_Transmit (0x00080003): transmitted colour components

    Listed for: ATTR.
    """

    TAG: ClassVar[int] = 0x00080003
    NAME: ClassVar[str] = "ATTR_Transmit"
    transmit: list[FloatValue]
    """ATTFLOAT[ctx.cols]: transmitted colour, one value per colour component"""


@dataclass(slots=True)
class AttrAmbient:
    """ATTR_Ambient (0x00080004): ambient colour components

    Listed for: ATTR.
    """

    TAG: ClassVar[int] = 0x00080004
    NAME: ClassVar[str] = "ATTR_Ambient"
    ambient: list[FloatValue]
    """ATTFLOAT[ctx.cols]: ambient colour, one value per colour component"""


@dataclass(slots=True)
class AttrIllumin:
    """ATTR_Illumin (0x00080005): illuminated colour components

    Listed for: ATTR.
    """

    TAG: ClassVar[int] = 0x00080005
    NAME: ClassVar[str] = "ATTR_Illumin"
    illumin: list[FloatValue]
    """ATTFLOAT[ctx.cols]: illuminated (self-lit) colour, one value per colour component"""


@dataclass(slots=True)
class AttrOpacity:
    """ATTR_Opacity (0x00080006): opacity (the source repeats 'illuminated colour components')

    Listed for: ATTR.
    """

    TAG: ClassVar[int] = 0x00080006
    NAME: ClassVar[str] = "ATTR_Opacity"
    opacity: FloatValue
    """ATTFLOAT: opacity (the source repeats 'illuminated colour components' here)"""


@dataclass(slots=True)
class AttrIndexRefract:
    """ATTR_IndexRefract (0x00080007): indices of refraction for each colour components

    Listed for: ATTR.
    """

    TAG: ClassVar[int] = 0x00080007
    NAME: ClassVar[str] = "ATTR_IndexRefract"
    indexref: list[FloatValue]
    """FLOAT[ctx.cols]: index of refraction, one per colour component"""


@dataclass(slots=True)
class AttrSpecHighLight:
    """ATTR_SpecHighLight (0x00081000): parameters for specular highlights

    Listed for: ATTR.
    """

    TAG: ClassVar[int] = 0x00081000
    NAME: ClassVar[str] = "ATTR_SpecHighLight"
    specularpercent: FloatValue
    """ATTFLOAT: strength of the specular highlight"""
    roughness: FloatValue
    """ATTFLOAT: roughness of the surface for the specular highlight"""


@dataclass(slots=True)
class AttrPhongHighLight:
    """ATTR_PhongHighLight (0x00081001): parameters for Phong highlights

    Listed for: ATTR.
    """

    TAG: ClassVar[int] = 0x00081001
    NAME: ClassVar[str] = "ATTR_PhongHighLight"
    phongpercent: FloatValue
    """ATTFLOAT: strength of the Phong highlight"""
    phongsize: FloatValue
    """ATTFLOAT: size (exponent) of the Phong highlight"""


@dataclass(slots=True)
class AttrHighlightColour:
    """ATTR_HighlightColour (0x00081002): highlight colour components

    Listed for: ATTR.
    """

    TAG: ClassVar[int] = 0x00081002
    NAME: ClassVar[str] = "ATTR_HighlightColour"
    highlight: list[FloatValue]
    """ATTFLOAT[ctx.cols]: highlight colour, one value per colour component"""


@dataclass(slots=True)
class AttrLightIntensity:
    """ATTR_LightIntensity (0x00082000): intensity of light source

    Listed for: ATTR.
    """

    TAG: ClassVar[int] = 0x00082000
    NAME: ClassVar[str] = "ATTR_LightIntensity"
    intensity: FloatValue
    """ATTFLOAT: intensity of the light source"""


@dataclass(slots=True)
class AttrLightDirection:
    """ATTR_LightDirection (0x00082001): direction of light source

    Listed for: ATTR.
    """

    TAG: ClassVar[int] = 0x00082001
    NAME: ClassVar[str] = "ATTR_LightDirection"
    dir: list[FloatValue]
    """COORFLOAT[3]: direction of the light source (x, y, z)"""


@dataclass(slots=True)
class AttrConeLight:
    """ATTR_ConeLight (0x00082002): parameters for conic light source

    Listed for: ATTR.
    """

    TAG: ClassVar[int] = 0x00082002
    NAME: ClassVar[str] = "ATTR_ConeLight"
    coneangle: FloatValue
    """FLOAT"""
    conedeltaangle: FloatValue
    """FLOAT"""
    beamdistrib: FloatValue
    """FLOAT: how the beam's intensity is distributed across the cone"""


@dataclass(slots=True)
class AttrAreaLight:
    """ATTR_AreaLight (0x00082003): sample grid size for area light source

    Listed for: ATTR.
    """

    TAG: ClassVar[int] = 0x00082003
    NAME: ClassVar[str] = "ATTR_AreaLight"
    width: int
    """UWORD: samples across the area light's grid"""
    height: int
    """UWORD: samples down the grid"""


@dataclass(slots=True)
class AttrFog:
    """ATTR_Fog (0x0008301F): fog parameters: fog colours and distance to start fog

    Listed for: ATTR.
    Errata: R15.
    """

    TAG: ClassVar[int] = 0x0008301F
    NAME: ClassVar[str] = "ATTR_Fog"
    col: list[FloatValue]
    """ATTFLOAT[ctx.cols]: fog colour, one value per colour component"""
    mindist: FloatValue
    """FLOAT"""


@dataclass(slots=True)
class AttrDepthCue:
    """ATTR_DepthCue (0x00083020): depth cue parameters: min. and max. distance over which
    depth cueing will occur

    Listed for: ATTR.
    Errata: R15.
    """

    TAG: ClassVar[int] = 0x00083020
    NAME: ClassVar[str] = "ATTR_DepthCue"
    col: list[FloatValue]
    """ATTFLOAT[ctx.cols]: depth-cue colour, one value per colour component"""
    mindist: FloatValue
    """FLOAT"""
    maxdist: FloatValue
    """FLOAT"""


@dataclass(slots=True)
class AttrEnvironIllumin:
    """ATTR_EnvironIllumin (0x00083021): ambient illumination color components

    Listed for: ATTR.
    Errata: R15.
    """

    TAG: ClassVar[int] = 0x00083021
    NAME: ClassVar[str] = "ATTR_EnvironIllumin"
    illum: list[FloatValue]
    """ATTFLOAT[ctx.cols]: ambient illumination of the environment, one value per colour component"""


@dataclass(slots=True)
class AttrEnvIndexRefract:
    """ATTR_EnvIndexRefract (0x00083022): index of refraction of the environment

    Listed for: ATTR.
    Errata: R15.
    """

    TAG: ClassVar[int] = 0x00083022
    NAME: ClassVar[str] = "ATTR_EnvIndexRefract"
    index: FloatValue
    """FLOAT: index of refraction of the environment"""


@dataclass(slots=True)
class TxtrDefault:
    """TXTR_Default (0x00090000): index to default attribute: serves as a base attribute to
    provide defaults to values not modified by additional
    texture tags

    Listed for: TXTR.
    Errata: R19.
    """

    TAG: ClassVar[int] = 0x00090000
    NAME: ClassVar[str] = "TXTR_Default"
    attindex: int
    """ULONG"""


@dataclass(slots=True)
class TxtrRenderType:
    """TXTR_RenderType (0x00090001): tags following this one will define textures for the
    specified type of rendering

    Listed for: TXTR.
    """

    TAG: ClassVar[int] = 0x00090001
    NAME: ClassVar[str] = "TXTR_RenderType"
    rendertype: TxtrRenderTypeFlags
    """ULONG"""


@dataclass(slots=True)
class TxtrSpace:
    """TXTR_Space (0x00090002): the size of texture space

    Listed for: TXTR.
    Errata: R18, R26.
    """

    TAG: ClassVar[int] = 0x00090002
    NAME: ClassVar[str] = "TXTR_Space"
    size: int
    """UWORD: dimensions of the texture space for the tags after it in the record (ctx.size,
    R18)"""


@dataclass(slots=True)
class TxtrBoundingBox:
    """TXTR_BoundingBox (0x00090003): bounding box of n-dimensional texture space

    Listed for: TXTR.
    """

    TAG: ClassVar[int] = 0x00090003
    NAME: ClassVar[str] = "TXTR_BoundingBox"
    low: list[FloatValue]
    """COORFLOAT[ctx.size]: lowest corner of the n-dimensional texture space"""
    high: list[FloatValue]
    """COORFLOAT[ctx.size]: highest corner"""


@dataclass(slots=True)
class TxtrCenter:
    """TXTR_Center (0x00090004): limits of n-dimensional texture space

    Listed for: TXTR.
    """

    TAG: ClassVar[int] = 0x00090004
    NAME: ClassVar[str] = "TXTR_Center"
    cen: list[FloatValue]
    """COORFLOAT[ctx.size]: limits (centre) of the n-dimensional texture space"""


@dataclass(slots=True)
class TxtrBitMap:
    """TXTR_BitMap (0x00090005): bitmap texture

    Listed for: TXTR.
    """

    TAG: ClassVar[int] = 0x00090005
    NAME: ClassVar[str] = "TXTR_BitMap"
    name: str
    """UBYTE[namelen]: (not null terminated)"""
    channel: int
    """UWORD: the bitmap's channel (the source does not say more; converters write 0, R34)"""


@dataclass(slots=True)
class TxtrChecker:
    """TXTR_Checker (0x00091000): checker texture

    Listed for: TXTR.
    """

    TAG: ClassVar[int] = 0x00091000
    NAME: ClassVar[str] = "TXTR_Checker"
    scale: list[FloatValue]
    """COORFLOAT[ctx.size]: size of a square in each dimension of texture space"""
    att: list[int]
    """ULONG[2]"""


@dataclass(slots=True)
class TxtrGradient:
    """TXTR_Gradient (0x00091001): gradient texture

    Listed for: TXTR.
    """

    TAG: ClassVar[int] = 0x00091001
    NAME: ClassVar[str] = "TXTR_Gradient"
    att: list[int]
    """ULONG[ctx.size * 2]"""


@dataclass(slots=True)
class TxtrBrick:
    """TXTR_Brick (0x00091002): brick texture

    Listed for: TXTR.
    """

    TAG: ClassVar[int] = 0x00091002
    NAME: ClassVar[str] = "TXTR_Brick"
    mortscale: FloatValue
    """COORFLOAT: thickness of mortar"""
    scale: list[FloatValue]
    """COORFLOAT[ctx.size]: size of brick"""
    attindex: list[int]
    """ULONG[2]"""


@dataclass(slots=True)
class TxtrWood:
    """TXTR_Wood (0x00091003): wood texture: indices to attributes for light-coloured wood,
    dark-coloured wood and base attributes

    Listed for: TXTR.
    """

    TAG: ClassVar[int] = 0x00091003
    NAME: ClassVar[str] = "TXTR_Wood"
    ringscale: FloatValue
    """FLOAT: the source types it lower-case `float`"""
    lightcolour: int
    """ULONG"""
    darkcolour: int
    """ULONG"""


@dataclass(slots=True)
class TxtrWave:
    """TXTR_Wave (0x00092000): wave normal mapping

    Listed for: TXTR.
    """

    TAG: ClassVar[int] = 0x00092000
    NAME: ClassVar[str] = "TXTR_Wave"
    displacement: int
    """BOOL: whether the wave displaces the surface, or only its normals (BOOL)"""
    phase: FloatValue
    """FLOAT: phase of the wave"""
    amplitude: FloatValue
    """FLOAT: amplitude of the wave"""
    wavelength: FloatValue
    """FLOAT: wavelength of the wave"""
    damping: FloatValue
    """FLOAT: damping of the wave"""


@dataclass(slots=True)
class TxtrBumpMap:
    """TXTR_BumpMap (0x00092001): bump map texture (requires TXTR_BitMap tag to precede it)

    Listed for: TXTR.
    Errata: R23.
    """

    TAG: ClassVar[int] = 0x00092001
    NAME: ClassVar[str] = "TXTR_BumpMap"
    minheight: FloatValue
    """FLOAT: height the bitmap's lowest value gives"""
    maxheight: FloatValue
    """FLOAT: height its highest value gives"""


Tag: TypeAlias = (
      Ob3dName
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
    | TxtrBumpMap
)


@dataclass(slots=True)
class PrefChunk:
    """PREF: Preferences for the reader code as well as any program preferences. "The
    character array Prefs consists of lines of ASCII text terminated by
    newlines (\\n). The NumLines field tells you how many lines in case you
    want to read it in a line at a time.\"

    Presence: optional.
    """

    ID: ClassVar[str] = "PREF"
    prefs: str
    """UBYTE[prefsize]: lines of text, each `variable=value(s)` ending in a newline"""


@dataclass(slots=True)
class MacrRecord:
    """One record of a MACR chunk."""

    name: str
    """UBYTE[namelen]: name of macro"""
    macro: str
    """UBYTE[macsize]: lines of text ending in newlines"""


@dataclass(slots=True)
class MacrChunk:
    """MACR: Stores ASCII macros such as AREXX macros or scripts. "The character
    array Macro consists of lines of ASCII text terminated by newlines
    (\\n). The field maclines tells you how many lines of text are in the
    macro in case you want to read it one line at a time.\"

    Presence: optional.
    """

    ID: ClassVar[str] = "MACR"
    records: list[MacrRecord] = field(default_factory=list)


@dataclass(slots=True)
class SbasRecord:
    """One record of a SBAS chunk."""

    basisnum: SbasBasisNumberEnum
    """UWORD: basis number"""
    step: int
    """UWORD: point step"""
    basis: list[FloatValue]
    """COORFLOAT[16]: basis matrix"""


@dataclass(slots=True)
class SbasChunk:
    """SBAS: Defines the basis matrix to convert the control points of the spline to
    coefficients for the cubic equation that describes the spline. "This
    chunk is only required if bicubic surfaces or splines are stored in the
    file. The step parameter dictates how to apply the basis matrix to
    splines which use more than 4 control points but are still cubic in
    nature.\"

    Presence: optional; required if bicubic surfaces or splines are stored.
    """

    ID: ClassVar[str] = "SBAS"
    records: list[SbasRecord] = field(default_factory=list)


@dataclass(slots=True)
class TrgbRecord:
    """One record of a TRGB chunk."""

    to_rgb: list[FloatValue]
    """FLOAT[NumColours * 3]: transformation matrix: for each colour component, its factors for R, G and B"""


@dataclass(slots=True)
class TrgbChunk:
    """TRGB: "This chunk is optional if all colour data is specified using the RGB
    colour model. For any other colour model, this chunk should be present
    in order to specify the number of components used for colours as well as
    the transformation matrix used to multiply the colours in the file to
    RGB.\"

    Presence: optional.
    """

    ID: ClassVar[str] = "TRGB"
    records: list[TrgbRecord] = field(default_factory=list)


@dataclass(slots=True)
class VertRecord:
    """One record of a VERT chunk."""

    tags: list[Tag]
    """tags"""


@dataclass(slots=True)
class VertChunk:
    """VERT: "The VERT chunk stores all vertex information. This structure is now
    tag-based to allow for future expansion and flexibility.\"

    Presence: optional only when HIER chunk is present else not included.
    """

    ID: ClassVar[str] = "VERT"
    records: list[VertRecord] = field(default_factory=list)


@dataclass(slots=True)
class EdgeRecord:
    """One record of a EDGE chunk."""

    points: list[int]
    """ULONG[2]: index to two points of edge"""
    tags: list[Tag]
    """tags: hook for future tags"""


@dataclass(slots=True)
class EdgeChunk:
    """EDGE: "The EDGE chunk stores all edges for programs that use a wireframe
    representation in their editors or renderers. Programs that do not
    require edges do not need to store this chunk in their files.\"

    Presence: optional; if VERT chunk is missing, it is not included.
    """

    ID: ClassVar[str] = "EDGE"
    records: list[EdgeRecord] = field(default_factory=list)


@dataclass(slots=True)
class SplnRecord:
    """One record of a SPLN chunk."""

    points: list[int]
    """ULONG[numpts]: control pts indices"""
    tags: list[Tag]
    """tags"""


@dataclass(slots=True)
class SplnChunk:
    """SPLN: "The SPLN chunk is used to store any spline information. By using
    various tags, any cubic spline or NURB (non-uniform rational B-spline)
    can be stored.\"

    Presence: optional; if VERT chunk is missing, it is not included.
    """

    ID: ClassVar[str] = "SPLN"
    records: list[SplnRecord] = field(default_factory=list)


@dataclass(slots=True)
class PrimRecord:
    """One record of a PRIM chunk."""

    tags: list[Tag]
    """tags"""


@dataclass(slots=True)
class PrimChunk:
    """PRIM: "This chunk will be used to specify primitive objects. It is tag-based,
    allowing for expansion as different primitives are supported in the
    future." It can store any primitive including bicubic surfaces, NURB
    surfaces or polygons.

    Presence: optional unless HIER and VERT chunk are missing.
    """

    ID: ClassVar[str] = "PRIM"
    records: list[PrimRecord] = field(default_factory=list)


@dataclass(slots=True)
class HierRecord:
    """One record of a HIER chunk."""

    tags: list[Tag]
    """tags"""


@dataclass(slots=True)
class HierChunk:
    """HIER: The Hierarchy chunk is used to describe the relationships between
    objects, paths and lamps.

    Presence: optional; excluded if file is missing both VERT and LAMP chunks.
    """

    ID: ClassVar[str] = "HIER"
    records: list[HierRecord] = field(default_factory=list)


@dataclass(slots=True)
class AttrRecord:
    """One record of a ATTR chunk."""

    tags: list[Tag]
    """tags"""


@dataclass(slots=True)
class AttrChunk:
    """ATTR: The ATTR chunk stores all information about attributes.

    Presence: optional if TXTR is not present.
    """

    ID: ClassVar[str] = "ATTR"
    records: list[AttrRecord] = field(default_factory=list)


@dataclass(slots=True)
class TxtrRecord:
    """One record of a TXTR chunk."""

    name: str
    """UBYTE[namelen]: name of texture"""
    tags: list[Tag]
    """tags: number of tags for texture"""


@dataclass(slots=True)
class TxtrChunk:
    """TXTR: The TXTR chunk stores all information about textures.

    Presence: optional.
    """

    ID: ClassVar[str] = "TXTR"
    records: list[TxtrRecord] = field(default_factory=list)


@dataclass(slots=True)
class BackChunk:
    """BACK: "The BACK chunk is used to store all information required to describe
    the background of a rendered scene. As needs expand, tags can be added
    to accomodate additional information.\"

    Presence: optional.
    """

    ID: ClassVar[str] = "BACK"
    tags: list[Tag]
    """tags"""


@dataclass(slots=True)
class ObsvRecord:
    """One record of a OBSV chunk."""

    tags: list[Tag]
    """tags"""


@dataclass(slots=True)
class ObsvChunk:
    """OBSV: The OBSV chunk stores all parameters necessary to describe the view.

    Presence: optional.
    """

    ID: ClassVar[str] = "OBSV"
    records: list[ObsvRecord] = field(default_factory=list)


@dataclass(slots=True)
class DispRecord:
    """One record of a DISP chunk."""

    tags: list[Tag]
    """tags"""


@dataclass(slots=True)
class DispChunk:
    """DISP: The DISP chunk is to be used to save the various displays programs use.

    Presence: optional.
    """

    ID: ClassVar[str] = "DISP"
    records: list[DispRecord] = field(default_factory=list)


@dataclass(slots=True)
class RawChunk:
    """A chunk kept verbatim: an unknown ID (R3), or a known chunk that lenient
    decoding could not read (R17).  Written back unchanged."""

    id: str
    """The four-character chunk ID (ISO-8859-1)."""
    data: bytes
    """The chunk's bytes, without header or pad."""


Chunk: TypeAlias = (
      PrefChunk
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
    | RawChunk
)


@dataclass(slots=True)
class Document:
    """A whole FORM OB3D: its chunks in file order."""

    chunks: list[Chunk] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list, compare=False)
    """What lenient decoding kept verbatim and why (not part of the data)."""
