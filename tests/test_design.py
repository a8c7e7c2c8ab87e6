"""The design study of the paper's conclusions (cdpr.sizing.design); chapter 5's summary: test_comparisons."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

import cdpr
from cdpr.sizing import design
from references import CORRECTED, DEFAULT, h, worst_drop_load


@pytest.fixture(scope="module")
def grid():
    """Brute force: torque and smallest tension on a fine grid of dimension factors."""
    inp = cdpr.SizingInput()
    ks = np.linspace(inp.min_dimension_factor + 1e-3, 3.0, 1500)
    res = [cdpr.size_actuators(replace(inp, dimension_factor=k, min_tension_factor=0.0)) for k in ks]
    torque = np.array([r.torque for r in res])
    t_low = np.array([r.min_tension for r in res]) / (inp.payload * 9.81)
    return ks, torque, t_low


@pytest.mark.parametrize("payload, f, limit, binding", [
    (1.0, 0.1, 1.3, "torque"),  # Table 1 with a fixed torque limit
    (2.0, 0.1, 2.6, "torque"),  # the heavier payload of chapter 5
    (1.0, 0.45, 10.0, "min_tension"),  # a strong motor: the minimum tension sets the frame
])
def test_optimum_matches_brute_force(grid, payload, f, limit, binding):
    ks, torque_1kg, t_low = grid
    inp = cdpr.SizingInput(payload=payload, min_tension_factor=f)
    opt = cdpr.sizing.optimal_dimension_factor(inp, torque_limit=limit)
    ok = (torque_1kg * payload <= opt.torque_limit) & (t_low >= f)
    assert ok.any() and not ok[0]
    k_brute = ks[np.argmax(ok)]  # the smallest k of the grid meeting both constraints
    step = ks[1] - ks[0]
    assert k_brute - step <= opt.dimension_factor <= k_brute + 1e-9
    assert opt.binding == binding and opt.convention == "fixed"
    assert opt.torque <= opt.torque_limit * (1 + 1e-9)


@pytest.mark.parametrize("reading", cdpr.sizing.SIZING_READINGS)
def test_corner_limit_is_the_motor_line_at_the_peak_speed(reading):
    """Brute force over k: the corner point's motoring load τ/τ_s + ω/ω_0 (Table 3: 1.42 N·m, 150 rpm) ≤ 1.

    The default, along-path convention is tested against a closed form in test_dynamics."""
    inp = cdpr.SizingInput(reading=reading)
    opt = cdpr.sizing.optimal_dimension_factor(inp, convention="corner")
    ks = np.linspace(inp.min_dimension_factor + 1e-3, 2.0, 800)
    res = [cdpr.size_actuators(replace(inp, dimension_factor=k, min_tension_factor=0.0)) for k in ks]
    load = np.array([x.torque / 1.42 + x.speed_rpm / 150 for x in res])
    k_brute = ks[np.argmax(load <= 1)]
    assert k_brute - (ks[1] - ks[0]) <= opt.dimension_factor <= k_brute + 1e-9
    at = cdpr.size_actuators(replace(inp, dimension_factor=opt.dimension_factor))
    assert at.torque / 1.42 + at.speed_rpm / 150 == pytest.approx(1.0, abs=1e-6)
    assert opt.torque_limit == pytest.approx(1.42 * (1 - at.speed_rpm / 150), rel=1e-6)
    # Stricter than the stall torque, which gives a smaller frame.
    assert cdpr.sizing.optimal_dimension_factor(inp, torque_limit=1.42).dimension_factor < opt.dimension_factor
    with pytest.raises(ValueError, match="convention"):
        cdpr.sizing.optimal_dimension_factor(inp, convention="peak")


def test_heavier_payload_needs_a_larger_frame():
    light = cdpr.sizing.optimal_dimension_factor(cdpr.SizingInput(payload=1.0))
    heavy = cdpr.sizing.optimal_dimension_factor(cdpr.SizingInput(payload=2.0))
    assert heavy.dimension_factor > light.dimension_factor
    assert heavy.feasibility_boundary == pytest.approx(light.feasibility_boundary)


def test_min_tension_can_bind():
    opt = cdpr.sizing.optimal_dimension_factor(cdpr.SizingInput(min_tension_factor=0.45), torque_limit=10.0)
    assert opt.binding == "min_tension"
    assert opt.dimension_factor == pytest.approx(opt.feasibility_boundary)


def test_feasibility_boundary_is_where_the_smallest_tension_meets_f():
    inp = cdpr.SizingInput(min_tension_factor=0.2)
    k = design._feasibility_boundary(inp)
    assert design._min_side_tension(inp, k) == pytest.approx(0.2, abs=1e-6)
    with pytest.raises(ValueError, match="min_tension_factor"):
        cdpr.size_actuators(replace(inp, dimension_factor=k - 1e-3))


def test_torque_falls_with_the_frame_so_the_torque_minimiser_is_the_bound(grid):
    _, torque, _ = grid
    assert np.all(np.diff(torque) < 0)
    assert design._torque_minimising_dimension_factor(k_max=2.5) == pytest.approx(2.5, abs=1e-4)


_TALL = cdpr.SizingInput(workspace_length=0.4, workspace_height=0.6, x_initial=0.2, x_final=0.2, payload=3.0,
                         pulley_radius=0.02)


@pytest.mark.parametrize("inp", [cdpr.SizingInput(), _TALL], ids=["table1", "tall"])
def test_torque_falls_to_the_floor_of_fixed_cable_slopes(inp):
    floor = design._torque_floor(inp)
    ks = np.array([1.5, 3.0, 10.0, 100.0, 2000.0]) + inp.min_dimension_factor
    torque = np.array([design._required_torque(inp, k) for k in ks])
    assert np.all(np.diff(torque) < 0) and np.all(torque > floor)
    assert torque[-1] == pytest.approx(floor, rel=2e-3)
    assert floor > inp.payload * 9.81 * inp.pulley_radius / 2  # not vertical cables


def test_feasible_share_against_the_boundary():
    inp = cdpr.SizingInput()
    k_f = design._feasibility_boundary(inp)
    assert design._feasible_share(inp, k_f + 1e-3, 0.1) == 1.0
    assert design._feasible_share(inp, k_f - 0.03, 0.1) < 1.0
    assert design._feasible_share(inp, k_f - 0.03, 0.0) == 1.0
    with pytest.raises(ValueError, match="min_tension_factor"):
        design._feasible_share(inp, 1.42, -0.1)


def test_study_shapes_scalings_boundaries_and_optima():
    sw = cdpr.sizing.design_study(dimension_factors=[1.3, 1.42, 2.0], min_tension_factors=[0.0, 0.3],
                                  payloads=[1.0, 1.5])
    assert sw.torque.shape == (2, 3) and sw.feasible_share.shape == (2, 3)
    np.testing.assert_allclose(sw.torque[1], 1.5 * sw.torque[0])
    assert sw.torque[0, 1] == pytest.approx(cdpr.size_actuators().torque)
    assert np.all(sw.feasible_share[0] == 1.0) and sw.feasible_share[1, 0] < 1.0
    # f = 0 is slack at the geometric minimum; f = 0.3 binds where the smallest tension is 0.3 m g
    inp = cdpr.SizingInput()
    assert sw.feasibility_boundary[0] == pytest.approx(inp.min_dimension_factor, rel=1e-8)
    assert design._min_side_tension(inp, sw.feasibility_boundary[1]) == pytest.approx(0.3, abs=1e-6)
    assert [o.payload for o in sw.optima] == [1.0, 1.5]
    assert sw.optima[1].dimension_factor > sw.optima[0].dimension_factor
    assert sw.torque_minimising_dimension_factor == pytest.approx(2.0, abs=1e-4)  # the upper end: no interior optimum


def test_torque_boundary_tension_is_the_smallest_tension_there():
    """Against eq. 4 itself: both sides' tensions (cdpr.cable_tensions) on a grid of the desired workspace, edges
    and corners included, at the frame of the torque boundary, in units of m g."""
    opt = cdpr.sizing.optimal_dimension_factor()
    at = replace(cdpr.SizingInput(), dimension_factor=opt.torque_boundary)
    x_lo, x_hi, y_lo, y_hi = at.bounds()
    x, y = np.meshgrid(np.linspace(x_lo, x_hi, 61), np.linspace(y_lo, y_hi, 61))
    smallest = min(t.min() for t in cdpr.cable_tensions(at.robot(), x, y, at.payload)) / (at.payload * 9.81)
    assert opt.torque_boundary_tension == pytest.approx(smallest, rel=1e-9)
    assert opt.torque_boundary_tension > cdpr.SizingInput().min_tension_factor  # f does not bind (chapter 5)
    assert opt.torque_boundary_tension > cdpr.SizingInput().min_tension_factor  # f does not bind (chapter 5)


def test_no_feasible_frame_raises():
    with pytest.raises(ValueError, match="dimension factor"):
        cdpr.sizing.optimal_dimension_factor(torque_limit=0.1, k_max=3.0)
    with pytest.raises(ValueError, match="torque_limit"):
        design._torque_boundary(torque_limit=-1.0)


def test_floor_angle_and_vertical_torque_by_hand():
    # Table 1: a 0.9 m × 0.3 m workspace, so tan θ = 2·0.3/0.9 = 2/3 and sin θ = 2/√13; 1 kg on a 5 cm drum:
    # vertical cables hold 9.81/2 N each, 0.245 25 N·m, and the floor is that over sin θ.
    inp = cdpr.SizingInput()
    assert design._floor_cable_angle(inp) == pytest.approx(math.atan(2 / 3))
    assert design._vertical_cable_torque(inp) == pytest.approx(0.24525)
    assert design._torque_floor(inp) == pytest.approx(0.24525 * 13**0.5 / 2)
    study = cdpr.sizing.design_study(inp, dimension_factors=[1.42], min_tension_factors=[0.1], payloads=[1.0])
    assert (study.floor_cable_angle, study.vertical_cable_torque, study.torque_floor) == (
        pytest.approx(math.atan(2 / 3)), pytest.approx(0.24525), pytest.approx(0.24525 * 13**0.5 / 2))


@pytest.mark.parametrize("inp, y0, printed, mass", [(DEFAULT, 0.0, True, 1.0), (CORRECTED, h / 2, False, 1.0),
                                                     (replace(DEFAULT, payload=2.0), 0.0, True, 2.0)],
                         ids=["paper", "corrected", "paper-2kg"])
def test_along_path_k_star_against_the_closed_form(inp, y0, printed, mass):
    """k* (along the path, Table 1's f = 0.1 not binding) is where the hand worst load of the drop run both ways
    reaches 1 (brentq on the closed form); the corner convention gives a larger k."""
    from scipy.optimize import brentq

    k_hand = brentq(lambda k: worst_drop_load(y0, printed, k, mass) - 1.0, 1.3, 3.0, xtol=1e-10)
    opt = cdpr.sizing.optimal_dimension_factor(inp)
    assert opt.convention == "along-path" and opt.binding == "torque"
    assert opt.dimension_factor == pytest.approx(k_hand, abs=1e-6)
    corner = cdpr.sizing.optimal_dimension_factor(inp, convention="corner")
    assert corner.convention == "corner" and corner.dimension_factor > opt.dimension_factor


def test_along_path_k_star_referee_value():
    assert cdpr.sizing.optimal_dimension_factor().dimension_factor == pytest.approx(1.418, abs=5e-4)
