"""Figures of §3.3.1: step data, fitted models, residuals, fit against encoder and noise.

Every figure of the synthetic data says so in its title.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from matplotlib.axes import Axes
from numpy.typing import ArrayLike, NDArray

if TYPE_CHECKING:
    from ..identification.fitting import FitResult
    from ..identification.stepdata import StepData

from ..units import deg_s_to_rpm, rpm_to_deg_s
from ._common import _axes

__all__ = ["plot_step_data", "plot_fit_sensitivity"]


def plot_step_data(data: StepData, responses: Mapping[str, ArrayLike] | None = None,
                   title: str = "Synthetic step experiment", axs: Sequence[Axes] | None = None) -> NDArray[Any]:
    """One experiment: its PWM input and eq. 10 speed, or its speed beside each model's with the residuals.

    Without ``responses``: the PWM input (top) and the eq. 10 speed (bottom, °/s and rpm). With them: the
    measured speed with each model's simulated speed (top) and the residuals (bottom).

    Parameters
    ----------
    data : cdpr.identification.StepData
        One experiment.
    responses : dict, optional
        Label -> a model's simulated speed (°/s) at ``data.time`` for ``data.pwm_percent``, e.g.
        ``model.simulate(data.pwm_percent)`` of an identified model.
    title : str
        Title of the top axes; "(SYNTHETIC data, not measured)" is appended.
    axs : two matplotlib.axes.Axes, optional
        Where to draw (top, bottom); a new figure if None.

    Returns
    -------
    ndarray of matplotlib.axes.Axes, shape (2, 1)
        The axes drawn on.
    """
    ratios = [1, 1] if responses is None else [2, 1]
    grid = _axes(axs, (2, 1), (7.0, 4.8), sharex=True, gridspec_kw={"height_ratios": ratios})
    top, bottom = grid.flat
    if responses is None:
        _input_and_speed(top, bottom, data)
    else:
        _fits(top, bottom, data, responses)
    top.set_title(f"{title} (SYNTHETIC data, not measured)")
    bottom.set_xlabel("time (s)")
    for ax in (top, bottom):
        ax.grid(alpha=0.3)
    return grid


def _input_and_speed(top: Axes, bottom: Axes, data: StepData) -> None:
    top.step(data.time, data.pwm_percent, where="post", color="C0")
    top.set_ylabel("PWM (%)")
    bottom.plot(data.time, data.speed_deg_s, lw=0.8, color="C1", label="from encoder counts (eq. 10)")
    bottom.set_ylabel("speed (°/s)")
    rpm = bottom.secondary_yaxis("right", functions=(deg_s_to_rpm, rpm_to_deg_s))
    rpm.set_ylabel("speed (rpm)")
    bottom.legend(loc="lower left")


def _fits(top: Axes, bottom: Axes, data: StepData, responses: Mapping[str, ArrayLike]) -> None:
    y = data.speed_deg_s
    top.plot(data.time, y, lw=0.8, color="0.6", label="measured (synthetic)")
    for i, (label, response) in enumerate(responses.items()):
        y_hat = np.asarray(response, dtype=float)
        top.plot(data.time, y_hat, lw=1.2, color=f"C{i}", ls=("-", "--", ":")[i % 3], label=label)
        bottom.plot(data.time, y - y_hat, lw=0.6, color=f"C{i}", alpha=0.8)
    top.set_ylabel("speed (°/s)")
    top.legend(loc="lower left", fontsize="small")
    bottom.set_ylabel("residual (°/s)")


def plot_fit_sensitivity(encoder_ppr_values: Sequence[int], encoder_ppr_models: Sequence[FitResult],
                         jitter_s: Sequence[float], jitter_models: Sequence[FitResult],
                         paper_fit: float | None = None, axs: Sequence[Axes] | None = None) -> NDArray[Any]:
    """Fit (%) of the one-pole model against encoder resolution (left) and timing jitter (right).

    Parameters
    ----------
    encoder_ppr_values : sequence of int
        Encoder resolutions, counts per revolution.
    encoder_ppr_models : sequence of FitResult
        The model identified at each resolution.
    jitter_s : sequence of float
        Sampling-time jitters (standard deviation), s.
    jitter_models : sequence of FitResult
        The model identified at each jitter.
    paper_fit : float, optional
        The paper's fit (%), drawn as a dotted line.
    axs : two matplotlib.axes.Axes, optional
        Where to draw (resolution, jitter); a new figure if None.

    Returns
    -------
    ndarray of matplotlib.axes.Axes, shape (1, 2)
        The axes drawn on.
    """
    grid = _axes(axs, (1, 2), (7.5, 3.4), sharey=True)
    left, right = grid.flat
    left.semilogx(encoder_ppr_values, [m.fit_percent for m in encoder_ppr_models], "o-")
    left.set_xlabel("encoder resolution (counts per revolution)")
    left.set_ylabel("fit (%)")
    right.plot(np.asarray(jitter_s) * 1e3, [m.fit_percent for m in jitter_models], "o-", color="C1")
    right.set_xlabel("sampling-time jitter (ms, standard deviation)")
    for ax in (left, right):
        if paper_fit is not None:
            ax.axhline(paper_fit, color="k", ls=":", lw=1, label="paper's fit")
        ax.grid(alpha=0.3)
    left.legend(loc="lower right")
    left.figure.suptitle("One-pole fit on regenerated SYNTHETIC data")
    return grid
