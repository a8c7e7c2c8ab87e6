"""The explorers' shared layout: number inputs, headed input groups, a results table and a fast figure.

Every explorer looks the same: a title; on the left the inputs, grouped
under headings, each number a long slider paired with a typed-in value
box; then the results table and the figure side by side. The three columns
fit a 1280 × 800 window and wrap under each other in a narrower page (the
book's text column). An input typed out of its range leaves the value as it
was and says so under the box; a ValueError from the package shows as a
message, never as a traceback.

A result on screen is the result of what the inputs now say. While the inputs
give an error (the package's ValueError, or a value typed out of range), the
last figure and table stay on screen greyed (CSS class ``cdpr-stale``) under a
banner "Not updated: <reason>" (``cdpr-stale-banner``); the mark and the
banner go as soon as their cause does. :class:`Explorer` does this for every
subclass: :meth:`Explorer.update` marks the result stale on an error, and
:meth:`Explorer.mark_stale` / :meth:`Explorer.clear_stale` let a subclass add
a reason of its own (an upload refused, say). The package's messages name its
parameters; :meth:`Explorer.say` rewrites each parameter's name as the field's
label on screen (:attr:`Explorer.labels`, built from the inputs).
"""

from __future__ import annotations

import asyncio
import contextlib
import html
import io
import math
import re
from collections.abc import Callable, Iterator, Sequence
from typing import Any, ClassVar

import ipywidgets as widgets
import traitlets
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from PIL import Image

__all__ = [
    "css_class", "InputError", "NumberInput", "heading", "choice", "number_row", "error_box", "user_words",
    "data_artists", "colorbar_mappables", "colorbar_axes", "keep_steady", "steady_autoscale", "steady_limits",
    "FigureView", "Explorer"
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
.cdpr-explorer .cdpr-stale {opacity: 0.35; filter: grayscale(100%);}
.cdpr-explorer .cdpr-stale a {pointer-events: none;}
.cdpr-explorer .cdpr-clickable {cursor: crosshair;}
.cdpr-explorer .cdpr-stale-banner {background: #fff3cd; border: 1px solid #d9a400; padding: 3px 5px; margin: 0 0 4px 0;}
</style>"""
#: How long a change that came from the page waits for newer ones before the explorer recomputes (s).
COALESCE_S = 0.01


class InputError(ValueError):
    """An explorer's own message, already in the user's words: :meth:`Explorer.say` shows it as it is."""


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
    #: The message of a typed value that was not taken ('' when the box shows the value).
    rejected = traitlets.Unicode("")

    def __init__(self, label: str, lo: float, hi: float, step: float, value: float, name: str):
        self.label, self.name = label, name
        unit = re.search(r"\(([^()]*)\)\s*$", label)
        self.unit = f" {unit.group(1)}" if unit else ""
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
        if v == self.value:  # the box shows the value again: no message
            self._say("")
            return
        if not (math.isfinite(v) and lo <= v <= hi):
            u = self.unit
            self._say(f"{self.label} must be between {lo:g} and {hi:g}{u}; {v:g}{u} was not taken (still "
                      f"{self.value:g}{u}): type a value in that range")
            return
        self.value = v

    def _say(self, text: str) -> None:
        self.message.value = html.escape(text)
        self.message.layout.display = "block" if text else "none"
        self.rejected = text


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
    w.cdpr_name = name
    return w


def number_row(label: str, value: float, unit: str, name: str, digits: int = 4) -> str:
    """One results-table row; the number in ``<span class="cdpr-<name>" data-value="<repr>">``."""
    return (f"<tr><td>{label}</td><td style='text-align:right'><span class='{css_class(name)}' "
            f"data-value='{float(value)!r}'>{float(value):.{digits}g}</span></td><td>{unit}</td></tr>")


def error_box(what: str, err: Exception | str) -> str:
    """A package's ValueError (or a message) as the message shown in place of the results."""
    return f"<div class='cdpr-error'><b>{html.escape(what)}:</b> {html.escape(str(err), quote=False)}</div>"


def user_words(message: str, words: dict[str, str]) -> str:
    """``message`` with each parameter name of ``words`` (a whole word) replaced, and long decimals shortened.

    Parameters
    ----------
    message : str
        A package's message, e.g. "y_final must be in [0, 0.62] (m), got 0.7000000000000001".
    words : dict
        Parameter name → what the user reads instead, e.g. ``{"y_final": "'Y final (m)'"}``.

    Returns
    -------
    str
        E.g. "'Y final (m)' must be in [0, 0.62] (m), got 0.7".
    """
    text = re.sub(r"-?\d+\.\d{7,}(?:e[-+]?\d+)?", lambda m: f"{float(m.group(0)):.6g}", message)
    if not words:
        return text
    names = sorted(words, key=len, reverse=True)
    pattern = re.compile(r"(?<![\w'])(" + "|".join(re.escape(n) for n in names) + r")(?![\w'])")
    return pattern.sub(lambda m: words[m.group(1)], text)


def data_artists(ax: Any) -> list:
    """What an explorer's redraw changes in one axes: lines, images, collections, patches, texts, legend (not the
    title: the axes place it when they draw, so it belongs to the background, redrawn when it changes)."""
    artists = [*ax.lines, *ax.images, *ax.collections, *ax.patches, *ax.texts]
    if ax.get_legend() is not None:
        artists.append(ax.get_legend())
    return sorted(artists, key=lambda a: a.get_zorder())


def colorbar_mappables(fig: Figure) -> list:
    """The images and collections of ``fig`` that have a colour bar."""
    return [m for ax in fig.axes for m in (*ax.images, *ax.collections) if getattr(m, "colorbar", None) is not None]


def colorbar_axes(fig: Figure) -> list:
    """The axes of the colour bars in ``fig`` (they follow their mappable's limits)."""
    return [m.colorbar.ax for m in colorbar_mappables(fig)]


def keep_steady(before: tuple[float, float], after: tuple[float, float], keep: float = 0.5,
                headroom: float = 0.2) -> tuple[float, float]:
    """``before`` while ``after`` fits inside it and spans at least ``keep`` of it; otherwise ``after``, each end
    that went beyond ``before`` pushed out by ``headroom`` of its span (so the next small step still fits).

    Limits (of an axis, of a colour scale) that do not jump at every change are easier to compare, and they let
    :class:`FigureView` blit.

    Parameters
    ----------
    before, after : (float, float)
        The limits shown, and the limits the new data ask for.
    keep : float
        The least share of ``before`` that ``after`` must span to keep ``before``.
    headroom : float
        The share of ``after``'s span added beyond an end that outgrew ``before``.
    """
    lo, hi = before
    if lo <= after[0] and after[1] <= hi and (after[1] - after[0]) >= keep * (hi - lo):
        return float(lo), float(hi)
    room = headroom * (after[1] - after[0])
    return float(after[0] - room if after[0] < lo else after[0]), float(after[1] + room if after[1] > hi else after[1])


def steady_autoscale(ax: Any, keep: float = 0.5, headroom: float = 0.2) -> None:
    """Autoscale ``ax`` to its data, each axis keeping its limits as :func:`keep_steady` says."""
    old = ax.get_xlim(), ax.get_ylim()
    ax.relim()
    ax.autoscale_view()
    steady_limits(ax, old, keep, headroom)


def steady_limits(ax: Any, before: tuple, keep: float = 0.5, headroom: float = 0.2) -> None:
    """Put back ``ax``'s limits ``before`` ((xlim, ylim), taken before an update) where :func:`keep_steady` says.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    before : ((float, float), (float, float))
        The x and y limits before the update set new ones.
    keep, headroom : float
        As for :func:`keep_steady`.
    """
    ax.set_xlim(*keep_steady(before[0], ax.get_xlim(), keep, headroom))
    ax.set_ylim(*keep_steady(before[1], ax.get_ylim(), keep, headroom))


class FigureView:
    """A matplotlib figure rendered into an ``ipywidgets.Image`` (PNG) quickly, by blitting.

    The constrained layout is solved on the first render only, then frozen
    (re-solving it costs more than the drawing). The background (axes, ticks,
    labels, titles, colour bars) is drawn once per set of axes limits, scales,
    titles and colour limits; each render restores it and draws on it only the
    data artists (:func:`data_artists`). A heading that changes with the data
    is a text artist, drawn like the data, not a title. The Agg buffer goes to PNG
    through Pillow as RGB at low compression (cheaper than ``savefig``). The book's
    static views (:mod:`cdpr.explorers.static`) take each state's picture
    from the same blit (:meth:`snapshot`).

    Attributes
    ----------
    fig : matplotlib.figure.Figure
    image : ipywidgets.Image
        The figure as shown (CSS class ``cdpr-figure``).
    full_draws : int
        How many renders drew the background anew (the others blitted).
    """

    def __init__(self, figsize: tuple[float, float], dpi: int = 100) -> None:
        self.fig = Figure(figsize=figsize, dpi=dpi, layout="constrained")
        self._canvas = FigureCanvasAgg(self.fig)
        self._frozen = False
        self._background: Any = None
        self._signature: tuple = ()
        self.full_draws = 0
        self._events: Any = None
        self._callback: Callable[[Any, float, float], None] | None = None
        self.image = widgets.Image(format="png", layout=_IMAGE_LAYOUT)
        self.image.add_class("cdpr-figure")

    def _plot_axes(self) -> list:
        bars = colorbar_axes(self.fig)
        return [ax for ax in self.fig.axes if ax not in bars]

    def _limits(self) -> tuple:
        axes = tuple((ax.get_xlim(), ax.get_ylim(), ax.get_xscale(), ax.get_yscale(), ax.get_title())
                     for ax in self._plot_axes())
        return axes + tuple(m.get_clim() for m in colorbar_mappables(self.fig))

    def _draw_background(self) -> None:
        artists = [a for ax in self._plot_axes() for a in data_artists(ax)]
        shown = [a.get_visible() for a in artists]
        for a in artists:
            a.set_visible(False)
        self._canvas.draw()
        self._background = self._canvas.copy_from_bbox(self.fig.bbox)
        for a, v in zip(artists, shown, strict=True):
            a.set_visible(v)
        self.full_draws += 1

    def freeze_layout(self) -> None:
        """Solve the constrained layout for the axes as they are now and keep it (the first render does this)."""
        self.fig.set_layout_engine("constrained")
        self.fig.draw_without_rendering()
        self.fig.set_layout_engine("none")
        self._frozen = True

    def snapshot(self) -> Image.Image:
        """The figure as it is now (RGBA): the data artists blitted over the background."""
        if not self._frozen:
            self.freeze_layout()
        signature = self._limits()
        if self._background is None or signature != self._signature:
            self._draw_background()
            self._signature = signature
        self._canvas.restore_region(self._background)
        for ax in self._plot_axes():
            for a in data_artists(ax):
                ax.draw_artist(a)
        return Image.frombuffer("RGBA", self._canvas.get_width_height(), self._canvas.buffer_rgba(), "raw",
                                "RGBA", 0, 1)

    def render(self) -> None:
        """Draw the figure and show it."""
        buf = io.BytesIO()
        self.snapshot().convert("RGB").save(buf, format="png", compress_level=1)  # opaque: RGB encodes 2-3× faster
        self.image.value = buf.getvalue()

    def locate(self, px: float, py: float) -> tuple[Any, float, float] | None:
        """The axes under image pixel (``px``, ``py``) (from the top left) and the data coordinates there.

        Parameters
        ----------
        px, py : float
            A pixel of the rendered image, x to the right and y down from its top left corner.

        Returns
        -------
        (Axes, float, float) or None
            None outside every axes (colour bars excluded).
        """
        height = self._canvas.get_width_height()[1]
        x, y = float(px), height - float(py)  # matplotlib's display coordinates run up from the bottom
        bars = colorbar_axes(self.fig)
        for ax in self.fig.axes:
            if ax not in bars and ax.bbox.contains(x, y):
                xd, yd = ax.transData.inverted().transform((x, y))
                return ax, float(xd), float(yd)
        return None

    def on_click(self, callback: Callable[[Any, float, float], None]) -> None:
        """Call ``callback(axes, x, y)`` (data coordinates) when the figure is clicked in an axes (ipyevents).

        Parameters
        ----------
        callback : callable
            Gets the axes clicked and the data coordinates of the click.
        """
        from ipyevents import Event

        self._callback = callback
        self._events = Event(source=self.image, watched_events=["click"])
        self._events.on_dom_event(lambda event: self.click(event["dataX"], event["dataY"]))
        self.image.add_class("cdpr-clickable")

    def click(self, px: float, py: float) -> None:
        """A click at image pixel (``px``, ``py``) (from the top left): the click callback gets its axes and data.

        Parameters
        ----------
        px, py : float
            As ipyevents gives them for an Image (``dataX``, ``dataY``: pixels of the image itself).
        """
        hit = self.locate(px, py)
        if hit is not None and self._callback is not None:
            self._callback(*hit)


def _page_loop() -> asyncio.AbstractEventLoop | None:
    """The kernel's event loop while it handles a widget message from the page; None otherwise.

    A change the page sent is coalesced with the ones queued behind it; a change made by code (a notebook
    cell, a test) recomputes at once, so the code reads the new numbers on its next line.
    """
    try:
        loop = asyncio.get_running_loop()
        from ipykernel.kernelbase import Kernel
    except (RuntimeError, ImportError):
        return None
    if not Kernel.initialized():
        return None
    parent = Kernel.instance().get_parent()
    return loop if parent.get("header", {}).get("msg_type") == "comm_msg" else None


class Explorer(widgets.VBox):
    """Base of the explorers: inputs, results and figure in three columns; compute, then redraw.

    A subclass builds its inputs, calls :meth:`_build`, and implements
    :meth:`compute` (the package's numbers for the current inputs; may raise
    ValueError), :meth:`rows` (the results table of a computed result) and
    :meth:`redraw` (the figure of a computed result: it sets the data of the
    figure's artists, it computes nothing).

    What the inputs give is what is shown, or the shown result is marked
    stale: on an error :meth:`update` greys the last table and figure (CSS
    class ``cdpr-stale``) under a banner "Not updated: <reason>"
    (``cdpr-stale-banner``), and the next successful update removes both. A
    value typed out of range in a :class:`NumberInput` marks the result stale
    until the box shows a taken value again. A subclass marks a reason of its
    own with :meth:`mark_stale` (e.g. ``self.mark_stale("the file was not
    loaded: …", "upload")``) and removes it with :meth:`clear_stale`; side
    messages registered with :meth:`transient` are emptied at every change of
    an input. Messages pass through :meth:`say`, which names each parameter by
    its field's label (``labels``).

    Changes sent by the page are coalesced (:data:`COALESCE_S`): the
    explorer recomputes once, for the latest values, however many changes
    queued while it was busy.

    Attributes
    ----------
    title, notebook, purpose, chapter, page : str
        Set by each subclass (the app's index, ``cdpr.explorers.where.index_html``, lists them): the explorer's
        heading; its notebook in ``app/`` (served at ``/voila/render/<notebook>``); what it is for, one line;
        the chapter's number and title in the book; the chapter's page in the built book, relative to its root.
    key : str
        The figure's legend (HTML).
    output : ipywidgets.HTML
        The results table, or the banner over the last table greyed.
    result : object or None
        The last computed result; None while the inputs give an error.
    error : str
        The last error message, in the user's words ('' when the inputs are fine).
    stale : dict
        Source → reason of every cause that keeps the shown result from being the inputs' (empty when it is).
    labels : dict
        Parameter name (as the package's messages name it) → the field's label on screen.
    numbers : dict
        Name → the number shown in the table (its CSS class is ``cdpr-<name>``).
    """

    title: ClassVar[str] = ""
    notebook: ClassVar[str] = ""
    purpose: ClassVar[str] = ""
    chapter: ClassVar[str] = ""
    page: ClassVar[str] = ""
    what_fails = "Cannot compute this"
    #: Parameter name → a phrase for it, where it is no single field's label (e.g. a point of two fields).
    phrases: ClassVar[dict[str, str]] = {}
    #: Parameter name → what to do, added to a message that starts with that parameter.
    hints: ClassVar[dict[str, str]] = {}

    def _build(self, groups: list, figure: FigureView, key: str,
               extras: tuple[widgets.Widget, ...] = (), *, above_output: Sequence[widgets.Widget] = (),
               above_figure: Sequence[widgets.Widget] = ()) -> None:
        """Lay out the title, the input ``groups`` ([(heading, [widgets])]), the results and the figure.

        ``extras`` go under the results (e.g. a download link); they are greyed with the result when it is stale.
        ``above_output`` and ``above_figure``: widgets shown at the top of those two columns.
        """
        self.key = key
        self.figure = figure
        self.output = widgets.HTML()
        self.output.add_class("cdpr-output")
        self.result = None
        self.error = ""
        self.stale: dict[str, str] = {}
        self.numbers: dict[str, float] = {}
        self._table = ""
        self._holding = False
        self._pending = False
        self._transient: list[widgets.HTML] = []
        self._extras = extras
        inputs = [w for head, items in groups for w in (heading(head), *items)]
        self.labels = {**{w.name: w.label for w in inputs if isinstance(w, NumberInput)},
                       **{w.cdpr_name: w.description for w in inputs if hasattr(w, "cdpr_name")},
                       **getattr(self, "labels", {})}  # a subclass may add labels before _build
        for w in inputs:
            if isinstance(w, NumberInput):
                w.observe(self._on_rejected, names="rejected")
        columns = widgets.HBox([
            widgets.VBox(inputs, layout=_INPUT_COLUMN),
            widgets.VBox([*above_output, self.output, *extras], layout=_TABLE_COLUMN),
            widgets.VBox([*above_figure, figure.image, widgets.HTML(f"<p class='cdpr-key'>{key}</p>")],
                         layout=_FIGURE_COLUMN),
        ], layout={"flex_flow": "row wrap", "align_items": "flex-start"})
        super().__init__([widgets.HTML(f"{_CSS}<h3>{html.escape(self.title)}</h3>"), columns])
        self.add_class("cdpr-explorer")

    def watch(self, *controls: widgets.Widget) -> None:
        """Recompute whenever one of ``controls`` changes value."""
        for w in controls:
            w.observe(self._on_change, names="value")

    def transient(self, *messages: widgets.HTML) -> None:
        """Empty each of ``messages`` (side messages, e.g. of a button) whenever a watched input changes."""
        self._transient += messages

    def _on_change(self, _change: dict[str, Any] | None = None) -> None:
        if self._holding:
            return
        for w in self._transient:
            w.value = ""
        loop = _page_loop()
        if loop is None:
            self.update()
        elif not self._pending:  # the update already waiting will read the newest values
            self._pending = True
            loop.call_later(COALESCE_S, self._run_pending)

    def _run_pending(self) -> None:
        self._pending = False
        self.update()

    def _on_rejected(self, change: dict[str, Any]) -> None:
        if change["new"]:
            self.mark_stale(change["new"], change["owner"].name)
        else:
            self.clear_stale(change["owner"].name)

    @contextlib.contextmanager
    def hold_updates(self) -> Iterator[None]:
        """A context in which control changes do not recompute (to set several controls at once)."""
        self._holding = True
        try:
            yield
        finally:
            self._holding = False

    def say(self, err: Exception | str) -> str:
        """``err``'s message in the user's words: each parameter named by its field's label (``labels``).

        Parameters
        ----------
        err : Exception or str
            A package's ValueError, or a message.
        """
        text = str(err)
        if isinstance(err, InputError):
            return text
        first = re.match(r"\w+", text)
        hint = self.hints.get(first.group(0), "") if first else ""
        words = {**{name: f"'{label}'" for name, label in self.labels.items()}, **self.phrases}
        said = user_words(text, words)
        return f"{said}; {hint}" if hint else said

    def mark_stale(self, reason: str, source: str = "inputs") -> None:
        """Grey the shown table and figure under a banner "Not updated: ``reason``", until :meth:`clear_stale`.

        Parameters
        ----------
        reason : str
            What keeps the result from being the inputs' (plain text), in the user's words.
        source : str
            The cause's name: a later mark from the same source replaces this one.
        """
        self.stale[source] = reason
        self._show_state()

    def clear_stale(self, source: str = "inputs") -> None:
        """Remove the stale mark of ``source`` (the result is shown plain when no mark is left).

        Parameters
        ----------
        source : str
            As given to :meth:`mark_stale`.
        """
        if self.stale.pop(source, None) is not None:
            self._show_state()

    @property
    def banner(self) -> str:
        """The banner over a stale result (HTML; '' when the result is the inputs')."""
        if not self.stale:
            return ""
        lines = "".join(f"<div>{html.escape(reason, quote=False)}</div>" for reason in self.stale.values())
        return f"<div class='cdpr-error cdpr-stale-banner'><b>Not updated:</b>{lines}</div>"

    def _show_state(self) -> None:
        if self.stale:
            self.output.value = f"{self.banner}<div class='cdpr-stale'>{self._table}</div>"
            for w in (self.figure.image, *self._extras):
                w.add_class("cdpr-stale")
        else:
            self.output.value = self._table
            for w in (self.figure.image, *self._extras):
                w.remove_class("cdpr-stale")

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

    def shown(self, result: Any) -> None:
        """After a successful update with its figure: update what else shows ``result`` (none by default).

        Parameters
        ----------
        result : object
            What :meth:`compute` returned.
        """

    def update(self, draw: bool = True) -> None:
        """Recompute and show the numbers (and redraw the figure when ``draw``); on an error mark them stale."""
        try:
            result = self.compute()
        except (ValueError, TypeError) as err:  # a bad input is a message, never a traceback
            self.result, self.error, self.numbers = None, self.say(err), {}
            self.mark_stale(f"{self.what_fails}: {self.error}", "compute")
            return
        rows = self.rows(result)
        self.result, self.error = result, ""
        self.numbers = {name: float(value) for _, value, _, name in rows}
        table = "".join(number_row(*row) for row in rows)
        self._table = f"<table class='cdpr-results'>{table}</table>{self.notes(result)}"
        if draw:
            self.redraw(result)
            self.figure.render()
            self.shown(result)
        self.stale.pop("compute", None)
        self._show_state()
