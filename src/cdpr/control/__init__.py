"""Position control (paper §3.3.2–3.3.4): the discrete PID family, its tuning, the sampled drive, the gear
between motor and drum, the evaluation of eqs. 13–14, two-motor synchronisation and the readings of the paper's
units.

PID controllers (Table 4)
-------------------------
PID_METHODS                        The discretisations of the derivative filter that pid_tf takes.
PIDGains                           Gains of the parallel form ``P + I/s + D N/(1 + N/s)``.
LoopResult                         Step-response figures of a sampled unity-feedback loop (loop_metrics), and of a…
pid_tf                             Discretise the parallel-form controller ``gains`` at ``dt``.
paper_gains                        Table 4's gains: {'PID', 'PI', 'PD'} → PIDGains.
paper_controllers                  The PID, PI and PD of Table 4 as discrete transfer functions.
paper_settling_targets             §3.3.2's settling-time target of each of Table 4's loops, s, from…
closed_loop                        Unity-feedback loop ``C G_d / (1 + C G_d)`` with the plant held by a ZOH at the…
difference_equation                A discrete controller as the difference equation a microcontroller runs, as text.
loop_metrics                       Settling time, overshoot and damping of ``closed_loop(controller, plant)``,…
settling_time                      First time after which ``|y - y_final| <= threshold |y_final|`` for good, s.
critically_damped_settling_factor  ``ω_n T_s`` of a critically damped 2nd-order step.

Tuning (§3.3.2, Table 4)
------------------------
OutOfReach                         No loop of the structure and damping settles in the time asked.
tune_controller                    Gains of ``structure`` whose loop with ``plant`` settles in a given time at a…
pi_settling_bound                  Fastest settling time (s) of a PI loop without an oscillatory pole on ``gain/(s…
critically_damped_derivative       The D that makes ``P + D s`` on ``gain / (s (s + pole))`` critically damped.

Drive (§3.3.2)
--------------
DriveParams                        What the drive adds to the linear plant.
DriveResult                        Samples of a closed-loop drive simulation, all at the controller's instants.
simulate_drive                     Simulate a discrete ``controller`` driving a continuous ``plant`` through…

Transmission (ours)
-------------------
Transmission                       A gear with a driving and a separate back-driving efficiency (see the module's…
reflected_dynamics                 Eq. 11's ``K / (s + p)`` as ``J ω̇ = τ_m - b ω`` through the gear (degree…

Evaluation on the test pattern (eqs. 13–14, Table 5)
----------------------------------------------------
PatternStudy                       The pattern and, once controllers have run on it, eq. 13 and eq. 14 for each…
pattern_signal                     The sine / ramp / step pattern of the module's table, counterpart of the…
itae                               Integral of time-weighted absolute error, eq. 13: ``∫ t |y - r| dt``.
relative_error                     Mean relative error of eq. 14 as we read it, percent: ``100/N Σ |(y - r) / r|``.
evaluate_controllers               Table 5's counterpart: each controller through the drive model on the pattern.
ranking                            Controller names from best (smallest ``metric``) to worst.

Synchronisation (§3.3.4)
------------------------
SyncResult                         Both motors on a step and, unless left out, on the pattern…
synchronisation_study              Run the same controller on two drives for a step at 0.5 s and (``pattern``) for…
spread_study                       The step gap of Table 4's PD (or ``controller``) for each spread scale and step…

Unit readings (eq. 12)
----------------------
UNIT_READINGS                      Units in which Table 4's controllers might read the position.
unit_reading_study                 Table 4's loops when the controller reads the position in each unit of…
method_study                       Each discretisation of Table 4's PID and PD, with the loop it gives on eq. 12…
"""

from .drive import DriveParams, DriveResult, simulate_drive
from .evaluation import PatternStudy, evaluate_controllers, itae, pattern_signal, ranking, relative_error
from .pid import (
    PID_METHODS,
    LoopResult,
    PIDGains,
    closed_loop,
    critically_damped_settling_factor,
    difference_equation,
    loop_metrics,
    paper_controllers,
    paper_gains,
    paper_settling_targets,
    pid_tf,
    settling_time,
)
from .synchronisation import SyncResult, spread_study, synchronisation_study
from .transmission import Transmission, reflected_dynamics
from .tuning import OutOfReach, critically_damped_derivative, pi_settling_bound, tune_controller
from .unit_readings import UNIT_READINGS, method_study, unit_reading_study

__all__ = [
    "PID_METHODS", "PIDGains", "LoopResult", "pid_tf", "paper_gains", "paper_controllers", "paper_settling_targets",
    "closed_loop", "difference_equation", "loop_metrics", "settling_time", "critically_damped_settling_factor",
    "OutOfReach", "tune_controller", "pi_settling_bound", "critically_damped_derivative", "DriveParams",
    "DriveResult", "simulate_drive", "Transmission", "reflected_dynamics", "PatternStudy",
    "pattern_signal", "itae", "relative_error", "evaluate_controllers", "ranking", "SyncResult",
    "synchronisation_study", "spread_study", "UNIT_READINGS", "unit_reading_study",
    "method_study",
]
