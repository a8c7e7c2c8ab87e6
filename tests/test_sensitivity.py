"""The sensitivity of the loaded errors (cdpr.motion.sensitivity) and the transmission study and hypotheses
(cdpr.motion.sag) against a quasi-static hand model of the PD's sag, solved with scipy."""

import numpy as np
import pytest
from scipy.optimize import fsolve

import cdpr
from cdpr.motion import sag, sensitivity

ROBOT = cdpr.table1_robot()


def quasi_static_end_percent(move, backdrive_factor=1.0, mass=1.0, p=0.2964, stall=1.42):
    """End error (% of length) of a PD at rest whose drum errors balance the load's change, hand model.

    At rest each PD's error is its load over P (degrees, load in PWM % = 100 τ / τ_stall); the drives start
    holding the start's load and the encoders are zeroed there, so a drum ends ``100 (λ τ_end - τ_start) /
    (τ_stall P)`` degrees past its reference, λ = 1 for a drum that winds in (the motor lifts) and the gear's
    back-driving factor for one that pays out. fsolve finds the pose whose cable lengths match.
    """
    l_start = np.array(cdpr.inverse_kinematics(ROBOT, *move.start))
    l_end = np.array(cdpr.inverse_kinematics(ROBOT, *move.end))
    tau_start = np.array(cdpr.drum_load_torques(ROBOT, *move.start, mass))
    edge = np.where(l_end > l_start, backdrive_factor, 1.0)

    def residual(pose):
        tau = np.array(cdpr.drum_load_torques(ROBOT, *pose, mass))
        extra = np.radians(100 * (edge * tau - tau_start) / (stall * p))
        return np.array(cdpr.inverse_kinematics(ROBOT, *pose)) - l_end - ROBOT.pulley_radius * extra

    pose = fsolve(residual, np.array(move.end), xtol=1e-12)
    return 100 * np.hypot(*(pose - np.array(move.end))) / move.length


def test_move_through_places_the_midpoint():
    m = sensitivity.move_through((0.5, 0.2), "up-left")
    assert m.start == pytest.approx((0.55, 0.15)) and m.end == pytest.approx((0.45, 0.25))
    with pytest.raises(ValueError, match="direction must be one of"):
        sensitivity.move_through((0.5, 0.2), "sideways")


def test_placement_end_errors_match_the_quasi_static_sag():
    xs, ys, sens = sensitivity.placement_sensitivity(ROBOT, nx=2, ny=1, directions=("up", "left", "down-left"))
    assert xs == pytest.approx([0.289, 0.989]) and ys == pytest.approx([0.17])
    for k, d in enumerate(sens.directions):
        for j, x in enumerate(xs):
            hand = quasi_static_end_percent(sensitivity.move_through((x, ys[0]), d))
            assert sens.end[k, 0, j] == pytest.approx(hand, abs=0.2)


def test_parameter_sweep_scales_the_sag_as_p():
    """Doubling P halves the steady error: the quasi-static end error at P and 2 P, by hand."""
    sens = sensitivity.parameter_sensitivity("P", [1.0, 2.0], ROBOT, directions=("up",))
    up = sensitivity.move_through(cdpr.workspace_centre(ROBOT), "up")
    for k, f in enumerate((1.0, 2.0)):
        assert sens.end[0, k] == pytest.approx(quasi_static_end_percent(up, p=f * 0.2964), abs=0.2)
    with pytest.raises(ValueError, match="parameter must be one of"):
        sensitivity.parameter_sensitivity("gain", [1.0])
    with pytest.raises(ValueError, match="values must be finite numbers > 0"):
        sensitivity.parameter_sensitivity("mass", [0.0])


def test_horizontal_above_vertical_by_hand():
    dirs = ("right", "left", "up", "down")
    dev = np.array([[5.0, 5.0], [4.0, 5.0], [1.0, 6.0], [2.0, 1.0]])
    end = np.array([[3.0, 3.0], [3.0, 3.0], [1.0, 1.0], [2.0, 1.0]])
    sens = sensitivity.Sensitivity(dirs, dev, end)
    assert sens.horizontal_above_vertical.tolist() == [True, False]  # case 2: "up" strays 6 % > "left"'s 5 %
    assert sens.worst.tolist() == [5.0, 6.0]


def test_transmission_study_lossless_and_spur_ends_match_the_quasi_static_sag():
    gears = {"lossless": cdpr.Transmission(), "spur": cdpr.Transmission(0.4, 0.4)}
    lossless, spur = sag.transmission_study(ROBOT, gears)
    moves = sag.reversed_moves(ROBOT)
    assert set(lossless.errors) == {"horizontal", "diagonal", "vertical", "horizontal back", "diagonal back",
                                    "vertical back"}
    for name, move in moves.items():
        assert lossless.errors[name].end == pytest.approx(quasi_static_end_percent(move), abs=0.2)
    # one drum lifts, one lowers; both stop in their regime's balance
    assert spur.errors["horizontal"].end == pytest.approx(quasi_static_end_percent(moves["horizontal"], 0.16), abs=1.0)
    # the poorly back-driven gear does not help: lowering errs more
    assert spur.errors["vertical back"].end > lossless.errors["vertical back"].end


def test_threshold_finds_a_hand_root():
    """worst(v) = 10 v falls to 3 % at v = 0.3, scanning down from 1."""
    needed, best = sag._threshold(lambda v: 10 * v, np.array([1.0, 0.5, 0.1]))
    assert needed == pytest.approx(0.3, rel=1e-3) and best == pytest.approx(1.0)
    assert sag._threshold(lambda v: 10 + v, np.array([1.0, 0.0])) == (None, 10.0)
