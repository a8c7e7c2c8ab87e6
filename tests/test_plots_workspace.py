"""Figure tests of the workspace plots (``cdpr.plots``, chapter 2.2): labels with units, drawn data = the statics."""

from __future__ import annotations

import numpy as np
import pytest

import cdpr
from cdpr import plots
from references import assert_units

pytestmark = pytest.mark.usefixtures("close_figures")


@pytest.fixture(scope="module")
def ws(robot):
    """A coarse feasible workspace of the Table 1 robot with 1 kg (t_min = 1 N, t_max = 30 N)."""
    return cdpr.feasible_workspace(robot, 1.0, t_min=1.0, t_max=30.0, n=41)


def _filled(ax):
    """The contour sets drawn on ``ax``."""
    return [c for c in ax.collections if hasattr(c, "levels")]


def test_plot_workspace_fills_the_mask_and_states_the_area(ws, robot):
    ax = plots.plot_workspace(ws, robot)
    assert_units(ax.get_xlabel(), "m")
    assert_units(ax.get_ylabel(), "m")
    (fill,) = _filled(ax)
    assert list(fill.levels) == [0.5, 1.5]  # the mask's ones
    area = cdpr.feasible_workspace(robot, 1.0, t_min=1.0, t_max=30.0, n=41).area
    assert f"feasible centres, {area:.4f} m²" in [t.get_text() for t in ax.get_legend().get_texts()]


def test_plot_workspace_of_several_names_every_area(ws, robot):
    wider = cdpr.feasible_workspace(robot, 1.0, t_min=0.0, n=41)
    ax = plots.plot_workspace({"a": ws, "b": wider}, robot)
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    assert f"a: {ws.area:.4f} m²" in texts and f"b: {wider.area:.4f} m²" in texts
    assert len(_filled(ax)) == 2


def test_plot_tension_maps_colours_the_statics_tensions(ws, robot):
    axs = plots.plot_tension_maps(ws, robot, vmax=50.0)
    fig = axs.flat[0].figure
    top, bottom = axs.flat
    t_left, t_right = cdpr.cable_tensions(robot, ws.x, ws.y, 1.0)
    for ax, tension in ((top, t_left), (bottom, t_right)):
        (mesh,) = [c for c in ax.collections if c.__class__.__name__ == "QuadMesh"]
        drawn = mesh.get_array()
        ok = np.isfinite(tension) & (tension > 0)
        np.testing.assert_allclose(drawn[ok], np.clip(tension[ok], drawn.min(), 50.0), rtol=1e-12)
        assert np.ma.getmaskarray(drawn)[~ok].all()
    assert_units(fig.axes[-1].get_ylabel(), "N")  # the colour bar


def test_plot_area_curves_draws_the_areas_against_each_limit(robot):
    t_min, t_max = np.linspace(0.0, 8.0, 5), np.linspace(10.0, 40.0, 4)
    ws = cdpr.feasible_workspace(robot, 1.0, t_min=1.0, t_max=30.0, n=41, area_limits=(t_min, [*t_max, np.inf]))
    axs = plots.plot_area_curves(ws)
    ax_lo, ax_hi = axs.flat
    assert_units(ax_lo.get_xlabel(), "N")
    assert_units(ax_hi.get_xlabel(), "N")
    assert_units(ax_lo.get_ylabel(), "m²")
    (lo,), (hi,) = ax_lo.lines, ax_hi.lines
    # by hand: the area of the grid cells whose two tensions lie in (t_min, t_max]
    cell = (ws.x[0, 1] - ws.x[0, 0]) * (ws.y[1, 0] - ws.y[0, 0])
    low = np.minimum(ws.t_left, ws.t_right)[..., None]
    high = np.maximum(ws.t_left, ws.t_right)[..., None]
    finite = np.isfinite(high)
    np.testing.assert_allclose(lo.get_xdata(), t_min)
    np.testing.assert_allclose(lo.get_ydata(), cell * ((low > t_min) & finite).sum(axis=(0, 1)))
    np.testing.assert_allclose(hi.get_ydata(), cell * ((low > 0.0) & finite & (high <= t_max)).sum(axis=(0, 1)))
