"""Ten users at once: update latency of the sizing and moves explorers under Voilà (worst ≤ 1000 ms).

Run: ``python benchmarks/bench_sessions.py`` (needs Debian's Chromium, as the browser tests do). Starts Voilà on
``app/`` as ``make app`` does, opens 10 sessions of one explorer (kernels started in two waves of five), has each
change its payload 100 ms after the previous one and times, in each page, the change to the moment the page
shows that session's own answer. Prints the time to render the ten sessions and each session's latency in
milliseconds, flagging a worst latency over the budget. tests/test_app_browser.py runs the same sessions and
checks only that each shows its own answer.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

from playwright.sync_api import sync_playwright

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from browser_support import change_each, launch_chromium, open_sessions, payload_jobs, settled, voila  # noqa: E402

SESSIONS, OPEN_WAVE, STAGGER_MS = 10, 5, 100
UPDATE_BUDGET_MS = 1000.0
RENDER_TIMEOUT_MS, UPDATE_TIMEOUT_MS, LISTEN_TIMEOUT_S = 600_000, 60_000, 300


def _run(browser, app_url: str, app: str) -> None:
    jobs = payload_jobs(app, SESSIONS)
    t0 = time.perf_counter()
    sessions = open_sessions(browser, app_url, jobs, OPEN_WAVE, RENDER_TIMEOUT_MS)
    rendered = time.perf_counter() - t0
    change_each(sessions, jobs, STAGGER_MS)
    results = settled(sessions, jobs, UPDATE_TIMEOUT_MS)
    for pg in sessions:
        pg.context.close()
    latencies = [lat for _, lat in results if lat is not None]
    wrong = [job.value for (_, lat), job in zip(results, jobs, strict=True) if lat is None]
    worst = max(latencies, default=float("nan"))
    flag = "   OVER BUDGET" if worst > UPDATE_BUDGET_MS or wrong else ""
    print(f"{app:12s} {SESSIONS} sessions rendered in {rendered:6.1f} s; update latencies (ms): "
          f"{sorted(round(x) for x in latencies)}; worst {worst:.0f} ms (budget {UPDATE_BUDGET_MS:g}){flag}")
    if wrong:
        print(f"{app:12s} sessions with payload {wrong} never showed their answer")


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp, voila(Path(tmp) / "voila.log", LISTEN_TIMEOUT_S) as url, \
            sync_playwright() as p:
        browser = launch_chromium(p)
        try:
            for app in ("sizing_app", "moves"):
                _run(browser, url, app)
        finally:
            browser.close()


if __name__ == "__main__":
    main()
