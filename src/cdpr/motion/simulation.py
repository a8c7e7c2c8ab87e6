"""Cartesian moves end to end: desired path → motors → encoders → simulated path (paper §4).

:func:`simulate_move` chains the book's models the way the paper's
"simulated" trajectories (red in its Figs 22–24) were made: a fifth-order
straight-line path of the effector (§3.3.5) → inverse kinematics (eq. 1–2)
→ one motor-angle reference per drum → two closed-loop motors, each the
drive of :func:`cdpr.simulate_drive` (eq. 12 plant, Table 4's PD, PWM
saturation, encoder quantisation, sample and hold) → the encoder angles →
forward kinematics → the simulated effector path.

Payload
-------
The drums carry the payload: each side's tension times the drum radius
(:func:`cdpr.model.drum_load_torques`, the statics of eq. 4–6 plus ``m a``) loads
its motor, entering each drive through Table 3's PWM-to-torque relation
(:func:`cdpr.identification.load_input`; see :mod:`cdpr.control.drive`). The move starts from
rest with the drives holding the start against its load — a PD with the
steady error ``load / P`` of drum angle, a controller with an integrator
with none — and the encoders, hence eq. 2's cable lengths, are zeroed
there with the effector at ``start``: only the *change* of the load along
the move shows (the paper's encoder-based paths ran without the payload; that its
filmed paths start from such a loaded rest is our assumption). The load at each sample
is taken at the effector's *true* pose then (the forward kinematics of the
true drum angles, not of the encoder counts), with the desired path's
acceleration for the ``m a`` term (3 % of the weight on a 2 s move), and
held over the sample like the input. The two drives are coupled through
that pose, which is known at the start of each sample (the load is
causal), so :func:`simulate_move` steps them together (the loads by
:func:`cdpr.model.statics.load_torques_at_lengths`, the same tensions on plain
floats). ``load=False`` drops the load and gives
exactly the load-free drives.

Through a lossy gear the rest at the start depends on each drum's last motion
before the move (``"lifting"`` or ``"lowering"``, the *Start history* of
:mod:`cdpr.control.drive`); ``arrival`` names it for both drums
: "lifting" or "lowering" for both, "continuing" (each
drum arrived turning the way it moves next, as after a longer move in the same
direction), "reversing" (each arrived turning the other way, as after the move
back), or a pair of "lifting"/"lowering", (left, right).

Motor time gap
--------------
The paper measured up to 0.2 s between the two motors' responses to the same
step (§3.3.4). We model that as a time gap ``gap`` (s): the right motor runs
its reference ``gap`` seconds late (``gap < 0``: the left motor does). With
``gap = 0`` and identical plants the two drives are the same system.

Deviation and tracking error
----------------------------
The *deviation* is the distance from the desired path (:func:`cdpr.motion.path_distance`;
the definition is ours, see :mod:`cdpr.motion.moves`, which also places the paper's
three moves). The *tracking error* is the distance to the desired point at
the same instant; with a PD on a type-1 plant it is dominated by the loop's
lag along the path, which the paper's path plots do not show.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import control as ct
import numpy as np
from numpy.typing import NDArray

from .._validate import non_negative, one_of, positive, real, real_array
from ..control.drive import _ARRIVALS, DriveParams, DriveResult, _drive_steps, simulate_drive
from ..control.pid import paper_controllers
from ..identification.motor_model import Motor, load_input, paper_motor
from ..model.elasticity import stretch_map
from ..model.kinematics import forward_kinematics, inverse_kinematics, joint_angles
from ..model.robot import Robot
from ..model.statics import GRAVITY, load_torques_at_lengths
from ..model.trajectory import TIME_LAWS, straight_path
from ..sizing.inputs import table1_robot
from .moves import _SETTLE_TIME, Move, _percent_of_length, paper_moves, path_distance

__all__ = ["MoveResult", "simulate_move", "simulate_paper_moves", "stretch_share"]

#: The start histories :func:`simulate_move` names (its ``arrival``; see the module's docstring): both drums
#: "lifting" or "lowering" (the drive's start histories), or each as its move continues or reverses its last motion.
_MOVE_ARRIVALS = (*_ARRIVALS, "continuing", "reversing")

@dataclass(frozen=True)
class MoveResult:
    """One simulated move, sampled at the drive's instants.

    Attributes
    ----------
    t : ndarray, shape (n,)
        Times (s).
    desired : ndarray, shape (2, n)
        Desired effector centre (x, y) (m).
    simulated : ndarray, shape (2, n)
        Effector centre from the encoder angles through forward kinematics (m).
    q_reference : ndarray, shape (2, n)
        Drum-angle references (left, right) (rad), the right one delayed by
        the gap (the left if it is negative).
    q_motor : ndarray, shape (2, n)
        True drum angles (rad).
    q_measured : ndarray, shape (2, n)
        Encoder readings (rad).
    start, end : tuple of float
        The move (m).
    duration : float
        Of the move (s).
    settle : float
        Time simulated after the move (plus the gap) ended (s).
    gap : float
        Time gap of the right motor behind the left (s).
    drive : DriveParams or pair or None
        The drive(s) simulated; None for ideal motors.
    load_torque : ndarray, shape (2, n)
        Load torque applied to the (left, right) drums (N·m,
        :func:`cdpr.model.drum_load_torques` at the effector's true pose, positive
        pulling cable off); zeros when the load is switched off.
    mass : float
        Effector plus payload (kg) the load was computed for (0 without load).
    stretched : ndarray, shape (2, n)
        The simulated path displaced by the cables' stretch (m; encoders zeroed at its first point): set by
        :func:`stretch_share`, empty otherwise (the two arrays; the two floats NaN).
    stretched_deviation : ndarray, shape (n,)
        Per-sample distance of :attr:`stretched` from the desired path (m).
    stretch_alone : float
        Largest deviation of the desired path displaced by the stretch alone (m).
    stretch_displacement : float
        Largest stretch displacement along the desired path, in any direction, along the path included (m).
    """

    t: np.ndarray
    desired: np.ndarray
    simulated: np.ndarray
    q_reference: np.ndarray
    q_motor: np.ndarray
    q_measured: np.ndarray
    start: tuple[float, float]
    end: tuple[float, float]
    duration: float
    settle: float
    gap: float
    drive: DriveParams | tuple[DriveParams, ...] | None = field(default=None, repr=False)
    load_torque: np.ndarray | None = field(default=None, repr=False)
    mass: float = 0.0
    stretched: np.ndarray = field(default_factory=lambda: np.empty((2, 0)), repr=False)
    stretched_deviation: np.ndarray = field(default_factory=lambda: np.empty(0), repr=False)
    stretch_alone: float = math.nan
    stretch_displacement: float = math.nan

    @property
    def length(self) -> float:
        """Length of the move (m)."""
        return math.dist(self.start, self.end)

    @property
    def deviation(self) -> np.ndarray:
        """Per-sample distance of the simulated point from the desired path (m)."""
        return path_distance(self.simulated[0], self.simulated[1], self.start, self.end)

    @property
    def tracking_error(self) -> np.ndarray:
        """Per-sample distance between the simulated and the desired point at the same time (m)."""
        return np.hypot(*(self.simulated - self.desired))

    @property
    def max_deviation(self) -> float:
        """Largest distance from the desired path (m)."""
        return float(self.deviation.max())

    @property
    def max_deviation_percent(self) -> float:
        """:attr:`max_deviation` in % of the move's length."""
        return float(_percent_of_length(self.max_deviation, self.length))

    @property
    def cross_track(self) -> np.ndarray:
        """Per-sample distance of the simulated point from the straight line through start and end (m): sideways
        to the move only, what the deviation is without the overshoot past an end."""
        d = np.asarray(self.end) - np.asarray(self.start)
        rel = self.simulated - np.asarray(self.start)[:, None]
        return np.abs(d[0] * rel[1] - d[1] * rel[0]) / np.hypot(*d)

    @property
    def max_cross_track(self) -> float:
        """Largest :attr:`cross_track` (m)."""
        return float(self.cross_track.max())

    @property
    def max_tracking_error(self) -> float:
        """Largest :attr:`tracking_error` (m)."""
        return float(self.tracking_error.max())

    @property
    def final_error(self) -> float:
        """Distance from the end point at the last sample (m)."""
        return float(np.hypot(*(self.simulated[:, -1] - np.asarray(self.end))))

    @property
    def final_error_percent(self) -> float:
        """:attr:`final_error` in % of the move's length."""
        return float(_percent_of_length(self.final_error, self.length))

    @property
    def drum_travel(self) -> np.ndarray:
        """How far each drum's reference turns over the move, (left, right) (rad, ≥ 0)."""
        return np.ptp(self.q_reference, axis=1)

    def _with_stretch(self) -> tuple[np.ndarray, float]:
        """:attr:`stretched_deviation` and :attr:`stretch_alone`, or a ValueError without them."""
        if not self.stretched_deviation.size:
            raise ValueError("this move carries no stretch: pass it through cdpr.motion.stretch_share first")
        return self.stretched_deviation, self.stretch_alone

    @property
    def max_stretched_deviation(self) -> float:
        """Largest deviation of the simulated path displaced by the stretch (m): the drives and the stretch
        together (:func:`stretch_share`)."""
        return float(self._with_stretch()[0].max())

    @property
    def max_stretched_deviation_percent(self) -> float:
        """:attr:`max_stretched_deviation` in % of the move's length."""
        return float(_percent_of_length(self.max_stretched_deviation, self.length))

    @property
    def stretch_share(self) -> float:
        """``stretch_alone / (stretch_alone + max_deviation)``: the stretch's part of the two error sources (0–1)
        (:func:`stretch_share`).

        0 when both are below 1 nm (round-off: nothing to share).
        """
        alone = self._with_stretch()[1]
        total = alone + self.max_deviation
        return 0.0 if total < 1e-9 else alone / total

    @property
    def stretch_share_percent(self) -> float:
        """:attr:`stretch_share` in %."""
        return 100.0 * self.stretch_share


def _point(name: str, p: Iterable[float], robot: Robot) -> tuple[float, float]:
    """``p`` as ``(x, y)`` (m), checked to keep the effector's corners between and below the pulleys."""
    x, y = (float(v) for v in real_array(name, p, unit="m"))
    w2, h2 = 0.5 * robot.effector_width, 0.5 * robot.effector_height
    if not (w2 < x < robot.frame_width - w2 and y < robot.frame_height - h2):
        raise ValueError(f"{name} must lie in ({w2}, {robot.frame_width - w2}) × (-inf, "
                         f"{robot.frame_height - h2}) m (corners between and below the pulleys), got {p!r}")
    return x, y


def _angles(robot: Robot, start: tuple[float, float], end: tuple[float, float], duration: float,
            t: NDArray[np.floating[Any]],
            time_law: str = "quintic") -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """The straight path under ``time_law`` at ``t`` (m, shape (2, n)), its acceleration (m/s²) and the drum
    angles it needs (rad, shape (2, n), eq. 2 from ``start``)."""
    pos, _, acc = straight_path(start, end, duration, t, time_law)
    return pos, acc, np.stack(joint_angles(robot, pos[0], pos[1], *start))


def _pose(robot: Robot, start: tuple[float, float], q: NDArray[np.float64]) -> NDArray[np.float64]:
    """Effector centre (m) from drum angles ``q`` (rad, shape (2, n)) measured from ``start``."""
    l0 = inverse_kinematics(robot, *start)
    r = robot.pulley_radius
    return np.stack(forward_kinematics(robot, l0[0] + r * q[0], l0[1] + r * q[1]))


def _drum_angles(runs: Sequence[DriveResult], per_rad: Sequence[float], measured: bool = False) -> NDArray[np.float64]:
    """Drum angles (rad, shape (2, n)) of two drive runs from their first sample (the encoders zeroed there)."""
    ys = [run.y_measured if measured else run.y for run in runs]
    return np.stack([(y - y[0]) / u for y, u in zip(ys, per_rad, strict=True)])


def _loaded_drives(robot: Robot, start: tuple[float, float], t: NDArray[np.floating[Any]],
                   refs: Sequence[NDArray[np.float64]],
                   loops: Sequence[tuple[ct.TransferFunction, ct.LTI | Motor, DriveParams]], per_rad: Sequence[float],
                   mass: float, acc: NDArray[np.float64], g: float,
                   stall_torque: float | None,
                   arrival: str | tuple[str, str] = "lifting") -> tuple[list[DriveResult], NDArray[np.float64]]:
    """Both drives stepped together, each sample's drum loads taken at the true pose of that sample.

    Each drive starts holding its first reference against the load at ``start``, from the start history
    ``arrival`` (:func:`simulate_move`); returns the two :class:`cdpr.control.DriveResult` and the load torques (N·m,
    shape (2, n)).
    """
    per_torque = float(load_input(1.0, stall_torque))  # PWM % per N·m
    l0 = [float(v) for v in inverse_kinematics(robot, *start)]
    fx, fy = (mass * acc[0]).tolist(), (mass * (acc[1] + g)).tolist()
    holds = [-per_torque * tq for tq in load_torques_at_lengths(robot, l0[0], l0[1], fx[0], fy[0])]
    edges = _arrivals(arrival, refs, holds)
    gens = [_drive_steps(*loop, t, ref, h, a) for loop, ref, h, a in zip(loops, refs, holds, edges, strict=True)]
    gl, gr = gens
    y_left, y_right = next(gl), next(gr)
    y0_left, y0_right = y_left, y_right
    k_left, k_right = (robot.pulley_radius / u for u in per_rad)  # m of cable per plant unit
    for fxk, fyk in zip(fx, fy, strict=True):
        tl, tr = load_torques_at_lengths(robot, l0[0] + k_left * (y_left - y0_left),
                                         l0[1] + k_right * (y_right - y0_right), fxk, fyk)
        y_left, y_right = gl.send(-per_torque * tl), gr.send(-per_torque * tr)
    runs = []
    for gen in gens:
        try:
            next(gen)
        except StopIteration as stop:
            runs.append(stop.value)
    return runs, -np.stack([np.asarray(run.load) for run in runs]) / per_torque


def _arrivals(arrival: str | tuple[str, str], refs: Sequence[NDArray[np.float64]],
              holds: Sequence[float]) -> tuple[str, str]:
    """Each drum's start edge ("lifting" or "lowering") from ``arrival`` (as :func:`simulate_move` takes it).

    A drum lifts when its reference moves against its load (the load input opposes positive motion).
    """
    if not isinstance(arrival, str):
        pair = tuple(arrival)
        if len(pair) != 2:
            raise ValueError(f"arrival must be one of {_MOVE_ARRIVALS} or a (left, right) pair of {_ARRIVALS}, "
                             f"got {arrival!r}")
        return one_of("arrival", pair[0], _ARRIVALS), one_of("arrival", pair[1], _ARRIVALS)  # type: ignore[return-value]
    one_of("arrival", arrival, _MOVE_ARRIVALS)
    if arrival in _ARRIVALS:
        return arrival, arrival
    lifts = [(float(r[-1]) - float(r[0])) * h >= 0 for r, h in zip(refs, holds, strict=True)]
    same = arrival == "continuing"
    return tuple("lifting" if lift == same else "lowering" for lift in lifts)  # type: ignore[return-value]


def simulate_move(robot: Robot, start: Iterable[float], end: Iterable[float], duration: float = Move.DURATION, *,
                  gap: float = 0.0, drive: DriveParams | tuple[DriveParams, ...] | None = None, ideal: bool = False,
                  settle: float = _SETTLE_TIME, controller: ct.TransferFunction | None = None,
                  plants: Sequence[ct.LTI | Motor] | None = None, mass: float | None = None,
                  load: bool = True, stall_torque: float | None = None, time_law: str = "quintic",
                  arrival: str | tuple[str, str] = "lifting") -> MoveResult:
    """Simulate a straight move of the effector (fifth-order time law by default) through the two motor drives.

    Parameters
    ----------
    robot : Robot
        The robot's geometry.
    start, end : (float, float)
        Effector centre at the start and the end (m), with the effector's
        corners between and below the pulleys.
    duration : float
        Move time (s), > 0.
    gap : float
        Time gap (s) by which the right motor follows its reference late
        (negative: the left motor), ``|gap| <= duration``.
    drive : DriveParams or (DriveParams, DriveParams), optional
        The drive of both motors, or of the left and the right one (same
        ``dt``, the sample time); default ``DriveParams()`` (PWM saturation,
        4480-count encoder).
    ideal : bool
        If True the motors follow their references exactly (no loop, no
        quantisation, no load): only the kinematic chain and the gap remain.
    settle : float
        Time simulated after the move (plus the gap) ends (s), ≥ 0.
    controller : control.TransferFunction, optional
        Discrete controller at ``drive.dt``; default Table 4's PD
        (:func:`cdpr.paper_controllers`).
    plants : (plant, plant), optional
        Left and right motor plants, position in ``drive.units_per_rev``-ths
        of a revolution (degrees by default) per PWM %; default eq. 12 for
        both (``cdpr.paper_motor().position_tf``).
    mass : float, optional
        Effector plus payload (kg), ≥ 0; defaults to Table 1's payload.
    load : bool
        If True (default) the cables' tensions load the drums (see the
        module's docstring); False: load-free motors, as identified.
    stall_torque : float, optional
        τ_stall of the PWM-to-torque relation (N·m); Table 3's by default.
    time_law : {"quintic", "constant"}
        How the effector moves along the straight line (:data:`cdpr.model.TIME_LAWS`,
        :func:`cdpr.model.straight_path`): ``"quintic"`` (default, the paper's fifth-order law, at rest at both
        ends) or ``"constant"`` (constant speed, the speed jumping at both ends).
    arrival : str or (str, str)
        The drums' start history with the load (see the module's docstring): "lifting"
        (default: both at the gear's driving edge), "lowering", "continuing", "reversing", or a (left, right)
        pair of "lifting"/"lowering". It matters only through a lossy gear.

    Returns
    -------
    MoveResult

    Raises
    ------
    ValueError
        For a bad duration, settle time, gap or mass, an end point
        outside the frame, or a load the drives cannot hold.
    """
    duration, settle = positive("duration", duration, "s"), non_negative("settle", settle, "s")
    gap = real("gap", gap, lo=-duration, hi=duration, unit="s, within ±duration")
    mass = Robot.payload_mass(mass)
    if stall_torque is not None:
        positive("stall_torque", stall_torque, "N·m")
    start, end = _point("start", start, robot), _point("end", end, robot)
    one_of("time_law", time_law, TIME_LAWS)
    if isinstance(arrival, str):
        one_of("arrival", arrival, _MOVE_ARRIVALS)
    drive = DriveParams() if drive is None else drive
    drives = (drive, drive) if isinstance(drive, DriveParams) else tuple(drive)
    if len(drives) != 2 or drives[0].dt != drives[1].dt:
        raise ValueError(f"drive must be one DriveParams or a pair with the same dt, got {drive!r}")
    dt = drives[0].dt
    n = int(math.ceil((duration + abs(gap) + settle) / dt - 1e-9)) + 1
    t = dt * np.arange(n)
    desired, acc, q_ref = _angles(robot, start, end, duration, t, time_law)
    if gap:
        late = _angles(robot, start, end, duration, t - abs(gap), time_law)[2]
        q_ref = np.stack([late[0], q_ref[1]] if gap < 0 else [q_ref[0], late[1]])
    tau = np.zeros((2, n))
    if ideal:
        q_motor = q_meas = q_ref
    else:
        controller = paper_controllers(dt)["PD"] if controller is None else controller
        plants = (paper_motor().position_tf,) * 2 if plants is None else plants
        loops = [(controller, plant, d) for plant, d in zip(plants, drives, strict=True)]
        per_rad = [d.units_per_rev / math.tau for d in drives]  # plant units per rad
        refs = [q * u for q, u in zip(q_ref, per_rad, strict=True)]
        if load:
            runs, tau = _loaded_drives(robot, start, t, refs, loops, per_rad, mass, acc, GRAVITY, stall_torque, arrival)
        else:
            runs = [simulate_drive(c, p, t, r, d) for (c, p, d), r in zip(loops, refs, strict=True)]
        q_motor, q_meas = _drum_angles(runs, per_rad), _drum_angles(runs, per_rad, measured=True)
    simulated = _pose(robot, start, q_meas)
    return MoveResult(t, desired, simulated, q_ref, q_motor, q_meas, start, end,
                      float(duration), float(settle), float(gap), None if ideal else drive, tau,
                      float(mass) if load and not ideal else 0.0)


def simulate_paper_moves(robot: Robot | None = None, **kwargs: Any) -> dict[str, MoveResult]:
    """:func:`simulate_move` for each of :func:`cdpr.paper_moves`.

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    **kwargs
        Passed to :func:`simulate_move`.

    Returns
    -------
    dict
        Move name → :class:`MoveResult`.
    """
    robot = robot or table1_robot()
    return {name: simulate_move(robot, m.start, m.end, **kwargs) for name, m in paper_moves(robot).items()}


def _stretch_from_start(robot: Robot, path: NDArray[np.float64], mass: float) -> NDArray[np.float64]:
    """The cables' stretch displacement along ``path`` (m, shape (2, n)), relative to its first point: the
    encoders are zeroed with the effector at rest there, so only the change of the sag shows."""
    s = stretch_map(robot, mass, x=path[0], y=path[1])
    return np.stack([s.dx - s.dx[0], s.dy - s.dy[0]])


def stretch_share(robot: Robot, result: MoveResult, mass: float | None = None) -> MoveResult:
    """``result`` with the deviation the cables' stretch adds along its move (encoders zeroed at its start).

    Parameters
    ----------
    robot : Robot
        The robot ``result`` was simulated on, with its cables' line (``cable_modulus``, ``cable_diameter``; by
        default the assumed nylon line).
    result : MoveResult
        A simulated move (:func:`cdpr.simulate_move`).
    mass : float, optional
        Effector plus payload (kg); defaults to Table 1's payload.

    Returns
    -------
    MoveResult
        ``result`` with :attr:`~MoveResult.stretched`, :attr:`~MoveResult.stretched_deviation`,
        :attr:`~MoveResult.stretch_alone` and :attr:`~MoveResult.stretch_displacement` set.
    """
    mass = Robot.payload_mass(mass)

    def dev(p: NDArray[np.float64]) -> NDArray[np.float64]:
        return path_distance(p[0], p[1], result.start, result.end)

    sag = _stretch_from_start(robot, result.desired, mass)
    stretched = result.simulated + _stretch_from_start(robot, result.simulated, mass)
    return replace(result, stretched=stretched, stretched_deviation=dev(stretched),
                   stretch_alone=float(dev(result.desired + sag).max()),
                   stretch_displacement=float(np.hypot(*sag).max()))
