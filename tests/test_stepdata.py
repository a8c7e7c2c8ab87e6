"""Tests of ``cdpr.identification.stepdata``: step-response data of §3.3.1: the file format, its checksum, and eq.
10."""

from __future__ import annotations

import hashlib

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import cdpr
from cdpr._data import DATA_DIR
from cdpr.identification.synthetic import _SEED


def test_counts_to_rpm_is_eq_10():
    # 4480 counts in 0.01 s is one revolution per 0.01 s = 6000 rpm
    assert cdpr.units.counts_to_rpm(4480) == pytest.approx(6000.0)
    assert cdpr.units.counts_to_rpm(1) == pytest.approx(60 / 4480 / 0.01)


@given(st.floats(-1e4, 1e4), st.integers(1, 100000), st.floats(1e-4, 1.0))
def test_counts_to_rpm_over_any_encoder_and_period(rpm, ppr, dt):
    counts = rpm / 60 * ppr * dt  # revolutions per second, times counts per revolution, times seconds per sample
    assert cdpr.units.counts_to_rpm(counts, ppr, dt) == pytest.approx(rpm, rel=1e-12, abs=1e-9)


@pytest.mark.parametrize("kw", [{"encoder_ppr": 0}, {"encoder_ppr": -3}, {"dt": 0.0}, {"dt": np.nan}])
def test_eq_10_rejects_bad_encoder(kw):
    with pytest.raises(ValueError, match=f"^{next(iter(kw))} must be"):
        cdpr.units.counts_to_rpm(10, **kw)


def test_shipped_file_is_reproduced_by_its_seed(tmp_path, shipped):
    digest = cdpr.identification.make_step_data(_SEED).save(tmp_path / "s.csv")
    assert digest == (DATA_DIR / "step_response.csv.sha256").read_text().split()[0]


GOOD = """# synthetic: true
# ppr: 4480
# sample_time_s: 0.01
# validation_experiment: 2
experiment,time_s,pwm_percent,encoder_counts
1,0.00,0,0
1,0.01,50,3
1,0.02,50,7
2,0.00,0,0
2,0.01,20,2
"""


def _write(tmp_path, text, checksum=True):
    path = tmp_path / "steps.csv"
    path.write_text(text, encoding="utf-8")
    if checksum:
        digest = hashlib.sha256(path.read_bytes()).hexdigest()
        (tmp_path / "steps.csv.sha256").write_text(f"{digest}  steps.csv\n")
    return path


def test_good_small_file_loads(tmp_path):
    data = cdpr.load_step_data(_write(tmp_path, GOOD))
    assert data.experiments == (1, 2)
    assert data.validation().counts.tolist() == [0, 2]
    assert data.estimation().speed_rpm[1] == pytest.approx(cdpr.units.counts_to_rpm(3))


def test_shipped_file_loads(shipped):
    assert shipped.experiments == (1, 2) and shipped.validation_experiment == 2
    assert shipped.encoder_ppr == 4480 and shipped.dt == 0.01
    assert shipped.metadata["synthetic"] == "true"
    assert (DATA_DIR / "step_response.csv").stat().st_size < 300_000


@pytest.mark.parametrize("text,match", [
    (GOOD.replace("pwm_percent", "pwm"), r"line 5: missing column 'pwm_percent'"),
    (GOOD.replace("1,0.02,50,7", "1,0.01,50,7"), r"line 8, column 'time_s': 0.01 s does not increase"),
    (GOOD.replace("1,0.02,50,7", "1,0.03,50,7"), r"line 8, column 'time_s': .*non-uniform"),
    (GOOD.replace("1,0.01,50,3", "1,0.01,nan,3"), r"line 7, column 'pwm_percent': 'nan' is not finite"),
    (GOOD.replace("1,0.01,50,3", "1,0.01,abc,3"), r"line 7, column 'pwm_percent': 'abc' is not a number"),
    (GOOD.replace("1,0.01,50,3", "1,0.01,50,3.5"), r"line 7, column 'encoder_counts': '3.5' is not an integer"),
    (GOOD.replace("1,0.01,50,3", "1,0.01,50"), r"line 7: 3 fields"),
    (GOOD.replace("# ppr: 4480\n", ""), r"preamble lacks the line '# ppr"),
    (GOOD.split("experiment,")[0] + "experiment,time_s,pwm_percent,encoder_counts\n", "no data rows"),
])
def test_bad_file_is_rejected_naming_file_line_and_column(tmp_path, text, match):
    path = _write(tmp_path, text)
    with pytest.raises(ValueError, match=match) as err:
        cdpr.load_step_data(path)
    assert "steps.csv" in str(err.value)


def test_wrong_checksum_is_rejected(tmp_path):
    path = _write(tmp_path, GOOD)
    path.write_text(GOOD.replace("1,0.02,50,7", "1,0.02,50,8"))
    with pytest.raises(ValueError, match=r"steps.csv: SHA-256 .* does not match"):
        cdpr.load_step_data(path)


def test_missing_checksum_is_rejected(tmp_path):
    with pytest.raises(ValueError, match=r"steps.csv: no checksum file steps.csv.sha256"):
        cdpr.load_step_data(_write(tmp_path, GOOD, checksum=False))


def test_empty_file_is_rejected(tmp_path):
    with pytest.raises(ValueError, match=r"steps.csv: the file is empty"):
        cdpr.load_step_data(_write(tmp_path, ""))


def test_missing_file_is_rejected(tmp_path):
    with pytest.raises(ValueError, match="no such file"):
        cdpr.load_step_data(tmp_path / "nope.csv")
