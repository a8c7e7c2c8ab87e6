"""How accurate the video measurement is: tracked paths against the truth of synthetic videos, and its budget.

:func:`path_error` compares a :class:`cdpr.video.TrackedPath` with the true
positions its video was rendered from (never with another tracking), frame
by frame; :func:`measure_move` renders a simulated move
(:func:`cdpr.video.render_move`), tracks it (:func:`cdpr.video.track`) and
compares. :func:`deviation_uncertainty` is what the calibration's own
error does to a tracked path's largest deviation. :func:`error_study` is the method's own error budget: how that
error grows as one setting of the camera or the marker changes — the
marker's size, the resolution, the frame rate (with a half-frame exposure,
the usual 180° shutter, so slower video blurs more), the exposure alone
(motion blur) and the camera's tilt.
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
from ..motion.simulation import MoveResult
from .calibration import PlaneCalibration, calibrate
from .rendering import Camera, SyntheticVideo, render_move
from .tracking import TrackedPath, track

__all__ = ["PathError", "VideoMeasurement", "ErrorStudy", "STUDY_PARAMETERS", "DeviationUncertainty", "path_error",
           "measure_move", "error_study", "deviation_uncertainty"]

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
    """

    video: SyntheticVideo
    tracked: TrackedPath
    error: PathError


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


def measure_move(path: str | os.PathLike[str], robot: Robot, move: MoveResult, camera: Camera | None = None,
                 **kwargs: Any
                 ) -> VideoMeasurement:
    """Render ``move`` to ``path``, track it with the video's own calibration, and compare with its truth.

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
    **kwargs
        Passed to :func:`render_move` (``seed``, ``colour``, ``marker_diameter``, ``duration``).
    """
    video = render_move(path, robot, move, camera, **kwargs)
    tracked = track(video.path, video.calibration, video.colour)
    return VideoMeasurement(video, tracked, path_error(tracked, video.t, video.x, video.y))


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


def _max_deviation(tracked: TrackedPath, calibration: PlaneCalibration) -> float:
    x, y = calibration.to_frame(tracked.u, tracked.v)
    return dataclasses.replace(tracked, x=x, y=y).max_deviation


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
