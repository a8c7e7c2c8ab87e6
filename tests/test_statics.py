"""Statics and feasible workspace (paper §2.2): equilibrium, workspace membership, areas, validation."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import cdpr
from cdpr.model.statics import _wrench_tensions
from references import robots, robots_and_poses

SETTINGS = settings(max_examples=150, deadline=None)


def _unit_vectors(robot, x, y):
    """Unit vectors from the effector's top corners to the pulleys, built from the geometry."""
    cl = np.array([x - robot.effector_width / 2, y + robot.effector_height / 2])
    cr = np.array([x + robot.effector_width / 2, y + robot.effector_height / 2])
    ul = np.array([0.0, robot.frame_height]) - cl
    ur = np.array([robot.frame_width, robot.frame_height]) - cr
    return ul / np.linalg.norm(ul), ur / np.linalg.norm(ur)


@SETTINGS
@given(robots_and_poses(), st.floats(0.0, 50.0))
def test_tensions_satisfy_force_equilibrium(case, mass):
    robot, x, y = case
    tl, tr = cdpr.cable_tensions(robot, x, y, mass)
    ul, ur = _unit_vectors(robot, x, y)
    residual = tl * ul + tr * ur + np.array([0.0, -mass * cdpr.model.GRAVITY])
    assert np.abs(residual).max() <= 1e-9


@SETTINGS
@given(robots(), st.floats(-0.5, 1.5), st.floats(-0.5, 1.5), st.floats(0.01, 50.0))
def test_a_point_is_in_the_positive_tension_workspace_exactly_when_both_tensions_are_positive(
        robot, fx, fy, mass):
    x, y = fx * robot.frame_width, fy * robot.frame_height
    tl, tr = cdpr.cable_tensions(robot, x, y, mass)
    a, b, d = robot.cable_geometry(x, y)
    inside = bool(cdpr.model.is_feasible(robot, x, y, mass))
    assert inside == bool(tl > 0 and tr > 0 and math.isfinite(tl) and math.isfinite(tr))
    assert inside == bool(a > 0 and b > 0 and d > 0)


@settings(max_examples=40, deadline=None)
@given(robots(), st.floats(0.1, 20.0), st.floats(0.0, 2.0), st.floats(2.5, 20.0))
def test_workspace_mask_is_both_tensions_within_the_limits(robot, mass, k_lo, k_hi):
    t_min, t_max = k_lo * mass * cdpr.model.GRAVITY, k_hi * mass * cdpr.model.GRAVITY
    ws = cdpr.feasible_workspace(robot, mass, t_min, t_max, n=(23, 17), area_limits=([t_min], [t_max]))
    expected = (ws.t_left > t_min) & (ws.t_right > t_min) & (ws.t_left <= t_max) & (ws.t_right <= t_max)
    np.testing.assert_array_equal(ws.mask, expected)
    assert ws.area == pytest.approx(expected.sum() * ws.cell_area)
    assert ws.areas[0, 0] == pytest.approx(ws.area)


def test_tensions_match_a_linear_solve_of_eq_5_6():
    robot = cdpr.table1_robot()
    x, y, mass = 0.4, 0.2, 1.0
    ul, ur = _unit_vectors(robot, x, y)
    expected = np.linalg.solve(np.column_stack([ul, ur]), [0.0, mass * cdpr.model.GRAVITY])
    np.testing.assert_allclose(cdpr.cable_tensions(robot, x, y, mass), expected, rtol=1e-12)


def test_tensions_are_equal_on_the_centreline_and_scale_with_mass():
    robot = cdpr.table1_robot()
    tl, tr = cdpr.cable_tensions(robot, robot.frame_width / 2, 0.2, [1.0, 2.0])
    np.testing.assert_allclose(tl, tr)
    assert tl[1] == pytest.approx(2 * tl[0])


def test_ideal_workspace_area_is_exact_on_the_cell_centred_grid():
    robot = cdpr.table1_robot()
    ws = cdpr.feasible_workspace(robot, 1.0, n=(40, 30))
    assert ws.mask.all()
    assert ws.area == pytest.approx(robot.span * (robot.frame_height - robot.effector_height), rel=1e-12)
    assert ws.x.shape == ws.y.shape == ws.t_left.shape == (30, 40)


def test_raising_t_min_or_lowering_t_max_shrinks_the_workspace():
    robot = cdpr.table1_robot()
    ws = cdpr.feasible_workspace(robot, 1.0)
    lows = [ws.limited(t).area for t in (0.0, 1.0, 2.0, 4.0)]
    highs = [ws.limited(0.0, t).area for t in (100.0, 30.0, 15.0, 10.0)]
    assert lows == sorted(lows, reverse=True) and lows[0] > lows[-1]
    assert highs == sorted(highs, reverse=True) and highs[0] > highs[-1]


def test_areas_cover_every_pair_and_agree_with_limited():
    t_min, t_max = np.array([0.0, 0.5, 1.0, 15.0]), np.array([0.5, 12.0, 20.0, np.inf])
    ws = cdpr.feasible_workspace(cdpr.table1_robot(), 1.0, n=60, area_limits=(t_min, t_max))
    assert ws.areas.shape == (4, 4)
    for i in range(4):
        for j in range(4):
            if t_max[j] <= t_min[i]:
                assert np.isnan(ws.areas[i, j])
                continue
            cap = None if np.isinf(t_max[j]) else t_max[j]
            assert ws.areas[i, j] == pytest.approx(ws.limited(t_min[i], cap).area)
            assert ws.limited(t_min[i], cap).areas is ws.areas


def test_the_pulley_line_is_never_feasible():
    robot = cdpr.Robot(2.0, 1.0, 0.25, 0.5, 0.05)  # binary-exact: d = 0 at y = 0.75
    tl, tr = cdpr.cable_tensions(robot, 1.0, 0.75, 1.0)
    assert math.isinf(tl) and math.isinf(tr)
    assert not cdpr.model.is_feasible(robot, 1.0, 0.75, 1.0)


@pytest.mark.parametrize("robot", [cdpr.table1_robot(), cdpr.Robot(1.3, 0.7, 0.3, 0.1, 0.02)],
                         ids=["table1", "other"])
def test_the_four_edges_of_the_centre_bounds(robot):
    """Top (pulley line): tensions +inf, not feasible. Sides (a cable vertical under its pulley): that cable
    holds m g alone, the other 0, not feasible (t > 0 fails). Bottom: finite and feasible."""
    x_lo, x_hi, y_lo, y_hi = robot.centre_bounds
    xm, ym = 0.5 * (x_lo + x_hi), 0.5 * (y_lo + y_hi)
    a, b, d = robot.cable_geometry(np.array([x_lo, x_hi]), y_hi)
    assert d == 0.0 and a[0] == 0.0 and b[1] == 0.0  # exact, no rounding residue
    tl, tr = cdpr.cable_tensions(robot, xm, y_hi, 1.0)
    assert tl == math.inf and tr == math.inf
    assert not cdpr.model.is_feasible(robot, xm, y_hi, 1.0)
    for x, vertical in ((x_lo, 0), (x_hi, 1)):
        t = cdpr.cable_tensions(robot, x, ym, 1.0)
        assert t[vertical] == pytest.approx(cdpr.model.GRAVITY, rel=1e-12) and t[1 - vertical] == 0.0
        assert not cdpr.model.is_feasible(robot, x, ym, 1.0)
    assert np.all(np.isfinite(cdpr.cable_tensions(robot, xm, y_lo, 1.0)))
    assert cdpr.model.is_feasible(robot, xm, y_lo, 1.0)


def test_extent_bounds_the_cells():
    robot = cdpr.table1_robot()
    ws = cdpr.feasible_workspace(robot, 1.0, n=10)
    np.testing.assert_allclose(ws.extent, (robot.effector_width / 2, robot.frame_width - robot.effector_width / 2,
                                           robot.effector_height / 2,
                                           robot.frame_height - robot.effector_height / 2))


def test_feasible_workspace_grid_covers_the_desired_workspace():
    robot = cdpr.table1_robot()
    x_lo, x_hi, y_lo, y_hi = cdpr.feasible_workspace(robot, 1.0, n=10).extent
    d = robot.desired_workspace(0.9, 0.3)
    assert (x_lo, y_lo) == pytest.approx(robot.centre_bounds[::2])
    assert x_lo < d[0] < d[1] < x_hi and y_lo == pytest.approx(d[2]) and d[3] < y_hi


# --- bad input: one test per case -------------------------------------------------------------

@pytest.mark.parametrize("mass", [-1.0, math.nan, math.inf], ids=["negative", "nan", "inf"])
def test_cable_tensions_rejects_a_bad_mass(mass):
    with pytest.raises(ValueError, match=r"mass must be a finite number >= 0 \(kg\)"):
        cdpr.cable_tensions(cdpr.table1_robot(), 0.5, 0.2, mass)


@pytest.mark.parametrize("mass", [-1.0, math.nan], ids=["negative", "nan"])
def test_feasible_workspace_rejects_a_bad_mass(mass):
    with pytest.raises(ValueError, match=r"mass must be a finite number >= 0 \(kg\)"):
        cdpr.feasible_workspace(cdpr.table1_robot(), mass)


@pytest.mark.parametrize("t_min", [-0.1, math.nan, math.inf], ids=["negative", "nan", "inf"])
def test_feasible_workspace_rejects_a_bad_t_min(t_min):
    with pytest.raises(ValueError, match=r"t_min must be a finite number >= 0 \(N\)"):
        cdpr.feasible_workspace(cdpr.table1_robot(), 1.0, t_min=t_min)


@pytest.mark.parametrize("t_max", [1.0, 0.5, math.nan], ids=["equal", "below", "nan"])
def test_feasible_workspace_rejects_a_t_max_not_above_t_min(t_max):
    with pytest.raises(ValueError, match=r"t_max must be a finite number > 1 \(N\)"):
        cdpr.feasible_workspace(cdpr.table1_robot(), 1.0, t_min=1.0, t_max=t_max)


@pytest.mark.parametrize("n", [1, 0, (10, 1)], ids=["one", "zero", "pair-with-one"])
def test_feasible_workspace_rejects_a_bad_grid_size(n):
    with pytest.raises(ValueError, match=r"n must be an integer >= 2"):
        cdpr.feasible_workspace(cdpr.table1_robot(), 1.0, n=n)


def test_feasible_workspace_rejects_a_float_grid_size():
    with pytest.raises(TypeError, match=r"n must be an integer"):
        cdpr.feasible_workspace(cdpr.table1_robot(), 1.0, n=2.5)


def test_area_limits_reject_a_negative_t_min():
    with pytest.raises(ValueError, match=r"area_limits\[0\] \(minimum tensions\) must be finite numbers >= 0"):
        cdpr.feasible_workspace(cdpr.table1_robot(), 1.0, n=10, area_limits=([-1.0, 0.0], [np.inf]))


def test_area_limits_must_ascend():
    with pytest.raises(ValueError, match=r"area_limits\[1\] must be a 1-D ascending array"):
        cdpr.feasible_workspace(cdpr.table1_robot(), 1.0, n=10, area_limits=([2.0], [3.0, 1.0]))


@pytest.mark.parametrize("fx,fy", [(0.0, 9.81), (1.5, 9.81), (-2.0, 12.0), (0.3, 4.0)])
def test_wrench_tensions_balance_any_force(fx, fy):
    robot = cdpr.table1_robot()
    x, y = np.meshgrid(np.linspace(0.2, 1.0, 7), np.linspace(0.05, 0.3, 5))
    tl, tr = _wrench_tensions(robot, x, y, fx, fy)
    a, b, d = robot.cable_geometry(x, y)
    l1, l3 = np.hypot(a, d), np.hypot(b, d)
    np.testing.assert_allclose(tl * (-a / l1) + tr * (b / l3), fx, atol=1e-9)
    np.testing.assert_allclose(tl * (d / l1) + tr * (d / l3), fy, atol=1e-9)


def test_lowest_peak_is_on_the_axis_at_the_bottom_row_in_closed_form():
    # Centred (x = W/2) each cable's horizontal run is a = (W - w)/2 and its drop d = H - (y + h/2), so by symmetry
    # each side holds m g sqrt(a² + d²) / (2 d): least where d is largest, at the grid's bottom row; off the axis the
    # farther pulley's side holds more. An odd nx puts a column of cell centres on the axis.
    robot = cdpr.table1_robot()
    mass = 2.0
    ws = cdpr.feasible_workspace(robot, mass, n=(41, 30))
    tension, (x, y) = ws.lowest_peak
    a = 0.5 * (robot.frame_width - robot.effector_width)
    d = robot.frame_height - (ws.y[0, 0] + 0.5 * robot.effector_height)
    assert x == pytest.approx(0.5 * robot.frame_width) and y == pytest.approx(ws.y[0, 0])
    assert tension == pytest.approx(mass * 9.81 * math.hypot(a, d) / (2 * d))


def test_far_side_tension_is_bounded_below_by_mg_a_over_w_minus_w():
    """Ch. 2.2: the far side's tension m g a L3 / (d (W - w)) is at least m g a / (W - w), and in the Table 1
    frame it never approaches that bound near the near pulley: with a < 0.1 m the far leg b > 1.058 m while
    d <= H - h = 0.386 m, so L3 / d >= hypot(1.058, 0.386) / 0.386 = 2.92 (hand). Tensions by a linear solve of
    eqs. 5-6 from the geometry."""
    robot = cdpr.table1_robot()
    w, h, big_w, big_h = robot.effector_width, robot.effector_height, robot.frame_width, robot.frame_height
    xs, ys = np.meshgrid(np.linspace(w / 2 + 0.01, big_w - w / 2 - 0.01, 40), np.linspace(h / 2, big_h - h, 20))
    ratios, near = [], []
    for x, y in zip(xs.ravel(), ys.ravel(), strict=True):
        a, b, d = x - w / 2, big_w - x - w / 2, big_h - y - h / 2
        units = np.array([[-a, b], [d, d]]) / np.hypot([a, b], [d, d])
        _, t_right = np.linalg.solve(units, [0.0, 9.81])
        ratios.append(t_right / (9.81 * a / (big_w - w)))
        near.append(a < 0.1)
    ratios = np.array(ratios)
    assert ratios.min() >= 1.0 - 1e-12
    assert ratios[np.array(near)].min() >= math.hypot(1.058, 0.386) / 0.386 - 1e-9
