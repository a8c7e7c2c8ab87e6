"""The payload's load on the drums (issue 12): the load model, the drive's load input and the loaded moves.

References are independent of the code under test: hand derivations (in the docstrings), python-control's
``forced_response`` of the linear loop with the load as a second input, and scipy root finding of the static
sag.
"""

from __future__ import annotations

import math

import control as ct
import numpy as np
import pytest
from scipy.optimize import fsolve

import cdpr
from cdpr.model.statics import load_torques_at_lengths
from references import simulate_linear

ROBOT = cdpr.table1_robot()
PLANT = cdpr.paper_motor().position_tf
CTRLS = cdpr.paper_controllers()
TAU_STALL = 1.42  # N·m, Table 3
K, POLE = 17.18, 1.933  # eq. 11


def test_drum_load_at_the_axis_of_symmetry_by_hand():
    """At x = W/2 both cables make the same angle: each side holds m g / 2 vertically, T = m g L / (2 d).

    With a horizontal acceleration ax the sides differ: horizontal balance (T_r - T_l)(s/2)/L = m ax.
    """
    x, y, m = 0.5 * ROBOT.frame_width, 0.2, 1.3
    s = ROBOT.frame_width - ROBOT.effector_width
    d = ROBOT.frame_height - (y + 0.5 * ROBOT.effector_height)
    length = math.hypot(0.5 * s, d)
    tension = m * 9.81 * length / (2 * d)
    np.testing.assert_allclose(cdpr.model.drum_load_torques(ROBOT, x, y, m), [tension * 0.05] * 2, rtol=1e-12)
    ax = 0.4
    tl, tr = cdpr.model.drum_load_torques(ROBOT, x, y, m, ax=ax)
    assert (tr - tl) / 0.05 * (0.5 * s) / length == pytest.approx(m * ax, rel=1e-12)
    assert (tl + tr) / 0.05 * d / length == pytest.approx(m * 9.81, rel=1e-12)
    # an upward acceleration scales the weight: m (g + ay)
    np.testing.assert_allclose(cdpr.model.drum_load_torques(ROBOT, x, y, m, ay=0.19),
                               [tension * 0.05 * (9.81 + 0.19) / 9.81] * 2, rtol=1e-12)


def test_the_papers_moves_load_the_drums_as_the_issue_states():
    """Issue 12: 0.49–1.07 N·m per drum along the three moves at their desired poses (1 kg, Table 1 robot)."""
    moves = cdpr.paper_moves(ROBOT)
    s = np.linspace(0.0, 1.0, 201)
    tau = np.concatenate([np.ravel(cdpr.model.drum_load_torques(ROBOT, m.start[0] + s * (m.end[0] - m.start[0]),
                                                          m.start[1] + s * (m.end[1] - m.start[1]), 1.0))
                          for m in moves.values()])
    assert tau.min() == pytest.approx(0.49, abs=0.005) and tau.max() == pytest.approx(1.07, abs=0.005)


def _hand_drum_torques(x, y, mass, ax=0.0, ay=0.0, g=9.81):
    """Two-cable statics solved by numpy, geometry of eq. 1 written out here (not cdpr's kinematics).

    The left cables run from the effector's top-left corner (x - w/2, y + h/2) to the pulley (0, H), the right
    ones from (x + w/2, y + h/2) to (W, H): unit vectors (-a, d)/L_l and (b, d)/L_r with a = x - w/2,
    b = W - x - w/2, d = H - y - h/2. T_l u_l + T_r u_r = m (ax, ay + g); each side's torque is T r.
    """
    w_, h_, big_w, big_h = ROBOT.effector_width, ROBOT.effector_height, ROBOT.frame_width, ROBOT.frame_height
    a, b, d = x - w_ / 2, big_w - x - w_ / 2, big_h - y - h_ / 2
    ll, lr = math.hypot(a, d), math.hypot(b, d)
    tl, tr = np.linalg.solve([[-a / ll, b / lr], [d / ll, d / lr]], [mass * ax, mass * (ay + g)])
    return np.array([tl, tr]) * ROBOT.pulley_radius


def test_the_float_load_of_the_inner_loop_is_the_hand_statics():
    rng = np.random.default_rng(1)
    x, y = rng.uniform(0.2, 1.05, 20), rng.uniform(0.0, 0.3, 20)
    ref = np.array([_hand_drum_torques(a, b, 1.0, 0.3, -0.2) for a, b in zip(x, y, strict=True)])
    ll, lr = cdpr.inverse_kinematics(ROBOT, x, y)
    got = np.array([load_torques_at_lengths(ROBOT, a, b, 0.3, 9.81 - 0.2) for a, b in zip(ll, lr, strict=True)])
    np.testing.assert_allclose(got, ref, rtol=1e-9)
    np.testing.assert_allclose(np.transpose(cdpr.model.drum_load_torques(ROBOT, x, y, 1.0, 0.3, -0.2)), ref, rtol=1e-10)
    with pytest.raises(ValueError, match="close no pose"):
        load_torques_at_lengths(ROBOT, 0.01, 1.2, 0.0, 9.81)


def test_sizing_load_is_the_hand_statics_of_its_path():
    prof = cdpr.size_actuators(cdpr.SizingInput(), "quintic", n=51)
    acc = np.gradient(np.gradient(np.stack([prof.x, prof.y]), prof.t, axis=1), prof.t, axis=1)
    tau = np.array([_hand_drum_torques(x, y, 1.0, ax, ay)
                    for x, y, ax, ay in zip(prof.x, prof.y, *acc, strict=True)])
    # size_actuators' tension along the move is the exact quintic acceleration; the finite differences are close to it
    np.testing.assert_allclose((prof.tension * ROBOT.pulley_radius)[2:-2], tau[2:-2], rtol=2e-3)


def test_load_input_and_model_inertia_by_hand():
    """100 % PWM holds the stall torque; J = τ_stall / (100 K) with K in rad/s² per % (17.18 °/s²)."""
    assert float(cdpr.identification.load_input(TAU_STALL)) == pytest.approx(100.0)
    assert float(cdpr.identification.load_input(0.71)) == pytest.approx(50.0)
    assert cdpr.paper_motor().inertia() == pytest.approx(TAU_STALL / (100 * K * math.pi / 180), rel=1e-12)
    with pytest.raises(ValueError, match="stall_torque"):
        cdpr.identification.load_input(1.0, stall_torque=0.0)


def test_load_line_is_the_torque_speed_line():
    """Eq. 11 with input u - 100 τ/τ_stall at steady state: ω = (K/p)(u - 100 τ/τ_stall).

    The datasheet's line τ = τ_stall (u/100 - ω/ω_free) with ω_free = 900 °/s; the two agree to the model's
    1.2 % between 100 K/p = 889 °/s and 900 °/s.
    """
    t = np.arange(0.0, 8.0, 0.01)
    for u, tau in ((100.0, 0.0), (100.0, 0.71), (60.0, 0.3)):
        y = ct.forced_response(ct.ss(cdpr.paper_motor().tf), t, u - cdpr.identification.load_input(tau)).outputs
        line = 900.0 * (u / 100 - tau / TAU_STALL)
        assert y[-1] == pytest.approx(line, rel=0.013)
        assert y[-1] == pytest.approx(K / POLE * (u - 100 * tau / TAU_STALL), rel=1e-5)


def _forced_with_load(controller, t, r, d):
    """Independent reference: python-control's two-input loop y = G_d (C (r - y) - d), by interconnect."""
    gd = ct.c2d(ct.ss(PLANT), controller.dt, method="zoh")
    gd = ct.ss(gd.A, gd.B, gd.C, gd.D, dt=gd.dt, inputs="v", outputs="y", name="plant")
    c = ct.ss(controller)
    c = ct.ss(c.A, c.B, c.C, c.D, dt=c.dt, inputs="e", outputs="u", name="ctrl")
    err = ct.summing_junction(["r", "-y"], "e", dt=controller.dt)
    net = ct.summing_junction(["u", "-d"], "v", dt=controller.dt)
    loop = ct.interconnect([gd, c, err, net], inputs=["r", "d"], outputs="y")
    return np.asarray(ct.forced_response(loop, t, np.stack([r, d])).outputs)


@pytest.mark.parametrize("name", ["PD", "PI", "PID"])
def test_linear_drive_with_load_agrees_with_forced_response(name):
    t = np.arange(0.0, 10.0, 0.01)
    r = 30.0 * np.sin(0.7 * t)
    d = 20.0 + 10.0 * np.sin(1.3 * t)
    res = cdpr.simulate_drive(CTRLS[name], PLANT, t, r, cdpr.DriveParams.linear(), load=d)
    assert np.max(np.abs(res.y - _forced_with_load(CTRLS[name], t, r, d))) <= 1e-8
    np.testing.assert_array_equal(res.load, d)


def test_no_load_is_exactly_a_zero_load_and_the_old_drive():
    t = np.arange(0.0, 5.0, 0.01)
    r = np.full_like(t, 30.0)
    d = cdpr.DriveParams(dead_band=1.0)
    base = cdpr.simulate_drive(CTRLS["PD"], PLANT, t, r, d)
    zero = cdpr.simulate_drive(CTRLS["PD"], PLANT, t, r, d, load=np.zeros_like(t))
    for a, b in ((base.y, zero.y), (base.u, zero.u), (base.velocity, zero.velocity)):
        np.testing.assert_array_equal(a, b)
    lin = cdpr.simulate_drive(CTRLS["PD"], PLANT, t, r, cdpr.DriveParams.linear())
    assert np.max(np.abs(lin.y - simulate_linear(CTRLS["PD"], PLANT, t, r))) <= 1e-9


def test_pd_holds_a_load_with_the_offset_load_over_p():
    """PD: at rest u = P e must balance the load d, so e = d / P (closed form, the D part is zero at rest)."""
    t = np.arange(0.0, 15.0, 0.01)
    d = 34.5  # % (0.49 N·m)
    res = cdpr.simulate_drive(CTRLS["PD"], PLANT, t, np.zeros_like(t), cdpr.DriveParams.linear(),
                              load=np.full_like(t, d))
    assert res.y[-1] == pytest.approx(-d / 0.2964, rel=1e-9)
    held = cdpr.simulate_drive(CTRLS["PD"], PLANT, t, np.zeros_like(t), cdpr.DriveParams.linear(),
                               load=np.full_like(t, d), initial_load=d)
    np.testing.assert_allclose(held.y, -d / 0.2964, rtol=1e-12)


@pytest.mark.parametrize("name", ["PI", "PID"])
def test_an_integrator_holds_a_load_without_offset(name):
    """PI, PID: the integrator carries the load, e = 0 at rest; Table 4's I/P makes it slow (45 s, 140 s)."""
    t = np.arange(0.0, 1500.0, 0.01)
    d = 34.5
    res = cdpr.simulate_drive(CTRLS[name], PLANT, t, np.zeros_like(t), cdpr.DriveParams.linear(),
                              load=np.full_like(t, d))
    assert abs(res.y[-1]) < 1e-3 * d / 0.2964
    held = cdpr.simulate_drive(CTRLS[name], PLANT, t[:500], np.zeros(500), cdpr.DriveParams.linear(),
                               load=np.full(500, d), initial_load=d)
    assert np.max(np.abs(held.y)) < 1e-9
    np.testing.assert_allclose(held.u, d, rtol=1e-12)


def test_a_callable_spring_load_settles_where_the_closed_form_says():
    """A load k·y on a PD holding R: P (R - y) = k y, so y = P R / (P + k)."""
    t = np.arange(0.0, 15.0, 0.01)
    k, big_r = 0.1, 40.0
    res = cdpr.simulate_drive(CTRLS["PD"], PLANT, t, np.full_like(t, big_r), cdpr.DriveParams.linear(),
                              load=lambda tk, y: k * y)
    assert res.y[-1] == pytest.approx(0.2964 * big_r / (0.2964 + k), rel=1e-9)
    np.testing.assert_allclose(res.load, k * res.y, rtol=1e-12)


def test_bad_load_raises():
    t = np.arange(0.0, 1.0, 0.01)
    with pytest.raises(ValueError, match="load"):
        cdpr.simulate_drive(CTRLS["PD"], PLANT, t, np.zeros_like(t), load=np.ones(3))
    with pytest.raises(ValueError, match="initial_load"):
        cdpr.simulate_drive(CTRLS["PD"], PLANT, t, np.zeros_like(t), initial_load=150.0)


@pytest.fixture(scope="module")
def moves():
    return cdpr.paper_moves(ROBOT)


def test_load_false_recovers_the_load_free_drives(moves):
    m = moves["diagonal"]
    res = cdpr.simulate_move(ROBOT, m.start, m.end, load=False)
    assert not np.any(res.load_torque) and res.mass == 0.0
    deg = 180 / math.pi
    for q_ref, q in zip(res.q_reference, res.q_motor, strict=True):
        run = cdpr.simulate_drive(CTRLS["PD"], PLANT, res.t, q_ref * deg)
        np.testing.assert_array_equal(q, run.y / deg)
    weightless = cdpr.simulate_move(ROBOT, m.start, m.end, mass=0.0)
    np.testing.assert_array_equal(weightless.simulated, res.simulated)


def test_loaded_vertical_move_against_one_drive_with_the_vectorised_load(moves):
    """On the axis of symmetry both drums see the same load: one drive with a callable load built from
    forward kinematics and drum_load_torques (not the inner loop's float model) gives the same drum angles."""
    m = moves["vertical"]
    res = cdpr.simulate_move(ROBOT, m.start, m.end)
    deg = 180 / math.pi
    l0 = cdpr.inverse_kinematics(ROBOT, *m.start)
    _, _, ay = cdpr.quintic(m.start[1], m.end[1], cdpr.motion.Move.DURATION, res.t)
    ay_at = dict(zip(res.t.tolist(), ay.tolist(), strict=True))
    y_start = []

    def load(tk, y):
        y_start.append(y) if not y_start else None
        q = (y - y_start[0]) / deg
        x, yy = cdpr.forward_kinematics(ROBOT, l0[0] + 0.05 * q, l0[1] + 0.05 * q)
        return -cdpr.identification.load_input(cdpr.model.drum_load_torques(ROBOT, x, yy, 1.0, 0.0, ay_at[tk])[0])

    hold = -float(cdpr.identification.load_input(cdpr.model.drum_load_torques(ROBOT, *m.start, 1.0)[0]))
    run = cdpr.simulate_drive(CTRLS["PD"], PLANT, res.t, res.q_reference[0] * deg, load=load, initial_load=hold)
    np.testing.assert_allclose(res.q_motor[0], (run.y - run.y[0]) / deg, atol=1e-10)
    np.testing.assert_allclose(res.load_torque[0], -run.load / 100 * TAU_STALL, rtol=1e-10)


def _static_sag_pose(end_lengths, hold_offset, p_guess, gain):
    """Pose where the cables are the commanded end lengths plus the PD's offset change r (e(p) - e0).

    e(p) = 100 τ(p) / (τ_stall P) degrees of drum (closed form of the PD at rest), solved with scipy.
    """
    def residual(p):
        tau = np.array(cdpr.model.drum_load_torques(ROBOT, p[0], p[1], 1.0))
        e = np.radians(100 * tau / (TAU_STALL * gain)) - hold_offset
        return np.array(cdpr.inverse_kinematics(ROBOT, *p)) - (end_lengths + 0.05 * e)
    return fsolve(residual, p_guess, xtol=1e-13)


@pytest.mark.parametrize("name", ["horizontal", "diagonal", "vertical"])
def test_loaded_move_ends_at_the_closed_form_pd_sag(moves, name):
    m = moves[name]
    res = cdpr.simulate_move(ROBOT, m.start, m.end, drive=cdpr.DriveParams.linear(), settle=12.0)
    tau0 = np.array(cdpr.model.drum_load_torques(ROBOT, *m.start, 1.0))
    e0 = np.radians(100 * tau0 / (TAU_STALL * 0.2964))
    pose = _static_sag_pose(np.array(cdpr.inverse_kinematics(ROBOT, *m.end)), e0, np.array(m.end), 0.2964)
    np.testing.assert_allclose(res.simulated[:, -1], pose, atol=1e-7)
    assert res.final_error == pytest.approx(math.dist(pose, m.end), abs=1e-7)


def test_loaded_move_with_an_integrator_ends_on_the_end_point(moves):
    m = moves["vertical"]
    pd = cdpr.simulate_move(ROBOT, m.start, m.end, drive=cdpr.DriveParams.linear())
    res = cdpr.simulate_move(ROBOT, m.start, m.end, drive=cdpr.DriveParams.linear(), settle=1500.0,
                            controller=CTRLS["PID"])
    err = np.hypot(*(res.simulated - np.array(m.end)[:, None]))
    # no offset at rest: the error keeps shrinking (the load-stiffened integrator's time constant is minutes)
    assert np.all(np.diff(err[-100000::10000]) < 0)
    assert res.final_error < 0.01 * pd.final_error


def test_mass_and_load_arguments(moves):
    m = moves["horizontal"]
    with pytest.raises(ValueError, match="mass"):
        cdpr.simulate_move(ROBOT, m.start, m.end, mass=-1.0)
    heavy = cdpr.simulate_move(ROBOT, m.start, m.end, mass=1.5)
    light = cdpr.simulate_move(ROBOT, m.start, m.end)
    assert heavy.mass == 1.5 and light.mass == 1.0
    assert heavy.final_error > light.final_error
    assert heavy.load_torque.shape == (2, heavy.t.size)
