"""Tests of ``cdpr.video.accuracy``: the paper's loaded moves measured from their synthetic videos, against the
truth they were rendered from; the error study; the deviation's uncertainty from the calibration points (Monte Carlo)
against the linearised propagation computed here.

Scaling: the paper's three loaded moves are rendered at the full 1920 × 1080 with the camera's own 1/120 s
exposure, but at 8 frames per second instead of 60 and only the first 2.5 s (the move and the start of the
settling): the same pixels, blur and noise per frame, a seventh of the frames. The full 60 fps run is
benchmarks/bench_video.py.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from cdpr.video import Camera, error_study, measure_move
from references import VIDEO_RMS_MAX, VIDEO_WORST_MAX


@pytest.mark.parametrize("name", ["horizontal", "diagonal", "vertical"])
def test_tracked_paper_moves_within_half_a_millimetre(tmp_path, robot, simulated_moves, name):
    m = measure_move(tmp_path / f"{name}.mp4", robot, simulated_moves[name], Camera(fps=8), duration=2.5, seed=1)
    assert m.video.t.size == 21 and m.tracked.n_lost == 0
    # the truth is the simulation's true pose (not the encoders' path): the start point, within its motion over
    # the first exposure
    assert (m.video.x[0], m.video.y[0]) == pytest.approx(simulated_moves[name].start, abs=1e-6)
    err = np.hypot(m.tracked.x - m.video.x, m.tracked.y - m.video.y)
    assert np.sqrt(np.mean(err ** 2)) <= VIDEO_RMS_MAX and err.max() <= VIDEO_WORST_MAX, err
    assert m.error.rms == pytest.approx(np.sqrt(np.mean(err ** 2)))


def test_error_study_grows_as_the_resolution_drops(robot, simulated_moves):
    study = error_study("height", [270, 1080], robot, simulated_moves["horizontal"], Camera(fps=5), duration=1.5)
    assert study.unit == "px" and study.values.tolist() == [270, 1080]
    assert study.pixel[0] == pytest.approx(4 * study.pixel[1], rel=0.01)  # a pixel 4 × wider at a 4 × lower height
    assert study.rms[0] > study.rms[1]
    with pytest.raises(ValueError, match="parameter must be one of"):
        error_study("zoom", [1], robot, simulated_moves["horizontal"])


def _bulged_path(robot, cal, n=41):
    """A synthetic tracked path: from (0.3, 0.15) to (0.95, 0.25) m with a sine bulge of 10 mm, imaged through
    ``cal`` (its pixels are where ``cal`` puts those points)."""
    from cdpr.video import TrackedPath

    s = np.linspace(0.0, 1.0, n)
    x = 0.3 + 0.65 * s - 0.01 * np.sin(np.pi * s) * 0.1 / np.hypot(0.65, 0.1)
    y = 0.15 + 0.1 * s + 0.01 * np.sin(np.pi * s) * 0.65 / np.hypot(0.65, 0.1)
    u, v = cal.to_pixels(x, y)
    return TrackedPath(s, x, y, u, v, ("ok",) * n, ("",) * n, 10.0, "synthetic")


def test_deviation_uncertainty_matches_the_linearised_propagation(robot):
    from cdpr.video import calibrate, deviation_uncertainty, frame_corners

    pixels = np.array([[93.9, 408.4], [837.1, 377.1], [851.1, 137.0], [76.4, 148.9]])  # a 960 × 540 view
    cal = calibrate(pixels, frame_corners(robot), (960, 540))
    tracked = _bulged_path(robot, cal)
    result = deviation_uncertainty(tracked, cal, 1.0, samples=400, seed=2)
    assert result.max_deviation == pytest.approx(tracked.max_deviation, rel=1e-9)
    assert result.max_deviation == pytest.approx(0.01, rel=1e-3)  # the bulge, by construction

    # the reference: the gradient of the largest deviation with respect to the 8 pixel coordinates by central
    # differences, and a uniform error on [-1, 1] px (variance 1/3) on each
    def max_dev(p):
        c = calibrate(p, frame_corners(robot), (960, 540))
        x, y = c.to_frame(tracked.u, tracked.v)
        return dataclasses.replace(tracked, x=x, y=y).max_deviation

    grad = np.zeros(8)
    for k in range(8):
        step = np.zeros(8)
        step[k] = 1e-3
        grad[k] = (max_dev(pixels + step.reshape(4, 2)) - max_dev(pixels - step.reshape(4, 2))) / 2e-3
    sigma = np.sqrt(np.sum(grad ** 2) / 3.0)
    assert result.sigma == pytest.approx(sigma, rel=0.15)
    # a homography keeps lines straight: the calibration's error barely moves a deviation (0.02 mm here, shown
    # to its first digit)
    assert str(result) == f"largest deviation {1e3 * result.max_deviation:.2f} ± {1e3 * result.sigma:.2f} mm"
    assert str(dataclasses.replace(result, max_deviation=0.0139, sigma=0.00042)) == "largest deviation 13.9 ± 0.4 mm"
    again = deviation_uncertainty(tracked, cal, 1.0, samples=400, seed=2)
    assert again == result  # seeded


def test_deviation_uncertainty_refusals(robot):
    from cdpr.video import PlaneCalibration, calibrate, deviation_uncertainty, frame_corners

    cal = calibrate([[100.0, 400], [540, 420], [560, 80], [80, 60]], frame_corners(robot), (640, 480))
    tracked = _bulged_path(robot, cal)
    with pytest.raises(ValueError, match="pixel_error must be"):
        deviation_uncertainty(tracked, cal, -1.0)
    with pytest.raises(ValueError, match="keeps no points"):
        deviation_uncertainty(tracked, PlaneCalibration(cal.matrix, (640, 480)))
