"""``sumo-erss bench``: the performance ratios of docs/performance.md, measured side by side.

1. closed loop (``eramp-c`` on ``merge-dense``) vs bare SUMO stepping of the same
   scenario with SUMO driving everything, the loops alone over the same number of steps
   (target <= 4x), and the co-simulation's cost per step above bare SUMO (<= 0.45 ms);
   start-up (imports, SUMO load, TraCI connect, close) is reported on its own;
2. the same closed loop over TraCI vs libsumo, loops only (target: libsumo >= 4x faster);
3. eramp-c's ``plan()`` on observations replayed from real merge-dense runs, median and
   p99 in the lane change (targets 0.3 / 1 ms); each connected vehicle's cost against a
   background vehicle's (<= 5x); one run's peak memory (<= 110 MiB); the import time of
   the package and of the CLI's help (<= 0.1 / 0.15 s) (studies/bench_parts.py);
4. studies: 2 workers against 1 relative to the machine's ceiling, Dask against the
   local pool, and the study machinery's cost per run (studies/bench_study.py).

Each repeat runs the closed loop, the bare loop and the TraCI loop one after the other,
each in a fresh process (one SUMO per process); ratios are taken per repeat and
reported as median and min. ``sumo-erss bench`` also writes ``bench.json``.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from multiprocessing import get_context
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # (imported inside the functions: `sumo-erss bench` starts fast)
    from sumo_erss.scenario.config import ScenarioConfig, VehicleConfig
    from sumo_erss.sim.sumo_types import SumoOptions


@dataclass(frozen=True)
class BenchRow:
    """One measured ratio: what, the value, its unit, the target and whether it is met
    (None: a row reported without a target)."""

    name: str
    value: float
    unit: str
    target: str
    met: bool | None
    detail: str


def _closed_loop(args: tuple[str, str, str, int]) -> tuple[float, float, float, float]:
    """The co-simulation in a fresh process: (loop s after the warm-up, start-up and close
    s, simulated s, the RSS monitor's s). Imports, SUMO's start (and TraCI's connect) and
    the close are the start-up; the warm-up (SUMO's traffic alone, the ego not yet in) is
    in neither."""
    scenario, planner, backend, seed = args
    t0 = time.perf_counter()
    from sumo_erss.runs import run

    r = run(scenario, planner=planner, seed=seed, backend=backend)
    total = time.perf_counter() - t0
    startup = total - float(r.timing["loop_s"])
    loop = float(r.timing["loop_after_warmup_s"])
    return loop, startup, float(r.timing["sim_s"]), float(r.timing["monitor_s"])


def _bare(args: tuple[str, int, float, bool]) -> tuple[float, float, float]:
    """The same scenario with SUMO driving every vehicle for the same number of steps the
    closed loop ran: insert, step, nothing else; timed as :func:`_closed_loop`. With
    ``outputs``, SUMO writes what the closed loop has it write for the traffic KPIs (the
    SSM device in every vehicle, tripinfo, the induction loops)."""
    scenario, seed, sim_s, outputs = args
    t0 = time.perf_counter()
    from sumo_erss.road.merge import merge_geometry
    from sumo_erss.scenario.catalogue import resolve
    from sumo_erss.scenario.load import load_scenario
    from sumo_erss.sim.cosim import sumo_options, with_traffic_outputs

    # sumo_erss.load's way for a name and a seed, with no more of sumo_erss than starting
    # SUMO takes: _bare_peak_mib reads this process's peak memory
    cfg = load_scenario(resolve(scenario), {"seed": str(seed)})
    steps = max(round(sim_s / cfg.sim.step_length_s), 1)
    pending = sorted(cfg.vehicles, key=lambda v: v.depart_s)
    warm_k = round(cfg.sim.warmup_s / cfg.sim.step_length_s)
    options, files = sumo_options(cfg), None
    if outputs and cfg.sim.traffic_kpis:
        road = cfg.road
        geometry = merge_geometry(cfg.network, road.target_lanes, road.merge_lanes, road.left_lanes)
        options, files = with_traffic_outputs(options, cfg, geometry, None)
    try:
        return _bare_loop(options, cfg, steps, warm_k, pending, t0)
    finally:
        if files is not None:
            files.discard()


def _bare_peak_mib(args: tuple[str, int, float]) -> float:
    """The peak resident memory of a fresh process in which bare SUMO runs the scenario to
    ``sim_s`` writing the closed loop's traffic-KPI outputs (pandas never imported), MiB:
    the floor under one run's peak."""
    from sumo_erss.studies.bench_parts import peak_rss_mib

    scenario, seed, sim_s = args
    _bare((scenario, seed, sim_s, True))
    return peak_rss_mib()


def _bare_loop(
    options: SumoOptions,
    cfg: ScenarioConfig,
    steps: int,
    warm_k: int,
    pending: list[VehicleConfig],
    t0: float,
) -> tuple[float, float, float]:
    """:func:`_bare`'s stepping: (loop s after the warm-up, start-up s, steps timed)."""
    from sumo_erss.sim.backend import SumoBackend

    with SumoBackend(options) as sumo:
        t_loop = t_warm = time.perf_counter()
        for k in range(steps):
            if k == warm_k:
                t_warm = time.perf_counter()
            t = k * cfg.sim.step_length_s
            while pending and cfg.sim.warmup_s + pending[0].depart_s <= t + 1e-9:
                v = pending.pop(0)
                sumo.add_vehicle(v.id, v.route, v.type_id, v.lane, v.pos_m, v.speed_mps)
            sumo.step()
        end = time.perf_counter()
    total = time.perf_counter() - t0
    return end - t_warm, total - (end - t_loop), float(max(steps - warm_k, 1))


def _in_process(fn: Callable[[Any], Any], arg: Any) -> Any:
    with ProcessPoolExecutor(max_workers=1, mp_context=get_context("spawn")) as pool:
        return pool.submit(fn, arg).result()


@dataclass(frozen=True)
class LoopRepeat:
    """One interleaved repeat of the closed-loop rows (s)."""

    closed_loop_s: float
    closed_startup_s: float
    bare_loop_s: float
    bare_startup_s: float
    traci_loop_s: float
    traci_startup_s: float
    sim_s: float
    steps: int
    monitor_s: float = 0.0  # the RSS monitor's share of the libsumo closed loop, s
    #: bare SUMO writing the closed loop's traffic-KPI outputs (SSM, tripinfo, loops), s
    bare_outputs_loop_s: float = 0.0


def loop_repeats(repeats: int, scenario: str = "merge-dense", seed: int = 1) -> list[LoopRepeat]:
    """Closed loop (libsumo), bare SUMO over the same steps, and the closed loop over
    TraCI, one after the other in each repeat, each in a fresh process."""
    out = []
    for _ in range(repeats):
        c_loop, c_start, sim_s, mon = _in_process(
            _closed_loop, (scenario, "eramp-c", "libsumo", seed)
        )
        b_loop, b_start, n = _in_process(_bare, (scenario, seed, sim_s, False))
        o_loop, _, _ = _in_process(_bare, (scenario, seed, sim_s, True))
        steps = int(n)
        t_loop, t_start, _, _ = _in_process(_closed_loop, (scenario, "eramp-c", "traci", seed))
        out.append(
            LoopRepeat(c_loop, c_start, b_loop, b_start, t_loop, t_start, sim_s, steps, mon,
                       o_loop)
        )  # fmt: skip
    return out


def run_bench(quick: bool = False) -> list[BenchRow]:
    """Measure every row (``quick``: fewer repetitions)."""
    reps = 1 if quick else 3
    loops = loop_repeats(reps)
    planner = _planner_rows(seeds=(1,) if quick else (1, 2, 3), repeats=1 if quick else 3)
    connected = _connected_row(reps)
    parts = _memory_and_import_rows(repeats=2 if quick else 5)
    study = _study_rows(runs=10 if quick else 20, repeats=1 if quick else 3)
    return [*_loop_rows(loops), *planner, connected, *study, *parts]


def _planner_rows(seeds: tuple[int, ...], repeats: int) -> list[BenchRow]:
    """eramp-c's plan() on observations replayed from merge-dense runs, by phase."""
    from sumo_erss.studies.bench_parts import median, p99, planner_replay

    rt = _in_process(planner_replay, ("merge-dense", "eramp-c", seeds, repeats))
    lc = rt.by_phase_ms.get("changing", [])
    med, tail = median(lc), p99(lc)
    phases = ", ".join(
        f"{ph} {median(v):.2f}/{p99(v):.2f}" for ph, v in sorted(rt.by_phase_ms.items())
    )
    where = (
        f"eramp-c on merge-dense seeds {','.join(map(str, seeds))} replayed {repeats}x "
        f"({len(lc)} lane-change calls, median {rt.neighbours_changing:.0f} neighbours; "
        f"replay plans the recorded phases: {rt.decisions_match})"
    )
    return [
        BenchRow("plan() in the lane change, median", med, "ms", "<= 0.3", med <= 0.3,
                 f"{where}; median/p99 ms by phase: {phases}"),
        BenchRow("plan() in the lane change, p99", tail, "ms", "<= 1", tail <= 1.0, where),
    ]  # fmt: skip


def _connected_row(repeats: int) -> BenchRow:
    """Each connected vehicle's cost per step (its V2V and command in the loop, plus its
    context subscription in SUMO) against a background vehicle's (bare SUMO per vehicle).

    The row divides differences of loops of about 0.1 s, which this machine's drift moves
    by as much: each configuration runs once per repeat, interleaved, and the row is the
    median of the per-repeat ratios (each part in the detail the median of its per-repeat
    values). Taking each configuration's fastest repeat instead made the subscription's
    share negative: the fastest runs of two configurations are not side by side."""
    from sumo_erss.studies.bench_parts import Observers, bare_with_subscriptions, connected_cost

    configs = {
        "none": (Observers.NONE, "one"),
        "fleet": (Observers.FLEET, "one"),
        "each": (Observers.FLEET, "each"),
        "ego": (Observers.EGO, "one"),
        "all": (Observers.ALL, "one"),
    }
    runs: dict[str, list[dict[str, float]]] = {k: [] for k in ("v2v", *configs)}
    for _ in range(repeats):
        c = _in_process(connected_cost, ("merge-dense", 1))
        runs["v2v"].append(c)
        for name, (observers, contexts) in configs.items():
            args = ("merge-dense", 1, c["sim_s"], observers, contexts)
            runs[name].append(_in_process(bare_with_subscriptions, args))

    def cost_us(k: int) -> dict[str, float]:
        """Per vehicle-step costs in repeat ``k``, us."""

        def share(with_: str, without: str) -> float:
            a, b = runs[with_][k], runs[without][k]
            return 1e6 * (a["loop_s"] - b["loop_s"]) / max(a["connected_steps"], 1.0)

        v2v, none = runs["v2v"][k], runs["none"][k]
        return {
            "v2v": 1e6 * v2v["fleet_s"] / max(v2v["connected_steps"], 1.0),
            "fleet": share("fleet", "none"),
            "each": share("each", "none"),
            "marginal": share("all", "ego"),
            "background": 1e6 * none["loop_s"] / max(none["vehicle_steps"], 1.0),
        }

    def ratio(u: dict[str, float]) -> float:
        # the subscription's share: the larger of the fleet's alone and the fleet's added
        # to the ego's context (as in the closed loop), so that noise never flatters
        return (u["v2v"] + max(u["fleet"], u["marginal"])) / u["background"]

    costs = [cost_us(k) for k in range(repeats)]
    value, value_min = _med_min([ratio(u) for u in costs])
    med = {key: statistics.median(u[key] for u in costs) for key in costs[0]}
    return BenchRow(
        "connected / background vehicle", value, "x", "<= 5", value <= 5.0,
        f"per vehicle-step, medians of {repeats} interleaved repeats: V2V + command "
        f"{med['v2v']:.1f} us, its share of the one context subscription "
        f"{med['fleet']:.1f} us (with a subscription each {med['each']:.1f} us; added to "
        f"the ego's own context, as in the closed loop, {med['marginal']:.1f} us), a "
        f"background vehicle in bare SUMO {med['background']:.1f} us; the ratio takes the "
        f"larger share; min {value_min:.1f}x; merge-dense eramp-c seed 1",
    )  # fmt: skip


def _memory_and_import_rows(repeats: int) -> list[BenchRow]:
    from sumo_erss.studies.bench_parts import import_times_s, pandas_import_mib, peak_memory_mib

    mem = _in_process(peak_memory_mib, ("merge-dense", "eramp-c", 1))
    bare = _in_process(_bare_peak_mib, ("merge-dense", 1, mem["sim_s"]))
    pandas_mib = _in_process(pandas_import_mib, None)
    imp = import_times_s(repeats)
    return [
        BenchRow("peak RSS of one run", mem["peak_mib"], "MiB", "<= 110", mem["peak_mib"] <= 110,
                 f"merge-dense eramp-c seed 1 in a fresh process, which "
                 f"{'imported' if mem['pandas_imported'] else 'did not import'} pandas "
                 f"(import pandas alone adds {pandas_mib:.0f} MiB); bare SUMO over the same "
                 f"{mem['sim_s']:.1f} simulated s with the same outputs {bare:.0f} MiB "
                 f"(with the sumo_erss modules that start it, about 4 MiB)"),
        BenchRow("import sumo_erss", imp["import_s"], "s", "<= 0.1", imp["import_s"] <= 0.1,
                 f"fresh interpreter, above `python -c pass` ({imp['python_s']:.3f} s), "
                 f"min of {repeats}"),
        BenchRow("sumo-erss --help", imp["help_s"], "s", "<= 0.15", imp["help_s"] <= 0.15,
                 f"python -m sumo_erss --help, the same way, min of {repeats}"),
    ]  # fmt: skip


def _med_min(vals: list[float]) -> tuple[float, float]:
    return statistics.median(vals), min(vals)


def _loop_rows(loops: list[LoopRepeat]) -> list[BenchRow]:
    """The closed loop against bare SUMO and TraCI against libsumo: ratios of the loops
    alone over the same simulated interval, per interleaved repeat (median, min)."""
    ratio, ratio_min = _med_min([r.closed_loop_s / r.bare_loop_s for r in loops])
    per_step = [1e3 * (r.closed_loop_s - r.bare_loop_s) / r.steps for r in loops]
    step_ms, step_min = _med_min(per_step)
    # SUMO's own share: the same outputs written by bare SUMO
    outputs, outputs_min = _med_min([r.bare_outputs_loop_s / r.bare_loop_s for r in loops])
    ours_ms, _ = _med_min([1e3 * (r.closed_loop_s - r.bare_outputs_loop_s) / r.steps
                           for r in loops])  # fmt: skip
    vs_outputs, _ = _med_min([r.closed_loop_s / r.bare_outputs_loop_s for r in loops])
    traci, traci_min = _med_min([r.traci_loop_s / r.closed_loop_s for r in loops])
    mon, mon_min = _med_min([r.monitor_s / r.closed_loop_s for r in loops])
    r0 = loops[len(loops) // 2]
    interval = (
        f"the {r0.steps} steps after the warm-up (run ends at {r0.sim_s:.1f} simulated s), "
        "merge-dense eramp-c seed 1"
    )
    return [
        BenchRow(
            "closed loop / bare SUMO", ratio, "x", "<= 4", ratio <= 4.0,
            f"loops only over {interval}: {r0.closed_loop_s:.2f} s vs {r0.bare_loop_s:.2f} s; "
            f"min {ratio_min:.2f}; start-up {r0.closed_startup_s:.2f} s vs "
            f"{r0.bare_startup_s:.2f} s (imports, SUMO load, close); against bare SUMO "
            f"writing the same traffic-KPI outputs {vs_outputs:.1f}x",
        ),
        BenchRow(
            "co-sim cost per step", step_ms, "ms", "<= 0.45", step_ms <= 0.45,
            f"(closed loop - bare) / steps; min {step_min:.2f} ms; of it SUMO's own "
            f"traffic-KPI outputs {step_ms - ours_ms:.2f} ms, the rest {ours_ms:.2f} ms",
        ),
        BenchRow(
            "SUMO outputs / bare SUMO", outputs, "x", "-", None,
            f"bare SUMO writing the SSM device of every vehicle, tripinfo and the "
            f"induction loops, as the closed loop has it, against none; min "
            f"{outputs_min:.2f}; sim.traffic_kpis = false leaves them out",
        ),
        BenchRow(
            "RSS monitor / closed loop", mon, "x", "<= 0.2", mon <= 0.2,
            f"the monitor's wall time inside the libsumo loop after the warm-up, every pair "
            f"judged each control period; min {mon_min:.3f}",
        ),
        BenchRow(
            "traci / libsumo", traci, "x", ">= 4", traci >= 4.0,
            f"loops only: {r0.traci_loop_s:.2f} s vs {r0.closed_loop_s:.2f} s; min "
            f"{traci_min:.2f}; TraCI start-up (connect included) {r0.traci_startup_s:.2f} s",
        ),
    ]  # fmt: skip


def bench_json(rows: list[BenchRow]) -> dict[str, Any]:
    """``bench.json``: the rows with the machine and versions, to compare runs over time."""
    import dataclasses
    import datetime
    import os
    import platform

    from sumo_erss.studies.rows import versions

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
