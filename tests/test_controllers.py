"""Table 4's controllers, their discretisations, loop figures and the tuner."""

import math

import control
import numpy as np
import pytest

import cdpr

PLANT = cdpr.paper_motor().position_tf


def _python_control_loop(name, dt=0.01):
    """Table 4's loop built from python-control alone: backward Euler (1/s → dt z/(z - 1)), ZOH plant of eq. 12."""
    g = cdpr.PAPER.value(f"controllers.{name}")
    integ = dt * control.tf([1, 0], [1, -1], dt)
    c = g["P"] + g.get("I", 0.0) * integ
    if "D" in g:
        c = c + g["D"] * g["N"] / (1 + g["N"] * integ)
    plant = control.c2d(control.tf([17.18], [1, 1.933, 0]), dt, "zoh")  # eq. 12 as printed
    return control.feedback(c * plant, 1)


# python-control's step_info (2 % band) on those loops; the paper's §3.3.2 targets are 1.5 s (PID, PD) and 4 s (PI)
INDEPENDENT = {"PID": (1.50, 0.824), "PD": (1.49, 0.0), "PI": (6.44, 1.576)}


@pytest.mark.parametrize("name", ["PID", "PI", "PD"])
def test_paper_loops_against_python_control_and_the_paper(name):
    info = control.step_info(_python_control_loop(name), T=np.arange(0, 60, 0.01), SettlingTimeThreshold=0.02)
    m = cdpr.loop_metrics(cdpr.paper_controllers()[name], PLANT)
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


def test_critically_damped_pi_bound():
    # with C = P + I/s on K/(s^2 + a s) the poles sum to -a; the best no-overshoot real-pole loop is a double pole
    # at -a/2 (third pole cancelled by the zero), whose 2 % settling is x/(a/2), (1 + x) e^{-x} = 0.02, x = 5.834
    a = 1.933
    assert cdpr.critically_damped_settling_factor() == pytest.approx(5.8339, abs=1e-4)
    assert cdpr.critically_damped_settling_factor() / (a / 2) == pytest.approx(6.036, abs=1e-3)
    assert cdpr.pi_settling_bound(a) == pytest.approx(6.036, abs=1e-3)
    # python-control: the P-only loop with that double pole (K P = a²/4) settles in the bound
    double = control.step_info(control.feedback(control.tf([a * a / 4], [1, a, 0]), 1), T=np.arange(0, 20, 1e-3))
    assert double["SettlingTime"] == pytest.approx(6.036, abs=2e-3)
    with pytest.raises(ValueError, match="pole"):
        cdpr.pi_settling_bound(0.0)
    # Table 4's PI is 0.4 s slower than that bound; a real-pole PI that overshoots inside the band is faster still
    fast = control.step_info(control.feedback(
        (0.0545 + 0.00055 * 0.01 * control.tf([1, 0], [1, -1], 0.01))
        * control.c2d(control.tf([17.18], [1, a, 0]), 0.01, "zoh"), 1), T=np.arange(0, 60, 0.01))
    assert fast["SettlingTime"] == pytest.approx(5.25, abs=0.011) and fast["Overshoot"] < 2.0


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
        m = cdpr.loop_metrics(c, PLANT)
        assert m.stable and m.settling_time == pytest.approx(info["SettlingTime"], abs=0.011), name
        assert info["SettlingTime"] == pytest.approx(INDEPENDENT[name][0], abs=0.03), name


def test_backward_euler_reproduces_critically_damped_1p5_s():
    m = {k: cdpr.loop_metrics(c, PLANT) for k, c in cdpr.paper_controllers().items()}
    for name in ("PID", "PD"):
        assert m[name].settling_time == pytest.approx(1.5, abs=0.03)
        assert m[name].damping == pytest.approx(1.0, abs=1e-6)
        assert m[name].overshoot < 1.0
    assert m["PI"].damping == pytest.approx(1.0, abs=1e-6)


def test_forward_euler_unstable_for_paper_N():
    with pytest.raises(ValueError, match="N\\*dt"):
        cdpr.paper_controllers(method="forward_euler")
    g = cdpr.paper_gains()["PD"]
    c = cdpr.pid_tf(g, 0.01, "forward_euler", allow_unstable=True)
    assert np.max(np.abs(c.poles())) > 1
    assert cdpr.filter_pole(g.N, 0.01, "forward_euler") == pytest.approx(1 - g.N * 0.01)
    assert cdpr.pid_tf(g, 0.001, "forward_euler") is not None  # N dt < 2 is fine


def test_pid_tf_low_frequency_matches_continuous():
    g = cdpr.PIDGains(P=0.3, I=0.1, D=0.15, N=300.0)
    for m in cdpr.PID_METHODS:
        c = cdpr.pid_tf(g, 0.001, m)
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


@pytest.mark.parametrize("structure,target", [("PD", 1.5), ("PID", 1.5), ("PI", 8.0)])
def test_tuner_meets_target_critically_damped(structure, target):
    res = cdpr.tune_controller(PLANT, structure, target, dt=0.01)
    assert abs(res.metrics.settling_time / target - 1) <= 0.05
    assert res.metrics.damping >= 0.99
    assert res.gains.structure == structure


@pytest.mark.parametrize("structure", ["PD", "PID"])
def test_tuner_damping_target_gives_the_second_order_overshoot(structure):
    """ζ = 0.5: python-control's closed loop (feedback of C·c2d(G)) has no pole less damped than 0.99 ζ and
    overshoots like a dominant pair, exp(-πζ/√(1-ζ²)) = 16.3 % (closed form), within 5 %."""
    zeta, target = 0.5, 1.5
    res = cdpr.tune_controller(PLANT, structure, target, damping=zeta, dt=0.01)
    loop = control.feedback(res.controller * control.c2d(PLANT, 0.01, "zoh"), 1)
    _, damping, _ = control.damp(loop, doprint=False)
    assert 0.99 * zeta <= damping.min() <= 1.05 * zeta
    info = control.step_info(loop, T=np.arange(0.0, 20.0, 0.01), SettlingTimeThreshold=0.02)
    assert info["Overshoot"] == pytest.approx(100 * math.exp(-math.pi * zeta / math.sqrt(1 - zeta**2)), rel=0.05)
    assert abs(info["SettlingTime"] / target - 1) <= 0.05
    assert res.damping_target == zeta


@pytest.mark.parametrize("damping", [0.1, 1.2, math.nan])
def test_tuner_bad_damping(damping):
    with pytest.raises(ValueError, match=r"^damping must be a finite number in \[0.2, 1\]"):
        cdpr.tune_controller(PLANT, "PD", 1.5, damping=damping, dt=0.01)


def test_tuner_bad_structure_and_target():
    with pytest.raises(ValueError, match="structure"):
        cdpr.tune_controller(PLANT, "PIDD", 1.5, dt=0.01)
    with pytest.raises(ValueError, match="settling_time_target"):
        cdpr.tune_controller(PLANT, "PD", 0.01, dt=0.01)


def test_settling_factor_and_settling_time():
    x = cdpr.critically_damped_settling_factor()
    assert (1 + x) * math.exp(-x) == pytest.approx(0.02)
    t = np.linspace(0, 10, 10001)
    y = 1 - np.exp(-t)
    assert cdpr.settling_time(t, y) == pytest.approx(math.log(50), abs=2e-3)
    assert cdpr.settling_time(t[:100], y[:100]) == math.inf


def test_unit_checks_only_the_degree_reading_passes_both():
    literal, ours = cdpr.unit_system_checks()
    # same loop numbers, so the settling time cannot tell the readings apart ...
    assert literal.settling_times == ours.settling_times
    assert ours.settling_times["PD"] == pytest.approx(1.5, abs=0.03)
    # ... the free speed does: 889 rpm (5.9x Table 3) against 148 rpm
    assert literal.free_speed_ratio == pytest.approx(5.93, abs=0.01)
    assert ours.free_speed_ratio == pytest.approx(1.0, abs=0.02)


def test_unit_reading_study_only_factor_one_gives_1p5_s():
    rows = cdpr.unit_reading_study()
    fast = {r.reading for r in rows if r.controller == "PD" and abs(r.settling_time - 1.5) < 0.05}
    assert fast == {next(iter(cdpr.UNIT_READINGS))}
    assert cdpr.UNIT_READINGS[next(iter(fast))] == 1.0
    assert [r.factor for r in rows if r.controller == "PD"] == list(cdpr.UNIT_READINGS.values())


def test_method_steps_first_command_is_the_controllers_feedthrough():
    # A unit step at k = 0 meets y = 0 (the ZOH plant has no feedthrough), so u[0] = C(z → ∞). For the PD
    # P + D N s/(s + N): backward Euler s = (z-1)/(dt z) gives P + D N/(1 + N dt); Tustin s = 2(z-1)/(dt(z+1))
    # gives P + 2 D N/(2 + N dt). Forward Euler's filter pole 1 - N dt lies outside the unit circle for N dt > 2.
    g = cdpr.paper_gains()["PD"]
    dt = 0.01
    steps = cdpr.method_steps(g, cdpr.paper_motor().position_tf, dt=dt)
    assert steps.commands["backward_euler"][0] == pytest.approx(g.P + g.D * g.N / (1 + g.N * dt))
    assert steps.commands["tustin"][0] == pytest.approx(g.P + 2 * g.D * g.N / (2 + g.N * dt))
    assert steps.filter_product == pytest.approx(g.N * dt) and g.N * dt > 2
    assert steps.stable == {m: m != "forward_euler" for m in cdpr.PID_METHODS}
    assert np.abs(steps.positions["forward_euler"][-1]) > 1e3


@pytest.mark.parametrize("name", ["PID", "PI", "PD"])
def test_loop_metrics_carry_the_step_python_control_gives(name):
    """LoopMetrics.t and .y are the unit step of the loop built from python-control alone."""
    m = cdpr.loop_metrics(cdpr.paper_controllers()[name], PLANT, horizon=8.0)
    t = np.arange(0.0, 8.0, 0.01)
    np.testing.assert_allclose(m.t, t, rtol=0, atol=1e-12)
    np.testing.assert_allclose(m.y, control.step_response(_python_control_loop(name), T=t).outputs, atol=1e-9)
    ref = control.forced_response(_python_control_loop(name), T=t, U=np.ones_like(t)).outputs
    np.testing.assert_allclose(m.y, ref, atol=1e-9)


def test_paper_settling_targets_are_section_3_3_2s():
    assert cdpr.paper_settling_targets() == {"PID": 1.5, "PI": 4.0, "PD": 1.5}  # §3.3.2, read by hand
