"""Tests of ``cdpr.identification.synthetic``: A "true" DC gear-motor that stands in for the paper's hardware
(§3.3.1)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import cdpr
from cdpr.identification.synthetic import MotorParams, _encoder_counts, _step_schedule


def test_datasheet_motor_matches_table_3():
    m = MotorParams.from_datasheet()
    # steady state at 12 V: free speed 150 rpm where the current is the free current 0.3 A
    w = 150 * 2 * math.pi / 60
    i = (m.torque_constant * 0 + m.coulomb_torque + m.viscous_friction * w) / m.torque_constant
    assert i == pytest.approx(0.3)
    assert m.supply_voltage - m.resistance * i - m.back_emf_constant * w == pytest.approx(0.0, abs=1e-12)
    assert 0 < m.dead_band_percent < 5
    assert 1 / m.mechanical_pole == pytest.approx(0.53)


def test_first_order_motor_has_the_asked_pole_and_gain():
    m = MotorParams.first_order(20.0, 4.0)
    assert m.mechanical_pole == pytest.approx(4.0)
    assert math.degrees(m.speed_per_percent) * 4.0 == pytest.approx(20.0)


@pytest.mark.parametrize("kw", [{"mechanical_time_constant": 0.0}, {"coulomb_share": 1.5},
                                {"inductance": -1.0}])
def test_motor_rejects_bad_parameters(kw):
    with pytest.raises(ValueError, match=next(iter(kw))):
        MotorParams.from_datasheet(**kw)


def test_noise_model_rejects_bad_ppr():
    with pytest.raises(ValueError, match="encoder_ppr"):
        dataclasses.replace(MotorParams.from_datasheet(), encoder_ppr=0)


@settings(max_examples=30, deadline=None)
@given(st.lists(st.floats(-50, 50), min_size=2, max_size=50), st.integers(1, 10000), st.floats(0, 0.999))
def test_encoder_counts_sum_to_the_total_angle(steps, ppr, phase):
    angle = np.concatenate([[0.0], np.cumsum(steps)])
    counts = _encoder_counts(angle, ppr, phase)
    assert counts.sum() == math.floor(angle[-1] * ppr / (2 * math.pi) + phase) - math.floor(phase)


def test_stiction_holds_the_motor_inside_the_dead_band():
    m = MotorParams.from_datasheet()
    t, u = _step_schedule((0.0, 0.5 * m.dead_band_percent), hold_time=1.0)
    quiet = dataclasses.replace(m, disturbance_percent=0.0)
    angle, _ = cdpr.identification.synthetic._simulate_motor(quiet, t, u)
    assert np.all(angle == 0.0)
