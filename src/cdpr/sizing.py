"""Parametric actuator sizing: the paper's §3.1 program, its §3.2 motor check, and a dynamic sizing.

The paper's program takes Table 1 (a desired workspace, an effector, a
payload, a dimension factor, a minimum-tension safety factor, a pulley
radius and a move) and reports Table 2 (minimum torque, maximum speed,
power). The program's code is unpublished and its equations carry typos, so
how it gets Table 2 has to be reconstructed. :func:`size_actuators` offers
two named readings (:data:`SIZING_READINGS`, the field
:attr:`SizingInput.reading`), which differ in steps 1 and 5 only:

- ``"paper"`` (the default): the desired workspace on the frame's floor
  line, its lowest effector centres at y = 0, and eq. 8 *as printed*
  (:func:`cdpr.printed_inverse_jacobian`). It gives all three Table 2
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

Sign conventions: drum speeds are positive when the drum pays cable out
(as :func:`cdpr.joint_speeds`); drum torques of :class:`MoveProfile` are
positive when they pull cable in (what holds the payload up).
:func:`check_motor` takes torque and speed in one common sense of rotation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np
from scipy.optimize import brentq

from .kinematics import Robot, cable_geometry, inverse_jacobian, min_dimension_factor, printed_inverse_jacobian
from .paper import PAPER, Comparison, compare
from .statics import G, cable_tensions, drum_load_torques
from .trajectory import TIME_LAWS, path_parameter

__all__ = [
    "WATTS_PER_HP",
    "RAD_S_PER_RPM",
    "TIME_LAWS",
    "SIZING_READINGS",
    "QUADRANTS",
    "SizingInput",
    "SizingResult",
    "size_actuators",
    "MoveProfile",
    "move_profile",
    "DynamicSizing",
    "dynamic_sizing",
    "static_sizing_limit",
    "MotorSpec",
    "MotorCheck",
    "check_motor",
    "Reading",
    "table2_readings",
    "reading_comparisons",
    "paper_comparisons",
]

#: Watts in one mechanical horsepower (550 ft·lbf/s).
WATTS_PER_HP = 745.6998715822702
#: rad/s in one revolution per minute.
RAD_S_PER_RPM = 2.0 * math.pi / 60.0
_N_MOVE = 401  # samples along a move
#: The named readings of the paper's sizing program (:attr:`SizingInput.reading`), the paper's first.
SIZING_READINGS = ("paper", "corrected")
# Per reading: placement of the desired workspace (cdpr.PLACEMENTS) and the J⁻¹ of eq. 8.
_READING_MODEL = {"paper": ("floor-line", printed_inverse_jacobian), "corrected": ("inside", inverse_jacobian)}


def _table1(name: str) -> float:
    return float(PAPER.value(f"sizing_input.{name}"))


def _finite(name: str, value, lo: float, hi: float = math.inf, *, lo_open=True, unit="") -> None:
    ok = isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool)
    ok = ok and math.isfinite(value) and (value > lo if lo_open else value >= lo) and value <= hi
    if not ok:
        rng = f"{'>' if lo_open else '>='} {lo}" + (f" and <= {hi}" if math.isfinite(hi) else "")
        raise ValueError(f"{name} must be a finite number {rng}{f' ({unit})' if unit else ''}, got {value!r}")


@dataclass(frozen=True)
class SizingInput:
    """The inputs of the paper's sizing program (Table 1), in SI units.

    Defaults are Table 1's values (read from :data:`cdpr.PAPER`).

    Parameters
    ----------
    workspace_length, workspace_height : float
        Desired workspace of effector centres, horizontal and vertical (m), > 0.
    effector_width, effector_height : float
        The effector (m), > 0.
    payload : float
        Mass moved (kg), > 0.
    dimension_factor : float
        k > 1: the frame is k times the desired workspace.
    min_tension_factor : float
        f ≥ 0: each side must keep at least ``f·payload·g`` of tension (N).
    pulley_radius : float
        Drum radius r (m), > 0.
    x_initial, x_final : float
        Move's start and end, horizontal, in desired-workspace coordinates
        (m), in ``[0, workspace_length]``.
    y_initial, y_final : float
        The same, vertical (m), in ``[0, workspace_height]``.
    move_time : float
        Duration of the move (s), > 0.
    reading : {"paper", "corrected"}
        How the paper's program is read (module docstring): ``"paper"``
        (default) puts the desired workspace's lowest centres at y = 0 and
        uses eq. 8 as printed; ``"corrected"`` puts them at y = h/2 and uses
        the derived eq. 8. The frame is the same under both.

    Raises
    ------
    ValueError
        Naming the first parameter outside its range.
    """

    workspace_length: float = _table1("workspace_length")
    workspace_height: float = _table1("workspace_height")
    effector_width: float = _table1("effector_width")
    effector_height: float = _table1("effector_height")
    payload: float = _table1("payload")
    dimension_factor: float = _table1("dimension_factor")
    min_tension_factor: float = _table1("min_tension_factor")
    pulley_radius: float = _table1("pulley_radius")
    x_initial: float = _table1("x_initial")
    x_final: float = _table1("x_final")
    y_initial: float = _table1("y_initial")
    y_final: float = _table1("y_final")
    move_time: float = _table1("move_time")
    reading: str = "paper"

    def __post_init__(self):
        if self.reading not in SIZING_READINGS:
            raise ValueError(f"reading must be one of {SIZING_READINGS}, got {self.reading!r}")
        for name in ("workspace_length", "workspace_height", "effector_width", "effector_height",
                     "pulley_radius"):
            _finite(name, getattr(self, name), 0.0, unit="m")
        _finite("payload", self.payload, 0.0, unit="kg")
        _finite("dimension_factor", self.dimension_factor, 1.0)
        _finite("min_tension_factor", self.min_tension_factor, 0.0, lo_open=False)
        _finite("move_time", self.move_time, 0.0, unit="s")
        for name in ("x_initial", "x_final"):
            _finite(name, getattr(self, name), 0.0, self.workspace_length, lo_open=False, unit="m")
        for name in ("y_initial", "y_final"):
            _finite(name, getattr(self, name), 0.0, self.workspace_height, lo_open=False, unit="m")
        self.robot()  # the frame must hold the desired workspace: dimension_factor > min_dimension_factor

    @property
    def min_dimension_factor(self) -> float:
        """Smallest k (exclusive) that keeps the effector's corners strictly
        between and below the pulleys over the whole desired workspace:
        ``k > 1 + w/length`` and ``k > 1 + h/height``
        (:func:`cdpr.kinematics.min_dimension_factor`). The frame is the same
        under both readings, so is this bound (for the ``"paper"`` placement
        it is a little stricter than the geometry needs)."""
        return min_dimension_factor(self.workspace_length, self.workspace_height, self.effector_width,
                                    self.effector_height)

    def replace(self, **changes) -> SizingInput:
        """A copy with ``changes`` applied (validated again)."""
        values = {f.name: getattr(self, f.name) for f in fields(self)}
        unknown = set(changes) - set(values)
        if unknown:
            raise ValueError(f"unknown SizingInput fields {sorted(unknown)}; known: {sorted(values)}")
        return SizingInput(**{**values, **changes})

    def robot(self) -> Robot:
        """The frame the program chooses (:meth:`cdpr.Robot.from_workspace`)."""
        return Robot.from_workspace(self.workspace_length, self.workspace_height, self.effector_width,
                                    self.effector_height, self.dimension_factor, self.pulley_radius)

    @property
    def placement(self) -> str:
        """Where the desired workspace sits under :attr:`reading` (:data:`cdpr.PLACEMENTS`)."""
        return _READING_MODEL[self.reading][0]

    def speed_jacobian(self, robot: Robot, x, y) -> np.ndarray:
        """The reading's J⁻¹ of eq. 8 at (x, y) (rad/m): printed (``"paper"``) or derived."""
        return _READING_MODEL[self.reading][1](robot, x, y)

    def bounds(self, robot: Robot | None = None) -> tuple[float, float, float, float]:
        """Desired workspace ``(x_min, x_max, y_min, y_max)`` in frame coordinates (m), placed as the reading says."""
        robot = robot or self.robot()
        return robot.desired_workspace(self.workspace_length, self.workspace_height, self.placement)

    def move(self, robot: Robot | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Move's start and end points ``(p0, p1)`` in frame coordinates (m), shape (2,) each."""
        robot = robot or self.robot()
        size = self.workspace_length, self.workspace_height, self.placement
        return (np.array(robot.desired_to_frame(self.x_initial, self.y_initial, *size)),
                np.array(robot.desired_to_frame(self.x_final, self.y_final, *size)))


def _edge_tensions(robot: Robot, x_lo: float, x_hi: float, y: float, mass: float):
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
    return x, np.array(cable_tensions(robot, x, y, mass))


def _edge_extreme(robot: Robot, x_lo, x_hi, y, mass, largest: bool):
    x, t = _edge_tensions(robot, x_lo, x_hi, y, mass)
    flat = int(np.argmax(t) if largest else np.argmin(t))
    side, i = divmod(flat, x.size)
    return float(t[side, i]), (float(x[i]), float(y)), ("left", "right")[side]


def _move_samples(p0, p1, duration: float, time_law: str, n: int = _N_MOVE):
    """Times, positions, velocities and accelerations along a straight move."""
    t = np.linspace(0.0, duration, n)
    s, ds, dds = path_parameter(duration, t, time_law)
    dp = (p1 - p0)[:, None]
    return t, p0[:, None] + dp * s, dp * ds, dp * dds


def _drum_rates(robot: Robot, pos, vel, acc):
    """Drum speeds (eq. 7–8, via :func:`cdpr.inverse_jacobian`) and accelerations (rad/s, rad/s²).

    Accelerations differentiate ``L = sqrt(a² + d²)`` twice:
    ``L̈ = (ȧ² + a ä + ḋ² + d d̈ - L̇²) / L`` and ``q̈ = L̈ / r``.
    """
    jinv = inverse_jacobian(robot, pos[0], pos[1])
    qd = np.einsum("nij,jn->ni", jinv, vel)
    a, b, d = cable_geometry(robot, pos[0], pos[1])
    r = robot.pulley_radius
    qdd = np.empty_like(qd)
    for i, (h, hd, hdd) in enumerate(((a, vel[0], acc[0]), (b, -vel[0], -acc[0]))):
        length = np.hypot(h, d)
        ld = (h * hd - d * vel[1]) / length
        qdd[:, i] = (hd**2 + h * hdd + vel[1] ** 2 - d * acc[1] - ld**2) / (length * r)
    return qd, qdd


def _dynamic_tensions(robot: Robot, pos, acc, mass: float, g: float = G):
    """Per-side tensions that give the effector acceleration ``acc`` (N), shape (n, 2): the drum load
    torques of :func:`cdpr.statics.drum_load_torques` (the package's one load model) over the drum radius."""
    load = drum_load_torques(robot, pos[0], pos[1], mass, acc[0], acc[1], g)
    return np.stack(load, axis=-1) / robot.pulley_radius


@dataclass(frozen=True)
class SizingResult:
    """The actuator requirement for one :class:`SizingInput` (Table 2 and more).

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

    @property
    def power(self) -> float:
        """Torque × speed (W)."""
        return self.torque * self.speed

    @property
    def speed_rpm(self) -> float:
        """Peak drum speed (rpm)."""
        return self.speed / RAD_S_PER_RPM

    @property
    def power_hp(self) -> float:
        """Power (mechanical HP)."""
        return self.power / WATTS_PER_HP

    @property
    def min_tension_margin(self) -> float:
        """``min_tension - min_tension_required`` (N), ≥ 0 for any result."""
        return self.min_tension - self.min_tension_required

    def check_motor(self, motor: MotorSpec, quadrant: str | None = None) -> MotorCheck:
        """:func:`check_motor` at the conservative corner point (peak torque, peak speed).

        Parameters
        ----------
        motor : MotorSpec
        quadrant : {"motoring", "braking"}, optional
            The quadrant to check the corner point in. By default the move's:
            ``"braking"`` when the drum pays cable out at the speed peak (the
            holding torque pulls in while the drum turns out), else
            ``"motoring"``. ``"motoring"`` also covers the reverse move.
        """
        quadrant = quadrant or ("braking" if self.pays_out else "motoring")
        if quadrant not in QUADRANTS:
            raise ValueError(f"quadrant must be one of {QUADRANTS}, got {quadrant!r}")
        return check_motor(motor, self.torque, -self.speed if quadrant == "braking" else self.speed)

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


def size_actuators(inp: SizingInput | None = None, time_law: str = "constant", g: float = G) -> SizingResult:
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
    return _size_on(inp, inp.robot(), time_law, g)


def _move_speeds(robot: Robot, p0, p1, duration: float, time_law: str, jacobian):
    """Positions (2, n) (m) and drum speeds (n, 2) (rad/s, + pays out) along a straight move,
    through ``jacobian`` (:func:`cdpr.inverse_jacobian` or :func:`cdpr.printed_inverse_jacobian`)."""
    _, pos, vel, _ = _move_samples(np.asarray(p0, float), np.asarray(p1, float), duration, time_law)
    return pos, np.einsum("nij,jn->ni", jacobian(robot, pos[0], pos[1]), vel)


def _size_on(inp: SizingInput, robot: Robot, time_law: str, g: float) -> SizingResult:
    """:func:`size_actuators` for ``inp`` in a given frame ``robot``."""
    x_lo, x_hi, y_lo, y_hi = inp.bounds(robot)
    t_peak, loc_peak, side = _edge_extreme(robot, x_lo, x_hi, y_hi, inp.payload, largest=True)
    t_low, loc_low, _ = _edge_extreme(robot, x_lo, x_hi, y_lo, inp.payload, largest=False)
    required = inp.min_tension_factor * inp.payload * g
    if t_low < required:
        raise ValueError(
            f"the desired workspace violates min_tension_factor = {inp.min_tension_factor}: the tension falls "
            f"to {t_low:.4g} N at ({loc_low[0]:.4g}, {loc_low[1]:.4g}) m, {required - t_low:.4g} N "
            f"({100 * (1 - t_low / required):.3g} %) below the required {required:.4g} N; lower "
            f"min_tension_factor below {t_low / (inp.payload * g):.4g} or change dimension_factor"
        )
    pos, qd = _move_speeds(robot, *inp.move(robot), inp.move_time, time_law, _READING_MODEL[inp.reading][1])
    k, i = np.unravel_index(int(np.argmax(np.abs(qd))), qd.shape)
    return SizingResult(
        input=inp, robot=robot, time_law=time_law, torque=t_peak * robot.pulley_radius,
        speed=float(abs(qd[k, i])), peak_tension=t_peak, peak_location=loc_peak, peak_side=side,
        speed_location=(float(pos[0, k]), float(pos[1, k])), pays_out=bool(qd[k, i] > 0), min_tension=t_low,
        min_tension_location=loc_low, min_tension_required=required,
    )


@dataclass(frozen=True)
class MoveProfile:
    """Drum speeds, tensions and torques along the move, per motor (left, right).

    Attributes
    ----------
    t : ndarray, shape (n,)
        Time (s).
    x, y : ndarray, shape (n,)
        Effector centre (m), frame coordinates.
    speed, acceleration : ndarray, shape (n, 2)
        Drum speed (rad/s) and acceleration (rad/s²); positive pays cable out.
    static_tension, tension : ndarray, shape (n, 2)
        Per-side tension holding the effector still there, and the one that
        also accelerates it (N).
    torque : ndarray, shape (n, 2)
        Motor torque at the drum (N·m): ``tension·r - J q̈``.
    """

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    speed: np.ndarray
    acceleration: np.ndarray
    static_tension: np.ndarray
    tension: np.ndarray
    torque: np.ndarray


def move_profile(inp: SizingInput | None = None, time_law: str = "quintic", rotor_inertia: float = 0.0,
                 n: int = _N_MOVE, g: float = G) -> MoveProfile:
    """Speeds, tensions and torques along the move of ``inp`` (beyond the paper's static sizing).

    The effector (mass = payload) is a point mass pulled by the two sides'
    tensions and gravity; each drum adds its inertia ``rotor_inertia``
    (drum plus the motor's rotor reflected through the gearbox, kg·m²):
    the motor torque is ``T·r - J q̈`` (q positive pays cable out). With the
    constant-speed law the start and stop are velocity steps whose impulses
    are not represented: only the geometric accelerations in between are.

    Parameters
    ----------
    inp : SizingInput, optional
    time_law : {"constant", "quintic"}
    rotor_inertia : float
        J ≥ 0 (kg·m²) at the drum shaft.
    n : int
        Samples along the move, ≥ 2.
    g : float
        Gravity (m/s²).
    """
    inp = inp or SizingInput()
    _finite("rotor_inertia", rotor_inertia, 0.0, lo_open=False, unit="kg m^2")
    if n < 2:
        raise ValueError(f"n must be >= 2 samples, got {n!r}")
    robot = inp.robot()
    p0, p1 = inp.move(robot)
    t, pos, vel, acc = _move_samples(p0, p1, inp.move_time, time_law, n)
    qd, qdd = _drum_rates(robot, pos, vel, acc)
    static = np.stack(cable_tensions(robot, pos[0], pos[1], inp.payload, g), axis=-1)
    tension = _dynamic_tensions(robot, pos, acc, inp.payload, g)
    torque = tension * robot.pulley_radius - rotor_inertia * qdd
    return MoveProfile(t, pos[0], pos[1], qd, qdd, static, tension, torque)


@dataclass(frozen=True)
class DynamicSizing:
    """Static against dynamic torque for the fifth-order move.

    Attributes
    ----------
    move_time : float
        (s).
    static_torque : float
        The static sizing over the whole desired workspace (N·m), as
        :attr:`SizingResult.torque`.
    move_static_torque : float
        Peak static torque along the move only (N·m).
    dynamic_torque : float
        Peak ``|motor torque|`` along the fifth-order move, inertia included (N·m).
    min_tension : float
        Smallest per-side tension along the move, inertia included (N).
    min_tension_required : float
        ``f·m·g`` (N).
    rotor_inertia : float
        (kg·m²).
    """

    move_time: float
    static_torque: float
    move_static_torque: float
    dynamic_torque: float
    min_tension: float
    min_tension_required: float
    rotor_inertia: float

    @property
    def static_enough(self) -> bool:
        """True when the static sizing covers the move: the dynamic peak does
        not exceed the static torque and no cable falls below ``f·m·g``."""
        return self.dynamic_torque <= self.static_torque and self.min_tension >= self.min_tension_required


def dynamic_sizing(inp: SizingInput | None = None, move_time: float | None = None,
                   rotor_inertia: float = 0.0, g: float = G) -> DynamicSizing:
    """Compare the static sizing with the torque the fifth-order move really needs.

    Parameters
    ----------
    inp : SizingInput, optional
    move_time : float, optional
        Overrides ``inp.move_time`` (s).
    rotor_inertia : float
        Per-drum inertia (kg·m²), see :func:`move_profile`.
    g : float
        Gravity (m/s²).
    """
    inp = inp or SizingInput()
    if move_time is not None:
        inp = inp.replace(move_time=move_time)
    res = size_actuators(inp, "quintic", g)
    prof = move_profile(inp, "quintic", rotor_inertia, g=g)
    r = res.robot.pulley_radius
    return DynamicSizing(inp.move_time, res.torque, float(prof.static_tension.max() * r),
                         float(np.abs(prof.torque).max()), float(prof.tension.min()),
                         res.min_tension_required, rotor_inertia)


def static_sizing_limit(inp: SizingInput | None = None, rotor_inertia: float = 0.0,
                        t_lo: float = 0.02, t_hi: float = 100.0) -> float:
    """Shortest fifth-order move time (s) from which the static sizing is enough.

    The root of ``max(dynamic - static torque (N·m), f·m·g - min tension (N)·r)``
    in move time, found from a geometric scan of ``[t_lo, t_hi]`` and refined
    with :func:`scipy.optimize.brentq`. Returns ``t_lo`` if the static sizing
    is enough over the whole range.

    Raises
    ------
    ValueError
        If the static sizing is not enough even for a move of ``t_hi``.
    """
    inp = inp or SizingInput()

    def excess(tm: float) -> float:
        ds = dynamic_sizing(inp, tm, rotor_inertia)
        r = inp.pulley_radius
        return max(ds.dynamic_torque - ds.static_torque, (ds.min_tension_required - ds.min_tension) * r)

    times = np.geomspace(t_lo, t_hi, 25)
    bad = [tm for tm in times if excess(tm) > 0]
    if not bad:
        return float(t_lo)
    last = max(bad)
    if last >= t_hi:
        raise ValueError(f"the static sizing is not enough even for a move of t_hi = {t_hi} s")
    nxt = float(times[np.searchsorted(times, last) + 1])
    return float(brentq(excess, last, nxt, xtol=1e-6))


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

    def __post_init__(self):
        _finite("stall_torque", self.stall_torque, 0.0, unit="N m")
        _finite("free_speed", self.free_speed, 0.0, unit="rad/s")

    @classmethod
    def from_paper(cls) -> MotorSpec:
        """The prototype's 70:1 gearmotor at 12 V (the paper's Table 3)."""
        return cls(float(PAPER.value("motor.stall_torque")),
                   float(PAPER.value("motor.free_speed_rpm")) * RAD_S_PER_RPM,
                   f"{PAPER.value('motor.gear_ratio')}:1 gearmotor at {PAPER.value('motor.voltage'):g} V "
                   "(Table 3)")

    def torque_at(self, speed):
        """Torque available at ``speed`` (rad/s) when motoring: ``τ_s (1 - ω/ω_0)`` (N·m)."""
        return self.stall_torque * (1.0 - np.asarray(speed, dtype=float) / self.free_speed)

    def speed_at(self, torque):
        """Speed reached under ``torque`` (N·m) when motoring: ``ω_0 (1 - τ/τ_s)`` (rad/s)."""
        return self.free_speed * (1.0 - np.asarray(torque, dtype=float) / self.stall_torque)

    def available_torque(self, speed, quadrant: str = "motoring"):
        """Largest |torque| (N·m) at |speed| ``speed`` (rad/s) in ``quadrant``.

        ``τ_s (1 - |ω|/ω_0)`` motoring (0 beyond the free speed),
        ``τ_s (1 + |ω|/ω_0)`` braking (the line extended, see Notes).
        """
        if quadrant not in QUADRANTS:
            raise ValueError(f"quadrant must be one of {QUADRANTS}, got {quadrant!r}")
        sign = 1.0 if quadrant == "braking" else -1.0
        return np.maximum(self.stall_torque * (1.0 + sign * np.abs(np.asarray(speed, float)) / self.free_speed),
                          0.0)

    @property
    def max_power(self) -> float:
        """Peak mechanical power, at half the stall torque and half the free speed (W)."""
        return 0.25 * self.stall_torque * self.free_speed


#: The quadrants of the torque–speed plane :func:`check_motor` tells apart.
QUADRANTS = ("motoring", "braking")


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
    """

    motor: MotorSpec
    torque: float
    speed: float
    quadrant: str
    load: float
    torque_available: float
    speed_available: float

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


def check_motor(motor: MotorSpec, torque, speed) -> MotorCheck:
    """Check operating points against ``motor``'s linear torque–speed line, quadrant by quadrant.

    Parameters
    ----------
    motor : MotorSpec
    torque, speed : array_like
        Required torque (N·m) and speed (rad/s), *signed in one common sense
        of rotation* (either, as long as both use it), broadcast. τ·ω > 0 is
        motoring, τ·ω < 0 braking; τ·ω = 0 is checked as motoring (the
        stricter line). E.g. for a drum whose torque pulls cable in and whose
        speed is counted paying out (:class:`MoveProfile`), pass
        ``(torque, -speed)``: lowering the payload is then braking. The point
        with the largest load is reported.

    Returns
    -------
    MotorCheck
        ``load = |τ|/τ_s + s·|ω|/ω_0`` with s = +1 motoring, -1 braking:
        ``load ≤ 1`` ⇔ ``|τ| ≤ τ_s (1 - s·|ω|/ω_0)``, the line (extended
        into the braking quadrant, :class:`MotorSpec`'s Notes).
    """
    tau, om = np.broadcast_arrays(np.asarray(torque, float), np.asarray(speed, float))
    if not (np.all(np.isfinite(tau)) and np.all(np.isfinite(om))):
        raise ValueError("torque and speed must be finite (N m, rad/s)")
    braking = tau * om < 0
    load = np.abs(tau) / motor.stall_torque + np.where(braking, -1.0, 1.0) * np.abs(om) / motor.free_speed
    k = np.unravel_index(np.argmax(load), load.shape)
    t_k, w_k = float(tau[k]), float(om[k])
    quadrant = QUADRANTS[int(braking[k])]
    w_avail = math.inf if quadrant == "braking" else float(motor.speed_at(abs(t_k)))
    return MotorCheck(motor, t_k, w_k, quadrant, float(load[k]), float(motor.available_torque(w_k, quadrant)),
                      w_avail)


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
        return self.speed / RAD_S_PER_RPM

    @property
    def power_hp(self) -> float:
        """Torque × speed (HP)."""
        return self.torque * self.speed / WATTS_PER_HP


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
    """
    inp = inp or SizingInput()
    paper = size_actuators(inp.replace(reading="paper"))
    corr_inp = inp.replace(reading="corrected")
    corr = size_actuators(corr_inp)
    robot, r = corr.robot, inp.pulley_radius

    def speed(p0, p1, jacobian) -> float:
        return float(np.abs(_move_speeds(robot, p0, p1, inp.move_time, "constant", jacobian)[1]).max())

    p0, p1 = corr_inp.move(robot)
    raw = np.array([[inp.x_initial, inp.y_initial], [inp.x_final, inp.y_final]])
    start = max(cable_tensions(robot, p0[0], p0[1], inp.payload)) * r
    return [
        Reading("paper", "desired workspace on the floor line (lowest centres at y = 0), eq. 8 as printed",
                paper.torque, paper.speed),
        Reading("corrected", "desired workspace inside the frame (lowest centres at y = h/2), eq. 8 derived",
                corr.torque, corr.speed),
        Reading("floor-line", "as paper, but eq. 8 derived", paper.torque,
                speed(*inp.replace(reading="paper").move(robot), inverse_jacobian)),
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


#: Table 2's outputs: (key in cdpr.PAPER, attribute of Reading, name).
_TABLE2_OUTPUTS = (("sizing_output.torque", "torque", "torque"), ("sizing_output.speed_rpm", "speed_rpm", "speed"),
                   ("sizing_output.power_hp", "power_hp", "power"))


def reading_comparisons(inp: SizingInput | None = None) -> dict[tuple[str, str], Comparison]:
    """Table 2 under every reading of :func:`table2_readings`, beside the paper's values.

    Returns
    -------
    dict
        ``{(reading name, output): Comparison}`` with output ``"torque"``
        (N·m), ``"speed"`` (rpm) or ``"power"`` (HP), in the readings' order.
    """
    out = {}
    for r in table2_readings(inp):
        kind = "default" if r.name == SizingInput().reading else "other"
        for key, attr, name in _TABLE2_OUTPUTS:
            label = f"Table 2 {name}, {kind} reading '{r.name}' ({r.description})"
            out[r.name, name] = compare(key, getattr(r, attr), label, chapter="3.1")
    return out


def paper_comparisons() -> list[Comparison]:
    """Table 2 against :func:`size_actuators` on Table 1 (constant-speed law, default ``"paper"`` reading),
    chapter 3.1."""
    res = size_actuators()
    tag = f" ('{res.input.reading}' reading)"
    return [
        compare("sizing_output.torque", res.torque, "Minimum torque required" + tag, chapter="3.1"),
        compare("sizing_output.speed_rpm", res.speed_rpm, "Maximum velocity" + tag, chapter="3.1"),
        compare("sizing_output.power_hp", res.power_hp, "Power" + tag, chapter="3.1"),
    ]
