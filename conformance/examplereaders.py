"""The example third-party readers of conformance/examples/ and the failure
list each keeps: what `ob3d refresh` regenerates after a schema revision
(docs/revisions.md), so that the lists name the new corpus entries the
examples cannot read, as any third party's list would."""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

EXAMPLES_DIR = Path(__file__).resolve().parent / "examples"


@dataclass(frozen=True)
class ExampleReader:
    failure_list: str  # its file under conformance/examples/
    role: str  # the ob3d conformance option that runs it
    command: str  # {python} and {dir} are filled in

    def argv(self, python: str = sys.executable) -> list[str]:
        command = self.command.format(python=python, dir=EXAMPLES_DIR)
        return [self.role, command, "--failure-list", str(EXAMPLES_DIR / self.failure_list)]


EXAMPLE_READERS = (
    ExampleReader("toy_reader.failures", "--reader", "{python} {dir}/toy_reader.py {{file}}"),
    ExampleReader("toy_testee.failures", "--testee", "{python} {dir}/toy_reader.py --testee"),
)
