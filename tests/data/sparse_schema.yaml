# A schema of value kinds OB3D does not have (issue 34): arrays of signed
# 16-bit integers and of floats whose sizes are all fixed, never counted. The
# accelerator emitted its readers for counted arrays of both, which nothing
# called, and its -Werror build failed ('s_i16s' defined but not used).
schema:
  name: SPARSE
  title: A probe
  revision: 1
  errata_level: 1
  version: "1.1"
  history:
    - {version: "1.1", date: "2026-12-17", summary: "first", errata: [R1]}
container: {form_id: FORM, form_type: "SPRS", byte_order: big, pad_to: 2, id_length: 4, doc: "IFF-85."}
types:
  UBYTE: {size: 1, signed: false, doc: "u8"}
  BYTE: {size: 1, signed: true, doc: "i8"}
  UWORD: {size: 2, signed: false, doc: "u16"}
  ULONG: {size: 4, signed: false, doc: "u32"}
  LONG: {size: 4, signed: true, doc: "i32"}
  WORD: {size: 2, signed: true, doc: "i16"}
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
state:
  per: {set_by: {chunk: "8SVX", field: per}, default: 1, doc: "per record"}
  lanes: {set_by: {tag: LANE_Count, field: lanes}, missing: count-mismatch, doc: "lanes"}
errata:
  R1: {title: "Framing", impact: wire, source: "pad", reading: "pad is IFF's"}
enums:
  Opts:
    kind: flags
    type: UBYTE
    doc: "options"
    values:
      - {name: "A", value: 1, doc: "a"}
      - {name: "B", value: 4, doc: "b"}
  Sel:
    kind: enum
    type: BYTE
    doc: "signed enum"
    values:
      - {name: "NEG", value: 0, doc: "n"}
      - {name: "POS", value: 1, doc: "p"}
tag_bases:
  LANE_TagBase: {value: 0x00100000, doc: "lanes"}
reserved_tag_ranges:
  - {name: PRIVATE, from: 0x00A00000, to: 0xFFFFFFFF, doc: "private"}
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
  "8SVX":
    doc: "a chunk whose ID starts with a digit; ULONG count; state from a record field"
    layout: counted
    count: {name: NumThings, type: ULONG}
    record:
      - {name: per, type: UBYTE}
      - {name: opts, type: UBYTE, flags: Opts}
      - {name: sel, type: BYTE, enum: Sel}
      - {name: vals, type: REAL, count: 2}
      - {name: code, type: UBYTE, count: 4, text: true}
      - {name: tags, type: tags, count_type: ULONG}
    tags: [LANE_Count, LANE_Data, LANE_Mark]
  "A-B ":
    doc: "a chunk with odd ID characters and a tag list in a single record"
    layout: single
    record:
      - {name: version, type: LONG}
      - {name: who, type: REAL}
      - {name: tags, type: tags, count_type: UBYTE}
    tags: [LANE_Mark]
tags:
  LANE_Count:
    base: LANE_TagBase
    offset: 0
    value: 0x00100000
    doc: "lanes"
    fields:
      - {name: lanes, type: UWORD}
  LANE_Data:
    base: LANE_TagBase
    offset: 1
    value: 0x00100001
    doc: "data per lane"
    requires_before: LANE_Count
    fields:
      - {name: data, type: WORD, count: 3}
      - {name: idx, type: UWORD, ref: "8SVX"}
  LANE_Mark:
    base: LANE_TagBase
    offset: 2
    value: 0x00100002
    doc: "a mark with no fields"
    fields: []
