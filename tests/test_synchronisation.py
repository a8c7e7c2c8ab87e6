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


def test_spread_sweep_grows_from_zero_and_spread_for_gap_hits_target():
    sw = cdpr.spread_sweep([0.0, 0.5, 1.0, 2.0])
    gaps = sw.gaps[0]
    assert gaps[0] == 0.0 and np.all(np.diff(gaps) > 0)
    assert gaps[2] == pytest.approx(cdpr.synchronisation_study().step_gap)
    s = cdpr.spread_for_gap(0.2)
    assert 0 < s < 2
    assert cdpr.step_gap(None, *cdpr.scaled_pair(s))[-1] == pytest.approx(0.2, abs=0.005)
    with pytest.raises(ValueError, match="target"):
        cdpr.spread_for_gap(50.0, max_scale=1.0)


def test_scaled_pair_is_the_default_at_one():
    (a1, a2), (d1, d2) = cdpr.scaled_pair(1.0)
    (b1, b2), (e1, e2) = cdpr.motor_pair()
    assert a2.gain == pytest.approx(b2.gain) and a2.pole == pytest.approx(b2.pole)
    assert (d1.dead_band, d2.dead_band) == pytest.approx((e1.dead_band, e2.dead_band))
    with pytest.raises(ValueError, match="scale"):
        cdpr.scaled_pair(-0.1)
    with pytest.raises(ValueError, match="dead_bands"):
        cdpr.motor_pair(dead_bands=(0.3, -1.0))


def test_paper_comparisons_is_the_step_gap_of_chapter_3_3_4():
    (c,) = cdpr.synchronisation.paper_comparisons()
    assert c.chapter == "3.3.4" and c.ours == pytest.approx(cdpr.step_gap()[-1])
    assert c.paper == cdpr.PAPER.value("synchronisation.max_step_gap")
    summary = cdpr.design.summary_comparisons(["controllers", "synchronisation"])
    assert sum("mismatch of two motors" in s.quantity for s in summary) == 1
