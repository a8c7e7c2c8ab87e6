"""Interactive explorers (ipywidgets), one per model with knobs; ``app/`` serves each with Voilà.

Each separates ``compute()`` (the package's numbers) from ``redraw()`` (the
figure), shows its numbers in ``numbers`` and a ValueError or TypeError as a message
in the fields' own words; while the inputs give an error the last table and figure
stay greyed under "Not updated: <reason>", until the cause is gone.

The book shows each through :func:`book_view` (``cdpr.explorers.static``): one or two knobs live over states
the explorer itself computed at build time, with no kernel.

Sizing (§3.1)
-------------
SizingApp          The sizing explorer: inputs grouped under headings, the results table and the figure side by…

Workspace (§2.2)
----------------
WorkspaceApp       The workspace explorer.

Identification (§3.3.1)
-----------------------
IdentificationApp  The identification explorer.

Tuning (§3.3.2)
---------------
TuningApp          The tuning explorer.

Moves (§4)
----------
MovesApp           The moves explorer.

Video (§4)
----------
VideoApp           The video explorer.

The book's views
----------------
book_view          The view a chapter shows: an explorer's live knobs with every state precomputed, as one
                   self-contained HTML block.
"""

from .identification_app import IdentificationApp
from .moves_app import MovesApp
from .sizing_app import SizingApp
from .static import book_view
from .tuning_app import TuningApp
from .video_app import VideoApp
from .workspace_app import WorkspaceApp

__all__ = [
    "SizingApp", "WorkspaceApp", "IdentificationApp", "TuningApp", "MovesApp", "VideoApp", "book_view",
]
