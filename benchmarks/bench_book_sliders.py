"""The book's live explorers in Chromium from file://: a knob moved → numbers and figure shown (≤ 50 ms).

Run after `make book`: ``python benchmarks/bench_book_sliders.py``. For each chapter's block
(``cdpr.explorers.book_view``) every knob is moved through all its values; each move is timed in the page from
the input event to the new figure decoded (``img.decode()``, the results table being set in the same handler).
Prints the median and the worst move per knob, in milliseconds.
"""

from __future__ import annotations

import statistics
import sys
from pathlib import Path

from playwright.sync_api import sync_playwright

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "book" / "_build" / "html"
PAGES = {"workspace": "notebooks/02_statics_workspace.html", "sizing": "notebooks/04_parametric_design.html",
         "identification": "notebooks/05_system_identification.html", "tuning": "notebooks/06_controllers.html",
         "moves": "notebooks/08_results.html"}
BUDGET_MS = 50.0

# Moves knob `name` through every value; the time of each move, event to decoded figure (ms).
_JS_SWEEP = """async name => {
  const root = document.querySelector('.cdpr-static');
  const input = root.querySelector(`[data-knob="${name}"]`);
  const img = root.querySelector('img.cdpr-figure');
  const n = input.tagName === 'SELECT' ? input.options.length : Number(input.max) + 1;
  const times = [];
  for (let i = 0; i < n; i++) {
    const t0 = performance.now();
    input.value = String(i);
    input.dispatchEvent(new Event('input', {bubbles: true}));
    if (img.style.visibility !== 'hidden') await img.decode();
    times.push(performance.now() - t0);
  }
  return times;
}"""


def main() -> None:
    if not (HTML / "index.html").is_file():
        sys.exit(f"the book is not built ({HTML}); run `make book` first")
    print(f"{'explorer: knob':40s} {'median':>9s} {'worst':>9s}   (budget {BUDGET_MS:g} ms a move)")
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path="/usr/bin/chromium", args=["--headless", "--no-sandbox"])
        try:
            for name, path in PAGES.items():
                tab = browser.new_page()
                tab.route("**/*", lambda r: r.continue_() if r.request.url.startswith(("file:", "data:"))
                          else r.abort())
                tab.goto((HTML / path).resolve().as_uri())
                tab.wait_for_function("() => document.querySelector('.cdpr-static')?.dataset.ready === 'true'")
                knobs = tab.eval_on_selector_all(".cdpr-static [data-knob]", "els => els.map(e => e.dataset.knob)")
                for knob in knobs:
                    tab.evaluate(_JS_SWEEP, knob)  # warm-up: every figure decoded once
                    times = tab.evaluate(_JS_SWEEP, knob)
                    worst = max(times)
                    flag = "   OVER BUDGET" if worst > BUDGET_MS else ""
                    print(f"{name + ': ' + knob:40s} {statistics.median(times):6.2f} ms {worst:6.2f} ms{flag}")
                tab.close()
        finally:
            browser.close()


if __name__ == "__main__":
    main()
