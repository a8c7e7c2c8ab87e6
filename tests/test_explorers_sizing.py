"""Tests of ``cdpr.explorers.sizing_app``: the sizing explorer: the paper's §3.1 program (Fig. 7) as an ipywidgets app,
also served by Voilà."""

from __future__ import annotations

import html
import re
from dataclasses import fields

import pytest
from explorer_checks import (
    assert_blits,
    assert_fresh,
    assert_stale,
    assert_typed_message,
    identifiers,
    labels_in,
    walk_bounds,
)

import cdpr
from cdpr.explorers import SizingApp
from cdpr.sizing.dynamics import _path_check


@pytest.fixture(scope="module")
def app():
    return SizingApp()


def _shown(app, css):
    m = re.search(rf"class='{css}' data-value='([^']+)'>([^<]+)<", app.output.value)
    assert m, f"{css} not in the output"
    return float(m.group(1)), float(m.group(2))


def test_a_control_for_every_table1_input(app):
    assert isinstance(app, SizingApp)
    assert SizingApp is cdpr.explorers.SizingApp
    assert set(app.controls) | {"reading"} == {f.name for f in fields(cdpr.SizingInput)}
    assert app.reading.options == cdpr.sizing.SIZING_READINGS and app.reading.value == cdpr.SizingInput().reading
    for name, w in app.controls.items():
        assert w.value == pytest.approx(getattr(cdpr.SizingInput(), name))
        assert f"cdpr-{name.replace('_', '-')}" in w._dom_classes


def test_table1_numbers_equal_the_api(app):
    res = cdpr.size_actuators()
    for css, value in (("cdpr-torque", res.torque), ("cdpr-speed", res.speed),
                       ("cdpr-speed-rpm", res.speed_rpm), ("cdpr-power", res.power),
                       ("cdpr-power-hp", res.power_hp)):
        exact, text = _shown(app, css)
        assert exact == value
        assert text == pytest.approx(value, rel=5e-4) and float(f"{value:.4g}") == text  # four digits shown
    motor = cdpr.MotorSpec.from_paper()
    assert _shown(app, "cdpr-corner-load")[0] == res.corner_check(motor, "motoring").load
    assert _shown(app, "cdpr-rest-load")[0] == res.torque / motor.stall_torque
    assert app.image.value[:8] == b"\x89PNG\r\n\x1a\n"


def test_reading_switch_gives_the_api_numbers_of_that_reading():
    app = SizingApp()
    app.reading.value = "corrected"
    res = cdpr.size_actuators(cdpr.SizingInput(reading="corrected"))
    assert _shown(app, "cdpr-torque")[0] == res.torque
    assert _shown(app, "cdpr-speed")[0] == res.speed
    assert res.torque != cdpr.size_actuators(cdpr.SizingInput(reading="paper")).torque  # the switch matters


def test_typed_value_box_follows_the_slider_and_rejects_out_of_range():
    app = SizingApp()
    box = app.controls["payload"]
    box.text.value = 2.5  # typed in range: taken
    assert box.value == box.slider.value == 2.5
    assert _shown(app, "cdpr-torque")[0] == cdpr.size_actuators(cdpr.SizingInput(payload=2.5)).torque
    box.text.value = 25.0  # typed out of range: kept as it was, with a message
    assert box.value == 2.5 and app.result is not None
    assert "between 0.1 and 20" in box.message.value and box.message.layout.display == "block"
    assert "Traceback" not in app.output.value
    box.slider.value = 3.0  # the slider moves the box and clears the message
    assert box.text.value == 3.0 and box.message.layout.display == "none"


def test_changing_payload_time_law_and_motor_updates(app):
    app.controls["payload"].value = 2.0
    app.time_law.value = "quintic"
    app.stall_torque.value = 5.0
    inp = cdpr.SizingInput(payload=2.0)
    res = cdpr.size_actuators(inp, "quintic")
    assert _shown(app, "cdpr-torque")[0] == res.torque
    assert _shown(app, "cdpr-speed")[0] == res.speed
    motor = cdpr.MotorSpec(5.0, cdpr.units.rpm_to_rad_s(app.free_speed_rpm.value))
    assert _shown(app, "cdpr-corner-load")[0] == pytest.approx(res.corner_check(motor, "motoring").load)
    path = _path_check(inp, motor, "quintic", "forward")
    assert _shown(app, "cdpr-path-load")[0] == pytest.approx(path.load)
    app.rotor_inertia.value = 0.01
    prof = cdpr.size_actuators(inp, "quintic", rotor_inertia=0.01)
    assert _shown(app, "cdpr-dynamic-torque")[0] == pytest.approx(abs(prof.drum_torque).max())


@pytest.mark.parametrize("name,value,needle", [
    ("min_tension_factor", 0.6, "'Min. tension factor' = 0.6"),
    ("x_final", 2.5, "'X final (m)' must be"),
    ("dimension_factor", 1.05, "'Dimension factor' must be > "),
])
def test_infeasible_input_shows_a_message_then_recovers(name, value, needle):
    app = SizingApp()
    good = app.output.value
    app.controls[name].value = value
    assert app.result is None and needle in app.error and name not in app.error  # the label, not the parameter
    assert "cdpr-error" in app.output.value and html.escape(needle, quote=False) in app.output.value
    assert "Traceback" not in app.output.value
    app.controls[name].value = getattr(cdpr.SizingInput(), name)
    assert app.result is not None and app.output.value == good


def test_verdict_leads_along_the_path_and_names_each_convention():
    """The profile's torque pulls cable in and its speed counts paying out: the drop lowers the payload, so along
    the path the motor brakes (|τ|/τ_s - |ω|/ω_0, by hand here) and run backwards it motors (|τ|/τ_s + |ω|/ω_0);
    the corner (peak torque with peak speed) is shown as the lifting bound, named, after the along-path verdict."""
    app = SizingApp()
    m = re.search(r"class='cdpr-path-quadrant'>(\w+)<", app.output.value)
    assert m and m.group(1) == "braking"
    motor = cdpr.MotorSpec.from_paper()
    prof = cdpr.size_actuators(cdpr.SizingInput(), app.time_law.value)
    tau, om = abs(prof.drum_torque) / motor.stall_torque, abs(prof.drum_speed) / motor.free_speed
    assert _shown(app, "cdpr-path-load")[0] == pytest.approx((tau - om).max(), rel=1e-12)
    assert _shown(app, "cdpr-reverse-load")[0] == pytest.approx((tau + om).max(), rel=1e-12)
    note = app.output.value[app.output.value.index("<p>"):]
    assert note.index("Along the path the motor carries the move") < note.index("Corner bound") < note.index(
        "at rest")
    app.stall_torque.value = 1.2  # below the peak static torque: short along the path and at rest
    note = app.output.value[app.output.value.index("<p>"):]
    assert "Along the path the motor is short" in note and "Traceback" not in note


def test_every_refusal_names_the_fields_in_the_users_words():
    app = SizingApp()
    refused = walk_bounds(app)
    assert {name for name, _, _ in refused} >= {"x_final", "y_final", "dimension_factor", "min_tension_factor"}
    for name, value, msg in refused:
        assert not identifiers(msg), (name, value, msg)
        assert labels_in(msg, app), (name, value, msg)
    assert_typed_message(app.controls["y_final"], 7.0)


def test_an_error_greys_the_last_result_until_the_inputs_are_fixed():
    app = SizingApp()
    png = app.image.value
    app.controls["x_final"].value = 2.5  # beyond the 0.9 m desired workspace
    assert_stale(app, "'X final (m)' must be", "Workspace length (m)")
    assert app.image.value == png and app.result is None  # the old figure stays, greyed
    app.controls["x_final"].value = 0.6
    assert_fresh(app)
    box = app.controls["payload"]
    box.text.value = 25.0  # typed out of range: the result is no longer what the box shows
    assert_stale(app, "Payload (kg) must be between 0.1 and 20 kg")
    box.text.value = 2.0
    assert_fresh(app)
    assert app.numbers["torque"] == cdpr.size_actuators(cdpr.SizingInput(payload=2.0, x_final=0.6)).torque


def test_a_new_payload_is_drawn_over_the_saved_background():
    """The heading says the payload: a text drawn with the data, not a title that would redraw the whole figure."""
    app = SizingApp(grid=(24, 12), dpi=40)

    def change():
        app.controls["payload"].value = 0.95 * app.controls["payload"].value  # the limits and colours still fit

    assert_blits(app, change)
    assert f"payload {app.controls['payload'].value:.3g} kg" in app.plot.headings[0].get_text()
