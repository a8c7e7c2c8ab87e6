"""Synthetic first frames for the calibration tests (labelled synthetic, seeded): the robot filmed through a lens
with a known barrel distortion, as written by the renderer (mp4v) and after an H.264 round trip.

``Camera.k1`` is relative to the camera's own focal length; :func:`corner_camera` converts the distortion wanted
at the image's corners (the lens convention of :mod:`cdpr.video.lens`, half the diagonal) into it:
k1_camera = k1_corner / (half diagonal / focal)².
"""

from __future__ import annotations

import math
import subprocess
from pathlib import Path

import cv2
import imageio_ffmpeg
import numpy as np

import cdpr
from cdpr.video import Camera, SyntheticVideo, render_move

CORNER_K1 = -0.06  # the distortion at the image's corners: 6 % barrel, a phone's wide lens


def corner_camera(width: int, height: int, corner_k1: float = CORNER_K1, **kwargs) -> Camera:
    """The default camera at ``width`` × ``height`` whose lens distorts the image's corners by ``corner_k1``."""
    focal = Camera(width=width, height=height, **kwargs).plane_homography(cdpr.table1_robot())[1]
    return Camera(width=width, height=height, k1=corner_k1 / (math.hypot(width, height) / 2 / focal) ** 2, **kwargs)


def typed_corners(pixels: np.ndarray) -> np.ndarray:
    """Calibration points typed as whole pixels 1 to 1.5 px off on every coordinate: the nearest whole pixel, then
    one more away from the truth ``pixels`` (px)."""
    near = np.round(pixels)
    return near + np.where(near >= pixels, 1.0, -1.0)


def corner_k1(video: SyntheticVideo) -> float:
    """The true distortion at the image's corners of ``video``'s lens."""
    lens = video.camera.lens(video.robot)
    return lens.k1 * (math.hypot(video.camera.width, video.camera.height) / 2 / lens.focal) ** 2


def first_frame(folder: Path, move, width: int = 960, height: int = 540) -> tuple[SyntheticVideo, np.ndarray]:
    """A one-frame synthetic video of ``move`` and its frame as decoded (BGR)."""
    video = render_move(folder / f"first_{width}.mp4", cdpr.table1_robot(), move, corner_camera(width, height),
                        duration=0.0, seed=3)
    cap = cv2.VideoCapture(str(video.path))
    ok, frame = cap.read()
    cap.release()
    assert ok
    return video, frame


def h264(frame: np.ndarray, crf: int = 23) -> np.ndarray:
    """``frame`` through an H.264 encode and decode (libx264 at ``crf``, 4:2:0) by imageio-ffmpeg's ffmpeg."""
    h, w = frame.shape[:2]
    exe = imageio_ffmpeg.get_ffmpeg_exe()
    raw = ["-f", "rawvideo", "-pix_fmt", "bgr24"]
    coded = subprocess.run([exe, "-loglevel", "error", *raw, "-s", f"{w}x{h}", "-i", "-", "-c:v", "libx264",
                            "-crf", str(crf), "-pix_fmt", "yuv420p", "-f", "h264", "-"],
                           input=frame.tobytes(), capture_output=True, check=True).stdout
    out = subprocess.run([exe, "-loglevel", "error", "-f", "h264", "-i", "-", *raw, "-"], input=coded,
                         capture_output=True, check=True).stdout
    return np.frombuffer(out, np.uint8)[:h * w * 3].reshape(h, w, 3).copy()


def supersampled(draw, size: tuple[int, int], background: int, k: int = 8) -> np.ndarray:
    """A grey uint8 image of ``size`` (w, h) drawn k times finer by ``draw(image, scale)`` and averaged down, so
    that each pixel holds the share each shape covers (pixel centres at integers: u → k (u + 1/2) - 1/2)."""
    w, h = size
    fine = np.full((h * k, w * k), background, np.uint8)
    draw(fine, lambda p: np.round((k * (np.asarray(p, float) + 0.5) - 0.5) * 16).astype(np.int32))
    return cv2.resize(fine, (w, h), interpolation=cv2.INTER_AREA)
