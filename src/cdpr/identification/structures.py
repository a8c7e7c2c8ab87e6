"""Model structures beyond the paper's one pole and no zero (chapter 3.3.1's "What does one pole cost?").

The paper fits one pole, no zero (eq. 11). To see what that choice costs, the same data are fitted with a dead
time added (gain·e^{-delay s}/(s + pole), :func:`cdpr.identify_first_order` with a ``max_delay``) and with two
real poles, by the same least squares and the same measurement models (:mod:`cdpr.identification`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import control
import numpy as np
from numpy.typing import ArrayLike, NDArray

from .fitting import (
    _DC_GAIN_UNIT,
    Parameter,
    _fit,
    _FitsData,
    _names_at,
    _series,
    fit_percent,
    identify_first_order,
)
from .measurement import _first_order_response, _is_encoder, _simulate_zoh

__all__ = ["SecondOrderModel", "identify_second_order"]


@dataclass(frozen=True)
class SecondOrderModel(_FitsData):
    """dc_gain·p1·p2/((s + p1)(s + p2)): two real poles, no zero.

    Attributes
    ----------
    dc_gain : float
        Steady output per unit input.
    pole, second_pole : float
        The slow (mechanical) and fast poles (1/s).
    fit_percent : float
        Fit on the identification data (%).
    dc_gain_std, pole_std, second_pole_std : float
        Standard errors from the Jacobian.
    dt : float
        Sample period (s).
    measurement : str
        As in :class:`FirstOrderModel`.
    at_bounds : tuple of str
        Names (of :meth:`parameters`) of the parameters the fit left on a bound of its search.
    simulated : ndarray or None
        The model's output (:meth:`simulate`) for an input it was shown with, when the caller attached it
        (``dataclasses.replace(model, simulated=model.simulate(u))``, as the identification explorer does).
    """

    dc_gain: float
    pole: float
    second_pole: float
    fit_percent: float
    dc_gain_std: float
    pole_std: float
    second_pole_std: float
    dt: float
    measurement: str = "encoder"
    at_bounds: tuple[str, ...] = ()
    simulated: np.ndarray | None = field(default=None, compare=False, repr=False)

    @property
    def tf(self) -> control.TransferFunction:
        """The model as a python-control transfer function."""
        p1, p2 = self.pole, self.second_pole
        return control.tf([self.dc_gain * p1 * p2], [1.0, p1 + p2, p1 * p2])

    def parameters(self) -> dict[str, Parameter]:
        """The identified parameters by name: ``"dc_gain"``, ``"pole"`` (slow, 1/s), ``"second_pole"`` (fast, 1/s)."""
        bound = self.at_bounds
        return {"dc_gain": Parameter("Steady gain", self.dc_gain, self.dc_gain_std, _DC_GAIN_UNIT, "dc_gain" in bound),
                "pole": Parameter("Slow pole", self.pole, self.pole_std, "1/s",
                                  "pole" in bound or self.pole * self.dt > 1),
                "second_pole": Parameter("Fast pole", self.second_pole, self.second_pole_std, "1/s",
                                         "second_pole" in bound or self.second_pole * self.dt > 1)}

    def __str__(self) -> str:
        """The model in one line: its poles (1/s) and steady gain."""
        return f"poles {self.pole:.3f} and {self.second_pole:.0f} 1/s, steady gain {self.dc_gain:.3f}"

    def simulate(self, u: ArrayLike) -> NDArray[np.float64]:
        """Sampled response to the held input samples ``u``, from rest.

        Parameters
        ----------
        u : array_like
            Input samples (unit of the data it was fitted on, e.g. PWM %), each held for :attr:`dt`.
        """
        return _two_pole_response(self.dc_gain, self.pole, self.second_pole, np.asarray(u, float), self.dt,
                                  self.measurement)



def _two_pole_response(dc_gain: float, pole: float, second_pole: float, u: NDArray[np.float64], dt: float,
                       measurement: str) -> NDArray[np.float64]:
    """Exact sampled response of dc_gain·p1·p2/((s + p1)(s + p2)) to a held input, from rest.

    By partial fractions, c/(s + p1) - c/(s + p2) with c = dc_gain·p1·p2/(p2 - p1): two exact first-order
    responses (a few array operations, no ``c2d``). Poles closer than 10⁻⁶ relative (where the difference
    would cancel) go through :func:`._simulate_zoh`.
    """
    mean = _is_encoder(measurement)
    p1, p2 = pole, second_pole
    if abs(p2 - p1) <= 1e-6 * max(p1, p2):
        return _simulate_zoh(control.tf([dc_gain * p1 * p2], [1.0, p1 + p2, p1 * p2]), u, dt, measurement)
    c = dc_gain * p1 * p2 / (p2 - p1)
    return _first_order_response(c, p1, 0.0, u, dt, mean) - _first_order_response(c, p2, 0.0, u, dt, mean)


def identify_second_order(t: ArrayLike, u: ArrayLike, y: ArrayLike, measurement: str = "encoder") -> SecondOrderModel:
    """Fit two real poles and no zero (the paper's procedure with 2 poles instead of 1).

    Errors are those of :func:`identify_first_order`; the fast pole is
    searched as a time constant, so it may run off to "invisible" (> 10⁴/T).

    Parameters
    ----------
    t, u, y, measurement
        As in :func:`identify_first_order`.
    """
    base = identify_first_order(t, u, y, measurement)
    T, u, y = _series(t, u, y)

    def simulate(x: Sequence[float] | NDArray[np.float64]) -> NDArray[np.float64]:
        k, p1, tau2 = x
        return _two_pole_response(k, p1, 1.0 / tau2, u, T, measurement)

    x, std, bound = _fit(lambda x: simulate(x) - y, [base.dc_gain, base.pole, 0.1 * T],
                         [-np.inf, 1e-6, 1e-4 * T], [np.inf, 10.0 / T, 10.0], y)
    k, p1, tau2 = x.tolist()
    fit = float(fit_percent(y, simulate(x)))
    return SecondOrderModel(k, p1, 1.0 / tau2, fit, float(std[0]), float(std[1]), float(std[2]) / tau2**2, T,
                            measurement, _names_at(("dc_gain", "pole", "second_pole"), bound))
