"""cdpr: models of a parametric, suspended, planar cable-driven parallel robot.

A reproducible companion to Castrillón-Restrepo, Jiménez-Gómez and
Saldarriaga-Ángel, "Development of a parametric cable driven planar robot".
One module per concept of the paper; SI units throughout.
"""

from __future__ import annotations

import importlib

from .controllers import *  # noqa: F403
from .design import *  # noqa: F403
from .drive import *  # noqa: F403
from .dynamics import *  # noqa: F403
from .elasticity import *  # noqa: F403
from .evaluation import *  # noqa: F403
from .identification import *  # noqa: F403
from .kinematics import *  # noqa: F403
from .motor import *  # noqa: F403
from .paper import *  # noqa: F403
from .readings import *  # noqa: F403
from .simulation import *  # noqa: F403
from .sizing import *  # noqa: F403
from .statics import *  # noqa: F403
from .synchronisation import *  # noqa: F403
from .tables import *  # noqa: F403
from .trajectory import *  # noqa: F403

# Each chapter module has its own ``paper_comparisons()``: reach it as
# ``cdpr.<module>.paper_comparisons()``; the star-imports above would
# otherwise leave whichever came last under the ambiguous top-level name.
del paper_comparisons  # noqa: F821

__version__ = "0.1.0"

# Submodules that pull in heavier libraries (sympy, ipywidgets, matplotlib)
# load on first use: ``cdpr.symbolic``, ``cdpr.widgets``, ``cdpr.plots``, ``cdpr.cli``.
_LAZY = {"symbolic", "widgets", "plots", "cli"}


def __getattr__(name: str):
    if name in _LAZY:
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
