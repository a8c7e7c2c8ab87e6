"""What chapters 4–5 may claim (referee pass 4): sentences that held under one start history only are gone, our
inferences and assumptions are labelled, and both chapters count horizontal against vertical one way."""

import re

import nbformat
import pytest

from conftest import NOTEBOOKS

TEXT = {p.stem: "\n".join(c.source for c in nbformat.read(p, as_version=4).cells) for p in NOTEBOOKS}
CH4, CH5 = TEXT["08_results"], TEXT["09_conclusions"]


def _flat(text):
    return re.sub(r"\s+", " ", text)


@pytest.mark.parametrize("phrase", ["whatever the transmission", "makes things worse", "a gear that back-drives poorly "
                                    "makes", "through a self-locking one, which makes"])
def test_no_claim_that_holds_for_one_start_history_only(phrase):
    assert all(phrase not in _flat(t) for t in TEXT.values()), phrase


def test_the_start_history_is_named_where_the_transmission_numbers_appear():
    for text in (CH4, CH5):
        flat = _flat(text)
        assert "transmission_study(robot, arrival=a)" in flat and '("lifting", "lowering")' in flat
        assert "lifting or lowering" in flat or "arrived lifting" in flat


def test_inferences_and_assumptions_are_labelled():
    assert "we assume that each filmed path starts wherever the loaded robot stood" in _flat(CH4)
    assert "carrying — we infer — the same payload" in _flat(CH4)
    assert "is our inference" in _flat(CH5)
    alone = 'sags["effector alone"]  # assumed masses (kg)'
    assert alone in CH4 and alone in CH5


def test_both_chapters_count_horizontal_against_vertical_one_way():
    """One convention (MoveStudy.horizontal_above, blank moves left out), every measure, in both chapters."""
    for text in (CH4, CH5):
        assert "horizontal_above(m)" in text and "MoveStudy.MEASURES" in text
        assert "nanmin([s.of(" not in text
        for m in ("deviation", "end", "both"):
            assert f"sens_h_above_{m}:d" in text
