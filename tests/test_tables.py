"""cdpr.Table renders the same cells as HTML, markdown and text; the cells of the control chapter's tables."""

import math

import pytest

import cdpr


def test_cells_are_formatted_and_escaped():
    t = cdpr.Table(["floor (fraction of max |r|)", "ê <PD> (%)"], [(0.0, 12.3456789), ("a|b", 7)], digits=3)
    md = t._repr_markdown_()
    assert md.splitlines()[0] == "| floor (fraction of max \\|r\\|) | ê <PD> (%) |"
    assert "| a\\|b | 7 |" in md and "12.3" in md and "12.35" not in md
    page = t._repr_html_()
    assert page.count("<tr>") == 3 and "&lt;PD&gt;" in page and "<PD>" not in page
    assert "text-align:right" in page  # the numeric column
    assert str(t).splitlines()[2].split() == ["a|b", "7"]


def test_rows_must_match_the_columns():
    with pytest.raises(ValueError, match="one cell per column"):
        cdpr.Table(["a", "b"], [(1,)])


def test_right_aligns_text_columns_on_request():
    page = cdpr.Table(["a", "b"], [("x", "1.5")], right={1})._repr_html_()
    assert page.count("text-align:right") == 1 and page.index("text-align:right") > page.index(">x<")


def test_study_tables_say_unstable_or_not_settled_instead_of_inf():
    cells = [cdpr.report.loop_cells(r)[0] for r in (*cdpr.control.unit_reading_study(), *cdpr.control.method_study())]
    assert not any(isinstance(c, float) and not math.isfinite(c) for c in cells)
    assert "unstable" in cells  # forward Euler
    cell = cdpr.report.table_cell
    assert cell(math.inf, "settling time") == "not settled within 60 s"
    assert cell(1.5, "settling time") == 1.5 and cell(1.5, "settling time", stable=False) == "unstable"
    assert cell(6e-12, "overshoot") == 0.0 and cell(1.2, "overshoot") == 1.2
    overshoots = [cdpr.report.loop_cells(r)[1] for r in cdpr.control.unit_reading_study()]
    assert all(c == 0.0 or c == "–" or c > 1e-6 for c in overshoots)


def test_loop_cells_of_an_unstable_loop_are_dashes():
    unstable = next(r for r in cdpr.control.method_study() if r.method == "forward_euler")
    assert not unstable.stable and unstable.settling_time == unstable.overshoot == math.inf and unstable.damping < 0
    assert cdpr.report.loop_cells(unstable, overshoot=False) == ("unstable", "–")
    assert cdpr.report.loop_cells(unstable) == ("unstable", "–", "–")
    with pytest.raises(TypeError, match="loop must be"):
        cdpr.report.loop_cells(1.5)


def test_relative_error_cell():
    assert cdpr.report.table_cell(12.5, "relative error") == 12.5
    assert cdpr.report.table_cell(1000.0, "relative error") == 1000.0  # the limit itself is still a number
    assert cdpr.report.table_cell(8.3e13, "relative error").startswith("diverges")
    with pytest.raises(ValueError, match="kind must be one of"):
        cdpr.report.table_cell(1.0, "ise")


def test_a_difference_that_rounds_to_zero_shows_without_a_sign():
    """Hand values: -0.04 % rounds to 0.0 (not -0.0), -0.05 rounds half-even to 0.0 only if the float is below it
    (-0.05 is -0.05000000000000000277, so it shows -0.1), 0.25 → +0.2 (0.25 is exact, half-even)."""
    from cdpr.report.tables import _signed_percent

    assert [_signed_percent(v) for v in (-0.04, -0.05, 0.0, 0.25, 12.34)] == ["0.0", "-0.1", "0.0", "+0.2", "+12.3"]
    rows = cdpr.report.comparisons.chapter("3.3.1").rows()
    assert all(r[5] != "-0.0" and r[5] != "+0.0" for r in rows)
