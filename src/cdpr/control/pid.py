"""The PID, PI and PD position controllers of the paper (§3.3.2, Table 4) and their loops with eq. 12.

Controllers are in the paper's parallel form ``P + I/s + D N / (1 + N/s)``
(Table 4) and are discretised at ``dt`` by replacing each ``1/s`` (of the
integrator and of the derivative filter) with a discrete integrator:

=================  ====================  ==============================
method             ``1/s`` becomes        derivative-filter pole
=================  ====================  ==============================
forward_euler      dt / (z - 1)           1 - N dt (unstable if N dt > 2)
backward_euler     dt z / (z - 1)         1 / (1 + N dt)
tustin             dt/2 (z + 1)/(z - 1)   (1 - N dt/2) / (1 + N dt/2)
matched            dt / (z - 1)           exp(-N dt) (pole-zero matched)
=================  ====================  ==============================

With Table 4's N ≈ 300 rad/s and dt = 0.01 s, N dt ≈ 3: forward Euler is
unstable, Tustin's filter pole is negative (the derivative alternates sign
every sample), backward Euler and matched are stable and smooth. Backward Euler
is the default.

Units: the plant is eq. 12, ``17.18 / (s² + 1.933 s)``, input in PWM %,
position in **degrees** of the output shaft (eq. 11 read in °/s per PWM %, as
in chapter 3.3.1); Table 4's gains are then in PWM % per degree. A loop's
settling time only fixes the ratio between the unit in which the controller
reads the position and eq. 12's output unit (it must be 1:
:func:`cdpr.control.unit_reading_study`); which unit that is comes from the free-speed
check of chapter 3.3.1 (:meth:`cdpr.identification.Motor.full_pwm_speed_readings`). The tuner is in
:mod:`cdpr.control.tuning`, the studies of the readings in :mod:`cdpr.control.unit_readings`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import control as ct
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import optimize
from scipy.signal import lfilter

from .._validate import non_negative, one_of, positive, real, real_array
from ..paper import PAPER
from ..units import PAPER_DT

__all__ = [
    "PID_METHODS",
    "PIDGains",
    "LoopResult",
    "pid_tf",
    "paper_gains",
    "paper_controllers",
    "paper_settling_targets",
    "_PAPER_SETTLING_INFERRED",
    "closed_loop",
    "difference_equation",
    "loop_metrics",
    "settling_time",
    "critically_damped_settling_factor",
    "_LOOP_HORIZON",
]

_LOOP_HORIZON = 60.0
"""Length of the simulated step of :func:`loop_metrics`, s (a loop not settled by then shows as such)."""

PID_METHODS = ("forward_euler", "backward_euler", "tustin", "matched")
"""The discretisations of the derivative filter that :func:`pid_tf` takes."""


@dataclass(frozen=True)
class PIDGains:
    """Gains of the parallel form ``P + I/s + D N/(1 + N/s)``.

    Attributes
    ----------
    P : float
        Proportional gain, input units per position unit (PWM % per degree), ≥ 0.
    I : float
        Integral gain, PWM % per (degree · s), ≥ 0 (0: no integral action).
    D : float
        Derivative gain, PWM % · s per degree, ≥ 0 (0: no derivative action).
    N : float or None
        Derivative filter coefficient, rad/s, > 0 when ``D > 0``.
    """

    P: float
    I: float = 0.0  # noqa: E741 (the paper's name)
    D: float = 0.0
    N: float | None = None

    def __post_init__(self) -> None:
        for name in ("P", "I", "D"):
            object.__setattr__(self, name, non_negative(name, getattr(self, name)))
        if self.N is not None:
            object.__setattr__(self, "N", positive("N", self.N, "rad/s"))
        elif self.D > 0:
            raise ValueError("N must be a finite number > 0 (rad/s) when D > 0, got None")

    @property
    def structure(self) -> str:
        """'PID', 'PI', 'PD' or 'P'."""
        return "P" + ("I" if self.I > 0 else "") + ("D" if self.D > 0 else "")


def _filter_pole(N: float, dt: float, method: str = "backward_euler") -> float:
    """The z-plane pole of the discretised derivative filter ``D N / (1 + N/s)``.

    Parameters
    ----------
    N : float
        Filter coefficient, rad/s, > 0.
    dt : float
        Sample time, s, > 0.
    method : str
        One of :data:`PID_METHODS`.
    """
    x = positive("N", N, "rad/s") * _dt(dt)
    _method(method)
    return {"forward_euler": 1 - x, "backward_euler": 1 / (1 + x),
            "tustin": (1 - x / 2) / (1 + x / 2), "matched": math.exp(-x)}[method]


def _filter_coefficient(gains: PIDGains) -> float:
    """``gains.N``, which :class:`PIDGains` requires whenever ``D > 0``; a ValueError for gains without one."""
    if gains.N is None:
        raise ValueError(f"gains must have a derivative filter coefficient N (rad/s), got {gains!r}")
    return gains.N


def _dt(dt: object) -> float:
    """The sample time ``dt`` (s), checked > 0."""
    return positive("dt", dt, "s")


def _method(method: object) -> str:
    """The discretisation ``method``, checked to be one of :data:`PID_METHODS`."""
    return str(one_of("method", method, PID_METHODS))


def _integrator(dt: float, method: str) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(num, den) in z of the discrete ``1/s``."""
    if method == "backward_euler":
        return np.array([dt, 0.0]), np.array([1.0, -1.0])
    if method == "tustin":
        return np.array([dt / 2, dt / 2]), np.array([1.0, -1.0])
    return np.array([dt]), np.array([1.0, -1.0])


def _add(n1: NDArray[Any], d1: NDArray[Any], n2: NDArray[Any],
         d2: NDArray[Any]) -> tuple[NDArray[Any], NDArray[Any]]:
    return np.polyadd(np.polymul(n1, d2), np.polymul(n2, d1)), np.polymul(d1, d2)


def _pid_polys(gains: PIDGains, dt: float,
               method: str) -> tuple[NDArray[Any], NDArray[Any]]:
    """Numerator and denominator (descending powers of z) of the discrete controller."""
    num, den = np.array([gains.P]), np.array([1.0])
    if gains.I > 0:
        fn, fd = _integrator(dt, method)
        num, den = _add(num, den, gains.I * fn, fd)
    if gains.D > 0:
        if method == "matched":  # pole at exp(-N dt), zero at 1, low-frequency gain D s
            p = math.exp(-_filter_coefficient(gains) * dt)
            dn, dd = gains.D * (1 - p) / dt * np.array([1.0, -1.0]), np.array([1.0, -p])
        else:
            fn, fd = _integrator(dt, method)
            n = _filter_coefficient(gains)
            dn, dd = gains.D * n * fd, np.polyadd(fd, n * fn)
        num, den = _add(num, den, dn, dd)
    return num / den[0], den / den[0]


def pid_tf(gains: PIDGains, dt: float = PAPER_DT, method: str = "backward_euler", *,
           allow_unstable: bool = False) -> ct.TransferFunction:
    """Discretise the parallel-form controller ``gains`` at ``dt``.

    Parameters
    ----------
    gains : PIDGains
        P, I, D, N of ``P + I/s + D N/(1 + N/s)``.
    dt : float
        Sample time, s, > 0.
    method : str
        How ``1/s`` is discretised, one of :data:`PID_METHODS`.
    allow_unstable : bool
        Return the controller even if its derivative filter is unstable
        (only to show what goes wrong); otherwise that raises.

    Returns
    -------
    control.TransferFunction
        Discrete, error (position units) → input (PWM %).

    Raises
    ------
    ValueError
        For ``dt <= 0``, an unknown ``method`` or, unless ``allow_unstable``,
        an ``N dt`` that puts the filter pole outside the unit circle
        (forward Euler with ``N dt >= 2``).
    """
    dt, method = _dt(dt), _method(method)
    if gains.D > 0 and not allow_unstable and abs(_filter_pole(_filter_coefficient(gains), dt, method)) >= 1:
        n = _filter_coefficient(gains)
        raise ValueError(
            f"N*dt = {n * dt:.3g} makes the {method} derivative filter unstable "
            f"(pole {_filter_pole(n, dt, method):.3g}); N*dt must be < 2 for {method}, "
            "or use backward_euler, tustin or matched")
    num, den = _pid_polys(gains, dt, method)
    return ct.tf(num, den, dt)


def paper_gains() -> dict[str, PIDGains]:
    """Table 4's gains: {'PID', 'PI', 'PD'} → :class:`PIDGains`."""
    out = {}
    for name in ("PID", "PI", "PD"):
        g = PAPER.value(f"controllers.{name}")
        out[name] = PIDGains(P=g["P"], I=g.get("I", 0.0), D=g.get("D", 0.0), N=g.get("N"))
    return out


def paper_controllers(dt: float = PAPER_DT, method: str = "backward_euler") -> dict[str, ct.TransferFunction]:
    """The PID, PI and PD of Table 4 as discrete transfer functions.

    Parameters
    ----------
    dt : float
        Sample time, s, > 0; the paper's 0.01 (:data:`cdpr.units.PAPER_DT`).
    method : str
        How ``1/s`` is discretised, one of :data:`PID_METHODS`.
    """
    return {name: pid_tf(g, dt, method) for name, g in paper_gains().items()}


#: The loops whose target :func:`paper_settling_targets` infers rather than reads: the PI's 4 s.
_PAPER_SETTLING_INFERRED = frozenset({"PI"})


def paper_settling_targets() -> dict[str, float]:
    """§3.3.2's settling-time target of each of Table 4's loops, s, from ``data/paper.json``: an inference.

    The paper gives two, "settling times 1.5 and 4 seconds" (``controllers.settling_times``), for three
    loops, without saying which is whose. We read the first for the PID and the PD (Table 4's loops settle in
    it) and the second for the PI (``_PAPER_SETTLING_INFERRED``): the paper never assigns 4 s to the PI,
    and Table 4's PI does not settle in it. Comparisons against these targets are marked inferred
    (:attr:`cdpr.paper.Comparison.paper_inferred`).
    """
    fast, slow = PAPER.value("controllers.settling_times")
    return {"PID": float(fast), "PI": float(slow), "PD": float(fast)}


def closed_loop(controller: ct.TransferFunction, plant: ct.TransferFunction) -> ct.TransferFunction:
    """Unity-feedback loop ``C G_d / (1 + C G_d)`` with the plant held by a ZOH at the controller's dt.

    Parameters
    ----------
    controller : control.TransferFunction
        Discrete controller (its ``dt`` sets the sampling).
    plant : control.TransferFunction
        Continuous plant, discretised with ``control.c2d(plant, dt, "zoh")``.
    """
    return ct.feedback(controller * ct.c2d(plant, controller.dt, method="zoh"), 1)


def difference_equation(controller: ct.TransferFunction, output: str = "u", error: str = "e") -> str:
    """A discrete controller as the difference equation a microcontroller runs, as text.

    ``C(z) = (b0 + b1 z⁻¹ + …) / (1 + a1 z⁻¹ + …)`` becomes
    ``u[k] = -a1 u[k-1] - … + b0 e[k] + b1 e[k-1] + …`` (terms with a zero coefficient left out).

    Parameters
    ----------
    controller : control.TransferFunction
        Discrete SISO controller (e.g. :func:`pid_tf`), proper.
    output, error : str
        The names of its output (PWM %) and input (error, degrees).

    Examples
    --------
    A PI with backward Euler, ``P + I dt z/(z - 1)`` with P = 2, I = 10, dt = 0.01 s:
    ``u[k] = u[k-1] + (P + I dt) e[k] - P e[k-1]``.

    >>> difference_equation(pid_tf(PIDGains(P=2.0, I=10.0), 0.01))
    'u[k] = u[k-1] + 2.1 e[k] - 2 e[k-1]'
    """
    num = np.trim_zeros(np.asarray(controller.num[0][0], float), "f")
    den = np.asarray(controller.den[0][0], float)
    if not (controller.isdtime(strict=True) and den.size >= num.size and den[0] != 0):
        raise ValueError("controller must be a proper discrete transfer function")
    b = np.r_[np.zeros(den.size - num.size), num] / den[0]
    a = den / den[0]
    terms = [(-c, f"{output}[k-{i}]") for i, c in enumerate(a) if i and c != 0]
    terms += [(c, f"{error}[k{'-' + str(i) if i else ''}]") for i, c in enumerate(b) if c != 0]
    text = ""
    for c, name in terms:
        mag = "" if math.isclose(abs(c), 1.0, rel_tol=1e-12) else f"{abs(c):.8g} "
        text += (f"{'-' if c < 0 else ''}{mag}{name}" if not text else f" {'-' if c < 0 else '+'} {mag}{name}")
    return f"{output}[k] = {text or '0'}"


def critically_damped_settling_factor(threshold: float = 0.02) -> float:
    """``ω_n T_s`` of a critically damped 2nd-order step: root of ``(1 + x) e^{-x} = threshold`` (5.834 at 2 %).

    Parameters
    ----------
    threshold : float
        Settling band as a fraction of the step, in (0, 1).

    Examples
    --------
    >>> round(critically_damped_settling_factor(), 4)
    5.8339
    """
    threshold = real("threshold", threshold, lo=0.0, hi=1.0, lo_open=True, hi_open=True)
    return optimize.brentq(lambda x: (1 + x) * math.exp(-x) - threshold, 1e-9, 100.0)


def settling_time(t: ArrayLike, y: ArrayLike, y_final: float = 1.0, threshold: float = 0.02) -> float:
    """First time after which ``|y - y_final| <= threshold |y_final|`` for good, s.

    ``t[0]`` if ``y`` is always inside the band; ``inf`` if it is outside at
    the last sample (not settled within ``t``).

    Parameters
    ----------
    t, y : array_like
        Times (s) and response, same shape.
    y_final : float
        The value ``y`` settles to.
    threshold : float
        Half-width of the band as a fraction of ``|y_final|``.

    Examples
    --------
    ``1 - e^{-t}`` enters the 2 % band for good at ``t = ln 50 = 3.91`` s (to the grid's 0.01 s):

    >>> t = np.arange(0.0, 10.0, 0.01)
    >>> round(settling_time(t, 1 - np.exp(-t)), 2)
    3.92
    """
    t, y = real_array("t", t, unit="s"), real_array("y", y)
    y_final = real("y_final", y_final)
    threshold = real("threshold", threshold, lo=0.0, hi=1.0, lo_open=True, hi_open=True)
    if t.shape != y.shape:
        raise ValueError(f"t and y must have the same shape, got {t.shape} and {y.shape}")
    outside = np.nonzero(np.abs(y - y_final) > threshold * abs(y_final))[0]
    if outside.size == 0:
        return float(t[0])
    if outside[-1] == t.size - 1:
        return math.inf
    return float(t[outside[-1] + 1])


def _discrete_response(system: ct.TransferFunction, u: ArrayLike) -> NDArray[np.float64]:
    """Output of a discrete SISO ``system`` for the input samples ``u``, from rest (its difference equation).

    Parameters
    ----------
    system : control.TransferFunction
        Discrete and causal, e.g. a controller from :func:`cdpr.control.pid_tf` (error in °, output in PWM %) or a
        closed loop from :func:`cdpr.control.closed_loop`.
    u : array_like
        Input samples, one per sample time ``system.dt``.

    Returns
    -------
    ndarray
        One output sample per input sample, in the system's output unit.

    Raises
    ------
    ValueError
        If ``system`` is not a discrete, causal SISO transfer function.

    Examples
    --------
    A P controller of gain 2 outputs twice its error:

    >>> import control as ct
    >>> _discrete_response(ct.tf([2.0], [1.0], 0.01), [1.0, 0.5]).tolist()
    [2.0, 1.0]
    """
    if not isinstance(system, ct.TransferFunction) or not system.issiso() or not ct.isdtime(system, strict=True):
        raise ValueError(f"system must be a discrete SISO control.TransferFunction, got {system!r}")
    num, den = np.atleast_1d(np.asarray(system.num[0][0], float)), np.atleast_1d(np.asarray(system.den[0][0], float))
    if num.size > den.size:
        raise ValueError("system must be causal (numerator degree <= denominator degree)")
    return np.asarray(lfilter(np.r_[np.zeros(den.size - num.size), num], den, np.asarray(u, dtype=float)), float)


@dataclass(frozen=True)
class LoopResult:
    """Step-response figures of a sampled unity-feedback loop (:func:`loop_metrics`), of a tuned one
    (:func:`cdpr.tune_controller`: with its gains and targets), and of one row of a study of Table 4's loops
    (:func:`cdpr.control.unit_reading_study`, :func:`cdpr.control.method_study`: with its gains and the reading or
    discretisation; such a row may be unstable).

    Attributes
    ----------
    settling_time : float
        2 % settling time (python-control ``step_info``), s; ``inf`` if not
        settled within the simulated horizon, or unstable.
    rise_time : float
        10–90 % rise time, s; ``inf`` if unstable.
    overshoot : float
        Percent overshoot, %; ``inf`` if unstable (the step grows without bound).
    damping : float
        Smallest damping ratio of the closed-loop poles mapped to the s-plane
        (``s = ln z / dt``); 1 for real poles, < 0 for an unstable loop.
    dominant_damping : float
        Damping ratio of the slowest pole.
    poles : ndarray
        Closed-loop z-plane poles.
    stable : bool
        All poles strictly inside the unit circle.
    t : ndarray
        Times of the simulated unit step, s (0 to the horizon, at the controller's dt); in a study's rows
        :func:`cdpr.control.method_study`'s ``horizon``, empty in :func:`cdpr.control.unit_reading_study`'s.
    y : ndarray
        The loop's output at ``t`` (plant output units per unit of step): the step the figures are read from, or
        in :func:`cdpr.control.method_study`'s rows its short step (it diverges for an unstable loop).
    controller : control.TransferFunction
        The discrete controller of the loop.
    gains : PIDGains or None
        A tuned loop's gains (``controller`` is their discretisation); None from :func:`loop_metrics`.
    target : float or None
        A tuned loop's requested 2 % settling time, s (without a target: the one
        found); its ``settling_time`` is within 5 % of it. None from :func:`loop_metrics`.
    damping_target : float or None
        A tuned loop's requested damping ratio ζ (1: critically damped); None from :func:`loop_metrics`.
    reading : str or None
        :func:`cdpr.control.unit_reading_study`'s rows: the unit the controller reads the position in, a key of
        :data:`cdpr.control.UNIT_READINGS`.
    factor : float or None
        With ``reading``: controller position units per eq. 12 unit (its value there).
    method : str or None
        :func:`cdpr.control.method_study`'s rows: the discretisation of ``1/s``, one of :data:`PID_METHODS`.
    filter_pole : float or None
        With ``method``: z-plane pole of the derivative filter (the table of the module's docstring).
    command : ndarray or None
        With ``method``: the controller's output u at ``t`` (PWM % per degree of step).
    """

    settling_time: float
    rise_time: float
    overshoot: float
    damping: float
    dominant_damping: float
    poles: np.ndarray
    stable: bool
    t: np.ndarray
    y: np.ndarray
    controller: ct.TransferFunction = field(repr=False)
    gains: PIDGains | None = None
    target: float | None = None
    damping_target: float | None = None
    reading: str | None = None
    factor: float | None = None
    method: str | None = None
    filter_pole: float | None = None
    command: np.ndarray | None = field(default=None, repr=False)


def _damping(poles_z: ArrayLike, dt: float) -> tuple[float, float]:
    s = np.log(np.asarray(poles_z, dtype=complex)) / dt
    zeta = np.where(np.abs(s) > 0, -s.real / np.maximum(np.abs(s), 1e-300), 1.0)
    return float(np.min(zeta)), float(zeta[np.argmax(s.real)])


def loop_metrics(controller: ct.TransferFunction, plant: ct.TransferFunction,
                 horizon: float = _LOOP_HORIZON) -> LoopResult:
    """Settling time, overshoot and damping of ``closed_loop(controller, plant)``, with the step they come from.

    Parameters
    ----------
    controller : control.TransferFunction
        Discrete controller.
    plant : control.TransferFunction
        Continuous plant.
    horizon : float
        Length of the simulated step, s.

    Raises
    ------
    ValueError
        If the loop is unstable (no step figures exist).
    """
    horizon = positive("horizon", horizon, "s")
    loop = closed_loop(controller, plant)
    poles = ct.poles(loop)
    stable = bool(np.all(np.abs(poles) < 1))
    if not stable:
        raise ValueError(f"the closed loop is unstable: largest |pole| = {np.max(np.abs(poles)):.4g}")
    dt = float(controller.dt)
    t = np.arange(0.0, horizon, dt)
    y = _discrete_response(loop, np.ones_like(t))  # the loop's difference equation (dlsim's 500× cost)
    y_final = float(np.real(ct.dcgain(loop)))
    if np.max(y) < 0.9 * y_final:  # step_info fails before the 90 % rise; nothing has settled
        info = {"SettlingTime": math.inf, "RiseTime": math.inf, "Overshoot": 0.0}
    else:
        info = ct.step_info(y, t, yfinal=y_final)
    zmin, zdom = _damping(poles, dt)
    ts = float(info["SettlingTime"])
    ts = ts if math.isfinite(ts) and ts < t[-1] else math.inf  # not settled within the horizon
    return LoopResult(ts, float(info["RiseTime"]), float(info["Overshoot"]), zmin, zdom, poles, stable, t, y,
                      controller)



