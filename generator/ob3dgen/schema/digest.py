"""The digest of a schema's source texts, in a module of its own: the tools that
check a built program's digest (ob3dtools.codecs) must not import the YAML
loader to do it, since `ob3d decode` starts without it."""

from __future__ import annotations

import hashlib
from collections.abc import Sequence


def digest(texts: Sequence[str]) -> str:
    """The digest of a schema's source texts (the base schema's, then each
    extension's): what every built program answers, so that a harness can
    tell a program built from another schema (docs/revisions.md).

    >>> digest(["a"]) == digest(["a"]) != digest(["a", "b"])
    True
    >>> len(digest(["schema: {}"]))
    16
    """
    joined = "".join(hashlib.sha256(t.encode("utf-8")).hexdigest() + "\n" for t in texts)
    return hashlib.sha256(joined.encode("ascii")).hexdigest()[:16]
