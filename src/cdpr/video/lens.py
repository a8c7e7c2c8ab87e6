"""The lens's radial distortion: estimated from the first frame, measured on a checkerboard clip, or typed.

A phone's or a webcam's wide lens bends straight lines (barrel distortion, several per cent of the radius at the
image's corners), which a plane-to-plane homography cannot undo: millimetres on the robot's plane. Three sources
of the one-coefficient model :class:`cdpr.video.Lens`:

* estimated (``--lens auto``, :func:`calibrate_on_frame`), the **plumb-line method** on the first frame itself: the
  inner edges of the frame's profile run straight between the four calibration points in the world, so their
  curvature in the image is the lens's. Sub-pixel points of each edge are found on lines across it (the gradient's
  maximum, a parabola through its three top samples), then :math:`k_1` is the value
  (``scipy.optimize.minimize_scalar``) that makes each edge's undistorted points collinear (least squares on their
  distances from each edge's own best line).
* :meth:`cdpr.video.Lens.from_checkerboard`: a clip of a printed checkerboard (``cv2.findChessboardCorners``,
  ``cv2.cornerSubPix``, ``cv2.calibrateCamera`` with the principal point at the image's centre, square pixels,
  no tangential distortion and :math:`k_1` only).
* typed: a number (the distortion at the image's corners), or a camera.json (:meth:`cdpr.video.Lens.read`, also
  OpenCV's ``camera_matrix`` / ``dist_coeffs``; :meth:`cdpr.video.Lens.write` writes one).

:func:`calibrate_on_frame` is the whole calibration from a first frame and typed points: snapped
(each point to the sub-pixel centre of the mark under it), the lens resolved, calibrated, the discs re-centred on
the plane (each disc's rim undistorted, its centre fitted again), the lens estimated again and calibrated again.

Convention for a lens without a known focal length (estimated or typed): the centre is the image's centre and the
focal length half the image's diagonal (px), so :math:`k_1` is the radial distortion at the image's corners as a
fraction (:math:`k_1 = -0.06`: barrel, 6 % of the radius at the corners). The model's distortion depends on
:math:`k_1 / f^2` alone, so this choice loses nothing.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import replace
from pathlib import Path
from typing import NamedTuple

import cv2
import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import minimize_scalar

from .._validate import real, real_array
from .calibration import Lens, PlaneCalibration, calibrate
from .marks import _SNAP_RADIUS, _grey, _recentre_discs, _Snap, _snap_points
from .tracking import VideoReader

__all__ = ["calibrate_on_frame"]

_K1_BOUND = 0.3  # the plumb-line fit searches k1 (_default_lens convention) in [-0.3, 0.3]
_STEP = 2.0  # px between the lines across an edge
_MIN_POINTS = 20  # edge points an edge needs to count
_MAX_RESIDUAL = 1.5  # px RMS: straighter than this, or the "edges" were not the frame's


def _default_lens(image_size: tuple[int, int], k1: float) -> Lens:
    """The lens of distortion ``k1`` at the image's corners: centre at the image's centre, focal length half its
    diagonal.

    Parameters
    ----------
    image_size : (int, int)
        Width and height of the image (px).
    k1 : float
        The radial distortion at the image's corners as a fraction (1), in [-0.5, 0.5]; < 0 barrel.
    """
    w, h = (float(s) for s in real_array("image_size", image_size, lo=1.0).reshape(2))
    k1 = real("k1", k1, lo=-0.5, hi=0.5)
    return Lens(math.hypot(w, h) / 2.0, (w / 2.0, h / 2.0), k1)


class _LensEstimate(NamedTuple):
    """What ``_estimate_lens`` found on the frame's edges.

    Attributes
    ----------
    lens : Lens or None
        The estimate (:func:`_default_lens` convention); None when the frame's edges were not found.
    n_edge_points : int
        Edge points the fit used.
    residual_px : float
        RMS distance of the undistorted edge points from their straight lines (px); NaN without an estimate.
    message : str
        One line for the user, e.g. "lens: k1 = -0.061 from the frame's edges (4 edges, 812 points, 0.21 px RMS)".
    """

    lens: Lens | None
    n_edge_points: int
    residual_px: float
    message: str


def _edge(grey: np.ndarray, a: np.ndarray, b: np.ndarray, inside: np.ndarray) -> np.ndarray:
    """Sub-pixel points of the frame's edge that runs from corner ``a`` to corner ``b`` (px, as seen)."""
    length = float(np.hypot(*(b - a)))
    if length < 4 * _MIN_POINTS:  # px: too short an edge to hold the points a fit needs (or the corners coincide)
        return np.empty((0, 2))
    t = (b - a) / length
    n = np.array([-t[1], t[0]])
    if n @ (0.5 * (a + b) - inside) < 0:
        n = -n  # outwards
    margin = max(0.06 * length, 10.0)
    s = np.arange(margin, length - margin, _STEP)
    reach = 6.0 + 0.02 * length
    across = np.arange(-reach, reach + 0.01, 0.5)
    base = a + s[:, None] * t
    pu = base[:, 0, None] + across[None, :] * n[0]
    pv = base[:, 1, None] + across[None, :] * n[1]
    prof = cv2.remap(grey, pu.astype(np.float32), pv.astype(np.float32), cv2.INTER_LINEAR,
                     borderMode=cv2.BORDER_REPLICATE)
    grad = np.gradient(prof, axis=1)
    sign = 1.0 if np.median(grad.max(axis=1)) > np.median(-grad.min(axis=1)) else -1.0
    g = sign * grad
    k = np.clip(np.argmax(g, axis=1), 1, across.size - 2)
    rows = np.arange(s.size)
    g0, g1, g2 = g[rows, k - 1], g[rows, k], g[rows, k + 1]
    den = g0 - 2 * g1 + g2
    off = across[k] + 0.5 * np.where(den < 0, 0.5 * (g0 - g2) / np.where(den < 0, den, -1.0), 0.0)
    # the step across the edge (2 to 6 px beyond against as far before) must be the frame's: not a thin line (a
    # cable), not a much darker disc (a pulley)
    step = np.array([sign * (prof[r, kk + 4:kk + 13].mean() - prof[r, kk - 12:kk - 3].mean())
                     if 12 <= kk < across.size - 12 else np.nan for r, kk in zip(rows, k, strict=True)])
    if not np.isfinite(step).any():
        return np.empty((0, 2))
    typical = np.nanmedian(step)
    good = np.isfinite(step) & (step > 0.6 * typical) & (step < 1.6 * typical) & (g1 > 0)
    for _ in range(3):
        if good.sum() < _MIN_POINTS:
            return np.empty((0, 2))
        fit = np.polyval(np.polyfit(s[good], off[good], 2), s)
        dev = np.abs(off - fit)
        good &= dev < max(0.75, 4.0 * float(np.median(dev[good])))
    return base[good] + off[good, None] * n


def _line_residuals(pts: np.ndarray) -> np.ndarray:
    """Distances of ``pts`` from their total-least-squares line (px)."""
    d = pts - pts.mean(axis=0)
    normal = np.linalg.eigh(d.T @ d)[1][:, 0]
    return d @ normal


def _edge_points(image: np.ndarray, corners: ArrayLike) -> tuple[np.ndarray, list[np.ndarray]]:
    grey = cv2.GaussianBlur(_grey(image), (0, 0), 1.0)
    c = real_array("corners", corners)
    if c.shape != (4, 2):
        raise ValueError(f"corners must be the frame's 4 corners (u, v) in px, shape (4, 2), got shape {c.shape}")
    inside = c.mean(axis=0)
    edges = [_edge(grey, c[i], c[(i + 1) % 4], inside) for i in range(4)]
    return c, edges


def _estimate_lens(image: np.ndarray, corners: ArrayLike) -> _LensEstimate:
    """The lens's distortion from the curvature of the frame's straight profiles in the first frame (plumb line).

    Parameters
    ----------
    image : ndarray
        The first frame (BGR or grey, uint8).
    corners : array_like, shape (4, 2)
        The frame's corners as seen (px): bottom-left, bottom-right, then the right and the left pulley (the
        calibration points, best snapped). Each consecutive pair lies on one
        straight inner edge of the profile.

    Returns
    -------
    _LensEstimate
        With ``lens`` None and a message saying so when fewer than three edges are found or they are not
        straight to 1.5 px RMS (never raises for that).
    """
    c, edges = _edge_points(image, corners)
    size = (image.shape[1], image.shape[0])
    used = [(np.vstack([e, c[i], c[(i + 1) % 4]])) for i, e in enumerate(edges) if len(e) >= _MIN_POINTS]
    n_points = int(sum(len(e) for e in edges if len(e) >= _MIN_POINTS))
    if len(used) < 3:
        return _LensEstimate(None, n_points, math.nan,
                            f"lens: the frame's straight edges were not found between the corners ({len(used)} of 4 "
                            "edges); assuming no distortion (give --lens K1 or a camera.json to correct it)")

    def cost(k1: float) -> float:
        lens = _default_lens(size, k1)
        return float(sum(np.sum(_line_residuals(np.stack(lens.undistort(*e.T), axis=-1)) ** 2) for e in used))

    best = minimize_scalar(cost, bounds=(-_K1_BOUND, _K1_BOUND), method="bounded", options={"xatol": 1e-6})
    k1 = float(best.x)
    residual = math.sqrt(float(best.fun) / sum(len(e) for e in used))
    if residual > _MAX_RESIDUAL:
        return _LensEstimate(None, n_points, residual,
                            f"lens: the edges between the corners are not straight lines ({residual:.1f} px RMS "
                            "after the best correction): not the frame's profile? assuming no distortion")
    return _LensEstimate(_default_lens(size, k1), n_points, residual,
                        f"lens: k1 = {k1:.3f} from the frame's edges ({len(used)} edges, {n_points} points, "
                        f"{residual:.2f} px RMS)")


def _lens_from_checkerboard(video: str | os.PathLike[str], pattern: tuple[int, int] = (9, 6), *,
                            max_frames: int = 120, max_views: int = 12) -> Lens:
    """:meth:`Lens.from_checkerboard` (its parameters and errors are documented there)."""
    cols, rows = (int(p) for p in pattern)
    grid = np.zeros((cols * rows, 3), np.float32)
    grid[:, :2] = np.mgrid[0:cols, 0:rows].T.reshape(-1, 2)
    found: list[np.ndarray] = []
    n_read = 0
    with VideoReader(video) as reader:
        size = reader.size
        for frame in reader:
            if n_read >= max_frames:
                break
            n_read += 1
            grey = cv2.cvtColor(frame, cv2.COLOR_BGR2GRAY)
            ok, pts = cv2.findChessboardCorners(grey, (cols, rows), None,
                                                cv2.CALIB_CB_ADAPTIVE_THRESH | cv2.CALIB_CB_NORMALIZE_IMAGE)
            if ok:
                crit = (cv2.TERM_CRITERIA_EPS | cv2.TERM_CRITERIA_COUNT, 50, 1e-4)
                found.append(cv2.cornerSubPix(grey, pts, (5, 5), (-1, -1), crit))
    if not found:
        raise ValueError(f"no checkerboard of {cols} × {rows} inner corners found in {Path(video).name} "
                         f"({n_read} frames read); film one, or use --lens auto")
    views = [found[i] for i in np.unique(np.linspace(0, len(found) - 1, min(max_views, len(found))).astype(int))]
    w, h = size
    guess = _default_lens(size, 0.0).matrix
    flags = (cv2.CALIB_USE_INTRINSIC_GUESS | cv2.CALIB_FIX_PRINCIPAL_POINT | cv2.CALIB_FIX_ASPECT_RATIO
             | cv2.CALIB_ZERO_TANGENT_DIST | cv2.CALIB_FIX_K2 | cv2.CALIB_FIX_K3)
    _, k, dist, _, _ = cv2.calibrateCamera([grid] * len(views), views, (w, h), guess, np.zeros(5), flags=flags)
    return Lens(float(k[0, 0]), (float(k[0, 2]), float(k[1, 2])), float(dist.ravel()[0]))


def _read_lens(path: str | os.PathLike[str]) -> Lens:
    """:meth:`Lens.read` (the two forms and the errors are documented there)."""
    path = Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError:
        raise ValueError(f"{path}: no such file; give a camera.json (focal, centre, k1)") from None
    except json.JSONDecodeError as e:
        raise ValueError(f"{path} is not JSON ({e.msg}, line {e.lineno}); give a camera.json (focal, centre, k1)"
                         ) from None
    try:
        if isinstance(data, dict) and "focal" in data:
            return Lens(float(data["focal"]), tuple(data["centre"]), float(data.get("k1", 0.0)))
        if isinstance(data, dict) and "camera_matrix" in data:
            k = np.asarray(data["camera_matrix"], float).reshape(3, 3)
            dist = np.asarray(data.get("dist_coeffs", [0.0]), float).ravel()
            return Lens(0.5 * (k[0, 0] + k[1, 1]), (k[0, 2], k[1, 2]), float(dist[0]) if dist.size else 0.0)
    except (KeyError, TypeError, ValueError) as e:
        raise ValueError(f"{path}: not a camera description ({e}); give focal (px), centre [u, v] (px) and k1"
                         ) from None
    raise ValueError(f"{path}: no 'focal' nor 'camera_matrix' key; give focal (px), centre [u, v] (px) and k1")


def _write_lens(lens: Lens, path: str | os.PathLike[str]) -> Path:
    """Write ``lens`` as a camera.json (both :meth:`Lens.read` forms: focal, centre, k1 and OpenCV's).

    Parameters
    ----------
    lens : Lens
        The lens.
    path : str or os.PathLike
        The .json file to write.

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    path = Path(path)
    data = {"focal": lens.focal, "centre": list(lens.centre), "k1": lens.k1,
            "camera_matrix": lens.matrix.tolist(), "dist_coeffs": [lens.k1, 0.0, 0.0, 0.0, 0.0]}
    path.write_text(json.dumps(data, indent=2) + "\n", encoding="utf-8")
    return path


def _resolve_lens(spec: str, image: np.ndarray, corners: ArrayLike) -> tuple[Lens | None, str]:
    """The lens the command line's ``--lens`` names, and one line for the user.

    Parameters
    ----------
    spec : str
        ``"auto"`` (estimated from the frame's edges, the plumb-line method; no lens, with a line saying so, when
        the frame's edges are not found), ``"none"``, a number (k1, the distortion at the image's corners, with
        the convention above) or a .json file (:meth:`Lens.read`).
    image : ndarray
        The first frame (BGR or grey, uint8).
    corners : array_like, shape (4, 2)
        The frame's corners as seen (px), for ``"auto"``.

    Raises
    ------
    ValueError
        For any other ``spec``, a number out of range or an unreadable .json.
    """
    text = str(spec).strip()
    size = (int(image.shape[1]), int(image.shape[0]))
    if text == "auto":
        est = _estimate_lens(image, corners)
        return est.lens, est.message
    if text == "none":
        return None, "lens: none (no distortion correction)"
    if text.lower().endswith(".json"):
        lens = _read_lens(text)
        return lens, f"lens: k1 = {lens.k1:.3f}, focal {lens.focal:.0f} px, from {Path(text).name}"
    try:
        k1 = float(text)
    except ValueError:
        raise ValueError(f"--lens must be auto, none, a number K1 (the distortion at the image's corners, e.g. "
                         f"-0.06) or a camera.json file, got {spec!r}") from None
    if not (math.isfinite(k1) and -0.5 <= k1 <= 0.5):
        raise ValueError(f"--lens K1 must be a number in [-0.5, 0.5] (the distortion at the image's corners, e.g. "
                         f"-0.06 for 6 % barrel), got {spec!r}")
    return _default_lens(size, k1), f"lens: k1 = {k1:.3f} typed (the distortion at the image's corners)"


def calibrate_on_frame(image: np.ndarray, pixels: ArrayLike, points: ArrayLike, lens: str | Lens = "auto", *,
                       snap: bool = True, radius: float = _SNAP_RADIUS) -> PlaneCalibration:
    """Calibrate the camera on ``image`` from typed points: snap them, resolve the lens, calibrate, re-centre the
    discs on the plane, and calibrate again.

    Parameters
    ----------
    image : ndarray
        The first frame (BGR or grey, uint8).
    pixels : array_like, shape (n, 2)
        The typed points (u, v) (px), n >= 4; the first four are the frame's corners (bottom-left, bottom-right,
        right pulley, left pulley), whose edges the lens estimate (``lens="auto"``) uses.
    points : array_like, shape (n, 2)
        Their frame coordinates (m).
    lens : str or Lens
        ``"auto"`` (estimated from the frame's edges, the plumb-line method; no lens, with a line saying so, when
        the frame's edges are not found), ``"none"``, a number (k1, the distortion at the image's corners, with
        the module's convention), a camera.json path (:meth:`cdpr.video.Lens.read`); or the lens itself (one
        known otherwise, e.g. a synthetic video's own). The command line's ``--lens``.
    snap : bool
        Snap each point to the sub-pixel centre of the mark under it (a disc or a corner, within ``radius``);
        off: use them as typed.
    radius : float
        How far from each point a mark is searched (px).

    Returns
    -------
    PlaneCalibration
        Its ``pixels`` are the snapped positions, its ``lens`` the one resolved, its ``typed``, ``snap_kinds``
        and ``snap_messages`` each typed point and the mark it snapped to (kind "none" when snapping was off)
        and its ``lens_message`` the lens's line for the user.

    Raises
    ------
    ValueError
        For a bad ``lens`` (any other text, a number outside [-0.5, 0.5], an unreadable .json), or as snapping
        and :func:`cdpr.video.calibrate` do.
    """
    typed = real_array("pixels", pixels)
    if typed.ndim != 2 or typed.shape[1] != 2 or len(typed) < 4:
        raise ValueError(f"pixels must be at least 4 points (an array of shape (n, 2)), got shape {typed.shape}")
    size = (int(image.shape[1]), int(image.shape[0]))
    snapped = _snap_points(image, typed, radius) if snap else tuple(
        _Snap((float(u), float(v)), (float(u), float(v)), "none", "") for u, v in typed)
    pos = np.array([p.position for p in snapped])
    resolved: Lens | None
    if isinstance(lens, Lens):
        resolved, line = lens, f"lens: k1 = {lens.k1:.3f}, focal {lens.focal:.0f} px, given"
    else:
        resolved, line = _resolve_lens(lens, image, pos[:4])
    cal = calibrate(pos, points, size, resolved)
    if any(p.kind == "disc" for p in snapped):
        snapped = _recentre_discs(snapped, cal)
        pos = np.array([p.position for p in snapped])
        if isinstance(lens, str) and lens.strip() == "auto":
            resolved, line = _resolve_lens(lens, image, pos[:4])
        cal = calibrate(pos, points, size, resolved)
    return replace(cal, typed=typed, snap_kinds=tuple(p.kind for p in snapped),
                   snap_messages=tuple(p.message for p in snapped), lens_message=line)
