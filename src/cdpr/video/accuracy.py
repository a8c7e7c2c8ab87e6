"""How accurate the video measurement is: tracked paths against the truth of synthetic videos, and its budget.

:func:`path_error` compares a :class:`cdpr.video.TrackedPath` with the true
positions its video was rendered from (never with another tracking), frame
by frame; :func:`filmed_error` gives a filmed path's deviation and end-point
error as chapter 4 gives a simulated move's (:class:`cdpr.motion.budget.MoveError`);
:func:`measure_move` renders a simulated move
(:func:`cdpr.video.render_move`), tracks it (:func:`cdpr.video.track`) and
compares, calibrated with the renderer's exact corners and lens or, as a
person does it, from :class:`TypedPoints` (whole pixels a pixel off, snapped,
the lens estimated from the frame: :func:`cdpr.video.calibrate_on_frame`).
:func:`deviation_uncertainty` is what the calibration's own
error does to a tracked path's largest deviation. The method's own error budget has two parts:
:func:`calibration_budget`, what the calibration (typed corners, with and without snapping), the lens (ignored,
estimated or true) and the compression (mp4v, H.264) add to the error of one tracked path; and :func:`error_study`,
how the error grows as one setting of the camera or the marker changes — the
marker's size, the resolution, the frame rate (with a half-frame exposure,
the usual 180° shutter, so slower video blurs more), the exposure alone
(motion blur) and the camera's tilt.

The tracking itself works in pixels and does not depend on the calibration, so :func:`calibration_budget` tracks
each video once and maps its pixels (u, v) through each calibration (:meth:`cdpr.video.PlaneCalibration.to_frame`);
only another codec needs another render.
"""

from __future__ import annotations

import dataclasses
import math
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .._validate import integer, non_negative, one_of
from ..model.robot import Robot
from ..motion.budget import MoveError
from ..motion.simulation import MoveResult
from .calibration import Lens, PlaneCalibration, calibrate, frame_corners
from .lens import FrameCalibration, calibrate_on_frame
from .rendering import Camera, SyntheticVideo, render_move
from .tracking import TrackedPath, VideoReader, track

__all__ = ["PathError", "VideoMeasurement", "ErrorStudy", "STUDY_PARAMETERS", "DeviationUncertainty", "TypedPoints",
           "BudgetRow", "CalibrationBudget", "BUDGET_CALIBRATIONS", "CODEC_CALIBRATIONS", "path_error", "filmed_error",
           "measure_move", "error_study", "deviation_uncertainty", "calibration_budget"]

#: The settings :func:`error_study` varies, with their unit.
STUDY_PARAMETERS = {"marker_diameter": "m", "height": "px", "fps": "1/s", "exposure": "s", "tilt": "degrees"}


@dataclass(frozen=True)
class PathError:
    """A tracked path against the truth, over the frames where the marker was found.

    Attributes
    ----------
    rms, worst : float
        Root-mean-square and largest distance between tracked and true position (m).
    n_compared : int
        Frames compared (found).
    n_lost : int
        Frames lost (not compared).
    """

    rms: float
    worst: float
    n_compared: int
    n_lost: int


@dataclass(frozen=True)
class VideoMeasurement:
    """A simulated move filmed, tracked and compared with the truth.

    Attributes
    ----------
    video : SyntheticVideo
        The rendered video and its truth.
    tracked : TrackedPath
        What the tracker measured on it.
    error : PathError
        ``tracked`` against ``video``'s truth.
    frame_calibration : FrameCalibration or None
        How the calibration was made from typed points (:class:`TypedPoints`); None when ``tracked`` used the
        renderer's exact corners and lens (:attr:`cdpr.video.SyntheticVideo.calibration`).
    """

    video: SyntheticVideo
    tracked: TrackedPath
    error: PathError
    frame_calibration: FrameCalibration | None = None


@dataclass(frozen=True)
class ErrorStudy:
    """The tracking error as one setting changes.

    Attributes
    ----------
    parameter : str
        The setting varied (a key of :data:`STUDY_PARAMETERS`).
    unit : str
        Its unit.
    values : ndarray
        Its values.
    rms, worst : ndarray
        The error at each value (m).
    pixel : ndarray
        The side of one pixel at the move's middle at each value (m).
    """

    parameter: str
    unit: str
    values: np.ndarray
    rms: np.ndarray
    worst: np.ndarray
    pixel: np.ndarray


def path_error(tracked: TrackedPath, t: ArrayLike, x: ArrayLike, y: ArrayLike) -> PathError:
    """The distance between ``tracked`` and the true positions (x, y) at the same frame times ``t``.

    Parameters
    ----------
    tracked : TrackedPath
        The measurement.
    t : array_like, shape (n,)
        The true path's frame times (s), those of the video.
    x, y : array_like, shape (n,)
        The true positions (m).

    Raises
    ------
    ValueError
        If the truth does not have one time per tracked frame, at the same times, or no frame was found.
    """
    t, x, y = (np.asarray(a, float) for a in (t, x, y))
    if t.shape != tracked.t.shape or not np.allclose(t, tracked.t, atol=1e-6):
        raise ValueError(f"t must be the tracked path's {tracked.n_frames} frame times, got {t.size} times")
    ok = tracked.found
    if not ok.any():
        raise ValueError(f"tracked has no frame with the marker found ({tracked.source})")
    d = np.hypot(tracked.x[ok] - x[ok], tracked.y[ok] - y[ok])
    return PathError(float(np.sqrt(np.mean(d * d))), float(d.max()), int(ok.sum()), tracked.n_lost)


def filmed_error(x: ArrayLike, y: ArrayLike, move: MoveResult) -> MoveError:
    """The deviation and end-point error of a filmed path (x, y) against ``move``'s desired path, in % of its
    length: :meth:`cdpr.motion.budget.MoveError.of` with (x, y) in place of the simulated path, so exactly as
    chapter 4 gives a simulated move's two errors.

    Positions that are NaN (frames lost) are left out; the end-point error is that of the last position kept.

    Parameters
    ----------
    x, y : array_like, shape (n,)
        The path (m), e.g. a :class:`cdpr.video.TrackedPath`'s ``x`` and ``y`` or a video's truth.
    move : MoveResult
        The move filmed (its start, end and length are read).

    Raises
    ------
    ValueError
        If x and y differ in length or hold no finite position.
    """
    x, y = (np.asarray(a, float).ravel() for a in (x, y))
    if x.shape != y.shape:
        raise ValueError(f"x and y must be the same length, got {x.size} and {y.size} positions")
    kept = np.isfinite(x) & np.isfinite(y)
    if not kept.any():
        raise ValueError("x, y hold no finite position (every frame lost): nothing to compare with the move")
    return MoveError.of(dataclasses.replace(move, simulated=np.array([x[kept], y[kept]])))


@dataclass(frozen=True)
class TypedPoints:
    """Calibration points given as a person gives them, and the calibration made from them on the first frame.

    Each coordinate of each true calibration point (:attr:`cdpr.video.SyntheticVideo.pixels`) is moved by a seeded
    uniform draw in [-pixel_error, pixel_error] px and rounded to a whole pixel, as typed from a first frame
    shown with a pixel grid (so up to pixel_error + 0.5 px off per coordinate); then
    :func:`cdpr.video.calibrate_on_frame` snaps them (or not) and resolves the lens.

    Parameters
    ----------
    pixel_error : float
        Half-width of the error drawn on each coordinate before rounding (px), >= 0.
    seed : int
        Of the draw, >= 0.
    snap : bool
        Snap the points to their marks (:func:`cdpr.video.snap_points`).
    lens : str or Lens
        As :func:`cdpr.video.calibrate_on_frame`: "auto" (estimated from the frame's edges), "none", a number k1,
        a camera.json path, or a :class:`cdpr.video.Lens`.
    """

    pixel_error: float = 1.0
    seed: int = 0
    snap: bool = True
    lens: str | Lens = "auto"

    def __post_init__(self) -> None:
        object.__setattr__(self, "pixel_error", non_negative("pixel_error", self.pixel_error, "px"))
        object.__setattr__(self, "seed", integer("seed", self.seed, lo=0))

    def typed(self, pixels: ArrayLike) -> np.ndarray:
        """The points as typed: ``pixels`` (px, shape (n, 2)) each coordinate off by the seeded draw, rounded.

        Parameters
        ----------
        pixels : array_like, shape (n, 2)
            The true points (px).
        """
        true = np.asarray(pixels, float)
        rng = np.random.default_rng(self.seed)
        return np.round(true + rng.uniform(-self.pixel_error, self.pixel_error, true.shape))

    def calibrate(self, video: SyntheticVideo, image: np.ndarray | None = None) -> FrameCalibration:
        """Calibrate ``video``'s camera from its calibration points as typed (:func:`cdpr.video.calibrate_on_frame`).

        Parameters
        ----------
        video : SyntheticVideo
            The video (its true calibration pixels and frame points).
        image : ndarray, optional
            Its first frame (BGR, uint8); read from ``video.path`` if not given.
        """
        if image is None:
            with VideoReader(video.path) as reader:
                image = reader.first_frame
        points = frame_corners(video.robot) if video.points is None else video.points
        return calibrate_on_frame(image, self.typed(video.pixels), points, self.lens, snap=self.snap)


def measure_move(path: str | os.PathLike[str], robot: Robot, move: MoveResult, camera: Camera | None = None, *,
                 points: TypedPoints | None = None, **kwargs: Any) -> VideoMeasurement:
    """Render ``move`` to ``path``, calibrate, track it, and compare with its truth.

    Parameters
    ----------
    path : str or os.PathLike
        The .mp4 file to write.
    robot : Robot
        The robot simulated.
    move : MoveResult
        The simulated move.
    camera : Camera, optional
        The camera (:class:`Camera`'s defaults if not given).
    points : TypedPoints, optional
        Calibrate from the corners as a person gives them (typed, snapped, the lens resolved on the first frame);
        by default the video's own calibration, the renderer's exact corners and lens.
    **kwargs
        Passed to :func:`render_move` (``seed``, ``marker_color``, ``marker_diameter``, ``duration``, ``disturbances``).
    """
    video = render_move(path, robot, move, camera, **kwargs)
    made = points.calibrate(video) if points is not None else None
    tracked = track(video.path, made.calibration if made is not None else video.calibration, video.marker_color)
    return VideoMeasurement(video, tracked, path_error(tracked, video.t, video.x, video.y), made)


def _setting(camera: Camera, parameter: str, value: float) -> tuple[Camera, dict]:
    """The camera and the render arguments with ``parameter`` set to ``value``."""
    if parameter == "marker_diameter":
        return camera, {"marker_diameter": float(value)}
    if parameter == "height":
        h = int(round(value))
        return dataclasses.replace(camera, height=h, width=int(round(h * camera.width / camera.height))), {}
    if parameter == "fps":
        return dataclasses.replace(camera, fps=float(value), exposure=0.5 / float(value)), {}
    changes: dict[str, Any] = {parameter: float(value)}
    return dataclasses.replace(camera, **changes), {}


def error_study(parameter: str, values: ArrayLike, robot: Robot, move: MoveResult, camera: Camera | None = None, *,
                duration: float | None = None, seed: int = 0,
                workdir: str | os.PathLike[str] | None = None) -> ErrorStudy:
    """The tracking error of ``move``'s synthetic video as ``parameter`` takes each of ``values``.

    Parameters
    ----------
    parameter : str
        One of :data:`STUDY_PARAMETERS`: ``"marker_diameter"`` (m), ``"height"`` (image height in px, the
        width keeping the aspect ratio), ``"fps"`` (1/s, with an exposure of half a frame), ``"exposure"``
        (s) or ``"tilt"`` (degrees).
    values : array_like
        Its values.
    robot : Robot
        The robot simulated.
    move : MoveResult
        The simulated move filmed.
    camera : Camera, optional
        The other settings (:class:`Camera`'s defaults if not given).
    duration : float, optional
        Seconds of the move filmed (all of it by default).
    seed : int
        Of the noise (the same for every value).
    workdir : str or os.PathLike, optional
        Where the videos are written (a temporary folder, removed after, by default).
    """
    one_of("parameter", parameter, tuple(STUDY_PARAMETERS))
    camera = camera or Camera()
    values = np.atleast_1d(np.asarray(values, float))
    mid = 0.5 * (np.asarray(move.start) + np.asarray(move.end))
    rms, worst, pixel = [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(workdir) if workdir is not None else Path(tmp)
        for k, value in enumerate(values):
            cam, extra = _setting(camera, parameter, value)
            m = measure_move(folder / f"study_{parameter}_{k}.mp4", robot, move, cam, seed=seed,
                             duration=duration, **extra)
            rms.append(m.error.rms)
            worst.append(m.error.worst)
            pixel.append(m.video.calibration.pixel_size(*mid))
    return ErrorStudy(parameter, STUDY_PARAMETERS[parameter], values, np.array(rms), np.array(worst),
                      np.array(pixel))


@dataclass(frozen=True)
class DeviationUncertainty:
    """A tracked path's largest deviation and its uncertainty from the calibration points' pixel error.

    Attributes
    ----------
    max_deviation : float
        The largest deviation from the straight line between the path's ends, with the calibration as given (m).
    sigma : float
        Its standard deviation when every calibration point moves by up to ``pixel_error`` (m).
    pixel_error : float
        The error on each coordinate of each calibration point (px).
    samples : int
        Monte Carlo draws.
    """

    max_deviation: float
    sigma: float
    pixel_error: float
    samples: int = 200

    def __str__(self) -> str:
        """"largest deviation 13.9 ± 0.4 mm": in mm, to the decimal that shows the uncertainty's first digit
        (one to three decimals)."""
        sigma_mm = 1e3 * self.sigma
        digits = 1 if sigma_mm <= 0 else int(min(3, max(1, -math.floor(math.log10(sigma_mm)))))
        return f"largest deviation {1e3 * self.max_deviation:.{digits}f} ± {sigma_mm:.{digits}f} mm"


def _remapped(tracked: TrackedPath, calibration: PlaneCalibration) -> TrackedPath:
    """``tracked`` with its pixels (u, v) mapped to the frame through ``calibration`` (lost frames stay NaN)."""
    x, y = calibration.to_frame(tracked.u, tracked.v)
    return dataclasses.replace(tracked, x=x, y=y, calibration=calibration)


def _max_deviation(tracked: TrackedPath, calibration: PlaneCalibration) -> float:
    return _remapped(tracked, calibration).max_deviation


def deviation_uncertainty(tracked: TrackedPath, calibration: PlaneCalibration, pixel_error: float = 1.0, *,
                          samples: int = 200, seed: int = 0) -> DeviationUncertainty:
    """The largest deviation of ``tracked`` and its standard deviation from a ±``pixel_error`` error on each
    calibration point (Monte Carlo, seeded).

    Each draw moves every coordinate of every calibration point (``calibration.pixels``) by an independent
    uniform error in [-pixel_error, pixel_error] px (what "a pixel off" means for a clicked point), calibrates
    again with the same frame points and lens, maps the tracked pixels (u, v) to the frame and takes the largest
    deviation; ``sigma`` is the standard deviation of those.

    Parameters
    ----------
    tracked : TrackedPath
        The tracked path (its pixels u, v are re-mapped).
    calibration : PlaneCalibration
        The calibration it was tracked with, made by :func:`cdpr.video.calibrate` (it keeps its points).
    pixel_error : float
        Half-width of the uniform error on each coordinate (px), >= 0.
    samples : int
        Monte Carlo draws, >= 2.
    seed : int
        Of the draws, >= 0.

    Returns
    -------
    DeviationUncertainty

    Raises
    ------
    ValueError
        If the calibration keeps no points, or an argument is out of range.
    """
    pixel_error = non_negative("pixel_error", pixel_error, "px")
    samples = integer("samples", samples, lo=2)
    seed = integer("seed", seed, lo=0)
    pixels, points = calibration._kept()
    rng = np.random.default_rng(seed)
    dev = np.empty(samples)
    for k in range(samples):
        moved = pixels + rng.uniform(-pixel_error, pixel_error, pixels.shape)
        dev[k] = _max_deviation(tracked, calibrate(moved, points, calibration.image_size, calibration.lens))
    return DeviationUncertainty(_max_deviation(tracked, calibration), float(np.std(dev, ddof=1)), pixel_error,
                                samples)


#: The calibrations :func:`calibration_budget` compares, as (corners, lens): the renderer's exact corners and lens
#: (the tracking's own floor); the corners typed, as given; typed and snapped; snapped with the lens ignored; and
#: snapped with the lens estimated from the frame's edges (what a person filming a robot does).
BUDGET_CALIBRATIONS = (("exact", "true"), ("typed", "true"), ("typed, snapped", "true"), ("typed, snapped", "none"),
                       ("typed, snapped", "estimated"))
#: The calibrations :func:`calibration_budget` compares on each re-rendered codec: the compression's own floor and
#: what a person gets.
CODEC_CALIBRATIONS = (BUDGET_CALIBRATIONS[0], BUDGET_CALIBRATIONS[-1])


@dataclass(frozen=True)
class BudgetRow:
    """One condition of :func:`calibration_budget` and the tracked path's error under it.

    Attributes
    ----------
    corners : str
        How the calibration points were given: "exact" (the renderer's sub-pixel corners), "typed" (whole pixels,
        :class:`TypedPoints`) or "typed, snapped" (then snapped to their marks).
    lens : str
        "true" (the renderer's lens), "none" (ignored) or "estimated" (from the frame's edges,
        :func:`cdpr.video.estimate_lens`).
    codec : str
        "mp4v" or "H.264 crf N".
    rms, worst : float
        The tracked path against the truth over the frames found (m): RMS over every draw's frames, largest over
        every draw.
    deviation : float
        The filmed path's largest deviation from the desired path (% of the move's length,
        :func:`filmed_error`), the mean over the draws.
    deviation_sd : float
        Its standard deviation over the draws (%); 0 for one draw.
    end : float
        The filmed path's end-point error (% of the move's length, :func:`filmed_error`), the mean over the draws.
    draws : int
        Calibrations compared (1 for the exact corners, else the typed draws).
    """

    corners: str
    lens: str
    codec: str
    rms: float
    worst: float
    deviation: float
    deviation_sd: float
    end: float
    draws: int


@dataclass(frozen=True)
class CalibrationBudget:
    """What the calibration, the lens and the compression add to the error of one filmed move.

    Attributes
    ----------
    rows : tuple of BudgetRow
        One per :data:`BUDGET_CALIBRATIONS` on the measured video, then one per :data:`CODEC_CALIBRATIONS` on each
        re-rendered codec.
    truth : MoveError
        The true path's deviation and end-point error (% of the move's length), the floor of what a filmed path
        can show.
    pixel_error : float
        Of :class:`TypedPoints` (px): each coordinate up to pixel_error + 0.5 px off.
    draws : int
        Seeded draws of the typed points (seeds ``seed`` to ``seed + draws - 1``).
    pixel : float
        The side of one pixel at the move's middle (m).
    """

    rows: tuple[BudgetRow, ...]
    truth: MoveError
    pixel_error: float
    draws: int
    pixel: float

    @property
    def codecs(self) -> tuple[str, ...]:
        """The codecs compared, in order."""
        return tuple(dict.fromkeys(r.codec for r in self.rows))

    def row(self, corners: str, lens: str, codec: str = "mp4v") -> BudgetRow:
        """The row of one condition.

        Parameters
        ----------
        corners, lens : str
            One of :data:`BUDGET_CALIBRATIONS`.
        codec : str
            One of :attr:`codecs`.

        Raises
        ------
        ValueError
            If there is no such row.
        """
        for r in self.rows:
            if (r.corners, r.lens, r.codec) == (corners, lens, codec):
                return r
        raise ValueError(f"no row with corners {corners!r}, lens {lens!r} and codec {codec!r}: corners and lens are "
                         f"one of {list(BUDGET_CALIBRATIONS)}, codec one of {list(self.codecs)}")


def _codec(video: SyntheticVideo) -> str:
    crf = video.disturbances.crf
    return "mp4v" if crf is None else f"H.264 crf {crf}"


def _calibrations(video: SyntheticVideo, corners: str, lens: str, seeds: range,
                  pixel_error: float) -> list[PlaneCalibration]:
    """The calibrations of one condition of :data:`BUDGET_CALIBRATIONS`, one per seed (one for exact corners)."""
    if corners == "exact":
        return [video.calibration]
    with VideoReader(video.path) as reader:
        image = reader.first_frame
    spec: str | Lens = {"true": video.calibration.lens or "none", "none": "none", "estimated": "auto"}[lens]
    snap = corners == "typed, snapped"
    return [TypedPoints(pixel_error, s, snap, spec).calibrate(video, image).calibration for s in seeds]


def _budget_row(m: VideoMeasurement, move: MoveResult, corners: str, lens: str, seeds: range,
                pixel_error: float) -> BudgetRow:
    """One row of :func:`calibration_budget`: ``m``'s tracked pixels mapped through each calibration."""
    errors, filmed = [], []
    for cal in _calibrations(m.video, corners, lens, seeds, pixel_error):
        path = _remapped(m.tracked, cal)
        errors.append(path_error(path, m.video.t, m.video.x, m.video.y))
        filmed.append(filmed_error(path.x, path.y, move))
    dev = np.array([f.deviation for f in filmed])
    return BudgetRow(corners, lens, _codec(m.video), float(np.sqrt(np.mean([e.rms ** 2 for e in errors]))),
                     max(e.worst for e in errors), float(dev.mean()), float(dev.std(ddof=1)) if dev.size > 1 else 0.0,
                     float(np.mean([f.end for f in filmed])), len(errors))


def _rendered_again(m: VideoMeasurement, move: MoveResult, crf: int, path: Path) -> VideoMeasurement:
    """``m``'s video rendered again as H.264 at ``crf`` (the same scene, seed and length), tracked with its exact
    calibration."""
    v = m.video
    again = render_move(path, v.robot, move, v.camera, seed=v.seed, marker_color=v.marker_color,
                        marker_diameter=v.marker_diameter, duration=float(v.t[-1]),
                        disturbances=dataclasses.replace(v.disturbances, crf=crf))
    tracked = track(again.path, again.calibration, again.marker_color)
    return VideoMeasurement(again, tracked, path_error(tracked, again.t, again.x, again.y))


def calibration_budget(measurement: VideoMeasurement, move: MoveResult, *, draws: int = 10,
                       pixel_error: float = 1.0, seed: int = 0, crfs: tuple[int, ...] = (23, 28),
                       workdir: str | os.PathLike[str] | None = None) -> CalibrationBudget:
    """What the calibration, the lens and the compression add to the error of ``measurement``'s filmed move.

    For each calibration of :data:`BUDGET_CALIBRATIONS` the path tracked once (in pixels, which do not depend on
    the calibration) is mapped to the frame again (:meth:`cdpr.video.PlaneCalibration.to_frame`) and compared
    with the video's truth; typed corners are ``draws`` seeded draws of :class:`TypedPoints`, the same draws for
    every row. The video is then rendered again as H.264 at each of ``crfs`` (the same scene and seed), tracked
    once and compared the same way under :data:`CODEC_CALIBRATIONS`, each calibration made on that video's own
    first frame.

    Parameters
    ----------
    measurement : VideoMeasurement
        A synthetic video and its tracked path (:func:`measure_move`, with any calibration).
    move : MoveResult
        The move filmed (its desired path for the deviation; rendered again for each codec).
    draws : int
        Seeded draws of the typed corners, >= 2.
    pixel_error : float
        Of :class:`TypedPoints` (px), >= 0.
    seed : int
        Of the first draw, >= 0 (the draws are seeds ``seed`` to ``seed + draws - 1``).
    crfs : tuple of int
        The H.264 constant rate factors rendered again, each in [0, 51]; () for none.
    workdir : str or os.PathLike, optional
        Where the re-rendered videos are written (a temporary folder, removed after, by default).

    Returns
    -------
    CalibrationBudget

    Raises
    ------
    ValueError
        If an argument is out of range, or a typed point falls outside the picture.
    """
    draws = integer("draws", draws, lo=2)
    pixel_error = non_negative("pixel_error", pixel_error, "px")
    seeds = range(integer("seed", seed, lo=0), seed + draws)
    crfs = tuple(integer("crfs", c, lo=0, hi=51) for c in crfs)
    rows = [_budget_row(measurement, move, c, lens, seeds, pixel_error) for c, lens in BUDGET_CALIBRATIONS]
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(workdir) if workdir is not None else Path(tmp)
        for crf in (c for c in crfs if c != measurement.video.disturbances.crf):
            again = _rendered_again(measurement, move, crf, folder / f"budget_crf{crf}.mp4")
            rows += [_budget_row(again, move, c, lens, seeds, pixel_error) for c, lens in CODEC_CALIBRATIONS]
    v = measurement.video
    mid = 0.5 * (np.asarray(move.start) + np.asarray(move.end))
    return CalibrationBudget(tuple(rows), filmed_error(v.x, v.y, move), pixel_error, draws,
                             v.calibration.pixel_size(*mid))
