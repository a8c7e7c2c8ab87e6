"""Small tables that render in notebooks and the book (HTML), in markdown and as plain text, and their cells.

:class:`Table` formats any cells; :class:`ComparisonTable` formats rows of :class:`cdpr.paper.Comparison`
(ours beside the paper's, :mod:`cdpr.report.comparisons`). :func:`table_cell` and :func:`loop_cells` turn the
control chapter's figures into what a table shows (a number, "unstable", "not settled within 60 s", "–" for a
figure an unstable loop does not have).
"""

from __future__ import annotations

import html
import math
from collections.abc import Iterable

import numpy as np

from .._validate import integer, positive, real
from ..control.pid import _LOOP_HORIZON, LoopResult

__all__ = ["Table", "ComparisonTable", "table_cell", "loop_cells"]

_UNSTABLE = "–"  # what a table shows for a figure an unstable loop does not have

_PAD = "padding:0.25em 0.6em;"  # cells of a notebook's HTML table have no padding of their own


class Table:
    """A small table (numbers to ``digits`` significant figures).

    Renders as a compact HTML table in notebooks and the book (numbers
    right-aligned, scrolling sideways rather than overflowing a narrow page),
    as markdown (``_repr_markdown_``, ``|`` inside cells escaped) and as
    aligned plain text (``str``).

    Parameters
    ----------
    columns : sequence of str
        Column headings (put units in them).
    rows : sequence of sequences
        Cells; floats are formatted, anything else is shown with ``str``.
    digits : int
        Significant figures for floats.
    small : set of int
        Indices of columns shown in small type (units, sources).
    right : set of int
        Indices of columns right-aligned in HTML although their cells are
        text (numbers already formatted, e.g. printed as the paper prints
        them); columns of numbers are right-aligned anyway.

    Raises
    ------
    ValueError
        If a row does not have one cell per column.
    """

    def __init__(self, columns: Iterable[str], rows: Iterable[Iterable[object]], digits: int = 4,
                 small: Iterable[int] = frozenset(), right: Iterable[int] = frozenset()) -> None:
        self.columns = tuple(columns)
        self.rows = [tuple(r) for r in rows]
        if any(len(r) != len(self.columns) for r in self.rows):
            raise ValueError(f"rows must have one cell per column ({len(self.columns)} columns)")
        self.digits = integer("digits", digits, lo=1)
        self.small = frozenset(small)
        self.right = frozenset(right)

    def _cell(self, v: object) -> str:
        if isinstance(v, float | np.floating):
            return f"{v:.{self.digits}g}"
        return str(v)

    def _numeric(self, i: int) -> bool:
        return bool(self.rows) and all(isinstance(r[i], int | float | np.number) for r in self.rows)

    def _repr_html_(self) -> str:
        numeric = [i in self.right or self._numeric(i) for i in range(len(self.columns))]

        def td(i: int, v: object) -> str:
            style = _PAD + ("text-align:right;white-space:nowrap;" if numeric[i] else "") + (
                "font-size:0.85em;" if i in self.small else "")
            return f"<td style='{style}'>{html.escape(self._cell(v))}</td>"

        head = "".join(f"<th style='{_PAD}'>{html.escape(c)}</th>" for c in self.columns)
        body = "".join("<tr>" + "".join(td(i, v) for i, v in enumerate(r)) + "</tr>" for r in self.rows)
        return (f"<div class='cdpr-table' style='overflow-x:auto'><table style='font-size:0.9em'>"
                f"<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table></div>")

    def _repr_markdown_(self) -> str:
        def esc(s: str) -> str:
            return s.replace("|", "\\|")

        lines = ["| " + " | ".join(map(esc, self.columns)) + " |", "|" + "---|" * len(self.columns)]
        lines += ["| " + " | ".join(esc(self._cell(v)) for v in r) + " |" for r in self.rows]
        return "\n".join(lines)

    def __str__(self) -> str:
        cells = [self.columns, *[tuple(self._cell(v) for v in r) for r in self.rows]]
        widths = [max(len(r[i]) for r in cells) for i in range(len(self.columns))]
        return "\n".join("  ".join(v.ljust(w) for v, w in zip(r, widths, strict=True)).rstrip() for r in cells)


def _signed_percent(value: float) -> str:
    """``value`` (%) with its sign to one decimal, a value that rounds to zero as ``0.0`` (never ``-0.0``).

    Parameters
    ----------
    value : float
        A difference in %.

    Examples
    --------
    >>> from cdpr.report.tables import _signed_percent
    >>> _signed_percent(-0.04), _signed_percent(2.36), _signed_percent(-1.0)
    ('0.0', '+2.4', '-1.0')
    """
    text = f"{real('value', value, unit='%'):+.1f}"
    return "0.0" if float(text) == 0.0 else text


#: What the "Ours is" column of a :class:`ComparisonTable` says of a calibrated row, and of any other.
_CALIBRATED_LABEL, _COMPUTED_LABEL = "calibrated to the paper", "computed"
#: What follows the paper's value of a row paired with it by our reading (:attr:`cdpr.paper.Comparison.paper_inferred`).
_INFERRED_LABEL = " (inferred)"


class ComparisonTable(tuple):
    """A tuple of :class:`cdpr.paper.Comparison` that renders as a :class:`Table` in notebooks.

    The paper's value is shown with the digits the paper prints; ours and the
    difference to ``digits`` significant figures. The "Ours is" column says
    "calibrated to the paper" for calibrated rows (:attr:`cdpr.paper.Comparison.calibrated`)
    and "computed" for the others; the paper's value of a row paired with it by our reading of its text
    (:attr:`cdpr.paper.Comparison.paper_inferred`) is followed by "(inferred)".
    """

    columns = ("Quantity", "Paper", "Ours", "Unit", "Difference", "Difference (%)", "Ours is", "Paper source",
               "Chapter")

    def rows(self, digits: int = 4) -> list[tuple[str, ...]]:
        """The table's cells as strings, numbers to ``digits`` significant figures.

        Parameters
        ----------
        digits : int
            Significant figures of ours and of the difference.
        """
        def fmt(v: float) -> str:
            return f"{v:.{digits}g}"

        return [
            (c.quantity, (c.paper_printed or fmt(c.paper)) + (_INFERRED_LABEL if c.paper_inferred else ""), fmt(c.ours),
             c.unit, fmt(c.difference), _signed_percent(c.difference_percent),
             _CALIBRATED_LABEL if c.calibrated else _COMPUTED_LABEL, c.source, c.chapter)
            for c in self
        ]

    def table(self) -> Table:
        """The comparisons as a :class:`cdpr.Table` (unit and source in small type, numbers right-aligned)."""
        return Table(self.columns, self.rows(), small={3, 7}, right={1, 2, 4, 5})

    def _repr_html_(self) -> str:
        return self.table()._repr_html_()

    def _repr_markdown_(self) -> str:
        return self.table()._repr_markdown_()

    def __str__(self) -> str:
        return str(self.table())


_OVERSHOOT_RESOLUTION = 1e-6  # %: smaller overshoots are the round-off of a monotone step, shown as 0
_RELATIVE_ERROR_LIMIT = 1000.0  # %: past it eq. 14's mean is set by a few samples whose reference is ≈ 0
_CELL_KINDS = ("settling time", "overshoot", "relative error")


def table_cell(value: float, kind: str, stable: bool = True, horizon: float = _LOOP_HORIZON) -> float | str:
    """A control figure as a table shows it: a number, or the words for a figure a number would misstate.

    - ``"settling time"`` (s): the number, "unstable" (``stable`` False), or "not settled within ``horizon`` s"
      (``inf``);
    - ``"overshoot"`` (%): the number, below 1e-6 % (the round-off of a monotone step) shown as 0;
    - ``"relative error"`` (%): the number, or "diverges (samples with r ≈ 0)" above 1000 %, where the mean of
      eq. 14 is set by a few samples whose reference is a rounding error away from zero, not by the tracking.

    Parameters
    ----------
    value : float
        The figure, in the unit of its ``kind`` (``inf`` allowed for a settling time and a relative error).
    kind : str
        ``"settling time"``, ``"overshoot"`` or ``"relative error"``.
    stable : bool
        Whether the loop is stable (a settling time only).
    horizon : float
        Simulated length, s, quoted for a loop not settled.

    Examples
    --------
    >>> from cdpr.report import table_cell
    >>> table_cell(float("inf"), "settling time")
    'not settled within 60 s'
    >>> table_cell(6e-12, "overshoot"), table_cell(12.5, "relative error")
    (0.0, 12.5)
    """
    if kind not in _CELL_KINDS:
        raise ValueError(f"kind must be one of {', '.join(map(repr, _CELL_KINDS))}, got {kind!r}")
    horizon = positive("horizon", horizon, "s")
    if kind == "overshoot":
        value = real("value", value, unit="%")
        return 0.0 if abs(value) < _OVERSHOOT_RESOLUTION else value
    value = real("value", value, lo=0.0, unit="s" if kind == "settling time" else "%", allow_inf=True)
    if kind == "relative error":
        return value if value <= _RELATIVE_ERROR_LIMIT else "diverges (samples with r ≈ 0)"
    if not stable:
        return "unstable"
    return value if math.isfinite(value) else f"not settled within {horizon:g} s"


def loop_cells(loop: LoopResult, overshoot: bool = True) -> tuple:
    """A study's loop as a table shows it: (settling time, overshoot, damping), or (settling time, damping).

    An unstable loop shows "unstable" and "–" for the figures it does not have.

    Parameters
    ----------
    loop : cdpr.control.LoopResult
        A row of :func:`cdpr.control.unit_reading_study` or :func:`cdpr.control.method_study`.
    overshoot : bool
        Whether the cells include the overshoot (chapter 3.3.2's unit-reading table does, its discretisation
        table does not).
    """
    if not isinstance(loop, LoopResult):
        raise TypeError(f"loop must be a cdpr.control.LoopResult, got {type(loop).__name__}")
    if not loop.stable:
        return (table_cell(math.inf, "settling time", stable=False), *([_UNSTABLE] * (2 if overshoot else 1)))
    if overshoot:
        return table_cell(loop.settling_time, "settling time"), table_cell(loop.overshoot, "overshoot"), loop.damping
    return table_cell(loop.settling_time, "settling time"), loop.damping
