"""The revision drills of scripts/revision_drill.py, as far as they run
without a scratch clone: the revision's schema loads once its version is
raised, `ob3d schema diff` classifies each of its changes and applies the
version rule, and the hand-made cases of the old revision that the new one
reads otherwise are named.  The whole drill (setup, the fast tier and
conformance on the revised schema) is `python3 scripts/revision_drill.py`."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from conftest import REPO
from ob3d_conformance import handmade
from ob3dgen.schema.loader import load_schema

sys.path.insert(0, str(REPO / "scripts"))
import revision_drill

BASE = REPO / "schema" / "ob3d.yaml"
TEXT = BASE.read_text()
INFO = yaml.safe_load(TEXT)["schema"]


def diff(old: Path, new: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["ob3d", "schema", "diff", str(old), str(new)], capture_output=True, text=True)


def bump(path: Path, *flags: str) -> None:
    done = subprocess.run(["ob3d", "schema", "bump", str(path), *flags, "--summary", "drill", "--date", "2027-01-01"],
                          capture_output=True, text=True)  # fmt: skip
    assert done.returncode == 0, done.stderr


def revised_or_skip() -> tuple[str, str]:
    """The drill's revision of the schema in hand; a schema it does not apply to
    (the drill's own revision, run by the drill; a real revision that moved what
    it edits) is a skip that says so, since the drill rehearses one revision."""
    try:
        return revision_drill.revised(TEXT)
    except revision_drill.DrillError as exc:
        pytest.skip(f"the drill's revision does not apply to this schema: {exc}")


def test_the_drills_revision_is_a_new_revision_schema_diff_sees_whole(tmp_path: Path) -> None:
    text, rid = revised_or_skip()
    assert rid == f"R{INFO['errata_level'] + 1}"  # R38 is the last erratum of errata level 38
    path = tmp_path / "ob3d.yaml"
    path.write_text(text)
    bump(path, "--revision", "--erratum", rid)
    done = diff(BASE, path)
    assert done.returncode == 0, done.stderr
    got = {tuple(line.split(None, 2)[:2]) for line in done.stdout.splitlines()[:-1]}
    version = f"{INFO['revision'] + 1}.{INFO['errata_level'] + 1}"
    assert got == {
        ("compatible", "/schema/version:"),
        ("compatible", f"/schema/history/{version}:"),
        ("compatible", "/float_kinds/LUMFLOAT:"),
        ("compatible", "/pref/variables/LUMFLOAT:"),
        ("compatible", "/tags/VERT_Tangent:"),
        ("compatible", "/tags/LITE_Type:"),
        ("compatible", "/tags/LITE_Colour:"),
        ("compatible", "/tags/LITE_Intensity:"),
        ("compatible", "/tag_bases/LITE_TagBase:"),
        ("compatible", "/chunks/LITE:"),
        ("breaking", "/chunks/TRGB/record:"),
        ("meaning", "/chunks/VERT/tags:"),
        ("compatible", "/enums/DISP_ViewStatus/PATHTRACE:"),
        ("compatible", "/enums/LITE_Type:"),
        ("compatible", "/enums/PRIM_PolySmoothing/GOURAUD:"),
        ("compatible", f"/errata/{rid}:"),
    }
    assert "UWORD NumColours; FLOAT ToRGB[NumColours * 3] -> ULONG NumColours;" in done.stdout
    # its hand-made TRGB case is revision 1's bytes: the revised schema reads them otherwise
    revised = load_schema(path, "ob3d.yaml")
    assert sorted(handmade.left_out(revised)) == ["trgb"]
    assert handmade.left_out(load_schema(BASE, "schema/ob3d.yaml")) == {} == handmade.LEFT_OUT


def test_the_breaking_drill_needs_a_new_revision(tmp_path: Path) -> None:
    path = tmp_path / "ob3d.yaml"
    path.write_text(revision_drill.broken(TEXT))
    done = diff(BASE, path)
    assert done.returncode == 1
    version = f"{INFO['revision']}.{INFO['errata_level']}"
    assert done.stderr == (
        f"2 breaking change(s) need a new revision: schema {version} -> {version} keeps revision {INFO['revision']}\n"
    )
    assert done.stdout.splitlines() == [
        "breaking   /tags/HIER_Size/fields: layout changed (type, order, count rule or float kind): "
        "COORFLOAT size[3] -> FLOAT size[3]",
        "breaking   /tags/OBSV_Separation: tag removed",
        "meaning    /chunks/DISP/tags: tags its description lists changed (R19): -OBSV_Separation",
        "meaning    /chunks/OBSV/tags: tags its description lists changed (R19): -OBSV_Separation",
        "4 changes: 2 breaking, 2 meaning only, 0 compatible",
    ]
    bump(path, "--errata-level")
    assert diff(BASE, path).returncode == 1  # a higher errata level is not enough
    bump(path, "--revision")
    done = diff(BASE, path)
    assert done.returncode == 0, done.stderr
