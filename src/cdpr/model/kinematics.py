"""Geometry and kinematics of the suspended planar CDPR (paper §2.1, §2.3).

Coordinates follow the paper's Fig. 1: origin at the frame's bottom-left
corner, y up; the two top pulleys at (0, H) and (W, H); (x, y) is the
centre of the rectangular effector of width w and height h. The left cables
(1, 2) attach at the effector's top-left corner (x - w/2, y + h/2), the right
cables (3, 4) at its top-right corner (x + w/2, y + h/2); L1 = L2 and
L3 = L4, so one motor winds each pair. All lengths in metres, angles in
radians, speeds in m/s and rad/s.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .robot import Robot

__all__ = [
    "cable_angles",
    "inverse_kinematics",
    "forward_kinematics",
    "joint_angles",
    "inverse_jacobian",
    "joint_speeds",
]


def cable_angles(robot: Robot, x: ArrayLike, y: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Angles of the left and right cables from the horizontal (eq. 4), in rad.

    Measured at the effector's corner, anticlockwise from the +x axis, to the
    cable's pulley: ``θ1 = atan2(d, -a)`` (the left pair, towards (0, H)) and
    ``θ3 = atan2(d, b)`` (the right pair, towards (W, H)), with a, b, d the
    legs of :meth:`Robot.cable_geometry`. Between and below the pulleys
    (a, b, d > 0) that is eq. 4 with its ``W/2`` read as ``w/2``:
    ``θ1 = π - atan(d/a)``, ``θ3 = atan(d/b)`` (:func:`cdpr.model.symbolic.equation_study`).
    The cables' unit vectors are ``(cos θ, sin θ)``, those of eq. 5.

    Parameters
    ----------
    robot : Robot
    x, y : array_like
        Effector centre (m); broadcast against each other.

    Returns
    -------
    theta1, theta3 : ndarray
        θ1 = θ2 of the left cables, in (π/2, π) between and below the pulleys, and θ3 = θ4 of the right
        cables, in (0, π/2) (rad).

    Examples
    --------
    At (0.7, 0.1) both cables run along a 3-4-5 triangle (a = b = 0.6 m, d = 0.8 m):
    θ3 = atan(4/3) = 0.9273 rad and θ1 = π - θ3 = 2.2143 rad:

    >>> import cdpr
    >>> robot = cdpr.Robot(1.4, 1.0, 0.2, 0.2, 0.05)  # W, H, w, h, r (m)
    >>> [round(float(v), 4) for v in cdpr.cable_angles(robot, 0.7, 0.1)]
    [2.2143, 0.9273]
    """
    a, b, d = robot.cable_geometry(x, y)
    return np.arctan2(d, -a), np.arctan2(d, b)


def inverse_kinematics(robot: Robot, x: ArrayLike, y: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Cable lengths for an effector centre (x, y) (eq. 1).

    Parameters
    ----------
    robot : Robot
    x, y : array_like
        Effector centre (m); broadcast against each other.

    Returns
    -------
    l_left, l_right : ndarray
        L1 = L2 and L3 = L4 (m), from the pulley points (0, H) and (W, H) to
        the effector's top corners.

    Examples
    --------
    At the centre (0.7, 0.65) each cable's legs are a = 0.7 - 0.1 = 0.6 m and d = 1 - 0.65 - 0.1 = 0.25 m,
    so L = sqrt(0.6² + 0.25²) = 0.65 m (the 5-12-13 triangle):

    >>> import cdpr
    >>> robot = cdpr.Robot(1.4, 1.0, 0.2, 0.2, 0.05)  # W, H, w, h, r (m)
    >>> [float(v) for v in cdpr.inverse_kinematics(robot, 0.7, 0.65)]
    [0.65, 0.65]
    """
    a, b, d = robot.cable_geometry(x, y)
    return np.hypot(a, d), np.hypot(b, d)


def forward_kinematics(robot: Robot, l_left: ArrayLike,
                       l_right: ArrayLike) -> tuple[float, float] | tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Effector centre from the two cable lengths (closed form).

    The two cables and the effector's top edge form a triangle with base
    W - w; with a = x - w/2 and d = H - y - h/2, ``l_left² = a² + d²`` and
    ``l_right² = (W - w - a)² + d²`` give
    ``a = (l_left² - l_right² + (W - w)²) / (2 (W - w))`` and
    ``d = +sqrt((l_left - a)(l_left + a))`` (the effector hangs below the
    pulleys).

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
        ``l_left + l_right < W - w``), are not positive or not finite give
        NaN.

    Raises
    ------
    ValueError
        For scalar lengths that no pose can produce.

    Examples
    --------
    Two 1 m cables over legs a = b = 0.6 m close the 3-4-5 triangle with d = 0.8 m, i.e. y = 1 - 0.8 - 0.1:

    >>> import cdpr
    >>> robot = cdpr.Robot(1.4, 1.0, 0.2, 0.2, 0.05)  # W, H, w, h, r (m)
    >>> [round(float(v), 12) for v in cdpr.forward_kinematics(robot, 1.0, 1.0)]
    [0.7, 0.1]
    """
    ll = np.asarray(l_left, dtype=float)
    lr = np.asarray(l_right, dtype=float)
    s = robot.span
    with np.errstate(invalid="ignore", over="ignore"):
        a = (ll - lr) * (ll + lr) / (2.0 * s) + 0.5 * s
        d2 = (ll - a) * (ll + a)
        ok = (ll > 0) & (lr > 0) & np.isfinite(ll) & np.isfinite(lr) & (d2 >= 0)
    if np.ndim(ok) == 0 and not ok:
        raise ValueError(
            f"cable lengths l_left={float(ll)!r} m, l_right={float(lr)!r} m are unreachable: they must be "
            f"finite, > 0 and satisfy |l_left - l_right| <= W - w = {s} m <= l_left + l_right"
        )
    d = np.where(ok, np.sqrt(np.where(ok, d2, 0.0)), np.nan)
    a = np.where(ok, a, np.nan)
    x = a + 0.5 * robot.effector_width
    y = robot.frame_height - 0.5 * robot.effector_height - d
    if np.ndim(x) == 0:
        return float(x), float(y)
    return x, y


def joint_angles(robot: Robot, x: ArrayLike, y: ArrayLike, x0: ArrayLike,
                 y0: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Motor angles that take the effector from (x0, y0) to (x, y) (eq. 2).

    ``q_i = ΔL_i / r`` with ``ΔL_i = L_i(x, y) - L_i(x0, y0)``: a positive
    angle pays cable out.

    The sign is the opposite of the paper's: eq. 2 defines
    ``ΔL = l_actual - l_desired``, the length still to be wound in to reach
    the target, while here ``ΔL`` is the length paid out to reach it. We
    keep it flipped because every rate of the package follows from it with
    one convention: ``q̇ = J⁻¹ [ẋ, ẏ]`` (eq. 7) is the time derivative of this
    ``q`` (the paper's sign would make eq. 7 carry a minus), and positive
    drum speeds pay cable out throughout (:func:`joint_speeds`,
    the ``drum_speed`` of :class:`cdpr.sizing.SizingResult`). The paper's angle is ``-q``.

    Parameters
    ----------
    robot : Robot
    x, y : array_like
        Target effector centre (m).
    x0, y0 : array_like
        Start effector centre (m), where both angles are zero; all four broadcast.

    Returns
    -------
    q1, q2 : ndarray
        Angle of the left and the right drum (rad).

    Examples
    --------
    Lowering the effector from (0.7, 0.65) to (0.7, 0.1) pays out 1.0 - 0.65 = 0.35 m of each cable
    (see :func:`inverse_kinematics`), 0.35 / 0.05 = 7 rad of each drum:

    >>> import cdpr
    >>> robot = cdpr.Robot(1.4, 1.0, 0.2, 0.2, 0.05)  # W, H, w, h, r (m)
    >>> [round(float(v), 12) for v in cdpr.joint_angles(robot, 0.7, 0.1, 0.7, 0.65)]
    [7.0, 7.0]
    """
    l1, l3 = inverse_kinematics(robot, x, y)
    l10, l30 = inverse_kinematics(robot, x0, y0)
    r = robot.pulley_radius
    return (l1 - l10) / r, (l3 - l30) / r


def inverse_jacobian(robot: Robot, x: ArrayLike, y: ArrayLike, printed: bool = False) -> NDArray[np.float64]:
    """Inverse Jacobian J⁻¹ mapping [ẋ, ẏ] (m/s) to [q̇1, q̇2] (rad/s) (eq. 7–8), or as printed.

    ``J⁻¹ = 1/r [[a/L1, -d/L1], [-b/L3, -d/L3]]`` with a, b, d the cable legs
    of :meth:`Robot.cable_geometry`: the paper's eq. 8 with its w and h read as
    w/2 and h/2 and its second-row L2 read as L3 (the right cable); see
    :mod:`cdpr.model.symbolic` for the derivation.

    With ``printed=True``, eq. 8 *as printed* (the ``"paper"`` sizing reading):
    ``1/r [[(x - w)/L1, (y + h - H)/L1], [(x + w - W)/L2, (y + h - H)/L2]]``
    with L1 = L2 the left cable's length (eq. 1). It differs from the derived
    J⁻¹ by reading w and h where the corner's offsets w/2 and h/2 belong, and
    L2 where L3 belongs; on the centreline x = W/2 of a vertical move only the
    h → h/2 difference is left.

    Parameters
    ----------
    robot : Robot
    x, y : array_like
        Effector centre (m); broadcast.
    printed : bool
        Eq. 8 as the paper prints it in place of the derived J⁻¹.

    Returns
    -------
    ndarray, shape (..., 2, 2)
        In rad/m. NaN where a cable (the left one if ``printed``) has zero length.

    Examples
    --------
    At (0.7, 0.1) the legs are a = b = 0.6 m, d = 0.8 m and L1 = L3 = 1 m, so J⁻¹ = 20 [[0.6, -0.8], [-0.6, -0.8]]:

    >>> import cdpr
    >>> robot = cdpr.Robot(1.4, 1.0, 0.2, 0.2, 0.05)  # W, H, w, h, r (m)
    >>> cdpr.inverse_jacobian(robot, 0.7, 0.1)
    array([[ 12., -16.],
           [-12., -16.]])
    """
    if printed:
        return _printed_inverse_jacobian(robot, x, y)
    a, b, d = np.broadcast_arrays(*robot.cable_geometry(x, y))
    l1 = np.hypot(a, d) * robot.pulley_radius
    l3 = np.hypot(b, d) * robot.pulley_radius
    with np.errstate(divide="ignore", invalid="ignore"):
        return _matrices(a / l1, -d / l1, -b / l3, -d / l3)


def _matrices(m00: NDArray[np.float64], m01: NDArray[np.float64], m10: NDArray[np.float64],
              m11: NDArray[np.float64]) -> NDArray[np.float64]:
    """2×2 matrices of shape (..., 2, 2) from their four entries, broadcast together."""
    m00, m01, m10, m11 = np.broadcast_arrays(m00, m01, m10, m11)
    return np.stack([np.stack([m00, m01], axis=-1), np.stack([m10, m11], axis=-1)], axis=-2)


def _printed_inverse_jacobian(robot: Robot, x: ArrayLike, y: ArrayLike) -> NDArray[np.float64]:
    """The paper's eq. 8 *as printed* (rad/m): :func:`inverse_jacobian` with ``printed=True``; its sympy form is
    ``cdpr.model.symbolic``'s."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    a, _, d = robot.cable_geometry(x, y)
    l1 = np.hypot(a, d) * robot.pulley_radius
    dy = y + robot.effector_height - robot.frame_height
    with np.errstate(divide="ignore", invalid="ignore"):
        return _matrices((x - robot.effector_width) / l1, dy / l1,
                         (x + robot.effector_width - robot.frame_width) / l1, dy / l1)


def joint_speeds(robot: Robot, x: ArrayLike, y: ArrayLike, vx: ArrayLike, vy: ArrayLike,
                 jacobian: Callable[[Robot, ArrayLike, ArrayLike], NDArray[np.float64]] | None = None,
                 ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Motor speeds for an effector moving at (vx, vy) through (x, y) (eq. 7): ``q̇ = J⁻¹ [ẋ, ẏ]``.

    Parameters
    ----------
    robot : Robot
    x, y : array_like
        Effector centre (m).
    vx, vy : array_like
        Effector velocity (m/s); all four broadcast together.
    jacobian : callable, optional
        ``jacobian(robot, x, y)`` giving J⁻¹ (rad/m, shape (..., 2, 2)): :func:`inverse_jacobian` (the default,
        eq. 8 derived) or ``functools.partial(inverse_jacobian, printed=True)`` (eq. 8 as printed, the ``"paper"``
        sizing reading).

    Returns
    -------
    qd1, qd2 : ndarray
        Speeds of the left and right drums (rad/s); positive pays cable out.

    Examples
    --------
    Rising at 0.2 m/s through (0.7, 0.1), where J⁻¹'s second column is [-16, -16] rad/m (see
    :func:`inverse_jacobian`), winds both drums in at 16 · 0.2 = 3.2 rad/s:

    >>> import cdpr
    >>> robot = cdpr.Robot(1.4, 1.0, 0.2, 0.2, 0.05)  # W, H, w, h, r (m)
    >>> [float(v) for v in cdpr.joint_speeds(robot, 0.7, 0.1, 0.0, 0.2)]
    [-3.2, -3.2]
    """
    jinv = (jacobian or inverse_jacobian)(robot, x, y)
    vx = np.asarray(vx, dtype=float)
    vy = np.asarray(vy, dtype=float)
    return jinv[..., 0, 0] * vx + jinv[..., 0, 1] * vy, jinv[..., 1, 0] * vx + jinv[..., 1, 1] * vy

