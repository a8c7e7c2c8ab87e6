"""cdpr.Table renders the same cells as HTML, markdown and text."""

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
