"""The 70:1 gear between motor and drum: its two efficiencies, and what eq. 11 implies through it (Table 3).

:class:`Transmission` is where the drum's load torque enters the drive
(:func:`cdpr.simulate_drive`): how much of it reaches the motor depends on
which side turns the gear. :func:`reflected_dynamics` reads eq. 11's time
constant through the gear as an inertia and a damping, and sets them beside
a rotor of Table 3's size.

Two efficiencies
----------------
Let ``τ_g`` be the rotor's torque carried losslessly to the drum (``N τ_rotor``)
and ``τ_L`` the load at the drum. A gear loses power to friction in both
directions, but not equally:

- **driving** (the motor turns the gear, lifting): the drum gets
  ``η_d τ_g``; Table 3's stall torque and eq. 11 were measured at the output
  shaft, so they are already net of ``η_d``: with ``τ_m = η_d τ_g`` (the
  torque of the torque–speed line, :mod:`cdpr.identification.motor_model`),
  ``J ω̇ = τ_m - τ_L``;
- **back-driving** (the load turns the gear, lowering): the rotor gets
  ``η_b τ_L``, so ``τ_g = η_b τ_L`` holds it and, on the same scale,
  ``J ω̇ = τ_m - η_d η_b τ_L``.

In the drive's input unit (PWM %, ``d = 100 τ_L / τ_stall``, :func:`cdpr.identification.load_input`)
the motor feels the load ``d`` while it lifts and ``λ d`` while it lowers,
with the *back-driving factor* ``λ = η_d η_b``. At standstill every input
between ``λ d`` and ``d`` is held by the gear's friction. :meth:`Transmission.net_input`
is that static band: the net input is ``u - d`` beyond the driving edge,
``u - λ d`` beyond the back-driving edge and 0 between them. For ``η_b <= 0``
(a self-locking gear, ``λ <= 0``) the load alone cannot turn the gear: the
motor must push it down with ``|λ| d``.

The lossless gear, ``η_d = η_b = 1`` (``λ = 1``), is the drive's default and
the assumption of every chapter before the mechanism study of chapter 4: the
load reaches the motor undiminished in both directions. With Table 3's
torque net of the gear's losses that is the most back-drivable gear there
is; ``λ`` of any real gear is ``η_d η_b < η_d``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import integer, positive, real
from ..identification.motor_model import Motor, paper_motor
from ..paper import PAPER
from ..units import rpm_to_rad_s

__all__ = [
    "Transmission",
    "reflected_dynamics",
]


@dataclass(frozen=True)
class Transmission:
    """A gear with a driving and a separate back-driving efficiency (see the module's docstring).

    Attributes
    ----------
    driving_efficiency : float
        η_d, in (0, 1]: the share of the motor's power that reaches the drum when the motor lifts.
    backdriving_efficiency : float
        η_b, at most 1: the share of the load's power that reaches the motor when the load lowers;
        ``<= 0``: the gear is self-locking.
    reflected : dict of str → float
        What eq. 11 implies through the gear (:func:`reflected_dynamics`; empty otherwise, and left out of comparisons):
        ``time_constant`` (s); ``inertia`` J and ``damping`` b at the drum (kg·m², N·m·s/rad), ``pole · J`` the slope of
        the model's torque–speed line; the back-EMF's ``electrical_damping`` ``τ_stall / ω_free`` (N·m·s/rad);
        ``gear_ratio`` N; ``rotor_inertia`` ``J / N²``, the rotor inertia J needs through a lossless gear, and
        ``lossy_rotor_inertia`` ``J / (η_d N²)`` through this one (kg·m²); ``solid_motor_inertia`` ``m D² / 8`` (kg·m²),
        Table 3's whole motor mass as a solid cylinder of its diameter spinning with the rotor, a bound no rotor
        reaches; ``rotor_share`` and ``lossy_rotor_share``, the two rotor inertias over that bound (0–1 for a physical
        rotor); ``bound_time_constant``, the time constant (s) with the bound's inertia at the rotor, a lossless gear
        and the electrical damping, and ``lossy_bound_time_constant``, the same through this gear (``η_d N² J_bound /
        b``).

    Examples
    --------
    A spur gear 40 % efficient both ways feels 16 % of the load while lowering; a worm gear with η_b = -0.5
    must be driven down:

    >>> from cdpr.control.transmission import Transmission
    >>> worm = Transmission(0.4, -0.5)
    >>> round(Transmission(0.4, 0.4).backdrive_factor, 2), worm.self_locking
    (0.16, True)
    """

    driving_efficiency: float = 1.0
    backdriving_efficiency: float = 1.0
    reflected: dict[str, float] = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "driving_efficiency",
                           real("driving_efficiency", self.driving_efficiency, lo=0.0, lo_open=True, hi=1.0))
        eta_b = real("backdriving_efficiency", self.backdriving_efficiency, hi=1.0, unit="<= 0: self-locking")
        object.__setattr__(self, "backdriving_efficiency", eta_b)

    @classmethod
    def from_datasheet(cls, stages: int = 4, subtract_free_current: bool = False) -> Transmission:
        """Table 3's gear motor: η_d from its datasheet, η_b of ``stages`` equal stages of that η_d.

        η_d is ``k_t / k_e`` at the output shaft (chapter 3.3.1): ``k_t = τ_stall / I_stall`` and
        ``k_e = (V - R I_free) / ω_free`` with ``R = V / I_stall``
        (:meth:`cdpr.identification.MotorParams.from_datasheet`). The ratio holds every loss between the windings
        and the output shaft, the motor's own friction as well as the gear's; charging the free-running current to
        the motor's friction (``k_t = τ_stall / (I_stall - I_free)``) leaves a little more to the gear. With losses
        proportional to the tooth load, a stage that passes ``η_s`` of the power forwards passes ``2 - 1/η_s``
        backwards, ``η_s = η_d^(1/n)``: η_b = ``(2 - 1/η_s)^n``; a stage with ``η_s <= 1/2`` self-locks, and η_b is
        then at most 0 (the first such stage already holds).

        Parameters
        ----------
        stages : int
            n, the number of equal stages, >= 1 (4 by default: the book's assumption for a 70:1 spur gear).
        subtract_free_current : bool
            Use ``I_stall - I_free`` in ``k_t`` (False by default: the book's η_d).

        Examples
        --------
        η_d = 0.395; in four stages each passes 0.793 forwards and 0.739 backwards, 0.30 for the train:

        >>> gear = Transmission.from_datasheet()
        >>> round(gear.driving_efficiency, 3), round(gear.backdriving_efficiency, 3)
        (0.395, 0.298)
        >>> lossless = Transmission.from_datasheet(subtract_free_current=True)
        >>> round(lossless.driving_efficiency, 3)
        0.421
        """
        eta = _datasheet_efficiency(subtract_free_current)
        return cls(eta, _staged_backdriving_efficiency(eta, stages))

    @property
    def backdrive_factor(self) -> float:
        """λ = η_d η_b: the share of the load the motor feels while the load back-drives the gear."""
        return self.driving_efficiency * self.backdriving_efficiency

    @property
    def self_locking(self) -> bool:
        """Whether the load cannot turn the gear by itself (η_b <= 0)."""
        return self.backdriving_efficiency <= 0

    def net_input(self, u: ArrayLike, load: ArrayLike) -> NDArray[np.float64]:
        """The input that accelerates the motor, PWM %: ``u`` less the load the gear passes on.

        Parameters
        ----------
        u : array_like
            The motor's input (PWM %).
        load : array_like
            The load opposing positive motion, in input units (``100 τ_L / τ_stall``), broadcast with ``u``.

        Returns
        -------
        ndarray
            ``u - e`` outside the band between the edges ``load`` and ``λ load``, ``e`` the nearer edge;
            0 inside it (the gear holds).
        """
        u, d = np.broadcast_arrays(np.asarray(u, dtype=float), np.asarray(load, dtype=float))
        back = self.backdrive_factor * d
        lo, hi = np.minimum(d, back), np.maximum(d, back)
        return np.where(u > hi, u - hi, np.where(u < lo, u - lo, 0.0))


def _net_input(u: float, d: float, factor: float) -> float:
    """:meth:`Transmission.net_input` on plain floats (the drive's inner loop)."""
    back = factor * d
    lo, hi = (d, back) if d <= back else (back, d)
    if u > hi:
        return u - hi
    if u < lo:
        return u - lo
    return 0.0


def reflected_dynamics(motor: Motor | None = None, stall_torque: float | None = None,
                       free_speed_rpm: float | None = None, gear_ratio: float | None = None,
                       motor_mass: float | None = None, motor_diameter: float | None = None,
                       driving_efficiency: float | None = None) -> Transmission:
    """Eq. 11's ``K / (s + p)`` as ``J ω̇ = τ_m - b ω`` through the gear (degree reading, Table 3's motor).

    With ``τ_m = τ_stall u / 100`` (:mod:`cdpr.identification.motor_model`), eq. 11 is
    ``J ω̇ = (τ_stall / 100) u - p J ω``: ``J = τ_stall / (100 K)``
    (:meth:`cdpr.identification.Motor.inertia`) and ``b = p J``.
    A DC motor's own damping at the drum is its torque–speed slope ``τ_stall / ω_free``; the rotor inertia
    seen at the drum is ``N² J_rotor`` through a lossless gear and ``η_d N² J_rotor`` through one of driving
    efficiency η_d: the rotor's torque less what accelerates it, ``τ_e - J_rotor N ω̇``, reaches the drum
    multiplied by ``η_d N`` (the module's convention), so ``J = η_d N² J_rotor`` when the rotor carries it all.
    The gear back-drives as four equal stages of η_d (:meth:`Transmission.from_datasheet`).

    Parameters
    ----------
    motor : Motor, optional
        Defaults to eq. 11 (:func:`cdpr.paper_motor`).
    stall_torque, free_speed_rpm, gear_ratio, motor_mass, motor_diameter : float, optional
        Table 3's 1.42 N·m, 150 rpm, 70, 0.22 kg and 0.037 m by default; each > 0.
    driving_efficiency : float, optional
        η_d, in (0, 1]; by default the datasheet's (:meth:`Transmission.from_datasheet`, 0.40).

    Returns
    -------
    Transmission
        The gear of efficiency η_d with its ``reflected`` values filled.
    """
    motor = paper_motor() if motor is None else motor
    v = PAPER.value
    values = {"stall_torque": v("motor.stall_torque") if stall_torque is None else stall_torque,
              "free_speed_rpm": v("motor.free_speed_rpm") if free_speed_rpm is None else free_speed_rpm,
              "gear_ratio": v("motor.gear_ratio") if gear_ratio is None else gear_ratio,
              "motor_mass": v("motor.mass") if motor_mass is None else motor_mass,
              "motor_diameter": v("motor.diameter") if motor_diameter is None else motor_diameter}
    values = {name: positive(name, value) for name, value in values.items()}
    eta = _datasheet_efficiency() if driving_efficiency is None else driving_efficiency
    eta = real("driving_efficiency", eta, lo=0.0, lo_open=True, hi=1.0)
    tau_s, n = values["stall_torque"], values["gear_ratio"]
    inertia = motor.inertia(tau_s)
    rotor, bound = inertia / n ** 2, values["motor_mass"] * values["motor_diameter"] ** 2 / 8.0
    electrical = tau_s / rpm_to_rad_s(values["free_speed_rpm"])
    reflected = {"time_constant": 1.0 / motor.pole, "inertia": inertia, "damping": motor.pole * inertia,
                 "electrical_damping": electrical, "gear_ratio": float(n), "rotor_inertia": rotor,
                 "lossy_rotor_inertia": rotor / eta, "solid_motor_inertia": bound, "rotor_share": rotor / bound,
                 "lossy_rotor_share": rotor / eta / bound, "bound_time_constant": bound * n ** 2 / electrical,
                 "lossy_bound_time_constant": eta * (bound * n ** 2 / electrical)}
    return Transmission(eta, _staged_backdriving_efficiency(eta, 4), reflected)


def _datasheet_efficiency(subtract_free_current: bool = False) -> float:
    """η_d of Table 3's gear motor from its datasheet: ``k_t / k_e`` at the output shaft (chapter 3.3.1).

    ``k_t = τ_stall / I_stall`` and ``k_e = (V - R I_free) / ω_free`` with ``R = V / I_stall``
    (:meth:`cdpr.identification.MotorParams.from_datasheet`). The ratio holds every loss between the windings and the
    output shaft, the motor's own friction as well as the gear's; charging the free-running current to the
    motor's friction (``k_t = τ_stall / (I_stall - I_free)``) leaves a little more to the gear.

    Parameters
    ----------
    subtract_free_current : bool
        Use ``I_stall - I_free`` in ``k_t`` (False by default: the book's η_d).

    Examples
    --------
    >>> round(_datasheet_efficiency(), 3)
    0.395
    >>> round(_datasheet_efficiency(subtract_free_current=True), 3)
    0.421
    """
    v = PAPER.value
    volts, i_stall, i_free = v("motor.voltage"), v("motor.stall_current"), v("motor.free_current")
    k_e = (volts - volts / i_stall * i_free) / rpm_to_rad_s(v("motor.free_speed_rpm"))
    return v("motor.stall_torque") / (i_stall - (i_free if subtract_free_current else 0.0)) / k_e


def _staged_backdriving_efficiency(driving_efficiency: float, stages: int) -> float:
    """Back-driving efficiency of ``stages`` equal stages of total driving efficiency η_d: ``(2 - 1/η_s)^n``.

    With losses proportional to the tooth load, a stage that passes ``η_s`` of the power forwards passes
    ``2 - 1/η_s`` backwards (the friction that took ``1 - η_s`` of the input now takes ``(1 - η_s)/η_s`` of the
    output side's power), ``η_s = η_d^(1/n)``. A stage with ``η_s <= 1/2`` self-locks: the result is then at
    most 0 (the first such stage already holds; its sign is not a back-driving efficiency of the train).

    Parameters
    ----------
    driving_efficiency : float
        η_d of the whole train, in (0, 1].
    stages : int
        n, >= 1.

    Examples
    --------
    Table 3's 0.40 in four stages: each 0.795 forwards, 0.743 backwards, 0.30 for the train; in one stage it
    self-locks (2 - 1/0.40 = -0.5):

    >>> round(_staged_backdriving_efficiency(0.4, 4), 3)
    0.304
    >>> _staged_backdriving_efficiency(0.4, 1)
    -0.5
    """
    eta = real("driving_efficiency", driving_efficiency, lo=0.0, lo_open=True, hi=1.0)
    n = integer("stages", stages, lo=1)
    stage = 2.0 - 1.0 / eta ** (1.0 / n)
    return stage if stage <= 0 else stage ** n
