"""The video measurement (chapter 4, ``cdpr.video``) at the paper's full size: 1920 × 1080 at 60 fps.

1. Rendering a 2 s synthetic move (121 frames): target < 10 s.
2. Tracking that video with the gates against false locks and the region of interest that follows the marker:
   target ≥ 60 frames/s (real time).
3. Accuracy at full size: the paper's three loaded moves, 5 s each at 60 fps, tracked against the truth they were
   rendered from (the tests check the same at 8 fps): target ≤ 0.5 mm RMS, ≤ 1.5 mm worst.
4. The test scenes of the gates at full size (2 s at 1080p60, an orange marker; the tests run them at 960 × 540 and
   10 fps): a hand crossing the marker, a second object of its colour, a framing the marker leaves and comes back
   into, light flickering ±10 %, H.264 at crf 28, and all of a phone's at once (H.264 crf 23, flicker, the hand).
   Per scene: the frames hidden (more than half the marker) and how many of them were lost (target: all), the false
   "ok" frames (more than 3 mm off; target 0), and the RMS and worst error over the visible frames (target ≤ 0.5 mm
   RMS, ≤ 1.5 mm worst), with the tracking rate.
5. The headline, a phone on a tripod measured as a person does (as tests/test_phone_video.py at 960 × 540 and
   10 fps): 2 s of each loaded move at 1080p60 through a lens whose barrel distortion is 6 % of the radius at the
   image's corners, H.264 crf 23, flicker ±10 %, a hand crossing the orange marker; the four corners typed as whole
   pixels 1 to 1.5 px off, snapped, the lens estimated from the frame (``calibrate_on_frame(lens="auto")``). Per
   move: hidden frames lost (target: all), false "ok" (target 0), RMS and worst error over the visible frames
   (target <= 0.5 mm RMS, <= 1.5 mm worst). The speed of snapping and the lens estimate (target <= 2 s) is
   benchmarks/bench_calibration.py's first line.
6. Memory: tracking a long video (``--minutes``, default 5; a 10 s video looped by imageio-ffmpeg's ffmpeg, no
   re-encoding) in a fresh process, against a 10 s one: peak resident memory flat in the length, target < 500 MB.

Run: ``python benchmarks/bench_video.py [--minutes 5]``. Each time is printed as wall-clock and as the process's
CPU time (all threads), which is what the target means on a machine shared with other work.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import imageio_ffmpeg
import numpy as np

import cdpr
from cdpr.video import (
    Camera,
    VideoReader,
    calibrate_on_frame,
    frame_corners,
    measure_move,
    render_move,
    track,
)

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from video_frames import corner_camera, typed_corners  # noqa: E402  (the tests' phone camera and typed corners)

RENDER_TARGET_S = 10.0
TRACK_TARGET_FPS = 60.0
RMS_TARGET, WORST_TARGET = 0.5e-3, 1.5e-3  # m
MEMORY_TARGET_MB = 500.0
FALSE_OK_M = 3e-3  # an "ok" frame farther than this from the truth is a false lock
SCENES = {  # what each scene adds to the camera's picture; 2 s at 60 fps: 121 frames
    "hand": dict(hand=(40, 64)),
    "second object": dict(decoy=True),
    "leaves the picture": dict(framing=(0.0, 0.0, 0.55, 1.0)),
    "flicker ±10 %": dict(flicker=0.1),
    "H.264 crf 28": dict(crf=28),
    "phone (crf 23, flicker, hand)": dict(crf=23, flicker=0.1, hand=(40, 64)),
}

_CHILD = """
import json, resource, sys, time
import numpy as np
import cdpr
from cdpr.video import calibrate, frame_corners, track
pixels = np.array(json.loads(sys.argv[2]))
cal = calibrate(pixels, frame_corners(cdpr.table1_robot()), (1920, 1080), cdpr.video.Camera().lens(cdpr.table1_robot()))
t0 = time.perf_counter()
path = track(sys.argv[1], cal)
print(json.dumps({"frames": path.n_frames, "seconds": time.perf_counter() - t0,
                  "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}))
"""


def _tracked_in_child(video: Path, pixels) -> dict:
    out = subprocess.run([sys.executable, "-c", _CHILD, str(video), json.dumps(pixels.tolist())],
                         capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def _there_and_back(move, seconds: float = 2.5):
    """The move's first ``seconds`` followed by themselves backwards (the marker goes out of the framing and comes
    back)."""
    keep = move.t <= seconds
    t, q = move.t[keep], move.q_motor[:, keep]
    return dataclasses.replace(move, t=np.r_[t, t[-1] + (t[-1] - t[::-1])[1:]], q_motor=np.c_[q, q[:, -2::-1]])


def _verdict(label: str, video, tracked, fps: float) -> str:
    """One line on ``tracked`` against ``video``'s truth: hidden frames lost, false "ok", the visible frames' error."""
    q = np.array(tracked.quality)
    err = np.hypot(tracked.x - video.x, tracked.y - video.y)
    hidden, seen = video.hidden > 0.5, video.visible & tracked.found
    false_ok = int(np.sum((q == "ok") & (err > FALSE_OK_M)))
    rms, worst = float(np.sqrt(np.mean(err[seen] ** 2))), float(err[seen].max())
    ok = (q[hidden] == "lost").all() and false_ok == 0 and rms <= RMS_TARGET and worst <= WORST_TARGET
    return (f"{label:30s}: {video.t.size} frames, hidden {hidden.sum():3d} (lost {np.sum(q[hidden] == 'lost')}), "
            f"lost {np.sum(q == 'lost'):3d}, partial {np.sum(q == 'partial'):2d}, false ok {false_ok}; visible "
            f"{video.visible.sum()} (found {seen.sum()}): RMS {1e3 * rms:.3f} mm, worst {1e3 * worst:.3f} mm; "
            f"{fps:.0f} frames/s  ({'ok' if ok else 'OVER'})")


def _scenes(tmp: Path, robot, move) -> None:
    for name, additions in SCENES.items():
        m, duration = (_there_and_back(move), None) if "framing" in additions else (move, 2.0)
        video = render_move(tmp / "scene.mp4", robot, m, Camera(**additions), marker_color="#ff7f0e",
                            duration=duration)
        t0 = time.perf_counter()
        tracked = track(video.path, video.calibration, video.marker_color)
        print("scene " + _verdict(name, video, tracked, video.t.size / (time.perf_counter() - t0)))


def _phone(tmp: Path, robot, loaded) -> None:
    """The headline: a phone's video (6 % barrel lens, H.264 crf 23, flicker, a hand), calibrated as a person does."""
    for name, res in loaded.items():
        phone = dataclasses.replace(corner_camera(1920, 1080), **SCENES["phone (crf 23, flicker, hand)"])
        video = render_move(tmp / "phone.mp4", robot, res, phone, marker_color="#ff7f0e", duration=2.0, seed=1)
        with VideoReader(video.path) as reader:
            first = reader.first_frame
        made = calibrate_on_frame(first, typed_corners(video.pixels), frame_corners(robot), lens="auto", snap=True)
        t0 = time.perf_counter()
        tracked = track(video.path, made, video.marker_color)
        print("phone, " + _verdict(f"{name}, typed ±1.5 px, auto", video, tracked,
                                   video.t.size / (time.perf_counter() - t0)) + f"; {made.lens_message}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, default=5.0, help="length of the long video (min)")
    args = parser.parse_args()
    robot = cdpr.table1_robot()
    loaded = cdpr.simulate_paper_moves(robot)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        t0, c0 = time.perf_counter(), time.process_time()
        video = render_move(tmp / "two_seconds.mp4", robot, loaded["horizontal"], Camera(), duration=2.0)
        t_render, c_render = time.perf_counter() - t0, time.process_time() - c0
        print(f"render a 2 s move at 1080p60 ({video.t.size} frames): {t_render:6.2f} s wall, {c_render:6.2f} s CPU  "
              f"({'ok' if min(t_render, c_render) < RENDER_TARGET_S else 'SLOW'}, target < {RENDER_TARGET_S:g} s)")
        cal = video.calibration
        t0, c0 = time.perf_counter(), time.process_time()
        track(video.path, cal, video.marker_color)
        fps, cpu_fps = (video.t.size / (time.perf_counter() - t0), video.t.size / (time.process_time() - c0))
        print(f"track 1080p60 with the gates: {fps:6.1f} frames/s wall, {cpu_fps:6.1f} per CPU s  "
              f"({'ok' if max(fps, cpu_fps) >= TRACK_TARGET_FPS else 'SLOW'}, target >= {TRACK_TARGET_FPS:g})")
        for name, res in loaded.items():
            m = measure_move(tmp / f"{name}.mp4", robot, res, Camera(), seed=1)
            ok = m.rms <= RMS_TARGET and m.worst <= WORST_TARGET
            print(f"accuracy, {name:10s} ({m.tracked.n_frames} frames, {m.tracked.n_lost} lost): "
                  f"RMS {1e3 * m.rms:.3f} mm, worst {1e3 * m.worst:.3f} mm  ({'ok' if ok else 'OVER'})")
        _scenes(tmp, robot, loaded["horizontal"])
        _phone(tmp, robot, loaded)
        ten = render_move(tmp / "ten_seconds.mp4", robot, loaded["vertical"], Camera(), duration=10.0)
        loops = max(int(round(60 * args.minutes / 10.0)) - 1, 0)
        long = tmp / "long.mp4"
        subprocess.run([imageio_ffmpeg.get_ffmpeg_exe(), "-y", "-loglevel", "error", "-stream_loop", str(loops),
                        "-i", str(ten.path), "-c", "copy", str(long)], check=True)
        short, full = _tracked_in_child(ten.path, ten.pixels), _tracked_in_child(long, ten.pixels)
        for label, r in (("10 s", short), (f"{args.minutes:g} min", full)):
            print(f"memory, tracking a {label:>6s} video ({r['frames']} frames, {r['frames'] / r['seconds']:.0f} "
                  f"frames/s): peak {r['peak_mb']:6.1f} MB")
        print(f"memory growth {full['peak_mb'] - short['peak_mb']:+.1f} MB  "
              f"({'ok' if full['peak_mb'] < MEMORY_TARGET_MB else 'OVER'}, target < {MEMORY_TARGET_MB:g} MB)")


if __name__ == "__main__":
    main()
