# FORM OB3D revision 1: the machine-readable schema.
#
# This file is the single source of truth of the ob3d toolkit: the codecs,
# the conformance strategies and the HTML reference are generated from it.
# It describes ../shared/spec/ob3d-rev1.txt as read through RESOLUTIONS.md
# (R1..R26) and our own errata R27.. for the gaps those leave.
#
# How to read it:
#   * `types` are the IFF integer types, all big-endian (R1, R5).
#   * `float_kinds` are the four float kinds; each is sized by a PREF
#     variable naming one of its `variants` (R6).
#   * `chunks` give each chunk's record layout field by field.  A chunk
#     of layout `counted` starts with its record count; `single` is one
#     record with no count.  A field of type `tags` is `ULONG numtags`
#     followed by that many tags.
#   * `tags` give every tag's 32-bit value (base + offset, R15) and its
#     data fields in file order.  The tag's bytes are the ULONG value
#     followed by the fields, with no padding (R2).
#   * `count` says how many elements an array field holds: a number, an
#     earlier integer field of the same tag or record (that field is then
#     written from the array's length, R13), or an expression over
#     record state (`ctx.cols`, R18).  See `expressions` below.
schema:
  name: OB3D
  title: FORM OB3D IFF 3-D Object Format
  revision: 1
  errata_level: 41
  version: "1.41"
  source: ob3d-rev1.txt
  attribution: "Copyright (c) Hyperion Entertainment and contributors. FORM OB3D (revision 1), by Roberto Speranza."
  resolutions: RESOLUTIONS.md
  # Who publishes the generated packages, and where: every package's metadata
  # says it.  The project has no public home yet; these are where it will be.
  publisher:
    authors: ["the ob3d toolkit authors"]
    homepage: https://github.com/ob3d-toolkit/ob3d
    repository: https://github.com/ob3d-toolkit/ob3d
    issues: https://github.com/ob3d-toolkit/ob3d/issues
  history:
    - version: "1.31"
      date: "2026-12-12"
      summary: >-
        First machine-readable schema: revision 1 of the source text with
        R1..R26 of RESOLUTIONS.md and the toolkit's own errata R27..R31.
      errata: [R1, R2, R3, R4, R4a, R5, R6, R7, R8, R9, R10, R11, R12, R13,
               R14, R15, R16, R17, R18, R19, R20, R21, R22, R23, R24, R25,
               R26, R27, R28, R29, R30, R31]
    - version: "1.32"
      date: "2026-12-17"
      summary: >-
        R32: a file the system cannot read or write is an io-error, never a
        format category; the io-error category joins the error table.
      errata: [R32]
    - version: "1.36"
      date: "2026-12-20"
      summary: >-
        R33..R36, meaning only (no byte changes): how a hierarchy node places
        what stands in it, which attribute a polygon uses and material parts,
        clones as instances, keyframed placements and cameras; the roles the
        converters carry materials, placements, clones, keyframes and cameras
        through.
      errata: [R33, R34, R35, R36]
    - version: "1.37"
      date: "2026-12-20"
      summary: >-
        R37, meaning only: the steps of the reserved spline bases, so that
        the cubic-spline point count rule (R23) is data every validator checks.
      errata: [R37]
    - version: "1.38"
      date: "2026-12-24"
      summary: >-
        R38, meaning only: TIMEBASE and ATTBASE, where written, are positive
        numbers, a rule every validator checks.
      errata: [R38]
    - version: "1.39"
      date: "2026-12-25"
      summary: >-
        R39, meaning only (no byte changes): the names of the enum
        members the source gives only as numbers (HIER_LampType,
        PRIM_PolySmoothing, SBAS_BasisNumber) are the schema's, marked
        names: ours, and the reference says so.
      errata: [R39]
    - version: "1.40"
      date: "2026-12-25"
      summary: >-
        R40, meaning only (no byte changes): a file's world is +Y up, as
        glTF's; a program whose world is another, such as Blender's +Z
        up, turns it by a signed permutation of the coordinates.
      errata: [R40]
    - version: "1.41"
      date: "2026-12-25"
      summary: >-
        R41, meaning only (no byte changes): a time in FRAMES is (t -
        STARTFRAME) / FRAMERATE seconds and an angle in DEGREES pi/180
        radians, said as each PREF unit variable's scales (units:); the
        edge-points role, which carries EDGE records to the converters
        and the Blender extension.
      errata: [R41]

roles:
  # Where OB3D carries the 3-D facts the converters (ob3d convert) read and
  # write. Meaning only; docs/convert.md says what each format maps to them.
  vertex-position: {chunk: VERT, tag: VERT_Position, field: position, doc: "a vertex's position"}
  polygon-points: {chunk: PRIM, tag: PRIM_Points, field: points, doc: "a polygon's vertices, in order"}
  polygon-node: {chunk: PRIM, tag: OB3D_Parent, field: parent, doc: "the hierarchy node a polygon belongs to"}
  node-name: {chunk: HIER, tag: OB3D_Name, field: name, doc: "a hierarchy node's name (an OBJ object or group)"}
  node-parent: {chunk: HIER, tag: OB3D_Parent, field: parent, doc: "a hierarchy node's parent node"}
  node-kind: {chunk: HIER, tag: HIER_Type, field: type, value: HT_OBJECT, doc: "a node that holds geometry"}
  # A node's placement in its parent's space (R33), and what stands in it.
  vertex-node: {chunk: VERT, tag: OB3D_Parent, field: parent, doc: "the hierarchy node whose space a vertex stands in (R33)"}
  edge-points: {chunk: EDGE, field: points, doc: "an edge's two vertices (a wireframe's line): a field of the record itself"}
  node-origin: {chunk: HIER, tag: HIER_LocalOrigin, field: locorig, doc: "where a node's origin is in its parent's space (R33)"}
  node-axes: {chunk: HIER, tag: HIER_Axes, field: axes, doc: "a node's X, Y and Z axes in its parent's space, one per row (R33)"}
  node-size: {chunk: HIER, tag: HIER_Size, field: size, doc: "the length of each of a node's axes (R33)"}
  node-clone: {chunk: HIER, tag: OB3D_Clone, field: clone, doc: "the node whose own polygons a node draws in its own space (R35)"}
  node-texture: {chunk: HIER, tag: OB3D_Texture, field: texture, doc: "the texture, and through it the attribute, of a node's polygons (R34)"}
  node-keyframe: {chunk: HIER, tag: OB3D_TimeStamp, field: timestamp, unit: SECONDS, doc: "the time of a node's keyframe: the placement tags after it (R21, R36)"}
  node-interpolation: {chunk: HIER, tag: OB3D_Interpolation, field: status, value: LINEAR, doc: "how a node's keyframes are interpolated (R36)"}
  # Materials (R34): a texture names its attribute; an attribute is a material.
  texture-name: {chunk: TXTR, field: name, doc: "a texture's name (an OBJ or glTF material's): a field of the record itself"}
  texture-attribute: {chunk: TXTR, tag: TXTR_Default, field: attindex, doc: "the attribute a texture starts from: the material's colours"}
  texture-image: {chunk: TXTR, tag: TXTR_BitMap, field: name, doc: "the image file of a texture (an OBJ map_Kd, a glTF base colour texture)"}
  attribute-name: {chunk: ATTR, tag: OB3D_Name, field: name, doc: "a material's name"}
  attribute-diffuse: {chunk: ATTR, tag: ATTR_Diffuse, field: diffuse, doc: "diffuse colour (OBJ Kd, glTF base colour)"}
  attribute-ambient: {chunk: ATTR, tag: ATTR_Ambient, field: ambient, doc: "ambient colour (OBJ Ka)"}
  attribute-specular: {chunk: ATTR, tag: ATTR_HighlightColour, field: highlight, doc: "specular highlight colour (OBJ Ks)"}
  attribute-transmit: {chunk: ATTR, tag: ATTR_Transmit, field: transmit, doc: "transmitted colour (OBJ Tf)"}
  attribute-emission: {chunk: ATTR, tag: ATTR_Illumin, field: illumin, doc: "emitted colour (OBJ Ke, glTF emissive)"}
  attribute-opacity: {chunk: ATTR, tag: ATTR_Opacity, field: opacity, doc: "opacity (OBJ d or 1 - Tr, glTF base colour alpha)"}
  attribute-refraction: {chunk: ATTR, tag: ATTR_IndexRefract, field: indexref, doc: "index of refraction (OBJ Ni), the same for every colour component"}
  attribute-phong-percent: {chunk: ATTR, tag: ATTR_PhongHighLight, field: phongpercent, doc: "the Phong highlight's strength (1 from OBJ: its colour is Ks)"}
  attribute-phong-size: {chunk: ATTR, tag: ATTR_PhongHighLight, field: phongsize, doc: "the Phong highlight's exponent (OBJ Ns)"}
  attribute-metallic: {chunk: ATTR, tag: ATTR_SpecHighLight, field: specularpercent, doc: "glTF metallic factor"}
  attribute-roughness: {chunk: ATTR, tag: ATTR_SpecHighLight, field: roughness, doc: "glTF roughness factor"}
  # Cameras (R36)
  camera-node: {chunk: OBSV, tag: OBSV_ObserverHierarchy, field: index, doc: "the node a camera stands at, looking along its -Z axis (R36)"}
  camera-fov: {chunk: OBSV, tag: OBSV_FieldofView, field: fieldofview, unit: RADIANS, doc: "a camera's vertical field of view (glTF yfov)"}
  camera-medium-width: {chunk: OBSV, tag: OBSV_RecordingMedium, field: recwidth, doc: "the width of a camera's picture, over its height: its aspect ratio"}
  camera-medium-height: {chunk: OBSV, tag: OBSV_RecordingMedium, field: recheight, doc: "the height of a camera's picture (1 for a glTF aspect ratio)"}

naming:
  # OBSV_FieldofView's capitals do not say where its words end; identifiers
  # spell it obsv_field_of_view, ObsvFieldOfView, OB3D_OBSV_FIELD_OF_VIEW.
  words: {FieldofView: "Field of View"}

expressions:
  doc: >-
    Counts are written in a small language: integer literals, names, `+`
    and `*`, and parentheses.  A bare name is an earlier integer field of
    the same tag or record; it may be used alone or multiplied by a
    literal, and it is then a structural length written from the array
    (R13).  `ctx.NAME` is a record state variable declared under `state`.

container:
  form_id: FORM
  form_type: OB3D
  byte_order: big
  header: "ID[4] ULONG ckSize"
  pad_to: 2
  id_length: 4
  doc: >-
    An OB3D file is an IFF-85 FORM: the four bytes `FORM`, a ULONG ckSize,
    the form type `OB3D`, then chunks.  Each chunk is a four-character ID,
    a ULONG ckSize and ckSize data bytes, followed by one pad byte when
    ckSize is odd.  ckSize never counts the pad byte.
  source: "struct FORMstruct { ULONG ID; ULONG Size; } OB3D"
  errata: [R1, R2, R3, R4, R4a, R24, R25, R27, R32]

types:
  UBYTE: {size: 1, signed: false, doc: "8-bit unsigned integer."}
  UWORD: {size: 2, signed: false, doc: "16-bit unsigned integer, big-endian."}
  WORD:  {size: 2, signed: true,  doc: "16-bit two's-complement integer, big-endian."}
  ULONG: {size: 4, signed: false, doc: "32-bit unsigned integer, big-endian."}
  LONG:  {size: 4, signed: true,  doc: "32-bit two's-complement integer, big-endian."}
  BOOL:
    size: 2
    signed: true
    doc: >-
      Amiga `exec/types.h` BOOL, a 16-bit short: 0 is false, any other
      value is true and is kept as written.
    errata: [R5]

float_variants:
  IEEESINGLE:
    encoding: ieee-single
    size: 4
    doc: "IEEE 754 binary32, big-endian (32 bit)."
  IEEEDOUBLE:
    encoding: ieee-double
    size: 8
    doc: "IEEE 754 binary64, big-endian (64 bit)."
  IEEEEXTENDED:
    encoding: m68k-extended
    size: 12
    doc: >-
      Motorola 68881/68882 extended precision (96 bit): sign bit, 15-bit
      exponent biased by 16383, 16 spare bits written as zero, 64-bit
      mantissa with an explicit integer bit.  "This is supported by the
      MC6888x FPUs. Manx's m.lib supports this format as a long double."
    errata: [R7]
  CHARSTRING:
    encoding: charstring
    length_type: UWORD
    doc: >-
      "length (UWORD) + length characters (not null terminated)": the
      number written in ASCII decimal, C strtod style.
    errata: [R8]
  UBYTE:
    encoding: uint8
    size: 1
    doc: "An 8-bit unsigned integer n meaning n / divisor."
    errata: [R12]
  UWORDINT:
    encoding: uint16
    size: 2
    doc: "A 16-bit unsigned integer n meaning n / divisor."
  ULONGINT:
    encoding: uint32
    size: 4
    doc: "A 32-bit unsigned integer n meaning n / divisor."

float_kinds:
  COORFLOAT:
    pref: COORFLOAT
    variants: [IEEESINGLE, IEEEDOUBLE, IEEEEXTENDED, CHARSTRING]
    default: IEEESINGLE
    doc: "Coordinates: positions, sizes, vectors and weights."
    errata: [R6]
  TIMEFLOAT:
    pref: TIMEFLOAT
    variants: [IEEESINGLE, CHARSTRING, ULONGINT]
    default: IEEESINGLE
    divisor: TIMEBASE
    doc: "Times, in TIMEUNITS; integer variants are divided by TIMEBASE."
    errata: [R6]
  ATTFLOAT:
    pref: ATTFLOAT
    variants: [IEEESINGLE, CHARSTRING, UBYTE, UWORDINT, ULONGINT]
    default: IEEESINGLE
    divisor: ATTBASE
    doc: "Attribute values such as colour components; integer variants are divided by ATTBASE."
    errata: [R6, R12]
  FLOAT:
    pref: FLOAT
    variants: [IEEESINGLE, CHARSTRING]
    default: IEEESINGLE
    doc: "Every other real number: angles, distances, knots, factors."
    errata: [R5, R6]

pref:
  chunk: PREF
  field: Prefs
  doc: >-
    Each line takes the form `variable=value(s)` (more than one value is
    separated by spaces).  "This type of preferences layout was selected
    for generality and easy expansion. This will also allow for program
    preferences to be stored in IFF form."
  errata: [R4, R12]
  variables:
    TIMEUNITS:
      values: [FRAMES, SECONDS]
      default: FRAMES
      doc: "FRAMES or SECONDS depending on application."
      # what a time in each unit is in the one with no scale (R41): (t - offset) * factor / per
      units:
        SECONDS: {}
        FRAMES: {offset: STARTFRAME, per: FRAMERATE}
      errata: [R6, R41]
    FRAMERATE:
      value_type: number
      default: "60"
      doc: "Frames per second."
      errata: [R6]
    TIMEFLOAT:
      float_kind: TIMEFLOAT
      doc: "The variant of every TIMEFLOAT in the FORM."
    TIMEBASE:
      value_type: number
      default: "1"
      doc: >-
        Number to divide TIMEFLOAT by to get value in TIMEUNITS (primarily
        for specifying how to convert ULONGINTs to a floating point
        quantity if desired).
      errata: [R6, R38]
    STARTFRAME:
      value_type: number
      default: "1"
      doc: "1 (or whatever)."
      errata: [R6]
    ATTFLOAT:
      float_kind: ATTFLOAT
      doc: "The variant of every ATTFLOAT in the FORM."
      errata: [R12]
    ATTBASE:
      value_type: number
      default: "1"
      doc: >-
        Number to divide ATTFLOAT by (primarily for specifying how to
        convert non-floating point quantities to a floating point quantity
        if desired).  The source says "to get value in TIMEUNITS", a
        copying slip: ATTFLOATs are not times.
      errata: [R6, R38]
    FLOAT:
      float_kind: FLOAT
      doc: "The variant of every FLOAT in the FORM."
    COORFLOAT:
      float_kind: COORFLOAT
      doc: "The variant of every COORFLOAT in the FORM."
    ANGLEUNITS:
      values: [DEGREES, RADIANS]
      default: DEGREES
      doc: "Unit of every angle."
      units:
        RADIANS: {}
        DEGREES: {factor: 0.017453292519943295}  # pi / 180, the double nearest
      errata: [R6, R41]
    DISTANCEUNITS:
      values: [MILLIMETRES, CENTIMETRES, METRES, KILOMETRES, INCHES, FEET, YARDS, MILES]
      doc: "Unit of every distance; unset by default."
      errata: [R6]

errors:
  truncated:
    phase: decode
    doc: >-
      The input ends inside a header or a fixed-size field: fewer than 12
      bytes, fewer bytes than the FORM ckSize claims, or a fixed-size field
      running past its chunk's end.
  bad-size:
    phase: decode
    doc: >-
      A FORM ckSize below 4, bytes after the FORM, a chunk ckSize running
      past the FORM's end, an odd chunk's pad byte missing at the FORM's
      end, or 1 to 7 stray bytes that cannot hold a chunk header.
  bad-form:
    phase: decode
    doc: "The input does not start with FORM, or its form type is not OB3D."
  bad-pref:
    phase: decode
    doc: "A second PREF chunk, or a float-kind value outside that kind's list (R4, R6)."
  unknown-tag:
    phase: decode
    doc: "A tag value the schema does not define (R17)."
  count-mismatch:
    phase: decode
    doc: >-
      preflines or maclines differ from the text's lines, or the text does
      not end in a newline (R12); or a context size that cannot be known
      (PRIM_NURBWeights with no PRIM_Points before it, SPLN_NURBWeights
      outside SPLN).
  leftover-bytes:
    phase: decode
    doc: "Bytes remain after a chunk's last record (R13)."
  too-large:
    phase: decode
    doc: >-
      A count or length read from the file needs more bytes than remain in
      its chunk; checked before anything is allocated.
  bad-model:
    phase: encode
    doc: >-
      A model the encoder cannot write faithfully: an array whose length
      disagrees with its context size, a value out of its type's range, a
      float value of a variant other than the PREF's, a second PREF.
  io-error:
    phase: io
    doc: >-
      The operating system could not read the input or write the output
      (a missing file, a directory, a failing disk); the message ends with
      the system's own words. Says nothing about the file's format.

# Record state (R18, R26): variables set by a field as a record is read,
# starting afresh in every record, read by later count expressions.
state:
  cols:
    set_by: {tag: ATTR_ColourSize, field: cols}
    default: 3
    doc: "Number of colour components: the last ATTR_ColourSize before, else 3."
    errata: [R18, R26]
  size:
    set_by: {tag: TXTR_Space, field: size}
    default: 3
    doc: "Size of texture space: the last TXTR_Space before, else 3."
    errata: [R18, R26]
  prim_numpts:
    set_by: {tag: PRIM_Points, field: numpts}
    missing: count-mismatch
    doc: "numpts of the last PRIM_Points before, else the size cannot be known."
    errata: [R18, R26]
  spln_numpts:
    set_by: {chunk: SPLN, field: numpts}
    missing: count-mismatch
    doc: "numpts of the enclosing SPLN record; outside SPLN the size cannot be known."
    errata: [R18]

# Errata: our normative reading of every ambiguity and typo.  R1..R26 are
# RESOLUTIONS.md; R27.. are this schema's own, for gaps R1..R26 leave.
# `impact: wire` decides bytes; `meaning` decides interpretation only.
# Items that a resolution amends list its id under their own `errata`.
errata:
  R1:
    title: IFF-85 framing
    impact: wire
    source: "Each struct ends in `UBYTE pad; /* to make chunk even length, if necessary */`."
    reading: >-
      Big-endian. A chunk is `ID[4] ULONG ckSize data[ckSize]`, then one pad
      byte when ckSize is odd; ckSize never counts the pad byte, which is
      the IFF pad, not a field. Writers write it as 0; readers ignore its
      value. The file is `FORM ckSize "OB3D" chunks...`.
  R2:
    title: No alignment inside chunks
    impact: wire
    source: "The structs show no alignment rule."
    reading: "Fields follow each other with no padding; a CHARSTRING or name may leave later fields at odd offsets."
  R3:
    title: Unknown chunks are kept
    impact: wire
    source: "The source does not say what a reader does with chunks it does not know."
    reading: >-
      Unknown chunks inside FORM OB3D are kept verbatim (ID and bytes) and
      written back unchanged, as IFF-85 requires readers to skip them.
      Nested FORM/LIST/CAT inside OB3D are unknown chunks.
  R4:
    title: One PREF, governing the whole FORM
    impact: wire
    source: "PREF (optional)"
    reading: >-
      At most one PREF chunk (a second is an error). Its settings govern
      every chunk of the FORM wherever it stands, so a reader finds it
      before decoding the others; writers put it first.
  R4a:
    title: Repeated chunk IDs
    impact: wire
    source: "The source does not say whether a chunk ID may repeat."
    reading: >-
      Repeated chunk IDs are kept as separate chunks in file order; for
      indexing (R22) their records count as one array in file order.
      Validators report the repetition.
  R5:
    title: Integer types, BOOL and lower-case float
    impact: wire
    source: "TXTR_Wave: `BOOL displacement;` TXTR_Wood: `float ringscale;`"
    reading: >-
      UBYTE u8, UWORD u16, WORD i16, ULONG u32, LONG i32. BOOL is 16 bits
      as in Amiga exec/types.h; 0 is false, any other value true and kept
      as written. Lower-case `float` is FLOAT.
  R6:
    title: Float kinds and variants
    impact: wire
    source: "PREF variables TIMEFLOAT, ATTFLOAT, FLOAT, COORFLOAT with 'suggested values'."
    reading: >-
      Four kinds, each chosen by a PREF variable, default IEEESINGLE.
      COORFLOAT: IEEESINGLE, IEEEDOUBLE, IEEEEXTENDED, CHARSTRING.
      TIMEFLOAT: IEEESINGLE, CHARSTRING, ULONGINT (n / TIMEBASE).
      ATTFLOAT: IEEESINGLE, CHARSTRING, UBYTE, UWORDINT, ULONGINT
      (n / ATTBASE). FLOAT: IEEESINGLE, CHARSTRING. A value outside its
      kind's list is an error. TIMEBASE and ATTBASE default to 1; the
      other defaults are TIMEUNITS=FRAMES, FRAMERATE=60, STARTFRAME=1,
      ANGLEUNITS=DEGREES, DISTANCEUNITS unset.
  R7:
    title: IEEEEXTENDED is the 68881 96-bit format
    impact: wire
    source: "IEEEEXTENDED (96 bit) This is supported by the MC6888x FPUs."
    reading: >-
      Sign bit, 15-bit exponent (bias 16383), 16 bits zero on write, 64-bit
      mantissa with an explicit integer bit. Codecs keep all 96 bits and
      offer the nearest IEEE double as a convenience.
  R8:
    title: CHARSTRING
    impact: wire
    source: "CHARSTRING ( length (UWORD) + length characters ) (not null terminated)"
    reading: >-
      `UWORD length; UBYTE text[length]`, no terminator, no padding, the
      number in ASCII decimal, strtod style. Codecs keep the text exactly;
      text that is not a number is a validation finding, not a decode
      error.
  R9:
    title: Text encoding
    impact: wire
    source: "'lines of ASCII text'; names are `UBYTE name[namelen]`."
    reading: "Names, PREF lines and macros are bytes decoded as ISO-8859-1, so every byte round-trips."
  R10:
    title: PRIM records
    impact: wire
    source: "struct PRIMstruct { ... ULONG NumPRIMs; ULONG numtags; struct { ULONG tagtype; UBYTE data[tagsize]; } [NumPRIMs]; ... }"
    reading: "PRIM is laid out like HIER: `ULONG NumPRIMs` then NumPRIMs records of `ULONG numtags; tags[numtags]`."
  R11:
    title: BACK is one record
    impact: wire
    source: "struct BACKstruct { ULONG ID; ULONG Size; ULONG numtags; struct {...} [numtags] }"
    reading: "BACK is one record, `ULONG numtags; tags[numtags]`, with no record count; padded like every chunk."
  R12:
    title: PREF and MACR text
    impact: wire
    source: "`UWORD preflines; ULONG prefsize; UBYTE Prefs[prefsize];` 'lines of ASCII text terminated by newlines'; ATTFLOAT value 'UBYTE ( 8 bit)'."
    reading: >-
      prefsize (macsize) bytes of lines, each ending in `\n`; preflines
      (maclines) must equal the number of lines. A PREF line is
      NAME=VALUE, split at its first `=`, matched case-insensitively with
      surrounding blanks ignored, and kept exactly. The last of a repeated
      name wins; a line without `=` sets nothing; unknown names are kept.
      Writers write upper-case names and values with no blanks around `=`.
      The 8-bit ATTFLOAT keyword is `UBYTE`.
  R13:
    title: Counts are structural
    impact: wire
    source: "Counts and lengths stand in the structs beside the arrays they size."
    reading: >-
      Record counts, numtags, name lengths and array counts are written
      from the data and are not stored separately in the decoded model.
      Bytes left over after a chunk's last record are an error.
  R14:
    title: TRGB matrix order
    impact: wire
    source: "FLOAT ToRGB[NumColours][3]; example [t00 t01 ... t0n][c0] = [R]"
    reading: "Stored as `FLOAT ToRGB[NumColours][3]`: for each colour component c, the three factors it adds to R, G and B."
  R15:
    title: Tag values are base + printed offset
    impact: wire
    source: "ATTR_Fog 31, ATTR_DepthCue 32, ... '7-14 reserved', '18-19 reserved', '24-30 reserved', '35-50 reserved'."
    reading: >-
      Tag values are base + offset as printed; OB3D_Name is 0x00000000.
      The 'reserved' comments are left-overs of an older numbering and
      decide nothing: ATTR_Fog is 0x0008301F, ATTR_DepthCue 0x00083020,
      ATTR_EnvironIllumin 0x00083021, ATTR_EnvIndexRefract 0x00083022.
  R16:
    title: PRIM_SurfBasis is offset 0
    impact: wire
    source: "PRIM_SurfBasis 5"
    reading: "PRIM_SurfBasis is tag 0x00031000; 5 collides with PRIM_TextureSpace and 0 is the one free offset of that base."
  R17:
    title: Unknown tags
    impact: wire
    source: "Tags are `ULONG tagtype; UBYTE data[tagsize];` with tagsize stored nowhere."
    reading: >-
      A tag a reader does not know leaves the rest of its record
      unreadable: strict decoding reports it with its value and offset; a
      lenient mode keeps the whole chunk verbatim. Program-specific tags
      (0x000A0000 and up) are known only through a schema extension.
  R18:
    title: Sizes that depend on context
    impact: wire
    source: "`ATTFLOAT diffuse[cols]`, `COORFLOAT cen[size]`, `COORFLOAT weights[numpts]`, `COORFLOAT weights [numupts*numvpts]`."
    reading: >-
      cols is the last ATTR_ColourSize before the tag in its record, else
      3; size the last TXTR_Space, else 3; SPLN_NURBWeights has the
      enclosing SPLN record's numpts; PRIM_NURBWeights the numpts of the
      last PRIM_Points before it, an error without one. Encoders reject a
      model whose arrays disagree with these sizes.
  R19:
    title: Tag lists per chunk
    impact: meaning
    source: "Each chunk lists 'the tags applicable'; TXTR_Default is in the tag table only."
    reading: >-
      The lists are the chunk descriptions' lists plus TXTR_Default in
      TXTR. A known tag in a chunk whose list lacks it decodes and is a
      validation finding.
  R20:
    title: Description typos
    impact: meaning
    source: "OB3D_RelSurf 'index to clone entity'; OBSV_FieldofView 'FLOAT separation; separation (for stereo)'; PRIM_RiParaboloid and PRIM_RiTorus 'cylinder primitive'."
    reading: >-
      OB3D_RelSurf indexes the related surface (PRIM record).
      OBSV_FieldofView holds one FLOAT, the field of view in ANGLEUNITS.
      PRIM_RiParaboloid and PRIM_RiTorus are a paraboloid and a torus.
  R21:
    title: Keyframes
    impact: meaning
    source: "OB3D_TimeStamp 'timestamp for tags that follow'."
    reading: >-
      Tags apply at the time of the last OB3D_TimeStamp before them
      (before any: the static value); OB3D_Interpolation and OB3D_Cycle
      apply from where they stand. Codecs keep the tag list in file order.
  R22:
    title: Indices are 0-based
    impact: meaning
    source: "'index to parent entity', 'index to texture', ..."
    reading: >-
      Indices are 0-based into the record array of the chunk they name:
      EDGE/SPLN points and PRIM_Points into VERT; OB3D_Parent into HIER;
      OB3D_Texture and BACK_* into TXTR; TXTR_Default and texture att
      indices into ATTR; OBSV_*Hierarchy and PRIM_Prism into HIER;
      SPLN_TrimSurf and OB3D_RelSurf into PRIM. Out of range is a
      validation finding.
  R23:
    title: Presence rules
    impact: meaning
    source: "'(optional; if VERT chunk is missing, it is not included)', 'requires TXTR_BitMap tag to precede it', 'numpts=4+n*basisstep'."
    reading: >-
      Validation findings, not decode errors: EDGE and SPLN need VERT;
      ATTR is needed when TXTR is present; cubic splines have numpts =
      4 + n*step of their basis; TXTR_BumpMap needs a TXTR_BitMap before
      it in its record.
  R24:
    title: Canonical bytes
    impact: wire
    source: "The source says nothing about re-writing a file."
    reading: >-
      Encoders write pad bytes as 0 and every count and size from the
      data, so a strictly decodable file with zero pad bytes re-encodes
      byte for byte; tag order, chunk order, CHARSTRING text and the spare
      IEEEEXTENDED bits are kept as read.
  R25:
    title: Error categories
    impact: wire
    source: "The source defines no errors."
    reading: >-
      A strict decoder reports the first problem it meets as `<category>
      at offset <n>: <description>` with a category of `errors`; encoders
      report `bad-model` with the path of the offending value.
  R26:
    title: Context tags anywhere
    impact: wire
    source: "ATTR_ColourSize, TXTR_Space and PRIM_Points are listed for one chunk each."
    reading: >-
      ATTR_ColourSize, TXTR_Space and PRIM_Points set cols, size and the
      PRIM_NURBWeights count in the record they stand in, whatever its
      chunk; the state starts afresh in every record.
  R27:
    title: The order in which a decoder meets problems
    impact: wire
    source: "R25 says the first problem met reading front to back wins, and R4 that PREF is found before the other chunks are decoded."
    reading: >-
      A decoder checks, in this order: (1) the FORM header: fewer than 12
      bytes is truncated at 0, an ID other than FORM bad-form at 0, a
      ckSize below 4 bad-size at 4, a form type other than OB3D bad-form
      at 8, fewer bytes than the ckSize claims truncated at 4, and bytes
      after the FORM bad-size at 8+ckSize (the FORM's own pad included);
      (2) the walk over every chunk header to the FORM's end (bad-size
      for stray bytes, a ckSize past the end or a missing pad; bad-pref
      for a second PREF); (3) the PREF chunk's content; (4) every other
      chunk's content in file order, each front to back.  Errors inside
      a chunk are reported at the offset of the field that could not be
      read.
    why: >-
      R4 forces a header walk before content decoding, so framing
      problems anywhere are met before content problems; fixing the order
      lets every codec report the same first error.
  R28:
    title: The too-large bound
    impact: wire
    source: "R25: 'a count or length ... needs more bytes than remain in its chunk'."
    reading: >-
      A count n of elements is too-large when n times the element's
      minimum encoded size exceeds the bytes that remain in the chunk.
      The minimum size is fixed by the schema and independent of PREF: a
      float kind counts as its smallest variant (2 bytes for any kind
      that allows CHARSTRING), a tag as its 4-byte value, a record as the
      sum of its fields' minimums.  The error's offset is where the counted
      elements (or the text) would start.  A count that passes the bound but
      still runs out of bytes fails later as truncated or too-large where
      the bytes end.
    why: "It bounds allocation by a small multiple of the input before anything is allocated, and every codec computes it alike."
  R29:
    title: OB3D_Clone indexes its own chunk
    impact: meaning
    source: "OB3D_Clone 2 ULONG clone; index to clone entity"
    reading: "OB3D_Clone is a 0-based index into the records of the chunk it stands in (a VERT's clone is a VERT, a HIER's a HIER)."
    why: "R22 names no target for it; an entity can only be a clone of an entity of its own kind."
  R30:
    title: Basis references are basis numbers
    impact: meaning
    source: "SPLN_Basis 'index to basis matrix for cubic spline'; PRIM_SurfBasis 'basis index for u and v direction'."
    reading: >-
      SPLN_Basis and PRIM_SurfBasis name the basisnum of an SBAS record
      (0 Bezier, 1 B-spline, 2 Catmull-Rom reserved), not the record's
      position in SBAS.
    why: "SBAS records carry their own basisnum, and basis numbers 0..2 are reserved so that files can use them without an SBAS chunk."
  R31:
    title: Blanks in PREF lines
    impact: meaning
    source: "R12: 'surrounding blanks ignored'."
    reading: >-
      A blank is an ASCII space (0x20) or tab (0x09); nothing else, not even
      a carriage return, is trimmed.  Case-insensitive means ASCII letters
      only: a byte above 0x7F is compared and kept as it is.  A message that
      quotes a PREF value shows it upper-cased, with each byte outside
      0x20..0x7E as \xNN, cut after 32 bytes with "...".
    why: "Amiga text files end lines with LF alone, so a CR is data, and an exact rule keeps all readers alike."
  R32:
    title: Input that cannot be read is not a format error
    impact: meaning
    source: "R25 lists the categories of a decoder's errors; the source says nothing of files that cannot be read."
    reading: >-
      A file or stream that the operating system will not read or write (a
      missing file, a directory, a failing disk, a source that ends while
      being read) is reported as `io-error` with the system's own words,
      never as a format category; command-line tools exit 2 for it, 1 for
      a file or document that is not valid, 0 when done.
    why: "A directory read as an empty file was reported as truncated at offset 0, blaming a file that was never read."
  R33:
    title: How a hierarchy node places what stands in it
    impact: meaning
    source: "HIER_LocalOrigin 'position wrt. parent's space'; HIER_Axes 'normalized axes, row 0 - X axis row 1 - Y axis row 2 - Z axis'; HIER_Size 'size of axes'."
    reading: >-
      A point p in a node's space is, in its parent's space (the world's
      for a node without OB3D_Parent), locorig + size[0]*p[0]*axes[0] +
      size[1]*p[1]*axes[1] + size[2]*p[2]*axes[2].  Without HIER_LocalOrigin
      the origin is 0, without HIER_Axes the axes are the unit X, Y and Z
      rows, without HIER_Size every size is 1.  A VERT record with
      OB3D_Parent stands in that node's space, one without in the world's.
      The angle tags, HIER_Shear and HIER_Translate are kept by the codecs;
      the converters and the preview do not apply them and say so.
    why: "The source gives the three parts of a placement but not how they combine; this is the one reading in which every part means what its line says, and it carries any affine placement (glTF's too) without loss."
  R34:
    title: Which attribute a polygon uses
    impact: meaning
    source: "OB3D_Texture 'index to entity's texture' (HIER, TXTR); TXTR_Default 'index to default attribute'; PRIM's tag list has no link to either."
    reading: >-
      A polygon uses the attribute named by the TXTR_Default of the texture
      its hierarchy node names with OB3D_Texture, or, for a node without
      one, the nearest node up its OB3D_Parent chain that has one.  A
      material part is a HIER record with OB3D_Parent and OB3D_Texture and
      no OB3D_Name and no placement tags: its polygons are its parent's in
      another material (an OBJ `usemtl` inside a group, a glTF mesh's
      second primitive), and converters write them as such, not as a node.
      The converters name the texture and the attribute after the material
      and write 0 for a TXTR_BitMap channel, which the source does not
      explain.
    why: "The source links an entity to its texture and a texture to its attribute, and gives polygons no link of their own; the chain from the polygon's node is the only route it offers."
  R35:
    title: A cloned hierarchy node is an instance
    impact: meaning
    source: "OB3D_Clone 'index to clone entity' (R29: into the chunk it stands in)."
    reading: >-
      A HIER record with OB3D_Clone c draws node c's own polygons (those
      whose OB3D_Parent is c or one of c's material parts, R34), their
      vertices placed by the clone's own placement instead of c's.  c's
      children are not part of it.
    why: "A glTF mesh used by several nodes is stored once and drawn by each; this is the reading of 'clone entity' that keeps it stored once."
  R36:
    title: Keyframed placements and cameras
    impact: meaning
    source: "R21; OBSV_ObserverHierarchy 'index to observer hierarchy'; OBSV_FieldofView (R20)."
    reading: >-
      In a HIER record, HIER_LocalOrigin, HIER_Axes and HIER_Size after an
      OB3D_TimeStamp give the node's placement at that time (R21); a part
      a keyframe leaves out keeps its value from the keyframe before, or
      the static one.  An OBSV record with OBSV_ObserverHierarchy n is a
      camera standing at node n's origin, looking along the node's -Z
      axis with +Y up (glTF's convention: the source names none), and
      OBSV_FieldofView is its vertical field of view.
    why: "The source keyframes any tag and says nothing of which way an observer hierarchy looks; glTF's convention is the one a converter meets."
  R37:
    title: The steps of the reserved bases
    impact: meaning
    source: "SBAS 'The step parameter dictates how to apply the basis matrix to splines which use more than 4 control points'; SPLN 'numpts = 4 + n*basisstep'; basis numbers 0..2 are reserved for Bezier, B-spline and Catmull-Rom (R30)."
    reading: >-
      A cubic spline is a SPLN record with an SPLN_Basis tag (the first, if
      it has several). Its basis step is the step of the SBAS record whose
      basisnum it names, or, for a reserved basis no SBAS record defines,
      3 for Bezier (consecutive segments share an end point) and 1 for the
      uniform B-spline and Catmull-Rom (each further point adds a segment).
      A step of 0 allows exactly 4 points. A record that does not hold
      4 + n*step points is a validation finding.
    why: "R23 states the rule, but the reserved bases have no SBAS record to give their step; these are the steps those splines are built with."
  R38:
    title: TIMEBASE and ATTBASE are positive numbers
    impact: meaning
    source: "TIMEBASE 'Number to divide TIMEFLOAT by to get value in TIMEUNITS'; ATTBASE 'Number to divide ATTFLOAT by'."
    reading: >-
      A PREF variable that divides a float kind's integer variants
      (TIMEBASE, ATTBASE) holds, where a PREF line writes it, a decimal
      of R8's form whose value is finite and above zero: `25`, `2.5`,
      `1E3`. Any other value (`0`, `-1`, `ABC`, `1/25`, `1E999`) is a
      validation finding, an error; decoding keeps the line as written,
      the converters leave out the values it would divide, saying so, and
      `ob3d show` prints them undivided.
    why: "The source says only 'Number'. Zero cannot divide; a negative one would make unsigned colours and times negative; a text that is not a number means nothing."
  R39:
    title: Names of the members the source numbers only
    impact: meaning
    source: "HIER_LampType '0 - directional light source 1 - point source (inverse square law) ...'; PRIM_PolySmoothing '0 - no smoothing 1 - Phong normal smoothing'; SBAS '0 Bezier spline 1 Uniform non-rational B-spline 2 Catmull-Rom spline'."
    reading: >-
      The source gives the members of these three as numbers and meanings,
      with no names. The names OB3D-JSON and the codecs use for them
      (DIRECTIONAL, POINT, CONICAL, CYLINDRICAL, AREA; NONE, PHONG; BEZIER,
      BSPLINE, CATMULL_ROM) are the schema's, marked `names: ours`, and the
      reference says so beside each; the numbers are the source's.
    why: "A reader must know which names another program may also use (the source's) and which are only this toolkit's, so as not to take ours for the spec's."
  R40:
    title: The world's up axis
    impact: meaning
    source: "HIER_Axes 'normalized axes, row 0 - X axis row 1 - Y axis row 2 - Z axis'; VERT_Position 'position of vertex'; R36 (an observer looks along -Z with +Y up)."
    reading: >-
      The source names the three axes but not which of them is up. A
      file's world is +Y up, -Z forward and right-handed, as glTF's is:
      the converters carry coordinates to and from glTF unchanged, and a
      program whose world is another (Blender's is +Z up) turns every
      position and placement by the rotation that takes +Y to its up,
      (x, y, z) to (x, -z, y) for +Z up, as Blender's own glTF importer
      does. The rotation only permutes and negates coordinates, so no
      value is rounded by it.
    why: "Observers already look along -Z with +Y up (R36), and glTF, the format the converters meet, is +Y up; a model turned on its side by one program and not by another is the disagreement a reading must prevent."
  R41:
    title: A time in frames, an angle in degrees
    impact: meaning
    source: "TIMEUNITS 'FRAMES or SECONDS depending on application'; FRAMERATE 'Frames per second'; STARTFRAME '1 (or whatever)'; ANGLEUNITS 'DEGREES or RADIANS'."
    reading: >-
      A time in FRAMES counts frames, FRAMERATE of them a second, frame
      STARTFRAME being time 0: t frames are (t - STARTFRAME) / FRAMERATE
      seconds. An angle in DEGREES is pi / 180 radians a degree. A reader
      that wants seconds or radians converts so (the schema says it as
      each PREF unit's scale); a FRAMERATE that is not a positive number
      gives no time in seconds, and the converters leave such keyframes
      out, saying so.
    why: "FRAMES and DEGREES are the defaults, so most files that keyframe a node or frame a camera use them, and a program that works in seconds and radians must read them alike; STARTFRAME is the frame the source's animations begin at, so it is time 0."

# Enumerations (one value each) and flag sets (bits OR-ed together).
# `open: true` means other values are allowed and have no fixed meaning.
# `names: ours` means the source gives the members as numbers and meanings
# only, and the names are the schema's (R39).
enums:
  OB3D_Interpolation:
    kind: flags
    type: ULONG
    doc: "Possible status flags of OB3D_Interpolation: interpolate parameters to next key-frame."
    values:
      - {name: PVSPLINE, value: 0x00000008, doc: "spline parameters to next key-frame using positions and velocities"}
      - {name: PSPLINE, value: 0x00000004, doc: "spline parameters to next key-frame using positions only"}
      - {name: LINEAR, value: 0x00000002, doc: "linearly interpolate parameters to next key-frame"}
      - {name: "OFF", value: 0x00000001, doc: "turn off"}
    reserved:
      - {from: 0x00000010, to: 0x00000800, doc: "reserved for interpolation flags not yet contemplated"}
  HIER_Type:
    kind: enum
    type: ULONG
    doc: "Type of hierarchy. Currently, the following types are supported."
    values:
      - {name: HT_EMPTY, value: 0, doc: "empty"}
      - {name: HT_PATH, value: 1, doc: "path"}
      - {name: HT_OBJECT, value: 2, doc: "object defined using vertices"}
      - {name: HT_CSGOBJECT, value: 4, doc: "object defined using PRIMitives"}
      - {name: HT_LAMP, value: 5, doc: "lamp and possibly objects (for compatibility with existing software)"}
      - {name: HT_CUSTOM, value: 6, doc: "custom object (type name supplied with tag)"}
      - {name: HT_SYSOBJECTS, value: 10, doc: "objects for internal use only"}
  HIER_HierStatus:
    kind: flags
    type: ULONG
    doc: "Status of hierarchy."
    values:
      - {name: HEEDGES, value: 0x00008000, doc: "draw object during operation"}
      - {name: HEEXTENT, value: 0x00004000, doc: "draw extent during operation"}
      - {name: HNEDGES, value: 0x00002000, doc: "draw object when refreshing"}
      - {name: HNEXTENT, value: 0x00001000, doc: "draw extent when refreshing"}
      - {name: HUNION, value: 0x00000040, doc: "object Boolean OR"}
      - {name: HINTERSECT, value: 0x00000020, doc: "object Boolean AND"}
      - {name: HSUB, value: 0x00000010, doc: "object subtract"}
      - {name: HOFF, value: 0x00000008, doc: "object/hierarchy is off in editor"}
      - {name: HTPEDIT, value: 0x00000004, doc: "object surface trim curve points are editable"}
      - {name: HEDIT, value: 0x00000002, doc: "object surface control points are editable"}
      - {name: HSELECT, value: 0x00000001, doc: "object is selected"}
    reserved:
      - {from: 0x00010000, to: 0x00800000, doc: "reserved for future use"}
      - {from: 0x00000080, to: 0x00000800, doc: "reserved for future use"}
  HIER_LampType:
    kind: enum
    type: UWORD
    names: ours
    errata: [R39]
    doc: "Lamp type/behaviour."
    values:
      - {name: DIRECTIONAL, value: 0, doc: "directional light source"}
      - {name: POINT, value: 1, doc: "point source (inverse square law)"}
      - {name: CONICAL, value: 2, doc: "conical light source"}
      - {name: CYLINDRICAL, value: 3, doc: "cylindrical light source"}
      - {name: AREA, value: 4, doc: "area light source"}
  DISP_ViewStatus:
    kind: flags
    type: ULONG
    doc: "Status of display."
    values:
      - {name: VOLUMERENDER, value: 0x00000800, doc: "volume rendering"}
      - {name: RADIOSITY, value: 0x00000400, doc: "radiosity"}
      - {name: RAYTRACE, value: 0x00000200, doc: "raytracing"}
      - {name: PHONGSHADE, value: 0x00000100, doc: "Phong shading"}
      - {name: GORAUDSHADE, value: 0x00000080, doc: "Goraud shading"}
      - {name: SOLIDMODEL, value: 0x00000040, doc: "solid shading"}
      - {name: HIDDENLINE, value: 0x00000020, doc: "hidden line removal"}
      - {name: WIREFRAME, value: 0x00000010, doc: "wireframe"}
      - {name: ZBUFFER, value: 0x00000008, doc: "z-buffer"}
      - {name: SCANLINE, value: 0x00000004, doc: "scanline"}
      - {name: XSPECS, value: 0x00000002, doc: "stereo with XSPECS (interlaced)"}
      - {name: PERSPECT, value: 0x00000001, doc: "perspective on"}
  TXTR_RenderType:
    kind: flags
    type: ULONG
    doc: "Tags following TXTR_RenderType define textures for the specified type of rendering. The following are valid rendertypes."
    values:
      - {name: TXTR_SOLIDSHADING, value: 0x00000001, doc: "solid shading"}
      - {name: TXTR_GORAUDSHADING, value: 0x00000002, doc: "Goraud shading"}
      - {name: TXTR_PHONGSHADING, value: 0x00000004, doc: "Phong shading"}
      - {name: TXTR_ZBUFFER, value: 0x00000008, doc: "z-buffer"}
      - {name: TXTR_RAYTRACING, value: 0x00000010, doc: "ray tracing"}
      - {name: TXTR_RADIOSITY, value: 0x00000020, doc: "radiosity"}
      - {name: TXTR_VOLUMESHADING, value: 0x00000040, doc: "volume shading"}
  PRIM_PolySmoothing:
    kind: enum
    type: UWORD
    names: ours
    errata: [R39]
    doc: "The type of normal smoothing to use when rendering polygons."
    values:
      - {name: NONE, value: 0, doc: "no smoothing"}
      - {name: PHONG, value: 1, doc: "Phong normal smoothing"}
  PRIM_RevolutionAxis:
    kind: enum
    type: UWORD
    doc: "The axis a PRIM_SurfaceRevolution contour is spun around."
    values:
      - {name: X, value: 0, doc: "X axis"}
      - {name: Y, value: 1, doc: "Y axis"}
      - {name: Z, value: 2, doc: "Z axis"}
  SBAS_BasisNumber:
    kind: enum
    type: UWORD
    open: true
    names: ours
    doc: >-
      "I believe three basis numbers should be reserved for these common
      splines ... Any other type can be defined at will, allowing for
      custom splines."
    errata: [R30, R39]
    values:
      - {name: BEZIER, value: 0, doc: "Bezier spline"}
      - {name: BSPLINE, value: 1, doc: "Uniform non-rational B-spline"}
      - {name: CATMULL_ROM, value: 2, doc: "Catmull-Rom spline"}

# Tag bases.  A tag's value is its base plus its offset (R15).
tag_bases:
  OB3D_TagBase:          {value: 0x00000000, doc: "Tags for any tag-based chunk."}
  VERT_TagBase:          {value: 0x00010000, doc: "Vertex tags."}
  SPLN_TagBase:          {value: 0x00020000, doc: "Spline tags."}
  PRIM_PolyTagBase:      {value: 0x00030000, doc: "Polygon primitive tags."}
  PRIM_SurfTagBase:      {value: 0x00031000, doc: "Bicubic and NURB surface tags."}
  PRIM_PrimTagBase:      {value: 0x00032000, doc: "Solid primitive tags."}
  HIER_TagBase:          {value: 0x00040000, doc: "Hierarchy tags."}
  OBSV_TagBase:          {value: 0x00050000, doc: "Observer (view) tags."}
  DISP_TagBase:          {value: 0x00060000, doc: "Display tags."}
  BACK_TagBase:          {value: 0x00070000, doc: "Background tags."}
  ATTR_LightTagBase:     {value: 0x00080000, doc: "Light characteristics."}
  ATTR_HighlightTagBase: {value: 0x00081000, doc: "Highlight parameters."}
  ATTR_LampTagBase:      {value: 0x00082000, doc: "Lamp attributes."}
  ATTR_EnviroTagBase:    {value: 0x00083000, doc: "Environmental attributes."}
  TXTR_TagBase:          {value: 0x00090000, doc: "Texture tags."}
  TXTR_AttribTagBase:    {value: 0x00091000, doc: "Attribute textures."}
  TXTR_NormalTagBase:    {value: 0x00092000, doc: "Normal-mapping textures."}

# Ranges no tag of this schema may use; extension schemas claim them.
reserved_tag_ranges:
  - name: SURF-X_TagBase
    from: 0x000A0000
    to: 0x000AFFFF
    doc: "reserved for SurF-X program-specific tags"
    errata: [R17]
  - name: xxxxxx_TagBase
    from: 0x000B0000
    to: 0xFFFFFFFF
    revisions: true
    doc: >-
      (0x000B0000)-(0xFFFF0000): reserved for other program-specific tags
      or tags for new chunks added to this spec in the future. These
      sections can include private tags designed for internal use such as
      cutting and pasting.
    errata: [R17]

# Chunks, in the order the source lists them.
chunks:
  PREF:
    doc: >-
      Preferences for the reader code as well as any program preferences.
      "The character array Prefs consists of lines of ASCII text
      terminated by newlines (\n). The NumLines field tells you how many
      lines in case you want to read it in a line at a time."
    source: "struct PREFstruct { ULONG Id; ULONG Size; UWORD preflines; ULONG prefsize; UBYTE Prefs[prefsize]; UBYTE pad; /* to make chunk even length, if necessary */ }"
    presence: "optional"
    max_occurs: 1
    max_occurs_error: bad-pref
    position: first
    errata: [R1, R4, R9, R12, R13, R31]
    layout: single
    record:
      - {name: preflines, type: UWORD, lines_of: Prefs, doc: "number of lines in Prefs", errata: [R12]}
      - {name: prefsize, type: ULONG, doc: "number of bytes in Prefs"}
      - {name: Prefs, type: UBYTE, count: prefsize, text: true, doc: "lines of text, each `variable=value(s)` ending in a newline", errata: [R9, R12]}
  MACR:
    doc: >-
      Stores ASCII macros such as AREXX macros or scripts. "The character
      array Macro consists of lines of ASCII text terminated by newlines
      (\n). The field maclines tells you how many lines of text are in the
      macro in case you want to read it one line at a time."
    source: "struct MACRstruct { ULONG Id; ULONG Size; ULONG NumMacros; struct { UWORD namelen; /* length of name */ UBYTE name[namelen]; /* name of macro */ ULONG macsize; UWORD maclines; UBYTE Macro[macsize]; } [NumMacros] UBYTE pad; /* to make chunk even length, if necessary */ }"
    presence: "optional"
    errata: [R9, R12, R13]
    layout: counted
    count: {name: NumMacros, type: ULONG}
    record:
      - {name: namelen, type: UWORD, doc: "length of name"}
      - {name: name, type: UBYTE, count: namelen, text: true, doc: "name of macro", errata: [R9]}
      - {name: macsize, type: ULONG, doc: "number of bytes in Macro"}
      - {name: maclines, type: UWORD, lines_of: Macro, doc: "number of lines in Macro", errata: [R12]}
      - {name: Macro, type: UBYTE, count: macsize, text: true, doc: "lines of text ending in newlines", errata: [R9, R12]}
  SBAS:
    doc: >-
      Defines the basis matrix to convert the control points of the spline
      to coefficients for the cubic equation that describes the spline.
      "This chunk is only required if bicubic surfaces or splines are
      stored in the file. The step parameter dictates how to apply the
      basis matrix to splines which use more than 4 control points but
      are still cubic in nature."
    source: "struct SBASstruct { ULONG ID; ULONG Size; ULONG NumSBASes; struct { UWORD basisnum; /* basis number */ UWORD step; /* point step */ COORFLOAT Basis[4][4]; /* basis matrix */ } [NumSBASes]; UBYTE pad; /* to make chunk even length, if necessary */ }"
    presence: "optional; required if bicubic surfaces or splines are stored"
    layout: counted
    count: {name: NumSBASes, type: ULONG}
    record:
      - {name: basisnum, type: UWORD, enum: SBAS_BasisNumber, doc: "basis number"}
      - {name: step, type: UWORD, doc: "point step"}
      - {name: Basis, type: COORFLOAT, count: 16, shape: [4, 4], doc: "basis matrix"}
  TRGB:
    doc: >-
      "This chunk is optional if all colour data is specified using the
      RGB colour model. For any other colour model, this chunk should be
      present in order to specify the number of components used for
      colours as well as the transformation matrix used to multiply the
      colours in the file to RGB."
    source: "struct TRGBstruct { ULONG ID; ULONG Size; ULONG NumTRGBs; struct { UWORD NumColours; /* number of components in colour model */ FLOAT ToRGB[NumColours][3]; /* transformation matrix */ } [NumTRGBs]; UBYTE pad; /* to make chunk even length, if necessary */ }"
    presence: "optional"
    errata: [R14]
    layout: counted
    count: {name: NumTRGBs, type: ULONG}
    record:
      - {name: NumColours, type: UWORD, doc: "number of components in colour model"}
      - {name: ToRGB, type: FLOAT, count: "NumColours * 3", shape: [NumColours, 3], doc: "transformation matrix: for each colour component, its factors for R, G and B", errata: [R14]}
  VERT:
    doc: >-
      "The VERT chunk stores all vertex information. This structure is now
      tag-based to allow for future expansion and flexibility."
    source: "struct VERTstruct { ULONG Id; ULONG Size; ULONG NumVERTs; struct { ULONG numtags; struct { ULONG tagtype; UBYTE data[tagsize]; } [numtags] } [NumVERTs]; UBYTE pad; /* to make chunk even length, if necessary */ }"
    presence: "optional only when HIER chunk is present else not included"
    layout: counted
    count: {name: NumVERTs, type: ULONG}
    record:
      - {name: tags, type: tags, count_type: ULONG}
    tags: [OB3D_Parent, OB3D_Clone, OB3D_RelSurf, OB3D_TimeStamp, OB3D_Cycle, OB3D_Interpolation, OB3D_Script,
           VERT_Position, VERT_Velocity]
  EDGE:
    doc: >-
      "The EDGE chunk stores all edges for programs that use a wireframe
      representation in their editors or renderers. Programs that do not
      require edges do not need to store this chunk in their files."
    source: "struct EDGEstruct { ULONG ID; ULONG Size; ULONG NumEDGEs; struct { ULONG points[2]; /* index to two points of edge */ ULONG numtags; /* hook for future tags */ struct { ULONG tagtype; UBYTE data[tagsize]; } [numtags] } [NumEDGEs] UBYTE pad; /* to make chunk even length, if necessary */ }"
    presence: "optional; if VERT chunk is missing, it is not included"
    requires: [VERT]
    errata: [R23]
    layout: counted
    count: {name: NumEDGEs, type: ULONG}
    record:
      - {name: points, type: ULONG, count: 2, ref: VERT, doc: "index to two points of edge", errata: [R22]}
      - {name: tags, type: tags, count_type: ULONG, doc: "hook for future tags"}
    tags: []
  SPLN:
    doc: >-
      "The SPLN chunk is used to store any spline information. By using
      various tags, any cubic spline or NURB (non-uniform rational
      B-spline) can be stored."
    source: "struct SPLNstruct { ULONG ID; ULONG Size; ULONG NumSPLNs; struct { ULONG numpts; /* number of points */ ULONG points[numpts]; /* control pts indices */ ULONG numtags; struct { ULONG tagtype; UBYTE data[tagsize]; } [numtags] } [NumSPLNs] UBYTE pad; /* to make chunk even length, if necessary */ }"
    presence: "optional; if VERT chunk is missing, it is not included"
    requires: [VERT]
    rules:
      - id: cubic-numpts
        doc: "For cubic splines only: numpts = 4 + n*basisstep, where n is any integer from 0 and basisstep the step of the basis matrix used."
        errata: [R23, R37]
        # A cubic spline is a record with an SPLN_Basis tag; its step is its
        # SBAS record's, or the reserved basis's (R37).
        points: {count: points, basis: {tag: SPLN_Basis, field: basisnum}, step: step, minimum: 4, steps: {0: 3, 1: 1, 2: 1}}
    errata: [R23]
    layout: counted
    count: {name: NumSPLNs, type: ULONG}
    record:
      - {name: numpts, type: ULONG, doc: "number of points"}
      - {name: points, type: ULONG, count: numpts, ref: VERT, doc: "control pts indices", errata: [R22]}
      - {name: tags, type: tags, count_type: ULONG}
    tags: [SPLN_Basis, SPLN_NURB_Order, SPLN_TrimSurf, SPLN_NURBKnots, SPLN_NURBWeights]
  PRIM:
    doc: >-
      "This chunk will be used to specify primitive objects. It is
      tag-based, allowing for expansion as different primitives are
      supported in the future." It can store any primitive including
      bicubic surfaces, NURB surfaces or polygons.
    source: "struct PRIMstruct { ULONG ID; ULONG Size; ULONG NumPRIMs; ULONG numtags; struct { ULONG tagtype; UBYTE data[tagsize]; } [NumPRIMs]; UBYTE pad; /* to make chunk even length, if necessary */ }"
    presence: "optional unless HIER and VERT chunk are missing"
    errata: [R10]
    layout: counted
    count: {name: NumPRIMs, type: ULONG}
    record:
      - {name: tags, type: tags, count_type: ULONG, errata: [R10]}
    tags: [OB3D_Parent, OB3D_TimeStamp, OB3D_Cycle, OB3D_Interpolation, OB3D_Script,
           PRIM_Points, PRIM_PolySmoothing, PRIM_SurfBasis, PRIM_NURBOrder, PRIM_Contours, PRIM_NURBKnots,
           PRIM_NURBWeights, PRIM_TextureSpace, PRIM_RectangularSolid, PRIM_Ellipsoid, PRIM_Prism,
           PRIM_SurfaceRevolution, PRIM_SemiInfiniteSpace, PRIM_RiSphere, PRIM_RiCone, PRIM_RiDisk,
           PRIM_RiCylinder, PRIM_Hyperboloid, PRIM_RiParaboloid, PRIM_RiTorus]
  HIER:
    doc: "The Hierarchy chunk is used to describe the relationships between objects, paths and lamps."
    source: "struct HIERstruct { ULONG ID; ULONG Size; ULONG NumHiers; /* Number of Hierarchies in chunk */ struct { ULONG numtags; struct { ULONG tagtype; UBYTE data[tagsize]; } [numtags] } [NumHiers]; UBYTE pad; /* to make chunk even length, if necessary */ }"
    presence: "optional; excluded if file is missing both VERT and LAMP chunks"
    layout: counted
    count: {name: NumHiers, type: ULONG}
    record:
      - {name: tags, type: tags, count_type: ULONG}
    tags: [OB3D_Name, OB3D_Parent, OB3D_Clone, OB3D_TimeStamp, OB3D_Cycle, OB3D_Interpolation, OB3D_Texture, OB3D_Script,
           HIER_Type, HIER_CustomTypeName, HIER_HierStatus, HIER_BoundingBox, HIER_LampType, HIER_Size, HIER_Shear,
           HIER_LocalOrigin, HIER_Velocity, HIER_Axes, HIER_YPRAngles, HIER_XYZAngles, HIER_Translate,
           HIER_RelYPRAngles, HIER_RelXYZAngles]
  ATTR:
    doc: "The ATTR chunk stores all information about attributes."
    source: "struct ATTRstruct { ULONG ID; ULONG size; ULONG NumATTRs; struct { ULONG numtags; struct { ULONG tagtype; UBYTE data[tagsize] } [numtags] } [NumATTRs] UBYTE pad; /* to make chunk even length, if necessary */ }"
    presence: "optional if TXTR is not present"
    layout: counted
    count: {name: NumATTRs, type: ULONG}
    record:
      - {name: tags, type: tags, count_type: ULONG}
    tags: [OB3D_Name, OB3D_TimeStamp, OB3D_Cycle, OB3D_Interpolation,
           ATTR_ColourSize, ATTR_Diffuse, ATTR_Reflect, ATTR_Transmit, ATTR_Ambient, ATTR_Illumin, ATTR_Opacity,
           ATTR_IndexRefract, ATTR_SpecHighLight, ATTR_PhongHighLight, ATTR_HighlightColour, ATTR_LightIntensity,
           ATTR_LightDirection, ATTR_ConeLight, ATTR_AreaLight, ATTR_Fog, ATTR_DepthCue, ATTR_EnvironIllumin,
           ATTR_EnvIndexRefract]
  TXTR:
    doc: "The TXTR chunk stores all information about textures."
    source: "struct TXTRstruct { ULONG ID; ULONG Size; ULONG NumTXTRs; struct { UWORD namelen; UBYTE name[namelen]; /* name of texture */ ULONG numtags; /* number of tags for texture */ struct { ULONG tagtype; UBYTE data[tagsize]; } [numtags] } [NumTXTRs]; UBYTE pad; /* to make chunk even length, if necessary */ }"
    presence: "optional"
    requires: [ATTR]
    errata: [R19, R23]
    layout: counted
    count: {name: NumTXTRs, type: ULONG}
    record:
      - {name: namelen, type: UWORD, doc: "number of bytes in name"}
      - {name: name, type: UBYTE, count: namelen, text: true, doc: "name of texture", errata: [R9]}
      - {name: tags, type: tags, count_type: ULONG, doc: "number of tags for texture"}
    tags: [OB3D_Name, OB3D_TimeStamp, OB3D_Cycle, OB3D_Interpolation, OB3D_Texture, OB3D_Script,
           TXTR_Default, TXTR_RenderType, TXTR_Space, TXTR_BoundingBox, TXTR_Center, TXTR_BitMap, TXTR_Checker,
           TXTR_Gradient, TXTR_Brick, TXTR_Wood, TXTR_Wave, TXTR_BumpMap]
  BACK:
    doc: >-
      "The BACK chunk is used to store all information required to
      describe the background of a rendered scene. As needs expand, tags
      can be added to accomodate additional information."
    source: "struct BACKstruct { ULONG ID; ULONG Size; ULONG numtags; struct { ULONG tagtype; UBYTE data[tagsize]; } [numtags] }"
    presence: "optional"
    errata: [R11]
    layout: single
    record:
      - {name: tags, type: tags, count_type: ULONG, errata: [R11]}
    tags: [BACK_GroundTexture, BACK_SkyTexture, BACK_EnviroTexture]
  OBSV:
    doc: "The OBSV chunk stores all parameters necessary to describe the view."
    source: "struct OBSVstruct { ULONG ID; ULONG Size; ULONG NumOBSVs; struct { ULONG numtags; struct { ULONG tagtype; UBYTE data[tagsize]; } [numtags] } [NumOBSVs] }"
    presence: "optional"
    errata: [R1]
    layout: counted
    count: {name: NumOBSVs, type: ULONG}
    record:
      - {name: tags, type: tags, count_type: ULONG}
    tags: [OB3D_TimeStamp, OB3D_Cycle, OB3D_Interpolation,
           OBSV_ObserverHierarchy, OBSV_TargetHierarchy, OBSV_Observer, OBSV_Target, OBSV_Distance,
           OBSV_Orientation, OBSV_Tilt, OBSV_FieldofView, OBSV_RecordingMedium, OBSV_FocalLength,
           OBSV_Aperture, OBSV_StopNumber, OBSV_ShutterSpeed, OBSV_Separation]
  DISP:
    doc: "The DISP chunk is to be used to save the various displays programs use."
    source: "struct DISPstruct { ULONG ID; ULONG Size; ULONG NumDisps; struct { ULONG numtags; struct { ULONG tagtype; UBYTE data[tagsize]; } [numtags] } [NumDisps] }"
    presence: "optional"
    errata: [R1]
    layout: counted
    count: {name: NumDisps, type: ULONG}
    record:
      - {name: tags, type: tags, count_type: ULONG}
    tags: [OBSV_Observer, OBSV_Target, OBSV_Distance, OBSV_Orientation, OBSV_Tilt, OBSV_FieldofView,
           OBSV_RecordingMedium, OBSV_FocalLength, OBSV_Aperture, OBSV_StopNumber, OBSV_ShutterSpeed,
           OBSV_Separation, DISP_WindowParms, DISP_ViewStatus, DISP_FrameRate]

# Tags, grouped by base.  `value` is base + offset, written out so that a
# reader finds the bytes here; the loader checks the sum.
tags:
  # ---- OB3D_TagBase+ (0x00000000) -------------------------------------
  OB3D_Name:
    base: OB3D_TagBase
    offset: 0
    value: 0x00000000
    source: "OB3D_Name 0 UWORD namelen; UBYTE name[namelen]; name of entity (not null terminated)"
    doc: "name of entity (not null terminated)"
    errata: [R15]
    fields:
      - {name: namelen, type: UWORD, doc: "number of bytes in name"}
      - {name: name, type: UBYTE, count: namelen, text: true, errata: [R9], doc: "the entity's name"}
  OB3D_Parent:
    base: OB3D_TagBase
    offset: 1
    value: 0x00000001
    source: "OB3D_Parent 1 ULONG parent; index to parent entity"
    doc: "index to parent entity"
    fields:
      - {name: parent, type: ULONG, ref: HIER, errata: [R22]}
  OB3D_Clone:
    base: OB3D_TagBase
    offset: 2
    value: 0x00000002
    source: "OB3D_Clone 2 ULONG clone; index to clone entity"
    doc: "index to clone entity"
    fields:
      - {name: clone, type: ULONG, ref: self, errata: [R29]}
  OB3D_RelSurf:
    base: OB3D_TagBase
    offset: 3
    value: 0x00000003
    source: "OB3D_RelSurf 3 ULONG relsurf; index to clone entity"
    doc: "index to the related surface (the source prints 'index to clone entity')"
    errata: [R20]
    fields:
      - {name: relsurf, type: ULONG, ref: PRIM, errata: [R22]}
  OB3D_TimeStamp:
    base: OB3D_TagBase
    offset: 4
    value: 0x00000004
    source: "OB3D_TimeStamp 4 TIMEFLOAT timestamp; timestamp for tags that follow"
    doc: "timestamp for tags that follow"
    errata: [R21]
    keyframe_time: true
    fields:
      - {name: timestamp, type: TIMEFLOAT, unit: TIMEUNITS}
  OB3D_Cycle:
    base: OB3D_TagBase
    offset: 5
    value: 0x00000005
    source: "OB3D_Cycle 5 TIMEFLOAT start, TIMEFLOAT length; start ad length of cycle"
    doc: "start and length of cycle"
    errata: [R21]
    fields:
      - {name: start, type: TIMEFLOAT, unit: TIMEUNITS}
      - {name: length, type: TIMEFLOAT, unit: TIMEUNITS}
  OB3D_Interpolation:
    base: OB3D_TagBase
    offset: 6
    value: 0x00000006
    source: "OB3D_Interpolation 6 ULONG status; interpolate parameters to next key-frame"
    doc: "interpolate parameters to next key-frame"
    errata: [R21]
    fields:
      - {name: status, type: ULONG, flags: OB3D_Interpolation}
  OB3D_Texture:
    base: OB3D_TagBase
    offset: 7
    value: 0x00000007
    source: "OB3D_Texture 7 ULONG texture; index to entity's texture"
    doc: "index to entity's texture"
    fields:
      - {name: texture, type: ULONG, ref: TXTR, errata: [R22]}
  OB3D_Script:
    base: OB3D_TagBase
    offset: 8
    value: 0x00000008
    source: "OB3D_Script 8 UWORD namelen; UBYTE name[namelen]; name of script"
    doc: "name of script"
    fields:
      - {name: namelen, type: UWORD, doc: "number of bytes in name"}
      - {name: name, type: UBYTE, count: namelen, text: true, errata: [R9], doc: "the script's name"}
  # ---- VERT_TagBase+ (0x00010000) -------------------------------------
  VERT_Position:
    base: VERT_TagBase
    offset: 0
    value: 0x00010000
    source: "VERT_Position 0 COORFLOAT position[3]; position of vertex at the indicated key-frame"
    doc: "position of vertex at the indicated key-frame"
    fields:
      - {name: position, type: COORFLOAT, unit: DISTANCEUNITS, count: 3}
  VERT_Velocity:
    base: VERT_TagBase
    offset: 1
    value: 0x00010001
    source: "VERT_Velocity 1 COORFLOAT velocity[3]; velocity of vertex at the indicated key-frame"
    doc: "velocity of vertex at the indicated key-frame"
    fields:
      - {name: velocity, type: COORFLOAT, count: 3, doc: "the vertex's velocity (x, y, z) at the indicated key-frame"}
  # ---- SPLN_TagBase+ (0x00020000) -------------------------------------
  SPLN_Basis:
    base: SPLN_TagBase
    offset: 0
    value: 0x00020000
    source: "SPLN_Basis 0 UWORD basisnum; index to basis matrix for cubic spline"
    doc: "index to basis matrix for cubic spline"
    fields:
      - {name: basisnum, type: UWORD, enum: SBAS_BasisNumber, ref: SBAS.basisnum, errata: [R30]}
  SPLN_NURB_Order:
    base: SPLN_TagBase
    offset: 1
    value: 0x00020001
    source: "SPLN_NURB_Order 1 UWORD order; order of NURB"
    doc: "order of NURB"
    fields:
      - {name: order, type: UWORD, doc: "order of the NURB"}
  SPLN_TrimSurf:
    base: SPLN_TagBase
    offset: 2
    value: 0x00020002
    source: "SPLN_TrimSurf 2 ULONG trimsurf; index to surface that this spline trims"
    doc: "index to surface that this spline trims"
    fields:
      - {name: trimsurf, type: ULONG, ref: PRIM, errata: [R22]}
  SPLN_NURBKnots:
    base: SPLN_TagBase
    offset: 3
    value: 0x00020003
    source: "SPLN_NURBKnots 3 UWORD num; FLOAT knots[num]; array of knot values for NURB"
    doc: "array of knot values for NURB"
    fields:
      - {name: num, type: UWORD, doc: "number of knot values"}
      - {name: knots, type: FLOAT, count: num, doc: "the NURB's knot values"}
  SPLN_NURBWeights:
    base: SPLN_TagBase
    offset: 4
    value: 0x00020004
    source: "SPLN_NURBWeights 4 COORFLOAT weights[numpts]; array of weights for control points"
    doc: "array of weights for control points"
    errata: [R18]
    fields:
      - {name: weights, type: COORFLOAT, count: ctx.spln_numpts, doc: "one weight per control point"}
  # ---- PRIM_PolyTagBase+ (0x00030000) ---------------------------------
  PRIM_Points:
    base: PRIM_PolyTagBase
    offset: 0
    value: 0x00030000
    source: "PRIM_Points 0 ULONG numpts; ULONG points[numpts]; array of control point indices (for NURB and bicubic surfaces, numpts = upts*vpts where there are vpts rows of upts indices)"
    doc: >-
      array of control point indices (for NURB and bicubic surfaces,
      numpts = upts*vpts where there are vpts rows of upts indices)
    errata: [R26]
    fields:
      - {name: numpts, type: ULONG, doc: "number of control point indices"}
      - {name: points, type: ULONG, count: numpts, ref: VERT, errata: [R22]}
  PRIM_PolySmoothing:
    base: PRIM_PolyTagBase
    offset: 1
    value: 0x00030001
    source: "PRIM_PolySmoothing 1 UWORD smoothing; The smoothing variable describes the type of normal smoothing to use when rendering polygons. The following values are valid:"
    doc: "The smoothing variable describes the type of normal smoothing to use when rendering polygons."
    fields:
      - {name: smoothing, type: UWORD, enum: PRIM_PolySmoothing}
  # ---- PRIM_SurfTagBase+ (0x00031000) ---------------------------------
  PRIM_SurfBasis:
    base: PRIM_SurfTagBase
    offset: 0
    value: 0x00031000
    source: "PRIM_SurfBasis 5 UWORD ubasis, vbasis; basis index for u and v direction"
    doc: "basis index for u and v direction"
    errata: [R16]
    fields:
      - {name: ubasis, type: UWORD, enum: SBAS_BasisNumber, ref: SBAS.basisnum, errata: [R30]}
      - {name: vbasis, type: UWORD, enum: SBAS_BasisNumber, ref: SBAS.basisnum, errata: [R30]}
  PRIM_NURBOrder:
    base: PRIM_SurfTagBase
    offset: 1
    value: 0x00031001
    source: "PRIM_NURBOrder 1 UWORD uorder, vorder; order of NURB for both u and v directions"
    doc: "order of NURB for both u and v directions"
    fields:
      - {name: uorder, type: UWORD, doc: "order of the NURB in the u direction"}
      - {name: vorder, type: UWORD, doc: "order of the NURB in the v direction"}
  PRIM_Contours:
    base: PRIM_SurfTagBase
    offset: 2
    value: 0x00031002
    source: "PRIM_Contours 2 UWORD ucon, vcon; contours for both u and v direction"
    doc: "contours for both u and v direction"
    fields:
      - {name: ucon, type: UWORD, doc: "contours in the u direction"}
      - {name: vcon, type: UWORD, doc: "contours in the v direction"}
  PRIM_NURBKnots:
    base: PRIM_SurfTagBase
    offset: 3
    value: 0x00031003
    source: "PRIM_NURBKnots 3 UWORD unum, vnum; FLOAT uknots[unum]; FLOAT vknots[vnum]; NURB knots for both u and v direction"
    doc: "NURB knots for both u and v direction"
    fields:
      - {name: unum, type: UWORD, doc: "number of knots in the u direction"}
      - {name: vnum, type: UWORD, doc: "number of knots in the v direction"}
      - {name: uknots, type: FLOAT, count: unum, doc: "the knots in the u direction"}
      - {name: vknots, type: FLOAT, count: vnum, doc: "the knots in the v direction"}
  PRIM_NURBWeights:
    base: PRIM_SurfTagBase
    offset: 4
    value: 0x00031004
    source: "PRIM_NURBWeights 4 COORFLOAT weights [numupts*numvpts]; array of weights for control points"
    doc: "array of weights for control points (the source sizes it numupts*numvpts)"
    errata: [R18, R26]
    fields:
      - {name: weights, type: COORFLOAT, count: ctx.prim_numpts, doc: "one weight per control point, numupts*numvpts of them"}
  PRIM_TextureSpace:
    base: PRIM_SurfTagBase
    offset: 5
    value: 0x00031005
    source: "PRIM_TextureSpace 5 FLOAT umin, vmin, umax, vmax; Mapping limits in texture space"
    doc: "Mapping limits in texture space"
    fields:
      - {name: umin, type: FLOAT, doc: "lowest u of the texture mapping"}
      - {name: vmin, type: FLOAT, doc: "lowest v of the texture mapping"}
      - {name: umax, type: FLOAT, doc: "highest u of the texture mapping"}
      - {name: vmax, type: FLOAT, doc: "highest v of the texture mapping"}
  # ---- PRIM_PrimTagBase+ (0x00032000) ---------------------------------
  PRIM_RectangularSolid:
    base: PRIM_PrimTagBase
    offset: 0
    value: 0x00032000
    source: "PRIM_RectangularSolid 0 orientation/size/position determined by parent hierarchy"
    doc: "rectangular solid; orientation/size/position determined by parent hierarchy"
    fields: []
  PRIM_Ellipsoid:
    base: PRIM_PrimTagBase
    offset: 1
    value: 0x00032001
    source: "PRIM_Ellipsoid 1 orientation/size/position determined by parent hierarchy"
    doc: "ellipsoid; orientation/size/position determined by parent hierarchy"
    fields: []
  PRIM_Prism:
    base: PRIM_PrimTagBase
    offset: 2
    value: 0x00032002
    source: "PRIM_Prism 2 ULONG hierindex; extrusion of any contour by a specified length index to hierarchy containing the contour and parent hierarchy determines the size"
    doc: >-
      extrusion of any contour by a specified length: index to hierarchy
      containing the contour and parent hierarchy determines the size
    fields:
      - {name: hierindex, type: ULONG, ref: HIER, errata: [R22]}
  PRIM_SurfaceRevolution:
    base: PRIM_PrimTagBase
    offset: 3
    value: 0x00032003
    source: "PRIM_SurfaceRevolution 3 UWORD axis; 0 - X, 1 - Y, 2 - Z FLOAT anglerev; a contour spun around a specific axis"
    doc: "a contour spun around a specific axis"
    fields:
      - {name: axis, type: UWORD, enum: PRIM_RevolutionAxis, doc: "0 - X, 1 - Y, 2 - Z"}
      - {name: anglerev, type: FLOAT, unit: ANGLEUNITS}
  PRIM_SemiInfiniteSpace:
    base: PRIM_PrimTagBase
    offset: 4
    value: 0x00032004
    source: "PRIM_SemiInfiniteSpace 4 COORFLOAT vec1[3], vec2[3]; a plane whose normal (right hand rule) defines the direction in which the space extends"
    doc: "a plane whose normal (right hand rule) defines the direction in which the space extends"
    fields:
      - {name: vec1, type: COORFLOAT, count: 3, doc: "first vector spanning the plane (x, y, z); with vec2, its normal by the right-hand rule points where the space extends"}
      - {name: vec2, type: COORFLOAT, count: 3, doc: "second vector spanning the plane (x, y, z)"}
  PRIM_RiSphere:
    base: PRIM_PrimTagBase
    offset: 5
    value: 0x00032005
    source: "PRIM_RiSphere 5 COORFLOAT radius; COORFLOAT zmin, zmax; FLOAT thetamax; sphere primitive ala RenderMan"
    doc: "sphere primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)"
    fields:
      - {name: radius, type: COORFLOAT, unit: DISTANCEUNITS}
      - {name: zmin, type: COORFLOAT, unit: DISTANCEUNITS}
      - {name: zmax, type: COORFLOAT, unit: DISTANCEUNITS}
      - {name: thetamax, type: FLOAT, unit: ANGLEUNITS}
  PRIM_RiCone:
    base: PRIM_PrimTagBase
    offset: 6
    value: 0x00032006
    source: "PRIM_RiCone 6 COORFLOAT radius; COORFLOAT height; FLOAT thetamax; cone primitive ala RenderMan"
    doc: "cone primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)"
    fields:
      - {name: radius, type: COORFLOAT, unit: DISTANCEUNITS}
      - {name: height, type: COORFLOAT, unit: DISTANCEUNITS}
      - {name: thetamax, type: FLOAT, unit: ANGLEUNITS}
  PRIM_RiDisk:
    base: PRIM_PrimTagBase
    offset: 7
    value: 0x00032007
    source: "PRIM_RiDisk 7 COORFLOAT radius; COORFLOAT height; FLOAT thetamax; disk primitive ala RenderMan"
    doc: "disk primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)"
    fields:
      - {name: radius, type: COORFLOAT, unit: DISTANCEUNITS}
      - {name: height, type: COORFLOAT, unit: DISTANCEUNITS}
      - {name: thetamax, type: FLOAT, unit: ANGLEUNITS}
  PRIM_RiCylinder:
    base: PRIM_PrimTagBase
    offset: 8
    value: 0x00032008
    source: "PRIM_RiCylinder 8 COORFLOAT radius; COORFLOAT zmin, zmax; FLOAT thetamax; cylinder primitive ala RenderMan"
    doc: "cylinder primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)"
    fields:
      - {name: radius, type: COORFLOAT, unit: DISTANCEUNITS}
      - {name: zmin, type: COORFLOAT, unit: DISTANCEUNITS}
      - {name: zmax, type: COORFLOAT, unit: DISTANCEUNITS}
      - {name: thetamax, type: FLOAT, unit: ANGLEUNITS}
  PRIM_Hyperboloid:
    base: PRIM_PrimTagBase
    offset: 9
    value: 0x00032009
    source: "PRIM_Hyperboloid 9 COORFLOAT point1[3], point2[3]; FLOAT thetamax; hyperboloid primitive ala RenderMan"
    doc: "hyperboloid primitive ala RenderMan (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)"
    fields:
      - {name: point1, type: COORFLOAT, count: 3, doc: "one end of the line swept into the hyperboloid (x, y, z)"}
      - {name: point2, type: COORFLOAT, count: 3, doc: "the other end of that line (x, y, z)"}
      - {name: thetamax, type: FLOAT, unit: ANGLEUNITS}
  PRIM_RiParaboloid:
    base: PRIM_PrimTagBase
    offset: 10
    value: 0x0003200A
    source: "PRIM_RiParaboloid 10 COORFLOAT radiusmax; COORFLOAT zmin, zmax; FLOAT thetamax; cylinder primitive ala RenderMan"
    doc: "paraboloid primitive ala RenderMan (the source prints 'cylinder primitive') (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)"
    errata: [R20]
    fields:
      - {name: radiusmax, type: COORFLOAT, unit: DISTANCEUNITS}
      - {name: zmin, type: COORFLOAT, unit: DISTANCEUNITS}
      - {name: zmax, type: COORFLOAT, unit: DISTANCEUNITS}
      - {name: thetamax, type: FLOAT, unit: ANGLEUNITS}
  PRIM_RiTorus:
    base: PRIM_PrimTagBase
    offset: 11
    value: 0x0003200B
    source: "PRIM_RiTorus 11 COORFLOAT majorrad, minorrad; COORFLOAT phimin, phimax; FLOAT thetamax; cylinder primitive ala RenderMan"
    doc: "torus primitive ala RenderMan (the source prints 'cylinder primitive') (for details the source refers to pp. 62-63 of the RenderMan Companion by Steve Upstill, Addison Wesley)"
    errata: [R20]
    fields:
      - {name: majorrad, type: COORFLOAT, doc: "radius of the torus's centre circle"}
      - {name: minorrad, type: COORFLOAT, doc: "radius of its tube"}
      - {name: phimin, type: COORFLOAT, doc: "where the tube's sweep starts"}
      - {name: phimax, type: COORFLOAT, doc: "where the tube's sweep ends"}
      - {name: thetamax, type: FLOAT, doc: "the sweep about the z axis"}
  # ---- HIER_TagBase+ (0x00040000) -------------------------------------
  HIER_Type:
    base: HIER_TagBase
    offset: 0
    value: 0x00040000
    source: "HIER_Type 0 ULONG type; type of hierarchy"
    doc: "type of hierarchy"
    fields:
      - {name: type, type: ULONG, enum: HIER_Type}
  HIER_CustomTypeName:
    base: HIER_TagBase
    offset: 1
    value: 0x00040001
    source: "HIER_CustomTypeName 1 UWORD namelen; UBYTE name[namelen]; name of custom hierarchy type (not null terminated)"
    doc: "name of custom hierarchy type (not null terminated)"
    fields:
      - {name: namelen, type: UWORD, doc: "number of bytes in name"}
      - {name: name, type: UBYTE, count: namelen, text: true, errata: [R9], doc: "the custom hierarchy type's name"}
  HIER_HierStatus:
    base: HIER_TagBase
    offset: 2
    value: 0x00040002
    source: "HIER_HierStatus 2 ULONG status; status of hierarchy"
    doc: "status of hierarchy"
    fields:
      - {name: status, type: ULONG, flags: HIER_HierStatus}
  HIER_BoundingBox:
    base: HIER_TagBase
    offset: 3
    value: 0x00040003
    source: "HIER_BoundingBox 3 FLOAT low[3], high[3]; bounding box of hierarchy"
    doc: "bounding box of hierarchy"
    fields:
      - {name: low, type: FLOAT, count: 3, doc: "lowest corner of the hierarchy's bounding box (x, y, z)"}
      - {name: high, type: FLOAT, count: 3, doc: "highest corner (x, y, z)"}
  HIER_LampType:
    base: HIER_TagBase
    offset: 4
    value: 0x00040004
    source: "HIER_LampType 4 UWORD lamptype; lamp type/behaviour"
    doc: "lamp type/behaviour"
    fields:
      - {name: lamptype, type: UWORD, enum: HIER_LampType}
  HIER_Size:
    base: HIER_TagBase
    offset: 5
    value: 0x00040005
    source: "HIER_Size 5 COORFLOAT size[3]; size of axes"
    doc: "size of axes"
    fields:
      - {name: size, type: COORFLOAT, count: 3, doc: "the length of each of the node's axes (X, Y, Z; R33)"}
  HIER_Shear:
    base: HIER_TagBase
    offset: 6
    value: 0x00040006
    source: "HIER_Shear 6 COORFLOAT shear[6]; size of shear components"
    doc: >-
      size of shear components: 0 - X-axis Y-component, 1 - X-axis
      Z-component, 2 - Y-axis X-component, 3 - Y-axis Z-component, 4 -
      Z-axis X-component, 5 - Z-axis Y-component
    fields:
      - {name: shear, type: COORFLOAT, count: 6, doc: "shear components: X-axis Y and Z, Y-axis X and Z, Z-axis X and Y"}
  HIER_LocalOrigin:
    base: HIER_TagBase
    offset: 7
    value: 0x00040007
    source: "HIER_LocalOrigin 7 COORFLOAT locorig[3]; position wrt. parent's space"
    doc: "position wrt. parent's space"
    fields:
      - {name: locorig, type: COORFLOAT, unit: DISTANCEUNITS, count: 3}
  HIER_Velocity:
    base: HIER_TagBase
    offset: 8
    value: 0x00040008
    source: "HIER_Velocity 8 COORFLOAT velocity[3]; velocity wrt. parent's space"
    doc: "velocity wrt. parent's space"
    fields:
      - {name: velocity, type: COORFLOAT, count: 3, doc: "the node's velocity in its parent's space (x, y, z)"}
  HIER_Axes:
    base: HIER_TagBase
    offset: 9
    value: 0x00040009
    source: "HIER_Axes 9 COORFLOAT axes[3][3]; normalized axes row 0 - X axis row 1 - Y axis row 2 - Z axis"
    doc: "normalized axes: row 0 - X axis, row 1 - Y axis, row 2 - Z axis"
    fields:
      - {name: axes, type: COORFLOAT, count: 9, shape: [3, 3], doc: "the node's normalized axes in its parent's space: row 0 X, row 1 Y, row 2 Z (R33)"}
  HIER_YPRAngles:
    base: HIER_TagBase
    offset: 10
    value: 0x0004000A
    source: "HIER_YPRAngles 10 FLOAT yprang[3]; angles for yaw, pitch and roll"
    doc: "angles for yaw, pitch and roll"
    fields:
      - {name: yprang, type: FLOAT, unit: ANGLEUNITS, count: 3}
  HIER_XYZAngles:
    base: HIER_TagBase
    offset: 11
    value: 0x0004000B
    source: "HIER_XYZAngles 11 FLOAT xyzang[3]; angles for X, Y and Z-axis rotations in this order"
    doc: "angles for X, Y and Z-axis rotations in this order"
    fields:
      - {name: xyzang, type: FLOAT, unit: ANGLEUNITS, count: 3}
  HIER_Translate:
    base: HIER_TagBase
    offset: 12
    value: 0x0004000C
    source: "HIER_Translate 12 COORFLOAT trans[3]; translate last local origin using this vector"
    doc: "translate last local origin using this vector"
    fields:
      - {name: trans, type: COORFLOAT, unit: DISTANCEUNITS, count: 3}
  HIER_RelYPRAngles:
    base: HIER_TagBase
    offset: 13
    value: 0x0004000D
    source: "HIER_RelYPRAngles 13 FLOAT yprang[3]; relative angles for yaw, pitch and roll from last key-frame"
    doc: "relative angles for yaw, pitch and roll from last key-frame"
    fields:
      - {name: yprang, type: FLOAT, unit: ANGLEUNITS, count: 3}
  HIER_RelXYZAngles:
    base: HIER_TagBase
    offset: 14
    value: 0x0004000E
    source: "HIER_RelXYZAngles 14 FLOAT xyzang[3]; relative angles for X, Y and Z-axis rotations in this order from last key-frame"
    doc: "relative angles for X, Y and Z-axis rotations in this order from last key-frame"
    fields:
      - {name: xyzang, type: FLOAT, unit: ANGLEUNITS, count: 3}
  # ---- OBSV_TagBase+ (0x00050000) -------------------------------------
  OBSV_ObserverHierarchy:
    base: OBSV_TagBase
    offset: 0
    value: 0x00050000
    source: "OBSV_ObserverHierarchy 0 ULONG index; index to observer hierarchy"
    doc: "index to observer hierarchy"
    fields:
      - {name: index, type: ULONG, ref: HIER, errata: [R22]}
  OBSV_TargetHierarchy:
    base: OBSV_TagBase
    offset: 1
    value: 0x00050001
    source: "OBSV_TargetHierarchy 1 ULONG index; index to target hierarchy"
    doc: "index to target hierarchy"
    fields:
      - {name: index, type: ULONG, ref: HIER, errata: [R22]}
  OBSV_Observer:
    base: OBSV_TagBase
    offset: 2
    value: 0x00050002
    source: "OBSV_Observer 2 COORFLOAT Observer[3]; location of observer/camera"
    doc: "location of observer/camera"
    fields:
      - {name: Observer, type: COORFLOAT, count: 3, doc: "where the observer (camera) is (x, y, z)"}
  OBSV_Target:
    base: OBSV_TagBase
    offset: 3
    value: 0x00050003
    source: "OBSV_Target 3 COORFLOAT Target[3]; location of target"
    doc: "location of target"
    fields:
      - {name: Target, type: COORFLOAT, count: 3, doc: "where it looks (x, y, z)"}
  OBSV_Distance:
    base: OBSV_TagBase
    offset: 4
    value: 0x00050004
    source: "OBSV_Distance 4 COORFLOAT Distance[3]; distance to focal plane"
    doc: "distance to focal plane"
    fields:
      - {name: Distance, type: COORFLOAT, unit: DISTANCEUNITS, count: 3}
  OBSV_Orientation:
    base: OBSV_TagBase
    offset: 5
    value: 0x00050005
    source: "OBSV_Orientation 5 FLOAT yprang[3]; angles for yaw, pitch and roll of camera"
    doc: "angles for yaw, pitch and roll of camera"
    fields:
      - {name: yprang, type: FLOAT, unit: ANGLEUNITS, count: 3}
  OBSV_Tilt:
    base: OBSV_TagBase
    offset: 6
    value: 0x00050006
    source: "OBSV_Tilt 6 FLOAT tilt; tilt angle of camera"
    doc: "tilt angle of camera"
    fields:
      - {name: tilt, type: FLOAT, unit: ANGLEUNITS}
  OBSV_FieldofView:
    base: OBSV_TagBase
    offset: 7
    value: 0x00050007
    source: "OBSV_FieldofView 7 FLOAT separation; separation (for stereo)"
    doc: "field of view, in ANGLEUNITS (the source repeats OBSV_Separation's 'FLOAT separation; separation (for stereo)')"
    errata: [R20]
    fields:
      - {name: fieldofview, type: FLOAT, unit: ANGLEUNITS, errata: [R20]}
  OBSV_RecordingMedium:
    base: OBSV_TagBase
    offset: 8
    value: 0x00050008
    source: "OBSV_RecordingMedium 8 FLOAT recwidth, recheight; width/height of recording medium ie. 35mm film, CCD, etc."
    doc: "width/height of recording medium ie. 35mm film, CCD, etc."
    fields:
      - {name: recwidth, type: FLOAT, doc: "width of the recording medium (35 mm film, a CCD...)"}
      - {name: recheight, type: FLOAT, doc: "height of the recording medium"}
  OBSV_FocalLength:
    base: OBSV_TagBase
    offset: 9
    value: 0x00050009
    source: "OBSV_FocalLength 9 FLOAT FocalLength; focal length of lens : mm"
    doc: "focal length of lens : mm"
    fields:
      - {name: FocalLength, type: FLOAT, doc: "focal length of the lens, in mm"}
  OBSV_Aperture:
    base: OBSV_TagBase
    offset: 10
    value: 0x0005000A
    source: "OBSV_Aperture 10 FLOAT aperture; size of aperture in mm"
    doc: "size of aperture in mm"
    fields:
      - {name: aperture, type: FLOAT, doc: "size of the aperture, in mm"}
  OBSV_StopNumber:
    base: OBSV_TagBase
    offset: 11
    value: 0x0005000B
    source: "OBSV_StopNumber 11 FLOAT stopnum; stop number"
    doc: "stop number"
    fields:
      - {name: stopnum, type: FLOAT, doc: "the stop number (f-number)"}
  OBSV_ShutterSpeed:
    base: OBSV_TagBase
    offset: 12
    value: 0x0005000C
    source: "OBSV_ShutterSpeed 12 FLOAT shutspeed; shutter speed"
    doc: "shutter speed"
    fields:
      - {name: shutspeed, type: FLOAT, doc: "the shutter speed"}
  OBSV_Separation:
    base: OBSV_TagBase
    offset: 13
    value: 0x0005000D
    source: "OBSV_Separation 13 FLOAT separation; view separation (for stereoscopic views)"
    doc: "view separation (for stereoscopic views)"
    fields:
      - {name: separation, type: FLOAT, doc: "view separation for stereoscopic views"}
  # ---- DISP_TagBase+ (0x00060000) -------------------------------------
  DISP_WindowParms:
    base: DISP_TagBase
    offset: 0
    value: 0x00060000
    source: "DISP_WindowParms 0 WORD left, top, width, height; parameters of windows in virtual screen coordinates"
    doc: "parameters of windows in virtual screen coordinates"
    fields:
      - {name: left, type: WORD, doc: "the window's left edge, in virtual screen coordinates"}
      - {name: top, type: WORD, doc: "its top edge"}
      - {name: width, type: WORD, doc: "its width"}
      - {name: height, type: WORD, doc: "its height"}
  DISP_ViewStatus:
    base: DISP_TagBase
    offset: 1
    value: 0x00060001
    source: "DISP_ViewStatus 1 ULONG viewstatus; status of display"
    doc: "status of display"
    fields:
      - {name: viewstatus, type: ULONG, flags: DISP_ViewStatus}
  DISP_FrameRate:
    base: DISP_TagBase
    offset: 2
    value: 0x00060002
    source: "DISP_FrameRate 2 FLOAT framerate; framerate in display"
    doc: "framerate in display"
    fields:
      - {name: framerate, type: FLOAT, doc: "frame rate of the display"}
  # ---- BACK_TagBase+ (0x00070000) -------------------------------------
  BACK_GroundTexture:
    base: BACK_TagBase
    offset: 0
    value: 0x00070000
    source: "BACK_GroundTexture 0 ULONG texindex; index to ground texture"
    doc: "index to ground texture"
    fields:
      - {name: texindex, type: ULONG, ref: TXTR, errata: [R22]}
  BACK_SkyTexture:
    base: BACK_TagBase
    offset: 1
    value: 0x00070001
    source: "BACK_SkyTexture 1 ULONG texindex; index to sky texture"
    doc: "index to sky texture"
    fields:
      - {name: texindex, type: ULONG, ref: TXTR, errata: [R22]}
  BACK_EnviroTexture:
    base: BACK_TagBase
    offset: 2
    value: 0x00070002
    source: "BACK_EnviroTexture 2 ULONG texindex; index to environment texture ->Light Characteristics<-"
    doc: "index to environment texture"
    fields:
      - {name: texindex, type: ULONG, ref: TXTR, errata: [R22]}
  # ---- ATTR_LightTagBase+ (0x00080000): light characteristics ---------
  ATTR_ColourSize:
    base: ATTR_LightTagBase
    offset: 0
    value: 0x00080000
    source: "ATTR_ColourSize 0 UWORD cols; number of colour components for attribute"
    doc: "number of colour components for attribute"
    errata: [R18, R26]
    fields:
      - {name: cols, type: UWORD, doc: "number of colour components of the colours after it in the record (ctx.cols, R18)"}
  ATTR_Diffuse:
    base: ATTR_LightTagBase
    offset: 1
    value: 0x00080001
    source: "ATTR_Diffuse 1 ATTFLOAT diffuse[cols]; diffuse colour components"
    doc: "diffuse colour components"
    fields:
      - {name: diffuse, type: ATTFLOAT, count: ctx.cols, errata: [R18], doc: "diffuse colour, one value per colour component"}
  ATTR_Reflect:
    base: ATTR_LightTagBase
    offset: 2
    value: 0x00080002
    source: "ATTR_Reflect 2 ATTFLOAT reflect[cols]; reflected colour components"
    doc: "reflected colour components"
    fields:
      - {name: reflect, type: ATTFLOAT, count: ctx.cols, errata: [R18], doc: "reflected colour, one value per colour component"}
  ATTR_Transmit:
    base: ATTR_LightTagBase
    offset: 3
    value: 0x00080003
    source: "ATTR_Transmit 3 ATTFLOAT transmit[cols]; transmitted colour components"
    doc: "transmitted colour components"
    fields:
      - {name: transmit, type: ATTFLOAT, count: ctx.cols, errata: [R18], doc: "transmitted colour, one value per colour component"}
  ATTR_Ambient:
    base: ATTR_LightTagBase
    offset: 4
    value: 0x00080004
    source: "ATTR_Ambient 4 ATTFLOAT ambient [cols]; ambient colour components"
    doc: "ambient colour components"
    fields:
      - {name: ambient, type: ATTFLOAT, count: ctx.cols, errata: [R18], doc: "ambient colour, one value per colour component"}
  ATTR_Illumin:
    base: ATTR_LightTagBase
    offset: 5
    value: 0x00080005
    source: "ATTR_Illumin 5 ATTFLOAT illumin [cols]; illuminated colour components"
    doc: "illuminated colour components"
    fields:
      - {name: illumin, type: ATTFLOAT, count: ctx.cols, errata: [R18], doc: "illuminated (self-lit) colour, one value per colour component"}
  ATTR_Opacity:
    base: ATTR_LightTagBase
    offset: 6
    value: 0x00080006
    source: "ATTR_Opacity 6 ATTFLOAT opacity; illuminated colour components"
    doc: "opacity (the source repeats 'illuminated colour components')"
    fields:
      - {name: opacity, type: ATTFLOAT, doc: "opacity (the source repeats 'illuminated colour components' here)"}
  ATTR_IndexRefract:
    base: ATTR_LightTagBase
    offset: 7
    value: 0x00080007
    source: "ATTR_IndexRefract 7 FLOAT indexref[cols]; indices or refraction for each colour components 7-14 reserved for future light characteristics ->Highlight Parameters<-"
    doc: "indices of refraction for each colour components"
    fields:
      - {name: indexref, type: FLOAT, count: ctx.cols, errata: [R18], doc: "index of refraction, one per colour component"}
  # ---- ATTR_HighlightTagBase+ (0x00081000): highlight parameters ------
  ATTR_SpecHighLight:
    base: ATTR_HighlightTagBase
    offset: 0
    value: 0x00081000
    source: "ATTR_SpecHighLight 0 ATTFLOAT specularpercent, roughness; parameters for specular highlights"
    doc: "parameters for specular highlights"
    fields:
      - {name: specularpercent, type: ATTFLOAT, doc: "strength of the specular highlight"}
      - {name: roughness, type: ATTFLOAT, doc: "roughness of the surface for the specular highlight"}
  ATTR_PhongHighLight:
    base: ATTR_HighlightTagBase
    offset: 1
    value: 0x00081001
    source: "ATTR_PhongHighLight 1 ATTFLOAT phongpercent, phongsize; parameters for Phong highlights"
    doc: "parameters for Phong highlights"
    fields:
      - {name: phongpercent, type: ATTFLOAT, doc: "strength of the Phong highlight"}
      - {name: phongsize, type: ATTFLOAT, doc: "size (exponent) of the Phong highlight"}
  ATTR_HighlightColour:
    base: ATTR_HighlightTagBase
    offset: 2
    value: 0x00081002
    source: "ATTR_HighlightColour 2 ATTFLOAT highlight[cols]; highlight colour components 18-19 reserved for future highlight types ->Lamp Attributes<-"
    doc: "highlight colour components"
    fields:
      - {name: highlight, type: ATTFLOAT, count: ctx.cols, errata: [R18], doc: "highlight colour, one value per colour component"}
  # ---- ATTR_LampTagBase+ (0x00082000): lamp attributes ----------------
  ATTR_LightIntensity:
    base: ATTR_LampTagBase
    offset: 0
    value: 0x00082000
    source: "ATTR_LightIntensity 0 ATTFLOAT intensity; intensity of light source"
    doc: "intensity of light source"
    fields:
      - {name: intensity, type: ATTFLOAT, doc: "intensity of the light source"}
  ATTR_LightDirection:
    base: ATTR_LampTagBase
    offset: 1
    value: 0x00082001
    source: "ATTR_LightDirection 1 COORFLOAT dir[3]; direction of light source"
    doc: "direction of light source"
    fields:
      - {name: dir, type: COORFLOAT, count: 3, doc: "direction of the light source (x, y, z)"}
  ATTR_ConeLight:
    base: ATTR_LampTagBase
    offset: 2
    value: 0x00082002
    source: "ATTR_ConeLight 2 FLOAT coneangle, conedeltaangle, beamdistrib; parameters for conic light source"
    doc: "parameters for conic light source"
    fields:
      - {name: coneangle, type: FLOAT, unit: ANGLEUNITS}
      - {name: conedeltaangle, type: FLOAT, unit: ANGLEUNITS}
      - {name: beamdistrib, type: FLOAT, doc: "how the beam's intensity is distributed across the cone"}
  ATTR_AreaLight:
    base: ATTR_LampTagBase
    offset: 3
    value: 0x00082003
    source: "ATTR_AreaLight 3 UWORD width, height; sample grid size for area light source 24-30 reserved for future lamp characteristics ->Environmental Attributes<-"
    doc: "sample grid size for area light source"
    fields:
      - {name: width, type: UWORD, doc: "samples across the area light's grid"}
      - {name: height, type: UWORD, doc: "samples down the grid"}
  # ---- ATTR_EnviroTagBase+ (0x00083000): environmental attributes -----
  ATTR_Fog:
    base: ATTR_EnviroTagBase
    offset: 31
    value: 0x0008301F
    source: "ATTR_Fog 31 ATTFLOAT col[cols]; fog parameters FLOAT mindist; distance to start fog and fog colours"
    doc: "fog parameters: fog colours and distance to start fog"
    errata: [R15]
    fields:
      - {name: col, type: ATTFLOAT, count: ctx.cols, errata: [R18], doc: "fog colour, one value per colour component"}
      - {name: mindist, type: FLOAT, unit: DISTANCEUNITS}
  ATTR_DepthCue:
    base: ATTR_EnviroTagBase
    offset: 32
    value: 0x00083020
    source: "ATTR_DepthCue 32 ATTFLOAT col[cols]; depth cue parameters FLOAT mindist; FLOAT maxdist; min. and max. distance over which depth cueing will occur"
    doc: "depth cue parameters: min. and max. distance over which depth cueing will occur"
    errata: [R15]
    fields:
      - {name: col, type: ATTFLOAT, count: ctx.cols, errata: [R18], doc: "depth-cue colour, one value per colour component"}
      - {name: mindist, type: FLOAT, unit: DISTANCEUNITS}
      - {name: maxdist, type: FLOAT, unit: DISTANCEUNITS}
  ATTR_EnvironIllumin:
    base: ATTR_EnviroTagBase
    offset: 33
    value: 0x00083021
    source: "ATTR_EnvironIllumin 33 ATTFLOAT illum[cols]; ambient illumination color components"
    doc: "ambient illumination color components"
    errata: [R15]
    fields:
      - {name: illum, type: ATTFLOAT, count: ctx.cols, errata: [R18], doc: "ambient illumination of the environment, one value per colour component"}
  ATTR_EnvIndexRefract:
    base: ATTR_EnviroTagBase
    offset: 34
    value: 0x00083022
    source: "ATTR_EnvIndexRefract 34 FLOAT index; index of refraction of the environment 35-50 reserved for future environment attributes"
    doc: "index of refraction of the environment"
    errata: [R15]
    fields:
      - {name: index, type: FLOAT, doc: "index of refraction of the environment"}
  # ---- TXTR_TagBase+ (0x00090000) -------------------------------------
  TXTR_Default:
    base: TXTR_TagBase
    offset: 0
    value: 0x00090000
    source: "TXTR_Default 0 ULONG attindex; index to default attribute serve as a base attribute to provide defaults to values not modified by additional texture tags"
    doc: >-
      index to default attribute: serves as a base attribute to provide
      defaults to values not modified by additional texture tags
    errata: [R19]
    fields:
      - {name: attindex, type: ULONG, ref: ATTR, errata: [R22]}
  TXTR_RenderType:
    base: TXTR_TagBase
    offset: 1
    value: 0x00090001
    source: "TXTR_RenderType 1 ULONG rendertype; tags following this one will define textures for the specified type of rendering"
    doc: "tags following this one will define textures for the specified type of rendering"
    fields:
      - {name: rendertype, type: ULONG, flags: TXTR_RenderType}
  TXTR_Space:
    base: TXTR_TagBase
    offset: 2
    value: 0x00090002
    source: "TXTR_Space 2 UWORD size; the size of texture space"
    doc: "the size of texture space"
    errata: [R18, R26]
    fields:
      - {name: size, type: UWORD, doc: "dimensions of the texture space for the tags after it in the record (ctx.size, R18)"}
  TXTR_BoundingBox:
    base: TXTR_TagBase
    offset: 3
    value: 0x00090003
    source: "TXTR_BoundingBox 3 COORFLOAT low[size], high[size]; bounding box of n-dimensional texture space"
    doc: "bounding box of n-dimensional texture space"
    fields:
      - {name: low, type: COORFLOAT, count: ctx.size, errata: [R18], doc: "lowest corner of the n-dimensional texture space"}
      - {name: high, type: COORFLOAT, count: ctx.size, errata: [R18], doc: "highest corner"}
  TXTR_Center:
    base: TXTR_TagBase
    offset: 4
    value: 0x00090004
    source: "TXTR_Center 4 COORFLOAT cen[size]; limits of n-dimensional texture space"
    doc: "limits of n-dimensional texture space"
    fields:
      - {name: cen, type: COORFLOAT, count: ctx.size, errata: [R18], doc: "limits (centre) of the n-dimensional texture space"}
  TXTR_BitMap:
    base: TXTR_TagBase
    offset: 5
    value: 0x00090005
    source: "TXTR_BitMap 5 UWORD namelen; UBYTE name[namelen]; (not null terminated) UWORD channel; bitmap texture"
    doc: "bitmap texture"
    fields:
      - {name: namelen, type: UWORD, doc: "number of bytes in name"}
      - {name: name, type: UBYTE, count: namelen, text: true, doc: "(not null terminated)", errata: [R9]}
      - {name: channel, type: UWORD, doc: "the bitmap's channel (the source does not say more; converters write 0, R34)"}
  # ---- TXTR_AttribTagBase+ (0x00091000) -------------------------------
  TXTR_Checker:
    base: TXTR_AttribTagBase
    offset: 0
    value: 0x00091000
    source: "TXTR_Checker 0 COORFLOAT scale[size]; ULONG att[2]; checker texture"
    doc: "checker texture"
    fields:
      - {name: scale, type: COORFLOAT, count: ctx.size, errata: [R18], doc: "size of a square in each dimension of texture space"}
      - {name: att, type: ULONG, count: 2, ref: ATTR, errata: [R22]}
  TXTR_Gradient:
    base: TXTR_AttribTagBase
    offset: 1
    value: 0x00091001
    source: "TXTR_Gradient 1 ULONG att[size*2]; gradient texture"
    doc: "gradient texture"
    fields:
      - {name: att, type: ULONG, count: "ctx.size * 2", ref: ATTR, errata: [R18, R22]}
  TXTR_Brick:
    base: TXTR_AttribTagBase
    offset: 2
    value: 0x00091002
    source: "TXTR_Brick 2 COORFLOAT mortscale; thickness of mortar COORFLOAT scale[size]; size of brick ULONG attindex[2]; brick texture"
    doc: "brick texture"
    fields:
      - {name: mortscale, type: COORFLOAT, doc: "thickness of mortar"}
      - {name: scale, type: COORFLOAT, count: ctx.size, doc: "size of brick", errata: [R18]}
      - {name: attindex, type: ULONG, count: 2, ref: ATTR, errata: [R22]}
  TXTR_Wood:
    base: TXTR_AttribTagBase
    offset: 3
    value: 0x00091003
    source: "TXTR_Wood 3 float ringscale; ULONG lightcolour, indices to attributes for light-coloured wood, darkcolour; dark-coloured wood and base attributes"
    doc: "wood texture: indices to attributes for light-coloured wood, dark-coloured wood and base attributes"
    fields:
      - {name: ringscale, type: FLOAT, doc: "the source types it lower-case `float`", errata: [R5]}
      - {name: lightcolour, type: ULONG, ref: ATTR, errata: [R22]}
      - {name: darkcolour, type: ULONG, ref: ATTR, errata: [R22]}
  # ---- TXTR_NormalTagBase+ (0x00092000) -------------------------------
  TXTR_Wave:
    base: TXTR_NormalTagBase
    offset: 0
    value: 0x00092000
    source: "TXTR_Wave 0 BOOL displacement; FLOAT phase,amplitude, wavelength,damping; wave normal mapping"
    doc: "wave normal mapping"
    fields:
      - {name: displacement, type: BOOL, errata: [R5], doc: "whether the wave displaces the surface, or only its normals (BOOL)"}
      - {name: phase, type: FLOAT, doc: "phase of the wave"}
      - {name: amplitude, type: FLOAT, doc: "amplitude of the wave"}
      - {name: wavelength, type: FLOAT, doc: "wavelength of the wave"}
      - {name: damping, type: FLOAT, doc: "damping of the wave"}
  TXTR_BumpMap:
    base: TXTR_NormalTagBase
    offset: 1
    value: 0x00092001
    source: "TXTR_BumpMap 1 FLOAT minheight, maxheight; bump map texture (requires TXTR_BitMap tag to precede it)"
    doc: "bump map texture (requires TXTR_BitMap tag to precede it)"
    requires_before: TXTR_BitMap
    errata: [R23]
    fields:
      - {name: minheight, type: FLOAT, doc: "height the bitmap's lowest value gives"}
      - {name: maxheight, type: FLOAT, doc: "height its highest value gives"}
