"""The sizing program as an ipywidgets app (paper §3.1, Fig. 7), also served by Voilà.

``sizing_app()`` returns a widget with a slider for every Table 1 input, the
time law, the motor to check against (Table 3 by default) and an optional
drum inertia; its outputs (torque, speed, power, margins) and a figure update
live. Invalid or infeasible inputs show a readable message, never a traceback.
"""

from __future__ import annotations

import html
import io
from dataclasses import fields

import ipywidgets as widgets
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from PIL import Image

from .plots._sizing import SizingPlot
from .sizing import (
    RAD_S_PER_RPM,
    TIME_LAWS,
    MotorSpec,
    SizingInput,
    SizingResult,
    check_motor,
    move_profile,
    size_actuators,
)

__all__ = ["SizingApp", "sizing_app"]

# field -> (label, min, max, step)
_CONTROLS = {
    "workspace_length": ("Workspace length (m)", 0.1, 3.0, 0.01),
    "workspace_height": ("Workspace height (m)", 0.05, 2.0, 0.01),
    "effector_width": ("Effector width (m)", 0.01, 0.5, 0.005),
    "effector_height": ("Effector height (m)", 0.01, 0.3, 0.005),
    "payload": ("Payload (kg)", 0.1, 20.0, 0.1),
    "dimension_factor": ("Dimension factor", 1.01, 3.0, 0.01),
    "min_tension_factor": ("Min. tension factor", 0.0, 1.0, 0.01),
    "pulley_radius": ("Pulley radius (m)", 0.005, 0.2, 0.005),
    "x_initial": ("X initial (m)", 0.0, 3.0, 0.01),
    "x_final": ("X final (m)", 0.0, 3.0, 0.01),
    "y_initial": ("Y initial (m)", 0.0, 2.0, 0.01),
    "y_final": ("Y final (m)", 0.0, 2.0, 0.01),
    "move_time": ("Move time t (s)", 0.05, 10.0, 0.05),
}
_KEY = ("<p style='font-size:small'>Left: the frame (grey, pulleys as dots), the larger per-side static tension "
        "(colour; blank where a side would hold less than the minimum tension), the desired workspace (white "
        "dashes), the move (red, dot at its start) and the effector with its cables where the torque peaks "
        "(orange). Right: the motor's torque–speed line (black), the required peak torque at peak speed (red "
        "square) and each drum's (speed, torque) along the move (blue: left, green dashes: right).</p>")
_STYLE = {"description_width": "15em"}  # room for the longest label with its unit
_LAYOUT = {"width": "29em"}
# Columns keep their width and wrap under each other in a narrow page (the book's text column).
_COLUMN_LAYOUT = {"flex": "0 0 auto"}
_WRAP_LAYOUT = {"flex_flow": "row wrap"}
# The figure gets a row of its own, as wide as the page allows (beside the table it shrank to a thumbnail).
_IMAGE_LAYOUT = {"width": "100%", "max_width": "900px", "height": "auto", "object_fit": "contain"}


def _slider(label, lo, hi, step, value, css):
    s = widgets.FloatSlider(value=value, min=lo, max=hi, step=step, description=label, readout_format=".4g",
                            continuous_update=False, style=_STYLE, layout=_LAYOUT)
    s.add_class(css)
    return s


def _row(label, value, unit, css, digits=4):
    return (f"<tr><td>{label}</td><td style='text-align:right'><span class='{css}' data-value='{value!r}'>"
            f"{value:.{digits}g}</span></td><td>{unit}</td></tr>")


class SizingApp(widgets.VBox):
    """The sizing app: controls, an HTML table of outputs and the figure.

    Attributes
    ----------
    controls : dict
        SizingInput field name → its slider.
    time_law, stall_torque, free_speed_rpm, rotor_inertia : ipywidgets widgets
    output : ipywidgets.HTML
        The results; each number in a ``<span class="cdpr-…" data-value="…">``
        (``cdpr-torque``, ``cdpr-speed``, ``cdpr-speed-rpm``, ``cdpr-power``,
        ``cdpr-power-hp``, ``cdpr-dynamic-torque``, ``cdpr-motor-load``), or a
        ``<div class="cdpr-error">`` message.
    image : ipywidgets.Image
        The figure as PNG.
    result : SizingResult or None
        The last successful result; None while the inputs are infeasible.
    error : str
        The last message ('' when the inputs are fine).
    """

    def __init__(self, grid: tuple[int, int] = (96, 48), dpi: int = 100):
        defaults, motor = SizingInput(), MotorSpec.from_paper()
        self.controls = {name: _slider(*_CONTROLS[name], getattr(defaults, name), f"cdpr-{name.replace('_', '-')}")
                         for name in (f.name for f in fields(SizingInput))}
        self.time_law = widgets.ToggleButtons(options=TIME_LAWS, value="constant", description="Time law",
                                              style=_STYLE)
        self.stall_torque = _slider("Motor stall torque (N m)", 0.05, 20.0, 0.01, motor.stall_torque,
                                    "cdpr-stall-torque")
        self.free_speed_rpm = _slider("Motor free speed (rpm)", 5.0, 2000.0, 1.0,
                                      motor.free_speed / RAD_S_PER_RPM, "cdpr-free-speed")
        self.rotor_inertia = _slider("Drum inertia (kg m²)", 0.0, 0.05, 0.0005, 0.0, "cdpr-rotor-inertia")
        self.output = widgets.HTML(layout={"min_width": "26em"})
        self.output.add_class("cdpr-output")
        self.image = widgets.Image(format="png", layout=_IMAGE_LAYOUT)
        self.dpi = dpi
        self.plot = SizingPlot(Figure(figsize=(9.0, 3.4), dpi=dpi, layout="constrained"), grid=grid, legend=False)
        self._canvas = FigureCanvasAgg(self.plot.fig)
        self._layout_frozen = False
        self.result: SizingResult | None = None
        self.error = ""
        names = list(self.controls)
        left = widgets.VBox([self.controls[n] for n in names[:8]], layout=_COLUMN_LAYOUT)
        right = widgets.VBox([self.controls[n] for n in names[8:]]
                             + [self.stall_torque, self.free_speed_rpm, self.rotor_inertia], layout=_COLUMN_LAYOUT)
        for w in (*self.controls.values(), self.time_law, self.stall_torque, self.free_speed_rpm,
                  self.rotor_inertia):
            w.observe(self._on_change, names="value")
        super().__init__([widgets.HTML("<h3>Actuator sizing of a suspended planar cable robot</h3>"),
                          widgets.HBox([left, right], layout=_WRAP_LAYOUT), self.time_law,
                          self.output, self.image, widgets.HTML(_KEY)])
        self.update()

    def _on_change(self, _change=None):
        self.update()

    def inputs(self) -> SizingInput:
        """The SizingInput the sliders hold (raises ValueError if invalid)."""
        return SizingInput(**{name: float(w.value) for name, w in self.controls.items()})

    def compute(self):
        """Result, motor check and move profile for the current controls (raises ValueError)."""
        inp = self.inputs()
        motor = MotorSpec(float(self.stall_torque.value), float(self.free_speed_rpm.value) * RAD_S_PER_RPM,
                          "chosen motor")
        res = size_actuators(inp, self.time_law.value)
        prof = move_profile(inp, self.time_law.value, float(self.rotor_inertia.value), n=161)
        return res, motor, prof

    def update(self, draw: bool = True) -> None:
        """Recompute and show the outputs (and redraw the figure when ``draw``)."""
        try:
            res, motor, prof = self.compute()
        except ValueError as err:
            self.result, self.error = None, str(err)
            self.output.value = (f"<div class='cdpr-error' style='color:#a00;max-width:26em'><b>Cannot size this "
                                 f"robot:</b> {html.escape(str(err))}</div>")
            return
        self.result, self.error = res, ""
        self.output.value = self._table(res, motor, prof)
        if draw:
            self.redraw(res, motor, prof)

    def redraw(self, res, motor, prof) -> None:
        """Update the figure's artists and re-render it into :attr:`image`.

        The constrained layout is solved on the first draw only, then frozen:
        re-solving it costs more than the drawing itself. The Agg buffer goes
        to PNG through Pillow at low compression (cheaper than ``savefig``).
        """
        fig = self.plot.fig
        self.plot.update(res, motor, prof)
        if not self._layout_frozen:
            fig.draw_without_rendering()
            fig.set_layout_engine("none")
            self._layout_frozen = True
        self._canvas.draw()
        rgba = Image.frombuffer("RGBA", self._canvas.get_width_height(), self._canvas.buffer_rgba(),
                                "raw", "RGBA", 0, 1)
        buf = io.BytesIO()
        rgba.save(buf, format="png", compress_level=1)
        self.image.value = buf.getvalue()

    @staticmethod
    def _table(res, motor, prof) -> str:
        corner = res.check_motor(motor)
        path = check_motor(motor, prof.torque, prof.speed)
        dyn = float(abs(prof.torque).max())
        verdict = ("<span style='color:#070'>OK</span>" if corner.ok else "<span style='color:#a00'>over</span>")
        rows = [
            _row("Minimum torque required", res.torque, "N·m", "cdpr-torque"),
            _row("Maximum velocity", res.speed, "rad/s", "cdpr-speed"),
            _row("Maximum velocity", res.speed_rpm, "rpm", "cdpr-speed-rpm"),
            _row("Power", res.power, "W", "cdpr-power"),
            _row("Power", res.power_hp, "HP", "cdpr-power-hp"),
            _row("Peak torque on the move, with inertia", dyn, "N·m", "cdpr-dynamic-torque"),
            _row("Lowest tension (required)", res.min_tension, f"N ({res.min_tension_required:.4g})",
                 "cdpr-min-tension"),
            _row(f"Motor line load at the corner point ({verdict})", corner.load, "", "cdpr-motor-load"),
            _row("Motor torque margin at peak speed", 100 * corner.torque_margin, "%", "cdpr-torque-margin"),
            _row("Motor line load along the move", path.load, "", "cdpr-path-load"),
        ]
        frame = (f"Frame {res.robot.frame_width:.4g} m × {res.robot.frame_height:.4g} m; torque peaks on the "
                 f"{res.peak_side} drum at ({res.peak_location[0]:.3g}, {res.peak_location[1]:.3g}) m")
        return f"<table class='cdpr-results'>{''.join(rows)}</table><p style='font-size:small'>{frame}</p>"


def sizing_app(**kwargs) -> SizingApp:
    """The sizing app (see :class:`SizingApp`); display it in a notebook or serve it with Voilà."""
    return SizingApp(**kwargs)
