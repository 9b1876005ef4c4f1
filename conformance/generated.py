"""The differential properties over the codecs of any generated tree
(``ob3d conformance --generated DIR --schema S``): the Python codec of
DIR/python as a testee process, the C and Rust programs that ``ob3d build
DIR`` made, and the construct oracle interpreting S.  The pinned corpus is
OB3D's own, so for another schema the properties are the test: documents
drawn from S's strategies must round-trip, encode to the same bytes and
decode to the same text in every codec, and mutated files must get the
same answer from each."""

from __future__ import annotations

import os
import sys
from pathlib import Path

from ob3dgen import targets
from ob3dgen.schema.model import Schema
from ob3dgen.targets.build import programs
from ob3dtools.codecs import StaleBuild, built_digest

from .properties import Codecs, Requester, run
from .protocol import InProcess, Testee
from .testee import oracle_handler

NAMES = targets.NAMES


def generated_codecs(tree: Path, schema: Schema, names: tuple[str, ...] = NAMES) -> Codecs:
    members: dict[str, Requester] = {}
    for name in names:
        if name == "python":
            path = os.pathsep.join([str(tree / "python"), os.environ.get("PYTHONPATH", "")])
            env = {**os.environ, "PYTHONPATH": path}
            members[name] = Testee([sys.executable, "-m", "ob3d_conformance.testee", "--codec", "python"], env=env)
        else:
            program = programs(tree)[name]
            if not program.exists():
                raise FileNotFoundError(f"{program} is not built: run ob3d build {tree}")
            built = built_digest(program)
            if built != schema.digest:
                raise StaleBuild(f"{program} was built from schema digest {built}, not {schema.digest} of "
                                 f"{schema.source_name}: run ob3d generate and ob3d build {tree}")
            members[name] = Testee([str(program), "serve"])
    members["oracle"] = InProcess(oracle_handler(schema))
    return Codecs(members, validity_only={"oracle"})


def run_generated(tree: Path, schema: Schema, names: tuple[str, ...], examples: int) -> int:
    codecs = generated_codecs(tree, schema, names)
    try:
        reports = run(schema, codecs, examples, shrink=True)
    finally:
        for _, c in codecs.all():
            if isinstance(c, Testee):
                c.close()
    failed = [r for r in reports if r.failure]
    for r in reports:
        state = f"FAILED\n{r.failure}" if r.failure else f"{r.examples} examples, {r.per_second:.0f} a second"
        print(f"Required.Property.{r.name} over {', '.join(names)} and the oracle: {state}")
    print(f"{len(reports) - len(failed)} passed, {len(failed)} failed")
    return 1 if failed else 0
