"""Error metrics of eq. 13-14 and the pattern signal of Fig. 14 (paper §3.3.3, Table 5).

The pattern signal
------------------
The paper shows its pattern (Fig. 14) without numbers. Ours, 30 s at the
controller's rate, in the plant's position unit (degrees of the output
shaft, the reading of chapters 3.3.1-3.3.2); the default ``amplitude = 180``
is half a revolution of the drum, 157 mm of cable on its 50 mm radius, the
scale of the paper's 200 mm moves:

======  ============  =====================================================
from    to            segment
======  ============  =====================================================
0 s     2 s           rest at 0
2 s     12 s          one period of ``A sin(2π (t - 2) / 10 s)``
12 s    17 s          ramp 0 → A (constant speed A / 5 s)
17 s    22 s          ramp A → 0
22 s    26 s          step to A
26 s    30 s          step back to 0
======  ============  =====================================================
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import one_of, positive, real, real_array
from ..units import PAPER_DT
from .drive import DriveParams, simulate_drive

if TYPE_CHECKING:  # drive imports this module
    import control as ct

    from ..identification.motor_model import Motor
    from .drive import DriveParams

__all__ = [
    "PatternStudy",
    "pattern_signal",
    "itae",
    "relative_error",
    "evaluate_controllers",
    "ranking",
    "_PATTERN_SEGMENTS",
    "_PATTERN_AMPLITUDE",
]

_PATTERN_SEGMENTS = (
    ("rest", 0.0, 2.0),
    ("sine", 2.0, 12.0),
    ("ramp up", 12.0, 17.0),
    ("ramp down", 17.0, 22.0),
    ("step up", 22.0, 26.0),
    ("step down", 26.0, 30.0),
)
"""(kind, start s, end s) of each segment of :func:`pattern_signal` at ``duration_scale = 1``."""


@dataclass(frozen=True)
class PatternStudy:
    """The pattern and, once controllers have run on it, eq. 13 and eq. 14 for each (Table 5's counterpart).

    :func:`pattern_signal` fills the pattern, :func:`evaluate_controllers` the pattern and the figures;
    :func:`cdpr.report.paper_table5` the figures alone (the paper's pattern has no numbers).

    Attributes
    ----------
    t : ndarray
        Times, s, from 0 in steps of ``dt`` (empty without the pattern).
    r : ndarray
        Reference, plant position units (degrees).
    segments : tuple of (str, float, float)
        (kind, start s, end s) of each segment.
    amplitude : float
        A, plant position units (0 without the pattern).
    itae : dict of str → float
        Controller → ITAE, eq. 13, in the plant's position unit times s² (degree·s²); empty before any run.
    relative_error : dict of str → float
        Controller → relative error ê, eq. 14 (:func:`relative_error`), %.
    """

    t: np.ndarray = field(default_factory=lambda: np.zeros(0))
    r: np.ndarray = field(default_factory=lambda: np.zeros(0))
    segments: tuple = ()
    amplitude: float = 0.0
    itae: dict[str, float] = field(default_factory=dict)
    relative_error: dict[str, float] = field(default_factory=dict)

    def step_times(self) -> tuple[tuple[float, float, float, float], ...]:
        """(time s, level before, level after, end of segment s) of every step."""
        out, level = [], 0.0
        for kind, t0, t1 in self.segments:
            end = self.amplitude * _END_LEVEL[kind]
            if kind.startswith("step"):
                out.append((t0, level, end, t1))
            level = end
        return tuple(out)


_END_LEVEL = {"rest": 0.0, "sine": 0.0, "ramp up": 1.0, "ramp down": 0.0, "step up": 1.0, "step down": 0.0}


#: Default amplitude of the pattern and of the synchronisation step: half a revolution, degrees.
_PATTERN_AMPLITUDE = 180.0


def pattern_signal(dt: float = PAPER_DT, amplitude: float = _PATTERN_AMPLITUDE,
                   duration_scale: float = 1.0) -> PatternStudy:
    """The sine / ramp / step pattern of the module's table, counterpart of the paper's Fig. 14.

    Parameters
    ----------
    dt : float
        Sample time, s, > 0; the paper's 0.01 (:data:`cdpr.units.PAPER_DT`).
    amplitude : float
        A, plant position units (degrees), > 0.
    duration_scale : float
        Stretches every segment by this factor (> 0); 1 gives 30 s.

    Returns
    -------
    PatternStudy
        ``t``, ``r``, ``segments`` and ``amplitude``; no controller's figures yet.
    """
    dt, amplitude = positive("dt", dt, "s"), positive("amplitude", amplitude, "degrees")
    duration_scale = positive("duration_scale", duration_scale)
    segs = tuple((k, a * duration_scale, b * duration_scale) for k, a, b in _PATTERN_SEGMENTS)
    end = segs[-1][2]
    t = np.arange(int(round(end / dt)) + 1) * dt
    r = np.zeros_like(t)
    for kind, t0, t1 in segs:
        m = (t >= t0 - 1e-9 * dt) & (t < t1 - 1e-9 * dt)
        s = (t[m] - t0) / (t1 - t0)
        r[m] = {"rest": 0.0 * s, "sine": np.sin(2 * np.pi * s), "ramp up": s, "ramp down": 1 - s,
                "step up": 1.0 + 0 * s, "step down": 0.0 * s}[kind]
    r[-1] = r[-2]
    return PatternStudy(t, amplitude * r, segs, float(amplitude))


#: What eq. 14's error may be divided by (:func:`relative_error`): our reading first, the paper's printed form second.
_RELATIVE_ERROR_DIVISORS = ("reference", "output")


def _pair(y: ArrayLike, r: ArrayLike, name_y: str = "y") -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    y, r = real_array(name_y, y), real_array("r", r)
    if y.shape != r.shape:
        raise ValueError(f"{name_y} and r must have the same shape, got {y.shape} and {r.shape}")
    if y.size == 0:
        raise ValueError(f"{name_y} and r must not be empty")
    return y, r


def itae(t: ArrayLike, y: ArrayLike, r: ArrayLike) -> float:
    """Integral of time-weighted absolute error, eq. 13: ``∫ t |y - r| dt``.

    Trapezoidal rule on the samples; ``t`` is absolute time (the weight is
    ``t``, not ``t - t[0]``), as in the paper's equation.

    Parameters
    ----------
    t : array_like
        Times, s, increasing.
    y, r : array_like
        Output and reference, same unit (plant position units), same shape as ``t``.

    Returns
    -------
    float
        ITAE, position unit · s² (degree·s² for the book's plant).

    Examples
    --------
    A constant error of 1 over 0 ≤ t ≤ 2 s gives ∫ t dt = 2 (the trapezoidal rule is exact on a linear integrand):

    >>> import cdpr
    >>> cdpr.itae([0.0, 1.0, 2.0], [1.0, 1.0, 1.0], [0.0, 0.0, 0.0])
    2.0
    """
    y, r = _pair(y, r)
    t = real_array("t", t, unit="s")
    if t.shape != y.shape:
        raise ValueError(f"t must have the shape of y and r {y.shape}, got {t.shape}")
    if t.size < 2 or np.any(np.diff(t) <= 0):
        raise ValueError("t must hold at least 2 strictly increasing times")
    f = t * np.abs(y - r)
    return float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(t)))


def relative_error(y: ArrayLike, r: ArrayLike, floor: float = 0.01, divide_by: str = "reference") -> float:
    """Mean relative error of eq. 14 as we read it, percent: ``100/N Σ |(y - r) / r|``.

    Two choices here are ours, not the paper's (a reading of eq. 14):

    * *The divisor.* The paper's eq. 14 divides the error by the output
      y(k); we divide by the reference r(k) by default (the error relative to
      what was asked for, which does not depend on the controller being
      judged). ``divide_by="output"`` gives the paper's literal form,
      ``100/N Σ |(y - r) / y|``.
    * *Small divisors.* The divisor is zero (or crosses zero) on parts of any
      useful pattern, where the ratio is undefined or huge, and the paper
      does not say what it did there. We leave those samples out: the sum
      runs over the N samples whose divisor exceeds ``floor`` times its
      largest magnitude. ``floor = 0`` keeps every sample with a non-zero divisor.

    Parameters
    ----------
    y, r : array_like
        Output and reference, same shape and unit.
    floor : float
        Fraction of the divisor's largest magnitude below which samples are
        left out, in [0, 1).
    divide_by : {"reference", "output"}
        The divisor: r(k) (our reading, default) or y(k) (the paper's eq. 14 as printed).

    Raises
    ------
    ValueError
        For mismatched shapes, a ``floor`` or ``divide_by`` out of range, or if no sample is left.

    Examples
    --------
    Outputs 10 % above their references: 10 % relative to r, 0.1 / 1.1 = 9.09 % relative to y:

    >>> import cdpr
    >>> round(cdpr.relative_error([1.1, 2.2], [1.0, 2.0]), 6)
    10.0
    >>> round(cdpr.relative_error([1.1, 2.2], [1.0, 2.0], divide_by="output"), 4)
    9.0909
    """
    y, r = _pair(y, r)
    floor = real("floor", floor, lo=0.0, hi=1.0, hi_open=True)
    one_of("divide_by", divide_by, _RELATIVE_ERROR_DIVISORS)
    d = r if divide_by == "reference" else y
    keep = np.abs(d) > floor * np.max(np.abs(d))
    if not np.any(keep):
        raise ValueError(f"relative_error needs at least one sample with a non-zero divisor ({divide_by})")
    return float(100.0 * np.mean(np.abs((y[keep] - r[keep]) / d[keep])))


def evaluate_controllers(controllers: dict[str, ct.TransferFunction], plant: ct.LTI | Motor,
                         signal: PatternStudy | None = None, drive: DriveParams | None = None) -> PatternStudy:
    """Table 5's counterpart: each controller through the drive model on the pattern.

    Parameters
    ----------
    controllers : dict of str → control.TransferFunction
        Discrete controllers (e.g. :func:`cdpr.paper_controllers`).
    plant : control.TransferFunction or cdpr.identification.Motor
        Continuous position plant.
    signal : PatternStudy, optional
        The pattern (:func:`pattern_signal`); :func:`pattern_signal` at the controllers' dt by default.
    drive : cdpr.DriveParams, optional
        Defaults to ``DriveParams(dt)``: 100 % PWM saturation, the paper's 4480-ppr encoder.

    Returns
    -------
    PatternStudy
        The pattern with each controller's ``itae`` and ``relative_error``.
    """
    dt = float(next(iter(controllers.values())).dt)
    signal = pattern_signal(dt) if signal is None else signal
    drive = DriveParams(dt=dt) if drive is None else drive
    runs = {name: simulate_drive(c, plant, signal.t, signal.r, drive) for name, c in controllers.items()}
    return replace(signal, itae={k: itae(res.t, res.y, res.reference) for k, res in runs.items()},
                   relative_error={k: relative_error(res.y, res.reference) for k, res in runs.items()})


def ranking(performance: PatternStudy, metric: str = "itae") -> list[str]:
    """Controller names from best (smallest ``metric``) to worst.

    Parameters
    ----------
    performance : PatternStudy
        As :func:`evaluate_controllers` returns.
    metric : {"itae", "relative_error"}
        The figure to rank by.
    """
    one_of("metric", metric, ("itae", "relative_error"))
    figures: dict[str, float] = getattr(performance, metric)
    return sorted(figures, key=figures.__getitem__)
