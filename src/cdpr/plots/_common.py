"""Plot helpers shared by every chapter."""

from __future__ import annotations

import matplotlib.pyplot as plt

__all__ = ["new_axes"]


def new_axes(ax=None, figsize=(6.4, 4.0)):
    """Return ``ax`` or a fresh axes on a new figure of ``figsize`` (inches)."""
    if ax is not None:
        return ax
    _, ax = plt.subplots(figsize=figsize, layout="constrained")
    return ax
