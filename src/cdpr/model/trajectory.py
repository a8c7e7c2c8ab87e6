"""Fifth-order (quintic) point-to-point trajectories (paper §3.3.5, Fig. 16)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import integer, one_of, positive, real

__all__ = ["TIME_LAWS", "quintic", "QuinticResult", "quintic_profile", "straight_path"]

#: The time laws of a straight move: constant speed (the paper's "20 cm/s") or fifth order (§3.3.5).
TIME_LAWS = ("constant", "quintic")


def quintic(q0: ArrayLike, qf: ArrayLike, duration: float,
            t: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Rest-to-rest fifth-order polynomial from ``q0`` to ``qf``.

    ``q(t) = q0 + Δq (10 s³ - 15 s⁴ + 6 s⁵)`` with ``s = t / T`` clipped to
    [0, 1]: zero velocity and acceleration at both ends, held at ``qf``
    after ``T`` and at ``q0`` before 0.

    Parameters
    ----------
    q0, qf : array_like
        Start and end (any unit: m, rad ...); broadcast against ``t``.
    duration : float
        T (s), > 0.
    t : array_like
        Times (s).

    Returns
    -------
    pos, vel, acc : ndarray
        Position (unit of q), velocity (unit/s), acceleration (unit/s²).

    Examples
    --------
    Half-way through (s = 1/2) the polynomial is at 10/8 - 15/16 + 6/32 = 1/2 of the move, at its peak
    speed 15/8 · Δq / T and with zero acceleration:

    >>> import cdpr
    >>> [float(v) for v in cdpr.quintic(0.0, 1.0, 2.0, 1.0)]
    [0.5, 0.9375, 0.0]
    """
    duration = positive("duration", duration, "s")
    t = np.asarray(t, dtype=float)
    dq = np.asarray(qf, dtype=float) - np.asarray(q0, dtype=float)
    s = np.clip(t / duration, 0.0, 1.0)
    inside = (t > 0) & (t < duration)
    pos = q0 + dq * s**3 * (10 - 15 * s + 6 * s**2)
    vel = np.where(inside, dq / duration * 30 * s**2 * (1 - s) ** 2, 0.0)
    acc = np.where(inside, dq / duration**2 * 60 * s * (1 - s) * (1 - 2 * s), 0.0)
    return pos, vel, acc


@dataclass(frozen=True)
class QuinticResult:
    """A rest-to-rest quintic sampled over its move, with its peaks (:func:`quintic_profile`).

    Attributes
    ----------
    t : ndarray
        Times (s).
    position, velocity, acceleration : ndarray
        q (unit of the move), q̇ (unit/s), q̈ (unit/s²) at ``t``.
    peak_velocity, peak_acceleration : float
        Peak |q̇| (unit/s) and |q̈| (unit/s²) over the move, from the polynomial's own extrema (velocity at
        s = 1/2, acceleration at s = 1/2 ± √3/6), not from the samples.
    """

    t: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    peak_velocity: float
    peak_acceleration: float


def quintic_profile(dq: float, duration: float, n: int = 201) -> QuinticResult:
    """:func:`quintic` from 0 to ``dq`` sampled at ``n`` evenly spaced times over ``[0, duration]``, with its peaks.

    Parameters
    ----------
    dq : float
        The move (any unit: m, rad ...).
    duration : float
        T (s), > 0.
    n : int
        Number of samples, ≥ 2.

    Examples
    --------
    For Δq = 1 over T = 2 s the peaks are 15/8 · 1/2 = 0.9375 unit/s and 10√3/3 · 1/4 = 1.4434 unit/s²:

    >>> import cdpr
    >>> profile = cdpr.quintic_profile(1.0, 2.0)
    >>> round(profile.peak_velocity, 4), round(profile.peak_acceleration, 4)
    (0.9375, 1.4434)
    """
    dq, duration, n = real("dq", dq), positive("duration", duration, "s"), integer("n", n, lo=2)
    t = np.linspace(0.0, duration, n)
    _, v, _ = quintic(0.0, dq, duration, 0.5 * duration)
    _, _, a = quintic(0.0, dq, duration, (0.5 - math.sqrt(3) / 6) * duration)
    return QuinticResult(t, *quintic(0.0, dq, duration, t), float(abs(v)), float(abs(a)))


def _path_parameter(duration: float, t: ArrayLike,
                   time_law: str = "quintic") -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Fraction ``s`` of a straight move done at ``t``, with its rates, under a time law.

    Parameters
    ----------
    duration : float
        Move time T (s), > 0.
    t : array_like
        Times (s); outside [0, T] the move rests at an end.
    time_law : {"constant", "quintic"}
        ``"constant"``: ``s = t/T``; ``"quintic"``: :func:`quintic` from 0 to 1.

    Returns
    -------
    s, ds, dds : ndarray
        ``s`` (1), ``ds/dt`` (1/s) and ``d²s/dt²`` (1/s²).
    """
    one_of("time_law", time_law, TIME_LAWS)
    if time_law == "quintic":
        return quintic(0.0, 1.0, duration, t)
    duration = positive("duration", duration, "s")
    t = np.asarray(t, dtype=float)
    s = np.clip(t / duration, 0.0, 1.0)
    ds = np.where((t >= 0) & (t <= duration), 1.0 / duration, 0.0)
    return s, ds, np.zeros_like(s)


def straight_path(start: ArrayLike, end: ArrayLike, duration: float, t: ArrayLike, time_law: str = "constant",
                  ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Position, velocity and acceleration along a straight move from ``start`` to ``end`` (the package's one
    straight-move sampler: :func:`cdpr.table1_move`, the sizing and its move profile use it).

    ``p(t) = start + (end - start) s(t)`` with ``s`` the fraction of the move done under ``time_law``.

    Parameters
    ----------
    start, end : array_like, shape (2,)
        Start and end points (m).
    duration : float
        Move time T (s), > 0.
    t : array_like
        Times (s); outside [0, T] the move rests at an end.
    time_law : {"constant", "quintic"}
        ``"constant"``: ``s = t/T``; ``"quintic"``: :func:`quintic` from 0 to 1.

    Returns
    -------
    pos, vel, acc : ndarray, shape (2, *t.shape)
        Position (m), velocity (m/s) and acceleration (m/s²); row 0 is x, row 1 is y.

    Examples
    --------
    Half-way through a 2 s fifth-order move from (0, 0) to (0.4, -0.2), at 15/8 of the mean speed:

    >>> import cdpr
    >>> pos, vel, acc = cdpr.model.straight_path((0.0, 0.0), (0.4, -0.2), 2.0, 1.0,
    ...                                    "quintic")
    >>> [float(v) for v in pos], [float(v) for v in vel], [float(v) for v in acc]
    ([0.2, -0.1], [0.375, -0.1875], [0.0, 0.0])
    """
    p0, p1 = (np.asarray(p, dtype=float) for p in (start, end))
    if p0.shape != (2,) or p1.shape != (2,):
        raise ValueError(f"start and end must be points (x, y) in m, got {start!r} and {end!r}")
    s, ds, dds = _path_parameter(duration, t, time_law)
    shape = (2,) + (1,) * np.ndim(s)
    dp = (p1 - p0).reshape(shape)
    return p0.reshape(shape) + dp * s, dp * ds, dp * dds
