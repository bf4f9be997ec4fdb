"""The closed-loop rows of ``sumo-erss bench`` (docs/performance.md): the co-simulation
(``eramp-c`` on ``merge-dense``) against bare SUMO stepping the same scenario with SUMO
driving everything, the loops alone over the same steps; SUMO's own traffic-KPI outputs;
the RSS monitor's share; TraCI against libsumo. Start-up (imports, SUMO load, TraCI
connect, close) is reported on its own. Each repeat runs the closed loop, the bare loops
and the TraCI loop one after the other, each in a fresh process (one SUMO per process).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import TYPE_CHECKING

from sumo_erss.bench.row import BenchRow, in_process, med_min, peak_rss_mib

if TYPE_CHECKING:  # (imported inside the functions: what a fresh process measures)
    from sumo_erss.scenario.config import ScenarioConfig, VehicleConfig
    from sumo_erss.sim.sumo_types import SumoOptions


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
    # SUMO takes: bare_peak_mib reads this process's peak memory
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


def bare_peak_mib(args: tuple[str, int, float]) -> float:
    """The peak resident memory of a fresh process in which bare SUMO runs the scenario to
    ``sim_s`` writing the closed loop's traffic-KPI outputs (pandas never imported), MiB:
    the floor under one run's peak."""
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
        c_loop, c_start, sim_s, mon = in_process(
            _closed_loop, (scenario, "eramp-c", "libsumo", seed)
        )
        b_loop, b_start, n = in_process(_bare, (scenario, seed, sim_s, False))
        o_loop, _, _ = in_process(_bare, (scenario, seed, sim_s, True))
        steps = int(n)
        t_loop, t_start, _, _ = in_process(_closed_loop, (scenario, "eramp-c", "traci", seed))
        out.append(
            LoopRepeat(c_loop, c_start, b_loop, b_start, t_loop, t_start, sim_s, steps, mon,
                       o_loop)
        )  # fmt: skip
    return out


def loop_rows(loops: list[LoopRepeat]) -> list[BenchRow]:
    """The closed loop against bare SUMO and TraCI against libsumo: ratios of the loops
    alone over the same simulated interval, per interleaved repeat (median, min)."""
    ratio, ratio_min = med_min([r.closed_loop_s / r.bare_loop_s for r in loops])
    per_step = [1e3 * (r.closed_loop_s - r.bare_loop_s) / r.steps for r in loops]
    step_ms, step_min = med_min(per_step)
    # SUMO's own share: the same outputs written by bare SUMO
    outputs, outputs_min = med_min([r.bare_outputs_loop_s / r.bare_loop_s for r in loops])
    ours_ms, _ = med_min([1e3 * (r.closed_loop_s - r.bare_outputs_loop_s) / r.steps
                           for r in loops])  # fmt: skip
    vs_outputs, _ = med_min([r.closed_loop_s / r.bare_outputs_loop_s for r in loops])
    traci, traci_min = med_min([r.traci_loop_s / r.closed_loop_s for r in loops])
    mon, mon_min = med_min([r.monitor_s / r.closed_loop_s for r in loops])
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
