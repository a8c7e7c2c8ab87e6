"""How accurate the video measurement is: tracked paths against the truth of synthetic videos, and its budget.

:meth:`cdpr.video.SyntheticVideo.measured` compares a :class:`cdpr.video.TrackedPath` with the true
positions its video was rendered from (never with another tracking), frame
by frame, and gives the filmed path's deviation and end-point error as chapter 4
gives a simulated move's (:class:`cdpr.motion.budget.MoveError`);
:func:`measure_move` renders a simulated move
(:func:`cdpr.video.render_move`), tracks it (:func:`cdpr.video.track`) and
compares, calibrated with the renderer's exact corners and lens or, as a
person does it, from typed corners (``measure_move(..., typed_error=1.0)``: whole pixels a pixel off, snapped,
the lens estimated from the frame: :func:`cdpr.video.calibrate_on_frame`).
:meth:`cdpr.video.TrackedPath.with_uncertainty` is what the calibration's own
error does to a tracked path's largest deviation. The method's own error budget has two parts:
:func:`calibration_study`, what the calibration (typed corners, with and without snapping), the lens (ignored,
estimated or true) and the compression (mp4v, H.264) add to the error of one tracked path; and :func:`error_study`,
how the error grows as one setting of the camera or the marker changes — the
marker's size, the resolution, the frame rate (with a half-frame exposure,
the usual 180° shutter, so slower video blurs more), the exposure alone
(motion blur) and the camera's tilt.

The tracking itself works in pixels and does not depend on the calibration, so :func:`calibration_study` tracks
each video once and maps its pixels (u, v) through each calibration (:meth:`cdpr.video.PlaneCalibration.to_frame`);
only another codec needs another render.
"""

from __future__ import annotations

import dataclasses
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
from .calibration import Lens, PlaneCalibration, frame_corners
from .lens import calibrate_on_frame
from .rendering import Camera, SyntheticVideo, _filmed_error, _rms_worst, render_move
from .tracking import TrackedPath, VideoReader, _remapped, track

__all__ = ["VideoErrorStudy", "measure_move", "error_study",
           "calibration_study"]

#: The settings :func:`error_study` varies, with their unit.
_STUDY_PARAMETERS = {"marker_diameter": "m", "height": "px", "fps": "1/s", "exposure": "s", "tilt": "degrees"}


def _typed(pixels: ArrayLike, pixel_error: float, seed: int) -> np.ndarray:
    """Calibration points as a person types them from a first frame shown with a pixel grid: each coordinate of
    ``pixels`` (px, shape (n, 2)) moved by a seeded uniform draw in [-pixel_error, pixel_error] px and rounded to a
    whole pixel (so up to pixel_error + 0.5 px off)."""
    true = np.asarray(pixels, float)
    rng = np.random.default_rng(seed)
    return np.round(true + rng.uniform(-pixel_error, pixel_error, true.shape))


def _typed_calibration(video: SyntheticVideo, pixel_error: float, seed: int, snap: bool, lens: str | Lens,
                       image: np.ndarray | None = None) -> PlaneCalibration:
    """``video``'s camera calibrated from its calibration points as typed (:func:`_typed`), snapped or not and the
    lens resolved by :func:`cdpr.video.calibrate_on_frame` on ``image`` (its first frame, read if not given)."""
    if image is None:
        with VideoReader(video.path) as reader:
            image = reader.first_frame
    points = frame_corners(video.robot) if video.points is None else video.points
    return calibrate_on_frame(image, _typed(video.pixels, pixel_error, seed), points, lens, snap=snap)


def measure_move(path: str | os.PathLike[str], robot: Robot, move: MoveResult, camera: Camera | None = None, *,
                 typed_error: float | None = None, typed_seed: int = 0, snap: bool = True, lens: str | Lens = "auto",
                 **kwargs: Any) -> SyntheticVideo:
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
    typed_error : float, optional
        Calibrate from the corners as a person gives them: each coordinate of each true calibration point
        (:attr:`SyntheticVideo.pixels`) moved by a seeded uniform draw in [-typed_error, typed_error] px and
        rounded to a whole pixel, as typed from a first frame shown with a pixel grid (so up to typed_error + 0.5
        px off per coordinate), >= 0; then :func:`cdpr.video.calibrate_on_frame` snaps them (or not) and resolves
        the lens. By default (None) the video's own calibration, the renderer's exact corners and lens.
    typed_seed : int
        Of that draw, >= 0.
    snap : bool
        Snap the typed points to their marks.
    lens : str or Lens
        For typed points, as :func:`cdpr.video.calibrate_on_frame`: "auto" (estimated from the frame's edges),
        "none", a number k1, a camera.json path, or a :class:`cdpr.video.Lens`.
    **kwargs
        Passed to :func:`render_move` (``seed``, ``marker_color``, ``marker_diameter``, ``duration``).
    """
    if typed_error is not None:
        typed_error = non_negative("typed_error", typed_error, "px")
        typed_seed = integer("typed_seed", typed_seed, lo=0)
    video = render_move(path, robot, move, camera, **kwargs)
    calibration = (video.calibration if typed_error is None
                   else _typed_calibration(video, typed_error, typed_seed, snap, lens))
    return video.measured(track(video.path, calibration, video.marker_color), move)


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
                workdir: str | os.PathLike[str] | None = None) -> VideoErrorStudy:
    """The tracking error of ``move``'s synthetic video as ``parameter`` takes each of ``values``, calibrated with
    the renderer's exact corners and lens.

    Parameters
    ----------
    parameter : str
        ``"marker_diameter"`` (m), ``"height"`` (image height in px, the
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

    Returns
    -------
    VideoErrorStudy
        One row per value; ``settings`` is ``{parameter: values}``.
    """
    one_of("parameter", parameter, tuple(_STUDY_PARAMETERS))
    camera = camera or Camera()
    values = np.atleast_1d(np.asarray(values, float))
    mid = 0.5 * (np.asarray(move.start) + np.asarray(move.end))
    measured = []
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(workdir) if workdir is not None else Path(tmp)
        for k, value in enumerate(values):
            cam, extra = _setting(camera, parameter, value)
            measured.append(measure_move(folder / f"study_{parameter}_{k}.mp4", robot, move, cam, seed=seed,
                                         duration=duration, **extra))
    filmed = [m.filmed_error for m in measured if m.filmed_error is not None]
    truth = measured[0].true_error
    assert truth is not None and len(filmed) == len(measured)  # measure_move compares with the move
    return VideoErrorStudy({parameter: tuple(float(v) for v in values)}, np.array([m.rms for m in measured]),
                           np.array([m.worst for m in measured]),
                           np.array([m.calibration.pixel_size(*mid) for m in measured]),
                           np.array([f.deviation for f in filmed]), np.zeros(len(filmed)),
                           np.array([f.end for f in filmed]), truth, 0.0, 1)


#: The calibrations :func:`calibration_study` compares, as (corners, lens): the renderer's exact corners and lens
#: (the tracking's own floor); the corners typed, as given; typed and snapped; snapped with the lens ignored; and
#: snapped with the lens estimated from the frame's edges (what a person filming a robot does).
_BUDGET_CALIBRATIONS = (("exact", "true"), ("typed", "true"), ("typed, snapped", "true"), ("typed, snapped", "none"),
                        ("typed, snapped", "estimated"))
#: The calibrations :func:`calibration_study` compares on each re-rendered codec: the compression's own floor and
#: what a person gets.
_CODEC_CALIBRATIONS = (_BUDGET_CALIBRATIONS[0], _BUDGET_CALIBRATIONS[-1])


@dataclass(frozen=True)
class VideoErrorStudy:
    """The video measurement's error over a table of conditions, one row per condition (:func:`error_study`: one
    camera or marker setting at each value; :func:`calibration_study`: the calibration, the lens and the codec).

    Attributes
    ----------
    settings : dict of str to tuple
        The conditions, one tuple per setting varied, one entry per row. :func:`error_study`: the setting varied
        (``"marker_diameter"`` (m), ``"height"`` (px), ``"fps"`` (1/s), ``"exposure"`` (s) or ``"tilt"``
        (degrees)) → its values. :func:`calibration_study`: ``"corners"``, how the calibration points were given
        ("exact": the renderer's sub-pixel corners, one calibration; "typed": whole pixels, as
        :func:`measure_move`'s ``typed_error``, ``draws`` calibrations; "typed, snapped": then snapped to their
        marks), ``"lens"`` ("true": the renderer's lens, "none": ignored, "estimated": from the frame's edges,
        ``--lens auto``) and ``"codec"`` ("mp4v" or "H.264 crf N").
    rms, worst : ndarray
        The tracked path against the truth over the frames found (m): RMS over every draw's frames, largest over
        every draw.
    pixel : ndarray
        The side of one pixel at the move's middle (m).
    deviation : ndarray
        The filmed path's largest deviation from the desired path (% of the move's length,
        :attr:`SyntheticVideo.filmed_error`), the mean over the draws.
    deviation_sd : ndarray
        Its standard deviation over the draws (%); 0 for exact corners.
    end : ndarray
        The filmed path's end-point error (% of the move's length), the mean over the draws.
    truth : MoveError
        The true path's deviation and end-point error (% of the move's length) on the first row's video, the
        floor of what a filmed path can show.
    pixel_error : float
        Of the typed points (px, as :func:`measure_move`'s ``typed_error``): each coordinate up to pixel_error +
        0.5 px off; 0 when every row uses the renderer's exact corners.
    draws : int
        Seeded draws of the typed points (seeds ``seed`` to ``seed + draws - 1``); 1 for exact corners only.
    """

    settings: dict[str, tuple]
    rms: np.ndarray
    worst: np.ndarray
    pixel: np.ndarray
    deviation: np.ndarray
    deviation_sd: np.ndarray
    end: np.ndarray
    truth: MoveError
    pixel_error: float
    draws: int

    def index(self, **settings: Any) -> int:
        """The row of one condition, e.g. ``index(corners="exact", lens="true", codec="mp4v")``.

        Parameters
        ----------
        **settings
            A value of each setting named (:attr:`settings`).

        Raises
        ------
        ValueError
            If there is no such row.
        """
        unknown = set(settings) - set(self.settings)
        rows = zip(*self.settings.values(), strict=True)
        for k, row in enumerate(dict(zip(self.settings, r, strict=True)) for r in rows):
            if not unknown and all(row[name] == value for name, value in settings.items()):
                return k
        choices = {name: list(dict.fromkeys(values)) for name, values in self.settings.items()}
        raise ValueError(f"no row with {settings}: the settings are {choices}")


def _codec(video: SyntheticVideo) -> str:
    crf = video.camera.crf
    return "mp4v" if crf is None else f"H.264 crf {crf}"


def _calibrations(video: SyntheticVideo, corners: str, lens: str, seeds: range,
                  pixel_error: float) -> list[PlaneCalibration]:
    """The calibrations of one condition of ``_BUDGET_CALIBRATIONS``, one per seed (one for exact corners)."""
    if corners == "exact":
        return [video.calibration]
    with VideoReader(video.path) as reader:
        image = reader.first_frame
    spec: str | Lens = {"true": video.calibration.lens or "none", "none": "none", "estimated": "auto"}[lens]
    snap = corners == "typed, snapped"
    return [_typed_calibration(video, pixel_error, s, snap, spec, image) for s in seeds]


def _budget_row(m: SyntheticVideo, tracked: TrackedPath, move: MoveResult, corners: str, lens: str, seeds: range,
                pixel_error: float) -> tuple[str, str, str, float, float, float, float, float]:
    """One row of :func:`calibration_study` (its columns in order): ``tracked``'s pixels on ``m`` mapped through
    each calibration."""
    errors, filmed = [], []
    for cal in _calibrations(m, corners, lens, seeds, pixel_error):
        path = _remapped(tracked, cal)
        errors.append(_rms_worst(m, path))
        filmed.append(_filmed_error(path.x, path.y, move))
    dev = np.array([f.deviation for f in filmed])
    return (corners, lens, _codec(m), float(np.sqrt(np.mean([rms ** 2 for rms, _ in errors]))),
            max(worst for _, worst in errors), float(dev.mean()), float(dev.std(ddof=1)) if dev.size > 1 else 0.0,
            float(np.mean([f.end for f in filmed])))


def _rendered_again(v: SyntheticVideo, move: MoveResult, crf: int, path: Path) -> tuple[SyntheticVideo, TrackedPath]:
    """``v`` rendered again as H.264 at ``crf`` (the same scene, seed and length), tracked with its exact
    calibration."""
    again = render_move(path, v.robot, move, dataclasses.replace(v.camera, crf=crf), seed=v.seed,
                        marker_color=v.marker_color, marker_diameter=v.marker_diameter, duration=float(v.t[-1]))
    return again, track(again.path, again.calibration, again.marker_color)


def calibration_study(measurement: SyntheticVideo, move: MoveResult, *, draws: int = 10,
                      pixel_error: float = 1.0, seed: int = 0, crfs: tuple[int, ...] = (23, 28),
                      workdir: str | os.PathLike[str] | None = None) -> VideoErrorStudy:
    """What the calibration, the lens and the compression add to the error of ``measurement``'s filmed move.

    The rows are the five calibrations ``(corners, lens)`` ``("exact", "true")``, ``("typed", "true")``,
    ``("typed, snapped", "true")``, ``("typed, snapped", "none")`` and ``("typed, snapped", "estimated")`` on the
    measured video, then ``("exact", "true")`` and ``("typed, snapped", "estimated")`` on each re-rendered codec
    (:attr:`VideoErrorStudy.settings` ``"corners"``, ``"lens"`` and ``"codec"``).
    For each of the five calibrations the path tracked once (in pixels, which do not
    depend on the calibration) is mapped to the frame again (:meth:`cdpr.video.PlaneCalibration.to_frame`) and
    compared with the video's truth; typed corners are ``draws`` seeded draws of typed points (as
    :func:`measure_move`'s ``typed_error``), the same draws for every row. The video is then rendered again as
    H.264 at each of ``crfs`` (the same scene and seed), tracked once and compared the same way with exact corners
    and with typed, snapped corners and the lens estimated, each calibration made on that video's own first
    frame.

    Parameters
    ----------
    measurement : SyntheticVideo
        A synthetic video with its tracked path (:func:`measure_move`, with any calibration).
    move : MoveResult
        The move filmed (its desired path for the deviation; rendered again for each codec).
    draws : int
        Seeded draws of the typed corners, >= 2.
    pixel_error : float
        Of the typed points (px, as :func:`measure_move`'s ``typed_error``), >= 0.
    seed : int
        Of the first draw, >= 0 (the draws are seeds ``seed`` to ``seed + draws - 1``).
    crfs : tuple of int
        The H.264 constant rate factors rendered again, each in [0, 51]; () for none.
    workdir : str or os.PathLike, optional
        Where the re-rendered videos are written (a temporary folder, removed after, by default).

    Returns
    -------
    VideoErrorStudy

    Raises
    ------
    ValueError
        If an argument is out of range, ``measurement`` was not tracked, or a typed point falls outside the
        picture.
    """
    if measurement.tracked is None:
        raise ValueError("measurement must be a tracked video (cdpr.video.measure_move), got one not tracked")
    draws = integer("draws", draws, lo=2)
    pixel_error = non_negative("pixel_error", pixel_error, "px")
    seeds = range(integer("seed", seed, lo=0), seed + draws)
    crfs = tuple(integer("crfs", c, lo=0, hi=51) for c in crfs)
    rows = [_budget_row(measurement, measurement.tracked, move, c, lens, seeds, pixel_error)
            for c, lens in _BUDGET_CALIBRATIONS]
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(workdir) if workdir is not None else Path(tmp)
        for crf in (c for c in crfs if c != measurement.camera.crf):
            again, tracked = _rendered_again(measurement, move, crf, folder / f"budget_crf{crf}.mp4")
            rows += [_budget_row(again, tracked, move, c, lens, seeds, pixel_error) for c, lens in _CODEC_CALIBRATIONS]
    v = measurement
    mid = 0.5 * (np.asarray(move.start) + np.asarray(move.end))
    corners, lens, codec, rms, worst, deviation, sd, end = zip(*rows, strict=True)
    return VideoErrorStudy({"corners": corners, "lens": lens, "codec": codec}, np.array(rms), np.array(worst),
                           np.full(len(rows), v.calibration.pixel_size(*mid)), np.array(deviation), np.array(sd),
                           np.array(end), _filmed_error(v.x, v.y, move), pixel_error, draws)
