"""The sag study, the mechanisms and the error budget (cdpr.motion.budget, chapters 4–5)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import cdpr
from cdpr.motion import budget, sag


def test_thread_friction_by_hand():
    """μ T r_t / cos β >= T r: μ = cos 30° · 50 mm / 3 mm = 14.43."""
    assert sag.thread_friction_needed(0.05, 0.003) == pytest.approx(math.cos(math.pi / 6) * 50 / 3)
    assert sag.thread_friction_needed(0.05, 0.05, 0.0) == pytest.approx(1.0)
    with pytest.raises(ValueError, match="thread_radius"):
        sag.thread_friction_needed(0.05, 0.0)


def test_pd_offsets_are_load_over_p_in_each_unit():
    """Issue 12: 116–255° of drum under the degree reading (load 0.49–1.07 N·m, P = 0.2964 %/°)."""
    deg = sag.pd_offsets(reading="degrees")
    lo, hi = np.degrees(deg["vertical"])
    assert lo == pytest.approx(100 * 0.489 / 1.42 / 0.2964, rel=2e-3) and hi == pytest.approx(255, abs=1)
    rpm = sag.pd_offsets(reading="rpm")
    counts = sag.pd_offsets(reading="encoder counts")
    for name, (a, b) in deg.items():
        assert rpm[name][1] == pytest.approx(6 * b) and counts[name][1] == pytest.approx(360 / 4480 * b)
        assert 0 < a <= b
    r = cdpr.table1_robot().pulley_radius  # eq. 2: cable = r × drum angle
    for name, (a, b) in sag.pd_offsets(cable=True).items():
        assert (a, b) == pytest.approx((r * deg[name][0], r * deg[name][1]))


def test_mechanisms():
    mech = sag.mechanism_study(n=3)
    assert mech.peak_load == pytest.approx(1.0725, abs=1e-3)
    assert mech.peak_load_percent == pytest.approx(100 * 1.0725 / 1.42, abs=0.1)  # Table 3's 1.42 N·m stall torque
    assert mech.thread_mu_largest_thread == pytest.approx(math.cos(math.pi / 6))
    assert mech.friction.shape == mech.friction_worst.shape == (3,)
    assert mech.table4_integral_gains == (0.00034, 0.00598)


def test_budget_terms():
    terms = {b.term: b for b in budget.error_budget()}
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
    assert list(effects) == ["gravity", "effector_inertia", "drive_inertia", "effector_mass_at_drums",
                             "cable_stretch", "friction", "encoder_quantisation", "sampling"]
    assert effects["gravity"].name.startswith("gravity") and "m·a" in effects["effector_inertia"].name
    # m a / m g: the quintic's peak acceleration 10/√3 · L / T² against g
    peak = 10 / math.sqrt(3) * 0.2 / 4
    assert effects["effector_inertia"].sizes["horizontal"] == pytest.approx(100 * peak / cdpr.G)
