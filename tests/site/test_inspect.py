"""The reference's inspector (inspect.html) in a real browser: a reader's own
file, decoded by the generated TypeScript codec from file://, shows the same
OB3D-JSON as the Python codec, or the same error line with its byte marked;
a 1M-vertex mesh keeps the page responsive; the keyboard alone gets through it."""

from __future__ import annotations

import base64
import math
import re
import shutil
import struct
import time
from pathlib import Path
from typing import Any

import ob3d
import pytest
from conftest import REPO
from ob3d_conformance import corpus
from ob3dgen.schema.model import Schema
from ob3dgen.site.build import build, corpus_item_examples
from ob3dtools.bench import workloads
from test_docs import ARTIFACTS, AXE, _browser

pytestmark = [
    pytest.mark.skipif(shutil.which("chromium") is None or shutil.which("chromedriver") is None,
                       reason="Chromium and chromedriver are not installed"),
    pytest.mark.skipif(not (REPO / "build" / "node" / "node_modules" / "typescript").is_dir(),
                       reason="TypeScript is not installed (scripts/setup.sh puts it in build/node)"),
]  # fmt: skip


@pytest.fixture(scope="module")
def site(tmp_path_factory: pytest.TempPathFactory, schema: Schema) -> Path:
    out = tmp_path_factory.mktemp("site")
    build(schema, out, item_examples=corpus_item_examples(schema))
    return out


@pytest.fixture(scope="module")
def driver(site: Path) -> Any:
    d = _browser()
    d.set_window_size(1280, 1000)
    d.set_script_timeout(60)
    try:
        yield d
    finally:
        d.quit()


def _open(driver: Any, site: Path) -> None:
    """The inspector, empty: the file an earlier test showed is kept for the tab's session."""
    driver.get((site / "inspect.html").as_uri())
    driver.execute_script("window.sessionStorage.clear()")
    driver.get((site / "inspect.html").as_uri())
    assert driver.execute_script("return document.body.dataset.state") == "ready"


def _wait(driver: Any, seconds: float = 30) -> str:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        state = driver.execute_script("return document.body.dataset.state")
        if state in ("done", "error"):
            return str(state)
        time.sleep(0.05)
    raise AssertionError("the inspector did not finish")


def _show(driver: Any, name: str, data: bytes) -> str:
    """Give the page a file's bytes (as the file input would) and wait for its answer."""
    driver.execute_script(
        "const b = atob(arguments[1]); const a = new Uint8Array(b.length);"
        "for (let i = 0; i < b.length; i++) a[i] = b.charCodeAt(i);"
        "window.ob3dInspect(arguments[0], a);",
        name,
        base64.b64encode(data).decode("ascii"),
    )
    return _wait(driver)


def _severe(driver: Any) -> list[Any]:
    return [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]


def test_a_worked_example_opens_in_the_inspector_from_its_page(driver: Any, site: Path) -> None:
    """Every tag page's worked example is the corpus file made for the tag, and its
    "Open it in the inspector" link carries that file: the inspector shows the same
    OB3D-JSON as the Python codec. An address whose bytes are not base64, or too
    many, is one line of status, not a page error."""
    import html

    for tag in ("HIER_Axes", "PRIM_Points", "OB3D_Name"):
        page = (site / f"tag-{tag}.html").read_text(encoding="utf-8")
        href = re.search(r'<a href="(inspect.html#[^"]+)">Open it in the inspector</a>', page)
        assert href is not None, tag
        data = (corpus.CORPUS / "valid" / f"tag-{corpus.slug(tag)}.ob3d").read_bytes()
        shown_bytes = "".join(re.findall(r'<tr id="tag-[^"]*"[^>]*><td><code>\d+</code></td><td><code>([^<]*)</code>',
                                         page)).replace(" ", "")  # fmt: skip
        assert bytes.fromhex(shown_bytes) == data, tag
        driver.get("about:blank")  # a page load each time: a hash change alone would race the last file's state
        driver.get((site / "inspect.html").as_uri() + "#" + html.unescape(href.group(1)).split("#", 1)[1])
        assert _wait(driver) == "done", tag
        shown = driver.execute_script("return document.getElementById('json').textContent")
        assert shown == ob3d.to_json(ob3d.decode(data)), tag
    for address, said in (("#name=x.ob3d&bytes=%%%", "not base64"), ("#bytes=" + "A" * (1 << 20 | 4), "more than")):
        driver.get("about:blank")
        driver.get((site / "inspect.html").as_uri() + address)
        time.sleep(0.2)
        assert said in driver.execute_script("return document.getElementById('status').textContent"), address
    assert _severe(driver) == []


def test_the_file_survives_back_and_reference_links_open_beside_the_inspector(driver: Any, site: Path) -> None:
    """A reader follows a link to the reference and comes Back: the inspector shows the
    same file again (it was lost). Every reference link the inspector makes opens in
    one tab kept for the reference, not over the inspector."""
    _open(driver, site)
    data = (corpus.CORPUS / "valid" / "vert.ob3d").read_bytes()
    assert _show(driver, "vert.ob3d", data) == "done"
    targets = driver.execute_script(
        "return [...new Set([...document.querySelectorAll('#inspection a[href]')].map(a => a.target))]"
    )
    assert targets == ["ob3d-reference"], targets
    driver.get((site / "chunk-VERT.html").as_uri())
    driver.back()
    assert _wait(driver) == "done"
    shown = driver.execute_script("return document.getElementById('json').textContent")
    assert shown == ob3d.to_json(ob3d.decode(data))
    assert "vert.ob3d" in driver.execute_script("return document.getElementById('status').textContent")
    driver.get((site / "inspect.html").as_uri())  # a new load, no page cache: the session's copy
    assert _wait(driver) == "done"
    assert driver.execute_script("return document.getElementById('json').textContent") == shown


def test_a_lenient_reading_shows_what_follows_an_unknown_tag(driver: Any, site: Path) -> None:
    """R17: a lenient reader keeps the chunk it cannot read as raw bytes and reads the
    rest. With the box ticked, the strict error line stays and the OB3D-JSON below is
    the Python codec's lenient decode of the same file, for every invalid corpus file
    with an unknown tag; ticking it after the error shows it at once."""
    from selenium.webdriver.common.by import By

    _open(driver, site)
    unknown = [e for e in corpus.load() if e.kind == "invalid" and e.category == "unknown-tag"]
    assert unknown
    box = driver.find_element(By.ID, "lenient")
    for k, e in enumerate(unknown):
        data = e.input_path.read_bytes()
        if k == 0:
            assert _show(driver, e.name, data) == "error"
            box.click()  # ticked after the error: the same file, read again
            assert _wait(driver) == "error"
        else:
            assert _show(driver, e.name, data) == "error"
        with pytest.warns(UserWarning, match="kept verbatim"):  # the Python codec says what it kept
            want = ob3d.to_json(ob3d.decode(data, strict=False))
        assert driver.execute_script("return document.getElementById('json').textContent") == want, e.name
        note = driver.execute_script("return document.getElementById('lenient-note').textContent")
        assert note.startswith("Read leniently (R17): ") and " kept as raw bytes" in note, note
    box.click()
    assert _severe(driver) == []


def test_go_to_offset_marks_the_row_holding_that_byte(driver: Any, site: Path) -> None:
    """Offsets as a hex dump or an error line gives them, decimal or 0x hex: in a valid
    file the marked row is the byte range holding the byte (the ranges of vert.ob3d's
    walk, computed here from its ckSize fields); in a broken one, the line of sixteen.
    An offset past the end is answered, not followed."""
    from selenium.webdriver.common.by import By

    def go(offset: str) -> tuple[str | None, str]:
        box = driver.find_element(By.ID, "goto-offset")
        box.clear()
        box.send_keys(offset)
        driver.find_element(By.CSS_SELECTOR, "#goto button").click()
        at = "#hex .hex-row.at .off"
        row = driver.execute_script("const r = document.querySelector(arguments[0]); return r && r.textContent", at)
        return row, driver.execute_script("return document.getElementById('goto-note').textContent")

    _open(driver, site)
    data = (corpus.CORPUS / "valid" / "vert.ob3d").read_bytes()
    assert _show(driver, "vert.ob3d", data) == "done"
    assert go("0") == ("0", "Byte 0 (0x0) is in the marked row.")
    assert go("0x9")[0] == "8"  # inside the form type, bytes 8..11
    assert go("14")[0] == "12"  # inside the first chunk's ID, bytes 12..15
    note = go(str(len(data)))[1]
    assert "Give an offset from 0 to" in note and str(len(data) - 1) in note
    assert "Give an offset" in go("twelve")[1]
    # a chunk, or a record of one: vert.ob3d's chunk 0 starts at 12, its record 0 after
    # the chunk's 8-byte header and its ULONG count, at 24
    assert go("chunk 0") == ("12", "chunk 0 starts at byte 12 (0xc).")
    assert go("chunk 0 record 0") == ("24", "chunk 0 record 0 starts at byte 24 (0x18).")
    assert go("chunk 9 record 0")[1] == "The file has no chunk 9 record 0."
    # the data inspector at the cursor, each reading computed here from the bytes themselves
    axes = (corpus.CORPUS / "valid" / "tag-hier-axes.ob3d").read_bytes()
    assert _show(driver, "tag-hier-axes.ob3d", axes) == "done"
    go("32")
    read = dict(driver.execute_script(
        "return [...document.querySelectorAll('#data-inspector tbody tr')].map(r => [r.cells[0].textContent,"
        " r.cells[1].textContent])"))  # fmt: skip
    at = axes[32:]
    exponent, mantissa = int.from_bytes(at[0:2], "big") & 0x7FFF, int.from_bytes(at[4:12], "big")
    want = {
        "UBYTE": at[0], "UWORD": int.from_bytes(at[:2], "big"), "WORD": int.from_bytes(at[:2], "big", signed=True),
        "ULONG": int.from_bytes(at[:4], "big"), "LONG": int.from_bytes(at[:4], "big", signed=True),
        "IEEESINGLE": struct.unpack(">f", at[:4])[0], "IEEEDOUBLE": struct.unpack(">d", at[:8])[0],
        "IEEEEXTENDED": math.ldexp(mantissa, exponent - 16383 - 63) * (-1 if at[0] & 0x80 else 1),
    }  # fmt: skip
    for name, value in want.items():
        assert float(read[name]) == value, (name, read[name], value)
    assert read["IEEESINGLE"] == "1"  # 3F 80 00 00
    go(str(len(axes) - 2))
    read = dict(driver.execute_script(
        "return [...document.querySelectorAll('#data-inspector tbody tr')].map(r => [r.cells[0].textContent,"
        " r.cells[1].textContent])"))  # fmt: skip
    assert read["ULONG"] == "past the end" and read["UWORD"] != "past the end"
    # Find: a tag by name, a value, bytes; again for the next place, wrapping round
    def find(what: str) -> str:
        box = driver.find_element(By.ID, "find-what")
        box.clear()
        box.send_keys(what)
        driver.find_element(By.CSS_SELECTOR, "#find button").click()
        return str(driver.execute_script("return document.getElementById('goto-note').textContent"))

    tag_at = axes.find(bytes.fromhex("00040009"))  # HIER_Axes, 0x00040009 by the spec's table
    assert find("HIER_Axes").startswith(f"Found at byte {tag_at} ")
    places = [k for k in range(len(axes) - 3) if axes[k : k + 4] == b"\0\0\0\1"]
    assert len(places) >= 2
    founds = [find("00 00 00 01"), find("0x00000001"), find("00000001")]
    expected = [places[n % len(places)] for n in range(3)]
    assert founds == [f"Found at byte {k} (0x{k:x}); Find again for the next." for k in expected]
    assert find("de ad be ef") == "Not in the file: de ad be ef"
    assert find("not a pattern").startswith("Find a tag's name")
    broken = data[:-3]  # ends inside the last field
    assert _show(driver, "short.ob3d", broken) == "error"
    # the FORM's ckSize now claims 3 bytes more than there are (4-7, marked): from byte 8
    # on the file is bytes alone, sixteen a line from there; in the classic grid, from 0
    assert go("0x1d")[0] == "24"
    driver.find_element(By.ID, "grid").click()
    assert go("0x1d")[0] == "16"
    driver.find_element(By.ID, "grid").click()
    assert _severe(driver) == []


def test_every_corpus_file_shows_what_the_python_codec_says(driver: Any, site: Path) -> None:
    _open(driver, site)
    checked = 0
    for e in corpus.load():
        if e.kind not in ("valid", "invalid"):
            continue
        data = e.input_path.read_bytes()
        state = _show(driver, e.name, data)
        try:
            want = ob3d.to_json(ob3d.decode(data))
        except ob3d.Ob3dError as exc:
            assert state == "error", e.name
            assert driver.execute_script("return document.getElementById('error-line').textContent") == str(exc)
            # the line's category and the errata it cites, linked to the reference
            links = driver.execute_script(
                "return [...document.querySelectorAll('#error-links a')].map(a => a.getAttribute('href'))"
            )
            cited = [f"errata.html#{r}" for r in re.findall(r"\((R\d+[a-z]?)\)", exc.message)]
            assert links == [f"messages.html#category-{exc.category}", *cited], e.name
            if exc.offset is not None and exc.offset < len(data):
                # the byte the error names is the one marked in the hex view
                marked = driver.execute_script(
                    "const m = document.getElementById('error-byte'); return m && m.textContent"
                )
                assert marked == f"{data[exc.offset]:02x}", e.name
            if exc.offset is not None and data:
                # a marked byte says what is wrong there, even when the error is past the end
                # (regression: 9 of 33 invalid files showed no marked byte)
                said = driver.execute_script(
                    "const m = document.querySelector('#hex mark[data-error]'); return m && m.dataset.error"
                )
                assert said is not None and said.endswith(str(exc)), e.name
                if exc.offset >= len(data):
                    assert said.startswith("the file ends here: "), e.name
        else:
            assert state == "done", e.name
            shown = driver.execute_script("return document.getElementById('json').textContent")
            assert shown == want, e.name
            findings = driver.execute_script(
                "return [...document.querySelectorAll('#findings li.error, #findings li.warning')]"
                ".map(li => li.querySelector('.line').textContent)"
            )
            assert findings == [str(f) for f in ob3d.validate(ob3d.decode(data))], e.name
        checked += 1
    assert checked > 150
    assert _severe(driver) == []


# The field each invalid corpus file's error blames, read off its bytes by the spec's
# layout (a chunk header is ID and ckSize at +0 and +4, a counted chunk's count at +8;
# the PREF chunk's UWORD PrefLines, ULONG PrefSize and text follow its header): the
# lying count or length, all of an unknown tag, what is left of a field cut short,
# the header field whose size runs past the end. Not the codec's offset, which for a
# count that claims too much is where the counted things would start (R28).
BLAMED = {
    "bytes-after-form": (44, 46, "the 2 bytes after the FORM"),
    "charstring-past-chunk": (68, 70, "a CHARSTRING whose UWORD length says 9000"),
    "chunk-past-form": (16, 20, "VERT's ckSize 100"),
    "cols-bomb": (32, 34, "ATTR_ColourSize's cols 65535, which sizes the ATTR_Diffuse after it"),
    "count-bomb": (20, 24, "NumVERTs 0xffffffff"),
    "fixed-field-truncated": (32, 40, "the 8 bytes left of a 12-byte field"),
    "form-claims-more": (4, 8, "the FORM's ckSize"),
    "form-size-below-4": (4, 8, "the FORM's ckSize 2"),
    "leftover-bytes": (28, 30, "the 2 bytes after the last record"),
    "maclines-mismatch": (31, 33, "MacLines 2, for a one-line macro"),
    "missing-pad": (16, 20, "the odd ckSize whose pad byte is missing"),
    "name-past-chunk": (32, 34, "OB3D_Name's length 500"),
    "not-form": (0, 4, "LIST, where FORM stands"),
    "not-ob3d": (8, 12, "the form type LWO2"),
    "numpts-bomb": (32, 36, "PRIM_Points' numpts 0x10000000"),
    "numtags-bomb": (24, 28, "the record's tag count 0x40000000"),
    "nurbweights-without-points": (28, 32, "the PRIM_NURBWeights tag, with no PRIM_Points before it (R18)"),
    "one-tag-in-two-bytes": (24, 28, "a tag count of 1 with 2 bytes left"),
    "pref-no-final-newline": (20, 22, "PrefLines"),
    "preflines-mismatch": (20, 22, "PrefLines 3, for a one-line text"),
    "prefsize-past-chunk": (22, 26, "PrefSize 1000"),
    "records-past-chunk": (20, 24, "NumEDGEs 3, with room for one"),
    "second-pref": (48, 52, "the second PREF chunk's ID"),
    "short-input": (0, 11, "all 11 bytes: a FORM header takes 12"),
    "spln-weights-outside-spln": (28, 32, "the SPLN_NURBWeights tag, with no SPLN_NURBPoints count before it"),
    "stray-bytes": (24, 30, "6 bytes that cannot hold a chunk header"),
    "surfx-tag-without-extension": (28, 32, "the unknown tag 0x000a0000"),
    "tag-value-truncated": (36, 38, "the 2 bytes left of a 4-byte tag value"),
    "unknown-tag": (28, 32, "the unknown tag 0x000b0003"),
}
# where a PREF line breaks a rule the byte walk does not know (R6), the whole text
BLAMED_TEXT = ("pref-bad-variant", "pref-ubyteint", "pref-variant-of-other-kind")


def test_a_broken_file_keeps_its_labels_and_marks_the_whole_failing_field(driver: Any, site: Path) -> None:
    """Everything before the failure was an unlabelled hex dump, and one byte of the
    failing field (or none: 9 of 33 files) was marked. Now the ranges before it keep
    their labels and links, every byte of the field to blame is marked and says the
    error line, and what follows the failure is bytes alone; the classic grid marks
    the same bytes. Checked for every invalid file of the corpus."""
    from selenium.webdriver.common.by import By

    _open(driver, site)
    invalid = [e for e in corpus.load() if e.kind == "invalid"]
    assert {e.name for e in invalid} == set(BLAMED) | set(BLAMED_TEXT)
    grid = driver.find_element(By.ID, "grid")
    driver.execute_script("const h = document.getElementById('hex'); h.style.height = '4000px';")
    for e in invalid:
        data = e.input_path.read_bytes()
        with pytest.raises(ob3d.Ob3dError) as caught:
            ob3d.decode(data)
        if e.name in BLAMED:
            want = BLAMED[e.name][:2]
        else:  # the PREF text: after the chunk header and its UWORD and ULONG
            want = (26, 26 + int.from_bytes(data[22:26], "big"))
        assert _show(driver, e.name, data) == "error", e.name
        if e.name == "unknown-tag":  # its VERT chunk claims one record (NumVERTs 1, bytes 20-23), which fails
            note = driver.execute_script("return document.querySelector('#tree > .chunk .note').textContent")
            assert note == " 0 of 1 records read before the failure", note
        hidden = "return ['summary', 'preview'].map(id => document.getElementById(id).closest('section').hidden)"
        assert driver.execute_script(hidden) == [True, True]  # nothing to sum up or draw
        for mode in ("ranges", "grid"):
            rows = driver.execute_script(
                "return [...document.querySelectorAll('#hex .hex-row')].map(r => [Number(r.querySelector('.off')"
                ".textContent), !!r.querySelector('a'), [...r.querySelectorAll('mark')].map(m => [Number("
                "m.dataset.at === undefined ? -1 : m.dataset.at), m.textContent, m.dataset.error])])"
            )
            marked = [m for _, _, marks in rows for m in marks]
            # a row of a range shows its first sixteen bytes; the grid, every byte
            shown = data[want[0] : want[1]] if mode == "grid" else data[want[0] : min(want[1], want[0] + 16)]
            assert [m[1] for m in marked] == [f"{b:02x}" for b in shown], (e.name, mode, marked)
            past = caught.value.offset is not None and caught.value.offset >= len(data)
            assert all(m[2] == ("the file ends here: " if past else "") + str(caught.value) for m in marked), e.name
            if mode == "ranges":
                # labelled up to the failing field; the rows after the failure, bytes alone
                assert all(linked for at, linked, _ in rows if at < want[0]), (e.name, rows)
                if caught.value.category not in ("count-mismatch", "bad-pref"):  # not rules checked after a whole field
                    after = max(want[1], caught.value.offset or 0)
                    assert not any(linked for at, linked, _ in rows if at >= after), (e.name, rows)
                grid.click()
            else:
                assert [m[0] for m in marked] == list(range(*want)), e.name  # the grid's bytes say where they are
                grid.click()
    assert _severe(driver) == []


def test_the_bytes_of_a_file_link_to_their_schema_pages(driver: Any, site: Path) -> None:
    _open(driver, site)
    valid = next(e for e in corpus.load() if e.kind == "valid" and e.name == "attr")
    driver.find_element("id", "file").send_keys(str(valid.input_path))  # the real file input
    assert _wait(driver) == "done"
    # the view draws only the rows on screen: make the screen tall enough for all of them
    driver.execute_script("const h = document.getElementById('hex'); h.style.height = '20000px';"
                          " h.dispatchEvent(new Event('scroll'));")
    time.sleep(0.2)
    rows = driver.execute_script(
        "return [...document.querySelectorAll('#hex .hex-row')].map(r => [r.children[0].textContent,"
        " r.children[1].textContent, r.querySelector('a').getAttribute('href'), r.querySelector('a').textContent])"
    )
    assert rows[0] == ["0", "46 4f 52 4d", "container.html#container", "FORM"]
    assert any(href == "tag-ATTR_Diffuse.html" and label.startswith("tag ATTR_Diffuse") for _, _, href, label in rows)
    for _, _, href, _ in rows:
        assert (site / href.split("#")[0]).is_file(), href
    driver.set_window_size(1280, 2200)
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    shot = ARTIFACTS / "inspect-valid.png"
    driver.save_screenshot(str(shot))
    assert shot.stat().st_size > 10_000
    broken = next(e for e in corpus.load() if e.kind == "invalid" and e.name == "chunk-past-form")
    driver.find_element("id", "file").send_keys(str(broken.input_path))
    assert _wait(driver) == "error"
    driver.save_screenshot(str(ARTIFACTS / "inspect-error.png"))
    driver.set_window_size(1280, 1000)
    assert _severe(driver) == []


def test_a_million_vertex_mesh_shows_its_bytes_first_and_holds_little(driver: Any, site: Path) -> None:
    """The 68 MB mesh: its bytes pane stayed empty for 24.6 s while the whole OB3D-JSON
    text was built, and the page held 1.13 GB of JS heap (16x the file). Now a byte range
    shows within 3 s (0.04 s measured here), the page is done within 20 s (2.9 s) and holds
    at most 6x the file (1.2x): a page of records a chunk is kept, the others are read again
    when shown; validation and the OB3D-JSON wait to be asked. The page answers
    throughout, and a progress bar says how far the decode is."""
    path = workloads.write(REPO / "build" / "bench", "mesh-1000000.ob3d", workloads.mesh(1_000_000))
    size = path.stat().st_size
    _open(driver, site)
    started = time.monotonic()
    driver.find_element("id", "file").send_keys(str(path))
    # while it decodes, the page answers: no script waits long for the main thread
    waits, progress = [], []
    while driver.execute_script("return document.body.dataset.state") not in ("done", "error"):
        t0 = time.monotonic()
        progress.append(driver.execute_script(
            "const p = document.getElementById('progress'); return p.hidden ? null : p.value"))  # fmt: skip
        waits.append(time.monotonic() - t0)
        assert time.monotonic() - started < 240, "the mesh did not finish"
        time.sleep(0.2)
    took = time.monotonic() - started
    assert driver.execute_script("return document.body.dataset.state") == "done"
    dataset = driver.execute_script("return Object.assign({}, document.body.dataset)")
    heap = driver.execute_script("return performance.memory.usedJSHeapSize")
    print(f"1M-vertex mesh ({size / 1e6:.0f} MB): first byte range after {dataset['bytesMs']} ms, tree after "
          f"{dataset['treeMs']} ms, decoded in {dataset['decodeMs']} ms, done in {took:.1f} s; JS heap "
          f"{heap / 1e6:.0f} MB ({heap / size:.2f}x the file); longest wait for the page {max(waits):.3f} s "
          f"over {len(waits)} probes")  # fmt: skip
    assert int(dataset["bytesMs"]) < 3000 and int(dataset["treeMs"]) < 2000
    assert took < 20
    assert heap <= 6 * size
    seen = [p for p in progress if p is not None]
    assert seen == sorted(seen) and all(0 <= p <= 1 for p in seen), seen  # it only goes forward
    assert driver.execute_script("return document.getElementById('progress').hidden") is True
    assert driver.find_element("id", "validate").text.startswith("Validate")  # a large file waits to be asked
    assert driver.find_element("id", "write-json").text.startswith("Write the OB3D-JSON")
    assert driver.find_element("id", "draw").text.startswith("Draw the polygons")  # the preview too
    assert driver.execute_script("return document.getElementById('json').textContent") == ""
    assert len(waits) > 3 and max(waits) < 1.0
    # the hex view holds only the rows on screen, and scrolls to the end of the file
    rows = driver.execute_script("return document.querySelectorAll('#hex .hex-row').length")
    assert 0 < rows < 100
    driver.execute_script("const h = document.getElementById('hex'); h.scrollTop = h.scrollHeight;")
    time.sleep(0.3)
    last = driver.execute_script(
        "const r = [...document.querySelectorAll('#hex .hex-row')].pop(); return [r.children[0].textContent,"
        " r.children[1].textContent, r.querySelector('a').textContent]"
    )
    # the file ends with the last triangle's three ULONG point indices
    tail = path.read_bytes()[-12:]
    assert last[0] == str(size - 12) and last[1] == tail.hex(" "), last
    assert last[2] == "points (ULONG)", last
    # records past the kept page are read again when shown: the mesh's vertex i stands
    # at (i mod 1000, i div 1000, 0) on its 1000-wide grid (workloads.mesh)
    vert = next(i for i, c in enumerate(driver.find_elements("css selector", "#tree > .chunk")) if "VERT" in c.text)
    driver.find_elements("css selector", "#tree > .chunk > .row")[vert].click()
    driver.find_element("css selector", "#tree .chunk[aria-expanded=true] > ul > .more").click()
    from selenium.webdriver.support.ui import WebDriverWait

    def record(d: Any) -> Any:
        rows = d.find_elements("css selector", "#tree .chunk[aria-expanded=true] > ul > .record")
        return rows[50] if len(rows) > 50 else None

    shown = WebDriverWait(driver, 20).until(record)
    assert shown.text.startswith("record 50") and shown.get_attribute("aria-selected") == "true", shown.text
    shown.find_element("css selector", ".row").click()
    for _ in range(2):  # the tag list, then its tag
        shown.find_elements("css selector", "[aria-expanded=false] > .row > .twisty")[0].click()
    values = shown.text
    assert "position = [50, 0, 0]" in values, values
    assert _severe(driver) == []


def test_the_keyboard_alone_opens_the_tree(driver: Any, site: Path) -> None:
    """The WAI-ARIA tree pattern: Tab enters the tree at its first chunk (one item in
    the Tab order), Right opens it, Down reaches record 0 and selects it (the bytes
    follow), Right opens the record to its tags and values, Left closes it, Home and
    End reach the first and the last item shown; aria-expanded, aria-selected and
    aria-level say so throughout. Tab from the selected item reaches its reference
    link, then leaves the tree."""
    import json

    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.keys import Keys

    _open(driver, site)
    valid = next(e for e in corpus.load() if e.kind == "valid" and e.name == "attr")
    assert _show(driver, valid.name, valid.input_path.read_bytes()) == "done"

    def press(key: str) -> Any:
        ActionChains(driver).send_keys(key).perform()  # a key press, to whatever has the focus
        return driver.switch_to.active_element

    def attrs(item: Any) -> tuple[str | None, ...]:
        return tuple(item.get_attribute(a) for a in ("role", "aria-level", "aria-expanded", "aria-selected"))

    driver.execute_script("document.getElementById('file').focus()")  # where a keyboard user opened the file
    focus = driver.switch_to.active_element
    for _ in range(40):  # Tab on: the first chunk of the tree
        focus = press(Keys.TAB)
        if focus.get_attribute("role") == "treeitem":
            break
    assert attrs(focus) == ("treeitem", "1", "false", "false") and focus.text.startswith("0: ATTR"), focus.text
    in_tab_order = "return document.querySelectorAll('#tree [role=treeitem][tabindex=\"0\"]').length"
    assert driver.execute_script(in_tab_order) == 1
    focus = press(Keys.ARROW_RIGHT)  # opens it, the focus stays
    assert attrs(focus)[:3] == ("treeitem", "1", "true")
    focus = press(Keys.ARROW_DOWN)
    assert attrs(focus) == ("treeitem", "2", "false", "true") and focus.text.startswith("record 0"), focus.text
    line = driver.execute_script("return document.getElementById('selection').textContent")
    assert line.startswith("Selected chunk 0 ATTR, record 0: from byte 24"), line  # the bytes follow the tree
    focus = press(Keys.ARROW_RIGHT)
    assert attrs(focus)[2] == "true"
    focus = press(Keys.ARROW_RIGHT)  # into the record: its first item, the tag list
    assert attrs(focus)[1] == "3" and focus.text.startswith("tags ("), focus.text
    focus = press(Keys.ARROW_RIGHT)
    focus = press(Keys.ARROW_RIGHT)
    first = json.loads(ob3d.to_json(ob3d.decode(valid.input_path.read_bytes())))["chunks"][0]["records"][0]["tags"][0]
    assert attrs(focus)[1] == "4" and focus.text == first["tag"], focus.text  # its first tag, as Python reads it
    shown = driver.execute_script("return document.querySelector('#tree .record').textContent")
    assert "ATTR_Diffuse" in shown and "red" in shown
    focus = press(Keys.ARROW_LEFT)  # to its parent, the tag list
    assert attrs(focus)[1] == "3"
    focus = press(Keys.ARROW_LEFT)  # closes it
    assert attrs(focus)[2] == "false"
    focus = press(Keys.END)
    last = driver.execute_script(
        "const all = [...document.querySelectorAll('#tree [role=treeitem]')]"
        ".filter(li => !li.parentNode.closest('ul[hidden]')); return all[all.length - 1]"
    )
    assert focus == last
    focus = press(Keys.HOME)
    assert focus.text.startswith("0: ATTR")
    focus = press(Keys.TAB)  # its reference link
    assert focus.tag_name == "a" and focus.get_attribute("href").endswith("chunk-ATTR.html"), focus.tag_name
    focus = press(Keys.TAB)  # out of the tree
    assert driver.execute_script("return !document.getElementById('tree').contains(arguments[0])", focus)
    assert _severe(driver) == []


def test_the_bytes_take_the_arrow_keys_and_say_which_row_is_selected(driver: Any, site: Path) -> None:
    """The byte view is a WAI-ARIA grid whose rows say their place (aria-rowindex of
    aria-rowcount: only the rows on screen exist) and which is selected. Down selects
    the next range, Up the one before; in the classic grid, Right the next byte and
    Down the byte sixteen on. vert.ob3d's ranges, from its bytes: FORM 0-3, ckSize 4-7,
    the form type 8-11, the chunk ID 12-15."""
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.keys import Keys

    _open(driver, site)
    data = (corpus.CORPUS / "valid" / "vert.ob3d").read_bytes()
    assert _show(driver, "vert.ob3d", data) == "done"

    def press(key: str) -> tuple[Any, ...]:
        ActionChains(driver).send_keys(key).perform()
        return tuple(driver.execute_script(
            "const r = document.querySelector('#hex [role=row][aria-selected=true]'); return [r &&"
            " r.getAttribute('aria-rowindex'), document.getElementById('selection').textContent]"))  # fmt: skip

    grid = driver.find_element("id", "hex")
    assert grid.get_attribute("role") == "grid"
    count = int(driver.execute_script("return document.getElementById('hex-note').textContent").split()[0])
    assert grid.get_attribute("aria-rowcount") == str(count)
    driver.execute_script("document.getElementById('hex').focus()")
    row, line = press(Keys.HOME)
    assert row == "1" and line.startswith("Selected bytes 0–3 (0x0–0x3), 4 bytes: FORM"), line
    row, line = press(Keys.ARROW_DOWN)
    assert row == "2" and line.startswith("Selected bytes 4–7 "), line
    row, line = press(Keys.ARROW_DOWN)
    row, line = press(Keys.ARROW_DOWN)
    assert row == "4" and line.startswith("Selected bytes 12–15 "), line
    row, line = press(Keys.ARROW_UP)
    assert row == "3" and line.startswith("Selected bytes 8–11 "), line
    driver.find_element("id", "grid").click()
    driver.execute_script("document.getElementById('hex').focus()")
    row, line = press(Keys.ARROW_RIGHT)  # byte 9: still the form type, in line 1
    assert row == "1" and line.startswith("Selected bytes 8–11 "), line
    row, line = press(Keys.ARROW_DOWN)  # byte 25, in line 2
    assert row == "2" and "Selected bytes" in line
    shaded = driver.execute_script("return [...document.querySelectorAll('#hex .sel')].map(b => Number(b.dataset.at))")
    assert 25 in shaded, shaded
    driver.find_element("id", "grid").click()
    assert _severe(driver) == []


def test_the_tree_and_the_bytes_are_one_selection(driver: Any, site: Path) -> None:
    """Opening a chunk in the tree marks its first bytes, 12 (after the FORM header);
    opening its first record marks byte 24 (the chunk's 8-byte header and its ULONG
    record count after it); clicking a byte range opens and marks its record in the
    tree, and the line under the bytes says which bytes, how many, and what they are."""
    from selenium.webdriver.common.by import By

    _open(driver, site)
    data = (corpus.CORPUS / "valid" / "attr.ob3d").read_bytes()
    assert _show(driver, "attr.ob3d", data) == "done"

    def marked() -> Any:
        return driver.execute_script(
            "const r = document.querySelector('#hex .hex-row.at .off'); return r && r.textContent"
        )

    def line() -> str:
        return str(driver.execute_script("return document.getElementById('selection').textContent"))

    from selenium.webdriver.support.ui import WebDriverWait

    def settles(want: Any) -> Any:
        # a details' toggle event comes a task after the click: under CI's load, later still
        try:
            return WebDriverWait(driver, 10).until(lambda d: (marked(), line()) if want(marked(), line()) else None)
        except Exception:
            return (marked(), line())

    driver.find_element(By.CSS_SELECTOR, "#tree > .chunk > .row").click()
    got = settles(lambda m, t: m == "12" and t == "Selected chunk 0 ATTR: from byte 12 (0xc).")
    assert got == ("12", "Selected chunk 0 ATTR: from byte 12 (0xc)."), got
    driver.find_element(By.CSS_SELECTOR, "#tree .record > .row").click()
    got = settles(lambda m, t: m == "24" and t.startswith("Selected chunk 0 ATTR, record 0: from byte 24"))
    assert got[0] == "24" and got[1].startswith("Selected chunk 0 ATTR, record 0: from byte 24"), got
    driver.find_element(By.CSS_SELECTOR, "#tree > .chunk > .row").click()  # closed again
    closed = "return document.querySelector('#tree > .chunk').getAttribute('aria-expanded') === 'false'"
    WebDriverWait(driver, 10).until(lambda d: d.execute_script(closed))
    tag = data.find(bytes.fromhex("00080001"), 24)  # ATTR_Diffuse's value, in record 0
    # found and clicked in one step: the view remakes its rows as it scrolls, so a row
    # fetched first could be gone by the click
    clicked = driver.execute_script(
        "const r = [...document.querySelectorAll('#hex .hex-row')]"
        ".find(r => r.querySelector('.off').textContent === arguments[0]);"
        "if (!r) return false; r.querySelector('.bytes').click(); return true;",
        str(tag),
    )
    assert clicked, tag
    what = "4 bytes: tag ATTR_Diffuse (0x00080001) (/tags/ATTR_Diffuse); in chunk 0, record 0."
    expected = f"Selected bytes {tag}–{tag + 3} (0x{tag:x}–0x{tag + 3:x}), {what}"
    time.sleep(0.3)  # the tree's own toggles, quiet, come a task later: they must not change the line
    assert line() == expected
    selected = driver.execute_script("return [...document.querySelectorAll('#tree .selected')].map(s => s.textContent)")
    assert len(selected) == 1 and selected[0].startswith("record 0"), selected
    opened = "return document.querySelector('#tree > .chunk').getAttribute('aria-expanded')"
    assert driver.execute_script(opened) == "true"
    chosen = "return document.querySelector('#tree .record').getAttribute('aria-selected')"
    assert driver.execute_script(chosen) == "true"
    assert _severe(driver) == []


def test_a_finding_leads_to_its_bytes_and_its_chunk_says_it_has_findings(driver: Any, site: Path) -> None:
    """back.ob3d's three textures index a TXTR chunk the file lacks (R22): three
    findings, at the offsets the Python codec gives. 'its bytes' selects the range at the offset and
    its chunk in the tree; the chunk's summary counts its findings."""
    from selenium.webdriver.common.by import By

    _open(driver, site)
    data = (corpus.CORPUS / "valid" / "back.ob3d").read_bytes()
    want = ob3d.validate(ob3d.decode(data))
    assert len(want) == 3
    assert _show(driver, "back.ob3d", data) == "done"
    summary = driver.find_element(By.CSS_SELECTOR, "#tree > .chunk > .row").text
    assert summary.endswith("· 3 findings"), summary
    driver.find_elements(By.CSS_SELECTOR, "#findings button.to-bytes")[1].click()
    line = driver.execute_script("return document.getElementById('selection').textContent")
    assert line.startswith(f"Selected bytes {want[1].offset}–"), line
    marked = driver.execute_script(
        "const r = document.querySelector('#hex .hex-row.at .off'); return r && r.textContent"
    )
    assert int(marked) <= want[1].offset, marked
    assert _severe(driver) == []


def test_the_summary_says_what_ob3d_info_says_first(driver: Any, site: Path) -> None:
    """The size, the chunks with their records and the PREF settings, word for word as
    `ob3d info` prints them, for every valid file of the corpus."""
    from ob3dgen.schema.loader import load_schema
    from ob3dtools.inspect.info import info

    schema = load_schema(REPO / "schema" / "ob3d.yaml")
    _open(driver, site)
    checked = 0
    for e in corpus.load():
        if e.kind != "valid":
            continue
        data = e.input_path.read_bytes()
        assert _show(driver, e.name, data) == "done", e.name
        want = list(info(schema, data, e.name))[:3]
        shown = driver.execute_script("return document.getElementById('summary').textContent").split("\n")
        assert shown == want, e.name
        checked += 1
    assert checked > 100


def test_a_record_summary_shows_its_name(driver: Any, site: Path) -> None:
    """Records were all 'record N': a scene's hierarchy nodes now say their names, the
    first text their tags hold (OB3D_Name's), as the Python codec decodes them."""
    import json

    from selenium.webdriver.common.by import By

    _open(driver, site)
    data = (corpus.CORPUS / "valid" / "scene.ob3d").read_bytes()
    assert _show(driver, "scene.ob3d", data) == "done"
    doc = json.loads(ob3d.to_json(ob3d.decode(data)))
    index, hier = next((i, c) for i, c in enumerate(doc["chunks"]) if c["id"] == "HIER")
    names = [next(t["name"] for t in r["tags"] if t["tag"] == "OB3D_Name") for r in hier["records"]]
    from selenium.webdriver.support.ui import WebDriverWait

    driver.find_elements(By.CSS_SELECTOR, "#tree > .chunk > .row")[index].click()

    def records(d: Any) -> Any:
        return d.execute_script(
            "return [...document.querySelectorAll('#tree > .chunk')[arguments[0]]"
            ".querySelectorAll('.record > .row')].map(s => s.textContent)",
            index,
        ) or None

    shown = WebDriverWait(driver, 10).until(records)
    assert shown == [f'record {i}: OB3D_Name "{n}"' for i, n in enumerate(names)], shown


def test_tab_walks_the_byte_rows_without_losing_the_focus(driver: Any, site: Path) -> None:
    """The byte view draws only the rows on screen and draws them again as it scrolls:
    Tab through its links lost the focus after about 18 rows (the row it was on was
    remade). Sixty Tabs from the first row stay in the view, one row further each."""
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.keys import Keys

    _open(driver, site)
    data = (corpus.CORPUS / "valid" / "scene.ob3d").read_bytes()
    assert _show(driver, "scene.ob3d", data) == "done"
    count = driver.execute_script("return document.getElementById('hex-note').textContent")
    assert int(count.split()[0]) > 70, count
    driver.execute_script("document.querySelector('#hex .hex-row a').focus()")
    offsets = []  # the offset of the row holding the focus, after each Tab
    for step in range(60):
        ActionChains(driver).send_keys(Keys.TAB).perform()
        time.sleep(0.02)  # the scroll's redraw comes in the next frame
        offsets.append(driver.execute_script(
            "const a = document.activeElement, r = a && a.closest('#hex .hex-row');"
            "return r ? Number(r.querySelector('.off').textContent) : null"))  # fmt: skip
        assert offsets[-1] is not None, (step, offsets)
    assert offsets == sorted(set(offsets)), offsets  # a row further each time


def test_forty_thousand_empty_chunks_open_in_linear_time(driver: Any, site: Path) -> None:
    """Every slice of the decode refreshed every chunk node made so far, and the browser laid
    out a tree of every chunk again after each: 40,000 empty chunks took 184 s. Now a node is
    refreshed by the slice that made it, the tree shows a page of chunks at a time, and the
    byte walk notes each chunk's start, so the last row is found without walking from the start."""
    chunks = ",".join(['{"id":"VERT","records":[]}'] * 40_000)
    doc = ob3d.from_json('{"format":"OB3D-JSON/1","chunks":[' + chunks + "]}")
    data = ob3d.encode(doc)
    _open(driver, site)
    started = time.monotonic()
    assert _show(driver, "empty.ob3d", data) == "done"
    took = time.monotonic() - started
    # the tree holds a page of chunks at a time, and the next page when asked
    assert driver.execute_script("return document.querySelectorAll('#tree > .chunk').length") == 1000
    more = driver.find_element("css selector", "#tree .more-chunks")
    assert more.text == "Show 1000 more of the 39000 chunks after these"
    more.click()
    assert driver.execute_script("return document.querySelectorAll('#tree > .chunk').length") == 2000
    assert driver.execute_script("return document.activeElement.textContent").startswith("1000: ")
    driver.execute_script("const h = document.getElementById('hex'); h.scrollTop = h.scrollHeight;")
    time.sleep(0.3)
    last = driver.execute_script("return [...document.querySelectorAll('#hex .hex-row')].pop().children[1].textContent")
    assert last == "00 00 00 00", last  # the last chunk's record count
    print(f"40,000 empty chunks: done in {took:.1f} s")
    assert took < 30


def test_ninety_thousand_findings_are_counted_not_all_drawn(driver: Any, site: Path) -> None:
    """200,000 findings froze the page for 30 s as list items (and the TypeScript validator was
    quadratic in them); a thousand are drawn, and the rest counted."""
    records = ",".join(['{"tags":[{"tag":"PRIM_Points","points":[0,1,2]}]}'] * 30_000)
    doc = ob3d.from_json('{"format":"OB3D-JSON/1","chunks":[{"id":"PRIM","records":[' + records + "]}]}")
    data = ob3d.encode(doc)
    want = [str(f) for f in ob3d.validate(ob3d.decode(data))]
    assert len(want) == 90_000
    _open(driver, site)
    started = time.monotonic()
    assert _show(driver, "findings.ob3d", data) == "done"
    took = time.monotonic() - started
    shown = driver.execute_script(
        "return [...document.querySelectorAll('#findings li')].map(li => (li.querySelector('.line') || li).textContent)"
    )
    assert shown[:1000] == want[:1000]
    assert shown[1000:] == ["… and 89000 more: `ob3d validate FILE` lists them all."]
    print(f"90,000 findings: done in {took:.1f} s")
    assert took < 30


@pytest.mark.skipif(not AXE.exists(), reason="axe-core is not installed (scripts/setup.sh puts it in build/node)")
def test_axe_finds_no_serious_violation_in_a_file_shown(driver: Any, site: Path) -> None:
    """axe-core on the inspector as it is used, not only empty: a valid file with its
    tree opened to a tag's values and a range selected (tree, treeitem, group, grid,
    row and gridcell roles), in both byte views, and a broken file, at 1280 and 390 px."""
    from selenium.webdriver.common.by import By

    script = AXE.read_text(encoding="utf-8")
    found = []
    for width in (1280, 390):
        driver.set_window_size(width, 1000)
        for name, kind in (("attr", "valid"), ("scene", "valid"), ("unknown-tag", "invalid")):
            _open(driver, site)
            data = (corpus.CORPUS / kind / f"{name}.ob3d").read_bytes()
            _show(driver, name, data)
            for item in ("#tree > .chunk > .row > .twisty", "#tree .record > .row > .twisty"):
                rows = driver.find_elements(By.CSS_SELECTOR, item)
                if rows:
                    rows[0].click()
            for grid in (False, True):
                if grid:
                    driver.find_element(By.ID, "grid").click()
                driver.execute_script(script)
                violations = driver.execute_async_script(
                    "const done = arguments[0]; axe.run(document).then(r => done(r.violations.map("
                    "v => [v.id, v.impact, v.nodes.slice(0, 3).map(n => n.target.join(' '))])));"
                )
                found += [(width, name, grid, *v) for v in violations if v[1] in ("serious", "critical")]
                # nothing shown makes the page itself scroll sideways
                page = "const d = document.documentElement; return d.scrollWidth - d.clientWidth"
                wide = driver.execute_script(page)
                if wide > 0:
                    found.append((width, name, grid, "page wider than the window", wide))
                ARTIFACTS.mkdir(parents=True, exist_ok=True)  # for a reviewer: each view at each width
                driver.save_screenshot(str(ARTIFACTS / f"inspect-{name}-{'grid' if grid else 'ranges'}-{width}.png"))
            driver.find_element(By.ID, "grid").click()
    driver.set_window_size(1280, 1000)
    # axe reads the stylesheets by XHR, which file:// refuses: those log lines are axe's, not the
    # page's, and the browser keeps them for the next test's look at its log (the preview's failed)
    driver.get_log("browser")
    assert found == []


def _placed_scene() -> bytes:
    """Two triangles: one at the world's origin, one in a node placed at x = 10 with its
    axes turned a quarter about z and twice as long (R33), and a clone of that node
    placed at y = -8 (R35): three triangles drawn, one of them the clone's."""
    from ob3dgen.schema.loader import load_schema
    from ob3dtools.scene.scene import Node, Placement, Scene
    from ob3dtools.scene.sceneio import scene_to_json

    scene = Scene()
    scene.nodes.append(Node("placed", None, Placement((10.0, 0.0, 0.0), ((0, 1, 0), (-1, 0, 0), (0, 0, 1)), (2, 2, 2))))
    scene.nodes.append(Node("clone", None, Placement((0.0, -8.0, 0.0)), clone=0))
    for node in (None, 0):
        first = len(scene.positions)
        for p in ((0.0, 0.0, 0.0), (3.0, 0.0, 1.0), (0.0, 2.0, -1.0)):
            scene.add_vertex(p, node)
        scene.faces.append(([first, first + 1, first + 2], node))
    schema = load_schema(REPO / "schema" / "ob3d.yaml")
    return ob3d.encode(ob3d.from_json(scene_to_json(schema, scene)))


def test_the_preview_draws_what_ob3d_preview_draws(driver: Any, site: Path) -> None:
    """The rendered preview: the polygons where the roles put them, placed by their nodes
    (R33) and clones (R35), in the iso view, covering the pixels the Python preview
    covers (an implementation of its own, in ob3dtools.scene.preview) with at least 95%
    overlap; for the corpus scene, a hand-made placed scene and, beside the checkout,
    the Khronos milk truck (nodes and instanced wheels), the teapot and spot."""
    from ob3dgen.schema.loader import load_schema
    from ob3dtools.scene.gltf import read_gltf
    from ob3dtools.scene.obj import read_obj
    from ob3dtools.scene.preview import BACKGROUND, render
    from ob3dtools.scene.sceneio import doc_to_scene, scene_to_json

    schema = load_schema(REPO / "schema" / "ob3d.yaml")
    files = {"scene": (corpus.CORPUS / "valid" / "scene.ob3d").read_bytes(), "placed": _placed_scene()}
    models = REPO.parent / "shared" / "models"
    for rel in ("CesiumMilkTruck/CesiumMilkTruck.gltf", "teapot/teapot.obj", "spot/spot_quadrangulated.obj"):
        path = models / rel
        if path.is_file():
            gltf = rel.endswith(".gltf")
            read = read_gltf(path, path.read_bytes()) if gltf else read_obj(path.read_text(), rel, path.parent)
            files[rel] = ob3d.encode(ob3d.from_json(scene_to_json(schema, read)))
    _open(driver, site)
    for name, data in files.items():
        rows = render(doc_to_scene(schema, ob3d.decode(data)), 512, 512)
        want = {(x, y) for y, r in enumerate(rows) for x in range(512) if tuple(r[3 * x : 3 * x + 3]) != BACKGROUND}
        assert _show(driver, name, data) == "done", name
        drawn = driver.execute_script(
            "const c = document.getElementById('preview'); if (c.hidden) return null;"
            "const g = c.getContext('2d').getImageData(0, 0, c.width, c.height).data, out = [];"
            "for (let i = 0; i < c.width * c.height; i++) if (Math.abs(g[4 * i] - 245) + Math.abs(g[4 * i + 1] - 245)"
            " + Math.abs(g[4 * i + 2] - 242) > 30) out.push(i); return out;"
        )
        assert drawn is not None, name
        got = {(i % 512, i // 512) for i in drawn}
        overlap = len(want & got) / len(want | got)
        print(f"{name}: {len(got)} pixels drawn, {len(want)} by ob3d preview, overlap {overlap:.3f}")
        assert len(want) > 1000 and overlap >= 0.95, (name, overlap)
    note = driver.execute_script("return document.getElementById('preview-note').textContent")
    assert note.split(" ")[0].isdigit() and "(R33)" in note
    # the placed scene's three triangles, the clone's among them
    assert _show(driver, "placed", files["placed"]) == "done"
    note = driver.execute_script("return document.getElementById('preview-note').textContent")
    assert note.startswith("3 polygons"), note
    assert _severe(driver) == []


def test_the_selection_line_says_a_floats_value_and_its_schema_path(driver: Any, site: Path) -> None:
    """Floats showed no value in the bytes pane. A float's row and the selection line
    now say the value its PREF variant reads, as struct reads the same bytes here, and
    the line names the field's schema path as the error lines do (/tags/T/fields/N)."""
    import struct

    _open(driver, site)
    data = (corpus.CORPUS / "valid" / "tag-hier-axes.ob3d").read_bytes()
    assert _show(driver, "tag-hier-axes.ob3d", data) == "done"
    at = data.find(bytes.fromhex("00040009")) + 4  # HIER_Axes' value, then its nine COORFLOATs (IEEESINGLE)
    for k in range(9):
        off = at + 4 * k
        driver.execute_script("window.ob3dSelectBytes(arguments[0])", off)
        line = driver.execute_script("return document.getElementById('selection').textContent")
        value = struct.unpack(">f", data[off : off + 4])[0]
        shown = re.search(r": axes\[(\d)\] \(COORFLOAT ieee-single\) = (\S+) \(/tags/HIER_Axes/fields/0\); ", line)
        assert shown is not None, line
        assert int(shown.group(1)) == k and float(shown.group(2)) == value, line
    assert _severe(driver) == []


def test_a_tag_in_the_tree_selects_its_own_bytes(driver: Any, site: Path) -> None:
    """A tag's item selected only its record's first bytes. Now it selects the tag's
    own range, its value and its fields, as Wireshark's tree does a field's: in
    attr.ob3d, record 0's second tag is ATTR_Diffuse (value 0x00080001) with its
    three ATTFLOATs (no PREF: IEEESINGLE, 4 bytes each, and cols is 3 until the
    ATTR_ColourSize after it), 16 bytes; a value under it selects the same."""
    import json

    _open(driver, site)
    data = (corpus.CORPUS / "valid" / "attr.ob3d").read_bytes()
    assert _show(driver, "attr.ob3d", data) == "done"
    record = json.loads(ob3d.to_json(ob3d.decode(data)))["chunks"][0]["records"][0]
    assert record["tags"][1]["tag"] == "ATTR_Diffuse" and len(record["tags"][1]["diffuse"]) == 3
    at = data.find(bytes.fromhex("00080001"), 24)
    want = f"Selected chunk 0 ATTR, record 0, tag 1: bytes {at}–{at + 15} (0x{at:x}–0x{at + 15:x}), 16 bytes."
    pick = (  # opens what holds the item, then clicks the item's row itself (not its link)
        "const chunk = document.querySelector('#tree > .chunk > .row'); chunk.click();"
        "document.querySelector('#tree .record > .row').click();"
        "const list = document.querySelector('#tree .record > ul > [aria-expanded] > .row'); list.click();"
        "const tag = document.querySelectorAll('#tree .record .tag')[1]; tag.querySelector(':scope > .row').click();"
        "if (arguments[0]) tag.querySelector(':scope > ul > li > .row').click();"
        "return document.getElementById('selection').textContent"
    )
    assert driver.execute_script(pick, False) == want
    row = "const r = document.querySelector('#hex .hex-row.at .off'); return r && r.textContent"
    assert driver.execute_script(row) == str(at)
    _open(driver, site)
    assert _show(driver, "attr.ob3d", data) == "done"
    assert driver.execute_script(pick, True) == want  # its value, diffuse = [...]
    assert _severe(driver) == []
