"""Plot helpers shared by every chapter."""

from __future__ import annotations

import matplotlib.pyplot as plt
from matplotlib.axes import Axes

__all__ = ["new_axes", "COLUMN_WIDTH", "column_grid"]

#: Width (inches) of a figure drawn for the book's column (about 690 px at the inline backend's 100 dpi, shown at
#: nearly its drawn size in the 1280 px page's 672 px column, so that 10 pt text stays above 9 px on screen);
#: multi-panel figures stack their panels within it instead of spreading them across a wider figure.
COLUMN_WIDTH = 6.8


def new_axes(ax: Axes | None = None, figsize: tuple[float, float] = (6.4, 4.0)) -> Axes:
    """Return ``ax`` or a fresh axes on a new figure of ``figsize`` (inches).

    Parameters
    ----------
    ax : matplotlib.axes.Axes, optional
        Returned as it is when given.
    figsize : (float, float)
        Width and height of the new figure (inches), when ``ax`` is None.
    """
    if ax is not None:
        return ax
    _, ax = plt.subplots(figsize=figsize, layout="constrained")
    return ax


def column_grid(n: int) -> tuple[int, int]:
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
