"""Tests of ``cdpr.explorers.workspace``: the workspace explorer (chapter 2.2): the feasible workspace and the two
tension maps of a robot."""

from __future__ import annotations

import math

import pytest

import cdpr
from cdpr.explorers import WorkspaceApp
from references import assert_no_traceback


@pytest.fixture(scope="module")
def workspace():
    return WorkspaceApp()


def test_workspace_area_and_point_tensions_equal_the_api(workspace):
    c = workspace.controls
    c["frame_width"].value, c["payload"].value, c["t_min"].value, c["t_max"].value = 1.4, 2.0, 1.5, 60.0
    c["x"].value, c["y"].value = 0.5, 0.2
    rob = cdpr.Robot(1.4, c["frame_height"].value, c["effector_width"].value, c["effector_height"].value,
                     cdpr.table1_robot().pulley_radius)
    ws = cdpr.feasible_workspace(rob, 2.0, t_min=1.5, t_max=60.0, n=(160, 80))
    assert workspace.numbers["area"] == ws.area
    tl, tr = cdpr.cable_tensions(rob, 0.5, 0.2, 2.0)
    assert workspace.numbers["t_left"] == float(tl) and workspace.numbers["t_right"] == float(tr)
    assert "is feasible" in workspace.output.value
    workspace.limit_t_max.value = False  # no upper limit
    assert workspace.numbers["area"] == cdpr.feasible_workspace(rob, 2.0, t_min=1.5, n=(160, 80)).area
    workspace.limit_t_max.value = True


def test_workspace_tensions_at_the_centre_line_match_the_closed_form():
    # At x = W/2 both legs are a = b = (W - w)/2 and the two tensions are equal; the vertical balance
    # 2 T d / L = m g gives T = m g L / (2 d), with d = H - y - h/2 and L = sqrt(a² + d²).
    app = WorkspaceApp()
    rob = cdpr.table1_robot()
    x, y, m = rob.frame_width / 2, 0.15, cdpr.SizingInput().payload
    app.controls["x"].value, app.controls["y"].value = x, y
    a, d = (rob.frame_width - rob.effector_width) / 2, rob.frame_height - y - rob.effector_height / 2
    expected = m * 9.81 * math.hypot(a, d) / (2 * d)
    assert app.numbers["t_left"] == pytest.approx(expected, rel=1e-12)
    assert app.numbers["t_right"] == pytest.approx(expected, rel=1e-12)


def test_workspace_point_outside_the_frame_and_bad_inputs_give_messages():
    app = WorkspaceApp()
    app.controls["x"].value = 2.9  # beyond the 1.278 m frame
    assert app.result is not None and math.isnan(app.numbers["t_left"])
    assert "outside the frame" in app.output.value
    app.controls["t_min"].value = 40.0  # above t_max = 30 N: the package refuses
    assert app.result is None and "t_max" in app.error and "cdpr-error" in app.output.value
    assert_no_traceback(app)
    app.controls["t_min"].value = 0.0
    app.controls["effector_width"].value = 0.5
    app.controls["frame_width"].value = 0.4
    assert app.result is None and "effector_width" in app.error
    assert_no_traceback(app)
