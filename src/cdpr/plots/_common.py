"""Plot helpers shared by every chapter: the one way a plot function gets its axes."""

from __future__ import annotations

import math
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from numpy.typing import NDArray

__all__: list[str] = []  # helpers for the plot modules only

#: Width (inches) of a figure drawn for the book's column (about 690 px at the inline backend's 100 dpi, shown at
#: nearly its drawn size in the 1280 px page's 672 px column, so that 10 pt text stays above 9 px on screen);
#: multi-panel figures stack their panels within it instead of spreading them across a wider figure.
_COLUMN_WIDTH = 6.8


def _axes(axs: Any, shape: tuple[int, int] = (1, 1), figsize: tuple[float, float] = (6.4, 4.0),
          **subplots: Any) -> NDArray[Any]:
    """The axes a plot function draws on, as an array of ``shape``: ``axs`` reshaped, or a new figure's grid.

    Every plot function takes its axes through this one helper (as python-control's ``_process_ax_keyword``):
    ``ax=`` (one axes, ``shape`` (1, 1)) or ``axs=`` (several); None makes a new constrained-layout figure of
    ``figsize`` (inches) with ``plt.subplots(*shape, **subplots)``.

    Raises
    ------
    ValueError
        If ``axs`` does not hold ``rows × columns`` axes.
    TypeError
        If an item of ``axs`` is not a matplotlib Axes.
    """
    if axs is None:
        _, grid = plt.subplots(*shape, figsize=figsize, layout="constrained", squeeze=False, **subplots)
        return np.asarray(grid, dtype=object)
    grid = np.empty(1, dtype=object)
    grid[0] = axs
    if not isinstance(axs, Axes):
        grid = np.asarray(axs, dtype=object)
    name = "ax" if shape == (1, 1) else "axs"
    if grid.size != math.prod(shape):
        raise ValueError(f"{name} must hold {shape[0]} × {shape[1]} = {math.prod(shape)} matplotlib Axes, got "
                         f"{grid.size}: pass that many, or None for a new figure")
    bad = [type(a).__name__ for a in grid.flat if not isinstance(a, Axes)]
    if bad:
        raise TypeError(f"{name} must hold matplotlib Axes, got {bad[0]}")
    return grid.reshape(shape)


def _column_grid(n: int) -> tuple[int, int]:
    """(rows, columns) of ``n`` panels in the book's column: one column for one panel, else two per row.

    Parameters
    ----------
    n : int
        Number of panels, >= 1.
    """
    if n < 1:
        raise ValueError(f"n (panels) must be at least 1, got {n}")
    cols = 1 if n == 1 else 2
    return -(-n // cols), cols


def _panels(axs: Any, n: int, row_height: float, extra_height: float) -> tuple[NDArray[Any], NDArray[Any]]:
    """The :func:`_column_grid` axes of ``n`` panels (``axs``, or a new figure ``_COLUMN_WIDTH`` wide and
    ``row_height`` inches per row plus ``extra_height``), and the first ``n`` of them; a spare one is hidden."""
    rows, cols = _column_grid(n)
    grid = _axes(axs, (rows, cols), (_COLUMN_WIDTH, row_height * rows + extra_height))
    for ax in grid.flat[n:]:
        ax.set_visible(False)
    return grid, grid.flat[:n]
