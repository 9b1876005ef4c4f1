"""The zero-copy views of the C library and the Rust crate (docs/view.md):
each refuses every file with its decode's own error line, and reads every
value of every file decode reads, as decode does (`ob3d-c view` and
`ob3d-rs view` compare the digests of the two); the C and Rust digests of a
file are the same; the C example in the docs builds and prints the Python
codec's values."""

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
from ob3dgen.schema.model import Schema
from ob3dgen.targets import TARGETS
from ob3dtools.codecs import PROGRAMS

# the codecs with a view, and their programs; C's under AddressSanitizer when
# that build is there, so that a view never reads out of bounds unseen
VIEWS = [t.name for t in TARGETS if "view" in t.serves]
ASAN = {"c": REPO / "build" / "c-asan" / "ob3d-c"}
CORPUS = REPO / "conformance" / "corpus"
CLI = PROGRAMS["c"]

pytestmark = pytest.mark.skipif(
    not all(PROGRAMS[n].exists() for n in VIEWS), reason="the codecs are not built: run scripts/setup.sh"
)


def run(program: Path, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(program), *args], capture_output=True, text=True)


def agree(path: Path) -> list[str]:
    """Each view's answer for a file is its decode's: the error line, or the
    values; the digests of all views (of a file decode reads)."""
    digests = []
    for name in VIEWS:
        program = PROGRAMS[name]
        viewer = ASAN[name] if ASAN.get(name, Path("/nonexistent")).exists() else program
        view = run(viewer, "view", str(path))
        decode = run(program, "decode", str(path))
        if decode.returncode == 0:
            assert view.returncode == 0 and view.stdout.startswith("view ok:"), (name, path, view.stdout, view.stderr)
            digests.append(view.stdout.split("digest ")[1].strip())
        else:
            assert (view.returncode, view.stderr) == (decode.returncode, decode.stderr), (name, path)
    return digests


def test_every_valid_corpus_file_reads_through_the_views_as_decode_reads_it() -> None:
    assert len(VIEWS) >= 2
    files = sorted((CORPUS / "valid").glob("*.ob3d"))
    assert len(files) > 100
    for path in files:
        digests = agree(path)
        # C and Rust digest every value alike: each reads what the other reads
        assert len(digests) == len(VIEWS) and len(set(digests)) == 1, (path, digests)


def test_every_invalid_corpus_file_gets_decode_s_error_line() -> None:
    files = sorted((CORPUS / "invalid").glob("*.ob3d"))
    assert len(files) > 30
    for path in files:
        for name in VIEWS:
            done = run(PROGRAMS[name], "view", str(path))
            assert done.returncode == 1 and done.stderr.count("\n") == 1, (name, path)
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
        assert len(set(agree(path))) <= 1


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


def test_the_rust_view_example_prints_what_the_decode_example_prints() -> None:
    crate, target = REPO / "generated" / "rust" / "Cargo.toml", REPO / "build" / "rust"
    where = ["--manifest-path", str(crate), "--target-dir", str(target)]
    subprocess.run(["cargo", "build", "--quiet", "--release", "--examples", *where], check=True)
    examples = REPO / "build" / "rust" / "release" / "examples"
    for name in ("scene", "coorfloat-ieeedouble", "prim-surfaces"):
        path = str(CORPUS / "valid" / f"{name}.ob3d")
        viewed = run(examples / "view", path)
        decoded = run(examples / "decode", path)
        assert viewed.returncode == decoded.returncode == 0, viewed.stderr + decoded.stderr
        lines = [line for line in decoded.stdout.splitlines() if line.startswith("  record ")]
        assert viewed.stdout.splitlines()[1:] == lines and (lines or name == "prim-surfaces"), name


def test_bench_times_the_view_as_the_held_out_check_asks(tmp_path: Path) -> None:
    # `ob3d bench --codec C --file F --op view --json`: the codec's name in any case, one JSON line
    from conftest import ob3d_cli

    path = CORPUS / "valid" / "scene.ob3d"
    for codec in ("C", *VIEWS):
        done = ob3d_cli("bench", "--codec", codec, "--file", str(path), "--op", "view", "--repeat", "2", "--json")
        assert done.returncode == 0, done.stderr
        result = json.loads(done.stdout)
        assert result["codec"] == codec.lower() and result["op"] == "view" and result["bytes"] == path.stat().st_size
    refused = ob3d_cli("bench", "--codec", "python", "--file", str(path), "--op", "view")
    assert refused.returncode == 2 and "the codecs with one: " + ", ".join(VIEWS) in refused.stderr


RECORD_WALK = r"""
#include "ob3d.h"
#include <stdio.h>
#include <stdlib.h>
/* Every record of every PRIM chunk, visiting all of record k's tags when k % 3 == 0,
 * only its first when k % 3 == 1, and none when k % 3 == 2: the cursor must find
 * the next record whichever the caller did (by the tag iterator, or by skipping). */
int main(int argc, char **argv) {
    FILE *f = fopen(argv[1], "rb");
    static uint8_t buf[1 << 20];
    size_t len = fread(buf, 1, sizeof buf, f), at = 0;
    ob3d_view v;
    ob3d_error err;
    ob3d_chunk_view c;
    (void)argc;
    fclose(f);
    if (ob3d_view_open(buf, len, &v, &err) != 0) return 1;
    while (ob3d_view_chunk(&v, &at, &c)) {
        ob3d_record_cursor rc = ob3d_record_cursor_start();
        ob3d_prim_record_view rec;
        uint32_t k = 0;
        while (ob3d_view_prim_record(&v, &c, &rc, &rec)) {
            ob3d_tag_view t;
            uint32_t seen = 0;
            printf("record %lu: %lu tags", (unsigned long)k, (unsigned long)rec.tags.count);
            while ((k % 3 == 0 || (k % 3 == 1 && seen < 1)) && ob3d_view_tag(&v, &rec.tags, &t)) {
                printf(" %08lx", (unsigned long)t.id);
                seen++;
            }
            printf("\n");
            k++;
        }
    }
    return 0;
}
"""


def test_records_are_found_whether_or_not_their_tags_were_visited(tmp_path: Path) -> None:
    source, exe = tmp_path / "walk.c", tmp_path / "walk"
    source.write_text(RECORD_WALK)
    include, lib = REPO / "generated" / "c" / "include", REPO / "build" / "c" / "libob3d.a"
    subprocess.run(["cc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-I", str(include), str(source), str(lib),
                    "-lm", "-o", str(exe)], check=True)  # fmt: skip
    from ob3dgen.schema.loader import load_schema

    tags = {t.name: t.value for t in load_schema(REPO / "schema" / "ob3d.yaml").tags}
    checked = 0
    for name in ("scene", "prim-surfaces", "prim-solids"):
        path = CORPUS / "valid" / f"{name}.ob3d"
        want = []
        for chunk in json.loads(ob3d.to_json(ob3d.decode(path.read_bytes())))["chunks"]:
            if chunk["id"] != "PRIM":
                continue
            for k, record in enumerate(chunk["records"]):
                ids = [tags[t["tag"]] for t in record["tags"]]
                shown = ids if k % 3 == 0 else ids[:1] if k % 3 == 1 else []
                want.append(f"record {k}: {len(ids)} tags" + "".join(f" {i:08x}" for i in shown))
        got = run(exe, str(path)).stdout.splitlines()
        assert got == want, name
        checked += len(want)
    assert checked >= 6
