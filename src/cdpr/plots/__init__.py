"""Figures for the chapters: one private module per chapter's topic.

Every figure has labelled axes with units; functions take an optional
matplotlib ``ax`` and return the axes (or figure) they drew on.
"""

from ._common import *  # noqa: F403
from ._control import *  # noqa: F403
from ._identification import *  # noqa: F403
from ._results import *  # noqa: F403
from ._robot import *  # noqa: F403
from ._sizing import *  # noqa: F403
from ._video import *  # noqa: F403
from ._workspace import *  # noqa: F403
