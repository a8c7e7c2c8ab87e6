"""The registry of comparisons with the paper (cdpr.report.comparisons): its order, its chapters, its rows.

The models behind each row are tested against independent references in their own test files; the values of ours
are checked here against the independent references of tests/references.py (hand closed forms, python-control, an
explicit saturated loop), never against the function the row calls.
"""

from __future__ import annotations

import ast
import math
import re
from types import MappingProxyType

import nbformat
import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

import cdpr
from cdpr.control.synchronisation import _motor_pair
from cdpr.report import comparisons
from conftest import NOTEBOOKS, ROOT
from references import (
    CORR_RPM,
    CORR_TAU,
    INDEPENDENT,
    PAPER_RPM,
    PAPER_TAU,
    g,
    h,
    horsepower,
    m,
    peak_speed_rpm,
    python_control_gap,
    quasi_static_end_percent,
    r,
    saturated_drive,
    simulate_linear,
)

SRC = ROOT / "src" / "cdpr"


def _title_chapters(nb) -> list[str]:
    """The chapters a notebook's title names: "# 3.3.2–3.3.3 Controller design" gives ["3.3.2", "3.3.3"]."""
    match = re.match(r"# ([\d.]+)(?:–([\d.]+))?\s", nb.cells[0].source)
    return [c for c in match.groups() if c] if match else []


def _code(nb) -> str:
    return "\n".join(c.source for c in nb.cells if c.cell_type == "code")


NOTEBOOK_CHAPTERS = {path.stem: _title_chapters(nbformat.read(path, as_version=4)) for path in NOTEBOOKS}


@pytest.fixture(scope="module")
def rows() -> dict[str, cdpr.report.ComparisonTable]:
    return {name: comparisons.chapter(name) for name in comparisons._CHAPTERS}


# --- the registry ----------------------------------------------------------------------------------------------

def test_registry_follows_the_chapters_of_the_notebooks():
    book_order = [c for chapters in NOTEBOOK_CHAPTERS.values() for c in chapters]
    assert book_order[:3] == ["2.1", "2.2", "2.3"]  # the titles are read
    assert [c for c in book_order if c in comparisons._CHAPTERS] == list(comparisons._CHAPTERS)


def test_each_notebook_shows_the_registry_rows_of_its_own_chapters():
    shown = set()
    for path in NOTEBOOKS:
        code = _code(nbformat.read(path, as_version=4))
        assert "paper_comparisons" not in code, path.name
        for call in re.findall(r"comparisons\.chapter\(([^)]*)\)", code):
            names = re.findall(r"\"([^\"]+)\"", call)
            assert names and set(names) <= set(NOTEBOOK_CHAPTERS[path.stem]), (path.name, call)
            shown |= set(names)
        if "comparisons.summary()" in code:
            shown |= set(NOTEBOOK_CHAPTERS[path.stem])
    assert shown == set(comparisons._CHAPTERS)


def test_every_chapter_makes_rows_of_its_own(rows):
    assert isinstance(comparisons._CHAPTERS, MappingProxyType)
    for name, table in rows.items():
        assert len(table) > 0, name
        assert all(isinstance(c, cdpr.paper.Comparison) and c.chapter == name and math.isfinite(c.ours) for c in table)


def test_labels_are_unique(rows):
    labels = [c.quantity for table in rows.values() for c in table]
    assert len(labels) == len(set(labels))


def test_summary_is_the_chapters_concatenated_with_repeats_labelled(rows):
    """Only Table 2's speed is compared in two chapters (2.3 and 3.1). By hand, from the closed forms: chapter 2.3's
    rows are the derived and the printed eq. 8 with the lowest centres at y = h/2; a 3.1 speed row of the same value
    repeats the first, any other is labelled as compared in 2.3 too; every other row is the chapter's own."""
    concatenated = [c for table in rows.values() for c in table]
    summary = comparisons.summary()
    assert isinstance(summary, cdpr.report.ComparisonTable) and cdpr.summary is comparisons.summary
    derived, printed = rows["2.3"]
    by_hand = {peak_speed_rpm(h / 2, printed=False): derived.quantity, peak_speed_rpm(h / 2, printed=True):
               printed.quantity}
    repeated = set()
    for s, c in zip(summary, concatenated, strict=True):
        assert (s.chapter, s.paper, s.ours, s.unit) == (c.chapter, c.paper, c.ours, c.unit)
        if c.chapter == "2.3":
            expected = f"{c.quantity} [paper value also compared in ch. 3.1]"
        elif c.chapter == "3.1" and c.unit == "rpm":
            earlier = next((q for v, q in by_hand.items() if c.ours == pytest.approx(v, rel=1e-9)), None)
            repeated |= {re.search(r"other reading '([^']+)'", c.quantity)[1]} if earlier else set()
            expected = (f"{c.quantity} [repeats ch. 2.3: {earlier}]" if earlier
                        else f"{c.quantity} [paper value also compared in ch. 2.3]")
        else:
            expected = c.quantity
        assert s.quantity == expected
    # the readings with the derived eq. 8 inside the frame, and the printed one inside it
    assert repeated == {"corrected", "tension-plus-min", "start-point", "printed-inside"}


def test_several_chapters_in_one_table(rows):
    assert list(comparisons.chapter("3.3.2", "3.3.3")) == [*rows["3.3.2"], *rows["3.3.3"]]


def test_no_model_module_defines_paper_comparisons():
    defined = [path.relative_to(SRC).as_posix() for path in SRC.rglob("*.py")
               if any(isinstance(node, ast.FunctionDef) and node.name == "paper_comparisons"
                      for node in ast.parse(path.read_text(encoding="utf-8")).body)]
    assert defined == []


def test_no_module_scans_the_package():
    for path in SRC.rglob("*.py"):
        text = path.read_text(encoding="utf-8")
        assert "pkgutil" not in text, path.name
        if path.name != "__init__.py":  # the lazy import of cdpr.model.symbolic, cdpr.plots, ...
            assert "import_module" not in text, path.name


def test_an_unknown_chapter_is_named():
    with pytest.raises(ValueError, match=r"chapter must be one of 2\.3, 3\.1, .*; got '2\.1'"):
        comparisons.chapter("2.1")
    with pytest.raises(ValueError, match="at least one"):
        comparisons.chapter()


def test_a_failing_chapter_names_its_function(monkeypatch):
    def boom():
        raise ValueError("no data")

    monkeypatch.setattr(comparisons, "_CHAPTERS", MappingProxyType({"4": (boom,)}))
    with pytest.raises(RuntimeError, match=r"chapter 4: cdpr\.report\.comparisons\.boom\(\) failed: no data"):
        comparisons.summary()


def test_label_repeats():
    def row(q, paper, ours, chapter, source="Table 2"):
        return cdpr.paper.Comparison(q, paper, ours, "rpm", source, chapter)

    rows = [row("a", 16.7, 17.8, "2.3"), row("b", 16.7, 15.7, "2.3"), row("c", 16.7, 17.8, "3.1"),
            row("d", 16.7, 20.0, "3.1"), row("e", 1.0, 1.0, "3.3.2", "x"), row("f", 1.0, 1.0, "3.3.2", "x")]
    q = [c.quantity for c in comparisons._label_repeats(rows)]
    assert q[0] == "a [paper value also compared in ch. 3.1]"
    assert q[1] == "b [paper value also compared in ch. 3.1]"
    assert q[2] == "c [repeats ch. 2.3: a]"
    assert q[3] == "d [paper value also compared in ch. 2.3]"
    assert q[4:] == ["e", "f"]  # one chapter's rows are told apart by its own labels


def test_summary_labels_the_table2_speed_of_chapters_2_3_and_3_1():
    speed = [c for c in comparisons.summary() if c.source == cdpr.PAPER["sizing_output.speed_rpm"].source]
    assert {c.chapter for c in speed} == {"2.3", "3.1"}
    assert all("[repeats ch." in c.quantity or "[paper value also compared in ch." in c.quantity for c in speed)


# --- the rows of each chapter ----------------------------------------------------------------------------------

def test_chapter_2_3_is_the_peak_motor_speed_by_hand(rows):
    """Table 1's move inside the frame (lowest centres at y = h/2): the closed forms of references.py, both eq. 8s."""
    derived, printed = rows["2.3"]
    assert all(c.unit == "rpm" and c.paper == cdpr.PAPER.value("sizing_output.speed_rpm") for c in rows["2.3"])
    assert derived.ours == pytest.approx(peak_speed_rpm(h / 2, printed=False), rel=1e-9)
    assert printed.ours == pytest.approx(peak_speed_rpm(h / 2, printed=True), rel=1e-9)
    assert derived.ours > printed.ours  # the derived J⁻¹ asks more of the motor than eq. 8 as printed


def test_chapter_3_1_is_table2_against_the_paper_reading_closed_form(rows):
    main = rows["3.1"][:3]
    assert [c.quantity.split(" (")[0] for c in main] == ["Minimum torque required", "Maximum velocity", "Power"]
    assert all("'paper' reading, selected to match Table 2" in c.quantity and c.calibrated for c in main)
    assert [c.ours for c in main] == pytest.approx([PAPER_TAU, PAPER_RPM, horsepower(PAPER_TAU, PAPER_RPM)], rel=1e-9)
    assert [c.paper for c in main] == [cdpr.PAPER.value(f"sizing_output.{k}") for k in ("torque", "speed_rpm",
                                                                                          "power_hp")]
    # The other readings, by hand where a closed form exists; an output equal to the paper reading's is left out:
    # only 'floor-line' keeps the paper's placement, hence its torque (the paper reading's peak tension).
    others = {(re.search(r"other reading '([^']+)'", c.quantity)[1], c.quantity.split()[2].rstrip(",")): c.ours
              for c in rows["3.1"][3:]}
    readings = [x.name for x in cdpr.table2_readings()][1:]
    assert list(others) == [(n, o) for n in readings for o in ("torque", "speed", "power")
                            if (n, o) != ("floor-line", "torque")]
    floor_rpm, inside_printed_rpm = peak_speed_rpm(0.0, printed=False), peak_speed_rpm(h / 2, printed=True)
    by_hand = {("corrected", "torque"): CORR_TAU, ("corrected", "speed"): CORR_RPM,
               ("corrected", "power"): horsepower(CORR_TAU, CORR_RPM),
               ("floor-line", "speed"): floor_rpm, ("floor-line", "power"): horsepower(PAPER_TAU, floor_rpm),
               ("printed-inside", "torque"): CORR_TAU, ("printed-inside", "speed"): inside_printed_rpm,
               ("printed-inside", "power"): horsepower(CORR_TAU, inside_printed_rpm),
               ("tension-plus-min", "torque"): CORR_TAU + 0.1 * m * g * r, ("tension-plus-min", "speed"): CORR_RPM}
    assert {k: others[k] for k in by_hand} == pytest.approx(by_hand, rel=1e-9)


def test_table2_readings_leave_out_what_repeats_ours():
    ours = cdpr.size_actuators()
    others = list(comparisons.reading_comparisons(changed_only=True).values())
    assert others
    for c in others:
        assert c.chapter == "3.1" and "other reading" in c.quantity
        value = {"N m": ours.torque, "rpm": ours.speed_rpm, "HP": ours.power_hp}[c.unit]
        assert c.ours != pytest.approx(value, rel=1e-12)


def test_chapter_3_3_1_rows_are_all_calibrations(rows):
    table = rows["3.3.1"]
    assert len(table) == 8 and all("(synthetic data;" in r.quantity for r in table)
    # each quantity twice, the MATLAB-like (instantaneous) fit first: it measures what MATLAB's tfest measured
    assert [("MATLAB-like" in r.quantity, "encoder-model" in r.quantity) for r in table] == [(True, False),
                                                                                             (False, True)] * 4
    assert [r.paper for r in table[::2]] == [r.paper for r in table[1::2]] == [17.18, 1.933, 88.61, 150.0]
    # the encoder model reads each sample half a period late, so its pole is p·T/2 higher (T = 0.01 s)
    inst_pole, enc_pole = table[2].ours, table[3].ours
    assert enc_pole / inst_pole == pytest.approx(1 + 1.933 * 0.01 / 2, rel=1e-3)
    # every row comes from a stand-in made to land on the paper: all are labelled, none is a result
    assert all(r.calibrated for r in table)
    assert str(table).count(cdpr.report.tables._CALIBRATED_LABEL) == 8 and "88.61" in str(table)


def test_chapter_3_3_2_settling_times_are_python_controls(rows):
    settling = [c for c in rows["3.3.2"] if "settling time" in c.quantity]
    assert [c.quantity.split()[0] for c in settling] == ["PID", "PI", "PD"]
    for c in settling:
        name = c.quantity.split()[0]
        assert c.ours == pytest.approx(INDEPENDENT[name][0], abs=2e-3)
        assert c.paper == {"PID": 1.5, "PI": 4.0, "PD": 1.5}[name]
    assert sum("damping ratio" in c.quantity for c in rows["3.3.2"]) == 3


def test_chapter_3_3_3_is_table5_simulated(rows):
    """Each loop on the pattern by an explicit saturated, quantised loop (references.saturated_drive), then eq. 13
    (∫ t |e| dt, trapezoids) and eq. 14 (100/N Σ |e / r| over the samples with |r| above 1 % of its largest) by
    hand."""
    sig = cdpr.control.pattern_signal(0.01)
    itae, rel = {}, {}
    for name, c in cdpr.paper_controllers().items():
        e = saturated_drive(c, cdpr.paper_motor().position_tf, sig.t, sig.r) - sig.r
        weighted = sig.t * np.abs(e)
        itae[name] = float(np.sum((weighted[1:] + weighted[:-1]) / 2 * np.diff(sig.t)))
        keep = np.abs(sig.r) > 0.01 * np.abs(sig.r).max()
        rel[name] = 100 * float(np.mean(np.abs(e[keep] / sig.r[keep])))
    ratios, errors = rows["3.3.3"][:2], rows["3.3.3"][2:]
    # Table 5's ITAE: PID 21.68, PI 16.44 over PD 8.905
    assert [c.paper for c in ratios] == pytest.approx([21.68 / 8.905, 16.44 / 8.905])
    assert [c.ours for c in ratios] == pytest.approx([itae[n] / itae["PD"] for n in ("PID", "PI")], rel=1e-9)
    assert [c.ours for c in errors] == pytest.approx([rel[n] for n in ("PID", "PI", "PD")], rel=1e-9)
    assert all(c.unit == "%" for c in errors)


def test_chapter_3_3_4_is_the_step_gap(rows):
    (c,) = rows["3.3.4"]
    # the motors' linear loops by python-control; quantisation and saturation add a creep of a few samples
    linear = python_control_gap(*_motor_pair()[0])
    assert linear <= c.ours <= linear + 0.03 and c.paper == cdpr.PAPER.value("synchronisation.max_step_gap")
    assert c.calibrated and c.paper_printed == "0.2"  # the spread is an assumption picked to give a gap this size
    assert sum("gap of two motors" in s.quantity for s in comparisons.summary()) == 1


def _linear_deviation_percent(robot, move):
    """Independent reference: each drum's loop by python-control (references.simulate_linear: forced_response of the
    sampled linear loop), then forward kinematics and the distance to the segment."""
    t = 0.01 * np.arange(501)
    x, _, _ = cdpr.quintic(move.start[0], move.end[0], 2.0, t)
    y, _, _ = cdpr.quintic(move.start[1], move.end[1], 2.0, t)
    l0 = np.array(cdpr.inverse_kinematics(robot, *move.start))[:, None]
    q = (np.array(cdpr.inverse_kinematics(robot, x, y)) - l0) / robot.pulley_radius
    pd, plant = cdpr.paper_controllers()["PD"], cdpr.paper_motor().position_tf
    q_sim = np.stack([simulate_linear(pd, plant, t, np.degrees(qi)) for qi in q])
    xs, ys = cdpr.forward_kinematics(robot, *(l0 + robot.pulley_radius * np.radians(q_sim)))
    return 100 * cdpr.motion.path_distance(xs, ys, move.start, move.end).max() / move.length


def test_chapter_4_is_the_horizontal_moves_deviation_under_five_assumptions(rows, robot, moves):
    comps = rows["4"]
    assert len(comps) == 6
    assert all(c.paper == cdpr.PAPER.value("trajectories.max_deviation_percent") for c in comps)
    matched, gap, pair, stretch, loaded, _ = (c.ours for c in comps)
    # the full drive differs from the linear loop by its encoder counts: 1 count = 0.080° of drum, 70 µm of
    # cable, ~0.1 mm of effector at most, 0.05 % of the 200 mm move
    assert matched == pytest.approx(_linear_deviation_percent(robot, moves["horizontal"]), abs=0.05)
    assert matched < pair and matched < gap
    assert stretch > matched
    assert loaded > matched


def test_chapter_4_stretch_row_names_the_diagonal_contradiction(rows, robot, moves):
    """The stretch row's label says what the same line does to the diagonal move, computed, not typed."""
    label = rows["4"][3].quantity
    d = moves["diagonal"]
    res = cdpr.simulate_move(robot, d.start, d.end, load=False)
    pct = 100 * cdpr.motion.stretch_share(robot, res).max_stretched_deviation / res.length
    assert f"diagonal move at {pct:.1f} %" in label
    assert pct > cdpr.PAPER.value("trajectories.max_deviation_percent")
    assert "contradicts the paper" in label


def test_chapter_4_only_the_motor_pair_row_is_calibrated(rows):
    """The pair's spread is calibrated to §3.3.4's 0.2 s gap (synchronisation_study's defaults), so that row says so."""
    comps = rows["4"]
    assert [c.calibrated for c in comps] == [False, False, True, False, False, False]
    assert "calibrated" in comps[2].quantity


def test_chapter_4_worst_loaded_row_is_the_vertical_end_of_the_quasi_static_sag(rows, moves):
    """The worst loaded error over the three moves: the vertical move's end, within 1 % of the move of the hand
    quasi-static sag (references.quasi_static_end_percent); both loaded rows name the lossless gear."""
    horizontal, worst = rows["4"][-2:]
    assert "λ = 1" in horizontal.quantity and "λ = 1" in worst.quantity
    assert "vertical move's end-point error" in worst.quantity
    assert worst.ours == pytest.approx(quasi_static_end_percent(moves["vertical"]), abs=1.0)
    assert worst.ours > 10 * worst.paper  # the contradiction the horizontal row's agreement hides


def test_chapter_5_is_our_optimisation_beside_the_papers_k(rows):
    (c,) = rows["5"]
    assert c.paper == cdpr.PAPER.value("sizing_input.dimension_factor")
    assert "our optimisation" in c.quantity and "not in the paper" in c.quantity and "along-path" in c.quantity
    def lift_load(k):
        """Worst motoring load τ/1.42 + n/150 - 1 of Table 3's motor on the drop run upwards at frame factor k,
        paper reading, by hand: on the centreline, a = (0.9 k - 0.12)/2, d = 0.3 k - y - 0.02 for y in
        [0.1, 0.3] m; each side holds 9.81 L/(2 d) N on the 5 cm drum, the printed eq. 8 turns it at
        (d - 0.02)·0.2/(L·0.05) rad/s; the worst y by scipy's bounded search (and the ends)."""
        width, height = 0.9 * k, 0.3 * k

        def load(y):
            a, d = (width - 0.12) / 2, height - y - 0.02
            length = math.hypot(a, d)
            rpm = (d - 0.02) * 0.2 / (length * 0.05) * 60 / (2 * math.pi)
            return 9.81 * length / (2 * d) * 0.05 / 1.42 + rpm / 150

        inner = minimize_scalar(lambda y: -load(y), bounds=(0.1, 0.3), method="bounded", options={"xatol": 1e-12})
        return max(load(0.1), load(0.3), -inner.fun) - 1

    assert c.ours == pytest.approx(brentq(lift_load, 1.2, 2.0, xtol=1e-14), rel=1e-7)


def test_only_the_paper_reading_gets_all_three_outputs_within_1_5_percent():
    rows = cdpr.report.reading_comparisons()
    close = {name for (name, _), c in rows.items()
             if all(abs(rows[name, o].ours / rows[name, o].paper - 1) < 0.015 for o in ("torque", "speed", "power"))}
    assert close == {"paper"}


def test_reading_comparisons_cover_every_reading_and_output():
    rows = cdpr.report.reading_comparisons()
    names = [r.name for r in cdpr.table2_readings()]
    assert list(rows) == [(n, o) for n in names for o in ("torque", "speed", "power")]
    assert rows["paper", "torque"].ours == pytest.approx(PAPER_TAU, rel=1e-9)
    assert rows["corrected", "speed"].ours == pytest.approx(CORR_RPM, rel=1e-9)
    assert rows["paper", "power"].paper == cdpr.PAPER.value("sizing_output.power_hp")
    assert "default reading 'paper'" in rows["paper", "torque"].quantity
    assert all(c.chapter == "3.1" for c in rows.values())


def test_pi_settling_row_is_marked_inferred():
    """§3.3.2 prints "settling times 1.5 and 4 seconds" for three loops without saying whose; the 4 s is the PI's
    only by our reading, so that row (and only it) is flagged and its table cell says "(inferred)"."""
    assert "settling times 1.5 and 4 seconds" in cdpr.PAPER["controllers.settling_times"].source
    rows = [c for c in comparisons.chapter("3.3.2") if "settling time" in c.quantity]
    flagged = {c.quantity.split()[0] for c in rows if c.paper_inferred}
    assert flagged == {"PI"} == set(cdpr.control.pid._PAPER_SETTLING_INFERRED)
    pi = next(c for c in rows if c.paper_inferred)
    assert pi.paper == 4.0
    cells = cdpr.report.ComparisonTable(rows).rows()
    assert [cell[1].endswith("(inferred)") for cell in cells] == [c.paper_inferred for c in rows]


def test_table2_agreement_is_worded_as_a_calibration():
    """Issue 24 item 9: under the default reading, Table 2's torque, speed and power come out within 1.02 % (the
    independent closed forms of tests/references.py against data/paper.json); since that reading was selected
    because it lands there, the introduction and chapter 2.3 call the agreement a calibration, not a reproduction."""
    ours = {"torque": PAPER_TAU, "speed_rpm": PAPER_RPM, "power_hp": horsepower(PAPER_TAU, PAPER_RPM)}
    worst = max(abs(100 * (v / cdpr.PAPER.value(f"sizing_output.{k}") - 1)) for k, v in ours.items())
    assert worst == pytest.approx(1.02, abs=0.01)
    for stem in ("00_introduction", "03_velocity_analysis"):
        text = " ".join(c.source for c in nbformat.read(NOTEBOOKS[0].parent / f"{stem}.ipynb", as_version=4).cells
                        if c.cell_type == "markdown")
        assert "reproduces Table 2" not in text and "settles it" not in text
        assert "calibrat" in text and "selected" in text
