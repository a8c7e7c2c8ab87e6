"""Tests of ``cdpr.motion.moves``: the paper's three test moves, where we place them, and the deviation from a straight
path (paper §4)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import cdpr


def test_paper_moves_have_the_papers_lengths_and_stay_feasible(robot, moves):
    assert set(moves) == {"horizontal", "diagonal", "vertical"}
    for name, move in moves.items():
        geom = cdpr.PAPER.value(f"trajectories.{name}")
        assert move.end[0] - move.start[0] == pytest.approx(geom["dx"])
        assert move.end[1] - move.start[1] == pytest.approx(geom["dy"])
    x_lo, x_hi, y_lo, y_hi = robot.desired_workspace(0.9, 0.3)
    centre = robot.desired_centre(0.9, 0.3)
    assert centre == pytest.approx((0.5 * robot.frame_width, 0.5 * (y_lo + y_hi)))
    for move in moves.values():
        for x, y in (move.start, move.end):
            assert x_lo <= x <= x_hi and y_lo <= y <= y_hi
        np.testing.assert_allclose(0.5 * (np.add(move.start, move.end)), centre, atol=1e-12)


def test_describe_move(moves):
    assert moves["horizontal"].title == "Horizontal move of 200 mm"
    assert moves["diagonal"].title == "Diagonal move of 100 mm + 100 mm"
    assert cdpr.motion.Move("still", (0.5, 0.1), (0.5, 0.1)).title == "Still move of 0 mm"


def test_paper_moves_refuse_an_infeasible_robot():
    narrow = cdpr.Robot(0.35, 0.6, 0.12, 0.04, 0.05)  # the horizontal move ends 15 mm from a pulley
    with pytest.raises(ValueError, match="horizontal move leaves the feasible workspace"):
        cdpr.paper_moves(narrow)


def test_path_distance_of_known_points():
    d = cdpr.motion.path_distance([0.5, 0.5, -1.0, 3.0], [1.0, 0.0, 0.0, 4.0], (0.0, 0.0), (1.0, 0.0))
    np.testing.assert_allclose(d, [1.0, 0.0, 1.0, math.hypot(2.0, 4.0)])
