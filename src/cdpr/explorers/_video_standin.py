"""TEMPORARY stand-ins for cdpr.video's issue-23 functions (V1, V2) until they land on main; deleted after the merge.

Same names and signatures as /work/helpers/VIDEO_API.md, crude bodies: enough for the explorer to run.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from cdpr.video import PlaneCalibration, TrackedPath, VideoReader, hex_to_bgr

__all__ = ["SNAP_RADIUS", "SnappedPoint", "snap_points", "LensEstimate", "estimate_lens", "Detection", "detect_marker",
           "marker_colour", "frame", "residuals", "DeviationUncertainty", "deviation_uncertainty", "write_overlay"]

SNAP_RADIUS = 6.0


@dataclass(frozen=True)
class SnappedPoint:
    typed: tuple[float, float]
    position: tuple[float, float]
    kind: str
    message: str

    @property
    def snapped(self) -> bool:
        return self.kind != "none"


def snap_points(image: np.ndarray, pixels: Any, radius: float = SNAP_RADIUS) -> tuple[SnappedPoint, ...]:
    grey = image if image.ndim == 2 else cv2.cvtColor(image, cv2.COLOR_BGR2GRAY)
    out = []
    for k, (u, v) in enumerate(np.asarray(pixels, float)):
        pt = np.array([[[u, v]]], np.float32)
        try:
            ref = cv2.cornerSubPix(grey, pt, (int(radius), int(radius)), (-1, -1),
                                   (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 40, 0.01))
            pu, pv = (float(c) for c in ref.reshape(2))
        except cv2.error:
            pu, pv = u, v
        if np.hypot(pu - u, pv - v) <= radius:
            out.append(SnappedPoint((float(u), float(v)), (pu, pv), "corner", ""))
        else:
            out.append(SnappedPoint((float(u), float(v)), (float(u), float(v)), "none",
                                    f"no mark found within {radius:g} px of point {k + 1}; using your click"))
    return tuple(out)


@dataclass(frozen=True)
class LensEstimate:
    lens: Any
    n_edge_points: int
    residual_px: float
    message: str


def estimate_lens(image: np.ndarray, corners: Any) -> LensEstimate:
    return LensEstimate(None, 0, float("nan"), "lens: not estimated (stand-in until V1 lands)")


@dataclass(frozen=True)
class Detection:
    u: float
    v: float
    area: float
    roundness: float


def detect_marker(frame: np.ndarray, colour: str) -> Detection | None:
    target = np.array(hex_to_bgr(colour), float)
    dist = np.linalg.norm(frame.astype(float) - target, axis=2)
    mask = (dist < 60).astype(np.uint8)
    m = cv2.moments(mask, binaryImage=True)
    if m["m00"] < 4:
        return None
    return Detection(m["m10"] / m["m00"], m["m01"] / m["m00"], m["m00"], 1.0)


def marker_colour(image: np.ndarray, u: float, v: float, radius: int = 3) -> str:
    h, w = image.shape[:2]
    iu, iv = int(round(u)), int(round(v))
    patch = image[max(iv - radius, 0):min(iv + radius + 1, h), max(iu - radius, 0):min(iu + radius + 1, w)]
    b, g, r = (int(c) for c in np.median(patch.reshape(-1, 3), axis=0))
    return f"#{r:02x}{g:02x}{b:02x}"


def frame(reader: VideoReader, index: int) -> np.ndarray:
    cap = cv2.VideoCapture(str(reader.path), cv2.CAP_FFMPEG)
    cap.set(cv2.CAP_PROP_POS_FRAMES, index)
    ok, img = cap.read()
    cap.release()
    if not ok:
        raise ValueError(f"frame {index} is outside the video's frames")
    return img


def residuals(cal: PlaneCalibration, pixels: np.ndarray, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    u, v = cal.to_pixels(points[:, 0], points[:, 1])
    x, y = cal.to_frame(pixels[:, 0], pixels[:, 1])
    return np.hypot(u - pixels[:, 0], v - pixels[:, 1]), np.hypot(x - points[:, 0], y - points[:, 1])


@dataclass(frozen=True)
class DeviationUncertainty:
    max_deviation: float
    sigma: float
    pixel_error: float

    def __str__(self) -> str:
        return f"largest deviation {1e3 * self.max_deviation:.1f} ± {1e3 * self.sigma:.1f} mm"


def deviation_uncertainty(tracked: TrackedPath, calibration: PlaneCalibration, pixel_error: float = 1.0, *,
                          samples: int = 200, seed: int = 0) -> DeviationUncertainty:
    return DeviationUncertainty(tracked.max_deviation, float("nan"), pixel_error)


def write_overlay(video: str | os.PathLike[str], tracked: TrackedPath, out_mp4: str | os.PathLike[str], *,
                  progress: Any = None) -> Path:
    with VideoReader(video) as reader:
        code = cv2.VideoWriter_fourcc(*"mp4v")  # type: ignore[attr-defined]
        writer = cv2.VideoWriter(str(out_mp4), code, reader.fps, reader.size)
        for k, img in enumerate(reader):
            if k < tracked.u.size and np.isfinite(tracked.u[k]):
                cv2.circle(img, (int(tracked.u[k]), int(tracked.v[k])), 12, (0, 0, 255), 2)
            writer.write(img)
        writer.release()
    return Path(out_mp4)
