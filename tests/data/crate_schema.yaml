# A second schema, of a made-up IFF format (FORM CRAT), that the generator
# must take the whole way: schema check, generate, build, round trips and the
# differential properties over every target.  It uses what OB3D does not, or
# not everywhere: record counts and tag counts of one and two bytes (and of
# different widths in different chunks), signed fields, 2-D fields, every
# float encoding, state with and without a default, text with a length, one
# length sizing parallel arrays (with different factors, one of them text).
schema:
  name: CRAT
  title: A crate of boxes and paths (a test format)
  revision: 1
  errata_level: 1
  version: "1.1"
  history:
    - {version: "1.1", date: "2026-12-17", summary: "first", errata: [R1]}
container: {form_id: FORM, form_type: CRAT, byte_order: big, pad_to: 2, id_length: 4, doc: "IFF-85."}
types:
  UBYTE: {size: 1, signed: false, doc: "u8"}
  UWORD: {size: 2, signed: false, doc: "u16"}
  WORD: {size: 2, signed: true, doc: "i16"}
  ULONG: {size: 4, signed: false, doc: "u32"}
  LONG: {size: 4, signed: true, doc: "i32"}
float_variants:
  IEEESINGLE: {encoding: ieee-single, size: 4, doc: "binary32"}
  IEEEDOUBLE: {encoding: ieee-double, size: 8, doc: "binary64"}
  IEEEEXTENDED: {encoding: m68k-extended, size: 12, doc: "68881 extended"}
  CHARSTRING: {encoding: charstring, length_type: UWORD, doc: "decimal text"}
  UBYTE: {encoding: uint8, size: 1, doc: "n / SCALE"}
  UWORDINT: {encoding: uint16, size: 2, doc: "n / SCALE"}
  ULONGINT: {encoding: uint32, size: 4, doc: "n / SCALE"}
float_kinds:
  COORD: {pref: COORD, variants: [IEEESINGLE, IEEEDOUBLE, IEEEEXTENDED, CHARSTRING], default: IEEEDOUBLE, doc: "lengths"}
  LEVEL: {pref: LEVEL, variants: [IEEESINGLE, UBYTE, UWORDINT, ULONGINT], default: UBYTE, divisor: SCALE, doc: "levels"}
pref:
  chunk: PREF
  field: Prefs
  doc: "lines"
  variables:
    COORD: {float_kind: COORD, doc: "variant of COORD"}
    LEVEL: {float_kind: LEVEL, doc: "variant of LEVEL"}
    SCALE: {value_type: number, default: "255", doc: "divisor of integer LEVELs"}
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
  width: {set_by: {tag: BOX_Width, field: width}, default: 2, doc: "offsets per box: the last BOX_Width before, else 2"}
  npts: {set_by: {tag: PATH_Points, field: numpts}, missing: count-mismatch, doc: "points of the last PATH_Points before"}
errata:
  R1: {title: "Framing", impact: wire, source: "pad", reading: "pad is IFF's"}
enums:
  PATH_Kind:
    kind: enum
    type: UWORD
    doc: "kinds of path"
    values:
      - {name: "OPEN", value: 0, doc: "open"}
      - {name: "CLOSED", value: 1, doc: "closed"}
tag_bases:
  BOX_TagBase: {value: 0x00010000, doc: "box tags"}
  PATH_TagBase: {value: 0x00020000, doc: "path tags"}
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
  HEAD:
    doc: "a header: a signed version and a title"
    layout: single
    record:
      - {name: version, type: LONG}
      - {name: titlelen, type: UBYTE}
      - {name: title, type: UBYTE, count: titlelen, text: true}
  BOXS:
    doc: "boxes: a UWORD record count, a UBYTE tag count"
    layout: counted
    count: {name: NumBoxes, type: UWORD}
    record:
      - {name: tags, type: tags, count_type: UBYTE}
    tags: [BOX_Width, BOX_Offsets, BOX_Grid, BOX_Name, BOX_Level]
  PATH:
    doc: "paths: a UBYTE record count, signed fields, a UWORD tag count"
    layout: counted
    count: {name: NumPaths, type: UBYTE}
    record:
      - {name: kind, type: UWORD, enum: PATH_Kind}
      - {name: depth, type: WORD}
      - {name: tags, type: tags, count_type: UWORD}
    tags: [PATH_Points, PATH_Weights, BOX_Level, PATH_Marks]
tags:
  BOX_Width:
    base: BOX_TagBase
    offset: 0
    value: 0x00010000
    doc: "offsets per box"
    fields:
      - {name: width, type: UWORD}
  BOX_Offsets:
    base: BOX_TagBase
    offset: 1
    value: 0x00010001
    doc: "signed offsets, as many as the width (state with a default)"
    fields:
      - {name: offsets, type: LONG, count: ctx.width}
  BOX_Grid:
    base: BOX_TagBase
    offset: 2
    value: 0x00010002
    doc: "a 3 x 2 grid of signed cells and its corner"
    fields:
      - {name: cells, type: WORD, count: 6, shape: [3, 2]}
      - {name: corner, type: COORD, count: 2}
  BOX_Name:
    base: BOX_TagBase
    offset: 3
    value: 0x00010003
    doc: "a name"
    fields:
      - {name: namelen, type: UWORD}
      - {name: name, type: UBYTE, count: namelen, text: true}
  BOX_Level:
    base: BOX_TagBase
    offset: 4
    value: 0x00010004
    doc: "a level"
    fields:
      - {name: level, type: LEVEL}
  PATH_Points:
    base: PATH_TagBase
    offset: 0
    value: 0x00020000
    doc: "points, three coordinates each (a 2-D field sized by a field)"
    fields:
      - {name: numpts, type: UWORD}
      - {name: points, type: COORD, count: "numpts * 3", shape: [numpts, 3]}
  PATH_Weights:
    base: PATH_TagBase
    offset: 1
    value: 0x00020001
    doc: "a weight per point (state without a default)"
    fields:
      - {name: weights, type: LEVEL, count: ctx.npts}
  PATH_Marks:
    base: PATH_TagBase
    offset: 2
    value: 0x00020002
    doc: "marks: one length for parallel arrays (a position pair, a code and a letter per mark)"
    fields:
      - {name: nummarks, type: UBYTE}
      - {name: at, type: WORD, count: "nummarks * 2", shape: [nummarks, 2]}
      - {name: codes, type: ULONG, count: nummarks}
      - {name: letters, type: UBYTE, count: nummarks, text: true}
