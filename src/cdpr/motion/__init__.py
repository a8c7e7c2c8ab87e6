"""Cartesian moves (paper §4): the test moves, their simulation through the drives, studies of the time gap
and stretch, the payload's effects, the error budget, the sag and the sensitivity of the loaded errors.
"""

from . import budget, moves, sag, sensitivity, simulation, studies
from .budget import *  # noqa: F403
from .moves import *  # noqa: F403
from .sag import *  # noqa: F403
from .sensitivity import *  # noqa: F403
from .simulation import *  # noqa: F403
from .studies import *  # noqa: F403

__all__ = [*moves.__all__, *simulation.__all__, *studies.__all__, *budget.__all__, *sag.__all__,
           *sensitivity.__all__]
