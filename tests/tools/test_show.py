"""`ob3d show`: a file as people read it.  Expected names come from the spec's
own tables (conformance/spec_tables.py, typed from the source text), numbers
from IEEE 754 facts, offsets from the bytes of the file itself."""

from __future__ import annotations

import json
import re
import struct
import subprocess
from fractions import Fraction
from pathlib import Path

import ob3d
import pytest
from conftest import REPO
from ob3d_conformance import spec_tables
from ob3dgen.codegen.valuetext import _decimal, double, extended, single
from ob3dgen.schema.loader import load_schema
from ob3dtools.inspect.show import show as show_lines

VALID = sorted((REPO / "conformance" / "corpus" / "valid").glob("*.ob3d"))
INVALID = sorted((REPO / "conformance" / "corpus" / "invalid").glob("*.ob3d"))


SCHEMA = load_schema(REPO / "schema" / "ob3d.yaml", "schema/ob3d.yaml")


def show(path: Path, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["ob3d", "show", str(path), *args], capture_output=True, text=True)


def shown(path: Path, offsets: bool = False) -> str:
    """The same text in-process (the corpus-wide tests would spend their time starting Python)."""
    return "".join(line + "\n" for line in show_lines(SCHEMA, path.read_bytes(), offsets))


def as_json(path: Path) -> dict:  # type: ignore[type-arg]
    loaded: dict = json.loads(ob3d.to_json(ob3d.decode(path.read_bytes())))  # type: ignore[type-arg]
    return loaded


@pytest.mark.parametrize(
    ("bits", "text"),
    [
        (0x3DCCCCCD, "0.1"),  # binary32 nearest 0.1
        (0x3F800001, "1.0000001"),  # 1 + 2^-23: eight digits tell it from 1.0 in binary32
        (0x3EAAAAAB, "0.33333334"),  # binary32 nearest 1/3
        (0x00000001, "1e-45"),  # the smallest subnormal, 2^-149
        (0x80000000, "-0.0"),
        (0xFF800000, "-inf"),
        (0x7FC00000, "nan"),
        (0x7F800001, "nan signalling (payload 0x1)"),
    ],
)
def test_a_single_is_its_shortest_decimal(bits: int, text: str) -> None:
    assert single(bits) == text
    if "nan" not in text:  # and it reads back to the same bits
        assert struct.unpack(">I", struct.pack(">f", float(text)))[0] == bits


def test_a_double_and_an_extended() -> None:
    assert double(0x3FF0000000000001) == "1.0000000000000002"  # 1 + 2^-52
    assert double(0x3FB999999999999A) == "0.1"
    # 68881 extended 1 + 2^-63 has no double: the nearest is 1.0, and the exact
    # value 1 + 1/9223372036854775808 is given too, to 40 significant digits
    exact = Fraction(2**63 + 1, 2**63)
    shown = extended(0x3FFF0000_80000000_00000001)
    assert shown.startswith("1.0 (exactly 1.00000000000000000010842021724855044")
    digits = shown.split("exactly ")[1].rstrip(".)")
    assert abs(Fraction(digits) - exact) < Fraction(1, 10**38)
    assert extended(0xC0000000_C0000000_00000000) == "-3.0"  # sign, exponent 0x4000, mantissa 0b11 << 62
    assert _decimal(Fraction(5, 4)) == "1.25"


def _expected_names(tag: str, value: int) -> str:
    """An enum value's or flag set's text from the spec's table."""
    table = next(t for name, t in spec_tables.ENUMS.items() if name == tag)
    flags = tag in ("HIER_HierStatus", "DISP_ViewStatus", "TXTR_RenderType", "OB3D_Interpolation")
    if not flags:
        name = next((n for n, v in table.items() if v == value), None)
        return f"{name} ({value})" if name else f"{value} (not a"
    names = [n for n, v in table.items() if v & value == v and v]
    rest = value & ~sum(table[n] for n in names)
    return "|".join(names + ([f"{rest:#x}"] if rest else [])) or "0"


def test_enum_members_and_flags_are_named_as_the_spec_names_them() -> None:
    checked = 0
    for path in VALID:
        doc = as_json(path)
        out = shown(path)
        for chunk in doc["chunks"]:
            for record in chunk.get("records", []):
                for tag in record.get("tags", []):
                    if tag["tag"] not in spec_tables.ENUMS:
                        continue
                    values = [v for k, v in tag.items() if k != "tag" and isinstance(v, int)]
                    assert len(values) == 1, tag
                    want = f"{tag['tag']}: {_expected_names(tag['tag'], values[0])}"
                    assert want in out, (path.name, want)
                    checked += 1
    assert checked >= 8


def test_every_single_shown_reads_back_to_its_bits() -> None:
    """In files whose floats are IEEESINGLE (the default), every number the view
    shows for a float parses back to the bits OB3D-JSON holds for it."""
    path = REPO / "conformance" / "corpus" / "valid" / "hier.ob3d"
    doc = as_json(path)
    bits = [v for t in doc["chunks"][0]["records"][0]["tags"] for k, vs in t.items() if k != "tag"
            for v in (vs if isinstance(vs, list) else [vs]) if isinstance(v, str) and len(v) == 8]  # fmt: skip
    out = shown(path)
    numbers = re.findall(r"-?\d+\.\d+(?:e[-+]\d+)?|-?inf|nan", out.split("HIER_BoundingBox", 1)[1])
    shown_bits = [f"{struct.unpack('>I', struct.pack('>f', float(n)))[0]:08x}" for n in numbers]
    assert shown_bits == bits[: len(shown_bits)] and len(shown_bits) >= 30


def test_offsets_point_at_each_chunk_id_and_tag_value() -> None:
    """With --offsets, the bytes at a chunk's offset are its ID and at a tag's
    its 32-bit value (spec_tables), for every valid corpus file."""
    lines_checked = 0
    for path in VALID:
        data = path.read_bytes()
        for line in shown(path, offsets=True).splitlines():
            m = re.match(r"\s*(\S+?)(?::| \(|\s*@|\s*$).*@(\d+)$", line)
            if not m:
                continue
            name, at = m.group(1), int(m.group(2))
            if name in spec_tables.TAGS:
                assert data[at : at + 4] == spec_tables.TAGS[name].to_bytes(4, "big"), (path.name, line)
                lines_checked += 1
            elif re.fullmatch(r"[A-Z]{4}", name):
                assert data[at : at + 4] == name.encode(), (path.name, line)
    assert lines_checked > 100


@pytest.mark.parametrize("path", INVALID[:4], ids=lambda p: p.name)
def test_a_file_the_codec_refuses_is_its_one_error_line(path: Path) -> None:
    done = show(path)
    decoded = subprocess.run(["ob3d", "decode", str(path)], capture_output=True, text=True)
    assert done.returncode == 1 and done.stdout == ""
    assert done.stderr == decoded.stderr and "Traceback" not in done.stderr


def test_colour_only_when_asked_or_on_a_terminal() -> None:
    path = REPO / "conformance" / "corpus" / "valid" / "hier.ob3d"
    assert "\x1b[" not in show(path).stdout  # a pipe is not a terminal
    assert "\x1b[" in show(path, "--color", "always").stdout
    assert show(path, "--color", "never").stdout == show(path).stdout


def test_no_color_turns_auto_colour_off_on_a_terminal() -> None:
    """NO_COLOR (no-color.org): set to anything, --color auto writes no colour even to a terminal."""
    import os
    import pty

    path = REPO / "conformance" / "corpus" / "valid" / "hier.ob3d"

    def on_a_terminal(env: dict[str, str]) -> bytes:
        main, child = pty.openpty()
        done = subprocess.run(["ob3d", "show", str(path)], stdout=child, stderr=subprocess.DEVNULL, env=env, timeout=60)
        os.close(child)
        out = b""
        while True:
            try:
                piece = os.read(main, 65536)
            except OSError:  # the terminal's other side is closed: all is read
                break
            if not piece:
                break
            out += piece
        os.close(main)
        assert done.returncode == 0
        return out

    plain = {k: v for k, v in os.environ.items() if k != "NO_COLOR"}
    assert b"\x1b[" in on_a_terminal(plain)
    assert b"\x1b[" not in on_a_terminal({**plain, "NO_COLOR": "1"})


def test_text_is_shown_line_by_line() -> None:
    path = REPO / "conformance" / "corpus" / "valid" / "macr.ob3d"
    out = show(path).stdout
    assert '    Macro:\n      "say hi"\n      "wave\\xe9"\n' in out


def test_units_come_from_the_pref_chunk_or_the_variables_defaults(tmp_path: Path) -> None:
    """scene.ob3d says ANGLEUNITS=DEGREES, TIMEUNITS=SECONDS, DISTANCEUNITS=METRES;
    a file without PREF gets TIMEUNITS' default, FRAMES, and no distance unit
    (DISTANCEUNITS has no default)."""
    out = shown(REPO / "conformance" / "corpus" / "valid" / "scene.ob3d")
    assert "HIER_YPRAngles: [90.0, 0.0, 0.0] degrees" in out
    assert "OB3D_TimeStamp: 2.0 seconds" in out and "HIER_LocalOrigin: [0.0, 2.0, 0.0] metres" in out
    bare = tmp_path / "bare.ob3d"
    doc = {"format": "OB3D-JSON/1", "chunks": [{"id": "HIER", "records": [{"tags": [
        {"tag": "OB3D_TimeStamp", "timestamp": "40000000"},
        {"tag": "HIER_LocalOrigin", "locorig": ["3f800000", "00000000", "00000000"]},
        {"tag": "HIER_XYZAngles", "xyzang": ["3f800000", "00000000", "00000000"]}]}]}]}  # fmt: skip
    bare.write_bytes(ob3d.encode(ob3d.from_json(json.dumps(doc))))
    text = shown(bare)
    assert "OB3D_TimeStamp: 2.0 frames" in text
    assert "HIER_LocalOrigin: [1.0, 0.0, 0.0]\n" in text
    assert "HIER_XYZAngles: [1.0, 0.0, 0.0] degrees" in text
