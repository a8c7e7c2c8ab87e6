"""Tracking the effector's marker through a video: streamed frames, sub-pixel centres, a record with quality.

:class:`VideoReader` reads a file frame by frame (OpenCV's FFmpeg backend:
mp4, avi, H.264, MPEG-4, MJPG; one frame in memory at a time) and refuses,
in one line naming the file and what to do, a file that is not a video, a
codec it cannot decode, zero frames or no frame rate (when OpenCV cannot
open a file, the ffmpeg of ``imageio-ffmpeg`` reads its container to say
which). :func:`track` finds
the marker, a disc of one colour, in each frame:

1. **Colour score.** Each pixel's colour is projected on the marker's
   chroma (its colour minus its grey level): 1 on the marker, 0 on any grey,
   and linear in between, so a pixel half covered by the marker (its
   anti-aliased or motion-blurred edge) scores one half.
2. **Blob.** Pixels above half the score's peak (and at least
   :data:`MIN_SCORE`) form a mask; a morphological closing bridges thin
   lines in front of the marker (a cable crossing it); the largest connected
   piece is the marker.
3. **Sub-pixel centre.** The centre is the score-weighted centroid of the
   blob and its edge (pixels the closing filled count as marker), hundredths
   of a pixel on a sharp marker.
4. **Region of interest.** The next frame is searched in a window around
   the position predicted from the last two (a few marker diameters); the
   whole frame only when the marker is lost or touches the window's edge.

Each frame's quality is ``"ok"``, ``"partial"`` (found, but its area is
below :data:`PARTIAL_AREA` of the typical one, or it touches the image's
edge: occluded or leaving) or ``"lost"`` (no position: x and y are NaN,
never interpolated), with the reason. Pixels become frame metres (the
paper's Fig. 1 coordinates) through a :class:`cdpr.video.PlaneCalibration`.
"""

from __future__ import annotations

import csv
import io
import math
import os
import re
import subprocess
import tempfile
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import cv2
import imageio_ffmpeg
import numpy as np

from ..motion.moves import path_distance
from .calibration import PlaneCalibration
from .rendering import hex_to_bgr

__all__ = ["QUALITY", "MIN_SCORE", "PARTIAL_AREA", "VideoReader", "TrackedPath", "track", "csv_text",
           "write_csv"]

#: The per-frame quality flags.
QUALITY = ("ok", "partial", "lost")
#: Lowest colour score (1 on the marker's colour, 0 on grey) a pixel of the marker must reach.
MIN_SCORE = 0.25
#: A blob smaller than this share of the typical marker area is flagged "partial".
PARTIAL_AREA = 0.6
_MIN_AREA = 6  # px: smaller blobs are noise
_CLOSE = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (5, 5))


_NOT_VIDEO = "{name} is not a video; give an mp4 or avi file (H.264, MPEG-4 or MJPG)"
_ZERO = "{name} has zero frames; record or export the video again"
_CODEC = ("{name}: its video codec {codec!r} cannot be decoded here; re-encode it as H.264 or MPEG-4, "
          "e.g. ffmpeg -i IN -c:v libx264 OUT.mp4")
_STREAM = re.compile(r"Stream #\S+: Video: (\S+)(?: \((\w+) /)?")


def _diagnosis(path: Path) -> str:
    """Why OpenCV cannot open ``path``, from what ffmpeg (imageio-ffmpeg's) reads of its container."""
    name = str(path)
    try:
        out = subprocess.run([imageio_ffmpeg.get_ffmpeg_exe(), "-hide_banner", "-i", name], capture_output=True,
                             text=True, timeout=60, check=False).stderr
    except (OSError, RuntimeError, subprocess.TimeoutExpired):
        return _NOT_VIDEO.format(name=name)
    stream = _STREAM.search(out)
    if stream and stream.group(1) == "none":
        return _CODEC.format(name=name, codec=stream.group(2) or "unknown")
    if stream is None and "Duration:" in out:
        return _ZERO.format(name=name)
    if stream is not None:
        return _CODEC.format(name=name, codec=stream.group(1))
    return _NOT_VIDEO.format(name=name)


class VideoReader:
    """A video file read one frame at a time (a context manager and an iterable of BGR frames).

    Parameters
    ----------
    path : str or os.PathLike
        The video file (mp4, avi, ...).

    Attributes
    ----------
    fps : float
        Frame rate from the file (1/s).
    size : (int, int)
        Width and height (px).
    frame_count : int
        Frames the container announces (the reader does not rely on it).
    codec : str
        The four-character code of the video stream.

    Raises
    ------
    ValueError
        If the file is missing, is not a video OpenCV can read, holds zero frames, has a codec that cannot be
        decoded here or no frame rate. The message names the file and says what to do.
    """

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path)
        name = str(self.path)
        if not self.path.is_file():
            raise ValueError(f"{name}: no such file; give the path of an mp4 or avi video")
        level = cv2.utils.logging.getLogLevel()
        cv2.utils.logging.setLogLevel(cv2.utils.logging.LOG_LEVEL_SILENT)  # the errors below say it in one line
        try:
            self._cap = cv2.VideoCapture(name, cv2.CAP_FFMPEG)
        finally:
            cv2.utils.logging.setLogLevel(level)
        if not self._cap.isOpened():
            self._cap.release()
            raise ValueError(_diagnosis(self.path))
        self.frame_count = max(int(self._cap.get(cv2.CAP_PROP_FRAME_COUNT)), 0)
        fourcc = int(self._cap.get(cv2.CAP_PROP_FOURCC))
        self.codec = "".join(chr((fourcc >> 8 * k) & 0xFF) for k in range(4)).strip("\0") or "unknown"
        self.fps = float(self._cap.get(cv2.CAP_PROP_FPS))
        self.size = (int(self._cap.get(cv2.CAP_PROP_FRAME_WIDTH)), int(self._cap.get(cv2.CAP_PROP_FRAME_HEIGHT)))
        ok, self._first = self._cap.read()
        if not ok:
            self._cap.release()
            if self.frame_count == 0:
                raise ValueError(_ZERO.format(name=name))
            raise ValueError(_CODEC.format(name=name, codec=self.codec))
        if not (math.isfinite(self.fps) and self.fps > 0):
            self._cap.release()
            raise ValueError(f"{name} has no frame rate; re-export it with one (e.g. ffmpeg -i IN -r 60 OUT.mp4)")
        self.size = (self._first.shape[1], self._first.shape[0])

    @property
    def first_frame(self) -> np.ndarray:
        """The first frame (BGR, uint8)."""
        return self._first

    def __iter__(self) -> Iterator[np.ndarray]:
        frame: np.ndarray | None = self._first
        while frame is not None:
            yield frame
            ok, frame = self._cap.read()
            if not ok:
                frame = None
        self.close()

    def close(self) -> None:
        """Release the file."""
        self._cap.release()

    def __enter__(self) -> VideoReader:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


@dataclass(frozen=True)
class TrackedPath:
    """The marker's path measured from a video.

    Attributes
    ----------
    t : ndarray, shape (n,)
        Frame times (s), frame k at k / fps.
    x, y : ndarray, shape (n,)
        The marker's centre in the paper's Fig. 1 coordinates (m); NaN where the frame is lost.
    u, v : ndarray, shape (n,)
        Its centre in the image (px); NaN where lost.
    quality : tuple of str
        Per frame, one of :data:`QUALITY`.
    reasons : tuple of str
        Per frame, why it is not "ok" ('' when it is).
    fps : float
        The file's frame rate (1/s).
    source : str
        The video's file name.
    """

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    u: np.ndarray
    v: np.ndarray
    quality: tuple[str, ...]
    reasons: tuple[str, ...]
    fps: float
    source: str

    @property
    def n_frames(self) -> int:
        """Frames read."""
        return int(self.t.size)

    @property
    def found(self) -> np.ndarray:
        """Per frame, whether the marker was found (quality "ok" or "partial")."""
        return np.array([q != "lost" for q in self.quality], bool)

    @property
    def n_lost(self) -> int:
        """Frames where the marker was lost (never interpolated)."""
        return int(self.n_frames - self.found.sum())

    @property
    def ends(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """The first and the last position found (m)."""
        idx = np.flatnonzero(self.found)
        return ((float(self.x[idx[0]]), float(self.y[idx[0]])), (float(self.x[idx[-1]]), float(self.y[idx[-1]])))

    @property
    def deviation(self) -> np.ndarray:
        """Per frame found, the distance from the straight line between :attr:`ends` (m)."""
        start, end = self.ends
        ok = self.found
        return path_distance(self.x[ok], self.y[ok], start, end)

    @property
    def length(self) -> float:
        """Distance between :attr:`ends` (m)."""
        return math.dist(*self.ends)

    @property
    def max_deviation(self) -> float:
        """Largest :attr:`deviation` (m)."""
        return float(self.deviation.max())

    @property
    def max_deviation_percent(self) -> float:
        """:attr:`max_deviation` in % of :attr:`length` (NaN for a path that does not move)."""
        return 100.0 * self.max_deviation / self.length if self.length > 0 else math.nan


def _score_weights(colour: str) -> np.ndarray:
    """The 1 × 3 matrix giving a BGR pixel's colour score: its projection on the marker's chroma."""
    c = np.asarray(hex_to_bgr(colour), np.float64)
    chroma = c - c.mean()
    norm = float(chroma @ chroma)
    if norm < 30.0 ** 2:
        raise ValueError(f"colour must be a saturated colour (the marker must not be grey), got {colour!r}")
    return (chroma / norm)[None, :].astype(np.float32)


@dataclass(frozen=True)
class _Blob:
    u: float
    v: float
    area: float
    touches: bool


def _find(image: np.ndarray, weights: np.ndarray, u0: int, v0: int) -> _Blob | None:
    """The marker in ``image`` (a window whose top-left is pixel (u0, v0)); None when nothing scores."""
    score = cv2.transform(image.astype(np.float32), weights)
    peak = float(score.max())
    if peak < MIN_SCORE:
        return None
    mask = (score > max(MIN_SCORE, 0.5 * peak)).astype(np.uint8)
    closed = cv2.morphologyEx(mask, cv2.MORPH_CLOSE, _CLOSE)
    n, labels, stats, _ = cv2.connectedComponentsWithStats(closed, connectivity=8)
    if n < 2:
        return None
    k = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
    area = float(stats[k, cv2.CC_STAT_AREA])
    if area < _MIN_AREA:
        return None
    x0, y0, w, h = (int(stats[k, i]) for i in (cv2.CC_STAT_LEFT, cv2.CC_STAT_TOP, cv2.CC_STAT_WIDTH,
                                               cv2.CC_STAT_HEIGHT))
    a0, b0 = max(x0 - 3, 0), max(y0 - 3, 0)
    a1, b1 = min(x0 + w + 3, image.shape[1]), min(y0 + h + 3, image.shape[0])
    blob, seen, sc = labels[b0:b1, a0:a1] == k, mask[b0:b1, a0:a1] > 0, score[b0:b1, a0:a1]
    level = float(np.median(sc[blob & seen]))
    near = cv2.dilate(blob.astype(np.uint8), _CLOSE) > 0
    # the blob's own pixels and its anti-aliased edge by their score; pixels the closing filled as marker
    wgt = np.where(blob & ~seen, level, np.clip(sc, 0.0, level) * near)
    total = float(wgt.sum())
    vv, uu = np.mgrid[b0:b1, a0:a1]
    touches = x0 == 0 or y0 == 0 or x0 + w == image.shape[1] or y0 + h == image.shape[0]
    return _Blob(u0 + float((wgt * uu).sum()) / total, v0 + float((wgt * vv).sum()) / total, area, touches)


class _Follower:
    """The region of interest that follows the marker: where to look next, from the last two positions."""

    def __init__(self, size: tuple[int, int]):
        self.size = size
        self.last: list[tuple[float, float]] = []
        self.radius: float | None = None

    def window(self) -> tuple[int, int, int, int] | None:
        if not self.last or self.radius is None:
            return None
        (u, v), (du, dv) = self.last[-1], ((0.0, 0.0) if len(self.last) < 2 else
                                           np.subtract(self.last[-1], self.last[-2]))
        half = 4.0 * self.radius + 8.0 + 1.5 * math.hypot(du, dv)
        cu, cv = u + du, v + dv
        a0, b0 = int(max(cu - half, 0)), int(max(cv - half, 0))
        a1, b1 = int(min(cu + half, self.size[0])), int(min(cv + half, self.size[1]))
        return (a0, b0, a1, b1) if a1 - a0 > 4 and b1 - b0 > 4 else None

    def seen(self, blob: _Blob | None) -> None:
        if blob is None:
            self.last = []
            return
        self.last = [*self.last[-1:], (blob.u, blob.v)]


def _locate(frame: np.ndarray, weights: np.ndarray, follower: _Follower,
            typical_area: float | None) -> tuple[_Blob | None, str, str]:
    """(blob or None, quality, reason) for one frame."""
    win = follower.window()
    blob = None
    if win is not None:
        a0, b0, a1, b1 = win
        blob = _find(frame[b0:b1, a0:a1], weights, a0, b0)
        if blob is not None and blob.touches and (a0, b0, a1, b1) != (0, 0, *follower.size):
            blob = None  # cut by the window: look at the whole frame
    if blob is None:
        blob = _find(frame, weights, 0, 0)
    if blob is None:
        return None, "lost", "no pixel of the marker's colour"
    edge = blob.touches and _touches_image(blob, follower.size, follower.radius)
    if typical_area and blob.area < PARTIAL_AREA * typical_area:
        return blob, "partial", f"the marker shows {blob.area:.0f} px of its usual {typical_area:.0f} (occluded?)"
    if edge:
        return blob, "partial", "the marker touches the image's edge"
    return blob, "ok", ""


def _touches_image(blob: _Blob, size: tuple[int, int], radius: float | None) -> bool:
    r = radius or 0.0
    return blob.u < r + 1 or blob.v < r + 1 or blob.u > size[0] - r - 2 or blob.v > size[1] - r - 2


def track(path: str | os.PathLike[str], calibration: PlaneCalibration, colour: str = "#1ec83c", *,
          progress: Callable[[int, int], None] | None = None) -> TrackedPath:
    """Track the marker of ``colour`` through the video at ``path`` (streamed: one frame in memory at a time).

    Parameters
    ----------
    path : str or os.PathLike
        The video file (mp4 or avi).
    calibration : PlaneCalibration
        The camera calibrated on the robot's plane (:func:`cdpr.video.calibrate`), for this video's image size.
    colour : str
        The marker's colour, "#rrggbb" (not a grey).
    progress : callable, optional
        Called as ``progress(frames_done, frames_announced)`` every 30 frames and at the end.

    Returns
    -------
    TrackedPath

    Raises
    ------
    ValueError
        If :class:`VideoReader` refuses the file, the calibration is for another image size, the colour is
        grey, or the marker is found in no frame.
    """
    weights = _score_weights(colour)
    reader = VideoReader(path)
    if tuple(calibration.image_size) != reader.size:
        reader.close()
        raise ValueError(f"calibration is for a {calibration.image_size[0]} × {calibration.image_size[1]} px "
                         f"image but {reader.path.name} is {reader.size[0]} × {reader.size[1]} px: calibrate "
                         "with points from this video")
    follower = _Follower(reader.size)
    us: list[float] = []
    vs: list[float] = []
    quality: list[str] = []
    reasons: list[str] = []
    areas: list[float] = []
    for i, frame in enumerate(reader):
        typical = float(np.median(areas[-60:])) if areas else None
        blob, q, why = _locate(frame, weights, follower, typical)
        follower.seen(blob)
        if blob is not None:
            if q == "ok":
                areas.append(blob.area)
                follower.radius = math.sqrt(float(np.median(areas[-60:])) / math.pi)
            elif follower.radius is None:
                follower.radius = math.sqrt(blob.area / math.pi)
        us.append(math.nan if blob is None else blob.u)
        vs.append(math.nan if blob is None else blob.v)
        quality.append(q)
        reasons.append(why)
        if progress is not None and (i + 1) % 30 == 0:
            progress(i + 1, reader.frame_count)
    if progress is not None:
        progress(len(us), reader.frame_count)
    u, v = np.array(us), np.array(vs)
    if not np.isfinite(u).any():
        raise ValueError(f"{reader.path.name}: the marker (colour {colour}) was found in none of its {u.size} "
                         "frames; pick the marker's colour from the video (or light it better)")
    x, y = calibration.to_frame(u, v)
    return TrackedPath(np.arange(u.size) / reader.fps, x, y, u, v, tuple(quality), tuple(reasons), reader.fps,
                       reader.path.name)


def csv_text(path: TrackedPath) -> str:
    """``path`` as CSV text: a header, then one row a frame (time, x, y, u, v, quality, reason; lost frames with
    empty positions).

    Parameters
    ----------
    path : TrackedPath
        The tracked path.
    """
    buf = io.StringIO()
    out = csv.writer(buf, lineterminator="\n")
    out.writerow(["time_s", "x_m", "y_m", "u_px", "v_px", "quality", "reason"])
    for row in zip(path.t, path.x, path.y, path.u, path.v, path.quality, path.reasons, strict=True):
        t, x, y, u, v, q, why = row
        out.writerow([f"{t:.6f}", *("" if math.isnan(c) else f"{c:.6f}" for c in (x, y)),
                      *("" if math.isnan(c) else f"{c:.3f}" for c in (u, v)), q, why])
    return buf.getvalue()


def write_csv(path: TrackedPath, out: str | os.PathLike[str]) -> Path:
    """Write ``path`` as CSV (one row a frame; lost frames with empty positions) atomically: to a temporary
    file beside ``out``, then renamed, so that ``out`` is either the old file or the whole new one.

    Parameters
    ----------
    path : TrackedPath
        The tracked path.
    out : str or os.PathLike
        The CSV file to write.

    Returns
    -------
    pathlib.Path
        ``out``.

    Raises
    ------
    ValueError
        If ``out``'s folder does not exist.
    """
    out = Path(out)
    if not out.parent.is_dir():
        raise ValueError(f"out: the folder {str(out.parent)!r} does not exist; create it or give another path")
    text = csv_text(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{out.name}.", suffix=".partial", dir=out.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="") as f:
            f.write(text)
        os.replace(tmp, out)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return out
