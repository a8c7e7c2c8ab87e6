"""The identification explorer's files (chapter 3.3.1): step experiments from a CSV file in, the model as JSON out.

:func:`read_step_file` takes a file's bytes (UTF-8 or Windows-1252) or text, reads the numeric table (the
separator and a decimal comma sniffed; naming the row and line of a bad value), picks the time (s), PWM (%) and
output columns (those named, else guessed by name) and checks they form a step experiment (uniform sampling, a
step in the PWM), turning encoder counts per sample into °/s by eq. 10 (:func:`cdpr.units.counts_to_rpm`,
:func:`cdpr.units.rpm_to_deg_s`), the unit in which the book reads eq. 11; without a file it gives the shipped
synthetic data in the same form. It raises ValueError with a message naming the problem. An identified model's
``to_json`` writes the JSON document the explorer offers for download, and :func:`plant_from_json` reads one back
as eq. 12's position plant, the tuner's.
"""

from __future__ import annotations

import csv
import json
import math
import re
from collections.abc import Iterable
from dataclasses import dataclass

import control as ct
import numpy as np
from numpy.typing import NDArray

from .._validate import one_of, positive
from ..units import PAPER_ENCODER_PPR, counts_to_rpm, rpm_to_deg_s
from .fitting import _MODEL_KIND
from .stepdata import load_step_data

__all__ = ["StepSeries", "read_step_file", "plant_from_json"]

#: What the output column holds → its unit as shown.
_OUTPUT_KINDS = {"encoder counts per sample": "counts", "speed (°/s)": "°/s", "speed (rpm)": "rpm"}
_MIN_ROWS = 10


#: A file's numeric columns (header name → column, in the file's order) and each row's line number (1-based).
_Table = tuple[dict[str, NDArray[np.float64]], NDArray[np.int64]]


#: What :func:`read_step_file` takes, in words (the upload's help shows it).
_ACCEPTED_FORMATS = ("a header line naming the columns (e.g. time_s,pwm_percent,speed_deg_s), then one row per "
                    "sample; separated by commas, semicolons or tabs; a decimal point or a decimal comma (as Excel "
                    "writes in a Spanish or German locale); UTF-8 (with or without a BOM) or Windows-1252 text; "
                    "lines starting with # are comments")
_EXAMPLE_HEADER = "time_s,pwm_percent,speed_deg_s"
_SEPARATORS = ",;\t"
_SEPARATOR_NAMES = {",": "commas", ";": "semicolons", "\t": "tabs"}
_DECIMAL_COMMA = re.compile(r"^\s*[-+]?\d*,\d+(?:[eE][-+]?\d+)?\s*$")


def _decode(data: bytes) -> str:
    """A file's bytes as text: UTF-8 (a byte-order mark dropped), else Windows-1252 (Excel's "CSV" in Western
    locales), else Latin-1.

    Parameters
    ----------
    data : bytes
        The file's content.
    """
    for encoding in ("utf-8-sig", "cp1252"):
        try:
            return data.decode(encoding)
        except UnicodeDecodeError:
            continue
    return data.decode("latin-1")  # every byte is a character: never fails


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


def _is_number(text: str) -> bool:
    try:
        float(text.replace(",", "."))
    except ValueError:
        return False
    return True


def _dialect(lines: list[str]) -> tuple[str, bool]:
    """The separator of the header and first data ``lines`` (``csv.Sniffer``) and whether numbers use a decimal
    comma."""
    sample = "\n".join(lines[:20])
    try:
        sep = csv.Sniffer().sniff(sample, delimiters=_SEPARATORS).delimiter
    except csv.Error:  # one column, or no separator used consistently: the most frequent one in the header
        sep = max(_SEPARATORS, key=lines[0].count)
    decimal_comma = sep != "," and any(_DECIMAL_COMMA.match(f) for line in lines[1:20] for f in line.split(sep))
    return sep, decimal_comma


def _read_table(text: str) -> _Table:
    """Read a table: optional ``#`` comment lines, a header line, then numeric rows (``_ACCEPTED_FORMATS``).

    The separator (comma, semicolon or tab) is found by ``csv.Sniffer``; with a semicolon or tab separator a
    decimal comma ("0,25") is read as a decimal point. A leading byte-order mark is dropped.

    Parameters
    ----------
    text : str
        The file's contents (:func:`_decode` turns a file's bytes into it).

    Returns
    -------
    columns : dict of str → ndarray
        Header name → column, in the file's order.
    lines : ndarray of int
        The file's line number (1-based) of each row.

    Raises
    ------
    ValueError
        Naming the problem and where: no header (or a first line of numbers: a header line is needed), an
        empty or repeated column name, a row with the wrong number of fields, a value that is not a number,
        NaN or infinite (row number counted from the first data row, and the file's line), fewer than 10 rows.
    """
    numbered = [(i, line) for i, line in enumerate(text.removeprefix("\ufeff").splitlines(), start=1)
                if line.strip() and not line.lstrip().startswith("#")]
    if not numbered:
        raise ValueError(f"the file holds no header line and no data (expected a header such as "
                         f"'{_EXAMPLE_HEADER}' and one row per sample)")
    sep, decimal_comma = _dialect([t for _, t in numbered])
    header_line, header = numbered[0][0], [h.strip() for h in next(csv.reader([numbered[0][1]], delimiter=sep))]
    if all(_is_number(h) for h in header):
        raise ValueError(f"the first line looks like numbers ({numbered[0][1].strip()[:40]}): add a header line "
                         f"such as `{_EXAMPLE_HEADER}`")
    if any(not h for h in header) or len(set(header)) != len(header):
        raise ValueError(f"line {header_line}: the header {header} has an empty or repeated column name")
    rows, lines = [], []
    reader = csv.reader((t for _, t in numbered[1:]), delimiter=sep)
    for row, (line, fields) in enumerate(zip((n for n, _ in numbered[1:]), reader, strict=True), start=1):
        if len(fields) != len(header):
            raise ValueError(f"row {row} (line {line}) has {len(fields)} fields, the header has {len(header)} "
                             f"(separated by {_SEPARATOR_NAMES[sep]}); every row needs one value per column")
        if decimal_comma:
            fields = [f.replace(",", ".") for f in fields]
        rows.append([_number(v, name, row, line) for v, name in zip(fields, header, strict=True)])
        lines.append(line)
    if len(rows) < _MIN_ROWS:
        raise ValueError(f"the file has {len(rows)} data rows; a step experiment needs at least {_MIN_ROWS}")
    data = np.array(rows, dtype=float)
    return {name: data[:, i] for i, name in enumerate(header)}, np.array(lines)


@dataclass(frozen=True)
class StepSeries:
    """One step experiment ready to fit: time (s), PWM (%) and speed (°/s).

    Attributes
    ----------
    t, u, y : ndarray
        Uniform sample times (s), PWM held from each sample to the next (%), speed (°/s).
    dt : float
        Sample period (s).
    source : str
        Where the data come from.
    columns : tuple of str
        The file's column names, in its order (empty for the shipped data).
    picked : tuple of str
        The time, PWM and output columns and the output's kind ("encoder counts per sample", "speed (°/s)" or
        "speed (rpm)") the series was read from (empty for the shipped data).
    """

    t: np.ndarray
    u: np.ndarray
    y: np.ndarray
    dt: float
    source: str
    columns: tuple[str, ...] = ()
    picked: tuple[str, ...] = ()


def _column(columns: dict[str, NDArray[np.float64]], name: str, role: str) -> NDArray[np.float64]:
    if name not in columns:
        raise ValueError(f"missing column '{name}' ({role}): the file has the columns {list(columns)}")
    return columns[name]


def _step_series(columns: dict[str, NDArray[np.float64]], time: str, pwm: str, output: str,
                 output_kind: str = "encoder counts per sample", encoder_ppr: float = PAPER_ENCODER_PPR,
                 source: str = "uploaded file") -> StepSeries:
    """Pick the time, PWM and output columns of a table and check they form a step experiment.

    Parameters
    ----------
    columns : dict of str → ndarray
        The file's columns (:func:`_read_table`).
    time, pwm, output : str
        Column names: time (s), PWM (%), and the output, read as ``output_kind``.
    output_kind : str
        One of ``_OUTPUT_KINDS``: encoder counts per sample (turned into
        °/s by eq. 10 at the file's sample time and ``encoder_ppr``), a speed in
        °/s or in rpm.
    encoder_ppr : float
        Encoder counts per output revolution, > 0 (the paper's 4480, :data:`cdpr.units.PAPER_ENCODER_PPR`).
    source : str
        A name for the data.

    Raises
    ------
    ValueError
        For a missing column, time that does not increase uniformly
        (non-uniform sampling, naming the row), a PWM with no step, or an
        unknown ``output_kind``.
    """
    one_of("output_kind", output_kind, tuple(_OUTPUT_KINDS))
    positive("encoder_ppr", encoder_ppr, "counts per revolution")
    t, u = _column(columns, time, "time, s"), _column(columns, pwm, "PWM, %")
    y: float | NDArray[np.float64] = _column(columns, output, output_kind)
    dt = np.diff(t)
    if not dt[0] > 0:
        raise ValueError(f"the time column '{time}' must increase, but row 2 ({t[1]:g} s) is not after row 1 "
                         f"({t[0]:g} s); choose the column that holds the sample times (s)")
    bad = np.flatnonzero(~np.isclose(dt, dt[0], rtol=1e-6, atol=1e-12))
    if bad.size:
        k = int(bad[0])
        raise ValueError(f"non-uniform sampling in the time column '{time}': from row {k + 1} to row {k + 2} the "
                         f"time steps by {dt[k]:.6g} s, the first step is {dt[0]:.6g} s")
    if np.all(u == u[0]):
        raise ValueError(f"no step: the PWM column '{pwm}' is {u[0]:g} % on every row")
    if output_kind == "encoder counts per sample":
        y = rpm_to_deg_s(counts_to_rpm(y, encoder_ppr, float(dt[0])))
    elif output_kind == "speed (rpm)":
        y = rpm_to_deg_s(y)
    return StepSeries(t, u, np.asarray(y, dtype=float), float(dt[0]), source, tuple(columns),
                      (time, pwm, output, output_kind))


#: Words that name an encoder's counts in a column's name: "counts", "ticks", "pulses", "encoder", and the German
#: "Impulse" or the Spanish "pulsos" (which "puls" matches).
_COUNT_WORDS = ("count", "tick", "puls", "enc")


def _guess_columns(names: Iterable[str]) -> tuple[str, str, str, str]:
    """Likely (time, PWM, output, output kind) columns, by name, else the first unused columns in order.

    Parameters
    ----------
    names : iterable of str
        The file's column names.

    Returns
    -------
    tuple of str
        The time, PWM and output columns, and the output's kind (one of ``_OUTPUT_KINDS``).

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
    for keys in (("time", "t_s"), ("pwm", "duty", "input"), (*_COUNT_WORDS, "speed", "rpm", "deg", "omega")):
        free = [n for n in names if n not in chosen]
        chosen.append(next((n for n in free if any(k in n.lower() for k in keys)), free[0]))
    low = chosen[2].lower()
    counts = any(k in low for k in _COUNT_WORDS)
    kind = "encoder counts per sample" if counts else "speed (rpm)" if "rpm" in low else "speed (°/s)"
    return chosen[0], chosen[1], chosen[2], kind


def read_step_file(data: bytes | str | None = None, time: str | None = None, pwm: str | None = None,
                   output: str | None = None, output_kind: str | None = None, encoder_ppr: float = PAPER_ENCODER_PPR,
                   source: str = "uploaded file") -> StepSeries:
    """One step experiment from a CSV file: time (s), PWM (%) and speed (°/s).

    The file holds optional ``#`` comment lines, a header line naming the columns (e.g.
    ``time_s,pwm_percent,speed_deg_s``), then one row per sample. The bytes are read as UTF-8 (a byte-order mark
    dropped), else Windows-1252 (Excel's "CSV" in Western locales), else Latin-1. The separator (comma, semicolon
    or tab) is found by ``csv.Sniffer``; with a semicolon or tab separator a decimal comma ("0,25") is read as a
    decimal point. A column not named is guessed: by its name (time: "time", "t_s"; PWM: "pwm", "duty",
    "input"; output: "count", "tick", "puls", "enc", "speed", "rpm", "deg", "omega"), else the first unused
    column in order; the output's kind from its name (counts, ticks, pulses (Impulse), encoder: encoder counts;
    "rpm"; else °/s).

    Parameters
    ----------
    data : bytes or str, optional
        The file's content; None: the shipped synthetic estimation experiment (:func:`cdpr.load_step_data`,
        speed in °/s), the other arguments unused.
    time, pwm, output : str, optional
        Column names: time (s), PWM (%), and the output, read as ``output_kind``; guessed when None.
    output_kind : str, optional
        "encoder counts per sample" (turned into °/s by eq. 10 at the file's sample time and ``encoder_ppr``),
        "speed (°/s)" or "speed (rpm)"; guessed from the output's name when None.
    encoder_ppr : float
        Encoder counts per output revolution, > 0 (the paper's 4480, :data:`cdpr.units.PAPER_ENCODER_PPR`).
    source : str
        A name for the data (e.g. the file's name).

    Returns
    -------
    StepSeries
        With the file's ``columns`` and the ``picked`` ones.

    Raises
    ------
    ValueError
        Naming the problem and where: no header (or a first line of numbers: a header line is needed), an empty
        or repeated column name, a row with the wrong number of fields, a value that is not a number, NaN or
        infinite (row number counted from the first data row, and the file's line), fewer than 10 rows, fewer
        than three columns, a missing column, time that does not increase uniformly (naming the row), a PWM with
        no step, or an unknown ``output_kind``.
    """
    if data is None:
        est = load_step_data().estimation()
        return StepSeries(est.time, est.pwm_percent, est.speed_deg_s, est.dt,
                          "shipped synthetic data (data/step_response.csv, estimation experiment; not measured)")
    columns, _ = _read_table(_decode(data) if isinstance(data, bytes) else data)
    guessed = _guess_columns(columns) if None in (time, pwm, output, output_kind) else ("",) * 4
    t_col, pwm_col, out_col, kind = (g if c is None else c
                                     for c, g in zip((time, pwm, output, output_kind), guessed, strict=True))
    return _step_series(columns, t_col, pwm_col, out_col, kind, encoder_ppr, source)


def plant_from_json(text: str) -> tuple[ct.TransferFunction, str]:
    """The position plant of a model's ``to_json`` document: its velocity model times an integrator (eq. 12's form).

    Parameters
    ----------
    text : str
        The document.

    Returns
    -------
    plant : control.TransferFunction
        PWM % → degrees (a dead time, if the model has one, is left out).
    description : str
        The model, its measurement and fit in one line.

    Raises
    ------
    ValueError
        If ``text`` is not such a document.
    """
    try:
        doc = json.loads(text)
        num, den = doc["velocity_tf"]["num"], doc["velocity_tf"]["den"]
        coeffs = np.array([*num, *den], dtype=float)
    except (json.JSONDecodeError, KeyError, TypeError):
        raise ValueError("not a model saved by the identification explorer (its transfer function is missing "
                         "or unreadable); download the model there and load that file") from None
    if not (doc.get("kind") == _MODEL_KIND and np.all(np.isfinite(coeffs)) and den and den[0]):
        raise ValueError("not a model saved by the identification explorer (its kind or its transfer function's "
                         "coefficients are wrong); download the model there and load that file")
    plant = ct.tf(num, [*den, 0.0], inputs="PWM %", outputs="angle (°)", name="eq 12")  # velocity × 1/s
    delay = doc.get("parameters", {}).get("delay", {}).get("value", 0.0)
    note = f", dead time {delay:.3g} s left out" if delay else ""
    name, measurement = doc.get("model", "model"), doc.get("measurement", "?")
    return plant, f"{name} ({measurement}), fit {doc.get('fit_percent', 0):.4g} %{note}, times an integrator"
