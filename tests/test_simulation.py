"""Tests of ``cdpr.motion.simulation``: cartesian moves end to end: desired path → motors → encoders → simulated path
(paper §4)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import cdpr


@pytest.mark.parametrize("name", ["horizontal", "diagonal", "vertical"])
def test_ideal_motors_round_trip_follows_the_desired_path(robot, moves, name):
    m = moves[name]
    res = cdpr.simulate_move(robot, m.start, m.end, ideal=True)
    assert res.max_tracking_error <= 1e-6
    assert res.max_deviation <= 1e-6
    np.testing.assert_allclose(res.desired[:, -1], m.end, atol=1e-12)


@settings(max_examples=25, deadline=None)
@given(st.floats(0.2, 1.05), st.floats(0.0, 0.3), st.floats(0.2, 1.05), st.floats(0.0, 0.3),
       st.floats(0.5, 4.0))
def test_ideal_round_trip_anywhere_in_the_desired_workspace(x0, y0, x1, y1, duration):
    robot = cdpr.table1_robot()
    res = cdpr.simulate_move(robot, (x0, y0), (x1, y1), duration, ideal=True, settle=0.0)
    assert res.max_tracking_error <= 1e-6


def test_constant_time_law_moves_along_the_line_at_constant_speed(robot, moves):
    """Ideal motors, constant law: p(t) = start + (end - start) t / T, written out here (not the package's law)."""
    m = moves["diagonal"]
    res = cdpr.simulate_move(robot, m.start, m.end, 2.0, ideal=True, time_law="constant")
    frac = np.clip(res.t / 2.0, 0.0, 1.0)
    line = np.asarray(m.start)[:, None] + (np.asarray(m.end) - np.asarray(m.start))[:, None] * frac
    np.testing.assert_allclose(res.desired, line, atol=1e-12)
    np.testing.assert_allclose(res.simulated, line, atol=1e-9)
    inside = (res.t > 0.05) & (res.t < 1.95)
    speed = np.hypot(*np.diff(res.simulated, axis=1))[inside[1:]] / np.diff(res.t)[inside[1:]]
    np.testing.assert_allclose(speed, math.dist(m.start, m.end) / 2.0, rtol=1e-6)


def test_time_law_defaults_to_quintic(robot, moves):
    m = moves["vertical"]
    default = cdpr.simulate_move(robot, m.start, m.end, ideal=True)
    quintic = cdpr.simulate_move(robot, m.start, m.end, ideal=True, time_law="quintic")
    constant = cdpr.simulate_move(robot, m.start, m.end, ideal=True, time_law="constant")
    np.testing.assert_array_equal(default.desired, quintic.desired)
    # half-way in time both laws are half-way in space; a quarter in, the quintic has done 10.35 % (hand value:
    # 10 s³ - 15 s⁴ + 6 s⁵ at s = 1/4 is 0.15625 - 0.05859 + 0.00586 = 0.10352), the constant law 25 %
    k = np.searchsorted(default.t, 0.25 * default.duration)
    y0, y1 = m.start[1], m.end[1]
    assert (quintic.desired[1, k] - y0) / (y1 - y0) == pytest.approx(0.103515625, abs=1e-9)
    assert (constant.desired[1, k] - y0) / (y1 - y0) == pytest.approx(0.25, abs=1e-9)


def test_linear_drive_without_gap_reaches_the_end(robot, moves):
    m = moves["horizontal"]
    res = cdpr.simulate_move(robot, m.start, m.end, drive=cdpr.DriveParams.linear(), load=False)
    assert res.final_error < 1e-4
    # the PD lags along the path by centimetres but stays close to it
    assert res.max_tracking_error > 0.01
    assert res.max_deviation < 0.01 * res.length


def test_negative_gap_delays_the_left_motor(robot, moves):
    m = moves["vertical"]
    late_right = cdpr.simulate_move(robot, m.start, m.end, gap=0.1, ideal=True)
    late_left = cdpr.simulate_move(robot, m.start, m.end, gap=-0.1, ideal=True)
    # mirror images about the vertical axis of symmetry
    assert late_left.max_deviation == pytest.approx(late_right.max_deviation, rel=1e-9)
    i = np.argmax(late_right.deviation)
    assert np.sign(late_right.simulated[0, i] - m.start[0]) == -np.sign(late_left.simulated[0, i] - m.start[0])


def test_result_metrics_definition(robot, moves):
    m = moves["diagonal"]
    res = cdpr.simulate_move(robot, m.start, m.end, gap=0.1)
    assert res.length == pytest.approx(math.hypot(0.1, 0.1))
    assert res.max_deviation_percent == pytest.approx(100 * res.max_deviation / res.length)
    assert res.q_reference.shape == res.q_motor.shape == res.q_measured.shape == (2, res.t.size)
    # encoder angles are whole counts
    counts = res.q_measured * 4480 / (2 * math.pi)
    np.testing.assert_allclose(counts, np.round(counts), atol=1e-6)


@pytest.mark.parametrize("kwargs, match", [
    ({"duration": 0.0}, "duration"),
    ({"duration": 2.0, "gap": 3.0}, "gap"),
    ({"duration": 2.0, "settle": -1.0}, "settle"),
    ({"time_law": "cubic"}, "time_law must be one of"),
])
def test_bad_arguments_raise(robot, moves, kwargs, match):
    m = moves["vertical"]
    with pytest.raises(ValueError, match=match):
        cdpr.simulate_move(robot, m.start, m.end, **kwargs)


def test_point_outside_the_frame_raises(robot):
    with pytest.raises(ValueError, match="end"):
        cdpr.simulate_move(robot, (0.6, 0.1), (0.6, 0.5))


def test_stretch_share(robot, moves):
    res = cdpr.simulate_move(robot, *(moves["horizontal"].start, moves["horizontal"].end))
    share = cdpr.motion.stretch_share(robot, res)
    assert share.max_deviation == res.max_deviation
    np.testing.assert_array_equal(share.simulated, res.simulated)
    assert share.stretch_alone > 0 and 0 < share.stretch_share < 1
    assert share.stretch_displacement >= share.stretch_alone
    vertical = cdpr.simulate_move(robot, moves["vertical"].start, moves["vertical"].end, ideal=True)
    # along the axis of symmetry the sag stays on the path
    assert cdpr.motion.stretch_share(robot, vertical).stretch_alone < 1e-12
    with pytest.raises(ValueError, match="stretch_share"):
        _ = res.max_stretched_deviation


def test_move_result_percentages_and_drum_travel(robot, moves):
    """End-point error in % of the length, and each drum's travel: |ΔL| / r between the ends (eq. 2)."""
    m = moves["diagonal"]
    res = cdpr.simulate_move(robot, m.start, m.end, load=False)
    assert res.final_error_percent == pytest.approx(100 * res.final_error / math.dist(m.start, m.end))
    def lengths(x, y):  # eq. 1 by hand: pulleys (0, H), (W, H) to the effector's top corners (x ∓ w/2, y + h/2)
        d = robot.frame_height - y - robot.effector_height / 2
        return np.array([math.hypot(x - robot.effector_width / 2, d),
                         math.hypot(robot.frame_width - x - robot.effector_width / 2, d)])

    l0, l1 = lengths(*m.start), lengths(*m.end)
    # the diagonal move winds the right cable in and the left one out, both monotonically: travel = |ΔL| / r
    np.testing.assert_allclose(res.drum_travel, np.abs(l1 - l0) / robot.pulley_radius, rtol=1e-12)


def test_cross_track_is_the_sideways_distance(robot, moves):
    """On the vertical move (x = const) the distance from the line is |x - x_start|; on a horizontal one |y - y0|."""
    for name, axis in (("vertical", 0), ("horizontal", 1)):
        m = moves[name]
        res = cdpr.simulate_move(robot, m.start, m.end, load=False)
        np.testing.assert_allclose(res.cross_track, np.abs(res.simulated[axis] - m.start[axis]), atol=1e-15)
        assert res.max_cross_track <= res.max_deviation + 1e-15
