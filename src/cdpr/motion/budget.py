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
- :class:`MoveCase`: one case of such a study, a row of its table.

"Within 3 %" is our reading of the paper's percentage (which it does not
define): the path deviation *and* the end-point error of each move at most
3 % of its length. Every result here is a property of the model: a
quantified hypothesis about the prototype, not a measurement of it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..control.drive import DriveParams
from ..control.pid import paper_controllers
from ..control.transmission import Transmission
from ..identification.motor_model import model_inertia
from ..model.robot import Robot, payload_mass
from ..model.statics import GRAVITY, drum_load_torques
from ..model.trajectory import quintic_profile, straight_path
from ..paper import PAPER
from ..sizing.inputs import table1_robot
from ..units import m_to_mm
from .moves import MOVE_DURATION, Move, paper_moves, percent_of_length
from .simulation import MoveResult, simulate_move
from .studies import stretch_share

__all__ = [
    "MoveError",
    "move_errors",
    "Effect",
    "load_effects",
    "MoveCase",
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
        """The larger of the two (%)."""
        return max(self.deviation, self.end)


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


@dataclass(frozen=True)
class Effect:
    """One force or effect on the drums or the effector, sized on each move.

    Attributes
    ----------
    name : str
    measure : str
        What the sizes are, with their unit.
    sizes : dict
        Move name → size (a number, or the ``(smallest, largest)`` pair of a range); empty if unknown.
    modelled : str
        How (or whether) chapter 4's simulation includes it.
    paper : str
        Where the paper names it ("no" if nowhere).
    """

    name: str
    measure: str
    sizes: dict
    modelled: str
    paper: str

    def cell(self, move: str) -> float | str:
        """The size on ``move`` as a table cell: the number, a range as "smallest–largest" (2 decimals), or "—"
        if unknown.

        Parameters
        ----------
        move : str
            A move's name.
        """
        size = self.sizes.get(move)
        if size is None:
            return "—"
        return f"{size[0]:.2f}–{size[1]:.2f}" if isinstance(size, tuple) else size


def load_effects(robot: Robot | None = None, mass: float | None = None) -> dict[str, Effect]:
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
    dict of str → Effect
        In table order, by key: ``"gravity"``, ``"effector_inertia"`` (m a), ``"drive_inertia"`` (J q̈),
        ``"effector_mass_at_drums"`` (m r²), ``"cable_stretch"``, ``"friction"``, ``"encoder_quantisation"``,
        ``"sampling"``.
    """
    robot = robot or table1_robot()
    mass = payload_mass(mass)
    moves = paper_moves(robot)
    load = _load_range(robot, mass)
    j = model_inertia()
    r = robot.pulley_radius
    accel = {n: quintic_profile(m.length, MOVE_DURATION).peak_acceleration for n, m in moves.items()}
    free = {n: simulate_move(robot, m.start, m.end, load=False) for n, m in moves.items()}
    exact = move_errors(robot, load=False, drive=DriveParams(encoder_ppr=None))
    fine = move_errors(robot, load=False, drive=DriveParams.linear(0.001), controller=paper_controllers(0.001)["PD"])
    sampled = move_errors(robot, load=False, drive=DriveParams.linear())
    peak_qdd = {n: float(np.abs(np.diff(res.q_reference, 2, axis=1)).max()) / res.t[1] ** 2 for n, res in free.items()}
    return {
        "gravity": Effect("gravity: tension × drum radius", "drum load, smallest–largest, N·m", load,
                          "yes: the load of cdpr.simulate_move", "Table 2's 1.3741 N·m is this torque (for the "
                          "sizing); its effect on tracking is not discussed"),
        "effector_inertia": Effect("effector inertia m·a", "peak m a / m g, %",
                                   {n: 100 * a / GRAVITY for n, a in accel.items()},
                                   "yes: m a of the desired path in the load", "§5 (dynamic effects, for the sizing)"),
        "drive_inertia": Effect("drive inertia J q̈ (rotor, gears, drum)",
                                f"peak J q̈, N·m (J = {j:.3f} kg·m² from eq. 11)",
                                {n: j * q for n, q in peak_qdd.items()}, "yes: inside eq. 11's identified dynamics",
                                "no"),
        "effector_mass_at_drums": Effect("effector mass at the drums m r²", "m r² / J, %",
                                         {n: 100 * mass * r * r / j for n in moves}, "yes: through the load's m a",
                                         "no"),
        "cable_stretch": Effect("cable stretch (assumed nylon line)", "change of sag across the path, mm",
                                {n: round(m_to_mm(stretch_share(robot, res, mass).stretch), 9)
                                 for n, res in free.items()},
                                "separately (cdpr.motion.stretch_share), rigid cables in the drives",
                                "§4 (elongation)"),
        "friction": Effect("gear losses, friction, dead band", "unknown", {},
                           "no (lossless gear, zero dead band); see the mechanism study",
                           "no friction; §3.3.3 gear backlash, §5 drum-thread backlash"),
        "encoder_quantisation": Effect("encoder quantisation (0.080°)", "deviation change, % of length",
                                       {n: free[n].max_deviation_percent - exact[n].deviation for n in moves},
                                       "yes", "§3.3.3"),
        "sampling": Effect("sampling and hold (10 ms)", "deviation change, % of length",
                           {n: sampled[n].deviation - fine[n].deviation for n in moves}, "yes", "no"),
    }


@dataclass(frozen=True)
class MoveCase:
    """One case of a study on the paper's moves, a row of its table: the moves' errors under it.

    The error budget (:func:`error_budget`), the sag under each reading (:func:`cdpr.motion.sag.sag_study`) and
    the gears (:func:`cdpr.motion.backdriving.transmission_study`) each give a list of them.

    Attributes
    ----------
    name : str
        The case as its table names it: the error term, the reading of eqs. 11–12, or the gear.
    errors : dict
        Move name → :class:`MoveError` (% of length) under the case.
    paper : str
        Where the paper names the case ("no" if nowhere, "—" for a combination); "" if its study does not say.
    controller : str
        The Table 4 controller ("PD", "PI" or "PID") of a sag case; "" otherwise.
    arrival : str
        The drums' start history of a gear's case (those of :func:`cdpr.simulate_move`); "" otherwise.
    transmission : cdpr.control.Transmission or None
        The gear of a gear's case; None otherwise.
    """

    name: str
    errors: dict
    paper: str = ""
    controller: str = ""
    arrival: str = ""
    transmission: Transmission | None = None

    @property
    def worst(self) -> float:
        """The largest error over the moves (%)."""
        return max(e.worst for e in self.errors.values())

    @property
    def within(self) -> bool:
        """Whether every move stays within the paper's 3 % (deviation and end point)."""
        return self.worst <= PAPER.value("trajectories.max_deviation_percent")


def _stretched(robot: Robot, result: MoveResult | None, move: Move) -> MoveError:
    """Errors of ``result``'s simulated path (the desired path if None) displaced by the line's stretch."""
    if result is None:
        result = simulate_move(robot, move.start, move.end, ideal=True, settle=0.0)
    share = stretch_share(robot, result)
    return MoveError(share.combined_percent,
                     float(percent_of_length(math.dist(share.stretched[:, -1], move.end), move.length)))


def error_budget(robot: Robot | None = None) -> list[MoveCase]:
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
    return [
        MoveCase("matched load-free drives (loop lag on curved drum paths)",
                 {n: MoveError.of(r) for n, r in free.items()}, "no"),
        MoveCase("payload load on the drums (Table 4's PD, degree reading)",
                 {n: MoveError.of(r) for n, r in loaded.items()},
                 "its torque in Table 2, not its effect on tracking"),
        MoveCase(f"motor time gap of {gap:g} s", move_errors(robot, load=False, gap=gap), "§3.3.4, §4"),
        MoveCase("cable stretch (assumed 0.5 mm nylon line)",
                 {n: _stretched(robot, None, m) for n, m in moves.items()}, "§4 (elongation)"),
        MoveCase("discretisation (encoder counts, 10 ms sampling)",
                 {n: MoveError(abs(free[n].max_deviation_percent - fine[n].deviation),
                               abs(free[n].final_error_percent - fine[n].end)) for n in moves},
                 "§3.3.3 (encoder resolution)"),
        MoveCase(f"load and the {gap:g} s gap", move_errors(robot, gap=gap), "—"),
        MoveCase("load and the stretch (along the loaded path)",
                 {n: _stretched(robot, loaded[n], m) for n, m in moves.items()}, "—"),
        MoveCase(f"all together (load, {gap:g} s gap, stretch, discretisation)", together, "—"),
    ]
