"""Tests of ``cdpr.video.accuracy``: the paper's loaded moves measured from their synthetic videos, against the
truth they were rendered from; the error study.

Scaling: the paper's three loaded moves are rendered at the full 1920 × 1080 with the camera's own 1/120 s
exposure, but at 8 frames per second instead of 60 and only the first 2.5 s (the move and the start of the
settling): the same pixels, blur and noise per frame, a seventh of the frames. The full 60 fps run is
benchmarks/bench_video.py.
"""

from __future__ import annotations

import numpy as np
import pytest

from cdpr.video import Camera, error_study, measure_move
from references import VIDEO_RMS_MAX, VIDEO_WORST_MAX


@pytest.mark.parametrize("name", ["horizontal", "diagonal", "vertical"])
def test_tracked_paper_moves_within_half_a_millimetre(tmp_path, robot, simulated_moves, name):
    m = measure_move(tmp_path / f"{name}.mp4", robot, simulated_moves[name], Camera(fps=8), duration=2.5, seed=1)
    assert m.video.t.size == 21 and m.tracked.n_lost == 0
    # the truth is the simulation's true pose (not the encoders' path): the start point, within its motion over
    # the first exposure
    assert (m.video.x[0], m.video.y[0]) == pytest.approx(simulated_moves[name].start, abs=1e-6)
    err = np.hypot(m.tracked.x - m.video.x, m.tracked.y - m.video.y)
    assert np.sqrt(np.mean(err ** 2)) <= VIDEO_RMS_MAX and err.max() <= VIDEO_WORST_MAX, err
    assert m.error.rms == pytest.approx(np.sqrt(np.mean(err ** 2)))


def test_error_study_grows_as_the_resolution_drops(robot, simulated_moves):
    study = error_study("height", [270, 1080], robot, simulated_moves["horizontal"], Camera(fps=5), duration=1.5)
    assert study.unit == "px" and study.values.tolist() == [270, 1080]
    assert study.pixel[0] == pytest.approx(4 * study.pixel[1], rel=0.01)  # a pixel 4 × wider at a 4 × lower height
    assert study.rms[0] > study.rms[1]
    with pytest.raises(ValueError, match="parameter must be one of"):
        error_study("zoom", [1], robot, simulated_moves["horizontal"])
