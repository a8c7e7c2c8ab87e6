"""The PID, PI and PD position controllers of the paper (§3.3.2, Table 4) and a tuner.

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
:func:`unit_reading_study`); which unit that is comes from the free-speed
check of chapter 3.3.1 (:func:`unit_system_checks`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import control as ct
import numpy as np
from scipy import optimize, signal

from .drive import RAD_PER_DEGREE, RAD_PER_RPM_S, paper_motor
from .paper import PAPER, compare

__all__ = [
    "PID_METHODS",
    "PIDGains",
    "LoopMetrics",
    "TunedController",
    "pid_tf",
    "filter_pole",
    "paper_gains",
    "paper_controllers",
    "paper_plant",
    "closed_loop",
    "loop_metrics",
    "settling_time",
    "critically_damped_settling_factor",
    "tune_controller",
    "paper_comparisons",
    "UNIT_READINGS",
    "unit_reading_study",
    "UnitSystemCheck",
    "unit_system_checks",
    "method_study",
    "settling_cell",
    "overshoot_cell",
    "LOOP_HORIZON",
]

LOOP_HORIZON = 60.0
"""Length of the simulated step of :func:`loop_metrics`, s (a loop not settled by then shows as such)."""

PID_METHODS = ("forward_euler", "backward_euler", "tustin", "matched")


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

    def __post_init__(self):
        for name in ("P", "I", "D"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise ValueError(f"{name} must be a finite gain >= 0, got {v!r}")
        if self.D > 0 and (self.N is None or not (math.isfinite(self.N) and self.N > 0)):
            raise ValueError(f"N must be a finite number > 0 (rad/s) when D > 0, got {self.N!r}")

    @property
    def structure(self) -> str:
        """'PID', 'PI', 'PD' or 'P'."""
        return "P" + ("I" if self.I > 0 else "") + ("D" if self.D > 0 else "")


def filter_pole(N: float, dt: float, method: str = "backward_euler") -> float:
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
    _check_dt(dt)
    _check_method(method)
    x = N * dt
    return {"forward_euler": 1 - x, "backward_euler": 1 / (1 + x),
            "tustin": (1 - x / 2) / (1 + x / 2), "matched": math.exp(-x)}[method]


def _check_dt(dt):
    if not (isinstance(dt, int | float) and math.isfinite(dt) and dt > 0):
        raise ValueError(f"dt must be a finite number > 0 (s), got {dt!r}")


def _check_method(method):
    if method not in PID_METHODS:
        raise ValueError(f"method must be one of {PID_METHODS}, got {method!r}")


def _integrator(dt, method):
    """(num, den) in z of the discrete ``1/s``."""
    if method == "backward_euler":
        return np.array([dt, 0.0]), np.array([1.0, -1.0])
    if method == "tustin":
        return np.array([dt / 2, dt / 2]), np.array([1.0, -1.0])
    return np.array([dt]), np.array([1.0, -1.0])


def _add(n1, d1, n2, d2):
    return np.polyadd(np.polymul(n1, d2), np.polymul(n2, d1)), np.polymul(d1, d2)


def _pid_polys(gains: PIDGains, dt, method):
    """Numerator and denominator (descending powers of z) of the discrete controller."""
    num, den = np.array([gains.P]), np.array([1.0])
    if gains.I > 0:
        fn, fd = _integrator(dt, method)
        num, den = _add(num, den, gains.I * fn, fd)
    if gains.D > 0:
        if method == "matched":  # pole at exp(-N dt), zero at 1, low-frequency gain D s
            p = math.exp(-gains.N * dt)
            dn, dd = gains.D * (1 - p) / dt * np.array([1.0, -1.0]), np.array([1.0, -p])
        else:
            fn, fd = _integrator(dt, method)
            dn, dd = gains.D * gains.N * fd, np.polyadd(fd, gains.N * fn)
        num, den = _add(num, den, dn, dd)
    return num / den[0], den / den[0]


def pid_tf(gains: PIDGains, dt: float = 0.01, method: str = "backward_euler", *,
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
    _check_dt(dt)
    _check_method(method)
    if gains.D > 0 and not allow_unstable and abs(filter_pole(gains.N, dt, method)) >= 1:
        raise ValueError(
            f"N*dt = {gains.N * dt:.3g} makes the {method} derivative filter unstable "
            f"(pole {filter_pole(gains.N, dt, method):.3g}); N*dt must be < 2 for {method}, "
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


def paper_controllers(dt: float = 0.01, method: str = "backward_euler") -> dict[str, ct.TransferFunction]:
    """The PID, PI and PD of Table 4 as discrete transfer functions at ``dt`` (s)."""
    return {name: pid_tf(g, dt, method) for name, g in paper_gains().items()}


def paper_plant() -> ct.TransferFunction:
    """The position plant of eq. 12, ``17.18 / (s² + 1.933 s)``: PWM % → degrees (our reading)."""
    return paper_motor().position_tf


def closed_loop(controller: ct.TransferFunction, plant: ct.TransferFunction) -> ct.TransferFunction:
    """Unity-feedback loop ``C G_d / (1 + C G_d)`` with the plant held by a ZOH at the controller's dt."""
    return ct.feedback(controller * ct.c2d(plant, controller.dt, method="zoh"), 1)


def critically_damped_settling_factor(threshold: float = 0.02) -> float:
    """``ω_n T_s`` of a critically damped 2nd-order step: root of ``(1 + x) e^{-x} = threshold`` (5.834 at 2 %)."""
    if not 0 < threshold < 1:
        raise ValueError(f"threshold must be in (0, 1), got {threshold!r}")
    return optimize.brentq(lambda x: (1 + x) * math.exp(-x) - threshold, 1e-9, 100.0)


def settling_time(t, y, y_final: float = 1.0, threshold: float = 0.02) -> float:
    """First time after which ``|y - y_final| <= threshold |y_final|`` for good, s.

    ``t[0]`` if ``y`` is always inside the band; ``inf`` if it is outside at
    the last sample (not settled within ``t``).
    """
    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    if t.shape != y.shape:
        raise ValueError(f"t and y must have the same shape, got {t.shape} and {y.shape}")
    outside = np.nonzero(np.abs(y - y_final) > threshold * abs(y_final))[0]
    if outside.size == 0:
        return float(t[0])
    if outside[-1] == t.size - 1:
        return math.inf
    return float(t[outside[-1] + 1])


@dataclass(frozen=True)
class LoopMetrics:
    """Step-response figures of a sampled unity-feedback loop.

    Attributes
    ----------
    settling_time : float
        2 % settling time (python-control ``step_info``), s; ``inf`` if not
        settled within the simulated horizon.
    rise_time : float
        10–90 % rise time, s.
    overshoot : float
        Percent overshoot, %.
    damping : float
        Smallest damping ratio of the closed-loop poles mapped to the s-plane
        (``s = ln z / dt``); 1 for real poles.
    dominant_damping : float
        Damping ratio of the slowest pole.
    poles : ndarray
        Closed-loop z-plane poles.
    stable : bool
        All poles strictly inside the unit circle.
    """

    settling_time: float
    rise_time: float
    overshoot: float
    damping: float
    dominant_damping: float
    poles: np.ndarray
    stable: bool


def _damping(poles_z, dt):
    s = np.log(np.asarray(poles_z, dtype=complex)) / dt
    zeta = np.where(np.abs(s) > 0, -s.real / np.maximum(np.abs(s), 1e-300), 1.0)
    return float(np.min(zeta)), float(zeta[np.argmax(s.real)])


def loop_metrics(controller: ct.TransferFunction, plant: ct.TransferFunction,
                 horizon: float = LOOP_HORIZON) -> LoopMetrics:
    """Settling time, overshoot and damping of ``closed_loop(controller, plant)``.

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
    loop = closed_loop(controller, plant)
    poles = ct.poles(loop)
    stable = bool(np.all(np.abs(poles) < 1))
    if not stable:
        raise ValueError(f"the closed loop is unstable: largest |pole| = {np.max(np.abs(poles)):.4g}")
    dt = float(controller.dt)
    t = np.arange(0.0, horizon, dt)
    y = ct.step_response(loop, T=t).outputs
    y_final = float(np.real(ct.dcgain(loop)))
    if np.max(y) < 0.9 * y_final:  # step_info fails before the 90 % rise; nothing has settled
        info = {"SettlingTime": math.inf, "RiseTime": math.inf, "Overshoot": 0.0}
    else:
        info = ct.step_info(y, t, yfinal=y_final)
    zmin, zdom = _damping(poles, dt)
    ts = float(info["SettlingTime"])
    ts = ts if math.isfinite(ts) and ts < t[-1] else math.inf  # not settled within the horizon
    return LoopMetrics(ts, float(info["RiseTime"]), float(info["Overshoot"]), zmin, zdom, poles, stable)


@dataclass(frozen=True)
class TunedController:
    """Result of :func:`tune_controller`.

    Attributes
    ----------
    gains : PIDGains
        The tuned gains.
    controller : control.TransferFunction
        Their discretisation.
    target : float
        Requested 2 % settling time, s.
    metrics : LoopMetrics
        The achieved loop (its ``settling_time`` is within 5 % of ``target``).
    """

    gains: PIDGains
    controller: ct.TransferFunction
    target: float
    metrics: LoopMetrics


_MIN_DAMPING = 0.99  # "critically damped": every closed-loop pole (nearly) real
_PARAMS = {"PI": ("P", "I"), "PD": ("P", "D", "N"), "PID": ("P", "I", "D", "N")}


def _initial_gains(structure, plant, w):
    """Gains that put the loop's crossover near ``w`` rad/s (starting point of the search)."""
    mag = float(np.abs(plant(1j * w)))
    p = 1.0 / mag
    g = {"P": p, "I": p * w / 20, "D": p / w, "N": 8 * w}
    return np.log([g[k] for k in _PARAMS[structure]])


def _step_of(gains, gd_num, gd_den, dt, method, n):
    """Step response of the sampled loop and the smallest damping ratio of its poles (None if unstable)."""
    cn, cd = _pid_polys(gains, dt, method)
    on, od = np.polymul(cn, gd_num), np.polymul(cd, gd_den)
    den = np.polyadd(od, on)
    poles = np.roots(den)
    if np.any(np.abs(poles) >= 1 - 1e-9):
        return None, 0.0
    return signal.lfilter(on, den, np.ones(n)), _damping(poles, dt)[0]


def _gains_from(names, theta, dt):
    g = dict(zip(names, np.exp(np.clip(theta, -40.0, 15.0)).tolist(), strict=True))
    if "N" in g:
        g["N"] = min(g["N"], math.pi / dt)  # a filter beyond the Nyquist frequency filters nothing
    return PIDGains(**g)


def tune_controller(plant: ct.TransferFunction, dt: float, structure: str, settling_time_target: float,
                    method: str = "backward_euler") -> TunedController:
    """Gains of ``structure`` whose loop with ``plant`` settles, critically damped, in a given time.

    The step response of the sampled loop is fitted (least squares over
    three settling times) to that of a critically damped second-order system
    ``1 - (1 + ω t) e^{-ω t}``, with every closed-loop pole kept at a
    damping ratio >= 0.99 (critically damped, no oscillatory pair); ``ω``
    starts at ``5.834 / T_s`` and is rescaled until the loop's own 2 %
    settling time is ``T_s`` (within 1 %). The filter coefficient N is kept
    below the Nyquist frequency ``π / dt``.

    Parameters
    ----------
    plant : control.TransferFunction
        Continuous SISO plant (e.g. :func:`paper_plant`).
    dt : float
        Sample time, s, > 0.
    structure : {'PI', 'PD', 'PID'}
        Controller terms.
    settling_time_target : float
        2 % settling time, s, > 5 dt.
    method : str
        Discretisation of ``1/s`` (:data:`PID_METHODS`).

    Raises
    ------
    ValueError
        For bad arguments, or if no critically damped response of that
        structure reaches the target within 5 % (e.g. a PI on a plant with a
        pure integrator cannot settle faster than about ``11.7 / pole``).
    """
    _check_dt(dt)
    _check_method(method)
    if structure not in _PARAMS:
        raise ValueError(f"structure must be one of {tuple(_PARAMS)}, got {structure!r}")
    if not (math.isfinite(settling_time_target) and settling_time_target > 5 * dt):
        raise ValueError(f"settling_time_target must be a finite number > 5 dt = {5 * dt} s, "
                         f"got {settling_time_target!r}")
    gd = ct.c2d(plant, dt, method="zoh")
    gd_num, gd_den = np.asarray(gd.num[0][0], float), np.asarray(gd.den[0][0], float)
    names = _PARAMS[structure]
    n = int(round(3 * settling_time_target / dt))
    t = np.arange(n) * dt
    x_ts = critically_damped_settling_factor()
    w = x_ts / settling_time_target
    theta = _initial_gains(structure, plant, w)
    best = None
    for _ in range(8):
        y_ref = 1 - (1 + w * t) * np.exp(-w * t)

        def cost(th, y_ref=y_ref):
            y, zeta = _step_of(_gains_from(names, th, dt), gd_num, gd_den, dt, method, n)
            if y is None:
                return 1e6
            return float(np.sum((y - y_ref) ** 2) * dt) + max(0.0, _MIN_DAMPING - zeta)

        theta = optimize.minimize(cost, theta, method="Nelder-Mead",
                                  options={"xatol": 1e-4, "fatol": 1e-10, "maxiter": 1500}).x
        gains = _gains_from(names, theta, dt)
        y2, zeta = _step_of(gains, gd_num, gd_den, dt, method, 2 * n)
        ok = y2 is not None and zeta >= _MIN_DAMPING
        ts = settling_time(np.arange(2 * n) * dt, y2) if ok else math.inf
        err = ts / settling_time_target - 1 if math.isfinite(ts) else math.inf
        if best is None or abs(err) < abs(best[1]):
            best = (gains, err)
        if abs(err) < 0.01:
            break
        w *= min(max(1 + err, 0.5), 2.0)
    gains, err = best
    ctrl = pid_tf(gains, dt, method)
    metrics = loop_metrics(ctrl, plant, horizon=max(20 * settling_time_target, 10.0))
    reached = math.isfinite(metrics.settling_time) and metrics.damping >= _MIN_DAMPING
    if not (reached and abs(metrics.settling_time / settling_time_target - 1) <= 0.05):
        raise ValueError(
            f"settling_time_target = {settling_time_target} s is out of reach of a critically damped "
            f"{structure} on this plant (closest found: {metrics.settling_time:.3g} s)")
    return TunedController(gains, ctrl, float(settling_time_target), metrics)


UNIT_READINGS = {
    "degree (eq. 12's own unit in our reading)": 1.0,
    "rpm·s = 6°, plant in degrees (mixed: controller literal, plant ours)": RAD_PER_DEGREE / RAD_PER_RPM_S,
    "rad": RAD_PER_DEGREE,
    "rev": 1 / 360,
    "encoder count (4480 ppr)": 4480 / 360,
}
"""Units in which Table 4's controllers might read the position: the number of
that unit in one unit of eq. 12's output (a degree in our reading)."""


def unit_reading_study(method: str = "backward_euler") -> list[tuple]:
    """Table 4's loops when the controller reads the position in each unit of :data:`UNIT_READINGS`.

    The plant seen by the controller is eq. 12 times the factor (controller
    units per eq. 12 unit); only the factor matters, so the row with factor 1
    is the loop the paper designed, whatever eq. 12's unit is.

    Returns
    -------
    list of (reading, controller, settling time, overshoot %, damping)
        Table cells: the settling time (s) as :func:`settling_cell` shows it
        (a float, "unstable" or "not settled within 60 s"), the overshoot as
        :func:`overshoot_cell`, the damping "–" for an unstable loop.
    """
    rows = []
    motor = paper_motor()
    for reading, factor in UNIT_READINGS.items():
        plant = ct.tf([motor.gain * factor], [1.0, motor.pole, 0.0])
        for name, c in paper_controllers(method=method).items():
            rows.append((reading, name, *_loop_cells(c, plant)))
    return rows


def _loop_cells(controller, plant) -> tuple:
    """(settling cell, overshoot cell, damping cell) of one loop; see :func:`unit_reading_study`."""
    try:
        m = loop_metrics(controller, plant)
    except ValueError:
        return settling_cell(math.inf, stable=False), "–", "–"
    return settling_cell(m.settling_time), overshoot_cell(m.overshoot), m.damping


def settling_cell(settling_time: float, stable: bool = True, horizon: float = LOOP_HORIZON) -> float | str:
    """A settling time (s) as a table shows it: the number, "unstable", or "not settled within ``horizon`` s"."""
    if not stable:
        return "unstable"
    return float(settling_time) if math.isfinite(settling_time) else f"not settled within {horizon:g} s"


def overshoot_cell(overshoot: float, resolution: float = 1e-6) -> float:
    """An overshoot (%) for a table: values below ``resolution`` % (round-off of a monotone step) shown as 0."""
    return 0.0 if abs(overshoot) < resolution else float(overshoot)


@dataclass(frozen=True)
class UnitSystemCheck:
    """One consistent reading of eq. 11-12 and Table 4, against both checks the paper allows.

    Attributes
    ----------
    reading : str
        Speed unit of eq. 11 / position unit of eq. 12 and of Table 4's error.
    full_pwm_rpm : float
        Output-shaft speed of the linear model at 100 % PWM, rpm.
    free_speed_ratio : float
        ``full_pwm_rpm`` over Table 3's free speed (1 is consistent).
    settling_times : dict of str → float
        2 % settling time of each Table 4 loop, s (the paper: 1.5 s).
    """

    reading: str
    full_pwm_rpm: float
    free_speed_ratio: float
    settling_times: dict


def unit_system_checks(method: str = "backward_euler") -> tuple[UnitSystemCheck, UnitSystemCheck]:
    """The literal reading (rpm, rpm·s) and ours (°/s, degrees) against Table 3 and Table 4.

    In both the controller reads position in eq. 12's own unit, so the loops
    are the same numbers and settle identically; only the free speed tells
    the readings apart (chapter 3.3.1's check).
    """
    motor = paper_motor()
    free = PAPER.value("motor.free_speed_rpm")
    settling = {k: loop_metrics(c, paper_plant()).settling_time for k, c in paper_controllers(method=method).items()}
    out = []
    for reading, rpm_per_unit in (("rpm per PWM % → rpm·s (literal)", 1.0),
                                  ("°/s per PWM % → degrees (ours)", RAD_PER_DEGREE / RAD_PER_RPM_S)):
        full = 100.0 * motor.steady_speed_per_input * rpm_per_unit
        out.append(UnitSystemCheck(reading, full, full / free, dict(settling)))
    return tuple(out)


def method_study(dt: float = 0.01) -> list[tuple]:
    """Each discretisation of Table 4's PID and PD: (controller, method, filter pole, settling, damping).

    Table cells as in :func:`unit_reading_study`: the settling time (s) is
    "unstable" and the damping "–" for an unstable loop.
    """
    rows = []
    plant = paper_plant()
    for name in ("PID", "PD"):
        g = paper_gains()[name]
        for m in PID_METHODS:
            c = pid_tf(g, dt, m, allow_unstable=True)
            ts, _, damping = _loop_cells(c, plant)
            rows.append((name, m, filter_pole(g.N, dt, m), ts, damping))
    return rows


def paper_comparisons() -> list:
    """Every comparison chapters 3.3.2–3.3.3 make with the paper, computed by the package.

    Settling times and damping of Table 4's loops (§3.3.2) and the simulated
    Table 5 (§3.3.3: ITAE as a ratio to the PD's, since the paper's ITAE has
    no stated unit, and the relative error in %). The two-motor mismatch of
    §3.3.4 is :func:`cdpr.synchronisation.paper_comparisons`.
    """
    from .evaluation import evaluate_controllers

    plant = paper_plant()
    ctrls = paper_controllers()
    targets = dict(zip(("PID", "PI", "PD"), (1.5, 4.0, 1.5), strict=True))
    out = []
    for name, c in ctrls.items():
        m = loop_metrics(c, plant)
        i = PAPER.value("controllers.settling_times").index(targets[name])
        out.append(_settling_comparison(name, m.settling_time, i))
        out.append(compare("controllers.damping_ratio", m.damping, f"{name} loop: smallest damping ratio",
                           chapter="3.3.2"))
    perf = evaluate_controllers(ctrls, plant)
    out += [_itae_ratio_comparison(name, perf) for name in ("PID", "PI")]
    for name, p in perf.items():
        out.append(replace(compare(f"performance.{name}", p.relative_error,
                                   f"{name}: relative error ê, eq. 14 (simulated drive)", field="relative_error",
                                   chapter="3.3.3"), unit="%"))
    return out


def _itae_ratio_comparison(name, perf):
    """ITAE of ``name`` over the PD's: the paper's ITAE has no stated unit, so only ratios compare."""
    from .paper import Comparison

    paper = {k: PAPER.value(f"performance.{k}")["ITAE"] for k in (name, "PD")}
    return Comparison(f"{name}: ITAE / PD's ITAE (simulated drive)", paper[name] / paper["PD"],
                      perf[name].itae / perf["PD"].itae, "1 (ratio; ITAE's unit cancels)",
                      f"{PAPER['performance.PD'].source} (ratio of two entries)", "3.3.3")


def _settling_comparison(name, ours, index):
    from .paper import Comparison

    rep = PAPER["controllers.settling_times"]
    return Comparison(f"{name} loop: 2 % settling time", float(rep.value[index]), float(ours), "s",
                      rep.source, "3.3.2", paper_printed=rep.printed[index])
