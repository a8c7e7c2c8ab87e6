"""The inputs of the paper's sizing program (Table 1) and their validation: :class:`SizingInput`.

The computation that turns them into Table 2 is :func:`cdpr.size_actuators` (:mod:`cdpr.sizing`, whose
docstring describes the two named readings, :data:`SIZING_READINGS`, of the paper's program).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import one_of, real
from ..model.kinematics import inverse_jacobian
from ..model.robot import Robot
from ..model.trajectory import straight_path
from ..paper import PAPER

__all__ = ["SIZING_READINGS", "SizingInput", "table1_robot", "table1_move"]

#: The named readings of the paper's sizing program (:attr:`SizingInput.reading`), the paper's first.
SIZING_READINGS = ("paper", "corrected")
# Per reading: placement of the desired workspace (cdpr.Robot.PLACEMENTS) and the J⁻¹ of eq. 8.
_READING_MODEL: dict[str, tuple[str, Callable[[Robot, ArrayLike, ArrayLike], NDArray[np.float64]]]] = {
    "paper": ("floor-line", partial(inverse_jacobian, printed=True)), "corrected": ("inside", inverse_jacobian)}


def _table1(name: str) -> float:
    return float(PAPER.value(f"sizing_input.{name}"))


@dataclass(frozen=True)
class SizingInput:
    """The inputs of the paper's sizing program (Table 1), in SI units.

    Defaults are Table 1's values (read from :data:`cdpr.PAPER`).

    Parameters
    ----------
    workspace_length, workspace_height : float
        Desired workspace of effector centres, horizontal and vertical (m), > 0.
    effector_width, effector_height : float
        The effector (m), > 0.
    payload : float
        Mass moved (kg), > 0.
    dimension_factor : float
        k > 1: the frame is k times the desired workspace.
    min_tension_factor : float
        f ≥ 0: each side must keep at least ``f·payload·g`` of tension (N).
    pulley_radius : float
        Drum radius r (m), > 0.
    x_initial, x_final : float
        Move's start and end, horizontal, in desired-workspace coordinates
        (m), in ``[0, workspace_length]``.
    y_initial, y_final : float
        The same, vertical (m), in ``[0, workspace_height]``.
    move_time : float
        Duration of the move (s), > 0.
    reading : {"paper", "corrected"}
        How the paper's program is read (:mod:`cdpr.sizing`'s docstring): ``"paper"``
        (default) puts the desired workspace's lowest centres at y = 0 and
        uses eq. 8 as printed; ``"corrected"`` puts them at y = h/2 and uses
        the derived eq. 8. The frame is the same under both.

    Raises
    ------
    TypeError
        Naming the first parameter that is not a real number (or, for ``reading``, a string).
    ValueError
        Naming the first parameter outside its range.
    """

    workspace_length: float = _table1("workspace_length")
    workspace_height: float = _table1("workspace_height")
    effector_width: float = _table1("effector_width")
    effector_height: float = _table1("effector_height")
    payload: float = _table1("payload")
    dimension_factor: float = _table1("dimension_factor")
    min_tension_factor: float = _table1("min_tension_factor")
    pulley_radius: float = _table1("pulley_radius")
    x_initial: float = _table1("x_initial")
    x_final: float = _table1("x_final")
    y_initial: float = _table1("y_initial")
    y_final: float = _table1("y_final")
    move_time: float = _table1("move_time")
    reading: str = "paper"

    def __post_init__(self) -> None:
        one_of("reading", self.reading, SIZING_READINGS)
        for name in ("workspace_length", "workspace_height", "effector_width", "effector_height",
                     "pulley_radius"):
            real(name, getattr(self, name), lo=0.0, lo_open=True, unit="m")
        real("payload", self.payload, lo=0.0, lo_open=True, unit="kg")
        real("dimension_factor", self.dimension_factor, lo=1.0, lo_open=True)
        real("min_tension_factor", self.min_tension_factor, lo=0.0)
        real("move_time", self.move_time, lo=0.0, lo_open=True, unit="s")
        for name in ("x_initial", "x_final"):
            real(name, getattr(self, name), lo=0.0, hi=self.workspace_length, unit="m")
        for name in ("y_initial", "y_final"):
            real(name, getattr(self, name), lo=0.0, hi=self.workspace_height, unit="m")
        self.robot()  # the frame must hold the desired workspace: dimension_factor > min_dimension_factor

    @property
    def min_dimension_factor(self) -> float:
        """Smallest k (exclusive) that keeps the effector's corners strictly
        between and below the pulleys over the whole desired workspace:
        ``k > 1 + w/length`` and ``k > 1 + h/height``
        (:meth:`cdpr.Robot.min_dimension_factor`). The frame is the same
        under both readings, so is this bound (for the ``"paper"`` placement
        it is a little stricter than the geometry needs)."""
        return Robot.min_dimension_factor(self.workspace_length, self.workspace_height, self.effector_width,
                                    self.effector_height)

    @property
    def move_speed(self) -> float:
        """Mean effector speed of the move, its straight length over :attr:`move_time` (m/s): Table 1's
        "20 cm/s"."""
        return math.hypot(self.x_final - self.x_initial, self.y_final - self.y_initial) / self.move_time

    def robot(self) -> Robot:
        """The frame the program chooses (:meth:`cdpr.Robot.from_workspace`)."""
        return Robot.from_workspace(self.workspace_length, self.workspace_height, self.effector_width,
                                    self.effector_height, self.dimension_factor, self.pulley_radius)

    @property
    def placement(self) -> str:
        """Where the desired workspace sits under :attr:`reading` (:attr:`cdpr.Robot.PLACEMENTS`)."""
        return _READING_MODEL[self.reading][0]

    def speed_jacobian(self, robot: Robot, x: ArrayLike, y: ArrayLike) -> NDArray[np.float64]:
        """The reading's J⁻¹ of eq. 8 at (x, y) (rad/m): printed (``"paper"``) or derived.

        Parameters
        ----------
        robot : Robot
            The frame (:meth:`robot`).
        x, y : array_like
            Effector centre (m), frame coordinates.
        """
        return _READING_MODEL[self.reading][1](robot, x, y)

    def bounds(self, robot: Robot | None = None) -> tuple[float, float, float, float]:
        """Desired workspace ``(x_min, x_max, y_min, y_max)`` in frame coordinates (m), placed as the reading says.

        Parameters
        ----------
        robot : Robot, optional
            The frame; default :meth:`robot`.
        """
        robot = robot or self.robot()
        return robot.desired_workspace(self.workspace_length, self.workspace_height, self.placement)

    def move(self, robot: Robot | None = None, placement: str | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Move's start and end points ``(p0, p1)`` in frame coordinates (m), shape (2,) each: with the defaults,
        Table 1's move (:func:`table1_move` samples it).

        Parameters
        ----------
        robot : Robot, optional
            The frame; default :meth:`robot`.
        placement : {"inside", "floor-line"}, optional
            Where the desired workspace sits (:attr:`cdpr.Robot.PLACEMENTS`); default the reading's
            (:attr:`placement`): "floor-line" under ``"paper"``, h/2 lower than "inside".
        """
        robot = robot or self.robot()
        placement = self.placement if placement is None else str(one_of("placement", placement, Robot.PLACEMENTS))
        size = self.workspace_length, self.workspace_height, placement
        return (np.array(robot.desired_to_frame(self.x_initial, self.y_initial, *size)),
                np.array(robot.desired_to_frame(self.x_final, self.y_final, *size)))

    def move_clearance(self, robot: Robot | None = None) -> float:
        """Height of the effector's bottom edge above the frame's floor y = 0 at the move's lowest point (m).

        ``min(y0, y1) - h/2`` in frame coordinates: > 0 when the move keeps the effector off the floor line.

        Parameters
        ----------
        robot : Robot, optional
            The frame; default :meth:`robot`.
        """
        p0, p1 = self.move(robot)
        return float(min(p0[1], p1[1]) - 0.5 * self.effector_height)


def table1_robot() -> Robot:
    """The paper's robot: the frame the sizing program chooses for Table 1's inputs, ``SizingInput().robot()``
    (:meth:`Robot.from_workspace`: W = 1.42 × 0.9 m, H = 1.42 × 0.3 m)."""
    return SizingInput().robot()


def table1_move(robot: Robot, t: ArrayLike, placement: str, time_law: str = "constant",
                ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """The paper's Table 1 move (X 0.45 → 0.45 m, Y 0.3 → 0.1 m in 1 s) in ``robot``'s frame, sampled at ``t``.

    Reading: Table 1's X and Y are in the *desired workspace's* frame
    (origin at its bottom-left corner; X = 0.45 m is the middle of the
    0.9 m workspace), mapped with :meth:`Robot.desired_to_frame` (the ends of
    ``SizingInput().move(robot, placement)``). For the Table 1 robot that is a
    vertical move down the centreline x = W/2.

    Parameters
    ----------
    robot : Robot
    t : array_like
        Times (s).
    placement : {"inside", "floor-line"}
        Where the desired workspace sits (:attr:`cdpr.Robot.PLACEMENTS`): "inside" (its lowest centres at y = h/2,
        the corrected reading's) or "floor-line" (at y = 0, the paper reading's); named in every call.
    time_law : {"constant", "quintic"}
        See :func:`cdpr.model.straight_path`.

    Returns
    -------
    x, y, vx, vy : ndarray
        Position (m) and velocity (m/s) at ``t``.
    """
    inp = SizingInput()
    p0, p1 = inp.move(robot, placement)
    pos, vel, _ = straight_path((float(p0[0]), float(p0[1])), (float(p1[0]), float(p1[1])), inp.move_time, t,
                                time_law)
    return pos[0], pos[1], vel[0], vel[1]
