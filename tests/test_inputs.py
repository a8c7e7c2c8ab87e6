"""Tests of ``cdpr.sizing.inputs``: the inputs of the paper's sizing program (Table 1) and their validation:
:class:`SizingInput`."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

import cdpr
from references import CORRECTED, DEFAULT, W, h


def test_reading_is_validated_and_one_argument_away():
    assert cdpr.sizing.SIZING_READINGS == ("paper", "corrected")
    assert replace(DEFAULT, reading="corrected") == cdpr.SizingInput(reading="corrected")
    with pytest.raises(ValueError, match=r"reading must be one of 'paper', 'corrected', got 'ours'"):
        cdpr.SizingInput(reading="ours")
    assert DEFAULT.robot() == CORRECTED.robot()  # the frame is the same under both


def test_defaults_are_table1():
    for name in ("workspace_length", "workspace_height", "effector_width", "effector_height", "payload",
                 "dimension_factor", "min_tension_factor", "pulley_radius", "x_initial", "x_final",
                 "y_initial", "y_final", "move_time"):
        assert getattr(DEFAULT, name) == cdpr.PAPER.value(f"sizing_input.{name}")


@pytest.mark.parametrize("inp,y0", [(DEFAULT, 0.0), (CORRECTED, h / 2)], ids=["paper", "corrected"])
def test_desired_workspace_placement(inp, y0):
    rob = inp.robot()
    x0, x1, lo, hi = inp.bounds(rob)
    assert (x0, x1, lo, hi) == pytest.approx((0.189, 1.089, y0, y0 + 0.3))
    p0, p1 = inp.move(rob)
    np.testing.assert_allclose(p0, [W / 2, y0 + 0.3])
    np.testing.assert_allclose(p1, [W / 2, y0 + 0.1])
    # Under the paper's reading the move's lowest effector keeps its bottom edge 0.08 m above y = 0.
    assert p1[1] - h / 2 == pytest.approx(0.08 + y0)


BAD = [
    ("workspace_length", 0.0), ("workspace_height", -0.3), ("effector_width", math.nan),
    ("effector_height", 0.0), ("payload", 0.0), ("dimension_factor", 1.0), ("min_tension_factor", -0.1),
    ("pulley_radius", math.inf), ("x_initial", 0.95), ("x_final", -0.01), ("y_initial", 0.31),
    ("y_final", -0.1), ("move_time", 0.0),
]


@pytest.mark.parametrize("name,value", BAD, ids=[b[0] for b in BAD])
def test_invalid_input_names_the_parameter(name, value):
    with pytest.raises(ValueError, match=name):
        replace(DEFAULT, **{name: value})


def test_non_number_and_bool_rejected():
    with pytest.raises(TypeError, match="payload"):
        cdpr.SizingInput(payload="1")
    with pytest.raises(TypeError, match="payload"):
        cdpr.SizingInput(payload=True)


def test_dimension_factor_too_small_for_the_effector():
    with pytest.raises(ValueError, match=r"dimension_factor must be > 1\.13"):
        replace(DEFAULT, dimension_factor=1.1)


def test_move_clearance_of_table1_under_both_readings():
    """Table 1's drop ends at Y = 0.1 m; the 0.04 m effector's bottom edge is 0.02 m below its centre.
    Paper reading: lowest centres at y = 0, so 0.1 - 0.02 = 0.08 m; corrected: at y = h/2, so 0.1 m."""
    assert cdpr.SizingInput().move_clearance() == pytest.approx(0.08, rel=1e-12)
    assert cdpr.SizingInput(reading="corrected").move_clearance() == pytest.approx(0.10, rel=1e-12)


def test_move_speed_is_table1s_20_cm_per_s():
    # Table 1's drop: (0.45, 0.3) → (0.45, 0.1) in 1 s; a 3-4-5 diagonal of 0.24 × 0.18 m is 0.3 m long
    assert DEFAULT.move_speed == pytest.approx(0.2)
    diagonal = replace(DEFAULT, x_initial=0.0, x_final=0.24, y_initial=0.0, y_final=0.18, move_time=2.0)
    assert diagonal.move_speed == pytest.approx(0.15)


def test_table1_move_is_the_centreline_in_the_robot_frame():
    robot = cdpr.table1_robot()
    x, y, vx, vy = cdpr.table1_move(robot, np.array([0.0, 0.5, 1.0]), "inside")
    np.testing.assert_allclose(x, robot.frame_width / 2)
    np.testing.assert_allclose(y, np.array([0.3, 0.2, 0.1]) + robot.effector_height / 2)
    np.testing.assert_allclose(vy, -0.2)
    np.testing.assert_allclose(vx, 0.0)


def test_table1_move_floor_line_is_the_paper_readings_move_h_over_2_lower():
    """Table 1's Y read on the floor line (y = 0 at the workspace's bottom): 0.3 → 0.1 m, the ends of
    SizingInput().move() under the default "paper" reading; "inside" lies h/2 higher."""
    inp, robot = cdpr.SizingInput(), cdpr.table1_robot()
    assert inp.robot() == robot
    x, y, _, _ = cdpr.table1_move(robot, np.array([0.0, 1.0]), "floor-line")
    np.testing.assert_allclose(y, [0.3, 0.1], atol=1e-12)
    np.testing.assert_allclose(np.array(inp.move(robot)).T, [x, y], atol=1e-12)
    inside = np.array(inp.move(robot, "inside"))
    np.testing.assert_allclose(inside[:, 1] - y, robot.effector_height / 2, atol=1e-12)
