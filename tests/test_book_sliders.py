"""The chapters' live explorers in the built book, opened from file:// in Debian's Chromium (no server).

Each chapter's explorer block (``cdpr.explorers.static.book_view``) is moved to three values per knob (every
option of a choice); the numbers it shows must equal the package's, computed here by calling the package
directly; the figure must change; no console error; no request may leave the page's own files. `make test`
builds the book first; these tests fail if it is missing.
"""

from __future__ import annotations

import functools
import math
from pathlib import Path

import control as ct
import numpy as np
import pytest
from playwright.sync_api import sync_playwright

import cdpr
from conftest import ROOT

pytestmark = [pytest.mark.browser, pytest.mark.timeout(300)]

HTML = ROOT / "book" / "_build" / "html"
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--allow-file-access-from-files"]
PAGES = {"workspace": "notebooks/02_statics_workspace.html", "sizing": "notebooks/04_parametric_design.html",
         "identification": "notebooks/05_system_identification.html", "tuning": "notebooks/06_controllers.html",
         "moves": "notebooks/08_results.html"}
_WIDGET_VIEW = 'script[type="application/vnd.jupyter.widget-view+json"]'
_READY_MS = 30000
# pydata-sphinx-theme's notice on a first visit (no colour mode stored yet), not an error of the page.
_THEME_NOTICE = "Got invalid theme mode: . Resetting to auto."

# The block's state: knob values as shown, the numbers (span class → data-value), the figure, any error.
_JS_STATE = """root => ({
  knobs: Array.from(root.querySelectorAll('[data-knob]')).map(k => ({name: k.dataset.knob, tag: k.tagName,
                                                                     n: k.tagName === 'SELECT' ? k.options.length
                                                                        : Number(k.max) + 1})),
  shown: Array.from(root.querySelectorAll('output[data-knob-value]')).map(o => JSON.parse(o.dataset.value)),
  numbers: Object.fromEntries(Array.from(root.querySelectorAll('.cdpr-static-results span[data-value]'))
                              .map(s => [s.className, s.dataset.value])),
  error: (root.querySelector('.cdpr-static-results .cdpr-error') || {textContent: ''}).textContent,
  image: root.querySelector('img.cdpr-figure').getAttribute('src') || '',
  visible: root.querySelector('img.cdpr-figure').style.visibility !== 'hidden',
})"""

_JS_SET = """([root, name, index]) => {
  const input = root.querySelector(`[data-knob="${name}"]`);
  input.value = String(index);
  input.dispatchEvent(new Event(input.tagName === 'SELECT' ? 'change' : 'input', {bubbles: true}));
  input.dispatchEvent(new Event('input', {bubbles: true}));
}"""


# ------------------------------------------------------------- the package's numbers, called directly
def _sizing(payload: float, factor: float) -> dict:
    res = cdpr.size_actuators(cdpr.SizingInput(payload=payload, dimension_factor=factor), "constant")
    return {"torque": res.torque, "speed": res.speed, "power": res.power, "min-tension": res.min_tension}


def _workspace(factor: float) -> dict:
    rob, mass = cdpr.table1_robot(), cdpr.Robot.payload_mass()
    ws = cdpr.feasible_workspace(rob, mass, t_min=factor * mass * cdpr.model.GRAVITY, t_max=30.0, n=(160, 80))
    t_left, t_right = cdpr.cable_tensions(rob, rob.frame_width / 2, rob.frame_height / 2, mass)
    return {"area": ws.area, "t-left": float(t_left), "t-right": float(t_right)}


_FITS = {"first order": cdpr.identify_first_order,
         "first order with dead time": functools.partial(cdpr.identify_first_order, max_delay=0.5),
         "second order": cdpr.identification.identify_second_order}


def _identification(measurement: str, model: str) -> dict:
    s = cdpr.identification.read_step_file()
    m = _FITS[model](s.t, s.u, s.y, measurement=measurement)
    out = {"fit": m.fit_percent, "pole": m.pole}
    out.update({"dc-gain": m.dc_gain, "second-pole": m.second_pole} if model == "second order" else {"gain": m.gain})
    return out


def _tuning(p: float) -> dict:
    paper = cdpr.paper_gains()["PID"]
    controller = cdpr.control.pid_tf(cdpr.PIDGains(P=p, I=paper.I, D=paper.D, N=paper.N), cdpr.units.PAPER_DT,
                             "backward_euler")
    metrics = cdpr.control.loop_metrics(controller, cdpr.paper_motor().position_tf, horizon=6.0)
    radius = float(np.max(np.abs(ct.poles(cdpr.control.closed_loop(controller, cdpr.paper_motor().position_tf)))))
    return {"settling-time": metrics.settling_time, "overshoot": metrics.overshoot, "pole-radius": radius}


def _moves(gap: float, payload: float) -> dict:
    rob = cdpr.table1_robot()
    move = cdpr.paper_moves(rob)["horizontal"]
    res = cdpr.simulate_move(rob, move.start, move.end, cdpr.motion.Move.DURATION, gap=gap, mass=payload, load=True,
                             time_law="quintic")
    return {"max-deviation": 1e3 * res.max_deviation, "final-error": 1e3 * res.final_error,
            "peak-load-torque": float(np.abs(res.load_torque).max())}


EXPECTED = {"sizing": _sizing, "workspace": _workspace, "identification": _identification, "tuning": _tuning,
            "moves": _moves}


def _package(name: str, values: list) -> tuple[dict, str]:
    """The package's numbers for ``values`` (span class without 'cdpr-' → value), or its error message."""
    try:
        return EXPECTED[name](*values), ""
    except ValueError as err:
        return {}, str(err)


def _three(n: int) -> list[int]:
    return list(range(n)) if n <= 3 else [0, n // 2, n - 1]


# ------------------------------------------------------------- the browser
@pytest.fixture(scope="module")
def browser():
    if not (HTML / "index.html").is_file():
        pytest.fail(f"the book is not built: {HTML / 'index.html'} is missing; run `make book` (make test does)")
    if not Path(CHROMIUM).is_file():
        pytest.fail(f"{CHROMIUM} is missing: install Debian's chromium (apt-get install chromium; .ci/run does)")
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        try:
            yield b
        finally:
            b.close()


def _open(browser, path: str):
    """The page from file://, with every request and console error recorded; requests elsewhere are aborted."""
    tab = browser.new_page(viewport={"width": 1280, "height": 900})
    own = HTML.resolve().as_uri() + "/"
    log = {"requests": [], "outside": [], "errors": []}

    def route(r):
        url = r.request.url
        log["requests"].append(url)
        if url.startswith(own) or url.startswith("data:"):
            r.continue_()
        else:
            log["outside"].append(url)
            r.abort()

    tab.route("**/*", route)
    tab.on("console", lambda m: m.type == "error" and m.text != _THEME_NOTICE and log["errors"].append(m.text))
    tab.on("pageerror", lambda e: log["errors"].append(str(e)))
    tab.goto((HTML / path).resolve().as_uri(), wait_until="load")
    tab.wait_for_function("() => { const r = document.querySelector('.cdpr-static');"
                          " return r && r.dataset.ready === 'true'; }", timeout=_READY_MS)
    return tab, log


@pytest.mark.parametrize("name", list(PAGES))
def test_live_explorer_follows_the_package(browser, name):
    tab, log = _open(browser, PAGES[name])
    try:
        roots = tab.query_selector_all(".cdpr-static")
        assert len(roots) == 1, f"{PAGES[name]}: {len(roots)} live explorer blocks, expected 1"
        root = roots[0]
        start = tab.evaluate(_JS_STATE, root)
        knobs = start["knobs"]
        assert 1 <= len(knobs) <= 2, knobs
        for k in knobs:
            if k["tag"] == "INPUT":
                assert k["n"] >= 15, f"{name}: knob {k['name']} has {k['n']} values, at least 15 expected"
        before = (start["shown"], start["image"])
        for knob in knobs:
            for index in _three(knob["n"]):
                tab.evaluate(_JS_SET, [root, knob["name"], index])
                state = tab.evaluate(_JS_STATE, root)
                values = state["shown"]
                expected, error = _package(name, values)
                where = f"{name} at {dict(zip([k['name'] for k in knobs], values, strict=True))}"
                if error:  # the page names the parameter (the message's first word) by its field's label
                    said = error.split(" ", 1)[1]
                    assert said in state["error"], f"{where}: the package says {error!r}, the page {state['error']!r}"
                    assert not state["visible"], f"{where}: a figure is shown for inputs the package rejects"
                    continue
                assert not state["error"], f"{where}: the page shows an error {state['error']!r}"
                for cls, value in expected.items():
                    text = state["numbers"].get(f"cdpr-{cls}")
                    assert text is not None, f"{where}: no number cdpr-{cls} shown ({sorted(state['numbers'])})"
                    shown = float(text)
                    assert shown == value or math.isclose(shown, value, rel_tol=1e-9, abs_tol=1e-12), (
                        f"{where}: cdpr-{cls} shows {shown!r}, the package gives {value!r}")
                assert state["visible"] and state["image"].startswith("data:image/webp;base64,"), where
                if values != before[0]:
                    assert state["image"] != before[1], f"{where}: the figure did not change from {before[0]}"
                before = (values, state["image"])
        assert not log["errors"], f"{PAGES[name]}: console errors {log['errors']}"
        assert not log["outside"], f"{PAGES[name]}: requests outside the page's own files {log['outside']}"
    finally:
        tab.close()


@pytest.mark.parametrize("name", list(PAGES))
def test_page_says_what_moves_and_draws_no_dead_widgets(browser, name):
    tab, _ = _open(browser, PAGES[name])
    try:
        assert tab.evaluate(f"() => document.querySelectorAll({_WIDGET_VIEW!r}).length") == 0, (
            f"{PAGES[name]}: an ipywidgets snapshot (controls that need a kernel) is drawn")
        note = tab.inner_text(".cdpr-static .cdpr-static-note")
        assert "Live on this page" in note and "make app" in note, note
    finally:
        tab.close()
