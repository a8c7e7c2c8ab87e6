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
draw_frame                  Draw the frame (W × H) and its two top pulleys (radius r), optionally a desired…
draw_robot                  Draw the robot at effector centre (x, y): frame, pulleys, effector and the four cables.
plot_joint_path             Cable lengths and motor angles (from the first pose) along a path of effector centres.
plot_joint_speeds           Motor speeds over time for one or more cases.

Workspace and tensions (§2.2)
-----------------------------
plot_workspace              The feasible workspace of ``ws`` (effector centres, filled) inside the robot's frame.
plot_workspace_family       Nested feasible workspaces, e.g. for a family of tension limits (Figs 5 and 6).
plot_tension_maps           Left and right per-side tensions over the grid, log colour scale with labelled contours.
plot_area_curves            Feasible area against the minimum and the maximum tension.

Sizing (§3.1)
-------------
SizingPlot                  A two-panel sizing figure whose artists are updated in place (fast redraws).
sizing_figure               A SizingPlot of ``result``, its panels stacked (a page's width each).
plot_static_vs_dynamic      Peak dynamic torque of fifth-order moves against move time, with the static sizing.
plot_motor_check            A motor's torque–speed line in both quadrants, with required operating points and move…

Identification (§3.3.1)
-----------------------
plot_step_data              PWM input (top) and eq. 10 speed (bottom, °/s and rpm) of one experiment.
plot_model_fit              Measured speed with each model's simulated speed (top) and the residuals (bottom).
plot_fit_sensitivity        Fit (%) of the one-pole model against encoder resolution (left) and timing jitter…

Control, synchronisation and trajectories (§3.3.2–3.3.5)
--------------------------------------------------------
plot_loop_steps             The unit steps the loop figures were read from (cdpr.control.LoopResult.t, ``y``).
plot_filter_methods         Controller output after a unit step of the reference for each discretisation of one…
plot_pattern_tracking       The pattern reference (counterpart of Fig. 14) and each controller's simulated…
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
plot_loaded_moves           Each move's desired path, its load-free and its loaded simulated path (one square axis…

Sensitivity (§4, ours)
----------------------
plot_placement_sensitivity  One map per direction and measure: the loaded error against the move's midpoint (mm).
plot_parameter_sensitivity  The loaded errors of every direction against each parameter (one column per parameter).

The filmed paths (§4)
---------------------
plot_video_moves            Each move's desired path, the load-free drives' path through the direct kinematics…

Shared
------
COLUMN_WIDTH                Width (inches) of a figure drawn for the book's column (about 690 px at the inline…
column_grid                 (rows, columns) of ``n`` panels in the book's column.
"""

from ._common import COLUMN_WIDTH, column_grid
from ._control import (
    plot_filter_methods,
    plot_loop_steps,
    plot_pattern_tracking,
    plot_quintic,
    plot_spread_sweep,
    plot_synchronisation,
)
from ._identification import plot_fit_sensitivity, plot_model_fit, plot_step_data
from ._results import (
    plot_design_study,
    plot_desired_moves,
    plot_gap_sweep,
    plot_loaded_moves,
    plot_simulated_move,
    plot_stretch_map,
)
from ._robot import draw_frame, draw_robot, plot_joint_path, plot_joint_speeds
from ._sensitivity import plot_parameter_sensitivity, plot_placement_sensitivity
from ._sizing import SizingPlot, plot_motor_check, plot_static_vs_dynamic, sizing_figure
from ._video import plot_video_moves
from ._workspace import plot_area_curves, plot_tension_maps, plot_workspace, plot_workspace_family

__all__ = [
    "draw_frame", "draw_robot", "plot_joint_path", "plot_joint_speeds", "plot_workspace", "plot_workspace_family",
    "plot_tension_maps", "plot_area_curves", "SizingPlot", "sizing_figure", "plot_static_vs_dynamic",
    "plot_motor_check", "plot_step_data", "plot_model_fit", "plot_fit_sensitivity", "plot_loop_steps",
    "plot_filter_methods", "plot_pattern_tracking", "plot_synchronisation", "plot_spread_sweep", "plot_quintic",
    "plot_desired_moves", "plot_simulated_move", "plot_gap_sweep", "plot_stretch_map", "plot_design_study",
    "plot_loaded_moves", "plot_placement_sensitivity", "plot_parameter_sensitivity", "plot_video_moves",
    "COLUMN_WIDTH", "column_grid",
]
