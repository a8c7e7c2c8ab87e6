"""Chromium, a Voilà server and many sessions of one explorer: shared by the browser tests and the load benchmark.

Debian's Chromium is driven through Playwright (never ``playwright install``: no downloads); its path is
``$CHROMIUM`` (default /usr/bin/chromium, the one ``make test`` checks for). Voilà serves ``app/`` with the
project's offline template, as ``make app`` does. Every wait is a parameter: the tests pass scaled timeouts
(conftest.timeout_ms), the benchmark its own.
"""

from __future__ import annotations

import contextlib
import os
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from playwright.sync_api import TimeoutError as PlaywrightTimeout

import cdpr

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = Path(os.environ.get("CHROMIUM", "/usr/bin/chromium"))
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
INSTALL_LINE = "sudo apt-get install chromium"
VIEWPORT = {"width": 1280, "height": 800}
#: As `make app` serves: the project's Voilà template (lab's, without links to a CDN) and its voila.json.
VOILA_ENV = {"JUPYTER_PATH": str(ROOT / "app" / ".jupyter" / "share"),
             "JUPYTER_CONFIG_PATH": str(ROOT / "app" / ".jupyter"), "CDPR_APP": "1"}

__all__ = ["CHROMIUM", "CHROMIUM_ARGS", "INSTALL_LINE", "VIEWPORT", "Job", "payload_jobs", "launch_chromium", "voila",
           "open_sessions", "change_each", "settled", "shown", "ExplorerPage", "upload", "stale_state", "colourfulness",
           "red_centroid"]


def launch_chromium(playwright):
    """Debian's Chromium, headless; a clear error with the install line when it is missing."""
    if not CHROMIUM.is_file():
        raise FileNotFoundError(f"{CHROMIUM} is missing (never `playwright install`); install it: {INSTALL_LINE}")
    return playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_listening(port: int, proc: subprocess.Popen, log: Path, timeout: float) -> None:
    """Wait until Voilà accepts connections on ``port`` (without requesting a page: that starts a kernel)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"Voilà exited with code {proc.returncode}:\n{log.read_text()[-2000:]}")
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=1):
                return
        except OSError:
            time.sleep(0.3)
    raise RuntimeError(f"Voilà did not listen on port {port} within {timeout:.0f} s:\n{log.read_text()[-2000:]}")


@contextlib.contextmanager
def voila(log_path: Path, listen_timeout: float, config_path: Path | None = None) -> Iterator[str]:
    """Voilà serving app/ as ``make app`` does on a free loopback port; yields the index URL.

    ``listen_timeout`` (s) bounds the wait for the server to listen; its output goes to ``log_path``;
    ``config_path``, when given, replaces app/.jupyter as the folder of voila.json.
    """
    port = _free_port()
    with log_path.open("w") as log:
        proc = subprocess.Popen(
            [sys.executable, "-m", "voila", "app", "--template=cdpr", "--no-browser", "--Voila.ip=127.0.0.1",
             f"--port={port}"],
            cwd=ROOT, stdout=log, stderr=subprocess.STDOUT,
            env={**os.environ, **VOILA_ENV, **({"JUPYTER_CONFIG_PATH": str(config_path)} if config_path else {})},
        )
        try:
            _wait_listening(port, proc, log_path, listen_timeout)
            yield f"http://127.0.0.1:{port}/"
        finally:
            proc.terminate()
            try:
                proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()


@dataclass(frozen=True)
class Job:
    """One session's work: type ``value`` into the ``control`` box of ``app``; ``name`` should show ``expected``."""

    app: str
    control: str
    value: float
    name: str
    expected: float


def payload_jobs(app: str, sessions: int) -> list[Job]:
    """``sessions`` sessions of the sizing or moves ``app``, each with its own payload (never the default 1 kg).

    Each expects the package's number for its payload: the sizing torque (N·m), or the moves app's largest
    deviation from the path (mm) of the paper's horizontal move.
    """
    rob = cdpr.table1_robot()
    m = cdpr.paper_moves(rob)["horizontal"]
    jobs = []
    for i in range(sessions):
        payload = round(0.55 + 0.1 * i, 2)
        if app == "sizing_app":
            jobs.append(Job(app, "payload", payload, "torque",
                            cdpr.size_actuators(cdpr.SizingInput(payload=payload)).torque))
        else:
            move = cdpr.simulate_move(rob, m.start, m.end, cdpr.motion.Move.DURATION, mass=payload)
            jobs.append(Job(app, "payload", payload, "max-deviation", 1e3 * move.max_deviation))
    return jobs


def open_sessions(browser, app_url: str, jobs: list[Job], wave: int, render_timeout_ms: float) -> list:
    """One page per job, each in its own browser context, opened ``wave`` at a time; returns them rendered.

    Each context has its own connection pool (Chromium allows 6 connections per host and context). Pages
    navigate without waiting, since Voilà answers once the kernel has run the notebook; a wave's kernels
    start together, so two cores never start every kernel at once.
    """
    sessions = []
    for start in range(0, len(jobs), wave):
        opened = []
        for job in jobs[start:start + wave]:
            pg = browser.new_context(viewport=VIEWPORT).new_page()
            pg.set_default_timeout(render_timeout_ms)
            pg.evaluate("url => { window.location.href = url; }", f"{app_url}voila/render/{job.app}.ipynb")
            opened.append(pg)
        for pg in opened:
            pg.wait_for_selector(".cdpr-output table", timeout=render_timeout_ms)
        sessions += opened
    return sessions


# In each page: after ``delay`` ms type a value into a control's box, note the time, and record when the shown
# number equals the expected one (a MutationObserver on the results), so each session's latency is its own.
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


def change_each(sessions: list, jobs: list[Job], stagger_ms: float) -> None:
    """Each session changes its own input, ``stagger_ms`` after the previous one (like users at work)."""
    for k, (pg, job) in enumerate(zip(sessions, jobs, strict=True)):
        pg.evaluate(_CHANGE_AND_TIME, [job.control, job.value, job.name, job.expected, stagger_ms * k])


def settled(sessions: list, jobs: list[Job], timeout_ms: float) -> list[tuple[float, float | None]]:
    """(number shown, update latency in ms) of each session once it shows its expected number.

    A session that never shows it within ``timeout_ms`` is reported with what it shows and latency None.
    """
    out = []
    for pg, job in zip(sessions, jobs, strict=True):
        with contextlib.suppress(PlaywrightTimeout):
            pg.wait_for_function("() => window.__cdpr.t1 !== null", timeout=timeout_ms)
        latency = pg.evaluate("() => window.__cdpr.t1 === null ? null : window.__cdpr.t1 - window.__cdpr.t0")
        out.append((shown(pg, job), latency))
    return out


def shown(pg, job: Job) -> float:
    """The number ``job.name`` shows in page ``pg`` (its ``data-value``, unrounded)."""
    return float(pg.get_attribute(f".cdpr-{job.name}", "data-value"))


class ExplorerPage:
    """A page of one explorer, with the JavaScript errors it raised.

    Opening does not wait for the kernel: open several, then :meth:`wait` on each (their kernels start in
    parallel).

    Parameters
    ----------
    browser : playwright.sync_api.Browser
        Where the page opens (:func:`launch_chromium`).
    url : str
        The explorer's Voilà page.
    action_timeout_ms : float
        Longest wait for a click, a typed value or a number that should change (ms).
    render_timeout_ms : float
        Longest wait for the page's first render, its kernel's start included (ms).
    """

    def __init__(self, browser, url: str, action_timeout_ms: float, render_timeout_ms: float):
        self.page = browser.new_page(viewport=VIEWPORT)
        self.action_timeout_ms, self.render_timeout_ms = action_timeout_ms, render_timeout_ms
        self.page.set_default_timeout(action_timeout_ms)
        self.errors: list[str] = []
        self.failed: list[str] = []
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.on("requestfailed", lambda r: self.failed.append(r.url))
        self.page.on("request", lambda r: self.failed.append(f"not the server: {r.url}")
                     if not r.url.startswith(("http://127.0.0.1:", "data:", "blob:")) else None)
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        self.page.goto(url, wait_until="commit")

    def wait(self) -> ExplorerPage:
        self.page.wait_for_selector(".cdpr-output table", timeout=self.render_timeout_ms)
        return self

    def number(self, name: str) -> float:
        return float(self.page.get_attribute(f".cdpr-{name}", "data-value"))

    def settled(self, name: str, expected: float, rel: float = 1e-9) -> float:
        """The number shown once it equals ``expected`` (or after a timeout, for the assertion to report)."""
        try:
            self.page.wait_for_function(
                "([n, x, r]) => { const e = document.querySelector('.cdpr-' + n);"
                " return e && Math.abs(parseFloat(e.dataset.value) - x) <= r * Math.abs(x); }",
                arg=[name, expected, rel], timeout=self.action_timeout_ms)
        except PlaywrightTimeout:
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


def upload(page, path: Path) -> None:
    """Choose ``path`` in the FileUpload's file dialog (its <input> is not in the page: catch the chooser)."""
    with page.expect_file_chooser() as chooser:
        page.locator(".cdpr-upload").click()
    chooser.value.set_files(str(path))


# ------------------------------------------------------------- the stale mark, as a user sees it (issue 25)
_STALE_STATE = """() => {
  const fig = document.querySelector('.cdpr-explorer .cdpr-figure');
  const table = document.querySelector('.cdpr-output table.cdpr-results');
  const banner = document.querySelector('.cdpr-output .cdpr-stale-banner');
  const opacity = e => { let o = 1; for (; e; e = e.parentElement) o *= parseFloat(getComputedStyle(e).opacity);
                         return o; };
  return {figure: fig.classList.contains('cdpr-stale'), figure_opacity: opacity(fig),
          figure_filter: getComputedStyle(fig).filter, table_opacity: table ? opacity(table) : null,
          banner: banner ? banner.innerText : ''};
}"""


def stale_state(page) -> dict:
    """How the page shows the explorer's result: the figure's stale class, its and the table's opacity (the
    product over their ancestors, as drawn), the figure's CSS filter and the banner's text ('' when none)."""
    return page.evaluate(_STALE_STATE)


def colourfulness(png: bytes) -> tuple[float, float]:
    """Mean saturation and mean brightness (0–255) of a screenshot (greyed: saturation near 0, brighter)."""
    import io

    import numpy as np
    from PIL import Image

    hsv = np.asarray(Image.open(io.BytesIO(png)).convert("RGB").convert("HSV")).astype(float)
    return float(hsv[..., 1].mean()), float(hsv[..., 2].mean())


def red_centroid(png: bytes) -> tuple[float, float] | None:
    """Mean pixel (x right, y down) of a screenshot's pure-red pixels (an explorer's picked-point cross)."""
    import io

    import numpy as np
    from PIL import Image

    rgb = np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)
    ys, xs = np.nonzero((rgb[..., 0] > 200) & (rgb[..., 1] < 80) & (rgb[..., 2] < 80))
    return (float(xs.mean()), float(ys.mean())) if xs.size else None
