"""Tests of ``cdpr.identification.motor_model``: eq. 11–12: the identified motor as a model, and the load torque as its
input (paper §3.3.1)."""

import control as ct
import numpy as np
import pytest

import cdpr
from references import CTRLS


def test_free_speed_input():
    m = cdpr.paper_motor()
    assert m.free_speed_input() * m.steady_speed_rpm_per_input == pytest.approx(150.0)
    assert m.steady_speed_rpm_per_input == pytest.approx(m.dc_gain / 6)
    # degree reading: full PWM ≈ free speed
    assert cdpr.paper_motor().free_speed_input() == pytest.approx(101.3, abs=0.1)
    assert cdpr.DriveParams().quantum == pytest.approx(360 / 4480)


def test_the_drive_takes_a_fitted_model_as_its_eq_12():
    """A fitted model stands for its eq. 12, exactly as the Motor does; a second-order one for its two poles times
    an integrator (python-control's transfer function by hand: 17.18·40 / (s (s + 1.933)(s + 40)))."""
    t = np.arange(0, 3.0, 0.01)
    r = np.full_like(t, 20.0)
    m = cdpr.paper_motor()
    fitted = cdpr.identification.FitResult(m.gain, m.pole, 90.0, {}, 0.01, delay=0.0)
    a = cdpr.simulate_drive(CTRLS["PD"], fitted, t, r)
    b = cdpr.simulate_drive(CTRLS["PD"], m, t, r)
    np.testing.assert_array_equal(a.y, b.y)
    second = cdpr.identification.FitResult(m.gain, m.pole, 90.0, {}, 0.01, second_pole=40.0)
    by_hand = ct.tf([m.gain * 40.0], [1.0, m.pole + 40.0, 40.0 * m.pole, 0.0])
    c = cdpr.simulate_drive(CTRLS["PD"], second, t, r)
    np.testing.assert_allclose(c.y, cdpr.simulate_drive(CTRLS["PD"], by_hand, t, r).y, rtol=1e-9, atol=1e-9)
    assert np.max(np.abs(c.y - b.y)) > 0.01  # the fast pole is not dropped


def test_one_motor_model_for_eq_11_and_12():
    """Eq. 12 is eq. 11 times an integrator (python-control's own product),
    (:attr:`cdpr.identification.Motor.position_tf`)."""
    import control as ct

    m = cdpr.paper_motor()
    ref = ct.tf([1.0], [1.0, 0.0]) * ct.tf([m.gain], [1.0, m.pole])
    np.testing.assert_allclose(m.position_tf.num[0][0], ref.num[0][0])
    np.testing.assert_allclose(m.position_tf.den[0][0], ref.den[0][0])
    assert m.dc_gain == pytest.approx(17.18 / 1.933)
    assert m.time_constant == pytest.approx(1 / 1.933)
    assert m.full_pwm_speed == pytest.approx(100 * 17.18 / 1.933)
