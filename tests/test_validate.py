"""The one argument validator, ``cdpr._validate``, and every public constructor and function that takes numbers.

The first part checks the validator on hand-written cases. The second is in the spirit of python-control's
``control/tests/kwargs_test.py``: it discovers every class and function of the subpackages' ``__all__`` with a numeric
parameter (annotated ``float`` or ``int``, optionally ``| None``, or unannotated with a real default) and feeds
each such parameter ``True``, ``"a"``, ``None``, NaN, inf, an out-of-range value and numpy scalars of a valid
value. A wrong type must raise ``TypeError``, a wrong value ``ValueError``, both naming the parameter; numpy
scalars of a valid value must be accepted. A new public name with a numeric parameter fails
:func:`test_every_numeric_public_name_is_covered` until it is listed below.
"""

from __future__ import annotations

import functools
import inspect
import math
import numbers

import numpy as np
import pytest

import cdpr
from cdpr import _validate as v
from cdpr.identification.measurement import _simulate_zoh

# ------------------------------------------------------------------------------------------- the validator


@pytest.mark.parametrize("value, expected", [(2, 2.0), (-0.5, -0.5), (np.float32(0.25), 0.25), (np.int64(3), 3.0),
                                             (np.float64(1e300), 1e300)])
def test_real_accepts_python_and_numpy_numbers_as_floats(value, expected):
    out = v.real("x", value)
    assert out == expected and type(out) is float


@pytest.mark.parametrize("value, kind", [(True, "bool"), (np.bool_(False), "bool"), ("a", "str"), (None, "NoneType"),
                                         (1j, "complex"), ([1.0], "list")])
def test_real_refuses_a_wrong_type_naming_it(value, kind):
    with pytest.raises(TypeError) as err:
        v.real("mass", value)
    assert str(err.value) == f"mass must be a real number, got {value!r} ({kind})"


@pytest.mark.parametrize("kwargs, value, message", [
    ({}, math.nan, "speed must be a finite number, got nan"),
    ({"unit": "m/s"}, math.inf, "speed must be a finite number (m/s), got inf"),
    ({"lo": 0.0, "lo_open": True, "unit": "m"}, 0.0, "speed must be a finite number > 0 (m), got 0.0"),
    ({"lo": 0.0}, -1, "speed must be a finite number >= 0, got -1"),
    ({"hi": 2.0, "hi_open": True}, 2.0, "speed must be a finite number < 2, got 2.0"),
    ({"lo": 0.2, "hi": 1.0}, 1.5, "speed must be a finite number in [0.2, 1], got 1.5"),
    ({"lo": 0.0, "hi": 1.0, "hi_open": True}, 1.0, "speed must be a finite number in [0, 1), got 1.0"),
    ({"lo": 0.0, "allow_inf": True}, math.nan, "speed must be a number (inf allowed) >= 0, got nan"),
])
def test_real_refuses_a_value_outside_its_range_quoting_range_unit_and_value(kwargs, value, message):
    with pytest.raises(ValueError) as err:
        v.real("speed", value, **kwargs)
    assert str(err.value) == message


def test_real_keeps_the_bounds_it_is_given():
    assert v.real("x", 0.0, lo=0.0) == 0.0 and v.real("x", 1.0, hi=1.0) == 1.0
    assert v.real("x", math.inf, lo=0.0, allow_inf=True) == math.inf
    assert v.positive("x", 1e-300) == 1e-300 and v.non_negative("x", 0) == 0.0
    with pytest.raises(ValueError, match=r"^x must be a finite number > 0 \(s\), got 0$"):
        v.positive("x", 0, "s")
    with pytest.raises(ValueError, match=r"^x must be a finite number >= 0, got -1e-09$"):
        v.non_negative("x", -1e-9)


@pytest.mark.parametrize("kwargs, text", [({}, "finite"), ({"lo": 0.0, "unit": "m"}, ">= 0 (m)"),
                                          ({"lo": 0.0, "lo_open": True}, "> 0"), ({"hi": 5.0}, "<= 5"),
                                          ({"lo": -1.0, "hi": 1.0, "lo_open": True}, "in (-1, 1]")])
def test_range_text(kwargs, text):
    assert v.range_text(**kwargs) == text


def test_integer_accepts_python_and_numpy_integers_only():
    assert v.integer("n", np.int64(7), lo=2) == 7 and type(v.integer("n", np.uint8(3))) is int
    for bad, kind in [(3.0, "float"), (True, "bool"), ("3", "str"), (None, "NoneType")]:
        with pytest.raises(TypeError, match=rf"^n must be an integer, got {bad!r} \({kind}\)$"):
            v.integer("n", bad)
    with pytest.raises(ValueError, match=r"^n must be an integer >= 2, got 1$"):
        v.integer("n", 1, lo=2)
    with pytest.raises(ValueError, match=r"^n must be an integer in \[1, 3\], got 4$"):
        v.integer("n", 4, lo=1, hi=3)


def test_one_of_lists_the_choices():
    assert v.one_of("law", "quintic", ("constant", "quintic")) == "quintic"
    with pytest.raises(ValueError, match=r"^law must be one of 'constant', 'quintic', got 'cubic'$"):
        v.one_of("law", "cubic", ("constant", "quintic"))
    with pytest.raises(TypeError, match=r"^law must be one of 'constant', 'quintic', got 3 \(int\)$"):
        v.one_of("law", 3, ("constant", "quintic"))


def test_real_array_checks_every_element():
    np.testing.assert_array_equal(v.real_array("t", [0, 1, 2]), [0.0, 1.0, 2.0])
    assert v.real_array("t", np.float32(0.5)).dtype == float
    with pytest.raises(ValueError, match=r"^t must be finite numbers >= 0 \(s\), got -1.0$"):
        v.real_array("t", [0.0, -1.0, math.nan], lo=0.0, unit="s")
    with pytest.raises(ValueError, match=r"^t must be a finite number > 0, got 0$"):
        v.real_array("t", 0, lo=0.0, lo_open=True)
    for bad in ([True, False], "a", None, [1.0, "a"], [1j]):
        with pytest.raises(TypeError, match=r"^t must be real numbers"):
            v.real_array("t", bad)


# ---------------------------------------------------------------------- every public name with numbers

#: Records the package builds from its own computations (results, not inputs): their fields are not checked
#: (some hold ``inf`` on purpose, e.g. a settling time "not settled").
RECORDS = {
    "WorkspaceResult", "QuinticResult", "SizingResult", "MotorCheck", "DynamicSizingStudy",
    "Reading", "DesignStudy", "DesignOptimum", "StepSeries", "FitResult", "LoopResult",
    "PatternStudy", "SyncResult", "MoveResult",
    "MoveError", "HoldingStudy", "Comparison", "OutOfReach",
}

#: Too slow to run once per numeric parameter (seconds each): only their refusals are checked (they validate
#: before computing); their callees' acceptance of numpy scalars is checked here.
SLOW = {"tune_controller",
        "method_study", "load_effects", "holding_study", "gap_for_deviation", "spread_study", "sensitivity_study"}

_CSV = "time_s,pwm_percent,encoder_counts\n" + "".join(f"{0.01 * k:.2f},{50 if k else 0},{2 * k}\n"
                                                        for k in range(12))


_PLANT = cdpr.paper_motor().position_tf  # eq. 12


def _robot():
    return cdpr.Robot(1.4, 1.0, 0.2, 0.2, 0.05)


def _step():
    t = np.arange(40) * 0.01
    u = np.where(t > 0, 50.0, 0.0)
    return {"t": t, "u": u, "y": _simulate_zoh(cdpr.paper_motor().tf, u, 0.01)}


@functools.cache
def _move_result():
    robot = cdpr.table1_robot()
    move = cdpr.paper_moves(robot)["horizontal"]
    return cdpr.simulate_move(robot, move.start, move.end, 0.2, settle=0.0)


def _t(n=5):
    return np.arange(n) * 0.01


#: Valid arguments (small inputs, to keep it fast): every required parameter, every numeric parameter whose
#: default is None (so that a numpy scalar of a valid value can replace it), and defaults that would be slow.
VALID = {
    "glue_table": lambda: {"numbers": {"x": 1.0}, "glue": lambda *args, **kwargs: None},
    "Robot": lambda: {"frame_width": 1.4, "frame_height": 1.0, "effector_width": 0.2, "effector_height": 0.2,
                      "pulley_radius": 0.05},
    "cable_tensions": lambda: {"robot": _robot(), "x": 0.7, "y": 0.5, "mass": 1.0},
    "drum_load_torques": lambda: {"robot": _robot(), "x": 0.7, "y": 0.5, "mass": 1.0},
    "is_feasible": lambda: {"robot": _robot(), "x": 0.7, "y": 0.5, "mass": 1.0, "t_max": 100.0},
    "feasible_workspace": lambda: {"robot": _robot(), "mass": 1.0, "t_max": 100.0, "n": 4},
    "quintic": lambda: {"q0": 0.0, "qf": 1.0, "duration": 2.0, "t": [0.0, 1.0]},
    "load_torques_at_lengths": lambda: {"robot": _robot(), "l_left": 0.7, "l_right": 0.7, "fx": 0.0, "fy": 9.81},
    "quintic_profile": lambda: {"dq": 1.0, "duration": 2.0, "n": 5},
    "straight_path": lambda: {"start": (0.5, 0.5), "end": (0.9, 0.5), "duration": 2.0, "t": [0.0, 1.0]},
    "stretch_map": lambda: {"robot": _robot(), "mass": 1.0, "bounds": (0.5, 0.9, 0.3, 0.6), "n": 3,
                            "extra_length": 0.5},
    "SizingInput": lambda: {"y_initial": 0.25},  # Table 1's 0.3 is the bound: np.float32(0.3) lies above it
    "MotorSpec": lambda: {"stall_torque": 1.42, "free_speed": 15.7},
    "size_actuators": lambda: {"n": 5},
    "dynamic_sizing": lambda: {"move_times": [1.0]},
    "design_study": lambda: {"dimension_factors": [1.5], "min_tension_factors": [0.1], "payloads": [1.0], "n": 3},
    "optimal_dimension_factor": lambda: {"torque_limit": 1.0},
    "StepData": lambda: {"experiment": np.array([1]), "time": np.zeros(1), "pwm_percent": np.zeros(1),
                         "counts": np.zeros(1, dtype=np.int64), "encoder_ppr": 4480, "dt": 0.01,
                         "validation_experiment": 1},
    "read_step_file": lambda: {"data": _CSV},
    "identify_first_order": lambda: {**_step(), "max_delay": 0.05},
    "load_input": lambda: {"torque": 0.71, "stall_torque": 1.42},
    "MotorParams": lambda: {"supply_voltage": 12.0, "resistance": 2.0, "inductance": 1e-3,
                                "torque_constant": 0.5, "back_emf_constant": 0.6, "coulomb_torque": 0.01,
                                "viscous_friction": 0.001, "inertia": 0.05},
    "Motor": lambda: {"gain": 17.18, "pole": 1.933},
    "PIDGains": lambda: {"P": 0.05, "N": 50.0},
    "pid_tf": lambda: {"gains": cdpr.PIDGains(0.05, 0.001)},
    "loop_metrics": lambda: {"controller": cdpr.control.pid_tf(cdpr.PIDGains(0.05)), "plant": _PLANT,
                             "horizon": 5.0},
    "settling_time": lambda: {"t": [0.0, 1.0, 2.0], "y": [0.0, 1.0, 1.0]},
    "table_cell": lambda: {"value": 1.5, "kind": "settling time"},
    "tune_controller": lambda: {"plant": _PLANT, "structure": "PD", "settling_time_target": 1.5},
    "pi_settling_bound": lambda: {"pole": 1.933},
    "critically_damped_derivative": lambda: {"proportional": 24.0, "gain": 17.18, "pole": 1.933},
    "DriveParams": lambda: {},
    "reflected_dynamics": lambda: {"stall_torque": 1.42, "free_speed_rpm": 150.0, "gear_ratio": 70.0,
                                   "motor_mass": 0.22, "motor_diameter": 0.037, "driving_efficiency": 0.4},
    "simulate_drive": lambda: {"controller": cdpr.control.pid_tf(cdpr.PIDGains(0.05)), "plant": _PLANT,
                               "t": _t(), "reference": np.zeros(5), "initial_load": 10.0},
    "pattern_signal": lambda: {"duration_scale": 0.1},
    "relative_error": lambda: {"y": [1.1, 2.2], "r": [1.0, 2.0]},
    "synchronisation_study": lambda: {"step_duration": 1.5},
    "spread_study": lambda: {"scales": [0.0], "target": 0.01, "max_scale": 1.0},
    "paper_moves": lambda: {"mass": 1.0, "min_tension_factor": 0.1},
    "simulate_move": lambda: {"robot": cdpr.table1_robot(), "start": (0.539, 0.17), "end": (0.739, 0.17),
                              "duration": 0.2, "settle": 0.0, "mass": 1.0, "stall_torque": 1.42},
    "gap_for_deviation": lambda: {"percent": 5.0},
    "stretch_share": lambda: {"robot": cdpr.table1_robot(), "result": _move_result(), "mass": 1.0},
    "load_effects": lambda: {"mass": 1.0},
    "pd_offsets": lambda: {"mass": 1.0},
    "motor_checks": lambda: {"sizing": cdpr.size_actuators()},
    "holding_study": lambda: {"n": 2},
    "Table": lambda: {"columns": ["a"], "rows": [[1.0]]},
    "compare": lambda: {"key": "motor.stall_torque", "ours": 1.4},
}

#: A value outside the allowed range, where -1 is not one (None: every finite value is allowed).
OUT_OF_RANGE = {
    ("drum_load_torques", "ax"): None, ("drum_load_torques", "ay"): None,
    ("load_torques_at_lengths", "fx"): None, ("load_torques_at_lengths", "fy"): None,
    ("quintic_profile", "dq"): None,
    ("SizingInput", "x_initial"): 1.0, ("SizingInput", "x_final"): 1.0,  # beyond workspace_length = 0.9 m
    ("StepData", "validation_experiment"): None,
    ("settling_time", "y_final"): None,
    ("tune_controller", "damping"): 1.5,
    ("simulate_drive", "initial_load"): 1000.0,  # beyond the 100 % saturation
    ("Transmission", "backdriving_efficiency"): 1.5,  # at most 1; <= 0 is a self-locking gear
    ("compare", "ours"): None,
}

#: Parameters whose infinity means something (a loop "not settled", an error that diverges).
INF_ALLOWED = {("table_cell", "value")}


def _kind(p: inspect.Parameter) -> str | None:
    """"int" or "real" for a numeric parameter (from its annotation, else its default), else None; an
    ``ArrayLike`` parameter (a number or an array) counts as numeric when its default is a number."""
    if p.annotation is not inspect.Parameter.empty and "ArrayLike" not in str(p.annotation):
        parts = {s.strip() for s in str(p.annotation).split("|")}
        if not (parts & {"float", "int"}) or not parts <= {"float", "int", "None"}:
            return None
        return "int" if "float" not in parts else "real"
    d = p.default
    return "real" if isinstance(d, numbers.Real) and not isinstance(d, bool) else None


#: Every public name of the model subpackages (``cdpr.model``, ``cdpr.sizing``, …), by name (each is one thing).
PUBLIC = {name: getattr(module, name) for module in (cdpr.model, cdpr.sizing, cdpr.identification, cdpr.control,
                                                     cdpr.motion, cdpr.report, cdpr.paper) for name in module.__all__}


def _numeric_public():
    """``{name: {parameter: kind}}`` for every public class and function of the subpackages with numeric parameters."""
    out = {}
    for name, obj in PUBLIC.items():
        if not (inspect.isclass(obj) or inspect.isfunction(obj)):
            continue
        params = {p.name: _kind(p) for p in inspect.signature(obj).parameters.values()}
        params = {k: kind for k, kind in params.items() if kind}
        if params:
            out[name] = params
    return out


NUMERIC = _numeric_public()
CHECKED = {name: params for name, params in NUMERIC.items() if name not in RECORDS}


def test_every_numeric_public_name_is_covered():
    """A new public class or function with numeric parameters must be listed here (valid arguments or record)."""
    missing = []
    for name, params in CHECKED.items():
        sig = inspect.signature(PUBLIC[name])
        given = VALID.get(name, dict)()
        required = [p.name for p in sig.parameters.values() if p.default is inspect.Parameter.empty
                    and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]
        optional_numbers = [k for k in params if sig.parameters[k].default is None]
        lacking = [k for k in required + optional_numbers if k not in given]
        if lacking:
            missing.append(f"{name}: VALID lacks {', '.join(lacking)}")
    assert not missing, "\n".join(missing)
    assert not set(VALID) - set(CHECKED), f"VALID names no numeric public callable: {set(VALID) - set(CHECKED)}"
    assert RECORDS <= set(NUMERIC) and SLOW <= set(CHECKED)
    stale = {key for key in [*OUT_OF_RANGE, *INF_ALLOWED] if key[1] not in CHECKED.get(key[0], {})}
    assert not stale, f"entries for no numeric parameter: {stale}"


def _cases():
    for name, params in CHECKED.items():
        for param, kind in params.items():
            p = inspect.signature(PUBLIC[name]).parameters[param]
            bad = {"True": True, "str": "a", "complex": 1j}
            if p.default is not None and "None" not in str(p.annotation):  # else None is a valid choice
                bad["None"] = None
            out = OUT_OF_RANGE.get((name, param), -1 if kind == "int" else -1.0)
            values = {"nan": math.nan, "inf": math.inf}
            if (name, param) in INF_ALLOWED:
                del values["inf"]
            if out is not None:
                values["out of range"] = out
            if kind == "int":  # a float is a wrong type for an integer, NaN and inf included
                bad.update({k: x for k, x in values.items() if isinstance(x, float)})
                values = {k: x for k, x in values.items() if not isinstance(x, float)}
            for label, value in bad.items():
                yield pytest.param(name, param, value, TypeError, id=f"{name}-{param}-{label}")
            for label, value in values.items():
                yield pytest.param(name, param, value, ValueError, id=f"{name}-{param}-{label}")


def _arguments(name: str, param: str, value) -> dict:
    kwargs = VALID.get(name, dict)()
    kwargs[param] = value
    return kwargs


@pytest.mark.parametrize("name, param, value, error", list(_cases()))
def test_a_wrong_argument_is_refused_naming_the_parameter(name, param, value, error):
    with pytest.raises(error) as err:
        PUBLIC[name](**_arguments(name, param, value))
    assert param in str(err.value)


def _valid_value(name: str, param: str):
    given = VALID.get(name, dict)()
    return given[param] if param in given else inspect.signature(PUBLIC[name]).parameters[param].default


def _scalar_cases():
    for name, params in CHECKED.items():
        if name in SLOW:
            continue
        for param, kind in params.items():
            x = _valid_value(name, param)
            if not isinstance(x, numbers.Real):  # a required parameter VALID lacks: the coverage test reports it
                continue
            if kind == "real":
                yield pytest.param(name, param, np.float32(x), id=f"{name}-{param}-float32")
            if float(x).is_integer():
                yield pytest.param(name, param, np.int64(x), id=f"{name}-{param}-int64")


@pytest.mark.parametrize("name, param, value", list(_scalar_cases()))
def test_a_numpy_scalar_of_a_valid_value_is_accepted(name, param, value):
    PUBLIC[name](**_arguments(name, param, value))


def test_the_issues_cases():
    """The inconsistencies the single validator removes (issue 17, item 4)."""
    with pytest.raises(TypeError, match="gain"):
        cdpr.identification.Motor(True, 1)
    with pytest.raises(TypeError, match="gain"):
        cdpr.identification.Motor("a", 1)
    with pytest.raises(TypeError, match="frame_width"):
        cdpr.Robot(True, 1.0, 0.2, 0.2, 0.05)
    assert cdpr.control.pid_tf(cdpr.PIDGains(0.05), dt=np.float32(0.01)).dt == pytest.approx(0.01)
    assert cdpr.identification.MotorParams.from_datasheet().encoder_ppr == 4480
    motor = cdpr.identification.MotorParams(12.0, 2.0, 1e-3, 0.5, 0.6, 0.01, 0.001, 0.05, encoder_ppr=np.int64(64))
    assert motor.encoder_ppr == 64
