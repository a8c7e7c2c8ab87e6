"""Shared reference values and reference implementations of the tests, independent of the package.

Hand-derived closed forms and values (derivations in the docstrings) and python-control / scipy
references; fixtures live in ``conftest.py``. No test module imports another test module."""

from __future__ import annotations

import dataclasses
import math
from types import SimpleNamespace

import control as ct
import numpy as np
from hypothesis import settings
from hypothesis import strategies as st
from scipy.optimize import fsolve
from scipy.signal import lsim, lti

import cdpr

# --- Table 1 by hand: the sizing closed forms (chapter 3.1) ----------------------------------------------------------
DEFAULT = cdpr.SizingInput()
CORRECTED = dataclasses.replace(DEFAULT, reading="corrected")


# Table 1: W = 1.42·0.9 = 1.278 m, H = 1.42·0.3 = 0.426 m, w = 0.12 m, h = 0.04 m, r = 0.05 m, m = 1 kg.
# Desired workspace centred: x in [0.189, 1.089] m; its bottom y0 = 0 ("paper") or h/2 = 0.02 m ("corrected").
# Move: x = W/2, y from y0 + 0.3 down to y0 + 0.1 at 0.2 m/s.
W, H, w, h, r, m, g = 1.278, 0.426, 0.12, 0.04, 0.05, 1.0, 9.81


def peak_torque(y0: float) -> float:
    """Largest per-side static tension over the desired workspace × r (N·m).

    Left cable legs a = x - w/2, d = H - y - h/2; right b = W - w - a = s - a. Horizontal balance
    T1 a/L1 = T3 b/L3 = c, vertical (T1/L1 + T3/L3) d = m g  ⇒  c = m g a b / (d s),
    T1 = c L1 / a = m g (s - a) sqrt(a² + d²) / (d s). It grows as d shrinks, so it peaks on the
    top edge y = y0 + 0.3; along it dT1/da = 0 ⇔ 2a² - s a + d² = 0, the larger root
    a* = (s + sqrt(s² - 8 d²)) / 4 being the maximum (the right side mirrors it).
    """
    s, d = W - w, H - (y0 + 0.3) - h / 2
    a = (s + math.sqrt(s * s - 8 * d * d)) / 4
    assert 0.189 - w / 2 <= a <= 1.089 - w / 2  # inside the desired workspace
    return m * g * (s - a) * math.hypot(a, d) / (d * s) * r


def peak_speed_rpm(y0: float, printed: bool) -> float:
    """Peak drum speed of the drop (rpm): at its lowest point y = y0 + 0.1, ẏ = -0.2 m/s, ẋ = 0.

    Derived eq. 8: q̇ = -d ẏ / (L1 r) with d = H - y - h/2, L1 = sqrt((W/2 - w/2)² + d²).
    Printed eq. 8: q̇ = (y + h - H) ẏ / (L1 r), the same L1. Both grow as the effector
    descends (numerator c, denominator sqrt(A² + (c + const)²) with c growing), hence the bottom.
    """
    y = y0 + 0.1
    d = H - y - h / 2
    num = (H - y - h) if printed else d
    return num * 0.2 / (math.hypot(W / 2 - w / 2, d) * r) * 60 / (2 * math.pi)


PAPER_TAU, PAPER_RPM = peak_torque(0.0), peak_speed_rpm(0.0, printed=True)
CORR_TAU, CORR_RPM = peak_torque(h / 2), peak_speed_rpm(h / 2, printed=False)


HP = 745.6998715822702  # W per mechanical horsepower: 550 ft·lbf/s = 550 · 0.3048 · 4.4482216152605 W


def horsepower(tau, rpm):
    """Power of ``tau`` N·m at ``rpm`` in mechanical horsepower (HP above)."""
    return tau * rpm * 2 * math.pi / 60 / HP


def drop_loads(y0: float, printed: bool, k: float = 1.42, mass: float = 1.0):
    """Motoring and braking load of Table 3's motor (1.42 N·m, 150 rpm) at height y of the drop, by hand.

    On the centreline x = W/2: a = (W - w)/2, d = H - y - h/2, L = sqrt(a² + d²); each side holds
    T = m g L / (2 d) (vertical balance 2 T d/L = m g), τ = T r; at 0.2 m/s the drum turns at
    |q̇| = n 0.2 / (L r) with n = d (derived eq. 8) or d - h/2 (printed). Load τ/τ_s ± |q̇|/ω_0.
    """
    width, height = k * 0.9, k * 0.3

    def loads(y):
        a, d = (width - w) / 2, height - y - h / 2
        length = math.hypot(a, d)
        tau = mass * g * length / (2 * d) * r
        speed = (d - h / 2 if printed else d) * 0.2 / (length * r)
        return tau / 1.42 + speed / (150 * math.pi / 30), tau / 1.42 - speed / (150 * math.pi / 30)

    return loads, (y0 + 0.1, y0 + 0.3)


def worst_drop_load(y0, printed, k=1.42, mass=1.0, which=0):
    """Brute force (scipy's bounded Brent search and the ends) of the worst load over the drop."""
    from scipy.optimize import minimize_scalar

    loads, (lo, hi) = drop_loads(y0, printed, k, mass)
    inner = minimize_scalar(lambda y: -loads(y)[which], bounds=(lo, hi), method="bounded", options={"xatol": 1e-10})
    return max(loads(lo)[which], loads(hi)[which], -inner.fun)


# --- Robots and poses (hypothesis strategies for the kinematics and statics) -----------------------------------------
SETTINGS = settings(max_examples=150, deadline=None)


@st.composite
def robots(draw):
    """A valid robot: frame 0.2-10 m, effector 1-90 % of it, drum 5-500 mm."""
    W = draw(st.floats(0.2, 10.0))
    H = draw(st.floats(0.2, 10.0))
    return cdpr.Robot(W, H, draw(st.floats(0.01, 0.9)) * W, draw(st.floats(0.01, 0.9)) * H,
                      draw(st.floats(0.005, 0.5)))


@st.composite
def robots_and_poses(draw):
    """A robot and an effector centre between the pulleys and at least 1 % of H below the pulley line."""
    robot = draw(robots())
    fx = draw(st.floats(0.001, 0.999))
    fy = draw(st.floats(0.01, 1.0))
    x = 0.5 * robot.effector_width + fx * robot.span
    y = robot.frame_height - 0.5 * robot.effector_height - fy * robot.frame_height
    return robot, x, y


# --- Identification (§3.3.1): scipy's sampled responses --------------------------------------------------------------
T = 0.01


def scipy_samples(num, den, t, u, measurement):
    """Samples of num/den under a held input from scipy.signal.lsim (not our simulator).

    ``interp=False`` holds each input sample to the next (ZOH); the encoder's
    sample is the angle (the model times 1/s) differenced over the period, / T.
    """
    if measurement == "instantaneous":
        return lsim(lti(num, den), u, t, interp=False)[1]
    angle = lsim(lti(num, np.r_[den, 0.0]), u, t, interp=False)[1]
    return np.diff(angle, prepend=0.0) / T


def known_first_order(delay_samples=0):
    """Instantaneous samples of 12 e^{-delay s}/(s + 3) by python-control (the delay as whole samples)."""
    t = np.arange(400) * 0.01
    u = np.where(t < 2.0, 50.0, 20.0)
    y = ct.forced_response(ct.c2d(ct.tf([12.0], [1.0, 3.0]), 0.01), t, u).outputs
    return t, u, np.r_[np.zeros(delay_samples), y[:t.size - delay_samples]]


# --- Control (§3.3.2-3.3.3): python-control's loops ------------------------------------------------------------------
def simulate_linear(controller, plant, t, reference) -> np.ndarray:
    """Position at ``t`` of ``feedback(ss(C) · c2d(ss(G), dt, "zoh"), 1)`` driven by ``reference``.

    Both factors as state space: a transfer-function product loses ~1e-9 to rounding on 10 s loops.
    ``plant`` is a continuous transfer function (or anything with ``position_tf``, e.g. ``cdpr.identification.Motor``).
    """
    dt = float(controller.dt)
    plant = getattr(plant, "position_tf", plant)
    loop = ct.feedback(ct.ss(controller) * ct.c2d(ct.ss(plant), dt, method="zoh"), 1)
    return np.asarray(ct.forced_response(loop, T=np.asarray(t, dtype=float), U=reference).outputs)


PLANT = cdpr.paper_motor().position_tf


# python-control's step_info (2 % band) on those loops; the paper's §3.3.2 targets are 1.5 s (PID, PD) and 4 s (PI)
INDEPENDENT = {"PID": (1.50, 0.824), "PD": (1.49, 0.0), "PI": (6.44, 1.576)}


CTRLS = cdpr.paper_controllers()


def saturated_drive(controller, plant, t, reference, u_limit=100.0, ppr=4480, units_per_rev=360.0):
    """Position of the sampled loop with a saturated input and a quantised encoder, sample by sample.

    An explicit loop over python-control's pieces, written apart from :func:`cdpr.simulate_drive`: the encoder
    reads ``floor(y / q) q`` (``q = units_per_rev / ppr``), the controller's difference equation
    ``Σ a_i u_{k-i} = Σ b_i e_{k-i}`` runs on the unsaturated command, the input clipped to ``±u_limit`` is held
    over the sample and the plant (``plant.position_tf`` or a transfer function) stepped by ``c2d(ss, "zoh")``.
    """
    plant = getattr(plant, "position_tf", plant)
    dt = float(controller.dt)
    sys = ct.c2d(ct.ss(plant), dt, method="zoh")
    a_d, b_d, c_d = np.asarray(sys.A), np.asarray(sys.B)[:, 0], np.asarray(sys.C)[0]
    num, den = (np.atleast_1d(np.squeeze(v)) for v in ct.tfdata(controller))
    num = np.r_[np.zeros(den.size - num.size), num] / den[0]
    den = den / den[0]
    q = units_per_rev / ppr
    x = np.zeros(a_d.shape[0])
    errors, commands, out = [0.0] * den.size, [0.0] * den.size, []
    for r_k in np.asarray(reference, dtype=float):
        y = float(c_d @ x)
        out.append(y)
        errors = [r_k - math.floor(y / q) * q, *errors[:-1]]
        command = float(np.dot(num, errors) - np.dot(den[1:], commands[:-1]))
        commands = [command, *commands[:-1]]
        x = a_d @ x + b_d * min(max(command, -u_limit), u_limit)
    return np.array(out)


def python_control_gap(m1, m2, amplitude=180.0, dt=0.01):
    """The 3.3.4a mismatch of two linear loops (Table 4's PD, backward Euler), from python-control alone."""
    pd = cdpr.PAPER.value("controllers.PD")
    z = ct.tf([1, 0], [1, -1], dt)
    controller = pd["P"] + pd["D"] * pd["N"] / (1 + pd["N"] * dt * z)
    t = np.arange(0, 4.5 + 1e-9, dt)
    levels = amplitude * np.arange(1, 10) / 10
    crossings = []
    for m in (m1, m2):
        plant = ct.c2d(ct.tf([m.gain], [1, m.pole, 0]), dt, "zoh")
        y = ct.step_response(amplitude * ct.feedback(controller * plant, 1), t).outputs
        k = np.array([np.argmax(y >= v) for v in levels])
        crossings.append(t[k - 1] + (levels - y[k - 1]) / (y[k] - y[k - 1]) * dt)
    return float(np.max(np.abs(crossings[0] - crossings[1])))


# --- Video (chapter 4's measurement) --------------------------------------------------------------------------------
VIDEO_RMS_MAX, VIDEO_WORST_MAX = 0.5e-3, 1.5e-3  # m: the tracked path's rms and worst error the video must reach


# --- Explorers -------------------------------------------------------------------------------------------------------
def assert_no_traceback(app):
    """An explorer shows messages, never a traceback."""
    assert "Traceback" not in app.output.value


# --- Figures ---------------------------------------------------------------------------------------------------------
def assert_units(label: str, unit: str):
    """An axis label names its unit in parentheses, e.g. ``"time (s)"``."""
    assert f"({unit})" in label or f"({unit}," in label, (label, unit)


# --- The PD's sag at rest, quasi-static (chapter 4's load and transmission studies) ----------------------------------
def quasi_static_end_percent(move, backdrive_factor=1.0, arrival="lifting", mass=1.0, p=0.2964, stall=1.42):
    """End error (% of length) of a PD at rest whose drum errors balance the load's change, hand model (Table 1).

    At rest each PD's error is the load it holds over P (degrees, load in PWM % = 100 τ / τ_stall). A drum ends
    on the edge of the regime it moves in: the whole load ``τ_end`` for one that winds in (the motor lifts), the
    gear's back-driving factor λ times it for one that pays out. It starts on the edge of its last motion before
    the move (``arrival``): ``τ_start`` lifting, ``λ τ_start`` lowering; "continuing" is the edge it moves on,
    "reversing" the other one. The encoders are zeroed at the start, so a drum ends ``100 (e_end τ_end - e_start
    τ_start) / (τ_stall P)`` degrees past its reference; fsolve finds the pose whose cable lengths match.
    """
    robot = cdpr.table1_robot()
    l_start = np.array(cdpr.inverse_kinematics(robot, *move.start))
    l_end = np.array(cdpr.inverse_kinematics(robot, *move.end))
    tau_start = np.array(cdpr.model.drum_load_torques(robot, *move.start, mass))
    lowers = l_end > l_start
    edge = np.where(lowers, backdrive_factor, 1.0)
    start = {"lifting": np.ones(2), "lowering": np.full(2, backdrive_factor), "continuing": edge,
             "reversing": np.where(lowers, 1.0, backdrive_factor)}[arrival]

    def residual(pose):
        tau = np.array(cdpr.model.drum_load_torques(robot, *pose, mass))
        extra = np.radians(100 * (edge * tau - start * tau_start) / (stall * p))
        return np.array(cdpr.inverse_kinematics(robot, *pose)) - l_end - robot.pulley_radius * extra

    pose = fsolve(residual, np.array(move.end), xtol=1e-12)
    return 100 * np.hypot(*(pose - np.array(move.end))) / move.length


def study_rows(study: cdpr.motion.MoveStudy) -> list[SimpleNamespace]:
    """A named :class:`cdpr.motion.MoveStudy`'s cases one by one, for assertions that read a case at a time: each
    with its ``name``, ``errors`` (move → MoveError), ``worst``, ``within`` and its columns where the study has them."""
    columns = {c: getattr(study, c) for c in ("paper", "controller", "arrival", "transmission") if getattr(study, c)}
    return [SimpleNamespace(name=name, errors=study.errors(k), worst=float(study.worst[k]),
                            within=bool(study.within[k]), **{c: v[k] for c, v in columns.items()})
            for k, name in enumerate(study.cases)]
