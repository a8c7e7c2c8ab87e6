"""Shared pytest fixtures, paths and the suite's one time knob.

No test asserts how long something takes (latency budgets live in ``benchmarks/``). The waits that remain
(a page's first render, a subprocess, a notebook's execution, pytest-timeout marks) only catch a hang; each is
written for this project's reference machine (2 shared cores) with room to spare and multiplied by
``CDPR_TEST_TIMEOUT_SCALE``: a number >= 1, or ``auto`` (the default), which measures the machine once per session —
the best of three pure-Python loops of 10⁶ additions against the reference machine's 0.1 s, never below 1 — so that
a machine five times slower, or one whose cores are busy, gets waits five times longer without being told.
Use :func:`timeout_s` / :func:`timeout_ms` for every wait; ``pytest.mark.timeout(seconds)`` marks are scaled here,
by :func:`pytest_collection_modifyitems`.
Hypothesis' per-example deadline (an absolute time) is off for the whole suite.
"""

from __future__ import annotations

import math
import os
import time
from pathlib import Path

import matplotlib
import pytest
from hypothesis import settings

import cdpr
from cdpr.identification.synthetic import _step_schedule
from references import T

matplotlib.use("Agg")  # the figure tests draw off screen

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
SCALE_VARIABLE = "CDPR_TEST_TIMEOUT_SCALE"


REFERENCE_LOOP_S = 0.1  # s: 10⁶ pure-Python additions on the reference machine (both cores busy)


def _machine_slowness() -> float:
    """How many times slower than the reference machine this one runs plain Python (never below 1)."""
    def loop() -> float:
        start, total = time.perf_counter(), 0
        for i in range(1_000_000):
            total += i
        return time.perf_counter() - start
    return max(1.0, min(loop() for _ in range(3)) / REFERENCE_LOOP_S)


def _timeout_scale() -> float:
    """The factor every timeout of the suite is multiplied by, read from ``CDPR_TEST_TIMEOUT_SCALE``."""
    text = os.environ.get(SCALE_VARIABLE, "auto")
    if text == "auto":
        return _machine_slowness()
    try:
        scale = float(text)
    except ValueError:
        raise ValueError(f"{SCALE_VARIABLE} must be auto or a number >= 1, got {text!r}") from None
    if not (math.isfinite(scale) and scale >= 1.0):
        raise ValueError(f"{SCALE_VARIABLE} must be auto or a number >= 1, got {text!r}")
    return scale


TIMEOUT_SCALE = _timeout_scale()
settings.register_profile("cdpr", deadline=None)
settings.load_profile("cdpr")


def timeout_s(seconds: float) -> float:
    """``seconds`` (a wait written for the reference machine) times the suite's time scale, in s."""
    return seconds * TIMEOUT_SCALE


def timeout_ms(milliseconds: float) -> float:
    """``milliseconds`` (a wait written for the reference machine) times the suite's time scale, in ms."""
    return milliseconds * TIMEOUT_SCALE


def pytest_collection_modifyitems(items):
    """Scale every ``pytest.mark.timeout(seconds)`` (pytest-timeout reads the closest mark: put it first)."""
    for item in items:
        mark = item.get_closest_marker("timeout")
        if mark is None:
            continue
        args, kwargs = list(mark.args), dict(mark.kwargs)
        if args:
            args[0] = timeout_s(args[0])
        elif "timeout" in kwargs:
            kwargs["timeout"] = timeout_s(kwargs["timeout"])
        item.add_marker(pytest.mark.timeout(*args, **kwargs), append=False)


# --- browser tests (tests/browser_support.py; Playwright loads only when a browser test asks) -------------------------
RENDER_TIMEOUT_MS = timeout_ms(180_000)  # a page's first render (its kernel starts)
ACTION_TIMEOUT_MS = timeout_ms(60_000)  # a click, a typed value, a number that should change
LISTEN_TIMEOUT_S = timeout_s(90)  # Voilà listening on its port


@pytest.fixture(scope="module")
def app_url(tmp_path_factory):
    """Voilà serving app/ as ``make app`` does; yields the index URL."""
    from browser_support import voila

    with voila(tmp_path_factory.mktemp("voila") / "voila.log", LISTEN_TIMEOUT_S) as url:
        yield url


@pytest.fixture(scope="module")
def browser():
    """Debian's Chromium through Playwright (:func:`browser_support.launch_chromium`); a failure if it is missing."""
    from browser_support import launch_chromium
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        try:
            b = launch_chromium(p)
        except FileNotFoundError as e:
            pytest.fail(str(e))
        yield b
        b.close()


@pytest.fixture(scope="module")
def robot():
    """The paper's Table 1 robot."""
    return cdpr.table1_robot()


@pytest.fixture(scope="module")
def moves(robot):
    """The paper's three test moves in ``robot``'s frame."""
    return cdpr.paper_moves(robot)


@pytest.fixture(scope="module")
def shipped():
    """The shipped step-response data of §3.3.1."""
    return cdpr.load_step_data()


@pytest.fixture(scope="module")
def shipped_fit(shipped):
    """The first-order fit of the shipped estimation experiment."""
    est = shipped.estimation()
    return cdpr.identify_first_order(est.time, est.pwm_percent, est.speed_deg_s)


@pytest.fixture(scope="module")
def staircase():
    """A held-input staircase (t, u) of five levels, 0.73 s each, sampled every T."""
    return _step_schedule((0.0, 30.0, -50.0, 80.0, 10.0), hold_time=0.73, dt=T)


@pytest.fixture(scope="session")
def simulated_moves():
    """The paper's three test moves simulated on Table 1's robot (:func:`cdpr.simulate_paper_moves`)."""
    return cdpr.simulate_paper_moves(cdpr.table1_robot())


@pytest.fixture(scope="session")
def small_video(tmp_path_factory, simulated_moves):
    """A short, small synthetic video (480 × 270 px, 10 fps, 1.5 s) of the horizontal move, and its truth."""
    from cdpr.video import Camera, render_move

    return render_move(tmp_path_factory.mktemp("video") / "small.mp4", cdpr.table1_robot(),
                       simulated_moves["horizontal"], Camera(width=480, height=270, fps=10), duration=1.5)


@pytest.fixture
def close_figures():
    """Close every figure a figure test opened."""
    import matplotlib.pyplot as plt

    yield
    plt.close("all")
