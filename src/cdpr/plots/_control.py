"""Figures of §3.3.2-3.3.5: loop steps, derivative-filter discretisations, pattern, synchronisation, quintics."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from matplotlib.axes import Axes
from numpy.typing import NDArray

if TYPE_CHECKING:
    from ..control.drive import DriveResult
    from ..control.evaluation import PatternStudy
    from ..control.pid import LoopResult
    from ..control.synchronisation import SyncResult
    from ..model.trajectory import QuinticResult

from ._common import _axes

__all__ = ["plot_responses", "plot_filter_methods", "plot_synchronisation", "plot_spread_sweep", "plot_quintic"]


def plot_responses(results: Mapping[str, LoopResult | DriveResult], pattern: PatternStudy | None = None,
                   t_max: float | None = None, ax: Axes | None = None) -> Axes:
    """Simulated positions against time, one line per label: unit steps, or a pattern's tracking (degrees vs s).

    Without ``pattern``: the unit steps the loop figures were read from (:attr:`cdpr.control.LoopResult.t`,
    ``y``), with the ±2 % band. With it: the pattern reference (counterpart of Fig. 14), its segments named, and
    each controller's simulated position.

    Parameters
    ----------
    results : dict of str → cdpr.control.LoopResult or cdpr.control.DriveResult
        Anything with times ``t`` (s) and positions ``y``, by label: what :func:`cdpr.control.loop_metrics`
        returned for each loop, or simulated runs.
    pattern : cdpr.control.PatternStudy, optional
        The pattern the runs track (:func:`cdpr.control.pattern_signal`).
    t_max : float, optional
        Last time shown, s; the whole of the runs if None.
    ax : matplotlib.axes.Axes, optional
        Where to draw; a new figure if None.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    ax = _axes(ax, figsize=(6.4, 4.0) if pattern is None else (8.0, 4.0))[0, 0]
    if pattern is not None:
        ax.plot(pattern.t, pattern.r, "k", lw=2.5, alpha=0.35, label="reference (pattern)")
    for name, res in results.items():
        ax.plot(res.t, res.y, label=name, lw=None if pattern is None else 1.2)
    if t_max is not None:
        ax.set_xlim(0.0, t_max)
    if pattern is None:
        ax.axhspan(0.98, 1.02, color="0.9", label="±2 % band")
        ax.set(xlabel="time t (s)", ylabel="position y (° per ° of step)")
        ax.legend()
        return ax
    for kind, t0, _ in pattern.segments:
        ax.axvline(t0, color="0.8", lw=0.8)
        ax.text(t0 + 0.2, 1.12 * pattern.amplitude, kind, fontsize=8)
    ax.set(xlabel="time t (s)", ylabel="output-shaft position (°)",
           ylim=(-1.3 * pattern.amplitude, 1.3 * pattern.amplitude))
    ax.legend(loc="lower left", fontsize=8)
    return ax


def plot_filter_methods(rows: Sequence[LoopResult], axs: Sequence[Axes] | None = None) -> NDArray[Any]:
    """Controller output after a unit step of the reference for each discretisation of one controller.

    Draws the command u (PWM % per degree of step) of the stable forms and, beside, the position of the unstable
    ones (forward Euler when N dt > 2) on a log scale.

    Parameters
    ----------
    rows : sequence of cdpr.control.LoopResult
        The rows of :func:`cdpr.control.method_study` of one controller (their ``t``, ``command`` and ``y``).
    axs : pair of matplotlib.axes.Axes, optional
        Where to draw (command, position); a new figure if None.

    Returns
    -------
    ndarray of matplotlib.axes.Axes, shape (1, 2)
        The axes drawn on.
    """
    grid = _axes(axs, (1, 2), (9.6, 3.8))
    ax_u, ax_y = grid.flat
    n_dt = None
    for row in rows:
        if row.command is None or row.filter_pole is None:
            raise ValueError("rows must be rows of cdpr.control.method_study (with t, command and y)")
        if row.stable:
            ax_u.step(row.t, row.command, where="post", label=row.method)
        else:
            ax_y.semilogy(row.t, np.abs(row.y), "C3.-", label=row.method)
        if row.method == "forward_euler":
            n_dt = 1 - row.filter_pole  # forward Euler's filter pole is 1 - N dt
    ax_u.set(xlabel="time t (s)", ylabel="command u (PWM % per ° of step)", title="stable discretisations")
    ax_u.legend()
    ax_y.set(xlabel="time t (s)", ylabel="|position y| (° per ° of step)",
             title="unstable discretisations" + ("" if n_dt is None else f", N·dt = {n_dt:.2f}"))
    ax_y.legend()
    return grid


def plot_synchronisation(sync: SyncResult, ax: Axes | None = None) -> Axes:
    """Both motors' positions on the step experiment, with their time gap (counterpart of Fig. 15).

    Parameters
    ----------
    sync : cdpr.control.SyncResult
        As :func:`cdpr.synchronisation_study` returns.
    ax : matplotlib.axes.Axes, optional
        Where to draw; a new figure if None.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    ax = _axes(ax)[0, 0]
    ax.plot(sync.step_t, sync.step_reference, "k--", lw=1, label="reference")
    ax.plot(sync.step_t, sync.step_y1, label="motor 1")
    ax.plot(sync.step_t, sync.step_y2, label="motor 2")
    ax.set(xlabel="time t (s)", ylabel="output-shaft position (°)",
           title=f"largest time gap {sync.step_gap:.2f} s")
    ax.legend()
    return ax


def plot_spread_sweep(sweep: SyncResult, paper_gap: float | None = None, assumed_scale: float = 1.0,
                      ax: Axes | None = None) -> Axes:
    """Step time gap (s) against the spread scale, one line per step height (``cdpr.control.spread_study``).

    Non-finite gaps (a motor that never reaches a fraction of the step) are left out.

    Parameters
    ----------
    sweep : cdpr.control.SyncResult
        As :func:`cdpr.control.spread_study` returns.
    paper_gap : float, optional
        The paper's gap (s), drawn as a dotted horizontal line.
    assumed_scale : float
        The book's assumed spread, drawn as a dashed vertical line.
    ax : matplotlib.axes.Axes, optional
        Where to draw; a new figure if None.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    ax = _axes(ax)[0, 0]
    for amp, gaps in zip(sweep.amplitudes, sweep.gaps, strict=True):
        ok = np.isfinite(gaps)
        ax.plot(sweep.scales[ok], gaps[ok], "o-", ms=3, label=f"{amp:g}° step")
    if paper_gap is not None:
        ax.axhline(paper_gap, color="k", ls=":", lw=1, label=f"paper ({paper_gap:g} s)")
    ax.axvline(assumed_scale, color="0.6", ls="--", lw=1, label="our assumption")
    ax.set(xlabel="spread scale (1: gain −10 %, pole +10 %, dead band 0.3 → 0.6 %)",
           ylabel="largest time gap Δt (s)")
    ax.legend()
    return ax


def plot_quintic(profile: QuinticResult, axs: Sequence[Axes] | None = None) -> NDArray[Any]:
    """Position, velocity and acceleration of a rest-to-rest quintic (counterpart of Fig. 16).

    Parameters
    ----------
    profile : cdpr.model.QuinticResult
        From :func:`cdpr.quintic_profile`.
    axs : three matplotlib.axes.Axes, optional
        Where to draw (position, velocity, acceleration); a new figure if None.

    Returns
    -------
    ndarray of matplotlib.axes.Axes, shape (3, 1)
        The axes drawn on.
    """
    grid = _axes(axs, (3, 1), (6.4, 6.0), sharex=True)
    rows = (profile.position, profile.velocity, profile.acceleration)
    for ax, v, lab in zip(grid.flat, rows, ("position q (rad)", "velocity q̇ (rad/s)", "acceleration q̈ (rad/s²)"),
                          strict=True):
        ax.plot(profile.t, v)
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
    grid[-1, 0].set_xlabel("time t (s)")
    return grid
