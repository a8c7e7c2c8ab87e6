"""Independent reference for the drive tests: the sampled linear loop by python-control alone."""

from __future__ import annotations

import control as ct
import numpy as np


def simulate_linear(controller, plant, t, reference) -> np.ndarray:
    """Position at ``t`` of ``feedback(ss(C) · c2d(ss(G), dt, "zoh"), 1)`` driven by ``reference``.

    Both factors as state space: a transfer-function product loses ~1e-9 to rounding on 10 s loops.
    ``plant`` is a continuous transfer function (or anything with ``position_tf``, e.g. ``cdpr.Motor``).
    """
    dt = float(controller.dt)
    plant = getattr(plant, "position_tf", plant)
    loop = ct.feedback(ct.ss(controller) * ct.c2d(ct.ss(plant), dt, method="zoh"), 1)
    return np.asarray(ct.forced_response(loop, T=np.asarray(t, dtype=float), U=reference).outputs)
