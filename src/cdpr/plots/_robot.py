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

__all__ = ["draw_frame", "draw_robot", "plot_joint_path", "plot_joint_speeds"]

_LEFT, _RIGHT = "tab:blue", "tab:orange"


def draw_frame(robot: Robot, ax: Axes | None = None, desired: tuple[float, float, float, float] | None = None) -> Axes:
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
    ax = draw_frame(robot, ax, desired)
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


def plot_joint_path(t: ArrayLike, lengths: tuple[ArrayLike, ArrayLike], angles: tuple[ArrayLike, ArrayLike],
                    axs: Sequence[Axes] | None = None) -> NDArray[Any]:
    """Cable lengths and motor angles (from the first pose) along a path of effector centres.

    Parameters
    ----------
    t : array_like
        Times (s).
    lengths : (array_like, array_like)
        L1 = L2 and L3 = L4 (m) at ``t``, as :func:`cdpr.inverse_kinematics` gives them.
    angles : (array_like, array_like)
        q1 and q2 (rad) at ``t``, from the first pose, as :func:`cdpr.joint_angles` gives them (eq. 2).
    axs : two matplotlib.axes.Axes, optional
        Where to draw (lengths, angles); a new figure if None.

    Returns
    -------
    ndarray of matplotlib.axes.Axes, shape (1, 2)
        The axes drawn on.
    """
    grid = _axes(axs, (1, 2), (9.0, 3.4))
    ax_l, ax_q = grid.flat
    (l1, l3), (q1, q2) = lengths, angles
    ax_l.plot(t, l1, color=_LEFT, label="left, L1 = L2")
    ax_l.plot(t, l3, color=_RIGHT, label="right, L3 = L4")
    ax_l.set_ylabel("cable length (m)")
    ax_q.plot(t, q1, color=_LEFT, label="motor 1, q1")
    ax_q.plot(t, q2, color=_RIGHT, label="motor 2, q2")
    ax_q.set_ylabel("motor angle from start (rad)")
    for ax in (ax_l, ax_q):
        ax.set_xlabel("time (s)")
        ax.grid(alpha=0.3)
        ax.legend()
    return grid


def plot_joint_speeds(t: ArrayLike, speeds: Mapping[str, tuple[ArrayLike, ArrayLike]], ax: Axes | None = None) -> Axes:
    """Motor speeds over time for one or more cases.

    Parameters
    ----------
    t : array_like
        Times (s).
    speeds : dict
        ``{label: (qd1, qd2)}``, speeds of motors 1 and 2 (rad/s); each case
        gets a line style, motor 1 blue and motor 2 orange.
    ax : matplotlib Axes, optional

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on, with a secondary y axis in rpm.
    """
    ax = _axes(ax)[0, 0]
    styles = ["-", "--", ":", "-."]
    for k, (label, (qd1, qd2)) in enumerate(speeds.items()):
        ls = styles[k % len(styles)]
        ax.plot(t, np.broadcast_to(qd1, np.shape(t)), color=_LEFT, ls=ls, label=f"motor 1, {label}")
        ax.plot(t, np.broadcast_to(qd2, np.shape(t)), color=_RIGHT, ls=ls, lw=2.5, alpha=0.5,
                label=f"motor 2, {label}")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("motor speed (rad/s)")
    sec = ax.secondary_yaxis("right", functions=(rad_s_to_rpm, rpm_to_rad_s))
    sec.set_ylabel("motor speed (rpm)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    return ax
