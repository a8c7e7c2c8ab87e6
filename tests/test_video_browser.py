"""The video explorer served by Voilà (as ``make app`` does), in a real browser.

Upload a short synthetic video: its own first frame shows at once, before any tracking; four mouse clicks near
its corners (a few px off) place the calibration points, snapped within 0.2 px of the true marks; "Track" gives
the package's path for that file and calibration; a bad point clears the numbers and greys the figure until it
is fixed; a broken file is refused with its name. A 50 MB H.264 clip gets in and shows its first frame; a file
over the upload limit is stopped in the page with a message naming its size and the file chooser.

Voilà serves with a copy of app/.jupyter/voila.json whose upload limit is lowered to 64 MiB (so that the
over-limit file stays small; the shipped 400 MiB is checked in tests/test_explorers_video.py). Chromium is
conftest's fixture, the page checks tests/browser_support.py's.
"""

from __future__ import annotations

import base64
import json
import subprocess

import cv2
import imageio_ffmpeg
import numpy as np
import pytest
from browser_support import ROOT, ExplorerPage, upload, voila

import cdpr
from cdpr.video import Camera, VideoReader, calibrate_on_frame, frame_corners, marker_color_at, render_move, track
from conftest import ACTION_TIMEOUT_MS, LISTEN_TIMEOUT_S, RENDER_TIMEOUT_MS

pytestmark = [pytest.mark.browser, pytest.mark.timeout(400)]

LIMIT = 64 * 1024 ** 2  # B: the upload limit these tests serve with
OFF = np.array([[2.0, -2.0], [-2.0, 2.0], [2.0, 2.0], [-2.0, -2.0]])  # px: how far off the marks each click is


@pytest.fixture(scope="module")
def video_url(tmp_path_factory):
    """Voilà serving app/ as ``make app`` does, with the upload limit lowered to :data:`LIMIT`."""
    conf = tmp_path_factory.mktemp("jupyter_config")
    settings = json.loads((ROOT / "app" / ".jupyter" / "voila.json").read_text())
    settings["Voila"]["tornado_settings"]["websocket_max_message_size"] = LIMIT
    (conf / "voila.json").write_text(json.dumps(settings))
    with voila(tmp_path_factory.mktemp("voila") / "voila.log", LISTEN_TIMEOUT_S, conf) as url:
        yield url


@pytest.fixture
def page(video_url, browser):
    p = ExplorerPage(browser, f"{video_url}voila/render/video.ipynb", ACTION_TIMEOUT_MS, RENDER_TIMEOUT_MS).wait()
    yield p
    p.page.close()


def _shown_frame(pg) -> np.ndarray:
    """The frame image as the page shows it (BGR, with its pixel axes)."""
    data = pg.evaluate("""async () => { const img = document.querySelector('.cdpr-frame');
        const buf = await (await fetch(img.src)).arrayBuffer(); let s = '';
        new Uint8Array(buf).forEach((b) => { s += String.fromCharCode(b); }); return btoa(s); }""")
    return cv2.imdecode(np.frombuffer(base64.b64decode(data), np.uint8), cv2.IMREAD_COLOR)


def _shows_first_frame(pg, video_path) -> None:
    """The page's frame image is ``video_path``'s first frame, with the axes left of and under it (compared at an
    eighth of the size: the page's JPEG does not keep pixel noise)."""
    with VideoReader(video_path) as reader:
        first = reader.first_frame
    h, w = first.shape[:2]
    pg.wait_for_function("([w, h]) => { const i = document.querySelector('.cdpr-frame'); return i &&"
                         " i.naturalWidth > w && i.naturalWidth < 1.2 * w && i.naturalHeight > h"
                         " && i.naturalHeight < 1.2 * h; }", arg=[w, h])  # this video's size, not the last one's
    shown = _shown_frame(pg)
    left = shown.shape[1] - w
    small = [cv2.resize(img, (w // 8, h // 8), interpolation=cv2.INTER_AREA).astype(float)
             for img in (shown[:h, left:], first)]
    assert np.median(np.abs(small[0] - small[1])) < 8.0  # another picture differs by tens


def _screen(pg, u: float, v: float, width: int) -> tuple[float, float]:
    """Where the frame image shows pixel (u, v) of a video ``width`` px wide (its axis is left of it)."""
    # the frame's size read in the same step that finds it loaded (not while a redrawn frame loads: its size is 0)
    natural_w, natural_h = pg.wait_for_function(
        "() => { const i = document.querySelector('.cdpr-frame');"
        " return i.complete && i.naturalWidth > 0 ? [i.naturalWidth, i.naturalHeight] : null; }").json_value()
    box = pg.locator(".cdpr-frame").bounding_box()
    margin = natural_w - width
    return (box["x"] + (u + margin + 0.5) * box["width"] / natural_w,
            box["y"] + (v + 0.5) * box["height"] / natural_h)


def _click(pg, u: float, v: float, width: int) -> None:
    """A mouse click on the frame image at pixel (u, v) of a video ``width`` px wide."""
    pg.mouse.click(*_screen(pg, u, v, width))


def _drag(pg, start: tuple[float, float], end: tuple[float, float], width: int) -> None:
    """Press the mouse on the frame image at pixel ``start``, move it to ``end`` and release it there."""
    pg.mouse.move(*_screen(pg, *start, width))
    pg.mouse.down()
    pg.mouse.move(*_screen(pg, *end, width), steps=4)
    pg.mouse.up()


def _changed(pg, cls: str, before: str) -> None:
    """Wait until the input of ``cls`` no longer shows ``before`` (the kernel took the last mouse action)."""
    pg.wait_for_function("([c, b]) => document.querySelector(`.${c} input`).value !== b", arg=[cls, before])


def _type(pg, cls: str, value: float) -> None:
    box = pg.locator(f".{cls} input")
    box.fill(repr(value))
    box.press("Enter")


def _snapped(pg, k: int) -> tuple[float, float]:
    el = pg.locator(f".cdpr-snapped-{k}")
    return float(el.get_attribute("data-u")), float(el.get_attribute("data-v"))


def test_video_click_calibrate_track(page, tmp_path):
    pg = page.page
    rob = cdpr.table1_robot()
    move = cdpr.paper_moves(rob)["diagonal"]
    res = cdpr.simulate_move(rob, move.start, move.end)
    video = render_move(tmp_path / "diagonal.mp4", rob, res, Camera(width=480, height=270, fps=10, k1=0.0),
                        seed=7, duration=2.0)
    upload(pg, video.path)
    pg.wait_for_selector(".cdpr-upload-ok")
    _shows_first_frame(pg, video.path)  # its own first frame, before any tracking:
    assert pg.locator(".cdpr-output table").count() == 0 and "press Track" in pg.inner_text(".cdpr-output")
    for k, ((u, v), d) in enumerate(zip(video.pixels, OFF, strict=True)):
        before = pg.input_value(f".cdpr-point-{k}-u input")
        _click(pg, u + d[0], v + d[1], 480)
        _changed(pg, f"cdpr-point-{k}-u", before)  # as a person does: the next click once this one shows
    aimed = video.pixels[0] + OFF[0]
    before = pg.input_value(".cdpr-point-0-u input")
    _drag(pg, tuple(aimed), (aimed[0] + 15, aimed[1] - 10), 480)  # drag point 1 away (off any mark) ...
    _changed(pg, "cdpr-point-0-u", before)
    assert abs(float(pg.input_value(".cdpr-point-0-u input")) - (aimed[0] + 15)) <= 1.5
    _drag(pg, (aimed[0] + 15, aimed[1] - 10), tuple(aimed), 480)  # ... and back onto its mark
    pg.wait_for_function("(u) => Math.abs(document.querySelector('.cdpr-point-0-u input').value - u) <= 1.5",
                         arg=float(aimed[0]))
    pg.locator(".cdpr-click-mode button", has_text="marker colour").click()  # the marker's colour, by a click
    mu, mv = (float(c) for c in video.calibration.to_pixels(video.x[0], video.y[0]))
    box = pg.locator(".cdpr-colour input[type=text]")
    box.fill("#ff0000")
    box.press("Enter")
    _click(pg, mu, mv, 480)
    pg.wait_for_function("() => document.querySelector('.cdpr-colour input[type=text]').value !== '#ff0000'")
    colour = box.input_value()
    pg.wait_for_selector(".cdpr-snapped-4")
    clicked = np.array([[float(pg.input_value(f".cdpr-point-{k}-{a} input")) for a in "uv"] for k in range(4)])
    assert np.abs(clicked - (video.pixels + OFF)).max() <= 1.5  # the clicks landed where aimed
    snapped = np.array([_snapped(pg, k + 1) for k in range(4)])
    assert np.abs(snapped - video.pixels).max() <= 0.2
    with VideoReader(video.path) as reader:
        first = reader.first_frame
    done = calibrate_on_frame(first, clicked, frame_corners(rob), "auto")  # as `python -m cdpr track` does
    np.testing.assert_allclose(snapped, done.pixels, atol=1e-9)
    with VideoReader(video.path) as reader:
        assert colour == marker_color_at(reader.first_frame, round(mu), round(mv))
    ref = track(video.path, done, colour)
    pg.locator(".cdpr-track").click()
    expected = 1e3 * ref.max_deviation
    assert page.settled("max-deviation", expected) == pytest.approx(expected, rel=1e-9)
    assert page.number("frames") == ref.n_frames
    assert pg.locator(".cdpr-download").get_attribute("href").startswith("data:text/csv;base64,")
    # a point outside the picture: the last result greyed under "Not updated" with the reason, until it is fixed
    _type(pg, "cdpr-point-0-u", 5000.0)
    pg.wait_for_selector(".cdpr-stale-banner")
    assert "point 1 (Bottom-left) u = 5000 px is outside the 480 × 270 px frame" in \
        pg.inner_text(".cdpr-stale-banner")
    pg.locator(".cdpr-track").click()
    pg.wait_for_selector(".cdpr-output .cdpr-stale .cdpr-max-deviation")
    assert pg.locator(".cdpr-figure.cdpr-stale").count() == 1
    _type(pg, "cdpr-point-0-u", float(clicked[0, 0]))
    pg.locator(".cdpr-track").click()
    pg.wait_for_selector(".cdpr-stale-banner", state="detached")
    assert page.settled("max-deviation", expected) == pytest.approx(expected, rel=1e-9)
    assert pg.locator(".cdpr-stale").count() == 0
    broken = tmp_path / "broken.mp4"
    broken.write_bytes(b"this is not a video\n" * 10)
    upload(pg, broken)
    pg.wait_for_selector(".cdpr-upload-message .cdpr-error")
    assert "broken.mp4 is not a video; give an mp4 or avi file" in pg.inner_text(".cdpr-upload-message")
    assert page.number("max-deviation") == pytest.approx(expected, rel=1e-9)  # the previous result stays
    page.check_clean()


def _noisy_clip(path, frames: int = 26) -> None:
    """A 1280 × 720 H.264 clip of noise, about 2 MB a frame (labelled synthetic by its name)."""
    subprocess.run([imageio_ffmpeg.get_ffmpeg_exe(), "-v", "error", "-y", "-f", "lavfi", "-i",
                    "testsrc2=size=1280x720:rate=30", "-vf", "noise=alls=100:allf=t", "-frames:v", str(frames),
                    "-c:v", "libx264", "-preset", "ultrafast", "-qp", "0", "-pix_fmt", "yuv420p", str(path)],
                   check=True)


def test_video_large_upload_and_over_the_limit(page, tmp_path):
    pg = page.page
    clip = tmp_path / "synthetic_noise_50MB.mp4"
    _noisy_clip(clip)
    size = clip.stat().st_size
    assert 45e6 <= size <= LIMIT, size
    upload(pg, clip)
    pg.wait_for_selector(".cdpr-upload-ok", timeout=page.render_timeout_ms)
    assert clip.name in pg.inner_text(".cdpr-upload-message")
    _shows_first_frame(pg, clip)
    big = tmp_path / "phone_clip.mp4"
    with big.open("wb") as f:  # sparse: nothing written but its length
        f.truncate(LIMIT + 6 * 1024 ** 2)
    upload(pg, big)
    pg.wait_for_selector(".cdpr-upload-too-big")
    text = pg.inner_text(".cdpr-upload-message")
    assert "phone_clip.mp4 is 70 MB, more than the 64 MB an upload can take" in text and "Open…" in text
    pg.locator(".cdpr-chooser button", has_text="Open…").click()  # the chooser: a folder's videos, to pick one
    pg.wait_for_selector(".cdpr-chooser select")
    pg.locator(".cdpr-chooser button", has_text="Cancel").click()
    pg.wait_for_selector(".cdpr-chooser select", state="hidden")
    page.check_clean()
