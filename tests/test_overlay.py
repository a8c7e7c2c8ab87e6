"""Tests of ``cdpr.video.overlay``: the grid's lines at the stated pixels, the drawn centres and circles where the
tracker put them (found again in the picture by their colour), the overlay video as long and as large as its input,
and written whole or not at all."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from cdpr.video import VideoReader, track, write_overlay
from cdpr.video.overlay import _GRID_COLOUR, _QUALITY_COLOURS, _draw_track, _grid_image, _grid_step


def _near(img, colour, tol=60):
    """Pixels within ``tol`` (each channel) of ``colour`` (BGR)."""
    return np.all(np.abs(img.astype(int) - colour) <= tol, axis=-1)


def test_grid_lines_sit_at_the_stated_pixels():
    frame = np.full((270, 480, 3), 90, np.uint8)
    img = _grid_image(frame, [(100.0, 50.0)])
    assert _grid_step(480) == 25 and _grid_step(1920) == 100 and _grid_step(100) == 10
    lines = np.all(img == _GRID_COLOUR, axis=-1)  # the labels cover a few lines in places
    full_columns = np.flatnonzero(lines.mean(axis=0) > 0.7)
    full_rows = np.flatnonzero(lines.mean(axis=1) > 0.7)
    assert full_columns.tolist() == list(range(0, 480, 25)) and full_rows.tolist() == list(range(0, 270, 25))
    assert (frame == 90).all()  # the frame itself is untouched
    # point 1 circled in red around (100, 50)
    red = _near(img, (0, 0, 255), 40)
    vv, uu = np.nonzero(red[30:71, 80:121])
    assert (uu.mean() + 80, vv.mean() + 30) == pytest.approx((100, 50), abs=1.0)
    assert np.all(_grid_image(frame, step=40)[:, 40] == _GRID_COLOUR, axis=-1).mean() > 0.7


def test_drawn_centres_and_overlay_circles_sit_on_the_tracked_centres(tmp_path, small_video):
    tracked = track(small_video.path, small_video.calibration, small_video.marker_color)
    with VideoReader(small_video.path) as reader:
        first = reader.first_frame
    drawn = _draw_track(first, tracked)
    k = 8
    u, v = tracked.u[k], tracked.v[k]
    dot = _near(drawn, _QUALITY_COLOURS[tracked.quality[k]], 30)
    iu, iv = int(round(u)), int(round(v))
    assert dot[iv - 1:iv + 2, iu - 1:iu + 2].all()  # the dot (radius 2 px here) covers the centre
    calls = []
    out = write_overlay(small_video.path, tracked, tmp_path / "overlay.mp4", progress=lambda d, n: calls.append(d))
    assert calls[-1] == tracked.n_frames and not list(tmp_path.glob(".*partial*"))
    with VideoReader(out) as reader:
        frames = list(reader)
        assert reader.size == (480, 270) and reader.fps == pytest.approx(small_video.camera.fps)
    assert len(frames) == tracked.n_frames
    for k in (0, 8, 15):
        u, v, q = tracked.u[k], tracked.v[k], tracked.quality[k]
        r = 8 + 3  # the circle's radius (at least 8 px) and its line
        ring = _near(frames[k], _QUALITY_COLOURS[q])[int(v) - r:int(v) + r + 1, int(u) - r:int(u) + r + 1]
        vv, uu = np.nonzero(ring)
        assert (uu.mean() + int(u) - r, vv.mean() + int(v) - r) == pytest.approx((u, v), abs=0.6)


def test_lost_frames_are_marked_and_files_written_whole(tmp_path, small_video):
    tracked = track(small_video.path, small_video.calibration, small_video.marker_color)
    lost = tracked.__class__(**{**tracked.__dict__, "quality": ("lost",) + tracked.quality[1:],
                                "reasons": ("marker hidden",) + tracked.reasons[1:]})
    out = write_overlay(small_video.path, lost, tmp_path / "o.mp4")
    with VideoReader(out) as reader:
        edge = reader.first_frame[:2].reshape(-1, 3)
    assert _near(edge, (0, 0, 255)).mean() > 0.8  # the red frame of a lost frame
    short = tracked.__class__(**{**tracked.__dict__, **{f: getattr(tracked, f)[:5] for f in
                                                        ("t", "x", "y", "u", "v", "quality", "reasons")}})
    with pytest.raises(ValueError, match="tracked has 5 frames but small.mp4 has more"):
        write_overlay(small_video.path, short, tmp_path / "short.mp4")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["o.mp4"]
    png = write_overlay(small_video.path, None, tmp_path / "first.png", points=small_video.pixels)
    img = cv2.imread(str(png))
    assert img.shape == (270, 480, 3) and np.all(img[:, 100] == _GRID_COLOUR, axis=-1).mean() > 0.7
    with pytest.raises(ValueError, match="out must end in .png"):
        write_overlay(small_video.path, None, tmp_path / "first.jpg")
    with pytest.raises(ValueError, match="out must end in .mp4"):
        write_overlay(small_video.path, tracked, tmp_path / "first.png")
    with pytest.raises(ValueError, match="out: the folder .* does not exist"):
        write_overlay(small_video.path, tracked, tmp_path / "nowhere" / "o.mp4")
