"""The payload's sag as a test of the unit reading and the mechanism, and what could hold it (ch. 4–5).

A PD holds a load only with the steady error ``load / P``, so the load on the
drums (:func:`cdpr.drum_load_torques`) turns into a test of the paper's unit
reading of eqs. 11–12 (which fixes the unit of Table 4's P) and of its
mechanism:

- :func:`pd_offsets`: the closed-form offset ``load / P`` along each move;
- :func:`sag_study`: the three moves with the load under each reading of
  eqs. 11–12 (:data:`UNITS_PER_REV`) and each Table 4 controller;
- :func:`mechanism_study`: what other mechanisms would need to keep the moves
  within the paper's 3 % — load-independent friction at the drum (a dead
  band), the threaded drum on its fixed threaded shaft (:func:`thread_friction_needed`),
  an integrator;
- :func:`transmission_study`: the moves lifting and lowering through gears
  that back-drive well, poorly or not at all (:class:`cdpr.Transmission`);
- :func:`paper_hypotheses`: what the prototype would have had to differ in
  for the loaded model to give the paper's 3 %, each with the number needed.

The paper names backlash between the threaded shaft and the drum (§5) and
gear backlash (§3.3.3), not friction; the frictions here are ours.

"Within 3 %" is our reading of the paper's percentage, as in :mod:`cdpr.motion.budget`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import brentq

from .._validate import integer, non_negative, one_of, positive, real
from ..control.drive import DriveParams
from ..control.pid import PIDGains, paper_controllers, paper_gains, pid_tf
from ..control.transmission import Transmission
from ..identification.motor_model import load_input
from ..identification.synthetic import MotorParams
from ..model.robot import Robot, table1_robot
from ..paper import PAPER
from ..units import DEGREES_PER_REV, PAPER_DT, PAPER_ENCODER_PPR, RAD_PER_REV
from .budget import MoveError, _load_range, move_errors
from .moves import Move, paper_moves
from .simulation import MOVE_ARRIVALS, simulate_move

__all__ = [
    "UNITS_PER_REV",
    "EFFECTOR_ALONE",
    "COUNTS_ON_DEGREES",
    "pd_offsets",
    "SagCase",
    "sag_study",
    "thread_friction_needed",
    "Mechanisms",
    "mechanism_study",
    "reversed_moves",
    "TransmissionCase",
    "study_transmissions",
    "transmission_study",
    "Hypothesis",
    "paper_hypotheses",
]

#: Assumed masses of the effector alone, without the payload (kg), for the case that the robot was filmed without
#: it: the paper gives no mass for the effector; these are our guesses for a small plate of Table 1's size.
EFFECTOR_ALONE = (0.04, 0.08)

#: Readings of eqs. 11–12: the plant's position unit as units per drum revolution. "rpm": eq. 11 in rpm, eq. 12
#: in rpm·s (6°); "degrees": °/s and degrees (the book's reading); "encoder counts": counts/s and counts.
UNITS_PER_REV = {"rpm": 60.0, "degrees": DEGREES_PER_REV, "encoder counts": float(PAPER_ENCODER_PPR)}

#: :func:`sag_study`'s consistent mix: eq. 12 in degrees (the reading the free-speed check passes) with Table 4's
#: gains per encoder count, chapter 3.3.2's last unit reading (its PD at a smallest damping ratio of 0.77).
COUNTS_ON_DEGREES = "degrees, Table 4's gains per encoder count"


def _percent() -> float:
    """The paper's largest deviation (%), the bound of "within 3 %"."""
    return PAPER.value("trajectories.max_deviation_percent")



def pd_offsets(robot: Robot | None = None, mass: float | None = None, reading: str = "degrees",
               cable: bool = False) -> dict[str, tuple[float, float]]:
    """Closed-form PD offset ``load / P`` along each move's desired path: drum angle (rad) or cable (m).

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    mass : float, optional
        Effector plus payload (kg); defaults to Table 1's payload.
    reading : str
        Key of :data:`UNITS_PER_REV`: the unit Table 4's P acts on.
    cable : bool
        If True, the offsets as cable paid out, ``r`` times the drum angle (m, eq. 2).

    Returns
    -------
    dict
        Move name → ``(smallest, largest)`` offset over the move at its
        desired poses: drum angle (rad), or cable (m) if ``cable``.
    """
    robot = robot or table1_robot()
    mass = non_negative("mass", PAPER.value("sizing_input.payload") if mass is None else mass, "kg")
    one_of("reading", reading, tuple(UNITS_PER_REV))
    per_unit = RAD_PER_REV / UNITS_PER_REV[reading] * (robot.pulley_radius if cable else 1.0)
    p = paper_gains()["PD"].P
    return {n: (float(load_input(lo)) / p * per_unit, float(load_input(hi)) / p * per_unit)
            for n, (lo, hi) in _load_range(robot, mass).items()}


@dataclass(frozen=True)
class SagCase:
    """The three loaded moves under one reading and one controller.

    Attributes
    ----------
    reading : str
        Key of :data:`UNITS_PER_REV` (plant and controller in that unit), or :data:`COUNTS_ON_DEGREES`.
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
    """Every reading of :data:`UNITS_PER_REV` × every Table 4 controller, the moves loaded, then the mix
    :data:`COUNTS_ON_DEGREES`.

    Under a reading of :data:`UNITS_PER_REV` the plant and the controller share its unit, so Table 4's loops
    keep their design and only the load's offset ``load / P`` changes size. The mix keeps the plant in degrees
    and lets Table 4's gains act on encoder counts (P, I and D times 4480/360 = 12.4, N kept): the encoder-count
    reading of the controller without that reading's too-slow motor.

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    """
    robot = robot or table1_robot()
    ctrls = paper_controllers()
    cases = [SagCase(reading, name, move_errors(robot, drive=DriveParams(units_per_rev=units), controller=c))
             for reading, units in UNITS_PER_REV.items() for name, c in ctrls.items()]
    per_count = UNITS_PER_REV["encoder counts"] / DEGREES_PER_REV  # counts per degree
    for name, g in paper_gains().items():
        scaled = PIDGains(P=g.P * per_count, I=g.I * per_count, D=g.D * per_count, N=g.N)
        cases.append(SagCase(COUNTS_ON_DEGREES, name, move_errors(robot, controller=pid_tf(scaled, PAPER_DT))))
    return cases


def thread_friction_needed(drum_radius: float, thread_radius: float,
                           flank_half_angle: float = math.radians(30)) -> float:
    """Friction coefficient that makes a drum self-holding on a fixed threaded shaft: ``sin β · r / r_t``.

    The cable pulls the drum sideways with its tension T (at right angles to
    the shaft, which is what the thread keeps aligned). A flank at half-angle β
    to the shaft's cross-section (30° for a metric, 60° thread) has its normal
    at β to the shaft's axis, so only ``N sin β`` of its normal force N carries
    the radial pull: ``N = T / sin β`` (2 T at 30°; an axial load would need
    ``T / cos β``). With that force concentrated where the cable pulls (a
    pressure spread around the shaft needs a little less), friction at the
    thread radius ``r_t`` resists at most ``μ T r_t / sin β`` against the load
    ``T r``. Independent of T.

    Parameters
    ----------
    drum_radius : float
        r (m), > 0.
    thread_radius : float
        r_t (m), > 0.
    flank_half_angle : float
        β (rad), in (0, π/2]; 30° by default. π/2 is a plain bore (no wedge: ``N = T``).

    Examples
    --------
    A thread as large as the drum in a plain bore needs μ = 1; with 30° flanks the wedge halves it, sin 30° = 0.5:

    >>> from cdpr.motion.sag import thread_friction_needed
    >>> nominal = thread_friction_needed(0.02, 0.02)
    >>> round(thread_friction_needed(0.02, 0.02, math.pi / 2), 12), round(nominal, 3)
    (1.0, 0.5)
    """
    drum_radius = positive("drum_radius", drum_radius, "m")
    thread_radius = positive("thread_radius", thread_radius, "m")
    flank_half_angle = real("flank_half_angle", flank_half_angle, lo=0.0, hi=math.pi / 2, lo_open=True, unit="rad")
    return math.sin(flank_half_angle) * drum_radius / thread_radius


@dataclass(frozen=True)
class Mechanisms:
    """What each mechanism would need to keep the loaded moves within the paper's 3 % (PD, degree reading).

    Attributes
    ----------
    peak_load : float
        Largest drum load over the three moves (N·m).
    stall_torque : float
        Table 3's (N·m), the torque at the output shaft, net of the gear's losses.
    friction : ndarray
        Load-independent Coulomb friction torques at the drum scanned (N·m), the drive's dead band.
    friction_worst : ndarray
        Worst :attr:`cdpr.motion.budget.MoveError.worst` over the three moves at each (%).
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
    def best_integral_gain(self) -> float:
        """The scanned integral gain with the smallest worst error."""
        return float(self.integral_gains[np.argmin(self.integral_worst)])

    @property
    def any_within(self) -> bool:
        """Whether any scanned friction or integral gain keeps every move within the paper's 3 %."""
        pct = _percent()
        return bool(np.any(self.friction_worst <= pct) or np.any(self.integral_worst <= pct))


def _worst(robot: Robot, **kwargs: Any) -> float:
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
    n = integer("n", n, lo=2)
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


def reversed_moves(robot: Robot | None = None) -> dict[str, Move]:
    """The paper's three moves (lifting or level) and the same three run backwards (lowering or level).

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.

    Returns
    -------
    dict
        ``"horizontal"``, ``"diagonal"``, ``"vertical"`` (as :func:`cdpr.paper_moves`) and the same names with
        ``" back"`` → :class:`cdpr.Move`.
    """
    moves = paper_moves(robot)
    return {**moves, **{f"{n} back": Move(f"{n} back", m.end, m.start) for n, m in moves.items()}}


@dataclass(frozen=True)
class TransmissionCase:
    """The six moves of :func:`reversed_moves`, loaded, through one gear (PD, degree reading), from one start history.

    Attributes
    ----------
    name : str
        What the gear is.
    transmission : cdpr.Transmission
    errors : dict
        Move name → :class:`cdpr.motion.budget.MoveError`.
    arrival : str
        The drums' start history (:data:`cdpr.MOVE_ARRIVALS`): their last motion before each move.
    """

    name: str
    transmission: Transmission
    errors: dict
    arrival: str = "lifting"

    @property
    def worst(self) -> float:
        """The largest error over the moves (%)."""
        return max(e.worst for e in self.errors.values())


def study_transmissions() -> dict[str, Transmission]:
    """The gears of :func:`transmission_study`, by name.

    η_d is chapter 3.3.1's efficiency ``k_t / k_e`` of the datasheet motor
    (:meth:`cdpr.MotorParams.from_datasheet`); the back-driving efficiencies are
    assumptions: as efficient as driving, at the self-locking limit, and self-locking.
    """
    m = MotorParams.from_datasheet()
    eta = m.torque_constant / m.back_emf_constant
    return {"lossless both ways (the default)": Transmission(),
            f"spur gear, η_d = η_b = {eta:.2f}": Transmission(eta, eta),
            f"self-locking limit, η_d = {eta:.2f}, η_b = 0": Transmission(eta, 0.0),
            f"self-locking, η_d = {eta:.2f}, η_b = -0.5": Transmission(eta, -0.5)}


def transmission_study(robot: Robot | None = None, transmissions: dict[str, Transmission] | None = None,
                       arrival: str = "lifting") -> list[TransmissionCase]:
    """Every move of :func:`reversed_moves` loaded through each gear (Table 4's PD, degree reading).

    A lossy gear holds the start anywhere in its band, so the result depends on the drums' last motion before
    each move (``arrival``, :data:`cdpr.MOVE_ARRIVALS`); the lossless gear's does not.

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    transmissions : dict, optional
        Name → :class:`cdpr.Transmission`; default :func:`study_transmissions`.
    arrival : str
        The start history of every move: "lifting" (default: both drums arrived against the load, at the
        gear's driving edge), "lowering", "continuing" or "reversing" (:func:`cdpr.simulate_move`).
    """
    robot = robot or table1_robot()
    transmissions = study_transmissions() if transmissions is None else transmissions
    one_of("arrival", arrival, MOVE_ARRIVALS)
    moves = reversed_moves(robot)
    return [TransmissionCase(name, gear, {n: MoveError.of(simulate_move(robot, m.start, m.end, arrival=arrival,
                                                                          drive=DriveParams(transmission=gear)))
                                          for n, m in moves.items()}, arrival)
            for name, gear in transmissions.items()]


@dataclass(frozen=True)
class Hypothesis:
    """One way the prototype could have differed from the loaded model, and what it needs for the paper's 3 %.

    Attributes
    ----------
    name : str
    needed : float or None
        The value the model needs for every move within the paper's 3 % (deviation and end point);
        None if no value in the range tried does it.
    unit : str
        Of :attr:`needed` and :attr:`model`.
    model : float
        The model's value (the paper's or ours).
    best : float
        The smallest worst error (%) over the range tried.
    """

    name: str
    needed: float | None
    unit: str
    model: float
    best: float


def _threshold(worst: Callable[[float], float], values: NDArray[np.float64]) -> tuple[float | None, float]:
    """Where ``worst`` first falls to the paper's 3 % along ``values`` (scanned in that order, then brentq).

    Returns the value at the boundary (None if no value is within, the first value if it already is) and the
    smallest worst error of the scan (%).
    """
    pct = _percent()
    errors = np.array([worst(v) for v in values])
    within = np.flatnonzero(errors <= pct)
    if within.size == 0 or within[0] == 0:
        return (None if within.size == 0 else float(values[0])), float(errors.min())
    a, b = sorted((float(values[within[0] - 1]), float(values[within[0]])))
    return float(brentq(lambda v: worst(v) - pct, a, b, xtol=1e-3 * max(abs(a), abs(b)))), float(errors.min())


def paper_hypotheses(robot: Robot | None = None, mechanisms: Mechanisms | None = None) -> list[Hypothesis]:
    """What the prototype would have had to differ in for the three loaded moves to stay within 3 %.

    Each hypothesis changes one thing of the loaded model (Table 4's PD, degree reading, Table 3's motor):
    the payload (or, equivalently, a motor that many times stronger: the load enters as ``m / τ_stall``),
    scanned from Table 1's down to a thousandth; Table 4's P (D and N kept), from 1 to 1000 times; a gear's
    back-driving factor λ, chapter 3.3.1's η_d, 0 and -1 (self-locking), each under the start history
    (:data:`cdpr.MOVE_ARRIVALS`) most favourable to it; an integrator added to the PD
    (:func:`mechanism_study`'s scan); and what the paper's 3 % measures (the path deviation alone).

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    mechanisms : Mechanisms, optional
        :func:`mechanism_study`'s result, if already computed.
    """
    robot = robot or table1_robot()
    mechanisms = mechanism_study(robot, n=5) if mechanisms is None else mechanisms
    pct = _percent()
    mass = PAPER.value("sizing_input.payload")
    pd = paper_gains()["PD"]
    m_needed, m_best = _threshold(lambda m: _worst(robot, mass=m), np.geomspace(mass, 1e-3 * mass, 4))
    p_needed, p_best = _threshold(lambda f: _worst(robot, controller=pid_tf(
        PIDGains(P=f * pd.P, I=0.0, D=pd.D, N=pd.N), PAPER_DT)), np.geomspace(1.0, 1e3, 4))
    motor = MotorParams.from_datasheet()
    eta = motor.torque_constant / motor.back_emf_constant
    lam_needed, lam_best = _threshold(lambda lam: min(_worst(robot, arrival=a, drive=DriveParams(
        transmission=Transmission(eta, lam / eta))) for a in MOVE_ARRIVALS), np.array([eta, 0.0, -1.0]))
    deviation = max(e.deviation for e in move_errors(robot).values())
    i_best = float(mechanisms.integral_worst.min())
    return [Hypothesis("a lighter payload (or a motor 1/m times stronger)", m_needed, "kg", mass, m_best),
            Hypothesis("a stiffer PD: P times Table 4's", p_needed, "× Table 4's P", 1.0, p_best),
            Hypothesis("a gear that back-drives less: back-driving factor λ, from the start history most favourable "
                       "to it", lam_needed, "λ", 1.0, lam_best),
            Hypothesis("an integrator added to Table 4's PD", mechanisms.best_integral_gain if i_best <= pct else None,
                       "PWM %/(°·s)", 0.0, i_best),
            Hypothesis("the paper's 3 % as path deviation only", None if deviation > pct else deviation,
                       "%", deviation, deviation)]
