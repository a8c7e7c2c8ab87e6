"""Cable stretch (cdpr.model.elasticity)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

import cdpr
from cdpr.model import elasticity as el
from cdpr.motion.simulation import _stretch_from_start


@pytest.fixture(scope="module")
def robot():
    return cdpr.table1_robot()


def test_nylon_line_stiffness(robot):
    assert robot.cable_stiffness == pytest.approx(2.5e9 * np.pi * 0.25e-3**2)
    assert robot.cable_area == pytest.approx(np.pi * 0.25e-3**2)
    lo, hi = cdpr.Robot.NYLON_66_MODULUS_RANGE
    assert (lo, hi) == (1.59e9, 3.79e9)  # Callister & Rethwisch, Table B.2, nylon 6,6
    assert lo <= robot.cable_modulus <= hi


@pytest.mark.parametrize("stiffer", [100.0, 1000.0])
def test_jacobian_matches_the_exact_equilibrium_for_a_stiff_line(robot, stiffer):
    """The first order's relative error falls like the compliance."""
    stiff = replace(robot, cable_modulus=2.5e9 * stiffer)
    x, y = np.meshgrid(np.linspace(0.2, 1.0, 9), np.linspace(0.0, 0.3, 7))
    exact = np.hypot(*el._stretch_error(stiff, x, y, 1.0))
    lin = np.hypot(*el._stretch_error(stiff, x, y, 1.0, method="jacobian"))
    np.testing.assert_allclose(lin, exact, rtol=3.0 / stiffer)


def test_exact_solution_is_an_equilibrium(robot):
    x, y = 0.4, 0.2
    dx, dy = el._stretch_error(robot, x, y, 1.0)
    px, py = x + float(dx), y + float(dy)
    tl, tr = el.cable_tensions(robot, px, py, 1.0)
    ll, lr = el.inverse_kinematics(robot, px, py)
    l0l, l0r = el.inverse_kinematics(robot, x, y)
    ea, extra = 2.5e9 * np.pi * 0.25e-3**2, robot.frame_height
    assert ll - l0l == pytest.approx(0.5 * tl * (ll + extra) / ea, rel=1e-8)
    assert lr - l0r == pytest.approx(0.5 * tr * (lr + extra) / ea, rel=1e-8)


def test_first_order_error_scales_with_compliance(robot):
    soft = replace(robot, cable_modulus=1.25e9)
    a = np.hypot(*el._stretch_error(robot, 0.5, 0.1, 1.0, method="jacobian"))
    b = np.hypot(*el._stretch_error(soft, 0.5, 0.1, 1.0, method="jacobian"))
    assert b == pytest.approx(2 * a)


def test_map_sags_and_is_mirror_symmetric(robot):
    m = el.stretch_map(robot, 1.0, robot.desired_workspace(0.9, 0.3), n=21)
    assert np.all(m.dy < 0)
    np.testing.assert_allclose(m.dx, -m.dx[:, ::-1], atol=1e-12)
    np.testing.assert_allclose(m.magnitude, np.hypot(m.dx, m.dy))
    # the sag grows towards the pulley line, where cables are shallow
    assert m.magnitude[-1].min() > m.magnitude[0].max()
    # at given centres: the grid's own values (the same equilibrium, point by point)
    at = el.stretch_map(robot, 1.0, x=m.x[[0, -1], [3, 7]], y=m.y[[0, -1], [3, 7]])
    np.testing.assert_allclose(at.dy, m.dy[[0, -1], [3, 7]], rtol=1e-9, atol=1e-12)
    # the map's tensions are eq. 4–6's at the commanded centres, all positive inside the desired workspace
    np.testing.assert_array_equal(m.t_left, el.cable_tensions(robot, m.x, m.y, 1.0)[0])
    assert m.mask.all() and m.area == pytest.approx(m.cell_area * m.x.size) and np.isnan(at.area)


def test_no_mass_no_stretch(robot):
    np.testing.assert_allclose(np.stack(el._stretch_error(robot, 0.6, 0.1, 0.0)), 0.0, atol=1e-12)


def test_along_path_is_relative_to_the_start(robot):
    x = np.linspace(0.5, 0.7, 11)
    dx, dy = _stretch_from_start(robot, np.stack([x, np.full_like(x, 0.15)]), 1.0)
    assert dx[0] == 0 and dy[0] == 0 and np.hypot(dx, dy).max() > 0


@pytest.mark.parametrize("kwargs, match", [
    ({"extra_length": -1.0}, "extra_length"),
    ({"method": "guess"}, "method"),
])
def test_bad_input_raises(robot, kwargs, match):
    with pytest.raises(ValueError, match=match):
        el._stretch_error(robot, np.array([0.6]), np.array([0.25]), 1.0, **kwargs)
    with pytest.raises(ValueError, match="converge"):
        el._stretch_error(replace(robot, cable_modulus=1e5, cable_diameter=0.1e-3), np.array([0.6]),
                          np.array([0.25]), 1.0)


@pytest.mark.parametrize("line, match", [({"cable_modulus": -1.0}, "cable_modulus.*Pa"),
                                         ({"cable_diameter": 0.0}, "cable_diameter"),
                                         ({"cable_modulus": np.nan}, "cable_modulus")])
def test_bad_stiffness_raises(robot, line, match):
    with pytest.raises(ValueError, match=match):
        replace(robot, **line)


def test_map_bounds_checked(robot):
    with pytest.raises(ValueError, match="bounds"):
        el.stretch_map(robot, 1.0, (0.0, 1.0, 0.0, 0.3))
    for given in ({}, {"bounds": (0.3, 1.1, 0.1, 0.4), "x": 0.7, "y": 0.2}):
        with pytest.raises(ValueError, match="either bounds"):
            el.stretch_map(robot, 1.0, **given)
