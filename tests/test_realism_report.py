"""The study report's merges-against-exiD section (docs/realism.md)."""

from __future__ import annotations

import pandas as pd

from sumo_erss.studies.realism_report import exid_section


def test_the_section_marks_the_medians_outside_exid_in_bold() -> None:
    runs = pd.DataFrame(
        {
            "scenario": ["a", "a", "b"],
            "planner": ["sumo"] * 3,
            "background.drivers": ["calibrated", "calibrated", "sumo-default"],
            "merge_car_lc_share": [0.30, 0.40, 0.02],
            "merge_car_speed_mps": [22.0, 24.0, 21.0],
        }
    )
    lines = exid_section(runs, ["background.drivers"])
    assert lines[0] == "## Merges against exiD"
    assert any("0.31-0.46" in line for line in lines)
    row_a = next(line for line in lines if line.startswith("| a |"))
    row_b = next(line for line in lines if line.startswith("| b |"))
    assert "| 0.35 | 23 |" in row_a  # medians of the two runs, both in range
    assert "**0.02**" in row_b and "**21**" in row_b  # both below exiD's ranges


def test_no_section_without_merge_metrics() -> None:
    runs = pd.DataFrame({"scenario": ["a"], "planner": ["sumo"], "merge_car_lc_share": [None]})
    assert exid_section(runs, []) == []
