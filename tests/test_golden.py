"""Golden cases: a refactoring must leave the behaviour of every frozen run as it was.

Compared exactly: each run's status and its other text and integer KPIs, the kinds, order
and text fields of its events, and per controlled vehicle the number of steps and, at
every step, its phase, lane, role, neighbour ids and collision / responsibility marks.
Compared within a relative tolerance of 1e-6 (absolute 1e-9 near zero): the real KPIs,
the numbers inside events, and each vehicle's number columns (sampled once a simulated
second, and their min, max and mean over every step). Why these bounds: reordering a sum
moves a result by ulps (1e-16 relative) and the closed loop amplifies that by a few
orders at most, while any change a user could see is a millimetre per metre or more.
A refactoring that reorders an addition is therefore not a behaviour change; one that
flips a decision is (its phases or events change). The cases and the freezing command
are in ``tests/golden/cases.py``; a behaviour change re-freezes in its own commit.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent / "golden"))

import cases as golden
import compare


def test_golden_files_match_the_cases_and_kpi_columns() -> None:
    frozen = golden.GOLDEN_CSV.read_text(encoding="utf-8").splitlines(keepends=True)
    assert frozen[0] == golden.header()
    assert len(frozen) - 1 == len(golden.cases())
    runs = golden.GOLDEN_RUNS.read_text(encoding="utf-8").splitlines()
    labels = [(c.label, c.planner, c.seed) for c in golden.cases()]
    assert [(r["label"], r["planner"], r["seed"]) for r in map(json.loads, runs)] == labels


def test_the_comparison_tolerates_roundoff_and_catches_changes() -> None:
    row = {"status": "completed", "collisions_geom": "0", "min_gap_m": "4.688409082866588"}
    assert list(compare.kpi_diffs(row, {**row, "min_gap_m": "4.688409082866590"})) == []
    assert list(compare.kpi_diffs(row, {**row, "min_gap_m": "4.6884"}))
    assert list(compare.kpi_diffs(row, {**row, "status": "collision"}))
    assert list(compare.kpi_diffs(row, {**row, "collisions_geom": "1"}))
    assert list(compare.kpi_diffs({"x": ""}, {"x": "0.0"}))
    assert list(compare.kpi_diffs({"x": "inf"}, {"x": "inf"})) == []
    ev = [{"kind": "takeover", "t": 60.2}, {"kind": "merge_complete", "t": 63.1}]
    assert list(compare.event_diffs(ev, [{**ev[0], "t": 60.2 + 1e-13}, ev[1]])) == []
    assert list(compare.event_diffs(ev, ev[::-1]))
    assert list(compare.event_diffs(ev, [ev[0], {**ev[1], "t": 63.2}]))
    traj = {"ego": {"steps": 3, "text": {"phase": [[0.0, "approach"], [0.2, "merge"]]}}}
    late = {"ego": {"steps": 3, "text": {"phase": [[0.0, "approach"], [0.3, "merge"]]}}}
    assert list(compare.value_diffs(traj, traj, "t")) == []
    assert list(compare.value_diffs(traj, late, "t"))


@pytest.mark.slow
def test_golden_runs_unchanged() -> None:
    kpis_frozen = golden.read_kpis(golden.GOLDEN_CSV.read_text(encoding="utf-8"))
    runs_frozen = [
        json.loads(x) for x in golden.GOLDEN_RUNS.read_text(encoding="utf-8").splitlines()
    ]
    diffs: list[str] = []
    for i, (kpis, run) in enumerate(golden.run_all()):
        (kpis_now,) = golden.read_kpis(golden.header() + kpis)
        name = f"{kpis_now['label']} {kpis_now['planner']} seed {kpis_now['seed']}"
        found = [
            *compare.kpi_diffs(kpis_frozen[i], kpis_now),
            *compare.record_diffs(runs_frozen[i], json.loads(run)),
        ]
        diffs += [f"{name}: {d}" for d in found[:5]]
    assert not diffs, f"{len(diffs)} differences:\n" + "\n".join(diffs[:60])
