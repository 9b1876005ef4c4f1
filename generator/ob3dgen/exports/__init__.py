"""Descriptions of the format for other tools, generated from the schema as the
codecs are, but not codecs: they read files in someone else's runtime, write
none, and keep none of our error lines, so the cross-codec machinery (the
target registry) does not list them.

``ob3d generate`` writes each under ``generated/<name>/`` beside the codecs
and ``--check`` keeps it fresh; ``ob3d generate --target <name>`` writes one.
"""

from __future__ import annotations

from .kaitai import KaitaiExport

EXPORTS = (KaitaiExport,)
