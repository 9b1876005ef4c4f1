"""The generated codecs, one folder each; the registry is their one list.

``from ob3dgen import targets`` gives the registry's names (``TARGETS``,
``NAMES``, ``target()``...), so callers need not know where it lives.
"""

from __future__ import annotations

from .registry import ALL_KEYWORDS, BUILT, CONTRACT, NAMES, TARGETS, Target, codec_list, programs, target

__all__ = ["ALL_KEYWORDS", "BUILT", "CONTRACT", "NAMES", "TARGETS", "Target", "codec_list", "programs", "target"]
