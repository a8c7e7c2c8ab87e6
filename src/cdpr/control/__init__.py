"""Position control (paper §3.3.2–3.3.4): the discrete PID family, its tuning, the sampled drive, the gear
between motor and drum, the evaluation of eqs. 13–14, two-motor synchronisation and the readings of the paper's
units.
"""

import typing as _typing

from . import drive, evaluation, pid, response, synchronisation, transmission, tuning, unit_readings
from .drive import *  # noqa: F403
from .evaluation import *  # noqa: F403
from .pid import *  # noqa: F403
from .response import *  # noqa: F403
from .synchronisation import *  # noqa: F403
from .transmission import *  # noqa: F403
from .tuning import *  # noqa: F403
from .unit_readings import *  # noqa: F403

# mypy reads an __all__ of literal strings only, so it is hidden from it: mypy then takes every public name
# of the star imports above (each module's own __all__), the same names this list holds at run time.
if not _typing.TYPE_CHECKING:
    __all__ = [
        *pid.__all__, *response.__all__, *tuning.__all__, *transmission.__all__, *drive.__all__, *evaluation.__all__,
        *synchronisation.__all__, *unit_readings.__all__
    ]
