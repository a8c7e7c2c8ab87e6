"""Two-motor time mismatch."""

import math

import numpy as np
import pytest

import cdpr


def test_crossing_times_of_a_ramp():
    t = np.linspace(0, 10, 101)
    c = cdpr.crossing_times(t, 2 * t, [1.0, 5.0, 30.0])
    assert c[0] == pytest.approx(0.5) and c[1] == pytest.approx(2.5) and c[2] == math.inf
    assert cdpr.crossing_times(t, -t, [-2.0], rising=False)[0] == pytest.approx(2.0)


def test_mismatch_of_shifted_responses_is_the_shift():
    t = np.arange(0, 10, 0.001)
    y1 = np.clip(t - 1, 0, 1)
    y2 = np.clip(t - 1.3, 0, 1)
    assert cdpr.step_time_mismatch(t, y1, y2, 0.0, 0.0, 1.0) == pytest.approx(0.3, abs=1e-6)
    with pytest.raises(ValueError, match="after"):
        cdpr.step_time_mismatch(t, y1, y2, 0.0, 1.0, 1.0)


def test_identical_motors_have_no_mismatch_and_spread_gives_one():
    motors, drives = cdpr.motor_pair(1.0, 1.0, (0.3, 0.3))
    same = cdpr.synchronisation_study(motors=motors, drives=drives)
    assert same.step_gap == 0.0 and same.max_position_gap == 0.0
    spread = cdpr.synchronisation_study()
    assert 0 < spread.step_gap < 2.0
    assert len(spread.pattern_step_gaps) == 2


def test_bad_pair():
    with pytest.raises(ValueError, match="gain_ratio"):
        cdpr.motor_pair(gain_ratio=0)
