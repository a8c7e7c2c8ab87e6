"""Tests of ``cdpr.video.accuracy``: the paper's loaded moves measured from their synthetic videos, against the
truth they were rendered from; the error study; the deviation's uncertainty from the calibration points (Monte Carlo)
against the linearised propagation computed here; the calibration's part of the error budget (typed corners, snapping,
the lens, compression) against the renderer's truth, one row by hand and one by OpenCV alone.

Scaling: the paper's three loaded moves are rendered at the full 1920 × 1080 with the camera's own 1/120 s
exposure, but at 8 frames per second instead of 60 and only the first 2.5 s (the move and the start of the
settling): the same pixels, blur and noise per frame, a seventh of the frames. The full 60 fps run is
benchmarks/bench_video.py.
"""

from __future__ import annotations

import dataclasses

import cv2
import numpy as np
import pytest

from cdpr.video import Camera, error_study, frame_corners, measure_move
from references import VIDEO_RMS_MAX, VIDEO_WORST_MAX


@pytest.mark.parametrize("name", ["horizontal", "diagonal", "vertical"])
def test_tracked_paper_moves_within_half_a_millimetre(tmp_path, robot, simulated_moves, name):
    m = measure_move(tmp_path / f"{name}.mp4", robot, simulated_moves[name], Camera(fps=8), duration=2.5, seed=1)
    assert m.t.size == 21 and m.tracked.n_lost == 0
    # the truth is the simulation's true pose (not the encoders' path): the start point, within its motion over
    # the first exposure
    assert (m.x[0], m.y[0]) == pytest.approx(simulated_moves[name].start, abs=1e-6)
    err = np.hypot(m.tracked.x - m.x, m.tracked.y - m.y)
    assert np.sqrt(np.mean(err ** 2)) <= VIDEO_RMS_MAX and err.max() <= VIDEO_WORST_MAX, err
    assert m.rms == pytest.approx(np.sqrt(np.mean(err ** 2)))


def test_error_study_grows_as_the_resolution_drops(robot, simulated_moves):
    study = error_study("height", [270, 1080], robot, simulated_moves["horizontal"], Camera(fps=5), duration=1.5)
    assert list(study.settings) == ["height"] and study.settings["height"] == (270.0, 1080.0)
    assert study.pixel[0] == pytest.approx(4 * study.pixel[1], rel=0.01)  # a pixel 4 × wider at a 4 × lower height
    assert study.rms[0] > study.rms[1]
    assert study.draws == 1 and study.pixel_error == 0.0 and np.all(study.deviation_sd == 0.0)
    assert study.deviation.shape == study.end.shape == (2,) and np.all(study.deviation >= 0)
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
    return TrackedPath(s, x, y, u, v, ("ok",) * n, ("",) * n, 10.0, "synthetic", cal)


def test_deviation_uncertainty_matches_the_linearised_propagation(robot):
    from cdpr.video import calibrate, frame_corners

    pixels = np.array([[93.9, 408.4], [837.1, 377.1], [851.1, 137.0], [76.4, 148.9]])  # a 960 × 540 view
    cal = calibrate(pixels, frame_corners(robot), (960, 540))
    tracked = _bulged_path(robot, cal)
    result = tracked.with_uncertainty(1.0, samples=400, seed=2)
    assert (result.pixel_error, result.samples) == (1.0, 400) and tracked.deviation_sd is None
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
    assert result.deviation_sd == pytest.approx(sigma, rel=0.15)
    # a homography keeps lines straight: the calibration's error barely moves a deviation (0.02 mm here, shown
    # to its first digit)
    assert result.deviation_line == (f"largest deviation {1e3 * result.max_deviation:.2f} ± "
                                     f"{1e3 * result.deviation_sd:.2f} mm")
    wider = dataclasses.replace(result, deviation_sd=0.00042)
    assert wider.deviation_line.endswith(f"{1e3 * result.max_deviation:.1f} ± 0.4 mm")
    assert tracked.deviation_line == f"largest deviation {1e3 * tracked.max_deviation:.1f} mm"
    again = tracked.with_uncertainty(1.0, samples=400, seed=2)
    assert again.deviation_sd == result.deviation_sd  # seeded


def test_deviation_uncertainty_refusals(robot):
    from cdpr.video import PlaneCalibration, calibrate, frame_corners

    cal = calibrate([[100.0, 400], [540, 420], [560, 80], [80, 60]], frame_corners(robot), (640, 480))
    tracked = _bulged_path(robot, cal)
    with pytest.raises(ValueError, match="pixel_error must be"):
        tracked.with_uncertainty(-1.0)
    with pytest.raises(ValueError, match="keeps no points"):
        dataclasses.replace(tracked, calibration=PlaneCalibration(cal.matrix, (640, 480))).with_uncertainty()
    with pytest.raises(ValueError, match="has no calibration"):
        dataclasses.replace(tracked, calibration=None).with_uncertainty()


# --- the calibration's part of the error budget ---------------------------------------------------------------------
# 960 × 540 (a pixel is about 1.65 mm on the frame), 5 fps, the first 2 s of the loaded vertical move: 11 frames.


def test_filmed_error_against_a_hand_computed_path(simulated_moves):
    from cdpr.video.rendering import _filmed_error as filmed_error

    move = simulated_moves["vertical"]  # straight up, from start to end (x constant)
    (x0, y0), (_, y1) = move.start, move.end
    s = np.linspace(0.0, 1.0, 21)
    x = x0 + 0.004 * np.sin(np.pi * s)  # a 4 mm bulge sideways
    y = y0 + 0.9 * (y1 - y0) * s  # ends 10 % of the move short
    x[5] = y[5] = np.nan  # a lost frame is left out
    err = filmed_error(x, y, move)
    assert err.deviation == pytest.approx(100 * 0.004 / abs(y1 - y0), rel=1e-9)
    assert err.end == pytest.approx(10.0, rel=1e-9)
    with pytest.raises(ValueError, match="no finite position"):
        filmed_error([np.nan], [np.nan], move)


def test_typed_points_are_whole_pixels_at_most_half_a_pixel_beyond_the_error():
    from cdpr.video.accuracy import _typed

    true = np.array([[93.37, 408.52], [837.08, 377.11], [851.5, 137.0], [76.4, 148.94]])
    for seed in range(20):
        typed = _typed(true, 1.0, seed)
        assert np.array_equal(typed, np.round(typed)) and np.abs(typed - true).max() <= 1.5
    assert np.array_equal(_typed(true, 1.0, 3), _typed(true, 1.0, 3))  # seeded
    assert np.array_equal(_typed(true, 0.0, 3), np.round(true))
    with pytest.raises(ValueError, match="typed_error must be"):
        measure_move("unused.mp4", None, None, typed_error=-1.0)


def _opencv_frame_points(u, v, typed, points, lens):
    """The reference mapping, by OpenCV alone: undistort (cv2.undistortPointsIter) and the homography of the four
    undistorted typed points (cv2.getPerspectiveTransform)."""
    crit = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 50, 1e-12)

    def undistort(p):
        return cv2.undistortPointsIter(np.asarray(p, float).reshape(-1, 1, 2), lens.matrix, lens.coefficients, None,
                                       lens.matrix, crit)

    h = cv2.getPerspectiveTransform(undistort(typed).astype(np.float32), points.astype(np.float32))
    return cv2.perspectiveTransform(undistort(np.c_[u, v]), h)[:, 0, :]


@pytest.fixture(scope="module")
def budget(tmp_path_factory, robot, simulated_moves):
    from cdpr.video import calibration_study

    folder = tmp_path_factory.mktemp("budget")
    m = measure_move(folder / "vertical.mp4", robot, simulated_moves["vertical"], Camera(width=960, height=540, fps=5),
                     duration=2.0, seed=2)
    return m, calibration_study(m, simulated_moves["vertical"], draws=3, crfs=(23,), workdir=folder)


def test_budget_rows_against_the_truth(budget, robot, simulated_moves):
    from cdpr.video.accuracy import _typed

    m, b = budget
    # the rows the docstring promises, written out here: five calibrations on the mp4v video, then the
    # compression's own floor and a person's calibration on the H.264 one
    rows = [("exact", "true"), ("typed", "true"), ("typed, snapped", "true"), ("typed, snapped", "none"),
            ("typed, snapped", "estimated"), ("exact", "true"), ("typed, snapped", "estimated")]
    assert list(b.settings) == ["corners", "lens", "codec"]
    assert list(zip(b.settings["corners"], b.settings["lens"], strict=True)) == rows
    assert b.settings["codec"] == ("mp4v",) * 5 + ("H.264 crf 23",) * 2 and b.draws == 3 and b.pixel_error == 1.0
    # row (a), by hand: the renderer's exact corners and lens are what measure_move tracked with
    floor = b.index(corners="exact", lens="true", codec="mp4v")
    assert b.deviation_sd[floor] == 0.0
    assert (b.rms[floor], b.worst[floor]) == pytest.approx((m.rms, m.worst), rel=1e-9)
    assert b.deviation[floor] == pytest.approx(m.filmed_error.deviation, rel=1e-9)
    assert b.end[floor] == pytest.approx(m.filmed_error.end, rel=1e-9)
    assert b.truth == m.true_error
    # row (b), from the renderer's truth by OpenCV alone: the same three draws of typed corners, the true lens
    found = m.tracked.found
    errors = []
    for seed in range(3):
        typed = _typed(m.pixels, 1.0, seed)
        xy = _opencv_frame_points(m.tracked.u[found], m.tracked.v[found], typed, frame_corners(robot),
                                  m.camera.lens(robot))
        errors.append(np.hypot(xy[:, 0] - m.x[found], xy[:, 1] - m.y[found]))
    typed_row = b.index(corners="typed", lens="true")
    assert b.rms[typed_row] == pytest.approx(np.sqrt(np.mean(np.concatenate(errors) ** 2)), rel=1e-4)
    assert b.worst[typed_row] == pytest.approx(max(e.max() for e in errors), rel=1e-4)


def test_budget_snapping_and_the_lens(budget):
    _, b = budget
    pixel = b.pixel[0]  # about 1.65 mm at 960 × 540
    assert np.all(b.pixel == pixel)  # one camera for every row
    typed, snapped = b.index(corners="typed", lens="true"), b.index(corners="typed, snapped", lens="true")
    # whole pixels up to 1.5 px off cost about a pixel; snapped, the corners land on their marks' sub-pixel centres,
    # the same whichever whole pixel was typed, and the error is the tracking's own (within a third of a pixel)
    assert b.rms[typed] > 0.5 * pixel and b.deviation_sd[typed] > 0
    assert b.deviation_sd[snapped] == pytest.approx(0.0, abs=1e-9)
    floor = b.index(corners="exact", lens="true", codec="mp4v")
    for row in (snapped, b.index(corners="typed, snapped", lens="estimated"),
                b.index(corners="exact", lens="true", codec="H.264 crf 23"),
                b.index(corners="typed, snapped", lens="estimated", codec="H.264 crf 23")):
        assert b.rms[row] <= b.rms[floor] + pixel / 3 and b.worst[row] <= b.worst[floor] + pixel / 3, row
    with pytest.raises(ValueError, match="no row with {'corners': 'typed', 'lens': 'estimated'}"):
        b.index(corners="typed", lens="estimated")
    with pytest.raises(ValueError, match="the settings are"):
        b.index(zoom=2)


def test_calibration_study_refusals(budget, simulated_moves):
    from cdpr.video import calibration_study

    m, _ = budget
    with pytest.raises(ValueError, match="draws must be"):
        calibration_study(m, simulated_moves["vertical"], draws=1, crfs=())
    with pytest.raises(ValueError, match="crfs must be"):
        calibration_study(m, simulated_moves["vertical"], crfs=(60,))
