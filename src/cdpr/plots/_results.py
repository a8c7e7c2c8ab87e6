"""Figures of chapters 4 and 5: moves, the motors' time gap, cable stretch, design study.

Lengths are drawn in millimetres (the package works in metres).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.ticker import FuncFormatter, LogLocator, MaxNLocator
from numpy.typing import ArrayLike, NDArray

from ..units import m_to_mm
from ._common import _COLUMN_WIDTH, _axes, _panels

if TYPE_CHECKING:
    from ..model.statics import WorkspaceResult
    from ..motion.budget import MoveStudy
    from ..motion.moves import Move
    from ..motion.simulation import MoveResult
    from ..sizing.design import DesignOptimum, DesignStudy
    from ..video.rendering import SyntheticVideo
    from ..video.tracking import TrackedPath

__all__ = ["plot_desired_moves", "plot_simulated_move", "plot_gap_sweep", "plot_stretch_map",
           "plot_design_study", "plot_loaded_moves"]



def _min_span(ax: Axes, x: ArrayLike, y: ArrayLike, span_mm: float) -> None:
    """Axis limits around (x, y) (mm) at least ``span_mm`` wide on each axis, with a margin."""
    for data, setter in ((x, ax.set_xlim), (y, ax.set_ylim)):
        lo, hi = float(np.min(data)), float(np.max(data))
        half = max(0.575 * (hi - lo), 0.5 * span_mm)
        setter(0.5 * (lo + hi) - half, 0.5 * (lo + hi) + half)


def plot_desired_moves(results: Mapping[str, MoveResult], bounds: tuple[float, float, float, float] | None = None,
                       title: str = "", axs: Sequence[Axes] | None = None) -> NDArray[Any]:
    """Several moves' desired paths in the plane and their progress against time (two axes).

    Parameters
    ----------
    results : dict of str to cdpr.motion.MoveResult
        One colour per move; dots on each path mark every 0.1 s of the move.
    bounds : (x_min, x_max, y_min, y_max), optional
        The desired workspace (m), drawn dashed as the paths' context.
    title : str
        Figure title ("" for none).
    axs : two matplotlib.axes.Axes, optional
        Where to draw (paths, distance against time); a new figure if None.

    Returns
    -------
    ndarray of matplotlib.axes.Axes, shape (2, 1)
        The axes drawn on.
    """
    grid = _axes(axs, (2, 1), (_COLUMN_WIDTH, 7.6), gridspec_kw={"height_ratios": [1.4, 1.0]})
    ax_p, ax_t = grid.flat
    if bounds is not None:
        x0, x1, y0, y1 = (m_to_mm(v) for v in bounds)
        ax_p.plot([x0, x1, x1, x0, x0], [y0, y0, y1, y1, y0], "--", color="0.5", label="desired workspace")
    for i, (name, res) in enumerate(results.items()):
        x, y = m_to_mm(res.desired)
        step = max(1, int(round(0.1 / (res.t[1] - res.t[0]))))
        moving = res.t <= res.duration
        ax_p.plot(x, y, color=f"C{i}", label=name)
        ax_p.plot(x[moving][::step], y[moving][::step], "o", color=f"C{i}", ms=3)
        ax_p.plot(x[0], y[0], "s", color=f"C{i}", mec="k")
        travelled = np.hypot(x - x[0], y - y[0])
        ax_t.plot(res.t, travelled, color=f"C{i}", ls=("-", "--", ":")[i % 3], label=name)
    ax_p.plot([], [], "o", color="0.3", ms=3, label="every 0.1 s")
    ax_p.plot([], [], "s", color="0.3", mec="k", label="start")
    ax_p.set(xlabel="x (mm)", ylabel="y (mm)", aspect="equal")
    ax_p.margins(0.05)
    ax_p.legend(fontsize="small", loc="upper center", bbox_to_anchor=(0.5, -0.16), ncols=3)
    durations = {res.duration for res in results.values()}
    for d in durations:
        ax_t.axvline(d, color="0.6", lw=0.8, ls="--")
    ax_t.set(xlabel="time (s)", ylabel="distance from the start (mm)")
    ax_t.legend(fontsize="small")
    if title:
        ax_p.figure.suptitle(title)
    return grid


def plot_simulated_move(result: MoveResult, paper_percent: float | None = None, title: str = "",
                        axs: Sequence[Axes] | None = None) -> NDArray[Any]:
    """Desired against simulated path, the distance from the path and the lag against time (three axes).

    Three axes: the paths; the distance from the desired path, with the
    largest deviation marked in mm and in % of the move's length; the
    distance from the desired point at the same time (the loop's lag, tens of
    millimetres, on its own axes so that it does not squash the deviation).

    The path's axes are not to scale: each spans at least 20 mm, so that
    millimetre deviations from a straight path show.

    Parameters
    ----------
    result : cdpr.motion.MoveResult
        The simulated move.
    paper_percent : float, optional
        The paper's largest deviation (%), drawn on the deviation axes as that
        share of this move's length (mm).
    title : str
        Figure title ("" for none).
    axs : three matplotlib.axes.Axes, optional
        Where to draw (paths, deviation, lag); a new figure if None.

    Returns
    -------
    ndarray of matplotlib.axes.Axes, shape (3, 1)
        The axes drawn on.
    """
    grid = _axes(axs, (3, 1), (_COLUMN_WIDTH, 9.6))
    ax_p, ax_d, ax_l = grid.flat
    ax_p.plot(*m_to_mm(result.desired), color="C0", lw=2.5, label="desired")
    ax_p.plot(*m_to_mm(result.simulated), color="C3", lw=1.2, label="simulated (encoders + FK)")
    both = m_to_mm(np.concatenate([result.desired, result.simulated], axis=1))
    _min_span(ax_p, both[0], both[1], 20.0)
    ax_p.set(xlabel="x (mm)", ylabel="y (mm)", title="paths")
    ax_p.legend(fontsize="small", loc="best")
    ax_d.plot(result.t, m_to_mm(result.deviation), color="C3", label="distance from desired path")
    i = int(np.argmax(result.deviation))
    ax_d.plot(result.t[i], m_to_mm(result.deviation[i]), "o", color="C3", ms=5,
              label=f"largest: {m_to_mm(result.max_deviation):.2f} mm = {result.max_deviation_percent:.2f} %")
    if paper_percent is not None:
        ax_d.axhline(m_to_mm(paper_percent / 100 * result.length), color="C4", ls="--",
                     label=f"paper's largest, {paper_percent:g} % of {m_to_mm(result.length):.0f} mm")
    ax_d.set(xlabel="time (s)", ylabel="distance from the path (mm)", title="deviation")
    ax_d.set_ylim(bottom=0)
    ax_d.legend(fontsize="small", loc="best")
    ax_l.plot(result.t, m_to_mm(result.tracking_error), color="0.3", ls=":",
              label="distance from desired point (same time)")
    ax_l.set(xlabel="time (s)", ylabel="distance from the point (mm)", title="lag along the path")
    ax_l.set_ylim(bottom=0)
    ax_l.legend(fontsize="small", loc="best")
    if title:
        ax_p.figure.suptitle(title)
    return grid


def plot_gap_sweep(sweep: MoveStudy, paper_percent: float | None = None, ax: Axes | None = None) -> Axes:
    """Largest deviation (% of the move) against the motors' time gap, one line per move.

    Parameters
    ----------
    sweep : cdpr.motion.MoveStudy
        From :func:`cdpr.motion.gap_study`.
    paper_percent : float, optional
        The paper's largest deviation (%), drawn as a level.
    ax : matplotlib.axes.Axes, optional
        Where to draw; a new figure if None.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    ax = _axes(ax)[0, 0]
    for name, pct in zip(sweep.moves, sweep.deviation, strict=True):
        ax.plot(sweep.values, pct, "o-", ms=3, label=name)
    if paper_percent is not None:
        ax.axhline(paper_percent, color="C4", ls="--", label=f"paper: {paper_percent:g} % (prototype)")
    ax.set(xlabel="time gap between the motors (s)", ylabel="largest deviation (% of move length)")
    ax.legend(fontsize="small")
    return ax


def plot_stretch_map(smap: WorkspaceResult, moves: Mapping[str, Move] | None = None, ax: Axes | None = None) -> Axes:
    """Magnitude of the stretch error over the workspace (colour, mm) and its direction (arrows).

    Parameters
    ----------
    smap : cdpr.model.WorkspaceResult
        From :func:`cdpr.model.stretch_map` (a grid).
    moves : dict of str to cdpr.motion.Move, optional
        Drawn on top.
    ax : matplotlib.axes.Axes, optional
        Where to draw; a new figure if None.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    ax = _axes(ax, figsize=(7.0, 3.4))[0, 0]
    cs = ax.contourf(m_to_mm(smap.x), m_to_mm(smap.y), m_to_mm(smap.magnitude), levels=15, cmap="viridis")
    ax.figure.colorbar(cs, ax=ax, label="static position error (mm)")
    k = max(1, smap.x.shape[1] // 10)
    xs, ys = m_to_mm(smap.x[::k, ::k]), m_to_mm(smap.y[::k, ::k])
    spacing = min(np.diff(xs[0]).min(), np.diff(ys[:, 0]).min())
    scale = smap.magnitude.max() / (0.9 * spacing) if smap.magnitude.max() > 0 else 1.0
    ax.quiver(xs, ys, smap.dx[::k, ::k], smap.dy[::k, ::k], color="w", angles="xy", scale_units="xy",
              scale=scale, pivot="tail", width=0.003)
    for name, m in (moves or {}).items():
        ax.plot(*m_to_mm(np.array([m.start, m.end]).T), lw=2, label=name)
    ax.set(xlabel="x (mm)", ylabel="y (mm)", aspect="equal")
    if moves:
        ax.legend(fontsize="small", loc="lower right")
    return ax


def plot_design_study(sweep: DesignStudy, optima: Sequence[DesignOptimum] = (), torque_limit: float | None = None,
                      paper_factor: float | None = None,
                      boundary: tuple[NDArray[np.float64], NDArray[np.float64]] | None = None,
                      axs: Sequence[Axes] | None = None) -> NDArray[Any]:
    """Required torque and feasible share against the dimension factor (two axes).

    Parameters
    ----------
    sweep : cdpr.sizing.DesignStudy
        From :func:`cdpr.sizing.design_study`.
    optima : sequence of cdpr.sizing.DesignOptimum
        Marked on the torque curves.
    torque_limit : float, optional
        Motor torque (N·m), drawn as a level.
    paper_factor : float, optional
        The paper's dimension factor, drawn as a vertical line.
    boundary : (ndarray, ndarray), optional
        Feasibility boundary ``(f, k_f)``: the smallest k keeping f·m·g, drawn on the lower axes.
    axs : two matplotlib.axes.Axes, optional
        Where to draw (torque, feasible share); a new figure if None.

    Returns
    -------
    ndarray of matplotlib.axes.Axes, shape (2, 1)
        The axes drawn on.
    """
    grid = _axes(axs, (2, 1), (_COLUMN_WIDTH, 8.0))
    ax_t, ax_s = grid.flat
    ks = sweep.dimension_factors
    for m, tq in zip(sweep.payloads, sweep.torque, strict=True):
        ax_t.plot(ks, tq, label=f"payload {m:g} kg")
    for opt in optima:
        ax_t.plot(opt.dimension_factor, opt.torque, "k*", ms=10)
        ax_t.annotate(f"k* = {opt.dimension_factor:.3f}", (opt.dimension_factor, opt.torque),
                      textcoords="offset points", xytext=(6, 6), fontsize="small")
    if torque_limit is not None:
        ax_t.axhline(torque_limit, color="0.4", ls="--", label=f"motor limit {torque_limit:g} N·m")
    ax_t.set(xlabel="dimension factor k", ylabel="required torque (N·m)", yscale="log")
    ax_t.yaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
    ax_t.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax_t.grid(True, which="major", color="0.9")
    share = 100 * sweep.feasible_share
    partial = np.flatnonzero((share < 100).any(axis=0))
    cmap = plt.get_cmap("viridis").with_extremes(over="0.92")
    mesh = ax_s.pcolormesh(ks, sweep.min_tension_factors, share, shading="nearest", cmap=cmap,
                           vmin=np.floor(share.min()), vmax=100 - 1e-9)
    ax_s.figure.colorbar(mesh, ax=ax_s, extend="max",
                 label="feasible share of the desired workspace (%)\n(grey: 100 %)")
    if partial.size:  # zoom on the k where part of the workspace is infeasible
        ax_s.set_xlim(ks[0], ks[min(ks.size - 1, 2 * partial[-1] + 2)])
    if boundary is not None:
        ax_s.plot(boundary[1], boundary[0], "k-", lw=1.5, label="feasibility boundary")
    ax_s.set(xlabel="dimension factor k", ylabel="minimum-tension factor f")
    for ax in (ax_t, ax_s):
        if paper_factor is not None:
            ax.axvline(paper_factor, color="C3", ls=":", label="paper's k")
        ax.legend(fontsize="small", loc="upper right")
    return grid


def plot_loaded_moves(free: Mapping[str, MoveResult], loaded: Mapping[str, MoveResult | SyntheticVideo],
                      title: str = "", axs: Sequence[Axes] | None = None) -> NDArray[Any]:
    """Each move's desired path, its load-free simulated path and its loaded path, simulated or filmed (mm).

    One axis per move. A loaded path that is a :class:`cdpr.motion.MoveResult` (the payload's load on the drums,
    simulated) is drawn with its end point on square axes: every axis spans the same length on x and y (the larger
    of the move's extents plus a margin), so that a horizontal move's panel is as tall as it is wide. One that is a
    :class:`cdpr.video.SyntheticVideo` (the loaded move rendered to a synthetic video and tracked) is drawn with
    the load-free drives' path through the direct kinematics, on axes not to scale.

    Parameters
    ----------
    free : dict of str to cdpr.motion.MoveResult
        The moves simulated without the payload's load on the drums (``simulated``: the encoders through the
        direct kinematics).
    loaded : dict of str to cdpr.motion.MoveResult or cdpr.video.SyntheticVideo
        The same moves with the load: simulated, or measured from their video.
    title : str
        Figure title ("" for none).
    axs : matplotlib.axes.Axes, optional
        Where to draw: one axis per move, two per row (a spare one is hidden); a new figure if None.

    Returns
    -------
    ndarray of matplotlib.axes.Axes, shape (rows, 1 or 2)
        The axes drawn on.
    """
    filmed = any(hasattr(m, "tracked") for m in loaded.values())
    grid, axes = _panels(axs, len(free), 3.2 if filmed else 3.4, 0.8 if filmed else 0.6)
    for ax, (name, res) in zip(axes, free.items(), strict=True):
        if filmed:
            _filmed_panel(ax, res, loaded[name].tracked)  # type: ignore[union-attr,arg-type]
        else:
            _loaded_panel(ax, res, loaded[name])  # type: ignore[arg-type]
        ax.set(title=name, xlabel="x (mm)", ylabel="y (mm)")
    handles, labels = axes[0].get_legend_handles_labels()
    fig = axes[0].figure
    fig.legend(handles, labels, loc="outside lower center", ncols=1 if filmed else 2, fontsize="small")
    if title:
        fig.suptitle(title)
    return grid


def _loaded_panel(ax: Axes, res: MoveResult, loaded: MoveResult) -> None:
    x, y = m_to_mm(res.desired)
    paths = m_to_mm(np.hstack([res.desired, res.simulated, loaded.simulated]))
    ax.plot(x, y, color="C0", label="desired")
    ax.plot(*m_to_mm(res.simulated), color="C1", ls="--", label="simulated, load-free drives")
    ax.plot(*m_to_mm(loaded.simulated), color="C3", label="simulated, payload on the drums")
    ax.plot(*m_to_mm(loaded.simulated[:, -1]), "o", color="C3", ms=4, label="loaded end point")
    half = 0.575 * float(np.ptp(paths, axis=1).max())
    cx, cy = 0.5 * (paths.min(axis=1) + paths.max(axis=1))
    ax.set_xlim(cx - half, cx + half)
    ax.set_ylim(cy - half, cy + half)
    ax.set(aspect="equal")
    ax.xaxis.set_major_locator(MaxNLocator(4))
    ax.yaxis.set_major_locator(MaxNLocator(5))


def _filmed_panel(ax: Axes, res: MoveResult, tracked: TrackedPath) -> None:
    ok = tracked.found
    ax.plot(*m_to_mm(res.desired), color="black", lw=1.0, label="desired")
    ax.plot(*m_to_mm(res.simulated), color="tab:red", lw=1.4, label="load-free drives, direct kinematics")
    ax.plot(m_to_mm(tracked.x[ok]), m_to_mm(tracked.y[ok]), ".-", color="darkviolet", lw=0.8, ms=2.5,
            label="loaded, measured from its synthetic video")
    ax.margins(0.1)
