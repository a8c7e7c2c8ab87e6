"""Reporting: every comparison with the paper, chapter by chapter, and the tables that show them.
"""

from . import comparisons, tables
from .comparisons import *  # noqa: F403
from .tables import *  # noqa: F403

__all__ = [*comparisons.__all__, *tables.__all__]
