"""Actuator sizing (paper §3.1–3.2): Table 1's inputs, the sizing program, the motor's torque–speed line,
the move's dynamics, the readings of Table 2 and the design study of §5.
"""

import typing as _typing

from . import actuators, design, dynamics, inputs, readings, torque_speed
from .actuators import *  # noqa: F403
from .design import *  # noqa: F403
from .dynamics import *  # noqa: F403
from .inputs import *  # noqa: F403
from .readings import *  # noqa: F403
from .torque_speed import *  # noqa: F403

# mypy reads an __all__ of literal strings only, so it is hidden from it: mypy then takes every public name
# of the star imports above (each module's own __all__), the same names this list holds at run time.
if not _typing.TYPE_CHECKING:
    __all__ = [
        *inputs.__all__, *actuators.__all__, *torque_speed.__all__, *dynamics.__all__, *readings.__all__,
        *design.__all__
    ]
