"""Geometry and kinematics of the suspended planar CDPR (paper §2.1, §2.3).

Coordinates follow the paper's Fig. 1: origin at the frame's bottom-left
corner, y up; the two top pulleys at (0, H) and (W, H); (x, y) is the
centre of the rectangular effector of width w and height h. The left cables
(1, 2) attach at the effector's top-left corner (x - w/2, y + h/2), the right
cables (3, 4) at its top-right corner (x + w/2, y + h/2); L1 = L2 and
L3 = L4, so one motor winds each pair. All lengths in metres, angles in
radians.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "Robot",
    "cable_geometry",
    "inverse_kinematics",
    "forward_kinematics",
    "joint_angles",
    "inverse_jacobian",
]


def _check_positive(name: str, value: float) -> None:
    if not (isinstance(value, (int, float, np.floating, np.integer)) and math.isfinite(value) and value > 0):
        raise ValueError(f"{name} must be a finite number > 0 (m), got {value!r}")


@dataclass(frozen=True)
class Robot:
    """A suspended planar CDPR with two motors and four cables.

    Parameters
    ----------
    frame_width : float
        W, horizontal distance between the two top pulleys (m), > 0.
    frame_height : float
        H, height of the pulleys above the frame's floor (m), > 0.
    effector_width : float
        w, width of the effector (m), 0 < w < W.
    effector_height : float
        h, height of the effector (m), 0 < h < H.
    pulley_radius : float
        r, radius of the drum that winds each cable pair (m), > 0.

    Raises
    ------
    ValueError
        If a dimension is not a finite positive number, or the effector does
        not fit inside the frame.
    """

    frame_width: float
    frame_height: float
    effector_width: float
    effector_height: float
    pulley_radius: float

    def __post_init__(self):
        for name in ("frame_width", "frame_height", "effector_width", "effector_height", "pulley_radius"):
            _check_positive(name, getattr(self, name))
        if self.effector_width >= self.frame_width:
            raise ValueError(
                f"effector_width must be < frame_width = {self.frame_width} m, got {self.effector_width} m"
            )
        if self.effector_height >= self.frame_height:
            raise ValueError(
                f"effector_height must be < frame_height = {self.frame_height} m, got {self.effector_height} m"
            )

    @classmethod
    def from_workspace(
        cls,
        length: float,
        height: float,
        effector_width: float,
        effector_height: float,
        dimension_factor: float,
        pulley_radius: float,
    ) -> Robot:
        """Size the frame from a desired workspace (paper §3.1).

        The frame is the desired workspace scaled by ``dimension_factor``:
        W = k·length and H = k·height. The desired workspace is the set of
        effector *centres* ``[(W - length)/2, (W + length)/2] × [0, height]``
        (see :meth:`desired_workspace`): centred horizontally, because the
        robot is symmetric and tensions grow towards either side, and resting
        on the floor, because a suspended robot's cables go slack nowhere
        below the pulleys while tensions blow up as the effector rises
        towards the pulley line, so the margin belongs at the top.

        Parameters
        ----------
        length, height : float
            Desired workspace, horizontal and vertical (m), > 0.
        effector_width, effector_height : float
            The effector (m), > 0.
        dimension_factor : float
            k > 1, how much larger the frame is than the desired workspace.
        pulley_radius : float
            Drum radius (m), > 0.
        """
        _check_positive("length", length)
        _check_positive("height", height)
        if not (math.isfinite(dimension_factor) and dimension_factor > 1):
            raise ValueError(f"dimension_factor must be a finite number > 1, got {dimension_factor!r}")
        return cls(dimension_factor * length, dimension_factor * height, effector_width,
                   effector_height, pulley_radius)

    def desired_workspace(self, length: float, height: float) -> tuple[float, float, float, float]:
        """Bounds ``(x_min, x_max, y_min, y_max)`` (m) of a desired workspace
        of ``length × height`` placed as in :meth:`from_workspace`."""
        x0 = 0.5 * (self.frame_width - length)
        return x0, x0 + length, 0.0, height

    @property
    def span(self) -> float:
        """W - w (m): horizontal distance between the pulleys left once the
        effector's width is taken out; appears in every closed form."""
        return self.frame_width - self.effector_width


def cable_geometry(robot: Robot, x, y):
    """Horizontal and vertical legs of the cables at effector centre (x, y).

    Returns
    -------
    a : ndarray
        Horizontal leg of the left cables, x - w/2 (m) (eq. 1, L1x).
    b : ndarray
        Horizontal leg of the right cables, W - (x + w/2) (m) (eq. 1, L3x).
    d : ndarray
        Vertical leg of all cables, H - (y + h/2) (m) (eq. 1, L1y = L3y).
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    a = x - 0.5 * robot.effector_width
    b = robot.frame_width - x - 0.5 * robot.effector_width
    d = robot.frame_height - y - 0.5 * robot.effector_height
    return a, b, d


def inverse_kinematics(robot: Robot, x, y):
    """Cable lengths for an effector centre (x, y) (eq. 1).

    Parameters
    ----------
    robot : Robot
    x, y : array_like
        Effector centre (m); broadcast against each other.

    Returns
    -------
    l_left, l_right : ndarray
        L1 = L2 and L3 = L4 (m), from the pulley tangent points at (0, H) and
        (W, H) to the effector's corners.
    """
    a, b, d = cable_geometry(robot, x, y)
    return np.hypot(a, d), np.hypot(b, d)


def forward_kinematics(robot: Robot, l_left, l_right):
    """Effector centre from the two cable lengths (closed form).

    The two cables and the effector's top edge form a triangle with base
    W - w; with a = x - w/2 and d = H - y - h/2, ``l_left² = a² + d²`` and
    ``l_right² = (W - w - a)² + d²`` give
    ``a = (l_left² - l_right² + (W - w)²) / (2 (W - w))`` and
    ``d = +sqrt(l_left² - a²)`` (the effector hangs below the pulleys).

    Parameters
    ----------
    robot : Robot
    l_left, l_right : array_like
        Cable lengths (m); broadcast against each other.

    Returns
    -------
    x, y : ndarray or float
        Effector centre (m). Inside arrays, lengths that cannot close the
        triangle (``|l_left - l_right| > W - w`` or
        ``l_left + l_right < W - w``) or are not positive give NaN.

    Raises
    ------
    ValueError
        For scalar lengths that no pose can produce.
    """
    ll = np.asarray(l_left, dtype=float)
    lr = np.asarray(l_right, dtype=float)
    s = robot.span
    a = (ll**2 - lr**2 + s**2) / (2.0 * s)
    d2 = ll**2 - a**2
    ok = (ll > 0) & (lr > 0) & (d2 >= 0)
    if np.ndim(ok) == 0 and not ok:
        raise ValueError(
            f"cable lengths l_left={float(ll)!r} m, l_right={float(lr)!r} m are unreachable: they need "
            f"l_left, l_right > 0 and |l_left - l_right| <= W - w = {s} m <= l_left + l_right"
        )
    with np.errstate(invalid="ignore"):
        d = np.where(ok, np.sqrt(np.where(ok, d2, 0.0)), np.nan)
    a = np.where(ok, a, np.nan)
    x = a + 0.5 * robot.effector_width
    y = robot.frame_height - 0.5 * robot.effector_height - d
    if np.ndim(x) == 0:
        return float(x), float(y)
    return x, y


def joint_angles(robot: Robot, x, y, x0, y0):
    """Motor angles that take the effector from (x0, y0) to (x, y) (eq. 2).

    ``q_i = ΔL_i / r`` with ``ΔL_i = L_i(x, y) - L_i(x0, y0)``: a positive
    angle pays cable out.

    Returns
    -------
    q1, q2 : ndarray
        Angle of the left and the right drum (rad).
    """
    l1, l3 = inverse_kinematics(robot, x, y)
    l10, l30 = inverse_kinematics(robot, x0, y0)
    r = robot.pulley_radius
    return (l1 - l10) / r, (l3 - l30) / r


def inverse_jacobian(robot: Robot, x, y):
    """Inverse Jacobian J⁻¹ mapping [ẋ, ẏ] (m/s) to [q̇1, q̇2] (rad/s) (eq. 7–8).

    ``J⁻¹ = 1/r [[a/L1, -d/L1], [-b/L3, -d/L3]]`` with a, b, d the cable legs
    of :func:`cable_geometry`: the paper's eq. 8 with its w and h read as
    w/2 and h/2 and its second-row L2 read as L3 (the right cable).

    Returns
    -------
    ndarray, shape (..., 2, 2)
    """
    a, b, d = cable_geometry(robot, x, y)
    a, b, d = np.broadcast_arrays(a, b, d)
    l1 = np.hypot(a, d)
    l3 = np.hypot(b, d)
    r = robot.pulley_radius
    jinv = np.empty(a.shape + (2, 2))
    jinv[..., 0, 0] = a / (l1 * r)
    jinv[..., 0, 1] = -d / (l1 * r)
    jinv[..., 1, 0] = -b / (l3 * r)
    jinv[..., 1, 1] = -d / (l3 * r)
    return jinv
