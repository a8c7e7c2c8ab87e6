"""Tests of ``cdpr.video.rendering``: a synthetic video is seeded, labelled synthetic and written whole; its truth
is the simulated move's."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from cdpr.video import Camera, VideoReader, render_move


def test_rendering_is_seeded(tmp_path, robot, simulated_moves, small_video):
    a = render_move(tmp_path / "a.mp4", robot, simulated_moves["vertical"], small_video.camera, seed=5, duration=0.3)
    b = render_move(tmp_path / "b.mp4", robot, simulated_moves["vertical"], small_video.camera, seed=5, duration=0.3)
    c = render_move(tmp_path / "c.mp4", robot, simulated_moves["vertical"], small_video.camera, seed=6, duration=0.3)
    assert a.path.read_bytes() == b.path.read_bytes() != c.path.read_bytes()
    assert "SYNTHETIC" in a.label and not list(tmp_path.glob(".*partial*"))


SMALL = dict(width=480, height=270, fps=10)


def test_a_hand_hides_the_marker_in_the_middle_of_its_frames(tmp_path, robot, simulated_moves):
    video = render_move(tmp_path / "hand.mp4", robot, simulated_moves["horizontal"], Camera(**SMALL, hand=(4, 12)),
                        duration=1.5, marker_color="#ff7f0e")
    assert video.visible.tolist() == (video.hidden == 0).tolist()
    assert (video.hidden[:4] == 0).all() and (video.hidden[12:] == 0).all() and (video.hidden[6:10] == 1).all()
    with VideoReader(video.path) as reader:
        frame = reader.frame(8)
    u, v = video.calibration.to_pixels(video.x[8], video.y[8])
    b, g, r = frame[int(round(float(v))), int(round(float(u)))].astype(float)
    # skin, not the marker: the orange (14, 127, 255)'s chroma is 3 × the skin's (150, 180, 225), the same hue
    assert r > g > b and 25 < (r - b) < 110
    assert "SYNTHETIC" in video.label


def test_a_second_object_of_the_marker_colour(tmp_path, robot, simulated_moves):
    video = render_move(tmp_path / "decoy.mp4", robot, simulated_moves["horizontal"],
                        Camera(width=960, height=540, fps=10, decoy=True, decoy_area=9.0), duration=0.0)
    with VideoReader(video.path) as reader:
        hsv = cv2.cvtColor(reader.first_frame, cv2.COLOR_BGR2HSV)
    n, _, stats, centroids = cv2.connectedComponentsWithStats(cv2.inRange(hsv, (40, 170, 60), (80, 255, 255)))
    marker, decoy = 1 + np.argsort(stats[1:, cv2.CC_STAT_AREA])[-2:]
    cal = video.calibration
    # the marker's green (saturation 222 in HSV; from 170: its blurred edge half counted). On the plane the marker
    # is a disc of radius 15 mm and the decoy 9 × its area: in pixels through the size of
    # a pixel where each shows (the perspective)
    for k, share in ((marker, 1.0), (decoy, 9.0)):
        x, y = cal.to_frame(*centroids[k])
        expected = share * np.pi * (0.015 / cal.pixel_size(float(x), float(y))) ** 2
        assert stats[k, cv2.CC_STAT_AREA] == pytest.approx(expected, rel=0.2)
    assert np.hypot(video.x - x, video.y - y).min() > 0.15  # elsewhere: 15 cm or more from the marker's path


def test_a_tighter_framing_cuts_the_picture_and_the_marker_leaves_it(tmp_path, robot, simulated_moves):
    camera = Camera(**SMALL, framing=(0.0, 0.1, 0.5, 0.9))
    video = render_move(tmp_path / "framed.mp4", robot, simulated_moves["horizontal"], camera, duration=3.0)
    assert video.image_size == (240, 216) and camera.crop == (0, 27, 240, 243)
    with VideoReader(video.path) as reader:
        assert reader.size == (240, 216)
    # where the truth shows through the video's own calibration (four plane points inside the picture)
    u, v = video.calibration.to_pixels(video.x, video.y)
    r = 0.015 / video.calibration.pixel_size(*simulated_moves["horizontal"].start)  # marker radius (px)
    inside = (u > r + 1) & (u < 239 - r - 1)
    outside = u > 239 + r + 1
    assert inside.any() and outside.any()
    assert video.visible[inside].all() and (video.hidden[outside] == 1).all()


def _wall(path):
    """Per frame, the mean of a patch of wall below the frame (DN)."""
    with VideoReader(path) as reader:
        return reader.codec, np.array([f[225:265, 5:60].mean() for f in reader])


def test_flicker_and_h264(tmp_path, robot, simulated_moves):
    flicker = Camera(**SMALL, noise=0, flicker=0.1, crf=28)
    a = render_move(tmp_path / "a.mp4", robot, simulated_moves["vertical"], flicker, duration=1.0)
    b = render_move(tmp_path / "b.mp4", robot, simulated_moves["vertical"], flicker, duration=1.0)
    steady = render_move(tmp_path / "c.mp4", robot, simulated_moves["vertical"], Camera(**SMALL, noise=0, crf=28),
                         duration=1.0)
    assert a.path.read_bytes() == b.path.read_bytes()  # seeded
    (codec, wall), (_, still) = _wall(a.path), _wall(steady.path)
    gain = wall / still
    assert codec == "h264" and np.abs(gain - 1).max() <= 0.105 and np.std(gain) > 0.03  # ±10 %, frame to frame
    with pytest.raises(ValueError, match="flicker must be"):
        Camera(flicker=0.8)
    with pytest.raises(ValueError, match="hand must be frames"):
        Camera(hand=(5, 5))
