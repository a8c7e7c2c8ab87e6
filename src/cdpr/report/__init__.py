"""Reporting: every comparison with the paper, chapter by chapter, and the tables that show them.

The comparisons, chapter by chapter (every chapter)
---------------------------------------------------
CHAPTERS                    The book's chapters that compare numbers with the paper, in the book's order, each…
chapter                     The comparisons of one or more chapters of the book, in the registry's order.
summary                     Every comparison with the paper the book makes.
label_repeats               Mark, in their ``quantity``, the rows whose paper value another chapter compares too.
reading_comparisons         Table 2 under every reading of cdpr.table2_readings, beside the paper's values.
table2_reading_comparisons  Chapter 3.1's other readings of the paper's sizing program, beside Table 2.

Tables
------
Table                       A small table (numbers to ``digits`` significant figures).
ComparisonTable             A tuple of cdpr.paper.Comparison that renders as a Table in notebooks.
CALIBRATED_LABEL            What the "Ours is" column of a ComparisonTable says of a calibrated row, and of any…
COMPUTED_LABEL              What the "Ours is" column of a ComparisonTable says of a calibrated row, and of any…
signed_percent              ``value`` (%) with its sign to one decimal, a value that rounds to zero as ``0.0``…
settling_cell               A settling time (s) as a table shows it.
overshoot_cell              An overshoot (%) for a table.
relative_error_cell         A relative error (%) for a table.
loop_cells                  A study's loop as a table shows it.

What the chapters compute for their prose
-----------------------------------------
glue_table                  Glue each number under its name for the prose, and return them as a table for the page.
paper_table5                The paper's Table 5: ITAE and relative error of each controller on its hardware.
table5_ranking              Simulated Table 5s beside the paper's.
"""

from .chapters import glue_table, paper_table5, table5_ranking
from .comparisons import CHAPTERS, chapter, label_repeats, reading_comparisons, summary, table2_reading_comparisons
from .tables import (
    CALIBRATED_LABEL,
    COMPUTED_LABEL,
    ComparisonTable,
    Table,
    loop_cells,
    overshoot_cell,
    relative_error_cell,
    settling_cell,
    signed_percent,
)

__all__ = [
    "CHAPTERS", "chapter", "summary", "label_repeats", "reading_comparisons", "table2_reading_comparisons", "Table",
    "ComparisonTable", "CALIBRATED_LABEL", "COMPUTED_LABEL", "signed_percent", "settling_cell", "overshoot_cell",
    "relative_error_cell", "loop_cells", "glue_table", "paper_table5", "table5_ranking",
]
