"""The HTML reference: complete, linked, deterministic, and working in a real browser."""

from __future__ import annotations

import base64
import html
import json
import re
import shutil
import struct
from html.parser import HTMLParser
from pathlib import Path
from typing import Any
from urllib.parse import parse_qs, unquote, urlparse

import markupsafe
import pytest
from conftest import REPO
from ob3d_conformance.handmade import REFERENCE_EXAMPLES as EXAMPLES
from ob3dgen.schema.loader import load_schema
from ob3dgen.schema.model import Schema
from ob3dgen.site.build import Site, build, corpus_examples, corpus_item_examples, source_text

ARTIFACTS = REPO / "build" / "artifacts"


class Links(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.hrefs: list[str] = []
        self.ids: set[str] = set()

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = dict(attrs)
        if a.get("id"):
            self.ids.add(a["id"] or "")
        if tag == "a" and a.get("href"):
            self.hrefs.append(a["href"] or "")


def parse(path: Path) -> Links:
    p = Links()
    p.feed(path.read_text())
    return p


@pytest.fixture(scope="module")
def site(tmp_path_factory: pytest.TempPathFactory, schema: Schema) -> Path:
    out = tmp_path_factory.mktemp("site")
    build(schema, out, corpus_examples(EXAMPLES), source_text(schema), corpus_item_examples(schema))
    return out


def test_every_tag_chunk_and_erratum_has_its_place(site: Path, schema: Schema) -> None:
    tag_pages = sorted(p.name for p in site.glob("tag-*.html"))
    assert len(tag_pages) == len(schema.tags)
    assert len(list(site.glob("chunk-*.html"))) == len(schema.chunks)
    errata_ids = parse(site / "errata.html").ids
    assert {e.id for e in schema.errata} <= errata_ids


def _carries_a_file(target: str, fragment: str) -> bool:
    """An address of the inspector with a file in it (a worked example's link): its
    fragment is the file, not an anchor."""
    return target == "inspect.html" and "bytes" in parse_qs(fragment)


def test_every_page_and_anchor_is_reachable_from_the_index_and_every_link_resolves(site: Path, schema: Schema) -> None:
    seen_pages, linked_anchors = {"index.html"}, set()
    queue = ["index.html"]
    parsed: dict[Path, Links] = {}

    def parse(path: Path) -> Links:  # each page once: all.html alone holds 1700 links into itself
        if path not in parsed:
            parsed[path] = parse_page(path)
        return parsed[path]

    while queue:
        page = queue.pop()
        for href in parse(site / page).hrefs:
            url = urlparse(href)
            assert not url.scheme and not url.netloc, f"{page} links outside the site: {href}"
            target = unquote(url.path) or page
            assert (site / target).exists(), f"{page}: {href} leads nowhere"
            if url.fragment and _carries_a_file(target, url.fragment):
                assert base64.b64decode(parse_qs(url.fragment)["bytes"][0])[:4] == b"FORM", href
            elif url.fragment:
                assert url.fragment in parse(site / target).ids, f"{page}: #{url.fragment} is not in {target}"
                linked_anchors.add(f"{target}#{url.fragment}")
            if target not in seen_pages:
                seen_pages.add(target)
                queue.append(target)
    assert {f"tag-{t.name}.html" for t in schema.tags} <= seen_pages
    assert {f"chunk-{c.name}.html" for c in schema.chunks} <= seen_pages
    assert {f"errata.html#{e.id}" for e in schema.errata} <= linked_anchors


parse_page = parse


def test_the_numeric_index_finds_a_tag_by_value(site: Path) -> None:
    values = (site / "values.html").read_text()
    assert re.search(
        r'<tr id="0x00083020"><td><code>0x00083020</code></td><th scope="row">'
        r'<a href="tag-ATTR_DepthCue.html">ATTR_DepthCue</a>',
        values,
    )


def test_worked_examples_give_the_bytes_of_1_0(site: Path) -> None:
    floats = (site / "floats.html").read_text()
    for variant, hexbytes in [
        ("IEEESINGLE", "3F 80 00 00"),
        ("IEEEDOUBLE", "3F F0 00 00 00 00 00 00"),
        ("IEEEEXTENDED", "3F FF 00 00 80 00 00 00 00 00 00 00"),
        ("CHARSTRING", "00 03 31 2E 30"),
        ("UBYTE", "FF"),
    ]:
        assert re.search(
            rf'id="variant-{variant}"><th scope="row">{variant}</th><td>[^<]*</td><td><code>{hexbytes}</code>', floats
        ), variant


def test_the_decoded_examples_link_bytes_to_fields_and_show_each_floats_value(site: Path) -> None:
    """pref-doubles holds the IEEEDOUBLEs 1.0, -0.0 and 2.5 (3FF0..., 8000..., 4004...);
    attfloat-charstring its colours as text; each example has its section."""
    page = (site / "json.html").read_text()
    assert '<code>00 01 00 00</code></td><td><a href="tag-VERT_Position.html">tag VERT_Position' in page
    for k, (hexbytes, value) in enumerate([("3F F0 00 00 00 00 00 00", "1.0"), ("80 00 00 00 00 00 00 00", "-0.0"),
                                           ("40 04 00 00 00 00 00 00", "2.5")]):  # fmt: skip
        assert (
            f'<code>{hexbytes}</code></td><td><a href="tag-VERT_Position.html#fields">'
            f"position[{k}] (COORFLOAT IEEEDOUBLE) = {value}</a>"
        ) in page, k
    for name in EXAMPLES:
        assert f'<section id="example-{name}">' in page, name
    assert "(ATTFLOAT CHARSTRING) = &#34;" in page and "tag ATTR_ColourSize" in page


def test_the_site_is_deterministic(tmp_path: Path, schema: Schema) -> None:
    assert Site(schema).pages() == Site(schema).pages()


def test_a_doc_edit_changes_exactly_the_pages_that_show_it(tmp_path: Path, schema: Schema) -> None:
    old = "depth cue parameters: min. and max. distance over which depth cueing will occur"
    text = (REPO / "schema" / "ob3d.yaml").read_text()
    assert old in text
    edited_path = tmp_path / "ob3d.yaml"
    edited_path.write_text(text.replace(old, "depth cue parameters, edited"))
    before = Site(schema).pages()
    after = Site(load_schema(edited_path, "schema/ob3d.yaml")).pages()
    changed = sorted(name for name in before if before[name] != after[name])
    showing = sorted(name for name, body in before.items() if old in body or old[:60] in body)
    assert changed == showing
    assert "tag-ATTR_DepthCue.html" in changed and "search.js" in changed


def _browser():  # type: ignore[no-untyped-def]
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = shutil.which("chromium") or "/usr/bin/chromium"
    for flag in (
        "--headless=new",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--enable-precise-memory-info",  # performance.memory as it is, not rounded (the inspector's heap is measured)
    ):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service(shutil.which("chromedriver") or "/usr/bin/chromedriver"), options=options)


# one page of each kind the site has
PAGE_KINDS = ("index.html", "tag-ATTR_Diffuse.html", "tag-HIER_Axes.html", "chunk-TXTR.html", "json.html",
              "errata.html", "floats.html", "messages.html", "enums.html", "pref.html", "values.html",
              "container.html", "source.html", "reader.html", "all.html", "inspect.html")  # fmt: skip

# What a page's form gets wrong, as a browser lays it out: a word of a table cell
# split over two lines, a diagram wider than its column, a diagram's label wider
# than its box or cut short.
FORM_FAULTS = """
const out = [];
const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
for (let n = walker.nextNode(); n; n = walker.nextNode()) {
  if (!n.parentElement.closest("td, th")) continue;
  for (const m of n.data.matchAll(/[\\p{L}\\p{N}_]+/gu)) {
    const r = document.createRange();
    r.setStart(n, m.index);
    r.setEnd(n, m.index + m[0].length);
    const tops = new Set([...r.getClientRects()].map(c => Math.round(c.top)));
    if (tops.size > 1) out.push(["word broken", m[0]]);
  }
}
for (const svg of document.querySelectorAll("figure.layout svg")) {
  if (svg.getClientRects().length === 0) continue;  // a variant not shown
  const column = svg.closest("figure").clientWidth;
  if (svg.getBoundingClientRect().width > column + 0.5) out.push(["diagram too wide", svg.id || ""]);
  for (const t of svg.querySelectorAll("text:not(.offset)")) {
    const box = t.parentElement.querySelector("rect").getBBox().width;
    if (t.getComputedTextLength() > box || t.textContent.includes("\u2026")) out.push(["label cut", t.textContent]);
  }
}
return out.slice(0, 20);
"""


@pytest.mark.skipif(
    shutil.which("chromium") is None or shutil.which("chromedriver") is None,
    reason="Chromium and chromedriver are not installed",
)
def test_in_a_real_browser(site: Path) -> None:
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys

    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    driver = _browser()
    try:
        for page in (
            "index.html",
            "tag-ATTR_Diffuse.html",
            "chunk-TXTR.html",
            "json.html",
            "errata.html",
            "floats.html",
            "messages.html",
        ):
            driver.get((site / page).as_uri())
            errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
            assert errors == [], (page, errors)
            # every link the browser sees resolves to a file (and anchor) of the site
            for href in driver.execute_script("return [...document.querySelectorAll('a[href]')].map(a => a.href)"):
                url = urlparse(href)
                assert url.scheme == "file", href
                target = Path(unquote(url.path))
                assert target.exists(), href
                if url.fragment and not _carries_a_file(target.name, url.fragment):
                    assert url.fragment in parse(target).ids, href
        driver.get((site / "index.html").as_uri())
        box = driver.find_element(By.ID, "q")
        for query in ("0x00080001", "Diffuse"):
            box.clear()
            box.send_keys(query)
            results = [a.text for a in driver.find_elements(By.CSS_SELECTOR, "#results a")]
            assert results and results[0].startswith("ATTR_Diffuse"), (query, results)
        box.clear()
        box.send_keys("stray bytes cannot hold")  # the words of an error line find its message
        results = [a.text for a in driver.find_elements(By.CSS_SELECTOR, "#results a")]
        assert results and results[0] == "chunk-stray", results
        # enum members, PREF variables, float kinds and fields are found, words in any order
        for query, first in (("HT_LAMP", "HT_LAMP 5"), ("PVSPLINE", "PVSPLINE 0x00000008"), ("TIMEBASE", "TIMEBASE"),
                             ("COORFLOAT", "COORFLOAT"), ("cols", "cols"), ("colour diffuse", "ATTR_Diffuse"),
                             ("diffuse colour", "ATTR_Diffuse")):  # fmt: skip
            box.clear()
            box.send_keys(query)
            results = [a.text for a in driver.find_elements(By.CSS_SELECTOR, "#results a")]
            assert results and results[0].startswith(first), (query, results)
        snippets = [s.text for s in driver.find_elements(By.CSS_SELECTOR, "#results .snippet")]
        assert snippets and "diffuse" in snippets[0].lower()
        # Enter opens the first result; Down moves into the list
        box.clear()
        box.send_keys("HT_LAMP")
        box.send_keys(Keys.ARROW_DOWN)
        assert driver.switch_to.active_element.text.startswith("HT_LAMP")
        box.send_keys(Keys.ENTER)
        assert driver.current_url.endswith("enums.html#HIER_Type-HT_LAMP"), driver.current_url
        # a screenshot of each kind of page on both screens, for a reviewer's eye
        for label, (w, h) in {"desktop": (1280, 900), "phone": (390, 844)}.items():
            driver.set_window_size(w, h)
            for page in PAGE_KINDS:
                driver.get((site / page).as_uri())
                shot = ARTIFACTS / f"{page[: -len('.html')]}-{label}.png"
                driver.save_screenshot(str(shot))
                assert shot.stat().st_size > 10_000
        # the phone layout does not scroll sideways, on any page (regression: json.html was
        # 967 px wide, errata.html 482 px, at 390 px); on a phone and a desktop no table
        # breaks a word (regression: 466 words broken mid-word at 1280 px, 2,514 at 390),
        # no diagram is wider than its column and no label is wider than its box
        wide, broken = [], []
        for w in (390, 1280):
            driver.set_window_size(w, 900)
            for page in sorted(p.name for p in site.glob("*.html")):
                driver.get((site / page).as_uri())
                width = driver.execute_script("return document.documentElement.scrollWidth")
                if w == 390 and width > driver.execute_script("return window.innerWidth"):
                    wide.append((page, width))
                broken += [(w, page, *b) for b in driver.execute_script(FORM_FAULTS)]
        assert wide == []
        assert broken == []
        # the skip link is the first thing the keyboard reaches, and it leads to the content
        driver.get((site / "errata.html").as_uri())
        first = driver.execute_script("return document.querySelector('a[href]')")
        assert first.get_attribute("class") == "skip" and first.get_attribute("href").endswith("#main")
    finally:
        driver.quit()


@pytest.mark.skipif(
    shutil.which("chromium") is None or shutil.which("chromedriver") is None,
    reason="Chromium and chromedriver are not installed",
)
def test_search_finds_what_readers_paste(site: Path) -> None:
    """What a reader pastes (issue 30): an error line as a codec prints it, whole or
    just its message, finds its message first, then the category, erratum and chunk
    it names; a category name; a PREF line; a record count and ckSize; a tag value as
    four bytes (ATTR_Fog is ATTR_EnviroTagBase 0x00083000 + 31, the spec's line 303);
    a value no tag has finds its base; American spellings find British words. No
    match says so; a long list scrolls within the screen and says how many more; "/"
    goes to the box; all.html searches too (on a phone's screen here)."""
    import ob3d
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys

    body = b"OB3D" + b"VERT" + struct.pack(">I", 16) + struct.pack(">III", 1, 1, 0x000B0003) + bytes(4)
    with pytest.raises(ob3d.Ob3dError) as bad:
        ob3d.decode(b"FORM" + struct.pack(">I", len(body)) + body)
    line = str(bad.value)
    assert line.startswith("unknown-tag at offset 28: ")
    driver = _browser()
    try:
        for page, width in (("index.html", 1280), ("all.html", 390)):
            driver.set_window_size(width, 844)
            driver.get((site / page).as_uri())
            box = driver.find_element(By.ID, "q")

            def results(query: str, box: Any = box) -> list[tuple[str, str]]:
                box.clear()
                box.send_keys(query)
                found = driver.find_elements(By.CSS_SELECTOR, "#results a")
                return [(a.text, urlparse(a.get_attribute("href")).path.rsplit("/", 1)[-1]
                         + "#" + urlparse(a.get_attribute("href")).fragment) for a in found]  # fmt: skip

            whole = results(line)
            assert whole[0][1] == "messages.html#message-tag-unknown", whole
            assert [h for _, h in whole[1:4]] == ["messages.html#category-unknown-tag", "errata.html#R17",
                                                  "chunk-VERT.html#"], whole  # fmt: skip
            message = line.split(": ", 1)[1].split(" (R17)")[0]
            assert results(message)[0][1] == "messages.html#message-tag-unknown"
            assert results("unknown-tag")[0][1] == "messages.html#category-unknown-tag"
            pref = results("COORFLOAT=IEEEDOUBLE")
            assert pref[0][1] == "pref.html#COORFLOAT" and "floats.html#variant-IEEEDOUBLE" in [h for _, h in pref]
            assert results("NumVERTs")[0][1] == "chunk-VERT.html#"
            assert results("ckSize")[0][1] == "container.html#container"
            assert results("00 08 30 1F")[0][0] == "ATTR_Fog 0x0008301F"
            assert results("0x0008301f")[0][0] == "ATTR_Fog 0x0008301F"
            assert results("00 08 7F 00")[0][0] == "ATTR_EnviroTagBase 0x00083000"
            snippet = driver.find_element(By.CSS_SELECTOR, "#results .snippet").text
            assert "No tag has the value 0x00087f00" in snippet and "+ 0x4f00" in snippet, snippet
            assert "ATTR_ColourSize 0x00080000" in [n for n, _ in results("color")]
            assert results("xyzzy") == []
            assert driver.find_element(By.CSS_SELECTOR, "#results li.none").text == "No matches for \u201cxyzzy\u201d"
            results("the")  # a word in nearly everything
            more = driver.find_element(By.CSS_SELECTOR, "#results li.more").text
            assert re.fullmatch(r"\d+ more: add a word to narrow the search", more), more
            panel = driver.execute_script(
                "const r = document.getElementById('results'); return [r.scrollHeight > r.clientHeight, "
                "r.getBoundingClientRect().bottom <= window.innerHeight, getComputedStyle(r).overflowY]"
            )
            assert panel == [True, True, "auto"], panel
            box.send_keys(Keys.ESCAPE)
            driver.find_element(By.TAG_NAME, "h1").click()
            driver.switch_to.active_element.send_keys("/")
            assert driver.switch_to.active_element.get_attribute("id") == "q"
            assert box.get_attribute("value") == ""
    finally:
        driver.quit()


def test_the_prose_is_rendered_and_every_tag_page_shows_its_source_line(site: Path, schema: Schema) -> None:
    """No raw Markdown backticks on any page (regression: 64 on errata.html and
    others), no sentences run together ("(R13).Sets"), each tag page shows the
    source's declaration line, and the single-page edition's links all resolve."""
    for page in site.glob("*.html"):
        text = re.sub(r"<pre.*?</pre>|<code>.*?</code>", "", page.read_text(encoding="utf-8"), flags=re.DOTALL)
        assert "`" not in text, page.name
        assert not re.search(r"\(R\d+\)\.[A-Z]", text), page.name
    for t in schema.tags:
        page = (site / f"tag-{t.name}.html").read_text(encoding="utf-8")
        assert f'<pre class="source-line" tabindex="0">{markupsafe.escape(t.source or "")}</pre>' in page, t.name
    one = (site / "all.html").read_text(encoding="utf-8")
    ids = set(re.findall(r'id="([^"]+)"', one))
    assert [h for h in re.findall(r'href="#([^"]+)"', one) if h not in ids] == []
    assert len(ids) == len(re.findall(r'id="([^"]+)"', one))  # no id twice
    assert json.loads((site / "schema.json").read_text(encoding="utf-8"))["info"]["version"] == schema.info.version


def test_a_field_with_a_unit_says_so_and_links_its_pref_variable(site: Path, schema: Schema) -> None:
    with_units = [(t, f) for t in schema.tags for f in t.fields if f.unit]
    assert len(with_units) > 20
    for t, f in with_units:
        page = (site / f"tag-{t.name}.html").read_text()
        row = page.split(f'id="field-{f.name}"', 1)[1].split("</tr>", 1)[0]
        assert f'In <a href="pref.html#{f.unit}"><code>{f.unit}</code></a>.' in row, (t.name, f.name)


def test_the_reference_publishes_the_message_catalog(site: Path, schema: Schema) -> None:
    """Third-party readers match these words: every message of the catalog is
    on messages.html with the schema's constants filled in, under its category."""
    from ob3dgen.catalog import catalog

    page = parse(site / "messages.html")
    text = html.unescape((site / "messages.html").read_text())
    for m in catalog.messages():
        assert f"message-{m.id}" in page.ids, m.id
        assert f"<code>{m.filled(schema)}</code>" in text, m.id
    for p in catalog.phrases():
        assert f"phrase-{p.id}" in page.ids and f"<code>{p.text}</code>" in text, p.id
    for e in schema.errors:
        assert f"category-{e.name}" in page.ids
    assert "a second PREF chunk (R4)" in text  # {PREF_CHUNK} filled from the schema, not the catalog's text
    assert 'href="messages.html"' in (site / "index.html").read_text()


def test_the_json_key_tables_are_the_schemas(schema: Schema) -> None:
    """docs/ob3d-json.md lists every chunk's and tag's keys; they are made from
    the schema, so a revision that forgets `ob3d generate` (which rewrites them) fails here."""
    from ob3dgen.site.jsonkeys import BEGIN, END, tables

    text = (REPO / "docs" / "ob3d-json.md").read_text()
    assert BEGIN + text.split(BEGIN, 1)[1].split(END, 1)[0] + END == tables(schema)
    for t in schema.tags:
        assert f"| {t.name} |" in text


def test_the_prose_names_the_schemas_version_and_follows_a_new_one(schema: Schema) -> None:
    """README.md and docs/ said 1.36 (libob3d.so.1.36, `ob3d-c 1.36.0 (schema OB3D 1.36)`)
    when the schema was 1.37: ob3d generate now writes each mention, and every rule still
    finds the prose it was made for. A schema of another version leaves none of this one's."""
    import dataclasses

    from ob3dgen.site.docversions import FACTS, RULES, mentions, prose, stamped

    texts = {p.name: p.read_text() for p in prose(REPO)}
    for pattern, _ in (*RULES, *FACTS):
        assert any(pattern.search(t) for t in texts.values()), f"no prose matches {pattern.pattern}"
    for name, text in texts.items():
        assert stamped(text, schema) == text, f"{name} names another version than {schema.info.version}"
    info = dataclasses.replace(schema.info, version="7.77", revision=7, errata_level=77, name="XYZ")
    later = dataclasses.replace(schema, info=info)
    for name, text in texts.items():
        if not mentions(text):
            continue
        moved = stamped(text, later)
        versions = sum(len(pattern.findall(text)) for pattern, _ in RULES)
        assert mentions(moved) == mentions(text) and moved.count("7.77") >= versions, name
        assert schema.info.version not in moved, f"{name} names {schema.info.version} where no rule looks"


def _figures(page: str) -> list[list[tuple[str, int, str, int]]]:
    """Each layout figure's parts as (offset label, bytes, name, px drawn over all its rows)."""
    out = []
    for fig in re.findall(r'<figure class="layout">(.*?)</figure>', page, re.DOTALL):
        parts = []
        for chunk in fig.split('<g class="part" ')[1:]:
            m = re.match(r'data-name="([^"]*)" data-bytes="(\d+)" data-at="([^"]*)">', chunk)
            assert m, chunk[:80]
            drawn = sum(int(w) for w in re.findall(r'<rect width="(\d+)"', chunk))
            parts.append((m[3], int(m[2]), html.unescape(m[1]), drawn))
        out.append(parts)
    return out


def test_byte_diagrams_are_to_scale_with_offsets_headers_and_a_variant_each(site: Path) -> None:
    """HIER_Axes (COORFLOAT axes[9], a 3 × 3 matrix): the tag value at 0 (4 bytes), the axes at 4:
    36 bytes as IEEESINGLE, 72 as IEEEDOUBLE, 108 as IEEEEXTENDED (the spec's sizes,
    R6/R7), each drawn PX px a byte over its rows. VERT: ID, ckSize and the record
    count at 0, 4, 8, then the record's numtags at 12."""
    px = Site.PX
    axes = _figures((site / "tag-HIER_Axes.html").read_text(encoding="utf-8"))
    assert [f[0] for f in axes] == [("0", 4, "tag value", 4 * px)] * 4
    assert [f[1] for f in axes[:3]] == [("4", n, "axes[9]", n * px) for n in (36, 72, 108)]
    vert = _figures((site / "chunk-VERT.html").read_text(encoding="utf-8"))[0]
    assert [(at, n, name) for at, n, name, _ in vert[:4]] == [
        ("0", 4, "ID"), ("4", 4, "ckSize"), ("8", 4, "NumVERTs"), ("12", 4, "numtags")]  # fmt: skip
    assert vert[-1][2] == "pad"
    assert all(drawn == n * px for figure in [*axes, vert] for _, n, _, drawn in figure)


def test_a_wide_diagram_wraps_into_rows_and_names_what_it_cannot_label_in_a_key(site: Path) -> None:
    """HIER_Axes as IEEEEXTENDED is 4 + 108 bytes: in rows of 16 bytes that is 7 rows
    (112 / 16), the axes starting in the first row after the tag value and going on
    in six more. A 1-byte pad is 24 px, too narrow for "pad", "UBYTE" and "0 or 1 B":
    it is numbered and the key under the figure names it."""
    page = (site / "tag-HIER_Axes.html").read_text(encoding="utf-8")
    figures = re.findall(r'<figure class="layout">(.*?)</figure>', page, re.DOTALL)
    extended = next(f for f in figures if "floats as IEEEEXTENDED" in f)
    rows = sorted({int(y) for y in re.findall(r'<g transform="translate\(\d+,(\d+)\)">', extended)})
    assert len(rows) == 7 and rows == [rows[0] + i * Site.PITCH for i in range(7)]
    widths = [int(w) for w in re.findall(r'viewBox="0 0 (\d+) (\d+)"', extended)[0]]
    assert widths[0] <= 16 * Site.PX + 2
    vert = (site / "chunk-VERT.html").read_text(encoding="utf-8")
    keys = re.findall(r'<li value="(\d+)"><code>([^<]*)</code>([^<]*)</li>', vert)
    assert ("pad", " UBYTE, 0 or 1 B") in [(name, rest) for _, name, rest in keys]
    assert "…" not in "".join(re.findall(r"<svg.*?</svg>", vert + page, re.DOTALL))


AXE = REPO / "build" / "node" / "node_modules" / "axe-core" / "axe.min.js"


@pytest.mark.skipif(
    shutil.which("chromium") is None or shutil.which("chromedriver") is None or not AXE.exists(),
    reason="needs Chromium, chromedriver and axe-core (scripts/setup.sh puts it in build/node)",
)
def test_axe_finds_no_serious_or_critical_violation_on_any_page_kind(site: Path) -> None:
    """axe-core on every kind of page, on a desktop and a phone screen (regressions: a
    scrollable diagram or example no keyboard could reach; the single-page edition's
    variant switches lost their labels when their ids were prefixed)."""
    script = AXE.read_text(encoding="utf-8")
    driver = _browser()
    driver.set_script_timeout(120)
    found = []
    try:
        for width in (1280, 390):
            driver.set_window_size(width, 900)
            for page in PAGE_KINDS:
                driver.get((site / page).as_uri())
                driver.execute_script(script)
                violations = driver.execute_async_script(
                    "const done = arguments[0]; axe.run(document).then(r => done(r.violations.map("
                    "v => [v.id, v.impact, v.nodes.slice(0, 3).map(n => n.target.join(' '))])));"
                )
                found += [(width, page, *v) for v in violations if v[1] in ("serious", "critical")]
    finally:
        driver.quit()
    assert found == []


def test_the_source_text_page_links_each_declaration_to_its_tag_and_errata(site: Path, schema: Schema) -> None:
    """The source text, line by line, where it is beside the checkout: PRIM_SurfBasis's
    line (printed at offset 5) links its tag page and R16, which amends it; the
    attribution is on the overview; the RenderMan pointer is on the PRIM_Ri* pages."""
    index = (site / "index.html").read_text(encoding="utf-8")
    assert "Copyright (c) Hyperion Entertainment and contributors." in index
    assert "RenderMan Companion by Steve Upstill" in (site / "tag-PRIM_RiSphere.html").read_text(encoding="utf-8")
    page = (site / "source.html").read_text(encoding="utf-8")
    if source_text(schema) is None:
        assert "was not beside the checkout" in page
        return
    line = re.search(r'<li id="L\d+"><code>PRIM_SurfBasis 5 [^<]*</code>(.*?)</li>', page)
    assert line is not None
    assert 'href="tag-PRIM_SurfBasis.html"' in line.group(1) and 'href="errata.html#R16"' in line.group(1)
    assert page.count('<li id="L') == len(source_text(schema).splitlines())  # type: ignore[union-attr]


def _meaning(page: str, field: str) -> list[str]:
    """The paragraphs of a field's meaning cell, as text."""
    row = re.search(rf'<tr id="field-{field}">(.*?)</tr>', page, re.DOTALL)
    assert row is not None, field
    cell = re.findall(r"<td>(.*?)</td>", row.group(1), re.DOTALL)[-1]
    paragraphs = re.findall(r"<p[^>]*>(.*?)</p>", cell, re.DOTALL)
    return [" ".join(html.unescape(re.sub(r"<[^>]+>", "", p)).split()) for p in paragraphs]


def test_the_wording_is_exact_one_meaning_a_paragraph(site: Path, schema: Schema) -> None:
    """A tag's size is exact where it is fixed (PRIM_SurfBasis: the tag value and a
    UWORD and a UWORD, 8 bytes, as the issue found it) and given for each float
    variant where floats vary it (HIER_Axes, nine COORFLOATs: 4 + 9 × 4, 8, 12 bytes,
    and at least 4 + 9 × 2 as CHARSTRING, whose length is a UWORD, R8); a meaning
    cell gives the spec's words, then each rule of ours on a line of its own (they
    were glued: "number of lines in Prefs Line count of Prefs"); TRGB's NumColours
    counts colours, ToRGB holds three factors each (FLOAT ToRGB[NumColours][3]);
    the errata are listed by their ids alone, not numbered beside them."""

    def size(tag: str) -> str:
        page = (site / f"tag-{tag}.html").read_text(encoding="utf-8")
        m = re.search(r"<dt>Bytes</dt><dd>(.*?)</dd>", page)
        assert m is not None
        return re.sub(r"<[^>]+>", "", m.group(1))

    assert size("PRIM_SurfBasis").endswith("; exactly 8 bytes in all")
    axes = f"in all: {4 + 36} bytes with floats as IEEESINGLE (the default); {4 + 72} as IEEEDOUBLE; "
    assert size("HIER_Axes").endswith(axes + f"{4 + 108} as IEEEEXTENDED; at least {4 + 18} as CHARSTRING")
    pref = (site / "chunk-PREF.html").read_text(encoding="utf-8")
    rule = "Written from the data (R12): the number of lines of Prefs."
    assert _meaning(pref, "preflines") == ["number of lines in Prefs", rule, "Errata: R12"]
    assert 'href="pref.html"' in pref and 'href="floats.html"' in pref
    trgb = (site / "chunk-TRGB.html").read_text(encoding="utf-8")
    assert _meaning(trgb, "NumColours")[1] == "Written from the data (R13): ToRGB holds 3 × this many elements."
    errata = (site / "errata.html").read_text(encoding="utf-8")
    toc = re.search(r'<nav aria-label="Errata" class="toc">(.*?)</nav>', errata, re.DOTALL)
    assert toc is not None and "<ol" not in toc.group(1)
    assert len(re.findall(r"<li><a href=\"#(R\d+[a-z]?)\">\1\. ", toc.group(1))) == len(schema.errata)


def test_each_erratum_says_where_it_stands_in_the_source(site: Path, schema: Schema) -> None:
    """Every erratum is linked at a line of the source text, or its entry says why it
    is at none. R7 quotes "IEEEEXTENDED (96 bit)", which the source prints on the
    COORFLOAT line of its PREF table; R2 ("The structs show no alignment rule") fills
    a gap and stands at no line; R27 starts from R25."""
    text = source_text(schema)
    if text is None:
        pytest.skip("the source text (../shared/spec) is not beside the checkout")
    lines = text.splitlines()
    errata = (site / "errata.html").read_text(encoding="utf-8")
    source = (site / "source.html").read_text(encoding="utf-8")
    at_lines = set(re.findall(r'class="erratum" href="errata.html#(R\d+[a-z]?)"', source))
    for e in schema.errata:
        entry = re.search(rf'<section id="{e.id}" class="erratum-entry">(.*?)</section>', errata, re.DOTALL)
        assert entry is not None, e.id
        where = re.search(r"<dt>In the source</dt><dd>(.*?)</dd>", entry.group(1))
        assert where is not None, e.id
        linked = [int(n) for n in re.findall(r'href="source.html#L(\d+)"', where.group(1))]
        if e.id in at_lines:
            assert linked, e.id
        else:
            assert not linked and where.group(1).startswith("at no line: it "), (e.id, where.group(1))
    r7 = re.search(r'<section id="R7".*?<dt>In the source</dt><dd>(.*?)</dd>', errata, re.DOTALL)
    assert r7 is not None
    assert any("IEEEEXTENDED (96 bit)" in lines[int(n) - 1] for n in re.findall(r"#L(\d+)", r7.group(1)))
    assert "R2" not in at_lines and "R7" in at_lines
    assert 'it refines <a href="#R25">R25</a>' in errata.split('<section id="R27"')[1].split("</section>")[0]


def test_enum_member_names_the_source_never_gives_are_marked_ours(site: Path, schema: Schema) -> None:
    """The source prints HIER_LampType's members as '0 - directional light source 1 -
    point source ...' (no names) and HIER_Type's as HT_EMPTY, HT_PATH, ... (names): the
    first are marked as our names, on the enums page and on the tag page, the second
    are not."""
    enums = (site / "enums.html").read_text(encoding="utf-8")
    mark = '<span class="badge ours">our name</span>'
    assert f"<code>DIRECTIONAL</code> {mark}</th>" in enums
    assert "<code>HT_EMPTY</code></th>" in enums
    lamp = (site / "tag-HIER_LampType.html").read_text(encoding="utf-8")
    assert f"<code>POINT</code> {mark}" in lamp and "the names are ours" in lamp
    marked = {e.name for e in schema.enums if e.names == "ours"}
    assert marked == {"HIER_LampType", "PRIM_PolySmoothing", "SBAS_BasisNumber"}
    assert enums.count(mark) == sum(len(e.values) + 1 for e in schema.enums if e.names == "ours")  # and its note


def test_sections_are_numbered_with_permalinks_and_all_html_has_contents(site: Path) -> None:
    """Every section heading of every page (the inspector aside) carries its number
    and a permalink to its own id on that page; all.html opens with a table of
    contents that links each page it holds, by its title."""
    for path in sorted(site.glob("*.html")):
        if path.name in ("inspect.html", "all.html"):
            continue
        page = path.read_text(encoding="utf-8")
        ids = set(re.findall(r' id="([^"]+)"', page))
        h2 = re.findall(r'<h2[^>]*><span class="secno">(\d+)</span> .*? <a class="permalink" href="#([^"]+)"', page)
        assert [n for n, _ in h2] == [str(k) for k in range(1, len(h2) + 1)], path.name
        assert all(anchor in ids for _, anchor in h2), path.name
        assert page.count("<h2") == len(h2), path.name
    axes = (site / "tag-HIER_Axes.html").read_text(encoding="utf-8")
    assert '<h2><span class="secno">2</span> Fields <a class="permalink" href="#fields"' in axes
    everything = (site / "all.html").read_text(encoding="utf-8")
    contents = re.search(r'<nav class="toc contents"[^>]*>(.*?)</nav>', everything, re.DOTALL)
    assert contents is not None
    listed = re.findall(r'<li><a href="#([^"]+)">', contents.group(1))
    assert listed == re.findall(r'<section id="([^"]+)" class="page">', everything)
    assert "tag-HIER_Axes" in listed and len(listed) == len(list(site.glob("*.html"))) - 2


@pytest.mark.skipif(
    shutil.which("chromium") is None or shutil.which("chromedriver") is None,
    reason="Chromium and chromedriver are not installed",
)
def test_print_numbers_its_pages_and_keeps_all_html_within_reason(site: Path) -> None:
    """On paper: A4 pages numbered 'n / N' (the browser keeps the @page rule's margin
    box), diagrams within the page; all.html printed 173 pages before it had a table
    of contents, and must stay below 250 with one; a tag page is a few pages."""
    driver = _browser()
    try:
        counts = {}
        for page in ("tag-HIER_Axes.html", "all.html"):
            driver.get((site / page).as_uri())
            pdf = driver.execute_cdp_cmd("Page.printToPDF", {"preferCSSPageSize": True})
            counts[page] = len(re.findall(rb"/Type\s*/Page[^s]", base64.b64decode(pdf["data"])))
        # a file:// sheet's rules are closed to scripts: the same text, parsed by the browser here
        margin = driver.execute_script(
            "const s = document.createElement('style'); s.textContent = arguments[0]; document.head.appendChild(s);"
            "for (const r of s.sheet.cssRules) { const inner = r.cssRules ? [...r.cssRules] : [];"
            " for (const p of [r, ...inner]) if (p instanceof CSSPageRule) return p.cssText; } return null;",
            (site / "style.css").read_text(encoding="utf-8"),
        )
    finally:
        driver.quit()
    assert margin is not None and "@bottom-center" in margin and "counter(page)" in margin, margin
    assert 1 <= counts["tag-HIER_Axes.html"] <= 4, counts
    assert counts["all.html"] < 250, counts


@pytest.mark.skipif(
    shutil.which("chromium") is None or shutil.which("chromedriver") is None,
    reason="Chromium and chromedriver are not installed",
)
def test_a_sidebar_of_chunks_and_tags_beside_the_text_on_a_wide_screen(site: Path, schema: Schema) -> None:
    """At 1280 px every page has a sidebar listing each chunk with the tags its list
    names; on a tag's page its chunks are open and its own entry is marked and
    scrolled into the sidebar's view. A phone's column has no room: no sidebar."""
    html_page = (site / "tag-HIER_Axes.html").read_text(encoding="utf-8")
    bar = re.search(r'<nav class="sidebar"[^>]*>(.*?)</nav>', html_page, re.DOTALL)
    assert bar is not None
    for c in schema.chunks:
        assert f'<a href="chunk-{c.name}.html">{c.name} chunk</a>' in bar.group(1), c.name
        assert all(f'href="tag-{t}.html"' in bar.group(1) for t in c.tags), c.name
    assert '<a href="tag-HIER_Axes.html" aria-current="page">HIER_Axes</a>' in bar.group(1)
    driver = _browser()
    try:
        driver.set_window_size(1280, 900)
        driver.get((site / "tag-HIER_Axes.html").as_uri())
        seen = driver.execute_script(
            "const bar = document.querySelector('.sidebar'), here = bar.querySelector('[aria-current=page]');"
            "const b = bar.getBoundingClientRect(), h = here.getBoundingClientRect();"
            "return [getComputedStyle(bar).display, here.closest('details').open,"
            " h.top >= b.top && h.bottom <= b.bottom,"
            " b.right <= document.querySelector('main').getBoundingClientRect().left + 1]"
        )
        assert seen == ["block", True, True, True], seen
        driver.set_window_size(390, 844)
        driver.get((site / "tag-HIER_Axes.html").as_uri())
        assert driver.execute_script("return getComputedStyle(document.querySelector('.sidebar')).display") == "none"
    finally:
        driver.quit()


def test_the_writing_a_reader_page_walks_a_decode_each_step_linked_to_its_rule(site: Path, schema: Schema) -> None:
    """reader.html goes header, chunks, PREF, records, tags, fields, findings, and
    checking, in that order; the steps cite their rules (the pad byte R1, PREF first
    R4, an unknown tag ends the decode R17, context sizes R18) and the chunk list
    gives each chunk's layout as the source's structs do (VERT: 'ULONG NumVERTs')."""
    page = (site / "reader.html").read_text(encoding="utf-8")
    sections = re.findall(r'<section id="([^"]+)">', page)
    assert sections == ["header", "chunks", "pref", "layouts", "tags", "fields", "after", "check"]

    def section(name: str) -> str:
        return page.split(f'<section id="{name}">')[1].split("</section>")[0]

    assert 'href="errata.html#R1"' in section("chunks") and 'href="errata.html#R4"' in section("chunks")
    assert 'href="errata.html#R17"' in section("tags") and "messages.html#category-unknown-tag" in section("tags")
    assert 'href="errata.html#R18"' in section("fields")
    assert '<a href="chunk-VERT.html">VERT</a>: a ULONG <code>NumVERTs</code>, then that many records' in page
    assert all(f'href="chunk-{c.name}.html"' in section("layouts") for c in schema.chunks)
    assert "ob3d conformance --testee" in section("check")
    assert 'href="reader.html"' in (site / "index.html").read_text(encoding="utf-8")
