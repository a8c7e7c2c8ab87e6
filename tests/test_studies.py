"""Tests of ``cdpr.motion.studies`` (the motors' time gap) and of the cables' stretch along a simulated move
(``cdpr.motion.stretch_share``) (paper §4)."""

from __future__ import annotations

import numpy as np
import pytest

import cdpr
from cdpr.motion.simulation import _stretch_from_start


@pytest.mark.parametrize("name", ["horizontal", "diagonal", "vertical"])
def test_deviation_grows_with_the_gap(robot, moves, name):
    sweep = cdpr.motion.gap_study(robot, [0.0, 0.05, 0.1, 0.15, 0.2], {name: moves[name]}, load=False)
    dev = sweep.of(name).deviation
    assert sweep.parameter == "gap" and sweep.values.tolist() == [0.0, 0.05, 0.1, 0.15, 0.2]
    assert np.all(np.diff(dev) > 0), dev
    assert dev[-1] > 3 * dev[0]


def test_horizontal_errs_more_than_vertical_with_a_gap(robot):
    sweep = cdpr.motion.gap_study(robot, [0.2], load=False)
    pct = dict(zip(sweep.moves, sweep.deviation[:, 0], strict=True))
    assert pct["horizontal"] > pct["vertical"]


def test_gap_for_deviation_inverts_the_sweep(robot, moves):
    gap = cdpr.motion.gap_for_deviation(3.0)
    m = moves["horizontal"]
    assert cdpr.simulate_move(robot, m.start, m.end, gap=gap).max_deviation_percent == pytest.approx(3.0, abs=0.02)
    with pytest.raises(ValueError, match="percent"):
        cdpr.motion.gap_for_deviation(1e6)


def test_gap_sweep_straight_line_against_scipy():
    """Slope and residual of the least-squares line (in metres), against scipy.stats.linregress on hand-made
    deviations (in m, and in % of 0.2 m and 0.4 m moves)."""
    from scipy.stats import linregress

    gaps = np.array([0.0, 0.1, 0.2, 0.3])
    dev = np.array([[0.001, 0.003, 0.0052, 0.0069], [0.0, 0.0, 0.0, 0.0]])
    lengths = np.array([0.2, 0.4])
    sweep = cdpr.motion.MoveStudy(("a", "b"), 100 * dev / lengths[:, None], np.zeros_like(dev), parameter="gap",
                                  values=gaps, max_deviation=dev)
    ref = linregress(gaps, dev[0])
    np.testing.assert_allclose(sweep.slopes, [ref.slope, 0.0], atol=1e-12)
    resid = np.abs(dev[0] - (ref.intercept + ref.slope * gaps)).max()
    np.testing.assert_allclose(sweep.linear_residual, [resid, 0.0], atol=1e-12)
    np.testing.assert_array_equal(sweep.take([0, 1, 3]).max_deviation, dev[:, [0, 1, 3]])
    with pytest.raises(ValueError, match="at least 2 values of gap"):
        _ = cdpr.motion.MoveStudy(("a",), dev[:1, :1], dev[:1, :1], parameter="gap", values=gaps[:1],
                                  max_deviation=dev[:1, :1]).slopes


def test_stretch_share_percentages(robot, moves):
    m = moves["horizontal"]
    s = cdpr.motion.stretch_share(robot, cdpr.simulate_move(robot, m.start, m.end, load=False))
    assert s.length == pytest.approx(0.2)
    assert s.max_stretched_deviation_percent == pytest.approx(100 * s.max_stretched_deviation / 0.2)
    assert s.stretch_share_percent == pytest.approx(100 * s.stretch_alone / (s.stretch_alone + s.max_deviation))


def test_stretch_on_the_centreline_moves_only_vertically(robot):
    """On the centreline x = W/2 the two sides pull alike, so the stretch moves the effector only vertically, and
    (encoders zeroed at the first point) not at all there; without a mass the path stays as it is."""
    x = robot.frame_width / 2
    path = np.array([[x, x], [0.15, 0.05]])
    np.testing.assert_allclose(_stretch_from_start(robot, path, 0.0), 0.0, atol=1e-15)
    moved = _stretch_from_start(robot, path, 100.0)
    np.testing.assert_allclose(moved[:, 0], 0.0, atol=1e-15)
    assert abs(moved[1, 0]) < 1e-12 and abs(moved[1, 1]) > 1e-4
    s = cdpr.motion.stretch_share(robot, cdpr.simulate_move(robot, (x, 0.15), (x, 0.05), load=False))
    assert s.max_stretched_deviation == pytest.approx(
        float(cdpr.motion.path_distance(*s.stretched, (x, 0.15), (x, 0.05)).max()))
    np.testing.assert_array_equal(s.stretched_deviation, cdpr.motion.path_distance(*s.stretched, (x, 0.15), (x, 0.05)))
