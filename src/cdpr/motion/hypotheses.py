"""What the prototype would have had to differ in for the loaded model to give the paper's 3 % (ch. 4–5).

:func:`paper_hypotheses` changes one thing of the loaded model at a time (the payload, Table 4's P, a gear's
back-driving, an integrator, what the 3 % measures) and finds the value each needs
(:class:`PrototypeHypothesis`).

"Within 3 %" is our reading of the paper's percentage, as in :mod:`cdpr.motion.budget`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import brentq

from ..control.drive import DriveParams
from ..control.pid import PIDGains, paper_gains, pid_tf
from ..control.transmission import Transmission
from ..identification.synthetic import MotorParams
from ..model.robot import Robot, payload_mass
from ..sizing.inputs import table1_robot
from ..units import PAPER_DT
from .budget import move_errors
from .holding import Mechanisms, _percent, _worst, mechanism_study
from .simulation import _MOVE_ARRIVALS

__all__ = [
    "PrototypeHypothesis",
    "paper_hypotheses",
]


@dataclass(frozen=True)
class PrototypeHypothesis:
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


def paper_hypotheses(robot: Robot | None = None, mechanisms: Mechanisms | None = None) -> list[PrototypeHypothesis]:
    """What the prototype would have had to differ in for the three loaded moves to stay within 3 %.

    Each hypothesis changes one thing of the loaded model (Table 4's PD, degree reading, Table 3's motor):
    the payload (or, equivalently, a motor that many times stronger: the load enters as ``m / τ_stall``),
    scanned from Table 1's down to a thousandth; Table 4's P (D and N kept), from 1 to 1000 times; a gear's
    back-driving factor λ, chapter 3.3.1's η_d, 0 and -1 (self-locking), each under the start history
    (those of :func:`cdpr.simulate_move`) most favourable to it; an integrator added to the PD
    (:func:`cdpr.motion.holding.mechanism_study`'s scan); and what the paper's 3 % measures (the path deviation alone).

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    mechanisms : Mechanisms, optional
        :func:`cdpr.motion.holding.mechanism_study`'s result, if already computed.
    """
    robot = robot or table1_robot()
    mechanisms = mechanism_study(robot, n=5) if mechanisms is None else mechanisms
    pct = _percent()
    mass = payload_mass()
    pd = paper_gains()["PD"]
    m_needed, m_best = _threshold(lambda m: _worst(robot, mass=m), np.geomspace(mass, 1e-3 * mass, 4))
    p_needed, p_best = _threshold(lambda f: _worst(robot, controller=pid_tf(
        PIDGains(P=f * pd.P, I=0.0, D=pd.D, N=pd.N), PAPER_DT)), np.geomspace(1.0, 1e3, 4))
    motor = MotorParams.from_datasheet()
    eta = motor.torque_constant / motor.back_emf_constant
    lam_needed, lam_best = _threshold(lambda lam: min(_worst(robot, arrival=a, drive=DriveParams(
        transmission=Transmission(eta, lam / eta))) for a in _MOVE_ARRIVALS), np.array([eta, 0.0, -1.0]))
    deviation = max(e.deviation for e in move_errors(robot).values())
    i_best = float(mechanisms.integral_worst.min())
    h = PrototypeHypothesis
    return [h("a lighter payload (or a motor 1/m times stronger)", m_needed, "kg", mass, m_best),
            h("a stiffer PD: P times Table 4's", p_needed, "× Table 4's P", 1.0, p_best),
            h("a gear that back-drives less: back-driving factor λ, from the start history most favourable to it",
              lam_needed, "λ", 1.0, lam_best),
            h("an integrator added to Table 4's PD", mechanisms.best_integral_gain if i_best <= pct else None,
              "PWM %/(°·s)", 0.0, i_best),
            h("the paper's 3 % as path deviation only", None if deviation > pct else deviation,
              "%", deviation, deviation)]
