"""The paper's three test moves, where we place them, and the deviation from a straight path (paper §4).

The paper gives the moves' lengths (200 mm horizontal, 100 mm + 100 mm
diagonal, 200 mm vertical) but neither their start points nor their
durations. We place each so that its midpoint is the centre of the robot's
desired workspace (Table 1's 0.9 m × 0.3 m of effector centres,
:meth:`cdpr.Robot.desired_workspace`), which lies on the axis of symmetry
x = W/2 (:func:`paper_moves`): the horizontal move at the workspace's mid
height from x = W/2 - 0.1 m to W/2 + 0.1 m, the diagonal one up and to the
right through the centre, the vertical one upwards through it. Each takes
:attr:`Move.DURATION` = 2 s (peak speed 0.19 m/s, close to the paper's
20 cm/s design speed, §3.1) and is followed by 3 s of settling (:attr:`cdpr.motion.MoveResult.settle`).

Deviation
---------
The *deviation* of a sample is its distance from the desired path, the
straight segment from ``start`` to ``end`` (m), whatever the time
(:func:`path_distance`). The paper reports a largest deviation of 3 % on the
200 mm horizontal move but does not define it; the definition here is ours:
the largest deviation over the move and the settling that follows, divided
by the move's length.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import non_negative, real_array
from ..model.robot import Robot
from ..model.statics import GRAVITY, cable_tensions
from ..model.trajectory import straight_path
from ..paper import PAPER
from ..sizing.inputs import table1_robot
from ..units import m_to_mm

__all__ = ["Move", "paper_moves", "path_distance"]

#: Time simulated after the move ends (s), for the motors to settle: :func:`cdpr.simulate_move`'s default.
_SETTLE_TIME = 3.0


@dataclass(frozen=True)
class Move:
    """A straight Cartesian move of the effector centre.

    Attributes
    ----------
    name : str
        Its name ("horizontal", ...).
    start, end : tuple of float
        (x, y) in frame coordinates (m).
    DURATION : float
        Duration of each of the paper's moves (s): our choice, the paper gives none.
    """

    DURATION: ClassVar[float] = 2.0

    name: str
    start: tuple[float, float]
    end: tuple[float, float]

    @property
    def length(self) -> float:
        """Distance from start to end (m)."""
        return math.dist(self.start, self.end)

    @property
    def title(self) -> str:
        """Its name and its x and y travel in mm, e.g. "Diagonal move of 100 mm + 100 mm"."""
        travel = [f"{round(m_to_mm(abs(e - s)))} mm" for s, e in zip(self.start, self.end, strict=True)
                  if round(m_to_mm(abs(e - s)))]
        return f"{self.name.capitalize()} move of {' + '.join(travel) or '0 mm'}"

    def percent(self, distance: ArrayLike) -> float | NDArray[np.float64]:
        """A distance (m) in % of the move's length: how the paper's 3 % and every deviation of the book are given.

        Parameters
        ----------
        distance : array_like
            Distances (m), e.g. a largest deviation (:func:`path_distance`) or an end-point error.

        Examples
        --------
        The paper's 3 % of its 200 mm horizontal move:

        >>> Move("horizontal", (0.6, 0.3), (0.8, 0.3)).percent(0.006)
        3.0
        """
        return _percent_of_length(distance, self.length)


def _workspace_centre(robot: Robot) -> tuple[float, float]:
    """Centre (x, y) (m) of ``robot``'s desired workspace of Table 1's size (0.9 m × 0.3 m), the moves' midpoint."""
    return robot.desired_centre(PAPER.value("sizing_input.workspace_length"),
                                PAPER.value("sizing_input.workspace_height"))


def paper_moves(robot: Robot | None = None, mass: float | None = None,
                min_tension_factor: float | None = None) -> dict[str, Move]:
    """The paper's three test moves placed in ``robot``'s frame (see the module's docstring).

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    mass, min_tension_factor : float, optional
        Table 1's payload and minimum-tension factor by default: every point
        of each move is checked to keep at least ``f·m·g`` per side.

    Returns
    -------
    dict
        ``{"horizontal", "diagonal", "vertical"}`` → :class:`Move`.

    Raises
    ------
    ValueError
        If a move leaves the feasible workspace of ``robot``.
    """
    robot = robot or table1_robot()
    mass = Robot.payload_mass(mass)
    f = non_negative("min_tension_factor", PAPER.value("sizing_input.min_tension_factor")
                     if min_tension_factor is None else min_tension_factor)
    cx, cy = _workspace_centre(robot)
    moves = {}
    for name in ("horizontal", "diagonal", "vertical"):
        geom = PAPER.value(f"trajectories.{name}")
        dx, dy = geom["dx"], geom["dy"]
        move = Move(name, (cx - 0.5 * dx, cy - 0.5 * dy), (cx + 0.5 * dx, cy + 0.5 * dy))
        (x, y), _, _ = straight_path(move.start, move.end, 1.0, np.linspace(0.0, 1.0, 51))
        t_min = np.minimum(*cable_tensions(robot, x, y, mass)).min()
        if not t_min >= f * mass * GRAVITY:
            raise ValueError(f"the {name} move leaves the feasible workspace of {robot}: tension falls to "
                             f"{t_min:.4g} N < f·m·g = {f * mass * GRAVITY:.4g} N")
        moves[name] = move
    return moves


def path_distance(x: ArrayLike, y: ArrayLike, start: ArrayLike, end: ArrayLike) -> NDArray[np.float64]:
    """Distance (m) of points (x, y) from the segment ``start``–``end``: the deviation from a straight path.

    Parameters
    ----------
    x, y : array_like
        Points (m); broadcast together.
    start, end : (float, float)
        The segment's ends (m).

    Returns
    -------
    ndarray
        Distances (m), the shape of ``x`` and ``y`` broadcast.

    Examples
    --------
    From the segment (0, 0)–(1, 0): a point above its middle, one beyond its end (3-4-5):

    >>> import cdpr
    >>> from cdpr.motion import path_distance
    >>> path_distance([0.5, 4.0], [0.2, 4.0], (0.0, 0.0), (1.0, 0.0)).tolist()
    [0.2, 5.0]
    """
    p = np.stack([np.asarray(x, dtype=float), np.asarray(y, dtype=float)], axis=-1)
    a = np.asarray(start, dtype=float)
    ab = np.asarray(end, dtype=float) - a
    s = np.clip(((p - a) @ ab) / (ab @ ab), 0.0, 1.0)
    return np.linalg.norm(p - (a + s[..., None] * ab), axis=-1)


def _percent_of_length(distance: ArrayLike, length: ArrayLike) -> float | NDArray[np.float64]:
    """A distance (m) in % of a move's length (m, > 0; broadcast): :meth:`Move.percent` for any lengths."""
    share = 100.0 * np.asarray(distance, dtype=float) / real_array("length", length, lo=0.0, lo_open=True, unit="m")
    return float(share) if share.ndim == 0 else share
