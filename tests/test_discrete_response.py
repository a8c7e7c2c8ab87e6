"""``cdpr.control.pid._discrete_response`` against python-control's ``forced_response`` and a hand recursion."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest

import cdpr
from cdpr.control.pid import _discrete_response


def test_a_pid_and_a_closed_loop_respond_as_python_control_says():
    controller = cdpr.control.pid_tf(cdpr.paper_gains()["PID"], 0.01)
    loop = cdpr.control.closed_loop(controller, cdpr.paper_motor().position_tf)
    t = 0.01 * np.arange(200)
    error = np.cos(3.0 * t)
    for system, u in ((controller, error), (loop, np.ones_like(t))):
        expected = ct.forced_response(system, T=t, U=u).outputs
        np.testing.assert_allclose(_discrete_response(system, u), expected, rtol=1e-9,
                                   atol=1e-9 * np.abs(expected).max())


def test_a_strictly_proper_system_lags_one_sample():
    # y[k] = 0.5 y[k-1] + u[k-1] (z^-1 / (1 - 0.5 z^-1)) by hand: 0, 1, 1.5, 1.75
    assert _discrete_response(ct.tf([1.0], [1.0, -0.5], 0.1), np.ones(4)).tolist() == [0.0, 1.0, 1.5, 1.75]


def test_a_continuous_system_is_refused():
    with pytest.raises(ValueError, match="system must be a discrete SISO"):
        _discrete_response(ct.tf([1.0], [1.0, 1.0]), np.ones(3))
