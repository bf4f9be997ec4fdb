"""``sumo-erss bench``'s rows about parts of a run (docs/performance.md): the planner on
replayed observations, each connected vehicle's cost, one run's peak memory and the
import time. Each measurement runs in a fresh process (bench.py's ``_in_process``)."""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time
from dataclasses import dataclass
from enum import Enum
from typing import Any

import numpy as np


@dataclass(frozen=True)
class ReplayTiming:
    """``plan()`` wall times per phase (ms) over observations replayed from real runs."""

    by_phase_ms: dict[str, list[float]]
    neighbours_changing: float  # median vehicles perceived during the lane change
    decisions_match: bool  # the replay planned the phases the recorded run planned


def record_observations(scenario: str, planner: str, seed: int) -> tuple[Any, Any, list[Any]]:
    """Run ``scenario`` once and keep every Observation the planner was given (with its
    V2V deliveries): (config, simulation, observations)."""
    from sumo_erss.runs import load
    from sumo_erss.sim.cosim import CoSimulation

    cfg = load(scenario, planner=planner, seed=seed)
    sim = CoSimulation(cfg, planner)
    recorded: list[Any] = []
    phases: list[str] = []
    inner = sim.planner.plan

    def plan(obs: Any) -> Any:
        recorded.append(obs)
        out = inner(obs)
        phases.append(str(out.phase))
        return out

    sim.planner.plan = plan  # type: ignore[method-assign]
    sim.run()
    sim.recorded_phases = phases  # type: ignore[attr-defined]
    return cfg, sim, recorded


def planner_replay(args: tuple[str, str, tuple[int, ...], int]) -> ReplayTiming:
    """Time a fresh planner on the observations of real runs, in their order (the planner
    keeps its state, so every phase is reached as it was: approach, waiting for replies,
    the lane change, merged), ``repeats`` times per seed."""
    scenario, planner_name, seeds, repeats = args
    from sumo_erss.planning.registry import make_planner
    from sumo_erss.sim.parts import planner_context
    from sumo_erss.vehicle.bicycle import BicycleParams

    by_phase: dict[str, list[float]] = {}
    neighbours: list[int] = []
    match = True
    for seed in seeds:
        cfg, sim, observations = record_observations(scenario, planner_name, seed)
        for _ in range(repeats):
            planner = make_planner(
                planner_name, planner_context(cfg, sim.geometry, BicycleParams())
            )
            phases = []
            for obs in observations:
                t0 = time.perf_counter()
                plan = planner.plan(obs)
                dt_ms = (time.perf_counter() - t0) * 1e3
                phase = str(plan.phase)
                phases.append(phase)
                by_phase.setdefault(phase, []).append(dt_ms)
                if phase == "changing":
                    neighbours.append(len(obs.objects))
            match = match and phases == sim.recorded_phases
    return ReplayTiming(by_phase, float(np.median(neighbours)) if neighbours else 0.0, match)


def connected_cost(args: tuple[str, int]) -> dict[str, float]:
    """Per vehicle and step: a connected vehicle's cost (its V2V, CACC command and context
    subscription) and a background vehicle's (bare SUMO stepping per vehicle), s."""
    scenario, seed = args
    from sumo_erss.runs import run

    r = run(scenario, planner="eramp-c", seed=seed)
    fleet_s, steps = float(r.timing["fleet_s"]), float(r.timing["connected_steps"])
    return {"fleet_s": fleet_s, "connected_steps": steps, "sim_s": float(r.timing["sim_s"])}


class Observers(Enum):
    """Who observes its surroundings in :func:`bare_with_subscriptions`."""

    NONE = "none"
    FLEET = "fleet"  # each connected vehicle, its 150 m, as the fleet has it
    EGO = "ego"  # the ego alone, its sim.observe_radius_m, as the closed loop has it
    ALL = "all"  # the ego and each connected vehicle


def bare_with_subscriptions(args: tuple[str, int, float, Observers, str]) -> dict[str, float]:
    """Bare SUMO stepping of the scenario to ``sim_s`` (SUMO drives everything, the ego
    and the platoon too); the ``observers`` observe through the backend's context
    subscriptions (``contexts``: one for all, or one each); the read is timed with the
    step. Returns the loop's wall time, the vehicle-steps and the connected vehicles'
    observing steps."""
    scenario, seed, sim_s, observers, contexts = args
    import dataclasses

    from sumo_erss.runs import load
    from sumo_erss.sim.backend import ContextMode, SumoBackend
    from sumo_erss.sim.cosim import sumo_options

    cfg = load(scenario, seed=seed)
    steps = max(round(sim_s / cfg.sim.step_length_s), 1)
    pending = sorted(cfg.vehicles, key=lambda v: v.depart_s)
    connected = {v.id for v in cfg.connected}
    radius = {vid: 150.0 for vid in connected if observers in (Observers.FLEET, Observers.ALL)}
    if observers in (Observers.EGO, Observers.ALL):
        radius[cfg.ego.id] = cfg.sim.observe_radius_m
    observed: set[str] = set()
    vehicle_steps = connected_steps = 0
    loop_s = 0.0
    options = dataclasses.replace(sumo_options(cfg), contexts=ContextMode(contexts))
    with SumoBackend(options) as sumo:
        count = sumo.api.vehicle.getIDCount
        for k in range(steps):
            t = k * cfg.sim.step_length_s
            while pending and cfg.sim.warmup_s + pending[0].depart_s <= t + 1e-9:
                v = pending.pop(0)
                sumo.add_vehicle(v.id, v.route, v.type_id, v.lane, v.pos_m, v.speed_mps)
            t0 = time.perf_counter()
            sumo.step()
            loop_s += time.perf_counter() - t0
            for vid in sorted(radius.keys() - observed):
                if vid in sumo.present():
                    sumo.observe(vid, radius[vid])
                    observed.add(vid)
            n = int(count())  # counted outside the timed step
            vehicle_steps += n
            connected_steps += len(observed & connected)
    return {"loop_s": loop_s, "vehicle_steps": float(vehicle_steps),
            "connected_steps": float(connected_steps)}  # fmt: skip


def peak_rss_mib() -> float:
    """This program's peak resident memory, MiB: Linux's VmHWM, which starts afresh at
    exec. ``getrusage``'s ru_maxrss does not: a child started by a large parent (pytest,
    the bench itself) reports the parent's size until it outgrows it. Elsewhere
    ru_maxrss (kB on Linux, bytes on macOS)."""
    try:
        with open("/proc/self/status", encoding="ascii") as status:
            for line in status:
                if line.startswith("VmHWM:"):
                    return float(line.split()[1]) / 1024.0
    except OSError:
        pass
    import resource

    peak = float(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)
    return peak / 1024.0**2 if sys.platform == "darwin" else peak / 1024.0


def peak_memory_mib(args: tuple[str, str, int]) -> dict[str, float]:
    """One run's peak resident memory in this (fresh) process, MiB; whether the run
    imported pandas (1.0) or not (0.0); and the simulated seconds it covered."""
    scenario, planner, seed = args
    from sumo_erss.runs import run

    r = run(scenario, planner=planner, seed=seed)
    return {"peak_mib": peak_rss_mib(), "pandas_imported": float("pandas" in sys.modules),
            "sim_s": float(r.timing["sim_s"])}  # fmt: skip


def pandas_import_mib(_: object) -> float:
    """What ``import pandas`` alone adds to a fresh process's peak memory, MiB (what a run
    would carry if it imported pandas; ``result.history`` and the output files do)."""
    base = peak_rss_mib()
    import pandas  # noqa: F401

    return peak_rss_mib() - base


def import_times_s(repeats: int = 5) -> dict[str, float]:
    """Wall time of ``import sumo_erss`` and ``sumo-erss --help`` in fresh interpreters,
    above a bare ``python -c pass`` (min over the repeats), s."""

    def wall(cmd: list[str]) -> float:
        best = float("inf")
        env = {**os.environ, "PYTHONDONTWRITEBYTECODE": "1"}
        for _ in range(repeats):
            t0 = time.perf_counter()
            subprocess.run(cmd, check=True, capture_output=True, env=env)
            best = min(best, time.perf_counter() - t0)
        return best

    py = sys.executable
    bare = wall([py, "-c", "pass"])
    return {
        "import_s": wall([py, "-c", "import sumo_erss"]) - bare,
        "help_s": wall([py, "-m", "sumo_erss", "--help"]) - bare,
        "python_s": bare,
    }


def p99(values: list[float]) -> float:
    return float(np.percentile(values, 99)) if values else float("nan")


def median(values: list[float]) -> float:
    return statistics.median(values) if values else float("nan")
