"""Figures for the chapters: one private module per chapter's topic.

Every figure has labelled axes with units; functions take an optional
matplotlib ``ax`` and return the axes (or figure) they drew on.
"""

from ._common import *  # noqa: F403
