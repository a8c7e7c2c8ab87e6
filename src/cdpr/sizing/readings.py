"""The candidate readings of how the paper's program gets Table 2 (paper §3.1), side by side.

:func:`cdpr.size_actuators` offers two named readings
(:data:`cdpr.sizing.SIZING_READINGS`); :func:`table2_readings` computes those and
the variants between and around them in full; :func:`cdpr.report.reading_comparisons`
sets each beside Table 2 (:mod:`cdpr.report.comparisons`).
:func:`table2_residual_closers` asks what single change of an input the
default reading would need to land exactly on one of Table 2's outputs (an
effector mass, g, the pulley radius, the move time), and what that change
does to the other output.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import partial

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq

from ..model.kinematics import inverse_jacobian
from ..model.robot import Robot
from ..model.statics import GRAVITY, cable_tensions
from ..paper import PAPER
from ..units import rad_s_to_rpm, rpm_to_rad_s, w_to_hp
from .actuators import _drum_speeds_on_move, size_actuators
from .inputs import SizingInput

__all__ = ["Reading", "table2_readings", "table2_residual_closers"]


@dataclass(frozen=True)
class Reading:
    """One candidate reading of how the paper's program gets Table 2, or one input change of the default reading
    that lands one output on Table 2 (:func:`table2_residual_closers`).

    Attributes
    ----------
    name : str
        The reading, or what the input change changes.
    description : str
    torque : float
        (N·m).
    speed : float
        (rad/s).
    closes : str
        Of an input change: ``"torque"`` or ``"speed"``, the Table 2 output it lands on; "" for a reading.
    value : float or None
        Of an input change: the input's value that does it, in :attr:`unit`; None for a reading.
    unit : str
        Of :attr:`value`.
    """

    name: str
    description: str
    torque: float
    speed: float
    closes: str = ""
    value: float | None = None
    unit: str = ""

    @property
    def speed_rpm(self) -> float:
        """(rpm)."""
        return rad_s_to_rpm(self.speed)

    @property
    def power_hp(self) -> float:
        """Torque × speed (HP)."""
        return w_to_hp(self.torque * self.speed)


def table2_readings(inp: SizingInput | None = None) -> list[Reading]:
    """Candidate readings of the paper's program, the paper's first, each computed in full.

    ``inp``'s own :attr:`~SizingInput.reading` is ignored: every reading is
    computed from its other fields.

    ``paper``: the default reading (:func:`size_actuators`, constant law):
    desired workspace on the floor line (lowest centres at y = 0), eq. 8 as
    printed. ``corrected``: desired workspace inside the frame (lowest
    centres at y = h/2), eq. 8 derived. ``floor-line``: the paper's
    placement with the derived eq. 8; ``printed-inside``: the corrected
    placement with the printed eq. 8 (the two halves of the paper reading
    apart). The rest vary the corrected reading: ``frame-xy``: Table 1's
    X, Y read in the frame's coordinates (the move at x = 0.45 m of a
    1.278 m frame). ``tension-plus-min``: the minimum tension ``f·m·g``
    added to the peak tension. ``start-point``: torque from the tension at
    the move's start only. ``quintic``: speed from the fifth-order law.

    Parameters
    ----------
    inp : SizingInput, optional
        Table 1 by default.
    """
    inp = inp or SizingInput()
    paper = size_actuators(replace(inp, reading="paper"))
    corr_inp = replace(inp, reading="corrected")
    corr = size_actuators(corr_inp)
    robot, r = corr.robot, inp.pulley_radius

    def speed(p0: NDArray[np.float64], p1: NDArray[np.float64],
              jacobian: Callable[[Robot, ArrayLike, ArrayLike], NDArray[np.float64]]) -> float:
        _, qd = _drum_speeds_on_move(robot, p0, p1, inp.move_time, "constant", jacobian)
        return float(np.abs(qd).max())

    p0, p1 = corr_inp.move(robot)
    raw = np.array([[inp.x_initial, inp.y_initial], [inp.x_final, inp.y_final]])
    start = max(cable_tensions(robot, p0[0], p0[1], inp.payload)) * r
    return [
        Reading("paper", "desired workspace on the floor line (lowest centres at y = 0), eq. 8 as printed",
                paper.torque, paper.speed),
        Reading("corrected", "desired workspace inside the frame (lowest centres at y = h/2), eq. 8 derived",
                corr.torque, corr.speed),
        Reading("floor-line", "as paper, but eq. 8 derived", paper.torque,
                speed(*replace(inp, reading="paper").move(robot), inverse_jacobian)),
        Reading("printed-inside", "as corrected, but eq. 8 as printed", corr.torque,
                speed(p0, p1, partial(inverse_jacobian, printed=True))),
        Reading("frame-xy", "as corrected, but Table 1's X, Y in frame coordinates", corr.torque,
                speed(raw[0], raw[1], inverse_jacobian)),
        Reading("tension-plus-min", "as corrected, with f·m·g added to the peak tension",
                corr.torque + corr.min_tension_required * r, corr.speed),
        Reading("start-point", "as corrected, torque from the tension at the move's start only", float(start),
                corr.speed),
        Reading("quintic", "as corrected, speed from the fifth-order law", corr.torque,
                size_actuators(corr_inp, "quintic").speed),
    ]


def table2_residual_closers(inp: SizingInput | None = None) -> list[Reading]:
    """What single input change the default reading would need to land on Table 2's torque or speed.

    Each value is a root (:func:`scipy.optimize.brentq`) of
    :func:`cdpr.size_actuators` under the ``"paper"`` reading minus
    Table 2's value (each a :class:`Reading` with ``closes``, ``value`` and ``unit``; its two outputs show
    what the change costs the other): an effector mass added to the payload, g, and the pulley
    radius for the torque; the pulley radius and the move time for the
    speed (the mass and g do not enter the speed).

    Parameters
    ----------
    inp : SizingInput, optional
        Table 1 by default; its :attr:`~SizingInput.reading` is ignored.
    """
    inp = replace(inp or SizingInput(), reading="paper")
    target = {"torque": float(PAPER.value("sizing_output.torque")),
              "speed": rpm_to_rad_s(float(PAPER.value("sizing_output.speed_rpm")))}
    cases = [  # (name, closes, unit, bracket, sizing at a value)
        ("effector mass added to the payload", "torque", "kg", (0.0, inp.payload),
         lambda v: size_actuators(replace(inp, payload=inp.payload + v))),
        ("gravity g", "torque", "m/s²", (0.9 * GRAVITY, 1.1 * GRAVITY), lambda v: size_actuators(inp, g=v)),
        ("pulley radius", "torque", "m", (0.9 * inp.pulley_radius, 1.1 * inp.pulley_radius),
         lambda v: size_actuators(replace(inp, pulley_radius=v))),
        ("pulley radius", "speed", "m", (0.9 * inp.pulley_radius, 1.1 * inp.pulley_radius),
         lambda v: size_actuators(replace(inp, pulley_radius=v))),
        ("move time", "speed", "s", (0.9 * inp.move_time, 1.1 * inp.move_time),
         lambda v: size_actuators(replace(inp, move_time=v))),
    ]
    out = []
    for name, closes, unit, (lo, hi), sized in cases:
        value = float(brentq(lambda v, sized=sized, closes=closes: getattr(sized(v), closes) - target[closes],
                             lo, hi, xtol=1e-12))
        res = sized(value)
        out.append(Reading(name, f"{name} = {value:.6g} {unit}", res.torque, res.speed, closes, value, unit))
    return out
