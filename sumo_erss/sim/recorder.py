"""Run history: one row per step per controlled vehicle (tidy, nuPlan style)."""

from __future__ import annotations

from typing import Any

import pandas as pd

#: Columns of trajectory.csv, in order (the README's output section first, then monitor columns:
#: ``lead_*`` / ``follow_*`` in the vehicle's current lane, ``tlead_*`` / ``tfollow_*``
#: in the target lane - for the ego; empty for connected vehicles).
TRAJECTORY_COLUMNS: tuple[str, ...] = (
    "t",
    "id",
    "x",
    "y",
    "s",
    "d",
    "speed",
    "accel",
    "heading",
    "yaw_rate",
    "sideslip",
    "steer",
    "role",
    "heading_error",
    "lane",
    "phase",
    "target_speed",
    "risk",
    "brake_floor_mps2",
    "speed_rule",
    "lead_id",
    "lead_gap_m",
    "lead_ttc_s",
    "lead_rss_margin_m",
    "follow_id",
    "follow_gap_m",
    "follow_ttc_s",
    "follow_rss_margin_m",
    "tlead_id",
    "tlead_gap_m",
    "tlead_ttc_s",
    "tlead_rss_margin_m",
    "tfollow_id",
    "tfollow_gap_m",
    "tfollow_ttc_s",
    "tfollow_rss_margin_m",
    "collision_geom",
    "collision_sumo",
)


class Recorder:
    """Collects rows during a run and turns them into a DataFrame at the end."""

    def __init__(self) -> None:
        self._rows: list[tuple[Any, ...]] = []

    def add(self, **row: Any) -> None:
        self._rows.append(tuple(row.get(c, float("nan")) for c in TRAJECTORY_COLUMNS))

    def __len__(self) -> int:
        return len(self._rows)

    def frame(self) -> pd.DataFrame:
        return pd.DataFrame(self._rows, columns=list(TRAJECTORY_COLUMNS))
