"""A sampled DC-motor drive in closed loop with a discrete controller (paper §3.3.3).

The drive is more than the linear plant of eq. 12: the controller runs every
``dt`` seconds on a quantised encoder reading, its output is saturated,
passes a dead band and is held constant over the sample (zero-order hold).
Between samples the plant is linear, so it is stepped *exactly* with its ZOH
discretisation; the only approximations are the ones the hardware makes.

Units
-----
The drive works in the plant's own units (:mod:`cdpr.identification.motor_model`): position
in ``units_per_rev``-ths of a revolution (360: degrees, our reading of eq. 12),
input in the plant's input unit (PWM percent).

Load
----
A load torque enters as the input :func:`cdpr.identification.load_input` gives it (Table 3's
PWM-to-torque relation, derived in :mod:`cdpr.identification.motor_model`), and
reaches the motor through the drive's :class:`cdpr.control.Transmission`: undiminished
while the motor turns the gear against it, times the back-driving factor
``λ = η_d η_b`` while the load turns the gear, held by the gear between those
two edges (:meth:`cdpr.control.Transmission.net_input`). The default transmission is
lossless both ways (``λ = 1``): the plant is driven by ``u - load``, which
assumes that the gear passes the load back to the motor as well as it passes
the motor's torque forward — with Table 3's stall torque net of the gear's
losses, the most back-drivable gear possible. A dead band, if any, acts on
that net input.

Start history
-------------
A drive that starts at rest against a load (``initial_load``) holds it with any
input inside the gear's band, so its start state depends on how it got there:
on the drum's last motion before the run (``arrival``, "lifting" or "lowering").
A drum that arrived *lifting* (turning against the load) stopped with its input
at the driving edge ``d``; one that arrived *lowering* (turning with the load) at
the back-driving edge ``λ d``. The two differ by ``(1 - λ) d``, of input and so of
a PD's error; through the lossless gear they coincide.
"""

from __future__ import annotations

import math
import operator
from collections.abc import Callable, Generator, Sequence
from dataclasses import dataclass, field
from typing import Any

import control as ct
import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import integer, non_negative, one_of, positive, real, real_array
from ..identification.motor_model import Motor
from ..units import PAPER_DT, PAPER_ENCODER_PPR
from .transmission import Transmission, _net_input

__all__ = [
    "DriveParams",
    "DriveResult",
    "simulate_drive",
]

#: The start histories of a drive held at rest against a load (:func:`simulate_drive`'s ``arrival``): the drum's
#: last motion before the run was against the load ("lifting": the input at the gear's driving edge ``d``) or with
#: it ("lowering": at the back-driving edge ``λ d``).
_ARRIVALS = ("lifting", "lowering")

@dataclass(frozen=True)
class DriveParams:
    """What the drive adds to the linear plant.

    Attributes
    ----------
    dt : float
        Sample time of the controller and the hold, s (> 0). Paper: 0.01.
    u_limit : float or None
        Saturation of the controller output, ± plant input units (PWM %);
        None: no saturation. Default: 100 (the PWM's full scale).
    encoder_ppr : int or None
        Encoder pulses per output revolution (4480, eq. 10); the measured
        position is ``floor(y / q) q`` with ``q = units_per_rev / ppr``, the
        count of a quadrature counter (0.080° at 4480). None: exact measurement.
    units_per_rev : float
        Plant output units per output-shaft revolution: 360 for degrees; 60 would be the literal rpm·s reading.
    dead_band : float
        Net inputs (the held input less the load the transmission passes on, see :func:`simulate_drive`)
        with ``|u| <= dead_band`` do not move the motor, larger ones are
        reduced by it (static model of stiction and Coulomb friction at the
        shaft: ``dead_band`` % ↔ a friction torque ``dead_band · τ_stall / 100``),
        plant input units, ≥ 0.
    anti_windup : bool
        If True, the controller's difference equation is fed back its
        *saturated* past outputs (the anti-windup of Åström & Wittenmark
        with a dead-beat observer), so an integrator cannot wind up.
    transmission : Transmission
        How the load reaches the motor (:class:`cdpr.control.Transmission`); default lossless both ways, the
        plant driven by ``u - load``.
    """

    dt: float = PAPER_DT
    u_limit: float | None = 100.0
    encoder_ppr: int | None = PAPER_ENCODER_PPR
    units_per_rev: float = 360.0
    dead_band: float = 0.0
    anti_windup: bool = False
    transmission: Transmission = Transmission()

    def __post_init__(self) -> None:
        checked = {"dt": positive("dt", self.dt, "s"), "units_per_rev": positive("units_per_rev", self.units_per_rev),
                   "dead_band": non_negative("dead_band", self.dead_band, "PWM %")}
        if self.u_limit is not None:
            checked["u_limit"] = positive("u_limit", self.u_limit, "PWM %")
        if self.encoder_ppr is not None:
            checked["encoder_ppr"] = integer("encoder_ppr", self.encoder_ppr, lo=1)
        for name, value in checked.items():
            object.__setattr__(self, name, value)
        if not isinstance(self.transmission, Transmission):
            raise TypeError(f"transmission must be a cdpr.control.Transmission, got {type(self.transmission).__name__}")

    @classmethod
    def linear(cls, dt: float = PAPER_DT) -> DriveParams:
        """A drive that adds nothing but the sample-and-hold: no saturation, quantisation or dead band.

        Parameters
        ----------
        dt : float
            Sample time (s), > 0; the paper's 0.01 s by default.
        """
        return cls(dt=dt, u_limit=None, encoder_ppr=None, dead_band=0.0)

    @property
    def quantum(self) -> float:
        """One encoder count in plant output units (0 without an encoder)."""
        return 0.0 if self.encoder_ppr is None else self.units_per_rev / self.encoder_ppr


@dataclass(frozen=True)
class DriveResult:
    """Samples of a closed-loop drive simulation, all at the controller's instants.

    Attributes
    ----------
    t : ndarray
        Times, s.
    reference : ndarray
        Reference position, plant output units.
    y : ndarray
        True position, plant output units.
    y_measured : ndarray
        Position the controller saw (quantised), plant output units.
    velocity : ndarray
        Rate of the position, plant output units per s (°/s).
    u_command : ndarray
        Controller output before saturation, input units.
    u : ndarray
        Held, saturated input sent to the drive, input units.
    drive : DriveParams
        The drive that was simulated.
    load : ndarray
        Load at each sample, input units (:func:`load_input` of the torque
        opposing positive motion); zeros without a load.
    """

    t: np.ndarray
    reference: np.ndarray
    y: np.ndarray
    y_measured: np.ndarray
    velocity: np.ndarray
    u_command: np.ndarray
    u: np.ndarray
    drive: DriveParams = field(repr=False)
    load: np.ndarray | None = field(default=None, repr=False)

    @property
    def error(self) -> np.ndarray:
        """``reference - y``, plant output units."""
        return self.reference - self.y


#: The records of a run of the recursion (:func:`_recursion`): plant states, commanded and applied inputs, loads
#: and net inputs.
_Records = tuple[Sequence[Sequence[float]], list[float], list[float], list[float], list[float]]
#: The drive as a generator (:func:`_drive_steps`): yields the true position, receives the sample's load, returns
#: the run.
_Loop = Generator[float, float, DriveResult]
#: A load input per sample (PWM %), or a function of the time (s) and the true position (plant units).
_Load = NDArray[np.float64] | Callable[[float, float], float] | None
#: :func:`_gear`: the backdrive factor λ, the velocity weights and the rest direction.
_Gear = tuple[float, tuple[float, ...], tuple[float, ...]]


def _times(t: ArrayLike, reference: ArrayLike, dt: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``t`` (s) and ``reference`` as float arrays, checked to be one uniformly sampled signal at ``dt``."""
    t, r = real_array("t", t, unit="s"), real_array("reference", reference)
    if t.ndim != 1 or t.size < 2:
        raise ValueError(f"t must be a 1-D array of at least 2 times, got shape {t.shape}")
    if r.shape != t.shape:
        raise ValueError(f"reference must have the shape of t {t.shape}, got {r.shape}")
    if not np.allclose(np.diff(t), dt, rtol=1e-9, atol=1e-12 * dt):
        raise ValueError(f"t must be uniformly spaced at the drive's dt = {dt} s")
    return t, r


def _controller_coefficients(controller: ct.TransferFunction, dt: float) -> tuple[list[float], list[float]]:
    if not isinstance(controller, ct.TransferFunction) or controller.ninputs != 1 or controller.noutputs != 1:
        raise ValueError("controller must be a SISO discrete control.TransferFunction")
    if not ct.isdtime(controller, strict=True) or not math.isclose(float(controller.dt), dt, rel_tol=1e-9):
        raise ValueError(f"controller must be discrete with dt = {dt} s, got dt = {controller.dt!r}")
    num = np.atleast_1d(np.asarray(controller.num[0][0], dtype=float))
    den = np.atleast_1d(np.asarray(controller.den[0][0], dtype=float))
    num = np.trim_zeros(num, "f") if np.any(num) else np.zeros(1)
    den = np.trim_zeros(den, "f")
    if num.size > den.size:
        raise ValueError("controller must be causal (numerator degree <= denominator degree)")
    b = np.concatenate([np.zeros(den.size - num.size), num]) / den[0]
    return b.tolist(), (den[1:] / den[0]).tolist()


def _plant_matrices(plant: ct.LTI | Motor,
                    dt: float) -> tuple[ct.StateSpace, NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    if isinstance(plant, Motor):
        plant = plant.position_tf  # a Motor or a fitted model (FitResult): its eq. 12
    if not isinstance(plant, ct.LTI) or plant.ninputs != 1 or plant.noutputs != 1 or not ct.isctime(plant):
        raise ValueError("plant must be a Motor (or a fitted FitResult) or a continuous SISO "
                         "control.TransferFunction/StateSpace")
    sys = ct.ss(plant)
    if np.any(sys.D != 0):
        raise ValueError("plant must be strictly proper (no direct feed-through)")
    sysd = ct.c2d(sys, dt, method="zoh")
    return sys, np.asarray(sysd.A), np.asarray(sysd.B)[:, 0], np.asarray(sysd.C)[0]


def simulate_drive(controller: ct.TransferFunction, plant: ct.LTI | Motor, t: ArrayLike, reference: ArrayLike,
                   drive: DriveParams | None = None,
                   load: ArrayLike | Callable[[float, float], float] | None = None,
                   initial_load: float | None = None, arrival: str = "lifting") -> DriveResult:
    """Simulate a discrete ``controller`` driving a continuous ``plant`` through ``drive``.

    At every sample ``k``: read the (quantised) position, compute the error
    ``r_k - y_k``, run the controller's difference equation, saturate,
    subtract the load the transmission passes on (all of it with the default
    lossless gear), apply the dead band to the net input, hold it over
    ``[t_k, t_k + dt)`` and step the plant exactly (ZOH). The plant starts
    at rest at position 0, or holding ``reference[0]`` under ``initial_load``.

    Parameters
    ----------
    controller : control.TransferFunction
        Discrete SISO controller, error → input, with ``dt == drive.dt``.
    plant : Motor or control.TransferFunction or control.StateSpace
        Continuous, strictly proper SISO plant, input → position; a
        :class:`cdpr.identification.Motor` (e.g. a fitted :class:`cdpr.identification.FitResult`, of either
        order) stands for its ``position_tf``, eq. 12's form (a dead time left out).
    t : array_like
        Sample times, s, uniformly spaced at ``drive.dt``.
    reference : array_like
        Reference position at ``t``, plant output units.
    drive : DriveParams, optional
        Defaults to ``DriveParams()`` (100 % saturation, 4480 ppr, no dead band).
    load : array_like or callable, optional
        Load torque opposing positive motion, in plant input units
        (``100 τ_L / τ_stall`` PWM %, :func:`load_input`): one value per
        sample, held like the input, or a function ``load(t_k, y_k)`` of the
        time and the true position (plant output units) at each sample. The
        plant is driven by ``drive.transmission.net_input(u, load)`` (``u - load``
        for the default lossless gear). None: no load (the results are
        exactly those of a zero load).
    initial_load : float, optional
        Start in the loop's steady state holding ``reference[0]`` against
        this constant load (input units): at rest, the input equal to the
        load and the error ``load / C(1)`` (zero for a controller with an
        integrator), so the plant starts at ``reference[0] - load / C(1)``;
        with ``arrival="lowering"`` the input and the error are ``λ`` times those.
        Needs a plant with an integrator (a type-1 plant such as eq. 12).
        None: at rest at position 0, controller at zero.
    arrival : {"lifting", "lowering"}
        The start history under ``initial_load`` ("lifting" or "lowering", the module's *Start history*): the drum's
        last motion before the run, against the load (the gear's driving edge, the default) or with it (its
        back-driving edge). The same for the lossless gear.

    Returns
    -------
    DriveResult
    """
    drive = DriveParams() if drive is None else drive
    one_of("arrival", arrival, _ARRIVALS)
    t, r = _times(t, reference, drive.dt)
    if load is not None and not callable(load):
        load = real_array("load", load, unit="PWM %")
        if load.shape != t.shape:
            raise ValueError(f"load must be None, a callable or finite values of the shape of t {t.shape}, "
                             f"got shape {load.shape}")
    return _run(_drive_steps(controller, plant, drive, t, r, initial_load, arrival), t, load)


def _drive_steps(controller: ct.TransferFunction, plant: ct.LTI | Motor, drive: DriveParams,
                 t: NDArray[np.floating[Any]], r: NDArray[np.floating[Any]], initial_load: float | None = None,
                 arrival: str = "lifting") -> _Loop:
    """The drive as a generator: yields the true position at each sample, receives that sample's load.

    :func:`simulate_drive` runs one; a simulation that couples several drives sample by sample
    (:func:`cdpr.simulate_move` with the payload) steps one per drive together. The controller and the plant are
    discretised for ``drive`` once, at the first ``next``. Yields ``len(r) + 1`` positions (the last after the final
    step) and returns the :class:`DriveResult`.

    Parameters
    ----------
    controller : control.TransferFunction
        Discrete controller (its dt is the drive's).
    plant : control.TransferFunction or Motor
        Continuous plant (PWM % → degrees for eq. 12).
    drive : DriveParams
        What the drive adds to the linear plant.
    t, r : numpy.ndarray
        Checked sample times (s), uniform at the drive's dt, and the reference at each (plant units).
    initial_load : float, optional
        Load held before the first sample (see ``_hold``); None: at rest at 0.
    arrival : {"lifting", "lowering"}
        The start history under ``initial_load`` (``_hold``).

    Returns
    -------
    generator
    """
    b, a = _controller_coefficients(controller, drive.dt)
    sys, ad, bd, cd = _plant_matrices(plant, drive.dt)
    start = None if initial_load is None else _hold(sys, b, a, drive, float(r[0]), initial_load, arrival)
    gear = None if drive.transmission.backdrive_factor == 1.0 else _gear(sys, drive.transmission.backdrive_factor)
    coefficients = (b, a, ad.tolist(), bd.tolist(), cd.tolist())
    x_hist, u_cmd, u_out, d_out, net_out = yield from _recursion(r.tolist(), coefficients, drive, start, gear)
    x, u_plant = np.asarray(x_hist), np.asarray(net_out)
    y = x @ cd
    q = drive.quantum
    y_meas = np.floor(y / q) * q if q else y.copy()
    c = np.asarray(sys.C)[0]
    vel = x @ (c @ np.asarray(sys.A)) + (c @ np.asarray(sys.B)[:, 0]) * u_plant
    return DriveResult(t, r, y, y_meas, vel, np.asarray(u_cmd), np.asarray(u_out), drive, np.asarray(d_out))


def _hold(sys: ct.StateSpace, b: Sequence[float], a: Sequence[float], drive: DriveParams, reference: float,
          load: float, arrival: str = "lifting") -> tuple[list, float, float]:
    """Steady state holding ``reference`` against ``load``: plant state, error and input.

    Parameters
    ----------
    sys : control.StateSpace
        The continuous plant.
    b, a : sequence of float
        The controller's difference equation: numerator and denominator coefficients after the leading 1.
    drive : DriveParams
        The drive (its saturation and transmission).
    reference : float
        Position held (plant units).
    load : float
        Load input held (PWM %).
    arrival : {"lifting", "lowering"}
        The drum's last motion (``_ARRIVALS``): the input held is ``load`` (the gear's driving edge)
        or ``λ load`` (its back-driving edge).

    Returns
    -------
    tuple
        The plant state (list), the error and the controller output.
    """
    lim = math.inf if drive.u_limit is None else drive.u_limit
    load = real("initial_load", load, lo=-lim, hi=lim, unit="PWM %, within the saturation")
    if one_of("arrival", arrival, _ARRIVALS) == "lowering":
        load *= drive.transmission.backdrive_factor
    den = 1.0 + sum(a)
    e0 = 0.0 if abs(den) < 1e-12 else load * den / sum(b)
    a_c, c_c = np.asarray(sys.A), np.asarray(sys.C)[0]
    _, sv, vt = np.linalg.svd(a_c)
    v = vt[-1]
    if sv[-1] > 1e-9 * max(sv[0], 1.0) or abs(c_c @ v) < 1e-12:
        raise ValueError("initial_load needs a plant with an integrator (it must rest with zero input)")
    return (v * (reference - e0) / (c_c @ v)).tolist(), e0, load


def _gear(sys: ct.StateSpace, backdrive_factor: float) -> _Gear:
    """What the loop needs to follow the gear's regime: ``(λ, velocity weights, rest direction)``.

    The velocity is ``C A x`` (a plant of relative degree 2 or more, such as eq. 12); the state at rest at
    position ``y`` is ``y`` times the rest direction ``v``: ``C v = 1`` and ``C A^k v = 0`` (k = 1 … n-1), the
    first column of the inverse observability matrix, which is the plant's integrator mode (``A v = 0``).
    """
    a_c, b_c, c_c = (np.asarray(m) for m in (sys.A, sys.B[:, 0], sys.C[0]))
    if abs(c_c @ b_c) > 1e-12 * max(1.0, float(np.abs(c_c).max() * np.abs(b_c).max())):
        raise ValueError("a transmission other than the lossless one needs a plant whose velocity is a state "
                         "(relative degree 2 or more), such as eq. 12")
    rows = [c_c]
    while len(rows) < a_c.shape[0]:
        rows.append(rows[-1] @ a_c)
    rest = np.linalg.inv(np.stack(rows))[:, 0]
    if np.abs(a_c @ rest).max() > 1e-9 * max(1.0, float(np.abs(a_c).max() * np.abs(rest).max())):
        raise ValueError("a lossy transmission needs a plant with an integrator (it must rest with zero input)")
    return backdrive_factor, tuple(rows[1].tolist()), tuple(rest.tolist())


def _run(gen: _Loop, t: NDArray[np.floating[Any]], load: _Load = None) -> DriveResult:
    """Run the drive generator ``gen`` on ``load``: None, an array of the shape of t, or ``f(t_k, y_k)``."""
    y = next(gen)
    try:
        if callable(load):
            for tk in t.tolist():
                y = gen.send(float(load(tk, y)))
        else:
            for dk in ([0.0] * t.size if load is None else load.tolist()):
                y = gen.send(dk)
        next(gen)
    except StopIteration as stop:
        return stop.value
    raise AssertionError("the drive loop ran past its samples")  # pragma: no cover


def _form(c: Sequence[float]) -> Callable[[Sequence[float]], float]:
    """The linear form ``x -> c · x`` on plain floats, written out for one and two states (the drive's hot path)."""
    if len(c) == 1:
        c1, = c
        return lambda x: c1 * x[0]
    if len(c) == 2:
        c1, c2 = c
        return lambda x: c1 * x[0] + c2 * x[1]
    return lambda x: sum(map(operator.mul, c, x))


def _difference_equation(b: Sequence[float], a: Sequence[float]) -> Callable[[float, tuple[float, ...]], float]:
    """The controller's output ``b0 e_k + b1 e_{k-1} + … - a1 u_{k-1} - …`` from the error and its past ``z``
    (:func:`_shift`'s), written out for orders <= 2 (the drive's hot path)."""
    if len(a) == 0:
        g0, = b
        return lambda e, z: g0 * e
    if len(a) == 1:
        g0, g1 = b
        f1, = a
        return lambda e, z: g0 * e + g1 * z[0] - f1 * z[1]
    if len(a) == 2:
        g0, g1, g2 = b
        f1, f2 = a
        return lambda e, z: g0 * e + g1 * z[0] + g2 * z[1] - f1 * z[2] - f2 * z[3]
    weights = [*b[1:], *(-ai for ai in a)]
    return lambda e, z: b[0] * e + sum(map(operator.mul, weights, z))


def _shift(m: int) -> Callable[[tuple[float, ...], float, float], tuple[float, ...]]:
    """The controller's past ``(e_{k-1..k-m}, u_{k-1..k-m})`` shifted by one sample, written out for m <= 2."""
    if m == 0:
        return lambda z, e, u: z
    if m == 1:
        return lambda z, e, u: (e, u)
    if m == 2:
        return lambda z, e, u: (e, z[0], u, z[2])
    return lambda z, e, u: (e, *z[:m - 1], u, *z[m:-1])


def _zoh_step(ad: Sequence[Sequence[float]], bd: Sequence[float]) -> Callable[[Sequence[float], float],
                                                                              tuple[float, ...]]:
    """The plant's sample step ``(x, u) -> A_d x + B_d u`` on plain floats, written out for one and two states."""
    if len(bd) == 1:
        (a11,), = ad
        b1, = bd
        return lambda x, u: (a11 * x[0] + b1 * u,)
    if len(bd) == 2:
        (a11, a12), (a21, a22) = ad
        b1, b2 = bd
        return lambda x, u: (a11 * x[0] + a12 * x[1] + b1 * u, a21 * x[0] + a22 * x[1] + b2 * u)
    rows = [(_form(row), bi) for row, bi in zip(ad, bd, strict=True)]
    return lambda x, u: tuple(row(x) + bi * u for row, bi in rows)


def _recursion(r: Sequence[float], coefficients: tuple[list, list, list, list, list], drive: DriveParams,
               start: tuple[list[float], float, float] | None = None,
               gear: _Gear | None = None) -> Generator[float, float, _Records]:
    """The sample-by-sample recursion on plain floats, any plant and controller order (see :func:`_drive_steps`).

    ``coefficients``: the controller's ``b``, ``a`` (after the leading 1) and the plant's ZOH ``A_d``, ``B_d``, ``C_d``
    as nested lists. ``start``: None (rest at 0) or ``(plant state, error, input)`` held before the first sample.
    ``gear``: None (lossless gear, the plant driven by ``u - load``) or :func:`_gear`'s ``(λ, velocity weights, rest
    direction)``. Then the load the motor feels follows the gear's regime at the start of each sample: the whole load
    while the drum turns against it, ``λ`` times it while the drum turns with it, and at rest the band of
    :meth:`cdpr.control.Transmission.net_input` (the gear holds inside it). A step that would reverse the drum's motion
    stops it at rest instead (the gear's friction cannot push it back).
    """
    b, a, ad, bd, cd = coefficients
    output, advance = _form(cd), _zoh_step(ad, bd)
    lam, velocity, rest = (1.0, output, ()) if gear is None else (gear[0], _form(gear[1]), gear[2])
    m = len(a)
    controller, shift = _difference_equation(b, a), _shift(m)
    lim = math.inf if drive.u_limit is None else drive.u_limit
    q, db, aw = drive.quantum, drive.dead_band, drive.anti_windup
    x0, e0, u0 = ([0.0] * len(bd), 0.0, 0.0) if start is None else start
    x: tuple[float, ...] = tuple(x0)
    w = velocity(x)  # the velocity at the sample's start (gear only)
    z = (e0,) * m + (u0,) * m  # the controller's past: e_{k-1}, ..., e_{k-m}, then the outputs fed back
    x_hist, u_cmd, u_out, d_out, net_out = [], [], [], [], []
    for rk in r:
        x_hist.append(x)
        yt = output(x)
        dk = yield yt
        e = rk - (math.floor(yt / q) * q if q else yt)
        v = controller(e, z)
        us = v if -lim <= v <= lim else math.copysign(lim, v)
        if gear is None:
            ue = us - dk
        else:
            moving = abs(w) > 1e-9
            ue = us - (dk if w * dk > 0 else lam * dk) if moving else _net_input(us, dk, lam)
        if db:
            ue = 0.0 if abs(ue) <= db else ue - math.copysign(db, ue)
        z = shift(z, e, us if aw else v)
        u_cmd.append(v)
        u_out.append(us)
        d_out.append(dk)
        net_out.append(ue)
        x = advance(x, ue)
        if gear is not None:
            w_next = velocity(x)
            if w_next * (w if moving else ue) < 0:
                x = tuple(ri * output(x) for ri in rest)
                w_next = velocity(x)
            w = w_next
    yield output(x)
    return x_hist, u_cmd, u_out, d_out, net_out
