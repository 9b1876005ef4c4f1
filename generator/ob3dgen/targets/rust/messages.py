"""The message catalog rendered for Rust: src/messages.rs."""

from __future__ import annotations

from ob3dgen.catalog.catalog import braced, messages, phrases, quoted
from ob3dgen.schema.model import Schema

_TYPES = {"count": "u64", "int": "i64", "hex8": "u32", "text": "&str"}


def rust_module(schema: Schema, header: str, variant: dict[str, str]) -> str:
    """src/messages.rs: one function per message that fails with it."""
    out = [
        f"// {header}",
        "//! The message catalog (generator/ob3dgen/catalog/messages.yaml): each function fails",
        "//! with a decode error's category and message, as every codec writes them.",
        "",
        "// A schema may leave some unused (no state without a default, no text).",
        "#![allow(dead_code)]",
        "",
        "use crate::errors::Category;",
        "use crate::runtime::{fail, Error, Problem};",
    ]
    for m in messages():
        args = "".join(f", {p}: {_TYPES[t]}" for p, t in m.params)
        body = braced(m, schema)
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
    out += [f"pub(crate) const P_{p.ident.upper()}: &str = {quoted(p.text)};" for p in phrases()]
    return "\n".join(out) + "\n"
