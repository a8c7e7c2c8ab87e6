"""Reporting: every comparison with the paper, chapter by chapter, and the tables that show them.
"""

import typing as _typing

from . import chapters, comparisons, tables
from .chapters import *  # noqa: F403
from .comparisons import *  # noqa: F403
from .tables import *  # noqa: F403

# mypy reads an __all__ of literal strings only, so it is hidden from it: mypy then takes every public name
# of the star imports above (each module's own __all__), the same names this list holds at run time.
if not _typing.TYPE_CHECKING:
    __all__ = [*comparisons.__all__, *tables.__all__, *chapters.__all__]
