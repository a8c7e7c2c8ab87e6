"""The plots' one convention (``cdpr.plots``): every plot function takes ``ax=`` or ``axs=`` through one helper,
draws on the axes given and returns them; bad axes are refused with the parameter's name."""

from __future__ import annotations

import ast
import inspect

import matplotlib.pyplot as plt
import numpy as np
import pytest

import cdpr
from cdpr import plots
from cdpr.plots._common import _axes
from conftest import ROOT

pytestmark = pytest.mark.usefixtures("close_figures")

FUNCTIONS = [name for name in plots.__all__ if inspect.isfunction(getattr(plots, name))
             and name.startswith(("plot_", "draw_", "sizing_"))]


def test_there_are_the_chapters_plot_functions():
    assert len(FUNCTIONS) >= 21


@pytest.mark.parametrize("name", FUNCTIONS)
def test_every_plot_function_takes_ax_or_axs_and_says_what_it_returns(name):
    func = getattr(plots, name)
    params = inspect.signature(func).parameters
    assert ("ax" in params) != ("axs" in params), f"{name} takes neither ax nor axs (or both)"
    keyword = "ax" if "ax" in params else "axs"
    assert params[keyword].default is None
    assert "Returns\n    -------" in func.__doc__ and "The axes drawn on" in func.__doc__


def test_a_plot_draws_on_the_axes_given_and_returns_them():
    sweep = cdpr.control.spread_study(scales=[0.5, 1.0], amplitudes=(30.0,))
    fig, ax = plt.subplots()
    assert plots.plot_spread_sweep(sweep, ax=ax) is ax and ax.lines
    fig, axs = plt.subplots(3, 1)
    got = plots.plot_quintic(cdpr.quintic_profile(1.0, 1.0), axs=axs)
    assert got.shape == (3, 1) and list(got.flat) == list(axs) and len(fig.axes) == 3


def test_the_helper_makes_a_grid_or_reshapes_the_axes_given():
    grid = _axes(None, (2, 3), (4.0, 3.0))
    assert grid.shape == (2, 3) and len({ax.figure for ax in grid.flat}) == 1
    assert np.array_equal(_axes(list(grid.flat), (3, 2)), grid.reshape(3, 2))
    assert _axes(grid[0, 0])[0, 0] is grid[0, 0]


def test_the_helper_refuses_the_wrong_number_or_kind_of_axes():
    _, axs = plt.subplots(1, 2)
    with pytest.raises(ValueError, match=r"axs must hold 3 × 1 = 3 matplotlib Axes, got 2"):
        _axes(axs, (3, 1))
    with pytest.raises(ValueError, match=r"ax must hold 1 × 1 = 1"):
        _axes(axs, (1, 1))
    with pytest.raises(TypeError, match="axs must hold matplotlib Axes, got str"):
        _axes(["a", "b"], (1, 2))


def test_no_plot_module_imports_a_model_to_run():
    """The plots import the model subpackages for their types only (under TYPE_CHECKING): they draw records."""
    runs = []
    for path in sorted((ROOT / "src" / "cdpr" / "plots").glob("*.py")):
        for node in ast.parse(path.read_text()).body:  # module level, outside ``if TYPE_CHECKING:``
            if isinstance(node, ast.ImportFrom) and node.level == 2 and node.module != "units":
                runs.append(f"{path.name}: from ..{node.module} import {', '.join(a.name for a in node.names)}")
    assert not runs, runs
