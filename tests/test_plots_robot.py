"""Figure tests of the robot's plots (``cdpr.plots``, chapters 2.1 and 2.3): labels with units, drawn data = model."""

from __future__ import annotations

import numpy as np
import pytest

import cdpr
from cdpr import plots
from cdpr.plots._robot import _draw_frame
from references import assert_units

pytestmark = pytest.mark.usefixtures("close_figures")


def test_draw_frame_is_the_frame_and_the_desired_workspace(robot):
    desired = robot.desired_workspace(0.9, 0.3)
    ax = _draw_frame(robot, desired=desired)
    assert_units(ax.get_xlabel(), "m")
    assert_units(ax.get_ylabel(), "m")
    frame, dashed = (p for p in ax.patches if p.get_label() in ("frame", "desired workspace (centres)"))
    assert (frame.get_x(), frame.get_y(), frame.get_width(), frame.get_height()) == (0, 0, robot.frame_width,
                                                                                       robot.frame_height)
    x0, x1, y0, y1 = desired
    assert (dashed.get_x(), dashed.get_y(), dashed.get_width(), dashed.get_height()) == pytest.approx(
        (x0, y0, x1 - x0, y1 - y0))


def test_draw_robot_cables_end_at_the_effector_corners_with_the_ik_lengths(robot):
    x, y = 0.5, 0.2
    l1, l3 = cdpr.inverse_kinematics(robot, x, y)
    ax = plots.draw_robot(robot, x, y, lengths=(l1, l3))
    left, right = (line for line in ax.lines if line.get_label().startswith("cables"))
    w, h, H = robot.effector_width, robot.effector_height, robot.frame_height
    np.testing.assert_allclose(np.c_[left.get_xdata(), left.get_ydata()], [[0, H], [x - w / 2, y + h / 2]])
    np.testing.assert_allclose(np.c_[right.get_xdata(), right.get_ydata()],
                               [[robot.frame_width, H], [x + w / 2, y + h / 2]])
    assert f"L1 = L2 = {float(l1):.3f} m" in left.get_label() and f"L3 = L4 = {float(l3):.3f} m" in right.get_label()


def test_draw_robot_without_lengths_names_the_cables_only(robot):
    ax = plots.draw_robot(robot, 0.5, 0.2)
    assert sorted(line.get_label() for line in ax.lines if line.get_label().startswith("cables")) == [
        "cables 1, 2", "cables 3, 4"]


def test_plot_joints_draws_the_lengths_and_angles_given(robot):
    t = np.linspace(0.0, 1.0, 21)
    x, _, _ = cdpr.quintic(0.4, 0.8, 1.0, t)
    y = np.full_like(t, 0.2)
    l1, l3 = cdpr.inverse_kinematics(robot, x, y)
    q1, q2 = cdpr.joint_angles(robot, x, y, x[0], y[0])
    axs = plots.plot_joints(t, (l1, l3), (q1, q2))
    ax_l, ax_q = axs.flat
    for ax, unit in ((ax_l, "m"), (ax_q, "rad")):
        assert_units(ax.get_xlabel(), "s")
        assert_units(ax.get_ylabel(), unit)
    for line, expected in zip([*ax_l.lines, *ax_q.lines], (l1, l3, q1, q2), strict=True):
        np.testing.assert_allclose(line.get_xdata(), t)
        np.testing.assert_allclose(line.get_ydata(), expected)


def test_plot_joints_draws_each_speed_case_in_rad_per_s_with_an_rpm_axis(robot):
    t = np.linspace(0.0, 1.0, 11)
    qd = cdpr.joint_speeds(robot, np.full_like(t, 0.6), np.full_like(t, 0.2), np.zeros_like(t), np.full_like(t, -0.2))
    (ax,) = plots.plot_joints(t, speeds={"drop": qd}).flat
    assert_units(ax.get_xlabel(), "s")
    assert_units(ax.get_ylabel(), "rad/s")
    for line, expected in zip(ax.lines, qd, strict=True):
        np.testing.assert_allclose(line.get_ydata(), expected)
    (secondary,) = ax.child_axes
    assert_units(secondary.get_ylabel(), "rpm")


def test_plot_joints_draws_a_panel_per_quantity_given():
    t = np.linspace(0.0, 1.0, 5)
    assert plots.plot_joints(t, (t, t), (t, t), {"a": (t, t)}).shape == (1, 3)
    with pytest.raises(ValueError, match="lengths, angles or speeds"):
        plots.plot_joints(t)
