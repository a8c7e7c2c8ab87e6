"""Every comparison of ours with the paper's numbers, in an explicit registry ordered by the book's chapters.

The models hold their topic only; this module calls them and sets each
result beside the value the paper prints (:func:`cdpr.compare`), chapter by
chapter. ``_CHAPTERS`` maps a chapter of the book to the functions that
make its rows, in the order the chapter shows them; :func:`chapter` gives one
chapter's table and :func:`summary` the book's summary (chapter 5): every
chapter's rows in this order, a paper value compared in several chapters
labelled (``_label_repeats``). :class:`cdpr.report.ComparisonTable` formats them.

§2.1–2.2 of the paper report figures (Figs 4–6) but no numbers, so the
registry starts at chapter 2.3. A row whose value of ours comes from a
stand-in parameter chosen so that the paper's value comes out says so
(``calibrated=True``, "calibrated to the paper" in every table).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import replace
from functools import partial
from types import MappingProxyType

import numpy as np

from ..control.evaluation import evaluate_controllers
from ..control.pid import _PAPER_SETTLING_INFERRED, loop_metrics, paper_controllers, paper_settling_targets
from ..control.synchronisation import synchronisation_study
from ..identification.fitting import identify_first_order
from ..identification.motor_model import paper_motor
from ..identification.stepdata import load_step_data
from ..model.kinematics import inverse_jacobian, joint_speeds
from ..motion.budget import move_errors
from ..motion.moves import paper_moves
from ..motion.simulation import simulate_move, stretch_share
from ..paper import PAPER, Comparison, compare
from ..sizing.actuators import size_actuators
from ..sizing.design import optimal_dimension_factor
from ..sizing.inputs import SizingInput, table1_move, table1_robot
from ..sizing.readings import table2_readings
from ..units import m_to_mm, rad_s_to_rpm
from .tables import ComparisonTable

__all__ = ["chapter", "summary", "reading_comparisons"]


# --------------------------------------------------------------------------- chapter 2.3
def _velocity_analysis() -> list[Comparison]:
    """Table 2's "Maximum velocity" against the Table 1 move's peak motor speed through J⁻¹ (eq. 7–8).

    The move read as in :func:`cdpr.table1_move`, placed "inside", at constant speed, through
    the derived J⁻¹ and through eq. 8 as printed; chapter 3.1 sizes the
    actuators in full.
    """
    robot = table1_robot()
    x, y, vx, vy = table1_move(robot, np.linspace(0.0, PAPER.value("sizing_input.move_time"), 201), "inside")
    out = []
    printed = partial(inverse_jacobian, printed=True)
    for label, jacobian in (("derived J⁻¹ (eq. 8 corrected)", None), ("eq. 8 as printed", printed)):
        peak = float(np.max(np.abs(joint_speeds(robot, x, y, vx, vy, jacobian))))
        out.append(compare("sizing_output.speed_rpm", rad_s_to_rpm(peak),
                           f"Peak motor speed of the Table 1 move at constant speed, {label}", chapter="2.3"))
    return out


# --------------------------------------------------------------------------- chapter 3.1
def _table2() -> list[Comparison]:
    """Table 2 against :func:`cdpr.size_actuators` on Table 1 (constant-speed law, the default reading).

    The default (``"paper"``) reading was selected, among those of
    :func:`cdpr.table2_readings`, as the one that lands on Table 2: a reading
    chosen to fit is a calibration of the reading, so the rows are labelled
    calibrated (they show the reading holds; they are no independent check).
    """
    res = size_actuators()
    tag = f" ('{res.input.reading}' reading, selected to match Table 2)"
    return [
        compare("sizing_output.torque", res.torque, "Minimum torque required" + tag, chapter="3.1", calibrated=True),
        compare("sizing_output.speed_rpm", res.speed_rpm, "Maximum velocity" + tag, chapter="3.1", calibrated=True),
        compare("sizing_output.power_hp", res.power_hp, "Power" + tag, chapter="3.1", calibrated=True),
    ]


#: Table 2's outputs: (key in cdpr.PAPER, attribute of Reading, name).
_TABLE2_OUTPUTS = (("sizing_output.torque", "torque", "torque"), ("sizing_output.speed_rpm", "speed_rpm", "speed"),
                   ("sizing_output.power_hp", "power_hp", "power"))


def reading_comparisons(inp: SizingInput | None = None,
                        changed_only: bool = False) -> dict[tuple[str, str], Comparison]:
    """Table 2 under every reading of :func:`cdpr.table2_readings`, beside the paper's values.

    Parameters
    ----------
    inp : SizingInput, optional
        The desired workspace, effector, payload and move (Table 1 by default).
    changed_only : bool
        Only what chapter 3.1's table of the other readings shows: for each reading but the default
        (``"paper"``), the outputs it changes; an output equal to the default reading's is left out, being
        chapter 3.1's main comparison over again.

    Returns
    -------
    dict
        ``{(reading name, output): Comparison}`` with output ``"torque"``
        (N·m), ``"speed"`` (rpm) or ``"power"`` (HP), in the readings' order.
    """
    out = {}
    main = SizingInput().reading
    for r in table2_readings(inp):
        kind = "default" if r.name == main else "other"
        for key, attr, name in _TABLE2_OUTPUTS:
            label = f"Table 2 {name}, {kind} reading '{r.name}' ({r.description})"
            out[r.name, name] = compare(key, getattr(r, attr), label, chapter="3.1")
    if changed_only:
        return {(name, output): c for (name, output), c in out.items()
                if name != main and not math.isclose(c.ours, out[main, output].ours, rel_tol=1e-12)}
    return out


def _other_readings() -> list[Comparison]:
    """Chapter 3.1's other readings of the paper's sizing program, beside Table 2 (the outputs they change)."""
    return list(reading_comparisons(changed_only=True).values())


# --------------------------------------------------------------------------- chapter 3.3.1
def _identification() -> list[Comparison]:
    """Eq. 11 and its fit identified from the shipped data, under both measurement models; every row is a calibration.

    Each quantity comes twice: first with the samples taken as instantaneous speeds, as MATLAB's ``tfest``
    (the paper's tool) takes them, which is the like-for-like comparison with eq. 11; then with eq. 10's
    counts read as means over each period (``measurement="encoder"``, the book's model from chapter 3.3.1 on),
    whose pole sits about p·T/2 higher.

    The stand-in motor (:mod:`cdpr.identification.synthetic`) was made to land on the paper:
    its mechanical time constant sets the pole, its jitter and load
    disturbance set the fit, and its back-EMF constant is built from Table 3's
    150 rpm free speed, which sets the steady gain (so the gain, pole × steady
    gain, and the speed at 100 % PWM return inputs). None is evidence about the
    paper's motor or about the units of eq. 11 (that check is
    :meth:`cdpr.identification.Motor.full_pwm_speed_readings`, the paper's eq. 11 against its own
    Table 3). Eq. 12's coefficients are eq. 11's gain and pole, so they are not
    compared a second time.
    """
    est = load_step_data().estimation()
    models = {m: identify_first_order(est.time, est.pwm_percent, est.speed_deg_s, measurement=m)
              for m in ("instantaneous", "encoder")}
    how = {"instantaneous": "MATLAB-like fit (samples read as instantaneous)",
           "encoder": "encoder-model fit (samples read as period means)"}
    unit = "°/s per PWM % per s (our reading; the paper states none)"
    quantities = [
        ("identification.velocity_tf_gain", "gain", "Velocity gain, eq. 11", "steady gain from Table 3's free "
         "speed, pole set by the assumed inertia"),
        ("identification.velocity_tf_pole", "pole", "Velocity pole, eq. 11", "set by the assumed mechanical "
         "time constant"),
        ("identification.fit_percent", "fit_percent", "Fit of the one-pole model", "set by the assumed jitter and "
         "load disturbance"),
        ("motor.free_speed_rpm", "full_pwm_speed_rpm", "Speed at 100 % PWM of the identified model vs free speed",
         "the stand-in is built from it"),
    ]
    out = []
    for key, attr, name, why in quantities:
        for m, model in models.items():
            row = compare(key, getattr(model, attr), f"{name}, {how[m]} (synthetic data; {why})", chapter="3.3.1",
                          calibrated=True)
            out.append(replace(row, unit=unit) if attr == "gain" else row)
    return out


# --------------------------------------------------------------------------- chapter 3.3.2
def _loops() -> list[Comparison]:
    """Settling time and smallest damping ratio of Table 4's loops with eq. 12, against §3.3.2.

    §3.3.2 prints two settling times for three loops and does not say which is whose: the PI's 4 s is our
    reading (:func:`cdpr.control.paper_settling_targets`), so its row is marked inferred; the PID's and PD's 1.5 s
    also are pairings of ours, but the only ones under which those loops meet a target.
    """
    plant = paper_motor().position_tf
    rep = PAPER["controllers.settling_times"]
    targets = paper_settling_targets()  # which of §3.3.2's two settling times each loop claims: our reading
    out = []
    for name, c in paper_controllers().items():
        m = loop_metrics(c, plant)
        i = rep.value.index(targets[name])
        inferred = name in _PAPER_SETTLING_INFERRED
        label = f"{name} loop: 2 % settling time" + (" (which target is the PI's: our reading)" if inferred else "")
        out.append(Comparison(label, float(rep.value[i]), float(m.settling_time), "s",
                              rep.source, "3.3.2", paper_printed=rep.printed[i], paper_inferred=inferred))
        out.append(compare("controllers.damping_ratio", m.damping, f"{name} loop: smallest damping ratio",
                           chapter="3.3.2"))
    return out


# --------------------------------------------------------------------------- chapter 3.3.3
def _table5() -> list[Comparison]:
    """The simulated Table 5: ITAE as a ratio to the PD's (the paper's ITAE has no stated unit), ê in %."""
    perf = evaluate_controllers(paper_controllers(), paper_motor().position_tf)
    itae = {k: PAPER.value(f"performance.{k}")["ITAE"] for k in perf.itae}
    out = [Comparison(f"{name}: ITAE / PD's ITAE (simulated drive)", itae[name] / itae["PD"],
                      perf.itae[name] / perf.itae["PD"], "1 (ratio; ITAE's unit cancels)",
                      f"{PAPER['performance.PD'].source} (ratio of two entries)", "3.3.3")
           for name in ("PID", "PI")]
    out += [replace(compare(f"performance.{name}", e, f"{name}: relative error ê, eq. 14 (simulated "
                            "drive)", field="relative_error", chapter="3.3.3"), unit="%")
            for name, e in perf.relative_error.items()]
    return out


# --------------------------------------------------------------------------- chapter 3.3.4
def _step_gap() -> list[Comparison]:
    """The largest step gap of two motors (:func:`cdpr.synchronisation_study` without the pattern).

    The motors' spread (:func:`cdpr.synchronisation_study`'s defaults) is an assumption picked to
    give a gap of the paper's size, so the row is labelled calibrated: it
    shows the mechanism, not the paper's motors.
    """
    return [compare("synchronisation.max_step_gap", synchronisation_study(pattern=False).step_gap,
                    "largest step time gap of two motors (assumed spread, 180° step)", chapter="3.3.4",
                    calibrated=True)]


# --------------------------------------------------------------------------- chapter 4
def _moves() -> list[Comparison]:
    """The horizontal move's largest deviation beside the paper's 3 %, under five assumptions.

    The paper's 3 % is the largest deviation of its filmed (violet) paths,
    which carried the payload; its encoder (red) paths ran the motors with
    the robot not assembled, without load, and it gives no number for them.
    The load-free rows are the red paths' counterparts, the loaded row the
    violet paths'. Load-free drives: matched motors; motors 0.2 s apart (§3.3.4's step gap as a
    time gap); chapter 3.3.4's two different motors (:func:`cdpr.synchronisation_study`'s defaults,
    whose spread is calibrated to §3.3.4's 0.2 s step gap: that row is
    labelled calibrated); matched motors on the stretchy nylon line of the robot's default line
    (``cdpr.Robot``'s ``cable_modulus``, ``cable_diameter``), whose label gives what the same line does to the
    diagonal move (several times the paper's largest deviation, which the
    paper's measurements rule out). Then matched motors carrying the payload
    (:func:`cdpr.model.drum_load_torques`) through the lossless gear (λ = 1), with the diagonal move's deviation in
    the label; last, beside it, the worst loaded error over the three moves (deviation or end point, the
    move and the measure in the label): the paper's 3 % bounds every move, so this row shows the
    contradiction that the horizontal row's agreement hides.
    """
    robot = table1_robot()
    moves = paper_moves(robot)
    move, diagonal = moves["horizontal"], moves["diagonal"]
    gap = PAPER.value("synchronisation.max_step_gap")
    key = "trajectories.max_deviation_percent"
    two = synchronisation_study(pattern=False)
    matched = simulate_move(robot, move.start, move.end, load=False)
    on_diagonal = stretch_share(robot, simulate_move(robot, diagonal.start, diagonal.end, load=False))
    diagonal_pct = on_diagonal.max_stretched_deviation_percent
    ratio = diagonal_pct / PAPER.value(key)
    loaded = move_errors(robot)
    worst_move = max(loaded, key=lambda n: loaded[n].worst)
    worst = loaded[worst_move]
    measure = "end-point error" if worst.end >= worst.deviation else "deviation"
    rows = [  # (label, ours, calibrated)
        ("matched load-free motors (the red, encoder paths' counterpart; the paper gives no number for those)",
         matched.max_deviation_percent, False),
        (f"load-free motors {gap:g} s apart (§3.3.4's step gap)",
         simulate_move(robot, move.start, move.end, gap=gap, load=False).max_deviation_percent, False),
        ("chapter 3.3.4's two different load-free motors (their spread calibrated to §3.3.4's "
         f"{gap:g} s step gap)",
         simulate_move(robot, move.start, move.end, plants=two.motors, drive=two.drives,
                       load=False).max_deviation_percent,
         True),
        (f"matched load-free motors, stretch of the assumed nylon line (which puts the diagonal move at "
         f"{diagonal_pct:.1f} %, {ratio:.1f} × the paper's largest: this line contradicts the paper)",
         stretch_share(robot, matched).max_stretched_deviation_percent, False),
        (f"matched motors carrying the payload on their drums, the filmed (violet) paths' counterpart (Table 4's "
         f"PD, lossless gear λ = 1; the diagonal move: {loaded['diagonal'].deviation:.1f} %)",
         loaded["horizontal"].deviation, False),
    ]
    what = f"Largest deviation, {m_to_mm(move.length):.0f} mm horizontal move, simulated"
    return [*(compare(key, value, f"{what}, {label}", chapter="4", calibrated=calibrated)
              for label, value, calibrated in rows),
            compare(key, worst.worst, "Largest error over the three moves, simulated, matched motors carrying the "
                    f"payload (Table 4's PD, lossless gear λ = 1): the {worst_move} move's {measure}, beside the "
                    "paper's largest deviation, which bounds every move", chapter="4")]


# --------------------------------------------------------------------------- chapter 5
def _design() -> list[Comparison]:
    """The paper's chosen k = 1.42 beside our most compact k* for its 1 kg and Table 3's motor.

    Not a reproduction: the paper never runs this optimisation; the row sets
    our k* (:func:`cdpr.sizing.design.optimal_dimension_factor`: default reading,
    the motor's line along the path, torque and speed of the same instant) beside
    the paper's choice.
    """
    opt = optimal_dimension_factor()
    return [compare("sizing_input.dimension_factor", opt.dimension_factor,
                    f"Dimension factor: the paper's choice beside our optimisation k* (not in the paper; "
                    f"'{SizingInput().reading}' reading, Table 3's motor line {opt.convention}: the move's torque "
                    "and speed at the same instant)", chapter="5")]


#: The book's chapters that compare numbers with the paper, in the book's order, each with the functions making
#: its rows (in the order the chapter shows them).
_CHAPTERS: MappingProxyType[str, tuple[Callable[[], list[Comparison]], ...]] = MappingProxyType({
    "2.3": (_velocity_analysis,),
    "3.1": (_table2, _other_readings),
    "3.3.1": (_identification,),
    "3.3.2": (_loops,),
    "3.3.3": (_table5,),
    "3.3.4": (_step_gap,),
    "4": (_moves,),
    "5": (_design,),
})


def _rows(name: str) -> list[Comparison]:
    if name not in _CHAPTERS:
        raise ValueError(f"chapter must be one of {', '.join(_CHAPTERS)} (the chapters that compare with the "
                         f"paper); got {name!r}")
    out = []
    for fn in _CHAPTERS[name]:
        try:
            out += fn()
        except Exception as err:
            raise RuntimeError(f"chapter {name}: cdpr.report.comparisons.{fn.__name__}() failed: {err}") from err
    return out


def chapter(*names: str) -> ComparisonTable:
    """The comparisons of one or more chapters of the book, in the registry's order.

    Parameters
    ----------
    *names : str
        Chapters of the book that compare with the paper (``"2.3"``, ``"3.1"``, ``"3.3.1"`` to ``"3.3.4"``,
        ``"4"``, ``"5"``); a
        table of several chapters lists them in the order given.

    Returns
    -------
    ComparisonTable
        The rows, ours computed now beside the paper's.

    Raises
    ------
    ValueError
        For a chapter that is not in the registry (or none given).
    RuntimeError
        Naming the chapter and function whose comparisons failed.

    Examples
    --------
    >>> from cdpr.report import comparisons
    >>> [c.quantity for c in comparisons.chapter("3.3.4")]
    ['largest step time gap of two motors (assumed spread, 180° step)']
    """
    if not names:
        raise ValueError(f"chapter needs at least one of {', '.join(_CHAPTERS)}")
    return ComparisonTable(c for name in names for c in _rows(name))


def summary() -> ComparisonTable:
    """Every comparison with the paper the book makes: the chapters in the book's order, repeats labelled.

    Each chapter's rows as :func:`chapter` gives them, concatenated in the
    book's order, a paper value compared in several chapters marked in the
    quantity (``_label_repeats``).

    Raises
    ------
    RuntimeError
        Naming the chapter and function whose comparisons failed.
    """
    return ComparisonTable(_label_repeats(chapter(*_CHAPTERS)))



def _chapter_key(name: str) -> list[float]:
    """``"3.3.2"`` as [3, 3, 2], for sorting chapter names in the book's order."""
    return [int(p) if p.isdigit() else math.inf for p in name.split(".")]


def _same(a: float, b: float) -> bool:
    return math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12)


def _label_repeats(comparisons: Sequence[Comparison]) -> list[Comparison]:
    """Mark, in their ``quantity``, the rows whose paper value another chapter compares too.

    Rows of *different* chapters with the same paper value and source are
    repeats: a row whose value of ours also equals an earlier such row's gets
    "[repeats ch. x: <earlier quantity>]"; any other gets "[paper value also
    compared in ch. x, y]". Rows of one chapter are left alone: a chapter's
    own labels tell its rows apart.

    Parameters
    ----------
    comparisons : sequence of Comparison
        The rows, in the order shown.
    """
    out: list[Comparison] = []
    for i, c in enumerate(comparisons):
        elsewhere = [d for d in comparisons
                     if d.chapter != c.chapter and d.source == c.source and _same(d.paper, c.paper)]
        first = next((d for d in comparisons[:i] if d in elsewhere and _same(d.ours, c.ours)), None)
        if first is not None:
            note = f"[repeats ch. {first.chapter}: {first.quantity}]"
        elif elsewhere:
            chapters = sorted({d.chapter for d in elsewhere}, key=_chapter_key)
            note = f"[paper value also compared in ch. {', '.join(chapters)}]"
        else:
            note = ""
        out.append(replace(c, quantity=f"{c.quantity} {note}") if note else c)
    return out
