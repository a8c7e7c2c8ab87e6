"""Readings of what the paper prints without saying: the units of eq. 11-12 and Table 4, and its discretisation.

The paper gives eq. 11 and Table 4 no units and does not say how its
controllers were discretised. This module holds the studies that decide
between the readings, so that the chapters show the evidence rather than
assume it:

* :func:`full_pwm_speed_readings`: the speed at 100 % PWM that eq. 11 implies
  under each unit reading, against Table 3's free speed (chapter 3.3.1);
* :func:`unit_reading_study`: Table 4's loops when the controller reads the
  position in each unit of :data:`UNIT_READINGS` (chapter 3.3.2);
* :func:`unit_system_checks`: the literal reading and ours against both checks;
* :func:`method_study`: Table 4's PID and PD under each discretisation of
  :data:`cdpr.control.PID_METHODS` (chapter 3.3.2);
* :func:`method_steps`: the command and position after a unit step under each
  discretisation (the chapter's figure).

Each study returns frozen records with named fields;
:func:`cdpr.report.tables.loop_cells` gives the cells a table shows of them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control as ct
import numpy as np

from .._validate import positive
from ..identification.motor_model import paper_motor
from ..paper import PAPER
from ..units import PAPER_DT, PAPER_ENCODER_PPR, deg_s_to_rpm, rad_s_to_rpm
from .pid import (
    PID_METHODS,
    PIDGains,
    _filter_coefficient,
    closed_loop,
    filter_pole,
    loop_metrics,
    paper_controllers,
    paper_gains,
    pid_tf,
)

__all__ = [
    "full_pwm_speed_readings",
    "UNIT_READINGS",
    "LoopStudy",
    "unit_reading_study",
    "UnitSystemStudy",
    "unit_system_checks",
    "method_study",
    "MethodStepsResult",
    "method_steps",
]



def full_pwm_speed_readings(gain: float, pole: float) -> dict[str, float]:
    """Output-shaft speed (rpm) at 100 % PWM that eq. 11 implies under each unit reading.

    Compare with the free speed of Table 3 (150 rpm at 12 V).

    Parameters
    ----------
    gain : float
        Numerator of eq. 11 (the paper's 17.18), in the unit each reading gives it.
    pole : float
        Pole of eq. 11, 1/s (the paper's 1.933).

    Returns
    -------
    dict of str → float
        Reading → speed at 100 % PWM, rpm.

    Examples
    --------
    Eq. 11's steady gain is 17.18 / 1.933 = 8.888 per PWM %; at 100 % that is
    888.8, which is 148.1 rpm if it is °/s (÷ 6) and 888.8 rpm if it is rpm:

    >>> speeds = full_pwm_speed_readings(17.18, 1.933)
    >>> round(speeds["°/s per PWM % (our reading)"], 1)
    148.1
    >>> round(speeds["rpm per PWM % (eq. 10 literally)"], 1)
    888.8
    """
    full = 100.0 * positive("gain", gain) / positive("pole", pole, "1/s")
    ratio = PAPER.value("motor.gear_ratio")  # Table 3's gearbox, motor turns per output turn
    return {
        "rpm per PWM % (eq. 10 literally)": full,
        "°/s per PWM % (our reading)": deg_s_to_rpm(full),
        "rpm per PWM fraction (0-1)": full / 100.0,
        "rad/s per PWM %": rad_s_to_rpm(full),
        f"motor-side rpm per PWM % (before the {ratio}:1 gearbox)": full / ratio,
    }


UNIT_READINGS = {
    "degree (eq. 12's own unit in our reading)": 1.0,
    "rpm·s = 6°, plant in degrees (mixed: controller literal, plant ours)": deg_s_to_rpm(1.0),
    "rad": math.radians(1.0),
    "rev": 1.0 / 360.0,
    f"encoder count ({PAPER_ENCODER_PPR} ppr)": PAPER_ENCODER_PPR / 360.0,
}
"""Units in which Table 4's controllers might read the position: the number of
that unit in one unit of eq. 12's output (a degree in our reading)."""


def _loop_figures(controller: ct.TransferFunction,
                  plant: ct.TransferFunction) -> tuple[bool, float, float | None, float | None]:
    """(stable, settling time s, overshoot %, smallest damping) of one loop; inf, None, None if unstable."""
    try:
        m = loop_metrics(controller, plant)
    except ValueError:
        return False, math.inf, None, None
    return True, m.settling_time, m.overshoot, m.damping


@dataclass(frozen=True)
class LoopStudy:
    """One row of a study of Table 4's loops: a controller under one unit reading (:func:`unit_reading_study`)
    or one discretisation (:func:`method_study`), and the loop it gives on eq. 12.

    Attributes
    ----------
    controller : str
        "PID", "PI" or "PD".
    stable : bool
        Whether the loop is stable.
    settling_time : float
        2 % settling time, s; ``inf`` if unstable or not settled within 60 s.
    overshoot : float or None
        Percent overshoot, %; None if unstable.
    damping : float or None
        Smallest damping ratio of the closed-loop poles; None if unstable.
    reading : str or None
        :func:`unit_reading_study`'s row: the unit the controller reads the position in, a key of
        :data:`UNIT_READINGS`; None in :func:`method_study`'s rows.
    factor : float or None
        With ``reading``: controller position units per eq. 12 unit (its value there).
    method : str or None
        :func:`method_study`'s row: the discretisation of ``1/s``, one of :data:`cdpr.control.PID_METHODS`; None in
        :func:`unit_reading_study`'s rows.
    filter_pole : float or None
        With ``method``: z-plane pole of the derivative filter (:func:`cdpr.control.filter_pole`).
    """

    controller: str
    stable: bool
    settling_time: float
    overshoot: float | None
    damping: float | None
    reading: str | None = None
    factor: float | None = None
    method: str | None = None
    filter_pole: float | None = None


def unit_reading_study(method: str = "backward_euler") -> list[LoopStudy]:
    """Table 4's loops when the controller reads the position in each unit of :data:`UNIT_READINGS`.

    The plant seen by the controller is eq. 12 times the factor (controller
    units per eq. 12 unit); only the factor matters, so the row with factor 1
    is the loop the paper designed, whatever eq. 12's unit is.

    Parameters
    ----------
    method : str
        Discretisation of the controllers, one of :data:`cdpr.control.PID_METHODS`.

    Returns
    -------
    list of LoopStudy
        One per reading and controller, readings in the order of :data:`UNIT_READINGS`.
    """
    motor = paper_motor()
    controllers = paper_controllers(method=method)
    rows = []
    for reading, factor in UNIT_READINGS.items():
        plant = ct.tf([motor.gain * factor], [1.0, motor.pole, 0.0])
        for name, c in controllers.items():
            rows.append(LoopStudy(name, *_loop_figures(c, plant), reading=reading, factor=factor))
    return rows


@dataclass(frozen=True)
class UnitSystemStudy:
    """One consistent reading of eq. 11-12 and Table 4, against both checks the paper allows.

    Attributes
    ----------
    reading : str
        Speed unit of eq. 11 / position unit of eq. 12 and of Table 4's error.
    full_pwm_rpm : float
        Output-shaft speed of the linear model at 100 % PWM, rpm.
    free_speed_ratio : float
        ``full_pwm_rpm`` over Table 3's free speed (1 is consistent).
    settling_times : dict of str → float
        2 % settling time of each Table 4 loop, s (the paper: 1.5 s).
    """

    reading: str
    full_pwm_rpm: float
    free_speed_ratio: float
    settling_times: dict


def unit_system_checks(method: str = "backward_euler") -> tuple[UnitSystemStudy, UnitSystemStudy]:
    """The literal reading (rpm, rpm·s) and ours (°/s, degrees) against Table 3 and Table 4.

    In both the controller reads position in eq. 12's own unit, so the loops
    are the same numbers and settle identically; only the free speed tells
    the readings apart (chapter 3.3.1's check).

    Parameters
    ----------
    method : str
        Discretisation of the controllers, one of :data:`cdpr.control.PID_METHODS`.

    Returns
    -------
    (UnitSystemStudy, UnitSystemStudy)
        The literal reading, then ours.
    """
    motor = paper_motor()
    free = PAPER.value("motor.free_speed_rpm")
    plant = motor.position_tf
    settling = {k: loop_metrics(c, plant).settling_time for k, c in paper_controllers(method=method).items()}
    speeds = full_pwm_speed_readings(motor.gain, motor.pole)
    literal, ours = speeds["rpm per PWM % (eq. 10 literally)"], speeds["°/s per PWM % (our reading)"]
    return (UnitSystemStudy("rpm per PWM % → rpm·s (literal)", literal, literal / free, dict(settling)),
            UnitSystemStudy("°/s per PWM % → degrees (ours)", ours, ours / free, dict(settling)))


def method_study(dt: float = PAPER_DT) -> list[LoopStudy]:
    """Each discretisation of Table 4's PID and PD, with the loop it gives on eq. 12.

    Parameters
    ----------
    dt : float
        Sample time, s, > 0; the paper's 0.01 (:data:`cdpr.units.PAPER_DT`).

    Returns
    -------
    list of LoopStudy
        PID then PD, each in the order of :data:`cdpr.control.PID_METHODS`.
    """
    dt = positive("dt", dt, "s")
    rows = []
    plant = paper_motor().position_tf
    for name in ("PID", "PD"):
        g = paper_gains()[name]
        for m in PID_METHODS:
            rows.append(LoopStudy(name, *_loop_figures(pid_tf(g, dt, m, allow_unstable=True), plant), method=m,
                                  filter_pole=filter_pole(_filter_coefficient(g), dt, m)))
    return rows


@dataclass(frozen=True)
class MethodStepsResult:
    """A controller's unit-step responses under each discretisation of ``1/s`` (:func:`method_steps`).

    Attributes
    ----------
    t : ndarray
        Sample times, s.
    commands : dict of str → ndarray
        Per method of :data:`cdpr.control.PID_METHODS`: the command u (PWM % per degree of step).
    positions : dict of str → ndarray
        Per method: the position y (degree per degree of step).
    stable : dict of str → bool
        Per method: whether the loop is stable (every closed-loop pole inside the unit circle).
    filter_product : float
        ``N·dt`` of the derivative filter (forward Euler is unstable beyond 2).
    """

    t: np.ndarray
    commands: dict
    positions: dict
    stable: dict
    filter_product: float


def method_steps(gains: PIDGains, plant: ct.TransferFunction, dt: float = PAPER_DT,
                 horizon: float = 0.3) -> MethodStepsResult:
    """Command and position after a unit step of the reference, for each discretisation of ``gains``.

    Parameters
    ----------
    gains : cdpr.PIDGains
        The controller.
    plant : control.TransferFunction
        Continuous plant (held by a ZOH at ``dt``).
    dt : float
        Sample time, s; the paper's 0.01 (:data:`cdpr.units.PAPER_DT`).
    horizon : float
        Length of the step, s.

    Returns
    -------
    MethodStepsResult
    """
    dt, horizon = positive("dt", dt, "s"), positive("horizon", horizon, "s")
    t = np.arange(0.0, horizon, dt)
    commands, positions, stable = {}, {}, {}
    for m in PID_METHODS:
        c = pid_tf(gains, dt, m, allow_unstable=True)
        loop = closed_loop(c, plant)
        positions[m] = ct.step_response(loop, T=t).outputs
        commands[m] = ct.step_response(ct.feedback(c, ct.c2d(plant, dt, method="zoh")), T=t).outputs
        stable[m] = bool(np.all(np.abs(loop.poles()) < 1.0))
    return MethodStepsResult(t, commands, positions, stable, _filter_coefficient(gains) * dt)
