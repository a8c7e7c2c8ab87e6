"""Speed of every explorer: one control change → numbers (≤ 10 ms) and → numbers + redrawn figure (≤ 50 ms).

Run: ``python benchmarks/bench_explorers.py``. Prints medians in milliseconds. Each change sets one
control (with the app's own recomputation held) and then times ``update(draw=False)`` (the package's
numbers and the results table) and ``update(draw=True)`` (plus the figure, rendered to PNG). The budgets
are checked on the wall time; the machine may be shared, so the load average is printed first and the last
column gives the figure's median CPU time of this process, which other processes inflate less.
"""

from __future__ import annotations

import itertools
import os
import statistics
import time

from _timing import median_time
from cdpr.explorers import IdentificationApp, MovesApp, SizingApp, TuningApp, WorkspaceApp

REPEAT = 30
COMPUTE_BUDGET_MS, REDRAW_BUDGET_MS = 10.0, 50.0


def _cases():
    """(name, app, control, values) of each explorer's timed change."""
    ident = IdentificationApp()
    second = IdentificationApp()
    second.model.value = "second order"
    tuning = TuningApp()
    return [
        ("sizing: payload", (app := SizingApp()), app.controls["payload"], [1.0 + 0.1 * (i % 7) for i in range(9)]),
        ("workspace: t_min", (app := WorkspaceApp()), app.controls["t_min"], [0.5 * (i % 7) for i in range(9)]),
        ("identification: measurement (first order)", ident, ident.measurement, ["encoder", "instantaneous"]),
        ("identification: measurement (second order)", second, second.measurement, ["encoder", "instantaneous"]),
        ("tuning: gain P", tuning, tuning.gains["P"], [0.2 + 0.01 * (i % 7) for i in range(9)]),
        ("moves: payload", (app := MovesApp()), app.controls["payload"], [0.5 + 0.1 * (i % 7) for i in range(9)]),
    ]


def _change(app, control, values, draw: bool):
    cycle = itertools.cycle(values)

    def change():
        with app.hold_updates():
            control.value = next(cycle)
        app.update(draw=draw)

    return change


def _median_ms(app, control, values, draw: bool) -> float:
    return 1e3 * median_time(_change(app, control, values, draw), REPEAT)


def _median_cpu_ms(app, control, values) -> float:
    change = _change(app, control, values, True)
    change()
    times = []
    for _ in range(REPEAT):
        t0 = time.process_time()
        change()
        times.append(time.process_time() - t0)
    return 1e3 * statistics.median(times)


def main() -> None:
    print("load average (1, 5, 15 min): " + ", ".join(f"{v:.2f}" for v in os.getloadavg()))
    print(f"{'explorer: control changed':46s} {'numbers':>9s} {'+ figure':>9s} {'(CPU)':>9s}   (budgets "
          f"{COMPUTE_BUDGET_MS:g} ms, {REDRAW_BUDGET_MS:g} ms)")
    for name, app, control, values in _cases():
        numbers = _median_ms(app, control, values, draw=False)
        figure = _median_ms(app, control, values, draw=True)
        cpu = _median_cpu_ms(app, control, values)
        over = [what for what, t, budget in (("numbers", numbers, COMPUTE_BUDGET_MS),
                                             ("figure", figure, REDRAW_BUDGET_MS)) if t > budget]
        flag = f"   OVER BUDGET: {', '.join(over)}" if over else ""
        print(f"{name:46s} {numbers:7.2f} ms {figure:7.2f} ms {cpu:7.2f} ms{flag}")


if __name__ == "__main__":
    main()
