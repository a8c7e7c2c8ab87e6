"""What the payload does to the paper's moves: every effect on the drums sized, and the error budget (ch. 4–5).

The payload's weight reaches each motor as its side's tension times the drum
radius (:func:`cdpr.model.drum_load_torques`). This module computes, for chapters 4 and 5:

- :func:`load_effects`: every force and effect on the drums and the
  effector, sized on the paper's three moves;
- :func:`error_budget`: every error term we model, each on each move;
- :func:`move_errors`: the two errors (:class:`MoveError`) of each move, which
  both use, and so do :mod:`cdpr.motion.sag` (the load under each unit reading and
  controller), :mod:`cdpr.motion.holding` (what could hold it, what the prototype would have
  needed) and :mod:`cdpr.motion.backdriving`;
- :class:`MoveStudy`: a table of cases on the moves, each move's errors under each case.

"Within 3 %" is our reading of the paper's percentage (which it does not
define): the path deviation *and* the end-point error of each move at most
3 % of its length. Every result here is a property of the model: a
quantified hypothesis about the prototype, not a measurement of it.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any, ClassVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import one_of
from ..control.drive import DriveParams
from ..control.pid import paper_controllers
from ..control.transmission import Transmission
from ..identification.motor_model import paper_motor
from ..model.robot import Robot
from ..model.statics import GRAVITY, drum_load_torques
from ..model.trajectory import quintic_profile, straight_path
from ..paper import PAPER
from ..sizing.inputs import table1_robot
from ..units import m_to_mm
from .moves import Move, _percent_of_length, paper_moves
from .simulation import MoveResult, simulate_move, stretch_share

__all__ = [
    "MoveError",
    "move_errors",
    "load_effects",
    "MoveStudy",
    "error_budget",
]

@dataclass(frozen=True)
class MoveError:
    """One move's two errors, in % of its length.

    Attributes
    ----------
    deviation : float
        Largest distance from the desired path (:attr:`cdpr.motion.MoveResult.max_deviation_percent`).
    end : float
        Distance from the end point at the last sample (:attr:`cdpr.motion.MoveResult.final_error`).
    """

    deviation: float
    end: float

    @classmethod
    def of(cls, result: MoveResult) -> MoveError:
        """The two errors of a simulated move.

        Parameters
        ----------
        result : cdpr.motion.MoveResult
            The move.
        """
        return cls(result.max_deviation_percent, result.final_error_percent)

    @property
    def worst(self) -> float:
        """The larger of the two (%); per case where the errors are arrays over a study's cases."""
        return np.maximum(self.deviation, self.end)


def move_errors(robot: Robot | None = None, **kwargs: Any) -> dict[str, MoveError]:
    """:class:`MoveError` of each of :func:`cdpr.paper_moves`.

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    **kwargs
        Passed to :func:`cdpr.simulate_move`.
    """
    robot = robot or table1_robot()
    return {name: MoveError.of(simulate_move(robot, m.start, m.end, **kwargs))
            for name, m in paper_moves(robot).items()}


def _path(move: Move, n: int = 201) -> NDArray[np.float64]:
    """``n`` points (x, y) evenly along ``move``'s segment (m)."""
    return straight_path(move.start, move.end, 1.0, np.linspace(0.0, 1.0, n))[0]


def _load_range(robot: Robot, mass: float) -> dict[str, tuple[float, float]]:
    """Smallest and largest static drum load (tension × radius, both drums) along each of the paper's moves'
    desired paths (N·m): move name → ``(smallest, largest)``."""
    out = {}
    for name, m in paper_moves(robot).items():
        x, y = _path(m)
        tau = np.stack(drum_load_torques(robot, x, y, mass))
        out[name] = (float(tau.min()), float(tau.max()))
    return out


def load_effects(robot: Robot | None = None, mass: float | None = None) -> MoveStudy:
    """Every force and effect on the drums and the effector, sized on the paper's three moves (2 s, quintic).

    Sizes: the drum load from gravity (tension × radius, smallest and largest, N·m);
    the effector's ``m a`` against its weight; the identified drive inertia
    ``J q̈`` and the effector's ``m r²`` against ``J``; the change of the
    cable stretch across each move; one encoder count and one 10 ms sample
    as effector deviation (differences of simulated moves without load).

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    mass : float, optional
        Effector plus payload (kg); defaults to Table 1's payload.

    Returns
    -------
    MoveStudy
        One case per effect (``cases`` its name, ``measure``, ``modelled``, ``paper``), its sizes in ``sizes``, in
        table order, by key: ``"gravity"``, ``"effector_inertia"`` (m a), ``"drive_inertia"`` (J q̈),
        ``"effector_mass_at_drums"`` (m r²), ``"cable_stretch"``, ``"friction"``, ``"encoder_quantisation"``,
        ``"sampling"``; no errors.
    """
    robot = robot or table1_robot()
    mass = Robot.payload_mass(mass)
    moves = paper_moves(robot)
    load = _load_range(robot, mass)
    j = paper_motor().inertia()
    r = robot.pulley_radius
    accel = {n: quintic_profile(m.length, Move.DURATION).peak_acceleration for n, m in moves.items()}
    free = {n: simulate_move(robot, m.start, m.end, load=False) for n, m in moves.items()}
    exact = move_errors(robot, load=False, drive=DriveParams(encoder_ppr=None))
    fine = move_errors(robot, load=False, drive=DriveParams.linear(0.001), controller=paper_controllers(0.001)["PD"])
    sampled = move_errors(robot, load=False, drive=DriveParams.linear())
    peak_qdd = {n: float(np.abs(np.diff(res.q_reference, 2, axis=1)).max()) / res.t[1] ** 2 for n, res in free.items()}
    rows: dict[str, tuple[str, str, dict[str, Any], str, str]] = {  # key: (name, measure, sizes, modelled, paper)
        "gravity": ("gravity: tension × drum radius", "drum load, smallest–largest, N·m", load,
                    "yes: the load of cdpr.simulate_move", "Table 2's 1.3741 N·m is this torque (for the sizing); "
                    "its effect on tracking is not discussed"),
        "effector_inertia": ("effector inertia m·a", "peak m a / m g, %",
                             {n: 100 * a / GRAVITY for n, a in accel.items()},
                             "yes: m a of the desired path in the load", "§5 (dynamic effects, for the sizing)"),
        "drive_inertia": ("drive inertia J q̈ (rotor, gears, drum)", f"peak J q̈, N·m (J = {j:.3f} kg·m² from eq. 11)",
                          {n: j * q for n, q in peak_qdd.items()}, "yes: inside eq. 11's identified dynamics", "no"),
        "effector_mass_at_drums": ("effector mass at the drums m r²", "m r² / J, %",
                                   {n: 100 * mass * r * r / j for n in moves}, "yes: through the load's m a", "no"),
        "cable_stretch": ("cable stretch (assumed nylon line)", "change of sag across the path, mm",
                          {n: round(m_to_mm(stretch_share(robot, res, mass).stretch_alone), 9)
                           for n, res in free.items()},
                          "separately (cdpr.motion.stretch_share), rigid cables in the drives", "§4 (elongation)"),
        "friction": ("gear losses, friction, dead band", "unknown", {},
                     "no (lossless gear, zero dead band); see the mechanism study",
                     "no friction; §3.3.3 gear backlash, §5 drum-thread backlash"),
        "encoder_quantisation": ("encoder quantisation (0.080°)", "deviation change, % of length",
                                 {n: free[n].max_deviation_percent - exact[n].deviation for n in moves}, "yes",
                                 "§3.3.3"),
        "sampling": ("sampling and hold (10 ms)", "deviation change, % of length",
                     {n: sampled[n].deviation - fine[n].deviation for n in moves}, "yes", "no"),
    }
    names, measures, _, modelled, papers = (tuple(column) for column in zip(*rows.values(), strict=True))
    return MoveStudy(tuple(moves), cases=names, measure=measures, sizes={key: row[2] for key, row in rows.items()},
                     modelled=modelled, paper=papers)


@dataclass(frozen=True)
class MoveStudy:
    """A table of cases on a set of moves: each move's two errors (% of its length) under each case, or each
    effect's size on each move.

    The error budget (:func:`error_budget`), the time gaps (:func:`cdpr.motion.gap_study`), the sag under each
    reading (:func:`cdpr.motion.sag.sag_study`), the gears (:func:`cdpr.motion.backdriving.transmission_study`), the
    sensitivity cases (:func:`cdpr.motion.sensitivity_study`) and the payload's effects (:func:`load_effects`, sizes
    only) each give one (or one per table).

    Attributes
    ----------
    moves : tuple of str
        The moves, axis 0 of the errors: the paper's (``"horizontal"``, …), those run backwards (``"… back"``), or
        the sensitivity study's directions ("right", "left", "up", "down" (200 mm), "up-right", "down-left",
        "up-left", "down-right" (100 mm + 100 mm)).
    deviation, end : ndarray, shape (n_moves, n_cases) or (n_moves, ny, nx)
        :class:`MoveError`'s two errors (% of the move's length) per move and case; NaN where the load at the start
        exceeds what the motor holds at full PWM (Table 3's stall torque); empty for the effects (:attr:`sizes`).
    cases : tuple of str
        The cases as the table names them: the error term, the reading of eqs. 11–12, the gear; empty where the
        cases are a parameter's values.
    paper : tuple of str
        Where the paper names each case ("no" if nowhere, "—" for a combination); empty if the study does not say.
    controller : tuple of str
        The Table 4 controller ("PD", "PI" or "PID") of each case of the sag study; empty otherwise.
    arrival : tuple of str
        The drums' start history of each gear's case (those of :func:`cdpr.simulate_move`); empty otherwise.
    transmission : tuple of cdpr.control.Transmission
        The gear of each gear's case; empty otherwise.
    parameter : str
        What the cases vary: ``"placement"``, ``"duration"`` (s), ``"mass"`` (kg, effector and payload), ``"P"``
        (× Table 4's P), ``"gap"`` (s, the right motor behind the left) or ``"units per degree"`` (the plant's
        position unit, sag study); "" for named cases only.
    values : ndarray, shape (n_cases,)
        The parameter's value in each case; empty for placements and named cases.
    x, y : ndarray, shape (nx,), (ny,)
        The placements' midpoint coordinates (m; errors of shape (n_moves, ny, nx)); empty otherwise.
    max_deviation : ndarray, shape (n_moves, n_cases)
        :attr:`deviation` in metres, where the study fits it with a straight line (:meth:`slopes`,
        :func:`cdpr.motion.gap_study`); empty otherwise.
    measure : tuple of str
        What each effect's sizes are, with their unit (:func:`load_effects`); empty otherwise.
    sizes : dict
        Effect key → (move name → size: a number, or the ``(smallest, largest)`` pair of a range; empty if
        unknown), in the order of the cases (:func:`load_effects`); empty otherwise.
    modelled : tuple of str
        How (or whether) chapter 4's simulation includes each effect (:func:`load_effects`); empty otherwise.
    MEASURES : tuple of str
        The measures :meth:`horizontal_above` compares: path deviation, end-point error, or both.
    """

    MEASURES: ClassVar[tuple[str, ...]] = ("deviation", "end", "both")

    moves: tuple[str, ...]
    deviation: np.ndarray = field(default_factory=lambda: np.empty((0, 0)))
    end: np.ndarray = field(default_factory=lambda: np.empty((0, 0)))
    cases: tuple[str, ...] = ()
    paper: tuple[str, ...] = ()
    controller: tuple[str, ...] = ()
    arrival: tuple[str, ...] = ()
    transmission: tuple[Transmission, ...] = ()
    parameter: str = ""
    values: np.ndarray = field(default_factory=lambda: np.empty(0))
    x: np.ndarray = field(default_factory=lambda: np.empty(0))
    y: np.ndarray = field(default_factory=lambda: np.empty(0))
    max_deviation: np.ndarray = field(default_factory=lambda: np.empty((0, 0)))
    measure: tuple[str, ...] = ()
    sizes: dict[str, dict[str, Any]] = field(default_factory=dict)
    modelled: tuple[str, ...] = ()

    @classmethod
    def of_errors(cls, rows: Sequence[dict[str, MoveError]], **columns: Any) -> MoveStudy:
        """The study of one :class:`MoveError` per move and case.

        Parameters
        ----------
        rows : sequence of dict
            Per case, move name → its errors (every case with the same moves, in the same order).
        **columns
            The other fields (``cases``, ``paper``, …).
        """
        moves = tuple(rows[0])
        return cls(moves, np.array([[r[n].deviation for r in rows] for n in moves]),
                   np.array([[r[n].end for r in rows] for n in moves]), **columns)

    @classmethod
    def of_results(cls, rows: Sequence[dict[str, MoveResult]], **columns: Any) -> MoveStudy:
        """The study of one simulated move per move and case (:meth:`MoveError.of` of each).

        Parameters
        ----------
        rows : sequence of dict
            Per case, move name → its simulated move (every case with the same moves, in the same order).
        **columns
            The other fields (``cases``, ``parameter``, ``values``, …).
        """
        return cls.of_errors([{n: MoveError.of(r) for n, r in row.items()} for row in rows], **columns)

    def of(self, move: str) -> MoveError:
        """The two errors (arrays over the cases) of one move.

        Parameters
        ----------
        move : str
            One of :attr:`moves`.
        """
        k = self.moves.index(move)
        return MoveError(self.deviation[k], self.end[k])

    def errors(self, case: int) -> dict[str, MoveError]:
        """The errors of the case at position ``case``: move name → :class:`MoveError`.

        Parameters
        ----------
        case : int
            Its position among the cases (a study of shape (n_moves, n_cases)).
        """
        return {n: MoveError(float(self.deviation[k, case]), float(self.end[k, case]))
                for k, n in enumerate(self.moves)}

    def take(self, index: ArrayLike) -> MoveStudy:
        """The cases at ``index`` (integer positions or a mask over the cases), with their columns.

        Parameters
        ----------
        index : array_like of int or bool
            Over the cases (a study of shape (n_moves, n_cases)).
        """
        k = np.arange(self.deviation.shape[1])[np.asarray(index)]

        def pick(column: tuple) -> tuple:
            return tuple(column[i] for i in k) if column else ()

        return replace(self, deviation=self.deviation[:, k], end=self.end[:, k], cases=pick(self.cases),
                       paper=pick(self.paper), controller=pick(self.controller), arrival=pick(self.arrival),
                       transmission=pick(self.transmission), values=self.values[k] if self.values.size else self.values,
                       max_deviation=self.max_deviation[:, k] if self.max_deviation.size else self.max_deviation)

    def _line(self) -> np.ndarray:
        """Least-squares straight line through each move's :attr:`max_deviation` (m) against :attr:`values`:
        (slope, intercept) × move, shape (2, n_moves)."""
        if self.values.size < 2:
            raise ValueError(f"a straight line needs at least 2 values of {self.parameter or 'the parameter'}, the "
                             f"study has {self.values.size}")
        return np.polyfit(self.values, self.max_deviation.T, 1)

    @property
    def slopes(self) -> np.ndarray:
        """Slope of the least-squares straight line through each move's deviations in metres, m per unit of
        :attr:`parameter` (m per s of gap for :func:`cdpr.motion.gap_study`), shape (n_moves,)."""
        return self._line()[0]

    @property
    def linear_residual(self) -> np.ndarray:
        """Largest distance of each move's deviations (m) from that straight line (m), shape (n_moves,)."""
        slope, intercept = self._line()
        return np.abs(self.max_deviation - (slope[:, None] * self.values + intercept[:, None])).max(axis=1)

    def cell(self, case: int, move: str) -> float | str:
        """An effect's size on ``move`` as a table cell: the number, a range as "smallest–largest" (2 decimals),
        or "—" if unknown (:func:`load_effects`).

        Parameters
        ----------
        case : int
            The effect's position among the cases.
        move : str
            One of :attr:`moves`.
        """
        size = list(self.sizes.values())[case].get(move)
        if size is None:
            return "—"
        return f"{size[0]:.2f}–{size[1]:.2f}" if isinstance(size, tuple) else size

    @property
    def worst(self) -> np.ndarray:
        """Per case: the largest error of any move and either measure (%), NaN where a move could not start."""
        return np.maximum(self.deviation, self.end).max(axis=0)

    @property
    def within(self) -> np.ndarray:
        """Per case: whether every move stays within the paper's 3 % (deviation and end point)."""
        return self.worst <= PAPER.value("trajectories.max_deviation_percent")

    def _extreme(self, names: Iterable[str], largest: bool) -> list[NDArray[np.float64]]:
        """Deviation and end error of the group ``names``, per case: the largest (or smallest) of its moves that
        started, NaN where none did."""
        rows = [self.moves.index(n) for n in names]
        out = []
        for a in (self.deviation[rows], self.end[rows]):
            blank = np.isnan(a)
            filled = np.where(blank, -np.inf if largest else np.inf, a)
            out.append(np.where(blank.all(axis=0), np.nan, filled.max(axis=0) if largest else filled.min(axis=0)))
        return out

    def horizontal_above(self, measure: str = "both") -> np.ndarray:
        """Per case: every horizontal move ("right", "left") errs more than every vertical one ("up", "down") on
        ``measure``.

        One counting convention for every measure: a move that could not start (NaN, a blank in the maps)
        is left out of its group; a case with no horizontal or no vertical move that started counts as not
        above.

        Parameters
        ----------
        measure : {"deviation", "end", "both"}
            The path deviation, the end-point error, or both of them (:attr:`MEASURES`).

        Returns
        -------
        ndarray of bool
            One per case.
        """
        one_of("measure", measure, self.MEASURES)
        h_dev, h_end = self._extreme(("right", "left"), largest=False)
        v_dev, v_end = self._extreme(("up", "down"), largest=True)
        dev, end = h_dev > v_dev, h_end > v_end
        return {"deviation": dev, "end": end, "both": dev & end}[measure]

    @property
    def horizontal_above_vertical(self) -> np.ndarray:
        """Per case: both horizontal moves err more than both vertical ones, in deviation *and* end error
        (:meth:`horizontal_above` ``("both")``, its convention for moves that could not start)."""
        return self.horizontal_above("both")


def _stretched(robot: Robot, result: MoveResult | None, move: Move) -> MoveError:
    """Errors of ``result``'s simulated path (the desired path if None) displaced by the line's stretch."""
    if result is None:
        result = simulate_move(robot, move.start, move.end, ideal=True, settle=0.0)
    share = stretch_share(robot, result)
    return MoveError(share.max_stretched_deviation_percent,
                     float(_percent_of_length(math.dist(share.stretched[:, -1], move.end), move.length)))


def error_budget(robot: Robot | None = None) -> MoveStudy:
    """Every error term we model, each alone on each move, then all together.

    Terms alone: matched load-free drives (loop lag and the curved drum
    paths); the payload's load on the drums (PD, degree reading); the paper's
    0.2 s motor time gap (load-free); the stretch of the assumed nylon line
    (along the load-free path); discretisation (4480-count encoder and 10 ms
    sampling: the full drive against a linear one sampled at 1 ms). Then
    combined, each in one simulation: the load with the gap, the load with
    the stretch (along the loaded path), and all of them together.

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    """
    robot = robot or table1_robot()
    moves = paper_moves(robot)
    gap = PAPER.value("synchronisation.max_step_gap")
    free = {n: simulate_move(robot, m.start, m.end, load=False) for n, m in moves.items()}
    fine = move_errors(robot, load=False, drive=DriveParams.linear(0.001), controller=paper_controllers(0.001)["PD"])

    loaded = {n: simulate_move(robot, m.start, m.end) for n, m in moves.items()}
    together = {n: _stretched(robot, simulate_move(robot, m.start, m.end, gap=gap), m)
                for n, m in moves.items()}
    terms = [
        ("matched load-free drives (loop lag on curved drum paths)",
         {n: MoveError.of(r) for n, r in free.items()}, "no"),
        ("payload load on the drums (Table 4's PD, degree reading)",
         {n: MoveError.of(r) for n, r in loaded.items()},
         "its torque in Table 2, not its effect on tracking"),
        (f"motor time gap of {gap:g} s", move_errors(robot, load=False, gap=gap), "§3.3.4, §4"),
        ("cable stretch (assumed 0.5 mm nylon line)",
         {n: _stretched(robot, None, m) for n, m in moves.items()}, "§4 (elongation)"),
        ("discretisation (encoder counts, 10 ms sampling)",
         {n: MoveError(abs(free[n].max_deviation_percent - fine[n].deviation),
                       abs(free[n].final_error_percent - fine[n].end)) for n in moves},
         "§3.3.3 (encoder resolution)"),
        (f"load and the {gap:g} s gap", move_errors(robot, gap=gap), "—"),
        ("load and the stretch (along the loaded path)",
         {n: _stretched(robot, loaded[n], m) for n, m in moves.items()}, "—"),
        (f"all together (load, {gap:g} s gap, stretch, discretisation)", together, "—"),
    ]
    return MoveStudy.of_errors([errors for _, errors, _ in terms], cases=tuple(name for name, _, _ in terms),
                               paper=tuple(paper for _, _, paper in terms))
