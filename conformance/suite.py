"""Our codecs as testees: the Python codec and the oracle in this process, the
C and Rust codecs as long-lived programs speaking the protocol."""

from __future__ import annotations

from ob3dtools.codecs import NAMES, PROGRAMS, check_built

from .properties import Codecs, Requester
from .protocol import InProcess, Testee
from .testee import oracle_handler, python_handler

ALL = (*NAMES, "oracle")


def our_codecs(names: tuple[str, ...] = ALL) -> Codecs:
    members: dict[str, Requester] = {}
    for name in names:
        if name == "python":
            members[name] = InProcess(python_handler())
        elif name == "oracle":
            members[name] = InProcess(oracle_handler())
        else:
            program = PROGRAMS[name]
            check_built(program)
            members[name] = Testee([str(program), "serve"])
    return Codecs(members, validity_only={"oracle"} & set(names))


def close(codecs: Codecs) -> None:
    for _, c in codecs.all():
        if isinstance(c, Testee):
            c.close()
