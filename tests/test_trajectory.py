"""Quintic rest-to-rest trajectories."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import cdpr
from cdpr.model.trajectory import _path_parameter


@settings(max_examples=30, deadline=None)
@given(q0=st.floats(-5, 5), dq=st.floats(-5, 5).filter(lambda v: abs(v) > 1e-3), T=st.floats(0.1, 10))
def test_boundary_conditions_and_peaks(q0, dq, T):
    pos, vel, acc = cdpr.quintic(q0, q0 + dq, T, np.array([0.0, T]))
    assert pos[0] == pytest.approx(q0) and pos[1] == pytest.approx(q0 + dq)
    assert np.all(vel == 0) and np.all(acc == 0)
    profile = cdpr.quintic_profile(dq, T)
    v, a = profile.peak_velocity, profile.peak_acceleration
    assert v == pytest.approx(1.875 * abs(dq) / T)
    assert a == pytest.approx(10 * np.sqrt(3) / 3 * abs(dq) / T**2)
    t = np.linspace(0, T, 2001)
    _, vv, aa = cdpr.quintic(q0, q0 + dq, T, t)
    assert np.max(np.abs(vv)) <= v * (1 + 1e-9) and np.max(np.abs(aa)) <= a * (1 + 1e-9)


def test_velocity_is_derivative_of_position():
    t = np.linspace(0, 2, 20001)
    pos, vel, acc = cdpr.quintic(0.0, 1.0, 2.0, t)
    assert np.allclose(np.gradient(pos, t)[1:-1], vel[1:-1], atol=1e-6)
    assert np.allclose(np.gradient(vel, t)[1:-1], acc[1:-1], atol=1e-3)


def test_bad_duration():
    with pytest.raises(ValueError, match="duration"):
        cdpr.quintic(0, 1, 0.0, [0.0])


@pytest.mark.parametrize("law", cdpr.model.TIME_LAWS)
def test_path_parameter_goes_from_rest_at_0_to_1_and_holds(law):
    t = np.linspace(-0.5, 2.5, 301)
    s, ds, dds = _path_parameter(2.0, t, law)
    assert s[0] == 0.0 and s[-1] == 1.0 and np.all(np.diff(s) >= 0)
    assert ds[0] == ds[-1] == 0.0 and dds[-1] == 0.0
    inside = (t > 0.1) & (t < 1.9)
    np.testing.assert_allclose(np.gradient(s, t)[inside], ds[inside], atol=2e-3)


def test_path_parameter_rejects_an_unknown_law():
    with pytest.raises(ValueError, match="time_law must be one of 'constant', 'quintic'"):
        _path_parameter(1.0, 0.5, "linear")


def test_quintic_profile_samples_the_move_and_its_rates_integrate_to_it():
    from scipy.integrate import cumulative_trapezoid

    p = cdpr.quintic_profile(2.0, 1.5, n=301)
    assert p.t[0] == 0.0 and p.t[-1] == 1.5 and p.t.size == 301
    # 10/8 - 15/16 + 6/32 = 1/2 of the move half-way, peak speed 15/8 · Δq / T there
    assert p.position[150] == pytest.approx(1.0) and p.velocity[150] == pytest.approx(15 / 8 * 2.0 / 1.5)
    np.testing.assert_allclose(cumulative_trapezoid(p.velocity, p.t, initial=0.0), p.position, atol=1e-4)
    np.testing.assert_allclose(cumulative_trapezoid(p.acceleration, p.t, initial=0.0), p.velocity, atol=2e-3)
    with pytest.raises(ValueError, match="n must be"):
        cdpr.quintic_profile(1.0, 1.0, n=1)


def test_straight_path_is_the_line_under_the_time_law():
    """Constant law: p = p0 + (p1 - p0) t/T, v = (p1 - p0)/T, a = 0; quintic, s = t/T, the rest-to-rest
    polynomial p0 + Δ (10 s³ - 15 s⁴ + 6 s⁵), v = Δ/T (30 s² - 60 s³ + 30 s⁴), a = Δ/T² (60 s - 180 s² + 120 s³)."""
    t = np.array([0.0, 0.5, 2.0])
    pos, vel, acc = cdpr.model.straight_path((0.1, 0.3), (0.5, 0.1), 2.0, t)
    np.testing.assert_allclose(pos, [[0.1, 0.2, 0.5], [0.3, 0.25, 0.1]], rtol=1e-12)
    np.testing.assert_allclose(vel, [[0.2] * 3, [-0.1] * 3], rtol=1e-12)
    assert not acc.any()
    pos, vel, acc = cdpr.model.straight_path((0.1, 0.3), (0.5, 0.1), 2.0, t, "quintic")
    s = t / 2.0
    for row, (q0, q1) in enumerate(((0.1, 0.5), (0.3, 0.1))):
        dq = q1 - q0
        want = (q0 + dq * (10 * s**3 - 15 * s**4 + 6 * s**5), dq / 2.0 * (30 * s**2 - 60 * s**3 + 30 * s**4),
                dq / 4.0 * (60 * s - 180 * s**2 + 120 * s**3))
        for got, w in zip((pos, vel, acc), want, strict=True):
            np.testing.assert_allclose(got[row], w, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(pos[:, 1], [0.1 + 0.4 * 0.103515625, 0.3 - 0.2 * 0.103515625])  # s = 1/4 by hand


def test_straight_path_rejects_a_point_that_is_not_2d():
    with pytest.raises(ValueError, match="start and end"):
        cdpr.model.straight_path((0.0, 0.0, 0.0), (1.0, 1.0), 1.0, 0.5)
