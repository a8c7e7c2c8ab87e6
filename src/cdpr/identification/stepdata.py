"""Step-response data of §3.3.1: the file format, its checksum, and eq. 10.

The paper steps the motor's PWM and turns the quadrature-encoder counts of
each sample period into a speed (eq. 10). Its data is not published, so the
repository ships a synthetic stand-in, ``data/step_response.csv`` (made by
:func:`make_step_data` from :mod:`cdpr.identification.synthetic`), with a SHA-256 sidecar
``step_response.csv.sha256``. The fits are in :mod:`cdpr.identification`.

File format
-----------
``# key: value`` lines (``ppr``, ``sample_time_s`` and
``validation_experiment`` required; the names are the file's and do not
change), a header naming the columns ``experiment,time_s,pwm_percent,encoder_counts`` (units in the names), then
one row per sample. :class:`StepData` calls the same quantities
``encoder_ppr`` and ``dt``, the package's names.

Units: time in s, PWM in percent of the supply, raw encoder counts; speeds
in rpm (eq. 10) and °/s (eq. 10 times 6, the unit in which we read eq. 11).
"""

from __future__ import annotations

import csv
import hashlib
import math
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike

from .._data import data_path
from .._validate import integer, positive, real_array
from ..units import PAPER_DT, counts_to_rpm, rpm_to_deg_s
from .fitting import FitResult, identify_first_order
from .synthetic import (
    _ESTIMATION_LEVELS,
    _SEED,
    _VALIDATION_LEVELS,
    MotorParams,
    _step_schedule,
    _synthetic_counts,
)

__all__ = [
    "StepData",
    "load_step_data",
    "make_step_data",
]

#: Name of the shipped step-response file in ``data/``.
_STEP_DATA_FILE = "step_response.csv"
#: Its columns, units in the names.
_STEP_DATA_COLUMNS = ("experiment", "time_s", "pwm_percent", "encoder_counts")
_REQUIRED_META = ("ppr", "sample_time_s", "validation_experiment")

# ------------------------------------------------------- eq. 10 (cdpr.units.counts_to_rpm)
def _encoder(encoder_ppr: ArrayLike, dt: ArrayLike) -> None:
    """Checks eq. 10's ``encoder_ppr`` (counts per revolution) and ``dt`` (s): both > 0, numbers or arrays."""
    real_array("encoder_ppr", encoder_ppr, lo=0.0, lo_open=True, unit="counts per revolution")
    real_array("dt", dt, lo=0.0, lo_open=True, unit="s")


@dataclass(frozen=True, eq=False)
class StepData:
    """PWM step experiments with raw encoder counts (one row per sample).

    Attributes
    ----------
    experiment : ndarray of int
        Experiment number of each row.
    time : ndarray
        Time (s) since the start of the row's experiment, uniform step ``dt``.
    pwm_percent : ndarray
        PWM command (percent of the supply) held from the row's time to the next.
    counts : ndarray of int
        Encoder counts registered during the sample period ending at the row's time.
    encoder_ppr : int
        Encoder counts per output revolution (the file's ``ppr``).
    dt : float
        Sample period (s) (the file's ``sample_time_s``).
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
    encoder_ppr: int
    dt: float
    validation_experiment: int
    source: str = ""
    metadata: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        integer("encoder_ppr", self.encoder_ppr, lo=1)
        positive("dt", self.dt, "s")
        integer("validation_experiment", self.validation_experiment)

    @property
    def experiments(self) -> tuple[int, ...]:
        """The experiment numbers, in order."""
        return tuple(int(e) for e in np.unique(self.experiment))

    @property
    def speed_rpm(self) -> np.ndarray:
        """Output speed from eq. 10 (rpm)."""
        return counts_to_rpm(self.counts, self.encoder_ppr, self.dt)

    @property
    def speed_deg_s(self) -> np.ndarray:
        """Output speed (°/s): eq. 10 times 6, the unit in which we read eq. 11."""
        return np.asarray(rpm_to_deg_s(self.speed_rpm))

    def select(self, experiment: int) -> StepData:
        """The rows of one experiment.

        Parameters
        ----------
        experiment : int
            One of :attr:`experiments`.
        """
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

    def identify(self, measurement: str = "encoder", max_delay: float | None = None) -> FitResult:
        """Fit eq. 11 to the estimation experiment (:meth:`estimation`), its speed in °/s against the PWM in %.

        What :func:`cdpr.identify_first_order` gives on its time, PWM and speed; on synthetic data made with
        another encoder or noise (:func:`make_step_data`), how the fit depends on them.

        Parameters
        ----------
        measurement, max_delay
            As in :func:`cdpr.identify_first_order`.

        Returns
        -------
        cdpr.identification.FitResult
        """
        est = self.estimation()
        return identify_first_order(est.time, est.pwm_percent, est.speed_deg_s, measurement, max_delay)

    def save(self, path: str | Path) -> str:
        """Write the data as CSV plus its ``.sha256`` file (what :func:`load_step_data` reads); return the SHA-256.

        Parameters
        ----------
        path : str or Path
            The CSV file to write; the checksum goes to ``<path>.sha256``. The ``metadata`` becomes the
            ``# key: value`` preamble.

        Returns
        -------
        str
            The file's SHA-256, hex.
        """
        path = Path(path)
        preamble = [
            "# SYNTHETIC DATA - PWM step experiments of a simulated DC gear-motor standing in for the paper's",
            "# unpublished Fig. 13 data; not measured on hardware. Made by scripts/generate_step_data.py.",
            *(f"# {k}: {v}" for k, v in self.metadata.items()),
            ",".join(_STEP_DATA_COLUMNS),
        ]
        rows = [f"{e},{t:.2f},{u:g},{c}" for e, t, u, c in
                zip(self.experiment, self.time, self.pwm_percent, self.counts, strict=True)]
        path.write_text("\n".join(preamble + rows) + "\n", encoding="utf-8")
        digest = _sha256(path)
        _sidecar(path).write_text(f"{digest}  {path.name}\n", encoding="utf-8")
        return digest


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
        raise ValueError(f"{path}: no header line after the preamble (expected {','.join(_STEP_DATA_COLUMNS)})")
    header = [h.strip() for h in lines[start].split(",")]
    for name in _STEP_DATA_COLUMNS:
        if name not in header:
            raise ValueError(f"{path}, line {start + 1}: missing column '{name}' in the header {header}")
    index = [header.index(name) for name in _STEP_DATA_COLUMNS]
    rows = []
    for n, row in enumerate(csv.reader(lines[start + 1:]), start=start + 2):
        if not row:
            continue
        if len(row) != len(header):
            raise ValueError(f"{path}, line {n}: {len(row)} fields, the header has {len(header)}")
        values = []
        for name, i in zip(_STEP_DATA_COLUMNS, index, strict=True):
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
    return {"line": table[:, 0].astype(int), **{c: table[:, i + 1] for i, c in enumerate(_STEP_DATA_COLUMNS)}}


def _verify_times(path: Path, cols: dict, dt: float) -> None:
    exp, t, line = cols["experiment"], cols["time_s"], cols["line"]
    same = exp[1:] == exp[:-1]
    steps = np.diff(t)
    bad = np.flatnonzero(same & (steps <= 0))
    if bad.size:
        k = bad[0] + 1
        raise ValueError(f"{path}, line {line[k]}, column 'time_s': {t[k]} s does not increase from {t[k - 1]} s "
                         f"(experiment {int(exp[k])})")
    bad = np.flatnonzero(same & ~np.isclose(steps, dt, rtol=1e-6, atol=1e-9))
    if bad.size:
        k = bad[0] + 1
        raise ValueError(f"{path}, line {line[k]}, column 'time_s': step {steps[k - 1]:.6g} s from the previous row "
                         f"is not the sample time {dt} s (non-uniform time)")
    starts = np.flatnonzero(np.r_[True, ~same])
    if np.unique(exp[starts]).size != starts.size:
        raise ValueError(f"{path}, column 'experiment': an experiment's rows are not contiguous")


def load_step_data(path: str | Path | None = None) -> StepData:
    """Read a step-response CSV, verifying its checksum and contents.

    The file starts with ``# key: value`` lines (``ppr``, ``sample_time_s``,
    ``validation_experiment`` required), then a header naming the columns
    ``experiment,time_s,pwm_percent,encoder_counts`` (units in the names), then one row per sample.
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
    path = Path(path) if path is not None else data_path(_STEP_DATA_FILE)
    if not path.is_file():
        raise ValueError(f"{path}: no such file")
    if path.stat().st_size == 0:
        raise ValueError(f"{path}: the file is empty")
    _verify_checksum(path)
    lines = path.read_text(encoding="utf-8").splitlines()
    meta, start = _parse_meta(path, lines)
    try:
        encoder_ppr, dt = int(meta["ppr"]), float(meta["sample_time_s"])
        validation = int(meta["validation_experiment"])
    except ValueError as err:
        raise ValueError(f"{path}: preamble value is not a number ({err})") from None
    _encoder(encoder_ppr, dt)
    cols = _parse_rows(path, lines, start)
    _verify_times(path, cols, dt)
    exp = cols["experiment"].astype(int)
    if validation not in exp:
        raise ValueError(f"{path}: validation_experiment {validation} is not among the experiments")
    return StepData(exp, cols["time_s"], cols["pwm_percent"], cols["encoder_counts"].astype(np.int64),
                    encoder_ppr, dt, validation, str(path), meta)


def make_step_data(seed: int = _SEED, motor: MotorParams | None = None) -> StepData:
    """Generate the synthetic step experiments (estimation, then validation), sampled at :data:`~cdpr.units.PAPER_DT`.

    Parameters
    ----------
    seed : int
        Seed of every random draw (331, the default, for the shipped file).
    motor : MotorParams, optional
        The "true" motor, its disturbance, jitter and encoder; defaults to ``MotorParams.from_datasheet()``.
    """
    seed = integer("seed", seed, lo=0)
    motor = MotorParams.from_datasheet() if motor is None else motor
    parts = []
    for number, levels in enumerate((_ESTIMATION_LEVELS, _VALIDATION_LEVELS), start=1):
        t, u = _step_schedule(levels, dt=PAPER_DT)
        counts = _synthetic_counts(motor, t, u, seed=seed * 10 + number)
        parts.append((np.full(t.size, number), t, u, counts))
    exp, t, u, counts = (np.concatenate(c) for c in zip(*parts, strict=True))
    meta = {"synthetic": "true", "seed": str(seed), "ppr": str(motor.encoder_ppr), "sample_time_s": str(PAPER_DT),
            "validation_experiment": "2"}
    return StepData(exp.astype(int), t, u, counts, motor.encoder_ppr, PAPER_DT, 2,
                    f"cdpr.identification.make_step_data(seed={seed})", meta)
