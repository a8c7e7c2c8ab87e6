"""The robot's model (paper §2): its geometry, kinematics, statics and workspace, trajectories and cable stretch.

``cdpr.model.symbolic`` (sympy) loads on first use.
"""

import importlib as _importlib
import types as _types
import typing as _typing

from . import elasticity, kinematics, robot, statics, trajectory
from .elasticity import *  # noqa: F403
from .kinematics import *  # noqa: F403
from .robot import *  # noqa: F403
from .statics import *  # noqa: F403
from .trajectory import *  # noqa: F403

# mypy reads an __all__ of literal strings only, so it is hidden from it: mypy then takes every public name
# of the star imports above (each module's own __all__), the same names this list holds at run time.
if not _typing.TYPE_CHECKING:
    __all__ = [*robot.__all__, *kinematics.__all__, *statics.__all__, *trajectory.__all__, *elasticity.__all__]


def __getattr__(name: str) -> _types.ModuleType:
    if name == "symbolic":  # sympy is slow to import: loaded on first use
        return _importlib.import_module(f"{__name__}.symbolic")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
