"""Figure test of the video plot (``cdpr.plots``, chapter 4's measurement): labels with units, drawn data = the
load-free simulation and what the tracker measured on a synthetic video (in mm)."""

from __future__ import annotations

import numpy as np
import pytest

import cdpr
from cdpr import plots
from cdpr.video import track
from references import assert_units

pytestmark = pytest.mark.usefixtures("close_figures")

MM = 1e3


def test_plot_loaded_moves_draws_the_desired_the_free_and_the_filmed_path(small_video, simulated_moves):
    loaded = simulated_moves["horizontal"]
    free = cdpr.simulate_move(small_video.robot, loaded.start, loaded.end, load=False)
    tracked = track(small_video.path, small_video.calibration, small_video.marker_color)
    measured = small_video.measured(tracked)
    axs = plots.plot_loaded_moves({"horizontal": free}, {"horizontal": measured}, title="video")
    fig = axs.flat[0].figure
    ax = axs[0, 0]
    assert_units(ax.get_xlabel(), "mm")
    assert_units(ax.get_ylabel(), "mm")
    assert ax.get_title() == "horizontal" and fig.get_suptitle() == "video"
    desired, simulated, video = ax.lines
    np.testing.assert_allclose(np.c_[desired.get_xdata(), desired.get_ydata()], MM * free.desired.T)
    np.testing.assert_allclose(np.c_[simulated.get_xdata(), simulated.get_ydata()], MM * free.simulated.T)
    assert tracked.found.all() and len(video.get_xdata()) == tracked.n_frames
    np.testing.assert_allclose(np.c_[video.get_xdata(), video.get_ydata()], MM * np.c_[tracked.x, tracked.y])
    assert (desired.get_xdata()[0], desired.get_ydata()[0]) == pytest.approx(tuple(MM * np.array(loaded.start)))
