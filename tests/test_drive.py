"""Tests of ``cdpr.control.drive``: A sampled DC-motor drive in closed loop with a discrete controller (paper
§3.3.3)."""

import control as ct
import numpy as np
import pytest

import cdpr
from references import CTRLS, saturated_drive, simulate_linear

PLANT = cdpr.paper_motor().position_tf


@pytest.mark.parametrize("name", ["PID", "PI", "PD"])
@pytest.mark.parametrize("kind", ["step", "sine"])
def test_linear_drive_agrees_with_forced_response(name, kind):
    t = np.arange(0, 10.0, 0.01)
    r = np.ones_like(t) if kind == "step" else np.sin(t)
    res = cdpr.simulate_drive(CTRLS[name], PLANT, t, r, cdpr.DriveParams.linear())
    ref = simulate_linear(CTRLS[name], PLANT, t, r)
    assert np.max(np.abs(res.y - ref)) <= 1e-9


@pytest.mark.parametrize("plant", [ct.tf([2.0], [1.0, 3.0]), PLANT * ct.tf([100.0], [1.0, 100.0]),
                                   ct.tf([1.0], [1.0, 3.0, 2.0, 0.0])], ids=["first", "eq12-lagged", "third"])
def test_linear_drive_of_any_plant_order_agrees_with_forced_response(plant):
    """One recursion for every order: a first-order and two third-order plants against python-control."""
    t = np.arange(0, 5.0, 0.01)
    for name in ("PID", "PD"):
        res = cdpr.simulate_drive(CTRLS[name], plant, t, np.sin(t), cdpr.DriveParams.linear())
        assert np.max(np.abs(res.y - simulate_linear(CTRLS[name], plant, t, np.sin(t)))) <= 1e-9


def test_motor_and_tf_plants_agree_and_velocity_is_derivative():
    t = np.arange(0, 5.0, 0.01)
    r = np.ones_like(t)
    a = cdpr.simulate_drive(CTRLS["PD"], cdpr.paper_motor(), t, r)
    b = cdpr.simulate_drive(CTRLS["PD"], PLANT, t, r)
    assert np.array_equal(a.y, b.y)
    fd = np.gradient(a.y, t)
    assert np.max(np.abs(fd[5:-5] - a.velocity[5:-5])) < 0.05 * np.max(np.abs(a.velocity)) + 1.0


def test_saturation_quantisation_dead_band():
    t = np.arange(0, 5.0, 0.01)
    r = np.full_like(t, 30.0)
    d = cdpr.DriveParams(u_limit=10.0, encoder_ppr=4480, dead_band=1.0)
    res = cdpr.simulate_drive(CTRLS["PD"], PLANT, t, r, d)
    assert np.max(np.abs(res.u)) <= 10.0 and np.max(np.abs(res.u_command)) > 10.0
    q = 360 / 4480  # one count in degrees
    assert np.allclose(res.y_measured / q, np.round(res.y_measured / q))
    assert np.all(res.y - res.y_measured >= -1e-12) and np.all(res.y - res.y_measured < q + 1e-12)
    # a PD with a dead band stops short, where its command |P e| is inside the dead band
    assert abs(res.u[-1]) <= 1.0 and abs(res.velocity[-1]) < 0.05  # °/s, coasting to rest
    assert 0.5 / 0.2964 < res.error[-1] <= 1.0 / 0.2964 + q


def test_anti_windup_reduces_pid_overshoot_under_saturation():
    t = np.arange(0, 20.0, 0.01)
    r = np.full_like(t, 30.0)
    g = cdpr.PIDGains(P=0.3, I=0.3, D=0.1, N=100.0)
    c = cdpr.control.pid_tf(g, 0.01)
    wind = cdpr.simulate_drive(c, PLANT, t, r, cdpr.DriveParams(u_limit=5.0))
    aw = cdpr.simulate_drive(c, PLANT, t, r, cdpr.DriveParams(u_limit=5.0, anti_windup=True))
    assert np.max(aw.y) < np.max(wind.y)


@pytest.mark.parametrize("kwargs,name", [(dict(dt=0.0), "dt"), (dict(dt=-1.0), "dt"),
                                         (dict(u_limit=-1.0), "u_limit"), (dict(encoder_ppr=0), "encoder_ppr"),
                                         (dict(dead_band=-0.5), "dead_band"),
                                         (dict(units_per_rev=0.0), "units_per_rev")])
def test_bad_drive_params(kwargs, name):
    with pytest.raises(ValueError, match=f"^{name} must"):
        cdpr.DriveParams(**kwargs)


def test_bad_simulation_inputs():
    t = np.arange(0, 1.0, 0.01)
    with pytest.raises(ValueError, match="reference must"):
        cdpr.simulate_drive(CTRLS["PD"], PLANT, t, np.ones(t.size + 1))
    with pytest.raises(ValueError, match="uniformly spaced"):
        cdpr.simulate_drive(CTRLS["PD"], PLANT, t * 2, np.ones(t.size))
    with pytest.raises(ValueError, match="controller must be discrete"):
        cdpr.simulate_drive(cdpr.paper_controllers(dt=0.02)["PD"], PLANT, t, np.ones(t.size))
    with pytest.raises(ValueError, match="plant must"):
        cdpr.simulate_drive(CTRLS["PD"], CTRLS["PI"], t, np.ones(t.size))
    with pytest.raises(ValueError, match="gain must"):
        cdpr.identification.Motor(-1.0, 1.0)
    with pytest.raises(ValueError, match="pole must"):
        cdpr.identification.Motor(1.0, 0.0)


def test_higher_order_plant_takes_the_general_path_exactly():
    import control as ct

    plant3 = PLANT * ct.tf([20.0], [1.0, 20.0])  # an extra electrical pole: third order
    t = np.arange(0, 5.0, 0.01)
    r = np.sin(t)
    res = cdpr.simulate_drive(CTRLS["PID"], plant3, t, r, cdpr.DriveParams.linear())
    assert np.max(np.abs(res.y - simulate_linear(CTRLS["PID"], plant3, t, r))) <= 1e-9


@pytest.mark.parametrize("name", ["PID", "PI", "PD"])
def test_saturated_quantised_drive_agrees_with_an_explicit_loop(name):
    """The default drive (100 % saturation, 4480-ppr encoder) on the pattern, against references.saturated_drive."""
    sig = cdpr.control.pattern_signal(0.01)
    res = cdpr.simulate_drive(CTRLS[name], PLANT, sig.t, sig.r)
    assert bool(np.abs(res.u_command).max() > 100.0) is (name != "PI")  # the pattern saturates the PID's and PD's input
    np.testing.assert_allclose(res.y, saturated_drive(CTRLS[name], PLANT, sig.t, sig.r), atol=1e-8)
