"""Benchmark: tensions and the feasible mask on a 1000 × 1000 grid (paper §2.2).

Times ``cdpr.feasible_workspace`` (closed-form tensions, broadcast over the
grid, plus the mask and area) against a per-point loop that builds eq. 5's
A matrix and calls ``numpy.linalg.solve`` for every point. The loop is timed
on a random subsample of the same grid points and scaled to the full grid.
Prints medians and the ratio; targets: ≤ 50 ms and ≥ 100× faster.

Run: ``python benchmarks/bench_workspace.py``
"""

from __future__ import annotations

import numpy as np

import cdpr
from _timing import median_time

N = 1000
REPEATS = 15
SUBSAMPLE = 5000
LOOP_REPEATS = 3


def _solve_loop(robot, x, y, mass, t_min, t_max):
    """Per-point reference: A T = [0, m g] solved point by point (eq. 5–6)."""
    W, H = robot.frame_width, robot.frame_height
    w2, h2 = robot.effector_width / 2, robot.effector_height / 2
    rhs = np.array([0.0, mass * cdpr.model.GRAVITY])
    out = np.empty((x.size, 2))
    ok = np.empty(x.size, dtype=bool)
    for k, (xk, yk) in enumerate(zip(x, y, strict=True)):
        ul = np.array([-(xk - w2), H - yk - h2])
        ur = np.array([W - xk - w2, H - yk - h2])
        A = np.column_stack([ul / np.linalg.norm(ul), ur / np.linalg.norm(ur)])
        out[k] = np.linalg.solve(A, rhs)
        ok[k] = (out[k] > t_min).all() and (out[k] <= t_max).all()
    return out, ok


def main() -> None:
    robot = cdpr.table1_robot()
    mass = cdpr.PAPER.value("sizing_input.payload")
    t_min = cdpr.PAPER.value("sizing_input.min_tension_factor") * mass * cdpr.model.GRAVITY
    t_max = 30.0

    ws = cdpr.feasible_workspace(robot, mass, t_min, t_max, n=N)  # warm-up, and the points to check
    vec = median_time(lambda: cdpr.feasible_workspace(robot, mass, t_min, t_max, n=N), REPEATS, warmup=False)

    rng = np.random.default_rng(0)
    pick = rng.choice(ws.x.size, SUBSAMPLE, replace=False)
    xs, ys = ws.x.ravel()[pick], ws.y.ravel()[pick]
    tensions, ok = _solve_loop(robot, xs, ys, mass, t_min, t_max)
    np.testing.assert_allclose(tensions, np.column_stack([ws.t_left.ravel()[pick], ws.t_right.ravel()[pick]]),
                               rtol=1e-9)
    assert np.array_equal(ok, ws.mask.ravel()[pick]), "loop and vectorised masks disagree"
    loop_sub = median_time(lambda: _solve_loop(robot, xs, ys, mass, t_min, t_max), LOOP_REPEATS, warmup=False)
    loop = loop_sub * (N * N / SUBSAMPLE)

    print(f"grid {N} x {N}, mass {mass} kg, t_min {t_min:.3f} N, t_max {t_max} N")
    print(f"feasible_workspace (vectorised) median: {vec * 1e3:8.2f} ms   (target <= 50 ms)")
    print(f"per-point numpy.linalg.solve loop    : {loop * 1e3:8.0f} ms   "
          f"(median of {LOOP_REPEATS} runs on {SUBSAMPLE} points, scaled x{N * N // SUBSAMPLE})")
    print(f"speed-up: {loop / vec:.0f}x   (target >= 100x)")


if __name__ == "__main__":
    main()
