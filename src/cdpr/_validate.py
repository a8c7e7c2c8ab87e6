"""Argument checks shared by the sizing modules (:mod:`cdpr.sizing`, :mod:`cdpr.motor`, :mod:`cdpr.dynamics`)."""

from __future__ import annotations

import math

import numpy as np

__all__ = ['check_finite']


def check_finite(name: str, value, lo: float, hi: float = math.inf, *, lo_open: bool = True, unit: str = "") -> None:
    """Raise ValueError naming ``name``, its range and ``value`` unless ``value`` is a real number in the range.

    The range is ``(lo, hi]`` (``lo_open``) or ``[lo, hi]``; ``unit`` is quoted in the message.
    """
    ok = isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, (bool, np.bool_))
    ok = ok and math.isfinite(value) and (value > lo if lo_open else value >= lo) and value <= hi
    if not ok:
        rng = f"{'>' if lo_open else '>='} {lo}" + (f" and <= {hi}" if math.isfinite(hi) else "")
        raise ValueError(f"{name} must be a finite number {rng}{f' ({unit})' if unit else ''}, got {value!r}")
