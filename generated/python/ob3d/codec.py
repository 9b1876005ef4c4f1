# Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
"""Decode and encode FORM OB3D files.

The decoder follows R27: the FORM header, then a walk over every chunk
header, then the PREF chunk (whose settings size every float, R4), then
each chunk's content in file order.  Every count is checked against the
bytes left in its chunk before anything is allocated (R28).
"""

from __future__ import annotations

import importlib
import os
import struct
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any, BinaryIO

from . import _messages as M
from ._container import (
    Container,
    FormWriter,
    RecordEncoder,
    Tables,
    decode_file,
    end_of_records,
    seekable,
    stream_file,
)
from ._runtime import (
    FloatCodec,
    ModelProblem,
    Reader,
    check_lines,
    fail,
    fail_model,
    fail_with,
    float_codec,
    latin1,
    length,
    line_count,
    need_len,
    pref_settings,
    put_int,
    put_ints,
    shown_value,
)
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
    FLOAT_KINDS,
    VARIANT_ENCODINGS,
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

_U32 = struct.Struct(">I")
_CONTAINER = Container(
    b'FORM',
    b'OB3D',
    b'PREF',
    "/chunks/PREF",
)
_FORM = _CONTAINER.form_id
_FORM_TYPE = _CONTAINER.form_type


class Settings:
    """The FORM-wide settings of its PREF chunk: the codec of each float
    kind (R6) and every PREF variable as written (R12)."""

    __slots__ = ("attfloat", "coorfloat", "float", "timefloat", "values", )

    def __init__(self, values: dict[str, tuple[str, int]], text_offset: int = 0) -> None:
        """Raise ValueError naming the offending line for a bad float kind value."""
        self.values = {name: v for name, (v, _) in values.items()}
        self.coorfloat: FloatCodec = _kind_codec("COORFLOAT", values, text_offset)
        self.timefloat: FloatCodec = _kind_codec("TIMEFLOAT", values, text_offset)
        self.attfloat: FloatCodec = _kind_codec("ATTFLOAT", values, text_offset)
        self.float: FloatCodec = _kind_codec("FLOAT", values, text_offset)

    def encodings(self) -> tuple[str, ...]:
        """The variant of each float kind: what decides the bytes (R4)."""
        return (self.coorfloat.variant, self.timefloat.variant, self.attfloat.variant, self.float.variant, )

    def divisor(self, kind: str) -> float:
        """TIMEBASE or ATTBASE for the integer variants of ``kind``; 1 if unset or not a number."""
        var = FLOAT_KINDS[kind][3]
        try:
            return float(self.values.get(var, "1")) if var else 1.0
        except ValueError:
            return 1.0


class PrefValueError(ValueError):
    def __init__(self, message: str, offset: int) -> None:
        super().__init__(message)
        self.offset = offset


def _kind_codec(kind: str, values: dict[str, tuple[str, int]], text_offset: int) -> FloatCodec:
    var, allowed, default, _ = FLOAT_KINDS[kind]
    variant, line = values.get(var, (default, 0))
    if variant not in allowed:
        raise PrefValueError(M.pref_variant(var, shown_value(variant), ", ".join(allowed))[1], text_offset + line)
    return float_codec(variant, VARIANT_ENCODINGS[variant])


DEFAULT_SETTINGS = Settings({})


def settings_of(doc: Document) -> Settings:
    """The settings of a document's PREF chunk (defaults without one)."""
    for chunk in doc.chunks:
        if type(chunk) is PrefChunk:
            return Settings(pref_settings(chunk.prefs))
    return DEFAULT_SETTINGS


class _State:
    """Record state (R18, R26): set by context tags, read by size rules."""

    __slots__ = ("cols", "prim_numpts", "size", "spln_numpts", )

    def __init__(self) -> None:
        self.cols: int = 3
        self.size: int = 3
        self.prim_numpts: int | None = None
        self.spln_numpts: int | None = None


# ---------------------------------------------------------------- tags


def _d_ob3d_name(r: Reader, s: Settings, st: _State) -> Ob3dName:
    v_namelen = r.read_int(2, False, '/tags/OB3D_Name/fields/0')
    v_name = r.text(v_namelen, '/tags/OB3D_Name/fields/1')
    return Ob3dName(v_name)


def _e_ob3d_name(out: bytearray, t: Ob3dName, s: Settings, st: _State) -> None:
    out += b'\x00\x00\x00\x00'
    v_namelen = length(t.name, "name", True)
    if v_namelen > 65535:
        raise ModelProblem(M.model_too_long("UWORD")[1], "name")
    put_int(out, v_namelen, 2, False, 'namelen')
    out += latin1(t.name, 'name')


def _d_ob3d_parent(r: Reader, s: Settings, st: _State) -> Ob3dParent:
    v_parent = r.u32('/tags/OB3D_Parent/fields/0')
    return Ob3dParent(v_parent)


def _e_ob3d_parent(out: bytearray, t: Ob3dParent, s: Settings, st: _State) -> None:
    out += b'\x00\x00\x00\x01'
    put_int(out, t.parent, 4, False, 'parent')


def _d_ob3d_clone(r: Reader, s: Settings, st: _State) -> Ob3dClone:
    v_clone = r.u32('/tags/OB3D_Clone/fields/0')
    return Ob3dClone(v_clone)


def _e_ob3d_clone(out: bytearray, t: Ob3dClone, s: Settings, st: _State) -> None:
    out += b'\x00\x00\x00\x02'
    put_int(out, t.clone, 4, False, 'clone')


def _d_ob3d_rel_surf(r: Reader, s: Settings, st: _State) -> Ob3dRelSurf:
    v_relsurf = r.u32('/tags/OB3D_RelSurf/fields/0')
    return Ob3dRelSurf(v_relsurf)


def _e_ob3d_rel_surf(out: bytearray, t: Ob3dRelSurf, s: Settings, st: _State) -> None:
    out += b'\x00\x00\x00\x03'
    put_int(out, t.relsurf, 4, False, 'relsurf')


def _d_ob3d_time_stamp(r: Reader, s: Settings, st: _State) -> Ob3dTimeStamp:
    v_timestamp = s.timefloat.read(r, '/tags/OB3D_TimeStamp/fields/0')
    return Ob3dTimeStamp(v_timestamp)


def _e_ob3d_time_stamp(out: bytearray, t: Ob3dTimeStamp, s: Settings, st: _State) -> None:
    out += b'\x00\x00\x00\x04'
    s.timefloat.write_n(out, (t.timestamp,), 'timestamp')


def _d_ob3d_cycle(r: Reader, s: Settings, st: _State) -> Ob3dCycle:
    v_start = s.timefloat.read(r, '/tags/OB3D_Cycle/fields/0')
    v_length = s.timefloat.read(r, '/tags/OB3D_Cycle/fields/1')
    return Ob3dCycle(v_start, v_length)


def _e_ob3d_cycle(out: bytearray, t: Ob3dCycle, s: Settings, st: _State) -> None:
    out += b'\x00\x00\x00\x05'
    s.timefloat.write_n(out, (t.start,), 'start')
    s.timefloat.write_n(out, (t.length,), 'length')


def _d_ob3d_interpolation(r: Reader, s: Settings, st: _State) -> Ob3dInterpolation:
    v_status = r.u32('/tags/OB3D_Interpolation/fields/0')
    v_status = Ob3dInterpolationFlags(v_status)
    return Ob3dInterpolation(v_status)


def _e_ob3d_interpolation(out: bytearray, t: Ob3dInterpolation, s: Settings, st: _State) -> None:
    out += b'\x00\x00\x00\x06'
    put_int(out, t.status, 4, False, 'status')


def _d_ob3d_texture(r: Reader, s: Settings, st: _State) -> Ob3dTexture:
    v_texture = r.u32('/tags/OB3D_Texture/fields/0')
    return Ob3dTexture(v_texture)


def _e_ob3d_texture(out: bytearray, t: Ob3dTexture, s: Settings, st: _State) -> None:
    out += b'\x00\x00\x00\x07'
    put_int(out, t.texture, 4, False, 'texture')


def _d_ob3d_script(r: Reader, s: Settings, st: _State) -> Ob3dScript:
    v_namelen = r.read_int(2, False, '/tags/OB3D_Script/fields/0')
    v_name = r.text(v_namelen, '/tags/OB3D_Script/fields/1')
    return Ob3dScript(v_name)


def _e_ob3d_script(out: bytearray, t: Ob3dScript, s: Settings, st: _State) -> None:
    out += b'\x00\x00\x00\x08'
    v_namelen = length(t.name, "name", True)
    if v_namelen > 65535:
        raise ModelProblem(M.model_too_long("UWORD")[1], "name")
    put_int(out, v_namelen, 2, False, 'namelen')
    out += latin1(t.name, 'name')


def _d_vert_position(r: Reader, s: Settings, st: _State) -> VertPosition:
    v_position = s.coorfloat.read_n(r, 3, '/tags/VERT_Position/fields/0')
    return VertPosition(v_position)


def _e_vert_position(out: bytearray, t: VertPosition, s: Settings, st: _State) -> None:
    out += b'\x00\x01\x00\x00'
    need_len(t.position, 3, 'position')
    s.coorfloat.write_n(out, t.position, 'position')


def _d_vert_velocity(r: Reader, s: Settings, st: _State) -> VertVelocity:
    v_velocity = s.coorfloat.read_n(r, 3, '/tags/VERT_Velocity/fields/0')
    return VertVelocity(v_velocity)


def _e_vert_velocity(out: bytearray, t: VertVelocity, s: Settings, st: _State) -> None:
    out += b'\x00\x01\x00\x01'
    need_len(t.velocity, 3, 'velocity')
    s.coorfloat.write_n(out, t.velocity, 'velocity')


def _d_spln_basis(r: Reader, s: Settings, st: _State) -> SplnBasis:
    v_basisnum = r.read_int(2, False, '/tags/SPLN_Basis/fields/0')
    v_basisnum = SbasBasisNumberEnum(v_basisnum)
    return SplnBasis(v_basisnum)


def _e_spln_basis(out: bytearray, t: SplnBasis, s: Settings, st: _State) -> None:
    out += b'\x00\x02\x00\x00'
    put_int(out, t.basisnum, 2, False, 'basisnum')


def _d_spln_nurb_order(r: Reader, s: Settings, st: _State) -> SplnNurbOrder:
    v_order = r.read_int(2, False, '/tags/SPLN_NURB_Order/fields/0')
    return SplnNurbOrder(v_order)


def _e_spln_nurb_order(out: bytearray, t: SplnNurbOrder, s: Settings, st: _State) -> None:
    out += b'\x00\x02\x00\x01'
    put_int(out, t.order, 2, False, 'order')


def _d_spln_trim_surf(r: Reader, s: Settings, st: _State) -> SplnTrimSurf:
    v_trimsurf = r.u32('/tags/SPLN_TrimSurf/fields/0')
    return SplnTrimSurf(v_trimsurf)


def _e_spln_trim_surf(out: bytearray, t: SplnTrimSurf, s: Settings, st: _State) -> None:
    out += b'\x00\x02\x00\x02'
    put_int(out, t.trimsurf, 4, False, 'trimsurf')


def _d_spln_nurb_knots(r: Reader, s: Settings, st: _State) -> SplnNurbKnots:
    v_num = r.read_int(2, False, '/tags/SPLN_NURBKnots/fields/0')
    r.check_count(v_num, 2, '/tags/SPLN_NURBKnots/fields/1', 'knots')
    v_knots = s.float.read_n(r, v_num, '/tags/SPLN_NURBKnots/fields/1')
    return SplnNurbKnots(v_knots)


def _e_spln_nurb_knots(out: bytearray, t: SplnNurbKnots, s: Settings, st: _State) -> None:
    out += b'\x00\x02\x00\x03'
    v_num = length(t.knots, "knots")
    if v_num > 65535:
        raise ModelProblem(M.model_too_long("UWORD")[1], "knots")
    put_int(out, v_num, 2, False, 'num')
    s.float.write_n(out, t.knots, 'knots')


def _d_spln_nurb_weights(r: Reader, s: Settings, st: _State) -> SplnNurbWeights:
    c_spln_numpts = st.spln_numpts
    if c_spln_numpts is None:
        fail_with(
            M.state_unknown("count-mismatch", "SPLN_NURBWeights", "spln_numpts"),
            r.pos,
            "/tags/SPLN_NURBWeights/fields/0",
        )
    r.check_count(c_spln_numpts, 2, '/tags/SPLN_NURBWeights/fields/0', 'weights')
    v_weights = s.coorfloat.read_n(r, c_spln_numpts, '/tags/SPLN_NURBWeights/fields/0')
    return SplnNurbWeights(v_weights)


def _e_spln_nurb_weights(out: bytearray, t: SplnNurbWeights, s: Settings, st: _State) -> None:
    out += b'\x00\x02\x00\x04'
    c_spln_numpts = st.spln_numpts
    if c_spln_numpts is None:
        raise ModelProblem(M.state_unknown("bad-model", "SPLN_NURBWeights", "spln_numpts")[1], "weights")
    need_len(t.weights, c_spln_numpts, 'weights')
    s.coorfloat.write_n(out, t.weights, 'weights')


def _d_prim_points(r: Reader, s: Settings, st: _State) -> PrimPoints:
    v_numpts = r.u32('/tags/PRIM_Points/fields/0')
    st.prim_numpts = v_numpts
    r.check_count(v_numpts, 4, '/tags/PRIM_Points/fields/1', 'points')
    v_points = r.ints(4, False, v_numpts, '/tags/PRIM_Points/fields/1')
    return PrimPoints(v_points)


def _e_prim_points(out: bytearray, t: PrimPoints, s: Settings, st: _State) -> None:
    out += b'\x00\x03\x00\x00'
    v_numpts = length(t.points, "points")
    if v_numpts > 4294967295:
        raise ModelProblem(M.model_too_long("ULONG")[1], "points")
    put_int(out, v_numpts, 4, False, 'numpts')
    st.prim_numpts = v_numpts
    put_ints(out, t.points, 4, False, 'points')


def _d_prim_poly_smoothing(r: Reader, s: Settings, st: _State) -> PrimPolySmoothing:
    v_smoothing = r.read_int(2, False, '/tags/PRIM_PolySmoothing/fields/0')
    v_smoothing = PrimPolySmoothingEnum(v_smoothing)
    return PrimPolySmoothing(v_smoothing)


def _e_prim_poly_smoothing(out: bytearray, t: PrimPolySmoothing, s: Settings, st: _State) -> None:
    out += b'\x00\x03\x00\x01'
    put_int(out, t.smoothing, 2, False, 'smoothing')


def _d_prim_surf_basis(r: Reader, s: Settings, st: _State) -> PrimSurfBasis:
    v_ubasis = r.read_int(2, False, '/tags/PRIM_SurfBasis/fields/0')
    v_ubasis = SbasBasisNumberEnum(v_ubasis)
    v_vbasis = r.read_int(2, False, '/tags/PRIM_SurfBasis/fields/1')
    v_vbasis = SbasBasisNumberEnum(v_vbasis)
    return PrimSurfBasis(v_ubasis, v_vbasis)


def _e_prim_surf_basis(out: bytearray, t: PrimSurfBasis, s: Settings, st: _State) -> None:
    out += b'\x00\x03\x10\x00'
    put_int(out, t.ubasis, 2, False, 'ubasis')
    put_int(out, t.vbasis, 2, False, 'vbasis')


def _d_prim_nurb_order(r: Reader, s: Settings, st: _State) -> PrimNurbOrder:
    v_uorder = r.read_int(2, False, '/tags/PRIM_NURBOrder/fields/0')
    v_vorder = r.read_int(2, False, '/tags/PRIM_NURBOrder/fields/1')
    return PrimNurbOrder(v_uorder, v_vorder)


def _e_prim_nurb_order(out: bytearray, t: PrimNurbOrder, s: Settings, st: _State) -> None:
    out += b'\x00\x03\x10\x01'
    put_int(out, t.uorder, 2, False, 'uorder')
    put_int(out, t.vorder, 2, False, 'vorder')


def _d_prim_contours(r: Reader, s: Settings, st: _State) -> PrimContours:
    v_ucon = r.read_int(2, False, '/tags/PRIM_Contours/fields/0')
    v_vcon = r.read_int(2, False, '/tags/PRIM_Contours/fields/1')
    return PrimContours(v_ucon, v_vcon)


def _e_prim_contours(out: bytearray, t: PrimContours, s: Settings, st: _State) -> None:
    out += b'\x00\x03\x10\x02'
    put_int(out, t.ucon, 2, False, 'ucon')
    put_int(out, t.vcon, 2, False, 'vcon')


def _d_prim_nurb_knots(r: Reader, s: Settings, st: _State) -> PrimNurbKnots:
    v_unum = r.read_int(2, False, '/tags/PRIM_NURBKnots/fields/0')
    v_vnum = r.read_int(2, False, '/tags/PRIM_NURBKnots/fields/1')
    r.check_count(v_unum, 2, '/tags/PRIM_NURBKnots/fields/2', 'uknots')
    v_uknots = s.float.read_n(r, v_unum, '/tags/PRIM_NURBKnots/fields/2')
    r.check_count(v_vnum, 2, '/tags/PRIM_NURBKnots/fields/3', 'vknots')
    v_vknots = s.float.read_n(r, v_vnum, '/tags/PRIM_NURBKnots/fields/3')
    return PrimNurbKnots(v_uknots, v_vknots)


def _e_prim_nurb_knots(out: bytearray, t: PrimNurbKnots, s: Settings, st: _State) -> None:
    out += b'\x00\x03\x10\x03'
    v_unum = length(t.uknots, "uknots")
    if v_unum > 65535:
        raise ModelProblem(M.model_too_long("UWORD")[1], "uknots")
    put_int(out, v_unum, 2, False, 'unum')
    v_vnum = length(t.vknots, "vknots")
    if v_vnum > 65535:
        raise ModelProblem(M.model_too_long("UWORD")[1], "vknots")
    put_int(out, v_vnum, 2, False, 'vnum')
    s.float.write_n(out, t.uknots, 'uknots')
    s.float.write_n(out, t.vknots, 'vknots')


def _d_prim_nurb_weights(r: Reader, s: Settings, st: _State) -> PrimNurbWeights:
    c_prim_numpts = st.prim_numpts
    if c_prim_numpts is None:
        fail_with(
            M.state_unknown("count-mismatch", "PRIM_NURBWeights", "prim_numpts"),
            r.pos,
            "/tags/PRIM_NURBWeights/fields/0",
        )
    r.check_count(c_prim_numpts, 2, '/tags/PRIM_NURBWeights/fields/0', 'weights')
    v_weights = s.coorfloat.read_n(r, c_prim_numpts, '/tags/PRIM_NURBWeights/fields/0')
    return PrimNurbWeights(v_weights)


def _e_prim_nurb_weights(out: bytearray, t: PrimNurbWeights, s: Settings, st: _State) -> None:
    out += b'\x00\x03\x10\x04'
    c_prim_numpts = st.prim_numpts
    if c_prim_numpts is None:
        raise ModelProblem(M.state_unknown("bad-model", "PRIM_NURBWeights", "prim_numpts")[1], "weights")
    need_len(t.weights, c_prim_numpts, 'weights')
    s.coorfloat.write_n(out, t.weights, 'weights')


def _d_prim_texture_space(r: Reader, s: Settings, st: _State) -> PrimTextureSpace:
    v_umin = s.float.read(r, '/tags/PRIM_TextureSpace/fields/0')
    v_vmin = s.float.read(r, '/tags/PRIM_TextureSpace/fields/1')
    v_umax = s.float.read(r, '/tags/PRIM_TextureSpace/fields/2')
    v_vmax = s.float.read(r, '/tags/PRIM_TextureSpace/fields/3')
    return PrimTextureSpace(v_umin, v_vmin, v_umax, v_vmax)


def _e_prim_texture_space(out: bytearray, t: PrimTextureSpace, s: Settings, st: _State) -> None:
    out += b'\x00\x03\x10\x05'
    s.float.write_n(out, (t.umin,), 'umin')
    s.float.write_n(out, (t.vmin,), 'vmin')
    s.float.write_n(out, (t.umax,), 'umax')
    s.float.write_n(out, (t.vmax,), 'vmax')


def _d_prim_rectangular_solid(r: Reader, s: Settings, st: _State) -> PrimRectangularSolid:
    return PrimRectangularSolid()


def _e_prim_rectangular_solid(out: bytearray, t: PrimRectangularSolid, s: Settings, st: _State) -> None:
    out += b'\x00\x03 \x00'


def _d_prim_ellipsoid(r: Reader, s: Settings, st: _State) -> PrimEllipsoid:
    return PrimEllipsoid()


def _e_prim_ellipsoid(out: bytearray, t: PrimEllipsoid, s: Settings, st: _State) -> None:
    out += b'\x00\x03 \x01'


def _d_prim_prism(r: Reader, s: Settings, st: _State) -> PrimPrism:
    v_hierindex = r.u32('/tags/PRIM_Prism/fields/0')
    return PrimPrism(v_hierindex)


def _e_prim_prism(out: bytearray, t: PrimPrism, s: Settings, st: _State) -> None:
    out += b'\x00\x03 \x02'
    put_int(out, t.hierindex, 4, False, 'hierindex')


def _d_prim_surface_revolution(r: Reader, s: Settings, st: _State) -> PrimSurfaceRevolution:
    v_axis = r.read_int(2, False, '/tags/PRIM_SurfaceRevolution/fields/0')
    v_axis = PrimRevolutionAxisEnum(v_axis)
    v_anglerev = s.float.read(r, '/tags/PRIM_SurfaceRevolution/fields/1')
    return PrimSurfaceRevolution(v_axis, v_anglerev)


def _e_prim_surface_revolution(out: bytearray, t: PrimSurfaceRevolution, s: Settings, st: _State) -> None:
    out += b'\x00\x03 \x03'
    put_int(out, t.axis, 2, False, 'axis')
    s.float.write_n(out, (t.anglerev,), 'anglerev')


def _d_prim_semi_infinite_space(r: Reader, s: Settings, st: _State) -> PrimSemiInfiniteSpace:
    v_vec_1 = s.coorfloat.read_n(r, 3, '/tags/PRIM_SemiInfiniteSpace/fields/0')
    v_vec_2 = s.coorfloat.read_n(r, 3, '/tags/PRIM_SemiInfiniteSpace/fields/1')
    return PrimSemiInfiniteSpace(v_vec_1, v_vec_2)


def _e_prim_semi_infinite_space(out: bytearray, t: PrimSemiInfiniteSpace, s: Settings, st: _State) -> None:
    out += b'\x00\x03 \x04'
    need_len(t.vec_1, 3, 'vec1')
    s.coorfloat.write_n(out, t.vec_1, 'vec1')
    need_len(t.vec_2, 3, 'vec2')
    s.coorfloat.write_n(out, t.vec_2, 'vec2')


def _d_prim_ri_sphere(r: Reader, s: Settings, st: _State) -> PrimRiSphere:
    v_radius = s.coorfloat.read(r, '/tags/PRIM_RiSphere/fields/0')
    v_zmin = s.coorfloat.read(r, '/tags/PRIM_RiSphere/fields/1')
    v_zmax = s.coorfloat.read(r, '/tags/PRIM_RiSphere/fields/2')
    v_thetamax = s.float.read(r, '/tags/PRIM_RiSphere/fields/3')
    return PrimRiSphere(v_radius, v_zmin, v_zmax, v_thetamax)


def _e_prim_ri_sphere(out: bytearray, t: PrimRiSphere, s: Settings, st: _State) -> None:
    out += b'\x00\x03 \x05'
    s.coorfloat.write_n(out, (t.radius,), 'radius')
    s.coorfloat.write_n(out, (t.zmin,), 'zmin')
    s.coorfloat.write_n(out, (t.zmax,), 'zmax')
    s.float.write_n(out, (t.thetamax,), 'thetamax')


def _d_prim_ri_cone(r: Reader, s: Settings, st: _State) -> PrimRiCone:
    v_radius = s.coorfloat.read(r, '/tags/PRIM_RiCone/fields/0')
    v_height = s.coorfloat.read(r, '/tags/PRIM_RiCone/fields/1')
    v_thetamax = s.float.read(r, '/tags/PRIM_RiCone/fields/2')
    return PrimRiCone(v_radius, v_height, v_thetamax)


def _e_prim_ri_cone(out: bytearray, t: PrimRiCone, s: Settings, st: _State) -> None:
    out += b'\x00\x03 \x06'
    s.coorfloat.write_n(out, (t.radius,), 'radius')
    s.coorfloat.write_n(out, (t.height,), 'height')
    s.float.write_n(out, (t.thetamax,), 'thetamax')


def _d_prim_ri_disk(r: Reader, s: Settings, st: _State) -> PrimRiDisk:
    v_radius = s.coorfloat.read(r, '/tags/PRIM_RiDisk/fields/0')
    v_height = s.coorfloat.read(r, '/tags/PRIM_RiDisk/fields/1')
    v_thetamax = s.float.read(r, '/tags/PRIM_RiDisk/fields/2')
    return PrimRiDisk(v_radius, v_height, v_thetamax)


def _e_prim_ri_disk(out: bytearray, t: PrimRiDisk, s: Settings, st: _State) -> None:
    out += b'\x00\x03 \x07'
    s.coorfloat.write_n(out, (t.radius,), 'radius')
    s.coorfloat.write_n(out, (t.height,), 'height')
    s.float.write_n(out, (t.thetamax,), 'thetamax')


def _d_prim_ri_cylinder(r: Reader, s: Settings, st: _State) -> PrimRiCylinder:
    v_radius = s.coorfloat.read(r, '/tags/PRIM_RiCylinder/fields/0')
    v_zmin = s.coorfloat.read(r, '/tags/PRIM_RiCylinder/fields/1')
    v_zmax = s.coorfloat.read(r, '/tags/PRIM_RiCylinder/fields/2')
    v_thetamax = s.float.read(r, '/tags/PRIM_RiCylinder/fields/3')
    return PrimRiCylinder(v_radius, v_zmin, v_zmax, v_thetamax)


def _e_prim_ri_cylinder(out: bytearray, t: PrimRiCylinder, s: Settings, st: _State) -> None:
    out += b'\x00\x03 \x08'
    s.coorfloat.write_n(out, (t.radius,), 'radius')
    s.coorfloat.write_n(out, (t.zmin,), 'zmin')
    s.coorfloat.write_n(out, (t.zmax,), 'zmax')
    s.float.write_n(out, (t.thetamax,), 'thetamax')


def _d_prim_hyperboloid(r: Reader, s: Settings, st: _State) -> PrimHyperboloid:
    v_point_1 = s.coorfloat.read_n(r, 3, '/tags/PRIM_Hyperboloid/fields/0')
    v_point_2 = s.coorfloat.read_n(r, 3, '/tags/PRIM_Hyperboloid/fields/1')
    v_thetamax = s.float.read(r, '/tags/PRIM_Hyperboloid/fields/2')
    return PrimHyperboloid(v_point_1, v_point_2, v_thetamax)


def _e_prim_hyperboloid(out: bytearray, t: PrimHyperboloid, s: Settings, st: _State) -> None:
    out += b'\x00\x03 \t'
    need_len(t.point_1, 3, 'point1')
    s.coorfloat.write_n(out, t.point_1, 'point1')
    need_len(t.point_2, 3, 'point2')
    s.coorfloat.write_n(out, t.point_2, 'point2')
    s.float.write_n(out, (t.thetamax,), 'thetamax')


def _d_prim_ri_paraboloid(r: Reader, s: Settings, st: _State) -> PrimRiParaboloid:
    v_radiusmax = s.coorfloat.read(r, '/tags/PRIM_RiParaboloid/fields/0')
    v_zmin = s.coorfloat.read(r, '/tags/PRIM_RiParaboloid/fields/1')
    v_zmax = s.coorfloat.read(r, '/tags/PRIM_RiParaboloid/fields/2')
    v_thetamax = s.float.read(r, '/tags/PRIM_RiParaboloid/fields/3')
    return PrimRiParaboloid(v_radiusmax, v_zmin, v_zmax, v_thetamax)


def _e_prim_ri_paraboloid(out: bytearray, t: PrimRiParaboloid, s: Settings, st: _State) -> None:
    out += b'\x00\x03 \n'
    s.coorfloat.write_n(out, (t.radiusmax,), 'radiusmax')
    s.coorfloat.write_n(out, (t.zmin,), 'zmin')
    s.coorfloat.write_n(out, (t.zmax,), 'zmax')
    s.float.write_n(out, (t.thetamax,), 'thetamax')


def _d_prim_ri_torus(r: Reader, s: Settings, st: _State) -> PrimRiTorus:
    v_majorrad = s.coorfloat.read(r, '/tags/PRIM_RiTorus/fields/0')
    v_minorrad = s.coorfloat.read(r, '/tags/PRIM_RiTorus/fields/1')
    v_phimin = s.coorfloat.read(r, '/tags/PRIM_RiTorus/fields/2')
    v_phimax = s.coorfloat.read(r, '/tags/PRIM_RiTorus/fields/3')
    v_thetamax = s.float.read(r, '/tags/PRIM_RiTorus/fields/4')
    return PrimRiTorus(v_majorrad, v_minorrad, v_phimin, v_phimax, v_thetamax)


def _e_prim_ri_torus(out: bytearray, t: PrimRiTorus, s: Settings, st: _State) -> None:
    out += b'\x00\x03 \x0b'
    s.coorfloat.write_n(out, (t.majorrad,), 'majorrad')
    s.coorfloat.write_n(out, (t.minorrad,), 'minorrad')
    s.coorfloat.write_n(out, (t.phimin,), 'phimin')
    s.coorfloat.write_n(out, (t.phimax,), 'phimax')
    s.float.write_n(out, (t.thetamax,), 'thetamax')


def _d_hier_type(r: Reader, s: Settings, st: _State) -> HierType:
    v_type = r.u32('/tags/HIER_Type/fields/0')
    v_type = HierTypeEnum(v_type)
    return HierType(v_type)


def _e_hier_type(out: bytearray, t: HierType, s: Settings, st: _State) -> None:
    out += b'\x00\x04\x00\x00'
    put_int(out, t.type, 4, False, 'type')


def _d_hier_custom_type_name(r: Reader, s: Settings, st: _State) -> HierCustomTypeName:
    v_namelen = r.read_int(2, False, '/tags/HIER_CustomTypeName/fields/0')
    v_name = r.text(v_namelen, '/tags/HIER_CustomTypeName/fields/1')
    return HierCustomTypeName(v_name)


def _e_hier_custom_type_name(out: bytearray, t: HierCustomTypeName, s: Settings, st: _State) -> None:
    out += b'\x00\x04\x00\x01'
    v_namelen = length(t.name, "name", True)
    if v_namelen > 65535:
        raise ModelProblem(M.model_too_long("UWORD")[1], "name")
    put_int(out, v_namelen, 2, False, 'namelen')
    out += latin1(t.name, 'name')


def _d_hier_hier_status(r: Reader, s: Settings, st: _State) -> HierHierStatus:
    v_status = r.u32('/tags/HIER_HierStatus/fields/0')
    v_status = HierStatusFlags(v_status)
    return HierHierStatus(v_status)


def _e_hier_hier_status(out: bytearray, t: HierHierStatus, s: Settings, st: _State) -> None:
    out += b'\x00\x04\x00\x02'
    put_int(out, t.status, 4, False, 'status')


def _d_hier_bounding_box(r: Reader, s: Settings, st: _State) -> HierBoundingBox:
    v_low = s.float.read_n(r, 3, '/tags/HIER_BoundingBox/fields/0')
    v_high = s.float.read_n(r, 3, '/tags/HIER_BoundingBox/fields/1')
    return HierBoundingBox(v_low, v_high)


def _e_hier_bounding_box(out: bytearray, t: HierBoundingBox, s: Settings, st: _State) -> None:
    out += b'\x00\x04\x00\x03'
    need_len(t.low, 3, 'low')
    s.float.write_n(out, t.low, 'low')
    need_len(t.high, 3, 'high')
    s.float.write_n(out, t.high, 'high')


def _d_hier_lamp_type(r: Reader, s: Settings, st: _State) -> HierLampType:
    v_lamptype = r.read_int(2, False, '/tags/HIER_LampType/fields/0')
    v_lamptype = HierLampTypeEnum(v_lamptype)
    return HierLampType(v_lamptype)


def _e_hier_lamp_type(out: bytearray, t: HierLampType, s: Settings, st: _State) -> None:
    out += b'\x00\x04\x00\x04'
    put_int(out, t.lamptype, 2, False, 'lamptype')


def _d_hier_size(r: Reader, s: Settings, st: _State) -> HierSize:
    v_size = s.coorfloat.read_n(r, 3, '/tags/HIER_Size/fields/0')
    return HierSize(v_size)


def _e_hier_size(out: bytearray, t: HierSize, s: Settings, st: _State) -> None:
    out += b'\x00\x04\x00\x05'
    need_len(t.size, 3, 'size')
    s.coorfloat.write_n(out, t.size, 'size')


def _d_hier_shear(r: Reader, s: Settings, st: _State) -> HierShear:
    v_shear = s.coorfloat.read_n(r, 6, '/tags/HIER_Shear/fields/0')
    return HierShear(v_shear)


def _e_hier_shear(out: bytearray, t: HierShear, s: Settings, st: _State) -> None:
    out += b'\x00\x04\x00\x06'
    need_len(t.shear, 6, 'shear')
    s.coorfloat.write_n(out, t.shear, 'shear')


def _d_hier_local_origin(r: Reader, s: Settings, st: _State) -> HierLocalOrigin:
    v_locorig = s.coorfloat.read_n(r, 3, '/tags/HIER_LocalOrigin/fields/0')
    return HierLocalOrigin(v_locorig)


def _e_hier_local_origin(out: bytearray, t: HierLocalOrigin, s: Settings, st: _State) -> None:
    out += b'\x00\x04\x00\x07'
    need_len(t.locorig, 3, 'locorig')
    s.coorfloat.write_n(out, t.locorig, 'locorig')


def _d_hier_velocity(r: Reader, s: Settings, st: _State) -> HierVelocity:
    v_velocity = s.coorfloat.read_n(r, 3, '/tags/HIER_Velocity/fields/0')
    return HierVelocity(v_velocity)


def _e_hier_velocity(out: bytearray, t: HierVelocity, s: Settings, st: _State) -> None:
    out += b'\x00\x04\x00\x08'
    need_len(t.velocity, 3, 'velocity')
    s.coorfloat.write_n(out, t.velocity, 'velocity')


def _d_hier_axes(r: Reader, s: Settings, st: _State) -> HierAxes:
    v_axes = s.coorfloat.read_n(r, 9, '/tags/HIER_Axes/fields/0')
    return HierAxes(v_axes)


def _e_hier_axes(out: bytearray, t: HierAxes, s: Settings, st: _State) -> None:
    out += b'\x00\x04\x00\t'
    need_len(t.axes, 9, 'axes')
    s.coorfloat.write_n(out, t.axes, 'axes')


def _d_hier_ypr_angles(r: Reader, s: Settings, st: _State) -> HierYprAngles:
    v_yprang = s.float.read_n(r, 3, '/tags/HIER_YPRAngles/fields/0')
    return HierYprAngles(v_yprang)


def _e_hier_ypr_angles(out: bytearray, t: HierYprAngles, s: Settings, st: _State) -> None:
    out += b'\x00\x04\x00\n'
    need_len(t.yprang, 3, 'yprang')
    s.float.write_n(out, t.yprang, 'yprang')


def _d_hier_xyz_angles(r: Reader, s: Settings, st: _State) -> HierXyzAngles:
    v_xyzang = s.float.read_n(r, 3, '/tags/HIER_XYZAngles/fields/0')
    return HierXyzAngles(v_xyzang)


def _e_hier_xyz_angles(out: bytearray, t: HierXyzAngles, s: Settings, st: _State) -> None:
    out += b'\x00\x04\x00\x0b'
    need_len(t.xyzang, 3, 'xyzang')
    s.float.write_n(out, t.xyzang, 'xyzang')


def _d_hier_translate(r: Reader, s: Settings, st: _State) -> HierTranslate:
    v_trans = s.coorfloat.read_n(r, 3, '/tags/HIER_Translate/fields/0')
    return HierTranslate(v_trans)


def _e_hier_translate(out: bytearray, t: HierTranslate, s: Settings, st: _State) -> None:
    out += b'\x00\x04\x00\x0c'
    need_len(t.trans, 3, 'trans')
    s.coorfloat.write_n(out, t.trans, 'trans')


def _d_hier_rel_ypr_angles(r: Reader, s: Settings, st: _State) -> HierRelYprAngles:
    v_yprang = s.float.read_n(r, 3, '/tags/HIER_RelYPRAngles/fields/0')
    return HierRelYprAngles(v_yprang)


def _e_hier_rel_ypr_angles(out: bytearray, t: HierRelYprAngles, s: Settings, st: _State) -> None:
    out += b'\x00\x04\x00\r'
    need_len(t.yprang, 3, 'yprang')
    s.float.write_n(out, t.yprang, 'yprang')


def _d_hier_rel_xyz_angles(r: Reader, s: Settings, st: _State) -> HierRelXyzAngles:
    v_xyzang = s.float.read_n(r, 3, '/tags/HIER_RelXYZAngles/fields/0')
    return HierRelXyzAngles(v_xyzang)


def _e_hier_rel_xyz_angles(out: bytearray, t: HierRelXyzAngles, s: Settings, st: _State) -> None:
    out += b'\x00\x04\x00\x0e'
    need_len(t.xyzang, 3, 'xyzang')
    s.float.write_n(out, t.xyzang, 'xyzang')


def _d_obsv_observer_hierarchy(r: Reader, s: Settings, st: _State) -> ObsvObserverHierarchy:
    v_index = r.u32('/tags/OBSV_ObserverHierarchy/fields/0')
    return ObsvObserverHierarchy(v_index)


def _e_obsv_observer_hierarchy(out: bytearray, t: ObsvObserverHierarchy, s: Settings, st: _State) -> None:
    out += b'\x00\x05\x00\x00'
    put_int(out, t.index, 4, False, 'index')


def _d_obsv_target_hierarchy(r: Reader, s: Settings, st: _State) -> ObsvTargetHierarchy:
    v_index = r.u32('/tags/OBSV_TargetHierarchy/fields/0')
    return ObsvTargetHierarchy(v_index)


def _e_obsv_target_hierarchy(out: bytearray, t: ObsvTargetHierarchy, s: Settings, st: _State) -> None:
    out += b'\x00\x05\x00\x01'
    put_int(out, t.index, 4, False, 'index')


def _d_obsv_observer(r: Reader, s: Settings, st: _State) -> ObsvObserver:
    v_observer = s.coorfloat.read_n(r, 3, '/tags/OBSV_Observer/fields/0')
    return ObsvObserver(v_observer)


def _e_obsv_observer(out: bytearray, t: ObsvObserver, s: Settings, st: _State) -> None:
    out += b'\x00\x05\x00\x02'
    need_len(t.observer, 3, 'Observer')
    s.coorfloat.write_n(out, t.observer, 'Observer')


def _d_obsv_target(r: Reader, s: Settings, st: _State) -> ObsvTarget:
    v_target = s.coorfloat.read_n(r, 3, '/tags/OBSV_Target/fields/0')
    return ObsvTarget(v_target)


def _e_obsv_target(out: bytearray, t: ObsvTarget, s: Settings, st: _State) -> None:
    out += b'\x00\x05\x00\x03'
    need_len(t.target, 3, 'Target')
    s.coorfloat.write_n(out, t.target, 'Target')


def _d_obsv_distance(r: Reader, s: Settings, st: _State) -> ObsvDistance:
    v_distance = s.coorfloat.read_n(r, 3, '/tags/OBSV_Distance/fields/0')
    return ObsvDistance(v_distance)


def _e_obsv_distance(out: bytearray, t: ObsvDistance, s: Settings, st: _State) -> None:
    out += b'\x00\x05\x00\x04'
    need_len(t.distance, 3, 'Distance')
    s.coorfloat.write_n(out, t.distance, 'Distance')


def _d_obsv_orientation(r: Reader, s: Settings, st: _State) -> ObsvOrientation:
    v_yprang = s.float.read_n(r, 3, '/tags/OBSV_Orientation/fields/0')
    return ObsvOrientation(v_yprang)


def _e_obsv_orientation(out: bytearray, t: ObsvOrientation, s: Settings, st: _State) -> None:
    out += b'\x00\x05\x00\x05'
    need_len(t.yprang, 3, 'yprang')
    s.float.write_n(out, t.yprang, 'yprang')


def _d_obsv_tilt(r: Reader, s: Settings, st: _State) -> ObsvTilt:
    v_tilt = s.float.read(r, '/tags/OBSV_Tilt/fields/0')
    return ObsvTilt(v_tilt)


def _e_obsv_tilt(out: bytearray, t: ObsvTilt, s: Settings, st: _State) -> None:
    out += b'\x00\x05\x00\x06'
    s.float.write_n(out, (t.tilt,), 'tilt')


def _d_obsv_field_of_view(r: Reader, s: Settings, st: _State) -> ObsvFieldOfView:
    v_fieldofview = s.float.read(r, '/tags/OBSV_FieldofView/fields/0')
    return ObsvFieldOfView(v_fieldofview)


def _e_obsv_field_of_view(out: bytearray, t: ObsvFieldOfView, s: Settings, st: _State) -> None:
    out += b'\x00\x05\x00\x07'
    s.float.write_n(out, (t.fieldofview,), 'fieldofview')


def _d_obsv_recording_medium(r: Reader, s: Settings, st: _State) -> ObsvRecordingMedium:
    v_recwidth = s.float.read(r, '/tags/OBSV_RecordingMedium/fields/0')
    v_recheight = s.float.read(r, '/tags/OBSV_RecordingMedium/fields/1')
    return ObsvRecordingMedium(v_recwidth, v_recheight)


def _e_obsv_recording_medium(out: bytearray, t: ObsvRecordingMedium, s: Settings, st: _State) -> None:
    out += b'\x00\x05\x00\x08'
    s.float.write_n(out, (t.recwidth,), 'recwidth')
    s.float.write_n(out, (t.recheight,), 'recheight')


def _d_obsv_focal_length(r: Reader, s: Settings, st: _State) -> ObsvFocalLength:
    v_focal_length = s.float.read(r, '/tags/OBSV_FocalLength/fields/0')
    return ObsvFocalLength(v_focal_length)


def _e_obsv_focal_length(out: bytearray, t: ObsvFocalLength, s: Settings, st: _State) -> None:
    out += b'\x00\x05\x00\t'
    s.float.write_n(out, (t.focal_length,), 'FocalLength')


def _d_obsv_aperture(r: Reader, s: Settings, st: _State) -> ObsvAperture:
    v_aperture = s.float.read(r, '/tags/OBSV_Aperture/fields/0')
    return ObsvAperture(v_aperture)


def _e_obsv_aperture(out: bytearray, t: ObsvAperture, s: Settings, st: _State) -> None:
    out += b'\x00\x05\x00\n'
    s.float.write_n(out, (t.aperture,), 'aperture')


def _d_obsv_stop_number(r: Reader, s: Settings, st: _State) -> ObsvStopNumber:
    v_stopnum = s.float.read(r, '/tags/OBSV_StopNumber/fields/0')
    return ObsvStopNumber(v_stopnum)


def _e_obsv_stop_number(out: bytearray, t: ObsvStopNumber, s: Settings, st: _State) -> None:
    out += b'\x00\x05\x00\x0b'
    s.float.write_n(out, (t.stopnum,), 'stopnum')


def _d_obsv_shutter_speed(r: Reader, s: Settings, st: _State) -> ObsvShutterSpeed:
    v_shutspeed = s.float.read(r, '/tags/OBSV_ShutterSpeed/fields/0')
    return ObsvShutterSpeed(v_shutspeed)


def _e_obsv_shutter_speed(out: bytearray, t: ObsvShutterSpeed, s: Settings, st: _State) -> None:
    out += b'\x00\x05\x00\x0c'
    s.float.write_n(out, (t.shutspeed,), 'shutspeed')


def _d_obsv_separation(r: Reader, s: Settings, st: _State) -> ObsvSeparation:
    v_separation = s.float.read(r, '/tags/OBSV_Separation/fields/0')
    return ObsvSeparation(v_separation)


def _e_obsv_separation(out: bytearray, t: ObsvSeparation, s: Settings, st: _State) -> None:
    out += b'\x00\x05\x00\r'
    s.float.write_n(out, (t.separation,), 'separation')


def _d_disp_window_parms(r: Reader, s: Settings, st: _State) -> DispWindowParms:
    v_left = r.read_int(2, True, '/tags/DISP_WindowParms/fields/0')
    v_top = r.read_int(2, True, '/tags/DISP_WindowParms/fields/1')
    v_width = r.read_int(2, True, '/tags/DISP_WindowParms/fields/2')
    v_height = r.read_int(2, True, '/tags/DISP_WindowParms/fields/3')
    return DispWindowParms(v_left, v_top, v_width, v_height)


def _e_disp_window_parms(out: bytearray, t: DispWindowParms, s: Settings, st: _State) -> None:
    out += b'\x00\x06\x00\x00'
    put_int(out, t.left, 2, True, 'left')
    put_int(out, t.top, 2, True, 'top')
    put_int(out, t.width, 2, True, 'width')
    put_int(out, t.height, 2, True, 'height')


def _d_disp_view_status(r: Reader, s: Settings, st: _State) -> DispViewStatus:
    v_viewstatus = r.u32('/tags/DISP_ViewStatus/fields/0')
    v_viewstatus = DispViewStatusFlags(v_viewstatus)
    return DispViewStatus(v_viewstatus)


def _e_disp_view_status(out: bytearray, t: DispViewStatus, s: Settings, st: _State) -> None:
    out += b'\x00\x06\x00\x01'
    put_int(out, t.viewstatus, 4, False, 'viewstatus')


def _d_disp_frame_rate(r: Reader, s: Settings, st: _State) -> DispFrameRate:
    v_framerate = s.float.read(r, '/tags/DISP_FrameRate/fields/0')
    return DispFrameRate(v_framerate)


def _e_disp_frame_rate(out: bytearray, t: DispFrameRate, s: Settings, st: _State) -> None:
    out += b'\x00\x06\x00\x02'
    s.float.write_n(out, (t.framerate,), 'framerate')


def _d_back_ground_texture(r: Reader, s: Settings, st: _State) -> BackGroundTexture:
    v_texindex = r.u32('/tags/BACK_GroundTexture/fields/0')
    return BackGroundTexture(v_texindex)


def _e_back_ground_texture(out: bytearray, t: BackGroundTexture, s: Settings, st: _State) -> None:
    out += b'\x00\x07\x00\x00'
    put_int(out, t.texindex, 4, False, 'texindex')


def _d_back_sky_texture(r: Reader, s: Settings, st: _State) -> BackSkyTexture:
    v_texindex = r.u32('/tags/BACK_SkyTexture/fields/0')
    return BackSkyTexture(v_texindex)


def _e_back_sky_texture(out: bytearray, t: BackSkyTexture, s: Settings, st: _State) -> None:
    out += b'\x00\x07\x00\x01'
    put_int(out, t.texindex, 4, False, 'texindex')


def _d_back_enviro_texture(r: Reader, s: Settings, st: _State) -> BackEnviroTexture:
    v_texindex = r.u32('/tags/BACK_EnviroTexture/fields/0')
    return BackEnviroTexture(v_texindex)


def _e_back_enviro_texture(out: bytearray, t: BackEnviroTexture, s: Settings, st: _State) -> None:
    out += b'\x00\x07\x00\x02'
    put_int(out, t.texindex, 4, False, 'texindex')


def _d_attr_colour_size(r: Reader, s: Settings, st: _State) -> AttrColourSize:
    v_cols = r.read_int(2, False, '/tags/ATTR_ColourSize/fields/0')
    st.cols = v_cols
    return AttrColourSize(v_cols)


def _e_attr_colour_size(out: bytearray, t: AttrColourSize, s: Settings, st: _State) -> None:
    out += b'\x00\x08\x00\x00'
    put_int(out, t.cols, 2, False, 'cols')
    st.cols = t.cols


def _d_attr_diffuse(r: Reader, s: Settings, st: _State) -> AttrDiffuse:
    c_cols = st.cols
    r.check_count(c_cols, 1, '/tags/ATTR_Diffuse/fields/0', 'diffuse')
    v_diffuse = s.attfloat.read_n(r, c_cols, '/tags/ATTR_Diffuse/fields/0')
    return AttrDiffuse(v_diffuse)


def _e_attr_diffuse(out: bytearray, t: AttrDiffuse, s: Settings, st: _State) -> None:
    out += b'\x00\x08\x00\x01'
    c_cols = st.cols
    need_len(t.diffuse, c_cols, 'diffuse')
    s.attfloat.write_n(out, t.diffuse, 'diffuse')


def _d_attr_reflect(r: Reader, s: Settings, st: _State) -> AttrReflect:
    c_cols = st.cols
    r.check_count(c_cols, 1, '/tags/ATTR_Reflect/fields/0', 'reflect')
    v_reflect = s.attfloat.read_n(r, c_cols, '/tags/ATTR_Reflect/fields/0')
    return AttrReflect(v_reflect)


def _e_attr_reflect(out: bytearray, t: AttrReflect, s: Settings, st: _State) -> None:
    out += b'\x00\x08\x00\x02'
    c_cols = st.cols
    need_len(t.reflect, c_cols, 'reflect')
    s.attfloat.write_n(out, t.reflect, 'reflect')


def _d_attr_transmit(r: Reader, s: Settings, st: _State) -> AttrTransmit:
    c_cols = st.cols
    r.check_count(c_cols, 1, '/tags/ATTR_Transmit/fields/0', 'transmit')
    v_transmit = s.attfloat.read_n(r, c_cols, '/tags/ATTR_Transmit/fields/0')
    return AttrTransmit(v_transmit)


def _e_attr_transmit(out: bytearray, t: AttrTransmit, s: Settings, st: _State) -> None:
    out += b'\x00\x08\x00\x03'
    c_cols = st.cols
    need_len(t.transmit, c_cols, 'transmit')
    s.attfloat.write_n(out, t.transmit, 'transmit')


def _d_attr_ambient(r: Reader, s: Settings, st: _State) -> AttrAmbient:
    c_cols = st.cols
    r.check_count(c_cols, 1, '/tags/ATTR_Ambient/fields/0', 'ambient')
    v_ambient = s.attfloat.read_n(r, c_cols, '/tags/ATTR_Ambient/fields/0')
    return AttrAmbient(v_ambient)


def _e_attr_ambient(out: bytearray, t: AttrAmbient, s: Settings, st: _State) -> None:
    out += b'\x00\x08\x00\x04'
    c_cols = st.cols
    need_len(t.ambient, c_cols, 'ambient')
    s.attfloat.write_n(out, t.ambient, 'ambient')


def _d_attr_illumin(r: Reader, s: Settings, st: _State) -> AttrIllumin:
    c_cols = st.cols
    r.check_count(c_cols, 1, '/tags/ATTR_Illumin/fields/0', 'illumin')
    v_illumin = s.attfloat.read_n(r, c_cols, '/tags/ATTR_Illumin/fields/0')
    return AttrIllumin(v_illumin)


def _e_attr_illumin(out: bytearray, t: AttrIllumin, s: Settings, st: _State) -> None:
    out += b'\x00\x08\x00\x05'
    c_cols = st.cols
    need_len(t.illumin, c_cols, 'illumin')
    s.attfloat.write_n(out, t.illumin, 'illumin')


def _d_attr_opacity(r: Reader, s: Settings, st: _State) -> AttrOpacity:
    v_opacity = s.attfloat.read(r, '/tags/ATTR_Opacity/fields/0')
    return AttrOpacity(v_opacity)


def _e_attr_opacity(out: bytearray, t: AttrOpacity, s: Settings, st: _State) -> None:
    out += b'\x00\x08\x00\x06'
    s.attfloat.write_n(out, (t.opacity,), 'opacity')


def _d_attr_index_refract(r: Reader, s: Settings, st: _State) -> AttrIndexRefract:
    c_cols = st.cols
    r.check_count(c_cols, 2, '/tags/ATTR_IndexRefract/fields/0', 'indexref')
    v_indexref = s.float.read_n(r, c_cols, '/tags/ATTR_IndexRefract/fields/0')
    return AttrIndexRefract(v_indexref)


def _e_attr_index_refract(out: bytearray, t: AttrIndexRefract, s: Settings, st: _State) -> None:
    out += b'\x00\x08\x00\x07'
    c_cols = st.cols
    need_len(t.indexref, c_cols, 'indexref')
    s.float.write_n(out, t.indexref, 'indexref')


def _d_attr_spec_high_light(r: Reader, s: Settings, st: _State) -> AttrSpecHighLight:
    v_specularpercent = s.attfloat.read(r, '/tags/ATTR_SpecHighLight/fields/0')
    v_roughness = s.attfloat.read(r, '/tags/ATTR_SpecHighLight/fields/1')
    return AttrSpecHighLight(v_specularpercent, v_roughness)


def _e_attr_spec_high_light(out: bytearray, t: AttrSpecHighLight, s: Settings, st: _State) -> None:
    out += b'\x00\x08\x10\x00'
    s.attfloat.write_n(out, (t.specularpercent,), 'specularpercent')
    s.attfloat.write_n(out, (t.roughness,), 'roughness')


def _d_attr_phong_high_light(r: Reader, s: Settings, st: _State) -> AttrPhongHighLight:
    v_phongpercent = s.attfloat.read(r, '/tags/ATTR_PhongHighLight/fields/0')
    v_phongsize = s.attfloat.read(r, '/tags/ATTR_PhongHighLight/fields/1')
    return AttrPhongHighLight(v_phongpercent, v_phongsize)


def _e_attr_phong_high_light(out: bytearray, t: AttrPhongHighLight, s: Settings, st: _State) -> None:
    out += b'\x00\x08\x10\x01'
    s.attfloat.write_n(out, (t.phongpercent,), 'phongpercent')
    s.attfloat.write_n(out, (t.phongsize,), 'phongsize')


def _d_attr_highlight_colour(r: Reader, s: Settings, st: _State) -> AttrHighlightColour:
    c_cols = st.cols
    r.check_count(c_cols, 1, '/tags/ATTR_HighlightColour/fields/0', 'highlight')
    v_highlight = s.attfloat.read_n(r, c_cols, '/tags/ATTR_HighlightColour/fields/0')
    return AttrHighlightColour(v_highlight)


def _e_attr_highlight_colour(out: bytearray, t: AttrHighlightColour, s: Settings, st: _State) -> None:
    out += b'\x00\x08\x10\x02'
    c_cols = st.cols
    need_len(t.highlight, c_cols, 'highlight')
    s.attfloat.write_n(out, t.highlight, 'highlight')


def _d_attr_light_intensity(r: Reader, s: Settings, st: _State) -> AttrLightIntensity:
    v_intensity = s.attfloat.read(r, '/tags/ATTR_LightIntensity/fields/0')
    return AttrLightIntensity(v_intensity)


def _e_attr_light_intensity(out: bytearray, t: AttrLightIntensity, s: Settings, st: _State) -> None:
    out += b'\x00\x08 \x00'
    s.attfloat.write_n(out, (t.intensity,), 'intensity')


def _d_attr_light_direction(r: Reader, s: Settings, st: _State) -> AttrLightDirection:
    v_dir = s.coorfloat.read_n(r, 3, '/tags/ATTR_LightDirection/fields/0')
    return AttrLightDirection(v_dir)


def _e_attr_light_direction(out: bytearray, t: AttrLightDirection, s: Settings, st: _State) -> None:
    out += b'\x00\x08 \x01'
    need_len(t.dir, 3, 'dir')
    s.coorfloat.write_n(out, t.dir, 'dir')


def _d_attr_cone_light(r: Reader, s: Settings, st: _State) -> AttrConeLight:
    v_coneangle = s.float.read(r, '/tags/ATTR_ConeLight/fields/0')
    v_conedeltaangle = s.float.read(r, '/tags/ATTR_ConeLight/fields/1')
    v_beamdistrib = s.float.read(r, '/tags/ATTR_ConeLight/fields/2')
    return AttrConeLight(v_coneangle, v_conedeltaangle, v_beamdistrib)


def _e_attr_cone_light(out: bytearray, t: AttrConeLight, s: Settings, st: _State) -> None:
    out += b'\x00\x08 \x02'
    s.float.write_n(out, (t.coneangle,), 'coneangle')
    s.float.write_n(out, (t.conedeltaangle,), 'conedeltaangle')
    s.float.write_n(out, (t.beamdistrib,), 'beamdistrib')


def _d_attr_area_light(r: Reader, s: Settings, st: _State) -> AttrAreaLight:
    v_width = r.read_int(2, False, '/tags/ATTR_AreaLight/fields/0')
    v_height = r.read_int(2, False, '/tags/ATTR_AreaLight/fields/1')
    return AttrAreaLight(v_width, v_height)


def _e_attr_area_light(out: bytearray, t: AttrAreaLight, s: Settings, st: _State) -> None:
    out += b'\x00\x08 \x03'
    put_int(out, t.width, 2, False, 'width')
    put_int(out, t.height, 2, False, 'height')


def _d_attr_fog(r: Reader, s: Settings, st: _State) -> AttrFog:
    c_cols = st.cols
    r.check_count(c_cols, 1, '/tags/ATTR_Fog/fields/0', 'col')
    v_col = s.attfloat.read_n(r, c_cols, '/tags/ATTR_Fog/fields/0')
    v_mindist = s.float.read(r, '/tags/ATTR_Fog/fields/1')
    return AttrFog(v_col, v_mindist)


def _e_attr_fog(out: bytearray, t: AttrFog, s: Settings, st: _State) -> None:
    out += b'\x00\x080\x1f'
    c_cols = st.cols
    need_len(t.col, c_cols, 'col')
    s.attfloat.write_n(out, t.col, 'col')
    s.float.write_n(out, (t.mindist,), 'mindist')


def _d_attr_depth_cue(r: Reader, s: Settings, st: _State) -> AttrDepthCue:
    c_cols = st.cols
    r.check_count(c_cols, 1, '/tags/ATTR_DepthCue/fields/0', 'col')
    v_col = s.attfloat.read_n(r, c_cols, '/tags/ATTR_DepthCue/fields/0')
    v_mindist = s.float.read(r, '/tags/ATTR_DepthCue/fields/1')
    v_maxdist = s.float.read(r, '/tags/ATTR_DepthCue/fields/2')
    return AttrDepthCue(v_col, v_mindist, v_maxdist)


def _e_attr_depth_cue(out: bytearray, t: AttrDepthCue, s: Settings, st: _State) -> None:
    out += b'\x00\x080 '
    c_cols = st.cols
    need_len(t.col, c_cols, 'col')
    s.attfloat.write_n(out, t.col, 'col')
    s.float.write_n(out, (t.mindist,), 'mindist')
    s.float.write_n(out, (t.maxdist,), 'maxdist')


def _d_attr_environ_illumin(r: Reader, s: Settings, st: _State) -> AttrEnvironIllumin:
    c_cols = st.cols
    r.check_count(c_cols, 1, '/tags/ATTR_EnvironIllumin/fields/0', 'illum')
    v_illum = s.attfloat.read_n(r, c_cols, '/tags/ATTR_EnvironIllumin/fields/0')
    return AttrEnvironIllumin(v_illum)


def _e_attr_environ_illumin(out: bytearray, t: AttrEnvironIllumin, s: Settings, st: _State) -> None:
    out += b'\x00\x080!'
    c_cols = st.cols
    need_len(t.illum, c_cols, 'illum')
    s.attfloat.write_n(out, t.illum, 'illum')


def _d_attr_env_index_refract(r: Reader, s: Settings, st: _State) -> AttrEnvIndexRefract:
    v_index = s.float.read(r, '/tags/ATTR_EnvIndexRefract/fields/0')
    return AttrEnvIndexRefract(v_index)


def _e_attr_env_index_refract(out: bytearray, t: AttrEnvIndexRefract, s: Settings, st: _State) -> None:
    out += b'\x00\x080"'
    s.float.write_n(out, (t.index,), 'index')


def _d_txtr_default(r: Reader, s: Settings, st: _State) -> TxtrDefault:
    v_attindex = r.u32('/tags/TXTR_Default/fields/0')
    return TxtrDefault(v_attindex)


def _e_txtr_default(out: bytearray, t: TxtrDefault, s: Settings, st: _State) -> None:
    out += b'\x00\t\x00\x00'
    put_int(out, t.attindex, 4, False, 'attindex')


def _d_txtr_render_type(r: Reader, s: Settings, st: _State) -> TxtrRenderType:
    v_rendertype = r.u32('/tags/TXTR_RenderType/fields/0')
    v_rendertype = TxtrRenderTypeFlags(v_rendertype)
    return TxtrRenderType(v_rendertype)


def _e_txtr_render_type(out: bytearray, t: TxtrRenderType, s: Settings, st: _State) -> None:
    out += b'\x00\t\x00\x01'
    put_int(out, t.rendertype, 4, False, 'rendertype')


def _d_txtr_space(r: Reader, s: Settings, st: _State) -> TxtrSpace:
    v_size = r.read_int(2, False, '/tags/TXTR_Space/fields/0')
    st.size = v_size
    return TxtrSpace(v_size)


def _e_txtr_space(out: bytearray, t: TxtrSpace, s: Settings, st: _State) -> None:
    out += b'\x00\t\x00\x02'
    put_int(out, t.size, 2, False, 'size')
    st.size = t.size


def _d_txtr_bounding_box(r: Reader, s: Settings, st: _State) -> TxtrBoundingBox:
    c_size = st.size
    r.check_count(c_size, 2, '/tags/TXTR_BoundingBox/fields/0', 'low')
    v_low = s.coorfloat.read_n(r, c_size, '/tags/TXTR_BoundingBox/fields/0')
    c_size = st.size
    r.check_count(c_size, 2, '/tags/TXTR_BoundingBox/fields/1', 'high')
    v_high = s.coorfloat.read_n(r, c_size, '/tags/TXTR_BoundingBox/fields/1')
    return TxtrBoundingBox(v_low, v_high)


def _e_txtr_bounding_box(out: bytearray, t: TxtrBoundingBox, s: Settings, st: _State) -> None:
    out += b'\x00\t\x00\x03'
    c_size = st.size
    need_len(t.low, c_size, 'low')
    s.coorfloat.write_n(out, t.low, 'low')
    c_size = st.size
    need_len(t.high, c_size, 'high')
    s.coorfloat.write_n(out, t.high, 'high')


def _d_txtr_center(r: Reader, s: Settings, st: _State) -> TxtrCenter:
    c_size = st.size
    r.check_count(c_size, 2, '/tags/TXTR_Center/fields/0', 'cen')
    v_cen = s.coorfloat.read_n(r, c_size, '/tags/TXTR_Center/fields/0')
    return TxtrCenter(v_cen)


def _e_txtr_center(out: bytearray, t: TxtrCenter, s: Settings, st: _State) -> None:
    out += b'\x00\t\x00\x04'
    c_size = st.size
    need_len(t.cen, c_size, 'cen')
    s.coorfloat.write_n(out, t.cen, 'cen')


def _d_txtr_bit_map(r: Reader, s: Settings, st: _State) -> TxtrBitMap:
    v_namelen = r.read_int(2, False, '/tags/TXTR_BitMap/fields/0')
    v_name = r.text(v_namelen, '/tags/TXTR_BitMap/fields/1')
    v_channel = r.read_int(2, False, '/tags/TXTR_BitMap/fields/2')
    return TxtrBitMap(v_name, v_channel)


def _e_txtr_bit_map(out: bytearray, t: TxtrBitMap, s: Settings, st: _State) -> None:
    out += b'\x00\t\x00\x05'
    v_namelen = length(t.name, "name", True)
    if v_namelen > 65535:
        raise ModelProblem(M.model_too_long("UWORD")[1], "name")
    put_int(out, v_namelen, 2, False, 'namelen')
    out += latin1(t.name, 'name')
    put_int(out, t.channel, 2, False, 'channel')


def _d_txtr_checker(r: Reader, s: Settings, st: _State) -> TxtrChecker:
    c_size = st.size
    r.check_count(c_size, 2, '/tags/TXTR_Checker/fields/0', 'scale')
    v_scale = s.coorfloat.read_n(r, c_size, '/tags/TXTR_Checker/fields/0')
    v_att = r.ints(4, False, 2, '/tags/TXTR_Checker/fields/1')
    return TxtrChecker(v_scale, v_att)


def _e_txtr_checker(out: bytearray, t: TxtrChecker, s: Settings, st: _State) -> None:
    out += b'\x00\t\x10\x00'
    c_size = st.size
    need_len(t.scale, c_size, 'scale')
    s.coorfloat.write_n(out, t.scale, 'scale')
    need_len(t.att, 2, 'att')
    put_ints(out, t.att, 4, False, 'att')


def _d_txtr_gradient(r: Reader, s: Settings, st: _State) -> TxtrGradient:
    c_size = st.size
    r.check_count(c_size * 2, 4, '/tags/TXTR_Gradient/fields/0', 'att')
    v_att = r.ints(4, False, c_size * 2, '/tags/TXTR_Gradient/fields/0')
    return TxtrGradient(v_att)


def _e_txtr_gradient(out: bytearray, t: TxtrGradient, s: Settings, st: _State) -> None:
    out += b'\x00\t\x10\x01'
    c_size = st.size
    need_len(t.att, c_size * 2, 'att')
    put_ints(out, t.att, 4, False, 'att')


def _d_txtr_brick(r: Reader, s: Settings, st: _State) -> TxtrBrick:
    v_mortscale = s.coorfloat.read(r, '/tags/TXTR_Brick/fields/0')
    c_size = st.size
    r.check_count(c_size, 2, '/tags/TXTR_Brick/fields/1', 'scale')
    v_scale = s.coorfloat.read_n(r, c_size, '/tags/TXTR_Brick/fields/1')
    v_attindex = r.ints(4, False, 2, '/tags/TXTR_Brick/fields/2')
    return TxtrBrick(v_mortscale, v_scale, v_attindex)


def _e_txtr_brick(out: bytearray, t: TxtrBrick, s: Settings, st: _State) -> None:
    out += b'\x00\t\x10\x02'
    s.coorfloat.write_n(out, (t.mortscale,), 'mortscale')
    c_size = st.size
    need_len(t.scale, c_size, 'scale')
    s.coorfloat.write_n(out, t.scale, 'scale')
    need_len(t.attindex, 2, 'attindex')
    put_ints(out, t.attindex, 4, False, 'attindex')


def _d_txtr_wood(r: Reader, s: Settings, st: _State) -> TxtrWood:
    v_ringscale = s.float.read(r, '/tags/TXTR_Wood/fields/0')
    v_lightcolour = r.u32('/tags/TXTR_Wood/fields/1')
    v_darkcolour = r.u32('/tags/TXTR_Wood/fields/2')
    return TxtrWood(v_ringscale, v_lightcolour, v_darkcolour)


def _e_txtr_wood(out: bytearray, t: TxtrWood, s: Settings, st: _State) -> None:
    out += b'\x00\t\x10\x03'
    s.float.write_n(out, (t.ringscale,), 'ringscale')
    put_int(out, t.lightcolour, 4, False, 'lightcolour')
    put_int(out, t.darkcolour, 4, False, 'darkcolour')


def _d_txtr_wave(r: Reader, s: Settings, st: _State) -> TxtrWave:
    v_displacement = r.read_int(2, True, '/tags/TXTR_Wave/fields/0')
    v_phase = s.float.read(r, '/tags/TXTR_Wave/fields/1')
    v_amplitude = s.float.read(r, '/tags/TXTR_Wave/fields/2')
    v_wavelength = s.float.read(r, '/tags/TXTR_Wave/fields/3')
    v_damping = s.float.read(r, '/tags/TXTR_Wave/fields/4')
    return TxtrWave(v_displacement, v_phase, v_amplitude, v_wavelength, v_damping)


def _e_txtr_wave(out: bytearray, t: TxtrWave, s: Settings, st: _State) -> None:
    out += b'\x00\t \x00'
    put_int(out, t.displacement, 2, True, 'displacement')
    s.float.write_n(out, (t.phase,), 'phase')
    s.float.write_n(out, (t.amplitude,), 'amplitude')
    s.float.write_n(out, (t.wavelength,), 'wavelength')
    s.float.write_n(out, (t.damping,), 'damping')


def _d_txtr_bump_map(r: Reader, s: Settings, st: _State) -> TxtrBumpMap:
    v_minheight = s.float.read(r, '/tags/TXTR_BumpMap/fields/0')
    v_maxheight = s.float.read(r, '/tags/TXTR_BumpMap/fields/1')
    return TxtrBumpMap(v_minheight, v_maxheight)


def _e_txtr_bump_map(out: bytearray, t: TxtrBumpMap, s: Settings, st: _State) -> None:
    out += b'\x00\t \x01'
    s.float.write_n(out, (t.minheight,), 'minheight')
    s.float.write_n(out, (t.maxheight,), 'maxheight')


_TAG_DECODERS: dict[int, Callable[[Reader, Settings, _State], Tag]] = {
    0x00000000: _d_ob3d_name,
    0x00000001: _d_ob3d_parent,
    0x00000002: _d_ob3d_clone,
    0x00000003: _d_ob3d_rel_surf,
    0x00000004: _d_ob3d_time_stamp,
    0x00000005: _d_ob3d_cycle,
    0x00000006: _d_ob3d_interpolation,
    0x00000007: _d_ob3d_texture,
    0x00000008: _d_ob3d_script,
    0x00010000: _d_vert_position,
    0x00010001: _d_vert_velocity,
    0x00020000: _d_spln_basis,
    0x00020001: _d_spln_nurb_order,
    0x00020002: _d_spln_trim_surf,
    0x00020003: _d_spln_nurb_knots,
    0x00020004: _d_spln_nurb_weights,
    0x00030000: _d_prim_points,
    0x00030001: _d_prim_poly_smoothing,
    0x00031000: _d_prim_surf_basis,
    0x00031001: _d_prim_nurb_order,
    0x00031002: _d_prim_contours,
    0x00031003: _d_prim_nurb_knots,
    0x00031004: _d_prim_nurb_weights,
    0x00031005: _d_prim_texture_space,
    0x00032000: _d_prim_rectangular_solid,
    0x00032001: _d_prim_ellipsoid,
    0x00032002: _d_prim_prism,
    0x00032003: _d_prim_surface_revolution,
    0x00032004: _d_prim_semi_infinite_space,
    0x00032005: _d_prim_ri_sphere,
    0x00032006: _d_prim_ri_cone,
    0x00032007: _d_prim_ri_disk,
    0x00032008: _d_prim_ri_cylinder,
    0x00032009: _d_prim_hyperboloid,
    0x0003200A: _d_prim_ri_paraboloid,
    0x0003200B: _d_prim_ri_torus,
    0x00040000: _d_hier_type,
    0x00040001: _d_hier_custom_type_name,
    0x00040002: _d_hier_hier_status,
    0x00040003: _d_hier_bounding_box,
    0x00040004: _d_hier_lamp_type,
    0x00040005: _d_hier_size,
    0x00040006: _d_hier_shear,
    0x00040007: _d_hier_local_origin,
    0x00040008: _d_hier_velocity,
    0x00040009: _d_hier_axes,
    0x0004000A: _d_hier_ypr_angles,
    0x0004000B: _d_hier_xyz_angles,
    0x0004000C: _d_hier_translate,
    0x0004000D: _d_hier_rel_ypr_angles,
    0x0004000E: _d_hier_rel_xyz_angles,
    0x00050000: _d_obsv_observer_hierarchy,
    0x00050001: _d_obsv_target_hierarchy,
    0x00050002: _d_obsv_observer,
    0x00050003: _d_obsv_target,
    0x00050004: _d_obsv_distance,
    0x00050005: _d_obsv_orientation,
    0x00050006: _d_obsv_tilt,
    0x00050007: _d_obsv_field_of_view,
    0x00050008: _d_obsv_recording_medium,
    0x00050009: _d_obsv_focal_length,
    0x0005000A: _d_obsv_aperture,
    0x0005000B: _d_obsv_stop_number,
    0x0005000C: _d_obsv_shutter_speed,
    0x0005000D: _d_obsv_separation,
    0x00060000: _d_disp_window_parms,
    0x00060001: _d_disp_view_status,
    0x00060002: _d_disp_frame_rate,
    0x00070000: _d_back_ground_texture,
    0x00070001: _d_back_sky_texture,
    0x00070002: _d_back_enviro_texture,
    0x00080000: _d_attr_colour_size,
    0x00080001: _d_attr_diffuse,
    0x00080002: _d_attr_reflect,
    0x00080003: _d_attr_transmit,
    0x00080004: _d_attr_ambient,
    0x00080005: _d_attr_illumin,
    0x00080006: _d_attr_opacity,
    0x00080007: _d_attr_index_refract,
    0x00081000: _d_attr_spec_high_light,
    0x00081001: _d_attr_phong_high_light,
    0x00081002: _d_attr_highlight_colour,
    0x00082000: _d_attr_light_intensity,
    0x00082001: _d_attr_light_direction,
    0x00082002: _d_attr_cone_light,
    0x00082003: _d_attr_area_light,
    0x0008301F: _d_attr_fog,
    0x00083020: _d_attr_depth_cue,
    0x00083021: _d_attr_environ_illumin,
    0x00083022: _d_attr_env_index_refract,
    0x00090000: _d_txtr_default,
    0x00090001: _d_txtr_render_type,
    0x00090002: _d_txtr_space,
    0x00090003: _d_txtr_bounding_box,
    0x00090004: _d_txtr_center,
    0x00090005: _d_txtr_bit_map,
    0x00091000: _d_txtr_checker,
    0x00091001: _d_txtr_gradient,
    0x00091002: _d_txtr_brick,
    0x00091003: _d_txtr_wood,
    0x00092000: _d_txtr_wave,
    0x00092001: _d_txtr_bump_map,
}

_TAG_ENCODERS: dict[type, Callable[[bytearray, Any, Settings, _State], None]] = {
    Ob3dName: _e_ob3d_name,
    Ob3dParent: _e_ob3d_parent,
    Ob3dClone: _e_ob3d_clone,
    Ob3dRelSurf: _e_ob3d_rel_surf,
    Ob3dTimeStamp: _e_ob3d_time_stamp,
    Ob3dCycle: _e_ob3d_cycle,
    Ob3dInterpolation: _e_ob3d_interpolation,
    Ob3dTexture: _e_ob3d_texture,
    Ob3dScript: _e_ob3d_script,
    VertPosition: _e_vert_position,
    VertVelocity: _e_vert_velocity,
    SplnBasis: _e_spln_basis,
    SplnNurbOrder: _e_spln_nurb_order,
    SplnTrimSurf: _e_spln_trim_surf,
    SplnNurbKnots: _e_spln_nurb_knots,
    SplnNurbWeights: _e_spln_nurb_weights,
    PrimPoints: _e_prim_points,
    PrimPolySmoothing: _e_prim_poly_smoothing,
    PrimSurfBasis: _e_prim_surf_basis,
    PrimNurbOrder: _e_prim_nurb_order,
    PrimContours: _e_prim_contours,
    PrimNurbKnots: _e_prim_nurb_knots,
    PrimNurbWeights: _e_prim_nurb_weights,
    PrimTextureSpace: _e_prim_texture_space,
    PrimRectangularSolid: _e_prim_rectangular_solid,
    PrimEllipsoid: _e_prim_ellipsoid,
    PrimPrism: _e_prim_prism,
    PrimSurfaceRevolution: _e_prim_surface_revolution,
    PrimSemiInfiniteSpace: _e_prim_semi_infinite_space,
    PrimRiSphere: _e_prim_ri_sphere,
    PrimRiCone: _e_prim_ri_cone,
    PrimRiDisk: _e_prim_ri_disk,
    PrimRiCylinder: _e_prim_ri_cylinder,
    PrimHyperboloid: _e_prim_hyperboloid,
    PrimRiParaboloid: _e_prim_ri_paraboloid,
    PrimRiTorus: _e_prim_ri_torus,
    HierType: _e_hier_type,
    HierCustomTypeName: _e_hier_custom_type_name,
    HierHierStatus: _e_hier_hier_status,
    HierBoundingBox: _e_hier_bounding_box,
    HierLampType: _e_hier_lamp_type,
    HierSize: _e_hier_size,
    HierShear: _e_hier_shear,
    HierLocalOrigin: _e_hier_local_origin,
    HierVelocity: _e_hier_velocity,
    HierAxes: _e_hier_axes,
    HierYprAngles: _e_hier_ypr_angles,
    HierXyzAngles: _e_hier_xyz_angles,
    HierTranslate: _e_hier_translate,
    HierRelYprAngles: _e_hier_rel_ypr_angles,
    HierRelXyzAngles: _e_hier_rel_xyz_angles,
    ObsvObserverHierarchy: _e_obsv_observer_hierarchy,
    ObsvTargetHierarchy: _e_obsv_target_hierarchy,
    ObsvObserver: _e_obsv_observer,
    ObsvTarget: _e_obsv_target,
    ObsvDistance: _e_obsv_distance,
    ObsvOrientation: _e_obsv_orientation,
    ObsvTilt: _e_obsv_tilt,
    ObsvFieldOfView: _e_obsv_field_of_view,
    ObsvRecordingMedium: _e_obsv_recording_medium,
    ObsvFocalLength: _e_obsv_focal_length,
    ObsvAperture: _e_obsv_aperture,
    ObsvStopNumber: _e_obsv_stop_number,
    ObsvShutterSpeed: _e_obsv_shutter_speed,
    ObsvSeparation: _e_obsv_separation,
    DispWindowParms: _e_disp_window_parms,
    DispViewStatus: _e_disp_view_status,
    DispFrameRate: _e_disp_frame_rate,
    BackGroundTexture: _e_back_ground_texture,
    BackSkyTexture: _e_back_sky_texture,
    BackEnviroTexture: _e_back_enviro_texture,
    AttrColourSize: _e_attr_colour_size,
    AttrDiffuse: _e_attr_diffuse,
    AttrReflect: _e_attr_reflect,
    AttrTransmit: _e_attr_transmit,
    AttrAmbient: _e_attr_ambient,
    AttrIllumin: _e_attr_illumin,
    AttrOpacity: _e_attr_opacity,
    AttrIndexRefract: _e_attr_index_refract,
    AttrSpecHighLight: _e_attr_spec_high_light,
    AttrPhongHighLight: _e_attr_phong_high_light,
    AttrHighlightColour: _e_attr_highlight_colour,
    AttrLightIntensity: _e_attr_light_intensity,
    AttrLightDirection: _e_attr_light_direction,
    AttrConeLight: _e_attr_cone_light,
    AttrAreaLight: _e_attr_area_light,
    AttrFog: _e_attr_fog,
    AttrDepthCue: _e_attr_depth_cue,
    AttrEnvironIllumin: _e_attr_environ_illumin,
    AttrEnvIndexRefract: _e_attr_env_index_refract,
    TxtrDefault: _e_txtr_default,
    TxtrRenderType: _e_txtr_render_type,
    TxtrSpace: _e_txtr_space,
    TxtrBoundingBox: _e_txtr_bounding_box,
    TxtrCenter: _e_txtr_center,
    TxtrBitMap: _e_txtr_bit_map,
    TxtrChecker: _e_txtr_checker,
    TxtrGradient: _e_txtr_gradient,
    TxtrBrick: _e_txtr_brick,
    TxtrWood: _e_txtr_wood,
    TxtrWave: _e_txtr_wave,
    TxtrBumpMap: _e_txtr_bump_map,
}


def _d_tags(r: Reader, s: Settings, st: _State, i: int, path: str, count_size: int) -> list[Tag]:
    """A tag list: its count (of the width the schema gives this field), then the tags."""
    n = r.read_int(count_size, False, path)
    r.check_count(n, 4, path, "numtags")
    tags: list[Tag] = []
    append = tags.append
    decoders = _TAG_DECODERS
    for _ in range(n):
        pos = r.pos
        value = r.u32(path)
        dec = decoders.get(value)
        if dec is None:
            fail_with(M.tag_unknown(value, i), pos, path)
        append(dec(r, s, st))
    return tags


def _e_tags(out: bytearray, tags: list[Tag], s: Settings, st: _State, count_size: int) -> None:
    if not isinstance(tags, list):
        raise ModelProblem("tags must be a list", "tags")
    put_int(out, len(tags), count_size, False, "tags")
    for j, t in enumerate(tags):
        try:
            enc = _TAG_ENCODERS.get(type(t))
            if enc is None:
                raise ModelProblem(f"{type(t).__name__} is not a tag of the schema")
            enc(out, t, s, st)
        except ModelProblem as p:
            raise p.within(f"/tags/{j}") from None


# ---------------------------------------------------------------- chunks


def _d_pref(r: Reader, s: Settings) -> PrefChunk:
    o_preflines = r.pos
    v_preflines = r.read_int(2, False, '/chunks/PREF/record/0')
    v_prefsize = r.u32('/chunks/PREF/record/1')
    v_prefs = r.text(v_prefsize, '/chunks/PREF/record/2')
    check_lines(v_prefs, v_preflines, o_preflines, '/chunks/PREF/record/0')
    end_of_records(r, "/chunks/PREF")
    return PrefChunk(v_prefs)


def _e_pref(out: bytearray, c: PrefChunk, s: Settings) -> None:
    t = c
    v_preflines = line_count(t.prefs, "Prefs")
    if v_preflines > 65535:
        raise ModelProblem(M.model_too_many_lines()[1], "Prefs")
    put_int(out, v_preflines, 2, False, 'preflines')
    v_prefsize = length(t.prefs, "Prefs", True)
    if v_prefsize > 4294967295:
        raise ModelProblem(M.model_too_long("ULONG")[1], "Prefs")
    put_int(out, v_prefsize, 4, False, 'prefsize')
    out += latin1(t.prefs, 'Prefs')


def _dr_macr(r: Reader, s: Settings, i: int) -> MacrRecord:
    v_namelen = r.read_int(2, False, '/chunks/MACR/record/0')
    v_name = r.text(v_namelen, '/chunks/MACR/record/1')
    v_macsize = r.u32('/chunks/MACR/record/2')
    o_maclines = r.pos
    v_maclines = r.read_int(2, False, '/chunks/MACR/record/3')
    v_macro = r.text(v_macsize, '/chunks/MACR/record/4')
    check_lines(v_macro, v_maclines, o_maclines, '/chunks/MACR/record/3')
    return MacrRecord(v_name, v_macro)


def _d_macr(r: Reader, s: Settings) -> MacrChunk:
    count = r.read_int(4, False, "/chunks/MACR/count")
    r.check_count(count, 8, "/chunks/MACR", "NumMacros")
    decode_record = _dr_macr
    records = [decode_record(r, s, i) for i in range(count)]
    end_of_records(r, "/chunks/MACR")
    return MacrChunk(records)


def _er_macr(out: bytearray, t: MacrRecord, s: Settings) -> None:
    if type(t) is not MacrRecord:
        raise ModelProblem(f"a {type(t).__name__} where a MacrRecord belongs")
    v_namelen = length(t.name, "name", True)
    if v_namelen > 65535:
        raise ModelProblem(M.model_too_long("UWORD")[1], "name")
    put_int(out, v_namelen, 2, False, 'namelen')
    out += latin1(t.name, 'name')
    v_macsize = length(t.macro, "Macro", True)
    if v_macsize > 4294967295:
        raise ModelProblem(M.model_too_long("ULONG")[1], "Macro")
    put_int(out, v_macsize, 4, False, 'macsize')
    v_maclines = line_count(t.macro, "Macro")
    if v_maclines > 65535:
        raise ModelProblem(M.model_too_many_lines()[1], "Macro")
    put_int(out, v_maclines, 2, False, 'maclines')
    out += latin1(t.macro, 'Macro')


def _e_macr(out: bytearray, c: MacrChunk, s: Settings) -> None:
    if not isinstance(c.records, list):
        raise ModelProblem("records must be a list", "records")
    put_int(out, len(c.records), 4, False, "records")
    encode_record = _er_macr
    for i, t in enumerate(c.records):
        try:
            encode_record(out, t, s)
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None


def _dr_sbas(r: Reader, s: Settings, i: int) -> SbasRecord:
    v_basisnum = r.read_int(2, False, '/chunks/SBAS/record/0')
    v_basisnum = SbasBasisNumberEnum(v_basisnum)
    v_step = r.read_int(2, False, '/chunks/SBAS/record/1')
    v_basis = s.coorfloat.read_n(r, 16, '/chunks/SBAS/record/2')
    return SbasRecord(v_basisnum, v_step, v_basis)


def _d_sbas(r: Reader, s: Settings) -> SbasChunk:
    count = r.read_int(4, False, "/chunks/SBAS/count")
    r.check_count(count, 36, "/chunks/SBAS", "NumSBASes")
    decode_record = _dr_sbas
    records = [decode_record(r, s, i) for i in range(count)]
    end_of_records(r, "/chunks/SBAS")
    return SbasChunk(records)


def _er_sbas(out: bytearray, t: SbasRecord, s: Settings) -> None:
    if type(t) is not SbasRecord:
        raise ModelProblem(f"a {type(t).__name__} where a SbasRecord belongs")
    put_int(out, t.basisnum, 2, False, 'basisnum')
    put_int(out, t.step, 2, False, 'step')
    need_len(t.basis, 16, 'Basis')
    s.coorfloat.write_n(out, t.basis, 'Basis')


def _e_sbas(out: bytearray, c: SbasChunk, s: Settings) -> None:
    if not isinstance(c.records, list):
        raise ModelProblem("records must be a list", "records")
    put_int(out, len(c.records), 4, False, "records")
    encode_record = _er_sbas
    for i, t in enumerate(c.records):
        try:
            encode_record(out, t, s)
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None


def _dr_trgb(r: Reader, s: Settings, i: int) -> TrgbRecord:
    v_num_colours = r.read_int(2, False, '/chunks/TRGB/record/0')
    r.check_count(v_num_colours * 3, 2, '/chunks/TRGB/record/1', 'ToRGB')
    v_to_rgb = s.float.read_n(r, v_num_colours * 3, '/chunks/TRGB/record/1')
    return TrgbRecord(v_to_rgb)


def _d_trgb(r: Reader, s: Settings) -> TrgbChunk:
    count = r.read_int(4, False, "/chunks/TRGB/count")
    r.check_count(count, 2, "/chunks/TRGB", "NumTRGBs")
    decode_record = _dr_trgb
    records = [decode_record(r, s, i) for i in range(count)]
    end_of_records(r, "/chunks/TRGB")
    return TrgbChunk(records)


def _er_trgb(out: bytearray, t: TrgbRecord, s: Settings) -> None:
    if type(t) is not TrgbRecord:
        raise ModelProblem(f"a {type(t).__name__} where a TrgbRecord belongs")
    v_num_colours, rem = divmod(length(t.to_rgb, "ToRGB"), 3)
    if rem:
        raise ModelProblem(M.model_multiple(3)[1], "ToRGB")
    if v_num_colours > 65535:
        raise ModelProblem(M.model_too_long("UWORD")[1], "ToRGB")
    put_int(out, v_num_colours, 2, False, 'NumColours')
    s.float.write_n(out, t.to_rgb, 'ToRGB')


def _e_trgb(out: bytearray, c: TrgbChunk, s: Settings) -> None:
    if not isinstance(c.records, list):
        raise ModelProblem("records must be a list", "records")
    put_int(out, len(c.records), 4, False, "records")
    encode_record = _er_trgb
    for i, t in enumerate(c.records):
        try:
            encode_record(out, t, s)
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None


def _dr_vert(r: Reader, s: Settings, i: int) -> VertRecord:
    st = _State()
    v_tags = _d_tags(r, s, st, i, '/chunks/VERT/record/0', 4)
    return VertRecord(v_tags)


def _d_vert(r: Reader, s: Settings) -> VertChunk:
    count = r.read_int(4, False, "/chunks/VERT/count")
    r.check_count(count, 4, "/chunks/VERT", "NumVERTs")
    decode_record = _dr_vert
    records = [decode_record(r, s, i) for i in range(count)]
    end_of_records(r, "/chunks/VERT")
    return VertChunk(records)


def _er_vert(out: bytearray, t: VertRecord, s: Settings) -> None:
    st = _State()
    if type(t) is not VertRecord:
        raise ModelProblem(f"a {type(t).__name__} where a VertRecord belongs")
    _e_tags(out, t.tags, s, st, 4)


def _e_vert(out: bytearray, c: VertChunk, s: Settings) -> None:
    if not isinstance(c.records, list):
        raise ModelProblem("records must be a list", "records")
    put_int(out, len(c.records), 4, False, "records")
    encode_record = _er_vert
    for i, t in enumerate(c.records):
        try:
            encode_record(out, t, s)
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None


def _dr_edge(r: Reader, s: Settings, i: int) -> EdgeRecord:
    st = _State()
    v_points = r.ints(4, False, 2, '/chunks/EDGE/record/0')
    v_tags = _d_tags(r, s, st, i, '/chunks/EDGE/record/1', 4)
    return EdgeRecord(v_points, v_tags)


def _d_edge(r: Reader, s: Settings) -> EdgeChunk:
    count = r.read_int(4, False, "/chunks/EDGE/count")
    r.check_count(count, 12, "/chunks/EDGE", "NumEDGEs")
    decode_record = _dr_edge
    records = [decode_record(r, s, i) for i in range(count)]
    end_of_records(r, "/chunks/EDGE")
    return EdgeChunk(records)


def _er_edge(out: bytearray, t: EdgeRecord, s: Settings) -> None:
    st = _State()
    if type(t) is not EdgeRecord:
        raise ModelProblem(f"a {type(t).__name__} where a EdgeRecord belongs")
    need_len(t.points, 2, 'points')
    put_ints(out, t.points, 4, False, 'points')
    _e_tags(out, t.tags, s, st, 4)


def _e_edge(out: bytearray, c: EdgeChunk, s: Settings) -> None:
    if not isinstance(c.records, list):
        raise ModelProblem("records must be a list", "records")
    put_int(out, len(c.records), 4, False, "records")
    encode_record = _er_edge
    for i, t in enumerate(c.records):
        try:
            encode_record(out, t, s)
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None


def _dr_spln(r: Reader, s: Settings, i: int) -> SplnRecord:
    st = _State()
    v_numpts = r.u32('/chunks/SPLN/record/0')
    st.spln_numpts = v_numpts
    r.check_count(v_numpts, 4, '/chunks/SPLN/record/1', 'points')
    v_points = r.ints(4, False, v_numpts, '/chunks/SPLN/record/1')
    v_tags = _d_tags(r, s, st, i, '/chunks/SPLN/record/2', 4)
    return SplnRecord(v_points, v_tags)


def _d_spln(r: Reader, s: Settings) -> SplnChunk:
    count = r.read_int(4, False, "/chunks/SPLN/count")
    r.check_count(count, 8, "/chunks/SPLN", "NumSPLNs")
    decode_record = _dr_spln
    records = [decode_record(r, s, i) for i in range(count)]
    end_of_records(r, "/chunks/SPLN")
    return SplnChunk(records)


def _er_spln(out: bytearray, t: SplnRecord, s: Settings) -> None:
    st = _State()
    if type(t) is not SplnRecord:
        raise ModelProblem(f"a {type(t).__name__} where a SplnRecord belongs")
    v_numpts = length(t.points, "points")
    if v_numpts > 4294967295:
        raise ModelProblem(M.model_too_long("ULONG")[1], "points")
    put_int(out, v_numpts, 4, False, 'numpts')
    st.spln_numpts = v_numpts
    put_ints(out, t.points, 4, False, 'points')
    _e_tags(out, t.tags, s, st, 4)


def _e_spln(out: bytearray, c: SplnChunk, s: Settings) -> None:
    if not isinstance(c.records, list):
        raise ModelProblem("records must be a list", "records")
    put_int(out, len(c.records), 4, False, "records")
    encode_record = _er_spln
    for i, t in enumerate(c.records):
        try:
            encode_record(out, t, s)
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None


def _dr_prim(r: Reader, s: Settings, i: int) -> PrimRecord:
    st = _State()
    v_tags = _d_tags(r, s, st, i, '/chunks/PRIM/record/0', 4)
    return PrimRecord(v_tags)


def _d_prim(r: Reader, s: Settings) -> PrimChunk:
    count = r.read_int(4, False, "/chunks/PRIM/count")
    r.check_count(count, 4, "/chunks/PRIM", "NumPRIMs")
    decode_record = _dr_prim
    records = [decode_record(r, s, i) for i in range(count)]
    end_of_records(r, "/chunks/PRIM")
    return PrimChunk(records)


def _er_prim(out: bytearray, t: PrimRecord, s: Settings) -> None:
    st = _State()
    if type(t) is not PrimRecord:
        raise ModelProblem(f"a {type(t).__name__} where a PrimRecord belongs")
    _e_tags(out, t.tags, s, st, 4)


def _e_prim(out: bytearray, c: PrimChunk, s: Settings) -> None:
    if not isinstance(c.records, list):
        raise ModelProblem("records must be a list", "records")
    put_int(out, len(c.records), 4, False, "records")
    encode_record = _er_prim
    for i, t in enumerate(c.records):
        try:
            encode_record(out, t, s)
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None


def _dr_hier(r: Reader, s: Settings, i: int) -> HierRecord:
    st = _State()
    v_tags = _d_tags(r, s, st, i, '/chunks/HIER/record/0', 4)
    return HierRecord(v_tags)


def _d_hier(r: Reader, s: Settings) -> HierChunk:
    count = r.read_int(4, False, "/chunks/HIER/count")
    r.check_count(count, 4, "/chunks/HIER", "NumHiers")
    decode_record = _dr_hier
    records = [decode_record(r, s, i) for i in range(count)]
    end_of_records(r, "/chunks/HIER")
    return HierChunk(records)


def _er_hier(out: bytearray, t: HierRecord, s: Settings) -> None:
    st = _State()
    if type(t) is not HierRecord:
        raise ModelProblem(f"a {type(t).__name__} where a HierRecord belongs")
    _e_tags(out, t.tags, s, st, 4)


def _e_hier(out: bytearray, c: HierChunk, s: Settings) -> None:
    if not isinstance(c.records, list):
        raise ModelProblem("records must be a list", "records")
    put_int(out, len(c.records), 4, False, "records")
    encode_record = _er_hier
    for i, t in enumerate(c.records):
        try:
            encode_record(out, t, s)
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None


def _dr_attr(r: Reader, s: Settings, i: int) -> AttrRecord:
    st = _State()
    v_tags = _d_tags(r, s, st, i, '/chunks/ATTR/record/0', 4)
    return AttrRecord(v_tags)


def _d_attr(r: Reader, s: Settings) -> AttrChunk:
    count = r.read_int(4, False, "/chunks/ATTR/count")
    r.check_count(count, 4, "/chunks/ATTR", "NumATTRs")
    decode_record = _dr_attr
    records = [decode_record(r, s, i) for i in range(count)]
    end_of_records(r, "/chunks/ATTR")
    return AttrChunk(records)


def _er_attr(out: bytearray, t: AttrRecord, s: Settings) -> None:
    st = _State()
    if type(t) is not AttrRecord:
        raise ModelProblem(f"a {type(t).__name__} where a AttrRecord belongs")
    _e_tags(out, t.tags, s, st, 4)


def _e_attr(out: bytearray, c: AttrChunk, s: Settings) -> None:
    if not isinstance(c.records, list):
        raise ModelProblem("records must be a list", "records")
    put_int(out, len(c.records), 4, False, "records")
    encode_record = _er_attr
    for i, t in enumerate(c.records):
        try:
            encode_record(out, t, s)
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None


def _dr_txtr(r: Reader, s: Settings, i: int) -> TxtrRecord:
    st = _State()
    v_namelen = r.read_int(2, False, '/chunks/TXTR/record/0')
    v_name = r.text(v_namelen, '/chunks/TXTR/record/1')
    v_tags = _d_tags(r, s, st, i, '/chunks/TXTR/record/2', 4)
    return TxtrRecord(v_name, v_tags)


def _d_txtr(r: Reader, s: Settings) -> TxtrChunk:
    count = r.read_int(4, False, "/chunks/TXTR/count")
    r.check_count(count, 6, "/chunks/TXTR", "NumTXTRs")
    decode_record = _dr_txtr
    records = [decode_record(r, s, i) for i in range(count)]
    end_of_records(r, "/chunks/TXTR")
    return TxtrChunk(records)


def _er_txtr(out: bytearray, t: TxtrRecord, s: Settings) -> None:
    st = _State()
    if type(t) is not TxtrRecord:
        raise ModelProblem(f"a {type(t).__name__} where a TxtrRecord belongs")
    v_namelen = length(t.name, "name", True)
    if v_namelen > 65535:
        raise ModelProblem(M.model_too_long("UWORD")[1], "name")
    put_int(out, v_namelen, 2, False, 'namelen')
    out += latin1(t.name, 'name')
    _e_tags(out, t.tags, s, st, 4)


def _e_txtr(out: bytearray, c: TxtrChunk, s: Settings) -> None:
    if not isinstance(c.records, list):
        raise ModelProblem("records must be a list", "records")
    put_int(out, len(c.records), 4, False, "records")
    encode_record = _er_txtr
    for i, t in enumerate(c.records):
        try:
            encode_record(out, t, s)
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None


def _d_back(r: Reader, s: Settings) -> BackChunk:
    st = _State()
    i = 0
    v_tags = _d_tags(r, s, st, i, '/chunks/BACK/record/0', 4)
    end_of_records(r, "/chunks/BACK")
    return BackChunk(v_tags)


def _e_back(out: bytearray, c: BackChunk, s: Settings) -> None:
    st = _State()
    t = c
    _e_tags(out, t.tags, s, st, 4)


def _dr_obsv(r: Reader, s: Settings, i: int) -> ObsvRecord:
    st = _State()
    v_tags = _d_tags(r, s, st, i, '/chunks/OBSV/record/0', 4)
    return ObsvRecord(v_tags)


def _d_obsv(r: Reader, s: Settings) -> ObsvChunk:
    count = r.read_int(4, False, "/chunks/OBSV/count")
    r.check_count(count, 4, "/chunks/OBSV", "NumOBSVs")
    decode_record = _dr_obsv
    records = [decode_record(r, s, i) for i in range(count)]
    end_of_records(r, "/chunks/OBSV")
    return ObsvChunk(records)


def _er_obsv(out: bytearray, t: ObsvRecord, s: Settings) -> None:
    st = _State()
    if type(t) is not ObsvRecord:
        raise ModelProblem(f"a {type(t).__name__} where a ObsvRecord belongs")
    _e_tags(out, t.tags, s, st, 4)


def _e_obsv(out: bytearray, c: ObsvChunk, s: Settings) -> None:
    if not isinstance(c.records, list):
        raise ModelProblem("records must be a list", "records")
    put_int(out, len(c.records), 4, False, "records")
    encode_record = _er_obsv
    for i, t in enumerate(c.records):
        try:
            encode_record(out, t, s)
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None


def _dr_disp(r: Reader, s: Settings, i: int) -> DispRecord:
    st = _State()
    v_tags = _d_tags(r, s, st, i, '/chunks/DISP/record/0', 4)
    return DispRecord(v_tags)


def _d_disp(r: Reader, s: Settings) -> DispChunk:
    count = r.read_int(4, False, "/chunks/DISP/count")
    r.check_count(count, 4, "/chunks/DISP", "NumDisps")
    decode_record = _dr_disp
    records = [decode_record(r, s, i) for i in range(count)]
    end_of_records(r, "/chunks/DISP")
    return DispChunk(records)


def _er_disp(out: bytearray, t: DispRecord, s: Settings) -> None:
    st = _State()
    if type(t) is not DispRecord:
        raise ModelProblem(f"a {type(t).__name__} where a DispRecord belongs")
    _e_tags(out, t.tags, s, st, 4)


def _e_disp(out: bytearray, c: DispChunk, s: Settings) -> None:
    if not isinstance(c.records, list):
        raise ModelProblem("records must be a list", "records")
    put_int(out, len(c.records), 4, False, "records")
    encode_record = _er_disp
    for i, t in enumerate(c.records):
        try:
            encode_record(out, t, s)
        except ModelProblem as p:
            raise p.within(f"/records/{i}") from None


_CHUNK_DECODERS: dict[bytes, Callable[[Reader, Settings], Chunk]] = {
    b'PREF': _d_pref,
    b'MACR': _d_macr,
    b'SBAS': _d_sbas,
    b'TRGB': _d_trgb,
    b'VERT': _d_vert,
    b'EDGE': _d_edge,
    b'SPLN': _d_spln,
    b'PRIM': _d_prim,
    b'HIER': _d_hier,
    b'ATTR': _d_attr,
    b'TXTR': _d_txtr,
    b'BACK': _d_back,
    b'OBSV': _d_obsv,
    b'DISP': _d_disp,
}

# counted chunks: (count size, minimum record size, count name, record decoder), for streaming
_RECORD_DECODERS: dict[bytes, tuple[int, int, str, Callable[[Reader, Settings, int], Any]]] = {
    b'MACR': (4, 8, "NumMacros", _dr_macr),
    b'SBAS': (4, 36, "NumSBASes", _dr_sbas),
    b'TRGB': (4, 2, "NumTRGBs", _dr_trgb),
    b'VERT': (4, 4, "NumVERTs", _dr_vert),
    b'EDGE': (4, 12, "NumEDGEs", _dr_edge),
    b'SPLN': (4, 8, "NumSPLNs", _dr_spln),
    b'PRIM': (4, 4, "NumPRIMs", _dr_prim),
    b'HIER': (4, 4, "NumHiers", _dr_hier),
    b'ATTR': (4, 4, "NumATTRs", _dr_attr),
    b'TXTR': (4, 6, "NumTXTRs", _dr_txtr),
    b'OBSV': (4, 4, "NumOBSVs", _dr_obsv),
    b'DISP': (4, 4, "NumDisps", _dr_disp),
}

_CHUNK_ENCODERS: dict[type, tuple[bytes, Callable[[bytearray, Any, Settings], None]]] = {
    PrefChunk: (b'PREF', _e_pref),
    MacrChunk: (b'MACR', _e_macr),
    SbasChunk: (b'SBAS', _e_sbas),
    TrgbChunk: (b'TRGB', _e_trgb),
    VertChunk: (b'VERT', _e_vert),
    EdgeChunk: (b'EDGE', _e_edge),
    SplnChunk: (b'SPLN', _e_spln),
    PrimChunk: (b'PRIM', _e_prim),
    HierChunk: (b'HIER', _e_hier),
    AttrChunk: (b'ATTR', _e_attr),
    TxtrChunk: (b'TXTR', _e_txtr),
    BackChunk: (b'BACK', _e_back),
    ObsvChunk: (b'OBSV', _e_obsv),
    DispChunk: (b'DISP', _e_disp),
}

# counted chunks by ID: (count size, record encoder), for the streaming writer
_RECORD_ENCODERS: dict[str, tuple[int, Callable[[bytearray, Any, Settings], None]]] = {
    "MACR": (4, _er_macr),
    "SBAS": (4, _er_sbas),
    "TRGB": (4, _er_trgb),
    "VERT": (4, _er_vert),
    "EDGE": (4, _er_edge),
    "SPLN": (4, _er_spln),
    "PRIM": (4, _er_prim),
    "HIER": (4, _er_hier),
    "ATTR": (4, _er_attr),
    "TXTR": (4, _er_txtr),
    "OBSV": (4, _er_obsv),
    "DISP": (4, _er_disp),
}


# ---------------------------------------------------------------- files


def _read_pref(buf: Any, body: int, size: int) -> tuple[Settings, Chunk]:
    """R27 step 3: the PREF chunk and the float settings it makes (R4, R6)."""
    decoded = _d_pref(Reader(buf, body, body + size), DEFAULT_SETTINGS)
    try:
        settings = Settings(pref_settings(decoded.prefs), body + 6)
    except PrefValueError as exc:
        fail("bad-pref", exc.offset, str(exc), "/pref")
    return settings, decoded




def _accelerator() -> Any:
    """``ob3d._accel``, the C codec under strict decoding and encoding (docs/performance.md),
    when it was built for this package and OB3D_PURE_PYTHON is not set."""
    if os.environ.get("OB3D_PURE_PYTHON"):
        return None
    try:
        accel = importlib.import_module(f"{__package__}._accel")
        # only the extension beside these modules (an editable install's finder could
        # give another package's), built for this very model
        if os.path.dirname(os.path.abspath(accel.__file__ or "")) != os.path.dirname(os.path.abspath(__file__)):
            return None
        accel.bind("5997d268dc7b3698ca119bf3fa182c9c")
    except ImportError:
        return None
    return accel


_ACCEL = _accelerator()
ACCELERATED: bool = _ACCEL is not None
"""Whether strict ``decode`` and ``encode`` run the compiled accelerator (same objects,
bytes and errors)."""


def decode(data: bytes | bytearray | memoryview, strict: bool = True, *, pure: bool = False) -> Document:
    """Decode a FORM OB3D file.

    Strict decoding raises the first problem as an ``Ob3dError`` subclass.
    With ``strict=False`` a chunk whose content cannot be read (an unknown
    tag, R17, or any other content error) is kept verbatim as a RawChunk and
    named in ``Document.warnings``; framing and PREF errors stay fatal.

    Where the accelerator is built (``ACCELERATED``), strict decoding lets
    the C codec read the file and makes the same objects from its model;
    a file it refuses is read here again, so the error raised is this
    codec's.  ``pure=True`` (or OB3D_PURE_PYTHON=1) decodes in Python alone:
    the reference the toolkit checks every codec against.
    """
    if strict and not pure and _ACCEL is not None:
        made: Document | None = _ACCEL.decode(data)
        if made is not None:
            return made
    doc = Document()
    doc.chunks, doc.warnings = decode_file(_TABLES, bytes(data), strict)
    return doc


@dataclass(slots=True)
class StreamChunk:
    """A chunk met while streaming: its place, ID and size; ``value`` is the
    whole chunk for chunks without records (PREF, BACK, unknown ones), and
    None for chunks of records, whose ``records`` StreamRecords follow."""

    index: int
    id: str
    offset: int
    size: int
    value: Chunk | None
    records: int
    settings: Settings  # the file's, from its PREF chunk (R4): what a Writer copying it needs
    form_size: int  # the FORM's ckSize, which a Writer to a destination that cannot seek needs


@dataclass(slots=True)
class StreamRecord:
    """One record of the chunk ``chunk_index``, decoded on its own."""

    chunk_index: int
    id: str
    index: int
    record: Any


# what the file walks of the runtime (_container.py) need of this schema
_TABLES: Tables[Settings, Chunk] = Tables(
    _CONTAINER, DEFAULT_SETTINGS, _read_pref, _CHUNK_DECODERS, _RECORD_DECODERS, RawChunk, StreamChunk, StreamRecord
)


def stream(source: str | os.PathLike[str] | BinaryIO) -> Iterator[StreamChunk | StreamRecord]:
    """Decode a file one record at a time, in memory independent of its size.

    The file is memory-mapped (a stream that cannot be is first spooled to a
    temporary file) and pages already decoded are given back as decoding
    moves on.  Checks and errors are those of strict ``decode``, met in the
    same order; records already yielded stay valid.
    """
    return stream_file(_TABLES, source)


def _pref_of(chunk: PrefChunk, index: int) -> Settings:
    text = chunk.prefs
    try:
        return Settings(pref_settings(text if type(text) is str else ""))
    except PrefValueError as exc:
        fail_model(f"/chunks/{index}/Prefs", str(exc))


def _put_chunk(out: bytearray, chunk: Chunk, settings: Settings, index: int) -> None:
    """Append one framed chunk (header, body, pad) to out."""
    start = len(out)
    if type(chunk) is RawChunk:
        try:
            ident = latin1(chunk.id, "id")
            if len(ident) != 4:
                raise ModelProblem(M.json_chunk_id()[1], "id")
            if not isinstance(chunk.data, (bytes, bytearray)):
                raise ModelProblem("raw data must be bytes", "raw")
        except ModelProblem as p:
            fail_model(f"/chunks/{index}{p.path}", p.message)
        out += ident + b"\0\0\0\0"
        out += chunk.data
    else:
        entry = _CHUNK_ENCODERS.get(type(chunk))
        if entry is None:
            fail_model(f"/chunks/{index}", f"{type(chunk).__name__} is not a chunk")
        out += entry[0] + b"\0\0\0\0"
        try:
            entry[1](out, chunk, settings)
        except ModelProblem as p:
            del out[start:]
            fail_model(f"/chunks/{index}{p.path}", p.message)
    size = len(out) - start - 8
    if size > 0xFFFFFFFF:
        del out[start:]
        fail_model(f"/chunks/{index}", M.chunk_too_big()[1])
    _U32.pack_into(out, start + 4, size)
    if size & 1:
        out.append(0)


def encode(doc: Document, *, pure: bool = False) -> bytes:
    """Encode a document; counts, sizes and pads come from the data (R13, R24).

    A model that would not decode back to itself raises BadModelError with
    the path of the offending value (``/chunks/3/records/0/tags/1/diffuse``).

    With the accelerator (``ACCELERATED``) the C encoder writes a document
    it can read back from the model exactly; any other, and every error, is
    left to the encoder here.  ``pure=True`` encodes in Python alone.
    """
    if not pure and _ACCEL is not None:
        made: bytes | None = _ACCEL.encode(doc)
        if made is not None:
            return made
    if type(doc) is not Document:
        fail_model("/", f"a Document is needed, not {type(doc).__name__}")
    if not isinstance(doc.chunks, (list, tuple)):
        fail_model("/chunks", "chunks must be a list")
    settings = DEFAULT_SETTINGS
    seen_pref = -1
    for index, chunk in enumerate(doc.chunks):
        if type(chunk) is PrefChunk:
            if seen_pref >= 0:
                fail_model(f"/chunks/{index}", M.pref_second()[1])
            seen_pref = index
            settings = _pref_of(chunk, index)
    out = bytearray(_FORM + b"\0\0\0\0" + _FORM_TYPE)
    for index, chunk in enumerate(doc.chunks):
        _put_chunk(out, chunk, settings, index)
    if len(out) - 8 > 0xFFFFFFFF:
        fail_model("/chunks", M.form_too_big()[1])
    _U32.pack_into(out, 4, len(out) - 8)
    return bytes(out)


# ---------------------------------------------------------------- streaming encode


def record_size(chunk_id: str, record: Any, settings: Settings = DEFAULT_SETTINGS) -> int:
    """The bytes one record of chunk ``chunk_id`` takes, for declaring sizes
    to a Writer whose destination cannot seek."""
    entry = _RECORD_ENCODERS.get(chunk_id)
    if entry is None:
        fail_model("/", M.not_records()[1])
    out = bytearray()
    try:
        entry[1](out, record, settings)
    except ModelProblem as p:
        fail_model(p.path or "/", p.message)
    return len(out)


def chunk_size(chunk: Chunk, settings: Settings = DEFAULT_SETTINGS) -> int:
    """A whole chunk's ckSize.  A chunk of records' ckSize is 4 plus its
    records' sizes; the FORM's is 4 plus, for each chunk, 8 and its ckSize
    rounded up to even."""
    out = bytearray()
    _put_chunk(out, chunk, settings, 0)
    return int(_U32.unpack_from(out, 4)[0])


class Writer(FormWriter[Settings]):
    """Write a FORM OB3D file chunk by chunk and record by record, in memory
    independent of its size.

    Sizes and counts left as None are patched when the destination can seek;
    one that cannot needs them all declared (``record_size`` and
    ``chunk_size`` compute them), and each is checked against what was
    written.  ``settings`` size the floats (R4); without them they come from
    a PREF chunk written first, and a PREF written later must agree with
    those the chunks before it were written with.

        with open("out.ob3d", "wb") as f, Writer(f) as w:
            w.chunk(pref)
            w.begin("VERT")
            for record in records:
                w.record(record)
            w.end()

    The framing (``begin``, ``record``, ``end``, ``close``) is the runtime's
    (``_container.FormWriter``); this class adds the schema's chunks.
    """

    def __init__(self, dest: BinaryIO, form_size: int | None = None, settings: Settings | None = None) -> None:
        super().__init__(dest, form_size, settings if settings is not None else DEFAULT_SETTINGS, _CONTAINER)
        self._seen_pref = False

    def __enter__(self) -> Writer:
        return self

    def __exit__(self, kind: object, value: object, tb: object) -> None:
        if kind is None:
            self.close()

    def chunk(self, chunk: Chunk) -> None:
        """A whole chunk of any kind."""
        super().chunk(chunk)

    def _chunk_settings(self, chunk: Chunk, index: int) -> Settings:
        if type(chunk) is not PrefChunk:
            return self._settings
        if self._seen_pref:
            fail_model(f"/chunks/{index}", M.pref_second()[1])
        mine = _pref_of(chunk, index)
        if index and mine.encodings() != self._settings.encodings():
            fail_model(f"/chunks/{index}", M.writer_pref_differs("Writer")[1])
        self._seen_pref = True
        return mine

    def _put_chunk(self, out: bytearray, chunk: Chunk, settings: Settings, index: int) -> None:
        _put_chunk(out, chunk, settings, index)

    def _record_encoder(self, chunk_id: str) -> tuple[int, RecordEncoder[Settings]] | None:
        return _RECORD_ENCODERS.get(chunk_id)


def copy(source: str | os.PathLike[str] | BinaryIO, dest: BinaryIO) -> None:
    """Stream ``source`` through a Writer into ``dest``, one record at a time:
    a strictly valid file comes out byte for byte (R24), in memory independent
    of its size.  Sizes are patched when ``dest`` can seek, and declared from
    the source's otherwise."""
    writer: Writer | None = None
    open_records = False
    declared = not seekable(dest)
    for item in stream(source):
        if type(item) is StreamChunk:
            if writer is None:
                writer = Writer(dest, item.form_size if declared else None, item.settings)
            if open_records:
                writer.end()
            open_records = item.value is None
            if item.value is not None:
                writer.chunk(item.value)
            elif declared:
                writer.begin(item.id, item.records, item.size)
            else:
                writer.begin(item.id)
        else:
            assert writer is not None and type(item) is StreamRecord
            writer.record(item.record)
    if writer is None:  # a FORM without chunks
        writer = Writer(dest, 4 if declared else None)
    if open_records:
        writer.end()
    writer.close()
