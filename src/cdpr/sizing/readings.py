"""The candidate readings of how the paper's program gets Table 2 (paper §3.1), side by side.

:func:`cdpr.size_actuators` offers two named readings
(:data:`cdpr.SIZING_READINGS`); :func:`table2_readings` computes those and
the variants between and around them in full; :func:`cdpr.reading_comparisons`
sets each beside Table 2 (:mod:`cdpr.report.comparisons`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..model.kinematics import inverse_jacobian, printed_inverse_jacobian
from ..model.statics import cable_tensions
from ..units import rad_s_to_rpm, w_to_hp
from .actuators import _drum_speeds_on_move, size_actuators
from .inputs import SizingInput

__all__ = ["Reading", "table2_readings"]


@dataclass(frozen=True)
class Reading:
    """One candidate reading of how the paper's program gets Table 2.

    Attributes
    ----------
    name : str
    description : str
    torque : float
        (N·m).
    speed : float
        (rad/s).
    """

    name: str
    description: str
    torque: float
    speed: float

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

    def speed(p0, p1, jacobian) -> float:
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
                speed(p0, p1, printed_inverse_jacobian)),
        Reading("frame-xy", "as corrected, but Table 1's X, Y in frame coordinates", corr.torque,
                speed(raw[0], raw[1], inverse_jacobian)),
        Reading("tension-plus-min", "as corrected, with f·m·g added to the peak tension",
                corr.torque + corr.min_tension_required * r, corr.speed),
        Reading("start-point", "as corrected, torque from the tension at the move's start only", float(start),
                corr.speed),
        Reading("quintic", "as corrected, speed from the fifth-order law", corr.torque,
                size_actuators(corr_inp, "quintic").speed),
    ]
