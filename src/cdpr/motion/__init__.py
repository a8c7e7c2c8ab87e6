"""Cartesian moves (paper §4): the test moves, their simulation through the drives, studies of the time gap
and stretch, the payload's effects, the error budget, the sag, what could hold the load, back-driving gears,
the prototype's hypotheses and the sensitivity of the loaded errors.

The test moves (§4, Figs 18–20)
-------------------------------
MOVE_DURATION           Duration of each of the paper's moves (s): our choice, the paper gives none.
SETTLE_TIME             Time simulated after the move ends (s), for the motors to settle.
Move                    A straight Cartesian move of the effector centre.
workspace_centre        Centre (x, y) (m) of ``robot``'s desired workspace of Table 1's size (0.9 m × 0.3 m), the…
paper_moves             The paper's three test moves placed in ``robot``'s frame (see the module's docstring).
describe_move           A title for ``move``.
path_distance           Distance (m) of points (x, y) from the segment ``start``–``end``.
percent_of_length       A distance (m) in % of a move's length (m).

Moves simulated (§4, Figs 22–24)
--------------------------------
MoveResult              One simulated move, sampled at the drive's instants.
simulate_move           Simulate a straight move of the effector (fifth-order time law by default) through the two…
simulate_paper_moves    simulate_move for each of cdpr.paper_moves.
MOVE_ARRIVALS           The start histories simulate_move names (its ``arrival``; see the module's docstring).

Studies on the moves (§4)
-------------------------
GapSweep                Largest deviation of each move against the motors' time gap.
gap_sweep               Simulate every move at every time gap between the motors.
gap_for_deviation       The motors' time gap (s) at which ``move`` deviates by ``percent`` % of its length.
stretched_path          ``path`` displaced by the cables' stretch under ``mass`` (encoders zeroed at its first…
StretchShare            How much of a move's deviation the cables' stretch adds.
stretch_share           Deviation from the cables' stretch along ``result``'s move (encoders zeroed at its start).

The payload's effects and the error budget (§4, ours)
-----------------------------------------------------
MoveError               One move's two errors, in % of its length.
move_errors             MoveError of each of cdpr.paper_moves.
Effect                  One force or effect on the drums or the effector, sized on each move.
load_effects            Every force and effect on the drums and the effector, sized on the paper's three moves (2…
drum_load_range         Smallest and largest static drum load (tension × radius, both drums) along each of…
MoveCase                One case of a study on the paper's moves, a row of its table: the moves' errors under it.
error_budget            Every error term we model, each alone on each move, then all together.

The payload's sag under each unit reading (§4, ours)
----------------------------------------------------
SAG_READINGS            Readings of eqs. 11–12 with plant and controller in one position unit, by name → the key…
EFFECTOR_ALONE          Assumed masses of the effector alone, without the payload (kg), for the case that the…
COUNTS_ON_DEGREES       sag_study's consistent mix.
pd_offsets              Closed-form PD offset ``load / P`` along each move's desired path.
sag_study               Every reading of SAG_READINGS × every Table 4 controller, the moves loaded, then the mix…

What could hold the load (§4, ours)
-----------------------------------
thread_friction_needed  Friction coefficient that makes a drum self-holding on a fixed threaded shaft.
Mechanisms              What each mechanism would need to keep the loaded moves within the paper's 3 % (PD, degree…
mechanism_study         Mechanisms for the Table 1 robot, its payload, Table 4's PD and the degree reading.

Back-driving gears (§4, ours)
-----------------------------
reversed_moves          The paper's three moves (lifting or level) and the same three run backwards (lowering or…
transmission_gears      The gears of transmission_study, by name.
transmission_study      Every move of reversed_moves loaded through each gear (Table 4's PD, degree reading).

What the prototype would have needed (§4–5)
-------------------------------------------
PrototypeHypothesis     One way the prototype could have differed from the loaded model, and what it needs for the…
paper_hypotheses        What the prototype would have had to differ in for the three loaded moves to stay within 3…

Sensitivity of the loaded errors (§4, ours)
-------------------------------------------
MOVE_TRAVELS            Direction name → (dx, dy) travel (m).
MEASURES                The measures Sensitivity.horizontal_above compares.
move_through            The move of MOVE_TRAVELS ``direction`` whose midpoint is ``midpoint``.
Sensitivity             Loaded errors of every direction over a set of cases (placements or parameter values).
placement_sensitivity   Every direction with its midpoint on an ``nx`` × ``ny`` grid over the desired workspace,…
SENSITIVITY_PARAMETERS  Parameters parameter_sensitivity varies: name → unit.
parameter_sensitivity   Every direction through the desired workspace's centre, loaded, with one parameter at each…
SENSITIVITY_VALUES      The values chapter 4 varies each of SENSITIVITY_PARAMETERS over (and chapter 5 counts).
sensitivity_study       Chapter 4's sensitivity cases.
"""

from .backdriving import reversed_moves, transmission_gears, transmission_study
from .budget import Effect, MoveCase, MoveError, drum_load_range, error_budget, load_effects, move_errors
from .holding import Mechanisms, mechanism_study, thread_friction_needed
from .hypotheses import PrototypeHypothesis, paper_hypotheses
from .moves import (
    MOVE_DURATION,
    SETTLE_TIME,
    Move,
    describe_move,
    paper_moves,
    path_distance,
    percent_of_length,
    workspace_centre,
)
from .sag import COUNTS_ON_DEGREES, EFFECTOR_ALONE, SAG_READINGS, pd_offsets, sag_study
from .sensitivity import (
    MEASURES,
    MOVE_TRAVELS,
    SENSITIVITY_PARAMETERS,
    SENSITIVITY_VALUES,
    Sensitivity,
    move_through,
    parameter_sensitivity,
    placement_sensitivity,
    sensitivity_study,
)
from .simulation import MOVE_ARRIVALS, MoveResult, simulate_move, simulate_paper_moves
from .studies import GapSweep, StretchShare, gap_for_deviation, gap_sweep, stretch_share, stretched_path

__all__ = [
    "MOVE_DURATION", "SETTLE_TIME", "Move", "workspace_centre", "paper_moves", "describe_move", "path_distance",
    "percent_of_length", "MoveResult", "simulate_move", "simulate_paper_moves", "MOVE_ARRIVALS", "GapSweep",
    "gap_sweep", "gap_for_deviation", "stretched_path", "StretchShare", "stretch_share", "MoveError", "move_errors",
    "Effect", "load_effects", "drum_load_range", "MoveCase", "error_budget", "SAG_READINGS", "EFFECTOR_ALONE",
    "COUNTS_ON_DEGREES", "pd_offsets", "sag_study", "thread_friction_needed", "Mechanisms", "mechanism_study",
    "reversed_moves", "transmission_gears", "transmission_study", "PrototypeHypothesis", "paper_hypotheses",
    "MOVE_TRAVELS", "MEASURES", "move_through", "Sensitivity", "placement_sensitivity", "SENSITIVITY_PARAMETERS",
    "parameter_sensitivity", "SENSITIVITY_VALUES", "sensitivity_study",
]
