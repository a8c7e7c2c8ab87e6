"""Parametric actuator sizing: the paper's §3.1 program (Table 1 → Table 2).

The paper's program takes Table 1 (a desired workspace, an effector, a
payload, a dimension factor, a minimum-tension safety factor, a pulley
radius and a move) and reports Table 2 (minimum torque, maximum speed,
power). The program's code is unpublished and its equations carry typos, so
how it gets Table 2 has to be reconstructed. :func:`size_actuators` offers
two named readings (:data:`SIZING_READINGS`, the field
:attr:`SizingInput.reading`), which differ in steps 1 and 5 only:

- ``"paper"`` (the default): the desired workspace on the frame's floor
  line, its lowest effector centres at y = 0, and eq. 8 *as printed*
  (:func:`cdpr.inverse_jacobian`, ``printed=True``). It gives all three Table 2
  outputs within about 1 %, which no other reading does, so it is taken as
  the likely reconstruction of the authors' program.
- ``"corrected"``: the desired workspace inside the frame, its lowest
  centres at y = h/2 (the effector's bottom edge on the floor), and eq. 8 as
  derived (:func:`cdpr.inverse_jacobian`). Geometrically stricter, it needs
  about 21 % more torque than Table 2.

The steps:

1. **Frame.** ``W = k·length`` and ``H = k·height`` with ``k`` the dimension
   factor (:meth:`cdpr.Robot.from_workspace`), the same under both readings.
   The desired workspace of effector centres is centred horizontally and its
   bottom is at y = 0 (``"paper"``: Table 1's coordinates read in the
   paper's Fig. 1, whose origin is the frame's bottom-left corner) or at
   y = h/2 (``"corrected"``) (:meth:`cdpr.Robot.desired_workspace`).
2. **Move coordinates.** Table 1's X and Y are measured in the *desired
   workspace* (origin at its bottom-left corner): X = 0.45 m is the centre of
   the 0.9 m workspace, so the move is a vertical drop along the robot's axis
   of symmetry. They are shifted into the frame's coordinates before any
   model is used. Under the ``"paper"`` reading the move's lowest point,
   y = 0.1 m, keeps the effector's bottom edge 0.08 m above y = 0.
3. **Minimum tension.** The safety factor ``f`` sets the smallest tension
   allowed per side, ``f·m·g``; it is a *constraint* the whole desired
   workspace must satisfy (the paper's Fig. 5), not a tension added to the
   load: a suspended two-motor robot has no redundancy to add tension with.
   If the desired workspace violates it, :func:`size_actuators` raises.
4. **Torque.** The largest static per-side tension (eq. 6) anywhere in the
   desired workspace, times the pulley radius: the torque that holds the
   payload still wherever the robot may be asked to go (the paper's §5 says
   the torque is computed over the workspace and is static only). The peak
   lies on the workspace's top edge (tensions fall as the cables steepen); it
   is found in closed form.
5. **Speed.** The largest drum speed ``|q̇_i| = |J⁻¹ [ẋ, ẏ]|`` (eq. 7–8, J⁻¹
   printed or derived as the reading says) along the straight move, sampled
   densely, for the chosen time law: constant speed (the paper's "20 cm/s":
   Table 1's 0.2 m in 1 s) or the fifth-order law of the paper's §3.3.5.
6. **Power.** Torque times speed: Table 2's own numbers obey it
   (1.3741 N·m × 16.7119 rpm = 2.405 W = 0.003224 HP).

The mass moved is the payload (Table 1 gives no separate effector mass).
g = 9.81 m/s².

Sign convention: drum speeds are positive when the drum pays cable out
(as :func:`cdpr.joint_speeds`). The neighbouring modules: the candidate
readings of Table 2 side by side in :mod:`cdpr.sizing.readings`, the motor's
torque–speed line (§3.2) in :mod:`cdpr.sizing.torque_speed`, the torques of the move with
inertia in :mod:`cdpr.sizing.dynamics`; Table 1's inputs and their checks (:class:`SizingInput`) in
:mod:`cdpr.sizing.inputs`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import integer, non_negative, one_of, positive
from ..model.kinematics import inverse_jacobian, joint_speeds
from ..model.robot import Robot
from ..model.statics import GRAVITY, WorkspaceResult, cable_tensions, drum_load_torques
from ..model.trajectory import TIME_LAWS, straight_path
from ..units import rad_s_to_rpm, w_to_hp
from .inputs import SizingInput
from .torque_speed import _QUADRANTS, MotorCheck, MotorSpec, motor_check

__all__ = [
    "SizingResult",
    "size_actuators",
]

_N_MOVE = 401  # samples along a move
_DT = 1e-6  # s of travel for the derivative of J⁻¹ along the path (central difference)


def _edge_tensions(robot: Robot, x_lo: float, x_hi: float, y: float, mass: float,
                   g: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Per-side tensions at the candidate extremes of a horizontal edge.

    Along a horizontal line the left tension is ``∝ (s - a)·sqrt(a² + d²)``
    (s = W - w), stationary where ``2a² - s a + d² = 0``; the right one is
    its mirror image. The edge's extremes are among these roots and the ends.

    Returns
    -------
    x : ndarray
        Candidate abscissae (m).
    t : ndarray, shape (2, n)
        Left and right tensions there (N).
    """
    s = robot.span
    d = robot.frame_height - (y + 0.5 * robot.effector_height)
    disc = s * s - 8.0 * d * d
    roots = [] if disc < 0 else [(s + sgn * math.sqrt(disc)) / 4.0 for sgn in (1.0, -1.0)]
    half_w = 0.5 * robot.effector_width
    cands = [x_lo, x_hi] + [a + half_w for a in roots] + [robot.frame_width - half_w - a for a in roots]
    x = np.clip(np.array(cands), x_lo, x_hi)
    return x, np.array(cable_tensions(robot, x, y, mass, g))


def _edge_extreme(robot: Robot, x_lo: float, x_hi: float, y: float, mass: float, g: float,
                  largest: bool) -> tuple[float, tuple[float, float], str]:
    x, t = _edge_tensions(robot, x_lo, x_hi, y, mass, g)
    flat = int(np.argmax(t) if largest else np.argmin(t))
    side, i = divmod(flat, x.size)
    return float(t[side, i]), (float(x[i]), float(y)), ("left", "right")[side]


@dataclass(frozen=True)
class SizingResult:
    """The actuator requirement for one :class:`SizingInput` (Table 2 and more), and the move's arrays.

    Attributes
    ----------
    input : SizingInput
    robot : Robot
        The frame chosen.
    time_law : str
        ``"constant"`` or ``"quintic"``.
    torque : float
        Static drum torque that holds the payload anywhere in the desired
        workspace (N·m), the paper's "minimum torque required".
    speed : float
        Peak drum speed along the move (rad/s), the paper's "maximum velocity".
    peak_tension : float
        Largest per-side static tension in the desired workspace (N).
    peak_location : tuple of float
        Effector centre where it occurs, frame coordinates (m).
    peak_side : str
        ``"left"`` or ``"right"``: the motor that carries it.
    speed_location : tuple of float
        Effector centre where the drum speed peaks (m).
    pays_out : bool
        Whether the drum pays cable out at the speed peak (the move lowers
        that side, as Table 1's drop does): its motor then brakes the load.
    min_tension : float
        Smallest per-side static tension in the desired workspace (N).
    min_tension_location : tuple of float
        Where it occurs (m).
    min_tension_required : float
        ``f·m·g`` (N).
    bounds : tuple of float
        The desired workspace ``(x_min, x_max, y_min, y_max)`` in frame coordinates (m), placed as the reading
        says (:meth:`SizingInput.bounds`).
    move : tuple of ndarray
        The move's start and end points ``(p0, p1)`` in frame coordinates (m), shape (2,) each
        (:meth:`SizingInput.move`).
    rotor_inertia : float
        J ≥ 0 (kg·m²) per drum: drum plus the motor's rotor reflected through the gearbox, in :attr:`drum_torque`.
    t : ndarray, shape (n,)
        Along the move (beyond the paper's static sizing): time (s), ``n`` samples timed by :attr:`time_law`.
    x, y : ndarray, shape (n,)
        Effector centre along the move (m), frame coordinates.
    drum_speed, drum_acceleration : ndarray, shape (n, 2)
        Drum speed (rad/s) and acceleration (rad/s²) per motor (left, right) through the reading's eq. 8
        (:meth:`SizingInput.speed_jacobian`); positive pays cable out. :attr:`speed` is the largest
        ``|drum_speed|``.
    static_tension, tension : ndarray, shape (n, 2)
        Per-side tension holding the effector still there, and the one that also accelerates it (N): the
        effector (mass = payload) a point mass pulled by the two tensions and gravity
        (:func:`cdpr.model.drum_load_torques`). With the constant-speed law the start and stop are velocity
        steps whose impulses are not represented: only the geometric accelerations in between are.
    drum_torque : ndarray, shape (n, 2)
        Motor torque at the drum (N·m): ``tension·r - J q̈``.
    workspace : cdpr.model.WorkspaceResult or None
        The tensions over the frame against :attr:`min_tension_required`, when the caller attached them
        (``dataclasses.replace(result, workspace=cdpr.feasible_workspace(result.robot, payload,
        t_min=result.min_tension_required))``, as the sizing explorer does); None otherwise.
    """

    input: SizingInput
    robot: Robot
    time_law: str
    torque: float
    speed: float
    peak_tension: float
    peak_location: tuple[float, float]
    peak_side: str
    speed_location: tuple[float, float]
    pays_out: bool
    min_tension: float
    min_tension_location: tuple[float, float]
    min_tension_required: float
    bounds: tuple[float, float, float, float]
    move: tuple[np.ndarray, np.ndarray]
    rotor_inertia: float
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    drum_speed: np.ndarray
    drum_acceleration: np.ndarray
    static_tension: np.ndarray
    tension: np.ndarray
    drum_torque: np.ndarray
    workspace: WorkspaceResult | None = field(default=None, compare=False, repr=False)

    @property
    def winding_speed(self) -> np.ndarray:
        """Drum speed in the torque's sense along the move (rad/s), shape (n, 2): positive reels cable in, the way
        the tension's torque acts, so ``(drum_torque, winding_speed)`` is an operating point for
        :func:`cdpr.sizing.motor_check` (``-drum_speed``)."""
        return -self.drum_speed

    @property
    def power(self) -> float:
        """Torque × speed (W)."""
        return self.torque * self.speed

    @property
    def speed_rpm(self) -> float:
        """Peak drum speed (rpm)."""
        return rad_s_to_rpm(self.speed)

    @property
    def power_hp(self) -> float:
        """Power (mechanical HP)."""
        return w_to_hp(self.power)

    @property
    def min_tension_margin(self) -> float:
        """``min_tension - min_tension_required`` (N), ≥ 0 for any result."""
        return self.min_tension - self.min_tension_required

    def corner_check(self, motor: MotorSpec, quadrant: str | None = None) -> MotorCheck:
        """:func:`motor_check` at the *corner*: the workspace's peak static torque with the move's peak speed.

        The two need not happen together (on Table 1's drop the torque peaks
        at the top, the speed at the bottom), so in the motoring quadrant the
        corner's load ``τ/τ_s + ω/ω_0`` is a conservative bound of the load
        the move meets (:func:`cdpr.motor_checks` "path", the along-path
        convention). In the braking quadrant, where speed *relieves* the
        motor (``τ/τ_s - ω/ω_0``), the corner is no bound: the peak torque at
        rest, :meth:`MotorSpec.stall_share`, is.

        Parameters
        ----------
        motor : MotorSpec
        quadrant : {"motoring", "braking"}, optional
            The quadrant to check the corner point in. By default the move's:
            ``"braking"`` when the drum pays cable out at the speed peak (the
            holding torque pulls in while the drum turns out), else
            ``"motoring"``. ``"motoring"`` also covers the reverse move.
        """
        quadrant = str(one_of("quadrant", quadrant or ("braking" if self.pays_out else "motoring"), _QUADRANTS))
        return motor_check(motor, self.torque, -self.speed if quadrant == "braking" else self.speed)

    def as_dict(self) -> dict:
        """Plain-number summary (SI plus rpm and HP), e.g. for JSON."""
        return {
            "torque_Nm": self.torque, "speed_rad_s": self.speed, "speed_rpm": self.speed_rpm,
            "power_W": self.power, "power_hp": self.power_hp, "time_law": self.time_law,
            "frame_width_m": self.robot.frame_width, "frame_height_m": self.robot.frame_height,
            "peak_tension_N": self.peak_tension, "peak_location_m": list(self.peak_location),
            "peak_side": self.peak_side, "speed_location_m": list(self.speed_location),
            "pays_out": self.pays_out, "reading": self.input.reading,
            "min_tension_N": self.min_tension, "min_tension_required_N": self.min_tension_required,
            "min_tension_location_m": list(self.min_tension_location),
        }


def size_actuators(inp: SizingInput | None = None, time_law: str = "constant", g: float = GRAVITY, *,
                   rotor_inertia: float = 0.0, n: int = _N_MOVE) -> SizingResult:
    """Size the two motors for a desired workspace and a move (paper §3.1).

    The reading of the paper's program is ``inp.reading`` (module docstring,
    steps 1–6): ``"paper"`` by default, ``"corrected"`` one argument away,
    ``size_actuators(SizingInput(reading="corrected"))``.

    Parameters
    ----------
    inp : SizingInput, optional
        Defaults to Table 1.
    time_law : {"constant", "quintic"}
        How the move is timed: constant effector speed, or the rest-to-rest
        fifth-order law (§3.3.5), whose peak speed is 15/8 of the mean.
    g : float
        Gravity (m/s²).
    rotor_inertia : float
        J ≥ 0 (kg·m²) at each drum shaft, in the torque along the move (:attr:`SizingResult.drum_torque`).
    n : int
        Samples along the move, ≥ 2 (the peak speed is the largest of them).

    Returns
    -------
    SizingResult

    Raises
    ------
    ValueError
        For an unknown ``time_law``, or if some point of the desired workspace
        keeps less than ``f·m·g`` of tension on a side (says by how much).
    """
    inp = inp or SizingInput()
    one_of("time_law", time_law, TIME_LAWS)
    return _size_on(inp, inp.robot(), time_law, positive("g", g, "m/s²"),
                    non_negative("rotor_inertia", rotor_inertia, "kg m^2"), integer("n", n, lo=2))


def _drum_speeds_on_move(robot: Robot, p0: ArrayLike, p1: ArrayLike, duration: float, time_law: str,
                         jacobian: Callable[[Robot, ArrayLike, ArrayLike], NDArray[np.float64]] = inverse_jacobian,
                         ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Positions (2, n) (m) and drum speeds (n, 2) (rad/s, + pays out) along a straight move sampled densely
    (:func:`cdpr.model.straight_path`, :func:`cdpr.joint_speeds` through ``jacobian``: :func:`cdpr.inverse_jacobian`
    or :func:`cdpr.inverse_jacobian` with ``printed=True``)."""
    t = np.linspace(0.0, duration, _N_MOVE)
    pos, vel, _ = straight_path(p0, p1, duration, t, time_law)
    return pos, np.stack(joint_speeds(robot, pos[0], pos[1], vel[0], vel[1], jacobian=jacobian), axis=-1)


def _drum_rates(robot: Robot, pos: NDArray[np.float64], vel: NDArray[np.float64], acc: NDArray[np.float64],
                jacobian: Callable[[Robot, ArrayLike, ArrayLike], NDArray[np.float64]],
                ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Drum speeds (eq. 7–8 through ``jacobian``, :func:`cdpr.joint_speeds`) and accelerations (rad/s, rad/s²).

    ``q̇ = J⁻¹(p) ṗ``, so ``q̈ = J⁻¹(p) p̈ + (dJ⁻¹/dt) ṗ`` with ``dJ⁻¹/dt`` the derivative of J⁻¹ along ``ṗ``,
    taken by a central difference over ±``_DT`` s of travel: the time derivative of the very speeds the reading
    gives, for the derived eq. 8 or the printed one alike.
    """
    qd = np.stack(joint_speeds(robot, pos[0], pos[1], vel[0], vel[1], jacobian=jacobian), axis=-1)
    ahead, behind = (jacobian(robot, pos[0] + s * _DT * vel[0], pos[1] + s * _DT * vel[1]) for s in (1.0, -1.0))
    jinv_dot = (ahead - behind) / (2.0 * _DT)
    qdd = np.einsum("...ij,j...->...i", jacobian(robot, pos[0], pos[1]), acc)
    return qd, qdd + np.einsum("...ij,j...->...i", jinv_dot, vel)


def _dynamic_tensions(robot: Robot, pos: NDArray[np.float64], acc: NDArray[np.float64], mass: float,
                      g: float = GRAVITY) -> NDArray[np.float64]:
    """Per-side tensions that give the effector acceleration ``acc`` (N), shape (n, 2): the drum load
    torques of :func:`cdpr.model.statics.drum_load_torques` (the package's one load model) over the drum radius."""
    load = drum_load_torques(robot, pos[0], pos[1], mass, acc[0], acc[1], g)
    return np.stack(load, axis=-1) / robot.pulley_radius




def _move_arrays(inp: SizingInput, robot: Robot, move: tuple[NDArray[np.float64], NDArray[np.float64]],
                 time_law: str, rotor_inertia: float, n: int, g: float) -> tuple[NDArray[np.float64], ...]:
    """Along ``move`` (``inp.move(robot)``) in ``robot``: t, position (2, n), drum speed, acceleration, static
    tension, tension and torque (n, 2) (:class:`SizingResult`'s fields of the same names)."""
    p0, p1 = move
    t = np.linspace(0.0, inp.move_time, n)
    pos, vel, acc = straight_path(p0, p1, inp.move_time, t, time_law)
    qd, qdd = _drum_rates(robot, pos, vel, acc, inp.speed_jacobian)
    static = np.stack(cable_tensions(robot, pos[0], pos[1], inp.payload, g), axis=-1)
    tension = _dynamic_tensions(robot, pos, acc, inp.payload, g)
    return t, pos, qd, qdd, static, tension, tension * robot.pulley_radius - rotor_inertia * qdd


def _size_on(inp: SizingInput, robot: Robot, time_law: str, g: float, rotor_inertia: float = 0.0,
             n: int = _N_MOVE) -> SizingResult:
    """:func:`size_actuators` for ``inp`` in a given frame ``robot``."""
    bounds = inp.bounds(robot)
    x_lo, x_hi, y_lo, y_hi = bounds
    t_peak, loc_peak, side = _edge_extreme(robot, x_lo, x_hi, y_hi, inp.payload, g, largest=True)
    t_low, loc_low, _ = _edge_extreme(robot, x_lo, x_hi, y_lo, inp.payload, g, largest=False)
    required = inp.min_tension_factor * inp.payload * g
    if t_low < required:
        raise ValueError(
            f"the desired workspace violates min_tension_factor = {inp.min_tension_factor}: the tension falls "
            f"to {t_low:.4g} N at ({loc_low[0]:.4g}, {loc_low[1]:.4g}) m, {required - t_low:.4g} N "
            f"({100 * (1 - t_low / required):.3g} %) below the required {required:.4g} N; lower "
            f"min_tension_factor below {t_low / (inp.payload * g):.4g} or change dimension_factor"
        )
    move = inp.move(robot)
    t, pos, qd, qdd, static, tension, torque = _move_arrays(inp, robot, move, time_law, rotor_inertia, n, g)
    k, i = np.unravel_index(int(np.argmax(np.abs(qd))), qd.shape)
    return SizingResult(
        input=inp, robot=robot, time_law=time_law, torque=t_peak * robot.pulley_radius,
        speed=float(abs(qd[k, i])), peak_tension=t_peak, peak_location=loc_peak, peak_side=side,
        speed_location=(float(pos[0, k]), float(pos[1, k])), pays_out=bool(qd[k, i] > 0), min_tension=t_low,
        min_tension_location=loc_low, min_tension_required=required, bounds=bounds, move=move,
        rotor_inertia=rotor_inertia, t=t, x=pos[0], y=pos[1], drum_speed=qd, drum_acceleration=qdd,
        static_tension=static, tension=tension, drum_torque=torque,
    )
