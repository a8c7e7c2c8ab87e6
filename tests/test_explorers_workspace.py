"""Tests of ``cdpr.explorers.workspace_app``: the workspace explorer (chapter 2.2): the feasible workspace and the two
tension maps of a robot."""

from __future__ import annotations

import io
import math

import numpy as np
import pytest
from explorer_checks import (
    assert_blits,
    assert_fresh,
    assert_stale,
    assert_typed_message,
    identifiers,
    labels_in,
    walk_bounds,
)
from PIL import Image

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
    x, y, m = rob.frame_width / 2, 0.15, cdpr.Robot.payload_mass()
    app.controls["x"].value, app.controls["y"].value = x, y
    a, d = (rob.frame_width - rob.effector_width) / 2, rob.frame_height - y - rob.effector_height / 2
    expected = m * 9.81 * math.hypot(a, d) / (2 * d)
    assert app.numbers["t_left"] == pytest.approx(expected, rel=1e-12)
    assert app.numbers["t_right"] == pytest.approx(expected, rel=1e-12)


def test_workspace_point_outside_the_frame_and_bad_inputs_give_messages():
    app = WorkspaceApp()
    app.controls["x"].value = 2.9  # beyond the 1.278 m frame
    assert app.result is not None and "t_left" not in app.numbers and "t_right" not in app.numbers
    assert "nan" not in app.output.value.lower()  # no tension shown, a message instead
    assert "outside the frame, so no tension is shown" in app.output.value and "'x (m)'" in app.output.value
    app.controls["t_min"].value = 40.0  # above the maximum of 30 N: the package refuses
    assert app.result is None and "'Max. tension per side (N)' must be" in app.error and "t_max" not in app.error
    assert "cdpr-error" in app.output.value
    assert_no_traceback(app)
    app.controls["t_min"].value = 0.0
    app.controls["effector_width"].value = 0.5
    app.controls["frame_width"].value = 0.4
    assert app.result is None and "'Effector width (m)' must be" in app.error
    assert "make the effector narrower or the frame wider" in app.error
    assert_no_traceback(app)


def test_every_refusal_names_the_fields_in_the_users_words():
    app = WorkspaceApp()
    refused = walk_bounds(app)
    with app.hold_updates():  # the frame narrower than the effector, and lower
        app.controls["frame_width"].value, app.controls["effector_width"].value = 0.2, 0.5
    app.update(draw=False)
    refused.append(("frame_width", 0.2, app.error))
    with app.hold_updates():
        app.controls["frame_width"].value, app.controls["effector_width"].value = 1.2, 0.1
        app.controls["frame_height"].value, app.controls["effector_height"].value = 0.1, 0.3
    app.update(draw=False)
    refused.append(("frame_height", 0.1, app.error))
    assert {name for name, _, _ in refused} >= {"t_min", "frame_width", "frame_height"}
    for name, value, msg in refused:
        assert msg and not identifiers(msg), (name, value, msg)
        assert labels_in(msg, app), (name, value, msg)
    assert_typed_message(app.controls["t_min"], 120.0)


def test_an_error_greys_the_maps_until_the_inputs_are_fixed():
    app = WorkspaceApp()
    png = app.figure.image.value
    app.controls["t_min"].value = 40.0
    assert_stale(app, "Cannot map this workspace", "'Max. tension per side (N)'")
    assert app.figure.image.value == png
    app.limit_t_max.value = False  # no maximum: the cause is gone
    assert_fresh(app)
    assert app.figure.image.value != png


def _red_centroid(png: bytes, box: tuple[int, int, int, int]) -> tuple[float, float]:
    """Mean pixel (x right, y down) of the pure-red pixels (the picked point's cross) inside ``box``."""
    rgb = np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)
    x0, y0, x1, y1 = box
    r, g, b = (rgb[y0:y1, x0:x1, k] for k in range(3))
    ys, xs = np.nonzero((r > 200) & (g < 80) & (b < 80))
    assert xs.size, "no red cross in the box"
    return x0 + xs.mean(), y0 + ys.mean()


def test_a_click_on_a_map_picks_the_point_under_it():
    """A click at an image pixel moves the red cross there: the cross is found in the new image by its colour."""
    app = WorkspaceApp()
    fig = app.figure.fig
    height = fig.canvas.get_width_height()[1]
    top = app._axes[0].bbox  # the upper map, in display pixels (up from the bottom)
    box = (int(top.x0), int(height - top.y1), int(top.x1), int(height - top.y0))
    px, py = box[0] + 0.3 * (box[2] - box[0]), box[1] + 0.4 * (box[3] - box[1])
    before = (app.controls["x"].value, app.controls["y"].value)
    app.figure.click(px, py)
    assert (app.controls["x"].value, app.controls["y"].value) != before and app.error == ""
    cx, cy = _red_centroid(app.figure.image.value, box)
    step_px = 0.002 * top.width / np.diff(app._axes[0].get_xlim())[0]  # the inputs' 2 mm step, in pixels
    assert abs(cx - px) <= step_px + 1.0 and abs(cy - py) <= step_px + 1.0
    assert app.numbers["t_left"] == float(cdpr.cable_tensions(cdpr.table1_robot(), app.controls["x"].value,
                                                              app.controls["y"].value,
                                                              app.controls["payload"].value)[0])
    app.figure.click(2, 2)  # the figure's corner, outside both maps: nothing changes
    assert (app.controls["x"].value, app.controls["y"].value) != before


def test_a_new_minimum_tension_is_drawn_over_the_saved_background():
    """t_min greys more of the maps; their colour scale (the frame's tensions up to t_max) stays."""
    app = WorkspaceApp(dpi=40)
    clim = app._images[0].get_clim()

    def change():
        app.controls["t_min"].value = 2.0

    assert_blits(app, change)
    assert app._images[0].get_clim() == clim
