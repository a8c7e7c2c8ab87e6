"""What a Tracker user checks by eye: the first frame with a pixel grid, the tracked centres drawn on it, and the
video with the detected marker circled on every frame (OpenCV's drawing).

:func:`write_overlay` draws a labelled grid in pixels on the first frame, so
that the calibration points' pixels can be read off it (the CLI's
``--first-frame`` writes it), or writes the whole video again with each
detected centre circled ("ok" magenta, "partial" cyan) and each lost frame
marked in red with its reason.
"""

from __future__ import annotations

import math
import os
import tempfile
from collections.abc import Callable
from pathlib import Path

import cv2
import numpy as np
from numpy.typing import ArrayLike

from .._validate import integer
from .tracking import TrackedPath, VideoReader, _write_atomically

__all__ = ["write_overlay"]

#: The grid's lines (BGR): yellow.
_GRID_COLOUR = (0, 255, 255)
#: The circle and dot drawn at a centre, by quality (BGR): "ok" magenta, "partial" cyan (colours no marker has).
_QUALITY_COLOURS = {"ok": (255, 0, 255), "partial": (255, 255, 0)}
#: Lost frames' marks (BGR): red.
_LOST_COLOUR = (0, 0, 255)
_STEPS = (10, 20, 25, 50, 100, 200, 250, 500, 1000)
_FONT = cv2.FONT_HERSHEY_SIMPLEX


def _grid_step(width: int) -> int:
    """The grid's spacing for an image ``width`` px wide: the smallest of 10, 20, 25, 50, 100, 200, 250, 500 and
    1000 px that draws at most 20 lines across.

    Parameters
    ----------
    width : int
        Image width (px), ≥ 1.
    """
    width = integer("width", width, lo=1)
    return next((s for s in _STEPS if width / s <= 20), _STEPS[-1])


def _bgr(frame: ArrayLike) -> np.ndarray:
    img = np.asarray(frame)
    if img.ndim == 2:
        img = cv2.cvtColor(img.astype(np.uint8), cv2.COLOR_GRAY2BGR)
    if img.ndim != 3 or img.shape[2] != 3:
        raise ValueError(f"frame must be a BGR or grey image, got an array of shape {img.shape}")
    return np.ascontiguousarray(img, dtype=np.uint8).copy()


def _text(img: np.ndarray, text: str, org: tuple[int, int], color: tuple[int, int, int], scale: float) -> None:
    """Text with a dark outline, readable on any background."""
    thick = max(1, int(round(2 * scale)))
    cv2.putText(img, text, org, _FONT, scale, (0, 0, 0), thick + 2, cv2.LINE_AA)
    cv2.putText(img, text, org, _FONT, scale, color, thick, cv2.LINE_AA)


def _scale(img: np.ndarray) -> float:
    return max(0.35, img.shape[0] / 1080 * 0.7)


def _grid_image(frame: ArrayLike, points: ArrayLike | None = None, *, step: int | None = None) -> np.ndarray:
    """``frame`` with a pixel grid: a 1 px line of ``_GRID_COLOUR`` at every multiple of ``step`` in u
    (columns) and v (rows), each labelled with its pixel along the top and the left edge, and the given
    points circled and numbered 1, 2, ...

    Parameters
    ----------
    frame : array_like, shape (h, w, 3) or (h, w)
        A BGR (or grey) image, uint8.
    points : array_like, shape (n, 2), optional
        Points (u, v) (px) to mark, e.g. the calibration points.
    step : int, optional
        Grid spacing (px), ≥ 5; ``_grid_step`` of the width by default.

    Returns
    -------
    ndarray
        A new BGR image (the frame is not changed).
    """
    img = _bgr(frame)
    h, w = img.shape[:2]
    step = _grid_step(w) if step is None else integer("step", step, lo=5)
    scale = _scale(img)
    for u in range(0, w, step):
        img[:, u] = _GRID_COLOUR
    for v in range(0, h, step):
        img[v, :] = _GRID_COLOUR
    every = max(1, int(math.ceil(45 * scale / step)))  # labels that do not overlap
    for k, u in enumerate(range(0, w, step)):
        if k % every == 0 and u > 0:
            _text(img, str(u), (u + 2, int(16 * scale / 0.5)), _GRID_COLOUR, scale)
    for k, v in enumerate(range(0, h, step)):
        if k % every == 0 and v > 0:
            _text(img, str(v), (2, v - 3), _GRID_COLOUR, scale)
    _text(img, "u (px) ->", (w - int(120 * scale / 0.5), h - 8), _GRID_COLOUR, scale)
    _text(img, "v (px) down", (2, h - 8), _GRID_COLOUR, scale)
    if points is not None:
        pts = np.asarray(points, float).reshape(-1, 2)
        for n, (u, v) in enumerate(pts, start=1):
            centre = (int(round(u * 16)), int(round(v * 16)))
            cv2.circle(img, centre, int(8 * 16 * scale / 0.5), _LOST_COLOUR, 2, cv2.LINE_AA, 4)
            _text(img, str(n), (int(u) + 8, int(v) - 8), _LOST_COLOUR, scale)
    return img


def _out(out: str | os.PathLike[str], suffix: str, name: str) -> Path:
    path = Path(out)
    if path.suffix.lower() != suffix:
        raise ValueError(f"{name} must end in {suffix}, got {str(path)!r}")
    if not path.parent.is_dir():
        raise ValueError(f"{name}: the folder {str(path.parent)!r} does not exist; create it or give another path")
    return path


def _write_first_frame(video: str | os.PathLike[str], out_png: str | os.PathLike[str],
                       points: ArrayLike | None = None) -> Path:
    """:func:`write_overlay` without a tracked path: the first frame with a labelled pixel grid, a PNG."""
    out = _out(out_png, ".png", "out")
    with VideoReader(video) as reader:
        img = _grid_image(reader.first_frame, points)
    ok, data = cv2.imencode(".png", img)
    if not ok:  # pragma: no cover - OpenCV encodes any uint8 BGR image
        raise ValueError(f"cannot encode the first frame of {video} as PNG")
    return _write_atomically(out, data.tobytes())


def _runs(lost: np.ndarray) -> list[tuple[int, int]]:
    """(first, last) of each run of True in ``lost``."""
    edges = np.flatnonzero(np.diff(np.r_[0, lost.astype(int), 0]))
    return [(int(a), int(b) - 1) for a, b in zip(edges[::2], edges[1::2], strict=True)]


def _draw_track(frame: ArrayLike, tracked: TrackedPath) -> np.ndarray:
    """``frame`` (usually the first) with the tracked centres: a line through them, a dot at each ("ok" magenta,
    "partial" cyan), a red cross where each run of lost frames began (at the last
    centre found before it) labelled with its frames, and a line of counts.

    Parameters
    ----------
    frame : array_like, shape (h, w, 3) or (h, w)
        A BGR (or grey) image of the video, uint8.
    tracked : TrackedPath
        The tracked path (its u, v in this image's pixels).

    Returns
    -------
    ndarray
        A new BGR image.
    """
    img = _bgr(frame)
    scale = _scale(img)
    found = tracked.found
    pts = np.c_[tracked.u, tracked.v]
    fixed = np.round(pts[found] * 16).astype(np.int32)
    if len(fixed) > 1:
        cv2.polylines(img, [fixed], False, (255, 255, 255), 1, cv2.LINE_AA, 4)
    dot = max(2, int(round(3 * scale / 0.5)))
    for (u, v), q in zip(pts[found], np.array(tracked.quality)[found], strict=True):
        cv2.circle(img, (int(round(u * 16)), int(round(v * 16))), dot * 16, _QUALITY_COLOURS[q], -1, cv2.LINE_AA, 4)
    lost = ~found
    for first, last in _runs(lost):
        before = np.flatnonzero(found[:first])
        if before.size:
            u, v = pts[before[-1]]
            size = 3 * dot
            cv2.drawMarker(img, (int(round(u)), int(round(v))), _LOST_COLOUR, cv2.MARKER_TILTED_CROSS, size, 2)
            label = f"lost {first}" if first == last else f"lost {first}-{last}"
            _text(img, label, (int(u) + size, int(v) + size), _LOST_COLOUR, scale)
    counts = {q: tracked.quality.count(q) for q in ("ok", "partial", "lost")}
    _text(img, f"{tracked.n_frames} frames: {counts['ok']} ok, {counts['partial']} partial, {counts['lost']} lost",
          (4, img.shape[0] - int(30 * scale / 0.5)), (255, 255, 255), scale)
    return img


def _marked(frame: np.ndarray, k: int, tracked: TrackedPath, radius: int) -> np.ndarray:
    """Frame ``k`` with its centre circled, or its loss marked."""
    img = frame.copy()
    scale = _scale(img)
    q = tracked.quality[k]
    if q == "lost":
        cv2.rectangle(img, (0, 0), (img.shape[1] - 1, img.shape[0] - 1), _LOST_COLOUR, max(2, int(6 * scale)))
        _text(img, f"frame {k}: LOST ({tracked.reasons[k]})", (8, img.shape[0] - 12), _LOST_COLOUR, scale)
        return img
    centre = (int(round(tracked.u[k] * 16)), int(round(tracked.v[k] * 16)))
    cv2.circle(img, centre, radius * 16, _QUALITY_COLOURS[q], 2, cv2.LINE_AA, 4)
    _text(img, f"frame {k}: {q}", (8, img.shape[0] - 12), _QUALITY_COLOURS[q], scale)
    return img


def write_overlay(video: str | os.PathLike[str], tracked: TrackedPath | None, out: str | os.PathLike[str], *,
                  points: ArrayLike | None = None, progress: Callable[[int, int], None] | None = None,
                  radius: int | None = None) -> Path:
    """Write what a Tracker user checks by eye, atomically (to a temporary file beside ``out``, then renamed:
    ``out`` is the old file or the whole new one): with ``tracked``, ``video`` again with the detected marker
    circled on every frame ("ok" magenta, "partial" cyan) and each lost frame framed in red with its reason
    (mp4v); without, the video's first frame with a labelled pixel grid (a PNG), to read the calibration points'
    pixels off.

    Parameters
    ----------
    video : str or os.PathLike
        The video (tracked).
    tracked : TrackedPath or None
        Its tracked path (:func:`cdpr.video.track`), one entry a frame; None for the first frame with a grid.
    out : str or os.PathLike
        The .mp4 file to write (with ``tracked``), or the .png (without).
    points : array_like, shape (n, 2), optional
        Without ``tracked``: points (u, v) (px) to mark and number on the first frame.
    progress : callable, optional
        With ``tracked``: called as ``progress(frames_done, frames_announced)`` every 30 frames and at the end.
    radius : int, optional
        With ``tracked``: of the circle (px), ≥ 2; 2 % of the image's height (at least 8 px) by default.

    Returns
    -------
    pathlib.Path
        ``out``.

    Raises
    ------
    ValueError
        If :class:`VideoReader` refuses the video, ``tracked`` has another number of frames than it, or ``out`` is
        not an .mp4 (a .png without ``tracked``) in an existing folder.
    """
    if tracked is None:
        return _write_first_frame(video, out, points)
    out = _out(out, ".mp4", "out")
    fd, tmp_name = tempfile.mkstemp(prefix=f".{out.stem}.", suffix=".partial.mp4", dir=out.parent)
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        with VideoReader(video) as reader:
            r = max(8, int(round(0.02 * reader.size[1]))) if radius is None else integer("radius", radius, lo=2)
            writer = cv2.VideoWriter(str(tmp), cv2.VideoWriter.fourcc(*"mp4v"), reader.fps, reader.size)
            try:
                n = _write_frames(reader, tracked, writer, r, progress)
            finally:
                writer.release()
        if n != tracked.n_frames:
            raise ValueError(f"tracked has {tracked.n_frames} frames but {Path(video).name} has {n}: give the path "
                             "tracked from this video")
        os.replace(tmp, out)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    return out


def _write_frames(reader: VideoReader, tracked: TrackedPath, writer: cv2.VideoWriter, radius: int,
                  progress: Callable[[int, int], None] | None) -> int:
    n = 0
    for k, frame in enumerate(reader):
        if k >= tracked.n_frames:
            raise ValueError(f"tracked has {tracked.n_frames} frames but {reader.path.name} has more: give the "
                             "path tracked from this video")
        writer.write(_marked(frame, k, tracked, radius))
        n = k + 1
        if progress is not None and n % 30 == 0:
            progress(n, reader.frame_count)
    if progress is not None:
        progress(n, reader.frame_count)
    return n
