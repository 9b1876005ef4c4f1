// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
/**
 * Decode and encode FORM OB3D files.
 *
 * The decoder follows R27: the FORM header, then a walk over every chunk
 * header, then the PREF chunk (whose settings size every float, R4), then
 * each chunk's content in file order.  Every count is checked against the
 * bytes left in its chunk before anything is allocated (R28).
 */

import {
  type Container,
  type DecodeTables,
  FormWriter,
  type Input,
  type RecordDecoder,
  type RecordEncoder,
  type Sink,
  type StreamChunk as Chunk0,
  type StreamInput,
  type StreamRecord as Record0,
  decodeFile,
  end,
  gather,
  streamFile,
} from "./container.js";
import * as M from "./messages.js";
import {
  ByteSink,
  type FloatCodec,
  ModelProblem,
  Ob3dError,
  Reader,
  checkLines,
  failModel,
  failWith,
  floatCodec,
  latin1,
  lengthOf,
  lineCount,
  needLen,
  prefSettings,
  putInt,
  putInts,
  shownValue,
} from "./runtime.js";
import type * as T from "./model.js";
import { FLOAT_KINDS, VARIANT_ENCODINGS } from "./schema.js";

const CONTAINER: Container = {
  formId: [70, 79, 82, 77],
  formType: [79, 66, 51, 68],
  prefId: [80, 82, 69, 70],
  prefPath: "/chunks/PREF",
};

/** The FORM-wide settings of its PREF chunk: the codec of each float kind
 * (R6) and every PREF variable as written (R12). */
export class Settings {
  readonly values: ReadonlyMap<string, string>;
  readonly coorfloat: FloatCodec;
  readonly timefloat: FloatCodec;
  readonly attfloat: FloatCodec;
  readonly float: FloatCodec;

  /** Throws PrefValueError naming the offending line for a bad float kind value. */
  constructor(values: ReadonlyMap<string, readonly [string, number]> = new Map(), textOffset = 0) {
    this.values = new Map(Array.from(values, ([name, [v]]) => [name, v]));
    this.coorfloat = kindCodec("COORFLOAT", values, textOffset);
    this.timefloat = kindCodec("TIMEFLOAT", values, textOffset);
    this.attfloat = kindCodec("ATTFLOAT", values, textOffset);
    this.float = kindCodec("FLOAT", values, textOffset);
  }

  /** The variant of each float kind: what decides the bytes (R4). */
  encodings(): string[] {
    return [this.coorfloat.variant, this.timefloat.variant, this.attfloat.variant, this.float.variant];
  }

  /** TIMEBASE or ATTBASE for the integer variants of `kind`; 1 if unset or not a number. */
  divisor(kind: string): number {
    const variable = FLOAT_KINDS[kind]?.[3];
    const value = variable ? Number(this.values.get(variable) ?? "1") : 1;
    return Number.isNaN(value) ? 1 : value;
  }
}

export class PrefValueError extends Error {
  constructor(
    message: string,
    readonly offset: number,
  ) {
    super(message);
  }
}

function kindCodec(kind: string, values: ReadonlyMap<string, readonly [string, number]>, textOffset: number): FloatCodec {
  const [variable, allowed, fallback] = FLOAT_KINDS[kind]!;
  const [variant, line] = values.get(variable) ?? [fallback, 0];
  if (!allowed.includes(variant)) {
    throw new PrefValueError(M.prefVariant(variable, shownValue(variant), allowed.join(", "))[1], textOffset + line);
  }
  return floatCodec(variant, VARIANT_ENCODINGS[variant]!);
}

export const DEFAULT_SETTINGS = new Settings();

/** The settings of a document's PREF chunk (defaults without one). */
export function settingsOf(doc: T.Document): Settings {
  for (const chunk of doc.chunks) {
    if (chunk.id === "PREF" && !("raw" in chunk)) return new Settings(prefSettings(chunk.prefs));
  }
  return DEFAULT_SETTINGS;
}

/** Record state (R18, R26): set by context tags, read by size rules. */
class State {
  cols: number = 3;
  size: number = 3;
  primNumpts: number | null = null;
  splnNumpts: number | null = null;
}

// ---------------------------------------------------------------- tags

function dOb3dName(r: Reader, _s: Settings, _st: State): T.Ob3dName {
  const v_namelen = r.readInt(2, false, "/tags/OB3D_Name/fields/0");
  const v_name = r.text(v_namelen, "/tags/OB3D_Name/fields/1");
  return { tag: "OB3D_Name", name: v_name };
}

function eOb3dName(out: ByteSink, t: T.Ob3dName, _s: Settings, _st: State): void {
  out.u32(0x00000000);
  const v_namelen = lengthOf(t.name, "name");
  if (v_namelen > 65535) {
    throw new ModelProblem(M.modelTooLong("UWORD")[1], "name");
  }
  putInt(out, v_namelen, 2, false, "namelen");
  out.bytes(latin1(t.name, "name"));
}

function dOb3dParent(r: Reader, _s: Settings, _st: State): T.Ob3dParent {
  const v_parent = r.u32("/tags/OB3D_Parent/fields/0");
  return { tag: "OB3D_Parent", parent: v_parent };
}

function eOb3dParent(out: ByteSink, t: T.Ob3dParent, _s: Settings, _st: State): void {
  out.u32(0x00000001);
  putInt(out, t.parent, 4, false, "parent");
}

function dOb3dClone(r: Reader, _s: Settings, _st: State): T.Ob3dClone {
  const v_clone = r.u32("/tags/OB3D_Clone/fields/0");
  return { tag: "OB3D_Clone", clone: v_clone };
}

function eOb3dClone(out: ByteSink, t: T.Ob3dClone, _s: Settings, _st: State): void {
  out.u32(0x00000002);
  putInt(out, t.clone, 4, false, "clone");
}

function dOb3dRelSurf(r: Reader, _s: Settings, _st: State): T.Ob3dRelSurf {
  const v_relsurf = r.u32("/tags/OB3D_RelSurf/fields/0");
  return { tag: "OB3D_RelSurf", relsurf: v_relsurf };
}

function eOb3dRelSurf(out: ByteSink, t: T.Ob3dRelSurf, _s: Settings, _st: State): void {
  out.u32(0x00000003);
  putInt(out, t.relsurf, 4, false, "relsurf");
}

function dOb3dTimeStamp(r: Reader, s: Settings, _st: State): T.Ob3dTimeStamp {
  const v_timestamp = s.timefloat.read(r, "/tags/OB3D_TimeStamp/fields/0");
  return { tag: "OB3D_TimeStamp", timestamp: v_timestamp };
}

function eOb3dTimeStamp(out: ByteSink, t: T.Ob3dTimeStamp, s: Settings, _st: State): void {
  out.u32(0x00000004);
  s.timefloat.writeN(out, [t.timestamp], "timestamp");
}

function dOb3dCycle(r: Reader, s: Settings, _st: State): T.Ob3dCycle {
  const v_start = s.timefloat.read(r, "/tags/OB3D_Cycle/fields/0");
  const v_length = s.timefloat.read(r, "/tags/OB3D_Cycle/fields/1");
  return { tag: "OB3D_Cycle", start: v_start, length: v_length };
}

function eOb3dCycle(out: ByteSink, t: T.Ob3dCycle, s: Settings, _st: State): void {
  out.u32(0x00000005);
  s.timefloat.writeN(out, [t.start], "start");
  s.timefloat.writeN(out, [t.length], "length");
}

function dOb3dInterpolation(r: Reader, _s: Settings, _st: State): T.Ob3dInterpolation {
  const v_status = r.u32("/tags/OB3D_Interpolation/fields/0");
  return { tag: "OB3D_Interpolation", status: v_status };
}

function eOb3dInterpolation(out: ByteSink, t: T.Ob3dInterpolation, _s: Settings, _st: State): void {
  out.u32(0x00000006);
  putInt(out, t.status, 4, false, "status");
}

function dOb3dTexture(r: Reader, _s: Settings, _st: State): T.Ob3dTexture {
  const v_texture = r.u32("/tags/OB3D_Texture/fields/0");
  return { tag: "OB3D_Texture", texture: v_texture };
}

function eOb3dTexture(out: ByteSink, t: T.Ob3dTexture, _s: Settings, _st: State): void {
  out.u32(0x00000007);
  putInt(out, t.texture, 4, false, "texture");
}

function dOb3dScript(r: Reader, _s: Settings, _st: State): T.Ob3dScript {
  const v_namelen = r.readInt(2, false, "/tags/OB3D_Script/fields/0");
  const v_name = r.text(v_namelen, "/tags/OB3D_Script/fields/1");
  return { tag: "OB3D_Script", name: v_name };
}

function eOb3dScript(out: ByteSink, t: T.Ob3dScript, _s: Settings, _st: State): void {
  out.u32(0x00000008);
  const v_namelen = lengthOf(t.name, "name");
  if (v_namelen > 65535) {
    throw new ModelProblem(M.modelTooLong("UWORD")[1], "name");
  }
  putInt(out, v_namelen, 2, false, "namelen");
  out.bytes(latin1(t.name, "name"));
}

function dVertPosition(r: Reader, s: Settings, _st: State): T.VertPosition {
  const v_position = s.coorfloat.readN(r, 3, "/tags/VERT_Position/fields/0");
  return { tag: "VERT_Position", position: v_position };
}

function eVertPosition(out: ByteSink, t: T.VertPosition, s: Settings, _st: State): void {
  out.u32(0x00010000);
  needLen(t.position, 3, "position");
  s.coorfloat.writeN(out, t.position, "position");
}

function dVertVelocity(r: Reader, s: Settings, _st: State): T.VertVelocity {
  const v_velocity = s.coorfloat.readN(r, 3, "/tags/VERT_Velocity/fields/0");
  return { tag: "VERT_Velocity", velocity: v_velocity };
}

function eVertVelocity(out: ByteSink, t: T.VertVelocity, s: Settings, _st: State): void {
  out.u32(0x00010001);
  needLen(t.velocity, 3, "velocity");
  s.coorfloat.writeN(out, t.velocity, "velocity");
}

function dSplnBasis(r: Reader, _s: Settings, _st: State): T.SplnBasis {
  const v_basisnum = r.readInt(2, false, "/tags/SPLN_Basis/fields/0");
  return { tag: "SPLN_Basis", basisnum: v_basisnum };
}

function eSplnBasis(out: ByteSink, t: T.SplnBasis, _s: Settings, _st: State): void {
  out.u32(0x00020000);
  putInt(out, t.basisnum, 2, false, "basisnum");
}

function dSplnNurbOrder(r: Reader, _s: Settings, _st: State): T.SplnNurbOrder {
  const v_order = r.readInt(2, false, "/tags/SPLN_NURB_Order/fields/0");
  return { tag: "SPLN_NURB_Order", order: v_order };
}

function eSplnNurbOrder(out: ByteSink, t: T.SplnNurbOrder, _s: Settings, _st: State): void {
  out.u32(0x00020001);
  putInt(out, t.order, 2, false, "order");
}

function dSplnTrimSurf(r: Reader, _s: Settings, _st: State): T.SplnTrimSurf {
  const v_trimsurf = r.u32("/tags/SPLN_TrimSurf/fields/0");
  return { tag: "SPLN_TrimSurf", trimsurf: v_trimsurf };
}

function eSplnTrimSurf(out: ByteSink, t: T.SplnTrimSurf, _s: Settings, _st: State): void {
  out.u32(0x00020002);
  putInt(out, t.trimsurf, 4, false, "trimsurf");
}

function dSplnNurbKnots(r: Reader, s: Settings, _st: State): T.SplnNurbKnots {
  const v_num = r.readInt(2, false, "/tags/SPLN_NURBKnots/fields/0");
  r.checkCount(v_num, 2, "/tags/SPLN_NURBKnots/fields/1", "knots");
  const v_knots = s.float.readN(r, v_num, "/tags/SPLN_NURBKnots/fields/1");
  return { tag: "SPLN_NURBKnots", knots: v_knots };
}

function eSplnNurbKnots(out: ByteSink, t: T.SplnNurbKnots, s: Settings, _st: State): void {
  out.u32(0x00020003);
  const v_num = lengthOf(t.knots, "knots");
  if (v_num > 65535) {
    throw new ModelProblem(M.modelTooLong("UWORD")[1], "knots");
  }
  putInt(out, v_num, 2, false, "num");
  s.float.writeN(out, t.knots, "knots");
}

function dSplnNurbWeights(r: Reader, s: Settings, st: State): T.SplnNurbWeights {
  const c_weights_spln_numpts = st.splnNumpts;
  if (c_weights_spln_numpts === null) {
    failWith(M.stateUnknown("count-mismatch", "SPLN_NURBWeights", "spln_numpts"), r.pos, "/tags/SPLN_NURBWeights/fields/0");
  }
  r.checkCount(c_weights_spln_numpts, 2, "/tags/SPLN_NURBWeights/fields/0", "weights");
  const v_weights = s.coorfloat.readN(r, c_weights_spln_numpts, "/tags/SPLN_NURBWeights/fields/0");
  return { tag: "SPLN_NURBWeights", weights: v_weights };
}

function eSplnNurbWeights(out: ByteSink, t: T.SplnNurbWeights, s: Settings, st: State): void {
  out.u32(0x00020004);
  const c_weights_spln_numpts = st.splnNumpts;
  if (c_weights_spln_numpts === null) {
    throw new ModelProblem(M.stateUnknown("bad-model", "SPLN_NURBWeights", "spln_numpts")[1], "weights");
  }
  needLen(t.weights, c_weights_spln_numpts, "weights");
  s.coorfloat.writeN(out, t.weights, "weights");
}

function dPrimPoints(r: Reader, _s: Settings, st: State): T.PrimPoints {
  const v_numpts = r.u32("/tags/PRIM_Points/fields/0");
  st.primNumpts = v_numpts;
  r.checkCount(v_numpts, 4, "/tags/PRIM_Points/fields/1", "points");
  const v_points = r.ints(4, false, v_numpts, "/tags/PRIM_Points/fields/1");
  return { tag: "PRIM_Points", points: v_points };
}

function ePrimPoints(out: ByteSink, t: T.PrimPoints, _s: Settings, st: State): void {
  out.u32(0x00030000);
  const v_numpts = lengthOf(t.points, "points");
  if (v_numpts > 4294967295) {
    throw new ModelProblem(M.modelTooLong("ULONG")[1], "points");
  }
  putInt(out, v_numpts, 4, false, "numpts");
  st.primNumpts = v_numpts;
  putInts(out, t.points, 4, false, "points");
}

function dPrimPolySmoothing(r: Reader, _s: Settings, _st: State): T.PrimPolySmoothing {
  const v_smoothing = r.readInt(2, false, "/tags/PRIM_PolySmoothing/fields/0");
  return { tag: "PRIM_PolySmoothing", smoothing: v_smoothing };
}

function ePrimPolySmoothing(out: ByteSink, t: T.PrimPolySmoothing, _s: Settings, _st: State): void {
  out.u32(0x00030001);
  putInt(out, t.smoothing, 2, false, "smoothing");
}

function dPrimSurfBasis(r: Reader, _s: Settings, _st: State): T.PrimSurfBasis {
  const v_ubasis = r.readInt(2, false, "/tags/PRIM_SurfBasis/fields/0");
  const v_vbasis = r.readInt(2, false, "/tags/PRIM_SurfBasis/fields/1");
  return { tag: "PRIM_SurfBasis", ubasis: v_ubasis, vbasis: v_vbasis };
}

function ePrimSurfBasis(out: ByteSink, t: T.PrimSurfBasis, _s: Settings, _st: State): void {
  out.u32(0x00031000);
  putInt(out, t.ubasis, 2, false, "ubasis");
  putInt(out, t.vbasis, 2, false, "vbasis");
}

function dPrimNurbOrder(r: Reader, _s: Settings, _st: State): T.PrimNurbOrder {
  const v_uorder = r.readInt(2, false, "/tags/PRIM_NURBOrder/fields/0");
  const v_vorder = r.readInt(2, false, "/tags/PRIM_NURBOrder/fields/1");
  return { tag: "PRIM_NURBOrder", uorder: v_uorder, vorder: v_vorder };
}

function ePrimNurbOrder(out: ByteSink, t: T.PrimNurbOrder, _s: Settings, _st: State): void {
  out.u32(0x00031001);
  putInt(out, t.uorder, 2, false, "uorder");
  putInt(out, t.vorder, 2, false, "vorder");
}

function dPrimContours(r: Reader, _s: Settings, _st: State): T.PrimContours {
  const v_ucon = r.readInt(2, false, "/tags/PRIM_Contours/fields/0");
  const v_vcon = r.readInt(2, false, "/tags/PRIM_Contours/fields/1");
  return { tag: "PRIM_Contours", ucon: v_ucon, vcon: v_vcon };
}

function ePrimContours(out: ByteSink, t: T.PrimContours, _s: Settings, _st: State): void {
  out.u32(0x00031002);
  putInt(out, t.ucon, 2, false, "ucon");
  putInt(out, t.vcon, 2, false, "vcon");
}

function dPrimNurbKnots(r: Reader, s: Settings, _st: State): T.PrimNurbKnots {
  const v_unum = r.readInt(2, false, "/tags/PRIM_NURBKnots/fields/0");
  const v_vnum = r.readInt(2, false, "/tags/PRIM_NURBKnots/fields/1");
  r.checkCount(v_unum, 2, "/tags/PRIM_NURBKnots/fields/2", "uknots");
  const v_uknots = s.float.readN(r, v_unum, "/tags/PRIM_NURBKnots/fields/2");
  r.checkCount(v_vnum, 2, "/tags/PRIM_NURBKnots/fields/3", "vknots");
  const v_vknots = s.float.readN(r, v_vnum, "/tags/PRIM_NURBKnots/fields/3");
  return { tag: "PRIM_NURBKnots", uknots: v_uknots, vknots: v_vknots };
}

function ePrimNurbKnots(out: ByteSink, t: T.PrimNurbKnots, s: Settings, _st: State): void {
  out.u32(0x00031003);
  const v_unum = lengthOf(t.uknots, "uknots");
  if (v_unum > 65535) {
    throw new ModelProblem(M.modelTooLong("UWORD")[1], "uknots");
  }
  putInt(out, v_unum, 2, false, "unum");
  const v_vnum = lengthOf(t.vknots, "vknots");
  if (v_vnum > 65535) {
    throw new ModelProblem(M.modelTooLong("UWORD")[1], "vknots");
  }
  putInt(out, v_vnum, 2, false, "vnum");
  s.float.writeN(out, t.uknots, "uknots");
  s.float.writeN(out, t.vknots, "vknots");
}

function dPrimNurbWeights(r: Reader, s: Settings, st: State): T.PrimNurbWeights {
  const c_weights_prim_numpts = st.primNumpts;
  if (c_weights_prim_numpts === null) {
    failWith(M.stateUnknown("count-mismatch", "PRIM_NURBWeights", "prim_numpts"), r.pos, "/tags/PRIM_NURBWeights/fields/0");
  }
  r.checkCount(c_weights_prim_numpts, 2, "/tags/PRIM_NURBWeights/fields/0", "weights");
  const v_weights = s.coorfloat.readN(r, c_weights_prim_numpts, "/tags/PRIM_NURBWeights/fields/0");
  return { tag: "PRIM_NURBWeights", weights: v_weights };
}

function ePrimNurbWeights(out: ByteSink, t: T.PrimNurbWeights, s: Settings, st: State): void {
  out.u32(0x00031004);
  const c_weights_prim_numpts = st.primNumpts;
  if (c_weights_prim_numpts === null) {
    throw new ModelProblem(M.stateUnknown("bad-model", "PRIM_NURBWeights", "prim_numpts")[1], "weights");
  }
  needLen(t.weights, c_weights_prim_numpts, "weights");
  s.coorfloat.writeN(out, t.weights, "weights");
}

function dPrimTextureSpace(r: Reader, s: Settings, _st: State): T.PrimTextureSpace {
  const v_umin = s.float.read(r, "/tags/PRIM_TextureSpace/fields/0");
  const v_vmin = s.float.read(r, "/tags/PRIM_TextureSpace/fields/1");
  const v_umax = s.float.read(r, "/tags/PRIM_TextureSpace/fields/2");
  const v_vmax = s.float.read(r, "/tags/PRIM_TextureSpace/fields/3");
  return { tag: "PRIM_TextureSpace", umin: v_umin, vmin: v_vmin, umax: v_umax, vmax: v_vmax };
}

function ePrimTextureSpace(out: ByteSink, t: T.PrimTextureSpace, s: Settings, _st: State): void {
  out.u32(0x00031005);
  s.float.writeN(out, [t.umin], "umin");
  s.float.writeN(out, [t.vmin], "vmin");
  s.float.writeN(out, [t.umax], "umax");
  s.float.writeN(out, [t.vmax], "vmax");
}

function dPrimRectangularSolid(_r: Reader, _s: Settings, _st: State): T.PrimRectangularSolid {
  return { tag: "PRIM_RectangularSolid" };
}

function ePrimRectangularSolid(out: ByteSink, _t: T.PrimRectangularSolid, _s: Settings, _st: State): void {
  out.u32(0x00032000);
}

function dPrimEllipsoid(_r: Reader, _s: Settings, _st: State): T.PrimEllipsoid {
  return { tag: "PRIM_Ellipsoid" };
}

function ePrimEllipsoid(out: ByteSink, _t: T.PrimEllipsoid, _s: Settings, _st: State): void {
  out.u32(0x00032001);
}

function dPrimPrism(r: Reader, _s: Settings, _st: State): T.PrimPrism {
  const v_hierindex = r.u32("/tags/PRIM_Prism/fields/0");
  return { tag: "PRIM_Prism", hierindex: v_hierindex };
}

function ePrimPrism(out: ByteSink, t: T.PrimPrism, _s: Settings, _st: State): void {
  out.u32(0x00032002);
  putInt(out, t.hierindex, 4, false, "hierindex");
}

function dPrimSurfaceRevolution(r: Reader, s: Settings, _st: State): T.PrimSurfaceRevolution {
  const v_axis = r.readInt(2, false, "/tags/PRIM_SurfaceRevolution/fields/0");
  const v_anglerev = s.float.read(r, "/tags/PRIM_SurfaceRevolution/fields/1");
  return { tag: "PRIM_SurfaceRevolution", axis: v_axis, anglerev: v_anglerev };
}

function ePrimSurfaceRevolution(out: ByteSink, t: T.PrimSurfaceRevolution, s: Settings, _st: State): void {
  out.u32(0x00032003);
  putInt(out, t.axis, 2, false, "axis");
  s.float.writeN(out, [t.anglerev], "anglerev");
}

function dPrimSemiInfiniteSpace(r: Reader, s: Settings, _st: State): T.PrimSemiInfiniteSpace {
  const v_vec1 = s.coorfloat.readN(r, 3, "/tags/PRIM_SemiInfiniteSpace/fields/0");
  const v_vec2 = s.coorfloat.readN(r, 3, "/tags/PRIM_SemiInfiniteSpace/fields/1");
  return { tag: "PRIM_SemiInfiniteSpace", vec1: v_vec1, vec2: v_vec2 };
}

function ePrimSemiInfiniteSpace(out: ByteSink, t: T.PrimSemiInfiniteSpace, s: Settings, _st: State): void {
  out.u32(0x00032004);
  needLen(t.vec1, 3, "vec1");
  s.coorfloat.writeN(out, t.vec1, "vec1");
  needLen(t.vec2, 3, "vec2");
  s.coorfloat.writeN(out, t.vec2, "vec2");
}

function dPrimRiSphere(r: Reader, s: Settings, _st: State): T.PrimRiSphere {
  const v_radius = s.coorfloat.read(r, "/tags/PRIM_RiSphere/fields/0");
  const v_zmin = s.coorfloat.read(r, "/tags/PRIM_RiSphere/fields/1");
  const v_zmax = s.coorfloat.read(r, "/tags/PRIM_RiSphere/fields/2");
  const v_thetamax = s.float.read(r, "/tags/PRIM_RiSphere/fields/3");
  return { tag: "PRIM_RiSphere", radius: v_radius, zmin: v_zmin, zmax: v_zmax, thetamax: v_thetamax };
}

function ePrimRiSphere(out: ByteSink, t: T.PrimRiSphere, s: Settings, _st: State): void {
  out.u32(0x00032005);
  s.coorfloat.writeN(out, [t.radius], "radius");
  s.coorfloat.writeN(out, [t.zmin], "zmin");
  s.coorfloat.writeN(out, [t.zmax], "zmax");
  s.float.writeN(out, [t.thetamax], "thetamax");
}

function dPrimRiCone(r: Reader, s: Settings, _st: State): T.PrimRiCone {
  const v_radius = s.coorfloat.read(r, "/tags/PRIM_RiCone/fields/0");
  const v_height = s.coorfloat.read(r, "/tags/PRIM_RiCone/fields/1");
  const v_thetamax = s.float.read(r, "/tags/PRIM_RiCone/fields/2");
  return { tag: "PRIM_RiCone", radius: v_radius, height: v_height, thetamax: v_thetamax };
}

function ePrimRiCone(out: ByteSink, t: T.PrimRiCone, s: Settings, _st: State): void {
  out.u32(0x00032006);
  s.coorfloat.writeN(out, [t.radius], "radius");
  s.coorfloat.writeN(out, [t.height], "height");
  s.float.writeN(out, [t.thetamax], "thetamax");
}

function dPrimRiDisk(r: Reader, s: Settings, _st: State): T.PrimRiDisk {
  const v_radius = s.coorfloat.read(r, "/tags/PRIM_RiDisk/fields/0");
  const v_height = s.coorfloat.read(r, "/tags/PRIM_RiDisk/fields/1");
  const v_thetamax = s.float.read(r, "/tags/PRIM_RiDisk/fields/2");
  return { tag: "PRIM_RiDisk", radius: v_radius, height: v_height, thetamax: v_thetamax };
}

function ePrimRiDisk(out: ByteSink, t: T.PrimRiDisk, s: Settings, _st: State): void {
  out.u32(0x00032007);
  s.coorfloat.writeN(out, [t.radius], "radius");
  s.coorfloat.writeN(out, [t.height], "height");
  s.float.writeN(out, [t.thetamax], "thetamax");
}

function dPrimRiCylinder(r: Reader, s: Settings, _st: State): T.PrimRiCylinder {
  const v_radius = s.coorfloat.read(r, "/tags/PRIM_RiCylinder/fields/0");
  const v_zmin = s.coorfloat.read(r, "/tags/PRIM_RiCylinder/fields/1");
  const v_zmax = s.coorfloat.read(r, "/tags/PRIM_RiCylinder/fields/2");
  const v_thetamax = s.float.read(r, "/tags/PRIM_RiCylinder/fields/3");
  return { tag: "PRIM_RiCylinder", radius: v_radius, zmin: v_zmin, zmax: v_zmax, thetamax: v_thetamax };
}

function ePrimRiCylinder(out: ByteSink, t: T.PrimRiCylinder, s: Settings, _st: State): void {
  out.u32(0x00032008);
  s.coorfloat.writeN(out, [t.radius], "radius");
  s.coorfloat.writeN(out, [t.zmin], "zmin");
  s.coorfloat.writeN(out, [t.zmax], "zmax");
  s.float.writeN(out, [t.thetamax], "thetamax");
}

function dPrimHyperboloid(r: Reader, s: Settings, _st: State): T.PrimHyperboloid {
  const v_point1 = s.coorfloat.readN(r, 3, "/tags/PRIM_Hyperboloid/fields/0");
  const v_point2 = s.coorfloat.readN(r, 3, "/tags/PRIM_Hyperboloid/fields/1");
  const v_thetamax = s.float.read(r, "/tags/PRIM_Hyperboloid/fields/2");
  return { tag: "PRIM_Hyperboloid", point1: v_point1, point2: v_point2, thetamax: v_thetamax };
}

function ePrimHyperboloid(out: ByteSink, t: T.PrimHyperboloid, s: Settings, _st: State): void {
  out.u32(0x00032009);
  needLen(t.point1, 3, "point1");
  s.coorfloat.writeN(out, t.point1, "point1");
  needLen(t.point2, 3, "point2");
  s.coorfloat.writeN(out, t.point2, "point2");
  s.float.writeN(out, [t.thetamax], "thetamax");
}

function dPrimRiParaboloid(r: Reader, s: Settings, _st: State): T.PrimRiParaboloid {
  const v_radiusmax = s.coorfloat.read(r, "/tags/PRIM_RiParaboloid/fields/0");
  const v_zmin = s.coorfloat.read(r, "/tags/PRIM_RiParaboloid/fields/1");
  const v_zmax = s.coorfloat.read(r, "/tags/PRIM_RiParaboloid/fields/2");
  const v_thetamax = s.float.read(r, "/tags/PRIM_RiParaboloid/fields/3");
  return { tag: "PRIM_RiParaboloid", radiusmax: v_radiusmax, zmin: v_zmin, zmax: v_zmax, thetamax: v_thetamax };
}

function ePrimRiParaboloid(out: ByteSink, t: T.PrimRiParaboloid, s: Settings, _st: State): void {
  out.u32(0x0003200A);
  s.coorfloat.writeN(out, [t.radiusmax], "radiusmax");
  s.coorfloat.writeN(out, [t.zmin], "zmin");
  s.coorfloat.writeN(out, [t.zmax], "zmax");
  s.float.writeN(out, [t.thetamax], "thetamax");
}

function dPrimRiTorus(r: Reader, s: Settings, _st: State): T.PrimRiTorus {
  const v_majorrad = s.coorfloat.read(r, "/tags/PRIM_RiTorus/fields/0");
  const v_minorrad = s.coorfloat.read(r, "/tags/PRIM_RiTorus/fields/1");
  const v_phimin = s.coorfloat.read(r, "/tags/PRIM_RiTorus/fields/2");
  const v_phimax = s.coorfloat.read(r, "/tags/PRIM_RiTorus/fields/3");
  const v_thetamax = s.float.read(r, "/tags/PRIM_RiTorus/fields/4");
  return { tag: "PRIM_RiTorus", majorrad: v_majorrad, minorrad: v_minorrad, phimin: v_phimin, phimax: v_phimax, thetamax: v_thetamax };
}

function ePrimRiTorus(out: ByteSink, t: T.PrimRiTorus, s: Settings, _st: State): void {
  out.u32(0x0003200B);
  s.coorfloat.writeN(out, [t.majorrad], "majorrad");
  s.coorfloat.writeN(out, [t.minorrad], "minorrad");
  s.coorfloat.writeN(out, [t.phimin], "phimin");
  s.coorfloat.writeN(out, [t.phimax], "phimax");
  s.float.writeN(out, [t.thetamax], "thetamax");
}

function dHierType(r: Reader, _s: Settings, _st: State): T.HierType {
  const v_type = r.u32("/tags/HIER_Type/fields/0");
  return { tag: "HIER_Type", type: v_type };
}

function eHierType(out: ByteSink, t: T.HierType, _s: Settings, _st: State): void {
  out.u32(0x00040000);
  putInt(out, t.type, 4, false, "type");
}

function dHierCustomTypeName(r: Reader, _s: Settings, _st: State): T.HierCustomTypeName {
  const v_namelen = r.readInt(2, false, "/tags/HIER_CustomTypeName/fields/0");
  const v_name = r.text(v_namelen, "/tags/HIER_CustomTypeName/fields/1");
  return { tag: "HIER_CustomTypeName", name: v_name };
}

function eHierCustomTypeName(out: ByteSink, t: T.HierCustomTypeName, _s: Settings, _st: State): void {
  out.u32(0x00040001);
  const v_namelen = lengthOf(t.name, "name");
  if (v_namelen > 65535) {
    throw new ModelProblem(M.modelTooLong("UWORD")[1], "name");
  }
  putInt(out, v_namelen, 2, false, "namelen");
  out.bytes(latin1(t.name, "name"));
}

function dHierHierStatus(r: Reader, _s: Settings, _st: State): T.HierHierStatus {
  const v_status = r.u32("/tags/HIER_HierStatus/fields/0");
  return { tag: "HIER_HierStatus", status: v_status };
}

function eHierHierStatus(out: ByteSink, t: T.HierHierStatus, _s: Settings, _st: State): void {
  out.u32(0x00040002);
  putInt(out, t.status, 4, false, "status");
}

function dHierBoundingBox(r: Reader, s: Settings, _st: State): T.HierBoundingBox {
  const v_low = s.float.readN(r, 3, "/tags/HIER_BoundingBox/fields/0");
  const v_high = s.float.readN(r, 3, "/tags/HIER_BoundingBox/fields/1");
  return { tag: "HIER_BoundingBox", low: v_low, high: v_high };
}

function eHierBoundingBox(out: ByteSink, t: T.HierBoundingBox, s: Settings, _st: State): void {
  out.u32(0x00040003);
  needLen(t.low, 3, "low");
  s.float.writeN(out, t.low, "low");
  needLen(t.high, 3, "high");
  s.float.writeN(out, t.high, "high");
}

function dHierLampType(r: Reader, _s: Settings, _st: State): T.HierLampType {
  const v_lamptype = r.readInt(2, false, "/tags/HIER_LampType/fields/0");
  return { tag: "HIER_LampType", lamptype: v_lamptype };
}

function eHierLampType(out: ByteSink, t: T.HierLampType, _s: Settings, _st: State): void {
  out.u32(0x00040004);
  putInt(out, t.lamptype, 2, false, "lamptype");
}

function dHierSize(r: Reader, s: Settings, _st: State): T.HierSize {
  const v_size = s.coorfloat.readN(r, 3, "/tags/HIER_Size/fields/0");
  return { tag: "HIER_Size", size: v_size };
}

function eHierSize(out: ByteSink, t: T.HierSize, s: Settings, _st: State): void {
  out.u32(0x00040005);
  needLen(t.size, 3, "size");
  s.coorfloat.writeN(out, t.size, "size");
}

function dHierShear(r: Reader, s: Settings, _st: State): T.HierShear {
  const v_shear = s.coorfloat.readN(r, 6, "/tags/HIER_Shear/fields/0");
  return { tag: "HIER_Shear", shear: v_shear };
}

function eHierShear(out: ByteSink, t: T.HierShear, s: Settings, _st: State): void {
  out.u32(0x00040006);
  needLen(t.shear, 6, "shear");
  s.coorfloat.writeN(out, t.shear, "shear");
}

function dHierLocalOrigin(r: Reader, s: Settings, _st: State): T.HierLocalOrigin {
  const v_locorig = s.coorfloat.readN(r, 3, "/tags/HIER_LocalOrigin/fields/0");
  return { tag: "HIER_LocalOrigin", locorig: v_locorig };
}

function eHierLocalOrigin(out: ByteSink, t: T.HierLocalOrigin, s: Settings, _st: State): void {
  out.u32(0x00040007);
  needLen(t.locorig, 3, "locorig");
  s.coorfloat.writeN(out, t.locorig, "locorig");
}

function dHierVelocity(r: Reader, s: Settings, _st: State): T.HierVelocity {
  const v_velocity = s.coorfloat.readN(r, 3, "/tags/HIER_Velocity/fields/0");
  return { tag: "HIER_Velocity", velocity: v_velocity };
}

function eHierVelocity(out: ByteSink, t: T.HierVelocity, s: Settings, _st: State): void {
  out.u32(0x00040008);
  needLen(t.velocity, 3, "velocity");
  s.coorfloat.writeN(out, t.velocity, "velocity");
}

function dHierAxes(r: Reader, s: Settings, _st: State): T.HierAxes {
  const v_axes = s.coorfloat.readN(r, 9, "/tags/HIER_Axes/fields/0");
  return { tag: "HIER_Axes", axes: v_axes };
}

function eHierAxes(out: ByteSink, t: T.HierAxes, s: Settings, _st: State): void {
  out.u32(0x00040009);
  needLen(t.axes, 9, "axes");
  s.coorfloat.writeN(out, t.axes, "axes");
}

function dHierYprAngles(r: Reader, s: Settings, _st: State): T.HierYprAngles {
  const v_yprang = s.float.readN(r, 3, "/tags/HIER_YPRAngles/fields/0");
  return { tag: "HIER_YPRAngles", yprang: v_yprang };
}

function eHierYprAngles(out: ByteSink, t: T.HierYprAngles, s: Settings, _st: State): void {
  out.u32(0x0004000A);
  needLen(t.yprang, 3, "yprang");
  s.float.writeN(out, t.yprang, "yprang");
}

function dHierXyzAngles(r: Reader, s: Settings, _st: State): T.HierXyzAngles {
  const v_xyzang = s.float.readN(r, 3, "/tags/HIER_XYZAngles/fields/0");
  return { tag: "HIER_XYZAngles", xyzang: v_xyzang };
}

function eHierXyzAngles(out: ByteSink, t: T.HierXyzAngles, s: Settings, _st: State): void {
  out.u32(0x0004000B);
  needLen(t.xyzang, 3, "xyzang");
  s.float.writeN(out, t.xyzang, "xyzang");
}

function dHierTranslate(r: Reader, s: Settings, _st: State): T.HierTranslate {
  const v_trans = s.coorfloat.readN(r, 3, "/tags/HIER_Translate/fields/0");
  return { tag: "HIER_Translate", trans: v_trans };
}

function eHierTranslate(out: ByteSink, t: T.HierTranslate, s: Settings, _st: State): void {
  out.u32(0x0004000C);
  needLen(t.trans, 3, "trans");
  s.coorfloat.writeN(out, t.trans, "trans");
}

function dHierRelYprAngles(r: Reader, s: Settings, _st: State): T.HierRelYprAngles {
  const v_yprang = s.float.readN(r, 3, "/tags/HIER_RelYPRAngles/fields/0");
  return { tag: "HIER_RelYPRAngles", yprang: v_yprang };
}

function eHierRelYprAngles(out: ByteSink, t: T.HierRelYprAngles, s: Settings, _st: State): void {
  out.u32(0x0004000D);
  needLen(t.yprang, 3, "yprang");
  s.float.writeN(out, t.yprang, "yprang");
}

function dHierRelXyzAngles(r: Reader, s: Settings, _st: State): T.HierRelXyzAngles {
  const v_xyzang = s.float.readN(r, 3, "/tags/HIER_RelXYZAngles/fields/0");
  return { tag: "HIER_RelXYZAngles", xyzang: v_xyzang };
}

function eHierRelXyzAngles(out: ByteSink, t: T.HierRelXyzAngles, s: Settings, _st: State): void {
  out.u32(0x0004000E);
  needLen(t.xyzang, 3, "xyzang");
  s.float.writeN(out, t.xyzang, "xyzang");
}

function dObsvObserverHierarchy(r: Reader, _s: Settings, _st: State): T.ObsvObserverHierarchy {
  const v_index = r.u32("/tags/OBSV_ObserverHierarchy/fields/0");
  return { tag: "OBSV_ObserverHierarchy", index: v_index };
}

function eObsvObserverHierarchy(out: ByteSink, t: T.ObsvObserverHierarchy, _s: Settings, _st: State): void {
  out.u32(0x00050000);
  putInt(out, t.index, 4, false, "index");
}

function dObsvTargetHierarchy(r: Reader, _s: Settings, _st: State): T.ObsvTargetHierarchy {
  const v_index = r.u32("/tags/OBSV_TargetHierarchy/fields/0");
  return { tag: "OBSV_TargetHierarchy", index: v_index };
}

function eObsvTargetHierarchy(out: ByteSink, t: T.ObsvTargetHierarchy, _s: Settings, _st: State): void {
  out.u32(0x00050001);
  putInt(out, t.index, 4, false, "index");
}

function dObsvObserver(r: Reader, s: Settings, _st: State): T.ObsvObserver {
  const v_Observer = s.coorfloat.readN(r, 3, "/tags/OBSV_Observer/fields/0");
  return { tag: "OBSV_Observer", observer: v_Observer };
}

function eObsvObserver(out: ByteSink, t: T.ObsvObserver, s: Settings, _st: State): void {
  out.u32(0x00050002);
  needLen(t.observer, 3, "Observer");
  s.coorfloat.writeN(out, t.observer, "Observer");
}

function dObsvTarget(r: Reader, s: Settings, _st: State): T.ObsvTarget {
  const v_Target = s.coorfloat.readN(r, 3, "/tags/OBSV_Target/fields/0");
  return { tag: "OBSV_Target", target: v_Target };
}

function eObsvTarget(out: ByteSink, t: T.ObsvTarget, s: Settings, _st: State): void {
  out.u32(0x00050003);
  needLen(t.target, 3, "Target");
  s.coorfloat.writeN(out, t.target, "Target");
}

function dObsvDistance(r: Reader, s: Settings, _st: State): T.ObsvDistance {
  const v_Distance = s.coorfloat.readN(r, 3, "/tags/OBSV_Distance/fields/0");
  return { tag: "OBSV_Distance", distance: v_Distance };
}

function eObsvDistance(out: ByteSink, t: T.ObsvDistance, s: Settings, _st: State): void {
  out.u32(0x00050004);
  needLen(t.distance, 3, "Distance");
  s.coorfloat.writeN(out, t.distance, "Distance");
}

function dObsvOrientation(r: Reader, s: Settings, _st: State): T.ObsvOrientation {
  const v_yprang = s.float.readN(r, 3, "/tags/OBSV_Orientation/fields/0");
  return { tag: "OBSV_Orientation", yprang: v_yprang };
}

function eObsvOrientation(out: ByteSink, t: T.ObsvOrientation, s: Settings, _st: State): void {
  out.u32(0x00050005);
  needLen(t.yprang, 3, "yprang");
  s.float.writeN(out, t.yprang, "yprang");
}

function dObsvTilt(r: Reader, s: Settings, _st: State): T.ObsvTilt {
  const v_tilt = s.float.read(r, "/tags/OBSV_Tilt/fields/0");
  return { tag: "OBSV_Tilt", tilt: v_tilt };
}

function eObsvTilt(out: ByteSink, t: T.ObsvTilt, s: Settings, _st: State): void {
  out.u32(0x00050006);
  s.float.writeN(out, [t.tilt], "tilt");
}

function dObsvFieldOfView(r: Reader, s: Settings, _st: State): T.ObsvFieldOfView {
  const v_fieldofview = s.float.read(r, "/tags/OBSV_FieldofView/fields/0");
  return { tag: "OBSV_FieldofView", fieldofview: v_fieldofview };
}

function eObsvFieldOfView(out: ByteSink, t: T.ObsvFieldOfView, s: Settings, _st: State): void {
  out.u32(0x00050007);
  s.float.writeN(out, [t.fieldofview], "fieldofview");
}

function dObsvRecordingMedium(r: Reader, s: Settings, _st: State): T.ObsvRecordingMedium {
  const v_recwidth = s.float.read(r, "/tags/OBSV_RecordingMedium/fields/0");
  const v_recheight = s.float.read(r, "/tags/OBSV_RecordingMedium/fields/1");
  return { tag: "OBSV_RecordingMedium", recwidth: v_recwidth, recheight: v_recheight };
}

function eObsvRecordingMedium(out: ByteSink, t: T.ObsvRecordingMedium, s: Settings, _st: State): void {
  out.u32(0x00050008);
  s.float.writeN(out, [t.recwidth], "recwidth");
  s.float.writeN(out, [t.recheight], "recheight");
}

function dObsvFocalLength(r: Reader, s: Settings, _st: State): T.ObsvFocalLength {
  const v_FocalLength = s.float.read(r, "/tags/OBSV_FocalLength/fields/0");
  return { tag: "OBSV_FocalLength", focalLength: v_FocalLength };
}

function eObsvFocalLength(out: ByteSink, t: T.ObsvFocalLength, s: Settings, _st: State): void {
  out.u32(0x00050009);
  s.float.writeN(out, [t.focalLength], "FocalLength");
}

function dObsvAperture(r: Reader, s: Settings, _st: State): T.ObsvAperture {
  const v_aperture = s.float.read(r, "/tags/OBSV_Aperture/fields/0");
  return { tag: "OBSV_Aperture", aperture: v_aperture };
}

function eObsvAperture(out: ByteSink, t: T.ObsvAperture, s: Settings, _st: State): void {
  out.u32(0x0005000A);
  s.float.writeN(out, [t.aperture], "aperture");
}

function dObsvStopNumber(r: Reader, s: Settings, _st: State): T.ObsvStopNumber {
  const v_stopnum = s.float.read(r, "/tags/OBSV_StopNumber/fields/0");
  return { tag: "OBSV_StopNumber", stopnum: v_stopnum };
}

function eObsvStopNumber(out: ByteSink, t: T.ObsvStopNumber, s: Settings, _st: State): void {
  out.u32(0x0005000B);
  s.float.writeN(out, [t.stopnum], "stopnum");
}

function dObsvShutterSpeed(r: Reader, s: Settings, _st: State): T.ObsvShutterSpeed {
  const v_shutspeed = s.float.read(r, "/tags/OBSV_ShutterSpeed/fields/0");
  return { tag: "OBSV_ShutterSpeed", shutspeed: v_shutspeed };
}

function eObsvShutterSpeed(out: ByteSink, t: T.ObsvShutterSpeed, s: Settings, _st: State): void {
  out.u32(0x0005000C);
  s.float.writeN(out, [t.shutspeed], "shutspeed");
}

function dObsvSeparation(r: Reader, s: Settings, _st: State): T.ObsvSeparation {
  const v_separation = s.float.read(r, "/tags/OBSV_Separation/fields/0");
  return { tag: "OBSV_Separation", separation: v_separation };
}

function eObsvSeparation(out: ByteSink, t: T.ObsvSeparation, s: Settings, _st: State): void {
  out.u32(0x0005000D);
  s.float.writeN(out, [t.separation], "separation");
}

function dDispWindowParms(r: Reader, _s: Settings, _st: State): T.DispWindowParms {
  const v_left = r.readInt(2, true, "/tags/DISP_WindowParms/fields/0");
  const v_top = r.readInt(2, true, "/tags/DISP_WindowParms/fields/1");
  const v_width = r.readInt(2, true, "/tags/DISP_WindowParms/fields/2");
  const v_height = r.readInt(2, true, "/tags/DISP_WindowParms/fields/3");
  return { tag: "DISP_WindowParms", left: v_left, top: v_top, width: v_width, height: v_height };
}

function eDispWindowParms(out: ByteSink, t: T.DispWindowParms, _s: Settings, _st: State): void {
  out.u32(0x00060000);
  putInt(out, t.left, 2, true, "left");
  putInt(out, t.top, 2, true, "top");
  putInt(out, t.width, 2, true, "width");
  putInt(out, t.height, 2, true, "height");
}

function dDispViewStatus(r: Reader, _s: Settings, _st: State): T.DispViewStatus {
  const v_viewstatus = r.u32("/tags/DISP_ViewStatus/fields/0");
  return { tag: "DISP_ViewStatus", viewstatus: v_viewstatus };
}

function eDispViewStatus(out: ByteSink, t: T.DispViewStatus, _s: Settings, _st: State): void {
  out.u32(0x00060001);
  putInt(out, t.viewstatus, 4, false, "viewstatus");
}

function dDispFrameRate(r: Reader, s: Settings, _st: State): T.DispFrameRate {
  const v_framerate = s.float.read(r, "/tags/DISP_FrameRate/fields/0");
  return { tag: "DISP_FrameRate", framerate: v_framerate };
}

function eDispFrameRate(out: ByteSink, t: T.DispFrameRate, s: Settings, _st: State): void {
  out.u32(0x00060002);
  s.float.writeN(out, [t.framerate], "framerate");
}

function dBackGroundTexture(r: Reader, _s: Settings, _st: State): T.BackGroundTexture {
  const v_texindex = r.u32("/tags/BACK_GroundTexture/fields/0");
  return { tag: "BACK_GroundTexture", texindex: v_texindex };
}

function eBackGroundTexture(out: ByteSink, t: T.BackGroundTexture, _s: Settings, _st: State): void {
  out.u32(0x00070000);
  putInt(out, t.texindex, 4, false, "texindex");
}

function dBackSkyTexture(r: Reader, _s: Settings, _st: State): T.BackSkyTexture {
  const v_texindex = r.u32("/tags/BACK_SkyTexture/fields/0");
  return { tag: "BACK_SkyTexture", texindex: v_texindex };
}

function eBackSkyTexture(out: ByteSink, t: T.BackSkyTexture, _s: Settings, _st: State): void {
  out.u32(0x00070001);
  putInt(out, t.texindex, 4, false, "texindex");
}

function dBackEnviroTexture(r: Reader, _s: Settings, _st: State): T.BackEnviroTexture {
  const v_texindex = r.u32("/tags/BACK_EnviroTexture/fields/0");
  return { tag: "BACK_EnviroTexture", texindex: v_texindex };
}

function eBackEnviroTexture(out: ByteSink, t: T.BackEnviroTexture, _s: Settings, _st: State): void {
  out.u32(0x00070002);
  putInt(out, t.texindex, 4, false, "texindex");
}

function dAttrColourSize(r: Reader, _s: Settings, st: State): T.AttrColourSize {
  const v_cols = r.readInt(2, false, "/tags/ATTR_ColourSize/fields/0");
  st.cols = v_cols;
  return { tag: "ATTR_ColourSize", cols: v_cols };
}

function eAttrColourSize(out: ByteSink, t: T.AttrColourSize, _s: Settings, st: State): void {
  out.u32(0x00080000);
  putInt(out, t.cols, 2, false, "cols");
  st.cols = t.cols;
}

function dAttrDiffuse(r: Reader, s: Settings, st: State): T.AttrDiffuse {
  const c_diffuse_cols = st.cols;
  r.checkCount(c_diffuse_cols, 1, "/tags/ATTR_Diffuse/fields/0", "diffuse");
  const v_diffuse = s.attfloat.readN(r, c_diffuse_cols, "/tags/ATTR_Diffuse/fields/0");
  return { tag: "ATTR_Diffuse", diffuse: v_diffuse };
}

function eAttrDiffuse(out: ByteSink, t: T.AttrDiffuse, s: Settings, st: State): void {
  out.u32(0x00080001);
  const c_diffuse_cols = st.cols;
  needLen(t.diffuse, c_diffuse_cols, "diffuse");
  s.attfloat.writeN(out, t.diffuse, "diffuse");
}

function dAttrReflect(r: Reader, s: Settings, st: State): T.AttrReflect {
  const c_reflect_cols = st.cols;
  r.checkCount(c_reflect_cols, 1, "/tags/ATTR_Reflect/fields/0", "reflect");
  const v_reflect = s.attfloat.readN(r, c_reflect_cols, "/tags/ATTR_Reflect/fields/0");
  return { tag: "ATTR_Reflect", reflect: v_reflect };
}

function eAttrReflect(out: ByteSink, t: T.AttrReflect, s: Settings, st: State): void {
  out.u32(0x00080002);
  const c_reflect_cols = st.cols;
  needLen(t.reflect, c_reflect_cols, "reflect");
  s.attfloat.writeN(out, t.reflect, "reflect");
}

function dAttrTransmit(r: Reader, s: Settings, st: State): T.AttrTransmit {
  const c_transmit_cols = st.cols;
  r.checkCount(c_transmit_cols, 1, "/tags/ATTR_Transmit/fields/0", "transmit");
  const v_transmit = s.attfloat.readN(r, c_transmit_cols, "/tags/ATTR_Transmit/fields/0");
  return { tag: "ATTR_Transmit", transmit: v_transmit };
}

function eAttrTransmit(out: ByteSink, t: T.AttrTransmit, s: Settings, st: State): void {
  out.u32(0x00080003);
  const c_transmit_cols = st.cols;
  needLen(t.transmit, c_transmit_cols, "transmit");
  s.attfloat.writeN(out, t.transmit, "transmit");
}

function dAttrAmbient(r: Reader, s: Settings, st: State): T.AttrAmbient {
  const c_ambient_cols = st.cols;
  r.checkCount(c_ambient_cols, 1, "/tags/ATTR_Ambient/fields/0", "ambient");
  const v_ambient = s.attfloat.readN(r, c_ambient_cols, "/tags/ATTR_Ambient/fields/0");
  return { tag: "ATTR_Ambient", ambient: v_ambient };
}

function eAttrAmbient(out: ByteSink, t: T.AttrAmbient, s: Settings, st: State): void {
  out.u32(0x00080004);
  const c_ambient_cols = st.cols;
  needLen(t.ambient, c_ambient_cols, "ambient");
  s.attfloat.writeN(out, t.ambient, "ambient");
}

function dAttrIllumin(r: Reader, s: Settings, st: State): T.AttrIllumin {
  const c_illumin_cols = st.cols;
  r.checkCount(c_illumin_cols, 1, "/tags/ATTR_Illumin/fields/0", "illumin");
  const v_illumin = s.attfloat.readN(r, c_illumin_cols, "/tags/ATTR_Illumin/fields/0");
  return { tag: "ATTR_Illumin", illumin: v_illumin };
}

function eAttrIllumin(out: ByteSink, t: T.AttrIllumin, s: Settings, st: State): void {
  out.u32(0x00080005);
  const c_illumin_cols = st.cols;
  needLen(t.illumin, c_illumin_cols, "illumin");
  s.attfloat.writeN(out, t.illumin, "illumin");
}

function dAttrOpacity(r: Reader, s: Settings, _st: State): T.AttrOpacity {
  const v_opacity = s.attfloat.read(r, "/tags/ATTR_Opacity/fields/0");
  return { tag: "ATTR_Opacity", opacity: v_opacity };
}

function eAttrOpacity(out: ByteSink, t: T.AttrOpacity, s: Settings, _st: State): void {
  out.u32(0x00080006);
  s.attfloat.writeN(out, [t.opacity], "opacity");
}

function dAttrIndexRefract(r: Reader, s: Settings, st: State): T.AttrIndexRefract {
  const c_indexref_cols = st.cols;
  r.checkCount(c_indexref_cols, 2, "/tags/ATTR_IndexRefract/fields/0", "indexref");
  const v_indexref = s.float.readN(r, c_indexref_cols, "/tags/ATTR_IndexRefract/fields/0");
  return { tag: "ATTR_IndexRefract", indexref: v_indexref };
}

function eAttrIndexRefract(out: ByteSink, t: T.AttrIndexRefract, s: Settings, st: State): void {
  out.u32(0x00080007);
  const c_indexref_cols = st.cols;
  needLen(t.indexref, c_indexref_cols, "indexref");
  s.float.writeN(out, t.indexref, "indexref");
}

function dAttrSpecHighLight(r: Reader, s: Settings, _st: State): T.AttrSpecHighLight {
  const v_specularpercent = s.attfloat.read(r, "/tags/ATTR_SpecHighLight/fields/0");
  const v_roughness = s.attfloat.read(r, "/tags/ATTR_SpecHighLight/fields/1");
  return { tag: "ATTR_SpecHighLight", specularpercent: v_specularpercent, roughness: v_roughness };
}

function eAttrSpecHighLight(out: ByteSink, t: T.AttrSpecHighLight, s: Settings, _st: State): void {
  out.u32(0x00081000);
  s.attfloat.writeN(out, [t.specularpercent], "specularpercent");
  s.attfloat.writeN(out, [t.roughness], "roughness");
}

function dAttrPhongHighLight(r: Reader, s: Settings, _st: State): T.AttrPhongHighLight {
  const v_phongpercent = s.attfloat.read(r, "/tags/ATTR_PhongHighLight/fields/0");
  const v_phongsize = s.attfloat.read(r, "/tags/ATTR_PhongHighLight/fields/1");
  return { tag: "ATTR_PhongHighLight", phongpercent: v_phongpercent, phongsize: v_phongsize };
}

function eAttrPhongHighLight(out: ByteSink, t: T.AttrPhongHighLight, s: Settings, _st: State): void {
  out.u32(0x00081001);
  s.attfloat.writeN(out, [t.phongpercent], "phongpercent");
  s.attfloat.writeN(out, [t.phongsize], "phongsize");
}

function dAttrHighlightColour(r: Reader, s: Settings, st: State): T.AttrHighlightColour {
  const c_highlight_cols = st.cols;
  r.checkCount(c_highlight_cols, 1, "/tags/ATTR_HighlightColour/fields/0", "highlight");
  const v_highlight = s.attfloat.readN(r, c_highlight_cols, "/tags/ATTR_HighlightColour/fields/0");
  return { tag: "ATTR_HighlightColour", highlight: v_highlight };
}

function eAttrHighlightColour(out: ByteSink, t: T.AttrHighlightColour, s: Settings, st: State): void {
  out.u32(0x00081002);
  const c_highlight_cols = st.cols;
  needLen(t.highlight, c_highlight_cols, "highlight");
  s.attfloat.writeN(out, t.highlight, "highlight");
}

function dAttrLightIntensity(r: Reader, s: Settings, _st: State): T.AttrLightIntensity {
  const v_intensity = s.attfloat.read(r, "/tags/ATTR_LightIntensity/fields/0");
  return { tag: "ATTR_LightIntensity", intensity: v_intensity };
}

function eAttrLightIntensity(out: ByteSink, t: T.AttrLightIntensity, s: Settings, _st: State): void {
  out.u32(0x00082000);
  s.attfloat.writeN(out, [t.intensity], "intensity");
}

function dAttrLightDirection(r: Reader, s: Settings, _st: State): T.AttrLightDirection {
  const v_dir = s.coorfloat.readN(r, 3, "/tags/ATTR_LightDirection/fields/0");
  return { tag: "ATTR_LightDirection", dir: v_dir };
}

function eAttrLightDirection(out: ByteSink, t: T.AttrLightDirection, s: Settings, _st: State): void {
  out.u32(0x00082001);
  needLen(t.dir, 3, "dir");
  s.coorfloat.writeN(out, t.dir, "dir");
}

function dAttrConeLight(r: Reader, s: Settings, _st: State): T.AttrConeLight {
  const v_coneangle = s.float.read(r, "/tags/ATTR_ConeLight/fields/0");
  const v_conedeltaangle = s.float.read(r, "/tags/ATTR_ConeLight/fields/1");
  const v_beamdistrib = s.float.read(r, "/tags/ATTR_ConeLight/fields/2");
  return { tag: "ATTR_ConeLight", coneangle: v_coneangle, conedeltaangle: v_conedeltaangle, beamdistrib: v_beamdistrib };
}

function eAttrConeLight(out: ByteSink, t: T.AttrConeLight, s: Settings, _st: State): void {
  out.u32(0x00082002);
  s.float.writeN(out, [t.coneangle], "coneangle");
  s.float.writeN(out, [t.conedeltaangle], "conedeltaangle");
  s.float.writeN(out, [t.beamdistrib], "beamdistrib");
}

function dAttrAreaLight(r: Reader, _s: Settings, _st: State): T.AttrAreaLight {
  const v_width = r.readInt(2, false, "/tags/ATTR_AreaLight/fields/0");
  const v_height = r.readInt(2, false, "/tags/ATTR_AreaLight/fields/1");
  return { tag: "ATTR_AreaLight", width: v_width, height: v_height };
}

function eAttrAreaLight(out: ByteSink, t: T.AttrAreaLight, _s: Settings, _st: State): void {
  out.u32(0x00082003);
  putInt(out, t.width, 2, false, "width");
  putInt(out, t.height, 2, false, "height");
}

function dAttrFog(r: Reader, s: Settings, st: State): T.AttrFog {
  const c_col_cols = st.cols;
  r.checkCount(c_col_cols, 1, "/tags/ATTR_Fog/fields/0", "col");
  const v_col = s.attfloat.readN(r, c_col_cols, "/tags/ATTR_Fog/fields/0");
  const v_mindist = s.float.read(r, "/tags/ATTR_Fog/fields/1");
  return { tag: "ATTR_Fog", col: v_col, mindist: v_mindist };
}

function eAttrFog(out: ByteSink, t: T.AttrFog, s: Settings, st: State): void {
  out.u32(0x0008301F);
  const c_col_cols = st.cols;
  needLen(t.col, c_col_cols, "col");
  s.attfloat.writeN(out, t.col, "col");
  s.float.writeN(out, [t.mindist], "mindist");
}

function dAttrDepthCue(r: Reader, s: Settings, st: State): T.AttrDepthCue {
  const c_col_cols = st.cols;
  r.checkCount(c_col_cols, 1, "/tags/ATTR_DepthCue/fields/0", "col");
  const v_col = s.attfloat.readN(r, c_col_cols, "/tags/ATTR_DepthCue/fields/0");
  const v_mindist = s.float.read(r, "/tags/ATTR_DepthCue/fields/1");
  const v_maxdist = s.float.read(r, "/tags/ATTR_DepthCue/fields/2");
  return { tag: "ATTR_DepthCue", col: v_col, mindist: v_mindist, maxdist: v_maxdist };
}

function eAttrDepthCue(out: ByteSink, t: T.AttrDepthCue, s: Settings, st: State): void {
  out.u32(0x00083020);
  const c_col_cols = st.cols;
  needLen(t.col, c_col_cols, "col");
  s.attfloat.writeN(out, t.col, "col");
  s.float.writeN(out, [t.mindist], "mindist");
  s.float.writeN(out, [t.maxdist], "maxdist");
}

function dAttrEnvironIllumin(r: Reader, s: Settings, st: State): T.AttrEnvironIllumin {
  const c_illum_cols = st.cols;
  r.checkCount(c_illum_cols, 1, "/tags/ATTR_EnvironIllumin/fields/0", "illum");
  const v_illum = s.attfloat.readN(r, c_illum_cols, "/tags/ATTR_EnvironIllumin/fields/0");
  return { tag: "ATTR_EnvironIllumin", illum: v_illum };
}

function eAttrEnvironIllumin(out: ByteSink, t: T.AttrEnvironIllumin, s: Settings, st: State): void {
  out.u32(0x00083021);
  const c_illum_cols = st.cols;
  needLen(t.illum, c_illum_cols, "illum");
  s.attfloat.writeN(out, t.illum, "illum");
}

function dAttrEnvIndexRefract(r: Reader, s: Settings, _st: State): T.AttrEnvIndexRefract {
  const v_index = s.float.read(r, "/tags/ATTR_EnvIndexRefract/fields/0");
  return { tag: "ATTR_EnvIndexRefract", index: v_index };
}

function eAttrEnvIndexRefract(out: ByteSink, t: T.AttrEnvIndexRefract, s: Settings, _st: State): void {
  out.u32(0x00083022);
  s.float.writeN(out, [t.index], "index");
}

function dTxtrDefault(r: Reader, _s: Settings, _st: State): T.TxtrDefault {
  const v_attindex = r.u32("/tags/TXTR_Default/fields/0");
  return { tag: "TXTR_Default", attindex: v_attindex };
}

function eTxtrDefault(out: ByteSink, t: T.TxtrDefault, _s: Settings, _st: State): void {
  out.u32(0x00090000);
  putInt(out, t.attindex, 4, false, "attindex");
}

function dTxtrRenderType(r: Reader, _s: Settings, _st: State): T.TxtrRenderType {
  const v_rendertype = r.u32("/tags/TXTR_RenderType/fields/0");
  return { tag: "TXTR_RenderType", rendertype: v_rendertype };
}

function eTxtrRenderType(out: ByteSink, t: T.TxtrRenderType, _s: Settings, _st: State): void {
  out.u32(0x00090001);
  putInt(out, t.rendertype, 4, false, "rendertype");
}

function dTxtrSpace(r: Reader, _s: Settings, st: State): T.TxtrSpace {
  const v_size = r.readInt(2, false, "/tags/TXTR_Space/fields/0");
  st.size = v_size;
  return { tag: "TXTR_Space", size: v_size };
}

function eTxtrSpace(out: ByteSink, t: T.TxtrSpace, _s: Settings, st: State): void {
  out.u32(0x00090002);
  putInt(out, t.size, 2, false, "size");
  st.size = t.size;
}

function dTxtrBoundingBox(r: Reader, s: Settings, st: State): T.TxtrBoundingBox {
  const c_low_size = st.size;
  r.checkCount(c_low_size, 2, "/tags/TXTR_BoundingBox/fields/0", "low");
  const v_low = s.coorfloat.readN(r, c_low_size, "/tags/TXTR_BoundingBox/fields/0");
  const c_high_size = st.size;
  r.checkCount(c_high_size, 2, "/tags/TXTR_BoundingBox/fields/1", "high");
  const v_high = s.coorfloat.readN(r, c_high_size, "/tags/TXTR_BoundingBox/fields/1");
  return { tag: "TXTR_BoundingBox", low: v_low, high: v_high };
}

function eTxtrBoundingBox(out: ByteSink, t: T.TxtrBoundingBox, s: Settings, st: State): void {
  out.u32(0x00090003);
  const c_low_size = st.size;
  needLen(t.low, c_low_size, "low");
  s.coorfloat.writeN(out, t.low, "low");
  const c_high_size = st.size;
  needLen(t.high, c_high_size, "high");
  s.coorfloat.writeN(out, t.high, "high");
}

function dTxtrCenter(r: Reader, s: Settings, st: State): T.TxtrCenter {
  const c_cen_size = st.size;
  r.checkCount(c_cen_size, 2, "/tags/TXTR_Center/fields/0", "cen");
  const v_cen = s.coorfloat.readN(r, c_cen_size, "/tags/TXTR_Center/fields/0");
  return { tag: "TXTR_Center", cen: v_cen };
}

function eTxtrCenter(out: ByteSink, t: T.TxtrCenter, s: Settings, st: State): void {
  out.u32(0x00090004);
  const c_cen_size = st.size;
  needLen(t.cen, c_cen_size, "cen");
  s.coorfloat.writeN(out, t.cen, "cen");
}

function dTxtrBitMap(r: Reader, _s: Settings, _st: State): T.TxtrBitMap {
  const v_namelen = r.readInt(2, false, "/tags/TXTR_BitMap/fields/0");
  const v_name = r.text(v_namelen, "/tags/TXTR_BitMap/fields/1");
  const v_channel = r.readInt(2, false, "/tags/TXTR_BitMap/fields/2");
  return { tag: "TXTR_BitMap", name: v_name, channel: v_channel };
}

function eTxtrBitMap(out: ByteSink, t: T.TxtrBitMap, _s: Settings, _st: State): void {
  out.u32(0x00090005);
  const v_namelen = lengthOf(t.name, "name");
  if (v_namelen > 65535) {
    throw new ModelProblem(M.modelTooLong("UWORD")[1], "name");
  }
  putInt(out, v_namelen, 2, false, "namelen");
  out.bytes(latin1(t.name, "name"));
  putInt(out, t.channel, 2, false, "channel");
}

function dTxtrChecker(r: Reader, s: Settings, st: State): T.TxtrChecker {
  const c_scale_size = st.size;
  r.checkCount(c_scale_size, 2, "/tags/TXTR_Checker/fields/0", "scale");
  const v_scale = s.coorfloat.readN(r, c_scale_size, "/tags/TXTR_Checker/fields/0");
  const v_att = r.ints(4, false, 2, "/tags/TXTR_Checker/fields/1");
  return { tag: "TXTR_Checker", scale: v_scale, att: v_att };
}

function eTxtrChecker(out: ByteSink, t: T.TxtrChecker, s: Settings, st: State): void {
  out.u32(0x00091000);
  const c_scale_size = st.size;
  needLen(t.scale, c_scale_size, "scale");
  s.coorfloat.writeN(out, t.scale, "scale");
  needLen(t.att, 2, "att");
  putInts(out, t.att, 4, false, "att");
}

function dTxtrGradient(r: Reader, _s: Settings, st: State): T.TxtrGradient {
  const c_att_size = st.size;
  r.checkCount(c_att_size * 2, 4, "/tags/TXTR_Gradient/fields/0", "att");
  const v_att = r.ints(4, false, c_att_size * 2, "/tags/TXTR_Gradient/fields/0");
  return { tag: "TXTR_Gradient", att: v_att };
}

function eTxtrGradient(out: ByteSink, t: T.TxtrGradient, _s: Settings, st: State): void {
  out.u32(0x00091001);
  const c_att_size = st.size;
  needLen(t.att, c_att_size * 2, "att");
  putInts(out, t.att, 4, false, "att");
}

function dTxtrBrick(r: Reader, s: Settings, st: State): T.TxtrBrick {
  const v_mortscale = s.coorfloat.read(r, "/tags/TXTR_Brick/fields/0");
  const c_scale_size = st.size;
  r.checkCount(c_scale_size, 2, "/tags/TXTR_Brick/fields/1", "scale");
  const v_scale = s.coorfloat.readN(r, c_scale_size, "/tags/TXTR_Brick/fields/1");
  const v_attindex = r.ints(4, false, 2, "/tags/TXTR_Brick/fields/2");
  return { tag: "TXTR_Brick", mortscale: v_mortscale, scale: v_scale, attindex: v_attindex };
}

function eTxtrBrick(out: ByteSink, t: T.TxtrBrick, s: Settings, st: State): void {
  out.u32(0x00091002);
  s.coorfloat.writeN(out, [t.mortscale], "mortscale");
  const c_scale_size = st.size;
  needLen(t.scale, c_scale_size, "scale");
  s.coorfloat.writeN(out, t.scale, "scale");
  needLen(t.attindex, 2, "attindex");
  putInts(out, t.attindex, 4, false, "attindex");
}

function dTxtrWood(r: Reader, s: Settings, _st: State): T.TxtrWood {
  const v_ringscale = s.float.read(r, "/tags/TXTR_Wood/fields/0");
  const v_lightcolour = r.u32("/tags/TXTR_Wood/fields/1");
  const v_darkcolour = r.u32("/tags/TXTR_Wood/fields/2");
  return { tag: "TXTR_Wood", ringscale: v_ringscale, lightcolour: v_lightcolour, darkcolour: v_darkcolour };
}

function eTxtrWood(out: ByteSink, t: T.TxtrWood, s: Settings, _st: State): void {
  out.u32(0x00091003);
  s.float.writeN(out, [t.ringscale], "ringscale");
  putInt(out, t.lightcolour, 4, false, "lightcolour");
  putInt(out, t.darkcolour, 4, false, "darkcolour");
}

function dTxtrWave(r: Reader, s: Settings, _st: State): T.TxtrWave {
  const v_displacement = r.readInt(2, true, "/tags/TXTR_Wave/fields/0");
  const v_phase = s.float.read(r, "/tags/TXTR_Wave/fields/1");
  const v_amplitude = s.float.read(r, "/tags/TXTR_Wave/fields/2");
  const v_wavelength = s.float.read(r, "/tags/TXTR_Wave/fields/3");
  const v_damping = s.float.read(r, "/tags/TXTR_Wave/fields/4");
  return { tag: "TXTR_Wave", displacement: v_displacement, phase: v_phase, amplitude: v_amplitude, wavelength: v_wavelength, damping: v_damping };
}

function eTxtrWave(out: ByteSink, t: T.TxtrWave, s: Settings, _st: State): void {
  out.u32(0x00092000);
  putInt(out, t.displacement, 2, true, "displacement");
  s.float.writeN(out, [t.phase], "phase");
  s.float.writeN(out, [t.amplitude], "amplitude");
  s.float.writeN(out, [t.wavelength], "wavelength");
  s.float.writeN(out, [t.damping], "damping");
}

function dTxtrBumpMap(r: Reader, s: Settings, _st: State): T.TxtrBumpMap {
  const v_minheight = s.float.read(r, "/tags/TXTR_BumpMap/fields/0");
  const v_maxheight = s.float.read(r, "/tags/TXTR_BumpMap/fields/1");
  return { tag: "TXTR_BumpMap", minheight: v_minheight, maxheight: v_maxheight };
}

function eTxtrBumpMap(out: ByteSink, t: T.TxtrBumpMap, s: Settings, _st: State): void {
  out.u32(0x00092001);
  s.float.writeN(out, [t.minheight], "minheight");
  s.float.writeN(out, [t.maxheight], "maxheight");
}

const TAG_DECODERS = new Map<number, (r: Reader, s: Settings, st: State) => T.Tag>([
  [0x00000000, dOb3dName],
  [0x00000001, dOb3dParent],
  [0x00000002, dOb3dClone],
  [0x00000003, dOb3dRelSurf],
  [0x00000004, dOb3dTimeStamp],
  [0x00000005, dOb3dCycle],
  [0x00000006, dOb3dInterpolation],
  [0x00000007, dOb3dTexture],
  [0x00000008, dOb3dScript],
  [0x00010000, dVertPosition],
  [0x00010001, dVertVelocity],
  [0x00020000, dSplnBasis],
  [0x00020001, dSplnNurbOrder],
  [0x00020002, dSplnTrimSurf],
  [0x00020003, dSplnNurbKnots],
  [0x00020004, dSplnNurbWeights],
  [0x00030000, dPrimPoints],
  [0x00030001, dPrimPolySmoothing],
  [0x00031000, dPrimSurfBasis],
  [0x00031001, dPrimNurbOrder],
  [0x00031002, dPrimContours],
  [0x00031003, dPrimNurbKnots],
  [0x00031004, dPrimNurbWeights],
  [0x00031005, dPrimTextureSpace],
  [0x00032000, dPrimRectangularSolid],
  [0x00032001, dPrimEllipsoid],
  [0x00032002, dPrimPrism],
  [0x00032003, dPrimSurfaceRevolution],
  [0x00032004, dPrimSemiInfiniteSpace],
  [0x00032005, dPrimRiSphere],
  [0x00032006, dPrimRiCone],
  [0x00032007, dPrimRiDisk],
  [0x00032008, dPrimRiCylinder],
  [0x00032009, dPrimHyperboloid],
  [0x0003200A, dPrimRiParaboloid],
  [0x0003200B, dPrimRiTorus],
  [0x00040000, dHierType],
  [0x00040001, dHierCustomTypeName],
  [0x00040002, dHierHierStatus],
  [0x00040003, dHierBoundingBox],
  [0x00040004, dHierLampType],
  [0x00040005, dHierSize],
  [0x00040006, dHierShear],
  [0x00040007, dHierLocalOrigin],
  [0x00040008, dHierVelocity],
  [0x00040009, dHierAxes],
  [0x0004000A, dHierYprAngles],
  [0x0004000B, dHierXyzAngles],
  [0x0004000C, dHierTranslate],
  [0x0004000D, dHierRelYprAngles],
  [0x0004000E, dHierRelXyzAngles],
  [0x00050000, dObsvObserverHierarchy],
  [0x00050001, dObsvTargetHierarchy],
  [0x00050002, dObsvObserver],
  [0x00050003, dObsvTarget],
  [0x00050004, dObsvDistance],
  [0x00050005, dObsvOrientation],
  [0x00050006, dObsvTilt],
  [0x00050007, dObsvFieldOfView],
  [0x00050008, dObsvRecordingMedium],
  [0x00050009, dObsvFocalLength],
  [0x0005000A, dObsvAperture],
  [0x0005000B, dObsvStopNumber],
  [0x0005000C, dObsvShutterSpeed],
  [0x0005000D, dObsvSeparation],
  [0x00060000, dDispWindowParms],
  [0x00060001, dDispViewStatus],
  [0x00060002, dDispFrameRate],
  [0x00070000, dBackGroundTexture],
  [0x00070001, dBackSkyTexture],
  [0x00070002, dBackEnviroTexture],
  [0x00080000, dAttrColourSize],
  [0x00080001, dAttrDiffuse],
  [0x00080002, dAttrReflect],
  [0x00080003, dAttrTransmit],
  [0x00080004, dAttrAmbient],
  [0x00080005, dAttrIllumin],
  [0x00080006, dAttrOpacity],
  [0x00080007, dAttrIndexRefract],
  [0x00081000, dAttrSpecHighLight],
  [0x00081001, dAttrPhongHighLight],
  [0x00081002, dAttrHighlightColour],
  [0x00082000, dAttrLightIntensity],
  [0x00082001, dAttrLightDirection],
  [0x00082002, dAttrConeLight],
  [0x00082003, dAttrAreaLight],
  [0x0008301F, dAttrFog],
  [0x00083020, dAttrDepthCue],
  [0x00083021, dAttrEnvironIllumin],
  [0x00083022, dAttrEnvIndexRefract],
  [0x00090000, dTxtrDefault],
  [0x00090001, dTxtrRenderType],
  [0x00090002, dTxtrSpace],
  [0x00090003, dTxtrBoundingBox],
  [0x00090004, dTxtrCenter],
  [0x00090005, dTxtrBitMap],
  [0x00091000, dTxtrChecker],
  [0x00091001, dTxtrGradient],
  [0x00091002, dTxtrBrick],
  [0x00091003, dTxtrWood],
  [0x00092000, dTxtrWave],
  [0x00092001, dTxtrBumpMap],
]);

function encodeTag(out: ByteSink, t: T.Tag, s: Settings, st: State): void {
  switch (t.tag) {
    case "OB3D_Name":
      eOb3dName(out, t, s, st);
      return;
    case "OB3D_Parent":
      eOb3dParent(out, t, s, st);
      return;
    case "OB3D_Clone":
      eOb3dClone(out, t, s, st);
      return;
    case "OB3D_RelSurf":
      eOb3dRelSurf(out, t, s, st);
      return;
    case "OB3D_TimeStamp":
      eOb3dTimeStamp(out, t, s, st);
      return;
    case "OB3D_Cycle":
      eOb3dCycle(out, t, s, st);
      return;
    case "OB3D_Interpolation":
      eOb3dInterpolation(out, t, s, st);
      return;
    case "OB3D_Texture":
      eOb3dTexture(out, t, s, st);
      return;
    case "OB3D_Script":
      eOb3dScript(out, t, s, st);
      return;
    case "VERT_Position":
      eVertPosition(out, t, s, st);
      return;
    case "VERT_Velocity":
      eVertVelocity(out, t, s, st);
      return;
    case "SPLN_Basis":
      eSplnBasis(out, t, s, st);
      return;
    case "SPLN_NURB_Order":
      eSplnNurbOrder(out, t, s, st);
      return;
    case "SPLN_TrimSurf":
      eSplnTrimSurf(out, t, s, st);
      return;
    case "SPLN_NURBKnots":
      eSplnNurbKnots(out, t, s, st);
      return;
    case "SPLN_NURBWeights":
      eSplnNurbWeights(out, t, s, st);
      return;
    case "PRIM_Points":
      ePrimPoints(out, t, s, st);
      return;
    case "PRIM_PolySmoothing":
      ePrimPolySmoothing(out, t, s, st);
      return;
    case "PRIM_SurfBasis":
      ePrimSurfBasis(out, t, s, st);
      return;
    case "PRIM_NURBOrder":
      ePrimNurbOrder(out, t, s, st);
      return;
    case "PRIM_Contours":
      ePrimContours(out, t, s, st);
      return;
    case "PRIM_NURBKnots":
      ePrimNurbKnots(out, t, s, st);
      return;
    case "PRIM_NURBWeights":
      ePrimNurbWeights(out, t, s, st);
      return;
    case "PRIM_TextureSpace":
      ePrimTextureSpace(out, t, s, st);
      return;
    case "PRIM_RectangularSolid":
      ePrimRectangularSolid(out, t, s, st);
      return;
    case "PRIM_Ellipsoid":
      ePrimEllipsoid(out, t, s, st);
      return;
    case "PRIM_Prism":
      ePrimPrism(out, t, s, st);
      return;
    case "PRIM_SurfaceRevolution":
      ePrimSurfaceRevolution(out, t, s, st);
      return;
    case "PRIM_SemiInfiniteSpace":
      ePrimSemiInfiniteSpace(out, t, s, st);
      return;
    case "PRIM_RiSphere":
      ePrimRiSphere(out, t, s, st);
      return;
    case "PRIM_RiCone":
      ePrimRiCone(out, t, s, st);
      return;
    case "PRIM_RiDisk":
      ePrimRiDisk(out, t, s, st);
      return;
    case "PRIM_RiCylinder":
      ePrimRiCylinder(out, t, s, st);
      return;
    case "PRIM_Hyperboloid":
      ePrimHyperboloid(out, t, s, st);
      return;
    case "PRIM_RiParaboloid":
      ePrimRiParaboloid(out, t, s, st);
      return;
    case "PRIM_RiTorus":
      ePrimRiTorus(out, t, s, st);
      return;
    case "HIER_Type":
      eHierType(out, t, s, st);
      return;
    case "HIER_CustomTypeName":
      eHierCustomTypeName(out, t, s, st);
      return;
    case "HIER_HierStatus":
      eHierHierStatus(out, t, s, st);
      return;
    case "HIER_BoundingBox":
      eHierBoundingBox(out, t, s, st);
      return;
    case "HIER_LampType":
      eHierLampType(out, t, s, st);
      return;
    case "HIER_Size":
      eHierSize(out, t, s, st);
      return;
    case "HIER_Shear":
      eHierShear(out, t, s, st);
      return;
    case "HIER_LocalOrigin":
      eHierLocalOrigin(out, t, s, st);
      return;
    case "HIER_Velocity":
      eHierVelocity(out, t, s, st);
      return;
    case "HIER_Axes":
      eHierAxes(out, t, s, st);
      return;
    case "HIER_YPRAngles":
      eHierYprAngles(out, t, s, st);
      return;
    case "HIER_XYZAngles":
      eHierXyzAngles(out, t, s, st);
      return;
    case "HIER_Translate":
      eHierTranslate(out, t, s, st);
      return;
    case "HIER_RelYPRAngles":
      eHierRelYprAngles(out, t, s, st);
      return;
    case "HIER_RelXYZAngles":
      eHierRelXyzAngles(out, t, s, st);
      return;
    case "OBSV_ObserverHierarchy":
      eObsvObserverHierarchy(out, t, s, st);
      return;
    case "OBSV_TargetHierarchy":
      eObsvTargetHierarchy(out, t, s, st);
      return;
    case "OBSV_Observer":
      eObsvObserver(out, t, s, st);
      return;
    case "OBSV_Target":
      eObsvTarget(out, t, s, st);
      return;
    case "OBSV_Distance":
      eObsvDistance(out, t, s, st);
      return;
    case "OBSV_Orientation":
      eObsvOrientation(out, t, s, st);
      return;
    case "OBSV_Tilt":
      eObsvTilt(out, t, s, st);
      return;
    case "OBSV_FieldofView":
      eObsvFieldOfView(out, t, s, st);
      return;
    case "OBSV_RecordingMedium":
      eObsvRecordingMedium(out, t, s, st);
      return;
    case "OBSV_FocalLength":
      eObsvFocalLength(out, t, s, st);
      return;
    case "OBSV_Aperture":
      eObsvAperture(out, t, s, st);
      return;
    case "OBSV_StopNumber":
      eObsvStopNumber(out, t, s, st);
      return;
    case "OBSV_ShutterSpeed":
      eObsvShutterSpeed(out, t, s, st);
      return;
    case "OBSV_Separation":
      eObsvSeparation(out, t, s, st);
      return;
    case "DISP_WindowParms":
      eDispWindowParms(out, t, s, st);
      return;
    case "DISP_ViewStatus":
      eDispViewStatus(out, t, s, st);
      return;
    case "DISP_FrameRate":
      eDispFrameRate(out, t, s, st);
      return;
    case "BACK_GroundTexture":
      eBackGroundTexture(out, t, s, st);
      return;
    case "BACK_SkyTexture":
      eBackSkyTexture(out, t, s, st);
      return;
    case "BACK_EnviroTexture":
      eBackEnviroTexture(out, t, s, st);
      return;
    case "ATTR_ColourSize":
      eAttrColourSize(out, t, s, st);
      return;
    case "ATTR_Diffuse":
      eAttrDiffuse(out, t, s, st);
      return;
    case "ATTR_Reflect":
      eAttrReflect(out, t, s, st);
      return;
    case "ATTR_Transmit":
      eAttrTransmit(out, t, s, st);
      return;
    case "ATTR_Ambient":
      eAttrAmbient(out, t, s, st);
      return;
    case "ATTR_Illumin":
      eAttrIllumin(out, t, s, st);
      return;
    case "ATTR_Opacity":
      eAttrOpacity(out, t, s, st);
      return;
    case "ATTR_IndexRefract":
      eAttrIndexRefract(out, t, s, st);
      return;
    case "ATTR_SpecHighLight":
      eAttrSpecHighLight(out, t, s, st);
      return;
    case "ATTR_PhongHighLight":
      eAttrPhongHighLight(out, t, s, st);
      return;
    case "ATTR_HighlightColour":
      eAttrHighlightColour(out, t, s, st);
      return;
    case "ATTR_LightIntensity":
      eAttrLightIntensity(out, t, s, st);
      return;
    case "ATTR_LightDirection":
      eAttrLightDirection(out, t, s, st);
      return;
    case "ATTR_ConeLight":
      eAttrConeLight(out, t, s, st);
      return;
    case "ATTR_AreaLight":
      eAttrAreaLight(out, t, s, st);
      return;
    case "ATTR_Fog":
      eAttrFog(out, t, s, st);
      return;
    case "ATTR_DepthCue":
      eAttrDepthCue(out, t, s, st);
      return;
    case "ATTR_EnvironIllumin":
      eAttrEnvironIllumin(out, t, s, st);
      return;
    case "ATTR_EnvIndexRefract":
      eAttrEnvIndexRefract(out, t, s, st);
      return;
    case "TXTR_Default":
      eTxtrDefault(out, t, s, st);
      return;
    case "TXTR_RenderType":
      eTxtrRenderType(out, t, s, st);
      return;
    case "TXTR_Space":
      eTxtrSpace(out, t, s, st);
      return;
    case "TXTR_BoundingBox":
      eTxtrBoundingBox(out, t, s, st);
      return;
    case "TXTR_Center":
      eTxtrCenter(out, t, s, st);
      return;
    case "TXTR_BitMap":
      eTxtrBitMap(out, t, s, st);
      return;
    case "TXTR_Checker":
      eTxtrChecker(out, t, s, st);
      return;
    case "TXTR_Gradient":
      eTxtrGradient(out, t, s, st);
      return;
    case "TXTR_Brick":
      eTxtrBrick(out, t, s, st);
      return;
    case "TXTR_Wood":
      eTxtrWood(out, t, s, st);
      return;
    case "TXTR_Wave":
      eTxtrWave(out, t, s, st);
      return;
    case "TXTR_BumpMap":
      eTxtrBumpMap(out, t, s, st);
      return;
    default:
      throw new ModelProblem(`${JSON.stringify((t as { tag?: unknown }).tag)} is not a tag of the schema`);
  }
}

/** A tag list: its count (of the width the schema gives this field), then the tags. */
function dTags(r: Reader, s: Settings, st: State, i: number, path: string, countSize: number): T.Tag[] {
  const n = r.readInt(countSize, false, path);
  r.checkCount(n, 4, path, "numtags");
  const tags = new Array<T.Tag>(n);
  for (let k = 0; k < n; k++) {
    const pos = r.pos;
    const value = r.u32(path);
    const dec = TAG_DECODERS.get(value);
    if (dec === undefined) failWith(M.tagUnknown(value, i), pos, path);
    tags[k] = dec(r, s, st);
  }
  return tags;
}

function eTags(out: ByteSink, tags: T.Tag[], s: Settings, st: State, countSize: number): void {
  if (!Array.isArray(tags)) throw new ModelProblem("tags must be a list", "tags");
  putInt(out, tags.length, countSize, false, "tags");
  tags.forEach((t, j) => {
    try {
      encodeTag(out, t, s, st);
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/tags/${j}`) : p;
    }
  });
}

// ---------------------------------------------------------------- chunks


function dPref(r: Reader, _s: Settings): T.PrefChunk {
  const o_preflines = r.pos;
  const v_preflines = r.readInt(2, false, "/chunks/PREF/record/0");
  const v_prefsize = r.u32("/chunks/PREF/record/1");
  const v_Prefs = r.text(v_prefsize, "/chunks/PREF/record/2");
  checkLines(v_Prefs, v_preflines, o_preflines, "/chunks/PREF/record/0");
  end(r, "/chunks/PREF");
  return { id: "PREF", prefs: v_Prefs };
}

function ePref(out: ByteSink, c: T.PrefChunk, _s: Settings): void {
  const v_preflines = lineCount(c.prefs, "Prefs");
  if (v_preflines > 65535) {
    throw new ModelProblem(M.modelTooManyLines()[1], "Prefs");
  }
  putInt(out, v_preflines, 2, false, "preflines");
  const v_prefsize = lengthOf(c.prefs, "Prefs");
  if (v_prefsize > 4294967295) {
    throw new ModelProblem(M.modelTooLong("ULONG")[1], "Prefs");
  }
  putInt(out, v_prefsize, 4, false, "prefsize");
  out.bytes(latin1(c.prefs, "Prefs"));
}

function drMacr(r: Reader, _s: Settings, _i: number): T.MacrRecord {
  const v_namelen = r.readInt(2, false, "/chunks/MACR/record/0");
  const v_name = r.text(v_namelen, "/chunks/MACR/record/1");
  const v_macsize = r.u32("/chunks/MACR/record/2");
  const o_maclines = r.pos;
  const v_maclines = r.readInt(2, false, "/chunks/MACR/record/3");
  const v_Macro = r.text(v_macsize, "/chunks/MACR/record/4");
  checkLines(v_Macro, v_maclines, o_maclines, "/chunks/MACR/record/3");
  return { name: v_name, macro: v_Macro };
}

function dMacr(r: Reader, s: Settings): T.MacrChunk {
  const count = r.readInt(4, false, "/chunks/MACR/count");
  r.checkCount(count, 8, "/chunks/MACR", "NumMacros");
  const records = new Array<T.MacrRecord>(count);
  for (let i = 0; i < count; i++) records[i] = drMacr(r, s, i);
  end(r, "/chunks/MACR");
  return { id: "MACR", records };
}

function erMacr(out: ByteSink, t: T.MacrRecord, _s: Settings): void {
  if (typeof t !== "object" || t === null) throw new ModelProblem("a MacrRecord is needed");
  const v_namelen = lengthOf(t.name, "name");
  if (v_namelen > 65535) {
    throw new ModelProblem(M.modelTooLong("UWORD")[1], "name");
  }
  putInt(out, v_namelen, 2, false, "namelen");
  out.bytes(latin1(t.name, "name"));
  const v_macsize = lengthOf(t.macro, "Macro");
  if (v_macsize > 4294967295) {
    throw new ModelProblem(M.modelTooLong("ULONG")[1], "Macro");
  }
  putInt(out, v_macsize, 4, false, "macsize");
  const v_maclines = lineCount(t.macro, "Macro");
  if (v_maclines > 65535) {
    throw new ModelProblem(M.modelTooManyLines()[1], "Macro");
  }
  putInt(out, v_maclines, 2, false, "maclines");
  out.bytes(latin1(t.macro, "Macro"));
}

function eMacr(out: ByteSink, c: T.MacrChunk, s: Settings): void {
  if (!Array.isArray(c.records)) throw new ModelProblem("records must be a list", "records");
  putInt(out, c.records.length, 4, false, "records");
  c.records.forEach((t, i) => {
    try {
      erMacr(out, t, s);
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
}

function drSbas(r: Reader, s: Settings, _i: number): T.SbasRecord {
  const v_basisnum = r.readInt(2, false, "/chunks/SBAS/record/0");
  const v_step = r.readInt(2, false, "/chunks/SBAS/record/1");
  const v_Basis = s.coorfloat.readN(r, 16, "/chunks/SBAS/record/2");
  return { basisnum: v_basisnum, step: v_step, basis: v_Basis };
}

function dSbas(r: Reader, s: Settings): T.SbasChunk {
  const count = r.readInt(4, false, "/chunks/SBAS/count");
  r.checkCount(count, 36, "/chunks/SBAS", "NumSBASes");
  const records = new Array<T.SbasRecord>(count);
  for (let i = 0; i < count; i++) records[i] = drSbas(r, s, i);
  end(r, "/chunks/SBAS");
  return { id: "SBAS", records };
}

function erSbas(out: ByteSink, t: T.SbasRecord, s: Settings): void {
  if (typeof t !== "object" || t === null) throw new ModelProblem("a SbasRecord is needed");
  putInt(out, t.basisnum, 2, false, "basisnum");
  putInt(out, t.step, 2, false, "step");
  needLen(t.basis, 16, "Basis");
  s.coorfloat.writeN(out, t.basis, "Basis");
}

function eSbas(out: ByteSink, c: T.SbasChunk, s: Settings): void {
  if (!Array.isArray(c.records)) throw new ModelProblem("records must be a list", "records");
  putInt(out, c.records.length, 4, false, "records");
  c.records.forEach((t, i) => {
    try {
      erSbas(out, t, s);
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
}

function drTrgb(r: Reader, s: Settings, _i: number): T.TrgbRecord {
  const v_NumColours = r.readInt(2, false, "/chunks/TRGB/record/0");
  r.checkCount(v_NumColours * 3, 2, "/chunks/TRGB/record/1", "ToRGB");
  const v_ToRGB = s.float.readN(r, v_NumColours * 3, "/chunks/TRGB/record/1");
  return { toRgb: v_ToRGB };
}

function dTrgb(r: Reader, s: Settings): T.TrgbChunk {
  const count = r.readInt(4, false, "/chunks/TRGB/count");
  r.checkCount(count, 2, "/chunks/TRGB", "NumTRGBs");
  const records = new Array<T.TrgbRecord>(count);
  for (let i = 0; i < count; i++) records[i] = drTrgb(r, s, i);
  end(r, "/chunks/TRGB");
  return { id: "TRGB", records };
}

function erTrgb(out: ByteSink, t: T.TrgbRecord, s: Settings): void {
  if (typeof t !== "object" || t === null) throw new ModelProblem("a TrgbRecord is needed");
  const v_NumColours = lengthOf(t.toRgb, "ToRGB") / 3;
  if (!Number.isInteger(v_NumColours)) {
    throw new ModelProblem(M.modelMultiple(3)[1], "ToRGB");
  }
  if (v_NumColours > 65535) {
    throw new ModelProblem(M.modelTooLong("UWORD")[1], "ToRGB");
  }
  putInt(out, v_NumColours, 2, false, "NumColours");
  s.float.writeN(out, t.toRgb, "ToRGB");
}

function eTrgb(out: ByteSink, c: T.TrgbChunk, s: Settings): void {
  if (!Array.isArray(c.records)) throw new ModelProblem("records must be a list", "records");
  putInt(out, c.records.length, 4, false, "records");
  c.records.forEach((t, i) => {
    try {
      erTrgb(out, t, s);
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
}

function drVert(r: Reader, s: Settings, i: number): T.VertRecord {
  const st = new State();
  const v_tags = dTags(r, s, st, i, "/chunks/VERT/record/0", 4);
  return { tags: v_tags };
}

function dVert(r: Reader, s: Settings): T.VertChunk {
  const count = r.readInt(4, false, "/chunks/VERT/count");
  r.checkCount(count, 4, "/chunks/VERT", "NumVERTs");
  const records = new Array<T.VertRecord>(count);
  for (let i = 0; i < count; i++) records[i] = drVert(r, s, i);
  end(r, "/chunks/VERT");
  return { id: "VERT", records };
}

function erVert(out: ByteSink, t: T.VertRecord, s: Settings): void {
  const st = new State();
  if (typeof t !== "object" || t === null) throw new ModelProblem("a VertRecord is needed");
  eTags(out, t.tags, s, st, 4);
}

function eVert(out: ByteSink, c: T.VertChunk, s: Settings): void {
  if (!Array.isArray(c.records)) throw new ModelProblem("records must be a list", "records");
  putInt(out, c.records.length, 4, false, "records");
  c.records.forEach((t, i) => {
    try {
      erVert(out, t, s);
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
}

function drEdge(r: Reader, s: Settings, i: number): T.EdgeRecord {
  const st = new State();
  const v_points = r.ints(4, false, 2, "/chunks/EDGE/record/0");
  const v_tags = dTags(r, s, st, i, "/chunks/EDGE/record/1", 4);
  return { points: v_points, tags: v_tags };
}

function dEdge(r: Reader, s: Settings): T.EdgeChunk {
  const count = r.readInt(4, false, "/chunks/EDGE/count");
  r.checkCount(count, 12, "/chunks/EDGE", "NumEDGEs");
  const records = new Array<T.EdgeRecord>(count);
  for (let i = 0; i < count; i++) records[i] = drEdge(r, s, i);
  end(r, "/chunks/EDGE");
  return { id: "EDGE", records };
}

function erEdge(out: ByteSink, t: T.EdgeRecord, s: Settings): void {
  const st = new State();
  if (typeof t !== "object" || t === null) throw new ModelProblem("a EdgeRecord is needed");
  needLen(t.points, 2, "points");
  putInts(out, t.points, 4, false, "points");
  eTags(out, t.tags, s, st, 4);
}

function eEdge(out: ByteSink, c: T.EdgeChunk, s: Settings): void {
  if (!Array.isArray(c.records)) throw new ModelProblem("records must be a list", "records");
  putInt(out, c.records.length, 4, false, "records");
  c.records.forEach((t, i) => {
    try {
      erEdge(out, t, s);
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
}

function drSpln(r: Reader, s: Settings, i: number): T.SplnRecord {
  const st = new State();
  const v_numpts = r.u32("/chunks/SPLN/record/0");
  st.splnNumpts = v_numpts;
  r.checkCount(v_numpts, 4, "/chunks/SPLN/record/1", "points");
  const v_points = r.ints(4, false, v_numpts, "/chunks/SPLN/record/1");
  const v_tags = dTags(r, s, st, i, "/chunks/SPLN/record/2", 4);
  return { points: v_points, tags: v_tags };
}

function dSpln(r: Reader, s: Settings): T.SplnChunk {
  const count = r.readInt(4, false, "/chunks/SPLN/count");
  r.checkCount(count, 8, "/chunks/SPLN", "NumSPLNs");
  const records = new Array<T.SplnRecord>(count);
  for (let i = 0; i < count; i++) records[i] = drSpln(r, s, i);
  end(r, "/chunks/SPLN");
  return { id: "SPLN", records };
}

function erSpln(out: ByteSink, t: T.SplnRecord, s: Settings): void {
  const st = new State();
  if (typeof t !== "object" || t === null) throw new ModelProblem("a SplnRecord is needed");
  const v_numpts = lengthOf(t.points, "points");
  if (v_numpts > 4294967295) {
    throw new ModelProblem(M.modelTooLong("ULONG")[1], "points");
  }
  putInt(out, v_numpts, 4, false, "numpts");
  st.splnNumpts = v_numpts;
  putInts(out, t.points, 4, false, "points");
  eTags(out, t.tags, s, st, 4);
}

function eSpln(out: ByteSink, c: T.SplnChunk, s: Settings): void {
  if (!Array.isArray(c.records)) throw new ModelProblem("records must be a list", "records");
  putInt(out, c.records.length, 4, false, "records");
  c.records.forEach((t, i) => {
    try {
      erSpln(out, t, s);
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
}

function drPrim(r: Reader, s: Settings, i: number): T.PrimRecord {
  const st = new State();
  const v_tags = dTags(r, s, st, i, "/chunks/PRIM/record/0", 4);
  return { tags: v_tags };
}

function dPrim(r: Reader, s: Settings): T.PrimChunk {
  const count = r.readInt(4, false, "/chunks/PRIM/count");
  r.checkCount(count, 4, "/chunks/PRIM", "NumPRIMs");
  const records = new Array<T.PrimRecord>(count);
  for (let i = 0; i < count; i++) records[i] = drPrim(r, s, i);
  end(r, "/chunks/PRIM");
  return { id: "PRIM", records };
}

function erPrim(out: ByteSink, t: T.PrimRecord, s: Settings): void {
  const st = new State();
  if (typeof t !== "object" || t === null) throw new ModelProblem("a PrimRecord is needed");
  eTags(out, t.tags, s, st, 4);
}

function ePrim(out: ByteSink, c: T.PrimChunk, s: Settings): void {
  if (!Array.isArray(c.records)) throw new ModelProblem("records must be a list", "records");
  putInt(out, c.records.length, 4, false, "records");
  c.records.forEach((t, i) => {
    try {
      erPrim(out, t, s);
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
}

function drHier(r: Reader, s: Settings, i: number): T.HierRecord {
  const st = new State();
  const v_tags = dTags(r, s, st, i, "/chunks/HIER/record/0", 4);
  return { tags: v_tags };
}

function dHier(r: Reader, s: Settings): T.HierChunk {
  const count = r.readInt(4, false, "/chunks/HIER/count");
  r.checkCount(count, 4, "/chunks/HIER", "NumHiers");
  const records = new Array<T.HierRecord>(count);
  for (let i = 0; i < count; i++) records[i] = drHier(r, s, i);
  end(r, "/chunks/HIER");
  return { id: "HIER", records };
}

function erHier(out: ByteSink, t: T.HierRecord, s: Settings): void {
  const st = new State();
  if (typeof t !== "object" || t === null) throw new ModelProblem("a HierRecord is needed");
  eTags(out, t.tags, s, st, 4);
}

function eHier(out: ByteSink, c: T.HierChunk, s: Settings): void {
  if (!Array.isArray(c.records)) throw new ModelProblem("records must be a list", "records");
  putInt(out, c.records.length, 4, false, "records");
  c.records.forEach((t, i) => {
    try {
      erHier(out, t, s);
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
}

function drAttr(r: Reader, s: Settings, i: number): T.AttrRecord {
  const st = new State();
  const v_tags = dTags(r, s, st, i, "/chunks/ATTR/record/0", 4);
  return { tags: v_tags };
}

function dAttr(r: Reader, s: Settings): T.AttrChunk {
  const count = r.readInt(4, false, "/chunks/ATTR/count");
  r.checkCount(count, 4, "/chunks/ATTR", "NumATTRs");
  const records = new Array<T.AttrRecord>(count);
  for (let i = 0; i < count; i++) records[i] = drAttr(r, s, i);
  end(r, "/chunks/ATTR");
  return { id: "ATTR", records };
}

function erAttr(out: ByteSink, t: T.AttrRecord, s: Settings): void {
  const st = new State();
  if (typeof t !== "object" || t === null) throw new ModelProblem("a AttrRecord is needed");
  eTags(out, t.tags, s, st, 4);
}

function eAttr(out: ByteSink, c: T.AttrChunk, s: Settings): void {
  if (!Array.isArray(c.records)) throw new ModelProblem("records must be a list", "records");
  putInt(out, c.records.length, 4, false, "records");
  c.records.forEach((t, i) => {
    try {
      erAttr(out, t, s);
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
}

function drTxtr(r: Reader, s: Settings, i: number): T.TxtrRecord {
  const st = new State();
  const v_namelen = r.readInt(2, false, "/chunks/TXTR/record/0");
  const v_name = r.text(v_namelen, "/chunks/TXTR/record/1");
  const v_tags = dTags(r, s, st, i, "/chunks/TXTR/record/2", 4);
  return { name: v_name, tags: v_tags };
}

function dTxtr(r: Reader, s: Settings): T.TxtrChunk {
  const count = r.readInt(4, false, "/chunks/TXTR/count");
  r.checkCount(count, 6, "/chunks/TXTR", "NumTXTRs");
  const records = new Array<T.TxtrRecord>(count);
  for (let i = 0; i < count; i++) records[i] = drTxtr(r, s, i);
  end(r, "/chunks/TXTR");
  return { id: "TXTR", records };
}

function erTxtr(out: ByteSink, t: T.TxtrRecord, s: Settings): void {
  const st = new State();
  if (typeof t !== "object" || t === null) throw new ModelProblem("a TxtrRecord is needed");
  const v_namelen = lengthOf(t.name, "name");
  if (v_namelen > 65535) {
    throw new ModelProblem(M.modelTooLong("UWORD")[1], "name");
  }
  putInt(out, v_namelen, 2, false, "namelen");
  out.bytes(latin1(t.name, "name"));
  eTags(out, t.tags, s, st, 4);
}

function eTxtr(out: ByteSink, c: T.TxtrChunk, s: Settings): void {
  if (!Array.isArray(c.records)) throw new ModelProblem("records must be a list", "records");
  putInt(out, c.records.length, 4, false, "records");
  c.records.forEach((t, i) => {
    try {
      erTxtr(out, t, s);
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
}

function dBack(r: Reader, s: Settings): T.BackChunk {
  const st = new State();
  const i = 0;
  const v_tags = dTags(r, s, st, i, "/chunks/BACK/record/0", 4);
  end(r, "/chunks/BACK");
  return { id: "BACK", tags: v_tags };
}

function eBack(out: ByteSink, c: T.BackChunk, s: Settings): void {
  const st = new State();
  eTags(out, c.tags, s, st, 4);
}

function drObsv(r: Reader, s: Settings, i: number): T.ObsvRecord {
  const st = new State();
  const v_tags = dTags(r, s, st, i, "/chunks/OBSV/record/0", 4);
  return { tags: v_tags };
}

function dObsv(r: Reader, s: Settings): T.ObsvChunk {
  const count = r.readInt(4, false, "/chunks/OBSV/count");
  r.checkCount(count, 4, "/chunks/OBSV", "NumOBSVs");
  const records = new Array<T.ObsvRecord>(count);
  for (let i = 0; i < count; i++) records[i] = drObsv(r, s, i);
  end(r, "/chunks/OBSV");
  return { id: "OBSV", records };
}

function erObsv(out: ByteSink, t: T.ObsvRecord, s: Settings): void {
  const st = new State();
  if (typeof t !== "object" || t === null) throw new ModelProblem("a ObsvRecord is needed");
  eTags(out, t.tags, s, st, 4);
}

function eObsv(out: ByteSink, c: T.ObsvChunk, s: Settings): void {
  if (!Array.isArray(c.records)) throw new ModelProblem("records must be a list", "records");
  putInt(out, c.records.length, 4, false, "records");
  c.records.forEach((t, i) => {
    try {
      erObsv(out, t, s);
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
}

function drDisp(r: Reader, s: Settings, i: number): T.DispRecord {
  const st = new State();
  const v_tags = dTags(r, s, st, i, "/chunks/DISP/record/0", 4);
  return { tags: v_tags };
}

function dDisp(r: Reader, s: Settings): T.DispChunk {
  const count = r.readInt(4, false, "/chunks/DISP/count");
  r.checkCount(count, 4, "/chunks/DISP", "NumDisps");
  const records = new Array<T.DispRecord>(count);
  for (let i = 0; i < count; i++) records[i] = drDisp(r, s, i);
  end(r, "/chunks/DISP");
  return { id: "DISP", records };
}

function erDisp(out: ByteSink, t: T.DispRecord, s: Settings): void {
  const st = new State();
  if (typeof t !== "object" || t === null) throw new ModelProblem("a DispRecord is needed");
  eTags(out, t.tags, s, st, 4);
}

function eDisp(out: ByteSink, c: T.DispChunk, s: Settings): void {
  if (!Array.isArray(c.records)) throw new ModelProblem("records must be a list", "records");
  putInt(out, c.records.length, 4, false, "records");
  c.records.forEach((t, i) => {
    try {
      erDisp(out, t, s);
    } catch (p) {
      throw p instanceof ModelProblem ? p.within(`/records/${i}`) : p;
    }
  });
}

/** A chunk's decoder by its ID (the 32-bit big-endian value of its four bytes). */
const CHUNK_DECODERS = new Map<number, (r: Reader, s: Settings) => T.Chunk>([
  [0x50524546, dPref],
  [0x4D414352, dMacr],
  [0x53424153, dSbas],
  [0x54524742, dTrgb],
  [0x56455254, dVert],
  [0x45444745, dEdge],
  [0x53504C4E, dSpln],
  [0x5052494D, dPrim],
  [0x48494552, dHier],
  [0x41545452, dAttr],
  [0x54585452, dTxtr],
  [0x4241434B, dBack],
  [0x4F425356, dObsv],
  [0x44495350, dDisp],
]);

/** A record of any chunk of records. */
export type AnyRecord = T.MacrRecord | T.SbasRecord | T.TrgbRecord | T.VertRecord | T.EdgeRecord | T.SplnRecord | T.PrimRecord | T.HierRecord | T.AttrRecord | T.TxtrRecord | T.ObsvRecord | T.DispRecord;

/** Chunks of records: what streaming reads one record at a time. */
const RECORD_DECODERS = new Map<number, RecordDecoder<Settings, AnyRecord>>([
  [0x4D414352, { countSize: 4, minSize: 8, countName: "NumMacros", decode: drMacr }],
  [0x53424153, { countSize: 4, minSize: 36, countName: "NumSBASes", decode: drSbas }],
  [0x54524742, { countSize: 4, minSize: 2, countName: "NumTRGBs", decode: drTrgb }],
  [0x56455254, { countSize: 4, minSize: 4, countName: "NumVERTs", decode: drVert }],
  [0x45444745, { countSize: 4, minSize: 12, countName: "NumEDGEs", decode: drEdge }],
  [0x53504C4E, { countSize: 4, minSize: 8, countName: "NumSPLNs", decode: drSpln }],
  [0x5052494D, { countSize: 4, minSize: 4, countName: "NumPRIMs", decode: drPrim }],
  [0x48494552, { countSize: 4, minSize: 4, countName: "NumHiers", decode: drHier }],
  [0x41545452, { countSize: 4, minSize: 4, countName: "NumATTRs", decode: drAttr }],
  [0x54585452, { countSize: 4, minSize: 6, countName: "NumTXTRs", decode: drTxtr }],
  [0x4F425356, { countSize: 4, minSize: 4, countName: "NumOBSVs", decode: drObsv }],
  [0x44495350, { countSize: 4, minSize: 4, countName: "NumDisps", decode: drDisp }],
]);

/** Chunks of records by ID: their count width and record encoder, for the streaming writer. */
const RECORD_ENCODERS = new Map<string, RecordEncoder<Settings>>([
  ["MACR", { countSize: 4, encode: erMacr }],
  ["SBAS", { countSize: 4, encode: erSbas }],
  ["TRGB", { countSize: 4, encode: erTrgb }],
  ["VERT", { countSize: 4, encode: erVert }],
  ["EDGE", { countSize: 4, encode: erEdge }],
  ["SPLN", { countSize: 4, encode: erSpln }],
  ["PRIM", { countSize: 4, encode: erPrim }],
  ["HIER", { countSize: 4, encode: erHier }],
  ["ATTR", { countSize: 4, encode: erAttr }],
  ["TXTR", { countSize: 4, encode: erTxtr }],
  ["OBSV", { countSize: 4, encode: erObsv }],
  ["DISP", { countSize: 4, encode: erDisp }],
]);

const CHUNK_IDS: ReadonlySet<string> = new Set(["PREF", "MACR", "SBAS", "TRGB", "VERT", "EDGE", "SPLN", "PRIM", "HIER", "ATTR", "TXTR", "BACK", "OBSV", "DISP"]);

function encodeKnownChunk(out: ByteSink, chunk: T.Chunk, s: Settings): void {
  switch (chunk.id) {
    case "PREF":
      ePref(out, chunk as T.PrefChunk, s);
      return;
    case "MACR":
      eMacr(out, chunk as T.MacrChunk, s);
      return;
    case "SBAS":
      eSbas(out, chunk as T.SbasChunk, s);
      return;
    case "TRGB":
      eTrgb(out, chunk as T.TrgbChunk, s);
      return;
    case "VERT":
      eVert(out, chunk as T.VertChunk, s);
      return;
    case "EDGE":
      eEdge(out, chunk as T.EdgeChunk, s);
      return;
    case "SPLN":
      eSpln(out, chunk as T.SplnChunk, s);
      return;
    case "PRIM":
      ePrim(out, chunk as T.PrimChunk, s);
      return;
    case "HIER":
      eHier(out, chunk as T.HierChunk, s);
      return;
    case "ATTR":
      eAttr(out, chunk as T.AttrChunk, s);
      return;
    case "TXTR":
      eTxtr(out, chunk as T.TxtrChunk, s);
      return;
    case "BACK":
      eBack(out, chunk as T.BackChunk, s);
      return;
    case "OBSV":
      eObsv(out, chunk as T.ObsvChunk, s);
      return;
    case "DISP":
      eDisp(out, chunk as T.DispChunk, s);
      return;
  }
}

// ---------------------------------------------------------------- files

/** R27 step 3: the PREF chunk and the float settings it makes (R4, R6). */
function readPref(input: Input, body: number, size: number): [Settings, T.Chunk] {
  const decoded = dPref(new Reader(input.at(body, size), body, body + size, null, body), DEFAULT_SETTINGS);
  try {
    return [new Settings(prefSettings(decoded.prefs), body + 6), decoded];
  } catch (exc) {
    if (exc instanceof PrefValueError) throw new Ob3dError("bad-pref", exc.offset, exc.message, "/pref");
    throw exc;
  }
}

/** Decoding options: `strict: false` keeps a chunk whose content cannot be read verbatim. */
export interface DecodeOptions {
  strict?: boolean;
}

/**
 * Decode a FORM OB3D file.
 *
 * Strict decoding throws the first problem as an `Ob3dError`.  With
 * `strict: false` a chunk whose content cannot be read (an unknown tag, R17,
 * or any other content error) is kept verbatim as a RawChunk and named in
 * `Document.warnings`; framing and PREF errors stay fatal.
 */
export function decode(data: Uint8Array, options: DecodeOptions = {}): T.Document {
  return decodeFile(TABLES, data, options.strict ?? true);
}

/** What the file walks of the runtime (container.ts) need of this schema. */
const TABLES: DecodeTables<Settings, T.Chunk, AnyRecord> = {
  container: CONTAINER,
  defaultSettings: DEFAULT_SETTINGS,
  readPref,
  chunkDecoders: CHUNK_DECODERS,
  recordDecoders: RECORD_DECODERS,
  raw: (id, raw) => ({ id, raw }),
};

// ---------------------------------------------------------------- streaming decode

/** A chunk met while streaming: its place, ID and size; `value` is the whole
 * chunk for chunks without records (PREF, unknown ones), and null for chunks
 * of records, whose `records` StreamRecords follow. */
export type StreamChunk = Chunk0<Settings, T.Chunk>;

/** One record of the chunk `chunkIndex`, decoded on its own. */
export type StreamRecord = Record0<AnyRecord>;

export type { StreamInput };

/**
 * Decode a file one record at a time, in memory independent of its size when
 * it is read through a Source.  Checks and errors are those of strict
 * `decode`, met in the same order; records already yielded stay valid.
 */
export function stream(file: StreamInput): Generator<StreamChunk | StreamRecord> {
  return streamFile(TABLES, file);
}

/**
 * Stream a file that arrives in pieces: a ReadableStream (a fetch body, a
 * Blob's stream()) or any async iterable of Uint8Array.  Its items and errors
 * are those of `stream` and strict `decode`: R27 checks the FORM's size against
 * the whole input and walks every chunk header before the first chunk's
 * content, so no item is known good before the last piece has arrived, and
 * the pieces are gathered first.  For memory independent of the file's size,
 * give `stream` a Source that can read at any offset instead.
 */
export async function* streamFrom(
  input: ReadableStream<Uint8Array> | AsyncIterable<Uint8Array>,
): AsyncGenerator<StreamChunk | StreamRecord> {
  yield* stream(await gather(input));
}

// ---------------------------------------------------------------- encoding

function prefOf(chunk: T.PrefChunk, index: number): Settings {
  const text: unknown = chunk.prefs;
  try {
    return new Settings(prefSettings(typeof text === "string" ? text : ""));
  } catch (exc) {
    if (exc instanceof PrefValueError) failModel(`/chunks/${index}/Prefs`, exc.message);
    throw exc;
  }
}

function isPref(chunk: T.Chunk): chunk is T.PrefChunk {
  return chunk.id === "PREF" && !("raw" in chunk);
}

/** Append one framed chunk (header, body, pad) to out. */
function putChunk(out: ByteSink, chunk: T.Chunk, settings: Settings, index: number): void {
  const start = out.len;
  if (typeof chunk !== "object" || chunk === null) failModel(`/chunks/${index}`, `${typeof chunk} is not a chunk`);
  if ("raw" in chunk) {
    let ident: Uint8Array;
    try {
      ident = latin1(chunk.id, "id");
      if (ident.length !== 4) throw new ModelProblem(M.jsonChunkId()[1], "id");
      if (!(chunk.raw instanceof Uint8Array)) throw new ModelProblem("raw data must be a Uint8Array", "raw");
    } catch (p) {
      if (p instanceof ModelProblem) failModel(`/chunks/${index}${p.path}`, p.message);
      throw p;
    }
    out.bytes(ident);
    out.u32(0);
    out.bytes(chunk.raw);
  } else {
    if (!CHUNK_IDS.has(chunk.id)) failModel(`/chunks/${index}`, `${JSON.stringify(String(chunk.id))} is not a chunk`);
    out.bytes(latin1(chunk.id));
    out.u32(0);
    try {
      encodeKnownChunk(out, chunk, settings);
    } catch (p) {
      if (p instanceof ModelProblem) {
        out.truncate(start);
        failModel(`/chunks/${index}${p.path}`, p.message);
      }
      throw p;
    }
  }
  const size = out.len - start - 8;
  if (size > 0xffffffff) {
    out.truncate(start);
    failModel(`/chunks/${index}`, M.chunkTooBig()[1]);
  }
  out.dv.setUint32(start + 4, size);
  if (size & 1) out.u8(0);
}

/**
 * Encode a document; counts, sizes and pads come from the data (R13, R24).
 *
 * A model that would not decode back to itself throws a bad-model Ob3dError
 * with the path of the offending value (`/chunks/3/records/0/tags/1/diffuse`).
 */
export function encode(doc: T.Document): Uint8Array {
  if (typeof doc !== "object" || doc === null || !Array.isArray(doc.chunks)) failModel("/", "a Document is needed");
  let settings = DEFAULT_SETTINGS;
  let seenPref = -1;
  doc.chunks.forEach((chunk, index) => {
    if (typeof chunk === "object" && chunk !== null && isPref(chunk)) {
      if (seenPref >= 0) failModel(`/chunks/${index}`, M.prefSecond()[1]);
      seenPref = index;
      settings = prefOf(chunk, index);
    }
  });
  const out = new ByteSink();
  out.bytes(Uint8Array.from(CONTAINER.formId));
  out.u32(0);
  out.bytes(Uint8Array.from(CONTAINER.formType));
  doc.chunks.forEach((chunk, index) => {
    putChunk(out, chunk, settings, index);
  });
  if (out.len - 8 > 0xffffffff) failModel("/chunks", M.formTooBig()[1]);
  out.dv.setUint32(4, out.len - 8);
  return out.view().slice();
}

// ---------------------------------------------------------------- streaming encode

/** The bytes one record of chunk `chunkId` takes, for declaring sizes to a
 * Writer whose destination cannot seek. */
export function recordSize(chunkId: string, record: AnyRecord, settings: Settings = DEFAULT_SETTINGS): number {
  const entry = RECORD_ENCODERS.get(chunkId);
  if (entry === undefined) failModel("/", M.notRecords()[1]);
  const out = new ByteSink();
  try {
    entry.encode(out, record as never, settings);
  } catch (p) {
    if (p instanceof ModelProblem) failModel(p.path || "/", p.message);
    throw p;
  }
  return out.len;
}

/** A whole chunk's ckSize. */
export function chunkSize(chunk: T.Chunk, settings: Settings = DEFAULT_SETTINGS): number {
  const out = new ByteSink();
  putChunk(out, chunk, settings, 0);
  return out.dv.getUint32(4);
}

/**
 * Write a FORM OB3D file chunk by chunk and record by
 * record, in memory independent of its size.
 *
 * Sizes and counts left undefined are patched when the sink can seek; one
 * that cannot needs them all declared (`recordSize` and `chunkSize` compute
 * them), and each is checked against what was written.  `settings` size the
 * floats (R4); without them they come from a PREF chunk written first.
 */
export class Writer extends FormWriter<Settings, T.Chunk, AnyRecord> {
  private seenPref = false;

  constructor(sink: Sink, formSize?: number, settings?: Settings) {
    super(sink, formSize, settings ?? DEFAULT_SETTINGS, CONTAINER);
  }

  protected chunkSettings(chunk: T.Chunk, index: number): Settings {
    if (!(typeof chunk === "object" && chunk !== null && isPref(chunk))) return this.current;
    if (this.seenPref) failModel(`/chunks/${index}`, M.prefSecond()[1]);
    const mine = prefOf(chunk, index);
    if (index && mine.encodings().join() !== this.current.encodings().join()) {
      failModel(`/chunks/${index}`, M.writerPrefDiffers("Writer")[1]);
    }
    this.seenPref = true;
    return mine;
  }

  protected putChunk(out: ByteSink, chunk: T.Chunk, settings: Settings, index: number): void {
    putChunk(out, chunk, settings, index);
  }

  protected recordEncoder(chunkId: string): RecordEncoder<Settings> | undefined {
    return RECORD_ENCODERS.get(chunkId);
  }
}

/** Stream `file` through a Writer into `sink`, one record at a time: a strictly
 * valid file comes out byte for byte (R24).  Sizes are patched when the sink
 * can seek, and declared from the source's otherwise. */
export function copy(file: StreamInput, sink: Sink): void {
  let writer: Writer | null = null;
  let openRecords = false;
  const declared = sink.writeAt === undefined;
  for (const item of stream(file)) {
    if (item.kind === "chunk") {
      writer ??= new Writer(sink, declared ? item.formSize : undefined, item.settings);
      if (openRecords) writer.end();
      openRecords = item.value === null;
      if (item.value !== null) writer.chunk(item.value);
      else if (declared) writer.begin(item.id, item.records, item.size);
      else writer.begin(item.id);
    } else {
      writer!.record(item.record);
    }
  }
  writer ??= new Writer(sink, declared ? 4 : undefined);
  if (openRecords) writer.end();
  writer.close();
}
