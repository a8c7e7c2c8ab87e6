"""Tests of ``cdpr.video.lens``: the plumb-line estimate on a synthetic frame of known distortion, a checkerboard
clip drawn here through a known lens, camera.json files and the ``--lens`` specs.

The synthetic frame (960 × 540) is filmed through a lens whose distortion at the image's corners is 6 % barrel
(``video_frames.corner_camera``); the truth of the lens is the renderer's, and the truth of the pixels the
projection of the frame points through it (homography, then lens), independent of the estimate.
"""

from __future__ import annotations

import json
import math

import cv2
import numpy as np
import pytest
from video_frames import CORNER_K1, corner_k1, first_frame, h264

from cdpr.video import Lens, calibrate, frame_corners
from cdpr.video.lens import _default_lens, _estimate_lens, _LensEstimate, _resolve_lens

K1_TOLERANCE = 0.005  # the estimated distortion at the image's corners, as a fraction of the radius (0.5 %)


@pytest.fixture(scope="module")
def frames(tmp_path_factory, simulated_moves):
    video, frame = first_frame(tmp_path_factory.mktemp("lens"), simulated_moves["horizontal"])
    return video, {"mp4v": frame, "h264": h264(frame)}


def test_default_lens_k1_is_the_distortion_at_the_corners():
    # by hand: the focal length is half the diagonal, so a corner is at normalised radius 1 and moves to 1 + k1
    lens = _default_lens((800, 600), -0.06)
    assert lens.focal == 500.0 and lens.centre == (400.0, 300.0)
    u, v = lens.distort(0.0, 0.0)
    assert math.hypot(u - 400, v - 300) == pytest.approx(500 * (1 - 0.06))


@pytest.mark.parametrize("codec", ["mp4v", "h264"])
def test_plumb_line_recovers_the_distortion_at_the_corners(frames, robot, codec):
    video, images = frames
    assert corner_k1(video) == pytest.approx(CORNER_K1)
    est = _estimate_lens(images[codec], video.pixels)
    assert isinstance(est, _LensEstimate) and est.lens is not None
    assert est.lens.k1 == pytest.approx(CORNER_K1, abs=K1_TOLERANCE)
    assert est.n_edge_points > 400 and est.residual_px < 0.5
    assert est.message.startswith(f"lens: k1 = {est.lens.k1:.3f} from the frame's edges (4 edges, ")
    # the estimate makes the calibration good to a pixel over the whole frame (without it: several pixels off)
    grid = np.stack(np.meshgrid(np.linspace(0, robot.frame_width, 9), np.linspace(0, robot.frame_height, 5)),
                    axis=-1).reshape(-1, 2)
    camera = video.camera
    h, _ = camera.plane_homography(robot)
    ideal = np.c_[grid, np.ones(len(grid))] @ h.T
    truth = np.stack(camera.lens(robot).distort(ideal[:, 0] / ideal[:, 2], ideal[:, 1] / ideal[:, 2]), axis=-1)
    for lens, worst in ((est.lens, 1.0), (None, None)):
        cal = calibrate(video.pixels, frame_corners(robot), (960, 540), lens)
        err = np.hypot(*(np.stack(cal.to_pixels(*grid.T), axis=-1) - truth).T).max()
        assert err < 1.0 if worst else err > 4.0


def test_no_straight_edges_means_no_lens_and_a_line_saying_so(frames):
    video, _ = frames
    blank = np.full((540, 960, 3), 128, np.uint8)
    est = _estimate_lens(blank, video.pixels)
    assert est.lens is None and "straight edges were not found" in est.message and "\n" not in est.message
    lens, line = _resolve_lens("auto", blank, video.pixels)
    assert lens is None and line == est.message


def _board_clip(path, lens, size=(640, 480), poses=((18, 0), (-18, 8), (0, -20), (12, 16), (-10, -14))):
    """A clip of a 10 × 7-square board (9 × 6 inner corners) filmed through ``lens`` at the given (tilt, pan)
    poses (degrees): the board drawn in the ideal image by a homography, then distorted by sampling the ideal
    image where ``lens`` undistorts each pixel (cv2.remap)."""
    sq = 40
    texture = np.full((9 * sq, 12 * sq), 255, np.uint8)
    for i in range(10):
        for j in range(7):
            if (i + j) % 2 == 0:
                texture[(j + 1) * sq:(j + 2) * sq, (i + 1) * sq:(i + 2) * sq] = 20
    v, u = np.mgrid[0:size[1], 0:size[0]].astype(float)
    mu, mv = lens.undistort(u, v)
    # texture px → board units, centred (the squares' edges are at pixel edges: board = (px + 1/2) / sq - 6)
    to_board = np.array([[1 / sq, 0, 0.5 / sq - 6.0], [0, 1 / sq, 0.5 / sq - 4.5], [0, 0, 1]])
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter.fourcc(*"MJPG"), 10, size)
    for tilt, pan in poses:
        rot, _ = cv2.Rodrigues(np.radians([tilt, pan, 5.0]))
        h = lens.matrix @ np.c_[rot[:, :2], [0.0, 0.0, 17.0]] @ to_board
        ideal = cv2.warpPerspective(texture, h, size, flags=cv2.INTER_AREA, borderValue=128)
        frame = cv2.remap(ideal, mu.astype(np.float32), mv.astype(np.float32), cv2.INTER_LINEAR)
        writer.write(cv2.cvtColor(frame, cv2.COLOR_GRAY2BGR))
    writer.release()
    return path


def test_checkerboard_clip_recovers_the_lens(tmp_path):
    true = Lens(600.0, (320.0, 240.0), CORNER_K1 / (400.0 / 600.0) ** 2)  # 6 % at the corners (half diagonal 400)
    lens = Lens.from_checkerboard(_board_clip(tmp_path / "board.avi", true))
    assert lens.centre == (320.0, 240.0)
    assert lens.k1 * (400.0 / lens.focal) ** 2 == pytest.approx(CORNER_K1, abs=K1_TOLERANCE)
    assert lens.focal == pytest.approx(600.0, rel=0.05)


def test_a_clip_without_a_checkerboard_is_refused(tmp_path, small_video):
    with pytest.raises(ValueError, match=r"^no checkerboard of 9 × 6 inner corners found in small.mp4 \(16 frames "
                                         r"read\); film one, or use --lens auto$"):
        Lens.from_checkerboard(small_video.path)


def test_camera_json_round_trip_and_opencv_form(tmp_path):
    lens = Lens(1234.5, (960.5, 539.0), -0.071)
    assert Lens.read(lens.write(tmp_path / "camera.json")) == lens
    cv_form = {"camera_matrix": [[1000.0, 0, 640], [0, 1002.0, 360], [0, 0, 1]], "dist_coeffs": [-0.2, 0.05, 0, 0, 0]}
    (tmp_path / "opencv.json").write_text(json.dumps(cv_form))
    assert Lens.read(tmp_path / "opencv.json") == Lens(1001.0, (640.0, 360.0), -0.2)
    (tmp_path / "bad.json").write_text("{focal: 3")
    with pytest.raises(ValueError, match=r"bad.json is not JSON"):
        Lens.read(tmp_path / "bad.json")
    (tmp_path / "other.json").write_text('{"f": 3}')
    with pytest.raises(ValueError, match=r"no 'focal' nor 'camera_matrix' key"):
        Lens.read(tmp_path / "other.json")
    with pytest.raises(ValueError, match=r"missing.json: no such file"):
        Lens.read(tmp_path / "missing.json")


def test_lens_specs(tmp_path):
    image = np.zeros((540, 960, 3), np.uint8)
    corners = [[100, 400], [800, 400], [800, 100], [100, 100]]
    assert _resolve_lens("none", image, corners) == (None, "lens: none (no distortion correction)")
    lens, line = _resolve_lens("-0.06", image, corners)
    assert lens == _default_lens((960, 540), -0.06)
    assert line == "lens: k1 = -0.060 typed (the distortion at the image's corners)"
    path = Lens(900.0, (480.0, 270.0), -0.1).write(tmp_path / "camera.json")
    lens, line = _resolve_lens(str(path), image, corners)
    assert lens == Lens(900.0, (480.0, 270.0), -0.1) and line.endswith("from camera.json")
    with pytest.raises(ValueError, match=r"^--lens must be auto, none, a number K1 .* got 'fisheye'$"):
        _resolve_lens("fisheye", image, corners)
    with pytest.raises(ValueError, match=r"^--lens K1 must be a number in \[-0.5, 0.5\]"):
        _resolve_lens("0.9", image, corners)


def test_calibrate_on_frame_from_whole_pixels_a_pixel_and_a_half_off(frames, robot):
    from cdpr.video import calibrate_on_frame

    video, images = frames
    typed = np.round(video.pixels + np.random.default_rng(4).uniform(-1.5, 1.5, (4, 2)))
    fc = calibrate_on_frame(images["h264"], typed, frame_corners(robot))
    assert list(fc.snap_kinds) == ["corner", "corner", "disc", "disc"]
    assert fc.lens is not None and fc.lens_message.startswith("lens: k1 = ")
    assert np.hypot(*(fc.pixels - video.pixels).T).max() <= 0.4  # as tests/test_marks.py
    plain = calibrate_on_frame(images["h264"], typed, frame_corners(robot), "none", snap=False)
    assert plain.lens is None and plain.pixels.tolist() == typed.tolist()
    assert plain.snap_kinds == ("none",) * 4 and plain.snap_messages == ("",) * 4
    assert plain.typed.tolist() == typed.tolist() and fc.typed.tolist() == typed.tolist()
    # a lens known otherwise (a synthetic video's own) is used as given, not resolved
    given = Lens(1200.0, (480.0, 270.0), -0.04)
    known = calibrate_on_frame(images["h264"], typed, frame_corners(robot), given, snap=False)
    assert known.lens is given and known.lens_message.startswith("lens: k1 = -0.040, focal 1200 px")
    assert np.allclose(known.matrix, calibrate(typed, frame_corners(robot), (960, 540), given).matrix)
