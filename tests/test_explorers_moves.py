"""Tests of ``cdpr.explorers.moves_app``: the moves explorer (chapter 4): a straight move of the Table 1 robot
through the two motor drives."""

from __future__ import annotations

import base64
import io
import re
from dataclasses import replace

import numpy as np
import pytest
from explorer_checks import assert_fresh, assert_stale, assert_typed_message, identifiers, labels_in, walk_bounds

import cdpr
from cdpr.explorers import MovesApp
from references import assert_no_traceback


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
        line = replace(rob, cable_modulus=c["youngs_modulus"].value * 1e9, cable_diameter=c["diameter"].value * 1e-3)
        share = cdpr.motion.stretch_share(line, ref, 0.8)
        assert moves.numbers["combined_deviation"] == 1e3 * share.max_stretched_deviation
        assert moves.numbers["stretch_deviation"] == 1e3 * share.stretch_alone
    moves.elastic.value = False
    assert "combined_deviation" not in moves.numbers and moves.result.stretched.size == 0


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
    assert app.result is None and "'Right motor late by (s)' must" in app.error
    assert_no_traceback(app)
    app.controls["gap"].value = 0.0
    app.controls["x_end"].value = app.controls["x_start"].value
    app.controls["y_end"].value = app.controls["y_start"].value
    assert app.result is None and "end point must differ" in app.error


def test_a_payload_the_motors_cannot_hold_is_said_as_one():
    """The PWM the message gives is the package's own refusal's number (its hold check, in cdpr.control.drive)."""
    app = MovesApp()
    c = app.controls
    start, end = (c["x_start"].value, c["y_start"].value), (c["x_end"].value, c["y_end"].value)
    with pytest.raises(ValueError, match="initial_load") as err:
        cdpr.simulate_move(cdpr.table1_robot(), start, end, c["duration"].value, mass=4.5)
    need = abs(float(re.search(r"got (-?[\d.]+)", str(err.value)).group(1)))
    c["payload"].value = 4.5
    m = re.fullmatch(r"the (left|right) motor cannot hold 4.5 kg here: it would need (\d+) % PWM at the start "
                     r"\(at most 100 %\); lighten 'Payload \(kg\)' or untick 'The payload's weight loads the drums'",
                     app.error)
    assert m and int(m.group(2)) == round(need)
    assert_stale(app, "cannot hold 4.5 kg")
    app.load.value = False  # the weight off the drums: the move runs
    assert_fresh(app)


def test_every_refusal_names_the_fields_in_the_users_words():
    app = MovesApp()
    refused = walk_bounds(app)
    with app.hold_updates():
        app.controls["duration"].value, app.controls["gap"].value = 0.2, -1.0
    app.update(draw=False)
    refused.append(("gap", -1.0, app.error))
    with app.hold_updates():
        app.controls["duration"].value, app.controls["payload"].value = 2.0, 0.0
    app.update(draw=False)
    refused.append(("gap", -1.0, app.error))
    with app.hold_updates():
        app.controls["gap"].value, app.controls["payload"].value = 0.0, 1.0
        app.controls["youngs_modulus"].value, app.controls["diameter"].value = 0.1, 0.1
    app.update(draw=False)
    refused.append(("youngs_modulus", 0.1, app.error))
    assert {name for name, _, _ in refused} >= {"payload", "gap", "youngs_modulus"}
    for name, value, msg in refused:
        assert msg and not identifiers(msg), (name, value, msg)
        assert labels_in(msg, app), (name, value, msg)
    assert_typed_message(app.controls["duration"], 12.0)
    assert "duration" in app.stale
    app.controls["duration"].text.value = app.controls["duration"].value  # the value it kept, typed back
    assert "duration" not in app.stale and app.controls["duration"].message.layout.display == "none"


def test_the_csv_download_holds_the_paths_shown():
    app = MovesApp()
    link = re.search(r"download='move_paths.csv' class='cdpr-download' href='data:text/csv;base64,([^']+)'",
                     app.download.value)
    assert link
    text = base64.b64decode(link.group(1)).decode("ascii")
    header = text.splitlines()[0].split(",")
    assert header == ["time_s", "desired_x_m", "desired_y_m", "simulated_x_m", "simulated_y_m", "deviation_m",
                      "stretched_x_m", "stretched_y_m"]
    data = np.loadtxt(io.StringIO(text), delimiter=",", skiprows=1)
    c = app.controls
    ref = cdpr.simulate_move(cdpr.table1_robot(), (c["x_start"].value, c["y_start"].value),
                             (c["x_end"].value, c["y_end"].value), c["duration"].value, mass=c["payload"].value)
    assert data.shape == (ref.t.size, 8)
    np.testing.assert_allclose(data[:, 0], ref.t, rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(data[:, 1:3].T, ref.desired, rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(data[:, 3:5].T, ref.simulated, rtol=1e-8, atol=1e-12)
    assert abs(data[:, 5].max() - ref.max_deviation) <= 1e-8 * ref.max_deviation
    app.controls["payload"].value = 4.5  # refused: the link of the last move is greyed, not clickable
    assert "cdpr-stale" in app.download._dom_classes
