"""cdpr.video: the homography against OpenCV and a hand-solved case, the tracker against the truth its synthetic
video was rendered from (never against another tracking), the reader on H.264, and every bad input.

Scaling of the accuracy test: the paper's three loaded moves are rendered at the full 1920 × 1080 with the
camera's own 1/120 s exposure, but at 8 frames per second instead of 60 and only the first 2.5 s (the move and
the start of the settling): the same pixels, blur and noise per frame, a seventh of the frames. The full 60 fps
run is benchmarks/bench_video.py.
"""

from __future__ import annotations

import subprocess

import cv2
import imageio_ffmpeg
import numpy as np
import pytest

import cdpr
from cdpr.cli import main
from cdpr.video import (
    Camera,
    Lens,
    VideoReader,
    calibrate,
    error_study,
    frame_corners,
    homography,
    measure_move,
    path_error,
    render_move,
    track,
    write_csv,
)

ROBOT = cdpr.table1_robot()
RMS_MAX, WORST_MAX = 0.5e-3, 1.5e-3  # m, the accuracy
SMALL = Camera(width=480, height=270, fps=10)


@pytest.fixture(scope="module")
def loaded():
    return cdpr.simulate_paper_moves(ROBOT)


@pytest.fixture(scope="module")
def small_video(tmp_path_factory, loaded):
    """A short, small synthetic video of the horizontal move (and its truth)."""
    return render_move(tmp_path_factory.mktemp("video") / "small.mp4", ROBOT, loaded["horizontal"], SMALL,
                       duration=1.5)


# ------------------------------------------------------------------ homography
def _apply(h, pts):
    p = np.c_[pts, np.ones(len(pts))] @ h.T
    return p[:, :2] / p[:, 2:]


def test_homography_hand_solved_scale_and_shift():
    # pixels (0, 0)..(100, 50) onto (1, 2)..(3, 3): x = 1 + u/50, y = 2 + v/50 by hand
    h = homography([[0, 0], [100, 0], [100, 50], [0, 50]], [[1, 2], [3, 2], [3, 3], [1, 3]])
    assert h == pytest.approx(np.array([[0.02, 0, 1], [0, 0.02, 2], [0, 0, 1]]), abs=1e-12)


def test_homography_hand_solved_projective():
    # the unit square onto (0, 0), (1, 0), (2, 2), (0, 1). By symmetry x = a u / (g u + g v + 1), y = a v / (...);
    # (1, 0) → (1, 0) gives a = g + 1, (1, 1) → (2, 2) gives a = 2 (2 g + 1): g = -1/3, a = 2/3.
    h = homography([[0, 0], [1, 0], [1, 1], [0, 1]], [[0, 0], [1, 0], [2, 2], [0, 1]])
    assert h == pytest.approx(np.array([[2 / 3, 0, 0], [0, 2 / 3, 0], [-1 / 3, -1 / 3, 1]]), abs=1e-12)
    assert _apply(h, np.array([[0.5, 0.5]]))[0] == pytest.approx([0.5, 0.5])  # (1/3) / (2/3)


@pytest.mark.parametrize("n", [4, 9])
def test_homography_matches_opencv_find_homography(n):
    rng = np.random.default_rng(n)
    pixels = rng.uniform([100, 80], [1800, 1000], (n, 2))
    true = np.array([[8e-4, 1e-5, -0.05], [-2e-5, -7e-4, 0.8], [1e-5, 2e-5, 1.0]])
    points = _apply(true, pixels)
    ours = homography(pixels, points)
    ref, _ = cv2.findHomography(pixels, points, 0)
    grid = np.stack(np.meshgrid(np.linspace(0, 1919, 7), np.linspace(0, 1079, 5)), axis=-1).reshape(-1, 2)
    assert _apply(ours, grid) == pytest.approx(_apply(ref, grid), abs=1e-6)  # OpenCV's own precision, µm
    assert ours == pytest.approx(true, rel=1e-9, abs=1e-14)


def test_homography_least_squares_matches_opencv_with_noise():
    rng = np.random.default_rng(3)
    pixels = rng.uniform(0, 1000, (12, 2))
    points = pixels * 1e-3 + rng.normal(0, 1e-5, (12, 2))
    ref, _ = cv2.findHomography(pixels, points, 0)
    assert _apply(homography(pixels, points), pixels) == pytest.approx(_apply(ref, pixels), abs=2e-6)


def test_lens_distortion_matches_opencv_project_points():
    lens = Lens(1500.0, (960.0, 540.0), -0.04)
    rng = np.random.default_rng(0)
    obj = np.c_[rng.uniform(-0.5, 0.5, (20, 2)), np.ones(20)]  # points at depth 1
    ref, _ = cv2.projectPoints(obj, np.zeros(3), np.zeros(3), lens.matrix, lens.coefficients)
    ideal = 1500.0 * obj[:, :2] + [960.0, 540.0]
    assert np.stack(lens.distort(*ideal.T), axis=-1) == pytest.approx(ref[:, 0], abs=1e-9)
    assert np.stack(lens.undistort(*ref[:, 0].T), axis=-1) == pytest.approx(ideal, abs=1e-6)


@pytest.mark.parametrize("pixels", [
    [[0, 0], [10, 10], [20, 20], [30, 5]],  # three on the diagonal
    [[0, 0], [10, 0], [20, 0], [30, 0]],  # all on one line
])
def test_collinear_points_are_refused(pixels):
    with pytest.raises(ValueError, match="pixels are collinear"):
        calibrate(pixels, frame_corners(ROBOT), (640, 480))


def test_out_of_image_points_are_refused():
    with pytest.raises(ValueError, match=r"pixels must lie inside the 640 × 480 px image.*\(700.0, 10.0\)"):
        calibrate([[0, 0], [700, 10], [600, 400], [5, 400]], frame_corners(ROBOT), (640, 480))


def test_too_few_points_are_refused():
    with pytest.raises(ValueError, match=r"pixels must be at least 4 points.*\(3, 2\)"):
        homography([[0, 0], [1, 0], [1, 1]], [[0, 0], [1, 0], [1, 1]])


def test_calibration_maps_the_corners_and_back():
    pixels = np.array([[100.0, 400], [540, 420], [560, 80], [80, 60]])
    cal = calibrate(pixels, frame_corners(ROBOT), (640, 480))
    assert np.stack(cal.to_frame(*pixels.T), axis=-1) == pytest.approx(frame_corners(ROBOT), abs=1e-12)
    assert np.stack(cal.to_pixels(*frame_corners(ROBOT).T), axis=-1) == pytest.approx(pixels, abs=1e-9)


# ------------------------------------------------------------- a drawn video
def _drawn_video(path, centres, size=(320, 240), fps=25.0, hide=None):
    """An MJPG avi (quality 100) of a green disc (radius 9 px) drawn anti-aliased at ``centres`` (px; None: no
    disc); in frame ``hide`` a grey card covers the disc's left half."""
    w = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), fps, size)
    w.set(cv2.VIDEOWRITER_PROP_QUALITY, 100)
    for c in centres:
        img = np.full((size[1], size[0], 3), 128, np.uint8)
        if c is not None:
            cv2.circle(img, tuple(int(round(v * 16)) for v in c), 9 * 16, (60, 200, 30), -1, cv2.LINE_AA, 4)
        if hide is not None and len(centres) > hide and c is centres[hide]:
            cv2.rectangle(img, (int(c[0]) - 12, int(c[1]) - 12), (int(c[0]), int(c[1]) + 12), (110, 110, 110), -1)
        w.write(img)
    w.release()
    return path


def test_sub_pixel_centres_and_lost_frames_never_interpolated(tmp_path):
    centres = [(100.0 + 3.37 * k, 120.0 + 1.21 * k) for k in range(12)]
    centres[4] = centres[5] = None
    video = _drawn_video(tmp_path / "drawn.avi", centres)
    cal = calibrate([[0, 239], [319, 239], [319, 0], [0, 0]], frame_corners(ROBOT), (320, 240))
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


def test_a_half_hidden_marker_is_flagged_partial(tmp_path):
    centres = [(100.0 + 2 * k, 120.0) for k in range(8)]
    video = _drawn_video(tmp_path / "hidden.avi", centres, hide=7)
    cal = calibrate([[0, 239], [319, 239], [319, 0], [0, 0]], frame_corners(ROBOT), (320, 240))
    path = track(video, cal)
    assert path.quality == ("ok",) * 7 + ("partial",) and path.n_lost == 0
    assert "of its usual" in path.reasons[7] and "occluded" in path.reasons[7]
    assert np.isfinite(path.x[7])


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


# ---------------------------------------------------------------- accuracy
@pytest.mark.parametrize("name", ["horizontal", "diagonal", "vertical"])
def test_tracked_paper_moves_within_half_a_millimetre(tmp_path, loaded, name):
    m = measure_move(tmp_path / f"{name}.mp4", ROBOT, loaded[name], Camera(fps=8), duration=2.5, seed=1)
    assert m.video.t.size == 21 and m.tracked.n_lost == 0
    # the truth is the simulation's true pose (not the encoders' path): the start point, within its motion over
    # the first exposure
    assert (m.video.x[0], m.video.y[0]) == pytest.approx(loaded[name].start, abs=1e-6)
    err = np.hypot(m.tracked.x - m.video.x, m.tracked.y - m.video.y)
    assert np.sqrt(np.mean(err ** 2)) <= RMS_MAX and err.max() <= WORST_MAX, err
    assert m.error.rms == pytest.approx(np.sqrt(np.mean(err ** 2)))


def test_rendering_is_seeded(tmp_path, loaded):
    a = render_move(tmp_path / "a.mp4", ROBOT, loaded["vertical"], SMALL, seed=5, duration=0.3)
    b = render_move(tmp_path / "b.mp4", ROBOT, loaded["vertical"], SMALL, seed=5, duration=0.3)
    c = render_move(tmp_path / "c.mp4", ROBOT, loaded["vertical"], SMALL, seed=6, duration=0.3)
    assert a.path.read_bytes() == b.path.read_bytes() != c.path.read_bytes()
    assert "SYNTHETIC" in a.label and not list(tmp_path.glob(".*partial*"))


def test_error_study_grows_as_the_resolution_drops(loaded):
    study = error_study("height", [270, 1080], ROBOT, loaded["horizontal"], Camera(fps=5), duration=1.5)
    assert study.unit == "px" and study.values.tolist() == [270, 1080]
    assert study.pixel[0] == pytest.approx(4 * study.pixel[1], rel=0.01)  # a pixel 4 × wider at a 4 × lower height
    assert study.rms[0] > study.rms[1]
    with pytest.raises(ValueError, match="parameter must be one of"):
        error_study("zoom", [1], ROBOT, loaded["horizontal"])


# ------------------------------------------------------------------ H.264
def test_reader_decodes_an_h264_mp4(tmp_path, small_video):
    out = tmp_path / "phone.mp4"
    subprocess.run([imageio_ffmpeg.get_ffmpeg_exe(), "-y", "-loglevel", "error", "-i", str(small_video.path),
                    "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "18", str(out)], check=True)
    with VideoReader(out) as reader:
        assert reader.codec == "h264" and reader.size == (480, 270) and reader.fps == pytest.approx(10.0)
        assert sum(1 for _ in reader) == small_video.t.size
    tracked = track(out, small_video.calibration, small_video.colour)
    err = path_error(tracked, small_video.t, small_video.x, small_video.y)
    assert err.n_lost == 0 and err.rms <= 4 * RMS_MAX  # 480 × 270: a pixel is 2.7 mm here


# --------------------------------------------------------------- bad input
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
    with pytest.raises(ValueError, match="colour must be a saturated colour"):
        track(small_video.path, small_video.calibration, "#808080")


def test_csv_is_written_whole_or_not_at_all(tmp_path, small_video, monkeypatch):
    tracked = track(small_video.path, small_video.calibration)
    out = tmp_path / "path.csv"
    out.write_text("old\n")

    def fail(*_):
        raise OSError("disk full")

    monkeypatch.setattr("cdpr.video.tracking.os.replace", fail)
    with pytest.raises(OSError, match="disk full"):
        write_csv(tracked, out)
    assert out.read_text() == "old\n" and sorted(p.name for p in tmp_path.iterdir()) == ["path.csv"]
    monkeypatch.undo()
    write_csv(tracked, out)
    rows = out.read_text().splitlines()
    assert rows[0] == "time_s,x_m,y_m,u_px,v_px,quality,reason" and len(rows) == 1 + tracked.n_frames
    assert float(rows[3].split(",")[1]) == pytest.approx(tracked.x[2], abs=1e-6)
    with pytest.raises(ValueError, match="out: the folder .* does not exist"):
        write_csv(tracked, tmp_path / "nowhere" / "path.csv")


# ------------------------------------------------------------ command line
def _points(video):
    return [f"{c:.4f}" for c in video.pixels.ravel()]


def test_cli_track_writes_the_csv_and_reports_progress(tmp_path, small_video, capsys):
    out = tmp_path / "path.csv"
    assert main(["track", str(small_video.path), "--points", *_points(small_video), "--out", str(out)]) == 0
    captured = capsys.readouterr()
    assert "cdpr track: 16/16 frames" in captured.err
    ref = track(small_video.path, calibrate(small_video.pixels.round(4), frame_corners(ROBOT), (480, 270)))
    assert f"{1e3 * ref.max_deviation:.3f} mm" in captured.out
    assert len(out.read_text().splitlines()) == 17


@pytest.mark.parametrize("points, message", [
    (["1", "1", "2", "2", "3", "3", "4", "4"], "pixels are collinear"),
    (["1", "1", "900", "2", "300", "200", "4", "200"], "pixels must lie inside the 480 × 270 px image"),
])
def test_cli_track_bad_points_exit_2_and_write_nothing(tmp_path, small_video, capsys, points, message):
    out = tmp_path / "path.csv"
    assert main(["track", str(small_video.path), "--points", *points, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and not out.exists()


def test_cli_track_marker_never_found_writes_nothing(tmp_path, small_video, capsys):
    out = tmp_path / "path.csv"
    assert main(["track", str(small_video.path), "--points", *_points(small_video), "--out", str(out),
                 "--colour", "#2040ff"]) == 2
    assert "was found in none of its 16 frames" in capsys.readouterr().err and not out.exists()


# ---------------------------------------------------------------- explorer
def test_explorer_tracks_an_upload_and_keeps_it_on_a_broken_one(small_video):
    from cdpr.explorers import VideoApp

    app = VideoApp()
    assert app.error == "" and app.numbers["lost"] == 0 and "SYNTHETIC" in app.output.value
    for (u, v), (pu, pv) in zip(app.points, small_video.pixels.round(2), strict=True):
        u.value, v.value = float(pu), float(pv)
    assert app.load_video(small_video.path.read_bytes(), "mine.mp4")
    ref = track(small_video.path, calibrate(small_video.pixels.round(2), frame_corners(ROBOT), (480, 270)))
    assert app.numbers["max_deviation"] == pytest.approx(1e3 * ref.max_deviation, rel=1e-12)
    assert app.numbers["frames"] == ref.n_frames and "SYNTHETIC" not in app.output.value
    assert not app.load_video(b"not a video", "notes.mp4")
    assert "notes.mp4 is not a video" in app.upload_message.value and "Traceback" not in app.upload_message.value
    assert app.numbers["max_deviation"] == pytest.approx(1e3 * ref.max_deviation, rel=1e-12)
    app.points[0][0].value = 5000.0
    app.track_button.click()
    assert "pixels must lie inside the 480 × 270 px image" in app.output.value and app.result is None
