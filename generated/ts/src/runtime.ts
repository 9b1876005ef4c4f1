// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
// Copied from generator/ob3dgen/targets/ts/runtime/runtime.ts.
// Target-generic runtime of the generated TypeScript OB3D codec.
//
// Hand-written and format-agnostic: the bounded big-endian reader, the
// float variant values and their codecs, the error class, PREF line parsing
// (R12, R31) and the exact OB3D-JSON reader and writer helpers.  Everything
// that names a chunk or a tag is generated from the schema into the modules
// beside this one; the words of every shared message come from messages.ts.

import * as M from "./messages.js";

// ---------------------------------------------------------------- errors

/** A decode or document error: one schema error category, the byte offset
 * (for a file) or the JSON path (for a document), its words and its schema path. */
export class Ob3dError extends Error {
  readonly category: string;
  readonly offset: number | null;
  readonly detail: string;
  readonly path: string;
  readonly where: string;

  constructor(category: string, offset: number | null, detail: string, path = "", where = "") {
    const at = offset !== null ? `offset ${offset}` : where || "/";
    super(`${category} at ${at}: ${detail}${path ? ` (${path})` : ""}`);
    this.name = "Ob3dError";
    this.category = category;
    this.offset = offset;
    this.detail = detail;
    this.path = path;
    this.where = where;
  }
}

/** Fail with a message of the catalog: its category and words. */
export function failWith(message: M.Message, offset: number | null, path = ""): never {
  throw new Ob3dError(message[0], offset, message[1], path);
}

/** A document's problem at a JSON path. */
export function failModel(where: string, message: string, path = ""): never {
  throw new Ob3dError("bad-model", null, message, path, where);
}

/** Thrown inside encoders and JSON readers; the caller adds the path of the
 * enclosing steps, so the hot path never builds path strings. */
export class ModelProblem extends Error {
  path: string;

  constructor(message: string, field = "") {
    super(message);
    this.name = "ModelProblem";
    this.path = field ? `/${field}` : "";
  }

  /** Prefix the path with an enclosing step (`/records/3`). */
  within(segment: string): ModelProblem {
    this.path = segment + this.path;
    return this;
  }
}

// ---------------------------------------------------------------- floats

const scratch = new DataView(new ArrayBuffer(8));

/** IEEE 754 binary32, kept as its 32 bits (NaN payloads and -0.0 survive). */
export class IeeeSingle {
  static readonly encoding = "ieee-single";
  constructor(readonly bits: number) {}

  static fromNumber(x: number): IeeeSingle {
    scratch.setFloat32(0, x);
    return new IeeeSingle(scratch.getUint32(0));
  }

  get value(): number {
    scratch.setUint32(0, this.bits);
    return scratch.getFloat32(0);
  }
}

/** IEEE 754 binary64, kept as its two 32-bit halves. */
export class IeeeDouble {
  static readonly encoding = "ieee-double";
  constructor(
    readonly hi: number,
    readonly lo: number,
  ) {}

  static fromNumber(x: number): IeeeDouble {
    scratch.setFloat64(0, x);
    return new IeeeDouble(scratch.getUint32(0), scratch.getUint32(4));
  }

  /** All 64 bits as one integer. */
  get bits(): bigint {
    return (BigInt(this.hi) << 32n) | BigInt(this.lo);
  }

  get value(): number {
    scratch.setUint32(0, this.hi);
    scratch.setUint32(4, this.lo);
    return scratch.getFloat64(0);
  }
}

const EXT_BIAS = 16383;

/** 2**k times x, exact wherever the result is (no overflow on the way). */
function scaled(x: number, k: number): number {
  let y = x;
  let e = k;
  while (e > 1000) {
    y *= 2 ** 1000;
    e -= 1000;
  }
  while (e < -1000) {
    y *= 2 ** -1000;
    e += 1000;
  }
  return y * 2 ** e;
}

/** The nearest double of a 68881 96-bit extended value (R7), rounded to
 * even: mantissa * 2**(exponent - 16383 - 63) for every finite exponent,
 * exponent 0 included (68881 denormals scale by 2**-16383, not x87's). */
export function extendedToNumber(bits: bigint): number {
  const sign = bits >> 95n ? -1 : 1;
  const exponent = Number((bits >> 80n) & 0x7fffn);
  const mantissa = bits & 0xffffffffffffffffn;
  if (exponent === 0x7fff) {
    return (mantissa & 0x7fffffffffffffffn) === 0n ? sign * Infinity : NaN;
  }
  if (mantissa === 0n) return sign * 0;
  const e2 = exponent - EXT_BIAS - 63;
  const length = mantissa.toString(2).length;
  const top = e2 + length - 1; // the binary exponent of the leading bit
  if (top > 1023) return sign * Infinity;
  const keep = top >= -1022 ? 53 : top + 1075; // subnormal results keep fewer bits
  if (keep < 0) return sign * 0;
  const shift = length - keep;
  let q = mantissa;
  if (shift > 0) {
    const s = BigInt(shift);
    q = mantissa >> s;
    const rest = mantissa & ((1n << s) - 1n);
    const half = 1n << (s - 1n);
    if (rest > half || (rest === half && (q & 1n) === 1n)) q += 1n;
  }
  return sign * scaled(Number(q), e2 + Math.max(shift, 0));
}

/** The exact 96-bit extended encoding of a double (spare bits zero). */
export function numberToExtended(x: number): bigint {
  scratch.setFloat64(0, x);
  const hi = scratch.getUint32(0);
  const lo = scratch.getUint32(4);
  const sign = BigInt(hi >>> 31);
  let exp = (hi >>> 20) & 0x7ff;
  let frac = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
  if (exp === 0x7ff) {
    const mantissa = (1n << 63n) | (frac << 11n);
    return (sign << 95n) | (0x7fffn << 80n) | mantissa;
  }
  if (exp === 0) {
    if (frac === 0n) return sign << 95n;
    const shift = 53 - frac.toString(2).length;
    frac <<= BigInt(shift);
    exp = 1 - shift;
  } else {
    frac |= 1n << 52n;
  }
  const e = BigInt(exp - 1023 + EXT_BIAS);
  return (sign << 95n) | (e << 80n) | (frac << 11n);
}

/** Motorola 68881 96-bit extended, kept as all 96 bits (R7): the 16 spare
 * bits and unnormal encodings round-trip. */
export class IeeeExtended {
  static readonly encoding = "m68k-extended";
  constructor(readonly bits: bigint) {}

  static fromNumber(x: number): IeeeExtended {
    return new IeeeExtended(numberToExtended(x));
  }

  get value(): number {
    return extendedToNumber(this.bits);
  }

  get spare(): number {
    return Number((this.bits >> 64n) & 0xffffn);
  }
}

const DECIMAL = /^[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?$/;

/** A number written as text (R8), kept exactly. */
export class CharString {
  static readonly encoding = "charstring";
  constructor(readonly text: string) {}

  /** The number, or null when the text is not a decimal number. */
  get value(): number | null {
    return DECIMAL.test(this.text) ? Number(this.text) : null;
  }
}

/** An 8-bit integer variant (ATTFLOAT UBYTE), meaning n / divisor. */
export class UInt8 {
  static readonly encoding = "uint8";
  constructor(readonly n: number) {}
  get value(): number {
    return this.n;
  }
}

/** A 16-bit integer variant (UWORDINT), meaning n / divisor. */
export class UInt16 {
  static readonly encoding = "uint16";
  constructor(readonly n: number) {}
  get value(): number {
    return this.n;
  }
}

/** A 32-bit integer variant (ULONGINT), meaning n / divisor. */
export class UInt32 {
  static readonly encoding = "uint32";
  constructor(readonly n: number) {}
  get value(): number {
    return this.n;
  }
}

export type FloatValue = IeeeSingle | IeeeDouble | IeeeExtended | CharString | UInt8 | UInt16 | UInt32;

/** The encoding a value's class is of, or its JavaScript type for anything else. */
function encodingOf(v: unknown): string {
  if (typeof v === "object" && v !== null) {
    const enc = (v.constructor as { encoding?: unknown }).encoding;
    if (typeof enc === "string") return enc;
    return v.constructor.name;
  }
  return typeof v;
}

// ---------------------------------------------------------------- reading

/** Where a streaming reader gets more bytes: it fills `target` from file offset
 * `at` and says how many bytes it put there (fewer only at the end of the file). */
export interface Source {
  readInto(target: Uint8Array, at: number): number;
}

/** The bytes a streaming reader holds at once, unless one value needs more. */
export const WINDOW = 1 << 18;

/**
 * A bounded cursor: `pos` and `end` (the current chunk's end) are offsets in
 * the file, and every read checks `end` first.  The bytes are `buf`, which
 * holds the file from offset `base` to `lim`: the whole file for decode, a
 * window refilled from a Source while streaming.
 */
export class Reader {
  buf: Uint8Array;
  dv: DataView;
  base: number;
  lim: number;
  pos: number;
  end: number;
  readonly source: Source | null;
  private window: Uint8Array | null = null;

  constructor(buf: Uint8Array, pos: number, end: number, source: Source | null = null, base = 0) {
    this.buf = buf;
    this.dv = new DataView(buf.buffer, buf.byteOffset, buf.byteLength);
    this.base = base;
    this.lim = base + buf.length;
    this.pos = pos;
    this.end = end;
    this.source = source;
  }

  /** Make the n bytes at pos resident (streaming only; decode holds them all).
   * The window is one buffer, reused: what the decoders keep they copy. */
  fill(n: number): void {
    if (this.source === null) throw new RangeError("read past the buffer");
    const want = Math.min(this.end - this.pos, Math.max(n, WINDOW));
    if (this.window === null || this.window.length < want) this.window = new Uint8Array(Math.max(want, WINDOW));
    const got = this.source.readInto(this.window.subarray(0, want), this.pos);
    this.buf = this.window.subarray(0, got);
    this.dv = new DataView(this.window.buffer, 0, got);
    this.base = this.pos;
    this.lim = this.pos + got;
    if (this.lim - this.pos < n) failWith(M.sourceFailed(), this.pos);
  }

  /** The index in `buf` of the next n bytes, after checking they are in the chunk. */
  take(n: number, path: string): number {
    const pos = this.pos;
    if (this.end - pos < n) failWith(M.short(n, this.end - pos), pos, path);
    if (this.lim - pos < n) this.fill(n);
    this.pos = pos + n;
    return pos - this.base;
  }

  readInt(size: number, signed: boolean, path: string): number {
    const i = this.take(size, path);
    if (size === 1) return signed ? this.dv.getInt8(i) : this.buf[i]!;
    if (size === 2) return signed ? this.dv.getInt16(i) : this.dv.getUint16(i);
    return signed ? this.dv.getInt32(i) : this.dv.getUint32(i);
  }

  u32(path: string): number {
    const i = this.take(4, path); // first: taking may refill the window, and with it dv
    return this.dv.getUint32(i);
  }

  /** R28: n elements of at least elemMin bytes must fit in what remains. */
  checkCount(n: number, elemMin: number, path: string, what: string): void {
    const left = this.end - this.pos;
    if (n * elemMin > left) failWith(M.countTooLarge(what, n, n * elemMin, left), this.pos, path);
  }

  ints(size: number, signed: boolean, n: number, path: string): number[] {
    let i = this.take(size * n, path);
    const dv = this.dv;
    const out = new Array<number>(n);
    for (let k = 0; k < n; k++, i += size) {
      if (size === 1) out[k] = signed ? dv.getInt8(i) : dv.getUint8(i);
      else if (size === 2) out[k] = signed ? dv.getInt16(i) : dv.getUint16(i);
      else out[k] = signed ? dv.getInt32(i) : dv.getUint32(i);
    }
    return out;
  }

  text(n: number, path: string): string {
    const pos = this.pos;
    if (this.end - pos < n) failWith(M.textTooLarge(n, this.end - pos), pos, path);
    const i = this.take(n, path);
    return latin1Text(this.buf, i, i + n);
  }
}

/** ISO-8859-1 bytes as text: each byte the character of that code (R9).
 * (TextDecoder's "latin1" is windows-1252, which this is not.) */
/** Pieces read one after another, as one array of their `size` bytes in all. */
export function joined(pieces: readonly Uint8Array[], size: number): Uint8Array {
  const out = new Uint8Array(size);
  let at = 0;
  for (const p of pieces) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}

export function latin1Text(buf: Uint8Array, start: number, end: number): string {
  let out = "";
  for (let i = start; i < end; i += 8192) {
    out += String.fromCharCode.apply(null, Array.from(buf.subarray(i, Math.min(end, i + 8192))));
  }
  return out;
}

// ---------------------------------------------------------------- writing

/** A growing byte buffer the encoders append to. */
export class ByteSink {
  buf: Uint8Array;
  dv: DataView;
  len = 0;

  constructor(capacity = 1 << 12) {
    this.buf = new Uint8Array(capacity);
    this.dv = new DataView(this.buf.buffer);
  }

  /** Room for n more bytes; the index they start at. */
  room(n: number): number {
    const at = this.len;
    if (at + n > this.buf.length) {
      const grown = new Uint8Array(Math.max(this.buf.length * 2, at + n));
      grown.set(this.buf.subarray(0, at));
      this.buf = grown;
      this.dv = new DataView(grown.buffer);
    }
    this.len = at + n;
    return at;
  }

  // Each writer takes its room first: room() may grow the buffer, and with it
  // `buf` and `dv`, which an expression naming them before the call would miss.
  bytes(data: Uint8Array): void {
    const at = this.room(data.length);
    this.buf.set(data, at);
  }

  u8(v: number): void {
    const at = this.room(1);
    this.buf[at] = v;
  }

  u16(v: number): void {
    const at = this.room(2);
    this.dv.setUint16(at, v);
  }

  u32(v: number): void {
    const at = this.room(4);
    this.dv.setUint32(at, v);
  }

  /** Drop what was appended from `at` on (a failed chunk leaves nothing). */
  truncate(at: number): void {
    this.len = at;
  }

  view(): Uint8Array {
    return this.buf.subarray(0, this.len);
  }
}

function isInt(v: unknown): v is number {
  return typeof v === "number" && Number.isInteger(v);
}

function intFits(value: number, size: number, signed: boolean): boolean {
  const bits = size * 8;
  return signed ? value >= -(2 ** (bits - 1)) && value < 2 ** (bits - 1) : value >= 0 && value < 2 ** bits;
}

function setInt(out: ByteSink, at: number, value: number, size: number): void {
  if (size === 1) out.buf[at] = value & 0xff;
  else if (size === 2) out.dv.setUint16(at, value & 0xffff);
  else out.dv.setUint32(at, value >>> 0);
}

export function putInt(out: ByteSink, value: unknown, size: number, signed: boolean, field: string): void {
  if (!isInt(value)) throw new ModelProblem(`an integer is needed, not ${typeof value}`, field);
  if (!intFits(value, size, signed)) {
    throw new ModelProblem(M.modelIntRange(value, size * 8, signed ? "signed" : "unsigned")[1], field);
  }
  const at = out.room(size);
  setInt(out, at, value, size);
}

export function putInts(out: ByteSink, values: readonly unknown[], size: number, signed: boolean, field: string): void {
  for (const v of values) {
    if (!isInt(v)) throw new ModelProblem(`an integer is needed, not ${typeof v}`, field);
    if (!intFits(v, size, signed)) {
      throw new ModelProblem(M.modelIntRange(v, size * 8, signed ? "signed" : "unsigned")[1], field);
    }
  }
  let at = out.room(size * values.length);
  for (const v of values as readonly number[]) {
    setInt(out, at, v, size);
    at += size;
  }
}

/** Text as its ISO-8859-1 bytes; a character beyond U+00FF is a document error (R9). */
export function latin1(text: unknown, field = ""): Uint8Array {
  if (typeof text !== "string") throw new ModelProblem("text must be a string", field);
  const out = new Uint8Array(text.length);
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c > 0xff) throw new ModelProblem("text must be a string of ISO-8859-1 characters (R9)", field);
    out[i] = c;
  }
  return out;
}

/** R18: an array must hold exactly the elements its context sizes. */
export function needLen(values: unknown, n: number, field: string): void {
  if (!Array.isArray(values)) throw new ModelProblem(`a list is needed, not ${typeof values}`, field);
  if (values.length !== n) throw new ModelProblem(M.modelSizeRule(values.length, n)[1], field);
}

/** A text of a fixed or context size holds exactly that many characters (R18). */
export function needTextLen(text: unknown, n: number, field: string): void {
  if (typeof text !== "string") throw new ModelProblem("text must be a string", field);
  if (text.length !== n) throw new ModelProblem(M.modelSizeRule(text.length, n)[1], field);
}

function countNewlines(text: string): number {
  let n = 0;
  for (let i = text.indexOf("\n"); i >= 0; i = text.indexOf("\n", i + 1)) n++;
  return n;
}

/** Lines of a PREF or MACR text (R12): every line ends in a newline. */
export function lineCount(text: unknown, field: string): number {
  if (typeof text !== "string") throw new ModelProblem("text must be a string", field);
  if (text && !text.endsWith("\n")) throw new ModelProblem(M.modelNoNewline()[1], field);
  return countNewlines(text);
}

/** R12 on decode: the text ends in a newline and has `declared` lines. */
export function checkLines(text: string, declared: number, offset: number, path: string): void {
  if (text && !text.endsWith("\n")) failWith(M.linesNoNewline(), offset, path);
  const lines = countNewlines(text);
  if (lines !== declared) failWith(M.linesCount(declared, lines), offset, path);
}

// ---------------------------------------------------------------- float codecs

/** Reads and writes one float variant; chosen per kind by PREF (R6). */
export interface FloatCodec {
  readonly variant: string;
  readonly encoding: string;
  read(r: Reader, path: string): FloatValue;
  readN(r: Reader, n: number, path: string): FloatValue[];
  fromJson(token: Json, field: string): FloatValue;
  fromJsonList(token: Json, field: string, fixed?: number): FloatValue[];
  writeN(out: ByteSink, values: readonly FloatValue[], field: string): void;
}

type FloatClass = { readonly encoding: string };

abstract class BaseCodec<T extends FloatValue> implements FloatCodec {
  abstract readonly encoding: string;
  protected abstract readonly cls: FloatClass;
  constructor(readonly variant: string) {}

  read(r: Reader, path: string): FloatValue {
    return this.readN(r, 1, path)[0]!;
  }

  abstract readN(r: Reader, n: number, path: string): T[];
  abstract fromJson(token: Json, field: string): T;
  protected abstract put(out: ByteSink, v: T, field: string): void;

  fromJsonList(token: Json, field: string, fixed = 0): FloatValue[] {
    return jsonList(token, field, fixed).map((t) => this.fromJson(t, field));
  }

  writeN(out: ByteSink, values: readonly FloatValue[], field: string): void {
    for (const v of values) {
      if (!(v instanceof (this.cls as unknown as new (...a: never[]) => T))) {
        throw new ModelProblem(M.modelFloatVariant(encodingOf(v), this.encoding)[1], field);
      }
    }
    for (const v of values) this.put(out, v as T, field);
  }
}

const HEX = /^[0-9a-f]+$/;

function hexToken(token: Json, digits: number, encoding: string, field: string): string {
  if (typeof token !== "string" || token.length !== digits || !HEX.test(token)) {
    throw new ModelProblem(M.jsonExpectedHex(digits, encoding)[1], field);
  }
  return token;
}

class SingleCodec extends BaseCodec<IeeeSingle> {
  readonly encoding = IeeeSingle.encoding;
  protected readonly cls = IeeeSingle;
  readN(r: Reader, n: number, path: string): IeeeSingle[] {
    let i = r.take(4 * n, path);
    const dv = r.dv;
    const out = new Array<IeeeSingle>(n);
    for (let k = 0; k < n; k++, i += 4) out[k] = new IeeeSingle(dv.getUint32(i));
    return out;
  }
  fromJson(token: Json, field: string): IeeeSingle {
    return new IeeeSingle(parseInt(hexToken(token, 8, this.encoding, field), 16));
  }
  protected put(out: ByteSink, v: IeeeSingle, field: string): void {
    if (!isInt(v.bits) || !intFits(v.bits, 4, false)) throw new ModelProblem(M.modelFloatRange(this.encoding)[1], field);
    out.u32(v.bits);
  }
}

class DoubleCodec extends BaseCodec<IeeeDouble> {
  readonly encoding = IeeeDouble.encoding;
  protected readonly cls = IeeeDouble;
  readN(r: Reader, n: number, path: string): IeeeDouble[] {
    let i = r.take(8 * n, path);
    const dv = r.dv;
    const out = new Array<IeeeDouble>(n);
    for (let k = 0; k < n; k++, i += 8) out[k] = new IeeeDouble(dv.getUint32(i), dv.getUint32(i + 4));
    return out;
  }
  fromJson(token: Json, field: string): IeeeDouble {
    const hex = hexToken(token, 16, this.encoding, field);
    return new IeeeDouble(parseInt(hex.slice(0, 8), 16), parseInt(hex.slice(8), 16));
  }
  protected put(out: ByteSink, v: IeeeDouble, field: string): void {
    if (!isInt(v.hi) || !intFits(v.hi, 4, false) || !isInt(v.lo) || !intFits(v.lo, 4, false)) {
      throw new ModelProblem(M.modelFloatRange(this.encoding)[1], field);
    }
    out.u32(v.hi);
    out.u32(v.lo);
  }
}

class ExtendedCodec extends BaseCodec<IeeeExtended> {
  readonly encoding = IeeeExtended.encoding;
  protected readonly cls = IeeeExtended;
  readN(r: Reader, n: number, path: string): IeeeExtended[] {
    // the whole array is checked first, as in every codec (truncated-ieeeextended-array)
    let i = r.take(12 * n, path);
    const dv = r.dv;
    const out = new Array<IeeeExtended>(n);
    for (let k = 0; k < n; k++, i += 12) {
      const bits = (BigInt(dv.getUint32(i)) << 64n) | (BigInt(dv.getUint32(i + 4)) << 32n) | BigInt(dv.getUint32(i + 8));
      out[k] = new IeeeExtended(bits);
    }
    return out;
  }
  fromJson(token: Json, field: string): IeeeExtended {
    return new IeeeExtended(BigInt("0x" + hexToken(token, 24, this.encoding, field)));
  }
  protected put(out: ByteSink, v: IeeeExtended, field: string): void {
    const bits = v.bits;
    if (typeof bits !== "bigint" || bits < 0n || bits >> 96n !== 0n) {
      throw new ModelProblem(M.modelFloatRange(this.encoding)[1], field);
    }
    out.u32(Number(bits >> 64n));
    out.u32(Number((bits >> 32n) & 0xffffffffn));
    out.u32(Number(bits & 0xffffffffn));
  }
}

class CharStringCodec extends BaseCodec<CharString> {
  readonly encoding = CharString.encoding;
  protected readonly cls = CharString;
  readN(r: Reader, n: number, path: string): CharString[] {
    const out: CharString[] = [];
    for (let k = 0; k < n; k++) {
      const length = r.readInt(2, false, path);
      out.push(new CharString(r.text(length, path)));
    }
    return out;
  }
  fromJson(token: Json, field: string): CharString {
    if (typeof token !== "string") throw new ModelProblem(M.jsonExpectedCharstring()[1], field);
    return new CharString(token);
  }
  protected put(out: ByteSink, v: CharString, field: string): void {
    const data = latin1(v.text, field);
    if (data.length > 0xffff) throw new ModelProblem(M.modelCharstringLong()[1], field);
    out.u16(data.length);
    out.bytes(data);
  }
}

type UIntClass = (new (n: number) => UInt8 | UInt16 | UInt32) & FloatClass;

class UIntCodec extends BaseCodec<UInt8 | UInt16 | UInt32> {
  readonly encoding: string;
  constructor(
    variant: string,
    protected readonly cls: UIntClass,
    private readonly size: number,
  ) {
    super(variant);
    this.encoding = cls.encoding;
  }
  readN(r: Reader, n: number, path: string): (UInt8 | UInt16 | UInt32)[] {
    const cls = this.cls;
    return r.ints(this.size, false, n, path).map((v) => new cls(v));
  }
  fromJson(token: Json, field: string): UInt8 | UInt16 | UInt32 {
    const max = 2 ** (8 * this.size) - 1;
    if (!isInt(token) || token < 0 || token > max) throw new ModelProblem(M.jsonExpectedInt(0, max)[1], field);
    return new this.cls(token);
  }
  protected put(out: ByteSink, v: UInt8 | UInt16 | UInt32, field: string): void {
    if (!isInt(v.n) || !intFits(v.n, this.size, false)) throw new ModelProblem(M.modelFloatRange(this.encoding)[1], field);
    const at = out.room(this.size);
    setInt(out, at, v.n, this.size);
  }
}

/** The codec of a float variant, by the variant's runtime encoding. */
export function floatCodec(variant: string, encoding: string): FloatCodec {
  switch (encoding) {
    case "ieee-single":
      return new SingleCodec(variant);
    case "ieee-double":
      return new DoubleCodec(variant);
    case "m68k-extended":
      return new ExtendedCodec(variant);
    case "charstring":
      return new CharStringCodec(variant);
    case "uint8":
      return new UIntCodec(variant, UInt8, 1);
    case "uint16":
      return new UIntCodec(variant, UInt16, 2);
    case "uint32":
      return new UIntCodec(variant, UInt32, 4);
    default:
      throw new Error(`no float encoding ${encoding}`);
  }
}

// ---------------------------------------------------------------- PREF lines

const ASCII_LOWER = /[a-z]+/g;

/** Blanks are spaces and tabs (R31); case folds ASCII letters only. */
function prefWord(s: string): string {
  let a = 0;
  let b = s.length;
  while (a < b && (s[a] === " " || s[a] === "\t")) a++;
  while (b > a && (s[b - 1] === " " || s[b - 1] === "\t")) b--;
  return s.slice(a, b).replace(ASCII_LOWER, (w) => w.toUpperCase());
}

/** NAME -> [value, offset of its line] of PREF lines (R12): split at the
 * first '=', names and values upper-cased with blanks trimmed (R31), the last
 * repeat winning, lines without '=' setting nothing. */
export function prefSettings(text: string): Map<string, [string, number]> {
  const out = new Map<string, [string, number]>();
  let start = 0;
  for (const line of text.split("\n")) {
    const eq = line.indexOf("=");
    if (eq >= 0) out.set(prefWord(line.slice(0, eq)), [prefWord(line.slice(eq + 1)), start]);
    start += line.length + 1;
  }
  return out;
}

/** A PREF value or name as messages quote it (R31): characters outside
 * 0x20..0x7E as \xNN, cut after 32. */
export function shownValue(value: string): string {
  let shown = "";
  for (const c of value.slice(0, 32)) {
    const code = c.charCodeAt(0);
    shown += code >= 0x20 && code <= 0x7e ? c : `\\x${code.toString(16).padStart(2, "0")}`;
  }
  return shown + (value.length > 32 ? "..." : "");
}

/** A chunk or form ID for messages: its text when printable, else its hex. */
export function describeId(buf: Uint8Array, at: number): string {
  const id = buf.subarray(at, at + 4);
  if (id.every((b) => b >= 0x20 && b <= 0x7e)) return String.fromCharCode(...id);
  return "0x" + Array.from(id, (b) => b.toString(16).padStart(2, "0")).join("");
}

// ---------------------------------------------------------------- OB3D-JSON writing

// biome-ignore lint/suspicious/noControlCharactersInRegex: the control characters are what it escapes
const JSON_ESCAPE = /["\\\u0000-\u001f\u007f-\u00ff]/g;

function escapeChar(c: string): string {
  if (c === '"') return '\\"';
  if (c === "\\") return "\\\\";
  if (c === "\n") return "\\n";
  return "\\u" + c.charCodeAt(0).toString(16).padStart(4, "0");
}

/** A canonical OB3D-JSON string: ASCII only; '"', '\' and newline escaped by
 * their short forms, other control bytes and 0x7F..0xFF as lower-case \u00xx. */
export function jsonString(text: string): string {
  return '"' + text.replace(JSON_ESCAPE, escapeChar) + '"';
}

function hex8(v: number): string {
  return v.toString(16).padStart(8, "0");
}

/** A float value's canonical OB3D-JSON token (docs/ob3d-json.md). */
export function jsonFloat(v: FloatValue): string {
  if (v instanceof IeeeSingle) return '"' + hex8(v.bits) + '"';
  if (v instanceof IeeeDouble) return '"' + hex8(v.hi) + hex8(v.lo) + '"';
  if (v instanceof IeeeExtended) return '"' + v.bits.toString(16).padStart(24, "0") + '"';
  if (v instanceof CharString) return jsonString(v.text);
  return String(v.n);
}

export function jsonFloats(values: readonly FloatValue[]): string {
  return "[" + values.map(jsonFloat).join(",") + "]";
}

export function jsonInts(values: readonly number[]): string {
  return "[" + values.join(",") + "]";
}

/** Bytes as lower-case hex (a raw chunk's "raw"). */
export function hexOf(data: Uint8Array): string {
  let out = "";
  for (const b of data) out += (b < 16 ? "0" : "") + b.toString(16);
  return out;
}

// ---------------------------------------------------------------- OB3D-JSON values

/** A JSON value as the OB3D-JSON reader gives it: objects as Maps (keys in
 * order, no prototype surprises), integers as numbers. */
export type Json = null | boolean | number | string | Json[] | JsonObject;
export type JsonObject = Map<string, Json>;

export function jsonInt(token: Json | undefined, lo: number, hi: number, field = ""): number {
  if (!isInt(token) || token < lo || token > hi) throw new ModelProblem(M.jsonExpectedInt(lo, hi)[1], field);
  return token;
}

export function jsonIntList(token: Json | undefined, lo: number, hi: number, field = "", fixed = 0): number[] {
  return jsonList(token, field, fixed).map((v) => jsonInt(v, lo, hi, field));
}

export function jsonText(token: Json | undefined, field = ""): string {
  if (typeof token !== "string") throw new ModelProblem(M.jsonExpectedString()[1], field);
  latin1(token, field);
  return token;
}

/** A JSON list; with `fixed`, one of exactly that many elements (R18). */
export function jsonList(token: Json | undefined, field = "", fixed = 0): Json[] {
  if (!Array.isArray(token)) throw new ModelProblem(M.jsonExpectedList()[1], field);
  if (fixed && token.length !== fixed) throw new ModelProblem(M.modelSizeRule(token.length, fixed)[1], field);
  return token;
}

/** An object holding exactly `keys` (order is not checked on input): the
 * first key missing in schema order is named, then any other is refused. */
export function jsonObject(token: Json | undefined, keys: readonly string[]): JsonObject {
  if (!(token instanceof Map)) throw new ModelProblem(M.jsonExpectedObject()[1]);
  for (const k of keys) if (!token.has(k)) throw new ModelProblem(M.jsonMissingKey(k)[1]);
  if (token.size !== keys.length) throw new ModelProblem(M.jsonUnexpectedKeys()[1]);
  return token;
}

// ---------------------------------------------------------------- OB3D-JSON reading
//
// One reader behaviour for every codec (docs/ob3d-json.md, "Reading"): RFC
// 8259 strictly, integers only, strings of ISO-8859-1 characters, at most
// JSON_MAX_DEPTH open arrays and objects, duplicate keys refused.  The first
// problem met left to right is reported, at a byte offset, with the same
// words in every codec.

export const JSON_MAX_DEPTH = 64;
const INT_MAX = "9223372036854775807";

/** Text the OB3D-JSON reader refuses: `what` at byte `pos`. */
export class JsonSyntaxError extends Error {
  constructor(
    readonly what: string,
    readonly pos: number,
  ) {
    super(M.jsonSyntax(what, pos)[1]);
    this.name = "JsonSyntaxError";
  }
}

// the escape letter's byte -> the character it stands for: " \ / b f n r t
const SIMPLE_ESCAPES = new Map<number, number>([
  [0x22, 0x22],
  [0x5c, 0x5c],
  [0x2f, 0x2f],
  [0x62, 8],
  [0x66, 12],
  [0x6e, 10],
  [0x72, 13],
  [0x74, 9],
]);

function isHexDigit(c: number): boolean {
  return (c >= 0x30 && c <= 0x39) || (c >= 0x61 && c <= 0x66) || (c >= 0x41 && c <= 0x46);
}

class JsonReader {
  pos = 0;
  constructor(readonly s: Uint8Array) {}

  fail(what: string, pos?: number): never {
    throw new JsonSyntaxError(what, pos ?? this.pos);
  }

  ws(): void {
    const s = this.s;
    let pos = this.pos;
    while (pos < s.length) {
      const c = s[pos]!;
      if (c !== 0x20 && c !== 0x09 && c !== 0x0a && c !== 0x0d) break;
      pos++;
    }
    this.pos = pos;
  }

  /** The next byte, or -1 at the end. */
  peek(): number {
    return this.pos < this.s.length ? this.s[this.pos]! : -1;
  }

  startsWith(word: string): boolean {
    for (let k = 0; k < word.length; k++) if (this.s[this.pos + k] !== word.charCodeAt(k)) return false;
    return true;
  }

  value(depth: number): Json {
    this.ws();
    const c = this.peek();
    if (c === -1) this.fail(M.P_UNEXPECTED_END);
    if (c === 0x7b || c === 0x5b) {
      if (depth >= JSON_MAX_DEPTH) this.fail(M.P_NESTING_TOO_DEEP);
      return this.container(c === 0x7b, depth + 1);
    }
    if (c === 0x22) return this.string();
    if (c === 0x2d || (c >= 0x30 && c <= 0x39)) return this.number();
    for (const [word, v] of [["true", true], ["false", false], ["null", null]] as const) {
      if (this.startsWith(word)) {
        this.pos += word.length;
        return v;
      }
    }
    return this.fail(M.P_UNEXPECTED_CHARACTER);
  }

  container(isObject: boolean, depth: number): Json {
    const close = isObject ? 0x7d : 0x5d;
    this.pos += 1;
    const items: Json[] = [];
    const keys: [string, number][] = [];
    this.ws();
    if (this.peek() === close) {
      this.pos += 1;
    } else {
      for (;;) {
        if (isObject) {
          this.ws();
          let c = this.peek();
          if (c === -1) this.fail(M.P_UNEXPECTED_END);
          if (c !== 0x22) this.fail(M.P_KEY_NOT_STRING);
          const at = this.pos;
          keys.push([this.string(), at]);
          this.ws();
          c = this.peek();
          if (c === -1) this.fail(M.P_UNEXPECTED_END);
          if (c !== 0x3a) this.fail(M.P_MISSING_COLON);
          this.pos += 1;
        }
        items.push(this.value(depth));
        this.ws();
        const c = this.peek();
        if (c === 0x2c) {
          this.pos += 1;
          continue;
        }
        if (c === close) {
          this.pos += 1;
          break;
        }
        if (c === -1) this.fail(M.P_UNEXPECTED_END);
        this.fail(isObject ? M.P_MISSING_COMMA_OBJECT : M.P_MISSING_COMMA_ARRAY);
      }
    }
    if (!isObject) return items;
    const out: JsonObject = new Map();
    keys.forEach(([key, at], k) => {
      if (out.has(key)) this.fail(M.P_DUPLICATE_KEY, at);
      out.set(key, items[k]!);
    });
    return out;
  }

  string(): string {
    const s = this.s;
    const n = s.length;
    this.pos += 1;
    const codes: number[] = [];
    let out = "";
    for (;;) {
      const pos = this.pos;
      if (pos >= n) this.fail(M.P_UNTERMINATED_STRING);
      const c = s[pos]!;
      let cp: number;
      if (c === 0x22) {
        this.pos = pos + 1;
        return out + String.fromCharCode(...codes);
      }
      if (c === 0x5c) {
        if (pos + 1 >= n) this.fail(M.P_UNTERMINATED_STRING, n);
        const e = s[pos + 1]!;
        if (e === 0x75) {
          const digits = s.subarray(pos + 2, pos + 6);
          if (!digits.every(isHexDigit)) this.fail(M.P_BAD_U_ESCAPE, pos);
          if (digits.length < 4) this.fail(M.P_UNTERMINATED_STRING, n);
          cp = parseInt(String.fromCharCode(...digits), 16);
          if (cp > 0xff) this.fail(M.P_OUTSIDE_LATIN1, pos);
          this.pos = pos + 6;
        } else if (SIMPLE_ESCAPES.has(e)) {
          cp = SIMPLE_ESCAPES.get(e)!;
          this.pos = pos + 2;
        } else {
          this.fail(M.P_BAD_ESCAPE, pos);
        }
      } else if (c < 0x20) {
        this.fail(M.P_CONTROL_CHARACTER);
      } else if (c < 0x80) {
        cp = c;
        this.pos = pos + 1;
      } else if (c === 0xc2 || c === 0xc3) {
        const next = pos + 1 < n ? s[pos + 1]! : 0;
        if ((next & 0xc0) !== 0x80) this.fail(M.P_BAD_UTF8);
        cp = ((c & 0x1f) << 6) | (next & 0x3f);
        this.pos = pos + 2;
      } else if (c >= 0xc4 && c <= 0xf4) {
        this.fail(M.P_OUTSIDE_LATIN1);
      } else {
        this.fail(M.P_BAD_UTF8);
      }
      codes.push(cp);
      if (codes.length >= 4096) {
        out += String.fromCharCode(...codes);
        codes.length = 0;
      }
    }
  }

  number(): number {
    const s = this.s;
    const n = s.length;
    const start = this.pos;
    let pos = start + (s[start] === 0x2d ? 1 : 0);
    const first = pos;
    while (pos < n && s[pos]! >= 0x30 && s[pos]! <= 0x39) pos++;
    if (pos === first) this.fail(M.P_BAD_NUMBER, start);
    if (s[first] === 0x30 && pos - first > 1) this.fail(M.P_LEADING_ZERO, start);
    if (pos < n && (s[pos] === 0x2e || s[pos] === 0x65 || s[pos] === 0x45)) this.fail(M.P_NON_INTEGER, start);
    const digits = String.fromCharCode(...s.subarray(first, pos)).replace(/^0+(?=.)/, "");
    if (digits.length > INT_MAX.length || (digits.length === INT_MAX.length && digits > INT_MAX)) {
      this.fail(M.P_INTEGER_RANGE, start);
    }
    this.pos = pos;
    // beyond 2**53 the number is not exact, but no OB3D-JSON integer is that wide:
    // every range check it meets refuses it either way
    const magnitude = Number(digits);
    return first > start && magnitude !== 0 ? -magnitude : magnitude;
  }
}

/** Parse OB3D-JSON text exactly as every codec does; JsonSyntaxError if not. */
export function jsonParse(data: Uint8Array): Json {
  const r = new JsonReader(data);
  const v = r.value(0);
  r.ws();
  if (r.pos !== data.length) r.fail(M.P_TEXT_AFTER);
  return v;
}

/** The bytes the reader sees: a string is read as its UTF-8 encoding. */
export function jsonBytes(text: string | Uint8Array): Uint8Array {
  return typeof text === "string" ? new TextEncoder().encode(text) : text;
}

/** The length of an array or text the encoder writes a length field from. */
export function lengthOf(v: unknown, field: string): number {
  if (typeof v === "string" || Array.isArray(v)) return v.length;
  throw new ModelProblem(`a list is needed, not ${typeof v}`, field);
}
