"""A run that fails inside (a planner's bug, a listener's, a KPI's) is a run with status
``error``: its reason the exception's one line, its traceback kept in run.json, SUMO
closed, and ``sumo-erss run`` exits 1, never 2 (2 is bad input, found before SUMO starts).

The planners are defined here and given as ``test_run_failures:Class`` (docs/api.md "Your own
planner"), on real SUMO runs of the bundled ``merge`` scenario.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from study_planners import KeepLanePlanner

import sumo_erss
from sumo_erss.cli import main
from sumo_erss.errors import InputError
from sumo_erss.planning.base import Observation, Plan
from sumo_erss.sim.backend import SumoBackend
from sumo_erss.sim.step import StepListener, StepState

HERE = Path(__file__).resolve().parent
_SHORT = {"sim.duration_s": 8.0}
_ME = "test_run_failures"


@pytest.fixture(autouse=True)
def _importable(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.syspath_prepend(str(HERE))


class RuntimeErrorPlanner(KeepLanePlanner):
    """Raises RuntimeError once the ego has planned for 1 s."""

    def plan(self, obs: Observation) -> Plan:
        if obs.time_s > 1.0 + self._first(obs):
            raise RuntimeError("a planner bug on purpose\nsecond line")
        return super().plan(obs)

    def _first(self, obs: Observation) -> float:
        self.t0_s: float = getattr(self, "t0_s", obs.time_s)
        return self.t0_s


class ValueErrorPlanner(RuntimeErrorPlanner):
    """Raises ValueError (what an internal check raises: a NaN speed, say)."""

    def plan(self, obs: Observation) -> Plan:
        if obs.time_s > 1.0 + self._first(obs):
            raise ValueError("speed must be finite, got nan")
        return KeepLanePlanner.plan(self, obs)


class FailingInitPlanner(KeepLanePlanner):
    def initialize(self, ctx: Any) -> None:
        raise RuntimeError("initialize failed on purpose")


class NotAPlanner:
    name = "not-a-planner"


class _RaisingListener(StepListener):
    def after_step(self, sumo: SumoBackend, step: StepState) -> None:
        if step.index == 5:
            raise KeyError("listener bug")


def _assert_error(result: sumo_erss.RunResult, exc_name: str, text: str) -> None:
    assert result.status == "error", (result.status, result.reason)
    assert result.reason.startswith(f"{exc_name}: ") and text in result.reason
    assert "\n" not in result.reason  # one line
    assert "Traceback (most recent call last)" in result.traceback
    assert f"{exc_name}: " in result.traceback


def _sumo_still_usable() -> None:
    """SUMO was closed: the next run in this process starts and finishes."""
    r = sumo_erss.run("merge", planner="eramp-c", overrides={"sim.duration_s": 3.0})
    assert r.status != "error", r.reason


def test_a_planner_raising_is_a_run_with_status_error_and_its_traceback(
    tmp_path: Path,
) -> None:
    r = sumo_erss.run("merge", planner=f"{_ME}:RuntimeErrorPlanner", overrides=_SHORT)
    _assert_error(r, "RuntimeError", "a planner bug on purpose")
    assert "in plan" in r.traceback and "second line" in r.traceback
    assert len(r.history) > 0  # what was recorded before the failure is kept
    r.write(tmp_path / "run")
    meta = json.loads((tmp_path / "run" / "run.json").read_text())
    assert meta["status"] == "error" and meta["traceback"] == r.traceback
    _sumo_still_usable()


def test_an_internal_value_error_is_status_error_not_bad_input() -> None:
    r = sumo_erss.run("merge", planner=f"{_ME}:ValueErrorPlanner", overrides=_SHORT)
    _assert_error(r, "ValueError", "speed must be finite")


def test_a_listener_raising_and_a_planner_failing_to_initialise() -> None:
    r = sumo_erss.run("merge", overrides=_SHORT, listeners=[_RaisingListener()])
    _assert_error(r, "KeyError", "listener bug")
    r = sumo_erss.run("merge", planner=f"{_ME}:FailingInitPlanner", overrides=_SHORT)
    _assert_error(r, "RuntimeError", "initialize failed on purpose")
    assert r.kpi_row()["status"].iloc[0] == "error"


def test_a_kpi_raising_is_status_error(monkeypatch: pytest.MonkeyPatch) -> None:
    import sumo_erss.runs
    import sumo_erss.sim.cosim

    def broken(*args: object, **kwargs: object) -> dict[str, Any]:
        raise ZeroDivisionError("a KPI bug")

    monkeypatch.setattr(sumo_erss.runs, "compute_kpis", broken)
    r = sumo_erss.run("merge", overrides=_SHORT)
    _assert_error(r, "ZeroDivisionError", "a KPI bug")
    assert r.kpi_row()["status"].iloc[0] == "error"
    monkeypatch.undo()
    monkeypatch.setattr(sumo_erss.sim.cosim, "traffic_kpis", broken)
    r = sumo_erss.run("merge", overrides=_SHORT)
    _assert_error(r, "ZeroDivisionError", "a KPI bug")


def test_bad_input_still_raises_before_sumo_starts() -> None:
    with pytest.raises(InputError, match="planner interface"):
        sumo_erss.run("merge", planner=f"{_ME}:NotAPlanner", overrides=_SHORT)


@pytest.mark.parametrize("planner", ["RuntimeErrorPlanner", "ValueErrorPlanner"])
def test_the_cli_exits_1_with_the_traceback_in_run_json(
    planner: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "run"
    argv = ["run", "merge", "--planner", f"{_ME}:{planner}", "--set", "sim.duration_s=8"]
    code = main([*argv, "--out", str(out)])
    assert code == 1, capsys.readouterr().err
    meta = json.loads((out / "run.json").read_text())
    assert meta["status"] == "error"
    assert "Traceback (most recent call last)" in meta["traceback"]
    assert ": error" in capsys.readouterr().out
