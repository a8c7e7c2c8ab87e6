"""The explorers served by Voilà (as ``make app`` does), in a real browser.

Starts Voilà on the ``app/`` folder on a free loopback port as a subprocess
and drives Debian's Chromium through Playwright (never ``playwright
install``: no downloads here). For each explorer a control is changed and a
shown number compared with the package's own computation; the
identification app gets a good and a broken CSV; a value typed out of range
gives a message, never a traceback; no page raises a JavaScript error or asks
anything of a host other than the server (Voilà's own template would ask a CDN
for Font Awesome: ``make app`` serves the project's offline template, app/.jupyter);
each fits 1280 × 800. A load test (run first, on an otherwise idle server) holds 10
sessions of the sizing app open at once, then 10 of the moves app (their
kernels started in two waves of five), changes an input in each (100 ms
apart) and checks every session gets its own answer within 1 s.
"""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from playwright.sync_api import TimeoutError, sync_playwright

import cdpr

pytestmark = [pytest.mark.browser, pytest.mark.timeout(300)]

ROOT = Path(__file__).resolve().parents[1]
APPS = ("sizing_app", "workspace", "identification", "tuning", "moves")
CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
TIMEOUT_MS = 120_000  # a page's first render (its kernel starts)
ACTION_TIMEOUT_MS = 30_000
VIEWPORT = {"width": 1280, "height": 800}
SESSIONS = 10
OPEN_WAVE = 5  # sessions whose kernels start together
STAGGER_MS = 100
UPDATE_BUDGET_MS = 1000.0
#: The project's Voilà template (as `make app` serves it): lab's, without links to a CDN.
TEMPLATE_PATH = ROOT / "app" / ".jupyter" / "share"


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_listening(port: int, proc: subprocess.Popen, log: Path, timeout: float = 90.0) -> None:
    """Wait until Voilà accepts connections on ``port`` (without requesting a page: that starts a kernel)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            pytest.fail(f"Voilà exited with code {proc.returncode}:\n{log.read_text()[-2000:]}")
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=1):
                return
        except OSError:
            time.sleep(0.3)
    pytest.fail(f"Voilà did not listen on port {port} within {timeout} s:\n{log.read_text()[-2000:]}")


@pytest.fixture(scope="module")
def app_url(tmp_path_factory):
    """Voilà serving app/ as ``make app`` does; yields the index URL."""
    port = _free_port()
    log_path = tmp_path_factory.mktemp("voila") / "voila.log"
    log = log_path.open("w")
    proc = subprocess.Popen(
        [sys.executable, "-m", "voila", "app", "--template=cdpr", "--no-browser", "--Voila.ip=127.0.0.1",
         f"--port={port}"],
        cwd=ROOT, stdout=log, stderr=subprocess.STDOUT, env={**os.environ, "JUPYTER_PATH": str(TEMPLATE_PATH)},
    )
    try:
        _wait_listening(port, proc, log_path)
        yield f"http://127.0.0.1:{port}/"
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        log.close()


@pytest.fixture(scope="module")
def browser():
    if not CHROMIUM.exists():
        pytest.fail(f"{CHROMIUM} is missing: install Debian's chromium (apt-get install -y chromium); "
                    "never `playwright install`")
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
        yield b
        b.close()


class _Page:
    """A page of one explorer, with the JavaScript errors it raised.

    Opening does not wait for the kernel: open several, then :meth:`wait` on each (their kernels start in
    parallel).
    """

    def __init__(self, browser, url: str):
        self.page = browser.new_page(viewport=VIEWPORT)
        self.page.set_default_timeout(ACTION_TIMEOUT_MS)
        self.errors: list[str] = []
        self.failed: list[str] = []
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.on("requestfailed", lambda r: self.failed.append(r.url))
        self.page.on("request", lambda r: self.failed.append(f"not the server: {r.url}")
                     if not r.url.startswith(("http://127.0.0.1:", "data:", "blob:")) else None)
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        self.page.goto(url, wait_until="commit")

    def wait(self) -> _Page:
        self.page.wait_for_selector(".cdpr-output table", timeout=TIMEOUT_MS)
        return self

    def number(self, name: str) -> float:
        return float(self.page.get_attribute(f".cdpr-{name}", "data-value"))

    def settled(self, name: str, expected: float, rel: float = 1e-9) -> float:
        """The number shown once it equals ``expected`` (or after a timeout, for the assertion to report)."""
        try:
            self.page.wait_for_function(
                "([n, x, r]) => { const e = document.querySelector('.cdpr-' + n);"
                " return e && Math.abs(parseFloat(e.dataset.value) - x) <= r * Math.abs(x); }",
                arg=[name, expected, rel], timeout=30_000)
        except TimeoutError:
            pass
        return self.number(name)

    def type_value(self, control: str, value: float) -> None:
        box = self.page.locator(f".cdpr-{control} .cdpr-value input")
        box.fill(str(value))
        box.press("Enter")

    def check_clean(self) -> None:
        """No traceback shown, no JavaScript error, and the explorer fits 1280 × 800.

        Every request went to the server and succeeded.
        """
        assert "Traceback" not in self.page.inner_text("body")
        assert not self.failed, f"failed or external requests: {self.failed}"
        assert not self.errors, f"JavaScript errors: {self.errors}"
        right, bottom = self.page.evaluate(
            "() => { window.scrollTo(0, 0); const r = document.querySelector('.cdpr-explorer')"
            ".getBoundingClientRect(); return [r.right, r.bottom]; }")
        assert right <= VIEWPORT["width"] and bottom <= VIEWPORT["height"], \
            f"the explorer reaches ({right}, {bottom}) px, beyond 1280 × 800"


@pytest.fixture(scope="module")
def pages(app_url, browser):
    """One page per explorer, opened together."""
    opened = {name: _Page(browser, f"{app_url}voila/render/{name}.ipynb") for name in APPS}
    return {name: p.wait() for name, p in opened.items()}


def test_index_lists_every_explorer(app_url, browser):
    pg = browser.new_page()
    pg.goto(app_url, timeout=TIMEOUT_MS)
    # Voilà's file list (open: double-click); the first page a fresh server renders, so the page timeout
    pg.wait_for_selector(".jp-DirListing-itemText", timeout=TIMEOUT_MS)
    listed = pg.eval_on_selector_all(".jp-DirListing-itemText", "els => els.map(e => e.textContent.trim())")
    assert set(listed) >= {f"{name}.ipynb" for name in APPS}, listed
    pg.close()


# ------------------------------------------------------------------ load
# Runs before the per-explorer tests, so their five kernels are not yet running beside the ten sessions.
# In each page: after ``delay`` ms type a value into a control's box, note the time, and record when the shown
# number equals the expected one (a MutationObserver on the results), so each session's latency is its own.
# The sessions change their inputs STAGGER_MS apart, like users working at the same time.
_CHANGE_AND_TIME = """([control, value, name, expected, delay]) => {
  window.__cdpr = {t0: null, t1: null};
  const target = document.querySelector('.cdpr-output');
  const seen = () => { const e = document.querySelector('.cdpr-' + name);
    return e && Math.abs(parseFloat(e.dataset.value) - expected) <= 1e-9 * Math.abs(expected); };
  new MutationObserver((_, obs) => { if (seen()) { window.__cdpr.t1 = performance.now(); obs.disconnect(); } })
    .observe(target, {subtree: true, childList: true, characterData: true, attributes: true});
  const box = document.querySelector('.cdpr-' + control + ' .cdpr-value input');
  setTimeout(() => {
    box.value = String(value);
    window.__cdpr.t0 = performance.now();
    box.dispatchEvent(new Event('change', {bubbles: true}));
  }, delay);
}"""


def _load_jobs(app: str) -> list[tuple]:
    """SESSIONS sessions of ``app``, each with its own payload (never the default 1 kg) and expected number."""
    rob = cdpr.table1_robot()
    m = cdpr.paper_moves(rob)["horizontal"]
    jobs = []
    for i in range(SESSIONS):
        payload = round(0.55 + 0.1 * i, 2)
        if app == "sizing_app":
            jobs.append((app, "payload", payload, "torque",
                         cdpr.size_actuators(cdpr.SizingInput(payload=payload)).torque))
        else:
            move = cdpr.simulate_move(rob, m.start, m.end, cdpr.MOVE_DURATION, mass=payload)
            jobs.append((app, "payload", payload, "max-deviation", 1e3 * move.max_deviation))
    return jobs


@pytest.mark.parametrize("app", ["sizing_app", "moves"])
def test_load_ten_sessions(app_url, browser, app):
    jobs = _load_jobs(app)
    sessions = []
    t0 = time.monotonic()
    # Each session in its own browser context (own connection pool: Chromium allows 6 connections per host
    # and context), navigating without waiting, since Voilà answers once the kernel has run the notebook.
    # They open in waves of OPEN_WAVE (each wave's kernels start together, each page with its own
    # TIMEOUT_MS), so two cores never start ten kernels at once; all ten are open when the inputs change.
    for wave in range(0, SESSIONS, OPEN_WAVE):
        opened = []
        for app, *_ in jobs[wave:wave + OPEN_WAVE]:
            pg = browser.new_context(viewport=VIEWPORT).new_page()
            pg.set_default_timeout(TIMEOUT_MS)
            pg.evaluate("url => { window.location.href = url; }", f"{app_url}voila/render/{app}.ipynb")
            opened.append(pg)
        for pg in opened:
            pg.wait_for_selector(".cdpr-output table", timeout=TIMEOUT_MS)
        sessions += opened
    print(f"{len(sessions)} sessions rendered in {time.monotonic() - t0:.1f} s")
    for k, (pg, (_, control, value, name, expected)) in enumerate(zip(sessions, jobs, strict=True)):
        pg.evaluate(_CHANGE_AND_TIME, [control, value, name, expected, STAGGER_MS * k])
    latencies = []
    for pg, (app, _, value, name, expected) in zip(sessions, jobs, strict=True):
        pg.wait_for_function("() => window.__cdpr.t1 !== null", timeout=30_000)
        latencies.append(pg.evaluate("() => window.__cdpr.t1 - window.__cdpr.t0"))
        shown = float(pg.get_attribute(f".cdpr-{name}", "data-value"))
        assert shown == pytest.approx(expected, rel=1e-9), f"{app} session with payload {value} shows {shown}"
    for pg in sessions:
        pg.context.close()
    print(f"update latencies (ms): {sorted(round(x) for x in latencies)}")
    assert max(latencies) <= UPDATE_BUDGET_MS, f"update latencies (ms): {sorted(latencies)}"


# ------------------------------------------------------------ explorers
def test_sizing_typed_payload_and_arrow_keys(pages):
    p = pages["sizing_app"]
    assert p.number("torque") == pytest.approx(cdpr.size_actuators(cdpr.SizingInput()).torque, rel=1e-12)
    assert p.page.inner_text(".cdpr-torque") == f"{cdpr.size_actuators().torque:.4g}"
    p.type_value("payload", 2.5)
    expected = cdpr.size_actuators(cdpr.SizingInput(payload=2.5)).torque
    assert p.settled("torque", expected) == pytest.approx(expected, rel=1e-9)
    p.page.focus(".cdpr-payload .noUi-handle")
    for _ in range(3):
        p.page.keyboard.press("ArrowRight")
    p.page.wait_for_function("() => Math.abs(parseFloat(document.querySelector("
                             "'.cdpr-payload .cdpr-value input').value) - 2.8) < 1e-9")  # three 0.1 steps
    payload = float(p.page.input_value(".cdpr-payload .cdpr-value input"))
    expected = cdpr.size_actuators(cdpr.SizingInput(payload=payload)).torque
    assert p.settled("torque", expected) == pytest.approx(expected, rel=1e-9)


def test_sizing_out_of_range_value_shows_a_message(pages):
    p = pages["sizing_app"]
    before = p.number("torque")
    p.type_value("payload", 25)
    p.page.wait_for_selector(".cdpr-payload .cdpr-input-message:visible")
    assert "between 0.1 and 20" in p.page.inner_text(".cdpr-payload .cdpr-input-message")
    assert p.number("torque") == before
    p.check_clean()


def test_workspace_area_follows_t_min(pages):
    p = pages["workspace"]
    p.type_value("t-min", 5)
    rob = cdpr.table1_robot()
    expected = cdpr.feasible_workspace(rob, cdpr.SizingInput().payload, t_min=5.0, t_max=30.0, n=(160, 80)).area
    assert p.settled("area", expected) == pytest.approx(expected, rel=1e-12)
    p.check_clean()


def _csv(tmp_path, broken: bool) -> Path:
    d = cdpr.load_step_data().estimation()
    rows = [f"{t:.2f},{u:g},{c}" for t, u, c in zip(d.time, d.pwm_percent, d.counts, strict=True)]
    if broken:
        rows[41] = rows[41].rsplit(",", 1)[0] + ",NaN"
    path = tmp_path / ("broken.csv" if broken else "good.csv")
    path.write_text("time_s,pwm_percent,encoder_counts\n" + "\n".join(rows) + "\n")
    return path


def _upload(page, path: Path) -> None:
    """Choose ``path`` in the FileUpload's file dialog (its <input> is not in the page: catch the chooser)."""
    with page.expect_file_chooser() as chooser:
        page.locator(".cdpr-upload").click()
    chooser.value.set_files(str(path))


def test_identification_upload_good_then_broken_csv(pages, tmp_path):
    p = pages["identification"]
    d = cdpr.load_step_data().estimation()
    shipped = cdpr.identify_first_order(d.time, d.pwm_percent, d.speed_deg_s)
    assert p.number("fit") == pytest.approx(shipped.fit_percent, rel=1e-12)
    p.page.locator(".cdpr-measurement button", has_text="instantaneous").click()
    inst = cdpr.identify_first_order(d.time, d.pwm_percent, d.speed_deg_s, measurement="instantaneous")
    assert p.settled("gain", inst.gain) == pytest.approx(inst.gain, rel=1e-9)
    _upload(p.page, _csv(tmp_path, broken=False))
    p.page.wait_for_selector(".cdpr-upload-ok")
    y = d.counts / 4480 * 60 / 0.01 * 6  # eq. 10, in °/s
    ref = cdpr.identify_first_order(d.time, d.pwm_percent, y, measurement="instantaneous")
    assert p.settled("gain", ref.gain) == pytest.approx(ref.gain, rel=1e-9)
    _upload(p.page, _csv(tmp_path, broken=True))
    p.page.wait_for_selector(".cdpr-upload-message .cdpr-error")
    assert "is NaN at row 42 (line 43)" in p.page.inner_text(".cdpr-upload-message")
    assert p.number("gain") == pytest.approx(ref.gain, rel=1e-9)  # nothing else changed
    p.check_clean()


def test_tuning_pd_preset_and_out_of_range_gain(pages):
    p = pages["tuning"]
    p.page.locator(".cdpr-structure button", has_text="PD").click()
    p.page.locator(".cdpr-preset").click()
    ref = cdpr.loop_metrics(cdpr.paper_controllers()["PD"], cdpr.paper_motor().position_tf, horizon=6.0)
    assert p.settled("settling-time", ref.settling_time) == ref.settling_time
    p.page.wait_for_function("g => document.querySelector('.cdpr-output').textContent.includes('P = ' + g)",
                             arg=f"{cdpr.paper_gains()['PD'].P:.4g}")
    assert p.number("overshoot") == pytest.approx(ref.overshoot, rel=1e-9, abs=1e-12)
    p.type_value("gain-P", 50)
    p.page.wait_for_selector(".cdpr-gain-P .cdpr-input-message:visible")
    assert p.number("overshoot") == pytest.approx(ref.overshoot, rel=1e-9)
    p.check_clean()


def test_moves_payload_changes_the_deviation(pages):
    p = pages["moves"]
    p.type_value("payload", 0.5)
    rob = cdpr.table1_robot()
    m = cdpr.paper_moves(rob)["horizontal"]
    ref = cdpr.simulate_move(rob, m.start, m.end, cdpr.MOVE_DURATION, mass=0.5)
    assert p.settled("max-deviation", 1e3 * ref.max_deviation) == pytest.approx(1e3 * ref.max_deviation, rel=1e-9)
    p.check_clean()
