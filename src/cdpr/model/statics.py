"""Static cable tensions and the feasible workspace (paper §2.2, eq. 3–6).

Tensions are per side, as in eq. 6: ``t_left`` is the sum over cables 1 and
2, ``t_right`` over cables 3 and 4 (N). g = 9.81 m/s² unless told otherwise.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import TypeVar, cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import integer, non_negative, positive, real, real_array
from .robot import Robot

__all__ = ["GRAVITY", "cable_tensions", "drum_load_torques", "load_torques_at_lengths", "is_feasible",
           "WorkspaceResult", "feasible_workspace"]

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
    the cable legs of :meth:`cdpr.Robot.cable_geometry`::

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
    return _wrench_tensions(robot, x, y, 0.0, real_array("mass", mass, lo=0.0, unit="kg") * positive("g", g, "m/s²"))


def _wrench_tensions(robot: Robot, x: ArrayLike, y: ArrayLike, fx: ArrayLike,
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
    >>> from cdpr.model.statics import _wrench_tensions
    >>> [float(v) for v in _wrench_tensions(robot, 0.7, 0.1, 6.0, 0.0)]
    [-5.0, 5.0]
    """
    a, b, d = robot.cable_geometry(x, y)
    d2 = d * d
    with np.errstate(divide="ignore", invalid="ignore"):
        return _side_tensions(robot.span, a, b, d, np.sqrt(a * a + d2), np.sqrt(b * b + d2),
                              np.asarray(fx, dtype=float), np.asarray(fy, dtype=float))


def _side_tensions(s: float, a: _Real, b: _Real, d: _Real, l_left: _Real, l_right: _Real, fx: _Real | float,
                   fy: _Real | float) -> tuple[_Real, _Real]:
    """The closed form of :func:`_wrench_tensions` from the cable legs and lengths (floats or arrays)."""
    fyd = fy / d
    return l_left * (b * fyd - fx) / s, l_right * (a * fyd + fx) / s


def drum_load_torques(robot: Robot, x: ArrayLike, y: ArrayLike, mass: ArrayLike, ax: ArrayLike = 0.0,
                      ay: ArrayLike = 0.0, g: float = GRAVITY) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Torque each side's cables apply to their drum with the effector at (x, y) (N·m): ``T r``.

    The one load model of the package: chapter 3.1's dynamic sizing
    (:func:`cdpr.size_actuators` along the move) and chapter 4's moves (:func:`cdpr.simulate_move`)
    both take the drums' load from here. The tensions are those of
    the wrench balance (eq. 4, as :func:`cdpr.cable_tensions`) for the force ``m (a + g ŷ)`` — the statics of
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
    t_left, t_right = _wrench_tensions(robot, x, y, m * real_array("ax", ax, unit="m/s²"),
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
    (``m (a + g ŷ)``) and the tensions those of the wrench balance (eq. 4).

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
class WorkspaceResult:
    """A map over a grid of effector centres: where the tensions are feasible (:func:`cdpr.feasible_workspace`), and
    how far the cables' stretch moves the effector (:func:`cdpr.model.stretch_map`, also at given centres).

    Attributes
    ----------
    x, y : ndarray, shape (ny, nx)
        Grid of effector centres (m), ``numpy.meshgrid`` order (read-only
        broadcast views); for :func:`cdpr.model.stretch_map` at given centres, those (their shape).
    mask : ndarray of bool, shape (ny, nx)
        True where ``t_min < t_left, t_right <= t_max``.
    t_left, t_right : ndarray, shape (ny, nx)
        Per-side tensions (N).
    area : float
        Feasible area (m²): cell area times the number of feasible cells; NaN for a stretch map at given centres.
    t_min, t_max : float
        The limits used (N); ``t_max`` is ``inf`` when not given.
    area_t_min, area_t_max : ndarray, shape (k,), (l,)
        The limits of :attr:`areas` (N): its rows' minimum and its columns' maximum tensions (``inf``: no limit);
        empty unless ``feasible_workspace`` was given ``area_limits``.
    areas : ndarray, shape (k, l)
        Feasible area (m²) under every pair of those limits, ``t_min = area_t_min[i] < T <= t_max =
        area_t_max[j]``; NaN where ``t_max <= t_min``.
    mass : float
        Effector plus payload (kg) the tensions are for.
    dx, dy : ndarray, shape of ``x``
        Displacement of the effector from the commanded centre by the cables' stretch (m; ``dy < 0`` is a sag):
        set by :func:`cdpr.model.stretch_map`, empty otherwise.
    """

    x: np.ndarray
    y: np.ndarray
    mask: np.ndarray
    t_left: np.ndarray
    t_right: np.ndarray
    area: float
    t_min: float
    t_max: float
    area_t_min: np.ndarray = field(default_factory=lambda: np.empty(0))
    area_t_max: np.ndarray = field(default_factory=lambda: np.empty(0))
    areas: np.ndarray = field(default_factory=lambda: np.empty((0, 0)))
    mass: float = math.nan
    dx: np.ndarray = field(default_factory=lambda: np.empty(0))
    dy: np.ndarray = field(default_factory=lambda: np.empty(0))

    @property
    def magnitude(self) -> np.ndarray:
        """``hypot(dx, dy)``: how far the stretch moves the effector (m) (:func:`cdpr.model.stretch_map`)."""
        return np.hypot(self.dx, self.dy)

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

    def limited(self, t_min: float = 0.0, t_max: float | None = None) -> WorkspaceResult:
        """The same grid, tensions and :attr:`areas` with other tension limits (N).

        Parameters
        ----------
        t_min : float
            Minimum tension (N), ≥ 0.
        t_max : float, optional
            Maximum tension (N), > t_min; None for no limit.
        """
        lo, hi = _limits(t_min, t_max)
        mask = _mask(self.t_left, self.t_right, lo, hi)
        return replace(self, mask=mask, area=float(mask.sum()) * self.cell_area, t_min=lo, t_max=hi)


def _areas(t_left: NDArray[np.float64], t_right: NDArray[np.float64], cell_area: float, t_min: NDArray[np.float64],
           t_max: NDArray[np.float64]) -> NDArray[np.float64]:
    """Feasible area (m²) for every pair ``(t_min[i], t_max[j])`` (N, each sorted ascending), shape (k, l).

    Each cell with finite tensions counts where ``t_min[i] < min(T) and max(T) <= t_max[j]``: a cell whose smaller
    tension exceeds the first ``i_c`` minimum limits and whose larger is within every maximum limit from ``j_c`` on
    adds one to the block ``[:i_c, j_c:]``, so a 2-D histogram of ``(i_c, j_c)`` summed from the far row and the
    first column gives every count at once.
    """
    lo, hi = np.minimum(t_left, t_right).ravel(), np.maximum(t_left, t_right).ravel()
    keep = np.isfinite(hi) & (lo > 0)
    rows = np.searchsorted(t_min, lo[keep], side="left")  # t_min[:rows] < lo
    cols = np.searchsorted(t_max, hi[keep], side="left")  # hi <= t_max[cols:]
    counts = np.zeros((t_min.size + 1, t_max.size + 1))
    np.add.at(counts, (rows, cols), 1.0)
    within = np.cumsum(np.cumsum(counts[::-1], axis=0)[::-1], axis=1)[1:, :-1]
    return np.where(t_max[None, :] > t_min[:, None], within * cell_area, np.nan)


def feasible_workspace(
    robot: Robot,
    mass: float,
    t_min: float = 0.0,
    t_max: float | None = None,
    n: int | tuple[int, int] = 201,
    g: float = GRAVITY,
    area_limits: tuple[ArrayLike, ArrayLike] | None = None,
) -> WorkspaceResult:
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
    area_limits : (array_like, array_like), optional
        Minimum and maximum tensions (N), each ascending (``inf`` in the second: no limit): the result's
        :attr:`~WorkspaceResult.areas` then holds the feasible area under every pair of them, computed here once.

    Returns
    -------
    WorkspaceResult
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
    ws = WorkspaceResult(x, y, mask, tl, tr, float(mask.sum()) * dx * dy, lo, hi, mass=float(mass))
    if area_limits is None:
        return ws
    mins = np.atleast_1d(real_array("area_limits[0] (minimum tensions)", area_limits[0], lo=0.0, unit="N"))
    maxs = np.atleast_1d(np.asarray(area_limits[1], dtype=float))
    real_array("area_limits[1] (maximum tensions)", maxs[~np.isposinf(maxs)], lo=0.0, lo_open=True, unit="N")
    for name, limits in (("area_limits[0]", mins), ("area_limits[1]", maxs)):
        if limits.ndim != 1 or np.any(np.diff(limits) < 0):
            raise ValueError(f"{name} must be a 1-D ascending array of tensions (N), got {limits!r}")
    return replace(ws, area_t_min=mins, area_t_max=maxs, areas=_areas(tl, tr, dx * dy, mins, maxs))
