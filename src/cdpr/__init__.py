"""cdpr: models of a parametric, suspended, planar cable-driven parallel robot.

A reproducible companion to Castrillón-Restrepo, Jiménez-Gómez and
Saldarriaga-Ángel, "Development of a parametric cable driven planar robot".
One module per concept of the paper.

Units
-----
SI (m, s, kg, N, N·m, rad, rad/s, W) except in the paper's motor and
control chain, which keeps the units the paper's models were made in:

* :mod:`cdpr.stepdata`, :mod:`cdpr.measurement`, :mod:`cdpr.identification`:
  PWM in percent of the supply, speeds in rpm (eq. 10) and °/s; eq. 11 is
  fitted in °/s per PWM %, the reading under which it agrees with Table 3's
  free speed (chapter 3.3.1; :func:`cdpr.full_pwm_speed_readings`).
* :mod:`cdpr.drive`, :mod:`cdpr.controllers`, :mod:`cdpr.tuning`,
  :mod:`cdpr.unitreadings`, :mod:`cdpr.evaluation`, :mod:`cdpr.synchronisation`:
  plant input in PWM %, output-shaft position in degrees (eq. 12 in that
  reading), because Table 4's gains only make the paper's 1.5 s loops in
  eq. 12's own position unit (PWM % per degree) and eqs. 13-14 measure the
  same signals (ITAE in degree·s²; chapter 3.3.2).
* :mod:`cdpr.synthetic`: SI inside, its PWM input in percent.

Names carry their unit where it is not SI (``speed_rpm``, ``power_hp``,
``pwm_percent``, ``speed_deg_s``). :mod:`cdpr.units` holds every conversion
and the paper's sampling time, encoder resolution and gear ratio, read once
from ``data/paper.json``; :mod:`cdpr.simulation` converts the drives'
degrees to the cables' metres at its edges.
"""

from __future__ import annotations

import importlib

from . import budget as budget  # cdpr.budget: the payload's effects and the error budget (ch. 4-5)
from . import comparisons as comparisons  # cdpr.comparisons: every comparison with the paper, chapter by chapter
from . import sag as sag  # cdpr.sag: the payload's sag under each unit reading, what could hold it (ch. 4-5)
from . import units as units  # cdpr.units: conversions and the paper's constants
from .comparisons import reading_comparisons as reading_comparisons
from .comparisons import summary_comparisons as summary_comparisons
from .controllers import *  # noqa: F403
from .design import *  # noqa: F403
from .drive import *  # noqa: F403
from .dynamics import *  # noqa: F403
from .elasticity import *  # noqa: F403
from .evaluation import *  # noqa: F403
from .identification import *  # noqa: F403
from .kinematics import *  # noqa: F403
from .measurement import *  # noqa: F403
from .model_structures import *  # noqa: F403
from .motor import *  # noqa: F403
from .motor_model import *  # noqa: F403
from .move_studies import *  # noqa: F403
from .moves import *  # noqa: F403
from .paper import *  # noqa: F403
from .readings import *  # noqa: F403
from .robot import *  # noqa: F403
from .simulation import *  # noqa: F403
from .sizing import *  # noqa: F403
from .statics import *  # noqa: F403
from .stepdata import *  # noqa: F403
from .synchronisation import *  # noqa: F403
from .synthetic import MotorParameters as MotorParameters
from .synthetic import NoiseModel as NoiseModel
from .tables import *  # noqa: F403
from .trajectory import *  # noqa: F403
from .tuning import *  # noqa: F403
from .unitreadings import *  # noqa: F403

__version__ = "0.1.0"

# Submodules that pull in heavier libraries (sympy, ipywidgets, matplotlib)
# load on first use: ``cdpr.symbolic``, ``cdpr.widgets``, ``cdpr.explorers``, ``cdpr.plots``, ``cdpr.cli``.
_LAZY = {"symbolic", "widgets", "explorers", "plots", "cli"}


def __getattr__(name: str):
    if name in _LAZY:
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
