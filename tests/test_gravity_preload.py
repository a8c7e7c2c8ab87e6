"""Chapter 4's discussion of the paper's second reason (gravity in horizontal moves) and of the stretch table's
vertical row, against the closed-form tensions (2.2a) and hand values."""

import math

import numpy as np
import pytest

import cdpr
from cdpr.motion import budget
from cdpr.sizing.dynamics import _path_check
from references import CORR_TAU

ROBOT = cdpr.table1_robot()
MOVES = cdpr.paper_moves(ROBOT)


def _hand_load_range(move, mass=1.0, n=201):
    """Both drums' static loads along the segment by (2.2a): T_left = m g b L1 / (d (W - w)), T_right = m g a L3 /
    (d (W - w)), a = x - w/2, b = W - x - w/2, d = H - y - h/2, times the drum radius."""
    s = np.linspace(0.0, 1.0, n)
    x = move.start[0] + s * (move.end[0] - move.start[0])
    y = move.start[1] + s * (move.end[1] - move.start[1])
    w, h, big_w, big_h = ROBOT.effector_width, ROBOT.effector_height, ROBOT.frame_width, ROBOT.frame_height
    a, b, d = x - w / 2, big_w - x - w / 2, big_h - y - h / 2
    left = mass * cdpr.model.GRAVITY * b * np.hypot(a, d) / (d * (big_w - w))
    right = mass * cdpr.model.GRAVITY * a * np.hypot(b, d) / (d * (big_w - w))
    tau = ROBOT.pulley_radius * np.concatenate([left, right])
    return tau.min(), tau.max()


def test_drum_load_range_is_the_closed_form_and_gravity_changes_the_vertical_load_most():
    """The horizontal load changes least along its move, the vertical one most (more than doubling): the ranking
    chapter 4 states, from (2.2a) by hand."""
    ranges = budget._load_range(ROBOT, 1.0)
    change = {}
    for name, move in MOVES.items():
        lo, hi = _hand_load_range(move)
        assert ranges[name] == pytest.approx((lo, hi), rel=1e-9)
        change[name] = (hi - lo) / lo
    assert change["horizontal"] < change["diagonal"] < change["vertical"]
    assert ranges["vertical"][1] > 2 * ranges["vertical"][0]
    assert change["horizontal"] < 0.1


def test_the_gravity_preload_never_reverses_along_the_loaded_moves():
    """Backlash stays closed: every drum's load (gravity plus m a along the simulated loaded move) keeps its sign
    and stays within 5 % of the static range's ends, by hand: m a is at most 3 % of m g on these moves."""
    for name, move in MOVES.items():
        res = cdpr.simulate_move(ROBOT, move.start, move.end)
        lo, hi = _hand_load_range(move)
        assert res.load_torque.min() > 0.95 * lo > 0
        assert res.load_torque.max() < 1.05 * hi, name


def test_holding_current_and_heat_by_hand():
    """Table 3: k_t = 1.42 N·m / 5 A = 0.284 N·m/A, R = 12 V / 5 A = 2.4 Ω; holding 1.0725 N·m takes
    1.0725 / 0.284 = 3.776 A and 2.4 × 3.776² = 34.2 W."""
    motor = cdpr.identification.MotorParams.from_datasheet()
    assert motor.holding_current(1.0725) == pytest.approx(1.0725 / 0.284, rel=1e-12)
    assert motor.holding_current(-1.0725) == pytest.approx(3.7764, abs=1e-4)
    assert motor.holding_power(1.0725) == pytest.approx(2.4 * (1.0725 / 0.284) ** 2, rel=1e-12)
    assert motor.holding_power(budget._load_range(ROBOT, 1.0)["vertical"][1]) == pytest.approx(34.2, abs=0.1)
    with pytest.raises(ValueError, match="torque"):
        motor.holding_current(math.nan)


def test_the_vertical_stretch_row_both_is_below_drive_alone_because_the_sag_is_along_the_axis():
    """Chapter 4's stretch table: the vertical move's drive alone deviates only by overshooting its end point (the
    hand distance to the segment of points on its axis: how far beyond the end), and with the stretch it stops
    short of the end on the axis, where the deviation is zero, while the sag moves it centimetres along the path."""
    move = MOVES["vertical"]
    res = cdpr.simulate_move(ROBOT, move.start, move.end, load=False)
    x, y = res.simulated
    beyond = np.maximum(y - move.end[1], 0.0)
    hand = np.hypot(x - move.end[0], beyond).max()
    share = cdpr.motion.stretch_share(ROBOT, res)
    assert share.max_deviation == pytest.approx(max(hand, np.abs(x - move.end[0]).max()), rel=1e-6)
    assert share.max_stretched_deviation < 1e-9 < share.max_deviation
    assert share.stretch_displacement > 0.01


def test_braking_past_stall_needs_more_than_the_stall_current():
    """Chapter 3.1's caveat: on the braking side the line allows τ_s (1 + |ω|/ω_0) (closed form), and with torque
    = k i through the stall point (5 A at 1.42 N·m) that takes 5 (1 + |ω|/ω_0) A > 5 A; the corrected reading's
    hand static torque (references.CORR_TAU, above the stall torque) needs more than 5 A just to hold."""
    motor, datasheet = cdpr.MotorSpec.from_paper(), cdpr.identification.MotorParams.from_datasheet()
    drop = _path_check(cdpr.SizingInput(), motor, "constant", "forward")
    assert drop.quadrant == "braking"
    omega_0 = 150 * 2 * math.pi / 60
    assert drop.torque_available == pytest.approx(1.42 * (1 + abs(drop.speed) / omega_0), rel=1e-9)
    assert datasheet.holding_current(drop.torque_available) == pytest.approx(5 * (1 + abs(drop.speed) / omega_0))
    assert datasheet.holding_current(CORR_TAU) == pytest.approx(5 * CORR_TAU / 1.42) and CORR_TAU > 1.42
