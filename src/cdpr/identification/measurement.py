"""What a sample of the step data is, and the sampled response of a model to a held input (§3.3.1).

The measurement model
---------------------
Each fitting function takes ``measurement``, one of :data:`MEASUREMENTS`:

* ``"encoder"`` (default): each sample is the *mean* speed over the sample
  period ending at it, which is what eq. 10's counts per period are; the
  model is simulated as eq. 12's angle, differenced over each period.
* ``"instantaneous"``: each sample is the speed at that instant, as a
  general-purpose tool (MATLAB's, presumably the paper's) assumes.

Fitting one model to the other's data behaves like a half-sample lag: the
pole comes out biased by about ``pole·T/2`` (the encoder model on
instantaneous samples of 30/(s + 4) at 10 ms gives a pole 2 % high).

The input is held from each sample to the next and the system is at rest
before the first sample, so a step at sample 0 (``u`` non-zero from the
start) is a step like any other.

Both are simulated exactly: the input is held between samples (a
zero-order hold), and python-control's ``c2d`` / ``forced_response`` give the
same numbers (the tests check it).
"""

from __future__ import annotations

import math

import control
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.signal import lfilter

from .._validate import one_of, positive

__all__ = ["MEASUREMENTS"]

#: The measurement models the fitting functions accept (see the module docstring).
MEASUREMENTS = ("encoder", "instantaneous")


def _is_encoder(measurement: object) -> bool:
    """True for the encoder model (mean over the sample period), False for instantaneous samples; a
    ``measurement`` not in :data:`MEASUREMENTS` is refused."""
    return one_of("measurement", measurement, MEASUREMENTS) == "encoder"


def _integrated(tf: control.TransferFunction) -> control.TransferFunction:
    """``tf`` times an integrator ``1/s`` (the speed model to the angle model, eq. 9)."""
    return tf * control.tf([1.0], [1.0, 0.0])


def _simulate_zoh(tf: control.TransferFunction, u: ArrayLike, dt: float,
                 measurement: str = "instantaneous") -> NDArray[np.float64]:
    """Response of a continuous ``tf`` to samples of ``u`` held between samples, from rest.

    Discretises with ``control.c2d(tf, dt, 'zoh')`` and filters;
    equal to ``control.forced_response`` of that discrete system.

    Parameters
    ----------
    tf : control.TransferFunction
        Continuous-time, single input and output.
    u : array_like
        Input samples, each held for ``dt`` (s).
    dt : float
        Sample period (s), > 0.
    measurement : {"instantaneous", "encoder"}
        ``"instantaneous"`` (default): the output at each sample;
        ``"encoder"``: its mean over the sample period ending at each sample
        (what counting encoder pulses measures, eq. 10), the difference of the
        sampled integral (eq. 12's model) divided by T.

    Returns
    -------
    ndarray
        The sampled output, one per sample of ``u``.

    Examples
    --------
    A unit step into 1/(s + 1) sampled every 0.5 s: 1 - e^{-t}, i.e. 0,
    1 - e^{-0.5} = 0.393, 1 - e^{-1} = 0.632:

    >>> _simulate_zoh(control.tf([1.0], [1.0, 1.0]), [1.0, 1.0, 1.0], 0.5)
    array([0.        , 0.39346934, 0.63212056])
    """
    dt = positive("dt", dt, "s")
    if _is_encoder(measurement):
        angle = _simulate_zoh(_integrated(tf), u, dt)
        return np.diff(angle, prepend=angle[0]) / dt
    sysd = control.c2d(tf, dt, "zoh")
    num, den = sysd.num[0][0], sysd.den[0][0]
    num = np.concatenate([np.zeros(den.size - num.size), num])
    return lfilter(num / den[0], den / den[0], np.asarray(u, float))


def _first_order_response(gain: float, pole: float, delay: float, u: NDArray[np.float64], dt: float,
                          mean: bool) -> NDArray[np.float64]:
    """Exact sampled response of gain·e^{-delay s}/(s + pole) to a held input, from rest.

    The delayed input changes once inside each period, a fraction ``frac``
    into it; the sub-interval solutions of the first-order ODE are exact.
    With ``mean`` the output is averaged over the period ending at each sample.
    """
    T = dt
    a, dc = math.exp(-pole * T), gain / pole
    n, frac = divmod(delay / T, 1.0)
    early, late = math.exp(-pole * frac * T), math.exp(-pole * (1.0 - frac) * T)
    padded = np.concatenate([np.zeros(int(n) + 1), u])[: u.size + 1]
    old, new = padded[:-1], padded[1:]
    start = lfilter([0.0, 1.0], [1.0, -a], dc * ((late - a) * old + (1.0 - late) * new))
    if not mean:
        return start
    mid = dc * old + (start - dc * old) * early
    area = (dc * old * frac * T + (start - dc * old) * (1.0 - early) / pole
            + dc * new * (1.0 - frac) * T + (mid - dc * new) * (1.0 - late) / pole)
    return np.concatenate([[0.0], area[:-1] / T])


def _two_pole_response(dc_gain: float, pole: float, second_pole: float, u: NDArray[np.float64], dt: float,
                       measurement: str) -> NDArray[np.float64]:
    """Exact sampled response of dc_gain·p1·p2/((s + p1)(s + p2)) to a held input, from rest.

    By partial fractions, c/(s + p1) - c/(s + p2) with c = dc_gain·p1·p2/(p2 - p1): two exact first-order
    responses (a few array operations, no ``c2d``). Poles closer than 10⁻⁶ relative (where the difference
    would cancel) go through :func:`_simulate_zoh`.
    """
    mean = _is_encoder(measurement)
    p1, p2 = pole, second_pole
    if abs(p2 - p1) <= 1e-6 * max(p1, p2):
        return _simulate_zoh(control.tf([dc_gain * p1 * p2], [1.0, p1 + p2, p1 * p2]), u, dt, measurement)
    c = dc_gain * p1 * p2 / (p2 - p1)
    return _first_order_response(c, p1, 0.0, u, dt, mean) - _first_order_response(c, p2, 0.0, u, dt, mean)
