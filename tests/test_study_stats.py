"""A study's statistics: intervals that stay in the quantity's domain at small n, figures
that show every run and n, and a report that says which axes a figure pools."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sumo_erss.cli import main
from sumo_erss.studies.batch import run_study
from sumo_erss.studies.grid import Axis, StudySpec
from sumo_erss.studies.intervals import bootstrap_mean_ci, wilson_ci
from sumo_erss.studies.summary import summarise

lengths = st.lists(st.floats(0.0, 1e4, allow_nan=False), min_size=2, max_size=40)


@settings(max_examples=200, deadline=None)
@given(lengths)
def test_the_mean_interval_of_a_non_negative_kpi_never_goes_below_0(x: list[float]) -> None:
    lo, hi = bootstrap_mean_ci(np.array(x))
    assert 0.0 <= min(x) <= lo <= hi <= max(x)


@settings(max_examples=200, deadline=None)
@given(st.integers(0, 200), st.integers(1, 200))
def test_the_wilson_interval_stays_in_0_1_and_holds_the_share(k: int, n: int) -> None:
    k = min(k, n)
    lo, hi = wilson_ci(k, n)
    assert 0.0 <= lo <= k / n <= hi <= 1.0 and hi > lo


def test_the_summary_interval_of_a_merge_length_at_n_2_stays_positive() -> None:
    runs = pd.DataFrame({"scenario": ["m", "m"], "planner": ["p", "p"],
                         "status": ["completed"] * 2, "merge_length_m": [5.0, 60.0]})  # fmt: skip
    row = summarise(runs, []).iloc[0]
    # Student's t at n = 2 gave 32.5 -/+ 349 m
    assert (row["merge_length_m_boot95_lo"], row["merge_length_m_boot95_hi"]) == (5.0, 60.0)
    again = summarise(runs, []).iloc[0]  # a fixed seed: the same summary every time
    assert again["merge_length_m_boot95_lo"] == row["merge_length_m_boot95_lo"]


SPEC = StudySpec(
    ("merge",),
    ("eramp-nc",),
    (1, 2),
    (Axis("v2v.loss_prob", (0.0, 1.0)), Axis("rss.response_time_s", (0.5, 0.83))),
)


@pytest.fixture(scope="module")
def study(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("stats") / "study"
    run_study(SPEC, out, workers=2, quiet=True)
    return out


def test_the_report_names_the_pooled_axes(study: Path) -> None:
    assert main(["study", "report", str(study)]) == 0
    report = (study / "report.md").read_text()
    assert "*box_v2v_loss_prob: pooled over seeds and rss.response_time_s.*" in report
    assert "*box_rss_response_time_s: pooled over seeds and v2v.loss_prob.*" in report
    assert "*box_all: pooled over seeds and v2v.loss_prob, rss.response_time_s.*" in report
    assert (study / "box_all.png").stat().st_size > 10_000
    assert "merge_length_m_boot95_lo" in report and "ci95" not in report


def test_without_matplotlib_the_report_is_written_and_says_why_no_figures(
    study: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "copy"
    out.mkdir()
    for name in ("runs.csv", "study.json"):
        (out / name).write_bytes((study / name).read_bytes())
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # the viz extra is not installed
    monkeypatch.setitem(sys.modules, "matplotlib.pyplot", None)
    assert main(["study", "report", str(out)]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "figures skipped" in err[0] and "sumo-erss[viz]" in err[0]
    report = (out / "report.md").read_text()
    assert "| merge | eramp-nc |" in report and "figures skipped" in report
    assert not list(out.glob("*.png"))


def test_a_command_line_studys_report_is_titled_by_its_folder(study: Path, tmp_path: Path) -> None:
    import shutil

    out = tmp_path / "dense-loss"
    shutil.copytree(study, out)
    assert main(["study", "report", str(out), "--format", "png"]) == 0
    assert (out / "report.md").read_text().startswith("# Study dense-loss\n")  # not "study"
