"""Tests of ``cdpr.control.tuning``: A tuner for the paper's controller structures: critically damped loops of a given
settling time (§3.3.2)."""

import math

import control
import numpy as np
import pytest

import cdpr
from references import PLANT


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


def test_tuner_refuses_unreachable_pi():
    with pytest.raises(ValueError, match="settling_time_target"):
        cdpr.tune_controller(PLANT, "PI", 4.0, dt=0.01)


def test_tuner_bad_structure_and_target():
    with pytest.raises(ValueError, match="structure"):
        cdpr.tune_controller(PLANT, "PIDD", 1.5, dt=0.01)
    with pytest.raises(ValueError, match="settling_time_target"):
        cdpr.tune_controller(PLANT, "PD", 0.01, dt=0.01)
