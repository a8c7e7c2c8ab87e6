"""Position control (paper §3.3.2–3.3.4): the discrete PID family, its tuning, the sampled drive, the gear
between motor and drum, the evaluation of eqs. 13–14, two-motor synchronisation and the readings of the paper's
units.

PID controllers (Table 4)
-------------------------
PID_METHODS                        The discretisations of the derivative filter that pid_tf takes.
PIDGains                           Gains of the parallel form ``P + I/s + D N/(1 + N/s)``.
LoopResult                         Step-response figures of a sampled unity-feedback loop.
pid_tf                             Discretise the parallel-form controller ``gains`` at ``dt``.
filter_pole                        The z-plane pole of the discretised derivative filter ``D N / (1 + N/s)``.
paper_gains                        Table 4's gains: {'PID', 'PI', 'PD'} → PIDGains.
paper_controllers                  The PID, PI and PD of Table 4 as discrete transfer functions.
paper_settling_targets             §3.3.2's settling-time target of each of Table 4's loops, s, from…
PAPER_SETTLING_INFERRED            The loops whose target paper_settling_targets infers rather than reads.
closed_loop                        Unity-feedback loop ``C G_d / (1 + C G_d)`` with the plant held by a ZOH at the…
difference_equation                A discrete controller as the difference equation a microcontroller runs, as text.
loop_metrics                       Settling time, overshoot and damping of ``closed_loop(controller, plant)``,…
settling_time                      First time after which ``|y - y_final| <= threshold |y_final|`` for good, s.
critically_damped_settling_factor  ``ω_n T_s`` of a critically damped 2nd-order step.
LOOP_HORIZON                       Length of the simulated step of loop_metrics, s (a loop not settled by then…

A discrete system's response to samples (ours)
----------------------------------------------
discrete_response                  Output of a discrete SISO ``system`` for the input samples ``u``, from rest…

Tuning (§3.3.2, Table 4)
------------------------
TuningResult                       Result of tune_controller.
OutOfReach                         No loop of the structure and damping settles in the time asked.
tune_controller                    Gains of ``structure`` whose loop with ``plant`` settles in a given time at a…
fastest_controller                 The admissible loop of ``structure`` on ``plant`` that settles soonest.
pi_settling_bound                  Fastest settling time (s) of a PI loop without an oscillatory pole on ``gain/(s…
critically_damped_derivative       The D that makes ``P + D s`` on ``gain / (s (s + pole))`` critically damped.

Drive (§3.3.2)
--------------
DriveParams                        What the drive adds to the linear plant.
DriveResult                        Samples of a closed-loop drive simulation, all at the controller's instants.
simulate_drive                     Simulate a discrete ``controller`` driving a continuous ``plant`` through…
DriveLoop                          A controller and a plant discretised for one drive, ready to run many references.
ARRIVALS                           The start histories of a drive held at rest against a load (simulate_drive's…

Transmission (ours)
-------------------
Transmission                       A gear with a driving and a separate back-driving efficiency (see the module's…
ReflectedDynamics                  Eq. 11's first-order dynamics read as an inertia and a damping, at the drum and…
reflected_dynamics                 Eq. 11's ``K / (s + p)`` as ``J ω̇ = τ_m - b ω`` through the gear (degree…
datasheet_efficiency               η_d of Table 3's gear motor from its datasheet.
staged_backdriving_efficiency      Back-driving efficiency of ``stages`` equal stages of total driving efficiency…

Evaluation on the test pattern (eqs. 13–14, Table 5)
----------------------------------------------------
PatternSignal                      A sampled pattern reference.
PatternStudy                       Eq. 13 and eq. 14 for one controller on the pattern.
pattern_signal                     The sine / ramp / step pattern of PATTERN_SEGMENTS (counterpart of the paper's…
itae                               Integral of time-weighted absolute error, eq. 13: ``∫ t |y - r| dt``.
relative_error                     Mean relative error of eq. 14 as we read it, percent: ``100/N Σ |(y - r) / r|``.
evaluate_controllers               Table 5's counterpart: each controller through the drive model on the pattern.
ranking                            Controller names from best (smallest ``metric``) to worst.
PATTERN_SEGMENTS                   (kind, start s, end s) of each segment of pattern_signal at ``duration_scale =…
PATTERN_AMPLITUDE                  Default amplitude of the pattern and of the synchronisation step.

Synchronisation (§3.3.4)
------------------------
GAP_FRACTIONS                      Fractions of a step at which the two motors' crossing times are compared.
SyncResult                         Both motors on a step and on the pattern.
DrivePairParams                    The two drives of the synchronisation experiment.
motor_pair                         The two drives of the experiment.
crossing_times                     First time after ``start`` at which ``y`` reaches each of ``levels`` (linear…
synchronisation_study              Run the same controller on two drives for a step and for the pattern.
scaled_pair                        motor_pair with the default spread times ``scale`` (>= 0; 0: identical motors).
pair_step_gap                      The time gap (s, the module's *Time gap*) between the two drives of ``pair``…
SpreadSweepResult                  Step time gap against the scale of the motors' spread (scaled_pair).
spread_sweep                       pair_step_gap of Table 4's PD (or ``controller``) for each spread scale and…
spread_for_gap                     Spread scale (scaled_pair) at which the step gap equals ``target`` s.

Unit readings (eq. 12)
----------------------
full_pwm_speed_readings            Output-shaft speed (rpm) at 100 % PWM that eq. 11 implies under each unit…
UNIT_READINGS                      Units in which Table 4's controllers might read the position.
LoopStudy                          One row of a study of Table 4's loops.
unit_reading_study                 Table 4's loops when the controller reads the position in each unit of…
UnitSystemStudy                    One consistent reading of eq. 11-12 and Table 4, against both checks the paper…
unit_system_checks                 The literal reading (rpm, rpm·s) and ours (°/s, degrees) against Table 3 and…
method_study                       Each discretisation of Table 4's PID and PD, with the loop it gives on eq. 12.
MethodStepsResult                  A controller's unit-step responses under each discretisation of ``1/s``…
method_steps                       Command and position after a unit step of the reference, for each…
"""

from .drive import ARRIVALS, DriveLoop, DriveParams, DriveResult, simulate_drive
from .evaluation import (
    PATTERN_AMPLITUDE,
    PATTERN_SEGMENTS,
    PatternSignal,
    PatternStudy,
    evaluate_controllers,
    itae,
    pattern_signal,
    ranking,
    relative_error,
)
from .pid import (
    LOOP_HORIZON,
    PAPER_SETTLING_INFERRED,
    PID_METHODS,
    LoopResult,
    PIDGains,
    closed_loop,
    critically_damped_settling_factor,
    difference_equation,
    filter_pole,
    loop_metrics,
    paper_controllers,
    paper_gains,
    paper_settling_targets,
    pid_tf,
    settling_time,
)
from .response import discrete_response
from .synchronisation import (
    GAP_FRACTIONS,
    DrivePairParams,
    SpreadSweepResult,
    SyncResult,
    crossing_times,
    motor_pair,
    pair_step_gap,
    scaled_pair,
    spread_for_gap,
    spread_sweep,
    synchronisation_study,
)
from .transmission import (
    ReflectedDynamics,
    Transmission,
    datasheet_efficiency,
    reflected_dynamics,
    staged_backdriving_efficiency,
)
from .tuning import (
    OutOfReach,
    TuningResult,
    critically_damped_derivative,
    fastest_controller,
    pi_settling_bound,
    tune_controller,
)
from .unit_readings import (
    UNIT_READINGS,
    LoopStudy,
    MethodStepsResult,
    UnitSystemStudy,
    full_pwm_speed_readings,
    method_steps,
    method_study,
    unit_reading_study,
    unit_system_checks,
)

__all__ = [
    "PID_METHODS", "PIDGains", "LoopResult", "pid_tf", "filter_pole", "paper_gains", "paper_controllers",
    "paper_settling_targets", "PAPER_SETTLING_INFERRED", "closed_loop", "difference_equation", "loop_metrics",
    "settling_time", "critically_damped_settling_factor", "LOOP_HORIZON", "discrete_response", "TuningResult",
    "OutOfReach", "tune_controller", "fastest_controller", "pi_settling_bound", "critically_damped_derivative",
    "DriveParams", "DriveResult", "simulate_drive", "DriveLoop", "ARRIVALS", "Transmission", "ReflectedDynamics",
    "reflected_dynamics", "datasheet_efficiency", "staged_backdriving_efficiency", "PatternSignal", "PatternStudy",
    "pattern_signal", "itae", "relative_error", "evaluate_controllers", "ranking", "PATTERN_SEGMENTS",
    "PATTERN_AMPLITUDE", "GAP_FRACTIONS", "SyncResult", "DrivePairParams", "motor_pair", "crossing_times",
    "synchronisation_study", "scaled_pair", "pair_step_gap", "SpreadSweepResult", "spread_sweep", "spread_for_gap",
    "full_pwm_speed_readings", "UNIT_READINGS", "LoopStudy", "unit_reading_study", "UnitSystemStudy",
    "unit_system_checks", "method_study", "MethodStepsResult", "method_steps",
]
