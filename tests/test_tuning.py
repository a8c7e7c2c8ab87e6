"""Tests of ``cdpr.control.tuning``: its searches against brute-force grids of PI loops simulated without cdpr.

The grids close eq. 12 as printed, 17.18/(s² + 1.933 s), discretised by scipy's zero-order hold, with a PI
discretised by backward Euler by hand (1/s → dt z/(z - 1)); a loop is admissible when every closed-loop pole,
mapped to s = ln z / dt, has a damping ratio -Re s/|s| >= 0.99 ζ, and at ζ = 1 (critically damped) when every
pole is real (the tuner's rule).
"""

import functools
import math
import re

import control
import numpy as np
import pytest
from scipy import signal

import cdpr

DT = 0.01
PLANT = cdpr.paper_motor().position_tf
_GN, _GD, _ = signal.cont2discrete(([17.18], [1.0, 1.933, 0.0]), DT, method="zoh")
GN, GD = np.ravel(_GN), np.ravel(_GD)
N_SAMPLES = 3000  # 30 s, well past every settling time the grids meet


def _grid_pi(p, i):
    """2 % settling time (s) and smallest pole damping of the PI loop (1 only if every pole is real and positive
    in z), from scipy's lfilter on 30 s."""
    cn, cd = [p + i * DT, -p], [1.0, -1.0]  # P + I dt z/(z - 1)
    on, od = np.convolve(cn, GN), np.convolve(cd, GD)
    den = od + np.pad(on, (od.size - on.size, 0))
    z = np.roots(den).astype(complex)
    if np.max(np.abs(z)) >= 1:
        return math.inf, 0.0
    s = np.log(z) / DT
    y = signal.lfilter(on, den, np.ones(N_SAMPLES))
    out = np.nonzero(np.abs(y - 1) > 0.02)[0]
    ts = 0.0 if out.size == 0 else (math.inf if out[-1] == N_SAMPLES - 1 else (out[-1] + 1) * DT)
    real = bool(np.all(z.imag == 0) and np.all(z.real > 0))
    return ts, 1.0 if real else min(float(np.min(-s.real / np.abs(s))), 1 - 1e-15)


def _grid_fastest(ps, is_, zeta):
    """The fastest admissible loop of the grid ``ps`` × ``is_``: (settling time, P, I)."""
    best = (math.inf, None, None)
    for p in ps:
        for i in is_:
            ts, damping = _grid_pi(p, i)
            if damping >= (1.0 if zeta == 1.0 else 0.99 * zeta) and ts < best[0]:
                best = (ts, p, i)
    return best


@functools.cache
def _fastest(zeta):
    """The tuner's fastest PI and the brute-force grid's (P from 0.01 to 0.3, I from 1e-6 to 1e-2)."""
    grid = _grid_fastest(np.geomspace(0.01, 0.3, 45), np.geomspace(1e-6, 1e-2, 45), zeta)
    return zeta, cdpr.tune_controller(PLANT, "PI", damping=zeta, dt=DT), grid


@pytest.fixture(params=[1.0, 0.7], ids=["critically damped", "damping 0.7"])
def fastest(request):
    return _fastest(request.param)


def test_fastest_pi_is_at_least_as_fast_as_a_brute_force_grid(fastest):
    _, fast, (grid_ts, _, _) = fastest
    assert math.isfinite(grid_ts)
    assert fast.settling_time <= grid_ts + DT
    assert fast.target == fast.settling_time and fast.gains.structure == "PI"


def test_fastest_pi_is_a_minimum_of_a_fine_grid_around_it(fastest):
    """No loop on a ±10 % grid around the tuner's gains settles a sample sooner (the search ends at a minimum)."""
    zeta, fast, _ = fastest
    g = fast.gains
    local = _grid_fastest(g.P * np.linspace(0.9, 1.1, 21), g.I * np.linspace(0.9, 1.1, 21), zeta)
    assert local[0] >= fast.settling_time - DT - 1e-9


def test_fastest_pi_against_python_control(fastest):
    """The tuner's gains, closed by python-control alone: same settling time, every pole admissible."""
    zeta, fast, _ = fastest
    c = fast.gains.P + fast.gains.I * DT * control.tf([1, 0], [1, -1], DT)
    loop = control.feedback(c * control.c2d(control.tf([17.18], [1, 1.933, 0]), DT, "zoh"), 1)
    info = control.step_info(loop, T=np.arange(0, 30, DT), SettlingTimeThreshold=0.02)
    assert info["SettlingTime"] == pytest.approx(fast.settling_time, abs=DT + 1e-9)
    assert info["Overshoot"] <= 2.0 + 1e-6  # overshoot inside the band is what beats the no-overshoot bound
    _, damping, _ = control.damp(loop, doprint=False)
    assert damping.min() >= 0.99 * zeta - 1e-9
    if zeta == 1.0:  # critically damped: python-control's poles of the loop are all real, none a complex pair
        assert not np.any(control.poles(loop).imag)


def test_fastest_critically_damped_pi_between_the_known_loops(fastest):
    """Faster than the no-overshoot bound 5.834/(1.933/2) = 6.036 s and Table 4's PI (6.44 s, python-control),
    no slower than the real-pole PI P = 0.0545, I = 0.00055 (5.25 s); the paper's 4 s stays out of reach. The
    referee's independent search found 5.24 s with every pole real, so Table 4's PI is 6.44/5.24 - 1 = 23 % slower
    (not the 27 % of the old ζ >= 0.99 loop, 5.08 s, which has a complex pair)."""
    zeta, fast, _ = fastest
    if zeta == 1.0:
        assert 4.0 * 1.05 < fast.settling_time <= 5.25
        assert fast.settling_time < 5.834 / (1.933 / 2)
        table4 = cdpr.paper_gains()["PI"]
        c = table4.P + table4.I * DT * control.tf([1, 0], [1, -1], DT)
        loop = control.feedback(c * control.c2d(control.tf([17.18], [1, 1.933, 0]), DT, "zoh"), 1)
        slow = control.step_info(loop, T=np.arange(0, 30, DT), SettlingTimeThreshold=0.02)["SettlingTime"]
        assert slow == pytest.approx(6.44, abs=DT)
        assert round(100 * (slow / fast.settling_time - 1)) in (23, 24)
    else:  # an oscillatory pair at ζ >= 0.69 settles a PI in under 4 s
        assert fast.settling_time < 4.0


def test_unreachable_pi_says_the_closest_and_why():
    _, fast, (grid_ts, _, _) = _fastest(1.0)
    with pytest.raises(ValueError, match="settling_time_target") as err:
        cdpr.tune_controller(PLANT, "PI", 4.0, dt=DT)
    message = str(err.value)
    closest = float(re.search(r"fastest such loop settles in ([0-9.]+) s", message).group(1))
    assert closest == pytest.approx(fast.settling_time, abs=0.006)
    assert closest <= grid_ts + DT  # not the 40.1 s the old local search reported
    assert "-1.933" in message and "6.04 s" in message and "pi_settling_bound" in message


@pytest.mark.parametrize("target,zeta", [(5.2, 1.0), (4.0, 0.7)])
def test_tuner_reaches_pi_targets_only_the_global_search_finds(target, zeta):
    """5.2 s lies between the fastest critically damped PI and the no-overshoot bound, 4 s at ζ = 0.7 below it;
    python-control's loop of the tuned gains settles within 5 % with every pole admissible."""
    res = cdpr.tune_controller(PLANT, "PI", target, damping=zeta, dt=DT)
    ts, damping = _grid_pi(res.gains.P, res.gains.I)
    assert abs(ts / target - 1) <= 0.05
    assert damping >= 0.99 * zeta - 1e-9
    if zeta < 1.0:  # the requested ζ is a floor: the referee's independent loop at 4 s has 0.88, above 0.7
        assert damping == pytest.approx(0.88, abs=0.01)


def test_tuner_without_a_target_bad_arguments():
    with pytest.raises(ValueError, match="structure"):
        cdpr.tune_controller(PLANT, "PDD")
    with pytest.raises(ValueError, match="damping"):
        cdpr.tune_controller(PLANT, "PI", damping=1.5)
    with pytest.raises(ValueError, match="dt must"):
        cdpr.tune_controller(PLANT, "PI", dt=0.0)


def test_critically_damped_pi_bound():
    # with C = P + I/s on K/(s^2 + a s) the poles sum to -a; the best no-overshoot real-pole loop is a double pole
    # at -a/2 (third pole cancelled by the zero), whose 2 % settling is x/(a/2), (1 + x) e^{-x} = 0.02, x = 5.834
    a = 1.933
    assert cdpr.control.critically_damped_settling_factor() == pytest.approx(5.8339, abs=1e-4)
    assert cdpr.control.critically_damped_settling_factor() / (a / 2) == pytest.approx(6.036, abs=1e-3)
    assert cdpr.control.pi_settling_bound(a) == pytest.approx(6.036, abs=1e-3)
    # python-control: the P-only loop with that double pole (K P = a²/4) settles in the bound
    double = control.step_info(control.feedback(control.tf([a * a / 4], [1, a, 0]), 1), T=np.arange(0, 20, 1e-3))
    assert double["SettlingTime"] == pytest.approx(6.036, abs=2e-3)
    with pytest.raises(ValueError, match="pole"):
        cdpr.control.pi_settling_bound(0.0)
    # Table 4's PI is 0.4 s slower than that bound; a real-pole PI that overshoots inside the band is faster still
    fast = control.step_info(control.feedback(
        (0.0545 + 0.00055 * 0.01 * control.tf([1, 0], [1, -1], 0.01))
        * control.c2d(control.tf([17.18], [1, a, 0]), 0.01, "zoh"), 1), T=np.arange(0, 60, 0.01))
    assert fast["SettlingTime"] == pytest.approx(5.25, abs=0.011) and fast["Overshoot"] < 2.0


@pytest.mark.parametrize("structure,target", [("PD", 1.5), ("PID", 1.5), ("PI", 8.0)])
def test_tuner_meets_target_critically_damped(structure, target):
    res = cdpr.tune_controller(PLANT, structure, target, dt=0.01)
    assert abs(res.settling_time / target - 1) <= 0.05
    loop = control.feedback(res.controller * control.c2d(PLANT, 0.01, "zoh"), 1)
    assert not np.any(control.poles(loop).imag)  # critically damped: every pole real (python-control)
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


def test_critically_damped_derivative_against_python_control():
    """P + D s on 17.18/(s² + 1.933 s) with D = (2√(K P) - a)/K: python-control's continuous loop has a double
    pole at -√(K P), damping 1. 81.4 × Table 4's P with Table 4's D kept instead gives ζ = (a + K D)/(2√(K P))
    = (1.933 + 17.18 · 0.155)/(2√(17.18 · 24.13)) = 0.113."""
    p = 81.42 * 0.2964
    d = cdpr.control.critically_damped_derivative(p, 17.18, 1.933)
    loop = control.feedback(control.tf([d, p], [1]) * control.tf([17.18], [1, 1.933, 0]), 1)
    wn, zeta, poles = control.damp(loop, doprint=False)
    assert zeta == pytest.approx([1.0, 1.0], abs=1e-6) and wn == pytest.approx([math.sqrt(17.18 * p)] * 2, rel=1e-6)
    kept = control.feedback(control.tf([0.155, p], [1]) * control.tf([17.18], [1, 1.933, 0]), 1)
    assert control.damp(kept, doprint=False)[1].min() == pytest.approx(0.113, abs=1e-3)
    with pytest.raises(ValueError, match="proportional"):
        cdpr.control.critically_damped_derivative(0.01, 17.18, 1.933)
