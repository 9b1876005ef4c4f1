"""The command lines' input and output (issue 18): unreadable inputs, standard
input, no partial output file, the modes of the files written, unwritable outputs."""

from __future__ import annotations

import errno
import os
import struct
import subprocess
import sys
from pathlib import Path

import pytest
from agreement import BUILT, VERT_POSITION, chunk, form, pref
from ob3dtools.codecs import PROGRAMS

# ---------------------------------------------------------------- command lines


def programs() -> list[list[str]]:
    """Every CLI: ob3d with each codec, and the C and Rust programs themselves."""
    out = [[sys.executable, "-m", "ob3dtools.cli", "decode", "--codec", name] for name in BUILT]
    out += [[str(PROGRAMS[n]), "decode"] for n in BUILT if n != "python"]
    out += [[str(PROGRAMS[n]), "stream"] for n in BUILT if n != "python"]
    out += [[sys.executable, "-m", "ob3dtools.cli", "decode", "--stream"]]
    return out


@pytest.mark.parametrize("what", ["directory", "missing"])
def test_a_file_that_cannot_be_read_is_an_io_error_in_every_cli(tmp_path: Path, what: str) -> None:
    target = tmp_path / ("dir" if what == "directory" else "missing.ob3d")
    if what == "directory":
        target.mkdir()
    code = errno.EISDIR if what == "directory" else errno.ENOENT
    want = f"io-error at {target}: cannot read: {os.strerror(code)}"
    for argv in programs():
        done = subprocess.run([*argv, str(target)], capture_output=True, text=True, check=False)
        assert (done.returncode, done.stderr.strip(), done.stdout) == (2, want, ""), argv


def test_decode_reads_standard_input(tmp_path: Path) -> None:
    data = form(pref(b"COORFLOAT=IEEEDOUBLE\n"))
    import ob3d

    want = ob3d.to_json(ob3d.decode(data))
    for argv in programs():
        done = subprocess.run([*argv, "-"], input=data, capture_output=True, check=False)
        assert (done.returncode, done.stdout.decode()) == (0, want), argv


def copy_commands(src: Path, out: Path) -> list[list[str]]:
    cmds = [[sys.executable, "-m", "ob3dtools.cli", "copy", str(src), str(out), "--codec", n] for n in BUILT]
    cmds += [[sys.executable, "-m", "ob3dtools.cli", "encode", str(src), "-o", str(out), "--codec", n] for n in BUILT]
    cmds += [[str(PROGRAMS[n]), "restream", str(src), str(out)] for n in BUILT if n != "python"]
    cmds += [[str(PROGRAMS[n]), "encode", str(src), "-o", str(out)] for n in BUILT if n != "python"]
    return cmds


def test_a_failed_command_leaves_no_output_file(tmp_path: Path) -> None:
    """ob3d copy left a 0-byte file; now no command leaves a partial one, and
    an existing file is left as it was."""
    bad = tmp_path / "bad.ob3d"
    # valid up to its second chunk, whose record is cut short: streaming has written the first by then
    good_vert = chunk(b"VERT", struct.pack(">III", 1, 1, VERT_POSITION) + b"\0" * 12)
    bad.write_bytes(form(good_vert, chunk(b"VERT", struct.pack(">III", 2, 1, VERT_POSITION) + b"\0" * 12)))
    out = tmp_path / "out.ob3d"
    for argv in copy_commands(bad, out):
        done = subprocess.run(argv, capture_output=True, text=True, check=False)
        assert done.returncode == 1, (argv, done.stderr)
        assert not out.exists(), argv
        assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.ob3d"], argv
    out.write_bytes(b"keep me")
    for argv in copy_commands(bad, out):
        subprocess.run(argv, capture_output=True, check=False)
        assert out.read_bytes() == b"keep me", argv


def test_output_files_get_the_mode_a_plain_write_gives_them(tmp_path: Path) -> None:
    """Outputs were written to a private temporary file and renamed, so they
    came out 0600; now a new file gets 0666 less the umask and a replaced
    file keeps its mode, as with a shell redirection."""
    src = tmp_path / "in.ob3d"
    src.write_bytes(form(chunk(b"VERT", struct.pack(">III", 1, 1, VERT_POSITION) + b"\0" * 12)))
    out = tmp_path / "out.ob3d"
    umask = os.umask(0o022)
    try:
        subprocess.run(["ob3d", "copy", str(src), str(out)], check=True, capture_output=True)
        assert out.stat().st_mode & 0o777 == 0o644
        out.chmod(0o640)
        subprocess.run(["ob3d", "copy", str(src), str(out)], check=True, capture_output=True)
        assert out.stat().st_mode & 0o777 == 0o640
    finally:
        os.umask(umask)


def test_an_output_that_cannot_be_written_is_an_io_error(tmp_path: Path) -> None:
    src = tmp_path / "ok.ob3d"
    src.write_bytes(form(pref(b"COORFLOAT=IEEEDOUBLE\n")))
    out = tmp_path / "no-such-dir" / "out.ob3d"
    want = f"io-error at {out}: cannot write: {os.strerror(errno.ENOENT)}"
    for argv in copy_commands(src, out):
        if "encode" in argv:
            continue  # encode reads JSON; the copy commands cover writing
        done = subprocess.run(argv, capture_output=True, text=True, check=False)
        assert (done.returncode, done.stderr.strip()) == (2, want), argv
