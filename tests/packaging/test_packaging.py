"""The packages as a user outside the checkout meets them (issue 13): the
Python codec wheel alone in a clean virtual environment; the toolkit
installed non-editable with its source deleted; the C library installed
with CMake and linked by gcc and clang, statically through pkg-config and
find_package and against the shared library, whose SONAME is versioned and
whose exports are exactly the public API; the Rust crate packaged, its
doctests and examples run; and the three CLIs' --version and --help."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import venv
import zipfile
from pathlib import Path
from typing import Any

import ob3d
import ob3d.schema
import pytest
from conftest import REPO
from ob3d.model import VertChunk
from ob3d_conformance.corpus import CORPUS
from ob3dtools.codecs import PROGRAMS

C_DIR = REPO / "generated" / "c"
RUST_DIR = REPO / "generated" / "rust"
VERSION = ob3d.__version__


def run(argv: list[str], **kw: object) -> subprocess.CompletedProcess[str]:
    done = subprocess.run(argv, capture_output=True, text=True, check=False, **kw)  # type: ignore[call-overload]
    assert done.returncode == 0, (argv, done.stdout[-2000:], done.stderr[-3000:])
    return done  # type: ignore[no-any-return]


def fresh_venv(path: Path) -> Path:
    """A virtual environment with nothing but pip in it; its python."""
    venv.EnvBuilder(with_pip=True, clear=True).create(path)
    return path / "bin" / "python"


def wheel(project: Path, out: Path, env: dict[str, str] | None = None) -> Path:
    """Build the project's wheel (PEP 517, in an isolated build environment)."""
    run([sys.executable, "-m", "build", "--wheel", "--outdir", str(out), str(project)], env=env)
    return next(out.glob("*.whl"))


# ---------------------------------------------------------------- Python


@pytest.fixture(scope="module")
def wheels(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("wheels")
    src = tmp_path_factory.mktemp("src") / "ob3d"
    # a copy of the repository as git has it, so nothing of this checkout's builds leaks in
    files = run(["git", "ls-files", "--cached", "--others", "--exclude-standard"], cwd=REPO).stdout.split()
    for rel in files:
        if (REPO / rel).is_file():
            (src / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(REPO / rel, src / rel)
    built = {"ob3d": wheel(src / "generated" / "python", out / "codec"), "toolkit": wheel(src, out / "toolkit")}
    if shutil.which("cc"):  # the codec with its accelerator compiled in (setup.py)
        # as a user runs it: the sdist first, then the wheel from the sdist, which must carry the C codec
        package = src / "generated" / "python"
        before = {p.name for p in package.iterdir()}
        accel_env = {**os.environ, "OB3D_ACCEL": "1"}
        run([sys.executable, "-m", "build", "--outdir", str(out / "codec-accel"), str(package)], env=accel_env)
        built["ob3d-accel"] = next((out / "codec-accel").glob("*.whl"))
        left = {p.name for p in package.iterdir()} - before - {"build", "ob3d.egg-info"}
        assert not left, f"python -m build left {sorted(left)} in generated/python"
    run([sys.executable, "-m", "build", "--sdist", "--outdir", str(out / "sdist"), str(src / "generated" / "python")])
    built["sdist"] = next((out / "sdist").glob("*.tar.gz"))
    shutil.rmtree(src.parent)  # the source copy is gone before anything is installed
    return built


# What an installed codec makes of the valid corpus (each file round-tripped) and of a cut file.
CORPUS_SCRIPT = (
    "import json, pathlib, sys, ob3d\n"
    "out = {}\n"
    "for f in sorted(pathlib.Path(sys.argv[1]).glob('*.ob3d')):\n"
    "    doc = ob3d.decode(f.read_bytes())\n"
    "    assert ob3d.encode(doc) == f.read_bytes(), f\n"
    "    out[f.name] = ob3d.to_json(doc)\n"
    "try:\n"
    "    ob3d.decode(b'FORM')\n"
    "except ob3d.Ob3dError as exc:\n"
    "    error = str(exc)\n"
    "print(json.dumps({'version': ob3d.__version__, 'accelerated': ob3d.ACCELERATED, 'files': out,\n"
    "                  'error': error}))\n"
)


def corpus_in(py: Path, cwd: Path) -> dict[str, Any]:
    """CORPUS_SCRIPT's answer from the interpreter ``py`` of a virtual environment."""
    answer: dict[str, Any] = json.loads(run([str(py), "-c", CORPUS_SCRIPT, str(CORPUS / "valid")], cwd=cwd).stdout)
    return answer


def test_the_codec_wheel_installs_alone_and_decodes_the_corpus_like_the_toolkit(
    wheels: dict[str, Path], tmp_path: Path
) -> None:
    assert wheels["ob3d"].name == f"ob3d-{VERSION}-py3-none-any.whl"
    assert wheels["sdist"].name == f"ob3d-{VERSION}.tar.gz"
    py = fresh_venv(tmp_path / "venv")
    run([str(py), "-m", "pip", "install", "--no-index", str(wheels["ob3d"])])  # no index: nothing else can come
    installed = json.loads(run([str(py), "-m", "pip", "list", "--format", "json"]).stdout)
    assert sorted(p["name"] for p in installed) in (["ob3d", "pip"], ["ob3d", "pip", "setuptools"])
    got = corpus_in(py, tmp_path)
    assert got["version"] == VERSION
    want = {f.name: f.with_suffix(".json").read_text() for f in sorted((CORPUS / "valid").glob("*.ob3d"))}
    assert got["files"] == want and len(want) > 100


def test_the_codec_wheel_built_with_its_accelerator_decodes_alike(wheels: dict[str, Path], tmp_path: Path) -> None:
    if "ob3d-accel" not in wheels:
        pytest.skip("no C compiler to build the accelerator with")
    tag = f"cp{sys.version_info.major}{sys.version_info.minor}"
    assert wheels["ob3d-accel"].name.startswith(f"ob3d-{VERSION}-{tag}-{tag}-"), wheels["ob3d-accel"].name
    py = fresh_venv(tmp_path / "venv")
    run([str(py), "-m", "pip", "install", "--no-index", str(wheels["ob3d-accel"])])
    got = corpus_in(py, tmp_path)
    assert got["accelerated"]
    # the C codec inside stays inside: the extension exports its module's entry point alone
    so = next((tmp_path / "venv").rglob("_accel*.so"))
    exported = {
        line.split()[-1]
        for line in run(["nm", "-D", "--defined-only", str(so)]).stdout.splitlines()
        if line.split()[1] in ("T", "W", "D", "B")
    }
    assert exported == {"PyInit__accel"}, sorted(exported)[:20]
    want = {f.name: f.with_suffix(".json").read_text() for f in sorted((CORPUS / "valid").glob("*.ob3d"))}
    try:
        ob3d.decode(b"FORM", pure=True)
    except ob3d.Ob3dError as exc:
        assert got["error"] == str(exc)
    assert got["files"] == want and len(want) > 100


def oldest_python() -> str | None:
    """An interpreter of the oldest version the codec declares (requires-python >= 3.10)."""
    real = sorted(Path.home().glob(".pyenv/versions/3.10*/bin/python3.10"))  # pyenv's, not its shim
    found = [str(p) for p in real] + [w for w in [shutil.which("python3.10")] if w and ".pyenv/shims" not in w]
    return found[0] if found else None


OLDEST = oldest_python()


@pytest.mark.skipif(OLDEST is None, reason="no Python 3.10 on this machine")
def test_the_codec_works_on_the_oldest_python_it_declares(wheels: dict[str, Path], tmp_path: Path) -> None:
    assert OLDEST is not None
    env = tmp_path / "venv"
    run([OLDEST, "-m", "venv", str(env)])
    py = env / "bin" / "python"
    assert run([str(py), "-c", "import sys; print(sys.version_info[:2])"]).stdout.strip() == "(3, 10)"
    run([str(py), "-m", "pip", "install", "--no-index", str(wheels["ob3d"])])
    script = (
        "import pathlib, sys, ob3d\n"
        "for f in sorted(pathlib.Path(sys.argv[1]).glob('*.ob3d')):\n"
        "    doc = ob3d.decode(f.read_bytes())\n"
        "    assert ob3d.to_json(doc) == f.with_suffix('.json').read_text(), f\n"
        "    assert ob3d.encode(ob3d.from_json(ob3d.to_json(doc))) == f.read_bytes(), f\n"
    )
    run([str(py), "-c", script, str(CORPUS / "valid")])


def test_the_toolkit_works_installed_with_its_source_deleted(wheels: dict[str, Path], tmp_path: Path) -> None:
    py = fresh_venv(tmp_path / "venv")
    run([str(py), "-m", "pip", "install", "--quiet", "-c", str(REPO / "constraints.txt"),
         str(wheels["ob3d"]), str(wheels["toolkit"])])  # fmt: skip
    ob3d_cli = str(tmp_path / "venv" / "bin" / "ob3d")
    work = tmp_path / "elsewhere"
    work.mkdir()
    # what it builds for itself goes to the user's cache, never into the folder it runs in
    env = {k: v for k, v in os.environ.items() if k != "OB3D_BUILD_DIR"}
    env["XDG_CACHE_HOME"] = str(tmp_path / "cache")

    def cli(*args: str) -> str:
        return run([ob3d_cli, *args], cwd=work, env=env).stdout

    assert cli("--version").strip() == (
        f"ob3d {ob3d_toolkit_version()} (ob3d-toolkit), schema {ob3d.SCHEMA_NAME} {ob3d.SCHEMA_VERSION}, "
        f"Python codec {VERSION}"
    )
    assert "VERT_Position" in cli("tags")
    assert "is valid" in cli("schema", "check")
    cli("generate", "--out", "gen")
    # the same files as the checkout's generated/, byte for byte: the output depends on the schema alone
    made = sorted(p.relative_to(work / "gen") for p in (work / "gen").rglob("*") if p.is_file())
    assert made and all((work / "gen" / p).read_bytes() == (REPO / "generated" / p).read_bytes() for p in made)
    assert "files written" in cli("docs", "--out", "site") and (work / "site" / "index.html").is_file()
    out = cli("conformance", "--codec", "python")
    assert re.search(r"^\d+ passed, 0 failed", out, re.M), out[-500:]
    for command in ("generate", "docs"):
        refused = subprocess.run([ob3d_cli, command], cwd=work, env=env, capture_output=True, text=True, check=False)
        assert refused.returncode == 2 and "give --out DIR" in refused.stderr, (command, refused.stderr)
    # the C codec is not built here: one line saying so, not a traceback
    unbuilt = subprocess.run([ob3d_cli, "conformance", "--codec", "c"], cwd=work, env=env, capture_output=True,
                             text=True)  # fmt: skip
    assert unbuilt.returncode == 2 and "is not built" in unbuilt.stderr and "Traceback" not in unbuilt.stderr
    assert str(tmp_path / "cache" / "ob3d-toolkit") in unbuilt.stderr, unbuilt.stderr
    # the Blender extension's zip, from the installed toolkit and codec alone (docs/blender.md)
    built = work / cli("blender", "--out", "ext").strip()  # (the path as given: relative here)
    assert built.parent == work / "ext" and built.name == f"io_scene_ob3d-{VERSION}.zip"
    with zipfile.ZipFile(built) as z:
        names = set(z.namelist())
        frozen_schema = z.read("schema.json")
    assert {"blender_manifest.toml", "__init__.py", "blend.py"} <= names
    assert sum(n.startswith("wheels/") for n in names) == 2
    from ob3dgen.schema import frozen

    assert frozen.load_schema(frozen_schema).digest == ob3d.schema.SCHEMA_DIGEST
    assert sorted(p.name for p in work.iterdir()) == ["ext", "gen", "site"]  # no build/ (nor anything else) here


def ob3d_toolkit_version() -> str:
    from ob3dgen import __version__

    return __version__


# ---------------------------------------------------------------- C


PUBLIC = ("ob3d.h", "ob3d_types.h", "ob3d_errors.h")


def public_functions(include: Path) -> set[str]:
    """Every function the installed headers declare OB3D_API."""
    text = " ".join((include / h).read_text() for h in PUBLIC)
    return set(re.findall(r"OB3D_API\s+[^;(]*?\b(ob3d_\w+)\s*\(", text))


@pytest.fixture(scope="module")
def c_installs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """The library built and installed with CMake defaults (static), and as a shared library."""
    if shutil.which("cmake") is None:
        pytest.skip("cmake is not installed")
    base = tmp_path_factory.mktemp("c")
    out = {}
    for kind, flags in (("static", []), ("shared", ["-DBUILD_SHARED_LIBS=ON"])):
        build, prefix = base / f"build-{kind}", base / f"prefix-{kind}"
        run(["cmake", "-S", str(C_DIR), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release", *flags])
        run(["cmake", "--build", str(build)])
        run(["cmake", "--install", str(build), "--prefix", str(prefix)])
        out[kind] = prefix
    return out


CONSUMER = """#include "ob3d.h"
#include <stdio.h>
#include <string.h>
int main(int argc, char **argv) {
    ob3d_doc *doc = NULL;
    ob3d_error err;
    ob3d_buf json = {NULL, 0, 0, 0};
    if (argc != 2 || ob3d_decode_file(argv[1], NULL, &doc, &err) != 0) return 1;
    if (ob3d_to_json(doc, &json) != 0) return 1;
    fwrite(json.data, 1, json.len, stdout);
    ob3d_buf_free(&json);
    ob3d_doc_free(doc);
    return strcmp(ob3d_version(), OB3D_VERSION) == 0 ? 0 : 2;
}
"""


def check_consumer(program: Path) -> None:
    sample = CORPUS / "valid" / "pref-doubles.ob3d"
    assert run([str(program), str(sample)]).stdout == sample.with_suffix(".json").read_text()


@pytest.mark.parametrize("compiler", ["gcc", "clang"])
def test_a_consumer_links_the_installed_static_library_through_pkg_config(
    c_installs: dict[str, Path], compiler: str, tmp_path: Path
) -> None:
    if shutil.which(compiler) is None or shutil.which("pkg-config") is None:
        pytest.skip(f"{compiler} or pkg-config is not installed")
    prefix = c_installs["static"]
    env = {"PKG_CONFIG_PATH": str(next(prefix.rglob("pkgconfig"))), "PATH": "/usr/bin:/bin"}
    flags = run(["pkg-config", "--static", "--cflags", "--libs", "ob3d"], env=env).stdout.split()
    (tmp_path / "use.c").write_text(CONSUMER)
    run([compiler, "-std=c99", "-Wall", "-Werror", str(tmp_path / "use.c"), "-o", str(tmp_path / "use"), *flags])
    check_consumer(tmp_path / "use")


@pytest.mark.parametrize("compiler", ["gcc", "clang"])
def test_a_consumer_links_the_installed_static_library_through_find_package(
    c_installs: dict[str, Path], compiler: str, tmp_path: Path
) -> None:
    if shutil.which(compiler) is None:
        pytest.skip(f"{compiler} is not installed")
    consumer = tmp_path / "consumer"
    consumer.mkdir()
    (consumer / "CMakeLists.txt").write_text(
        "cmake_minimum_required(VERSION 3.16)\nproject(consumer C)\n"
        f"find_package(ob3d {VERSION.rsplit('.', 1)[0]} REQUIRED)\n"
        "add_executable(use use.c)\ntarget_link_libraries(use PRIVATE ob3d::ob3d)\n"
    )
    (consumer / "use.c").write_text(CONSUMER)
    build = consumer / "build"
    run(["cmake", "-S", str(consumer), "-B", str(build), f"-DCMAKE_PREFIX_PATH={c_installs['static']}",
         f"-DCMAKE_C_COMPILER={compiler}"])  # fmt: skip
    run(["cmake", "--build", str(build)])
    check_consumer(build / "use")


def test_the_shared_library_is_versioned_and_exports_exactly_the_public_api(
    c_installs: dict[str, Path], tmp_path: Path
) -> None:
    prefix = c_installs["shared"]
    lib = next(p for p in prefix.rglob("libob3d.so.*") if not p.is_symlink())
    major_minor = VERSION.rsplit(".", 1)[0]
    assert lib.name == f"libob3d.so.{VERSION}"
    soname = re.search(r"SONAME\s+(\S+)", run(["objdump", "-p", str(lib)]).stdout)
    assert soname and soname.group(1) == f"libob3d.so.{major_minor}"
    exported = {
        line.split()[-1]
        for line in run(["nm", "-D", "--defined-only", str(lib)]).stdout.splitlines()
        if line.split()[1] in ("T", "W")
    }
    include = prefix / "include" / "ob3d"
    assert exported == public_functions(include)
    assert sorted(p.name for p in include.iterdir()) == sorted(PUBLIC)  # the runtime's internals stay behind
    (tmp_path / "use.c").write_text(CONSUMER)
    libdir = lib.parent
    run(["gcc", "-std=c99", str(tmp_path / "use.c"), f"-I{include}", f"-L{libdir}", "-lob3d",
         f"-Wl,-rpath,{libdir}", "-o", str(tmp_path / "use")])  # fmt: skip
    check_consumer(tmp_path / "use")


def test_add_subdirectory_builds_only_the_library(tmp_path: Path) -> None:
    consumer = tmp_path / "consumer"
    consumer.mkdir()
    shutil.copytree(C_DIR, consumer / "ob3d", ignore=shutil.ignore_patterns("build"))
    (consumer / "CMakeLists.txt").write_text(
        "cmake_minimum_required(VERSION 3.16)\nproject(consumer C)\nadd_subdirectory(ob3d)\n"
        "add_executable(use use.c)\ntarget_link_libraries(use PRIVATE ob3d::ob3d)\n"
    )
    (consumer / "use.c").write_text(CONSUMER)
    build = consumer / "build"
    run(["cmake", "-S", str(consumer), "-B", str(build)])
    run(["cmake", "--build", str(build)])
    check_consumer(build / "use")
    made = {p.name for p in (build / "ob3d").iterdir() if p.is_file()}
    assert not {"ob3d-c", "test_ob3d", "fuzz_replay"} & made, made


def test_the_installed_library_names_libm_carries_its_licence_and_its_shared_cli_runs_anywhere(
    c_installs: dict[str, Path], tmp_path: Path
) -> None:
    """The exported CMake target linked libm by this machine's absolute path
    (/usr/lib/x86_64-linux-gnu/libm.so), which another machine lacks; the LICENSE was
    not installed; the shared build's ob3d-c found libob3d only through LD_LIBRARY_PATH."""
    licence = (REPO / "LICENSE").read_text()
    for kind, prefix in c_installs.items():
        targets = next(prefix.rglob("ob3dTargets.cmake")).read_text()
        links = re.search(r'INTERFACE_LINK_LIBRARIES "([^"]*)"', targets)
        assert links and links.group(1).split(";") == ["m"], (kind, links and links.group(1))
        assert (prefix / "share" / "licenses" / "ob3d" / "LICENSE").read_text() == licence, kind
    shared = c_installs["shared"]
    moved = tmp_path / "elsewhere"  # relocated, as a package manager's staging folder is
    shutil.copytree(shared, moved, symlinks=True)
    env = {k: v for k, v in os.environ.items() if k != "LD_LIBRARY_PATH"}
    assert run([str(moved / "bin" / "ob3d-c"), "--version"], env=env).stdout.startswith("ob3d-c ")
    libs = run(["ldd", str(moved / "bin" / "ob3d-c")], env=env).stdout
    assert str(moved / "lib") in libs.replace("/./", "/") or f"{moved}/bin/../lib" in libs, libs


def publisher() -> dict[str, Any]:
    """The schema's publisher block, read from the YAML here (not through the loader)."""
    import yaml

    block: dict[str, Any] = yaml.safe_load((REPO / "schema" / "ob3d.yaml").read_text())["schema"]["publisher"]
    return block


def test_every_package_names_its_authors_and_home() -> None:
    """No package said who made it or where it lives; each says what the schema's publisher block says."""
    import tomllib

    pub = publisher()
    py = tomllib.loads((REPO / "generated" / "python" / "pyproject.toml").read_text())["project"]
    assert [a["name"] for a in py["authors"]] == pub["authors"]
    assert py["urls"] == {"Homepage": pub["homepage"], "Repository": pub["repository"], "Issues": pub["issues"]}
    rust = tomllib.loads((RUST_DIR / "Cargo.toml").read_text())["package"]
    assert (rust["authors"], rust["homepage"], rust["repository"]) == (pub["authors"], pub["homepage"],
                                                                      pub["repository"])  # fmt: skip
    ts = json.loads((REPO / "generated" / "ts" / "package.json").read_text())
    assert ts["author"] == ", ".join(pub["authors"]) and ts["homepage"] == pub["homepage"]
    assert ts["repository"]["url"] == f"git+{pub['repository']}.git" and ts["bugs"]["url"] == pub["issues"]
    assert f'HOMEPAGE_URL "{pub["homepage"]}"' in (C_DIR / "CMakeLists.txt").read_text()
    kit = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]
    assert kit["urls"]["Homepage"] == pub["homepage"] and [a["name"] for a in kit["authors"]] == pub["authors"]


def test_the_installed_pkg_config_file_says_the_home(c_installs: dict[str, Path]) -> None:
    text = next(c_installs["static"].rglob("ob3d.pc")).read_text()
    assert f"URL: {publisher()['homepage']}\n" in text and "Description: Lossless reader and writer" in text


# ---------------------------------------------------------------- Rust


def cargo(*args: str) -> subprocess.CompletedProcess[str]:
    if shutil.which("cargo") is None:
        pytest.skip("cargo is not installed")
    return run(["cargo", *args, "--target-dir", str(REPO / "build" / "rust")], cwd=RUST_DIR)


def test_the_crate_packages_without_metadata_warnings() -> None:
    done = cargo("package", "--allow-dirty", "--no-verify", "--list")
    assert {"README.md", "LICENSE", "Cargo.toml", "src/lib.rs", "examples/decode.rs"} <= set(done.stdout.split())
    done = cargo("package", "--allow-dirty", "--no-verify")
    assert "warning" not in done.stderr.lower(), done.stderr
    manifest = (RUST_DIR / "Cargo.toml").read_text()
    assert f'version = "{VERSION}"' in manifest


def test_the_doctests_and_examples_run(tmp_path: Path) -> None:
    done = cargo("test", "--release", "--doc")
    assert re.search(r"test result: ok\. ([1-9]\d*) passed", done.stdout), done.stdout
    sample = CORPUS / "valid" / "coorfloat-ieeedouble.ob3d"
    out = cargo("run", "--release", "--quiet", "--example", "decode", "--", str(sample)).stdout
    verts = [c for c in ob3d.decode(sample.read_bytes()).chunks if isinstance(c, VertChunk)]
    assert f"VERT: {len(verts[0].records)} records" in out and "record 0: VERT_Position position [" in out, out
    built = tmp_path / "built.ob3d"
    cargo("run", "--release", "--quiet", "--example", "build", "--", str(built))
    text = ob3d.to_json(ob3d.decode(built.read_bytes()))
    assert text == (  # 1.0, -0.5 and 2.25 as IEEE doubles, worked out by hand
        '{"format":"OB3D-JSON/1","chunks":[\n{"id":"PREF","Prefs":"COORFLOAT=IEEEDOUBLE\\n"},\n'
        '{"id":"VERT","records":[\n{"tags":[{"tag":"VERT_Position","position":'
        '["3ff0000000000000","bfe0000000000000","4002000000000000"]}]}\n]}\n]}\n'
    )
    counted = cargo("run", "--release", "--quiet", "--example", "stream", "--", str(built)).stdout
    assert counted.strip() == "VERT: 1 records"


# ---------------------------------------------------------------- CLIs


def clis() -> list[tuple[str, list[str]]]:
    out = [("ob3d", [sys.executable, "-m", "ob3dtools.cli"])]
    out += [(n, [str(p)]) for n, p in (("ob3d-c", PROGRAMS["c"]), ("ob3d-rs", PROGRAMS["rust"])) if p.exists()]
    return out


def test_every_cli_has_version_and_help_on_stdout() -> None:
    for name, argv in clis():
        version = run([*argv, "--version"]).stdout
        assert f"schema {ob3d.SCHEMA_NAME} {ob3d.SCHEMA_VERSION}" in version, name
        assert version.startswith(name + " "), name
        helped = run([*argv, "--help"])
        assert "usage:" in helped.stdout and helped.stderr == "", name
        assert "Exit status: 0 done, 1 an invalid file or document, 2 a usage or I/O error" in " ".join(
            helped.stdout.split()
        ), name
        bad = subprocess.run([*argv, "no-such-command"], capture_output=True, text=True, check=False)
        assert bad.returncode == 2 and bad.stdout == "", name
