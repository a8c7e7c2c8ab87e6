"""Reporting: every comparison with the paper, chapter by chapter, and the tables that show them.

The comparisons, chapter by chapter (every chapter)
---------------------------------------------------
chapter                     The comparisons of one or more chapters of the book, in the registry's order.
summary                     Every comparison with the paper the book makes, repeats labelled.
reading_comparisons         Table 2 under every reading of cdpr.table2_readings (or only what the others change).

Tables
------
Table                       A small table (numbers to ``digits`` significant figures).
ComparisonTable             A tuple of cdpr.paper.Comparison that renders as a Table in notebooks.
table_cell                  A settling time, overshoot or relative error as a table shows it.
loop_cells                  A study's loop as a table shows it.

What the chapters compute for their prose
-----------------------------------------
glue_table                  Glue each number under its name for the prose, and return them as a table for the page.
paper_table5                The paper's Table 5: ITAE and relative error of each controller on its hardware.
table5_ranking              Simulated Table 5s beside the paper's.
"""

from .chapters import glue_table, paper_table5, table5_ranking
from .comparisons import chapter, reading_comparisons, summary
from .tables import ComparisonTable, Table, loop_cells, table_cell

__all__ = [
    "chapter", "summary", "reading_comparisons", "Table", "ComparisonTable", "table_cell", "loop_cells", "glue_table",
    "paper_table5", "table5_ranking",
]
