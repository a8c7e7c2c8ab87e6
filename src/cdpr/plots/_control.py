"""Figures of §3.3.2-3.3.5: loop steps, derivative-filter discretisations, pattern, synchronisation, quintics."""

from __future__ import annotations

import control as ct
import matplotlib.pyplot as plt
import numpy as np

from ..units import PAPER_DT
from ._common import new_axes

__all__ = ["plot_loop_steps", "plot_filter_methods", "plot_pattern_tracking", "plot_synchronisation",
           "plot_spread_sweep", "plot_quintic"]


def plot_loop_steps(controllers: dict, plant, horizon: float = 10.0, ax=None):
    """Unit-step responses of the sampled loops ``controllers[name]`` with ``plant``; position (degrees) vs s.

    Parameters
    ----------
    controllers : dict of str → control.TransferFunction
        Discrete controllers, by label.
    plant : control.TransferFunction
        Continuous plant.
    horizon : float
        Length of the plotted step, s.
    ax : matplotlib.axes.Axes, optional
        Where to draw; a new figure if None.
    """
    from ..controllers import closed_loop

    ax = new_axes(ax)
    for name, c in controllers.items():
        t = np.arange(0.0, horizon, float(c.dt))
        ax.plot(t, ct.step_response(closed_loop(c, plant), T=t).outputs, label=name)
    ax.axhspan(0.98, 1.02, color="0.9", label="±2 % band")
    ax.set(xlabel="time t (s)", ylabel="position y (° per ° of step)")
    ax.legend()
    return ax


def plot_filter_methods(gains, plant, dt: float = PAPER_DT, horizon: float = 0.3):
    """Controller output after a unit step of the reference for each discretisation of ``gains``.

    Returns a figure with the command u (PWM % per degree of step) for the stable
    forms and, beside, the position of the forward-Euler loop (unstable when N dt > 2).

    Parameters
    ----------
    gains : cdpr.PIDGains
        The controller.
    plant : control.TransferFunction
        Continuous plant.
    dt : float
        Sample time, s; the paper's 0.01.
    horizon : float
        Length of the plotted step, s.
    """
    from ..controllers import PID_METHODS, closed_loop, pid_tf

    fig, (ax_u, ax_y) = plt.subplots(1, 2, figsize=(9.6, 3.8), layout="constrained")
    t = np.arange(0.0, horizon, dt)
    for m in PID_METHODS:
        c = pid_tf(gains, dt, m, allow_unstable=True)
        loop = closed_loop(c, plant)
        u_loop = ct.feedback(c, ct.c2d(plant, dt, method="zoh"))
        if m == "forward_euler":
            ax_y.semilogy(t, np.abs(ct.step_response(loop, T=t).outputs), "C3.-", label=m)
            continue
        ax_u.step(t, ct.step_response(u_loop, T=t).outputs, where="post", label=m)
    ax_u.set(xlabel="time t (s)", ylabel="command u (PWM % per ° of step)",
             title="stable discretisations")
    ax_u.legend()
    ax_y.set(xlabel="time t (s)", ylabel="|position y| (° per ° of step)",
             title=f"forward Euler, N·dt = {gains.N * dt:.2f}")
    ax_y.legend()
    return fig


def plot_pattern_tracking(signal, results: dict, ax=None):
    """The pattern reference (counterpart of Fig. 14) and each controller's simulated position, degrees vs s.

    Parameters
    ----------
    signal : cdpr.PatternSignal
        The pattern.
    results : dict of str → cdpr.DriveResult
        Simulated runs, by label.
    ax : matplotlib.axes.Axes, optional
        Where to draw; a new figure if None.
    """
    ax = new_axes(ax, figsize=(8.0, 4.0))
    ax.plot(signal.t, signal.r, "k", lw=2.5, alpha=0.35, label="reference (pattern)")
    for name, res in results.items():
        ax.plot(res.t, res.y, lw=1.2, label=name)
    for kind, t0, _ in signal.segments:
        ax.axvline(t0, color="0.8", lw=0.8)
        ax.text(t0 + 0.2, 1.12 * signal.amplitude, kind, fontsize=8)
    ax.set(xlabel="time t (s)", ylabel="output-shaft position (°)", ylim=(-1.3 * signal.amplitude,
                                                                          1.3 * signal.amplitude))
    ax.legend(loc="lower left", fontsize=8)
    return ax


def plot_synchronisation(sync, ax=None):
    """Both motors' positions on the step experiment, with their time gap (counterpart of Fig. 15).

    Parameters
    ----------
    sync : cdpr.SyncResult
        As :func:`cdpr.synchronisation_study` returns.
    ax : matplotlib.axes.Axes, optional
        Where to draw; a new figure if None.
    """
    ax = new_axes(ax)
    ax.plot(sync.step_t, sync.step_reference, "k--", lw=1, label="reference")
    ax.plot(sync.step_t, sync.step_y1, label="motor 1")
    ax.plot(sync.step_t, sync.step_y2, label="motor 2")
    ax.set(xlabel="time t (s)", ylabel="output-shaft position (°)",
           title=f"largest time gap {sync.step_gap:.2f} s")
    ax.legend()
    return ax


def plot_spread_sweep(sweep, paper_gap=None, assumed_scale: float = 1.0, ax=None):
    """Step time gap (s) against the spread scale, one line per step height (``cdpr.spread_sweep``).

    Non-finite gaps (a motor that never reaches a fraction of the step) are left out.

    Parameters
    ----------
    sweep : cdpr.SpreadSweep
        As :func:`cdpr.spread_sweep` returns.
    paper_gap : float, optional
        The paper's gap (s), drawn as a dotted horizontal line.
    assumed_scale : float
        The book's assumed spread, drawn as a dashed vertical line.
    ax : matplotlib.axes.Axes, optional
        Where to draw; a new figure if None.
    """
    ax = new_axes(ax)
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


def plot_quintic(dq: float = 1.0, duration: float = 1.0, n: int = 201):
    """Position, velocity and acceleration of a rest-to-rest quintic (counterpart of Fig. 16).

    Parameters
    ----------
    dq : float
        Travel, rad.
    duration : float
        Move time, s.
    n : int
        Number of plotted samples.
    """
    from ..trajectory import quintic

    t = np.linspace(0.0, duration, n)
    pos, vel, acc = quintic(0.0, dq, duration, t)
    fig, axs = plt.subplots(3, 1, figsize=(6.4, 6.0), sharex=True, layout="constrained")
    for ax, v, lab in zip(axs, (pos, vel, acc), ("position q (rad)", "velocity q̇ (rad/s)",
                                                  "acceleration q̈ (rad/s²)"), strict=True):
        ax.plot(t, v)
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
    axs[-1].set_xlabel("time t (s)")
    return fig
