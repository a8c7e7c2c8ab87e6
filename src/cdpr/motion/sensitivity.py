"""How the loaded moves' errors depend on the move and the robot: placement, direction, duration, payload, P (ch. 4).

Chapter 4's loaded errors are those of three moves at one placement. Here
every move is one of :data:`MOVE_TRAVELS` — the paper's horizontal and
vertical 200 mm moves and its 100 mm + 100 mm diagonal, each way — with its
midpoint on a grid over the desired workspace (:func:`placement_sensitivity`),
or at the workspace's centre with one parameter changed
(:func:`parameter_sensitivity`: the duration, the payload or Table 4's P).
Every move is loaded (Table 4's PD, degree reading) and measured as in
:class:`cdpr.motion.budget.MoveError`.

:meth:`Sensitivity.horizontal_above` answers, case by case, whether
the paper's "horizontal movements present more errors than vertical" holds
on the path deviation, on the end-point error or on both (both horizontal
moves above both vertical ones; a move that could not start is left out).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import integer, one_of, real_array
from ..control.pid import PIDGains, paper_gains, pid_tf
from ..model.robot import Robot
from ..paper import PAPER
from ..sizing.inputs import table1_robot
from ..units import PAPER_DT
from .budget import MoveError
from .moves import Move, workspace_centre
from .simulation import simulate_move

__all__ = [
    "MOVE_TRAVELS",
    "MEASURES",
    "move_through",
    "Sensitivity",
    "placement_sensitivity",
    "SENSITIVITY_PARAMETERS",
    "parameter_sensitivity",
    "SENSITIVITY_VALUES",
    "sensitivity_study",
]

#: Direction name → (dx, dy) travel (m): the paper's 200 mm horizontal and vertical moves and its
#: 100 mm + 100 mm diagonal, each way.
MOVE_TRAVELS = {"right": (0.2, 0.0), "left": (-0.2, 0.0), "up": (0.0, 0.2), "down": (0.0, -0.2),
              "up-right": (0.1, 0.1), "down-left": (-0.1, -0.1), "up-left": (-0.1, 0.1), "down-right": (0.1, -0.1)}

_HORIZONTAL, _VERTICAL = ("right", "left"), ("up", "down")

#: The measures :meth:`Sensitivity.horizontal_above` compares: path deviation, end-point error, or both.
MEASURES = ("deviation", "end", "both")


def move_through(midpoint: Sequence[float], direction: str) -> Move:
    """The move of :data:`MOVE_TRAVELS` ``direction`` whose midpoint is ``midpoint``.

    Parameters
    ----------
    midpoint : (float, float)
        (x, y) (m).
    direction : str
        A key of :data:`MOVE_TRAVELS`.
    """
    one_of("direction", direction, tuple(MOVE_TRAVELS))
    (x, y), (dx, dy) = midpoint, MOVE_TRAVELS[direction]
    return Move(direction, (x - 0.5 * dx, y - 0.5 * dy), (x + 0.5 * dx, y + 0.5 * dy))


@dataclass(frozen=True)
class Sensitivity:
    """Loaded errors of every direction over a set of cases (placements or parameter values).

    Attributes
    ----------
    directions : tuple of str
        Keys of :data:`MOVE_TRAVELS`.
    deviation, end : ndarray, shape (n_directions, ...)
        :class:`cdpr.motion.budget.MoveError`'s two errors (% of the move's length) per direction and case;
        NaN where the load at the start exceeds what the motor holds at full PWM (Table 3's stall torque).
    """

    directions: tuple[str, ...]
    deviation: np.ndarray
    end: np.ndarray

    def of(self, direction: str) -> MoveError:
        """The two errors (arrays over the cases) of one direction.

        Parameters
        ----------
        direction : str
            One of :attr:`directions`.
        """
        k = self.directions.index(direction)
        return MoveError(self.deviation[k], self.end[k])

    def _extreme(self, names: Iterable[str], largest: bool) -> list[NDArray[np.float64]]:
        """Deviation and end error of the group ``names``, per case: the largest (or smallest) of its moves that
        started, NaN where none did."""
        rows = [self.directions.index(n) for n in names]
        out = []
        for a in (self.deviation[rows], self.end[rows]):
            blank = np.isnan(a)
            filled = np.where(blank, -np.inf if largest else np.inf, a)
            out.append(np.where(blank.all(axis=0), np.nan, filled.max(axis=0) if largest else filled.min(axis=0)))
        return out

    def horizontal_above(self, measure: str = "both") -> np.ndarray:
        """Per case: every horizontal move errs more than every vertical one on ``measure``.

        One counting convention for every measure: a move that could not start (NaN, a blank in the maps)
        is left out of its group; a case with no horizontal or no vertical move that started counts as not
        above.

        Parameters
        ----------
        measure : {"deviation", "end", "both"}
            The path deviation, the end-point error, or both of them (:data:`MEASURES`).

        Returns
        -------
        ndarray of bool
            One per case.
        """
        one_of("measure", measure, MEASURES)
        h_dev, h_end = self._extreme(_HORIZONTAL, largest=False)
        v_dev, v_end = self._extreme(_VERTICAL, largest=True)
        dev, end = h_dev > v_dev, h_end > v_end
        return {"deviation": dev, "end": end, "both": dev & end}[measure]

    @property
    def horizontal_above_vertical(self) -> np.ndarray:
        """Per case: both horizontal moves err more than both vertical ones, in deviation *and* end error
        (:meth:`horizontal_above` ``("both")``, its convention for moves that could not start)."""
        return self.horizontal_above("both")

    @property
    def worst(self) -> np.ndarray:
        """Per case: the largest error of any direction and either measure (%), NaN where a move could not start."""
        return np.maximum(self.deviation, self.end).max(axis=0)


def _errors(robot: Robot, moves: Iterable[Move], **kwargs: Any) -> tuple[list[float], list[float]]:
    """Deviation and end error (%) of each move, loaded; NaN where the motors cannot hold the start."""
    dev, end = [], []
    for m in moves:
        try:
            e = MoveError.of(simulate_move(robot, m.start, m.end, **kwargs))
        except ValueError as err:
            if "initial_load" not in str(err):
                raise
            e = MoveError(math.nan, math.nan)
        dev.append(e.deviation)
        end.append(e.end)
    return dev, end


def placement_sensitivity(robot: Robot | None = None, nx: int = 5, ny: int = 3,
                          directions: Sequence[str] = tuple(MOVE_TRAVELS),
                          ) -> tuple[np.ndarray, np.ndarray, Sensitivity]:
    """Every direction with its midpoint on an ``nx`` × ``ny`` grid over the desired workspace, loaded.

    The grid keeps every move inside the desired workspace (Table 1's 0.9 m × 0.3 m, placed as
    :func:`cdpr.motion.workspace_centre` places it): midpoints 0.1 m in from each edge.

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    nx, ny : int
        Grid points across and up, each >= 1 (1: the centre line).
    directions : tuple of str
        Keys of :data:`MOVE_TRAVELS`.

    Returns
    -------
    x, y : ndarray, shape (nx,), (ny,)
        The midpoints' coordinates (m).
    sensitivity : Sensitivity
        Errors of shape (n_directions, ny, nx).
    """
    robot = robot or table1_robot()
    nx, ny = integer("nx", nx, lo=1), integer("ny", ny, lo=1)
    x0, x1, y0, y1 = robot.desired_workspace(PAPER.value("sizing_input.workspace_length"),
                                             PAPER.value("sizing_input.workspace_height"))
    cx, cy = workspace_centre(robot)
    margin = max(max(abs(dx), abs(dy)) for dx, dy in MOVE_TRAVELS.values()) / 2
    xs = np.linspace(x0 + margin, x1 - margin, nx) if nx > 1 else np.array([cx])
    ys = np.linspace(y0 + margin, y1 - margin, ny) if ny > 1 else np.array([cy])
    dev, end = np.empty((len(directions), ny, nx)), np.empty((len(directions), ny, nx))
    for i, y in enumerate(ys):
        for j, x in enumerate(xs):
            dev[:, i, j], end[:, i, j] = _errors(robot, [move_through((x, y), d) for d in directions])
    return xs, ys, Sensitivity(tuple(directions), dev, end)


#: Parameters :func:`parameter_sensitivity` varies: name → unit.
SENSITIVITY_PARAMETERS = {"duration": "s", "mass": "kg", "P": "× Table 4's P"}

#: The values chapter 4 varies each of :data:`SENSITIVITY_PARAMETERS` over (and chapter 5 counts): name → values.
SENSITIVITY_VALUES = {"duration": (1.0, 2.0, 4.0, 8.0), "mass": (0.25, 0.5, 1.0, 1.25), "P": (0.5, 1.0, 2.0, 4.0, 8.0)}


def sensitivity_study(robot: Robot | None = None) -> dict[str, Sensitivity]:
    """Chapter 4's sensitivity cases: ``"placements"`` (:func:`placement_sensitivity`'s default grid) and each of
    :data:`SENSITIVITY_VALUES` (:func:`parameter_sensitivity`), every direction.

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.

    Returns
    -------
    dict
        ``"placements"`` and each parameter's name → :class:`Sensitivity`.
    """
    robot = robot or table1_robot()
    return {"placements": placement_sensitivity(robot)[2],
            **{name: parameter_sensitivity(name, values, robot) for name, values in SENSITIVITY_VALUES.items()}}


def parameter_sensitivity(parameter: str, values: ArrayLike, robot: Robot | None = None,
                          directions: Sequence[str] = tuple(MOVE_TRAVELS)) -> Sensitivity:
    """Every direction through the desired workspace's centre, loaded, with one parameter at each value.

    Parameters
    ----------
    parameter : str
        A key of :data:`SENSITIVITY_PARAMETERS`: the move's ``"duration"`` (s), the effector's ``"mass"`` with its
        payload (kg), or Table 4's ``"P"`` as a multiple (D and N kept).
    values : array_like
        The values, each > 0.
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    directions : tuple of str
        Keys of :data:`MOVE_TRAVELS`.

    Returns
    -------
    Sensitivity
        Errors of shape (n_directions, n_values).
    """
    one_of("parameter", parameter, tuple(SENSITIVITY_PARAMETERS))
    values = np.atleast_1d(real_array("values", values, lo=0.0, lo_open=True))
    robot = robot or table1_robot()
    moves = [move_through(workspace_centre(robot), d) for d in directions]
    dev, end = np.empty((len(directions), values.size)), np.empty((len(directions), values.size))
    for k, v in enumerate(values.tolist()):
        dev[:, k], end[:, k] = _errors(robot, moves, **_setting(parameter, v))
    return Sensitivity(tuple(directions), dev, end)


def _setting(parameter: str, value: float) -> dict:
    """:func:`cdpr.simulate_move`'s keyword arguments for one value of one of :data:`SENSITIVITY_PARAMETERS`."""
    if parameter == "P":
        pd = paper_gains()["PD"]
        return {"controller": pid_tf(PIDGains(P=value * pd.P, I=0.0, D=pd.D, N=pd.N), PAPER_DT)}
    return {parameter: value}
