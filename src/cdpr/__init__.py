"""cdpr: models of a parametric, suspended, planar cable-driven parallel robot.

A reproducible companion to Castrillón-Restrepo, Jiménez-Gómez and
Saldarriaga-Ángel, "Development of a parametric cable driven planar robot".
One subpackage per part of the paper, one module per concept:

* :mod:`cdpr.model` (§2): the robot, kinematics, statics and workspace,
  trajectories, cable stretch; ``cdpr.model.symbolic`` (sympy) on first use.
* :mod:`cdpr.sizing` (§3.1–3.2, §5): Table 1's inputs, the sizing program,
  the motor's torque–speed line, the move's dynamics, Table 2's readings,
  the design study.
* :mod:`cdpr.identification` (§3.3.1): step data, measurement, fits, the
  identified motor (eqs. 11–12), the synthetic motor.
* :mod:`cdpr.control` (§3.3.2–3.3.4): PID, tuning, the drive, eqs. 13–14,
  synchronisation, the paper's unit readings.
* :mod:`cdpr.motion` (§4): the test moves, their simulation, studies, the
  payload's budget and sag.
* :mod:`cdpr.report`: the comparisons with the paper and their tables.
* :mod:`cdpr.video` (§4): the effector's path measured from a video
  (OpenCV): calibration, synthetic videos, tracking, accuracy; its names
  are ``cdpr.video.<name>`` (OpenCV loads on first use).
* :mod:`cdpr.paper` (the paper's values), :mod:`cdpr.units` (conversions
  and the paper's constants); :mod:`cdpr.plots`, :mod:`cdpr.explorers` and
  :mod:`cdpr.cli` load on first use.

The top level holds the paper's entry points, the calls each chapter starts
from; every other name is ``cdpr.<subpackage>.<name>``, listed in its
subpackage's docstring by the paper's equations and tables:

* §2: ``Robot``, ``inverse_kinematics`` (eq. 1), ``forward_kinematics``,
  ``joint_angles`` (eq. 2), ``cable_angles`` (eq. 4), ``cable_tensions``
  (eqs. 5–6), ``feasible_workspace`` (eq. 3), ``inverse_jacobian`` (eq. 8),
  ``joint_speeds`` (eq. 7); §3.3.5: ``quintic``, ``quintic_profile``.
* §3.1–3.2 (Tables 1–3): ``SizingInput``, ``table1_robot``, ``table1_move``,
  ``size_actuators``, ``table2_readings``, ``MotorSpec``, ``motor_checks``.
* §3.3.1 (eqs. 9–12): ``load_step_data``, ``identify_first_order``,
  ``fit_percent``, ``paper_motor``.
* §3.3.2–3.3.4 (Tables 4–5, eqs. 13–14): ``PIDGains``, ``paper_gains``,
  ``paper_controllers``, ``tune_controller``, ``DriveParams``,
  ``simulate_drive``, ``itae``, ``relative_error``, ``evaluate_controllers``,
  ``synchronisation_study``.
* §4: ``paper_moves``, ``simulate_move``, ``simulate_paper_moves``.
* The paper beside ours: ``PAPER``, ``compare``, ``summary``, ``Table``.

Units
-----
SI (m, s, kg, N, N·m, rad, rad/s, W) except in the paper's motor and
control chain, which keeps the units the paper's models were made in:

* :mod:`cdpr.identification`: PWM in percent of the supply, speeds in rpm
  (eq. 10) and °/s; eq. 11 is fitted in °/s per PWM %, the reading under
  which it agrees with Table 3's free speed (chapter 3.3.1;
  :meth:`cdpr.identification.Motor.full_pwm_speed_readings`); the synthetic motor is SI inside,
  its PWM input in percent.
* :mod:`cdpr.control`: plant input in PWM %, output-shaft position in
  degrees (eq. 12 in that reading), because Table 4's gains only make the
  paper's 1.5 s loops in eq. 12's own position unit (PWM % per degree) and
  eqs. 13-14 measure the same signals (ITAE in degree·s²; chapter 3.3.2).

Names carry their unit where it is not SI (``speed_rpm``, ``power_hp``,
``pwm_percent``, ``speed_deg_s``). :mod:`cdpr.units` holds every conversion
and the paper's sampling time, encoder resolution and gear ratio, read once
from ``data/paper.json``; :mod:`cdpr.motion.simulation` converts the drives'
degrees to the cables' metres at its edges.
"""

import importlib as _importlib
import types as _types

from . import control, identification, model, motion, paper, report, sizing, units

# §3.3.2–3.3.4: PID, tuning, the drive, eqs. 13–14, synchronisation
from .control import (
    DriveParams,
    PIDGains,
    evaluate_controllers,
    itae,
    paper_controllers,
    paper_gains,
    relative_error,
    simulate_drive,
    synchronisation_study,
    tune_controller,
)

# §3.3.1: the step data and the motor's model
from .identification import fit_percent, identify_first_order, load_step_data, paper_motor

# §2: the robot, its kinematics, statics and workspace, trajectories
from .model import (
    Robot,
    cable_angles,
    cable_tensions,
    feasible_workspace,
    forward_kinematics,
    inverse_jacobian,
    inverse_kinematics,
    joint_angles,
    joint_speeds,
    quintic,
    quintic_profile,
)

# §4: the test moves, simulated
from .motion import paper_moves, simulate_move, simulate_paper_moves

# the paper's values
from .paper import PAPER, compare

# the comparisons with the paper
from .report import Table, summary

# §3.1–3.2: Table 1's inputs, the sizing program, Table 2, the motor
from .sizing import MotorSpec, SizingInput, motor_checks, size_actuators, table1_move, table1_robot, table2_readings

__version__ = "0.1.0"

# The first eight modules load with ``import cdpr``; ``video``, ``plots``, ``explorers`` and ``cli`` (OpenCV,
# matplotlib, ipywidgets) on first use.
_LAZY = ("video", "plots", "explorers", "cli")

__all__ = [
    "Robot", "inverse_kinematics", "forward_kinematics", "joint_angles", "cable_angles", "inverse_jacobian",
    "joint_speeds", "cable_tensions", "feasible_workspace", "quintic", "quintic_profile", "SizingInput",
    "table1_robot", "table1_move", "size_actuators", "MotorSpec", "motor_checks", "table2_readings",
    "load_step_data", "fit_percent", "identify_first_order", "paper_motor", "PIDGains", "paper_gains",
    "paper_controllers", "tune_controller", "DriveParams", "simulate_drive", "itae", "relative_error",
    "evaluate_controllers", "synchronisation_study", "paper_moves", "simulate_move", "simulate_paper_moves",
    "Table", "summary", "PAPER", "compare", "model", "sizing", "identification", "control", "motion", "report",
    "paper", "units",
]


def __getattr__(name: str) -> _types.ModuleType:
    if name in _LAZY:
        return _importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
