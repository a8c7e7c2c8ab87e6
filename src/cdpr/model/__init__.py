"""The robot's model (paper §2): its geometry, kinematics, statics and workspace, trajectories and cable stretch.

``cdpr.model.symbolic`` (sympy) loads on first use.

The robot (Fig. 1, Table 1)
---------------------------
Robot                     A suspended planar CDPR with two motors and four cables (and their line's stiffness).

Kinematics (eqs. 1–2, 4, 7–8)
-----------------------------
cable_angles              Angles of the left and right cables from the horizontal (eq. 4), in rad.
inverse_kinematics        Cable lengths for an effector centre (x, y) (eq. 1).
forward_kinematics        Effector centre from the two cable lengths (closed form).
joint_angles              Motor angles that take the effector from (x0, y0) to (x, y) (eq. 2).
inverse_jacobian          Inverse Jacobian J⁻¹ mapping [ẋ, ẏ] (m/s) to [q̇1, q̇2] (rad/s) (eq. 7–8), or as printed.
joint_speeds              Motor speeds for an effector moving at (vx, vy) through (x, y) (eq. 7).

Statics and workspace (eqs. 3, 5–6)
-----------------------------------
GRAVITY                   Standard gravity (m/s²).
cable_tensions            Per-side cable tensions holding the effector still at (x, y) (eq. 4–6).
drum_load_torques         Torque each side's cables apply to their drum with the effector at (x, y) (N·m): ``T r``.
load_torques_at_lengths   drum_load_torques for one pose given by its cable lengths, on plain floats (N·m).
is_feasible               Whether the effector can hang still at (x, y).
WorkspaceResult           A map over effector centres: where the tensions are feasible, how far the stretch moves it.
feasible_workspace        The effector centres where both tensions lie in ``(t_min, t_max]`` (eq. 3).

Trajectories (§3.3.5)
---------------------
TIME_LAWS                 The time laws of a straight move.
quintic                   Rest-to-rest fifth-order polynomial from ``q0`` to ``qf``.
QuinticResult             A rest-to-rest quintic sampled over its move, with its peaks (quintic_profile).
quintic_profile           quintic from 0 to ``dq`` sampled at ``n`` evenly spaced times over ``[0, duration]``.
straight_path             Position, velocity and acceleration along a straight move from ``start`` to ``end``.

Cable stretch (§4, ours)
------------------------
stretch_map               Static displacement of the effector caused by the cables' stretch, on a grid or at given…
"""

import importlib as _importlib
import types as _types

from .elasticity import stretch_map
from .kinematics import (
    cable_angles,
    forward_kinematics,
    inverse_jacobian,
    inverse_kinematics,
    joint_angles,
    joint_speeds,
)
from .robot import Robot
from .statics import (
    GRAVITY,
    WorkspaceResult,
    cable_tensions,
    drum_load_torques,
    feasible_workspace,
    is_feasible,
    load_torques_at_lengths,
)
from .trajectory import TIME_LAWS, QuinticResult, quintic, quintic_profile, straight_path

__all__ = [
    "Robot", "cable_angles", "inverse_kinematics", "forward_kinematics",
    "joint_angles", "inverse_jacobian", "joint_speeds", "GRAVITY", "cable_tensions",
    "drum_load_torques", "load_torques_at_lengths", "is_feasible", "WorkspaceResult", "feasible_workspace",
    "TIME_LAWS", "quintic", "QuinticResult", "quintic_profile", "straight_path",
    "stretch_map",
]


def __getattr__(name: str) -> _types.ModuleType:
    if name == "symbolic":  # sympy is slow to import: loaded on first use
        return _importlib.import_module(f"{__name__}.symbolic")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
