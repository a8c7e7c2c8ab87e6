"""Two motors, one PD: how far apart in time do they move? (paper §3.3.4, Fig. 15)

The paper runs its PD on both drives and reports the largest time gap
on steps, 0.2 s. Two real motors differ; the paper does not say by how much,
so we *assume* a spread (:func:`synchronisation_study`'s defaults): the second motor has a 10 %
lower gain, a 10 % faster pole and twice the dead band of the first
(0.3 % and 0.6 % PWM), picked to give a gap of the paper's size: the
comparison is labelled "calibrated to the paper" and says nothing about the
paper's motors. :func:`spread_study` scales that spread to show how the
gap depends on it, and finds the scale that gives a chosen gap (e.g. the
paper's 0.2 s).

Time gap (our definition)
-------------------------
For a step from ``a`` to ``b`` at ``t0``, let ``t_i(f)`` be the first time
motor ``i`` crosses ``a + f (b - a)``. The gap is
``max_f |t_1(f) - t_2(f)|`` over ``f = 0.1, 0.2, ..., 0.9``: the largest
gap between the two reaching the same fraction of the step.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import control as ct
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq

from .._validate import positive, real, real_array
from ..identification.motor_model import Motor, paper_motor
from .drive import DriveParams, simulate_drive
from .evaluation import _PATTERN_AMPLITUDE, PatternStudy, pattern_signal
from .pid import paper_controllers

__all__ = [
    "SyncResult",
    "synchronisation_study",
    "spread_study",
]

_GAP_FRACTIONS = tuple(np.round(np.arange(0.1, 0.95, 0.1), 10))
"""Fractions of a step at which the two motors' crossing times are compared."""


def _motor_pair(gain_ratio: float = 0.9, pole_ratio: float = 1.1, dead_bands: Sequence[float] = (0.3, 0.6),
                drive: DriveParams | None = None) -> tuple[tuple[Motor, Motor], tuple[DriveParams, DriveParams]]:
    """The two motors and drives of the experiment: the paper's motor and a second one off by the given ratios.

    Parameters
    ----------
    gain_ratio, pole_ratio : float
        Second motor's velocity gain and pole over the paper's (eq. 11), > 0.
    dead_bands : (float, float)
        Dead band of each drive, PWM %, ≥ 0.
    drive : DriveParams, optional
        Both drives but their dead bands; ``DriveParams()`` by default (the paper's 0.01 s and 4480-ppr encoder,
        100 % saturation).

    Returns
    -------
    tuple
        ``(motors, drives)``, each a pair.
    """
    gain_ratio, pole_ratio = positive("gain_ratio", gain_ratio), positive("pole_ratio", pole_ratio)
    bands = real_array("dead_bands", dead_bands, lo=0.0, unit="PWM %")
    if bands.shape != (2,):
        raise ValueError(f"dead_bands must be two finite numbers >= 0 (PWM %), got {dead_bands!r}")
    drive = DriveParams() if drive is None else drive
    m1 = paper_motor()
    m2 = Motor(m1.gain * gain_ratio, m1.pole * pole_ratio)
    d1, d2 = (replace(drive, dead_band=float(d)) for d in bands)
    return (m1, m2), (d1, d2)


def _scaled_spread(scale: float) -> tuple[float, float, tuple[float, float]]:
    """:func:`synchronisation_study`'s default spread times ``scale`` (>= 0; 0: identical motors).

    Second motor's gain ``1 - 0.1 scale`` and pole ``1 + 0.1 scale`` times
    the first's; dead bands 0.3 % and ``0.3 (1 + scale)`` % PWM.

    Parameters
    ----------
    scale : float
        Spread scale in [0, 10) (below 10 the second gain stays positive).

    Returns
    -------
    tuple
        ``(gain_ratio, pole_ratio, dead_bands)``.
    """
    scale = real("scale", scale, lo=0.0, hi=10.0, hi_open=True)
    return 1 - 0.1 * scale, 1 + 0.1 * scale, (0.3, 0.3 * (1 + scale))


def _crossing_times(t: ArrayLike, y: ArrayLike, levels: ArrayLike, start: float = 0.0,
                   rising: bool = True) -> NDArray[np.float64]:
    """First time after ``start`` at which ``y`` reaches each of ``levels`` (linear interpolation), s.

    Parameters
    ----------
    t, y : array_like
        Times (s) and signal, 1-D, same shape.
    levels : float or array_like
        Levels to reach, unit of ``y``.
    start : float
        Only crossings at or after this time (s) count.
    rising : bool
        True: upward crossings; False: downward.

    Returns
    -------
    ndarray
        One time per level, s; ``inf`` for a level never reached.
    """
    t, y = real_array("t", t, unit="s"), real_array("y", y)
    start = real("start", start, unit="s")
    if t.shape != y.shape or t.ndim != 1:
        raise ValueError(f"t and y must be 1-D of the same shape, got {t.shape} and {y.shape}")
    sign = 1.0 if rising else -1.0
    m = t >= start
    tt, yy = t[m], sign * y[m]
    out = []
    for lev in np.atleast_1d(np.asarray(levels, dtype=float)) * sign:
        above = np.nonzero(yy >= lev)[0]
        if above.size == 0:
            out.append(math.inf)
        elif above[0] == 0:
            out.append(float(tt[0]))
        else:
            k = above[0]
            out.append(float(tt[k - 1] + (lev - yy[k - 1]) / (yy[k] - yy[k - 1]) * (tt[k] - tt[k - 1])))
    return np.asarray(out)


def _step_crossings(t: ArrayLike, y1: ArrayLike, y2: ArrayLike, t_step: float, before: float, after: float,
                    fractions: Sequence[float] = _GAP_FRACTIONS) -> NDArray[np.float64]:
    """When each of two responses first reaches each of ``fractions`` of a step, s: shape (2, len(fractions)).

    Arguments as in :func:`_time_gap`; ``inf`` for a fraction never reached.
    """
    t_step, before, after = real("t_step", t_step, unit="s"), real("before", before), real("after", after)
    if after == before:
        raise ValueError("after must differ from before (a step needs a height)")
    levels = before + np.asarray(fractions, dtype=float) * (after - before)
    rising = after > before
    return np.stack([_crossing_times(t, y, levels, t_step, rising) for y in (y1, y2)])


def _time_gap(t: ArrayLike, y1: ArrayLike, y2: ArrayLike, t_step: float, before: float, after: float,
                  fractions: Sequence[float] = _GAP_FRACTIONS) -> float:
    """Largest gap, s, between two responses reaching the same fractions of a step (module docstring).

    ``inf`` if one of them never reaches a fraction the other reaches.

    Parameters
    ----------
    t : array_like
        Times, s, 1-D.
    y1, y2 : array_like
        The two responses, shape of ``t``.
    t_step : float
        Time of the step, s.
    before, after : float
        Levels before and after the step (different).
    fractions : sequence of float
        Fractions of the step compared; ``_GAP_FRACTIONS`` by default.

    Examples
    --------
    Two ramps 0.3 s apart reach every fraction 0.3 s apart:

    >>> t = np.linspace(0.0, 3.0, 301)
    >>> early, late = np.clip(t, 0, 1), np.clip(t - 0.3, 0, 1)
    >>> round(_time_gap(t, early, late, 0.0, 0.0, 1.0), 6)
    0.3
    """
    c1, c2 = _step_crossings(t, y1, y2, t_step, before, after, fractions)
    both = np.isfinite(c1) & np.isfinite(c2)
    if np.any(np.isfinite(c1) != np.isfinite(c2)):
        return math.inf
    return float(np.max(np.abs(c1[both] - c2[both]))) if np.any(both) else math.inf




@dataclass(frozen=True)
class SyncResult:
    """Two drives under one controller on a step and, unless left out, on the pattern
    (:func:`synchronisation_study`); with :func:`spread_study`, the step gap against the scale of their spread.

    Attributes
    ----------
    motors : (Motor, Motor)
        The two eq. 11 motors: the paper's (motor 1, left drum) and the second (right drum).
    drives : (DriveParams, DriveParams)
        Their drives (sampling, saturation, encoder, dead band), at one sample time.
    step_t, step_reference, step_y1, step_y2 : ndarray
        The step experiment: s, degrees, degrees, degrees.
    step_gap : float
        Time gap on that step, s (the module's *Time gap*).
    fractions : ndarray
        The fractions of the step at which the motors are compared: 0.1, 0.2, ..., 0.9.
    step_crossings : ndarray, shape (2, len(fractions))
        When motor 1 (row 0) and motor 2 (row 1) first reach each fraction of the step, s (``inf``: never);
        ``step_gap`` is the largest difference of the two rows.
    pattern : PatternStudy or None
        The pattern used; None for a study without it (``pattern=False``), as are the pattern fields below.
    pattern_y1, pattern_y2 : ndarray or None
        Both positions on the pattern, degrees.
    pattern_step_gaps : tuple of float or None
        Time gap on each step of the pattern, s.
    max_position_gap : float or None
        Largest ``|y1 - y2|`` over the pattern, degrees.
    scales : ndarray, shape (k,)
        :func:`spread_study`'s spread scales (1: the default spread); empty from :func:`synchronisation_study`.
    amplitudes : ndarray, shape (m,)
        :func:`spread_study`'s step heights, degrees.
    gaps : ndarray, shape (m, k)
        :func:`spread_study`'s time gaps, s.
    target : float or None
        The gap asked of :func:`spread_study`, s (None: none asked).
    target_scale : float or None
        The spread scale at which a step of the study's step height has the gap ``target``.
    """

    motors: tuple[Motor, Motor]
    drives: tuple[DriveParams, DriveParams]
    step_t: np.ndarray
    step_reference: np.ndarray
    step_y1: np.ndarray
    step_y2: np.ndarray
    step_gap: float
    fractions: np.ndarray
    step_crossings: np.ndarray
    pattern: PatternStudy | None = None
    pattern_y1: np.ndarray | None = None
    pattern_y2: np.ndarray | None = None
    pattern_step_gaps: tuple | None = None
    max_position_gap: float | None = None
    scales: np.ndarray = field(default_factory=lambda: np.zeros(0))
    amplitudes: np.ndarray = field(default_factory=lambda: np.zeros(0))
    gaps: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    target: float | None = None
    target_scale: float | None = None

    @property
    def gain_spread_percent(self) -> float:
        """Second motor's velocity gain below the first's, % of the first's."""
        return 100.0 * (1.0 - self.motors[1].gain / self.motors[0].gain)

    @property
    def pole_spread_percent(self) -> float:
        """Second motor's pole above the first's, % of the first's."""
        return 100.0 * (self.motors[1].pole / self.motors[0].pole - 1.0)

    @property
    def dead_band_ratio(self) -> float:
        """Second drive's dead band over the first's (the first's > 0)."""
        return self.drives[1].dead_band / self.drives[0].dead_band


def _pair_step(controller: ct.TransferFunction, motors: tuple[Motor, Motor], drives: tuple[DriveParams, DriveParams],
               amplitude: float, step_duration: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Times (s), the step at 0.5 s (degrees) and both positions (degrees) of the pair under ``controller``."""
    amplitude = positive("amplitude", amplitude, "degrees")
    step_duration = real("step_duration", step_duration, lo=1.0, lo_open=True, unit="s")
    dt = drives[0].dt
    t = np.arange(int(round(step_duration / dt)) + 1) * dt
    r = np.where(t >= 0.5 - 1e-9, amplitude, 0.0)
    y1, y2 = (simulate_drive(controller, m, t, r, d).y for m, d in zip(motors, drives, strict=True))
    return t, r, y1, y2


def synchronisation_study(controller: ct.TransferFunction | None = None, gain_ratio: float = 0.9,
                          pole_ratio: float = 1.1, dead_bands: Sequence[float] = (0.3, 0.6),
                          drive: DriveParams | None = None, amplitude: float = _PATTERN_AMPLITUDE,
                          step_duration: float = 5.0, pattern: bool = True) -> SyncResult:
    """Run the same controller on two drives for a step at 0.5 s and (``pattern``) for the pattern.

    The second motor's gain and pole are the paper's (eq. 11) times ``gain_ratio`` and ``pole_ratio``, its dead band
    ``dead_bands[1]`` (the module's assumed spread by default).

    Parameters
    ----------
    controller : control.TransferFunction, optional
        Discrete controller; defaults to Table 4's PD (backward Euler, 0.01 s).
    gain_ratio, pole_ratio : float
        Second motor's velocity gain and pole over the paper's, > 0.
    dead_bands : (float, float)
        Dead band of each drive, PWM %, ≥ 0.
    drive : DriveParams, optional
        Both drives but their dead bands; ``DriveParams()`` by default (the paper's 0.01 s and 4480-ppr encoder,
        100 % saturation).
    amplitude : float
        Step height and pattern amplitude, degrees, > 0 (half a revolution by default).
    step_duration : float
        Length of the step experiment, s, > 1 (the step is at 0.5 s).
    pattern : bool
        Also run the pattern (:func:`cdpr.control.pattern_signal`); False: the step alone, its gap the
        paper's §3.3.4 figure (the pattern fields are then None).

    Returns
    -------
    SyncResult
    """
    controller = paper_controllers()["PD"] if controller is None else controller
    motors, drives = _motor_pair(gain_ratio, pole_ratio, dead_bands, drive)
    t, r, y1, y2 = _pair_step(controller, motors, drives, amplitude, step_duration)
    crossings = _step_crossings(t, y1, y2, 0.5, 0.0, amplitude)
    step = (motors, drives, t, r, y1, y2, _time_gap(t, y1, y2, 0.5, 0.0, amplitude), np.asarray(_GAP_FRACTIONS),
            crossings)
    if not pattern:
        return SyncResult(*step)
    pat = pattern_signal(drives[0].dt, amplitude)
    ps = [simulate_drive(controller, m, pat.t, pat.r, d).y for m, d in zip(motors, drives, strict=True)]
    gaps = tuple(_time_gap(pat.t, ps[0], ps[1], t0, a, b) for t0, a, b, _ in pat.step_times())
    return SyncResult(*step, pat, ps[0], ps[1], gaps, float(np.max(np.abs(ps[0] - ps[1]))))


def _step_gap(controller: ct.TransferFunction | None, scale: float, amplitude: float) -> float:
    """The step gap (s) of :func:`_scaled_spread` at ``scale`` under ``controller`` for a step of ``amplitude``."""
    return synchronisation_study(controller, *_scaled_spread(scale), amplitude=amplitude, pattern=False).step_gap


def spread_study(scales: ArrayLike | None = None, amplitudes: Sequence[float] = (_PATTERN_AMPLITUDE,),
                 controller: ct.TransferFunction | None = None, target: float | None = None,
                 target_amplitude: float = _PATTERN_AMPLITUDE, max_scale: float = 5.0) -> SyncResult:
    """The step gap of Table 4's PD (or ``controller``) for each spread scale and step height, and the scale
    that gives the gap ``target``.

    Scale 1 is :func:`synchronisation_study`'s default spread; at ``scale`` the second motor's gain is
    ``1 - 0.1 scale`` and its pole ``1 + 0.1 scale`` times the first's, the dead bands 0.3 % and
    ``0.3 (1 + scale)`` % PWM. The scale for the target is the root of ``gap(scale) - target`` on
    [0, ``max_scale``] by Brent's method.

    Parameters
    ----------
    scales : array_like, optional
        Spread scales in [0, 10); default 0, 0.25, ..., 3.
    amplitudes : sequence of float
        Step heights, degrees, > 0.
    controller : control.TransferFunction, optional
        Defaults to Table 4's PD.
    target : float, optional
        A gap to reach, s, > 0 (e.g. the paper's 0.2 s); None: no search.
    target_amplitude : float
        Step height (degrees, > 0) at which the target is sought.
    max_scale : float
        Largest scale searched for the target, in (0, 10).

    Returns
    -------
    SyncResult
        The default pair's step of ``target_amplitude`` (no pattern), with ``scales``, ``amplitudes``, ``gaps``,
        ``target`` and ``target_scale``.

    Raises
    ------
    ValueError
        For bad arguments, or if ``target`` is not reached within ``max_scale``.
    """
    scales = np.linspace(0.0, 3.0, 13) if scales is None else real_array("scales", scales, lo=0.0)
    amps = real_array("amplitudes", amplitudes, lo=0.0, lo_open=True, unit="degrees")
    target_amplitude = positive("target_amplitude", target_amplitude, "degrees")
    max_scale = real("max_scale", max_scale, lo=0.0, hi=10.0, lo_open=True, hi_open=True)
    found = None
    if target is not None:
        target = positive("target", target, "s")

        def excess(s: float) -> float:
            return _step_gap(controller, s, target_amplitude) - target

        if not excess(max_scale) > 0:
            raise ValueError(f"target = {target} s is not reached with a spread scale up to max_scale = {max_scale}")
        found = float(brentq(excess, 0.0, max_scale, xtol=1e-3))
    gaps = np.array([[_step_gap(controller, float(s), float(a)) for s in scales] for a in amps])
    base = synchronisation_study(controller, amplitude=target_amplitude, pattern=False)
    return replace(base, scales=scales, amplitudes=amps, gaps=gaps, target=target, target_scale=found)
