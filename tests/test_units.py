"""cdpr.units against independent references: math's conversions, the horsepower's definition, paper.json read raw."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import cdpr
from cdpr import units
from cdpr._data import data_path

FOOT = 0.3048  # m, exact (international foot)
POUND_FORCE = 4.4482216152605  # N, exact (standard gravity times the avoirdupois pound)


def test_factors_against_their_definitions():
    assert units.rpm_to_rad_s(1.0) == pytest.approx(2 * math.pi / 60, rel=1e-15)
    assert units.rpm_to_deg_s(1.0) == 6.0  # 360° per revolution, 60 s per minute
    assert 1.0 / units.w_to_hp(1.0) == pytest.approx(550 * FOOT * POUND_FORCE, rel=1e-12)  # mechanical HP: 550 ft·lbf/s
    assert units.m_to_mm(1.0) == 1000.0


finite = st.floats(-1e6, 1e6, allow_nan=False)


@given(finite)
def test_conversions_match_math_and_invert(x):
    # each forward conversion against its definition, then the inverse undoes it
    assert units.rpm_to_rad_s(x) == pytest.approx(x * 2 * math.pi / 60, rel=1e-14, abs=1e-300)
    assert units.rpm_to_deg_s(x) == pytest.approx(x * 360 / 60, rel=1e-14, abs=1e-300)
    assert units.w_to_hp(x) == pytest.approx(x / (550 * FOOT * POUND_FORCE), rel=1e-12, abs=1e-300)
    assert units.counts_to_rad(x, 4480) == pytest.approx(x * 2 * math.pi / 4480, rel=1e-14, abs=1e-300)
    assert units.rad_s_to_rpm(units.rpm_to_rad_s(x)) == pytest.approx(x, rel=1e-14, abs=1e-9)
    assert units.deg_s_to_rpm(units.rpm_to_deg_s(x)) == pytest.approx(x, rel=1e-14, abs=1e-9)


def test_arrays_in_arrays_out_scalars_in_floats_out():
    out = units.rpm_to_deg_s([1.0, 2.0])
    assert isinstance(out, np.ndarray) and out.tolist() == [6.0, 12.0]
    assert type(units.rpm_to_deg_s(1.0)) is float


def test_one_revolution_of_the_paper_encoder_is_two_pi():
    assert units.counts_to_rad(4480) == pytest.approx(2 * math.pi)
    assert units.counts_to_rad(1) == pytest.approx(math.radians(360 / 4480))  # one count is 0.080°


@pytest.mark.parametrize("bad", [0, -1, math.nan])
def test_counts_reject_a_bad_resolution(bad):
    with pytest.raises(ValueError, match=r"encoder_ppr must be a finite number > 0"):
        units.counts_to_rad(1, bad)


def test_the_paper_constants_are_paper_json_read_once():
    raw = json.loads(data_path("paper.json").read_text(encoding="utf-8"))
    assert units.PAPER_DT == raw["identification"]["sample_time"]["value"] == 0.01
    assert units.PAPER_ENCODER_PPR == raw["identification"]["encoder_ppr"]["value"] == 4480


def test_the_paper_constants_are_the_defaults():
    # eq. 10 by hand: one count in 10 ms at 4480 counts/rev is 60 / (4480 * 0.01) rpm
    assert float(cdpr.units.counts_to_rpm(1)) == pytest.approx(60 / (4480 * 0.01))
    assert cdpr.identification.MotorParams.from_datasheet().encoder_ppr == 4480
    assert cdpr.identification.make_step_data().dt == 0.01
    assert float(cdpr.paper_controllers()["PD"].dt) == 0.01
    assert cdpr.control.pattern_signal().t[1] == pytest.approx(0.01)
