"""Tests of ``cdpr.video.tracking``: the tracker against the centres its videos were drawn or rendered with (never
against another tracking), the reader on H.264, the CSV written whole, and every bad file."""

from __future__ import annotations

import dataclasses
import re
import subprocess

import cv2
import imageio_ffmpeg
import numpy as np
import pytest

from cdpr.video import (
    Camera,
    VideoReader,
    calibrate,
    detect_marker,
    frame_corners,
    marker_color_at,
    render_move,
    track,
)
from references import VIDEO_RMS_MAX, VIDEO_WORST_MAX


def _drawn_video(path, centres, size=(320, 240), fps=25.0, hide=None, edge=0):
    """An MJPG avi (quality 100) of a green disc (radius 9 px) drawn anti-aliased at ``centres`` (px; None: no
    disc); in frame ``hide`` a grey card covers the disc's left part, up to ``edge`` px from its centre column."""
    w = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), fps, size)
    w.set(cv2.VIDEOWRITER_PROP_QUALITY, 100)
    for c in centres:
        img = np.full((size[1], size[0], 3), 128, np.uint8)
        if c is not None:
            cv2.circle(img, tuple(int(round(v * 16)) for v in c), 9 * 16, (60, 200, 30), -1, cv2.LINE_AA, 4)
        if hide is not None and len(centres) > hide and c is centres[hide]:
            cv2.rectangle(img, (int(c[0]) - 12, int(c[1]) - 12), (int(c[0]) + edge, int(c[1]) + 12), (110, 110, 110),
                          -1)
        w.write(img)
    w.release()
    return path


def test_sub_pixel_centres_and_lost_frames_never_interpolated(tmp_path, robot):
    centres = [(100.0 + 3.37 * k, 120.0 + 1.21 * k) for k in range(12)]
    centres[4] = centres[5] = None
    video = _drawn_video(tmp_path / "drawn.avi", centres)
    cal = calibrate([[0, 239], [319, 239], [319, 0], [0, 0]], frame_corners(robot), (320, 240))
    path = track(video, cal, "#1ec83c")
    assert path.quality[4] == path.quality[5] == "lost"
    assert path.reasons[4] == "no pixel of the marker's colour"
    assert np.isnan(path.x[[4, 5]]).all() and np.isnan(path.u[[4, 5]]).all()
    assert path.n_lost == 2 and path.n_frames == 12
    assert path.t == pytest.approx(np.arange(12) / 25.0)
    ok = [k for k, c in enumerate(centres) if c is not None]
    assert {path.quality[k] for k in ok} == {"ok"}
    err = np.hypot(path.u[ok] - [centres[k][0] for k in ok], path.v[ok] - [centres[k][1] for k in ok])
    assert err.max() < 0.1  # px


@pytest.mark.parametrize("edge, quality", [(-3, "partial"), (0, "lost")], ids=["a-third-hidden", "half-hidden"])
def test_a_partly_hidden_marker_is_partial_only_while_its_centre_can_be_trusted(tmp_path, robot, edge, quality):
    # the card covers the disc (radius 9 px) up to 3 px left of its centre (29 % hidden, by the circular segment's
    # area (θ - sin θ) / 2π with cos(θ/2) = 3/9), or up to and including its centre column (60 % hidden)
    centres = [(100.0 + 2 * k, 120.0) for k in range(8)]
    video = _drawn_video(tmp_path / "hidden.avi", centres, hide=7, edge=edge)
    cal = calibrate([[0, 239], [319, 239], [319, 0], [0, 0]], frame_corners(robot), (320, 240))
    path = track(video, cal)
    assert path.quality == ("ok",) * 7 + (quality,)
    if quality == "partial":
        assert "of its usual" in path.reasons[7] and "occluded" in path.reasons[7]
        # the centre from the outline (a circle fitted to its arc), not the centroid of what shows (by hand, the
        # centroid of the disc minus a segment 29 % of its area, 3 to 9 px left of the centre: 2.4 px to the right);
        # to about a pixel: MJPG, like H.264, keeps the colour at half the resolution (4:2:0)
        assert np.hypot(path.u[7] - centres[7][0], path.v[7] - centres[7][1]) < 1.2
    else:
        assert path.reasons[7] == "marker hidden (40% of its area visible)" and np.isnan(path.x[7])


def test_deviation_from_the_line_between_the_ends(tmp_path):
    centres = [(60.0 + 20 * k, 120.0 + (8.0 if k == 3 else 0.0)) for k in range(8)]
    video = _drawn_video(tmp_path / "bump.avi", centres)
    cal = calibrate([[0, 240], [320, 240], [320, 0], [0, 0]], [[0, 0], [0.32, 0], [0.32, 0.24], [0, 0.24]],
                    (321, 241))  # 1 mm a pixel, v down
    with pytest.raises(ValueError, match="calibration is for a 321 × 241 px image but bump.avi is 320 × 240"):
        track(video, cal)
    cal = calibrate([[0, 239], [319, 239], [319, 0], [0, 0]], [[0, 0], [0.319, 0], [0.319, 0.239], [0, 0.239]],
                    (320, 240))
    path = track(video, cal)
    (x0, y0), (x1, y1) = path.ends
    # by hand: the distance of the bumped point from the line through the ends, 8 px = 8 mm
    assert path.max_deviation == pytest.approx(8e-3, abs=0.2e-3)
    assert path.length == pytest.approx(np.hypot(x1 - x0, y1 - y0))
    assert path.max_deviation_percent == pytest.approx(100 * path.max_deviation / 0.14, rel=0.01)


def test_reader_decodes_an_h264_mp4(tmp_path, small_video):
    out = tmp_path / "phone.mp4"
    subprocess.run([imageio_ffmpeg.get_ffmpeg_exe(), "-y", "-loglevel", "error", "-i", str(small_video.path),
                    "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "18", str(out)], check=True)
    with VideoReader(out) as reader:
        assert reader.codec == "h264" and reader.size == (480, 270) and reader.fps == pytest.approx(10.0)
        assert sum(1 for _ in reader) == small_video.t.size
    tracked = track(out, small_video.calibration, small_video.marker_color)
    err = small_video.measured(tracked)
    assert tracked.n_lost == 0 and err.rms <= 4 * VIDEO_RMS_MAX  # 480 × 270: a pixel is 2.7 mm here


def _zero_frames(path):
    cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), 30, (64, 48)).release()
    return path


def _unknown_codec(path):
    w = cv2.VideoWriter(str(path.with_suffix(".mjpg.avi")), cv2.VideoWriter_fourcc(*"MJPG"), 30, (64, 48))
    for k in range(3):
        w.write(np.full((48, 64, 3), 40 * k, np.uint8))
    w.release()
    path.write_bytes(path.with_suffix(".mjpg.avi").read_bytes().replace(b"MJPG", b"ZZZZ"))
    return path


@pytest.mark.parametrize("name, make, message", [
    ("notes.mp4", lambda p: p.write_text("time,x\n0,1\n"), r"notes\.mp4 is not a video; give an mp4 or avi file"),
    ("odd.avi", _unknown_codec, r"odd\.avi: its video codec 'ZZZZ' cannot be decoded here; re-encode it as H\.264"),
    ("empty.mp4", _zero_frames, r"empty\.mp4 has zero frames; record or export the video again"),
    ("missing.mp4", lambda p: None, r"missing\.mp4: no such file; give the path of an mp4 or avi video"),
], ids=["not-a-video", "unknown-codec", "zero-frames", "missing"])
def test_bad_files_give_one_line_naming_the_file(tmp_path, name, make, message):
    path = tmp_path / name
    make(path)
    with pytest.raises(ValueError, match=message) as err:
        VideoReader(path)
    assert "\n" not in str(err.value)


def test_marker_never_found(small_video):
    with pytest.raises(ValueError, match=r"small\.mp4: the marker \(colour #2040ff\) was found in none of its 16 "
                                         "frames; pick the marker's colour from the video"):
        track(small_video.path, small_video.calibration, "#2040ff")
    with pytest.raises(ValueError, match="marker_color must be a saturated colour"):
        track(small_video.path, small_video.calibration, "#808080")


def test_csv_is_written_whole_or_not_at_all(tmp_path, small_video, monkeypatch):
    tracked = track(small_video.path, small_video.calibration)
    out = tmp_path / "path.csv"
    out.write_text("old\n")

    def fail(*_):
        raise OSError("disk full")

    monkeypatch.setattr("cdpr.video.tracking.os.replace", fail)
    with pytest.raises(OSError, match="disk full"):
        tracked.csv(out)
    assert out.read_text() == "old\n" and sorted(p.name for p in tmp_path.iterdir()) == ["path.csv"]
    monkeypatch.undo()
    text = tracked.csv(out)
    lines = out.read_text().splitlines()
    assert text == out.read_text() == tracked.csv()
    notes, rows = [ln for ln in lines if ln.startswith("#")], [ln for ln in lines if not ln.startswith("#")]
    assert lines[:len(notes)] == notes and len(notes) == 5  # the four calibration points and the lens, first
    assert rows[0] == "time_s,x_m,y_m,u_px,v_px,quality,reason" and len(rows) == 1 + tracked.n_frames
    assert float(rows[3].split(",")[1]) == pytest.approx(tracked.x[2], abs=1e-6)
    with pytest.raises(ValueError, match="out: the folder .* does not exist"):
        tracked.csv(tmp_path / "nowhere" / "path.csv")


# --- the test scenes of the gates (no false locks): labelled synthetic videos with their truth -----------------------
# 960 × 540 at 10 fps (a pixel is about 1.5 mm on the frame here), an orange marker (the hue of skin); each scene
# with the frames where the marker is hidden (by more than half: the renderer's own count of the disc's points
# covered or outside the picture) and the frames where it is wholly visible.

SCENE_CAMERA = dict(width=960, height=540, fps=10)
ORANGE = "#ff7f0e"
FALSE_OK_MM = 3.0  # an "ok" frame farther than this from the truth is a false lock (2 px here)


def _there_and_back(move):
    """The move followed by itself backwards (the marker goes out and comes back)."""
    t = np.r_[move.t, move.t[-1] + (move.t[-1] - move.t[::-1])[1:]]
    return dataclasses.replace(move, t=t, q_motor=np.c_[move.q_motor, move.q_motor[:, -2::-1]])


SCENES = {
    "hand": (dict(hand=(4, 12)), 6),
    "decoy": (dict(decoy=True), 0),
    "hand-and-decoy": (dict(hand=(4, 12), decoy=True), 6),
    "leaves-the-picture": (dict(framing=(0.0, 0.0, 0.55, 1.0)), 59),
    "flicker": (dict(flicker=0.1), 0),
    "h264-crf28": (dict(crf=28), 0),
}


@pytest.mark.parametrize("scene", list(SCENES))
def test_no_false_locks_in_the_test_scenes(tmp_path, robot, simulated_moves, scene):
    additions, n_hidden = SCENES[scene]  # what the scene adds to the camera's picture
    move, duration = simulated_moves["horizontal"], 2.5
    if "framing" in additions:
        move, duration = _there_and_back(move), None
    video = render_move(tmp_path / f"{scene}.mp4", robot, move, Camera(**SCENE_CAMERA, **additions),
                        marker_color=ORANGE, duration=duration)
    tracked = track(video.path, video.calibration, video.marker_color)
    quality = np.array(tracked.quality)
    hidden = video.hidden > 0.5
    assert hidden.sum() == n_hidden
    assert (quality[hidden] == "lost").all() and np.isnan(tracked.x[hidden]).all()  # every hidden frame lost
    err = np.hypot(tracked.x - video.x, tracked.y - video.y)
    ok = quality == "ok"
    assert not (ok & (err > FALSE_OK_MM * 1e-3)).any()  # no false "ok"
    seen = video.visible & tracked.found
    assert seen.sum() == video.visible.sum() >= 18  # every visible frame found again, after the loss too
    assert np.sqrt(np.mean(err[seen] ** 2)) <= 2 * VIDEO_RMS_MAX and err[seen].max() <= 2 * VIDEO_WORST_MAX


def test_lost_frames_say_why(tmp_path, robot, simulated_moves):
    video = render_move(tmp_path / "why.mp4", robot, simulated_moves["horizontal"],
                        Camera(**SCENE_CAMERA, hand=(4, 12), decoy=True), marker_color=ORANGE, duration=1.5)
    reasons = track(video.path, video.calibration, video.marker_color).reasons
    covered = [r for r, h in zip(reasons, video.hidden, strict=True) if h == 1.0]
    assert covered and all(r.startswith("marker hidden") for r in covered)
    # the decoy, a rectangle of the marker's colour 9 × its area (8 × as seen), is named and refused
    assert any(re.search(r"is an object of the marker's colour, [789]× its area", r) for r in covered), covered
    hand = render_move(tmp_path / "hand.mp4", robot, simulated_moves["horizontal"],
                       Camera(**SCENE_CAMERA, hand=(4, 12)), marker_color=ORANGE, duration=1.5)
    reasons = track(hand.path, hand.calibration, hand.marker_color).reasons
    # the hand has the orange marker's hue but a third of its colour score: refused by its colour
    assert any("an object of another colour where it should be" in r and "0.3× the marker's" in r for r in reasons)


def test_detect_marker_and_its_colour_from_a_click(tmp_path):
    img = np.full((120, 160, 3), 128, np.uint8)
    cv2.rectangle(img, (10, 10), (50, 30), (14, 127, 255), -1)  # an orange rectangle 41 × 21 px: not round
    cv2.circle(img, (100 * 16, 70 * 16), 8 * 16, (14, 127, 255), -1, cv2.LINE_AA, 4)  # the marker, radius 8 px
    u, v, area = detect_marker(img, "#ff7f0e")
    assert (u, v) == pytest.approx((100.0, 70.0), abs=0.05)
    assert area == pytest.approx(np.pi * 8 ** 2, rel=0.1)
    assert detect_marker(img, "#1ec83c") is None
    assert marker_color_at(img, 100, 70) == "#ff7f0e" and marker_color_at(img, 0, 0, radius=0) == "#808080"
    with pytest.raises(ValueError, match=r"the click \(200, 70\) px lies outside the 160 × 120 px image"):
        marker_color_at(img, 200, 70)


def test_frame_by_index(tmp_path, small_video):
    with VideoReader(small_video.path) as reader:
        frames = list(reader)
    with VideoReader(small_video.path) as reader:
        assert np.array_equal(reader.frame(7), frames[7]) and np.array_equal(reader.frame(0), frames[0])
        assert np.array_equal(reader.frame(15), frames[15]) and np.array_equal(reader.frame(3), frames[3])
        with pytest.raises(ValueError, match=r"index must be a frame number from 0 to 15 \(small\.mp4 has 16 frames\), "
                                             "got 16"):
            reader.frame(16)


def test_tracked_path_keeps_its_calibration(small_video):
    tracked = track(small_video.path, small_video.calibration, small_video.marker_color)
    assert tracked.calibration is not None
    x, y = tracked.calibration.to_frame(tracked.u, tracked.v)
    assert np.array_equal(x, tracked.x) and np.array_equal(y, tracked.y)
