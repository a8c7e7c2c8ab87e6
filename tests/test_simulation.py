"""Cartesian moves end to end (cdpr.simulation, chapter 4)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import cdpr
from cdpr import simulation as sim


@pytest.fixture(scope="module")
def robot():
    return cdpr.table1_robot()


@pytest.fixture(scope="module")
def moves(robot):
    return sim.paper_moves(robot)


def test_paper_moves_have_the_papers_lengths_and_stay_feasible(robot, moves):
    assert set(moves) == {"horizontal", "diagonal", "vertical"}
    for name, move in moves.items():
        geom = cdpr.PAPER.value(f"trajectories.{name}")
        assert move.end[0] - move.start[0] == pytest.approx(geom["dx"])
        assert move.end[1] - move.start[1] == pytest.approx(geom["dy"])
    x_lo, x_hi, y_lo, y_hi = robot.desired_workspace(0.9, 0.3)
    centre = sim.workspace_centre(robot)
    assert centre == pytest.approx((0.5 * robot.frame_width, 0.5 * (y_lo + y_hi)))
    for move in moves.values():
        for x, y in (move.start, move.end):
            assert x_lo <= x <= x_hi and y_lo <= y <= y_hi
        np.testing.assert_allclose(0.5 * (np.add(move.start, move.end)), centre, atol=1e-12)


def test_describe_move(moves):
    assert sim.describe_move(moves["horizontal"]) == "Horizontal move of 200 mm"
    assert sim.describe_move(moves["diagonal"]) == "Diagonal move of 100 mm + 100 mm"
    assert sim.describe_move(sim.Move("still", (0.5, 0.1), (0.5, 0.1))) == "Still move of 0 mm"


def test_paper_moves_refuse_an_infeasible_robot():
    narrow = cdpr.Robot(0.35, 0.6, 0.12, 0.04, 0.05)  # the horizontal move ends 15 mm from a pulley
    with pytest.raises(ValueError, match="horizontal move leaves the feasible workspace"):
        sim.paper_moves(narrow)


@pytest.mark.parametrize("name", ["horizontal", "diagonal", "vertical"])
def test_ideal_motors_round_trip_follows_the_desired_path(robot, moves, name):
    m = moves[name]
    res = sim.simulate_move(robot, m.start, m.end, ideal=True)
    assert res.max_tracking_error <= 1e-6
    assert res.max_deviation <= 1e-6
    np.testing.assert_allclose(res.desired[:, -1], m.end, atol=1e-12)


@settings(max_examples=25, deadline=None)
@given(st.floats(0.2, 1.05), st.floats(0.0, 0.3), st.floats(0.2, 1.05), st.floats(0.0, 0.3),
       st.floats(0.5, 4.0))
def test_ideal_round_trip_anywhere_in_the_desired_workspace(x0, y0, x1, y1, duration):
    robot = cdpr.table1_robot()
    res = sim.simulate_move(robot, (x0, y0), (x1, y1), duration, ideal=True, settle=0.0)
    assert res.max_tracking_error <= 1e-6


def test_linear_drive_without_mismatch_reaches_the_end(robot, moves):
    m = moves["horizontal"]
    res = sim.simulate_move(robot, m.start, m.end, drive=cdpr.DriveParams.linear(), load=False)
    assert res.final_error < 1e-4
    # the PD lags along the path by centimetres but stays close to it
    assert res.max_tracking_error > 0.01
    assert res.max_deviation < 0.01 * res.length


@pytest.mark.parametrize("name", ["horizontal", "diagonal", "vertical"])
def test_deviation_grows_with_the_mismatch(robot, moves, name):
    sweep = sim.mismatch_sweep(robot, [0.0, 0.05, 0.1, 0.15, 0.2], {name: moves[name]}, load=False)
    dev = sweep.of(name)
    assert np.all(np.diff(dev) > 0), dev
    assert dev[-1] > 3 * dev[0]


def test_negative_mismatch_delays_the_left_motor(robot, moves):
    m = moves["vertical"]
    late_right = sim.simulate_move(robot, m.start, m.end, mismatch=0.1, ideal=True)
    late_left = sim.simulate_move(robot, m.start, m.end, mismatch=-0.1, ideal=True)
    # mirror images about the vertical axis of symmetry
    assert late_left.max_deviation == pytest.approx(late_right.max_deviation, rel=1e-9)
    i = np.argmax(late_right.deviation)
    assert np.sign(late_right.simulated[0, i] - m.start[0]) == -np.sign(late_left.simulated[0, i] - m.start[0])


def test_horizontal_errs_more_than_vertical_with_mismatch(robot):
    sweep = sim.mismatch_sweep(robot, [0.2], load=False)
    pct = dict(zip(sweep.names, sweep.max_deviation_percent[:, 0], strict=True))
    assert pct["horizontal"] > pct["vertical"]


def test_path_distance_of_known_points():
    d = sim.path_distance([0.5, 0.5, -1.0, 3.0], [1.0, 0.0, 0.0, 4.0], (0.0, 0.0), (1.0, 0.0))
    np.testing.assert_allclose(d, [1.0, 0.0, 1.0, math.hypot(2.0, 4.0)])


def test_result_metrics_definition(robot, moves):
    m = moves["diagonal"]
    res = sim.simulate_move(robot, m.start, m.end, mismatch=0.1)
    assert res.length == pytest.approx(math.hypot(0.1, 0.1))
    assert res.max_deviation_percent == pytest.approx(100 * res.max_deviation / res.length)
    assert res.q_reference.shape == res.q_motor.shape == res.q_measured.shape == (2, res.t.size)
    # encoder angles are whole counts
    counts = res.q_measured * 4480 / (2 * math.pi)
    np.testing.assert_allclose(counts, np.round(counts), atol=1e-6)


@pytest.mark.parametrize("kwargs, match", [
    ({"duration": 0.0}, "duration"),
    ({"duration": 2.0, "mismatch": 3.0}, "mismatch"),
    ({"duration": 2.0, "settle": -1.0}, "settle"),
])
def test_bad_arguments_raise(robot, moves, kwargs, match):
    m = moves["vertical"]
    with pytest.raises(ValueError, match=match):
        sim.simulate_move(robot, m.start, m.end, **kwargs)


def test_point_outside_the_frame_raises(robot):
    with pytest.raises(ValueError, match="end"):
        sim.simulate_move(robot, (0.6, 0.1), (0.6, 0.5))


def test_mismatch_for_deviation_inverts_the_sweep(robot, moves):
    gap = sim.mismatch_for_deviation(3.0)
    m = moves["horizontal"]
    assert sim.simulate_move(robot, m.start, m.end, mismatch=gap).max_deviation_percent == pytest.approx(3.0, abs=0.02)
    with pytest.raises(ValueError, match="percent"):
        sim.mismatch_for_deviation(1e6)


def test_stretch_share(robot, moves):
    res = sim.simulate_move(robot, *(moves["horizontal"].start, moves["horizontal"].end))
    share = sim.stretch_share(robot, res)
    assert share.drive == pytest.approx(res.max_deviation)
    assert share.stretch > 0 and 0 < share.share < 1
    assert share.displacement >= share.stretch
    vertical = sim.simulate_move(robot, moves["vertical"].start, moves["vertical"].end, ideal=True)
    # along the axis of symmetry the sag stays on the path
    assert sim.stretch_share(robot, vertical).stretch < 1e-12


def _linear_deviation_percent(robot, move):
    """Independent reference: each drum's loop by python-control (cdpr.simulate_linear, forced_response of the
    sampled linear loop), then forward kinematics and the distance to the segment."""
    t = 0.01 * np.arange(501)
    x, _, _ = cdpr.quintic(move.start[0], move.end[0], 2.0, t)
    y, _, _ = cdpr.quintic(move.start[1], move.end[1], 2.0, t)
    l0 = np.array(cdpr.inverse_kinematics(robot, *move.start))[:, None]
    q = (np.array(cdpr.inverse_kinematics(robot, x, y)) - l0) / robot.pulley_radius
    pd, plant = cdpr.paper_controllers()["PD"], cdpr.paper_plant()
    q_sim = np.stack([cdpr.simulate_linear(pd, plant, t, np.degrees(qi)) for qi in q])
    xs, ys = cdpr.forward_kinematics(robot, *(l0 + robot.pulley_radius * np.radians(q_sim)))
    return 100 * sim.path_distance(xs, ys, move.start, move.end).max() / move.length


def test_paper_comparisons(robot, moves):
    comps = sim.paper_comparisons()
    assert len(comps) == 5
    assert all(isinstance(c, cdpr.Comparison) and c.chapter == "4" for c in comps)
    assert all(c.paper == cdpr.PAPER.value("trajectories.max_deviation_percent") for c in comps)
    matched, gap, pair, stretch, loaded = (c.ours for c in comps)
    # the full drive differs from the linear loop by its encoder counts: 1 count = 0.080° of drum, 70 µm of
    # cable, ~0.1 mm of effector at most, 0.05 % of the 200 mm move
    assert matched == pytest.approx(_linear_deviation_percent(robot, moves["horizontal"]), abs=0.05)
    assert matched < pair and matched < gap
    assert stretch > matched
    assert loaded > matched


def test_stretch_comparison_names_the_diagonal_contradiction(robot, moves):
    """The stretch row's label says what the same line does to the diagonal move, computed, not typed."""
    label = sim.paper_comparisons()[-2].quantity
    d = moves["diagonal"]
    res = sim.simulate_move(robot, d.start, d.end, load=False)
    pct = 100 * sim.stretch_share(robot, res).combined / res.length
    assert f"diagonal move at {pct:.1f} %" in label
    assert pct > cdpr.PAPER.value("trajectories.max_deviation_percent")
    assert "contradicts the paper" in label
