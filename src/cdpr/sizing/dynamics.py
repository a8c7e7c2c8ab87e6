"""The move's torques with the payload's inertia: is the paper's static sizing enough? (beyond §3.1)

The paper sizes the motors statically (§5: torque over the workspace, no
inertia). :func:`cdpr.size_actuators` also follows the effector along the move with its
accelerations (:class:`cdpr.sizing.SizingResult`'s arrays along the move), taking the per-side tensions from
:func:`cdpr.model.drum_load_torques` (the package's one load model, the one the
move simulation uses); :func:`dynamic_sizing` sets the peak beside the
static sizing at each move time and finds the shortest move time the static
sizing covers. :func:`motor_checks` sets the move's own torques and speeds,
instant by instant, against a motor's torque–speed line (the *along-path*
convention, beside the *corner* of :meth:`cdpr.sizing.SizingResult.corner_check`).

Sign conventions: drum speeds and accelerations are positive when the drum
pays cable out (as :func:`cdpr.joint_speeds`); drum torques are positive
when they pull cable in (what holds the payload up).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import brentq

from .._validate import non_negative, one_of, real_array
from ..model.statics import GRAVITY
from .actuators import _N_MOVE, SizingResult, _move_arrays, size_actuators
from .inputs import SizingInput
from .torque_speed import MotorCheck, MotorSpec, motor_check

__all__ = ["motor_checks", "DynamicSizingStudy", "dynamic_sizing"]


# How _path_check runs a move: as given, backwards (the same points, speeds reversed), or both.
_PATH_CHECK_RUNS = ("forward", "reverse", "both")


def _path_check(inp: SizingInput | None = None, motor: MotorSpec | None = None, time_law: str = "constant",
                     direction: str = "both", rotor_inertia: float = 0.0) -> MotorCheck:
    """The motor's load along the move itself: each instant's torque with the same instant's speed
    (:func:`motor_checks`' ``"path"`` and ``"reverse"``; ``direction="both"``: the worse of the two).

    Parameters
    ----------
    inp : SizingInput, optional
        The move, workspace and reading (Table 1 by default).
    motor : MotorSpec, optional
        Default Table 3's (:meth:`cdpr.MotorSpec.from_paper`).
    time_law : {"constant", "quintic"}
        How the move is timed.
    direction : {"forward", "reverse", "both"}
        The move as given, run backwards, or the worse of the two.
    rotor_inertia : float
        J ≥ 0 (kg·m²) per drum, see :func:`cdpr.size_actuators`.

    Returns
    -------
    MotorCheck
        At the worst instant; its torque is signed to pull cable in and its
        speed to wind cable in in the direction run (τ·ω < 0: braking).
    """
    one_of("direction", direction, _PATH_CHECK_RUNS)
    inp = inp or SizingInput()
    robot = inp.robot()
    _, _, speed, _, _, _, torque = _move_arrays(inp, robot, inp.move(robot), time_law,
                                                non_negative("rotor_inertia", rotor_inertia, "kg m^2"), _N_MOVE,
                                                GRAVITY)
    senses = {"forward": (-1.0,), "reverse": (1.0,), "both": (-1.0, 1.0)}[direction]
    # The profile's torque pulls cable in and its speed counts paying out: -speed winds in on the move as run.
    return motor_check(motor or MotorSpec.from_paper(), np.concatenate([torque] * len(senses)),
                       np.concatenate([s * speed for s in senses]))


#: How the command line and the sizing explorer name each check of :func:`motor_checks` (its key → its label).
_CHECK_LABELS = {
    "path": "Motor load along the path, as set", "reverse": "Motor load along the path, run backwards",
    "corner": "Corner bound, lifting (peak torque, peak speed)", "rest": "Holding bound, at rest (peak torque / stall)"}


def motor_checks(sizing: SizingResult, motor: MotorSpec | None = None,
                 rotor_inertia: float = 0.0) -> dict[str, MotorCheck]:
    """A sizing's motor checked in every convention the book reports, the along-path ones first.

    Parameters
    ----------
    sizing : SizingResult
        :func:`cdpr.size_actuators`'s result (its input and time law).
    motor : MotorSpec, optional
        Default Table 3's (:meth:`cdpr.MotorSpec.from_paper`).
    rotor_inertia : float
        J ≥ 0 (kg·m²) per drum in the along-path checks, see :func:`cdpr.size_actuators`.

    Returns
    -------
    dict of str to MotorCheck
        Each with its :attr:`~cdpr.sizing.MotorCheck.label`:

        - ``"path"``, ``"reverse"``: the motor's load along the move itself, each instant's torque with the same
          instant's speed (the *along-path* convention: :func:`cdpr.sizing.motor_check` over the drums' (torque,
          speed) pairs along the move (:attr:`cdpr.sizing.SizingResult.drum_torque`), both drums, the worst
          instant), the move as set and run backwards. Run backwards, a move passes the same points with the
          same accelerations and opposite velocities, so its tensions and torques are the same and every drum
          speed changes sign: a drop
          (braking: the drums pay out under the holding torque) becomes a lift (motoring). Each torque is signed
          to pull cable in and each speed to wind cable in in the direction run (τ·ω < 0: braking).
        - ``"corner"``: the corner while lifting (:meth:`cdpr.sizing.SizingResult.corner_check`
          ``(motor, "motoring")``): peak torque with peak speed, a conservative bound of the load the move meets.
        - ``"rest"``: holding the peak torque at rest (speed 0, load :meth:`MotorSpec.stall_share`): the bound
          while braking (1 = the limit).
    """
    motor = motor or MotorSpec.from_paper()
    path, reverse = (_path_check(sizing.input, motor, sizing.time_law, way, rotor_inertia)
                     for way in ("forward", "reverse"))
    checks = {"path": path, "reverse": reverse, "corner": sizing.corner_check(motor, "motoring"),
              "rest": motor_check(motor, sizing.torque, 0.0)}
    return {key: replace(check, label=_CHECK_LABELS[key]) for key, check in checks.items()}


def _dynamic_peaks(inp: SizingInput, rotor_inertia: float, g: float = GRAVITY) -> tuple[float, float, float, float]:
    """For the fifth-order move of ``inp``: the static sizing's torque, the peak static torque along the move,
    the peak |motor torque| with inertia (N·m) and the smallest per-side tension with inertia (N)."""
    res = size_actuators(inp, "quintic", g, rotor_inertia=rotor_inertia)
    r = res.robot.pulley_radius
    return (res.torque, float(res.static_tension.max() * r), float(np.abs(res.drum_torque).max()),
            float(res.tension.min()))


def _static_sizing_limit(inp: SizingInput, rotor_inertia: float = 0.0, t_lo: float = 0.02,
                         t_hi: float = 100.0) -> float:
    """Shortest fifth-order move time (s) from which the static sizing is enough (:attr:`DynamicSizingStudy.limit`).

    The root of ``max(dynamic - static torque (N·m), f·m·g - min tension (N)·r)`` in move time, found from a
    geometric scan of ``[t_lo, t_hi]`` (s) and refined with :func:`scipy.optimize.brentq`; ``t_lo`` if the static
    sizing is enough over the whole range. Raises ValueError if it is not enough even for a move of ``t_hi``.
    """
    required = inp.min_tension_factor * inp.payload * GRAVITY

    def excess(tm: float) -> float:
        static, _, dynamic, low = _dynamic_peaks(replace(inp, move_time=tm), rotor_inertia)
        return max(dynamic - static, (required - low) * inp.pulley_radius)

    times = np.geomspace(t_lo, t_hi, 25)
    bad = [tm for tm in times if excess(tm) > 0]
    if not bad:
        return float(t_lo)
    last = max(bad)
    if last >= t_hi:
        raise ValueError(f"the static sizing is not enough even for a move of t_hi = {t_hi} s")
    nxt = float(times[np.searchsorted(times, last) + 1])
    return float(brentq(excess, last, nxt, xtol=1e-6))


@dataclass(frozen=True)
class DynamicSizingStudy:
    """Static against dynamic torque of fifth-order moves over a range of move times, with the static sizing's limit.

    Attributes
    ----------
    move_times : ndarray, shape (n,)
        Fifth-order move durations (s).
    static_torque : float
        The static sizing over the whole desired workspace (N·m), as :attr:`SizingResult.torque`.
    move_static_torque : ndarray, shape (n,)
        Peak static torque along the move only (N·m).
    dynamic_torque : ndarray, shape (n,)
        Peak ``|motor torque|`` along the fifth-order move, inertia included (N·m).
    min_tension : ndarray, shape (n,)
        Smallest per-side tension along the move, inertia included (N).
    min_tension_required : float
        ``f·m·g`` (N).
    limit : float
        The shortest move time the static sizing covers (s): the root of ``max(dynamic - static torque,
        (f·m·g - min tension)·r)`` in move time, found from a geometric scan of 0.02 to 100 s and refined with
        :func:`scipy.optimize.brentq` (0.02 s if the static sizing covers the whole range).
    rotor_inertia : float
        (kg·m²).
    """

    move_times: np.ndarray
    static_torque: float
    move_static_torque: np.ndarray
    dynamic_torque: np.ndarray
    min_tension: np.ndarray
    min_tension_required: float
    limit: float
    rotor_inertia: float

    @property
    def dynamic_excess(self) -> np.ndarray:
        """``dynamic_torque / static_torque - 1`` at each move time: how much more the move needs than the static
        sizing (< 0: less)."""
        return self.dynamic_torque / self.static_torque - 1.0

    @property
    def static_enough(self) -> np.ndarray:
        """At each move time, whether the static sizing covers the move: the dynamic peak does not exceed the static
        torque and no cable falls below ``f·m·g``."""
        return (self.dynamic_torque <= self.static_torque) & (self.min_tension >= self.min_tension_required)


def dynamic_sizing(inp: SizingInput | None = None, move_times: ArrayLike | None = None,
                   rotor_inertia: float = 0.0) -> DynamicSizingStudy:
    """Compare the static sizing with the torque the fifth-order move of ``inp`` really needs at each move time.

    Parameters
    ----------
    inp : SizingInput, optional
        The move and workspace (Table 1 by default).
    move_times : array_like, optional
        Move durations (s), each > 0; default ``[inp.move_time]``.
    rotor_inertia : float
        Per-drum inertia (kg·m²), see :func:`cdpr.size_actuators`.

    Raises
    ------
    ValueError
        If the static sizing is not enough even for a move of 100 s (no :attr:`~DynamicSizingStudy.limit`).
    """
    inp = inp or SizingInput()
    times = real_array("move_times", [inp.move_time] if move_times is None else move_times, lo=0.0, lo_open=True,
                       unit="s").ravel()
    rotor_inertia = non_negative("rotor_inertia", rotor_inertia, "kg m^2")
    peaks = np.array([_dynamic_peaks(replace(inp, move_time=float(tm)), rotor_inertia) for tm in times])
    return DynamicSizingStudy(times, size_actuators(inp, "quintic").torque, peaks[:, 1], peaks[:, 2], peaks[:, 3],
                              inp.min_tension_factor * inp.payload * GRAVITY,
                              _static_sizing_limit(inp, rotor_inertia), rotor_inertia)
