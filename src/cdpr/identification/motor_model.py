"""Eq. 11–12: the identified motor as a model, and the load torque as its input (paper §3.3.1).

One class, :class:`Motor`, holds eq. 11's first-order velocity model
``gain / (s + pole)`` and builds eq. 12's position model ``gain / (s² + pole s)``
from it; the identification's fits (:class:`cdpr.identification.FitResult`) and the
drive (:func:`cdpr.simulate_drive`, which takes anything with ``gain`` and
``pole``) use it.

Units
-----
The plant is eq. 12 as printed, ``17.18 / (s² + 1.933 s)``, read as chapter
3.3.1 reads eq. 11: speed in **degrees per second** per PWM percent, so the
position is in **degrees** of the output shaft per PWM percent. This is the
only reading under which the linear model's speed at 100 % PWM (889 °/s =
148 rpm) matches the motor's 150 rpm free speed (Table 3); Table 4's
controllers then read the error in degrees too, which gives the paper's
1.5 s loops (settling times depend only on the controller reading position
in eq. 12's own unit; see :mod:`cdpr.control.pid`). ``math.radians``
converts to SI at the edges; 2π/60 rad (:func:`cdpr.units.rpm_to_rad_s` of 1) is the position unit of
the literal reading (eq. 11 in rpm, eq. 12 in rpm·s), which chapter 3.3.2
shows to be six times off.

Load torque
-----------
We read eq. 11 as identified on a motor turning freely (our inference: the paper
does not say what the drum carried during the identification). A torque ``τ_L`` at the
drum (N·m, opposing positive rotation) enters where a DC motor feels it,
through Table 3's PWM-to-torque relation: the plant is driven by
``u - 100 τ_L / τ_stall`` (:func:`load_input`). Derivation: a DC motor fed
``u`` % of the supply voltage gives the torque ``τ_m = τ_stall (u/100 - ω/ω_free)``
(the linear torque–speed line, stall torque at rest and full PWM, free speed
without load), so its output shaft of inertia ``J`` obeys
``J ω̇ = τ_m - τ_L = (τ_stall/100) (u - 100 τ_L/τ_stall) - (τ_stall/ω_free) ω``.
That is eq. 11, ``ω̇ = K u - p ω``, with ``K = τ_stall / (100 J)``,
``p = τ_stall / (J ω_free)`` and the input ``u - 100 τ_L/τ_stall``; its
steady state ``ω = (K/p)(u - 100 τ_L/τ_stall)`` is the torque–speed line
again because ``100 K/p`` (889 °/s in our reading) is the free speed (900 °/s,
1.2 % apart). At rest, 100 % PWM balances ``τ_stall`` = 1.42 N·m under any
reading of the units. The same relation gives the inertia the identified
model implies, ``J = τ_stall / (100 K)`` (:meth:`Motor.inertia`). How the load
reaches the motor through the gear is :class:`cdpr.control.Transmission`'s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control as ct
import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import positive, real_array
from ..paper import PAPER
from ..units import deg_s_to_rpm, rad_s_to_rpm

__all__ = [
    "Motor",
    "paper_motor",
    "load_input",
]


@dataclass(frozen=True)
class Motor:
    """Eq. 11's first-order velocity model ``gain / (s + pole)`` of a geared DC motor, and eq. 12 from it.

    Parameters
    ----------
    gain : float
        Velocity gain, °/s per (PWM % · s) in our reading (unit of the output per unit input per second in
        general); the paper's 17.18 (eq. 11), finite and > 0.
    pole : float
        Velocity pole, 1/s, > 0; the paper's 1.933.

    Examples
    --------
    Eq. 11 as printed: steady gain 17.18 / 1.933 = 8.888 °/s per PWM %, so 100 % PWM gives 888.8 °/s,
    148.1 rpm (÷ 6); eq. 12 is the same over ``s (s + pole)``:

    >>> import cdpr
    >>> m = cdpr.identification.Motor(17.18, 1.933)
    >>> den = m.position_tf.den[0][0].tolist()
    >>> round(m.dc_gain, 3), round(m.full_pwm_speed_rpm, 1), den
    (8.888, 148.1, [1.0, 1.933, 0.0])
    """

    gain: float
    pole: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "gain", positive("gain", self.gain, "°/s per PWM % per s"))
        object.__setattr__(self, "pole", positive("pole", self.pole, "1/s"))

    @property
    def tf(self) -> ct.TransferFunction:
        """Speed (°/s) per input (PWM %): ``gain / (s + pole)`` (eq. 11)."""
        return ct.tf([self.gain], [1.0, self.pole], inputs="PWM %", outputs="speed (°/s)", name="eq 11")

    @property
    def position_tf(self) -> ct.TransferFunction:
        """Position (degrees) per input (PWM %): ``gain / (s² + pole s)`` (eq. 12, eq. 11 times an integrator)."""
        return ct.tf([self.gain], [1.0, self.pole, 0.0], inputs="PWM %", outputs="angle (°)", name="eq 12")

    @property
    def dc_gain(self) -> float:
        """Steady speed per unit input, ``gain / pole`` (°/s per PWM %)."""
        return self.gain / self.pole

    @property
    def time_constant(self) -> float:
        """``1 / pole`` (s)."""
        return 1.0 / self.pole

    @property
    def full_pwm_speed(self) -> float:
        """Steady speed at 100 % PWM, plant output units per second (°/s in our reading): ``100 gain / pole``."""
        return 100.0 * self.dc_gain

    @property
    def full_pwm_speed_rpm(self) -> float:
        """Steady output speed at 100 % PWM (rpm), the model read in °/s per PWM % (chapter 3.3.1's reading)."""
        return deg_s_to_rpm(self.full_pwm_speed)

    def full_pwm_speed_readings(self) -> dict[str, float]:
        """Output-shaft speed (rpm) at 100 % PWM that the model implies under each reading of its units.

        Compare with the free speed of Table 3 (150 rpm at 12 V): only the degree reading matches it.

        Returns
        -------
        dict of str → float
            Reading → speed at 100 % PWM, rpm.

        Examples
        --------
        Eq. 11's steady gain is 17.18 / 1.933 = 8.888 per PWM %; at 100 % that is
        888.8, which is 148.1 rpm if it is °/s (÷ 6) and 888.8 rpm if it is rpm:

        >>> speeds = Motor(17.18, 1.933).full_pwm_speed_readings()
        >>> round(speeds["°/s per PWM % (our reading)"], 1)
        148.1
        >>> round(speeds["rpm per PWM % (eq. 10 literally)"], 1)
        888.8
        """
        full = 100.0 * self.gain / self.pole  # 100 % PWM, plant output units per s
        ratio = PAPER.value("motor.gear_ratio")  # Table 3's gearbox, motor turns per output turn
        return {
            "rpm per PWM % (eq. 10 literally)": full,
            "°/s per PWM % (our reading)": deg_s_to_rpm(full),
            "rpm per PWM fraction (0-1)": full / 100.0,
            "rad/s per PWM %": rad_s_to_rpm(full),
            f"motor-side rpm per PWM % (before the {ratio}:1 gearbox)": full / ratio,
        }

    @property
    def steady_speed_rpm_per_input(self) -> float:
        """Steady-state output-shaft speed per unit input, rpm per PWM % (``gain / pole / 6``)."""
        return deg_s_to_rpm(self.dc_gain)

    def free_speed_input(self, free_speed_rpm: float | None = None) -> float:
        """PWM (%) at which the linear model reaches the free speed: ``free_speed · pole / gain``.

        With the paper's numbers (150 rpm = 900 °/s, Table 3) this is ≈ 101 %:
        under the degree reading the linear model and the datasheet agree that
        full PWM is (almost exactly) free speed. (Read literally in rpm, the
        model would reach the free speed at ≈ 17 % and spin at 889 rpm at 100 %.)

        Parameters
        ----------
        free_speed_rpm : float, optional
            Defaults to the paper's free speed (Table 3), rpm, > 0.
        """
        w = PAPER.value("motor.free_speed_rpm") if free_speed_rpm is None else free_speed_rpm
        return positive("free_speed_rpm", w, "rpm") / self.steady_speed_rpm_per_input

    def inertia(self, stall_torque: float | None = None) -> float:
        """Inertia at the output shaft (kg·m²) that eq. 11 implies with Table 3's stall torque: ``τ_stall / (100 K)``.

        ``K`` is the gain converted to rad/s² per PWM % (our degree
        reading): 0.047 kg·m² for the paper's motor, everything the identified
        motor accelerated (rotor through the 70:1 gearbox, gears, drum).

        Parameters
        ----------
        stall_torque : float, optional
            τ_stall (N·m), > 0; defaults to Table 3's.

        Examples
        --------
        A gain of 100/π °/s² per PWM % is 100/π · π/180 = 5/9 rad/s² per %, so a 1 N·m stall torque gives
        J = 1 / (100 · 5/9) = 0.018 kg·m²:

        >>> import math
        >>> from cdpr.identification import Motor
        >>> Motor(100 / math.pi, 1.0).inertia(stall_torque=1.0)
        0.018
        """
        return 1.0 / math.radians(float(load_input(1.0, stall_torque)) * self.gain)


def paper_motor() -> Motor:
    """The motor identified in the paper (eq. 11): 17.18 / (s + 1.933), from ``data/paper.json``."""
    return Motor(PAPER.value("identification.velocity_tf_gain"), PAPER.value("identification.velocity_tf_pole"))


def load_input(torque: ArrayLike, stall_torque: float | None = None) -> NDArray[np.float64]:
    """A load torque at the output shaft as plant input, PWM %: ``100 τ / τ_stall``.

    The relation of Table 3 at zero speed (100 % PWM holds the stall torque);
    see the module's docstring for its derivation from eq. 11.

    Parameters
    ----------
    torque : array_like
        Load torque at the drum (N·m).
    stall_torque : float, optional
        τ_stall (N·m), > 0; defaults to Table 3's 1.42 N·m.

    Returns
    -------
    ndarray
        PWM % (the input that holds ``torque`` at rest).

    Examples
    --------
    Half of Table 3's 1.42 N·m stall torque takes half the PWM's full scale:

    >>> import cdpr
    >>> float(cdpr.identification.load_input(0.71))
    50.0
    """
    tau_s = PAPER.value("motor.stall_torque") if stall_torque is None else stall_torque
    return 100.0 * real_array("torque", torque, unit="N·m") / positive("stall_torque", tau_s, "N·m")
