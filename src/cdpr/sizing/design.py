"""The design study of the paper's conclusions (§5).

The paper's §5 asks how the dimension factor ``k`` (frame / desired
workspace) and the minimum-tension factor ``f`` should be chosen. With the
sizing of :func:`cdpr.size_actuators`:

- the required torque (largest static tension over the desired workspace
  times the drum radius) depends on ``k`` and scales with the payload, but
  not on ``f``: ``f`` is a constraint, not a load;
- the feasible share of the desired workspace (points where both sides keep
  at least ``f·m·g``) depends on ``k`` and ``f`` but not on the payload,
  since every tension scales with ``m``.

The torque falls monotonically as the frame grows, towards a floor
(:attr:`DesignStudy.torque_floor`), so minimising the torque alone has no interior
optimum: over ``k ∈ [k_f, k_max]`` it is the largest frame allowed
(:attr:`DesignStudy.torque_minimising_dimension_factor` shows it numerically). The
design question that has an answer is the *most compact frame* that keeps
the whole desired workspace feasible and needs no more torque than a given
motor delivers (:func:`optimal_dimension_factor`): ``k* = max(k_f, k_τ)``
with ``k_f`` the feasibility boundary (smallest tension = ``f·m·g``) and
``k_τ`` where the torque meets the limit, each found with
:func:`scipy.optimize.brentq`. The paper never runs this optimisation: k*
is ours, set beside the paper's chosen k = 1.42 for orientation only.

By default the torque limit is the motor's torque–speed line along the
move, in the *along-path* convention (the conventions ``"along-path"`` and ``"corner"``): at every
instant of Table 1's move, run both ways, the torque and speed of that
instant must satisfy ``τ/τ_s ± ω/ω_0 ≤ 1`` (:func:`cdpr.motor_checks`' ``"path"`` and ``"reverse"``),
and the torque boundary is where the worst instant's load reaches 1. The
``"corner"`` convention pairs the workspace's peak torque with the move's
peak speed, ``τ ≤ τ_s (1 - ω(k)/ω_0)``: a conservative bound (the two peaks
do not happen together), which gives a larger k. Either way the motoring
line binds even though Table 1's move is a drop (braking, where the line
allows more): the robot must also lift the payload back, the same move
reversed. The stall torque alone is not usable torque (it is reached only at
standstill). Table 3's other figure, 5 A, is the *stall* current, not a
continuous rating, so it gives no other limit. Every function follows
``inp.reading`` (default the paper's, :data:`cdpr.sizing.SIZING_READINGS`),
including the eq. 8 the speeds go through.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq, minimize_scalar

from .._validate import integer, one_of, positive, real, real_array
from ..model.statics import GRAVITY, cable_tensions
from .actuators import size_actuators
from .dynamics import _path_check
from .inputs import SizingInput
from .torque_speed import MotorSpec

__all__ = ["DesignStudy", "design_study", "DesignOptimum", "optimal_dimension_factor"]

_K_MAX = 5.0  # upper end of the dimension factors searched
# How a motor's line limits the torque (_torque_boundary): the move's own instants, or the corner bound.
_MOTOR_CONVENTIONS = ("along-path", "corner")


def _at(inp: SizingInput, k: float) -> SizingInput:
    """``inp`` with dimension factor ``k`` and no minimum-tension constraint (for torque and tension)."""
    return replace(inp, dimension_factor=real("dimension_factor", k), min_tension_factor=0.0)


def _required_torque(inp: SizingInput, dimension_factor: float) -> float:
    """Static drum torque for the desired workspace of ``inp`` at ``dimension_factor`` (N·m).

    :func:`cdpr.size_actuators`'s torque, which does not depend on the
    minimum-tension factor.

    Parameters
    ----------
    inp : SizingInput
        The desired workspace, effector, payload and move.
    dimension_factor : float
        k, > ``inp.min_dimension_factor``.
    """
    return size_actuators(_at(inp, dimension_factor)).torque


def _torque_floor(inp: SizingInput) -> float:
    """Limit of :func:`_required_torque` as the dimension factor grows without bound (N·m).

    Frame and desired workspace scale together (``W = k·length``,
    ``H = k·height``), so relative to the frame the desired workspace shrinks
    towards the middle of the floor, and every cable tends to the slope of
    the line from a pulley to that point, ``tan θ = H/(W/2) = 2·height/length``.
    Each side then holds ``m g / (2 sin θ)``, not the ``m g / 2`` of vertical
    cables: the floor is ``m g r / (2 sin θ)``.

    Parameters
    ----------
    inp : SizingInput
        The desired workspace, effector, payload and move.
    """
    return _vertical_cable_torque(inp) / math.sin(_floor_cable_angle(inp))


def _floor_cable_angle(inp: SizingInput) -> float:
    """Slope of the cables as the dimension factor grows without bound (rad above the horizontal).

    The desired workspace shrinks towards the middle of the floor relative to the frame, so each cable tends to
    the line from a pulley to that point: ``θ = atan(H / (W/2)) = atan(2·height / length)``
    (:func:`_torque_floor`).

    Parameters
    ----------
    inp : SizingInput
        The desired workspace (its length and height).
    """
    return math.atan2(2.0 * inp.workspace_height, inp.workspace_length)


def _vertical_cable_torque(inp: SizingInput) -> float:
    """Drum torque with vertical cables, ``m g r / 2`` (N·m): each side holds half the weight.

    Parameters
    ----------
    inp : SizingInput
        The payload and the pulley radius.
    """
    return inp.payload * GRAVITY * inp.pulley_radius / 2.0


def _min_side_tension(inp: SizingInput, dimension_factor: float) -> float:
    """Smallest per-side tension over the desired workspace at ``dimension_factor``, in units of ``m g``.

    Parameters
    ----------
    inp : SizingInput
        The desired workspace, effector, payload and move.
    dimension_factor : float
        k, > ``inp.min_dimension_factor``.
    """
    res = size_actuators(_at(inp, dimension_factor))
    return res.min_tension / (inp.payload * GRAVITY)


def _feasible_share(inp: SizingInput, dimension_factor: float, min_tension_factor: ArrayLike,
                   n: int = 41) -> NDArray[np.float64]:
    """Fraction of the desired workspace where both sides keep at least ``f·m·g``.

    Counted on an ``n × n`` grid of the desired workspace (edges included).

    Parameters
    ----------
    inp : SizingInput
        Workspace, effector and radius (payload irrelevant: tensions scale with it).
    dimension_factor : float
        k, > ``inp.min_dimension_factor``.
    min_tension_factor : array_like
        f ≥ 0; broadcasts.
    n : int
        Grid points per side of the desired workspace.

    Returns
    -------
    ndarray
        Shares in [0, 1], shape of ``min_tension_factor``.
    """
    f = real_array("min_tension_factor", min_tension_factor, lo=0.0)
    n = integer("n", n, lo=2)
    sub = _at(inp, dimension_factor)
    robot = sub.robot()
    x_lo, x_hi, y_lo, y_hi = sub.bounds(robot)
    x, y = np.meshgrid(np.linspace(x_lo, x_hi, n), np.linspace(y_lo, y_hi, n))
    t_low = np.minimum(*cable_tensions(robot, x, y, 1.0)).ravel() / GRAVITY  # in units of m g
    return np.mean(t_low[:, None] >= f.ravel()[None, :], axis=0).reshape(f.shape)


def _root(fun: Callable[[float], float], lo: float, hi: float, what: str) -> float:
    f_lo, f_hi = fun(lo), fun(hi)
    if f_lo >= 0:
        return lo
    if f_hi < 0:
        raise ValueError(f"no dimension factor up to {hi} satisfies {what}")
    return float(brentq(fun, lo, hi, xtol=1e-8))


def _feasibility_boundary(inp: SizingInput | None = None, k_max: float = _K_MAX) -> float:
    """Smallest k at which the whole desired workspace keeps ``f·m·g`` on both sides.

    Root of ``min tension(k)/(m g) - f`` (brentq); the geometric minimum
    ``inp.min_dimension_factor`` if the constraint is slack there.

    Parameters
    ----------
    inp : SizingInput, optional
        The desired workspace, effector, payload and move (Table 1 by default).
    k_max : float
        Largest k searched.
    """
    inp = inp or SizingInput()
    lo = inp.min_dimension_factor * (1 + 1e-9)
    k_max = real("k_max", k_max, lo=1.0, lo_open=True)
    return _root(lambda k: _min_side_tension(inp, k) - inp.min_tension_factor, lo, k_max,
                 f"min_tension_factor = {inp.min_tension_factor}")


def _torque_excess(inp: SizingInput, torque_limit: float | None, motor: MotorSpec | None,
                   convention: str) -> tuple[Callable[[float], float], str]:
    """``k ↦ limit(k) - required torque(k)`` (N·m) and a description of the limit.

    ``torque_limit`` given: a fixed limit. Otherwise ``motor``'s (default
    Table 3's) line: along the path, ``τ_s (1 - load)`` at the worst instant
    of the move run both ways; at the corner, the motoring line at the
    sizing's peak drum speed at k minus the peak torque.
    """
    if torque_limit is not None:
        torque_limit = positive("torque_limit", torque_limit, "N·m")
        return (lambda k: torque_limit - _required_torque(inp, k)), f"torque <= {torque_limit} N·m"
    one_of("convention", convention, _MOTOR_CONVENTIONS)
    motor = motor or MotorSpec.from_paper()

    def along_path(k: float) -> float:
        return motor.stall_torque * (1.0 - _path_check(_at(inp, k), motor).load)

    def corner(k: float) -> float:
        res = size_actuators(_at(inp, k))
        return float(motor.available_torque(res.speed)) - res.torque

    fun = along_path if convention == "along-path" else corner
    return fun, f"the {convention} load on {motor.name or 'the motor'}'s line <= 1"


def _torque_boundary(inp: SizingInput | None = None, torque_limit: float | None = None,
                    k_max: float = _K_MAX, motor: MotorSpec | None = None, convention: str = "along-path") -> float:
    """Smallest k whose required torque is within the limit.

    The limit is ``torque_limit`` (N·m) when given, else ``motor``'s (default
    Table 3's) torque–speed line in ``convention`` (module docstring).

    Parameters
    ----------
    inp : SizingInput, optional
        The desired workspace, effector, payload and move (Table 1 by default).
    torque_limit : float, optional
        A fixed torque limit (N·m); default ``motor``'s line in ``convention``.
    k_max : float
        Largest k searched.
    motor : MotorSpec, optional
        Default Table 3's motor (:meth:`cdpr.MotorSpec.from_paper`).
    convention : {"along-path", "corner"}
        How the motor's line limits the torque when ``torque_limit`` is not
        given (module docstring).
    """
    inp = inp or SizingInput()
    excess, what = _torque_excess(inp, torque_limit, motor, convention)
    lo = inp.min_dimension_factor * (1 + 1e-6)
    return _root(excess, lo, real("k_max", k_max, lo=1.0, lo_open=True), what)


@dataclass(frozen=True)
class DesignOptimum:
    """The most compact frame for a desired workspace, payload and motor.

    Attributes
    ----------
    dimension_factor : float
        k* = max(feasibility boundary, torque boundary).
    torque : float
        Required torque there (N·m).
    feasibility_boundary : float
        Smallest k keeping ``f·m·g`` everywhere in the desired workspace.
    torque_boundary : float
        Smallest k needing at most ``torque_limit``.
    torque_limit : float
        The torque allowed at k* (N·m): the fixed limit, or the motor's line at
        the speed of the convention's point there (along the path: the worst
        instant; at the corner: the peak speed).
    binding : str
        ``"torque"`` or ``"min_tension"``: the constraint that sets k*.
    payload : float
        kg.
    convention : str
        ``"fixed"`` (a given torque limit), ``"along-path"`` or ``"corner"`` (module docstring).
    torque_boundary_tension : float
        The smallest per-side tension over the desired workspace at the torque boundary, in units of ``m g``: the
        minimum-tension factor f from which the feasibility boundary overtakes the torque boundary.
    """

    dimension_factor: float
    torque: float
    feasibility_boundary: float
    torque_boundary: float
    torque_limit: float
    binding: str
    payload: float
    convention: str
    torque_boundary_tension: float


def optimal_dimension_factor(inp: SizingInput | None = None, torque_limit: float | None = None,
                             k_max: float = _K_MAX, motor: MotorSpec | None = None,
                             convention: str = "along-path") -> DesignOptimum:
    """The smallest dimension factor with the desired workspace feasible and the torque within the limit.

    Parameters
    ----------
    inp : SizingInput, optional
        Table 1 by default (its payload and minimum-tension factor are used).
    torque_limit : float, optional
        A fixed torque limit (N·m). Default: ``motor``'s line in
        ``convention`` at each k (module docstring), not the stall torque.
    k_max : float
        Largest k searched.
    motor : MotorSpec, optional
        Default Table 3's motor (:meth:`cdpr.MotorSpec.from_paper`).
    convention : {"along-path", "corner"}
        How the motor's line limits the torque when ``torque_limit`` is not
        given (module docstring).

    Raises
    ------
    ValueError
        If no k up to ``k_max`` meets both constraints.
    """
    inp = inp or SizingInput()
    if torque_limit is not None:
        positive("torque_limit", torque_limit, "N·m")
    k_f = _feasibility_boundary(inp, k_max)
    k_t = _torque_boundary(inp, torque_limit, k_max, motor, convention)
    k = max(k_f, k_t)
    res = size_actuators(_at(inp, k))
    motor = motor or MotorSpec.from_paper()
    if torque_limit is not None:
        limit, convention = float(torque_limit), "fixed"
    elif convention == "along-path":
        limit = _path_check(_at(inp, k), motor).torque_available
    else:
        limit = float(motor.available_torque(res.speed))
    return DesignOptimum(k, res.torque, k_f, k_t, limit, "torque" if k_t >= k_f else "min_tension",
                         float(inp.payload), convention, _min_side_tension(inp, k_t))


def _torque_minimising_dimension_factor(inp: SizingInput | None = None, k_max: float = 3.0) -> float:
    """k minimising the required torque over ``[feasibility boundary, k_max]`` (bounded Brent search).

    The torque falls monotonically with k, so this returns ``k_max`` (to the
    search's tolerance): the torque alone does not pick a frame.

    Parameters
    ----------
    inp : SizingInput, optional
        The desired workspace, effector, payload and move (Table 1 by default).
    k_max : float
        Upper end of the search.
    """
    inp = inp or SizingInput()
    k_max = real("k_max", k_max, lo=1.0, lo_open=True)
    k_f = _feasibility_boundary(inp, k_max)
    res = minimize_scalar(lambda k: _required_torque(inp, k), bounds=(k_f, k_max), method="bounded",
                          options={"xatol": 1e-6})
    return float(res.x)


@dataclass(frozen=True)
class DesignStudy:
    """The design study of §5: required torque and feasible share over dimension and minimum-tension factors, the
    feasibility boundary, the torque's floor and the most compact frame per payload.

    Attributes
    ----------
    dimension_factors : ndarray, shape (nk,)
        The k swept.
    min_tension_factors : ndarray, shape (nf,)
        The f swept.
    payloads : ndarray, shape (np,)
        kg.
    torque : ndarray, shape (np, nk)
        Required torque (N·m): the static drum torque of :func:`cdpr.size_actuators` at each k, which does not
        depend on f.
    feasible_share : ndarray, shape (nf, nk)
        Fraction of the desired workspace where both sides keep at least ``f·m·g`` (0–1), counted on an
        ``n × n`` grid of it (edges included); the same for every payload (tensions scale with it).
    feasibility_boundary : ndarray, shape (nf,)
        Smallest k at which the whole desired workspace keeps ``f·m·g`` on both sides, per f: the root of
        ``min tension(k)/(m g) - f`` (brentq), the geometric minimum ``inp.min_dimension_factor`` if the
        constraint is slack there.
    optima : tuple of DesignOptimum
        :func:`optimal_dimension_factor` per payload (Table 3's motor, along the path).
    torque_floor : float
        Limit of the required torque as k grows without bound (N·m), for ``inp``'s payload: frame and desired
        workspace scale together, so relative to the frame the desired workspace shrinks towards the middle of
        the floor and every cable tends to :attr:`floor_cable_angle`; each side then holds ``m g / (2 sin θ)``,
        not the ``m g / 2`` of vertical cables: the floor is ``m g r / (2 sin θ)``.
    floor_cable_angle : float
        That slope of the cables, ``θ = atan(H / (W/2)) = atan(2·height / length)`` (rad above the horizontal).
    vertical_cable_torque : float
        Drum torque with vertical cables, ``m g r / 2`` (N·m): each side holds half the weight.
    torque_minimising_dimension_factor : float
        The k minimising the required torque over ``[feasibility boundary, dimension_factors[-1]]`` (bounded
        Brent search): the torque falls monotonically with k, so this is the upper end (to the search's
        tolerance): the torque alone does not pick a frame.
    """

    dimension_factors: np.ndarray
    min_tension_factors: np.ndarray
    payloads: np.ndarray
    torque: np.ndarray
    feasible_share: np.ndarray
    feasibility_boundary: np.ndarray
    optima: tuple[DesignOptimum, ...]
    torque_floor: float
    floor_cable_angle: float
    vertical_cable_torque: float
    torque_minimising_dimension_factor: float


def design_study(inp: SizingInput | None = None, dimension_factors: ArrayLike | None = None,
                 min_tension_factors: ArrayLike | None = None, payloads: ArrayLike | None = None,
                 n: int = 41) -> DesignStudy:
    """The design study of §5: a brute-force sweep of the design space, its boundaries and optima.

    Defaults: Table 1 (``inp``), 60 dimension factors from just above the
    geometric minimum to 3, f in {0, 0.05, …, 0.5}, payloads Table 1's and
    twice it.

    Parameters
    ----------
    inp : SizingInput, optional
        The desired workspace, effector, payload and move (Table 1 by default).
    dimension_factors, min_tension_factors, payloads : array_like, optional
        k values, f values and payloads (kg) swept (defaults above).
    n : int
        Grid points per side of the desired workspace for the feasible share.

    Raises
    ------
    ValueError
        If some f swept, or the optimum of some payload, needs a k beyond 5.
    """
    inp = inp or SizingInput()
    n = integer("n", n, lo=2)
    ks = (np.linspace(inp.min_dimension_factor + 0.01, 3.0, 60) if dimension_factors is None
          else np.asarray(dimension_factors, dtype=float))
    fs = np.linspace(0.0, 0.5, 11) if min_tension_factors is None else np.asarray(min_tension_factors, dtype=float)
    ms = np.array([inp.payload, 2 * inp.payload]) if payloads is None else np.asarray(payloads, dtype=float)
    torque_per_kg = np.array([_required_torque(inp, k) for k in ks]) / inp.payload
    share = np.stack([_feasible_share(inp, k, fs, n) for k in ks], axis=-1)
    boundary = np.array([_feasibility_boundary(replace(inp, min_tension_factor=f)) for f in fs])
    optima = tuple(optimal_dimension_factor(replace(inp, payload=float(m))) for m in ms)
    return DesignStudy(ks, fs, ms, ms[:, None] * torque_per_kg[None, :], share, boundary, optima,
                       _torque_floor(inp), _floor_cable_angle(inp), _vertical_cable_torque(inp),
                       _torque_minimising_dimension_factor(inp, k_max=float(ks[-1])))
