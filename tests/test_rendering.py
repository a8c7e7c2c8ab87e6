"""Tests of ``cdpr.video.rendering``: a synthetic video is seeded, labelled synthetic and written whole; its truth
is the simulated move's."""

from __future__ import annotations

from cdpr.video import render_move


def test_rendering_is_seeded(tmp_path, robot, simulated_moves, small_video):
    a = render_move(tmp_path / "a.mp4", robot, simulated_moves["vertical"], small_video.camera, seed=5, duration=0.3)
    b = render_move(tmp_path / "b.mp4", robot, simulated_moves["vertical"], small_video.camera, seed=5, duration=0.3)
    c = render_move(tmp_path / "c.mp4", robot, simulated_moves["vertical"], small_video.camera, seed=6, duration=0.3)
    assert a.path.read_bytes() == b.path.read_bytes() != c.path.read_bytes()
    assert "SYNTHETIC" in a.label and not list(tmp_path.glob(".*partial*"))
