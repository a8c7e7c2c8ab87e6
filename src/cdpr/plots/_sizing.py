"""Figures for chapter 3.1: the sizing map, the move's speeds, static vs dynamic torque, the motor check."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np
from matplotlib.axes import Axes
from matplotlib.patches import Rectangle
from matplotlib.ticker import MaxNLocator, NullFormatter, ScalarFormatter

from ._common import _axes

if TYPE_CHECKING:
    from ..model.statics import WorkspaceResult
    from ..sizing.actuators import SizingResult
    from ..sizing.dynamics import DynamicSizingStudy
    from ..sizing.torque_speed import MotorSpec

__all__ = ["SizingPlot", "plot_static_vs_dynamic", "plot_motor_check"]


class SizingPlot:
    """A two-panel sizing figure whose artists are updated in place (fast redraws).

    Left: the frame and pulleys, the map of the larger per-side static
    tension over the frame (blank where a side falls below ``f·m·g``), the
    desired workspace, the move, and the effector and cables where the torque
    peaks. Right: the motor's torque–speed line, the required corner point and
    the (|speed|, |torque|) path of each drum along the move. Each panel's
    heading is a text updated like the data (a changed title would redraw the
    whole figure, not just its data, in the explorer).

    Parameters
    ----------
    axs : two matplotlib.axes.Axes, optional
        Where to draw (frame, motor); a new figure if None.
    legend : bool
        Draw the legends (text is most of a redraw's cost; the app explains
        the colours in HTML instead).
    stacked : bool
        The motor panel under the frame, each the figure's full width (the
        book's column), instead of beside it (for a new figure).

    Attributes
    ----------
    axs : ndarray of matplotlib.axes.Axes
        The frame's and the motor's axes.
    ax_frame, ax_motor : matplotlib.axes.Axes
        The same, by name.
    image : matplotlib.image.AxesImage
        The tension map.
    """

    def __init__(self, axs: Sequence[Axes] | None = None, legend: bool = True, stacked: bool = False) -> None:
        self.axs = (_axes(axs, (2, 1), (7.0, 7.4), height_ratios=[1.0, 1.3]) if stacked else
                    _axes(axs, (1, 2), (10.0, 4.4), width_ratios=[2.0, 1.0]))
        self.ax_frame, self.ax_motor = self.axs.flat
        ax = self.ax_frame
        self.image = ax.imshow(np.zeros((2, 2)), origin="lower", extent=(0, 1, 0, 1), cmap="viridis",
                               interpolation="nearest", aspect="equal")
        # Side by side, the colour bar goes under the frame: on its right its label would meet the motor panel's
        # torque axis label in a narrow figure (the app's).
        cbar = ax.figure.colorbar(self.image, ax=ax, label="larger side tension (N)", shrink=0.8,
                                  location="right" if stacked else "bottom", aspect=30 if not stacked else 20)
        cbar.locator = MaxNLocator(5)
        (self.frame_line,) = ax.plot([], [], color="0.3", lw=1.5, label="frame and pulleys", marker="o",
                                     markevery=[1, 2])
        self.workspace = Rectangle((0, 0), 1, 1, fill=False, ec="white", ls="--", lw=1.5,
                                   label="desired workspace")
        ax.add_patch(self.workspace)
        self.effector = Rectangle((0, 0), 0, 0, fc="tab:orange", ec="k", lw=0.8, label="effector at peak torque")
        ax.add_patch(self.effector)
        (self.cables,) = ax.plot([], [], color="tab:orange", lw=0.9)
        (self.move_line,) = ax.plot([], [], color="tab:red", lw=2.0, marker="o", markevery=[0],
                                    label="move (dot: start)")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        if legend:
            ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), fontsize="small", ncols=2,
                      facecolor="0.8")
        am = self.ax_motor
        (self.motor_line,) = am.plot([], [], color="k", label="motor line")
        (self.path_left,) = am.plot([], [], color="tab:blue", label="left drum on the move")
        (self.path_right,) = am.plot([], [], color="tab:green", ls="--", label="right drum on the move")
        (self.corner,) = am.plot([], [], "rs", label="corner: peak torque with peak speed")
        am.set_xlabel("drum speed (rad/s)")
        am.set_ylabel("drum torque (N m)")
        if legend:
            am.legend(loc="center right", fontsize="small")
        self.headings = [a.text(0.5, 1.02, " ", transform=a.transAxes, ha="center", va="bottom", fontsize="small")
                         for a in (ax, am)]
        for a in (ax, am):
            a.xaxis.set_major_locator(MaxNLocator(5))
            a.yaxis.set_major_locator(MaxNLocator(5))

    def update(self, result: SizingResult, workspace: WorkspaceResult, motor: MotorSpec | None = None,
               profile: SizingResult | None = None) -> SizingPlot:
        """Redraw for a :class:`cdpr.sizing.SizingResult`, its tension map, a motor and the drums' paths along
        a sizing's move.

        Parameters
        ----------
        result : SizingResult
            The sizing drawn.
        workspace : cdpr.model.WorkspaceResult
            The tensions over the frame, ``cdpr.feasible_workspace(result.robot, payload,
            t_min=result.min_tension_required)``: the map shows the larger side where it is feasible.
        motor : MotorSpec, optional
            Its torque–speed line is drawn.
        profile : SizingResult, optional
            The sizing whose drums' (|speed|, |torque|) paths along the move are drawn (its
            ``drum_speed`` and ``drum_torque``;
            usually ``result``).

        Returns
        -------
        SizingPlot
            Itself.
        """
        inp, rob, ws = result.input, result.robot, workspace
        W, H, w, h = rob.frame_width, rob.frame_height, rob.effector_width, rob.effector_height
        tmax = np.where(ws.mask, np.maximum(ws.t_left, ws.t_right), np.nan)
        self.image.set_data(np.ma.masked_invalid(tmax))
        self.image.set_extent(ws.extent)
        self.image.set_clim(0.0, 1.5 * result.peak_tension)
        self.frame_line.set_data([0, 0, W, W], [0, H, H, 0])
        x0, x1, y0, y1 = result.bounds
        self.workspace.set_bounds(x0, y0, x1 - x0, y1 - y0)
        px, py = result.peak_location
        self.effector.set_bounds(px - w / 2, py - h / 2, w, h)
        self.cables.set_data([0, px - w / 2, np.nan, W, px + w / 2], [H, py + h / 2, np.nan, H, py + h / 2])
        p0, p1 = result.move
        self.move_line.set_data([p0[0], p1[0]], [p0[1], p1[1]])
        self.ax_frame.set_xlim(-0.03 * W, 1.03 * W)
        self.ax_frame.set_ylim(-0.05 * H, 1.08 * H)
        self.headings[0].set_text(f"frame {W:.3g} m × {H:.3g} m, payload {inp.payload:.3g} kg")
        self._update_motor(result, motor, profile)
        return self

    def _update_motor(self, result: SizingResult, motor: MotorSpec | None, profile: SizingResult | None) -> None:
        tau_hi, om_hi = result.torque, result.speed
        if motor is not None:
            self.motor_line.set_data([0, motor.free_speed], [motor.stall_torque, 0])
            tau_hi, om_hi = max(tau_hi, motor.stall_torque), max(om_hi, motor.free_speed)
        if profile is not None:
            self.path_left.set_data(np.abs(profile.drum_speed[:, 0]), np.abs(profile.drum_torque[:, 0]))
            self.path_right.set_data(np.abs(profile.drum_speed[:, 1]), np.abs(profile.drum_torque[:, 1]))
            tau_hi = max(tau_hi, float(np.abs(profile.drum_torque).max()))
            om_hi = max(om_hi, float(np.abs(profile.drum_speed).max()))
        self.corner.set_data([result.speed], [result.torque])
        self.ax_motor.set_xlim(0, 1.05 * om_hi)
        self.ax_motor.set_ylim(0, 1.15 * tau_hi)
        self.headings[1].set_text(f"{result.time_law} time law")


def plot_static_vs_dynamic(sweeps: Mapping[str, DynamicSizingStudy], ax: Axes | None = None) -> Axes:
    """Peak dynamic torque of fifth-order moves against move time, with the static sizing.

    Parameters
    ----------
    sweeps : dict
        Label → :class:`cdpr.sizing.DynamicSizingStudy` (:func:`cdpr.sizing.dynamic_sizing` of a move), all of one
        desired workspace.
    ax : matplotlib.axes.Axes, optional
        Drawn on; new axes when None.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    ax = _axes(ax)[0, 0]
    for label, sw in sweeps.items():
        line = ax.plot(sw.move_times, sw.dynamic_torque, label=f"{label}: dynamic peak")[0]
        ax.plot(sw.move_times, sw.move_static_torque, ls=":", lw=2.0, color=line.get_color(), zorder=3,
                label=f"{label}: static peak on the move")
        ax.axvline(sw.limit, color=line.get_color(), lw=0.8, ls="-.")
    static = max(sw.static_torque for sw in sweeps.values())
    lowest = min(float(sw.move_static_torque.min()) for sw in sweeps.values())
    times = np.concatenate([sw.move_times for sw in sweeps.values()])
    ax.axhline(static, color="k", lw=3.0, alpha=0.35, zorder=1, label="static sizing (whole workspace)")
    ax.plot([], [], color="0.4", lw=0.8, ls="-.", label="shortest move time the static sizing covers")
    top = ax.get_ylim()[1]
    ax.set_ylim(lowest - 0.08 * (top - lowest), top)
    ax.set_xscale("log")
    ticks = [t for t in (0.1, 0.2, 0.3, 0.5, 1, 2, 3, 5, 10, 20, 50) if times.min() <= t <= times.max()]
    ax.set_xticks(ticks)
    ax.xaxis.set_major_formatter(ScalarFormatter())
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("move time (s)")
    ax.set_ylabel("peak drum torque (N m)")
    ax.legend(fontsize="x-small")
    return ax


def plot_motor_check(motor: MotorSpec, points: Mapping[str, tuple[float, float]],
                     paths: Mapping[str, SizingResult] | None = None, ax: Axes | None = None) -> Axes:
    """A motor's torque–speed line in both quadrants, with required operating points and move paths.

    The horizontal axis is the speed counted in the torque's sense: > 0
    motoring, < 0 braking (the load drives the shaft), where the line
    ``τ_s (1 - ω/ω_0)`` extended gives more than the stall torque
    (:class:`cdpr.MotorSpec`'s Notes). The vertical axis is |torque|.

    Parameters
    ----------
    motor : MotorSpec
    points : dict
        Label → (torque N·m, speed rad/s), signed in one common sense of
        rotation (as :func:`cdpr.sizing.motor_check` takes them).
    paths : dict, optional
        Label → :class:`cdpr.sizing.SizingResult`; both drums drawn along its move (its
        :attr:`~cdpr.sizing.SizingResult.drum_torque` pulls cable in, its
        ``drum_speed`` counts paying out).
    ax : matplotlib.axes.Axes, optional
        Drawn on; new axes when None.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    ax = _axes(ax)[0, 0]
    pts = {label: (abs(tau), om * np.sign(tau) if tau else om) for label, (tau, om) in points.items()}
    curves = {label: (np.abs(prof.drum_torque), prof.winding_speed * np.sign(prof.drum_torque))
              for label, prof in (paths or {}).items()}
    om_lo = min([0.0] + [om for _, om in pts.values()] + [float(np.min(c[1])) for c in curves.values()])
    om_line = np.array([1.1 * om_lo - 0.05 * motor.free_speed, motor.free_speed])
    # the straight line through the record's intercepts (0, stall torque) and (free speed, 0), drawn to the left edge
    tau_line = np.array([motor.stall_torque * (1.0 - om_line[0] / motor.free_speed), 0.0])
    ax.plot(om_line, tau_line, color="k", label=(motor.name or "motor line") + ", extended into braking")
    ax.fill_between(om_line, tau_line, color="0.9")
    ax.axvline(0.0, color="0.5", lw=0.8)
    for label, (tau, om) in curves.items():
        gap = np.full((1, 2), np.nan)  # lifts the pen between the two drums' paths
        ax.plot(np.vstack([om, gap]).ravel(order="F"), np.vstack([tau, gap]).ravel(order="F"), lw=1,
                label=f"{label} (both drums)")
    for (label, (tau, om)), marker in zip(pts.items(), "sD^v", strict=False):
        ax.plot([om], [tau], marker, ms=7, label=label)
    tau_hi = max([motor.stall_torque, float(tau_line.max())] + [t for t, _ in pts.values()]
                 + [float(np.max(c[0])) for c in curves.values()])
    ax.set_xlim(om_line[0], 1.05 * motor.free_speed)
    ax.set_ylim(0, 1.1 * tau_hi)
    ax.text(0.02, 0.03, "braking", transform=ax.transAxes, fontsize="small")
    ax.text(0.98, 0.03, "motoring", transform=ax.transAxes, fontsize="small", ha="right")
    ax.set_xlabel("drum speed in the torque's sense (rad/s)")
    ax.set_ylabel("|drum torque| (N m)")
    ax.legend(fontsize="x-small")
    return ax
