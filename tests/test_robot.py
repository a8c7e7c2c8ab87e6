"""Tests of ``cdpr.model.robot``: the robot: a suspended planar CDPR's frame, effector and drums (paper §2.1, Fig. 1;
Table 1's instance)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import cdpr
from references import SETTINGS

FIELDS = ("frame_width", "frame_height", "effector_width", "effector_height", "pulley_radius")


VALID = dict(zip(FIELDS, (1.278, 0.426, 0.12, 0.04, 0.05), strict=True))


def test_table1_robot_dimensions():
    robot = cdpr.table1_robot()
    assert robot.frame_width == pytest.approx(1.42 * 0.9)
    assert robot.frame_height == pytest.approx(1.42 * 0.3)
    assert (robot.effector_width, robot.effector_height, robot.pulley_radius) == (0.12, 0.04, 0.05)
    # chapter 2.1 builds the same robot from Table 1 with Robot.from_workspace (Table 1's values typed here)
    assert cdpr.Robot.from_workspace(0.9, 0.3, 0.12, 0.04, 1.42, 0.05) == robot


@pytest.mark.parametrize("name", FIELDS)
def test_robot_rejects_a_zero_dimension(name):
    with pytest.raises(ValueError, match=rf"{name} must be a finite number > 0 \(m\)"):
        cdpr.Robot(**{**VALID, name: 0.0})


@pytest.mark.parametrize("name", FIELDS)
def test_robot_rejects_a_negative_dimension(name):
    with pytest.raises(ValueError, match=rf"{name} must be a finite number > 0 \(m\)"):
        cdpr.Robot(**{**VALID, name: -0.1})


@pytest.mark.parametrize("name", FIELDS)
def test_robot_rejects_a_nan_dimension(name):
    with pytest.raises(ValueError, match=rf"{name} must be a finite number > 0 \(m\)"):
        cdpr.Robot(**{**VALID, name: math.nan})


@pytest.mark.parametrize("name", FIELDS)
def test_robot_rejects_an_infinite_dimension(name):
    with pytest.raises(ValueError, match=rf"{name} must be a finite number > 0 \(m\)"):
        cdpr.Robot(**{**VALID, name: math.inf})


@pytest.mark.parametrize("name", FIELDS)
def test_robot_rejects_a_non_number_dimension(name):
    with pytest.raises(TypeError, match=rf"{name} must be a real number"):
        cdpr.Robot(**{**VALID, name: "1.0"})


def test_robot_rejects_an_effector_as_wide_as_the_frame():
    with pytest.raises(ValueError, match=r"effector_width must be in \(0, frame_width\)"):
        cdpr.Robot(**{**VALID, "effector_width": VALID["frame_width"]})


def test_robot_rejects_an_effector_as_tall_as_the_frame():
    with pytest.raises(ValueError, match=r"effector_height must be in \(0, frame_height\)"):
        cdpr.Robot(**{**VALID, "effector_height": VALID["frame_height"]})


@pytest.mark.parametrize("k", [1.0, 0.5, -2.0, math.nan, math.inf], ids=["one", "below-one", "negative", "nan", "inf"])
def test_from_workspace_rejects_a_dimension_factor_not_above_one(k):
    with pytest.raises(ValueError, match=r"dimension_factor must be a finite number > 1"):
        cdpr.Robot.from_workspace(0.9, 0.3, 0.12, 0.04, k, 0.05)


@pytest.mark.parametrize("name,index", [("length", 0), ("height", 1)])
@pytest.mark.parametrize("bad", [0.0, -0.3, math.nan, math.inf], ids=["zero", "negative", "nan", "inf"])
def test_from_workspace_rejects_a_bad_workspace_size(name, index, bad):
    args = [0.9, 0.3, 0.12, 0.04, 1.42, 0.05]
    args[index] = bad
    with pytest.raises(ValueError, match=rf"{name} must be a finite number > 0 \(m\)"):
        cdpr.Robot.from_workspace(*args)


def test_from_workspace_rejects_an_effector_wider_than_the_frame_it_builds():
    with pytest.raises(ValueError, match=r"effector_width must be in \(0, frame_width\)"):
        cdpr.Robot.from_workspace(0.1, 0.3, 0.2, 0.04, 1.42, 0.05)


def test_from_workspace_rejects_a_dimension_factor_too_small_for_the_workspace():
    # 1 < k <= 1 + h/height = 1.1333: the desired workspace's top corners would reach the pulley line.
    with pytest.raises(ValueError, match=r"dimension_factor must be > 1\.13333 for this effector and workspace"):
        cdpr.Robot.from_workspace(0.9, 0.3, 0.12, 0.04, 1.12, 0.05)


def test_from_workspace_places_the_desired_workspace_centred_with_the_effector_on_the_floor():
    robot = cdpr.Robot.from_workspace(0.9, 0.3, 0.12, 0.04, 1.42, 0.05)
    x0, x1, y0, y1 = robot.desired_workspace(0.9, 0.3)
    assert (x0 + x1) / 2 == pytest.approx(robot.frame_width / 2) and x1 - x0 == pytest.approx(0.9)
    assert (y0, y1) == pytest.approx((0.02, 0.32))  # effector's bottom edge on the floor y = 0
    xs, ys = robot.desired_to_frame(0.45, 0.3, 0.9, 0.3)
    assert float(xs) == pytest.approx(robot.frame_width / 2) and float(ys) == pytest.approx(0.32)


def test_floor_line_placement_puts_the_lowest_centres_at_y_zero():
    robot = cdpr.Robot.from_workspace(0.9, 0.3, 0.12, 0.04, 1.42, 0.05)
    assert robot.desired_workspace(0.9, 0.3, "floor-line") == pytest.approx((0.189, 1.089, 0.0, 0.3))
    xs, ys = robot.desired_to_frame(0.45, 0.1, 0.9, 0.3, "floor-line")
    assert (float(xs), float(ys)) == pytest.approx((0.639, 0.1))
    with pytest.raises(ValueError, match="placement must be one of"):
        robot.desired_workspace(0.9, 0.3, "below")


@SETTINGS
@given(st.floats(0.05, 5.0), st.floats(0.05, 5.0), st.floats(0.01, 0.9), st.floats(0.01, 0.9),
       st.floats(1e-6, 2.0))
def test_desired_workspace_lies_inside_the_frame_and_below_the_pulleys(length, height, fw, fh, excess):
    """For every k above min_dimension_factor the whole effector stays in the frame and below the pulleys."""
    w, h = fw * length, fh * height
    k = cdpr.Robot.min_dimension_factor(length, height, w, h) * (1 + excess)
    robot = cdpr.Robot.from_workspace(length, height, w, h, k, 0.05)
    x0, x1, y0, y1 = robot.desired_workspace(length, height)
    bx0, bx1, by0, by1 = robot.centre_bounds
    assert y0 == by0 and bx0 < x0 and x1 < bx1 and y1 < by1
    a, b, d = robot.cable_geometry(np.array([x0, x1]), y1)
    assert (a > 0).all() and (b > 0).all() and d > 0


def test_contains_is_strict_on_the_four_edges_and_broadcasts():
    robot = cdpr.Robot(1.4, 1.0, 0.2, 0.2, 0.05)  # centres in (0.1, 1.3) × (0.1, 0.9)
    assert robot.contains(0.7, 0.5) is True
    for x, y in ((0.1, 0.5), (1.3, 0.5), (0.7, 0.1), (0.7, 0.9), (math.nan, 0.5)):
        assert robot.contains(x, y) is False
    got = robot.contains(np.array([0.05, 0.7, 1.35])[:, None], np.array([0.05, 0.5]))
    assert got.shape == (3, 2) and got.tolist() == [[False, False], [False, True], [False, False]]


def test_centre_area_by_hand():
    """W = 1.4, H = 1.0, w = h = 0.2: centres in (0.1, 1.3) × (0.1, 0.9), 1.2 × 0.8 = 0.96 m²."""
    assert cdpr.Robot(1.4, 1.0, 0.2, 0.2, 0.05).centre_area == pytest.approx(0.96, rel=1e-12)
