"""Calibration points snapped to the mark under them: a clicked or typed pixel refined to a sub-pixel centre.

A person clicking on a frame is a pixel or two off; a 1 px error on each of the four corners costs millimetres on
the robot's plane. :func:`cdpr.video.calibrate_on_frame` looks within 6 px of each typed point for one of the marks a
calibration uses and returns its sub-pixel centre:

* **a disc**, dark (the pulleys, the frame's top corners) or bright (a sticker): the disc is segmented (Otsu's
  threshold in a window that grows until the disc fits, an opening that cuts off thin lines such as a cable
  leaving a pulley), then its rim is found to sub-pixel on rays from its centre (where the intensity crosses the
  half-way level between the disc's inside and the background just outside *that* ray) and an ellipse is fitted
  to the rim points (``cv2.fitEllipse``): its centre is the mark's. Rays whose outside is not background (a
  cable) are dropped. A plain intensity-weighted centroid would be pulled towards the brighter side when the
  background differs around the disc, as it does for a pulley sitting on the corner of a grey bar and a pale wall;
  the per-ray half-level rim does not care.
* **a corner**, the inner corner of the frame's aluminium profile (an L: one quadrant of wall, three of bar) or a
  checkerboard's X-corner: the strongest Shi–Tomasi response (``cv2.cornerMinEigenVal``) within the radius,
  refined by ``cv2.cornerSubPix``, then by the two edges: the directions leaving the corner are read on a small
  circle round it, each edge is followed over up to :data:`_EDGE_REACH` px (until its contrast fades: another
  corner), a straight line is fitted to its sub-pixel points and the corner is where the two lines cross. On each
  line across an edge its position is that of the sharp step of the same area (the profile's integral), exact
  for pixels that average the light over their area, where the interpolated half-level crossing (or the
  gradient's peak) is off by up to 0.1 px depending on the edge's phase. ``cornerSubPix`` alone, which solves the
  same geometry (every gradient perpendicular to the line to the corner) over an 11 px window, was 0.2–0.5 px
  off on compressed frames; the edges' 60 px bring that to 0.1–0.3 px (compression itself shifts an edge by up
  to 0.2 px; on the uncompressed synthetic frame the corners are within 0.08 px).

A point with no mark near it (plain wall, a straight edge) keeps its typed position, with a message saying so.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import cv2
import numpy as np
from numpy.typing import ArrayLike

from .._validate import positive, real_array
from .calibration import PlaneCalibration

__all__: list[str] = []

#: px: a mark is searched within this distance of the typed point.
_SNAP_RADIUS = 6.0

_MIN_CONTRAST = 12.0  # DN: a mark differs from its surroundings by at least this much
_WINDOWS = (16, 32, 64, 128, 256)  # px: half-sides of the windows a disc is searched in, growing until it fits
_MIN_DISC_RADIUS = 2.5  # px
_RIM_SHARE = 0.7  # of the rays from a disc's centre must cross its rim (the rest: cables, other marks)
_ROUNDNESS = 0.08  # a disc's rim radius (whitened by its moments) varies by less than this share
_CORNER_SHARE = 0.1  # a corner's smaller eigenvalue is at least this share of the larger (an edge: ~0)
_CORNER_WIN = 5  # px: cornerSubPix's half window
_EDGE_REACH = 60  # px: how far along its edges a corner is fitted
_EDGE_START = 16  # px: the first, rough stretch of each edge
_EDGE_FROM = 3.0  # px from the corner: the first line across an edge
_EDGE_SPAN = 1.5  # px each side of an edge over which its profile is integrated (its levels: 3 to 4 px out)


class _Snap(NamedTuple):
    """A typed point and the mark it snapped to (inside :func:`cdpr.video.calibrate_on_frame`, which keeps them as
    :class:`cdpr.video.PlaneCalibration`'s ``typed``, ``pixels``, ``snap_kinds`` and ``snap_messages``).

    Attributes
    ----------
    typed : (float, float)
        (u, v) as clicked or typed (px).
    position : (float, float)
        (u, v) snapped to the mark's sub-pixel centre (px); equal to ``typed`` when no mark was found.
    kind : str
        ``"disc"`` (a dark or bright disc: the centre of the ellipse fitted to its rim), ``"corner"`` (a corner of
        the frame's profile or a checkerboard corner: ``cv2.cornerSubPix``) or ``"none"``.
    message : str
        '' when snapped, else why not (e.g. "no mark found within 6 px of point 3; using your click").
    rim : ndarray, shape (m, 2), optional
        A disc's sub-pixel rim points (px), for
        :func:`cdpr.video.calibrate_on_frame` to re-centre the disc on the plane; None for other marks.
    """

    typed: tuple[float, float]
    position: tuple[float, float]
    kind: str
    message: str
    rim: np.ndarray | None = None

    @property
    def snapped(self) -> bool:
        """Whether a mark was found (``position`` is the mark's centre)."""
        return self.kind != "none"


def _grey(image: np.ndarray) -> np.ndarray:
    """``image`` (BGR or grey, uint8) as a float32 grey image."""
    img = np.asarray(image)
    if img.ndim == 3 and img.shape[2] == 3:
        img = cv2.cvtColor(img.astype(np.uint8), cv2.COLOR_BGR2GRAY)
    elif img.ndim == 3 and img.shape[2] == 1:
        img = img[..., 0]
    if img.ndim != 2 or min(img.shape) < 8:
        raise ValueError(f"image must be a BGR or grey picture (h, w[, 3]) of at least 8 × 8 px, got shape "
                         f"{np.shape(image)}")
    return img.astype(np.float32)


def _window(shape: tuple[int, ...], u: float, v: float, half: int) -> tuple[int, int, int, int]:
    h, w = shape[:2]
    return (max(int(u) - half, 0), max(int(v) - half, 0), min(int(u) + half + 1, w), min(int(v) + half + 1, h))


def _disc_blob(grey: np.ndarray, u: float, v: float,
               radius: float) -> tuple[np.ndarray, float, float] | None:
    """A round blob (dark or bright) whose centroid is within ``radius`` of (u, v): its mask in the window and
    its rough centre (u, v) in the image; None if there is none."""
    for half in _WINDOWS:
        a0, b0, a1, b1 = _window(grey.shape, u, v, half)
        win = grey[b0:b1, a0:a1]
        lo, hi = np.percentile(win, (1, 99))
        if hi - lo < _MIN_CONTRAST:
            return None
        t, _ = cv2.threshold(np.clip((win - lo) * (255.0 / (hi - lo)), 0, 255).astype(np.uint8), 0, 255,
                             cv2.THRESH_BINARY | cv2.THRESH_OTSU)
        level = lo + t * (hi - lo) / 255.0
        grow = False
        for mask in (win < level, win > level):
            found = _round_component(mask, u - a0, v - b0, radius, 3 if half <= 16 else half // 4 + 1)
            if isinstance(found, str):
                grow = True
            elif found is not None:
                comp, cu, cv = found
                return comp, cu + a0, cv + b0
        if not grow or (a1 - a0 >= grey.shape[1] and b1 - b0 >= grey.shape[0]):
            return None
    return None


def _round_component(mask: np.ndarray, u: float, v: float, radius: float,
                     k: int) -> tuple[np.ndarray, float, float] | str | None:
    """The round component of ``mask`` (opened by a ``k`` px disc: lines thinner than that, a cable leaving a
    pulley, are cut off) whose centroid is nearest (u, v), within ``radius``; "touches" when the nearest candidate
    touches the window's edge (the window is too small); None when there is none."""
    m = cv2.morphologyEx(mask.astype(np.uint8), cv2.MORPH_OPEN, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k)))
    n, labels, stats, centroids = cv2.connectedComponentsWithStats(m, connectivity=4)
    if n < 2:
        return None
    dist = np.hypot(centroids[1:, 0] - u, centroids[1:, 1] - v)
    j = 1 + int(np.argmin(dist))
    if dist[j - 1] > radius:
        return None
    x0, y0, w, h, area = (int(stats[j, i]) for i in range(5))
    if x0 == 0 or y0 == 0 or x0 + w == m.shape[1] or y0 + h == m.shape[0]:
        return "touches"
    if area < math.pi * _MIN_DISC_RADIUS ** 2:
        return None
    comp = labels == j
    if not _is_round(comp, centroids[j]):
        return None
    return comp, float(centroids[j, 0]), float(centroids[j, 1])


def _is_round(comp: np.ndarray, centre: np.ndarray) -> bool:
    """Whether the component's outline is an ellipse: its radius, whitened by the component's second moments,
    varies by less than :data:`_ROUNDNESS` (plus half a pixel's quantisation)."""
    vv, uu = np.nonzero(comp)
    d = np.stack([uu - centre[0], vv - centre[1]])
    cov = d @ d.T / d.shape[1]
    contours, _ = cv2.findContours(comp.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_NONE)
    rim = np.concatenate(contours)[:, 0, :].T - centre[:, None]
    evals, evecs = np.linalg.eigh(cov)
    if evals.min() <= 0:
        return False
    white = (evecs.T @ rim) / np.sqrt(evals)[:, None]
    r = np.hypot(*white)
    mean_radius = 2.0 * math.sqrt(evals.min())
    return bool(np.std(r) / np.mean(r) < _ROUNDNESS + 0.5 / mean_radius)


def _ellipse_radius(cov4: np.ndarray, ang: np.ndarray) -> np.ndarray:
    """The radius in each direction ``ang`` of the ellipse x^T cov4^-1 x = 1 (px)."""
    d = np.stack([np.cos(ang), np.sin(ang)])
    return 1.0 / np.sqrt(np.einsum("in,ij,jn->n", d, np.linalg.inv(cov4), d))


def _fit_ellipse(p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``cv2.fitEllipse`` of the points ``p`` (n, 2): its centre and 4 × its covariance (axes² on the diagonal)."""
    (eu, ev), (w, h), deg = cv2.fitEllipse(p.astype(np.float32))
    a = math.radians(deg)
    rot = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
    return np.array([eu, ev]), rot @ np.diag([(w / 2) ** 2, (h / 2) ** 2]) @ rot.T


def _disc_centre(grey: np.ndarray, comp: np.ndarray, cu: float,
                 cv: float) -> tuple[tuple[float, float], np.ndarray] | None:
    """The centre of the ellipse fitted to the disc's sub-pixel rim, and the rim points (px).

    On rays from the rough centre (cu, cv), about the rim the blob's moments predict (an ellipse: a disc seen
    at an angle), the rim is where the intensity crosses half-way between the disc's inside and the background
    just outside that ray. Rays whose outside is not background (a cable leaving the disc) are dropped, then
    points more than a pixel off the fitted ellipse, and the ellipse fitted again."""
    vv, uu = np.nonzero(comp)
    cov4 = 4.0 * np.cov(np.stack([uu, vv]).astype(float))
    r0 = math.sqrt(comp.sum() / math.pi)
    n_rays = int(np.clip(2 * math.pi * r0, 32, 360))
    ang = np.linspace(0.0, 2 * math.pi, n_rays, endpoint=False)
    rim = _ellipse_radius(cov4, ang)
    dr = np.arange(-min(6.0, 0.5 * r0), 6.01, 0.25)
    rr = rim[:, None] + dr[None, :]
    prof = _sample(grey, cu + np.cos(ang)[:, None] * rr, cv + np.sin(ang)[:, None] * rr)
    inside = float(np.median(prof[:, dr <= -0.5 * min(6.0, 0.5 * r0)]))
    outside = np.median(prof[:, dr >= 3.0], axis=1)
    contrast = outside - inside
    typical = float(np.median(contrast))
    keep = (np.sign(contrast) == np.sign(typical)) & (np.abs(contrast) >= 0.5 * abs(typical))
    pts = []
    for k in np.flatnonzero(keep):
        x = (prof[k] - 0.5 * (inside + outside[k])) * np.sign(typical)  # < 0 inside, > 0 outside
        cross = np.flatnonzero((x[:-1] <= 0) & (x[1:] > 0))
        if cross.size == 0:
            continue
        i = cross[np.argmin(np.abs(dr[cross]))]
        r = rr[k, i] + 0.25 * x[i] / (x[i] - x[i + 1])
        pts.append((cu + r * math.cos(ang[k]), cv + r * math.sin(ang[k])))
    if len(pts) < _RIM_SHARE * n_rays:
        return None
    p = np.array(pts)
    for _ in range(2):
        centre, fit = _fit_ellipse(p)
        d = p - centre
        off = np.hypot(*d.T) - _ellipse_radius(fit, np.arctan2(d[:, 1], d[:, 0]))
        p = p[np.abs(off) < 1.0]
        if len(p) < _RIM_SHARE * n_rays:  # not a disc all round: a piece cut out of a larger shape
            return None
    centre, _ = _fit_ellipse(p)
    return (float(centre[0]), float(centre[1])), p


def _corner(grey: np.ndarray, u: float, v: float, radius: float) -> tuple[float, float] | None:
    """The sub-pixel corner (an L or an X) at the strongest corner response within ``radius`` of (u, v):
    ``cv2.cornerSubPix``, then the intersection of the two edges fitted over :data:`_EDGE_REACH` px."""
    half = int(math.ceil(radius)) + _CORNER_WIN + 4
    a0, b0, a1, b1 = _window(grey.shape, u, v, half)
    win = grey[b0:b1, a0:a1]
    lo, hi = np.percentile(win, (1, 99))
    if hi - lo < _MIN_CONTRAST:
        return None
    eig = cv2.cornerEigenValsAndVecs(win, 5, 3)
    l1, l2 = eig[..., 0], eig[..., 1]
    vv, uu = np.mgrid[b0:b1, a0:a1]
    near = np.hypot(uu - u, vv - v) <= radius
    score = np.where(near, np.minimum(l1, l2), -1.0)
    j = np.unravel_index(int(np.argmax(score)), score.shape)
    if score[j] <= _CORNER_SHARE * max(l1[j], l2[j]):
        return None
    start = np.array([[[uu[j], vv[j]]]], np.float32)
    crit = (cv2.TERM_CRITERIA_EPS | cv2.TERM_CRITERIA_COUNT, 100, 1e-4)
    out = cv2.cornerSubPix(grey, start, (_CORNER_WIN, _CORNER_WIN), (-1, -1), crit)
    rough = np.asarray(out[0, 0], float)
    refined = _edge_intersection(grey, rough)
    cu, cv = (float(c) for c in (rough if refined is None else refined))
    return (cu, cv) if math.hypot(cu - u, cv - v) <= radius else None


def _sample(grey: np.ndarray, pu: np.ndarray, pv: np.ndarray) -> np.ndarray:
    """``grey`` at the sub-pixel points (pu, pv) (bilinear)."""
    return cv2.remap(grey, pu.astype(np.float32), pv.astype(np.float32), cv2.INTER_LINEAR,
                     borderMode=cv2.BORDER_REPLICATE)


def _edge_intersection(grey: np.ndarray, c: np.ndarray) -> np.ndarray | None:
    """The corner near ``c`` as the intersection of its two edges (an L: two edges leave it; an X: two lines
    cross at it), each fitted to sub-pixel edge points over :data:`_EDGE_REACH` px.
    None when the edges are not two clear lines."""
    ang = np.linspace(0.0, 2 * math.pi, 128, endpoint=False)
    ring = _sample(grey, c[0] + 6.0 * np.cos(ang)[None, :], c[1] + 6.0 * np.sin(ang)[None, :])[0]
    mid = 0.5 * (np.percentile(ring, 10) + np.percentile(ring, 90))
    sgn = ring > mid
    flips = np.flatnonzero(sgn != np.roll(sgn, -1))
    if flips.size not in (2, 4):
        return None
    theta = [ang[i] + (ang[1] - ang[0]) * (mid - ring[i]) / (ring[(i + 1) % 128] - ring[i]) for i in flips]
    found = [_edge_line(grey, c, t) for t in theta]
    rays = [r for r in found if r is not None]
    if len(rays) < len(found):
        return None
    lines = [rays[0], rays[1]] if len(rays) == 2 else [np.vstack([rays[0], rays[2]]), np.vstack([rays[1], rays[3]])]
    fits = [_tangent(pts) for pts in lines]
    (n1, d1), (n2, d2) = fits
    m = np.array([n1, n2])
    if abs(np.linalg.det(m)) < 0.2:  # the edges are nearly parallel: no corner
        return None
    return np.linalg.solve(m, [d1, d2])


def _tangent(pts: np.ndarray) -> tuple[np.ndarray, float]:
    """The straight line through ``pts`` (total least squares) as n · p = d, n a unit normal."""
    centre = pts.mean(axis=0)
    normal = np.linalg.eigh(np.cov((pts - centre).T))[1][:, 0]
    return normal, float(normal @ centre)


def _edge_line(grey: np.ndarray, c: np.ndarray, theta: float) -> np.ndarray | None:
    """Sub-pixel points of the straight edge leaving ``c`` about the direction ``theta``: found over the first
    :data:`_EDGE_START` px, then again on lines square to the line they fit, out to :data:`_EDGE_REACH` px
    (the edge stays centred on the lines across it however rough ``theta`` was)."""
    near = _edge_points(grey, c, theta, _EDGE_START)
    if near is None:
        return None
    m = near.mean(axis=0)
    t = np.linalg.eigh(np.cov((near - m).T))[1][:, 1]
    t = t if t @ [math.cos(theta), math.sin(theta)] > 0 else -t
    return _edge_points(grey, m + ((c - m) @ t) * t, math.atan2(t[1], t[0]), _EDGE_REACH)


def _edge_points(grey: np.ndarray, c: np.ndarray, theta: float, reach: float) -> np.ndarray | None:
    """Sub-pixel points of the edge leaving ``c`` in the direction ``theta``, on lines across it from 3 px out
    to ``reach`` px. On each line the edge is where a sharp step of the same area would be: the line's
    end minus the integral of the profile normalised from 0 (one side's level) to 1 (the other's). This is exact
    for an edge the pixels average over their area (a camera's, a renderer's anti-aliasing), where the half-level
    crossing of the interpolated profile is off by up to a tenth of a pixel, depending on the edge's phase."""
    t = np.array([math.cos(theta), math.sin(theta)])
    n = np.array([-t[1], t[0]])
    d = np.arange(_EDGE_FROM, reach + 1.0)
    s = np.arange(-4.0, 4.01, 0.25)
    pu = c[0] + d[:, None] * t[0] + s[None, :] * n[0]
    pv = c[1] + d[:, None] * t[1] + s[None, :] * n[1]
    prof = _sample(grey, pu, pv)
    lo, hi = prof[:, :4].mean(axis=1), prof[:, -4:].mean(axis=1)
    contrast = hi - lo
    typical = float(np.median(contrast[:4]))
    good = (np.sign(contrast) == np.sign(typical)) & (np.abs(contrast) >= 0.5 * abs(typical))
    stop = np.flatnonzero(~good)
    last = int(stop[0]) if stop.size else d.size  # the edge ends (another corner, the edge of the mark)
    if last < 4:
        return None
    mid = np.abs(s) <= _EDGE_SPAN
    share = (prof[:last, mid] - lo[:last, None]) / contrast[:last, None]
    ds = s[1] - s[0]
    at = _EDGE_SPAN - ds * (share.sum(axis=1) - 0.5 * (share[:, 0] + share[:, -1]))  # trapezoidal integral
    keep = np.abs(at) < 3.0
    return c + d[:last, None][keep] * t + at[keep, None] * n if keep.sum() >= 4 else None


def _snap_point(image: np.ndarray, u: float, v: float, radius: float = _SNAP_RADIUS, *,
               label: str = "point 1") -> _Snap:
    """Snap the typed pixel (u, v) to the sub-pixel centre of the calibration mark within ``radius`` of it.

    Parameters
    ----------
    image : ndarray
        The frame (BGR or grey, uint8), e.g. a video's first frame (``cdpr.video.VideoReader(path).first_frame``).
    u, v : float
        The clicked or typed point (px; u right, v down).
    radius : float
        How far from (u, v) a mark is searched (px), > 0.
    label : str
        The point's name in messages ("point 3").

    Returns
    -------
    _Snap
        The mark's centre (a disc's or a corner's), or the typed point with a message when no mark is near.

    Raises
    ------
    ValueError
        If (u, v) is not finite or lies outside the picture, or ``image`` is not a picture.
    """
    grey = _grey(image)
    radius = positive("radius", radius, "px")
    uv = real_array(label, [u, v]).reshape(2)
    u, v = float(uv[0]), float(uv[1])
    h, w = grey.shape
    if not (0 <= u <= w - 1 and 0 <= v <= h - 1):
        raise ValueError(f"{label} ({u:g}, {v:g}) px is outside the {w} × {h} px picture (u in [0, {w - 1}], "
                         f"v in [0, {h - 1}]); click or type a point inside the first frame")
    typed = (u, v)
    blob = _disc_blob(grey, u, v, radius)
    disc = None if blob is None else _disc_centre(grey, *blob)
    if disc is not None and math.dist(disc[0], typed) <= radius:
        return _Snap(typed, disc[0], "disc", "", disc[1])
    corner = _corner(grey, u, v, radius)
    if corner is not None:
        return _Snap(typed, corner, "corner", "")
    return _Snap(typed, typed, "none", f"no mark found within {radius:g} px of {label}; using your click")


def _snap_points(image: np.ndarray, pixels: ArrayLike, radius: float = _SNAP_RADIUS) -> tuple[_Snap, ...]:
    """Snap each of ``pixels`` to the mark under it, labelled "point 1", "point 2", ... in messages.

    Parameters
    ----------
    image : ndarray
        The frame (BGR or grey, uint8).
    pixels : array_like, shape (n, 2)
        The typed points (u, v) (px).
    radius : float
        How far from each point a mark is searched (px), > 0.

    Returns
    -------
    tuple of _Snap
        One per point, in order.

    Raises
    ------
    ValueError
        If ``pixels`` is not an (n, 2) array of finite numbers, or a point lies outside the picture.
    """
    pts = real_array("pixels", pixels)
    if pts.ndim != 2 or pts.shape[1] != 2:
        raise ValueError(f"pixels must be points (u, v), an array of shape (n, 2), got shape {pts.shape}")
    return tuple(_snap_point(image, float(pu), float(pv), radius, label=f"point {k + 1}")
                 for k, (pu, pv) in enumerate(pts))


def _recentre_discs(snapped: tuple[_Snap, ...], calibration: PlaneCalibration) -> tuple[_Snap, ...]:
    """The discs among ``snapped`` re-centred on the robot's plane: their rims mapped to the plane through
    ``calibration``, a circle fitted there (least squares), its centre mapped back to the image.

    The centre of a disc's image is not the image of its centre: the lens's distortion and the perspective
    stretch one side of it more than the other (half a pixel for a pulley near the corner of a 1080p picture
    with 6 % barrel distortion). On the plane the rim is a circle again, whose centre is the disc's. A first
    calibration from the snapped points (off by that half pixel) is close enough for this correction; calibrate
    again with the new positions. Corners and unsnapped points are returned as they are.

    Parameters
    ----------
    snapped : tuple of _Snap
        From :func:`cdpr.video.calibrate_on_frame`.
    calibration : PlaneCalibration
        The camera calibrated from their positions (with the lens, if any).

    Returns
    -------
    tuple of _Snap
        The same points, each disc's ``position`` moved to its re-centred pixel.
    """
    out = []
    for p in snapped:
        if p.kind != "disc" or p.rim is None:
            out.append(p)
            continue
        x, y = calibration.to_frame(p.rim[:, 0], p.rim[:, 1])
        a = np.c_[x, y, np.ones_like(x)]
        d, e, _ = np.linalg.lstsq(a, x * x + y * y, rcond=None)[0]  # x² + y² = d x + e y + f
        u, v = calibration.to_pixels(0.5 * d, 0.5 * e)
        out.append(p._replace(position=(float(u), float(v))))
    return tuple(out)
