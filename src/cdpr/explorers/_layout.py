"""The explorers' shared layout: number inputs, headed input groups, a results table and a fast figure.

Every explorer looks the same: a title; on the left the inputs, grouped
under headings, each number a long slider paired with a typed-in value
box; then the results table and the figure side by side. The three columns
fit a 1280 × 800 window and wrap under each other in a narrower page (the
book's text column). An input typed out of its range leaves the value as it
was and says so under the box; a ValueError from the package shows as a
message in place of the results, never as a traceback.
"""

from __future__ import annotations

import contextlib
import html
import io
import math
from collections.abc import Iterator, Sequence
from typing import Any

import ipywidgets as widgets
import traitlets
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from PIL import Image

__all__ = [
    "css_class", "NumberInput", "heading", "choice", "number_row", "error_box", "FigureView", "Explorer"
]

_LABEL_WIDTH = "150px"  # room for the longest label with its unit
_SLIDER_WIDTH = "330px"  # the label + a 180 px track: long enough to aim with
_TEXT_WIDTH = "72px"
_INPUT_COLUMN = {"flex": "0 0 auto", "width": "410px", "margin": "0 12px 0 0"}
_TABLE_COLUMN = {"flex": "0 0 auto", "width": "280px", "margin": "0 12px 0 0"}
_FIGURE_COLUMN = {"flex": "1 1 480px", "min_width": "320px", "max_width": "640px"}
_IMAGE_LAYOUT = {"width": "100%", "height": "auto", "object_fit": "contain"}
# Compact rows (ipywidgets' own size variables, scoped to the explorers) so that the inputs fit 800 px.
_CSS = """<style>
.cdpr-explorer {--jp-widgets-inline-height: 24px; --jp-widgets-inline-margin: 2px; --jp-widgets-margin: 1px;
                --jp-widgets-font-size: 12px; font-size: 12px; line-height: 1.3;}
.cdpr-explorer h3 {font-size: 16px; margin: 0 0 2px 0;}
.cdpr-explorer .cdpr-heading {font-weight: bold; margin: 6px 0 1px 0; border-bottom: 1px solid #ccc;
                              line-height: 1.4;}
.cdpr-explorer .cdpr-input-message {color: #a00; margin: 0 0 2px 150px; line-height: 1.2;}
.cdpr-explorer table.cdpr-results {border-collapse: collapse;}
.cdpr-explorer table.cdpr-results td {padding: 1px 6px 1px 0; line-height: 1.25; vertical-align: top;}
.cdpr-explorer .cdpr-output p, .cdpr-explorer .cdpr-key {margin: 4px 0; line-height: 1.3; font-size: 11px;}
.cdpr-explorer .cdpr-error {color: #a00;}
.cdpr-explorer .cdpr-warning {color: #a00; font-weight: bold;}
.cdpr-explorer .cdpr-stale {opacity: 0.35;}
</style>"""


def css_class(name: str) -> str:
    """The CSS class of a control or number: ``cdpr-`` + ``name`` with dashes for underscores."""
    return "cdpr-" + name.replace("_", "-")


class NumberInput(widgets.VBox):
    """A labelled slider and a typed-in value box showing one number.

    :attr:`value` follows both. A typed value outside ``[lo, hi]`` is not
    taken: the value stays, the box shows what was typed and a message says
    the allowed range.

    Parameters
    ----------
    label : str
        With its unit, e.g. "Payload (kg)".
    lo, hi, step : float
        Range and slider step.
    value : float
    name : str
        Gives the CSS class (:func:`css_class`) tests find the input by.
    """

    value = traitlets.Float()

    def __init__(self, label: str, lo: float, hi: float, step: float, value: float, name: str):
        self.label = label
        self.slider = widgets.FloatSlider(value=value, min=lo, max=hi, step=step, description=label,
                                          readout=False, continuous_update=False,
                                          style={"description_width": _LABEL_WIDTH},
                                          layout={"width": _SLIDER_WIDTH})
        self.text = widgets.FloatText(value=value, step=step, layout={"width": _TEXT_WIDTH})
        self.text.add_class("cdpr-value")
        self.message = widgets.HTML(layout={"display": "none"})
        self.message.add_class("cdpr-input-message")
        super().__init__([widgets.HBox([self.slider, self.text]), self.message])
        self.add_class(css_class(name))
        self.value = self.slider.value
        traitlets.link((self.slider, "value"), (self, "value"))
        self.observe(self._show_value, names="value")
        self.text.observe(self._typed, names="value")

    @property
    def bounds(self) -> tuple[float, float]:
        """The allowed range ``(lo, hi)``."""
        return self.slider.min, self.slider.max

    def _show_value(self, change: dict[str, Any]) -> None:
        self._say("")
        if self.text.value != change["new"]:
            self.text.value = change["new"]

    def _typed(self, change: dict[str, Any]) -> None:
        v, (lo, hi) = change["new"], self.bounds
        if v == self.value:
            return
        if not (math.isfinite(v) and lo <= v <= hi):
            self._say(f"{html.escape(self.label)} must be between {lo:g} and {hi:g}; {v:g} was not taken "
                      f"(still {self.value:g})")
            return
        self.value = v

    def _say(self, text: str) -> None:
        self.message.value = text
        self.message.layout.display = "block" if text else "none"


def heading(text: str) -> widgets.HTML:
    """The heading of a group of inputs."""
    return widgets.HTML(f"<div class='cdpr-heading'>{html.escape(text)}</div>")


def choice(kind: type[widgets.ToggleButtons] | type[widgets.Dropdown], options: Any, value: object, description: str,
           name: str, **kwargs: Any) -> widgets.ToggleButtons | widgets.Dropdown:
    """A ToggleButtons or Dropdown (``kind``) with the inputs' label width and a CSS class."""
    style = {"description_width": _LABEL_WIDTH}
    if kind is widgets.ToggleButtons:
        style["button_width"] = "auto"
    w = kind(options=options, value=value, description=description, style=style,
             layout={"width": _INPUT_COLUMN["width"]}, **kwargs)
    w.add_class(css_class(name))
    return w


def number_row(label: str, value: float, unit: str, name: str, digits: int = 4) -> str:
    """One results-table row; the number in ``<span class="cdpr-<name>" data-value="<repr>">``."""
    return (f"<tr><td>{label}</td><td style='text-align:right'><span class='{css_class(name)}' "
            f"data-value='{float(value)!r}'>{float(value):.{digits}g}</span></td><td>{unit}</td></tr>")


def error_box(what: str, err: Exception) -> str:
    """A package's ValueError as the message shown in place of the results."""
    return f"<div class='cdpr-error'><b>{html.escape(what)}:</b> {html.escape(str(err), quote=False)}</div>"


class FigureView:
    """A matplotlib figure rendered into an ``ipywidgets.Image`` (PNG) quickly.

    The constrained layout is solved on the first render only, then frozen
    (re-solving it costs more than the drawing); the Agg buffer goes to PNG
    through Pillow at low compression (cheaper than ``savefig``).
    """

    def __init__(self, figsize: tuple[float, float], dpi: int = 100) -> None:
        self.fig = Figure(figsize=figsize, dpi=dpi, layout="constrained")
        self._canvas = FigureCanvasAgg(self.fig)
        self._frozen = False
        self.image = widgets.Image(format="png", layout=_IMAGE_LAYOUT)
        self.image.add_class("cdpr-figure")

    def render(self) -> None:
        """Draw the figure and show it."""
        if not self._frozen:
            self.fig.draw_without_rendering()
            self.fig.set_layout_engine("none")
            self._frozen = True
        self._canvas.draw()
        rgba = Image.frombuffer("RGBA", self._canvas.get_width_height(), self._canvas.buffer_rgba(),
                                "raw", "RGBA", 0, 1)
        buf = io.BytesIO()
        rgba.save(buf, format="png", compress_level=1)
        self.image.value = buf.getvalue()


class Explorer(widgets.VBox):
    """Base of the explorers: inputs, results and figure in three columns; compute, then redraw.

    A subclass builds its inputs, calls :meth:`_build`, and implements
    :meth:`compute` (the package's numbers for the current inputs; may raise
    ValueError), :meth:`rows` (the results table of a computed result) and
    :meth:`redraw` (the figure of a computed result).

    Attributes
    ----------
    title : str
        The explorer's heading.
    key : str
        The figure's legend (HTML).
    output : ipywidgets.HTML
        The results table, or a ``<div class="cdpr-error">`` message.
    result : object or None
        The last computed result; None while the inputs give an error.
    error : str
        The last error message ('' when the inputs are fine).
    numbers : dict
        Name → the number shown in the table (its CSS class is ``cdpr-<name>``).
    """

    what_fails = "Cannot compute this"

    def _build(self, title: str, groups: list, figure: FigureView, key: str, *,
               above_output: Sequence[widgets.Widget] = (), above_figure: Sequence[widgets.Widget] = ()) -> None:
        """Lay out the title, the input ``groups`` ([(heading, [widgets])]), the results and the figure
        (``above_output`` and ``above_figure``: widgets shown at the top of those two columns)."""
        self.title, self.key = title, key
        self.figure = figure
        self.output = widgets.HTML()
        self.output.add_class("cdpr-output")
        self.result = None
        self.error = ""
        self.numbers: dict[str, float] = {}
        self._holding = False
        inputs = [w for head, items in groups for w in (heading(head), *items)]
        columns = widgets.HBox([
            widgets.VBox(inputs, layout=_INPUT_COLUMN),
            widgets.VBox([*above_output, self.output], layout=_TABLE_COLUMN),
            widgets.VBox([*above_figure, figure.image, widgets.HTML(f"<p class='cdpr-key'>{key}</p>")],
                         layout=_FIGURE_COLUMN),
        ], layout={"flex_flow": "row wrap", "align_items": "flex-start"})
        super().__init__([widgets.HTML(f"{_CSS}<h3>{html.escape(title)}</h3>"), columns])
        self.add_class("cdpr-explorer")

    def watch(self, *controls: widgets.Widget) -> None:
        """Recompute whenever one of ``controls`` changes value."""
        for w in controls:
            w.observe(self._on_change, names="value")

    def _on_change(self, _change: dict[str, Any] | None = None) -> None:
        if not self._holding:
            self.update()

    @contextlib.contextmanager
    def hold_updates(self) -> Iterator[None]:
        """A context in which control changes do not recompute (to set several controls at once)."""
        self._holding = True
        try:
            yield
        finally:
            self._holding = False

    def compute(self) -> Any:  # pragma: no cover - abstract
        raise NotImplementedError

    def rows(self, result: Any) -> list[tuple[str, float, str, str]]:  # pragma: no cover - abstract
        """(label, value, unit, name) of each number shown.

        Parameters
        ----------
        result : object
            What :meth:`compute` returned.
        """
        raise NotImplementedError

    def redraw(self, result: Any) -> None:  # pragma: no cover - abstract
        raise NotImplementedError

    def notes(self, result: Any) -> str:
        """HTML under the table (verdicts, context); none by default.

        Parameters
        ----------
        result : object
            What :meth:`compute` returned.
        """
        return ""

    def update(self, draw: bool = True) -> None:
        """Recompute and show the numbers (and redraw the figure when ``draw``)."""
        try:
            result = self.compute()
        except (ValueError, TypeError) as err:  # a bad input is a message, never a traceback
            self.result, self.error, self.numbers = None, str(err), {}
            self.output.value = error_box(self.what_fails, err)
            return
        rows = self.rows(result)
        self.result, self.error = result, ""
        self.numbers = {name: float(value) for _, value, _, name in rows}
        table = "".join(number_row(*row) for row in rows)
        self.output.value = f"<table class='cdpr-results'>{table}</table>{self.notes(result)}"
        if draw:
            self.redraw(result)
            self.figure.render()
