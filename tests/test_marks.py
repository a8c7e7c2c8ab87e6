"""Tests of ``cdpr.video.marks``: clicked points snapped to the sub-pixel centre of the mark under them.

The truth of the frame's four marks is ``SyntheticVideo.pixels``, the projection of the true frame corners through
the camera (homography and lens), independent of the image; the other marks are drawn here at known sub-pixel
positions (4 × supersampled). Frames at 960 × 540 (the benchmark does 1920 × 1080).
"""

from __future__ import annotations

import cv2
import numpy as np
import pytest
from video_frames import first_frame, h264, supersampled

from cdpr.video import calibrate, frame_corners
from cdpr.video.lens import _estimate_lens
from cdpr.video.marks import _SNAP_RADIUS, _recentre_discs, _snap_point
from cdpr.video.marks import _snap_points as snap_points

CLICKS = 3  # per mark and frame, each up to 3 px off
CORNER_TOLERANCE = 0.4  # px, for the frame's corners in a compressed 960 × 540 frame


@pytest.fixture(scope="module")
def frames(tmp_path_factory, simulated_moves):
    video, frame = first_frame(tmp_path_factory.mktemp("marks"), simulated_moves["horizontal"])
    return video, {"mp4v": frame, "h264": h264(frame)}


@pytest.mark.parametrize("codec", ["mp4v", "h264"])
def test_clicks_near_the_frame_marks_snap_to_them(frames, robot, codec):
    video, images = frames
    image = images[codec]
    rng = np.random.default_rng(7)
    for _ in range(CLICKS):
        typed = video.pixels + rng.uniform(-3.0, 3.0, (4, 2)) * [[1, 1]] / np.sqrt(2)  # within 3 px
        snapped = snap_points(image, typed)
        assert [s.kind for s in snapped] == ["corner", "corner", "disc", "disc"]
        assert all(s.snapped and s.message == "" for s in snapped)
        pos = np.array([s.position for s in snapped])
        # a disc's image centre is not the image of its centre (lens and perspective): a third of a pixel here
        assert np.hypot(*(pos - video.pixels).T) == pytest.approx(0, abs=0.4)
        estimate = _estimate_lens(image, pos)
        cal = calibrate(pos, frame_corners(robot), (960, 540), estimate.lens)
        final = np.array([s.position for s in _recentre_discs(snapped, cal)])
        err = np.hypot(*(final - video.pixels).T)
        # the pulleys to a tenth of a pixel; the profile's corners to 0.4 px: the compression itself shifts a
        # straight edge by up to 0.2 px, by an amount that changes with the rest of the picture (measured on the
        # renderer's frame before compression: both within 0.08 px)
        assert err[2:].max() <= 0.1 and err[:2].max() <= CORNER_TOLERANCE, final - video.pixels


def _disc_image(centre, radius, inside, outside, noise=2.0, seed=0):
    def draw(img, fixed):
        cv2.circle(img, tuple(fixed(centre)), int(round(4 * radius * 16)), inside, -1, cv2.LINE_AA, 4)
    img = supersampled(draw, (80, 80), outside)
    rng = np.random.default_rng(seed)
    return np.clip(img + rng.normal(0, noise, img.shape), 0, 255).astype(np.uint8)


@pytest.mark.parametrize(("inside", "outside", "radius"), [(235, 120, 6.5), (40, 170, 14.0)])
def test_a_bright_sticker_and_a_dark_disc_snap_to_their_centre(inside, outside, radius):
    centre = (38.37, 41.71)
    img = _disc_image(centre, radius, inside, outside)
    for du, dv in ((2.5, -1.0), (-2.0, -2.0), (0.0, 3.0)):
        s = _snap_point(img, centre[0] + du, centre[1] + dv)
        assert s.kind == "disc" and s.position == pytest.approx(centre, abs=0.1)
        assert s.typed == (centre[0] + du, centre[1] + dv)


def test_a_checkerboard_corner_snaps_to_the_crossing():
    corner = np.array([40.3, 39.6])
    a = np.radians(17.0)
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])

    def draw(img, fixed):
        for i in range(-2, 2):
            for j in range(-2, 2):
                if (i + j) % 2 == 0:
                    sq = corner + (np.array([[i, j], [i + 1, j], [i + 1, j + 1], [i, j + 1]]) * 14.0) @ rot.T
                    cv2.fillPoly(img, [fixed(sq)], 30, cv2.LINE_AA, 4)
    img = supersampled(draw, (80, 80), 220)
    for du, dv in ((2.0, 2.0), (-3.0, 0.5)):
        s = _snap_point(img, corner[0] + du, corner[1] + dv)
        assert s.kind == "corner" and s.position == pytest.approx(corner, abs=0.1)


def test_a_point_with_no_mark_keeps_the_click_and_says_so(frames):
    video, images = frames
    wall = (480.0, 460.0)  # plain wall below the frame
    edge = 0.5 * (video.pixels[0] + video.pixels[1])  # the middle of the bottom bar's edge: a line, not a corner
    snapped = snap_points(images["mp4v"], [video.pixels[0], video.pixels[1], wall, edge])
    assert snapped[2].kind == "none" and snapped[2].position == wall and not snapped[2].snapped
    assert snapped[2].message == f"no mark found within {_SNAP_RADIUS:g} px of point 3; using your click"
    assert snapped[3].kind == "none" and snapped[3].message.endswith("of point 4; using your click")


def test_a_point_outside_the_picture_is_refused(frames):
    _, images = frames
    with pytest.raises(ValueError, match=r"point 2 \(970, 10\) px is outside the 960 × 540 px picture"):
        snap_points(images["mp4v"], [[10, 10], [970, 10]])
    with pytest.raises(ValueError, match="pixels must be points"):
        snap_points(images["mp4v"], [1, 2, 3])
