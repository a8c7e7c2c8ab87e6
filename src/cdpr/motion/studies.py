"""Studies on the simulated moves: the motors' time gap (paper §4).

:func:`gap_study` simulates every move at a range of time gaps between the
two motors (§3.3.4's step gap as a time gap, see :mod:`cdpr.motion.simulation`)
and :func:`gap_for_deviation` finds the gap that gives a deviation. (The
deviation the cables' stretch adds is :func:`cdpr.motion.stretch_share`'s.)
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import brentq

from .._validate import positive
from ..model.robot import Robot
from ..paper import PAPER
from ..sizing.inputs import table1_robot
from .budget import MoveStudy
from .moves import Move, paper_moves
from .simulation import simulate_move

__all__ = ["gap_study", "gap_for_deviation"]


def gap_study(robot: Robot | None = None, gaps: ArrayLike | None = None, moves: dict[str, Move] | None = None,
              **kwargs: Any) -> MoveStudy:
    """Simulate every move at every time gap between the motors.

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    gaps : array_like, optional
        Gaps (s); default 11 values from 0 to the paper's 0.2 s (§3.3.4).
    moves : dict, optional
        Defaults to :func:`cdpr.paper_moves`.
    **kwargs
        Passed to :func:`cdpr.simulate_move`.

    Returns
    -------
    MoveStudy
        ``parameter`` ``"gap"``, ``values`` the gaps (s): each move's largest deviation and end-point error (%) at
        each gap, the deviation in metres too (``max_deviation``), which :meth:`~MoveStudy.slopes` and
        :meth:`~MoveStudy.linear_residual` fit with a straight line.
    """
    robot = robot or table1_robot()
    gaps = np.linspace(0.0, PAPER.value("synchronisation.max_step_gap"), 11) if gaps is None else gaps
    gaps = np.atleast_1d(np.asarray(gaps, dtype=float))
    moves = paper_moves(robot) if moves is None else moves
    rows = [{n: simulate_move(robot, m.start, m.end, gap=g, **kwargs) for n, m in moves.items()} for g in gaps]
    return MoveStudy.of_results(rows, parameter="gap", values=gaps,
                                max_deviation=np.array([[row[n].max_deviation for row in rows] for n in moves]))


def gap_for_deviation(percent: float, move: Move | None = None, robot: Robot | None = None,
                      **kwargs: Any) -> float:
    """The motors' time gap (s) at which ``move`` deviates by ``percent`` % of its length.

    Solved with :func:`scipy.optimize.brentq` between 0 and the move's duration.

    Parameters
    ----------
    percent : float
        Largest deviation sought (% of the move's length).
    move : Move, optional
        Defaults to the paper's horizontal move (:func:`cdpr.paper_moves`).
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    **kwargs
        Passed to :func:`cdpr.simulate_move` (``duration`` included).

    Raises
    ------
    ValueError
        If ``percent`` is not reached by any gap in that range.
    """
    percent = positive("percent", percent, "%")
    robot = robot or table1_robot()
    move = move or paper_moves(robot)["horizontal"]
    duration = kwargs.pop("duration", Move.DURATION)

    def excess(gap: float) -> float:
        res = simulate_move(robot, move.start, move.end, duration, gap=gap, **kwargs)
        return res.max_deviation_percent - percent

    lo, hi = excess(0.0), excess(duration)
    if not lo < 0 < hi:
        raise ValueError(f"percent must lie between {lo + percent:.4g} and {hi + percent:.4g} % for the "
                         f"{move.name} move (gaps 0 to {duration} s), got {percent!r}")
    return float(brentq(excess, 0.0, duration, xtol=1e-4))


