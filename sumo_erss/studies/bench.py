"""``sumo-erss bench``: the performance ratios of docs/performance.md, measured side by side.

1. closed loop (``eramp-c`` on ``merge-dense``) vs bare SUMO stepping of the same
   scenario with SUMO driving everything (target <= 1.5x);
2. the same closed loop over TraCI vs libsumo (target: libsumo >= 4x faster);
3. planner cycle (decision + path + fields) median with 20 neighbours (target <= 1 ms);
4. studies: 2 workers against 1 relative to the machine's ceiling, Dask against the
   local pool, and the study machinery's cost per run (studies/bench_study.py).

Wall times are medians of repeated runs; each simulation runs in a fresh
worker process (one SUMO per process), so the runs do not share state.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from multiprocessing import get_context
from typing import Any

import numpy as np


@dataclass(frozen=True)
class BenchRow:
    """One measured ratio: what, the value, its unit, the target and whether it is met."""

    name: str
    value: float
    unit: str
    target: str
    met: bool
    detail: str


def _closed_loop(args: tuple[str, str, str, int]) -> float:
    """Wall time of the co-simulation loop (SUMO start to close), s."""
    scenario, planner, backend, seed = args
    from sumo_erss.runs import run

    return float(run(scenario, planner=planner, seed=seed, backend=backend).timing["wall_s"])


def _bare(args: tuple[str, int]) -> float:
    """The same scenario with SUMO driving every vehicle: insert, step, nothing else."""
    scenario, seed = args
    from sumo_erss.runs import load
    from sumo_erss.sim.backend import SumoBackend
    from sumo_erss.sim.cosim import sumo_options

    cfg = load(scenario, seed=seed)
    t0 = time.perf_counter()
    pending = sorted(cfg.vehicles, key=lambda v: v.depart_s)
    with SumoBackend(sumo_options(cfg)) as sumo:
        for k in range(cfg.sim.steps):
            t = k * cfg.sim.step_length_s
            while pending and cfg.sim.warmup_s + pending[0].depart_s <= t + 1e-9:
                v = pending.pop(0)
                sumo.add_vehicle(v.id, v.route, v.type_id, v.lane, v.pos_m, v.speed_mps)
            sumo.step()
    return time.perf_counter() - t0


def _in_process(fn: Callable[[Any], float], arg: Any) -> float:
    with ProcessPoolExecutor(max_workers=1, mp_context=get_context("spawn")) as pool:
        return pool.submit(fn, arg).result()


def _median_of(fn: Callable[[Any], float], arg: Any, repeats: int) -> float:
    return statistics.median(_in_process(fn, arg) for _ in range(repeats))


def planner_cycle_ms(samples: int = 300) -> float:
    """Median planner cycle (eramp-nc decision + sigmoid + field risk), 20 neighbours, ms."""
    from pathlib import Path

    from sumo_erss.planning.base import EgoObs, ObjectObs, Observation, PlannerContext
    from sumo_erss.planning.config import PlannerConfig
    from sumo_erss.planning.eramp import ERampPlanner
    from sumo_erss.road.merge import merge_geometry
    from sumo_erss.safety.params import RssParams, VehicleSize
    from sumo_erss.scenario.catalogue import scenarios_dir

    net = Path(scenarios_dir()).parent / "networks" / "onramp" / "onramp.net.xml"
    geo = merge_geometry(
        net, ["main_in_0", "merge_1", "taper_1", "main_out_0"], ["merge_0", "taper_0"]
    )
    ctx = PlannerContext(geo, PlannerConfig(), RssParams(), VehicleSize(4.8, 1.8), 0.1)
    rng = np.random.default_rng(1)
    objs = []
    for i in range(20):
        lane = int(rng.integers(0, 2))
        objs.append(
            ObjectObs(
                f"c{i}",
                700.0 + float(rng.uniform(0, 200)),
                3.5 * lane,
                float(rng.uniform(20, 30)),
                0.0,
                4.6,
                1.8,
                lane,
            )
        )
    ego = EgoObs(760.0, -3.5, 22.0, 0.0, 0.0, -1, 4.8, 1.8)
    times = []
    for _ in range(samples):
        planner = ERampPlanner()
        planner.initialize(ctx)
        t0 = time.perf_counter()
        planner.plan(Observation(0.0, ego, tuple(objs)))
        times.append(time.perf_counter() - t0)
    return float(np.median(times) * 1e3)


def run_bench(quick: bool = False) -> list[BenchRow]:
    """Measure the four ratios (``quick``: fewer repetitions)."""
    reps = 1 if quick else 3
    closed = _median_of(_closed_loop, ("merge-dense", "eramp-c", "libsumo", 1), reps)
    bare = _median_of(_bare, ("merge-dense", 1), reps)
    traci = _median_of(_closed_loop, ("merge-dense", "eramp-c", "traci", 1), reps)
    cycle = planner_cycle_ms(100 if quick else 300)
    study = _study_rows(runs=10 if quick else 20, repeats=1 if quick else 3)
    return [
        BenchRow(
            "closed loop / bare SUMO",
            closed / bare,
            "x",
            "<= 1.5",
            closed / bare <= 1.5,
            f"eramp-c merge-dense {closed:.2f} s vs bare {bare:.2f} s",
        ),
        BenchRow(
            "traci / libsumo",
            traci / closed,
            "x",
            ">= 4",
            traci / closed >= 4.0,
            f"closed loop over TraCI {traci:.2f} s vs libsumo {closed:.2f} s",
        ),
        BenchRow(
            "planner cycle", cycle, "ms", "<= 1", cycle <= 1.0, "median, eramp-nc, 20 neighbours"
        ),
        *study,
    ]


def _study_rows(runs: int, repeats: int) -> list[BenchRow]:
    """Study scaling, Dask against the pool, and the study machinery's cost per run
    (ratios per repeat, median and min over the interleaved repeats)."""
    from sumo_erss.studies.bench_study import measure

    m = measure(runs, repeats)

    def per_repeat(fn: Callable[[int], float]) -> tuple[float, float]:
        vals = [fn(i) for i in range(repeats)]
        return statistics.median(vals), min(vals)

    def v(key: str, i: int) -> float:
        return m[key].values[i]

    scale, scale_min = per_repeat(lambda i: (v("study_1", i) / v("study_2", i))
                                  / (v("cpu_1", i) / v("cpu_2", i)))  # fmt: skip
    dask, dask_min = per_repeat(lambda i: v("dask_2", i) / v("study_2", i))
    cost, cost_min = per_repeat(lambda i: v("study_1", i) / v("serial", i))
    s1, s2, c1, c2 = (m[k].median for k in ("study_1", "study_2", "cpu_1", "cpu_2"))
    return [
        BenchRow(
            "study 2 workers / ceiling",
            scale,
            "x",
            ">= 0.95",
            scale >= 0.95,
            f"{runs} merge-dense runs: 1 worker {s1:.2f} s, 2 workers {s2:.2f} s "
            f"({s1 / s2:.2f}x); pure-Python job {c1 / c2:.2f}x; min {scale_min:.2f}",
        ),
        BenchRow(
            "dask local / pool",
            dask,
            "x",
            "<= 1.10",
            dask <= 1.10,
            f"LocalCluster 2 workers {m['dask_2'].median:.2f} s vs pool {s2:.2f} s; "
            f"min {dask_min:.2f}",
        ),
        BenchRow(
            "study / serial run()",
            cost,
            "x",
            "<= 1.05",
            cost <= 1.05,
            f"1-worker study {s1:.2f} s vs sumo_erss.run loop {m['serial'].median:.2f} s; "
            f"min {cost_min:.2f}",
        ),
    ]
