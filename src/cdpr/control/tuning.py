"""A tuner for the paper's controller structures: critically damped loops of a given settling time (§3.3.2).

The paper tunes Table 4 with MATLAB's PID tuner to critically damped loops
settling in 1.5 s (PID, PD) and 4 s (PI). :func:`tune_controller` does the
same job with scipy: it fits the sampled loop's step response to a critically
damped second-order one and rescales its speed until the 2 % settling time is
the requested one; where no such fit exists, a global search finds any loop that settles
in time, and without a target it finds the fastest there is (a critically damped PI on
eq. 12 cannot settle in 4 s: :func:`pi_settling_bound`). Units as in :mod:`cdpr.control.pid` (plant input PWM %,
position degrees, gains PWM % per degree).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Any

import control as ct
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import optimize, signal

from .._validate import one_of, positive, real
from ..units import PAPER_DT
from .pid import (
    LoopResult,
    PIDGains,
    _damping,
    _dt,
    _method,
    _pid_polys,
    critically_damped_settling_factor,
    loop_metrics,
    pid_tf,
    settling_time,
)

__all__ = ["OutOfReach", "tune_controller", "pi_settling_bound",
           "critically_damped_derivative"]


class OutOfReach(ValueError):
    """No loop of the structure and damping settles in the time asked: what :func:`tune_controller` and
    raises then, with the numbers a message in other words needs.

    Parameters
    ----------
    message : str
        The message (in the API's names).
    structure : str
        'PI', 'PD' or 'PID'.
    damping : float
        The damping ratio ζ asked for (1: critically damped).
    target : float
        The settling time asked for, s (inf: any, for :func:`tune_controller` without a target).
    closest : float
        The settling time of the closest admissible loop found, s (inf: none settles).
    fastest : float or None
        For a target faster than every admissible loop: the fastest one's settling time, s.
    pi_bound : float or None
        For a PI on ``K/(s (s + a))``: the no-overshoot bound of :func:`pi_settling_bound`, s.
    """

    def __init__(self, message: str, structure: str, damping: float, target: float, closest: float,
                 fastest: float | None = None, pi_bound: float | None = None) -> None:
        super().__init__(message)
        self.structure, self.damping, self.target, self.closest = structure, damping, target, closest
        self.fastest, self.pi_bound = fastest, pi_bound


_DAMPING_SLACK = 0.99  # below ζ = 1: every closed-loop pole at damping >= 0.99 ζ
_SPLIT = 1e-5  # ζ = 1: the least gap between two real z-plane poles (rounding in a loop's polynomial cannot pair them)
_PARAMS = {"PI": ("P", "I"), "PD": ("P", "D", "N"), "PID": ("P", "I", "D", "N")}


def _initial_gains(structure: str, plant: ct.TransferFunction, w: float) -> NDArray[np.float64]:
    """Gains that put the loop's crossover near ``w`` rad/s (starting point of the search)."""
    mag = float(np.abs(plant(1j * w)))
    p = 1.0 / mag
    g = {"P": p, "I": p * w / 20, "D": p / w, "N": 8 * w}
    return np.log([g[k] for k in _PARAMS[structure]])


def _shortfall(poles_z: ArrayLike, dt: float, damping: float) -> float:
    """How far the z-plane ``poles_z`` of a loop sampled at ``dt`` (s) are from admissible at ``damping`` (0: it is).

    Below ζ = 1: ``0.99 ζ`` less the smallest damping ratio (s = ln z / dt). At ζ = 1 (critically damped) every
    pole must be real and positive in z (real in s), two of them at least ``_SPLIT`` apart: the shortfall is
    the largest ``|Im s| / |s|`` (the sine of a pole's angle off the real axis), or what the closest pair lacks."""
    z = np.asarray(poles_z, dtype=complex)
    if damping < 1.0:
        return max(0.0, _DAMPING_SLACK * damping - _damping(z, dt)[0])
    s = np.log(z) / dt
    angle = float(np.max(np.abs(s.imag) / np.maximum(np.abs(s), 1e-300)))
    gap = float(np.min(np.diff(np.sort(z.real)))) if z.size > 1 else _SPLIT
    return angle if angle > 0 else max(0.0, _SPLIT - gap)


def _admissible_text(damping: float) -> str:
    """What :func:`_shortfall` admits at ``damping``, in words."""
    if damping == 1.0:
        return "every closed-loop pole real"
    return f"every closed-loop pole at damping >= {_DAMPING_SLACK * damping:.3g}"


def _step_of(gains: PIDGains, gd_num: NDArray[np.float64], gd_den: NDArray[np.float64], dt: float, method: str,
             n: int, damping: float) -> tuple[NDArray[Any] | None, float]:
    """Step response of the sampled loop (None if unstable) and its poles' :func:`_shortfall` at ``damping``."""
    cn, cd = _pid_polys(gains, dt, method)
    on, od = np.convolve(cn, gd_num), np.convolve(cd, gd_den)
    size = max(on.size, od.size)
    den = np.pad(od, (size - od.size, 0)) + np.pad(on, (size - on.size, 0))
    poles = np.roots(den)
    if np.any(np.abs(poles) >= 1 - 1e-9):
        return None, 1.0
    return signal.lfilter(on, den, np.ones(n)), _shortfall(poles, dt, damping)


def _reference_step(t: NDArray[np.floating[Any]], w: float, zeta: float) -> NDArray[np.floating[Any]]:
    """Unit step response of ω²/(s² + 2ζω s + ω²), 0 < ζ <= 1 (1: ``1 - (1 + ω t) e^{-ω t}``)."""
    if zeta == 1.0:
        return 1 - (1 + w * t) * np.exp(-w * t)
    wd = w * math.sqrt(1 - zeta**2)
    return 1 - np.exp(-zeta * w * t) * (np.cos(wd * t) + zeta * w / wd * np.sin(wd * t))


def _settling_factor(zeta: float) -> float:
    """``ω T_s`` of :func:`_reference_step` (2 %): 5.834 for ζ = 1, else read off a fine grid."""
    if zeta == 1.0:
        return critically_damped_settling_factor()
    x = np.linspace(0.0, 12.0 / zeta, 200001)
    return settling_time(x, _reference_step(x, 1.0, zeta))


def _gains_from(names: Sequence[str], theta: ArrayLike, dt: float) -> PIDGains:
    g = dict(zip(names, np.exp(np.clip(theta, -40.0, 15.0)).tolist(), strict=True))
    if "N" in g:
        g["N"] = min(g["N"], math.pi / dt)  # a filter beyond the Nyquist frequency filters nothing
    return PIDGains(**g)


#: What :func:`_penalised_settling` simulates: parameter names, the sampled plant's numerator and denominator, dt
#: (s), the discretisation and the number of samples.
_Loop = tuple[Sequence[str], NDArray[np.float64], NDArray[np.float64], float, str, int]


def _sampled_plant(plant: ct.TransferFunction, dt: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    gd = ct.c2d(plant, dt, method="zoh")
    return np.asarray(gd.num[0][0], float), np.asarray(gd.den[0][0], float)


_SEARCH_BAND = 0.0199  # the searches' band: a hair inside 2 %, so that an optimum on its edge stays inside


def _band_exit(y: NDArray[Any], dt: float, threshold: float = _SEARCH_BAND) -> float:
    """Last exit (s) of a unit step from its band, interpolated between samples (``inf``: still out).

    Unlike the sampled settling time it varies continuously with the gains between two exits, which the
    searches below need."""
    e = np.abs(y - 1.0) - threshold
    out = np.nonzero(e > 0)[0]
    if out.size == 0:
        return 0.0
    k = int(out[-1])
    if k == y.size - 1:
        return math.inf
    return dt * (k + e[k] / (e[k] - e[k + 1]))


def _penalised_settling(theta: NDArray[np.float64], loop: _Loop, damping: float,
                        target: float | None = None) -> float:
    """Interpolated settling time (s) of the loop with gains ``exp(theta)`` (with a target: ``|T_s/target - 1|``);
    an inadmissible loop (unstable, not settled, or poles short of ``damping``: :func:`_shortfall`) scores above
    any admissible one."""
    names, gd_num, gd_den, dt, method, n = loop
    y, short = _step_of(_gains_from(names, theta, dt), gd_num, gd_den, dt, method, n, damping)
    if y is None or short > 0:
        return 2e3 + short
    ts = _band_exit(y, dt)
    if not math.isfinite(ts):
        return 1e3
    return ts if target is None else abs(ts / target - 1)


_SCAN_HORIZON = 60.0  # s, the slowest settling time _fastest's scan looks for
_SPAN = math.log(1e3)  # the global search spans three decades of every gain either side of its start


def _global_search(objective: Callable[[NDArray[np.float64]], float],
                   theta0: NDArray[np.float64]) -> NDArray[np.float64]:
    """Minimum of ``objective`` over log-gains: differential evolution over ±3 decades, then Nelder-Mead."""
    bounds = [(th - _SPAN, th + _SPAN) for th in theta0]
    # scipy-stubs take bounds as a Bounds or one (lb, ub) pair; scipy also takes this documented list of pairs
    scan = optimize.differential_evolution(objective, bounds, rng=0, polish=False, popsize=10,  # type: ignore[arg-type]
                                           maxiter=40, tol=1e-8, init="sobol")
    refined = optimize.minimize(objective, scan.x, method="Nelder-Mead",
                                options={"xatol": 1e-6, "fatol": 1e-9, "maxiter": 2000})
    return refined.x if refined.fun <= scan.fun else scan.x


def _checked(structure: object, damping: object, dt: object, method: object) -> tuple[float, str, float]:
    """The checked ``dt`` (s), ``method`` and ``damping`` (``structure`` checked too)."""
    one_of("structure", structure, tuple(_PARAMS))
    return _dt(dt), _method(method), real("damping", damping, lo=0.2, hi=1.0)


def tune_controller(plant: ct.TransferFunction, structure: str, settling_time_target: float | None = None,
                    method: str = "backward_euler", damping: float = 1.0, *, dt: float = PAPER_DT) -> LoopResult:
    """Gains of ``structure`` whose loop with ``plant`` settles in a given time at a given damping, or (no time
    given) as fast as any admissible loop.

    The step response of the sampled loop is fitted (least squares over
    three settling times) to that of a second-order system ω²/(s² + 2ζω s + ω²)
    (for ζ = 1, critically damped, ``1 - (1 + ω t) e^{-ω t}``), with every
    closed-loop pole kept at a damping ratio >= 0.99 ζ (for ζ = 1: every pole
    real, no oscillatory pair); ``ω`` starts at the reference's own
    ``ω T_s`` over ``T_s`` (5.834 / T_s for ζ = 1) and is rescaled until the loop's 2 %
    settling time is ``T_s`` (within 1 %). The filter coefficient N is kept
    below the Nyquist frequency ``π / dt``. Below ζ = 1 the fit follows the
    reference's overshoot, ``exp(-πζ/√(1-ζ²))``, as closely as the structure allows (a controller zero
    adds some: the PD on eq. 12 at ζ = 0.7 overshoots 7 %, not 4.6 %). The requested ζ is a lower bound on
    every pole's damping, not a value the loop must have: where the global search below decides, the loop
    it returns may be better damped (a PI on eq. 12 asked for ζ = 0.7 and 4 s gets a smallest damping of
    0.88).

    When no fit lands within 5 % (a structure that cannot take that shape at that speed, as a PI on eq. 12),
    the fastest admissible loop (below) bounds what exists, and for a reachable target a global search
    (differential evolution over three decades of every gain either side of the fit's starting gains, then
    Nelder-Mead) looks for any admissible loop settling in ``T_s``.

    Without a target (``settling_time_target=None``) it returns the admissible loop that settles soonest, what
    bounds the targets: admissible means every closed-loop pole at a damping ratio >= 0.99 ζ (for ζ = 1: every
    pole real, two real poles at least 1e-5 apart in z so that rounding cannot pair them; overshoot inside the
    2 % band is allowed). That search is a bracketed scan then a refinement: the tuner's starting gains for 40
    crossover frequencies from 0.01 rad/s to a tenth of the Nyquist frequency ``π / dt`` (log-spaced) bracket
    the fastest loop; differential evolution over three decades of every gain either side of the best of them,
    then Nelder-Mead, minimise the settling time (interpolated between samples, so that it varies continuously
    with the gains).

    Parameters
    ----------
    plant : control.TransferFunction
        Continuous SISO plant (e.g. ``cdpr.paper_motor().position_tf``, eq. 12).
    structure : {'PI', 'PD', 'PID'}
        Controller terms.
    settling_time_target : float or None
        2 % settling time, s, > 5 dt; None (default): the fastest admissible loop.
    method : str
        Discretisation of ``1/s`` (:data:`PID_METHODS`).
    damping : float
        Target damping ratio ζ of the loop's dominant pair, 0.2 <= ζ <= 1; 1 (default) is critically damped,
        the paper's specification.
    dt : float
        Sample time, s, > 0 (keyword only); the paper's 0.01 s (:data:`cdpr.units.PAPER_DT`) by default.

    Returns
    -------
    cdpr.control.LoopResult
        The tuned loop's figures, with its ``gains``, ``controller``, ``target`` (without a target: the settling
        time found, s) and ``damping_target``.

    Raises
    ------
    ValueError
        For bad arguments; :class:`OutOfReach` if no loop of that structure and damping settles within 5 % of
        the target (without one: within 60 s). The message gives the closest settling time that exists (for a
        target faster than every such loop, the fastest loop's) and, for a PI on ``K/(s (s + a))``, why: its
        poles sum to ``-a`` (:func:`pi_settling_bound`).

    Examples
    --------
    A PI on eq. 12 with every pole real beats the no-overshoot bound of :func:`pi_settling_bound` (6.04 s)
    by overshooting inside the band:

    >>> from cdpr import paper_motor
    >>> fast = tune_controller(paper_motor().position_tf, "PI")
    >>> bool(fast.settling_time < pi_settling_bound(1.933)), bool(fast.overshoot <= 2.0)
    (True, True)
    >>> bool(fast.poles.imag.any())  # every closed-loop pole real
    False
    """
    dt, method, damping = _checked(structure, damping, dt, method)
    if settling_time_target is None:
        return _fastest(plant, structure, method, damping, dt)
    settling_time_target = real("settling_time_target", settling_time_target, lo=5 * dt, lo_open=True, unit="s")
    gd_num, gd_den = _sampled_plant(plant, dt)
    names = _PARAMS[structure]
    n = int(round(3 * settling_time_target / dt))
    t = np.arange(n) * dt
    w = _settling_factor(damping) / settling_time_target
    theta0 = theta = _initial_gains(structure, plant, w)
    best: tuple[PIDGains, float] | None = None
    for _ in range(8):
        y_ref = _reference_step(t, w, damping)

        def cost(th: NDArray[np.float64], y_ref: NDArray[np.floating[Any]] = y_ref) -> float:
            y, short = _step_of(_gains_from(names, th, dt), gd_num, gd_den, dt, method, n, damping)
            if y is None:
                return 1e6
            return float(np.sum((y - y_ref) ** 2) * dt) + short

        theta = optimize.minimize(cost, theta, method="Nelder-Mead",
                                  options={"xatol": 1e-4, "fatol": 1e-10, "maxiter": 1500}).x
        gains = _gains_from(names, theta, dt)
        y2, short = _step_of(gains, gd_num, gd_den, dt, method, 2 * n, damping)
        ok = y2 is not None and short == 0
        ts = settling_time(np.arange(2 * n) * dt, y2) if ok and y2 is not None else math.inf
        err = ts / settling_time_target - 1 if math.isfinite(ts) else math.inf
        if best is None or abs(err) < abs(best[1]):
            best = (gains, err)
        if abs(err) < 0.01:
            break
        w *= min(max(1 + err, 0.5), 2.0)
    assert best is not None  # set on the first pass of the loop
    gains, err = best
    if abs(err) > 0.05:
        gains = _search_target(plant, structure, settling_time_target, method, damping, dt, theta0)
    ctrl = pid_tf(gains, dt, method)
    metrics = loop_metrics(ctrl, plant, horizon=max(20 * settling_time_target, 10.0))
    reached = math.isfinite(metrics.settling_time) and _shortfall(metrics.poles, dt, damping) == 0
    if not (reached and abs(metrics.settling_time / settling_time_target - 1) <= 0.05):
        kind = "critically damped" if damping == 1.0 else f"damping {damping:g}"
        closest = metrics.settling_time if reached else math.inf
        raise OutOfReach(f"settling_time_target = {settling_time_target} s was not reached by a {kind} "
                         f"{structure} on this plant (closest found: {closest:.3g} s)", structure, damping,
                         settling_time_target, closest)
    return replace(metrics, gains=gains, target=float(settling_time_target), damping_target=float(damping))


def _search_target(plant: ct.TransferFunction, structure: str, target: float, method: str, damping: float,
                   dt: float, theta0: NDArray[np.float64]) -> PIDGains:
    """Gains of the global search for ``target``; ValueError (the fastest loop that exists, and why) if too fast."""
    fastest = _fastest(plant, structure, method, damping, dt).settling_time
    if target < (1 - 0.05) * fastest:
        a = _integrator_pole(plant)
        bound = pi_settling_bound(a) if structure == "PI" and a is not None else None
        raise OutOfReach(_too_fast(plant, structure, target, damping, fastest), structure, damping, target,
                         fastest, fastest, bound)
    names = _PARAMS[structure]
    loop = (names, *_sampled_plant(plant, dt), dt, method, int(round(max(10 * target, 10.0) / dt)))
    theta = _global_search(lambda th: _penalised_settling(th, loop, damping, target), theta0)
    return _gains_from(names, theta, dt)


def _too_fast(plant: ct.TransferFunction, structure: str, target: float, damping: float, fastest: float) -> str:
    """The message for a target faster than every admissible loop: the fastest one, and for a PI why."""
    kind = "critically damped" if damping == 1.0 else f"damping {damping:g}"
    text = (f"settling_time_target = {target} s is out of reach of a {kind} {structure} on this plant: "
            f"the fastest such loop settles in {fastest:.3g} s (tune_controller without a target)")
    a = _integrator_pole(plant)
    if structure == "PI" and a is not None:
        text += (f"; a PI's three closed-loop poles on K/(s (s + a)) sum to -a = {-a:.4g} 1/s whatever its gains, "
                 f"so without overshoot it cannot settle in less than {pi_settling_bound(a):.3g} s "
                 f"(pi_settling_bound){', and a damping below 1 allows faster loops' if damping == 1.0 else ''}")
    return text


def _integrator_pole(plant: ct.TransferFunction) -> float | None:
    """``a`` if ``plant`` is ``K / (s (s + a))`` with ``a > 0`` (eq. 12's form), else None."""
    num = np.trim_zeros(np.asarray(plant.num[0][0], float), "f")
    den = np.asarray(plant.den[0][0], float)
    if num.size != 1 or den.size != 3 or den[2] != 0 or not den[1] / den[0] > 0:
        return None
    return float(den[1] / den[0])


def _fastest(plant: ct.TransferFunction, structure: str, method: str, damping: float, dt: float) -> LoopResult:
    """The admissible loop of ``structure`` on ``plant`` that settles soonest (:func:`tune_controller` without a
    target; arguments checked there)."""
    gd_num, gd_den = _sampled_plant(plant, dt)
    names = _PARAMS[structure]
    scan = (names, gd_num, gd_den, dt, method, int(round(_SCAN_HORIZON / dt)))
    starts = [_initial_gains(structure, plant, w) for w in np.geomspace(0.01, 0.1 * math.pi / dt, 40)]
    slowness = [_penalised_settling(th, scan, damping) for th in starts]
    if min(slowness) >= 1e3:
        raise OutOfReach(f"no {structure} with {_admissible_text(damping)} settles within {_SCAN_HORIZON:g} s on "
                         "this plant", structure, damping, math.inf, math.inf)
    horizon = max(3 * min(slowness), 100 * dt)
    loop = (names, gd_num, gd_den, dt, method, int(round(horizon / dt)))
    theta = _global_search(lambda th: _penalised_settling(th, loop, damping), starts[int(np.argmin(slowness))])
    gains = _gains_from(names, theta, dt)
    ctrl = pid_tf(gains, dt, method)
    metrics = loop_metrics(ctrl, plant, horizon=horizon)
    return replace(metrics, gains=gains, target=metrics.settling_time, damping_target=float(damping))


def pi_settling_bound(pole: float, threshold: float = 0.02) -> float:
    """Fastest settling time (s) of a PI loop without an oscillatory pole on ``gain/(s (s + pole))`` (eq. 12).

    With ``C = P + I/s`` the closed loop's characteristic polynomial is ``s³ + pole·s² + gain·P·s + gain·I``,
    whose roots sum to ``-pole`` whatever the gains. With every root real, the fastest loop leaves a double
    root at ``-pole/2`` and cancels the third with the controller's zero: a critically damped pair of natural
    frequency ``pole/2``, which settles in ``x / (pole/2)`` with ``(1 + x) e^{-x} = threshold``
    (:func:`critically_damped_settling_factor`). The plant's gain does not enter. A loop that may overshoot
    inside the band is faster still (:func:`tune_controller` without a target finds the fastest), and one with
    oscillatory poles faster again.

    Parameters
    ----------
    pole : float
        The velocity model's pole (1/s), > 0 (the paper's 1.933, eq. 11).
    threshold : float
        Settling band as a fraction of the step, in (0, 1) (2 % by default).

    Examples
    --------
    Eq. 11's pole: 5.834 / (1.933 / 2) = 6.036 s, against the paper's 4 s target for its PI:

    >>> round(pi_settling_bound(1.933), 3)
    6.036
    """
    pole = positive("pole", pole, "1/s")
    return critically_damped_settling_factor(threshold) / (pole / 2.0)


def critically_damped_derivative(proportional: float, gain: float, pole: float) -> float:
    """The D that makes ``P + D s`` on ``gain / (s (s + pole))`` critically damped: ``(2 √(gain P) - pole) / gain``.

    The continuous loop's characteristic polynomial is ``s² + (pole + gain D) s + gain P``; its two roots meet
    (ζ = 1) when ``pole + gain D = 2 √(gain P)``. No derivative filter and no sampling: sampled at 0.01 s with
    Table 4's filter, a loop this stiff is less damped than the continuous one.

    Parameters
    ----------
    proportional : float
        P (PWM % per degree), > 0, at least ``pole² / (4 gain)`` (below it the loop is overdamped with D = 0).
    gain : float
        The plant's gain K (eq. 12's 17.18, ° / s² per PWM %), > 0.
    pole : float
        The plant's pole a (1/s), > 0.

    Examples
    --------
    81 times Table 4's P (0.2964) on eq. 12:

    >>> round(critically_damped_derivative(81 * 0.2964, 17.18, 1.933), 3)
    2.252
    """
    gain, pole = positive("gain", gain), positive("pole", pole, "1/s")
    proportional = real("proportional", proportional, lo=pole ** 2 / (4 * gain),
                        unit="PWM %/°; below pole²/(4 gain) no D is needed: the loop is overdamped with D = 0")
    return (2.0 * math.sqrt(gain * proportional) - pole) / gain
