"""The Python codec's accelerator (ob3d._accel) makes the very objects the
pure-Python codec makes, and raises the very errors, wherever it is built.

"The same objects" is checked strictly: the same class at every node (an
enum member is not an int, an IeeeSingle not an IeeeDouble), the same slot
values, the same list lengths; ``==`` alone would let an IntEnum equal an
int."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import ob3d
import pytest
from conftest import REPO, SHARED, places, slots_of
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from ob3d_conformance.properties import mutations
from ob3d_conformance.strategies import Documents
from ob3dgen.schema.model import Schema
from ob3dgen.targets.python.build import accel_path, build_accel, can_build
from ob3dtools.bench import workloads

CORPUS = REPO / "conformance" / "corpus"
PACKAGE = REPO / "generated" / "python"

built = pytest.mark.skipif(not ob3d.ACCELERATED, reason="ob3d._accel is not built (no C compiler or Python.h)")


def same(a: Any, b: Any, where: str = "doc") -> None:
    """``a`` and ``b`` are alike node for node: class, slots, items."""
    assert type(a) is type(b), (where, type(a), type(b))
    if isinstance(a, list):
        assert len(a) == len(b), (where, len(a), len(b))
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            same(x, y, f"{where}[{i}]")
        return
    slots = slots_of(a)
    if not slots:
        assert a == b, (where, a, b)
        return
    for s in slots:
        same(getattr(a, s), getattr(b, s), f"{where}.{s}")


def outcome(data: bytes, pure: bool) -> tuple[str, str] | ob3d.Document:
    try:
        return ob3d.decode(data, pure=pure)
    except ob3d.Ob3dError as exc:
        return type(exc).__name__, str(exc)


def agree(data: bytes) -> None:
    fast, slow = outcome(data, False), outcome(data, True)
    if isinstance(slow, tuple):
        assert fast == slow
    else:
        same(fast, slow)


def test_the_accelerator_is_built_where_it_can_be() -> None:
    # setup.sh builds it; a machine that can compile it and has not is a broken setup, not a skip
    if can_build() is None:
        build = "python3 -m ob3dgen.targets.python.build generated/python generated/c"
        assert accel_path(PACKAGE).is_file(), f"not built: run {build}"
        assert ob3d.ACCELERATED


@built
def test_every_corpus_file_decodes_to_the_same_objects_or_the_same_error() -> None:
    files = sorted(CORPUS.glob("*/*.ob3d"))
    assert len(files) > 100
    for path in files:
        agree(path.read_bytes())


@built
def test_the_objects_are_those_the_file_holds() -> None:
    # pinned from the workload's own construction (bench/workloads.py), not from either decoder
    doc = ob3d.decode(workloads.mesh(4))
    vert = next(c for c in doc.chunks if c.ID == "VERT")
    one = 0x3F800000  # 1.0f; the grid of mesh(4) is 2 by 2
    assert [[f.bits for f in r.tags[0].position] for r in vert.records] == [
        [0, 0, 0], [one, 0, 0], [0, one, 0], [one, one, 0]
    ]  # fmt: skip
    prim = next(c for c in doc.chunks if c.ID == "PRIM")
    assert [r.tags[0].points for r in prim.records][:2] == [[0, 1, 2], [1, 3, 2]]
    assert ob3d.encode(doc) == workloads.mesh(4)


SLOW = [HealthCheck.function_scoped_fixture, HealthCheck.too_slow]


@built
@settings(max_examples=200, deadline=None, suppress_health_check=SLOW)
@given(data=st.data())
def test_generated_documents_and_their_mutations_decode_alike(schema: Schema, data: st.DataObject) -> None:
    doc = data.draw(Documents(schema).documents())
    encoded = ob3d.encode(ob3d.from_json(json.dumps(doc)))
    agree(encoded)
    agree(data.draw(mutations(encoded)))


@built
def test_a_bytearray_and_a_memoryview_decode_as_bytes_do() -> None:
    data = workloads.mesh(9)
    same(ob3d.decode(bytearray(data)), ob3d.decode(data, pure=True))
    same(ob3d.decode(memoryview(data)), ob3d.decode(data, pure=True))
    same(ob3d.decode(memoryview(data)[0:len(data)]), ob3d.decode(data, pure=True))
    # not one contiguous buffer: left to the pure decoder, which copies it (regression: BufferError)
    strided = memoryview(bytes(b for x in data for b in (x, 0)))[::2]
    same(ob3d.decode(strided), ob3d.decode(data, pure=True))
    with pytest.raises(TypeError) as fast:
        ob3d.decode("FORM")  # type: ignore[arg-type]
    with pytest.raises(TypeError) as slow:
        ob3d.decode("FORM", pure=True)  # type: ignore[arg-type]
    assert str(fast.value) == str(slow.value)


def encoded(doc: ob3d.Document, pure: bool) -> bytes | tuple[str, str]:
    try:
        return ob3d.encode(doc, pure=pure)
    except Exception as exc:  # what the pure encoder raises, whatever it is, is what both must
        return type(exc).__name__, str(exc)


@built
def test_the_c_encoder_writes_the_corpus_as_the_pure_one_does() -> None:
    from ob3d import _accel  # type: ignore[attr-defined]

    taken = 0
    files = sorted((CORPUS / "valid").glob("*.ob3d"))
    for path in files:
        data = path.read_bytes()
        doc = ob3d.decode(data, pure=True)
        fast = _accel.encode(doc)  # None: left to the pure encoder (a 96-bit extended float, say)
        assert fast is None or fast == data, path
        taken += fast is not None
        assert ob3d.encode(doc) == data == ob3d.encode(doc, pure=True), path
    assert taken > 0.8 * len(files)  # the fast path is the common one, not a fallback that never runs


# values a user may leave in a model: wrong types, out of range, not Latin-1, a float of another variant
BAD_VALUES: list[Any] = [
    -1, 2**32, 2**63, 2**64, 1.5, "x", "\u0100", None, True, [], [1], (1, 2, 3), b"abcd",
    ob3d.IeeeDouble(0), ob3d.IeeeSingle(2**32), ob3d.IeeeSingle(-1), ob3d.CharString("1\u0100"), ob3d.UInt8(256),
]  # fmt: skip


@built
@settings(max_examples=200, deadline=None, suppress_health_check=SLOW)
@given(data=st.data())
def test_a_model_with_a_wrong_value_anywhere_encodes_or_fails_alike(schema: Schema, data: st.DataObject) -> None:
    doc = ob3d.from_json(json.dumps(data.draw(Documents(schema).documents())))
    assert encoded(doc, False) == encoded(doc, True)
    spots = places(doc)
    if not spots:
        return
    where, key = data.draw(st.sampled_from(spots))
    bad = data.draw(st.sampled_from(BAD_VALUES))
    if isinstance(key, int):
        where[key] = bad
    else:
        setattr(where, key, bad)
    assert encoded(doc, False) == encoded(doc, True)


@built
def test_every_wrong_value_in_every_kind_of_place_encodes_or_fails_alike() -> None:
    # one place of each kind (a slot of each class, an item of each list) in the corpus, each wrong value
    # in it: the C encoder must refuse whatever the pure one refuses (regression: it took a bool for 1)
    kinds: dict[tuple[str, str], tuple[Path, int]] = {}
    for path in sorted((CORPUS / "valid").glob("*.ob3d")):
        for n, (where, key) in enumerate(places(ob3d.decode(path.read_bytes(), pure=True))):
            kind = (type(where).__name__, key if isinstance(key, str) else "item")
            kinds.setdefault(kind, (path, n))
    assert len(kinds) > 150
    for path, n in kinds.values():
        for bad in BAD_VALUES:
            doc = ob3d.decode(path.read_bytes(), pure=True)
            where, key = places(doc)[n]
            if isinstance(key, int):
                where[key] = bad
            else:
                setattr(where, key, bad)
            assert encoded(doc, False) == encoded(doc, True), (path.name, type(where).__name__, key, bad)


@built
def test_an_extension_built_for_another_schema_is_refused() -> None:
    from ob3d import _accel  # type: ignore[attr-defined]

    with pytest.raises(ImportError, match="built for another model"):
        _accel.bind("0" * 32)


@built
def test_a_copy_of_the_package_without_its_extension_does_not_borrow_this_one(tmp_path: Path) -> None:
    # regression: with the checkout's package installed editable, setuptools' finder
    # answered `import ob3d._accel` for another tree's package (the extension schema's),
    # whose EXMD chunk the borrowed C codec kept as raw bytes
    shutil.copytree(PACKAGE / "ob3d", tmp_path / "ob3d", ignore=shutil.ignore_patterns("*.so", "__pycache__"))
    probe = "import ob3d; print(ob3d.__file__.startswith(sys.argv[1]), ob3d.ACCELERATED)"
    env = {**os.environ, "PYTHONPATH": str(tmp_path)}
    done = subprocess.run([sys.executable, "-c", "import sys; " + probe, str(tmp_path)],
                          capture_output=True, text=True, env=env, check=True)  # fmt: skip
    assert done.stdout.split() == ["True", "False"]


def test_the_pure_python_reference_passes_the_conformance_suite_on_its_own() -> None:
    # the accelerated codec is `--codec python` in test_conformance.py; this is the decoder under it
    env = {**os.environ, "OB3D_PURE_PYTHON": "1"}
    argv = [sys.executable, "-m", "ob3dtools.cli", "conformance", "--codec", "python"]
    done = subprocess.run(argv, capture_output=True, text=True, env=env, check=False)
    assert done.returncode == 0, done.stdout[-3000:]
    passed, failed, skipped = (int(w) for w in done.stdout.strip().splitlines()[-1].replace(",", "").split()[::2])
    assert failed == 0 and skipped == 0 and passed > 600


def other_pythons() -> list[str]:
    """pyenv's interpreters of the other versions the package declares (3.10 to 3.13)."""
    found = []
    for minor in (10, 11, 12, 13):
        if minor == sys.version_info.minor:
            continue
        found += [str(p) for p in sorted(Path.home().glob(f".pyenv/versions/3.{minor}*/bin/python3.{minor}"))][:1]
    return found


@pytest.mark.skipif(not other_pythons(), reason="no other Python 3.10-3.13 on this machine")
@pytest.mark.parametrize("python", other_pythons() or ["none"])
def test_the_accelerator_builds_and_agrees_on_every_python_the_package_declares(python: str, tmp_path: Path) -> None:
    # regression: on 3.12 and 3.13 bind() read object's tp_dict, which is NULL there, and crashed
    if can_build(python) is not None:
        pytest.skip(f"cannot build for {python}: {can_build(python)}")
    shutil.copytree(PACKAGE / "ob3d", tmp_path / "ob3d", ignore=shutil.ignore_patterns("*.so", "__pycache__"))
    build_accel(tmp_path, REPO / "generated" / "c", strict=True, python=python)
    script = (
        "import pathlib, sys, ob3d\n"
        "assert ob3d.ACCELERATED, 'not accelerated'\n"
        "def out(data, pure):\n"
        "    try:\n"
        "        return ob3d.to_json(ob3d.decode(data, pure=pure))\n"
        "    except ob3d.Ob3dError as exc:\n"
        "        return type(exc).__name__ + ': ' + str(exc)\n"
        "files = sorted(pathlib.Path(sys.argv[1]).glob('*/*.ob3d'))\n"
        "for f in files:\n"
        "    assert out(f.read_bytes(), False) == out(f.read_bytes(), True), f\n"
        "print(len(files))\n"
    )
    env = {**os.environ, "PYTHONPATH": str(tmp_path)}
    done = subprocess.run([python, "-c", script, str(CORPUS)], capture_output=True, text=True, env=env, check=False)
    assert done.returncode == 0, done.stderr[-2000:]
    assert int(done.stdout) > 100


def test_OB3D_PURE_PYTHON_turns_it_off_and_the_version_line_says_which() -> None:
    probe = "import ob3d; print(ob3d.ACCELERATED)"
    env = {**os.environ, "OB3D_PURE_PYTHON": "1"}
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, env=env, check=True)
    assert done.stdout.strip() == "False"
    version = [sys.executable, "-m", "ob3dtools.cli", "--version"]
    pure = subprocess.run(version, capture_output=True, text=True, env=env, check=True).stdout.strip()
    assert pure.endswith(f"Python codec {ob3d.__version__}")
    if ob3d.ACCELERATED:
        line = subprocess.run(version, capture_output=True, text=True, check=True).stdout.strip()
        assert line == pure + " (accelerated)"


@built
def test_a_shared_model_decodes_alike() -> None:
    # real files from other programs' models, converted by the toolkit's own OBJ reader
    models = SHARED / "models"
    if not models.is_dir():
        pytest.skip("../shared is not beside this clone")
    from ob3dtools.cli.main import main

    checked = 0
    for name, variant in (("teapot.obj", "double"), ("stanford-bunny.obj", "single")):
        found = sorted(models.rglob(name))
        if not found:
            continue
        out = Path(os.environ.get("TMPDIR", "/tmp")) / f"accel-{os.getpid()}-{name}.ob3d"
        try:
            assert main(["convert", "--float", variant, str(found[0]), str(out)]) == 0
            checked += 1
            agree(out.read_bytes())
        finally:
            out.unlink(missing_ok=True)
    assert checked, "neither the teapot nor the bunny is in ../shared/models"


@built
def test_the_accelerator_exports_its_entry_point_alone() -> None:
    """The accelerator exported 186 symbols (every OB3D_API function of the C codec compiled
    into it), which another extension linking a libob3d of its own could bind to instead.
    OB3D_NO_EXPORT empties OB3D_API there, so PyInit__accel is all that leaves it."""
    if shutil.which("nm") is None:
        pytest.skip("nm (binutils) is not installed")
    listing = subprocess.run(["nm", "-D", "--defined-only", str(accel_path(PACKAGE))], capture_output=True,
                             text=True, check=True).stdout  # fmt: skip
    exported = {line.split()[-1] for line in listing.splitlines() if line.split()[1] in ("T", "W", "D", "B")}
    assert exported == {"PyInit__accel"}, sorted(exported)[:20]
