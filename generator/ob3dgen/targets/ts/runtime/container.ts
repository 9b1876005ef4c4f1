/**
 * The IFF container walk: the FORM header, every chunk header and the one
 * settings chunk (R27), the same for whole decoding and for streaming.
 *
 * Hand-written and format-agnostic: what the schema decides of its
 * container (the FORM's ID and type, the settings chunk's ID) comes in a
 * `Container`; the messages are the catalog's, as in every codec.
 */
import * as M from "./messages.js";
import { type Source, describeId, failWith } from "./runtime.js";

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
