"""How the loaded moves' errors depend on the move and the robot: placement, direction, duration, payload, P (ch. 4).

Chapter 4's loaded errors are those of three moves at one placement. Here
every move is one of eight directions — the paper's horizontal and
vertical 200 mm moves and its 100 mm + 100 mm diagonal, each way — with its
midpoint on a grid over the desired workspace, or at the workspace's centre
with one parameter changed (the duration, the payload or Table 4's P):
:func:`sensitivity_study`. Every move is loaded (Table 4's PD, degree reading)
and measured as in :class:`cdpr.motion.budget.MoveError`.

:meth:`cdpr.motion.MoveStudy.horizontal_above` answers, case by case, whether
the paper's "horizontal movements present more errors than vertical" holds
on the path deviation, on the end-point error or on both (both horizontal
moves above both vertical ones; a move that could not start is left out).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .._validate import integer, one_of, real_array
from ..control.pid import PIDGains, paper_gains, pid_tf
from ..model.robot import Robot
from ..paper import PAPER
from ..sizing.inputs import table1_robot
from ..units import PAPER_DT
from .budget import MoveError, MoveStudy
from .moves import Move, _workspace_centre
from .simulation import simulate_move

__all__ = ["sensitivity_study"]

#: Direction name → (dx, dy) travel (m): the paper's 200 mm horizontal and vertical moves and its
#: 100 mm + 100 mm diagonal, each way.
_MOVE_TRAVELS = {"right": (0.2, 0.0), "left": (-0.2, 0.0), "up": (0.0, 0.2), "down": (0.0, -0.2),
              "up-right": (0.1, 0.1), "down-left": (-0.1, -0.1), "up-left": (-0.1, 0.1), "down-right": (0.1, -0.1)}

def _move_through(midpoint: Sequence[float], direction: str) -> Move:
    """The move of the directions ``direction`` whose midpoint is ``midpoint``.

    Parameters
    ----------
    midpoint : (float, float)
        (x, y) (m).
    direction : str
        A key of the directions.
    """
    one_of("direction", direction, tuple(_MOVE_TRAVELS))
    (x, y), (dx, dy) = midpoint, _MOVE_TRAVELS[direction]
    return Move(direction, (x - 0.5 * dx, y - 0.5 * dy), (x + 0.5 * dx, y + 0.5 * dy))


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


def _placement_sensitivity(robot: Robot, nx: int = 5, ny: int = 3,
                           directions: Sequence[str] = tuple(_MOVE_TRAVELS)) -> MoveStudy:
    """Every direction with its midpoint on an ``nx`` × ``ny`` grid over the desired workspace, loaded.

    The grid keeps every move inside the desired workspace (Table 1's 0.9 m × 0.3 m, placed as
    :meth:`cdpr.Robot.desired_centre` places it): midpoints 0.1 m in from each edge.

    Parameters
    ----------
    robot : Robot
    nx, ny : int
        Grid points across and up, each >= 1 (1: the centre line).
    directions : tuple of str
        Keys of the directions.
    """
    nx, ny = integer("nx", nx, lo=1), integer("ny", ny, lo=1)
    x0, x1, y0, y1 = robot.desired_workspace(PAPER.value("sizing_input.workspace_length"),
                                             PAPER.value("sizing_input.workspace_height"))
    cx, cy = _workspace_centre(robot)
    margin = max(max(abs(dx), abs(dy)) for dx, dy in _MOVE_TRAVELS.values()) / 2
    xs = np.linspace(x0 + margin, x1 - margin, nx) if nx > 1 else np.array([cx])
    ys = np.linspace(y0 + margin, y1 - margin, ny) if ny > 1 else np.array([cy])
    dev, end = np.empty((len(directions), ny, nx)), np.empty((len(directions), ny, nx))
    for i, y in enumerate(ys):
        for j, x in enumerate(xs):
            dev[:, i, j], end[:, i, j] = _errors(robot, [_move_through((x, y), d) for d in directions])
    return MoveStudy(tuple(directions), dev, end, parameter="placement", x=xs, y=ys)


#: Parameters :func:`_parameter_sensitivity` varies: name → unit.
_PARAMETERS = {"duration": "s", "mass": "kg", "P": "× Table 4's P"}

#: The values chapter 4 varies each parameter over (and chapter 5 counts): name → values.
_VALUES = {"duration": (1.0, 2.0, 4.0, 8.0), "mass": (0.25, 0.5, 1.0, 1.25), "P": (0.5, 1.0, 2.0, 4.0, 8.0)}


def sensitivity_study(robot: Robot | None = None, nx: int = 5, ny: int = 3,
                      directions: Sequence[str] = tuple(_MOVE_TRAVELS)) -> dict[str, MoveStudy]:
    """Chapter 4's sensitivity cases, every direction loaded: ``"placements"``, the midpoints on an ``nx`` × ``ny``
    grid over the desired workspace, then the moves through its centre with the ``"duration"`` at 1, 2, 4 and 8 s,
    the ``"mass"`` (effector and payload) at 0.25, 0.5, 1 and 1.25 kg, and Table 4's ``"P"`` at 0.5, 1, 2, 4 and
    8 times (D and N kept).

    The grid keeps every move inside the desired workspace (Table 1's 0.9 m × 0.3 m, placed as
    :meth:`cdpr.Robot.desired_centre` places it): midpoints 0.1 m in from each edge.

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    nx, ny : int
        Grid points across and up, each >= 1 (1: the centre line).
    directions : tuple of str
        Of :attr:`cdpr.motion.MoveStudy.moves`.

    Returns
    -------
    dict
        ``"placements"`` and each parameter's name → :class:`cdpr.motion.MoveStudy`.
    """
    robot = robot or table1_robot()
    return {"placements": _placement_sensitivity(robot, nx, ny, directions),
            **{name: _parameter_sensitivity(name, values, robot, directions) for name, values in _VALUES.items()}}


def _parameter_sensitivity(parameter: str, values: ArrayLike, robot: Robot | None = None,
                           directions: Sequence[str] = tuple(_MOVE_TRAVELS)) -> MoveStudy:
    """Every direction through the desired workspace's centre, loaded, with one parameter at each value.

    Parameters
    ----------
    parameter : str
        The move's ``"duration"`` (s), the effector's ``"mass"`` with its
        payload (kg), or Table 4's ``"P"`` as a multiple (D and N kept).
    values : array_like
        The values, each > 0.
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    directions : tuple of str
        Keys of the directions.

    Returns
    -------
    MoveStudy
        Errors of shape (n_directions, n_values).
    """
    one_of("parameter", parameter, tuple(_PARAMETERS))
    values = np.atleast_1d(real_array("values", values, lo=0.0, lo_open=True))
    robot = robot or table1_robot()
    moves = [_move_through(_workspace_centre(robot), d) for d in directions]
    dev, end = np.empty((len(directions), values.size)), np.empty((len(directions), values.size))
    for k, v in enumerate(values.tolist()):
        dev[:, k], end[:, k] = _errors(robot, moves, **_setting(parameter, v))
    return MoveStudy(tuple(directions), dev, end, parameter=parameter, values=values)


def _setting(parameter: str, value: float) -> dict:
    """:func:`cdpr.simulate_move`'s keyword arguments for one value of one of the parameters."""
    if parameter == "P":
        pd = paper_gains()["PD"]
        return {"controller": pid_tf(PIDGains(P=value * pd.P, I=0.0, D=pd.D, N=pd.N), PAPER_DT)}
    return {parameter: value}
