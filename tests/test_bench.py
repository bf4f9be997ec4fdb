"""The benchmark runs and reports every ratio (values are reported, never asserted)."""

import math

import pytest

from sumo_erss.studies.bench import planner_cycle_ms, run_bench


def test_planner_cycle_is_measured() -> None:
    ms = planner_cycle_ms(samples=20)
    assert math.isfinite(ms) and ms > 0.0


@pytest.mark.slow
def test_bench_quick_reports_all_ratios() -> None:
    rows = run_bench(quick=True)
    assert [r.name for r in rows] == [
        "closed loop / bare SUMO",
        "traci / libsumo",
        "planner cycle",
        "study 2 workers / ceiling",
        "dask local / pool",
        "study / serial run()",
    ]
    assert all(math.isfinite(r.value) and r.value > 0 for r in rows)
