// Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
// The message catalog (generator/ob3dgen/catalog/messages.yaml): each function gives
// a decode error's category and words, as every codec writes them.

/** A message of the catalog: its error category and its words. */
export type Message = readonly [category: string, text: string];

function hex8(value: number): string {
  return (value >>> 0).toString(16).padStart(8, "0");
}

/** form-short: The input is shorter than the 12 bytes of a FORM header. */
export function formShort(have: number): Message {
  return ["truncated", `${have} bytes cannot hold a FORM header`];
}

/** form-not-iff: The input does not start with the container's form ID; `start` is its first ID, or ID and type. */
export function formNotIff(start: string): Message {
  return ["bad-form", `not an OB3D file: it starts with ${start}`];
}

/** form-size-small */
export function formSizeSmall(size: number): Message {
  return ["bad-size", `FORM ckSize ${size} cannot hold a form type`];
}

/** form-other-type */
export function formOtherType(found: string): Message {
  return ["bad-form", `not an OB3D file: FORM ${found}`];
}

/** form-size-past */
export function formSizePast(size: number, more: number): Message {
  return ["truncated", `FORM ckSize ${size} claims ${more} bytes more than the input holds`];
}

/** form-trailing */
export function formTrailing(extra: number): Message {
  return ["bad-size", `${extra} bytes after the FORM`];
}

/** chunk-stray */
export function chunkStray(extra: number): Message {
  return ["bad-size", `${extra} stray bytes cannot hold a chunk header`];
}

/** chunk-size-past */
export function chunkSizePast(id: string, size: number): Message {
  return ["bad-size", `chunk ${id} ckSize ${size} runs past the FORM's end`];
}

/** chunk-pad-missing */
export function chunkPadMissing(id: string): Message {
  return ["bad-size", `chunk ${id}: its pad byte is missing at the FORM's end`];
}

/** pref-second: At most one PREF chunk stands in a FORM; the second is refused wherever it stands. */
export function prefSecond(): Message {
  return ["bad-pref", `a second PREF chunk (R4)`];
}

/** records-leftover */
export function recordsLeftover(extra: number): Message {
  return ["leftover-bytes", `${extra} bytes after the chunk's last record (R13)`];
}

/** tag-unknown */
export function tagUnknown(value: number, record: number): Message {
  return ["unknown-tag", `tag 0x${hex8(value)} in record ${record} is not defined by the schema (R17)`];
}

/** short */
export function short(need: number, left: number): Message {
  return ["truncated", `${need} bytes needed, ${left} left in the chunk`];
}

/** count-too-large: A count whose elements cannot fit in what is left, refused before anything is allocated (R28). */
export function countTooLarge(what: string, n: number, need: number, left: number): Message {
  return ["too-large", `${what} ${n} needs at least ${need} bytes, ${left} left`];
}

/** text-too-large */
export function textTooLarge(n: number, left: number): Message {
  return ["too-large", `text of ${n} bytes, ${left} left in the chunk`];
}

/** lines-no-newline */
export function linesNoNewline(): Message {
  return ["count-mismatch", `the text does not end in a newline (R12)`];
}

/** lines-count */
export function linesCount(declared: number, lines: number): Message {
  return ["count-mismatch", `${declared} lines declared, the text has ${lines} (R12)`];
}

/** state-unknown: A size read from record state that nothing in the record set (its category is the state variable's `missing`). */
export function stateUnknown(category: string, tag: string, variable: string): Message {
  return [category, `${tag}: ${variable} is unknown here (R18)`];
}

/** model-multiple: An array sized by `n * factor` whose length is not a multiple of the factor. */
export function modelMultiple(factor: number): Message {
  return ["bad-model", `length must be a multiple of ${factor}`];
}

/** model-too-long */
export function modelTooLong(int_type: string): Message {
  return ["bad-model", `too long for its ${int_type} length`];
}

/** model-parallel: A later array of those one length sizes, whose length disagrees with the first's. */
export function modelParallel(n: number, first: string): Message {
  return ["bad-model", `length must be ${n} to match "${first}"`];
}

/** model-size-rule */
export function modelSizeRule(have: number, want: number): Message {
  return ["bad-model", `holds ${have} elements where its size rule gives ${want} (R18)`];
}

/** model-no-newline */
export function modelNoNewline(): Message {
  return ["bad-model", `text must end in a newline (R12)`];
}

/** model-too-many-lines */
export function modelTooManyLines(): Message {
  return ["bad-model", `too many lines`];
}

/** model-int-range: An integer too wide for its field; `kind` is signed or unsigned. */
export function modelIntRange(value: number, bits: number, kind: string): Message {
  return ["bad-model", `${value} does not fit in ${bits} bits ${kind}`];
}

/** model-float-variant: A float value of one encoding where the PREF settings choose another (R6); both are encoding names (ieee-single, charstring, ...). */
export function modelFloatVariant(found: string, variant: string): Message {
  return ["bad-model", `a ${found} value where PREF says ${variant}`];
}

/** model-float-range: A float value's bits, or a whole-number variant's value, too wide for its encoding. */
export function modelFloatRange(encoding: string): Message {
  return ["bad-model", `a ${encoding} value out of range`];
}

/** model-charstring-long */
export function modelCharstringLong(): Message {
  return ["bad-model", `a CHARSTRING longer than 65535 bytes`];
}

/** pref-variant: A PREF line that names no variant of its kind; `value` is quoted by the show rule, `allowed` lists the variants, comma-separated. A document's PREF chunk gets the same words as a bad-model line. */
export function prefVariant(setting: string, value: string, allowed: string): Message {
  return ["bad-pref", `${setting}=${value} is not one of ${allowed} (R6)`];
}

/** json-syntax: The text is not JSON as OB3D-JSON reads it; `what` is one of the phrases below, `at` the byte offset docs/ob3d-json.md gives for it. */
export function jsonSyntax(what: string, at: number): Message {
  return ["bad-model", `not JSON: ${what} at byte ${at}`];
}

/** json-expected-object */
export function jsonExpectedObject(): Message {
  return ["bad-model", `expected an object`];
}

/** json-missing-key: The first key missing from an object, in schema order. */
export function jsonMissingKey(key: string): Message {
  return ["bad-model", `missing key "${key}"`];
}

/** json-unexpected-keys */
export function jsonUnexpectedKeys(): Message {
  return ["bad-model", `unexpected keys in the object`];
}

/** json-expected-int */
export function jsonExpectedInt(lo: number, hi: number): Message {
  return ["bad-model", `expected an integer ${lo}..${hi}`];
}

/** json-expected-string */
export function jsonExpectedString(): Message {
  return ["bad-model", `expected a string`];
}

/** json-expected-list */
export function jsonExpectedList(): Message {
  return ["bad-model", `expected a list`];
}

/** json-expected-hex */
export function jsonExpectedHex(digits: number, encoding: string): Message {
  return ["bad-model", `expected ${digits} lower-case hex digits for ${encoding}`];
}

/** json-expected-charstring */
export function jsonExpectedCharstring(): Message {
  return ["bad-model", `expected a string for a CHARSTRING`];
}

/** json-tag-object */
export function jsonTagObject(): Message {
  return ["bad-model", `a tag is an object with a "tag" name`];
}

/** json-tag-undefined */
export function jsonTagUndefined(name: string): Message {
  return ["bad-model", `tag '${name}' is not defined by the schema`];
}

/** json-tag-extension: A tag of an extension whose "extension" key is missing or names another. */
export function jsonTagExtension(name: string, extension: string): Message {
  return ["bad-model", `${name} comes from extension ${extension}`];
}

/** json-chunk-object */
export function jsonChunkObject(): Message {
  return ["bad-model", `a chunk is an object with a string "id"`];
}

/** json-chunk-id */
export function jsonChunkId(): Message {
  return ["bad-model", `a chunk ID is four characters`];
}

/** json-raw-hex */
export function jsonRawHex(): Message {
  return ["bad-model", `raw is an even number of lower-case hex digits`];
}

/** json-chunk-undefined */
export function jsonChunkUndefined(id: string): Message {
  return ["bad-model", `chunk '${id}' is not defined by the schema; unknown chunks carry "raw"`];
}

/** json-format */
export function jsonFormat(format: string): Message {
  return ["bad-model", `format must be '${format}'`];
}

/** chunk-too-big */
export function chunkTooBig(): Message {
  return ["bad-model", `a chunk larger than 4 GiB cannot be framed`];
}

/** form-too-big */
export function formTooBig(): Message {
  return ["bad-model", `a FORM larger than 4 GiB cannot be framed`];
}

/** not-records: A record-by-record write of a chunk kind that holds no records. */
export function notRecords(): Message {
  return ["bad-model", `not a chunk of records`];
}

/** writer-form-size */
export function writerFormSize(): Message {
  return ["bad-model", `a FORM size must be 4 .. 2^32-1`];
}

/** writer-unseekable-form */
export function writerUnseekableForm(): Message {
  return ["bad-model", `a sink that cannot seek needs the FORM size beforehand`];
}

/** writer-unseekable-chunk */
export function writerUnseekableChunk(): Message {
  return ["bad-model", `a sink that cannot seek needs the chunk's size and count beforehand`];
}

/** writer-size-beyond */
export function writerSizeBeyond(): Message {
  return ["bad-model", `a declared size beyond 2^32-1`];
}

/** writer-count-beyond */
export function writerCountBeyond(max: number): Message {
  return ["bad-model", `a declared count beyond ${max}, what the count field holds`];
}

/** writer-failed: A call on a writer after one of its calls failed (what it wrote is not a whole FORM), or after it was closed. */
export function writerFailed(): Message {
  return ["bad-model", `the writer has failed or is closed`];
}

/** writer-no-chunk */
export function writerNoChunk(): Message {
  return ["bad-model", `no chunk of records is open`];
}

/** writer-chunk-open */
export function writerChunkOpen(): Message {
  return ["bad-model", `the chunk of records is still open`];
}

/** writer-more-records */
export function writerMoreRecords(declared: number): Message {
  return ["bad-model", `more records than the ${declared} declared`];
}

/** writer-records-max */
export function writerRecordsMax(max: number): Message {
  return ["bad-model", `a chunk holds at most ${max} records`];
}

/** writer-bytes-written */
export function writerBytesWritten(written: number, declared: number): Message {
  return ["bad-model", `${written} bytes written, ${declared} declared`];
}

/** writer-records-written */
export function writerRecordsWritten(written: number, declared: number): Message {
  return ["bad-model", `${written} records written, ${declared} declared`];
}

/** writer-form-written */
export function writerFormWritten(written: number, declared: number): Message {
  return ["bad-model", `${written} FORM bytes written, ${declared} declared`];
}

/** writer-pref-differs: A PREF chunk written after chunks whose floats were written with other settings; `opener` names the target's writer constructor. */
export function writerPrefDiffers(opener: string): Message {
  return ["bad-model", `PREF's settings differ from those the chunks before it were written with (R4): give them to ${opener}`];
}

/** source-failed */
export function sourceFailed(): Message {
  return ["io-error", `the source ended or failed while reading`];
}

/** spool-unseekable */
export function spoolUnseekable(): Message {
  return ["io-error", `cannot spool a stream that cannot seek`];
}

// The phrases json-syntax's `what` is one of.
export const P_UNEXPECTED_END = "an unexpected end";
export const P_NESTING_TOO_DEEP = "nesting too deep";
export const P_UNEXPECTED_CHARACTER = "an unexpected character";
export const P_KEY_NOT_STRING = "an object key that is not a string";
export const P_MISSING_COLON = "a missing ':'";
export const P_MISSING_COMMA_OBJECT = "a missing ',' or '}'";
export const P_MISSING_COMMA_ARRAY = "a missing ',' or ']'";
export const P_DUPLICATE_KEY = "a duplicate key";
export const P_UNTERMINATED_STRING = "an unterminated string";
export const P_BAD_U_ESCAPE = "a bad \\u escape";
export const P_OUTSIDE_LATIN1 = "a character outside ISO-8859-1 (R9)";
export const P_BAD_ESCAPE = "a bad escape";
export const P_CONTROL_CHARACTER = "a control character in a string";
export const P_BAD_UTF8 = "bad UTF-8";
export const P_BAD_NUMBER = "a bad number";
export const P_LEADING_ZERO = "a number with a leading zero";
export const P_NON_INTEGER = "a non-integer number, which OB3D-JSON never holds";
export const P_INTEGER_RANGE = "an integer out of range";
export const P_TEXT_AFTER = "text after the value";
