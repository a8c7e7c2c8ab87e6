"""DC-motor identification from PWM step data (paper §3.3.1, eq. 9, 11, 12).

The paper steps the motor's PWM, turns quadrature-encoder counts per sample
into a speed (eq. 10), fits one pole and no zero with MATLAB's identification
toolbox, 17.18/(s + 1.933) with an 88.61 % fit (eq. 11), and multiplies by an
integrator to get the position model (eq. 12). This module does the same with
python-control and scipy.optimize, on a synthetic stand-in for the paper's
unpublished data (:mod:`cdpr.identification.synthetic`, ``data/step_response.csv``, read
by :mod:`cdpr.identification.stepdata`, which also holds eq. 10).

Units of eq. 11 (our reading)
-----------------------------
The paper gives eq. 11 no units. Read literally (rpm per PWM percent, as
eq. 10 suggests), its steady gain 17.18/1.933 = 8.89 would drive the 70:1
motor to 889 rpm at 100 % PWM, six times its 150 rpm free speed (Table 3).
Read as **degrees per second per PWM percent**, 100 % PWM gives 889 °/s =
148 rpm, 1 % under the free speed. Other readings (PWM as a 0-1 fraction,
rad/s, the motor side of the gearbox) miss by a factor 8 to 17
(:meth:`cdpr.identification.Motor.full_pwm_speed_readings`). We therefore fit the speed in °/s
(eq. 10's rpm times 6) against PWM in percent, and say so wherever the
numbers are shown; it is a reading, not something the paper states.

The fitting functions themselves are unit-agnostic: the gain comes out in
the unit of ``y`` per unit of ``u`` per second.

What a sample is
----------------
Each fitting function takes ``measurement``, one of :data:`MEASUREMENTS`
(``"encoder"``: each sample the mean over its period, as eq. 10 gives;
``"instantaneous"``): see :mod:`cdpr.identification.measurement`.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import cast

import control
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import least_squares

from .._validate import positive, real_array
from .measurement import _first_order_response, _is_encoder, _two_pole_response
from .motor_model import Motor

__all__ = [
    "fit_percent",
    "FitResult",
    "identify_first_order",
]


def fit_percent(y: ArrayLike, y_hat: ArrayLike) -> float | NDArray[np.float64]:
    """MATLAB ``compare``'s fit: 100 (1 - ‖y - ŷ‖ / ‖y - mean(y)‖), over the last axis.

    Parameters
    ----------
    y : array_like
        Measured output, not constant along the last axis.
    y_hat : array_like
        Simulated output, broadcastable to ``y``.

    Returns
    -------
    float or ndarray
        The fit in percent (100 is perfect; it can be negative).

    Examples
    --------
    Around the mean 2 of y = [1, 3], the estimate [1.5, 2.5] leaves half the deviation's norm, a fit of 50 %:

    >>> import cdpr
    >>> float(cdpr.fit_percent([1.0, 3.0], [1.5, 2.5]))
    50.0
    """
    y, y_hat = np.broadcast_arrays(real_array("y", y), real_array("y_hat", y_hat))
    spread = np.linalg.norm(y - y.mean(axis=-1, keepdims=True), axis=-1)
    if np.any(spread == 0):
        raise ValueError("y must not be constant along its last axis (the fit is undefined)")
    fit = 100.0 * (1.0 - np.linalg.norm(y - y_hat, axis=-1) / spread)
    return float(fit) if np.ndim(fit) == 0 else fit


def _series(t: ArrayLike, u: ArrayLike, y: ArrayLike) -> tuple[float, NDArray[np.float64], NDArray[np.float64]]:
    """``t, u, y`` as float arrays, checked to be one uniformly sampled step experiment."""
    t, u, y = real_array("t", t), real_array("u", u), real_array("y", y)
    if not (t.ndim == 1 and t.shape == u.shape == y.shape and t.size >= 10):
        raise ValueError(f"t, u and y must be 1-D of the same length >= 10, got shapes {t.shape}, {u.shape}, "
                         f"{y.shape}")
    dt = np.diff(t)
    if not (dt[0] > 0 and np.allclose(dt, dt[0], rtol=1e-6, atol=1e-12)):
        raise ValueError("t must increase uniformly (a constant sample time > 0 s)")
    if np.all(u == 0):
        raise ValueError("u must contain at least one step: it is 0 throughout (the system starts at rest, so a "
                         "constant non-zero u is a step at sample 0 and is accepted)")
    return float(dt[0]), u, y


def _initial_guess(t: NDArray[np.float64], u: NDArray[np.float64], y: NDArray[np.float64]) -> tuple[float, float]:
    """Steady gain from the last quarter of each level; pole from the 63 % time of the biggest step.

    The rest before the first sample counts as a level (input 0, output 0).
    """
    edges = np.r_[0, 0, np.flatnonzero(np.diff(u)) + 1, u.size]
    level_list, final_list = [0.0], [0.0]
    for a, b in zip(edges[1:-1], edges[2:], strict=True):
        level_list.append(u[a])
        final_list.append(y[a + 3 * (b - a) // 4: b].mean())
    levels, finals = np.array(level_list), np.array(final_list)
    dc = float(levels @ finals / (levels @ levels))
    k = int(np.argmax(np.abs(np.diff(levels)))) + 1
    start, stop = edges[k], edges[k + 1]
    target = finals[k - 1] + 0.632 * (finals[k] - finals[k - 1])
    past = (y[start:stop] - target) * np.sign(finals[k] - finals[k - 1]) >= 0
    t63 = (np.argmax(past) + 1) * (t[1] - t[0]) if past.any() else t[stop - 1] - t[start]
    pole = 1.0 / max(t63, t[1] - t[0])
    return dc * pole, pole


def _fit(residual: Callable[[NDArray[np.float64]], NDArray[np.float64]], x0: Sequence[float], lower: Sequence[float],
         upper: Sequence[float], y: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64],
                                                                  NDArray[np.bool_]]:
    """least_squares around ``residual``; the solution, its standard errors and which of it lies on a bound
    (``least_squares``' own ``active_mask``)."""
    sol = least_squares(residual, x0, bounds=(lower, upper), x_scale="jac")
    dof = max(y.size - sol.x.size, 1)
    jac = cast("NDArray[np.float64]", sol.jac)  # dense: no jac_sparsity and the default "2-point" jacobian
    cov = np.linalg.pinv(jac.T @ jac) * (2 * sol.cost / dof)
    return sol.x, np.sqrt(np.diag(cov)), np.asarray(sol.active_mask) != 0


#: One identified parameter, as a model's ``_rows`` gives it: label, value, standard error (in its unit), unit, and
#: whether the fit left it at a limit (a bound of its search, or a pole faster than 1/T the samples cannot resolve).
_Row = tuple[str, float, float, str, bool]


def _determined(row: _Row) -> bool:
    """Whether the data determine the parameter of ``row``: not at a limit, and a standard error below its size."""
    _, value, std, _, at_limit = row
    return not at_limit and std < abs(value)


#: Units of the identified parameters when ``y`` is a speed in °/s and ``u`` a PWM in %, as in the whole book.
_GAIN_UNIT, _DC_GAIN_UNIT = "°/s per PWM % per s", "°/s per PWM %"


#: The ``kind`` of a model's ``to_json`` document.
_MODEL_KIND = "cdpr identified motor model"
#: The parameters a simpler model leaves out → that model.
_SIMPLER = {"second_pole": "first-order", "delay": "first-order"}


@dataclass(frozen=True)
class FitResult(Motor):
    """A model identified from sampled step data: eq. 11's ``gain·e^{-delay s}/(s + pole)`` (order 1, the dead time
    optional) or that times a fast pole, ``gain/(s + pole) · second_pole/(s + second_pole)`` (order 2: two real poles,
    no zero, steady gain ``dc_gain = gain / pole``).

    A :class:`cdpr.identification.Motor` (eq. 11, with its ``tf``, eq. 12's ``position_tf``,
    ``dc_gain``, ``time_constant``, ``full_pwm_speed_rpm``) that also records
    the fit; the drive (:func:`cdpr.simulate_drive`) takes it as a plant (its ``position_tf``, a dead time left out).
    Its parameters by name (:attr:`values`, :attr:`standard_errors`, :attr:`labels`, :attr:`units`,
    :attr:`determined`) are ``"gain"``, ``"pole"`` and, when fitted, ``"delay"`` for order 1; ``"dc_gain"``,
    ``"pole"`` and ``"second_pole"`` for order 2.

    Attributes
    ----------
    gain : float
        Numerator of the slow pole (unit of y per unit of u per second).
    pole : float
        The (slow, mechanical) pole (1/s).
    fit_percent : float
        MATLAB-style fit on the data it was identified from (%).
    standard_errors : dict of str → float
        Parameter name → its standard error from the Jacobian at the optimum, in its unit; optimistic when the
        residuals are correlated (they are, with a load disturbance).
    dt : float
        Sample period of the data (s).
    measurement : str
        The measurement model it was fitted with, one of :data:`MEASUREMENTS`
        (``"encoder"``: each sample the mean over its period).
    at_bounds : tuple of str
        Names (of :attr:`values`) of the parameters the fit left on a bound of its search.
    delay : float or None
        Dead time (s) when it was fitted (:func:`identify_first_order` with a ``max_delay``); None otherwise.
    second_pole : float or None
        The fast pole (1/s) of order 2 (:func:`identify_second_order`); None for order 1.
    simulated : ndarray or None
        The model's output (:meth:`simulate`) for an input it was shown with, when the caller attached it
        (``dataclasses.replace(model, simulated=model.simulate(u))``, as the identification explorer does).

    Examples
    --------
    Eq. 11 as printed, 17.18/(s + 1.933): steady gain 17.18 / 1.933 = 8.888,
    so 100 % PWM gives 888.8 °/s = 148.1 rpm in our reading (÷ 6):

    >>> errors = {"gain": 0.0, "pole": 0.0}
    >>> m = FitResult(gain=17.18, pole=1.933, fit_percent=88.61,
    ...               standard_errors=errors, dt=0.01)
    >>> rpm = m.full_pwm_speed_rpm
    >>> m.order, round(m.dc_gain, 3), round(m.time_constant, 3), round(rpm, 1)
    (1, 8.888, 0.517, 148.1)
    """

    fit_percent: float
    standard_errors: dict[str, float]
    dt: float
    measurement: str = "encoder"
    at_bounds: tuple[str, ...] = ()
    delay: float | None = None
    second_pole: float | None = None
    simulated: np.ndarray | None = field(default=None, compare=False, repr=False)

    @property
    def order(self) -> int:
        """1 (one pole, eq. 11's structure) or 2 (two real poles)."""
        return 1 if self.second_pole is None else 2

    @property
    def tf(self) -> control.TransferFunction:
        """Speed (°/s) per input (PWM %): ``gain / (s + pole)`` (eq. 11), times ``p2 / (s + p2)`` for order 2; a
        dead time left out."""
        p2 = self.second_pole
        if p2 is None:
            return super().tf
        return control.tf([self.gain * p2], [1.0, self.pole + p2, self.pole * p2], inputs="PWM %",
                          outputs="speed (°/s)")

    @property
    def position_tf(self) -> control.TransferFunction:
        """Position (degrees) per input (PWM %): :attr:`tf` times an integrator (eq. 12's form)."""
        if self.second_pole is None:
            return super().position_tf
        tf = self.tf
        return control.tf(tf.num[0][0], [*tf.den[0][0], 0.0], inputs="PWM %", outputs="angle (°)")

    def _rows(self) -> dict[str, _Row]:
        """The identified parameters by name (see the class docstring) as (label, value, standard error, unit, at
        a limit)."""
        e, bound, p2 = self.standard_errors, self.at_bounds, self.second_pole
        pole_at = "pole" in bound or self.pole * self.dt > 1
        if p2 is not None:
            return {"dc_gain": ("Steady gain", self.dc_gain, e["dc_gain"], _DC_GAIN_UNIT, "dc_gain" in bound),
                    "pole": ("Slow pole", self.pole, e["pole"], "1/s", pole_at),
                    "second_pole": ("Fast pole", p2, e["second_pole"], "1/s",
                                    "second_pole" in bound or p2 * self.dt > 1)}
        out = {"gain": ("Gain (eq. 11 numerator)", self.gain, e["gain"], _GAIN_UNIT, "gain" in bound),
               "pole": ("Pole", self.pole, e["pole"], "1/s", pole_at)}
        if self.delay is not None:
            out["delay"] = ("Dead time", self.delay, e["delay"], "s", "delay" in bound)
        return out

    @property
    def labels(self) -> dict[str, str]:
        """Parameter name → what it is, for a table ("Pole", "Dead time", ...); the names in the model's order."""
        return {name: row[0] for name, row in self._rows().items()}

    @property
    def values(self) -> dict[str, float]:
        """Parameter name → its fitted value, in its unit (:attr:`units`)."""
        return {name: row[1] for name, row in self._rows().items()}

    @property
    def units(self) -> dict[str, str]:
        """Parameter name → its unit when the model was fitted to a speed in °/s against a PWM in % (the book's
        data); "1/s" and "s" whatever the data."""
        return {name: row[3] for name, row in self._rows().items()}

    @property
    def determined(self) -> dict[str, bool]:
        """Parameter name → whether the data determine it: the fit did not run to a bound of its search (e.g. a
        dead time of 0, a fast pole at 10⁴/T), it is no pole beyond what the samples resolve (faster than 1/T), and
        its standard error is below its size."""
        return {name: _determined(row) for name, row in self._rows().items()}

    def __str__(self) -> str:
        """The model in one line: ``K = 17.18, p = 1.933 1/s`` (and the dead time, if any, in ms), or its poles
        (1/s) and steady gain."""
        if self.second_pole is not None:
            return f"poles {self.pole:.3f} and {self.second_pole:.0f} 1/s, steady gain {self.dc_gain:.3f}"
        text = f"K = {self.gain:.2f}, p = {self.pole:.3f} 1/s"
        return text + (f", delay {self.delay * 1e3:.1f} ms" if self.delay else "")

    def simulate(self, u: ArrayLike) -> NDArray[np.float64]:
        """Sampled response to the held input samples ``u``, from rest.

        Parameters
        ----------
        u : array_like
            Input samples (unit of the data it was fitted on, e.g. PWM %), each held for :attr:`dt`.
        """
        u = np.asarray(u, float)
        if self.second_pole is not None:
            return _two_pole_response(self.dc_gain, self.pole, self.second_pole, u, self.dt, self.measurement)
        return _first_order_response(self.gain, self.pole, self.delay or 0.0, u, self.dt,
                                     _is_encoder(self.measurement))

    def fit_on(self, u: ArrayLike, y: ArrayLike) -> float:
        """Fit (%) of this model on other data, e.g. the validation experiment.

        Parameters
        ----------
        u, y : array_like
            Input and measured output samples of that data, at :attr:`dt`.
        """
        return float(fit_percent(y, self.simulate(u)))

    def warnings(self) -> tuple[str, ...]:
        """One sentence for each parameter the data do not determine (:attr:`determined`), recommending
        the simpler model where there is one.

        Returns
        -------
        tuple of str
            Empty when every parameter is determined, e.g. "the data do not determine the fast pole: the
            first-order model is enough".

        Examples
        --------
        A dead time of 1e-15 s ± 1e-3 s is not determined:

        >>> errors = {"gain": 0.1, "pole": 0.01, "delay": 1e-3}
        >>> m = FitResult(12.0, 3.0, 99.0, errors, 0.01, delay=1e-15)
        >>> m.warnings()
        ('the data do not determine the dead time: the first-order model is enough',)
        """
        out = []
        for name, row in self._rows().items():
            if _determined(row):
                continue
            advice = (f"the {_SIMPLER[name]} model is enough" if name in _SIMPLER else
                      "record a longer step or one with less noise")
            out.append(f"the data do not determine the {row[0].lower()}: {advice}")
        return tuple(out)

    def to_json(self, name: str, source: str) -> str:
        """The model as JSON: velocity transfer function (°/s per PWM %), parameters, fit and provenance.

        Its transfer function leaves a dead time out; the parameters keep it.

        Parameters
        ----------
        name : str
            The model structure's name as the explorer lists it ("first order", ...).
        source : str
            Where the data came from (a file name, "shipped synthetic data").

        Returns
        -------
        str
            The document :func:`cdpr.identification.plant_from_json` reads.
        """
        tf = self.tf
        params = {key: {"value": float(value), "standard_error": float(std), "unit": unit}
                  for key, (_, value, std, unit, _) in self._rows().items()}
        doc = {"kind": _MODEL_KIND, "model": name, "description": str(self), "measurement": self.measurement,
               "velocity_tf": {"num": [float(c) for c in np.ravel(tf.num[0][0])],
                               "den": [float(c) for c in np.ravel(tf.den[0][0])],
                               "input": "PWM %", "output": "speed (°/s)"},
               "parameters": params, "fit_percent": float(self.fit_percent), "sample_time_s": float(self.dt),
               "data": source}
        return json.dumps(doc, indent=1, ensure_ascii=False)


def _refuse_falling_gain(gain: float) -> None:
    """A motor model's gain is > 0 (:class:`Motor`); say what a negative fit means instead of failing there."""
    if not gain > 0:
        raise ValueError(f"the fitted gain is {gain:.4g} (it must be > 0): the output falls when the input rises; "
                         "check the encoder's counting direction or the sign of y, or of u")


def identify_first_order(t: ArrayLike, u: ArrayLike, y: ArrayLike, measurement: str = "encoder",
                         max_delay: float | None = None) -> FitResult:
    """Fit gain/(s + pole) to a step experiment, as the paper's eq. 11 (or, with ``max_delay``, with a dead time).

    Each candidate is simulated from rest with the input held between samples
    inside ``scipy.optimize.least_squares``, starting from the steady gain and
    63 % time read off the data. The simulation is the exact zero-order-hold
    solution, equal (the tests check it) to ``control.forced_response`` of
    ``control.c2d(tf, T)``, or, for the encoder model, of the c2d position
    model differenced over each sample.

    Parameters
    ----------
    t : array_like
        Uniform sample times (s).
    u : array_like
        Input held from each sample to the next (e.g. PWM %), not 0 throughout;
        the system is at rest before ``t[0]``, so ``u`` may step at sample 0.
    y : array_like
        Measured output at each sample (e.g. speed in °/s).
    measurement : {"encoder", "instantaneous"}
        ``"encoder"`` (default): each ``y`` is the mean over the sample period
        ending at it, as eq. 10 gives from counted pulses; ``"instantaneous"``:
        the value at that instant, as a general-purpose tool assumes. Fitting
        with the wrong one biases the pole by about pole·T/2.
    max_delay : float, optional
        None (default): no dead time, the paper's structure. A number, s, > 0: also fit a dead time,
        gain·e^{-delay s}/(s + pole), bounded by it (chapter 3.3.1's richer structures), starting from the fit
        without one.

    Returns
    -------
    FitResult
        Order 1: the fitted gain and pole (and ``delay`` with ``max_delay``, else None), their standard errors and the
        fit.

    Raises
    ------
    ValueError
        If ``measurement`` is not one of :data:`MEASUREMENTS`, the series are
        not 1-D, finite, of one length >= 10 and uniformly sampled, or ``u`` is 0 throughout.

    Examples
    --------
    Instantaneous samples of 12/(s + 3), computed by python-control, give back
    the gain and pole:

    >>> import control
    >>> t = np.arange(300) * 0.01
    >>> u = np.where(t < 1.5, 50.0, 20.0)
    >>> plant = control.c2d(control.tf([12.0], [1.0, 3.0]), 0.01)
    >>> y = control.forced_response(plant, t, u).outputs
    >>> m = identify_first_order(t, u, y, measurement="instantaneous")
    >>> round(m.gain, 6), round(m.pole, 6), round(m.fit_percent, 3)
    (12.0, 3.0, 100.0)
    """
    if max_delay is not None:
        return _with_dead_time(t, u, y, measurement, positive("max_delay", max_delay, "s"))
    mean = _is_encoder(measurement)
    T, u, y = _series(t, u, y)
    x0 = _initial_guess(np.asarray(t, float), u, y)

    def simulate(x: Sequence[float] | NDArray[np.float64]) -> NDArray[np.float64]:
        return _first_order_response(x[0], x[1], 0.0, u, T, mean)

    (gain, pole), std, bound = _fit(lambda x: simulate(x) - y, x0, [-np.inf, 1e-6], [np.inf, 10.0 / T], y)
    _refuse_falling_gain(gain)
    fit = float(fit_percent(y, simulate([gain, pole])))
    return FitResult(float(gain), float(pole), fit, {"gain": float(std[0]), "pole": float(std[1])}, T, measurement,
                     _names_at(("gain", "pole"), bound))


def _with_dead_time(t: ArrayLike, u: ArrayLike, y: ArrayLike, measurement: str, max_delay: float) -> FitResult:
    """Fit gain·e^{-delay s}/(s + pole), the dead time bounded by ``max_delay`` (s), from the fit without one."""
    base = identify_first_order(t, u, y, measurement)
    T, u, y = _series(t, u, y)
    mean = _is_encoder(measurement)

    def simulate(x: Sequence[float] | NDArray[np.float64]) -> NDArray[np.float64]:
        return _first_order_response(x[0], x[1], x[2], u, T, mean)

    x, std, bound = _fit(lambda x: simulate(x) - y, [base.gain, base.pole, 0.25 * T],
                         [-np.inf, 1e-6, 0.0], [np.inf, 10.0 / T, max_delay], y)
    _refuse_falling_gain(x[0])
    fit = float(fit_percent(y, simulate(x)))
    x, std = x.tolist(), std.tolist()
    return FitResult(x[0], x[1], fit, {"gain": std[0], "pole": std[1], "delay": std[2]}, T, measurement,
                     _names_at(("gain", "pole", "delay"), bound), delay=x[2])


def _names_at(names: Sequence[str], at_bound: NDArray[np.bool_]) -> tuple[str, ...]:
    """The ``names`` whose ``at_bound`` is set."""
    return tuple(n for n, b in zip(names, at_bound, strict=True) if b)
