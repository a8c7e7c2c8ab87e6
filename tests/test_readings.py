"""Tests of ``cdpr.sizing.readings``: the candidate readings of how the paper's program gets Table 2 (paper §3.1), side
by side."""

from __future__ import annotations

import numpy as np
import pytest

import cdpr
from references import (
    CORR_RPM,
    CORR_TAU,
    CORRECTED,
    DEFAULT,
    PAPER_RPM,
    PAPER_TAU,
    H,
    W,
    g,
    h,
    m,
    peak_speed_rpm,
    r,
    w,
)


def test_readings_paper_first_and_each_matches_its_closed_form():
    rd = {x.name: x for x in cdpr.table2_readings()}
    assert list(rd)[:2] == ["paper", "corrected"]
    assert (rd["paper"].torque, rd["paper"].speed_rpm) == pytest.approx((PAPER_TAU, PAPER_RPM), rel=1e-9)
    assert (rd["corrected"].torque, rd["corrected"].speed_rpm) == pytest.approx((CORR_TAU, CORR_RPM), rel=1e-9)
    # The paper reading's two halves apart: placement and eq. 8 swapped.
    assert rd["floor-line"].speed_rpm == pytest.approx(peak_speed_rpm(0.0, printed=False), rel=1e-9)
    assert rd["printed-inside"].speed_rpm == pytest.approx(peak_speed_rpm(h / 2, printed=True), rel=1e-9)
    assert rd["floor-line"].torque == rd["paper"].torque and rd["printed-inside"].torque == rd["corrected"].torque
    assert rd["tension-plus-min"].torque == pytest.approx(CORR_TAU + 0.1 * m * g * r, rel=1e-9)
    assert rd["frame-xy"].speed > rd["corrected"].speed
    assert rd["start-point"].torque <= rd["corrected"].torque
    # Quintic drop (T = 1 s, σ = 10 s³ - 15 s⁴ + 6 s⁵): derived eq. 8 at x = W/2 on a dense grid of the law by hand
    s = np.linspace(0.0, 1.0, 200_001)
    d = H - (h / 2 + 0.3 - 0.2 * (10 * s**3 - 15 * s**4 + 6 * s**5)) - h / 2
    rate = d * 0.2 * (30 * s**2 - 60 * s**3 + 30 * s**4) / (np.hypot(W / 2 - w / 2, d) * r)
    assert rd["quintic"].speed == pytest.approx(rate.max(), rel=1e-4)  # the package samples the move coarser


def test_the_readings_ignore_the_inputs_own_reading():
    a = [(x.name, x.torque, x.speed) for x in cdpr.table2_readings(DEFAULT)]
    assert a == [(x.name, x.torque, x.speed) for x in cdpr.table2_readings(CORRECTED)]


def test_residual_closers_against_the_proportionalities():
    """Torque ∝ m g r and speed ∝ 1/(r T) (the closed forms of references.py): each closing value by hand."""
    tau_p, rpm_p = cdpr.PAPER.value("sizing_output.torque"), cdpr.PAPER.value("sizing_output.speed_rpm")
    ratio_t, ratio_w = tau_p / PAPER_TAU, PAPER_RPM / rpm_p
    expected = {("effector mass added to the payload", "torque"): m * (ratio_t - 1),
                ("gravity g", "torque"): g * ratio_t, ("pulley radius", "torque"): r * ratio_t,
                ("pulley radius", "speed"): r * ratio_w, ("move time", "speed"): 1.0 * ratio_w}
    closers = cdpr.sizing.table2_residual_closers()
    assert {(c.name, c.closes): c.value for c in closers} == pytest.approx(expected, rel=1e-7)
    assert 0.008 < expected["effector mass added to the payload", "torque"] < 0.010  # about 9 g
    for c in closers:
        assert getattr(c, "speed_rpm" if c.closes == "speed" else "torque") == pytest.approx(
            rpm_p if c.closes == "speed" else tau_p, rel=1e-9)
    # No single change closes both: the radius trades one residual for the other.
    by = {(c.name, c.closes): c for c in closers}
    assert by["pulley radius", "torque"].speed_rpm / rpm_p - 1 < -0.01
    assert by["effector mass added to the payload", "torque"].speed_rpm == pytest.approx(PAPER_RPM, rel=1e-9)
