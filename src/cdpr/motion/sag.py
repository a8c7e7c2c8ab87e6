"""The payload's sag as a test of the unit reading and the mechanism, and what could hold it (ch. 4–5).

A PD holds a load only with the steady error ``load / P``, so the load on the
drums (:func:`cdpr.drum_load_torques`) turns into a test of the paper's unit
reading of eqs. 11–12 (which fixes the unit of Table 4's P) and of its
mechanism:

- :func:`pd_offsets`: the closed-form offset ``load / P`` along each move;
- :func:`sag_study`: the three moves with the load under each reading of
  eqs. 11–12 (:data:`UNITS_PER_REV`) and each Table 4 controller;
- :func:`mechanism_study`: what each mechanism the paper mentions would need
  to keep the moves within its 3 % — friction in the 70:1 gearbox, the
  threaded drum on its fixed threaded shaft (:func:`thread_friction_needed`),
  an integrator.

"Within 3 %" is our reading of the paper's percentage, as in :mod:`cdpr.motion.budget`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..control.drive import DriveParams
from ..control.pid import PIDGains, paper_controllers, paper_gains, pid_tf
from ..identification.dc_motor import load_input
from ..model.robot import Robot, table1_robot
from ..paper import PAPER
from ..units import DEGREES_PER_REV, PAPER_DT, PAPER_ENCODER_PPR, RAD_PER_REV
from .budget import _load_range, move_errors

__all__ = [
    "UNITS_PER_REV",
    "pd_offsets",
    "SagCase",
    "sag_study",
    "thread_friction_needed",
    "Mechanisms",
    "mechanism_study",
]

#: Readings of eqs. 11–12: the plant's position unit as units per drum revolution. "rpm": eq. 11 in rpm, eq. 12
#: in rpm·s (6°); "degrees": °/s and degrees (the book's reading); "encoder counts": counts/s and counts.
UNITS_PER_REV = {"rpm": 60.0, "degrees": DEGREES_PER_REV, "encoder counts": float(PAPER_ENCODER_PPR)}


def _percent() -> float:
    """The paper's largest deviation (%), the bound of "within 3 %"."""
    return PAPER.value("trajectories.max_deviation_percent")



def pd_offsets(robot: Robot | None = None, mass: float | None = None, reading: str = "degrees",
               cable: bool = False) -> dict[str, tuple[float, float]]:
    """Closed-form PD offset ``load / P`` along each move's desired path: drum angle (rad) or cable (m).

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    mass : float, optional
        Effector plus payload (kg); defaults to Table 1's payload.
    reading : str
        Key of :data:`UNITS_PER_REV`: the unit Table 4's P acts on.
    cable : bool
        If True, the offsets as cable paid out, ``r`` times the drum angle (m, eq. 2).

    Returns
    -------
    dict
        Move name → ``(smallest, largest)`` offset over the move at its
        desired poses: drum angle (rad), or cable (m) if ``cable``.
    """
    robot = robot or table1_robot()
    mass = PAPER.value("sizing_input.payload") if mass is None else mass
    per_unit = RAD_PER_REV / UNITS_PER_REV[reading] * (robot.pulley_radius if cable else 1.0)
    p = paper_gains()["PD"].P
    return {n: (float(load_input(lo)) / p * per_unit, float(load_input(hi)) / p * per_unit)
            for n, (lo, hi) in _load_range(robot, mass).items()}


@dataclass(frozen=True)
class SagCase:
    """The three loaded moves under one reading and one controller.

    Attributes
    ----------
    reading : str
        Key of :data:`UNITS_PER_REV`.
    controller : str
        "PD", "PI" or "PID" (Table 4).
    errors : dict
        Move name → :class:`MoveError` with the load.
    """

    reading: str
    controller: str
    errors: dict

    @property
    def within(self) -> bool:
        """Whether every move stays within the paper's 3 % (deviation and end point)."""
        return all(e.worst <= _percent() for e in self.errors.values())


def sag_study(robot: Robot | None = None) -> list[SagCase]:
    """Every reading of :data:`UNITS_PER_REV` × every Table 4 controller, the moves loaded.

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    """
    robot = robot or table1_robot()
    ctrls = paper_controllers()
    return [SagCase(reading, name, move_errors(robot, drive=DriveParams(units_per_rev=units), controller=c))
            for reading, units in UNITS_PER_REV.items() for name, c in ctrls.items()]


def thread_friction_needed(drum_radius: float, thread_radius: float,
                           flank_half_angle: float = math.radians(30)) -> float:
    """Friction coefficient that makes a drum self-holding on a fixed threaded shaft: ``cos β · r / r_t``.

    The cable pulls the drum sideways with its tension T (at right angles to
    the shaft, which is what the thread keeps aligned); the thread's flanks
    carry it with normal force ``T / cos β`` (flank half-angle β, 30° for a
    metric thread) at the thread radius ``r_t``, so friction can resist at
    most ``μ T r_t / cos β`` against the load ``T r``. Independent of T.

    Parameters
    ----------
    drum_radius : float
        r (m), > 0.
    thread_radius : float
        r_t (m), > 0.
    flank_half_angle : float
        β (rad), in [0, π/2); 30° by default.

    Examples
    --------
    A thread as large as the drum with flat flanks needs μ = 1; 30° flanks, cos 30° = 0.866:

    >>> from cdpr.motion.sag import thread_friction_needed
    >>> thread_friction_needed(0.02, 0.02, 0.0), round(thread_friction_needed(0.02, 0.02), 3)
    (1.0, 0.866)
    """
    if not (drum_radius > 0 and thread_radius > 0 and 0 <= flank_half_angle < math.pi / 2):
        raise ValueError(f"drum_radius and thread_radius must be > 0 (m) and flank_half_angle in [0, π/2), got "
                         f"{drum_radius!r}, {thread_radius!r}, {flank_half_angle!r}")
    return math.cos(flank_half_angle) * drum_radius / thread_radius


@dataclass(frozen=True)
class Mechanisms:
    """What each mechanism would need to keep the loaded moves within the paper's 3 % (PD, degree reading).

    Attributes
    ----------
    peak_load : float
        Largest drum load over the three moves (N·m).
    stall_torque : float
        Table 3's (N·m).
    friction : ndarray
        Coulomb friction torques at the drum scanned (N·m), the drive's dead band.
    friction_worst : ndarray
        Worst :attr:`cdpr.motion.budget.MoveError.worst` over the three moves at each (%).
    integral_gains : ndarray
        Integral gains added to Table 4's PD (PWM % per degree·s), scanned.
    integral_worst : ndarray
        Worst error over the three moves at each (%).
    thread_mu_largest_thread : float
        Friction coefficient a threaded drum needs to hold itself with a
        thread as large as the drum (the least it could need).
    thread_mu_shaft : float
        The same on a thread the size of the 6 mm motor shaft (Table 3).
    table4_integral_gains : tuple of float
        Table 4's I of the PI and the PID.
    """

    peak_load: float
    stall_torque: float
    friction: np.ndarray
    friction_worst: np.ndarray
    integral_gains: np.ndarray
    integral_worst: np.ndarray
    thread_mu_largest_thread: float
    thread_mu_shaft: float
    table4_integral_gains: tuple[float, float]

    @property
    def peak_load_percent(self) -> float:
        """:attr:`peak_load` in % of :attr:`stall_torque`."""
        return 100.0 * self.peak_load / self.stall_torque

    @property
    def self_holding_friction(self) -> float:
        """Friction torque that holds the largest load with no motor torque (N·m): the load itself."""
        return self.peak_load

    @property
    def winding_torque(self) -> float:
        """Motor torque to wind in against the largest load through self-holding friction (N·m): twice the load."""
        return self.peak_load + self.self_holding_friction

    @property
    def best_integral_gain(self) -> float:
        """The scanned integral gain with the smallest worst error."""
        return float(self.integral_gains[np.argmin(self.integral_worst)])

    @property
    def any_within(self) -> bool:
        """Whether any scanned friction or integral gain keeps every move within the paper's 3 %."""
        pct = _percent()
        return bool(np.any(self.friction_worst <= pct) or np.any(self.integral_worst <= pct))


def _worst(robot: Robot, **kwargs: Any) -> float:
    return max(e.worst for e in move_errors(robot, **kwargs).values())


def mechanism_study(robot: Robot | None = None, n: int = 9) -> Mechanisms:
    """:class:`Mechanisms` for the Table 1 robot, its payload, Table 4's PD and the degree reading.

    Scans ``n`` friction torques from 0 to the largest load and ``n``
    integral gains from 1e-3 to 3 PWM %/(°·s) (logarithmic), each on the
    three loaded moves.

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    n : int
        Friction torques and integral gains scanned, each.
    """
    robot = robot or table1_robot()
    peak = max(hi for _, hi in _load_range(robot, PAPER.value("sizing_input.payload")).values())
    per_torque = float(load_input(1.0))
    friction = np.linspace(0.0, peak, n)
    pd = paper_gains()["PD"]
    gains = np.geomspace(1e-3, 3.0, n)
    f_worst = [_worst(robot, drive=DriveParams(dead_band=per_torque * f)) for f in friction]
    i_worst = [_worst(robot, controller=pid_tf(PIDGains(P=pd.P, I=gain, D=pd.D, N=pd.N), PAPER_DT)) for gain in gains]
    shaft_radius = 0.5 * PAPER.value("motor.shaft_diameter")
    table4 = paper_gains()
    return Mechanisms(peak, PAPER.value("motor.stall_torque"), friction, np.array(f_worst), gains,
                      np.array(i_worst), thread_friction_needed(robot.pulley_radius, robot.pulley_radius),
                      thread_friction_needed(robot.pulley_radius, shaft_radius), (table4["PI"].I, table4["PID"].I))
