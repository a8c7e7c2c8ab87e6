"""Tests of ``cdpr.sizing.torque_speed``: A DC gearmotor's torque–speed line and the check of required operating points
against it (paper §3.2)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import cdpr
from references import CORR_RPM, CORR_TAU, CORRECTED, DEFAULT, PAPER_RPM, PAPER_TAU, H, W, g, h, r, w


def test_paper_motor_from_table3():
    m = cdpr.MotorSpec.from_paper()
    assert m.stall_torque == cdpr.PAPER.value("motor.stall_torque")
    assert m.free_speed == pytest.approx(150 * 2 * math.pi / 60)
    assert m.max_power == pytest.approx(m.stall_torque * m.free_speed / 4)


def test_motor_line_margins_motoring():
    m = cdpr.MotorSpec(2.0, 10.0)
    chk = cdpr.sizing.motor_check(m, 1.0, 2.0)  # τ·ω > 0: 1/2 + 2/10 = 0.7
    assert chk.quadrant == "motoring" and chk.ok and chk.load == pytest.approx(0.7)
    assert chk.torque_available == pytest.approx(1.6) and chk.torque_margin == pytest.approx(0.6)
    assert chk.speed_available == pytest.approx(5.0) and chk.speed_margin == pytest.approx(1.5)
    over = cdpr.sizing.motor_check(m, [0.5, 1.9], [1.0, 1.0])
    assert not over.ok and over.torque == 1.9 and over.torque_margin < 0
    assert cdpr.sizing.motor_check(m, -1.0, -2.0).load == pytest.approx(0.7)  # the other motoring quadrant


def test_motor_line_margins_braking():
    m = cdpr.MotorSpec(2.0, 10.0)
    chk = cdpr.sizing.motor_check(m, 1.0, -2.0)  # τ·ω < 0: 1/2 - 2/10 = 0.3, available 2 (1 + 2/10) = 2.4
    assert chk.quadrant == "braking" and chk.ok and chk.load == pytest.approx(0.3)
    assert chk.torque_available == pytest.approx(2.4) and chk.torque_margin == pytest.approx(1.4)
    assert chk.speed_available == math.inf
    # Above stall: held while braking fast enough, not at rest nor while motoring.
    assert cdpr.sizing.motor_check(m, 2.3, -2.0).ok  # 1.15 - 0.2 = 0.95
    assert not cdpr.sizing.motor_check(m, 2.3, -1.0).ok  # 1.15 - 0.1 = 1.05
    assert not cdpr.sizing.motor_check(m, 2.3, 0.0).ok and cdpr.sizing.motor_check(m, 2.3, 0.0).quadrant == "motoring"
    worst = cdpr.sizing.motor_check(m, [1.0, 1.0], [-2.0, 2.0])
    assert worst.quadrant == "motoring" and worst.speed == 2.0


def test_braking_line_is_the_dc_motor_back_driven():
    """First principles: V = R i + k ω, τ = k i. Back-driven (ω < 0 against τ) the back-EMF adds to V."""
    volts, ohms, k = 12.0, 2.4, 0.5  # τ_s = k V / R = 2.5 N·m, ω_0 = V / k = 24 rad/s
    m = cdpr.MotorSpec(k * volts / ohms, volts / k)
    for om in (0.0, 3.0, 12.0, 30.0):
        assert m.available_torque(om, "braking") == pytest.approx(k * (volts + k * om) / ohms)
        assert m.available_torque(om, "motoring") == pytest.approx(max(k * (volts - k * om) / ohms, 0.0))
    with pytest.raises(ValueError, match="quadrant"):
        m.available_torque(1.0, "regenerating")


def test_table3_verdicts_under_both_readings():
    """Hand values: τ_s = 1.42 N·m, ω_0 = 150 rpm; load = τ/τ_s ± ω/ω_0 (braking −, motoring +)."""
    motor = cdpr.MotorSpec.from_paper()
    for inp, tau, rpm, braking_ok in ((DEFAULT, PAPER_TAU, PAPER_RPM, True), (CORRECTED, CORR_TAU, CORR_RPM, False)):
        res = cdpr.size_actuators(inp)
        brake, motor_q = res.corner_check(motor), res.corner_check(motor, "motoring")
        assert brake.quadrant == "braking"  # the drop pays cable out under the holding torque
        assert brake.load == pytest.approx(tau / 1.42 - rpm / 150, rel=1e-9) and brake.ok is braking_ok
        assert motor_q.load == pytest.approx(tau / 1.42 + rpm / 150, rel=1e-9) and not motor_q.ok
    assert PAPER_TAU / 1.42 - 1 == pytest.approx(-0.0407, abs=1e-4)  # paper reading: 4.1 % below stall
    assert CORR_TAU / 1.42 - 1 == pytest.approx(0.1757, abs=1e-4)  # corrected: 17.6 % above stall
    assert 1 - 1.42 / CORR_TAU == pytest.approx(0.1494, abs=1e-4)  # i.e. stall 14.9 % below it
    with pytest.raises(ValueError, match="quadrant"):
        cdpr.size_actuators().corner_check(motor, "idle")


def test_paper_motor_along_the_move():
    m = cdpr.MotorSpec.from_paper()
    prof = cdpr.size_actuators(CORRECTED, time_law="quintic")
    # Drum torque pulls in, speed counts paying out: pass -speed for one common sense of rotation.
    path = cdpr.sizing.motor_check(m, prof.drum_torque, -prof.drum_speed)
    np.testing.assert_array_equal(prof.winding_speed, -prof.drum_speed)  # + reels in: the sense the torque pulls
    assert not path.ok and path.speed == 0.0  # at rest at the start of the drop, at the top: 1.669 > 1.42
    # At rest at (W/2, h/2 + 0.3) the quintic has no acceleration: static, each side m g sqrt(a² + d²) / (2 d) · r
    # with a = (W - w)/2, d = H - 0.32 - h/2 (the symmetric case of peak_torque's balance).
    a, d = (W - w) / 2, H - 0.32 - h / 2
    at_rest = 1.0 * g * math.hypot(a, d) / (2 * d) * r  # 1 kg
    np.testing.assert_allclose(prof.drum_torque[0], at_rest, rtol=1e-9)
    assert path.load == pytest.approx(at_rest / 1.42, rel=1e-9)


@pytest.mark.parametrize("kwargs,name", [({"stall_torque": 0.0, "free_speed": 1.0}, "stall_torque"),
                                         ({"stall_torque": 1.0, "free_speed": -1.0}, "free_speed")])
def test_invalid_motor(kwargs, name):
    with pytest.raises(ValueError, match=name):
        cdpr.MotorSpec(**kwargs)


def test_motor_check_rejects_nan():
    with pytest.raises(ValueError, match="finite"):
        cdpr.sizing.motor_check(cdpr.MotorSpec(1.0, 1.0), math.nan, 0.0)


def test_stall_share_and_dynamic_excess_by_hand():
    motor = cdpr.MotorSpec(2.0, 10.0)
    assert motor.stall_share(-0.5) == 0.25
    np.testing.assert_allclose(motor.stall_share([1.0, 3.0]), [0.5, 1.5])
    ds = cdpr.sizing.DynamicSizingStudy(np.array([1.0, 2.0]), 2.0, np.array([1.5, 1.5]), np.array([2.5, 1.8]),
                                        np.array([3.0, 0.5]), 1.0, 0.3, 0.0)
    np.testing.assert_allclose(ds.dynamic_excess, [0.25, -0.1])
    assert ds.static_enough.tolist() == [False, False]


def test_stall_shortfall_percent_by_hand():
    motor = cdpr.MotorSpec.from_paper()
    stall = motor.stall_torque
    assert motor.stall_shortfall_percent(1.25 * stall) == pytest.approx(20.0)  # 1 - 1/1.25
    assert motor.stall_shortfall_percent(-0.5 * stall) == pytest.approx(-100.0)
