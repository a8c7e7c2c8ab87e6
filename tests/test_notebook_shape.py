"""Chapters you can trace (issue 26): what a page hides and how long its cells are, checked on the sources.

- no code cell is longer than :data:`MAX_LINES` lines;
- a code cell shown on the page has no line wider than the page's code box (:data:`MAX_WIDTH` characters,
  book/_static/cdpr.css);
- a ``remove-cell`` cell holds only ``glue`` calls (a call of a name starting with ``glue``, possibly in a loop)
  and imports, and a glue cell follows a code cell shown on the page: the computation it glues is visible;
- a cell whose input is hidden (``hide-input``) or removed (``remove-input``) draws: it calls a plot function
  (``cdpr.plots.…``, ``plt.…``, ``ax.…``) and does nothing else but draw — no glue, no model run;
- at most a quarter of a notebook's code cells are removed from the page;
- the landing page's paper-to-code map has a row for every section, table and equation of the paper.
"""

from __future__ import annotations

import ast
import re

import nbformat
import pytest

from conftest import NOTEBOOKS, ROOT

MAX_LINES = 15
MAX_WIDTH = 85
MAX_REMOVED_SHARE = 0.25
HIDDEN = {"hide-input", "remove-input"}

# The paper's numbered parts (/work/shared/paper: sections 1–5 with their subsections, eqs. 1–14, Tables 1–5).
PAPER_SECTIONS = ["§1", "§2.1", "§2.2", "§2.3", "§3.1", "§3.2", "§3.3.1", "§3.3.2", "§3.3.3", "§3.3.4", "§3.3.5",
                  "§4", "§5"]
PAPER_TABLES = [f"Table {i}" for i in range(1, 6)]
PAPER_EQUATIONS = [f"{{eq}}`eq-{i}`" for i in range(1, 15)]


def _code_cells(path):
    nb = nbformat.read(path, as_version=4)
    return [(i, c) for i, c in enumerate(nb.cells) if c.cell_type == "code"]


def _tags(cell) -> set[str]:
    return set(cell.metadata.get("tags", []))


def _name(node: ast.expr) -> str:
    """The dotted name of a call's function (``cdpr.plots.plot_x``), or '' when it is not a plain name."""
    if isinstance(node, ast.Name):
        return node.id
    if isinstance(node, ast.Attribute):
        inner = _name(node.value)
        return f"{inner}.{node.attr}" if inner else ""
    return ""


def _is_glue(stmt: ast.stmt) -> bool:
    """An import, a glue call, or a loop/branch of nothing else."""
    if isinstance(stmt, ast.Import | ast.ImportFrom):
        return True
    if isinstance(stmt, ast.Expr) and isinstance(stmt.value, ast.Call):
        return _name(stmt.value.func).startswith("glue")
    if isinstance(stmt, ast.For | ast.If):
        return all(_is_glue(s) for s in stmt.body + stmt.orelse)
    return False


def _draws(node: ast.expr) -> bool:
    """A call of a drawing function: cdpr's plots, matplotlib's pyplot, or a method of an axes or figure."""
    if not isinstance(node, ast.Call):
        return False
    name = _name(node.func)
    return (name.startswith(("cdpr.plots.", "plots.", "plt.", "ax.", "axs", "fig.")) or
            name.split(".")[-1].startswith(("plot_", "draw_")))


def _is_drawing(stmt: ast.stmt) -> bool:
    if isinstance(stmt, ast.Expr):
        return _draws(stmt.value)
    if isinstance(stmt, ast.Assign):
        return _draws(stmt.value)
    return False


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_no_code_cell_is_long(path):
    long = [(i, len(c.source.splitlines())) for i, c in _code_cells(path) if len(c.source.splitlines()) > MAX_LINES]
    assert not long, f"{path.name}: code cells over {MAX_LINES} lines (cell, lines): {long}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_shown_code_fits_the_page(path):
    wide = [(i, line) for i, c in _code_cells(path) if not _tags(c) & (HIDDEN | {"remove-cell"})
            for line in c.source.splitlines() if len(line) > MAX_WIDTH]
    assert not wide, f"{path.name}: shown code lines over {MAX_WIDTH} characters (cell, line): {wide}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_removed_cells_only_glue_a_visible_computation(path):
    cells = _code_cells(path)
    bad, orphans = [], []
    for k, (i, c) in enumerate(cells):
        if "remove-cell" not in _tags(c):
            continue
        stmts = ast.parse(c.source).body
        if not all(_is_glue(s) for s in stmts):
            bad.append(i)
        elif any(not isinstance(s, ast.Import | ast.ImportFrom) for s in stmts):
            before = [_tags(p) for _, p in cells[:k] if "remove-cell" not in _tags(p)]
            if not before or before[-1] & HIDDEN:
                orphans.append(i)
    assert not bad, f"{path.name}: remove-cell cells that do more than glue and import: {bad}"
    assert not orphans, f"{path.name}: glue cells that follow no visible computation: {orphans}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_hidden_input_is_drawing_code(path):
    bad = []
    for i, c in _code_cells(path):
        if _tags(c) & HIDDEN:
            stmts = ast.parse(c.source).body
            if not any(_is_drawing(s) for s in stmts) or not all(
                    _is_drawing(s) or isinstance(s, ast.Import | ast.ImportFrom) for s in stmts):
                bad.append(i)
    assert not bad, f"{path.name}: cells whose input is hidden but that do more than draw: {bad}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_at_most_a_quarter_of_the_code_is_removed(path):
    cells = _code_cells(path)
    removed = sum("remove-cell" in _tags(c) or "remove-input" in _tags(c) for _, c in cells)
    assert removed <= MAX_REMOVED_SHARE * len(cells), f"{path.name}: {removed} of {len(cells)} code cells removed"


def _map_rows() -> list[str]:
    text = (ROOT / "book" / "intro.md").read_text()
    section = text.split("(paper-to-code)=", 1)[1]
    return [line.split("|")[1].strip() for line in section.splitlines() if line.startswith("| ")][1:]


@pytest.mark.parametrize("item", PAPER_SECTIONS + PAPER_TABLES + PAPER_EQUATIONS)
def test_the_paper_to_code_map_has_a_row_for_each_part_of_the_paper(item):
    rows = _map_rows()
    pattern = re.escape(item) + r"(?![\d.])"
    assert any(re.match(pattern, row) for row in rows), f"the paper-to-code map (book/intro.md) has no row {item}"


def test_each_map_row_names_code_and_a_chapter():
    text = (ROOT / "book" / "intro.md").read_text().split("(paper-to-code)=", 1)[1]
    rows = [line for line in text.splitlines() if line.startswith("| ")][1:]
    bad = [r for r in rows if "notebooks/" not in r or not re.search(r"\{(func|class|meth|attr|data|mod)\}`~?cdpr", r)]
    assert not bad, f"map rows without a chapter link or a cdpr name: {bad}"
