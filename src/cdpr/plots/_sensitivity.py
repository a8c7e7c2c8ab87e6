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
from ._common import COLUMN_WIDTH, _axes

if TYPE_CHECKING:
    from ..motion.budget import MoveStudy

__all__ = ["plot_placement_sensitivity", "plot_parameter_sensitivity"]

_MEASURES = (("deviation", "largest deviation (%)"), ("end", "end-point error (%)"))


def plot_placement_sensitivity(x: ArrayLike, y: ArrayLike, sensitivity: MoveStudy, title: str = "",
                               axs: Sequence[Axes] | None = None) -> NDArray[Any]:
    """One map per direction and measure: the loaded error against the move's midpoint (mm).

    Parameters
    ----------
    x, y : array_like
        Midpoints' coordinates (m): the placements' ``x`` and ``y`` (:func:`cdpr.motion.sensitivity_study`).
    sensitivity : cdpr.motion.MoveStudy
        Errors of shape (n_directions, len(y), len(x)); NaN (a move the motors cannot start) drawn blank.
    title : str
        Figure title ("" for none).
    axs : matplotlib.axes.Axes, optional
        Where to draw: one row per direction, one column per measure (largest deviation, end-point error); a
        new figure if None.

    Returns
    -------
    ndarray of matplotlib.axes.Axes, shape (n_directions, 2)
        The axes drawn on.
    """
    n = len(sensitivity.moves)
    # One row per direction, one column per measure: drawn for the book's column (COLUMN_WIDTH), not spread wide.
    axes = _axes(axs, (n, 2), (COLUMN_WIDTH, 1.35 * n + 1.4), sharex=True, sharey=True)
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
    if title:
        fig.suptitle(title)
    return axes


def plot_parameter_sensitivity(sweeps: Mapping[str, tuple[ArrayLike, MoveStudy]], title: str = "",
                               axs: Sequence[Axes] | None = None) -> NDArray[Any]:
    """The loaded errors of every direction against each parameter (one column per parameter).

    Parameters
    ----------
    sweeps : dict
        Parameter label (with its unit) → ``(values, MoveStudy)`` of shape (n_directions, len(values)),
        as :func:`cdpr.motion.sensitivity_study` gives them.
    title : str
        Figure title ("" for none).
    axs : matplotlib.axes.Axes, optional
        Where to draw: two rows (largest deviation, end-point error), one column per parameter; a new figure
        if None.

    Returns
    -------
    ndarray of matplotlib.axes.Axes, shape (2, len(sweeps))
        The axes drawn on.
    """
    axes = _axes(axs, (2, len(sweeps)), (3.3 * len(sweeps), 5.2))
    fig = axes[0, 0].figure
    for col, (label, (values, sens)) in enumerate(sweeps.items()):
        for row, (field, measure) in enumerate(_MEASURES):
            ax = axes[row, col]
            for k, name in enumerate(sens.moves):
                ax.plot(values, getattr(sens, field)[k], marker="o", ms=3, color=f"C{k}",
                        ls="-" if name in ("right", "left", "up", "down") else "--", label=name)
            ax.set(xlabel=label, ylabel=measure)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=len(labels), fontsize="small")
    if title:
        fig.suptitle(title)
    return axes
