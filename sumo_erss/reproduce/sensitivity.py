"""The sensitivity sweep: ``merge-paper`` under every RSS preset and both initial ego speeds,
with the speed ineq_1 would need for the ego to merge ahead of the main-lane car."""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from typing import Any

import pandas as pd

from sumo_erss.reproduce.paper import fmt, planner_overrides
from sumo_erss.road.merge import merge_geometry
from sumo_erss.runs import load, run
from sumo_erss.safety import erss
from sumo_erss.safety.params import RSS_PRESETS, VehicleSize, rss_preset
from sumo_erss.scenario.config import ScenarioConfig

#: the initial ego speeds of the sensitivity sweep: ``merge``'s and the paper's (CMP's)
SWEEP_SPEEDS_MPS: tuple[float, ...] = (20.0, 22.22)
_PF = ("cmp", "gmp", "eramp-nc", "eramp-c")
#: the paper's Table I order, shortest / fastest first
_PAPER_ORDER = ("eramp-c", "eramp-nc", "gmp", "cmp")


def ahead_speed_needed(cfg: ScenarioConfig, preset: str, ego_speed_mps: float) -> float:
    """ineq_1 at the start of ``cfg`` (``merge`` / ``merge-paper``): the least v_e* that
    lets the ego merge ahead of the main-lane car (``safety.erss.merge_ahead_noncoop``;
    rho_lc and positions from the scenario), m/s; inf if no speed up to 100 m/s does."""
    ego, main = cfg.ego, next(v for v in cfg.vehicles if v.id == "main")
    rss = rss_preset(preset)
    size = VehicleSize()
    e = erss.LongState(ego.pos_m - 0.5 * size.length_m, ego_speed_mps, rss, size)
    o = erss.LongState(main.pos_m - 0.5 * size.length_m, main.speed_mps, rss, size)
    r = erss.merge_ahead_noncoop(e, o, cfg.planner.rho_lc_s, 100.0)
    return float(r.speed_mps) if bool(r.feasible) else float("inf")


def speed_cap_mps(scenario: str = "merge-paper") -> float:
    """``scenario``'s speed cap: the desired speed, at most the target lane's limit."""
    cfg = load(scenario)
    g = merge_geometry(
        cfg.network, cfg.road.target_lanes, cfg.road.merge_lanes, cfg.road.left_lanes
    )
    return min(cfg.planner.desired_speed_mps, g.speed_limit_mps)


def sensitivity(planners: Sequence[str], seed: int) -> pd.DataFrame:
    """merge-paper under every RSS preset and both initial ego speeds: ML, MT and AMS of
    each potential-field planner, eRAMP-NC's branch, and the speed ineq_1 would need."""
    cfg = load("merge-paper")
    rows = []
    for preset in RSS_PRESETS:
        for v0 in SWEEP_SPEEDS_MPS:
            row: dict[str, Any] = {"rss_preset": preset, "ego_speed_mps": v0}
            for planner in (p for p in _PF if p in planners):
                ov = {
                    "rss.preset": preset,
                    "vehicles.ego.speed_mps": v0,
                    **planner_overrides(planner),
                }
                r = run("merge-paper", planner=planner, seed=seed, overrides=ov)
                row[f"{planner}_ml_m"] = r.kpis["merge_length_m"]
                row[f"{planner}_mt_s"] = r.kpis["merge_time_s"]
                row[f"{planner}_ams_mps"] = r.kpis["avg_merge_speed_mps"]
                if planner == "eramp-nc":
                    dec = [e for e in r.events if e["kind"] == "lane_change_decision"]
                    row["eramp_nc_branch"] = str(dec[-1]["branch"]) if dec else ""
            row["ahead_needs_mps"] = ahead_speed_needed(cfg, preset, v0)
            rows.append(row)
    return pd.DataFrame(rows)


def _paper_order(row: pd.Series, metric: str) -> bool:
    """eRAMP-C < eRAMP-NC < GMP < CMP in ``metric`` (``ml_m`` or ``mt_s``)."""
    vals = [row.get(f"{p}_{metric}", float("nan")) for p in _PAPER_ORDER]
    return all(a == a and b == b and a < b for a, b in itertools.pairwise(vals))


def sensitivity_md(sweep: pd.DataFrame) -> str:
    lines = [
        "# Sensitivity: `merge-paper` over the RSS presets and the initial ego speed",
        "",
        "The paper's ordering is eRAMP-C < eRAMP-NC < GMP < CMP in both ML and MT, with",
        "eRAMP-NC merging *ahead* of the main-lane car (AMS 26.72 m/s). `ahead needs` is the",
        "least ego speed at which `ineq_1` (Definition 1.1) lets it merge ahead at the start,",
        f"from the code; the planner's speed cap is {speed_cap_mps():.0f} m/s",
        "(`planner.desired_speed_mps`, at most the lane's limit).",
        "",
        "| preset | v0 m/s | ML e-C / e-NC / GMP / CMP | MT e-C / e-NC / GMP / CMP | "
        "e-NC branch | ahead needs m/s | paper's ML order | paper's MT order |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for _, r in sweep.iterrows():
        ml = " / ".join(fmt(r.get(f"{p}_ml_m"), 1) for p in _PAPER_ORDER)
        mt = " / ".join(fmt(r.get(f"{p}_mt_s"), 1) for p in _PAPER_ORDER)
        lines.append(
            f"| {r['rss_preset']} | {r['ego_speed_mps']:.2f} | {ml} | {mt} | "
            f"{r.get('eramp_nc_branch', '')} | {fmt(float(r['ahead_needs_mps']), 1)} | "
            f"{fmt(_paper_order(r, 'ml_m'))} | {fmt(_paper_order(r, 'mt_s'))} |"
        )
    lines += [
        "",
        "Where `ahead needs` is above the cap, Definition 1 cannot merge ahead of the",
        "main-lane car at the start and eRAMP-NC merges behind it, slower and shorter than",
        "the paper's: that, not the comfort bounds, sets its ML and MT here.",
    ]
    return "\n".join(lines) + "\n"
