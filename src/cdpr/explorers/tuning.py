"""The tuning explorer (chapter 3.3.2): a PID, PI or PD on the motor, its discrete closed-loop step.

Gains come from sliders, from Table 4 (:func:`cdpr.paper_gains`) or from a
settling-time and damping specification through :func:`cdpr.tune_controller`; the
controller is discretised by :func:`cdpr.pid_tf` and closed around the plant
(eq. 12, ``cdpr.paper_motor().position_tf``, or a model identified in the
identification explorer) by :func:`cdpr.closed_loop`. Shown: the step
response, settling time and overshoot (:func:`cdpr.loop_metrics`), ITAE and
ê of the step (:func:`cdpr.itae`, :func:`cdpr.relative_error`), the
closed-loop poles, and a warning when the loop is unstable.
"""

from __future__ import annotations

import html
import math
from dataclasses import dataclass
from typing import Any

import control as ct
import ipywidgets as widgets
import numpy as np
from matplotlib.figure import Figure
from scipy.signal import lfilter

import cdpr
from cdpr.units import PAPER_DT

from ._layout import Explorer, FigureView, NumberInput, choice, error_box
from .identification import plant_from_json

__all__ = ["TuningApp", "LoopView", "tuning_app"]

_PAPER_PLANT = "eq. 12 (paper)"
_IDENTIFIED = "identified model"
_KEY = ("Top: the discrete closed loop's response to a unit step of the position reference (the output between "
        "samples is not drawn); dashes: the 2 % band. Bottom: the closed-loop poles in the z-plane with the unit "
        "circle; a pole outside it makes the loop unstable. Run it live with <code>make app</code> (Voilà) or "
        "<code>make lab</code>.")
_GAINS = {"P": ("P (PWM % per °)", 0.0, 3.0, 0.0005),
          "I": ("I (PWM % per ° s)", 0.0, 0.1, 0.00001),
          "D": ("D (PWM % s per °)", 0.0, 1.0, 0.0005),
          "N": ("N, filter (rad/s)", 1.0, 1000.0, 0.1)}
_DIVERGED = 1e6  # an unstable response is drawn until it grows past this


@dataclass(frozen=True)
class LoopView:
    """What the tuning explorer shows.

    Attributes
    ----------
    gains : cdpr.PIDGains
    controller : control.TransferFunction
        Discrete controller.
    plant : control.TransferFunction
        Continuous position plant.
    t, y : ndarray
        Step response of the closed loop at the samples (unit step reference).
    poles : ndarray
        Closed-loop z-plane poles.
    metrics : cdpr.LoopMetrics or None
        None when the loop is unstable.
    itae : float
        ITAE of the step response (eq. 13, position unit · s²); NaN when unstable.
    relative_error : float
        ê of the step response (eq. 14, %); NaN when unstable.
    """

    gains: cdpr.PIDGains
    controller: ct.TransferFunction
    plant: ct.TransferFunction
    t: np.ndarray
    y: np.ndarray
    poles: np.ndarray
    metrics: cdpr.LoopMetrics | None
    itae: float
    relative_error: float

    @property
    def stable(self) -> bool:
        """All closed-loop poles strictly inside the unit circle."""
        return bool(np.all(np.abs(self.poles) < 1))


class TuningApp(Explorer):
    """The tuning explorer.

    Parameters
    ----------
    dpi : int
        Resolution of the figure (dots per inch).

    Attributes
    ----------
    structure : ipywidgets.ToggleButtons
        'PID', 'PI' or 'PD' (the gains a structure lacks are not used).
    gains : dict
        'P', 'I', 'D', 'N' → :class:`NumberInput`.
    dt, horizon, settling_target, damping_target : NumberInput
        Sample time (s), length of the simulated step (s), the specification's settling time (s) and damping
        ratio ζ (1: critically damped, the paper's).
    method : ipywidgets.Dropdown
        Discretisation (:data:`cdpr.PID_METHODS`).
    plant_choice : ipywidgets.ToggleButtons
        Eq. 12 or the identified model (once one is loaded: :meth:`use_model` or the JSON upload).
    preset, tune : ipywidgets.Button
        Table 4's gains; gains from the settling-time specification.
    numbers : dict
        ``settling_time`` (s), ``overshoot`` (%), ``rise_time`` (s), ``damping``, ``itae``,
        ``relative_error`` (%), ``pole_radius`` (largest |pole|).
    """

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
                                   tooltip="cdpr.tune_controller: the step of a damping-ζ second-order loop, every "
                                           "closed-loop pole at damping >= 0.99 ζ, a lower bound "
                                           "(ζ = 1: every pole real)",
                                   layout={"width": "auto"})
        self.tune.add_class("cdpr-tune")
        self.tune_message = widgets.HTML()
        self.tune_message.add_class("cdpr-tune-message")
        self.method = choice(widgets.Dropdown, cdpr.PID_METHODS, "backward_euler", "Discretisation", "method")
        self.dt = NumberInput("Sample time (s)", 0.001, 0.1, 0.001, PAPER_DT, "dt")
        self.horizon = NumberInput("Step shown (s)", 1.0, 60.0, 0.5, 6.0, "horizon")
        self.plant_choice = choice(widgets.ToggleButtons, (_PAPER_PLANT,), _PAPER_PLANT, "Plant", "plant")
        self.model_upload = widgets.FileUpload(accept=".json", multiple=False, description="Identified model",
                                               layout={"width": "auto"})
        self.model_upload.add_class("cdpr-model-upload")
        self.model_message = widgets.HTML()
        self.model_message.add_class("cdpr-model-message")
        self.identified: ct.TransferFunction | None = None
        view = FigureView((6.0, 5.6), dpi)
        self._init_plot(view.fig)
        groups = [("Controller", [self.structure, self.preset]),
                  ("Gains (parallel form P + I/s + D N/(1 + N/s))", list(self.gains.values())),
                  ("Gains by specification", [self.settling_target, self.damping_target, self.tune,
                                              self.tune_message]),
                  ("Discretisation and plant", [self.method, self.dt, self.horizon, self.plant_choice,
                                                self.model_upload, self.model_message])]
        self._build("Position controller of one drum", groups, view, _KEY)
        self.watch(self.structure, *self.gains.values(), self.method, self.dt, self.horizon, self.plant_choice)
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
        """Show ``gains`` on the sliders (one recomputation).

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
        self.update()

    def set_paper_gains(self) -> None:
        """Table 4's gains of the chosen structure."""
        self.set_gains(cdpr.paper_gains()[self.structure.value])

    def tune_to_spec(self) -> None:
        """Gains from :func:`cdpr.tune_controller` for the settling-time and damping specification (a message if
        out of reach)."""
        try:
            tuned = cdpr.tune_controller(self.plant(), self.structure.value, float(self.settling_target.value),
                                         self.method.value, damping=float(self.damping_target.value),
                                         dt=float(self.dt.value))
        except (ValueError, TypeError) as err:
            self.tune_message.value = error_box("No such controller", err)
            return
        self.tune_message.value = (f"<span style='font-size:small'>tuned: settles in "
                                   f"{tuned.metrics.settling_time:.3g} s, damping {tuned.metrics.damping:.3g}</span>")
        self.set_gains(tuned.gains)

    def use_model(self, model_json: str) -> None:
        """Take an identified model (the identification explorer's JSON) as the plant (ValueError if unreadable).

        Parameters
        ----------
        model_json : str
            The JSON document the identification explorer offers for download
            (``cdpr.explorers.identification.model_json``).
        """
        self.identified, description = plant_from_json(model_json)
        self.model_message.value = f"<span style='font-size:small'>{html.escape(description)}</span>"
        with self.hold_updates():
            self.plant_choice.options = (_PAPER_PLANT, _IDENTIFIED)
            self.plant_choice.value = _IDENTIFIED
        self.update()

    def _on_model_upload(self, change: dict[str, Any]) -> None:
        if not change["new"]:
            return
        item = change["new"][0]
        try:
            self.use_model(bytes(item["content"]).decode("utf-8"))
        except (ValueError, TypeError, UnicodeDecodeError) as err:
            self.model_message.value = error_box(f"{item['name']} is not a model", err)

    # ----------------------------------------------------------- numbers
    def compute(self) -> LoopView:
        """Discrete loop, its step response, metrics and poles (raises ValueError for invalid inputs).

        A stable loop's step is the one :func:`cdpr.loop_metrics` measured (its ``t`` and ``y``); an unstable
        loop has no metrics, so its step is simulated here, only until it diverges.
        """
        gains, dt = self.controller_gains(), float(self.dt.value)
        controller = cdpr.pid_tf(gains, dt, self.method.value)
        plant = self.plant()
        loop = cdpr.closed_loop(controller, plant)
        poles = ct.poles(loop)
        radius = float(np.max(np.abs(poles)))
        if radius >= 1:
            t, y = _diverging_step(loop, float(self.horizon.value), radius)
            return LoopView(gains, controller, plant, t, y, poles, None, math.nan, math.nan)
        metrics = cdpr.loop_metrics(controller, plant, horizon=float(self.horizon.value))
        ones = np.ones_like(metrics.t)
        return LoopView(gains, controller, plant, metrics.t, metrics.y, poles, metrics,
                        cdpr.itae(metrics.t, metrics.y, ones), cdpr.relative_error(metrics.y, ones))

    def rows(self, result: LoopView) -> list[tuple[str, float, str, str]]:
        rows = [("Largest |pole|", float(np.max(np.abs(result.poles))), "", "pole_radius")]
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
        return (f"{warn}{settled}<p>{result.gains.structure} gains P = {result.gains.P:.4g}, "
                f"I = {result.gains.I:.4g}, D = {result.gains.D:.4g}, N = {result.gains.N or 0:.4g}; closed-loop "
                f"poles (z): <span class='cdpr-poles'>{poles}</span></p>")

    # ----------------------------------------------------------- figure
    def _init_plot(self, fig: Figure) -> None:
        self._ax_step, self._ax_poles = fig.subplots(2, 1, height_ratios=[1.0, 1.0])
        ax = self._ax_step
        (self._ref,) = ax.plot([], [], color="0.5", lw=1.0, label="reference")
        (self._step,) = ax.plot([], [], color="tab:blue", lw=1.5, drawstyle="steps-post", label="position")
        self._band = [ax.axhline(v, color="0.6", ls="--", lw=0.8) for v in (0.98, 1.02)]
        ax.set_xlabel("time (s)")
        ax.set_ylabel("position (° per ° of step)")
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
        """Update the step response and the pole map for ``result`` (rendered by :meth:`update`).

        Parameters
        ----------
        result : LoopView
            What :meth:`compute` returned.
        """
        t, y = result.t, result.y
        self._ref.set_data([0.0, t[-1]], [1.0, 1.0])
        self._step.set_data(t, y)
        self._ax_step.set_xlim(0.0, max(t[-1], 1e-3))
        lo, hi = min(0.0, float(np.min(y))), max(1.1, float(np.max(y)))
        self._ax_step.set_ylim(lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo))
        self._ax_step.set_title("stable" if result.stable else "UNSTABLE", fontsize="small",
                                color="k" if result.stable else "#a00")
        self._pole_marks.set_data(result.poles.real, result.poles.imag)
        reach = max(1.1, 1.1 * float(np.max(np.abs(result.poles))))
        self._ax_poles.set_xlim(-reach - 0.2, reach + 0.2)
        self._ax_poles.set_ylim(-reach, reach)


def _diverging_step(loop: ct.TransferFunction, horizon: float, radius: float) -> tuple[np.ndarray, np.ndarray]:
    """Unit step of an unstable discrete ``loop`` (largest pole ``radius`` >= 1) until it diverges or ``horizon`` s."""
    dt = float(loop.dt)
    n = min(int(round(horizon / dt)), max(2, int(math.log(_DIVERGED) / max(math.log(radius), 1e-6))))
    num, den = np.asarray(loop.num[0][0], float), np.asarray(loop.den[0][0], float)
    return dt * np.arange(n), lfilter(np.r_[np.zeros(den.size - num.size), num], den, np.ones(n))


def tuning_app(**kwargs: Any) -> TuningApp:
    """The tuning explorer (see :class:`TuningApp`).

    Parameters
    ----------
    **kwargs
        Passed on to :class:`TuningApp` (``dpi``).
    """
    return TuningApp(**kwargs)
