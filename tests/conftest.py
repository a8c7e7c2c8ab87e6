"""Shared pytest fixtures and paths."""

from __future__ import annotations

from pathlib import Path

import pytest

import cdpr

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
