"""The explorers in the rendered book: a few live knobs over states precomputed at build time, no kernel.

A chapter's explorer needs a kernel to recompute. In the book, :func:`book_view`
runs the explorer itself (its ``compute``, ``rows``, ``notes`` and ``redraw``)
for every combination of one or two knobs' values and writes one
self-contained HTML block: an ``<input type=range>`` (or a ``<select>``) per
knob, each state's results table and figure (WebP) as JSON, and a few lines of
JavaScript that swap them when a knob moves. Nothing is interpolated in the
page and nothing is requested from anywhere: the page works from ``file://``.

The figures of a view share their axes' limits and colour scales (the union
over its states), so that one state compares with the next; the explorer's own ``FigureView``
draws the background (axes, ticks, labels) once and blits each state's
artists and colour bars onto it, which keeps the precomputation to a fraction
of a full draw per state.

The explorers' widgets are built with comms that reach no frontend, so a
notebook that shows a view stores no widget state and its page loads no
widget code.
"""

from __future__ import annotations

import base64
import contextlib
import gzip
import html
import io
import itertools
import json
import time
import uuid
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any

import comm
import numpy as np

import cdpr

from ._layout import _CSS, Explorer, colorbar_axes, colorbar_mappables

__all__ = ["book_view"]

_WEBP_QUALITY = 70
_DPI = 80
_MOVES_DPI = 68  # the tallest figure: three panels


@dataclass(frozen=True)
class _Knob:
    """One control made live in the book, over a fixed list of values.

    Parameters
    ----------
    name : str
        Identifies the knob in the page (``data-knob="<name>"``).
    label : str
        With its unit, e.g. "Payload (kg)".
    values : sequence of float or str
        The values the page offers, in order; a float knob becomes a range slider, a str knob a list.
    apply : callable
        ``apply(explorer, value)`` sets the explorer's controls for ``value``.
    """

    name: str
    label: str
    values: tuple
    apply: Callable[[Explorer, object], None]

    @property
    def continuous(self) -> bool:
        """Whether the knob is a number (a slider); otherwise a choice."""
        return not isinstance(self.values[0], str)

    def text(self, value: object) -> str:
        """How the page shows ``value``.

        Parameters
        ----------
        value : float or str
            One of the knob's ``values``.
        """
        return f"{value:.4g}" if self.continuous else str(value)


@dataclass(frozen=True, repr=False)
class _StaticView:
    """An explorer's live knobs with every state precomputed; displays as a self-contained HTML block.

    Attributes
    ----------
    title : str
    knobs : tuple of _Knob
    values : tuple of tuple
        Each state's knobs' values: one state per combination of the knobs' values, the last knob varying fastest.
    numbers : tuple of dict
        Each state's explorer ``numbers`` (empty on an error).
    errors : tuple of str
        Each state's message when the package rejected its values ('' otherwise).
    tables : tuple of str
        Each state's results table and notes (HTML), as the explorer shows them.
    image_index : tuple of (int or None)
        Each state's figure, an index in ``images`` (None on an error).
    images : tuple of bytes
        The distinct figures (WebP).
    start : tuple of int
        Each knob's index of the state shown first.
    key : str
        The figure's legend (HTML).
    fixed : str
        What the other inputs are held at (HTML).
    seconds : float
        The precomputation's wall time (s).
    """

    title: str
    knobs: tuple
    values: tuple
    numbers: tuple
    errors: tuple
    tables: tuple
    image_index: tuple
    images: tuple
    start: tuple
    key: str
    fixed: str
    seconds: float

    def state(self, *values: object) -> int:
        """The index (in ``values``, ``numbers``, ...) of the state of the knobs' ``values`` (each one of its
        knob's values).

        Parameters
        ----------
        *values : float or str
            One per knob, in order.
        """
        if len(values) != len(self.knobs):
            raise TypeError(f"state() takes one value per knob ({len(self.knobs)}), got {len(values)}")
        index = [_index(k, v) for k, v in zip(self.knobs, values, strict=True)]
        return _flat(index, self.knobs)

    @property
    def nbytes(self) -> int:
        """Size of the HTML block (bytes, UTF-8)."""
        return len(self.html().encode("utf-8"))

    def html(self) -> str:
        """The block: knobs, results, figure, the states as JSON and the script that swaps them."""
        uid = f"cdpr-static-{uuid.uuid4().hex[:12]}"
        first = _flat(self.start, self.knobs)
        knobs = "".join(_knob_html(k, i) for k, i in zip(self.knobs, self.start, strict=True))
        live = ", ".join(html.escape(k.label) for k in self.knobs)
        images = ["data:image/webp;base64," + base64.b64encode(b).decode("ascii") for b in self.images]
        tables = json.dumps({"knobs": [[k.text(v) for v in k.values] for k in self.knobs],
                             "values": [list(k.values) for k in self.knobs],
                             "states": [list(s) for s in zip(self.tables, self.image_index, strict=True)]},
                            ensure_ascii=False, separators=(",", ":"))
        packed = base64.b64encode(gzip.compress(tables.encode("utf-8"), mtime=0)).decode("ascii")
        image = self.image_index[first]
        src = "" if image is None else f" src='{images[image]}'"
        return (f"{_CSS}{_STATIC_CSS}<div id='{uid}' class='cdpr-explorer cdpr-static' "
                f"data-seconds='{self.seconds:.2f}' data-states='{len(self.values)}'>"
                f"<h3>{html.escape(self.title)}</h3>"
                f"<p class='cdpr-static-note'><b>Live on this page: {live}</b> ({len(self.values)} states "
                f"computed by the package when the book was built). {self.fixed} <code>make app</code> serves "
                "this explorer with all its inputs.</p>"
                f"<div class='cdpr-static-columns'><div class='cdpr-static-knobs'>{knobs}</div>"
                f"<div class='cdpr-static-results cdpr-output'>{self.tables[first]}</div>"
                f"<div class='cdpr-static-figure'><img class='cdpr-figure' alt='figure of the state shown'{src}>"
                f"<p class='cdpr-key'>{self.key}</p></div></div>"
                f"<script type='application/json' class='cdpr-static-images'>{json.dumps(images)}</script>"
                f"<script type='application/octet-stream' class='cdpr-static-states'>{packed}</script>"
                f"<script>{_SCRIPT.replace('ROOT_ID', uid)}</script></div>")

    def _repr_html_(self) -> str:
        return self.html()

    def __repr__(self) -> str:
        knobs = ", ".join(f"{k.name} ({len(k.values)} values)" for k in self.knobs)
        return (f"<StaticView {self.title!r}: {knobs}; {len(self.values)} states, {len(self.images)} figures, "
                f"precomputed in {self.seconds:.1f} s>")


_STATIC_CSS = """<style>
.cdpr-static .cdpr-static-note {font-size: 12px; margin: 2px 0 6px 0;}
.cdpr-static .cdpr-static-columns {display: flex; flex-flow: row wrap; align-items: flex-start; gap: 12px;}
.cdpr-static .cdpr-static-knobs {flex: 0 0 auto; width: 250px;}
.cdpr-static .cdpr-static-knobs label {display: block; margin: 0 0 8px 0; font-weight: bold;}
.cdpr-static .cdpr-static-knobs input[type=range] {width: 190px; vertical-align: middle;}
.cdpr-static .cdpr-static-knobs output {display: inline-block; min-width: 48px; font-weight: normal;}
.cdpr-static .cdpr-static-results {flex: 0 0 auto; width: 280px;}
.cdpr-static .cdpr-static-figure {flex: 1 1 420px; min-width: 300px; max-width: 640px;}
.cdpr-static img.cdpr-figure {width: 100%; height: auto;}
</style>"""

# Swaps the results and the figure when a knob moves: the state's index is the knobs' indices, last fastest. The
# tables come gzipped (DecompressionStream); until they are read the first state, written in the HTML, stays.
_SCRIPT = """(function () {
  var root = document.getElementById("ROOT_ID");
  var images = JSON.parse(root.querySelector("script.cdpr-static-images").textContent);
  var packed = atob(root.querySelector("script.cdpr-static-states").textContent.trim());
  var bytes = new Uint8Array(packed.length);
  for (var b = 0; b < packed.length; b++) bytes[b] = packed.charCodeAt(b);
  var inputs = Array.prototype.slice.call(root.querySelectorAll("[data-knob]"));
  var table = root.querySelector(".cdpr-static-results"), img = root.querySelector("img.cdpr-figure");
  var data = null;
  function show() {
    if (data === null) return;
    var flat = 0;
    inputs.forEach(function (input, k) {
      var i = Number(input.value);
      flat = flat * data.knobs[k].length + i;
      var out = root.querySelector("output[data-knob-value='" + input.dataset.knob + "']");
      if (out) { out.textContent = data.knobs[k][i]; out.dataset.value = JSON.stringify(data.values[k][i]); }
    });
    var state = data.states[flat];
    table.innerHTML = state[0];
    if (state[1] === null) { img.removeAttribute("src"); img.style.visibility = "hidden"; }
    else { img.src = images[state[1]]; img.style.visibility = "visible"; }
    root.dataset.state = String(flat);
  }
  inputs.forEach(function (input) { input.addEventListener("input", show); });
  var stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("gzip"));
  new Response(stream).text().then(function (text) {
    data = JSON.parse(text);
    show();
    root.dataset.ready = "true";
  });
})();"""


def _knob_html(knob: _Knob, start: int) -> str:
    label = html.escape(knob.label)
    if knob.continuous:
        control = (f"<input type='range' data-knob='{knob.name}' min='0' max='{len(knob.values) - 1}' step='1' "
                   f"value='{start}' aria-label='{label}'>")
    else:
        options = "".join(f"<option value='{i}'{' selected' if i == start else ''}>{html.escape(v)}</option>"
                          for i, v in enumerate(knob.values))
        control = f"<select data-knob='{knob.name}' aria-label='{label}'>{options}</select>"
    return (f"<label>{label}<br>{control} <output data-knob-value='{knob.name}' "
            f"data-value='{html.escape(json.dumps(knob.values[start]))}'>"
            f"{html.escape(knob.text(knob.values[start]))}</output></label>")


def _index(knob: _Knob, value: object) -> int:
    for i, v in enumerate(knob.values):
        if v == value:
            return i
    raise ValueError(f"{knob.name} must be one of {list(knob.values)}, got {value!r}")


def _flat(index: Sequence[int], knobs: Sequence[_Knob]) -> int:
    flat = 0
    for i, k in zip(index, knobs, strict=True):
        flat = flat * len(k.values) + i
    return flat


@contextlib.contextmanager
def _no_frontend() -> Iterator[None]:
    """Widgets built inside get comms that send nothing (no widget state reaches the notebook)."""
    create = comm.create_comm
    comm.create_comm = comm.DummyComm
    try:
        yield
    finally:
        comm.create_comm = create


# ------------------------------------------------------------- figures
def _common_limits(explorer: Explorer, results: list) -> list[tuple[Callable[..., Any], tuple[float, float]]]:
    """(setter, limits) of each plot axis and colour scale of the explorer's figure: the union of its limits over
    ``results``' redraws."""
    fig = explorer.figure.fig
    bars = colorbar_axes(fig)
    axes = [ax for ax in fig.axes if ax not in bars]
    kinds = [*((ax.get_xlim, ax.set_xlim) for ax in axes), *((ax.get_ylim, ax.set_ylim) for ax in axes),
             *((m.get_clim, m.set_clim) for m in colorbar_mappables(fig))]
    spans = [(np.inf, -np.inf)] * len(kinds)
    for r in results:
        explorer.redraw(r)
        spans = [(min(lo, get()[0]), max(hi, get()[1])) for (lo, hi), (get, _) in zip(spans, kinds, strict=True)]
    return [(put, span) for span, (_, put) in zip(spans, kinds, strict=True)]


def _frame(explorer: Explorer, result: Any, limits: list[tuple[Callable[..., Any], tuple[float, float]]]) -> bytes:
    """The figure of ``result`` (WebP) at the view's common ``limits``, blitted by the explorer's ``FigureView``
    over its one background."""
    explorer.redraw(result)
    for put, span in limits:  # the redraw sets limits of its own: the view keeps the common ones
        put(*span)
    buf = io.BytesIO()
    explorer.figure.snapshot().convert("RGB").save(buf, format="webp", quality=_WEBP_QUALITY, method=4)
    return buf.getvalue()


def _static_view(make: Callable[..., Explorer], knobs: Sequence[_Knob], start: Sequence, fixed: str = "",
                dpi: int = _DPI) -> _StaticView:
    """Precompute an explorer's states over the knobs' values.

    Parameters
    ----------
    make : callable
        Builds the explorer: ``make(dpi=dpi)`` (e.g. :class:`cdpr.explorers.SizingApp`).
    knobs : sequence of _Knob
        One or two; the view has one state per combination of their values.
    start : sequence
        Each knob's value shown first (one of its values).
    fixed : str
        What the other inputs are held at (HTML, shown above the knobs).
    dpi : int
        Resolution of the figures (dots per inch).

    Returns
    -------
    _StaticView
    """
    knobs = tuple(knobs)
    if not knobs:
        raise ValueError("_static_view needs at least one knob, got none")
    began = time.perf_counter()
    with _no_frontend():
        explorer = make(dpi=dpi)
    combos = list(itertools.product(*(k.values for k in knobs)))
    computed = []
    for values in combos:
        with explorer.hold_updates():
            for knob, v in zip(knobs, values, strict=True):
                knob.apply(explorer, v)
        explorer.update(draw=False)
        table = explorer.output.value if explorer.result is not None else explorer.banner  # no other state's table
        computed.append((values, explorer.result, dict(explorer.numbers), explorer.error, table))
    results = [r for _, r, *_ in computed if r is not None]
    limits = _common_limits(explorer, results)
    if results:
        for put, span in limits:
            put(*span)
        explorer.figure.freeze_layout()  # solved for these limits' tick labels
    images: list[bytes] = []
    seen: dict[bytes, int] = {}
    image_index: list[int | None] = []
    for _, result, *_ in computed:
        index = None
        if result is not None:
            webp = _frame(explorer, result, limits)
            index = seen.setdefault(webp, len(images))
            if index == len(images):
                images.append(webp)
        image_index.append(index)
    values, _, numbers, errors, tables = (tuple(column) for column in zip(*computed, strict=True))
    return _StaticView(explorer.title, knobs, tuple(map(tuple, values)), numbers, errors, tables,
                       tuple(image_index), tuple(images),
                       tuple(_index(k, v) for k, v in zip(knobs, start, strict=True)), explorer.key, fixed,
                       time.perf_counter() - began)


# ------------------------------------------------------------- the book's five views
def _set(name: str) -> Callable[[Explorer, object], None]:
    def apply(explorer: Explorer, value: object) -> None:
        explorer.controls[name].value = value
    return apply


def _set_attr(name: str) -> Callable[[Explorer, object], None]:
    def apply(explorer: Explorer, value: object) -> None:
        getattr(explorer, name).value = value
    return apply


def _grid(lo: float, hi: float, n: int, *extra: float) -> tuple:
    """``n`` evenly spaced values from ``lo`` to ``hi`` (rounded to 6 digits) and the ``extra`` ones, sorted."""
    return tuple(sorted({round(float(v), 6) for v in (*np.linspace(lo, hi, n), *extra)}))


def _sizing() -> _StaticView:
    from .sizing_app import SizingApp
    d = cdpr.SizingInput()
    knobs = (_Knob("payload", "Payload (kg)", _grid(0.5, 4.0, 15, d.payload), _set("payload")),
             _Knob("dimension_factor", "Dimension factor", _grid(1.12, 2.52, 15, d.dimension_factor),
                  _set("dimension_factor")))
    return _static_view(SizingApp, knobs, (d.payload, d.dimension_factor),
                       "The other inputs hold Table 1's values and Table 3's motor, with the paper's reading and "
                       "a constant-speed move.")


def _workspace() -> _StaticView:
    from .workspace_app import WorkspaceApp
    mass = cdpr.Robot.payload_mass()
    weight = mass * cdpr.model.GRAVITY

    def apply(explorer: Explorer, k: Any) -> None:
        explorer.controls["t_min"].value = k * weight

    factors = _grid(0.0, 0.7, 15, cdpr.SizingInput().min_tension_factor)
    knobs = (_Knob("min_tension_factor", "Min. tension factor (t_min = factor · m g)", factors, apply),)
    return _static_view(WorkspaceApp, knobs, (cdpr.SizingInput().min_tension_factor,),
                       f"Table 1's frame and effector, {mass:g} kg, t_max = 30 N, the picked point at the frame's "
                       "centre.")


def _identification() -> _StaticView:
    from .identification_app import MODELS, IdentificationApp
    knobs = (_Knob("measurement", "Measurement model", tuple(cdpr.identification.MEASUREMENTS),
                  _set_attr("measurement")),
             _Knob("model", "Model structure", tuple(MODELS), _set_attr("model")))
    return _static_view(IdentificationApp, knobs, ("encoder", "first order"),
                       "On the shipped synthetic step data.")


def _tuning() -> _StaticView:
    from .tuning_app import TuningApp
    paper = cdpr.paper_gains()["PID"]

    def apply(explorer: Explorer, p: Any) -> None:
        explorer.gains["P"].value = p

    knobs = (_Knob("gain_P", "P (PWM % per °)", _grid(0.05, 1.0, 20, paper.P), apply),)
    return _static_view(TuningApp, knobs, (paper.P,),
                       f"Table 4's PID otherwise (I = {paper.I:g}, D = {paper.D:g}, N = {paper.N:g}), backward "
                       "Euler at the paper's sample time, on eq. 12.")


def _moves() -> _StaticView:
    from .moves_app import MovesApp
    payload = cdpr.Robot.payload_mass()
    knobs = (_Knob("gap", "Right motor late by (s)", _grid(-0.28, 0.28, 15, 0.0), _set("gap")),
             _Knob("payload", "Payload (kg)", _grid(0.25, 2.0, 15, payload), _set("payload")))
    fixed = (f"Table 1's horizontal move in {cdpr.motion.Move.DURATION:g} s under the fifth-order law, elastic nylon "
             "cables, the payload's weight on the drums.")
    return _static_view(MovesApp, knobs, (0.0, payload), fixed, dpi=_MOVES_DPI)


#: The book's views by explorer name → the function that precomputes it.
_BOOK_VIEWS: dict[str, Callable[[], _StaticView]] = {
    "sizing": _sizing, "workspace": _workspace, "identification": _identification, "tuning": _tuning,
    "moves": _moves}


def book_view(name: str) -> _StaticView:
    """The view a chapter shows: ``"sizing"``, ``"workspace"``, ``"identification"``, ``"tuning"`` or ``"moves"``.

    Parameters
    ----------
    name : str
        A key of ``_BOOK_VIEWS``.
    """
    if not isinstance(name, str):
        raise TypeError(f"name must be a str, got {type(name).__name__}")
    if name not in _BOOK_VIEWS:
        raise ValueError(f"name must be one of {sorted(_BOOK_VIEWS)}, got {name!r}")
    return _BOOK_VIEWS[name]()
