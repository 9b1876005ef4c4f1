"""`ob3d validate`: planted faults of every rule kind are found, with the rule,
the OB3D-JSON path and an offset that points at the tag (or record, or chunk)
concerned; a sound file has no finding.  Offsets are checked against the
bytes: the four bytes there are the tag's value from the spec's own table
(conformance/spec_tables.py), or the chunk's ID."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import ob3d
import pytest
from conftest import REPO
from ob3d_conformance import spec_tables
from ob3dgen.schema.loader import load_schema
from ob3dgen.targets import BUILT, NAMES, programs
from ob3dtools.inspect.validate import ERROR, WARNING, Finding
from ob3dtools.inspect.validate import validate as reference

SCHEMA = load_schema(REPO / "schema" / "ob3d.yaml", "schema/ob3d.yaml")
PROGRAMS = {codec: p for codec, p in programs(REPO / "build").items() if p.exists()}


def validate(schema: object, data: bytes, tmp: Path | None = None) -> list[Finding]:
    """The reference's findings (ob3dtools/inspect/validate.py, which reads the schema), after
    checking that every codec's validate() reports the same lines: the Python
    codec's ob3d.validate, and `validate` of each built codec's program."""
    findings = reference(SCHEMA, data)
    lines = [str(f) for f in findings]
    assert [str(f) for f in ob3d.validate(ob3d.decode(data))] == lines
    if PROGRAMS:
        import tempfile

        with tempfile.NamedTemporaryFile(suffix=".ob3d") as f:
            f.write(data)
            f.flush()
            for codec, program in PROGRAMS.items():
                done = subprocess.run([str(program), "validate", f.name], capture_output=True, text=True)
                assert done.stdout.splitlines() == lines, codec
                assert done.returncode == (1 if any(x.severity == ERROR for x in findings) else 0), codec
    return findings
ONE = "3f800000"  # IEEESINGLE 1.0
TWO = "40000000"


def vert(n: int) -> dict:  # type: ignore[type-arg]
    return {"id": "VERT", "records": [{"tags": [{"tag": "VERT_Position", "position": [ONE, ONE, ONE]}]}] * n}


def hier(*parents: int | None) -> dict:  # type: ignore[type-arg]
    records = []
    for p in parents:
        tags: list[dict] = [{"tag": "HIER_Type", "type": 2}]  # type: ignore[type-arg]
        if p is not None:
            tags.append({"tag": "OB3D_Parent", "parent": p})
        records.append({"tags": tags})
    return {"id": "HIER", "records": records}


def prim(*points: list[int]) -> dict:  # type: ignore[type-arg]
    return {"id": "PRIM", "records": [{"tags": [{"tag": "PRIM_Points", "points": p}]} for p in points]}


def encoded(*chunks: dict) -> bytes:  # type: ignore[type-arg]
    return ob3d.encode(ob3d.from_json(json.dumps({"format": "OB3D-JSON/1", "chunks": list(chunks)})))


def found(data: bytes) -> list[tuple[str, str, str]]:
    return [(f.severity, f.rule, f.path) for f in validate(SCHEMA, data)]


def at_tag(data: bytes, offset: int, tag: str) -> bool:
    return data[offset : offset + 4] == spec_tables.TAGS[tag].to_bytes(4, "big")


def test_a_sound_file_has_no_finding() -> None:
    data = encoded(hier(None, 0, 1), vert(3), prim([0, 1, 2], [2, 1, 0]))
    assert validate(SCHEMA, data) == []
    scene = (REPO / "conformance" / "corpus" / "valid" / "scene.ob3d").read_bytes()
    assert validate(SCHEMA, scene) == []


def test_an_index_past_the_records_it_names() -> None:
    """R22: PRIM_Points index into VERT; vertex 5 of 3 is out of range."""
    data = encoded(vert(3), prim([0, 1, 2], [0, 5, 1]))
    findings = validate(SCHEMA, data)
    assert [(f.severity, f.rule, f.path) for f in findings] == [
        (ERROR, "R22 index", "/chunks/1/records/1/tags/0/points/1")
    ]
    assert "is 5, but VERT has 3 records" in findings[0].message
    assert at_tag(data, findings[0].offset, "PRIM_Points")


def test_an_index_into_a_chunk_the_file_lacks() -> None:
    data = encoded(vert(2), {"id": "VERT", "records": [{"tags": [{"tag": "OB3D_Parent", "parent": 0}]}]})
    findings = validate(SCHEMA, data)
    assert (ERROR, "R22 index", "/chunks/1/records/0/tags/0/parent") in [(f.severity, f.rule, f.path) for f in findings]
    assert any("the file has no HIER chunk" in f.message for f in findings)


def test_repeated_chunks_index_as_one_array_and_are_reported() -> None:
    """R4a: two VERT chunks of 2 records are vertices 0..3 for PRIM_Points."""
    data = encoded(vert(2), vert(2), prim([0, 3], [4]))
    assert found(data) == [
        (WARNING, "R4a repeated", "/chunks/1"),
        (ERROR, "R22 index", "/chunks/2/records/1/tags/0/points/0"),
    ]
    f = validate(SCHEMA, data)[0]
    assert data[f.offset : f.offset + 4] == b"VERT"


def test_a_parent_loop() -> None:
    """HIER 1's parent is 2 and 2's is 1: no root; the loop is reported once."""
    data = encoded(hier(None, 2, 1))
    findings = validate(SCHEMA, data)
    assert [(f.severity, f.rule, f.path) for f in findings] == [
        (ERROR, "R22 cycle", "/chunks/0/records/1/tags/1/parent")
    ]
    assert findings[0].message.endswith("1 -> 2 -> 1") and at_tag(data, findings[0].offset, "OB3D_Parent")


def test_a_chunk_without_the_chunk_it_needs() -> None:
    """R23: EDGE needs VERT."""
    data = encoded({"id": "EDGE", "records": [{"points": [0, 0], "tags": []}]})
    kinds = found(data)
    assert kinds[0] == (ERROR, "R23 presence", "/chunks/0")
    assert data[validate(SCHEMA, data)[0].offset :][:4] == b"EDGE"


def test_a_tag_without_the_tag_it_needs_before_it() -> None:
    """R23: TXTR_BumpMap needs a TXTR_BitMap before it in its record."""
    bump = {"tag": "TXTR_BumpMap", "minheight": ONE, "maxheight": TWO}
    bitmap = {"tag": "TXTR_BitMap", "name": "b.iff", "channel": 0}
    attr = {"id": "ATTR", "records": [{"tags": []}]}
    bad = encoded(attr, {"id": "TXTR", "records": [{"name": "t", "tags": [bump]}]})
    good = encoded(attr, {"id": "TXTR", "records": [{"name": "t", "tags": [bitmap, bump]}]})
    assert found(bad) == [(ERROR, "R23 order", "/chunks/1/records/0/tags/0")]
    assert at_tag(bad, validate(SCHEMA, bad)[0].offset, "TXTR_BumpMap")
    assert found(good) == []


def test_a_tag_outside_its_chunk_s_list_is_a_warning() -> None:
    """R19: HIER_Type is listed for HIER only."""
    data = encoded({"id": "VERT", "records": [{"tags": [{"tag": "HIER_Type", "type": 2}]}]})
    assert found(data) == [(WARNING, "R19 tag list", "/chunks/0/records/0/tags/0")]


def test_keyframe_times_that_go_backwards() -> None:
    """R21: OB3D_TimeStamp 2.0, then 1.0, in one record."""
    stamps = [{"tag": "OB3D_TimeStamp", "timestamp": TWO}, {"tag": "OB3D_TimeStamp", "timestamp": ONE}]
    data = encoded({"id": "HIER", "records": [{"tags": stamps}]})
    findings = validate(SCHEMA, data)
    assert [(f.rule, f.path) for f in findings] == [("R21 keyframes", "/chunks/0/records/0/tags/1")]
    assert "earlier than the OB3D_TimeStamp before it" in findings[0].message
    assert at_tag(data, findings[0].offset, "OB3D_TimeStamp")
    assert found(encoded({"id": "HIER", "records": [{"tags": stamps[::-1]}]})) == []


def test_a_reserved_basis_number_needs_no_sbas_record() -> None:
    """R30: basis numbers 0..2 (the enum's names) stand without an SBAS chunk; 7 needs one."""
    basis = {"tag": "PRIM_SurfBasis", "ubasis": 1, "vbasis": 7}
    findings = validate(SCHEMA, encoded({"id": "PRIM", "records": [{"tags": [basis]}]}))
    assert [(f.rule, f.path) for f in findings] == [("R22 index", "/chunks/0/records/0/tags/0/vbasis")]


def test_the_command_line(tmp_path: Path) -> None:
    bad = tmp_path / "bad.ob3d"
    bad.write_bytes(encoded(vert(1), prim([0, 9])))
    done = subprocess.run(["ob3d", "validate", str(bad)], capture_output=True, text=True)
    assert done.returncode == 1
    assert done.stdout.startswith("error R22 index at offset ")
    assert "/chunks/1/records/0/tags/0/points/1:" in done.stdout
    assert done.stderr == "1 error(s), 0 warning(s)\n"
    listed = subprocess.run(["ob3d", "validate", str(bad), "--json"], capture_output=True, text=True)
    as_json = json.loads(listed.stdout)
    assert as_json["errors"] == 1 and as_json["findings"][0]["rule"] == "R22 index"
    good = tmp_path / "good.ob3d"
    good.write_bytes(encoded(vert(2), prim([0, 1])))
    assert subprocess.run(["ob3d", "validate", str(good)], capture_output=True, text=True).returncode == 0
    broken = REPO / "conformance" / "corpus" / "invalid"
    first = sorted(broken.glob("*.ob3d"))[0]
    done = subprocess.run(["ob3d", "validate", str(first)], capture_output=True, text=True)
    assert done.returncode == 1 and done.stdout == "" and "Traceback" not in done.stderr


SOME_VALID = sorted((REPO / "conformance" / "corpus" / "valid").glob("*.ob3d"))[::7]


@pytest.mark.parametrize("path", SOME_VALID, ids=lambda p: p.name)
def test_every_finding_points_into_the_file(path: Path) -> None:
    data = path.read_bytes()
    for f in validate(SCHEMA, data):
        assert 12 <= f.offset < len(data), f


def spln(*splines: tuple[int, int | None]) -> dict:  # type: ignore[type-arg]
    """SPLN records of (point count, basis number or None); every point is vertex 0."""
    records = []
    for n, basis in splines:
        tags = [] if basis is None else [{"tag": "SPLN_Basis", "basisnum": basis}]
        records.append({"points": [0] * n, "tags": tags})
    return {"id": "SPLN", "records": records}


def sbas(*bases: tuple[int, int]) -> dict:  # type: ignore[type-arg]
    return {"id": "SBAS", "records": [{"basisnum": b, "step": s, "Basis": [ONE] * 16} for b, s in bases]}


@pytest.mark.parametrize(
    ("splines", "bases", "bad"),
    [
        # R37: Bezier (0) steps by 3, so 4, 7, 10 points; B-spline (1) and Catmull-Rom (2) by 1
        ([(4, 0), (7, 0), (10, 0), (5, 1), (6, 2)], [], []),
        ([(6, 0), (3, 1)], [], [0, 1]),
        # an SBAS record gives its own step, and overrides a reserved number's (R23)
        ([(6, 5), (5, 5), (5, 0)], [(5, 2), (0, 1)], [1]),
        # step 0: exactly 4; no basis tag: not a cubic spline; an undefined basis: only its R22 finding
        ([(4, 6), (5, 6), (9, None), (5, 9)], [(6, 0)], [1]),
    ],
)
def test_cubic_spline_point_counts(splines: list, bases: list, bad: list) -> None:  # type: ignore[type-arg]
    chunks = [vert(1), spln(*splines)] + ([sbas(*bases)] if bases else [])
    data = encoded(*chunks)
    findings = [f for f in validate(SCHEMA, data) if f.rule == "R23 spline points"]
    assert [f.path for f in findings] == [f"/chunks/1/records/{r}/points" for r in bad]
    for f in findings:
        assert f.severity == ERROR and f.message.startswith("SPLN points has ")
    if bad == [0, 1] and not bases:
        assert findings[0].message == "SPLN points has 6, but a cubic spline on basis 0 has 4 + n*3"


@pytest.mark.parametrize("codec", ["reference", *NAMES])
def test_the_command_line_gives_every_codecs_findings_and_what_they_concern(codec: str, tmp_path: Path) -> None:
    """`ob3d validate --codec X --json`: the same findings from every validator, each
    with the chunk ID, record index and tag name its path names."""
    if codec in BUILT and codec not in PROGRAMS:
        pytest.skip(f"the {codec} codec is not built")
    data = encoded(hier(None, 2, 1), vert(3), prim([0, 1, 8]))
    path = tmp_path / "model.ob3d"
    path.write_bytes(data)
    done = subprocess.run(["ob3d", "validate", "--json", "--codec", codec, str(path)], capture_output=True, text=True)
    assert done.returncode == 1, done.stderr
    report = json.loads(done.stdout)
    assert report["errors"] == 2
    assert [(f["rule"], f["chunk"], f["record"], f["tag"]) for f in report["findings"]] == [
        ("R22 cycle", "HIER", 1, "OB3D_Parent"),
        ("R22 index", "PRIM", 0, "PRIM_Points"),
    ]
    assert [f["offset"] for f in report["findings"]] == [f.offset for f in reference(SCHEMA, data)]


@pytest.mark.parametrize(
    ("lines", "bad"),
    [
        # R38: where a PREF line writes them, TIMEBASE and ATTBASE are R8 decimals above zero
        ("TIMEBASE=25\nATTBASE=255\n", []),
        ("TIMEBASE=2.5\nATTBASE=1e3\n", []),
        ("TIMEBASE=.5\nATTBASE=+7\n", []),
        ("TIMEUNITS=SECONDS\n", []),  # unwritten: the default, 1
        ("TIMEBASE=0\n", [("TIMEBASE", "0", "TIMEFLOAT")]),
        ("ATTBASE=-1\n", [("ATTBASE", "-1", "ATTFLOAT")]),
        ("ATTBASE=abc\nTIMEBASE=1/25\n", [("TIMEBASE", "1/25", "TIMEFLOAT"), ("ATTBASE", "ABC", "ATTFLOAT")]),
        ("TIMEBASE=1E999\nATTBASE=inf\n", [("TIMEBASE", "1E999", "TIMEFLOAT"), ("ATTBASE", "INF", "ATTFLOAT")]),
        ("ATTBASE=1_0\n", [("ATTBASE", "1_0", "ATTFLOAT")]),  # Python's float() takes it; R8 does not
        ("TIMEBASE=5\nTIMEBASE=0\n", [("TIMEBASE", "0", "TIMEFLOAT")]),  # the last line of a name wins (R12)
        ("ATTBASE=\n", [("ATTBASE", "", "ATTFLOAT")]),
        ("ATTBASE=1\x7f" + "2" * 40 + "\n", [("ATTBASE", "1\\x7f" + "2" * 30 + "...", "ATTFLOAT")]),
    ],
)
def test_a_divisor_that_is_not_a_positive_number(lines: str, bad: list[tuple[str, str, str]]) -> None:
    """TIMEBASE or ATTBASE of 0, -1 or abc decoded, validated and showed without a word;
    every validator now says it, at the PREF chunk, with the value as R31 quotes it."""
    data = encoded({"id": "PREF", "Prefs": lines}, vert(1))
    findings = [f for f in validate(SCHEMA, data) if f.rule == "R38 divisor"]
    assert [(f.severity, f.path, f.offset) for f in findings] == [(ERROR, "/chunks/0", 12)] * len(bad)
    assert data[12:16] == b"PREF"
    words = "{}={} cannot divide {}'s integer variants: it must be a positive number"
    assert [f.message for f in findings] == [words.format(*b) for b in bad]
