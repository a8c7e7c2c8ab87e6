"""The gear between motor and drum (cdpr.control.transmission) against hand closed forms and python-control."""

import math

import control as ct
import numpy as np
import pytest

import cdpr
from cdpr.control.transmission import (
    Transmission,
    _datasheet_efficiency,
    _staged_backdriving_efficiency,
    reflected_dynamics,
)

P_SLOW = 0.04  # a P loop on eq. 12 with K P < p² / 4: overdamped, the position approaches its rest monotonically


PLANT = cdpr.paper_motor().position_tf  # eq. 12
#: Eq. 12 behind a fast first-order lag (an armature pole at 100 rad/s): a third-order plant of relative degree 3.
LAGGED = PLANT * ct.tf([100.0], [1.0, 100.0])

def test_backdrive_factor_and_self_locking():
    assert Transmission().backdrive_factor == 1.0 and not Transmission().self_locking
    assert Transmission(0.5, 0.6).backdrive_factor == pytest.approx(0.3)
    assert Transmission(0.5, 0.0).self_locking and Transmission(0.5, -1.0).backdrive_factor == -0.5


def test_net_input_is_the_hand_band():
    # load d = 10 % opposing positive motion, λ = 0.3: lifting edge 10, lowering edge 3, held between
    gear = Transmission(0.5, 0.6)
    u = np.array([15.0, 10.0, 6.0, 3.0, -2.0])
    assert gear.net_input(u, 10.0) == pytest.approx([5.0, 0.0, 0.0, 0.0, -5.0])
    # a load of the other sign mirrors the band: edges -10 and -3
    assert gear.net_input(-u, -10.0) == pytest.approx([-5.0, 0.0, 0.0, 0.0, 5.0])
    # the lossless gear is u - d
    assert Transmission().net_input(u, 10.0) == pytest.approx(u - 10.0)


@pytest.mark.parametrize(("driving", "backdriving"), [(1.0, 1.0), (0.4, 0.4), (0.4, 0.0), (0.4, -0.5)])
@pytest.mark.parametrize("step", [600.0, -600.0])
@pytest.mark.parametrize("plant", [PLANT, LAGGED], ids=["eq12", "eq12-lagged"])
def test_p_loop_rests_where_the_gear_edge_balances_the_input(driving, backdriving, step, plant):
    """Hand closed form: a P loop at rest has P e on the edge of the regime it arrived in, whatever the plant's order.

    The load d = -10 % assists positive motion, so a positive step lowers (the gear back-driven: e = λ d / P)
    and a negative one lifts (the motor turns the gear: e = d / P).
    """
    gear = Transmission(driving, backdriving)
    drive = cdpr.DriveParams(u_limit=None, encoder_ppr=None, transmission=gear)
    t = 0.01 * np.arange(6000)
    r = np.full(t.size, step)
    r[0] = 0.0
    load = -10.0
    res = cdpr.simulate_drive(ct.tf([P_SLOW], [1], 0.01), plant, t, r, drive,
                              load=np.full(t.size, load), initial_load=load)
    edge = gear.backdrive_factor * load if step > 0 else load
    assert res.error[-1] == pytest.approx(edge / P_SLOW, abs=1e-6)
    assert np.all(np.sign(step) * np.diff(res.y) >= -1e-12)  # monotone: the regime never flips


def test_self_locking_gear_holds_a_heavier_load_a_lossless_one_gives_way_to():
    t = 0.01 * np.arange(400)
    load = np.where(t < 1.0, -10.0, -20.0)  # the load doubles, pulling the drum the positive way
    ctrl = ct.tf([P_SLOW], [1], 0.01)
    runs = {}
    for name, gear in {"locking": Transmission(0.4, 0.0), "lossless": Transmission()}.items():
        drive = cdpr.DriveParams(u_limit=None, encoder_ppr=None, transmission=gear)
        runs[name] = cdpr.simulate_drive(ctrl, PLANT, t, np.zeros(t.size), drive, load=load,
                                         initial_load=-10.0)
    assert np.ptp(runs["locking"].y) == pytest.approx(0.0, abs=1e-9)  # input -10 % lies in the band [-20, 0]
    assert np.ptp(runs["lossless"].y) > 1.0


def test_lossless_gear_is_the_plain_drive():
    t = 0.01 * np.arange(300)
    r = 50 * np.sin(t)
    ctrl = cdpr.paper_controllers()["PD"]
    plain = cdpr.simulate_drive(ctrl, PLANT, t, r, load=np.full(t.size, 5.0))
    via = cdpr.simulate_drive(ctrl, PLANT, t, r, cdpr.DriveParams(transmission=Transmission(1.0, 1.0)),
                              load=np.full(t.size, 5.0))
    assert np.array_equal(plain.y, via.y)


def test_transmission_checks():
    with pytest.raises(ValueError, match="driving_efficiency must be a finite number in \\(0, 1\\]"):
        Transmission(0.0, 0.5)
    with pytest.raises(ValueError, match="backdriving_efficiency must be a finite number <= 1"):
        Transmission(0.5, 1.5)
    with pytest.raises(TypeError, match="transmission must be a cdpr.control.Transmission"):
        cdpr.DriveParams(transmission=0.5)
    degree_one = ct.tf([1.0, 1.0], [1.0, 3.0, 0.0])  # its velocity jumps with the input: not a state
    t = 0.01 * np.arange(10)
    with pytest.raises(ValueError, match="needs a plant whose velocity is a state"):
        cdpr.simulate_drive(ct.tf([0.1], [1], 0.01), degree_one, t, np.ones(10),
                            cdpr.DriveParams(transmission=Transmission(0.5, 0.5)))
    with pytest.raises(ValueError, match="a lossy transmission needs a plant with an integrator"):
        cdpr.simulate_drive(ct.tf([0.1], [1], 0.01), ct.tf([1.0], [1.0, 3.0, 2.0]), t, np.ones(10),
                            cdpr.DriveParams(transmission=Transmission(0.5, 0.5)))


def test_reflected_dynamics_hand_values():
    dyn = reflected_dynamics().reflected
    j = 1.42 / (100 * 17.18 * math.pi / 180)  # τ_stall / (100 K), K in rad/s² per PWM %
    assert dyn["time_constant"] == pytest.approx(1 / 1.933)
    assert dyn["inertia"] == pytest.approx(j)
    assert dyn["damping"] == pytest.approx(1.933 * j)
    assert dyn["electrical_damping"] == pytest.approx(1.42 / (150 * 2 * math.pi / 60))
    assert dyn["rotor_inertia"] == pytest.approx(j / 70 ** 2)
    assert dyn["solid_motor_inertia"] == pytest.approx(0.5 * 0.22 * 0.0185 ** 2)
    assert dyn["rotor_share"] == pytest.approx(j / 4900 / (0.5 * 0.22 * 0.0185 ** 2))
    bound = 0.5 * 0.22 * 0.0185 ** 2 * 4900 / dyn["electrical_damping"]
    assert dyn["bound_time_constant"] == pytest.approx(bound)


def test_reflected_rotor_inertia_through_the_gears_efficiency():
    """Issue 24: the rotor passes on τ_e - J_r N ω̇ and the drum gets η_d N times that (Table 3's torques are net
    of η_d), so J = η_d N² J_r: J_r = J / (η_d N²). By hand: J = 1.42 / (100 · 17.18 · π/180) = 4.736e-3 kg·m²,
    η_d = k_t / k_e = (1.42 / 5) / ((12 - 2.4 · 0.3) / (150 · 2π/60)) = 0.3955, N = 70: J_r = 244.4 g·cm², 65 % of
    the bound 0.22 · 0.037² / 8 = 376.5 g·cm² (through a lossless gear 96.6 g·cm², 26 %)."""
    j = 1.42 / (100 * 17.18 * math.pi / 180)
    eta = (1.42 / 5) / ((12 - 12 / 5 * 0.3) / (150 * 2 * math.pi / 60))
    dyn = reflected_dynamics().reflected
    gear = reflected_dynamics()
    assert gear.driving_efficiency == pytest.approx(eta, rel=1e-12) == pytest.approx(0.3955, abs=1e-4)
    assert gear == Transmission.from_datasheet()  # and it back-drives as the datasheet's four stages
    assert 1e7 * dyn["lossy_rotor_inertia"] == pytest.approx(1e7 * j / (eta * 70 ** 2), rel=1e-9)
    assert 1e7 * dyn["lossy_rotor_inertia"] == pytest.approx(244.4, abs=0.1)
    assert 1e7 * dyn["rotor_inertia"] == pytest.approx(96.6, abs=0.1)
    assert round(100 * dyn["lossy_rotor_share"]) == 65 and round(100 * dyn["rotor_share"]) == 26
    assert dyn["lossy_bound_time_constant"] == pytest.approx(eta * dyn["bound_time_constant"])
    assert reflected_dynamics(driving_efficiency=1.0).reflected["lossy_rotor_inertia"] == pytest.approx(j / 4900)
    with pytest.raises(ValueError, match="driving_efficiency"):
        reflected_dynamics(driving_efficiency=0.0)


def test_datasheet_efficiency_by_hand():
    """k_t / k_e from Table 3 (12 V, 5 A stall, 0.3 A free, 1.42 N·m, 150 rpm): 0.284 / 0.7181 = 0.3955; with the
    free current charged to the motor's friction, k_t = 1.42 / 4.7 = 0.3021 and η_d = 0.4207."""
    k_e = (12 - 2.4 * 0.3) / (150 * 2 * math.pi / 60)
    assert _datasheet_efficiency() == pytest.approx(0.284 / k_e, rel=1e-12)
    assert _datasheet_efficiency(subtract_free_current=True) == pytest.approx(1.42 / 4.7 / k_e, rel=1e-12)
    m = cdpr.identification.MotorParams.from_datasheet()
    assert _datasheet_efficiency() == pytest.approx(m.torque_constant / m.back_emf_constant, rel=1e-12)


def test_staged_backdriving_efficiency_by_hand():
    """Load-proportional losses: a stage loses (1 - η_s)/η_s of its output-side power either way, so it passes
    2 - 1/η_s back. η_d = 0.40 in 4 stages: η_s = 0.4^(1/4) = 0.79527, 2 - 1/η_s = 0.74258, train 0.74258⁴ = 0.3041;
    a single stage at 0.40 gives 2 - 2.5 = -0.5 (self-locking); a lossless train stays lossless."""
    assert _staged_backdriving_efficiency(0.4, 4) == pytest.approx(0.74258 ** 4, rel=1e-4)
    assert _staged_backdriving_efficiency(0.4, 1) == pytest.approx(-0.5)
    assert _staged_backdriving_efficiency(1.0, 3) == 1.0
    assert _staged_backdriving_efficiency(0.81, 2) == pytest.approx((2 - 1 / 0.9) ** 2)
    with pytest.raises(ValueError, match="stages"):
        _staged_backdriving_efficiency(0.4, 0)


def test_the_datasheet_transmission_is_both_halves():
    """Transmission.from_datasheet: η_d of the datasheet, η_b of n equal stages of it (the two hand values above)."""
    for n in (1, 4):
        gear = Transmission.from_datasheet(n)
        assert gear.driving_efficiency == _datasheet_efficiency()
        assert gear.backdriving_efficiency == _staged_backdriving_efficiency(_datasheet_efficiency(), n)
    assert Transmission.from_datasheet(1).self_locking and not Transmission.from_datasheet().self_locking
    free = Transmission.from_datasheet(subtract_free_current=True)
    assert free.driving_efficiency == _datasheet_efficiency(subtract_free_current=True)
    with pytest.raises(ValueError, match="stages"):
        Transmission.from_datasheet(0)


def test_reflected_dynamics_time_constant_by_python_control():
    """J ω̇ = τ - b ω with the J and b found reaches 1 - 1/e of its final speed at t = 1/pole."""
    dyn = reflected_dynamics().reflected
    plant = ct.tf([1 / dyn["inertia"]], [1, dyn["damping"] / dyn["inertia"]])
    t = np.linspace(0, 5 * dyn["time_constant"], 5001)
    _, w = ct.step_response(plant, t)
    assert np.interp(1 - math.exp(-1), w / ct.dcgain(plant), t) == pytest.approx(1 / 1.933, rel=2e-3)


def test_reflected_dynamics_checks():
    with pytest.raises(ValueError, match="gear_ratio must be a finite number > 0"):
        reflected_dynamics(gear_ratio=0.0)
