"""Studies on the simulated moves: the motors' time gap and the cables' stretch (paper §4).

:func:`gap_study` simulates every move at a range of time gaps between the
two motors (§3.3.4's step gap as a time gap, see :mod:`cdpr.motion.simulation`),
:func:`gap_for_deviation` finds the gap that gives a deviation, and
:func:`stretch_share` sets the deviation the cables' stretch adds beside the
drives' own (:mod:`cdpr.model.elasticity`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq

from .._validate import positive
from ..model.elasticity import CableParams, stretch_map
from ..model.robot import Robot
from ..paper import PAPER
from ..sizing.inputs import table1_robot
from .moves import Move, _percent_of_length, paper_moves, path_distance
from .simulation import MoveResult, simulate_move

__all__ = ["GapStudy", "gap_study", "gap_for_deviation", "StretchShare", "stretch_share"]


@dataclass(frozen=True)
class GapStudy:
    """Largest deviation of each move against the motors' time gap.

    Attributes
    ----------
    gaps : ndarray, shape (k,)
        Time gaps of the right motor behind the left (s).
    names : tuple of str
        The moves.
    lengths : ndarray, shape (m,)
        Their lengths (m).
    max_deviation : ndarray, shape (m, k)
        Largest distance from the desired path (m).
    """

    gaps: np.ndarray
    names: tuple[str, ...]
    lengths: np.ndarray
    max_deviation: np.ndarray

    @property
    def max_deviation_percent(self) -> np.ndarray:
        """In % of each move's length, shape (m, k)."""
        return np.asarray(_percent_of_length(self.max_deviation, self.lengths[:, None]))

    def of(self, name: str) -> np.ndarray:
        """Row of ``max_deviation`` (m) for one move.

        Parameters
        ----------
        name : str
            One of :attr:`names`.
        """
        return self.max_deviation[self.names.index(name)]

    def _line(self) -> np.ndarray:
        """Least-squares straight line through each move's deviations: (slope, intercept) × move, shape (2, m)."""
        if self.gaps.size < 2:
            raise ValueError(f"a straight line needs at least 2 gaps, the sweep has {self.gaps.size}")
        return np.polyfit(self.gaps, self.max_deviation.T, 1)

    @property
    def slopes(self) -> np.ndarray:
        """Slope of the least-squares straight line through each move's deviations, m per s of gap, shape (m,)."""
        return self._line()[0]

    @property
    def linear_residual(self) -> np.ndarray:
        """Largest distance of each move's deviations from that straight line (m), shape (m,)."""
        slope, intercept = self._line()
        return np.abs(self.max_deviation - (slope[:, None] * self.gaps + intercept[:, None])).max(axis=1)


def gap_study(robot: Robot | None = None, gaps: ArrayLike | None = None, moves: dict[str, Move] | None = None,
              **kwargs: Any) -> GapStudy:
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
    GapStudy
    """
    robot = robot or table1_robot()
    gaps = np.linspace(0.0, PAPER.value("synchronisation.max_step_gap"), 11) if gaps is None else gaps
    gaps = np.atleast_1d(np.asarray(gaps, dtype=float))
    moves = paper_moves(robot) if moves is None else moves
    dev = np.array([[simulate_move(robot, m.start, m.end, gap=g, **kwargs).max_deviation for g in gaps]
                    for m in moves.values()])
    return GapStudy(gaps, tuple(moves), np.array([m.length for m in moves.values()]), dev)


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



@dataclass(frozen=True)
class StretchShare:
    """How much of a move's deviation the cables' stretch adds.

    Attributes
    ----------
    drive : float
        Largest deviation of the simulated path (rigid cables) (m).
    stretch : float
        Largest deviation of the desired path displaced by the stretch alone (m).
    combined : float
        Largest deviation of the simulated path displaced by the stretch (m).
    displacement : float
        Largest stretch displacement along the desired path, in any
        direction, along the path included (m).
    length : float
        The move's length (m).
    stretched : ndarray, shape (2, n)
        The simulated path displaced by the stretch (m; encoders zeroed at its first point).
    stretched_deviation : ndarray, shape (n,)
        Per-sample distance of :attr:`stretched` from the desired path (m), whose largest is :attr:`combined`.
    """

    drive: float
    stretch: float
    combined: float
    displacement: float
    length: float
    stretched: np.ndarray
    stretched_deviation: np.ndarray

    @property
    def share(self) -> float:
        """``stretch / (stretch + drive)``: the stretch's part of the two error sources (0–1).

        0 when both are below 1 nm (round-off: nothing to share).
        """
        total = self.stretch + self.drive
        return 0.0 if total < 1e-9 else self.stretch / total

    @property
    def share_percent(self) -> float:
        """:attr:`share` in %."""
        return 100.0 * self.share

    @property
    def combined_percent(self) -> float:
        """:attr:`combined` in % of the move's length."""
        return float(_percent_of_length(self.combined, self.length))


def _stretch_from_start(robot: Robot, path: NDArray[np.float64], mass: float,
                        cable: CableParams) -> NDArray[np.float64]:
    """The cables' stretch displacement along ``path`` (m, shape (2, n)), relative to its first point: the
    encoders are zeroed with the effector at rest there, so only the change of the sag shows."""
    s = stretch_map(robot, mass, cable=cable, x=path[0], y=path[1])
    return np.stack([s.dx - s.dx[0], s.dy - s.dy[0]])


def stretch_share(robot: Robot, result: MoveResult, mass: float | None = None,
                  cable: CableParams | None = None) -> StretchShare:
    """Deviation from the cables' stretch along ``result``'s move (encoders zeroed at its start).

    Parameters
    ----------
    robot : Robot
        The robot ``result`` was simulated on.
    result : MoveResult
        A simulated move (:func:`cdpr.simulate_move`).
    mass : float, optional
        Effector plus payload (kg); defaults to Table 1's payload.
    cable : CableParams, optional
        The line; default ``cdpr.model.CableParams()``, the assumed nylon line.

    Returns
    -------
    StretchShare
    """
    mass, cable = Robot.payload_mass(mass), CableParams() if cable is None else cable

    def dev(p: NDArray[np.float64]) -> NDArray[np.float64]:
        return path_distance(p[0], p[1], result.start, result.end)

    sag = _stretch_from_start(robot, result.desired, mass, cable)
    combined = result.simulated + _stretch_from_start(robot, result.simulated, mass, cable)
    deviation = dev(combined)
    return StretchShare(result.max_deviation, float(dev(result.desired + sag).max()), float(deviation.max()),
                        float(np.hypot(*sag).max()), result.length, combined, deviation)
