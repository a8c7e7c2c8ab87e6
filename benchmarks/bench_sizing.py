"""Speed of the sizing app: one input change → result (≤ 10 ms) and → result + redrawn figure (≤ 100 ms).

Run: ``python benchmarks/bench_sizing.py``. Prints medians in milliseconds.
"""

from __future__ import annotations

import itertools

import cdpr
from _timing import median_time
from cdpr.explorers import SizingApp

REPEAT = 40


def _median_ms(fn) -> float:
    """Median time (ms) of ``fn(i)`` over REPEAT calls, ``i`` counting up from 0."""
    calls = itertools.count()
    return 1e3 * median_time(lambda: fn(next(calls) % REPEAT), REPEAT, warmup=False)


def main() -> None:
    payloads = [1.0 + 0.1 * (i % 7) for i in range(REPEAT)]
    api = _median_ms(lambda i: cdpr.size_actuators(cdpr.SizingInput(payload=payloads[i])))
    app = SizingApp()

    def change(i, draw):
        app.controls["payload"].unobserve_all()  # time update() itself, once per change
        app.controls["payload"].value = payloads[i]
        app.update(draw=draw)

    result = _median_ms(lambda i: change(i, False))
    redraw = _median_ms(lambda i: change(i, True))
    print(f"size_actuators (API)                  median {api:7.2f} ms")
    print(f"app: input change -> result           median {result:7.2f} ms   (budget 10 ms)")
    print(f"app: input change -> result + figure  median {redraw:7.2f} ms   (budget 100 ms)")


if __name__ == "__main__":
    main()
