"""The sizing explorer: the paper's §3.1 program (Fig. 7) as an ipywidgets app, also served by Voilà.

A slider and a typed-in box for every Table 1 input, the reading of the
paper (:data:`cdpr.SIZING_READINGS`), the time law, the motor to check
against (Table 3 by default) and an optional drum inertia; the outputs
(torque, speed, power, margins) and the figure update live. Invalid or
infeasible inputs show a readable message, never a traceback.
"""

from __future__ import annotations

from dataclasses import dataclass

import ipywidgets as widgets

import cdpr
from cdpr.plots import SizingPlot

from ._layout import Explorer, FigureView, NumberInput, choice

__all__ = ["SizingApp", "SizingComputation", "sizing_app"]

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
        "line (black), the required peak torque at peak speed (red square) and each drum's (speed, torque) along "
        "the move (blue: left, green dashes: right). Run it live with <code>make app</code> (Voilà) or "
        "<code>make lab</code>.")


@dataclass(frozen=True)
class SizingComputation:
    """What the sizing explorer shows: the sizing, the motor checked and the move's profile.

    Attributes
    ----------
    sizing : cdpr.SizingResult
    motor : cdpr.MotorSpec
    profile : cdpr.MoveProfile
        Torque and speed of each drum along the move, with the drum inertia.
    """

    sizing: cdpr.SizingResult
    motor: cdpr.MotorSpec
    profile: cdpr.MoveProfile

    def __iter__(self):
        return iter((self.sizing, self.motor, self.profile))


def _path_check(result: SizingComputation) -> cdpr.MotorCheck:
    """The motor checked along the move (:func:`cdpr.check_motor` at the profile's torque and winding speed; the
    drop is then braking)."""
    return cdpr.check_motor(result.motor, result.profile.torque, result.profile.winding_speed)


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
        ``cdpr-dynamic-torque``, ``cdpr-min-tension``, ``cdpr-motor-load``, ``cdpr-torque-margin``,
        ``cdpr-path-load``), or a ``<div class="cdpr-error">`` message.
    image : ipywidgets.Image
        The figure as PNG.
    result : SizingComputation or None
        The last successful computation; None while the inputs are infeasible.
    error : str
        The last message ('' when the inputs are fine).
    """

    what_fails = "Cannot size this robot"

    def __init__(self, grid: tuple[int, int] = (96, 48), dpi: int = 100):
        defaults, motor = cdpr.SizingInput(), cdpr.MotorSpec.from_paper()
        self.controls = {name: NumberInput(*spec, getattr(defaults, name), name)
                         for group in _GROUPS.values() for name, spec in group.items()}
        self.reading = choice(widgets.ToggleButtons, cdpr.SIZING_READINGS, defaults.reading, "Reading",
                              "reading")
        self.time_law = choice(widgets.ToggleButtons, cdpr.TIME_LAWS, "constant", "Time law", "time_law")
        self.stall_torque = NumberInput("Stall torque (N m)", 0.05, 20.0, 0.01, motor.stall_torque,
                                        "stall_torque")
        self.free_speed_rpm = NumberInput("Free speed (rpm)", 5.0, 2000.0, 1.0,
                                          motor.free_speed / cdpr.units.RAD_PER_S_PER_RPM, "free_speed")
        self.rotor_inertia = NumberInput("Drum inertia (kg m²)", 0.0, 0.05, 0.0005, 0.0, "rotor_inertia")
        view = FigureView((6.4, 3.0), dpi)
        self.plot = SizingPlot(view.fig, grid=grid, legend=False)
        self.image = view.image
        groups = [(title, [self.controls[n] for n in names]) for title, names in _GROUPS.items()]
        groups[0][1].append(self.reading)
        groups[2][1].append(self.time_law)
        groups.append(("Motor to check", [self.stall_torque, self.free_speed_rpm, self.rotor_inertia]))
        self._build("Actuator sizing of a suspended planar cable robot", groups, view, _KEY)
        self.watch(*self.controls.values(), self.reading, self.time_law, self.stall_torque, self.free_speed_rpm,
                   self.rotor_inertia)
        self.update()

    @property
    def sizing(self) -> cdpr.SizingResult | None:
        """The last successful sizing (None while the inputs are infeasible)."""
        return None if self.result is None else self.result.sizing

    def inputs(self) -> cdpr.SizingInput:
        """The SizingInput the controls hold (raises ValueError if invalid)."""
        return cdpr.SizingInput(reading=self.reading.value,
                                **{name: float(w.value) for name, w in self.controls.items()})

    def motor(self) -> cdpr.MotorSpec:
        """The motor the controls describe."""
        return cdpr.MotorSpec(float(self.stall_torque.value), cdpr.units.rpm_to_rad_s(float(self.free_speed_rpm.value)),
                              "chosen motor")

    def compute(self) -> SizingComputation:
        """Sizing, motor and move profile for the current controls (raises ValueError)."""
        inp = self.inputs()
        res = cdpr.size_actuators(inp, self.time_law.value)
        prof = cdpr.move_profile(inp, self.time_law.value, float(self.rotor_inertia.value), n=161)
        return SizingComputation(res, self.motor(), prof)

    def rows(self, result: SizingComputation) -> list[tuple[str, float, str, str]]:
        res, motor, prof = result
        corner = res.check_motor(motor)
        path = _path_check(result)
        return [
            ("Minimum torque required", res.torque, "N·m", "torque"),
            ("Maximum velocity", res.speed, "rad/s", "speed"),
            ("Maximum velocity", res.speed_rpm, "rpm", "speed_rpm"),
            ("Power", res.power, "W", "power"),
            ("Power", res.power_hp, "HP", "power_hp"),
            ("Peak torque on the move, with inertia", float(abs(prof.torque).max()), "N·m", "dynamic_torque"),
            ("Lowest tension", res.min_tension, f"N (required {res.min_tension_required:.4g})", "min_tension"),
            ("Motor line load, corner point", corner.load, "", "motor_load"),
            ("Motor torque margin at peak speed", 100 * corner.torque_margin, "%", "torque_margin"),
            ("Motor line load along the move", path.load, "", "path_load"),
        ]

    def notes(self, result: SizingComputation) -> str:
        res, motor, _ = result
        ok = res.check_motor(motor).ok
        verdict = ("<span style='color:#070'>the motor clears the corner point</span>" if ok else
                   "<span class='cdpr-warning'>the motor is short of the corner point (load > 1)</span>")
        quadrant = _path_check(result).quadrant
        return (f"<p>{verdict}. Frame {res.robot.frame_width:.4g} m × "
                f"{res.robot.frame_height:.4g} m; torque peaks on the {res.peak_side} drum at "
                f"({res.peak_location[0]:.3g}, {res.peak_location[1]:.3g}) m. Along the move the motor is most "
                f"loaded <span class='cdpr-path-quadrant'>{quadrant}</span>.</p>")

    def redraw(self, result: SizingComputation) -> None:
        """Update the figure's artists for ``result`` (rendered by :meth:`update`).

        Parameters
        ----------
        result : SizingComputation
            What :meth:`compute` returned.
        """
        self.plot.update(*result)


def sizing_app(**kwargs) -> SizingApp:
    """The sizing explorer (see :class:`SizingApp`); display it in a notebook or serve it with Voilà.

    Parameters
    ----------
    **kwargs
        Passed on to :class:`SizingApp` (``grid``, ``dpi``).
    """
    return SizingApp(**kwargs)
