"""Cable stretch: the effector's static position error from elastic nylon lines (paper §4).

The paper names the cables' elongation as one source of its measured error
but gives neither the line's material data nor its diameter. This module
models each cable as a linear spring of axial stiffness ``EA`` (N) over its
free length and asks how far the effector sags from where the kinematics
put it.

Stiffness used
--------------
``E = 2.5 GPa`` and a ``0.5 mm`` line, so ``EA ≈ 491 N`` (:class:`cdpr.Robot`'s ``cable_modulus`` and
``cable_diameter`` defaults, its ``cable_stiffness``).
Nylon 6,6's tensile modulus is listed as 1.59–3.79 GPa in Callister &
Rethwisch, *Materials Science and Engineering: An Introduction*, Appendix B,
Table B.2; 2.5 GPa is inside that range and is typical of drawn nylon
monofilament (fishing line). The 0.5 mm diameter is our assumption: the
paper says only "a nylon cable" (§3.2). Both are parameters, and the error
scales as ``1/EA``.

Model
-----
Each side's tension ``T`` (the sum over its two cables, eq. 6) is shared by
two equal lines, so a side's line stretches by
``δL = (T/2)·(L + L_extra)/EA`` with ``L`` the free length from the top
pulley to the effector (eq. 1) and ``L_extra`` the run from the top pulley
down to the drum (the motors stand at floor level, §3.2; default: the frame
height). Two ways to turn stretch into position error:

- ``method="jacobian"`` (first order): tensions and lengths at the commanded
  point, ``δp = J·δq`` with ``δq = δL/r`` and ``J = (J⁻¹)⁻¹`` from
  :func:`cdpr.inverse_jacobian`.
- ``method="exact"`` (default): the elastostatic equilibrium. The effector
  settles at the point ``p`` whose cable lengths equal the commanded ones
  plus the stretch under the tensions *at p*; found by the fixed-point
  iteration ``p ← FK(L_cmd + δL(p))``, which converges in ~20 steps.

Near the top of the workspace the cables are shallow, tensions are large and
a millimetre of stretch moves the effector by centimetres: there the first
order overestimates the sag (the effector drops to where tensions are
smaller), so maps use the exact equilibrium and the Jacobian serves as the
small-stretch check. The effector is a point mass (no tilt).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import integer, non_negative, one_of, positive
from .kinematics import forward_kinematics, inverse_jacobian, inverse_kinematics
from .robot import Robot
from .statics import GRAVITY, WorkspaceResult, _mask, cable_tensions

__all__ = ["stretch_map"]


def _stretch(robot: Robot, x: ArrayLike, y: ArrayLike, mass: float, ea: float, extra: float,
             g: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Per-side line stretch (m) at effector centre (x, y) and the tensions there."""
    t_left, t_right = cable_tensions(robot, x, y, mass, g)
    l_left, l_right = inverse_kinematics(robot, x, y)
    return 0.5 * t_left * (l_left + extra) / ea, 0.5 * t_right * (l_right + extra) / ea


def _stretch_error(robot: Robot, x: ArrayLike, y: ArrayLike, mass: float, extra_length: float | None = None,
                   g: float = GRAVITY, method: str = "exact",
                   tol: float = 1e-10, max_iter: int = 200) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Static displacement of the effector caused by the cables' stretch.

    Parameters
    ----------
    robot : Robot
        The robot's geometry and its cables' line (``cable_stiffness``).
    x, y : array_like
        Commanded effector centre (m); broadcast.
    mass : float
        Effector plus payload (kg), ≥ 0.
    extra_length : float, optional
        Loaded cable between the top pulley and the drum (m), ≥ 0; default
        ``robot.frame_height`` (drums at floor level).
    g : float
        Gravity (m/s²).
    method : {"exact", "jacobian"}
        Elastostatic equilibrium, or its first-order (Jacobian) estimate.
    tol : float
        Convergence of the exact iteration: largest step (m).
    max_iter : int
        Iterations allowed.

    Returns
    -------
    dx, dy : ndarray
        Displacement of the effector from the commanded point (m); ``dy < 0``
        is a sag.

    Raises
    ------
    TypeError
        For an argument of the wrong type.
    ValueError
        For a bad ``extra_length`` or ``method``, or if the exact iteration
        does not converge (a line so soft that the effector would fall out of
        the workspace).
    """
    extra = robot.frame_height if extra_length is None else non_negative("extra_length", extra_length, "m")
    one_of("method", method, ("exact", "jacobian"))
    tol, max_iter = positive("tol", tol, "m"), integer("max_iter", max_iter, lo=1)
    x, y = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
    ea = robot.cable_stiffness
    if method == "jacobian":
        dq = np.stack(_stretch(robot, x, y, mass, ea, extra, g), axis=-1) / robot.pulley_radius
        dp = np.einsum("...ij,...j->...i", np.linalg.inv(inverse_jacobian(robot, x, y)), dq)
        return dp[..., 0], dp[..., 1]
    l_left, l_right = inverse_kinematics(robot, x, y)
    px: float | NDArray[np.float64] = x
    py: float | NDArray[np.float64] = y
    for _ in range(max_iter):
        s_left, s_right = _stretch(robot, px, py, mass, ea, extra, g)
        nx, ny = forward_kinematics(robot, l_left + s_left, l_right + s_right)
        step = np.hypot(nx - px, ny - py)
        px, py = nx, ny
        if np.all(step < tol):
            return np.asarray(px - x), np.asarray(py - y)
    raise ValueError(f"the stretch equilibrium did not converge in {max_iter} iterations: the line "
                     f"(EA = {ea:.4g} N) is too soft for mass = {mass} kg here; use a stiffer cable")


def stretch_map(robot: Robot, mass: float, bounds: tuple[float, float, float, float] | None = None, n: int = 61,
                extra_length: float | None = None, method: str = "exact",
                x: ArrayLike | None = None, y: ArrayLike | None = None) -> WorkspaceResult:
    """Static displacement of the effector caused by the cables' stretch, on an ``n × n`` grid over
    ``bounds = (x_min, x_max, y_min, y_max)`` (m), or at the effector centres (``x``, ``y``).

    For a grid use the desired workspace, e.g. ``robot.desired_workspace(0.9, 0.3)``; the bounds must keep the
    effector's corners between and below the pulleys.

    Parameters
    ----------
    robot : Robot
        The robot's geometry and its cables' line (``cable_modulus``, ``cable_diameter``).
    mass : float
        Effector plus payload (kg), ≥ 0.
    bounds : (float, float, float, float), optional
        ``(x_min, x_max, y_min, y_max)`` of the grid of effector centres (m); give it or ``x`` and ``y``.
    n : int
        Grid points per axis, ≥ 2.
    extra_length : float, optional
        Loaded cable between the top pulley and the drum (m), ≥ 0; default ``robot.frame_height`` (drums at
        floor level).
    method : {"exact", "jacobian"}
        Elastostatic equilibrium, or its first-order (Jacobian) estimate.
    x, y : array_like, optional
        Commanded effector centres (m), broadcast, in place of the grid.

    Returns
    -------
    WorkspaceResult
        The centres (``x``, ``y``: the grid in ``numpy.meshgrid`` order, or the points), their tensions and where
        both are positive (``mask``, ``area``: over the grid; NaN at given points), and the stretch: ``dx``, ``dy``,
        ``magnitude``.

    Raises
    ------
    TypeError
        For an argument of the wrong type.
    ValueError
        For bad bounds, ``extra_length`` or ``method``, for both or neither of ``bounds`` and (``x``, ``y``), or
        if the exact iteration does not converge (a line so soft that the effector would fall out of the
        workspace).
    """
    if (bounds is None) == (x is None or y is None):
        raise ValueError("give either bounds (a grid) or both x and y (the effector centres), not both or neither")
    if bounds is None:
        px, py = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
        return _stretch_result(robot, px, py, mass, _stretch_error(robot, px, py, mass, extra_length,
                                                                    method=method), math.nan)
    x_min, x_max, y_min, y_max = bounds
    w2, h2 = 0.5 * robot.effector_width, 0.5 * robot.effector_height
    if not (w2 < x_min < x_max < robot.frame_width - w2 and y_min < y_max < robot.frame_height - h2):
        raise ValueError(f"bounds must satisfy {w2} < x_min < x_max < {robot.frame_width - w2} and "
                         f"y_min < y_max < {robot.frame_height - h2} (m), got {bounds!r}")
    n = integer("n", n, lo=2)
    gx, gy = np.meshgrid(np.linspace(x_min, x_max, n), np.linspace(y_min, y_max, n))
    cell = (gx[0, 1] - gx[0, 0]) * (gy[1, 0] - gy[0, 0])
    return _stretch_result(robot, gx, gy, mass, _stretch_error(robot, gx, gy, mass, extra_length,
                                                                method=method), cell)


def _stretch_result(robot: Robot, x: NDArray[np.float64], y: NDArray[np.float64], mass: float,
                    d: tuple[NDArray[np.float64], NDArray[np.float64]], cell_area: float) -> WorkspaceResult:
    """The stretch map's record: the tensions at the centres (x, y) (m), where both are positive (the area over
    cells of ``cell_area`` m², NaN for given points) and the displacement ``d = (dx, dy)`` (m)."""
    t_left, t_right = cable_tensions(robot, x, y, mass)
    mask = _mask(t_left, t_right, 0.0, math.inf)
    return WorkspaceResult(x, y, mask, t_left, t_right, float(mask.sum()) * cell_area, 0.0, math.inf,
                           mass=float(mass), dx=d[0], dy=d[1])
