"""Figure tests of the identification plots (``cdpr.plots``, §3.3.1): labels with units, drawn data = the data
(eq. 10 by hand) and the models' sampled responses (scipy's ``lsim``)."""

from __future__ import annotations

import numpy as np
import pytest

import cdpr
from cdpr import plots
from references import assert_units, scipy_samples

pytestmark = pytest.mark.usefixtures("close_figures")


@pytest.fixture(scope="module")
def estimation(shipped):
    """The shipped estimation experiment."""
    return shipped.estimation()


def test_plot_step_data_draws_the_input_and_eq_10s_speed(estimation):
    d = estimation
    axs = plots.plot_step_data(d, title="Shipped")
    fig = axs.flat[0].figure
    top, bottom = axs.flat
    assert_units(top.get_ylabel(), "%")
    assert_units(bottom.get_ylabel(), "°/s")
    assert_units(bottom.get_xlabel(), "s")
    assert "SYNTHETIC" in top.get_title()
    (pwm,) = top.lines
    np.testing.assert_array_equal(pwm.get_xdata(), d.time)
    np.testing.assert_array_equal(pwm.get_ydata(), d.pwm_percent)
    (speed,) = bottom.lines
    # eq. 10 by hand: counts / 4480 per revolution over 0.01 s is rev/s; × 60 rpm, × 6 °/s per rpm
    np.testing.assert_allclose(speed.get_ydata(), d.counts / 4480 / 0.01 * 60 * 6, rtol=1e-12)
    (rpm,) = bottom.child_axes
    fig.canvas.draw()
    assert_units(rpm.get_ylabel(), "rpm")
    np.testing.assert_allclose(rpm.get_ylim(), np.array(bottom.get_ylim()) / 6)  # 1 rpm = 6 °/s


def test_plot_step_data_draws_each_response_and_its_residual(estimation, shipped_fit):
    d = estimation
    axs = plots.plot_step_data(d, {"one pole": shipped_fit.simulate(d.pwm_percent)})
    top, bottom = axs.flat
    for ax, unit in ((top, "°/s"), (bottom, "°/s")):
        assert_units(ax.get_ylabel(), unit)
    assert_units(bottom.get_xlabel(), "s")
    measured, model = top.lines
    np.testing.assert_array_equal(measured.get_ydata(), d.speed_deg_s)
    # K/(s + p) under the held PWM, as the encoder samples it: scipy's lsim, not the package's simulator
    ref = scipy_samples([shipped_fit.gain], [1.0, shipped_fit.pole], d.time, d.pwm_percent, shipped_fit.measurement)
    np.testing.assert_allclose(model.get_ydata(), ref, atol=1e-6 * np.abs(ref).max())
    (residual,) = bottom.lines
    np.testing.assert_allclose(residual.get_ydata(), d.speed_deg_s - ref, atol=1e-6 * np.abs(ref).max())


def test_plot_fit_sensitivity_draws_each_models_fit(staircase):
    t, u = staircase
    y = scipy_samples([12.0], [1.0, 3.0], t, u, "encoder")
    clean = cdpr.identify_first_order(t, u, y)
    noisy = cdpr.identify_first_order(t, u, y + np.random.default_rng(0).normal(0.0, 20.0, y.size))
    axs = plots.plot_fit_sensitivity([4480, 448], [clean, noisy], [0.0, 0.002], [noisy, clean], paper_fit=90.0)
    left, right = axs.flat
    assert_units(left.get_xlabel(), "counts per revolution")
    assert_units(left.get_ylabel(), "%")
    assert_units(right.get_xlabel(), "ms")
    assert left.get_xscale() == "log"
    by_ppr, paper_left = left.lines
    np.testing.assert_array_equal(by_ppr.get_xdata(), [4480, 448])
    assert by_ppr.get_ydata().tolist() == [clean.fit_percent, noisy.fit_percent]
    assert clean.fit_percent == pytest.approx(100.0, abs=1e-4)  # noise-free: the model itself
    assert noisy.fit_percent < clean.fit_percent
    by_jitter, paper_right = right.lines
    np.testing.assert_allclose(by_jitter.get_xdata(), [0.0, 2.0])  # s → ms
    assert by_jitter.get_ydata().tolist() == [noisy.fit_percent, clean.fit_percent]
    assert list(paper_left.get_ydata()) == list(paper_right.get_ydata()) == [90.0, 90.0]
