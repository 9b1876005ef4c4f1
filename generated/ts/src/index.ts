// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
/**
 * FORM OB3D IFF 3-D Object Format (revision 1): the generated TypeScript codec.
 *
 * `decode(bytes)` reads a file into a `Document`; `encode(doc)` writes it back
 * byte for byte; `toJson` / `fromJson` convert to and from the canonical
 * OB3D-JSON text (docs/ob3d-json.md); `stream` decodes one record at a time
 * and `Writer` encodes one record at a time.
 */

export {
  CharString,
  IeeeDouble,
  IeeeExtended,
  IeeeSingle,
  JsonSyntaxError,
  Ob3dError,
  UInt16,
  UInt32,
  UInt8,
  extendedToNumber,
  numberToExtended,
} from "./runtime.js";
export type { FloatValue, Source } from "./runtime.js";
export {
  DEFAULT_SETTINGS,
  Settings,
  Writer,
  chunkSize,
  copy,
  decode,
  encode,
  recordSize,
  settingsOf,
  stream,
  streamFrom,
} from "./codec.js";
export type { AnyRecord, DecodeOptions, StreamChunk, StreamInput, StreamRecord } from "./codec.js";
export type { Sink } from "./container.js";
export { FORMAT, chunkToJson, fromJson, recordToJson, streamToJson, toJson } from "./json.js";
export { Finding, validate } from "./validation.js";
export * from "./schema.js";
export type * from "./model.js";

/** This codec's version: the schema's revision and errata level, and the generator's. */
export const VERSION = "1.41.0";
