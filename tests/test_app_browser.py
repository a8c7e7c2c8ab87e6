"""The explorers served by Voilà (as ``make app`` does), in a real browser.

Starts Voilà on the ``app/`` folder on a free loopback port as a subprocess
and drives Debian's Chromium through Playwright (tests/browser_support.py;
never ``playwright install``: no downloads here). For each explorer a control
is changed and a shown number compared with the package's own computation; the
identification app gets a good and a broken CSV; a value typed out of range
gives a message, never a traceback; no page raises a JavaScript error or asks
anything of a host other than the server (Voilà's own template would ask a CDN
for Font Awesome: ``make app`` serves the project's offline template, app/.jupyter);
each fits 1280 × 800. A session test (run first, on an otherwise idle server) holds
four sessions of the sizing app open at once, then four of the moves app (the
ten-session load is benchmarks/bench_sessions.py), changes an input in each (100 ms
apart) and checks every session shows its own answer, and still does once all
have changed (no session's answer leaks into another). How fast they answer is
benchmarks/bench_sessions.py's question, not a test's; every wait here is a
timeout scaled by ``CDPR_TEST_TIMEOUT_SCALE`` (tests/conftest.py).
"""

from __future__ import annotations

import base64
import io
from pathlib import Path

import pytest
from browser_support import (
    ExplorerPage,
    change_each,
    colourfulness,
    open_sessions,
    payload_jobs,
    red_centroid,
    settled,
    shown,
    stale_state,
    upload,
)

import cdpr
from conftest import ACTION_TIMEOUT_MS, RENDER_TIMEOUT_MS

pytestmark = [pytest.mark.browser, pytest.mark.timeout(600)]

APPS = ("sizing_app", "workspace", "identification", "tuning", "moves")
SESSIONS = 4  # simultaneous sessions: enough to show that none leaks into another (ten, timed: benchmarks/)
OPEN_WAVE = 4  # sessions whose kernels start together
STAGGER_MS = 100


@pytest.fixture(scope="module")
def pages(app_url, browser):
    """One page per explorer, opened together."""
    opened = {name: ExplorerPage(browser, f"{app_url}voila/render/{name}.ipynb", ACTION_TIMEOUT_MS, RENDER_TIMEOUT_MS)
              for name in APPS}
    return {name: p.wait() for name, p in opened.items()}


# ------------------------------------------------------------------ load
# Runs before the per-explorer tests, so their five kernels are not yet running beside these sessions. The ten-session
# load, with its latencies, is benchmarks/bench_sessions.py.
@pytest.mark.parametrize("app", ["sizing_app", "moves"])
def test_simultaneous_sessions(app_url, browser, app):
    """Sessions open at once, each changing its payload: each shows its own answer, and keeps it."""
    jobs = payload_jobs(app, SESSIONS)
    assert len({job.expected for job in jobs}) == SESSIONS  # a leaked answer would show as a wrong one
    sessions = open_sessions(browser, app_url, jobs, OPEN_WAVE, RENDER_TIMEOUT_MS)
    change_each(sessions, jobs, STAGGER_MS)
    for (value, _), job in zip(settled(sessions, jobs, ACTION_TIMEOUT_MS), jobs, strict=True):
        assert value == pytest.approx(job.expected, rel=1e-9), f"{app} session with payload {job.value} shows {value}"
    for pg, job in zip(sessions, jobs, strict=True):  # once every session has changed, none shows another's
        assert shown(pg, job) == pytest.approx(job.expected, rel=1e-9), f"{app} session {job.value} changed"
    for pg in sessions:
        pg.context.close()


# ------------------------------------------------------------ explorers
def test_sizing_typed_payload_and_arrow_keys(pages):
    p = pages["sizing_app"]
    assert p.number("torque") == pytest.approx(cdpr.size_actuators(cdpr.SizingInput()).torque, rel=1e-12)
    assert p.page.inner_text(".cdpr-torque") == f"{cdpr.size_actuators().torque:.4g}"
    p.type_value("payload", 2.5)
    expected = cdpr.size_actuators(cdpr.SizingInput(payload=2.5)).torque
    assert p.settled("torque", expected) == pytest.approx(expected, rel=1e-9)
    p.page.focus(".cdpr-payload .noUi-handle")
    for _ in range(3):
        p.page.keyboard.press("ArrowRight")
    p.page.wait_for_function("() => Math.abs(parseFloat(document.querySelector("
                             "'.cdpr-payload .cdpr-value input').value) - 2.8) < 1e-9")  # three 0.1 steps
    payload = float(p.page.input_value(".cdpr-payload .cdpr-value input"))
    expected = cdpr.size_actuators(cdpr.SizingInput(payload=payload)).torque
    assert p.settled("torque", expected) == pytest.approx(expected, rel=1e-9)


def test_sizing_out_of_range_value_shows_a_message(pages):
    p = pages["sizing_app"]
    before = p.number("torque")
    p.type_value("payload", 25)
    p.page.wait_for_selector(".cdpr-payload .cdpr-input-message:visible")
    assert "between 0.1 and 20 kg" in p.page.inner_text(".cdpr-payload .cdpr-input-message")
    assert p.number("torque") == before
    _assert_marked(p, "Payload (kg) must be between 0.1 and 20 kg; 25 kg was not taken")
    p.check_clean()


def test_workspace_area_follows_t_min(pages):
    p = pages["workspace"]
    p.type_value("t-min", 5)
    rob = cdpr.table1_robot()
    expected = cdpr.feasible_workspace(rob, cdpr.Robot.payload_mass(), t_min=5.0, t_max=30.0, n=(160, 80)).area
    assert p.settled("area", expected) == pytest.approx(expected, rel=1e-12)
    p.check_clean()


def _csv(tmp_path, broken: bool) -> Path:
    d = cdpr.load_step_data().estimation()
    rows = [f"{t:.2f},{u:g},{c}" for t, u, c in zip(d.time, d.pwm_percent, d.counts, strict=True)]
    if broken:
        rows[41] = rows[41].rsplit(",", 1)[0] + ",NaN"
    path = tmp_path / ("broken.csv" if broken else "good.csv")
    path.write_text("time_s,pwm_percent,encoder_counts\n" + "\n".join(rows) + "\n")
    return path


def test_identification_upload_good_then_broken_csv(pages, tmp_path):
    p = pages["identification"]
    d = cdpr.load_step_data().estimation()
    shipped = cdpr.identify_first_order(d.time, d.pwm_percent, d.speed_deg_s)
    assert p.number("fit") == pytest.approx(shipped.fit_percent, rel=1e-12)
    p.page.locator(".cdpr-measurement button", has_text="instantaneous").click()
    inst = cdpr.identify_first_order(d.time, d.pwm_percent, d.speed_deg_s, measurement="instantaneous")
    assert p.settled("gain", inst.gain) == pytest.approx(inst.gain, rel=1e-9)
    upload(p.page, _csv(tmp_path, broken=False))
    p.page.wait_for_selector(".cdpr-upload-ok")
    y = d.counts / 4480 * 60 / 0.01 * 6  # eq. 10, in °/s
    ref = cdpr.identify_first_order(d.time, d.pwm_percent, y, measurement="instantaneous")
    assert p.settled("gain", ref.gain) == pytest.approx(ref.gain, rel=1e-9)
    upload(p.page, _csv(tmp_path, broken=True))
    p.page.wait_for_selector(".cdpr-upload-message .cdpr-error")
    assert "is NaN at row 42 (line 43)" in p.page.inner_text(".cdpr-upload-message")
    assert p.number("gain") == pytest.approx(ref.gain, rel=1e-9)  # nothing else changed
    p.check_clean()


def test_tuning_pd_preset_and_out_of_range_gain(pages):
    p = pages["tuning"]
    p.page.locator(".cdpr-structure button", has_text="PD").click()
    p.page.locator(".cdpr-preset").click()
    ref = cdpr.control.loop_metrics(cdpr.paper_controllers()["PD"], cdpr.paper_motor().position_tf, horizon=6.0)
    assert p.settled("settling-time", ref.settling_time) == ref.settling_time
    p.page.wait_for_function("g => document.querySelector('.cdpr-output').textContent.includes('P = ' + g)",
                             arg=f"{cdpr.paper_gains()['PD'].P:.4g}")
    assert p.number("overshoot") == pytest.approx(ref.overshoot, rel=1e-9, abs=1e-12)
    p.type_value("gain-P", 50)
    p.page.wait_for_selector(".cdpr-gain-P .cdpr-input-message:visible")
    assert p.number("overshoot") == pytest.approx(ref.overshoot, rel=1e-9)
    p.check_clean()


def test_moves_payload_changes_the_deviation(pages):
    p = pages["moves"]
    p.type_value("payload", 0.5)
    rob = cdpr.table1_robot()
    m = cdpr.paper_moves(rob)["horizontal"]
    ref = cdpr.simulate_move(rob, m.start, m.end, cdpr.motion.Move.DURATION, mass=0.5)
    assert p.settled("max-deviation", 1e3 * ref.max_deviation) == pytest.approx(1e3 * ref.max_deviation, rel=1e-9)
    p.check_clean()


# ------------------------------------------------------- a result on screen is the inputs' (issue 25)
def _assert_marked(p, *reason: str) -> None:
    """The old figure and table greyed as drawn (opacity, no colour left) under a banner naming ``reason``."""
    p.page.wait_for_selector(".cdpr-figure.cdpr-stale")
    p.page.wait_for_selector(".cdpr-output .cdpr-stale-banner")
    state = stale_state(p.page)
    assert state["figure"] and state["figure_opacity"] < 0.5 and "grayscale" in state["figure_filter"], state
    assert state["table_opacity"] is not None and state["table_opacity"] < 0.5, state
    assert state["banner"].startswith("Not updated:"), state
    for r in reason:
        assert r in state["banner"], (r, state["banner"])


def _assert_clear(p) -> None:
    p.page.wait_for_function("() => !document.querySelector('.cdpr-figure.cdpr-stale')")
    state = stale_state(p.page)
    assert state["figure_opacity"] == 1 and state["table_opacity"] == 1 and state["banner"] == "", state


def _figure_shot(p) -> bytes:
    return p.page.locator(".cdpr-figure").screenshot(animations="disabled")


@pytest.mark.parametrize("app,control,bad,reason,good", [
    ("sizing_app", "x-final", 2.5, "'X final (m)' must be", 0.6),
    ("workspace", "t-min", 40, "'Max. tension per side (N)' must be", 0),
    ("moves", "payload", 4.5, "cannot hold 4.5 kg here", 1.0),
])
def test_an_error_greys_the_last_result_until_it_is_fixed(pages, app, control, bad, reason, good):
    p = pages[app]
    if app == "sizing_app":  # an earlier test left a typed value refused in the payload box
        p.type_value("payload", 1.0)
    _assert_clear(p)
    colour, light = colourfulness(_figure_shot(p))
    p.type_value(control, bad)
    _assert_marked(p, reason)
    grey, lighter = colourfulness(_figure_shot(p))
    assert grey < 0.2 * colour and lighter > light, (colour, light, grey, lighter)  # what a user sees: greyed
    assert "_" not in stale_state(p.page)["banner"]  # in the fields' words, no Python name
    p.type_value(control, good)
    _assert_clear(p)
    assert colourfulness(_figure_shot(p))[0] > 0.5 * colour
    p.check_clean()


def test_a_value_typed_out_of_range_marks_the_result_until_a_good_one(pages):
    p = pages["moves"]
    p.type_value("duration", 20)
    _assert_marked(p, "Duration (s) must be between 0.2 and 10 s")
    p.type_value("duration", 2)
    _assert_clear(p)


def test_a_click_on_the_workspace_map_picks_the_point(pages):
    p = pages["workspace"]
    before = float(p.page.input_value(".cdpr-x .cdpr-value input"))
    box = p.page.locator(".cdpr-figure").bounding_box()
    # a point on the upper map, left of the centre (the maps span the figure's width; the upper one its top half)
    at = (0.35 * box["width"], 0.25 * box["height"])
    p.page.locator(".cdpr-figure").click(position={"x": at[0], "y": at[1]})
    p.page.wait_for_function("x => parseFloat(document.querySelector('.cdpr-x .cdpr-value input').value) !== x",
                             arg=before)
    x, y = (float(p.page.input_value(f".cdpr-{n} .cdpr-value input")) for n in ("x", "y"))
    rob = cdpr.table1_robot()
    tl = float(cdpr.cable_tensions(rob, x, y, cdpr.Robot.payload_mass())[0])
    assert p.settled("t-left", tl) == pytest.approx(tl, rel=1e-9)
    shot = p.page.locator(".cdpr-figure").screenshot()
    from PIL import Image
    half = Image.open(io.BytesIO(shot))
    upper = io.BytesIO()
    half.crop((0, 0, half.width, half.height // 2)).save(upper, format="png")
    cross = red_centroid(upper.getvalue())
    scale = half.width / box["width"]  # screenshot pixels per CSS pixel
    assert cross is not None and abs(cross[0] / scale - at[0]) < 4 and abs(cross[1] / scale - at[1]) < 4, (cross, at)
    p.check_clean()


def test_moves_offers_the_paths_as_csv(pages):
    p = pages["moves"]
    href = p.page.get_attribute(".cdpr-download-box a.cdpr-download", "href")
    assert href.startswith("data:text/csv;base64,")
    text = base64.b64decode(href.split(",", 1)[1]).decode("ascii")
    assert text.splitlines()[0].startswith("time_s,desired_x_m,desired_y_m,simulated_x_m,simulated_y_m")
