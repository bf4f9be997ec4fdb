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
        "co-sim cost per step",
        "RSS monitor / closed loop",
        "traci / libsumo",
        "planner cycle",
        "study 2 workers / ceiling",
        "dask local / pool",
        "study / serial run()",
    ]
    assert all(math.isfinite(r.value) and r.value > 0 for r in rows)


def test_bench_json_holds_the_rows_the_machine_and_the_versions() -> None:
    import json

    from sumo_erss.studies.bench import BenchRow, bench_json

    rows = [BenchRow("closed loop / bare SUMO", 17.4, "x", "<= 4", False, "loops only")]
    doc = json.loads(json.dumps(bench_json(rows)))
    assert doc["rows"][0]["name"] == "closed loop / bare SUMO" and doc["rows"][0]["met"] is False
    assert doc["machine"]["cpus"] >= 1 and "sumo_erss_version" in doc["versions"]
