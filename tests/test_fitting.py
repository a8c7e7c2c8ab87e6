"""Tests of ``cdpr.identification.fitting``: DC-motor identification from PWM step data (paper §3.3.1, eq. 9, 11,
12)."""

from __future__ import annotations

import functools

import control
import numpy as np
import pytest

import cdpr
from cdpr.identification.synthetic import MotorParams
from references import T, known_first_order, scipy_samples


def test_fit_percent_matches_matlab_definition():
    y = np.array([0.0, 1.0, 2.0, 4.0])
    assert cdpr.fit_percent(y, y) == 100.0
    assert cdpr.fit_percent(y, np.full(4, y.mean())) == pytest.approx(0.0)
    y_hat = y + np.array([0.1, -0.2, 0.0, 0.3])
    expected = 100 * (1 - np.linalg.norm(y - y_hat) / np.linalg.norm(y - y.mean()))
    assert cdpr.fit_percent(y, y_hat) == pytest.approx(expected)
    assert cdpr.fit_percent(np.stack([y, 2 * y]), np.stack([y, 2 * y])).tolist() == [100.0, 100.0]


def test_fit_percent_rejects_constant_or_nan():
    with pytest.raises(ValueError, match="constant"):
        cdpr.fit_percent(np.ones(5), np.ones(5))
    with pytest.raises(ValueError, match="finite"):
        cdpr.fit_percent([1.0, np.nan, 2.0], [1.0, 1.0, 2.0])


@pytest.mark.parametrize("measurement", cdpr.identification.MEASUREMENTS)
def test_noise_free_first_order_is_recovered_exactly(staircase, measurement):
    t, u = staircase
    y = scipy_samples([12.0], [1.0, 3.0], t, u, measurement)
    m = cdpr.identify_first_order(t, u, y, measurement=measurement)
    assert (m.gain, m.pole) == pytest.approx((12.0, 3.0), rel=1e-6)
    assert m.fit_percent == pytest.approx(100.0, abs=1e-4)
    assert m.measurement == measurement


def test_encoder_model_on_instantaneous_samples_biases_the_pole_by_pT_over_2():
    # 30/(s + 4) sampled instantaneously every 10 ms, a step at sample 0 (from rest) and one at 3 s.
    # The encoder model's sample is the mean over the last period, about the value T/2 earlier: a lag
    # e^{-sT/2} ≈ 1/(1 + sT/2). Fitting K e^{-sT/2}/(s + p') to data of 30/(s + 4) matches the low-frequency
    # terms of (s + p')(1 + sT/2) ≈ (1 + p'T/2) s + p' to those of the data's (s + 4)/(K/30):
    # p'/K = 4/30 and (1 + p'T/2)/K = 1/30, so p' = 4/(1 - 4T/2) = 4/0.98 = 4.0816 (+2.04 %), K = 30/0.98.
    t = np.arange(600) * T
    u = np.where(t < 3.0, 50.0, 20.0)
    y = scipy_samples([30.0], [1.0, 4.0], t, u, "instantaneous")
    enc = cdpr.identify_first_order(t, u, y, measurement="encoder")
    assert enc.pole == pytest.approx(4.0 / 0.98, rel=2e-3)
    assert enc.gain == pytest.approx(30.0 / 0.98, rel=2e-3)
    inst = cdpr.identify_first_order(t, u, y, measurement="instantaneous")
    assert (inst.gain, inst.pole) == pytest.approx((30.0, 4.0), rel=1e-6)


def test_step_at_sample_0_is_a_step_from_rest():
    t = np.arange(300) * T
    u = np.full(t.size, 40.0)  # constant from the first sample: a step from the rest before it
    y = scipy_samples([12.0], [1.0, 3.0], t, u, "encoder")
    for fit in (cdpr.identify_first_order, functools.partial(cdpr.identify_first_order, max_delay=0.5)):
        m = fit(t, u, y)
        assert (m.gain, m.pole) == pytest.approx((12.0, 3.0), rel=1e-5)


def test_shipped_data_gives_the_papers_model_within_2_percent(shipped_fit):
    assert shipped_fit.gain == pytest.approx(cdpr.PAPER.value("identification.velocity_tf_gain"), rel=0.02)
    assert shipped_fit.pole == pytest.approx(cdpr.PAPER.value("identification.velocity_tf_pole"), rel=0.02)
    assert 85.0 < shipped_fit.fit_percent < 92.0
    assert 0 < shipped_fit.standard_errors["gain"] < 0.05 * shipped_fit.gain
    assert 0 < shipped_fit.standard_errors["pole"] < 0.05 * shipped_fit.pole
    tf = shipped_fit.tf
    assert tf.num[0][0][-1] == pytest.approx(shipped_fit.gain)
    assert tf.den[0][0].tolist() == pytest.approx([1.0, shipped_fit.pole])


def test_held_out_experiment_validates(shipped, shipped_fit):
    val = shipped.validation()
    assert val.experiment[0] == shipped.validation_experiment
    assert shipped_fit.fit_on(val.pwm_percent, val.speed_deg_s) > 85.0


@pytest.mark.parametrize("gain,pole,seed", [(5.0, 10.0, 1), (50.0, 0.5, 2), (20.0, 5.0, 3), (8.0, 1.0, 4),
                                            (35.0, 3.0, 5)])
def test_other_plants_recovered_within_3_percent(gain, pole, seed):
    m = cdpr.identification.make_step_data(seed, MotorParams.first_order(gain, pole)).identify()
    assert m.gain == pytest.approx(gain, rel=0.03)
    assert m.pole == pytest.approx(pole, rel=0.03)


def test_instantaneous_reading_lowers_the_pole():
    # Encoder samples of 17.18/(s + 1.933) by scipy (not our simulator). The encoder's mean over a period is a
    # T/2 lag, e^{-sT/2} ≈ 1/(1 + sT/2): K/((s + p)(1 + sT/2)) ≈ K/((1 + pT/2) s + p) at low frequency, so the
    # instantaneous model finds p_inst ≈ p / (1 + p T / 2) = 1.9145 and K_inst ≈ K / (1 + p T / 2) = 17.016.
    # Long holds (5 s, ~10 time constants), as in the shipped experiment: the low-frequency terms dominate.
    t = np.arange(1000) * T
    u = np.where(t < 5.0, 50.0, 20.0)
    p, k = 1.933, 17.18
    y = scipy_samples([k], [1.0, p], t, u, "encoder")
    mean = cdpr.identify_first_order(t, u, y)
    inst = cdpr.identify_first_order(t, u, y, measurement="instantaneous")
    assert (mean.gain, mean.pole) == pytest.approx((k, p), rel=1e-6)
    assert inst.pole == pytest.approx(p / (1 + p * T / 2), rel=2e-3) and inst.pole < mean.pole
    assert inst.gain == pytest.approx(k / (1 + p * T / 2), rel=2e-3)


@pytest.mark.parametrize("bad,match", [
    (dict(u=np.zeros(50)), "step.*0 throughout"),
    (dict(t=np.r_[np.arange(49) * T, 1.0]), "uniformly"),
    (dict(y=np.r_[np.zeros(49), np.nan]), "finite"),
    (dict(y=np.zeros(10)), "same length"),
])
def test_identify_rejects_bad_series(bad, match):
    """Bad series; a constant non-zero u is a step at sample 0 and is accepted (test above)."""
    args = dict(t=np.arange(50) * T, u=np.r_[np.zeros(10), np.ones(40)], y=np.zeros(50)) | bad
    with pytest.raises(ValueError, match=match):
        cdpr.identify_first_order(**args)


def test_position_tf_is_velocity_times_integrator(shipped_fit):
    ref = control.tf([1.0], [1.0, 0.0]) * control.tf([shipped_fit.gain], [1.0, shipped_fit.pole])  # python-control
    pos = shipped_fit.position_tf
    np.testing.assert_allclose(pos.num[0][0], ref.num[0][0])
    np.testing.assert_allclose(pos.den[0][0], ref.den[0][0])


@pytest.mark.parametrize("fit", [cdpr.identify_first_order, functools.partial(cdpr.identify_first_order, max_delay=0.5),
                                 cdpr.identification.identify_second_order])
def test_measurement_must_be_named(fit):
    t = np.arange(50) * T
    with pytest.raises(ValueError, match="measurement must be one of .*'mean'"):
        fit(t, np.r_[np.zeros(10), np.ones(40)], np.zeros(50), measurement="mean")


def test_a_falling_response_is_refused_with_its_meaning():
    # -12/(s + 3) by python-control: the fit finds gain -12, which no motor model (gain > 0) can hold
    t = np.arange(400) * 0.01
    u = np.where(t > 0.5, 50.0, 0.0)
    y = -control.forced_response(control.c2d(control.tf([12.0], [1.0, 3.0]), 0.01), t, u).outputs
    with pytest.raises(ValueError, match=r"fitted gain is -12 .*encoder's counting direction"):
        cdpr.identify_first_order(t, u, y, measurement="instantaneous")


def test_first_order_parameters_are_the_fitted_gain_and_pole():
    m = cdpr.identify_first_order(*known_first_order(), measurement="instantaneous")
    p = m.values
    assert list(p) == list(m.labels) == list(m.units) == list(m.determined) == ["gain", "pole"]
    assert p["gain"] == pytest.approx(12.0, rel=1e-6) and p["pole"] == pytest.approx(3.0, rel=1e-6)
    assert list(m.standard_errors) == ["gain", "pole"] and m.order == 1 and m.delay is None
    assert m.units["pole"] == "1/s" and "PWM %" in m.units["gain"] and m.labels["pole"] == "Pole"
    assert str(m) == "K = 12.00, p = 3.000 1/s"
