"""Actuator sizing (chapter 3.1): Table 1 defaults, physics, readings, dynamics and the motor check."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import cdpr
from cdpr.sizing import paper_comparisons

DEFAULT = cdpr.SizingInput()


def test_defaults_are_table1():
    for name in ("workspace_length", "workspace_height", "effector_width", "effector_height", "payload",
                 "dimension_factor", "min_tension_factor", "pulley_radius", "x_initial", "x_final",
                 "y_initial", "y_final", "move_time"):
        assert getattr(DEFAULT, name) == cdpr.PAPER.value(f"sizing_input.{name}")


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


def test_table1_speed_is_the_jacobian_at_the_bottom_of_the_vertical_drop():
    res = cdpr.size_actuators()
    rob = res.robot
    bottom = 0.1 + rob.effector_height / 2  # Table 1's Y = 0.1 m in frame coordinates
    jinv = cdpr.inverse_jacobian(rob, rob.frame_width / 2, bottom)
    assert res.speed == pytest.approx(np.abs(jinv @ [0.0, -0.2]).max(), rel=1e-12)
    assert res.speed_location == pytest.approx((rob.frame_width / 2, bottom))


def test_desired_workspace_keeps_the_effector_in_the_frame():
    rob = cdpr.size_actuators().robot
    x0, x1, y0, y1 = DEFAULT.bounds(rob)
    assert y0 == pytest.approx(rob.effector_height / 2)  # bottom edge of the effector on the floor
    assert y1 - y0 == pytest.approx(DEFAULT.workspace_height) and x1 - x0 == pytest.approx(DEFAULT.workspace_length)
    p0, p1 = DEFAULT.move(rob)
    np.testing.assert_allclose(p0, [rob.frame_width / 2, y0 + DEFAULT.y_initial])
    np.testing.assert_allclose(p1, [rob.frame_width / 2, y0 + DEFAULT.y_final])


def test_units_at_the_edges():
    res = cdpr.size_actuators()
    assert res.speed_rpm == pytest.approx(res.speed * 60 / (2 * math.pi))
    assert res.power_hp == pytest.approx(res.power / 745.6998715822702)
    assert res.power == pytest.approx(res.torque * res.speed)


def test_paper_comparisons_are_table2_against_size_actuators():
    comps = paper_comparisons()
    res = cdpr.size_actuators()
    assert [c.quantity for c in comps] == ["Minimum torque required", "Maximum velocity", "Power"]
    assert all(c.chapter == "3.1" for c in comps)
    assert [c.ours for c in comps] == [res.torque, res.speed_rpm, res.power_hp]
    assert [c.paper for c in comps] == [cdpr.PAPER.value(f"sizing_output.{k}") for k in ("torque", "speed_rpm",
                                                                                           "power_hp")]


def test_paper_table2_itself_obeys_power_is_torque_times_speed():
    tau = cdpr.PAPER.value("sizing_output.torque")
    om = cdpr.PAPER.value("sizing_output.speed_rpm") * cdpr.RAD_S_PER_RPM
    assert tau * om / cdpr.WATTS_PER_HP == pytest.approx(cdpr.PAPER.value("sizing_output.power_hp"), rel=1e-3)


@settings(max_examples=25, deadline=None)
@given(st.floats(0.1, 50.0))
def test_torque_and_power_proportional_to_payload(payload):
    base = cdpr.size_actuators()
    res = cdpr.size_actuators(DEFAULT.replace(payload=payload))
    assert res.torque == pytest.approx(base.torque * payload, rel=1e-9)
    assert res.speed == pytest.approx(base.speed, rel=1e-12)


@pytest.mark.parametrize("law", cdpr.TIME_LAWS)
@pytest.mark.parametrize("radius", [0.01, 0.03, 0.1])
def test_speed_inversely_proportional_to_pulley_radius(law, radius):
    base = cdpr.size_actuators(time_law=law)
    res = cdpr.size_actuators(DEFAULT.replace(pulley_radius=radius), law)
    assert res.speed * radius == pytest.approx(base.speed * DEFAULT.pulley_radius, rel=1e-9)
    assert res.torque / radius == pytest.approx(base.torque / DEFAULT.pulley_radius, rel=1e-9)


@pytest.mark.parametrize("law", cdpr.TIME_LAWS)
@pytest.mark.parametrize("move_time", [0.25, 2.0, 7.0])
def test_speed_inversely_proportional_to_move_time(law, move_time):
    base = cdpr.size_actuators(time_law=law)
    res = cdpr.size_actuators(DEFAULT.replace(move_time=move_time), law)
    assert res.speed * move_time == pytest.approx(base.speed, rel=1e-9)
    assert res.torque == base.torque


def test_quintic_is_faster_than_constant_and_at_most_15_8():
    const, quint = cdpr.size_actuators(), cdpr.size_actuators(time_law="quintic")
    assert const.speed < quint.speed <= 15 / 8 * const.speed * (1 + 1e-9)


def test_mirror_symmetric_move_gives_the_same_speed():
    a = cdpr.size_actuators(DEFAULT.replace(x_initial=0.2, x_final=0.2))
    b = cdpr.size_actuators(DEFAULT.replace(x_initial=0.7, x_final=0.7))
    assert a.speed == pytest.approx(b.speed, rel=1e-12)


def test_result_as_dict_has_si_and_edge_units():
    d = cdpr.size_actuators().as_dict()
    assert d["torque_Nm"] == cdpr.size_actuators().torque
    assert {"speed_rpm", "power_hp", "min_tension_N", "peak_location_m"} <= set(d)


# --- invalid inputs: one ValueError per parameter ---------------------------------------------------
BAD = [
    ("workspace_length", 0.0), ("workspace_height", -0.3), ("effector_width", math.nan),
    ("effector_height", 0.0), ("payload", 0.0), ("dimension_factor", 1.0), ("min_tension_factor", -0.1),
    ("pulley_radius", math.inf), ("x_initial", 0.95), ("x_final", -0.01), ("y_initial", 0.31),
    ("y_final", -0.1), ("move_time", 0.0),
]


@pytest.mark.parametrize("name,value", BAD, ids=[b[0] for b in BAD])
def test_invalid_input_names_the_parameter(name, value):
    with pytest.raises(ValueError, match=name):
        DEFAULT.replace(**{name: value})


def test_non_number_and_bool_rejected():
    with pytest.raises(ValueError, match="payload"):
        cdpr.SizingInput(payload="1")
    with pytest.raises(ValueError, match="payload"):
        cdpr.SizingInput(payload=True)


def test_dimension_factor_too_small_for_the_effector():
    with pytest.raises(ValueError, match=r"dimension_factor must be > 1\.13"):
        DEFAULT.replace(dimension_factor=1.1)


def test_min_tension_violation_says_by_how_much():
    # Lowest tension at a bottom corner (0.189, 0.02) m: 3.111 N, against 0.5 · 1 kg · g = 4.905 N.
    with pytest.raises(ValueError, match=r"min_tension_factor = 0\.5.*1\.794 N \(36\.6 %\) below"):
        cdpr.size_actuators(DEFAULT.replace(min_tension_factor=0.5))


def test_unknown_time_law_and_field():
    with pytest.raises(ValueError, match="time_law"):
        cdpr.size_actuators(time_law="cubic")
    with pytest.raises(ValueError, match="unknown SizingInput fields"):
        DEFAULT.replace(mass=1.0)


# --- readings ----------------------------------------------------------------------------------------
def test_readings_ours_first_and_each_differs_where_it_should():
    r = {x.name: x for x in cdpr.table2_readings()}
    res = cdpr.size_actuators()
    assert list(r)[0] == "ours" and r["ours"].torque == res.torque and r["ours"].speed == res.speed
    assert r["tension-plus-min"].torque == pytest.approx(res.torque + 0.1 * 9.81 * 0.05)
    assert r["frame-xy"].speed > res.speed
    assert r["start-point"].torque <= res.torque
    assert r["quintic"].speed == cdpr.size_actuators(time_law="quintic").speed


def test_floor_line_reading_is_the_workspace_from_y_zero_in_our_frame():
    """The reading computed in a frame h/2 taller equals a direct evaluation with centres in [0, height]."""
    floor = {x.name: x for x in cdpr.table2_readings()}["floor-line"]
    rob = DEFAULT.robot()
    x0, x1, _, _ = DEFAULT.bounds(rob)
    xs = np.linspace(x0, x1, 4001)
    top = np.maximum(*cdpr.cable_tensions(rob, xs, DEFAULT.workspace_height, DEFAULT.payload)).max()
    assert floor.torque == pytest.approx(top * DEFAULT.pulley_radius, rel=1e-6)
    jinv = cdpr.inverse_jacobian(rob, rob.frame_width / 2, DEFAULT.y_final)
    assert floor.speed == pytest.approx(np.abs(jinv @ [0.0, -0.2]).max(), rel=1e-12)
    assert floor.torque < cdpr.size_actuators().torque


# --- dynamics ----------------------------------------------------------------------------------------
def test_profile_rates_match_finite_differences_of_the_kinematics():
    inp = DEFAULT.replace(x_final=0.2)
    prof = cdpr.move_profile(inp, n=4001)
    rob = inp.robot()
    q1, q2 = cdpr.joint_angles(rob, prof.x, prof.y, prof.x[0], prof.y[0])
    for i, q in enumerate((q1, q2)):
        qd = np.gradient(q, prof.t)
        assert np.abs(qd - prof.speed[:, i]).max() < 1e-4 * np.abs(prof.speed).max()
        qdd = np.gradient(prof.speed[:, i], prof.t)
        assert np.abs(qdd[3:-3] - prof.acceleration[3:-3, i]).max() < 1e-3 * np.abs(prof.acceleration).max()


def test_dynamic_tension_is_newton():
    inp = DEFAULT.replace(x_final=0.1, y_final=0.25, move_time=0.6)
    prof = cdpr.move_profile(inp, "quintic", n=301)
    rob = inp.robot()
    a, b, d = cdpr.cable_geometry(rob, prof.x, prof.y)
    ul = np.stack([-a, d]) / np.hypot(a, d)
    ur = np.stack([b, d]) / np.hypot(b, d)
    force = ul * prof.tension[:, 0] + ur * prof.tension[:, 1] - [[0.0], [inp.payload * 9.81]]
    _, _, acc = cdpr.quintic(0.0, 1.0, inp.move_time, prof.t)
    dp = np.array(inp.move(rob))
    expected = inp.payload * (dp[1] - dp[0])[:, None] * acc
    np.testing.assert_allclose(force, expected, atol=1e-9)


def test_rotor_inertia_adds_minus_j_qddot():
    p0 = cdpr.move_profile(rotor_inertia=0.0)
    p1 = cdpr.move_profile(rotor_inertia=0.01)
    np.testing.assert_allclose(p1.torque, p0.torque - 0.01 * p0.acceleration)


def test_long_moves_converge_to_static_and_short_ones_slacken():
    slow = cdpr.dynamic_sizing(move_time=50.0)
    assert slow.dynamic_torque == pytest.approx(slow.move_static_torque, rel=1e-3)
    assert slow.static_enough
    fast = cdpr.dynamic_sizing(move_time=0.2)
    assert fast.min_tension < fast.min_tension_required and not fast.static_enough


def test_static_sizing_limit_is_the_slack_time_of_the_vertical_drop():
    t_ok = cdpr.static_sizing_limit()
    # Quintic drop of 0.2 m: the peak downward acceleration 10/sqrt(3)·0.2/T² must leave f·g of the weight.
    assert 0.3 < t_ok < 0.4
    assert cdpr.dynamic_sizing(move_time=t_ok * 1.01).static_enough
    assert not cdpr.dynamic_sizing(move_time=t_ok * 0.99).static_enough


def test_horizontal_move_at_the_top_needs_more_than_static_when_fast():
    top = DEFAULT.replace(x_initial=0.35, x_final=0.55, y_initial=0.3, y_final=0.3)
    fast = cdpr.dynamic_sizing(top, move_time=0.5)
    assert fast.dynamic_torque > fast.static_torque
    t_ok = cdpr.static_sizing_limit(top)
    assert cdpr.dynamic_sizing(top, move_time=t_ok * 1.01).static_enough


def test_invalid_rotor_inertia():
    with pytest.raises(ValueError, match="rotor_inertia"):
        cdpr.move_profile(rotor_inertia=-1.0)


# --- motor check -------------------------------------------------------------------------------------
def test_paper_motor_from_table3():
    m = cdpr.MotorSpec.from_paper()
    assert m.stall_torque == cdpr.PAPER.value("motor.stall_torque")
    assert m.free_speed == pytest.approx(150 * 2 * math.pi / 60)
    assert m.max_power == pytest.approx(m.stall_torque * m.free_speed / 4)


def test_motor_line_margins():
    m = cdpr.MotorSpec(2.0, 10.0)
    chk = cdpr.check_motor(m, 1.0, 2.0)
    assert chk.ok and chk.load == pytest.approx(0.7)
    assert chk.torque_available == pytest.approx(1.6) and chk.torque_margin == pytest.approx(0.6)
    assert chk.speed_available == pytest.approx(5.0) and chk.speed_margin == pytest.approx(1.5)
    over = cdpr.check_motor(m, [0.5, 1.9], [1.0, 1.0])
    assert not over.ok and over.torque == 1.9 and over.torque_margin < 0


def test_paper_motor_against_our_sizing():
    m = cdpr.MotorSpec.from_paper()
    res = cdpr.size_actuators()
    assert not res.check_motor(m).ok
    assert res.torque > m.stall_torque  # Table 3's motor cannot hold 1 kg at the top of the desired workspace
    prof = cdpr.move_profile(time_law="quintic")
    path = cdpr.check_motor(m, prof.torque, prof.speed)
    assert not path.ok and path.speed == 0.0  # already at the start of the drop, at rest at the top


@pytest.mark.parametrize("kwargs,name", [({"stall_torque": 0.0, "free_speed": 1.0}, "stall_torque"),
                                         ({"stall_torque": 1.0, "free_speed": -1.0}, "free_speed")])
def test_invalid_motor(kwargs, name):
    with pytest.raises(ValueError, match=name):
        cdpr.MotorSpec(**kwargs)


def test_check_motor_rejects_nan():
    with pytest.raises(ValueError, match="finite"):
        cdpr.check_motor(cdpr.MotorSpec(1.0, 1.0), math.nan, 0.0)


def test_reading_comparisons_cover_every_reading_and_output():
    rows = cdpr.reading_comparisons()
    names = [r.name for r in cdpr.table2_readings()]
    assert list(rows) == [(n, o) for n in names for o in ("torque", "speed", "power")]
    res = cdpr.size_actuators(cdpr.SizingInput())
    assert rows["ours", "torque"].ours == pytest.approx(res.torque)
    assert rows["ours", "speed"].ours == pytest.approx(res.speed_rpm)
    assert rows["ours", "power"].paper == cdpr.PAPER.value("sizing_output.power_hp")
    assert all(c.chapter == "3.1" for c in rows.values())
