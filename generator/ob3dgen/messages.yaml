# The message catalog: the words of every decode error line, and of the
# document errors the generated code and the runtimes share, declared once.
#
# Each codec writes `category at offset N: message (/schema/path)` for a file
# and `bad-model at /json/path: message` for a document; the cross-codec
# tests require the same line from every target.  The messages
# below are rendered into each target (Python ob3d/_messages.py, C
# src/ob3d_messages.h, Rust src/messages.rs) and into docs/messages.md, so
# that no target retypes them and a third-party reader can match them.
#
# text: the message, with {name} for a parameter; {FORM_TYPE} and
#   {PREF_CHUNK} are the schema's form type and PREF chunk ID, filled in
#   when the target is generated.
# params: each parameter's type: count (an unsigned count or size, decimal),
#   hex8 (eight lower-case hex digits), text (already quoted by the caller
#   with the show rule of docs/ob3d-json.md).
# category: the error category (the schema's errors: table) it goes with;
#   varies: the caller names it (a state variable's `missing`).

messages:
  # ------------------------------------------------------------ the container
  form-short:
    category: truncated
    text: "{have} bytes cannot hold a FORM header"
    params: {have: count}
    doc: "The input is shorter than the 12 bytes of a FORM header."
  form-not-iff:
    category: bad-form
    text: "not an {FORM_TYPE} file: it starts with {start}"
    params: {start: text}
    doc: "The input does not start with the container's form ID; `start` is its first ID, or ID and type."
  form-size-small:
    category: bad-size
    text: "FORM ckSize {size} cannot hold a form type"
    params: {size: count}
  form-other-type:
    category: bad-form
    text: "not an {FORM_TYPE} file: FORM {found}"
    params: {found: text}
  form-size-past:
    category: truncated
    text: "FORM ckSize {size} claims {more} bytes more than the input holds"
    params: {size: count, more: count}
  form-trailing:
    category: bad-size
    text: "{extra} bytes after the FORM"
    params: {extra: count}
  chunk-stray:
    category: bad-size
    text: "{extra} stray bytes cannot hold a chunk header"
    params: {extra: count}
  chunk-size-past:
    category: bad-size
    text: "chunk {id} ckSize {size} runs past the FORM's end"
    params: {id: text, size: count}
  chunk-pad-missing:
    category: bad-size
    text: "chunk {id}: its pad byte is missing at the FORM's end"
    params: {id: text}
  pref-second:
    category: bad-pref
    text: "a second {PREF_CHUNK} chunk (R4)"
    params: {}
    doc: "At most one PREF chunk stands in a FORM; the second is refused wherever it stands."
  # ------------------------------------------------------------ records and fields
  records-leftover:
    category: leftover-bytes
    text: "{extra} bytes after the chunk's last record (R13)"
    params: {extra: count}
  tag-unknown:
    category: unknown-tag
    text: "tag 0x{value} in record {record} is not defined by the schema (R17)"
    params: {value: hex8, record: count}
  short:
    category: truncated
    text: "{need} bytes needed, {left} left in the chunk"
    params: {need: count, left: count}
  count-too-large:
    category: too-large
    text: "{what} {n} needs at least {need} bytes, {left} left"
    params: {what: text, n: count, need: count, left: count}
    doc: "A count whose elements cannot fit in what is left, refused before anything is allocated (R28)."
  text-too-large:
    category: too-large
    text: "text of {n} bytes, {left} left in the chunk"
    params: {n: count, left: count}
  lines-no-newline:
    category: count-mismatch
    text: "the text does not end in a newline (R12)"
    params: {}
  lines-count:
    category: count-mismatch
    text: "{declared} lines declared, the text has {lines} (R12)"
    params: {declared: count, lines: count}
  state-unknown:
    category: varies
    text: "{tag}: {variable} is unknown here (R18)"
    params: {tag: text, variable: text}
    doc: "A size read from record state that nothing in the record set (its category is the state variable's `missing`)."
  # ------------------------------------------------------------ documents (bad-model, at a JSON path)
  model-multiple:
    category: bad-model
    text: "length must be a multiple of {factor}"
    params: {factor: count}
    doc: "An array sized by `n * factor` whose length is not a multiple of the factor."
  model-too-long:
    category: bad-model
    text: "too long for its {int_type} length"
    params: {int_type: text}
  model-parallel:
    category: bad-model
    text: "length must be {n} to match \"{first}\""
    params: {n: count, first: text}
    doc: "A later array of those one length sizes, whose length disagrees with the first's."
  model-size-rule:
    category: bad-model
    text: "holds {have} elements where its size rule gives {want} (R18)"
    params: {have: count, want: count}
  model-no-newline:
    category: bad-model
    text: "text must end in a newline (R12)"
    params: {}
  model-too-many-lines:
    category: bad-model
    text: "too many lines"
    params: {}
