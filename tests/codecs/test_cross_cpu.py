"""The C codec on other CPUs (issue 31, item 18), under qemu-user with Debian's
cross compilers: big-endian 64-bit (s390x), 32-bit x86 with its x87 floating
point (i386), 32-bit ARM (armhf), and the Motorola 68000 family the Amiga ran on
(m68k, whose FPU is where IEEEEXTENDED comes from, R7). For each: the unit
tests, and the whole conformance corpus decoded, validated and encoded back,
with byte-identical JSON, findings and error lines to the x86-64 build.

CI runs s390x (scripts/setup.sh installs its compiler and qemu); every CPU is
`OB3D_CROSS=s390x,i386,armhf,m68k python3 -m pytest tests/codecs/test_cross_cpu.py`,
after `apt-get install qemu-user gcc-<triple> libc6-dev-<arch>-cross` for each
(docs/fuzzing.md lists them)."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest
from conftest import REPO
from ob3d_conformance import corpus

# arch -> (compiler, qemu)
CPUS = {
    "s390x": ("s390x-linux-gnu-gcc", "qemu-s390x"),
    "i386": ("i686-linux-gnu-gcc", "qemu-i386"),
    "armhf": ("arm-linux-gnueabihf-gcc", "qemu-arm"),
    "m68k": ("m68k-linux-gnu-gcc", "qemu-m68k"),
}
WANTED = [a for a in os.environ.get("OB3D_CROSS", "s390x").split(",") if a]
C = REPO / "generated" / "c"
NATIVE = REPO / "build" / "c" / "ob3d-c"


def build(arch: str, out: Path) -> tuple[list[str], list[str]]:
    """The cross-compiled CLI and unit tests, each as the command that runs it under qemu.
    Linked statically, so that qemu needs no sysroot."""
    cc, qemu = CPUS[arch]
    sources = [str(p) for p in sorted((C / "src").glob("*.c"))]
    flags = ["-std=c99", "-O2", "-static", "-Wall", "-Wextra", "-Werror", f"-I{C / 'include'}", f"-I{C / 'src'}"]
    made = []
    for name, main in (("ob3d-c", C / "cli" / "ob3d_c.c"), ("test_ob3d", C / "tests" / "test_ob3d.c")):
        done = subprocess.run([cc, *flags, str(main), *sources, "-lm", "-o", str(out / name)], capture_output=True,
                              text=True)  # fmt: skip
        assert done.returncode == 0, f"{arch} {name}:\n{done.stderr}"
        made.append([qemu, str(out / name)])
    return made[0], made[1]


def answers(program: list[str], args: list[str], stdin: bytes | None = None) -> tuple[int, bytes, bytes]:
    done = subprocess.run([*program, *args], input=stdin, capture_output=True, timeout=120)
    return done.returncode, done.stdout, done.stderr


@pytest.mark.parametrize("arch", WANTED)
def test_the_c_codec_answers_alike_on_another_cpu(arch: str, tmp_path: Path) -> None:
    if arch not in CPUS:
        pytest.fail(f"OB3D_CROSS names {arch}; the CPUs are {', '.join(CPUS)}")
    cc, qemu = CPUS[arch]
    if shutil.which(cc) is None or shutil.which(qemu) is None:
        if os.environ.get("CI") == "true" and arch == "s390x":
            pytest.fail(f"{cc} or {qemu} is missing: scripts/setup.sh installs them")
        pytest.skip(f"{cc} or {qemu} is not installed")
    if not NATIVE.exists():
        pytest.skip("the native C codec is not built (scripts/setup.sh)")
    cli, unit = build(arch, tmp_path)
    done = subprocess.run(unit, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, f"{arch} unit tests:\n{done.stdout}{done.stderr}"
    checked = 0
    for e in corpus.load():
        if e.kind not in ("valid", "invalid"):
            continue
        path = str(e.input_path)
        for args in (["decode", path], ["decode", path, "--lenient"], ["validate", path]):
            assert answers(cli, args) == answers([str(NATIVE)], args), (arch, e.name, args)
        if e.kind == "valid":
            text = answers([str(NATIVE)], ["decode", path])[1]
            back = answers(cli, ["encode", "-", "-o", "-"], stdin=text)
            assert back == (0, e.input_path.read_bytes(), b""), (arch, e.name, "encode")
        checked += 1
    assert checked > 150
