"""Tests of ``cdpr.identification.measurement``: what a sample of the step data is, and the sampled response of a model
to a held input (§3.3.1)."""

from __future__ import annotations

import control
import numpy as np
import pytest

from cdpr.identification.measurement import _first_order_response, _simulate_zoh
from references import T


def test_first_order_recursion_matches_control_forced_response(staircase):
    t, u = staircase
    tf = control.tf([17.18], [1, 1.933])
    ref = control.forced_response(control.c2d(tf, T, "zoh"), t, u).outputs
    np.testing.assert_allclose(_first_order_response(17.18, 1.933, 0.0, u, T, False), ref, atol=1e-9)
    np.testing.assert_allclose(_simulate_zoh(tf, u, T), ref, atol=1e-9)


def test_mean_over_sample_is_the_differenced_position_model(staircase):
    t, u = staircase
    tf = control.tf([17.18], [1, 1.933])
    angle = control.forced_response(control.c2d(tf * control.tf([1], [1, 0]), T, "zoh"), t, u).outputs
    ref = np.diff(angle, prepend=0.0) / T
    np.testing.assert_allclose(_first_order_response(17.18, 1.933, 0.0, u, T, True), ref, atol=1e-8)
    np.testing.assert_allclose(_simulate_zoh(tf, u, T, measurement="encoder"), ref, atol=1e-8)


@pytest.mark.parametrize("mean", [False, True])
def test_dead_time_recursion_matches_fine_grid_forced_response(staircase, mean):
    t, u = staircase
    fine, n, delay = 20, 47, 47 * T / 20  # 23.5 ms: two and a half samples
    tf = control.tf([8.0], [1, 5.0])
    u_fine = np.concatenate([np.zeros(n), np.repeat(u, fine)])[: u.size * fine]
    t_fine = np.arange(u_fine.size) * T / fine
    sys = tf * control.tf([1], [1, 0]) if mean else tf
    out = control.forced_response(control.c2d(sys, T / fine, "zoh"), t_fine, u_fine).outputs[::fine]
    ref = np.diff(out, prepend=0.0) / T if mean else out
    np.testing.assert_allclose(_first_order_response(8.0, 5.0, delay, u, T, mean), ref, atol=1e-8)


def test_second_order_simulation_matches_control(staircase):
    t, u = staircase
    tf = control.tf([900.0], [1, 32.0, 60.0])
    ref = control.forced_response(control.c2d(tf, T), t, u).outputs
    np.testing.assert_allclose(_simulate_zoh(tf, u, T), ref, atol=1e-9)
