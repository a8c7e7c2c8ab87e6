"""Through Voilà, in a browser: a slider change → the new figure on screen (≤ 150 ms), and five quick changes.

Run: ``python benchmarks/bench_browser_explorers.py`` (needs Debian's Chromium, as the browser tests do). Starts
Voilà on ``app/`` as ``make app`` does and opens each explorer in turn. In the page a MutationObserver notes when
the figure's image changes and ``img.decode()`` when it is ready to paint.

- One change: a key press (ArrowRight) on a slider's handle, timed from the key's ``keydown`` to the new figure
  decoded; the median of five, a second apart (budget 150 ms).
- Five quick changes: five key presses on the handle, 30 ms apart (each a change the page sends, as a drag's
  release does, faster than an explorer can answer), timed from the last ``keydown`` to the last new figure
  (budget 500 ms); the figures that came in between are counted (coalesced changes show fewer than five) and the
  number shown at the end is the explorer's own for the value the slider ends on (sizing: the payload's torque).
"""

from __future__ import annotations

import statistics
import sys
import tempfile
import time
from pathlib import Path

from playwright.sync_api import sync_playwright

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from browser_support import VIEWPORT, launch_chromium, voila  # noqa: E402

import cdpr  # noqa: E402

#: Explorer page → the slider dragged (its CSS class without ``cdpr-``).
SLIDERS = {"sizing_app": "payload", "workspace": "t-min", "moves": "duration"}
CHANGE_BUDGET_MS, SETTLE_BUDGET_MS = 150.0, 500.0
CHANGES, DRAGS, DRAG_GAP_MS = 5, 5, 30
RENDER_TIMEOUT_MS, LISTEN_TIMEOUT_S, QUIET_S = 600_000, 300, 3.0

_WATCH = """() => {
  const img = document.querySelector('.cdpr-figure');
  window.__bench = {keys: [], figures: []};
  new MutationObserver(() => { img.decode().then(() => window.__bench.figures.push(performance.now()),
                                                 () => window.__bench.figures.push(performance.now())); })
    .observe(img, {attributes: true, attributeFilter: ['src']});
  document.addEventListener('keydown', () => window.__bench.keys.push(performance.now()), true);
}"""


def _bench(page) -> dict:
    return page.evaluate("() => window.__bench")


def _one_change(page, slider: str) -> float:
    """ms from a key press on the slider's handle to the new figure decoded."""
    n = len(_bench(page)["figures"])
    page.focus(f".cdpr-{slider} .noUi-handle")
    page.keyboard.press("ArrowRight")
    page.wait_for_function("n => window.__bench.figures.length > n", arg=n, timeout=60_000)
    b = _bench(page)
    return b["figures"][n] - b["keys"][-1]


def _drags(page, slider: str) -> tuple[float, int]:
    """(ms from the last of five quick changes to the last new figure, figures shown meanwhile)."""
    n = len(_bench(page)["figures"])
    page.focus(f".cdpr-{slider} .noUi-handle")
    for _ in range(DRAGS):
        page.keyboard.press("ArrowRight")
        page.wait_for_timeout(DRAG_GAP_MS)
    time.sleep(QUIET_S)  # long enough for every queued update to arrive
    page.wait_for_function("n => window.__bench.figures.length > n", arg=n, timeout=60_000)
    b = _bench(page)
    return b["figures"][-1] - b["keys"][-1], len(b["figures"]) - n


def _check_sizing(page) -> str:
    payload = float(page.input_value(".cdpr-payload .cdpr-value input"))
    shown = float(page.get_attribute(".cdpr-torque", "data-value"))
    expected = cdpr.size_actuators(cdpr.SizingInput(payload=payload)).torque
    return "the torque shown is the final payload's" if shown == expected else (
        f"WRONG: torque {shown} shown for payload {payload}, expected {expected}")


def _run(browser, url: str, app: str, slider: str) -> None:
    page = browser.new_page(viewport=VIEWPORT)
    t0 = time.perf_counter()
    page.goto(f"{url}voila/render/{app}.ipynb", timeout=RENDER_TIMEOUT_MS, wait_until="commit")
    page.wait_for_selector(".cdpr-output table", timeout=RENDER_TIMEOUT_MS)
    rendered = time.perf_counter() - t0
    page.evaluate(_WATCH)
    changes = []
    for _ in range(CHANGES):
        changes.append(_one_change(page, slider))
        page.wait_for_timeout(1000)
    settle, shown = _drags(page, slider)
    median = statistics.median(changes)
    over = [w for w, t, b in (("change", median, CHANGE_BUDGET_MS), ("drags", settle, SETTLE_BUDGET_MS)) if t > b]
    check = f"; {_check_sizing(page)}" if app == "sizing_app" else ""
    print(f"{app:11s} first render {rendered:5.1f} s; slider → figure median {median:4.0f} ms "
          f"({', '.join(f'{c:.0f}' for c in changes)}); {DRAGS} quick changes settle {settle:4.0f} ms after the last, "
          f"{shown} figures shown{check}{'   OVER BUDGET: ' + ', '.join(over) if over else ''}")
    page.close()


def main() -> None:
    print(f"budgets: slider → figure {CHANGE_BUDGET_MS:g} ms, five quick changes settled {SETTLE_BUDGET_MS:g} ms after "
          "the last")
    with tempfile.TemporaryDirectory() as tmp, voila(Path(tmp) / "voila.log", LISTEN_TIMEOUT_S) as url, \
            sync_playwright() as p:
        browser = launch_chromium(p)
        try:
            for app, slider in SLIDERS.items():
                _run(browser, url, app, slider)
        finally:
            browser.close()


if __name__ == "__main__":
    main()
