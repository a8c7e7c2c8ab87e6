"""The Voilà app in a real browser: change the payload, read the torque, compare with the API.

Starts Voilà on a free loopback port as a subprocess and drives Debian's
Chromium through Playwright (never ``playwright install``: no downloads here).
"""

from __future__ import annotations

import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from playwright.sync_api import TimeoutError, sync_playwright

import cdpr

pytestmark = [pytest.mark.browser, pytest.mark.timeout(300)]

ROOT = Path(__file__).resolve().parents[1]
APP = ROOT / "app" / "sizing_app.ipynb"
CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
TIMEOUT_MS = 120_000


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_listening(port: int, proc: subprocess.Popen, log: Path, timeout: float = 90.0) -> None:
    """Wait until Voilà accepts connections on ``port`` (without requesting a page: that starts a kernel)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            pytest.fail(f"Voilà exited with code {proc.returncode}:\n{log.read_text()[-2000:]}")
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=1):
                return
        except OSError:
            time.sleep(0.3)
    pytest.fail(f"Voilà did not listen on port {port} within {timeout} s:\n{log.read_text()[-2000:]}")


@pytest.fixture(scope="module")
def app_url(tmp_path_factory):
    port = _free_port()
    log_path = tmp_path_factory.mktemp("voila") / "voila.log"
    log = log_path.open("w")
    proc = subprocess.Popen(
        [sys.executable, "-m", "voila", str(APP), "--no-browser", "--Voila.ip=127.0.0.1", f"--port={port}"],
        cwd=ROOT, stdout=log, stderr=subprocess.STDOUT,
    )
    try:
        _wait_listening(port, proc, log_path)
        yield f"http://127.0.0.1:{port}/"
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        log.close()


@pytest.fixture(scope="module")
def page(app_url):
    if not CHROMIUM.exists():
        pytest.fail(f"{CHROMIUM} is missing: install Debian's chromium (apt-get install -y chromium); "
                    "never `playwright install`")
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
        pg = browser.new_page()
        pg.set_default_timeout(TIMEOUT_MS)
        pg.goto(app_url)
        pg.wait_for_selector(".cdpr-torque", timeout=TIMEOUT_MS)
        yield pg
        browser.close()


def _torque(pg) -> float:
    return float(pg.get_attribute(".cdpr-torque", "data-value"))


def _settled_torque(pg, expected: float) -> float:
    """The torque shown once the kernel has caught up with the last input (or after the timeout)."""
    try:
        pg.wait_for_function(
            "x => { const e = document.querySelector('.cdpr-torque');"
            " return e && Math.abs(parseFloat(e.dataset.value) - x) <= 1e-9 * Math.abs(x); }",
            arg=expected, timeout=60_000)
    except TimeoutError:
        pass  # the assertion below reports the mismatch
    return _torque(pg)


def _payload_readout(pg) -> float:
    return float(pg.inner_text(".cdpr-payload .widget-readout"))


def test_app_shows_table1_torque(page):
    assert _torque(page) == pytest.approx(cdpr.size_actuators(cdpr.SizingInput()).torque, rel=1e-12)
    # the readable number is the same value to the app's four significant figures
    assert page.inner_text(".cdpr-torque") == f"{cdpr.size_actuators().torque:.4g}"


def test_arrow_keys_on_payload_slider_update_torque(page):
    before = _torque(page)
    page.focus(".cdpr-payload .noUi-handle")
    for _ in range(3):
        page.keyboard.press("ArrowRight")
    payload = _payload_readout(page)
    assert payload > 1.0
    expected = cdpr.size_actuators(cdpr.SizingInput(payload=payload)).torque
    assert expected != before
    assert _settled_torque(page, expected) == pytest.approx(expected, rel=1e-9)


def test_typed_payload_updates_torque(page):
    before = _torque(page)
    readout = page.locator(".cdpr-payload .widget-readout")
    readout.click()
    page.keyboard.press("Control+A")
    page.keyboard.type("2.5")
    page.keyboard.press("Enter")
    expected = cdpr.size_actuators(cdpr.SizingInput(payload=2.5)).torque
    assert expected != before
    assert _settled_torque(page, expected) == pytest.approx(expected, rel=1e-9)
    assert _payload_readout(page) == 2.5
