"""The C library's zero-copy view (docs/view.md): it refuses every file with
decode's own error line, and reads every value of every file decode reads,
as decode does (`ob3d-c view` compares the digests of the two); the example
in the docs builds and prints the Python codec's values."""

from __future__ import annotations

import json
import math
import struct
import subprocess
from pathlib import Path

import ob3d
import pytest
from conftest import REPO
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from ob3d_conformance.properties import mutations
from ob3d_conformance.strategies import Documents
from ob3dgen.model import Schema

CLI = REPO / "build" / "c" / "ob3d-c"
ASAN_CLI = REPO / "build" / "c-asan" / "ob3d-c"
# under AddressSanitizer when it is built: a view must never read out of bounds
VIEW_CLI = ASAN_CLI if ASAN_CLI.exists() else CLI
CORPUS = REPO / "conformance" / "corpus"

pytestmark = pytest.mark.skipif(not CLI.exists(), reason="build/c is not built: run scripts/setup.sh")


def run(program: Path, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(program), *args], capture_output=True, text=True)


def agree(path: Path) -> None:
    """The view's answer for a file is decode's: its error line, or its values."""
    view = run(VIEW_CLI, "view", str(path))
    decode = run(CLI, "decode", str(path))
    if decode.returncode == 0:
        assert view.returncode == 0 and view.stdout.startswith("view ok:"), (path, view.stdout, view.stderr)
    else:
        assert (view.returncode, view.stderr) == (decode.returncode, decode.stderr), path


def test_every_valid_corpus_file_reads_through_the_view_as_decode_reads_it() -> None:
    files = sorted((CORPUS / "valid").glob("*.ob3d"))
    assert len(files) > 100
    for path in files:
        agree(path)


def test_every_invalid_corpus_file_gets_decode_s_error_line() -> None:
    files = sorted((CORPUS / "invalid").glob("*.ob3d"))
    assert len(files) > 30
    for path in files:
        done = run(VIEW_CLI, "view", str(path))
        assert done.returncode == 1 and done.stderr.count("\n") == 1, path
        agree(path)


SLOW = [HealthCheck.function_scoped_fixture, HealthCheck.too_slow]


@settings(max_examples=200, deadline=None, suppress_health_check=SLOW)
@given(data=st.data())
def test_generated_documents_and_their_mutations(schema: Schema, tmp_path: Path, data: st.DataObject) -> None:
    doc = data.draw(Documents(schema).documents())
    encoded = ob3d.encode(ob3d.from_json(json.dumps(doc)))
    path = tmp_path / "x.ob3d"
    for variant in (encoded, data.draw(mutations(encoded))):
        path.write_bytes(variant)
        agree(path)


def test_a_disagreement_would_show(tmp_path: Path) -> None:
    # the digests tell values apart: two files differing in one float bit digest differently
    def vert(bits: int) -> bytes:
        body = b"OB3D" + b"VERT" + struct.pack(">I", 24) + struct.pack(">III3I", 1, 1, 0x00010000, bits, 0, 0)
        return b"FORM" + struct.pack(">I", len(body)) + body

    digests = []
    for bits in (0x3F800000, 0x3F800001):
        path = tmp_path / f"{bits:x}.ob3d"
        path.write_bytes(vert(bits))
        done = run(CLI, "view", str(path))
        assert done.returncode == 0, done.stderr
        digests.append(done.stdout.split("digest ")[1].strip())
    assert digests[0] != digests[1]


def printed(token: str) -> str:
    """An IEEE float token of OB3D-JSON (docs/ob3d-json.md) as C's %.17g prints its value."""
    v = float(struct.unpack(">f" if len(token) == 8 else ">d", bytes.fromhex(token))[0])
    return ("-nan" if math.copysign(1.0, v) < 0 else "nan") if math.isnan(v) else f"{v:.17g}"


def test_the_docs_example_prints_the_python_codec_s_values(tmp_path: Path) -> None:
    exe = tmp_path / "view_positions"
    subprocess.run(
        ["cc", "-std=c99", "-Wall", "-Wextra", "-Wconversion", "-Werror",
         "-I", str(REPO / "generated" / "c" / "include"), str(REPO / "docs" / "examples" / "view_positions.c"),
         str(REPO / "build" / "c" / "libob3d.a"), "-lm", "-o", str(exe)],
        check=True,
    )  # fmt: skip
    for name in ("scene", "coorfloat-ieeedouble", "prim-surfaces"):
        path = CORPUS / "valid" / f"{name}.ob3d"
        want = []
        for chunk in json.loads(ob3d.to_json(ob3d.decode(path.read_bytes())))["chunks"]:
            for record in chunk.get("records", []):
                for tag in record.get("tags", []):
                    if tag["tag"] == "VERT_Position":
                        want.append("position " + " ".join(printed(v) for v in tag["position"]))
                    elif tag["tag"] == "PRIM_Points":
                        want.append(" ".join(["points", *(str(p) for p in tag["points"])]))
        got = subprocess.run([str(exe), str(path)], capture_output=True, text=True, check=True).stdout.splitlines()
        assert got == want and want, name
