"""Two-motor time mismatch."""

import dataclasses
import math

import numpy as np
import pytest

import cdpr
from cdpr.control.synchronisation import _crossing_times, _motor_pair, _scaled_spread, _time_gap
from references import python_control_gap


def test_crossing_times_of_a_ramp():
    t = np.linspace(0, 10, 101)
    c = _crossing_times(t, 2 * t, [1.0, 5.0, 30.0])
    assert c[0] == pytest.approx(0.5) and c[1] == pytest.approx(2.5) and c[2] == math.inf
    assert _crossing_times(t, -t, [-2.0], rising=False)[0] == pytest.approx(2.0)


def test_mismatch_of_shifted_responses_is_the_shift():
    t = np.arange(0, 10, 0.001)
    y1 = np.clip(t - 1, 0, 1)
    y2 = np.clip(t - 1.3, 0, 1)
    assert _time_gap(t, y1, y2, 0.0, 0.0, 1.0) == pytest.approx(0.3, abs=1e-6)
    with pytest.raises(ValueError, match="after"):
        _time_gap(t, y1, y2, 0.0, 1.0, 1.0)


def test_identical_motors_have_no_mismatch_and_spread_gives_one():
    same = cdpr.synchronisation_study(gain_ratio=1.0, pole_ratio=1.0, dead_bands=(0.3, 0.3))
    assert same.step_gap == 0.0 and same.max_position_gap == 0.0
    spread = cdpr.synchronisation_study()
    assert len(spread.pattern_step_gaps) == 2
    # saturation (same for both), quantisation and the 0.3/0.6 % dead bands act at the start and in the last
    # percent of the step; the largest gap (at 90 %) is the linear loops' gap plus a creep of a few samples
    linear = python_control_gap(*spread.motors)
    assert linear <= spread.step_gap <= linear + 0.03
    # the gap is the largest difference of the crossing times of the record's fractions 0.1 ... 0.9
    np.testing.assert_allclose(spread.fractions, np.arange(1, 10) / 10)
    assert spread.step_crossings.shape == (2, 9)
    assert np.max(np.abs(np.diff(spread.step_crossings, axis=0))) == pytest.approx(spread.step_gap, abs=1e-12)
    alone = cdpr.synchronisation_study(pattern=False)
    assert alone.step_gap == spread.step_gap and alone.pattern is None and alone.max_position_gap is None


def test_linear_step_gap_matches_python_control():
    sync = cdpr.synchronisation_study(dead_bands=(0.0, 0.0), drive=cdpr.DriveParams.linear(), pattern=False)
    assert sync.drives == (cdpr.DriveParams.linear(), cdpr.DriveParams.linear())
    gap = sync.step_gap
    assert gap == pytest.approx(python_control_gap(*sync.motors), abs=1e-9)
    assert 0.15 < gap < 0.3  # python-control's own number is 0.214 s


def test_bad_pair():
    with pytest.raises(ValueError, match="gain_ratio"):
        cdpr.synchronisation_study(gain_ratio=0)


def test_spread_study_grows_from_zero_and_its_target_scale_hits_the_target():
    sw = cdpr.control.spread_study([0.0, 0.5, 1.0, 2.0], target=0.2)
    gaps = sw.gaps[0]
    assert gaps[0] == 0.0 and np.all(np.diff(gaps) > 0)
    # the sweep's own spread of 1 is synchronisation_study's default, whose linear part python-control gives
    linear = python_control_gap(*_motor_pair()[0])
    assert sw.motors == _motor_pair()[0]
    assert sw.target == 0.2 and sw.pattern is None and sw.step_gap == pytest.approx(gaps[2])
    assert linear <= gaps[2] <= linear + 0.03
    s = sw.target_scale
    assert gaps[1] < 0.2 < gaps[2] and 0.5 < s < 1.0  # the gap grows with the scale, so the root is between
    gap = cdpr.synchronisation_study(None, *_scaled_spread(s), pattern=False).step_gap
    assert gap == pytest.approx(0.2, abs=0.005)
    with pytest.raises(ValueError, match="target"):
        cdpr.control.spread_study([0.0], target=50.0, max_scale=1.0)


def test_scaled_spread_is_the_default_at_one():
    (_, a2), (d1, d2) = _motor_pair(*_scaled_spread(1.0))
    (_, b2), (e1, e2) = _motor_pair()
    assert a2.gain == pytest.approx(b2.gain) and a2.pole == pytest.approx(b2.pole)
    assert (d1.dead_band, d2.dead_band) == pytest.approx((e1.dead_band, e2.dead_band))
    with pytest.raises(ValueError, match="scale"):
        _scaled_spread(-0.1)
    with pytest.raises(ValueError, match="dead_bands"):
        cdpr.synchronisation_study(dead_bands=(0.3, -1.0))


def test_pair_spread_by_hand():
    # gain 0.8 of the first's is 20 % below; pole 1.25 of it is 25 % above; dead bands 0.2 and 0.5: ratio 2.5
    pair = cdpr.synchronisation_study(gain_ratio=0.8, pole_ratio=1.25, dead_bands=(0.2, 0.5), pattern=False)
    assert pair.gain_spread_percent == pytest.approx(20.0)
    assert pair.pole_spread_percent == pytest.approx(25.0)
    assert pair.dead_band_ratio == pytest.approx(2.5)


def test_the_study_records_its_two_motors_and_two_drives():
    pair = cdpr.synchronisation_study(None, 0.5, 2.0, (0.1, 0.2), pattern=False)
    paper = cdpr.PAPER.value("identification.velocity_tf_gain"), cdpr.PAPER.value("identification.velocity_tf_pole")
    assert (pair.motors[0].gain, pair.motors[0].pole) == paper
    assert (pair.motors[1].gain, pair.motors[1].pole) == pytest.approx((0.5 * paper[0], 2.0 * paper[1]))
    assert [d.dead_band for d in pair.drives] == [0.1, 0.2]
    with pytest.raises(dataclasses.FrozenInstanceError):
        pair.motors = ()
    assert pair.drives[0] == dataclasses.replace(cdpr.DriveParams(), dead_band=0.1)
