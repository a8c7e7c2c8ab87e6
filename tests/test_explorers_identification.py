"""Tests of ``cdpr.explorers.identification_app``: the identification explorer (chapter 3.3.1): fit a motor model to the
shipped data or to your own CSV."""

from __future__ import annotations

import base64
import functools
import html
import json
import math
import re

import control as ct
import numpy as np
import pytest
from explorer_checks import assert_fresh, assert_stale, assert_user_words, visible_text

import cdpr
from cdpr.explorers import IdentificationApp, TuningApp
from cdpr.identification.datafile import plant_from_json


@pytest.fixture(scope="module")
def estimation():
    """The shipped data's estimation experiment."""
    return cdpr.load_step_data().estimation()


def test_identification_numbers_equal_the_api_for_each_model(estimation):
    app = IdentificationApp()
    d = estimation
    for model, fn in (("first order", cdpr.identify_first_order),
                      ("first order with dead time", functools.partial(cdpr.identify_first_order, max_delay=0.5)),
                      ("second order", cdpr.identification.identify_second_order)):
        for measurement in ("encoder", "instantaneous"):
            app.model.value, app.measurement.value = model, measurement
            ref = fn(d.time, d.pwm_percent, d.speed_deg_s, measurement=measurement)
            assert app.numbers["fit"] == ref.fit_percent
            if model == "second order":
                assert app.numbers["dc_gain"] == ref.dc_gain and app.numbers["pole_std"] == ref.standard_errors["pole"]
            else:
                assert app.numbers["gain"] == ref.gain and app.numbers["gain_std"] == ref.standard_errors["gain"]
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
def test_uploaded_csv_gives_the_fit_of_the_same_data(estimation, speed):
    app = IdentificationApp()
    assert app.load_csv(_csv(estimation, speed), "mine.csv")
    assert app.source.value == "uploaded file" and "cdpr-upload-ok" in app.upload_message.value
    assert app.output_column.value == ("encoder_counts" if speed == "counts" else "speed_rpm")
    # eq. 10 by hand: counts / 4480 rev · 60 / 0.01 s = rpm, times 6 = °/s
    y = estimation.counts / 4480 * 60 / 0.01 * 6 if speed == "counts" else estimation.speed_rpm * 6
    ref = cdpr.identify_first_order(estimation.time, estimation.pwm_percent, y)
    assert app.numbers["gain"] == pytest.approx(ref.gain, rel=1e-9)
    assert app.numbers["fit"] == pytest.approx(ref.fit_percent, rel=1e-9)


@pytest.mark.parametrize("edit,needle", [
    (lambda t: "\n".join(r.split(",")[0] + "," + r.split(",")[-1] if "," in r else r for r in t.splitlines()),
     "missing column: the file has the columns ['time_s', 'encoder_counts']"),
    (lambda t: t.replace("\n0.05,", "\n0.055,", 1), "non-uniform sampling"),
    (lambda t: "\n".join(r if i < 12 else r.rsplit(",", 1)[0] + ",nan" for i, r in enumerate(t.splitlines())),
     "NaN at row 11 (line 13)"),
])
def test_broken_csv_changes_nothing_but_the_message(estimation, edit, needle):
    app = IdentificationApp()
    assert app.load_csv(_csv(estimation), "good.csv")
    before = dict(app.numbers)
    assert not app.load_csv(edit(_csv(estimation)), "bad.csv")
    assert needle in app.upload_message.value
    assert "cdpr-error" in app.upload_message.value and "Traceback" not in app.upload_message.value
    assert app.numbers == before and app.table_name == "good.csv" and app.source.value == "uploaded file"
    # the fit still shown is good.csv's: greyed as not updated, naming the refused file, until an input changes
    assert_stale(app, "bad.csv was not loaded", "still good.csv")
    app.measurement.value = "instantaneous"
    assert_fresh(app)


def test_a_wrong_column_choice_or_a_file_without_a_step_shows_a_message_and_recovers(estimation):
    app = IdentificationApp()
    app.load_csv(_csv(estimation), "good.csv")
    good = dict(app.numbers)
    app.time_column.value = "pwm_percent"  # not a clock: the app says so in place of the results
    assert app.result is None and "the time column 'pwm_percent' must increase" in app.error
    assert "cdpr-error" in app.output.value
    app.time_column.value = "time_s"
    assert app.numbers == good
    text = "t,u,y\n" + "\n".join(f"{0.01 * i:.2f},50,{i}" for i in range(20))
    assert not app.load_csv(text, "flat.csv")
    assert "no step: the PWM column 'u' is 50 % on every row" in app.upload_message.value
    assert app.numbers == good


def _downloaded_model(app) -> str:
    """The JSON document behind the explorer's download link."""
    payload = re.search(r"download='cdpr_motor_model.json' class='cdpr-download' href='data:application/json;"
                        r"base64,([^']+)'", app.output.value).group(1)
    return base64.b64decode(payload).decode("utf-8")


def test_model_json_feeds_the_tuner(estimation):
    ident = IdentificationApp()
    text = _downloaded_model(ident)
    model = cdpr.identify_first_order(estimation.time, estimation.pwm_percent, estimation.speed_deg_s)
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
    ref = cdpr.control.loop_metrics(cdpr.control.pid_tf(gains), expected, horizon=tuner.horizon.value)
    assert tuner.numbers["settling_time"] == ref.settling_time
    assert tuner.numbers["overshoot"] == ref.overshoot
    with pytest.raises(ValueError, match="not a model"):
        plant_from_json('{"kind": "something else"}')
    with pytest.raises(ValueError, match="not a model"):
        plant_from_json("not json")


def test_identification_shows_the_models_own_description():
    app = IdentificationApp()
    assert html.escape(str(app.result)) in app.output.value
    assert json.loads(_downloaded_model(app))["description"] == str(app.result)


def _upload(app, name, data: bytes):
    app._on_upload({"new": [{"name": name, "content": data}]})


def test_a_spanish_excel_file_uploads_and_fits_as_its_numbers(estimation):
    """Semicolons, decimal commas, CR LF and cp1252 (Excel's "CSV" in a Spanish locale)."""
    d = estimation
    rows = ["tiempo (s);PWM (%);velocidad (°/s)"] + [
        f"{t:.2f};{u:g};{float(v)!r}".replace(".", ",")
        for t, u, v in zip(d.time, d.pwm_percent, d.speed_deg_s, strict=True)]
    app = IdentificationApp()
    _upload(app, "ensayo motor.csv", ("\r\n".join(rows) + "\r\n").encode("cp1252"))
    assert "cdpr-upload-ok" in app.upload_message.value and "ensayo motor.csv" in app.upload_message.value
    assert app.output_kind.value == "speed (°/s)"
    ref = cdpr.identify_first_order(d.time, d.pwm_percent, d.speed_deg_s)
    assert app.numbers["gain"] == pytest.approx(ref.gain, rel=1e-9)


def test_the_upload_help_lists_the_accepted_formats():
    text = visible_text(IdentificationApp().upload_message.value)
    assert "semicolons" in text and "decimal comma" in text and "header line" in text


def _first_order_csv(seed=2):
    """Synthetic first-order data from python-control: 25/(s + 3) sampled instantaneously at 0.01 s, a 60 % PWM
    step at 0.5 s, seeded white noise of 5 °/s (labelled synthetic)."""
    t = np.arange(600) * 0.01
    u = np.where(t < 0.5, 0.0, 60.0)
    y = ct.forced_response(ct.c2d(ct.tf([25.0], [1.0, 3.0]), 0.01), t, u).outputs
    y = y + np.random.default_rng(seed).normal(0.0, 5.0, t.size)
    return "# synthetic\ntime_s,pwm_percent,speed_deg_s\n" + "\n".join(
        f"{a:.2f},{b:g},{float(c)!r}" for a, b, c in zip(t, u, y, strict=True))


def test_a_parameter_the_data_do_not_determine_is_flagged_with_the_simpler_model():
    app = IdentificationApp()
    assert app.load_csv(_first_order_csv(), "first.csv")
    app.measurement.value = "instantaneous"
    assert "cdpr-fit-warning" not in app.output.value  # one pole: every parameter determined
    app.model.value = "second order"
    m = app.result
    assert not m.determined["second_pole"]
    assert "second_pole" in m.at_bounds or m.second_pole * m.dt > 1 or m.standard_errors["second_pole"] > m.second_pole
    text = visible_text(app.output.value)
    assert "The data do not determine the fast pole: the first-order model is enough." in text
    assert "Fast pole (not determined)" in text and "Slow pole (not determined)" not in text
    app.model.value = "first order with dead time"
    assert "do not determine the dead time: the first-order model is enough" in visible_text(app.output.value)
    assert not app.result.determined["delay"]


def test_a_fit_run_to_its_bound_is_flagged():
    """Noise-free first-order data: the fast pole runs to the search's bound, 10⁴/T = 10⁶ 1/s."""
    t = np.arange(300) * 0.01
    u = np.where(t < 0.5, 0.0, 60.0)
    y = ct.forced_response(ct.c2d(ct.tf([25.0], [1.0, 3.0]), 0.01), t, u).outputs
    m = cdpr.identification.identify_second_order(t, u, y, measurement="instantaneous")
    assert not m.determined["second_pole"]
    assert "second_pole" in m.at_bounds or m.second_pole * m.dt > 1 or m.standard_errors["second_pole"] > m.second_pole
    assert m.warnings() == (
        "the data do not determine the fast pole: the first-order model is enough",)
    assert math.isclose(m.pole, 3.0, rel_tol=1e-3)


def test_every_bad_input_is_said_in_the_users_words(estimation):
    app = IdentificationApp()
    app.encoder_ppr.text.value = 0.0
    assert_user_words(app.encoder_ppr.message.value, "Encoder (counts/rev)")
    headerless = "\n".join(_csv(estimation).splitlines()[2:])
    for name, text, label in (("no header.csv", headerless, "header line"),
                              ("short.csv", "t,u,y\n1,2,3", "data rows"),
                              ("fields.csv", _csv(estimation).replace("\n0.05,", "\n0.05,1,", 1), "fields")):
        assert not app.load_csv(text, name)
        assert_user_words(app.upload_message.value, name)
        assert label in visible_text(app.upload_message.value)
    assert app.load_csv(_csv(estimation), "good.csv")
    app.time_column.value = "pwm_percent"
    assert_user_words(app.output.value, "time column")
    app.time_column.value = "time_s"
    app.pwm_column.value = "encoder_counts"
    app.output_column.value = "pwm_percent"
    app.output_kind.value = "speed (°/s)"
    if app.result is None:  # a fit that falls or does not converge says so in words
        assert_user_words(app.output.value)
