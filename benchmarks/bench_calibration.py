"""Calibrating on the first frame (``cdpr.video.marks``, ``cdpr.video.lens``) at the paper's full size, 1920 × 1080.

The video is synthetic (labelled, seeded): the default camera (tilted 12°, panned 8°) through a lens whose barrel
distortion is 6 % of the radius at the image's corners, as a phone's wide lens; its first frame as the renderer
writes it (mp4v) and after an H.264 round trip at crf 23 (imageio-ffmpeg's ffmpeg, libx264).

1. Speed: snapping the four corners and the lens estimate on the first frame (:func:`cdpr.video.calibrate_on_frame`
   with ``--lens auto``: snap, estimate, calibrate, re-centre the discs, estimate and calibrate again):
   target <= 2 s.
2. Accuracy of the calibration alone: the four corners typed as whole pixels up to 1.5 px off (``DRAWS`` seeded
   draws), calibrated four ways; the error is the distance between a frame point and where the calibration maps
   its true pixel (the projection through the true camera and lens), over the frame's working area (the
   effector's centre: the frame inset by half the effector), as RMS and worst (mm). The tracked path's error adds
   the marker's own (about 0.1 mm, benchmarks/bench_video.py). Target for the whole measurement: <= 0.5 mm RMS,
   <= 1.5 mm worst.
3. The whole measurement: 2 s of the paper's horizontal move at 60 fps through that lens (mp4v, and re-encoded as
   H.264 crf 23), tracked with the calibration of 2. from one draw of typed corners, against the truth; and the
   largest deviation with its uncertainty from ±1 px (and ±0.2 px, what snapping leaves) on each point.

Run: ``python benchmarks/bench_calibration.py [--draws 20]``.
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import cv2
import imageio_ffmpeg
import numpy as np

import cdpr
from cdpr.video import (
    Camera,
    calibrate,
    calibrate_on_frame,
    frame_corners,
    render_move,
    track,
)

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from video_frames import CORNER_K1, corner_camera, h264  # noqa: E402  (the tests' phone lens and H.264 round trip)

SPEED_TARGET_S = 2.0
RMS_TARGET, WORST_TARGET = 0.5e-3, 1.5e-3  # m


def _truth_grid(robot: cdpr.Robot, camera: Camera) -> tuple[np.ndarray, np.ndarray]:
    """Frame points over the working area (m) and their true pixels (px)."""
    ex, ey = robot.effector_width / 2, robot.effector_height / 2
    xs, ys = np.meshgrid(np.linspace(ex, robot.frame_width - ex, 25), np.linspace(ey, robot.frame_height - ey, 9))
    grid = np.stack([xs.ravel(), ys.ravel()], axis=-1)
    h, _ = camera.plane_homography(robot)
    ideal = np.c_[grid, np.ones(len(grid))] @ h.T
    return grid, np.stack(camera.lens(robot).distort(ideal[:, 0] / ideal[:, 2], ideal[:, 1] / ideal[:, 2]), axis=-1)


def _error(cal: cdpr.video.PlaneCalibration, grid: np.ndarray, truth: np.ndarray) -> tuple[float, float]:
    d = np.hypot(*(np.stack(cal.to_frame(*truth.T), axis=-1) - grid).T)
    return float(np.sqrt(np.mean(d * d))), float(d.max())


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--draws", type=int, default=20, help="seeded draws of the typed corners")
    args = parser.parse_args()
    robot = cdpr.table1_robot()
    camera = corner_camera(1920, 1080)
    move = cdpr.simulate_paper_moves(robot)["horizontal"]
    with tempfile.TemporaryDirectory() as tmp:
        video = render_move(Path(tmp) / "first.mp4", robot, move, camera, duration=0.0, seed=5)
        cap = cv2.VideoCapture(str(video.path))
        ok, frame = cap.read()
        cap.release()
        ok_all = _calibration(robot, camera, video, frame, args.draws)
        ok_all &= _tracked(robot, camera, move, Path(tmp))
    return 0 if ok_all else 1


def _calibration(robot: cdpr.Robot, camera: Camera, video: cdpr.video.SyntheticVideo, frame: np.ndarray,
                 draws: int) -> bool:
    images = {"mp4v": frame, "h264 crf 23": h264(frame)}
    corners = frame_corners(robot)
    grid, truth = _truth_grid(robot, camera)
    true_lens = camera.lens(robot)
    rng = np.random.default_rng(0)
    typed = [np.round(video.pixels + rng.uniform(-1.5, 1.5, (4, 2))) for _ in range(draws)]

    print("1. Snapping the four corners and the lens estimate on a 1920 × 1080 first frame (calibrate_on_frame, "
          "--lens auto)")
    ok_all = True
    for name, image in images.items():
        times = []
        for pix in typed[:5]:
            t0 = time.perf_counter()
            calibrate_on_frame(image, pix, corners)
            times.append(time.perf_counter() - t0)
        t = float(np.median(times))
        ok_all &= t <= SPEED_TARGET_S
        verdict = "ok" if t <= SPEED_TARGET_S else "SLOW"
        print(f"   {name}: {t:.3f} s (median of 5; target <= {SPEED_TARGET_S:g} s) {verdict}")

    print(f"\n2. Calibration error over the working area, corners typed as whole pixels up to 1.5 px off "
          f"({draws} draws), lens 6 % barrel at the corners")
    for name, image in images.items():
        rows: dict[str, list[tuple[float, float]]] = {"typed, no lens": [], "typed, true lens": [],
                                                      "snapped, no lens": [], "snapped, --lens auto": []}
        snap_px, lens_k1 = [], []
        for pix in typed:
            rows["typed, no lens"].append(_error(calibrate(pix, corners, (1920, 1080)), grid, truth))
            rows["typed, true lens"].append(_error(calibrate(pix, corners, (1920, 1080), true_lens), grid, truth))
            rows["snapped, no lens"].append(_error(calibrate_on_frame(image, pix, corners, "none"), grid,
                                                   truth))
            fc = calibrate_on_frame(image, pix, corners)
            rows["snapped, --lens auto"].append(_error(fc, grid, truth))
            snap_px.append(np.hypot(*(fc.pixels - video.pixels).T))
            lens_k1.append(fc.lens.k1 if fc.lens is not None else math.nan)
        print(f"   {name}:")
        for label, errs in rows.items():
            e = np.array(errs)
            print(f"     {label:22s} RMS {1e3 * e[:, 0].mean():.3f} mm (worst draw {1e3 * e[:, 0].max():.3f}), "
                  f"worst point {1e3 * e[:, 1].max():.3f} mm")
        s = np.array(snap_px)
        print(f"     snapped corners vs truth: mean {s.mean():.3f} px, worst {s.max():.3f} px (per corner worst "
              f"{np.round(s.max(axis=0), 3).tolist()}); lens k1 at the corners {np.nanmean(lens_k1):.4f} "
              f"± {np.nanstd(lens_k1):.4f} (true {CORNER_K1})")
        e = np.array(rows["snapped, --lens auto"])
        good = e[:, 0].mean() <= RMS_TARGET and e[:, 1].max() <= WORST_TARGET
        ok_all &= good
        print(f"     target (whole measurement <= {1e3 * RMS_TARGET:g} mm RMS, <= {1e3 * WORST_TARGET:g} mm worst): "
              f"{'within reach' if good else 'MISSED by the calibration alone'}")
    return ok_all


def _tracked(robot: cdpr.Robot, camera: Camera, move: cdpr.motion.MoveResult, folder: Path) -> bool:
    print("\n3. The tracked path: 2 s of the horizontal move at 60 fps, corners typed up to 1.5 px off, snapped, "
          "--lens auto")
    video = render_move(folder / "move.mp4", robot, move, camera, duration=2.0, seed=6)
    coded = folder / "move_h264.mp4"
    subprocess.run([imageio_ffmpeg.get_ffmpeg_exe(), "-loglevel", "error", "-y", "-i", str(video.path), "-c:v",
                    "libx264", "-crf", "23", "-pix_fmt", "yuv420p", str(coded)], check=True)
    typed = np.round(video.pixels + np.random.default_rng(1).uniform(-1.5, 1.5, (4, 2)))
    ok_all = True
    for name, path in (("mp4v", video.path), ("h264 crf 23", coded)):
        with cdpr.video.VideoReader(path) as reader:
            first = reader.first_frame
        fc = calibrate_on_frame(first, typed, frame_corners(robot))
        tracked = track(path, fc, video.marker_color)
        err = video.measured(tracked)
        good = err.rms <= RMS_TARGET and err.worst <= WORST_TARGET
        ok_all &= good
        print(f"   {name}: {1e3 * err.rms:.3f} mm RMS, {1e3 * err.worst:.3f} mm worst over "
              f"{int(tracked.found.sum())} frames ({tracked.n_lost} lost): {'ok' if good else 'MISSED'}; "
              f"{fc.lens_message}")
        for px in (1.0, 0.2):
            print(f"     ±{px:g} px on each point: {tracked.with_uncertainty(px).deviation_line}")
    return ok_all


if __name__ == "__main__":
    sys.exit(main())
