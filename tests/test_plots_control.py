"""Figure tests of the control plots (``cdpr.plots``, §3.3.2-3.3.5): labels with units, drawn data = the models."""

from __future__ import annotations

import numpy as np
import pytest

import cdpr
from cdpr import plots
from cdpr.control.synchronisation import _motor_pair
from references import CTRLS, PLANT, assert_units, python_control_gap, simulate_linear

pytestmark = pytest.mark.usefixtures("close_figures")


def test_plot_responses_draws_python_controls_unit_steps():
    metrics = {name: cdpr.control.loop_metrics(c, PLANT, horizon=2.0) for name, c in CTRLS.items()}
    ax = plots.plot_responses(metrics, t_max=1.5)
    assert ax.get_xlim() == (0.0, 1.5)
    assert_units(ax.get_xlabel(), "s")
    assert_units(ax.get_ylabel(), "° per ° of step")
    for line, (name, c) in zip(ax.lines, CTRLS.items(), strict=True):
        assert line.get_label() == name
        t = np.arange(0.0, 2.0, 0.01)
        np.testing.assert_allclose(line.get_xdata(), t)
        np.testing.assert_allclose(line.get_ydata(), simulate_linear(c, PLANT, t, np.ones_like(t)), atol=1e-9)


def test_plot_filter_methods_draws_each_discretisations_command():
    rows = [r for r in cdpr.control.method_study() if r.gains.structure == "PD"]
    axs = plots.plot_filter_methods(rows)
    ax_u, ax_y = axs.flat
    assert_units(ax_u.get_xlabel(), "s")
    assert_units(ax_u.get_ylabel(), "PWM % per ° of step")
    stable = [r for r in rows if r.stable]
    assert [line.get_label() for line in ax_u.lines] == [r.method for r in stable]
    for line, r in zip(ax_u.lines, stable, strict=True):
        # the first command is C(z → ∞): P + D N / (1 + N dt) backward Euler, P + 2 D N / (2 + N dt) Tustin
        np.testing.assert_allclose(line.get_ydata(), r.command)
    g = cdpr.paper_gains()["PD"]
    first = {"backward_euler": g.P + g.D * g.N / (1 + g.N * 0.01), "tustin": g.P + 2 * g.D * g.N / (2 + g.N * 0.01)}
    for line in ax_u.lines:
        if line.get_label() in first:
            assert line.get_ydata()[0] == pytest.approx(first[line.get_label()])
    (unstable,) = ax_y.lines
    np.testing.assert_allclose(unstable.get_ydata(), np.abs(next(r.y for r in rows if not r.stable)))


def test_plot_responses_draws_the_pattern_reference_and_each_output():
    signal = cdpr.control.pattern_signal(0.01, duration_scale=0.2)
    results = {"PI": cdpr.simulate_drive(CTRLS["PI"], PLANT, signal.t, signal.r)}
    ax = plots.plot_responses(results, signal)
    assert_units(ax.get_xlabel(), "s")
    assert_units(ax.get_ylabel(), "°")
    reference, pi = ax.lines[:2]
    np.testing.assert_allclose(reference.get_ydata(), signal.r)
    # the PI's input stays below saturation on this pattern: python-control's linear loop, to one encoder count
    np.testing.assert_allclose(pi.get_ydata(), simulate_linear(CTRLS["PI"], PLANT, signal.t, signal.r), atol=0.1)


def test_plot_synchronisation_draws_both_motors_and_names_the_gap():
    sync = cdpr.synchronisation_study(step_duration=2.0)
    ax = plots.plot_synchronisation(sync)
    assert_units(ax.get_xlabel(), "s")
    assert_units(ax.get_ylabel(), "°")
    reference, m1, m2 = ax.lines
    for line, y in ((reference, sync.step_reference), (m1, sync.step_y1), (m2, sync.step_y2)):
        np.testing.assert_allclose(line.get_xdata(), sync.step_t)
        np.testing.assert_allclose(line.get_ydata(), y)
    assert f"{sync.step_gap:.2f} s" in ax.get_title()


def test_plot_spread_sweep_draws_the_gaps_against_the_scale():
    sweep = cdpr.control.spread_study([0.0, 1.0])
    ax = plots.plot_spread_sweep(sweep, paper_gap=0.2)
    assert_units(ax.get_ylabel(), "s")
    line = ax.lines[0]
    np.testing.assert_allclose(line.get_xdata(), [0.0, 1.0])
    assert line.get_ydata()[0] == 0.0  # identical motors: no gap
    # the default spread (scale 1): between python-control's linear gap and a creep of a few samples
    linear = python_control_gap(*_motor_pair()[0])
    assert linear <= line.get_ydata()[1] <= linear + 0.03


def test_plot_quintic_draws_the_fifth_order_law():
    profile = cdpr.quintic_profile(1.0, 2.0, n=41)
    axs = plots.plot_quintic(profile)
    units = ("rad", "rad/s", "rad/s²")
    # by hand, s = t/T: q = 10 s³ - 15 s⁴ + 6 s⁵, q̇ = (30 s² - 60 s³ + 30 s⁴)/T, q̈ = (60 s - 180 s² + 120 s³)/T²
    s = profile.t / 2.0
    by_hand = (10 * s**3 - 15 * s**4 + 6 * s**5, (30 * s**2 - 60 * s**3 + 30 * s**4) / 2.0,
               (60 * s - 180 * s**2 + 120 * s**3) / 4.0)
    for ax, unit, expected in zip(axs.flat, units, by_hand, strict=True):
        assert_units(ax.get_ylabel(), unit)
        np.testing.assert_allclose(ax.lines[0].get_ydata(), expected, atol=1e-12)
    assert_units(axs[-1, 0].get_xlabel(), "s")
