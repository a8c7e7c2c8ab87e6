"""First render of each explorer through Voilà as ``make app`` serves it (preheated kernels, app/.jupyter/voila.json).

Starts Voilà on a free loopback port, waits until every notebook's preheated kernel has run (the server's log says
so), then opens each explorer once in Chromium and times the page from navigation to its first number on screen
(a ``.cdpr-`` output or the index's heading). Target: ≤ 3 s each.
Run: ``.venv/bin/python benchmarks/bench_app_first_render.py``.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

import psutil  # noqa: E402
from browser_support import launch_chromium, voila  # noqa: E402
from playwright.sync_api import sync_playwright  # noqa: E402

APPS = ("index", "sizing_app", "workspace", "identification", "tuning", "moves", "video")
TARGET_S = 3.0
WARM_TIMEOUT_S = 900.0  # the pool's kernels start and run their explorer together: minutes on a busy 2-core machine


def _cpu_seconds() -> float:
    """CPU time (s) used so far by this process's descendants (Voilà and its kernels)."""
    total = 0.0
    for child in psutil.Process().children(recursive=True):
        try:
            t = child.cpu_times()
            total += t.user + t.system
        except psutil.Error:
            pass
    return total


def _wait_warm(log: Path, count: int) -> float:
    """Seconds until the log shows ``count`` filled pools (Voilà: "Kernel pool of ... is filled") and the kernels
    have finished running their notebooks (Voilà and its kernels use under a tenth of a core for 3 s)."""
    start = time.perf_counter()
    while time.perf_counter() - start < WARM_TIMEOUT_S:
        if log.read_text(errors="replace").count("is filled with") >= count:
            break
        time.sleep(1.0)
    while time.perf_counter() - start < WARM_TIMEOUT_S:
        before = _cpu_seconds()
        time.sleep(3.0)
        if _cpu_seconds() - before < 0.3:
            break
    return time.perf_counter() - start


def main() -> int:
    log = Path(tempfile.mkdtemp(prefix="bench_app_")) / "voila.log"
    with voila(log, 300.0) as url, sync_playwright() as p:
        browser = launch_chromium(p)
        warm = _wait_warm(log, len(APPS))
        print(f"pool warm after {warm:.0f} s (server log {log})")
        worst = 0.0
        for app in APPS:
            time.sleep(15.0)  # the pool refills 10 s after a kernel is used (voila.json fill_delay): let it run
            _wait_warm(log, len(APPS))
            page = browser.new_page(viewport={"width": 1280, "height": 800})
            t0 = time.perf_counter()
            page.goto(f"{url}voila/render/{app}.ipynb", wait_until="commit", timeout=300_000)
            page.wait_for_selector("[class*='cdpr-'], h1", state="attached", timeout=300_000)
            page.wait_for_load_state("load")
            dt = time.perf_counter() - t0
            worst = max(worst, dt)
            print(f"{app:15s} first render {dt:5.2f} s")
            page.close()
        browser.close()
    print(f"worst {worst:.2f} s (target ≤ {TARGET_S:.0f} s): {'OK' if worst <= TARGET_S else 'OVER'}")
    return 0 if worst <= TARGET_S else 1


if __name__ == "__main__":
    raise SystemExit(main())
