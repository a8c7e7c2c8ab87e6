"""Chapter 4's video measurement: each move desired, through the load-free drives, and measured from its video."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from matplotlib.axes import Axes
from numpy.typing import NDArray

from ..units import MM_PER_M
from ._common import _panels

if TYPE_CHECKING:
    from ..motion.simulation import MoveResult
    from ..video.accuracy import VideoMeasurement

__all__ = ["plot_video_moves"]



def plot_video_moves(free: Mapping[str, MoveResult], measured: Mapping[str, VideoMeasurement],
                     title: str = "", axs: Sequence[Axes] | None = None) -> NDArray[Any]:
    """Each move's desired path, the load-free drives' path through the direct kinematics (red) and the loaded
    move as measured from its synthetic video (violet); one axis per move (mm, axes not to scale).

    Parameters
    ----------
    free : dict of str to cdpr.motion.MoveResult
        The moves simulated without the payload's load on the drums (``simulated``: the encoders through the
        direct kinematics).
    measured : dict of str to cdpr.video.VideoMeasurement
        The same moves with the load, rendered to video and tracked.
    title : str
        Figure title ("" for none).
    axs : matplotlib.axes.Axes, optional
        Where to draw: :func:`cdpr.plots.column_grid` ``(len(free))`` axes (one per move, two per row; a spare
        one is hidden); a new figure if None.

    Returns
    -------
    ndarray of matplotlib.axes.Axes, shape ``column_grid(len(free))``
        The axes drawn on.
    """
    grid, axes = _panels(axs, len(free), 3.2, 0.8)
    for ax, (name, res) in zip(axes, free.items(), strict=True):
        tracked = measured[name].tracked
        ok = tracked.found
        ax.plot(*(res.desired * MM_PER_M), color="black", lw=1.0, label="desired")
        ax.plot(*(res.simulated * MM_PER_M), color="tab:red", lw=1.4, label="load-free drives, direct kinematics")
        ax.plot(tracked.x[ok] * MM_PER_M, tracked.y[ok] * MM_PER_M, ".-", color="darkviolet", lw=0.8, ms=2.5,
                label="loaded, measured from its synthetic video")
        ax.set(title=name, xlabel="x (mm)", ylabel="y (mm)")
        ax.margins(0.1)
    handles, labels = axes[0].get_legend_handles_labels()
    fig = axes[0].figure
    fig.legend(handles, labels, loc="outside lower center", ncols=1, fontsize="small")
    if title:
        fig.suptitle(title)
    return grid
