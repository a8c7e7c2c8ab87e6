"""The moves explorer (chapter 4): a straight move of the Table 1 robot through the two motor drives.

Start and end points, duration and time law (the fifth-order law of §3.3.5
or constant speed, :data:`cdpr.model.TIME_LAWS`), the motors' time gap, payload and
whether its weight loads the drums go to :func:`cdpr.simulate_move`; the cable
stiffness to :func:`cdpr.motion.stretch_share`.
Shown: the desired against the simulated path (with and without the
cables' stretch), the deviation from the path over time, and each drum's
commanded and actual angle.
"""

from __future__ import annotations

import base64
import io
import math
import re
from dataclasses import replace
from typing import ClassVar

import ipywidgets as widgets
import numpy as np
from matplotlib.figure import Figure

import cdpr
from cdpr.units import m_to_mm

from ._layout import Explorer, FigureView, InputError, NumberInput, choice, steady_autoscale
from .where import _where_line

__all__ = ["MovesApp"]

#: Time law (:data:`cdpr.model.TIME_LAWS`, the paper's first) → how the notes name it.
_LAW_TEXT = {"quintic": "fifth-order time law", "constant": "constant speed"}

_KEY = ("Top: the effector centre's path in the frame (mm), desired (black dashes), simulated through the drives "
        "(blue) and that path displaced by the cables' stretch (orange; axes not to scale, so the deviation shows). "
        "Middle: distance from the desired path over time. Bottom: each drum's commanded angle (thin) and actual "
        "angle (thick).")


class MovesApp(Explorer):
    """The moves explorer.

    Parameters
    ----------
    dpi : int
        Resolution of the figure (dots per inch).

    Attributes
    ----------
    controls : dict
        Name → :class:`NumberInput`: ``x_start``, ``y_start``, ``x_end``, ``y_end`` (m), ``duration``,
        ``gap`` (s), ``youngs_modulus`` (GPa), ``diameter`` (mm), ``payload`` (kg).
    time_law : ipywidgets.ToggleButtons
        ``"quintic"`` (the paper's) or ``"constant"`` (speed).
    elastic, load : ipywidgets.Checkbox
        Stretchy cables; the payload's weight loads the drums.
    feasible : tuple of bool
        Whether the start and the end of the last move computed keep both tensions > 0
        (:func:`cdpr.model.is_feasible`); the result itself is the :class:`cdpr.motion.MoveResult`, with its
        ``stretched`` path for elastic cables (:func:`cdpr.motion.stretch_share`).
    numbers : dict
        ``max_deviation`` (mm), ``max_deviation_percent`` (%), ``final_error`` (mm), ``max_tracking_error`` (mm),
        ``peak_command_left``, ``peak_command_right`` (°), ``peak_load_torque`` (N·m) and, with elastic cables,
        ``stretch_deviation`` and ``combined_deviation`` (mm).
    """

    title = "A straight move of the Table 1 robot"
    notebook = "moves.ipynb"
    purpose = "A straight move through both drives: the desired and the simulated path, and the error."
    chapter = "4 Results"
    page = "notebooks/08_results.html"

    what_fails = "Cannot simulate this move"
    phrases: ClassVar[dict[str, str]] = {
        "mass": "'Payload (kg)'", "start": "the start point ('Start x (m)', 'Start y (m)')",
        "end": "the end point ('End x (m)', 'End y (m)')",
        "initial_load": "the PWM that holds the payload at the start",
        "use a stiffer cable": "use a stiffer cable (raise 'Young's modulus (GPa)' or 'Diameter (mm)')"}
    hints: ClassVar[dict[str, str]] = {
        "gap": "the right motor's delay must stay within the move's duration: shorten the delay or lengthen the move"}

    def __init__(self, dpi: int = 100):
        self.robot = cdpr.table1_robot()
        move = cdpr.paper_moves(self.robot)["horizontal"]
        step = 0.001
        x_lo, x_hi, y_lo, y_hi = self.robot.centre_bounds
        x_lo, x_hi, y_hi = x_lo + step, x_hi - step, y_hi - step  # strictly inside: corners below the pulleys
        line = self.robot  # its cables' line: the assumed nylon
        groups = {
            "Move (effector centre)": {
                "x_start": ("Start x (m)", x_lo, x_hi, step, move.start[0]),
                "y_start": ("Start y (m)", y_lo, y_hi, step, move.start[1]),
                "x_end": ("End x (m)", x_lo, x_hi, step, move.end[0]),
                "y_end": ("End y (m)", y_lo, y_hi, step, move.end[1]),
                "duration": ("Duration (s)", 0.2, 10.0, 0.05, cdpr.motion.Move.DURATION)},
            "Motors": {"gap": ("Right motor late by (s)", -1.0, 1.0, 0.005, 0.0)},
            "Cables": {"youngs_modulus": ("Young's modulus (GPa)", 0.1, 10.0, 0.05, line.cable_modulus / 1e9),
                       "diameter": ("Diameter (mm)", 0.1, 3.0, 0.05, m_to_mm(line.cable_diameter))},
            "Payload": {"payload": ("Payload (kg)", 0.0, 5.0, 0.05, cdpr.Robot.payload_mass())},
        }
        self.controls = {name: NumberInput(*spec, name) for g in groups.values() for name, spec in g.items()}
        self.time_law = choice(widgets.ToggleButtons, tuple(_LAW_TEXT), "quintic", "Time law", "time_law")
        self.elastic = widgets.Checkbox(value=True, description="Elastic cables (stretch)", indent=False)
        self.elastic.add_class("cdpr-elastic")
        self.load = widgets.Checkbox(value=True, description="The payload's weight loads the drums", indent=False)
        self.load.add_class("cdpr-load")
        self.download = widgets.HTML()
        self.download.add_class("cdpr-download-box")
        view = FigureView((6.0, 6.4), dpi)
        self._init_plot(view.fig)
        layout = [(title, [self.controls[n] for n in names]) for title, names in groups.items()]
        layout[0][1].append(self.time_law)
        layout[2][1].insert(0, self.elastic)
        layout[3][1].append(self.load)
        self._build(layout, view, _KEY + _where_line(self.notebook),
                    (self.download,))
        self.watch(*self.controls.values(), self.time_law, self.elastic, self.load)
        self.feasible: tuple[bool, ...] = (True, True)
        self.update()

    def value(self, name: str) -> float:
        """The current value of control ``name``.

        Parameters
        ----------
        name : str
            A key of :attr:`controls`.
        """
        return float(self.controls[name].value)

    def cable(self) -> cdpr.Robot | None:
        """The robot with the cables' line the controls describe; None for rigid cables."""
        if not self.elastic.value:
            return None
        return replace(self.robot, cable_modulus=self.value("youngs_modulus") * 1e9,
                       cable_diameter=self.value("diameter") * 1e-3)

    def compute(self) -> cdpr.motion.MoveResult:
        """Simulate the move and the cables' stretch (the result's ``stretched`` fields; raises ValueError for
        invalid inputs); whether its ends are feasible goes to :attr:`feasible`."""
        v, rob, mass = self.value, self.robot, self.value("payload")
        start, end = (v("x_start"), v("y_start")), (v("x_end"), v("y_end"))
        if math.dist(start, end) == 0:
            raise InputError(f"the end point must differ from the start point, both are ({start[0]:.4g}, "
                             f"{start[1]:.4g}) m: move 'End x (m)' or 'End y (m)'")
        if self.load.value:
            self._check_hold(start, mass)
        res = cdpr.simulate_move(rob, start, end, v("duration"), gap=v("gap"), mass=mass,
                                 load=bool(self.load.value), time_law=self.time_law.value)
        cable = self.cable()
        if cable is not None:
            res = cdpr.motion.stretch_share(cable, res, mass)
        self.feasible = tuple(bool(cdpr.model.is_feasible(rob, *p, mass)) for p in (start, end))
        return res

    def _check_hold(self, start: tuple[float, float], mass: float) -> None:
        """Refuse, in the user's words, a payload a motor cannot hold at the start within its PWM limit."""
        limit = cdpr.DriveParams().u_limit
        if limit is None:
            return
        torques = cdpr.model.drum_load_torques(self.robot, *start, mass)
        # PWM % that holds each drum's load torque
        pwm = [abs(float(cdpr.identification.load_input(tq))) for tq in torques]
        for side, need in zip(("left", "right"), pwm, strict=True):
            if need > limit:
                raise InputError(
                    f"the {side} motor cannot hold {mass:g} kg here: it would need {need:.0f} % PWM at the start "
                    f"(at most {limit:g} %); lighten 'Payload (kg)' or untick '{self.load.description}'")

    def say(self, err: Exception | str) -> str:
        """The package's message in the user's words; a pose the cables cannot reach said as such.

        Parameters
        ----------
        err : Exception or str
            A package's ValueError, or a message.
        """
        text = str(err)
        if "close no pose" in text:
            lengths = [float(v) for v in re.findall(r"l_(?:left|right)=([-\d.e+]+)", text)]
            return (f"the drums pay out cable lengths (left {lengths[0]:.3f} m, right {lengths[1]:.3f} m) that "
                    "no pose of the effector fits, so a cable would go slack; make 'Right motor late by (s)' "
                    "smaller or the move longer")
        return super().say(err)

    def csv(self, result: cdpr.motion.MoveResult) -> str:
        """The desired and simulated paths of ``result`` as CSV text (SI units, one row per sample).

        Parameters
        ----------
        result : cdpr.motion.MoveResult
            What :meth:`compute` returned.

        Returns
        -------
        str
            Columns ``time_s``, ``desired_x_m``, ``desired_y_m``, ``simulated_x_m``, ``simulated_y_m``,
            ``deviation_m`` and, with elastic cables, ``stretched_x_m``, ``stretched_y_m``.
        """
        m = result
        columns = {"time_s": m.t, "desired_x_m": m.desired[0], "desired_y_m": m.desired[1],
                   "simulated_x_m": m.simulated[0], "simulated_y_m": m.simulated[1], "deviation_m": m.deviation}
        if m.stretched.size:
            columns |= {"stretched_x_m": m.stretched[0], "stretched_y_m": m.stretched[1]}
        buf = io.StringIO()
        np.savetxt(buf, np.column_stack(list(columns.values())), fmt="%.9g", delimiter=",",
                   header=",".join(columns), comments="")
        return buf.getvalue()

    def shown(self, result: cdpr.motion.MoveResult) -> None:
        """Offer the paths shown as a CSV download (:meth:`csv`).

        Parameters
        ----------
        result : cdpr.motion.MoveResult
            What :meth:`compute` returned.
        """
        payload = base64.b64encode(self.csv(result).encode("ascii")).decode("ascii")
        self.download.value = (f"<p><a download='move_paths.csv' class='cdpr-download' "
                               f"href='data:text/csv;base64,{payload}'>Download the desired and simulated paths "
                               "(CSV)</a></p>")

    def rows(self, result: cdpr.motion.MoveResult) -> list[tuple[str, float, str, str]]:
        m = result
        peak = np.rad2deg(np.abs(m.q_reference).max(axis=1))
        rows = [("Largest deviation from the path", m_to_mm(m.max_deviation), "mm", "max_deviation"),
                ("… in % of the move's length", m.max_deviation_percent, "%", "max_deviation_percent"),
                ("End-point error", m_to_mm(m.final_error), "mm", "final_error"),
                ("Largest tracking error", m_to_mm(m.max_tracking_error), "mm", "max_tracking_error"),
                ("Peak command, left drum", peak[0], "°", "peak_command_left"),
                ("Peak command, right drum", peak[1], "°", "peak_command_right"),
                ("Peak load torque on a drum", 0.0 if m.load_torque is None else float(np.abs(m.load_torque).max()),
                 "N·m", "peak_load_torque")]
        if m.stretched.size:
            rows += [("Deviation from the stretch alone", m_to_mm(m.stretch_alone), "mm", "stretch_deviation"),
                     ("Deviation, drives + stretch", m_to_mm(m.max_stretched_deviation), "mm", "combined_deviation")]
        return rows

    def notes(self, result: cdpr.motion.MoveResult) -> str:
        m = result
        bad = [name for name, ok in zip(("start", "end"), self.feasible, strict=True) if not ok]
        warn = (f"<p class='cdpr-warning'>The {' and '.join(bad)} point is outside the feasible workspace "
                f"(a cable would go slack with {self.value('payload'):g} kg).</p>" if bad else "")
        return (f"{warn}<p>{m_to_mm(m.length):.4g} mm from ({m.start[0]:.3f}, "
                f"{m.start[1]:.3f}) m to ({m.end[0]:.3f}, {m.end[1]:.3f}) m in {m.duration:g} s, "
                f"{_LAW_TEXT[self.time_law.value]}, Table 4's PD on eq. 12 for each drum.</p>")

    # ----------------------------------------------------------- figure
    def _init_plot(self, fig: Figure) -> None:
        self._ax_path, self._ax_dev, self._ax_drum = fig.subplots(3, 1, height_ratios=[1.3, 0.8, 1.0])
        ax = self._ax_path
        (self._desired,) = ax.plot([], [], "k--", lw=1.0)
        (self._simulated,) = ax.plot([], [], color="tab:blue", lw=1.4)
        (self._stretched,) = ax.plot([], [], color="tab:orange", lw=1.0)
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
        (self._dev,) = self._ax_dev.plot([], [], color="tab:blue", lw=1.2)
        (self._dev_stretch,) = self._ax_dev.plot([], [], color="tab:orange", lw=1.0)
        self._ax_dev.set_ylabel("deviation (mm)")
        self._drums = []
        for color in ("tab:blue", "tab:green"):
            ref, = self._ax_drum.plot([], [], color=color, lw=0.8)
            act, = self._ax_drum.plot([], [], color=color, lw=2.0, alpha=0.6)
            self._drums.append((ref, act))
        self._ax_drum.set_ylabel("drum angle (°)\nblue left, green right")
        self._ax_drum.set_xlabel("time (s)")

    def redraw(self, result: cdpr.motion.MoveResult) -> None:
        """Update the path, deviation and drum plots for ``result`` (rendered by :meth:`update`).

        Parameters
        ----------
        result : cdpr.motion.MoveResult
            What :meth:`compute` returned.
        """
        m = result
        self._desired.set_data(*m_to_mm(m.desired))
        self._simulated.set_data(*m_to_mm(m.simulated))
        self._dev.set_data(m.t, m_to_mm(m.deviation))
        if not m.stretched.size:
            self._stretched.set_data([], [])
            self._dev_stretch.set_data([], [])
        else:
            self._stretched.set_data(*m_to_mm(m.stretched))
            self._dev_stretch.set_data(m.t, m_to_mm(m.stretched_deviation))
        for (ref, act), q_ref, q in zip(self._drums, m.q_reference, m.q_motor, strict=True):
            ref.set_data(m.t, np.rad2deg(q_ref))
            act.set_data(m.t, np.rad2deg(q))
        for ax in (self._ax_path, self._ax_dev, self._ax_drum):
            steady_autoscale(ax, headroom=0.2 if self.figure.full_draws else 0.0)  # the first fits its data

