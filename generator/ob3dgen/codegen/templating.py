"""The one jinja environment every renderer starts from: the targets' code
templates (targets/common.py adds their filters) and the HTML reference's
pages (site/build.py, autoescaped).  A name a template uses that its context
lacks is an error, never an empty string; blocks take their line with them."""

from __future__ import annotations

from pathlib import Path

import jinja2


def environment(templates: Path, autoescape: bool = False) -> jinja2.Environment:
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(templates)),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
        autoescape=autoescape,
    )
