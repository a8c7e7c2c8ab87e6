"""Figure tests of the sensitivity plots (``cdpr.plots``, chapter 4): labels with units, drawn data = the loaded
errors of :mod:`cdpr.motion.sensitivity` on small grids."""

from __future__ import annotations

import numpy as np
import pytest

from cdpr import plots
from cdpr.motion import sensitivity
from references import assert_units

pytestmark = pytest.mark.usefixtures("close_figures")


def test_plot_sensitivity_maps_each_direction_and_measure(robot):
    sens = sensitivity._placement_sensitivity(robot, nx=2, ny=2, directions=("up", "left"))
    axs = plots.plot_sensitivity(sens, title="placements")
    fig = axs.flat[0].figure
    maps, colourbars = fig.axes[:4], fig.axes[4:]
    for k, field in enumerate(("deviation", "end")):  # one row per direction, one column per measure
        for j, name in enumerate(sens.moves):
            ax = maps[2 * j + k]
            assert ax.get_title() == name
            np.testing.assert_allclose(np.ravel(ax.collections[0].get_array()), np.ravel(getattr(sens, field)[j]))
            if k == 0:
                assert_units(ax.get_ylabel(), "mm")
    for ax in maps[2:]:
        assert_units(ax.get_xlabel(), "mm")
    assert [c.get_xlabel() for c in colourbars] == ["largest deviation (%)", "end-point error (%)"]
    assert fig.get_size_inches()[0] <= 6.8  # drawn for the book's column
    # the midpoints 0.1 m in from the desired workspace's sides (x from 0.189 to 1.089 m), drawn in mm
    assert sens.x == pytest.approx([0.289, 0.989])
    x_lo, x_hi = maps[0].get_xlim()
    assert x_lo < 289.0 and x_hi > 989.0
    assert fig.get_suptitle() == "placements"


def test_plot_sensitivity_draws_each_direction_against_the_value(robot):
    sens = sensitivity._parameter_sensitivity("mass", [0.5, 1.0], robot, directions=("right", "up-right"))
    axs = plots.plot_sensitivity({"mass (kg)": ([0.5, 1.0], sens)})
    deviation_ax, end_ax = axs.flat
    for ax, field in ((deviation_ax, "deviation"), (end_ax, "end")):
        assert_units(ax.get_xlabel(), "kg")
        assert_units(ax.get_ylabel(), "%")
        for k, (line, name) in enumerate(zip(ax.lines, sens.moves, strict=True)):
            assert line.get_label() == name
            np.testing.assert_array_equal(line.get_xdata(), [0.5, 1.0])
            np.testing.assert_array_equal(line.get_ydata(), getattr(sens, field)[k])
        assert [line.get_linestyle() for line in ax.lines] == ["-", "--"]  # an axis move solid, a diagonal dashed
    assert np.all(sens.end[:, 1] > sens.end[:, 0])  # a heavier effector sags more
