"""A DC gearmotor's torque–speed line and the check of required operating points against it (paper §3.2).

The paper picks its motor (Table 3) by setting Table 2's requirement beside
the gearmotor's rated figures. :class:`MotorSpec` is the gearmotor's linear
torque–speed line at its output shaft, :func:`motor_check` places signed
operating points (torque, speed) on it, quadrant by quadrant
(motoring and braking): a drum paying cable out under the hanging payload is
*braking*, and the line extended into that quadrant allows more than the
stall torque.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import one_of, real, real_array
from ..paper import PAPER
from ..units import rpm_to_rad_s

__all__ = ["MotorSpec", "MotorCheck", "motor_check"]

# The quadrants of the torque–speed plane motor_check tells apart.
_QUADRANTS = ("motoring", "braking")


@dataclass(frozen=True)
class MotorSpec:
    """A DC gearmotor's linear torque–speed line at its output shaft.

    Parameters
    ----------
    stall_torque : float
        Torque at zero speed (N·m), > 0.
    free_speed : float
        Speed at zero torque (rad/s), > 0.
    name : str
        A label.

    Notes
    -----
    The line is the steady state of a DC motor at its full voltage V:
    ``V = R i + k ω`` and ``τ = k i`` give ``τ = (k V - k² ω)/R
    = τ_s (1 - ω/ω_0)`` with ``τ_s = k V/R`` and ``ω_0 = V/k``, ω counted in
    the sense of τ. In the *motoring* quadrant (τ·ω > 0) it bounds the torque
    from above, falling to 0 at the free speed. In the *braking* quadrant
    (τ·ω < 0: the load turns the shaft against the motor's torque, e.g. a
    drum paying cable out under a hanging payload) the back-EMF adds to the
    supply instead of opposing it, the current exceeds the stall current and
    the same line, extended to ω < 0, gives ``τ_s (1 + |ω|/ω_0)``: more than
    the stall torque. :meth:`available_torque` uses this extension; it
    ignores the driver's current limit and the gearbox's efficiency, which
    differ between driving and being back-driven.
    """

    stall_torque: float
    free_speed: float
    name: str = ""

    def __post_init__(self) -> None:
        real("stall_torque", self.stall_torque, lo=0.0, lo_open=True, unit="N m")
        real("free_speed", self.free_speed, lo=0.0, lo_open=True, unit="rad/s")

    @classmethod
    def from_paper(cls) -> MotorSpec:
        """The prototype's 70:1 gearmotor at 12 V (the paper's Table 3)."""
        return cls(float(PAPER.value("motor.stall_torque")),
                   rpm_to_rad_s(float(PAPER.value("motor.free_speed_rpm"))),
                   f"{PAPER.value('motor.gear_ratio')}:1 gearmotor at {PAPER.value('motor.voltage'):g} V "
                   "(Table 3)")

    def speed_at(self, torque: ArrayLike) -> NDArray[np.float64]:
        """Speed reached under ``torque`` (N·m) when motoring: ``ω_0 (1 - τ/τ_s)`` (rad/s).

        Parameters
        ----------
        torque : array_like
            Torque (N·m).
        """
        return self.free_speed * (1.0 - np.asarray(torque, dtype=float) / self.stall_torque)

    def available_torque(self, speed: ArrayLike, quadrant: str = "motoring") -> NDArray[np.float64]:
        """Largest |torque| (N·m) at |speed| ``speed`` (rad/s) in ``quadrant``.

        ``τ_s (1 - |ω|/ω_0)`` motoring (0 beyond the free speed),
        ``τ_s (1 + |ω|/ω_0)`` braking (the line extended, see Notes).

        Parameters
        ----------
        speed : array_like
            Speed (rad/s); its magnitude is used.
        quadrant : {"motoring", "braking"}
            ``"motoring"`` (τ·ω > 0) or ``"braking"`` (τ·ω < 0).
        """
        one_of("quadrant", quadrant, _QUADRANTS)
        sign = 1.0 if quadrant == "braking" else -1.0
        return np.maximum(self.stall_torque * (1.0 + sign * np.abs(np.asarray(speed, float)) / self.free_speed),
                          0.0)

    def stall_share(self, torque: ArrayLike) -> float | NDArray[np.float64]:
        """``|torque| / τ_s``: a torque as a share of the stall torque (1).

        Parameters
        ----------
        torque : array_like
            Torque (N·m).
        """
        share = np.abs(np.asarray(torque, dtype=float)) / self.stall_torque
        return float(share) if share.ndim == 0 else share

    def stall_shortfall_percent(self, torque: ArrayLike) -> float | NDArray[np.float64]:
        """How far the stall torque falls short of ``torque``, in % of the torque: ``100 (1 - τ_s / |torque|)``
        (< 0 when the stall torque suffices).

        Parameters
        ----------
        torque : array_like
            Torque (N·m), ≠ 0.
        """
        return 100.0 * (1.0 - 1.0 / self.stall_share(torque))

    @property
    def max_power(self) -> float:
        """Peak mechanical power, at half the stall torque and half the free speed (W)."""
        return 0.25 * self.stall_torque * self.free_speed


@dataclass(frozen=True)
class MotorCheck:
    """Where a required operating point lies against a motor's torque–speed line.

    Attributes
    ----------
    motor : MotorSpec
    torque, speed : float
        The (worst) operating point checked, signed as given (N·m, rad/s).
    quadrant : str
        ``"motoring"`` (τ·ω ≥ 0: the motor delivers power) or ``"braking"``
        (τ·ω < 0: the load drives the motor, which absorbs power).
    load : float
        ``|τ|/τ_s + |ω|/ω_0`` motoring, ``|τ|/τ_s - |ω|/ω_0`` braking: ≤ 1 on
        or under the line (extended into the braking quadrant).
    torque_available : float
        Largest |torque| at |speed| in the quadrant (N·m),
        :meth:`MotorSpec.available_torque`.
    speed_available : float
        Motoring: the speed reached under |torque|, ``ω_0 (1 - |τ|/τ_s)``
        (rad/s). Braking: ``inf``, the extended line sets no upper speed
        (the torque it allows grows with speed).
    label : str
        What was checked, as the command line and the sizing explorer name it (:func:`cdpr.motor_checks`); ""
        for a bare :func:`motor_check`.
    """

    motor: MotorSpec
    torque: float
    speed: float
    quadrant: str
    load: float
    torque_available: float
    speed_available: float
    label: str = ""

    @property
    def ok(self) -> bool:
        """True when the operating point lies on or under the line."""
        return self.load <= 1.0

    @property
    def torque_margin(self) -> float:
        """``torque_available / |torque| - 1``: the fraction of torque to spare (< 0: short)."""
        return self.torque_available / abs(self.torque) - 1.0 if self.torque != 0 else math.inf

    @property
    def speed_margin(self) -> float:
        """``speed_available / |speed| - 1``: the fraction of speed to spare (< 0: short; ``inf`` braking)."""
        return self.speed_available / abs(self.speed) - 1.0 if self.speed != 0 else math.inf


def motor_check(motor: MotorSpec, torque: ArrayLike, speed: ArrayLike, label: str = "") -> MotorCheck:
    """Check operating points against ``motor``'s linear torque–speed line, quadrant by quadrant.

    Parameters
    ----------
    motor : MotorSpec
    torque, speed : array_like
        Required torque (N·m) and speed (rad/s), *signed in one common sense
        of rotation* (either, as long as both use it), broadcast. τ·ω > 0 is
        motoring, τ·ω < 0 braking; τ·ω = 0 is checked as motoring (the
        stricter line). E.g. for a drum whose torque pulls cable in and whose
        speed is counted paying out (``drum_speed`` of :class:`cdpr.sizing.SizingResult`), pass
        ``(torque, -speed)``: lowering the payload is then braking. The point
        with the largest load is reported.
    label : str
        What is checked (:attr:`MotorCheck.label`).

    Returns
    -------
    MotorCheck
        ``load = |τ|/τ_s + s·|ω|/ω_0`` with s = +1 motoring, -1 braking:
        ``load ≤ 1`` ⇔ ``|τ| ≤ τ_s (1 - s·|ω|/ω_0)``, the line (extended
        into the braking quadrant, :class:`MotorSpec`'s Notes).
    """
    tau, om = np.broadcast_arrays(real_array("torque", torque, unit="N m"), real_array("speed", speed, unit="rad/s"))
    braking = tau * om < 0
    load = np.abs(tau) / motor.stall_torque + np.where(braking, -1.0, 1.0) * np.abs(om) / motor.free_speed
    k = np.unravel_index(np.argmax(load), load.shape)
    t_k, w_k = float(tau[k]), float(om[k])
    quadrant = _QUADRANTS[int(braking[k])]
    w_avail = math.inf if quadrant == "braking" else float(motor.speed_at(abs(t_k)))
    return MotorCheck(motor, t_k, w_k, quadrant, float(load[k]), float(motor.available_torque(w_k, quadrant)),
                      w_avail, label)
