"""The paper's second measurement (§4): the effector's path from a video of the robot (OpenCV).

* :mod:`cdpr.video.calibration`: the homography from image pixels to frame metres, and the lens.
* :mod:`cdpr.video.marks`: calibration points snapped to the sub-pixel centre of the mark under them.
* :mod:`cdpr.video.lens`: the lens's distortion, estimated from the frame's edges, a checkerboard or typed.
* :mod:`cdpr.video.rendering`: synthetic camera videos of a simulated move, with their truth, and the test scenes
  of the tracker (a hand, a second object of the marker's colour, a tighter framing, flicker, H.264).
* :mod:`cdpr.video.tracking`: the streamed reader, the marker's sub-pixel centre behind gates against false
  locks, the tracked path.
* :mod:`cdpr.video.tracker_data`: paths measured with Tracker (physlets.org/tracker), read from its data tables.
* :mod:`cdpr.video.overlay`: what a Tracker user checks by eye: the first frame with a pixel grid, the tracked
  centres drawn on it, the video with the detected marker circled.
* :mod:`cdpr.video.accuracy`: tracked against true paths, and the method's own error budget.
"""

import typing as _typing

from . import accuracy, calibration, lens, marks, overlay, rendering, tracker_data, tracking
from .accuracy import *  # noqa: F403
from .calibration import *  # noqa: F403
from .lens import *  # noqa: F403
from .marks import *  # noqa: F403
from .overlay import *  # noqa: F403
from .rendering import *  # noqa: F403
from .tracker_data import *  # noqa: F403
from .tracking import *  # noqa: F403

# mypy reads an __all__ of literal strings only, so it is hidden from it: mypy then takes every public name
# of the star imports above (each module's own __all__), the same names this list holds at run time.
if not _typing.TYPE_CHECKING:
    __all__ = [*calibration.__all__, *marks.__all__, *lens.__all__, *rendering.__all__, *tracking.__all__,
               *tracker_data.__all__, *overlay.__all__, *accuracy.__all__]
