"""The message catalog (messages.yaml): every decode error message declared
once, with named, typed parameters, and rendered into each target.

A target's codec never spells a cataloged message; it calls the function
rendered here for it (Python ``_messages.py``, C ``ob3d_messages.h``, Rust
``messages.rs``), which also carries the message's category, so the error
line of every codec is the same by construction.  docs/messages.md is
rendered from the same catalog for the authors of third-party readers.
"""

from __future__ import annotations

import re
import textwrap
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import yaml

from .model import Schema
from .naming import ALL_KEYWORDS
from .paths import PACKAGE_DIR

CATALOG = PACKAGE_DIR / "messages.yaml"
_PARAM = re.compile(r"\{([A-Za-z_]+)\}")
_TYPES = ("count", "int", "hex8", "text")
_C_TYPES = {"count": "uint64_t ", "int": "int64_t ", "hex8": "uint32_t ", "text": "const char *"}
_C_FORMATS = {"count": "%llu", "int": "%lld", "hex8": "%08lx", "text": "%s"}
_C_CASTS = {"count": "(unsigned long long)", "int": "(long long)", "hex8": "(unsigned long)", "text": ""}
_RUST_TYPES = {"count": "u64", "int": "i64", "hex8": "u32", "text": "&str"}
_PY_TYPES = {"count": "int", "int": "int", "hex8": "int", "text": "str"}


@dataclass(frozen=True)
class Message:
    id: str
    category: str
    text: str
    params: tuple[tuple[str, str], ...]  # (name, type), in the order the text names them
    doc: str
    targets: tuple[str, ...] = ()  # the targets that meet it; () for all

    @property
    def ident(self) -> str:
        """The message's name as an identifier: ``form-short`` -> ``form_short``."""
        return self.id.replace("-", "_")

    def filled(self, schema: Schema) -> str:
        """The text with the schema's constants in place."""
        pref = schema.pref.chunk
        return self.text.replace("{FORM_TYPE}", schema.container.form_type).replace("{PREF_CHUNK}", pref)


@dataclass(frozen=True)
class Phrase:
    """A fixed piece of a message, passed as its parameter (json-syntax's
    ``what``) where the caller picks one of several."""

    id: str
    text: str

    @property
    def ident(self) -> str:
        return self.id.replace("-", "_")


@cache
def _load(path: Path) -> dict[str, dict]:  # type: ignore[type-arg]
    loaded: dict[str, dict] = yaml.safe_load(path.read_text(encoding="utf-8"))  # type: ignore[type-arg]
    return loaded


def _catalog() -> dict[str, dict]:  # type: ignore[type-arg]
    return _load(CATALOG)


@cache
def phrases() -> tuple[Phrase, ...]:
    return tuple(Phrase(pid, text) for pid, text in (_catalog().get("phrases") or {}).items())


def phrase(pid: str) -> Phrase:
    for p in phrases():
        if p.id == pid:
            return p
    raise KeyError(pid)


@cache
def messages() -> tuple[Message, ...]:
    raw = _catalog()["messages"]
    out = []
    for mid, m in raw.items():
        declared = dict(m.get("params") or {})
        named = [p for p in _PARAM.findall(m["text"]) if p not in ("FORM_TYPE", "PREF_CHUNK")]
        if sorted(named) != sorted(declared) or any(t not in _TYPES for t in declared.values()):
            raise ValueError(f"messages.yaml: {mid}: the text names {named}, params declare {declared}")
        clash = sorted(set(named) & ALL_KEYWORDS)
        if clash:  # a parameter is an argument name in every target's rendering
            raise ValueError(f"messages.yaml: {mid}: {clash} is a keyword of a target language")
        params = tuple((p, declared[p]) for p in named)
        out.append(Message(mid, m["category"], m["text"], params, m.get("doc", ""), tuple(m.get("targets") or ())))
    return tuple(out)


def meets(m: Message, target: str) -> bool:
    """Whether ``target`` meets message ``m`` (and so calls it)."""
    return not m.targets or target in m.targets


def message(mid: str) -> Message:
    for m in messages():
        if m.id == mid:
            return m
    raise KeyError(mid)


def example(schema: Schema, mid: str, **values: object) -> str:
    """A message with example values, as the docs show it."""
    text = message(mid).filled(schema)
    for name, value in values.items():
        text = text.replace("{" + name + "}", str(value))
    return text


def _split(text: str) -> list[str | tuple[str]]:
    """Literal runs and (parameter,) marks, in order."""
    out: list[str | tuple[str]] = []
    pos = 0
    for m in _PARAM.finditer(text):
        out.append(text[pos : m.start()])
        out.append((m.group(1),))
        pos = m.end()
    out.append(text[pos:])
    return [p for p in out if p != ""]


def _braced(m: Message, schema: Schema) -> str:
    """The body of a Python f-string or a Rust format string for ``m``: both
    spell a parameter ``{name}`` (``{name:08x}`` for hex8), double literal
    braces, and escape backslashes and double quotes alike."""
    body = ""
    for part in _split(m.filled(schema)):
        if isinstance(part, tuple):
            body += "{" + part[0] + (":08x" if dict(m.params)[part[0]] == "hex8" else "") + "}"
        else:
            body += part.replace("{", "{{").replace("}", "}}").replace("\\", "\\\\").replace('"', '\\"')
    return body


# ---------------------------------------------------------------- Python


def python_module(schema: Schema, header: str) -> str:
    """ob3d/_messages.py: one function per message, giving (category, text)."""
    lines = [
        f"# {header}",
        '"""The message catalog (generator/ob3dgen/messages.yaml): each function gives',
        "a decode error's category and message, as every codec writes them.\"\"\"",
        "",
        "from __future__ import annotations",
    ]
    for m in messages():
        args = ", ".join(f"{p}: {_PY_TYPES[t]}" for p, t in m.params)
        varies = m.category == "varies"
        if varies:
            args = "category: str, " + args
        body = _braced(m, schema)
        literal = f'f"{body}"' if m.params else f'"{body}"'
        lines += ["", "", f"def {m.ident}({args}) -> tuple[str, str]:"]
        if m.doc:
            doc = textwrap.wrap(m.doc, 112)
            lines += [f'    """{doc[0]}'] + [f"    {d}" for d in doc[1:]]
            lines[-1] += '"""'
        category = "category" if varies else f'"{m.category}"'
        line = f"    return {category}, {literal}"
        if len(line) > 120:
            line = f"    return (\n        {category},\n        {literal},\n    )"
        lines.append(line)
    lines += ["", ""]
    lines += [f"P_{p.ident.upper()} = {_quoted(p.text)}" for p in phrases()]
    return "\n".join(lines) + "\n"


def _quoted(text: str) -> str:
    """A string literal, alike in Python, C and Rust for the catalog's texts."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


# ---------------------------------------------------------------- C


def c_header(schema: Schema, header: str, error_const: dict[str, str]) -> str:
    """src/ob3d_messages.h: per message its format (``OB3D_T_<ID>``, for the
    rare caller that reports it as another category) and an inline function
    that fails with it."""
    out = [
        f"/* {header} */",
        "/* The message catalog (generator/ob3dgen/messages.yaml): each function fails",
        " * with a decode error's category and message, as every codec writes them. */",
        "#ifndef OB3D_MESSAGES_H",
        "#define OB3D_MESSAGES_H",
        "",
        '#include "ob3d_rt.h"',
    ]
    for m in messages():
        args = "".join(f", {_C_TYPES[t]}{p}" for p, t in m.params)
        fmt, vals = "", []
        for part in _split(m.filled(schema)):
            if isinstance(part, tuple):
                kind = dict(m.params)[part[0]]
                fmt += _C_FORMATS[kind]
                vals.append(f"{_C_CASTS[kind]}{part[0]}")
            else:
                literal = part.replace("\\", "\\\\").replace('"', '\\"')
                fmt += literal.replace("%", "%%") if m.params else literal
        call = ", ".join([f'"{fmt}"', *vals]) if vals else f'"%s", "{fmt}"'
        varies = m.category == "varies"
        cat_arg = "ob3d_error_category category, " if varies else ""
        cat_value = "category" if varies else error_const[m.category]
        if m.category == "bad-model":  # a document's problem: at a field, no offset
            head = f"static inline int ob3d_m_{m.ident}(ob3d_error *err, const char *field{args}) {{"
            body = f"    return ob3d_fail_model(err, field, {call});"
        else:
            where = f"{cat_arg}uint64_t offset, const char *path"
            head = f"static inline int ob3d_m_{m.ident}(ob3d_error *err, {where}{args}) {{"
            body = f"    return ob3d_fail(err, {cat_value}, offset, path, {call});"
        out += [
            "",
            f"/* {m.id}: {m.doc or m.text} */" if m.doc else f"/* {m.id} */",
            f'#define OB3D_T_{m.ident.upper()} "{fmt}"',
            head,
            body,
            "}",
        ]
    out += ["", "/* The phrases json-syntax's `what` is one of. */"]
    out += [f"#define OB3D_P_{p.ident.upper()} {_quoted(p.text)}" for p in phrases()]
    out += ["", "#endif"]
    return "\n".join(out) + "\n"


# ---------------------------------------------------------------- Rust


def rust_module(schema: Schema, header: str, variant: dict[str, str]) -> str:
    """src/messages.rs: one function per message that fails with it."""
    out = [
        f"// {header}",
        "//! The message catalog (generator/ob3dgen/messages.yaml): each function fails",
        "//! with a decode error's category and message, as every codec writes them.",
        "",
        "// A schema may leave some unused (no state without a default, no text).",
        "#![allow(dead_code)]",
        "",
        "use crate::errors::Category;",
        "use crate::runtime::{fail, Error, Problem};",
    ]
    for m in messages():
        args = "".join(f", {p}: {_RUST_TYPES[t]}" for p, t in m.params)
        body = _braced(m, schema)
        text = f'format!("{body}")' if m.params else f'"{body}".into()'
        varies = m.category == "varies"
        cat_arg = "category: Category, " if varies else ""
        cat_value = "category" if varies else f"Category::{variant[m.category]}"
        names = "".join(f", {p}" for p, _ in m.params)
        out += [""]
        out += [f"/// {m.id}: {m.doc}"] if m.doc else [f"/// {m.id}"]
        if m.category == "bad-model":  # a document's problem: at a field, no offset
            out += [
                "#[cold]",
                f"pub(crate) fn {m.ident}(field: &str{args}) -> Problem {{",
                f"    Problem::new(field, {m.ident}_text({names[2:]}))",
                "}",
            ]
        else:
            out += [
                "#[cold]",
                f"pub(crate) fn {m.ident}<T>({cat_arg}pos: usize, path: &str{args}) -> Result<T, Error> {{",
                f"    fail({cat_value}, pos, path, {m.ident}_text({names[2:]}))",
                "}",
            ]
        out += [
            "",
            f"/// The words of {m.id}, for a caller that reports them otherwise.",
            f"pub(crate) fn {m.ident}_text({args[2:]}) -> String {{",
            f"    {text}",
            "}",
        ]
    out += ["", "/// The phrases json-syntax's `what` is one of."]
    out += [f"pub(crate) const P_{p.ident.upper()}: &str = {_quoted(p.text)};" for p in phrases()]
    return "\n".join(out) + "\n"


def markdown(schema: Schema) -> str:
    """docs/messages.md: the catalog for the authors of third-party readers."""
    rows = [
        "# Decode error messages",
        "",
        "<!-- Made by `ob3d docs --messages docs/messages.md` from",
        "generator/ob3dgen/messages.yaml; tests/test_catalog.py fails when it is stale. -->",
        "",
        "Every codec of this toolkit reports a file it refuses as one line,",
        "`category at offset N: message (/schema/path)` ([ob3d-json.md](ob3d-json.md),",
        "[conformance.md](conformance.md)), and a document it refuses as",
        "`bad-model at /json/path: message`. Every message more than one target",
        "writes (decoding, reading OB3D-JSON, checking a model, writing a stream) is",
        "declared once, in the catalog below, and rendered into each",
        "target (Python `ob3d/_messages.py`, C `src/ob3d_messages.h`, Rust",
        "`src/messages.rs`), so they are the same in every codec by construction. A",
        "third-party reader that wants `--exact` agreement writes these words.",
        "",
        "A parameter is a *count* (decimal), *int* (signed decimal), *hex8* (eight lower-case hex digits) or",
        "*text* (a name, phrase, or chunk ID or value quoted by the show rule: printable ASCII as it is,",
        "other bytes as `\\xNN`, cut to 32 bytes with `...`). The category *varies* is",
        "the state variable's `missing` category in the schema.",
        "",
        f"The texts below are {schema.info.name}'s, with its form type and PREF chunk filled in.",
        "",
        "| id | category | message | parameters |",
        "|---|---|---|---|",
    ]
    for m in messages():
        params = ", ".join(f"`{p}` ({t})" for p, t in m.params) or "none"
        text = m.filled(schema).replace("|", "\\|")
        only = f" Met by {', '.join(m.targets)} only." if m.targets else ""
        rows.append(f"| `{m.id}` | `{m.category}` | `{text}` | {params}.{only} {m.doc} |".replace(" . ", " ").rstrip())
    rows += [
        "",
        "The `bad-model` messages above are a document's: the line is",
        "`bad-model at /json/path: message`. A document that is not JSON as OB3D-JSON",
        "reads it is `bad-model at /: not JSON: <what> at byte N` (json-syntax), where",
        "`what` is one of these phrases (docs/ob3d-json.md says where each points):",
        "",
        "| phrase | text |",
        "|---|---|",
    ]
    rows += [f"| `{p.id}` | `{p.text.replace('|', chr(92) + '|')}` |" for p in phrases()]
    rows += [
        "",
        "A message only one target can meet (a C null pointer, a Python object of",
        "another class, out of memory) is that target's own and not listed here.",
    ]
    return "\n".join(rows) + "\n"
