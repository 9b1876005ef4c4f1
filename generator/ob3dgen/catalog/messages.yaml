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

  model-int-range:
    category: bad-model
    text: "{value} does not fit in {bits} bits {kind}"
    params: {value: int, bits: count, kind: text}
    doc: "An integer too wide for its field; `kind` is signed or unsigned."
  model-float-variant:
    category: bad-model
    text: "a {found} value where PREF says {variant}"
    params: {found: text, variant: text}
    doc: "A float value of one encoding where the PREF settings choose another (R6); both are encoding names (ieee-single, charstring, ...)."
  model-float-range:
    category: bad-model
    text: "a {encoding} value out of range"
    params: {encoding: text}
    doc: "A float value's bits, or a whole-number variant's value, too wide for its encoding."
    targets: [python, c, ts]
  model-charstring-long:
    category: bad-model
    text: "a CHARSTRING longer than 65535 bytes"
    params: {}
  pref-variant:
    category: bad-pref
    text: "{setting}={value} is not one of {allowed} (R6)"
    params: {setting: text, value: text, allowed: text}
    doc: "A PREF line that names no variant of its kind; `value` is quoted by the show rule, `allowed` lists the variants, comma-separated. A document's PREF chunk gets the same words as a bad-model line."
  # ------------------------------------------------------------ reading OB3D-JSON (bad-model)
  json-syntax:
    category: bad-model
    text: "not JSON: {what} at byte {at}"
    params: {what: text, at: count}
    doc: "The text is not JSON as OB3D-JSON reads it; `what` is one of the phrases below, `at` the byte offset docs/ob3d-json.md gives for it."
  json-expected-object:
    category: bad-model
    text: "expected an object"
    params: {}
  json-missing-key:
    category: bad-model
    text: "missing key \"{key}\""
    params: {key: text}
    doc: "The first key missing from an object, in schema order."
  json-unexpected-keys:
    category: bad-model
    text: "unexpected keys in the object"
    params: {}
  json-expected-int:
    category: bad-model
    text: "expected an integer {lo}..{hi}"
    params: {lo: int, hi: int}
  json-expected-string:
    category: bad-model
    text: "expected a string"
    params: {}
  json-expected-list:
    category: bad-model
    text: "expected a list"
    params: {}
  json-expected-hex:
    category: bad-model
    text: "expected {digits} lower-case hex digits for {encoding}"
    params: {digits: count, encoding: text}
  json-expected-charstring:
    category: bad-model
    text: "expected a string for a CHARSTRING"
    params: {}
  json-tag-object:
    category: bad-model
    text: "a tag is an object with a \"tag\" name"
    params: {}
  json-tag-undefined:
    category: bad-model
    text: "tag '{name}' is not defined by the schema"
    params: {name: text}
  json-tag-extension:
    category: bad-model
    text: "{name} comes from extension {extension}"
    params: {name: text, extension: text}
    doc: "A tag of an extension whose \"extension\" key is missing or names another."
  json-chunk-object:
    category: bad-model
    text: "a chunk is an object with a string \"id\""
    params: {}
  json-chunk-id:
    category: bad-model
    text: "a chunk ID is four characters"
    params: {}
  json-raw-hex:
    category: bad-model
    text: "raw is an even number of lower-case hex digits"
    params: {}
  json-chunk-undefined:
    category: bad-model
    text: "chunk '{id}' is not defined by the schema; unknown chunks carry \"raw\""
    params: {id: text}
  json-format:
    category: bad-model
    text: "format must be '{format}'"
    params: {format: text}
  # ------------------------------------------------------------ writing (bad-model), streaming (io-error)
  chunk-too-big:
    category: bad-model
    text: "a chunk larger than 4 GiB cannot be framed"
    params: {}
  form-too-big:
    category: bad-model
    text: "a FORM larger than 4 GiB cannot be framed"
    params: {}
  not-records:
    category: bad-model
    text: "not a chunk of records"
    params: {}
    doc: "A record-by-record write of a chunk kind that holds no records."
  writer-form-size:
    category: bad-model
    text: "a FORM size must be 4 .. 2^32-1"
    params: {}
  writer-unseekable-form:
    category: bad-model
    text: "a sink that cannot seek needs the FORM size beforehand"
    params: {}
    targets: [python, c, ts]
  writer-unseekable-chunk:
    category: bad-model
    text: "a sink that cannot seek needs the chunk's size and count beforehand"
    params: {}
  writer-size-beyond:
    category: bad-model
    text: "a declared size beyond 2^32-1"
    params: {}
    targets: [python, c, ts]
  writer-count-beyond:
    category: bad-model
    text: "a declared count beyond {max}, what the count field holds"
    params: {max: count}
  writer-failed:
    category: bad-model
    text: "the writer has failed or is closed"
    params: {}
    targets: [python, c, ts]
    doc: "A call on a writer after one of its calls failed (what it wrote is not a whole FORM), or after it was closed."
  writer-no-chunk:
    category: bad-model
    text: "no chunk of records is open"
    params: {}
  writer-chunk-open:
    category: bad-model
    text: "the chunk of records is still open"
    params: {}
  writer-more-records:
    category: bad-model
    text: "more records than the {declared} declared"
    params: {declared: count}
  writer-records-max:
    category: bad-model
    text: "a chunk holds at most {max} records"
    params: {max: count}
  writer-bytes-written:
    category: bad-model
    text: "{written} bytes written, {declared} declared"
    params: {written: count, declared: count}
  writer-records-written:
    category: bad-model
    text: "{written} records written, {declared} declared"
    params: {written: count, declared: count}
  writer-form-written:
    category: bad-model
    text: "{written} FORM bytes written, {declared} declared"
    params: {written: count, declared: count}
  writer-pref-differs:
    category: bad-model
    text: "PREF's settings differ from those the chunks before it were written with (R4): give them to {opener}"
    params: {opener: text}
    doc: "A PREF chunk written after chunks whose floats were written with other settings; `opener` names the target's writer constructor."
  source-failed:
    category: io-error
    text: "the source ended or failed while reading"
    params: {}
    targets: [c, rust, ts]
  spool-unseekable:
    category: io-error
    text: "cannot spool a stream that cannot seek"
    params: {}
    targets: [c, rust]

# The `what` of json-syntax: the first problem met, left to right.
phrases:
  unexpected-end: "an unexpected end"
  nesting-too-deep: "nesting too deep"
  unexpected-character: "an unexpected character"
  key-not-string: "an object key that is not a string"
  missing-colon: "a missing ':'"
  missing-comma-object: "a missing ',' or '}'"
  missing-comma-array: "a missing ',' or ']'"
  duplicate-key: "a duplicate key"
  unterminated-string: "an unterminated string"
  bad-u-escape: "a bad \\u escape"
  outside-latin1: "a character outside ISO-8859-1 (R9)"
  bad-escape: "a bad escape"
  control-character: "a control character in a string"
  bad-utf8: "bad UTF-8"
  bad-number: "a bad number"
  leading-zero: "a number with a leading zero"
  non-integer: "a non-integer number, which OB3D-JSON never holds"
  integer-range: "an integer out of range"
  text-after: "text after the value"

# The findings of `ob3d validate` and of every codec's validate(): the
# meaning-level rules a file can break and still decode (docs/validate.md).
# Each has a severity, a rule (an erratum id and a short name) and a text.
# A {name} is filled in where the code is generated when the schema fixes it
# (a chunk, a tag, a field), else where the finding is made: {value}, {count},
# {k}, {chain}, and the {tag} and {chunk} of a tag list.
findings:
  presence: {severity: error, rule: R23 presence, text: "{chunk} needs {article} {need} chunk in the file"}
  repeated: {severity: warning, rule: R4a repeated, text: "a second {chunk} chunk: its records continue the first's for indexing"}
  tag-list: {severity: warning, rule: R19 tag list, text: "{tag} is not in {chunk}'s tag list"}
  order: {severity: error, rule: R23 order, text: "{tag} needs {before} before it in its record"}
  time-not-number: {severity: error, rule: R21 keyframes, text: "{tag} is not a number"}
  time-backwards: {severity: error, rule: R21 keyframes, text: "{tag} is earlier than the {tag} before it: time goes backwards"}
  spline-points: {severity: error, rule: R23 spline points, text: "{what} has {count}, but a cubic spline on basis {basis} has {minimum} + n*{step}"}
  index-absent: {severity: error, rule: R22 index, text: "{what} is {value}, but the file has no {chunk} chunk"}
  index-one: {severity: error, rule: R22 index, text: "{what} is {value}, but {chunk} has 1 record"}
  index-many: {severity: error, rule: R22 index, text: "{what} is {value}, but {chunk} has {count} records"}
  keyed: {severity: error, rule: R22 index, text: "{what} is {value}, but no {chunk} record has {key} {value}"}
  cycle: {severity: error, rule: R22 cycle, text: "{what} makes a loop of {chunk} records: {chain}"}
  divisor: {severity: error, rule: R38 divisor, text: "{variable}={value} cannot divide {floatkind}'s integer variants: it must be a positive number"}

# How a finding names an array element, joins a loop's records, and is printed.
finding_forms:
  element: "{what}[{k}]"
  chain-step: " -> "
  line: "{severity} {rule} at offset {offset}: {path}: {message}"
