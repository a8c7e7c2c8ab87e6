"""The identification explorer (chapter 3.3.1): fit a motor model to the shipped data or to your own CSV.

Data: the shipped synthetic step experiment (:func:`cdpr.load_step_data`) or
an uploaded CSV with a time column (s), a PWM column (%) and either encoder
counts per sample or a speed (°/s or rpm); which column is which is chosen
in the app. Counts become °/s through eq. 10 (:func:`cdpr.units.counts_to_rpm`)
times 6, the unit in which the book reads eq. 11. Models:
:func:`cdpr.identify_first_order` (without and with a dead time)
and :func:`cdpr.identification.identify_second_order`, with the measurement model "encoder"
(each sample the mean speed over its period) or "instantaneous". Shown: the
fit over the data, the fit %, each parameter with its standard error (from
the package's least-squares Jacobian), the residuals, and the model as JSON
to download (the model's ``to_json``);
:class:`cdpr.explorers.TuningApp` takes that JSON as its plant
(:func:`cdpr.identification.datafile.plant_from_json`).

A broken file (missing column, a non-number, NaN, non-uniform or decreasing
time, no step in the PWM) is rejected with a message naming the problem
and the row; the data in use do not change. The reading and checking are
:func:`cdpr.identification.read_step_file`'s.
"""

from __future__ import annotations

import base64
import functools
import html
from collections.abc import Callable
from dataclasses import replace
from typing import Any

import ipywidgets as widgets
import numpy as np
from matplotlib.figure import Figure

import cdpr
from cdpr.units import PAPER_ENCODER_PPR

from ..identification.datafile import _ACCEPTED_FORMATS, _OUTPUT_KINDS, StepSeries, read_step_file
from ..identification.fitting import FitResult, identify_first_order
from ..identification.structures import identify_second_order
from ._layout import Explorer, FigureView, NumberInput, choice, error_box, steady_autoscale
from .where import _where_line

__all__ = [
    "IdentificationApp",
    "MODELS",
]

#: Model name → the package's identification function (the dead time searched up to 0.5 s).
MODELS: dict[str, Callable[..., FitResult]] = {"first order": identify_first_order,
          "first order with dead time": functools.partial(identify_first_order, max_delay=0.5),
          "second order": identify_second_order}
_SHIPPED = "shipped synthetic data"
_UPLOADED = "uploaded file"
_KEY = ("Top: the measured speed (grey) and the identified model's simulated speed (blue) for the same PWM "
        "input. Bottom: the residuals, measured minus simulated.")


# ------------------------------------------------------------- the model
def _model_name(model: FitResult) -> str:
    """The key of :data:`MODELS` that fits ``model``."""
    if model.order == 2:
        return "second order"
    return "first order with dead time" if model.delay is not None else "first order"


class IdentificationApp(Explorer):
    """The identification explorer.

    Parameters
    ----------
    dpi : int
        Resolution of the figure (dots per inch).

    Attributes
    ----------
    source : ipywidgets.ToggleButtons
        The shipped data or the uploaded file (once one is loaded).
    upload : ipywidgets.FileUpload
        A CSV (checked by :func:`cdpr.identification.read_step_file`); :meth:`load_csv` does the same
        from text.
    time_column, pwm_column, output_column, output_kind : ipywidgets.Dropdown
    encoder_ppr : NumberInput
        Encoder counts per revolution.
    model, measurement : ipywidgets widgets
        'first order', 'first order with dead time' or 'second order'; 'encoder' or 'instantaneous'.
    upload_message : ipywidgets.HTML
        What happened to the last upload (``cdpr-error`` when it was rejected).
    data : cdpr.identification.StepSeries
        The data of the last fit; the result itself is the fitted model, with its ``simulated`` speed.
    numbers : dict
        ``fit`` (%), ``rms_residual`` (°/s), and each parameter with ``<name>_std``.
    """

    title = "Identification of the drive motor from a PWM step"
    notebook = "identification.ipynb"
    purpose = "A first- or second-order motor model fitted to the shipped step data or to your own CSV."
    chapter = "3.3.1 System identification"
    page = "notebooks/05_system_identification.html"

    what_fails = "Cannot identify a model"

    def __init__(self, dpi: int = 100):
        self.shipped = read_step_file()
        self.data = self.shipped
        self.text: str | bytes | None = None  # the uploaded file's content
        self.table_name = ""
        self.source = choice(widgets.ToggleButtons, (_SHIPPED,), _SHIPPED, "Source", "source")
        self.upload = widgets.FileUpload(accept=".csv", multiple=False, description="Upload CSV",
                                         layout={"width": "auto"})
        self.upload.add_class("cdpr-upload")
        self.upload_message = widgets.HTML(f"<span style='font-size:small'>A CSV with time (s), PWM (%) and encoder "
                                           f"counts per sample or a speed: {html.escape(_ACCEPTED_FORMATS)}.</span>")
        self.upload_message.add_class("cdpr-upload-message")
        self.time_column = choice(widgets.Dropdown, ("—",), "—", "Time column (s)", "time_column")
        self.pwm_column = choice(widgets.Dropdown, ("—",), "—", "PWM column (%)", "pwm_column")
        self.output_column = choice(widgets.Dropdown, ("—",), "—", "Output column", "output_column")
        self.output_kind = choice(widgets.Dropdown, tuple(_OUTPUT_KINDS), "encoder counts per sample",
                                  "Output is", "output_kind")
        self.encoder_ppr = NumberInput("Encoder (counts/rev)", 1.0, 20000.0, 1.0, float(PAPER_ENCODER_PPR),
                                       "encoder_ppr")
        self.model = choice(widgets.Dropdown, tuple(MODELS), "first order", "Model", "model")
        self.measurement = choice(widgets.ToggleButtons, cdpr.identification.MEASUREMENTS, "encoder", "Measurement",
                                  "measurement")
        view = FigureView((6.0, 5.2), dpi)
        self._init_plot(view.fig)
        self._columns = (self.time_column, self.pwm_column, self.output_column, self.output_kind, self.encoder_ppr)
        groups = [("Data", [self.source, self.upload, self.upload_message]),
                  ("Columns of the uploaded file", list(self._columns)),
                  ("Model", [self.model, self.measurement])]
        self._build(groups, view,
                    _KEY + _where_line(self.notebook))
        self.watch(self.source, *self._columns, self.model, self.measurement)
        self.upload.observe(self._on_upload, names="value")
        self.update()

    def update(self, draw: bool = True) -> None:
        """Recompute and show; a refused file's mark goes with this change of the inputs.

        Parameters
        ----------
        draw : bool
            Redraw the figure too.
        """
        self.stale.pop("upload", None)  # shown again by super().update
        super().update(draw)

    # ---------------------------------------------------------- the data
    def load_csv(self, text: str | bytes, name: str = "uploaded file") -> bool:
        """Take a CSV's text as the data; a broken file leaves everything as it was and says why.

        Parameters
        ----------
        text : str or bytes
            The file's content: a header line, then one row per sample (time in s, PWM in %, counts per
            sample or a speed in °/s or rpm).
        name : str
            The file's name, in the messages and as the data's source.

        Returns
        -------
        bool
            Whether the file was taken.
        """
        try:
            series = read_step_file(text, encoder_ppr=float(self.encoder_ppr.value), source=name)
        except (ValueError, TypeError) as err:
            self.upload_message.value = error_box(f"{name} was not loaded", err)
            kept = f"; the data in use are still {self.data.source}" if self.result is not None else ""
            self.mark_stale(f"{name} was not loaded ({self.say(err)}){kept}", "upload")
            return False
        with self.hold_updates():
            self.text, self.table_name = text, name
            for w, value in zip(self._columns[:3], series.picked[:3], strict=True):
                w.options = series.columns
                w.value = value
            self.output_kind.value = series.picked[3]
            self.source.options = (_SHIPPED, _UPLOADED)
            self.source.value = _UPLOADED
        self.upload_message.value = (f"<span class='cdpr-upload-ok' style='font-size:small'>{html.escape(name)}: "
                                     f"{series.t.size} rows at {series.dt:g} s taken.</span>")
        self.update()
        return True

    def _on_upload(self, change: dict[str, Any]) -> None:
        if not change["new"]:
            return
        item = change["new"][0]
        self.load_csv(bytes(item["content"]), item["name"])

    def series(self) -> StepSeries:
        """The data in use (raises ValueError when the chosen columns do not form a step experiment)."""
        if self.source.value == _SHIPPED or self.text is None:
            return self.shipped
        return read_step_file(self.text, self.time_column.value, self.pwm_column.value, self.output_column.value,
                              self.output_kind.value, float(self.encoder_ppr.value), self.table_name)

    # ----------------------------------------------------------- numbers
    def compute(self) -> FitResult:
        """Fit the chosen model to the data (raises ValueError): the fitted model, with its ``simulated`` speed for
        the data's PWM (°/s); the data go to :attr:`data`."""
        s = self.series()
        model = MODELS[self.model.value](s.t, s.u, s.y, measurement=self.measurement.value)
        fitted = replace(model, simulated=model.simulate(s.u))
        self.data = s
        return fitted

    def _residuals(self, result: FitResult) -> np.ndarray:
        """Measured minus simulated speed (°/s)."""
        return self.data.y - np.asarray(result.simulated)

    def rows(self, result: FitResult) -> list[tuple[str, float, str, str]]:
        rows = [("Fit (MATLAB compare)", result.fit_percent, "%", "fit")]
        for name, value in result.values.items():
            label = result.labels[name] + ("" if result.determined[name] else " (not determined)")
            unit, error = result.units[name], result.standard_errors[name]
            rows += [(label, value, unit, name), ("± standard error", error, unit, f"{name}_std")]
        rms = float(np.sqrt(np.mean(self._residuals(result) ** 2)))
        return rows + [("RMS residual", rms, "°/s", "rms_residual")]

    def notes(self, result: FitResult) -> str:
        s, name = self.data, _model_name(result)
        doc = result.to_json(name, s.source)
        payload = base64.b64encode(doc.encode("utf-8")).decode("ascii")
        warnings = "".join(f"<p class='cdpr-warning cdpr-fit-warning'>{html.escape(w.capitalize())}.</p>"
                           for w in result.warnings())
        model = f"{html.escape(name)}: {html.escape(str(result))}"
        return (f"{warnings}<p class='cdpr-model'>{model}</p>"
                f"<p>{html.escape(s.source)}: {s.t.size} samples at {s.dt:g} s. "
                "Standard errors from the least-squares Jacobian (optimistic when the residuals are "
                "correlated).</p><p><a download='cdpr_motor_model.json' class='cdpr-download' "
                f"href='data:application/json;base64,{payload}'>Download the model (JSON) for the tuner</a></p>")

    def redraw(self, result: FitResult) -> None:
        """Update the fit and residual plots over :attr:`data` (rendered by :meth:`update`).

        Parameters
        ----------
        result : cdpr.identification.FitResult
            What :meth:`compute` returned.
        """
        s = self.data
        self._measured.set_data(s.t, s.y)
        self._fitted.set_data(s.t, result.simulated)
        self._residual.set_data(s.t, self._residuals(result))
        for ax in (self._ax_fit, self._ax_res):
            steady_autoscale(ax)
        self._ax_fit.set_xlim(float(s.t[0]), float(s.t[-1]))  # the record's span (shared by the residuals)
        self._heading.set_text(f"{_model_name(result)}, {result.measurement}: fit {result.fit_percent:.2f} %")

    def _init_plot(self, fig: Figure) -> None:
        self._ax_fit, self._ax_res = fig.subplots(2, 1, sharex=True, height_ratios=[1.6, 1.0])
        (self._measured,) = self._ax_fit.plot([], [], color="0.55", lw=0.8, label="measured")
        (self._fitted,) = self._ax_fit.plot([], [], color="tab:blue", lw=1.4, label="model")
        self._ax_fit.set_ylabel("speed (°/s)")
        # in place of a title: a text is drawn over the saved background, a changed title would redraw it all
        self._heading = self._ax_fit.text(0.5, 1.02, "", transform=self._ax_fit.transAxes, ha="center",
                                          va="bottom", fontsize="small")
        (self._residual,) = self._ax_res.plot([], [], color="tab:red", lw=0.8)
        self._ax_res.axhline(0.0, color="0.3", lw=0.8)
        self._ax_res.set_ylabel("residual (°/s)")
        self._ax_res.set_xlabel("time (s)")

