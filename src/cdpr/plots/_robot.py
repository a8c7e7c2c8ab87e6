"""Figures of the robot's geometry and kinematics (chapters 2.1 and 2.3)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.patches import Circle, Rectangle
from numpy.typing import ArrayLike, NDArray

from ..units import rad_s_to_rpm, rpm_to_rad_s
from ._common import _axes

if TYPE_CHECKING:
    from ..model.robot import Robot

__all__ = ["draw_robot", "plot_joints"]

_LEFT, _RIGHT = "tab:blue", "tab:orange"


def _draw_frame(robot: Robot, ax: Axes | None = None, desired: tuple[float, float, float, float] | None = None) -> Axes:
    """Draw the frame (W × H) and its two top pulleys (radius r), optionally a desired workspace.

    Parameters
    ----------
    robot : Robot
    ax : matplotlib Axes, optional
    desired : (x_min, x_max, y_min, y_max), optional
        Bounds (m) of a desired workspace of effector centres, drawn dashed
        (e.g. :meth:`cdpr.Robot.desired_workspace`).

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    ax = _axes(ax)[0, 0]
    W, H, r = robot.frame_width, robot.frame_height, robot.pulley_radius
    ax.add_patch(Rectangle((0, 0), W, H, fill=False, lw=2.0, ec="0.3", label="frame"))
    for px in (0.0, W):
        ax.add_patch(Circle((px, H), r, fc="0.85", ec="0.2", lw=1.0, zorder=3))
        ax.plot(px, H, "k+", ms=6, zorder=4)
    if desired is not None:
        x0, x1, y0, y1 = desired
        ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, ls="--", ec="tab:green", lw=1.4, zorder=4,
                               label="desired workspace (centres)"))
    pad = 1.5 * r
    ax.set_xlim(-pad, W + pad)
    ax.set_ylim(min(-0.05 * H, 0.0 if desired is None else desired[2] - 0.05 * H), H + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    return ax


def draw_robot(robot: Robot, x: float, y: float, ax: Axes | None = None,
               desired: tuple[float, float, float, float] | None = None,
               path: tuple[ArrayLike, ArrayLike] | None = None, pair_gap: float | None = None,
               lengths: tuple[float, float] | None = None) -> Axes:
    """Draw the robot at effector centre (x, y): frame, pulleys, effector and the four cables.

    The model puts cables 1 and 2 (and 3 and 4) on one line, from the pulley
    at (0, H) (or (W, H)) to the effector's top corner. To show all four,
    cables 2 and 4 are drawn ``pair_gap`` lower, as the parallel twin that
    keeps L1 = L2 (the parallelogram of the paper's Fig. 10).

    Parameters
    ----------
    robot : Robot
    x, y : float
        Effector centre (m).
    ax : matplotlib Axes, optional
    desired : (x_min, x_max, y_min, y_max), optional
        Desired workspace bounds (m), drawn dashed.
    path : (array_like, array_like), optional
        Effector-centre path (m) to draw.
    pair_gap : float, optional
        Drawing offset of cables 2 and 4 (m); default h/2.
    lengths : (float, float), optional
        L1 = L2 and L3 = L4 (m) at (x, y), as :func:`cdpr.inverse_kinematics` gives them, shown in the
        cables' legend labels; not shown if None.

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on.
    """
    ax = _draw_frame(robot, ax, desired)
    W, H = robot.frame_width, robot.frame_height
    w, h = robot.effector_width, robot.effector_height
    gap = 0.5 * h if pair_gap is None else pair_gap
    corners = {"left": (x - w / 2, y + h / 2), "right": (x + w / 2, y + h / 2)}
    for k, (side, px, color, a, b) in enumerate((("left", 0.0, _LEFT, "1", "2"), ("right", W, _RIGHT, "3", "4"))):
        cx, cy = corners[side]
        label = f"cables {a}, {b}" + ("" if lengths is None else f": L{a} = L{b} = {float(lengths[k]):.3f} m")
        ax.plot([px, cx], [H, cy], color=color, lw=1.6, label=label)
        ax.plot([px, cx], [H - gap, cy - gap], color=color, lw=1.0, ls=(0, (4, 2)))
    ax.add_patch(Rectangle((x - w / 2, y - h / 2), w, h, fc="0.6", ec="k", zorder=5, label="effector"))
    ax.plot(x, y, "wo", ms=3, zorder=6)
    if path is not None:
        ax.plot(*path, color="tab:red", lw=1.0, label="path of the centre")
    ax.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=2, fontsize="small", frameon=False)
    return ax


def plot_joints(t: ArrayLike, lengths: tuple[ArrayLike, ArrayLike] | None = None,
                angles: tuple[ArrayLike, ArrayLike] | None = None,
                speeds: Mapping[str, tuple[ArrayLike, ArrayLike]] | None = None,
                axs: Sequence[Axes] | None = None) -> NDArray[Any]:
    """Joint space along a path of effector centres: cable lengths, motor angles and motor speeds over time.

    One panel, side by side, for each of ``lengths``, ``angles`` and ``speeds`` given (in that order).

    Parameters
    ----------
    t : array_like
        Times (s).
    lengths : (array_like, array_like), optional
        L1 = L2 and L3 = L4 (m) at ``t``, as :func:`cdpr.inverse_kinematics` gives them.
    angles : (array_like, array_like), optional
        q1 and q2 (rad) at ``t``, from the first pose, as :func:`cdpr.joint_angles` gives them (eq. 2).
    speeds : dict, optional
        ``{label: (qd1, qd2)}``, speeds of motors 1 and 2 (rad/s) for one or more cases; each case
        gets a line style, motor 1 blue and motor 2 orange; a secondary y axis shows rpm.
    axs : matplotlib.axes.Axes, optional
        Where to draw, one per panel; a new figure if None.

    Returns
    -------
    ndarray of matplotlib.axes.Axes, shape (1, number of panels)
        The axes drawn on.

    Raises
    ------
    ValueError
        If none of ``lengths``, ``angles`` and ``speeds`` is given.
    """
    panels = [(draw, data) for draw, data in ((_lengths, lengths), (_angles, angles), (_speeds, speeds))
              if data is not None]
    if not panels:
        raise ValueError("plot_joints needs lengths, angles or speeds; got none of them")
    grid = _axes(axs, (1, len(panels)), (6.4, 4.0) if len(panels) == 1 else (4.5 * len(panels), 3.4))
    for ax, (draw, data) in zip(grid.flat, panels, strict=True):
        draw(ax, t, data)
        ax.set_xlabel("time (s)")
        ax.grid(alpha=0.3)
    return grid


def _pair(labels: tuple[str, str], ylabel: str) -> Any:
    """A panel drawing a (left, right) pair of series against time, labelled ``labels``."""
    def draw(ax: Axes, t: ArrayLike, pair: Any) -> None:
        for series, color, label in zip(pair, (_LEFT, _RIGHT), labels, strict=True):
            ax.plot(t, series, color=color, label=label)
        ax.set_ylabel(ylabel)
        ax.legend()
    return draw


_lengths = _pair(("left, L1 = L2", "right, L3 = L4"), "cable length (m)")
_angles = _pair(("motor 1, q1", "motor 2, q2"), "motor angle from start (rad)")


def _speeds(ax: Axes, t: ArrayLike, speeds: Any) -> None:
    styles = ["-", "--", ":", "-."]
    for k, (label, (qd1, qd2)) in enumerate(speeds.items()):
        ls = styles[k % len(styles)]
        ax.plot(t, np.broadcast_to(qd1, np.shape(t)), color=_LEFT, ls=ls, label=f"motor 1, {label}")
        ax.plot(t, np.broadcast_to(qd2, np.shape(t)), color=_RIGHT, ls=ls, lw=2.5, alpha=0.5,
                label=f"motor 2, {label}")
    ax.set_ylabel("motor speed (rad/s)")
    sec = ax.secondary_yaxis("right", functions=(rad_s_to_rpm, rpm_to_rad_s))
    sec.set_ylabel("motor speed (rpm)")
    ax.legend(fontsize="small")
