# A schema with no chunk of records (issue 34: any schema the loader accepts
# generates and builds every target): every chunk is a single record, so the
# record types, the record decoders' tables and the stream reader's records
# are all empty. TypeScript's AnyRecord, the union of the record types, was
# rendered as `export type AnyRecord = ;`, which is not TypeScript.
schema:
  name: SINGLE
  title: A probe
  revision: 1
  errata_level: 1
  version: "1.1"
  history:
    - {version: "1.1", date: "2026-12-17", summary: "first", errata: [R1]}
container: {form_id: FORM, form_type: "SGL ", byte_order: big, pad_to: 2, id_length: 4, doc: "IFF-85."}
types:
  UBYTE: {size: 1, signed: false, doc: "u8"}
  BYTE: {size: 1, signed: true, doc: "i8"}
  UWORD: {size: 2, signed: false, doc: "u16"}
  ULONG: {size: 4, signed: false, doc: "u32"}
  LONG: {size: 4, signed: true, doc: "i32"}
float_variants:
  SINGLE: {encoding: ieee-single, size: 4, doc: "binary32"}
  TEXTNUM: {encoding: charstring, length_type: UWORD, doc: "decimal text"}
  EXT: {encoding: m68k-extended, size: 12, doc: "ext"}
float_kinds:
  REAL: {pref: REAL, variants: [SINGLE, TEXTNUM, EXT], default: TEXTNUM, doc: "reals"}
pref:
  chunk: "CFG "
  field: text
  doc: "lines"
  variables:
    REAL: {float_kind: REAL, doc: "variant"}
    MODE: {values: [FAST, SLOW], default: FAST, doc: "a mode"}
errors:
  truncated: {phase: decode, doc: "t"}
  bad-size: {phase: decode, doc: "s"}
  bad-form: {phase: decode, doc: "f"}
  bad-pref: {phase: decode, doc: "p"}
  unknown-tag: {phase: decode, doc: "u"}
  count-mismatch: {phase: decode, doc: "c"}
  leftover-bytes: {phase: decode, doc: "l"}
  too-large: {phase: decode, doc: "L"}
  bad-model: {phase: encode, doc: "m"}
  io-error: {phase: io, doc: "i"}
state: {}
errata:
  R1: {title: "Framing", impact: wire, source: "pad", reading: "pad is IFF's"}
enums: {}
tag_bases:
  ONE_TagBase: {value: 0x00100000, doc: "one"}
reserved_tag_ranges: []
chunks:
  "CFG ":
    doc: "preferences"
    layout: single
    presence: optional
    max_occurs: 1
    max_occurs_error: bad-pref
    position: first
    record:
      - {name: nlines, type: UWORD, lines_of: text}
      - {name: size, type: UBYTE}
      - {name: text, type: UBYTE, count: size, text: true}
  "ONE ":
    doc: "one number"
    layout: single
    record:
      - {name: n, type: ULONG}
      - {name: tags, type: tags, count_type: ULONG}
    tags: [ONE_Mark]
tags:
  ONE_Mark:
    base: ONE_TagBase
    offset: 0
    value: 0x00100000
    doc: "a mark no chunk lists"
    fields: []
