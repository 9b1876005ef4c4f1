"""The target registry (generator/ob3dgen/targets/registry.py) is the one list of
targets: generate, build, the CLI's --codec choices and the conformance
tools read it, and no other source file spells the list out."""

from __future__ import annotations

import importlib
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import REPO
from ob3dgen import targets
from ob3dgen.codegen.imports import prune_imports
from ob3dgen.generate import emitters
from ob3dgen.targets.build import programs


def test_generate_emits_every_registered_target_in_order() -> None:
    assert [e.name for e in emitters()] == list(targets.NAMES)
    # and every target's generated tree is where the registry says
    for name in targets.NAMES:
        assert (REPO / "generated" / name).is_dir(), name


def test_the_programs_of_a_tree_are_the_registry_s() -> None:
    tree = REPO / "some-tree"
    made = programs(tree)
    assert set(made) == set(targets.BUILT)
    for name, path in made.items():
        assert path.is_relative_to(tree / "build" / name), (name, path)


def test_the_cli_offers_exactly_the_registered_codecs() -> None:
    usage = subprocess.run(
        [sys.executable, "-m", "ob3dtools.cli", "decode", "--help"], capture_output=True, text=True, check=True
    ).stdout
    offered = re.search(r"--codec \{([^}]*)\}", usage)
    assert offered is not None, usage
    assert tuple(offered.group(1).split(",")) == targets.NAMES


def test_no_other_source_file_spells_the_target_list() -> None:
    """Two or more target names side by side as string literals, or a
    program path of a built target, anywhere but the registry."""
    names = "|".join(re.escape(n) for n in targets.NAMES)
    listed = re.compile(rf'"(?:{names})",\s*"(?:{names})"')
    program_paths = [t.program for t in targets.TARGETS if t.program]
    offenders = []
    for folder in ("generator/ob3dgen", "generator/ob3dtools", "conformance", "tests", "scripts"):
        for path in (REPO / folder).rglob("*"):
            if path.suffix not in (".py", ".sh") or path.name in ("registry.py", "test_targets.py"):
                continue
            if path.name == "__init__.py" and path.parent.parent == REPO / "generator" / "ob3dgen" / "targets":
                continue  # a target's own record names its program
            text = path.read_text(encoding="utf-8")
            if listed.search(text) or any(p in text for p in program_paths if p):
                offenders.append(str(path.relative_to(REPO)))
    assert offenders == []


def test_a_codec_list_names_only_registered_targets() -> None:
    assert targets.codec_list("all") == targets.NAMES
    try:
        targets.codec_list("python,cobol")
    except KeyError as exc:
        assert "cobol" in str(exc) and all(n in str(exc) for n in targets.NAMES)
    else:
        raise AssertionError("an unknown target was accepted")


TARGETS_DIR = REPO / "generator" / "ob3dgen" / "targets"


def test_a_target_is_one_folder_holding_all_it_knows() -> None:
    """Each registered target's folder holds its record, emitter, naming
    policy, catalog rendering, templates and runtime; every folder there is a
    registered target (a half-added one fails here)."""
    folders = sorted(p.name for p in TARGETS_DIR.iterdir() if p.is_dir() and (p / "__init__.py").is_file())
    assert folders == sorted(targets.NAMES)
    for name in targets.NAMES:
        here = TARGETS_DIR / name
        for part in ("__init__.py", "emitter.py", "naming.py", "messages.py"):
            assert (here / part).is_file(), (name, part)
        assert any((here / "templates").iterdir()) and any((here / "runtime").iterdir()), name
        assert targets.target(name).make_emitter().name == name


def test_the_package_ships_every_target_folder() -> None:
    """pyproject.toml lists packages by hand; a target missing there would be
    left out of the installed toolkit."""
    import tomllib

    config = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]
    for name in targets.NAMES:
        assert f"ob3dgen.targets.{name}" in config["packages"], name
        assert config["package-data"][f"ob3dgen.targets.{name}"] == ["templates/**/*", "runtime/**/*"], name


def test_the_python_builder_s_checks_catch_an_unused_import(tmp_path: Path) -> None:
    """`ob3d build --test` ran no static check on a tree's Python, so a schema
    without point rules generated validation.py with two unused imports and
    nothing said so; now mypy --strict and ruff, with the package's rules, run on it."""
    from ob3dgen.targets.python.build import check_python

    package = tmp_path / "python"
    skip = shutil.ignore_patterns("*.so", "__pycache__")
    shutil.copytree(REPO / "generated" / "python" / "ob3d", package / "ob3d", ignore=skip)
    shutil.copyfile(REPO / "generated" / "python" / "pyproject.toml", package / "pyproject.toml")  # its ruff rules
    check_python(package)  # the checked-in package is clean
    module = package / "ob3d" / "validation.py"
    module.write_text("import os\n" + module.read_text())
    with pytest.raises(RuntimeError, match=r"ruff fails (.|\n)*F401"):
        check_python(package)


def test_every_test_module_has_its_tier() -> None:
    """A new module is either in the inner loop (conftest.FAST) or marked with what makes
    it long (conftest.TIERS), so that `test.sh --fast` never silently grows or shrinks."""
    from conftest import FAST, REPO, TIERS

    modules = {p.stem for p in (REPO / "tests").rglob("test_*.py")}
    assert not FAST & set(TIERS), sorted(FAST & set(TIERS))
    assert modules == FAST | set(TIERS), (sorted(modules - FAST - set(TIERS)), sorted(FAST | set(TIERS) - modules))


def test_under_ci_a_codec_that_is_not_built_fails_the_run(tmp_path: Path) -> None:
    """A CI run whose TypeScript build failed once dropped ts from every cross-codec test
    without a word; under CI=true the run now stops before the first test, naming it."""
    import os

    env = {**os.environ, "CI": "true", "OB3D_BUILD_DIR": str(tmp_path / "empty")}
    argv = [sys.executable, "-m", "pytest", "-q", "-p", "no:xdist", str(REPO / "tests" / "test_plan.py")]
    done = subprocess.run(argv, capture_output=True, text=True, env=env, cwd=REPO)
    assert done.returncode == 4, done.stdout[-1000:] + done.stderr[-1000:]
    assert f"CI=true, but these codecs are not built under {tmp_path / 'empty'}: c, rust, ts" in done.stderr


# Each target's spelling of an import list, pruned by the one codegen/imports.py:
# (target, generated text, what is left of it).
PRUNED = [
    ("python", "from ._runtime import (\n    a,\n    b,\n)\nx = a\n", "from ._runtime import (\n    a,\n)\nx = a\n"),
    ("python", "from ._runtime import (\n    b,\n)\nx = a\n", "x = a\n"),
    ("python", "from ._runtime import (\n    ab,\n)\nx = abc\n", "x = abc\n"),  # a longer name is not a use
    ("rust", "use crate::runtime::{a, b, Cc};\nfn f() { a(); Cc::x(); }",
     "use crate::runtime::{a, Cc};\nfn f() { a(); Cc::x(); }"),
    ("rust", "use crate::runtime::{b};\nfn f() {}", "\nfn f() {}"),
    ("ts", 'import {\n  a,\n  b,\n  type C,\n} from "./x.js";\nconst y: C = a;\n',
     'import {\n  a,\n  type C,\n} from "./x.js";\nconst y: C = a;\n'),
    ("ts", 'import {\n  a,\n} from "./x.js";\nconst y = z.a;\n', "const y = z.a;\n"),  # a member is not a use
]  # fmt: skip


@pytest.mark.parametrize(("target", "text", "left"), PRUNED)
def test_each_target_s_import_lists_keep_only_the_names_the_module_uses(target: str, text: str, left: str) -> None:
    emitter = importlib.import_module(f"ob3dgen.targets.{target}.emitter")
    assert prune_imports(text, emitter.IMPORTS) == left
