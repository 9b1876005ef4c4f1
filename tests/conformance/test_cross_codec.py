"""Every compiled codec (C, Rust) against the Python codec on every test file:
byte-identical OB3D-JSON, the exact bytes back, and the same error line."""

from __future__ import annotations

import json
import os
import random
from concurrent.futures import ThreadPoolExecutor

import ob3d
import pytest
from ob3d_conformance import handmade as cases
from ob3dtools.codecs import PROGRAMS, BinaryCodec

BUILT = [name for name, path in PROGRAMS.items() if path.exists()]
pytestmark = pytest.mark.skipif(not BUILT, reason="no compiled codec is built: run scripts/setup.sh")

VALID = sorted(cases.VALID)
INVALID = sorted(cases.INVALID)


@pytest.fixture(params=sorted(PROGRAMS))
def codec(request: pytest.FixtureRequest) -> BinaryCodec:
    name = request.param
    if not PROGRAMS[name].exists():
        pytest.skip(f"{name} is not built")
    return BinaryCodec(name, PROGRAMS[name])


def python_line(data: bytes) -> str:
    try:
        ob3d.decode(data)
    except ob3d.Ob3dError as exc:
        return str(exc)
    return "ok"


@pytest.mark.parametrize("name", VALID)
def test_json_is_byte_identical_and_encodes_back(codec: BinaryCodec, name: str) -> None:
    data, expected, _ = cases.VALID[name]
    ok, text = codec.decode(data)
    assert ok, text
    assert text == ob3d.to_json(ob3d.decode(data))
    assert json.loads(text) == expected
    ok, again, message = codec.encode(text)
    assert ok, message
    assert again == data


@pytest.mark.parametrize("name", INVALID)
def test_rejects_with_the_same_category_offset_and_message(codec: BinaryCodec, name: str) -> None:
    data, category, _ = cases.INVALID[name]
    ok, line = codec.decode(data)
    assert not ok
    assert line.split(" ")[0] == category
    assert line == python_line(data)


def test_lenient_mode_keeps_the_chunk_like_python(codec: BinaryCodec) -> None:
    data = cases.INVALID["unknown-tag"][0]
    ok, text = codec.decode(data, lenient=True)
    assert ok
    with pytest.warns(UserWarning):
        assert text == ob3d.to_json(ob3d.decode(data, strict=False))


def test_encoder_rejects_a_context_mismatch_with_the_json_path(codec: BinaryCodec) -> None:
    text = ob3d.to_json(ob3d.decode(cases.VALID["attr"][0])).replace('"cols":4', '"cols":5', 1)
    ok, _, message = codec.encode(text)
    assert not ok
    assert message.startswith(
        "bad-model at /chunks/0/records/0/tags/3/reflect: holds 4 elements where its size rule gives 5 (R18)"
    )


def test_json_input_errors_are_bad_model(codec: BinaryCodec) -> None:
    for text in (
        "not json",
        '{"format":"OB3D-JSON/1"}',
        '{"format":"OB3D-JSON/1","chunks":[{"id":"ZZZZ"}]}',
        '{"format":"OB3D-JSON/1","chunks":[{"id":"VERT","records":[{"tags":[{"tag":"NOPE"}]}]}]}',
    ):
        ok, _, message = codec.encode(text)
        assert not ok and message.startswith("bad-model at "), (text, message)


def test_mutated_files_get_the_same_outcome_as_python(codec: BinaryCodec) -> None:
    """Bit flips and truncations: the same JSON, or the same error line."""
    rng = random.Random(99)
    corpus = [cases.VALID[n][0] for n in VALID]
    mutated = []
    for _ in range(150):
        data = bytearray(rng.choice(corpus))
        if rng.random() < 0.3:
            data = data[: rng.randrange(len(data))]
        else:
            for _ in range(rng.randint(1, 3)):
                data[rng.randrange(len(data))] ^= 1 << rng.randrange(8)
        mutated.append(bytes(data))

    def check(data: bytes) -> None:
        ok, out = codec.decode(data)
        try:
            want = ob3d.to_json(ob3d.decode(data))
            assert ok and out == want
        except ob3d.Ob3dError as exc:
            assert not ok and out == str(exc)

    # a few processes at a time: each starts the codec's program
    with ThreadPoolExecutor(max_workers=2 * (os.cpu_count() or 1)) as pool:
        list(pool.map(check, mutated))
