"""Outcomes of the experiment against failures of the tool, in real SUMO: a study whose
runs all reach their simulated duration exits 0; only error and time_limit exit 1."""

from __future__ import annotations

import io
import os
from pathlib import Path

import pandas as pd
import pytest

from sumo_erss.cli import main
from sumo_erss.sim.step import Status
from sumo_erss.studies.batch import Progress, run_study
from sumo_erss.studies.grid import StudySpec

TESTS = Path(__file__).resolve().parent


@pytest.fixture
def user_planners(monkeypatch: pytest.MonkeyPatch) -> None:
    """Make tests/study_planners.py importable here and in the worker processes."""
    monkeypatch.syspath_prepend(str(TESTS))
    monkeypatch.setenv(
        "PYTHONPATH", os.pathsep.join([str(TESTS), os.environ.get("PYTHONPATH", "")])
    )


def test_only_error_and_the_time_limit_are_failures_of_the_tool() -> None:
    assert {s for s in Status if s.is_tool_failure} == {Status.ERROR, Status.TIME_LIMIT}
    assert "timeout" not in {s.value for s in Status}  # one name, one meaning


def test_a_study_whose_runs_reach_their_duration_exits_0(
    tmp_path: Path, user_planners: None, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "s"
    keep = "study_planners:KeepLanePlanner"
    argv = ["study", "run", "--scenario", "merge", "--planner", keep, "--seeds", "1-2",
            "--set", "sim.duration_s=5", "-j", "1", "--out", str(out)]  # fmt: skip
    assert main(argv) == 0
    runs = pd.read_csv(out / "runs.csv")
    assert list(runs["status"]) == ["duration_reached"] * 2
    last = capsys.readouterr().err.strip().splitlines()[-1]
    assert last.startswith("[2/2] duration_reached") and "duration_reached 2; failed 0" in last


def test_the_progress_line_counts_every_status() -> None:
    plain = io.StringIO()
    p = Progress(total=5, done=1, quiet=False, stream=plain, counts={"collision": 1})
    for status in ("completed", "merge_failed", "time_limit", "error"):
        p.update("a", status, 1.0)
    last = plain.getvalue().splitlines()[-1]
    assert "collision 1 completed 1 merge_failed 1 time_limit 1 error 1; failed 2" in last
    assert p.failed == 2 and p.completed == 1


def test_an_old_tables_timeout_is_read_by_its_reason(tmp_path: Path) -> None:
    spec = StudySpec(("merge",), ("eramp-nc",), (1, 2), fixed=(("sim.duration_s", "5"),))
    out = tmp_path / "s"
    run_study(spec, out, workers=1, quiet=True)
    runs = pd.read_csv(out / "runs.csv", dtype=str, keep_default_na=False)
    runs["status"] = "timeout"  # as 0.x wrote both
    runs.loc[0, "reason"] = "duration reached before the merge"
    runs.loc[1, "reason"] = "run exceeded its time limit of 4 s (worker killed)"
    runs.to_csv(out / "runs.csv", index=False)
    again = run_study(spec, out, workers=1, quiet=True)
    assert again.ran == 0 and again.failed == 1  # the killed one only
    back = pd.read_csv(out / "runs.csv")
    assert list(back["status"]) == ["duration_reached", "time_limit"]  # rewritten
    summary = pd.read_csv(out / "summary.csv")
    assert summary.loc[0, "duration_reached_share"] == 0.5
    assert summary.loc[0, "time_limit_share"] == 0.5
