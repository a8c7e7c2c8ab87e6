"""What could hold the payload where a PD sags, and what the prototype would have had to differ in (ch. 4–5).

:func:`holding_study` first scans what each mechanism would need to keep the paper's moves within its 3 % under
the load (Table 4's PD, degree reading): load-independent friction at the drum (a dead band), the threaded drum on
its fixed threaded shaft (its friction coefficient ``sin β · r / r_t``), an integrator added to the PD. Then it
changes one thing of the loaded model at a time (the payload, Table 4's P, a gear's back-driving, an integrator,
what the 3 % measures) and finds the value each needs: one :class:`HoldingStudy`.

The paper names backlash between the threaded shaft and the drum (§5) and
gear backlash (§3.3.3), not friction; the frictions here are ours.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import brentq

from .._validate import integer, positive, real
from ..control.drive import DriveParams
from ..control.pid import PIDGains, paper_gains, pid_tf
from ..control.transmission import Transmission
from ..identification.motor_model import load_input
from ..identification.synthetic import MotorParams
from ..model.robot import Robot
from ..paper import PAPER
from ..sizing.inputs import table1_robot
from ..units import PAPER_DT
from .budget import _load_range, move_errors
from .simulation import _MOVE_ARRIVALS

__all__ = ["HoldingStudy", "holding_study"]


def _percent() -> float:
    """The paper's largest deviation (%), the bound of "within 3 %"."""
    return PAPER.value("trajectories.max_deviation_percent")


def _worst(robot: Robot, **kwargs: Any) -> float:
    """The largest error (%) of the paper's three moves, loaded, simulated with ``kwargs``."""
    return max(e.worst for e in move_errors(robot, **kwargs).values())


def _thread_friction_needed(drum_radius: float, thread_radius: float,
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

    >>> from cdpr.motion.holding import _thread_friction_needed as thread_friction_needed
    >>> nominal = thread_friction_needed(0.02, 0.02)
    >>> plain = thread_friction_needed(0.02, 0.02, math.pi / 2)
    >>> round(plain, 12), round(nominal, 3)
    (1.0, 0.5)
    """
    drum_radius = positive("drum_radius", drum_radius, "m")
    thread_radius = positive("thread_radius", thread_radius, "m")
    flank_half_angle = real("flank_half_angle", flank_half_angle, lo=0.0, hi=math.pi / 2, lo_open=True, unit="rad")
    return math.sin(flank_half_angle) * drum_radius / thread_radius


@dataclass(frozen=True)
class HoldingStudy:
    """What each mechanism would need to keep the loaded moves within the paper's 3 % (PD, degree reading), then
    what the prototype would have had to differ in (:func:`holding_study`).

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
    hypotheses : dict of str → str
        Each way the prototype could have differed from the loaded model, by key (``"payload"``, ``"P"``,
        ``"back-driving"``, ``"integrator"``, ``"deviation only"``) → its description; the rows of its table.
    needed : dict of str → float or None
        Key → the value the model needs for every move within the paper's 3 % (deviation and end point); None if
        no value in the range tried does it.
    units : dict of str → str
        Key → the unit of :attr:`needed` and :attr:`model_values`.
    model_values : dict of str → float
        Key → the model's value (the paper's or ours).
    best : dict of str → float
        Key → the smallest worst error (%) over the range tried.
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
    hypotheses: dict[str, str]
    needed: dict[str, float | None]
    units: dict[str, str]
    model_values: dict[str, float]
    best: dict[str, float]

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


def _hypotheses(robot: Robot, best_integral_gain: float, integral_best: float) -> dict[str, tuple]:
    """Each hypothesis's key → (description, needed, unit, the model's value, best worst error %)."""
    pct = _percent()
    mass = Robot.payload_mass()
    pd = paper_gains()["PD"]
    m_needed, m_best = _threshold(lambda m: _worst(robot, mass=m), np.geomspace(mass, 1e-3 * mass, 4))
    p_needed, p_best = _threshold(lambda f: _worst(robot, controller=pid_tf(
        PIDGains(P=f * pd.P, I=0.0, D=pd.D, N=pd.N), PAPER_DT)), np.geomspace(1.0, 1e3, 4))
    motor = MotorParams.from_datasheet()
    eta = motor.torque_constant / motor.back_emf_constant
    lam_needed, lam_best = _threshold(lambda lam: min(_worst(robot, arrival=a, drive=DriveParams(
        transmission=Transmission(eta, lam / eta))) for a in _MOVE_ARRIVALS), np.array([eta, 0.0, -1.0]))
    deviation = max(e.deviation for e in move_errors(robot).values())
    return {
        "payload": ("a lighter payload (or a motor 1/m times stronger)", m_needed, "kg", mass, m_best),
        "P": ("a stiffer PD: P times Table 4's", p_needed, "× Table 4's P", 1.0, p_best),
        "back-driving": ("a gear that back-drives less: back-driving factor λ, from the start history most "
                         "favourable to it", lam_needed, "λ", 1.0, lam_best),
        "integrator": ("an integrator added to Table 4's PD", best_integral_gain if integral_best <= pct else None,
                       "PWM %/(°·s)", 0.0, integral_best),
        "deviation only": ("the paper's 3 % as path deviation only", None if deviation > pct else deviation, "%",
                           deviation, deviation),
    }


def holding_study(robot: Robot | None = None, n: int = 9) -> HoldingStudy:
    """What could hold the load for the Table 1 robot, its payload, Table 4's PD and the degree reading, then what
    the prototype would have had to differ in for the three loaded moves to stay within 3 %.

    The mechanisms: ``n`` friction torques from 0 to the largest load and ``n`` integral gains from 1e-3 to
    3 PWM %/(°·s) (logarithmic), each on the three loaded moves; the threaded drum's friction coefficient.

    The hypotheses each change one thing of the loaded model (Table 4's PD, degree reading, Table 3's motor):
    the payload (or, equivalently, a motor that many times stronger: the load enters as ``m / τ_stall``),
    scanned from Table 1's down to a thousandth; Table 4's P (D and N kept), from 1 to 1000 times; a gear's
    back-driving factor λ, chapter 3.3.1's η_d, 0 and -1 (self-locking), each under the start history
    (those of :func:`cdpr.simulate_move`) most favourable to it; an integrator added to the PD (the scan above);
    and what the paper's 3 % measures (the path deviation alone).

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    n : int
        Friction torques and integral gains scanned, each, >= 2.

    Returns
    -------
    HoldingStudy
    """
    n = integer("n", n, lo=2)
    robot = robot or table1_robot()
    peak = max(hi for _, hi in _load_range(robot, Robot.payload_mass()).values())
    per_torque = float(load_input(1.0))
    friction = np.linspace(0.0, peak, n)
    pd = paper_gains()["PD"]
    gains = np.geomspace(1e-3, 3.0, n)
    f_worst = np.array([_worst(robot, drive=DriveParams(dead_band=per_torque * f)) for f in friction])
    i_worst = np.array([_worst(robot, controller=pid_tf(PIDGains(P=pd.P, I=gain, D=pd.D, N=pd.N), PAPER_DT))
                        for gain in gains])
    shaft_radius = 0.5 * PAPER.value("motor.shaft_diameter")
    table4 = paper_gains()
    hyp = _hypotheses(robot, float(gains[np.argmin(i_worst)]), float(i_worst.min()))
    described, needed, units, model, best = ({k: row[col] for k, row in hyp.items()} for col in range(5))
    return HoldingStudy(peak, PAPER.value("motor.stall_torque"), friction, f_worst, gains, i_worst,
                        _thread_friction_needed(robot.pulley_radius, robot.pulley_radius),
                        _thread_friction_needed(robot.pulley_radius, shaft_radius), (table4["PI"].I, table4["PID"].I),
                        described, needed, units, model, best)
