"""The built book, opened page by page in Debian's Chromium through Playwright.

`make test` builds the book (`make book`) before pytest runs; these tests read
book/_build/html and fail if it is missing. The HTML is served over a local
http.server (require.js cannot load modules from file:// URLs). Requests that
would leave the machine are aborted, so the pages are checked as an offline
reader sees them.

For every page: no failed request to a local file, every image loaded, all math
typeset by MathJax (no raw TeX delimiters left), no uncaught JavaScript error, every widget snapshot rendered,
no "Traceback", "Error" or "Warning" in any cell
output, every internal link (and its #anchor) resolves; at 1280 px no table, code
cell or image is wider than its box (book/_static/cdpr.css).
"""

from __future__ import annotations

import functools
import http.server
import json
import re
import threading
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest
from browser_support import CHROMIUM, CHROMIUM_ARGS, INSTALL_LINE
from playwright.sync_api import TimeoutError as PlaywrightTimeout
from playwright.sync_api import sync_playwright

from conftest import ROOT, timeout_ms

pytestmark = [pytest.mark.browser, pytest.mark.timeout(300)]

HTML = ROOT / "book" / "_build" / "html"
WIDGET_PAGE = "notebooks/04_parametric_design.html"  # §3.1 displays the sizing explorer
#: Waits (timeouts, scaled by CDPR_TEST_TIMEOUT_SCALE): a page load, MathJax typesetting, widget snapshots.
PAGE_TIMEOUT_MS, MATHJAX_TIMEOUT_MS, WIDGETS_TIMEOUT_MS = timeout_ms(60_000), timeout_ms(20_000), timeout_ms(30_000)
SKIP_DIRS = {"_static", "_sources", "_images", "jupyter_execute"}
OUTPUT_WORDS = re.compile(r"Traceback|Error|Warning")
RAW_MATH = re.compile(r"\$\$|\\\[|\\\(|\\begin\{")
RAW_TABLE = re.compile(r"\|\s*:?(-{3,}|[—–]+-?):?\s*\|")  # commonmark may turn --- into a dash
_VIEW = 'script[type="application/vnd.jupyter.widget-view+json"]'

# Text nodes outside code/scripts/typeset math, to look for TeX that MathJax left alone.
_JS_RAW_TEXT = """() => {
  const skip = 'pre, code, script, style, textarea, mjx-container, .highlight';
  const out = [];
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    if (!n.parentElement.closest(skip)) out.push(n.textContent);
  }
  return out.join(' ');
}"""

_JS_FACTS = """() => ({
  images: Array.from(document.images).filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src),
  math: document.querySelectorAll('.math').length,
  untypeset: Array.from(document.querySelectorAll('.math')).filter(m => !m.querySelector('mjx-container'))
                  .map(m => m.textContent.slice(0, 80)),
  views: document.querySelectorAll(VIEW).length,
  mathjax_errors: Array.from(document.querySelectorAll('mjx-merror'))
                       .map(e => e.getAttribute('data-mjx-error') || e.textContent),
  outputs: Array.from(document.querySelectorAll('.cell_output')).map(o => o.innerText),
  links: Array.from(document.querySelectorAll('a[href]')).map(a => a.href),
  ids: Array.from(document.querySelectorAll('[id], a[name]')).map(e => e.id || e.getAttribute('name')),
})""".replace("VIEW", json.dumps(_VIEW))

# Every widget-view script must have been replaced by a visible rendered widget just before it.
_JS_WIDGETS = """() => Array.from(document.querySelectorAll(VIEW)).every(s => {
  const area = s.previousElementSibling;
  if (!area || !area.classList.contains('widget-subarea')) return false;
  const w = area.querySelector('.jupyter-widgets');
  return !!w && w.getBoundingClientRect().height > 0;
})""".replace("VIEW", json.dumps(_VIEW))


# At the book's 1280 px, every shown table, code block and image that is wider than the box that scrolls it
# (scrollWidth > clientWidth of its nearest overflow container, itself included) or than the article's column.
# Collapsed content (hide-input toggles) has no box and is not measured.
VIEWPORT = {"width": 1280, "height": 900}
_JS_TOO_WIDE = """() => {
  const art = document.querySelector('article.bd-article');
  if (!art) return [];
  const a = art.getBoundingClientRect(), pad = getComputedStyle(art);
  const left = a.left + parseFloat(pad.paddingLeft), right = a.right - parseFloat(pad.paddingRight);
  const scroller = e => {
    for (let n = e; n && n !== art; n = n.parentElement)
      if (/auto|scroll|hidden/.test(getComputedStyle(n).overflowX)) return n;
    return null;
  };
  const name = e => e.tagName.toLowerCase() + (e.id ? '#' + e.id : '') +
    ' "' + (e.innerText || e.getAttribute('alt') || e.getAttribute('src') || '').trim().slice(0, 50) + '"';
  const out = [];
  art.querySelectorAll('table, div.cell pre, div.highlight pre, img').forEach(e => {
    const r = e.getBoundingClientRect();
    if (r.width === 0) return;
    const box = scroller(e);
    if (box && box.scrollWidth > box.clientWidth + 1)
      out.push(`${name(e)}: ${box.scrollWidth} px in a ${box.clientWidth} px scroll box`);
    else if (r.left < left - 1 || r.right > right + 1)
      out.push(`${name(e)}: ${Math.round(r.width)} px, out of the ${Math.round(right - left)} px column`);
  });
  return out;
}"""


@dataclass
class Page:
    """What one page looked like in the browser."""

    path: str
    failed: list[str] = field(default_factory=list)
    external: list[str] = field(default_factory=list)
    js_errors: list[str] = field(default_factory=list)
    facts: dict = field(default_factory=dict)
    raw_text: str = ""
    mathjax_loaded: bool = True
    widgets_rendered: bool = True
    too_wide: list[str] = field(default_factory=list)


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def _pages() -> list[str]:
    return sorted(p.relative_to(HTML).as_posix() for p in HTML.rglob("*.html")
                  if not SKIP_DIRS & set(p.relative_to(HTML).parts[:-1]))


def _visit(browser, base: str, path: str) -> Page:
    page = Page(path)
    tab = browser.new_page(viewport=VIEWPORT)
    tab.set_default_timeout(PAGE_TIMEOUT_MS)

    def route(r):
        if r.request.url.startswith(base):
            r.continue_()
        else:
            page.external.append(f"{r.request.resource_type} {r.request.url}")
            r.abort()

    tab.route("**/*", route)
    tab.on("pageerror", lambda e: page.js_errors.append(str(e)))
    tab.on("requestfailed", lambda r: r.url.startswith(base) and page.failed.append(f"{r.url} ({r.failure})"))
    tab.on("response", lambda r: r.url.startswith(base) and r.status >= 400 and page.failed.append(
        f"{r.url} (HTTP {r.status})"))
    tab.goto(base + path, wait_until="load")
    tab.wait_for_load_state("networkidle")
    if tab.evaluate("() => document.querySelector('.math') !== null"):
        try:
            tab.wait_for_function("() => window.MathJax && MathJax.startup && MathJax.startup.promise",
                                  timeout=MATHJAX_TIMEOUT_MS)
            tab.evaluate("() => MathJax.startup.promise")
        except PlaywrightTimeout:
            page.mathjax_loaded = False
    if tab.evaluate(f"() => document.querySelector({json.dumps(_VIEW)}) !== null"):
        try:
            tab.wait_for_function(_JS_WIDGETS, timeout=WIDGETS_TIMEOUT_MS)
        except PlaywrightTimeout:
            page.widgets_rendered = False
    page.facts = tab.evaluate(_JS_FACTS)
    page.raw_text = tab.evaluate(_JS_RAW_TEXT)
    page.too_wide = tab.evaluate(_JS_TOO_WIDE)
    tab.close()
    return page


@pytest.fixture(scope="module")
def site() -> dict[str, Page]:
    """Every page of the built book, visited once in Chromium."""
    if not (HTML / "index.html").is_file():
        pytest.fail(f"the book is not built: {HTML / 'index.html'} is missing; run `make book` (make test does)")
    if not Path(CHROMIUM).is_file():
        pytest.fail(f"{CHROMIUM} is missing: {INSTALL_LINE} (.ci/run does)")
    handler = functools.partial(_QuietHandler, directory=str(HTML))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    base = f"http://127.0.0.1:{server.server_address[1]}/"
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
            try:
                return {path: _visit(browser, base, path) for path in _pages()}
            finally:
                browser.close()
    finally:
        server.shutdown()
        server.server_close()


def _local_target(url: str) -> tuple[str, str] | None:
    """(path relative to the HTML root, fragment) for a link into the served book, else None."""
    parts = urlsplit(url)
    if parts.scheme != "http" or parts.hostname != "127.0.0.1":
        return None
    path = unquote(parts.path).lstrip("/")
    if path == "" or path.endswith("/"):
        path += "index.html"
    return path, unquote(parts.fragment)


def test_every_page_of_the_toc_was_visited(site):
    expected = {"book/intro.html", "book/bibliography.html", WIDGET_PAGE}
    expected |= {f"notebooks/{p.stem}.html" for p in (ROOT / "notebooks").glob("*.ipynb")}
    missing = sorted(expected - set(site))
    assert not missing, f"pages missing from the built book: {missing}"


def test_no_failed_requests_to_local_files(site):
    bad = {p.path: p.failed for p in site.values() if p.failed}
    assert not bad, f"failed requests: {bad}"


def test_no_javascript_errors(site):
    bad = {p.path: sorted(set(p.js_errors)) for p in site.values() if p.js_errors}
    assert not bad, f"uncaught JavaScript errors: {bad}"


def test_no_script_or_stylesheet_from_the_internet(site):
    bad = {p.path: p.external for p in site.values()
           if any(e.split()[0] in {"script", "stylesheet"} for e in p.external)}
    assert not bad, f"pages that need the internet: {bad}"


def test_no_script_src_points_to_a_cdn():
    pages = list(HTML.rglob("*.html"))
    assert pages, f"no HTML under {HTML}; run `make book`"
    bad = [p.relative_to(HTML).as_posix() for p in pages
           if re.search(r"<script[^>]*\ssrc=\"(https?:)?//", p.read_text(encoding="utf-8"))]
    assert not bad, f"<script src=\"http...\"> in {bad}"


def test_equations_are_numbered_like_the_paper():
    """The paper's eq. 1-14 carry their own numbers, each once; the book's extra equations are tagged apart."""
    numbered = []
    for page in sorted((HTML / "notebooks").glob("*.html")):
        numbered += [(int(n), int(label)) for n, label in re.findall(
            r'<span class="eqno">\((\d+)\)<a class="headerlink" href="#equation-eq-(\d+)"', page.read_text("utf-8"))]
    assert numbered, f"no numbered equations in {HTML / 'notebooks'}; run `make book`"
    assert [n for n, _ in numbered] == list(range(1, 15)), numbered
    assert all(n == label for n, label in numbered), numbered


def test_every_image_loaded(site):
    bad = {p.path: p.facts["images"] for p in site.values() if p.facts["images"]}
    assert not bad, f"images that did not load (naturalWidth 0): {bad}"


def test_math_is_typeset(site):
    assert any(p.facts["math"] for p in site.values()), "no page has math: is MathJax wired up?"
    no_mathjax = [p.path for p in site.values() if not p.mathjax_loaded]
    assert not no_mathjax, f"pages with math where MathJax did not start within 10 s: {no_mathjax}"
    untypeset = {p.path: p.facts["untypeset"] for p in site.values() if p.facts["untypeset"]}
    assert not untypeset, f"math elements MathJax did not typeset: {untypeset}"
    raw = {p.path: sorted(set(RAW_MATH.findall(p.raw_text))) for p in site.values() if RAW_MATH.search(p.raw_text)}
    assert not raw, f"raw TeX delimiters left in the rendered text: {raw}"


def test_math_typesets_without_mathjax_errors(site):
    bad = {p.path: p.facts["mathjax_errors"] for p in site.values() if p.facts["mathjax_errors"]}
    assert not bad, f"MathJax could not typeset: {bad}"


def test_widget_snapshots_render(site):
    """Any ipywidgets snapshot renders (the chapters' explorers are live blocks instead: test_book_sliders.py)."""
    bad = [p.path for p in site.values() if p.facts["views"] and not p.widgets_rendered]
    assert not bad, f"widget snapshots that did not render within 15 s: {bad}"


def test_no_traceback_error_or_warning_in_outputs(site):
    bad = {}
    for p in site.values():
        hits = [m.group(0) + ": " + out[max(0, m.start() - 60):m.end() + 60].replace("\n", " ")
                for out in p.facts["outputs"] for m in OUTPUT_WORDS.finditer(out)]
        if hits:
            bad[p.path] = hits
    assert not bad, f"cell outputs with Traceback/Error/Warning: {bad}"


def test_markdown_outputs_are_rendered(site):
    bad = {p.path: [out[:120] for out in p.facts["outputs"] if RAW_TABLE.search(out)]
           for p in site.values() if any(RAW_TABLE.search(out) for out in p.facts["outputs"])}
    assert not bad, f"markdown tables shown as raw text (|---|) in cell outputs: {bad}"


def test_every_internal_link_resolves(site):
    ids = {path: set(p.facts["ids"]) for path, p in site.items()}
    bad = []
    for p in site.values():
        for url in p.facts["links"]:
            target = _local_target(url)
            if target is None:
                continue
            path, fragment = target
            if not (HTML / path).is_file():
                bad.append(f"{p.path}: {url} (no file {path})")
            elif fragment and path in ids and fragment not in ids[path]:
                bad.append(f"{p.path}: {url} (no #{fragment} in {path})")
    assert not bad, "broken internal links:\n" + "\n".join(sorted(set(bad)))


def test_nothing_is_wider_than_its_box(site):
    """At 1280 px no page needs a sideways scroll: tables fit their column, code cells are formatted to its
    width (85 characters, book/_static/cdpr.css), images stay in their box."""
    bad = {p.path: p.too_wide for p in site.values() if p.too_wide}
    assert not bad, "wider than their box at 1280 px:\n" + "\n".join(
        f"{path}: {item}" for path, items in sorted(bad.items()) for item in items)


# ------------------------------------------------------------------ a phone and a desktop (390 and 1280 px)
PHONE, DESKTOP = {"width": 390, "height": 844}, {"width": 1280, "height": 800}
#: Longest a page may grow on a phone, as a multiple of its height at 1280 px.
PHONE_HEIGHT_RATIO = 3.0
#: The figures' axis and tick labels: matplotlib's 10 pt at the inline backend's 100 dpi, 13.9 px as drawn; on
#: screen at 1280 px they must stay at or above 9 px, hence a figure shown at no less than this share of its size.
FIGURE_TEXT_PX, MIN_TEXT_PX = 10 * 100 / 72, 9.0

# Per page: its height and width; each table cell narrower than its longest word (words split at spaces and at
# the break a browser may take after a hyphen, dash or slash); each image's drawn and shown width; the page's text.
_JS_READING = """() => {
  const ctx = document.createElement('canvas').getContext('2d');
  const narrow = [];
  document.querySelectorAll('article.bd-article table td, article.bd-article table th').forEach(td => {
    const r = td.getBoundingClientRect();
    if (r.width === 0) return;
    const cs = getComputedStyle(td);
    ctx.font = `${cs.fontStyle} ${cs.fontWeight} ${cs.fontSize} ${cs.fontFamily}`;
    const words = td.innerText.split(/\\s+|(?<=[-\u2010-\u2014/])/).filter(w => w);
    const widest = Math.max(0, ...words.map(w => ctx.measureText(w).width));
    const inner = r.width - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight);
    if (widest > inner + 1)
      narrow.push(`"${td.innerText.trim().slice(0, 40)}" ${inner.toFixed(0)} px < ${widest.toFixed(0)} px`);
  });
  const images = Array.from(document.querySelectorAll('article.bd-article div.cell_output img'))
    .filter(i => i.naturalWidth > 0 && i.getBoundingClientRect().width > 0)
    .map(i => [i.getAttribute('alt') || i.src.split('/').pop(), i.naturalWidth, i.getBoundingClientRect().width]);
  return {height: document.documentElement.scrollHeight, width: document.documentElement.scrollWidth,
          viewport: document.documentElement.clientWidth, narrow, images, text: document.body.innerText};
}"""


@pytest.fixture(scope="module")
def reading() -> dict[str, dict[str, dict]]:
    """Every chapter page and the introduction, read at 390 × 844 and at 1280 × 800 (see _JS_READING)."""
    if not (HTML / "index.html").is_file():
        pytest.fail(f"the book is not built: {HTML / 'index.html'} is missing; run `make book` (make test does)")
    handler = functools.partial(_QuietHandler, directory=str(HTML))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{server.server_address[1]}/"
    paths = [p for p in _pages() if p.startswith("notebooks/")] + ["book/intro.html"]
    out: dict[str, dict[str, dict]] = {"phone": {}, "desktop": {}}
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
            try:
                for name, viewport in (("phone", PHONE), ("desktop", DESKTOP)):
                    for path in paths:
                        tab = browser.new_page(viewport=viewport)
                        tab.set_default_timeout(PAGE_TIMEOUT_MS)
                        tab.route("**/*", lambda r: r.continue_() if r.request.url.startswith(base) else r.abort())
                        tab.goto(base + path, wait_until="load")
                        out[name][path] = tab.evaluate(_JS_READING)
                        tab.close()
            finally:
                browser.close()
    finally:
        server.shutdown()
        server.server_close()
    return out


@pytest.mark.parametrize("device", ["phone", "desktop"])
def test_no_table_cell_is_narrower_than_a_word(reading, device):
    """No word broken inside a table cell ("U/ni/t"): at 390 px a wide table scrolls sideways instead (its first
    column kept in view), at 1280 px it fits the column with whole words."""
    bad = {path: r["narrow"] for path, r in reading[device].items() if r["narrow"]}
    assert not bad, f"table cells narrower than their longest word at {device} width:\n" + "\n".join(
        f"{path}: {cell}" for path, cells in sorted(bad.items()) for cell in cells[:5])


def test_a_phone_page_is_no_wider_than_the_screen_nor_much_longer(reading):
    """At 390 px nothing widens the page (long inline code breaks) and no page is more than
    PHONE_HEIGHT_RATIO times as long as at 1280 px (the tables used to stack one letter a line: 91,695 px)."""
    wide = {path: r["width"] for path, r in reading["phone"].items() if r["width"] > r["viewport"]}
    assert not wide, f"pages wider than the 390 px screen: {wide}"
    long = {path: (r["height"], reading["desktop"][path]["height"]) for path, r in reading["phone"].items()
            if r["height"] > PHONE_HEIGHT_RATIO * reading["desktop"][path]["height"]}
    assert not long, f"pages more than {PHONE_HEIGHT_RATIO}× their 1280 px height on a phone (phone, desktop): {long}"


@pytest.mark.parametrize("device", ["phone", "desktop"])
def test_figure_text_is_at_least_9_px(reading, device):
    """Figures are drawn for the 1280 px column (multi-panel ones stacked), so that their 10 pt labels show
    ≥ 9 px; on a phone a figure keeps the width at which they do and scrolls sideways in its box
    (book/_static/cdpr-figures.js; without it they showed at 342 px, about 6.9 px text)."""
    small = {path: [f"{alt}: drawn {nat} px, shown {shown:.0f} px, text {FIGURE_TEXT_PX * shown / nat:.1f} px"
                    for alt, nat, shown in r["images"] if FIGURE_TEXT_PX * shown / nat < MIN_TEXT_PX]
             for path, r in reading[device].items()}
    small = {path: items for path, items in small.items() if items}
    assert not small, f"figures whose text shows under 9 px at the {device} width:\n" + "\n".join(
        f"{path}: {item}" for path, items in sorted(small.items()) for item in items)


@pytest.mark.parametrize("device", ["phone", "desktop"])
def test_no_nan_is_shown(reading, device):
    """No "nan" (a number that is not one) in any page's text."""
    bad = {path: re.findall(r".{0,40}\bnan\b.{0,40}", r["text"]) for path, r in reading[device].items()
           if re.search(r"\bnan\b", r["text"])}
    assert not bad, f"'nan' shown: {bad}"
