"""The book's live explorer blocks (cdpr.explorers.static), without a browser.

The states' numbers are checked against the package called directly; the block must be self-contained (no URL
but data: ones) and its arguments checked. The browser side is in test_book_sliders.py.
"""

from __future__ import annotations

import re

import numpy as np
import pytest

import cdpr
from cdpr.explorers import SizingApp, TuningApp, book_view
from cdpr.explorers.static import _BOOK_VIEWS, _Knob, _static_view


def _set_p(explorer, p):
    explorer.gains["P"].value = p


def _set_dt(explorer, dt):
    explorer.dt.value = dt


@pytest.fixture(scope="module")
def view():
    """A small view of the tuning explorer: P (two values, one unstable) × the sample time (two values)."""
    knobs = (_Knob("gain_P", "P", (0.2, 40.0), _set_p), _Knob("dt", "Sample time (s)", (0.01, 0.02), _set_dt))
    return _static_view(TuningApp, knobs, (0.2, 0.01), "Table 4's PID otherwise.", dpi=40)


def test_each_state_shows_the_package_numbers(view):
    paper = cdpr.paper_gains()["PID"]
    for p in (0.2, 40.0):
        for dt in (0.01, 0.02):
            controller = cdpr.control.pid_tf(cdpr.PIDGains(P=p, I=paper.I, D=paper.D, N=paper.N), dt, "backward_euler")
            loop = cdpr.control.closed_loop(controller, cdpr.paper_motor().position_tf)
            poles = np.roots(np.asarray(loop.den[0][0], float))
            i = view.state(p, dt)
            assert view.numbers[i]["pole_radius"] == pytest.approx(float(np.max(np.abs(poles))), rel=1e-9)
            if np.max(np.abs(poles)) < 1:
                metrics = cdpr.control.loop_metrics(controller, cdpr.paper_motor().position_tf, horizon=6.0)
                assert view.numbers[i]["settling_time"] == pytest.approx(metrics.settling_time, rel=1e-12)
            else:
                assert "settling_time" not in view.numbers[i]
                assert "Unstable" in view.tables[i]


def test_the_states_are_ordered_last_knob_fastest(view):
    assert list(view.values) == [(0.2, 0.01), (0.2, 0.02), (40.0, 0.01), (40.0, 0.02)]
    assert view.start == (0, 0)
    assert len(set(view.image_index)) == 4 and all(i is not None for i in view.image_index)


def test_the_block_needs_nothing_from_outside(view):
    block = view.html()
    assert re.findall(r"""(?:src|href)=['"](?!data:)""", block) == []
    assert "http://" not in block and "https://" not in block
    assert "make app" in block and "Live on this page" in block


def test_a_rejected_state_shows_the_message_and_no_figure():
    def set_factor(explorer, factor):
        explorer.controls["dimension_factor"].value = factor

    v = _static_view(SizingApp, (_Knob("dimension_factor", "Dimension factor", (1.42, 1.12), set_factor),), (1.42,),
                    dpi=40)
    with pytest.raises(ValueError, match=r"dimension_factor must be > 1.13333 ") as err:
        cdpr.size_actuators(cdpr.SizingInput(dimension_factor=1.12), "constant")
    bad, good = v.state(1.12), v.state(1.42)
    # the package's message with the field's label for its parameter's name
    assert v.errors[bad].startswith(str(err.value).replace("dimension_factor", "'Dimension factor'"))
    assert v.image_index[bad] is None and not v.numbers[bad] and "cdpr-error" in v.tables[bad]
    assert "cdpr-torque" not in v.tables[bad]  # the state computed before it (1.42) is not shown greyed in the book
    assert v.numbers[good]["torque"] == cdpr.size_actuators(cdpr.SizingInput(dimension_factor=1.42), "constant").torque
    assert v.image_index[good] is not None


def test_arguments_are_checked(view):
    with pytest.raises(ValueError, match="gain_P must be one of"):
        view.state(0.3, 0.01)
    with pytest.raises(TypeError, match="one value per knob"):
        view.state(0.2)
    with pytest.raises(ValueError, match="at least one knob"):
        _static_view(TuningApp, (), ())
    with pytest.raises(ValueError, match="name must be one of"):
        book_view("nope")
    with pytest.raises(TypeError, match="name must be a str"):
        book_view(3)
    assert sorted(_BOOK_VIEWS) == ["identification", "moves", "sizing", "tuning", "workspace"]


def test_building_a_view_opens_no_widget_comm():
    import comm
    before = comm.create_comm
    book_view("identification")
    assert comm.create_comm is before
