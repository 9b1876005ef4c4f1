"""`ob3d iff`: the IFF-85 structure of real files from other programs, and the
one defect each broken one has, located where the IFF-85 rules put it.

The expectations come from ../shared/iff-samples/MANIFEST.md (which says what
is wrong with each file) and from the files' bytes, read here by hand."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest
from conftest import REPO
from ob3dgen.schema.loader import load_schema
from ob3dtools.inspect import iff

SAMPLES = REPO.parent / "shared" / "iff-samples"
needs_samples = pytest.mark.skipif(not SAMPLES.is_dir(), reason="../shared/iff-samples is not beside the checkout")


def run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["ob3d", "iff", *args], capture_output=True, text=True)


WELL_FORMED = [
    "lightwave/LWO2_hierarchy.lwo",
    "lightwave/LWOB_ConcavePolygon.lwo",
    "ilbm/ham5.iff",
    "ilbm/cdi_cl7.iff",
    "libiff/lookupproperty-nested.TEST",
    "libiff/validcat-wildcard.TEST",
    "libiff/pp-text.TEST",
]


@needs_samples
@pytest.mark.parametrize("name", WELL_FORMED)
def test_well_formed_files_are_walked_to_their_end(name: str) -> None:
    data = (SAMPLES / name).read_bytes()
    w = iff.walk(data)
    assert w.defect is None, w.defect
    assert w.root is not None and w.root.offset == 0
    # the top group covers the file (with its own pad), and every member's bytes lie inside its group
    assert 8 + w.root.size + (w.root.size & 1) == len(data)

    def inside(node: iff.Node) -> None:
        end = node.offset + 8 + node.size
        pos = node.offset + 12
        for m in node.members:
            assert m.offset == pos, (name, m.id)
            pos = m.offset + 8 + m.size + (m.size & 1)
            assert pos <= end
            if m.type is not None:
                inside(m)
        assert pos == end

    inside(w.root)


@needs_samples
def test_an_ilbm_lists_its_chunks_in_order() -> None:
    """ham5.iff, read by hand: FORM ILBM holding BMHD (20 bytes) first, BODY last."""
    data = (SAMPLES / "ilbm" / "ham5.iff").read_bytes()
    w = iff.walk(data)
    assert w.root is not None and (w.root.id, w.root.type) == (b"FORM", b"ILBM")
    ids = [m.id for m in w.root.members]
    assert ids[0] == b"BMHD" and w.root.members[0].size == int.from_bytes(data[16:20], "big") == 20
    assert ids[-1] == b"BODY"
    done = run(str(SAMPLES / "ilbm" / "ham5.iff"))
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines()[0].split()[:5] == ["FORM", "ILBM", str(len(data) - 8), "bytes", "at"]
    assert done.stdout.splitlines()[1].split()[:2] == ["BMHD", "20"]


# (file, category, offset, words in the message), each from the manifest's note
DEFECTS = [
    ("ilbm/cat_ilbm.iff", "bad-size", None, "runs past the end of the CAT"),  # CAT ckSize 4 bytes short
    ("ilbm/testcard_indexed2_amiga.iff", "bad-size", 13067, "pad byte lies outside the FORM"),  # odd FORM size 13059
    ("ilbm/sv5_idx8_rgx.iff", "bad-size", None, "runs past the end of the FORM"),
    ("ilbm/ps_testcard_rgb_maya.iff", "bad-form", 0, "'FOR4' is a reserved ID"),
    ("libiff/invalid.IFF", "bad-form", 0, "not an IFF file"),
    ("libiff/invalidid1.TEST", "bad-form", 12, "outside 0x20..0x7E"),
    ("libiff/invalidid2.TEST", "bad-form", 12, "starts with a space"),
    ("libiff/invalidformtype1.TEST", "bad-form", 8, "'TeSt' is not upper-case"),
    ("libiff/invalidformtype4.TEST", "bad-form", 8, "is a group ID"),
    ("libiff/invalidform-prop.TEST", "bad-form", 12, "a PROP in a FORM"),
    ("libiff/invalidcat-prop.TEST", "bad-form", 12, "a PROP in a CAT"),
    ("libiff/invalidcat-raw.TEST", "bad-form", 12, "a data chunk ABCD in a CAT"),
    ("libiff/invalidlist-raw.TEST", "bad-form", 12, "a data chunk ABCD in a LIST"),
    ("libiff/invalidprop.TEST", "bad-form", 24, "a FORM in a PROP"),
    ("libiff/invalidcat-contentstype.TEST", "bad-form", 56, "FORM SECO in a CAT of FIRS"),
    ("libiff/invalidlist-negsize.TEST", "bad-size", 28, "is negative as a LONG"),
    ("libiff/invalidform-size1.TEST", "bad-size", 28, "runs past the end of the FORM at 32"),
]


@needs_samples
@pytest.mark.parametrize(("name", "category", "offset", "words"), DEFECTS)
def test_each_broken_file_gets_its_one_defect(name: str, category: str, offset: int | None, words: str) -> None:
    data = (SAMPLES / name).read_bytes()
    d = iff.walk(data).defect
    assert d is not None and d.category == category and words in d.message, d
    if offset is not None:
        assert d.offset == offset, d
    done = run(str(SAMPLES / name))
    assert done.returncode == 1
    assert done.stderr.strip() == str(d) and "Traceback" not in done.stderr


@needs_samples
def test_the_cat_whose_size_is_short_still_lists_what_precedes_the_defect() -> None:
    """cat_ilbm.iff: the first FORM ILBM is read whole; the second runs 4 bytes past the CAT."""
    data = (SAMPLES / "ilbm" / "cat_ilbm.iff").read_bytes()
    w = iff.walk(data)
    assert w.root is not None and w.root.id == b"CAT " and int.from_bytes(data[4:8], "big") + 8 == len(data) - 4
    assert w.root.members[0].type == b"ILBM" and w.root.members[0].members
    done = run(str(SAMPLES / "ilbm" / "cat_ilbm.iff"))
    assert done.stdout.startswith("CAT  ILBM") and done.returncode == 1


def test_an_ob3d_file_names_its_chunks_with_the_schema() -> None:
    """Every valid corpus file: its chunks are named with the schema's meaning,
    and the record count the walker reads agrees with the codec's decode."""
    import ob3d

    schema = load_schema(REPO / "schema" / "ob3d.yaml", "schema/ob3d.yaml")
    counted = {c.name for c in schema.chunks if c.layout == "counted"}
    seen = 0
    for path in sorted((REPO / "conformance" / "corpus" / "valid").glob("*.ob3d")):
        data = path.read_bytes()
        w = iff.walk(data, schema)
        doc = ob3d.decode(data)
        assert w.root is not None and w.root.type == b"OB3D"
        for node, chunk in zip(w.root.members, doc.chunks, strict=False):
            name = node.id.decode("latin-1")
            if name in counted:
                n = len(chunk.records)  # type: ignore[union-attr]
                assert node.meaning.endswith(f"({n} record{'' if n == 1 else 's'})"), (path.name, name)
                seen += 1
    assert seen > 20
    one = next((REPO / "conformance" / "corpus" / "valid").glob("*.ob3d"))
    done = run(str(one), "--json")
    assert done.returncode in (0, 1), done.stderr
    tree = json.loads(done.stdout)
    assert tree["root"]["id"] == "FORM" and tree["root"]["type"] == "OB3D"


def test_bad_input_is_one_line_and_a_missing_file_an_io_error(tmp_path: Path) -> None:
    empty = tmp_path / "empty.iff"
    empty.write_bytes(b"")
    done = run(str(empty))
    assert done.returncode == 1
    assert done.stderr == "truncated at offset 0: 0 bytes cannot hold a chunk header at the start\n"
    missing = run(str(tmp_path / "nope.iff"))
    assert missing.returncode == 2 and missing.stderr.startswith(f"io-error at {tmp_path / 'nope.iff'}: cannot read:")
