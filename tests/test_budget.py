"""Tests of ``cdpr.motion.budget``: what the payload does to the paper's moves: every effect on the drums sized, and the
error budget (ch. 4–5)."""

from __future__ import annotations

import math

import pytest

import cdpr
from cdpr.motion import budget
from references import study_rows


def test_budget_terms():
    terms = {b.name: b for b in study_rows(budget.error_budget())}
    assert len(terms) == 8
    stretch = terms["cable stretch (assumed 0.5 mm nylon line)"]
    # on the axis of symmetry the sag stays on the path: no deviation, only an end-point error
    assert stretch.errors["vertical"].deviation < 1e-9 and stretch.errors["vertical"].end > 0
    loaded = terms["payload load on the drums (Table 4's PD, degree reading)"].errors
    assert terms["load and the 0.2 s gap"].errors["horizontal"].deviation > loaded["horizontal"].deviation
    for term in terms.values():
        assert set(term.errors) == {"horizontal", "diagonal", "vertical"}
        assert all(e.deviation >= 0 and e.end >= 0 for e in term.errors.values())


def test_effects_list():
    effects = budget.load_effects()
    assert list(effects.sizes) == ["gravity", "effector_inertia", "drive_inertia", "effector_mass_at_drums",
                                   "cable_stretch", "friction", "encoder_quantisation", "sampling"]
    assert len(effects.cases) == len(effects.measure) == len(effects.modelled) == len(effects.paper) == 8
    assert effects.cases[0].startswith("gravity") and "m·a" in effects.cases[1]
    assert effects.moves == ("horizontal", "diagonal", "vertical") and effects.deviation.size == 0
    # m a / m g: the quintic's peak acceleration 10/√3 · L / T² against g
    peak = 10 / math.sqrt(3) * 0.2 / 4
    assert effects.sizes["effector_inertia"]["horizontal"] == pytest.approx(100 * peak / cdpr.model.GRAVITY)
    lo, hi = effects.sizes["gravity"]["horizontal"]
    assert effects.cell(0, "horizontal") == f"{lo:.2f}–{hi:.2f}"
    assert effects.cell(5, "horizontal") == "—"  # friction: unknown
