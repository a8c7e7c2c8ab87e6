"""Where an explorer runs (the book and JupyterLab, or ``make app``'s Voilà), and the app's index of explorers.

``make app`` starts Voilà with the environment variable ``CDPR_APP`` set; its kernels inherit it. Inside the app
an explorer's key ends with links to the index and to its chapter in the built book (``make app`` copies the built
book where Voilà serves it, ``/voila/static/book/``); anywhere else it ends with how to run it live.
"""

from __future__ import annotations

import html
import os
from dataclasses import dataclass

__all__ = ["index_html"]

#: The environment variable ``make app`` sets (to ``1``) for Voilà and hence for its kernels.
_APP_ENV = "CDPR_APP"

_RUN_LIVE = " Run it live with <code>make app</code> (Voilà) or <code>make lab</code>."
# From /voila/render/<notebook>.ipynb: the index (app/index.ipynb) and the book copied under the template's static.
_INDEX_HREF, _BOOK_HREF = "index.ipynb", "../static/book/"


@dataclass(frozen=True)
class _Entry:
    """One explorer of ``make app``: its notebook, title, purpose in one line and the chapter that explains it.

    Attributes
    ----------
    notebook : str
        Its notebook in ``app/`` (served at ``/voila/render/<notebook>``).
    title : str
        Its title, as the explorer shows it.
    purpose : str
        What it is for, one line.
    chapter : str
        The chapter's number and title in the book.
    page : str
        The chapter's page in the built book, relative to its root.
    """

    notebook: str
    title: str
    purpose: str
    chapter: str
    page: str


#: The explorers in the order of the book.
_EXPLORERS = (
    _Entry("workspace.ipynb", "Feasible workspace and cable tensions",
             "Where the effector can hang with both cables taut, and each side's tension there.",
             "2.2 Statics and feasible workspace", "notebooks/02_statics_workspace.html"),
    _Entry("sizing_app.ipynb", "Actuator sizing of a suspended planar cable robot",
             "The torque, speed and power a move asks of the motors, checked against the paper's motor.",
             "3.1 Parametric design", "notebooks/04_parametric_design.html"),
    _Entry("identification.ipynb", "Identification of the drive motor from a PWM step",
             "A first- or second-order motor model fitted to the shipped step data or to your own CSV.",
             "3.3.1 System identification", "notebooks/05_system_identification.html"),
    _Entry("tuning.ipynb", "Position controller of one drum",
             "PID, PI or PD gains on the identified motor, and the discrete closed loop's step response.",
             "3.3.2 Controller design", "notebooks/06_controllers.html"),
    _Entry("moves.ipynb", "A straight move of the Table 1 robot",
             "A straight move through both drives: the desired and the simulated path, and the error.",
             "4 Results", "notebooks/08_results.html"),
    _Entry("video.ipynb", "The effector's path from a video",
             "Your own video of the robot: calibrate four corners, track the marker, compare with the desired path.",
             "4 Results", "notebooks/08_results.html"),
)


def _in_app() -> bool:
    """Whether this kernel runs under ``make app`` (``CDPR_APP`` set to anything but ``""`` or ``0``)."""
    return os.environ.get(_APP_ENV, "") not in {"", "0"}


def _where_line(notebook: str) -> str:
    """The HTML sentence that ends an explorer's key: how to run it live, or, inside the app, its links.

    Parameters
    ----------
    notebook : str
        The explorer's notebook in ``app/`` (``_Entry.notebook``), e.g. ``"sizing_app.ipynb"``.

    Raises
    ------
    ValueError
        If ``notebook`` is none of ``_EXPLORERS``.
    """
    found = [e for e in _EXPLORERS if e.notebook == notebook]
    if not found:
        raise ValueError(f"notebook must be one of {[e.notebook for e in _EXPLORERS]}, got {notebook!r}")
    if not _in_app():
        return _RUN_LIVE
    e = found[0]
    return (f" <a href='{_INDEX_HREF}'>All explorers</a> · <a href='{_BOOK_HREF}{e.page}' target='_blank'>"
            f"Chapter {html.escape(e.chapter)} in the book</a>.")


def index_html() -> str:
    """The app's index: each explorer's title (linked), its purpose and its chapter (linked to the built book)."""
    items = "".join(
        f"<li style='margin:0 0 0.9em 0'><a href='{e.notebook}' style='font-weight:bold'>{html.escape(e.title)}</a>"
        f"<br>{html.escape(e.purpose)}<br><small>Explained in chapter <a href='{_BOOK_HREF}{e.page}' "
        f"target='_blank'>{html.escape(e.chapter)}</a> of the book.</small></li>"
        for e in _EXPLORERS)
    return ("<div style='max-width:46em;margin:auto;font-size:1.05em;line-height:1.45'>"
            "<h1>The cdpr explorers</h1><p>Each explorer runs the package's models on your inputs; the chapter "
            "beside it explains them (the book's links need <code>make book</code> first).</p>"
            f"<ul style='list-style:none;padding:0'>{items}</ul></div>")
