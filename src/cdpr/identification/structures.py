"""Model structures beyond the paper's one pole and no zero (chapter 3.3.1's "What does one pole cost?").

The paper fits one pole, no zero (eq. 11). To see what that choice costs, the same data are fitted with a dead
time added (gain·e^{-delay s}/(s + pole), :func:`cdpr.identify_first_order` with a ``max_delay``) and with two
real poles, by the same least squares and the same measurement models (:mod:`cdpr.identification`).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .fitting import FitResult, _fit, _names_at, _refuse_falling_gain, _series, fit_percent, identify_first_order
from .measurement import _two_pole_response

__all__ = ["identify_second_order"]


def identify_second_order(t: ArrayLike, u: ArrayLike, y: ArrayLike, measurement: str = "encoder") -> FitResult:
    """Fit two real poles and no zero (the paper's procedure with 2 poles instead of 1).

    Errors are those of :func:`identify_first_order`; the fast pole is
    searched as a time constant, so it may run off to "invisible" (> 10⁴/T).

    Parameters
    ----------
    t, u, y, measurement
        As in :func:`identify_first_order`.

    Returns
    -------
    FitResult
        Order 2: the slow pole's numerator ``gain`` (the steady gain times the slow pole), the ``pole``, the
        ``second_pole``, the standard errors of ``"dc_gain"``, ``"pole"`` and ``"second_pole"``, and the fit.
    """
    base = identify_first_order(t, u, y, measurement)
    T, u, y = _series(t, u, y)

    def simulate(x: Sequence[float] | NDArray[np.float64]) -> NDArray[np.float64]:
        k, p1, tau2 = x
        return _two_pole_response(k, p1, 1.0 / tau2, u, T, measurement)

    x, std, bound = _fit(lambda x: simulate(x) - y, [base.dc_gain, base.pole, 0.1 * T],
                         [-np.inf, 1e-6, 1e-4 * T], [np.inf, 10.0 / T, 10.0], y)
    k, p1, tau2 = x.tolist()
    _refuse_falling_gain(k)
    fit = float(fit_percent(y, simulate(x)))
    errors = {"dc_gain": float(std[0]), "pole": float(std[1]), "second_pole": float(std[2]) / tau2**2}
    return FitResult(k * p1, p1, fit, errors, T, measurement, _names_at(("dc_gain", "pole", "second_pole"), bound),
                     second_pole=1.0 / tau2)
