"""Tests of ``cdpr.explorers.video``: the video explorer tracks an uploaded video as the package does and keeps its
result when the next upload is broken."""

from __future__ import annotations

import pytest

from cdpr.explorers import VideoApp
from cdpr.video import calibrate, frame_corners, track


def test_explorer_tracks_an_upload_and_keeps_it_on_a_broken_one(small_video):
    app = VideoApp()
    assert app.error == "" and app.numbers["lost"] == 0 and "SYNTHETIC" in app.output.value
    for (u, v), (pu, pv) in zip(app.points, small_video.pixels.round(2), strict=True):
        u.value, v.value = float(pu), float(pv)
    assert app.load_video(small_video.path.read_bytes(), "mine.mp4")
    ref = track(small_video.path, calibrate(small_video.pixels.round(2), frame_corners(small_video.robot), (480, 270)))
    assert app.numbers["max_deviation"] == pytest.approx(1e3 * ref.max_deviation, rel=1e-12)
    assert app.numbers["frames"] == ref.n_frames and "SYNTHETIC" not in app.output.value
    assert not app.load_video(b"not a video", "notes.mp4")
    assert "notes.mp4 is not a video" in app.upload_message.value and "Traceback" not in app.upload_message.value
    assert app.numbers["max_deviation"] == pytest.approx(1e3 * ref.max_deviation, rel=1e-12)
    app.points[0][0].value = 5000.0
    app.track_button.click()
    assert "pixels must lie inside the 480 × 270 px image" in app.output.value and app.result is None
