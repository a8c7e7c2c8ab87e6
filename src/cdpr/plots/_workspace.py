"""Figures of the feasible workspace and the cable tensions (chapter 2.2)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.colors import LogNorm
from matplotlib.patches import Patch
from numpy.typing import ArrayLike, NDArray

from ._common import _axes
from ._robot import _draw_frame

if TYPE_CHECKING:
    from ..model.robot import Robot
    from ..model.statics import WorkspaceResult

__all__ = ["plot_workspace", "plot_tension_maps", "plot_area_curves"]


def _fill(ax: Axes, ws: WorkspaceResult, color: str, alpha: float = 1.0) -> None:
    if ws.mask.any():
        ax.contourf(ws.x, ws.y, ws.mask.astype(float), levels=[0.5, 1.5], colors=[color], alpha=alpha)


def plot_workspace(ws: WorkspaceResult | Mapping[str, WorkspaceResult], robot: Robot, ax: Axes | None = None,
                   desired: tuple[float, float, float, float] | None = None, color: str = "tab:blue",
                   label: str | None = None, cmap: str = "viridis") -> Axes:
    """The feasible workspace of ``ws`` (effector centres, filled) inside the robot's frame, or several nested.

    Several workspaces (a family of tension limits, Figs 5 and 6) are drawn largest area first, so that every
    region stays visible, one colour of ``cmap`` each.

    Parameters
    ----------
    ws : WorkspaceResult or dict of str to WorkspaceResult
        One workspace, or ``{label: WorkspaceResult}``.
    robot : Robot
        For the frame and pulleys.
    ax : matplotlib Axes, optional
    desired : (x_min, x_max, y_min, y_max), optional
        Desired workspace bounds (m), drawn dashed.
    color : color
        Fill colour of the feasible centres of one workspace (matplotlib's ``color``).
    label : str, optional
        Legend label of one workspace; default states the area.
    cmap : str
        Colormap giving one colour per workspace of several.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    ax = _draw_frame(robot, ax, desired)
    if isinstance(ws, Mapping):
        family = dict(ws)
        colors = list(plt.get_cmap(cmap)(np.linspace(0.15, 0.9, len(family))))
        labels = [f"{name}: {w.area:.4f} m²" for name, w in family.items()]
    else:
        family, colors, labels = {"": ws}, [color], [label or f"feasible centres, {ws.area:.4f} m²"]
    areas = [w.area for w in family.values()]
    for k in sorted(range(len(family)), key=lambda k: -areas[k]):
        _fill(ax, list(family.values())[k], colors[k])
    handles = [Patch(color=c, label=text) for c, text in zip(colors, labels, strict=True)]
    extra, _ = ax.get_legend_handles_labels()
    ax.legend(handles=handles + extra, loc="lower center", bbox_to_anchor=(0.5, 1.0),
              ncol=3 if len(family) == 1 else 2, fontsize="small", frameon=False)
    return ax


def plot_tension_maps(ws: WorkspaceResult, robot: Robot, levels: ArrayLike | None = None, vmax: float | None = None,
                      axs: Sequence[Axes] | None = None) -> NDArray[Any]:
    """Left and right per-side tensions over the grid, log colour scale with labelled contours.

    Parameters
    ----------
    ws : WorkspaceResult
    robot : Robot
    levels : array_like, optional
        Contour levels (N); default 1-2-5 steps across the data.
    vmax : float, optional
        Top of the colour scale (N); default the 99th percentile of the
        finite tensions (they blow up at the pulley line).
    axs : two matplotlib.axes.Axes, optional
        Where to draw: left (cables 1+2) and right (cables 3+4); a new figure if None.

    Returns
    -------
    ndarray of matplotlib.axes.Axes, shape (2, 1)
        The axes drawn on, left side above right side.
    """
    grid = _axes(axs, (2, 1), (7.0, 6.0), sharex=True)
    axes = grid[:, 0]
    both = np.concatenate([ws.t_left.ravel(), ws.t_right.ravel()])
    both = both[np.isfinite(both) & (both > 0)]
    vmin = float(both.min())
    vmax = float(np.percentile(both, 99)) if vmax is None else vmax
    if levels is None:
        decades = 10.0 ** np.arange(np.floor(np.log10(vmin)), np.ceil(np.log10(vmax)) + 1)
        levels = np.array([d * f for d in decades for f in (1, 2, 5)])
        levels = levels[(levels > vmin) & (levels < vmax)]
    norm = LogNorm(vmin=vmin, vmax=vmax)
    for ax, tension, name in ((axes[0], ws.t_left, "left side, cables 1 + 2"),
                              (axes[1], ws.t_right, "right side, cables 3 + 4")):
        _draw_frame(robot, ax)
        data = np.ma.masked_where(~(np.isfinite(tension) & (tension > 0)), tension)
        mesh = ax.pcolormesh(ws.x, ws.y, np.ma.clip(data, vmin, vmax), norm=norm, cmap="magma_r",
                             shading="nearest")
        cs = ax.contour(ws.x, ws.y, data, levels=levels, colors="k", linewidths=0.7)
        ax.clabel(cs, fmt="%g N", fontsize="x-small")
        ax.set_title(f"Tension, {name}", fontsize="medium")
    axes[0].figure.colorbar(mesh, ax=list(axes), label="tension per side (N)", shrink=0.8)
    axes[0].set_xlabel("")
    return grid


def plot_area_curves(ws: WorkspaceResult, t_max_cases: Sequence[float | None] = (None,),
                     t_min_cases: Sequence[float] = (0.0,), weight: float | None = None,
                     axs: Sequence[Axes] | None = None) -> NDArray[Any]:
    """Feasible area against the minimum and the maximum tension (the workspace's ``areas``).

    Parameters
    ----------
    ws : WorkspaceResult
        Computed with ``area_limits`` (:func:`cdpr.feasible_workspace`): the left panel runs over its minimum
        tensions, the right one over its finite maximum tensions.
    t_max_cases : sequence
        One left-panel curve per maximum tension (N; None: no limit), each drawn at the nearest of the
        workspace's maximum tensions.
    t_min_cases : sequence
        One right-panel curve per minimum tension (N), each at the nearest of its minimum tensions.
    weight : float, optional
        The payload's weight m g (N). When given, the legends name each case
        as a multiple of m g, as the workspace-family figures do.
    axs : two matplotlib.axes.Axes, optional
        Where to draw (against the minimum, against the maximum); a new figure if None.

    Returns
    -------
    ndarray of matplotlib.axes.Axes, shape (1, 2)
        The axes drawn on.
    """
    def name(kind: str, value: float) -> str:
        return f"{kind} = {value / weight:.3g} m g" if weight else f"{kind} = {value:.3g} N"

    if ws.areas.size == 0:
        raise ValueError("ws has no areas: compute it with cdpr.feasible_workspace(..., area_limits=(t_min, t_max))")
    grid = _axes(axs, (1, 2), (9.0, 3.6), sharey=True)
    ax_lo, ax_hi = grid.flat
    t_min, t_max = ws.area_t_min, ws.area_t_max
    finite = np.isfinite(t_max)
    for cap in t_max_cases:
        j = int(np.argmax(t_max)) if cap is None else int(np.argmin(np.abs(t_max - cap)))
        ok = t_min < t_max[j]
        ax_lo.plot(t_min[ok], ws.areas[ok, j], label="no t_max" if cap is None else name("t_max", cap))
    for low in t_min_cases:
        i = int(np.argmin(np.abs(t_min - low)))
        ok = finite & (t_max > t_min[i])
        ax_hi.plot(t_max[ok], ws.areas[i, ok], label=name("t_min", low))
    ax_lo.set_xlabel("minimum tension t_min (N)")
    ax_hi.set_xlabel("maximum tension t_max (N)")
    ax_lo.set_ylabel("feasible area (m²)")
    for ax in (ax_lo, ax_hi):
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    return grid
