"""The video explorer served by Voilà (as ``make app`` does), in a real browser: upload a short synthetic video,
and the deviation shown equals the package's for that file; upload a broken file, and a message shows while the
previous result stays. Voilà and Chromium are conftest's fixtures, the page checks tests/browser_support.py's.
"""

from __future__ import annotations

import numpy as np
import pytest
from browser_support import ExplorerPage, upload

import cdpr
from cdpr.video import Camera, calibrate, render_move, track
from conftest import ACTION_TIMEOUT_MS, RENDER_TIMEOUT_MS

pytestmark = [pytest.mark.browser, pytest.mark.timeout(300)]


def _type(page, name: str, value: float) -> None:
    box = page.locator(f".cdpr-{name} input")
    box.fill(repr(value))
    box.press("Enter")


def test_video_upload_synthetic_then_broken(app_url, browser, tmp_path):
    p = ExplorerPage(browser, f"{app_url}voila/render/video.ipynb", ACTION_TIMEOUT_MS, RENDER_TIMEOUT_MS).wait()
    rob = cdpr.table1_robot()
    move = cdpr.paper_moves(rob)["diagonal"]
    res = cdpr.simulate_move(rob, move.start, move.end)
    video = render_move(tmp_path / "diagonal.mp4", rob, res, Camera(width=480, height=270, fps=10, k1=0.0),
                        seed=7, duration=2.5)
    points = np.round(video.pixels, 2)
    for k, (u, v) in enumerate(points):
        _type(p.page, f"point-{k}-u", float(u))
        _type(p.page, f"point-{k}-v", float(v))
    ref = track(video.path, calibrate(points, cdpr.video.frame_corners(rob), (480, 270)), video.colour)
    upload(p.page, video.path)
    p.page.wait_for_selector(".cdpr-upload-ok")
    expected = 1e3 * ref.max_deviation
    assert p.settled("max-deviation", expected) == pytest.approx(expected, rel=1e-9)
    assert p.number("frames") == ref.n_frames
    assert p.page.locator(".cdpr-download").get_attribute("href").startswith("data:text/csv;base64,")
    broken = tmp_path / "broken.mp4"
    broken.write_bytes(b"this is not a video\n" * 10)
    upload(p.page, broken)
    p.page.wait_for_selector(".cdpr-upload-message .cdpr-error")
    assert "broken.mp4 is not a video; give an mp4 or avi file" in p.page.inner_text(".cdpr-upload-message")
    assert p.number("max-deviation") == pytest.approx(expected, rel=1e-9)  # the previous result stays
    p.check_clean()
