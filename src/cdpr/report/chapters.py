"""What the chapters compute for their prose and tables, moved out of the notebooks.

:func:`glue_table` glues a chapter's quoted numbers (one call per paragraph) and shows them as a table, so the
cell that computes a number the prose quotes is on the page and prints it. :func:`paper_table5` is the paper's
Table 5 as :class:`cdpr.control.evaluation.PatternStudy` records, and :func:`table5_ranking` sets a simulated
Table 5 beside it: ITAE, its ratio to a reference controller's, the ranks and the relative error, per drive model.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

from ..control.evaluation import PatternStudy, ranking
from ..paper import PAPER
from .tables import Table

__all__ = ["glue_table", "paper_table5", "table5_ranking"]

# The columns of table5_ranking's table.
_TABLE5_COLUMNS = ("Simulation", "Controller", "ITAE paper (hardware, unit unstated)", "ITAE ours (°·s²)",
                  "ITAE ÷ {ref}'s, paper", "ITAE ÷ {ref}'s, ours", "Rank paper", "Rank ours", "ê paper (%)",
                  "ê ours (%)")


def glue_table(numbers: Mapping[str, object], glue: Callable[..., object], digits: int = 4) -> Table:
    """Glue each number under its name for the prose, and return them as a table for the page.

    Parameters
    ----------
    numbers : mapping of str → object
        The numbers (or short texts) a paragraph quotes, keyed by the names the prose's
        ``{glue:text}`` roles use, in the order the table lists them.
    glue : callable
        ``myst_nb.glue`` (passed in, so that the package needs no myst-nb); it is called as
        ``glue(name, value, display=False)`` for each entry.
    digits : int
        Significant figures of the table's floats.

    Returns
    -------
    cdpr.Table
        One row per number: the name it is quoted as and its value.

    Examples
    --------
    >>> from cdpr.report import glue_table
    >>> glued = {}
    >>> print(glue_table({"ts_pd": 1.4968, "verdict": "within"},
    ...                  lambda name, value, display: glued.update({name: value})))
    Quoted in the text as  Value
    ts_pd                  1.497
    verdict                within
    >>> glued
    {'ts_pd': 1.4968, 'verdict': 'within'}
    """
    for name, value in numbers.items():
        glue(name, value, display=False)
    return Table(["Quoted in the text as", "Value"], numbers.items(), digits=digits)


def paper_table5() -> PatternStudy:
    """The paper's Table 5: ITAE and relative error of each controller on its hardware.

    Returns
    -------
    PatternStudy
        ``itae`` and ``relative_error`` of ``"PD", "PI", "PID"`` in the paper's row order (no pattern: the paper
        gives none); ITAE in the paper's unstated unit, the relative error ê in % (read from
        ``cdpr.PAPER["performance.<name>"]``).
    """
    names = [k.removeprefix("performance.") for k in PAPER if k.startswith("performance.") and k != "performance.best"]
    return PatternStudy(itae={k: PAPER.value(f"performance.{k}")["ITAE"] for k in names},
                        relative_error={k: PAPER.value(f"performance.{k}")["relative_error"] for k in names})


def table5_ranking(performance: Mapping[str, PatternStudy], reference: str = "PD",
                   paper: PatternStudy | None = None) -> Table:
    """Simulated Table 5s beside the paper's: ITAE, its ratio to one controller's, the ranks, ê.

    ITAE ranks the controllers (best, the smallest ITAE, is rank 1), in the paper and in each simulation.

    Parameters
    ----------
    performance : mapping of str → PatternStudy
        Per drive model (its label), the controllers' figures, as
        :func:`cdpr.evaluate_controllers` returns them.
    reference : str
        The controller whose ITAE the ratios divide by (the paper's best, the PD).
    paper : PatternStudy, optional
        The paper's figures; :func:`paper_table5` by default.

    Returns
    -------
    cdpr.Table
        One row per drive model and controller (the controllers in the order of ``performance``).

    Raises
    ------
    ValueError
        If ``reference`` is not one of the controllers.
    """
    hw = paper_table5() if paper is None else paper
    if any(reference not in p.itae for p in [hw, *performance.values()]):
        raise ValueError(f"reference must be one of the controllers ({', '.join(hw.itae)}); got {reference!r}")
    paper_rank, h = ranking(hw), hw.itae
    rows = []
    for label, p in performance.items():
        rank, ours = ranking(p), p.itae
        rows += [(label, k, h[k], ours[k], h[k] / h[reference], ours[k] / ours[reference],
                  paper_rank.index(k) + 1, rank.index(k) + 1, hw.relative_error[k], p.relative_error[k])
                 for k in ours]
    return Table([c.format(ref=reference) for c in _TABLE5_COLUMNS], rows)
