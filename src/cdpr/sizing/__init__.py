"""Actuator sizing (paper §3.1–3.2): Table 1's inputs, the sizing program, the motor's torque–speed line,
the move's dynamics, the readings of Table 2 and the design study of §5.

The sizing inputs (Table 1)
---------------------------
SIZING_READINGS            The named readings of the paper's sizing program (SizingInput.reading), the paper's first.
SizingInput                The inputs of the paper's sizing program (Table 1), in SI units.
table1_robot               The paper's robot: the frame the sizing program chooses for Table 1's inputs,…
table1_move                The paper's Table 1 move (X 0.45 → 0.45 m, Y 0.3 → 0.1 m in 1 s) in…

Actuator sizing (§3.1, Table 2)
-------------------------------
SizingResult               The actuator requirement for one SizingInput (Table 2 and more), and the move's arrays.
size_actuators             Size the two motors for a desired workspace and a move (paper §3.1).

The motor's torque–speed line (§3.2, Table 3)
---------------------------------------------
MotorSpec                  A DC gearmotor's linear torque–speed line at its output shaft.
MotorCheck                 Where a required operating point lies against a motor's torque–speed line.
motor_check                Check operating points against ``motor``'s linear torque–speed line, quadrant by quadrant.
motor_checks               A sizing's motor checked in every convention the book reports, the along-path ones first.

Dynamics of the move (§3.1, ours)
---------------------------------
DynamicSizingStudy         Static against dynamic torque of fifth-order moves over a range of move times, with…
dynamic_sizing             Compare the static sizing with the torque the fifth-order move really needs at each…

Readings of the paper's program (Table 2)
-----------------------------------------
Reading                    One candidate reading of how the paper's program gets Table 2, or one input change…
table2_readings            Candidate readings of the paper's program, the paper's first, each computed in full.
table2_residual_closers    What single input change the default reading would need to land on Table 2's torque…

Design study (§5)
-----------------
DesignStudy                The design study of §5: torque and feasible share over k and f, the boundaries, optima.
design_study               The design study of §5: a brute-force sweep of the design space, its boundaries and…
DesignOptimum              The most compact frame for a desired workspace, payload and motor.
optimal_dimension_factor   The smallest dimension factor with the desired workspace feasible and the torque within…
"""

from .actuators import SizingResult, size_actuators
from .design import DesignOptimum, DesignStudy, design_study, optimal_dimension_factor
from .dynamics import DynamicSizingStudy, dynamic_sizing, motor_checks
from .inputs import SIZING_READINGS, SizingInput, table1_move, table1_robot
from .readings import Reading, table2_readings, table2_residual_closers
from .torque_speed import MotorCheck, MotorSpec, motor_check

__all__ = [
    "SIZING_READINGS", "SizingInput", "table1_robot", "table1_move", "SizingResult", "size_actuators", "MotorSpec",
    "MotorCheck", "motor_check", "motor_checks", "DynamicSizingStudy",
    "dynamic_sizing", "Reading", "table2_readings", "table2_residual_closers", "DesignStudy", "design_study",
    "DesignOptimum", "optimal_dimension_factor",
]
