"""Tests of ``cdpr.motion.sag``: the payload's sag as a test of the unit reading and the mechanism, and what could hold
it (ch. 4–5)."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest

import cdpr
from cdpr.motion import holding, sag
from references import study_rows


def test_thread_friction_by_hand():
    """A radial pull T on a 60° thread (flank half-angle β = 30°): the flank's normal is at β to the axis, so its
    radial component N sin β carries T and N = T / sin 30° = 2 T (not T / cos 30°, the axial-load case). Holding
    needs μ N r_t >= T r, μ >= sin β · r / r_t: 0.5 with r_t = r, 0.5 · 50 mm / 3 mm = 8.33 on a 6 mm shaft, and
    μ >= r / r_t in a plain bore (β = 90°, N = T)."""
    r = 0.05
    for beta in (math.radians(30), math.radians(14.5), math.pi / 2):
        assert holding._thread_friction_needed(r, r, beta) == pytest.approx(math.sin(beta), rel=1e-12)
    assert holding._thread_friction_needed(r, r) == pytest.approx(0.5, rel=1e-12)
    assert holding._thread_friction_needed(0.05, 0.003) == pytest.approx(0.5 * 50 / 3)
    assert holding._thread_friction_needed(0.05, 0.05, math.pi / 2) == pytest.approx(1.0)
    with pytest.raises(ValueError, match="thread_radius"):
        holding._thread_friction_needed(0.05, 0.0)
    with pytest.raises(ValueError, match="flank_half_angle"):
        holding._thread_friction_needed(0.05, 0.05, 0.0)


def test_pd_offsets_are_load_over_p_in_each_unit():
    """Issue 12: 116–255° of drum under the degree reading (load 0.49–1.07 N·m, P = 0.2964 %/°)."""
    deg = sag.pd_offsets(reading="degrees")
    lo, hi = np.degrees(deg["vertical"])
    assert lo == pytest.approx(100 * 0.489 / 1.42 / 0.2964, rel=2e-3) and hi == pytest.approx(255, abs=1)
    rpm = sag.pd_offsets(reading="rpm")
    counts = sag.pd_offsets(reading="encoder counts")
    for name, (a, b) in deg.items():
        assert rpm[name][1] == pytest.approx(6 * b) and counts[name][1] == pytest.approx(360 / 4480 * b)
        assert 0 < a <= b
    r = cdpr.table1_robot().pulley_radius  # eq. 2: cable = r × drum angle
    for name, (a, b) in sag.pd_offsets(cable=True).items():
        assert (a, b) == pytest.approx((r * deg[name][0], r * deg[name][1]))


def test_holding_study():
    """The mechanisms by hand; the back-driving hypothesis's best is the smallest worst error over λ and every start
    history, the vertical move up, lifting, sets it (≥ the 43 % of chapter 4), far above 3 %."""
    mech = holding.holding_study(n=3)
    assert mech.peak_load == pytest.approx(1.0725, abs=1e-3)
    assert mech.peak_load_percent == pytest.approx(100 * 1.0725 / 1.42, abs=0.1)  # Table 3's 1.42 N·m stall torque
    assert mech.thread_mu_largest_thread == pytest.approx(math.sin(math.pi / 6))  # 0.5: see the hand test above
    assert mech.thread_mu_shaft == pytest.approx(0.5 * cdpr.table1_robot().pulley_radius / 0.003)
    assert mech.friction.shape == mech.friction_worst.shape == (3,)
    assert mech.table4_integral_gains == (0.00034, 0.00598)
    assert mech.needed["back-driving"] is None and mech.best["back-driving"] > 10 * 3.0  # the paper's 3 %
    assert set(mech.hypotheses) == set(mech.needed) == set(mech.best) == set(mech.units) == set(mech.model_values)


def test_sag_study_consistent_counts_mix():
    """Issue 24: eq. 12 in degrees with Table 4's gains per encoder count (× 4480/360 = 12.44, N kept).

    python-control: that PD (backward Euler, D N (z - 1)/((1 + N dt) z - 1)) on c2d(17.18/(s² + 1.933 s), zoh)
    has a smallest pole damping of 0.77 (chapter 3.3.2's encoder-count row). The referee's own simulator gives the
    loaded PD moves 0.26 / 0.29 % (horizontal), 5.5 / 7.6 % (diagonal), 0.0 / 13.7 % (vertical), deviation / end;
    the vertical end is the steady offset load / P in counts, so the same as with plant and controller in counts.
    """
    f, dt = 4480 / 360, 0.01
    pd = cdpr.paper_gains()["PD"]
    z = control.tf([1, 0], [1], dt)
    c = f * pd.P + f * pd.D * pd.N * (z - 1) / ((1 + pd.N * dt) * z - 1)
    loop = control.feedback(c * control.c2d(control.tf([17.18], [1, 1.933, 0]), dt, "zoh"), 1)
    assert control.damp(loop, doprint=False)[1].min() == pytest.approx(0.77, abs=0.01)
    cases = {(k.name, k.controller): k.errors for k in study_rows(sag.sag_study()["readings"])}
    mix = cases[sag._COUNTS_ON_DEGREES, "PD"]
    referee = {"horizontal": (0.26, 0.29), "diagonal": (5.5, 7.6), "vertical": (0.0, 13.7)}
    for name, (dev, end) in referee.items():
        assert mix[name].deviation == pytest.approx(dev, abs=0.1) and mix[name].end == pytest.approx(end, abs=0.1)
    assert mix["vertical"].end == pytest.approx(cases["encoder counts", "PD"]["vertical"].end, abs=0.05)


def test_sag_readings_are_control_unit_readings_per_revolution():
    """rpm·s = 6°: 360/6 = 60 a revolution; degrees 360; encoder counts the paper's 4480 (eq. 10)."""
    assert [sag._plant_units_per_rev(r) for r in sag._READINGS] == [60.0, 360.0, 4480.0]
    assert set(sag._READINGS.values()) <= set(cdpr.control.UNIT_READINGS)
