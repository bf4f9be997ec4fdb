"""``sumo-erss bench``: the performance ratios of docs/performance.md, measured side by side.

1. closed loop (``eramp-c`` on ``merge-dense``) vs bare SUMO stepping of the same
   scenario with SUMO driving everything, the loops alone over the same number of steps
   (target <= 4x), and the co-simulation's cost per step above bare SUMO (<= 0.45 ms);
   start-up (imports, SUMO load, TraCI connect, close) is reported on its own;
2. the same closed loop over TraCI vs libsumo, loops only (target: libsumo >= 4x faster);
3. eramp-c's ``plan()`` on observations replayed from real merge-dense runs, median and
   p99 in the lane change (targets 0.3 / 1 ms); each connected vehicle's cost against a
   background vehicle's (<= 5x); one run's peak memory (<= 110 MiB); the import time of
   the package and of the CLI's help (<= 0.1 / 0.15 s) (bench/parts.py);
4. studies: 2 workers against 1 relative to the machine's ceiling, Dask against the
   local pool, and the study machinery's cost per run (bench/study.py).

Each repeat runs the closed loop, the bare loop and the TraCI loop one after the other,
each in a fresh process (one SUMO per process); ratios are taken per repeat and
reported as median and min. ``sumo-erss bench`` also writes ``bench.json``.
"""

from __future__ import annotations

import dataclasses
import datetime
import os
import platform
from typing import Any

from sumo_erss.bench.automation import automation_rows
from sumo_erss.bench.env_rows import env_rows
from sumo_erss.bench.loop import loop_repeats, loop_rows
from sumo_erss.bench.parts import connected_row, memory_and_import_rows, planner_rows
from sumo_erss.bench.row import BenchRow
from sumo_erss.bench.study import study_rows
from sumo_erss.studies.rows import versions


def run_bench(quick: bool = False) -> list[BenchRow]:
    """Measure every row (``quick``: fewer repetitions)."""
    reps = 1 if quick else 3
    loops = loop_repeats(reps)
    planner = planner_rows(seeds=(1,) if quick else (1, 2, 3), repeats=1 if quick else 3)
    connected = connected_row(reps)
    parts = memory_and_import_rows(repeats=2 if quick else 5)
    study = study_rows(runs=10 if quick else 20, repeats=1 if quick else 3)
    envs = env_rows(repeats=reps)
    automation = automation_rows(reps)
    return [*loop_rows(loops), *planner, connected, *automation, *study, *parts, *envs]


def bench_json(rows: list[BenchRow]) -> dict[str, Any]:
    """``bench.json``: the rows with the machine and versions, to compare runs over time."""
    return {
        "date": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "machine": {
            "platform": platform.platform(),
            "cpus": os.cpu_count(),
            "load_avg_1m": os.getloadavg()[0] if hasattr(os, "getloadavg") else None,
        },
        "versions": versions(),
        "rows": [dataclasses.asdict(r) for r in rows],
    }
