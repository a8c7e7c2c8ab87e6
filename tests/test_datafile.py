"""Tests of ``cdpr.identification.datafile``: step experiments from a CSV file, for the identification explorer (chapter
3.3.1): read, pick, check."""

from __future__ import annotations

import json

import numpy as np
import pytest

from cdpr.identification import FitResult
from cdpr.identification.datafile import (
    _ACCEPTED_FORMATS,
    _decode,
    _guess_columns,
    _read_table,
    plant_from_json,
    read_step_file,
)

# 12 samples at 0.01 s, a PWM step from 0 to 50 % at row 3, the encoder counting 0, then 7 per sample.
GOOD = "# a comment\n\ntime,pwm,counts\n" + "\n".join(
    f"{0.01 * i:.2f},{0 if i < 2 else 50},{0 if i < 3 else 7}" for i in range(12)) + "\n"


def _with_row(text: str, row: int, replacement: str) -> str:
    """``text`` with data row ``row`` replaced (1-based; row r is on line r + 3 and has time 0.01 (r - 1) s)."""
    lines = text.splitlines()
    lines[2 + row] = replacement
    return "\n".join(lines)


def test_good_file_reads_and_converts_counts_by_eq_10():
    columns, lines = _read_table(GOOD)
    assert tuple(columns) == ("time", "pwm", "counts") and lines.size == 12
    assert lines[0] == 4  # comment and blank line skipped; header on line 3
    s = read_step_file(GOOD, "time", "pwm", "counts", "encoder counts per sample", encoder_ppr=4480)
    assert s.columns == ("time", "pwm", "counts") and s.picked == ("time", "pwm", "counts", "encoder counts per sample")
    guessed = read_step_file(GOOD.encode("cp1252"), encoder_ppr=4480)  # bytes, and the columns guessed by name
    assert guessed.picked == s.picked
    np.testing.assert_array_equal(guessed.y, s.y)
    assert s.dt == pytest.approx(0.01)
    # 7 counts in 0.01 s with 4480 counts per rev: 7/4480 rev / 0.01 s = 0.15625 rev/s = 9.375 rpm = 56.25 °/s
    np.testing.assert_allclose(s.y[3:], 56.25, rtol=1e-12)
    assert np.all(s.y[:3] == 0) and s.u[2] == 50


def test_speed_columns_in_rpm_and_deg_per_s():
    text = GOOD.replace("counts", "speed_rpm")
    rpm = read_step_file(text, "time", "pwm", "speed_rpm", "speed (rpm)")
    deg = read_step_file(text, "time", "pwm", "speed_rpm", "speed (°/s)")
    assert read_step_file(text).picked[3] == "speed (rpm)"  # the kind guessed from the name
    np.testing.assert_allclose(rpm.y, 6 * deg.y)  # 1 rpm = 360°/60 s = 6 °/s


@pytest.mark.parametrize("text,needle", [
    ("", "no header line"),
    ("# only a comment\n", "no header line"),
    ("time,,counts\n1,2,3", "empty or repeated column name"),
    ("t,t,y\n1,2,3", "empty or repeated column name"),
    (_with_row(GOOD, 5, "0.05,50"), "row 5 (line 8) has 2 fields, the header has 3"),
    (_with_row(GOOD, 4, "0.04,fifty,7"), "column 'pwm', row 4 (line 7): 'fifty' is not a number"),
    (_with_row(GOOD, 7, "0.07,50,NaN"), "column 'counts' is NaN at row 7 (line 10)"),
    (_with_row(GOOD, 7, "0.07,inf,7"), "column 'pwm' is infinite at row 7 (line 10)"),
    ("t,u,y\n" + "\n".join(f"{i},1,1" for i in range(9)), "9 data rows; a step experiment needs at least 10"),
])
def test_broken_files_are_named_precisely(text, needle):
    with pytest.raises(ValueError) as err:
        read_step_file(text)
    assert needle in str(err.value)


@pytest.mark.parametrize("edit,columns,needle", [
    (lambda t: t, ("time", "pwm", "speed"), "missing column 'speed' (encoder counts per sample): the file has the "
                                           "columns ['time', 'pwm', 'counts']"),
    (lambda t: _with_row(t, 6, "0.055,50,7"), ("time", "pwm", "counts"),
     "non-uniform sampling in the time column 'time': from row 5 to row 6 the time steps by 0.015 s"),
    (lambda t: _with_row(t, 2, "0.00,0,0"), ("time", "pwm", "counts"), "the time column 'time' must increase"),
    (lambda t: t.replace(",50,", ",0,"), ("time", "pwm", "counts"),
     "no step: the PWM column 'pwm' is 0 % on every row"),
])
def test_step_series_rejects_what_is_not_a_step_experiment(edit, columns, needle):
    with pytest.raises(ValueError) as err:
        read_step_file(edit(GOOD), *columns, output_kind="encoder counts per sample")
    assert needle in str(err.value)


def test_unknown_output_kind_is_refused():
    with pytest.raises(ValueError, match="output_kind must be one of"):
        read_step_file(GOOD, "time", "pwm", "counts", "volts")


def test_guess_columns_by_name_or_order():
    assert _guess_columns(["experiment", "time_s", "pwm_percent", "encoder_counts"]) == (
        "time_s", "pwm_percent", "encoder_counts", "encoder counts per sample")
    assert _guess_columns(["a", "b", "speed_rpm"]) == ("a", "b", "speed_rpm", "speed (rpm)")
    assert _guess_columns(["x", "y", "z"]) == ("x", "y", "z", "speed (°/s)")
    # an encoder's counts as other programs and languages name them (German Excel: "Impulse")
    for name in ("Impulse", "pulsos", "ticks", "enc"):
        assert _guess_columns(["Zeit (s)", "PWM (%)", name])[2:] == (name, "encoder counts per sample")
    with pytest.raises(ValueError, match="missing column: the file has the columns"):
        _guess_columns(["time", "pwm"])


# --- Files as Excel writes them ------------------------------------------------------------------------------------
# Excel's "CSV UTF-8" starts with a byte-order mark; its plain "CSV" is the Windows code page (cp1252 in Western
# locales); both end lines with CR LF. In a locale whose decimal mark is a comma (Spanish, as in Colombia; German)
# the list separator is a semicolon and numbers are written "0,01".
_TIMES = [0.01 * i for i in range(12)]
_PWM = [0.0 if i < 2 else 50.0 for i in range(12)]
_SPEED = [0.0 if i < 3 else 12.5 + 0.25 * i for i in range(12)]


def _excel(sep: str, decimal: str, encoding: str, header: str) -> bytes:
    def num(v: float) -> str:
        return f"{v:g}".replace(".", decimal)
    rows = [header] + [sep.join(num(v) for v in row) for row in zip(_TIMES, _PWM, _SPEED, strict=True)]
    return ("\r\n".join(rows) + "\r\n").encode(encoding)


@pytest.mark.parametrize("sep,decimal,encoding,header", [
    (",", ".", "utf-8-sig", "time_s,pwm_percent,speed_deg_s"),  # English, CSV UTF-8 (BOM)
    (",", ".", "cp1252", "tiempo (s),PWM (%),velocidad (°/s)"),  # English locale, plain CSV, a ° in cp1252
    (";", ",", "cp1252", "tiempo (s);PWM (%);velocidad (°/s)"),  # Spanish locale, plain CSV
    (";", ",", "utf-8-sig", "tiempo_s;pwm_porcentaje;velocidad_grados_s"),  # Spanish locale, CSV UTF-8
    ("\t", ",", "utf-8", "t\tu\ty"),  # tab-separated with decimal commas ("Text (tab delimited)")
])
def test_files_as_excel_writes_them(sep, decimal, encoding, header):
    data = _excel(sep, decimal, encoding, header)
    columns, lines = _read_table(_decode(data))
    assert tuple(columns) == tuple(h.strip() for h in header.split(sep)) and lines.size == 12
    values = list(columns.values())
    np.testing.assert_allclose(values[0], _TIMES)
    np.testing.assert_allclose(values[1], _PWM)
    np.testing.assert_allclose(values[2], _SPEED)
    assert lines[0] == 2
    np.testing.assert_allclose(read_step_file(data, *columns, output_kind="speed (°/s)").y, _SPEED)


def test_decode_reads_utf8_with_a_bom_and_cp1252():
    assert _decode("\ufeffvelocidad (°/s)".encode()) == "velocidad (°/s)"
    assert _decode("velocidad (°/s)".encode("cp1252")) == "velocidad (°/s)"
    assert _decode(b"\x81\x8d") == "\x81\x8d"  # bytes cp1252 leaves undefined: Latin-1


def test_a_file_without_a_header_is_refused():
    headerless = "\n".join(GOOD.splitlines()[3:])
    with pytest.raises(ValueError) as err:
        read_step_file(headerless)
    assert "the first line looks like numbers" in str(err.value)
    assert "add a header line such as `time_s,pwm_percent,speed_deg_s`" in str(err.value)
    with pytest.raises(ValueError, match="looks like numbers"):
        read_step_file(_excel(";", ",", "cp1252", "0;0;0").decode("cp1252"))


def test_a_wrong_field_count_names_the_separator():
    with pytest.raises(ValueError, match=r"has 2 fields, the header has 3 \(separated by semicolons\)"):
        read_step_file(_with_row(GOOD.replace(",", ";"), 5, "0.05;50"))


def test_the_accepted_formats_name_separators_decimal_commas_and_encodings():
    for word in ("header", "commas", "semicolons", "tabs", "decimal comma", "UTF-8", "Windows-1252"):
        assert word in _ACCEPTED_FORMATS


def test_model_json_round_trip_is_eq_12_by_hand():
    """Eq. 11 as printed, 17.18/(s + 1.933), written and read back: eq. 12 is 17.18 / (s² + 1.933 s), PWM % → °."""
    model = FitResult(gain=17.18, pole=1.933, fit_percent=88.61, standard_errors={"gain": 0.1, "pole": 0.01}, dt=0.01)
    text = model.to_json("first order", "paper")
    doc = json.loads(text)
    assert doc["velocity_tf"]["num"] == [17.18] and doc["velocity_tf"]["den"] == [1.0, 1.933]
    assert doc["parameters"]["pole"] == {"value": 1.933, "standard_error": 0.01, "unit": "1/s"}
    assert doc["sample_time_s"] == 0.01 and doc["data"] == "paper" and doc["measurement"] == "encoder"
    plant, description = plant_from_json(text)
    np.testing.assert_allclose(plant.num[0][0], [17.18])
    np.testing.assert_allclose(plant.den[0][0], [1.0, 1.933, 0.0])
    assert description == "first order (encoder), fit 88.61 %, times an integrator"
    for bad in ('{"kind": "something else"}', "not json", json.dumps({**doc, "velocity_tf": {"num": [1], "den": [0]}})):
        with pytest.raises(ValueError, match="not a model saved by the identification explorer"):
            plant_from_json(bad)
