"""Plot helpers shared by every chapter."""

from __future__ import annotations

import matplotlib.pyplot as plt
from matplotlib.axes import Axes

__all__ = ["new_axes"]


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
