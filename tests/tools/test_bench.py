"""ob3d bench's report: one row per codec, workload and op, the floor once per mesh."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from ob3dtools.bench import compare, harness, workloads
from ob3dtools.codecs import PROGRAMS


def test_a_small_run_reports_each_measure_once(tmp_path: Path) -> None:
    harness.run(["floor", "python", "python-pure"], [300], 5, 1, tmp_path, [])
    rows = [(r["codec"], r["workload"], r["op"]) for r in json.loads((tmp_path / "results.json").read_text())]
    # the floor decodes meshes only (it is a mesh decoder) and encodes nothing; asking for
    # it by name does not measure it twice (regression: two identical floor rows a mesh)
    assert sorted(rows) == sorted([
        ("floor", "mesh-300", "decode"),
        ("python", "mesh-300", "decode"), ("python", "mesh-300", "encode"),
        ("python", "rich-5", "decode"), ("python", "rich-5", "encode"),
        # the pure-Python codec under the accelerated one
        ("python-pure", "mesh-300", "decode"), ("python-pure", "mesh-300", "encode"),
        ("python-pure", "rich-5", "decode"), ("python-pure", "rich-5", "encode"),
    ])  # fmt: skip
    table = (tmp_path / "results.md").read_text()
    assert "| mesh-300 | python-pure | decode |" in table


def _file_codecs() -> list[str]:
    """The codecs `ob3d bench --file` can run here, with the floor and the Kaitai peers where built."""
    from ob3dgen.exports.kaitai import compiler
    from ob3dtools.codecs import NAMES, PROGRAMS

    names = [n for n in NAMES if n == "python" or PROGRAMS[n].exists()]
    names += ["python-pure", "floor"]
    names += ["kaitai"] if compiler.python_available() is None else []
    names += ["kaitai-js"] if compiler.js_available() is None else []
    return names


def test_bench_of_a_file_a_codec_refuses_is_its_error_line_not_a_traceback() -> None:
    # ob3d bench --file printed a CalledProcessError traceback for a file a codec
    # refused, and the C bench and the floor had written half a JSON object first
    import struct

    from conftest import REPO, ob3d_cli
    from ob3dtools.codecs import NAMES

    path = REPO / "conformance" / "corpus" / "invalid" / "bytes-after-form.ob3d"
    data = path.read_bytes()
    form_end = 8 + struct.unpack(">I", data[4:8])[0]
    decoded = f"bad-size at offset {form_end}: {len(data) - form_end} bytes after the FORM (/container)"
    for codec in _file_codecs():
        done = ob3d_cli("bench", "--codec", codec, "--file", str(path), "--repeat", "1", "--json")
        assert done.returncode == 1 and done.stdout == "", (codec, done)
        assert "Traceback" not in done.stderr and len(done.stderr.splitlines()) == 1, (codec, done.stderr)
        line = done.stderr.strip()
        assert line.startswith(f"ob3d bench: {codec} decode of {path}: "), line
        if codec in (*NAMES, "python-pure"):
            assert line.endswith(f": {decoded}"), line  # the codec's own error line, as decode gives it
        else:
            assert line.split(": ", 2)[2].startswith(("refused: ", "not a valid mesh workload")), line


def test_each_codec_given_with_a_file_is_measured_side_by_side() -> None:
    # with --file only the first --codec was measured; the others were dropped without a word
    from conftest import REPO, ob3d_cli
    from ob3dtools.codecs import NAMES

    path = REPO / "conformance" / "corpus" / "valid" / "scene.ob3d"
    codecs = [c for c in _file_codecs() if c in (*NAMES, "python-pure")]  # ours, not the peers
    args = [arg for c in codecs for arg in ("--codec", c.upper())]
    done = ob3d_cli("bench", *args, "--codec", codecs[0], "--file", str(path), "--repeat", "2", "--json")
    assert done.returncode == 0, done.stderr
    rows = [json.loads(line) for line in done.stdout.splitlines()]
    assert [r["codec"] for r in rows] == codecs  # in the order given, a codec named twice measured once
    assert all(r["bytes"] == path.stat().st_size and r["op"] == "decode" and r["median_s"] > 0 for r in rows)
    missing = ob3d_cli("bench", "--codec", "c", "--file", str(path.with_name("no-such-file.ob3d")))
    assert missing.returncode == 2 and missing.stderr.strip().endswith("cannot read: No such file or directory")


def test_the_floor_refuses_what_a_correct_decoder_of_the_mesh_refuses(tmp_path: Path) -> None:
    # the floor read a mesh with bytes after its FORM, or a FORM whose last chunk
    # overran it by its pad byte, as if it were whole
    import subprocess

    from ob3dtools.bench import workloads

    mesh = workloads.mesh(50)
    floor = str(harness.floor_program())

    def runs(data: bytes) -> subprocess.CompletedProcess[str]:
        path = tmp_path / "m.ob3d"
        path.write_bytes(data)
        return subprocess.run([floor, str(path), "1"], capture_output=True, text=True, check=False)

    assert runs(mesh).returncode == 0 and json.loads(runs(mesh).stdout)["times"]
    for broken in (mesh + b"\0\0", mesh[:-1], mesh[:4] + (len(mesh) - 7).to_bytes(4, "big") + mesh[8:-1]):
        done = runs(broken)
        assert done.returncode == 1 and done.stdout == "", done
        assert done.stderr.startswith("not a valid mesh workload"), done.stderr


def test_a_restream_that_fails_leaves_no_copy_and_never_overwrites_one(tmp_path: Path) -> None:
    # the Python restream left FILE.copy behind when the file was refused, and
    # `ob3d bench --file` neither checked the copy nor removed it
    from conftest import REPO, ob3d_cli
    from ob3dtools.codecs import NAMES

    path = tmp_path / "broken.ob3d"
    path.write_bytes((REPO / "conformance" / "corpus" / "invalid" / "bytes-after-form.ob3d").read_bytes())
    copy = tmp_path / "broken.ob3d.copy"
    for codec in [c for c in _file_codecs() if c in NAMES]:
        done = ob3d_cli("bench", "--codec", codec, "--file", str(path), "--op", "restream", "--repeat", "1")
        assert done.returncode == 1 and "bad-size at offset 44" in done.stderr, (codec, done.stderr)
        assert not copy.exists(), codec
    copy.write_bytes(b"someone's file")
    done = ob3d_cli("bench", "--codec", "python", "--file", str(path), "--op", "restream")
    assert done.returncode == 2 and "move it away first" in done.stderr
    assert copy.read_bytes() == b"someone's file"
    good = tmp_path / "scene.ob3d"
    good.write_bytes((REPO / "conformance" / "corpus" / "valid" / "scene.ob3d").read_bytes())
    done = ob3d_cli("bench", "--codec", "python", "--file", str(good), "--op", "restream", "--repeat", "1")
    assert done.returncode == 0 and not (tmp_path / "scene.ob3d.copy").exists(), done.stderr


def test_compare_times_a_snapshot_against_the_current_build_and_rejects_a_broken_one(tmp_path: Path) -> None:
    """The before/after bench (issue 34): the same build on both sides, two rounds, each a row."""
    codecs = ["python-pure", *(["c"] if PROGRAMS["c"].exists() else [])]
    kept = compare.snapshot(tmp_path / "before")
    assert tmp_path / "before" / "python" in kept
    mesh = workloads.write(tmp_path, "mesh-200.ob3d", workloads.mesh(200))
    before = compare.Build(tmp_path / "before", tmp_path / "before" / "python")
    rows = compare.compare(before, compare.CURRENT, codecs, [("mesh-200", mesh)], rounds=2)
    ops = [r.split(" | ")[1:3] for r in rows]
    want = [["python-pure", "decode"], ["python-pure", "encode"], ["python-pure", "stream"]]
    if "c" in codecs:
        want += [["c", op] for op in ("decode", "encode", "view", "stream", "restream")]
    assert ops == want
    for r in rows:  # nine cells: three names, then medians, a ratio, minimums, a ratio
        cells = r.strip("| ").split(" | ")
        assert len(cells) == 9 and all(float(c) >= 0 for c in cells[3:])
        assert float(cells[5]) > 0 and float(cells[8]) > 0  # ratios of positive times
    # a before tree without the codec is one line naming it, not a traceback
    broken = compare.Build(tmp_path / "none", tmp_path / "none" / "python")
    if "c" in codecs:
        with pytest.raises(SystemExit, match=r"^c decode of .*mesh-200.ob3d.*is not built$"):
            compare.compare(broken, compare.CURRENT, ["c"], [("mesh-200", mesh)], rounds=1)
    # and one without the Python package would time whatever ob3d the interpreter finds
    with pytest.raises(SystemExit, match=r"^python-pure decode of .*holds no ob3d package$"):
        compare.compare(broken, compare.CURRENT, ["python-pure"], [("mesh-200", mesh)], rounds=1)
