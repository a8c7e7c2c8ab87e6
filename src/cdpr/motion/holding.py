"""What could hold the payload where a PD sags: friction at the drum, a self-holding threaded drum, an integrator.

:func:`mechanism_study` scans what each mechanism would need to keep the paper's moves within its 3 % under the
load (Table 4's PD, degree reading): load-independent friction at the drum (a dead band), the threaded drum on
its fixed threaded shaft (its friction coefficient ``sin β · r / r_t``), an integrator added to the PD.

The paper names backlash between the threaded shaft and the drum (§5) and
gear backlash (§3.3.3), not friction; the frictions here are ours.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from .._validate import integer, positive, real
from ..control.drive import DriveParams
from ..control.pid import PIDGains, paper_gains, pid_tf
from ..identification.motor_model import load_input
from ..model.robot import Robot, payload_mass
from ..paper import PAPER
from ..sizing.inputs import table1_robot
from ..units import PAPER_DT
from .budget import _load_range, move_errors

__all__ = ["Mechanisms", "mechanism_study"]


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
class Mechanisms:
    """What each mechanism would need to keep the loaded moves within the paper's 3 % (PD, degree reading).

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


def mechanism_study(robot: Robot | None = None, n: int = 9) -> Mechanisms:
    """:class:`Mechanisms` for the Table 1 robot, its payload, Table 4's PD and the degree reading.

    Scans ``n`` friction torques from 0 to the largest load and ``n``
    integral gains from 1e-3 to 3 PWM %/(°·s) (logarithmic), each on the
    three loaded moves.

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    n : int
        Friction torques and integral gains scanned, each.
    """
    n = integer("n", n, lo=2)
    robot = robot or table1_robot()
    peak = max(hi for _, hi in _load_range(robot, payload_mass()).values())
    per_torque = float(load_input(1.0))
    friction = np.linspace(0.0, peak, n)
    pd = paper_gains()["PD"]
    gains = np.geomspace(1e-3, 3.0, n)
    f_worst = [_worst(robot, drive=DriveParams(dead_band=per_torque * f)) for f in friction]
    i_worst = [_worst(robot, controller=pid_tf(PIDGains(P=pd.P, I=gain, D=pd.D, N=pd.N), PAPER_DT)) for gain in gains]
    shaft_radius = 0.5 * PAPER.value("motor.shaft_diameter")
    table4 = paper_gains()
    return Mechanisms(peak, PAPER.value("motor.stall_torque"), friction, np.array(f_worst), gains,
                      np.array(i_worst), _thread_friction_needed(robot.pulley_radius, robot.pulley_radius),
                      _thread_friction_needed(robot.pulley_radius, shaft_radius), (table4["PI"].I, table4["PID"].I))
