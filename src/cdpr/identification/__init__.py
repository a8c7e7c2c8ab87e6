"""DC-motor identification (paper §3.3.1): step data and its files, the measurement, the fits, the identified
motor of eqs. 11–12 and the synthetic motor that stands in for the hardware.
"""

import typing as _typing

from . import datafile, fitting, measurement, motor_model, stepdata, structures, synthetic
from .datafile import *  # noqa: F403
from .fitting import *  # noqa: F403
from .measurement import *  # noqa: F403
from .motor_model import *  # noqa: F403
from .stepdata import *  # noqa: F403
from .structures import *  # noqa: F403
from .synthetic import *  # noqa: F403

# mypy reads an __all__ of literal strings only, so it is hidden from it: mypy then takes every public name
# of the star imports above (each module's own __all__), the same names this list holds at run time.
if not _typing.TYPE_CHECKING:
    __all__ = [
        *stepdata.__all__, *datafile.__all__, *measurement.__all__, *fitting.__all__, *structures.__all__,
        *motor_model.__all__, *synthetic.__all__
    ]
