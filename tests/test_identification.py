"""§3.3.1: step data, eq. 10, the fit %, the first-order identification and its variants."""

from __future__ import annotations

import hashlib
import math

import control
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.signal import lsim, lti

import cdpr
from cdpr._data import DATA_DIR
from cdpr.identification.measurement import _first_order_response
from cdpr.identification.synthetic import SEED, MotorParameters, NoiseModel, encoder_counts, step_schedule

T = 0.01


@pytest.fixture(scope="module")
def shipped():
    return cdpr.load_step_data()


@pytest.fixture(scope="module")
def shipped_fit(shipped):
    est = shipped.estimation()
    return cdpr.identify_first_order(est.time, est.pwm_percent, est.speed_deg_s)


# ---------------------------------------------------------------- eq. 10, fit
def test_counts_to_rpm_is_eq_10():
    # 4480 counts in 0.01 s is one revolution per 0.01 s = 6000 rpm
    assert cdpr.counts_to_rpm(4480) == pytest.approx(6000.0)
    assert cdpr.counts_to_rpm(1) == pytest.approx(60 / 4480 / 0.01)


@given(st.floats(-1e4, 1e4), st.integers(1, 100000), st.floats(1e-4, 1.0))
def test_counts_to_rpm_over_any_encoder_and_period(rpm, ppr, dt):
    counts = rpm / 60 * ppr * dt  # revolutions per second, times counts per revolution, times seconds per sample
    assert cdpr.counts_to_rpm(counts, ppr, dt) == pytest.approx(rpm, rel=1e-12, abs=1e-9)


@pytest.mark.parametrize("kw", [{"encoder_ppr": 0}, {"encoder_ppr": -3}, {"dt": 0.0}, {"dt": np.nan}])
def test_eq_10_rejects_bad_encoder(kw):
    with pytest.raises(ValueError, match=f"^{next(iter(kw))} must be"):
        cdpr.counts_to_rpm(10, **kw)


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


# ------------------------------------------------------ simulation vs control
@pytest.fixture(scope="module")
def staircase():
    return step_schedule((0.0, 30.0, -50.0, 80.0, 10.0), hold_time=0.73, dt=T)


def test_first_order_recursion_matches_control_forced_response(staircase):
    t, u = staircase
    tf = control.tf([17.18], [1, 1.933])
    ref = control.forced_response(control.c2d(tf, T, "zoh"), t, u).outputs
    np.testing.assert_allclose(_first_order_response(17.18, 1.933, 0.0, u, T, False), ref, atol=1e-9)
    np.testing.assert_allclose(cdpr.simulate_zoh(tf, u, T), ref, atol=1e-9)


def test_mean_over_sample_is_the_differenced_position_model(staircase):
    t, u = staircase
    tf = control.tf([17.18], [1, 1.933])
    angle = control.forced_response(control.c2d(tf * control.tf([1], [1, 0]), T, "zoh"), t, u).outputs
    ref = np.diff(angle, prepend=0.0) / T
    np.testing.assert_allclose(_first_order_response(17.18, 1.933, 0.0, u, T, True), ref, atol=1e-8)
    np.testing.assert_allclose(cdpr.simulate_zoh(tf, u, T, measurement="encoder"), ref, atol=1e-8)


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
    np.testing.assert_allclose(cdpr.simulate_zoh(tf, u, T), ref, atol=1e-9)


# ------------------------------------------------------------- identification
def _scipy_samples(num, den, t, u, measurement):
    """Samples of num/den under a held input from scipy.signal.lsim (not our simulator).

    ``interp=False`` holds each input sample to the next (ZOH); the encoder's
    sample is the angle (the model times 1/s) differenced over the period, / T.
    """
    if measurement == "instantaneous":
        return lsim(lti(num, den), u, t, interp=False)[1]
    angle = lsim(lti(num, np.r_[den, 0.0]), u, t, interp=False)[1]
    return np.diff(angle, prepend=0.0) / T


@pytest.mark.parametrize("measurement", cdpr.MEASUREMENTS)
def test_noise_free_first_order_is_recovered_exactly(staircase, measurement):
    t, u = staircase
    y = _scipy_samples([12.0], [1.0, 3.0], t, u, measurement)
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
    y = _scipy_samples([30.0], [1.0, 4.0], t, u, "instantaneous")
    enc = cdpr.identify_first_order(t, u, y, measurement="encoder")
    assert enc.pole == pytest.approx(4.0 / 0.98, rel=2e-3)
    assert enc.gain == pytest.approx(30.0 / 0.98, rel=2e-3)
    inst = cdpr.identify_first_order(t, u, y, measurement="instantaneous")
    assert (inst.gain, inst.pole) == pytest.approx((30.0, 4.0), rel=1e-6)


def test_step_at_sample_0_is_a_step_from_rest():
    t = np.arange(300) * T
    u = np.full(t.size, 40.0)  # constant from the first sample: a step from the rest before it
    y = _scipy_samples([12.0], [1.0, 3.0], t, u, "encoder")
    for fit in (cdpr.identify_first_order, cdpr.identify_first_order_dead_time):
        m = fit(t, u, y)
        assert (m.gain, m.pole) == pytest.approx((12.0, 3.0), rel=1e-5)


def test_shipped_data_gives_the_papers_model_within_2_percent(shipped_fit):
    assert shipped_fit.gain == pytest.approx(cdpr.PAPER.value("identification.velocity_tf_gain"), rel=0.02)
    assert shipped_fit.pole == pytest.approx(cdpr.PAPER.value("identification.velocity_tf_pole"), rel=0.02)
    assert 85.0 < shipped_fit.fit_percent < 92.0
    assert 0 < shipped_fit.gain_std < 0.05 * shipped_fit.gain
    assert 0 < shipped_fit.pole_std < 0.05 * shipped_fit.pole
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
    m = cdpr.identify_synthetic(motor=MotorParameters.first_order(gain, pole), seed=seed)
    assert m.gain == pytest.approx(gain, rel=0.03)
    assert m.pole == pytest.approx(pole, rel=0.03)


@pytest.mark.parametrize("measurement", cdpr.MEASUREMENTS)
@pytest.mark.parametrize("p2", [60.0, 2.0 + 1e-9, 3.0, 1e6])
def test_second_order_model_simulates_as_scipy(staircase, measurement, p2):
    """The partial-fraction response (and its near-double-pole fallback) against scipy's lsim."""
    t, u = staircase
    m = cdpr.SecondOrderModel(8.9, 2.0, p2, 0.0, 0.0, 0.0, 0.0, T, measurement)
    ref = _scipy_samples([8.9 * 2.0 * p2], [1.0, 2.0 + p2, 2.0 * p2], t, u, measurement)
    np.testing.assert_allclose(m.simulate(u), ref, atol=1e-7 * np.abs(ref).max())


@pytest.mark.parametrize("measurement", cdpr.MEASUREMENTS)
def test_noise_free_second_order_is_recovered(staircase, measurement):
    t, u = staircase
    y = _scipy_samples([7.0 * 2.0 * 25.0], [1.0, 27.0, 50.0], t, u, measurement)
    m = cdpr.identify_second_order(t, u, y, measurement=measurement)
    assert (m.dc_gain, m.pole, m.second_pole) == pytest.approx((7.0, 2.0, 25.0), rel=1e-5)
    assert m.fit_percent == pytest.approx(100.0, abs=1e-4)


def test_richer_models_fit_at_least_as_well(shipped, shipped_fit):
    est = shipped.estimation()
    args = (est.time, est.pwm_percent, est.speed_deg_s)
    dead = cdpr.identify_first_order_dead_time(*args)
    second = cdpr.identify_second_order(*args)
    assert dead.fit_percent >= shipped_fit.fit_percent - 1e-6
    assert second.fit_percent >= shipped_fit.fit_percent - 1e-6
    assert 0.0 <= dead.delay < 0.05
    assert second.second_pole > 5 * second.pole
    assert second.tf.dcgain() == pytest.approx(second.dc_gain)


def test_instantaneous_reading_lowers_the_pole():
    # Encoder samples of 17.18/(s + 1.933) by scipy (not our simulator). The encoder's mean over a period is a
    # T/2 lag, e^{-sT/2} ≈ 1/(1 + sT/2): K/((s + p)(1 + sT/2)) ≈ K/((1 + pT/2) s + p) at low frequency, so the
    # instantaneous model finds p_inst ≈ p / (1 + p T / 2) = 1.9145 and K_inst ≈ K / (1 + p T / 2) = 17.016.
    # Long holds (5 s, ~10 time constants), as in the shipped experiment: the low-frequency terms dominate.
    t = np.arange(1000) * T
    u = np.where(t < 5.0, 50.0, 20.0)
    p, k = 1.933, 17.18
    y = _scipy_samples([k], [1.0, p], t, u, "encoder")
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


def test_degree_reading_is_the_one_consistent_with_table_3():
    readings = cdpr.full_pwm_speed_readings(cdpr.PAPER.value("identification.velocity_tf_gain"),
                                            cdpr.PAPER.value("identification.velocity_tf_pole"))
    free = cdpr.PAPER.value("motor.free_speed_rpm")
    close = [k for k, v in readings.items() if abs(v / free - 1) < 0.05]
    assert close == ["°/s per PWM % (our reading)"]


# ------------------------------------------------------------ synthetic motor
def test_datasheet_motor_matches_table_3():
    m = MotorParameters.from_datasheet()
    # steady state at 12 V: free speed 150 rpm where the current is the free current 0.3 A
    w = 150 * 2 * math.pi / 60
    i = (m.torque_constant * 0 + m.coulomb_torque + m.viscous_friction * w) / m.torque_constant
    assert i == pytest.approx(0.3)
    assert m.supply_voltage - m.resistance * i - m.back_emf_constant * w == pytest.approx(0.0, abs=1e-12)
    assert 0 < m.dead_band_percent < 5
    assert 1 / m.mechanical_pole == pytest.approx(0.53)


def test_first_order_motor_has_the_asked_pole_and_gain():
    m = MotorParameters.first_order(20.0, 4.0)
    assert m.mechanical_pole == pytest.approx(4.0)
    assert math.degrees(m.speed_per_percent) * 4.0 == pytest.approx(20.0)


@pytest.mark.parametrize("kw", [{"mechanical_time_constant": 0.0}, {"coulomb_share": 1.5},
                                {"inductance": -1.0}])
def test_motor_rejects_bad_parameters(kw):
    with pytest.raises(ValueError, match=next(iter(kw))):
        MotorParameters.from_datasheet(**kw)


def test_noise_model_rejects_bad_ppr():
    with pytest.raises(ValueError, match="encoder_ppr"):
        NoiseModel(encoder_ppr=0)


@settings(max_examples=30, deadline=None)
@given(st.lists(st.floats(-50, 50), min_size=2, max_size=50), st.integers(1, 10000), st.floats(0, 0.999))
def test_encoder_counts_sum_to_the_total_angle(steps, ppr, phase):
    angle = np.concatenate([[0.0], np.cumsum(steps)])
    counts = encoder_counts(angle, ppr, phase)
    assert counts.sum() == math.floor(angle[-1] * ppr / (2 * math.pi) + phase) - math.floor(phase)


def test_stiction_holds_the_motor_inside_the_dead_band():
    m = MotorParameters.from_datasheet()
    t, u = step_schedule((0.0, 0.5 * m.dead_band_percent), hold_time=1.0)
    angle, _ = cdpr.identification.synthetic.simulate_motor(m, t, u, NoiseModel(disturbance_percent=0.0))
    assert np.all(angle == 0.0)


def test_shipped_file_is_reproduced_by_its_seed(tmp_path, shipped):
    digest = cdpr.save_step_data(cdpr.make_step_data(SEED), tmp_path / "s.csv")
    assert digest == (DATA_DIR / "step_response.csv.sha256").read_text().split()[0]


# ----------------------------------------------------------------- bad files
GOOD = """# synthetic: true
# ppr: 4480
# sample_time_s: 0.01
# validation_experiment: 2
experiment,time_s,pwm_percent,encoder_counts
1,0.00,0,0
1,0.01,50,3
1,0.02,50,7
2,0.00,0,0
2,0.01,20,2
"""


def _write(tmp_path, text, checksum=True):
    path = tmp_path / "steps.csv"
    path.write_text(text, encoding="utf-8")
    if checksum:
        digest = hashlib.sha256(path.read_bytes()).hexdigest()
        (tmp_path / "steps.csv.sha256").write_text(f"{digest}  steps.csv\n")
    return path


def test_good_small_file_loads(tmp_path):
    data = cdpr.load_step_data(_write(tmp_path, GOOD))
    assert data.experiments == (1, 2)
    assert data.validation().counts.tolist() == [0, 2]
    assert data.estimation().speed_rpm[1] == pytest.approx(cdpr.counts_to_rpm(3))


def test_shipped_file_loads(shipped):
    assert shipped.experiments == (1, 2) and shipped.validation_experiment == 2
    assert shipped.encoder_ppr == 4480 and shipped.dt == 0.01
    assert shipped.metadata["synthetic"] == "true"
    assert (DATA_DIR / "step_response.csv").stat().st_size < 300_000


@pytest.mark.parametrize("text,match", [
    (GOOD.replace("pwm_percent", "pwm"), r"line 5: missing column 'pwm_percent'"),
    (GOOD.replace("1,0.02,50,7", "1,0.01,50,7"), r"line 8, column 'time_s': 0.01 s does not increase"),
    (GOOD.replace("1,0.02,50,7", "1,0.03,50,7"), r"line 8, column 'time_s': .*non-uniform"),
    (GOOD.replace("1,0.01,50,3", "1,0.01,nan,3"), r"line 7, column 'pwm_percent': 'nan' is not finite"),
    (GOOD.replace("1,0.01,50,3", "1,0.01,abc,3"), r"line 7, column 'pwm_percent': 'abc' is not a number"),
    (GOOD.replace("1,0.01,50,3", "1,0.01,50,3.5"), r"line 7, column 'encoder_counts': '3.5' is not an integer"),
    (GOOD.replace("1,0.01,50,3", "1,0.01,50"), r"line 7: 3 fields"),
    (GOOD.replace("# ppr: 4480\n", ""), r"preamble lacks the line '# ppr"),
    (GOOD.split("experiment,")[0] + "experiment,time_s,pwm_percent,encoder_counts\n", "no data rows"),
])
def test_bad_file_is_rejected_naming_file_line_and_column(tmp_path, text, match):
    path = _write(tmp_path, text)
    with pytest.raises(ValueError, match=match) as err:
        cdpr.load_step_data(path)
    assert "steps.csv" in str(err.value)


def test_wrong_checksum_is_rejected(tmp_path):
    path = _write(tmp_path, GOOD)
    path.write_text(GOOD.replace("1,0.02,50,7", "1,0.02,50,8"))
    with pytest.raises(ValueError, match=r"steps.csv: SHA-256 .* does not match"):
        cdpr.load_step_data(path)


def test_missing_checksum_is_rejected(tmp_path):
    with pytest.raises(ValueError, match=r"steps.csv: no checksum file steps.csv.sha256"):
        cdpr.load_step_data(_write(tmp_path, GOOD, checksum=False))


def test_empty_file_is_rejected(tmp_path):
    with pytest.raises(ValueError, match=r"steps.csv: the file is empty"):
        cdpr.load_step_data(_write(tmp_path, ""))


def test_missing_file_is_rejected(tmp_path):
    with pytest.raises(ValueError, match="no such file"):
        cdpr.load_step_data(tmp_path / "nope.csv")


@pytest.mark.parametrize("fit", [cdpr.identify_first_order, cdpr.identify_first_order_dead_time,
                                 cdpr.identify_second_order])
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



def _known_first_order(delay_samples=0):
    """Instantaneous samples of 12 e^{-delay s}/(s + 3) by python-control (the delay as whole samples)."""
    t = np.arange(400) * 0.01
    u = np.where(t < 2.0, 50.0, 20.0)
    y = control.forced_response(control.c2d(control.tf([12.0], [1.0, 3.0]), 0.01), t, u).outputs
    return t, u, np.r_[np.zeros(delay_samples), y[:t.size - delay_samples]]


def test_first_order_parameters_are_the_fitted_gain_and_pole():
    m = cdpr.identify_first_order(*_known_first_order(), measurement="instantaneous")
    p = m.parameters()
    assert list(p) == ["gain", "pole"]
    assert p["gain"].value == pytest.approx(12.0, rel=1e-6) and p["pole"].value == pytest.approx(3.0, rel=1e-6)
    assert (p["gain"].standard_error, p["pole"].standard_error) == (m.gain_std, m.pole_std)
    assert p["pole"].unit == "1/s" and "PWM %" in p["gain"].unit
    assert str(m) == "K = 12.00, p = 3.000 1/s"


def test_dead_time_parameters_include_the_delay():
    m = cdpr.identify_first_order_dead_time(*_known_first_order(5), measurement="instantaneous")
    assert isinstance(m, cdpr.DeadTimeModel) and isinstance(m, cdpr.FirstOrderModel)
    p = m.parameters()
    assert list(p) == ["gain", "pole", "delay"] and p["delay"].unit == "s"
    assert p["delay"].value == pytest.approx(0.05, abs=1e-4)  # five samples of 0.01 s
    assert p["gain"].value == pytest.approx(12.0, rel=1e-3) and p["pole"].value == pytest.approx(3.0, rel=1e-3)
    assert str(m) == f"K = {m.gain:.2f}, p = {m.pole:.3f} 1/s, delay {m.delay * 1e3:.1f} ms"
    assert str(m).endswith("delay 50.0 ms")


def test_second_order_parameters_are_the_fitted_poles_and_gain():
    t = np.arange(400) * 0.01
    u = np.where(t < 2.0, 50.0, 20.0)
    known = control.tf([2.0 * 3.0 * 40.0], [1.0, 43.0, 120.0])  # steady gain 2, poles 3 and 40 1/s
    y = control.forced_response(control.c2d(known, 0.01), t, u).outputs
    m = cdpr.identify_second_order(t, u, y, measurement="instantaneous")
    p = m.parameters()
    assert list(p) == ["dc_gain", "pole", "second_pole"]
    assert [p[k].value for k in p] == pytest.approx([2.0, 3.0, 40.0], rel=1e-4)
    assert str(m) == "poles 3.000 and 40 1/s, steady gain 2.000"
