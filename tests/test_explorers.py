"""The explorers: each shown number equals the package's own computation for the same inputs.

The explorers add no model of their own, so the reference for a shown
number is the package function called directly (and, where one exists, a
closed form or python-control). Errors from the package show as messages.
"""

from __future__ import annotations

import html
import json
import math

import control as ct
import numpy as np
import pytest

import cdpr
from cdpr.explorers import IdentificationApp, MovesApp, TuningApp, WorkspaceApp
from cdpr.explorers.identification import model_json, plant_from_json


def _no_traceback(app):
    assert "Traceback" not in app.output.value


# ----------------------------------------------------------------- workspace
@pytest.fixture(scope="module")
def workspace():
    return WorkspaceApp()


def test_workspace_area_and_point_tensions_equal_the_api(workspace):
    c = workspace.controls
    c["frame_width"].value, c["payload"].value, c["t_min"].value, c["t_max"].value = 1.4, 2.0, 1.5, 60.0
    c["x"].value, c["y"].value = 0.5, 0.2
    rob = cdpr.Robot(1.4, c["frame_height"].value, c["effector_width"].value, c["effector_height"].value,
                     cdpr.table1_robot().pulley_radius)
    ws = cdpr.feasible_workspace(rob, 2.0, t_min=1.5, t_max=60.0, n=(160, 80))
    assert workspace.numbers["area"] == ws.area
    tl, tr = cdpr.cable_tensions(rob, 0.5, 0.2, 2.0)
    assert workspace.numbers["t_left"] == float(tl) and workspace.numbers["t_right"] == float(tr)
    assert "is feasible" in workspace.output.value
    workspace.limit_t_max.value = False  # no upper limit
    assert workspace.numbers["area"] == cdpr.feasible_workspace(rob, 2.0, t_min=1.5, n=(160, 80)).area
    workspace.limit_t_max.value = True


def test_workspace_tensions_at_the_centre_line_match_the_closed_form():
    # At x = W/2 both legs are a = b = (W - w)/2 and the two tensions are equal; the vertical balance
    # 2 T d / L = m g gives T = m g L / (2 d), with d = H - y - h/2 and L = sqrt(a² + d²).
    app = WorkspaceApp()
    rob = cdpr.table1_robot()
    x, y, m = rob.frame_width / 2, 0.15, cdpr.SizingInput().payload
    app.controls["x"].value, app.controls["y"].value = x, y
    a, d = (rob.frame_width - rob.effector_width) / 2, rob.frame_height - y - rob.effector_height / 2
    expected = m * 9.81 * math.hypot(a, d) / (2 * d)
    assert app.numbers["t_left"] == pytest.approx(expected, rel=1e-12)
    assert app.numbers["t_right"] == pytest.approx(expected, rel=1e-12)


def test_workspace_point_outside_the_frame_and_bad_inputs_give_messages():
    app = WorkspaceApp()
    app.controls["x"].value = 2.9  # beyond the 1.278 m frame
    assert app.result is not None and math.isnan(app.numbers["t_left"])
    assert "outside the frame" in app.output.value
    app.controls["t_min"].value = 40.0  # above t_max = 30 N: the package refuses
    assert app.result is None and "t_max" in app.error and "cdpr-error" in app.output.value
    _no_traceback(app)
    app.controls["t_min"].value = 0.0
    app.controls["effector_width"].value = 0.5
    app.controls["frame_width"].value = 0.4
    assert app.result is None and "effector_width" in app.error
    _no_traceback(app)


# ------------------------------------------------------------ identification
@pytest.fixture(scope="module")
def shipped():
    return cdpr.load_step_data().estimation()


def test_identification_numbers_equal_the_api_for_each_model(shipped):
    app = IdentificationApp()
    d = shipped
    for model, fn in (("first order", cdpr.identify_first_order),
                      ("first order with dead time", cdpr.identify_first_order_dead_time),
                      ("second order", cdpr.identify_second_order)):
        for measurement in ("encoder", "instantaneous"):
            app.model.value, app.measurement.value = model, measurement
            ref = fn(d.time, d.pwm_percent, d.speed_deg_s, measurement=measurement)
            assert app.numbers["fit"] == ref.fit_percent
            if model == "second order":
                assert app.numbers["dc_gain"] == ref.dc_gain and app.numbers["pole_std"] == ref.pole_std
            else:
                assert app.numbers["gain"] == ref.gain and app.numbers["gain_std"] == ref.gain_std
                assert app.numbers["pole"] == ref.pole
            residual = d.speed_deg_s - ref.simulate(d.pwm_percent)
            assert app.numbers["rms_residual"] == pytest.approx(np.sqrt(np.mean(residual ** 2)), rel=1e-12)
    assert "delay" not in app.numbers  # the last model shown has no dead time


def _csv(d, speed: str = "counts") -> str:
    out = "# my motor, 12 V supply\ntime_s,pwm_percent," + ("encoder_counts" if speed == "counts" else "speed_rpm")
    values = d.counts if speed == "counts" else d.speed_rpm
    return out + "\n" + "\n".join(f"{t:.2f},{u:g},{float(v)!r}" for t, u, v in zip(d.time, d.pwm_percent, values,
                                                                             strict=True)) + "\n"


@pytest.mark.parametrize("speed", ["counts", "rpm"])
def test_uploaded_csv_gives_the_fit_of_the_same_data(shipped, speed):
    app = IdentificationApp()
    assert app.load_csv(_csv(shipped, speed), "mine.csv")
    assert app.source.value == "uploaded file" and "cdpr-upload-ok" in app.upload_message.value
    assert app.output_column.value == ("encoder_counts" if speed == "counts" else "speed_rpm")
    # eq. 10 by hand: counts / 4480 rev · 60 / 0.01 s = rpm, times 6 = °/s
    y = shipped.counts / 4480 * 60 / 0.01 * 6 if speed == "counts" else shipped.speed_rpm * 6
    ref = cdpr.identify_first_order(shipped.time, shipped.pwm_percent, y)
    assert app.numbers["gain"] == pytest.approx(ref.gain, rel=1e-9)
    assert app.numbers["fit"] == pytest.approx(ref.fit_percent, rel=1e-9)


@pytest.mark.parametrize("edit,needle", [
    (lambda t: "\n".join(r.split(",")[0] + "," + r.split(",")[-1] if "," in r else r for r in t.splitlines()),
     "missing column: the file has the columns ['time_s', 'encoder_counts']"),
    (lambda t: t.replace("\n0.05,", "\n0.055,", 1), "non-uniform sampling"),
    (lambda t: "\n".join(r if i < 12 else r.rsplit(",", 1)[0] + ",nan" for i, r in enumerate(t.splitlines())),
     "NaN at row 11 (line 13)"),
])
def test_broken_csv_changes_nothing_but_the_message(shipped, edit, needle):
    app = IdentificationApp()
    assert app.load_csv(_csv(shipped), "good.csv")
    before = dict(app.numbers)
    assert not app.load_csv(edit(_csv(shipped)), "bad.csv")
    assert needle in app.upload_message.value
    assert "cdpr-error" in app.upload_message.value and "Traceback" not in app.upload_message.value
    assert app.numbers == before and app.table_name == "good.csv" and app.source.value == "uploaded file"


def test_a_wrong_column_choice_or_a_file_without_a_step_shows_a_message_and_recovers(shipped):
    app = IdentificationApp()
    app.load_csv(_csv(shipped), "good.csv")
    good = dict(app.numbers)
    app.time_column.value = "pwm_percent"  # not a clock: the app says so in place of the results
    assert app.result is None and "time must increase" in app.error and "cdpr-error" in app.output.value
    app.time_column.value = "time_s"
    assert app.numbers == good
    text = "t,u,y\n" + "\n".join(f"{0.01 * i:.2f},50,{i}" for i in range(20))
    assert not app.load_csv(text, "flat.csv")
    assert "no step: the PWM column 'u' is 50 % on every row" in app.upload_message.value
    assert app.numbers == good


def test_model_json_feeds_the_tuner(shipped):
    ident = IdentificationApp()
    text = model_json(ident.result)
    model = cdpr.identify_first_order(shipped.time, shipped.pwm_percent, shipped.speed_deg_s)
    plant, description = plant_from_json(text)
    expected = model.position_tf
    np.testing.assert_allclose(plant.num[0][0], expected.num[0][0], rtol=1e-12)
    np.testing.assert_allclose(plant.den[0][0], expected.den[0][0], rtol=1e-12)
    assert "first order" in description
    assert "cdpr-download" in ident.output.value and "data:application/json;base64," in ident.output.value
    tuner = TuningApp()
    tuner.use_model(text)
    assert tuner.plant_choice.value == "identified model"
    gains = cdpr.paper_gains()["PID"]
    ref = cdpr.loop_metrics(cdpr.pid_tf(gains), expected, horizon=tuner.horizon.value)
    assert tuner.numbers["settling_time"] == ref.settling_time
    assert tuner.numbers["overshoot"] == ref.overshoot
    with pytest.raises(ValueError, match="not a model"):
        plant_from_json('{"kind": "something else"}')
    with pytest.raises(ValueError, match="not a model"):
        plant_from_json("not json")


# ------------------------------------------------------------------- tuning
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
    _no_traceback(app)
    app.structure.value, app.dt.value, app.method.value = "PID", 0.01, "forward_euler"
    assert app.result is None and "forward_euler derivative filter unstable" in app.error
    _no_traceback(app)


# -------------------------------------------------------------------- moves
@pytest.fixture(scope="module")
def moves():
    return MovesApp()


def test_moves_numbers_equal_the_api(moves):
    c = moves.controls
    c["duration"].value, c["gap"].value, c["payload"].value = 1.5, 0.1, 0.8
    rob = cdpr.table1_robot()
    start, end = (c["x_start"].value, c["y_start"].value), (c["x_end"].value, c["y_end"].value)
    for load in (True, False):
        moves.load.value = load
        ref = cdpr.simulate_move(rob, start, end, 1.5, gap=0.1, mass=0.8, load=load)
        assert moves.numbers["max_deviation"] == 1e3 * ref.max_deviation
        assert moves.numbers["final_error"] == 1e3 * ref.final_error
        assert moves.numbers["max_deviation_percent"] == ref.max_deviation_percent
        assert moves.numbers["peak_command_left"] == pytest.approx(np.degrees(abs(ref.q_reference[0]).max()))
        cable = cdpr.CableStiffness(c["youngs_modulus"].value * 1e9, c["diameter"].value * 1e-3)
        share = cdpr.stretch_share(rob, ref, 0.8, cable)
        assert moves.numbers["combined_deviation"] == 1e3 * share.combined
        assert moves.numbers["stretch_deviation"] == 1e3 * share.stretch
    moves.elastic.value = False
    assert "combined_deviation" not in moves.numbers and moves.result.stretched is None


def test_moves_time_law_is_the_packages(moves):
    moves.elastic.value, moves.load.value = False, True
    moves.time_law.value = "constant"
    c = moves.controls
    start, end = (c["x_start"].value, c["y_start"].value), (c["x_end"].value, c["y_end"].value)
    ref = cdpr.simulate_move(cdpr.table1_robot(), start, end, c["duration"].value, gap=c["gap"].value,
                             mass=c["payload"].value, time_law="constant")
    assert moves.numbers["max_deviation"] == 1e3 * ref.max_deviation
    assert "constant speed" in moves.output.value
    moves.time_law.value = "quintic"
    assert moves.numbers["max_deviation"] != 1e3 * ref.max_deviation


def test_moves_errors_show_as_messages():
    app = MovesApp()
    app.controls["duration"].value = 0.5
    app.controls["gap"].value = 0.8  # |gap| > duration: the package refuses
    assert app.result is None and "gap must" in app.error
    _no_traceback(app)
    app.controls["gap"].value = 0.0
    app.controls["x_end"].value = app.controls["x_start"].value
    app.controls["y_end"].value = app.controls["y_start"].value
    assert app.result is None and "end point must differ" in app.error


def test_identification_shows_the_models_own_description():
    app = IdentificationApp()
    assert html.escape(str(app.result.model)) in app.output.value
    assert json.loads(model_json(app.result))["description"] == str(app.result.model)


def test_tuning_draws_the_step_loop_metrics_measured():
    app = TuningApp()
    m = app.result.metrics
    assert app.result.t is m.t and app.result.y is m.y
    np.testing.assert_array_equal(app._step.get_xdata(), m.t)
    np.testing.assert_array_equal(app._step.get_ydata(), m.y)
