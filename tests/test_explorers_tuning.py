"""Tests of ``cdpr.explorers.tuning``: the tuning explorer (chapter 3.3.2): a PID, PI or PD on the motor, its discrete
closed-loop step."""

from __future__ import annotations

import math

import control as ct
import numpy as np
import pytest

import cdpr
from cdpr.explorers import TuningApp
from references import assert_no_traceback


def _step(controller, plant, horizon):
    t = np.arange(0.0, horizon, controller.dt)
    return t, ct.step_response(cdpr.closed_loop(controller, plant), T=t).outputs


@pytest.mark.parametrize("structure", ["PID", "PI", "PD"])
def test_tuning_table4_preset_equals_the_api(structure):
    app = TuningApp()
    app.structure.value = structure
    app.preset.click()
    gains = cdpr.paper_gains()[structure]
    ctrl = cdpr.pid_tf(gains)
    ref = cdpr.loop_metrics(ctrl, cdpr.paper_motor().position_tf, horizon=app.horizon.value)
    for name in ("settling_time", "overshoot", "rise_time", "damping"):
        assert app.numbers[name] == getattr(ref, name)
    t, y = _step(ctrl, cdpr.paper_motor().position_tf, app.horizon.value)  # python-control's own step response
    ones = np.ones_like(t)
    assert app.numbers["itae"] == pytest.approx(cdpr.itae(t, y, ones), rel=1e-7)
    assert app.numbers["relative_error"] == pytest.approx(cdpr.relative_error(y, ones), rel=1e-7)
    assert app.numbers["pole_radius"] == pytest.approx(np.max(np.abs(ref.poles)), rel=1e-12)


def test_tuning_method_and_sample_time_change_the_loop():
    app = TuningApp()
    app.method.value, app.dt.value = "tustin", 0.02
    ref = cdpr.loop_metrics(cdpr.pid_tf(cdpr.paper_gains()["PID"], 0.02, "tustin"), cdpr.paper_motor().position_tf,
                            horizon=app.horizon.value)
    assert app.numbers["settling_time"] == ref.settling_time and app.numbers["damping"] == ref.damping


def test_tuning_by_specification_uses_the_tuner():
    app = TuningApp()
    app.structure.value = "PD"
    app.settling_target.value = 1.5
    app.tune.click()
    tuned = cdpr.tune_controller(cdpr.paper_motor().position_tf, "PD", 1.5, dt=0.01)
    assert app.gains["P"].value == pytest.approx(tuned.gains.P, rel=1e-12)
    assert app.numbers["settling_time"] == pytest.approx(tuned.metrics.settling_time, abs=0.011)
    app.structure.value = "PI"  # a PI on this plant cannot settle in 1.5 s: a message, gains unchanged
    before = app.gains["P"].value
    app.tune.click()
    assert "out of reach" in app.tune_message.value and app.gains["P"].value == before


def test_tuning_by_damping_specification():
    """ζ = 0.5 in the explorer: the tuner's gains, and an overshoot near the closed form exp(-πζ/√(1-ζ²)) = 16.3 %."""
    app = TuningApp()
    app.structure.value = "PD"
    app.damping_target.value = 0.5
    app.tune.click()
    tuned = cdpr.tune_controller(cdpr.paper_motor().position_tf, "PD", 1.5, damping=0.5, dt=cdpr.units.PAPER_DT)
    assert app.gains["P"].value == pytest.approx(tuned.gains.P, rel=1e-12)
    assert app.numbers["overshoot"] == pytest.approx(100 * math.exp(-math.pi * 0.5 / math.sqrt(0.75)), rel=0.05)


def test_unstable_loop_warns_and_bad_discretisation_shows_the_package_message():
    app = TuningApp()
    app.structure.value, app.dt.value = "PI", 0.1
    app.gains["P"].value = 3.0
    assert app.result is not None and not app.result.stable
    assert "Unstable" in app.output.value and "settling_time" not in app.numbers
    loop = cdpr.closed_loop(cdpr.pid_tf(app.controller_gains(), 0.1), cdpr.paper_motor().position_tf)
    assert app.numbers["pole_radius"] == pytest.approx(np.max(np.abs(ct.poles(loop))), rel=1e-12)
    assert app.numbers["pole_radius"] > 1
    assert_no_traceback(app)
    app.structure.value, app.dt.value, app.method.value = "PID", 0.01, "forward_euler"
    assert app.result is None and "forward_euler derivative filter unstable" in app.error
    assert_no_traceback(app)


def test_tuning_draws_the_step_loop_metrics_measured():
    app = TuningApp()
    m = app.result.metrics
    assert app.result.t is m.t and app.result.y is m.y
    np.testing.assert_array_equal(app._step.get_xdata(), m.t)
    np.testing.assert_array_equal(app._step.get_ydata(), m.y)
