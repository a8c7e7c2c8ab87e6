"""The tuning explorer (chapter 3.3.2): a PID, PI or PD on the motor, its discrete closed-loop step.

Gains come from sliders, from Table 4 (:func:`cdpr.paper_gains`), from a
settling-time and damping specification through :func:`cdpr.tune_controller`, or
from a controller saved here (``controller_json``); the controller is
discretised by :func:`cdpr.control.pid_tf` and closed around the plant (eq. 12,
``cdpr.paper_motor().position_tf``, or a model identified in the
identification explorer) by :func:`cdpr.control.closed_loop`. Shown: the step
response and the control effort (PWM %) it takes, settling time and overshoot
(:func:`cdpr.control.loop_metrics`), ITAE and ê of the step (:func:`cdpr.itae`,
:func:`cdpr.relative_error`), the open loop's Bode plot with its gain and phase
margins (``control.frequency_response``; the margins as ``control.stability_margins`` gives them), the
closed-loop poles, a warning when the loop is unstable, and the controller to
download (JSON) with its difference equation (:func:`cdpr.control.difference_equation`).
Everything is computed in :meth:`TuningApp.compute`; the figure only draws it.
"""

from __future__ import annotations

import base64
import html
import json
import math
from dataclasses import dataclass
from typing import Any

import control as ct
import ipywidgets as widgets
import numpy as np
from matplotlib.figure import Figure
from scipy.optimize import brentq

import cdpr
from cdpr.units import PAPER_DT

from ..control.pid import _discrete_response
from ..identification.datafile import plant_from_json
from ._layout import Explorer, FigureView, NumberInput, choice, error_box, keep_steady
from .where import _where_line

__all__ = ["TuningApp", "LoopView", "controller_json", "controller_from_json"]

_PAPER_PLANT = "eq. 12 (paper)"
_IDENTIFIED = "identified model"
_KEY = ("Top left: the discrete closed loop's response to a step of the position reference (the output between "
        "samples is not drawn); dashes: the 2 % band. Top right: the PWM the controller asks for during that step "
        "(dashes: the ±100 % the motor driver can give). Middle and bottom left: the Bode plot of the open loop "
        "(controller times the sampled plant) up to the Nyquist frequency; dotted: the phase crossover, where the "
        "gain margin is read (red), and the gain crossover, where the phase margin is read (green); their values "
        "are in the table. Right: the closed-loop poles in the z-plane with the "
        "unit circle; a pole outside it makes the loop unstable.")
_GAINS = {"P": ("P (PWM % per °)", 0.0, 3.0, 0.0005),
          "I": ("I (PWM % per ° s)", 0.0, 0.1, 0.00001),
          "D": ("D (PWM % s per °)", 0.0, 1.0, 0.0005),
          "N": ("N, filter (rad/s)", 1.0, 1000.0, 0.1)}
#: The Discretisation menu: label → the method of :func:`cdpr.control.pid_tf`.
_METHODS = (("backward Euler", "backward_euler"), ("forward Euler", "forward_euler"), ("Tustin", "tustin"),
            ("matched", "matched"))
_METHOD_LABEL = {v: k for k, v in _METHODS}
_DIVERGED = 1e6  # an unstable response is drawn until it grows past this
_BODE_POINTS = 200
_CONTROLLER_KIND = "cdpr controller"


@dataclass(frozen=True)
class LoopView:
    """What the tuning explorer shows, all computed by :meth:`TuningApp.compute`.

    Attributes
    ----------
    gains : cdpr.PIDGains
    controller : control.TransferFunction
        Discrete controller.
    plant : control.TransferFunction
        Continuous position plant.
    t, y : ndarray
        Step response of the closed loop at the samples (unit step reference).
    effort : ndarray
        The controller's output during that step (PWM % per degree of step).
    poles : ndarray
        Closed-loop z-plane poles.
    metrics : cdpr.control.LoopResult or None
        None when the loop is unstable.
    itae : float
        ITAE of the step response (eq. 13, position unit · s²); NaN when unstable.
    relative_error : float
        ê of the step response (eq. 14, %); NaN when unstable.
    omega, magnitude, phase : ndarray
        The open loop's frequency response: rad/s (up to the Nyquist frequency), gain (ratio), phase (degrees,
        unwrapped).
    gain_margin, phase_margin : float
        The open loop's stability margins (as ``control.stability_margins`` gives them): gain margin (ratio;
        inf: none), phase margin (degrees; inf: none).
    phase_crossover, gain_crossover : float
        Where they are measured, rad/s (NaN: no crossover).
    """

    gains: cdpr.PIDGains
    controller: ct.TransferFunction
    plant: ct.TransferFunction
    t: np.ndarray
    y: np.ndarray
    effort: np.ndarray
    poles: np.ndarray
    metrics: cdpr.control.LoopResult | None
    itae: float
    relative_error: float
    omega: np.ndarray
    magnitude: np.ndarray
    phase: np.ndarray
    gain_margin: float
    phase_margin: float
    phase_crossover: float
    gain_crossover: float

    @property
    def stable(self) -> bool:
        """All closed-loop poles strictly inside the unit circle."""
        return bool(np.all(np.abs(self.poles) < 1))


def controller_json(gains: cdpr.PIDGains, controller: ct.TransferFunction, method: str) -> str:
    """The controller as JSON (the tuner loads it back: :func:`controller_from_json`), with its discrete transfer
    function and difference equation.

    Parameters
    ----------
    gains : cdpr.PIDGains
    controller : control.TransferFunction
        Its discretisation (:func:`cdpr.control.pid_tf`), whose ``dt`` is the sample time.
    method : str
        The discretisation method, one of :data:`cdpr.control.PID_METHODS`.
    """
    doc = {"kind": _CONTROLLER_KIND, "structure": gains.structure,
           "gains": {"P": gains.P, "I": gains.I, "D": gains.D, "N": gains.N},
           "units": {"P": "PWM % per °", "I": "PWM % per ° s", "D": "PWM % s per °", "N": "rad/s"},
           "form": "P + I/s + D N/(1 + N/s)", "method": method, "sample_time_s": float(controller.dt),
           "discrete_tf": {"num": [float(c) for c in np.ravel(controller.num[0][0])],
                           "den": [float(c) for c in np.ravel(controller.den[0][0])],
                           "input": "error e = reference - position (°)", "output": "u, PWM %"},
           "difference_equation": cdpr.control.difference_equation(controller)}
    return json.dumps(doc, indent=1, ensure_ascii=False)


def controller_from_json(text: str) -> tuple[cdpr.PIDGains, str, float]:
    """The gains, discretisation method and sample time (s) of a ``controller_json`` document.

    Raises
    ------
    ValueError
        If ``text`` is not such a document.
    """
    try:
        doc = json.loads(text)
        g = doc["gains"]
        gains = cdpr.PIDGains(P=float(g["P"]), I=float(g["I"]), D=float(g["D"]),
                              N=None if g["N"] is None else float(g["N"]))
        method, dt = str(doc["method"]), float(doc["sample_time_s"])
    except (json.JSONDecodeError, KeyError, TypeError, ValueError) as err:
        raise ValueError(f"not a controller saved by the tuner (gains P, I, D, N, method and sample time "
                         f"expected): {err}") from None
    if doc.get("kind") != _CONTROLLER_KIND or method not in cdpr.control.PID_METHODS or not dt > 0:
        raise ValueError("not a controller saved by the tuner (its kind, method or sample time is wrong)")
    return gains, method, dt


class TuningApp(Explorer):
    """The tuning explorer.

    Parameters
    ----------
    dpi : int
        Resolution of the figure (dots per inch).

    Attributes
    ----------
    structure : ipywidgets.ToggleButtons
        'PID', 'PI' or 'PD' (the gains a structure lacks are not used; switching to a structure whose I or D is 0
        sets Table 4's gains of that structure, so that the controller is one of that structure).
    gains : dict
        'P', 'I', 'D', 'N' → :class:`NumberInput`.
    dt, horizon, step_size, settling_target, damping_target : NumberInput
        Sample time (s), length of the simulated step (s), the step's size for the PWM plot (°), the
        specification's settling time (s) and damping ratio ζ (1: critically damped, the paper's).
    method : ipywidgets.Dropdown
        Discretisation (its values are :data:`cdpr.control.PID_METHODS`).
    plant_choice : ipywidgets.ToggleButtons
        Eq. 12 or the identified model (once one is loaded: :meth:`use_model` or the JSON upload).
    preset, tune : ipywidgets.Button
        Table 4's gains; gains from the settling-time specification.
    numbers : dict
        ``settling_time`` (s), ``overshoot`` (%), ``rise_time`` (s), ``damping``, ``itae``,
        ``relative_error`` (%), ``pole_radius`` (largest |pole|), ``peak_pwm`` (%), ``gain_margin`` (dB) and
        ``phase_margin`` (°) when they exist.
    """

    title = "Position controller of one drum"
    notebook = "tuning.ipynb"
    purpose = "PID, PI or PD gains on the identified motor, and the discrete closed loop's step response."
    chapter = "3.3.2 Controller design"
    page = "notebooks/06_controllers.html"

    what_fails = "Cannot build this loop"

    def __init__(self, dpi: int = 100):
        paper = cdpr.paper_gains()["PID"]
        self.structure = choice(widgets.ToggleButtons, ("PID", "PI", "PD"), "PID", "Structure", "structure")
        self.gains = {k: NumberInput(*spec, getattr(paper, k), f"gain_{k}") for k, spec in _GAINS.items()}
        self.preset = widgets.Button(description="Table 4 gains", tooltip="Set the gains of Table 4's controller")
        self.preset.add_class("cdpr-preset")
        self.settling_target = NumberInput("Settling time (s)", 0.1, 20.0, 0.01, 1.5, "settling_target")
        self.damping_target = NumberInput("Damping ratio ζ", 0.2, 1.0, 0.01, 1.0, "damping_target")
        self.tune = widgets.Button(description="Tune to the specification",
                                   tooltip="Gains whose step matches a second-order step of that settling time and "
                                           "damping, every closed-loop pole at least that damped (ζ = 1: every "
                                           "pole real)", layout={"width": "auto"})
        self.tune.add_class("cdpr-tune")
        self.tune_message = widgets.HTML()
        self.tune_message.add_class("cdpr-tune-message")
        self.method = choice(widgets.Dropdown, _METHODS, "backward_euler", "Discretisation", "method")
        self.dt = NumberInput("Sample time (s)", 0.001, 0.1, 0.001, PAPER_DT, "dt")
        self.horizon = NumberInput("Step shown (s)", 1.0, 60.0, 0.5, 6.0, "horizon")
        self.step_size = NumberInput("Step size (°)", 1.0, 360.0, 1.0, 10.0, "step_size")
        self.plant_choice = choice(widgets.ToggleButtons, (_PAPER_PLANT,), _PAPER_PLANT, "Plant", "plant")
        self.model_upload = widgets.FileUpload(accept=".json", multiple=False,
                                               description="Model or controller (JSON)", layout={"width": "auto"})
        self.model_upload.add_class("cdpr-model-upload")
        self.model_message = widgets.HTML("<span style='font-size:small'>A motor model saved by the identification "
                                          "explorer, or a controller saved here.</span>")
        self.model_message.add_class("cdpr-model-message")
        self.identified: ct.TransferFunction | None = None
        view = FigureView((6.4, 6.4), dpi)
        self._init_plot(view.fig)
        groups = [("Controller", [self.structure, self.preset]),
                  ("Gains (parallel form P + I/s + D N/(1 + N/s))", list(self.gains.values())),
                  ("Gains by specification", [self.settling_target, self.damping_target, self.tune,
                                              self.tune_message]),
                  ("Discretisation and plant", [self.method, self.dt, self.horizon, self.step_size,
                                                self.plant_choice, self.model_upload, self.model_message])]
        self._build(groups, view, _KEY + _where_line(self.notebook))
        self.watch(*self.gains.values(), self.method, self.dt, self.horizon, self.step_size, self.plant_choice)
        self.transient(self.tune_message)
        self.settling_target.observe(self._spec_changed, names="value")
        self.damping_target.observe(self._spec_changed, names="value")
        self.structure.observe(self._on_structure, names="value")
        self.preset.on_click(lambda _b: self.set_paper_gains())
        self.tune.on_click(lambda _b: self.tune_to_spec())
        self.model_upload.observe(self._on_model_upload, names="value")
        self.update()

    # ------------------------------------------------------------ inputs
    def controller_gains(self) -> cdpr.PIDGains:
        """The gains in use: those of the chosen structure (raises ValueError if invalid)."""
        s = self.structure.value
        g = {k: float(w.value) for k, w in self.gains.items()}
        return cdpr.PIDGains(P=g["P"], I=g["I"] if "I" in s else 0.0, D=g["D"] if "D" in s else 0.0,
                             N=g["N"] if "D" in s else None)

    def plant(self) -> ct.TransferFunction:
        """The position plant chosen (continuous, PWM % → degrees)."""
        return self.identified if self.plant_choice.value == _IDENTIFIED else cdpr.paper_motor().position_tf

    def set_gains(self, gains: cdpr.PIDGains) -> None:
        """Show ``gains`` on the sliders (one recomputation; the tuner's message about the last controller goes).

        Parameters
        ----------
        gains : cdpr.PIDGains
            P, I and D (PWM % per degree, per degree·s and per °/s) and, unless None, N (rad/s).
        """
        with self.hold_updates():
            for k in ("P", "I", "D"):
                self.gains[k].value = getattr(gains, k)
            if gains.N is not None:
                self.gains["N"].value = gains.N
        self._on_change()

    def set_paper_gains(self) -> None:
        """Table 4's gains of the chosen structure."""
        self.set_gains(cdpr.paper_gains()[self.structure.value])

    def _say(self, text: str) -> None:
        """Show ``text`` under the Tune button (until an input changes)."""
        self.tune_message.value = text

    def _spec_changed(self, _change: dict[str, Any]) -> None:
        self.tune_message.value = ""

    def _on_structure(self, change: dict[str, Any]) -> None:
        if self._holding:
            return
        s, g = change["new"], self.gains
        missing = [k for k in ("I", "D") if k in s and g[k].value == 0]
        if not missing:
            self._on_change()
            return
        self.set_gains(cdpr.paper_gains()[s])
        self._say(f"<span style='font-size:small'>A {s} needs {' and '.join(missing)} above 0: Table 4's {s} gains "
                  f"set (press “Tune to the specification” to tune it).</span>")

    def _check_spec(self) -> None:
        """The specification in the inputs' words (ValueError) before the tuner is called."""
        target, dt = float(self.settling_target.value), float(self.dt.value)
        if target <= 5 * dt:
            raise ValueError(f"Settling time (s) {target:g} s is not more than 5 samples of the Sample time (s) "
                             f"{dt:g} s: ask for more than {5 * dt:g} s or shorten the sample time")

    def tune_to_spec(self) -> None:
        """Gains from :func:`cdpr.tune_controller` for the settling-time and damping specification (a message if
        out of reach)."""
        structure, damping = self.structure.value, float(self.damping_target.value)
        try:
            self._check_spec()
            tuned = cdpr.tune_controller(self.plant(), structure, float(self.settling_target.value),
                                         self.method.value, damping=damping, dt=float(self.dt.value))
        except cdpr.control.OutOfReach as err:
            self._say(error_box("Cannot tune", ValueError(_out_of_reach_text(err))))
            return
        except (ValueError, TypeError) as err:
            text = str(err) if "Sample time" in str(err) else (
                f"no {structure} was found for these settings; try another Settling time (s), Damping ratio ζ, "
                f"Sample time (s) or Discretisation")
            self._say(error_box("Cannot tune", ValueError(text)))
            return
        assert tuned.gains is not None  # a tuned loop has its gains
        self.set_gains(tuned.gains)
        self._say(f"<span style='font-size:small'>tuned: settles in {tuned.settling_time:.3g} s, damping "
                  f"{tuned.damping:.3g}</span>")

    def use_model(self, model_json: str) -> None:
        """Take an identified model (the identification explorer's JSON) as the plant (ValueError if unreadable).

        Parameters
        ----------
        model_json : str
            The JSON document the identification explorer offers for download
            (an identified model's ``to_json``).
        """
        self.identified, description = plant_from_json(model_json)
        self.model_message.value = f"<span style='font-size:small'>{html.escape(description)}</span>"
        with self.hold_updates():
            self.plant_choice.options = (_PAPER_PLANT, _IDENTIFIED)
            self.plant_choice.value = _IDENTIFIED
        self._on_change()

    def use_controller(self, text: str) -> None:
        """Take a controller saved by ``controller_json``: its structure, gains, discretisation and sample time.

        Parameters
        ----------
        text : str
            The JSON document (ValueError if it is not one).
        """
        gains, method, dt = controller_from_json(text)
        with self.hold_updates():
            self.structure.value = gains.structure if gains.structure in ("PID", "PI", "PD") else "PID"
            self.method.value, self.dt.value = method, dt
        self.set_gains(gains)
        self.model_message.value = (f"<span style='font-size:small'>controller loaded: {gains.structure}, "
                                    f"{_METHOD_LABEL[method]}, {dt:g} s</span>")

    def _on_model_upload(self, change: dict[str, Any]) -> None:
        if not change["new"]:
            return
        item = change["new"][0]
        try:
            text = bytes(item["content"]).decode("utf-8")
            kind = json.loads(text).get("kind") if text.lstrip().startswith("{") else None
            (self.use_controller if kind == _CONTROLLER_KIND else self.use_model)(text)
        except (ValueError, TypeError, UnicodeDecodeError) as err:
            self.model_message.value = error_box(f"{item['name']} was not loaded", err)

    # ----------------------------------------------------------- numbers
    def _check_filter(self, gains: cdpr.PIDGains, dt: float) -> None:
        """An unstable forward-Euler derivative filter, in the inputs' words (ValueError)."""
        if gains.D > 0 and gains.N is not None and self.method.value == "forward_euler" and gains.N * dt >= 2:
            raise ValueError(f"N, filter {gains.N:g} rad/s × Sample time {dt:g} s = {gains.N * dt:.3g}: with the "
                             f"forward Euler Discretisation the derivative filter is unstable from 2 on; lower N "
                             f"below {2 / dt:g} rad/s, shorten the sample time, or choose another Discretisation")

    def compute(self) -> LoopView:
        """Discrete loop, its step response and PWM, metrics, poles, Bode plot and margins (ValueError for invalid
        inputs).

        A stable loop's step is the one :func:`cdpr.control.loop_metrics` measured (its ``t`` and ``y``); an unstable
        loop has no metrics, so its step is simulated here, only until it diverges.
        """
        gains, dt = self.controller_gains(), float(self.dt.value)
        self._check_filter(gains, dt)
        controller = cdpr.control.pid_tf(gains, dt, self.method.value)
        plant = self.plant()
        open_loop = controller * ct.c2d(plant, dt, method="zoh")
        loop = ct.feedback(open_loop, 1)  # = cdpr.control.closed_loop(controller, plant)
        poles = ct.poles(loop)
        radius = float(np.max(np.abs(poles)))
        metrics = None
        if radius >= 1:
            t, y = _diverging_step(loop, float(self.horizon.value), radius)
            itae = rel = math.nan
        else:
            metrics = cdpr.control.loop_metrics(controller, plant, horizon=float(self.horizon.value))
            t, y = metrics.t, metrics.y
            ones = np.ones_like(t)
            itae, rel = cdpr.itae(t, y, ones), cdpr.relative_error(y, ones)
        effort = _discrete_response(controller, 1.0 - y)  # the controller's output for the step's error
        omega = np.geomspace(1e-2, 0.999 * math.pi / dt, _BODE_POINTS)  # at π/dt itself the phase is ±180°
        response = ct.frequency_response(open_loop, omega)
        phase = np.degrees(np.unwrap(np.asarray(response.phase, float)))
        gm, pm, wpc, wgc = _margins(open_loop, omega, np.asarray(response.complex, complex))
        return LoopView(gains, controller, plant, t, y, effort, poles, metrics, itae, rel, omega,
                        np.asarray(response.magnitude, float), phase, gm, pm, wpc, wgc)

    def rows(self, result: LoopView) -> list[tuple[str, float, str, str]]:
        rows = [("Largest |pole|", float(np.max(np.abs(result.poles))), "", "pole_radius"),
                ("Peak PWM of the step", float(np.max(np.abs(result.effort))) * float(self.step_size.value), "%",
                 "peak_pwm")]
        if math.isfinite(result.gain_margin) and result.gain_margin > 0:
            rows.append(("Gain margin", 20 * math.log10(result.gain_margin), "dB", "gain_margin"))
        if math.isfinite(result.phase_margin):
            rows.append(("Phase margin", result.phase_margin, "°", "phase_margin"))
        m = result.metrics
        if m is None:
            return rows
        return [("Settling time (2 %)", m.settling_time, "s", "settling_time"),
                ("Overshoot", m.overshoot, "%", "overshoot"),
                ("Rise time (10–90 %)", m.rise_time, "s", "rise_time"),
                ("Smallest damping ratio", m.damping, "", "damping"),
                ("ITAE of the step (eq. 13)", result.itae, "° s²", "itae"),
                ("ê of the step (eq. 14)", result.relative_error, "%", "relative_error"),
                *rows]

    def notes(self, result: LoopView) -> str:
        poles = ", ".join(f"{p.real:.4g}{p.imag:+.3g}j" if abs(p.imag) > 1e-12 else f"{p.real:.4g}"
                          for p in sorted(result.poles, key=abs, reverse=True))
        warn = ("" if result.stable else
                "<p class='cdpr-warning cdpr-unstable'>Unstable: a closed-loop pole lies outside the unit circle, "
                "the position runs away (no settling time, overshoot, ITAE or ê exist).</p>")
        settled = ("" if result.metrics is None or math.isfinite(result.metrics.settling_time) else
                   "<p class='cdpr-warning'>Not settled within the step shown: lengthen it.</p>")
        peak = float(np.max(np.abs(result.effort))) * float(self.step_size.value)
        saturates = ("" if peak <= 100 or not result.stable else
                     f"<p class='cdpr-warning cdpr-saturates'>A {self.step_size.value:g}° step asks for {peak:.0f} % "
                     "PWM: the driver saturates at 100 %, so the real step is slower than the one shown; take a "
                     "smaller step or lower the gains.</p>")
        doc = controller_json(result.gains, result.controller, self.method.value)
        payload = base64.b64encode(doc.encode("utf-8")).decode("ascii")
        equation = html.escape(cdpr.control.difference_equation(result.controller))
        return (f"{warn}{settled}{saturates}<p>{result.gains.structure} gains P = {result.gains.P:.4g}, "
                f"I = {result.gains.I:.4g}, D = {result.gains.D:.4g}, N = {result.gains.N or 0:.4g}; closed-loop "
                f"poles (z): <span class='cdpr-poles'>{poles}</span></p>"
                f"<p>Difference equation (e: reference − position in °, u: PWM %, k: sample):<br>"
                f"<code class='cdpr-difference-equation'>{equation}</code></p>"
                f"<p><a download='cdpr_controller.json' class='cdpr-controller-download' "
                f"href='data:application/json;base64,{payload}'>Download the controller (JSON; load it here "
                "again)</a></p>")

    # ----------------------------------------------------------- figure
    def _init_plot(self, fig: Figure) -> None:
        axes = fig.subplot_mosaic([["step", "effort"], ["mag", "poles"], ["phase", "poles"]],
                                  height_ratios=[1.0, 0.7, 0.7])
        self._ax_step, self._ax_effort, self._ax_poles = axes["step"], axes["effort"], axes["poles"]
        self._ax_mag, self._ax_phase = axes["mag"], axes["phase"]
        ax = self._ax_step
        (self._ref,) = ax.plot([], [], color="0.5", lw=1.0, label="reference")
        (self._step,) = ax.plot([], [], color="tab:blue", lw=1.5, drawstyle="steps-post", label="position")
        self._band = [ax.axhline(v, color="0.6", ls="--", lw=0.8) for v in (0.98, 1.02)]
        ax.set_xlabel("time (s)")
        ax.set_ylabel("position (° per ° of step)")
        ax = self._ax_effort
        (self._effort,) = ax.plot([], [], color="tab:orange", lw=1.2, drawstyle="steps-post")
        for v in (-100.0, 100.0):
            ax.axhline(v, color="0.6", ls="--", lw=0.8)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("PWM (%)")
        # in place of titles: texts are drawn over the saved background, a changed title would redraw it all
        self._step_heading, self._effort_heading = (
            a.text(0.5, 1.02, " ", transform=a.transAxes, ha="center", va="bottom", fontsize="small")
            for a in (self._ax_step, self._ax_effort))
        for ax, label in ((self._ax_mag, "gain (dB)"), (self._ax_phase, "phase (°)")):
            ax.set_xscale("log")
            ax.set_ylabel(label)
        (self._mag,) = self._ax_mag.plot([], [], color="tab:blue", lw=1.2)
        (self._phase,) = self._ax_phase.plot([], [], color="tab:blue", lw=1.2)
        self._ax_mag.axhline(0.0, color="0.6", lw=0.8)
        self._ax_phase.axhline(-180.0, color="0.6", lw=0.8)
        self._gm_mark = self._ax_mag.axvline(1.0, color="tab:red", ls=":", lw=1.0)
        self._pm_mark = self._ax_phase.axvline(1.0, color="tab:green", ls=":", lw=1.0)
        self._ax_phase.set_xlabel("frequency (rad/s)")
        # the margins' values are in the table: a title that changed with every gain would cost a text layout
        self._ax_mag.set_title("open loop; dotted: gain margin (red), phase margin (green)", fontsize="small")
        ax = self._ax_poles
        theta = np.linspace(0, 2 * np.pi, 361)
        ax.plot(np.cos(theta), np.sin(theta), color="0.4", lw=1.0)
        (self._pole_marks,) = ax.plot([], [], "x", color="tab:red", ms=8, mew=2)
        ax.set_xlabel("Re z")
        ax.set_ylabel("Im z")
        ax.set_aspect("equal", adjustable="box")
        ax.set_xlim(-1.3, 1.3)
        ax.set_ylim(-1.1, 1.1)

    def redraw(self, result: LoopView) -> None:
        """Update the step, PWM, Bode and pole plots for ``result`` (rendered by :meth:`update`; nothing computed).

        Parameters
        ----------
        result : LoopView
            What :meth:`compute` returned.
        """
        t, y = result.t, result.y
        t_end = max(float(t[-1]), 1e-3)
        self._ref.set_data([0.0, t_end], [1.0, 1.0])
        self._step.set_data(t, y)
        self._ax_step.set_xlim(0.0, t_end)
        _fit_ylim(self._ax_step, y, 0.0, 1.1)
        self._step_heading.set_text("stable" if result.stable else "UNSTABLE")
        self._step_heading.set_color("k" if result.stable else "#a00")
        u = result.effort * float(self.step_size.value)
        self._effort.set_data(t, u)
        self._ax_effort.set_xlim(0.0, t_end)
        _fit_ylim(self._ax_effort, u, -5.0, 5.0)
        self._effort_heading.set_text(f"PWM for a {self.step_size.value:g}° step")
        self._draw_bode(result)
        self._pole_marks.set_data(result.poles.real, result.poles.imag)
        reach = max(1.1, 0.5 * math.ceil(2.2 * float(np.max(np.abs(result.poles)))))
        self._ax_poles.set_xlim(-reach - 0.2, reach + 0.2)
        self._ax_poles.set_ylim(-reach, reach)

    def _draw_bode(self, result: LoopView) -> None:
        w, db = result.omega, 20 * np.log10(np.maximum(result.magnitude, 1e-300))
        self._mag.set_data(w, db)
        self._phase.set_data(w, result.phase)
        for ax in (self._ax_mag, self._ax_phase):
            ax.set_xlim(float(w[0]), float(w[-1]))
        _fit_ylim(self._ax_mag, np.clip(db, -150.0, 150.0), -10.0, 10.0)
        _fit_ylim(self._ax_phase, result.phase, -190.0, -170.0)
        for mark, w_c in ((self._gm_mark, result.phase_crossover), (self._pm_mark, result.gain_crossover)):
            mark.set_visible(math.isfinite(w_c))
            if math.isfinite(w_c):
                mark.set_xdata([w_c, w_c])


def _fit_ylim(ax: Any, y: np.ndarray, lo: float, hi: float) -> None:
    """Y limits around ``y`` and at least ``[lo, hi]``, 5 % beyond, kept while they fit (:func:`keep_steady`)."""
    bottom, top = min(lo, float(np.min(y))), max(hi, float(np.max(y)))
    margin = 0.05 * (top - bottom)
    ax.set_ylim(*keep_steady(ax.get_ylim(), (bottom - margin, top + margin)))


def _margins(open_loop: ct.TransferFunction, omega: np.ndarray,
             response: np.ndarray) -> tuple[float, float, float, float]:
    """Gain margin (ratio), phase margin (°), phase and gain crossovers (rad/s) of a discrete ``open_loop``.

    The crossings of ``response`` (at ``omega``) are bracketed on the grid and solved exactly on the transfer
    function (``scipy.optimize.brentq``): the smallest margins, as ``control.stability_margins`` gives them (the
    tests compare), at a tenth of its cost (its "poly" method, faster still, misses a PI's phase margin by 0.1°).
    """
    num, den = np.asarray(open_loop.num[0][0], float), np.asarray(open_loop.den[0][0], float)
    dt = float(open_loop.dt)

    def at(w: float) -> complex:
        z = np.exp(1j * w * dt)
        return complex(np.polyval(num, z) / np.polyval(den, z))

    gm, wpc, pm, wgc = math.inf, math.nan, math.inf, math.nan
    for i in _sign_changes(response.imag):  # the phase crosses -180° where Im L = 0 and Re L < 0
        w = brentq(lambda x: at(x).imag, omega[i], omega[i + 1])
        v = at(w)
        if v.real < 0 and 1 / abs(v) < gm:
            gm, wpc = 1 / abs(v), w
    for i in _sign_changes(np.abs(response) - 1.0):
        w = brentq(lambda x: abs(at(x)) - 1.0, omega[i], omega[i + 1])
        margin = (math.degrees(np.angle(at(w))) + 180.0) % 360.0
        margin = margin - 360.0 if margin > 180.0 else margin
        if abs(margin) < abs(pm):
            pm, wgc = margin, w
    return gm, pm, wpc, wgc


def _sign_changes(x: np.ndarray) -> np.ndarray:
    """Indices ``i`` where ``x`` changes sign from ``i`` to ``i + 1``."""
    return np.flatnonzero(np.sign(x[:-1]) * np.sign(x[1:]) < 0)


def _out_of_reach_text(err: cdpr.control.OutOfReach) -> str:
    """A :class:`cdpr.control.OutOfReach` in the explorer's words: the field, the value, what exists and what to do."""
    kind = "critically damped" if err.damping == 1.0 else f"damping {err.damping:g}"
    if err.fastest is not None:
        text = (f"Settling time (s) {err.target:g} s is out of reach of a {kind} {err.structure} on this plant: "
                f"the fastest settles in {err.fastest:.3g} s. Ask for {err.fastest:.3g} s or more, lower the "
                "Damping ratio ζ, or choose another Structure")
        if err.pi_bound is not None:
            text += (f" (a PI's closed-loop poles on this plant sum to the motor's pole whatever its gains, so "
                     f"without overshoot it cannot settle in less than {err.pi_bound:.3g} s)")
        return text
    if math.isfinite(err.closest):
        return (f"no {kind} {err.structure} settling in Settling time (s) {err.target:g} s was found on this plant "
                f"(the closest settles in {err.closest:.3g} s); try another settling time or Damping ratio ζ")
    return (f"no {kind} {err.structure} settles within 60 s on this plant; lower the Damping ratio ζ or choose "
            "another Structure")


def _diverging_step(loop: ct.TransferFunction, horizon: float, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """Unit step of an unstable discrete ``loop`` (largest pole ``radius`` >= 1) until it diverges or ``horizon`` s."""
    dt = float(loop.dt)
    n = min(int(round(horizon / dt)), max(2, int(math.log(_DIVERGED) / max(math.log(radius), 1e-6))))
    return dt * np.arange(n), _discrete_response(loop, np.ones(n))

