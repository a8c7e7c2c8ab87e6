"""Tests of ``cdpr.sizing.actuators``: parametric actuator sizing: the paper's §3.1 program (Table 1 → Table 2)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import cdpr
from references import CORR_RPM, CORR_TAU, CORRECTED, DEFAULT, PAPER_RPM, PAPER_TAU, H, W, h, horsepower, r, w


def test_table2_reproduced_under_the_default_reading():
    """The issue's acceptance: torque and speed within 1 %, power within 1.5 % of Table 2."""
    res = cdpr.size_actuators()
    assert DEFAULT.reading == "paper"
    tab = {k: cdpr.PAPER.value(f"sizing_output.{k}") for k in ("torque", "speed_rpm", "power_hp")}
    assert res.torque == pytest.approx(tab["torque"], rel=0.01)
    assert res.speed_rpm == pytest.approx(tab["speed_rpm"], rel=0.01)
    assert res.power_hp == pytest.approx(tab["power_hp"], rel=0.015)


@pytest.mark.parametrize("inp,tau,rpm", [(DEFAULT, PAPER_TAU, PAPER_RPM), (CORRECTED, CORR_TAU, CORR_RPM)],
                         ids=["paper", "corrected"])
def test_both_readings_match_the_hand_closed_forms(inp, tau, rpm):
    res = cdpr.size_actuators(inp)
    assert res.torque == pytest.approx(tau, rel=1e-9)
    assert res.speed_rpm == pytest.approx(rpm, rel=1e-9)
    assert res.power_hp == pytest.approx(horsepower(tau, rpm), rel=1e-9)
    assert res.pays_out  # the drop lowers both sides: the drums pay cable out


def test_the_readings_numbers():
    # The values the book quotes (chapter 3.1): paper 1.3623 N·m, 16.681 rpm, 0.003191 HP.
    assert (PAPER_TAU, PAPER_RPM, horsepower(PAPER_TAU, PAPER_RPM)) == pytest.approx((1.36226, 16.6813, 0.0031912),
                                                                             rel=2e-5)
    assert (CORR_TAU, CORR_RPM) == pytest.approx((1.66948, 16.9165), rel=2e-5)


def test_table1_result_matches_the_statics_at_the_top_of_the_workspace():
    res = cdpr.size_actuators()
    rob = res.robot
    assert (rob.frame_width, rob.frame_height) == pytest.approx((1.278, 0.426))
    # The peak lies on the workspace's top edge and beats a dense grid search.
    x0, x1, y0, y1 = DEFAULT.bounds(rob)
    xs, ys = np.meshgrid(np.linspace(x0, x1, 2001), np.linspace(y0, y1, 51))
    grid = np.maximum(*cdpr.cable_tensions(rob, xs, ys, DEFAULT.payload)).max()
    assert res.peak_location[1] == y1
    assert grid <= res.peak_tension <= grid * (1 + 1e-6)
    assert res.torque == pytest.approx(res.peak_tension * DEFAULT.pulley_radius)
    low = np.minimum(*cdpr.cable_tensions(rob, xs, ys, DEFAULT.payload)).min()
    assert res.min_tension == pytest.approx(low, rel=1e-9)


@pytest.mark.parametrize("inp,bottom", [(DEFAULT, 0.1), (CORRECTED, 0.1 + h / 2)], ids=["paper", "corrected"])
def test_speed_peaks_at_the_bottom_of_the_vertical_drop(inp, bottom):
    res = cdpr.size_actuators(inp)
    assert res.speed_location == pytest.approx((W / 2, bottom))


def test_units_at_the_edges():
    res = cdpr.size_actuators()
    assert res.speed_rpm == pytest.approx(res.speed * 60 / (2 * math.pi))
    assert res.power_hp == pytest.approx(res.power / 745.6998715822702)
    assert res.power == pytest.approx(res.torque * res.speed)


@settings(max_examples=25, deadline=None)
@given(st.floats(0.1, 50.0))
def test_torque_and_power_proportional_to_payload(payload):
    base = cdpr.size_actuators()
    res = cdpr.size_actuators(replace(DEFAULT, payload=payload))
    assert res.torque == pytest.approx(base.torque * payload, rel=1e-9)
    assert res.speed == pytest.approx(base.speed, rel=1e-12)


@pytest.mark.parametrize("law", cdpr.model.TIME_LAWS)
@pytest.mark.parametrize("radius", [0.01, 0.03, 0.1])
def test_speed_inversely_proportional_to_pulley_radius(law, radius):
    base = cdpr.size_actuators(time_law=law)
    res = cdpr.size_actuators(replace(DEFAULT, pulley_radius=radius), law)
    assert res.speed * radius == pytest.approx(base.speed * DEFAULT.pulley_radius, rel=1e-9)
    assert res.torque / radius == pytest.approx(base.torque / DEFAULT.pulley_radius, rel=1e-9)


@pytest.mark.parametrize("law", cdpr.model.TIME_LAWS)
@pytest.mark.parametrize("move_time", [0.25, 2.0, 7.0])
def test_speed_inversely_proportional_to_move_time(law, move_time):
    base = cdpr.size_actuators(time_law=law)
    res = cdpr.size_actuators(replace(DEFAULT, move_time=move_time), law)
    assert res.speed * move_time == pytest.approx(base.speed, rel=1e-9)
    assert res.torque == base.torque


def test_quintic_is_faster_than_constant_and_at_most_15_8():
    const, quint = cdpr.size_actuators(), cdpr.size_actuators(time_law="quintic")
    assert const.speed < quint.speed <= 15 / 8 * const.speed * (1 + 1e-9)


def test_mirror_symmetric_move_gives_the_same_speed_only_with_the_derived_eq8():
    a = cdpr.size_actuators(replace(CORRECTED, x_initial=0.2, x_final=0.2))
    b = cdpr.size_actuators(replace(CORRECTED, x_initial=0.7, x_final=0.7))
    assert a.speed == pytest.approx(b.speed, rel=1e-12)
    # The printed eq. 8 divides the right row by the left cable's length (L2 for L3): not symmetric.
    # By hand at the drop's bottom (y = 0.1 m, paper placement, desired workspace from x = 0.189 m): both rows are
    # (H - y - h) ẏ / (L1 r), L1 = hypot(x - w/2, H - y - h/2) the left cable, so the left drop asks more.
    for xd in (0.2, 0.7):
        x, dy = 0.189 + xd, H - 0.1 - h / 2
        got = cdpr.size_actuators(replace(DEFAULT, x_initial=xd, x_final=xd)).speed
        assert got == pytest.approx((H - 0.1 - h) * 0.2 / (math.hypot(x - w / 2, dy) * r), rel=1e-9)


def test_result_as_dict_has_si_and_edge_units():
    d = cdpr.size_actuators().as_dict()
    assert d["torque_Nm"] == cdpr.size_actuators().torque
    assert {"speed_rpm", "power_hp", "min_tension_N", "peak_location_m"} <= set(d)


def test_min_tension_violation_says_by_how_much():
    # Corrected: lowest tension at a bottom corner (0.189, 0.02) m: 3.111 N, against 0.5 · 1 kg · g = 4.905 N.
    with pytest.raises(ValueError, match=r"min_tension_factor = 0\.5.*1\.794 N \(36\.6 %\) below"):
        cdpr.size_actuators(replace(CORRECTED, min_tension_factor=0.5))


def test_unknown_time_law():
    with pytest.raises(ValueError, match="time_law"):
        cdpr.size_actuators(time_law="cubic")


def test_g_enters_the_torque():
    assert cdpr.size_actuators(g=2 * 9.81).torque == pytest.approx(2 * cdpr.size_actuators().torque, rel=1e-12)
