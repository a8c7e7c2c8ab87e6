"""Tests of ``cdpr.explorers.video_app``, driving the widgets directly (a click is the ipyevents event dict the page
sends): an opened video shows its own first frame and is not tracked until asked; clicks place, re-place and drag
the points, which snap as :func:`cdpr.video.calibrate_on_frame` does; "Track" gives :func:`cdpr.video.track`'s path for
the same calibration; an error clears the numbers and greys the figure until it is fixed."""

from __future__ import annotations

import json

import cv2
import numpy as np
import pytest

from cdpr.explorers import VideoApp
from cdpr.explorers.video_app import _upload_limit
from cdpr.video import (
    VideoReader,
    calibrate,
    calibrate_on_frame,
    frame_corners,
    marker_color_at,
    track,
)
from conftest import ROOT

OFF = np.array([[1.5, -1.0], [-1.0, 1.5], [1.0, 1.0], [-1.5, -1.5]])  # px: how far off the marks each click is


@pytest.fixture(scope="module")
def app():
    return VideoApp()


def _event(app: VideoApp, kind: str, u: float, v: float, width: float = 600.0) -> dict:
    """The event ipyevents sends for a press or release at frame pixel (u, v), the frame shown ``width`` px wide."""
    shown_h, shown_w = _shown(app).shape[:2]
    height = width * shown_h / shown_w
    x, y = u + app.frame_margin + 0.5, v + 0.5  # from the image's left and top edges (pixel centres at .5)
    return {"type": kind, "relativeX": x * width / shown_w, "relativeY": y * height / shown_h,
            "boundingRectWidth": width, "boundingRectHeight": height, "dataX": round(x), "dataY": round(y)}


def _click(app: VideoApp, u: float, v: float, to: tuple[float, float] | None = None) -> None:
    """A press at frame pixel (u, v) and a release there (or at ``to``: a drag), as ipyevents sends them."""
    app.on_frame_event(_event(app, "mousedown", u, v))
    app.on_frame_event(_event(app, "mouseup", *(to if to is not None else (u, v))))


def _shown(app: VideoApp) -> np.ndarray:
    return cv2.imdecode(np.frombuffer(bytes(app.frame_image.value), np.uint8), cv2.IMREAD_COLOR)


def _first(video) -> np.ndarray:
    with VideoReader(video.path) as reader:
        return reader.first_frame


def _placed(app: VideoApp, video) -> np.ndarray:
    """Open ``video`` in ``app`` and click its four corners (a little off); returns the clicked pixels."""
    assert app.load_video(video.path.read_bytes(), "mine.mp4")
    for (u, v), d in zip(video.pixels, OFF, strict=True):
        _click(app, u + d[0], v + d[1])
    return app.typed_points()


def _reference(video, clicked: np.ndarray, colour: str):
    """The package's path for the explorer's calibration: the clicks snapped, the lens estimated (as the CLI)."""
    done = calibrate_on_frame(_first(video), clicked, frame_corners(video.robot), "auto")
    return done.pixels, track(video.path, done, colour)


def test_sample_is_tracked_and_labelled(app):
    assert app.error == "" and app.numbers["lost"] == 0 and "SYNTHETIC" in app.output.value
    assert "largest deviation" in app.output.value and "cdpr-download" in app.output.value


def test_an_upload_shows_its_first_frame_untracked_then_clicks_and_track(app, small_video):
    first = _first(small_video)
    assert app.load_video(small_video.path.read_bytes(), "mine.mp4")
    shown = _shown(app)
    assert shown.shape[1] == 480 + app.frame_margin and shown.shape[0] > 270  # its own size, axes beside it
    assert np.median(np.abs(shown[:270, app.frame_margin:].astype(float) - first)) < 4.0
    assert app.result is None and "cdpr-results" not in app.output.value and "mine.mp4" in app.output.value
    assert "point 1 (Bottom-left) is not placed yet" in app.calibration_view.value
    assert [b.value for pair in app.points for b in pair] == [0.0] * 8  # the last video's points are gone
    clicked = _placed(app, small_video)
    np.testing.assert_allclose(clicked, np.round(small_video.pixels + OFF, 1), atol=1e-9)  # to 0.1 px
    assert app.click_mode.value == 0  # back to point 1 after the fourth
    pts, ref = _reference(small_video, clicked, app.marker_color.value)
    snapped = app._snapped.pixels
    np.testing.assert_allclose(snapped, pts, atol=1e-12)
    assert np.abs(snapped - small_video.pixels).max() <= 0.2  # px from the true marks
    assert app.result is None  # nothing tracked until asked
    app.track_button.click()
    assert app.error == "" and app.numbers["max_deviation"] == pytest.approx(1e3 * ref.max_deviation, rel=1e-12)
    assert app.numbers["frames"] == ref.n_frames and "SYNTHETIC" not in app.output.value
    assert "mine_path.csv" in app.output.value and "upload_" not in app.output.value
    assert ref.with_uncertainty().deviation_line in app.output.value  # "largest deviation 1.7 ± 0.02 mm"


def test_clicks_re_place_and_drag_points_and_pick_the_colour(app, small_video):
    _placed(app, small_video)
    app.click_mode.value = 2  # re-click point 3
    _click(app, 100.0, 100.0)
    assert (app.points[2][0].value, app.points[2][1].value) == (100.0, 100.0)
    assert app.click_mode.value == 3
    _click(app, 100.0, 100.0, to=(140.0, 90.0))  # press on point 3 and drag it
    assert (app.points[2][0].value, app.points[2][1].value) == (140.0, 90.0) and app.click_mode.value == 3
    _click(app, 300.0, 5.0, to=(320.0, 5.0))  # a drag that starts on no point places the selected one
    assert (app.points[3][0].value, app.points[3][1].value) == (320.0, 5.0)
    app.click_mode.value = "colour"
    x, y = small_video.x[0], small_video.y[0]
    u, v = (float(c) for c in small_video.calibration.to_pixels(x, y))
    _click(app, u, v)
    assert app.marker_color.value == marker_color_at(_first(small_video), round(u, 1), round(v, 1))
    app.click_mode.value = 0  # a bare ipyevents event (dataX, dataY only) also places a point
    app.on_frame_event({"type": "mousedown", "dataX": 60 + app.frame_margin, "dataY": 50})
    app.on_frame_event({"type": "mouseup", "dataX": 60 + app.frame_margin, "dataY": 50})
    assert (app.points[0][0].value, app.points[0][1].value) == (60.0, 50.0)


def test_errors_clear_and_grey_until_fixed(app, small_video):
    clicked = _placed(app, small_video)
    app.track_button.click()
    good = app.numbers["max_deviation"]
    app.points[0][0].value = 5000.0
    msg = "point 1 (Bottom-left) u = 5000 px is outside the 480 × 270 px frame (u from 0 to 479)"
    assert msg in app.calibration_view.value and msg in app.banner and "Not updated" in app.banner
    assert "cdpr-stale" in app.figure.image._dom_classes and "<div class='cdpr-stale'>" in app.output.value
    app.track_button.click()  # the explorers' one pattern: the last result stays, greyed, under the reasons
    assert app.result is None and app.numbers == {} and "cdpr-stale-banner" in app.output.value
    assert "cdpr-stale" in app.figure.image._dom_classes and "Traceback" not in app.output.value
    app.points[0][0].value = float(clicked[0, 0])
    app.track_button.click()
    assert app.numbers["max_deviation"] == good and app.banner == "" and "cdpr-stale" not in app.output.value
    assert "cdpr-stale" not in app.figure.image._dom_classes + app.output._dom_classes
    with app.hold_updates():
        app.points[1][0].value, app.points[1][1].value = clicked[0, 0] + 8.0, clicked[0, 1]
    app.points[1][1].value = clicked[0, 1] + 1.0  # two corners 8 px apart: no frame edge between them
    assert "edges" in app.calibration_view.value.split("cdpr-lens-line")[1]  # the lens found no edge: said
    app.points[1][0].value, app.points[1][1].value = (float(c) for c in clicked[1])
    assert app.calibration_view.value.startswith("<table")
    app.frame_width.value = -1.0
    assert "Frame W must be &gt; 0 m, got -1: type the frame's inner width in m" in app.calibration_view.value
    app.frame_width.value = float(small_video.robot.frame_width)
    assert not app.load_video(b"not a video", "notes.mp4")
    assert "notes.mp4 is not a video" in app.upload_message.value and "Traceback" not in app.upload_message.value
    assert app.numbers["max_deviation"] == good  # a refused file changes nothing


def test_extra_point_lens_switch_and_residuals(small_video):
    app = VideoApp()
    _placed(app, small_video)
    w = small_video.robot.frame_width
    app.add_point()
    assert app.click_mode.value == 4 and len(app.points) == 5
    assert "point 5 is not placed yet" in app.calibration_view.value
    u, v = (float(c) for c in small_video.calibration.to_pixels(w / 2, 0.0))
    _click(app, u, v + 2.0)  # the frame's bottom edge, half way: no mark there to snap to
    app.extra_points[0][0].value = w / 2
    app.lens_switch.value = False
    assert "switched off" in app.calibration_view.value and app.result is None
    pixels = app._snapped.pixels
    points = np.vstack([frame_corners(small_video.robot), [[w / 2, 0.0]]])
    ref = calibrate(pixels, points, (480, 270))  # the package's least squares over the five points
    for name, expected in (("px", ref.residuals_px), ("mm", 1e3 * ref.residuals_m)):
        shown = [float(app.calibration_view.value.split(f"cdpr-residual-{name}-{k + 1}' data-value='")[1]
                       .split("'")[0]) for k in range(5)]
        assert shown == pytest.approx(expected, rel=1e-12, abs=1e-12)
    # by hand: the fifth point sits 2 px (about 7 mm at 3.3 mm/px) off the edge it is said to be on: a misfit
    # that least squares spreads over the five, the fifth keeping the most of it
    assert 1.0 < ref.residuals_px[4] < 2.0 and ref.residuals_px[4] == max(ref.residuals_px)
    app.remove_point()
    assert len(app.points) == 4 and app.click_mode.value in range(4)


def test_open_by_path_and_overlay(app, small_video):
    app.chooser.reset(path=str(small_video.path.parent), filename=small_video.path.name)
    app.chooser._on_select_click(None)  # "Open…": the dialog opens at that folder with that file
    app.chooser._on_select_click(None)  # "Open…" again: chosen
    assert app.video_path == small_video.path and small_video.path.name in app.upload_message.value
    assert "opened from" in app.upload_message.value and app.result is None  # read in place, not tracked
    app.frame_slider.value = 6  # scrubbing before tracking: the marker as detected in that frame
    assert "frame 6 (t = 0.60 s): marker detected at" in app.frame_info.value
    assert not app.load_path(small_video.path.with_name("missing.mp4"))
    assert "missing.mp4" in app.upload_message.value and app.video_path == small_video.path
    for (u, v), d in zip(small_video.pixels, OFF, strict=True):
        _click(app, u + d[0], v + d[1])
    app.track_button.click()
    app.overlay_button.click()
    assert "data:video/mp4;base64," in app.overlay_link.value and "small_overlay.mp4" in app.overlay_link.value
    app.frame_slider.value = 5
    p = app.result
    assert f"tracked at ({p.u[5]:.1f}, {p.v[5]:.1f}) px" in app.frame_info.value
    assert _shown(app).shape[1] == 480 + app.frame_margin


def test_upload_limit_is_the_shipped_voila_json(monkeypatch):
    monkeypatch.setenv("JUPYTER_CONFIG_PATH", str(ROOT / "app" / ".jupyter"))
    shipped = json.loads((ROOT / "app" / ".jupyter" / "voila.json").read_text())
    assert _upload_limit() == shipped["Voila"]["tornado_settings"]["websocket_max_message_size"] == 400 * 1024 ** 2
    template = (ROOT / "app/.jupyter/share/voila/templates/cdpr/index.html.j2").read_text()
    assert ".cdpr-upload-limit" in template and "f.size > limit" in template


# --- a path measured with Tracker (its data table exported as text) ------------------------------------------------
# Written here from Tracker's documented export: a line naming the track, the header "t x y", tab-separated rows (m).
# The path runs 0.2 m along x and bulges 5 mm at its middle frame: its largest deviation from the straight line
# between its ends is 5 mm (the ends are on y = 0), 2.5 % of the 200 mm, by hand.
TRACKER_TEXT = "mass_A\nt\tx\ty\n" + "".join(
    f"{k / 10:.1f}\t{0.05 * k:.3f}\t{0.005 if k == 2 else 0.0:.3f}\n" for k in range(5))


def test_a_tracker_export_is_shown_with_the_same_deviation_measure(app):
    assert app.load_tracker(TRACKER_TEXT.encode(), "filmed.txt")
    assert app.numbers["max_deviation"] == pytest.approx(5.0)  # mm, by hand above
    assert app.numbers["length"] == pytest.approx(200.0)
    assert app.numbers["max_deviation_percent"] == pytest.approx(2.5)
    assert "deviation_sigma" not in app.numbers and "filmed.txt" in app.output.value
    assert app.overlay_button.disabled and app.tracker_track.layout.display == "none"


def test_a_malformed_tracker_file_names_its_line_and_keeps_the_result(app):
    assert app.load_tracker(TRACKER_TEXT.encode(), "filmed.txt")
    before = dict(app.numbers)
    bad = TRACKER_TEXT.replace("0.2\t0.100\t0.005", "0.2\t0.100")
    assert not app.load_tracker(bad.encode(), "broken.txt")
    assert "broken.txt" in app.upload_message.value and "line 5" in app.upload_message.value
    assert app.numbers == before


def test_a_tracker_file_with_several_tracks_offers_them(app):
    # the #multi: form: the names row has each track's name over its first column (the time column has none)
    multi = "#multi:\n\tmass_A\t\tmass_B\t\nt\tx\ty\tx\ty\n" + "".join(
        f"{k / 10:.1f}\t{0.05 * k:.3f}\t0.000\t{0.05 * k:.3f}\t{0.01 if k == 2 else 0.0:.3f}\n" for k in range(5))
    assert app.load_tracker(multi.encode(), "two.txt")
    assert app.tracker_track.layout.display == "flex" and len(app.tracker_track.options) == 2
    app.tracker_track.value = app.tracker_track.options[1]
    assert app.numbers["max_deviation"] == pytest.approx(10.0)  # mm: the second track bulges 10 mm
