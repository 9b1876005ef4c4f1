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
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import yaml

from ob3dgen.schema.model import Schema

CATALOG = Path(__file__).with_name("messages.yaml")
_PARAM = re.compile(r"\{([A-Za-z_]+)\}")
_TYPES = ("count", "int", "hex8", "text")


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
        # a parameter is an argument name in every target's rendering: tests/compiler/test_catalog.py
        # holds the names to every target's keywords (the catalog is the toolkit's, not a schema's)
        params = tuple((p, declared[p]) for p in named)
        out.append(Message(mid, m["category"], m["text"], params, m.get("doc", ""), tuple(m.get("targets") or ())))
    return tuple(out)


@dataclass(frozen=True)
class FindingText:
    """The words of one kind of validation finding (messages.yaml ``findings``)."""

    id: str
    severity: str
    rule: str
    text: str

    @property
    def ident(self) -> str:
        return self.id.replace("-", "_")

    def filled(self, **names: str) -> str:
        """The text with the names the schema fixes in place; the others stay ``{name}``."""
        text = self.text
        for name, value in names.items():
            text = text.replace("{" + name + "}", value)
        return text


@cache
def findings() -> dict[str, FindingText]:
    raw = _catalog()["findings"]
    return {fid: FindingText(fid, f["severity"], f["rule"], f["text"]) for fid, f in raw.items()}


@cache
def finding_forms() -> dict[str, str]:
    forms: dict[str, str] = _catalog()["finding_forms"]
    return forms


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


def split(text: str) -> list[str | tuple[str]]:
    """Literal runs and (parameter,) marks, in order."""
    out: list[str | tuple[str]] = []
    pos = 0
    for m in _PARAM.finditer(text):
        out.append(text[pos : m.start()])
        out.append((m.group(1),))
        pos = m.end()
    out.append(text[pos:])
    return [p for p in out if p != ""]


def braced(m: Message, schema: Schema) -> str:
    """The body of a Python f-string or a Rust format string for ``m``: both
    spell a parameter ``{name}`` (``{name:08x}`` for hex8), double literal
    braces, and escape backslashes and double quotes alike."""
    body = ""
    for part in split(m.filled(schema)):
        if isinstance(part, tuple):
            body += "{" + part[0] + (":08x" if dict(m.params)[part[0]] == "hex8" else "") + "}"
        else:
            body += part.replace("{", "{{").replace("}", "}}").replace("\\", "\\\\").replace('"', '\\"')
    return body


def quoted(text: str) -> str:
    """A string literal, alike in Python, C and Rust for the catalog's texts."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def markdown(schema: Schema) -> str:
    """docs/messages.md: the catalog for the authors of third-party readers."""
    rows = [
        "# Decode error messages",
        "",
        "<!-- Made by `ob3d docs --messages docs/messages.md` from",
        "generator/ob3dgen/catalog/messages.yaml; tests/compiler/test_catalog.py fails when it is stale. -->",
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
        "",
        "## Validation findings",
        "",
        "`validate()` in every codec, and `ob3d validate`, report the meaning-level",
        "rules a file breaks and still decodes ([validate.md](validate.md)), one line each:",
        f"`{finding_forms()['line']}`. Their texts:",
        "",
        "| id | severity | rule | message |",
        "|---|---|---|---|",
    ]
    rows += [f"| `{f.id}` | {f.severity} | {f.rule} | `{f.text}` |" for f in findings().values()]
    rows += [
        "",
        f"An array element is named `{finding_forms()['element']}`; a loop's records are joined by "
        f"`{finding_forms()['chain-step']}`.",
    ]
    return "\n".join(rows) + "\n"
