"""Tests of ``cdpr.explorers.moves``: the moves explorer (chapter 4): a straight move of the Table 1 robot through the
two motor drives."""

from __future__ import annotations

import numpy as np
import pytest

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
    assert_no_traceback(app)
    app.controls["gap"].value = 0.0
    app.controls["x_end"].value = app.controls["x_start"].value
    app.controls["y_end"].value = app.controls["y_start"].value
    assert app.result is None and "end point must differ" in app.error
