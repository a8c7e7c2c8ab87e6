"""The velocity analysis of §2.3 derived in sympy, and the paper's printed equations checked.

The inverse kinematics (eq. 1–2) is written once, symbolically; the inverse
Jacobian (eq. 7–8) follows by differentiating it in time, as the paper
describes, and is lambdified to numpy (:func:`inverse_jacobian_symbolic`).
:func:`equation_study` sets the paper's eq. 8 or eq. 4 *as printed* beside the
derivation, term by term (an :class:`EquationStudy`), and finds which symbol
substitutions turn the printed terms into the derived ones.

Symbols (all real; the dimensions positive): ``x, y`` effector centre (m),
``W, H`` frame, ``w, h`` effector, ``r`` drum radius (m), ``m`` mass (kg),
``g`` gravity (m/s²), ``t`` time (s); ``L1, L2, L3`` stand for the cable
lengths in displayed formulas.
"""

from __future__ import annotations

import functools
import itertools
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp
from numpy.typing import ArrayLike, NDArray

from .._validate import one_of
from .robot import Robot

__all__ = ["inverse_jacobian_symbolic", "derivation_latex", "EquationStudy", "equation_study"]

x, y, t = sp.symbols("x y t", real=True)
W, H, w, h, r, m, g = sp.symbols("W H w h r m g", positive=True)
L1, L2, L3 = sp.symbols("L_1 L_2 L_3", positive=True)

_ARGS = (x, y, W, H, w, h, r)


def _cable_lengths() -> tuple[sp.Expr, sp.Expr]:
    """Eq. 1: the left (L1 = L2) and right (L3 = L4) cable lengths in x, y, W, H, w, h."""
    d = H - (y + h / 2)
    return sp.sqrt((x - w / 2) ** 2 + d**2), sp.sqrt((W - (x + w / 2)) ** 2 + d**2)


def _with_length_symbols(expr: sp.Expr) -> sp.Expr:
    """Write the square roots of eq. 1 in ``expr`` as the symbols L1 and L3."""
    l1, l3 = _cable_lengths()
    return sp.factor_terms(expr.subs({l1: L1, l3: L3}))


def _lengths_substituted(expr: sp.Expr) -> sp.Expr:
    """Replace L1, L2 (= L1 by eq. 1) and L3 by their eq. 1 expressions."""
    l1, l3 = _cable_lengths()
    return expr.subs({L1: l1, L2: l1, L3: l3})


def _inverse_jacobian_by_differentiation() -> sp.Matrix:
    """Eq. 7–8 derived as the paper says: eq. 1–2 differentiated in time.

    With x(t), y(t): q_i = (L_i(t) - L_i(0)) / r, so q̇_i = L̇_i / r, a linear
    form in ẋ and ẏ whose coefficients are the rows of J⁻¹ (rad/m). The
    entries keep eq. 1's square roots, unsimplified.
    """
    xt, yt = sp.Function("x")(t), sp.Function("y")(t)
    xd, yd = sp.symbols("xdot ydot", real=True)
    rows = []
    for length in _cable_lengths():
        q = (length.subs({x: xt, y: yt}) - length.subs({x: xt.subs(t, 0), y: yt.subs(t, 0)})) / r
        qdot = sp.diff(q, t).subs({sp.Derivative(xt, t): xd, sp.Derivative(yt, t): yd}).subs({xt: x, yt: y})
        rows.append([sp.diff(qdot, xd), sp.diff(qdot, yd)])
    return sp.Matrix(rows)


@functools.cache
def _jinv_numpy() -> Callable[..., Any]:
    return sp.lambdify(_ARGS, _inverse_jacobian_by_differentiation(), modules="numpy")


def inverse_jacobian_symbolic(robot: Robot, x: ArrayLike, y: ArrayLike) -> NDArray[np.float64]:
    """The sympy-derived J⁻¹, lambdified, at effector centres (x, y) (m).


    Parameters
    ----------
    robot : Robot
    x, y : array_like
        Effector centres (m); broadcast.
    Returns
    -------
    ndarray, shape (..., 2, 2)
        In rad/m; same layout as :func:`cdpr.model.kinematics.inverse_jacobian`.
    """
    x, y = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
    with np.errstate(divide="ignore", invalid="ignore"):
        rows = _jinv_numpy()(x, y, robot.frame_width, robot.frame_height, robot.effector_width,
                             robot.effector_height, robot.pulley_radius)
    return np.stack([np.stack([np.broadcast_to(e, x.shape) for e in row], axis=-1) for row in rows], axis=-2)


def _paper_eq8() -> sp.Matrix:
    """The paper's eq. 8 exactly as printed, in x, y, W, H, w, h, r, L1, L2 (rad/m)."""
    return sp.Matrix([[(x - w) / (L1 * r), (y + h - H) / (L1 * r)],
                      [(x + w - W) / (L2 * r), (y + h - H) / (L2 * r)]])


def _tensions_expr(theta1: sp.Expr | None = None, theta3: sp.Expr | None = None) -> tuple[sp.Expr, sp.Expr]:
    """Eq. 5–6 solved: per-side tensions (N) ``(Tt_i, Tt_d) = A⁻¹ [0, m g]``.

    ``theta1``, ``theta3`` default to the cable angles of eq. 4 with w/2 (the
    corrected reading), written with ``atan2`` of the cable legs.
    """
    a, b, d = x - w / 2, W - (x + w / 2), H - (y + h / 2)
    theta1 = sp.atan2(d, -a) if theta1 is None else theta1
    theta3 = sp.atan2(d, b) if theta3 is None else theta3
    A = sp.Matrix([[sp.cos(theta1), sp.cos(theta3)], [sp.sin(theta1), sp.sin(theta3)]])
    tl, tr = A.LUsolve(sp.Matrix([0, m * g]))
    return tl, tr


_Term = tuple[str, sp.Expr, sp.Expr, sp.Expr, dict, bool, bool, str]


@dataclass(frozen=True)
class EquationStudy:
    """A paper's equation set beside its derivation, term by term (:func:`equation_study`): one entry per term in
    each field.

    Attributes
    ----------
    equation : str
        The paper's equation, ``"eq. 4"`` or ``"eq. 8"``.
    terms : tuple of str
        LaTeX name of each term, e.g. ``"J^{-1}_{11}"``.
    printed : tuple of sympy.Expr
        Each term as the paper prints it (sympy may reorder it, e.g. ``W - (x + W/2)`` shows as ``W/2 - x``).
    corrected : tuple of sympy.Expr
        The printed term with its ``corrections`` applied where the paper has the typo.
    derived : tuple of sympy.Expr
        The term derived here.
    corrections : tuple of dict
        Substitutions that turn ``printed`` into ``corrected`` (e.g. ``{w: w/2}``), for display.
    printed_equal : tuple of bool
        Whether the printed term equals the derived one (checked at a generic numeric pose).
    corrected_equal : tuple of bool
        Whether the corrected term equals the derived one identically (sympy ``simplify`` of the difference is 0).
    explanations : tuple of str
        What each term's corrections mean, in words.
    """

    equation: str
    terms: tuple[str, ...]
    printed: tuple[sp.Expr, ...]
    corrected: tuple[sp.Expr, ...]
    derived: tuple[sp.Expr, ...]
    corrections: tuple[dict, ...]
    printed_equal: tuple[bool, ...]
    corrected_equal: tuple[bool, ...]
    explanations: tuple[str, ...]

    def markdown(self) -> str:
        """A narrow markdown table of the terms: term, as printed, derived, verdict.

        The verdict says whether the printed term equals the derived one and, if not, which substitution makes it
        equal. Formulas are inline math with the cable lengths written as L1, L3; those too long for a table
        column are replaced by '(long expression)'.
        """
        lines = ["| Term | As printed | Derived | Verdict |", "|:--|:--|:--|:--|"]
        for k, term in enumerate(self.terms):
            fix = ", ".join(rf"${sp.latex(a)} \to {sp.latex(b)}$" for a, b in self.corrections[k].items())
            verdict = ("equal as printed" if self.printed_equal[k] else
                       f"differs; equal after {fix}" if self.corrected_equal[k] else
                       "differs, and no substitution tried fixes it")
            lines.append(f"| ${term}$ | {_short_latex(self.printed[k])} | {_short_latex(self.derived[k])} "
                         f"| {verdict} |")
        return "\n".join(lines)


#: A generic pose and robot (no symmetry, effector below and between the
#: pulleys) for numeric inequality checks.
_GENERIC = {x: sp.Rational(37, 100), y: sp.Rational(11, 100), W: sp.Rational(13, 10), H: sp.Rational(9, 20),
            w: sp.Rational(3, 25), h: sp.Rational(1, 25), r: sp.Rational(1, 20), m: 1, g: sp.Rational(981, 100)}


def _same(e1: sp.Expr, e2: sp.Expr, prepare: Callable[[sp.Expr], sp.Expr]) -> tuple[bool, bool]:
    """(numerically equal at the generic pose, identically equal)."""
    diff = prepare(e1) - prepare(e2)
    numeric = abs(complex(sp.N(diff.subs(_GENERIC), 30))) < 1e-12
    return numeric, numeric and sp.simplify(diff) == 0


_EQ8_WHY = {
    w: "w appears where eq. 1 has w/2: the cables attach at the effector's corners, half a width from its centre",
    h: "h appears where eq. 1 has h/2: the corners are half a height above the centre",
    L2: "L2 appears where L3 belongs: L2 = L1 is the left cable, but the second row differentiates the right "
        "cable, L3 = L4 (the two agree only on the centreline x = W/2)",
}


def _eq8_terms() -> list[_Term]:
    """The paper's eq. 8, term by term, against the derived J⁻¹ (rad/m).

    For each term, the smallest set among the substitutions w → w/2,
    h → h/2 and L2 → L3 that makes the printed term identical to the derived
    one is found by trying every subset, smallest first.
    """
    derived = _inverse_jacobian_by_differentiation()
    printed = _paper_eq8()
    names = [["J^{-1}_{11}", "J^{-1}_{12}"], ["J^{-1}_{21}", "J^{-1}_{22}"]]
    candidates = {w: w / 2, h: h / 2, L2: L3}
    rows = []
    for i in range(2):
        for j in range(2):
            p, dv = printed[i, j], derived[i, j]
            present = [s for s in candidates if p.has(s)]
            subsets = [c for k in range(len(present) + 1) for c in itertools.combinations(present, k)]
            for subset in subsets:
                corr = {s: candidates[s] for s in subset}
                fixed = p.subs(corr, simultaneous=True)
                exact = _same(fixed, dv, _lengths_substituted)[1]
                if exact:
                    break
            printed_equal = _same(p, dv, _lengths_substituted)[0]
            why = "; ".join(_EQ8_WHY[s] for s in corr) or "as printed"
            rows.append((names[i][j], p, fixed, _with_length_symbols(dv), corr, printed_equal, exact, why))
    return rows


def _eq4_terms() -> list[_Term]:
    """The paper's eq. 4 (cable angles) and the tensions it implies, against the derivation.

    Eq. 4 prints ``x - W/2`` and ``W - (x + W/2)`` in the arctangents'
    denominators; the cable legs of eq. 1 are ``x - w/2`` and
    ``W - (x + w/2)``. Compared are cos θ and sin θ of each cable and the
    per-side tensions of eq. 6 built on them. The identities are proved for
    an effector between and below the pulleys (x - w/2 > 0,
    W - x - w/2 > 0, H - y - h/2 > 0), where eq. 4's ``atan`` is the
    geometric angle.
    """
    def angles(p: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
        return sp.pi - sp.atan((H - (y + h / 2)) / (x - p)), sp.atan((H - (y + h / 2)) / (W - (x + p)))

    l1, l3 = _cable_lengths()
    a, b, d = x - w / 2, W - (x + w / 2), H - (y + h / 2)
    derived = [-a / l1, d / l1, b / l3, d / l3, m * g * b * l1 / (d * (W - w)), m * g * a * l3 / (d * (W - w))]
    names = [r"\cos\theta_1", r"\sin\theta_1", r"\cos\theta_3", r"\sin\theta_3", "Tt_i", "Tt_d"]

    def terms(p: sp.Expr) -> list[sp.Expr]:
        t1, t3 = angles(p)
        return [sp.cos(t1), sp.sin(t1), sp.cos(t3), sp.sin(t3), *_tensions_expr(t1, t3)]

    pa, pb, pd = sp.symbols("a b d", positive=True)
    to_legs = {x: pa + w / 2, W: pa + pb + w, y: H - h / 2 - pd}
    why = "W/2 (half the frame) appears where eq. 1 has w/2 (half the effector)"
    rows = []
    for name, printed, fixed, dv in zip(names, terms(W / 2), terms(w / 2), derived, strict=True):
        printed_equal = _same(printed, dv, lambda e: e)[0]
        exact = sp.simplify(fixed.subs(to_legs) - dv.subs(to_legs)) == 0
        rows.append((name, printed, fixed, dv, {W / 2: w / 2}, printed_equal, exact, why))
    return rows


def equation_study(equation: str) -> EquationStudy:
    """The paper's eq. 4 (cable angles and the tensions they imply) or eq. 8 (J⁻¹) as printed, term by term,
    against the derivation.

    Eq. 8: for each term, the smallest set among the substitutions w → w/2, h → h/2 and L2 → L3 that makes the
    printed term identical to the derived one, found by trying every subset, smallest first. Eq. 4 prints
    ``x - W/2`` and ``W - (x + W/2)`` in the arctangents' denominators where the cable legs of eq. 1 are
    ``x - w/2`` and ``W - (x + w/2)``: compared are cos θ and sin θ of each cable and the per-side tensions of
    eq. 6 built on them, proved for an effector between and below the pulleys (x - w/2 > 0, W - x - w/2 > 0,
    H - y - h/2 > 0), where eq. 4's ``atan`` is the geometric angle.

    Parameters
    ----------
    equation : {"eq. 4", "eq. 8"}
        The paper's equation.

    Returns
    -------
    EquationStudy
    """
    one_of("equation", equation, ("eq. 4", "eq. 8"))
    rows = _eq4_terms() if equation == "eq. 4" else _eq8_terms()
    return EquationStudy(equation, *(tuple(column) for column in zip(*rows, strict=True)))


def derivation_latex() -> list[tuple[str, str]]:
    """The §2.3 derivation as ``(caption, LaTeX)`` steps, for display.

    Steps: eq. 1 (lengths), eq. 2 (angles), the time derivative, the
    resulting J⁻¹ with L1 and L3 written as symbols, and eq. 8 as printed.
    """
    l1, l3 = _cable_lengths()
    jinv = _inverse_jacobian_by_differentiation().applyfunc(_with_length_symbols)
    xd, yd = sp.symbols(r"\dot{x} \dot{y}")
    rates = []
    for i, length in ((0, L1), (1, L3)):
        num = sp.collect(sp.expand((jinv[i, 0] * xd + jinv[i, 1] * yd) * length * r), [xd, yd])
        rates.append(rf"\dot q_{i + 1} &= \frac{{\dot L_{2 * i + 1}}}{{r}} = "
                     rf"\frac{{{sp.latex(num)}}}{{{sp.latex(length * r)}}}")
    return [
        ("Eq. 1, cable lengths", _aligned([rf"L_1 = L_2 &= {sp.latex(l1)}", rf"L_3 = L_4 &= {sp.latex(l3)}"])),
        ("Eq. 2, motor angles", r"q_i(t) = \frac{L_i(x(t), y(t)) - L_i(x(0), y(0))}{r}"),
        ("Time derivative of eq. 2 (chain rule, by sympy)", _aligned(rates)),
        ("Inverse Jacobian, derived", rf"\mathbf{{J}}^{{-1}} = {sp.latex(jinv)}"),
        ("Eq. 8 as printed", rf"\mathbf{{J}}^{{-1}}_\text{{paper}} = {sp.latex(_paper_eq8())}"),
    ]


def _aligned(lines: list[str]) -> str:
    """Display lines stacked in an ``aligned`` block (aligned at their first ``&``, if any)."""
    return r"\begin{aligned}" + r" \\ ".join(lines) + r"\end{aligned}"


def _short_latex(expr: sp.Expr, max_ops: int = 30) -> str:
    """Inline LaTeX of ``expr`` with cable lengths as L1/L3 symbols, or '(long)' when too long to show."""
    expr = _with_length_symbols(expr)
    return f"${sp.latex(expr)}$" if sp.count_ops(expr) < max_ops else "(long expression)"
