"""The identification explorer (chapter 3.3.1): fit a motor model to the shipped data or to your own CSV.

Data: the shipped synthetic step experiment (:func:`cdpr.load_step_data`) or
an uploaded CSV with a time column (s), a PWM column (%) and either encoder
counts per sample or a speed (°/s or rpm); which column is which is chosen
in the app. Counts become °/s through eq. 10 (:func:`cdpr.counts_to_rpm`)
times 6, the unit in which the book reads eq. 11. Models:
:func:`cdpr.identify_first_order`, :func:`cdpr.identify_first_order_dead_time`
and :func:`cdpr.identify_second_order`, with the measurement model "encoder"
(each sample the mean speed over its period) or "instantaneous". Shown: the
fit over the data, the fit %, each parameter with its standard error (from
the package's least-squares Jacobian), the residuals, and the model as JSON
to download; :class:`cdpr.explorers.TuningApp` takes that JSON as its plant
(:func:`plant_from_json`).

A broken file (missing column, a non-number, NaN, non-uniform or decreasing
time, no step in the PWM) is rejected with a message naming the problem
and the row; the data in use do not change. :func:`read_step_csv` and
:func:`step_series` do that checking, and are plain functions.
"""

from __future__ import annotations

import base64
import csv
import html
import json
import math
from dataclasses import dataclass

import control as ct
import ipywidgets as widgets
import numpy as np

import cdpr

from ._layout import Explorer, FigureView, NumberInput, choice, error_box

__all__ = ["IdentificationApp", "IdentificationView", "StepTable", "StepSeries", "OUTPUT_KINDS", "MODELS",
           "read_step_csv", "step_series", "guess_columns", "shipped_series", "model_json", "plant_from_json",
           "identification_app"]

#: What the output column holds → its unit as shown.
OUTPUT_KINDS = {"encoder counts per sample": "counts", "speed (°/s)": "°/s", "speed (rpm)": "rpm"}
#: Model name → the package's identification function.
MODELS = {"first order": "identify_first_order", "first order with dead time": "identify_first_order_dead_time",
          "second order": "identify_second_order"}
MEASUREMENTS = ("encoder", "instantaneous")
_MIN_ROWS = 10
_SHIPPED = "shipped synthetic data"
_UPLOADED = "uploaded file"
_GAIN_UNIT = "°/s per % per s"
_KEY = ("Top: the measured speed (grey) and the identified model's simulated speed (blue) for the same PWM "
        "input. Bottom: the residuals, measured minus simulated. Run it live with <code>make app</code> (Voilà) "
        "or <code>make lab</code>.")


# ---------------------------------------------------------------- the CSV
@dataclass(frozen=True)
class StepTable:
    """The numeric columns of a CSV file.

    Attributes
    ----------
    columns : dict
        Header name → column (ndarray of float), in the file's order.
    lines : ndarray of int
        File line number (1-based) of each row.
    """

    columns: dict
    lines: np.ndarray

    @property
    def names(self) -> tuple[str, ...]:
        """The column names, in the file's order."""
        return tuple(self.columns)

    @property
    def rows(self) -> int:
        """Number of data rows."""
        return int(self.lines.size)


def _number(text: str, name: str, row: int, line: int) -> float:
    try:
        v = float(text)
    except ValueError:
        raise ValueError(f"column '{name}', row {row} (line {line}): {text.strip()!r} is not a number") from None
    if math.isnan(v):
        raise ValueError(f"column '{name}' is NaN at row {row} (line {line})")
    if not math.isfinite(v):
        raise ValueError(f"column '{name}' is infinite at row {row} (line {line})")
    return v


def read_step_csv(text: str) -> StepTable:
    """Read a comma-separated table: optional ``#`` comment lines, a header line, then numeric rows.

    Parameters
    ----------
    text : str
        The file's contents.

    Returns
    -------
    StepTable

    Raises
    ------
    ValueError
        Naming the problem and where: no header, an empty or repeated column
        name, a row with the wrong number of fields, a value that is not a
        number, NaN or infinite (row number counted from the first data row,
        and the file's line), fewer than 10 rows.
    """
    numbered = [(i, line) for i, line in enumerate(text.splitlines(), start=1)
                if line.strip() and not line.lstrip().startswith("#")]
    if not numbered:
        raise ValueError("the file holds no header line and no data (expected e.g. 'time_s,pwm_percent,"
                         "encoder_counts' and one row per sample)")
    header_line, header = numbered[0][0], [h.strip() for h in next(csv.reader([numbered[0][1]]))]
    if any(not h for h in header) or len(set(header)) != len(header):
        raise ValueError(f"line {header_line}: the header {header} has an empty or repeated column name")
    rows, lines = [], []
    for row, (line, fields) in enumerate(zip((n for n, _ in numbered[1:]),
                                             csv.reader(t for _, t in numbered[1:]), strict=True), start=1):
        if len(fields) != len(header):
            raise ValueError(f"row {row} (line {line}) has {len(fields)} fields, the header has {len(header)}")
        rows.append([_number(v, name, row, line) for v, name in zip(fields, header, strict=True)])
        lines.append(line)
    if len(rows) < _MIN_ROWS:
        raise ValueError(f"the file has {len(rows)} data rows; a step experiment needs at least {_MIN_ROWS}")
    data = np.array(rows, dtype=float)
    return StepTable({name: data[:, i] for i, name in enumerate(header)}, np.array(lines))


@dataclass(frozen=True)
class StepSeries:
    """One step experiment ready to fit: time (s), PWM (%) and speed (°/s).

    Attributes
    ----------
    t, u, y : ndarray
        Uniform sample times (s), PWM held from each sample to the next (%), speed (°/s).
    sample_time : float
        s.
    source : str
        Where the data come from.
    """

    t: np.ndarray
    u: np.ndarray
    y: np.ndarray
    sample_time: float
    source: str


def _column(table: StepTable, name: str, role: str) -> np.ndarray:
    if name not in table.columns:
        raise ValueError(f"missing column '{name}' ({role}): the file has the columns {list(table.names)}")
    return table.columns[name]


def step_series(table: StepTable, time: str, pwm: str, output: str, output_kind: str = "encoder counts per sample",
                ppr: float = 4480, source: str = "uploaded file") -> StepSeries:
    """Pick the time, PWM and output columns of ``table`` and check they form a step experiment.

    Parameters
    ----------
    table : StepTable
    time, pwm, output : str
        Column names: time (s), PWM (%), and the output, read as ``output_kind``.
    output_kind : str
        One of :data:`OUTPUT_KINDS`: encoder counts per sample (turned into
        °/s by eq. 10 at the file's sample time and ``ppr``), a speed in
        °/s or in rpm.
    ppr : float
        Encoder counts per output revolution, > 0 (the paper's 4480).
    source : str
        A name for the data.

    Raises
    ------
    ValueError
        For a missing column, time that does not increase uniformly
        (non-uniform sampling, naming the row), a PWM with no step, or an
        unknown ``output_kind``.
    """
    if output_kind not in OUTPUT_KINDS:
        raise ValueError(f"output_kind must be one of {tuple(OUTPUT_KINDS)}, got {output_kind!r}")
    t, u = _column(table, time, "time, s"), _column(table, pwm, "PWM, %")
    y = _column(table, output, output_kind)
    dt = np.diff(t)
    if not dt[0] > 0:
        raise ValueError(f"column '{time}': time must increase, but row 2 ({t[1]:g} s) is not after row 1 "
                         f"({t[0]:g} s)")
    bad = np.flatnonzero(~np.isclose(dt, dt[0], rtol=1e-6, atol=1e-12))
    if bad.size:
        k = int(bad[0])
        raise ValueError(f"non-uniform sampling in column '{time}': from row {k + 1} to row {k + 2} the time "
                         f"steps by {dt[k]:.6g} s, the first step is {dt[0]:.6g} s")
    if np.all(u == u[0]):
        raise ValueError(f"no step: the PWM column '{pwm}' is {u[0]:g} % on every row")
    sample_time = float(dt[0])
    if output_kind == "encoder counts per sample":
        y = cdpr.counts_to_rpm(y, ppr, sample_time) * cdpr.RPM_TO_DEG_PER_S
    elif output_kind == "speed (rpm)":
        y = y * cdpr.RPM_TO_DEG_PER_S
    return StepSeries(t, u, np.asarray(y, dtype=float), sample_time, source)


def guess_columns(names) -> tuple[str, str, str, str]:
    """Likely (time, PWM, output, output kind) columns, by name, else the first unused columns in order.

    Raises
    ------
    ValueError
        If there are fewer than three columns (a time, a PWM and an output are needed).
    """
    names = list(names)
    if len(names) < 3:
        raise ValueError(f"missing column: the file has the columns {names}; a step experiment needs three, "
                         "time (s), PWM (%) and encoder counts per sample or speed")
    chosen: list[str] = []
    for keys in (("time", "t_s"), ("pwm", "duty", "input"), ("count", "speed", "rpm", "deg", "omega")):
        free = [n for n in names if n not in chosen]
        chosen.append(next((n for n in free if any(k in n.lower() for k in keys)), free[0]))
    low = chosen[2].lower()
    kind = "encoder counts per sample" if "count" in low else "speed (rpm)" if "rpm" in low else "speed (°/s)"
    return chosen[0], chosen[1], chosen[2], kind


def shipped_series() -> StepSeries:
    """The shipped synthetic estimation experiment (:func:`cdpr.load_step_data`), speed in °/s."""
    est = cdpr.load_step_data().estimation()
    return StepSeries(est.time, est.pwm_percent, est.speed_deg_s, est.sample_time,
                      "shipped synthetic data (data/step_response.csv, estimation experiment; not measured)")


# ------------------------------------------------------------- the model
@dataclass(frozen=True)
class IdentificationView:
    """What the identification explorer shows.

    Attributes
    ----------
    series : StepSeries
    model_name : str
        A key of :data:`MODELS`.
    measurement : str
        'encoder' or 'instantaneous'.
    model : cdpr.FirstOrderModel or cdpr.SecondOrderModel
    simulated : ndarray
        The model's speed for the data's PWM (°/s).
    """

    series: StepSeries
    model_name: str
    measurement: str
    model: object
    simulated: np.ndarray

    @property
    def residuals(self) -> np.ndarray:
        """Measured minus simulated speed (°/s)."""
        return self.series.y - self.simulated

    def parameters(self) -> list[tuple[str, str, float, float, str]]:
        """(name, label, value, standard error, unit) of each identified parameter."""
        m = self.model
        if self.model_name == "second order":
            return [("dc_gain", "Steady gain", m.dc_gain, m.dc_gain_std, "°/s per %"),
                    ("pole", "Slow pole", m.pole, m.pole_std, "1/s"),
                    ("second_pole", "Fast pole", m.second_pole, m.second_pole_std, "1/s")]
        out = [("gain", "Gain (eq. 11 numerator)", m.gain, m.gain_std, _GAIN_UNIT),
               ("pole", "Pole", m.pole, m.pole_std, "1/s")]
        if self.model_name == "first order with dead time":
            out.append(("delay", "Dead time", m.delay, m.delay_std, "s"))
        return out


def model_json(view: IdentificationView) -> str:
    """The identified model as JSON: velocity transfer function (°/s per PWM %), parameters, fit and provenance."""
    tf = view.model.tf
    params = {name: {"value": float(v), "standard_error": float(s), "unit": unit}
              for name, _, v, s, unit in view.parameters()}
    doc = {"kind": "cdpr identified motor model", "model": view.model_name, "measurement": view.measurement,
           "velocity_tf": {"num": [float(c) for c in np.ravel(tf.num[0][0])],
                           "den": [float(c) for c in np.ravel(tf.den[0][0])],
                           "input": "PWM %", "output": "speed (°/s)"},
           "parameters": params, "fit_percent": float(view.model.fit_percent),
           "sample_time_s": view.series.sample_time, "data": view.series.source}
    return json.dumps(doc, indent=1, ensure_ascii=False)


def plant_from_json(text: str) -> tuple[ct.TransferFunction, str]:
    """The position plant (eq. 12's form, :func:`cdpr.position_model`) of a :func:`model_json` document.

    Returns
    -------
    plant : control.TransferFunction
        PWM % → degrees (a dead time, if the model has one, is left out).
    description : str

    Raises
    ------
    ValueError
        If ``text`` is not such a document.
    """
    try:
        doc = json.loads(text)
        num, den = doc["velocity_tf"]["num"], doc["velocity_tf"]["den"]
        coeffs = np.array([*num, *den], dtype=float)
    except (json.JSONDecodeError, KeyError, TypeError) as err:
        raise ValueError(f"not a model of the identification explorer (velocity_tf num/den expected): {err}") \
            from None
    if not (doc.get("kind") == "cdpr identified motor model" and np.all(np.isfinite(coeffs)) and den and den[0]):
        raise ValueError("not a model of the identification explorer (kind, finite num/den with den[0] != 0)")
    plant = cdpr.position_model(ct.tf(num, den))
    delay = doc.get("parameters", {}).get("delay", {}).get("value", 0.0)
    note = f", dead time {delay:.3g} s left out" if delay else ""
    name, measurement = doc.get("model", "model"), doc.get("measurement", "?")
    return plant, f"{name} ({measurement}), fit {doc.get('fit_percent', 0):.4g} %{note}, times an integrator"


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
        A CSV (checked by ``cdpr.explorers.identification.read_step_csv``); :meth:`load_csv` does the same
        from text.
    time_column, pwm_column, output_column, output_kind : ipywidgets.Dropdown
    ppr : NumberInput
        Encoder counts per revolution.
    model, measurement : ipywidgets widgets
        'first order', 'first order with dead time' or 'second order'; 'encoder' or 'instantaneous'.
    upload_message : ipywidgets.HTML
        What happened to the last upload (``cdpr-error`` when it was rejected).
    numbers : dict
        ``fit`` (%), ``rms_residual`` (°/s), and each parameter with ``<name>_std``.
    """

    what_fails = "Cannot identify a model"

    def __init__(self, dpi: int = 100):
        self.shipped = shipped_series()
        self.table: StepTable | None = None
        self.table_name = ""
        self.source = choice(widgets.ToggleButtons, (_SHIPPED,), _SHIPPED, "Data", "source")
        self.upload = widgets.FileUpload(accept=".csv", multiple=False, description="Upload CSV",
                                         layout={"width": "auto"})
        self.upload.add_class("cdpr-upload")
        self.upload_message = widgets.HTML("<span style='font-size:small'>A CSV: a header line, then one row per "
                                           "sample; time (s), PWM (%), counts per sample or speed.</span>")
        self.upload_message.add_class("cdpr-upload-message")
        self.time_column = choice(widgets.Dropdown, ("—",), "—", "Time column (s)", "time_column")
        self.pwm_column = choice(widgets.Dropdown, ("—",), "—", "PWM column (%)", "pwm_column")
        self.output_column = choice(widgets.Dropdown, ("—",), "—", "Output column", "output_column")
        self.output_kind = choice(widgets.Dropdown, tuple(OUTPUT_KINDS), "encoder counts per sample",
                                  "Output is", "output_kind")
        self.ppr = NumberInput("Encoder (counts/rev)", 1.0, 20000.0, 1.0, float(cdpr.load_step_data().ppr), "ppr")
        self.model = choice(widgets.Dropdown, tuple(MODELS), "first order", "Model", "model")
        self.measurement = choice(widgets.ToggleButtons, MEASUREMENTS, "encoder", "Measurement", "measurement")
        view = FigureView((6.0, 5.2), dpi)
        self._init_plot(view.fig)
        self._columns = (self.time_column, self.pwm_column, self.output_column, self.output_kind, self.ppr)
        groups = [("Data", [self.source, self.upload, self.upload_message]),
                  ("Columns of the uploaded file", list(self._columns)),
                  ("Model", [self.model, self.measurement])]
        self._build("Identification of the drive motor from a PWM step", groups, view, _KEY)
        self.watch(self.source, *self._columns, self.model, self.measurement)
        self.upload.observe(self._on_upload, names="value")
        self.update()

    # ---------------------------------------------------------- the data
    def load_csv(self, text: str, name: str = "uploaded file") -> bool:
        """Take a CSV's text as the data; a broken file leaves everything as it was and says why.

        Parameters
        ----------
        text : str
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
            table = read_step_csv(text)
            columns = guess_columns(table.names)
            series = step_series(table, *columns, ppr=float(self.ppr.value), source=name)
        except ValueError as err:
            self.upload_message.value = error_box(f"{name} was not loaded", err)
            return False
        with self.hold_updates():
            self.table, self.table_name = table, name
            for w, value in zip(self._columns[:3], columns[:3], strict=True):
                w.options = table.names
                w.value = value
            self.output_kind.value = columns[3]
            self.source.options = (_SHIPPED, _UPLOADED)
            self.source.value = _UPLOADED
        self.upload_message.value = (f"<span class='cdpr-upload-ok' style='font-size:small'>{html.escape(name)}: "
                                     f"{table.rows} rows at {series.sample_time:g} s taken.</span>")
        self.update()
        return True

    def _on_upload(self, change) -> None:
        if not change["new"]:
            return
        item = change["new"][0]
        try:
            text = bytes(item["content"]).decode("utf-8")
        except UnicodeDecodeError:
            self.upload_message.value = error_box(f"{item['name']} was not loaded",
                                                  ValueError("the file is not UTF-8 text"))
            return
        self.load_csv(text, item["name"])

    def series(self) -> StepSeries:
        """The data in use (raises ValueError when the chosen columns do not form a step experiment)."""
        if self.source.value == _SHIPPED or self.table is None:
            return self.shipped
        return step_series(self.table, self.time_column.value, self.pwm_column.value, self.output_column.value,
                           self.output_kind.value, float(self.ppr.value), self.table_name)

    # ----------------------------------------------------------- numbers
    def compute(self) -> IdentificationView:
        """Fit the chosen model to the data (raises ValueError)."""
        s = self.series()
        fit = getattr(cdpr, MODELS[self.model.value])
        model = fit(s.t, s.u, s.y, measurement=self.measurement.value)
        return IdentificationView(s, self.model.value, self.measurement.value, model, model.simulate(s.u))

    def rows(self, result: IdentificationView) -> list[tuple[str, float, str, str]]:
        rows = [("Fit (MATLAB compare)", result.model.fit_percent, "%", "fit")]
        for name, label, value, std, unit in result.parameters():
            rows += [(label, value, unit, name), ("± standard error", std, unit, f"{name}_std")]
        rms = float(np.sqrt(np.mean(result.residuals ** 2)))
        return rows + [("RMS residual", rms, "°/s", "rms_residual")]

    def notes(self, result: IdentificationView) -> str:
        s = result.series
        payload = base64.b64encode(model_json(result).encode("utf-8")).decode("ascii")
        return (f"<p>{html.escape(s.source)}: {s.t.size} samples at {s.sample_time:g} s. "
                "Standard errors from the least-squares Jacobian (optimistic when the residuals are "
                "correlated).</p><p><a download='cdpr_motor_model.json' class='cdpr-download' "
                f"href='data:application/json;base64,{payload}'>Download the model (JSON) for the tuner</a></p>")

    def redraw(self, result: IdentificationView) -> None:
        """Update the fit and residual plots (rendered by :meth:`update`).

        Parameters
        ----------
        result : IdentificationView
            What :meth:`compute` returned.
        """
        s = result.series
        self._measured.set_data(s.t, s.y)
        self._fitted.set_data(s.t, result.simulated)
        self._residual.set_data(s.t, result.residuals)
        for ax in (self._ax_fit, self._ax_res):
            ax.relim()
            ax.autoscale_view()
        self._ax_fit.set_title(f"{result.model_name}, {result.measurement}: fit {result.model.fit_percent:.2f} %",
                               fontsize="small")

    def _init_plot(self, fig) -> None:
        self._ax_fit, self._ax_res = fig.subplots(2, 1, sharex=True, height_ratios=[1.6, 1.0])
        (self._measured,) = self._ax_fit.plot([], [], color="0.55", lw=0.8, label="measured")
        (self._fitted,) = self._ax_fit.plot([], [], color="tab:blue", lw=1.4, label="model")
        self._ax_fit.set_ylabel("speed (°/s)")
        (self._residual,) = self._ax_res.plot([], [], color="tab:red", lw=0.8)
        self._ax_res.axhline(0.0, color="0.3", lw=0.8)
        self._ax_res.set_ylabel("residual (°/s)")
        self._ax_res.set_xlabel("time (s)")


def identification_app(**kwargs) -> IdentificationApp:
    """The identification explorer (see :class:`IdentificationApp`).

    Parameters
    ----------
    **kwargs
        Passed on to :class:`IdentificationApp` (``dpi``).
    """
    return IdentificationApp(**kwargs)
