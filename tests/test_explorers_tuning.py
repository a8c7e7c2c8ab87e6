"""Tests of ``cdpr.explorers.tuning_app``: the tuning explorer (chapter 3.3.2): a PID, PI or PD on the motor, its
discrete closed-loop step."""

from __future__ import annotations

import json
import math
import re

import control as ct
import numpy as np
import pytest
from explorer_checks import assert_blits, assert_fresh, assert_stale, assert_user_words, visible_text

import cdpr
from cdpr.explorers import TuningApp
from cdpr.explorers.tuning_app import _GAINS, controller_from_json, controller_json
from references import assert_no_traceback


def _step(controller, plant, horizon):
    t = np.arange(0.0, horizon, controller.dt)
    return t, ct.step_response(cdpr.control.closed_loop(controller, plant), T=t).outputs


@pytest.mark.parametrize("structure", ["PID", "PI", "PD"])
def test_tuning_table4_preset_equals_the_api(structure):
    app = TuningApp()
    app.structure.value = structure
    app.preset.click()
    gains = cdpr.paper_gains()[structure]
    ctrl = cdpr.control.pid_tf(gains)
    ref = cdpr.control.loop_metrics(ctrl, cdpr.paper_motor().position_tf, horizon=app.horizon.value)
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
    ref = cdpr.control.loop_metrics(cdpr.control.pid_tf(cdpr.paper_gains()["PID"], 0.02, "tustin"),
                                    cdpr.paper_motor().position_tf, horizon=app.horizon.value)
    assert app.numbers["settling_time"] == ref.settling_time and app.numbers["damping"] == ref.damping


def test_tuning_by_specification_uses_the_tuner():
    app = TuningApp()
    app.structure.value = "PD"
    app.settling_target.value = 1.5
    app.tune.click()
    tuned = cdpr.tune_controller(cdpr.paper_motor().position_tf, "PD", 1.5, dt=0.01)
    assert app.gains["P"].value == pytest.approx(tuned.gains.P, rel=1e-12)
    assert app.numbers["settling_time"] == pytest.approx(tuned.settling_time, abs=0.011)
    app.structure.value = "PI"  # a PI on this plant cannot settle in 1.5 s: a message, gains unchanged
    before = app.gains["P"].value
    app.tune.click()
    assert "out of reach" in app.tune_message.value and app.gains["P"].value == before
    assert_user_words(app.tune_message.value, "Settling time (s)")  # the field, the fastest PI and what to do
    assert "Damping ratio ζ" in visible_text(app.tune_message.value)


def test_tuning_by_damping_specification():
    """ζ = 0.5 in the explorer: the tuner's gains, and an overshoot near the closed form exp(-πζ/√(1-ζ²)) = 16.3 %."""
    app = TuningApp()
    app.structure.value = "PD"
    app.damping_target.value = 0.5
    app.tune.click()
    tuned = cdpr.tune_controller(cdpr.paper_motor().position_tf, "PD", 1.5, damping=0.5, dt=cdpr.units.PAPER_DT)
    assert app.gains["P"].value == pytest.approx(tuned.gains.P, rel=1e-12)
    assert app.numbers["overshoot"] == pytest.approx(100 * math.exp(-math.pi * 0.5 / math.sqrt(0.75)), rel=0.05)


def test_unstable_loop_warns_and_bad_discretisation_is_said_in_the_inputs_words():
    app = TuningApp()
    app.structure.value, app.dt.value = "PI", 0.1
    app.gains["P"].value = 3.0
    assert app.result is not None and not app.result.stable
    assert "Unstable" in app.output.value and "settling_time" not in app.numbers
    loop = cdpr.control.closed_loop(cdpr.control.pid_tf(app.controller_gains(), 0.1), cdpr.paper_motor().position_tf)
    assert app.numbers["pole_radius"] == pytest.approx(np.max(np.abs(ct.poles(loop))), rel=1e-12)
    assert app.numbers["pole_radius"] > 1
    assert_no_traceback(app)
    app.structure.value, app.dt.value, app.method.value = "PID", 0.01, "forward_euler"
    # Table 4's N = 285 rad/s: N dt = 2.85, and forward Euler's filter pole 1 - N dt = -1.85 lies outside |z| = 1
    assert app.result is None and "2.85" in app.error and "below 200 rad/s" in app.error
    with pytest.raises(ValueError, match="derivative filter unstable"):  # the package agrees
        cdpr.control.pid_tf(app.controller_gains(), 0.01, "forward_euler")
    assert_user_words(app.output.value, "N, filter")
    assert_user_words(app.output.value, "Discretisation")
    assert_stale(app, "Cannot build this loop", "N, filter")  # the last figure, its "stable" title, greyed
    assert_no_traceback(app)
    app.method.value = "tustin"  # the cause goes: so do the message and the grey
    assert app.result is not None and "cdpr-error" not in app.output.value
    assert_fresh(app)


def test_tuning_draws_the_step_loop_metrics_measured():
    app = TuningApp()
    m = app.result.metrics
    assert app.result.t is m.t and app.result.y is m.y
    np.testing.assert_array_equal(app._step.get_xdata(), m.t)
    np.testing.assert_array_equal(app._step.get_ydata(), m.y)


def test_the_tuners_message_clears_when_its_cause_does():
    app = TuningApp()
    app.dt.value, app.settling_target.value = 0.1, 0.3
    app.tune.click()  # too short for the sample time: a message
    assert "Cannot tune" in app.tune_message.value
    app.gains["P"].value = 0.25  # another controller: the message about the last one goes
    assert app.tune_message.value == ""
    app.tune.click()
    assert "Cannot tune" in app.tune_message.value
    app.settling_target.value = 8.0  # another specification: the message goes too
    assert app.tune_message.value == ""


def test_a_too_short_specification_is_said_in_the_inputs_words():
    app = TuningApp()
    app.dt.value, app.settling_target.value = 0.1, 0.3
    app.tune.click()
    assert "0.5 s" in app.tune_message.value
    assert_user_words(app.tune_message.value, "Settling time (s)")
    assert_user_words(app.tune_message.value, "Sample time (s)")


def test_switching_structure_after_tune_keeps_a_controller_of_that_structure():
    """A tuned PD has I = 0; as a PI that would be a P controller: the PI gets Table 4's gains instead."""
    app = TuningApp()
    app.structure.value = "PD"
    app.tune.click()
    assert app.gains["I"].value == 0 and app.result.gains.structure == "PD"
    app.structure.value = "PI"
    assert app.result.gains.structure == "PI" and app.result.gains == cdpr.paper_gains()["PI"]
    assert "Table 4" in app.tune_message.value
    assert_user_words(app.tune_message.value)
    app.gains["D"].value = 0.01
    app.structure.value = "PID"  # I and D both > 0 now: nothing to replace
    assert app.result.gains.structure == "PID" and app.gains["I"].value == cdpr.paper_gains()["PI"].I
    assert app.tune_message.value == ""


def _open_loop(app):
    return app.result.controller * ct.c2d(app.plant(), app.dt.value, method="zoh")


def _response(tf, w, dt):
    """Frequency response of a discrete ``tf`` at ``w`` (rad/s) by polynomial evaluation at z = exp(j w dt)."""
    z = np.exp(1j * np.asarray(w) * dt)
    return np.polyval(tf.num[0][0], z) / np.polyval(tf.den[0][0], z)


@pytest.mark.parametrize("structure", ["PID", "PI", "PD"])
def test_bode_and_margins_against_python_control(structure):
    app = TuningApp()
    app.structure.value = structure
    app.preset.click()
    r, dt = app.result, app.dt.value
    loop = _open_loop(app)
    # python-control's own margins, by its frequency-response method on a fine grid
    w = np.geomspace(1e-2, np.pi / dt, 20000)
    gm, pm, _, wpc, wgc, _ = ct.stability_margins(ct.frd(loop, w), method="frd")
    assert r.phase_margin == pytest.approx(pm, abs=0.01) and r.gain_crossover == pytest.approx(wgc, rel=1e-3)
    assert app.numbers["phase_margin"] == r.phase_margin
    if math.isfinite(gm):
        assert app.numbers["gain_margin"] == pytest.approx(20 * np.log10(gm), abs=0.01)
        assert r.phase_crossover == pytest.approx(wpc, rel=1e-3)
    # and by definition: |L| = 1 at the gain crossover, where the phase is the margin above -180°
    at = _response(loop, r.gain_crossover, dt)
    assert abs(at) == pytest.approx(1.0, rel=1e-4)
    assert np.degrees(np.angle(at)) % 360 == pytest.approx((r.phase_margin - 180) % 360, abs=0.01)
    np.testing.assert_allclose(r.magnitude, np.abs(_response(loop, r.omega, dt)), rtol=1e-9)
    assert r.omega[-1] == pytest.approx(np.pi / dt, rel=2e-3)  # up to the Nyquist frequency
    np.testing.assert_array_equal(app._mag.get_xdata(), r.omega)  # the figure draws what compute gave
    assert "gain margin" in app._ax_mag.get_title() and "phase margin" in app._ax_mag.get_title()
    if math.isfinite(r.gain_crossover):
        assert app._pm_mark.get_xdata()[0] == r.gain_crossover


def test_the_pwm_plot_is_the_controllers_output_during_the_step():
    app = TuningApp()
    app.step_size.value = 20.0
    r = app.result
    c, g = r.controller, ct.c2d(app.plant(), app.dt.value, method="zoh")
    effort = ct.step_response(ct.feedback(c, g), T=r.t).outputs  # u = C/(1 + C G) r, python-control's own
    np.testing.assert_allclose(r.effort, effort, rtol=1e-6, atol=1e-6)  # of a peak of 11 PWM % per °
    np.testing.assert_allclose(app._effort.get_ydata(), 20.0 * effort, rtol=1e-6, atol=2e-5)
    assert app.numbers["peak_pwm"] == pytest.approx(20.0 * np.max(np.abs(effort)), rel=1e-9)


def test_the_exported_controller_loads_back_and_its_difference_equation_runs():
    app = TuningApp()
    app.structure.value, app.method.value, app.dt.value = "PD", "tustin", 0.02
    app.preset.click()
    doc = controller_json(app.result.gains, app.result.controller, app.method.value)
    assert json.loads(doc)["kind"] == "cdpr controller"
    assert "cdpr-controller-download" in app.output.value and "data:application/json;base64," in app.output.value
    other = TuningApp()
    other.use_controller(doc)
    assert (other.structure.value, other.method.value, other.dt.value) == ("PD", "tustin", 0.02)
    assert other.numbers == app.numbers
    # the difference equation, run as a microcontroller would, is python-control's discrete response
    text = json.loads(doc)["difference_equation"]
    assert text == visible_text(app.output.value.split("cdpr-difference-equation'>")[1].split("</code>")[0])
    rhs = text.split("=", 1)[1].replace(" ", "")
    terms = re.findall(r"([+-]?)([0-9.e+-]*?)([ue])\[k(?:-(\d+))?\]", rhs)
    rng = np.random.default_rng(0)
    e = rng.normal(size=50)
    u = np.zeros_like(e)
    for k in range(e.size):
        for sign, mag, name, lag in terms:
            i = k - int(lag or 0)
            if i >= 0:
                u[k] += (-1 if sign == "-" else 1) * float(mag or 1) * (u if name == "u" else e)[i]
    t = np.arange(e.size) * 0.02
    np.testing.assert_allclose(u, ct.forced_response(app.result.controller, t, e).outputs, rtol=1e-5, atol=1e-6)
    with pytest.raises(ValueError, match="not a controller saved by the tuner"):
        controller_from_json('{"kind": "cdpr controller"}')


def test_difference_equation_by_hand():
    """Backward Euler PI, P + I dt z/(z - 1): u[k] = u[k-1] + (P + I dt) e[k] - P e[k-1]."""
    assert cdpr.control.difference_equation(cdpr.control.pid_tf(cdpr.PIDGains(P=0.5, I=4.0), 0.05)) == \
        "u[k] = u[k-1] + 0.7 e[k] - 0.5 e[k-1]"
    assert cdpr.control.difference_equation(cdpr.control.pid_tf(cdpr.PIDGains(P=0.3), 0.01)) == "u[k] = 0.3 e[k]"


def _messages(app):
    return [app.output.value, app.tune_message.value, app.model_message.value,
            *(w.message.value for w in app.gains.values())]


def test_every_bad_input_is_said_in_the_users_words():
    """Each field with bad values: every message names the field's label and holds no Python name."""
    app = TuningApp()
    for key, (label, lo, hi, _step) in _GAINS.items():
        for bad in (lo - 1.0, hi * 10 + 1, float("nan")):
            app.gains[key].text.value = bad
            assert_user_words(app.gains[key].message.value, label.split(" (")[0])
    for w, label in ((app.dt, "Sample time (s)"), (app.horizon, "Step shown (s)"), (app.step_size, "Step size (°)"),
                     (app.settling_target, "Settling time (s)"), (app.damping_target, "Damping ratio ζ")):
        w.text.value = -5.0
        assert_user_words(w.message.value, label)
    app.method.value = "forward_euler"
    assert_user_words(app.output.value, "Discretisation")
    app.method.value = "backward_euler"
    for name, content in (("bad.json", b"not json"), ("other.json", b'{"kind": "something else"}'),
                          ("gains.json", b'{"kind": "cdpr controller", "gains": {}}'), ("latin.json", b"\xff\xfe")):
        app._on_model_upload({"new": [{"name": name, "content": content}]})
        assert_user_words(app.model_message.value, name)
    for message in _messages(app):
        if message:
            assert_user_words(message)


def test_the_blitted_figure_is_the_fully_drawn_one():
    """After a change drawn over the saved background, a full redraw gives the same pixels."""
    app = TuningApp(dpi=40)

    def change():
        app.gains["P"].value = 0.25  # limits unchanged: only the data artists are drawn, over the saved background
        app.step_size.value = 9.0  # the PWM plot's heading says the step: a text drawn with the data

    assert_blits(app, change)
    assert app._effort_heading.get_text() == "PWM for a 9° step"

