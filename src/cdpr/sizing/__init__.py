"""Actuator sizing (paper §3.1–3.2): Table 1's inputs, the sizing program, the motor's torque–speed line,
the move's dynamics, the readings of Table 2 and the design study of §5.

The sizing inputs (Table 1)
---------------------------
SIZING_READINGS                     The named readings of the paper's sizing program (SizingInput.reading), the…
SizingInput                         The inputs of the paper's sizing program (Table 1), in SI units.
table1_robot                        The paper's robot: the frame the sizing program chooses for Table 1's inputs,…
table1_move                         The paper's Table 1 move (X 0.45 → 0.45 m, Y 0.3 → 0.1 m in 1 s) in…

Actuator sizing (§3.1, Table 2)
-------------------------------
SizingResult                        The actuator requirement for one SizingInput (Table 2 and more).
size_actuators                      Size the two motors for a desired workspace and a move (paper §3.1).

The motor's torque–speed line (Table 3)
---------------------------------------
QUADRANTS                           The quadrants of the torque–speed plane motor_check tells apart.
MotorSpec                           A DC gearmotor's linear torque–speed line at its output shaft.
MotorCheck                          Where a required operating point lies against a motor's torque–speed line.
motor_check                         Check operating points against ``motor``'s linear torque–speed line, quadrant…

Dynamics of the move (§3.1, ours)
---------------------------------
MoveProfile                         Drum speeds, tensions and torques along the move, per motor (left, right).
move_profile                        Speeds, tensions and torques along the move of ``inp`` (beyond the paper's…
PATH_CHECK_RUNS                     How path_check runs a move.
path_check                          The motor's load along the move itself.
MotorChecks                         A sizing's motor checked in every convention the book reports, the along-path…
motor_checks                        MotorChecks of ``sizing`` (its input and time law) against ``motor``.
DynamicSizing                       Static against dynamic torque for the fifth-order move.
dynamic_sizing                      Compare the static sizing with the torque the fifth-order move really needs.
static_sizing_limit                 Shortest fifth-order move time (s) from which the static sizing is enough.
DynamicSweep                        dynamic_sizing over a range of move times, with the static sizing's limit.
dynamic_sweep                       Static against dynamic torque of the move of ``inp`` for each of ``move_times``.

Readings of the paper's program (Table 2)
-----------------------------------------
Reading                             One candidate reading of how the paper's program gets Table 2, or one input…
table2_readings                     Candidate readings of the paper's program, the paper's first, each computed in…
table2_residual_closers             What single input change the default reading would need to land on Table 2's…

Design study (§5)
-----------------
MOTOR_CONVENTIONS                   How a motor's line limits the torque (torque_boundary).
DesignSweep                         Required torque and feasible share over dimension and minimum-tension factors.
DesignOptimum                       The most compact frame for a desired workspace, payload and motor.
required_torque                     Static drum torque for the desired workspace of ``inp`` at…
torque_floor                        Limit of required_torque as the dimension factor grows without bound (N·m).
floor_cable_angle                   Slope of the cables as the dimension factor grows without bound (rad above the…
vertical_cable_torque               Drum torque with vertical cables, ``m g r / 2`` (N·m).
min_side_tension                    Smallest per-side tension over the desired workspace at ``dimension_factor``,…
feasible_share                      Fraction of the desired workspace where both sides keep at least ``f·m·g``.
design_sweep                        Brute-force sweep of the design space.
feasibility_boundary                Smallest k at which the whole desired workspace keeps ``f·m·g`` on both sides.
torque_boundary                     Smallest k whose required torque is within the limit.
optimal_dimension_factor            The smallest dimension factor with the desired workspace feasible and the…
torque_minimising_dimension_factor  k minimising the required torque over ``[feasibility boundary, k_max]``…
"""

from .actuators import SizingResult, size_actuators
from .design import (
    MOTOR_CONVENTIONS,
    DesignOptimum,
    DesignSweep,
    design_sweep,
    feasibility_boundary,
    feasible_share,
    floor_cable_angle,
    min_side_tension,
    optimal_dimension_factor,
    required_torque,
    torque_boundary,
    torque_floor,
    torque_minimising_dimension_factor,
    vertical_cable_torque,
)
from .dynamics import (
    PATH_CHECK_RUNS,
    DynamicSizing,
    DynamicSweep,
    MotorChecks,
    MoveProfile,
    dynamic_sizing,
    dynamic_sweep,
    motor_checks,
    move_profile,
    path_check,
    static_sizing_limit,
)
from .inputs import SIZING_READINGS, SizingInput, table1_move, table1_robot
from .readings import Reading, table2_readings, table2_residual_closers
from .torque_speed import QUADRANTS, MotorCheck, MotorSpec, motor_check

__all__ = [
    "SIZING_READINGS", "SizingInput", "table1_robot", "table1_move", "SizingResult", "size_actuators", "QUADRANTS",
    "MotorSpec", "MotorCheck", "motor_check", "MoveProfile", "move_profile", "PATH_CHECK_RUNS", "path_check",
    "MotorChecks", "motor_checks", "DynamicSizing", "dynamic_sizing", "static_sizing_limit", "DynamicSweep",
    "dynamic_sweep", "Reading", "table2_readings", "table2_residual_closers", "MOTOR_CONVENTIONS", "DesignSweep",
    "DesignOptimum", "required_torque", "torque_floor", "floor_cable_angle", "vertical_cable_torque",
    "min_side_tension", "feasible_share", "design_sweep", "feasibility_boundary", "torque_boundary",
    "optimal_dimension_factor", "torque_minimising_dimension_factor",
]
