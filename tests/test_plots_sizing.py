"""Figure tests of the sizing plots (``cdpr.plots``, chapter 3.1): labels with units, drawn data = the sizing's
records, whose corner is Table 1's closed form by hand (references.py)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

import cdpr
from cdpr import plots
from references import DEFAULT, PAPER_RPM, PAPER_TAU, H, W, assert_units

pytestmark = pytest.mark.usefixtures("close_figures")

TABLE3_FREE_SPEED = 150 * math.pi / 30  # Table 3's 150 rpm, rad/s
GRID = (16, 8)


def _tension_map(result):
    return cdpr.feasible_workspace(result.robot, result.input.payload, t_min=result.min_tension_required, n=GRID)


def test_sizing_plot_draws_the_frame_the_map_and_the_corner():
    result, motor, profile = cdpr.size_actuators(), cdpr.MotorSpec.from_paper(), cdpr.size_actuators(time_law="quintic")
    ws_map = _tension_map(result)
    p = plots.SizingPlot().update(result, ws_map, motor, profile)
    for ax, unit in ((p.ax_frame, "m"), (p.ax_motor, "rad/s")):
        assert_units(ax.get_xlabel(), unit)
    assert_units(p.ax_frame.get_ylabel(), "m")
    assert_units(p.ax_motor.get_ylabel(), "N m")
    np.testing.assert_allclose(np.c_[p.frame_line.get_xdata(), p.frame_line.get_ydata()],
                               [[0, 0], [0, H], [W, H], [W, 0]])
    # the paper's placement: the desired 0.9 m × 0.3 m centred across the frame, its bottom on the floor
    ws = p.workspace
    assert (ws.get_x(), ws.get_y(), ws.get_width(), ws.get_height()) == pytest.approx((0.189, 0.0, 0.9, 0.3))
    assert (p.corner.get_xdata()[0], p.corner.get_ydata()[0]) == pytest.approx((PAPER_RPM * math.pi / 30, PAPER_TAU))
    np.testing.assert_allclose(p.motor_line.get_xdata(), [0.0, TABLE3_FREE_SPEED])
    np.testing.assert_allclose(p.motor_line.get_ydata(), [1.42, 0.0])
    for line, k in ((p.path_left, 0), (p.path_right, 1)):
        np.testing.assert_array_equal(line.get_xdata(), np.abs(profile.drum_speed[:, k]))
        np.testing.assert_array_equal(line.get_ydata(), np.abs(profile.drum_torque[:, k]))
    expected = np.where(ws_map.mask, np.maximum(ws_map.t_left, ws_map.t_right), np.nan)
    drawn = p.image.get_array()
    np.testing.assert_array_equal(drawn.mask, np.isnan(expected))
    np.testing.assert_allclose(drawn.filled(np.nan), expected)


def test_sizing_plot_redraws_in_place():
    result = cdpr.size_actuators()
    p = plots.SizingPlot(legend=False).update(result, _tension_map(result))
    corner, heading = p.corner, p.headings[0]
    heavier = cdpr.size_actuators(replace(DEFAULT, payload=2.0))
    p.update(heavier, _tension_map(heavier))
    assert p.headings[0] is heading and "payload 2 kg" in heading.get_text()  # a text updated in place, no title
    assert p.ax_frame.get_title() == ""
    assert p.corner is corner and corner.get_ydata()[0] == pytest.approx(2 * PAPER_TAU)  # torque ∝ payload
    assert len(p.motor_line.get_xdata()) == 0  # no motor given: no line


def test_a_stacked_sizing_plot_is_the_books_figure():
    result = cdpr.size_actuators()
    axs = plots.SizingPlot(stacked=True).update(result, _tension_map(result)).axs
    assert axs.shape == (2, 1)  # stacked
    ax_frame, ax_motor = axs.flat
    assert_units(ax_motor.get_xlabel(), "rad/s")
    assert any(f"payload {result.input.payload:.3g} kg" in t.get_text() for t in ax_frame.texts)


def test_plot_static_vs_dynamic_draws_the_sweep_and_the_static_sizing():
    sweep = cdpr.sizing.dynamic_sizing(None, [0.2, 1.0, 2.0])
    ax = plots.plot_static_vs_dynamic({"drop": sweep})
    assert_units(ax.get_xlabel(), "s")
    assert_units(ax.get_ylabel(), "N m")
    assert ax.get_xscale() == "log"
    dynamic, static_move, limit, static = ax.lines[:4]
    for line, y in ((dynamic, sweep.dynamic_torque), (static_move, sweep.move_static_torque)):
        np.testing.assert_array_equal(line.get_xdata(), [0.2, 1.0, 2.0])
        np.testing.assert_array_equal(line.get_ydata(), y)
    assert list(limit.get_xdata()) == [sweep.limit] * 2
    # the static sizing over the whole desired workspace is Table 1's corner torque, by hand
    assert static.get_ydata()[0] == pytest.approx(PAPER_TAU)
    # only the move shorter than the limit needs more than the static sizing
    assert (sweep.dynamic_torque > PAPER_TAU).tolist() == [True, False, False] and 0.2 < sweep.limit < 1.0


def test_plot_motor_check_draws_the_extended_line_the_points_and_the_paths():
    motor, result = cdpr.MotorSpec.from_paper(), cdpr.size_actuators()
    profile = cdpr.size_actuators(time_law="quintic")
    ax = plots.plot_motor_check(motor, {"corner": (result.torque, result.speed)}, {"drop": profile})
    assert_units(ax.get_xlabel(), "rad/s")
    assert_units(ax.get_ylabel(), "N m")
    line, path, corner = ax.lines[0], ax.lines[2], ax.lines[3]
    om = line.get_xdata()
    np.testing.assert_allclose(line.get_ydata(), 1.42 * (1 - om / TABLE3_FREE_SPEED))  # τ_s (1 - ω/ω_0), Table 3
    assert om[0] < 0 and om[-1] == pytest.approx(TABLE3_FREE_SPEED)  # extended into braking
    speed = profile.winding_speed * np.sign(profile.drum_torque)
    gap = [np.nan]
    np.testing.assert_allclose(path.get_xdata(), np.r_[speed[:, 0], gap, speed[:, 1], gap])
    np.testing.assert_allclose(path.get_ydata(), np.r_[np.abs(profile.drum_torque[:, 0]), gap,
                                                       np.abs(profile.drum_torque[:, 1]), gap])
    assert (corner.get_xdata()[0], corner.get_ydata()[0]) == pytest.approx((PAPER_RPM * math.pi / 30, PAPER_TAU))
