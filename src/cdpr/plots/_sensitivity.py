"""Figures of chapter 4's sensitivity study: the loaded errors over the workspace and against one parameter.

Errors are in % of each move's length (:class:`cdpr.motion.MoveStudy`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from matplotlib.axes import Axes
from numpy.typing import ArrayLike, NDArray

from ..units import m_to_mm
from ._common import _COLUMN_WIDTH, _axes

if TYPE_CHECKING:
    from ..motion.budget import MoveStudy

__all__ = ["plot_sensitivity"]

_MEASURES = (("deviation", "largest deviation (%)"), ("end", "end-point error (%)"))


def plot_sensitivity(sensitivity: MoveStudy | Mapping[str, tuple[ArrayLike, MoveStudy]],
                     x: ArrayLike | None = None, y: ArrayLike | None = None, title: str = "",
                     axs: Sequence[Axes] | None = None) -> NDArray[Any]:
    """The loaded errors: maps over the moves' midpoints, or lines against each parameter swept.

    A :class:`cdpr.motion.MoveStudy` over midpoints (with ``x`` and ``y``) gives one map per
    direction and measure: the loaded error against the move's midpoint (mm), one row per direction, one column
    per measure (largest deviation, end-point error), NaN (a move the motors cannot start) drawn blank. A mapping
    of parameter sweeps gives two rows (largest deviation, end-point error), one column per parameter, one line
    per direction.

    Parameters
    ----------
    sensitivity : MoveStudy or dict
        Errors of shape (n_moves, len(y), len(x)), as ``cdpr.motion.sensitivity_study(...)["placements"]``
        holds them; or parameter label (with its unit) → ``(values, MoveStudy)`` of shape (n_moves,
        len(values)), as :func:`cdpr.motion.sensitivity_study` gives them.
    x, y : array_like, optional
        Midpoints' coordinates (m) of a map; default the study's own ``x`` and ``y``.
    title : str
        Figure title ("" for none).
    axs : matplotlib.axes.Axes, optional
        Where to draw, in the panels' rows and columns; a new figure if None.

    Returns
    -------
    ndarray of matplotlib.axes.Axes, shape (n_directions, 2) or (2, len(sweeps))
        The axes drawn on.

    Raises
    ------
    ValueError
        If a map lacks ``x`` or ``y``.
    """
    if isinstance(sensitivity, Mapping):
        axes = _sweeps(sensitivity, axs)
    else:
        x = sensitivity.x if x is None else x
        y = sensitivity.y if y is None else y
        if x is None or y is None or np.size(x) == 0 or np.size(y) == 0:
            raise ValueError("plot_sensitivity needs the midpoints' x and y (m) to map a MoveStudy; got none")
        axes = _maps(x, y, sensitivity, axs)
    if title:
        axes[0, 0].figure.suptitle(title)
    return axes


def _maps(x: ArrayLike, y: ArrayLike, sensitivity: MoveStudy, axs: Sequence[Axes] | None) -> NDArray[Any]:
    n = len(sensitivity.moves)
    # One row per direction, one column per measure: drawn for the book's column (_COLUMN_WIDTH), not spread wide.
    axes = _axes(axs, (n, 2), (_COLUMN_WIDTH, 1.35 * n + 1.4), sharex=True, sharey=True)
    fig = axes[0, 0].figure
    x_mm, y_mm = m_to_mm(x), m_to_mm(y)
    for col, (field, label) in zip(axes.T, _MEASURES, strict=True):
        data = getattr(sensitivity, field)
        vmax = float(np.nanmax(data))
        for ax, name, values in zip(col, sensitivity.moves, data, strict=True):
            image = ax.pcolormesh(x_mm, y_mm, values, vmin=0.0, vmax=vmax, cmap="viridis", shading="nearest")
            ax.set_title(name, fontsize="small")
        fig.colorbar(image, ax=col, label=label, location="bottom", shrink=0.9, aspect=25)
        col[-1].set_xlabel("midpoint x (mm)")
    for ax in axes[:, 0]:
        ax.set_ylabel("y (mm)")
    return axes


def _sweeps(sweeps: Mapping[str, tuple[ArrayLike, MoveStudy]], axs: Sequence[Axes] | None) -> NDArray[Any]:
    axes = _axes(axs, (2, len(sweeps)), (3.3 * len(sweeps), 5.2))
    for col, (label, (values, sens)) in enumerate(sweeps.items()):
        for row, (field, measure) in enumerate(_MEASURES):
            ax = axes[row, col]
            for k, name in enumerate(sens.moves):
                ax.plot(values, getattr(sens, field)[k], marker="o", ms=3, color=f"C{k}",
                        ls="-" if name in ("right", "left", "up", "down") else "--", label=name)
            ax.set(xlabel=label, ylabel=measure)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    axes[0, 0].figure.legend(handles, labels, loc="outside lower center", ncols=len(labels), fontsize="small")
    return axes
