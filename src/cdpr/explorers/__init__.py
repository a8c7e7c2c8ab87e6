"""Interactive explorers (ipywidgets), one per model with knobs; ``app/`` serves each with Voilà.

- :class:`SizingApp` (chapter 3.1): actuator sizing, the paper's §3.1 program.
- :class:`WorkspaceApp` (chapter 2.2): feasible workspace and tension maps.
- :class:`IdentificationApp` (chapter 3.3.1): a motor model from the shipped or your own step data.
- :class:`TuningApp` (chapter 3.3.2): PID / PI / PD on the motor, discrete closed-loop step.
- :class:`MovesApp` (chapter 4): a straight move through the two drives.
- :class:`VideoApp` (chapter 4): the effector's path measured from your own video.

Each separates ``compute()`` (the package's numbers) from ``redraw()`` (the
figure), shows its numbers in ``numbers`` and a ValueError or TypeError as a message
in the fields' own words; while the inputs give an error the last table and figure
stay greyed under "Not updated: <reason>", until the cause is gone.

- :func:`book_view` (``cdpr.explorers.static``): what the rendered book shows of each, one or two knobs live
  over states the explorer itself computed at build time, with no kernel.
"""

from .identification_app import IdentificationApp, identification_app
from .moves_app import MovesApp, moves_app
from .sizing_app import SizingApp, sizing_app
from .static import BOOK_VIEWS, Knob, StaticState, StaticView, book_view, static_view
from .tuning_app import TuningApp, tuning_app
from .video_app import VideoApp, video_app
from .workspace_app import WorkspaceApp, workspace_app

__all__ = ["SizingApp", "sizing_app", "WorkspaceApp", "workspace_app", "IdentificationApp", "identification_app",
           "TuningApp", "tuning_app", "MovesApp", "moves_app", "VideoApp", "video_app", "book_view", "BOOK_VIEWS",
           "static_view", "Knob", "StaticView", "StaticState"]
