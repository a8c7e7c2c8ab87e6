"""Where an explorer runs (the book and JupyterLab, or ``make app``'s Voilà), and the app's index of explorers.

``make app`` starts Voilà with the environment variable ``CDPR_APP`` set; its kernels inherit it. Inside the app
an explorer's key ends with links to the index and to its chapter in the built book (``make app`` copies the built
book where Voilà serves it, ``/voila/static/book/``); anywhere else it ends with how to run it live.
"""

from __future__ import annotations

import html
import os
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from ._layout import Explorer

__all__ = ["index_html"]

#: The environment variable ``make app`` sets (to ``1``) for Voilà and hence for its kernels.
_APP_ENV = "CDPR_APP"

_RUN_LIVE = " Run it live with <code>make app</code> (Voilà) or <code>make lab</code>."
# From /voila/render/<notebook>.ipynb: the index (app/index.ipynb) and the book copied under the template's static.
_INDEX_HREF, _BOOK_HREF = "index.ipynb", "../static/book/"


def _explorers() -> tuple[type[Explorer], ...]:
    """The explorers in the order of the book; each class names its notebook, title, purpose and chapter."""
    from .identification_app import IdentificationApp
    from .moves_app import MovesApp
    from .sizing_app import SizingApp
    from .tuning_app import TuningApp
    from .video_app import VideoApp
    from .workspace_app import WorkspaceApp
    return WorkspaceApp, SizingApp, IdentificationApp, TuningApp, MovesApp, VideoApp


def _in_app() -> bool:
    """Whether this kernel runs under ``make app`` (``CDPR_APP`` set to anything but ``""`` or ``0``)."""
    return os.environ.get(_APP_ENV, "") not in {"", "0"}


def _where_line(notebook: str) -> str:
    """The HTML sentence that ends an explorer's key: how to run it live, or, inside the app, its links.

    Parameters
    ----------
    notebook : str
        The explorer's notebook in ``app/`` (its class's ``notebook``), e.g. ``"sizing_app.ipynb"``.

    Raises
    ------
    ValueError
        If ``notebook`` is no explorer's.
    """
    found = [e for e in _explorers() if e.notebook == notebook]
    if not found:
        raise ValueError(f"notebook must be one of {[e.notebook for e in _explorers()]}, got {notebook!r}")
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
        for e in _explorers())
    return ("<div style='max-width:46em;margin:auto;font-size:1.05em;line-height:1.45'>"
            "<h1>The cdpr explorers</h1><p>Each explorer runs the package's models on your inputs; the chapter "
            "beside it explains them (the book's links need <code>make book</code> first).</p>"
            f"<ul style='list-style:none;padding:0'>{items}</ul></div>")
