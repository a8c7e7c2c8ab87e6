"""The chapters' computations moved into the package (cdpr.report.chapters), against hand values."""

import pytest

from cdpr.control.evaluation import PatternStudy
from cdpr.report import glue_table, paper_table5, table5_ranking


def test_glue_table_glues_every_number_once_and_lists_it():
    calls = []
    table = glue_table({"a": 1.23456, "b": "within"}, lambda name, value, display: calls.append((name, value, display)))
    assert calls == [("a", 1.23456, False), ("b", "within", False)]
    assert table.rows == [("a", 1.23456), ("b", "within")]
    assert "1.235" in str(table)


def test_paper_table5_is_the_papers_table():
    """Table 5 as printed: PD 8.905 / 12.501 %, PI 16.44 / 15.583 %, PID 21.68 / 32.8871 %."""
    t5 = paper_table5()
    assert list(t5.itae) == list(t5.relative_error) == ["PD", "PI", "PID"]
    assert (t5.itae["PD"], t5.relative_error["PD"]) == (8.905, 12.501)
    assert (t5.itae["PI"], t5.relative_error["PI"]) == (16.44, 15.583)
    assert (t5.itae["PID"], t5.relative_error["PID"]) == (21.68, 32.8871)
    assert t5.t.size == 0 and t5.step_times() == ()


def test_table5_ranking_by_hand():
    """A made-up simulation where the PI is worst: ranks PD 1, PID 2, PI 3; the paper ranks PD 1, PI 2, PID 3.
    Ratios to the PD's ITAE: ours 2/1 = 2 (PID) and 6/1 = 6 (PI); the paper's 21.68/8.905 = 2.43460 (PID)."""
    ours = PatternStudy(itae={"PID": 2.0, "PI": 6.0, "PD": 1.0}, relative_error={"PID": 30.0, "PI": 40.0, "PD": 20.0})
    rows = {r[1]: r for r in table5_ranking({"sim": ours}).rows}
    assert [rows[k][6:8] for k in ("PID", "PI", "PD")] == [(3, 2), (2, 3), (1, 1)]
    assert rows["PID"][4] == pytest.approx(2.43460, rel=1e-5)
    assert rows["PID"][5] == 2.0 and rows["PI"][5] == 6.0
    assert rows["PI"][2:4] == (16.44, 6.0) and rows["PI"][8:] == (15.583, 40.0)


def test_table5_ranking_refuses_an_unknown_reference():
    with pytest.raises(ValueError, match="reference must be one of the controllers"):
        table5_ranking({"sim": PatternStudy(itae={"PD": 1.0}, relative_error={"PD": 1.0})}, reference="P")
