"""Unit conversions, and the paper's sampling time, encoder resolution and gear ratio.

Every conversion factor of the package lives here, named after what it
converts: ``RAD_PER_S_PER_RPM`` is the number of rad/s in one rpm, so
``speed_rad_s = speed_rpm * RAD_PER_S_PER_RPM``. The functions do the same
for arrays (a scalar in gives a float out).

The paper's constants
---------------------
:data:`PAPER_DT` (eq. 10's sampling period T, 0.01 s), :data:`PAPER_ENCODER_PPR`
(eq. 10's 4480 pulses per output revolution) and :data:`PAPER_GEAR_RATIO`
(Table 3's 70:1) are read once, here, from :data:`cdpr.PAPER`
(``identification.sample_time``, ``identification.encoder_ppr``,
``motor.gear_ratio`` in ``data/paper.json``), and are the defaults of the
functions that need them instead of typed literals. They sit with the units
because they are the paper's units of time and angle of the drive: a sample
and an encoder count.
"""

from __future__ import annotations

import math
from typing import overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._validate import real_array
from .paper import PAPER

__all__ = [
    "RAD_PER_DEGREE",
    "RAD_PER_REV",
    "DEGREES_PER_REV",
    "RAD_PER_S_PER_RPM",
    "DEG_PER_S_PER_RPM",
    "W_PER_HP",
    "PAPER_DT",
    "PAPER_ENCODER_PPR",
    "PAPER_GEAR_RATIO",
    "rpm_to_rad_s",
    "rad_s_to_rpm",
    "rpm_to_deg_s",
    "deg_s_to_rpm",
    "rad_to_deg",
    "w_to_hp",
    "counts_to_rad",
    "rad_to_counts",
    "counts_to_rpm",
]

#: Radians in one degree, π/180.
RAD_PER_DEGREE = math.pi / 180.0
#: Radians in one revolution, 2π.
RAD_PER_REV = 2.0 * math.pi
#: Degrees in one revolution.
DEGREES_PER_REV = 360.0
#: rad/s in one rpm, 2π/60 (also the angle in rad of the paper's literal "rpm·s" position unit).
RAD_PER_S_PER_RPM = RAD_PER_REV / 60.0
#: °/s in one rpm, 360/60 = 6.
DEG_PER_S_PER_RPM = DEGREES_PER_REV / 60.0
#: Watts in one mechanical horsepower (550 ft·lbf/s), the HP of the paper's Table 2.
W_PER_HP = 745.6998715822702

#: Sampling period T of eq. 10 and of the controllers (s), from ``data/paper.json``.
PAPER_DT: float = float(PAPER.value("identification.sample_time"))
#: Encoder pulses per output revolution of eq. 10, from ``data/paper.json``.
PAPER_ENCODER_PPR: int = int(PAPER.value("identification.encoder_ppr"))
#: Gear ratio of the motor of Table 3 (motor turns per output turn), from ``data/paper.json``.
PAPER_GEAR_RATIO: int = int(PAPER.value("motor.gear_ratio"))


def _times(x: ArrayLike, factor: float) -> float | NDArray[np.float64]:
    """``x * factor`` as float (scalar ``x``) or ndarray."""
    y = np.asarray(x, dtype=float) * factor
    return float(y) if y.ndim == 0 else y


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
    return _times(rpm, RAD_PER_S_PER_RPM)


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
    return _times(rad_s, 1.0 / RAD_PER_S_PER_RPM)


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
    return _times(rpm, DEG_PER_S_PER_RPM)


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
    return _times(deg_s, 1.0 / DEG_PER_S_PER_RPM)


@overload
def rad_to_deg(rad: float) -> float: ...
@overload
def rad_to_deg(rad: ArrayLike) -> float | NDArray[np.float64]: ...
def rad_to_deg(rad: ArrayLike) -> float | NDArray[np.float64]:
    """Radians to degrees.

    Parameters
    ----------
    rad : float or array_like
        Angle (rad).

    Examples
    --------
    >>> rad_to_deg(math.pi / 2)
    90.0
    """
    return _times(rad, 1.0 / RAD_PER_DEGREE)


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
    return _times(w, 1.0 / W_PER_HP)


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
    return _times(counts, RAD_PER_REV / encoder_ppr)


@overload
def rad_to_counts(rad: float, encoder_ppr: float = ...) -> float: ...
@overload
def rad_to_counts(rad: ArrayLike, encoder_ppr: float = ...) -> float | NDArray[np.float64]: ...
def rad_to_counts(rad: ArrayLike, encoder_ppr: float = PAPER_ENCODER_PPR) -> float | NDArray[np.float64]:
    """Output-shaft angle (rad) to encoder counts (real-valued, not rounded).

    Parameters
    ----------
    rad : float or array_like
        Angle (rad).
    encoder_ppr : float
        Counts per output revolution, > 0; the paper's 4480 (:data:`PAPER_ENCODER_PPR`).

    Examples
    --------
    >>> rad_to_counts(math.pi, encoder_ppr=4480)
    2240.0
    """
    real_array("encoder_ppr", encoder_ppr, lo=0.0, lo_open=True, unit="counts per revolution")
    return _times(rad, encoder_ppr / RAD_PER_REV)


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
