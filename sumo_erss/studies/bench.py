"""``sumo-erss bench``: the performance ratios of DESIGN section 6, measured side by side.

1. closed loop (``eramp-c`` on ``merge-dense``) vs bare SUMO stepping of the same
   scenario with SUMO driving everything (target <= 1.5x);
2. the same closed loop over TraCI vs libsumo (target: libsumo >= 4x faster);
3. planner cycle (decision + path + fields) median with 20 neighbours (target <= 1 ms);
4. batch throughput, 2 worker processes vs 1 (target >= 1.8x).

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
    from sumo_erss.api import run

    return float(run(scenario, planner=planner, seed=seed, backend=backend).timing["wall_s"])


def _bare(args: tuple[str, int]) -> float:
    """The same scenario with SUMO driving every vehicle: insert, step, nothing else."""
    scenario, seed = args
    from sumo_erss.api import load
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
    from sumo_erss.planning.eramp import ERampPlanner
    from sumo_erss.road.merge import merge_geometry
    from sumo_erss.safety.params import RssParams, VehicleSize
    from sumo_erss.scenario.catalogue import scenarios_dir
    from sumo_erss.scenario.config import PlannerConfig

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
        planner = ERampPlanner(ctx)
        t0 = time.perf_counter()
        planner.plan(Observation(0.0, ego, tuple(objs)))
        times.append(time.perf_counter() - t0)
    return float(np.median(times) * 1e3)


def _batch_throughput(workers: int, runs: int) -> float:
    args = [("merge", "eramp-nc", "libsumo", seed) for seed in range(1, runs + 1)]
    t0 = time.perf_counter()
    with ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn")) as pool:
        list(pool.map(_closed_loop, args))
    return runs / (time.perf_counter() - t0)


def run_bench(quick: bool = False) -> list[BenchRow]:
    """Measure the four ratios (``quick``: fewer repetitions)."""
    reps = 1 if quick else 3
    closed = _median_of(_closed_loop, ("merge-dense", "eramp-c", "libsumo", 1), reps)
    bare = _median_of(_bare, ("merge-dense", 1), reps)
    traci = _median_of(_closed_loop, ("merge-dense", "eramp-c", "traci", 1), reps)
    cycle = planner_cycle_ms(100 if quick else 300)
    runs = 6 if quick else 12
    one = _batch_throughput(1, runs)
    two = _batch_throughput(2, runs)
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
        BenchRow(
            "batch 2 workers / 1",
            two / one,
            "x",
            ">= 1.8",
            two / one >= 1.8,
            f"{runs} merge runs: {one:.2f} vs {two:.2f} runs/s",
        ),
    ]
