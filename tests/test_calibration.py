"""Tests of ``cdpr.video.calibration``: the homography against OpenCV and hand-solved cases, the lens against
OpenCV's projection, the plane calibration and its refusals, its residuals against OpenCV's least-squares homography."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from cdpr.video import Lens, calibrate, frame_corners
from cdpr.video.calibration import _homography


def _apply(h, pts):
    p = np.c_[pts, np.ones(len(pts))] @ h.T
    return p[:, :2] / p[:, 2:]


def test_homography_hand_solved_scale_and_shift():
    # pixels (0, 0)..(100, 50) onto (1, 2)..(3, 3): x = 1 + u/50, y = 2 + v/50 by hand
    h = _homography([[0, 0], [100, 0], [100, 50], [0, 50]], [[1, 2], [3, 2], [3, 3], [1, 3]])
    assert h == pytest.approx(np.array([[0.02, 0, 1], [0, 0.02, 2], [0, 0, 1]]), abs=1e-12)


def test_homography_hand_solved_projective():
    # the unit square onto (0, 0), (1, 0), (2, 2), (0, 1). By symmetry x = a u / (g u + g v + 1), y = a v / (...);
    # (1, 0) → (1, 0) gives a = g + 1, (1, 1) → (2, 2) gives a = 2 (2 g + 1): g = -1/3, a = 2/3.
    h = _homography([[0, 0], [1, 0], [1, 1], [0, 1]], [[0, 0], [1, 0], [2, 2], [0, 1]])
    assert h == pytest.approx(np.array([[2 / 3, 0, 0], [0, 2 / 3, 0], [-1 / 3, -1 / 3, 1]]), abs=1e-12)
    assert _apply(h, np.array([[0.5, 0.5]]))[0] == pytest.approx([0.5, 0.5])  # (1/3) / (2/3)


@pytest.mark.parametrize("n", [4, 9])
def test_homography_matches_opencv_find_homography(n):
    rng = np.random.default_rng(n)
    pixels = rng.uniform([100, 80], [1800, 1000], (n, 2))
    true = np.array([[8e-4, 1e-5, -0.05], [-2e-5, -7e-4, 0.8], [1e-5, 2e-5, 1.0]])
    points = _apply(true, pixels)
    ours = _homography(pixels, points)
    ref, _ = cv2.findHomography(pixels, points, 0)
    grid = np.stack(np.meshgrid(np.linspace(0, 1919, 7), np.linspace(0, 1079, 5)), axis=-1).reshape(-1, 2)
    assert _apply(ours, grid) == pytest.approx(_apply(ref, grid), abs=1e-6)  # OpenCV's own precision, µm
    assert ours == pytest.approx(true, rel=1e-9, abs=1e-14)


def test_homography_least_squares_matches_opencv_with_noise():
    rng = np.random.default_rng(3)
    pixels = rng.uniform(0, 1000, (12, 2))
    points = pixels * 1e-3 + rng.normal(0, 1e-5, (12, 2))
    ref, _ = cv2.findHomography(pixels, points, 0)
    assert _apply(_homography(pixels, points), pixels) == pytest.approx(_apply(ref, pixels), abs=2e-6)


def test_lens_distortion_matches_opencv_project_points():
    lens = Lens(1500.0, (960.0, 540.0), -0.04)
    rng = np.random.default_rng(0)
    obj = np.c_[rng.uniform(-0.5, 0.5, (20, 2)), np.ones(20)]  # points at depth 1
    ref, _ = cv2.projectPoints(obj, np.zeros(3), np.zeros(3), lens.matrix, lens.coefficients)
    ideal = 1500.0 * obj[:, :2] + [960.0, 540.0]
    assert np.stack(lens.distort(*ideal.T), axis=-1) == pytest.approx(ref[:, 0], abs=1e-9)
    assert np.stack(lens.undistort(*ref[:, 0].T), axis=-1) == pytest.approx(ideal, abs=1e-6)


@pytest.mark.parametrize("pixels", [
    [[0, 0], [10, 10], [20, 20], [30, 5]],  # three on the diagonal
    [[0, 0], [10, 0], [20, 0], [30, 0]],  # all on one line
])
def test_collinear_points_are_refused(robot, pixels):
    with pytest.raises(ValueError, match="pixels are collinear"):
        calibrate(pixels, frame_corners(robot), (640, 480))


def test_out_of_image_points_are_refused(robot):
    with pytest.raises(ValueError, match=r"pixels must lie inside the 640 × 480 px image.*\(700.0, 10.0\)"):
        calibrate([[0, 0], [700, 10], [600, 400], [5, 400]], frame_corners(robot), (640, 480))


def test_too_few_points_are_refused():
    with pytest.raises(ValueError, match=r"pixels must be at least 4 points.*\(3, 2\)"):
        _homography([[0, 0], [1, 0], [1, 1]], [[0, 0], [1, 0], [1, 1]])


def test_calibration_maps_the_corners_and_back(robot):
    pixels = np.array([[100.0, 400], [540, 420], [560, 80], [80, 60]])
    cal = calibrate(pixels, frame_corners(robot), (640, 480))
    assert np.stack(cal.to_frame(*pixels.T), axis=-1) == pytest.approx(frame_corners(robot), abs=1e-12)
    assert np.stack(cal.to_pixels(*frame_corners(robot).T), axis=-1) == pytest.approx(pixels, abs=1e-9)


def test_calibration_keeps_its_points_and_four_points_fit_exactly(robot):
    pixels = np.array([[100.0, 400], [540, 420], [560, 80], [80, 60]])
    cal = calibrate(pixels, frame_corners(robot), (640, 480))
    assert cal.pixels.tolist() == pixels.tolist() and cal.points.tolist() == frame_corners(robot).tolist()
    assert cal.residuals_px == pytest.approx(np.zeros(4), abs=1e-9)
    assert cal.residuals_m == pytest.approx(np.zeros(4), abs=1e-12)


def test_residuals_of_five_points_match_opencv_least_squares():
    # four corners of a 1 m × 0.5 m rectangle seen as 400 × 200 px (0.0025 m/px) and its centre, whose frame
    # point is given 5 mm off to the right: least squares spreads that error over all five points
    pixels = np.array([[100.0, 300], [500, 300], [500, 100], [100, 100], [300, 200]])
    points = np.array([[0.0, 0], [1, 0], [1, 0.5], [0, 0.5], [0.505, 0.25]])
    cal = calibrate(pixels, points, (640, 480))
    ref, _ = cv2.findHomography(pixels, points, 0)  # OpenCV's least-squares homography, the reference
    mapped = _apply(ref, pixels)
    assert cal.residuals_m == pytest.approx(np.hypot(*(mapped - points).T), abs=2e-5)
    back = _apply(np.linalg.inv(ref), points)
    assert cal.residuals_px == pytest.approx(np.hypot(*(back - pixels).T), abs=1e-2)
    # by hand: the 5 mm misfit is shared, the centre keeping most of it (between 1/5 and all of it), in px at
    # 0.0025 m/px
    assert 0.001 < cal.residuals_m[4] < 0.005 and cal.residuals_px[4] == pytest.approx(cal.residuals_m[4] / 0.0025,
                                                                                      rel=0.05)


def test_residuals_need_the_points():
    from cdpr.video import PlaneCalibration

    with pytest.raises(ValueError, match="keeps no points"):
        _ = PlaneCalibration(np.eye(3), (640, 480)).residuals_px
