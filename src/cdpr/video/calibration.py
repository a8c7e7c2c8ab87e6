"""Camera calibration on the robot's plane: a homography from image pixels to frame metres, and the lens.

The frame, the cables and the effector all lie in one plane, so a pinhole
camera maps that plane to the image by a plane-to-plane homography
:math:`s\\,[x, y, 1]^T = H\\,[u, v, 1]^T` (the textbook's direct linear
transform, solved here with Hartley's normalisation: each point set is
moved to its centroid and scaled to a mean distance of √2 before the SVD).
Four points fix :math:`H`, if no three of them are collinear; the natural
ones are the frame's corners, the top two being the pulleys
(:func:`frame_corners`), in the paper's Fig. 1 coordinates (origin at the
frame's bottom-left, y up). More points are solved in the least-squares
sense.

A real lens bends straight lines (radial distortion). :class:`Lens` holds
the one-coefficient radial model of OpenCV (:math:`k_1`; focal length and
centre in pixels), which a chessboard calibration (``cv2.calibrateCamera``)
gives for a real camera; the synthetic videos of :mod:`cdpr.video.rendering`
know theirs. Pixels are undistorted first, then mapped by :math:`H`, which
is fitted to undistorted pixels.
"""

from __future__ import annotations

import itertools
import os
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np
from numpy.typing import ArrayLike

from .._validate import positive, real, real_array
from ..model.robot import Robot

__all__ = ["Lens", "PlaneCalibration", "calibrate", "frame_corners"]

#: Three points count as collinear when the triangle they span is thinner than this share of its longest side.
_COLLINEAR = 1e-3


@dataclass(frozen=True)
class Lens:
    """A lens's radial distortion, OpenCV's model with one coefficient.

    A point at :math:`r` (normalised: pixels from the centre over the focal
    length) is imaged at :math:`r\\,(1 + k_1 r^2)`; :math:`k_1 < 0` is barrel
    distortion.

    Parameters
    ----------
    focal : float
        Focal length (px), > 0.
    centre : (float, float)
        Principal point (u, v) (px).
    k1 : float
        Radial distortion coefficient (1), in [-1, 1].
    """

    focal: float
    centre: tuple[float, float]
    k1: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "focal", positive("focal", self.focal, "px"))
        cu, cv = real_array("centre", self.centre).reshape(2)
        object.__setattr__(self, "centre", (float(cu), float(cv)))
        object.__setattr__(self, "k1", real("k1", self.k1, lo=-1.0, hi=1.0))

    @property
    def matrix(self) -> np.ndarray:
        """The camera matrix K (3 × 3, px)."""
        return np.array([[self.focal, 0.0, self.centre[0]], [0.0, self.focal, self.centre[1]], [0.0, 0.0, 1.0]])

    @property
    def coefficients(self) -> np.ndarray:
        """OpenCV's distortion coefficients (k1, k2, p1, p2)."""
        return np.array([self.k1, 0.0, 0.0, 0.0])

    def distort(self, u: ArrayLike, v: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Where the lens images the ideal pixel (u, v).

        Parameters
        ----------
        u, v : array_like
            Ideal (pinhole) pixel coordinates (px), broadcast together.
        """
        u, v = np.broadcast_arrays(np.asarray(u, float), np.asarray(v, float))
        xn, yn = (u - self.centre[0]) / self.focal, (v - self.centre[1]) / self.focal
        gain = 1.0 + self.k1 * (xn * xn + yn * yn)
        return self.centre[0] + self.focal * xn * gain, self.centre[1] + self.focal * yn * gain

    def undistort(self, u: ArrayLike, v: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """The ideal pixel that the lens imaged at (u, v) (``cv2.undistortPointsIter``).

        Parameters
        ----------
        u, v : array_like
            Pixel coordinates in the image (px), broadcast together.
        """
        u, v = np.broadcast_arrays(np.asarray(u, float), np.asarray(v, float))
        if self.k1 == 0.0:
            return u.copy(), v.copy()
        pts = np.stack([u.ravel(), v.ravel()], axis=-1).reshape(-1, 1, 2)
        # R = None (no rectification), which OpenCV takes and its stubs omit
        out = cv2.undistortPointsIter(pts, self.matrix, self.coefficients, None, self.matrix,  # type: ignore[call-overload]
                                      (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 50, 1e-12))
        return out[:, 0, 0].reshape(u.shape), out[:, 0, 1].reshape(u.shape)

    @classmethod
    def read(cls, path: str | os.PathLike[str]) -> Lens:
        """A lens from a camera.json: ``{"focal": f, "centre": [u, v], "k1": k1}`` (what :meth:`write` writes) or
        OpenCV's ``{"camera_matrix": 3 × 3, "dist_coeffs": [k1, k2, p1, p2, k3]}`` (k1 is kept; the mean of fx and
        fy is the focal length).

        Parameters
        ----------
        path : str or os.PathLike
            The .json file.

        Raises
        ------
        ValueError
            If the file is missing, is not JSON, or holds neither form.
        """
        from .lens import _read_lens

        return _read_lens(path)

    def write(self, path: str | os.PathLike[str]) -> Path:
        """Write the lens as a camera.json (both :meth:`read` forms: focal, centre, k1 and OpenCV's); returns
        ``path``.

        Parameters
        ----------
        path : str or os.PathLike
            The .json file to write.
        """
        from .lens import _write_lens

        return _write_lens(self, path)

    @classmethod
    def from_checkerboard(cls, video: str | os.PathLike[str], pattern: tuple[int, int] = (9, 6), *,
                          max_frames: int = 120, max_views: int = 12) -> Lens:
        """The lens measured on a clip of a checkerboard (``cv2.findChessboardCorners``, ``cv2.cornerSubPix``,
        ``cv2.calibrateCamera``; k1 only, the centre at the image's centre, square pixels): its focal length (px),
        the image's centre and k1.

        Parameters
        ----------
        video : str or os.PathLike
            The clip (mp4 or avi) showing the board, best at a few different angles.
        pattern : (int, int)
            Inner corners per row and per column of the board.
        max_frames : int
            Frames read at most.
        max_views : int
            Frames with the board found used at most (spread over those read).

        Raises
        ------
        ValueError
            If the clip cannot be read (:class:`cdpr.video.VideoReader`) or no frame shows the board.
        """
        from .lens import _lens_from_checkerboard

        return _lens_from_checkerboard(video, pattern, max_frames=max_frames, max_views=max_views)


def _points(name: str, value: ArrayLike, n: int | None = None) -> np.ndarray:
    arr = real_array(name, value)
    if arr.ndim != 2 or arr.shape[1] != 2 or arr.shape[0] < 4 or (n is not None and arr.shape[0] != n):
        want = f"{n}" if n is not None else "at least 4"
        raise ValueError(f"{name} must be {want} points (an array of shape (n, 2)), got shape {arr.shape}")
    return arr


def _general_position(pts: np.ndarray) -> bool:
    """Whether no three of the four points ``pts`` lie on one line."""
    for a, b, c in itertools.combinations(pts, 3):
        ab, ac = b - a, c - a
        longest = max(np.hypot(*ab), np.hypot(*ac), np.hypot(*(c - b)))
        if longest == 0 or abs(ab[0] * ac[1] - ab[1] * ac[0]) / longest ** 2 < _COLLINEAR:
            return False
    return True


def _check_spread(name: str, pts: np.ndarray) -> None:
    """ValueError unless some four of ``pts`` have no three on one line (a homography needs them)."""
    if not any(_general_position(pts[list(idx)]) for idx in itertools.combinations(range(len(pts)), 4)):
        raise ValueError(f"{name} are collinear (three or more of every four lie on one line): give four points "
                         f"that span a quadrilateral, e.g. the frame's corners; got {pts.tolist()}")


def _normaliser(pts: np.ndarray) -> np.ndarray:
    """Hartley's similarity: centroid to the origin, mean distance √2."""
    c = pts.mean(axis=0)
    s = np.sqrt(2.0) / np.mean(np.hypot(*(pts - c).T))
    return np.array([[s, 0.0, -s * c[0]], [0.0, s, -s * c[1]], [0.0, 0.0, 1.0]])


def _homography(pixels: ArrayLike, points: ArrayLike) -> np.ndarray:
    """The homography H (3 × 3, last entry 1) taking ``pixels`` to ``points`` (normalised DLT).

    Parameters
    ----------
    pixels : array_like, shape (n, 2)
        Image points (u, v) (px), n ≥ 4.
    points : array_like, shape (n, 2)
        The same points in the plane (x, y) (m), in the same order.

    Returns
    -------
    ndarray, shape (3, 3)
        ``[x, y, 1] ∝ H @ [u, v, 1]``; exact for four points, least squares for more.

    Raises
    ------
    ValueError
        If the arrays are not n ≥ 4 pairs of finite numbers of the same length, or either set is collinear
        (no four points with no three on one line).

    Examples
    --------
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
    >>> h = _homography([[0, 0], [2, 0], [2, 2], [0, 2]], square)
    >>> np.round(h, 12).tolist()
    [[0.5, 0.0, 0.0], [0.0, 0.5, 0.0], [0.0, 0.0, 1.0]]
    """
    src = _points("pixels", pixels)
    dst = _points("points", points, len(src))
    _check_spread("pixels", src)
    _check_spread("points", dst)
    ts, td = _normaliser(src), _normaliser(dst)
    a = np.c_[src, np.ones(len(src))] @ ts.T
    b = np.c_[dst, np.ones(len(dst))] @ td.T
    rows = []
    for (u, v, _), (x, y, _) in zip(a, b, strict=True):
        rows.append([u, v, 1, 0, 0, 0, -x * u, -x * v, -x])
        rows.append([0, 0, 0, u, v, 1, -y * u, -y * v, -y])
    h = np.linalg.svd(np.asarray(rows))[2][-1].reshape(3, 3)
    h = np.linalg.inv(td) @ h @ ts
    return h / h[2, 2]


@dataclass(frozen=True)
class PlaneCalibration:
    """A camera calibrated on the robot's plane: image pixels ↔ frame metres (Fig. 1 coordinates).

    Parameters
    ----------
    matrix : ndarray, shape (3, 3)
        Homography from undistorted pixels to frame metres.
    image_size : (int, int)
        Width and height of the image (px).
    lens : Lens or None
        The lens's distortion; None for a distortion-free camera.
    pixels : ndarray, shape (n, 2), optional
        The image points it was calibrated from (px, as seen in the image, before undistortion).
    points : ndarray, shape (n, 2), optional
        Their frame coordinates (m).
    typed : ndarray, shape (n, 2)
        Made on a first frame from typed points (:func:`cdpr.video.calibrate_on_frame`): the points as typed (px),
        each snapped to :attr:`pixels` (the typed position when snapping was off); shape (0, 2) otherwise.
    snap_kinds : tuple of str
        Per typed point, the mark it snapped to: ``"disc"`` (a dark or bright disc: the centre of the ellipse fitted
        to its rim, re-centred on the plane), ``"corner"`` (a corner of the frame's profile or a checkerboard
        corner: ``cv2.cornerSubPix``) or ``"none"`` (no mark found, or snapping off); () when not made on a frame.
    snap_messages : tuple of str
        Per typed point, '' when snapped (or snapping off), else why not (e.g. "no mark found within 6 px of point
        3; using your click").
    lens_message : str
        Made on a first frame: the lens's line for the user (how the lens was resolved); "" otherwise.
    """

    matrix: np.ndarray
    image_size: tuple[int, int]
    lens: Lens | None = None
    pixels: np.ndarray | None = None
    points: np.ndarray | None = None
    typed: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    snap_kinds: tuple[str, ...] = ()
    snap_messages: tuple[str, ...] = ()
    lens_message: str = ""

    def _kept(self) -> tuple[np.ndarray, np.ndarray]:
        """The calibration points (pixels, frame points); ValueError for a calibration made without them."""
        if self.pixels is None or self.points is None:
            raise ValueError("this calibration keeps no points (made from a matrix alone): calibrate() from "
                             "points to get its residuals")
        return self.pixels, self.points

    @property
    def residuals_px(self) -> np.ndarray:
        """Per calibration point, the image distance between it and its frame point mapped back (px); zero for
        four points, the least-squares misfit for more."""
        pixels, points = self._kept()
        u, v = self.to_pixels(*points.T)
        return np.hypot(u - pixels[:, 0], v - pixels[:, 1])

    @property
    def residuals_m(self) -> np.ndarray:
        """Per calibration point, the frame distance between its pixel mapped to the frame and its frame
        point (m)."""
        pixels, points = self._kept()
        x, y = self.to_frame(*pixels.T)
        return np.hypot(x - points[:, 0], y - points[:, 1])

    def to_frame(self, u: ArrayLike, v: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Frame coordinates (x, y) (m) of image pixels (u, v).

        Parameters
        ----------
        u, v : array_like
            Pixel coordinates in the image (px), broadcast together.
        """
        if self.lens is not None:
            u, v = self.lens.undistort(u, v)
        return _apply(self.matrix, u, v)

    def to_pixels(self, x: ArrayLike, y: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Image pixels (u, v) of frame points (x, y) (m).

        Parameters
        ----------
        x, y : array_like
            Frame coordinates (m), broadcast together.
        """
        u, v = _apply(np.linalg.inv(self.matrix), x, y)
        return (u, v) if self.lens is None else self.lens.distort(u, v)

    def pixel_size(self, x: float, y: float) -> float:
        """Side of one pixel on the plane near (x, y) (m): the square root of the local area per pixel.

        Parameters
        ----------
        x, y : float
            Frame point (m).
        """
        u, v = self.to_pixels(np.array([x, x]), np.array([y, y]))
        xs, ys = self.to_frame(u + np.array([0.0, 1.0]), v)
        xt, yt = self.to_frame(u[0], v[0] + 1.0)
        ax, ay, bx, by = xs[1] - xs[0], ys[1] - ys[0], xt - xs[0], yt - ys[0]
        return float(np.sqrt(abs(ax * by - ay * bx)))


def _apply(h: np.ndarray, u: ArrayLike, v: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    u, v = np.broadcast_arrays(np.asarray(u, float), np.asarray(v, float))
    w = h[2, 0] * u + h[2, 1] * v + h[2, 2]
    return (h[0, 0] * u + h[0, 1] * v + h[0, 2]) / w, (h[1, 0] * u + h[1, 1] * v + h[1, 2]) / w


def calibrate(pixels: ArrayLike, points: ArrayLike, image_size: tuple[int, int],
              lens: Lens | None = None) -> PlaneCalibration:
    """Calibrate the camera on the robot's plane from ≥ 4 points seen in the image.

    Parameters
    ----------
    pixels : array_like, shape (n, 2)
        Where the points are in the image (u right, v down) (px), inside the image.
    points : array_like, shape (n, 2)
        The same points on the frame (x, y) (m), e.g. :func:`frame_corners`.
    image_size : (int, int)
        Width and height of the image (px).
    lens : Lens, optional
        The lens's distortion (none by default).

    Returns
    -------
    PlaneCalibration

    Raises
    ------
    ValueError
        If a pixel lies outside the image, or the homography refuses the points.
    """
    size = real_array("image_size", image_size, lo=1.0).reshape(-1)
    if size.shape != (2,):
        raise ValueError(f"image_size must be (width, height) in px, got {image_size!r}")
    width, height = (int(s) for s in size)
    src = _points("pixels", pixels)
    outside = [(float(u), float(v)) for u, v in src if not (0 <= u <= width - 1 and 0 <= v <= height - 1)]
    if outside:
        raise ValueError(f"pixels must lie inside the {width} × {height} px image (u in [0, {width - 1}], "
                         f"v in [0, {height - 1}]); {outside} is outside: type where the points show in the "
                         "first frame")
    und = np.stack(lens.undistort(*src.T), axis=-1) if lens is not None else src
    dst = _points("points", points, len(src))
    return PlaneCalibration(_homography(und, dst), (width, height), lens, src.copy(), dst.copy())


def frame_corners(robot: Robot) -> np.ndarray:
    """The frame's four corners (m), the natural calibration points: bottom-left, bottom-right, then the right
    and the left pulley.

    Parameters
    ----------
    robot : Robot
        Its frame_width W and frame_height H.

    Returns
    -------
    ndarray, shape (4, 2)
        (0, 0), (W, 0), (W, H), (0, H).
    """
    w, h = robot.frame_width, robot.frame_height
    return np.array([[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]])
