# Broken on purpose: a version that is not revision.errata_level
# expect: schema/invalid/version-not-revision-errata.yaml:8:12: /schema/version: version 1.2 is not revision.errata_level (1.1) [version]
schema:
  name: MINI
  title: A minimal schema
  revision: 1
  errata_level: 1
  version: "1.2"
  history:
    - {version: "1.2", date: "2026-12-12", summary: "first", errata: [R1]}
container: {form_id: FORM, form_type: MINI, byte_order: big, pad_to: 2, id_length: 4, doc: "IFF-85."}
types:
  UBYTE: {size: 1, signed: false, doc: "u8"}
  UWORD: {size: 2, signed: false, doc: "u16"}
  ULONG: {size: 4, signed: false, doc: "u32"}
float_variants:
  IEEESINGLE: {encoding: ieee-single, size: 4, doc: "binary32"}
float_kinds:
  FLOAT: {pref: FLOAT, variants: [IEEESINGLE], default: IEEESINGLE, doc: "reals"}
pref:
  chunk: PREF
  field: Prefs
  doc: "lines"
  variables:
    FLOAT: {float_kind: FLOAT, doc: "variant of FLOAT"}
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
  cols: {set_by: {tag: X_Size, field: cols}, default: 3, doc: "colour count"}
errata:
  R1: {title: "Framing", impact: wire, source: "pad", reading: "pad is IFF's"}
enums:
  X_Mode:
    kind: enum
    type: UWORD
    doc: "modes"
    values:
      - {name: "ON", value: 1, doc: "on"}
tag_bases:
  X_TagBase: {value: 0x00010000, doc: "X tags"}
reserved_tag_ranges:
  - {name: PRIVATE, from: 0x000A0000, to: 0xFFFFFFFF, doc: "private"}
chunks:
  PREF:
    doc: "preferences"
    layout: single
    record:
      - {name: preflines, type: UWORD, lines_of: Prefs}
      - {name: prefsize, type: ULONG}
      - {name: Prefs, type: UBYTE, count: prefsize, text: true}
  XCHK:
    doc: "records of tags"
    layout: counted
    count: {name: NumX, type: ULONG}
    record:
      - {name: tags, type: tags, count_type: ULONG}
    tags: [X_Size, X_Colour]
tags:
  X_Size:
    base: X_TagBase
    offset: 0
    value: 0x00010000
    doc: "number of colour components"
    errata: [R1]
    fields:
      - {name: cols, type: UWORD}
  X_Colour:
    base: X_TagBase
    offset: 1
    value: 0x00010001
    doc: "colour components"
    fields:
      - {name: mode, type: UWORD, enum: X_Mode}
      - {name: col, type: FLOAT, count: ctx.cols}
