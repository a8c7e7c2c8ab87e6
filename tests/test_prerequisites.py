"""`make test` checks its prerequisites first (scripts/check_prerequisites.sh) and stops with the install line.

Each run points the check at missing paths through the environment (CHROMIUM, NPM, VENDOR). ``make test`` is
run with a venv folder and a Python that do not exist: were the check to let it through, its next step (making
the venv) would fail at once instead of running the suite, and the test would fail on the missing install line.
"""

from __future__ import annotations

import os
import subprocess

import pytest

from conftest import ROOT, timeout_s

CHECK = ROOT / "scripts" / "check_prerequisites.sh"
VENDOR_SCRIPT = ROOT / "scripts" / "vendor_book_assets.sh"


def _run(args, tmp_path, **env):
    full = {**os.environ, "VENDOR": str(tmp_path / "no-vendor"), **env}
    return subprocess.run(args, cwd=ROOT, env=full, capture_output=True, text=True, timeout=timeout_s(10))


@pytest.fixture
def program(tmp_path):
    """An executable file standing in for a program that is installed."""
    path = tmp_path / "program"
    path.write_text("#!/bin/sh\n")
    path.chmod(0o755)
    return str(path)


def test_make_test_stops_first_without_chromium(tmp_path, program):
    venv = tmp_path / "venv"
    done = _run(["make", "--no-print-directory", "test", f"VENV={venv}", "PYTHON=/nonexistent/python3.11"],
                tmp_path, CHROMIUM="/nonexistent/chromium", NPM=program)
    assert done.returncode != 0
    lines = done.stderr.splitlines()
    assert "error: make test needs Chromium at /nonexistent/chromium: the browser tests drive it." in lines
    assert any(line.endswith("apt-get install chromium") for line in lines), done.stderr
    assert not venv.exists() and "python3.11" not in done.stdout + done.stderr  # nothing after the check ran


def test_npm_is_needed_only_while_the_vendored_assets_are_missing(tmp_path, program):
    done = _run(["make", "--no-print-directory", "test", f"VENV={tmp_path / 'venv'}", "PYTHON=/nonexistent"],
                tmp_path, CHROMIUM=program, NPM="/nonexistent/npm")
    assert done.returncode != 0
    assert any(line.endswith("apt-get install npm") for line in done.stderr.splitlines()), done.stderr
    both = _run([str(CHECK)], tmp_path, CHROMIUM="/nonexistent/chromium", NPM="/nonexistent/npm")
    assert both.returncode == 1 and both.stderr.splitlines()[-1].endswith("apt-get install chromium npm")
    vendor = tmp_path / "vendor"
    vendor.mkdir()
    assert subprocess.run([str(VENDOR_SCRIPT), "--check", str(vendor)]).returncode == 1  # empty: not filled
    (vendor / "VERSIONS").write_text(_wanted_versions() + "\n")
    filled = _run([str(CHECK)], tmp_path, CHROMIUM=program, NPM="/nonexistent/npm", VENDOR=str(vendor))
    assert filled.returncode == 0 and filled.stderr == ""


def _wanted_versions() -> str:
    """The vendor script's WANTED line (its pins, MATHJAX=... to WANTED=...), evaluated by bash."""
    pins = f'sed -n "/^MATHJAX=/,/^WANTED=/p" {VENDOR_SCRIPT}'
    return subprocess.run(["bash", "-c", f'eval "$({pins})"; echo "$WANTED"'], capture_output=True, text=True,
                          check=True).stdout.strip()


def test_list_names_the_missing_packages_for_ci(tmp_path, program):
    listed = _run([str(CHECK), "--list"], tmp_path, CHROMIUM="/nonexistent/chromium", NPM="/nonexistent/npm")
    assert listed.returncode == 0 and listed.stdout.split() == ["chromium", "npm"]
    listed = _run([str(CHECK), "--list"], tmp_path, CHROMIUM=program, NPM=program)
    assert listed.returncode == 0 and listed.stdout.split() == []
