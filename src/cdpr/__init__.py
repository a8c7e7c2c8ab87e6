"""cdpr: models of a parametric, suspended, planar cable-driven parallel robot.

A reproducible companion to Castrillón-Restrepo, Jiménez-Gómez and
Saldarriaga-Ángel, "Development of a parametric cable driven planar robot".
One subpackage per part of the paper, one module per concept:

* :mod:`cdpr.model` (§2): the robot, kinematics, statics and workspace,
  trajectories, cable stretch; ``cdpr.model.symbolic`` (sympy) on first use.
* :mod:`cdpr.sizing` (§3.1–3.2, §5): Table 1's inputs, the sizing program,
  the motor's torque–speed line, the move's dynamics, Table 2's readings,
  the design study.
* :mod:`cdpr.identification` (§3.3.1): step data, measurement, fits, the
  identified motor (eqs. 11–12), the synthetic motor.
* :mod:`cdpr.control` (§3.3.2–3.3.4): PID, tuning, the drive, eqs. 13–14,
  synchronisation, the paper's unit readings.
* :mod:`cdpr.motion` (§4): the test moves, their simulation, studies, the
  payload's budget and sag.
* :mod:`cdpr.report`: the comparisons with the paper and their tables.
* :mod:`cdpr.video` (§4): the effector's path measured from a video
  (OpenCV): calibration, synthetic videos, tracking, accuracy; its names
  are ``cdpr.video.<name>`` (OpenCV loads on first use).
* :mod:`cdpr.paper` (the paper's values), :mod:`cdpr.units` (conversions
  and the paper's constants); :mod:`cdpr.plots`, :mod:`cdpr.explorers` and
  :mod:`cdpr.cli` load on first use.

Every public name of the subpackages is also ``cdpr.<name>``.

Units
-----
SI (m, s, kg, N, N·m, rad, rad/s, W) except in the paper's motor and
control chain, which keeps the units the paper's models were made in:

* :mod:`cdpr.identification`: PWM in percent of the supply, speeds in rpm
  (eq. 10) and °/s; eq. 11 is fitted in °/s per PWM %, the reading under
  which it agrees with Table 3's free speed (chapter 3.3.1;
  :func:`cdpr.full_pwm_speed_readings`); the synthetic motor is SI inside,
  its PWM input in percent.
* :mod:`cdpr.control`: plant input in PWM %, output-shaft position in
  degrees (eq. 12 in that reading), because Table 4's gains only make the
  paper's 1.5 s loops in eq. 12's own position unit (PWM % per degree) and
  eqs. 13-14 measure the same signals (ITAE in degree·s²; chapter 3.3.2).

Names carry their unit where it is not SI (``speed_rpm``, ``power_hp``,
``pwm_percent``, ``speed_deg_s``). :mod:`cdpr.units` holds every conversion
and the paper's sampling time, encoder resolution and gear ratio, read once
from ``data/paper.json``; :mod:`cdpr.motion.simulation` converts the drives'
degrees to the cables' metres at its edges.
"""

import importlib as _importlib
import types as _types
import typing as _typing

from . import control, identification, model, motion, paper, report, sizing, units  # noqa: F401
from .control import *  # noqa: F403
from .identification import *  # noqa: F403
from .model import *  # noqa: F403
from .motion import *  # noqa: F403
from .paper import *  # noqa: F403
from .report import *  # noqa: F403
from .sizing import *  # noqa: F403

__version__ = "0.1.0"

# Subpackages and modules: the first eight load with ``import cdpr``; ``video``, ``plots``, ``explorers`` and ``cli``
# (OpenCV, matplotlib, ipywidgets) on first use.
_SUBMODULES = ("model", "sizing", "identification", "control", "motion", "report", "paper", "units")
_LAZY = ("video", "plots", "explorers", "cli")

# mypy reads an __all__ of literal strings only, so it is hidden from it: mypy then takes every public name
# of the star imports above (each module's own __all__), the same names this list holds at run time.
if not _typing.TYPE_CHECKING:
    __all__ = [*model.__all__, *sizing.__all__, *identification.__all__, *control.__all__, *motion.__all__,
               *report.__all__, *paper.__all__]


def __getattr__(name: str) -> _types.ModuleType:
    if name in _LAZY:
        return _importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals()["__all__"], *_SUBMODULES, *_LAZY, "__version__"])  # __all__: hidden from mypy
