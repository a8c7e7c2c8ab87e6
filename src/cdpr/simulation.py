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
(:func:`cdpr.drum_load_torques`, the statics of eq. 4–6 plus ``m a``) loads
its motor, entering each drive through Table 3's PWM-to-torque relation
(:func:`cdpr.load_input`; see :mod:`cdpr.drive`). The move starts from
rest with the drives holding the start against its load — a PD with the
steady error ``load / P`` of drum angle, a controller with an integrator
with none — and the encoders, hence eq. 2's cable lengths, are zeroed
there with the effector at ``start``: only the *change* of the load along
the move shows, as in the paper's encoder-based paths. The load at each sample
is taken at the effector's *true* pose then (the forward kinematics of the
true drum angles, not of the encoder counts), with the desired path's
acceleration for the ``m a`` term (3 % of the weight on a 2 s move), and
held over the sample like the input. The two drives are coupled through
that pose, which is known at the start of each sample (the load is
causal), so :func:`simulate_move` steps them together (the loads by
:func:`cdpr.statics.load_torques_at_lengths`, the same tensions on plain
floats). ``load=False`` drops the load and gives
exactly the load-free drives.

Motor mismatch
--------------
The paper measured up to 0.2 s between the two motors' responses to the same
step (§3.3.4). We model a mismatch ``gap`` (s) as that time gap: the right
motor runs its reference ``gap`` seconds late (``gap < 0``: the left motor
does). With ``gap = 0`` and identical plants the two drives are the same
system.

Deviation
---------
The *deviation* of a sample is its distance from the desired path, the
straight segment from ``start`` to ``end`` (m), whatever the time. The
paper reports a largest deviation of 3 % on the 200 mm horizontal move but
does not define it; the definition here is ours: the largest deviation over
the move and the settling that follows, divided by the move's length. The
*tracking error* is the distance to the desired point at the same instant;
with a PD on a type-1 plant it is dominated by the loop's lag along the
path, which the paper's path plots do not show.

The paper's three moves
-----------------------
The paper gives their lengths (200 mm horizontal, 100 mm + 100 mm diagonal,
200 mm vertical) but neither their start points nor their durations. We
place each so that its midpoint is the centre of the robot's desired
workspace (Table 1's 0.9 m × 0.3 m of effector centres,
:meth:`cdpr.Robot.desired_workspace`), which lies on the axis of symmetry
x = W/2 (:func:`paper_moves`): the horizontal move at the workspace's mid
height from x = W/2 - 0.1 m to W/2 + 0.1 m, the diagonal one up and to the
right through the centre, the vertical one upwards through it. Each takes
:data:`MOVE_DURATION` = 2 s (peak speed 0.19 m/s, close to the paper's
20 cm/s design speed, §3.1) and is followed by :data:`SETTLE_TIME`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq

from .controllers import paper_controllers, paper_plant
from .drive import DriveParams, _Prepared, load_input
from .elasticity import NYLON_LINE, CableStiffness, stretch_along_path
from .kinematics import Robot, forward_kinematics, inverse_kinematics, table1_robot
from .paper import PAPER, Comparison, compare
from .statics import G, cable_tensions, load_torques_at_lengths
from .trajectory import quintic

__all__ = [
    "MOVE_DURATION",
    "SETTLE_TIME",
    "Move",
    "MoveResult",
    "MismatchSweep",
    "StretchShare",
    "workspace_centre",
    "paper_moves",
    "describe_move",
    "path_distance",
    "simulate_move",
    "simulate_paper_moves",
    "mismatch_sweep",
    "mismatch_for_deviation",
    "stretch_share",
    "paper_comparisons",
]

#: Duration of each of the paper's moves (s): our choice, the paper gives none.
MOVE_DURATION = 2.0
#: Time simulated after the move ends (s), for the motors to settle.
SETTLE_TIME = 3.0


@dataclass(frozen=True)
class Move:
    """A straight Cartesian move of the effector centre.

    Attributes
    ----------
    name : str
    start, end : tuple of float
        (x, y) in frame coordinates (m).
    """

    name: str
    start: tuple[float, float]
    end: tuple[float, float]

    @property
    def length(self) -> float:
        """Distance from start to end (m)."""
        return math.dist(self.start, self.end)


def workspace_centre(robot: Robot) -> tuple[float, float]:
    """Centre (x, y) (m) of ``robot``'s desired workspace of Table 1's size (0.9 m × 0.3 m), the moves' midpoint."""
    x_lo, x_hi, y_lo, y_hi = robot.desired_workspace(PAPER.value("sizing_input.workspace_length"),
                                                     PAPER.value("sizing_input.workspace_height"))
    return 0.5 * (x_lo + x_hi), 0.5 * (y_lo + y_hi)


def paper_moves(robot: Robot | None = None, mass: float | None = None,
                min_tension_factor: float | None = None) -> dict[str, Move]:
    """The paper's three test moves placed in ``robot``'s frame (see the module's docstring).

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    mass, min_tension_factor : float, optional
        Table 1's payload and minimum-tension factor by default: every point
        of each move is checked to keep at least ``f·m·g`` per side.

    Returns
    -------
    dict
        ``{"horizontal", "diagonal", "vertical"}`` → :class:`Move`.

    Raises
    ------
    ValueError
        If a move leaves the feasible workspace of ``robot``.
    """
    robot = robot or table1_robot()
    mass = PAPER.value("sizing_input.payload") if mass is None else mass
    f = PAPER.value("sizing_input.min_tension_factor") if min_tension_factor is None else min_tension_factor
    cx, cy = workspace_centre(robot)
    moves = {}
    for name in ("horizontal", "diagonal", "vertical"):
        geom = PAPER.value(f"trajectories.{name}")
        dx, dy = geom["dx"], geom["dy"]
        move = Move(name, (cx - 0.5 * dx, cy - 0.5 * dy), (cx + 0.5 * dx, cy + 0.5 * dy))
        s = np.linspace(0.0, 1.0, 51)
        x = move.start[0] + s * (move.end[0] - move.start[0])
        y = move.start[1] + s * (move.end[1] - move.start[1])
        t_min = np.minimum(*cable_tensions(robot, x, y, mass)).min()
        if not t_min >= f * mass * G:
            raise ValueError(f"the {name} move leaves the feasible workspace of {robot}: tension falls to "
                             f"{t_min:.4g} N < f·m·g = {f * mass * G:.4g} N")
        moves[name] = move
    return moves


def describe_move(move: Move) -> str:
    """A title for ``move``: its name and its x and y travel in mm, e.g. "Diagonal move of 100 mm + 100 mm"."""
    travel = [f"{round(1e3 * abs(e - s))} mm" for s, e in zip(move.start, move.end, strict=True)
              if round(1e3 * abs(e - s))]
    return f"{move.name.capitalize()} move of {' + '.join(travel) or '0 mm'}"


def path_distance(x, y, start, end):
    """Distance (m) of points (x, y) from the segment ``start``–``end`` (each an (x, y) pair, m)."""
    p = np.stack([np.asarray(x, dtype=float), np.asarray(y, dtype=float)], axis=-1)
    a = np.asarray(start, dtype=float)
    ab = np.asarray(end, dtype=float) - a
    s = np.clip(((p - a) @ ab) / (ab @ ab), 0.0, 1.0)
    return np.linalg.norm(p - (a + s[..., None] * ab), axis=-1)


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
        the mismatch (the left if it is negative).
    q_motor : ndarray, shape (2, n)
        True drum angles (rad).
    q_measured : ndarray, shape (2, n)
        Encoder readings (rad).
    start, end : tuple of float
        The move (m).
    duration : float
        Of the move (s).
    mismatch : float
        Time gap of the right motor behind the left (s).
    drive : DriveParams or pair or None
        The drive(s) simulated; None for ideal motors.
    load_torque : ndarray, shape (2, n)
        Load torque applied to the (left, right) drums (N·m,
        :func:`cdpr.drum_load_torques` at the effector's true pose, positive
        pulling cable off); zeros when the load is switched off.
    mass : float
        Effector plus payload (kg) the load was computed for (0 without load).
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
    mismatch: float
    drive: DriveParams | tuple[DriveParams, DriveParams] | None = field(default=None, repr=False)
    load_torque: np.ndarray | None = field(default=None, repr=False)
    mass: float = 0.0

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
        return 100.0 * self.max_deviation / self.length

    @property
    def max_tracking_error(self) -> float:
        """Largest :attr:`tracking_error` (m)."""
        return float(self.tracking_error.max())

    @property
    def final_error(self) -> float:
        """Distance from the end point at the last sample (m)."""
        return float(np.hypot(*(self.simulated[:, -1] - np.asarray(self.end))))


def _check_point(name, p, robot):
    x, y = (float(v) for v in p)
    w2, h2 = 0.5 * robot.effector_width, 0.5 * robot.effector_height
    if not (w2 < x < robot.frame_width - w2 and y < robot.frame_height - h2):
        raise ValueError(f"{name} must lie in ({w2}, {robot.frame_width - w2}) × (-inf, "
                         f"{robot.frame_height - h2}) m (corners between and below the pulleys), got {p!r}")
    return x, y


def _angles(robot, start, end, duration, t):
    """Desired path at ``t`` and the drum angles it needs (rad, eq. 2 from ``start``)."""
    x, _, _ = quintic(start[0], end[0], duration, t)
    y, _, _ = quintic(start[1], end[1], duration, t)
    l_left, l_right = inverse_kinematics(robot, x, y)
    l0 = inverse_kinematics(robot, *start)
    r = robot.pulley_radius
    return x, y, (l_left - l0[0]) / r, (l_right - l0[1]) / r


def _pose(robot, start, q):
    """Effector centre (m) from drum angles ``q`` (rad, shape (2, n)) measured from ``start``."""
    l0 = inverse_kinematics(robot, *start)
    r = robot.pulley_radius
    return np.stack(forward_kinematics(robot, l0[0] + r * q[0], l0[1] + r * q[1]))


def _drum_angles(runs, per_rad, measured=False):
    """Drum angles (rad, shape (2, n)) of two drive runs from their first sample (the encoders zeroed there)."""
    ys = [run.y_measured if measured else run.y for run in runs]
    return np.stack([(y - y[0]) / u for y, u in zip(ys, per_rad, strict=True)])


def _loaded_drives(robot, start, t, refs, preps, per_rad, mass, acc, g, stall_torque):
    """Both drives stepped together, each sample's drum loads taken at the true pose of that sample.

    Each drive starts holding its first reference against the load at ``start``;
    returns the two :class:`cdpr.DriveResult` and the load torques (N·m, shape (2, n)).
    """
    per_torque = float(load_input(1.0, stall_torque))  # PWM % per N·m
    l0 = inverse_kinematics(robot, *start)
    fx, fy = (mass * acc[0]).tolist(), (mass * (acc[1] + g)).tolist()
    holds = [-per_torque * tq for tq in load_torques_at_lengths(robot, l0[0], l0[1], fx[0], fy[0])]
    gens = [p.steps(ref.tolist(), h) for p, ref, h in zip(preps, refs, holds, strict=True)]
    gl, gr = gens
    y_left, y_right = next(gl), next(gr)
    y0_left, y0_right = y_left, y_right
    k_left, k_right = (robot.pulley_radius / u for u in per_rad)  # m of cable per plant unit
    for fxk, fyk in zip(fx, fy, strict=True):
        tl, tr = load_torques_at_lengths(robot, l0[0] + k_left * (y_left - y0_left),
                                         l0[1] + k_right * (y_right - y0_right), fxk, fyk)
        y_left, y_right = gl.send(-per_torque * tl), gr.send(-per_torque * tr)
    runs = []
    for p, gen, ref in zip(preps, gens, refs, strict=True):
        try:
            next(gen)
        except StopIteration as stop:
            runs.append(p.result(t, ref, *stop.value))
    return runs, -np.stack([run.load for run in runs]) / per_torque


def simulate_move(robot: Robot, start, end, duration: float = MOVE_DURATION, *, mismatch: float = 0.0,
                  drive: DriveParams | tuple[DriveParams, DriveParams] | None = None, ideal: bool = False,
                  settle: float = SETTLE_TIME, controller=None, plants=None, mass: float | None = None,
                  load: bool = True, stall_torque: float | None = None) -> MoveResult:
    """Simulate a straight fifth-order move of the effector through the two motor drives.

    Parameters
    ----------
    robot : Robot
    start, end : (float, float)
        Effector centre at the start and the end (m), with the effector's
        corners between and below the pulleys.
    duration : float
        Move time (s), > 0.
    mismatch : float
        Time gap (s) by which the right motor follows its reference late
        (negative: the left motor), ``|mismatch| <= duration``.
    drive : DriveParams or (DriveParams, DriveParams), optional
        The drive of both motors, or of the left and the right one (same
        ``dt``, the sample time); default ``DriveParams()`` (PWM saturation,
        4480-count encoder).
    ideal : bool
        If True the motors follow their references exactly (no loop, no
        quantisation, no load): only the kinematic chain and the mismatch remain.
    settle : float
        Time simulated after the move (plus the mismatch) ends (s), ≥ 0.
    controller : control.TransferFunction, optional
        Discrete controller at ``drive.dt``; default Table 4's PD
        (:func:`cdpr.paper_controllers`).
    plants : (plant, plant), optional
        Left and right motor plants, position in ``drive.units_per_rev``-ths
        of a revolution (degrees by default) per PWM %; default eq. 12 for
        both (:func:`cdpr.paper_plant`).
    mass : float, optional
        Effector plus payload (kg), ≥ 0; defaults to Table 1's payload.
    load : bool
        If True (default) the cables' tensions load the drums (see the
        module's docstring); False: load-free motors, as identified.
    stall_torque : float, optional
        τ_stall of the PWM-to-torque relation (N·m); Table 3's by default.

    Returns
    -------
    MoveResult

    Raises
    ------
    ValueError
        For a bad duration, settle time, mismatch or mass, an end point
        outside the frame, or a load the drives cannot hold.
    """
    if not (math.isfinite(duration) and duration > 0):
        raise ValueError(f"duration must be a finite number > 0 (s), got {duration!r}")
    if not (math.isfinite(settle) and settle >= 0):
        raise ValueError(f"settle must be a finite number >= 0 (s), got {settle!r}")
    if not (math.isfinite(mismatch) and abs(mismatch) <= duration):
        raise ValueError(f"mismatch must be a finite number in [-duration, duration] = "
                         f"[{-duration}, {duration}] s, got {mismatch!r}")
    mass = PAPER.value("sizing_input.payload") if mass is None else mass
    if not (math.isfinite(mass) and mass >= 0):
        raise ValueError(f"mass must be a finite number >= 0 (kg), got {mass!r}")
    start, end = _check_point("start", start, robot), _check_point("end", end, robot)
    drive = DriveParams() if drive is None else drive
    drives = (drive, drive) if isinstance(drive, DriveParams) else tuple(drive)
    if len(drives) != 2 or drives[0].dt != drives[1].dt:
        raise ValueError(f"drive must be one DriveParams or a pair with the same dt, got {drive!r}")
    dt = drives[0].dt
    n = int(math.ceil((duration + abs(mismatch) + settle) / dt - 1e-9)) + 1
    t = dt * np.arange(n)
    x, y, q_left, q_right = _angles(robot, start, end, duration, t)
    late_left, late_right = max(-mismatch, 0.0), max(mismatch, 0.0)
    q_ref = np.stack([_angles(robot, start, end, duration, t - late_left)[2],
                      _angles(robot, start, end, duration, t - late_right)[3]])
    tau = np.zeros((2, n))
    if ideal:
        q_motor = q_meas = q_ref
    else:
        controller = paper_controllers(dt)["PD"] if controller is None else controller
        plants = (paper_plant(), paper_plant()) if plants is None else plants
        preps = [_Prepared.of(controller, plant, d) for plant, d in zip(plants, drives, strict=True)]
        per_rad = [d.units_per_rev / (2 * math.pi) for d in drives]  # plant units per rad
        refs = [q * u for q, u in zip(q_ref, per_rad, strict=True)]
        if load:
            acc = (quintic(start[0], end[0], duration, t)[2], quintic(start[1], end[1], duration, t)[2])
            runs, tau = _loaded_drives(robot, start, t, refs, preps, per_rad, mass, acc, G, stall_torque)
        else:
            runs = [p.run(t, r) for p, r in zip(preps, refs, strict=True)]
        q_motor, q_meas = _drum_angles(runs, per_rad), _drum_angles(runs, per_rad, measured=True)
    simulated = _pose(robot, start, q_meas)
    return MoveResult(t, np.stack([x, y]), simulated, q_ref, q_motor, q_meas, start, end,
                      float(duration), float(mismatch), None if ideal else drive, tau,
                      float(mass) if load and not ideal else 0.0)


def simulate_paper_moves(robot: Robot | None = None, **kwargs) -> dict[str, MoveResult]:
    """:func:`simulate_move` for each of :func:`paper_moves`; ``kwargs`` go to :func:`simulate_move`."""
    robot = robot or table1_robot()
    return {name: simulate_move(robot, m.start, m.end, **kwargs) for name, m in paper_moves(robot).items()}


@dataclass(frozen=True)
class MismatchSweep:
    """Largest deviation of each move against the motor mismatch.

    Attributes
    ----------
    gaps : ndarray, shape (k,)
        Mismatches (s).
    names : tuple of str
        The moves.
    lengths : ndarray, shape (m,)
        Their lengths (m).
    max_deviation : ndarray, shape (m, k)
        Largest distance from the desired path (m).
    """

    gaps: np.ndarray
    names: tuple[str, ...]
    lengths: np.ndarray
    max_deviation: np.ndarray

    @property
    def max_deviation_percent(self) -> np.ndarray:
        """In % of each move's length, shape (m, k)."""
        return 100.0 * self.max_deviation / self.lengths[:, None]

    def of(self, name: str) -> np.ndarray:
        """Row of ``max_deviation`` (m) for move ``name``."""
        return self.max_deviation[self.names.index(name)]


def mismatch_sweep(robot: Robot | None = None, gaps=None, moves: dict[str, Move] | None = None,
                   **kwargs) -> MismatchSweep:
    """Simulate every move at every mismatch.

    Parameters
    ----------
    robot : Robot, optional
        Defaults to :func:`cdpr.table1_robot`.
    gaps : array_like, optional
        Mismatches (s); default 11 values from 0 to the paper's 0.2 s (§3.3.4).
    moves : dict, optional
        Defaults to :func:`paper_moves`.
    **kwargs
        Passed to :func:`simulate_move`.
    """
    robot = robot or table1_robot()
    gaps = np.linspace(0.0, PAPER.value("synchronisation.max_step_gap"), 11) if gaps is None else gaps
    gaps = np.atleast_1d(np.asarray(gaps, dtype=float))
    moves = paper_moves(robot) if moves is None else moves
    dev = np.array([[simulate_move(robot, m.start, m.end, mismatch=g, **kwargs).max_deviation for g in gaps]
                    for m in moves.values()])
    return MismatchSweep(gaps, tuple(moves), np.array([m.length for m in moves.values()]), dev)


def mismatch_for_deviation(percent: float, move: Move | None = None, robot: Robot | None = None,
                           **kwargs) -> float:
    """The motor time gap (s) at which ``move`` deviates by ``percent`` % of its length.

    Solved with :func:`scipy.optimize.brentq` between 0 and the move's
    duration; ``move`` defaults to the paper's horizontal move, ``kwargs``
    go to :func:`simulate_move`.

    Raises
    ------
    ValueError
        If ``percent`` is not reached by any gap in that range.
    """
    robot = robot or table1_robot()
    move = move or paper_moves(robot)["horizontal"]
    duration = kwargs.pop("duration", MOVE_DURATION)

    def excess(gap):
        res = simulate_move(robot, move.start, move.end, duration, mismatch=gap, **kwargs)
        return res.max_deviation_percent - percent

    lo, hi = excess(0.0), excess(duration)
    if not lo < 0 < hi:
        raise ValueError(f"percent must lie between {lo + percent:.4g} and {hi + percent:.4g} % for the "
                         f"{move.name} move (gaps 0 to {duration} s), got {percent!r}")
    return float(brentq(excess, 0.0, duration, xtol=1e-4))


@dataclass(frozen=True)
class StretchShare:
    """How much of a move's deviation the cables' stretch adds.

    Attributes
    ----------
    drive : float
        Largest deviation of the simulated path (rigid cables) (m).
    stretch : float
        Largest deviation of the desired path displaced by the stretch alone (m).
    combined : float
        Largest deviation of the simulated path displaced by the stretch (m).
    displacement : float
        Largest stretch displacement along the desired path, in any
        direction, along the path included (m).
    """

    drive: float
    stretch: float
    combined: float
    displacement: float

    @property
    def share(self) -> float:
        """``stretch / (stretch + drive)``: the stretch's part of the two error sources (0–1).

        0 when both are below 1 nm (round-off: nothing to share).
        """
        total = self.stretch + self.drive
        return 0.0 if total < 1e-9 else self.stretch / total


def stretch_share(robot: Robot, result: MoveResult, mass: float | None = None,
                  cable: CableStiffness = NYLON_LINE) -> StretchShare:
    """Deviation from the cables' stretch along ``result``'s move (encoders zeroed at its start).

    ``mass`` defaults to Table 1's payload (kg).
    """
    mass = PAPER.value("sizing_input.payload") if mass is None else mass

    def dev(p):
        return float(path_distance(p[0], p[1], result.start, result.end).max())

    sag = np.stack(stretch_along_path(robot, *result.desired, mass, cable))
    combined = np.stack(stretch_along_path(robot, *result.simulated, mass, cable)) + result.simulated
    return StretchShare(result.max_deviation, dev(result.desired + sag), dev(combined),
                        float(np.hypot(*sag).max()))


def paper_comparisons() -> list[Comparison]:
    """The horizontal move's largest deviation beside the paper's 3 %, under five assumptions.

    Load-free drives (the motors as identified, as in the paper's
    simulations): matched motors; motors 0.2 s apart (§3.3.4's step gap as a time gap);
    chapter 3.3.4's two different motors (:func:`cdpr.motor_pair`); matched
    motors on the stretchy nylon line of :data:`cdpr.NYLON_LINE`, whose label
    gives what the same line does to the diagonal move (several times the
    paper's largest deviation, which the paper's measurements rule out).
    Last, matched motors carrying the payload (:func:`cdpr.drum_load_torques`),
    with the diagonal move's deviation in the label.
    """
    from .synchronisation import motor_pair

    robot = table1_robot()
    move = paper_moves(robot)["horizontal"]
    gap = PAPER.value("synchronisation.max_step_gap")
    motors, drives = motor_pair()
    matched = simulate_move(robot, move.start, move.end, load=False)
    runs = {"matched load-free motors": matched,
            f"load-free motors {gap:g} s apart (§3.3.4's step gap)": simulate_move(robot, move.start, move.end,
                                                                                   mismatch=gap, load=False),
            "chapter 3.3.4's two different load-free motors": simulate_move(robot, move.start, move.end,
                                                                             plants=motors, drive=drives, load=False)}
    ours = {label: res.max_deviation_percent for label, res in runs.items()}
    key = "trajectories.max_deviation_percent"
    diagonal = paper_moves(robot)["diagonal"]
    on_diagonal = simulate_move(robot, diagonal.start, diagonal.end, load=False)
    diagonal_pct = 100 * stretch_share(robot, on_diagonal).combined / on_diagonal.length
    ratio = diagonal_pct / PAPER.value(key)
    ours[f"matched load-free motors, stretch of the assumed nylon line (which puts the diagonal move at "
         f"{diagonal_pct:.1f} %, {ratio:.1f} × the paper's largest: this line contradicts the paper)"] = (
        100 * stretch_share(robot, matched).combined / matched.length)
    loaded_diagonal = simulate_move(robot, diagonal.start, diagonal.end).max_deviation_percent
    ours[f"matched motors carrying the payload on their drums (Table 4's PD; the diagonal move: "
         f"{loaded_diagonal:.1f} %)"] = simulate_move(robot, move.start, move.end).max_deviation_percent
    what = f"Largest deviation, {1e3 * move.length:.0f} mm horizontal move, simulated"
    return [compare(key, value, f"{what}, {label}", chapter="4") for label, value in ours.items()]
