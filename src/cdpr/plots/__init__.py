"""Figures for the chapters: one private module per chapter's topic.

Every figure has labelled axes with units. A plot function draws what the
package computed (a record or arrays, never a model run of its own) and takes
its axes through one helper, as python-control's plots do: ``ax=`` (one
matplotlib Axes) or ``axs=`` (several, in the panels' order); None draws on a
new figure. It returns what it drew on, in the form it takes it: the Axes
for ``ax=``, a 2-D ndarray of Axes (the panels' rows and columns) for
``axs=``; the figure is ``ax.figure``.
"""

import typing as _typing

from . import _common, _control, _identification, _results, _robot, _sensitivity, _sizing, _video, _workspace
from ._common import *  # noqa: F403
from ._control import *  # noqa: F403
from ._identification import *  # noqa: F403
from ._results import *  # noqa: F403
from ._robot import *  # noqa: F403
from ._sensitivity import *  # noqa: F403
from ._sizing import *  # noqa: F403
from ._video import *  # noqa: F403
from ._workspace import *  # noqa: F403

# mypy reads an __all__ of literal strings only, so it is hidden from it: mypy then takes every public name
# of the star imports above (each module's own __all__), the same names this list holds at run time.
if not _typing.TYPE_CHECKING:
    __all__ = [*_common.__all__, *_control.__all__, *_identification.__all__, *_results.__all__, *_robot.__all__,
               *_sensitivity.__all__, *_sizing.__all__, *_video.__all__, *_workspace.__all__]
