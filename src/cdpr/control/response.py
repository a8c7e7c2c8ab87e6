"""The response of a discrete transfer function to input samples: the controller's output for an error, a loop's
step (the tuning explorer's PWM plot and diverging step).

``scipy.signal.lfilter`` runs the difference equation of the transfer function's coefficients, a hundred times
faster than ``control.forced_response`` on a few hundred samples (what a redraw can afford).
"""

from __future__ import annotations

import control as ct
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.signal import lfilter

__all__ = ["discrete_response"]


def discrete_response(system: ct.TransferFunction, u: ArrayLike) -> NDArray[np.float64]:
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
    >>> discrete_response(ct.tf([2.0], [1.0], 0.01), [1.0, 0.5]).tolist()
    [2.0, 1.0]
    """
    if not isinstance(system, ct.TransferFunction) or not system.issiso() or not ct.isdtime(system, strict=True):
        raise ValueError(f"system must be a discrete SISO control.TransferFunction, got {system!r}")
    num, den = np.atleast_1d(np.asarray(system.num[0][0], float)), np.atleast_1d(np.asarray(system.den[0][0], float))
    if num.size > den.size:
        raise ValueError("system must be causal (numerator degree <= denominator degree)")
    return np.asarray(lfilter(np.r_[np.zeros(den.size - num.size), num], den, np.asarray(u, dtype=float)), float)
