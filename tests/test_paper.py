"""Tests of ``cdpr.paper``: the values the paper reports, loaded once from ``data/paper.json``."""

from __future__ import annotations

import pytest

import cdpr

PRINTED = {
    "sizing_output.torque": 1.3741,
    "sizing_output.speed_rpm": 16.7119,
    "sizing_output.power_hp": 0.003224,
    "identification.velocity_tf_gain": 17.18,
    "identification.velocity_tf_pole": 1.933,
    "identification.fit_percent": 88.61,
    "identification.encoder_ppr": 4480,
    "identification.sample_time": 0.01,
    "synchronisation.max_step_gap": 0.2,
    "trajectories.max_deviation_percent": 3.0,
    "sizing_input.dimension_factor": 1.42,
    "motor.stall_torque": 1.42,
}


REQUIRED_SECTIONS = ["sizing_input", "sizing_output", "motor", "identification", "controllers",
                     "performance", "synchronisation", "trajectories"]


@pytest.mark.parametrize("key,value", PRINTED.items())
def test_printed_value(key, value):
    assert cdpr.PAPER.value(key) == value


def test_table4_and_table5():
    assert cdpr.PAPER.value("controllers.PID") == {"P": 0.277, "I": 0.00598, "D": 0.146, "N": 285.02}
    assert cdpr.PAPER.value("controllers.settling_times") == [1.5, 4.0]
    assert cdpr.PAPER.value("performance.PD") == {"ITAE": 8.905, "relative_error": 12.501}
    assert cdpr.PAPER.value("trajectories.diagonal") == {"dx": 0.1, "dy": 0.1}


def test_every_entry_names_its_source():
    sections = {k.split(".")[0] for k in cdpr.PAPER}
    assert set(REQUIRED_SECTIONS) <= sections
    for key in cdpr.PAPER:
        rep = cdpr.PAPER[key]
        assert rep.source.strip(), key
        assert any(w in rep.source for w in ("Table", "Eq.", "Section", "Fig.")), (key, rep.source)


def test_unknown_key_names_the_file():
    with pytest.raises(KeyError, match="paper.json"):
        cdpr.PAPER["nope.nothing"]


def test_comparison_difference():
    c = cdpr.compare("sizing_output.torque", 1.5, chapter="3.1")
    assert c.difference == pytest.approx(1.5 - 1.3741)
    assert c.difference_percent == pytest.approx(100 * (1.5 - 1.3741) / 1.3741)
    table = cdpr.report.ComparisonTable([c])
    assert "1.374" in table._repr_markdown_() and "3.1" in str(table)


def test_comparison_table_html_escapes_and_lists_every_row():
    rows = [cdpr.compare("sizing_output.torque", 1.5, "torque <max>", chapter="3.1"),
            cdpr.compare("performance.PD", 9.0, field="ITAE", chapter="3.3.3")]
    out = cdpr.report.ComparisonTable(rows)._repr_html_()
    assert out.count("<tr>") == 3
    assert "torque &lt;max&gt;" in out and "<max>" not in out
    assert "+9.2" in out  # (1.5 - 1.3741) / 1.3741


def test_paper_values_are_shown_with_the_digits_the_paper_prints():
    # typed in data/paper.json exactly as Table 2, §3.3.2 and Table 5 print them
    assert cdpr.PAPER["sizing_output.speed_rpm"].text() == "16.7119"
    assert cdpr.PAPER["controllers.settling_times"].printed == ["1.5", "4"]
    assert cdpr.PAPER["performance.PID"].text("relative_error") == "32.8871"
    rows = [cdpr.compare(k, v) for k, v in (("sizing_output.speed_rpm", 16.68), ("sizing_output.torque", 1.36),
                                            ("sizing_output.power_hp", 0.003191))]
    cells = [r[1] for r in cdpr.report.ComparisonTable(rows).rows()]
    assert cells == ["16.7119", "1.3741", "0.003224"]


def test_calibrated_rows_are_labelled():
    rows = [cdpr.compare("identification.fit_percent", 88.76, "fit", calibrated=True),
            cdpr.compare("sizing_output.torque", 1.36, "torque")]
    assert rows[0].calibrated and not rows[1].calibrated
    table = cdpr.report.ComparisonTable(rows)
    cells = [r[table.columns.index("Ours is")] for r in table.rows()]
    labels = [cdpr.report.tables._CALIBRATED_LABEL, cdpr.report.tables._COMPUTED_LABEL]
    assert cells == labels == ["calibrated to the paper", "computed"]
    assert "calibrated to the paper" in table._repr_html_()


def test_paper_table2_itself_obeys_power_is_torque_times_speed():
    tau = cdpr.PAPER.value("sizing_output.torque")
    om = cdpr.units.rpm_to_rad_s(cdpr.PAPER.value("sizing_output.speed_rpm"))
    assert cdpr.units.w_to_hp(tau * om) == pytest.approx(cdpr.PAPER.value("sizing_output.power_hp"), rel=1e-3)
