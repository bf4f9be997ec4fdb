"""Extension points without editing the package: a planner by ``module:Class`` and by the
entry-point group ``sumo_erss.planners``, and a step listener from the Python API.

The planner is ``tests/study_planners.py:KeepLanePlanner`` (keeps its lane at 15 m/s).
"""

from __future__ import annotations

import itertools
from pathlib import Path

import pytest

import sumo_erss
from sumo_erss.errors import InputError
from sumo_erss.planning.registry import planner_names
from sumo_erss.sim.backend import SumoBackend
from sumo_erss.sim.step import StepListener, StepState

HERE = Path(__file__).resolve().parent
_SHORT = {"sim.duration_s": 12.0}


@pytest.fixture(autouse=True)
def _importable(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.syspath_prepend(str(HERE))


def _ego(result: sumo_erss.RunResult) -> object:
    h = result.history
    return h[h["id"] == "ego"]


def test_a_planner_given_as_module_and_class_drives_the_ego() -> None:
    r = sumo_erss.run("merge", planner="study_planners:KeepLanePlanner", overrides=_SHORT)
    h = r.history[r.history["id"] == "ego"]
    assert r.status != "error", r.reason
    assert set(h["phase"]) == {"approach"} and set(h["target_speed"]) == {15.0}
    # the eRAMP planner on the same road merges; this one keeps the acceleration lane
    assert (h["lane"] == -1).all()
    assert abs(float(h["speed"].iloc[-1]) - 15.0) < 0.5


def test_a_planner_from_the_entry_point_group(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    dist = tmp_path / "my_planners-1.0.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: my-planners\nVersion: 1.0\n")
    (dist / "entry_points.txt").write_text(
        "[sumo_erss.planners]\nkeep-lane = study_planners:KeepLanePlanner\n"
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    assert "keep-lane" in planner_names()
    r = sumo_erss.run("merge", planner="keep-lane", overrides=_SHORT)
    assert r.planner == "keep-lane" and r.status != "error", r.reason
    h = r.history[r.history["id"] == "ego"]
    assert set(h["target_speed"]) == {15.0}


class _NotAPlanner:
    name = "broken"


def test_a_class_without_the_planner_interface_is_refused() -> None:
    import study_planners

    study_planners.NotAPlanner = _NotAPlanner  # type: ignore[attr-defined]
    with pytest.raises(InputError, match="planner interface"):
        sumo_erss.run("merge", planner="study_planners:NotAPlanner", overrides=_SHORT)


class _Counting(StepListener):
    """Remembers what it saw each step."""

    def __init__(self) -> None:
        self.before: list[int] = []
        self.after: list[tuple[int, float, float | None, str | None]] = []

    def before_step(self, sumo: SumoBackend, index: int, t_s: float) -> None:
        self.before.append(index)

    def after_step(self, sumo: SumoBackend, step: StepState) -> None:
        ego = None if step.ego is None else step.ego.speed_mps
        self.after.append(
            (step.index, step.time_s, ego, sorted(step.tracks)[0] if step.tracks else None)
        )


def test_a_step_listener_sees_every_step_and_the_ego() -> None:
    seen = _Counting()
    r = sumo_erss.run("merge", planner="eramp-nc", overrides=_SHORT, listeners=[seen])
    ego_rows = r.history[r.history["id"] == "ego"]
    steps = [a[0] for a in seen.after]
    assert steps == list(range(len(steps))) and seen.before == steps
    times = [a[1] for a in seen.after]
    assert all(b > a for a, b in itertools.pairwise(times))
    with_ego = [a for a in seen.after if a[2] is not None]
    # the ego is recorded every step from its first plan: the listener saw each of them
    assert len(with_ego) == len(ego_rows)
    assert [round(a[1], 6) for a in with_ego] == [round(float(t), 6) for t in ego_rows["t"]]


def test_a_listener_that_is_not_one_is_refused_before_sumo_starts() -> None:
    with pytest.raises(InputError, match="StepListener"):
        sumo_erss.run("merge", overrides=_SHORT, listeners=[object()])  # type: ignore[list-item]
