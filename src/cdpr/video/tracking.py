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
2. **Candidates.** Pixels above half the score's peak (and at least
   0.25) form a mask; a morphological closing bridges thin
   lines in front of the marker (a cable crossing it), and pieces a few
   pixels apart (a disc cut by a thicker line) form one candidate, with its
   area, its roundness (its area over that of its smallest enclosing
   circle, ``cv2.minEnclosingCircle``), its colour score
   (the median over its pixels) and its hue (the angle between its mean
   chroma and the marker's).
3. **Gates: no false locks.** A candidate is the marker only if it agrees
   with the marker's recent appearance (the medians over its last
   30 "ok" frames) and motion:

   * colour: its hue within 30° of the marker's and its
     colour score within a factor 0.6 of the recent one
     (a skin-coloured hand has the hue of an orange marker but a third of
     its score; light flickering by ±10 % moves the score by ±10 %);
   * area: at most 1.5 times the recent area (a larger blob is
     another object of the marker's colour);
   * motion: within ``r + k·(|d| + 3r)`` px of the position
     predicted from the last two frames found, ``p + k·d``, where ``r`` is
     the marker's radius (px), ``d`` its last displacement per frame (px) and
     ``k`` the frames since it was last found (the bound grows while it is
     lost, so that it is found again where it comes back);
   * shape: "ok" needs at least 70 % of the recent area and
     85 % of its roundness, not touching the image's
     edge.

   Of the candidates that pass, the nearest to the prediction is the marker.
   In the first frame (no history yet) it is the largest blob of the marker's
   hue with a roundness of at least 0.7
   (:func:`detect_marker`).
4. **Partly hidden.** "ok" also needs the centroid to agree with the
   centre of the marker's outline (within 0.1 radii,
   and at least 1 px):
   the centre of a circle fitted (least squares) to the part of the blob's
   outline on its smallest enclosing circle, the disc's own edge, not the
   edge of what hides it. A hand over part of the marker pulls the centroid
   towards what shows; the outline's circle stays where the disc is as long
   as its arc spans more than half a turn. So a candidate that fails the
   area, roundness or agreement test but shows at least
   60 % of the marker's area, with an arc of at least
   200 degrees whose circle has the marker's radius (within
   15 %), is "partial", its centre the outline's (good
   to about a pixel: a 4:2:0 video keeps its colour at half the
   resolution). Anything less is "lost": "marker hidden (62% of its area
   visible)", "left the picture (30% of the marker in view)", "marker
   partly hidden ... its centre cannot be trusted". A hand over half the
   marker is never "ok" with a centre pulled towards what shows.
5. **Sub-pixel centre.** An "ok" centre is the score-weighted centroid of
   the blob and its edge (pixels the closing filled count as marker),
   hundredths of a pixel on a sharp marker.
6. **Region of interest.** While the marker is found, the next frame is
   searched in a window around the prediction (the motion bound plus a
   radius); the whole frame when it was lost or a candidate touches the
   window's edge.

Each frame's quality is ``"ok"``, ``"partial"`` (found, but partly hidden
or at the image's edge: its centre from the outline) or ``"lost"`` (no
position: x and y are NaN, never interpolated, never guessed), with the
reason in words ("an object of the marker's colour, 9× its area", "marker
hidden (20% of its area visible)", "left the picture", "a candidate 80 px
from where the marker can be (at most 23 px)", "marker hidden: an object of
another colour where it should be (hue 4° off, colour score 0.3× the
marker's)" for a hand over it). Pixels become frame metres
(the paper's Fig. 1 coordinates) through a
:class:`cdpr.video.PlaneCalibration`.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import math
import numbers
import os
import re
import subprocess
import tempfile
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import cv2
import imageio_ffmpeg
import numpy as np

# OpenCV's FFmpeg backend logs FFmpeg's own errors ("moov atom not found") straight to the process's stderr,
# before :class:`VideoReader` says what is wrong in one line: quiet (AV_LOG_QUIET) unless the user set a level.
# Read once, when OpenCV first opens a file through FFmpeg, hence set here, before any capture.
os.environ.setdefault("OPENCV_FFMPEG_LOGLEVEL", "-8")

from .._validate import integer, non_negative
from ..motion.moves import path_distance
from .calibration import PlaneCalibration, calibrate
from .rendering import _hex_to_bgr

__all__ = ["VideoReader", "TrackedPath", "track", "detect_marker", "marker_color_at"]

#: Lowest colour score (1 on the marker's colour, 0 on grey) a pixel of the marker must reach.
_MIN_SCORE = 0.25
#: An "ok" marker shows at least this share of its recent area; below it is partly hidden ("partial").
_PARTIAL_AREA = 0.7
#: An "ok" marker's centroid is within this many radii (and at least 1 px) of its outline's centre.
_CENTRE_AGREEMENT = 0.1
#: A partly hidden marker showing less than this share of its recent area is "lost" (its centre untrustworthy).
_MIN_VISIBLE = 0.6
#: A partly hidden marker's centre is taken from its outline only when the outline's arc spans this many degrees.
_MIN_ARC = 200.0
#: ... and the circle fitted to that arc has the marker's recent radius within this share.
_RADIUS_TOLERANCE = 0.15
#: A candidate larger than this many times the marker's recent area is another object.
_MAX_AREA = 1.5
#: An "ok" marker keeps at least this share of its recent roundness.
_ROUNDNESS_TOLERANCE = 0.85
#: With no history (the first frame, :func:`detect_marker`), the marker is a blob at least this round.
_FIRST_ROUNDNESS = 0.7
#: The marker's colour score stays within this factor of its recent one (either way).
_COLOUR_TOLERANCE = 0.6
#: The marker's hue stays within this angle of its colour's (degrees, between the chroma vectors).
_COLOR_ANGLE = 30.0
#: The marker may move this many radii a frame beyond its last displacement (see the motion gate).
_MOTION_RADII = 3.0
#: The marker's recent appearance is the median over this many of its last "ok" frames.
_HISTORY = 30
_MIN_AREA = 6  # px: smaller blobs are noise
_MAX_CANDIDATES = 8  # largest blobs examined per frame
_CLOSE = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (5, 5))
_GROUP = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (9, 9))  # pieces this close are one blob (a line across)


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
        self._seeker: cv2.VideoCapture | None = None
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

    def frame(self, index: int) -> np.ndarray:
        """Frame ``index`` (BGR, uint8), read on its own (random access, e.g. for a frame slider; it does not
        disturb the iteration).

        Parameters
        ----------
        index : int
            From 0 to :attr:`frame_count` - 1.

        Raises
        ------
        ValueError
            If ``index`` is out of that range, or the frame cannot be decoded.
        """
        name = self.path.name
        last = self.frame_count - 1
        if isinstance(index, bool) or not isinstance(index, numbers.Integral) or not 0 <= index <= last:
            raise ValueError(f"index must be a frame number from 0 to {last} ({name} has {self.frame_count} "
                             f"frames), got {index!r}")
        if index == 0:
            return self._first.copy()
        if self._seeker is None:
            self._seeker = cv2.VideoCapture(str(self.path), cv2.CAP_FFMPEG)
        self._seeker.set(cv2.CAP_PROP_POS_FRAMES, int(index))
        ok, image = self._seeker.read()
        if not ok:
            raise ValueError(f"{name}: frame {index} cannot be decoded (the file announces {self.frame_count} "
                             "frames but may hold fewer); pick an earlier frame or re-encode the video")
        return image

    def close(self) -> None:
        """Release the file."""
        self._cap.release()
        if self._seeker is not None:
            self._seeker.release()
            self._seeker = None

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
        Per frame, "ok", "partial" or "lost".
    reasons : tuple of str
        Per frame, why it is not "ok" ('' when it is).
    fps : float
        The file's frame rate (1/s).
    source : str
        The video's file name.
    calibration : PlaneCalibration or None
        The calibration the positions were computed with (from u, v), so that they can be computed again
        (e.g. with each calibration point moved, for the deviation's uncertainty); None when unknown.
    deviation_sd : float or None
        The standard deviation of :attr:`max_deviation` when every calibration point moves by up to
        :attr:`pixel_error` (m), Monte Carlo over :attr:`samples` draws (:meth:`with_uncertainty`); None until
        computed.
    pixel_error : float
        The error on each coordinate of each calibration point behind :attr:`deviation_sd` (px).
    samples : int
        Monte Carlo draws behind :attr:`deviation_sd` (0 until computed).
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
    calibration: PlaneCalibration | None = None
    deviation_sd: float | None = None
    pixel_error: float = 0.0
    samples: int = 0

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

    def with_uncertainty(self, pixel_error: float = 1.0, *, samples: int = 200, seed: int = 0) -> TrackedPath:
        """The path with :attr:`deviation_sd`: the standard deviation of its largest deviation from a
        ±``pixel_error`` error on each calibration point (Monte Carlo, seeded).

        Each draw moves every coordinate of every calibration point (``calibration.pixels``) by an independent
        uniform error in [-pixel_error, pixel_error] px (what "a pixel off" means for a clicked point), calibrates
        again with the same frame points and lens, maps the tracked pixels (u, v) to the frame and takes the
        largest deviation; :attr:`deviation_sd` is the standard deviation of those.

        Parameters
        ----------
        pixel_error : float
            Half-width of the uniform error on each coordinate (px), >= 0.
        samples : int
            Monte Carlo draws, >= 2.
        seed : int
            Of the draws, >= 0.

        Raises
        ------
        ValueError
            If the path has no calibration, the calibration keeps no points (made by :func:`cdpr.video.calibrate`
            it does), or an argument is out of range.
        """
        pixel_error = non_negative("pixel_error", pixel_error, "px")
        samples = integer("samples", samples, lo=2)
        seed = integer("seed", seed, lo=0)
        cal = self.calibration
        if cal is None:
            raise ValueError(f"{self.source}: the path has no calibration (read from Tracker?): its deviation's "
                             "uncertainty needs the calibration points; track the video with cdpr")
        pixels, points = cal._kept()
        rng = np.random.default_rng(seed)
        dev = np.empty(samples)
        for k in range(samples):
            moved = pixels + rng.uniform(-pixel_error, pixel_error, pixels.shape)
            dev[k] = _remapped(self, calibrate(moved, points, cal.image_size, cal.lens)).max_deviation
        return dataclasses.replace(self, deviation_sd=float(np.std(dev, ddof=1)), pixel_error=pixel_error,
                                   samples=samples)

    @property
    def deviation_line(self) -> str:
        """"largest deviation 13.9 ± 0.4 mm": :attr:`max_deviation` and :attr:`deviation_sd` in mm, to the decimal
        that shows the uncertainty's first digit (one to three decimals); without "± …" before
        :meth:`with_uncertainty`."""
        if self.deviation_sd is None:
            return f"largest deviation {1e3 * self.max_deviation:.1f} mm"
        sigma_mm = 1e3 * self.deviation_sd
        digits = 1 if sigma_mm <= 0 else int(min(3, max(1, -math.floor(math.log10(sigma_mm)))))
        return f"largest deviation {1e3 * self.max_deviation:.{digits}f} ± {sigma_mm:.{digits}f} mm"

    def csv(self, out: str | os.PathLike[str] | None = None) -> str:
        """The path as CSV text: the calibration in ``#`` lines (each point's pixel, frame coordinates and residual
        in px and mm; the lens), a header, then one row a frame (time, x, y, u, v, quality, reason; lost frames
        with empty positions); written to ``out`` too when given, atomically (to a temporary file beside it, then
        renamed, so that ``out`` is either the old file or the whole new one).

        Parameters
        ----------
        out : str or os.PathLike, optional
            The CSV file to write.

        Raises
        ------
        ValueError
            If ``out``'s folder does not exist.
        """
        text = _csv_text(self)
        if out is not None:
            out = Path(out)
            if not out.parent.is_dir():
                raise ValueError(f"out: the folder {str(out.parent)!r} does not exist; create it or give another "
                                 "path")
            _write_atomically(out, text.encode("utf-8"))
        return text


def _remapped(tracked: TrackedPath, calibration: PlaneCalibration) -> TrackedPath:
    """``tracked`` with its pixels (u, v) mapped to the frame through ``calibration`` (lost frames stay NaN)."""
    x, y = calibration.to_frame(tracked.u, tracked.v)
    return dataclasses.replace(tracked, x=x, y=y, calibration=calibration, deviation_sd=None, pixel_error=0.0,
                               samples=0)


def _chroma(marker_color: str) -> np.ndarray:
    """The marker's chroma: its BGR colour minus its grey level (DN)."""
    c = np.asarray(_hex_to_bgr(marker_color, "marker_color"), np.float64)
    return c - c.mean()


def _score_weights(marker_color: str) -> np.ndarray:
    """The 1 × 3 matrix giving a BGR pixel's colour score: its projection on the marker's chroma."""
    chroma = _chroma(marker_color)
    norm = float(chroma @ chroma)
    if norm < 30.0 ** 2:
        raise ValueError(f"marker_color must be a saturated colour (the marker must not be grey), "
                         f"got {marker_color!r}")
    return (chroma / norm)[None, :].astype(np.float32)


class _Candidate(NamedTuple):
    """A connected blob of the marker's colour (whole-image pixels): one per blob per frame, a plain tuple."""

    u: float  # score-weighted centroid (px)
    v: float
    area: float  # px²
    roundness: float  # area / enclosing circle's area
    radius: float  # of the enclosing circle (px)
    centre: tuple[float, float]  # of the circle fitted to its outline's arc (px)
    arc_radius: float  # that circle's radius (px)
    span: float  # the turn its arc spans (degrees)
    level: float  # median colour score
    angle: float  # degrees between its mean chroma and the marker's
    touches: bool  # touches the image's edge
    cut: bool  # touches the edge of the window searched (but not the image's)


def _angle(mean_bgr: np.ndarray, chroma: np.ndarray) -> float:
    c = mean_bgr - mean_bgr.mean()
    n = float(np.linalg.norm(c) * np.linalg.norm(chroma))
    return 180.0 if n == 0 else math.degrees(math.acos(max(-1.0, min(1.0, float(c @ chroma) / n))))


def _candidates(image: np.ndarray, weights: np.ndarray, chroma: np.ndarray, origin: tuple[int, int],
                size: tuple[int, int]) -> list[_Candidate]:
    """The blobs of the marker's colour in ``image``, a window of the frame whose top-left is pixel ``origin``
    of a frame of ``size`` (width, height); at most :data:`_MAX_CANDIDATES`, largest first."""
    score = cv2.transform(image.astype(np.float32), weights)
    peak = float(score.max())
    if peak < _MIN_SCORE:
        return []
    mask = (score > max(_MIN_SCORE, 0.5 * peak)).astype(np.uint8)
    closed = cv2.morphologyEx(mask, cv2.MORPH_CLOSE, _CLOSE)
    # pieces a few pixels apart (a disc cut by a cable) are one candidate; its pixels are those of `closed`
    n, labels, stats, _ = cv2.connectedComponentsWithStats(cv2.dilate(closed, _GROUP), connectivity=8)
    order = 1 + np.argsort(-stats[1:, cv2.CC_STAT_AREA])
    found = []
    for k in order[:_MAX_CANDIDATES]:
        c = _candidate(image, score, mask, closed, labels, stats[k], int(k), chroma, origin, size)
        if c is not None:
            found.append(c)
    return found


def _candidate(image: np.ndarray, score: np.ndarray, mask: np.ndarray, closed: np.ndarray, labels: np.ndarray,
               stat: np.ndarray, k: int, chroma: np.ndarray, origin: tuple[int, int],
               size: tuple[int, int]) -> _Candidate | None:
    """One blob's centre, size, shape and colour (None for a speck)."""
    a0, b0, a1, b1 = (int(stat[cv2.CC_STAT_LEFT]), int(stat[cv2.CC_STAT_TOP]),
                      int(stat[cv2.CC_STAT_LEFT] + stat[cv2.CC_STAT_WIDTH]),
                      int(stat[cv2.CC_STAT_TOP] + stat[cv2.CC_STAT_HEIGHT]))
    blob = (labels[b0:b1, a0:a1] == k) & (closed[b0:b1, a0:a1] > 0)
    area = int(blob.sum())
    if area < _MIN_AREA:
        return None
    ys, xs = np.nonzero(blob)
    x0, y0, w, h = a0 + int(xs.min()), b0 + int(ys.min()), int(xs.max() - xs.min()) + 1, int(ys.max() - ys.min()) + 1
    a0, b0 = max(x0 - 3, 0), max(y0 - 3, 0)
    a1, b1 = min(x0 + w + 3, image.shape[1]), min(y0 + h + 3, image.shape[0])
    blob = (labels[b0:b1, a0:a1] == k) & (closed[b0:b1, a0:a1] > 0)
    seen, sc = mask[b0:b1, a0:a1] > 0, score[b0:b1, a0:a1]
    level = float(np.median(sc[blob & seen]))
    near = cv2.dilate(blob.astype(np.uint8), _CLOSE) > 0
    # the blob's own pixels and its anti-aliased edge by their score; pixels the closing filled as marker
    wgt = np.where(blob & ~seen, level, np.clip(sc, 0.0, level) * near)
    total = float(wgt.sum())
    vv, uu = np.mgrid[b0:b1, a0:a1]
    contours, _ = cv2.findContours(blob.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    outline = np.concatenate(contours).reshape(-1, 2).astype(np.float64)
    (cu, cv), rho = cv2.minEnclosingCircle(outline.astype(np.float32))
    radius = rho + 0.5  # the contour runs through the edge pixels' centres, half a pixel inside the edge
    cu, cv, arc_radius, span = _arc_fit(outline, (cu, cv), rho)
    mean_bgr = image[b0:b1, a0:a1][blob & seen].mean(axis=0)
    u0, v0 = origin
    gx0, gy0 = u0 + x0, v0 + y0
    touches = gx0 == 0 or gy0 == 0 or gx0 + w == size[0] or gy0 + h == size[1]
    cut = not touches and (x0 == 0 or y0 == 0 or x0 + w == image.shape[1] or y0 + h == image.shape[0])
    return _Candidate(u0 + float((wgt * uu).sum()) / total, v0 + float((wgt * vv).sum()) / total, float(area),
                      min(1.0, area / (math.pi * radius * radius)), radius, (u0 + a0 + cu, v0 + b0 + cv),
                      arc_radius + 0.5, span, level, _angle(mean_bgr, chroma), touches, cut)


def _arc_fit(outline: np.ndarray, centre: tuple[float, float], rho: float) -> tuple[float, float, float, float]:
    """(u, v, radius, span): the circle fitted (least squares, Kåsa's algebraic fit) to the points of ``outline``
    (px) on its smallest enclosing circle (``centre``, ``rho``), the disc's own edge, not the edge of what hides
    it, and the turn those points span around its centre (degrees)."""
    d = np.hypot(outline[:, 0] - centre[0], outline[:, 1] - centre[1])
    arc = outline[d >= rho - 1.5]
    if len(arc) < 8:
        return centre[0], centre[1], rho, 0.0
    a = np.c_[2 * arc, np.ones(len(arc))]
    (cu, cv, c), *_ = np.linalg.lstsq(a, (arc * arc).sum(axis=1), rcond=None)
    angles = np.sort(np.arctan2(arc[:, 1] - cv, arc[:, 0] - cu))
    gap = float(np.max(np.diff(np.r_[angles, angles[0] + 2 * np.pi])))
    return float(cu), float(cv), math.sqrt(max(c + cu * cu + cv * cv, 0.0)), 360.0 - math.degrees(gap)


def _first_pick(found: list[_Candidate]) -> _Candidate | None:
    """With no history: the largest round blob of the marker's hue."""
    round_ = [c for c in found if c.roundness >= _FIRST_ROUNDNESS and c.angle <= _COLOR_ANGLE]
    return max(round_, key=lambda c: c.area) if round_ else None


def detect_marker(frame: np.ndarray, marker_color: str) -> tuple[float, float, float] | None:
    """The marker in one frame on its own (the whole image, no history): the largest blob of the marker's colour
    that is round (a roundness of at least 0.7) and of its hue (within 30°), as :func:`track` picks it
    in its first frame.

    Parameters
    ----------
    frame : ndarray, shape (h, w, 3)
        A BGR image (uint8).
    marker_color : str
        The marker's colour, "#rrggbb" (not a grey).

    Returns
    -------
    tuple of float or None
        ``(u, v, area)``: its centre in the image (px, the colour-score-weighted centroid) and its pixels (px²);
        None when no such blob is in the picture.

    Raises
    ------
    ValueError
        If ``frame`` is not a BGR image or the colour is grey.
    """
    frame = np.asarray(frame)
    if frame.ndim != 3 or frame.shape[2] != 3:
        raise ValueError(f"frame must be a BGR image of shape (h, w, 3), got shape {frame.shape}")
    size = (frame.shape[1], frame.shape[0])
    pick = _first_pick(_candidates(frame, _score_weights(marker_color), _chroma(marker_color), (0, 0), size))
    return None if pick is None else (pick.u, pick.v, pick.area)


def marker_color_at(image: np.ndarray, u: float, v: float, radius: int = 3) -> str:
    """The marker's colour from a click on it: the median colour of the pixels within ``radius`` of (u, v).

    Parameters
    ----------
    image : ndarray, shape (h, w, 3)
        A BGR image (uint8), e.g. :attr:`VideoReader.first_frame`.
    u, v : float
        The click (px).
    radius : int
        Half the side of the square sampled (px), ≥ 0.

    Returns
    -------
    str
        "#rrggbb".

    Raises
    ------
    ValueError
        If (u, v) lies outside the image or ``image`` is not a BGR image.
    """
    image = np.asarray(image)
    if image.ndim != 3 or image.shape[2] != 3:
        raise ValueError(f"image must be a BGR image of shape (h, w, 3), got shape {image.shape}")
    radius = integer("radius", radius, lo=0)
    h, w = image.shape[:2]
    if not (0 <= u <= w - 1 and 0 <= v <= h - 1):
        raise ValueError(f"the click ({u:g}, {v:g}) px lies outside the {w} × {h} px image; click on the marker")
    iu, iv = int(round(u)), int(round(v))
    patch = image[max(iv - radius, 0):iv + radius + 1, max(iu - radius, 0):iu + radius + 1].reshape(-1, 3)
    b, g, r = (int(round(c)) for c in np.median(patch, axis=0))
    return f"#{r:02x}{g:02x}{b:02x}"


class _Look(NamedTuple):
    """The marker's recent appearance: medians over its last ok frames (the columns of ``_Memory.looks``)."""

    area: float
    roundness: float
    level: float
    radius: float


class _Memory:
    """What the tracker knows of the marker: where it was last found, its motion and its recent appearance."""

    def __init__(self, size: tuple[int, int]):
        self.size = size
        self.found: list[tuple[int, float, float]] = []  # (frame, u, v) of the last two frames found
        self.looks: list[tuple[float, float, float, float]] = []
        self.look: _Look | None = None  # the medians of `looks`
        self.at_edge = False  # the marker was last seen at the image's edge

    def prediction(self, frame: int) -> tuple[float, float, float] | None:
        """(u, v, bound): where the marker should be in ``frame`` and how far from there it can be (px)."""
        look = self.look
        if not self.found or look is None:
            return None
        k, u, v = self.found[-1]
        du = dv = 0.0
        if len(self.found) == 2:
            k0, u0, v0 = self.found[0]
            du, dv = (u - u0) / (k - k0), (v - v0) / (k - k0)
        gap = frame - k
        r = look.radius
        return u + gap * du, v + gap * dv, r + gap * (math.hypot(du, dv) + _MOTION_RADII * r)

    def window(self, frame: int) -> tuple[int, int, int, int] | None:
        """The part of the frame searched: around the prediction when the marker was found in the last frame,
        else (None) the whole frame."""
        pred = self.prediction(frame)
        if pred is None or self.found[-1][0] != frame - 1:
            return None
        u, v, bound = pred
        half = bound + self.look.radius + 4.0  # type: ignore[union-attr]
        a0, b0 = int(max(u - half, 0)), int(max(v - half, 0))
        a1, b1 = int(min(u + half + 1, self.size[0])), int(min(v + half + 1, self.size[1]))
        return (a0, b0, a1, b1) if a1 - a0 > 4 and b1 - b0 > 4 else None

    def seen(self, frame: int, c: _Candidate, quality: str) -> None:
        u, v = (c.u, c.v) if quality == "ok" else c.centre
        self.found = [*self.found[-1:], (frame, u, v)]
        if quality == "ok" or not self.looks:
            self.looks = [*self.looks[-_HISTORY + 1:], (c.area, c.roundness, c.level, c.arc_radius)]
            self.look = _Look(*(float(m) for m in np.median(np.array(self.looks), axis=0)))


def _times(ratio: float) -> str:
    return f"{ratio:.0f}×" if ratio >= 2 else f"{ratio:.1f}×"


def _judge(c: _Candidate, look: _Look, pred: tuple[float, float, float]) -> tuple[str, str]:
    """(quality, reason) of one candidate against the marker's recent appearance and motion."""
    shade = c.level / look.level
    if c.angle > _COLOR_ANGLE or not _COLOUR_TOLERANCE <= shade <= 1.0 / _COLOUR_TOLERANCE:
        return "lost", (f"marker hidden: an object of another colour where it should be (hue {c.angle:.0f}° "
                        f"off, colour score {_times(shade)} the marker's)")
    ratio = c.area / look.area
    if ratio > _MAX_AREA:
        return "lost", f"an object of the marker's colour, {_times(ratio)} its area"
    pu, pv, bound = pred
    distance = math.hypot(c.u - pu, c.v - pv)
    if distance > bound:
        return "lost", f"a candidate {distance:.0f} px from where the marker can be (at most {bound:.0f} px)"
    r = look.radius
    outline = c.span >= _MIN_ARC and abs(c.arc_radius - r) <= _RADIUS_TOLERANCE * r
    agree = outline and math.hypot(c.u - c.centre[0], c.v - c.centre[1]) <= max(1.0, _CENTRE_AGREEMENT * r)
    if ratio >= _PARTIAL_AREA and c.roundness >= _ROUNDNESS_TOLERANCE * look.roundness and agree and not c.touches:
        return "ok", ""
    if ratio >= _MIN_VISIBLE and outline:
        if c.touches:
            return "partial", "the marker touches the image's edge; centre from its outline"
        return "partial", (f"the marker shows {c.area:.0f} px of its usual {look.area:.0f} (occluded?); centre "
                           "from its outline")
    if c.touches:
        return "lost", f"left the picture ({ratio:.0%} of the marker in view)"
    if ratio >= _MIN_VISIBLE:
        return "lost", (f"marker partly hidden ({ratio:.0%} of its area visible) and less than {_MIN_ARC:.0f}° of its "
                        "outline: its centre cannot be trusted")
    return "lost", f"marker hidden ({ratio:.0%} of its area visible)"


_RANK = {"ok": 0, "partial": 1, "lost": 2}


def _choose(found: list[_Candidate], memory: _Memory, frame: int) -> tuple[_Candidate | None, str, str]:
    """(the marker or None, quality, reason) among the candidates of one frame."""
    look, pred = memory.look, memory.prediction(frame)
    if look is None or pred is None:
        pick = _first_pick(found)
        if pick is None:
            return None, "lost", ("no pixel of the marker's colour" if not found else
                                  "no round blob of the marker's colour (yet)")
        return pick, ("partial" if pick.touches else "ok"), ("the marker touches the image's edge" if pick.touches
                                                             else "")
    pu, pv, bound = pred
    judged = sorted(((_judge(c, look, pred), math.hypot(c.u - pu, c.v - pv), c) for c in found),
                    key=lambda j: (_RANK[j[0][0]], j[1]))
    if judged and judged[0][0][0] != "lost":
        (quality, why), _, c = judged[0]
        return c, quality, why
    near = [j for j in judged if j[1] <= bound]
    w, h = memory.size
    # it was at the image's edge and can be beyond it by now
    leaving = memory.at_edge and min(pu, pv, w - 1 - pu, h - 1 - pv) <= bound
    if near and not (leaving and near[0][0][1].startswith("marker hidden")):
        return None, "lost", near[0][0][1]
    r = look.radius
    if leaving or not (-r <= pu <= w - 1 + r and -r <= pv <= h - 1 + r):
        return None, "lost", "left the picture"
    if not found:
        return None, "lost", "no pixel of the marker's colour"
    (_, why), distance, _ = min(judged, key=lambda j: j[1])
    if why.startswith("a candidate"):
        return None, "lost", f"marker hidden; {why}"
    return None, "lost", (f"marker hidden; the nearest candidate, {distance:.0f} px from where the marker can be "
                          f"(at most {bound:.0f} px), is {why}")


def _locate(frame: np.ndarray, index: int, weights: np.ndarray, chroma: np.ndarray,
            memory: _Memory) -> tuple[_Candidate | None, str, str]:
    """(the marker or None, quality, reason) for frame ``index``."""
    win = memory.window(index)
    if win is not None:
        a0, b0, a1, b1 = win
        found = _candidates(frame[b0:b1, a0:a1], weights, chroma, (a0, b0), memory.size)
        if found and not any(c.cut for c in found):
            pick, quality, why = _choose(found, memory, index)
            if pick is not None:
                return pick, quality, why
    return _choose(_candidates(frame, weights, chroma, (0, 0), memory.size), memory, index)


def track(path: str | os.PathLike[str], calibration: PlaneCalibration, marker_color: str = "#1ec83c", *,
          progress: Callable[[int, int], None] | None = None) -> TrackedPath:
    """Track the marker of ``marker_color`` through the video at ``path`` (streamed: one frame in memory at a time).

    A blob is taken for the marker only when it passes the gates of the module's docstring (colour, area,
    roundness, motion); a frame where none does is "lost", with the reason, and no position.

    Parameters
    ----------
    path : str or os.PathLike
        The video file (mp4 or avi).
    calibration : PlaneCalibration
        The camera calibrated on the robot's plane (:func:`cdpr.video.calibrate`), for this video's image size.
    marker_color : str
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
    weights, chroma = _score_weights(marker_color), _chroma(marker_color)
    reader = VideoReader(path)
    if tuple(calibration.image_size) != reader.size:
        reader.close()
        raise ValueError(f"calibration is for a {calibration.image_size[0]} × {calibration.image_size[1]} px "
                         f"image but {reader.path.name} is {reader.size[0]} × {reader.size[1]} px: calibrate "
                         "with points from this video")
    memory = _Memory(reader.size)
    us: list[float] = []
    vs: list[float] = []
    quality: list[str] = []
    reasons: list[str] = []
    for i, frame in enumerate(reader):
        blob, q, why = _locate(frame, i, weights, chroma, memory)
        if blob is not None:
            memory.seen(i, blob, q)
            memory.at_edge = blob.touches
        elif why.startswith("left the picture"):
            memory.at_edge = True
        u, v = (math.nan, math.nan) if blob is None else (blob.u, blob.v) if q == "ok" else blob.centre
        us.append(u)
        vs.append(v)
        quality.append(q)
        reasons.append(why)
        if progress is not None and (i + 1) % 30 == 0:
            progress(i + 1, reader.frame_count)
    if progress is not None:
        progress(len(us), reader.frame_count)
    u_px, v_px = np.array(us), np.array(vs)
    if not np.isfinite(u_px).any():
        raise ValueError(f"{reader.path.name}: the marker (colour {marker_color}) was found in none of its {u_px.size} "
                         "frames; pick the marker's colour from the video (or light it better)")
    x, y = calibration.to_frame(u_px, v_px)
    return TrackedPath(np.arange(u_px.size) / reader.fps, x, y, u_px, v_px, tuple(quality), tuple(reasons),
                       reader.fps, reader.path.name, calibration=calibration)


def _csv_text(path: TrackedPath) -> str:
    """:meth:`TrackedPath.csv`'s text."""
    buf = io.StringIO()
    buf.writelines(f"# {line}\n" for line in _calibration_lines(path.calibration))
    out = csv.writer(buf, lineterminator="\n")
    out.writerow(["time_s", "x_m", "y_m", "u_px", "v_px", "quality", "reason"])
    for row in zip(path.t, path.x, path.y, path.u, path.v, path.quality, path.reasons, strict=True):
        t, x, y, u, v, q, why = row
        out.writerow([f"{t:.6f}", *("" if math.isnan(c) else f"{c:.6f}" for c in (x, y)),
                      *("" if math.isnan(c) else f"{c:.3f}" for c in (u, v)), q, why])
    return buf.getvalue()


def _calibration_lines(cal: PlaneCalibration | None) -> list[str]:
    """What :meth:`TrackedPath.csv` says of the calibration: one line per point, then the lens."""
    if cal is None or cal.pixels is None or cal.points is None:
        return []
    lines = [f"calibration point {k}: pixel ({u:.3f}, {v:.3f}) px = frame ({x:.6f}, {y:.6f}) m; residual "
             f"{r_px:.3f} px, {1e3 * r_m:.3f} mm"
             for k, ((u, v), (x, y), r_px, r_m) in enumerate(zip(cal.pixels, cal.points, cal.residuals_px,
                                                                 cal.residuals_m, strict=True), start=1)]
    lens = cal.lens
    lines.append("lens: none" if lens is None else
                 f"lens: k1 = {lens.k1:.6g}, focal {lens.focal:.1f} px, centre ({lens.centre[0]:.1f}, "
                 f"{lens.centre[1]:.1f}) px (OpenCV's radial model)")
    return lines


def _write_atomically(out: Path, data: bytes) -> Path:
    """``data`` to ``out``: a temporary file beside it, then renamed (``out`` is the old file or the new one)."""
    fd, tmp = tempfile.mkstemp(prefix=f".{out.name}.", suffix=".partial", dir=out.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, out)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return out
