"""Tests of ``cdpr.control.pid``: the PID, PI and PD position controllers of the paper (§3.3.2, Table 4) and their loops
with eq. 12."""

import math

import control
import numpy as np
import pytest

import cdpr
from cdpr.control.pid import _filter_pole
from references import INDEPENDENT, PLANT


def _python_control_loop(name, dt=0.01):
    """Table 4's loop built from python-control alone: backward Euler (1/s → dt z/(z - 1)), ZOH plant of eq. 12."""
    g = cdpr.PAPER.value(f"controllers.{name}")
    integ = dt * control.tf([1, 0], [1, -1], dt)
    c = g["P"] + g.get("I", 0.0) * integ
    if "D" in g:
        c = c + g["D"] * g["N"] / (1 + g["N"] * integ)
    plant = control.c2d(control.tf([17.18], [1, 1.933, 0]), dt, "zoh")  # eq. 12 as printed
    return control.feedback(c * plant, 1)


@pytest.mark.parametrize("name", ["PID", "PI", "PD"])
def test_paper_loops_against_python_control_and_the_paper(name):
    info = control.step_info(_python_control_loop(name), T=np.arange(0, 60, 0.01), SettlingTimeThreshold=0.02)
    m = cdpr.control.loop_metrics(cdpr.paper_controllers()[name], PLANT)
    assert m.stable and np.all(np.abs(m.poles) < 1)
    assert m.settling_time == pytest.approx(info["SettlingTime"], abs=1e-9)
    assert m.overshoot == pytest.approx(info["Overshoot"], abs=1e-4)
    assert (info["SettlingTime"], info["Overshoot"]) == pytest.approx(INDEPENDENT[name], abs=2e-3)
    target = {"PID": 1.5, "PD": 1.5, "PI": 4.0}[name]
    assert target in cdpr.PAPER.value("controllers.settling_times")
    if name == "PI":  # the paper's 4 s is not met: 5.834/(a/2) = 6.04 s is the no-overshoot bound (see below)
        assert info["SettlingTime"] > 1.5 * target
    else:
        assert info["SettlingTime"] == pytest.approx(target, abs=0.011)


def _python_control_discretised(name, method, dt=0.01):
    """Table 4's controller discretised by python-control or by the hand formulas of the method (not cdpr).

    Tustin: python-control's bilinear c2d of P + I/s + D N s/(s + N). Matched: the pole-zero map z = e^{s dt}
    per term; I/s keeps its pole at z = 1 as dt/(z - 1); D N s/(s + N) has its zero at z = 1 and its pole at
    p = e^{-N dt}, K (z - 1)/(z - p), with K set by the low-frequency gain D s: near z = 1, z - 1 ≈ s dt, so
    K dt/(1 - p) = D, K = D (1 - p)/dt. Backward Euler: 1/s → dt z/(z - 1) (as in _python_control_loop).
    """
    g = cdpr.PAPER.value(f"controllers.{name}")
    if method == "tustin":
        s = control.tf("s")
        c = g["P"] + g.get("I", 0.0) / s
        if "D" in g:
            c = c + g["D"] * g["N"] * s / (s + g["N"])
        return control.c2d(c, dt, "tustin")
    z = control.tf([1, 0], [1], dt)
    if method == "backward_euler":
        integ = dt * z / (z - 1)
    else:
        integ = dt / (z - 1)
    c = g["P"] + g.get("I", 0.0) * integ
    if "D" in g:
        if method == "matched":
            p = math.exp(-g["N"] * dt)
            c = c + g["D"] * (1 - p) / dt * (z - 1) / (z - p)
        else:
            c = c + g["D"] * g["N"] / (1 + g["N"] * integ)
    return c


@pytest.mark.parametrize("method", ["backward_euler", "tustin", "matched"])
def test_stable_discretisations_give_the_same_settling(method):
    # the filter is ten times faster than the loop: every stable discretisation settles like backward Euler.
    # Reference: python-control's step_info of feedback(C · c2d(G, zoh), 1) with C built above, not by cdpr.
    plant = control.c2d(control.tf([17.18], [1, 1.933, 0]), 0.01, "zoh")  # eq. 12 as printed
    t = np.arange(0, 60, 0.01)
    for name, c in cdpr.paper_controllers(method=method).items():
        loop = control.feedback(_python_control_discretised(name, method) * plant, 1)
        assert np.all(np.abs(control.poles(loop)) < 1), name
        info = control.step_info(loop, T=t, SettlingTimeThreshold=0.02)
        m = cdpr.control.loop_metrics(c, PLANT)
        assert m.stable and m.settling_time == pytest.approx(info["SettlingTime"], abs=0.011), name
        assert info["SettlingTime"] == pytest.approx(INDEPENDENT[name][0], abs=0.03), name


def test_backward_euler_reproduces_critically_damped_1p5_s():
    m = {k: cdpr.control.loop_metrics(c, PLANT) for k, c in cdpr.paper_controllers().items()}
    for name in ("PID", "PD"):
        assert m[name].settling_time == pytest.approx(1.5, abs=0.03)
        assert m[name].damping == pytest.approx(1.0, abs=1e-6)
        assert m[name].overshoot < 1.0
    assert m["PI"].damping == pytest.approx(1.0, abs=1e-6)


def test_forward_euler_unstable_for_paper_N():
    with pytest.raises(ValueError, match="N\\*dt"):
        cdpr.paper_controllers(method="forward_euler")
    g = cdpr.paper_gains()["PD"]
    c = cdpr.control.pid_tf(g, 0.01, "forward_euler", allow_unstable=True)
    assert np.max(np.abs(c.poles())) > 1
    assert _filter_pole(g.N, 0.01, "forward_euler") == pytest.approx(1 - g.N * 0.01)
    assert cdpr.control.pid_tf(g, 0.001, "forward_euler") is not None  # N dt < 2 is fine


def test_pid_tf_low_frequency_matches_continuous():
    g = cdpr.PIDGains(P=0.3, I=0.1, D=0.15, N=300.0)
    for m in cdpr.control.PID_METHODS:
        c = cdpr.control.pid_tf(g, 0.001, m)
        w = 0.5
        z = np.exp(1j * w * 0.001)
        s = 1j * w
        cont = g.P + g.I / s + g.D * g.N / (1 + g.N / s)
        assert c(z) == pytest.approx(cont, rel=2e-2)


@pytest.mark.parametrize("kwargs,name", [
    (dict(P=-1.0), "P"), (dict(P=1.0, I=-0.1), "I"), (dict(P=1.0, D=-0.1, N=10.0), "D"),
    (dict(P=1.0, D=0.1), "N"), (dict(P=1.0, D=0.1, N=-5.0), "N")])
def test_bad_gains_name_the_parameter(kwargs, name):
    with pytest.raises(ValueError, match=f"^{name} must"):
        cdpr.PIDGains(**kwargs)


@pytest.mark.parametrize("dt", [0.0, -0.01, math.nan])
def test_bad_dt(dt):
    with pytest.raises(ValueError, match="dt must"):
        cdpr.paper_controllers(dt=dt)
    with pytest.raises(ValueError, match="dt must"):
        cdpr.tune_controller(PLANT, "PD", 1.5, dt=dt)


def test_bad_method():
    with pytest.raises(ValueError, match="method must"):
        cdpr.paper_controllers(method="euler")


def test_settling_factor_and_settling_time():
    x = cdpr.control.critically_damped_settling_factor()
    assert (1 + x) * math.exp(-x) == pytest.approx(0.02)
    t = np.linspace(0, 10, 10001)
    y = 1 - np.exp(-t)
    assert cdpr.control.settling_time(t, y) == pytest.approx(math.log(50), abs=2e-3)
    assert cdpr.control.settling_time(t[:100], y[:100]) == math.inf


@pytest.mark.parametrize("name", ["PID", "PI", "PD"])
def test_loop_metrics_carry_the_step_python_control_gives(name):
    """LoopResult.t and .y are the unit step of the loop built from python-control alone."""
    m = cdpr.control.loop_metrics(cdpr.paper_controllers()[name], PLANT, horizon=8.0)
    t = np.arange(0.0, 8.0, 0.01)
    np.testing.assert_allclose(m.t, t, rtol=0, atol=1e-12)
    np.testing.assert_allclose(m.y, control.step_response(_python_control_loop(name), T=t).outputs, atol=1e-9)
    ref = control.forced_response(_python_control_loop(name), T=t, U=np.ones_like(t)).outputs
    np.testing.assert_allclose(m.y, ref, atol=1e-9)


def test_paper_settling_targets_are_section_3_3_2s():
    assert cdpr.control.paper_settling_targets() == {"PID": 1.5, "PI": 4.0, "PD": 1.5}  # §3.3.2, read by hand
    assert "inference" in cdpr.control.paper_settling_targets.__doc__
    assert cdpr.control.pid._PAPER_SETTLING_INFERRED == {"PI"}
