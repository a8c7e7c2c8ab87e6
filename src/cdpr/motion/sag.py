"""The payload's sag: a PD's steady error ``load / P`` as a test of the unit reading of eqs. 11–12 (ch. 4–5).

A PD holds a load only with the steady error ``load / P``, so the load on the
drums (:func:`cdpr.model.drum_load_torques`) turns into a test of the paper's unit
reading of eqs. 11–12 (which fixes the unit of Table 4's P):

- :func:`pd_offsets`: the closed-form offset ``load / P`` along each move;
- :func:`sag_study`: the three moves with the load under each reading of
  eqs. 11–12 (units from :data:`cdpr.control.UNIT_READINGS`) and each Table 4
  controller, then with the effector alone.

What could hold the load instead, and what the prototype would have had to
differ in, is in :mod:`cdpr.motion.holding`; the gears that back-drive poorly
in :mod:`cdpr.motion.backdriving`.

"Within 3 %" is our reading of the paper's percentage, as in :mod:`cdpr.motion.budget`.
"""

from __future__ import annotations

import math

import numpy as np

from .._validate import one_of
from ..control.drive import DriveParams
from ..control.pid import PIDGains, paper_controllers, paper_gains, pid_tf
from ..control.unit_readings import UNIT_READINGS
from ..identification.motor_model import load_input
from ..model.robot import Robot
from ..sizing.inputs import table1_robot
from ..units import PAPER_DT, PAPER_ENCODER_PPR
from .budget import MoveStudy, _load_range, move_errors

__all__ = ["pd_offsets", "sag_study"]

#: Assumed masses of the effector alone, without the payload (kg), for the case that the robot was filmed without
#: it: the paper gives no mass for the effector; these are our guesses for a small plate of Table 1's size.
_EFFECTOR_ALONE = (0.04, 0.08)

#: Readings of eqs. 11–12 with plant and controller in one position unit, by name → the key of
#: :data:`cdpr.control.UNIT_READINGS` that gives that unit per degree: "rpm" (eq. 11 in rpm, eq. 12 in rpm·s, 6°),
#: "degrees" (°/s and degrees, the book's reading), "encoder counts" (counts/s and counts).
_READINGS = {"rpm": "rpm·s = 6°, plant in degrees (mixed: controller literal, plant ours)",
             "degrees": "degree (eq. 12's own unit in our reading)",
             "encoder counts": f"encoder count ({PAPER_ENCODER_PPR} ppr)"}

#: :func:`sag_study`'s consistent mix: eq. 12 in degrees (the reading the free-speed check passes) with Table 4's
#: gains per encoder count, chapter 3.3.2's last unit reading (its PD at a smallest damping ratio of 0.77).
_COUNTS_ON_DEGREES = "degrees, Table 4's gains per encoder count"


def _plant_units_per_rev(reading: str) -> float:
    """The plant's position units per drum revolution under one of the readings (:data:`_READINGS`).

    ``360 ×`` :data:`cdpr.control.UNIT_READINGS`' units per degree: 60 (rpm·s), 360 (degrees), 4480 (encoder counts).

    Parameters
    ----------
    reading : str
        "rpm", "degrees" or "encoder counts".
    """
    one_of("reading", reading, tuple(_READINGS))
    return 360.0 * UNIT_READINGS[_READINGS[reading]]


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
        The unit Table 4's P acts on: "rpm", "degrees" or "encoder counts" (:func:`sag_study`'s readings).
    cable : bool
        If True, the offsets as cable paid out, ``r`` times the drum angle (m, eq. 2).

    Returns
    -------
    dict
        Move name → ``(smallest, largest)`` offset over the move at its
        desired poses: drum angle (rad), or cable (m) if ``cable``.
    """
    robot = robot or table1_robot()
    mass = Robot.payload_mass(mass)
    per_unit = math.tau / _plant_units_per_rev(reading) * (robot.pulley_radius if cable else 1.0)
    p = paper_gains()["PD"].P
    return {n: (float(load_input(lo)) / p * per_unit, float(load_input(hi)) / p * per_unit)
            for n, (lo, hi) in _load_range(robot, mass).items()}


def sag_study(robot: Robot | None = None) -> dict[str, MoveStudy]:
    """The loaded moves under every reading of eqs. 11–12 × every Table 4 controller, then the mix of eq. 12 in
    degrees with Table 4's gains per encoder count; and the moves with the effector alone.

    Under the readings "rpm" (eq. 11 in rpm, eq. 12 in rpm·s, 6°), "degrees" (°/s and degrees, the book's
    reading) and "encoder counts" (counts/s and counts) the plant and the controller share that unit, so Table
    4's loops keep their design and only the load's offset ``load / P`` changes size. The mix,
    ``"degrees, Table 4's gains per encoder count"`` (the last three cases), keeps the plant in degrees (the reading
    the free-speed check passes) and lets Table 4's gains act on encoder counts (P, I and D times 4480/360 = 12.4,
    N kept): chapter 3.3.2's last unit reading, without that reading's too-slow motor.

    The effector alone: the moves loaded with 0.04 and 0.08 kg (Table 4's PD, degree reading), our guesses for
    a small plate of Table 1's size (the paper gives no mass for the effector), the case that the robot was
    filmed without the payload.

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.

    Returns
    -------
    dict
        ``"readings"`` → :class:`cdpr.motion.MoveStudy` named by reading, with each case's ``controller`` and, as
        ``values``, the plant's position units per degree (:data:`cdpr.control.UNIT_READINGS`; 1 for the mix);
        ``"effector alone"`` → :class:`cdpr.motion.MoveStudy` over the ``"mass"`` (kg).
    """
    robot = robot or table1_robot()
    ctrls = paper_controllers()
    rows, names, controllers, per_degree = [], [], [], []
    for reading in _READINGS:
        units = DriveParams(units_per_rev=_plant_units_per_rev(reading))
        for name, c in ctrls.items():
            rows.append(move_errors(robot, drive=units, controller=c))
            names.append(reading)
            controllers.append(name)
            per_degree.append(UNIT_READINGS[_READINGS[reading]])
    per_count = UNIT_READINGS[_READINGS["encoder counts"]]  # counts per degree
    for name, g in paper_gains().items():
        scaled = PIDGains(P=g.P * per_count, I=g.I * per_count, D=g.D * per_count, N=g.N)
        rows.append(move_errors(robot, controller=pid_tf(scaled, PAPER_DT)))
        names.append(_COUNTS_ON_DEGREES)
        controllers.append(name)
        per_degree.append(1.0)
    readings = MoveStudy.of_errors(rows, cases=tuple(names), controller=tuple(controllers),
                                   parameter="units per degree", values=np.array(per_degree))
    alone = MoveStudy.of_errors([move_errors(robot, mass=m) for m in _EFFECTOR_ALONE], parameter="mass",
                                values=np.array(_EFFECTOR_ALONE))
    return {"readings": readings, "effector alone": alone}
