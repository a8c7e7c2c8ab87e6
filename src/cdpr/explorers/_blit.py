"""A :class:`FigureView` that redraws only what changed (matplotlib's blitting).

The axes, ticks and labels are drawn once into a saved background; a redraw restores it and draws only the
artists registered as moving (lines, titles, the not-updated veil). The background is drawn again only when an
axis' limits, scale or title change, which :func:`nice_limits` keeps rare by rounding limits outwards to a 1-2-5 step.
"""

from __future__ import annotations

import io
import math
from typing import Any

from matplotlib.artist import Artist
from PIL import Image

from ._layout import FigureView

__all__ = ["BlitFigureView", "nice_limits"]


def nice_limits(lo: float, hi: float) -> tuple[float, float]:
    """``[lo, hi]`` widened outwards to multiples of a 1-2-5 step about a fifth of the span (the same limits for
    nearby data, so that the figure's background is kept).

    Parameters
    ----------
    lo, hi : float
        The data's range (finite, ``lo <= hi``).
    """
    if not hi > lo:
        lo, hi = lo - 0.5 * max(abs(lo), 1.0), hi + 0.5 * max(abs(hi), 1.0)
    raw = (hi - lo) / 5.0
    mag = 10.0 ** math.floor(math.log10(raw))
    step = next(m * mag for m in (1.0, 2.0, 5.0, 10.0) if m * mag >= raw)
    return step * math.floor(lo / step), step * math.ceil(hi / step)


class BlitFigureView(FigureView):
    """A figure whose moving artists (:meth:`moving`) are drawn over a saved background.

    Parameters
    ----------
    figsize : tuple of float
        Inches.
    dpi : int
        Dots per inch.
    """

    def __init__(self, figsize: tuple[float, float], dpi: int = 100) -> None:
        super().__init__(figsize, dpi)
        self._moving: list[Artist] = []
        self._background: Any = None
        self._key: tuple[Any, ...] | None = None

    def moving(self, *artists: Artist) -> None:
        """Register ``artists`` as redrawn on every render (they are left out of the background)."""
        for a in artists:
            a.set_animated(True)
            self._moving.append(a)

    def _static_key(self) -> tuple[Any, ...]:
        """What the background shows: each axis' limits, scales and (unless it moves) title."""
        return tuple((ax.get_xlim(), ax.get_ylim(), ax.get_xscale(), ax.get_yscale(),
                      None if ax.title in self._moving else ax.get_title()) for ax in self.fig.axes)

    def render(self) -> None:
        """Draw the moving artists over the background (drawn again when the axes changed) and show the figure."""
        if not self._frozen:
            self.fig.draw_without_rendering()
            self.fig.set_layout_engine("none")
            self._frozen = True
        canvas = self._canvas
        key = self._static_key()
        if key != self._key or self._background is None:
            canvas.draw()
            self._background = canvas.copy_from_bbox(self.fig.bbox)
            self._key = key
        else:
            canvas.restore_region(self._background)
        for a in self._moving:
            if a.get_visible():
                self.fig.draw_artist(a)
        rgba = Image.frombuffer("RGBA", canvas.get_width_height(), canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
        buf = io.BytesIO()
        rgba.save(buf, format="png", compress_level=1)
        self.image.value = buf.getvalue()
