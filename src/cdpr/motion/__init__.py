"""Cartesian moves (paper §4): the test moves, their simulation through the drives, studies of the time gap
and stretch, the payload's effects, the error budget, the sag, what could hold the load, back-driving gears,
the prototype's hypotheses and the sensitivity of the loaded errors.
"""

import typing as _typing

from . import backdriving, budget, holding, hypotheses, moves, sag, sensitivity, simulation, studies
from .backdriving import *  # noqa: F403
from .budget import *  # noqa: F403
from .holding import *  # noqa: F403
from .hypotheses import *  # noqa: F403
from .moves import *  # noqa: F403
from .sag import *  # noqa: F403
from .sensitivity import *  # noqa: F403
from .simulation import *  # noqa: F403
from .studies import *  # noqa: F403

# mypy reads an __all__ of literal strings only, so it is hidden from it: mypy then takes every public name
# of the star imports above (each module's own __all__), the same names this list holds at run time.
if not _typing.TYPE_CHECKING:
    __all__ = [*moves.__all__, *simulation.__all__, *studies.__all__, *budget.__all__, *sag.__all__,
               *holding.__all__, *backdriving.__all__, *hypotheses.__all__, *sensitivity.__all__]
