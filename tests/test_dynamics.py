"""Tests of ``cdpr.sizing.dynamics``: the move's torques with the payload's inertia: is the paper's static sizing
enough? (beyond §3.1)"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

import cdpr
from cdpr.sizing.dynamics import _path_check, _static_sizing_limit
from references import CORRECTED, DEFAULT, H, W, h, r, w, worst_drop_load


def test_profile_rates_match_finite_differences_of_the_kinematics():
    """Corrected reading (derived eq. 8): the drum speeds are the time derivative of the cable lengths / r."""
    inp = replace(CORRECTED, x_final=0.2)
    prof = cdpr.size_actuators(inp, "quintic", n=4001)
    rob = inp.robot()
    q1, q2 = cdpr.joint_angles(rob, prof.x, prof.y, prof.x[0], prof.y[0])
    for i, q in enumerate((q1, q2)):
        qd = np.gradient(q, prof.t)
        assert np.abs(qd - prof.drum_speed[:, i]).max() < 1e-4 * np.abs(prof.drum_speed).max()
        qdd = np.gradient(prof.drum_speed[:, i], prof.t)
        assert np.abs(qdd[3:-3] - prof.drum_acceleration[3:-3, i]).max() < 1e-3 * np.abs(prof.drum_acceleration).max()


@pytest.mark.parametrize("law", ["constant", "quintic"])
def test_paper_reading_profile_goes_through_the_printed_eq8(law):
    """Paper reading: q̇ = 1/(r L1) [[x - w, y + h - H], [x + w - W, y + h - H]] [ẋ, ẏ] (eq. 8 as printed, by hand),
    L1 = sqrt((x - w/2)² + (H - y - h/2)²); q̈ is its time derivative (finite differences)."""
    inp = replace(DEFAULT, x_final=0.2)
    prof = cdpr.size_actuators(inp, law, n=4001)
    vx, vy = np.gradient(prof.x, prof.t), np.gradient(prof.y, prof.t)
    l1 = np.hypot(prof.x - w / 2, H - prof.y - h / 2) * r
    qd = np.stack([((prof.x - w) * vx + (prof.y + h - H) * vy) / l1,
                   ((prof.x + w - W) * vx + (prof.y + h - H) * vy) / l1], axis=-1)
    assert np.abs(qd - prof.drum_speed)[2:-2].max() < 1e-5 * np.abs(prof.drum_speed).max()
    qdd = np.gradient(prof.drum_speed, prof.t, axis=0)
    assert np.abs(qdd - prof.drum_acceleration)[3:-3].max() < 1e-3 * np.abs(prof.drum_acceleration).max()
    assert np.abs(prof.drum_speed).max() == pytest.approx(cdpr.size_actuators(inp, law).speed, rel=1e-3)


@pytest.mark.parametrize("inp, y0, printed", [(DEFAULT, 0.0, True), (CORRECTED, h / 2, False)],
                         ids=["paper", "corrected"])
def test_along_path_load_against_the_closed_form(inp, y0, printed):
    motor = cdpr.MotorSpec.from_paper()
    lift, drop = (_path_check(inp, motor, direction=d) for d in ("reverse", "forward"))
    assert lift.quadrant == "motoring" and drop.quadrant == "braking"
    assert lift.load == pytest.approx(worst_drop_load(y0, printed, which=0), rel=1e-5)
    assert drop.load == pytest.approx(worst_drop_load(y0, printed, which=1), rel=1e-5)
    assert _path_check(inp, motor).load == lift.load  # "both": the worse of the two
    # The corner (workspace peak torque with the move's peak speed) bounds the lift from above.
    assert cdpr.size_actuators(inp).corner_check(motor, "motoring").load > lift.load


def test_along_path_referee_values():
    """The referee's numbers at k = 1.42 (paper placement): 0.996 with the printed eq. 8 (the paper reading)."""
    assert worst_drop_load(0.0, True) == pytest.approx(0.996, abs=5e-4)
    assert worst_drop_load(0.0, False) == pytest.approx(1.005, abs=5e-4)
    assert _path_check().load == pytest.approx(0.996, abs=5e-4)


def test_along_path_direction_is_validated():
    with pytest.raises(ValueError, match="direction"):
        _path_check(direction="sideways")


def test_dynamic_tension_is_newton():
    inp = replace(DEFAULT, x_final=0.1, y_final=0.25, move_time=0.6)
    prof = cdpr.size_actuators(inp, "quintic", n=301)
    rob = inp.robot()
    a, b, d = rob.cable_geometry(prof.x, prof.y)
    ul = np.stack([-a, d]) / np.hypot(a, d)
    ur = np.stack([b, d]) / np.hypot(b, d)
    force = ul * prof.tension[:, 0] + ur * prof.tension[:, 1] - [[0.0], [inp.payload * 9.81]]
    _, _, acc = cdpr.quintic(0.0, 1.0, inp.move_time, prof.t)
    dp = np.array(inp.move(rob))
    expected = inp.payload * (dp[1] - dp[0])[:, None] * acc
    np.testing.assert_allclose(force, expected, atol=1e-9)


def test_rotor_inertia_adds_minus_j_qddot():
    p0 = cdpr.size_actuators(time_law="quintic", rotor_inertia=0.0)
    p1 = cdpr.size_actuators(time_law="quintic", rotor_inertia=0.01)
    np.testing.assert_allclose(p1.drum_torque, p0.drum_torque - 0.01 * p0.drum_acceleration)


def test_long_moves_converge_to_static_and_short_ones_slacken():
    study = cdpr.sizing.dynamic_sizing(move_times=[50.0, 0.2])
    assert study.dynamic_torque[0] == pytest.approx(study.move_static_torque[0], rel=1e-3)
    assert study.min_tension[1] < study.min_tension_required
    assert study.static_enough.tolist() == [True, False]


def test_static_sizing_limit_is_the_slack_time_of_the_vertical_drop():
    t_ok = cdpr.sizing.dynamic_sizing().limit
    # Quintic drop of 0.2 m: the peak downward acceleration 10/sqrt(3)·0.2/T² must leave f·g of the weight.
    assert 0.3 < t_ok < 0.4
    assert cdpr.sizing.dynamic_sizing(move_times=[t_ok * 1.01, t_ok * 0.99]).static_enough.tolist() == [True, False]


def test_horizontal_move_at_the_top_needs_more_than_static_when_fast():
    top = replace(DEFAULT, x_initial=0.35, x_final=0.55, y_initial=0.3, y_final=0.3)
    fast = cdpr.sizing.dynamic_sizing(top, [0.5])
    assert fast.dynamic_torque[0] > fast.static_torque and fast.dynamic_excess[0] > 0
    assert cdpr.sizing.dynamic_sizing(top, [fast.limit * 1.01]).static_enough.all()


def test_invalid_rotor_inertia():
    with pytest.raises(ValueError, match="rotor_inertia"):
        cdpr.size_actuators(rotor_inertia=-1.0)


def test_dynamic_sizing_collects_the_peaks_of_each_move_time_and_the_limit():
    inp = cdpr.SizingInput()
    study = cdpr.sizing.dynamic_sizing(inp, [0.5, 2.0], 1e-3)
    for k, tm in enumerate((0.5, 2.0)):
        prof = cdpr.size_actuators(replace(inp, move_time=tm), "quintic", rotor_inertia=1e-3)
        assert study.dynamic_torque[k] == np.abs(prof.drum_torque).max()
        assert study.move_static_torque[k] == prof.static_tension.max() * inp.pulley_radius
    assert study.static_torque == cdpr.size_actuators(inp).torque
    assert study.limit == _static_sizing_limit(inp, 1e-3)
    assert study.min_tension_required == pytest.approx(inp.min_tension_factor * inp.payload * 9.81)


def test_static_sizing_limit_raises_when_even_the_longest_move_is_too_fast():
    with pytest.raises(ValueError, match="t_hi"):
        _static_sizing_limit(cdpr.SizingInput(), t_lo=0.01, t_hi=0.05)


def test_table3_verdicts_along_the_path_and_at_the_corner():
    """Chapter 3.1's verdicts: along the path the paper reading's move passes both ways, under either time law,
    while its corner bound fails when lifting; the corrected reading fails both ways; Table 2's own point fails
    at the corner when lifting (hand: 1.3741/1.42 + 16.7119/150 > 1)."""
    motor = cdpr.MotorSpec.from_paper()
    for law in ("constant", "quintic"):
        for direction in ("forward", "reverse"):
            assert _path_check(DEFAULT, motor, law, direction).ok
            assert not _path_check(CORRECTED, motor, law, direction).ok
    assert not cdpr.size_actuators(DEFAULT).corner_check(motor, "motoring").ok
    assert 1.3741 / 1.42 + 16.7119 / 150 > 1 > 1.3741 / 1.42 - 16.7119 / 150


def test_motor_checks_gathers_the_four_conventions_by_hand():
    """Table 1's drop at constant speed: along the path it brakes (|τ|/τ_s - |ω|/ω_0), run backwards it motors
    (|τ|/τ_s + |ω|/ω_0); the corner pairs the peak torque with the peak speed; at rest the peak torque / stall."""
    motor = cdpr.MotorSpec.from_paper()
    res = cdpr.size_actuators()
    chk = cdpr.motor_checks(res, motor)
    prof = cdpr.size_actuators(res.input, "constant")
    tau, om = abs(prof.drum_torque) / motor.stall_torque, abs(prof.drum_speed) / motor.free_speed
    assert (chk["path"].load, chk["reverse"].load) == (pytest.approx((tau - om).max()),
                                                       pytest.approx((tau + om).max()))
    assert chk["path"].quadrant == "braking" and chk["reverse"].quadrant == "motoring"
    assert chk["corner"].load == pytest.approx(res.torque / motor.stall_torque + res.speed / motor.free_speed)
    assert chk["rest"].load == pytest.approx(res.torque / motor.stall_torque) and chk["rest"].speed == 0.0
    assert list(chk) == ["path", "reverse", "corner", "rest"]
    assert all(c.label for c in chk.values()) and len({c.label for c in chk.values()}) == 4
