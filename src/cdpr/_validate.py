"""The package's one argument validator: every public constructor and function checks its inputs here.

A wrong *type* raises :class:`TypeError` naming the parameter and the type given; a wrong *value* raises
:class:`ValueError` naming the parameter, the allowed range and the value given. Real numbers are Python or
numpy ints and floats, never bools (``True`` is not a length); strings, ``None`` and complex numbers are type
errors; NaN and infinities are value errors.

>>> real("mass", 2)
2.0
>>> real("mass", -1.0, lo=0.0, lo_open=True, unit="kg")
Traceback (most recent call last):
...
ValueError: mass must be a finite number > 0 (kg), got -1.0
>>> real("mass", "a")
Traceback (most recent call last):
...
TypeError: mass must be a real number, got 'a' (str)
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Collection
from typing import TypeGuard

import numpy as np
from numpy.typing import NDArray

__all__ = ["real", "positive", "non_negative", "integer", "one_of", "real_array", "range_text"]


def _is_real(value: object) -> TypeGuard[numbers.Real]:
    # The exact-type test first: it is ten times faster than the ABC check, and load_torques_at_lengths
    # runs in a simulation's inner loop.
    return type(value) in (float, int) or (isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_)))


def range_text(lo: float = -math.inf, hi: float = math.inf, *, lo_open: bool = False, hi_open: bool = False,
               unit: str = "") -> str:
    """The allowed range as a message writes it: ``"> 0 (m)"``, ``"in [0, 1]"``, ``"finite"``."""
    unit_text = f" ({unit})" if unit else ""
    if math.isfinite(lo) and math.isfinite(hi):
        return f"in {'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}{unit_text}"
    if math.isfinite(lo):
        return f"{'>' if lo_open else '>='} {lo:g}{unit_text}"
    if math.isfinite(hi):
        return f"{'<' if hi_open else '<='} {hi:g}{unit_text}"
    return f"finite{unit_text}"


def _must_be(noun: str, lo: float, hi: float, lo_open: bool, hi_open: bool, unit: str) -> str:
    """``noun`` and the allowed range: ``"a finite number > 0 (m)"``, ``"a finite number (m)"``."""
    allowed = range_text(lo, hi, lo_open=lo_open, hi_open=hi_open, unit=unit)
    return noun + allowed.removeprefix("finite") if allowed.startswith("finite") else f"{noun} {allowed}"


def real(name: str, value: object, *, lo: float = -math.inf, hi: float = math.inf, lo_open: bool = False,
         hi_open: bool = False, unit: str = "", allow_inf: bool = False) -> float:
    """``value`` as a float, checked to be a finite real number in the range.

    Parameters
    ----------
    name : str
        The parameter's name, as the caller spells it (quoted in the message).
    value : object
        What the caller was given.
    lo, hi : float
        Bounds of the allowed range (infinite: no bound).
    lo_open, hi_open : bool
        Whether each bound is excluded.
    unit : str
        The unit, quoted in the message.
    allow_inf : bool
        Accept the infinities the range allows (a quantity whose ``inf`` means something: "not settled").

    Returns
    -------
    float

    Raises
    ------
    TypeError
        If ``value`` is not a real number (a bool, a string, None, a complex number).
    ValueError
        If it is NaN, infinite or outside the range.
    """
    if not _is_real(value):
        raise TypeError(f"{name} must be a real number, got {value!r} ({type(value).__name__})")
    x = float(value)
    inside = ((allow_inf and not math.isnan(x)) or math.isfinite(x)) and (x > lo if lo_open else x >= lo) and (
        x < hi if hi_open else x <= hi)
    if not inside:
        noun = "a number (inf allowed)" if allow_inf else "a finite number"
        raise ValueError(f"{name} must be {_must_be(noun, lo, hi, lo_open, hi_open, unit)}, got {value!r}")
    return x


def positive(name: str, value: object, unit: str = "") -> float:
    """``value`` as a float, checked to be finite and > 0 (see :func:`real`).

    Parameters
    ----------
    name : str
        The parameter's name.
    value : object
        What the caller was given.
    unit : str
        The unit, quoted in the message.

    Returns
    -------
    float
    """
    return real(name, value, lo=0.0, lo_open=True, unit=unit)


def non_negative(name: str, value: object, unit: str = "") -> float:
    """``value`` as a float, checked to be finite and >= 0 (see :func:`real`).

    Parameters
    ----------
    name : str
        The parameter's name.
    value : object
        What the caller was given.
    unit : str
        The unit, quoted in the message.

    Returns
    -------
    float
    """
    return real(name, value, lo=0.0, unit=unit)


def integer(name: str, value: object, *, lo: int | None = None, hi: int | None = None) -> int:
    """``value`` as an int, checked to be an integer (Python or numpy, not bool) in ``[lo, hi]``.

    Parameters
    ----------
    name : str
        The parameter's name.
    value : object
        What the caller was given.
    lo, hi : int, optional
        Inclusive bounds.

    Returns
    -------
    int

    Raises
    ------
    TypeError
        If ``value`` is not an integer (floats too: ``3.0`` is refused).
    ValueError
        If it is outside the range.
    """
    if not isinstance(value, numbers.Integral) or isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be an integer, got {value!r} ({type(value).__name__})")
    n = int(value)
    if (lo is not None and n < lo) or (hi is not None and n > hi):
        allowed = range_text(-math.inf if lo is None else lo, math.inf if hi is None else hi)
        raise ValueError(f"{name} must be an integer {allowed}, got {value!r}")
    return n


def one_of(name: str, value: object, choices: Collection[object]) -> object:
    """``value``, checked to be one of ``choices`` (a ValueError lists them).

    Parameters
    ----------
    name : str
        The parameter's name.
    value : object
        What the caller was given.
    choices : collection
        The allowed values.

    Returns
    -------
    object
        ``value`` itself.

    Raises
    ------
    TypeError
        If ``value`` is unhashable or of another type than every choice.
    ValueError
        If it is not one of the choices.
    """
    kinds = {type(c) for c in choices}
    if kinds and not any(isinstance(value, k) for k in kinds):
        raise TypeError(f"{name} must be one of {', '.join(map(repr, choices))}, got {value!r} "
                        f"({type(value).__name__})")
    if value not in choices:
        raise ValueError(f"{name} must be one of {', '.join(map(repr, choices))}, got {value!r}")
    return value


def real_array(name: str, value: object, *, lo: float = -math.inf, hi: float = math.inf, lo_open: bool = False,
               unit: str = "") -> NDArray[np.float64]:
    """``value`` as a float array, every element checked as :func:`real` checks a number.

    Parameters
    ----------
    name : str
        The parameter's name.
    value : array_like
        What the caller was given (a number or an array of numbers).
    lo, hi : float
        Bounds of the allowed range.
    lo_open : bool
        Whether ``lo`` is excluded.
    unit : str
        The unit, quoted in the message.

    Returns
    -------
    numpy.ndarray

    Raises
    ------
    TypeError
        If ``value`` holds something other than real numbers (bools included).
    ValueError
        If an element is NaN, infinite or outside the range (the message gives the first such).
    """
    arr = np.asarray(value)
    if arr.dtype.kind not in "iuf":
        raise TypeError(f"{name} must be real numbers, got an array of {arr.dtype} ({type(value).__name__})")
    arr = arr.astype(float)
    bad = ~np.isfinite(arr) | ((arr <= lo) if lo_open else (arr < lo)) | (arr > hi)
    if bad.any():
        first = arr.flat[int(np.flatnonzero(bad)[0])]
        noun = "finite numbers" if arr.ndim else "a finite number"
        shown = value if type(value) in (int, float) else float(first)
        raise ValueError(f"{name} must be {_must_be(noun, lo, hi, lo_open, False, unit)}, got {shown!r}")
    return arr
