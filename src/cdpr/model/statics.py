"""Static cable tensions and the feasible workspace (paper §2.2, eq. 3–6).

Tensions are per side, as in eq. 6: ``t_left`` is the sum over cables 1 and
2, ``t_right`` over cables 3 and 4 (N). g = 9.81 m/s² unless told otherwise.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TypeVar, cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import integer, non_negative, positive, real, real_array
from .kinematics import cable_geometry
from .robot import Robot

__all__ = [
    "GRAVITY",
    "cable_tensions",
    "wrench_tensions",
    "drum_load_torques",
    "is_feasible",
    "Workspace",
    "feasible_workspace",
    "load_torques_at_lengths",
]

#: Standard gravity (m/s²).
GRAVITY = 9.81

_Real = TypeVar("_Real", float, NDArray[np.float64])

def _limits(t_min: float, t_max: float | None) -> tuple[float, float]:
    """Validated ``(t_min, t_max)`` in N, ``t_max = inf`` when None."""
    lo = non_negative("t_min", t_min, "N")
    return lo, math.inf if t_max is None else real("t_max", t_max, lo=lo, lo_open=True, unit="N")


def cable_tensions(robot: Robot, x: ArrayLike, y: ArrayLike, mass: ArrayLike,
                   g: float = GRAVITY) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Per-side cable tensions holding the effector still at (x, y) (eq. 4–6).

    Solves ``A T = [0, m g]`` (eq. 5–6) with A's columns the unit vectors
    from the effector's corners to the pulleys. In closed form, with a, b, d
    the cable legs of :func:`cdpr.model.kinematics.cable_geometry`::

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
        Tensions (N). ``±inf`` where d = 0 (cables horizontal), NaN where a
        cable has zero length.

    Examples
    --------
    Centred at (0.7, 0.1), each side pulls along a 3-4-5 triangle (vertical share d / L = 0.8), so the two
    sides carry 1 kg · 10 m/s² as 2 · 0.8 · T = 10 N, T = 6.25 N:

    >>> import cdpr
    >>> robot = cdpr.Robot(1.4, 1.0, 0.2, 0.2, 0.05)  # W, H, w, h, r (m)
    >>> [float(v) for v in cdpr.cable_tensions(robot, 0.7, 0.1, 1.0, g=10.0)]
    [6.25, 6.25]
    """
    return wrench_tensions(robot, x, y, 0.0, real_array("mass", mass, lo=0.0, unit="kg") * positive("g", g, "m/s²"))


def wrench_tensions(robot: Robot, x: ArrayLike, y: ArrayLike, fx: ArrayLike,
                    fy: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Per-side tensions whose pull on the effector at (x, y) is the force (fx, fy).

    Solves ``t_left u_left + t_right u_right = (fx, fy)`` with u the unit
    vectors from the effector's corners to the pulleys; in closed form::

        t_left  = L1 (b fy / d - fx) / (W - w)
        t_right = L3 (a fy / d + fx) / (W - w)

    Statics (:func:`cable_tensions`) is ``(fx, fy) = (0, m g)``; an effector
    accelerating at ``acc`` needs ``m (acc + g ŷ)``.

    Parameters
    ----------
    robot : Robot
    x, y : array_like
        Effector centre (m); broadcast.
    fx, fy : array_like
        Force the cables must exert on the effector (N); broadcast.

    Returns
    -------
    t_left, t_right : ndarray
        Tensions (N). ``±inf`` where d = 0 (cables horizontal), NaN where a
        cable has zero length.

    Examples
    --------
    A 6 N sideways pull at (0.7, 0.1), where u_left = (-0.6, 0.8) and u_right = (0.6, 0.8): -5 u_left + 5 u_right
    = (6, 0), so the left side would have to push (negative tension):

    >>> import cdpr
    >>> robot = cdpr.Robot(1.4, 1.0, 0.2, 0.2, 0.05)  # W, H, w, h, r (m)
    >>> [float(v) for v in cdpr.model.wrench_tensions(robot, 0.7, 0.1, 6.0, 0.0)]
    [-5.0, 5.0]
    """
    a, b, d = cable_geometry(robot, x, y)
    d2 = d * d
    with np.errstate(divide="ignore", invalid="ignore"):
        return _side_tensions(robot.span, a, b, d, np.sqrt(a * a + d2), np.sqrt(b * b + d2),
                              np.asarray(fx, dtype=float), np.asarray(fy, dtype=float))


def _side_tensions(s: float, a: _Real, b: _Real, d: _Real, l_left: _Real, l_right: _Real, fx: _Real | float,
                   fy: _Real | float) -> tuple[_Real, _Real]:
    """The closed form of :func:`wrench_tensions` from the cable legs and lengths (floats or arrays)."""
    fyd = fy / d
    return l_left * (b * fyd - fx) / s, l_right * (a * fyd + fx) / s


def drum_load_torques(robot: Robot, x: ArrayLike, y: ArrayLike, mass: ArrayLike, ax: ArrayLike = 0.0,
                      ay: ArrayLike = 0.0, g: float = GRAVITY) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Torque each side's cables apply to their drum with the effector at (x, y) (N·m): ``T r``.

    The one load model of the package: chapter 3.1's dynamic sizing
    (:func:`cdpr.size_actuators` along the move) and chapter 4's moves (:func:`cdpr.simulate_move`)
    both take the drums' load from here. The tensions are those of
    :func:`wrench_tensions` for the force ``m (a + g ŷ)`` — the statics of
    eq. 4–6 when the acceleration ``(ax, ay)`` is zero, plus the effector's
    inertia ``m a`` otherwise — and each acts on its drum at the pulley
    radius ``r``. A positive torque pulls cable off the drum (the direction
    in which the drum angle of eq. 2 grows); the motor must supply it,
    winding, to hold the effector.

    Parameters
    ----------
    robot : Robot
    x, y : array_like
        Effector centre (m); broadcast.
    mass : array_like
        Effector plus payload (kg), ≥ 0.
    ax, ay : array_like
        Effector acceleration (m/s²); broadcast. Zero: statics.
    g : float
        Gravity (m/s²).

    Returns
    -------
    tau_left, tau_right : ndarray
        Load torques at the left and right drums (N·m).

    Examples
    --------
    The 6.25 N per side of :func:`cable_tensions`'s example at the 0.05 m drum radius: 0.3125 N·m:

    >>> import cdpr
    >>> robot = cdpr.Robot(1.4, 1.0, 0.2, 0.2, 0.05)  # W, H, w, h, r (m)
    >>> from cdpr.model import drum_load_torques
    >>> [float(v) for v in drum_load_torques(robot, 0.7, 0.1, 1.0, g=10.0)]
    [0.3125, 0.3125]
    """
    m, g = real_array("mass", mass, lo=0.0, unit="kg"), positive("g", g, "m/s²")
    t_left, t_right = wrench_tensions(robot, x, y, m * real_array("ax", ax, unit="m/s²"),
                                      m * (real_array("ay", ay, unit="m/s²") + g))
    r = robot.pulley_radius
    return t_left * r, t_right * r


def load_torques_at_lengths(robot: Robot, l_left: float, l_right: float, fx: float,
                            fy: float) -> tuple[float, float]:
    """:func:`drum_load_torques` for one pose given by its cable lengths, on plain floats (N·m).

    For a simulation's inner loop (a few µs per call): the pose is the
    triangle of :func:`cdpr.forward_kinematics` (legs ``a = (l_left² -
    l_right² + s²)/(2 s)``, ``d = √(l_left² - a²)``, ``b = s - a``), the
    force ``(fx, fy)`` (N) is what the cables exert on the effector
    (``m (a + g ŷ)``) and the tensions those of :func:`wrench_tensions`.

    Parameters
    ----------
    robot : Robot
        The robot.
    l_left, l_right : float
        Cable lengths of the left and right sides (m).
    fx, fy : float
        Force the cables exert on the effector (N).

    Returns
    -------
    tuple of float
        Load torques on the left and right drums (N·m).

    Raises
    ------
    ValueError
        If the lengths close no pose below the pulleys.
    """
    # A simulation's inner loop calls this with floats: one finiteness test of their sum passes them all (an
    # overflow to inf only sends finite floats through the full checks).
    floats = all(isinstance(v, float) for v in (l_left, l_right, fx, fy))
    if not (floats and math.isfinite(l_left + l_right + fx + fy)):
        l_left, l_right = real("l_left", l_left, unit="m"), real("l_right", l_right, unit="m")
        fx, fy = real("fx", fx, unit="N"), real("fy", fy, unit="N")
    s = robot.span
    a = (l_left - l_right) * (l_left + l_right) / (2.0 * s) + 0.5 * s
    d2 = (l_left - a) * (l_left + a)
    if not (l_left > 0 and l_right > 0 and d2 > 0):
        raise ValueError(f"cable lengths l_left={l_left!r} m, l_right={l_right!r} m close no pose below the "
                         f"pulleys (|l_left - l_right| < W - w = {s} m < l_left + l_right needed)")
    t_left, t_right = _side_tensions(s, a, s - a, math.sqrt(d2), l_left, l_right, fx, fy)
    r = robot.pulley_radius
    return t_left * r, t_right * r


def _mask(t_left: NDArray[np.float64], t_right: NDArray[np.float64], t_min: float,
          t_max: float) -> NDArray[np.bool_]:
    lo = np.minimum(t_left, t_right)
    hi = np.maximum(t_left, t_right)
    upper = hi <= t_max if math.isfinite(t_max) else hi < math.inf
    return (lo > t_min) & upper


def is_feasible(robot: Robot, x: ArrayLike, y: ArrayLike, mass: ArrayLike, t_min: float = 0.0,
                t_max: float | None = None, g: float = GRAVITY) -> NDArray[np.bool_]:
    """Whether the effector can hang still at (x, y): ``t_min < T ≤ t_max`` on both sides (eq. 3).

    Parameters
    ----------
    robot : Robot
    x, y : array_like
        Effector centre (m); broadcast.
    mass : array_like
        Effector plus payload (kg), ≥ 0.
    t_min : float
        Minimum tension per side (N), ≥ 0; eq. 3 is ``t_min = 0``.
    t_max : float, optional
        Maximum tension per side (N), > t_min; no limit when None
        (infinite tensions, on the pulley line, are never feasible).
    g : float
        Gravity (m/s²).

    Returns
    -------
    ndarray of bool

    Examples
    --------
    Centred at (0.7, 0.1), 1 kg hangs on 6.25 N per side (see :func:`cable_tensions`):

    >>> import cdpr
    >>> robot = cdpr.Robot(1.4, 1.0, 0.2, 0.2, 0.05)  # W, H, w, h, r (m)
    >>> from cdpr.model import is_feasible
    >>> bool(is_feasible(robot, 0.7, 0.1, 1.0, t_min=5.0, t_max=10.0, g=10.0))
    True
    >>> bool(is_feasible(robot, 0.7, 0.1, 1.0, t_min=5.0, t_max=6.0, g=10.0))
    False
    """
    lo, hi = _limits(t_min, t_max)
    return _mask(*cable_tensions(robot, x, y, mass, g), lo, hi)


@dataclass(frozen=True)
class Workspace:
    """A feasible-workspace map over a grid of effector centres.

    Attributes
    ----------
    x, y : ndarray, shape (ny, nx)
        Grid of effector centres (m), ``numpy.meshgrid`` order (read-only
        broadcast views).
    mask : ndarray of bool, shape (ny, nx)
        True where ``t_min < t_left, t_right <= t_max``.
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

    @property
    def cell_area(self) -> float:
        """Area of one grid cell (m²)."""
        return float((self.x[0, 1] - self.x[0, 0]) * (self.y[1, 0] - self.y[0, 0]))

    @property
    def extent(self) -> tuple[float, float, float, float]:
        """``(x_left, x_right, y_bottom, y_top)`` of the cells (m), for ``imshow``."""
        dx = 0.5 * (self.x[0, 1] - self.x[0, 0])
        dy = 0.5 * (self.y[1, 0] - self.y[0, 0])
        return (float(self.x[0, 0] - dx), float(self.x[0, -1] + dx),
                float(self.y[0, 0] - dy), float(self.y[-1, 0] + dy))

    @property
    def lowest_peak(self) -> tuple[float, tuple[float, float]]:
        """Smallest over the grid of the larger per-side tension ``max(t_left, t_right)`` (N), and the effector
        centre ``(x, y)`` where it occurs (m): the least the busier motor can be asked to hold."""
        peaks = np.maximum(self.t_left, self.t_right)
        i = np.unravel_index(int(np.argmin(peaks)), peaks.shape)
        return float(peaks[i]), (float(self.x[i]), float(self.y[i]))

    def limited(self, t_min: float = 0.0, t_max: float | None = None) -> Workspace:
        """The same grid and tensions with other tension limits (N).

        Parameters
        ----------
        t_min : float
            Minimum tension (N), ≥ 0.
        t_max : float, optional
            Maximum tension (N), > t_min; None for no limit.
        """
        lo, hi = _limits(t_min, t_max)
        mask = _mask(self.t_left, self.t_right, lo, hi)
        return Workspace(self.x, self.y, mask, self.t_left, self.t_right,
                         float(mask.sum()) * self.cell_area, lo, hi)

    def areas(self, t_min: ArrayLike, t_max: ArrayLike | None = None) -> NDArray[np.float64]:
        """Feasible area (m²) for every pair of limits, broadcast over arrays.

        Parameters
        ----------
        t_min : array_like
            Minimum tensions (N), ≥ 0.
        t_max : array_like, optional
            Maximum tensions (N), > t_min; ``inf`` or None for no limit.

        Returns
        -------
        ndarray
            Shape of ``t_min`` and ``t_max`` broadcast together.
        """
        t_min = real_array("t_min", t_min, lo=0.0, unit="N")
        t_max = np.asarray(np.inf if t_max is None else t_max, dtype=float)
        if not np.all(t_max > t_min):
            raise ValueError("t_max must be > t_min (N) for every pair of limits")
        lo = np.minimum(self.t_left, self.t_right).ravel()
        hi = np.maximum(self.t_left, self.t_right).ravel()
        keep = np.isfinite(hi) & (lo > 0)
        lo, hi = lo[keep], hi[keep]
        # Count points with lo > t_min and hi <= t_max: sort by lo, then for
        # each distinct t_min count the his of the points above it.
        order = np.argsort(lo)
        lo, hi = lo[order], hi[order]
        t_min_b, t_max_b = np.broadcast_arrays(t_min, t_max)
        out = np.empty(t_min_b.shape)
        for tm in np.unique(t_min_b):
            start = np.searchsorted(lo, tm, side="right")
            his = np.sort(hi[start:])
            sel = t_min_b == tm
            out[sel] = np.searchsorted(his, t_max_b[sel], side="right")
        return out * self.cell_area


def feasible_workspace(
    robot: Robot,
    mass: float,
    t_min: float = 0.0,
    t_max: float | None = None,
    n: int | tuple[int, int] = 201,
    g: float = GRAVITY,
) -> Workspace:
    """The effector centres where both tensions lie in ``(t_min, t_max]`` (eq. 3).

    The grid covers every centre that keeps the effector inside the frame,
    ``[w/2, W - w/2] × [h/2, H - h/2]`` (:attr:`cdpr.Robot.centre_bounds`,
    which contains :meth:`cdpr.Robot.desired_workspace`), split into ``n`` cells per axis (or
    ``(nx, ny)``) and sampled at the cells' centres, so the area (feasible
    cells × cell area) is a midpoint rule: exact, (W - w)(H - h), for the
    ideal workspace, and no grid point falls on the pulley line where the
    tensions are infinite.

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
        Grid cells per axis, ≥ 2.
    g : float
        Gravity (m/s²).

    Returns
    -------
    Workspace
    """
    real_array("mass", mass, lo=0.0, unit="kg")
    lo, hi = _limits(t_min, t_max)
    nx, ny = (integer("n", k, lo=2) for k in cast("tuple[int, int]", (n, n) if np.ndim(n) == 0 else n))
    x_lo, x_hi, y_lo, y_hi = robot.centre_bounds
    dx, dy = (x_hi - x_lo) / nx, (y_hi - y_lo) / ny
    xs = x_lo + dx * (np.arange(nx) + 0.5)
    ys = y_lo + dy * (np.arange(ny) + 0.5)
    tl, tr = cable_tensions(robot, xs[np.newaxis, :], ys[:, np.newaxis], mass, g)
    mask = _mask(tl, tr, lo, hi)
    x, y = np.meshgrid(xs, ys, copy=False)
    return Workspace(x, y, mask, tl, tr, float(mask.sum()) * dx * dy, lo, hi)
