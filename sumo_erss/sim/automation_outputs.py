"""What a run with ``[automation]`` reports (docs/automation.md): ``vehicles.csv``'s rows,
one per automated vehicle, and its run-level KPIs (kpis.csv)."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from sumo_erss.metrics.history_table import HistoryTable
from sumo_erss.metrics.traffic import bottleneck_speed, time_loss_by_origin
from sumo_erss.road.merge import edge_of
from sumo_erss.scenario.automation import AutomatedRole
from sumo_erss.scenario.automation_checks import main_road_entries
from sumo_erss.scenario.config import ScenarioConfig
from sumo_erss.sim.automated_vehicle import AutomatedVehicle

if TYPE_CHECKING:
    pass

NAN = float("nan")

#: the columns of vehicles.csv, in order
VEHICLE_COLUMNS: tuple[str, ...] = (
    "id", "role", "status", "takeover_s", "release_s", "t_merge_end_s", "merge_length_m",
    "merge_time_s", "min_rss_margin_m", "responsible_s", "start_speed_limited",
)  # fmt: skip


class VehicleStatus(StrEnum):
    """How an automated vehicle's trip under the planner ended (vehicles.csv)."""

    MERGED = "merged"  # a ramp car whose planner completed the merge
    MERGE_FAILED = "merge_failed"  # a ramp car that could not merge, or left unmerged
    PASSED = "passed"  # a main-road car that drove past the merge zone
    DRIVING = "driving"  # still driven at the end of the run, not merged (not past) yet


def status_of(av: AutomatedVehicle, past_merge: bool) -> VehicleStatus:
    out = av.outcome
    if av.role is AutomatedRole.MAIN:
        return VehicleStatus.PASSED if past_merge else VehicleStatus.DRIVING
    if not math.isnan(out.merge_end_s):
        return VehicleStatus.MERGED
    if out.failed or not math.isnan(out.release_s):
        return VehicleStatus.MERGE_FAILED
    return VehicleStatus.DRIVING


def main_edges(cfg: ScenarioConfig) -> frozenset[str]:
    """The edges a main-road vehicle departs on: its routes' edges up to the corridor's
    first target edge (automation_checks.main_road_entries)."""
    first = edge_of(cfg.road.target_lanes[0])
    roots = [ET.parse(f).getroot() for f in cfg.background.route_files]
    return frozenset(e for r in main_road_entries(cfg, roots) for e in r[: r.index(first) + 1])


#: the lateral motion that starts a merge interval, as the ego's (docs/kpis.md), m
_MERGE_START_M = 0.2


def _merge(history: HistoryTable, vid: str, end_s: float) -> tuple[float, float, float]:
    """(ML, MT, min RSS margin to its leader) of ``vid`` from its history rows: the merge
    interval from its first 0.2 m of lateral motion to the planner's merge_complete."""
    if len(history) == 0:
        return NAN, NAN, NAN
    mine = history["id"] == vid
    t, s, d = history["t"][mine], history["s"][mine], history["d"][mine].astype(float)
    margins = history["lead_rss_margin_m"][mine].astype(float)
    margin = float(np.nanmin(margins)) if np.isfinite(margins).any() else NAN
    if math.isnan(end_s) or not len(d):
        return NAN, NAN, margin
    moved = np.flatnonzero(np.abs(d - d[0]) >= _MERGE_START_M)
    if not len(moved):
        return NAN, NAN, margin
    i = int(moved[0])
    j = min(int(np.searchsorted(t, end_s - 1e-9)), len(t) - 1)
    return float(s[j] - s[i]), float(t[j] - t[i]), margin


def vehicle_rows(
    vehicles: Mapping[str, AutomatedVehicle],
    responsible_s: Mapping[str, float],
    history: HistoryTable,
    merge_end_s_m: float,
) -> list[dict[str, Any]]:
    """One row per automated vehicle (VEHICLE_COLUMNS)."""
    rows = []
    for vid, av in vehicles.items():
        out = av.outcome
        ml, mt, margin = _merge(history, vid, out.merge_end_s)
        past = len(history) > 0 and bool(
            (history["s"][history["id"] == vid] >= merge_end_s_m).any()
        )
        rows.append(
            {
                "id": vid,
                "role": str(av.role),
                "status": str(status_of(av, past)),
                "takeover_s": round(out.takeover_s, 6),
                "release_s": round(out.release_s, 6),
                "t_merge_end_s": round(out.merge_end_s, 6),
                "merge_length_m": round(ml, 6),
                "merge_time_s": round(mt, 6),
                "min_rss_margin_m": round(margin, 6),
                "responsible_s": round(responsible_s.get(vid, 0.0), 6),
                "start_speed_limited": out.start_speed_limited,
            }
        )
    return rows


def automation_kpis(
    cfg: ScenarioConfig,
    rows: list[dict[str, Any]],
    files: Mapping[str, Path],
    ours: frozenset[str],
    t_from_s: float,
) -> dict[str, float]:
    """The run-level KPIs: the automated vehicles', the time loss by origin, the speed
    at the bottleneck (NaN where an output is missing)."""
    ramp = [r for r in rows if r["role"] == str(AutomatedRole.RAMP)]
    merged = sum(r["status"] == str(VehicleStatus.MERGED) for r in ramp)
    out = {
        "automated_n": float(len(rows)),
        "automated_merged_share": merged / len(ramp) if ramp else NAN,
        "automated_responsible_s": sum(float(r["responsible_s"]) for r in rows),
        "ramp_time_loss_s_mean": NAN,
        "main_time_loss_s_mean": NAN,
        "bottleneck_speed_mps": NAN,
    }
    if "tripinfo" in files:
        ramp_loss, main_loss = time_loss_by_origin(
            files["tripinfo"], ours, t_from_s, main_edges(cfg)
        )
        out["ramp_time_loss_s_mean"], out["main_time_loss_s_mean"] = ramp_loss, main_loss
    if "loops" in files:
        out["bottleneck_speed_mps"] = bottleneck_speed(files["loops"], t_from_s)
    return {k: (round(v, 6) if math.isfinite(v) else NAN) for k, v in out.items()}
