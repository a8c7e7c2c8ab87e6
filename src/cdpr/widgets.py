"""The sizing app under its first name: :class:`cdpr.explorers.SizingApp` (kept for the book and old notebooks).

Every explorer lives in :mod:`cdpr.explorers`.
"""

from __future__ import annotations

from .explorers.sizing import SizingApp, sizing_app

__all__ = ["SizingApp", "sizing_app"]
