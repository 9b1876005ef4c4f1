"""`ob3d schema diff`: every kind of change between two schemas, classified."""

from __future__ import annotations

import json
import subprocess
import textwrap
from pathlib import Path

import pytest
from conftest import REPO
from ob3dgen.schema.diff import diff
from ob3dgen.schema.loader import SchemaError, load_schema
from revising import free_tag

BASE = REPO / "schema" / "ob3d.yaml"
TEXT = BASE.read_text()
SCHEMA = load_schema(BASE, "schema/ob3d.yaml")


OFFSET, FREE = free_tag(SCHEMA, "VERT_TagBase")
# the bit above DISP_ViewStatus's highest: free whatever a revision has added
FREE_BIT = 2 * max(v.value for v in SCHEMA.enum("DISP_ViewStatus").values)
NEW_TAG = textwrap.indent(
    textwrap.dedent(f"""\
    VERT_Colour:
      base: VERT_TagBase
      offset: {OFFSET}
      value: {FREE:#010x}
      doc: "vertex colour"
      fields:
        - {{name: rgb, type: ATTFLOAT, count: ctx.cols}}
    """),
    "  ",
)

EDITS = {
    "new tag at an unused value": (
        [("  # ---- SPLN_TagBase+ (0x00020000)", NEW_TAG + "  # ---- SPLN_TagBase+ (0x00020000)")],
        [("compatible", "/tags/VERT_Colour", f"tag added at an unused value ({FREE:#010x})")],
    ),
    "changed tag value": (
        [("    offset: 31\n    value: 0x0008301F", "    offset: 30\n    value: 0x0008301E")],
        [("breaking", "/tags/ATTR_Fog/value", "tag value changed")],
    ),
    "source text of a tag": (
        [('    source: "ATTR_Opacity 6 ATTFLOAT opacity; illuminated colour components"',
          '    source: "ATTR_Opacity 6 ATTFLOAT opacity; opacity"')],
        [("compatible", "/tags/ATTR_Opacity/source", "source text changed")],
    ),
    "removed tag": (
        [
            (
                "  OBSV_Separation:\n    base: OBSV_TagBase\n    offset: 13\n    value: 0x0005000D\n"
                '    source: "OBSV_Separation 13 FLOAT separation; view separation (for stereoscopic views)"\n'
                '    doc: "view separation (for stereoscopic views)"\n    fields:\n'
                '      - {name: separation, type: FLOAT, doc: "view separation for stereoscopic views"}\n',
                "",
            ),
            (
                "           OBSV_Aperture, OBSV_StopNumber, OBSV_ShutterSpeed, OBSV_Separation]",
                "           OBSV_Aperture, OBSV_StopNumber, OBSV_ShutterSpeed]",
            ),
            ("           OBSV_Separation, DISP_WindowParms,", "           DISP_WindowParms,"),
        ],
        [
            ("breaking", "/tags/OBSV_Separation", "tag removed"),
            ("meaning", "/chunks/DISP/tags", None),
            ("meaning", "/chunks/OBSV/tags", None),
        ],
    ),
    "field type": (
        [("      - {name: size, type: COORFLOAT, count: 3, doc:", "      - {name: size, type: FLOAT, count: 3, doc:")],
        [("breaking", "/tags/HIER_Size/fields", "layout changed (type, order, count rule or float kind)")],
    ),
    "field order": (
        [
            (
                '      - {name: name, type: UBYTE, count: namelen, text: true, doc: "(not null terminated)", '
                "errata: [R9]}\n      - {name: channel, type: UWORD, doc: \"the bitmap's channel (the source does not say more; converters write 0, R34)\"}",
                "      - {name: channel, type: UWORD, doc: \"the bitmap's channel (the source does not say more; converters write 0, R34)\"}\n      - {name: name, type: UBYTE, count: namelen, text: true, "
                'doc: "(not null terminated)", errata: [R9]}',
            )
        ],
        [("breaking", "/tags/TXTR_BitMap/fields", "layout changed (type, order, count rule or float kind)")],
    ),
    "count rule": (
        [
            (
                "      - {name: position, type: COORFLOAT, unit: DISTANCEUNITS, count: 3}",
                "      - {name: position, type: COORFLOAT, unit: DISTANCEUNITS, count: 4}",
            )
        ],
        [("breaking", "/tags/VERT_Position/fields", "layout changed (type, order, count rule or float kind)")],
    ),
    "field renamed": (
        [("      - {name: tilt, type: FLOAT, unit: ANGLEUNITS}", "      - {name: tiltangle, type: FLOAT, unit: ANGLEUNITS}")],
        [("meaning", "/tags/OBSV_Tilt/fields/0", "field renamed (OB3D-JSON key)")],
    ),
    "doc changed": (
        [('doc: "tilt angle of camera"', 'doc: "tilt angle of the camera"')],
        [("compatible", "/tags/OBSV_Tilt", "doc changed")],
    ),
    "new enum value": (
        [
            (
                '      - {name: HT_SYSOBJECTS, value: 10, doc: "objects for internal use only"}',
                '      - {name: HT_SYSOBJECTS, value: 10, doc: "objects for internal use only"}\n'
                '      - {name: HT_GROUP, value: 11, doc: "a group"}',
            )
        ],
        [("compatible", "/enums/HIER_Type/HT_GROUP", "enum value added (0xb)")],
    ),
    "enum value changed": (
        [("{name: HT_CUSTOM, value: 6,", "{name: HT_CUSTOM, value: 99,")],  # 99: far from any revision's next value
        [("meaning", "/enums/HIER_Type/HT_CUSTOM", "enum value changed")],
    ),
    "variant removed": (
        [("    variants: [IEEESINGLE, CHARSTRING, ULONGINT]", "    variants: [IEEESINGLE, ULONGINT]")],
        [("breaking", "/float_kinds/TIMEFLOAT/variants", "variant CHARSTRING no longer allowed")],
    ),
    "variant added": (
        [
            (
                '    variants: [IEEESINGLE, CHARSTRING]\n    default: IEEESINGLE\n    doc: "Every other real number',
                '    variants: [IEEESINGLE, CHARSTRING, IEEEDOUBLE]\n    default: IEEESINGLE\n    doc: "Every other real number',
            )
        ],
        [("compatible", "/float_kinds/FLOAT/variants", "variant IEEEDOUBLE now allowed")],
    ),
    "context default": (
        [
            (
                "    set_by: {tag: ATTR_ColourSize, field: cols}\n    default: 3",
                "    set_by: {tag: ATTR_ColourSize, field: cols}\n    default: 4",
            )
        ],
        [("breaking", "/state/cols", "what sets it, or its default, changed")],
    ),
    "chunk tag list": (
        [
            (
                "    tags: [BACK_GroundTexture, BACK_SkyTexture, BACK_EnviroTexture]",
                "    tags: [BACK_GroundTexture, BACK_SkyTexture]",
            )
        ],
        [("meaning", "/chunks/BACK/tags", "tags its description lists changed (R19): -BACK_EnviroTexture")],
    ),
    "reserved range moved": (
        [("    from: 0x000A0000\n    to: 0x000AFFFF", "    from: 0x000A0000\n    to: 0x000A7FFF")],
        [("meaning", "/reserved_tag_ranges/SURF-X_TagBase", "reserved range moved")],
    ),
    "tag base doc": (
        [('VERT_TagBase:          {value: 0x00010000, doc: "Vertex tags."}',
          'VERT_TagBase:          {value: 0x00010000, doc: "Vertex tags, one record per vertex."}')],
        [("compatible", "/tag_bases/VERT_TagBase", "doc changed")],
    ),
    "integer type widened": (
        [("  BOOL:\n    size: 2\n", "  BOOL:\n    size: 4\n")],
        [("breaking", "/types/BOOL/size", "size changed (bytes)")],
    ),
    "integer type signedness": (
        [("  WORD:  {size: 2, signed: true,", "  WORD:  {size: 2, signed: false,")],
        [("breaking", "/types/WORD/signed", "signedness changed")],
    ),
    "PREF variable added": (
        [("    DISTANCEUNITS:\n", '    LIGHTUNITS:\n      values: [LUX, CANDELA]\n      doc: "units of light"\n    DISTANCEUNITS:\n')],
        [("compatible", "/pref/variables/LIGHTUNITS", "PREF variable added")],
    ),
    "PREF variable removed": (
        [('    STARTFRAME:\n      value_type: number\n      default: "1"\n      doc: "1 (or whatever)."\n      errata: [R6]\n', ""),
         ("FRAMES: {offset: STARTFRAME, per: FRAMERATE}", "FRAMES: {per: FRAMERATE}")],
        [("meaning", "/pref/variables/STARTFRAME", "PREF variable removed"),
         ("meaning", "/pref/variables/TIMEUNITS/units", "unit scales changed")],
    ),
    "PREF default": (
        [('    FRAMERATE:\n      value_type: number\n      default: "60"', '    FRAMERATE:\n      value_type: number\n      default: "50"')],
        [("meaning", "/pref/variables/FRAMERATE/default", "default changed")],
    ),
    "PREF values": (
        [("      values: [FRAMES, SECONDS]", "      values: [FRAMES, SECONDS, TICKS]"),
         ("INCHES, FEET, YARDS, MILES]", "INCHES, FEET, YARDS]")],
        [("meaning", "/pref/variables/DISTANCEUNITS/values", "value MILES no longer allowed"),
         ("compatible", "/pref/variables/TIMEUNITS/values", "value TICKS now allowed")],
    ),
    "enum opened": (
        [("    kind: enum\n    type: UWORD\n    open: true\n", "    kind: enum\n    type: UWORD\n")],
        [("meaning", "/enums/SBAS_BasisNumber/open", "whether other values are allowed changed")],
    ),
    "enum member names": (
        [("    type: UWORD\n    names: ours\n    errata: [R39]\n    doc: \"The type of normal smoothing",
          "    type: UWORD\n    doc: \"The type of normal smoothing")],
        [("compatible", "/enums/PRIM_PolySmoothing/names", "who named the members changed"),
         ("compatible", "/enums/PRIM_PolySmoothing", "doc changed")],
    ),
    "enum reserved range": (
        [('      - {from: 0x00000010, to: 0x00000800, doc: "reserved for interpolation',
          '      - {from: 0x00000020, to: 0x00000800, doc: "reserved for interpolation')],
        [("meaning", "/enums/OB3D_Interpolation/reserved", "reserved values changed")],
    ),
    "flag bit added": (
        [('      - {name: VOLUMERENDER, value: 0x00000800, doc: "volume rendering"}',
          f'      - {{name: TESTBIT, value: {FREE_BIT:#010x}, doc: "a test bit"}}\n'
          '      - {name: VOLUMERENDER, value: 0x00000800, doc: "volume rendering"}')],
        [("compatible", "/enums/DISP_ViewStatus/TESTBIT", f"flag bit added ({FREE_BIT:#x})")],
    ),
    "chunk rule": (
        [("minimum: 4, steps: {0: 3, 1: 1, 2: 1}}", "minimum: 4, steps: {0: 3, 1: 1, 2: 2}}")],
        [("meaning", "/chunks/SPLN/rules/cubic-numpts", "rule changed")],
    ),
    "record count widened": (
        [("    count: {name: NumTRGBs, type: ULONG}", "    count: {name: NumTRGBs, type: UWORD}")],
        [("breaking", "/chunks/TRGB", "layout or record count changed")],
    ),
    "history entry": (
        [("format category; the io-error category joins the error table.",
          "format category; the io-error category joins the error table of R25.")],
        [("compatible", "/schema/history/1.32", "history entry changed")],
    ),
}


def edited(tmp_path: Path, replacements: list[tuple[str, str]]) -> Path:
    text = TEXT
    for old, new in replacements:
        assert old in text, old
        text = text.replace(old, new, 1)
    path = tmp_path / "edited.yaml"
    path.write_text(text)
    return path


@pytest.mark.parametrize("kind", sorted(EDITS))
def test_each_kind_of_change_is_classified(tmp_path: Path, kind: str) -> None:
    replacements, expected = EDITS[kind]
    old = load_schema(BASE, "schema/ob3d.yaml")
    new = load_schema(edited(tmp_path, replacements), "edited.yaml")
    got = [(c.klass, c.path, c.what) for c in diff(old, new)]
    want = [(k, p, w) for k, p, w in expected]
    assert [(k, p) for k, p, _ in got] == [(k, p) for k, p, _ in want]
    for (_, _, g), (_, _, w) in zip(got, want, strict=True):
        if w is not None:
            assert g == w


def test_a_schema_against_itself_has_no_changes_and_exits_0() -> None:
    done = subprocess.run(["ob3d", "schema", "diff", str(BASE), str(BASE)], capture_output=True, text=True)
    assert done.returncode == 0 and done.stdout.strip() == "0 changes: 0 breaking, 0 meaning only, 0 compatible"


def test_the_cli_exits_1_on_a_breaking_change_and_speaks_json(tmp_path: Path) -> None:
    path = edited(tmp_path, EDITS["changed tag value"][0])
    done = subprocess.run(["ob3d", "schema", "diff", str(BASE), str(path), "--json"], capture_output=True, text=True)
    assert done.returncode == 1
    report = json.loads(done.stdout)
    assert report["breaking"] == 1
    version = SCHEMA.info.version
    assert report["versions"] == [version, version]
    assert report["refused"] == done.stderr.strip() and "need a new revision" in report["refused"]
    assert report["changes"] == [
        {
            "class": "breaking",
            "path": "/tags/ATTR_Fog/value",
            "what": "tag value changed",
            "old": "0x0008301f",
            "new": "0x0008301e",
        }
    ]
    compatible = edited(tmp_path, EDITS["doc changed"][0])
    done = subprocess.run(["ob3d", "schema", "diff", str(BASE), str(compatible)], capture_output=True, text=True)
    assert done.stdout.splitlines()[0] == "compatible /tags/OBSV_Tilt: doc changed"
    assert done.returncode == 1, "any change needs a later version"
    version = SCHEMA.info.version
    assert done.stderr == f"1 change(s) need a higher errata level: schema {version} -> {version}\n"


def bumped(tmp_path: Path, path: Path, *flags: str) -> Path:
    """A copy of a schema file with its version raised by `ob3d schema bump`."""
    out = tmp_path / f"bumped{len(list(tmp_path.iterdir()))}.yaml"
    out.write_text(path.read_text())
    done = subprocess.run(["ob3d", "schema", "bump", str(out), *flags, "--summary", "a test", "--date", "2027-01-01"],
                          capture_output=True, text=True)  # fmt: skip
    assert done.returncode == 0, done.stderr
    return out


def test_the_version_rule(tmp_path: Path) -> None:
    """A breaking change needs a new revision, any other a higher errata level,
    and a version never goes down (docs/revisions.md)."""
    import yaml

    info = yaml.safe_load(TEXT)["schema"]
    revision, level = info["revision"], info["errata_level"]
    path = edited(tmp_path, EDITS["changed tag value"][0])

    def diff_cli(old: Path, new: Path) -> subprocess.CompletedProcess[str]:
        return subprocess.run(["ob3d", "schema", "diff", str(old), str(new)], capture_output=True, text=True)

    done = diff_cli(BASE, path)
    assert done.returncode == 1
    assert done.stderr == (
        f"1 breaking change(s) need a new revision: schema {revision}.{level} -> {revision}.{level} "
        f"keeps revision {revision}\n"
    )
    minor = bumped(tmp_path, path, "--errata-level")
    done = diff_cli(BASE, minor)
    assert done.returncode == 1 and f"-> {revision}.{level + 1} keeps revision {revision}" in done.stderr
    major = bumped(tmp_path, path, "--revision")
    done = diff_cli(BASE, major)
    assert done.returncode == 0, done.stderr
    assert "breaking   /tags/ATTR_Fog/value: tag value changed: 0x0008301f -> 0x0008301e" in done.stdout
    assert f"compatible /schema/version: version: {revision}.{level} -> {revision + 1}.{level + 1}" in done.stdout
    assert f"compatible /schema/history/{revision + 1}.{level + 1}: history entry added" in done.stdout
    down = diff_cli(major, BASE)
    assert down.returncode == 1
    assert down.stderr == f"the schema version goes down: {revision + 1}.{level + 1} -> {revision}.{level}\n"
    doc_only = bumped(tmp_path, edited(tmp_path, EDITS["doc changed"][0]), "--errata-level")
    assert diff_cli(BASE, doc_only).returncode == 0


def test_a_narrower_tag_count_is_breaking(tmp_path: Path) -> None:
    text = BASE.read_text()
    old = "      - {name: tags, type: tags, count_type: ULONG}"
    assert old in text
    path = tmp_path / "narrow.yaml"
    path.write_text(text.replace(old, old.replace("ULONG", "UWORD"), 1))
    done = subprocess.run(["ob3d", "schema", "diff", str(BASE), str(path)], capture_output=True, text=True)
    assert done.stdout.startswith("breaking ") and "layout changed" in done.stdout, done.stdout


def test_closing_a_reserved_range_to_revisions_is_a_meaning_change(tmp_path: Path) -> None:
    """Unless a revision already put tags there: then the loader says so."""
    old = load_schema(BASE, "schema/ob3d.yaml")
    closed = edited(tmp_path, [("    to: 0xFFFFFFFF\n    revisions: true\n", "    to: 0xFFFFFFFF\n")])
    if any(t.value >= 0x000B0000 and t.extension is None for t in old.tags):
        with pytest.raises(SchemaError, match="lies in the reserved range xxxxxx_TagBase"):
            load_schema(closed, "edited.yaml")
        return
    got = [(c.klass, c.path, c.what) for c in diff(old, load_schema(closed, "edited.yaml"))]
    assert got == [("meaning", "/reserved_tag_ranges/xxxxxx_TagBase/revisions", "whether revisions may use it")]


def test_a_revision_adds_a_chunk_whose_tags_start_at_0x000B0000(tmp_path: Path) -> None:
    """The source keeps 0x000B0000 and up for "tags for new chunks added to this
    spec in the future" as well as for programs; the range says so
    (revisions: true), so such a revision is an ordinary edit (at 0x000F0000
    here, above any value a real revision would take first)."""
    base = "  TXTR_TagBase:"
    text = TEXT.replace(base, '  NEWC_TagBase:          {value: 0x000F0000, doc: "Tags of a new chunk."}\n' + base, 1)
    chunk = (
        "  NEWC:\n    doc: \"a chunk a revision adds\"\n    layout: counted\n"
        "    count: {name: NumNEWCs, type: ULONG}\n    record:\n      - {name: tags, type: tags, count_type: ULONG}\n"
        "    tags: [NEWC_Size]\n"
    )
    text = text.replace("\n# Chunks, in the order the source lists them.\nchunks:\n", "\n# Chunks, in the order the source lists them.\nchunks:\n" + chunk, 1)
    tag = (
        "  NEWC_Size:\n    base: NEWC_TagBase\n    offset: 0\n    value: 0x000F0000\n"
        '    doc: "a size"\n    fields:\n      - {name: size, type: ULONG}\n'
    )
    text = text.replace("\ntags:\n", "\ntags:\n" + tag, 1)
    path = tmp_path / "revised.yaml"
    path.write_text(text)
    new = load_schema(path, "revised.yaml")
    assert new.tag("NEWC_Size").value == 0x000F0000
    changes = {(c.klass, c.path) for c in diff(load_schema(BASE, "schema/ob3d.yaml"), new)}
    assert ("compatible", "/chunks/NEWC") in changes and ("compatible", "/tags/NEWC_Size") in changes
    # the SurF-X range stays closed to the base schema
    closed = TEXT.replace("    offset: 31\n    value: 0x0008301F", "    offset: 31\n    value: 0x0008301F", 1)
    assert "revisions: true" not in closed.split("SURF-X_TagBase")[1].split("xxxxxx_TagBase")[0]


def test_dropping_text_is_a_meaning_change_since_the_bytes_are_the_same(tmp_path: Path) -> None:
    """`text:` is only for UBYTE arrays: with or without it the file's bytes are
    the same, and only OB3D-JSON's form (a string or a list of numbers) changes."""
    line = '      - {name: name, type: UBYTE, count: namelen, text: true, doc: "name of texture", errata: [R9]}'
    path = edited(tmp_path, [(line, line.replace(" text: true,", ""))])
    changes = diff(load_schema(BASE, "schema/ob3d.yaml"), load_schema(path, "edited.yaml"))
    assert [(c.klass, c.what, c.old, c.new) for c in changes] == [
        ("meaning", "OB3D-JSON shows the bytes otherwise (text)", "a string", "a list of numbers")
    ]
    assert changes[0].path.startswith("/chunks/") or changes[0].path.startswith("/tags/")


EXTENSION = REPO / "examples" / "example-modeller.yaml"


def _ext_edit(tmp_path: Path, name: str, replacements: list[tuple[str, str]]) -> Path:
    text = EXTENSION.read_text()
    for old, new in replacements:
        assert old in text, old
        text = text.replace(old, new, 1)
    path = tmp_path / name
    path.write_text(text)
    return path


def test_two_extension_files_are_compared_against_the_base_schema(tmp_path: Path) -> None:
    """Two versions of one extension: the diff is of the base with each merged
    in, and the version a breaking change needs is the extension's own."""
    moved = _ext_edit(tmp_path, "moved.yaml", [("    offset: 2\n    value: 0x000C0002", "    offset: 9\n    value: 0x000C0009")])
    cmd = ["ob3d", "schema", "diff", str(EXTENSION), str(moved)]
    done = subprocess.run(cmd, capture_output=True, text=True)
    assert done.returncode == 1, done.stdout + done.stderr
    assert "breaking   /tags/EXMOD_Tint/value: tag value changed" in done.stdout
    assert done.stderr == (
        "1 breaking change(s) need a new major version: extension EXAMPLE-MODELLER 1.0 -> 1.0 keeps major version 1\n"
    )
    bumped = _ext_edit(tmp_path, "bumped.yaml", [("    offset: 2\n    value: 0x000C0002", "    offset: 9\n    value: 0x000C0009"),
                                                 ('  version: "1.0"', '  version: "2.0"')])  # fmt: skip
    done = subprocess.run(["ob3d", "schema", "diff", str(EXTENSION), str(bumped)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "compatible /extensions/EXAMPLE-MODELLER/version: version: 1.0 -> 2.0" in done.stdout
    same = subprocess.run(["ob3d", "schema", "diff", str(EXTENSION), str(EXTENSION)], capture_output=True, text=True)
    assert same.returncode == 0 and same.stdout.strip() == "0 changes: 0 breaking, 0 meaning only, 0 compatible"


def test_an_extension_against_the_bare_base_is_an_added_extension(tmp_path: Path) -> None:
    old = load_schema(BASE, "schema/ob3d.yaml")
    new = load_schema(BASE, "schema/ob3d.yaml", [EXTENSION], ["example-modeller.yaml"])
    changes = diff(old, new)
    assert ("compatible", "/extensions/EXAMPLE-MODELLER", "extension added") in [(c.klass, c.path, c.what) for c in changes]
    assert "breaking" not in {c.klass for c in changes}  # its tags join chunk lists: meaning
    back = [(c.klass, c.path) for c in diff(new, old)]
    assert ("breaking", "/extensions/EXAMPLE-MODELLER") in back


def test_an_extension_that_narrows_its_claimed_range_breaks(tmp_path: Path) -> None:
    narrowed = _ext_edit(tmp_path, "narrow.yaml", [("range: {from: 0x000C0000, to: 0x000C0FFF}", "range: {from: 0x000C0000, to: 0x000C00FF}")])
    old = load_schema(BASE, "schema/ob3d.yaml", [EXTENSION], ["x.yaml"])
    new = load_schema(BASE, "schema/ob3d.yaml", [narrowed], ["x.yaml"])
    got = [(c.klass, c.path, c.old, c.new) for c in diff(old, new)]
    assert got == [("breaking", "/extensions/EXAMPLE-MODELLER/range", "0x000c0000..0x000c0fff", "0x000c0000..0x000c00ff")]


def test_roles_and_word_splits_are_seen(tmp_path: Path) -> None:
    path = edited(tmp_path, [
        ("  vertex-position: {chunk: VERT, tag: VERT_Position, field: position,",
         "  vertex-position: {chunk: VERT, tag: VERT_Velocity, field: velocity,"),
        ('  words: {FieldofView: "Field of View"}', "  words: {}"),
    ])
    got = [(c.klass, c.path) for c in diff(load_schema(BASE, "schema/ob3d.yaml"), load_schema(path, "edited.yaml"))]
    assert got == [("meaning", "/roles/vertex-position"), ("compatible", "/naming/words")]


def test_a_unit_change_is_meaning_only(tmp_path: Path) -> None:
    path = edited(tmp_path, [("{name: tilt, type: FLOAT, unit: ANGLEUNITS}", "{name: tilt, type: FLOAT}")])
    got = [(c.klass, c.path, c.what) for c in diff(load_schema(BASE, "schema/ob3d.yaml"), load_schema(path, "e.yaml"))]
    assert got == [("meaning", "/tags/OBSV_Tilt/fields/0", "unit changed")]


def test_schema_bump_refuses_what_would_not_load_and_leaves_the_file(tmp_path: Path) -> None:
    copy = tmp_path / "ob3d.yaml"
    copy.write_text(TEXT)
    done = subprocess.run(["ob3d", "schema", "bump", str(copy), "--revision", "--summary", "x", "--erratum", "R999"],
                          capture_output=True, text=True)  # fmt: skip
    assert done.returncode == 1
    assert "erratum R999 is not defined under /errata" in done.stderr
    assert done.stderr.splitlines()[-1] == "ob3d schema bump: ob3d.yaml left as it was"
    assert copy.read_text() == TEXT and sorted(p.name for p in tmp_path.iterdir()) == ["ob3d.yaml"]
