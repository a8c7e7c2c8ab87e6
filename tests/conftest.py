"""Shared pytest fixtures and paths."""

from __future__ import annotations

from pathlib import Path

import pytest

import cdpr
from cdpr.identification.synthetic import step_schedule
from references import T

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))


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
    return step_schedule((0.0, 30.0, -50.0, 80.0, 10.0), hold_time=0.73, dt=T)
