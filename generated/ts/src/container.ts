// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
// Copied from generator/ob3dgen/targets/ts/runtime/container.ts.
/**
 * The IFF container walk: the FORM header, every chunk header and the one
 * settings chunk (R27), the same for whole decoding and for streaming.
 *
 * The stream writer's framing (`FormWriter`) is here too.
 *
 * Hand-written and format-agnostic: what the schema decides of its
 * container (the FORM's ID and type, the settings chunk's ID) comes in a
 * `Container`; the messages are the catalog's, as in every codec.
 */
import * as M from "./messages.js";
import {
  ByteSink,
  ModelProblem,
  Ob3dError,
  Reader,
  type Source,
  describeId,
  failModel,
  failWith,
  joined,
  latin1,
  putInt,
} from "./runtime.js";

/** What the schema says of its container: IDs as their four bytes. */
export interface Container {
  formId: readonly number[];
  formType: readonly number[];
  prefId: readonly number[];
  /** The settings chunk's schema path, for the error of a second one. */
  prefPath: string;
}

/** Where the decoder reads a file from: its size and bytes at any offset. */
export interface Input {
  size: number;
  at(offset: number, length: number): Uint8Array;
}

/** One chunk header: its ID (as a number and as text), body offset and ckSize. */
export interface Head {
  id: number;
  name: string;
  described: string;
  body: number;
  size: number;
}

export function u32At(buf: Uint8Array, at: number): number {
  return ((buf[at]! << 24) | (buf[at + 1]! << 16) | (buf[at + 2]! << 8) | buf[at + 3]!) >>> 0;
}

export function sameId(buf: Uint8Array, at: number, id: readonly number[]): boolean {
  return buf[at] === id[0] && buf[at + 1] === id[1] && buf[at + 2] === id[2] && buf[at + 3] === id[3];
}

/** An ID's four bytes as the number `Head.id` holds. */
export function idNumber(id: readonly number[]): number {
  return u32At(Uint8Array.from(id), 0);
}

export function memoryInput(data: Uint8Array): Input {
  return { size: data.length, at: (offset, length) => data.subarray(offset, offset + length) };
}

/** A Source read through a window, so that walking many small chunk headers
 * is not a read each. */
export function windowed(size: number, source: Source): Input {
  const held = new Uint8Array(1 << 16);
  let base = 0;
  let window = held.subarray(0, 0);
  return {
    size,
    at(offset: number, length: number): Uint8Array {
      if (length > held.length) {
        // a whole chunk body larger than the window: its own buffer, which the caller keeps
        const own = new Uint8Array(length);
        return own.subarray(0, source.readInto(own, offset));
      }
      if (offset < base || offset + length > base + window.length) {
        window = held.subarray(0, source.readInto(held.subarray(0, Math.min(held.length, size - offset)), offset));
        base = offset;
      }
      return window.subarray(offset - base, offset - base + length);
    },
  };
}

/** R27 step 1: the FORM header; the offset where the FORM ends. */
export function formEnd(input: Input, c: Container): number {
  const sizeIn = input.size;
  if (sizeIn < 12) failWith(M.formShort(sizeIn), 0, "/container");
  const head = input.at(0, 12);
  if (!sameId(head, 0, c.formId)) {
    let kind = describeId(head, 0);
    const id = String.fromCharCode(...head.subarray(0, 4));
    // the other IFF-85 groups (and the 64-bit FOR4) name their type too
    if (id === "LIST" || id === "CAT " || id === "FOR4") kind += " " + describeId(head, 8);
    failWith(M.formNotIff(kind), 0, "/container");
  }
  const formSize = u32At(head, 4);
  if (formSize < 4) failWith(M.formSizeSmall(formSize), 4, "/container");
  if (!sameId(head, 8, c.formType)) failWith(M.formOtherType(describeId(head, 8)), 8, "/container");
  const formEndAt = 8 + formSize;
  if (sizeIn < formEndAt) failWith(M.formSizePast(formSize, formEndAt - sizeIn), 4, "/container");
  if (sizeIn > formEndAt) failWith(M.formTrailing(sizeIn - formEndAt), formEndAt, "/container");
  return formEndAt;
}

/** R27 step 2, one chunk header at a time. */
export function* headers(input: Input, formEndAt: number): Generator<Head> {
  let pos = 12;
  while (pos < formEndAt) {
    if (formEndAt - pos < 8) failWith(M.chunkStray(formEndAt - pos), pos, "/container");
    const head = input.at(pos, 8);
    const size = u32At(head, 4);
    const body = pos + 8;
    const described = describeId(head, 0);
    if (size > formEndAt - body) failWith(M.chunkSizePast(described, size), pos + 4, "/container");
    let next = body + size;
    if (size & 1) {
      if (next >= formEndAt) failWith(M.chunkPadMissing(described), next, "/container");
      next += 1;
    }
    yield { id: u32At(head, 0), name: String.fromCharCode(...head.subarray(0, 4)), described, body, size };
    pos = next;
  }
}

/** R27 steps 1 and 2: every chunk header, and the settings chunk's index (-1: none). */
export function walk(input: Input, c: Container): [Head[], number] {
  const prefId = idNumber(c.prefId);
  const heads: Head[] = [];
  let prefIndex = -1;
  for (const h of headers(input, formEnd(input, c))) {
    if (h.id === prefId) {
      if (prefIndex >= 0) failWith(M.prefSecond(), h.body - 8, c.prefPath);
      prefIndex = heads.length;
    }
    heads.push(h);
  }
  return [heads, prefIndex];
}

/** R27 step 2 without keeping the headers (so streaming memory does not grow
 * with the number of chunks): [index, body, size] of the one settings chunk, or index -1. */
export function findPref(input: Input, formEndAt: number, c: Container): [number, number, number] {
  const prefId = idNumber(c.prefId);
  let found: [number, number, number] = [-1, 0, 0];
  let index = 0;
  for (const h of headers(input, formEndAt)) {
    if (h.id === prefId) {
      if (found[0] >= 0) failWith(M.prefSecond(), h.body - 8, c.prefPath);
      found = [index, h.body, h.size];
    }
    index++;
  }
  return found;
}

// ---------------------------------------------------------------- decoding files

/** A chunk of records, for streaming: its count's width and name, the least a
 * record takes (R28's bound) and the decoder of one record. */
export interface RecordDecoder<S, R> {
  countSize: number;
  minSize: number;
  countName: string;
  decode: (r: Reader, s: S, i: number) => R;
}

/**
 * What a schema's codec gives the file walks below, for settings of type S,
 * chunks of type C and records of type R: its container, how its settings
 * chunk is read (R27 step 3), its chunk decoders and those of its chunks of
 * records by ID (the 32-bit value of the four bytes), and the chunk that
 * keeps an unknown or unreadable chunk's bytes verbatim.
 */
export interface DecodeTables<S, C, R> {
  container: Container;
  defaultSettings: S;
  readPref: (input: Input, body: number, size: number) => [S, C];
  chunkDecoders: ReadonlyMap<number, (r: Reader, s: S) => C>;
  recordDecoders: ReadonlyMap<number, RecordDecoder<S, R>>;
  raw: (id: string, bytes: Uint8Array) => C;
}

/** A chunk's records end where its ckSize says (R13). */
export function end(r: Reader, path: string): void {
  if (r.pos !== r.end) failWith(M.recordsLeftover(r.end - r.pos), r.pos, path);
}

/** Whole decoding (R27): the container, the settings chunk, then every chunk in
 * file order; not strict, a chunk whose content cannot be read is kept verbatim
 * and named in `warnings`, while framing and settings errors stay fatal. */
export function decodeFile<S, C, R>(t: DecodeTables<S, C, R>, data: Uint8Array, strict: boolean): { chunks: C[]; warnings?: string[] } {
  const input = memoryInput(data);
  const [heads, prefIndex] = walk(input, t.container);
  let settings = t.defaultSettings;
  let pref: C | null = null;
  if (prefIndex >= 0) [settings, pref] = t.readPref(input, heads[prefIndex]!.body, heads[prefIndex]!.size);
  const doc: { chunks: C[]; warnings?: string[] } = { chunks: [] };
  const warnings: string[] = [];
  heads.forEach((h, index) => {
    if (index === prefIndex) {
      doc.chunks.push(pref!);
      return;
    }
    const dec = t.chunkDecoders.get(h.id);
    if (dec === undefined) {
      doc.chunks.push(t.raw(h.name, data.slice(h.body, h.body + h.size)));
      return;
    }
    try {
      doc.chunks.push(dec(new Reader(data, h.body, h.body + h.size), settings));
    } catch (exc) {
      if (strict || !(exc instanceof Ob3dError)) throw exc;
      warnings.push(`chunk ${index} (${h.described}) kept verbatim: ${exc.message}`);
      doc.chunks.push(t.raw(h.name, data.slice(h.body, h.body + h.size)));
    }
  });
  if (warnings.length) doc.warnings = warnings;
  return doc;
}

/** A chunk met while streaming: its place, ID and size; `value` is the whole
 * chunk for chunks without records (the settings chunk, unknown ones), and null
 * for chunks of records, whose `records` StreamRecords follow. */
export interface StreamChunk<S, C> {
  kind: "chunk";
  index: number;
  id: string;
  offset: number;
  size: number;
  value: C | null;
  records: number;
  /** The file's, from its settings chunk (R4): what a Writer copying it needs. */
  settings: S;
  /** The FORM's ckSize, which a Writer to a destination that cannot seek needs. */
  formSize: number;
}

/** One record of the chunk `chunkIndex`, decoded on its own. */
export interface StreamRecord<R> {
  kind: "record";
  chunkIndex: number;
  id: string;
  index: number;
  record: R;
}

/** A file to stream: its bytes in memory, or a size and a Source (a file read piece by piece). */
export type StreamInput = Uint8Array | { size: number; source: Source };

/** Streaming decode: a record at a time, in memory independent of the file's size
 * when it is read through a Source; the checks and errors of strict decodeFile,
 * met in the same order. */
export function* streamFile<S, C, R>(t: DecodeTables<S, C, R>, file: StreamInput): Generator<StreamChunk<S, C> | StreamRecord<R>> {
  const source: Source | null = file instanceof Uint8Array ? null : file.source;
  const input: Input = file instanceof Uint8Array ? memoryInput(file) : windowed(file.size, file.source);
  const formEndAt = formEnd(input, t.container);
  const [prefIndex, prefBody, prefSize] = findPref(input, formEndAt, t.container);
  const [settings, pref] = prefIndex >= 0 ? t.readPref(input, prefBody, prefSize) : [t.defaultSettings, null];
  const formSize = formEndAt - 8;
  let index = 0;
  for (const h of headers(input, formEndAt)) {
    const entry = t.recordDecoders.get(h.id);
    if (entry === undefined || index === prefIndex) {
      let value: C;
      if (index === prefIndex) {
        value = pref!;
      } else {
        const dec = t.chunkDecoders.get(h.id);
        const body = input.at(h.body, h.size);
        value = dec === undefined ? t.raw(h.name, body.slice()) : dec(new Reader(body, h.body, h.body + h.size, null, h.body), settings);
      }
      yield { kind: "chunk", index, id: h.name, offset: h.body - 8, size: h.size, value, records: 0, settings, formSize };
      index++;
      continue;
    }
    const r = source === null ? new Reader(file as Uint8Array, h.body, h.body + h.size) : new Reader(new Uint8Array(0), h.body, h.body + h.size, source, h.body);
    const path = `/chunks/${h.name}`;
    const count = r.readInt(entry.countSize, false, path + "/count");
    r.checkCount(count, entry.minSize, path, entry.countName);
    yield { kind: "chunk", index, id: h.name, offset: h.body - 8, size: h.size, value: null, records: count, settings, formSize };
    for (let i = 0; i < count; i++) yield { kind: "record", chunkIndex: index, id: h.name, index: i, record: entry.decode(r, settings, i) };
    end(r, path);
    index++;
  }
}

/** A file that arrives in pieces (a ReadableStream, or any async iterable of
 * Uint8Array), gathered whole: R27 checks the FORM's size against the whole
 * input and walks every chunk header before the first chunk's content, so no
 * item is known good before the last piece has arrived. */
export async function gather(input: ReadableStream<Uint8Array> | AsyncIterable<Uint8Array>): Promise<Uint8Array> {
  const pieces: Uint8Array[] = [];
  let size = 0;
  if ("getReader" in input) {
    const reader = input.getReader();
    for (let next = await reader.read(); !next.done; next = await reader.read()) {
      pieces.push(next.value);
      size += next.value.length;
    }
  } else {
    for await (const piece of input) {
      pieces.push(piece);
      size += piece.length;
    }
  }
  return joined(pieces, size);
}

// ---------------------------------------------------------------- the stream writer's framing

/** Where a Writer puts its bytes; one with `writeAt` can seek, and gets its sizes patched. */
export interface Sink {
  write(data: Uint8Array): void;
  writeAt?: (at: number, data: Uint8Array) => void;
}

/** A chunk of records' count width and record encoder. */
export interface RecordEncoder<S> {
  countSize: number;
  encode: (out: ByteSink, t: never, s: S) => void;
}

const FLUSH_AT = 1 << 16; // bytes gathered before they go to the sink

/**
 * The stream writer's framing, for settings of type S, chunks of type C and
 * records of type R: the FORM header, chunk headers and record counts,
 * sizes and counts patched where they were not declared (or checked where
 * they were), bytes gathered before they go to the sink.  The codec's Writer
 * says how a chunk is encoded, what settings it makes, and which chunks hold
 * records.
 */
export abstract class FormWriter<S, C, R> {
  private readonly sink: Sink;
  private readonly formSize: number | undefined;
  protected current: S;
  private buf = new ByteSink(FLUSH_AT * 2);
  private flushed = 0;
  private chunks = 0;
  private failed = false;
  private closed = false;
  private open: { encode: (out: ByteSink, t: never, s: S) => void; at: number; count?: number; size?: number; width: number } | null = null;
  private records = 0;

  constructor(sink: Sink, formSize: number | undefined, settings: S, c: Container) {
    if (formSize === undefined && sink.writeAt === undefined) failModel("/", M.writerUnseekableForm()[1]);
    if (formSize !== undefined && !(formSize >= 4 && formSize <= 0xffffffff)) failModel("/", M.writerFormSize()[1]);
    this.sink = sink;
    this.formSize = formSize;
    this.current = settings;
    this.buf.bytes(Uint8Array.from(c.formId));
    this.buf.u32(formSize ?? 0);
    this.buf.bytes(Uint8Array.from(c.formType));
  }

  /** The settings chunk `index` is written in, and every later one (R4). */
  protected abstract chunkSettings(chunk: C, index: number): S;
  /** Append one framed chunk to out; BadModelError at /chunks/index. */
  protected abstract putChunk(out: ByteSink, chunk: C, settings: S, index: number): void;
  /** The count width and record encoder of a chunk of records; undefined for any other ID. */
  protected abstract recordEncoder(chunkId: string): RecordEncoder<S> | undefined;

  get settings(): S {
    return this.current;
  }

  private usable(inRecords: boolean): void {
    if (this.failed || this.closed) failModel("/", M.writerFailed()[1]);
    if (inRecords && this.open === null) failModel("/", M.writerNoChunk()[1]);
    if (!inRecords && this.open !== null) failModel(`/chunks/${this.chunks}`, M.writerChunkOpen()[1]);
  }

  private fail(path: string, message: string): never {
    this.failed = true;
    failModel(path, message);
  }

  private flush(threshold = FLUSH_AT): void {
    if (this.buf.len >= threshold && this.buf.len > 0) {
      this.sink.write(this.buf.view().slice());
      this.flushed += this.buf.len;
      this.buf.truncate(0);
    }
  }

  /** Patch a big-endian value already written: a size, or a count of its schema width. */
  private patch(at: number, value: number, width = 4): void {
    const data = new Uint8Array(width);
    for (let k = 0; k < width; k++) data[k] = Math.floor(value / 2 ** (8 * (width - 1 - k))) & 0xff;
    if (at >= this.flushed) {
      this.buf.buf.set(data, at - this.flushed);
      return;
    }
    this.sink.writeAt!(at, data);
  }

  /** A whole chunk of any kind. */
  chunk(chunk: C): void {
    this.usable(false);
    const index = this.chunks;
    this.current = this.chunkSettings(chunk, index);
    this.putChunk(this.buf, chunk, this.current, index);
    this.chunks++;
    this.flush();
  }

  /** Open a chunk of records: its count and ckSize, or undefined to patch them. */
  begin(chunkId: string, count?: number, size?: number): void {
    this.usable(false);
    const path = `/chunks/${this.chunks}`;
    const entry = this.recordEncoder(chunkId);
    if (entry === undefined) failModel(path, M.notRecords()[1]);
    if ((count === undefined || size === undefined) && this.sink.writeAt === undefined) {
      failModel(path, M.writerUnseekableChunk()[1]);
    }
    const width = entry.countSize;
    const countMax = 2 ** (8 * width) - 1;
    if (size !== undefined && !(size >= 0 && size <= 0xffffffff)) failModel(path, M.writerSizeBeyond()[1]);
    if (count !== undefined && !(count >= 0 && count <= countMax)) failModel(path, M.writerCountBeyond(countMax)[1]);
    this.open = { encode: entry.encode, at: this.flushed + this.buf.len, count, size, width };
    this.records = 0;
    this.buf.bytes(latin1(chunkId));
    this.buf.u32(size ?? 0);
    putInt(this.buf, count ?? 0, width, false, "count");
    this.flush();
  }

  /** One record of the open chunk. */
  record(record: R): void {
    this.usable(true);
    const open = this.open!;
    const path = `/chunks/${this.chunks}`;
    if (open.count !== undefined && this.records >= open.count) failModel(path, M.writerMoreRecords(open.count)[1]);
    const countMax = 2 ** (8 * open.width) - 1;
    if (this.records === countMax) failModel(path, M.writerRecordsMax(countMax)[1]);
    const start = this.buf.len;
    try {
      open.encode(this.buf, record as never, this.current);
    } catch (p) {
      if (p instanceof ModelProblem) {
        this.buf.truncate(start);
        failModel(`${path}/records/${this.records}${p.path}`, p.message);
      }
      throw p;
    }
    this.records++;
    this.flush();
  }

  /** Close the chunk of records: declared values are checked, unknown ones patched. */
  end(): void {
    this.usable(true);
    const open = this.open!;
    const path = `/chunks/${this.chunks}`;
    const size = this.flushed + this.buf.len - open.at - 8;
    if (size > 0xffffffff) this.fail(path, M.chunkTooBig()[1]);
    if (open.size !== undefined && size !== open.size) this.fail(path, M.writerBytesWritten(size, open.size)[1]);
    if (open.count !== undefined && this.records !== open.count) {
      this.fail(path, M.writerRecordsWritten(this.records, open.count)[1]);
    }
    if (open.size === undefined) this.patch(open.at + 4, size);
    if (open.count === undefined) this.patch(open.at + 8, this.records, open.width);
    if (size & 1) this.buf.u8(0);
    this.open = null;
    this.chunks++;
    this.flush();
  }

  /** Finish the FORM and write the last bytes. */
  close(): void {
    if (this.closed) return;
    this.usable(false);
    const size = this.flushed + this.buf.len - 8;
    if (size > 0xffffffff) this.fail("/chunks", M.formTooBig()[1]);
    if (this.formSize !== undefined && size !== this.formSize) this.fail("/chunks", M.writerFormWritten(size, this.formSize)[1]);
    if (this.formSize === undefined) this.patch(4, size);
    this.flush(0);
    this.closed = true;
  }
}
