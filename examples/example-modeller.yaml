# AN EXAMPLE, NOT PART OF OB3D.
#
# A made-up program, "Example Modeller", owns the tag range 0x000C0000..
# 0x000C0FFF (inside the spec's reserved "xxxxxx_TagBase" range for other
# program-specific tags) and describes its tags here in exactly the language
# of schema/ob3d.yaml.  See docs/extensions.md.
#
#   ob3d generate --extension examples/example-modeller.yaml --out build/example-modeller
extension:
  name: EXAMPLE-MODELLER
  title: Example Modeller tags (an example extension, not part of OB3D)
  version: "1.0"
  doc: >-
    Private tags of an imaginary program, to show how a program that owns a
    tag range describes it once and gets codecs, tests and docs that know it.
  range: {from: 0x000C0000, to: 0x000C0FFF}

tag_bases:
  EXMOD_TagBase: {value: 0x000C0000, doc: "Example Modeller's private tags."}

# An extension's own enums and flag sets, named in its fields as the base's are.
enums:
  EXMOD_MarkerFlags:
    kind: flags
    type: UWORD
    doc: "how the editor shows a marker"
    values:
      - {name: EXMOD_SHOWN, value: 0x0001, doc: "drawn in the viewport"}
      - {name: EXMOD_LOCKED, value: 0x0002, doc: "cannot be moved"}

tags:
  # A fixed layout.
  EXMOD_Marker:
    base: EXMOD_TagBase
    offset: 0
    value: 0x000C0000
    doc: "an editor marker: its id and display flags"
    fields:
      - {name: id, type: ULONG}
      - {name: flags, type: UWORD, flags: EXMOD_MarkerFlags}
  # A counted array: its length field is written from the data (R13).
  EXMOD_Samples:
    base: EXMOD_TagBase
    offset: 1
    value: 0x000C0001
    doc: "sampled values along a path"
    fields:
      - {name: count, type: UWORD}
      - {name: samples, type: FLOAT, count: count}
  # A float kind sized by record state: one ATTFLOAT per colour component (R18).
  EXMOD_Tint:
    base: EXMOD_TagBase
    offset: 2
    value: 0x000C0002
    doc: "a tint applied in the editor, one component per colour component"
    fields:
      - {name: tint, type: ATTFLOAT, count: ctx.cols}
  # Text.
  EXMOD_Label:
    base: EXMOD_TagBase
    offset: 3
    value: 0x000C0003
    doc: "a label shown beside the entity"
    fields:
      - {name: namelen, type: UWORD}
      - {name: label, type: UBYTE, count: namelen, text: true}

# A chunk of its own, and its tags allowed in chunks of the base schema.
chunks:
  EXMD:
    doc: "Example Modeller's editor state: one record per view."
    layout: counted
    count: {name: NumViews, type: ULONG}
    record:
      - {name: tags, type: tags, count_type: ULONG}
    tags: [EXMOD_Marker, EXMOD_Label]

allow:
  VERT: [EXMOD_Marker, EXMOD_Label]
  HIER: [EXMOD_Marker, EXMOD_Samples, EXMOD_Label]
  ATTR: [EXMOD_Tint]
