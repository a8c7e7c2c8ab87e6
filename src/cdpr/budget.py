"""What the payload does to the paper's moves, and what could hold it: the sag study and the error budget (ch. 4–5).

The payload's weight reaches each motor as its side's tension times the drum
radius (:func:`cdpr.drum_load_torques`). A PD holds a load only with the
steady error ``load / P``, so the load turns into a test of the paper's unit
reading of eqs. 11–12 (which fixes the unit of Table 4's P) and of its
mechanism. This module computes, for chapters 4 and 5:

- :func:`load_effects`: every force and effect on the drums and the
  effector, sized on the paper's three moves;
- :func:`sag_study`: the three moves with the load under each reading of
  eqs. 11–12 (:data:`UNIT_READINGS`) and each Table 4 controller;
- :func:`mechanism_study`: what each mechanism the paper mentions would need
  to keep the moves within its 3 % — friction in the 70:1 gearbox, the
  threaded drum on its fixed threaded shaft, an integrator;
- :func:`error_budget`: every error term we model, each on each move.

"Within 3 %" is our reading of the paper's percentage (which it does not
define): the path deviation *and* the end-point error of each move at most
3 % of its length. Every result here is a property of the model: a
quantified hypothesis about the prototype, not a measurement of it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .controllers import PIDGains, paper_controllers, paper_gains, pid_tf
from .drive import DriveParams
from .elasticity import NYLON_LINE, stretch_along_path
from .kinematics import Robot, table1_robot
from .motor_model import load_input, model_inertia
from .move_studies import stretch_share
from .moves import MOVE_DURATION, paper_moves, path_distance
from .paper import PAPER
from .simulation import MoveResult, simulate_move
from .statics import G, drum_load_torques
from .trajectory import quintic_peaks, straight_path
from .units import DEGREES_PER_REV, PAPER_DT, PAPER_ENCODER_PPR, RAD_PER_REV

__all__ = [
    "UNIT_READINGS",
    "MoveError",
    "move_errors",
    "Effect",
    "load_effects",
    "SagCase",
    "pd_offsets",
    "sag_study",
    "Mechanisms",
    "thread_friction_needed",
    "mechanism_study",
    "BudgetTerm",
    "error_budget",
]

#: Readings of eqs. 11–12: the plant's position unit as units per drum revolution. "rpm": eq. 11 in rpm, eq. 12
#: in rpm·s (6°); "degrees": °/s and degrees (the book's reading); "encoder counts": counts/s and counts.
UNIT_READINGS = {"rpm": 60.0, "degrees": DEGREES_PER_REV, "encoder counts": float(PAPER_ENCODER_PPR)}


def _percent() -> float:
    return PAPER.value("trajectories.max_deviation_percent")


@dataclass(frozen=True)
class MoveError:
    """One move's two errors, in % of its length.

    Attributes
    ----------
    deviation : float
        Largest distance from the desired path (:attr:`cdpr.MoveResult.max_deviation_percent`).
    end : float
        Distance from the end point at the last sample (:attr:`cdpr.MoveResult.final_error`).
    """

    deviation: float
    end: float

    @classmethod
    def of(cls, result: MoveResult) -> MoveError:
        """The two errors of a simulated move.

        Parameters
        ----------
        result : cdpr.MoveResult
            The move.
        """
        return cls(result.max_deviation_percent, result.final_error_percent)

    @property
    def worst(self) -> float:
        """The larger of the two (%)."""
        return max(self.deviation, self.end)


def move_errors(robot: Robot | None = None, **kwargs) -> dict[str, MoveError]:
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


def _path(move, n: int = 201):
    """``n`` points (x, y) evenly along ``move``'s segment (m)."""
    return straight_path(move.start, move.end, 1.0, np.linspace(0.0, 1.0, n))[0]


def _load_range(robot, mass) -> dict[str, tuple[float, float]]:
    """Smallest and largest static drum load along each move's desired path (N·m)."""
    out = {}
    for name, m in paper_moves(robot).items():
        tau = np.stack(drum_load_torques(robot, *_path(m), mass))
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
        Move name → size.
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


def load_effects(robot: Robot | None = None, mass: float | None = None) -> list[Effect]:
    """Every force and effect on the drums and the effector, sized on the paper's three moves (2 s, quintic).

    Sizes: the drum load from gravity (tension × radius, N·m, and as PWM %);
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
    """
    robot = robot or table1_robot()
    mass = PAPER.value("sizing_input.payload") if mass is None else mass
    moves = paper_moves(robot)
    load = _load_range(robot, mass)
    j = model_inertia()
    r = robot.pulley_radius
    accel = {n: quintic_peaks(m.length, MOVE_DURATION)[1] for n, m in moves.items()}
    free = {n: simulate_move(robot, m.start, m.end, load=False) for n, m in moves.items()}
    exact = move_errors(robot, load=False, drive=DriveParams(encoder_ppr=None))
    fine = move_errors(robot, load=False, drive=DriveParams.linear(0.001), controller=paper_controllers(0.001)["PD"])
    sampled = move_errors(robot, load=False, drive=DriveParams.linear())
    peak_qdd = {n: float(np.abs(np.diff(res.q_reference, 2, axis=1)).max()) / res.t[1] ** 2 for n, res in free.items()}
    return [
        Effect("gravity: tension × drum radius", "drum load, N·m (PWM %)",
               {n: f"{lo:.2f}–{hi:.2f} ({float(load_input(lo)):.0f}–{float(load_input(hi)):.0f} %)"
                for n, (lo, hi) in load.items()},
               "yes: the load of cdpr.simulate_move", "no torque on the drums; §4: gravity 'orthogonal' "
               "to horizontal moves"),
        Effect("effector inertia m·a", "peak m a / m g, %", {n: 100 * a / G for n, a in accel.items()},
               "yes: m a of the desired path in the load", "§5 (dynamic effects, for the sizing)"),
        Effect("drive inertia J q̈ (rotor, gears, drum)", f"peak J q̈, N·m (J = {j:.3f} kg·m² from eq. 11)",
               {n: j * q for n, q in peak_qdd.items()}, "yes: inside eq. 11's identified dynamics", "no"),
        Effect("effector mass at the drums m r²", "m r² / J, %", {n: 100 * mass * r * r / j for n in moves},
               "yes: through the load's m a", "no"),
        Effect("cable stretch (assumed nylon line)", "change of sag across the path, mm",
               {n: round(1e3 * stretch_share(robot, res, mass, NYLON_LINE).stretch, 9) for n, res in free.items()},
               "separately (cdpr.stretch_share), rigid cables in the drives", "§4 (elongation)"),
        Effect("friction, dead band", "unknown", dict.fromkeys(moves, "—"),
               "no (zero dead band); see the mechanism study", "§5 (mechanical components, backlash)"),
        Effect("encoder quantisation (0.080°)", "deviation change, % of length",
               {n: free[n].max_deviation_percent - exact[n].deviation for n in moves}, "yes", "§3.3.3"),
        Effect("sampling and hold (10 ms)", "deviation change, % of length",
               {n: sampled[n].deviation - fine[n].deviation for n in moves}, "yes", "no"),
    ]


def pd_offsets(robot: Robot | None = None, mass: float | None = None, reading: str = "degrees"):
    """Closed-form PD offset ``load / P`` along each move's desired path: drum angle (rad) and cable (m).

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    mass : float, optional
        Effector plus payload (kg); defaults to Table 1's payload.
    reading : str
        Key of :data:`UNIT_READINGS`: the unit Table 4's P acts on.

    Returns
    -------
    dict
        Move name → ``(smallest, largest)`` drum-angle offset (rad) over the
        move at its desired poses; the cable is ``r`` times that.
    """
    robot = robot or table1_robot()
    mass = PAPER.value("sizing_input.payload") if mass is None else mass
    per_unit = RAD_PER_REV / UNIT_READINGS[reading]
    p = paper_gains()["PD"].P
    return {n: (float(load_input(lo)) / p * per_unit, float(load_input(hi)) / p * per_unit)
            for n, (lo, hi) in _load_range(robot, mass).items()}


@dataclass(frozen=True)
class SagCase:
    """The three loaded moves under one reading and one controller.

    Attributes
    ----------
    reading : str
        Key of :data:`UNIT_READINGS`.
    controller : str
        "PD", "PI" or "PID" (Table 4).
    errors : dict
        Move name → :class:`MoveError` with the load.
    """

    reading: str
    controller: str
    errors: dict

    @property
    def within(self) -> bool:
        """Whether every move stays within the paper's 3 % (deviation and end point)."""
        return all(e.worst <= _percent() for e in self.errors.values())


def sag_study(robot: Robot | None = None) -> list[SagCase]:
    """Every reading of :data:`UNIT_READINGS` × every Table 4 controller, the moves loaded.

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    """
    robot = robot or table1_robot()
    ctrls = paper_controllers()
    return [SagCase(reading, name, move_errors(robot, drive=DriveParams(units_per_rev=units), controller=c))
            for reading, units in UNIT_READINGS.items() for name, c in ctrls.items()]


def thread_friction_needed(drum_radius: float, thread_radius: float, flank_half_angle: float = math.radians(30)):
    """Friction coefficient that makes a drum self-holding on a fixed threaded shaft: ``cos β · r / r_t``.

    The cable pulls the drum sideways with its tension T (at right angles to
    the shaft, which is what the thread keeps aligned); the thread's flanks
    carry it with normal force ``T / cos β`` (flank half-angle β, 30° for a
    metric thread) at the thread radius ``r_t``, so friction can resist at
    most ``μ T r_t / cos β`` against the load ``T r``. Independent of T.

    Parameters
    ----------
    drum_radius : float
        r (m), > 0.
    thread_radius : float
        r_t (m), > 0.
    flank_half_angle : float
        β (rad), in [0, π/2); 30° by default.

    Examples
    --------
    A thread as large as the drum with flat flanks needs μ = 1; 30° flanks, cos 30° = 0.866:

    >>> from cdpr.budget import thread_friction_needed
    >>> thread_friction_needed(0.02, 0.02, 0.0), round(thread_friction_needed(0.02, 0.02), 3)
    (1.0, 0.866)
    """
    if not (drum_radius > 0 and thread_radius > 0 and 0 <= flank_half_angle < math.pi / 2):
        raise ValueError(f"drum_radius and thread_radius must be > 0 (m) and flank_half_angle in [0, π/2), got "
                         f"{drum_radius!r}, {thread_radius!r}, {flank_half_angle!r}")
    return math.cos(flank_half_angle) * drum_radius / thread_radius


@dataclass(frozen=True)
class Mechanisms:
    """What each mechanism would need to keep the loaded moves within the paper's 3 % (PD, degree reading).

    Attributes
    ----------
    peak_load : float
        Largest drum load over the three moves (N·m).
    stall_torque : float
        Table 3's (N·m).
    friction : ndarray
        Coulomb friction torques at the drum scanned (N·m), the drive's dead band.
    friction_worst : ndarray
        Worst :attr:`MoveError.worst` over the three moves at each (%).
    integral_gains : ndarray
        Integral gains added to Table 4's PD (PWM % per degree·s), scanned.
    integral_worst : ndarray
        Worst error over the three moves at each (%).
    thread_mu_largest_thread : float
        Friction coefficient a threaded drum needs to hold itself with a
        thread as large as the drum (the least it could need).
    thread_mu_shaft : float
        The same on a thread the size of the 6 mm motor shaft (Table 3).
    table4_integral_gains : tuple of float
        Table 4's I of the PI and the PID.
    """

    peak_load: float
    stall_torque: float
    friction: np.ndarray
    friction_worst: np.ndarray
    integral_gains: np.ndarray
    integral_worst: np.ndarray
    thread_mu_largest_thread: float
    thread_mu_shaft: float
    table4_integral_gains: tuple[float, float]

    @property
    def peak_load_percent(self) -> float:
        """:attr:`peak_load` in % of :attr:`stall_torque`."""
        return 100.0 * self.peak_load / self.stall_torque

    @property
    def self_holding_friction(self) -> float:
        """Friction torque that holds the largest load with no motor torque (N·m): the load itself."""
        return self.peak_load

    @property
    def winding_torque(self) -> float:
        """Motor torque to wind in against the largest load through self-holding friction (N·m): twice the load."""
        return self.peak_load + self.self_holding_friction

    @property
    def best_integral_gain(self) -> float:
        """The scanned integral gain with the smallest worst error."""
        return float(self.integral_gains[np.argmin(self.integral_worst)])

    @property
    def any_within(self) -> bool:
        """Whether any scanned friction or integral gain keeps every move within the paper's 3 %."""
        pct = _percent()
        return bool(np.any(self.friction_worst <= pct) or np.any(self.integral_worst <= pct))


def _worst(robot, **kwargs) -> float:
    return max(e.worst for e in move_errors(robot, **kwargs).values())


def mechanism_study(robot: Robot | None = None, n: int = 9) -> Mechanisms:
    """:class:`Mechanisms` for the Table 1 robot, its payload, Table 4's PD and the degree reading.

    Scans ``n`` friction torques from 0 to the largest load and ``n``
    integral gains from 1e-3 to 3 PWM %/(°·s) (logarithmic), each on the
    three loaded moves.

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    n : int
        Friction torques and integral gains scanned, each.
    """
    robot = robot or table1_robot()
    peak = max(hi for _, hi in _load_range(robot, PAPER.value("sizing_input.payload")).values())
    per_torque = float(load_input(1.0))
    friction = np.linspace(0.0, peak, n)
    pd = paper_gains()["PD"]
    gains = np.geomspace(1e-3, 3.0, n)
    f_worst = [_worst(robot, drive=DriveParams(dead_band=per_torque * f)) for f in friction]
    i_worst = [_worst(robot, controller=pid_tf(PIDGains(P=pd.P, I=gain, D=pd.D, N=pd.N), PAPER_DT)) for gain in gains]
    shaft_radius = 0.5 * PAPER.value("motor.shaft_diameter")
    table4 = paper_gains()
    return Mechanisms(peak, PAPER.value("motor.stall_torque"), friction, np.array(f_worst), gains,
                      np.array(i_worst), thread_friction_needed(robot.pulley_radius, robot.pulley_radius),
                      thread_friction_needed(robot.pulley_radius, shaft_radius), (table4["PI"].I, table4["PID"].I))


@dataclass(frozen=True)
class BudgetTerm:
    """One error term of chapters 4–5, sized on each move.

    Attributes
    ----------
    term : str
    errors : dict
        Move name → :class:`MoveError` (% of length) of the term alone (or of all of them together).
    paper : str
        Where the paper names the term ("no" if nowhere).
    """

    term: str
    errors: dict
    paper: str


def _stretched(robot, result, move) -> MoveError:
    """Errors of ``result``'s simulated path (the desired path if None) displaced by the line's stretch."""
    if result is None:
        result = simulate_move(robot, move.start, move.end, ideal=True, settle=0.0)
    p = result.simulated + np.stack(stretch_along_path(robot, *result.simulated, PAPER.value("sizing_input.payload")))
    return MoveError(100 * float(path_distance(*p, move.start, move.end).max()) / move.length,
                     100 * math.dist(p[:, -1], move.end) / move.length)


def error_budget(robot: Robot | None = None) -> list[BudgetTerm]:
    """Every error term we model, each alone on each move, then all together.

    Terms: matched load-free drives (loop lag and the curved drum paths);
    the payload's load on the drums (PD, degree reading); the paper's 0.2 s
    motor time gap (load-free); the stretch of the assumed nylon line (along
    the load-free path); discretisation (4480-count encoder and 10 ms
    sampling: the full drive against a linear one sampled at 1 ms); all four
    together.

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

    together = {n: _stretched(robot, simulate_move(robot, m.start, m.end, gap=gap), m)
                for n, m in moves.items()}
    return [
        BudgetTerm("matched load-free drives (loop lag on curved drum paths)",
                   {n: MoveError.of(r) for n, r in free.items()}, "no"),
        BudgetTerm("payload load on the drums (Table 4's PD, degree reading)", move_errors(robot),
                   "no (§4: gravity 'causes undesired behaviours in the cables')"),
        BudgetTerm(f"motor time gap of {gap:g} s", move_errors(robot, load=False, gap=gap), "§3.3.4, §4"),
        BudgetTerm("cable stretch (assumed 0.5 mm nylon line)",
                   {n: _stretched(robot, None, m) for n, m in moves.items()}, "§4 (elongation)"),
        BudgetTerm("discretisation (encoder counts, 10 ms sampling)",
                   {n: MoveError(abs(free[n].max_deviation_percent - fine[n].deviation),
                                 abs(100 * free[n].final_error / free[n].length - fine[n].end)) for n in moves},
                   "§3.3.3 (encoder resolution)"),
        BudgetTerm(f"all together (load, {gap:g} s gap, stretch, discretisation)", together, "—"),
    ]
