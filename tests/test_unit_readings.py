"""Tests of ``cdpr.control.unit_readings``: readings of what the paper prints without saying: the units of eq. 11-12 and
Table 4, and its discretisation."""

from __future__ import annotations

import numpy as np
import pytest

import cdpr


def test_unit_checks_only_the_degree_reading_passes_both():
    literal, ours = cdpr.control.unit_system_checks()
    # same loop numbers, so the settling time cannot tell the readings apart ...
    assert literal.settling_times == ours.settling_times
    assert ours.settling_times["PD"] == pytest.approx(1.5, abs=0.03)
    # ... the free speed does: 889 rpm (5.9x Table 3) against 148 rpm
    assert literal.free_speed_ratio == pytest.approx(5.93, abs=0.01)
    assert ours.free_speed_ratio == pytest.approx(1.0, abs=0.02)


def test_unit_reading_study_only_factor_one_gives_1p5_s():
    rows = cdpr.control.unit_reading_study()
    fast = {r.reading for r in rows if r.controller == "PD" and abs(r.settling_time - 1.5) < 0.05}
    assert fast == {next(iter(cdpr.control.UNIT_READINGS))}
    assert cdpr.control.UNIT_READINGS[next(iter(fast))] == 1.0
    assert [r.factor for r in rows if r.controller == "PD"] == list(cdpr.control.UNIT_READINGS.values())


def test_method_steps_first_command_is_the_controllers_feedthrough():
    # A unit step at k = 0 meets y = 0 (the ZOH plant has no feedthrough), so u[0] = C(z → ∞). For the PD
    # P + D N s/(s + N): backward Euler s = (z-1)/(dt z) gives P + D N/(1 + N dt); Tustin s = 2(z-1)/(dt(z+1))
    # gives P + 2 D N/(2 + N dt). Forward Euler's filter pole 1 - N dt lies outside the unit circle for N dt > 2.
    g = cdpr.paper_gains()["PD"]
    dt = 0.01
    steps = cdpr.control.method_steps(g, cdpr.paper_motor().position_tf, dt=dt)
    assert steps.commands["backward_euler"][0] == pytest.approx(g.P + g.D * g.N / (1 + g.N * dt))
    assert steps.commands["tustin"][0] == pytest.approx(g.P + 2 * g.D * g.N / (2 + g.N * dt))
    assert steps.filter_product == pytest.approx(g.N * dt) and g.N * dt > 2
    assert steps.stable == {m: m != "forward_euler" for m in cdpr.control.PID_METHODS}
    assert np.abs(steps.positions["forward_euler"][-1]) > 1e3


def test_degree_reading_is_the_one_consistent_with_table_3():
    readings = cdpr.control.full_pwm_speed_readings(cdpr.PAPER.value("identification.velocity_tf_gain"),
                                            cdpr.PAPER.value("identification.velocity_tf_pole"))
    free = cdpr.PAPER.value("motor.free_speed_rpm")
    close = [k for k, v in readings.items() if abs(v / free - 1) < 0.05]
    assert close == ["°/s per PWM % (our reading)"]
