"""Time one simulated Cartesian move (chapter 4): the target is <= 10 ms for a 2 s move with the payload's load.

Also times the chapter's comparisons, ``cdpr.report.comparisons.chapter("4")`` (target < 2 s).

Run: ``python benchmarks/bench_simulation.py``; prints the median of repeated runs.
"""

from __future__ import annotations

import cdpr
from _timing import median_time

TARGET_S = 0.010
COMPARISONS_TARGET_S = 2.0  # every chapter's comparisons (project rule)


def main() -> None:
    robot = cdpr.table1_robot()
    move = cdpr.paper_moves(robot)["horizontal"]
    cases = {
        "2 s move with load, full drive, 3 s settling (501 samples)":
            lambda: cdpr.simulate_move(robot, move.start, move.end, 2.0),
        "2 s move without load, full drive, 3 s settling":
            lambda: cdpr.simulate_move(robot, move.start, move.end, 2.0, load=False),
        "2 s move, full drive, no settling (201 samples)":
            lambda: cdpr.simulate_move(robot, move.start, move.end, 2.0, settle=0.0),
        "2 s move, 0.2 s motor gap, 3 s settling":
            lambda: cdpr.simulate_move(robot, move.start, move.end, 2.0, gap=0.2),
        "2 s move, ideal motors":
            lambda: cdpr.simulate_move(robot, move.start, move.end, 2.0, ideal=True),
    }
    for label, fn in cases.items():
        t = median_time(fn, repeat=21)
        print(f"{label:55s} median {1e3 * t:7.2f} ms  ({'ok' if t <= TARGET_S else 'SLOW'}, target "
              f"{1e3 * TARGET_S:.0f} ms)")
    t = median_time(lambda: cdpr.report.comparisons.chapter("4"), repeat=5)
    print(f"{'chapter 4 comparisons (6 moves + stretch)':55s} median {1e3 * t:7.2f} ms  "
          f"({'ok' if t <= COMPARISONS_TARGET_S else 'SLOW'}, target {COMPARISONS_TARGET_S:.0f} s)")


if __name__ == "__main__":
    main()
