"""A lossy gear's start history (``arrival``): the drive's start edge by hand, and every claim of chapters 4–5 about
the sign of the gear's effect checked under both single-edge histories against the hand quasi-static sag."""

import control as ct
import numpy as np
import pytest

import cdpr
from cdpr.motion import backdriving, sag
from cdpr.motion.simulation import _MOVE_ARRIVALS
from references import quasi_static_end_percent, study_rows

ROBOT = cdpr.table1_robot()
PLANT = cdpr.paper_motor().position_tf
P_SLOW = 0.04  # overdamped P loop on eq. 12 (K P < p² / 4): it approaches its rest monotonically
SPUR = cdpr.control.Transmission(0.4, 0.4)  # λ = 0.16
PAPER_PCT = cdpr.PAPER.value("trajectories.max_deviation_percent")
HISTORIES = ("lifting", "lowering")


@pytest.fixture(scope="module")
def study():
    """The transmission study of chapter 4 under each start history that cdpr.simulate_move names."""
    return {a: study_rows(backdriving.transmission_study(ROBOT, arrival=a)) for a in _MOVE_ARRIVALS}


def _p_run(r, arrival, gear=SPUR, load=-10.0):
    drive = cdpr.DriveParams(u_limit=None, encoder_ppr=None, transmission=gear)
    t = 0.01 * np.arange(r.size)
    return cdpr.simulate_drive(ct.tf([P_SLOW], [1], 0.01), PLANT, t, r, drive, load=np.full(t.size, load),
                               initial_load=load, arrival=arrival)


@pytest.mark.parametrize(("arrival", "factor"), [("lifting", 1.0), ("lowering", 0.16)])
def test_a_drive_at_rest_holds_on_the_edge_it_arrived_at(arrival, factor):
    """Hand closed form: at rest a P loop's input P e sits on the edge of the drum's last motion, d (lifting) or
    λ d (lowering), and the gear holds it there while the reference stands still."""
    res = _p_run(np.zeros(300), arrival)
    assert res.error[0] == pytest.approx(factor * -10.0 / P_SLOW, abs=1e-9)
    assert np.ptp(res.y) == pytest.approx(0.0, abs=1e-9)


def test_the_move_after_either_start_ends_on_its_own_edge():
    """A lift (negative step: the load of -10 % assists positive motion) ends at e = d / P from both starts;
    through the lossless gear the two starts are the same run."""
    r = np.full(6000, -600.0)
    r[0] = 0.0
    for arrival in HISTORIES:
        assert _p_run(r, arrival).error[-1] == pytest.approx(-10.0 / P_SLOW, abs=1e-6)
    lossless = [_p_run(r, a, cdpr.control.Transmission()).y for a in HISTORIES]
    assert np.array_equal(*lossless)
    with pytest.raises(ValueError, match="arrival must be one of"):
        _p_run(r, "sideways")


def test_continuing_and_reversing_name_each_drums_edge():
    """Moving right the left cable pays out (its drum lowers) and the right one winds in (lifts): "continuing" is
    (lowering, lifting), "reversing" the other way round; moving up both drums lift."""
    h, v = cdpr.paper_moves(ROBOT)["horizontal"], cdpr.paper_moves(ROBOT)["vertical"]
    drive = cdpr.DriveParams(transmission=SPUR)

    def run(move, arrival):
        return cdpr.simulate_move(ROBOT, move.start, move.end, duration=0.5, settle=0.2, drive=drive,
                                  arrival=arrival).simulated

    assert np.array_equal(run(h, "continuing"), run(h, ("lowering", "lifting")))
    assert np.array_equal(run(h, "reversing"), run(h, ("lifting", "lowering")))
    assert np.array_equal(run(v, "continuing"), run(v, "lifting"))
    with pytest.raises(ValueError, match="arrival must be one of"):
        run(h, ("lifting",))


@pytest.mark.parametrize("arrival", ["lifting", "lowering", "continuing"])
def test_horizontal_ends_match_the_quasi_static_sag_under_each_history(study, arrival):
    """One drum lifts, one lowers; each stops on its regime's edge from its start edge (hand fsolve model; the
    gears with λ >= 0, the self-locking one's drum pushed down stops short of its balance)."""
    moves = backdriving._reversed_moves(ROBOT)
    for case in study[arrival][:3]:
        lam = case.transmission.backdrive_factor
        hand = quasi_static_end_percent(moves["horizontal"], lam, arrival)
        assert case.errors["horizontal"].end == pytest.approx(hand, abs=2.0)


def test_no_gear_and_no_history_reaches_the_papers_percentage(study):
    """Chapters 4 and 5: no transmission and no start history brings the loaded model to 3 %, and through every
    gear and both single-edge histories the vertical move up and the diagonal move stay far above it."""
    assert all(c.worst > PAPER_PCT for cases in study.values() for c in cases)
    single = [c for a in HISTORIES for c in study[a]]
    assert min(c.errors["vertical"].end for c in single) > 10 * PAPER_PCT
    assert min(c.errors["diagonal"].deviation for c in single) > 5 * PAPER_PCT


@pytest.mark.parametrize("arrival", HISTORIES)
def test_the_horizontal_move_errs_more_through_every_lossy_gear(study, arrival):
    """Chapter 4: from either single-edge history one horizontal drum starts on the wrong edge, so every lossy gear
    makes the horizontal move worse than the lossless one — in the simulation and in the hand model."""
    lossless, *lossy = study[arrival]
    h = backdriving._reversed_moves(ROBOT)["horizontal"]
    for c in lossy:
        assert c.errors["horizontal"].worst > lossless.errors["horizontal"].worst
        assert quasi_static_end_percent(h, c.transmission.backdrive_factor, arrival) > quasi_static_end_percent(h)


def test_the_history_sets_the_sign_of_the_spur_gears_effect_lowering(study):
    """Chapter 4: the vertical move down through the spur gear errs more than through the lossless gear after
    arriving lifting and less after arriving lowering; the hand model gives the same signs, and its value
    lowering (the drum starts and ends on the back-driving edge)."""
    v = backdriving._reversed_moves(ROBOT)["vertical back"]
    lossless = study["lifting"][0].errors["vertical back"].end
    lam = study["lifting"][1].transmission.backdrive_factor
    down = {a: study[a][1].errors["vertical back"].end for a in HISTORIES}
    assert down["lifting"] > lossless > down["lowering"]
    assert quasi_static_end_percent(v, lam, "lifting") > quasi_static_end_percent(v) > \
        quasi_static_end_percent(v, lam, "lowering")
    assert down["lowering"] == pytest.approx(quasi_static_end_percent(v, lam, "lowering"), abs=2.0)


def test_the_history_sets_the_sign_lifting_too(study):
    """Chapter 4: up, arrived lifting, the lossy gears keep the loop's overshoot past the static balance (below the
    lossless gear's end, which is the hand model's); arrived lowering they err more (the hand model agrees)."""
    v = backdriving._reversed_moves(ROBOT)["vertical"]
    lossless = study["lifting"][0].errors["vertical"].end
    assert lossless == pytest.approx(quasi_static_end_percent(v), abs=1.0)
    for lift, low in zip(study["lifting"][1:], study["lowering"][1:], strict=True):
        lam = lift.transmission.backdrive_factor
        assert lift.errors["vertical"].end < lossless < low.errors["vertical"].end
        assert quasi_static_end_percent(v, lam, "lowering") > quasi_static_end_percent(v)


@pytest.mark.parametrize("mass", sag._EFFECTOR_ALONE)
def test_the_effector_alone_still_contradicts_the_paper(mass):
    """Chapters 4–5: with the effector alone (assumed masses) the vertical and diagonal ends stay above 3 %,
    within 0.5 % of the move of the hand quasi-static sag."""
    for name, move in cdpr.paper_moves(ROBOT).items():
        if name == "horizontal":
            continue
        end = cdpr.simulate_move(ROBOT, move.start, move.end, mass=mass).final_error_percent
        assert end == pytest.approx(quasi_static_end_percent(move, mass=mass), abs=0.5)
        assert end > PAPER_PCT
