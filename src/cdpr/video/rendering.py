"""Synthetic camera videos of a simulated move, with the truth they were rendered from (labelled synthetic).

:func:`render_move` films a :class:`cdpr.motion.MoveResult` the way a phone on a
tripod would (the paper's set-up, Fig. 21: 1080p at 60 fps): the robot's
plane seen by a pinhole camera that looks at the frame's centre from
:attr:`Camera.distance`, tilted and panned about it (perspective), through
a lens with mild barrel distortion; the effector's motion smeared over the
exposure (the frame averages :attr:`Camera.blur_samples` poses spread over
it); uneven lighting (a vignette and a light from one side); sensor noise
(one seeded draw, shifted from frame to frame); a dark line crossing the marker on some frames (as a cable does when it
swings in front of it); and mp4v compression (``cv2.VideoWriter``). The
scene is the robot's geometry of the paper's Fig. 1: the frame's bars, the
two pulleys at its top corners, the four cables from the pulleys to the
effector's top corners, the effector's plate and a coloured disc, the
marker, at its centre.

The truth is the effector's *true* pose of the simulation (the forward
kinematics of the true drum angles, ``MoveResult.q_motor``, not of the
encoder readings), linearly interpolated between the drive's samples and
averaged over each frame's exposure, exactly the poses drawn. Everything
random (noise, the crossing lines) comes from ``seed``; every frame carries
a "SYNTHETIC" label.
"""

from __future__ import annotations

import dataclasses
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple

import cv2
import imageio_ffmpeg
import numpy as np
from numpy.typing import ArrayLike

from .._validate import integer, non_negative, positive, real, real_array
from ..model.kinematics import forward_kinematics, inverse_kinematics
from ..model.robot import Robot
from ..motion.budget import MoveError
from ..motion.simulation import MoveResult
from .calibration import Lens, PlaneCalibration, calibrate, frame_corners

if TYPE_CHECKING:
    from .tracking import TrackedPath

__all__ = ["Camera", "SyntheticVideo", "render_move"]

#: The hand's colour, "#rrggbb": a light skin tone, the hue of an orange marker ("#ff7f0e") at a third of its
#: saturation.
_SKIN = "#e1b496"

_WALL = np.array([178, 190, 200], np.float32)  # BGR, a pale wall
_BAR = (150, 150, 156)
_PULLEY = (70, 70, 70)
_CABLE = (35, 35, 35)
_PLATE = (60, 55, 50)
_BAR_WIDTH = 0.03  # m, the frame's aluminium profile
_CABLE_PAIR = 0.004  # m between a side's front and back cable in the picture
_CROSS_SHARE = 0.2  # of the frames a line crosses the marker
_SEGMENTS = 24  # per straight edge, so that the lens bends it
_NOISE_MARGIN = 64  # px of noise beyond the image, for the frames' random offsets
_SUPERSAMPLE = 4  # the still scene is drawn this many times finer, then averaged down
_AA_GROWTH = 0.68  # px: OpenCV's anti-aliased fillPoly paints this far beyond a polygon's edges (measured)
# (the still scene's polygons are inset by it; the effector's and the marker's are not: their centres do not move)


@dataclass(frozen=True)
class Camera:
    """The synthetic camera: image, timing, pose, lens, lighting and noise, and what a real scene adds to the
    picture, each off by default: the test scenes of the tracker's gates.

    Parameters
    ----------
    width, height : int
        Image size (px), ≥ 16.
    fps : float
        Frame rate (1/s), > 0.
    exposure : float
        Shutter time (s), ≥ 0 and at most one frame (1/fps).
    tilt, pan : float
        The camera's angle about the frame's horizontal and vertical axes through its centre (degrees, |·| < 60):
        tilt > 0 looks up at the frame from below, pan > 0 from its right.
    distance : float
        From the camera to the frame's centre (m), > 0.
    k1 : float
        Radial distortion coefficient of :class:`cdpr.video.Lens` (1), in [-0.5, 0.5]; < 0 barrel.
    noise : float
        Standard deviation of the sensor noise (digital numbers of 255), ≥ 0.
    lighting : float
        Depth of the uneven lighting (1), in [0, 0.8]: the corners are that much darker than the centre and
        the left edge half of it darker than the right.
    blur_samples : int
        Poses averaged over the exposure (motion blur), ≥ 1.
    fill : float
        Share of the image's width or height (whichever binds) the frame's bars span, in (0, 1].
    hand : (int, int) or None
        Frames ``first`` to ``last - 1`` during which a hand crosses the marker from left to right, in front
        of it: a rounded polygon (a capsule) of skin colour ("#e1b496", the hue of an orange marker, a
        third of its saturation), :attr:`hand_width` marker diameters wide; it comes in touching the marker,
        covers it wholly in the middle frames and leaves on the other side.
    hand_width : float
        The hand's width in marker diameters (1), in [1.5, 20].
    decoy : bool
        A second object of the marker's colour elsewhere in the picture: a rectangle (2 : 1) of
        :attr:`decoy_area` times the marker's area on the wall, inside the frame where it is farthest from
        the move and its cables.
    decoy_area : float
        Its area over the marker's (1), > 0.
    framing : (float, float, float, float) or None
        The part of the camera's picture the video keeps, (left, top, right, bottom) as shares of its width
        and height: a tighter framing that cuts off part of the frame and of the move (the marker leaves the
        picture and, if the move comes back, returns). The calibration points are then four points of the
        plane inside the picture (:attr:`SyntheticVideo.points`).
    flicker : float
        The light's change from frame to frame: each frame's brightness times 1 + a uniform draw in
        [-flicker, flicker] (1), in [0, 0.5] (0.1: ±10 %).
    crf : int or None
        Encode H.264 (libx264, yuv420p, through imageio-ffmpeg's ffmpeg) at this constant rate factor, in
        [0, 51] (ffmpeg's default 23; higher compresses more); None: mp4v (OpenCV's writer).
    """

    width: int = 1920
    height: int = 1080
    fps: float = 60.0
    exposure: float = 1.0 / 120.0
    tilt: float = 12.0
    pan: float = 8.0
    distance: float = 2.0
    k1: float = -0.04
    noise: float = 2.0
    lighting: float = 0.35
    blur_samples: int = 5
    fill: float = 0.92
    hand: tuple[int, int] | None = None
    hand_width: float = 4.0
    decoy: bool = False
    decoy_area: float = 9.0
    framing: tuple[float, float, float, float] | None = None
    flicker: float = 0.0
    crf: int | None = None

    def __post_init__(self) -> None:
        for name in ("width", "height"):
            object.__setattr__(self, name, integer(name, getattr(self, name), lo=16))
        object.__setattr__(self, "fps", positive("fps", self.fps, "1/s"))
        object.__setattr__(self, "exposure", real("exposure", self.exposure, lo=0.0, hi=1.0 / self.fps, unit="s"))
        for name in ("tilt", "pan"):
            object.__setattr__(self, name, real(name, getattr(self, name), lo=-60.0, hi=60.0,
                                                lo_open=True, hi_open=True, unit="degrees"))
        object.__setattr__(self, "distance", positive("distance", self.distance, "m"))
        object.__setattr__(self, "k1", real("k1", self.k1, lo=-0.5, hi=0.5))
        object.__setattr__(self, "noise", non_negative("noise", self.noise, "DN"))
        object.__setattr__(self, "lighting", real("lighting", self.lighting, lo=0.0, hi=0.8))
        object.__setattr__(self, "blur_samples", integer("blur_samples", self.blur_samples, lo=1))
        object.__setattr__(self, "fill", real("fill", self.fill, lo=0.0, hi=1.0, lo_open=True))
        self._check_scene()

    def _check_scene(self) -> None:
        """Validate (and normalise) the scene's additions: hand, decoy, framing, flicker, crf."""
        if self.hand is not None:
            first, last = (integer("hand", f, lo=0) for f in self.hand)
            if last <= first:
                raise ValueError(f"hand must be frames (first, last) with last > first, got {self.hand!r}")
            object.__setattr__(self, "hand", (first, last))
        object.__setattr__(self, "hand_width", real("hand_width", self.hand_width, lo=1.5, hi=20.0))
        object.__setattr__(self, "decoy_area", positive("decoy_area", self.decoy_area))
        if self.framing is not None:
            box = real_array("framing", self.framing, lo=0.0, hi=1.0).reshape(-1)
            if box.shape != (4,) or box[2] - box[0] < 0.1 or box[3] - box[1] < 0.1:
                raise ValueError("framing must be (left, top, right, bottom) as shares of the picture, in [0, 1], "
                                 f"at least 0.1 wide and high, got {self.framing!r}")
            object.__setattr__(self, "framing", tuple(float(b) for b in box))
        object.__setattr__(self, "flicker", real("flicker", self.flicker, lo=0.0, hi=0.5))
        if self.crf is not None:
            object.__setattr__(self, "crf", integer("crf", self.crf, lo=0, hi=51))

    @property
    def crop(self) -> tuple[int, int, int, int]:
        """The picture kept, (u0, v0, u1, v1) px of the camera's image (even width and height): the whole image,
        or its :attr:`framing`."""
        if self.framing is None:
            return 0, 0, self.width, self.height
        left, top, right, bottom = self.framing
        u0, v0 = int(round(left * self.width)), int(round(top * self.height))
        u1, v1 = int(round(right * self.width)), int(round(bottom * self.height))
        return u0, v0, u0 + 2 * ((u1 - u0) // 2), v0 + 2 * ((v1 - v0) // 2)

    @classmethod
    def book(cls) -> Camera:
        """The book's camera, chapters 4 and 5's videos: 960 × 540 px at 20 fps, the rest :class:`Camera`'s
        defaults (the paper's 1080p60 costs four times the pixels and three times the frames to render and
        track)."""
        return cls(width=960, height=540, fps=20.0)

    def plane_homography(self, robot: Robot) -> tuple[np.ndarray, float]:
        """The pinhole camera on ``robot``'s plane: the homography frame metres → ideal pixels, and the focal
        length (px) that makes the frame fill :attr:`fill` of the image.

        Parameters
        ----------
        robot : Robot
            The frame filmed.
        """
        a, b = math.radians(self.tilt), math.radians(self.pan)
        rx = np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])
        ry = np.array([[math.cos(b), 0, math.sin(b)], [0, 1, 0], [-math.sin(b), 0, math.cos(b)]])
        rot = np.diag([1.0, -1.0, -1.0]) @ rx @ ry  # world (x right, y up, z to the camera) → camera
        w, h = robot.frame_width, robot.frame_height
        centring = np.array([[1.0, 0, -w / 2], [0, 1.0, -h / 2], [0, 0, 1.0]])
        plane = np.c_[rot[:, :2], [0.0, 0.0, self.distance]] @ centring  # (x, y, 1) → camera coordinates
        m = _BAR_WIDTH
        outer = np.array([[-m, -m, 1], [w + m, -m, 1], [w + m, h + m, 1], [-m, h + m, 1]]) @ plane.T
        xn, yn = outer[:, 0] / outer[:, 2], outer[:, 1] / outer[:, 2]
        f = self.fill * min(self.width / (2 * np.abs(xn).max()), self.height / (2 * np.abs(yn).max()))
        k = np.array([[f, 0, self.width / 2], [0, f, self.height / 2], [0, 0, 1.0]])
        return k @ plane, float(f)

    def lens(self, robot: Robot) -> Lens:
        """The lens filming ``robot`` (its focal length depends on the frame's size, :meth:`plane_homography`).

        Parameters
        ----------
        robot : Robot
            The frame filmed.
        """
        return Lens(self.plane_homography(robot)[1], (self.width / 2, self.height / 2), self.k1)


@dataclass(frozen=True)
class SyntheticVideo:
    """A rendered synthetic video, the truth it was rendered from and, once tracked, the measurement against that
    truth over the frames where the marker was found (:meth:`measured`, :func:`cdpr.video.measure_move`; never
    compared with another tracking).

    Attributes
    ----------
    path : pathlib.Path
        The mp4 file.
    t : ndarray, shape (n,)
        Frame times (s), frame k at k / fps.
    x, y : ndarray, shape (n,)
        The marker's (= effector centre's) true position, averaged over each frame's exposure (m).
    camera : Camera
    robot : Robot
    pixels : ndarray, shape (4, 2)
        Where :attr:`points` show in the image (px): the calibration points.
    marker_color : str
        The marker's colour ("#rrggbb").
    marker_diameter : float
        Of the marker disc (m).
    seed : int
        Of the noise and the crossing lines.
    label : str
        The text on every frame (it says the video is synthetic).
    visible : ndarray of bool, shape (n,)
        Per frame, whether the marker is wholly in the picture and nothing hides any of it: the frames where
        a tracker must find it; where it is not, a tracker must not report it "ok" with a wrong centre.
    hidden : ndarray, shape (n,)
        Per frame, the share of the marker's disc hidden (by the hand) or outside the picture (1).
    points : ndarray, shape (4, 2) or None
        The calibration points on the frame (m): :func:`cdpr.video.frame_corners` (None), or, with a framing
        that cuts them off, four points of the plane inside the picture.
    tracked : TrackedPath or None
        What the tracker measured on it (its ``n_lost`` frames are not compared); None until :meth:`measured`.
    rms, worst : float or None
        Root-mean-square and largest distance between tracked and true position (m); None until measured.
    filmed_error, true_error : MoveError or None
        The deviation and end-point error of the tracked path and of the true path against the move's desired
        path, in % of its length, exactly as chapter 4 gives a simulated move's two errors
        (:meth:`cdpr.motion.budget.MoveError.of` with the filmed path in place of the simulated one; lost frames
        left out, the end-point error that of the last position kept); None when measured without the move.
    """

    path: Path
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    camera: Camera
    robot: Robot
    pixels: np.ndarray
    marker_color: str
    marker_diameter: float
    seed: int
    label: str = field(default="SYNTHETIC")
    visible: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))
    hidden: np.ndarray = field(default_factory=lambda: np.zeros(0))
    points: np.ndarray | None = None
    tracked: TrackedPath | None = None
    rms: float | None = None
    worst: float | None = None
    filmed_error: MoveError | None = None
    true_error: MoveError | None = None

    @property
    def image_size(self) -> tuple[int, int]:
        """Width and height of the video's picture (px): the camera's, or its framing's."""
        u0, v0, u1, v1 = self.camera.crop
        return u1 - u0, v1 - v0

    @property
    def calibration(self) -> PlaneCalibration:
        """The camera calibrated from :attr:`pixels` and :attr:`points` with the lens it was rendered through."""
        lens = self.camera.lens(self.robot)
        u0, v0, _, _ = self.camera.crop
        if (u0, v0) != (0, 0):
            lens = Lens(lens.focal, (lens.centre[0] - u0, lens.centre[1] - v0), lens.k1)
        points = frame_corners(self.robot) if self.points is None else self.points
        return calibrate(self.pixels, points, self.image_size, lens)

    def measured(self, tracked: TrackedPath, move: MoveResult | None = None) -> SyntheticVideo:
        """The video with ``tracked`` compared with its true positions at the same frame times.

        Parameters
        ----------
        tracked : TrackedPath
            The measurement.
        move : MoveResult, optional
            The move filmed: its desired path for :attr:`filmed_error` and :attr:`true_error`.

        Raises
        ------
        ValueError
            If ``tracked`` does not have one frame per frame of the video, at the same times, or no frame was found.
        """
        rms, worst = _rms_worst(self, tracked)
        filmed, true = (None, None) if move is None else (_filmed_error(tracked.x, tracked.y, move),
                                                          _filmed_error(self.x, self.y, move))
        return dataclasses.replace(self, tracked=tracked, rms=rms, worst=worst, filmed_error=filmed, true_error=true)


def _rms_worst(video: SyntheticVideo, tracked: TrackedPath) -> tuple[float, float]:
    """:attr:`SyntheticVideo.rms` and :attr:`~SyntheticVideo.worst` of ``tracked`` on ``video`` (m)."""
    if video.t.shape != tracked.t.shape or not np.allclose(video.t, tracked.t, atol=1e-6):
        raise ValueError(f"tracked must have the video's {video.t.size} frame times, got {tracked.n_frames}")
    ok = tracked.found
    if not ok.any():
        raise ValueError(f"tracked has no frame with the marker found ({tracked.source})")
    d = np.hypot(tracked.x[ok] - video.x[ok], tracked.y[ok] - video.y[ok])
    return float(np.sqrt(np.mean(d * d))), float(d.max())


def _filmed_error(x: ArrayLike, y: ArrayLike, move: MoveResult) -> MoveError:
    """The deviation and end-point error of a filmed path (x, y) (m) against ``move``'s desired path, in % of its
    length (:attr:`SyntheticVideo.filmed_error`); NaN positions (frames lost) left out. ValueError if x and y
    differ in length or hold no finite position."""
    x, y = (np.asarray(a, float).ravel() for a in (x, y))
    if x.shape != y.shape:
        raise ValueError(f"x and y must be the same length, got {x.size} and {y.size} positions")
    kept = np.isfinite(x) & np.isfinite(y)
    if not kept.any():
        raise ValueError("x, y hold no finite position (every frame lost): nothing to compare with the move")
    return MoveError.of(dataclasses.replace(move, simulated=np.array([x[kept], y[kept]])))


def _hex_to_bgr(color: str, name: str = "color") -> tuple[int, int, int]:
    """An "#rrggbb" colour as OpenCV's (blue, green, red).

    Parameters
    ----------
    color : str
        "#rrggbb" (hex digits, case ignored).
    name : str
        The parameter's name in the error message (e.g. ``"marker_color"``).
    """
    if not (isinstance(color, str) and len(color) == 7 and color[0] == "#"):
        raise ValueError(f"{name} must be '#rrggbb' (hex), got {color!r}")
    try:
        r, g, b = (int(color[i:i + 2], 16) for i in (1, 3, 5))
    except ValueError:
        raise ValueError(f"{name} must be '#rrggbb' (hex), got {color!r}") from None
    return b, g, r


def _true_path(robot: Robot, move: MoveResult, times: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """The effector centre's true position (m) at ``times``: forward kinematics of the true drum angles,
    linearly interpolated between the drive's samples (held at the ends).

    Parameters
    ----------
    robot : Robot
        The robot simulated.
    move : MoveResult
        The simulated move.
    times : array_like
        Times (s).
    """
    l0 = inverse_kinematics(robot, *move.start)
    r = robot.pulley_radius
    x, y = forward_kinematics(robot, l0[0] + r * move.q_motor[0], l0[1] + r * move.q_motor[1])
    times = np.asarray(times, float)
    return np.interp(times, move.t, x), np.interp(times, move.t, y)


class _Projector:
    """Frame metres → image pixels through the camera (homography, then the lens)."""

    def __init__(self, camera: Camera, robot: Robot):
        self.h, _ = camera.plane_homography(robot)
        self.lens = camera.lens(robot)

    def __call__(self, pts: np.ndarray) -> np.ndarray:
        pts = np.asarray(pts, float)
        w = pts @ self.h[:, :2].T + self.h[:, 2]
        u, v = self.lens.distort(w[..., 0] / w[..., 2], w[..., 1] / w[..., 2])
        return np.stack([u, v], axis=-1)

    def back(self, px: np.ndarray) -> np.ndarray:
        """Image pixels (n, 2) → frame metres (n, 2)."""
        u, v = self.lens.undistort(px[:, 0], px[:, 1])
        w = np.stack([u, v, np.ones_like(u)], axis=-1) @ np.linalg.inv(self.h).T
        return w[:, :2] / w[:, 2:]


def _fixed(pts: np.ndarray, shift: int = 4) -> np.ndarray:
    """Pixel coordinates as OpenCV's fixed point with ``shift`` fractional bits."""
    return np.round(pts * (1 << shift)).astype(np.int32)


def _polygon(corners: np.ndarray) -> np.ndarray:
    """A closed polygon through ``corners`` (m) with each edge cut into :data:`_SEGMENTS` pieces."""
    nxt = np.roll(corners, -1, axis=0)
    s = np.linspace(0.0, 1.0, _SEGMENTS, endpoint=False)[:, None, None]
    return (corners + s * (nxt - corners)).transpose(1, 0, 2).reshape(-1, 2)


def _disc(cx: float, cy: float, radius: float, n: int = 96) -> np.ndarray:
    a = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    return np.stack([cx + radius * np.cos(a), cy + radius * np.sin(a)], axis=-1)


def _inset(px: np.ndarray, d: float) -> np.ndarray:
    """The closed polygon ``px`` (n, 2) with every edge moved ``d`` inwards (each vertex along its bisector)."""
    e = np.roll(px, -1, axis=0) - px
    e /= np.hypot(e[:, 0], e[:, 1])[:, None]
    turn = np.sign(np.sum(px[:, 0] * np.roll(px[:, 1], -1) - np.roll(px[:, 0], -1) * px[:, 1]))
    n = turn * np.stack([-e[:, 1], e[:, 0]], axis=-1)  # each edge's inward normal
    before = np.roll(n, 1, axis=0)
    return px + d * (n + before) / (1.0 + np.sum(n * before, axis=1))[:, None]


def _fill(img: np.ndarray, proj: _Projector, pts: np.ndarray, color: tuple[int, int, int],
          offset: tuple[int, int] = (0, 0)) -> None:
    px = proj(pts) - np.asarray(offset, float)
    cv2.fillPoly(img, [_fixed(px)], color, cv2.LINE_AA, 4)


def _gain(camera: Camera) -> np.ndarray:
    """The uneven lighting: a gain per pixel (h, w, 1)."""
    v, u = np.mgrid[0:camera.height, 0:camera.width].astype(np.float32)
    ru, rv = (u - camera.width / 2) / (camera.width / 2), (v - camera.height / 2) / (camera.height / 2)
    g = 1.0 - camera.lighting * (0.5 * (ru * ru + rv * rv)) - 0.25 * camera.lighting * (1.0 - u / camera.width)
    return g[..., None].astype(np.float32)


def _albedo(camera: Camera, robot: Robot, proj: _Projector) -> np.ndarray:
    """The still scene before lighting: the wall, the frame's bars and the pulleys (uint8 BGR).

    Each layer is drawn :data:`_SUPERSAMPLE` times finer, its polygons inset by what OpenCV's anti-aliasing adds
    (:data:`_AA_GROWTH`), and averaged down (``cv2.INTER_AREA``), so that a pixel holds the share of it each layer
    covers and the edges (the calibration marks) sit where the camera puts them to a few hundredths of a pixel:
    OpenCV's anti-aliasing alone grows a polygon by 0.7 px and places a near-horizontal edge to half a pixel.
    """
    w, h, m = robot.frame_width, robot.frame_height, _BAR_WIDTH
    bars = [[(-m, -m), (w + m, -m), (w + m, 0), (-m, 0)], [(-m, h), (w + m, h), (w + m, h + m), (-m, h + m)],
            [(-m, 0), (0, 0), (0, h), (-m, h)], [(w, 0), (w + m, 0), (w + m, h), (w, h)]]
    pulleys = [_disc(px, h, robot.pulley_radius) for px in (0.0, w)]
    img = np.empty((camera.height, camera.width, 3), np.float32)
    img[:] = _WALL
    k = _SUPERSAMPLE
    fine = np.empty((camera.height * k, camera.width * k), np.uint8)
    for layer, color in (([_polygon(np.array(b, float)) for b in bars], _BAR), (pulleys, _PULLEY)):
        fine[:] = 0
        for pts in layer:
            px = _inset(k * (proj(pts) + 0.5) - 0.5, _AA_GROWTH)  # pixel centres: u → k (u + 1/2) - 1/2
            cv2.fillPoly(fine, [_fixed(px)], 255, cv2.LINE_AA, 4)
        cover = cv2.resize(fine, (camera.width, camera.height), interpolation=cv2.INTER_AREA)
        share = cover.astype(np.float32)[..., None] / 255.0
        img = img * (1.0 - share) + np.asarray(color, np.float32) * share
    return np.round(img).astype(np.uint8)


def _lit(img: np.ndarray, gain: np.ndarray) -> np.ndarray:
    return (img.astype(np.float32) * gain).clip(0, 255).astype(np.uint8)


def _effector_patch(albedo: np.ndarray, gain: np.ndarray, proj: _Projector, robot: Robot, poses: np.ndarray,
                    marker_radius: float, color: tuple[int, int, int]) -> tuple[np.ndarray, tuple[int, int]]:
    """The effector and its marker drawn (anti-aliased) at each of ``poses`` (m, shape (k, 2)), averaged (the
    motion blur) and lit. Returns the patch (uint8) and its top-left pixel."""
    w2, h2 = robot.effector_width / 2, robot.effector_height / 2
    plates = [_polygon(np.array([(x - w2, y - h2), (x + w2, y - h2), (x + w2, y + h2), (x - w2, y + h2)]))
              for x, y in poses]
    px = proj(np.concatenate(plates))
    (u0, v0), (u1, v1) = np.floor(px.min(axis=0)) - 3, np.ceil(px.max(axis=0)) + 3
    u0, v0 = int(max(u0, 0)), int(max(v0, 0))
    u1, v1 = int(min(u1, albedo.shape[1])), int(min(v1, albedo.shape[0]))
    acc = np.zeros((v1 - v0, u1 - u0, 3), np.float32)
    for plate, (x, y) in zip(plates, poses, strict=True):
        patch = albedo[v0:v1, u0:u1].copy()
        _fill(patch, proj, plate, _PLATE, (u0, v0))
        _fill(patch, proj, _disc(x, y, marker_radius), color, (u0, v0))
        acc += patch
    return _lit(acc / len(poses), gain[v0:v1, u0:u1]), (u0, v0)


def _cables(img: np.ndarray, proj: _Projector, robot: Robot, x: float, y: float) -> None:
    w, h = robot.frame_width, robot.frame_height
    w2, h2 = robot.effector_width / 2, robot.effector_height / 2
    s = np.linspace(0.0, 1.0, 16)[:, None]
    for pulley, corner in (((0.0, h), (x - w2, y + h2)), ((w, h), (x + w2, y + h2))):
        for dy in (0.0, _CABLE_PAIR):
            a, b = np.array(pulley), np.array(corner) + (0.0, dy)
            cv2.polylines(img, [_fixed(proj(a + s * (b - a)))], False, _CABLE, 2, cv2.LINE_AA, 4)


def _crossing(img: np.ndarray, proj: _Projector, x: float, y: float, marker_radius: float,
              rng: np.random.Generator) -> None:
    """A dark line across the marker, at a random angle and offset."""
    a, d = rng.uniform(0.0, np.pi), rng.uniform(-0.7, 0.7) * marker_radius
    n = np.array([np.cos(a), np.sin(a)])
    c = np.array([x, y]) + d * np.array([-n[1], n[0]])
    ends = np.stack([c - 3 * marker_radius * n, c + 3 * marker_radius * n])
    cv2.polylines(img, [_fixed(proj(ends))], False, _CABLE, 2, cv2.LINE_AA, 4)


def _frame_times(camera: Camera, duration: float) -> np.ndarray:
    return np.arange(int(math.floor(duration * camera.fps + 1e-9)) + 1) / camera.fps


def render_move(path: str | os.PathLike[str], robot: Robot, move: MoveResult, camera: Camera | None = None, *,
                seed: int = 0, marker_color: str = "#1ec83c", marker_diameter: float = 0.03,
                duration: float | None = None) -> SyntheticVideo:
    """Render ``move`` to an mp4 video as :class:`Camera` films it, and return the truth (labelled synthetic).

    Parameters
    ----------
    path : str or os.PathLike
        The .mp4 file to write (replaced whole once complete: nothing half-written is left under this name).
    robot : Robot
        The robot simulated.
    move : MoveResult
        The simulated move (:func:`cdpr.simulate_move`).
    camera : Camera, optional
        The camera and the scene's additions (a hand, a second object of the marker's colour, a tighter
        framing, flicker, H.264); :class:`Camera`'s defaults (1920 × 1080 at 60 fps, tilted and panned, none of
        those) if not given.
    seed : int
        Seed of the noise, of the lines crossing the marker and of the light's flicker, ≥ 0.
    marker_color : str
        The marker's colour, "#rrggbb".
    marker_diameter : float
        Of the marker disc (m), > 0 and at most the effector's height.
    duration : float, optional
        Length of the video (s), ≥ 0; the whole simulation (``move.t[-1]``) by default.

    Returns
    -------
    SyntheticVideo

    Raises
    ------
    ValueError
        For a bad argument, or when the video cannot be written to ``path``.
    """
    camera = camera or Camera()
    seed = integer("seed", seed, lo=0)
    bgr = _hex_to_bgr(marker_color, "marker_color")
    marker_diameter = real("marker_diameter", marker_diameter, lo=0.0, hi=robot.effector_height, lo_open=True,
                           unit="m")
    duration = float(move.t[-1]) if duration is None else non_negative("duration", duration, "s")
    dist = camera
    path = Path(path)
    if path.suffix.lower() != ".mp4":
        raise ValueError(f"path must end in .mp4 (an mp4v video), got {str(path)!r}")
    times = _frame_times(camera, duration)
    k = camera.blur_samples
    offsets = (np.arange(k) + 0.5) / k - 0.5 if k > 1 else np.zeros(1)
    sub_x, sub_y = _true_path(robot, move, times[:, None] + camera.exposure * offsets[None, :])
    x, y = sub_x.mean(axis=1), sub_y.mean(axis=1)
    proj = _Projector(camera, robot)
    gain = _gain(camera)
    albedo = _albedo(camera, robot, proj)
    if dist.decoy:
        _decoy(albedo, proj, robot, x, y, marker_diameter / 2, dist.decoy_area, bgr)
    background = _lit(albedo, gain)
    rng = np.random.default_rng(seed)
    crossing = rng.random(times.size) < _CROSS_SHARE
    noise = _noise_bank(camera, rng)
    light = 1.0 + np.random.default_rng([seed, 1]).uniform(-dist.flicker, dist.flicker, times.size)
    scene = _Scene(robot, proj, albedo, background, gain, marker_diameter / 2, bgr,
                   f"SYNTHETIC video (cdpr, seed {seed})", noise, camera.crop)
    hands = [_hand(dist, i, proj, x[i], y[i], scene.marker_radius) for i in range(times.size)]
    partial = path.with_name(f".{path.stem}.partial.mp4")
    writer = _Writer(partial, path, camera.fps, scene.crop, dist.crf)
    try:
        for i in range(times.size):
            poses = np.stack([sub_x[i], sub_y[i]], axis=-1)
            writer.write(_frame(scene, poses, crossing[i], rng, hands[i], float(light[i])))
    except BaseException:
        writer.close()
        partial.unlink(missing_ok=True)
        raise
    writer.close()
    os.replace(partial, path)
    points = frame_corners(robot) if dist.framing is None else _inner_points(proj, scene.crop)
    u0, v0 = scene.crop[:2]
    pixels = proj(points) - (u0, v0)
    hidden = np.array([_hidden(proj, x[i], y[i], scene.marker_radius, hands[i], scene.crop) for i in
                       range(times.size)])
    return SyntheticVideo(path, times, x, y, camera, robot, pixels, marker_color, marker_diameter, seed, scene.label,
                          hidden == 0.0, hidden, None if dist.framing is None else points)


class _Scene(NamedTuple):
    """What every frame of one video shares."""

    robot: Robot
    proj: _Projector
    albedo: np.ndarray
    background: np.ndarray
    gain: np.ndarray
    marker_radius: float  # m
    bgr: tuple[int, int, int]
    label: str
    noise: np.ndarray | None
    crop: tuple[int, int, int, int]  # px of the camera's image kept


class _Writer:
    """mp4v through OpenCV, or H.264 at a crf through imageio-ffmpeg's ffmpeg (libx264)."""

    def __init__(self, partial: Path, path: Path, fps: float, crop: tuple[int, int, int, int], crf: int | None):
        size = (crop[2] - crop[0], crop[3] - crop[1])
        self._cv: cv2.VideoWriter | None = None
        self._ff = None
        if crf is None:
            self._cv = cv2.VideoWriter(str(partial), cv2.VideoWriter.fourcc(*"mp4v"), fps, size)
            if not self._cv.isOpened():
                raise ValueError(f"cannot write the video {str(path)!r}: check that its folder exists and is "
                                 "writable")
            return
        if size[0] % 2 or size[1] % 2:
            raise ValueError(f"crf: H.264 (yuv420p) needs an even width and height, the picture is {size[0]} × "
                             f"{size[1]} px; give the camera an even size")
        if not path.parent.is_dir():
            raise ValueError(f"cannot write the video {str(path)!r}: check that its folder exists and is writable")
        self._ff = imageio_ffmpeg.write_frames(str(partial), size, pix_fmt_in="bgr24", fps=fps, codec="libx264",
                                               quality=None, macro_block_size=1, ffmpeg_log_level="error",
                                               output_params=["-crf", str(crf)])
        self._ff.send(None)

    def write(self, img: np.ndarray) -> None:
        if self._cv is not None:
            self._cv.write(img)
        else:
            self._ff.send(np.ascontiguousarray(img))  # type: ignore[union-attr]

    def close(self) -> None:
        if self._cv is not None:
            self._cv.release()
        elif self._ff is not None:
            self._ff.close()


def _inner_points(proj: _Projector, crop: tuple[int, int, int, int]) -> np.ndarray:
    """Four points of the plane (m) seen at the corners of the middle 80 % of the picture ``crop``: bottom-left,
    bottom-right, top-right, top-left, as :func:`cdpr.video.frame_corners`."""
    u0, v0, u1, v1 = crop
    du, dv = 0.1 * (u1 - u0), 0.1 * (v1 - v0)
    px = np.array([[u0 + du, v1 - dv], [u1 - du, v1 - dv], [u1 - du, v0 + dv], [u0 + du, v0 + dv]])
    return proj.back(px)


def _pixel_radius(proj: _Projector, x: float, y: float, radius: float) -> float:
    """The marker's radius in the image near (x, y) (px)."""
    c, e = proj(np.array([[x, y], [x + radius, y]]))
    return float(np.hypot(*(e - c)))


def _hand(dist: Camera, i: int, proj: _Projector, x: float, y: float, radius: float) -> np.ndarray | None:
    """The hand's outline in frame ``i`` (px of the camera's image, shape (n, 2)), or None when it is not there.

    A capsule (a rectangle with half-disc ends), tilted 20° from the vertical and three times as long as wide,
    moving from left to right across the marker's centre over the frames of :attr:`Camera.hand`."""
    if dist.hand is None or not dist.hand[0] <= i < dist.hand[1]:
        return None
    first, last = dist.hand
    r = _pixel_radius(proj, x, y, radius)
    half = dist.hand_width * r  # half its width: hand_width marker diameters
    share = (i - first + 0.5) / (last - first)
    travel = half + r + 1.0  # from just touching the marker on its left to just off it on its right
    centre = proj(np.array([[x, y]]))[0] + (travel * (2 * share - 1), 0.0)
    axis = np.array([math.sin(math.radians(20)), -math.cos(math.radians(20))])
    normal = np.array([-axis[1], axis[0]])
    a = np.linspace(-np.pi / 2, np.pi / 2, 16)[:, None]
    top = centre + 2 * half * axis + half * (np.cos(a) * axis + np.sin(a) * normal)
    bottom = centre - 2 * half * axis - half * (np.cos(a) * axis + np.sin(a) * normal)
    return np.concatenate([top, bottom])


def _hidden(proj: _Projector, x: float, y: float, radius: float, hand: np.ndarray | None,
            crop: tuple[int, int, int, int]) -> float:
    """The share of the marker's disc at (x, y) (m) hidden by ``hand`` or outside the picture ``crop``: of 400
    points spread evenly over the disc (a sunflower pattern), the share not seen."""
    k = np.arange(400) + 0.5
    rho, phi = radius * np.sqrt(k / 400), k * math.pi * (3 - math.sqrt(5))
    px = proj(np.stack([x + rho * np.cos(phi), y + rho * np.sin(phi)], axis=-1)).astype(np.float32)
    u0, v0, u1, v1 = crop
    seen = (px[:, 0] >= u0) & (px[:, 0] <= u1 - 1) & (px[:, 1] >= v0) & (px[:, 1] <= v1 - 1)
    if hand is not None:
        outline = hand.astype(np.float32).reshape(-1, 1, 2)
        seen &= np.array([cv2.pointPolygonTest(outline, (float(u), float(v)), False) < 0 for u, v in px])
    return float(1.0 - seen.mean())


def _segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distances (m) of the points ``p`` (n, 2) from the segments ``a``–``b`` (k, 2), shape (n, k)."""
    ab = b - a
    s = np.clip(((p[:, None, :] - a) * ab).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-12), 0.0, 1.0)
    return np.hypot(*np.moveaxis(p[:, None, :] - (a + s[..., None] * ab), -1, 0))


def _decoy(albedo: np.ndarray, proj: _Projector, robot: Robot, x: np.ndarray, y: np.ndarray, radius: float,
           area: float, bgr: tuple[int, int, int]) -> None:
    """Draw a rectangle (2 : 1) of the marker's colour, ``area`` times the marker's, on the wall inside the frame,
    at the point of a 7 × 7 grid farthest from the effector's path (x, y) (m) and from its cables."""
    w, h = robot.frame_width, robot.frame_height
    gx, gy = np.meshgrid(np.linspace(0.15, 0.85, 7) * w, np.linspace(0.15, 0.85, 7) * h)
    grid = np.c_[gx.ravel(), gy.ravel()]
    pose = np.c_[x, y][::max(1, len(x) // 12)]
    corners = pose + (robot.effector_width / 2, robot.effector_height / 2)
    ends = np.r_[np.c_[pose[:, 0] - robot.effector_width / 2, corners[:, 1]], corners]
    pulleys = np.r_[np.tile([0.0, h], (len(pose), 1)), np.tile([w, h], (len(pose), 1))]
    gap = np.minimum(_segment_distance(grid, pulleys, ends).min(axis=1),
                     np.hypot(*(grid[:, None, :] - pose).transpose(2, 0, 1)).min(axis=1) - robot.effector_width)
    cx, cy = grid[int(np.argmax(gap))]
    a = radius * math.sqrt(math.pi * area / 2)  # a × 2a = area · π r²
    _fill(albedo, proj, _polygon(np.array([(cx - a, cy - a / 2), (cx + a, cy - a / 2), (cx + a, cy + a / 2),
                                           (cx - a, cy + a / 2)])), bgr)


def _frame(scene: _Scene, poses: np.ndarray, crossing: bool, rng: np.random.Generator, hand: np.ndarray | None,
           light: float) -> np.ndarray:
    img = scene.background.copy()
    patch, (u0, v0) = _effector_patch(scene.albedo, scene.gain, scene.proj, scene.robot, poses, scene.marker_radius,
                                      scene.bgr)
    img[v0:v0 + patch.shape[0], u0:u0 + patch.shape[1]] = patch
    x, y = poses.mean(axis=0)
    _cables(img, scene.proj, scene.robot, x, y)
    if crossing:
        _crossing(img, scene.proj, x, y, scene.marker_radius, rng)
    if hand is not None:
        cu, cv = np.clip(hand.mean(axis=0), 0, (img.shape[1] - 1, img.shape[0] - 1)).astype(int)
        skin = tuple(float(c) * float(scene.gain[cv, cu, 0]) for c in _hex_to_bgr(_SKIN))
        cv2.fillPoly(img, [_fixed(hand)], skin, cv2.LINE_AA, 4)
    if light != 1.0:
        img = cv2.convertScaleAbs(img, alpha=light)
    c0, r0, c1, r1 = scene.crop
    img = np.ascontiguousarray(img[r0:r1, c0:c1])
    scale = img.shape[0] / 1080
    cv2.putText(img, scene.label, (int(10 * scale), int(30 * scale)), cv2.FONT_HERSHEY_SIMPLEX, 0.8 * scale,
                (255, 255, 255), max(1, int(2 * scale)), cv2.LINE_AA)
    if scene.noise is not None:
        du, dv = rng.integers(0, _NOISE_MARGIN, 2)
        img = cv2.add(img, scene.noise[dv:dv + img.shape[0], du:du + img.shape[1]], dtype=cv2.CV_8U)
    return img


def _noise_bank(camera: Camera, rng: np.random.Generator) -> np.ndarray | None:
    """Gaussian sensor noise (int16 DN) a little larger than the image; each frame takes a window of it at a
    random offset (one draw of noise per video instead of one per frame: the frames' noise is shifted, not
    new, which a tracker cannot tell)."""
    if camera.noise == 0:
        return None
    shape = (camera.height + _NOISE_MARGIN, camera.width + _NOISE_MARGIN, 3)
    return np.round(camera.noise * rng.standard_normal(shape, dtype=np.float32)).astype(np.int16)
