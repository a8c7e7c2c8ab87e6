"""Readings of what the paper prints without saying: the units of eq. 11-12 and Table 4, and its discretisation.

The paper gives eq. 11 and Table 4 no units and does not say how its
controllers were discretised. This module holds the studies that decide
between the readings, so that the chapters show the evidence rather than
assume it (the speed at 100 % PWM that eq. 11 implies under each unit reading, against Table 3's free speed,
is :meth:`cdpr.identification.Motor.full_pwm_speed_readings`, chapter 3.3.1):

* :func:`unit_reading_study`: Table 4's loops when the controller reads the
  position in each unit of :data:`UNIT_READINGS` (chapter 3.3.2);
* :func:`method_study`: Table 4's PID and PD under each discretisation of
  :data:`cdpr.control.PID_METHODS` (chapter 3.3.2), with the command and position after a unit step (the
  chapter's figure).

Each study returns a list of :class:`cdpr.control.LoopResult` rows (the controller's name is
``row.gains.structure``);
:func:`cdpr.report.tables.loop_cells` gives the cells a table shows of them.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import control as ct
import numpy as np

from .._validate import positive
from ..identification.motor_model import paper_motor
from ..units import PAPER_DT, PAPER_ENCODER_PPR, deg_s_to_rpm
from .pid import (
    PID_METHODS,
    LoopResult,
    PIDGains,
    _damping,
    _filter_coefficient,
    _filter_pole,
    closed_loop,
    loop_metrics,
    paper_controllers,
    paper_gains,
    pid_tf,
)

__all__ = [
    "UNIT_READINGS",
    "unit_reading_study",
    "method_study",
]



UNIT_READINGS = {
    "degree (eq. 12's own unit in our reading)": 1.0,
    "rpm·s = 6°, plant in degrees (mixed: controller literal, plant ours)": deg_s_to_rpm(1.0),
    "rad": math.radians(1.0),
    "rev": 1.0 / 360.0,
    f"encoder count ({PAPER_ENCODER_PPR} ppr)": PAPER_ENCODER_PPR / 360.0,
}
"""Units in which Table 4's controllers might read the position: the number of
that unit in one unit of eq. 12's output (a degree in our reading)."""


def _row(controller: ct.TransferFunction, plant: ct.TransferFunction, gains: PIDGains,
         **labels: Any) -> LoopResult:
    """The loop of ``controller`` and ``plant`` as a study's row: :func:`loop_metrics` with ``gains`` and
    ``labels`` (the row's reading or discretisation), or, for an unstable loop, its poles and damping with infinite
    step figures and no step."""
    try:
        return replace(loop_metrics(controller, plant), gains=gains, **labels)
    except ValueError:
        poles = ct.poles(closed_loop(controller, plant))
        with np.errstate(divide="ignore", invalid="ignore"):
            zmin, zdom = _damping(poles, float(controller.dt))
        empty = np.zeros(0)
        unstable = LoopResult(math.inf, math.inf, math.inf, zmin, zdom, poles, False, empty, empty, controller, gains)
        return replace(unstable, **labels)


def unit_reading_study(method: str = "backward_euler") -> list[LoopResult]:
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
    list of LoopResult
        One per reading and controller, readings in the order of :data:`UNIT_READINGS`.
    """
    motor = paper_motor()
    controllers = paper_controllers(method=method)
    rows = []
    for reading, factor in UNIT_READINGS.items():
        plant = ct.tf([motor.gain * factor], [1.0, motor.pole, 0.0])
        for name, c in controllers.items():
            rows.append(_row(c, plant, paper_gains()[name], reading=reading, factor=factor))
    return rows


def method_study(dt: float = PAPER_DT, horizon: float = 0.3) -> list[LoopResult]:
    """Each discretisation of Table 4's PID and PD, with the loop it gives on eq. 12 and its unit step.

    Parameters
    ----------
    dt : float
        Sample time, s, > 0; the paper's 0.01 (:data:`cdpr.units.PAPER_DT`).
    horizon : float
        Length of each row's unit step of the reference (``t``, ``command``, ``y``), s, > 0.

    Returns
    -------
    list of LoopResult
        PID then PD, each in the order of :data:`cdpr.control.PID_METHODS`.
    """
    dt, horizon = positive("dt", dt, "s"), positive("horizon", horizon, "s")
    t = np.arange(0.0, horizon, dt)
    plant = paper_motor().position_tf
    held = ct.c2d(plant, dt, method="zoh")
    rows = []
    for name in ("PID", "PD"):
        g = paper_gains()[name]
        for m in PID_METHODS:
            c = pid_tf(g, dt, m, allow_unstable=True)
            position = ct.step_response(closed_loop(c, plant), T=t).outputs
            command = ct.step_response(ct.feedback(c, held), T=t).outputs
            rows.append(_row(c, plant, g, method=m, filter_pole=_filter_pole(_filter_coefficient(g), dt, m), t=t,
                             y=position, command=command))
    return rows
