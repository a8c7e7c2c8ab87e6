"""The sensitivity of the loaded errors (cdpr.motion.sensitivity) and the transmission study (cdpr.motion.backdriving)
and the hypotheses' threshold (cdpr.motion.holding) against a quasi-static hand model of the PD's sag, solved
with scipy."""

import numpy as np
import pytest

import cdpr
from cdpr.motion import backdriving, holding, sensitivity
from references import quasi_static_end_percent, study_rows

ROBOT = cdpr.table1_robot()


def test_move_through_places_the_midpoint():
    m = sensitivity._move_through((0.5, 0.2), "up-left")
    assert m.start == pytest.approx((0.55, 0.15)) and m.end == pytest.approx((0.45, 0.25))
    with pytest.raises(ValueError, match="direction must be one of"):
        sensitivity._move_through((0.5, 0.2), "sideways")


def test_placement_end_errors_match_the_quasi_static_sag():
    sens = sensitivity._placement_sensitivity(ROBOT, nx=2, ny=1, directions=("up", "left", "down-left"))
    xs, ys = sens.x, sens.y
    assert xs == pytest.approx([0.289, 0.989]) and ys == pytest.approx([0.17])
    for k, d in enumerate(sens.moves):
        for j, x in enumerate(xs):
            hand = quasi_static_end_percent(sensitivity._move_through((x, ys[0]), d))
            assert sens.end[k, 0, j] == pytest.approx(hand, abs=0.2)


def test_parameter_sweep_scales_the_sag_as_p():
    """Doubling P halves the steady error: the quasi-static end error at P and 2 P, by hand."""
    sens = sensitivity._parameter_sensitivity("P", [1.0, 2.0], ROBOT, directions=("up",))
    up = sensitivity._move_through(ROBOT.desired_centre(0.9, 0.3), "up")
    for k, f in enumerate((1.0, 2.0)):
        assert sens.end[0, k] == pytest.approx(quasi_static_end_percent(up, p=f * 0.2964), abs=0.2)
    with pytest.raises(ValueError, match="parameter must be one of"):
        sensitivity._parameter_sensitivity("gain", [1.0])
    with pytest.raises(ValueError, match="values must be finite numbers > 0"):
        sensitivity._parameter_sensitivity("mass", [0.0])


def test_horizontal_above_vertical_by_hand():
    dirs = ("right", "left", "up", "down")
    dev = np.array([[5.0, 5.0], [4.0, 5.0], [1.0, 6.0], [2.0, 1.0]])
    end = np.array([[3.0, 3.0], [3.0, 3.0], [1.0, 1.0], [2.0, 1.0]])
    sens = cdpr.motion.MoveStudy(dirs, dev, end)
    assert sens.horizontal_above_vertical.tolist() == [True, False]  # case 2: "up" strays 6 % > "left"'s 5 %
    assert sens.worst.tolist() == [5.0, 6.0]


def test_horizontal_above_leaves_out_moves_that_could_not_start():
    """One convention for every measure, by hand: a blank (NaN) move is left out of its group; a case whose
    vertical moves are all blank counts as not above."""
    dirs = ("right", "left", "up", "down")
    nan = np.nan
    dev = np.array([[5.0, 5.0, 5.0], [4.0, 5.0, 5.0], [1.0, 6.0, nan], [nan, 1.0, nan]])
    end = np.array([[3.0, 1.0, 3.0], [3.0, 1.0, 3.0], [1.0, 2.0, nan], [2.0, 1.0, nan]])
    sens = cdpr.motion.MoveStudy(dirs, dev, end)
    # case 1: down blank, up's 1 % below both horizontals on both; case 2: up strays 6 % > 5 %, ends 2 % > 1 %
    assert sens.horizontal_above("deviation").tolist() == [True, False, False]
    assert sens.horizontal_above("end").tolist() == [True, False, False]
    assert sens.horizontal_above("both").tolist() == [True, False, False]
    assert sens.horizontal_above_vertical.tolist() == [True, False, False]
    with pytest.raises(ValueError, match="measure must be one of"):
        sens.horizontal_above("speed")


def test_transmission_study_lossless_and_spur_ends_match_the_quasi_static_sag():
    gears = {"lossless": cdpr.control.Transmission(), "spur": cdpr.control.Transmission(0.4, 0.4)}
    lossless, spur = study_rows(backdriving.transmission_study(ROBOT, gears))
    moves = backdriving._reversed_moves(ROBOT)
    assert set(lossless.errors) == {"horizontal", "diagonal", "vertical", "horizontal back", "diagonal back",
                                    "vertical back"}
    for name, move in moves.items():
        assert lossless.errors[name].end == pytest.approx(quasi_static_end_percent(move), abs=0.2)
    # one drum lifts, one lowers; both stop in their regime's balance
    assert spur.errors["horizontal"].end == pytest.approx(quasi_static_end_percent(moves["horizontal"], 0.16), abs=1.0)
    # arrived lifting (the default history), the poorly back-driven gear errs more lowering; tests/test_start_history.py
    # has the other history
    assert spur.errors["vertical back"].end > lossless.errors["vertical back"].end


def test_threshold_finds_a_hand_root():
    """worst(v) = 10 v falls to 3 % at v = 0.3, scanning down from 1."""
    needed, best = holding._threshold(lambda v: 10 * v, np.array([1.0, 0.5, 0.1]))
    assert needed == pytest.approx(0.3, rel=1e-3) and best == pytest.approx(1.0)
    assert holding._threshold(lambda v: 10 + v, np.array([1.0, 0.0])) == (None, 10.0)
