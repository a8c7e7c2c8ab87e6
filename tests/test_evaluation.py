"""Eq. 13 (ITAE), eq. 14 (relative error) and the pattern signal."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import cdpr


def test_itae_constant_error_is_t_squared_over_two():
    t = np.linspace(0, 4, 401)
    assert cdpr.itae(t, np.full_like(t, 1.5), np.zeros_like(t)) == pytest.approx(1.5 * 16 / 2, rel=1e-12)


def test_itae_linear_error_converges_to_t_cubed_over_three():
    t = np.linspace(0, 3, 30001)
    assert cdpr.itae(t, t, np.zeros_like(t)) == pytest.approx(9.0, rel=1e-7)


@settings(max_examples=30, deadline=None)
@given(c=st.floats(-0.9, 0.9), a=st.floats(0.1, 100))
def test_relative_error_of_scaled_output(c, a):
    t = np.linspace(0, 10, 501)
    r = a * (1 + t)
    assert cdpr.relative_error((1 + c) * r, r) == pytest.approx(100 * abs(c), rel=1e-9, abs=1e-9)


def test_relative_error_leaves_out_zero_reference():
    r = np.array([0.0, 1.0, 2.0, 0.0])
    y = np.array([5.0, 1.1, 2.2, -3.0])
    assert cdpr.relative_error(y, r) == pytest.approx(10.0)
    assert cdpr.relative_error(y, r, floor=0.0) == pytest.approx(10.0)
    # floor: 1 is at half of max|r|; floor 0.6 keeps only r = 2
    assert cdpr.relative_error(np.array([0, 1.5, 2.2, 0]), r, floor=0.6) == pytest.approx(10.0)
    with pytest.raises(ValueError, match="non-zero divisor"):
        cdpr.relative_error(y, np.zeros(4))


def test_mismatched_lengths_raise():
    with pytest.raises(ValueError, match="same shape"):
        cdpr.relative_error(np.ones(3), np.ones(4))
    with pytest.raises(ValueError, match="same shape"):
        cdpr.itae(np.arange(3.0), np.ones(3), np.ones(4))
    with pytest.raises(ValueError, match="^t must"):
        cdpr.itae(np.arange(4.0), np.ones(3), np.ones(3))
    with pytest.raises(ValueError, match="floor"):
        cdpr.relative_error(np.ones(3), np.ones(3), floor=1.0)


def test_pattern_signal_segments():
    p = cdpr.control.pattern_signal(0.01, amplitude=30.0)
    assert p.t[-1] == pytest.approx(30.0) and np.allclose(np.diff(p.t), 0.01)
    at = {tt: p.r[int(round(tt / 0.01))] for tt in (1.0, 4.5, 14.5, 19.5, 24.0, 28.0)}
    assert at[1.0] == 0.0
    assert at[4.5] == pytest.approx(30.0 * math.sin(2 * math.pi * 0.25))
    assert at[14.5] == pytest.approx(15.0) and at[19.5] == pytest.approx(15.0)
    assert at[24.0] == 30.0 and at[28.0] == 0.0
    assert [s[:3] for s in p.step_times()] == [(22.0, 0.0, 30.0), (26.0, 30.0, 0.0)]
    with pytest.raises(ValueError, match="amplitude"):
        cdpr.control.pattern_signal(amplitude=-1)
    with pytest.raises(ValueError, match="dt"):
        cdpr.control.pattern_signal(dt=0)


def test_simulated_table5_ranks_pd_first():
    perf = cdpr.evaluate_controllers(cdpr.paper_controllers(), cdpr.paper_motor().position_tf)
    assert list(perf.itae) == list(perf.relative_error) == ["PID", "PI", "PD"]
    assert perf.t.size == perf.r.size == 3001 and perf.amplitude == 180.0
    assert cdpr.control.ranking(perf)[0] == "PD"
    assert cdpr.control.ranking(perf, "relative_error")[0] == "PD"
    with pytest.raises(ValueError, match="metric"):
        cdpr.control.ranking(perf, "ise")


