"""KPIs of the README's output section, computed from the recorded history alone.

The history is the trajectory table (``sim/recorder.py`` columns). The merge
interval starts at the lane-change decision T_LC^dec (the first step of the
last ``changing`` phase before the merge ends) and ends at the first later
step with ``|d - d_target| < 0.2 m`` and ``|heading - lane heading| < 1 deg``.
A KPI that does not apply is NaN (an empty CSV cell), never 0.

``min_rss_margin_m`` / ``rss_violation_s`` follow RSS responsibility: the gap to
the ego's leader minus D_rss^long at every step, and the gap to its follower
only within the merge interval (the cut-in is the ego's responsibility; once
merged, keeping distance is the follower's).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pandas as pd

from sumo_erss.road.merge import merge_done

PO_OVERSHOOT_M = 0.1
PO_VLAT_DEADBAND_MPS = 0.05
PO_AFTER_S = 5.0
STEER_DEADBAND_RAD = math.radians(0.1)  # steering below this counts as straight

#: The KPI columns, in order (kpis.csv adds scenario, planner, seed, status first).
KPI_COLUMNS: tuple[str, ...] = (
    "merge_length_m",
    "merge_time_s",
    "avg_merge_speed_mps",
    "max_curvature_1pm",
    "path_oscillation",
    "lateral_overshoot_m",
    "t_lc_dec_s",
    "t_merge_end_s",
    "min_ttc_s",
    "min_gap_m",
    "min_rss_margin_m",
    "rss_violation_s",
    "collisions_sumo",
    "collisions_geom",
    "max_abs_steer_deg",
    "steer_sign_changes",
    "max_abs_sideslip_rad",
    "max_abs_yaw_rate_radps",
    "max_abs_heading_rad",
    "max_decel_mps2",
    "max_jerk_mps3",
    "platoon_max_speed_drop_mps",
    "platoon_min_gap_m",
    "platoon_first_brake_s",
    "platoon_max_decel_mps2",
    "ego_min_speed_mps",
)

#: A connected vehicle counts as braking below this acceleration, m/s^2 (CACC settling
#: and rounding stay above it).
PLATOON_BRAKE_MPS2 = -0.5

NAN = float("nan")


def contact_events(history: pd.DataFrame, column: str, step_length_s: float) -> int:
    """Number of contacts in ``column`` (``collision_geom`` / ``collision_sumo``): each
    pair of vehicles counts once per episode, however many of their rows list it (both
    vehicles' rows do when both are recorded), and again only after a step without it."""
    cells = history[column].fillna("").astype(str)
    hit = history.loc[cells != "", ["t", "id"]].assign(partners=cells[cells != ""])
    if hit.empty:
        return 0
    steps: dict[int, set[tuple[str, str]]] = {}
    for t, vid, partners in hit.itertuples(index=False):
        pairs = steps.setdefault(round(float(t) / step_length_s), set())
        for other in str(partners).split(";"):
            if other:
                a, b = sorted((str(vid), other))
                pairs.add((a, b))
    count, active, last = 0, set[tuple[str, str]](), None
    for k in sorted(steps):
        if last is None or k != last + 1:
            active = set()
        count += len(steps[k] - active)
        active, last = steps[k], k
    return count


def steer_sign_changes(steer_rad: np.ndarray, deadband_rad: float = STEER_DEADBAND_RAD) -> int:
    """How often the steering angle changes sign, ignoring |steer| < ``deadband_rad``.

    One lane change steers one way and then back: 1. More means steering
    oscillation (the paper's CMP / GMP traces).
    """
    signs = np.sign(np.where(np.abs(steer_rad) < deadband_rad, 0.0, steer_rad))
    signs = signs[signs != 0.0]
    return int(np.count_nonzero(np.diff(signs)))


def merge_interval(ego: pd.DataFrame, d_target_m: float = 0.0) -> tuple[int, int] | None:
    """Row positions (start, end) of the merge interval in ``ego``, or None."""
    phase = ego["phase"].to_numpy()
    d = ego["d"].to_numpy(dtype=float)
    herr = ego["heading_error"].to_numpy(dtype=float)
    changing = phase == "changing"
    if not changing.any():
        return None
    done = merge_done(d - d_target_m, herr)
    # candidate ends: steps that are done and follow some changing step
    first_change = int(np.argmax(changing))
    ends = np.nonzero(done & (np.arange(d.size) > first_change))[0]
    if ends.size == 0:
        return None
    end = int(ends[0])
    # start: the first step of the last contiguous changing run before the end
    idx = np.nonzero(changing[:end])[0]
    if idx.size == 0:
        return None
    start = int(idx[-1])
    while start > 0 and changing[start - 1]:
        start -= 1
    return start, end


def _path_curvature(x: np.ndarray, y: np.ndarray, t: np.ndarray) -> np.ndarray:
    if x.size < 3:
        return np.zeros_like(x)
    dx, dy = np.gradient(x, t), np.gradient(y, t)
    ddx, ddy = np.gradient(dx, t), np.gradient(dy, t)
    speed2 = dx * dx + dy * dy
    with np.errstate(divide="ignore", invalid="ignore"):
        k = (dx * ddy - dy * ddx) / speed2**1.5
    return np.where(speed2 > 0.25, k, 0.0)


def _finite_min(*series: pd.Series) -> float:
    vals = np.concatenate([s.to_numpy(dtype=float) for s in series])
    vals = vals[~np.isnan(vals)]
    return float(vals.min()) if vals.size else NAN


def compute_kpis(
    history: pd.DataFrame, step_length_s: float, d_target_m: float = 0.0
) -> dict[str, Any]:
    """All KPIs of one run from its history (one row per step per controlled vehicle)."""
    out: dict[str, Any] = dict.fromkeys(KPI_COLUMNS, NAN)
    ego = history[history["role"] == "ego"].reset_index(drop=True)
    if ego.empty:
        return out
    t = ego["t"].to_numpy(dtype=float)
    d = ego["d"].to_numpy(dtype=float)
    interval = merge_interval(ego, d_target_m)
    if interval is not None:
        i0, i1 = interval
        ml = float(ego["s"].iloc[i1] - ego["s"].iloc[i0])
        mt = float(t[i1] - t[i0])
        k = _path_curvature(ego["x"].to_numpy(dtype=float), ego["y"].to_numpy(dtype=float), t)
        window = (t >= t[i0]) & (t <= t[i1] + PO_AFTER_S)
        direction = 1.0 if d_target_m >= d[i0] else -1.0
        overshoot = max(float(np.max(direction * (d[window] - d_target_m))), 0.0)
        v_lat = np.gradient(d, t)[window] if d.size > 2 else np.zeros(0)
        signs = np.sign(v_lat[np.abs(v_lat) >= PO_VLAT_DEADBAND_MPS])
        sign_changes = int(np.count_nonzero(np.diff(signs))) if signs.size > 1 else 0
        out.update(
            merge_length_m=ml,
            merge_time_s=mt,
            avg_merge_speed_mps=ml / mt if mt > 0 else NAN,
            max_curvature_1pm=float(np.max(np.abs(k[i0 : i1 + 1]))),
            path_oscillation=bool(overshoot > PO_OVERSHOOT_M or sign_changes > 1),
            lateral_overshoot_m=overshoot,
            t_lc_dec_s=float(t[i0]),
            t_merge_end_s=float(t[i1]),
        )
    # TTC and gaps over every pair that involves a controlled vehicle (all rows)
    out["min_ttc_s"] = _finite_min(history["lead_ttc_s"], history["follow_ttc_s"])
    out["min_gap_m"] = _finite_min(history["lead_gap_m"], history["follow_gap_m"])
    # RSS responsibility: the ego as the rear car always; as the front car only while it
    # cuts in (the merge interval, RSS rule 2) - afterwards its follower is responsible
    lead_m = ego["lead_rss_margin_m"].to_numpy(dtype=float)
    follow_m = ego["follow_rss_margin_m"].to_numpy(dtype=float).copy()
    in_merge = np.zeros(t.size, dtype=bool)
    if interval is not None:
        in_merge[interval[0] : interval[1] + 1] = True
    follow_m[~in_merge] = np.nan
    out["min_rss_margin_m"] = _finite_min(pd.Series(lead_m), pd.Series(follow_m))
    margins = np.fmin(lead_m, follow_m)
    if not np.all(np.isnan(margins)):
        out["rss_violation_s"] = float(np.count_nonzero(margins < 0.0) * step_length_s)
    out["collisions_geom"] = contact_events(history, "collision_geom", step_length_s)
    out["collisions_sumo"] = contact_events(history, "collision_sumo", step_length_s)
    accel = ego["accel"].to_numpy(dtype=float)
    out.update(
        max_abs_steer_deg=float(np.degrees(np.max(np.abs(ego["steer"])))),
        steer_sign_changes=steer_sign_changes(ego["steer"].to_numpy(dtype=float)),
        # sideslip = atan2(vy, vx) is meaningless near standstill: only at >= 1 m/s
        max_abs_sideslip_rad=float(np.max(np.abs(ego["sideslip"].where(ego["speed"] >= 1.0, 0.0)))),
        max_abs_yaw_rate_radps=float(np.max(np.abs(ego["yaw_rate"]))),
        max_abs_heading_rad=float(np.max(np.abs(ego["heading_error"]))),
        max_decel_mps2=max(float(np.max(-accel)), 0.0) + 0.0,
        max_jerk_mps3=float(np.max(np.abs(np.diff(accel)))) / step_length_s
        if accel.size > 1
        else NAN,
        ego_min_speed_mps=float(ego["speed"].min()),
    )
    platoon = history[history["role"] == "platoon"]
    if not platoon.empty:
        drops = platoon.groupby("id")["speed"].agg(lambda v: float(v.iloc[0] - v.min()))
        out["platoon_max_speed_drop_mps"] = float(drops.max())
        out["platoon_min_gap_m"] = _finite_min(platoon["lead_gap_m"])
        accel_p = platoon["accel"].to_numpy(dtype=float)
        braking = accel_p < PLATOON_BRAKE_MPS2
        if braking.any():
            out["platoon_first_brake_s"] = float(platoon["t"].to_numpy(dtype=float)[braking].min())
        out["platoon_max_decel_mps2"] = max(float(np.max(-accel_p)), 0.0) + 0.0
    return out
