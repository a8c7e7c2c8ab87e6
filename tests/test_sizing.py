"""Actuator sizing (chapter 3.1): Table 1 defaults, physics, readings, dynamics and the motor check."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import cdpr

DEFAULT = cdpr.SizingInput()
CORRECTED = replace(DEFAULT, reading="corrected")

# --- closed forms, derived by hand (independent of the package) ---------------------------------------
# Table 1: W = 1.42·0.9 = 1.278 m, H = 1.42·0.3 = 0.426 m, w = 0.12 m, h = 0.04 m, r = 0.05 m, m = 1 kg.
# Desired workspace centred: x in [0.189, 1.089] m; its bottom y0 = 0 ("paper") or h/2 = 0.02 m ("corrected").
# Move: x = W/2, y from y0 + 0.3 down to y0 + 0.1 at 0.2 m/s.
W, H, w, h, r, m, g = 1.278, 0.426, 0.12, 0.04, 0.05, 1.0, 9.81


def _peak_torque(y0: float) -> float:
    """Largest per-side static tension over the desired workspace × r (N·m).

    Left cable legs a = x - w/2, d = H - y - h/2; right b = W - w - a = s - a. Horizontal balance
    T1 a/L1 = T3 b/L3 = c, vertical (T1/L1 + T3/L3) d = m g  ⇒  c = m g a b / (d s),
    T1 = c L1 / a = m g (s - a) sqrt(a² + d²) / (d s). It grows as d shrinks, so it peaks on the
    top edge y = y0 + 0.3; along it dT1/da = 0 ⇔ 2a² - s a + d² = 0, the larger root
    a* = (s + sqrt(s² - 8 d²)) / 4 being the maximum (the right side mirrors it).
    """
    s, d = W - w, H - (y0 + 0.3) - h / 2
    a = (s + math.sqrt(s * s - 8 * d * d)) / 4
    assert 0.189 - w / 2 <= a <= 1.089 - w / 2  # inside the desired workspace
    return m * g * (s - a) * math.hypot(a, d) / (d * s) * r


def _peak_speed_rpm(y0: float, printed: bool) -> float:
    """Peak drum speed of the drop (rpm): at its lowest point y = y0 + 0.1, ẏ = -0.2 m/s, ẋ = 0.

    Derived eq. 8: q̇ = -d ẏ / (L1 r) with d = H - y - h/2, L1 = sqrt((W/2 - w/2)² + d²).
    Printed eq. 8: q̇ = (y + h - H) ẏ / (L1 r), the same L1. Both grow as the effector
    descends (numerator c, denominator sqrt(A² + (c + const)²) with c growing), hence the bottom.
    """
    y = y0 + 0.1
    d = H - y - h / 2
    num = (H - y - h) if printed else d
    return num * 0.2 / (math.hypot(W / 2 - w / 2, d) * r) * 60 / (2 * math.pi)


PAPER_TAU, PAPER_RPM = _peak_torque(0.0), _peak_speed_rpm(0.0, printed=True)
CORR_TAU, CORR_RPM = _peak_torque(h / 2), _peak_speed_rpm(h / 2, printed=False)
HP = 745.6998715822702  # W per mechanical horsepower: 550 ft·lbf/s = 550 · 0.3048 · 4.4482216152605 W


def _hp(tau, rpm):
    return tau * rpm * 2 * math.pi / 60 / HP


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
    assert res.power_hp == pytest.approx(_hp(tau, rpm), rel=1e-9)
    assert res.pays_out  # the drop lowers both sides: the drums pay cable out


def test_the_readings_numbers():
    # The values the book quotes (chapter 3.1): paper 1.3623 N·m, 16.681 rpm, 0.003191 HP.
    assert (PAPER_TAU, PAPER_RPM, _hp(PAPER_TAU, PAPER_RPM)) == pytest.approx((1.36226, 16.6813, 0.0031912),
                                                                             rel=2e-5)
    assert (CORR_TAU, CORR_RPM) == pytest.approx((1.66948, 16.9165), rel=2e-5)


def test_reading_is_validated_and_one_argument_away():
    assert cdpr.SIZING_READINGS == ("paper", "corrected")
    assert replace(DEFAULT, reading="corrected") == cdpr.SizingInput(reading="corrected")
    with pytest.raises(ValueError, match=r"reading must be one of 'paper', 'corrected', got 'ours'"):
        cdpr.SizingInput(reading="ours")
    assert DEFAULT.robot() == CORRECTED.robot()  # the frame is the same under both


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


@pytest.mark.parametrize("inp,bottom", [(DEFAULT, 0.1), (CORRECTED, 0.1 + h / 2)], ids=["paper", "corrected"])
def test_speed_peaks_at_the_bottom_of_the_vertical_drop(inp, bottom):
    res = cdpr.size_actuators(inp)
    assert res.speed_location == pytest.approx((W / 2, bottom))


@pytest.mark.parametrize("inp,y0", [(DEFAULT, 0.0), (CORRECTED, h / 2)], ids=["paper", "corrected"])
def test_desired_workspace_placement(inp, y0):
    rob = inp.robot()
    x0, x1, lo, hi = inp.bounds(rob)
    assert (x0, x1, lo, hi) == pytest.approx((0.189, 1.089, y0, y0 + 0.3))
    p0, p1 = inp.move(rob)
    np.testing.assert_allclose(p0, [W / 2, y0 + 0.3])
    np.testing.assert_allclose(p1, [W / 2, y0 + 0.1])
    # Under the paper's reading the move's lowest effector keeps its bottom edge 0.08 m above y = 0.
    assert p1[1] - h / 2 == pytest.approx(0.08 + y0)


def test_units_at_the_edges():
    res = cdpr.size_actuators()
    assert res.speed_rpm == pytest.approx(res.speed * 60 / (2 * math.pi))
    assert res.power_hp == pytest.approx(res.power / 745.6998715822702)
    assert res.power == pytest.approx(res.torque * res.speed)


def test_paper_table2_itself_obeys_power_is_torque_times_speed():
    tau = cdpr.PAPER.value("sizing_output.torque")
    om = cdpr.PAPER.value("sizing_output.speed_rpm") * cdpr.units.RAD_PER_S_PER_RPM
    assert tau * om / cdpr.units.W_PER_HP == pytest.approx(cdpr.PAPER.value("sizing_output.power_hp"), rel=1e-3)


@settings(max_examples=25, deadline=None)
@given(st.floats(0.1, 50.0))
def test_torque_and_power_proportional_to_payload(payload):
    base = cdpr.size_actuators()
    res = cdpr.size_actuators(replace(DEFAULT, payload=payload))
    assert res.torque == pytest.approx(base.torque * payload, rel=1e-9)
    assert res.speed == pytest.approx(base.speed, rel=1e-12)


@pytest.mark.parametrize("law", cdpr.TIME_LAWS)
@pytest.mark.parametrize("radius", [0.01, 0.03, 0.1])
def test_speed_inversely_proportional_to_pulley_radius(law, radius):
    base = cdpr.size_actuators(time_law=law)
    res = cdpr.size_actuators(replace(DEFAULT, pulley_radius=radius), law)
    assert res.speed * radius == pytest.approx(base.speed * DEFAULT.pulley_radius, rel=1e-9)
    assert res.torque / radius == pytest.approx(base.torque / DEFAULT.pulley_radius, rel=1e-9)


@pytest.mark.parametrize("law", cdpr.TIME_LAWS)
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
        replace(DEFAULT, **{name: value})


def test_non_number_and_bool_rejected():
    with pytest.raises(TypeError, match="payload"):
        cdpr.SizingInput(payload="1")
    with pytest.raises(TypeError, match="payload"):
        cdpr.SizingInput(payload=True)


def test_dimension_factor_too_small_for_the_effector():
    with pytest.raises(ValueError, match=r"dimension_factor must be > 1\.13"):
        replace(DEFAULT, dimension_factor=1.1)


def test_min_tension_violation_says_by_how_much():
    # Corrected: lowest tension at a bottom corner (0.189, 0.02) m: 3.111 N, against 0.5 · 1 kg · g = 4.905 N.
    with pytest.raises(ValueError, match=r"min_tension_factor = 0\.5.*1\.794 N \(36\.6 %\) below"):
        cdpr.size_actuators(replace(CORRECTED, min_tension_factor=0.5))


def test_unknown_time_law():
    with pytest.raises(ValueError, match="time_law"):
        cdpr.size_actuators(time_law="cubic")


# --- readings ----------------------------------------------------------------------------------------
def test_readings_paper_first_and_each_matches_its_closed_form():
    rd = {x.name: x for x in cdpr.table2_readings()}
    assert list(rd)[:2] == ["paper", "corrected"]
    assert (rd["paper"].torque, rd["paper"].speed_rpm) == pytest.approx((PAPER_TAU, PAPER_RPM), rel=1e-9)
    assert (rd["corrected"].torque, rd["corrected"].speed_rpm) == pytest.approx((CORR_TAU, CORR_RPM), rel=1e-9)
    # The paper reading's two halves apart: placement and eq. 8 swapped.
    assert rd["floor-line"].speed_rpm == pytest.approx(_peak_speed_rpm(0.0, printed=False), rel=1e-9)
    assert rd["printed-inside"].speed_rpm == pytest.approx(_peak_speed_rpm(h / 2, printed=True), rel=1e-9)
    assert rd["floor-line"].torque == rd["paper"].torque and rd["printed-inside"].torque == rd["corrected"].torque
    assert rd["tension-plus-min"].torque == pytest.approx(CORR_TAU + 0.1 * m * g * r, rel=1e-9)
    assert rd["frame-xy"].speed > rd["corrected"].speed
    assert rd["start-point"].torque <= rd["corrected"].torque
    # Quintic drop (T = 1 s, σ = 10 s³ - 15 s⁴ + 6 s⁵): derived eq. 8 at x = W/2 on a dense grid of the law by hand
    s = np.linspace(0.0, 1.0, 200_001)
    d = H - (h / 2 + 0.3 - 0.2 * (10 * s**3 - 15 * s**4 + 6 * s**5)) - h / 2
    rate = d * 0.2 * (30 * s**2 - 60 * s**3 + 30 * s**4) / (np.hypot(W / 2 - w / 2, d) * r)
    assert rd["quintic"].speed == pytest.approx(rate.max(), rel=1e-4)  # the package samples the move coarser


def test_only_the_paper_reading_gets_all_three_outputs_within_1_5_percent():
    rows = cdpr.reading_comparisons()
    close = {name for (name, _), c in rows.items()
             if all(abs(rows[name, o].ours / rows[name, o].paper - 1) < 0.015 for o in ("torque", "speed", "power"))}
    assert close == {"paper"}


def test_the_readings_ignore_the_inputs_own_reading():
    a = [(x.name, x.torque, x.speed) for x in cdpr.table2_readings(DEFAULT)]
    assert a == [(x.name, x.torque, x.speed) for x in cdpr.table2_readings(CORRECTED)]


# --- dynamics ----------------------------------------------------------------------------------------
def test_profile_rates_match_finite_differences_of_the_kinematics():
    """Corrected reading (derived eq. 8): the drum speeds are the time derivative of the cable lengths / r."""
    inp = replace(CORRECTED, x_final=0.2)
    prof = cdpr.move_profile(inp, n=4001)
    rob = inp.robot()
    q1, q2 = cdpr.joint_angles(rob, prof.x, prof.y, prof.x[0], prof.y[0])
    for i, q in enumerate((q1, q2)):
        qd = np.gradient(q, prof.t)
        assert np.abs(qd - prof.speed[:, i]).max() < 1e-4 * np.abs(prof.speed).max()
        qdd = np.gradient(prof.speed[:, i], prof.t)
        assert np.abs(qdd[3:-3] - prof.acceleration[3:-3, i]).max() < 1e-3 * np.abs(prof.acceleration).max()


@pytest.mark.parametrize("law", ["constant", "quintic"])
def test_paper_reading_profile_goes_through_the_printed_eq8(law):
    """Paper reading: q̇ = 1/(r L1) [[x - w, y + h - H], [x + w - W, y + h - H]] [ẋ, ẏ] (eq. 8 as printed, by hand),
    L1 = sqrt((x - w/2)² + (H - y - h/2)²); q̈ is its time derivative (finite differences)."""
    inp = replace(DEFAULT, x_final=0.2)
    prof = cdpr.move_profile(inp, law, n=4001)
    vx, vy = np.gradient(prof.x, prof.t), np.gradient(prof.y, prof.t)
    l1 = np.hypot(prof.x - w / 2, H - prof.y - h / 2) * r
    qd = np.stack([((prof.x - w) * vx + (prof.y + h - H) * vy) / l1,
                   ((prof.x + w - W) * vx + (prof.y + h - H) * vy) / l1], axis=-1)
    assert np.abs(qd - prof.speed)[2:-2].max() < 1e-5 * np.abs(prof.speed).max()
    qdd = np.gradient(prof.speed, prof.t, axis=0)
    assert np.abs(qdd - prof.acceleration)[3:-3].max() < 1e-3 * np.abs(prof.acceleration).max()
    assert np.abs(prof.speed).max() == pytest.approx(cdpr.size_actuators(inp, law).speed, rel=1e-3)


def _drop_loads(y0: float, printed: bool, k: float = 1.42, mass: float = 1.0):
    """Motoring and braking load of Table 3's motor (1.42 N·m, 150 rpm) at height y of the drop, by hand.

    On the centreline x = W/2: a = (W - w)/2, d = H - y - h/2, L = sqrt(a² + d²); each side holds
    T = m g L / (2 d) (vertical balance 2 T d/L = m g), τ = T r; at 0.2 m/s the drum turns at
    |q̇| = n 0.2 / (L r) with n = d (derived eq. 8) or d - h/2 (printed). Load τ/τ_s ± |q̇|/ω_0.
    """
    width, height = k * 0.9, k * 0.3

    def loads(y):
        a, d = (width - w) / 2, height - y - h / 2
        length = math.hypot(a, d)
        tau = mass * g * length / (2 * d) * r
        speed = (d - h / 2 if printed else d) * 0.2 / (length * r)
        return tau / 1.42 + speed / (150 * math.pi / 30), tau / 1.42 - speed / (150 * math.pi / 30)

    return loads, (y0 + 0.1, y0 + 0.3)


def _worst_drop_load(y0, printed, k=1.42, mass=1.0, which=0):
    """Brute force (scipy's bounded Brent search and the ends) of the worst load over the drop."""
    from scipy.optimize import minimize_scalar

    loads, (lo, hi) = _drop_loads(y0, printed, k, mass)
    inner = minimize_scalar(lambda y: -loads(y)[which], bounds=(lo, hi), method="bounded", options={"xatol": 1e-10})
    return max(loads(lo)[which], loads(hi)[which], -inner.fun)


@pytest.mark.parametrize("inp, y0, printed", [(DEFAULT, 0.0, True), (CORRECTED, h / 2, False)],
                         ids=["paper", "corrected"])
def test_along_path_load_against_the_closed_form(inp, y0, printed):
    motor = cdpr.MotorSpec.from_paper()
    lift, drop = (cdpr.along_path_check(inp, motor, direction=d) for d in ("reverse", "forward"))
    assert lift.quadrant == "motoring" and drop.quadrant == "braking"
    assert lift.load == pytest.approx(_worst_drop_load(y0, printed, which=0), rel=1e-5)
    assert drop.load == pytest.approx(_worst_drop_load(y0, printed, which=1), rel=1e-5)
    assert cdpr.along_path_check(inp, motor).load == lift.load  # "both": the worse of the two
    # The corner (workspace peak torque with the move's peak speed) bounds the lift from above.
    assert cdpr.size_actuators(inp).check_motor(motor, "motoring").load > lift.load


def test_along_path_referee_values():
    """The referee's numbers at k = 1.42 (paper placement): 0.996 with the printed eq. 8 (the paper reading)."""
    assert _worst_drop_load(0.0, True) == pytest.approx(0.996, abs=5e-4)
    assert _worst_drop_load(0.0, False) == pytest.approx(1.005, abs=5e-4)
    assert cdpr.along_path_check().load == pytest.approx(0.996, abs=5e-4)


@pytest.mark.parametrize("inp, y0, printed, mass", [(DEFAULT, 0.0, True, 1.0), (CORRECTED, h / 2, False, 1.0),
                                                     (replace(DEFAULT, payload=2.0), 0.0, True, 2.0)],
                         ids=["paper", "corrected", "paper-2kg"])
def test_along_path_k_star_against_the_closed_form(inp, y0, printed, mass):
    """k* (along the path, Table 1's f = 0.1 not binding) is where the hand worst load of the drop run both ways
    reaches 1 (brentq on the closed form); the corner convention gives a larger k."""
    from scipy.optimize import brentq

    k_hand = brentq(lambda k: _worst_drop_load(y0, printed, k, mass) - 1.0, 1.3, 3.0, xtol=1e-10)
    opt = cdpr.sizing.design.optimal_dimension_factor(inp)
    assert opt.convention == "along-path" and opt.binding == "torque"
    assert opt.dimension_factor == pytest.approx(k_hand, abs=1e-6)
    corner = cdpr.sizing.design.optimal_dimension_factor(inp, convention="corner")
    assert corner.convention == "corner" and corner.dimension_factor > opt.dimension_factor


def test_along_path_k_star_referee_value():
    assert cdpr.sizing.design.optimal_dimension_factor().dimension_factor == pytest.approx(1.418, abs=5e-4)


def test_along_path_direction_is_validated():
    with pytest.raises(ValueError, match="direction"):
        cdpr.along_path_check(direction="sideways")


def test_g_enters_the_torque():
    assert cdpr.size_actuators(g=2 * 9.81).torque == pytest.approx(2 * cdpr.size_actuators().torque, rel=1e-12)


def test_dynamic_tension_is_newton():
    inp = replace(DEFAULT, x_final=0.1, y_final=0.25, move_time=0.6)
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
    top = replace(DEFAULT, x_initial=0.35, x_final=0.55, y_initial=0.3, y_final=0.3)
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


def test_motor_line_margins_motoring():
    m = cdpr.MotorSpec(2.0, 10.0)
    chk = cdpr.check_motor(m, 1.0, 2.0)  # τ·ω > 0: 1/2 + 2/10 = 0.7
    assert chk.quadrant == "motoring" and chk.ok and chk.load == pytest.approx(0.7)
    assert chk.torque_available == pytest.approx(1.6) and chk.torque_margin == pytest.approx(0.6)
    assert chk.speed_available == pytest.approx(5.0) and chk.speed_margin == pytest.approx(1.5)
    over = cdpr.check_motor(m, [0.5, 1.9], [1.0, 1.0])
    assert not over.ok and over.torque == 1.9 and over.torque_margin < 0
    assert cdpr.check_motor(m, -1.0, -2.0).load == pytest.approx(0.7)  # the other motoring quadrant


def test_motor_line_margins_braking():
    m = cdpr.MotorSpec(2.0, 10.0)
    chk = cdpr.check_motor(m, 1.0, -2.0)  # τ·ω < 0: 1/2 - 2/10 = 0.3, available 2 (1 + 2/10) = 2.4
    assert chk.quadrant == "braking" and chk.ok and chk.load == pytest.approx(0.3)
    assert chk.torque_available == pytest.approx(2.4) and chk.torque_margin == pytest.approx(1.4)
    assert chk.speed_available == math.inf
    # Above stall: held while braking fast enough, not at rest nor while motoring.
    assert cdpr.check_motor(m, 2.3, -2.0).ok  # 1.15 - 0.2 = 0.95
    assert not cdpr.check_motor(m, 2.3, -1.0).ok  # 1.15 - 0.1 = 1.05
    assert not cdpr.check_motor(m, 2.3, 0.0).ok and cdpr.check_motor(m, 2.3, 0.0).quadrant == "motoring"
    worst = cdpr.check_motor(m, [1.0, 1.0], [-2.0, 2.0])
    assert worst.quadrant == "motoring" and worst.speed == 2.0


def test_braking_line_is_the_dc_motor_back_driven():
    """First principles: V = R i + k ω, τ = k i. Back-driven (ω < 0 against τ) the back-EMF adds to V."""
    volts, ohms, k = 12.0, 2.4, 0.5  # τ_s = k V / R = 2.5 N·m, ω_0 = V / k = 24 rad/s
    m = cdpr.MotorSpec(k * volts / ohms, volts / k)
    for om in (0.0, 3.0, 12.0, 30.0):
        assert m.available_torque(om, "braking") == pytest.approx(k * (volts + k * om) / ohms)
        assert m.available_torque(om, "motoring") == pytest.approx(max(k * (volts - k * om) / ohms, 0.0))
    with pytest.raises(ValueError, match="quadrant"):
        m.available_torque(1.0, "regenerating")


def test_table3_verdicts_under_both_readings():
    """Hand values: τ_s = 1.42 N·m, ω_0 = 150 rpm; load = τ/τ_s ± ω/ω_0 (braking −, motoring +)."""
    motor = cdpr.MotorSpec.from_paper()
    for inp, tau, rpm, braking_ok in ((DEFAULT, PAPER_TAU, PAPER_RPM, True), (CORRECTED, CORR_TAU, CORR_RPM, False)):
        res = cdpr.size_actuators(inp)
        brake, motor_q = res.check_motor(motor), res.check_motor(motor, "motoring")
        assert brake.quadrant == "braking"  # the drop pays cable out under the holding torque
        assert brake.load == pytest.approx(tau / 1.42 - rpm / 150, rel=1e-9) and brake.ok is braking_ok
        assert motor_q.load == pytest.approx(tau / 1.42 + rpm / 150, rel=1e-9) and not motor_q.ok
    assert PAPER_TAU / 1.42 - 1 == pytest.approx(-0.0407, abs=1e-4)  # paper reading: 4.1 % below stall
    assert CORR_TAU / 1.42 - 1 == pytest.approx(0.1757, abs=1e-4)  # corrected: 17.6 % above stall
    assert 1 - 1.42 / CORR_TAU == pytest.approx(0.1494, abs=1e-4)  # i.e. stall 14.9 % below it
    with pytest.raises(ValueError, match="quadrant"):
        cdpr.size_actuators().check_motor(motor, "idle")


def test_paper_motor_along_the_move():
    m = cdpr.MotorSpec.from_paper()
    prof = cdpr.move_profile(CORRECTED, time_law="quintic")
    # Drum torque pulls in, speed counts paying out: pass -speed for one common sense of rotation.
    path = cdpr.check_motor(m, prof.torque, -prof.speed)
    np.testing.assert_array_equal(prof.winding_speed, -prof.speed)  # + reels in: the sense the torque pulls
    assert not path.ok and path.speed == 0.0  # at rest at the start of the drop, at the top: 1.669 > 1.42
    # At rest at (W/2, h/2 + 0.3) the quintic has no acceleration: static, each side m g sqrt(a² + d²) / (2 d) · r
    # with a = (W - w)/2, d = H - 0.32 - h/2 (the symmetric case of _peak_torque's balance).
    a, d = (W - w) / 2, H - 0.32 - h / 2
    at_rest = 1.0 * g * math.hypot(a, d) / (2 * d) * r  # 1 kg
    np.testing.assert_allclose(prof.torque[0], at_rest, rtol=1e-9)
    assert path.load == pytest.approx(at_rest / 1.42, rel=1e-9)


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
    assert rows["paper", "torque"].ours == pytest.approx(PAPER_TAU, rel=1e-9)
    assert rows["corrected", "speed"].ours == pytest.approx(CORR_RPM, rel=1e-9)
    assert rows["paper", "power"].paper == cdpr.PAPER.value("sizing_output.power_hp")
    assert "default reading 'paper'" in rows["paper", "torque"].quantity
    assert all(c.chapter == "3.1" for c in rows.values())


def test_move_clearance_of_table1_under_both_readings():
    """Table 1's drop ends at Y = 0.1 m; the 0.04 m effector's bottom edge is 0.02 m below its centre.
    Paper reading: lowest centres at y = 0, so 0.1 - 0.02 = 0.08 m; corrected: at y = h/2, so 0.1 m."""
    assert cdpr.SizingInput().move_clearance() == pytest.approx(0.08, rel=1e-12)
    assert cdpr.SizingInput(reading="corrected").move_clearance() == pytest.approx(0.10, rel=1e-12)


def test_stall_share_and_dynamic_excess_by_hand():
    motor = cdpr.MotorSpec(2.0, 10.0)
    assert motor.stall_share(-0.5) == 0.25
    np.testing.assert_allclose(motor.stall_share([1.0, 3.0]), [0.5, 1.5])
    ds = cdpr.DynamicSizing(1.0, 2.0, 1.5, 2.5, 3.0, 1.0, 0.0)
    assert ds.dynamic_excess == pytest.approx(0.25)


def test_dynamic_sweep_collects_dynamic_sizing_and_the_limit():
    inp = cdpr.SizingInput()
    sweep = cdpr.dynamic_sweep(inp, [0.5, 2.0], 1e-3)
    for k, tm in enumerate((0.5, 2.0)):
        ds = cdpr.dynamic_sizing(inp, tm, 1e-3)
        assert sweep.dynamic_torque[k] == ds.dynamic_torque and sweep.move_static_torque[k] == ds.move_static_torque
    assert sweep.static_torque == cdpr.size_actuators(inp).torque
    assert sweep.limit == cdpr.static_sizing_limit(inp, 1e-3)


def test_move_speed_is_table1s_20_cm_per_s():
    # Table 1's drop: (0.45, 0.3) → (0.45, 0.1) in 1 s; a 3-4-5 diagonal of 0.24 × 0.18 m is 0.3 m long
    assert DEFAULT.move_speed == pytest.approx(0.2)
    diagonal = replace(DEFAULT, x_initial=0.0, x_final=0.24, y_initial=0.0, y_final=0.18, move_time=2.0)
    assert diagonal.move_speed == pytest.approx(0.15)


def test_stall_shortfall_percent_by_hand():
    motor = cdpr.MotorSpec.from_paper()
    stall = motor.stall_torque
    assert motor.stall_shortfall_percent(1.25 * stall) == pytest.approx(20.0)  # 1 - 1/1.25
    assert motor.stall_shortfall_percent(-0.5 * stall) == pytest.approx(-100.0)


def test_residual_closers_against_the_proportionalities():
    """Torque ∝ m g r and speed ∝ 1/(r T) (test_sizing's closed forms): each closing value by hand."""
    tau_p, rpm_p = cdpr.PAPER.value("sizing_output.torque"), cdpr.PAPER.value("sizing_output.speed_rpm")
    ratio_t, ratio_w = tau_p / PAPER_TAU, PAPER_RPM / rpm_p
    expected = {("effector mass added to the payload", "torque"): m * (ratio_t - 1),
                ("gravity g", "torque"): g * ratio_t, ("pulley radius", "torque"): r * ratio_t,
                ("pulley radius", "speed"): r * ratio_w, ("move time", "speed"): 1.0 * ratio_w}
    closers = cdpr.table2_residual_closers()
    assert {(c.name, c.closes): c.value for c in closers} == pytest.approx(expected, rel=1e-7)
    assert 0.008 < expected["effector mass added to the payload", "torque"] < 0.010  # about 9 g
    for c in closers:
        assert getattr(c.reading, "speed_rpm" if c.closes == "speed" else "torque") == pytest.approx(
            rpm_p if c.closes == "speed" else tau_p, rel=1e-9)
    # No single change closes both: the radius trades one residual for the other.
    by = {(c.name, c.closes): c.reading for c in closers}
    assert by["pulley radius", "torque"].speed_rpm / rpm_p - 1 < -0.01
    assert by["effector mass added to the payload", "torque"].speed_rpm == pytest.approx(PAPER_RPM, rel=1e-9)


def test_table3_verdicts_along_the_path_and_at_the_corner():
    """Chapter 3.1's verdicts: along the path the paper reading's move passes both ways, under either time law,
    while its corner bound fails when lifting; the corrected reading fails both ways; Table 2's own point fails
    at the corner when lifting (hand: 1.3741/1.42 + 16.7119/150 > 1)."""
    motor = cdpr.MotorSpec.from_paper()
    for law in ("constant", "quintic"):
        for direction in ("forward", "reverse"):
            assert cdpr.along_path_check(DEFAULT, motor, law, direction).ok
            assert not cdpr.along_path_check(CORRECTED, motor, law, direction).ok
    assert not cdpr.size_actuators(DEFAULT).check_motor(motor, "motoring").ok
    assert 1.3741 / 1.42 + 16.7119 / 150 > 1 > 1.3741 / 1.42 - 16.7119 / 150
