"""Cartesian moves (paper §4): the test moves, their simulation through the drives and the cables' stretch,
studies of the time gap, the payload's effects, the error budget, the sag, what could hold the load, back-driving gears,
what the prototype would have needed and the sensitivity of the loaded errors.

The test moves (§4, Figs 18–20)
-------------------------------
Move                    A straight Cartesian move of the effector centre.
paper_moves             The paper's three test moves placed in ``robot``'s frame (see the module's docstring).
path_distance           Distance (m) of points (x, y) from the segment ``start``–``end``.

Moves simulated (§4, Figs 22–24)
--------------------------------
MoveResult              One simulated move, sampled at the drive's instants.
simulate_move           Simulate a straight move of the effector (fifth-order time law by default) through the two…
simulate_paper_moves    simulate_move for each of cdpr.paper_moves.
stretch_share           ``result`` with the deviation the cables' stretch adds along its move (encoders zeroed at i…

Studies on the moves (§4)
-------------------------
gap_study               Simulate every move at every time gap between the motors.
gap_for_deviation       The motors' time gap (s) at which ``move`` deviates by ``percent`` % of its length.

The payload's effects and the error budget (§4, ours)
-----------------------------------------------------
MoveError               One move's two errors, in % of its length.
move_errors             MoveError of each of cdpr.paper_moves.
load_effects            Every force and effect on the drums and the effector, sized on the paper's three moves (2…
MoveStudy               A table of cases on a set of moves: each move's two errors (% of its length) under each cas…
error_budget            Every error term we model, each alone on each move, then all together.

The payload's sag under each unit reading (§4, ours)
----------------------------------------------------
pd_offsets              Closed-form PD offset ``load / P`` along each move's desired path.
sag_study               The loaded moves under every reading of eqs. 11–12 × every Table 4 controller, then the mix…

What could hold the load, what the prototype would have needed (§4–5, ours)
---------------------------------------------------------------------------
HoldingStudy            What each mechanism would need to keep the loaded moves within the paper's 3 %, then what the…
holding_study           What could hold the load (Table 1 robot, payload, Table 4's PD, degree reading), then what the…

Back-driving gears (§4, ours)
-----------------------------
transmission_study      The paper's three moves and the same run backwards, loaded through each gear (Table 4's PD).

Sensitivity of the loaded errors (§4, ours)
-------------------------------------------
sensitivity_study       Chapter 4's sensitivity cases: placements, then the duration, the mass and Table 4's P varied.
"""

from .backdriving import transmission_study
from .budget import MoveError, MoveStudy, error_budget, load_effects, move_errors
from .holding import HoldingStudy, holding_study
from .moves import Move, paper_moves, path_distance
from .sag import pd_offsets, sag_study
from .sensitivity import sensitivity_study
from .simulation import MoveResult, simulate_move, simulate_paper_moves, stretch_share
from .studies import gap_for_deviation, gap_study

__all__ = [
    "Move", "paper_moves", "path_distance", "MoveResult",
    "simulate_move", "simulate_paper_moves", "stretch_share", "gap_study", "gap_for_deviation",
    "MoveError", "move_errors", "load_effects", "MoveStudy", "error_budget",
    "pd_offsets", "sag_study", "HoldingStudy",
    "holding_study", "transmission_study", "sensitivity_study",
]
