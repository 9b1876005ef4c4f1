"""ob3d bench's report: one row per codec, workload and op, the floor once per mesh."""

from __future__ import annotations

import json
from pathlib import Path

from ob3dgen.bench import harness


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
