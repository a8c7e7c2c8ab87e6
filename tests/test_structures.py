"""Tests of ``cdpr.identification.structures``: model structures beyond the paper's one pole and no zero (chapter
3.3.1's "What does one pole cost?")."""

from __future__ import annotations

import control
import numpy as np
import pytest

import cdpr
from references import T, known_first_order, scipy_samples


@pytest.mark.parametrize("measurement", cdpr.identification.MEASUREMENTS)
@pytest.mark.parametrize("p2", [60.0, 2.0 + 1e-9, 3.0, 1e6])
def test_second_order_model_simulates_as_scipy(staircase, measurement, p2):
    """The partial-fraction response (and its near-double-pole fallback) against scipy's lsim."""
    t, u = staircase
    m = cdpr.identification.FitResult(8.9 * 2.0, 2.0, 0.0, {}, T, measurement, second_pole=p2)
    assert m.order == 2 and m.dc_gain == 8.9
    ref = scipy_samples([8.9 * 2.0 * p2], [1.0, 2.0 + p2, 2.0 * p2], t, u, measurement)
    np.testing.assert_allclose(m.simulate(u), ref, atol=1e-7 * np.abs(ref).max())


@pytest.mark.parametrize("measurement", cdpr.identification.MEASUREMENTS)
def test_noise_free_second_order_is_recovered(staircase, measurement):
    t, u = staircase
    y = scipy_samples([7.0 * 2.0 * 25.0], [1.0, 27.0, 50.0], t, u, measurement)
    m = cdpr.identification.identify_second_order(t, u, y, measurement=measurement)
    assert (m.dc_gain, m.pole, m.second_pole) == pytest.approx((7.0, 2.0, 25.0), rel=1e-5)
    assert m.fit_percent == pytest.approx(100.0, abs=1e-4)


def test_richer_models_fit_at_least_as_well(shipped, shipped_fit):
    est = shipped.estimation()
    args = (est.time, est.pwm_percent, est.speed_deg_s)
    dead = cdpr.identify_first_order(*args, max_delay=0.5)
    second = cdpr.identification.identify_second_order(*args)
    assert dead.fit_percent >= shipped_fit.fit_percent - 1e-6
    assert second.fit_percent >= shipped_fit.fit_percent - 1e-6
    assert 0.0 <= dead.delay < 0.05
    assert second.second_pole > 5 * second.pole
    assert second.tf.dcgain() == pytest.approx(second.dc_gain)


def test_dead_time_parameters_include_the_delay():
    m = cdpr.identify_first_order(*known_first_order(5), measurement="instantaneous", max_delay=0.5)
    assert isinstance(m, cdpr.identification.FitResult) and m.delay is not None and m.order == 1
    assert list(cdpr.identify_first_order(*known_first_order(5)).values) == ["gain", "pole"]
    p = m.values
    assert list(p) == ["gain", "pole", "delay"] and m.units["delay"] == "s" and m.labels["delay"] == "Dead time"
    assert p["delay"] == pytest.approx(0.05, abs=1e-4)  # five samples of 0.01 s
    assert p["gain"] == pytest.approx(12.0, rel=1e-3) and p["pole"] == pytest.approx(3.0, rel=1e-3)
    assert str(m) == f"K = {m.gain:.2f}, p = {m.pole:.3f} 1/s, delay {m.delay * 1e3:.1f} ms"
    assert str(m).endswith("delay 50.0 ms")


def test_second_order_parameters_are_the_fitted_poles_and_gain():
    t = np.arange(400) * 0.01
    u = np.where(t < 2.0, 50.0, 20.0)
    known = control.tf([2.0 * 3.0 * 40.0], [1.0, 43.0, 120.0])  # steady gain 2, poles 3 and 40 1/s
    y = control.forced_response(control.c2d(known, 0.01), t, u).outputs
    m = cdpr.identification.identify_second_order(t, u, y, measurement="instantaneous")
    p = m.values
    assert list(p) == ["dc_gain", "pole", "second_pole"]
    assert [p[k] for k in p] == pytest.approx([2.0, 3.0, 40.0], rel=1e-4)
    assert str(m) == "poles 3.000 and 40 1/s, steady gain 2.000"
