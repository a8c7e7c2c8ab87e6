"""Figures for the chapters: one private module per chapter's topic.

Every figure has labelled axes with units. A plot function draws what the
package computed (a record or arrays, never a model run of its own) and takes
its axes through one helper, as python-control's plots do: ``ax=`` (one
matplotlib Axes) or ``axs=`` (several, in the panels' order); None draws on a
new figure. It returns what it drew on, in the form it takes it: the Axes
for ``ax=``, a 2-D ndarray of Axes (the panels' rows and columns) for
``axs=``; the figure is ``ax.figure``.

The robot and its kinematics (§2)
---------------------------------
draw_robot                  Draw the robot at effector centre (x, y): frame, pulleys, effector and the four cables.
plot_joints                 Joint space along a path: cable lengths, motor angles and motor speeds over time.

Workspace and tensions (§2.2)
-----------------------------
plot_workspace              The feasible workspace (effector centres, filled) in the frame, or several nested (Figs…
plot_tension_maps           Left and right per-side tensions over the grid, log colour scale with labelled contours.
plot_area_curves            Feasible area against the minimum and the maximum tension.

Sizing (§3.1)
-------------
SizingPlot                  The sizing figure (frame and tension map, motor line), its artists updated in place.
plot_static_vs_dynamic      Peak dynamic torque of fifth-order moves against move time, with the static sizing.
plot_motor_check            A motor's torque–speed line in both quadrants, with required operating points and move…

Identification (§3.3.1)
-----------------------
plot_step_data              One experiment: PWM and eq. 10 speed, or the speed beside each model's with residuals.
plot_fit_sensitivity        Fit (%) of the one-pole model against encoder resolution (left) and timing jitter…

Control, synchronisation and trajectories (§3.3.2–3.3.5)
--------------------------------------------------------
plot_responses              Simulated positions against time: unit steps, or a pattern's tracking (Fig. 14).
plot_filter_methods         Controller output after a unit step of the reference for each discretisation of one…
plot_synchronisation        Both motors' positions on the step experiment, with their time gap (counterpart of…
plot_spread_sweep           Step time gap (s) against the spread scale, one line per step height…
plot_quintic                Position, velocity and acceleration of a rest-to-rest quintic (counterpart of Fig. 16).

The moves (§4)
--------------
plot_desired_moves          Several moves' desired paths in the plane and their progress against time (two axes).
plot_simulated_move         Desired against simulated path, the distance from the path and the lag against time…
plot_gap_sweep              Largest deviation (% of the move) against the motors' time gap, one line per move.
plot_stretch_map            Magnitude of the stretch error over the workspace (colour, mm) and its direction…
plot_design_study           Required torque and feasible share against the dimension factor (two axes).
plot_loaded_moves           Each move's desired, load-free and loaded path (simulated, or filmed and tracked).

Sensitivity (§4, ours)
----------------------
plot_sensitivity            The loaded errors: maps over the moves' midpoints, or lines against each parameter.
"""

from ._control import plot_filter_methods, plot_quintic, plot_responses, plot_spread_sweep, plot_synchronisation
from ._identification import plot_fit_sensitivity, plot_step_data
from ._results import (
    plot_design_study,
    plot_desired_moves,
    plot_gap_sweep,
    plot_loaded_moves,
    plot_simulated_move,
    plot_stretch_map,
)
from ._robot import draw_robot, plot_joints
from ._sensitivity import plot_sensitivity
from ._sizing import SizingPlot, plot_motor_check, plot_static_vs_dynamic
from ._workspace import plot_area_curves, plot_tension_maps, plot_workspace

__all__ = [
    "draw_robot", "plot_joints", "plot_workspace", "plot_tension_maps", "plot_area_curves", "SizingPlot",
    "plot_static_vs_dynamic", "plot_motor_check", "plot_step_data", "plot_fit_sensitivity", "plot_responses",
    "plot_filter_methods", "plot_synchronisation", "plot_spread_sweep", "plot_quintic", "plot_desired_moves",
    "plot_simulated_move", "plot_gap_sweep", "plot_stretch_map", "plot_design_study", "plot_loaded_moves",
    "plot_sensitivity",
]
