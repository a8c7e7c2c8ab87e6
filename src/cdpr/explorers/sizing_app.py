"""The sizing explorer: the paper's §3.1 program (Fig. 7) as an ipywidgets app, also served by Voilà.

A slider and a typed-in box for every Table 1 input, the reading of the
paper (:data:`cdpr.sizing.SIZING_READINGS`), the time law, the motor to check
against (Table 3 by default) and an optional drum inertia; the outputs
(torque, speed, power, margins) and the figure update live. Invalid or
infeasible inputs show a readable message, never a traceback.
"""

from __future__ import annotations

from dataclasses import replace
from typing import ClassVar

import ipywidgets as widgets

import cdpr
from cdpr.plots import SizingPlot

from ._layout import Explorer, FigureView, NumberInput, choice, keep_steady, steady_limits
from .where import _where_line

__all__ = ["SizingApp"]

# SizingInput field -> (label, min, max, step), grouped as the app shows them
_GROUPS = {
    "Desired workspace and frame": {
        "workspace_length": ("Workspace length (m)", 0.1, 3.0, 0.01),
        "workspace_height": ("Workspace height (m)", 0.05, 2.0, 0.01),
        "dimension_factor": ("Dimension factor", 1.01, 3.0, 0.01),
        "pulley_radius": ("Pulley radius (m)", 0.005, 0.2, 0.005),
    },
    "Effector and payload": {
        "effector_width": ("Effector width (m)", 0.01, 0.5, 0.005),
        "effector_height": ("Effector height (m)", 0.01, 0.3, 0.005),
        "payload": ("Payload (kg)", 0.1, 20.0, 0.1),
        "min_tension_factor": ("Min. tension factor", 0.0, 1.0, 0.01),
    },
    "Move (in the desired workspace)": {
        "x_initial": ("X initial (m)", 0.0, 3.0, 0.01),
        "y_initial": ("Y initial (m)", 0.0, 2.0, 0.01),
        "x_final": ("X final (m)", 0.0, 3.0, 0.01),
        "y_final": ("Y final (m)", 0.0, 2.0, 0.01),
        "move_time": ("Move time t (s)", 0.05, 10.0, 0.05),
    },
}
_KEY = ("Left: the frame (grey, pulleys as dots), the larger per-side static tension (colour; blank where a side "
        "would hold less than the minimum tension), the desired workspace (white dashes), the move (red, dot at its "
        "start) and the effector with its cables where the torque peaks (orange). Right: the motor's torque–speed "
        "line (black), each drum's (speed, torque) along the move (blue: left, green dashes: right), which the verdict "
        "checks, and the corner, peak torque with peak speed (red square), a conservative bound while lifting.")
_INSIDE = "the move's ends must lie in the desired workspace: move the point or enlarge the workspace ('Workspace {}')"


def _verdict(checks: dict[str, cdpr.sizing.MotorCheck]) -> str:
    """The along-path verdict (the move as set), then the corner bound (lifting) and the holding bound, each named."""
    path, corner = checks["path"], checks["corner"]
    state = (("<span style='color:#070'>Along the path the motor carries the move</span>", "≤") if path.ok else
             ("<span class='cdpr-warning'>Along the path the motor is short</span>", ">"))
    bound = "within the line" if corner.ok else "over the line, as a bound that pairs two peaks may be"
    return (f"{state[0]} (move as set, worst instant "
            f"<span class='cdpr-path-quadrant'>{path.quadrant}</span>: load {path.load:.3f} {state[1]} 1). Corner "
            f"bound, peak torque with peak speed while lifting: {corner.load:.3f}, {bound}; holding the peak "
            f"torque at rest, the bound while braking: {checks['rest'].load:.3f} of the stall torque")


class SizingApp(Explorer):
    """The sizing explorer: inputs grouped under headings, the results table and the figure side by side.

    Parameters
    ----------
    grid : (int, int)
        Tension-map points along x and y.
    dpi : int
        Resolution of the figure (dots per inch).

    Attributes
    ----------
    controls : dict
        SizingInput number field → its :class:`NumberInput` (CSS class ``cdpr-<field>``).
    reading, time_law : ipywidgets.ToggleButtons
    stall_torque, free_speed_rpm, rotor_inertia : NumberInput
        The motor checked and the drum inertia.
    output : ipywidgets.HTML
        Each number in a ``<span class="cdpr-…" data-value="…">`` (``cdpr-torque``,
        ``cdpr-speed``, ``cdpr-speed-rpm``, ``cdpr-power``, ``cdpr-power-hp``,
        ``cdpr-dynamic-torque``, ``cdpr-min-tension``, ``cdpr-path-load``, ``cdpr-path-torque-margin``,
        ``cdpr-reverse-load``, ``cdpr-corner-load``, ``cdpr-rest-load``), or a ``<div class="cdpr-error">``
        message.
    image : ipywidgets.Image
        The figure as PNG.
    result : cdpr.sizing.SizingResult or None
        The last successful sizing, with its tension map (``workspace``); None while the inputs are infeasible.
    checks : dict of str to cdpr.sizing.MotorCheck
        That sizing's motor checks (:func:`cdpr.motor_checks`), the along-path convention the verdict leads with.
    error : str
        The last message ('' when the inputs are fine).
    """

    title = "Actuator sizing of a suspended planar cable robot"
    notebook = "sizing_app.ipynb"
    purpose = "The torque, speed and power a move asks of the motors, checked against the paper's motor."
    chapter = "3.1 Parametric design"
    page = "notebooks/04_parametric_design.html"

    what_fails = "Cannot size this robot"
    hints: ClassVar[dict[str, str]] = {
        **{f"{axis}_{end}": _INSIDE.format("length (m)" if axis == "x" else "height (m)")
           for axis in "xy" for end in ("initial", "final")},
        "dimension_factor": "raise 'Dimension factor', or make the effector or the workspace smaller"}

    def __init__(self, grid: tuple[int, int] = (96, 48), dpi: int = 100):
        defaults, motor = cdpr.SizingInput(), cdpr.MotorSpec.from_paper()
        self.controls = {name: NumberInput(*spec, getattr(defaults, name), name)
                         for group in _GROUPS.values() for name, spec in group.items()}
        self.reading = choice(widgets.ToggleButtons, cdpr.sizing.SIZING_READINGS, defaults.reading, "Reading",
                              "reading")
        self.time_law = choice(widgets.ToggleButtons, cdpr.model.TIME_LAWS, "constant", "Time law", "time_law")
        self.stall_torque = NumberInput("Stall torque (N m)", 0.05, 20.0, 0.01, motor.stall_torque,
                                        "stall_torque")
        self.free_speed_rpm = NumberInput("Free speed (rpm)", 5.0, 2000.0, 1.0,
                                          cdpr.units.rad_s_to_rpm(motor.free_speed), "free_speed")
        self.rotor_inertia = NumberInput("Drum inertia (kg m²)", 0.0, 0.05, 0.0005, 0.0, "rotor_inertia")
        self.grid = grid
        view = FigureView((6.4, 3.0), dpi)
        self.plot = SizingPlot(view.fig.subplots(1, 2, width_ratios=[2.0, 1.0]), legend=False)
        self.image = view.image
        groups = [(title, [self.controls[n] for n in names]) for title, names in _GROUPS.items()]
        groups[0][1].append(self.reading)
        groups[2][1].append(self.time_law)
        groups.append(("Motor to check", [self.stall_torque, self.free_speed_rpm, self.rotor_inertia]))
        self._build(groups, view,
                    _KEY + _where_line(self.notebook))
        self.watch(*self.controls.values(), self.reading, self.time_law, self.stall_torque, self.free_speed_rpm,
                   self.rotor_inertia)
        self.checks: dict[str, cdpr.sizing.MotorCheck] = {}
        self.update()

    def inputs(self) -> cdpr.SizingInput:
        """The SizingInput the controls hold (raises ValueError if invalid)."""
        return cdpr.SizingInput(reading=self.reading.value,
                                **{name: float(w.value) for name, w in self.controls.items()})

    def motor(self) -> cdpr.MotorSpec:
        """The motor the controls describe."""
        return cdpr.MotorSpec(float(self.stall_torque.value), cdpr.units.rpm_to_rad_s(float(self.free_speed_rpm.value)),
                              "chosen motor")

    def compute(self) -> cdpr.sizing.SizingResult:
        """Sizing with the move's arrays and its tension map (``workspace``) for the current controls (raises
        ValueError); the motor checks go to :attr:`checks`."""
        inp = self.inputs()
        inertia, motor = float(self.rotor_inertia.value), self.motor()
        res = cdpr.size_actuators(inp, self.time_law.value, rotor_inertia=inertia)
        ws = cdpr.feasible_workspace(res.robot, inp.payload, t_min=res.min_tension_required, n=self.grid)
        self.checks = cdpr.motor_checks(res, motor, inertia)
        return replace(res, workspace=ws)

    def rows(self, result: cdpr.sizing.SizingResult) -> list[tuple[str, float, str, str]]:
        res, chk = result, self.checks
        return [
            ("Minimum torque required", res.torque, "N·m", "torque"),
            ("Maximum velocity", res.speed, "rad/s", "speed"),
            ("Maximum velocity", res.speed_rpm, "rpm", "speed_rpm"),
            ("Power", res.power, "W", "power"),
            ("Power", res.power_hp, "HP", "power_hp"),
            ("Peak torque on the move, with inertia", float(abs(res.drum_torque).max()), "N·m", "dynamic_torque"),
            ("Lowest tension", res.min_tension, f"N (required {res.min_tension_required:.4g})", "min_tension"),
            (chk["path"].label, chk["path"].load, f"({chk['path'].quadrant})", "path_load"),
            ("Motor torque margin along the path", 100 * chk["path"].torque_margin, "%", "path_torque_margin"),
            (chk["reverse"].label, chk["reverse"].load, f"({chk['reverse'].quadrant})", "reverse_load"),
            (chk["corner"].label, chk["corner"].load, "", "corner_load"),
            (chk["rest"].label, chk["rest"].load, "", "rest_load"),
        ]

    def notes(self, result: cdpr.sizing.SizingResult) -> str:
        res = result
        return (f"<p>{_verdict(self.checks)}. Frame {res.robot.frame_width:.4g} m × "
                f"{res.robot.frame_height:.4g} m; torque peaks on the {res.peak_side} drum at "
                f"({res.peak_location[0]:.3g}, {res.peak_location[1]:.3g}) m.</p>")

    def redraw(self, result: cdpr.sizing.SizingResult) -> None:
        """Update the figure's artists for ``result`` and the motor of the inputs (rendered by :meth:`update`).

        Parameters
        ----------
        result : cdpr.sizing.SizingResult
            What :meth:`compute` returned, with its ``workspace``.
        """
        axes = (self.plot.ax_frame, self.plot.ax_motor)
        before = [(ax.get_xlim(), ax.get_ylim()) for ax in axes]
        clim = self.plot.image.get_clim()
        assert result.workspace is not None  # compute() attaches it
        self.plot.update(result, result.workspace, self.motor(), result)
        if self.figure.full_draws:  # after the first draw, the limits and the colour scale stay while they fit
            for ax, old in zip(axes, before, strict=True):
                steady_limits(ax, old)
            self.plot.image.set_clim(*keep_steady(clim, self.plot.image.get_clim()))

