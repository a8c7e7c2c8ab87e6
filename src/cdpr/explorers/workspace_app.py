"""The workspace explorer (chapter 2.2): the feasible workspace and the two tension maps of a robot.

Frame and effector dimensions, payload and the tension limits ``t_min`` and
``t_max`` give :func:`cdpr.feasible_workspace`'s map and area; a picked
point (two sliders) gives the per-side tensions there
(:func:`cdpr.cable_tensions`) and whether it is feasible
(:func:`cdpr.model.is_feasible`).
"""

from __future__ import annotations

import math
from typing import Any, ClassVar

import ipywidgets as widgets
import numpy as np
from matplotlib.colors import LogNorm
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

import cdpr

from ._layout import Explorer, FigureView, NumberInput, keep_steady
from .where import _where_line

__all__ = ["WorkspaceApp"]

_GRID = (160, 80)
_KEY = ("Each panel: one side's tension (colour) over the effector centres that keep the effector inside the frame; "
        "grey where the effector cannot hang with both tensions above the minimum and at most the maximum, so the "
        "coloured region is the feasible workspace. Black: the frame and its top pulleys; red cross: the picked point "
        "(click a map to pick one).")


class WorkspaceApp(Explorer):
    """The workspace explorer.

    Parameters
    ----------
    dpi : int
        Resolution of the figure (dots per inch).

    Attributes
    ----------
    controls : dict
        Name → :class:`NumberInput`: ``frame_width``, ``frame_height``, ``effector_width``,
        ``effector_height``, ``payload``, ``t_min``, ``t_max``, ``x``, ``y``.
    limit_t_max : ipywidgets.Checkbox
        Whether ``t_max`` applies (no upper limit otherwise).
    frame : cdpr.Robot
        The robot of the last map computed; the result itself is its :class:`cdpr.model.WorkspaceResult`.
    point : (float, float)
        The picked effector centre of that map (m).
    point_tensions : (float, float) or None
        Left and right tension there (N, :func:`cdpr.cable_tensions`); None when the point is outside the frame.
    point_feasible : bool
        Whether the point is feasible (:func:`cdpr.model.is_feasible`; False outside the frame).
    numbers : dict
        ``area`` (m²), ``area_share`` (%), ``t_left``, ``t_right`` (N, at the point; absent when it is outside the
        frame).
    """

    title = "Feasible workspace and cable tensions"
    notebook = "workspace.ipynb"
    purpose = "Where the effector can hang with both cables taut, and each side's tension there."
    chapter = "2.2 Statics and feasible workspace"
    page = "notebooks/02_statics_workspace.html"

    what_fails = "Cannot map this workspace"
    phrases: ClassVar[dict[str, str]] = {"mass": "'Payload (kg)'"}
    hints: ClassVar[dict[str, str]] = {
        "t_max": "the maximum must exceed 'Min. tension per side (N)': raise it, lower the minimum or untick "
                 "'Limit the maximum tension'",
        "effector_width": "make the effector narrower or the frame wider",
        "effector_height": "make the effector lower or the frame taller"}

    def __init__(self, dpi: int = 100):
        rob = cdpr.table1_robot()
        payload = cdpr.Robot.payload_mass()
        self.pulley_radius = rob.pulley_radius
        self.frame, self.point = rob, (0.5 * rob.frame_width, 0.5 * rob.frame_height)
        self.point_tensions: tuple[float, float] | None = None
        self.point_feasible = False
        groups = {
            "Frame": {"frame_width": ("Frame width W (m)", 0.2, 3.0, 0.002, rob.frame_width),
                      "frame_height": ("Frame height H (m)", 0.1, 2.0, 0.002, rob.frame_height)},
            "Effector and payload": {"effector_width": ("Effector width (m)", 0.01, 0.5, 0.005, rob.effector_width),
                                     "effector_height": ("Effector height (m)", 0.01, 0.3, 0.005,
                                                         rob.effector_height),
                                     "payload": ("Payload (kg)", 0.0, 20.0, 0.1, payload)},
            "Tension limits (per side)": {"t_min": ("Min. tension per side (N)", 0.0, 100.0, 0.1, 0.0),
                                          "t_max": ("Max. tension per side (N)", 0.5, 500.0, 0.5, 30.0)},
            "Picked point (effector centre)": {"x": ("x (m)", 0.0, 3.0, 0.002, 0.5 * rob.frame_width),
                                               "y": ("y (m)", 0.0, 2.0, 0.002, 0.5 * rob.frame_height)},
        }
        self.controls = {name: NumberInput(*spec, name) for g in groups.values() for name, spec in g.items()}
        self.limit_t_max = widgets.Checkbox(value=True, description="Limit the maximum tension",
                                            indent=False)
        self.limit_t_max.add_class("cdpr-limit-t-max")
        view = FigureView((6.0, 4.4), dpi)
        self._init_plot(view.fig)
        layout = [(title, [self.controls[n] for n in names]) for title, names in groups.items()]
        layout[2][1].insert(0, self.limit_t_max)
        self._build(layout, view, _KEY + _where_line(self.notebook))
        self.watch(*self.controls.values(), self.limit_t_max)
        view.on_click(self.pick)
        self.update()

    def pick(self, _ax: Any, x: float, y: float) -> None:
        """Pick the point (``x``, ``y``) (m), as a click on a map does: the x and y inputs take it, rounded to their
        step and kept in their range.

        Parameters
        ----------
        _ax : matplotlib.axes.Axes
            The map clicked (both show the same frame).
        x, y : float
            Data coordinates of the click (m).
        """
        with self.hold_updates():
            for name, v in (("x", x), ("y", y)):
                box = self.controls[name]
                (lo, hi), step = box.bounds, box.slider.step
                box.value = min(max(round(v / step) * step, lo), hi)
        self.update()

    def value(self, name: str) -> float:
        """The current value of control ``name``.

        Parameters
        ----------
        name : str
            A key of :attr:`controls`.
        """
        return float(self.controls[name].value)

    def robot(self) -> cdpr.Robot:
        """The robot the controls describe (raises ValueError if invalid)."""
        v = self.value
        return cdpr.Robot(v("frame_width"), v("frame_height"), v("effector_width"), v("effector_height"),
                          self.pulley_radius)

    def compute(self) -> cdpr.model.WorkspaceResult:
        """Map and area (raises ValueError for invalid inputs); the picked point's tensions and feasibility go to
        :attr:`point_tensions` and :attr:`point_feasible`."""
        rob, mass = self.robot(), self.value("payload")
        t_min, t_max = self.value("t_min"), (self.value("t_max") if self.limit_t_max.value else None)
        ws = cdpr.feasible_workspace(rob, mass, t_min=t_min, t_max=t_max, n=_GRID)
        x, y = self.value("x"), self.value("y")
        inside = bool(rob.contains(x, y))
        tensions = cdpr.cable_tensions(rob, x, y, mass) if inside else None
        self.frame, self.point = rob, (x, y)
        self.point_tensions = None if tensions is None else (float(tensions[0]), float(tensions[1]))
        self.point_feasible = inside and bool(cdpr.model.is_feasible(rob, x, y, mass, t_min, t_max))
        return ws

    def rows(self, result: cdpr.model.WorkspaceResult) -> list[tuple[str, float, str, str]]:
        # the share of the centres inside the frame, (W - w)(H - h), in %
        rows = [("Feasible area", result.area, "m²", "area"),
                ("Share of the frame's centres", 100.0 * result.area / self.frame.centre_area, "%", "area_share")]
        if self.point_tensions is not None:  # outside the frame there are no tensions: the notes say why
            tl, tr = self.point_tensions
            rows += [("Tension at the point, left (cables 1 + 2)", tl, "N", "t_left"),
                     ("Tension at the point, right (cables 3 + 4)", tr, "N", "t_right")]
        return rows

    def notes(self, result: cdpr.model.WorkspaceResult) -> str:
        x, y = self.point
        if self.point_tensions is None:
            x0, x1, y0, y1 = self.frame.centre_bounds
            text = ("<span class='cdpr-warning'>the picked point is outside the frame, so no tension is shown: the "
                    f"effector's centre must stay within x ∈ [{x0:.3g}, {x1:.3g}] m, y ∈ [{y0:.3g}, {y1:.3g}] m; "
                    "click a map or set 'x (m)' and 'y (m)' inside</span>")
        elif self.point_feasible:
            text = "<span style='color:#070'>the picked point is feasible</span>"
        else:
            text = "<span class='cdpr-warning'>the picked point is not feasible</span>"
        rob = self.frame
        return (f"<p class='cdpr-point-verdict'>({x:.3g}, {y:.3g}) m: {text}. Frame "
                f"{rob.frame_width:.4g} m × {rob.frame_height:.4g} m, {self.value('payload'):.3g} kg.</p>")

    # ----------------------------------------------------------- figure
    def _init_plot(self, fig: Figure) -> None:
        self._axes = fig.subplots(2, 1, sharex=True)
        self._images, self._frames, self._points = [], [], []
        for ax, side in zip(self._axes, ("left side, cables 1 + 2", "right side, cables 3 + 4"), strict=True):
            ax.set_facecolor("0.85")
            self._images.append(ax.imshow(np.ones((2, 2)), origin="lower", extent=(0, 1, 0, 1), cmap="magma_r",
                                          norm=LogNorm(1.0, 10.0), interpolation="nearest", aspect="equal"))
            frame = Rectangle((0, 0), 1, 1, fill=False, ec="k", lw=1.5)
            ax.add_patch(frame)
            self._frames.append((frame, ax.plot([], [], "ko", ms=4)[0]))
            self._points.append(ax.plot([], [], "rx", ms=9, mew=2)[0])
            ax.set_title(f"Tension, {side}", fontsize="small")
            ax.set_ylabel("y (m)")
        self._axes[1].set_xlabel("x (m)")
        # a log scale, as the book's maps (the tensions span decades near the pulley line); under the maps, so that
        # its label has the figure's width
        fig.colorbar(self._images[0], ax=self._axes, label="tension per side (N, log scale)", shrink=0.8,
                     location="bottom")

    def redraw(self, result: cdpr.model.WorkspaceResult) -> None:
        """Update the two tension maps for ``result``, the frame and the point of :attr:`frame` and :attr:`point`
        (rendered by :meth:`update`).

        Parameters
        ----------
        result : cdpr.model.WorkspaceResult
            What :meth:`compute` returned.
        """
        ws, rob = result, self.frame
        W, H = rob.frame_width, rob.frame_height
        maps = [np.ma.masked_where(~ws.mask, t) for t in (ws.t_left, ws.t_right)]
        # The colour scale spans the tensions over the whole frame, up to t_max when it applies: the limits only
        # grey the map, so a change of t_min keeps the scale (and the saved background).
        every = np.concatenate([ws.t_left.ravel(), ws.t_right.ravel()])
        every = every[np.isfinite(every) & (every > 0)]
        top = ws.t_max if math.isfinite(ws.t_max) else (float(np.percentile(every, 99)) if every.size else 10.0)
        top = max(top, 1e-9)
        bottom = min(float(every.min()) if every.size else 1.0, 0.5 * top)
        wanted = (np.log10(bottom), np.log10(top))
        steady = keep_steady(tuple(np.log10(self._images[0].get_clim())), wanted) if self.figure.full_draws else wanted
        clim = (10.0 ** steady[0], 10.0 ** steady[1])
        for ax, img, data, (frame, pulleys), point in zip(self._axes, self._images, maps, self._frames,
                                                          self._points, strict=True):
            img.set_data(data)
            img.set_extent(ws.extent)
            img.set_clim(*clim)
            frame.set_bounds(0, 0, W, H)
            pulleys.set_data([0, W], [H, H])
            point.set_data([self.point[0]], [self.point[1]])
            ax.set_xlim(-0.03 * W, 1.03 * W)
            ax.set_ylim(-0.05 * H, 1.08 * H)

