"""Unit conversions, and the paper's sampling time and encoder resolution.

Every conversion of the package lives here, as a function named after what it
converts (``rpm_to_rad_s``), for scalars and arrays (a scalar in gives a float
out); degrees and radians are numpy's ``np.deg2rad`` and ``np.rad2deg``, a
revolution ``math.tau`` rad or 360°.

The paper's constants
---------------------
:data:`PAPER_DT` (eq. 10's sampling period T, 0.01 s) and :data:`PAPER_ENCODER_PPR`
(eq. 10's 4480 pulses per output revolution) are read once, here, from :data:`cdpr.PAPER`
(``identification.sample_time``, ``identification.encoder_ppr`` in ``data/paper.json``), and are the defaults of the
functions that need them instead of typed literals. They sit with the units
because they are the paper's units of time and angle of the drive: a sample
and an encoder count.
"""

from __future__ import annotations

import math
from typing import Any, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._validate import real_array
from .paper import PAPER

__all__ = [
    "PAPER_DT",
    "PAPER_ENCODER_PPR",
    "m_to_mm",
    "rpm_to_rad_s",
    "rad_s_to_rpm",
    "rpm_to_deg_s",
    "deg_s_to_rpm",
    "w_to_hp",
    "counts_to_rad",
    "counts_to_rpm",
]

_RAD_PER_S_PER_RPM = math.tau / 60.0  # rad/s in one rpm (also the angle in rad of the literal "rpm·s" unit)
_DEG_PER_S_PER_RPM = 360.0 / 60.0  # °/s in one rpm
_W_PER_HP = 745.6998715822702  # W in one mechanical horsepower (550 ft·lbf/s), the HP of the paper's Table 2
_MM_PER_M = 1e3  # the book shows lengths in mm, the package computes in m

#: Sampling period T of eq. 10 and of the controllers (s), from ``data/paper.json``.
PAPER_DT: float = float(PAPER.value("identification.sample_time"))
#: Encoder pulses per output revolution of eq. 10, from ``data/paper.json``.
PAPER_ENCODER_PPR: int = int(PAPER.value("identification.encoder_ppr"))


def _times(x: ArrayLike, factor: float) -> float | NDArray[np.float64]:
    """``x * factor`` as float (scalar ``x``) or ndarray."""
    y = np.asarray(x, dtype=float) * factor
    return float(y) if y.ndim == 0 else y


@overload
def m_to_mm(m: float) -> float: ...
@overload
def m_to_mm(m: NDArray[np.floating[Any]]) -> NDArray[np.float64]: ...
@overload
def m_to_mm(m: ArrayLike) -> float | NDArray[np.float64]: ...
def m_to_mm(m: ArrayLike) -> float | NDArray[np.float64]:
    """Metres to millimetres, how the book shows lengths and deviations.

    Parameters
    ----------
    m : float or array_like
        Length (m).

    Examples
    --------
    >>> m_to_mm(0.2)  # the paper's horizontal move
    200.0
    """
    return _times(m, _MM_PER_M)


@overload
def rpm_to_rad_s(rpm: float) -> float: ...
@overload
def rpm_to_rad_s(rpm: ArrayLike) -> float | NDArray[np.float64]: ...
def rpm_to_rad_s(rpm: ArrayLike) -> float | NDArray[np.float64]:
    """Revolutions per minute to rad/s.

    Parameters
    ----------
    rpm : float or array_like
        Speed (rpm).

    Examples
    --------
    >>> rpm_to_rad_s(60.0)  # one revolution per second
    6.283185307179586
    """
    return _times(rpm, _RAD_PER_S_PER_RPM)


@overload
def rad_s_to_rpm(rad_s: float) -> float: ...
@overload
def rad_s_to_rpm(rad_s: ArrayLike) -> float | NDArray[np.float64]: ...
def rad_s_to_rpm(rad_s: ArrayLike) -> float | NDArray[np.float64]:
    """rad/s to revolutions per minute.

    Parameters
    ----------
    rad_s : float or array_like
        Speed (rad/s).

    Examples
    --------
    >>> rad_s_to_rpm(2 * math.pi)
    60.0
    """
    return _times(rad_s, 1.0 / _RAD_PER_S_PER_RPM)


@overload
def rpm_to_deg_s(rpm: float) -> float: ...
@overload
def rpm_to_deg_s(rpm: ArrayLike) -> float | NDArray[np.float64]: ...
def rpm_to_deg_s(rpm: ArrayLike) -> float | NDArray[np.float64]:
    """Revolutions per minute to °/s (times 6).

    Parameters
    ----------
    rpm : float or array_like
        Speed (rpm).

    Examples
    --------
    >>> rpm_to_deg_s(150.0)  # Table 3's free speed
    900.0
    """
    return _times(rpm, _DEG_PER_S_PER_RPM)


@overload
def deg_s_to_rpm(deg_s: float) -> float: ...
@overload
def deg_s_to_rpm(deg_s: ArrayLike) -> float | NDArray[np.float64]: ...
def deg_s_to_rpm(deg_s: ArrayLike) -> float | NDArray[np.float64]:
    """°/s to revolutions per minute (divided by 6).

    Parameters
    ----------
    deg_s : float or array_like
        Speed (°/s).

    Examples
    --------
    >>> deg_s_to_rpm(889.0)
    148.16666666666666
    """
    return _times(deg_s, 1.0 / _DEG_PER_S_PER_RPM)


@overload
def w_to_hp(w: float) -> float: ...
@overload
def w_to_hp(w: ArrayLike) -> float | NDArray[np.float64]: ...
def w_to_hp(w: ArrayLike) -> float | NDArray[np.float64]:
    """Watts to mechanical horsepower.

    Parameters
    ----------
    w : float or array_like
        Power (W).

    Examples
    --------
    >>> round(w_to_hp(2.404), 6)  # Table 2's 0.003224 HP is 2.404 W
    0.003224
    """
    return _times(w, 1.0 / _W_PER_HP)


@overload
def counts_to_rad(counts: float, encoder_ppr: float = ...) -> float: ...
@overload
def counts_to_rad(counts: ArrayLike, encoder_ppr: float = ...) -> float | NDArray[np.float64]: ...
def counts_to_rad(counts: ArrayLike, encoder_ppr: float = PAPER_ENCODER_PPR) -> float | NDArray[np.float64]:
    """Encoder counts to the output-shaft angle they measure (rad).

    Parameters
    ----------
    counts : float or array_like
        Counts (real-valued allowed).
    encoder_ppr : float
        Counts per output revolution, > 0; the paper's 4480 (:data:`PAPER_ENCODER_PPR`).

    Examples
    --------
    >>> counts_to_rad(1120)  # a quarter of the paper's 4480
    1.5707963267948966
    """
    real_array("encoder_ppr", encoder_ppr, lo=0.0, lo_open=True, unit="counts per revolution")
    return _times(counts, math.tau / encoder_ppr)


def counts_to_rpm(counts: ArrayLike, encoder_ppr: float = PAPER_ENCODER_PPR,
                  dt: float = PAPER_DT) -> NDArray[np.float64]:
    """Eq. 10: encoder counts per sample to output speed (rpm).

    ω = counts / ppr · 60 / T.

    Parameters
    ----------
    counts : array_like
        Counts registered during one sample period.
    encoder_ppr : float
        Counts per output revolution, > 0; the paper's 4480 (:data:`PAPER_ENCODER_PPR`).
    dt : float
        T, the sample period (s), > 0; the paper's 0.01 (:data:`PAPER_DT`).

    Returns
    -------
    ndarray
        Speed (rpm), the shape of ``counts``.

    Examples
    --------
    One revolution (4480 counts) in 10 ms is 100 rev/s, 6000 rpm; one count
    is 60 / (4480 · 0.01) = 1.339 rpm:

    >>> float(counts_to_rpm(4480))
    6000.0
    >>> counts_to_rpm([1, 2])
    array([1.33928571, 2.67857143])
    """
    real_array("encoder_ppr", encoder_ppr, lo=0.0, lo_open=True, unit="counts per revolution")
    real_array("dt", dt, lo=0.0, lo_open=True, unit="s")
    return np.asarray(counts, dtype=float) / encoder_ppr * 60.0 / dt
