"""Static cable tensions and the feasible workspace (paper §2.2, eq. 3–6).

Tensions are per side, as in eq. 6: ``t_left`` is the sum over cables 1 and
2, ``t_right`` over cables 3 and 4 (N). g = 9.81 m/s² unless told otherwise.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .kinematics import Robot, cable_geometry

__all__ = ["G", "cable_tensions", "Workspace", "feasible_workspace"]

#: Standard gravity (m/s²).
G = 9.81


def cable_tensions(robot: Robot, x, y, mass, g: float = G):
    """Per-side cable tensions holding the effector still at (x, y) (eq. 4–6).

    Solves ``A T = [0, m g]`` with A's columns the unit vectors from the
    effector's corners to the pulleys. In closed form, with a, b, d the
    cable legs of :func:`cdpr.kinematics.cable_geometry`::

        t_left  = m g b L1 / (d (W - w))
        t_right = m g a L3 / (d (W - w))

    so both are positive exactly when a > 0, b > 0 and d > 0 (the effector's
    corners lie between and below the pulleys).

    Parameters
    ----------
    robot : Robot
    x, y : array_like
        Effector centre (m); broadcast.
    mass : array_like
        Effector plus payload (kg), ≥ 0.
    g : float
        Gravity (m/s²).

    Returns
    -------
    t_left, t_right : ndarray
        Tensions (N). ``±inf`` where d = 0 (cables horizontal).
    """
    if np.any(np.asarray(mass) < 0) or not np.all(np.isfinite(mass)):
        raise ValueError(f"mass must be finite and >= 0 (kg), got {mass!r}")
    a, b, d = cable_geometry(robot, x, y)
    l1 = np.hypot(a, d)
    l3 = np.hypot(b, d)
    w = np.asarray(mass, dtype=float) * g / robot.span
    with np.errstate(divide="ignore", invalid="ignore"):
        return w * b * l1 / d, w * a * l3 / d


@dataclass(frozen=True)
class Workspace:
    """A feasible-workspace map over a grid of effector centres.

    Attributes
    ----------
    x, y : ndarray, shape (ny, nx)
        Grid of effector centres (m), ``numpy.meshgrid`` order.
    mask : ndarray of bool, shape (ny, nx)
        True where ``t_min < t_left, t_right`` (and ``<= t_max`` if given).
    t_left, t_right : ndarray, shape (ny, nx)
        Per-side tensions (N).
    area : float
        Feasible area (m²): cell area times the number of feasible cells.
    t_min, t_max : float
        The limits used (N); ``t_max`` is ``inf`` when not given.
    """

    x: np.ndarray
    y: np.ndarray
    mask: np.ndarray
    t_left: np.ndarray
    t_right: np.ndarray
    area: float
    t_min: float
    t_max: float


def feasible_workspace(
    robot: Robot,
    mass: float,
    t_min: float = 0.0,
    t_max: float | None = None,
    n: int | tuple[int, int] = 201,
    g: float = G,
) -> Workspace:
    """The effector centres where both tensions lie in ``(t_min, t_max]`` (eq. 3).

    The grid covers every centre that keeps the effector inside the frame,
    ``[w/2, W - w/2] × [h/2, H - h/2]``, with ``n`` points per axis (or
    ``(nx, ny)``). The area counts each feasible grid point as one cell of
    ``(W - w)/(nx - 1) × (H - h)/(ny - 1)``.

    Parameters
    ----------
    robot : Robot
    mass : float
        Effector plus payload (kg), ≥ 0.
    t_min : float
        Minimum tension per side (N), ≥ 0. Eq. 3 is ``t_min = 0``.
    t_max : float, optional
        Maximum tension per side (N), > t_min; no limit when None.
    n : int or (int, int)
        Grid points per axis, ≥ 2.
    g : float
        Gravity (m/s²).
    """
    if not (math.isfinite(t_min) and t_min >= 0):
        raise ValueError(f"t_min must be a finite number >= 0 (N), got {t_min!r}")
    t_hi = math.inf if t_max is None else t_max
    if not (t_hi > t_min) or math.isnan(t_hi):
        raise ValueError(f"t_max must be > t_min = {t_min} N, got {t_max!r}")
    nx, ny = (n, n) if np.ndim(n) == 0 else n
    if nx < 2 or ny < 2:
        raise ValueError(f"n must be >= 2 grid points per axis, got {n!r}")
    xs = np.linspace(0.5 * robot.effector_width, robot.frame_width - 0.5 * robot.effector_width, nx)
    ys = np.linspace(0.5 * robot.effector_height, robot.frame_height - 0.5 * robot.effector_height, ny)
    x, y = np.meshgrid(xs, ys)
    tl, tr = cable_tensions(robot, x, y, mass, g)
    mask = (tl > t_min) & (tr > t_min) & (tl <= t_hi) & (tr <= t_hi)
    cell = (xs[1] - xs[0]) * (ys[1] - ys[0])
    return Workspace(x, y, mask, tl, tr, float(mask.sum() * cell), float(t_min), float(t_hi))
