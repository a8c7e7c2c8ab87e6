"""DC-motor identification from PWM step data (paper §3.3.1, eq. 9-12).

The paper steps the motor's PWM, turns quadrature-encoder counts per sample
into a speed (eq. 10), fits one pole and no zero with MATLAB's identification
toolbox, 17.18/(s + 1.933) with an 88.61 % fit (eq. 11), and multiplies by an
integrator to get the position model (eq. 12). This module does the same with
python-control and scipy.optimize, on a synthetic stand-in for the paper's
unpublished data (:mod:`cdpr.synthetic`, ``data/step_response.csv``).

Units of eq. 11 (our reading)
-----------------------------
The paper gives eq. 11 no units. Read literally (rpm per PWM percent, as
eq. 10 suggests), its steady gain 17.18/1.933 = 8.89 would drive the 70:1
motor to 889 rpm at 100 % PWM, six times its 150 rpm free speed (Table 3).
Read as **degrees per second per PWM percent**, 100 % PWM gives 889 °/s =
148 rpm, 1 % under the free speed. Other readings (PWM as a 0-1 fraction,
rad/s, the motor side of the gearbox) miss by a factor 8 to 17
(:func:`full_pwm_speed_readings`). We therefore fit the speed in °/s
(eq. 10's rpm times 6) against PWM in percent, and say so wherever the
numbers are shown; it is a reading, not something the paper states.

The fitting functions themselves are unit-agnostic: the gain comes out in
the unit of ``y`` per unit of ``u`` per second.

What a sample is (the measurement model)
----------------------------------------
Each fitting function takes ``measurement``, one of :data:`MEASUREMENTS`:

* ``"encoder"`` (default): each sample is the *mean* speed over the sample
  period ending at it, which is what eq. 10's counts per period are; the
  model is simulated as eq. 12's angle, differenced over each period.
* ``"instantaneous"``: each sample is the speed at that instant, as a
  general-purpose tool (MATLAB's, presumably the paper's) assumes.

Fitting one model to the other's data behaves like a half-sample lag: the
pole comes out biased by about ``pole·T/2`` (the encoder model on
instantaneous samples of 30/(s + 4) at 10 ms gives a pole 2 % high).

The input is held from each sample to the next and the system is at rest
before the first sample, so a step at sample 0 (``u`` non-zero from the
start) is a step like any other.
"""

from __future__ import annotations

import csv
import hashlib
import math
from dataclasses import dataclass, field, replace
from pathlib import Path

import control
import numpy as np
from scipy.optimize import least_squares
from scipy.signal import lfilter

from ._data import data_path
from .paper import PAPER, Comparison, compare
from .synthetic import (
    ESTIMATION_LEVELS,
    SEED,
    VALIDATION_LEVELS,
    MotorParameters,
    NoiseModel,
    step_schedule,
    synthetic_counts,
)

__all__ = [
    "STEP_DATA_FILE",
    "STEP_DATA_COLUMNS",
    "StepData",
    "load_step_data",
    "make_step_data",
    "save_step_data",
    "counts_to_rpm",
    "rpm_to_counts",
    "RPM_TO_DEG_PER_S",
    "fit_percent",
    "simulate_zoh",
    "FirstOrderModel",
    "SecondOrderModel",
    "identify_first_order",
    "identify_first_order_dead_time",
    "identify_second_order",
    "position_model",
    "full_pwm_speed_readings",
    "identify_synthetic",
    "paper_comparisons",
    "MotorParameters",
    "NoiseModel",
    "MEASUREMENTS",
]

#: The measurement models the fitting functions accept (see the module docstring).
MEASUREMENTS = ("encoder", "instantaneous")

#: Name of the shipped step-response file in ``data/``.
STEP_DATA_FILE = "step_response.csv"
#: Its columns, units in the names.
STEP_DATA_COLUMNS = ("experiment", "time_s", "pwm_percent", "encoder_counts")
#: Degrees per second in one rpm.
RPM_TO_DEG_PER_S = 6.0
_REQUIRED_META = ("ppr", "sample_time_s", "validation_experiment")


# --------------------------------------------------------------------- eq. 10
def _check_encoder(ppr, sample_time) -> None:
    if not (np.all(np.isfinite(ppr)) and np.all(np.asarray(ppr) > 0)):
        raise ValueError(f"ppr must be > 0 counts per revolution, got {ppr!r}")
    if not (np.all(np.isfinite(sample_time)) and np.all(np.asarray(sample_time) > 0)):
        raise ValueError(f"sample_time must be > 0 s, got {sample_time!r}")


def counts_to_rpm(counts, ppr=4480, sample_time=0.01):
    """Eq. 10: encoder counts per sample to output speed (rpm).

    ω = counts / ppr · 60 / T.

    Parameters
    ----------
    counts : array_like
        Counts registered during one sample period.
    ppr : float
        Counts per revolution, > 0 (the paper's 4480).
    sample_time : float
        T, the sample period (s), > 0 (the paper's 0.01).
    """
    _check_encoder(ppr, sample_time)
    return np.asarray(counts, dtype=float) / ppr * 60.0 / sample_time


def rpm_to_counts(rpm, ppr=4480, sample_time=0.01):
    """Inverse of eq. 10: the (real-valued) counts per sample of a speed in rpm."""
    _check_encoder(ppr, sample_time)
    return np.asarray(rpm, dtype=float) * ppr * sample_time / 60.0


def fit_percent(y, y_hat):
    """MATLAB ``compare``'s fit: 100 (1 - ‖y - ŷ‖ / ‖y - mean(y)‖), over the last axis.

    Parameters
    ----------
    y : array_like
        Measured output, not constant along the last axis.
    y_hat : array_like
        Simulated output, broadcastable to ``y``.

    Returns
    -------
    float or ndarray
        The fit in percent (100 is perfect; it can be negative).
    """
    y, y_hat = np.broadcast_arrays(np.asarray(y, float), np.asarray(y_hat, float))
    if not (np.all(np.isfinite(y)) and np.all(np.isfinite(y_hat))):
        raise ValueError("y and y_hat must be finite")
    spread = np.linalg.norm(y - y.mean(axis=-1, keepdims=True), axis=-1)
    if np.any(spread == 0):
        raise ValueError("y must not be constant along its last axis (the fit is undefined)")
    fit = 100.0 * (1.0 - np.linalg.norm(y - y_hat, axis=-1) / spread)
    return float(fit) if np.ndim(fit) == 0 else fit


# ---------------------------------------------------------------------- data
@dataclass(frozen=True, eq=False)
class StepData:
    """PWM step experiments with raw encoder counts (one row per sample).

    Attributes
    ----------
    experiment : ndarray of int
        Experiment number of each row.
    time : ndarray
        Time (s) since the start of the row's experiment, uniform step ``sample_time``.
    pwm_percent : ndarray
        PWM command (percent of the supply) held from the row's time to the next.
    counts : ndarray of int
        Encoder counts registered during the sample period ending at the row's time.
    ppr : int
        Encoder counts per output revolution.
    sample_time : float
        Sample period (s).
    validation_experiment : int
        The experiment kept out of the fit, for validation only.
    source : str
        Where the data comes from (a file path, or how it was generated).
    metadata : dict
        Every ``# key: value`` line of the file's preamble.
    """

    experiment: np.ndarray
    time: np.ndarray
    pwm_percent: np.ndarray
    counts: np.ndarray
    ppr: int
    sample_time: float
    validation_experiment: int
    source: str = ""
    metadata: dict = field(default_factory=dict)

    @property
    def experiments(self) -> tuple[int, ...]:
        """The experiment numbers, in order."""
        return tuple(int(e) for e in np.unique(self.experiment))

    @property
    def speed_rpm(self) -> np.ndarray:
        """Output speed from eq. 10 (rpm)."""
        return counts_to_rpm(self.counts, self.ppr, self.sample_time)

    @property
    def speed_deg_s(self) -> np.ndarray:
        """Output speed (°/s): eq. 10 times 6, the unit in which we read eq. 11."""
        return self.speed_rpm * RPM_TO_DEG_PER_S

    def select(self, experiment: int) -> StepData:
        """The rows of one experiment."""
        if experiment not in self.experiments:
            raise ValueError(f"experiment must be one of {self.experiments}, got {experiment!r}")
        rows = self.experiment == experiment
        return replace(self, experiment=self.experiment[rows], time=self.time[rows],
                       pwm_percent=self.pwm_percent[rows], counts=self.counts[rows])

    def estimation(self) -> StepData:
        """The first experiment that is not the validation one (the one we fit)."""
        return self.select(next(e for e in self.experiments if e != self.validation_experiment))

    def validation(self) -> StepData:
        """The held-out experiment."""
        return self.select(self.validation_experiment)


def _sidecar(path: Path) -> Path:
    return path.with_name(path.name + ".sha256")


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _verify_checksum(path: Path) -> None:
    side = _sidecar(path)
    if not side.is_file():
        raise ValueError(f"{path}: no checksum file {side.name} next to it")
    text = side.read_text(encoding="utf-8").split()
    expected = text[0].lower() if text else ""
    actual = _sha256(path)
    if actual != expected:
        raise ValueError(f"{path}: SHA-256 {actual} does not match {expected or '(empty)'} in {side.name}; "
                         "the file was changed or corrupted (regenerate it with scripts/generate_step_data.py)")


def _parse_meta(path: Path, lines: list[str]) -> tuple[dict, int]:
    meta, n = {}, 0
    while n < len(lines) and lines[n].startswith("#"):
        key, sep, value = lines[n][1:].partition(":")
        if sep:
            meta[key.strip()] = value.strip()
        n += 1
    for key in _REQUIRED_META:
        if key not in meta:
            raise ValueError(f"{path}: preamble lacks the line '# {key}: ...'")
    return meta, n


def _parse_rows(path: Path, lines: list[str], start: int) -> dict[str, np.ndarray]:
    if start >= len(lines):
        raise ValueError(f"{path}: no header line after the preamble (expected {','.join(STEP_DATA_COLUMNS)})")
    header = [h.strip() for h in lines[start].split(",")]
    for name in STEP_DATA_COLUMNS:
        if name not in header:
            raise ValueError(f"{path}, line {start + 1}: missing column '{name}' in the header {header}")
    index = [header.index(name) for name in STEP_DATA_COLUMNS]
    rows = []
    for n, row in enumerate(csv.reader(lines[start + 1:]), start=start + 2):
        if not row:
            continue
        if len(row) != len(header):
            raise ValueError(f"{path}, line {n}: {len(row)} fields, the header has {len(header)}")
        values = []
        for name, i in zip(STEP_DATA_COLUMNS, index, strict=True):
            try:
                v = float(row[i])
            except ValueError:
                raise ValueError(f"{path}, line {n}, column '{name}': {row[i]!r} is not a number") from None
            if not math.isfinite(v):
                raise ValueError(f"{path}, line {n}, column '{name}': {row[i]!r} is not finite (NaN or inf)")
            if name in ("experiment", "encoder_counts") and v != int(v):
                raise ValueError(f"{path}, line {n}, column '{name}': {row[i]!r} is not an integer")
            values.append(v)
        rows.append((n, *values))
    if not rows:
        raise ValueError(f"{path}: the file has a header but no data rows")
    table = np.array(rows)
    return {"line": table[:, 0].astype(int), **{c: table[:, i + 1] for i, c in enumerate(STEP_DATA_COLUMNS)}}


def _check_time(path: Path, cols: dict, sample_time: float) -> None:
    exp, t, line = cols["experiment"], cols["time_s"], cols["line"]
    same = exp[1:] == exp[:-1]
    dt = np.diff(t)
    bad = np.flatnonzero(same & (dt <= 0))
    if bad.size:
        k = bad[0] + 1
        raise ValueError(f"{path}, line {line[k]}, column 'time_s': {t[k]} s does not increase from {t[k - 1]} s "
                         f"(experiment {int(exp[k])})")
    bad = np.flatnonzero(same & ~np.isclose(dt, sample_time, rtol=1e-6, atol=1e-9))
    if bad.size:
        k = bad[0] + 1
        raise ValueError(f"{path}, line {line[k]}, column 'time_s': step {dt[k - 1]:.6g} s from the previous row "
                         f"is not the sample time {sample_time} s (non-uniform time)")
    starts = np.flatnonzero(np.r_[True, ~same])
    if np.unique(exp[starts]).size != starts.size:
        raise ValueError(f"{path}, column 'experiment': an experiment's rows are not contiguous")


def load_step_data(path: str | Path | None = None) -> StepData:
    """Read a step-response CSV, verifying its checksum and contents.

    The file starts with ``# key: value`` lines (``ppr``, ``sample_time_s``,
    ``validation_experiment`` required), then a header naming the columns
    :data:`STEP_DATA_COLUMNS` (units in the names), then one row per sample.
    Its SHA-256 must match the first word of ``<file>.sha256`` next to it.

    Parameters
    ----------
    path : str or Path, optional
        The file; defaults to the shipped ``data/step_response.csv``.

    Raises
    ------
    ValueError
        Naming the file, the line or column and what is wrong: an empty file,
        a wrong or missing checksum, a missing column, a non-number, NaN,
        non-increasing or non-uniform time.
    """
    path = Path(path) if path is not None else data_path(STEP_DATA_FILE)
    if not path.is_file():
        raise ValueError(f"{path}: no such file")
    if path.stat().st_size == 0:
        raise ValueError(f"{path}: the file is empty")
    _verify_checksum(path)
    lines = path.read_text(encoding="utf-8").splitlines()
    meta, start = _parse_meta(path, lines)
    try:
        ppr, sample_time = int(meta["ppr"]), float(meta["sample_time_s"])
        validation = int(meta["validation_experiment"])
    except ValueError as err:
        raise ValueError(f"{path}: preamble value is not a number ({err})") from None
    _check_encoder(ppr, sample_time)
    cols = _parse_rows(path, lines, start)
    _check_time(path, cols, sample_time)
    exp = cols["experiment"].astype(int)
    if validation not in exp:
        raise ValueError(f"{path}: validation_experiment {validation} is not among the experiments")
    return StepData(exp, cols["time_s"], cols["pwm_percent"], cols["encoder_counts"].astype(np.int64),
                    ppr, sample_time, validation, str(path), meta)


def make_step_data(seed: int = SEED, motor: MotorParameters | None = None,
                   noise: NoiseModel | None = None) -> StepData:
    """Generate the synthetic step experiments (estimation, then validation).

    Parameters
    ----------
    seed : int
        Seed of every random draw (:data:`cdpr.synthetic.SEED` for the shipped file).
    motor : MotorParameters, optional
        The "true" motor; defaults to ``MotorParameters.from_datasheet()``.
    noise : NoiseModel, optional
        Disturbance, jitter and encoder; defaults to ``NoiseModel()``.
    """
    motor = MotorParameters.from_datasheet() if motor is None else motor
    noise = NoiseModel() if noise is None else noise
    parts = []
    for number, levels in enumerate((ESTIMATION_LEVELS, VALIDATION_LEVELS), start=1):
        t, u = step_schedule(levels)
        counts = synthetic_counts(motor, t, u, noise, seed=seed * 10 + number)
        parts.append((np.full(t.size, number), t, u, counts))
    exp, t, u, counts = (np.concatenate(c) for c in zip(*parts, strict=True))
    meta = {"synthetic": "true", "seed": str(seed), "ppr": str(noise.ppr), "sample_time_s": "0.01",
            "validation_experiment": "2"}
    return StepData(exp.astype(int), t, u, counts, noise.ppr, 0.01, 2,
                    f"cdpr.make_step_data(seed={seed})", meta)


def save_step_data(data: StepData, path: str | Path) -> str:
    """Write ``data`` as CSV plus its ``.sha256`` file; return the SHA-256 (hex)."""
    path = Path(path)
    preamble = [
        "# SYNTHETIC DATA - PWM step experiments of a simulated DC gear-motor standing in for the paper's",
        "# unpublished Fig. 13 data; not measured on hardware. Made by scripts/generate_step_data.py.",
        *(f"# {k}: {v}" for k, v in data.metadata.items()),
        ",".join(STEP_DATA_COLUMNS),
    ]
    rows = [f"{e},{t:.2f},{u:g},{c}" for e, t, u, c in
            zip(data.experiment, data.time, data.pwm_percent, data.counts, strict=True)]
    path.write_text("\n".join(preamble + rows) + "\n", encoding="utf-8")
    digest = _sha256(path)
    _sidecar(path).write_text(f"{digest}  {path.name}\n", encoding="utf-8")
    return digest


# ------------------------------------------------------------------- models
def _check_measurement(measurement) -> bool:
    """True for the encoder model (mean over the sample period), False for instantaneous samples."""
    if measurement not in MEASUREMENTS:
        raise ValueError(f"measurement must be one of {MEASUREMENTS}, got {measurement!r}")
    return measurement == "encoder"


def _check_series(t, u, y):
    t, u, y = (np.asarray(a, dtype=float) for a in (t, u, y))
    if not (t.ndim == 1 and t.shape == u.shape == y.shape and t.size >= 10):
        raise ValueError(f"t, u and y must be 1-D of the same length >= 10, got shapes {t.shape}, {u.shape}, "
                         f"{y.shape}")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(u)) and np.all(np.isfinite(y))):
        raise ValueError("t, u and y must be finite (no NaN or inf)")
    dt = np.diff(t)
    if not (dt[0] > 0 and np.allclose(dt, dt[0], rtol=1e-6, atol=1e-12)):
        raise ValueError("t must increase uniformly (a constant sample time > 0 s)")
    if np.all(u == 0):
        raise ValueError("u must contain at least one step: it is 0 throughout (the system starts at rest, so a "
                         "constant non-zero u is a step at sample 0 and is accepted)")
    return float(dt[0]), u, y


def simulate_zoh(tf, u, sample_time: float, measurement: str = "instantaneous") -> np.ndarray:
    """Response of a continuous ``tf`` to samples of ``u`` held between samples, from rest.

    Discretises with ``control.c2d(tf, sample_time, 'zoh')`` and filters;
    equal to ``control.forced_response`` of that discrete system.

    Parameters
    ----------
    tf : control.TransferFunction
        Continuous-time, single input and output.
    u : array_like
        Input samples, each held for ``sample_time`` (s).
    sample_time : float
        Sample period (s), > 0.
    measurement : {"instantaneous", "encoder"}
        ``"instantaneous"`` (default): the output at each sample;
        ``"encoder"``: its mean over the sample period ending at each sample
        (what counting encoder pulses measures, eq. 10), the difference of the
        sampled integral (eq. 12's model) divided by T.
    """
    _check_encoder(1, sample_time)
    if _check_measurement(measurement):
        angle = simulate_zoh(position_model(tf), u, sample_time)
        return np.diff(angle, prepend=angle[0]) / sample_time
    sysd = control.c2d(tf, sample_time, "zoh")
    num, den = sysd.num[0][0], sysd.den[0][0]
    num = np.concatenate([np.zeros(den.size - num.size), num])
    return lfilter(num / den[0], den / den[0], np.asarray(u, float))


def _first_order_response(gain: float, pole: float, delay: float, u: np.ndarray, sample_time: float,
                          mean: bool) -> np.ndarray:
    """Exact sampled response of gain·e^{-delay s}/(s + pole) to a held input, from rest.

    The delayed input changes once inside each period, a fraction ``frac``
    into it; the sub-interval solutions of the first-order ODE are exact.
    With ``mean`` the output is averaged over the period ending at each sample.
    """
    T = sample_time
    a, dc = math.exp(-pole * T), gain / pole
    n, frac = divmod(delay / T, 1.0)
    early, late = math.exp(-pole * frac * T), math.exp(-pole * (1.0 - frac) * T)
    padded = np.concatenate([np.zeros(int(n) + 1), u])[: u.size + 1]
    old, new = padded[:-1], padded[1:]
    start = lfilter([0.0, 1.0], [1.0, -a], dc * ((late - a) * old + (1.0 - late) * new))
    if not mean:
        return start
    mid = dc * old + (start - dc * old) * early
    area = (dc * old * frac * T + (start - dc * old) * (1.0 - early) / pole
            + dc * new * (1.0 - frac) * T + (mid - dc * new) * (1.0 - late) / pole)
    return np.concatenate([[0.0], area[:-1] / T])


def _initial_guess(t, u, y) -> tuple[float, float]:
    """Steady gain from the last quarter of each level; pole from the 63 % time of the biggest step.

    The rest before the first sample counts as a level (input 0, output 0).
    """
    edges = np.r_[0, 0, np.flatnonzero(np.diff(u)) + 1, u.size]
    levels, finals = [0.0], [0.0]
    for a, b in zip(edges[1:-1], edges[2:], strict=True):
        levels.append(u[a])
        finals.append(y[a + 3 * (b - a) // 4: b].mean())
    levels, finals = np.array(levels), np.array(finals)
    dc = float(levels @ finals / (levels @ levels))
    k = int(np.argmax(np.abs(np.diff(levels)))) + 1
    start, stop = edges[k], edges[k + 1]
    target = finals[k - 1] + 0.632 * (finals[k] - finals[k - 1])
    past = (y[start:stop] - target) * np.sign(finals[k] - finals[k - 1]) >= 0
    t63 = (np.argmax(past) + 1) * (t[1] - t[0]) if past.any() else t[stop - 1] - t[start]
    pole = 1.0 / max(t63, t[1] - t[0])
    return dc * pole, pole


def _fit(residual, x0, lower, upper, y):
    """least_squares around ``residual``; the solution and its standard errors."""
    sol = least_squares(residual, x0, bounds=(lower, upper), x_scale="jac")
    dof = max(y.size - sol.x.size, 1)
    cov = np.linalg.pinv(sol.jac.T @ sol.jac) * (2 * sol.cost / dof)
    return sol.x, np.sqrt(np.diag(cov))


@dataclass(frozen=True)
class FirstOrderModel:
    """gain·e^{-delay s}/(s + pole), identified from sampled step data.

    Attributes
    ----------
    gain : float
        Numerator (unit of y per unit of u per second).
    pole : float
        Pole (1/s).
    delay : float
        Dead time (s); 0 for :func:`identify_first_order`.
    fit_percent : float
        MATLAB-style fit on the data it was identified from (%).
    gain_std, pole_std, delay_std : float
        Standard errors from the Jacobian at the optimum; optimistic when the
        residuals are correlated (they are, with a load disturbance).
    sample_time : float
        Sample period of the data (s).
    measurement : str
        The measurement model it was fitted with, one of :data:`MEASUREMENTS`
        (``"encoder"``: each sample the mean over its period).
    """

    gain: float
    pole: float
    delay: float
    fit_percent: float
    gain_std: float
    pole_std: float
    delay_std: float
    sample_time: float
    measurement: str = "encoder"

    @property
    def tf(self) -> control.TransferFunction:
        """gain/(s + pole) as a python-control transfer function (the delay, if any, apart).

        Named like eq. 11: input "PWM %", output "speed (°/s)".
        """
        return control.tf([self.gain], [1.0, self.pole], inputs="PWM %", outputs="speed (°/s)", name="eq 11")

    @property
    def dc_gain(self) -> float:
        """Steady output per unit input, gain/pole."""
        return self.gain / self.pole

    @property
    def time_constant(self) -> float:
        """1/pole (s)."""
        return 1.0 / self.pole

    def simulate(self, u) -> np.ndarray:
        """Sampled response to the held input samples ``u``, from rest."""
        return _first_order_response(self.gain, self.pole, self.delay, np.asarray(u, float), self.sample_time,
                                     _check_measurement(self.measurement))

    def fit_on(self, u, y) -> float:
        """Fit (%) of this model on other data, e.g. the validation experiment."""
        return fit_percent(y, self.simulate(u))


@dataclass(frozen=True)
class SecondOrderModel:
    """dc_gain·p1·p2/((s + p1)(s + p2)): two real poles, no zero.

    Attributes
    ----------
    dc_gain : float
        Steady output per unit input.
    pole, second_pole : float
        The slow (mechanical) and fast poles (1/s).
    fit_percent : float
        Fit on the identification data (%).
    dc_gain_std, pole_std, second_pole_std : float
        Standard errors from the Jacobian.
    sample_time : float
        Sample period (s).
    measurement : str
        As in :class:`FirstOrderModel`.
    """

    dc_gain: float
    pole: float
    second_pole: float
    fit_percent: float
    dc_gain_std: float
    pole_std: float
    second_pole_std: float
    sample_time: float
    measurement: str = "encoder"

    @property
    def tf(self) -> control.TransferFunction:
        """The model as a python-control transfer function."""
        p1, p2 = self.pole, self.second_pole
        return control.tf([self.dc_gain * p1 * p2], [1.0, p1 + p2, p1 * p2])

    def simulate(self, u) -> np.ndarray:
        """Sampled response to the held input samples ``u``, from rest."""
        return simulate_zoh(self.tf, u, self.sample_time, self.measurement)

    def fit_on(self, u, y) -> float:
        """Fit (%) of this model on other data."""
        return fit_percent(y, self.simulate(u))


def identify_first_order(t, u, y, measurement: str = "encoder") -> FirstOrderModel:
    """Fit gain/(s + pole) to a step experiment, as the paper's eq. 11.

    Each candidate is simulated from rest with the input held between samples
    inside ``scipy.optimize.least_squares``, starting from the steady gain and
    63 % time read off the data. The simulation is the exact zero-order-hold
    solution, equal (the tests check it) to ``control.forced_response`` of
    ``control.c2d(tf, T)``, or, for the encoder model, of the c2d position
    model differenced over each sample.

    Parameters
    ----------
    t : array_like
        Uniform sample times (s).
    u : array_like
        Input held from each sample to the next (e.g. PWM %), not 0 throughout;
        the system is at rest before ``t[0]``, so ``u`` may step at sample 0.
    y : array_like
        Measured output at each sample (e.g. speed in °/s).
    measurement : {"encoder", "instantaneous"}
        ``"encoder"`` (default): each ``y`` is the mean over the sample period
        ending at it, as eq. 10 gives from counted pulses; ``"instantaneous"``:
        the value at that instant, as a general-purpose tool assumes. Fitting
        with the wrong one biases the pole by about pole·T/2.

    Raises
    ------
    ValueError
        If ``measurement`` is not one of :data:`MEASUREMENTS`, the series are
        not 1-D, finite, of one length >= 10 and uniformly sampled, or ``u`` is 0 throughout.
    """
    mean = _check_measurement(measurement)
    T, u, y = _check_series(t, u, y)
    x0 = _initial_guess(np.asarray(t, float), u, y)

    def simulate(x):
        return _first_order_response(x[0], x[1], 0.0, u, T, mean)

    (gain, pole), std = _fit(lambda x: simulate(x) - y, x0, [-np.inf, 1e-6], [np.inf, 10.0 / T], y)
    fit = fit_percent(y, simulate([gain, pole]))
    return FirstOrderModel(float(gain), float(pole), 0.0, fit, float(std[0]), float(std[1]), 0.0, T, measurement)


def identify_first_order_dead_time(t, u, y, measurement: str = "encoder",
                                   max_delay: float = 0.5) -> FirstOrderModel:
    """Fit gain·e^{-delay s}/(s + pole), the dead time bounded by ``max_delay`` (s).

    Parameters and errors are those of :func:`identify_first_order`.
    """
    base = identify_first_order(t, u, y, measurement)
    T, u, y = _check_series(t, u, y)
    mean = _check_measurement(measurement)

    def simulate(x):
        return _first_order_response(x[0], x[1], x[2], u, T, mean)

    x, std = _fit(lambda x: simulate(x) - y, [base.gain, base.pole, 0.25 * T],
                  [-np.inf, 1e-6, 0.0], [np.inf, 10.0 / T, max_delay], y)
    fit = fit_percent(y, simulate(x))
    x, std = x.tolist(), std.tolist()
    return FirstOrderModel(x[0], x[1], x[2], fit, std[0], std[1], std[2], T, measurement)


def identify_second_order(t, u, y, measurement: str = "encoder") -> SecondOrderModel:
    """Fit two real poles and no zero (the paper's procedure with 2 poles instead of 1).

    Parameters and errors are those of :func:`identify_first_order`; the fast
    pole is searched as a time constant, so it may run off to "invisible" (> 10⁴/T).
    """
    base = identify_first_order(t, u, y, measurement)
    T, u, y = _check_series(t, u, y)

    def simulate(x):
        k, p1, tau2 = x
        return simulate_zoh(control.tf([k * p1], [tau2, 1.0 + tau2 * p1, p1]), u, T, measurement)

    x, std = _fit(lambda x: simulate(x) - y, [base.dc_gain, base.pole, 0.1 * T],
                  [-np.inf, 1e-6, 1e-4 * T], [np.inf, 10.0 / T, 10.0], y)
    k, p1, tau2 = x.tolist()
    fit = fit_percent(y, simulate(x))
    return SecondOrderModel(k, p1, 1.0 / tau2, fit, float(std[0]), float(std[1]), float(std[2]) / tau2**2, T,
                            measurement)


def position_model(velocity) -> control.TransferFunction:
    """Eq. 12: the position model, the velocity model times an integrator (eq. 9).

    Parameters
    ----------
    velocity : control.TransferFunction or FirstOrderModel
        Speed per input, e.g. °/s per PWM % (our reading of eq. 11).

    Returns
    -------
    control.TransferFunction
        Angle per input: degrees per PWM % when ``velocity`` is in °/s per %
        (named "eq 12", input "PWM %", output "angle (°)").
    """
    tf = velocity.tf if hasattr(velocity, "tf") else velocity
    pos = tf * control.tf([1.0], [1.0, 0.0])
    return control.tf(pos.num, pos.den, inputs="PWM %", outputs="angle (°)", name="eq 12")


def full_pwm_speed_readings(gain: float, pole: float) -> dict[str, float]:
    """Output-shaft speed (rpm) at 100 % PWM that eq. 11 implies under each unit reading.

    Compare with the free speed of Table 3 (150 rpm at 12 V).
    """
    dc = gain / pole
    ratio = PAPER.value("motor.gear_ratio")
    return {
        "rpm per PWM % (eq. 10 literally)": 100.0 * dc,
        "°/s per PWM % (our reading)": 100.0 * dc / RPM_TO_DEG_PER_S,
        "rpm per PWM fraction (0-1)": dc,
        "rad/s per PWM %": 100.0 * dc * 60.0 / (2 * math.pi),
        f"motor-side rpm per PWM % (before the {ratio}:1 gearbox)": 100.0 * dc / ratio,
    }


def identify_synthetic(noise: NoiseModel | None = None, seed: int = SEED,
                       motor: MotorParameters | None = None) -> FirstOrderModel:
    """Regenerate the estimation experiment with ``noise`` and fit one pole to it (°/s per %).

    For studies of how the fit depends on the encoder and the noise.
    """
    est = make_step_data(seed, motor, noise).estimation()
    return identify_first_order(est.time, est.pwm_percent, est.speed_deg_s)


def paper_comparisons() -> list[Comparison]:
    """Every comparison of §3.3.1 with the paper, computed from the shipped data; all are calibrations.

    The stand-in motor (:mod:`cdpr.synthetic`) was made to land on the paper:
    its mechanical time constant sets the pole, its jitter and load
    disturbance set the fit, and its back-EMF constant is built from Table 3's
    150 rpm free speed, which sets the steady gain (so the gain, pole × steady
    gain, and the speed at 100 % PWM return inputs). Every row is therefore
    labelled calibrated; none is evidence about the paper's motor or about the
    units of eq. 11 (that check is :func:`full_pwm_speed_readings`, the paper's
    eq. 11 against its own Table 3). Eq. 12's coefficients are eq. 11's gain
    and pole, so they are not compared a second time.
    """
    est = load_step_data().estimation()
    model = identify_first_order(est.time, est.pwm_percent, est.speed_deg_s)
    unit = "°/s per PWM % per s (our reading; the paper states none)"
    rows = [
        ("identification.velocity_tf_gain", model.gain, "Velocity gain, eq. 11 (synthetic data; steady gain from "
         "Table 3's free speed, pole set by the assumed inertia)"),
        ("identification.velocity_tf_pole", model.pole, "Velocity pole, eq. 11 (synthetic data; set by the assumed "
         "mechanical time constant)"),
        ("identification.fit_percent", model.fit_percent, "Fit of the one-pole model (synthetic data; set by the "
         "assumed jitter and load disturbance)"),
        ("motor.free_speed_rpm", 100.0 * model.dc_gain / RPM_TO_DEG_PER_S,
         "Speed at 100 % PWM of the identified model vs free speed (synthetic data; the stand-in is built from it)"),
    ]
    out = [compare(key, ours, label, chapter="3.3.1", calibrated=True) for key, ours, label in rows]
    return [replace(out[0], unit=unit), *out[1:]]
