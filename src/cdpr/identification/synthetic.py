"""A "true" DC gear-motor that stands in for the paper's hardware (§3.3.1).

The paper's step-response data is not published, so the repository generates
a stand-in from a motor model that is *richer* than the first-order model the
chapter fits, so that the fit has something to miss:

* an armature circuit, ``L di/dt = V - R i - k_e ω`` (an electrical pole at R/L),
* Coulomb friction with stiction, ``T_c`` (a dead band of ``R T_c / (k_t V_s)``
  of the PWM range around zero),
* PWM saturation, ``V = V_s clip(u, -100, 100) / 100``,
* a slowly varying load disturbance (gearbox and drum friction), an
  Ornstein-Uhlenbeck process given as the PWM percentage that would produce
  the same torque at stall,
* a quadrature encoder of ``encoder_ppr`` counts per output revolution with a random
  phase, read every sample by a loop whose instants jitter a little: the file
  holds the counts per sample (the raw input of eq. 10).

Everything is referred to the gearbox's output shaft. The datasheet values of
the paper's Table 3 give R, k_t, k_e and T_c (:meth:`MotorParams.from_datasheet`);
the inertia, the inductance and the disturbance are not in the paper and are
documented assumptions (see the chapter's notebook). Three of them are
calibrations, chosen so that the paper's values come out: the mechanical time
constant (→ eq. 11's pole), the sampling jitter and the load disturbance
(→ the 88.61 % fit). The back-EMF constant is built from Table 3's 150 rpm
free speed, so the identified model's speed at 100 % PWM returns that input;
it is no check of eq. 11's units. Every comparison resting on these is
labelled "calibrated to the paper".

Units: SI (V, Ω, H, N·m, kg·m², rad, rad/s, s); PWM in percent of the supply.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.linalg import expm
from scipy.signal import lfilter

from .._validate import integer, non_negative, positive, real
from ..paper import PAPER
from ..units import PAPER_DT, PAPER_ENCODER_PPR, rpm_to_rad_s

__all__ = [
    "MotorParams",
]

#: PWM levels (percent) of the estimation experiment, each held ``hold_time``.
_ESTIMATION_LEVELS = (0.0, 20.0, 60.0, 40.0, 90.0, 30.0, 0.0, -30.0, -70.0, -10.0, 0.0)
#: PWM levels (percent) of the held-out validation experiment.
_VALIDATION_LEVELS = (0.0, 50.0, 100.0, 15.0, -45.0, -90.0, -20.0, 0.0)

_SUBSTEPS = 10
#: Seed of the shipped data set (``data/step_response.csv``).
_SEED = 331


@dataclass(frozen=True)
class MotorParams:
    """A brushed DC gear-motor, referred to the output shaft, with the disturbance and the encoder of its
    synthetic experiments.

    Parameters
    ----------
    supply_voltage : float
        V_s, the H-bridge supply (V) that 100 % PWM applies, > 0.
    resistance : float
        R, armature resistance (Ω), > 0.
    inductance : float
        L, armature inductance (H), >= 0 (0: no electrical pole).
    torque_constant : float
        k_t, output torque per ampere (N·m/A), gearbox efficiency included, > 0.
    back_emf_constant : float
        k_e, back-EMF per output angular speed (V·s/rad), > 0.
    coulomb_torque : float
        T_c, Coulomb and static friction at the output (N·m), >= 0.
    viscous_friction : float
        b, viscous friction at the output (N·m·s/rad), >= 0.
    inertia : float
        J, inertia at the output shaft (kg·m²), > 0.
    disturbance_percent : float
        Standard deviation of the load disturbance, as the PWM percentage
        that gives the same torque at stall, >= 0.
    disturbance_time : float
        Its correlation time (s), > 0.
    timing_jitter : float
        Standard deviation (s) of the instants at which the acquisition loop
        reads the counter around the nominal ones, >= 0; eq. 10 divides by
        the nominal sample time regardless.
    encoder_ppr : int
        Encoder counts per output revolution, >= 1 (the paper's 4480, :data:`cdpr.units.PAPER_ENCODER_PPR`).
    """

    supply_voltage: float
    resistance: float
    inductance: float
    torque_constant: float
    back_emf_constant: float
    coulomb_torque: float
    viscous_friction: float
    inertia: float
    disturbance_percent: float = 0.5
    disturbance_time: float = 0.2
    timing_jitter: float = 0.75e-3
    encoder_ppr: int = PAPER_ENCODER_PPR

    def __post_init__(self) -> None:
        for name in ("supply_voltage", "resistance", "torque_constant", "back_emf_constant", "inertia"):
            positive(name, getattr(self, name))
        for name in ("inductance", "coulomb_torque", "viscous_friction"):
            non_negative(name, getattr(self, name))
        non_negative("disturbance_percent", self.disturbance_percent, "PWM %")
        positive("disturbance_time", self.disturbance_time, "s")
        non_negative("timing_jitter", self.timing_jitter, "s")
        integer("encoder_ppr", self.encoder_ppr, lo=1)

    @classmethod
    def from_datasheet(cls, mechanical_time_constant: float = 0.53, coulomb_share: float = 0.2,
                       inductance: float = 1.5e-3) -> MotorParams:
        """The paper's motor (Table 3) with an assumed inertia, friction split and inductance.

        R = V / I_stall and k_t = T_stall / I_stall. The free-running current
        only overcomes friction, k_t I_free = T_c + b ω_free, of which the
        Coulomb part is ``coulomb_share``; then k_e = (V - R I_free) / ω_free.
        Table 3 gives no inertia: J follows from ``mechanical_time_constant``,
        J = τ (k_t k_e / R + b).

        Parameters
        ----------
        mechanical_time_constant : float
            τ_m (s), > 0.
        coulomb_share : float
            Fraction of the free-running friction that is Coulomb, in [0, 1].
        inductance : float
            L (H), >= 0.
        """
        mechanical_time_constant = positive("mechanical_time_constant", mechanical_time_constant, "s")
        coulomb_share = real("coulomb_share", coulomb_share, lo=0.0, hi=1.0)
        volts = PAPER.value("motor.voltage")
        i_stall, i_free = PAPER.value("motor.stall_current"), PAPER.value("motor.free_current")
        free_speed = rpm_to_rad_s(PAPER.value("motor.free_speed_rpm"))
        resistance = volts / i_stall
        k_t = PAPER.value("motor.stall_torque") / i_stall
        k_e = (volts - resistance * i_free) / free_speed
        friction = k_t * i_free
        b = (1 - coulomb_share) * friction / free_speed
        inertia = mechanical_time_constant * (k_t * k_e / resistance + b)
        return cls(volts, resistance, inductance, k_t, k_e, coulomb_share * friction, b, inertia)

    @classmethod
    def first_order(cls, gain: float, pole: float) -> MotorParams:
        """A frictionless motor without inductance: exactly ``gain/(s + pole)``.

        Parameters
        ----------
        gain : float
            Output speed in degrees per second per PWM percent, per second
            (the chapter's reading of eq. 11), > 0.
        pole : float
            Mechanical pole (1/s), > 0.
        """
        gain, pole = positive("gain", gain), positive("pole", pole, "1/s")
        base = cls.from_datasheet()
        # dc gain (rad/s per %) = V_s / (100 k_e); pole = k_t k_e / (J R)
        k_e = base.supply_voltage * pole / (100.0 * math.radians(gain))
        return replace(base, inductance=0.0, coulomb_torque=0.0, viscous_friction=0.0, back_emf_constant=k_e,
                       inertia=base.torque_constant * k_e / (pole * base.resistance))

    def holding_current(self, torque: float) -> float:
        """Current (A) that holds ``torque`` (N·m, at the output) at rest: ``|τ| / k_t``, friction neglected.

        Parameters
        ----------
        torque : float
            The torque held (N·m), finite.

        Examples
        --------
        Table 3's motor holding its stall torque draws its stall current:

        >>> from cdpr.identification.synthetic import MotorParams
        >>> round(MotorParams.from_datasheet().holding_current(1.42), 6)
        5.0
        """
        return abs(real("torque", torque, unit="N·m")) / self.torque_constant

    def holding_power(self, torque: float) -> float:
        """Heat (W) in the winding while the motor holds ``torque`` at rest: ``R (τ / k_t)²``.

        A motor at rest does no work, so this is all the electrical power it draws (friction neglected).

        Parameters
        ----------
        torque : float
            The torque held (N·m), finite.
        """
        return self.resistance * self.holding_current(torque) ** 2

    @property
    def dead_band_percent(self) -> float:
        """PWM (percent) below which the motor stays stuck: 100 R T_c / (k_t V_s)."""
        return 100.0 * self.resistance * self.coulomb_torque / (self.torque_constant * self.supply_voltage)

    @property
    def mechanical_pole(self) -> float:
        """(k_t k_e / R + b) / J (1/s)."""
        return (self.torque_constant * self.back_emf_constant / self.resistance + self.viscous_friction) / self.inertia

    @property
    def speed_per_percent(self) -> float:
        """Slope of steady speed against PWM outside the dead band (rad/s per %)."""
        return self.supply_voltage / (100.0 * (self.back_emf_constant
                                               + self.resistance * self.viscous_friction / self.torque_constant))


def _step_schedule(levels: ArrayLike, hold_time: float = 3.0,
                  dt: float = PAPER_DT) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """A staircase of PWM steps sampled every ``dt``.

    Parameters
    ----------
    levels : sequence of float
        PWM (percent) of each stair, in order.
    hold_time : float
        How long each level is held (s), > 0.
    dt : float
        Sampling period (s), > 0; the paper's 0.01 (:data:`cdpr.units.PAPER_DT`).

    Returns
    -------
    t : ndarray
        Sample times (s) from 0.
    pwm : ndarray
        PWM (percent) applied from each sample to the next.
    """
    hold_time, dt = positive("hold_time", hold_time, "s"), positive("dt", dt, "s")
    per = int(round(hold_time / dt))
    pwm = np.repeat(np.asarray(levels, dtype=float), per)
    return np.arange(pwm.size, dtype=float) * dt, pwm


def _disturbance(n: int, motor: MotorParams, step: float, rng: np.random.Generator) -> NDArray[np.float64]:
    phi = math.exp(-step / motor.disturbance_time)
    white = rng.standard_normal(n) * motor.disturbance_percent * math.sqrt(1 - phi**2)
    white[0] = rng.standard_normal() * motor.disturbance_percent
    return lfilter([1.0], [1.0, -phi], white)


def _moving_update(m: MotorParams, step: float) -> np.ndarray:
    """Exact discretisation over ``step`` of [i, ω, θ] (or [ω, θ] if L = 0) with inputs [V, T_load]."""
    if m.inductance > 0:
        a = np.array([[-m.resistance / m.inductance, -m.back_emf_constant / m.inductance, 0.0],
                      [m.torque_constant / m.inertia, -m.viscous_friction / m.inertia, 0.0], [0.0, 1.0, 0.0]])
        b = np.array([[1 / m.inductance, 0.0], [0.0, 1 / m.inertia], [0.0, 0.0]])
    else:
        p = m.mechanical_pole
        a = np.array([[-p, 0.0], [1.0, 0.0]])
        b = np.array([[m.torque_constant / (m.inertia * m.resistance), 1 / m.inertia], [0.0, 0.0]])
    n, k = b.shape
    big = np.zeros((n + k, n + k))
    big[:n, :n], big[:n, n:] = a, b
    return expm(big * step)[:n]


def _simulate_motor(motor: MotorParams, t: ArrayLike, pwm_percent: ArrayLike,
                    seed: int = 0) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Output-shaft angle (rad) and speed (rad/s) at each sample of a PWM experiment.

    The PWM is held between samples; each sample period is integrated in
    ten exact linear sub-steps, with friction constant over a sub-step and
    the shaft sticking when it stops and the torque cannot break it free.

    Parameters
    ----------
    motor : MotorParams
        The plant and its load disturbance (its encoder fields are not used here).
    t : array_like
        Uniform sample times (s), from the start of the experiment (motor at rest).
    pwm_percent : array_like
        PWM command (percent) held from each sample to the next; clipped to ±100.
    seed : int
        Seed of the disturbance.

    Returns
    -------
    angle : ndarray
        The true angle (rad) at each time in ``t``, 0 at ``t[0]``.
    speed : ndarray
        The true angular speed (rad/s) at each time in ``t``.
    """
    t, u = np.asarray(t, float), np.clip(np.asarray(pwm_percent, float), -100.0, 100.0)
    step = (t[1] - t[0]) / _SUBSTEPS
    volts = np.repeat(u[:-1], _SUBSTEPS) * motor.supply_voltage / 100.0
    rng = np.random.default_rng(integer("seed", seed, lo=0))
    dist = _disturbance(volts.size, motor, step, rng) * (motor.torque_constant * motor.supply_voltage
                                                         / (100.0 * motor.resistance))
    phi = _moving_update(motor, step).tolist()
    stuck_decay = math.exp(-step * motor.resistance / motor.inductance) if motor.inductance > 0 else 0.0
    electric = motor.inductance > 0
    i = w = th = 0.0
    stuck = True
    angle, speed = np.zeros(t.size), np.zeros(t.size)
    for n, (v, d) in enumerate(zip(volts.tolist(), dist.tolist(), strict=True)):
        if stuck:
            drive = motor.torque_constant * (i if electric else v / motor.resistance) + d
            stuck = abs(drive) <= motor.coulomb_torque
            if stuck:
                i = v / motor.resistance + (i - v / motor.resistance) * stuck_decay
            friction = -math.copysign(motor.coulomb_torque, drive)
        else:
            friction = -math.copysign(motor.coulomb_torque, w)
        if not stuck:
            load = d + friction
            if electric:
                i, w_new, th = (phi[0][0] * i + phi[0][1] * w + phi[0][3] * v + phi[0][4] * load,
                                phi[1][0] * i + phi[1][1] * w + phi[1][3] * v + phi[1][4] * load,
                                phi[2][0] * i + phi[2][1] * w + th + phi[2][3] * v + phi[2][4] * load)
            else:
                w_new, th = (phi[0][0] * w + phi[0][2] * v + phi[0][3] * load,
                             phi[1][0] * w + th + phi[1][2] * v + phi[1][3] * load)
            if motor.coulomb_torque > 0 and w_new * w < 0:
                w_new, stuck = 0.0, True
            w = w_new
        if (n + 1) % _SUBSTEPS == 0:
            angle[(n + 1) // _SUBSTEPS], speed[(n + 1) // _SUBSTEPS] = th, w
    return angle, speed


def _synthetic_counts(motor: MotorParams, t: ArrayLike, pwm_percent: ArrayLike, seed: int = 0) -> NDArray[np.int64]:
    """Encoder counts per sample, as the acquisition board would log them.

    Simulates ``motor`` (:func:`_simulate_motor`), reads the angle at
    instants jittered by ``motor.timing_jitter`` and quantises it with a
    ``motor.encoder_ppr`` encoder of random phase (:func:`_encoder_counts`).

    Parameters
    ----------
    motor : MotorParams
        The plant, its disturbance, jitter and encoder.
    t, pwm_percent : array_like
        Uniform sample times (s) and the PWM (percent) held from each.
    seed : int
        Seed of every random draw.

    Returns
    -------
    ndarray of int
        Counts per sample (0 for the first).
    """
    angle, speed = _simulate_motor(motor, t, pwm_percent, seed)
    rng = np.random.default_rng([seed, 1])
    read = angle + speed * rng.normal(0.0, motor.timing_jitter, angle.size)
    read[0] = 0.0
    return _encoder_counts(read, motor.encoder_ppr, float(rng.uniform()))


def _encoder_counts(angle_rad: ArrayLike, encoder_ppr: int = PAPER_ENCODER_PPR,
                    phase: float = 0.0) -> NDArray[np.int64]:
    """Counts per sample of an ideal quadrature encoder (the raw input of eq. 10).

    Parameters
    ----------
    angle_rad : array_like
        Shaft angle (rad) at each sample.
    encoder_ppr : int
        Counts per revolution, >= 1 (the paper's 4480).
    phase : float
        Encoder phase at angle 0, in counts, in [0, 1).

    Returns
    -------
    ndarray of int
        Counts registered between consecutive samples; 0 for the first sample.
    """
    integer("encoder_ppr", encoder_ppr, lo=1)
    real("phase", phase, lo=0.0, hi=1.0, hi_open=True, unit="counts")
    total = np.floor(np.asarray(angle_rad, dtype=float) * (encoder_ppr / math.tau) + phase).astype(np.int64)
    return np.diff(total, prepend=total[0])
