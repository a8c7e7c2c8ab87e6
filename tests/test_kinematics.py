"""Tests of ``cdpr.model.kinematics``: geometry and kinematics of the suspended planar CDPR (paper §2.1, §2.3)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import cdpr
from references import SETTINGS, robots_and_poses


@SETTINGS
@given(robots_and_poses())
def test_forward_of_inverse_is_identity(case):
    robot, x, y = case
    xf, yf = cdpr.forward_kinematics(robot, *cdpr.inverse_kinematics(robot, x, y))
    assert abs(xf - x) <= 1e-9 and abs(yf - y) <= 1e-9


@SETTINGS
@given(robots_and_poses())
def test_inverse_jacobian_equals_central_differences_of_joint_angles(case):
    robot, x, y = case
    step = 1e-6 * max(robot.frame_width, robot.frame_height)
    x0, y0 = robot.frame_width / 2, robot.frame_height / 2
    dqx = (np.array(cdpr.joint_angles(robot, x + step, y, x0, y0))
           - np.array(cdpr.joint_angles(robot, x - step, y, x0, y0))) / (2 * step)
    dqy = (np.array(cdpr.joint_angles(robot, x, y + step, x0, y0))
           - np.array(cdpr.joint_angles(robot, x, y - step, x0, y0))) / (2 * step)
    fd = np.column_stack([dqx, dqy])
    np.testing.assert_allclose(cdpr.inverse_jacobian(robot, x, y), fd, rtol=1e-5, atol=1e-5 / robot.pulley_radius)


@SETTINGS
@given(robots_and_poses(), st.floats(-1.0, 1.0), st.floats(-1.0, 1.0))
def test_joint_speeds_are_the_inverse_jacobian_times_the_velocity(case, vx, vy):
    robot, x, y = case
    qd = cdpr.joint_speeds(robot, x, y, vx, vy)
    np.testing.assert_allclose(qd, cdpr.inverse_jacobian(robot, x, y) @ [vx, vy], rtol=1e-12, atol=1e-12)


def test_cable_lengths_by_hand_at_the_centre():
    robot = cdpr.Robot(2.0, 1.0, 0.2, 0.1, 0.05)
    l1, l3 = cdpr.inverse_kinematics(robot, 1.0, 0.45)  # a = b = 0.9, d = 0.5
    assert l1 == pytest.approx(math.hypot(0.9, 0.5)) and l3 == pytest.approx(l1)


def test_joint_angles_are_minus_the_papers_eq2():
    """Paper: ΔL = l_actual - l_desired; ours q = (L(target) - L(start)) / r, the opposite sign (documented)."""
    robot = cdpr.Robot(2.0, 1.0, 0.2, 0.1, 0.05)
    # start (1, 0.45): a = 0.9, d = 0.5; target (1, 0.25): d = 0.7.
    q1, _ = cdpr.joint_angles(robot, 1.0, 0.25, 1.0, 0.45)
    paper_dl = math.hypot(0.9, 0.5) - math.hypot(0.9, 0.7)  # l_actual - l_desired
    assert q1 == pytest.approx(-paper_dl / 0.05)


def test_joint_angles_pay_out_when_going_down():
    robot = cdpr.table1_robot()
    q1, q2 = cdpr.joint_angles(robot, 0.639, 0.1, 0.639, 0.3)
    l1a, _ = cdpr.inverse_kinematics(robot, 0.639, 0.3)
    l1b, _ = cdpr.inverse_kinematics(robot, 0.639, 0.1)
    assert q1 == pytest.approx((l1b - l1a) / 0.05) and q1 > 0 and q2 == pytest.approx(q1)


def test_inverse_kinematics_broadcasts():
    robot = cdpr.table1_robot()
    l1, l3 = cdpr.inverse_kinematics(robot, np.linspace(0.2, 1.0, 5)[None, :], np.linspace(0.05, 0.3, 3)[:, None])
    assert l1.shape == l3.shape == (3, 5)
    assert cdpr.inverse_jacobian(robot, np.zeros((3, 5)) + 0.5, 0.2).shape == (3, 5, 2, 2)


def test_forward_kinematics_gives_nan_inside_arrays_for_unreachable_lengths():
    robot = cdpr.table1_robot()
    s = robot.span
    x, y = cdpr.forward_kinematics(robot, np.array([0.5, 0.1, 0.5, -1.0, np.nan]),
                                   np.array([0.8, 0.1 + 1.01 * s, 0.2 * s - 0.5, 0.5, 0.5]))
    assert np.isfinite(x[0]) and np.isfinite(y[0])
    assert np.isnan(x[1:]).all() and np.isnan(y[1:]).all()


@pytest.mark.parametrize("lengths", [(0.1, 1.5), (0.2, 0.2), (0.0, 1.0), (-0.5, 0.8), (math.nan, 0.5),
                                     (math.inf, 0.5)], ids=["too-different", "too-short", "zero", "negative",
                                                            "nan", "inf"])
def test_forward_kinematics_raises_for_unreachable_scalar_lengths(lengths):
    with pytest.raises(ValueError, match=r"unreachable.*\|l_left - l_right\| <= W - w"):
        cdpr.forward_kinematics(cdpr.table1_robot(), *lengths)


def test_quintic_straight_path_rests_at_both_ends():
    (x, y), (vx, vy), _ = cdpr.model.straight_path((0.0, 0.0), (0.3, 0.1), 2.0, np.array([0.0, 1.0, 2.0]), "quintic")
    np.testing.assert_allclose([x[-1], y[-1]], [0.3, 0.1])
    np.testing.assert_allclose([vx[0], vx[-1], vy[0], vy[-1]], 0.0)
    assert vx[1] == pytest.approx(0.3 / 2.0 * 30 / 16)


def test_straight_path_rejects_an_unknown_time_law():
    with pytest.raises(ValueError, match="time_law must be one of 'constant', 'quintic'"):
        cdpr.model.straight_path((0, 0), (1, 1), 1.0, 0.5, "cubic")


def test_straight_path_rejects_a_non_positive_duration():
    with pytest.raises(ValueError, match=r"duration must be a finite number > 0 \(s\)"):
        cdpr.model.straight_path((0, 0), (1, 1), 0.0, 0.5)


def test_printed_eq8_by_hand_at_a_pose():
    robot = cdpr.Robot(2.0, 1.0, 0.2, 0.1, 0.05)
    jp = cdpr.inverse_jacobian(robot, 0.7, 0.45, printed=True)  # L1 = hypot(0.6, 0.5), y + h - H = -0.45
    l1r = math.hypot(0.6, 0.5) * 0.05
    np.testing.assert_allclose(jp, [[0.5 / l1r, -0.45 / l1r], [-1.1 / l1r, -0.45 / l1r]], rtol=1e-12)


def test_cable_angles_by_hand_at_a_pose():
    """Table 1 robot (W = 1.278, H = 0.426, w = 0.12, h = 0.04 m) at (0.4, 0.2): the left corner (0.34, 0.22)
    sees its pulley (0, 0.426) along (-0.34, 0.206), the right corner (0.46, 0.22) sees (1.278, 0.426) along
    (0.818, 0.206)."""
    robot = cdpr.table1_robot()
    t1, t3 = cdpr.cable_angles(robot, 0.4, 0.2)
    assert float(t1) == pytest.approx(math.pi - math.atan(0.206 / 0.34), rel=1e-12)
    assert float(t3) == pytest.approx(math.atan(0.206 / 0.818), rel=1e-12)


@SETTINGS
@given(robots_and_poses(), st.floats(0.1, 10.0))
def test_cable_angles_balance_the_weight_with_the_statics_tensions(case, mass):
    """Eq. 5 with eq. 4's angles: t_left (cos θ1, sin θ1) + t_right (cos θ3, sin θ3) = (0, m g), with the
    tensions of the statics' closed form (cdpr.cable_tensions)."""
    robot, x, y = case
    t1, t3 = cdpr.cable_angles(robot, x, y)
    # Eq. 1's legs by hand: left a = x - w/2, right b = W - x - w/2, drop d = H - y - h/2; the left cable points
    # up-left to its pulley, the right one up-right.
    a = x - robot.effector_width / 2
    b = robot.frame_width - x - robot.effector_width / 2
    d = robot.frame_height - y - robot.effector_height / 2
    assert float(t1) == pytest.approx(math.atan2(d, -a), rel=1e-12)
    assert float(t3) == pytest.approx(math.atan2(d, b), rel=1e-12)
    # Eq. 5 solved by hand (Cramer): horizontal T1 a/L1 = T3 b/L3 = c, vertical c d (1/a + 1/b) = m g.
    weight = mass * 9.81
    c = weight * a * b / (d * (a + b))
    tl, tr = c * math.hypot(a, d) / a, c * math.hypot(b, d) / b
    np.testing.assert_allclose(cdpr.cable_tensions(robot, x, y, mass), (tl, tr), rtol=1e-9)
    assert tl * np.cos(t1) + tr * np.cos(t3) == pytest.approx(0.0, abs=1e-9 * (tl + tr))
    assert tl * np.sin(t1) + tr * np.sin(t3) == pytest.approx(weight, rel=1e-9)
    assert math.pi / 2 < t1 < math.pi and 0 < t3 < math.pi / 2


def test_cable_angles_broadcast():
    robot = cdpr.table1_robot()
    xs, ys = np.linspace(0.2, 1.0, 5)[None, :], np.array([[0.1], [0.2], [0.3]])
    t1, t3 = cdpr.cable_angles(robot, xs, ys)
    assert t1.shape == t3.shape == (3, 5)
    # Table 1 by hand: W = 1.278, H = 0.426, w = 0.12, h = 0.04 m
    d = 0.426 - ys - 0.02
    np.testing.assert_allclose(t1, np.arctan2(d, -(xs - 0.06)), rtol=1e-12)
    np.testing.assert_allclose(t3, np.arctan2(d, 1.278 - xs - 0.06), rtol=1e-12)
