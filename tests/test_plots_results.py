"""Figure tests of the results plots (``cdpr.plots``, chapters 4 and 5): labels with units, drawn data = the
simulated moves and studies (in mm), the desired path a quintic along the segment and the deviation the distance
from it, both by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

import cdpr
from cdpr import plots
from references import PAPER_TAU, assert_units

pytestmark = pytest.mark.usefixtures("close_figures")

MM = 1e3


def _quintic(s):
    """10 s³ - 15 s⁴ + 6 s⁵ on [0, 1], held at its ends."""
    s = np.clip(s, 0.0, 1.0)
    return 10 * s**3 - 15 * s**4 + 6 * s**5


def _segment_distance(x, y, start, end):
    """Distance (m) of the points (x, y) from the segment start–end: onto the line, clipped to the ends."""
    (x0, y0), (x1, y1) = start, end
    dx, dy = x1 - x0, y1 - y0
    s = np.clip(((x - x0) * dx + (y - y0) * dy) / (dx * dx + dy * dy), 0.0, 1.0)
    return np.hypot(x - (x0 + s * dx), y - (y0 + s * dy))


def _assert_mm(ax):
    assert_units(ax.get_xlabel(), "mm")
    assert_units(ax.get_ylabel(), "mm")


def test_plot_desired_moves_draws_the_quintic_paths(robot, simulated_moves):
    res = simulated_moves["diagonal"]
    bounds = robot.desired_workspace(0.9, 0.3)
    axs = plots.plot_desired_moves({"diagonal": res}, bounds=bounds)
    ax_p, ax_t = axs.flat
    _assert_mm(ax_p)
    assert_units(ax_t.get_xlabel(), "s")
    assert_units(ax_t.get_ylabel(), "mm")
    workspace, path, dots, start = ax_p.lines[:4]
    x0, x1, y0, y1 = bounds
    np.testing.assert_allclose(workspace.get_xdata(), MM * np.array([x0, x1, x1, x0, x0]))
    law = _quintic(res.t / res.duration)
    (sx, sy), (ex, ey) = res.start, res.end
    np.testing.assert_allclose(path.get_xdata(), MM * (sx + (ex - sx) * law), atol=1e-9)
    np.testing.assert_allclose(path.get_ydata(), MM * (sy + (ey - sy) * law), atol=1e-9)
    every = np.arange(0.0, res.duration + 1e-9, 0.1)  # a dot every 0.1 s of the move
    np.testing.assert_allclose(dots.get_xdata(), MM * (sx + (ex - sx) * _quintic(every / res.duration)), atol=1e-9)
    assert (start.get_xdata()[0], start.get_ydata()[0]) == pytest.approx((MM * sx, MM * sy))
    (travelled,) = ax_t.lines[:1]
    np.testing.assert_allclose(travelled.get_ydata(), MM * math.dist(res.start, res.end) * law, atol=1e-9)
    assert list(ax_t.lines[1].get_xdata()) == [res.duration] * 2


def test_plot_simulated_move_draws_the_paths_the_deviation_and_the_lag(simulated_moves):
    res = simulated_moves["diagonal"]
    axs = plots.plot_simulated_move(res, paper_percent=1.0)
    ax_p, ax_d, ax_l = axs.flat
    _assert_mm(ax_p)
    for ax in (ax_d, ax_l):
        assert_units(ax.get_xlabel(), "s")
        assert_units(ax.get_ylabel(), "mm")
    desired, simulated = ax_p.lines
    np.testing.assert_allclose(desired.get_xdata(), MM * res.desired[0])
    np.testing.assert_allclose(simulated.get_ydata(), MM * res.simulated[1])
    assert np.ptp(ax_p.get_xlim()) >= 20.0 and np.ptp(ax_p.get_ylim()) >= 20.0  # millimetres show
    deviation, largest, paper = ax_d.lines
    by_hand = _segment_distance(*res.simulated, res.start, res.end)
    np.testing.assert_allclose(deviation.get_ydata(), MM * by_hand, atol=1e-9)
    i = int(np.argmax(by_hand))
    assert (largest.get_xdata()[0], largest.get_ydata()[0]) == pytest.approx((res.t[i], MM * by_hand[i]))
    assert f"{MM * by_hand.max():.2f} mm" in largest.get_label()
    assert list(paper.get_ydata()) == pytest.approx([0.01 * MM * math.dist(res.start, res.end)] * 2)
    (lag,) = ax_l.lines
    np.testing.assert_allclose(lag.get_ydata(), MM * np.hypot(*(res.simulated - res.desired)), atol=1e-9)


def test_plot_gap_sweep_draws_each_moves_deviation_against_the_gap(robot, moves):
    move = moves["horizontal"]
    sweep = cdpr.motion.gap_study(robot, gaps=[0.0, 0.2], moves={"horizontal": move})
    ax = plots.plot_gap_sweep(sweep, paper_percent=1.5)
    assert_units(ax.get_xlabel(), "s")
    assert_units(ax.get_ylabel(), "% of move length")
    line, paper = ax.lines
    np.testing.assert_array_equal(line.get_xdata(), [0.0, 0.2])
    expected = [100 * cdpr.simulate_move(robot, move.start, move.end, gap=g).max_deviation / 0.2 for g in (0.0, 0.2)]
    np.testing.assert_allclose(line.get_ydata(), expected, rtol=1e-12)  # the paper's horizontal move is 200 mm
    assert list(paper.get_ydata()) == [1.5, 1.5]


def test_plot_stretch_map_draws_the_magnitude_and_the_arrows(robot, moves):
    smap = cdpr.model.stretch_map(robot, 1.0, robot.desired_workspace(0.9, 0.3), n=11)
    ax = plots.plot_stretch_map(smap, moves={"horizontal": moves["horizontal"]})
    _assert_mm(ax)
    colourbar = ax.figure.axes[1]
    assert_units(colourbar.get_ylabel(), "mm")
    contours, arrows = ax.collections[:2]
    assert contours.levels[0] <= MM * smap.magnitude.min() and contours.levels[-1] >= MM * smap.magnitude.max()
    np.testing.assert_allclose(arrows.U, smap.dx.ravel())  # 11 points a side: every one has its arrow
    np.testing.assert_allclose(arrows.V, smap.dy.ravel())
    np.testing.assert_allclose(arrows.XY, MM * np.c_[smap.x.ravel(), smap.y.ravel()])
    (move,) = ax.lines
    m = moves["horizontal"]
    np.testing.assert_allclose(move.get_xdata(), MM * np.array([m.start[0], m.end[0]]))


def test_plot_design_study_draws_the_torque_and_the_feasible_share():
    sweep = cdpr.sizing.design_study(dimension_factors=[1.2, 1.42, 2.0], min_tension_factors=[0.0, 0.1, 0.3], n=11)
    optimum = cdpr.sizing.optimal_dimension_factor(torque_limit=1.42)
    fs = sweep.min_tension_factors
    boundary = fs, sweep.feasibility_boundary
    axs = plots.plot_design_study(sweep, [optimum], torque_limit=1.42, paper_factor=1.42, boundary=boundary)
    fig = axs.flat[0].figure
    ax_t, ax_s = axs.flat
    assert_units(ax_t.get_ylabel(), "N·m")
    assert ax_t.get_xlabel() == ax_s.get_xlabel() == "dimension factor k"  # no unit: a ratio
    assert ax_s.get_ylabel() == "minimum-tension factor f"
    assert_units(fig.axes[2].get_ylabel().splitlines()[0], "%")
    one_kg, two_kg, star = ax_t.lines[:3]
    np.testing.assert_array_equal(one_kg.get_xdata(), [1.2, 1.42, 2.0])
    np.testing.assert_array_equal(one_kg.get_ydata(), sweep.torque[0])
    assert one_kg.get_ydata()[1] == pytest.approx(PAPER_TAU)  # Table 1's k = 1.42 and 1 kg, by hand
    assert two_kg.get_ydata()[1] == pytest.approx(2 * PAPER_TAU)
    assert (star.get_xdata()[0], star.get_ydata()[0]) == (optimum.dimension_factor, optimum.torque)
    assert list(ax_t.lines[3].get_ydata()) == [1.42, 1.42]
    mesh = ax_s.collections[0]
    np.testing.assert_allclose(np.ravel(mesh.get_array()), np.ravel(100 * sweep.feasible_share))
    (line,) = [ln for ln in ax_s.lines if ln.get_label() == "feasibility boundary"]
    np.testing.assert_array_equal(line.get_xdata(), boundary[1])
    np.testing.assert_array_equal(line.get_ydata(), fs)


def test_plot_loaded_moves_draws_both_simulations_on_square_axes(robot, simulated_moves):
    loaded = simulated_moves["vertical"]
    free = cdpr.simulate_move(robot, loaded.start, loaded.end, load=False)
    axs = plots.plot_loaded_moves({"vertical": free}, {"vertical": loaded})
    ax = axs[0, 0]
    _assert_mm(ax)
    desired, free_line, loaded_line, end = ax.lines
    np.testing.assert_allclose(desired.get_ydata(), MM * free.desired[1])
    np.testing.assert_allclose(free_line.get_ydata(), MM * free.simulated[1])
    np.testing.assert_allclose(loaded_line.get_ydata(), MM * loaded.simulated[1])
    assert (end.get_xdata()[0], end.get_ydata()[0]) == pytest.approx(tuple(MM * loaded.simulated[:, -1]))
    assert np.ptp(ax.get_xlim()) == pytest.approx(np.ptp(ax.get_ylim()))  # as tall as it is wide
