"""The README's Table 2 block: every number it types, against the package and data/paper.json."""

from __future__ import annotations

import re

import cdpr
from conftest import ROOT


def _block() -> str:
    text = (ROOT / "README.md").read_text()
    start = text.index("## Two readings of the paper's sizing program (Table 2)")
    return text[start:text.index("```", start)]


def test_readme_table2_numbers_are_the_packages():
    block = " ".join(_block().split())
    m = re.search(r"\(([\d.]+) N·m, ([\d.]+) rpm, ([\d.]+) HP against ([\d.]+) N·m, ([\d.]+) rpm, ([\d.]+) HP\)", block)
    assert m, "the README's Table 2 sentence changed: update this test"
    ours = cdpr.size_actuators()
    typed = [float(v) for v in m.groups()]
    for value, exact in zip(typed[:3], (ours.torque, ours.speed_rpm, ours.power_hp), strict=True):
        digits = len(str(value).split(".")[1])
        assert value == round(exact, digits), (value, exact)
    assert typed[3:] == [cdpr.PAPER.value(f"sizing_output.{k}") for k in ("torque", "speed_rpm", "power_hp")]


def test_readme_counts_and_percentages_are_the_packages():
    block = " ".join(_block().split())
    n = int(re.search(r"the (\d+) readings tried", block).group(1))
    assert n == len(cdpr.table2_readings())
    mass_g = float(re.search(r"an effector mass of ([\d.]+) g", block).group(1))
    closer = next(c for c in cdpr.sizing.table2_residual_closers() if c.name.startswith("effector mass"))
    assert mass_g == round(1e3 * closer.value, 1)
    pct = float(re.search(r"about (\d+) % more torque than Table 2", block).group(1))
    corrected = cdpr.report.reading_comparisons()["corrected", "torque"].difference_percent
    assert pct == round(corrected)
    within = float(re.search(r"within (\d+) % of Table 2's torque and speed", block).group(1))
    rows = cdpr.report.reading_comparisons()
    close = {name for (name, out), c in rows.items() if out != "power"
             and all(abs(rows[name, o].difference_percent) < within for o in ("torque", "speed"))}
    assert close == {"paper"}
