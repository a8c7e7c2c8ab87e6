"""Tests of ``cdpr.control.unit_readings``: readings of what the paper prints without saying: the units of eq. 11-12 and
Table 4, and its discretisation."""

from __future__ import annotations

import numpy as np
import pytest

import cdpr


def test_unit_checks_only_the_degree_reading_passes_both():
    # the literal reading (rpm, rpm·s) and ours (°/s, degrees) both read the position in eq. 12's own unit
    # (factor 1): the same loop numbers, so the settling time cannot tell the readings apart ...
    same = {r.gains.structure: r for r in cdpr.control.unit_reading_study() if r.factor == 1.0}
    assert same["PD"].settling_time == pytest.approx(1.5, abs=0.03)
    # ... the free speed does: 889 rpm (5.9x Table 3) against 148 rpm
    speeds = cdpr.identification.Motor(17.18, 1.933).full_pwm_speed_readings()
    free = cdpr.PAPER.value("motor.free_speed_rpm")
    assert speeds["rpm per PWM % (eq. 10 literally)"] / free == pytest.approx(5.93, abs=0.01)
    assert speeds["°/s per PWM % (our reading)"] / free == pytest.approx(1.0, abs=0.02)


def test_unit_reading_study_only_factor_one_gives_1p5_s():
    rows = cdpr.control.unit_reading_study()
    fast = {r.reading for r in rows if r.gains.structure == "PD" and abs(r.settling_time - 1.5) < 0.05}
    assert fast == {next(iter(cdpr.control.UNIT_READINGS))}
    assert cdpr.control.UNIT_READINGS[next(iter(fast))] == 1.0
    assert [r.factor for r in rows if r.gains.structure == "PD"] == list(cdpr.control.UNIT_READINGS.values())


def test_method_study_first_command_is_the_controllers_feedthrough():
    # A unit step at k = 0 meets y = 0 (the ZOH plant has no feedthrough), so u[0] = C(z → ∞). For the PD
    # P + D N s/(s + N): backward Euler s = (z-1)/(dt z) gives P + D N/(1 + N dt); Tustin s = 2(z-1)/(dt(z+1))
    # gives P + 2 D N/(2 + N dt). Forward Euler's filter pole 1 - N dt lies outside the unit circle for N dt > 2.
    g = cdpr.paper_gains()["PD"]
    dt = 0.01
    rows = {r.method: r for r in cdpr.control.method_study(dt) if r.gains.structure == "PD"}
    assert rows["backward_euler"].command[0] == pytest.approx(g.P + g.D * g.N / (1 + g.N * dt))
    assert rows["tustin"].command[0] == pytest.approx(g.P + 2 * g.D * g.N / (2 + g.N * dt))
    assert rows["forward_euler"].filter_pole == pytest.approx(1 - g.N * dt) and g.N * dt > 2
    assert {m: r.stable for m, r in rows.items()} == {m: m != "forward_euler" for m in cdpr.control.PID_METHODS}
    assert np.abs(rows["forward_euler"].y[-1]) > 1e3
    np.testing.assert_allclose(rows["matched"].t, np.arange(0.0, 0.3, dt))


def test_degree_reading_is_the_one_consistent_with_table_3():
    readings = cdpr.paper_motor().full_pwm_speed_readings()
    free = cdpr.PAPER.value("motor.free_speed_rpm")
    close = [k for k, v in readings.items() if abs(v / free - 1) < 0.05]
    assert close == ["°/s per PWM % (our reading)"]
