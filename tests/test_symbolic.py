"""The sympy derivation of §2.3 and the checks of the paper's printed eq. 4 and eq. 8."""

from __future__ import annotations

import numpy as np
import sympy as sp
from hypothesis import given, settings

import cdpr
from cdpr.model import symbolic as S
from references import robots_and_poses

# The names and assumptions cdpr.model.symbolic states in its docstring (sympy symbols are equal by both).
X, Y = sp.symbols("x y", real=True)
W, H, w, h, r, M, G = sp.symbols("W H w h r m g", positive=True)
L1, L2, L3 = sp.symbols("L_1 L_2 L_3", positive=True)

# Typed here, independent of cdpr.model.symbolic: eq. 1's cable lengths (centre (x, y), corners at ±w/2, ±h/2), their
# Jacobian over r by sympy's Matrix.jacobian, and eq. 8 exactly as the paper prints it.
_D = H - (Y + h / 2)
LENGTHS = sp.Matrix([sp.sqrt((X - w / 2) ** 2 + _D**2), sp.sqrt((W - (X + w / 2)) ** 2 + _D**2)])
JACOBIAN = LENGTHS.jacobian([X, Y]) / r
PRINTED_EQ8 = sp.Matrix([[(X - w) / (L1 * r), (Y + h - H) / (L1 * r)],
                         [(X + w - W) / (L2 * r), (Y + h - H) / (L2 * r)]])


@settings(max_examples=150, deadline=None)
@given(robots_and_poses())
def test_symbolic_and_numeric_inverse_jacobians_agree(case):
    robot, x, y = case
    np.testing.assert_allclose(S.inverse_jacobian_symbolic(robot, x, y), cdpr.inverse_jacobian(robot, x, y),
                               rtol=1e-12, atol=1e-12)


def test_symbolic_jacobian_broadcasts_like_the_numeric_one():
    robot = cdpr.table1_robot()
    x = np.linspace(0.2, 1.0, 4)[None, :]
    y = np.linspace(0.05, 0.3, 3)[:, None]
    np.testing.assert_allclose(S.inverse_jacobian_symbolic(robot, x, y), cdpr.inverse_jacobian(robot, x, y),
                               rtol=1e-12, atol=1e-12)


def test_time_derivative_and_matrix_jacobian_agree_identically():
    """The derivation through d/dt of eq. 2 against sympy's Matrix.jacobian of eq. 1 typed here, over r."""
    diff = S._inverse_jacobian_by_differentiation() - JACOBIAN
    assert diff.applyfunc(sp.simplify) == sp.zeros(2, 2)


def test_eq8_as_printed_differs_in_every_term_and_the_named_substitutions_fix_it():
    study = S.equation_study("eq. 8")
    assert study.terms == ("J^{-1}_{11}", "J^{-1}_{12}", "J^{-1}_{21}", "J^{-1}_{22}")
    assert not any(study.printed_equal)
    assert all(study.corrected_equal)
    assert study.corrections == ({w: w / 2}, {h: h / 2}, {w: w / 2, L2: L3}, {h: h / 2, L2: L3})


def test_eq8_second_row_needs_both_substitutions():
    """The L2 → L3 fix alone, or the w, h fix alone, leaves the second row wrong; both together fix it.

    Printed eq. 8 and the Jacobian of eq. 1 are typed in this file (PRINTED_EQ8, JACOBIAN)."""
    assert S._paper_eq8() == PRINTED_EQ8  # the package's transcription is the paper's print
    l1, l3 = LENGTHS
    pose = {X: 0.37, Y: 0.11, W: 1.3, H: 0.45, w: 0.12, h: 0.04, r: 0.05}
    for j, half in ((0, {w: w / 2}), (1, {h: h / 2})):
        for partial in (half, {L2: L3}, {**half, L2: L3}):
            diff = PRINTED_EQ8[1, j].subs(partial, simultaneous=True) - JACOBIAN[1, j]
            value = float(diff.subs({L1: l1, L2: l1, L3: l3}).subs(pose))
            if len(partial) == 2:
                assert abs(value) < 1e-12
            else:
                assert abs(value) > 1e-3


def test_eq4_as_printed_is_wrong_and_w_over_2_fixes_angles_and_tensions():
    study = S.equation_study("eq. 4")
    assert study.terms[-2:] == ("Tt_i", "Tt_d")
    assert not any(study.printed_equal)
    assert all(study.corrected_equal)


def test_symbolic_tensions_match_the_package():
    tl, tr = S._tensions_expr()
    robot = cdpr.table1_robot()
    vals = {X: 0.4, Y: 0.2, W: robot.frame_width, H: robot.frame_height, w: robot.effector_width,
            h: robot.effector_height, M: 1.0, G: cdpr.model.GRAVITY}
    ours = cdpr.cable_tensions(robot, 0.4, 0.2, 1.0)
    np.testing.assert_allclose([float(tl.subs(vals)), float(tr.subs(vals))], ours, rtol=1e-12)


@settings(max_examples=100, deadline=None)
@given(robots_and_poses())
def test_numeric_printed_eq8_equals_the_sympy_printed_eq8(case):
    """cdpr.inverse_jacobian(..., printed=True) (numpy, the 'paper' sizing reading) against eq. 8 as printed, typed in
    this file, with L1 = L2 the left cable's length of eq. 1."""
    robot, x, y = case
    vals = {X: x, Y: y, W: robot.frame_width, H: robot.frame_height, w: robot.effector_width,
            h: robot.effector_height, r: robot.pulley_radius}
    left = LENGTHS[0].subs(vals)
    want = np.array(PRINTED_EQ8.subs({L1: left, L2: left}).subs(vals).evalf(), dtype=float)
    np.testing.assert_allclose(cdpr.inverse_jacobian(robot, x, y, printed=True), want, rtol=1e-10, atol=1e-12)


def test_latex_outputs_are_strings_naming_the_steps():
    steps = S.derivation_latex()
    assert [c for c, _ in steps][0].startswith("Eq. 1") and all(r"\frac" in t or "sqrt" in t for _, t in steps)


def test_comparison_markdown_is_a_four_column_table_with_one_row_per_term():
    study = S.equation_study("eq. 8")
    table = study.markdown().splitlines()
    assert len(table) == 2 + len(study.terms) and all(line.count("|") == 5 for line in table)
    assert "L_{2} \\to L_{3}" in table[-1] and "equal after" in table[-1]


def test_derivation_steps_put_each_cable_on_its_own_line():
    steps = dict(S.derivation_latex())
    for caption in ("Eq. 1, cable lengths", "Time derivative of eq. 2 (chain rule, by sympy)"):
        assert steps[caption].startswith(r"\begin{aligned}") and steps[caption].count(r"\\ ") == 1


def test_printed_eq4_makes_the_statics_singular_at_every_pose():
    d = H - (Y + h / 2)
    t1, t3 = sp.pi - sp.atan(d / (X - W / 2)), sp.atan(d / (W - (X + W / 2)))
    assert sp.simplify(sp.cos(t1) * sp.sin(t3) - sp.sin(t1) * sp.cos(t3)) == 0
